//! Arm models: parameters and their validation, kinematics and dynamics.
#![allow(unsafe_code)] // `#[no_mangle]` exports; pointer access is in `args` and `handle`

use crate::args::*;
use crate::handle::*;
use crate::status::{eapf_status_t, eapf_status_t::*, guard, Res};
use crate::{Prec, EAPF_DOF};
use core::ffi::c_void;
use eapf_core::gen3::gen3;
use eapf_core::kinematics::{ee_jacobian, forward_kinematics, point_jacobian};
use eapf_core::{ArmData, ArmModel, JointDh, JointLimits, LinkInertia, Payload, Pose, Real};
use nalgebra::{Matrix3, SVector, Vector3};

/// Largest link mass `eapf_model_init` accepts, kg. A bound against unit
/// mistakes and overflow, far above any arm's link (the heaviest industrial
/// arms' links weigh about a tonne); not a property of the Gen3.
pub const EAPF_MAX_LINK_MASS: f64 = 1.0e4;
/// Largest length `eapf_model_init` accepts, m: DH `a` and `d`, centres of
/// mass, base and tool translations, and radii of gyration (every principal
/// moment of a link ≤ mass × this²). Twenty times the reach of the largest
/// industrial arms (about 5 m); in `float` it still resolves 10 µm.
pub const EAPF_MAX_LENGTH: f64 = 100.0;
/// Largest DH angle (`alpha`, `theta_offset`) magnitude, rad: one turn
/// (2π) either way expresses every angle.
#[allow(clippy::approx_constant)] // a literal, so that cbindgen writes it into the header
pub const EAPF_MAX_DH_ANGLE: f64 = 6.283185307179586;
const _: () = assert!(EAPF_MAX_DH_ANGLE == core::f64::consts::TAU);
/// Largest gravitational acceleration magnitude, m/s²: about 10 g, beyond
/// every planetary surface (Jupiter's cloud tops: 24.8 m/s²).
pub const EAPF_MAX_GRAVITY: f64 = 100.0;

/// Parameters of a 7-joint modified-DH arm (plain data; fill it from
/// `eapf_arm_params_gen3` and edit, or from scratch).
///
/// Link `i` is placed relative to link `i-1` by
/// `T_i = Rx(alpha) Dx(a) Rz(q_i + theta_offset) Dz(d)`; the end effector is
/// `base · T_1 ⋯ T_7 · tool`. Continuous joints have `lower = -INFINITY`,
/// `upper = +INFINITY`. `eapf_model_init` checks for NaN/infinity in every
/// field first, then each field's range in this order; the bounds are
/// `EAPF_MAX_LINK_MASS`, `EAPF_MAX_LENGTH`, `EAPF_MAX_DH_ANGLE` and
/// `EAPF_MAX_GRAVITY`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EapfArmParams<T> {
    /// Per joint `{alpha (rad), a (m), theta_offset (rad), d (m)}`; angles
    /// within ±`EAPF_MAX_DH_ANGLE`, lengths within ±`EAPF_MAX_LENGTH`.
    pub dh: [[T; 4]; EAPF_DOF],
    /// Link masses, kg, in (0, `EAPF_MAX_LINK_MASS`] (`EAPF_ERR_MASS`).
    pub mass: [T; EAPF_DOF],
    /// Centre of mass of each link in its DH frame, m (norm ≤ `EAPF_MAX_LENGTH`).
    pub com: [[T; 3]; EAPF_DOF],
    /// Inertia tensor of each link about its centre of mass, axes of its DH
    /// frame, kg·m², 3×3 row-major: symmetric positive definite, satisfying
    /// the triangle inequality, each diagonal entry ≤ mass ×
    /// `EAPF_MAX_LENGTH`² (`EAPF_ERR_INERTIA`).
    pub inertia: [[T; 9]; EAPF_DOF],
    /// Lower position limits, rad (may be `-INFINITY`).
    pub lower: [T; EAPF_DOF],
    /// Upper position limits, rad (> lower; may be `+INFINITY`).
    pub upper: [T; EAPF_DOF],
    /// Velocity limits (symmetric), rad/s (> 0).
    pub velocity: [T; EAPF_DOF],
    /// Torque limits (symmetric), N·m (> 0).
    pub effort: [T; EAPF_DOF],
    /// DH frame 0 in the base frame, 4×4 homogeneous, row-major: a rotation
    /// (orthonormal, det +1, to 1e-4), a translation within
    /// `EAPF_MAX_LENGTH`, last row exactly `0 0 0 1`.
    pub base: [T; 16],
    /// End effector in DH frame 7, 4×4 homogeneous, row-major (as `base`).
    pub tool: [T; 16],
    /// Gravitational acceleration in the base frame, m/s² (norm ≤
    /// `EAPF_MAX_GRAVITY`; the Gen3 preset: 0, 0, −9.81).
    pub gravity: [T; 3],
}
/// Arm parameters in `double`.
pub type eapf_arm_params_t = EapfArmParams<f64>;
/// Arm parameters in `float`.
pub type eapf_arm_params_f32_t = EapfArmParams<f32>;

/// A payload rigidly carried by the end effector (`eapf_model_add_payload`).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EapfPayload<T> {
    /// Mass, kg, in [0, `EAPF_MAX_LINK_MASS`] (`EAPF_ERR_MASS`).
    pub mass: T,
    /// Centre of mass in the end-effector frame, m (norm ≤ `EAPF_MAX_LENGTH`).
    pub com: [T; 3],
    /// Inertia about the centre of mass, end-effector axes, kg·m², 3×3
    /// row-major: all zero (a point mass) or symmetric positive definite,
    /// satisfying the triangle inequality, each diagonal entry ≤ mass ×
    /// `EAPF_MAX_LENGTH`² (`EAPF_ERR_INERTIA`).
    pub inertia: [T; 9],
}
/// Payload, `double`.
pub type eapf_payload_t = EapfPayload<f64>;
/// Payload, `float`.
pub type eapf_payload_f32_t = EapfPayload<f32>;

/// An arm model with its own kinematics and dynamics workspace (opaque).
/// Calls that compute write into the workspace, so they take a non-const
/// handle; results for the same `q` are cached (bitwise).
pub struct EapfModel<T> {
    _opaque: [u8; 0],
    _marker: core::marker::PhantomData<(*mut T, core::marker::PhantomPinned)>,
}
impl_handle!(EapfModel => ModelState, 0xEA9F_0100);
/// Model handle, `double`.
pub type eapf_model_t = EapfModel<f64>;
/// Model handle, `float`.
pub type eapf_model_f32_t = EapfModel<f32>;

/// What a model handle holds.
pub(crate) struct ModelState<T: Real> {
    pub(crate) model: ArmModel<T, EAPF_DOF>,
    pub(crate) data: ArmData<T, EAPF_DOF>,
}

/// A 3×3 matrix from 9 row-major values (no slice-length panic path).
pub(crate) fn matrix3<T: Real>(a: &[T; 9]) -> Matrix3<T> {
    let [a0, a1, a2, a3, a4, a5, a6, a7, a8] = *a;
    Matrix3::new(a0, a1, a2, a3, a4, a5, a6, a7, a8)
}

fn params_of<T: Real>(m: &ArmModel<T, EAPF_DOF>) -> EapfArmParams<T> {
    let z = T::zero();
    let mut p = EapfArmParams {
        dh: [[z; 4]; EAPF_DOF],
        mass: [z; EAPF_DOF],
        com: [[z; 3]; EAPF_DOF],
        inertia: [[z; 9]; EAPF_DOF],
        lower: [z; EAPF_DOF],
        upper: [z; EAPF_DOF],
        velocity: [z; EAPF_DOF],
        effort: [z; EAPF_DOF],
        base: pose16(m.base()),
        tool: pose16(m.tool()),
        gravity: (*m.gravity()).into(),
    };
    for (i, j) in m.dh().iter().enumerate() {
        p.dh[i] = [j.alpha, j.a, j.theta_offset, j.d];
    }
    for (i, l) in m.links().iter().enumerate() {
        p.mass[i] = l.mass;
        p.com[i] = l.com.into();
        p.inertia[i] = row_major::<T, 3, 3, 9>(&l.inertia_com);
    }
    for (i, l) in m.limits().iter().enumerate() {
        p.lower[i] = l.lower;
        p.upper[i] = l.upper;
        p.velocity[i] = l.velocity;
        p.effort[i] = l.effort;
    }
    p
}

// ------------------------------------------------------------- validation

fn within<T: Real>(x: T, bound: f64) -> bool {
    x.abs() <= T::lit(bound)
}

fn norm3<T: Real>(v: &[T; 3]) -> T {
    Vector3::from(*v).norm()
}

/// A link inertia about its centre of mass: symmetric (to 1e-6 relative),
/// positive definite (Cholesky), triangle inequality on the diagonal (a
/// necessary condition for a rigid body), each diagonal entry ≤ m·L².
fn inertia_ok<T: Real>(mass: T, a: &[T; 9]) -> bool {
    let m = matrix3(a);
    let scale = m.abs().max().max(T::lit(1e-12));
    let tol = scale * T::lit(1e-6);
    let symmetric = (m - m.transpose()).abs().max() <= tol;
    let (x, y, z) = (m[(0, 0)], m[(1, 1)], m[(2, 2)]);
    let triangle = x + y + tol >= z && y + z + tol >= x && x + z + tol >= y;
    let bound = mass * T::lit(EAPF_MAX_LENGTH * EAPF_MAX_LENGTH);
    symmetric
        && triangle
        && x <= bound
        && y <= bound
        && z <= bound
        && nalgebra::Cholesky::new(m).is_some()
}

/// A homogeneous transform: last row `0 0 0 1`, a rotation (orthonormal,
/// det +1, to 1e-4 as in `eapf_core::ArmModel::new`), a bounded translation.
fn transform_ok<T: Real>(a: &[T; 16]) -> bool {
    let (z, one) = (T::zero(), T::one());
    let last = [a[12], a[13], a[14], a[15]] == [z, z, z, one];
    let r = Matrix3::new(a[0], a[1], a[2], a[4], a[5], a[6], a[8], a[9], a[10]);
    let tol = T::lit(1e-4);
    let orthonormal = (r.transpose() * r - Matrix3::identity()).abs().max() <= tol
        && (r.determinant() - one).abs() <= tol;
    last && orthonormal && norm3(&[a[3], a[7], a[11]]) <= T::lit(EAPF_MAX_LENGTH)
}

fn check(ok: bool, status: eapf_status_t) -> Res<()> {
    if ok {
        Ok(())
    } else {
        Err(status)
    }
}

/// Validates the parameters: NaN/infinity anywhere first (position limits
/// may be ±infinity), then each field's range in declaration order, so that
/// the first bad field gives the status.
fn validate<T: Real>(p: &EapfArmParams<T>) -> Res<()> {
    let nan = |x: &T| x.partial_cmp(x).is_none();
    all_finite(p.dh.as_flattened())?;
    all_finite(&p.mass)?;
    all_finite(p.com.as_flattened())?;
    all_finite(p.inertia.as_flattened())?;
    check(
        !p.lower.iter().chain(p.upper.iter()).any(nan),
        EAPF_ERR_NON_FINITE,
    )?;
    all_finite(&p.velocity)?;
    all_finite(&p.effort)?;
    all_finite(&p.base)?;
    all_finite(&p.tool)?;
    all_finite(&p.gravity)?;
    for [alpha, a, theta, d] in &p.dh {
        check(
            within(*alpha, EAPF_MAX_DH_ANGLE)
                && within(*theta, EAPF_MAX_DH_ANGLE)
                && within(*a, EAPF_MAX_LENGTH)
                && within(*d, EAPF_MAX_LENGTH),
            EAPF_ERR_OUT_OF_RANGE,
        )?;
    }
    for m in &p.mass {
        check(
            *m > T::zero() && *m <= T::lit(EAPF_MAX_LINK_MASS),
            EAPF_ERR_MASS,
        )?;
    }
    for c in &p.com {
        check(norm3(c) <= T::lit(EAPF_MAX_LENGTH), EAPF_ERR_OUT_OF_RANGE)?;
    }
    for (m, i) in p.mass.iter().zip(p.inertia.iter()) {
        check(inertia_ok(*m, i), EAPF_ERR_INERTIA)?;
    }
    for (lo, up) in p.lower.iter().zip(p.upper.iter()) {
        check(lo < up, EAPF_ERR_OUT_OF_RANGE)?;
    }
    for limit in [&p.velocity, &p.effort] {
        check(limit.iter().all(|x| *x > T::zero()), EAPF_ERR_OUT_OF_RANGE)?;
    }
    for t in [&p.base, &p.tool] {
        check(transform_ok(t), EAPF_ERR_OUT_OF_RANGE)?;
    }
    check(
        norm3(&p.gravity) <= T::lit(EAPF_MAX_GRAVITY),
        EAPF_ERR_OUT_OF_RANGE,
    )
}

fn pose_of<T: Real>(a: &[T; 16]) -> Pose<T> {
    Pose {
        rot: Matrix3::new(a[0], a[1], a[2], a[4], a[5], a[6], a[8], a[9], a[10]),
        pos: Vector3::new(a[3], a[7], a[11]),
    }
}

fn model_of<T: Real>(p: &EapfArmParams<T>) -> Res<ArmModel<T, EAPF_DOF>> {
    validate(p)?;
    // Zipped iterators, not indexing: no bounds-check panic path (firmware check).
    let z = T::zero();
    let mut dh = [JointDh {
        alpha: z,
        a: z,
        theta_offset: z,
        d: z,
    }; EAPF_DOF];
    for (j, [alpha, a, theta_offset, d]) in dh.iter_mut().zip(p.dh.iter()) {
        *j = JointDh {
            alpha: *alpha,
            a: *a,
            theta_offset: *theta_offset,
            d: *d,
        };
    }
    let mut links = [LinkInertia {
        mass: z,
        com: Vector3::zeros(),
        inertia_com: Matrix3::zeros(),
    }; EAPF_DOF];
    for (((l, m), c), i) in links
        .iter_mut()
        .zip(p.mass.iter())
        .zip(p.com.iter())
        .zip(p.inertia.iter())
    {
        *l = LinkInertia {
            mass: *m,
            com: Vector3::from(*c),
            inertia_com: matrix3(i),
        };
    }
    let mut limits = [JointLimits {
        lower: z,
        upper: z,
        velocity: z,
        effort: z,
    }; EAPF_DOF];
    for ((((l, lo), up), v), e) in limits
        .iter_mut()
        .zip(p.lower.iter())
        .zip(p.upper.iter())
        .zip(p.velocity.iter())
        .zip(p.effort.iter())
    {
        *l = JointLimits {
            lower: *lo,
            upper: *up,
            velocity: *v,
            effort: *e,
        };
    }
    // The core validates again (a backstop: everything it checks was checked above).
    Ok(ArmModel::new(
        dh,
        links,
        limits,
        pose_of(&p.base),
        pose_of(&p.tool),
        Vector3::from(p.gravity),
    )?)
}

pub(crate) fn state_of<T: Prec>(model: ArmModel<T, EAPF_DOF>) -> ModelState<T> {
    ModelState {
        model,
        data: ArmData::new(),
    }
}

pub(crate) fn make_from<T: Prec>(params: *const EapfArmParams<T>) -> Res<ModelState<T>> {
    Ok(state_of(model_of(&read_struct(params)?)?))
}

// ------------------------------------------------------------- implementations

pub(crate) fn arm_params_gen3<T: Prec>(out: *mut EapfArmParams<T>) -> eapf_status_t {
    guard(|| {
        OutOne::new(out)?.put(params_of(&gen3::<T>()));
        Ok(())
    })
}

pub(crate) fn model_params<T: Prec>(
    m: *const EapfModel<T>,
    out: *mut EapfArmParams<T>,
) -> eapf_status_t {
    guard(|| {
        let m = handle_ref(m)?;
        OutOne::new(out)?.put(params_of(&m.model));
        Ok(())
    })
}

pub(crate) fn ee_pose<T: Prec>(
    m: *mut EapfModel<T>,
    q: *const T,
    q_len: usize,
    pose: *mut T,
    pose_len: usize,
) -> eapf_status_t {
    guard(|| {
        let m = handle(m)?;
        let q = read_q(q, q_len)?;
        let out = Out::<T, 16>::new(pose, pose_len)?;
        let p = forward_kinematics(&m.model, &mut m.data, &q)?;
        out.put(pose16(p))
    })
}

pub(crate) fn link_poses<T: Prec>(
    m: *mut EapfModel<T>,
    q: *const T,
    q_len: usize,
    poses: *mut T,
    poses_len: usize,
) -> eapf_status_t {
    guard(|| {
        let m = handle(m)?;
        let q = read_q(q, q_len)?;
        let out = Out::<T, { 16 * EAPF_DOF }>::new(poses, poses_len)?;
        forward_kinematics(&m.model, &mut m.data, &q)?;
        let mut a = [T::zero(); 16 * EAPF_DOF];
        for (chunk, p) in a.chunks_exact_mut(16).zip(m.data.link_poses().iter()) {
            chunk.copy_from_slice(&pose16(p));
        }
        out.put(a)
    })
}

pub(crate) fn jacobian<T: Prec>(
    m: *mut EapfModel<T>,
    q: *const T,
    q_len: usize,
    jac: *mut T,
    jac_len: usize,
) -> eapf_status_t {
    guard(|| {
        let m = handle(m)?;
        let q = read_q(q, q_len)?;
        let out = Out::<T, { 6 * EAPF_DOF }>::new(jac, jac_len)?;
        let j = ee_jacobian(&m.model, &mut m.data, &q)?;
        out.put(row_major::<T, 6, EAPF_DOF, { 6 * EAPF_DOF }>(&j))
    })
}

pub(crate) fn point_jac<T: Prec>(
    m: *mut EapfModel<T>,
    q: *const T,
    q_len: usize,
    link: usize,
    point: *const T,
    point_len: usize,
    position: *mut T,
    position_len: usize,
    jac: *mut T,
    jac_len: usize,
) -> eapf_status_t {
    guard(|| {
        let m = handle(m)?;
        let q = read_q(q, q_len)?;
        if link >= EAPF_DOF {
            return Err(EAPF_ERR_OUT_OF_RANGE);
        }
        let p = read_v3(point, point_len)?;
        let pos_out = out_opt::<T, 3>(position, position_len)?;
        let jac_out = Out::<T, { 3 * EAPF_DOF }>::new(jac, jac_len)?;
        let (pw, j) = point_jacobian(&m.model, &mut m.data, &q, link, &p)?;
        // Both results validated before either is written.
        let pos = ready_opt(pos_out, pw.into())?;
        let jac = jac_out.ready(row_major::<T, 3, EAPF_DOF, { 3 * EAPF_DOF }>(&j))?;
        write_opt(pos);
        jac.write();
        Ok(())
    })
}

pub(crate) fn mass_matrix<T: Prec>(
    m: *mut EapfModel<T>,
    q: *const T,
    q_len: usize,
    mm: *mut T,
    mm_len: usize,
) -> eapf_status_t {
    guard(|| {
        let m = handle(m)?;
        let q = read_q(q, q_len)?;
        let out = Out::<T, { EAPF_DOF * EAPF_DOF }>::new(mm, mm_len)?;
        let mat = eapf_core::mass_matrix(&m.model, &mut m.data, &q)?;
        out.put(row_major::<T, EAPF_DOF, EAPF_DOF, { EAPF_DOF * EAPF_DOF }>(
            &mat,
        ))
    })
}

/// Which joint-space dynamics quantity [`dyn_vec`] computes.
#[derive(Clone, Copy)]
pub(crate) enum DynKind {
    Nle,
    Gravity,
    Coriolis,
    Inverse,
    Forward,
}

/// `out = f(q, qd, x)` for the joint-vector dynamics functions (`qd`/`x`
/// unused by some: then they are not read).
pub(crate) fn dyn_vec<T: Prec>(
    kind: DynKind,
    m: *mut EapfModel<T>,
    q: *const T,
    q_len: usize,
    qd: *const T,
    qd_len: usize,
    x: *const T,
    x_len: usize,
    out: *mut T,
    out_len: usize,
) -> eapf_status_t {
    guard(|| {
        let m = handle(m)?;
        let q = read_q(q, q_len)?;
        let qd = match kind {
            DynKind::Gravity => SVector::zeros(),
            _ => read_q(qd, qd_len)?,
        };
        let x = match kind {
            DynKind::Inverse | DynKind::Forward => read_q(x, x_len)?,
            _ => SVector::zeros(),
        };
        let o = Out::<T, EAPF_DOF>::new(out, out_len)?;
        let (model, data) = (&m.model, &mut m.data);
        let v = match kind {
            DynKind::Nle => eapf_core::nonlinear_effects(model, data, &q, &qd)?,
            DynKind::Gravity => eapf_core::gravity_torque(model, data, &q)?,
            DynKind::Coriolis => eapf_core::coriolis_torque(model, data, &q, &qd)?,
            DynKind::Inverse => eapf_core::rnea(model, data, &q, &qd, &x)?,
            DynKind::Forward => eapf_core::forward_dynamics(model, data, &q, &qd, &x)?,
        };
        o.put(v.into())
    })
}

pub(crate) fn energy_value<T: Prec>(
    kinetic: bool,
    m: *mut EapfModel<T>,
    q: *const T,
    q_len: usize,
    qd: *const T,
    qd_len: usize,
    out: *mut T,
) -> eapf_status_t {
    guard(|| {
        let m = handle(m)?;
        let q = read_q(q, q_len)?;
        let qd = if kinetic {
            read_q(qd, qd_len)?
        } else {
            SVector::zeros()
        };
        let o = OutOne::new(out)?;
        let e = if kinetic {
            eapf_core::kinetic_energy(&m.model, &mut m.data, &q, &qd)?
        } else {
            eapf_core::potential_energy(&m.model, &mut m.data, &q)?
        };
        finite_result(&[e])?;
        o.put(e);
        Ok(())
    })
}

/// Validates a C payload (NaN/infinity first, then mass, centre, inertia, as
/// `eapf_model_init` does for links) and adds it to the model's last link.
pub(crate) fn add_payload<T: Prec>(
    m: *mut EapfModel<T>,
    payload: *const EapfPayload<T>,
) -> eapf_status_t {
    guard(|| {
        let state = handle(m)?;
        let p = read_struct(payload)?;
        all_finite(&[p.mass])?;
        all_finite(&p.com)?;
        all_finite(&p.inertia)?;
        check(
            p.mass >= T::zero() && p.mass <= T::lit(EAPF_MAX_LINK_MASS),
            EAPF_ERR_MASS,
        )?;
        check(
            norm3(&p.com) <= T::lit(EAPF_MAX_LENGTH),
            EAPF_ERR_OUT_OF_RANGE,
        )?;
        let zero = p.inertia.iter().all(|x| *x == T::zero());
        check(zero || inertia_ok(p.mass, &p.inertia), EAPF_ERR_INERTIA)?;
        let payload = Payload {
            mass: p.mass,
            com: Vector3::from(p.com),
            inertia: matrix3(&p.inertia),
        };
        // A new state: the cached results of the old model are dropped.
        *state = state_of(state.model.with_payload(&payload)?);
        Ok(())
    })
}

// ===================================================================== exports (double)
// Every `#[no_mangle]` function below has a `float` twin in `src/float/model.rs`,
// generated by `ffi/gen`.

/// Storage a model handle needs: `*size` bytes aligned to `*align`.
#[no_mangle]
pub unsafe extern "C" fn eapf_model_storage(size: *mut usize, align: *mut usize) -> eapf_status_t {
    guard(|| storage_of::<eapf_model_t>(size, align))
}

/// Fills `params` with the Kinova Gen3 7-DOF (no vision module, no gripper):
/// Kinova's modified-DH table, inertials and the real joint limits
/// (`eapf_core::gen3`, sources named there).
#[no_mangle]
pub unsafe extern "C" fn eapf_arm_params_gen3(params: *mut eapf_arm_params_t) -> eapf_status_t {
    arm_params_gen3(params)
}

/// Builds the Kinova Gen3 model in caller storage (`storage_size` bytes, see
/// `eapf_model_storage`); the handle goes to `*model`. End it with
/// `eapf_model_deinit`.
#[no_mangle]
pub unsafe extern "C" fn eapf_model_init_gen3(
    storage: *mut c_void,
    storage_size: usize,
    model: *mut *mut eapf_model_t,
) -> eapf_status_t {
    guard(|| init_in(storage, storage_size, model, || Ok(state_of(gen3()))))
}

/// Builds a model from `params` in caller storage, validated field by field
/// (see `eapf_arm_params_t`): `EAPF_ERR_NON_FINITE` (NaN anywhere, infinity
/// outside the position limits), `EAPF_ERR_MASS`, `EAPF_ERR_INERTIA`,
/// `EAPF_ERR_OUT_OF_RANGE` (a length, angle or gravity beyond its bound, a
/// transform that is not a rotation plus translation, lower ≥ upper, a
/// velocity or effort limit ≤ 0).
#[no_mangle]
pub unsafe extern "C" fn eapf_model_init(
    storage: *mut c_void,
    storage_size: usize,
    params: *const eapf_arm_params_t,
    model: *mut *mut eapf_model_t,
) -> eapf_status_t {
    guard(|| init_in(storage, storage_size, model, || make_from(params)))
}

/// Ends a handle made by `eapf_model_init*` (the storage may then be reused).
/// `EAPF_ERR_INVALID_STATE` for a heap handle (use `eapf_model_free`).
#[no_mangle]
pub unsafe extern "C" fn eapf_model_deinit(model: *mut eapf_model_t) -> eapf_status_t {
    guard(|| deinit(model))
}

/// Adds `payload` (mass, centre of mass and inertia in the end-effector frame)
/// to the model's last link: its inertial parameters become those of the
/// combined rigid body. Cumulative (two calls add two payloads); build the
/// model again to remove it. Checks as `eapf_model_init` does for links:
/// `EAPF_ERR_NON_FINITE`, `EAPF_ERR_MASS` (negative or beyond
/// `EAPF_MAX_LINK_MASS`), `EAPF_ERR_OUT_OF_RANGE` (centre beyond
/// `EAPF_MAX_LENGTH`), `EAPF_ERR_INERTIA` (neither zero nor a rigid body's,
/// or inertia without mass); on error the model is unchanged.
#[no_mangle]
pub unsafe extern "C" fn eapf_model_add_payload(
    model: *mut eapf_model_t,
    payload: *const eapf_payload_t,
) -> eapf_status_t {
    add_payload(model, payload)
}

/// Heap version of `eapf_model_init_gen3` (std builds only); free with `eapf_model_free`.
#[cfg(feature = "std")]
#[no_mangle]
pub unsafe extern "C" fn eapf_model_new_gen3(model: *mut *mut eapf_model_t) -> eapf_status_t {
    guard(|| new_boxed(model, || Ok(state_of(gen3()))))
}

/// Heap version of `eapf_model_init` (std builds only); free with `eapf_model_free`.
#[cfg(feature = "std")]
#[no_mangle]
pub unsafe extern "C" fn eapf_model_new(
    params: *const eapf_arm_params_t,
    model: *mut *mut eapf_model_t,
) -> eapf_status_t {
    guard(|| new_boxed(model, || make_from(params)))
}

/// Frees a handle made by `eapf_model_new*` (std builds only); the pointer
/// is then dangling (see "Handles" at the top).
/// `EAPF_ERR_INVALID_STATE` for a handle in caller storage.
#[cfg(feature = "std")]
#[no_mangle]
pub unsafe extern "C" fn eapf_model_free(model: *mut eapf_model_t) -> eapf_status_t {
    guard(|| free_boxed(model))
}

/// The model's parameters (as validated; the Gen3's continuous joints have
/// ±INFINITY position limits).
#[no_mangle]
pub unsafe extern "C" fn eapf_model_params(
    model: *const eapf_model_t,
    params: *mut eapf_arm_params_t,
) -> eapf_status_t {
    model_params(model, params)
}

/// Forward kinematics: the end-effector pose in the base frame for joint
/// angles `q` (rad, 7), a 4×4 homogeneous transform, row-major (`pose_len` 16).
#[no_mangle]
pub unsafe extern "C" fn eapf_model_ee_pose(
    model: *mut eapf_model_t,
    q: *const f64,
    q_len: usize,
    pose: *mut f64,
    pose_len: usize,
) -> eapf_status_t {
    ee_pose(model, q, q_len, pose, pose_len)
}

/// Base-frame poses of the 7 link DH frames for `q`: 7 row-major 4×4
/// transforms one after the other (`poses_len` 112); link `i` is DH frame `i+1`.
#[no_mangle]
pub unsafe extern "C" fn eapf_model_link_poses(
    model: *mut eapf_model_t,
    q: *const f64,
    q_len: usize,
    poses: *mut f64,
    poses_len: usize,
) -> eapf_status_t {
    link_poses(model, q, q_len, poses, poses_len)
}

/// Geometric Jacobian of the end effector, 6×7 row-major (`jac_len` 42):
/// rows `vx vy vz wx wy wz` (linear velocity of the end-effector origin in
/// m/s, then angular velocity in rad/s, base-frame axes) per unit `q̇`.
#[no_mangle]
pub unsafe extern "C" fn eapf_model_ee_jacobian(
    model: *mut eapf_model_t,
    q: *const f64,
    q_len: usize,
    jac: *mut f64,
    jac_len: usize,
) -> eapf_status_t {
    jacobian(model, q, q_len, jac, jac_len)
}

/// Position Jacobian, 3×7 row-major (`jac_len` 21, base-frame axes), of the
/// point `point` (m, 3, in the DH frame of 0-based link `link` < 7) fixed on
/// that link; columns of later joints are zero. `position` (3, optional: NULL
/// skips it) receives the point's base-frame position, m.
#[no_mangle]
pub unsafe extern "C" fn eapf_model_point_jacobian(
    model: *mut eapf_model_t,
    q: *const f64,
    q_len: usize,
    link: usize,
    point: *const f64,
    point_len: usize,
    position: *mut f64,
    position_len: usize,
    jac: *mut f64,
    jac_len: usize,
) -> eapf_status_t {
    point_jac(
        model,
        q,
        q_len,
        link,
        point,
        point_len,
        position,
        position_len,
        jac,
        jac_len,
    )
}

/// Joint-space mass matrix `M(q)`, kg·m², 7×7 (`mass_len` 49; symmetric, so
/// row- and column-major agree).
#[no_mangle]
pub unsafe extern "C" fn eapf_model_mass_matrix(
    model: *mut eapf_model_t,
    q: *const f64,
    q_len: usize,
    mass: *mut f64,
    mass_len: usize,
) -> eapf_status_t {
    mass_matrix(model, q, q_len, mass, mass_len)
}

/// Nonlinear effects `C(q, q̇) q̇ + G(q)`, N·m (7), for `q` (rad) and `qd` (rad/s).
#[no_mangle]
pub unsafe extern "C" fn eapf_model_nonlinear_effects(
    model: *mut eapf_model_t,
    q: *const f64,
    q_len: usize,
    qd: *const f64,
    qd_len: usize,
    tau: *mut f64,
    tau_len: usize,
) -> eapf_status_t {
    dyn_vec(
        DynKind::Nle,
        model,
        q,
        q_len,
        qd,
        qd_len,
        core::ptr::null(),
        0,
        tau,
        tau_len,
    )
}

/// Gravity torque `G(q)`, N·m (7).
#[no_mangle]
pub unsafe extern "C" fn eapf_model_gravity_torque(
    model: *mut eapf_model_t,
    q: *const f64,
    q_len: usize,
    tau: *mut f64,
    tau_len: usize,
) -> eapf_status_t {
    dyn_vec(
        DynKind::Gravity,
        model,
        q,
        q_len,
        core::ptr::null(),
        0,
        core::ptr::null(),
        0,
        tau,
        tau_len,
    )
}

/// Coriolis and centrifugal torque `C(q, q̇) q̇` (gravity excluded), N·m (7).
#[no_mangle]
pub unsafe extern "C" fn eapf_model_coriolis_torque(
    model: *mut eapf_model_t,
    q: *const f64,
    q_len: usize,
    qd: *const f64,
    qd_len: usize,
    tau: *mut f64,
    tau_len: usize,
) -> eapf_status_t {
    dyn_vec(
        DynKind::Coriolis,
        model,
        q,
        q_len,
        qd,
        qd_len,
        core::ptr::null(),
        0,
        tau,
        tau_len,
    )
}

/// Inverse dynamics by recursive Newton–Euler (RNEA): `τ = M q̈ + C q̇ + G`,
/// N·m (7), for `q` (rad), `qd` (rad/s), `qdd` (rad/s²).
#[no_mangle]
pub unsafe extern "C" fn eapf_model_inverse_dynamics(
    model: *mut eapf_model_t,
    q: *const f64,
    q_len: usize,
    qd: *const f64,
    qd_len: usize,
    qdd: *const f64,
    qdd_len: usize,
    tau: *mut f64,
    tau_len: usize,
) -> eapf_status_t {
    dyn_vec(
        DynKind::Inverse,
        model,
        q,
        q_len,
        qd,
        qd_len,
        qdd,
        qdd_len,
        tau,
        tau_len,
    )
}

/// Forward dynamics `q̈ = M⁻¹ (τ − C q̇ − G)`, rad/s² (7), for `q` (rad), `qd`
/// (rad/s) and joint torques `tau` (N·m).
#[no_mangle]
pub unsafe extern "C" fn eapf_model_forward_dynamics(
    model: *mut eapf_model_t,
    q: *const f64,
    q_len: usize,
    qd: *const f64,
    qd_len: usize,
    tau: *const f64,
    tau_len: usize,
    qdd: *mut f64,
    qdd_len: usize,
) -> eapf_status_t {
    dyn_vec(
        DynKind::Forward,
        model,
        q,
        q_len,
        qd,
        qd_len,
        tau,
        tau_len,
        qdd,
        qdd_len,
    )
}

/// Kinetic energy `½ q̇ᵀ M q̇`, J.
#[no_mangle]
pub unsafe extern "C" fn eapf_model_kinetic_energy(
    model: *mut eapf_model_t,
    q: *const f64,
    q_len: usize,
    qd: *const f64,
    qd_len: usize,
    energy: *mut f64,
) -> eapf_status_t {
    energy_value(true, model, q, q_len, qd, qd_len, energy)
}

/// Potential energy in the model's gravity field, J (`−Σ mᵢ gᵀ cᵢ`, zero
/// with the centres of mass at the base origin).
#[no_mangle]
pub unsafe extern "C" fn eapf_model_potential_energy(
    model: *mut eapf_model_t,
    q: *const f64,
    q_len: usize,
    energy: *mut f64,
) -> eapf_status_t {
    energy_value(false, model, q, q_len, core::ptr::null(), 0, energy)
}

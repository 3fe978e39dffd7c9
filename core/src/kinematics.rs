//! Forward kinematics and Jacobians (modified DH), and the reusable workspace
//! [`ArmData`] every computation writes into.
//!
//! Frames: link `i` (0-based) carries modified-DH frame `i+1` of the paper.
//! World quantities are expressed in the base frame and include the model's base
//! transform.

use crate::error::Error;
use crate::model::ArmModel;
use crate::scalar::Real;
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

/// A rigid transform: rotation `rot` (columns are the frame's axes in the
/// parent frame) and translation `pos` (m, the frame's origin in the parent).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose<T: Real> {
    /// Rotation matrix (orthonormal, det +1).
    pub rot: Matrix3<T>,
    /// Origin, m.
    pub pos: Vector3<T>,
}

impl<T: Real> Pose<T> {
    /// The identity transform.
    pub fn identity() -> Self {
        Self {
            rot: Matrix3::identity(),
            pos: Vector3::zeros(),
        }
    }
    /// `self · other` (apply `other` first, then `self`).
    pub fn compose(&self, other: &Pose<T>) -> Pose<T> {
        Pose {
            rot: self.rot * other.rot,
            pos: self.rot * other.pos + self.pos,
        }
    }
    /// Maps a point given in this frame into the parent frame.
    pub fn transform_point(&self, p: &Vector3<T>) -> Vector3<T> {
        self.rot * p + self.pos
    }
    /// The inverse transform.
    pub fn inverse(&self) -> Pose<T> {
        let rt = self.rot.transpose();
        Pose {
            rot: rt,
            pos: -(rt * self.pos),
        }
    }
    /// The 4×4 homogeneous matrix, row-major.
    pub fn to_homogeneous(&self) -> [[T; 4]; 4] {
        let r = &self.rot;
        let p = &self.pos;
        let (z, o) = (T::zero(), T::one());
        [
            [r[(0, 0)], r[(0, 1)], r[(0, 2)], p[0]],
            [r[(1, 0)], r[(1, 1)], r[(1, 2)], p[1]],
            [r[(2, 0)], r[(2, 1)], r[(2, 2)], p[2]],
            [z, z, z, o],
        ]
    }
}

/// The third column (z axis) of a rotation. Built element-wise: nalgebra's
/// `column(..).into_owned()` keeps a panic path in optimised firmware builds.
#[inline(always)]
pub(crate) fn axis_z<T: Real>(r: &Matrix3<T>) -> Vector3<T> {
    Vector3::new(r[(0, 2)], r[(1, 2)], r[(2, 2)])
}

/// The kind of a link twist `α` (modified DH): right angles rotate by
/// swapping and negating axes, with no arithmetic. Derived once in the model
/// from the exact sines and cosines of [`twist_sin_cos`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Twist {
    /// α = 0.
    Zero,
    /// α = ±π.
    Pi,
    /// α = +π/2.
    PlusHalfPi,
    /// α = −π/2.
    MinusHalfPi,
    /// Any other angle.
    General,
}

impl Twist {
    /// The kind of a twist with sine `s` and cosine `c`.
    pub(crate) fn of<T: Real>(s: T, c: T) -> Self {
        let (z, o) = (T::zero(), T::one());
        if s == z && c == o {
            Twist::Zero
        } else if s == z && c == -o {
            Twist::Pi
        } else if c == z && s == o {
            Twist::PlusHalfPi
        } else if c == z && s == -o {
            Twist::MinusHalfPi
        } else {
            Twist::General
        }
    }
}

/// `(sin α, cos α)` of a DH twist, exact for the representations of 0, ±π/2
/// and ±π in `T` (the right angles a DH table means; `sin_cos` of the rounded
/// π/2 would give a cosine of 6e-17 in f64, −4e-8 in f32).
pub(crate) fn twist_sin_cos<T: Real>(alpha: T) -> (T, T) {
    let (z, o) = (T::zero(), T::one());
    let half_pi = T::frac_pi_2();
    if alpha == z {
        (z, o)
    } else if alpha == half_pi {
        (o, z)
    } else if alpha == -half_pi {
        (-o, z)
    } else if alpha == T::pi() || alpha == -T::pi() {
        (z, -o)
    } else {
        alpha.sin_cos()
    }
}

/// The rotation `R_i = Rx(α_{i−1}) Rz(q_i + θ_i)` of link frame `i` in frame
/// `i − 1` for the cached joint angle, applied without forming the matrix.
#[derive(Debug, Clone, Copy)]
pub(crate) struct JointRotation<T: Real> {
    twist: Twist,
    sa: T,
    ca: T,
    st: T,
    ct: T,
}

impl<T: Real> JointRotation<T> {
    /// `R_i v`: a vector of frame `i` expressed in frame `i − 1`.
    #[inline(always)]
    pub(crate) fn in_parent(&self, v: &Vector3<T>) -> Vector3<T> {
        let [r] = self.in_parent_all([v]);
        r
    }
    /// `R_i v` for several vectors (one dispatch on the twist kind).
    #[inline(always)]
    pub(crate) fn in_parent_all<const K: usize>(&self, v: [&Vector3<T>; K]) -> [Vector3<T>; K] {
        let (st, ct) = (self.st, self.ct);
        // Rz(θ) v = (cθ v0 − sθ v1, sθ v0 + cθ v1, v2), then Rx(α).
        let w = v.map(|v| (ct * v[0] - st * v[1], st * v[0] + ct * v[1], v[2]));
        let (sa, ca) = (self.sa, self.ca);
        match self.twist {
            Twist::Zero => w.map(|(w0, w1, w2)| Vector3::new(w0, w1, w2)),
            Twist::Pi => w.map(|(w0, w1, w2)| Vector3::new(w0, -w1, -w2)),
            Twist::PlusHalfPi => w.map(|(w0, w1, w2)| Vector3::new(w0, -w2, w1)),
            Twist::MinusHalfPi => w.map(|(w0, w1, w2)| Vector3::new(w0, w2, -w1)),
            Twist::General => {
                w.map(|(w0, w1, w2)| Vector3::new(w0, ca * w1 - sa * w2, sa * w1 + ca * w2))
            }
        }
    }
    /// `R_iᵀ v`: a vector of frame `i − 1` expressed in frame `i`.
    #[inline(always)]
    pub(crate) fn in_child(&self, v: &Vector3<T>) -> Vector3<T> {
        let [r] = self.in_child_all([v]);
        r
    }
    /// `R_iᵀ v` for several vectors (one dispatch on the twist kind).
    #[inline(always)]
    pub(crate) fn in_child_all<const K: usize>(&self, v: [&Vector3<T>; K]) -> [Vector3<T>; K] {
        let (sa, ca) = (self.sa, self.ca);
        // Rx(α)ᵀ v, then Rz(θ)ᵀ w = (cθ w0 + sθ w1, cθ w1 − sθ w0, w2).
        let w = match self.twist {
            Twist::Zero => v.map(|v| (v[0], v[1], v[2])),
            Twist::Pi => v.map(|v| (v[0], -v[1], -v[2])),
            Twist::PlusHalfPi => v.map(|v| (v[0], v[2], -v[1])),
            Twist::MinusHalfPi => v.map(|v| (v[0], -v[2], v[1])),
            Twist::General => v.map(|v| (v[0], ca * v[1] + sa * v[2], ca * v[2] - sa * v[1])),
        };
        let (st, ct) = (self.st, self.ct);
        w.map(|(w0, w1, w2)| Vector3::new(ct * w0 + st * w1, ct * w1 - st * w0, w2))
    }
    /// `(cos, sin)` of the joint angle `q_i + θ_i`.
    #[inline(always)]
    pub(crate) fn joint_cos_sin(&self) -> (T, T) {
        (self.ct, self.st)
    }
    /// The twist's kind, sine and cosine.
    #[inline(always)]
    pub(crate) fn twist(&self) -> (Twist, T, T) {
        (self.twist, self.sa, self.ca)
    }
}

/// The scratch workspace of one arm: kinematics cache and dynamics temporaries.
/// Create one per model with [`ArmData::new`] and reuse it; nothing allocates.
///
/// Two levels are cached for the joint angles `q` last given: the sines and
/// cosines of the joint angles (all that the torque and mass-matrix
/// recursions need, in link frames), and the link and end-effector poses in
/// the base frame (forward kinematics, Jacobians, potential energy, capsule
/// placement). The pose accessors report the last poses computed: a call that
/// needs only joint-frame quantities ([`crate::rnea`], [`crate::mass_matrix`],
/// [`crate::forward_dynamics`], …) leaves them as they were.
#[derive(Debug, Clone)]
pub struct ArmData<T: Real, const N: usize> {
    /// Joint angles of the cached kinematics, rad.
    pub(crate) q: SVector<T, N>,
    /// `sin_theta`, `cos_theta` hold the angles `q`.
    pub(crate) trig_valid: bool,
    /// `world` and `ee` hold the poses at `q` (implies `trig_valid`).
    pub(crate) valid: bool,
    /// sin/cos of (q_i + theta_offset_i).
    pub(crate) sin_theta: [T; N],
    pub(crate) cos_theta: [T; N],
    /// Pose of link frame i in the base frame.
    pub(crate) world: [Pose<T>; N],
    /// Pose of the end effector in the base frame.
    pub(crate) ee: Pose<T>,
    // Recursive Newton–Euler temporaries, link frames: force and moment about
    // the frame origin of each link's own motion.
    pub(crate) force: [Vector3<T>; N],
    pub(crate) moment: [Vector3<T>; N],
    // Composite-rigid-body temporaries, link frame i: momentum and angular
    // momentum (about the frame origin) of composite i (links i..N−1) for
    // q̇_i = 1.
    pub(crate) crba_momentum: [Vector3<T>; N],
    pub(crate) crba_angular: [Vector3<T>; N],
}

impl<T: Real, const N: usize> Default for ArmData<T, N> {
    fn default() -> Self {
        Self::new()
    }
}

impl<T: Real, const N: usize> ArmData<T, N> {
    /// A fresh workspace (no kinematics cached).
    pub fn new() -> Self {
        let z3 = Vector3::zeros();
        Self {
            q: SVector::zeros(),
            trig_valid: false,
            valid: false,
            sin_theta: [T::zero(); N],
            cos_theta: [T::zero(); N],
            world: [Pose::identity(); N],
            ee: Pose::identity(),
            force: [z3; N],
            moment: [z3; N],
            crba_momentum: [z3; N],
            crba_angular: [z3; N],
        }
    }

    /// Joint angles of the cached link poses, if any, rad.
    pub fn cached_q(&self) -> Option<&SVector<T, N>> {
        self.valid.then_some(&self.q)
    }
    /// Pose of link `i`'s DH frame (0-based link, paper's frame `i+1`) in the base
    /// frame, from the last kinematics computed. Out-of-range `i` gives `None`.
    pub fn link_pose(&self, i: usize) -> Option<&Pose<T>> {
        self.world.get(i)
    }
    /// All link frame poses in the base frame.
    pub fn link_poses(&self) -> &[Pose<T>; N] {
        &self.world
    }
    /// End-effector pose in the base frame, from the last kinematics computed.
    pub fn ee_pose(&self) -> &Pose<T> {
        &self.ee
    }
    /// Joint `i`'s rotation axis (z of link frame i) in the base frame.
    pub fn joint_axis(&self, i: usize) -> Option<Vector3<T>> {
        self.world.get(i).map(|p| axis_z(&p.rot))
    }
    /// Forgets the cached kinematics (the next call recomputes them).
    pub fn invalidate(&mut self) {
        self.valid = false;
        self.trig_valid = false;
    }

    /// The rotation of link frame `i` in frame `i − 1` at the cached angles
    /// (`i < N`).
    #[inline(always)]
    pub(crate) fn joint_rotation(&self, model: &ArmModel<T, N>, i: usize) -> JointRotation<T> {
        JointRotation {
            twist: model.twist[i],
            sa: model.sin_alpha[i],
            ca: model.cos_alpha[i],
            st: self.sin_theta[i],
            ct: self.cos_theta[i],
        }
    }
}

/// Makes sure `data` holds the sines and cosines of the joint angles `q`
/// (recomputed only when `q` differs bitwise from the cached angles). The
/// link poses are then those of an earlier call.
#[inline]
pub(crate) fn ensure_joint_trig<T: Real, const N: usize>(
    model: &ArmModel<T, N>,
    data: &mut ArmData<T, N>,
    q: &SVector<T, N>,
) -> Result<(), Error> {
    if data.trig_valid && data.q == *q {
        return Ok(());
    }
    model.check_state(q, "joint positions q")?;
    let dh = model.dh();
    for i in 0..N {
        let (st, ct) = (q[i] + dh[i].theta_offset).fast_sin_cos();
        data.sin_theta[i] = st;
        data.cos_theta[i] = ct;
    }
    data.q = *q;
    data.trig_valid = true;
    data.valid = false;
    Ok(())
}

/// Makes sure `data` holds the kinematics of `q` (joint sines and cosines, link
/// and end-effector poses): recomputes only what is not cached for `q`.
#[inline]
#[allow(clippy::needless_range_loop)] // index loops read like the formulas
pub(crate) fn ensure_kinematics<T: Real, const N: usize>(
    model: &ArmModel<T, N>,
    data: &mut ArmData<T, N>,
    q: &SVector<T, N>,
) -> Result<(), Error> {
    if data.valid && data.q == *q {
        return Ok(());
    }
    ensure_joint_trig(model, data, q)?;
    let dh = model.dh();
    let base = model.base();
    let r = &base.rot;
    // Columns of the previous frame's rotation (world axes) and its origin.
    let mut x = Vector3::new(r[(0, 0)], r[(1, 0)], r[(2, 0)]);
    let mut y = Vector3::new(r[(0, 1)], r[(1, 1)], r[(2, 1)]);
    let mut z = Vector3::new(r[(0, 2)], r[(1, 2)], r[(2, 2)]);
    let mut pos = base.pos;
    for i in 0..N {
        let (st, ct) = (data.sin_theta[i], data.cos_theta[i]);
        // R_i = R_{i−1} Rx(α) Rz(θ): Rx(α) turns (y, z) into u = R·(0, cα, sα)
        // and z' = R·(0, −sα, cα); Rz(θ) then turns (x, u) into
        // x' = cθ x + sθ u, y' = cθ u − sθ x. The origin moves by a along
        // the old x and d along the new z.
        let (u, zn) = match model.twist[i] {
            Twist::Zero => (y, z),
            Twist::Pi => (-y, -z),
            Twist::PlusHalfPi => (z, -y),
            Twist::MinusHalfPi => (-z, y),
            Twist::General => {
                let (sa, ca) = (model.sin_alpha[i], model.cos_alpha[i]);
                (y * ca + z * sa, z * ca - y * sa)
            }
        };
        let (a, d) = (dh[i].a, dh[i].d);
        if a != T::zero() {
            pos += x * a;
        }
        pos += zn * d;
        let xn = x * ct + u * st;
        y = u * ct - x * st;
        x = xn;
        z = zn;
        data.world[i] = Pose {
            rot: Matrix3::from_columns(&[x, y, z]),
            pos,
        };
    }
    let last = Pose {
        rot: Matrix3::from_columns(&[x, y, z]),
        pos,
    };
    data.ee = last.compose(model.tool());
    data.valid = true;
    Ok(())
}

/// Forward kinematics of every link frame and the end effector for `q` (rad),
/// written into `data`. Returns the end-effector pose in the base frame.
///
/// # Errors
/// [`Error::NonFinite`] when `q` holds NaN or infinity (`data` is then left
/// without valid kinematics).
pub fn forward_kinematics<'a, T: Real, const N: usize>(
    model: &ArmModel<T, N>,
    data: &'a mut ArmData<T, N>,
    q: &SVector<T, N>,
) -> Result<&'a Pose<T>, Error> {
    if let Err(e) = ensure_kinematics(model, data, q) {
        data.valid = false;
        return Err(e);
    }
    Ok(&data.ee)
}

/// Geometric Jacobian (6×N, rows `[v; ω]`, base-frame axes) of the end-effector
/// origin at `q`: `ẋ = J q̇` with `v` the end-effector origin velocity (m/s) and
/// `ω` the angular velocity (rad/s).
pub fn ee_jacobian<T: Real, const N: usize>(
    model: &ArmModel<T, N>,
    data: &mut ArmData<T, N>,
    q: &SVector<T, N>,
) -> Result<SMatrix<T, 6, N>, Error> {
    ensure_kinematics(model, data, q)?;
    let pe = data.ee.pos;
    let mut j = SMatrix::<T, 6, N>::zeros();
    for i in 0..N {
        let z = axis_z(&data.world[i].rot);
        let v = z.cross(&(pe - data.world[i].pos));
        j.fixed_view_mut::<3, 1>(0, i).copy_from(&v);
        j.fixed_view_mut::<3, 1>(3, i).copy_from(&z);
    }
    Ok(j)
}

/// Position Jacobian (3×N, base-frame axes) of a point fixed on link `link`
/// (0-based), given in that link's DH frame (m). Columns of joints after `link`
/// are zero. Returns the point's base-frame position and the Jacobian.
///
/// # Errors
/// [`Error::OutOfRange`] for `link ≥ N`; [`Error::NonFinite`] for NaN input.
pub fn point_jacobian<T: Real, const N: usize>(
    model: &ArmModel<T, N>,
    data: &mut ArmData<T, N>,
    q: &SVector<T, N>,
    link: usize,
    point_in_link: &Vector3<T>,
) -> Result<(Vector3<T>, SMatrix<T, 3, N>), Error> {
    if link >= N {
        return Err(Error::OutOfRange("link index"));
    }
    if !point_in_link.iter().all(|x| x.finite()) {
        return Err(Error::NonFinite("point on link"));
    }
    ensure_kinematics(model, data, q)?;
    let p = data.world[link].transform_point(point_in_link);
    let mut j = SMatrix::<T, 3, N>::zeros();
    for i in 0..=link {
        let z = axis_z(&data.world[i].rot);
        j.set_column(i, &z.cross(&(p - data.world[i].pos)));
    }
    Ok((p, j))
}

/// Position Jacobian of a point given by its base-frame position `p_world`
/// (m), considered fixed on link `link` at the cached configuration. Requires
/// the kinematics of `q` (computed if not cached).
pub fn point_jacobian_world<T: Real, const N: usize>(
    model: &ArmModel<T, N>,
    data: &mut ArmData<T, N>,
    q: &SVector<T, N>,
    link: usize,
    p_world: &Vector3<T>,
) -> Result<SMatrix<T, 3, N>, Error> {
    if link >= N {
        return Err(Error::OutOfRange("link index"));
    }
    if !p_world.iter().all(|x| x.finite()) {
        return Err(Error::NonFinite("point"));
    }
    ensure_kinematics(model, data, q)?;
    let mut j = SMatrix::<T, 3, N>::zeros();
    for i in 0..=link {
        let z = axis_z(&data.world[i].rot);
        j.set_column(i, &z.cross(&(p_world - data.world[i].pos)));
    }
    Ok(j)
}

/// The spatial Jacobian of every joint (6×N, base frame, Pinocchio's
/// `computeJointJacobians` in its `WORLD` convention): column `i` is the twist
/// `[p_i × z_i; z_i]` of a unit rate of joint `i` (linear part: the velocity of
/// the body point at the base origin, m/s; angular part: rad/s). The position
/// Jacobian of a point `x` (base frame, m) fixed on link `k` is, for `i ≤ k`,
/// `J_v[:, i] = J[0..3, i] + J[3..6, i] × x` (zero for `i > k`), so this one
/// matrix answers every point of every link.
pub fn joint_jacobians<T: Real, const N: usize>(
    model: &ArmModel<T, N>,
    data: &mut ArmData<T, N>,
    q: &SVector<T, N>,
) -> Result<SMatrix<T, 6, N>, Error> {
    ensure_kinematics(model, data, q)?;
    let mut j = SMatrix::<T, 6, N>::zeros();
    for i in 0..N {
        let z = axis_z(&data.world[i].rot);
        let v = data.world[i].pos.cross(&z);
        j.fixed_view_mut::<3, 1>(0, i).copy_from(&v);
        j.fixed_view_mut::<3, 1>(3, i).copy_from(&z);
    }
    Ok(j)
}

//! Rigid-body dynamics of the arm: `M(q) q̈ + C(q, q̇) q̇ + G(q) = τ` (the paper,
//! eq. (dynamics)).
//!
//! Inverse dynamics is the recursive Newton–Euler algorithm in link frames
//! (Craig, *Introduction to Robotics*, §6.5, modified DH), written about each
//! link frame's origin with the link's first moment of mass so no centre-of-mass
//! acceleration is formed. The mass matrix is the composite-rigid-body algorithm
//! (composites and their momenta in link frames). Both need only the joint
//! angles' sines and cosines, never the link poses, and apply each joint
//! rotation `Rx(α) Rz(θ)` without forming it (right-angle twists permute axes).
//! Forward dynamics solves `M q̈ = τ − (C q̇ + G)` by a fixed-size Cholesky
//! factorisation.

use crate::error::Error;
use crate::kinematics::{ensure_joint_trig, ensure_kinematics, ArmData, Twist};
use crate::model::ArmModel;
use crate::scalar::Real;
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

/// The inner RNEA, specialised at compile time: `VEL` includes the joint
/// velocities `qd`, `ACC` the accelerations `qdd`, `GRAV` the model's gravity
/// (an argument left out is read as zero and never touched). Assumes the
/// kinematics of `q` are cached in `data`.
fn rnea_inner<T: Real, const N: usize, const VEL: bool, const ACC: bool, const GRAV: bool>(
    model: &ArmModel<T, N>,
    data: &mut ArmData<T, N>,
    qd: &SVector<T, N>,
    qdd: &SVector<T, N>,
) -> SVector<T, N> {
    let mut w_prev = Vector3::<T>::zeros();
    let mut dw_prev = Vector3::<T>::zeros();
    let mut dv_prev = if GRAV {
        -model.gravity_frame0
    } else {
        Vector3::zeros()
    };
    // Outward: velocities and accelerations of each link frame, in that frame,
    // then the force and moment (about the frame origin) of the link's motion.
    for i in 0..N {
        let rot = data.joint_rotation(model, i);
        let p = &model.origin_in_parent[i];
        // Acceleration of frame i's origin, in frame i−1.
        let mut a_origin = dv_prev;
        if VEL || ACC {
            a_origin += dw_prev.cross(p);
        }
        if VEL {
            a_origin += w_prev.cross(&w_prev.cross(p));
        }
        // The previous frame's ω, α and this origin's acceleration in frame i.
        let [dv, mut dw, mut w] = if VEL {
            rot.in_child_all([&a_origin, &dw_prev, &w_prev])
        } else if ACC {
            let [dv, dw] = rot.in_child_all([&a_origin, &dw_prev]);
            [dv, dw, w_prev]
        } else {
            [rot.in_child(&a_origin), dw_prev, w_prev]
        };
        let m = model.links()[i].mass;
        let h = &model.first_moment[i];
        let io = &model.inertia_origin[i];
        // Newton–Euler about the frame origin: F = m a_o + α×h + ω×(ω×h),
        // N_o = I_o α + ω×(I_o ω) + h×a_o.
        let mut force = dv * m;
        let mut moment = h.cross(&dv);
        if VEL || ACC {
            if VEL {
                let qdi = qd[i];
                // (Rᵀω) × (q̇ z) = q̇ (w_y, −w_x, 0)
                dw[0] += w[1] * qdi;
                dw[1] -= w[0] * qdi;
                w[2] += qdi;
                force += w.cross(&w.cross(h));
                moment += w.cross(&(io * w));
                w_prev = w;
            }
            if ACC {
                dw[2] += qdd[i];
            }
            force += dw.cross(h);
            moment += io * dw;
            dw_prev = dw;
        }
        data.force[i] = force;
        data.moment[i] = moment;
        dv_prev = dv;
    }
    // Inward: forces and moments transmitted by each joint.
    let mut tau = SVector::<T, N>::zeros();
    let mut f_next = Vector3::<T>::zeros();
    let mut n_next = Vector3::<T>::zeros();
    for i in (0..N).rev() {
        let mut f = data.force[i];
        let mut n = data.moment[i];
        if i + 1 < N {
            let rot = data.joint_rotation(model, i + 1);
            let [fr, nr] = rot.in_parent_all([&f_next, &n_next]);
            f += fr;
            n += nr + model.origin_in_parent[i + 1].cross(&fr);
        }
        tau[i] = n[2];
        f_next = f;
        n_next = n;
    }
    tau
}

fn check<T: Real, const N: usize>(
    model: &ArmModel<T, N>,
    v: &SVector<T, N>,
    what: &'static str,
) -> Result<(), Error> {
    model.check_state(v, what)
}

fn check_out<T: Real, const N: usize>(
    v: SVector<T, N>,
    what: &'static str,
) -> Result<SVector<T, N>, Error> {
    if v.iter().all(|x| x.finite()) {
        Ok(v)
    } else {
        Err(Error::NumericalFailure(what))
    }
}

/// Inverse dynamics `τ = M(q) q̈ + C(q, q̇) q̇ + G(q)` (N·m) by recursive
/// Newton–Euler, for q (rad), q̇ (rad/s), q̈ (rad/s²).
///
/// # Errors
/// [`Error::NonFinite`] for NaN or infinite inputs.
pub fn rnea<T: Real, const N: usize>(
    model: &ArmModel<T, N>,
    data: &mut ArmData<T, N>,
    q: &SVector<T, N>,
    qd: &SVector<T, N>,
    qdd: &SVector<T, N>,
) -> Result<SVector<T, N>, Error> {
    check(model, qd, "joint velocities qd")?;
    check(model, qdd, "joint accelerations qdd")?;
    ensure_joint_trig(model, data, q)?;
    check_out(
        rnea_inner::<T, N, true, true, true>(model, data, qd, qdd),
        "rnea",
    )
}

/// Nonlinear effects `C(q, q̇) q̇ + G(q)` (N·m).
pub fn nonlinear_effects<T: Real, const N: usize>(
    model: &ArmModel<T, N>,
    data: &mut ArmData<T, N>,
    q: &SVector<T, N>,
    qd: &SVector<T, N>,
) -> Result<SVector<T, N>, Error> {
    check(model, qd, "joint velocities qd")?;
    ensure_joint_trig(model, data, q)?;
    check_out(
        rnea_inner::<T, N, true, false, true>(model, data, qd, qd),
        "nonlinear effects",
    )
}

/// Gravity torque `G(q)` (N·m).
pub fn gravity_torque<T: Real, const N: usize>(
    model: &ArmModel<T, N>,
    data: &mut ArmData<T, N>,
    q: &SVector<T, N>,
) -> Result<SVector<T, N>, Error> {
    ensure_joint_trig(model, data, q)?;
    let z = SVector::zeros();
    check_out(
        rnea_inner::<T, N, false, false, true>(model, data, &z, &z),
        "gravity torque",
    )
}

/// Coriolis and centrifugal torque `C(q, q̇) q̇` (N·m), gravity excluded.
pub fn coriolis_torque<T: Real, const N: usize>(
    model: &ArmModel<T, N>,
    data: &mut ArmData<T, N>,
    q: &SVector<T, N>,
    qd: &SVector<T, N>,
) -> Result<SVector<T, N>, Error> {
    check(model, qd, "joint velocities qd")?;
    ensure_joint_trig(model, data, q)?;
    check_out(
        rnea_inner::<T, N, true, false, false>(model, data, qd, qd),
        "coriolis torque",
    )
}

/// Joint-space mass matrix `M(q)` (kg·m², symmetric positive definite) by the
/// composite-rigid-body algorithm (in link frames).
pub fn mass_matrix<T: Real, const N: usize>(
    model: &ArmModel<T, N>,
    data: &mut ArmData<T, N>,
    q: &SVector<T, N>,
) -> Result<SMatrix<T, N, N>, Error> {
    ensure_joint_trig(model, data, q)?;
    let mut m = SMatrix::<T, N, N>::zeros();
    crba_inner(model, data, &mut m);
    // A sum is finite only if every term is (NaN and ±inf propagate).
    if m.as_slice().iter().fold(T::zero(), |a, x| a + *x).finite() {
        Ok(m)
    } else {
        Err(Error::NumericalFailure("mass matrix"))
    }
}

/// A symmetric 3×3 matrix (rotational inertia), six entries.
#[derive(Debug, Clone, Copy)]
struct Sym3<T> {
    xx: T,
    yy: T,
    zz: T,
    xy: T,
    xz: T,
    yz: T,
}

impl<T: Real> Sym3<T> {
    fn from_matrix(m: &Matrix3<T>) -> Self {
        Self {
            xx: m[(0, 0)],
            yy: m[(1, 1)],
            zz: m[(2, 2)],
            xy: m[(0, 1)],
            xz: m[(0, 2)],
            yz: m[(1, 2)],
        }
    }
    fn add(self, o: &Self) -> Self {
        Self {
            xx: self.xx + o.xx,
            yy: self.yy + o.yy,
            zz: self.zz + o.zz,
            xy: self.xy + o.xy,
            xz: self.xz + o.xz,
            yz: self.yz + o.yz,
        }
    }
    /// `Rz(θ) I Rz(θ)ᵀ` for `c = cos θ`, `s = sin θ`.
    fn rotate_z(self, c: T, s: T) -> Self {
        let (cc, ss, cs) = (c * c, s * s, c * s);
        Self {
            xx: cc * self.xx - (cs + cs) * self.xy + ss * self.yy,
            yy: ss * self.xx + (cs + cs) * self.xy + cc * self.yy,
            zz: self.zz,
            xy: cs * (self.xx - self.yy) + (cc - ss) * self.xy,
            xz: c * self.xz - s * self.yz,
            yz: s * self.xz + c * self.yz,
        }
    }
    /// `Rx(α) I Rx(α)ᵀ` for a twist of kind `tw`, `c = cos α`, `s = sin α`
    /// (right angles permute and negate entries).
    fn rotate_x(self, tw: Twist, c: T, s: T) -> Self {
        match tw {
            Twist::Zero => self,
            Twist::Pi => Self {
                xy: -self.xy,
                xz: -self.xz,
                ..self
            },
            Twist::PlusHalfPi => Self {
                xx: self.xx,
                yy: self.zz,
                zz: self.yy,
                xy: -self.xz,
                xz: self.xy,
                yz: -self.yz,
            },
            Twist::MinusHalfPi => Self {
                xx: self.xx,
                yy: self.zz,
                zz: self.yy,
                xy: self.xz,
                xz: -self.xy,
                yz: -self.yz,
            },
            Twist::General => {
                let (cc, ss, cs) = (c * c, s * s, c * s);
                Self {
                    xx: self.xx,
                    yy: cc * self.yy - (cs + cs) * self.yz + ss * self.zz,
                    zz: ss * self.yy + (cs + cs) * self.yz + cc * self.zz,
                    xy: c * self.xy - s * self.xz,
                    xz: s * self.xy + c * self.xz,
                    yz: cs * (self.yy - self.zz) + (cc - ss) * self.yz,
                }
            }
        }
    }
    /// Third column, `I e_z`.
    fn column_z(&self) -> Vector3<T> {
        Vector3::new(self.xz, self.yz, self.zz)
    }
}

fn crba_inner<T: Real, const N: usize>(
    model: &ArmModel<T, N>,
    data: &mut ArmData<T, N>,
    out: &mut SMatrix<T, N, N>,
) {
    // Composite-rigid-body algorithm. Composite i (links i..N-1) is accumulated
    // in link frame i about that frame's origin (mass, first moment h, rotational
    // inertia I_o), which keeps the sums well conditioned in f32. Moving it into
    // the parent frame rotates by R = Rx(α) Rz(θ) as two axis rotations of the
    // symmetric inertia. For q̇_i = 1 its momentum is f = z × h and its angular
    // momentum about the origin n = I_o z; M[j][i] (j ≤ i) is z_j · n moved to
    // frame j. Everything stays in link frames: no link poses are needed.
    let mut m_c = T::zero();
    let mut h_c = Vector3::<T>::zeros();
    let mut i_c = Sym3 {
        xx: T::zero(),
        yy: T::zero(),
        zz: T::zero(),
        xy: T::zero(),
        xz: T::zero(),
        yz: T::zero(),
    };
    for i in (0..N).rev() {
        if i + 1 < N {
            // Move the composite of i+1 from frame i+1 into frame i:
            // I' = R I Rᵀ + m(|p|²1 − p pᵀ) + 2(p·hr)1 − hr pᵀ − p hrᵀ, hr = R h.
            let k = i + 1;
            let rot = data.joint_rotation(model, k);
            let (ct, st) = rot.joint_cos_sin();
            let (tw, sa, ca) = rot.twist();
            let p = &model.origin_in_parent[k];
            let hr = rot.in_parent(&h_c);
            let r = i_c.rotate_z(ct, st).rotate_x(tw, ca, sa);
            let d = p.dot(p) * m_c + (p.dot(&hr) + p.dot(&hr));
            let two = T::lit(2.0);
            i_c = Sym3 {
                xx: r.xx + d - m_c * p[0] * p[0] - two * hr[0] * p[0],
                yy: r.yy + d - m_c * p[1] * p[1] - two * hr[1] * p[1],
                zz: r.zz + d - m_c * p[2] * p[2] - two * hr[2] * p[2],
                xy: r.xy - m_c * p[0] * p[1] - (hr[0] * p[1] + p[0] * hr[1]),
                xz: r.xz - m_c * p[0] * p[2] - (hr[0] * p[2] + p[0] * hr[2]),
                yz: r.yz - m_c * p[1] * p[2] - (hr[1] * p[2] + p[1] * hr[2]),
            };
            h_c = hr + p * m_c;
        }
        m_c += model.links()[i].mass;
        h_c += model.first_moment[i];
        i_c = i_c.add(&Sym3::from_matrix(&model.inertia_origin[i]));
        // For q̇_i = 1 (ω = z): momentum z × h = (−h_y, h_x, 0), angular
        // momentum about the origin I_o z (third column).
        data.crba_momentum[i] = Vector3::new(-h_c[1], h_c[0], T::zero());
        data.crba_angular[i] = i_c.column_z();
    }
    // M[j][i] is the z component, in frame j, of composite i's angular momentum
    // moved down the chain frame by frame: n' = R n + p × (R f), f' = R f.
    for i in 0..N {
        let mut f = data.crba_momentum[i];
        let mut n = data.crba_angular[i];
        out[(i, i)] = n[2];
        for j in (0..i).rev() {
            let rot = data.joint_rotation(model, j + 1);
            let [fr, nr] = rot.in_parent_all([&f, &n]);
            n = nr + model.origin_in_parent[j + 1].cross(&fr);
            f = fr;
            out[(j, i)] = n[2];
            out[(i, j)] = n[2];
        }
    }
}

/// Forward dynamics `q̈ = M(q)⁻¹ (τ − C(q, q̇) q̇ − G(q))` (rad/s²) for torques
/// `tau` (N·m), by a fixed-size Cholesky solve.
///
/// # Errors
/// [`Error::NonFinite`] for NaN/inf inputs; [`Error::NotPositiveDefinite`] if
/// the mass matrix cannot be factorised.
pub fn forward_dynamics<T: Real, const N: usize>(
    model: &ArmModel<T, N>,
    data: &mut ArmData<T, N>,
    q: &SVector<T, N>,
    qd: &SVector<T, N>,
    tau: &SVector<T, N>,
) -> Result<SVector<T, N>, Error> {
    check(model, tau, "joint torques tau")?;
    let b = nonlinear_effects(model, data, q, qd)?;
    let mut m = SMatrix::<T, N, N>::zeros();
    crba_inner(model, data, &mut m);
    let chol = nalgebra::Cholesky::new(m).ok_or(Error::NotPositiveDefinite)?;
    check_out(chol.solve(&(tau - b)), "forward dynamics")
}

/// Kinetic energy `½ q̇ᵀ M(q) q̇` (J), from the link velocities of an outward
/// recursion (independent of the mass-matrix code).
pub fn kinetic_energy<T: Real, const N: usize>(
    model: &ArmModel<T, N>,
    data: &mut ArmData<T, N>,
    q: &SVector<T, N>,
    qd: &SVector<T, N>,
) -> Result<T, Error> {
    check(model, qd, "joint velocities qd")?;
    ensure_joint_trig(model, data, q)?;
    let mut w = Vector3::<T>::zeros();
    let mut v = Vector3::<T>::zeros(); // velocity of the frame origin, frame coordinates
    let half = T::lit(0.5);
    let mut e = T::zero();
    for i in 0..N {
        let rot = data.joint_rotation(model, i);
        let p = &model.origin_in_parent[i];
        v = rot.in_child(&(v + w.cross(p)));
        w = rot.in_child(&w);
        w[2] += qd[i];
        let l = &model.links()[i];
        // E = ½ m |v_o|² + m v_o·(ω × c) + ½ ωᵀ I_o ω
        e += half * l.mass * v.dot(&v)
            + v.dot(&w.cross(&model.first_moment[i]))
            + half * w.dot(&(model.inertia_origin[i] * w));
    }
    if !e.finite() {
        return Err(Error::NumericalFailure("kinetic energy overflow"));
    }
    Ok(e)
}

/// Gravitational potential energy `V = −Σ m_i g·p_ci` (J), zero at the base
/// origin's height, for the model's gravity.
pub fn potential_energy<T: Real, const N: usize>(
    model: &ArmModel<T, N>,
    data: &mut ArmData<T, N>,
    q: &SVector<T, N>,
) -> Result<T, Error> {
    ensure_kinematics(model, data, q)?;
    let mut v = T::zero();
    for i in 0..N {
        let pc = data.world[i].transform_point(&model.links()[i].com);
        v -= model.links()[i].mass * model.gravity().dot(&pc);
    }
    Ok(v)
}

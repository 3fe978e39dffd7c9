//! A plant simulator: the arm's forward dynamics with joint friction and an
//! optional payload (model mismatch), integrated over each step under constant
//! joint torques.
//!
//! **Friction law** (one definition, [`friction_torque`], shared by the
//! integrators and by [`Plant::acceleration`], the right-hand side a Model
//! Exchange FMU hands to its importer's solver): per joint
//! `τ_f = −b q̇ − f_c tanh(q̇ / v_s)`, viscous coefficient `b` (N·m·s/rad),
//! Coulomb level `f_c` (N·m) regularised over the velocity scale `v_s`
//! (rad/s): within `|q̇| ≲ v_s` the joint creeps at `q̇ ≈ v_s τ / f_c` under a
//! torque `|τ| < f_c` instead of sticking exactly (a smooth law, so that the
//! dynamics stay an ODE with a unique solution; a set-valued stick–slip law
//! would need events).
//!
//! **Integrators** ([`Integrator`]): friction is stiff on the light wrist
//! joints (`M₆₆ ≈ 0.01 kg·m²`, so `b / M ≈ 10⁴ s⁻¹` at `b = 100`, and the
//! Coulomb slope `f_c / v_s` adds up to `5·10³ N·m·s/rad` at the defaults), far
//! beyond the stability limit of an explicit step of 1 ms, and a joint that
//! Coulomb friction holds still acts as a constraint on the others. The
//! default [`Integrator::Adaptive`] is linearly implicit in the friction
//! (Rosenbrock-W ROS34PW2, [`crate::rosenbrock`]) with error-controlled
//! substeps; [`Integrator::FixedRk4`] is the classical fixed-step RK4, fast and
//! accurate for frictionless or mildly damped plants. docs/e-apf.md (section
//! "Plant") has the measurements behind the choice.

use crate::dynamics::{forward_dynamics, mass_matrix};
use crate::error::Error;
use crate::integrate::{rk4_step, substep_count};
use crate::kinematics::{ee_jacobian, ArmData};
use crate::model::ArmModel;
use crate::payload::Payload;
use crate::rk43::rk43_step;
use crate::rosenbrock::{ros34pw2_step, Jacobian};
use crate::scalar::Real;
use nalgebra::{Cholesky, Matrix3, SMatrix, SVector, Vector3};

/// How [`Plant::step`] integrates.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub enum Integrator {
    /// Error-controlled substeps (the default). A step `dt` starts with
    /// `ceil(dt / max_step)` equal substeps and splits a substep whenever its
    /// estimated local error exceeds [`PlantConfig::tolerance`], so the
    /// result depends on `max_step` only within the tolerance. The method:
    ///
    /// - with stiff friction (beyond [`rk4_friction_limit`] on some joint at
    ///   the initial pose), Rosenbrock-W ROS34PW2 ([`crate::rosenbrock`]),
    ///   linearly implicit with the Jacobian of the accelerations (the
    ///   friction's part exact, the rigid-body part by differences, once per
    ///   step and every 8 substeps): L-stable and stiffly accurate, third
    ///   order with a second-order estimate; four dynamics evaluations per
    ///   substep plus 14 per Jacobian;
    /// - otherwise classical RK4 with a third-order estimate from a
    ///   fifth evaluation that is also the next substep's first
    ///   ([`crate::rk43`]): bit-identical to [`Integrator::FixedRk4`] while no
    ///   substep is rejected; four or five evaluations per substep.
    #[default]
    Adaptive,
    /// Classical explicit RK4 with `ceil(dt / max_step)` equal substeps and no
    /// error control: four dynamics evaluations per substep, fourth order, a
    /// fixed cost (firmware, real time). Explicit, so friction must be mild:
    /// [`Plant::new`] refuses friction beyond [`rk4_friction_limit`] at the
    /// initial pose.
    FixedRk4,
}

/// Settings of a [`Plant`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlantConfig<T: Real, const N: usize> {
    /// Largest internal step, s (> 0; default 1 ms, as issue 4 asks).
    pub max_step: T,
    /// Payload mass carried by the end effector, kg (0: none).
    pub payload_mass: T,
    /// Payload centre of mass in the end-effector frame, m.
    pub payload_com: Vector3<T>,
    /// Payload inertia about its centre of mass, end-effector axes, kg·m²
    /// (zero: a point mass; see [`Payload`]).
    pub payload_inertia: Matrix3<T>,
    /// Viscous friction per joint, N·m·s/rad (friction torque −b·q̇).
    pub viscous_friction: SVector<T, N>,
    /// Coulomb friction per joint, N·m (torque −f_c·tanh(q̇/v_s)).
    pub coulomb_friction: SVector<T, N>,
    /// Velocity scale `v_s` smoothing the Coulomb friction, rad/s (> 0).
    pub coulomb_velocity: T,
    /// The integration scheme.
    pub integrator: Integrator,
    /// Local error tolerance of [`Integrator::Adaptive`] per substep,
    /// relative and absolute (rad for q, rad/s for q̇): a substep is accepted
    /// when every error estimate is below `tolerance · (1 + |x|)`. Between
    /// `100 ε` of the scalar and 0.01; default [`default_tolerance`]. Unused
    /// by [`Integrator::FixedRk4`].
    pub tolerance: T,
}

impl<T: Real, const N: usize> Default for PlantConfig<T, N> {
    fn default() -> Self {
        Self {
            max_step: T::lit(1e-3),
            payload_mass: T::zero(),
            payload_com: Vector3::zeros(),
            payload_inertia: Matrix3::zeros(),
            viscous_friction: SVector::zeros(),
            coulomb_friction: SVector::zeros(),
            coulomb_velocity: T::lit(0.01),
            integrator: Integrator::default(),
            tolerance: default_tolerance(),
        }
    }
}

impl<T: Real, const N: usize> PlantConfig<T, N> {
    /// The payload of this configuration (not yet validated).
    pub fn payload(&self) -> Payload<T> {
        Payload {
            mass: self.payload_mass,
            com: self.payload_com,
            inertia: self.payload_inertia,
        }
    }
}

/// The default [`PlantConfig::tolerance`]: `max(1e-6, 1000 ε)` (1e-6 in f64,
/// 1.2e-4 in f32); docs/e-apf.md ("Plant") has the accuracy and cost it buys.
pub fn default_tolerance<T: Real>() -> T {
    let floor = T::default_epsilon() * T::lit(1000.0);
    if floor > T::lit(1e-6) {
        floor
    } else {
        T::lit(1e-6)
    }
}

/// Friction torque `τ_f = −b q̇ − f_c tanh(q̇ / v_s)` of `config` at joint
/// velocity `qd` (rad/s), N·m: the plant's one friction law.
pub fn friction_torque<T: Real, const N: usize>(
    config: &PlantConfig<T, N>,
    qd: &SVector<T, N>,
) -> SVector<T, N> {
    SVector::from_fn(|i, _| {
        -(config.viscous_friction[i] * qd[i])
            - config.coulomb_friction[i] * (qd[i] / config.coulomb_velocity).tanh()
    })
}

/// Friction damping `−∂τ_f/∂q̇ = b + (f_c / v_s) sech²(q̇ / v_s)` per joint at
/// `qd`, N·m·s/rad (the friction's Jacobian is this diagonal, negated).
pub fn friction_damping<T: Real, const N: usize>(
    config: &PlantConfig<T, N>,
    qd: &SVector<T, N>,
) -> SVector<T, N> {
    let vs = config.coulomb_velocity;
    SVector::from_fn(|i, _| {
        // sech²(x) = 4 e^{−2|x|} / (1 + e^{−2|x|})², no overflow for large |x|.
        let e = (-(qd[i] / vs).abs() * T::lit(2.0)).exp();
        let sech2 = T::lit(4.0) * e / ((T::one() + e) * (T::one() + e));
        config.viscous_friction[i] + config.coulomb_friction[i] / vs * sech2
    })
}

/// The largest friction damping `b + f_c / v_s` (N·m·s/rad, the friction's
/// slope at rest) treated as non-stiff on a joint of effective inertia
/// `inertia` (kg·m²) at step `max_step` (s): `0.1 · inertia / max_step`, i.e.
/// `h λ ≤ 0.1` for the friction's rate `λ = D / I`. There RK4's local error
/// `(h λ)⁵ / 120 ≈ 10⁻⁷` of the velocity is within the default tolerance
/// (its stability bound `h λ < 2.785`, Hairer & Wanner, *Solving ODEs II*,
/// §IV.2, is far from accuracy). Beyond it [`Integrator::FixedRk4`] is refused
/// and [`Integrator::Adaptive`] switches to the linearly implicit method.
pub fn rk4_friction_limit<T: Real>(inertia: T, max_step: T) -> T {
    T::lit(NONSTIFF_RATIO) * inertia / max_step
}

/// `h λ` up to which friction is non-stiff (see [`rk4_friction_limit`]).
const NONSTIFF_RATIO: f64 = 0.1;

/// An error-estimated substep of [`Integrator::Adaptive`].
struct Substep<T: Real, const N: usize> {
    q: SVector<T, N>,
    v: SVector<T, N>,
    q_error: SVector<T, N>,
    v_error: SVector<T, N>,
    /// The acceleration at the new state, when the method provides it.
    last: Option<SVector<T, N>>,
}

/// Work counters of the last [`Plant::step`].
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct StepStats {
    /// Accepted substeps.
    pub accepted: u32,
    /// Rejected substeps (error above the tolerance or a failed stage).
    pub rejected: u32,
    /// Forward-dynamics evaluations (the unit of work: ~1 µs each on a
    /// desktop core, docs/performance.md).
    pub evaluations: u32,
}

/// Most substeps one [`Plant::step`] may attempt beyond its `ceil(dt /
/// max_step)` initial ones, per initial substep: error control may split a
/// substep into at most this many pieces on average before the step fails.
pub const MAX_SPLIT_PER_SUBSTEP: u32 = 1000;

/// The cap on the work of one [`Plant::step`]: at most this many initial
/// substeps `ceil(dt / max_step)` (a longer step is refused before any work,
/// with [`Error::OutOfRange`]), and at most twice as many attempted substeps
/// in all (error control then fails the step with
/// [`Error::NumericalFailure`]). One substep is 4–6 forward-dynamics
/// evaluations of ~1 µs each on a desktop core, so a step at the cap takes
/// seconds, not hours (`cargo run --release -p eapf-core --example
/// plant_accuracy` prints the measured time). Callers split longer spans
/// into several steps; the FMUs report the refusal as an error of `doStep`.
pub const MAX_SUBSTEPS_PER_STEP: u32 = 1_000_000;

/// Accepted substeps that share one Jacobian (a W-method keeps its order with
/// an older one); every [`Plant::step`] starts with a fresh one, so a step's
/// result depends on the state and the inputs only.
const JACOBIAN_REUSE: u32 = 8;

/// Smallest substep as a fraction of the initial substep `dt / ceil(dt /
/// max_step)`: below it the step fails (the dynamics are not resolvable).
const MIN_SUBSTEP_FRACTION: f64 = 1e-9;

/// The simulated arm: state `(q, q̇)` at time `t`, advanced by [`Plant::step`]
/// under constant joint torques over each step (zero-order hold).
#[derive(Debug, Clone)]
pub struct Plant<T: Real, const N: usize> {
    model: ArmModel<T, N>,
    data: ArmData<T, N>,
    config: PlantConfig<T, N>,
    has_friction: bool,
    /// Friction too stiff for an explicit method (see [`rk4_friction_limit`]).
    stiff: bool,
    q: SVector<T, N>,
    qd: SVector<T, N>,
    time: T,
    stats: StepStats,
}

impl<T: Real, const N: usize> Plant<T, N> {
    /// A plant of `model` (the true arm; the payload of `config` is added to it)
    /// starting at `q0` (rad), `qd0` (rad/s), t = 0.
    ///
    /// # Errors
    /// Non-finite state or configuration, `max_step ≤ 0`, `coulomb_velocity ≤
    /// 0`, negative friction or payload mass, a tolerance outside `[100 ε,
    /// 0.01]`, and with [`Integrator::FixedRk4`] friction above
    /// [`rk4_friction_limit`] for the smallest effective joint inertia at `q0`.
    pub fn new(
        model: &ArmModel<T, N>,
        q0: SVector<T, N>,
        qd0: SVector<T, N>,
        config: PlantConfig<T, N>,
    ) -> Result<Self, Error> {
        model.check_state(&q0, "initial q")?;
        model.check_state(&qd0, "initial qd")?;
        if !config.max_step.finite() || config.max_step <= T::zero() {
            return Err(Error::OutOfRange("plant max_step must be > 0"));
        }
        if !config.coulomb_velocity.finite() || config.coulomb_velocity <= T::zero() {
            return Err(Error::OutOfRange("coulomb_velocity must be > 0"));
        }
        let tol = config.tolerance;
        if !(tol.finite() && tol >= T::default_epsilon() * T::lit(100.0) && tol <= T::lit(0.01)) {
            return Err(Error::OutOfRange(
                "plant tolerance must be within [100 eps, 0.01]",
            ));
        }
        for (b, c) in config
            .viscous_friction
            .iter()
            .zip(config.coulomb_friction.iter())
        {
            if !(b.finite() && c.finite()) {
                return Err(Error::NonFinite("friction"));
            }
            if *b < T::zero() || *c < T::zero() {
                return Err(Error::OutOfRange("friction must be >= 0"));
            }
        }
        let model = model.with_payload(&config.payload())?;
        let has_friction = config
            .viscous_friction
            .iter()
            .chain(config.coulomb_friction.iter())
            .any(|x| *x > T::zero());
        let mut plant = Self {
            model,
            data: ArmData::new(),
            config,
            has_friction,
            stiff: false,
            q: q0,
            qd: qd0,
            time: T::zero(),
            stats: StepStats::default(),
        };
        if has_friction {
            plant.stiff = plant.friction_is_stiff(&q0)?;
        }
        if plant.stiff && config.integrator == Integrator::FixedRk4 {
            return Err(Error::OutOfRange(
                "friction too stiff for fixed-step RK4 at this max_step \
                 (use Integrator::Adaptive or a smaller max_step)",
            ));
        }
        Ok(plant)
    }

    /// Whether the friction is stiff at `q`: on some joint the damping at
    /// rest exceeds [`rk4_friction_limit`] for the joint's effective inertia
    /// `1 / (M⁻¹)ᵢᵢ` (the inertia its own torque sees with the other joints
    /// free) and `max_step`. The inertia changes with the pose; decided once,
    /// at the initial pose (the error control covers the rest).
    fn friction_is_stiff(&mut self, q: &SVector<T, N>) -> Result<bool, Error> {
        let m = mass_matrix(&self.model, &mut self.data, q)?;
        // (M⁻¹)ᵢᵢ from Cholesky solves against the unit vectors (the solve
        // forward dynamics uses: no panic path in the firmware build, unlike
        // a general inverse).
        let chol = Cholesky::new(m).ok_or(Error::NotPositiveDefinite)?;
        let d = friction_damping(&self.config, &SVector::zeros());
        for (i, &di) in d.iter().enumerate() {
            let mut e = SVector::<T, N>::zeros();
            if let Some(x) = e.get_mut(i) {
                *x = T::one();
            }
            let inv_ii = chol.solve(&e).get(i).copied().unwrap_or_else(T::one);
            if di > rk4_friction_limit(T::one() / inv_ii, self.config.max_step) {
                return Ok(true);
            }
        }
        Ok(false)
    }

    /// Friction torque at joint velocity `qd`, N·m ([`friction_torque`]).
    pub fn friction_torque(&self, qd: &SVector<T, N>) -> SVector<T, N> {
        friction_torque(&self.config, qd)
    }

    /// The right-hand side of the plant's ODE: joint accelerations
    /// `q̈ = M(q)⁻¹ (τ + τ_f(q̇) − C(q, q̇) q̇ − G(q))` (rad/s²) at `q` (rad),
    /// `qd` (rad/s) under torques `tau` (N·m), with the payload and the
    /// friction law of this plant. The state of the plant is not touched.
    ///
    /// # Errors
    /// Non-finite input, or a mass matrix that cannot be factorised.
    pub fn acceleration(
        &mut self,
        q: &SVector<T, N>,
        qd: &SVector<T, N>,
        tau: &SVector<T, N>,
    ) -> Result<SVector<T, N>, Error> {
        self.model.check_state(q, "q")?;
        self.model.check_state(qd, "qd")?;
        self.model.check_state(tau, "joint torques tau")?;
        let total = tau + friction_torque(&self.config, qd);
        forward_dynamics(&self.model, &mut self.data, q, qd, &total)
    }

    /// Advances by `dt` (s) under constant torques `tau` (N·m). The step
    /// starts with `ceil(dt / max_step)` equal substeps; [`Integrator::Adaptive`]
    /// splits those whose error estimate exceeds the tolerance. On error the
    /// state is unchanged.
    ///
    /// # Errors
    /// Non-finite `tau`, `dt ≤ 0` or more than [`MAX_SUBSTEPS_PER_STEP`]
    /// initial substeps ([`Error::OutOfRange`]); [`Error::NumericalFailure`]
    /// when the dynamics cannot be resolved (the substep would fall below
    /// 1e-9 of the initial one, or more than [`MAX_SPLIT_PER_SUBSTEP`] pieces
    /// per initial substep or `2 · MAX_SUBSTEPS_PER_STEP` attempts in all
    /// would be needed).
    pub fn step(&mut self, tau: &SVector<T, N>, dt: T) -> Result<(), Error> {
        self.model.check_state(tau, "joint torques tau")?;
        let n =
            substep_count(dt, self.config.max_step).ok_or(Error::OutOfRange("plant step dt"))?;
        if n > MAX_SUBSTEPS_PER_STEP {
            return Err(Error::OutOfRange(
                "plant step: dt / max_step is more than 1e6 substeps (the cap on one \
                 step's work, MAX_SUBSTEPS_PER_STEP); take several shorter steps",
            ));
        }
        let (q, qd, stats) = match self.config.integrator {
            Integrator::FixedRk4 => self.integrate_rk4(tau, dt, n)?,
            Integrator::Adaptive => self.integrate_adaptive(tau, dt, n)?,
        };
        self.q = q;
        self.qd = qd;
        self.time += dt;
        self.stats = stats;
        Ok(())
    }

    /// Number of initial substeps a step of `dt` (s) takes, `ceil(dt /
    /// max_step)`: the work of [`Integrator::FixedRk4`] and the least work of
    /// [`Integrator::Adaptive`]. `None` for `dt ≤ 0`, non-finite `dt` or more
    /// than `u32::MAX` substeps.
    pub fn substeps(&self, dt: T) -> Option<u32> {
        substep_count(dt, self.config.max_step)
    }

    /// Work counters of the last successful [`Plant::step`].
    pub fn last_step_stats(&self) -> StepStats {
        self.stats
    }

    fn integrate_rk4(
        &mut self,
        tau: &SVector<T, N>,
        dt: T,
        n: u32,
    ) -> Result<(SVector<T, N>, SVector<T, N>, StepStats), Error> {
        let h = dt / T::lit(n as f64);
        let (mut q, mut qd) = (self.q, self.qd);
        let model = &self.model;
        let data = &mut self.data;
        let cfg = &self.config;
        let friction = self.has_friction;
        for _ in 0..n {
            (q, qd) = rk4_step(&q, &qd, h, |q, v| {
                if friction {
                    forward_dynamics(model, data, q, v, &(tau + friction_torque(cfg, v)))
                } else {
                    forward_dynamics(model, data, q, v, tau)
                }
            })?;
        }
        let stats = StepStats {
            accepted: n,
            rejected: 0,
            evaluations: n.saturating_mul(4),
        };
        Ok((q, qd, stats))
    }

    fn integrate_adaptive(
        &mut self,
        tau: &SVector<T, N>,
        dt: T,
        n: u32,
    ) -> Result<(SVector<T, N>, SVector<T, N>, StepStats), Error> {
        let h0 = dt / T::lit(n as f64);
        let h_min = h0 * T::lit(MIN_SUBSTEP_FRACTION);
        let budget = (u64::from(n) * u64::from(MAX_SPLIT_PER_SUBSTEP))
            .min(2 * u64::from(MAX_SUBSTEPS_PER_STEP));
        let tol = self.config.tolerance;
        let (mut q, mut v) = (self.q, self.qd);
        let mut stats = StepStats::default();
        let mut done = T::zero();
        let mut h = h0;
        let mut jacobian = None;
        let mut since_jacobian = 0u32;
        let mut uniform = true;
        // RK43 (frictionless): the acceleration at the current state, from
        // the last accepted substep (first same as last).
        let mut first = None;
        // Exponent of the step-size update: 1 / (order of the estimate).
        let exponent = T::lit(if self.stiff { -1.0 / 3.0 } else { -0.25 });
        loop {
            if self.stiff && (jacobian.is_none() || since_jacobian >= JACOBIAN_REUSE) {
                jacobian = Some(self.jacobian(&q, &v, tau)?);
                since_jacobian = 0;
                stats.evaluations = stats.evaluations.saturating_add(2 * N as u32 + 1);
            }
            // While every substep so far was an initial one (`h0`), the rest
            // is counted in them, so an unsplit step takes n substeps of
            // exactly `h0`, the same bits as fixed-step RK4's.
            let remaining = if uniform {
                h0 * T::lit(f64::from(n - stats.accepted))
            } else {
                dt - done
            };
            // The last substep lands exactly on dt (within rounding of the
            // equal split it is one of the n initial substeps).
            let last = h >= remaining * T::lit(1.0 - 1e-9);
            let hh = if last { remaining } else { h };
            let attempt = self.substep(&q, &v, tau, hh, jacobian.as_ref(), first.as_ref());
            // ROS34PW2: 4 evaluations; RK43: 5, or 4 with the first stage known.
            let cost = if self.stiff || first.is_some() { 4 } else { 5 };
            stats.evaluations = stats.evaluations.saturating_add(cost);
            let err = match &attempt {
                Ok(st) => {
                    let mut e = T::zero();
                    for i in 0..N {
                        let sq = tol * (T::one() + q[i].abs().max(st.q[i].abs()));
                        let sv = tol * (T::one() + v[i].abs().max(st.v[i].abs()));
                        e = e
                            .max(st.q_error[i].abs() / sq)
                            .max(st.v_error[i].abs() / sv);
                    }
                    e
                }
                Err(_) => T::lit(1e6),
            };
            if let (Ok(st), true) = (&attempt, err <= T::one()) {
                q = st.q;
                v = st.v;
                first = st.last;
                stats.accepted += 1;
                since_jacobian += 1;
                uniform &= hh == h0;
                if last {
                    break;
                }
                done += hh;
                // Growth 0.9 err^exponent, at most 5x, never beyond the
                // initial substep.
                let grow = if err > T::zero() {
                    (T::lit(0.9) * err.powf(exponent)).min(T::lit(5.0))
                } else {
                    T::lit(5.0)
                };
                h = (hh * grow).min(h0);
            } else {
                stats.rejected += 1;
                uniform = false;
                let shrink = if err.finite() && err < T::lit(1e6) {
                    (T::lit(0.9) * err.powf(exponent)).max(T::lit(0.2))
                } else {
                    T::lit(0.25)
                };
                h = hh * shrink.min(T::lit(0.9));
                if h < h_min {
                    return Err(attempt.err().unwrap_or(Error::NumericalFailure(
                        "plant: substep below 1e-9 of max_step (unresolvable dynamics)",
                    )));
                }
            }
            if u64::from(stats.accepted) + u64::from(stats.rejected) > budget {
                return Err(Error::NumericalFailure(
                    "plant: error control needs more than 1000 substeps per max_step \
                     or 2e6 in one step (the cap on one step's work)",
                ));
            }
        }
        Ok((q, v, stats))
    }

    /// One error-estimated substep of length `h`: ROS34PW2 with `jacobian`
    /// (stiff friction), else RK43 with the known first stage `first`.
    fn substep(
        &mut self,
        q: &SVector<T, N>,
        v: &SVector<T, N>,
        tau: &SVector<T, N>,
        h: T,
        jacobian: Option<&Jacobian<T, N>>,
        first: Option<&SVector<T, N>>,
    ) -> Result<Substep<T, N>, Error> {
        let model = &self.model;
        let data = &mut self.data;
        let cfg = &self.config;
        let friction = self.has_friction;
        if self.stiff {
            let st = ros34pw2_step(q, v, h, jacobian, |_, qi, vi| {
                forward_dynamics(model, data, qi, vi, &(tau + friction_torque(cfg, vi)))
            })?;
            Ok(Substep {
                q: st.q,
                v: st.v,
                q_error: st.q_error,
                v_error: st.v_error,
                last: None,
            })
        } else {
            let st = rk43_step(q, v, h, first, |qi, vi| {
                if friction {
                    forward_dynamics(model, data, qi, vi, &(tau + friction_torque(cfg, vi)))
                } else {
                    forward_dynamics(model, data, qi, vi, tau)
                }
            })?;
            Ok(Substep {
                q: st.q,
                v: st.v,
                q_error: st.q_error,
                v_error: st.v_error,
                last: Some(st.last),
            })
        }
    }

    /// The Jacobian of the accelerations at `(q, q̇)` under `tau`: the
    /// friction's part `−M⁻¹ D` exactly, the rigid-body part (`∂a/∂q`, and
    /// the Coriolis terms of `∂a/∂q̇`) by forward differences with steps
    /// `√ε · max(1, |x|)` (14 forward dynamics). With friction holding a
    /// joint still, the rigid-body part carries the constraint-like coupling
    /// to the other joints: without it the error grows ~100-fold at 1 ms
    /// (docs/e-apf.md, "Plant").
    fn jacobian(
        &mut self,
        q: &SVector<T, N>,
        v: &SVector<T, N>,
        tau: &SVector<T, N>,
    ) -> Result<Jacobian<T, N>, Error> {
        let model = &self.model;
        let data = &mut self.data;
        // Friction torque held at its value at v: differences see the rigid body only.
        let total = tau + friction_torque(&self.config, v);
        let a0 = forward_dynamics(model, data, q, v, &total)?;
        let root_eps = T::default_epsilon().sqrt();
        let mut position = SMatrix::<T, N, N>::zeros();
        let mut velocity = SMatrix::<T, N, N>::zeros();
        for k in 0..N {
            let e = root_eps * q[k].abs().max(T::one());
            let mut qk = *q;
            qk[k] += e;
            let a = forward_dynamics(model, data, &qk, v, &total)?;
            position.set_column(k, &((a - a0) / e));
            let e = root_eps * v[k].abs().max(T::one());
            let mut vk = *v;
            vk[k] += e;
            let a = forward_dynamics(model, data, q, &vk, &total)?;
            velocity.set_column(k, &((a - a0) / e));
        }
        let m = mass_matrix(model, data, q)?;
        let chol = Cholesky::new(m).ok_or(Error::NotPositiveDefinite)?;
        let d = friction_damping(&self.config, v);
        for k in 0..N {
            if d[k] != T::zero() {
                let mut unit = SVector::<T, N>::zeros();
                unit[k] = d[k];
                let col = velocity.column(k) - chol.solve(&unit);
                velocity.set_column(k, &col);
            }
        }
        Ok(Jacobian { position, velocity })
    }

    /// Sets the state (rad, rad/s) and time (s).
    pub fn set_state(&mut self, q: SVector<T, N>, qd: SVector<T, N>, time: T) -> Result<(), Error> {
        self.model.check_state(&q, "q")?;
        self.model.check_state(&qd, "qd")?;
        if !time.finite() {
            return Err(Error::NonFinite("time"));
        }
        self.q = q;
        self.qd = qd;
        self.time = time;
        Ok(())
    }

    /// Joint positions, rad.
    pub fn q(&self) -> &SVector<T, N> {
        &self.q
    }
    /// Joint velocities, rad/s.
    pub fn qd(&self) -> &SVector<T, N> {
        &self.qd
    }
    /// Simulated time, s.
    pub fn time(&self) -> T {
        self.time
    }
    /// The true model (with payload).
    pub fn model(&self) -> &ArmModel<T, N> {
        &self.model
    }
    /// The configuration.
    pub fn config(&self) -> &PlantConfig<T, N> {
        &self.config
    }
    /// End-effector position (m) and linear velocity (m/s), base frame.
    pub fn ee_position_velocity(&mut self) -> Result<(Vector3<T>, Vector3<T>), Error> {
        let j = ee_jacobian(&self.model, &mut self.data, &self.q)?;
        let v = j.fixed_rows::<3>(0) * self.qd;
        Ok((self.data.ee_pose().pos, v))
    }
}

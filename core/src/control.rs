//! Computed-torque control (the paper, Section V):
//! `τ = M(q)(q̈_d + K_p e + K_d ė) + C(q, q̇) q̇ + G(q)`, `e = q_d − q`,
//! computed as one inverse-dynamics pass `τ = RNEA(q, q̇, q̈_d + K_p e + K_d ė)`.
//!
//! Beyond the paper, an optional integral action ([`IntegralAction`], off by
//! default and in the paper's runs) adds `K_i z` to the commanded
//! acceleration, `z ≈ ∫ e dt` held in a [`CtcState`]: a constant unmodelled
//! torque `d` (a payload the model lacks, friction) then leaves no steady error,
//! where the PD law leaves `M⁻¹ d / K_p`. The error dynamics of the exact model
//! become `e⃛ + K_d ë + K_p ė + K_i e = 0`, stable (Routh–Hurwitz) when
//! `K_d K_p > K_i`. Anti-windup: `|z_i|` is clamped to `z_max,i`, and `z_i`
//! is not integrated further while joint `i`'s torque is saturated in the
//! direction the error pushes it (conditional integration).

use crate::dynamics::rnea;
use crate::error::Error;
use crate::kinematics::ArmData;
use crate::model::ArmModel;
use crate::scalar::Real;
use nalgebra::SVector;

/// PD gains of the computed-torque law (per joint), 1/s² and 1/s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CtcGains<T: Real, const N: usize> {
    /// Proportional gain `K_p`, 1/s².
    pub kp: SVector<T, N>,
    /// Derivative gain `K_d`, 1/s.
    pub kd: SVector<T, N>,
}

impl<T: Real, const N: usize> CtcGains<T, N> {
    /// The same gains on every joint.
    pub fn uniform(kp: T, kd: T) -> Self {
        Self {
            kp: SVector::repeat(kp),
            kd: SVector::repeat(kd),
        }
    }
    /// The paper's gains for its APF run: K_p = 25, K_d = 10 (Section VI;
    /// ω_n = 5 rad/s, ζ = 1).
    pub fn paper_apf() -> Self {
        Self::uniform(T::lit(25.0), T::lit(10.0))
    }
    /// The paper's gains for its E-APF run: K_p = 49, K_d = 11.2 (Section VI;
    /// ω_n = 7 rad/s, ζ = 0.8).
    pub fn paper_eapf() -> Self {
        Self::uniform(T::lit(49.0), T::lit(11.2))
    }
    /// Checks the gains are finite and non-negative.
    pub fn validate(&self) -> Result<(), Error> {
        for (p, d) in self.kp.iter().zip(self.kd.iter()) {
            if !(p.finite() && d.finite()) {
                return Err(Error::NonFinite("controller gains"));
            }
            if *p < T::zero() || *d < T::zero() {
                return Err(Error::OutOfRange("controller gains must be >= 0"));
            }
        }
        Ok(())
    }
}

/// The optional integral action of the computed-torque law (per joint).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IntegralAction<T: Real, const N: usize> {
    /// Switch: `false` gives exactly the paper's PD law.
    pub enabled: bool,
    /// Integral gain `K_i`, 1/s³ (≥ 0; stable with the exact model when
    /// `K_i < K_d K_p`).
    pub ki: SVector<T, N>,
    /// Anti-windup bound `z_max` on `|∫ e dt|`, rad·s (> 0): the integral term
    /// never commands more than `K_i z_max` rad/s².
    pub limit: SVector<T, N>,
}

impl<T: Real, const N: usize> IntegralAction<T, N> {
    /// Integral action switched off (the paper's law).
    pub fn off() -> Self {
        Self {
            enabled: false,
            ki: SVector::zeros(),
            limit: SVector::repeat(T::one()),
        }
    }

    /// Integral action on, the same `ki` (1/s³) and `limit` (rad·s) on every joint.
    pub fn uniform(ki: T, limit: T) -> Self {
        Self {
            enabled: true,
            ki: SVector::repeat(ki),
            limit: SVector::repeat(limit),
        }
    }

    /// The project's choice for `gains`: `K_i = K_p K_d / 20` and `z_max = 2`
    /// rad·s (so at most `2 K_i` rad/s²). Not from the paper, which has no
    /// integral action. Chosen by the linearised closed loop of the paper's goal
    /// with a 0.1 kg payload the model lacks (`cargo run --release -p eapf-core
    /// --example integral_stability`): with the E-APF gains the slowest mode
    /// decays fastest near `K_p K_d / 20` (Re ≈ −0.33 /s; −0.09 at `/100`,
    /// −0.14 at `/4`); the bound holds the integral that case needs (≈ 0.53
    /// rad·s) with room to spare.
    pub fn for_gains(gains: &CtcGains<T, N>) -> Self {
        Self {
            enabled: true,
            ki: gains.kp.component_mul(&gains.kd) * T::lit(0.05),
            limit: SVector::repeat(T::lit(2.0)),
        }
    }

    /// Checks the gains are finite and ≥ 0, the limits finite and > 0
    /// (checked whether or not the action is enabled).
    pub fn validate(&self) -> Result<(), Error> {
        for (k, l) in self.ki.iter().zip(self.limit.iter()) {
            if !(k.finite() && l.finite()) {
                return Err(Error::NonFinite("integral action"));
            }
            if *k < T::zero() {
                return Err(Error::OutOfRange("integral gain must be >= 0"));
            }
            if *l <= T::zero() {
                return Err(Error::OutOfRange("integral limit must be > 0"));
            }
        }
        Ok(())
    }
}

impl<T: Real, const N: usize> Default for IntegralAction<T, N> {
    fn default() -> Self {
        Self::off()
    }
}

/// The controller's state: the integral of the position error (zero while
/// the integral action is off).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CtcState<T: Real, const N: usize> {
    integral: SVector<T, N>,
}

impl<T: Real, const N: usize> Default for CtcState<T, N> {
    fn default() -> Self {
        Self::new()
    }
}

impl<T: Real, const N: usize> CtcState<T, N> {
    /// A zero integral.
    pub fn new() -> Self {
        Self {
            integral: SVector::zeros(),
        }
    }
    /// `z ≈ ∫ e dt`, rad·s (each `|z_i| ≤ z_max,i`).
    pub fn integral(&self) -> &SVector<T, N> {
        &self.integral
    }
    /// Sets the integral (rad·s), e.g. to restore a saved state. Refused when
    /// non-finite; clamped to the bound when next used.
    pub fn set_integral(&mut self, z: SVector<T, N>) -> Result<(), Error> {
        if !z.iter().all(|x| x.finite()) {
            return Err(Error::NonFinite("controller integral"));
        }
        self.integral = z;
        Ok(())
    }
    /// Back to a zero integral.
    pub fn reset(&mut self) {
        self.integral = SVector::zeros();
    }
}

/// The desired joint state at one instant (rad, rad/s, rad/s²).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointReference<T: Real, const N: usize> {
    /// Desired position `q_d`, rad.
    pub q: SVector<T, N>,
    /// Desired velocity `q̇_d`, rad/s.
    pub qd: SVector<T, N>,
    /// Desired acceleration `q̈_d`, rad/s².
    pub qdd: SVector<T, N>,
}

impl<T: Real, const N: usize> JointReference<T, N> {
    /// A reference holding still at `q`.
    pub fn hold(q: SVector<T, N>) -> Self {
        Self {
            q,
            qd: SVector::zeros(),
            qdd: SVector::zeros(),
        }
    }
}

/// The output of one computed-torque step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CtcOutput<T: Real, const N: usize> {
    /// Joint torques to apply (after saturation if enabled), N·m.
    pub tau: SVector<T, N>,
    /// Torques the law asked for before saturation, N·m.
    pub tau_unsaturated: SVector<T, N>,
    /// Bit `i` set when joint `i` was saturated.
    pub saturated: u32,
}

/// Computed-torque controller: constant gains, integral action and
/// saturation setting; the workspace is passed to [`ComputedTorque::step`]
/// (and the integral state to [`ComputedTorque::step_with_state`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ComputedTorque<T: Real, const N: usize> {
    /// PD gains.
    pub gains: CtcGains<T, N>,
    /// Clamp torques to the model's effort limits (the Gen3's 39 / 9 N·m).
    pub saturate: bool,
    /// Optional integral action (off after [`ComputedTorque::new`]).
    pub integral: IntegralAction<T, N>,
}

impl<T: Real, const N: usize> ComputedTorque<T, N> {
    /// A controller without integral action; gains are validated.
    pub fn new(gains: CtcGains<T, N>, saturate: bool) -> Result<Self, Error> {
        gains.validate()?;
        Ok(Self {
            gains,
            saturate,
            integral: IntegralAction::off(),
        })
    }

    /// The same controller with `integral` action (validated).
    pub fn with_integral(self, integral: IntegralAction<T, N>) -> Result<Self, Error> {
        integral.validate()?;
        Ok(Self { integral, ..self })
    }

    /// One step of the paper's PD law for the measured state `q` (rad), `qd`
    /// (rad/s) and the reference:
    /// `τ = RNEA(q, q̇, q̈_d + K_p (q_d − q) + K_d (q̇_d − q̇))`.
    ///
    /// # Errors
    /// [`Error::InvalidState`] when the integral action is enabled (it needs
    /// [`ComputedTorque::step_with_state`]); non-finite inputs; dynamics errors.
    pub fn step(
        &self,
        model: &ArmModel<T, N>,
        data: &mut ArmData<T, N>,
        q: &SVector<T, N>,
        qd: &SVector<T, N>,
        reference: &JointReference<T, N>,
    ) -> Result<CtcOutput<T, N>, Error> {
        if self.integral.enabled {
            return Err(Error::InvalidState(
                "integral action needs ComputedTorque::step_with_state",
            ));
        }
        self.law(model, data, q, qd, reference, None)
    }

    /// One control step with the integral action when enabled (exactly
    /// [`ComputedTorque::step`] when not, `state` untouched):
    /// `τ = RNEA(q, q̇, q̈_d + K_p e + K_d ė + K_i z)` with the integral `z` of
    /// `state`, which then advances by `e·dt` (explicit Euler over the control
    /// period `dt`, s), clamped to `±z_max` and held on a joint whose torque
    /// is saturated in the direction of its error (anti-windup). On error
    /// `state` is unchanged.
    ///
    /// # Errors
    /// As [`ComputedTorque::step`] (without the `InvalidState`), and
    /// [`Error::OutOfRange`] for `dt` not finite and > 0 while the integral
    /// action is enabled.
    #[allow(clippy::too_many_arguments)]
    pub fn step_with_state(
        &self,
        model: &ArmModel<T, N>,
        data: &mut ArmData<T, N>,
        state: &mut CtcState<T, N>,
        q: &SVector<T, N>,
        qd: &SVector<T, N>,
        reference: &JointReference<T, N>,
        dt: T,
    ) -> Result<CtcOutput<T, N>, Error> {
        if !self.integral.enabled {
            return self.law(model, data, q, qd, reference, None);
        }
        if !dt.finite() || dt <= T::zero() {
            return Err(Error::OutOfRange("control period dt must be > 0"));
        }
        // A restored state may exceed the bound: clamp before use as well.
        let clamp = |z: &SVector<T, N>| {
            SVector::<T, N>::from_fn(|i, _| {
                let m = self.integral.limit[i];
                z[i].max(-m).min(m)
            })
        };
        let mut z = clamp(&state.integral);
        let out = self.law(model, data, q, qd, reference, Some(&z))?;
        let e = reference.q - q;
        for i in 0..N {
            let t = out.tau_unsaturated[i];
            let limit = model.limits()[i].effort;
            // Saturated with the error pushing the same way: integrating more
            // would only wind up.
            let winding = self.saturate
                && ((t > limit && e[i] > T::zero()) || (t < -limit && e[i] < T::zero()));
            if !winding {
                z[i] += e[i] * dt;
            }
        }
        let z = clamp(&z);
        if !z.iter().all(|x| x.finite()) {
            return Err(Error::NumericalFailure("controller integral"));
        }
        state.integral = z;
        Ok(out)
    }

    /// The law itself, with the integral term `K_i z` when `z` is given.
    fn law(
        &self,
        model: &ArmModel<T, N>,
        data: &mut ArmData<T, N>,
        q: &SVector<T, N>,
        qd: &SVector<T, N>,
        reference: &JointReference<T, N>,
        z: Option<&SVector<T, N>>,
    ) -> Result<CtcOutput<T, N>, Error> {
        model.check_state(&reference.q, "reference q")?;
        model.check_state(&reference.qd, "reference qd")?;
        model.check_state(&reference.qdd, "reference qdd")?;
        let e = reference.q - q;
        let ed = reference.qd - qd;
        let mut a =
            reference.qdd + self.gains.kp.component_mul(&e) + self.gains.kd.component_mul(&ed);
        if let Some(z) = z {
            a += self.integral.ki.component_mul(z);
        }
        let tau_raw = rnea(model, data, q, qd, &a)?;
        let mut tau = tau_raw;
        let mut saturated = 0u32;
        if self.saturate {
            for (i, (t, l)) in tau.iter_mut().zip(model.limits().iter()).enumerate() {
                if *t > l.effort {
                    *t = l.effort;
                    saturated |= 1 << (i % 32);
                } else if *t < -l.effort {
                    *t = -l.effort;
                    saturated |= 1 << (i % 32);
                }
            }
        }
        Ok(CtcOutput {
            tau,
            tau_unsaturated: tau_raw,
            saturated,
        })
    }
}

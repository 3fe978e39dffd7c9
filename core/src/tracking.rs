//! Trajectory tracking: plays an optimised trajectory and closes the loop with
//! computed-torque control, one call per control tick (the paper's Section V
//! layout: optimiser → computed-torque controller → plant).

use crate::control::{ComputedTorque, CtcOutput, CtcState, JointReference};
use crate::error::Error;
use crate::kinematics::ArmData;
use crate::model::ArmModel;
use crate::scalar::Real;
use crate::trajectory::Trajectory;
use nalgebra::SVector;

/// A trajectory and the controller that tracks it. Constant data; the
/// workspace is passed to [`TrajectoryTracker::update`].
#[derive(Debug, Clone)]
pub struct TrajectoryTracker<T: Real, const N: usize, const CAP: usize> {
    trajectory: Trajectory<T, N, CAP>,
    controller: ComputedTorque<T, N>,
}

/// One tick of tracking: the reference played and the controller's output.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackingOutput<T: Real, const N: usize> {
    /// The reference `(q_d, q̇_d, q̈_d)` at the tick's time.
    pub reference: JointReference<T, N>,
    /// Torques and saturation report.
    pub control: CtcOutput<T, N>,
    /// `true` once the tick's time is past the trajectory's end (the
    /// reference then holds the final configuration at rest).
    pub finished: bool,
}

impl<T: Real, const N: usize, const CAP: usize> TrajectoryTracker<T, N, CAP> {
    /// A tracker of `trajectory` with `controller`.
    pub fn new(trajectory: Trajectory<T, N, CAP>, controller: ComputedTorque<T, N>) -> Self {
        Self {
            trajectory,
            controller,
        }
    }
    /// The trajectory.
    pub fn trajectory(&self) -> &Trajectory<T, N, CAP> {
        &self.trajectory
    }
    /// The controller.
    pub fn controller(&self) -> &ComputedTorque<T, N> {
        &self.controller
    }

    /// Torques for the measured state `q` (rad), `qd` (rad/s) at trajectory
    /// time `t` (s): `τ = M(q)(q̈_d + K_p e + K_d ė) + C q̇ + G` with the
    /// reference evaluated at `t` (held at the end after `T_f`).
    pub fn update(
        &self,
        model: &ArmModel<T, N>,
        data: &mut ArmData<T, N>,
        t: T,
        q: &SVector<T, N>,
        qd: &SVector<T, N>,
    ) -> Result<TrackingOutput<T, N>, Error> {
        let s = self.trajectory.evaluate(t)?;
        let reference = JointReference {
            q: s.q,
            qd: s.qd,
            qdd: s.qdd,
        };
        let control = self.controller.step(model, data, q, qd, &reference)?;
        Ok(TrackingOutput {
            reference,
            control,
            finished: t >= self.trajectory.duration(),
        })
    }

    /// As [`TrajectoryTracker::update`], with the controller's integral action
    /// when enabled ([`ComputedTorque::step_with_state`]; `dt` is the control
    /// period, s, over which `state`'s integral advances).
    #[allow(clippy::too_many_arguments)]
    pub fn update_with_state(
        &self,
        model: &ArmModel<T, N>,
        data: &mut ArmData<T, N>,
        state: &mut CtcState<T, N>,
        t: T,
        dt: T,
        q: &SVector<T, N>,
        qd: &SVector<T, N>,
    ) -> Result<TrackingOutput<T, N>, Error> {
        let s = self.trajectory.evaluate(t)?;
        let reference = JointReference {
            q: s.q,
            qd: s.qd,
            qdd: s.qdd,
        };
        let control = self
            .controller
            .step_with_state(model, data, state, q, qd, &reference, dt)?;
        Ok(TrackingOutput {
            reference,
            control,
            finished: t >= self.trajectory.duration(),
        })
    }
}

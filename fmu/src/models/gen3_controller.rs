//! `Gen3Controller`: the E-APF planner and computed-torque controller as a
//! co-simulation FMU ([`super::controller`]). Inputs: the measured `q`,
//! `qd` and the obstacle inputs; outputs `tau` (direct feedthrough from `q`,
//! `qd`), the reference, end-effector and obstacle metrics and a status.
//!
//! Order of operations at a communication point `t` (the same as the native
//! closed loop): the master sets the measured state at `t`, reads `tau`
//! (computed on that read from the state at `t`), applies it to the plant,
//! then steps both; `DoStep` only advances the controller's time (and, in
//! the reactive mode, commits the planner step the outputs used).

use super::controller::{read_obstacle_inputs, Controller, ControllerConfig, ControllerVars};
use crate::fmi::{DefaultExperiment, Model, ModelError, Reader, TableBuilder, Values, Writer};
use eapf_core::gen3::DOF;
use nalgebra::SVector;

/// The controller FMU model.
pub struct Gen3Controller {
    vars: ControllerVars,
    c: Controller,
}

/// The default experiment of the controller and closed-loop FMUs: the
/// paper's scene (the FMUs' start values) for 7 s at 1 ms, long enough for
/// the E-APF trajectory (T_f ≈ 5.7 s with λ = 100) and one second of settling.
pub fn paper_experiment() -> DefaultExperiment {
    DefaultExperiment {
        start_time: 0.0,
        stop_time: 7.0,
        step_size: 1e-3,
        tolerance: None,
    }
}

impl Gen3Controller {
    fn measured(
        &self,
        values: &Values,
    ) -> Result<(SVector<f64, DOF>, SVector<f64, DOF>), ModelError> {
        let m = self
            .vars
            .measured
            .ok_or_else(|| ModelError::new("internal: no measured-state inputs"))?;
        Ok((
            SVector::from(values.get(m.q)?),
            SVector::from(values.get(m.qd)?),
        ))
    }
}

impl Model for Gen3Controller {
    type Vars = ControllerVars;
    const IDENTIFIER: &'static str = "Gen3Controller";
    const STEP_WRITES_OUTPUTS: bool = false;
    const DESCRIPTION: &'static str =
        "E-APF whole-arm planner (plan-then-track with a minimum-jerk time-optimal \
         trajectory, or reactive) and computed-torque controller for the Kinova Gen3";

    fn declare(t: &mut TableBuilder) -> ControllerVars {
        ControllerVars::declare(t, true)
    }

    fn default_experiment() -> DefaultExperiment {
        paper_experiment()
    }

    fn instantiate(vars: &ControllerVars, values: &Values) -> Result<Self, ModelError> {
        Ok(Self {
            vars: *vars,
            c: Controller::new(ControllerConfig::from_values(vars, values)?)?,
        })
    }

    fn calculate_outputs(&mut self, values: &mut Values) -> Result<(), ModelError> {
        let (q, qd) = self.measured(values)?;
        let inputs = read_obstacle_inputs(&self.vars.obstacle_inputs, values)?;
        self.c
            .evaluate(&q, &qd, &inputs)?
            .write(&self.vars.outputs, values)
    }

    fn do_step(&mut self, values: &mut Values, t: f64, h: f64) -> Result<(), ModelError> {
        let (q, qd) = self.measured(values)?;
        let inputs = read_obstacle_inputs(&self.vars.obstacle_inputs, values)?;
        // Every output depends on the next measured state: the layer
        // recomputes them when they are read (direct feedthrough).
        self.c.advance(t, h, &q, &qd, &inputs)
    }

    fn exit_initialization(&mut self, _values: &mut Values) -> Result<Option<String>, ModelError> {
        Ok(self.c.end_initialisation())
    }

    fn take_messages(&mut self) -> Vec<String> {
        self.c.take_messages()
    }

    fn save(&self, w: &mut Writer) {
        self.c.save(w);
    }

    fn restore(vars: &ControllerVars, values: &Values, r: &mut Reader) -> Result<Self, ModelError> {
        let mut m = Self::instantiate(vars, values)?;
        m.c.restore(r)?;
        Ok(m)
    }
}

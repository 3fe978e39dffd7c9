//! `Gen3ClosedLoop`: the controller ([`super::controller`]) and the plant
//! ([`super::gen3_plant`]) in one co-simulation FMU. A communication step
//! `h` takes `n = ceil(h / control_period)` control ticks of `h/n`; each
//! tick does what the co-simulation master does with the two FMUs: the
//! controller reads the plant's state at `t`, computes `tau`, the plant
//! integrates over the tick with `tau` held, the controller advances. With
//! `h = control_period` the result equals the two-FMU co-simulation's.

use super::controller::{
    read_obstacle_inputs, Controller, ControllerConfig, ControllerOutput, ControllerVars,
    ObstacleInputValues,
};
use super::gen3_controller::paper_experiment;
use super::gen3_plant::{restore_plant, save_plant, PlantParams};
use crate::declare_variables;
use crate::fmi::{
    DefaultExperiment, Model, ModelError, Reader, Real, Reals, Spec, TableBuilder, Values, Writer,
};
use eapf_core::gen3::DOF;
use eapf_core::plant::{Plant, MAX_SUBSTEPS_PER_STEP};
use nalgebra::SVector;

declare_variables! {
    /// The closed loop's own variables.
    pub struct ClosedLoopSignals(t) {
        /// `q`, the plant's joint angles, rad.
        q: Reals<DOF> = t.reals(Spec::output("q").unit("rad").joints().describe("Joint angles")),
        /// `qd`, the plant's joint velocities, rad/s.
        qd: Reals<DOF> = t.reals(
            Spec::output("qd").unit("rad/s").joints().describe("Joint angular velocities"),
        ),
    }
}

declare_variables! {
    /// The closed loop's own parameters.
    pub struct ClosedLoopParams(t) {
        /// `control_period`, s: 1 ms, the paper's control loop (issue 4:
        /// "1 ms default").
        control_period: Real = t.real(
            Spec::parameter("control_period").start(1e-3).range(1e-5, 0.1).unit("s")
                .describe("Control tick; a communication step h takes ceil(h/control_period) ticks of h/n"),
        ),
    }
}

/// All variables of the closed loop: the controller's (without the
/// measured-state inputs), its own outputs, the plant's parameters and its
/// own parameter.
#[derive(Debug, Clone, Copy)]
pub struct ClosedLoopVars {
    /// The controller's variables.
    pub controller: ControllerVars,
    /// `q`, `qd`.
    pub signals: ClosedLoopSignals,
    /// The plant's parameters.
    pub plant: PlantParams,
    /// `control_period`.
    pub params: ClosedLoopParams,
}

/// The closed-loop FMU model.
pub struct Gen3ClosedLoop {
    vars: ClosedLoopVars,
    c: Controller,
    plant: Plant<f64, DOF>,
    control_period: f64,
    /// Outputs of the controller at the current state and inputs, reused by
    /// the next step's first tick when the inputs did not change.
    cache: Option<(ObstacleInputValues, ControllerOutput)>,
}

impl Gen3ClosedLoop {
    fn evaluate(&mut self, inputs: &ObstacleInputValues) -> Result<ControllerOutput, ModelError> {
        if let Some((i, out)) = &self.cache {
            if i == inputs {
                return Ok(*out);
            }
        }
        let (q, qd) = (*self.plant.q(), *self.plant.qd());
        let out = self.c.evaluate(&q, &qd, inputs)?;
        self.cache = Some((*inputs, out));
        Ok(out)
    }
}

impl Model for Gen3ClosedLoop {
    type Vars = ClosedLoopVars;
    const IDENTIFIER: &'static str = "Gen3ClosedLoop";
    const STEP_WRITES_OUTPUTS: bool = false;
    const DESCRIPTION: &'static str =
        "Kinova Gen3 under E-APF planning and computed-torque control in one block: \
         controller (Gen3Controller) and plant (Gen3Plant) at a fixed control period";

    fn declare(t: &mut TableBuilder) -> ClosedLoopVars {
        ClosedLoopVars {
            controller: ControllerVars::declare(t, false),
            signals: ClosedLoopSignals::declare(t),
            plant: PlantParams::declare(t),
            params: ClosedLoopParams::declare(t),
        }
    }

    fn default_experiment() -> DefaultExperiment {
        paper_experiment()
    }

    fn instantiate(vars: &ClosedLoopVars, values: &Values) -> Result<Self, ModelError> {
        Ok(Self {
            vars: *vars,
            c: Controller::new(ControllerConfig::from_values(&vars.controller, values)?)?,
            plant: vars.plant.plant(values)?,
            control_period: values.get(vars.params.control_period)?,
            cache: None,
        })
    }

    fn calculate_outputs(&mut self, values: &mut Values) -> Result<(), ModelError> {
        let inputs = read_obstacle_inputs(&self.vars.controller.obstacle_inputs, values)?;
        let out = self.evaluate(&inputs)?;
        out.write(&self.vars.controller.outputs, values)?;
        values.set(self.vars.signals.q, (*self.plant.q()).into())?;
        values.set(self.vars.signals.qd, (*self.plant.qd()).into())?;
        Ok(())
    }

    fn do_step(&mut self, values: &mut Values, t: f64, h: f64) -> Result<(), ModelError> {
        let inputs = read_obstacle_inputs(&self.vars.controller.obstacle_inputs, values)?;
        let n = ((h / self.control_period) - 1e-9).ceil().max(1.0);
        // The cap on one doStep's work: at most MAX_SUBSTEPS_PER_STEP plant
        // substeps and as many planner steps in all (each tick takes at
        // least one substep), refused before any work.
        let dt = h / n;
        let substeps = self.plant.substeps(dt).map_or(f64::INFINITY, f64::from);
        let per_tick = substeps.max(self.c.planner_steps(dt));
        // NaN work (a NaN step) is refused too: the test is written so that NaN fails it.
        let work = n * per_tick;
        if work.is_nan() || work > f64::from(MAX_SUBSTEPS_PER_STEP) {
            return Err(ModelError::new(format!(
                "communication step {h} s needs {n} control ticks of {per_tick} plant substeps \
                 or planner steps, more than the cap of {MAX_SUBSTEPS_PER_STEP} per doStep; \
                 take shorter communication steps"
            )));
        }
        let n = n as usize;
        for i in 0..n {
            let ti = if i == 0 { t } else { t + i as f64 * dt };
            let out = self.evaluate(&inputs)?;
            let (q, qd) = (*self.plant.q(), *self.plant.qd());
            self.plant.step(&SVector::from(out.tau), dt)?;
            self.c.advance(ti, dt, &q, &qd, &inputs)?;
            self.cache = None;
        }
        // The outputs at t + h are computed when first read (with the
        // obstacle inputs the master sets next; STEP_WRITES_OUTPUTS = false)
        // and that evaluation is kept for the next step's first tick.
        Ok(())
    }

    fn exit_initialization(&mut self, _values: &mut Values) -> Result<Option<String>, ModelError> {
        Ok(self.c.end_initialisation())
    }

    fn take_messages(&mut self) -> Vec<String> {
        self.c.take_messages()
    }

    fn save(&self, w: &mut Writer) {
        save_plant(&self.plant, w);
        self.c.save(w);
    }

    fn restore(vars: &ClosedLoopVars, values: &Values, r: &mut Reader) -> Result<Self, ModelError> {
        let mut m = Self::instantiate(vars, values)?;
        restore_plant(&mut m.plant, r)?;
        m.c.restore(r)?;
        Ok(m)
    }
}

//! `Gen3Plant`: the Kinova Gen3 7-DOF arm ([`eapf_core::plant::Plant`]:
//! forward dynamics, optional payload and friction mismatch).
//!
//! - Co-simulation: the core plant's integrator (`integrator` 0:
//!   error-controlled substeps starting from `ceil(h / max_step)` equal
//!   ones, RK4 with an error estimate or, with stiff friction, the linearly
//!   implicit ROS34PW2; 1: fixed-step RK4), torques held over the step.
//!   One `doStep` does at most `MAX_SUBSTEPS_PER_STEP` (10⁶) initial
//!   substeps `ceil(h / max_step)`: a longer step is refused with an error
//!   and a message before any work (docs/e-apf.md, "Plant").
//! - Model exchange: continuous states `q`, `qd` (in that order), their
//!   derivatives `der(q) = qd` and `der(qd)` = forward dynamics under
//!   `tau` plus the plant's friction torque (the same right-hand side the
//!   co-simulation integrates), so the importer's solver integrates the
//!   same ODE.
//!
//! The outputs depend on the state only (no direct feedthrough from `tau`);
//! `der(qd)` depends on `tau`, `q` and `qd`.

use crate::declare_variables;
use crate::fmi::{
    DefaultExperiment, Int, Model, ModelError, Reader, Real, Reals, Spec, TableBuilder, Values,
    Writer,
};
use eapf_core::gen3::{self, DOF};
use eapf_core::plant::{Integrator, Plant, PlantConfig};
use nalgebra::{SVector, Vector3};

/// Range of the angle of joint `i` (0-based), rad: the Gen3's position
/// limit where the joint has one (`gen3::POSITION_LIMIT`, from Kinova's
/// URDF), otherwise one full turn either way (continuous joints: any angle
/// is possible, ±2π covers every distinct pose).
pub fn joint_range(i: usize) -> (f64, f64) {
    match gen3::POSITION_LIMIT.get(i).copied().flatten() {
        Some(l) => (-l, l),
        None => (-2.0 * core::f64::consts::PI, 2.0 * core::f64::consts::PI),
    }
}

/// Per-joint ranges of the joint angles (see [`joint_range`]).
pub fn joint_ranges() -> [(f64, f64); DOF] {
    std::array::from_fn(joint_range)
}

declare_variables! {
    /// The plant's inputs, outputs and state derivatives.
    pub struct PlantSignals(t) {
        /// `tau`, joint torques, N·m (input).
        tau: Reals<DOF> = t.reals(
            Spec::input("tau").start(0.0).unit("N.m").joints()
                .describe("Joint torques, held constant over a step"),
        ),
        /// `q`, joint angles, rad (output; continuous state).
        q: Reals<DOF> = t.reals(
            Spec::output("q").unit("rad").nominal(1.0).joints().describe("Joint angles"),
        ),
        /// `qd`, joint velocities, rad/s (output; continuous state).
        qd: Reals<DOF> = t.reals(
            Spec::output("qd").unit("rad/s").nominal(1.0).joints()
                .describe("Joint angular velocities"),
        ),
        /// `ee_position`, end-effector position, base frame, m (output).
        ee_position: Reals<3> = t.reals(
            Spec::output("ee_position").unit("m").xyz()
                .describe("End-effector position, base frame"),
        ),
        /// `ee_velocity`, end-effector linear velocity, base frame, m/s (output).
        ee_velocity: Reals<3> = t.reals(
            Spec::output("ee_velocity").unit("m/s").xyz()
                .describe("End-effector linear velocity, base frame"),
        ),
        /// `der(q)` = `qd`, rad/s (local; model exchange).
        der_q: Reals<DOF> = t.reals(
            Spec::local("der(q)").unit("rad/s").joints()
                .derivative_of(q.vr()).depends_on([qd.vr()])
                .describe("Time derivative of q (= qd)"),
        ),
        /// `der(qd)`, joint accelerations, rad/s² (local; model exchange).
        der_qd: Reals<DOF> = t.reals(
            Spec::local("der(qd)").unit("rad/s2").joints()
                .derivative_of(qd.vr()).depends_on([tau.vr(), q.vr(), qd.vr()])
                .describe("Time derivative of qd: forward dynamics under tau and the friction torque"),
        ),
    }
}

declare_variables! {
    /// The plant's parameters (fixed); the closed-loop FMU declares the same.
    pub struct PlantParams(t) {
        /// `q0`, initial joint angles, rad: the Gen3 position limits
        /// (per joint, so FMI 3.0 lists the scalars `q0[i]`).
        q0: Reals<DOF> = t.reals(
            Spec::parameter("q0").start(0.0).ranges(&joint_ranges()).unit("rad").joints()
                .describe("Initial joint angles"),
        ),
        /// `qd0`, initial joint velocities, rad/s: ±10 rad/s, the paper's
        /// joint velocity bound (Section IV, `gen3::PAPER_VELOCITY_LIMIT`).
        qd0: Reals<DOF> = t.reals(
            Spec::parameter("qd0").start(0.0)
                .range(-gen3::PAPER_VELOCITY_LIMIT, gen3::PAPER_VELOCITY_LIMIT)
                .unit("rad/s").joints().describe("Initial joint angular velocities"),
        ),
        /// `payload_mass`, kg: 0–20 kg, a generous bound for mismatch
        /// studies (not a Kinova rating).
        payload_mass: Real = t.real(
            Spec::parameter("payload_mass").start(0.0).range(0.0, 20.0).unit("kg")
                .describe("Point-mass payload at the end effector (model mismatch)"),
        ),
        /// `payload_com`, m, end-effector frame.
        payload_com: Reals<3> = t.reals(
            Spec::parameter("payload_com").start(0.0).range(-1.0, 1.0).unit("m").xyz()
                .describe("Payload centre of mass in the end-effector frame"),
        ),
        /// `viscous_friction`, N·m·s/rad (torque −b·q̇).
        viscous_friction: Reals<DOF> = t.reals(
            Spec::parameter("viscous_friction").start(0.0).range(0.0, 100.0).unit("N.m.s/rad")
                .joints().describe("Viscous friction (torque -b*qd)"),
        ),
        /// `coulomb_friction`, N·m (torque −f_c·tanh(q̇/v_s)).
        coulomb_friction: Reals<DOF> = t.reals(
            Spec::parameter("coulomb_friction").start(0.0).range(0.0, 50.0).unit("N.m").joints()
                .describe("Coulomb friction (torque -fc*tanh(qd/coulomb_velocity))"),
        ),
        /// `coulomb_velocity`, rad/s.
        coulomb_velocity: Real = t.real(
            Spec::parameter("coulomb_velocity").start(0.01).range(1e-6, 10.0).unit("rad/s")
                .describe("Velocity scale smoothing the Coulomb friction"),
        ),
        /// `max_step`, s: 1 ms default (issue 4: "step configurable, 1 ms
        /// default").
        max_step: Real = t.real(
            Spec::parameter("max_step").start(1e-3).range(1e-6, 0.1).unit("s")
                .describe("Largest internal step; a communication step h starts with ceil(h/max_step) equal substeps, at most 1e6 (a longer doStep is refused)"),
        ),
        /// `integrator`: 0 error-controlled (`Integrator::Adaptive`), 1
        /// fixed-step RK4 (`Integrator::FixedRk4`).
        integrator: Int = t.int(
            Spec::parameter("integrator").start(0).range(0, 1)
                .describe("0: error-controlled substeps (RK4 with an error estimate; Rosenbrock ROS34PW2, \
                           linearly implicit, when friction is stiff); 1: fixed-step RK4, ceil(h/max_step) \
                           equal substeps, refuses stiff friction"),
        ),
        /// `tolerance`: local error tolerance per substep of the
        /// error-controlled integrator (relative and absolute, rad and
        /// rad/s). 1e-6: the accuracy and cost it buys are in docs/e-apf.md
        /// ("Plant"); 1e-12 is the finest f64 can honour with margin.
        tolerance: Real = t.real(
            Spec::parameter("tolerance").start(1e-6).range(1e-12, 1e-2)
                .describe("Local error tolerance per substep (integrator 0), relative and absolute"),
        ),
        /// `payload_inertia`, kg·m²: `[Ixx, Iyy, Izz, Ixy, Ixz, Iyz]` about
        /// the payload's centre of mass, end-effector axes (all 0: a point
        /// mass; else positive definite, checked by `Payload::validate`).
        payload_inertia: Reals<6> = t.reals(
            Spec::parameter("payload_inertia").start(0.0).ranges(&INERTIA_RANGES).unit("kg.m2")
                .describe("Payload inertia about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz"),
        ),
    }
}

/// Declared ranges of a payload inertia `[Ixx, Iyy, Izz, Ixy, Ixz, Iyz]`,
/// kg·m² (a bound for studies, not a Kinova rating): moments 0–10, products
/// ±10. The elements are coupled (positive definite, triangle inequality on
/// the principal moments): `Payload::validate` refuses what no rigid body
/// has, with the reason.
pub const INERTIA_RANGES: [(f64, f64); 6] = [
    (0.0, 10.0),
    (0.0, 10.0),
    (0.0, 10.0),
    (-10.0, 10.0),
    (-10.0, 10.0),
    (-10.0, 10.0),
];

/// `eapf_core::plant::Integrator` of the `integrator` parameter.
fn integrator(code: i32) -> Result<Integrator, ModelError> {
    match code {
        0 => Ok(Integrator::Adaptive),
        1 => Ok(Integrator::FixedRk4),
        _ => Err(ModelError::new(format!(
            "integrator = {code}, expected 0 (error-controlled) or 1 (fixed-step RK4)"
        ))),
    }
}

impl PlantParams {
    /// The plant of these parameters at its initial state.
    pub fn plant(&self, values: &Values) -> Result<Plant<f64, DOF>, ModelError> {
        let config = PlantConfig {
            max_step: values.get(self.max_step)?,
            payload_mass: values.get(self.payload_mass)?,
            payload_com: Vector3::from(values.get(self.payload_com)?),
            payload_inertia: crate::models::controller::inertia_matrix(
                values.get(self.payload_inertia)?,
            ),
            viscous_friction: SVector::from(values.get(self.viscous_friction)?),
            coulomb_friction: SVector::from(values.get(self.coulomb_friction)?),
            coulomb_velocity: values.get(self.coulomb_velocity)?,
            integrator: integrator(values.get(self.integrator)?)?,
            tolerance: values.get(self.tolerance)?,
        };
        Ok(Plant::new(
            &gen3::gen3::<f64>(),
            SVector::from(values.get(self.q0)?),
            SVector::from(values.get(self.qd0)?),
            config,
        )?)
    }
}

/// Appends a plant's state (q, q̇, time) to `w`.
pub fn save_plant(plant: &Plant<f64, DOF>, w: &mut Writer) {
    w.f64s(plant.q().as_slice());
    w.f64s(plant.qd().as_slice());
    w.f64(plant.time());
}

/// Reads a plant state written by [`save_plant`] into `plant`.
pub fn restore_plant(plant: &mut Plant<f64, DOF>, r: &mut Reader) -> Result<(), ModelError> {
    let q = r.f64s::<DOF>()?;
    let qd = r.f64s::<DOF>()?;
    let t = r.f64()?;
    plant.set_state(SVector::from(q), SVector::from(qd), t)?;
    Ok(())
}

/// The plant's variables.
#[derive(Debug, Clone, Copy)]
pub struct PlantVars {
    /// Inputs, outputs, derivatives.
    pub signals: PlantSignals,
    /// Parameters.
    pub params: PlantParams,
}

/// The plant FMU model.
pub struct Gen3Plant {
    vars: PlantVars,
    plant: Plant<f64, DOF>,
}

impl Gen3Plant {
    /// Joint accelerations at `(q, qd)` under `tau`: the right-hand side the
    /// co-simulation integrates (forward dynamics of the true model, with
    /// payload, under `tau` plus the friction torque).
    fn acceleration(&mut self, tau: &SVector<f64, DOF>) -> Result<SVector<f64, DOF>, ModelError> {
        let (q, qd) = (*self.plant.q(), *self.plant.qd());
        Ok(self.plant.acceleration(&q, &qd, tau)?)
    }

    /// Writes the state outputs (q, qd, end-effector position and velocity).
    fn write_state(&mut self, values: &mut Values) -> Result<(), ModelError> {
        let s = self.vars.signals;
        let (p, v) = self.plant.ee_position_velocity()?;
        values.set(s.q, (*self.plant.q()).into())?;
        values.set(s.qd, (*self.plant.qd()).into())?;
        values.set(s.ee_position, p.into())?;
        values.set(s.ee_velocity, v.into())?;
        Ok(())
    }
}

impl Model for Gen3Plant {
    type Vars = PlantVars;
    const IDENTIFIER: &'static str = "Gen3Plant";
    const DESCRIPTION: &'static str =
        "Kinova Gen3 7-DOF arm: rigid-body forward dynamics (modified DH), \
         error-controlled substeps, linearly implicit with stiff friction (co-simulation) or continuous states q, qd \
         (model exchange), optional payload and friction mismatch";
    const MODEL_EXCHANGE: bool = true;

    fn declare(t: &mut TableBuilder) -> PlantVars {
        PlantVars {
            signals: PlantSignals::declare(t),
            params: PlantParams::declare(t),
        }
    }

    fn default_experiment() -> DefaultExperiment {
        DefaultExperiment {
            start_time: 0.0,
            stop_time: 3.0,
            step_size: 1e-3,
            tolerance: Some(1e-8),
        }
    }

    fn instantiate(vars: &PlantVars, values: &Values) -> Result<Self, ModelError> {
        Ok(Self {
            vars: *vars,
            plant: vars.params.plant(values)?,
        })
    }

    fn calculate_outputs(&mut self, values: &mut Values) -> Result<(), ModelError> {
        self.write_state(values)?;
        let s = self.vars.signals;
        let tau = SVector::from(values.get(s.tau)?);
        let qdd = self.acceleration(&tau)?;
        values.set(s.der_q, (*self.plant.qd()).into())?;
        values.set(s.der_qd, qdd.into())?;
        Ok(())
    }

    fn do_step(&mut self, values: &mut Values, _t: f64, h: f64) -> Result<(), ModelError> {
        let tau = SVector::from(values.get(self.vars.signals.tau)?);
        self.plant.step(&tau, h)?;
        self.write_state(values)
    }

    fn save(&self, w: &mut Writer) {
        save_plant(&self.plant, w);
    }

    fn restore(vars: &PlantVars, values: &Values, r: &mut Reader) -> Result<Self, ModelError> {
        let mut m = Self::instantiate(vars, values)?;
        restore_plant(&mut m.plant, r)?;
        Ok(m)
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), ModelError> {
        if x.len() != 2 * DOF {
            return Err(ModelError::new(format!(
                "{} continuous states, expected {}",
                x.len(),
                2 * DOF
            )));
        }
        let q = SVector::<f64, DOF>::from_column_slice(&x[..DOF]);
        let qd = SVector::<f64, DOF>::from_column_slice(&x[DOF..]);
        let t = self.plant.time();
        Ok(self.plant.set_state(q, qd, t)?)
    }

    fn set_time(&mut self, t: f64) -> Result<(), ModelError> {
        let (q, qd) = (*self.plant.q(), *self.plant.qd());
        Ok(self.plant.set_state(q, qd, t)?)
    }

    fn nominals(&self, out: &mut [f64]) {
        // 1 rad and 1 rad/s: the scale of the Gen3's joint motions (the
        // paper's runs stay within ±3 rad and ±2 rad/s).
        out.fill(1.0);
    }
}

//! Shared parts of the Cortex-M4F firmware images that run `eapf-core` on QEMU.
//!
//! - [`ENTRIES`]: the table of measured core entry points. Every binary walks it:
//!   `values` prints each entry's result for the fixed [`STATES`] in `f32` and
//!   `f64`, `measure` paints the stack and brackets each call with the
//!   [`eapf_mark_begin`]/[`eapf_mark_end`] markers (instruction counts, stack
//!   high-water mark), and `nopanic` instantiates all of them in a build whose
//!   panic handler cannot link. **To add an entry point, add one generic function
//!   and one row to [`ENTRIES`]** (and its host twin in
//!   `core/examples/firmware_reference.rs`, which the test compares with).
//! - Output is plain text over semihosting, one record per line, floats as the hex
//!   of their IEEE bits (no float formatting code in the image):
//!   `IN <ty> <state> <name> <hex>...`, `OUT <ty> <state> <entry> <hex>...`,
//!   `MEASURE <id> <entry> <ty> <stack bytes>`.
#![no_std]

pub mod console;
pub mod output;
pub mod probe;

use core::hint::black_box;

use eapf_core::gen3::{gen3, DOF};
use eapf_core::kinematics::{
    ee_jacobian, forward_kinematics, point_jacobian, point_jacobian_world,
};
use eapf_core::{
    coriolis_torque, forward_dynamics, gravity_torque, kinetic_energy, mass_matrix,
    nonlinear_effects, potential_energy, rnea, ArmData, ArmModel, Error, Real,
};
use nalgebra::{SVector, Vector3};

pub use output::{Out, Scalar};
pub use probe::Probe;

/// One fixed input state of the Gen3 (values in f64; `f32` runs round them).
#[derive(Clone, Copy, Debug)]
pub struct StateDef {
    /// Joint angles, rad.
    pub q: [f64; DOF],
    /// Joint velocities, rad/s.
    pub qd: [f64; DOF],
    /// Joint accelerations, rad/s².
    pub qdd: [f64; DOF],
    /// Joint torques for forward dynamics, N·m.
    pub tau: [f64; DOF],
    /// 0-based link of the point Jacobian.
    pub link: usize,
    /// Point on that link, in its DH frame, m.
    pub point: [f64; 3],
}

/// The fixed states: rest at zero, the paper's goal configuration in motion, and
/// a generic state near joint limits of joints 2, 4, 6.
pub const STATES: [StateDef; 3] = [
    StateDef {
        q: [0.0; DOF],
        qd: [0.0; DOF],
        qdd: [0.0; DOF],
        tau: [0.0; DOF],
        link: 6,
        point: [0.0, 0.0, 0.1],
    },
    StateDef {
        // The paper's goal configuration (Section VI, q_goal), rad.
        q: [1.5, -0.8, 0.5, -0.9, 0.6, 0.3, -0.4],
        qd: [0.3, -0.2, 0.5, 0.1, -0.4, 0.6, -0.7],
        qdd: [1.0, -0.5, 0.8, -1.2, 0.3, 2.0, -1.5],
        tau: [2.0, -30.0, 1.5, 10.0, -0.5, 1.0, 0.2],
        link: 3,
        point: [0.02, -0.15, 0.01],
    },
    StateDef {
        q: [-2.1, 2.0, 3.0, 2.4, -1.1, -2.0, 5.5],
        qd: [-1.0, 0.7, 1.2, -0.9, 1.5, -1.1, 2.0],
        qdd: [-3.0, 2.5, 1.5, 4.0, -2.0, 3.0, -5.0],
        tau: [-5.0, 20.0, -3.0, 8.0, 1.0, -2.0, 0.5],
        link: 5,
        point: [-0.01, 0.05, -0.08],
    },
];

/// Index into [`STATES`] used by the `measure` and `nopanic` images.
pub const MEASURED_STATE: usize = 1;

/// The inputs of one run: model and one state, converted to `T`.
#[derive(Clone, Debug)]
pub struct Case<T: Real> {
    /// The Kinova Gen3 (`eapf_core::gen3::gen3`).
    pub model: ArmModel<T, DOF>,
    /// Joint angles, rad.
    pub q: SVector<T, DOF>,
    /// Joint velocities, rad/s.
    pub qd: SVector<T, DOF>,
    /// Joint accelerations, rad/s².
    pub qdd: SVector<T, DOF>,
    /// Joint torques, N·m.
    pub tau: SVector<T, DOF>,
    /// 0-based link of the point Jacobian.
    pub link: usize,
    /// Point on that link, in its DH frame, m.
    pub point: Vector3<T>,
}

impl<T: Real> Case<T> {
    /// The Gen3 and state `s` converted to `T`.
    pub fn new(s: &StateDef) -> Self {
        let v = |a: &[f64; DOF]| SVector::<T, DOF>::from_fn(|i, _| T::lit(a[i]));
        Self {
            model: gen3::<T>(),
            q: v(&s.q),
            qd: v(&s.qd),
            qdd: v(&s.qdd),
            tau: v(&s.tau),
            link: s.link,
            point: Vector3::new(T::lit(s.point[0]), T::lit(s.point[1]), T::lit(s.point[2])),
        }
    }
}

/// A measured entry point, monomorphised for `T`: runs one call inside
/// `probe.region(..)` (setup stays outside) and writes its result to `out`.
pub type RunFn<T> = fn(&Case<T>, &mut dyn Probe, &mut Out<T>) -> Result<(), Error>;

/// One row of the table of measured entry points.
pub struct Entry {
    /// Stable name used in every output record.
    pub name: &'static str,
    /// The `f32` instantiation (absent with feature `skip-f32`, only for a
    /// one-type `nopanic` flash figure).
    #[cfg(not(feature = "skip-f32"))]
    pub f32: RunFn<f32>,
    /// The `f64` instantiation (absent with feature `skip-f64`).
    #[cfg(not(feature = "skip-f64"))]
    pub f64: RunFn<f64>,
}

macro_rules! entry {
    ($name:literal, $f:ident) => {
        Entry {
            name: $name,
            #[cfg(not(feature = "skip-f32"))]
            f32: $f::<f32>,
            #[cfg(not(feature = "skip-f64"))]
            f64: $f::<f64>,
        }
    };
}

/// The table of measured entry points (the one place to add one). The first
/// row, `empty`, is the harness baseline that `measure` subtracts.
pub const ENTRIES: &[Entry] = &[
    entry!("empty", run_empty),
    entry!("forward_kinematics", run_fk),
    entry!("ee_jacobian", run_ee_jacobian),
    entry!("point_jacobian", run_point_jacobian),
    entry!("point_jacobian_world", run_point_jacobian_world),
    entry!("rnea", run_rnea),
    entry!("gravity_torque", run_gravity),
    entry!("nonlinear_effects", run_nle),
    entry!("coriolis_torque", run_coriolis),
    entry!("mass_matrix", run_mass_matrix),
    entry!("forward_dynamics", run_forward_dynamics),
    entry!("kinetic_energy", run_kinetic_energy),
    entry!("potential_energy", run_potential_energy),
    entry!("planner_step", run_planner_step),
    entry!("ctc_step", run_ctc_step),
    entry!("plant_step", run_plant_step),
];

/// Runs `f` inside the probe's region and returns its result. Every call starts
/// from a fresh [`ArmData`] (no cached kinematics), so each count includes the
/// kinematics that call needs. `data` lives in the caller's frame: the measured
/// stack is the call's own.
fn within<T: Real, R>(
    probe: &mut dyn Probe,
    data: &mut ArmData<T, DOF>,
    f: impl FnOnce(&mut ArmData<T, DOF>) -> Result<R, Error>,
) -> Result<R, Error> {
    let mut f = Some(f);
    let mut result = None;
    probe.region(&mut || {
        if let Some(f) = f.take() {
            result = Some(f(&mut *data));
        }
    });
    black_box(result).unwrap_or(Err(Error::InvalidState("probe did not run the region")))
}

fn run_empty<T: Real>(_: &Case<T>, p: &mut dyn Probe, _: &mut Out<T>) -> Result<(), Error> {
    p.region(&mut || {});
    Ok(())
}

fn run_fk<T: Real>(c: &Case<T>, p: &mut dyn Probe, out: &mut Out<T>) -> Result<(), Error> {
    let mut d = ArmData::new();
    let pose = within(p, &mut d, |d| {
        forward_kinematics(&c.model, d, &c.q).copied()
    })?;
    // Rotation row-major, then position.
    out.matrix_row_major(&pose.rot)?;
    out.slice(pose.pos.as_slice())
}

fn run_ee_jacobian<T: Real>(c: &Case<T>, p: &mut dyn Probe, out: &mut Out<T>) -> Result<(), Error> {
    let mut d = ArmData::new();
    let j = within(p, &mut d, |d| ee_jacobian(&c.model, d, &c.q))?;
    out.matrix_row_major(&j)
}

fn run_point_jacobian<T: Real>(
    c: &Case<T>,
    p: &mut dyn Probe,
    out: &mut Out<T>,
) -> Result<(), Error> {
    let mut d = ArmData::new();
    let (pos, j) = within(p, &mut d, |d| {
        point_jacobian(&c.model, d, &c.q, c.link, &c.point)
    })?;
    out.slice(pos.as_slice())?;
    out.matrix_row_major(&j)
}

fn run_point_jacobian_world<T: Real>(
    c: &Case<T>,
    p: &mut dyn Probe,
    out: &mut Out<T>,
) -> Result<(), Error> {
    // The point is taken as given in the base frame here (any point works).
    let mut d = ArmData::new();
    let j = within(p, &mut d, |d| {
        point_jacobian_world(&c.model, d, &c.q, c.link, &c.point)
    })?;
    out.matrix_row_major(&j)
}

fn run_rnea<T: Real>(c: &Case<T>, p: &mut dyn Probe, out: &mut Out<T>) -> Result<(), Error> {
    let mut d = ArmData::new();
    let tau = within(p, &mut d, |d| rnea(&c.model, d, &c.q, &c.qd, &c.qdd))?;
    out.slice(tau.as_slice())
}

fn run_gravity<T: Real>(c: &Case<T>, p: &mut dyn Probe, out: &mut Out<T>) -> Result<(), Error> {
    let mut d = ArmData::new();
    let g = within(p, &mut d, |d| gravity_torque(&c.model, d, &c.q))?;
    out.slice(g.as_slice())
}

fn run_nle<T: Real>(c: &Case<T>, p: &mut dyn Probe, out: &mut Out<T>) -> Result<(), Error> {
    let mut d = ArmData::new();
    let b = within(p, &mut d, |d| nonlinear_effects(&c.model, d, &c.q, &c.qd))?;
    out.slice(b.as_slice())
}

fn run_coriolis<T: Real>(c: &Case<T>, p: &mut dyn Probe, out: &mut Out<T>) -> Result<(), Error> {
    let mut d = ArmData::new();
    let b = within(p, &mut d, |d| coriolis_torque(&c.model, d, &c.q, &c.qd))?;
    out.slice(b.as_slice())
}

fn run_mass_matrix<T: Real>(c: &Case<T>, p: &mut dyn Probe, out: &mut Out<T>) -> Result<(), Error> {
    let mut d = ArmData::new();
    let m = within(p, &mut d, |d| mass_matrix(&c.model, d, &c.q))?;
    out.matrix_row_major(&m)
}

fn run_forward_dynamics<T: Real>(
    c: &Case<T>,
    p: &mut dyn Probe,
    out: &mut Out<T>,
) -> Result<(), Error> {
    let mut d = ArmData::new();
    let qdd = within(p, &mut d, |d| {
        forward_dynamics(&c.model, d, &c.q, &c.qd, &c.tau)
    })?;
    out.slice(qdd.as_slice())
}

fn run_kinetic_energy<T: Real>(
    c: &Case<T>,
    p: &mut dyn Probe,
    out: &mut Out<T>,
) -> Result<(), Error> {
    let mut d = ArmData::new();
    let e = within(p, &mut d, |d| kinetic_energy(&c.model, d, &c.q, &c.qd))?;
    out.slice(&[e])
}

fn run_potential_energy<T: Real>(
    c: &Case<T>,
    p: &mut dyn Probe,
    out: &mut Out<T>,
) -> Result<(), Error> {
    let mut d = ArmData::new();
    let e = within(p, &mut d, |d| potential_energy(&c.model, d, &c.q))?;
    out.slice(&[e])
}

/// One E-APF planner step (project default) on the paper's scene from state
/// `q`, `qd`: the planner is built and synced outside the measured region.
/// Output: the next q and q̇.
fn run_planner_step<T: Real>(
    c: &Case<T>,
    p: &mut dyn Probe,
    out: &mut Out<T>,
) -> Result<(), Error> {
    use eapf_core::collision::gen3_capsules;
    use eapf_core::planner::{Goal, Planner, PlannerConfig};
    use eapf_core::scene::{paper_goal, paper_obstacles};
    let arm = gen3_capsules::<T>();
    let obstacles = paper_obstacles::<T>()?;
    let mut planner = Planner::new(
        &c.model,
        PlannerConfig::eapf(&c.model),
        Goal::Joint(paper_goal()),
        c.q,
    )?;
    planner.sync(c.q, c.qd)?;
    let mut d: ArmData<T, DOF> = ArmData::new();
    let o = within(p, &mut d, |_| planner.step(&c.model, &arm, &obstacles))?;
    out.slice(o.q.as_slice())?;
    out.slice(o.qd.as_slice())
}

/// One computed-torque step (the paper's E-APF gains, saturation on) for the
/// measured `q`, `qd` and the reference (`q + 0.01`, `qd`, `qdd`). Output: τ.
fn run_ctc_step<T: Real>(c: &Case<T>, p: &mut dyn Probe, out: &mut Out<T>) -> Result<(), Error> {
    use eapf_core::control::{ComputedTorque, CtcGains, JointReference};
    let ctc = ComputedTorque::new(CtcGains::paper_eapf(), true)?;
    let reference = JointReference {
        q: c.q.add_scalar(T::lit(0.01)),
        qd: c.qd,
        qdd: c.qdd,
    };
    let mut d: ArmData<T, DOF> = ArmData::new();
    let o = within(p, &mut d, |d| {
        ctc.step(&c.model, d, &c.q, &c.qd, &reference)
    })?;
    out.slice(o.tau.as_slice())
}

/// One 1 ms plant step (one RK4 step of the forward dynamics) under `tau`.
/// Output: the new q and q̇.
fn run_plant_step<T: Real>(c: &Case<T>, p: &mut dyn Probe, out: &mut Out<T>) -> Result<(), Error> {
    use eapf_core::plant::{Integrator, Plant, PlantConfig};
    let mut plant = Plant::new(
        &c.model,
        c.q,
        c.qd,
        PlantConfig {
            integrator: Integrator::FixedRk4, // fixed cost: one RK4 step
            ..PlantConfig::default()
        },
    )?;
    let mut d: ArmData<T, DOF> = ArmData::new();
    within(p, &mut d, |_| plant.step(&c.tau, T::lit(1e-3)))?;
    out.slice(plant.q().as_slice())?;
    out.slice(plant.qd().as_slice())
}

//! The controller FMU's first-order parameters (`scheme`, `first_order_*`,
//! `velocity_sign`) build exactly the core's first-order planners: in
//! reactive mode with ideal feedback (the next measured state is the
//! reference just read) the FMU's `q_d` equals the native
//! `eapf_core::planner::Planner` bit for bit, for the paper-best preset and
//! for every parameter edited.

use eapf_core::collision::gen3_capsules;
use eapf_core::gen3::gen3;
use eapf_core::geometry::{Obstacle, Shape};
use eapf_core::planner::{
    AttractionPoint, FirstOrder, FirstOrderCommand, Goal, IntegrationScheme, Planner,
    PlannerConfig, VelocityDifference,
};
use eapf_core::scene::paper_start;
use eapf_fmu::fmi::Instance;
use eapf_fmu::models::controller::kind;
use nalgebra::Vector3;

mod common;
use common::{instance, ByName};

/// The paper's obstacles (Section VI; `eapf_core::scene`): cylinder (centre,
/// radius, height) and two spheres (centre, radius), m; the paper's goal, rad.
const CYLINDER: ([f64; 3], f64, f64) = ([0.0, 0.7, 0.90], 0.075, 0.15);
const SPHERES: [([f64; 3], f64); 2] = [([0.0, 0.3, 1.0], 0.1), ([-0.3, 0.1, 1.1], 0.1)];
const GOAL: [f64; 7] = [1.5, -0.8, 0.5, -0.9, 0.6, 0.3, -0.4];

fn native_obstacles() -> Vec<Obstacle<f64>> {
    let v = |a: [f64; 3]| Vector3::new(a[0], a[1], a[2]);
    let (c, r, h) = CYLINDER;
    let mut o = vec![Obstacle::fixed(Shape::cylinder_z(v(c), r, h).unwrap())];
    for (c, r) in SPHERES {
        o.push(Obstacle::fixed(Shape::sphere(v(c), r).unwrap()));
    }
    o
}

fn configure(
    i: &mut Instance,
    cfg: &PlannerConfig<f64, 7>,
    ints: &[(&str, i32)],
    flags: &[(&str, bool)],
    reals: &[(&str, f64)],
) {
    i.set_int("mode", 1);
    for (name, x) in [
        ("gamma", cfg.field.gamma),
        ("k_a", cfg.field.k_a),
        ("k_r", cfg.field.k_r),
        ("rho_o", cfg.field.rho_o),
        ("planner_dt", cfg.dt),
    ] {
        i.set_reals(name, &[x]);
    }
    i.set_flag("goal_factor", cfg.goal_factor.enabled);
    i.set_flag("escape", cfg.escape.enabled);
    i.set_int("scheme", 1);
    for (n, x) in ints {
        i.set_int(n, *x);
    }
    for (n, x) in flags {
        i.set_flag(n, *x);
    }
    for (n, x) in reals {
        i.set_reals(n, &[*x]);
    }
    i.set_reals("q_goal", &GOAL);
    let (c, r, h) = CYLINDER;
    let mut slots = vec![(kind::CYLINDER, r, 0.5 * h, c)];
    for (c, r) in SPHERES {
        slots.push((kind::SPHERE, r, 0.05, c));
    }
    for (k, (kd, radius, half_length, centre)) in slots.into_iter().enumerate() {
        let n = k + 1;
        i.set_int(&format!("obstacle{n}_kind"), kd);
        i.set_reals(&format!("obstacle{n}_radius"), &[radius]);
        i.set_reals(&format!("obstacle{n}_half_length"), &[half_length]);
        i.set_reals(&format!("obstacle{n}_position0"), &centre);
    }
    i.set_int("obstacle4_kind", kind::NONE);
    // The native run is the paper's table-less scene: slot 5 (the table) off.
    i.set_int("obstacle5_kind", kind::NONE);
}

/// `n` FMU steps with ideal feedback against the native planner.
fn compare(
    cfg: PlannerConfig<f64, 7>,
    ints: &[(&str, i32)],
    flags: &[(&str, bool)],
    reals: &[(&str, f64)],
    n: usize,
) {
    let mut i = instance("Gen3Controller");
    configure(&mut i, &cfg, ints, flags, reals);
    let mut q: [f64; 7] = paper_start::<f64>().into();
    let mut qd = [0.0; 7];
    i.setup_experiment(None, 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.set_reals("q", &q);
    i.set_reals("qd", &qd);
    i.exit_initialization_mode().unwrap();
    let model = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    let obstacles = native_obstacles();
    let mut native = Planner::new(&model, cfg, Goal::Joint(GOAL.into()), paper_start()).unwrap();
    let vrs: Vec<u32> = ["q_d", "qd_d"]
        .iter()
        .flat_map(|name| ByName::vrs(&i, name))
        .collect();
    for k in 0..n {
        i.set_reals("q", &q);
        i.set_reals("qd", &qd);
        let mut out = vec![0.0; vrs.len()];
        i.get_float64(&vrs, &mut out).unwrap();
        i.do_step(i.time(), cfg.dt).unwrap();
        // The output read before step k is the planner's state after k + 1
        // steps (the first step is taken at initialisation).
        let s = native.step(&model, &arm, &obstacles).unwrap();
        let want: [f64; 7] = (*native.q()).into();
        assert_eq!(&out[..7], &want[..], "step {k} ({:?})", s.status);
        q.copy_from_slice(&out[..7]);
        qd.copy_from_slice(&out[7..14]);
    }
}

#[test]
fn first_order_parameters_build_the_core_planners() {
    let m = gen3::<f64>();
    // The paper-best reading: FMU defaults of the first_order_* parameters.
    compare(PlannerConfig::first_order_step_eapf(&m), &[], &[], &[], 120);
    compare(PlannerConfig::first_order_step_apf(&m), &[], &[], &[], 120);
    // Every parameter edited.
    let mut c = PlannerConfig::first_order_step_eapf(&m);
    c.scheme = IntegrationScheme::FirstOrder(FirstOrder {
        command: FirstOrderCommand::NormalisedStep {
            step: 0.02,
            braking: 0.1,
        },
        attraction: AttractionPoint::EndEffector,
        attractive_velocity_term: false,
        repulsive_velocity_term: true,
        difference: VelocityDifference::PerSecond,
    });
    let c = c.with_paper_velocity_sign();
    compare(
        c,
        &[
            ("first_order_attraction", 1),
            ("first_order_difference", 1),
            ("velocity_sign", 1),
        ],
        &[
            ("first_order_attractive_term", false),
            ("first_order_repulsive_term", true),
        ],
        &[("first_order_step", 0.02), ("first_order_braking", 0.1)],
        80,
    );
    let mut v = PlannerConfig::first_order_step_eapf(&m);
    v.scheme = IntegrationScheme::FirstOrder(FirstOrder {
        command: FirstOrderCommand::Velocity,
        ..FirstOrder::normalised_step()
    });
    compare(v, &[("first_order_command", 0)], &[], &[], 80);
}

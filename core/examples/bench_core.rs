//! Timing of the core's kinematics and dynamics on the Gen3, one line per
//! operation, `op=<name> ns=<ns per call>`: the same format and protocol as
//! `scripts/bench_pinocchio.cpp`, so `scripts/bench_pinocchio.py` can alternate
//! the two programs in one run and print ratios.
//!
//! ```text
//! cargo run --release -p eapf-core --example bench_core -- [BUDGET_MS] [--f32]
//! cargo run --release -p eapf-core --example bench_core -- --count OP[_f32] N   # run OP N times, print nothing
//! ```
//!
//! Protocol: 256 random states (q, q̇, q̈, τ); every call takes the next state,
//! so the kinematics cache in `ArmData` never hits (each figure includes the
//! forward kinematics the operation needs, as Pinocchio's do). The batch size is
//! calibrated to about BUDGET_MS/15 (default 150 ms in all); the figure is the
//! median of 15 batches. What each name measures (ours / Pinocchio's):
//!
//! - `fk`: `forward_kinematics` (all link frames and the end effector) /
//!   `forwardKinematics` (joint placements).
//! - `ee_jacobian`: `ee_jacobian` / `computeFrameJacobian(LOCAL_WORLD_ALIGNED)`.
//! - `all_jacobians`: `joint_jacobians` (FK plus the 6×N spatial Jacobian of
//!   every joint, base frame) / `computeJointJacobians` (the same quantity).
//! - `point_jacobians` (ours only): FK plus the 3×N position Jacobian of a point
//!   on every link (N `point_jacobian` calls).
//! - `rnea`, `gravity`, `nle` (C q̇ + G), `crba` (`mass_matrix`, full symmetric
//!   matrix / Pinocchio's upper triangle), `crba_cholesky_solve`
//!   (`mass_matrix` + Cholesky + solve), `forward_dynamics` (ours: C q̇ + G,
//!   CRBA, Cholesky solve / Pinocchio: ABA).
//! - Ours only (no Pinocchio counterpart): `planner_step` (one default E-APF
//!   step on the paper's scene, 3 obstacles × 9 capsules, from states along the
//!   planned path with q̇ = 0.2 rad/s), `planner_step_apf` (classic APF, same
//!   states), `planner_step_10` (E-APF, the paper's 3 obstacles and 7 more:
//!   spheres, cylinders and boxes around the arm), `ctc_step` (one computed-
//!   torque step), `plant_step` (one 1 ms RK4 plant step).

use eapf_core::collision::gen3_capsules;
use eapf_core::control::{ComputedTorque, CtcGains, JointReference};
use eapf_core::gen3::gen3;
use eapf_core::geometry::{Obstacle, Shape};
use eapf_core::kinematics::{ee_jacobian, forward_kinematics, joint_jacobians, point_jacobian};
use eapf_core::planner::{plan, Goal, PlannedPath, Planner, PlannerConfig};
use eapf_core::plant::{Plant, PlantConfig};
use eapf_core::scene::{paper_goal, paper_obstacles, paper_start};
use eapf_core::*;
use nalgebra::{Matrix3, SVector, Vector3};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use std::hint::black_box;
use std::time::Instant;

const S: usize = 256;

fn time_op(mut f: impl FnMut(usize), budget_ms: f64) -> f64 {
    let mut iters: usize = 64;
    loop {
        let t0 = Instant::now();
        for k in 0..iters {
            f(k % S);
        }
        let ms = t0.elapsed().as_secs_f64() * 1e3;
        if ms > budget_ms / 15.0 || iters > (1 << 26) {
            break;
        }
        iters *= 2;
    }
    let mut ns: Vec<f64> = (0..15)
        .map(|_| {
            let t0 = Instant::now();
            for k in 0..iters {
                f(k % S);
            }
            t0.elapsed().as_secs_f64() * 1e9 / iters as f64
        })
        .collect();
    ns.sort_by(f64::total_cmp);
    ns[ns.len() / 2]
}

struct States<T: Real> {
    q: Vec<SVector<T, 7>>,
    qd: Vec<SVector<T, 7>>,
    qdd: Vec<SVector<T, 7>>,
    tau: Vec<SVector<T, 7>>,
}

fn states<T: Real>() -> States<T> {
    let mut rng = StdRng::seed_from_u64(20240607);
    let mut draw = |scale: f64| -> Vec<SVector<T, 7>> {
        (0..S)
            .map(|_| SVector::from_fn(|_, _| T::lit(scale * rng.gen_range(-1.0..1.0))))
            .collect()
    };
    States {
        q: draw(core::f64::consts::PI),
        qd: draw(2.0),
        qdd: draw(5.0),
        tau: draw(10.0),
    }
}

/// How to measure one operation: time it (ns per call) or only run it `n`
/// times (for instruction counting under `valgrind --tool=callgrind`).
#[derive(Clone, Copy)]
enum Mode<'a> {
    Time(f64),
    Count(&'a str, usize),
}

fn run<T: Real>(suffix: &str, mode: Mode) {
    let model = gen3::<T>();
    let mut data = ArmData::<T, 7>::new();
    let s = states::<T>();
    let report = |name: &str, ns: Option<f64>| {
        if let Some(ns) = ns {
            println!("op={name}{suffix} ns={ns:.1}");
        }
    };
    let time_op = |name: &str, mut f: Box<dyn FnMut(usize) + '_>, _budget: ()| -> Option<f64> {
        match mode {
            Mode::Time(budget) => Some(time_op(&mut *f, budget)),
            Mode::Count(op, n) => {
                if op == name {
                    for k in 0..n {
                        f(k % S);
                    }
                }
                None
            }
        }
    };
    let budget = ();
    // A control point per link (m, link frame), as the planner places them.
    let point = Vector3::new(T::lit(0.0), T::lit(-0.05), T::lit(0.05));

    report(
        "fk",
        time_op(
            "fk",
            Box::new(|k| {
                let p = forward_kinematics(&model, &mut data, black_box(&s.q[k]));
                black_box(p.map(|p| p.pos[0]).ok());
            }),
            budget,
        ),
    );
    report(
        "ee_jacobian",
        time_op(
            "ee_jacobian",
            Box::new(|k| {
                black_box(ee_jacobian(&model, &mut data, black_box(&s.q[k])).ok());
            }),
            budget,
        ),
    );
    report(
        "all_jacobians",
        time_op(
            "all_jacobians",
            Box::new(|k| {
                black_box(joint_jacobians(&model, &mut data, black_box(&s.q[k])).ok());
            }),
            budget,
        ),
    );
    report(
        "point_jacobians",
        time_op(
            "point_jacobians",
            Box::new(|k| {
                let q = black_box(&s.q[k]);
                for link in 0..7 {
                    black_box(point_jacobian(&model, &mut data, q, link, &point).ok());
                }
            }),
            budget,
        ),
    );
    report(
        "rnea",
        time_op(
            "rnea",
            Box::new(|k| {
                black_box(rnea(&model, &mut data, black_box(&s.q[k]), &s.qd[k], &s.qdd[k]).ok());
            }),
            budget,
        ),
    );
    report(
        "gravity",
        time_op(
            "gravity",
            Box::new(|k| {
                black_box(gravity_torque(&model, &mut data, black_box(&s.q[k])).ok());
            }),
            budget,
        ),
    );
    report(
        "nle",
        time_op(
            "nle",
            Box::new(|k| {
                black_box(nonlinear_effects(&model, &mut data, black_box(&s.q[k]), &s.qd[k]).ok());
            }),
            budget,
        ),
    );
    report(
        "crba",
        time_op(
            "crba",
            Box::new(|k| {
                black_box(mass_matrix(&model, &mut data, black_box(&s.q[k])).ok());
            }),
            budget,
        ),
    );
    report(
        "crba_cholesky_solve",
        time_op(
            "crba_cholesky_solve",
            Box::new(|k| {
                let m = mass_matrix(&model, &mut data, black_box(&s.q[k]));
                let x = m
                    .ok()
                    .and_then(nalgebra::Cholesky::new)
                    .map(|c| c.solve(&s.tau[k]));
                black_box(x);
            }),
            budget,
        ),
    );
    report(
        "forward_dynamics",
        time_op(
            "forward_dynamics",
            Box::new(|k| {
                black_box(
                    forward_dynamics(&model, &mut data, black_box(&s.q[k]), &s.qd[k], &s.tau[k])
                        .ok(),
                );
            }),
            budget,
        ),
    );
}

/// The paper's three obstacles and seven more around the arm (spheres,
/// cylinders, boxes, static), for a 10-obstacle planner step.
fn ten_obstacles<T: Real>() -> Vec<Obstacle<T>> {
    let v = |x: f64, y: f64, z: f64| Vector3::new(T::lit(x), T::lit(y), T::lit(z));
    let mut out: Vec<Obstacle<T>> = paper_obstacles::<T>().expect("paper scene").to_vec();
    let more = [
        Shape::sphere(v(0.45, 0.35, 0.55), T::lit(0.08)),
        Shape::sphere(v(-0.4, -0.45, 0.7), T::lit(0.12)),
        Shape::cylinder_z(v(0.5, -0.3, 0.4), T::lit(0.06), T::lit(0.5)),
        Shape::cylinder(
            v(-0.2, 0.6, 0.35),
            v(1.0, 0.0, 0.3),
            T::lit(0.05),
            T::lit(0.2),
        ),
        Shape::aabb(v(0.0, -0.6, 0.9), v(0.15, 0.05, 0.1)),
        Shape::cuboid(
            v(0.55, 0.1, 1.05),
            Matrix3::new(
                T::lit(0.8),
                T::lit(-0.6),
                T::zero(),
                T::lit(0.6),
                T::lit(0.8),
                T::zero(),
                T::zero(),
                T::zero(),
                T::one(),
            ),
            v(0.05, 0.2, 0.05),
        ),
        Shape::aabb(v(-0.6, 0.2, 0.25), v(0.1, 0.1, 0.25)),
    ];
    for s in more {
        out.push(Obstacle::fixed(s.expect("valid obstacle")));
    }
    out
}

/// Planner, controller and plant steps (ours only).
fn run_control<T: Real>(suffix: &str, mode: Mode) {
    let model = gen3::<T>();
    let arm = gen3_capsules::<T>();
    let paper = paper_obstacles::<T>().expect("paper scene");
    let ten = ten_obstacles::<T>();
    let goal = Goal::Joint(paper_goal());
    let path: PlannedPath<T, 7, 1024> = plan(
        &model,
        &arm,
        &paper,
        PlannerConfig::eapf(&model),
        goal,
        paper_start(),
        T::lit(0.01),
    )
    .expect("plans");
    let states: Vec<SVector<T, 7>> = path.waypoints.iter().map(|w| w.q).collect();
    let qd = SVector::<T, 7>::repeat(T::lit(0.2));
    let run_op = |name: &str, f: &mut dyn FnMut(usize)| match mode {
        Mode::Time(budget) => println!("op={name}{suffix} ns={:.1}", time_op(f, budget)),
        Mode::Count(op, n) => {
            if op == name {
                for k in 0..n {
                    f(k);
                }
            }
        }
    };
    for (name, cfg, obstacles) in [
        ("planner_step", PlannerConfig::eapf(&model), &paper[..]),
        ("planner_step_apf", PlannerConfig::apf(&model), &paper[..]),
        ("planner_step_10", PlannerConfig::eapf(&model), &ten[..]),
    ] {
        let mut planner = Planner::new(&model, cfg, goal, paper_start()).expect("planner");
        run_op(name, &mut |k| {
            let _ = planner.sync(states[k % states.len()], qd);
            black_box(planner.step(&model, &arm, black_box(obstacles)).ok());
        });
    }
    let ctc = ComputedTorque::new(CtcGains::paper_eapf(), true).expect("gains");
    let mut data = ArmData::new();
    let reference = JointReference::hold(paper_goal());
    run_op("ctc_step", &mut |k| {
        let q = &states[k % states.len()];
        black_box(
            ctc.step(&model, &mut data, black_box(q), &qd, &reference)
                .ok(),
        );
    });
    let mut plant = Plant::new(
        &model,
        paper_start(),
        SVector::zeros(),
        PlantConfig::default(),
    )
    .expect("plant");
    let tau = SVector::<T, 7>::repeat(T::lit(0.1));
    run_op("plant_step", &mut |k| {
        let _ = plant.set_state(states[k % states.len()], qd, T::zero());
        black_box(plant.step(black_box(&tau), T::lit(1e-3)).ok());
    });
}

fn main() {
    let mut budget = 150.0;
    let mut f32_too = false;
    let mut count: Option<(String, usize)> = None;
    let usage = || -> ! {
        eprintln!("usage: bench_core [BUDGET_MS] [--f32] | --count OP[_f32] N");
        std::process::exit(2)
    };
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        if a == "--f32" {
            f32_too = true;
        } else if a == "--count" {
            let op = args.next().unwrap_or_else(|| usage());
            let n = args
                .next()
                .and_then(|n| n.parse().ok())
                .unwrap_or_else(|| usage());
            count = Some((op, n));
        } else if let Ok(b) = a.parse::<f64>() {
            budget = b;
        } else {
            usage();
        }
    }
    match &count {
        Some((op, n)) => match op.strip_suffix("_f32") {
            Some(op32) => {
                run::<f32>("_f32", Mode::Count(op32, *n));
                run_control::<f32>("_f32", Mode::Count(op32, *n));
            }
            None => {
                run::<f64>("", Mode::Count(op, *n));
                run_control::<f64>("", Mode::Count(op, *n));
            }
        },
        None => {
            run::<f64>("", Mode::Time(budget));
            run_control::<f64>("", Mode::Time(budget));
            if f32_too {
                run::<f32>("_f32", Mode::Time(budget));
                run_control::<f32>("_f32", Mode::Time(budget));
            }
        }
    }
}

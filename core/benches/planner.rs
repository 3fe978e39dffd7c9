//! Criterion benchmark of one planner step on the paper's scene (three
//! obstacles, the Gen3's 9 capsules), f64 and f32, for the classic APF and the
//! default E-APF, and of one computed-torque step and one 1 ms plant step.
//! Each planner iteration steps from a different state along the planned path
//! (synced into the planner), so nothing is cached between iterations.
//!
//! Run: `cargo bench -p eapf-core --bench planner`.
#![allow(missing_docs)] // criterion_group! defines an undocumented `pub fn`

use criterion::{criterion_group, criterion_main, Criterion};
use eapf_core::collision::gen3_capsules;
use eapf_core::control::{ComputedTorque, CtcGains, JointReference};
use eapf_core::gen3::gen3;
use eapf_core::planner::{plan, Goal, PlannedPath, Planner, PlannerConfig};
use eapf_core::plant::{Plant, PlantConfig};
use eapf_core::scene::{paper_goal, paper_obstacles, paper_start};
use eapf_core::{ArmData, Real};
use nalgebra::SVector;
use std::hint::black_box;

fn bench_planner<T: Real>(c: &mut Criterion, name: &str) {
    let model = gen3::<T>();
    let arm = gen3_capsules::<T>();
    let obstacles = paper_obstacles::<T>().expect("paper obstacles");
    let goal = Goal::Joint(paper_goal());
    // States along the default plan: realistic proximity to the obstacles.
    let path: PlannedPath<T, 7, 1024> = plan(
        &model,
        &arm,
        &obstacles,
        PlannerConfig::eapf(&model),
        goal,
        paper_start(),
        T::lit(0.01),
    )
    .expect("plans");
    let states: Vec<SVector<T, 7>> = path.waypoints.iter().map(|w| w.q).collect();
    let mut g = c.benchmark_group(format!("planner_step_{name}"));
    for (label, cfg) in [
        ("apf", PlannerConfig::apf(&model)),
        ("eapf", PlannerConfig::eapf(&model)),
    ] {
        let mut planner = Planner::new(&model, cfg, goal, paper_start()).expect("planner");
        let mut k = 0;
        g.bench_function(label, |b| {
            b.iter(|| {
                k = (k + 1) % states.len();
                let qd = SVector::<T, 7>::repeat(T::lit(0.2));
                let _ = planner.sync(states[k], qd);
                black_box(planner.step(&model, &arm, &obstacles))
            })
        });
    }
    let ctc = ComputedTorque::new(CtcGains::paper_eapf(), true).expect("gains");
    let mut data = ArmData::new();
    let mut k = 0;
    g.bench_function("computed_torque", |b| {
        b.iter(|| {
            k = (k + 1) % states.len();
            let r = JointReference::hold(paper_goal());
            black_box(ctc.step(&model, &mut data, &states[k], &SVector::zeros(), &r))
        })
    });
    let mut plant = Plant::new(
        &model,
        paper_start(),
        SVector::zeros(),
        PlantConfig::default(),
    )
    .expect("plant");
    g.bench_function("plant_step_1ms", |b| {
        b.iter(|| {
            let tau = SVector::<T, 7>::repeat(T::lit(0.1));
            let _ = plant.set_state(paper_start(), SVector::zeros(), T::zero());
            black_box(plant.step(&tau, T::lit(1e-3)))
        })
    });
    g.finish();
}

fn benches(c: &mut Criterion) {
    bench_planner::<f64>(c, "f64");
    bench_planner::<f32>(c, "f32");
}

criterion_group!(planner_benches, benches);
criterion_main!(planner_benches);

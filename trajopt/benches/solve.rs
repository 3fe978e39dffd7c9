//! Solve time of the trajectory optimiser for 20, 30, 50 and 100 waypoints, in
//! the two regimes: λ = 100 (no limit active: one linear solve, closed-form
//! T_f) and λ = 1e7 with the paper's limits (golden-section search with a
//! clarabel QP per joint and candidate T_f).
#![allow(missing_docs)] // criterion_group! defines an undocumented `pub fn`

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use eapf_trajopt::{optimise, FreeSpace, Limits, Options};
use std::hint::black_box;
use std::time::Duration;

/// The paper's goal from q = 0.
const GOAL: [f64; 7] = [1.5, -0.8, 0.5, -0.9, 0.6, 0.3, -0.4];

/// A planner-like curved path of 400 points from 0 to the paper's goal.
fn path() -> Vec<[f64; 7]> {
    (0..400)
        .map(|i| {
            let s = i as f64 / 399.0;
            core::array::from_fn(|j| {
                GOAL[j] * s + 0.3 * (std::f64::consts::PI * s).sin() * (3.0 * s + j as f64).sin()
            })
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let path = path();
    let limits = Limits::paper();
    let mut group = c.benchmark_group("trajopt");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(3));
    for (regime, lambda) in [("closed_form", 100.0), ("limits_active", 1e7)] {
        for waypoints in [20usize, 30, 50, 100] {
            let opts = Options {
                lambda,
                waypoints,
                max_waypoints: 100,
                ..Options::default()
            };
            let sol = optimise(&path, &limits, &opts, &mut FreeSpace).expect("solve");
            eprintln!(
                "{regime} {waypoints} waypoints: {} used, {} control points, T_f {:.4} s, {} QP solves, limits active {}",
                sol.waypoints_used,
                sol.trajectory.len(),
                sol.duration,
                sol.qp_solves,
                sol.limits_active
            );
            group.bench_with_input(BenchmarkId::new(regime, waypoints), &opts, |b, o| {
                b.iter(|| optimise(black_box(&path), &limits, o, &mut FreeSpace).expect("solve"))
            });
        }
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

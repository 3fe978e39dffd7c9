//! Solve time of the trajectory optimiser on the 400-point curved path of
//! `benches/solve.rs`, one line per case, for timing and for instruction counts.
//!
//! ```text
//! cargo run --release -p eapf-trajopt --example bench_trajopt            # ms per solve, medians
//! cargo run --release -p eapf-trajopt --example bench_trajopt -- --count REGIME WAYPOINTS N
//! ```
//!
//! Regimes: `closed_form` (λ = 100: no limit active, one linear solve and the
//! closed-form T_f) and `limits_active` (λ = 1e7 with the paper's limits: the
//! duration search with a QP per joint and candidate T_f). Each line:
//! `case=<regime>/<waypoints> ms=<median> qp_solves=<n> t_f=<s>`.

use eapf_trajopt::{optimise, FreeSpace, Limits, Options};
use std::hint::black_box;
use std::time::Instant;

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

fn options(regime: &str, waypoints: usize) -> Options {
    let lambda = if regime == "closed_form" { 100.0 } else { 1e7 };
    Options {
        lambda,
        waypoints,
        max_waypoints: 100,
        ..Options::default()
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let path = path();
    let limits = Limits::paper();
    if args.first().map(String::as_str) == Some("--count") {
        let (regime, w, n) = (&args[1], args[2].parse().unwrap(), args[3].parse().unwrap());
        let o = options(regime, w);
        for _ in 0..n {
            black_box(optimise(black_box(&path), &limits, &o, &mut FreeSpace).expect("solve"));
        }
        return;
    }
    for regime in ["closed_form", "limits_active"] {
        for w in [20usize, 30, 50, 100] {
            let o = options(regime, w);
            let sol = optimise(&path, &limits, &o, &mut FreeSpace).expect("solve");
            let reps = if regime == "closed_form" { 20 } else { 3 };
            let mut ms: Vec<f64> = (0..7)
                .map(|_| {
                    let t0 = Instant::now();
                    for _ in 0..reps {
                        black_box(
                            optimise(black_box(&path), &limits, &o, &mut FreeSpace).expect("solve"),
                        );
                    }
                    t0.elapsed().as_secs_f64() * 1e3 / reps as f64
                })
                .collect();
            ms.sort_by(f64::total_cmp);
            println!(
                "case={regime}/{w} ms={:.3} qp_solves={} t_f={:.6} waypoints_used={} limits_active={}",
                ms[3], sol.qp_solves, sol.duration, sol.waypoints_used, sol.limits_active
            );
        }
    }
}

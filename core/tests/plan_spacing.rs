//! Whole-path planning honours the requested waypoint spacing: consecutive
//! waypoints are at most `spacing` apart, or the call fails with a typed
//! capacity error; nothing is thinned.

use eapf_core::collision::gen3_capsules;
use eapf_core::gen3::gen3;
use eapf_core::planner::*;
use eapf_core::scene::{paper_goal, paper_obstacles, paper_start};
use eapf_core::Error;
use nalgebra::SVector;

type Q = SVector<f64, 7>;

fn streamed(spacing: f64) -> (Vec<Waypoint<f64, 7>>, PlanSummary<f64, 7>) {
    let model = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    let obstacles = paper_obstacles::<f64>().unwrap();
    let mut out = Vec::new();
    let s = plan_with(
        &model,
        &arm,
        &obstacles,
        PlannerConfig::eapf(&model),
        Goal::Joint(paper_goal()),
        paper_start(),
        spacing,
        |w| {
            out.push(*w);
            Ok(())
        },
    )
    .unwrap();
    (out, s)
}

/// The planner's own states, step by step (the truth the waypoints sample).
fn states() -> Vec<(f64, Q)> {
    let model = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    let obstacles = paper_obstacles::<f64>().unwrap();
    let cfg = PlannerConfig::eapf(&model);
    let mut p = Planner::new(&model, cfg, Goal::Joint(paper_goal()), paper_start()).unwrap();
    let mut out = vec![(0.0, paper_start())];
    for _ in 0..cfg.max_steps {
        let o = p.step(&model, &arm, &obstacles).unwrap();
        out.push((p.time(), o.q));
        if o.status != StepStatus::Moving && o.status != StepStatus::Escaping {
            break;
        }
    }
    out
}

#[test]
fn consecutive_waypoints_are_at_most_the_spacing_apart() {
    let truth = states();
    let length: f64 = truth.windows(2).map(|w| (w[1].1 - w[0].1).norm()).sum();
    // 0.002 rad is shorter than most steps (up to ~0.01 rad): those are subdivided.
    for spacing in [0.3, 0.01, 0.002] {
        let (w, s) = streamed(spacing);
        assert_eq!(s.outcome, Outcome::Reached);
        assert_eq!(s.waypoints, w.len());
        assert_eq!(w[0].q, paper_start::<f64>());
        assert_eq!(w[0].t, 0.0);
        assert_eq!(w.last().unwrap().q, truth.last().unwrap().1);
        let mut longest: f64 = 0.0;
        for pair in w.windows(2) {
            let gap = (pair[1].q - pair[0].q).norm();
            longest = longest.max(gap);
            assert!(gap <= spacing * (1.0 + 1e-12), "gap {gap} > {spacing}");
            assert!(pair[1].t >= pair[0].t);
        }
        // No thinning: at least one waypoint per `spacing` of path length.
        assert!(
            w.len() as f64 >= length / spacing,
            "{} for {length}/{spacing}",
            w.len()
        );
        // Every waypoint is a planner state or on a step's straight segment.
        for p in &w {
            let on = truth.windows(2).any(|seg| {
                let (a, b) = (seg[0].1, seg[1].1);
                let d = b - a;
                let dd = d.norm_squared();
                let t = if dd > 0.0 {
                    ((p.q - a).dot(&d) / dd).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                (a + d * t - p.q).norm() < 1e-12
            });
            assert!(on, "waypoint off the planner's path");
        }
        println!(
            "spacing {spacing}: {} waypoints, longest gap {longest:.6}",
            w.len()
        );
    }
}

#[test]
fn a_full_buffer_is_a_capacity_error_not_a_thinner_path() {
    let model = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    let obstacles = paper_obstacles::<f64>().unwrap();
    let run = |spacing: f64| {
        plan::<f64, 7, 128, _>(
            &model,
            &arm,
            &obstacles,
            PlannerConfig::eapf(&model),
            Goal::Joint(paper_goal()),
            paper_start(),
            spacing,
        )
    };
    // The paper's path is about 3.7 rad long: 0.01 rad needs ~370 waypoints.
    assert_eq!(
        run(0.01).unwrap_err(),
        Error::CapacityExceeded("path waypoints at the requested spacing")
    );
    // 0.05 rad fits in 128, with every gap at most 0.05.
    let p = run(0.05).unwrap();
    assert_eq!(p.outcome, Outcome::Reached);
    assert!(p
        .waypoints
        .windows(2)
        .all(|w| (w[1].q - w[0].q).norm() <= 0.05 * (1.0 + 1e-12)));
    // A sink's error ends the plan with it.
    let mut n = 0;
    let r = plan_with(
        &model,
        &arm,
        &obstacles,
        PlannerConfig::eapf(&model),
        Goal::Joint(paper_goal()),
        paper_start(),
        0.01,
        |_| {
            n += 1;
            if n > 10 {
                Err(Error::CapacityExceeded("test sink"))
            } else {
                Ok(())
            }
        },
    );
    assert_eq!(r.unwrap_err(), Error::CapacityExceeded("test sink"));
    for bad in [0.0, -0.1, f64::NAN, f64::INFINITY] {
        assert!(matches!(run(bad), Err(Error::OutOfRange(_))));
    }
}

/// A spacing far finer than a planner step is refused with a capacity error
/// at the first long step, at bounded cost (it once counted to 2³² pieces per
/// step: found by the `abi_calls` fuzz target), in both precisions.
#[test]
fn a_spacing_far_finer_than_a_step_is_refused_quickly() {
    let model = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    let obstacles = paper_obstacles::<f64>().unwrap();
    let mut count = 0usize;
    let r = plan_with(
        &model,
        &arm,
        &obstacles,
        PlannerConfig::eapf(&model),
        Goal::Joint(paper_goal()),
        paper_start(),
        1e-300,
        |_| {
            count += 1;
            Ok(())
        },
    );
    assert!(matches!(r, Err(Error::CapacityExceeded(_))), "{r:?}");
    assert!(
        count <= 2,
        "refused before interpolating: {count} waypoints"
    );

    let model = gen3::<f32>();
    let arm = gen3_capsules::<f32>();
    let obstacles = paper_obstacles::<f32>().unwrap();
    let r = plan_with(
        &model,
        &arm,
        &obstacles,
        PlannerConfig::eapf(&model),
        Goal::Joint(paper_goal()),
        paper_start(),
        1e-40,
        |_| Ok(()),
    );
    assert!(matches!(r, Err(Error::CapacityExceeded(_))), "{r:?}");
}

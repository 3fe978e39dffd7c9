//! The paper's claims (Section VI) against every reading of the planner and
//! its ablations, on the paper's scene and on the randomised benchmark, with a
//! verdict per claim computed from the measured numbers. The measures and the
//! verdict rules are defined in `docs/e-apf.md` §4 (and below, in
//! [`claims`]).
//!
//! `paper_claims [--scenes 100] [--seed 1] [--markdown docs/claims.md] [--json out.json]`
//! (`--help`). The committed `docs/claims.md` is this program's output.

use eapf_core::gen3::gen3;
use eapf_core::kinematics::{forward_kinematics, ArmData};
use eapf_core::model::ArmModel;
use eapf_core::planner::{
    AttractionPoint, FirstOrder, IntegrationScheme, PlannerConfig, VelocityDifference,
    VelocityTermSign,
};
use eapf_sim::evaluate::{run, RunReport};
use eapf_sim::scenes::{paper_scene, random_scenes, Scene};
use std::fmt::Write as _;

/// The paper's claims (Section VI) against every planner reading and
/// ablation, with verdicts from the measured numbers.
#[derive(clap::Parser)]
struct Args {
    /// Random scenes of the benchmark besides the paper's.
    #[arg(long, value_name = "N", default_value_t = 100)]
    scenes: usize,
    /// Seed of the random scenes (`plan_benchmark`'s generator).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Write the Markdown report to this file (it is printed either way).
    #[arg(long, value_name = "PATH")]
    markdown: Option<std::path::PathBuf>,
    /// Write the figures as JSON to this file.
    #[arg(long, value_name = "PATH")]
    json: Option<std::path::PathBuf>,
}

/// Prints `paper_claims: <message>` and exits with status 1.
fn fail(message: String) -> ! {
    eprintln!("paper_claims: {message}");
    std::process::exit(1)
}

/// The paper's times (Section VI): APF 2.0426 s, E-APF 2.1216 s.
const PAPER_APF_TIME: f64 = 2.0426;
/// See [`PAPER_APF_TIME`].
const PAPER_EAPF_TIME: f64 = 2.1216;
/// The paper's Fig. 6 peaks: APF above 11 m/s, E-APF above 12 m/s (Section VI).
const PAPER_APF_PEAK: f64 = 11.0;
/// See [`PAPER_APF_PEAK`].
const PAPER_EAPF_PEAK: f64 = 12.0;

/// An APF / E-APF pair read one way.
struct Reading {
    name: String,
    what: String,
    apf: PlannerConfig<f64, 7>,
    eapf: PlannerConfig<f64, 7>,
}

fn fo(c: &PlannerConfig<f64, 7>) -> FirstOrder<f64> {
    match c.scheme {
        IntegrationScheme::FirstOrder(f) => f,
        IntegrationScheme::SecondOrder => unreachable!("first-order preset"),
    }
}

fn readings(model: &ArmModel<f64, 7>) -> Vec<Reading> {
    let mut v = Vec::new();
    let mut push = |name: &str, what: &str, apf, eapf| {
        v.push(Reading {
            name: name.into(),
            what: what.into(),
            apf,
            eapf,
        })
    };
    // Second order.
    let mut apf2 = PlannerConfig::apf(model);
    apf2.goal_factor.enabled = true;
    apf2.escape.enabled = true;
    let eapf2 = PlannerConfig::eapf(model);
    push(
        "2nd order (shipped default)",
        "damped virtual mass, paper's sign (m_v = 5), k_r 0.02, goal factor, escape",
        apf2,
        eapf2,
    );
    let noesc = |mut c: PlannerConfig<f64, 7>| {
        c.escape.enabled = false;
        c
    };
    push(
        "… no escape",
        "the random-walk escape off on both sides",
        noesc(apf2),
        noesc(eapf2),
    );
    push(
        "2nd order, consistent sign",
        "E-APF terms add inertia (m_v = 1)",
        apf2,
        eapf2.with_inertia_velocity_sign(),
    );
    let mut apf2p = PlannerConfig::paper_apf(model);
    apf2p.goal_factor.enabled = true;
    apf2p.escape.enabled = true;
    push(
        "2nd order, printed k_r = 10",
        "paper Table I gains exactly, goal factor, escape",
        apf2p,
        PlannerConfig::paper_eapf(model),
    );
    // First order: the paper-best reading and its ablations.
    let a = PlannerConfig::first_order_step_apf(model);
    let e = PlannerConfig::first_order_step_eapf(model);
    push(
        "1st order step (paper-best)",
        "normalised 0.01 rad step, EE attraction, goal factor, k_r 0.1, attractive v̇ term per tick, consistent sign, repulsive v̇ term off",
        a,
        e,
    );
    let with = |c: PlannerConfig<f64, 7>, f: &dyn Fn(&mut FirstOrder<f64>)| {
        let mut x = fo(&c);
        f(&mut x);
        let mut c = c;
        c.scheme = IntegrationScheme::FirstOrder(x);
        c
    };
    let mut paper_sign = e;
    paper_sign.velocity_sign = VelocityTermSign::PaperLiteral;
    paper_sign.virtual_mass = 1.0 + paper_sign.field.attractive_inertia();
    push(
        "… paper's printed sign",
        "v̇ terms subtract (m_v = 1 + γk_a = 5, safeguard as in 2nd order)",
        a,
        paper_sign,
    );
    push(
        "… v̇ per second",
        "v̇ = Δv / dt instead of Δv per tick",
        a,
        with(e, &|f| f.difference = VelocityDifference::PerSecond),
    );
    push(
        "… repulsive v̇ term on",
        "both velocity terms",
        a,
        with(e, &|f| f.repulsive_velocity_term = true),
    );
    push(
        "… end-effector attraction",
        "the end effector attracted to FK(q_g) instead of τ_att = −k_a (q − q_g)",
        with(a, &|f| f.attraction = AttractionPoint::EndEffector),
        with(e, &|f| f.attraction = AttractionPoint::EndEffector),
    );
    let nofactor = |mut c: PlannerConfig<f64, 7>| {
        c.goal_factor.enabled = false;
        c
    };
    push(
        "… no goal factor",
        "Ge & Cui factor off",
        nofactor(a),
        nofactor(e),
    );
    let escape = |mut c: PlannerConfig<f64, 7>| {
        c.escape.enabled = true;
        c
    };
    push(
        "… with escape",
        "random-walk escape on",
        escape(a),
        escape(e),
    );
    for kr in [10.0, 1.0, 0.3, 0.03] {
        let k = |mut c: PlannerConfig<f64, 7>| {
            c.field.k_r = kr;
            c
        };
        push(
            &format!("… k_r = {kr}"),
            if kr == 10.0 {
                "the paper's printed k_r"
            } else {
                "gain sweep"
            },
            k(a),
            k(e),
        );
    }
    push(
        "1st order velocity command",
        "q̇ = τ (m_v = 1), joint attraction, k_r 0.02, goal factor, escape, both v̇ terms per tick, consistent sign",
        PlannerConfig::first_order_velocity_apf(model),
        PlannerConfig::first_order_velocity_eapf(model),
    );
    let mut vp = PlannerConfig::first_order_velocity_eapf(model);
    vp.velocity_sign = VelocityTermSign::PaperLiteral;
    vp.virtual_mass = 1.0 + vp.field.attractive_inertia();
    let mut va = PlannerConfig::first_order_velocity_apf(model);
    va.virtual_mass = vp.virtual_mass;
    push(
        "… paper's printed sign",
        "velocity command with m_v = 5 on both sides",
        va,
        vp,
    );
    v
}

/// Figures of one run on the paper's scene beyond the [`RunReport`].
#[derive(Default, Clone)]
struct SceneFigures {
    r: RunReport,
    /// Virtual time at which the EE goal distance first falls below half its
    /// initial value, s.
    half_time: f64,
    /// Peak EE speed (static obstacles: relative to every obstacle), m/s.
    ee_peak_speed: f64,
    /// EE speed where the EE is closest to an obstacle, m/s.
    ee_speed_at_closest: f64,
    /// Minimum and mean EE distance to the closest obstacle surface, m (the
    /// paper's Fig. 5 measure).
    ee_min_distance: f64,
    /// See `ee_min_distance`.
    ee_mean_distance: f64,
}

fn scene_figures(
    model: &ArmModel<f64, 7>,
    scene: &Scene,
    c: PlannerConfig<f64, 7>,
) -> SceneFigures {
    let r = run(model, scene, c, true);
    let mut data = ArmData::new();
    let ee = |data: &mut ArmData<f64, 7>, q| {
        forward_kinematics(model, data, q).expect("finite");
        data.ee_pose().pos
    };
    let goal = ee(&mut data, &scene.goal);
    let xs: Vec<_> = r.path.iter().map(|q| ee(&mut data, q)).collect();
    let d0 = (xs[0] - goal).norm();
    let half_time = xs
        .iter()
        .zip(r.times.iter())
        .find(|(x, _)| (*x - goal).norm() <= 0.5 * d0)
        .map_or(f64::NAN, |(_, t)| *t);
    let mut peak: f64 = 0.0;
    let mut closest = (f64::INFINITY, 0.0);
    let mut sum = 0.0;
    for k in 1..xs.len() {
        let v = (xs[k] - xs[k - 1]).norm() / c.dt;
        peak = peak.max(v);
        let d = scene
            .obstacles
            .iter()
            .map(|o| o.point_query(&xs[k]).map_or(f64::INFINITY, |q| q.distance))
            .fold(f64::INFINITY, f64::min);
        sum += d;
        if d < closest.0 {
            closest = (d, v);
        }
    }
    SceneFigures {
        r,
        half_time,
        ee_peak_speed: peak,
        ee_speed_at_closest: closest.1,
        ee_min_distance: closest.0,
        ee_mean_distance: sum / (xs.len().max(2) - 1) as f64,
    }
}

/// Benchmark figures of one configuration.
#[derive(Default, Clone, Copy)]
struct Bench {
    scenes: usize,
    success: usize,
    stalled: usize,
    collided: usize,
    reversals_p50: f64,
    sharp_p50: f64,
    jerk_p50: f64,
    clearance_p50: f64,
    mean_clearance_p50: f64,
    time_p50: f64,
}

fn median(mut v: Vec<f64>) -> f64 {
    v.retain(|x| !x.is_nan());
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(|a, b| a.total_cmp(b));
    v[(v.len() - 1) / 2]
}

fn bench(model: &ArmModel<f64, 7>, scenes: &[Scene], c: PlannerConfig<f64, 7>) -> Bench {
    let mut b = Bench {
        scenes: scenes.len(),
        ..Default::default()
    };
    let (mut rev, mut sharp, mut jerk, mut clear, mut mean, mut time) =
        (vec![], vec![], vec![], vec![], vec![], vec![]);
    for s in scenes {
        let r = run(model, s, c, true);
        b.success += r.success() as usize;
        b.stalled += r.stalled as usize;
        b.collided += r.collided as usize;
        if r.success() {
            rev.push(r.reversals.iter().sum::<u32>() as f64);
            sharp.push(r.sharp_turns as f64);
            jerk.push(r.path_jerk);
            time.push(r.time_to_goal);
        }
        clear.push(r.min_clearance);
        mean.push(r.mean_clearance);
    }
    b.reversals_p50 = median(rev);
    b.sharp_p50 = median(sharp);
    b.jerk_p50 = median(jerk);
    b.clearance_p50 = median(clear);
    b.mean_clearance_p50 = median(mean);
    b.time_p50 = median(time);
    b
}

/// One claim's verdict for one reading.
struct Verdict {
    claim: &'static str,
    reproduced: bool,
    evidence: String,
}

/// The verdict rules (docs/e-apf.md §4): each compares the E-APF run of a
/// reading with its APF run on the paper's scene; "free of local minima"
/// uses the benchmark.
fn claims(a: &SceneFigures, e: &SceneFigures, ba: &Bench, be: &Bench) -> Vec<Verdict> {
    let rev = |s: &SceneFigures| s.r.reversals.iter().sum::<u32>();
    let both = a.r.success() && e.r.success();
    vec![
        Verdict {
            claim: "APF: multiple sharp turns and oscillation near the obstacles",
            // ≥ 2 sharp turns, and more turns and reversals than E-APF.
            reproduced: a.r.sharp_turns >= 2
                && a.r.sharp_turns > e.r.sharp_turns
                && rev(a) > rev(e),
            evidence: format!(
                "sharp turns {} vs {}, reversals {} vs {}",
                a.r.sharp_turns,
                e.r.sharp_turns,
                rev(a),
                rev(e)
            ),
        },
        Verdict {
            claim: "E-APF noticeably smoother",
            // Path jerk at most half the APF's, no more reversals, both reach.
            reproduced: both && e.r.path_jerk <= 0.5 * a.r.path_jerk && rev(e) <= rev(a),
            evidence: format!(
                "jerk {:.2e} vs {:.2e} rad²/s⁵ (×{:.1e})",
                a.r.path_jerk,
                e.r.path_jerk,
                e.r.path_jerk / a.r.path_jerk
            ),
        },
        Verdict {
            claim: "E-APF keeps a safer distance from the obstacles",
            // The paper's Fig. 5 measure: the end effector's minimum distance
            // to the closest obstacle larger by ≥ 5 mm, its mean not smaller,
            // and the whole arm's minimum clearance not smaller.
            reproduced: e.ee_min_distance >= a.ee_min_distance + 0.005
                && e.ee_mean_distance >= a.ee_mean_distance
                && e.r.min_clearance >= a.r.min_clearance,
            evidence: format!(
                "EE min {:.3} vs {:.3} m, mean {:.3} vs {:.3} m; arm min {:.3} vs {:.3} m",
                a.ee_min_distance,
                e.ee_min_distance,
                a.ee_mean_distance,
                e.ee_mean_distance,
                a.r.min_clearance,
                e.r.min_clearance
            ),
        },
        Verdict {
            claim: "E-APF converges to the goal faster (Fig. 3)",
            // The EE goal distance halves earlier.
            reproduced: e.half_time < a.half_time,
            evidence: format!(
                "EE goal distance halved at {:.2} vs {:.2} s",
                a.half_time, e.half_time
            ),
        },
        Verdict {
            claim: "APF 2.0426 s, E-APF 2.1216 s",
            // Both reach, APF first, each within 10 % of the paper's time.
            reproduced: both
                && a.r.time_to_goal < e.r.time_to_goal
                && (a.r.time_to_goal / PAPER_APF_TIME - 1.0).abs() <= 0.1
                && (e.r.time_to_goal / PAPER_EAPF_TIME - 1.0).abs() <= 0.1,
            evidence: format!(
                "{:.2} vs {:.2} s (planner time)",
                a.r.time_to_goal, e.r.time_to_goal
            ),
        },
        Verdict {
            claim:
                "EE speed peaks of Fig. 6 (APF > 11 m/s, E-APF > 12 m/s, E-APF slow where closest)",
            reproduced: a.ee_peak_speed > PAPER_APF_PEAK
                && e.ee_peak_speed > PAPER_EAPF_PEAK
                && e.ee_speed_at_closest < a.ee_speed_at_closest,
            evidence: format!(
                "peaks {:.2} vs {:.2} m/s; at the closest approach {:.2} vs {:.2} m/s",
                a.ee_peak_speed, e.ee_peak_speed, a.ee_speed_at_closest, e.ee_speed_at_closest
            ),
        },
        Verdict {
            claim: "E-APF is free of local minima",
            // No stall of E-APF on the benchmark while its APF stalls (the
            // paper's contrast; with an escape on both sides neither stalls),
            // and E-APF succeeds at least as often (not stalling by wandering
            // off until the step budget ends does not count).
            reproduced: be.stalled == 0 && ba.stalled > 0 && be.success >= ba.success,
            evidence: format!(
                "benchmark stalls {} vs {} of {}",
                ba.stalled, be.stalled, be.scenes
            ),
        },
    ]
}

fn outcome(r: &RunReport) -> &'static str {
    if r.success() {
        "reached"
    } else if r.refused {
        "refused"
    } else if r.collided {
        "collision"
    } else if r.stalled {
        "stalled"
    } else {
        "budget"
    }
}

fn main() {
    let args: Args = clap::Parser::parse();
    let open = |p: &Option<std::path::PathBuf>| {
        p.as_ref().map(|p| {
            std::fs::File::create(p)
                .unwrap_or_else(|e| fail(format!("cannot create {}: {e}", p.display())))
        })
    };
    let (md_file, json_file) = (open(&args.markdown), open(&args.json));
    let model = gen3::<f64>();
    let paper = paper_scene();
    let mut scenes = vec![paper_scene()];
    scenes.extend(random_scenes(&model, args.scenes, args.seed, 0.10, 10));
    let mut md = String::new();
    let _ = writeln!(
        md,
        "# The paper's claims, measured\n\nGenerated by `cargo run --release -p eapf-sim --bin paper_claims -- --scenes {} --seed {} --markdown docs/claims.md` \
         (also run by `scripts/run_paper_scenario.py`). Measures and verdict rules: docs/e-apf.md §4. \
         Every figure is of the planner's virtual motion (before the trajectory optimiser). \
         Benchmark: the paper's scene + {} random scenes (`plan_benchmark`'s generator, seed {}).\n",
        args.scenes, args.seed, args.scenes, args.seed
    );
    let _ = writeln!(md, "## Per reading, APF → E-APF on the paper's scene\n");
    let _ = writeln!(md, "| reading | outcome | time to goal (s) | reversals | sharp EE turns | path jerk (rad²/s⁵) | path (rad) | EE path (m) | arm min / mean clearance (m) | EE min / mean obstacle distance (m) |");
    let _ = writeln!(md, "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|");
    let mut verdict_rows = String::new();
    let mut bench_rows = String::new();
    let mut json = Vec::new();
    let mut tally: Vec<(&'static str, Vec<String>)> = Vec::new();
    for rd in readings(&model) {
        let a = scene_figures(&model, &paper, rd.apf);
        let e = scene_figures(&model, &paper, rd.eapf);
        let ba = bench(&model, &scenes, rd.apf);
        let be = bench(&model, &scenes, rd.eapf);
        let pair = |f: &dyn Fn(&SceneFigures) -> String| format!("{} → {}", f(&a), f(&e));
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            rd.name,
            pair(&|s| outcome(&s.r).into()),
            pair(&|s| format!("{:.2}", s.r.time_to_goal)),
            pair(&|s| s.r.reversals.iter().sum::<u32>().to_string()),
            pair(&|s| s.r.sharp_turns.to_string()),
            pair(&|s| format!("{:.2e}", s.r.path_jerk)),
            pair(&|s| format!("{:.2}", s.r.path_length_joint)),
            pair(&|s| format!("{:.2}", s.r.path_length_ee)),
            pair(&|s| format!("{:.3}/{:.3}", s.r.min_clearance, s.r.mean_clearance)),
            pair(&|s| format!("{:.3}/{:.3}", s.ee_min_distance, s.ee_mean_distance)),
        );
        let bp = |f: &dyn Fn(&Bench) -> String| format!("{} → {}", f(&ba), f(&be));
        let _ = writeln!(
            bench_rows,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            rd.name,
            bp(&|b| format!("{:.0} %", 100.0 * b.success as f64 / b.scenes as f64)),
            bp(&|b| b.stalled.to_string()),
            bp(&|b| b.collided.to_string()),
            bp(&|b| format!("{:.0}", b.reversals_p50)),
            bp(&|b| format!("{:.0}", b.sharp_p50)),
            bp(&|b| format!("{:.1e}", b.jerk_p50)),
            bp(&|b| format!("{:.3}/{:.3}", b.clearance_p50, b.mean_clearance_p50)),
            bp(&|b| format!("{:.2}", b.time_p50)),
        );
        let vs = claims(&a, &e, &ba, &be);
        let _ = write!(verdict_rows, "| {} |", rd.name);
        for v in &vs {
            let _ = write!(
                verdict_rows,
                " {} ({}) |",
                if v.reproduced { "**yes**" } else { "no" },
                v.evidence
            );
            match tally.iter_mut().find(|(c, _)| *c == v.claim) {
                Some((_, names)) if v.reproduced => names.push(rd.name.clone()),
                Some(_) => {}
                None => tally.push((
                    v.claim,
                    if v.reproduced {
                        vec![rd.name.clone()]
                    } else {
                        vec![]
                    },
                )),
            }
        }
        let _ = writeln!(verdict_rows);
        let fig = |s: &SceneFigures| {
            serde_json::json!({"outcome": outcome(&s.r), "time_to_goal": s.r.time_to_goal,
            "reversals": s.r.reversals, "sharp_turns": s.r.sharp_turns, "path_jerk": s.r.path_jerk,
            "path_length_joint": s.r.path_length_joint, "path_length_ee": s.r.path_length_ee,
            "min_clearance": s.r.min_clearance, "mean_clearance": s.r.mean_clearance,
            "half_time": s.half_time, "ee_peak_speed": s.ee_peak_speed,
            "ee_speed_at_closest": s.ee_speed_at_closest, "ee_min_distance": s.ee_min_distance,
            "ee_mean_distance": s.ee_mean_distance, "steps": s.r.steps})
        };
        let bj = |b: &Bench| {
            serde_json::json!({"scenes": b.scenes, "success": b.success, "stalled": b.stalled,
            "collided": b.collided, "reversals_p50": b.reversals_p50, "sharp_turns_p50": b.sharp_p50,
            "path_jerk_p50": b.jerk_p50, "min_clearance_p50": b.clearance_p50,
            "mean_clearance_p50": b.mean_clearance_p50, "time_to_goal_p50": b.time_p50})
        };
        json.push(serde_json::json!({"reading": rd.name, "what": rd.what,
            "paper_scene": {"apf": fig(&a), "eapf": fig(&e)},
            "benchmark": {"apf": bj(&ba), "eapf": bj(&be)},
            "verdicts": vs.iter().map(|v| serde_json::json!({"claim": v.claim,
                "reproduced": v.reproduced, "evidence": v.evidence})).collect::<Vec<_>>()}));
        eprintln!("paper_claims: {} done", rd.name);
    }
    let _ = writeln!(md, "\n## Per reading, APF → E-APF on the benchmark ({} scenes; medians over the successful runs, clearance over all)\n", scenes.len());
    let _ = writeln!(md, "| reading | success | stalled | collided | reversals p50 | sharp turns p50 | jerk p50 | min / mean clearance p50 (m) | time to goal p50 (s) |");
    let _ = writeln!(md, "|---|---:|---:|---:|---:|---:|---:|---:|---:|");
    md.push_str(&bench_rows);
    let _ = writeln!(md, "\n## Verdicts (APF vs E-APF figures in brackets)\n");
    let names: Vec<&str> = tally.iter().map(|(c, _)| *c).collect();
    let _ = writeln!(md, "| reading | {} |", names.join(" | "));
    let _ = writeln!(md, "|---|{}", "---|".repeat(names.len()));
    md.push_str(&verdict_rows);
    let _ = writeln!(md, "\n## Summary: the readings that reproduce each claim\n");
    for (c, r) in &tally {
        let _ = writeln!(
            md,
            "- {c}: {}",
            if r.is_empty() {
                "none".to_string()
            } else {
                r.join("; ")
            }
        );
    }
    let _ = writeln!(md, "\nRows starting with … are ablations of the row above them that does not (one change each). Readings (what each row is):\n");
    for rd in readings(&model) {
        let _ = writeln!(md, "- {}: {}", rd.name, rd.what);
    }
    print!("{md}");
    if let (Some(mut f), Some(p)) = (md_file, &args.markdown) {
        use std::io::Write as _;
        f.write_all(md.as_bytes())
            .unwrap_or_else(|e| fail(format!("cannot write {}: {e}", p.display())));
    }
    if let (Some(f), Some(p)) = (json_file, &args.json) {
        serde_json::to_writer_pretty(f, &json)
            .unwrap_or_else(|e| fail(format!("cannot write {}: {e}", p.display())));
    }
}

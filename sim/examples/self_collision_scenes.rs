//! Self-collision avoidance measured: seeded scenes whose straight joint path
//! folds the Gen3 into itself (start and goal at least 3 cm clear of the table
//! and of every checked capsule pair, the straight line between them below 0),
//! planned by several variants with and without the self-collision field.
//!
//! ```text
//! cargo run --release -p eapf-sim --example self_collision_scenes -- [SCENES] [SEED]
//! ```
//!
//! Per variant: reached, blocked by a self pair (the guard's typed
//! `Collision` at the margin), other outcomes, and the smallest self-clearance
//! along the paths (independent check: the collision module's pair clearance
//! at 10 points per waypoint gap; negative would be a penetration).
// Joint values rounded to 4 decimals (3.1416 is a joint limit or a witness, not π).
#![allow(clippy::approx_constant)]

use eapf_core::collision::{gen3_capsules, gen3_mounting_table, CollisionData, Contact};
use eapf_core::gen3::gen3;
use eapf_core::motion_guard::nearest_contact;
use eapf_core::planner::*;
use eapf_core::ArmData;
use nalgebra::SVector;
use rand::{Rng, SeedableRng};

type Q = SVector<f64, 7>;

fn main() {
    let mut args = std::env::args().skip(1);
    let n: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(60);
    let seed: u64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(7);
    let model = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    let table = [gen3_mounting_table::<f64>()];
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let mut data = ArmData::new();
    let mut cd = CollisionData::new();
    // URDF position limits of joints 2, 4, 6 less 5 %; continuous joints in [−π, π].
    let lim = [3.1416, 2.128, 3.1416, 2.4415, 3.1416, 1.9855, 3.1416];
    let mut self_clearance = |q: &Q, cd: &mut CollisionData<f64, 9>| {
        cd.update(&arm, &model, &mut data, q).expect("finite");
        let all = nearest_contact(&arm, cd, &table).expect("finite").clearance;
        let own = cd
            .self_clearance(&arm)
            .expect("finite")
            .map_or(f64::INFINITY, |p| p.clearance);
        (all, own)
    };
    let mut scenes = Vec::new();
    let mut drawn = 0;
    while scenes.len() < n {
        drawn += 1;
        let a = Q::from_fn(|i, _| rng.gen_range(-lim[i]..lim[i]));
        let b = Q::from_fn(|i, _| rng.gen_range(-lim[i]..lim[i]));
        if self_clearance(&a, &mut cd).0 < 0.03 || self_clearance(&b, &mut cd).0 < 0.03 {
            continue;
        }
        let straight = (0..=50)
            .map(|k| self_clearance(&(a + (b - a) * (k as f64 / 50.0)), &mut cd).1)
            .fold(f64::INFINITY, f64::min);
        if straight < 0.0 {
            scenes.push((a, b));
        }
    }
    println!("# Self-collision scenes: {n} (seed {seed}, {drawn} pairs drawn), table on\n");
    println!("| variant | reached | blocked by a self pair | other | min self-clearance along the paths (m) |");
    println!("|---|---:|---:|---:|---:|");
    let eapf = PlannerConfig::eapf(&model);
    let with_rho = |mut c: PlannerConfig<f64, 7>, on: bool, rho: f64| {
        c.self_collision.enabled = on;
        c.self_collision.influence = rho;
        c
    };
    let mut apf = PlannerConfig::apf(&model);
    apf.goal_factor.enabled = true;
    apf.escape.enabled = true;
    let variants = [
        ("eapf (default, ρ_s 0.1 m)", eapf),
        ("eapf, no self-collision field", with_rho(eapf, false, 0.1)),
        ("eapf, ρ_s 0.05 m", with_rho(eapf, true, 0.05)),
        ("eapf, ρ_s 0.2 m", with_rho(eapf, true, 0.2)),
        ("eapf, consistent sign", eapf.with_inertia_velocity_sign()),
        ("apf + goal + escape", apf),
        (
            "apf + goal + escape, no self-collision field",
            with_rho(apf, false, 0.1),
        ),
    ];
    for (name, cfg) in variants {
        let (mut reached, mut blocked, mut other) = (0, 0, 0);
        let mut worst = f64::INFINITY;
        for (a, b) in &scenes {
            let mut path: Vec<Q> = Vec::new();
            let r = plan_with(&model, &arm, &table, cfg, Goal::Joint(*b), *a, 0.05, |w| {
                path.push(w.q);
                Ok(())
            });
            match r.map(|s| s.outcome) {
                Ok(Outcome::Reached) => reached += 1,
                Ok(Outcome::Collision {
                    contact: Some(Contact::SelfPair { .. }),
                    ..
                }) => blocked += 1,
                _ => other += 1,
            }
            for w in path.windows(2) {
                for k in 0..10 {
                    let q = w[0] + (w[1] - w[0]) * (k as f64 / 10.0);
                    worst = worst.min(self_clearance(&q, &mut cd).1);
                }
            }
        }
        println!("| {name} | {reached} | {blocked} | {other} | {worst:.4} |");
    }
}

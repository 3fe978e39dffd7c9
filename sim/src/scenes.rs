//! Scenes for the planner benchmark: the paper's scene and seeded random
//! variations of it (obstacles jittered, random reachable goals, some moving
//! obstacles).

use eapf_core::collision::{gen3_capsules, gen3_mounting_table, CollisionData};
use eapf_core::geometry::{Obstacle, Shape};
use eapf_core::kinematics::{forward_kinematics, ArmData};
use eapf_core::model::ArmModel;
use eapf_core::scene::{paper_goal, paper_start, PAPER_CYLINDER, PAPER_SPHERES};
use nalgebra::{SVector, Vector3};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

pub use eapf_pipeline::scene::{clearance, paper_scene, Scene};

/// `count` seeded random scenes: the paper's obstacles jittered by up to
/// ±`jitter` m per axis on the Gen3's mounting table, goals that are
/// collision-free (obstacles, table and self-collision pairs) with at least
/// `goal_clearance` m (half near the paper's goal, ±0.6 rad per joint; half
/// uniform within the limits, continuous joints in [−π, π]), the start q = 0
/// (kept if collision-free, else re-drawn obstacles), and every
/// `moving_every`-th scene with one sphere moving at 2–8 cm/s.
pub fn random_scenes(
    model: &ArmModel<f64, 7>,
    count: usize,
    seed: u64,
    jitter: f64,
    moving_every: usize,
) -> Vec<Scene> {
    let arm = gen3_capsules::<f64>();
    let mut data = ArmData::new();
    let mut rng = StdRng::seed_from_u64(seed);
    let mut out = Vec::with_capacity(count);
    let goal_clearance = 0.03;
    while out.len() < count {
        let i = out.len();
        let mut j = || {
            Vector3::new(
                rng.gen_range(-jitter..=jitter),
                rng.gen_range(-jitter..=jitter),
                rng.gen_range(-jitter..=jitter),
            )
        };
        let (c, r, h) = PAPER_CYLINDER;
        let c = Vector3::from(c) + j();
        let s1 = Vector3::from(PAPER_SPHERES[0].0) + j();
        let s2 = Vector3::from(PAPER_SPHERES[1].0) + j();
        let mut obstacles = vec![
            Obstacle::fixed(Shape::cylinder_z(c, r, h).expect("valid")),
            Obstacle::fixed(Shape::sphere(s1, PAPER_SPHERES[0].1).expect("valid")),
            Obstacle::fixed(Shape::sphere(s2, PAPER_SPHERES[1].1).expect("valid")),
            gen3_mounting_table(),
        ];
        let moving = moving_every > 0 && i % moving_every == moving_every - 1;
        if moving {
            let k = rng.gen_range(1..3);
            let dir = Vector3::new(
                rng.gen_range(-1.0..1.0),
                rng.gen_range(-1.0..1.0),
                rng.gen_range(-0.3..0.3),
            );
            let speed = rng.gen_range(0.02..0.08);
            let v = if dir.norm() > 1e-6 {
                dir.normalize() * speed
            } else {
                Vector3::x() * speed
            };
            obstacles[k] = Obstacle::new(*obstacles[k].shape(), v).expect("valid");
        }
        let start = paper_start::<f64>();
        if clearance(model, &arm, &mut data, &start, &obstacles) < goal_clearance {
            continue;
        }
        let near = i % 2 == 0;
        let mut goal = None;
        for _ in 0..1000 {
            let g: SVector<f64, 7> = if near {
                paper_goal::<f64>() + SVector::from_fn(|_, _| rng.gen_range(-0.6..0.6))
            } else {
                SVector::from_fn(|k, _| {
                    let l = model.limits()[k];
                    if l.lower.is_finite() {
                        rng.gen_range(l.lower * 0.95..l.upper * 0.95)
                    } else {
                        rng.gen_range(-std::f64::consts::PI..std::f64::consts::PI)
                    }
                })
            };
            if !model.within_position_limits(&g) {
                continue;
            }
            // The goal must be free against the obstacles at t = 0 and, for a
            // moving obstacle, for the next 10 s of its motion.
            let ok = (0..=10).all(|t| {
                let obs: Vec<_> = obstacles
                    .iter()
                    .map(|o| o.advanced(t as f64).expect("finite"))
                    .collect();
                clearance(model, &arm, &mut data, &g, &obs) >= goal_clearance
            });
            // … and free of self-collision by the same margin.
            let mut placed = CollisionData::new();
            placed.update(&arm, model, &mut data, &g).expect("finite");
            let self_free = placed
                .self_clearance(&arm)
                .expect("finite")
                .is_none_or(|p| p.clearance >= goal_clearance);
            forward_kinematics(model, &mut data, &g).expect("finite");
            let above_table =
                data.link_poses().iter().all(|p| p.pos.z > 0.05) && data.ee_pose().pos.z > 0.05;
            if ok && self_free && above_table {
                goal = Some(g);
                break;
            }
        }
        let Some(goal) = goal else { continue };
        out.push(Scene {
            name: format!("random-{i:03}{}", if moving { "-moving" } else { "" }),
            start,
            goal,
            obstacles,
        });
    }
    out
}

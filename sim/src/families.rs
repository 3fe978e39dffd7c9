//! Scene families built around the arm's own path (issue 15 item 7): the
//! obstacles are placed where the Gen3's capsules pass on the straight
//! joint-space path from the start to the goal (the path the attraction
//! alone would follow), so every scene is a test of how the planner leaves
//! that path. Every family is generated from a seed; the same seed gives the
//! same scenes.
//!
//! | family | what | start |
//! |---|---|---|
//! | [`Family::Across`] | 2–5 obstacles (all four bounded shapes) centred on a link at 25–75 % of the straight path | upright (q = 0) |
//! | [`Family::Gap`] | two obstacles a link passes between with 1–3 cm each side, at 30–70 % of the path, plus one across | upright |
//! | [`Family::NearGoal`] | one obstacle 3–6 cm from the goal configuration's links, plus one across | upright |
//! | [`Family::Crossing`] | 1–2 obstacles moving at 5–20 cm/s through the straight path 1–4 s after the start | upright |
//! | [`Family::RandomStart`] | random collision-free start, 1–3 obstacles across | random |
//! | [`Family::Unsolvable`] | a large plate with a square hole around the goal's spherical-wrist-2 capsule: the wrist fits (5 mm each side), the bracelet capsule does not | random, hand on the base's side |
//!
//! Every scene has the mounting table. Starts and goals keep at least
//! [`ENDPOINT_CLEARANCE`] from every obstacle and the table and between
//! the self-collision pairs (moving obstacles: the goal over
//! [`MOVING_HORIZON`] of their motion), except that a near-goal scene's goal
//! is 3–6 cm from its obstacle by construction and an unsolvable scene's goal
//! at least [`TRAP_CLEARANCE`] from its plate.
//!
//! Why the unsolvable family cannot be solved: the plate is a 8 m square, so
//! the hand cannot go around it, and a ball passes a square hole of half side
//! `s` only if its radius is below `s`. The hole's half side is the wrist-2
//! capsule radius plus 5 mm (49.1 mm), the bracelet capsule's radius 52.2 mm
//! ([`eapf_core::collision::GEN3_CAPSULE_FIT`]); the goal has the bracelet on
//! the far side of the plate, the start on the base's side. (A statement about
//! the capsule model, which is what the planner plans with.)

use crate::scenes::{clearance, Scene};
use eapf_core::collision::{
    gen3_capsules, gen3_mounting_table, ArmCapsules, CollisionData, GEN3_CAPSULE_COUNT,
};
use eapf_core::geometry::{Obstacle, Shape};
use eapf_core::kinematics::ArmData;
use eapf_core::model::ArmModel;
use eapf_core::scene::{paper_goal, paper_start};
use nalgebra::{Matrix3, SVector, UnitQuaternion, Vector3};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

/// Clearance every start and goal keeps (obstacles, table, self pairs), m.
pub const ENDPOINT_CLEARANCE: f64 = 0.03;

/// Smallest clearance of an unsolvable scene's goal to its plate, m.
pub const TRAP_CLEARANCE: f64 = 0.005;

/// Time over which a moving obstacle must stay clear of the goal, s.
pub const MOVING_HORIZON: f64 = 30.0;

/// Index of the spherical-wrist-2 capsule in `gen3_capsules()`.
const WRIST_2: usize = 6;
/// Index of the bracelet capsule in `gen3_capsules()`.
const BRACELET: usize = 7;

/// A family of scenes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Family {
    /// Several obstacles across the straight path.
    Across,
    /// A gap a link barely fits through.
    Gap,
    /// The goal 3–6 cm from an obstacle.
    NearGoal,
    /// Obstacles crossing the path at up to 20 cm/s.
    Crossing,
    /// Random starts.
    RandomStart,
    /// Scenes that cannot be solved (the goal's hand behind a hole too small for it).
    Unsolvable,
}

impl Family {
    /// Every family, in table order.
    pub const ALL: [Family; 6] = [
        Family::Across,
        Family::Gap,
        Family::NearGoal,
        Family::Crossing,
        Family::RandomStart,
        Family::Unsolvable,
    ];

    /// Short name used in tables, scene names and JSON.
    pub fn name(self) -> &'static str {
        match self {
            Family::Across => "across",
            Family::Gap => "gap",
            Family::NearGoal => "near-goal",
            Family::Crossing => "crossing",
            Family::RandomStart => "random-start",
            Family::Unsolvable => "unsolvable",
        }
    }
}

/// One scene of a family.
#[derive(Debug, Clone)]
pub struct FamilyScene {
    /// Its family.
    pub family: Family,
    /// `false` for the family built to be unsolvable.
    pub meant_solvable: bool,
    /// The scene (its name is `<family>-<index>`).
    pub scene: Scene,
}

/// A drawn scene: start, goal (rad) and obstacles.
type Drawn = (SVector<f64, 7>, SVector<f64, 7>, Vec<Obstacle<f64>>);

/// The scene generator: model, capsules and a seeded generator.
struct Generator<'m> {
    model: &'m ArmModel<f64, 7>,
    arm: ArmCapsules<f64, GEN3_CAPSULE_COUNT>,
    data: ArmData<f64, 7>,
    rng: StdRng,
}

impl Generator<'_> {
    /// The capsules placed at `q`: `(a, b, radius)` in the base frame.
    fn capsules(&mut self, q: &SVector<f64, 7>) -> Vec<(Vector3<f64>, Vector3<f64>, f64)> {
        let mut placed = CollisionData::<f64, GEN3_CAPSULE_COUNT>::new();
        placed
            .update(&self.arm, self.model, &mut self.data, q)
            .expect("finite configuration")
            .iter()
            .map(|w| (w.a, w.b, w.radius))
            .collect()
    }

    /// Smallest clearance of `q` to `obstacles` and between its self pairs, m.
    fn clearance(&mut self, q: &SVector<f64, 7>, obstacles: &[Obstacle<f64>]) -> f64 {
        let c = clearance(self.model, &self.arm, &mut self.data, q, obstacles);
        let mut placed = CollisionData::<f64, GEN3_CAPSULE_COUNT>::new();
        placed
            .update(&self.arm, self.model, &mut self.data, q)
            .expect("finite configuration");
        let s = placed
            .self_clearance(&self.arm)
            .expect("finite")
            .map_or(f64::INFINITY, |p| p.clearance);
        c.min(s)
    }

    /// Smallest clearance of `q` over `[0, horizon]` s of the obstacles' motion
    /// (sampled every 0.05 s: at 20 cm/s an obstacle moves 1 cm between samples).
    fn clearance_over(
        &mut self,
        q: &SVector<f64, 7>,
        obstacles: &[Obstacle<f64>],
        horizon: f64,
    ) -> f64 {
        if !obstacles.iter().any(|o| o.velocity().norm() > 0.0) {
            return self.clearance(q, obstacles);
        }
        let n = (horizon / 0.05).ceil() as usize;
        (0..=n)
            .map(|k| {
                let t = k as f64 * 0.05;
                let obs: Vec<_> = obstacles
                    .iter()
                    .map(|o| o.advanced(t).expect("finite"))
                    .collect();
                self.clearance(q, &obs)
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// A configuration uniform within 95 % of the limits (continuous joints in [−π, π]).
    fn uniform_q(&mut self) -> SVector<f64, 7> {
        SVector::from_fn(|k, _| {
            let l = self.model.limits()[k];
            if l.lower.is_finite() {
                self.rng.gen_range(l.lower * 0.95..l.upper * 0.95)
            } else {
                self.rng
                    .gen_range(-std::f64::consts::PI..std::f64::consts::PI)
            }
        })
    }

    /// A goal: half the draws near the paper's goal (±0.6 rad per joint), half
    /// uniform; at least 1 rad (joint-space norm) from `start`, clear of
    /// `obstacles` by [`ENDPOINT_CLEARANCE`].
    fn goal(
        &mut self,
        start: &SVector<f64, 7>,
        obstacles: &[Obstacle<f64>],
    ) -> Option<SVector<f64, 7>> {
        for _ in 0..2000 {
            let g = if self.rng.gen_bool(0.5) {
                paper_goal::<f64>() + SVector::from_fn(|_, _| self.rng.gen_range(-0.6..0.6))
            } else {
                self.uniform_q()
            };
            if !self.model.within_position_limits(&g) || (g - start).norm() < 1.0 {
                continue;
            }
            if self.clearance(&g, obstacles) >= ENDPOINT_CLEARANCE {
                return Some(g);
            }
        }
        None
    }

    /// A collision-free configuration (uniform draws).
    fn free_q(&mut self, obstacles: &[Obstacle<f64>]) -> Option<SVector<f64, 7>> {
        for _ in 0..2000 {
            let q = self.uniform_q();
            if self.clearance(&q, obstacles) >= ENDPOINT_CLEARANCE {
                return Some(q);
            }
        }
        None
    }

    fn unit(&mut self) -> Vector3<f64> {
        loop {
            let v = Vector3::new(
                self.rng.gen_range(-1.0..1.0),
                self.rng.gen_range(-1.0..1.0),
                self.rng.gen_range(-1.0..1.0),
            );
            let n = v.norm();
            if n > 0.1 && n <= 1.0 {
                return v / n;
            }
        }
    }

    fn rotation(&mut self) -> Matrix3<f64> {
        let q = nalgebra::Quaternion::new(
            self.rng.gen_range(-1.0..1.0),
            self.rng.gen_range(-1.0..1.0),
            self.rng.gen_range(-1.0..1.0),
            self.rng.gen_range(-1.0..1.0),
        );
        if q.norm() < 1e-3 {
            return Matrix3::identity();
        }
        *UnitQuaternion::from_quaternion(q)
            .to_rotation_matrix()
            .matrix()
    }

    /// A bounded shape of a random kind about `centre`, of size `size` m
    /// (sphere radius; cylinder/capsule radius and half length; box half extents
    /// between 0.5 and 1 × size).
    fn shape(&mut self, centre: Vector3<f64>, size: f64) -> Shape<f64> {
        match self.rng.gen_range(0..4) {
            0 => Shape::sphere(centre, size).expect("valid"),
            1 => {
                let axis = self.unit();
                Shape::cylinder(
                    centre,
                    axis,
                    size * 0.7,
                    size * self.rng.gen_range(0.8..2.0),
                )
                .expect("valid")
            }
            2 => {
                let rot = self.rotation();
                let h = Vector3::from_fn(|_, _| size * self.rng.gen_range(0.5..1.0));
                Shape::cuboid(centre, rot, h).expect("valid")
            }
            _ => {
                let d = self.unit() * size * self.rng.gen_range(0.5..1.5);
                Shape::capsule(centre - d, centre + d, size * 0.6).expect("valid")
            }
        }
    }

    /// A point on a moving link's capsule axis at fraction `t` of the straight
    /// joint path `start → goal`, and the capsule index and radius.
    fn path_point(
        &mut self,
        start: &SVector<f64, 7>,
        goal: &SVector<f64, 7>,
        t: f64,
        capsules: std::ops::RangeInclusive<usize>,
    ) -> (Vector3<f64>, usize, f64) {
        let q = start + (goal - start) * t;
        let k = self.rng.gen_range(capsules);
        let (a, b, r) = self.capsules(&q)[k];
        let u: f64 = self.rng.gen_range(0.0..=1.0);
        (a + (b - a) * u, k, r)
    }

    /// Adds up to `count` obstacles across the straight path (each re-drawn
    /// until start and goal stay [`ENDPOINT_CLEARANCE`] clear).
    fn add_across(
        &mut self,
        start: &SVector<f64, 7>,
        goal: &SVector<f64, 7>,
        obstacles: &mut Vec<Obstacle<f64>>,
        count: usize,
    ) {
        for _ in 0..count {
            for _ in 0..100 {
                let t = self.rng.gen_range(0.25..0.75);
                let (p, _, _) = self.path_point(start, goal, t, 2..=8);
                let offset = self.unit() * self.rng.gen_range(0.0..0.03);
                let size = self.rng.gen_range(0.04..0.10);
                let shape = self.shape(p + offset, size);
                let mut trial = obstacles.clone();
                trial.push(Obstacle::fixed(shape));
                if self.clearance(start, &trial) >= ENDPOINT_CLEARANCE
                    && self.clearance(goal, &trial) >= ENDPOINT_CLEARANCE
                {
                    *obstacles = trial;
                    break;
                }
            }
        }
    }

    fn across(&mut self) -> Option<Drawn> {
        let start = paper_start::<f64>();
        let mut obstacles = vec![gen3_mounting_table()];
        let goal = self.goal(&start, &obstacles)?;
        let n = self.rng.gen_range(2..=5);
        self.add_across(&start, &goal, &mut obstacles, n);
        (obstacles.len() >= 3).then_some((start, goal, obstacles))
    }

    fn gap(&mut self) -> Option<Drawn> {
        let start = paper_start::<f64>();
        let mut obstacles = vec![gen3_mounting_table()];
        let goal = self.goal(&start, &obstacles)?;
        for _ in 0..100 {
            let t = self.rng.gen_range(0.3..0.7);
            let (p, k, r) = self.path_point(&start, &goal, t, 3..=7);
            let (a0, b0, _) = self.capsules(&(start + (goal - start) * (t - 0.02)))[k];
            let (a1, b1, _) = self.capsules(&(start + (goal - start) * (t + 0.02)))[k];
            let (a, b, _) = self.capsules(&(start + (goal - start) * t))[k];
            let axis = b - a;
            let motion = (a1 + b1 - a0 - b0) * 0.5;
            let across = axis.cross(&motion);
            if axis.norm() < 1e-3 || across.norm() < 1e-6 {
                continue;
            }
            let w = across.normalize();
            let d = axis.normalize();
            let m = d.cross(&w);
            // The link passes between two obstacles with `gap` each side.
            let gap = self.rng.gen_range(0.01..0.03);
            let pair: [Shape<f64>; 2] = match self.rng.gen_range(0..3) {
                0 => {
                    let s = self.rng.gen_range(0.05..0.10);
                    [1.0, -1.0]
                        .map(|sg| Shape::sphere(p + w * (sg * (r + gap + s)), s).expect("valid"))
                }
                1 => {
                    // Posts along the link's axis.
                    let s = self.rng.gen_range(0.03..0.06);
                    [1.0, -1.0].map(|sg| {
                        Shape::cylinder(p + w * (sg * (r + gap + s)), d, s, 0.15).expect("valid")
                    })
                }
                _ => {
                    // A wall with a slot: boxes 20 cm wide, 4 cm thick, 30 cm tall.
                    let rot = Matrix3::from_columns(&[w, m, d]);
                    let h = Vector3::new(0.10, 0.02, 0.15);
                    [1.0, -1.0].map(|sg| {
                        Shape::cuboid(p + w * (sg * (r + gap + h.x)), rot, h).expect("valid")
                    })
                }
            };
            let mut trial = obstacles.clone();
            trial.extend(pair.iter().map(|s| Obstacle::fixed(*s)));
            if self.clearance(&start, &trial) >= ENDPOINT_CLEARANCE
                && self.clearance(&goal, &trial) >= ENDPOINT_CLEARANCE
            {
                obstacles = trial;
                self.add_across(&start, &goal, &mut obstacles, 1);
                return Some((start, goal, obstacles));
            }
        }
        None
    }

    fn near_goal(&mut self) -> Option<Drawn> {
        let start = paper_start::<f64>();
        let table = vec![gen3_mounting_table()];
        let goal = self.goal(&start, &table)?;
        let caps = self.capsules(&goal);
        for _ in 0..200 {
            let k = self.rng.gen_range(3..=7);
            let (a, b, r) = caps[k];
            let u: f64 = self.rng.gen_range(0.1..=0.9);
            let p = a + (b - a) * u;
            let axis = b - a;
            let mut n = self.unit();
            if axis.norm() > 1e-6 {
                let d = axis.normalize();
                n -= d * n.dot(&d);
                if n.norm() < 0.1 {
                    continue;
                }
                n = n.normalize();
            }
            let dist = self.rng.gen_range(0.03..0.06);
            let s = self.rng.gen_range(0.04..0.10);
            let shape = match self.rng.gen_range(0..3) {
                0 => Shape::sphere(p + n * (r + dist + s), s).expect("valid"),
                1 => {
                    // A box with a face towards the link.
                    let e = n.cross(&self.unit());
                    if e.norm() < 0.1 {
                        continue;
                    }
                    let e = e.normalize();
                    let rot = Matrix3::from_columns(&[n, e, n.cross(&e)]);
                    let h = Vector3::new(s, s * 1.5, s * 1.5);
                    Shape::cuboid(p + n * (r + dist + s), rot, h).expect("valid")
                }
                _ => {
                    // A capsule whose axis is perpendicular to n.
                    let e = n.cross(&self.unit());
                    if e.norm() < 0.1 {
                        continue;
                    }
                    let c = p + n * (r + dist + s);
                    let e = e.normalize() * s;
                    Shape::capsule(c - e, c + e, s).expect("valid")
                }
            };
            let mut obstacles = table.clone();
            obstacles.push(Obstacle::fixed(shape));
            let c = self.clearance(&goal, &obstacles);
            if (0.03..=0.06).contains(&c)
                && self.clearance(&start, &obstacles) >= ENDPOINT_CLEARANCE
            {
                self.add_across(&start, &goal, &mut obstacles, 1);
                return Some((start, goal, obstacles));
            }
        }
        None
    }

    fn crossing(&mut self) -> Option<Drawn> {
        let start = paper_start::<f64>();
        let mut obstacles = vec![gen3_mounting_table()];
        let goal = self.goal(&start, &obstacles)?;
        let n = self.rng.gen_range(1..=2);
        for _ in 0..n {
            for _ in 0..100 {
                let t = self.rng.gen_range(0.3..0.7);
                let (p, _, _) = self.path_point(&start, &goal, t, 3..=8);
                let speed = self.rng.gen_range(0.05..0.20);
                let mut dir = self.unit();
                dir.z *= 0.3;
                let v = dir.normalize() * speed;
                let t_cross = self.rng.gen_range(1.0..4.0);
                let size = self.rng.gen_range(0.05..0.10);
                let shape = self.shape(p - v * t_cross, size);
                let mut trial = obstacles.clone();
                trial.push(Obstacle::new(shape, v).expect("valid"));
                if self.clearance(&start, &trial) >= ENDPOINT_CLEARANCE
                    && self.clearance_over(&goal, &trial, MOVING_HORIZON) >= ENDPOINT_CLEARANCE
                {
                    obstacles = trial;
                    break;
                }
            }
        }
        (obstacles.len() >= 2).then_some((start, goal, obstacles))
    }

    fn random_start(&mut self) -> Option<Drawn> {
        let mut obstacles = vec![gen3_mounting_table()];
        let start = self.free_q(&obstacles)?;
        let goal = self.goal(&start, &obstacles)?;
        let n = self.rng.gen_range(1..=3);
        self.add_across(&start, &goal, &mut obstacles, n);
        (obstacles.len() >= 2).then_some((start, goal, obstacles))
    }

    fn unsolvable(&mut self) -> Option<Drawn> {
        let table = vec![gen3_mounting_table()];
        let goal = self.free_q(&table)?;
        let caps = self.capsules(&goal);
        let (a, b, r) = caps[WRIST_2];
        let (ba, bb, rb) = caps[BRACELET];
        let hand = (ba + bb) * 0.5;
        let mut u = (b - a).normalize();
        if (hand - (a + b) * 0.5).dot(&u) < 0.0 {
            u = -u;
        }
        // Square hole of half side s around the wrist-2 axis; s < rb.
        let s = r + 0.005;
        assert!(s < rb, "the bracelet capsule must not pass the hole");
        let e1 = u.cross(&self.unit());
        if e1.norm() < 0.1 {
            return None;
        }
        let e1 = e1.normalize();
        let e2 = u.cross(&e1);
        let rot = Matrix3::from_columns(&[e1, e2, u]);
        let half_size = 4.0; // m: the plate is 8 m square, far beyond the arm's reach
        let t = 0.004; // m: half thickness
        let plate = |centre: Vector3<f64>| {
            let side = (half_size - s) * 0.5;
            [
                (
                    Vector3::new(s + side, 0.0, 0.0),
                    Vector3::new(side, half_size, t),
                ),
                (
                    Vector3::new(-(s + side), 0.0, 0.0),
                    Vector3::new(side, half_size, t),
                ),
                (Vector3::new(0.0, s + side, 0.0), Vector3::new(s, side, t)),
                (
                    Vector3::new(0.0, -(s + side), 0.0),
                    Vector3::new(s, side, t),
                ),
            ]
            .map(|(c, h)| Obstacle::fixed(Shape::cuboid(centre + rot * c, rot, h).expect("valid")))
        };
        // The plate's position along the wrist-2 axis with the most clearance.
        let mid = (a + b) * 0.5;
        let mut best = (f64::NEG_INFINITY, Vec::new());
        for k in 0..=20 {
            let c = mid + u * (-0.06 + 0.006 * k as f64);
            // The base must be on the plate's near side, the hand centre beyond it.
            if (Vector3::zeros() - c).dot(&u) >= 0.0 || (hand - c).dot(&u) <= rb + t {
                continue;
            }
            let mut obstacles = table.clone();
            obstacles.extend(plate(c));
            let cl = self.clearance(&goal, &obstacles);
            if cl > best.0 {
                best = (cl, obstacles);
            }
        }
        let (cl, obstacles) = best;
        if cl < TRAP_CLEARANCE {
            return None;
        }
        // A start with the hand on the base's side of the plate.
        let plate_centre =
            obstacles[1].shape().centre() - rot * Vector3::new(s + (half_size - s) * 0.5, 0.0, 0.0);
        for _ in 0..200 {
            let q = self.free_q(&obstacles)?;
            let c = self.capsules(&q);
            let h = (c[BRACELET].0 + c[BRACELET].1) * 0.5;
            if (h - plate_centre).dot(&u) < 0.0 {
                return Some((q, goal, obstacles));
            }
        }
        None
    }
}

/// `per_family` scenes of every family (in [`Family::ALL`] order), from `seed`.
pub fn reach_scenes(model: &ArmModel<f64, 7>, per_family: usize, seed: u64) -> Vec<FamilyScene> {
    let mut out = Vec::new();
    for (fi, family) in Family::ALL.into_iter().enumerate() {
        // One stream per family: changing one family's generator leaves the others.
        let mut g = Generator {
            model,
            arm: gen3_capsules(),
            data: ArmData::new(),
            rng: StdRng::seed_from_u64(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ fi as u64),
        };
        let mut made = 0;
        let mut attempts = 0;
        while made < per_family && attempts < per_family * 50 {
            attempts += 1;
            let drawn = match family {
                Family::Across => g.across(),
                Family::Gap => g.gap(),
                Family::NearGoal => g.near_goal(),
                Family::Crossing => g.crossing(),
                Family::RandomStart => g.random_start(),
                Family::Unsolvable => g.unsolvable(),
            };
            let Some((start, goal, obstacles)) = drawn else {
                continue;
            };
            out.push(FamilyScene {
                family,
                meant_solvable: family != Family::Unsolvable,
                scene: Scene {
                    name: format!("{}-{made:03}", family.name()),
                    start,
                    goal,
                    obstacles,
                },
            });
            made += 1;
        }
    }
    out
}

/// An obstacle as JSON for the Python checker and the OMPL driver: `kind`
/// (`sphere`, `cylinder`, `box`, `capsule`, `half_space`), its parameters in
/// the base frame (m; `rotation` row-major, columns the box axes), the
/// velocity (m/s) and the exempt-capsule mask.
pub fn obstacle_json(o: &Obstacle<f64>) -> serde_json::Value {
    let v = |x: &Vector3<f64>| serde_json::json!([x.x, x.y, x.z]);
    let mut j = match o.shape() {
        Shape::Sphere(s) => {
            serde_json::json!({"kind": "sphere", "centre": v(s.centre()), "radius": s.radius()})
        }
        Shape::Cylinder(c) => {
            serde_json::json!({"kind": "cylinder", "centre": v(c.centre()), "axis": v(c.axis()),
            "radius": c.radius(), "half_height": c.half_height()})
        }
        Shape::Cuboid(b) => {
            let r = b.rotation();
            let rows: Vec<_> = (0..3)
                .map(|i| serde_json::json!([r[(i, 0)], r[(i, 1)], r[(i, 2)]]))
                .collect();
            serde_json::json!({"kind": "box", "centre": v(b.centre()), "rotation": rows,
                "half_extents": v(b.half_extents())})
        }
        Shape::Capsule(c) => {
            serde_json::json!({"kind": "capsule", "a": v(c.a()), "b": v(c.b()), "radius": c.radius()})
        }
        Shape::HalfSpace(h) => {
            serde_json::json!({"kind": "half_space", "normal": v(h.normal()), "offset": h.offset()})
        }
    };
    j["velocity"] = v(o.velocity());
    j["exempt_capsules"] = serde_json::json!(o.exempt_capsules());
    j
}

/// A family scene as JSON (name, family, meant_solvable, start, goal in rad,
/// obstacles as [`obstacle_json`]).
pub fn scene_json(s: &FamilyScene) -> serde_json::Value {
    serde_json::json!({
        "name": s.scene.name,
        "family": s.family.name(),
        "meant_solvable": s.meant_solvable,
        "start": s.scene.start.as_slice(),
        "goal": s.scene.goal.as_slice(),
        "obstacles": s.scene.obstacles.iter().map(obstacle_json).collect::<Vec<_>>(),
    })
}

//! The arm as capsules: whole-arm clearance to obstacles and collision flags.
//!
//! An [`ArmCapsules`] (constant, fixed capacity `C`) lists capsules rigidly
//! attached to the arm's links (or the fixed base), each given by its axis
//! segment in the attachment's DH frame and a radius. For a configuration,
//! [`CollisionData::update`] places them in the base frame from the cached
//! kinematics in [`ArmData`]; the pair queries then give, per (capsule,
//! obstacle), the closest points, the normal and the *clearance*
//! `signed distance(obstacle, axis segment) − capsule radius` (m): positive
//! when apart (then exactly the capsule–obstacle distance), zero in contact,
//! negative when penetrating (minus the depth of the deepest axis point, less
//! the radius).
//!
//! For repulsive forces, the point [`PairClearance::on_arm`] (the capsule
//! surface point nearest the obstacle) or [`PairClearance::on_axis`] is fixed
//! on link [`PairClearance::attachment`] and can be mapped through
//! [`crate::kinematics::point_jacobian_world`] with that link index
//! (capsules on the base have no Jacobian). Nothing allocates: the pair
//! queries report through a callback.

use crate::error::Error;
use crate::geometry::{Obstacle, SegmentQuery, Shape};
use crate::kinematics::{forward_kinematics, ArmData, Pose};
use crate::model::ArmModel;
use crate::scalar::Real;
use crate::self_collision::{capsule_pair_clearance, SelfCollisionPairs, SelfPairClearance};
use nalgebra::{SVector, Vector3};

/// What a capsule is rigidly attached to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Attachment {
    /// The fixed base: endpoints in DH frame 0 (the model's `base()` pose in
    /// the base frame).
    Base,
    /// Link `i` (0-based, the paper's DH frame `i+1`): endpoints in that
    /// link's DH frame.
    Link(usize),
}

impl Attachment {
    /// The 0-based link index, `None` for the base.
    pub fn link(&self) -> Option<usize> {
        match self {
            Attachment::Base => None,
            Attachment::Link(i) => Some(*i),
        }
    }
}

/// A capsule fixed on the arm: the points within `radius` of the segment
/// `a`–`b`, given in the attachment's frame (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinkCapsule<T: Real> {
    attachment: Attachment,
    a: Vector3<T>,
    b: Vector3<T>,
    radius: T,
    name: &'static str,
}

impl<T: Real> LinkCapsule<T> {
    /// A capsule of `radius` ≥ 0 (m; 0 gives a segment or a point) about
    /// `a`–`b` (m, attachment frame). `name` labels it in reports.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for NaN/inf; [`Error::OutOfRange`] for `radius < 0`.
    pub fn new(
        attachment: Attachment,
        a: Vector3<T>,
        b: Vector3<T>,
        radius: T,
        name: &'static str,
    ) -> Result<Self, Error> {
        if !a.iter().chain(b.iter()).all(|x| x.finite()) {
            return Err(Error::NonFinite("capsule endpoint"));
        }
        if !radius.finite() {
            return Err(Error::NonFinite("capsule radius"));
        }
        if radius < T::zero() {
            return Err(Error::OutOfRange("capsule radius (negative)"));
        }
        Ok(Self {
            attachment,
            a,
            b,
            radius,
            name,
        })
    }
    /// What the capsule is attached to.
    pub fn attachment(&self) -> Attachment {
        self.attachment
    }
    /// First axis endpoint in the attachment frame, m.
    pub fn a(&self) -> &Vector3<T> {
        &self.a
    }
    /// Second axis endpoint in the attachment frame, m.
    pub fn b(&self) -> &Vector3<T> {
        &self.b
    }
    /// Radius, m.
    pub fn radius(&self) -> T {
        self.radius
    }
    /// Label.
    pub fn name(&self) -> &'static str {
        self.name
    }
}

/// The arm's collision geometry: up to `C` capsules and the pairs of them
/// checked for self-collision.
#[derive(Debug, Clone, PartialEq)]
pub struct ArmCapsules<T: Real, const C: usize> {
    capsules: heapless::Vec<LinkCapsule<T>, C>,
    self_pairs: SelfCollisionPairs,
}

impl<T: Real, const C: usize> Default for ArmCapsules<T, C> {
    fn default() -> Self {
        Self::new()
    }
}

impl<T: Real, const C: usize> ArmCapsules<T, C> {
    /// No capsules (and no self-collision pairs).
    pub fn new() -> Self {
        Self {
            capsules: heapless::Vec::new(),
            self_pairs: SelfCollisionPairs::new(),
        }
    }
    /// Adds a capsule.
    ///
    /// # Errors
    /// [`Error::CapacityExceeded`] when `C` capsules are already held.
    pub fn push(&mut self, capsule: LinkCapsule<T>) -> Result<(), Error> {
        self.capsules
            .push(capsule)
            .map_err(|_| Error::CapacityExceeded("arm capsules"))
    }
    /// The capsules, in insertion order (their indices in the pair reports).
    pub fn capsules(&self) -> &[LinkCapsule<T>] {
        &self.capsules
    }
    /// The capsule pairs checked for self-collision.
    pub fn self_pairs(&self) -> &SelfCollisionPairs {
        &self.self_pairs
    }
    /// Sets the capsule pairs checked for self-collision (replacing any).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] when a pair names a capsule not held (the
    /// geometry is then unchanged).
    pub fn set_self_pairs(&mut self, pairs: SelfCollisionPairs) -> Result<(), Error> {
        pairs.check_count(self.capsules.len())?;
        self.self_pairs = pairs;
        Ok(())
    }
    /// Checks every attachment against a model of `N` links.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] when a capsule is attached to a link `≥ N`.
    pub fn check_model<const N: usize>(&self, _model: &ArmModel<T, N>) -> Result<(), Error> {
        for c in self.capsules.iter() {
            if let Attachment::Link(i) = c.attachment {
                if i >= N {
                    return Err(Error::OutOfRange("capsule link index"));
                }
            }
        }
        Ok(())
    }
}

/// A pair of things that can collide: an arm capsule and an obstacle, or two
/// arm capsules (a self-collision pair). Indices as in [`ArmCapsules::capsules`]
/// and the obstacle slice of the query.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Contact {
    /// Capsule `capsule` and obstacle `obstacle`.
    Obstacle {
        /// Capsule index.
        capsule: usize,
        /// Obstacle index.
        obstacle: usize,
    },
    /// Capsules `first < second` of a self-collision pair.
    SelfPair {
        /// Lower capsule index.
        first: usize,
        /// Higher capsule index.
        second: usize,
    },
    /// A point (the planner's Cartesian goal) and obstacle `obstacle`.
    Point {
        /// Obstacle index.
        obstacle: usize,
    },
}

/// A capsule placed in the base frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WorldCapsule<T: Real> {
    /// What it is attached to.
    pub attachment: Attachment,
    /// First axis endpoint, base frame, m.
    pub a: Vector3<T>,
    /// Second axis endpoint, base frame, m.
    pub b: Vector3<T>,
    /// Radius, m.
    pub radius: T,
}

/// Closest pair and clearance between one arm capsule and one obstacle.
/// All points are in the base frame (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairClearance<T: Real> {
    /// Index of the capsule in [`ArmCapsules::capsules`].
    pub capsule: usize,
    /// Index of the obstacle in the slice given to the query.
    pub obstacle: usize,
    /// The link the capsule (and `on_arm`, `on_axis`) is fixed to.
    pub attachment: Attachment,
    /// Signed distance from the obstacle to the capsule axis minus the
    /// capsule radius, m (negative when penetrating).
    pub clearance: T,
    /// Nearest point on the obstacle's surface.
    pub on_obstacle: Vector3<T>,
    /// Point of the capsule axis nearest the obstacle (deepest when inside).
    pub on_axis: Vector3<T>,
    /// Point of the capsule surface nearest the obstacle:
    /// `on_axis − radius · normal`.
    pub on_arm: Vector3<T>,
    /// Parameter of `on_axis` along the capsule axis `a → b`, in `[0, 1]`.
    pub t: T,
    /// Unit normal at `on_obstacle`, pointing from the obstacle towards the
    /// arm (the obstacle's outward normal): the direction of a repulsive force.
    pub normal: Vector3<T>,
}

/// The minimum whole-arm clearance over every (capsule, obstacle) pair.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClearanceReport<T: Real> {
    /// The pair with the smallest clearance.
    pub min: PairClearance<T>,
    /// `true` when the minimum clearance is ≤ 0 (contact or penetration).
    pub colliding: bool,
}

/// The placed capsules of one configuration (workspace; reuse it).
#[derive(Debug, Clone)]
pub struct CollisionData<T: Real, const C: usize> {
    world: heapless::Vec<WorldCapsule<T>, C>,
}

impl<T: Real, const C: usize> Default for CollisionData<T, C> {
    fn default() -> Self {
        Self::new()
    }
}

#[inline]
fn place<T: Real, const N: usize>(
    capsule: &LinkCapsule<T>,
    model: &ArmModel<T, N>,
    data: &ArmData<T, N>,
) -> Result<WorldCapsule<T>, Error> {
    let pose: &Pose<T> = match capsule.attachment {
        Attachment::Base => model.base(),
        Attachment::Link(i) => data
            .link_pose(i)
            .ok_or(Error::OutOfRange("capsule link index"))?,
    };
    Ok(WorldCapsule {
        attachment: capsule.attachment,
        a: pose.transform_point(&capsule.a),
        b: pose.transform_point(&capsule.b),
        radius: capsule.radius,
    })
}

impl<T: Real, const C: usize> CollisionData<T, C> {
    /// An empty workspace (no capsules placed).
    pub fn new() -> Self {
        Self {
            world: heapless::Vec::new(),
        }
    }

    /// Places every capsule of `capsules` in the base frame for the joint
    /// angles `q` (rad), computing forward kinematics into `data` unless they
    /// are cached for `q`. Returns the placed capsules.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for non-finite `q`; [`Error::OutOfRange`] for a
    /// capsule attached to a link `≥ N`. On error no capsules are held.
    pub fn update<const N: usize>(
        &mut self,
        capsules: &ArmCapsules<T, C>,
        model: &ArmModel<T, N>,
        data: &mut ArmData<T, N>,
        q: &SVector<T, N>,
    ) -> Result<&[WorldCapsule<T>], Error> {
        self.world.clear();
        forward_kinematics(model, data, q)?;
        for c in capsules.capsules.iter() {
            let w = match place(c, model, data) {
                Ok(w) => w,
                Err(e) => {
                    self.world.clear();
                    return Err(e);
                }
            };
            // Capacity is C on both sides: this push cannot fail.
            if self.world.push(w).is_err() {
                self.world.clear();
                return Err(Error::CapacityExceeded("collision data"));
            }
        }
        Ok(&self.world)
    }

    /// The capsules placed by the last [`CollisionData::update`].
    pub fn world_capsules(&self) -> &[WorldCapsule<T>] {
        &self.world
    }

    /// Closest pair and clearance of placed capsule `capsule` and `obstacle`
    /// (reported with index `obstacle_index`).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for a capsule index not placed;
    /// [`Error::NumericalFailure`] if the geometry overflows.
    pub fn pair(
        &self,
        capsule: usize,
        obstacle_index: usize,
        obstacle: &Obstacle<T>,
    ) -> Result<PairClearance<T>, Error> {
        let w = self
            .world
            .get(capsule)
            .ok_or(Error::OutOfRange("capsule index"))?;
        pair_of(capsule, w, obstacle_index, obstacle)
    }

    /// Calls `f` with the closest pair of every (capsule, obstacle)
    /// combination, capsule-major order, except the pairs whose obstacle
    /// exempts the capsule ([`Obstacle::exempts`]).
    ///
    /// # Errors
    /// [`Error::NumericalFailure`] if the geometry overflows (`f` may have
    /// been called for earlier pairs).
    pub fn for_each_pair(
        &self,
        obstacles: &[Obstacle<T>],
        mut f: impl FnMut(&PairClearance<T>),
    ) -> Result<(), Error> {
        for (ci, w) in self.world.iter().enumerate() {
            for (oi, o) in obstacles.iter().enumerate() {
                if o.exempts(ci) {
                    continue;
                }
                f(&pair_of(ci, w, oi, o)?);
            }
        }
        Ok(())
    }

    /// Like [`CollisionData::for_each_pair`], but skips pairs whose clearance
    /// is certainly above `cutoff` (m), judged without square roots from the
    /// obstacle's bounding ball and the capsule axis. Pairs reported may still
    /// have clearance above `cutoff`; every pair with clearance ≤ `cutoff` is
    /// reported. Use the repulsive field's influence distance as `cutoff`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a NaN `cutoff`; as `for_each_pair` otherwise.
    pub fn for_each_pair_within(
        &self,
        obstacles: &[Obstacle<T>],
        cutoff: T,
        mut f: impl FnMut(&PairClearance<T>),
    ) -> Result<(), Error> {
        if cutoff.partial_cmp(&T::zero()).is_none() {
            return Err(Error::NonFinite("clearance cutoff"));
        }
        for (ci, w) in self.world.iter().enumerate() {
            let d = w.b - w.a;
            let dd = d.norm_squared();
            for (oi, o) in obstacles.iter().enumerate() {
                if o.exempts(ci) {
                    continue;
                }
                // clearance ≥ |c − axis| − R − r, with c, R the obstacle's bounding ball.
                let reach = cutoff + o.bounding_radius() + w.radius;
                if reach < T::zero() {
                    continue;
                }
                let c = o.shape().centre();
                let t = if dd > T::zero() {
                    let t = (c - w.a).dot(&d) / dd;
                    if t < T::zero() {
                        T::zero()
                    } else if t > T::one() {
                        T::one()
                    } else {
                        t
                    }
                } else {
                    T::zero()
                };
                let gap2 = (c - (w.a + d * t)).norm_squared();
                if gap2 > reach * reach {
                    continue;
                }
                f(&pair_of(ci, w, oi, o)?);
            }
        }
        Ok(())
    }

    /// The minimum whole-arm clearance over all pairs and the collision flag;
    /// `None` when there are no capsules or no obstacles.
    ///
    /// # Errors
    /// As [`CollisionData::for_each_pair`].
    pub fn clearance(
        &self,
        obstacles: &[Obstacle<T>],
    ) -> Result<Option<ClearanceReport<T>>, Error> {
        let mut best: Option<PairClearance<T>> = None;
        self.for_each_pair(obstacles, |p| match best {
            Some(b) if b.clearance <= p.clearance => {}
            _ => best = Some(*p),
        })?;
        Ok(best.map(|min| ClearanceReport {
            colliding: min.clearance <= T::zero(),
            min,
        }))
    }

    /// Calls `f` with the clearance of every self-collision pair of
    /// `capsules` (the geometry last placed by [`CollisionData::update`]), in
    /// list order.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] when a pair names a capsule not placed;
    /// [`Error::NumericalFailure`] if the geometry overflows.
    pub fn for_each_self_pair(
        &self,
        capsules: &ArmCapsules<T, C>,
        mut f: impl FnMut(&SelfPairClearance<T>),
    ) -> Result<(), Error> {
        for (k, p) in capsules.self_pairs.pairs().iter().enumerate() {
            let (Some(a), Some(b)) = (self.world.get(p.first), self.world.get(p.second)) else {
                return Err(Error::OutOfRange("self-collision pair capsule index"));
            };
            let mut c = capsule_pair_clearance((p.first, a), (p.second, b))?;
            c.pair = k;
            f(&c);
        }
        Ok(())
    }

    /// The self-collision pair with the smallest clearance, `None` without
    /// pairs.
    ///
    /// # Errors
    /// As [`CollisionData::for_each_self_pair`].
    pub fn self_clearance(
        &self,
        capsules: &ArmCapsules<T, C>,
    ) -> Result<Option<SelfPairClearance<T>>, Error> {
        let mut best: Option<SelfPairClearance<T>> = None;
        self.for_each_self_pair(capsules, |p| match best {
            Some(b) if b.clearance <= p.clearance => {}
            _ => best = Some(*p),
        })?;
        Ok(best)
    }

    /// `true` when any capsule touches or penetrates any obstacle
    /// (stops at the first such pair).
    ///
    /// # Errors
    /// As [`CollisionData::for_each_pair`].
    pub fn in_collision(&self, obstacles: &[Obstacle<T>]) -> Result<bool, Error> {
        for (ci, w) in self.world.iter().enumerate() {
            for (oi, o) in obstacles.iter().enumerate() {
                if o.exempts(ci) {
                    continue;
                }
                if pair_of(ci, w, oi, o)?.clearance <= T::zero() {
                    return Ok(true);
                }
            }
        }
        Ok(false)
    }
}

#[inline]
fn pair_of<T: Real>(
    capsule: usize,
    w: &WorldCapsule<T>,
    obstacle_index: usize,
    obstacle: &Obstacle<T>,
) -> Result<PairClearance<T>, Error> {
    let q: SegmentQuery<T> = obstacle.shape().segment_query_unchecked(&w.a, &w.b);
    let clearance = q.distance - w.radius;
    if !clearance.finite() || !q.normal.iter().all(|x| x.finite()) {
        return Err(Error::NumericalFailure("capsule clearance"));
    }
    Ok(PairClearance {
        capsule,
        obstacle: obstacle_index,
        attachment: w.attachment,
        clearance,
        on_obstacle: q.on_obstacle,
        on_axis: q.on_segment,
        on_arm: q.on_segment - q.normal * w.radius,
        t: q.t,
        normal: q.normal,
    })
}

/// Whole-arm clearance in one call: places `capsules` for `q` into `cdata`
/// and returns the minimum clearance report (see [`CollisionData::clearance`]).
///
/// # Errors
/// As [`CollisionData::update`] and [`CollisionData::clearance`].
pub fn arm_clearance<T: Real, const N: usize, const C: usize>(
    capsules: &ArmCapsules<T, C>,
    model: &ArmModel<T, N>,
    data: &mut ArmData<T, N>,
    cdata: &mut CollisionData<T, C>,
    q: &SVector<T, N>,
    obstacles: &[Obstacle<T>],
) -> Result<Option<ClearanceReport<T>>, Error> {
    cdata.update(capsules, model, data, q)?;
    cdata.clearance(obstacles)
}

// ------------------------------------------------------------ Gen3 preset

/// Number of capsules of [`gen3_capsules`].
pub const GEN3_CAPSULE_COUNT: usize = 9;

/// Offsets `c_i` (m) along z from the URDF joint frame `i` to the modified-DH
/// frame `i`: the URDF joint origin is `(0, 0, −c_i)` in DH frame `i`, and the
/// axes agree, so a point `p` of URDF link frame `i` (for example a vertex of
/// Kinova's link mesh) is `p + (0, 0, −c_i)` in DH frame `i`.
/// Source: `shared/reference/gen3_reference.json` `model.modified_dh.c_shift`.
pub const GEN3_C_SHIFT: [f64; 7] = [
    -0.12838,
    -0.006375,
    -0.21038,
    -0.006375,
    -0.10593,
    -0.00017505,
    -0.061525,
];

/// Worst-case margin by which every vertex of Kinova's collision mesh of a
/// Gen3 link lies inside its [`GEN3_CAPSULE_FIT`] capsule, m (the issue's
/// requirement: at least 5 mm; proven by `core/tests/capsule_fit.rs` on the
/// meshes in `core/tests/data/meshes/`).
pub const GEN3_CAPSULE_MESH_MARGIN: f64 = 0.005;

/// The Gen3 link capsules fitted to Kinova's collision meshes: per link
/// `(a, b, radius)`, the axis endpoints in the attachment frame (the base frame
/// for `base_link`, the modified-DH frame of the link otherwise) and the radius, m.
/// Order: base, shoulder, half arm 1, half arm 2, forearm, spherical wrist 1,
/// spherical wrist 2, bracelet.
///
/// Source: generated by `scripts/fit_capsules.py` from Kinova's collision
/// meshes (`Kinovarobotics/ros2_kortex` `kortex_description/arms/gen3/7dof/meshes/`,
/// commit `1fdbef34`, BSD-3-Clause, © 2018 Kinova inc.; copies in
/// `core/tests/data/meshes/`), each mesh moved from its URDF link frame into the
/// DH frame by [`GEN3_C_SHIFT`]. Method: minimum-volume capsule over the mesh's
/// convex-hull vertices with [`GEN3_CAPSULE_MESH_MARGIN`] (Nelder–Mead, then
/// SLSQP), ends pulled in while the margin holds, endpoints rounded to 0.1 mm and
/// the radius up to 0.1 mm. Worst vertex margin and volume against the mesh's
/// convex hull per link: docs/e-apf.md §2.
pub const GEN3_CAPSULE_FIT: [([f64; 3], [f64; 3], f64); 8] = [
    // base_link: worst vertex margin 5.05 mm, volume 1.84× the mesh's convex hull
    ([0.0001, 0.0, 0.1445], [-0.0045, 0.0, 0.0149], 0.0578),
    // shoulder_link: worst vertex margin 5.04 mm, volume 1.73× the mesh's convex hull
    ([0.0, 0.0, 0.0958], [0.0, -0.0078, 0.0], 0.0584),
    // half_arm_1_link: worst vertex margin 5.01 mm, volume 1.63× the mesh's convex hull
    ([0.0, -0.2124, 0.0], [0.0, 0.0038, -0.0127], 0.0525),
    // half_arm_2_link: worst vertex margin 5.08 mm, volume 1.68× the mesh's convex hull
    ([0.0, 0.0, 0.1806], [0.0, -0.0043, -0.0051], 0.0569),
    // forearm_link: worst vertex margin 5.05 mm, volume 1.93× the mesh's convex hull
    ([0.0, -0.1885, 0.0], [0.0, 0.0033, -0.0138], 0.0524),
    // spherical_wrist_1_link: worst vertex margin 5.07 mm, volume 1.83× the mesh's convex hull
    ([0.0, -0.0129, 0.0], [0.0, 0.0, 0.0761], 0.0481),
    // spherical_wrist_2_link: worst vertex margin 5.06 mm, volume 1.70× the mesh's convex hull
    ([0.0, -0.0010, -0.0195], [0.0, -0.1005, 0.0], 0.0441),
    // bracelet_link (mesh bracelet_no_vision_link): worst vertex margin 5.02 mm,
    // volume 2.25× the mesh's convex hull (nearly a ball)
    ([0.0001, 0.0, 0.0257], [-0.0002, 0.0, 0.0258], 0.0522),
];

/// The Gen3 capsule pairs checked for self-collision (indices of
/// [`gen3_capsules`]): every pair on non-adjacent bodies whose clearance can
/// become negative within the joint limits.
///
/// Source: `scripts/self_collision_pairs.py` (the smallest capsule–capsule
/// clearance over the joint ranges, by uniform sampling then bounded L-BFGS-B,
/// with the capsules placed by Pinocchio on Kinova's URDF). Left out, with the
/// reason:
/// - adjacent bodies (base–shoulder, shoulder–half arm 1, …, wrist 2–bracelet):
///   they share a joint, and the actuator housing at each joint belongs to one
///   link's mesh, so their capsules overlap there by construction;
/// - the end-effector point (capsule 8): it lies inside the bracelet capsule
///   on the same link, so the bracelet's pairs cover it;
/// - the 13 non-adjacent pairs the kinematics keep apart, smallest clearance
///   found: base–half arm 1 1.3 mm (at the joint-2 limit), half arm 1–forearm
///   8.6 mm, half arm 2–wrist 2 12.2 mm, forearm–wrist 2 13.0 mm,
///   shoulder–wrist 1 16.3 mm, wrist 1–bracelet 22.6 mm, half arm 2–wrist 1
///   26.0 mm, base–forearm 26.7 mm, half arm 1–wrist 1 29.2 mm,
///   forearm–bracelet 30.2 mm, base–half arm 2 73.7 mm, shoulder–half arm 2
///   80.8 mm, shoulder–forearm 93.7 mm. Their meshes therefore stay at least
///   1.3 mm + 2 × 5 mm apart.
///
/// No non-adjacent pair overlaps at the zero pose. The test
/// `core/tests/self_collision.rs` checks the list (each listed pair collides
/// at its witness configuration, no left-out pair collides on 20 000 random
/// configurations).
pub const GEN3_SELF_COLLISION_PAIRS: [(usize, usize); 8] = [
    (0, 5), // base_link / spherical_wrist_1_link: down to −95.5 mm
    (0, 6), // base_link / spherical_wrist_2_link: down to −101.9 mm
    (0, 7), // base_link / bracelet_link: down to −110.0 mm
    (1, 6), // shoulder_link / spherical_wrist_2_link: down to −67.6 mm
    (1, 7), // shoulder_link / bracelet_link: down to −110.6 mm
    (2, 6), // half_arm_1_link / spherical_wrist_2_link: down to −30.1 mm
    (2, 7), // half_arm_1_link / bracelet_link: down to −79.5 mm
    (3, 7), // half_arm_2_link / bracelet_link: down to −13.9 mm
];

/// The Gen3's mounting table: the half-space z ≤ 0 of the base frame (the
/// base's bottom face is the plane z = 0 of `base_link`, Kinova's URDF), with
/// the base and shoulder capsules (0 and 1 of [`gen3_capsules`]) exempt.
///
/// Why exemptions rather than a shorter base capsule: the base capsule
/// contains the base's mesh with the 5 mm margin, including the rim of its
/// flat bottom face at z = 0, so it necessarily reaches 4.3 cm below the
/// plane; the base is bolted to the table, so their contact is no collision.
/// The shoulder turns only about the vertical joint-1 axis, so its clearance
/// to the plane is a constant 0.131 m: it can never meet the table, and
/// leaving it out keeps that constant out of the clearance figures. Every
/// other capsule counts against the table.
pub fn gen3_mounting_table<T: Real>() -> Obstacle<T> {
    // Shape::half_space(+z, 0) is valid: a unit normal and a finite offset.
    let table = Shape::HalfSpace(crate::geometry::HalfSpace::new_unchecked(
        Vector3::z(),
        T::zero(),
    ));
    Obstacle::fixed(table).with_exempt_capsules(GEN3_TABLE_EXEMPT_CAPSULES)
}

/// The capsules of [`gen3_capsules`] exempt from [`gen3_mounting_table`]
/// (bit mask): the base (0) and the shoulder (1).
pub const GEN3_TABLE_EXEMPT_CAPSULES: u32 = (1 << GEN3_BASE_CAPSULE) | (1 << 1);

/// Index of the base capsule in [`gen3_capsules`].
pub const GEN3_BASE_CAPSULE: usize = 0;

/// Names of the Gen3 preset capsules (the URDF link names), then the
/// end-effector point.
pub const GEN3_CAPSULE_NAMES: [&str; GEN3_CAPSULE_COUNT] = [
    "base_link",
    "shoulder_link",
    "half_arm_1_link",
    "half_arm_2_link",
    "forearm_link",
    "spherical_wrist_1_link",
    "spherical_wrist_2_link",
    "bracelet_link",
    "end_effector_point",
];

/// The Kinova Gen3 7-DOF (as [`crate::gen3::gen3`]) as capsules, in order:
/// 0. `base_link`, fixed (endpoints in the base frame, which is DH frame 0 of
///    `gen3()`); it reaches about 4 cm below the mounting plane z = 0 because
///    it contains the base's flat bottom edge with the margin.
/// 1. `shoulder_link` … 7. `bracelet_link`: on links 0…6 (DH frames 1…7).
/// 8. `end_effector_point`: the end-effector origin itself, radius 0 (the
///    point the paper's end-effector distances refer to; it lies inside the
///    bracelet capsule).
///
/// Capsules 0…7 are [`GEN3_CAPSULE_FIT`]: every vertex of Kinova's collision
/// mesh of the link lies inside its capsule by at least
/// [`GEN3_CAPSULE_MESH_MARGIN`] (5 mm), so a positive capsule clearance means
/// the real link is at least 5 mm away.
pub fn gen3_capsules<T: Real>() -> ArmCapsules<T, GEN3_CAPSULE_COUNT> {
    let v = |p: [f64; 3]| Vector3::new(T::lit(p[0]), T::lit(p[1]), T::lit(p[2]));
    let mut out = ArmCapsules::new();
    for (k, (a, b, r)) in GEN3_CAPSULE_FIT.iter().enumerate() {
        let attachment = if k == 0 {
            Attachment::Base
        } else {
            Attachment::Link(k - 1)
        };
        // Capacity GEN3_CAPSULE_COUNT (9) > the 8 fitted capsules.
        let _ = out.capsules.push(LinkCapsule {
            attachment,
            a: v(*a),
            b: v(*b),
            radius: T::lit(*r),
            name: GEN3_CAPSULE_NAMES[k],
        });
    }
    // The tool frame of gen3() has no translation: the end effector is the
    // origin of DH frame 7 (gen3_reference.json `model.modified_dh.T_tool`).
    let _ = out.capsules.push(LinkCapsule {
        attachment: Attachment::Link(6),
        a: Vector3::zeros(),
        b: Vector3::zeros(),
        radius: T::zero(),
        name: GEN3_CAPSULE_NAMES[8],
    });
    for (i, j) in GEN3_SELF_COLLISION_PAIRS {
        // Distinct, in range and unique (checked by core/tests/self_collision.rs).
        let _ = out.self_pairs.push(i, j);
    }
    out
}

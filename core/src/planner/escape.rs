//! The sampled escape: when the field stalls, a sub-goal on a collision-free
//! path to the goal found by a bounded RRT-Connect (Kuffner & LaValle,
//! *RRT-Connect: an efficient approach to single-query path planning*, ICRA
//! 2000), followed along a certified straight joint-space segment.
//!
//! * **Search.** Two trees (rooted at the stalled configuration and at the
//!   joint goal) of at most [`ESCAPE_TREE_CAPACITY`] nodes each, held on the
//!   stack for the duration of the search only (no heap; the planner's state
//!   does not grow). Samples are uniform within the joint limits (a
//!   continuous joint within ±π beyond its start and goal values, as OMPL's
//!   reference runs); an extension moves at most
//!   [`SampledEscape::extension`] rad (joint-space norm) towards the sample,
//!   and each edge is certified by conservative advancement
//!   ([`crate::motion_guard::advance`]) to keep [`SampledEscape::clearance`]
//!   from every obstacle (at its current position), the table and the
//!   self-collision pairs. At most [`SampledEscape::iterations`] samples.
//! * **Sub-goal.** From the found path the farthest node the current
//!   configuration sees along one certified straight segment (greedy
//!   shortcut from the goal backwards): with a visible goal, the goal itself.
//! * **Following.** While escaping, the planner does not integrate the field:
//!   it moves straight towards the sub-goal with a trapezoidal speed profile
//!   (joint speeds within the planner's limits, acceleration
//!   [`SampledEscape::acceleration`] rad/s² along the segment, the velocity
//!   component across the segment dropped when the escape starts, at most the
//!   stall speed), so every configuration it passes was certified. Every step
//!   still goes through the planner's motion guard (moving obstacles). At the
//!   sub-goal the next one is chosen the same way; at the goal the planner
//!   settles and reports `Reached`. After [`SampledEscape::walk_budget`]
//!   steps, or when no path is found (at a stall: then one certified
//!   random-walk segment first), the field takes over again.
//!
//! No state beyond the random walk's (sub-goal, steps left, generator) is
//! needed, so snapshots, the C ABI and the FMU state are unchanged.

use super::{Goal, Planner, PlannerConfig, Rng};
use crate::collision::{ArmCapsules, CollisionData};
use crate::error::Error;
use crate::geometry::Obstacle;
use crate::kinematics::ArmData;
use crate::model::ArmModel;
use crate::motion_guard::{advance, nearest_contact, SweepBounds};
use crate::scalar::Real;
use nalgebra::SVector;

/// Nodes per search tree.
pub const ESCAPE_TREE_CAPACITY: usize = 96;

/// Most shortcut segments tested when choosing the sub-goal on a found path.
pub const VISIBILITY_TESTS: u32 = 6;

/// Most [`advance`] calls one segment certification makes (each at most
/// [`crate::motion_guard::MAX_ADVANCE_ITERATIONS`] clearance evaluations).
pub const CERTIFY_CALLS: u32 = 8;

/// Most samples one search may draw (a project bound on the cost of one
/// planner step: each sample costs up to two extensions of
/// [`CERTIFY_CALLS`] guard calls; the default is 200).
pub const MAX_SAMPLED_ITERATIONS: u32 = 10_000;

/// The sampled escape's parameters (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SampledEscape<T> {
    /// Switch: `false` gives the random-walk escape (sub-goal in a random
    /// direction, approached through the field).
    pub enabled: bool,
    /// Clearance every certified segment keeps, m (default 5 mm; never less
    /// than the planner's collision margin, and at most half the clearance of
    /// the configuration the search starts from).
    pub clearance: T,
    /// Longest tree extension, rad (joint-space norm; default 0.4).
    pub extension: T,
    /// Samples per search (default 200).
    pub iterations: u32,
    /// Acceleration along a followed segment, rad/s² (largest joint; default 2).
    pub acceleration: T,
    /// Steps one escape may follow sampled sub-goals before the field takes
    /// over again (default 4000, 40 s of virtual time at dt = 10 ms).
    pub walk_budget: u32,
}

impl<T: Real> SampledEscape<T> {
    /// The project's defaults (docs/reach.md gives the reasons).
    pub fn project_default() -> Self {
        Self {
            enabled: true,
            clearance: T::lit(0.005),
            extension: T::lit(0.4),
            iterations: 200,
            acceleration: T::lit(2.0),
            walk_budget: 4000,
        }
    }

    /// Checks the parameters (when enabled).
    pub fn validate(&self) -> Result<(), Error> {
        if !self.enabled {
            return Ok(());
        }
        let s = [self.clearance, self.extension, self.acceleration];
        if !s.iter().all(|x| x.finite()) {
            return Err(Error::NonFinite("sampled escape parameters"));
        }
        if self.clearance < T::zero()
            || self.extension <= T::zero()
            || self.acceleration <= T::zero()
            || self.iterations == 0
            || self.walk_budget == 0
        {
            return Err(Error::OutOfRange(
                "sampled escape: clearance >= 0, extension, acceleration, iterations, walk_budget > 0",
            ));
        }
        if self.iterations > MAX_SAMPLED_ITERATIONS {
            return Err(Error::OutOfRange(
                "sampled escape: iterations <= 10000 (bounded cost of one planner step)",
            ));
        }
        Ok(())
    }
}

/// What the search needs from the planner's call.
pub(super) struct Context<'a, T: Real, const N: usize, const C: usize> {
    pub model: &'a ArmModel<T, N>,
    pub arm: &'a ArmCapsules<T, C>,
    pub obstacles: &'a [Obstacle<T>],
    pub bounds: &'a SweepBounds<T, N, C>,
    pub data: &'a mut ArmData<T, N>,
    pub margin: T,
}

impl<T: Real, const N: usize, const C: usize> Context<'_, T, N, C> {
    /// Clearance of `q` over every checked pair, m.
    fn clearance(&mut self, q: &SVector<T, N>) -> Result<T, Error> {
        let mut cdata = CollisionData::<T, C>::new();
        cdata.update(self.arm, self.model, self.data, q)?;
        Ok(nearest_contact(self.arm, &cdata, self.obstacles)?.clearance)
    }

    /// The certified fraction of the straight segment `a → b` (1: all of it
    /// keeps the margin).
    fn certify(&mut self, a: &SVector<T, N>, b: &SVector<T, N>) -> Result<T, Error> {
        let mut cdata = CollisionData::<T, C>::new();
        let dq = b - a;
        let mut s = T::zero();
        for _ in 0..CERTIFY_CALLS {
            let from = a + dq * s;
            let rest = dq * (T::one() - s);
            let adv = advance(
                self.bounds,
                self.arm,
                self.model,
                self.data,
                &mut cdata,
                self.obstacles,
                &from,
                &rest,
                self.margin,
            )?;
            if adv.blocked && adv.fraction <= T::zero() {
                return Ok(s);
            }
            s += (T::one() - s) * adv.fraction;
            if adv.blocked || adv.fraction >= T::one() {
                return Ok(if adv.blocked { s } else { T::one() });
            }
        }
        Ok(s)
    }
}

/// A search tree of fixed capacity.
struct Tree<T: Real, const N: usize> {
    nodes: [SVector<T, N>; ESCAPE_TREE_CAPACITY],
    parent: [u16; ESCAPE_TREE_CAPACITY],
    len: usize,
}

impl<T: Real, const N: usize> Tree<T, N> {
    fn new(root: SVector<T, N>) -> Self {
        let mut t = Self {
            nodes: [root; ESCAPE_TREE_CAPACITY],
            parent: [0; ESCAPE_TREE_CAPACITY],
            len: 1,
        };
        t.nodes[0] = root;
        t
    }
    fn nearest(&self, q: &SVector<T, N>) -> usize {
        let mut best = 0;
        let mut d = T::lit(f64::INFINITY);
        for (i, n) in self.nodes.iter().take(self.len).enumerate() {
            let e = (n - q).norm_squared();
            if e < d {
                d = e;
                best = i;
            }
        }
        best
    }
    fn push(&mut self, q: SVector<T, N>, parent: usize) -> Option<usize> {
        let (Some(node), Some(up)) = (self.nodes.get_mut(self.len), self.parent.get_mut(self.len))
        else {
            return None;
        };
        *node = q;
        *up = parent as u16;
        self.len += 1;
        Some(self.len - 1)
    }
    /// Node `i` (the root for an index past the tree: never reached, the
    /// indices come from the tree; no panic path in the firmware build).
    fn node(&self, i: usize) -> SVector<T, N> {
        self.nodes.get(i).copied().unwrap_or(self.nodes[0])
    }
    /// The parent of node `i` (the root for the root or an index past the tree).
    fn parent_of(&self, i: usize) -> usize {
        self.parent.get(i).map_or(0, |&p| p as usize)
    }
}

/// Outcome of one tree extension.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Extend {
    Trapped,
    Advanced(usize),
    Reached(usize),
}

/// Extends `tree` from its node nearest `target` by at most `step` rad.
fn extend<T: Real, const N: usize, const C: usize>(
    ctx: &mut Context<'_, T, N, C>,
    tree: &mut Tree<T, N>,
    target: &SVector<T, N>,
    step: T,
) -> Result<Extend, Error> {
    let n = tree.nearest(target);
    let from = tree.node(n);
    let mut d = target - from;
    let len = d.norm();
    let reaches = len <= step;
    if !reaches {
        d *= step / len;
    }
    let f = ctx.certify(&from, &(from + d))?;
    if f >= T::one() {
        return Ok(match tree.push(from + d, n) {
            None => Extend::Trapped,
            Some(i) if reaches => Extend::Reached(i),
            Some(i) => Extend::Advanced(i),
        });
    }
    // Keep nodes off the margin: back off to 90 % of the certified part.
    let f = f * T::lit(0.9);
    if f * len.min(step) < step * T::lit(0.05) {
        return Ok(Extend::Trapped);
    }
    Ok(tree
        .push(from + d * f, n)
        .map_or(Extend::Trapped, Extend::Advanced))
}

/// Bounded RRT-Connect from `start` to `goal`; on success, the farthest node
/// of the path seen from `start` along one certified segment.
#[inline(never)]
pub(super) fn search<T: Real, const N: usize, const C: usize>(
    ctx: &mut Context<'_, T, N, C>,
    cfg: &PlannerConfig<T, N>,
    rng: &mut Rng,
    start: &SVector<T, N>,
    goal: &SVector<T, N>,
) -> Result<Option<SVector<T, N>>, Error> {
    let p = cfg.escape.sampling;
    if ctx.certify(start, goal)? >= T::one() {
        return Ok(Some(*goal));
    }
    let mut lo = SVector::<T, N>::zeros();
    let mut hi = SVector::<T, N>::zeros();
    for (i, l) in ctx.model.limits().iter().enumerate() {
        if l.lower.finite() && l.upper.finite() {
            lo[i] = l.lower;
            hi[i] = l.upper;
        } else {
            lo[i] = start[i].min(goal[i]) - T::pi();
            hi[i] = start[i].max(goal[i]) + T::pi();
        }
    }
    let mut a = Tree::new(*start);
    let mut b = Tree::new(*goal);
    let mut a_is_start = true;
    for _ in 0..p.iterations {
        let u = SVector::<T, N>::from_fn(|i, _| {
            let s = (rng.symmetric::<T>() + T::one()) * T::lit(0.5);
            lo[i] + (hi[i] - lo[i]) * s
        });
        if let Extend::Advanced(na) | Extend::Reached(na) = extend(ctx, &mut a, &u, p.extension)? {
            let target = a.node(na);
            loop {
                match extend(ctx, &mut b, &target, p.extension)? {
                    Extend::Trapped => break,
                    Extend::Advanced(_) => continue,
                    Extend::Reached(nb) => {
                        let (ts, is, tg, ig) = if a_is_start {
                            (&a, na, &b, nb)
                        } else {
                            (&b, nb, &a, na)
                        };
                        return first_visible(ctx, ts, is, tg, ig, start).map(Some);
                    }
                }
            }
        }
        if a.len >= ESCAPE_TREE_CAPACITY && b.len >= ESCAPE_TREE_CAPACITY {
            break;
        }
        core::mem::swap(&mut a, &mut b);
        a_is_start = !a_is_start;
    }
    Ok(None)
}

/// The path is the start tree's chain root → `is`, then the goal tree's chain
/// `ig` → root (the goal). Returns the node nearest the goal along the path
/// that `start` sees along one certified segment (at worst the first path
/// node after `start`, whose edge is certified).
fn first_visible<T: Real, const N: usize, const C: usize>(
    ctx: &mut Context<'_, T, N, C>,
    ts: &Tree<T, N>,
    is: usize,
    tg: &Tree<T, N>,
    ig: usize,
    start: &SVector<T, N>,
) -> Result<SVector<T, N>, Error> {
    // Goal tree: from the goal (root) back to ig, i.e. the path from its end.
    let mut chain = [0u16; ESCAPE_TREE_CAPACITY];
    let mut k = 0;
    let mut i = ig;
    while let Some(c) = chain.get_mut(k) {
        *c = i as u16;
        k += 1;
        if i == 0 {
            break;
        }
        i = tg.parent_of(i);
    }
    // chain[k-1] is the goal; test from the goal backwards to ig, at most
    // VISIBILITY_TESTS segments in all (each certification costs up to
    // CERTIFY_CALLS guard calls).
    let mut tests = 0;
    for j in (0..k).rev() {
        if tests >= VISIBILITY_TESTS {
            break;
        }
        tests += 1;
        let q = tg.node(chain.get(j).map_or(0, |&c| c as usize));
        if ctx.certify(start, &q)? >= T::one() {
            return Ok(q);
        }
    }
    // Then the start tree from `is` back towards its root; its first node
    // after the root is certified from it.
    let mut i = is;
    let mut last = ts.node(is);
    while i != 0 {
        let q = ts.node(i);
        if ts.parent_of(i) == 0 {
            return Ok(q);
        }
        if tests < VISIBILITY_TESTS {
            tests += 1;
            if ctx.certify(start, &q)? >= T::one() {
                return Ok(q);
            }
        }
        last = q;
        i = ts.parent_of(i);
    }
    Ok(last)
}

impl<T: Real, const N: usize> Planner<T, N> {
    /// The next sampled sub-goal from `q` (module docs): the goal when it is
    /// seen along a certified segment, else the search's; failing that one
    /// certified segment of a random walk. `None` for a Cartesian goal or
    /// when not even that segment is free.
    pub(super) fn sampled_sub_goal<const C: usize>(
        &mut self,
        model: &ArmModel<T, N>,
        arm: &ArmCapsules<T, C>,
        obstacles: &[Obstacle<T>],
        q: &SVector<T, N>,
        random_fallback: bool,
    ) -> Result<Option<SVector<T, N>>, Error> {
        let cfg = self.config;
        let bounds = SweepBounds::new(model, arm)?;
        let mut ctx = Context {
            model,
            arm,
            obstacles,
            bounds: &bounds,
            data: &mut self.data,
            margin: T::zero(),
        };
        let here = ctx.clearance(q)?;
        let mut margin = cfg
            .escape
            .sampling
            .clearance
            .min(here * T::lit(0.5))
            .max(cfg.collision_margin);
        let goal = match self.goal {
            Goal::Joint(g) => Some(g),
            Goal::Cartesian(_) => None,
        };
        if let Some(g) = goal {
            let there = ctx.clearance(&g)?;
            margin = margin.min(there * T::lit(0.5)).max(cfg.collision_margin);
            ctx.margin = margin;
            if let Some(s) = search(&mut ctx, &cfg, &mut self.rng, q, &g)? {
                return Ok(Some(s));
            }
        }
        ctx.margin = margin;
        if !random_fallback {
            return Ok(None);
        }
        // One certified random-walk segment.
        let mut d = SVector::<T, N>::from_fn(|_, _| self.rng.symmetric::<T>());
        let n = d.norm();
        if n > T::lit(1e-9) {
            d /= n;
        }
        let mut sub = q + d * cfg.escape.walk_distance;
        for (i, l) in model.limits().iter().enumerate() {
            sub[i] = sub[i].max(l.lower).min(l.upper);
        }
        let f = ctx.certify(q, &sub)? * T::lit(0.9);
        if f <= T::lit(1e-3) {
            return Ok(None);
        }
        Ok(Some(q + (sub - q) * f))
    }
}

/// One step along the straight segment `q → sub` (module docs): the next
/// position and velocity, and whether the sub-goal is reached.
pub(super) fn follow<T: Real, const N: usize>(
    cfg: &PlannerConfig<T, N>,
    q: &SVector<T, N>,
    qd: &SVector<T, N>,
    sub: &SVector<T, N>,
) -> (SVector<T, N>, SVector<T, N>, bool) {
    let d = sub - q;
    let len = d.norm();
    if len <= T::lit(1e-12) {
        return (*sub, SVector::zeros(), true);
    }
    let u = d / len;
    let umax = u.amax();
    // Largest speed along u (rad/s of path length) within every joint's limit.
    let mut vmax = T::lit(f64::INFINITY);
    for i in 0..N {
        if u[i].abs() > T::lit(1e-12) {
            vmax = vmax.min(cfg.velocity_limit[i] / u[i].abs());
        }
    }
    let acc = cfg.escape.sampling.acceleration / umax;
    let v = qd.dot(&u).max(T::zero()).min(vmax);
    let dt = cfg.dt;
    let v_new = vmax.min(v + acc * dt).min((T::lit(2.0) * acc * len).sqrt());
    let ds = v_new * dt;
    if ds >= len {
        return (*sub, SVector::zeros(), true);
    }
    (q + u * ds, u * v_new, false)
}

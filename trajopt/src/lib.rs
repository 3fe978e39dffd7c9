//! `eapf-trajopt`: turns the planner's collision-free joint path into a
//! smooth, time-efficient trajectory that firmware can play back
//! ([`eapf_core::trajectory::Trajectory`]).
//!
//! # Problem
//!
//! Over clamped uniform quintic B-splines `q(t) = Σ_i P_i N_i(t / T_f)`:
//!
//! ```text
//! minimise   ∫₀^T_f ‖q⃛(t)‖² dt + λ·T_f  =  C(P)/T_f⁵ + λ·T_f,   C(P) = Σ_j P_jᵀ H P_j
//! subject to q(0) = start, q(T_f) = goal, q̇ = q̈ = 0 at both ends,
//!            the path constraint (below),
//!            |q̇_j(t)| ≤ v_j, |q̈_j(t)| ≤ a_j for every t      (exactly, see below),
//!            optionally lower_j ≤ q_j(t) ≤ upper_j for every t.
//! ```
//!
//! * Limits are enforced exactly everywhere: the derivatives of a B-spline are
//!   B-splines whose control points bound them (convex hull), and those control
//!   points are linear in `P` (velocity scaled by `1/T_f`, acceleration by
//!   `1/T_f²`), so the bounds are linear constraints.
//! * Path constraint ([`PathFollowing`]): the spline passes through the
//!   (resampled) waypoints, or stays within a per-joint box of half-width δ
//!   around each of them. A waypoint's parameter is its arc-length fraction `s`
//!   along the joint path mapped through the inverse minimum-jerk time law,
//!   `u = σ⁻¹(s)`, `σ(u) = 10u³ − 15u⁴ + 6u⁵`. *Interpretation:* with plain
//!   arc-length parameters the timing along the path would be forced to be
//!   uniform, which is far from minimum jerk; with σ⁻¹ a straight path gives
//!   back exactly the minimum-jerk quintic, whatever the number of waypoints.
//! * Search over `T_f`: for fixed `T_f` the problem is a QP (per joint: the
//!   joints decouple). When no velocity or acceleration bound is active, `C`
//!   does not depend on `T_f`, the spline is one equality-constrained linear
//!   solve, and `T* = (5C/λ)^{1/6}` is the exact optimum; this is the fast path.
//!   Otherwise a golden-section search over `T_f ∈ [T_lb, T_feasible]` solves
//!   one clarabel QP per joint and candidate `T_f` (`T_lb` is the time-optimal
//!   bang-bang time of each joint's range, a lower bound; infeasible durations
//!   count as +∞, which keeps the function unimodal).
//! * Collision re-check: the result is sampled along its whole length (spacing
//!   at most [`Options::check_resolution`] in joint space) through a
//!   [`PathChecker`]; if any sample's clearance is below the margin, the path
//!   is resampled with twice the waypoints (and, for a corridor, half the
//!   width) and solved again. Nothing colliding or limit-violating is returned:
//!   the result is an error instead.
//!
//! Units: rad, s, rad/s, rad/s², rad/s³; clearance in m.

#![forbid(unsafe_code)]
#![warn(missing_docs)]

mod path;
mod qp;
mod spline;

pub use eapf_core::Error;
pub use path::{min_jerk_law, min_jerk_law_inverse, min_jerk_law_inverse_from_end};

use eapf_core::gen3;
use eapf_core::trajectory::Trajectory;
use path::{distance, JointPath};
use qp::{Follow, Problem, QpResult};

/// Largest number of control points of a result (capacity of the returned
/// [`Trajectory`]).
pub const MAX_CONTROL_POINTS: usize = 256;

/// The optimised trajectory type (f64, `N` joints).
pub type OptimisedTrajectory<const N: usize> = Trajectory<f64, N, MAX_CONTROL_POINTS>;

/// Joint limits the trajectory must respect everywhere.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits<const N: usize> {
    /// |q̇_j| bound (rad/s), > 0.
    pub velocity: [f64; N],
    /// |q̈_j| bound (rad/s²), > 0.
    pub acceleration: [f64; N],
    /// Optional position bounds (rad), lower < upper (±∞ allowed).
    pub position: Option<([f64; N], [f64; N])>,
}

impl<const N: usize> Limits<N> {
    /// The same velocity and acceleration bound on every joint.
    pub fn uniform(velocity: f64, acceleration: f64) -> Self {
        Self {
            velocity: [velocity; N],
            acceleration: [acceleration; N],
            position: None,
        }
    }

    fn validate(&self) -> Result<(), Error> {
        for (v, a) in self.velocity.iter().zip(&self.acceleration) {
            if !v.is_finite() || !a.is_finite() {
                return Err(Error::NonFinite("velocity or acceleration limit"));
            }
            if *v <= 0.0 || *a <= 0.0 {
                return Err(Error::OutOfRange(
                    "velocity and acceleration limits must be positive",
                ));
            }
        }
        if let Some((lo, hi)) = &self.position {
            if lo.iter().chain(hi).any(|x| x.is_nan()) {
                return Err(Error::NonFinite("position limits"));
            }
            if lo.iter().zip(hi).any(|(l, h)| l >= h) {
                return Err(Error::OutOfRange(
                    "position limits: lower must be below upper",
                ));
            }
        }
        Ok(())
    }
}

impl Limits<{ gen3::DOF }> {
    /// The paper's limits: |q̇| ≤ 10 rad/s, |q̈| ≤ 50 rad/s² on every joint
    /// (`gen3::PAPER_VELOCITY_LIMIT`, `gen3::PAPER_ACCELERATION_LIMIT`).
    pub fn paper() -> Self {
        Self::uniform(gen3::PAPER_VELOCITY_LIMIT, gen3::PAPER_ACCELERATION_LIMIT)
    }

    /// The real Gen3: velocity limits from Kinova's URDF
    /// (`gen3::VELOCITY_LIMIT`: 1.3963 rad/s joints 1–4, 1.2218 rad/s joints
    /// 5–7) and its position limits (`gen3::POSITION_LIMIT`, continuous
    /// joints unbounded). Kinova publishes no acceleration limit in the URDF;
    /// this preset keeps the paper's 50 rad/s² (`gen3::PAPER_ACCELERATION_LIMIT`)
    /// because with the real velocity limits the motion is velocity-limited
    /// (a straight paper move needs 1.10 s at these speeds, where 50 rad/s²
    /// costs only v/a ≈ 0.03 s of ramp), so the choice hardly matters, and the
    /// torque limits are the controller's to respect.
    pub fn gen3() -> Self {
        let mut lo = [f64::NEG_INFINITY; gen3::DOF];
        let mut hi = [f64::INFINITY; gen3::DOF];
        for (j, lim) in gen3::POSITION_LIMIT.iter().enumerate() {
            if let Some(l) = lim {
                lo[j] = -l;
                hi[j] = *l;
            }
        }
        Self {
            velocity: gen3::VELOCITY_LIMIT,
            acceleration: [gen3::PAPER_ACCELERATION_LIMIT; gen3::DOF],
            position: Some((lo, hi)),
        }
    }
}

/// How closely the trajectory follows the planner's path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PathFollowing {
    /// Through every (resampled) waypoint, at the parameters described in
    /// the crate docs (equality constraints). Waypoints closer in parameter
    /// than one knot span are merged (dropped) first.
    Through,
    /// Within `|q_j(u_k) − w_kj| ≤ half_width` (rad) at every interior
    /// waypoint's parameter `u_k`; the ends are exact.
    Corridor {
        /// Half-width of the box (rad), > 0.
        half_width: f64,
    },
}

/// Optimiser settings. `Default` gives the documented defaults.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// Time weight λ (cost per second of duration, in the jerk integral's
    /// units rad²/s⁵·s), > 0. Default 100: on the paper's straight move
    /// (C = 3283.2) this gives T* = 2.34 s, the paper's regime (2.0–2.1 s).
    pub lambda: f64,
    /// Waypoints the path is first resampled to (equal arc length). Default 20.
    pub waypoints: usize,
    /// Most waypoints the repair may use. Default 100.
    pub max_waypoints: usize,
    /// The spline has `2·(waypoints − 1) + 6 + extra` control points; `None`
    /// means 16 (24 control points for a two-point path). Two knot spans per
    /// waypoint gap because the σ⁻¹ parameters crowd the middle of the path
    /// by up to σ'(½) = 1.875: with fewer spans than waypoints there, the
    /// interpolation conditions become nearly dependent (Schoenberg–Whitney)
    /// and the spline oscillates.
    pub extra_control_points: Option<usize>,
    /// Path constraint. Default [`PathFollowing::Through`].
    pub path: PathFollowing,
    /// Smallest acceptable clearance reported by the checker (m). Default 0.
    pub clearance_margin: f64,
    /// Largest joint-space distance (rad, Euclidean) between two collision
    /// check samples. Default 0.01 rad.
    pub check_resolution: f64,
    /// Repair rounds before giving up. Default 4.
    pub max_repairs: usize,
    /// Relative tolerance of the duration search. Default 1e-4.
    pub time_tolerance: f64,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            lambda: 100.0,
            waypoints: 20,
            max_waypoints: 100,
            extra_control_points: None,
            path: PathFollowing::Through,
            clearance_margin: 0.0,
            check_resolution: 0.01,
            max_repairs: 4,
            time_tolerance: 1e-4,
        }
    }
}

impl Options {
    fn validate(&self) -> Result<(), Error> {
        let reals = [
            self.lambda,
            self.clearance_margin,
            self.check_resolution,
            self.time_tolerance,
        ];
        if reals.iter().any(|x| !x.is_finite()) {
            return Err(Error::NonFinite("optimiser options"));
        }
        if self.lambda <= 0.0 {
            return Err(Error::OutOfRange("lambda must be positive"));
        }
        if self.waypoints < 2 || self.max_waypoints < self.waypoints {
            return Err(Error::OutOfRange(
                "waypoints: need 2 ≤ waypoints ≤ max_waypoints",
            ));
        }
        if self.check_resolution <= 0.0 {
            return Err(Error::OutOfRange("check_resolution must be positive"));
        }
        if !(self.time_tolerance > 0.0 && self.time_tolerance < 0.1) {
            return Err(Error::OutOfRange("time_tolerance must be in (0, 0.1)"));
        }
        if let PathFollowing::Corridor { half_width } = self.path {
            if !half_width.is_finite() || half_width <= 0.0 {
                return Err(Error::OutOfRange("corridor half-width must be positive"));
            }
        }
        Ok(())
    }

    fn control_points(&self, waypoints: usize) -> Result<usize, Error> {
        let extra = self.extra_control_points.unwrap_or(16);
        let n = 2 * (waypoints - 1) + 6 + extra;
        if n > MAX_CONTROL_POINTS {
            return Err(Error::CapacityExceeded(
                "control points (2·(waypoints − 1) + 6 + extra ≤ 256)",
            ));
        }
        Ok(n)
    }
}

/// Whole-arm clearance of a configuration (m; negative inside an obstacle).
/// Closures `FnMut(&[f64; N]) -> Result<f64, Error>` implement it for static
/// obstacles; [`TimedChecker`] for obstacles that move.
pub trait PathChecker<const N: usize> {
    /// Clearance at joint configuration `q` (rad).
    fn clearance(&mut self, q: &[f64; N]) -> Result<f64, Error>;
    /// Clearance at `q` when the trajectory is there at time `t` (s from its
    /// start). Default: [`PathChecker::clearance`] (static obstacles).
    fn clearance_at(&mut self, t: f64, q: &[f64; N]) -> Result<f64, Error> {
        let _ = t;
        self.clearance(q)
    }
    /// Whether the clearance depends on time (moving obstacles). The input
    /// path's waypoints are then not checked on their own (their timing is
    /// the planner's clock, which the optimiser does not keep); the executed
    /// trajectory is checked at its own times, as always.
    fn time_varying(&self) -> bool {
        false
    }
}

/// A checker of moving obstacles: `FnMut(t, q) -> clearance`, `t` in s from
/// the trajectory's start (the obstacles where they are at `t`).
pub struct TimedChecker<F>(pub F);

impl<const N: usize, F: FnMut(f64, &[f64; N]) -> Result<f64, Error>> PathChecker<N>
    for TimedChecker<F>
{
    fn clearance(&mut self, q: &[f64; N]) -> Result<f64, Error> {
        (self.0)(0.0, q)
    }
    fn clearance_at(&mut self, t: f64, q: &[f64; N]) -> Result<f64, Error> {
        (self.0)(t, q)
    }
    fn time_varying(&self) -> bool {
        true
    }
}

impl<const N: usize, F: FnMut(&[f64; N]) -> Result<f64, Error>> PathChecker<N> for F {
    fn clearance(&mut self, q: &[f64; N]) -> Result<f64, Error> {
        self(q)
    }
}

/// A checker for free space: every configuration has infinite clearance.
#[derive(Debug, Clone, Copy, Default)]
pub struct FreeSpace;

impl<const N: usize> PathChecker<N> for FreeSpace {
    fn clearance(&mut self, _q: &[f64; N]) -> Result<f64, Error> {
        Ok(f64::INFINITY)
    }
}

/// The optimised trajectory and its figures.
#[derive(Debug, Clone)]
pub struct Solution<const N: usize> {
    /// The trajectory, playable by `eapf_core` (convert to f32 for firmware).
    pub trajectory: OptimisedTrajectory<N>,
    /// Duration T_f (s).
    pub duration: f64,
    /// ∫‖q⃛‖² dt over the trajectory (rad²/s⁵), exact.
    pub jerk_integral: f64,
    /// Objective `jerk_integral + λ·T_f`.
    pub cost: f64,
    /// Per-joint max |q̇| over the dense samples (rad/s).
    pub peak_velocity: [f64; N],
    /// Per-joint max |q̈| over the dense samples (rad/s²).
    pub peak_acceleration: [f64; N],
    /// Per-joint bound on |q̇| everywhere (velocity control points), ≤ the limit.
    pub velocity_bound: [f64; N],
    /// Per-joint bound on |q̈| everywhere (acceleration control points), ≤ the limit.
    pub acceleration_bound: [f64; N],
    /// Smallest clearance over the check samples (m); `+∞` with [`FreeSpace`].
    pub min_clearance: f64,
    /// `true` when a velocity or acceleration bound shaped the result (QP
    /// search); `false` for the closed-form fast path.
    pub limits_active: bool,
    /// Waypoints used by the final solve.
    pub waypoints_used: usize,
    /// clarabel solves in total (all repair rounds).
    pub qp_solves: usize,
    /// Repair rounds that were needed.
    pub repairs: usize,
}

/// Optimises a trajectory along `path` (the planner's joint waypoints, first
/// = start, last = goal).
///
/// Errors: `OutOfRange`/`NonFinite` for bad input (fewer than two points, zero
/// length, bad limits or options), `Infeasible` when a waypoint is outside the
/// position limits or below the clearance margin, when no spline meets the
/// constraints, or when the repair rounds are exhausted, `CapacityExceeded`
/// when more than [`MAX_CONTROL_POINTS`] would be needed, checker errors as
/// returned by the checker.
pub fn optimise<const N: usize, C: PathChecker<N> + ?Sized>(
    path: &[[f64; N]],
    limits: &Limits<N>,
    options: &Options,
    checker: &mut C,
) -> Result<Solution<N>, Error> {
    limits.validate()?;
    options.validate()?;
    let jp = JointPath::new(path)?;
    if let Some((lo, hi)) = &limits.position {
        let inside = |p: &[f64; N]| {
            p.iter()
                .zip(lo.iter().zip(hi))
                .all(|(x, (l, h))| x >= l && x <= h)
        };
        if !jp.points.iter().all(inside) {
            return Err(Error::Infeasible(
                "a waypoint is outside the position limits",
            ));
        }
    }
    let static_points = if checker.time_varying() {
        &jp.points[..0]
    } else {
        &jp.points[..]
    };
    for p in static_points {
        let c = checker.clearance(p)?;
        if c.is_nan() {
            return Err(Error::NonFinite("checker clearance"));
        }
        if c < options.clearance_margin {
            return Err(Error::Infeasible(
                "the input path itself is below the clearance margin",
            ));
        }
    }
    let mut waypoints = options.waypoints.min(jp.len());
    let mut follow = match options.path {
        PathFollowing::Through => Follow::Through,
        PathFollowing::Corridor { half_width } => Follow::Corridor([half_width; N]),
    };
    let qlimits = qp::Limits {
        velocity: limits.velocity,
        acceleration: limits.acceleration,
        position: limits.position,
    };
    let mut qp_solves = 0;
    for repair in 0..=options.max_repairs {
        let resampled = jp.resample(waypoints);
        let n = options.control_points(resampled.len())?;
        let idx = spread(&jp, &resampled, n);
        let params: Vec<f64> = idx.iter().map(|&i| jp.parameter(i)).collect();
        let values: Vec<[f64; N]> = idx.iter().map(|&i| jp.points[i]).collect();
        let problem = Problem::new(n, &params, &values, follow, &qlimits)?;
        let (ps, t, active, solves) = solve_duration(&problem, limits, options)?;
        qp_solves += solves;
        let mut sol = finish(&problem, &ps, t, limits, options, checker)?;
        sol.limits_active = active;
        sol.waypoints_used = idx.len();
        sol.qp_solves = qp_solves;
        sol.repairs = repair;
        if sol.min_clearance >= options.clearance_margin {
            return Ok(sol);
        }
        // Repair: denser waypoints and a tighter corridor.
        let denser = (waypoints * 2).min(options.max_waypoints).min(jp.len());
        let tighter = match follow {
            Follow::Corridor(d) => Follow::Corridor(d.map(|x| 0.5 * x)),
            Follow::Through => Follow::Through,
        };
        if denser == waypoints && tighter == follow {
            break;
        }
        waypoints = denser;
        follow = tighter;
    }
    Err(Error::Infeasible(
        "the smoothed trajectory cuts into an obstacle and could not be repaired",
    ))
}

/// Smallest parameter gap between two interpolated waypoints, in knot spans.
/// Closer waypoints are merged: a quintic spline with uniform knots cannot
/// follow more than about one constraint per knot span, and crowded sites make
/// the interpolation conditions linearly dependent (Schoenberg–Whitney).
const MIN_GAP_SPANS: f64 = 1.0;

/// Drops interior waypoints whose parameter is within [`MIN_GAP_SPANS`] knot
/// spans of the previous kept one or of the goal.
fn spread<const N: usize>(jp: &JointPath<N>, idx: &[usize], n: usize) -> Vec<usize> {
    let gap = MIN_GAP_SPANS / (n - eapf_core::trajectory::DEGREE) as f64;
    let last = idx[idx.len() - 1];
    let u_end = jp.parameter(last);
    let mut out = vec![idx[0]];
    let mut u_prev = jp.parameter(idx[0]);
    for &i in &idx[1..idx.len() - 1] {
        let u = jp.parameter(i);
        if u - u_prev >= gap && u_end - u >= gap {
            out.push(i);
            u_prev = u;
        }
    }
    out.push(last);
    out
}

/// Bang-bang rest-to-rest time (s) over a distance `d` under `|v| ≤ v`, `|a| ≤ a`.
fn rest_to_rest_time(d: f64, v: f64, a: f64) -> f64 {
    if d <= v * v / a {
        2.0 * (d / a).sqrt()
    } else {
        d / v + v / a
    }
}

/// Result of the duration search: control points per joint, T_f, whether a
/// limit was active, QP solves.
type Searched = (Vec<Vec<f64>>, f64, bool, usize);

/// The duration search. Returns the control points per joint, T_f, whether a
/// limit was active, and the number of QP solves.
fn solve_duration<const N: usize>(
    problem: &Problem<N>,
    limits: &Limits<N>,
    options: &Options,
) -> Result<Searched, Error> {
    let lambda = options.lambda;
    let mut solves = 0;
    // The problem without velocity/acceleration limits (T_f → ∞ relaxation).
    let mut ps = problem.solve_equality()?;
    if !problem.satisfies_static(&ps) {
        let mut qp = problem.qp(false)?;
        let mut out = Vec::with_capacity(N);
        for j in 0..N {
            match qp.solve(j, 1.0)? {
                QpResult::Solved(p) => out.push(p),
                QpResult::Infeasible => {
                    return Err(Error::Infeasible(
                        "no spline meets the position limits / corridor",
                    ))
                }
            }
        }
        solves += qp.solves;
        ps = out;
    }
    let c0 = problem.jerk_constant(&ps);
    if c0 <= 0.0 || !c0.is_finite() {
        return Err(Error::NumericalFailure(
            "jerk constant of the relaxed problem",
        ));
    }
    let t_star = (5.0 * c0 / lambda).powf(1.0 / 6.0);
    let t_feas = problem.feasible_duration(&ps) / (1.0 - qp::LIMIT_TIGHTENING);
    if t_star >= t_feas {
        return Ok((ps, t_star, false, solves));
    }
    // Limits active: golden-section search over [t_lb, t_feas]. For T ≥ t_feas
    // the relaxed solution is feasible and the cost c0/T⁵ + λT increases
    // (t_star < t_feas), so the optimum is not above t_feas.
    let mut t_lb = 0.0f64;
    for j in 0..N {
        let (lo, hi) = problem_range(problem, j);
        t_lb = t_lb.max(rest_to_rest_time(
            hi - lo,
            limits.velocity[j],
            limits.acceleration[j],
        ));
    }
    let t_lb = t_lb.min(t_feas);
    let mut qp = problem.qp(true)?;
    // A joint whose relaxed solution already meets its limits at T keeps it:
    // it is the optimum of a relaxation and feasible, so its QP would return
    // it. Only the other joints need a QP at that T.
    let joint_feas: Vec<f64> = (0..N)
        .map(|j| problem.joint_feasible_duration(j, &ps[j]) / (1.0 - qp::LIMIT_TIGHTENING))
        .collect();
    let relaxed = ps.clone();
    let mut best = (c0 / t_feas.powi(5) + lambda * t_feas, t_feas, ps);
    let mut eval = |t: f64, best: &mut (f64, f64, Vec<Vec<f64>>)| -> Result<f64, Error> {
        let mut out = Vec::with_capacity(N);
        for j in 0..N {
            if t >= joint_feas[j] {
                out.push(relaxed[j].clone());
                continue;
            }
            match qp.solve(j, t)? {
                QpResult::Solved(p) => out.push(p),
                QpResult::Infeasible => return Ok(f64::INFINITY),
            }
        }
        let f = problem.jerk_constant(&out) / t.powi(5) + lambda * t;
        if f < best.0 {
            *best = (f, t, out);
        }
        Ok(f)
    };
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut a, mut b) = (t_lb, t_feas);
    let mut x1 = b - g * (b - a);
    let mut x2 = a + g * (b - a);
    let mut f1 = eval(x1, &mut best)?;
    let mut f2 = eval(x2, &mut best)?;
    while b - a > options.time_tolerance * b {
        // With +∞ on the infeasible side the function is quasi-convex; equal
        // infinite values mean both points are below the feasibility edge.
        if f1 < f2 || (f1 == f2 && f1.is_finite()) {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - g * (b - a);
            f1 = eval(x1, &mut best)?;
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + g * (b - a);
            f2 = eval(x2, &mut best)?;
        }
    }
    solves += qp.solves;
    let (_, t, ps) = best;
    Ok((ps, t, true, solves))
}

/// Range (min, max) of joint `j` over the waypoints.
fn problem_range<const N: usize>(problem: &Problem<N>, j: usize) -> (f64, f64) {
    problem.waypoint_range(j)
}

/// Builds the playable trajectory, stretches T_f by the tiny factor needed if
/// the exact hull check finds a limit exceeded by solver tolerance, samples it
/// densely for peaks and clearance.
fn finish<const N: usize, C: PathChecker<N> + ?Sized>(
    problem: &Problem<N>,
    ps: &[Vec<f64>],
    mut t: f64,
    limits: &Limits<N>,
    options: &Options,
    checker: &mut C,
) -> Result<Solution<N>, Error> {
    let n = problem.space.n;
    let mut pts = vec![[0.0; N]; n];
    for (j, p) in ps.iter().enumerate() {
        for (i, x) in p.iter().enumerate() {
            pts[i][j] = *x;
        }
    }
    // Position limits: clamp solver round-off (the QP keeps a 1e-9 rad margin).
    if let Some((lo, hi)) = &limits.position {
        for p in pts.iter_mut() {
            for j in 0..N {
                p[j] = p[j].clamp(lo[j], hi[j]);
            }
        }
    }
    let mut traj = OptimisedTrajectory::<N>::new(t, &pts)?;
    for _ in 0..3 {
        let vb = traj.derivative_bound(1)?;
        let ab = traj.derivative_bound(2)?;
        let mut ratio = 1.0f64;
        for j in 0..N {
            ratio = ratio
                .max(vb[j] / limits.velocity[j])
                .max((ab[j] / limits.acceleration[j]).sqrt());
        }
        if ratio <= 1.0 {
            break;
        }
        t *= ratio * (1.0 + 1e-12);
        traj = OptimisedTrajectory::<N>::new(t, &pts)?;
    }
    let velocity_bound = traj.derivative_bound(1)?;
    let acceleration_bound = traj.derivative_bound(2)?;
    for j in 0..N {
        if velocity_bound[j] > limits.velocity[j] || acceleration_bound[j] > limits.acceleration[j]
        {
            return Err(Error::NumericalFailure("limit verification"));
        }
    }
    let c = problem.jerk_constant(ps);
    let jerk_integral = c / t.powi(5);
    // Dense samples: spacing in joint space at most the resolution (the
    // control polygon is at least as long as the curve).
    let polygon: f64 = pts.windows(2).map(|w| distance(&w[0], &w[1])).sum();
    let samples = ((polygon / options.check_resolution).ceil() as usize).clamp(2000, 1_000_000);
    let mut peak_velocity = [0.0f64; N];
    let mut peak_acceleration = [0.0f64; N];
    let mut min_clearance = f64::INFINITY;
    for k in 0..=samples {
        let tk = t * k as f64 / samples as f64;
        let s = traj.evaluate(tk)?;
        for j in 0..N {
            peak_velocity[j] = peak_velocity[j].max(s.qd[j].abs());
            peak_acceleration[j] = peak_acceleration[j].max(s.qdd[j].abs());
        }
        let q: [f64; N] = s.q.into();
        let c = checker.clearance_at(tk, &q)?;
        if c.is_nan() {
            return Err(Error::NonFinite("checker clearance"));
        }
        min_clearance = min_clearance.min(c);
        if min_clearance < options.clearance_margin {
            break;
        }
    }
    Ok(Solution {
        trajectory: traj,
        duration: t,
        jerk_integral,
        cost: jerk_integral + options.lambda * t,
        peak_velocity,
        peak_acceleration,
        velocity_bound,
        acceleration_bound,
        min_clearance,
        limits_active: false,
        waypoints_used: 0,
        qp_solves: 0,
        repairs: 0,
    })
}

/// The README's example, compiled and run as a doctest (`cargo test --doc`).
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctest;

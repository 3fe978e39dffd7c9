//! Certified motion: how far the arm may move along a straight joint-space
//! step before a capsule comes closer than a margin to an obstacle or to a
//! capsule it is checked against (self-collision).
//!
//! **Bound.** Along `q(s) = q + s Δq`, `s ∈ [0, 1]`, a point fixed on link `l`
//! moves at speed `|dp/ds| ≤ Σ_{j ≤ l} |Δq_j| ρ_j` where `ρ_j` bounds its
//! distance from joint `j`'s axis. Joint `j`'s axis passes through the origin
//! of DH frame `j`, so for any configuration `ρ_j ≤ Σ_{k=j+1}^{l} |o_k| + |p_l|`
//! (`o_k` the origin of frame `k` in frame `k−1`, `p_l` the point in frame
//! `l`); over a capsule's axis the largest `|p_l|` is at an end. So capsule
//! `c`'s axis moves by at most `s · D_c(Δq)`, `D_c = Σ_j |Δq_j| L_{j,c}`
//! ([`SweepBounds`]). A signed distance is 1-Lipschitz, so a capsule–obstacle
//! clearance changes by at most `D_c` per unit `s`, a capsule–capsule one by
//! at most `D_a + D_b`.
//!
//! **Conservative advancement** (Mirtich, *Impulse-based dynamic simulation of
//! rigid body systems*, 1996; FCL's `conservativeAdvancement`): from the
//! clearances at `s`, no pair can reach the margin before
//! `s + min_pairs (clearance − margin)/rate`; advance there, recompute, repeat
//! until `s = 1` or a pair is within [`CONTACT_TOLERANCE`] of the margin (the
//! step is then *blocked*: the arm stops at the margin, never inside it).
//! Every position on the way is certified, not only the end.

use crate::collision::{ArmCapsules, CollisionData, Contact};
use crate::error::Error;
use crate::geometry::Obstacle;
use crate::kinematics::ArmData;
use crate::model::ArmModel;
use crate::scalar::Real;
use nalgebra::SVector;

/// Distance to the margin below which an advancing pair counts as in
/// contact, m (0.1 mm).
pub const CONTACT_TOLERANCE: f64 = 1e-4;

/// Most clearance evaluations one [`advance`] call makes.
pub const MAX_ADVANCE_ITERATIONS: u32 = 24;

/// Per capsule and joint, a bound on the distance of the capsule's axis from
/// the joint's axis in any configuration (m): the lever arms of
/// [`SweepBounds::motion`]. Constant; build once per model and arm geometry.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepBounds<T: Real, const N: usize, const C: usize> {
    lever: heapless::Vec<[T; N], C>,
}

impl<T: Real, const N: usize, const C: usize> SweepBounds<T, N, C> {
    /// The bounds of `capsules` on `model` (see the module docs).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for a capsule attached to a link `≥ N`.
    pub fn new(model: &ArmModel<T, N>, capsules: &ArmCapsules<T, C>) -> Result<Self, Error> {
        capsules.check_model(model)?;
        let mut lever = heapless::Vec::new();
        for c in capsules.capsules() {
            let mut l = [T::zero(); N];
            if let Some(link) = c.attachment().link() {
                let mut reach = c.a().norm().max(c.b().norm());
                // Joint `link` first (the capsule's own frame origin), then
                // each joint closer to the base adds one frame offset.
                for (lj, o) in l
                    .iter_mut()
                    .zip(&model.origin_in_parent)
                    .take(link + 1)
                    .rev()
                {
                    *lj = reach;
                    reach += o.norm();
                }
            }
            // Same capacity C on both sides.
            if lever.push(l).is_err() {
                return Err(Error::CapacityExceeded("sweep bounds"));
            }
        }
        Ok(Self { lever })
    }

    /// Largest displacement of any axis point of capsule `capsule` along the
    /// joint-space step `dq` (rad), m; 0 for an unknown index.
    pub fn motion(&self, capsule: usize, dq: &SVector<T, N>) -> T {
        self.lever.get(capsule).map_or(T::zero(), |l| {
            l.iter()
                .zip(dq.iter())
                .fold(T::zero(), |acc, (r, d)| acc + *r * d.abs())
        })
    }

    /// The largest [`SweepBounds::motion`] over every capsule, m.
    pub fn max_motion(&self, dq: &SVector<T, N>) -> T {
        (0..self.lever.len()).fold(T::zero(), |m, c| m.max(self.motion(c, dq)))
    }
}

/// The smallest clearance of a configuration over every checked pair
/// (capsule–obstacle pairs not exempt, and the self-collision pairs), m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NearestContact<T: Real> {
    /// The clearance, m (`+inf` with nothing to check).
    pub clearance: T,
    /// Which pair (`None` with nothing to check).
    pub contact: Option<Contact>,
}

/// How far a step may go: see [`advance`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Advance<T: Real> {
    /// The certified step fraction `s ∈ [0, 1]`: every configuration
    /// `q + σ Δq`, `σ ≤ s`, keeps the margin (or, for a start already inside
    /// it, does not get closer; see [`advance`]).
    pub fraction: T,
    /// The step stopped short because a pair reached the margin.
    pub blocked: bool,
    /// The nearest pair at `q + s Δq`.
    pub nearest: NearestContact<T>,
    /// Clearance evaluations made.
    pub evaluations: u32,
}

/// The nearest checked pair of the configuration last placed in `cdata`.
///
/// # Errors
/// As [`CollisionData::for_each_pair`] and [`CollisionData::for_each_self_pair`].
pub fn nearest_contact<T: Real, const C: usize>(
    capsules: &ArmCapsules<T, C>,
    cdata: &CollisionData<T, C>,
    obstacles: &[Obstacle<T>],
) -> Result<NearestContact<T>, Error> {
    let mut best = NearestContact {
        clearance: T::lit(f64::INFINITY),
        contact: None,
    };
    cdata.for_each_pair(obstacles, |p| {
        if p.clearance < best.clearance {
            best = NearestContact {
                clearance: p.clearance,
                contact: Some(Contact::Obstacle {
                    capsule: p.capsule,
                    obstacle: p.obstacle,
                }),
            };
        }
    })?;
    cdata.for_each_self_pair(capsules, |p| {
        if p.clearance < best.clearance {
            best = NearestContact {
                clearance: p.clearance,
                contact: Some(Contact::SelfPair {
                    first: p.first,
                    second: p.second,
                }),
            };
        }
    })?;
    Ok(best)
}

/// The largest safe advance from the clearances of the configuration in
/// `cdata`, as a step fraction, with the smallest `clearance − margin` gap.
fn safe_advance<T: Real, const N: usize, const C: usize>(
    bounds: &SweepBounds<T, N, C>,
    capsules: &ArmCapsules<T, C>,
    cdata: &CollisionData<T, C>,
    obstacles: &[Obstacle<T>],
    dq: &SVector<T, N>,
    margin: T,
) -> Result<(T, T), Error> {
    let mut adv = T::lit(f64::INFINITY);
    let mut gap_min = T::lit(f64::INFINITY);
    let mut rate = [T::zero(); C];
    for (c, r) in rate.iter_mut().enumerate().take(capsules.capsules().len()) {
        *r = bounds.motion(c, dq);
    }
    let mut consider = |gap: T, r: T| {
        gap_min = gap_min.min(gap);
        if r > T::zero() {
            adv = adv.min(gap.max(T::zero()) / r);
        }
    };
    cdata.for_each_pair(obstacles, |p| {
        consider(
            p.clearance - margin,
            rate.get(p.capsule).copied().unwrap_or(T::zero()),
        );
    })?;
    cdata.for_each_self_pair(capsules, |p| {
        let r = rate.get(p.first).copied().unwrap_or(T::zero())
            + rate.get(p.second).copied().unwrap_or(T::zero());
        consider(p.clearance - margin, r);
    })?;
    Ok((adv, gap_min))
}

/// How far the arm may move from `q` (rad) along `dq` (rad) keeping every
/// checked pair at least `margin` (m) apart: conservative advancement (module
/// docs). Places the capsules in `cdata` (and kinematics in `data`) for the
/// configurations it visits; on return they hold `q + fraction · dq`.
///
/// When `q` itself is already closer than `margin` (an obstacle moved into
/// the margin), the step is allowed whole if its end is no closer than `q`
/// (moving away), else not at all; `blocked` is then `true` unless allowed.
///
/// # Errors
/// [`Error::NonFinite`] for non-finite `q`, `dq` or `margin`; the geometry
/// errors of [`CollisionData::update`] and the pair queries.
#[allow(clippy::too_many_arguments)]
pub fn advance<T: Real, const N: usize, const C: usize>(
    bounds: &SweepBounds<T, N, C>,
    capsules: &ArmCapsules<T, C>,
    model: &ArmModel<T, N>,
    data: &mut ArmData<T, N>,
    cdata: &mut CollisionData<T, C>,
    obstacles: &[Obstacle<T>],
    q: &SVector<T, N>,
    dq: &SVector<T, N>,
    margin: T,
) -> Result<Advance<T>, Error> {
    if !dq.iter().all(|x| x.finite()) {
        return Err(Error::NonFinite("joint step"));
    }
    if !margin.finite() {
        return Err(Error::NonFinite("collision margin"));
    }
    let tol = T::lit(CONTACT_TOLERANCE);
    cdata.update(capsules, model, data, q)?;
    let start = nearest_contact(capsules, cdata, obstacles)?;
    let mut evaluations = 1;
    if start.clearance < margin {
        // Inside the margin already: allowed only if it does not get closer.
        let end_q = q + dq;
        cdata.update(capsules, model, data, &end_q)?;
        let end = nearest_contact(capsules, cdata, obstacles)?;
        if end.clearance >= start.clearance {
            return Ok(Advance {
                fraction: T::one(),
                blocked: false,
                nearest: end,
                evaluations: 2,
            });
        }
        cdata.update(capsules, model, data, q)?;
        return Ok(Advance {
            fraction: T::zero(),
            blocked: true,
            nearest: start,
            evaluations: 3,
        });
    }
    let mut s = T::zero();
    let mut nearest = start;
    loop {
        let (adv, gap) = safe_advance(bounds, capsules, cdata, obstacles, dq, margin)?;
        if s + adv >= T::one() {
            cdata.update(capsules, model, data, &(q + dq))?;
            nearest = nearest_contact(capsules, cdata, obstacles)?;
            evaluations += 1;
            return Ok(Advance {
                fraction: T::one(),
                blocked: false,
                nearest,
                evaluations,
            });
        }
        if gap <= tol || evaluations >= MAX_ADVANCE_ITERATIONS {
            return Ok(Advance {
                fraction: s,
                blocked: gap <= tol,
                nearest,
                evaluations,
            });
        }
        s += adv;
        cdata.update(capsules, model, data, &(q + dq * s))?;
        nearest = nearest_contact(capsules, cdata, obstacles)?;
        evaluations += 1;
    }
}

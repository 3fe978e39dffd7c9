//! Where on a segment the signed distance to a finite cylinder or a box is
//! smallest, by exact piecewise minimisation (no search over the segment).
//!
//! Along a segment `p(t) = a + t d`, `t ∈ [0, 1]`, the signed distance of a
//! convex solid is a convex function of `t`. Its pieces are simple in the
//! solid's own frame:
//!
//! - **Box** (half extents `h`, local coordinates `x(t)`): outside, the squared
//!   distance `Σ_i (|x_i(t)| − h_i)₊²` is a quadratic between the ≤ 6 parameters
//!   where some `|x_i(t)| = h_i`; each piece is minimised in closed form.
//!   Inside, the signed distance `max_i (|x_i(t)| − h_i)` is the upper envelope
//!   of six lines, minimised at a crossing of a rising and a falling line or at
//!   an end of the inside interval.
//! - **Cylinder** (radius `R`, half height `h`, axial coordinate `z(t)`, radial
//!   distance `ρ(t)`, `ρ²` quadratic in `t`): the parameters where `|z| = h` or
//!   `ρ = R` split `[0, 1]` into ≤ 5 intervals, each of one kind. Side
//!   (`ρ − R`): the minimiser of `ρ²`, closed form. Cap (`|z| − h`, linear):
//!   an end. Inside (`max(ρ − R, |z| − h)`): the minimiser of either piece or a
//!   crossing `ρ − R = |z| − h` (a quadratic). Rim (distance to the rim
//!   circle): its stationarity condition is a quartic, solved by Newton's
//!   method safeguarded by bisection on the interval, where the squared rim
//!   distance is convex; it stops when the step is below 4 ulp of `t`.
//!
//! Every candidate is evaluated with the exact signed distance of its piece and
//! the smallest wins; the caller then runs the exact point query there. The
//! returned parameter is therefore a true minimiser up to rounding (and the
//! Newton stopping rule on the rim): the error bound is proven against a brute
//! force reference in `core/tests/geometry_closed_forms.rs`.

#![allow(clippy::needless_range_loop)] // index loops read like the formulas

use crate::scalar::Real;
use nalgebra::{Matrix3, Vector3};

#[inline]
fn clamp01<T: Real>(x: T) -> T {
    if x < T::zero() {
        T::zero()
    } else if x > T::one() {
        T::one()
    } else {
        x
    }
}

#[inline]
fn clamp<T: Real>(x: T, lo: T, hi: T) -> T {
    if x < lo {
        lo
    } else if x > hi {
        hi
    } else {
        x
    }
}

/// Running minimum over candidate parameters.
struct Best<T> {
    t: T,
    value: T,
}

impl<T: Real> Best<T> {
    fn new() -> Self {
        Self {
            t: T::zero(),
            value: T::max_value().unwrap_or_else(T::one),
        }
    }
    #[inline]
    fn offer(&mut self, t: T, value: T) {
        if value < self.value {
            self.t = t;
            self.value = value;
        }
    }
}

/// Sorted breakpoints in (0, 1): at most six, kept without any indexing that
/// could panic (the firmware's no-panic link checks every entry point).
struct Breaks<T> {
    t: [T; 6],
    n: usize,
}

impl<T: Real> Breaks<T> {
    fn new() -> Self {
        Self {
            t: [T::zero(); 6],
            n: 0,
        }
    }
    /// Adds `t` when it lies strictly inside (0, 1), keeping the order.
    #[inline]
    fn add(&mut self, t: T) {
        if !(t > T::zero() && t < T::one()) {
            return;
        }
        let Some(slot) = self.t.get_mut(self.n) else {
            return;
        };
        *slot = t;
        // Bubble it down to its place.
        let mut i = self.n;
        while i > 0 {
            match self.t.get_mut(i - 1..=i) {
                Some([x, y]) if *x > *y => core::mem::swap(x, y),
                _ => break,
            }
            i -= 1;
        }
        self.n += 1;
    }
    /// The pieces `(lo, hi)` of `[0, 1]` between consecutive breakpoints.
    fn pieces(&self) -> impl Iterator<Item = (T, T)> + '_ {
        let ends = self
            .t
            .iter()
            .take(self.n)
            .copied()
            .chain(core::iter::once(T::one()));
        let starts = core::iter::once(T::zero()).chain(self.t.iter().take(self.n).copied());
        starts.zip(ends)
    }
}

// ---------------------------------------------------------------- box

/// Parameter `t ∈ [0, 1]` minimising the signed distance from `a + t d` to the
/// box centred at `centre` with axes `rot` (columns) and half extents `h`.
/// `d` must not be (near) zero: the caller handles a point.
pub(crate) fn segment_box_parameter<T: Real>(
    centre: &Vector3<T>,
    rot: &Matrix3<T>,
    h: &Vector3<T>,
    a: &Vector3<T>,
    d: &Vector3<T>,
) -> T {
    let x0 = rot.tr_mul(&(a - centre));
    let x1 = rot.tr_mul(d);
    let (zero, one) = (T::zero(), T::one());
    // Slab clipping: the parameters where the segment is inside the box.
    let (mut t_in, mut t_out) = (zero, one);
    for i in 0..3 {
        if x1[i] == zero {
            if x0[i].abs() > h[i] {
                t_in = one;
                t_out = zero;
            }
        } else {
            let r0 = (-h[i] - x0[i]) / x1[i];
            let r1 = (h[i] - x0[i]) / x1[i];
            let (lo, hi) = if r0 < r1 { (r0, r1) } else { (r1, r0) };
            if lo > t_in {
                t_in = lo;
            }
            if hi < t_out {
                t_out = hi;
            }
        }
    }
    if t_in <= t_out {
        box_inside_minimum(&x0, &x1, h, t_in, t_out)
    } else {
        box_outside_minimum(&x0, &x1, h)
    }
}

/// Minimises `max_i (|x0_i + t x1_i| − h_i)` over `[t_in, t_out]`: the upper
/// envelope of six lines is minimal at an end or where a rising line crosses
/// a falling one.
fn box_inside_minimum<T: Real>(
    x0: &Vector3<T>,
    x1: &Vector3<T>,
    h: &Vector3<T>,
    t_in: T,
    t_out: T,
) -> T {
    let envelope = |t: T| {
        let mut m = (x0[0] + x1[0] * t).abs() - h[0];
        for i in 1..3 {
            let g = (x0[i] + x1[i] * t).abs() - h[i];
            if g > m {
                m = g;
            }
        }
        m
    };
    let mut best = Best::new();
    best.offer(t_in, envelope(t_in));
    best.offer(t_out, envelope(t_out));
    // Line k = (i, s): s·(x0_i + t x1_i) − h_i, slope s·x1_i.
    let line = |k: usize| {
        let (i, s) = (k >> 1, if k & 1 == 0 { T::one() } else { -T::one() });
        (s * x1[i], s * x0[i] - h[i])
    };
    for k in 0..6 {
        let (mk, ck) = line(k);
        if mk <= T::zero() {
            continue;
        }
        for l in 0..6 {
            let (ml, cl) = line(l);
            if ml < T::zero() {
                // Rising line k meets falling line l.
                let t = clamp((cl - ck) / (mk - ml), t_in, t_out);
                best.offer(t, envelope(t));
            }
        }
    }
    best.t
}

/// Minimises `Σ_i (|x0_i + t x1_i| − h_i)₊²` over `[0, 1]` (the segment is
/// outside the box): exact on each piece between the parameters where a
/// coordinate reaches a face plane.
fn box_outside_minimum<T: Real>(x0: &Vector3<T>, x1: &Vector3<T>, h: &Vector3<T>) -> T {
    let mut breaks = Breaks::new();
    for i in 0..3 {
        if x1[i] != T::zero() {
            breaks.add((h[i] - x0[i]) / x1[i]);
            breaks.add((-h[i] - x0[i]) / x1[i]);
        }
    }
    let dist2 = |t: T| {
        let mut s = T::zero();
        for i in 0..3 {
            let g = (x0[i] + x1[i] * t).abs() - h[i];
            if g > T::zero() {
                s += g * g;
            }
        }
        s
    };
    let mut best = Best::new();
    let half = T::lit(0.5);
    for (lo, hi) in breaks.pieces() {
        // On (lo, hi) every coordinate stays on one side of its face planes:
        // the squared distance is α t² + 2β t + γ over the coordinates outside.
        let mid = (lo + hi) * half;
        let (mut alpha, mut beta) = (T::zero(), T::zero());
        for i in 0..3 {
            let x = x0[i] + x1[i] * mid;
            let face = if x > h[i] {
                h[i]
            } else if x < -h[i] {
                -h[i]
            } else {
                continue;
            };
            alpha += x1[i] * x1[i];
            beta += x1[i] * (x0[i] - face);
        }
        let t = if alpha > T::zero() {
            clamp(-beta / alpha, lo, hi)
        } else {
            lo
        };
        best.offer(t, dist2(t));
        best.offer(hi, dist2(hi));
    }
    best.offer(T::zero(), dist2(T::zero()));
    best.t
}

// ---------------------------------------------------------------- cylinder

/// The segment in a cylinder's frame: axial coordinate `z0 + t z1`, radial
/// offset `w0 + t w1` (perpendicular to the axis), its squared length
/// `A t² + 2 B t + C`.
struct CylinderSegment<T: Real> {
    z0: T,
    z1: T,
    w0: Vector3<T>,
    w1: Vector3<T>,
    a: T,
    b: T,
    c: T,
    radius: T,
    half_height: T,
}

impl<T: Real> CylinderSegment<T> {
    #[inline]
    fn z(&self, t: T) -> T {
        self.z0 + self.z1 * t
    }
    /// Squared radial distance at `t`, from the offset vector (no cancellation
    /// of the expanded quadratic when the segment passes near the axis).
    #[inline]
    fn rho2(&self, t: T) -> T {
        (self.w0 + self.w1 * t).norm_squared()
    }
    /// The exact signed distance at `t` (every region).
    fn signed_distance(&self, t: T) -> T {
        let dr = self.rho2(t).sqrt() - self.radius;
        let dz = self.z(t).abs() - self.half_height;
        if dr > T::zero() && dz > T::zero() {
            (dr * dr + dz * dz).sqrt()
        } else if dr > dz {
            dr
        } else {
            dz
        }
    }
    /// Real roots of `p t² + 2 q t + r = 0` (sorted), as many as exist.
    fn quadratic_roots(p: T, q: T, r: T) -> Option<(T, T)> {
        if p.abs() <= T::default_epsilon() * (q.abs() + r.abs()) {
            // Linear (or degenerate): one root −r / 2q.
            if q == T::zero() {
                return None;
            }
            let t = -r / (q + q);
            return Some((t, t));
        }
        let disc = q * q - p * r;
        if disc < T::zero() {
            return None;
        }
        // Numerically stable pair: s = −(q + sign(q)√disc), roots s/p and r/s.
        let sq = disc.sqrt();
        let s = if q < T::zero() { sq - q } else { -q - sq };
        let t1 = s / p;
        let t2 = if s != T::zero() { r / s } else { t1 };
        Some(if t1 < t2 { (t1, t2) } else { (t2, t1) })
    }

    /// Minimiser of the distance to the rim circle at height `cap` on
    /// `[lo, hi]`, where it is convex (outside the solid, beyond that cap
    /// plane, outside the infinite cylinder).
    fn rim_minimum(&self, cap: T, lo: T, hi: T) -> T {
        // g(t) = (ρ − R)² + (z − cap)²; g'/2 = (1 − R/ρ)(A t + B) + z1 (z − cap),
        // g''/2 = (1 − R/ρ) A + R (A t + B)²/ρ³ + z1².
        let deriv = |t: T| {
            let rho = self.rho2(t).sqrt();
            let k = self.a * t + self.b;
            let f = T::one() - self.radius / rho;
            let g1 = f * k + self.z1 * (self.z(t) - cap);
            let g2 = f * self.a + self.radius * k * k / (rho * rho * rho) + self.z1 * self.z1;
            (g1, g2)
        };
        let (d_lo, _) = deriv(lo);
        if d_lo >= T::zero() || !d_lo.finite() {
            return lo;
        }
        let (d_hi, _) = deriv(hi);
        if d_hi <= T::zero() || !d_hi.finite() {
            return hi;
        }
        let (mut lo, mut hi) = (lo, hi);
        let half = T::lit(0.5);
        let mut t = (lo + hi) * half;
        let tol = T::default_epsilon() * T::lit(4.0);
        for _ in 0..60 {
            let (g1, g2) = deriv(t);
            if g1 < T::zero() {
                lo = t;
            } else if g1 > T::zero() {
                hi = t;
            } else {
                return t;
            }
            let newton = t - g1 / g2;
            let next = if g2 > T::zero() && newton > lo && newton < hi {
                newton
            } else {
                (lo + hi) * half
            };
            let step = (next - t).abs();
            t = next;
            if step <= tol * (T::one() + t.abs()) || hi - lo <= tol {
                break;
            }
        }
        t
    }
}

/// Parameter `t ∈ [0, 1]` minimising the signed distance from `a + t d` to the
/// cylinder about `centre` along the unit `axis`, of `radius` and
/// `half_height`. `d` must not be (near) zero: the caller handles a point.
pub(crate) fn segment_cylinder_parameter<T: Real>(
    centre: &Vector3<T>,
    axis: &Vector3<T>,
    radius: T,
    half_height: T,
    a: &Vector3<T>,
    d: &Vector3<T>,
) -> T {
    let v0 = a - centre;
    let z0 = v0.dot(axis);
    let z1 = d.dot(axis);
    let w0 = v0 - axis * z0;
    let w1 = d - axis * z1;
    let s = CylinderSegment {
        z0,
        z1,
        w0,
        w1,
        a: w1.norm_squared(),
        b: w0.dot(&w1),
        c: w0.norm_squared(),
        radius,
        half_height,
    };
    let (zero, one, half) = (T::zero(), T::one(), T::lit(0.5));
    // Breakpoints: the cap planes z = ±h and the infinite cylinder ρ = R.
    let mut breaks = Breaks::new();
    if z1 != zero {
        breaks.add((half_height - z0) / z1);
        breaks.add((-half_height - z0) / z1);
    }
    if let Some((r1, r2)) = CylinderSegment::quadratic_roots(s.a, s.b, s.c - radius * radius) {
        breaks.add(r1);
        if r2 != r1 {
            breaks.add(r2);
        }
    }
    // Unconstrained minimisers of ρ² and of |z|.
    let t_rho = if s.a > zero { -s.b / s.a } else { zero };
    let t_axis = if z1 != zero { -z0 / z1 } else { zero };
    let mut best = Best::new();
    for (lo, hi) in breaks.pieces() {
        best.offer(lo, s.signed_distance(lo));
        best.offer(hi, s.signed_distance(hi));
        // The kind of the piece, from its midpoint.
        let mid = (lo + hi) * half;
        let outside_radially = s.rho2(mid) > radius * radius;
        let zm = s.z(mid);
        let beyond_cap = zm.abs() > half_height;
        match (outside_radially, beyond_cap) {
            (true, false) => {
                // Side: ρ − R, minimal where ρ² is.
                let t = clamp(t_rho, lo, hi);
                best.offer(t, s.signed_distance(t));
            }
            (false, true) => {} // cap: linear in t, minimal at an end
            (true, true) => {
                let cap = if zm > zero { half_height } else { -half_height };
                let t = s.rim_minimum(cap, lo, hi);
                best.offer(t, s.signed_distance(t));
            }
            (false, false) => {
                // Inside: max(ρ − R, |z| − h): either piece's minimiser or a
                // crossing ρ = ±z − h + R (squared: a quadratic in t).
                for t in [t_rho, t_axis] {
                    let t = clamp(t, lo, hi);
                    best.offer(t, s.signed_distance(t));
                }
                for sign in [one, -one] {
                    // ρ² = (sign·z − h + R)², sign·z = sign·z0 + sign·z1 t.
                    let l0 = sign * z0 - half_height + radius;
                    let l1 = sign * z1;
                    let roots = CylinderSegment::quadratic_roots(
                        s.a - l1 * l1,
                        s.b - l1 * l0,
                        s.c - l0 * l0,
                    );
                    if let Some((r1, r2)) = roots {
                        for t in [r1, r2] {
                            // One Newton step on ρ(t) − (l0 + l1 t) with the
                            // accurate ρ: the expanded coefficients cancel.
                            let t = clamp(t, lo, hi);
                            let w = s.w0 + s.w1 * t;
                            let rho = w.norm();
                            let slope = w.dot(&s.w1) / rho - l1;
                            let t = if rho > zero && slope != zero {
                                clamp(t - (rho - l0 - l1 * t) / slope, lo, hi)
                            } else {
                                t
                            };
                            best.offer(t, s.signed_distance(t));
                        }
                    }
                }
            }
        }
    }
    clamp01(best.t)
}

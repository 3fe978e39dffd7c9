//! Error bound of the core's sine/cosine (`eapf_core::trig`), proven against an
//! independent reference: a double-double evaluation (range reduction with π/2
//! to 160 bits, Taylor series, about 100 bits correct), cross-checked against
//! `libm` in `f64`. Swept densely over the joint-angle range, at every switch
//! of the reduction quadrant, next to every multiple of π/2 that the fast
//! reduction handles (where the reduced argument cancels), at the limits of the
//! fast path, and for tiny, signed-zero and non-finite input.

#![allow(clippy::excessive_precision)] // π/2 parts written with all their digits

use eapf_core::trig::{
    sin_cos_f32, sin_cos_f64, F32_MAX_ERROR_ULPS, F32_REDUCTION_LIMIT, F64_MAX_ERROR_ULPS,
    F64_REDUCTION_LIMIT,
};
use eapf_core::Real;

// ------------------------------------------------------------ double-double

#[derive(Clone, Copy, Debug)]
struct Dd(f64, f64);

fn two_sum(a: f64, b: f64) -> Dd {
    let s = a + b;
    let bb = s - a;
    Dd(s, (a - (s - bb)) + (b - bb))
}
fn two_prod(a: f64, b: f64) -> Dd {
    let p = a * b;
    Dd(p, a.mul_add(b, -p))
}
fn add(a: Dd, b: Dd) -> Dd {
    let s = two_sum(a.0, b.0);
    let t = two_sum(a.1, b.1);
    let s = two_sum(s.0, s.1 + t.0);
    two_sum(s.0, s.1 + t.1)
}
fn neg(a: Dd) -> Dd {
    Dd(-a.0, -a.1)
}
fn mul(a: Dd, b: Dd) -> Dd {
    let p = two_prod(a.0, b.0);
    two_sum(p.0, p.1 + (a.0 * b.1 + a.1 * b.0))
}
fn div_f64(a: Dd, b: f64) -> Dd {
    let q1 = a.0 / b;
    let r = add(a, neg(two_prod(q1, b)));
    let q2 = r.0 / b;
    two_sum(q1, q2)
}

/// π/2 as five doubles summing to 160+ bits (fdlibm's 33-bit split plus the
/// rest; checked against 110 digits of π when written).
const PIO2: [f64; 5] = [
    1.570_796_326_734_125_614_17,
    6.077_100_506_303_965_976_6e-11,
    2.022_266_248_711_166_455_8e-21,
    8.478_427_660_368_899_569_97e-32,
    7.398_504_768_267_704e-49,
];

/// Reference `(sin x, cos x)` for a finite `x`, |x| ≤ 2e6, to ~1e-30
/// relative, as unevaluated sums `hi + lo`.
fn reference_dd(x: f64) -> (Dd, Dd) {
    let n = (x * std::f64::consts::FRAC_2_PI).round();
    let mut r = Dd(x, 0.0);
    for p in PIO2 {
        r = add(r, neg(two_prod(n, p)));
    }
    // Taylor series of sin and cos of r (|r| ≤ 0.8): 30 terms is far below 1e-40.
    let r2 = mul(r, r);
    let (mut s, mut term_s) = (r, r);
    let (mut c, mut term_c) = (Dd(1.0, 0.0), Dd(1.0, 0.0));
    for k in 1..30 {
        term_s = neg(div_f64(mul(term_s, r2), ((2 * k) * (2 * k + 1)) as f64));
        term_c = neg(div_f64(mul(term_c, r2), ((2 * k - 1) * (2 * k)) as f64));
        s = add(s, term_s);
        c = add(c, term_c);
    }
    match (n as i64).rem_euclid(4) {
        0 => (s, c),
        1 => (c, neg(s)),
        2 => (neg(s), neg(c)),
        _ => (neg(c), s),
    }
}

/// [`reference_dd`] rounded to `f64`.
fn reference(x: f64) -> (f64, f64) {
    let (s, c) = reference_dd(x);
    (s.0 + s.1, c.0 + c.1)
}

/// `|got − want|` for a double-double `want` (no final rounding of `want`).
fn abs_error(got: f64, want: Dd) -> f64 {
    ((got - want.0) - want.1).abs()
}

/// Size of one unit in the last place of `y` in a format with `mant` fraction
/// bits, with `floor` as the smallest magnitude considered.
fn ulp(y: f64, mant: i32, floor: f64) -> f64 {
    let a = y.abs().max(floor);
    let e = a.log2().floor() as i32;
    2f64.powi(e - mant)
}

struct Worst {
    ulps: f64,
    at: f64,
    count: usize,
}

impl Worst {
    fn new() -> Self {
        Self {
            ulps: 0.0,
            at: 0.0,
            count: 0,
        }
    }
}

fn check_f32(x: f32, w: &mut Worst) {
    let (s, c) = sin_cos_f32(x);
    let (rs, rc) = reference_dd(x as f64);
    for (got, want) in [(s, rs), (c, rc)] {
        let e = abs_error(got as f64, want) / ulp(want.0, 23, 2f64.powi(-24));
        if e > w.ulps {
            w.ulps = e;
            w.at = x as f64;
        }
    }
    w.count += 1;
}

fn check_f64(x: f64, w: &mut Worst) {
    let (s, c) = sin_cos_f64(x);
    let (rs, rc) = reference_dd(x);
    for (got, want) in [(s, rs), (c, rc)] {
        let e = abs_error(got, want) / ulp(want.0, 52, 2f64.powi(-53));
        if e > w.ulps {
            w.ulps = e;
            w.at = x;
        }
    }
    w.count += 1;
}

fn next_up32(x: f32, k: i32) -> f32 {
    let b = x.to_bits() as i32;
    // Steps of the bit pattern on the same side of zero (k may be negative).
    if x >= 0.0 {
        f32::from_bits((b + k) as u32)
    } else {
        f32::from_bits((b - k) as u32)
    }
}

fn next_up64(x: f64, k: i64) -> f64 {
    let b = x.to_bits() as i64;
    if x >= 0.0 {
        f64::from_bits((b + k) as u64)
    } else {
        f64::from_bits((b - k) as u64)
    }
}

#[test]
fn reference_agrees_with_libm() {
    // The double-double reference against libm (< 1 ulp, its own Payne–Hanek
    // reduction): guards the reference, near zero and up to 2e6 rad.
    let small = (0..20_000).map(|i| -40.0 + 80.0 * (i as f64 + 0.37) / 20_000.0);
    let large = (0..20_000).map(|i| -2.0e6 + 4.0e6 * (i as f64 + 0.37) / 20_000.0);
    for x in small.chain(large) {
        let (s, c) = reference(x);
        assert!(
            (s - libm::sin(x)).abs() <= 2.0 * ulp(s, 52, 2f64.powi(-53)),
            "sin {x}"
        );
        assert!(
            (c - libm::cos(x)).abs() <= 2.0 * ulp(c, 52, 2f64.powi(-53)),
            "cos {x}"
        );
    }
}

#[test]
fn f32_dense_sweep_of_joint_angles() {
    // 400k points over ±4π (every joint angle a planner or controller sees).
    let mut w = Worst::new();
    let span = 4.0 * std::f64::consts::PI;
    for i in 0..400_000 {
        let x = (-span + 2.0 * span * (i as f64 + 0.5) / 400_000.0) as f32;
        check_f32(x, &mut w);
    }
    eprintln!(
        "max {:.3} ulp at {:e} over {} points",
        w.ulps, w.at, w.count
    );
    assert!(
        w.ulps <= F32_MAX_ERROR_ULPS,
        "f32 sweep: {:.3} ulp at {}",
        w.ulps,
        w.at
    );
}

#[test]
fn f32_at_every_quadrant_switch_and_multiple_of_half_pi() {
    // Every k·π/4 in the fast range (odd k: the reduction switches quadrant
    // there, |r| = π/4; even k: sin or cos is zero and r cancels), ±8 floats.
    let mut w = Worst::new();
    let kmax = (F32_REDUCTION_LIMIT as f64 / std::f64::consts::FRAC_PI_4) as i64;
    for k in -kmax..=kmax {
        let centre = (k as f64 * std::f64::consts::FRAC_PI_4) as f32;
        for d in -8..=8 {
            check_f32(next_up32(centre, d), &mut w);
        }
    }
    assert!(w.count > 100_000);
    eprintln!(
        "max {:.3} ulp at {:e} over {} points",
        w.ulps, w.at, w.count
    );
    assert!(
        w.ulps <= F32_MAX_ERROR_ULPS,
        "f32 edges: {:.3} ulp at {}",
        w.ulps,
        w.at
    );
}

#[test]
fn f32_limits_tiny_and_special_values() {
    let mut w = Worst::new();
    let lim = F32_REDUCTION_LIMIT;
    for x in [
        lim,
        -lim,
        next_up32(lim, 1),
        next_up32(-lim, 1),
        1.0e7,
        -3.0e9,
    ] {
        check_f32(x, &mut w);
    }
    for e in -149..-10 {
        let x = 2f32.powi(e);
        check_f32(x, &mut w);
        check_f32(-x, &mut w);
    }
    assert!(
        w.ulps <= F32_MAX_ERROR_ULPS,
        "{:.3} ulp at {}",
        w.ulps,
        w.at
    );
    let (s, c) = sin_cos_f32(-0.0);
    assert!(s == 0.0 && s.is_sign_negative() && c == 1.0);
    for x in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
        let (s, c) = sin_cos_f32(x);
        assert!(s.is_nan() && c.is_nan(), "{x}");
    }
    // The trait method is this function.
    assert_eq!(1.25f32.fast_sin_cos(), sin_cos_f32(1.25));
}

#[test]
fn f64_dense_sweep_of_joint_angles() {
    let mut w = Worst::new();
    let span = 4.0 * std::f64::consts::PI;
    for i in 0..200_000 {
        let x = -span + 2.0 * span * (i as f64 + 0.5) / 200_000.0;
        check_f64(x, &mut w);
    }
    eprintln!(
        "max {:.3} ulp at {:e} over {} points",
        w.ulps, w.at, w.count
    );
    assert!(
        w.ulps <= F64_MAX_ERROR_ULPS,
        "f64 sweep: {:.3} ulp at {}",
        w.ulps,
        w.at
    );
}

#[test]
fn f64_at_quadrant_switches_and_multiples_of_half_pi() {
    // Every k·π/4 in the fast range and up to 8 times beyond it (the libm
    // path), ±8 doubles.
    let mut w = Worst::new();
    let kmax = (8.0 * F64_REDUCTION_LIMIT / std::f64::consts::FRAC_PI_4) as i64;
    for k in -kmax..=kmax {
        let centre = (k as f64) * std::f64::consts::FRAC_PI_4;
        for d in -8..=8 {
            check_f64(next_up64(centre, d), &mut w);
        }
    }
    assert!(w.count > 300_000);
    eprintln!(
        "max {:.3} ulp at {:e} over {} points",
        w.ulps, w.at, w.count
    );
    assert!(
        w.ulps <= F64_MAX_ERROR_ULPS,
        "f64 edges: {:.3} ulp at {}",
        w.ulps,
        w.at
    );
}

#[test]
fn f64_limits_tiny_and_special_values() {
    let mut w = Worst::new();
    let lim = F64_REDUCTION_LIMIT;
    for x in [lim, -lim, next_up64(lim, 1), next_up64(-lim, 1), 1.9e6] {
        check_f64(x, &mut w);
    }
    for e in -1074..-20 {
        let x = 2f64.powi(e);
        check_f64(x, &mut w);
        check_f64(-x, &mut w);
    }
    assert!(
        w.ulps <= F64_MAX_ERROR_ULPS,
        "{:.3} ulp at {}",
        w.ulps,
        w.at
    );
    let (s, c) = sin_cos_f64(-0.0);
    assert!(s == 0.0 && s.is_sign_negative() && c == 1.0);
    for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let (s, c) = sin_cos_f64(x);
        assert!(s.is_nan() && c.is_nan(), "{x}");
    }
    assert_eq!(1.25f64.fast_sin_cos(), sin_cos_f64(1.25));
}

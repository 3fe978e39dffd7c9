//! Sine and cosine of one angle together, in the working precision of the
//! scalar: Cody–Waite range reduction by π/2 and minimax polynomials on
//! `[−π/4, π/4]`.
//!
//! Why not `libm`: `libm::sincosf` evaluates in `f64` (musl's design), which is
//! soft-float on a single-precision FPU such as the Cortex-M4F (about 2,300
//! instructions per call there, seven per forward kinematics), and the
//! desktop `f64::sin_cos` makes two separate calls. Here each type computes in
//! itself: about 40 floating-point operations per angle.
//!
//! Accuracy (proven over a dense sweep, at the range-reduction edges and near
//! every multiple of π/2 in range by `core/tests/trig_accuracy.rs`, against
//! `libm` evaluated in `f64` for `f32` and against a double-double reference for
//! `f64`): see [`F32_MAX_ERROR_ULPS`] and [`F64_MAX_ERROR_ULPS`]. Arguments
//! beyond [`F32_REDUCTION_LIMIT`] / [`F64_REDUCTION_LIMIT`] (rad), and NaN or
//! infinity, go to `libm` (Payne–Hanek reduction): same bound, slower.
//!
//! Range reduction: `n = round(x · 2/π)` (to nearest, ties to even),
//! `r + lo = x − n·(P1 + P2 + P3 + P4)` with π/2 = P1 + P2 + P3 + P4
//! (+ 2.0e-21 for f32, + 7.4e-49 for f64). P1–P3 carry 12 (f32) or 33 (f64)
//! significant bits, so in the fast range the products `n·Pk` (k ≤ 3) and
//! `x − n·P1` (Sterbenz) are exact; the rounding errors of the following
//! subtractions are recovered exactly (TwoSum: of `− n·P2` and `− n·P3` in f32,
//! where n·P3 can exceed r; of `− n·P2` in f64, where n·P3 < 3e-18 is folded
//! into `lo`) and carried in `lo`, which enters the polynomials to first
//! order. Then `(sin x, cos x)` is `(s, c)`, `(c, −s)`, `(−s, −c)` or `(−c, s)`
//! of `r + lo` for `n mod 4 = 0, 1, 2, 3`.

// The constants are written with the digits of their sources.
#![allow(clippy::excessive_precision)]

/// Largest `|x|` (rad) reduced by the fast path in `f32` (`|n| ≤ 3820 < 2¹²`).
pub const F32_REDUCTION_LIMIT: f32 = 6000.0;
/// Largest `|x|` (rad) reduced by the fast path in `f64` (`|n| ≤ 652`: keeps
/// `n·P3` small enough to fold into the tail; joint angles are far inside).
pub const F64_REDUCTION_LIMIT: f64 = 1024.0;

/// Proven bound of [`sin_cos_f32`]: `|result − exact| ≤ F32_MAX_ERROR_ULPS`
/// units in the last place of the exact value (ulp of `max(|exact|, 2⁻²⁴)`).
pub const F32_MAX_ERROR_ULPS: f64 = 1.0;
/// Proven bound of [`sin_cos_f64`]: `|result − exact| ≤ F64_MAX_ERROR_ULPS`
/// units in the last place of the exact value (ulp of `max(|exact|, 2⁻⁵³)`).
pub const F64_MAX_ERROR_ULPS: f64 = 1.0;

// π/2 in four parts (f32: 12, 12, 12 significant bits, then the rounded rest;
// computed from 110 digits of π).
const F32_PIO2_1: f32 = 1.570_800_781_25;
const F32_PIO2_2: f32 = -4.453_584_551_811_218e-6;
const F32_PIO2_3: f32 = -8.706_138_032_721_356e-10;
const F32_PIO2_4: f32 = 6.223_371_969_669_989e-14;
const F32_TWO_OVER_PI: f32 = core::f32::consts::FRAC_2_PI;
/// 1.5·2²³: adding it rounds an f32 below 2²² in magnitude to an integer.
const F32_SHIFTER: f32 = 12_582_912.0;

// Minimax polynomials for f32 on [−π/4, π/4]. Source: Cephes Math Library
// (S. L. Moshier), `sinf.c` / `cosf.c`: sin x ≈ x + x³(S1 + x²(S2 + x² S3)),
// cos x ≈ 1 − x²/2 + x⁴(C1 + x²(C2 + x² C3)).
const F32_S1: f32 = -1.666_665_461_1e-1;
const F32_S2: f32 = 8.332_160_873_6e-3;
const F32_S3: f32 = -1.951_529_589_1e-4;
const F32_C1: f32 = 4.166_664_568_298_827e-2;
const F32_C2: f32 = -1.388_731_625_493_765e-3;
const F32_C3: f32 = 2.443_315_711_809_948e-5;

// π/2 in four parts (33, 33, 33 significant bits, then the rest). Source:
// fdlibm `e_rem_pio2.c` (pio2_1, pio2_2, pio2_3, pio2_3t); checked against 110
// digits of π.
const F64_PIO2_1: f64 = 1.570_796_326_734_125_614_17;
const F64_PIO2_2: f64 = 6.077_100_506_303_965_976_6e-11;
const F64_PIO2_3: f64 = 2.022_266_248_711_166_455_8e-21;
const F64_PIO2_4: f64 = 8.478_427_660_368_899_569_97e-32;
const F64_TWO_OVER_PI: f64 = core::f64::consts::FRAC_2_PI;
/// 1.5·2⁵²: adding it rounds an f64 below 2⁵¹ in magnitude to an integer.
const F64_SHIFTER: f64 = 6_755_399_441_055_744.0;

// Minimax polynomials for f64 on [−π/4, π/4]. Source: fdlibm `k_sin.c`
// (S1–S6, |sin x / x − poly| ≤ 2⁻⁵⁸) and `k_cos.c` (C1–C6,
// |cos x − (1 − x²/2 + x⁴ poly)| ≤ 2⁻⁵⁸).
const F64_S1: f64 = -1.666_666_666_666_663_243_48e-1;
const F64_S2: f64 = 8.333_333_333_322_489_461_24e-3;
const F64_S3: f64 = -1.984_126_982_985_794_931_34e-4;
const F64_S4: f64 = 2.755_731_370_707_006_767_89e-6;
const F64_S5: f64 = -2.505_076_025_340_686_341_95e-8;
const F64_S6: f64 = 1.589_690_995_211_550_102_21e-10;
const F64_C1: f64 = 4.166_666_666_666_660_190_37e-2;
const F64_C2: f64 = -1.388_888_888_887_410_957_49e-3;
const F64_C3: f64 = 2.480_158_728_947_672_941_78e-5;
const F64_C4: f64 = -2.755_731_435_139_066_330_35e-7;
const F64_C5: f64 = 2.087_572_321_298_174_827_90e-9;
const F64_C6: f64 = -1.135_964_755_778_819_482_65e-11;

/// Maps `(sin r, cos r)` of the reduced argument to `(sin x, cos x)` for the
/// quadrant `n mod 4`.
#[inline(always)]
fn quadrant<T: core::ops::Neg<Output = T>>(n: i32, s: T, c: T) -> (T, T) {
    match n & 3 {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

/// `a − b` rounded and its exact rounding error (Knuth's TwoSum).
#[inline(always)]
fn two_diff<T>(a: T, b: T) -> (T, T)
where
    T: Copy + core::ops::Sub<Output = T> + core::ops::Add<Output = T>,
{
    let d = a - b;
    let bb = d - a;
    (d, (a - (d - bb)) - (b + bb))
}

/// `(sin x, cos x)` in `f32` (error bound: [`F32_MAX_ERROR_ULPS`]).
#[inline]
pub fn sin_cos_f32(x: f32) -> (f32, f32) {
    #[allow(clippy::neg_cmp_op_on_partial_ord)] // one comparison, NaN included
    if !(x.abs() <= F32_REDUCTION_LIMIT) {
        // Large, infinite or NaN: libm (NaN for non-finite input).
        return libm::sincosf(x);
    }
    if x == 0.0 {
        return (x, 1.0); // sin(±0) = ±0
    }
    // n = round(x · 2/π) by the 1.5·2²³ shifter: the sum's last mantissa bits
    // are n (|n| ≤ 3820 < 2²²), and subtracting the shifter again gives n
    // exactly.
    let shifted = x * F32_TWO_OVER_PI + F32_SHIFTER;
    let nf = shifted - F32_SHIFTER;
    let n = shifted.to_bits() as i32; // n mod 4 in the low bits

    // r + lo is the reduced argument: `head` and the products n·P2, n·P3 are
    // exact, `lo` carries the exact rounding errors of the two subtractions
    // and the last, tiny term (all zero for n = 0).
    let head = x - nf * F32_PIO2_1;
    let (r, e2) = two_diff(head, nf * F32_PIO2_2);
    let (r, e3) = two_diff(r, nf * F32_PIO2_3);
    let lo = (e2 + e3) - nf * F32_PIO2_4;
    let z = r * r;
    // sin(r + lo) ≈ sin r + lo·(1 − z/2), cos(r + lo) ≈ cos r − lo·r.
    let s = r + (r * z * (F32_S1 + z * (F32_S2 + z * F32_S3)) + lo * (1.0 - 0.5 * z));
    // cos r = w + ((1 − w) − z/2 + z² q(z)), w = 1 − z/2 (as for f64 below).
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    let c = w + ((((1.0 - w) - hz) + z * z * (F32_C1 + z * (F32_C2 + z * F32_C3))) - lo * r);
    quadrant(n, s, c)
}

/// `(sin x, cos x)` in `f64` (error bound: [`F64_MAX_ERROR_ULPS`]).
#[inline]
pub fn sin_cos_f64(x: f64) -> (f64, f64) {
    #[allow(clippy::neg_cmp_op_on_partial_ord)] // one comparison, NaN included
    if !(x.abs() <= F64_REDUCTION_LIMIT) {
        return libm::sincos(x);
    }
    if x == 0.0 {
        return (x, 1.0);
    }
    let shifted = x * F64_TWO_OVER_PI + F64_SHIFTER;
    let nf = shifted - F64_SHIFTER;
    let n = shifted.to_bits() as i32; // n mod 4 in the low bits
    let head = x - nf * F64_PIO2_1;
    let (r, e2) = two_diff(head, nf * F64_PIO2_2);
    let lo = (e2 - nf * F64_PIO2_3) - nf * F64_PIO2_4;
    let z = r * r;
    // fdlibm's kernels with the tail `lo`: sin r = r + (r z (S1 + z p(z)) +
    // lo (1 − z/2)), cos r = w + ((1 − w) − z/2 + z² q(z) − lo r) with
    // w = 1 − z/2 (keeps the rounding of 1 − z/2 out of the result).
    let sp = F64_S2 + z * (F64_S3 + z * (F64_S4 + z * (F64_S5 + z * F64_S6)));
    let s = r + (r * z * (F64_S1 + z * sp) + lo * (1.0 - 0.5 * z));
    let w2 = z * z;
    let cq =
        z * (F64_C1 + z * (F64_C2 + z * F64_C3)) + w2 * w2 * (F64_C4 + z * (F64_C5 + z * F64_C6));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    let c = w + ((((1.0 - w) - hz) + z * cq) - lo * r);
    quadrant(n, s, c)
}

//! The scalar trait the core is generic over.

use nalgebra::RealField;

/// A floating-point scalar usable by the core: `f32` or `f64`.
///
/// `lit`/`as_f64` convert constants; models store their parameters already
/// converted, so hot loops never convert.
pub trait Real: RealField + Copy + Default {
    /// Converts an `f64` constant into this scalar (rounding for `f32`).
    fn lit(x: f64) -> Self;
    /// Converts this scalar to `f64`.
    fn as_f64(self) -> f64;
    /// `true` when the value is neither NaN nor infinite.
    fn finite(self) -> bool;
    /// `(sin x, cos x)` computed in this type by [`crate::trig`] (range
    /// reduction and minimax polynomials; error ≤ 1 ulp, see there). Much
    /// cheaper than `sin_cos` from `libm` on a single-precision FPU.
    fn fast_sin_cos(self) -> (Self, Self);
}

impl Real for f64 {
    #[inline(always)]
    fn lit(x: f64) -> Self {
        x
    }
    #[inline(always)]
    fn as_f64(self) -> f64 {
        self
    }
    #[inline(always)]
    fn finite(self) -> bool {
        self.is_finite()
    }
    #[inline(always)]
    fn fast_sin_cos(self) -> (Self, Self) {
        crate::trig::sin_cos_f64(self)
    }
}

impl Real for f32 {
    #[inline(always)]
    fn lit(x: f64) -> Self {
        x as f32
    }
    #[inline(always)]
    fn as_f64(self) -> f64 {
        self as f64
    }
    #[inline(always)]
    fn finite(self) -> bool {
        self.is_finite()
    }
    #[inline(always)]
    fn fast_sin_cos(self) -> (Self, Self) {
        crate::trig::sin_cos_f32(self)
    }
}

/// `true` when every element of the slice is finite.
#[inline]
pub fn all_finite<T: Real>(xs: &[T]) -> bool {
    xs.iter().all(|x| x.finite())
}

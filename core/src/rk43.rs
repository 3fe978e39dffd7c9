//! The classical fourth-order Runge–Kutta step with a third-order error
//! estimate for step-size control, for the second-order system `q̈ = a(q, q̇)`.
//!
//! The solution is exactly [`crate::integrate::rk4_step`] (the same
//! floating-point operations), so an error-controlled run whose substeps are
//! all accepted is bit-identical to fixed-step RK4. The estimate uses a fifth
//! evaluation at the new state, `k₅ = F(y_{n+1})`, which is also the next
//! step's first stage (first same as last): with `c = (0, ½, ½, 1, 1)` the
//! only third-order weights `b̂` that differ from RK4's differ in the last two
//! stages, `b̂ − b = t (0, 0, 0, −1, 1)` (solve the four third-order
//! conditions for the difference), so the estimate is `h t (k₄ − k₅)`; `t =
//! 1/6` gives the embedded weights `(1/6, 1/3, 1/3, 0, 1/6)`.

use crate::error::Error;
use crate::integrate::rk4_step;
use crate::scalar::Real;
use nalgebra::SVector;

/// The result of one [`rk43_step`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rk43Step<T: Real, const N: usize> {
    /// Fourth-order positions at `t + h` (rad).
    pub q: SVector<T, N>,
    /// Fourth-order velocities at `t + h` (rad/s).
    pub v: SVector<T, N>,
    /// Difference of the fourth- and third-order positions (rad).
    pub q_error: SVector<T, N>,
    /// Difference of the fourth- and third-order velocities (rad/s).
    pub v_error: SVector<T, N>,
    /// The acceleration at the new state (rad/s²): pass it as `first` to the
    /// next step from that state.
    pub last: SVector<T, N>,
}

/// One RK4 step of length `h` (s) from `(q, v)` with its error estimate.
/// `first` is the acceleration at `(q, v)` if known (the previous step's
/// [`Rk43Step::last`]); `accel(q, v)` evaluates the acceleration. Five
/// evaluations, four with `first`. The inputs are untouched.
///
/// # Errors
/// Whatever `accel` returns, and [`Error::NumericalFailure`] if the result is
/// not finite.
pub fn rk43_step<T: Real, const N: usize, F>(
    q: &SVector<T, N>,
    v: &SVector<T, N>,
    h: T,
    first: Option<&SVector<T, N>>,
    mut accel: F,
) -> Result<Rk43Step<T, N>, Error>
where
    F: FnMut(&SVector<T, N>, &SVector<T, N>) -> Result<SVector<T, N>, Error>,
{
    let mut stage = 0;
    let mut v4 = SVector::<T, N>::zeros();
    let mut a4 = SVector::<T, N>::zeros();
    let (qn, vn) = rk4_step(q, v, h, |qi, vi| {
        let a = match (stage, first) {
            (0, Some(a)) => *a,
            _ => accel(qi, vi)?,
        };
        if stage == 3 {
            v4 = *vi;
            a4 = a;
        }
        stage += 1;
        Ok(a)
    })?;
    let last = accel(&qn, &vn)?;
    let t = h * T::lit(1.0 / 6.0);
    let step = Rk43Step {
        q: qn,
        v: vn,
        q_error: (v4 - vn) * t,
        v_error: (a4 - last) * t,
        last,
    };
    if step
        .last
        .iter()
        .chain(step.v_error.iter())
        .all(|x| x.finite())
    {
        Ok(step)
    } else {
        Err(Error::NumericalFailure("RK4 error estimate"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pendulum(q: &SVector<f64, 1>, v: &SVector<f64, 1>) -> Result<SVector<f64, 1>, Error> {
        Ok(SVector::<f64, 1>::new(-q[0].sin() - 0.3 * v[0]))
    }

    #[test]
    fn the_solution_is_rk4_bit_for_bit_and_the_estimate_is_fourth_order() {
        let (q, v) = (SVector::<f64, 1>::new(1.0), SVector::<f64, 1>::new(0.5));
        let mut last_err = 0.0;
        for (k, h) in [0.2, 0.1, 0.05].into_iter().enumerate() {
            let st = rk43_step(&q, &v, h, None, pendulum).unwrap();
            let (rq, rv) = rk4_step(&q, &v, h, pendulum).unwrap();
            assert_eq!((st.q, st.v), (rq, rv));
            assert_eq!(st.last, pendulum(&st.q, &st.v).unwrap());
            // With the first stage given, the same bits.
            let a0 = pendulum(&q, &v).unwrap();
            assert_eq!(rk43_step(&q, &v, h, Some(&a0), pendulum).unwrap(), st);
            // The estimate is the error of a third-order solution: O(h⁴).
            let err = st.v_error[0].abs();
            if k > 0 {
                let ratio = last_err / err;
                assert!((12.0..20.0).contains(&ratio), "h {h}: ratio {ratio}");
            }
            last_err = err;
        }
    }
}

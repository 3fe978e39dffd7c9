//! A linearly implicit (Rosenbrock-W) step for the second-order system
//! `q̈ = a(q, q̇)`, with an embedded error estimate for step-size control.
//!
//! The scheme is ROS34PW2 of J. Rang and L. Angermann, *New Rosenbrock
//! W-methods of order 3 for partial differential algebraic equations of index
//! 1*, BIT Numer. Math. 45 (2005) 761–787: four stages, third order with a
//! second-order embedded solution, L-stable and stiffly accurate, and a
//! *W-method*: its order holds for any approximation `J` of the Jacobian, so
//! the caller may linearise only the stiff part of `a` (here the plant's
//! friction, ∂a/∂q̇ ≈ −M⁻¹ D) and leave out the rest.
//!
//! With the state `y = (q, v)`, `F(y) = (v, a(q, v))` and the Jacobian
//! approximation `J = [[0, I], [J_q, J_v]]` (the position equation `q̇ = v` is
//! exact; `J_q ≈ ∂a/∂q`, `J_v ≈ ∂a/∂v`, see [`Jacobian`]), stage `i` solves
//! `(I − γ h J) kᵢ = h F(y + Σⱼ αᵢⱼ kⱼ) + h J Σⱼ γᵢⱼ kⱼ`. Eliminating the
//! position part leaves one N×N system per stage with the matrix
//! `S = I − γ h J_v − (γ h)² J_q`, factorised once per step:
//! `S k_v = g_v + γ h J_q g_q`, `k_q = g_q + γ h k_v`, where `g` is the
//! right-hand side. Every evaluation of `a` enters the result through `S⁻¹`,
//! so a stiff component off its slow manifold is damped rather than amplified.

use crate::error::Error;
use crate::scalar::Real;
use nalgebra::{SMatrix, SVector};

/// Number of stages of ROS34PW2.
pub const STAGES: usize = 4;

/// Diagonal coefficient γ (Rang & Angermann 2005, ROS34PW2).
pub const GAMMA: f64 = 0.435_866_521_508_459;

/// Stage coefficients `αᵢⱼ`, `j < i` (Rang & Angermann 2005, ROS34PW2).
pub const ALPHA: [[f64; STAGES]; STAGES] = [
    [0.0; STAGES],
    [0.871_733_043_016_918, 0.0, 0.0, 0.0],
    [0.844_570_600_153_694_2, -0.112_990_642_364_841_85, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
];

/// Stage coefficients `γᵢⱼ`, `j < i` (the diagonal is [`GAMMA`]; Rang &
/// Angermann 2005, ROS34PW2).
pub const GAMMA_OFF: [[f64; STAGES]; STAGES] = [
    [0.0; STAGES],
    [-0.871_733_043_016_918, 0.0, 0.0, 0.0],
    [
        -0.903_380_570_130_440_8,
        0.054_180_672_388_095_326,
        0.0,
        0.0,
    ],
    [
        0.242_123_807_060_953_46,
        -1.223_250_583_904_514_7,
        0.545_260_255_335_102_1,
        0.0,
    ],
];

/// Weights `bᵢ` of the third-order solution (stiffly accurate: `bᵢ = αₛᵢ +
/// γₛᵢ`, the last row of `α + Γ`).
pub const B: [f64; STAGES] = [
    0.242_123_807_060_953_46,
    -1.223_250_583_904_514_7,
    1.545_260_255_335_102,
    0.435_866_521_508_459,
];

/// Weights `b̂ᵢ` of the embedded second-order solution.
pub const B_EMBEDDED: [f64; STAGES] = [
    0.378_109_031_458_193_7,
    -0.096_042_292_212_423_18,
    0.5,
    0.217_933_260_754_229_5,
];

/// The result of one [`ros34pw2_step`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RosenbrockStep<T: Real, const N: usize> {
    /// Third-order positions at `t + h` (rad).
    pub q: SVector<T, N>,
    /// Third-order velocities at `t + h` (rad/s).
    pub v: SVector<T, N>,
    /// Difference of the third- and second-order positions (rad): the local
    /// error estimate.
    pub q_error: SVector<T, N>,
    /// Difference of the third- and second-order velocities (rad/s).
    pub v_error: SVector<T, N>,
}

/// The Jacobian approximation of a [`ros34pw2_step`]: `J_q ≈ ∂a/∂q` (s⁻²)
/// and `J_v ≈ ∂a/∂q̇` (s⁻¹). Any value keeps the method's order; the closer to
/// the true Jacobian, the better the stiff components are resolved.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Jacobian<T: Real, const N: usize> {
    /// ∂a/∂q.
    pub position: SMatrix<T, N, N>,
    /// ∂a/∂q̇.
    pub velocity: SMatrix<T, N, N>,
}

/// One ROS34PW2 step of length `h` (s) from `(q, v)`.
///
/// `accel(i, qᵢ, vᵢ)` returns the acceleration `a(qᵢ, vᵢ)` of stage `i`
/// (rad/s²; stage 0 is `(q, v)` itself). `jacobian` holds `J_q`, `J_v` (see
/// [`Jacobian`]); `None` means `J_q = J_v = 0` (only the exact `q̇ = v`
/// block): an explicit third-order method.
/// The inputs are untouched, so a failed stage loses no state.
///
/// # Errors
/// Whatever `accel` returns; [`Error::NumericalFailure`] if `S` is singular
/// or the result is not finite.
pub fn ros34pw2_step<T: Real, const N: usize, A>(
    q: &SVector<T, N>,
    v: &SVector<T, N>,
    h: T,
    jacobian: Option<&Jacobian<T, N>>,
    mut accel: A,
) -> Result<RosenbrockStep<T, N>, Error>
where
    A: FnMut(usize, &SVector<T, N>, &SVector<T, N>) -> Result<SVector<T, N>, Error>,
{
    let gh = T::lit(GAMMA) * h;
    let lu = match jacobian {
        Some(j) => Some(Lu::new(
            SMatrix::<T, N, N>::identity() - j.velocity * gh - j.position * (gh * gh),
        )?),
        None => None,
    };
    let mut kq = [SVector::<T, N>::zeros(); STAGES];
    let mut kv = [SVector::<T, N>::zeros(); STAGES];
    for i in 0..STAGES {
        let mut qi = *q;
        let mut vi = *v;
        let mut sq = SVector::<T, N>::zeros();
        let mut sv = SVector::<T, N>::zeros();
        for j in 0..i {
            if ALPHA[i][j] != 0.0 {
                let a = T::lit(ALPHA[i][j]);
                qi += kq[j] * a;
                vi += kv[j] * a;
            }
            let g = T::lit(GAMMA_OFF[i][j]);
            sq += kq[j] * g;
            sv += kv[j] * g;
        }
        let a = accel(i, &qi, &vi)?;
        // g = h F(Yᵢ) + h J s, with J s = (s_v, J_q s_q + J_v s_v).
        let gq = (vi + sv) * h;
        let (k_v, k_q) = match (jacobian, &lu) {
            (Some(j), Some(lu)) => {
                let gv = (a + j.position * sq + j.velocity * sv) * h;
                let rhs = gv + j.position * gq * gh;
                let k_v = lu.solve(rhs);
                (k_v, gq + k_v * gh)
            }
            _ => {
                let k_v = a * h;
                (k_v, gq + k_v * gh)
            }
        };
        kq[i] = k_q;
        kv[i] = k_v;
    }
    let mut step = RosenbrockStep {
        q: *q,
        v: *v,
        q_error: SVector::zeros(),
        v_error: SVector::zeros(),
    };
    for i in 0..STAGES {
        let b = T::lit(B[i]);
        let d = T::lit(B[i] - B_EMBEDDED[i]);
        step.q += kq[i] * b;
        step.v += kv[i] * b;
        step.q_error += kq[i] * d;
        step.v_error += kv[i] * d;
    }
    let finite = |x: &SVector<T, N>| x.iter().all(|y| y.finite());
    if finite(&step.q) && finite(&step.v) && finite(&step.q_error) && finite(&step.v_error) {
        Ok(step)
    } else {
        Err(Error::NumericalFailure("Rosenbrock step"))
    }
}

/// LU factorisation with partial pivoting of a fixed-size matrix (no
/// allocation; nalgebra's `LU` needs dimension bounds a generic `N` lacks).
struct Lu<T: Real, const N: usize> {
    lu: SMatrix<T, N, N>,
    perm: [usize; N],
}

impl<T: Real, const N: usize> Lu<T, N> {
    fn new(mut a: SMatrix<T, N, N>) -> Result<Self, Error> {
        let mut perm = [0usize; N];
        for (i, p) in perm.iter_mut().enumerate() {
            *p = i;
        }
        for k in 0..N {
            let mut p = k;
            for i in k + 1..N {
                if a[(i, k)].abs() > a[(p, k)].abs() {
                    p = i;
                }
            }
            let pivot = a[(p, k)];
            if !(pivot.abs() > T::zero() && pivot.finite()) {
                return Err(Error::NumericalFailure("Rosenbrock matrix is singular"));
            }
            if p != k {
                a.swap_rows(p, k);
                perm.swap(p, k);
            }
            for i in k + 1..N {
                let f = a[(i, k)] / pivot;
                a[(i, k)] = f;
                for j in k + 1..N {
                    let x = a[(k, j)];
                    a[(i, j)] -= f * x;
                }
            }
        }
        Ok(Self { lu: a, perm })
    }

    fn solve(&self, b: SVector<T, N>) -> SVector<T, N> {
        // `perm` is a permutation of 0..N (built in `new`); `get` keeps the
        // firmware build free of a bounds-check panic path.
        let mut x =
            SVector::<T, N>::from_fn(|i, _| b.get(self.perm[i]).copied().unwrap_or_else(T::zero));
        for i in 0..N {
            for j in 0..i {
                let y = x[j];
                x[i] -= self.lu[(i, j)] * y;
            }
        }
        for i in (0..N).rev() {
            for j in i + 1..N {
                let y = x[j];
                x[i] -= self.lu[(i, j)] * y;
            }
            x[i] /= self.lu[(i, i)];
        }
        x
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn jac(jq: f64, jv: f64) -> Jacobian<f64, 1> {
        Jacobian {
            position: SMatrix::<f64, 1, 1>::new(jq),
            velocity: SMatrix::<f64, 1, 1>::new(jv),
        }
    }

    /// The pendulum with damping `q̈ = −sin q − k q̇` from (1, 0) over 2 s, by
    /// `n` steps with the Jacobian approximation `(jq, jv)` (any value: a
    /// W-method keeps its order).
    fn pendulum(k: f64, jq: f64, jv: f64, n: usize) -> (f64, f64) {
        let h = 2.0 / n as f64;
        let (mut q, mut v) = (SVector::<f64, 1>::new(1.0), SVector::<f64, 1>::new(0.0));
        let j = jac(jq, jv);
        // J_q = J_v = 0 is also the explicit path (None).
        let j = (jq != 0.0 || jv != 0.0).then_some(&j);
        for _ in 0..n {
            let st = ros34pw2_step(&q, &v, h, j, |_, q, v| {
                Ok(SVector::<f64, 1>::new(-q[0].sin() - k * v[0]))
            })
            .unwrap();
            q = st.q;
            v = st.v;
        }
        (q[0], v[0])
    }

    #[test]
    fn third_order_for_any_jacobian_approximation() {
        let reference = pendulum(0.5, -1.0, -0.5, 20000).0;
        for (jq, jv) in [(0.0, 0.0), (-1.0, -0.5), (2.0, -3.0), (-5.0, 2.0)] {
            let e1 = (pendulum(0.5, jq, jv, 40).0 - reference).abs();
            let e2 = (pendulum(0.5, jq, jv, 80).0 - reference).abs();
            let ratio = e1 / e2;
            assert!(
                e1 < 1e-3 && (6.0..12.0).contains(&ratio),
                "J = ({jq}, {jv}): errors {e1:e}, {e2:e}, ratio {ratio} (third order: 8)"
            );
        }
    }

    #[test]
    fn lu_solves_with_pivoting() {
        let a = SMatrix::<f64, 3, 3>::new(0.0, 2.0, 1.0, 1.0, -1.0, 4.0, 3.0, 0.5, -2.0);
        let x = SVector::<f64, 3>::new(0.3, -1.2, 2.5);
        let got = Lu::new(a).unwrap().solve(a * x);
        assert!((got - x).amax() < 1e-14);
        assert!(Lu::new(SMatrix::<f64, 2, 2>::new(1.0, 2.0, 2.0, 4.0)).is_err());
    }

    #[test]
    fn coefficients_are_stiffly_accurate_and_consistent() {
        for i in 0..STAGES {
            assert!(
                (B[i]
                    - (ALPHA[STAGES - 1][i]
                        + GAMMA_OFF[STAGES - 1][i]
                        + if i == STAGES - 1 { GAMMA } else { 0.0 }))
                .abs()
                    < 1e-15
            );
        }
        assert!((B.iter().sum::<f64>() - 1.0).abs() < 1e-14);
        assert!((B_EMBEDDED.iter().sum::<f64>() - 1.0).abs() < 1e-14);
    }

    /// A stiff damper (`k h = 10⁴`): the step stays stable and follows the
    /// slow creep `q ≈ e^{−t/k}` of `q̈ = −q − k q̇`, with the exact Jacobian;
    /// without it (explicit) it blows up.
    #[test]
    fn stable_and_accurate_when_stiff() {
        let (k, h) = (1e5, 0.1);
        let (mut q, mut v) = (SVector::<f64, 1>::new(1.0), SVector::<f64, 1>::new(0.0));
        let j = jac(-1.0, -k);
        for _ in 0..10 {
            let st = ros34pw2_step(&q, &v, h, Some(&j), |_, q, v| Ok(-q - v * k)).unwrap();
            q = st.q;
            v = st.v;
        }
        let creep = (-1.0f64 / k).exp();
        assert!(
            (q[0] - creep).abs() < 1e-6 && v[0].abs() < 1e-4,
            "q {} v {}",
            q[0],
            v[0]
        );
        let explicit = ros34pw2_step(
            &SVector::<f64, 1>::new(1.0),
            &SVector::<f64, 1>::new(0.0),
            h,
            None,
            |_, q, v| Ok(-q - v * k),
        )
        .unwrap();
        assert!(explicit.v[0].abs() > 1e3);
    }
}

//! NumPy in and out: every array argument is converted to float64 (lists,
//! tuples and integer arrays are accepted), its shape checked against the
//! expected one, with a clear `ShapeError`/`DTypeError` naming the argument.

use crate::errors;
use nalgebra::{SMatrix, SVector, Vector3};
use numpy::ndarray::{ArrayD, IxDyn};
use numpy::{AllowTypeChange, PyArrayDyn, PyArrayLikeDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;

/// A float64 NumPy array returned to Python.
pub type Array<'py> = Bound<'py, PyArrayDyn<f64>>;

/// An argument as float64 values in C order, with its shape.
pub struct Values {
    /// The values, row-major.
    pub data: Vec<f64>,
    /// The shape.
    pub shape: Vec<usize>,
}

/// Converts `obj` to float64 (copy, C order).
pub fn values(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Values> {
    let arr = obj
        .extract::<PyArrayLikeDyn<'_, f64, AllowTypeChange>>()
        .map_err(|_| {
            let ty = obj
                .get_type()
                .name()
                .map(|n| n.to_string())
                .unwrap_or_else(|_| "?".into());
            errors::dtype(format!(
                "{name}: expected an array of real numbers (float64), got {ty}"
            ))
        })?;
    let shape = arr.shape().to_vec();
    let data: Vec<f64> = arr.as_array().iter().copied().collect();
    Ok(Values { data, shape })
}

fn shape_text(shape: &[usize]) -> String {
    let inner: Vec<String> = shape.iter().map(|s| s.to_string()).collect();
    if inner.len() == 1 {
        format!("({},)", inner[0])
    } else {
        format!("({})", inner.join(", "))
    }
}

/// Checks the shape of `v` against `expected` (`None` = any length).
pub fn expect_shape(v: &Values, name: &str, expected: &[Option<usize>]) -> PyResult<()> {
    let ok = v.shape.len() == expected.len()
        && v.shape
            .iter()
            .zip(expected)
            .all(|(s, e)| e.is_none_or(|e| *s == e));
    if ok {
        Ok(())
    } else {
        let want: Vec<String> = expected
            .iter()
            .map(|e| e.map_or("k".to_string(), |e| e.to_string()))
            .collect();
        let want = if want.len() == 1 {
            format!("({},)", want[0])
        } else {
            format!("({})", want.join(", "))
        };
        Err(errors::shape(format!(
            "{name}: expected shape {want}, got {}",
            shape_text(&v.shape)
        )))
    }
}

/// A vector of exactly `N` values.
pub fn vector<const N: usize>(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<SVector<f64, N>> {
    let v = values(obj, name)?;
    expect_shape(&v, name, &[Some(N)])?;
    Ok(SVector::from_column_slice(&v.data))
}

/// A 3-vector.
pub fn vector3(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Vector3<f64>> {
    vector::<3>(obj, name)
}

/// An `R×C` matrix.
pub fn matrix<const R: usize, const C: usize>(
    obj: &Bound<'_, PyAny>,
    name: &str,
) -> PyResult<SMatrix<f64, R, C>> {
    let v = values(obj, name)?;
    expect_shape(&v, name, &[Some(R), Some(C)])?;
    Ok(SMatrix::from_row_slice(&v.data))
}

/// Joint vectors: shape `(N,)` (one, `batch = None`) or `(k, N)` (a batch).
pub struct Rows<const N: usize> {
    /// The rows.
    pub rows: Vec<SVector<f64, N>>,
    /// `Some(k)` for a `(k, N)` input.
    pub batch: Option<usize>,
}

/// Parses joint vectors of length `N`, one or a batch.
pub fn rows<const N: usize>(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Rows<N>> {
    let v = values(obj, name)?;
    let wrong = || {
        errors::shape(format!(
            "{name}: expected shape ({N},) or (k, {N}), got {}",
            shape_text(&v.shape)
        ))
    };
    match v.shape.len() {
        1 => {
            if v.shape[0] != N {
                return Err(wrong());
            }
            Ok(Rows {
                rows: vec![SVector::from_column_slice(&v.data)],
                batch: None,
            })
        }
        2 => {
            if v.shape[1] != N {
                return Err(wrong());
            }
            let rows = v
                .data
                .chunks_exact(N.max(1))
                .take(v.shape[0])
                .map(SVector::from_column_slice)
                .collect();
            Ok(Rows {
                rows,
                batch: Some(v.shape[0]),
            })
        }
        _ => Err(wrong()),
    }
}

/// Checks that every batch argument has the same leading shape as the first.
pub fn same_batch(args: &[(&str, Option<usize>)]) -> PyResult<Option<usize>> {
    let (first_name, first) = args[0];
    for (name, b) in &args[1..] {
        if *b != first {
            let t = |b: Option<usize>| b.map_or("one vector".to_string(), |k| format!("{k} rows"));
            return Err(errors::shape(format!(
                "{name} has {} but {first_name} has {}",
                t(*b),
                t(first)
            )));
        }
    }
    Ok(first)
}

/// Builds a float64 array of `shape` from row-major `data`.
pub fn array<'py>(
    py: Python<'py>,
    shape: &[usize],
    data: Vec<f64>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let a = ArrayD::from_shape_vec(IxDyn(shape), data)
        .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
    Ok(PyArrayDyn::from_owned_array(py, a))
}

/// Stacks per-row outputs of shape `item` into `(k, *item)` for a batch, or
/// `item` for a single input.
pub fn stack<'py>(
    py: Python<'py>,
    batch: Option<usize>,
    item: &[usize],
    data: Vec<f64>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let mut shape = Vec::with_capacity(item.len() + 1);
    if let Some(k) = batch {
        shape.push(k);
    }
    shape.extend_from_slice(item);
    array(py, &shape, data)
}

/// A matrix's values in row-major order.
pub fn row_major<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> Vec<f64> {
    let mut out = Vec::with_capacity(R * C);
    for r in 0..R {
        for c in 0..C {
            out.push(m[(r, c)]);
        }
    }
    out
}

/// The 4×4 homogeneous matrix of a pose, row-major.
pub fn pose_values(p: &eapf_core::Pose<f64>) -> Vec<f64> {
    p.to_homogeneous().iter().flatten().copied().collect()
}

/// A pose from a 4×4 homogeneous matrix (the last row must be `[0, 0, 0, 1]`).
pub fn pose(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<eapf_core::Pose<f64>> {
    let m = matrix::<4, 4>(obj, name)?;
    if !m.iter().all(|x| x.is_finite()) {
        return Err(errors::non_finite(name));
    }
    let last = [m[(3, 0)], m[(3, 1)], m[(3, 2)], m[(3, 3)]];
    if last != [0.0, 0.0, 0.0, 1.0] {
        return Err(errors::out_of_range(format!(
            "{name}: the last row of a homogeneous transform must be [0, 0, 0, 1]"
        )));
    }
    Ok(eapf_core::Pose {
        rot: m.fixed_view::<3, 3>(0, 0).into_owned(),
        pos: Vector3::new(m[(0, 3)], m[(1, 3)], m[(2, 3)]),
    })
}

//! Reading arguments and writing outputs: every pointer access of the crate.
//!
//! Inputs are copied in after NULL, alignment and length checks. Outputs are
//! checked (NULL, alignment, length) when the call starts and written only
//! when the whole call has succeeded: [`Out::ready`] validates a result
//! (finite) without writing it, [`Ready::write`] cannot fail, so a call with
//! several outputs checks them all and then writes them all.
#![allow(unsafe_code)]

use crate::status::{eapf_status_t::*, Res};
use crate::EAPF_DOF;
use eapf_core::Real;
use nalgebra::{SMatrix, SVector, Vector3};

/// NULL gives `EAPF_ERR_NULL`, misalignment `EAPF_ERR_ALIGNMENT`.
pub(crate) fn check_ptr<T>(p: *const T) -> Res<()> {
    if p.is_null() {
        Err(EAPF_ERR_NULL)
    } else if !p.is_aligned() {
        Err(EAPF_ERR_ALIGNMENT)
    } else {
        Ok(())
    }
}

/// Copies `L` elements from `p` (whose stated length is `len`), checking NULL,
/// alignment and length; no check of the values.
pub(crate) fn read_raw<T: Copy + Default, const L: usize>(p: *const T, len: usize) -> Res<[T; L]> {
    check_ptr(p)?;
    if len != L {
        return Err(EAPF_ERR_LENGTH);
    }
    let mut a = [T::default(); L];
    // SAFETY: non-NULL, aligned, and the caller states `len == L` elements.
    unsafe { core::ptr::copy_nonoverlapping(p, a.as_mut_ptr(), L) };
    Ok(a)
}

/// As [`read_raw`], and every element must be finite.
pub(crate) fn read<T: Real, const L: usize>(p: *const T, len: usize) -> Res<[T; L]> {
    let a = read_raw::<T, L>(p, len)?;
    all_finite(&a)?;
    Ok(a)
}

/// `EAPF_ERR_NON_FINITE` unless every value is finite.
pub(crate) fn all_finite<T: Real>(a: &[T]) -> Res<()> {
    if a.iter().all(|x| x.finite()) {
        Ok(())
    } else {
        Err(EAPF_ERR_NON_FINITE)
    }
}

/// A joint vector (7 finite values).
pub(crate) fn read_q<T: Real>(p: *const T, len: usize) -> Res<SVector<T, EAPF_DOF>> {
    Ok(SVector::from(read::<T, EAPF_DOF>(p, len)?))
}

/// A 3-vector (finite).
pub(crate) fn read_v3<T: Real>(p: *const T, len: usize) -> Res<Vector3<T>> {
    Ok(Vector3::from(read::<T, 3>(p, len)?))
}

/// A finite scalar.
pub(crate) fn finite<T: Real>(x: T) -> Res<T> {
    if x.finite() {
        Ok(x)
    } else {
        Err(EAPF_ERR_NON_FINITE)
    }
}

/// `EAPF_ERR_NUMERICAL` unless every value of a result is finite (a
/// non-finite result is never passed on).
pub(crate) fn finite_result<T: Real>(xs: &[T]) -> Res<()> {
    if xs.iter().all(|x| x.finite()) {
        Ok(())
    } else {
        Err(EAPF_ERR_NUMERICAL)
    }
}

/// A checked output array of `L` elements (NULL, alignment and length checked).
pub(crate) struct Out<T, const L: usize>(*mut T);

/// A validated result bound to its output, written by [`Ready::write`].
pub(crate) struct Ready<T, const L: usize>(*mut T, [T; L]);

impl<T: Real, const L: usize> Out<T, L> {
    /// Checks NULL, alignment and the stated length `len == L`.
    pub(crate) fn new(p: *mut T, len: usize) -> Res<Self> {
        check_ptr(p as *const T)?;
        if len != L {
            return Err(EAPF_ERR_LENGTH);
        }
        Ok(Self(p))
    }
    /// The result, if every value is finite (else `EAPF_ERR_NUMERICAL`).
    pub(crate) fn ready(self, v: [T; L]) -> Res<Ready<T, L>> {
        finite_result(&v)?;
        Ok(Ready(self.0, v))
    }
    /// `ready` then `write`: for a call whose only output this is.
    pub(crate) fn put(self, v: [T; L]) -> Res<()> {
        self.ready(v)?.write();
        Ok(())
    }
}

impl<T: Copy, const L: usize> Ready<T, L> {
    /// Writes the `L` values.
    pub(crate) fn write(self) {
        // SAFETY: checked in `Out::new`: non-NULL, aligned, `L` elements.
        unsafe { core::ptr::copy_nonoverlapping(self.1.as_ptr(), self.0, L) };
    }
}

/// An optional output array (NULL means "not wanted").
pub(crate) fn out_opt<T: Real, const L: usize>(p: *mut T, len: usize) -> Res<Option<Out<T, L>>> {
    if p.is_null() {
        Ok(None)
    } else {
        Out::new(p, len).map(Some)
    }
}

/// Validates an optional result (see [`Out::ready`]).
pub(crate) fn ready_opt<T: Real, const L: usize>(
    o: Option<Out<T, L>>,
    v: [T; L],
) -> Res<Option<Ready<T, L>>> {
    o.map(|o| o.ready(v)).transpose()
}

/// Writes an optional validated result.
pub(crate) fn write_opt<T: Copy, const L: usize>(r: Option<Ready<T, L>>) {
    if let Some(r) = r {
        r.write();
    }
}

/// A checked single-value output (a struct, an integer, a handle pointer).
pub(crate) struct OutOne<T>(*mut T);

impl<T> OutOne<T> {
    /// Checks NULL and alignment.
    pub(crate) fn new(p: *mut T) -> Res<Self> {
        check_ptr(p as *const T)?;
        Ok(Self(p))
    }
    /// `None` for NULL (an optional output), else as [`OutOne::new`].
    pub(crate) fn optional(p: *mut T) -> Res<Option<Self>> {
        if p.is_null() {
            Ok(None)
        } else {
            Self::new(p).map(Some)
        }
    }
    /// Writes the value (validated by the caller).
    pub(crate) fn put(self, v: T) {
        // SAFETY: checked in `new`.
        unsafe { self.0.write(v) };
    }
}

/// A read-only reference to a `#[repr(C)]` input struct.
///
/// The struct must hold only plain numbers and [`crate::Code`]s (every bit
/// pattern valid), which is true of every input struct of this ABI.
pub(crate) fn read_struct<T: Copy>(p: *const T) -> Res<T> {
    check_ptr(p)?;
    // SAFETY: non-NULL and aligned; every bit pattern of the struct is valid.
    Ok(unsafe { p.read() })
}

/// Row-major copy of a matrix.
pub(crate) fn row_major<T: Real, const R: usize, const C: usize, const L: usize>(
    m: &SMatrix<T, R, C>,
) -> [T; L] {
    let mut a = [T::zero(); L];
    for (k, x) in a.iter_mut().enumerate() {
        if let Some(v) = m.get((k / C, k % C)) {
            *x = *v;
        }
    }
    a
}

/// A pose as a row-major 4×4 homogeneous transform.
pub(crate) fn pose16<T: Real>(p: &eapf_core::Pose<T>) -> [T; 16] {
    let h = p.to_homogeneous();
    let mut a = [T::zero(); 16];
    for (r, row) in h.iter().enumerate() {
        for (c, v) in row.iter().enumerate() {
            if let Some(x) = a.get_mut(r * 4 + c) {
                *x = *v;
            }
        }
    }
    a
}

/// A C boolean (`uint8_t`: 0 false, anything else true).
pub(crate) fn flag(x: u8) -> bool {
    x != 0
}

/// An `i32` index of the C face (−1 for none).
pub(crate) fn index32(i: usize) -> i32 {
    i32::try_from(i).unwrap_or(-1)
}

/// Copies `rows` rows of `W` values to a caller buffer checked by [`RowsOut::new`].
pub(crate) struct RowsOut<T, const W: usize> {
    p: *mut T,
    capacity_rows: usize,
}

impl<T: Real, const W: usize> RowsOut<T, W> {
    /// An optional row buffer: NULL with length 0 means "not wanted"; else
    /// aligned, `len` a multiple of `W`.
    pub(crate) fn optional(p: *mut T, len: usize) -> Res<Option<Self>> {
        if p.is_null() {
            return if len == 0 {
                Ok(None)
            } else {
                Err(EAPF_ERR_NULL)
            };
        }
        if !(p as *const T).is_aligned() {
            return Err(EAPF_ERR_ALIGNMENT);
        }
        if !len.is_multiple_of(W) {
            return Err(EAPF_ERR_LENGTH);
        }
        Ok(Some(Self {
            p,
            capacity_rows: len / W,
        }))
    }
    /// `EAPF_ERR_CAPACITY` if `n` rows do not fit.
    pub(crate) fn fits(&self, n: usize) -> Res<()> {
        if n > self.capacity_rows {
            Err(EAPF_ERR_CAPACITY)
        } else {
            Ok(())
        }
    }
    /// Writes row `k` (checked to fit and finite by the caller); a `k`
    /// beyond the capacity is ignored.
    pub(crate) fn write_row(&self, k: usize, r: &[T; W]) {
        if k < self.capacity_rows {
            // SAFETY: aligned, non-NULL, and `(k + 1) * W <= capacity_rows * W
            // <= len` elements the caller stated.
            unsafe { core::ptr::copy_nonoverlapping(r.as_ptr(), self.p.add(k * W), W) };
        }
    }
}

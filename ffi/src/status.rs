//! The status every call returns, the ABI version, and the panic boundary.
#![allow(unsafe_code)] // `#[no_mangle]` exports

use crate::code::Code;
use eapf_core::Error;

/// Status of every call. `EAPF_OK` is 0; every `eapf_core::Error` maps to one
/// of the `EAPF_ERR_*` values. Which check wins when several fail: see
/// "Precedence" at the top of this header.
#[repr(u32)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum eapf_status_t {
    /// Success; every output was written.
    EAPF_OK = 0,
    /// A required pointer (handle, input or output) is NULL.
    EAPF_ERR_NULL = 1,
    /// An array length differs from the documented one.
    EAPF_ERR_LENGTH = 2,
    /// A pointer or storage is not aligned for its type.
    EAPF_ERR_ALIGNMENT = 3,
    /// The handle is not a live handle of the expected type and precision
    /// (another type, the other precision, or ended by `_deinit`).
    EAPF_ERR_BAD_HANDLE = 4,
    /// The storage given to `eapf_xxx_init` is smaller than required.
    EAPF_ERR_STORAGE = 5,
    /// An input holds NaN or infinity where a finite value is required.
    EAPF_ERR_NON_FINITE = 6,
    /// A value is outside its documented range, or an enumeration argument
    /// holds a value that names no constant.
    EAPF_ERR_OUT_OF_RANGE = 7,
    /// A fixed capacity is exceeded (a full scene, a result longer than the
    /// caller's buffer).
    EAPF_ERR_CAPACITY = 8,
    /// A link mass is not positive, or beyond `EAPF_MAX_LINK_MASS`.
    EAPF_ERR_MASS = 9,
    /// A link inertia is not symmetric positive definite, violates the
    /// triangle inequality, or is beyond its bound.
    EAPF_ERR_INERTIA = 10,
    /// The mass matrix is not positive definite at this configuration.
    EAPF_ERR_NOT_POSITIVE_DEFINITE = 11,
    /// A computation produced a non-finite value from finite inputs (for
    /// example inputs so large that a result overflows).
    EAPF_ERR_NUMERICAL = 12,
    /// The request cannot be satisfied.
    EAPF_ERR_INFEASIBLE = 13,
    /// The call is not allowed in the handle's state, e.g. `eapf_xxx_free` on
    /// a handle made by `eapf_xxx_init`.
    EAPF_ERR_INVALID_STATE = 14,
    /// A panic was caught (a bug; the handle may hold a partial update).
    EAPF_ERR_PANIC = 15,
    /// An error of a newer core this ABI does not know.
    EAPF_ERR_UNKNOWN = 16,
    /// The planner's start configuration is closer than the collision margin
    /// to an obstacle, the table or the arm itself: refused before planning.
    EAPF_ERR_START_IN_COLLISION = 17,
    /// The goal (configuration, or Cartesian point) is closer than the
    /// collision margin to an obstacle, the table or the arm itself: refused
    /// before planning.
    EAPF_ERR_GOAL_IN_COLLISION = 18,
}
crate::code::c_enum!(eapf_status_t {
    EAPF_OK,
    EAPF_ERR_NULL,
    EAPF_ERR_LENGTH,
    EAPF_ERR_ALIGNMENT,
    EAPF_ERR_BAD_HANDLE,
    EAPF_ERR_STORAGE,
    EAPF_ERR_NON_FINITE,
    EAPF_ERR_OUT_OF_RANGE,
    EAPF_ERR_CAPACITY,
    EAPF_ERR_MASS,
    EAPF_ERR_INERTIA,
    EAPF_ERR_NOT_POSITIVE_DEFINITE,
    EAPF_ERR_NUMERICAL,
    EAPF_ERR_INFEASIBLE,
    EAPF_ERR_INVALID_STATE,
    EAPF_ERR_PANIC,
    EAPF_ERR_UNKNOWN,
    EAPF_ERR_START_IN_COLLISION,
    EAPF_ERR_GOAL_IN_COLLISION,
});

use eapf_status_t::*;

impl From<Error> for eapf_status_t {
    fn from(e: Error) -> Self {
        match e {
            Error::NonFinite(_) => EAPF_ERR_NON_FINITE,
            Error::NegativeMass(_) => EAPF_ERR_MASS,
            Error::InertiaNotPositiveDefinite(_) => EAPF_ERR_INERTIA,
            Error::OutOfRange(_) => EAPF_ERR_OUT_OF_RANGE,
            Error::CapacityExceeded(_) => EAPF_ERR_CAPACITY,
            Error::NotPositiveDefinite => EAPF_ERR_NOT_POSITIVE_DEFINITE,
            Error::NumericalFailure(_) => EAPF_ERR_NUMERICAL,
            Error::Infeasible(_) => EAPF_ERR_INFEASIBLE,
            Error::InvalidState(_) => EAPF_ERR_INVALID_STATE,
            Error::StartInCollision(_) => EAPF_ERR_START_IN_COLLISION,
            Error::GoalInCollision(_) => EAPF_ERR_GOAL_IN_COLLISION,
            _ => EAPF_ERR_UNKNOWN,
        }
    }
}

/// The result type of the implementations behind the exports.
pub(crate) type Res<T> = Result<T, eapf_status_t>;

impl eapf_status_t {
    /// The English description `eapf_status_str` returns.
    pub fn description(self) -> &'static core::ffi::CStr {
        match self {
            EAPF_OK => c"ok",
            EAPF_ERR_NULL => c"NULL pointer",
            EAPF_ERR_LENGTH => c"wrong array length",
            EAPF_ERR_ALIGNMENT => c"misaligned pointer or storage",
            EAPF_ERR_BAD_HANDLE => c"bad handle (wrong type or precision, or ended)",
            EAPF_ERR_STORAGE => c"storage too small",
            EAPF_ERR_NON_FINITE => c"non-finite input",
            EAPF_ERR_OUT_OF_RANGE => c"value out of range",
            EAPF_ERR_CAPACITY => c"capacity exceeded",
            EAPF_ERR_MASS => c"link mass not positive or too large",
            EAPF_ERR_INERTIA => c"link inertia not positive definite or too large",
            EAPF_ERR_NOT_POSITIVE_DEFINITE => c"mass matrix not positive definite",
            EAPF_ERR_NUMERICAL => c"numerical failure",
            EAPF_ERR_INFEASIBLE => c"infeasible",
            EAPF_ERR_INVALID_STATE => c"invalid state",
            EAPF_ERR_PANIC => c"panic caught",
            EAPF_ERR_UNKNOWN => c"unknown core error",
            EAPF_ERR_START_IN_COLLISION => c"start configuration in collision",
            EAPF_ERR_GOAL_IN_COLLISION => c"goal in collision",
        }
    }
}

/// A static, NUL-terminated English description of `status` (any value;
/// one that names no status gives "unknown status"). Never NULL.
#[no_mangle]
pub extern "C" fn eapf_status_str(status: Code<eapf_status_t>) -> *const core::ffi::c_char {
    match status.get() {
        Ok(s) => s.description().as_ptr(),
        Err(_) => c"unknown status".as_ptr(),
    }
}

/// Version of the ABI: `major * 10000 + minor * 100 + patch`. A change of
/// `major` (or, while it is 0, of `minor`) breaks the ABI.
pub const EAPF_ABI_VERSION: u32 = 200;

/// The ABI version the library was built with (`EAPF_ABI_VERSION` of its
/// header); compare it with the header's to detect a mismatched library.
#[no_mangle]
pub extern "C" fn eapf_abi_version() -> u32 {
    EAPF_ABI_VERSION
}

/// Runs an export's body: maps `Err` to its status; with `std`, a panic is
/// caught and reported as `EAPF_ERR_PANIC`.
#[inline]
pub(crate) fn guard<F: FnOnce() -> Res<()>>(f: F) -> eapf_status_t {
    #[cfg(feature = "std")]
    {
        match std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)) {
            Ok(Ok(())) => EAPF_OK,
            Ok(Err(s)) => s,
            Err(_) => EAPF_ERR_PANIC,
        }
    }
    #[cfg(not(feature = "std"))]
    {
        match f() {
            Ok(()) => EAPF_OK,
            Err(s) => s,
        }
    }
}

#[cfg(all(not(feature = "std"), not(feature = "find-panics")))]
extern "C" {
    /// Defined nowhere: the firmware image links only if no panic path survives
    /// (the link-time no-panic check, as in `firmware/`).
    fn eapf_ffi_panic_path_survived() -> !;
}

#[cfg(all(not(feature = "std"), not(test), not(feature = "find-panics")))]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    // SAFETY: never called if the image links (the symbol exists nowhere).
    unsafe { eapf_ffi_panic_path_survived() }
}

#[cfg(all(not(feature = "std"), not(test), feature = "find-panics"))]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    loop {
        core::hint::spin_loop();
    }
}

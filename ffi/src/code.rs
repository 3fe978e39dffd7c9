//! Enumerations across the C ABI.
//!
//! Each enumeration of the C face is a Rust `#[repr(u32)]` enum (the header
//! declares it as a C `enum` with a fixed `uint32_t` underlying type: C gets
//! the constants plus `typedef uint32_t eapf_xxx_t`, C++ and C23 an `enum :
//! uint32_t`), so its size never depends on the compiler. Values coming *from*
//! C are carried as [`Code<E>`], a `u32`: C may pass any number, and a Rust
//! enum holding a value no variant has would be undefined behaviour. The
//! header shows `Code<E>` as `E` (`ffi/gen` renames it).

use crate::status::eapf_status_t;
use core::marker::PhantomData;

/// A C enumeration: its variants and their values.
pub trait CEnum: Copy + 'static {
    /// Every variant.
    const ALL: &'static [Self];
    /// The variant's value.
    fn value(self) -> u32;
}

/// Implements [`CEnum`] for a fieldless `#[repr(u32)]` enum; the exhaustive
/// match fails to compile when a variant is missing from the list.
macro_rules! c_enum {
    ($ty:ident { $($v:ident),+ $(,)? }) => {
        impl $crate::code::CEnum for $ty {
            const ALL: &'static [Self] = &[$($ty::$v),+];
            fn value(self) -> u32 {
                match self {
                    $($ty::$v => $ty::$v as u32),+
                }
            }
        }
    };
}
pub(crate) use c_enum;

/// An enumeration value `E` as it crosses the C ABI: any `uint32_t`, decoded
/// with [`Code::get`].
#[repr(transparent)]
#[derive(Debug, PartialEq, Eq)]
pub struct Code<E>(pub u32, PhantomData<E>);

impl<E> Clone for Code<E> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<E> Copy for Code<E> {}

impl<E: CEnum> Code<E> {
    /// The code of a variant.
    pub fn new(e: E) -> Self {
        Self(e.value(), PhantomData)
    }
    /// Any value, as C may pass it.
    pub fn raw(x: u32) -> Self {
        Self(x, PhantomData)
    }
    /// The variant, or `EAPF_ERR_OUT_OF_RANGE` for a value that names none.
    pub fn get(self) -> Result<E, eapf_status_t> {
        E::ALL
            .iter()
            .copied()
            .find(|e| e.value() == self.0)
            .ok_or(eapf_status_t::EAPF_ERR_OUT_OF_RANGE)
    }
}

impl<E: CEnum> From<E> for Code<E> {
    fn from(e: E) -> Self {
        Self::new(e)
    }
}

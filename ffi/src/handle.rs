//! Handles: opaque C types over tagged slots, in caller storage or on the heap.
//!
//! A C handle type (`eapf_model_t`, …) is a zero-sized marker the C side only
//! sees behind a pointer. The memory behind it is a [`Slot`]: a [`Header`]
//! (type tag and origin) at offset 0, then the value. Every handle of every
//! type starts with the header, so the tag of any live handle can be read
//! through a pointer to any other: a handle of another type or precision is
//! rejected before its value is touched.
//!
//! Ending a handle clears its tag with a volatile store, which the optimiser
//! may not remove even right before the memory is freed (a plain store there
//! is a dead store, and was removed: issue 11).
#![allow(unsafe_code)]

use crate::args::{check_ptr, OutOne};
use crate::status::{eapf_status_t::*, Res};
use core::ffi::c_void;
use core::mem::{align_of, size_of};

/// Where a handle's memory came from.
const IN_CALLER_STORAGE: u32 = 1;
#[cfg(feature = "std")]
const ON_HEAP: u32 = 2;

/// Start of every handle's memory.
#[repr(C)]
pub(crate) struct Header {
    /// [`Handle::TAG`] while the handle lives, 0 once ended.
    tag: u32,
    /// `IN_CALLER_STORAGE` or `ON_HEAP`.
    origin: u32,
}

/// A handle's memory: the header first (offset 0), then the value.
#[repr(C)]
pub(crate) struct Slot<V> {
    header: Header,
    value: V,
}

/// A C handle type and the value behind it.
pub(crate) trait Handle {
    /// What the handle holds.
    type Value;
    /// The type tag (distinct per type and precision, never 0).
    const TAG: u32;
}

/// Implements [`Handle`] for a C handle type: an opaque marker struct,
/// generic over the precision, written out in full where it is declared (so
/// that cbindgen sees it):
///
/// ```ignore
/// pub struct EapfModel<T> {
///     _opaque: [u8; 0],
///     _marker: core::marker::PhantomData<(*mut T, core::marker::PhantomPinned)>,
/// }
/// ```
macro_rules! impl_handle {
    ($name:ident => $value:ident, $tag:expr) => {
        impl<T: $crate::Prec> $crate::handle::Handle for $name<T> {
            type Value = $value<T>;
            const TAG: u32 = $tag | T::TAG;
        }
    };
}
pub(crate) use impl_handle;

fn slot<H: Handle>(p: *mut H) -> Res<*mut Slot<H::Value>> {
    let s = p.cast::<Slot<H::Value>>();
    check_ptr(s as *const Slot<H::Value>)?;
    // Read the tag through a raw pointer: a wrong or ended handle is rejected
    // before a reference to it is formed. Every handle starts with a header.
    // SAFETY: non-NULL and aligned; the caller passes a pointer to a handle
    // (of some type), so at least a header is readable.
    let tag = unsafe { core::ptr::addr_of!((*s).header.tag).read() };
    if tag != H::TAG {
        return Err(EAPF_ERR_BAD_HANDLE);
    }
    Ok(s)
}

/// The value behind a live handle (NULL, alignment and type tag checked).
pub(crate) fn handle<'a, H: Handle>(p: *mut H) -> Res<&'a mut H::Value> {
    let s = slot(p)?;
    // SAFETY: the tag says this is a live `Slot<H::Value>` made by `init_in` or
    // `new_boxed`; the caller uses a handle from one thread at a time.
    Ok(unsafe { &mut (*s).value })
}

/// The value behind a live handle, read only.
pub(crate) fn handle_ref<'a, H: Handle>(p: *const H) -> Res<&'a H::Value> {
    let s = slot(p as *mut H)?;
    // SAFETY: as in `handle`.
    Ok(unsafe { &(*s).value })
}

/// Size and alignment of a handle's storage.
pub(crate) fn storage_of<H: Handle>(size: *mut usize, align: *mut usize) -> Res<()> {
    let s = OutOne::new(size)?;
    let a = OutOne::new(align)?;
    s.put(size_of::<Slot<H::Value>>());
    a.put(align_of::<Slot<H::Value>>());
    Ok(())
}

/// Builds a value with `make` (which validates the other arguments) and moves
/// it into caller storage; the handle goes to `out`. Checked in parameter
/// order: storage, its size, the inputs (`make`), then `out`.
pub(crate) fn init_in<H: Handle>(
    storage: *mut c_void,
    size: usize,
    out: *mut *mut H,
    make: impl FnOnce() -> Res<H::Value>,
) -> Res<()> {
    let p = storage.cast::<Slot<H::Value>>();
    check_ptr(p as *const Slot<H::Value>)?;
    if size < size_of::<Slot<H::Value>>() {
        return Err(EAPF_ERR_STORAGE);
    }
    let value = make()?;
    let out = OutOne::new(out)?;
    let slot = Slot {
        header: Header {
            tag: H::TAG,
            origin: IN_CALLER_STORAGE,
        },
        value,
    };
    // SAFETY: non-NULL, aligned, at least size_of::<Slot<_>>() bytes (checked).
    unsafe { p.write(slot) };
    out.put(p.cast::<H>());
    Ok(())
}

/// Clears the tag of a slot that is being ended, so that it cannot be dropped
/// as a dead store (a volatile store is never removed).
fn clear_tag<V>(s: *mut Slot<V>) {
    // SAFETY: `s` is a live slot (checked by the caller).
    unsafe { core::ptr::addr_of_mut!((*s).header.tag).write_volatile(0) };
    core::sync::atomic::compiler_fence(core::sync::atomic::Ordering::SeqCst);
}

/// Ends a handle made by [`init_in`]: its storage may then be reused.
pub(crate) fn deinit<H: Handle>(p: *mut H) -> Res<()> {
    let s = slot(p)?;
    // SAFETY: a live slot (tag checked).
    if unsafe { (*s).header.origin } != IN_CALLER_STORAGE {
        return Err(EAPF_ERR_INVALID_STATE);
    }
    clear_tag(s);
    Ok(())
}

/// Makes a heap handle: `make` validates the inputs, then `out` is checked.
#[cfg(feature = "std")]
pub(crate) fn new_boxed<H: Handle>(
    out: *mut *mut H,
    make: impl FnOnce() -> Res<H::Value>,
) -> Res<()> {
    let value = make()?;
    let out = OutOne::new(out)?;
    let b = std::boxed::Box::new(Slot {
        header: Header {
            tag: H::TAG,
            origin: ON_HEAP,
        },
        value,
    });
    out.put(std::boxed::Box::into_raw(b).cast::<H>());
    Ok(())
}

/// Frees a heap handle, its tag cleared first.
#[cfg(feature = "std")]
pub(crate) fn free_boxed<H: Handle>(p: *mut H) -> Res<()> {
    let s = slot(p)?;
    // SAFETY: a live slot (tag checked).
    if unsafe { (*s).header.origin } != ON_HEAP {
        return Err(EAPF_ERR_INVALID_STATE);
    }
    clear_tag(s);
    // SAFETY: made by `Box::into_raw` in `new_boxed` (origin), not yet freed (tag).
    drop(unsafe { std::boxed::Box::from_raw(s) });
    Ok(())
}

//! Turning the C arguments of both FMI versions into Rust slices, with a
//! message for NULL (the only unsafe code the versions share).

/// `&[T]` from a C array; `None` if `p` is NULL and `n > 0`.
///
/// # Safety
/// `p` must point to `n` valid `T` (when not NULL).
pub unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts(p, n))
    }
}

/// `&mut [T]` from a C array; `None` if `p` is NULL and `n > 0`.
///
/// # Safety
/// `p` must point to `n` valid, writable `T` (when not NULL).
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts_mut(p, n))
    }
}

/// "NULL pointer for `what`".
pub fn null(what: &str) -> String {
    format!("NULL pointer for {what}")
}

/// Clears the tag at `tag` (an instance's or an FMU state's) just before the
/// memory that holds it is freed, so that a later call with the freed pointer
/// is refused while that memory is not reused (issue 11). The store is
/// volatile: a plain store into memory that is freed next is a dead store,
/// which the optimiser removes (it did in the `eapf-ffi` handles); the fence
/// keeps it before the deallocation.
///
/// # Safety
/// `tag` must point to a live, writable `u64`.
pub unsafe fn clear_tag(tag: *mut u64) {
    tag.write_volatile(0);
    std::sync::atomic::compiler_fence(std::sync::atomic::Ordering::SeqCst);
}

//! What the FMI drivers share: the logger that watches for caught panics,
//! the value references of each model by type, strings from input bytes.

use super::bytes::Bytes;
use eapf_fmu::fmi::table::Fmi3Item;
use eapf_fmu::fmi::variable::BaseType;
use eapf_fmu::fmi::ModelEntry;
use std::cell::Cell;
use std::ffi::{c_char, CStr, CString};

thread_local! {
    static PANICS: Cell<usize> = const { Cell::new(0) };
    static MESSAGES: Cell<usize> = const { Cell::new(0) };
}

/// Records one logged message (a caught panic if it says so).
///
/// # Safety
/// `message` is a NUL-terminated string (or NULL).
pub unsafe fn saw_message(message: *const c_char) {
    MESSAGES.with(|m| m.set(m.get() + 1));
    if !message.is_null()
        && CStr::from_ptr(message)
            .to_string_lossy()
            .contains("panic caught")
    {
        PANICS.with(|p| p.set(p.get() + 1));
    }
}

/// Fails if a panic was caught at the FMI boundary since the last call.
pub fn assert_no_panic(func: &str) {
    let n = PANICS.with(|p| p.replace(0));
    assert_eq!(n, 0, "{func}: a panic reached the FMI boundary");
}

/// Messages logged so far on this thread.
pub fn messages() -> usize {
    MESSAGES.with(|m| m.get())
}

/// A status of the standard (`OK`, `Warning`, `Discard`, `Error`, `Fatal`;
/// FMI 2.0 also `Pending`, never returned here).
pub fn check_status(func: &str, st: i32) -> bool {
    assert!((0..=4).contains(&st), "{func}: status {st}");
    assert_no_panic(func);
    st == 0
}

/// Value references of one base type, each with its number of values.
pub struct Refs {
    /// (value reference, values) per variable or array.
    pub refs: Vec<(u32, usize)>,
}

impl Refs {
    /// The FMI 2.0 scalars of `base` in `e` (one value each).
    pub fn fmi2(e: &ModelEntry, base: BaseType) -> Self {
        let mut refs = Vec::new();
        for v in e.table.variables().iter().filter(|v| v.base() == base) {
            refs.extend(v.vrs().map(|vr| (vr, 1)));
        }
        Self { refs }
    }
    /// The FMI 3.0 items of `base` in `e` (an array: all its values).
    pub fn fmi3(e: &ModelEntry, base: BaseType) -> Self {
        let mut refs = Vec::new();
        for v in e.table.variables().iter().filter(|v| v.base() == base) {
            for vr in v.vrs() {
                match e.table.fmi3_item(vr) {
                    Some(Fmi3Item::Whole(i)) => refs.push((vr, e.table.get(i).len)),
                    Some(Fmi3Item::Element(..)) => refs.push((vr, 1)),
                    None => {}
                }
            }
        }
        Self { refs }
    }
    /// Up to 8 references (an unknown one 1 time in 16) and their value count.
    pub fn pick(&self, b: &mut Bytes) -> (Vec<u32>, usize) {
        let n = b.below(9);
        let mut vrs = Vec::with_capacity(n);
        let mut values = 0;
        for _ in 0..n {
            let k = b.u8();
            if k & 15 == 15 || self.refs.is_empty() {
                vrs.push(b.u32());
                values += 1;
            } else {
                let (vr, len) = self.refs[k as usize % self.refs.len()];
                vrs.push(vr);
                values += len;
            }
        }
        (vrs, values)
    }
}

/// A string from up to 24 input bytes (NULs dropped).
pub fn string(b: &mut Bytes) -> CString {
    let n = b.below(25);
    let bytes: Vec<u8> = (0..n).map(|_| b.u8()).filter(|x| *x != 0).collect();
    CString::new(bytes).expect("no NUL")
}

/// Log categories: the declared ones and, now and then, an unknown one.
pub fn categories(b: &mut Bytes) -> Vec<CString> {
    const KNOWN: [&str; 5] = [
        "logEvents",
        "logStatusWarning",
        "logStatusDiscard",
        "logStatusError",
        "logAll",
    ];
    (0..b.below(4))
        .map(|_| {
            let k = b.below(KNOWN.len() + 1);
            match KNOWN.get(k) {
                Some(c) => CString::new(*c).unwrap(),
                None => string(b),
            }
        })
        .collect()
}

/// Reads every string of a successful get (ASan checks the memory).
///
/// # Safety
/// Each pointer is NULL or a NUL-terminated string.
pub unsafe fn touch_strings(ps: &[*const c_char]) {
    for p in ps {
        assert!(!p.is_null(), "NULL string on OK");
        let _ = CStr::from_ptr(*p).to_bytes().len();
    }
}

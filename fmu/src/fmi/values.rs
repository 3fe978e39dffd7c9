//! The values of one instance: every element of every variable, stored by
//! base type. Models read parameters and inputs and write outputs through
//! their typed handles ([`Values::get`], [`Values::set`]); the layer copies
//! values in and out by slot after its checks.

use super::error::ModelError;
use super::table::VarTable;
use super::variable::{Attributes, Flag, Int, Real, Reals};
use std::ffi::CString;

/// The current values of all variables of one instance.
#[derive(Debug, Clone, PartialEq)]
pub struct Values {
    pub(crate) reals: Vec<f64>,
    pub(crate) ints: Vec<i32>,
    pub(crate) flags: Vec<bool>,
    pub(crate) strings: Vec<CString>,
}

/// A typed handle ([`Real`], [`Reals`], [`Int`], [`Flag`]) and the value it
/// reads and writes.
pub trait Handle: Copy {
    /// What the handle reads and writes (`f64`, `[f64; N]`, `i32`, `bool`).
    type Value;
    /// Reads the value.
    fn read(self, v: &Values) -> Option<Self::Value>;
    /// Writes the value.
    fn write(self, v: &mut Values, x: Self::Value) -> Option<()>;
    /// Value reference (for messages).
    fn value_reference(self) -> u32;
}

impl Handle for Real {
    type Value = f64;
    fn read(self, v: &Values) -> Option<f64> {
        v.reals.get(self.slot).copied()
    }
    fn write(self, v: &mut Values, x: f64) -> Option<()> {
        *v.reals.get_mut(self.slot)? = x;
        Some(())
    }
    fn value_reference(self) -> u32 {
        self.vr
    }
}

impl<const N: usize> Handle for Reals<N> {
    type Value = [f64; N];
    fn read(self, v: &Values) -> Option<[f64; N]> {
        let s = v.reals.get(self.slot..self.slot + N)?;
        let mut out = [0.0; N];
        out.copy_from_slice(s);
        Some(out)
    }
    fn write(self, v: &mut Values, x: [f64; N]) -> Option<()> {
        v.reals
            .get_mut(self.slot..self.slot + N)?
            .copy_from_slice(&x);
        Some(())
    }
    fn value_reference(self) -> u32 {
        self.vr
    }
}

impl Handle for Int {
    type Value = i32;
    fn read(self, v: &Values) -> Option<i32> {
        v.ints.get(self.slot).copied()
    }
    fn write(self, v: &mut Values, x: i32) -> Option<()> {
        *v.ints.get_mut(self.slot)? = x;
        Some(())
    }
    fn value_reference(self) -> u32 {
        self.vr
    }
}

impl Handle for Flag {
    type Value = bool;
    fn read(self, v: &Values) -> Option<bool> {
        v.flags.get(self.slot).copied()
    }
    fn write(self, v: &mut Values, x: bool) -> Option<()> {
        *v.flags.get_mut(self.slot)? = x;
        Some(())
    }
    fn value_reference(self) -> u32 {
        self.vr
    }
}

fn foreign<H: Handle>(h: H) -> ModelError {
    ModelError::new(format!(
        "value reference {} is not a variable of this model (handle of another table)",
        h.value_reference()
    ))
}

impl Values {
    /// Storage for `table`, holding the start values (0, false or "" where a
    /// variable has none).
    pub fn new(table: &VarTable) -> Self {
        let [nr, ni, nb, ns] = table.counts();
        let mut v = Self {
            reals: Vec::with_capacity(nr),
            ints: Vec::with_capacity(ni),
            flags: Vec::with_capacity(nb),
            strings: Vec::with_capacity(ns),
        };
        for var in table.variables() {
            match &var.attributes {
                Attributes::Float64 { start, .. } => match start {
                    Some(s) => v.reals.extend_from_slice(s),
                    None => v.reals.extend(std::iter::repeat_n(0.0, var.len)),
                },
                Attributes::Int32 { start, .. } => match start {
                    Some(s) => v.ints.extend_from_slice(s),
                    None => v.ints.extend(std::iter::repeat_n(0, var.len)),
                },
                Attributes::Boolean { start } => match start {
                    Some(s) => v.flags.extend_from_slice(s),
                    None => v.flags.extend(std::iter::repeat_n(false, var.len)),
                },
                Attributes::String { start } => {
                    for i in 0..var.len {
                        let s = start.as_ref().and_then(|s| s.get(i)).map_or("", |s| s);
                        v.strings
                            .push(CString::new(s.replace('\0', " ")).unwrap_or_default());
                    }
                }
            }
        }
        v
    }

    /// The value behind handle `h`.
    pub fn get<H: Handle>(&self, h: H) -> Result<H::Value, ModelError> {
        h.read(self).ok_or_else(|| foreign(h))
    }

    /// Writes `x` behind handle `h` (no range check: models write outputs).
    pub fn set<H: Handle>(&mut self, h: H, x: H::Value) -> Result<(), ModelError> {
        h.write(self, x).ok_or_else(|| foreign(h))
    }

    /// The String with FMI 2.0 value reference `vr` of `table` ("" if none).
    pub fn string(&self, table: &VarTable, vr: u32) -> &str {
        table
            .scalar(vr)
            .and_then(|(v, e)| self.strings.get(v.slot + e))
            .and_then(|s| s.to_str().ok())
            .unwrap_or("")
    }
}

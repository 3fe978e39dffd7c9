//! A model's variable table: built once from its declarations
//! ([`TableBuilder`]), validated against the rules of FMI 2.0 and 3.0, and
//! the single source of the layer's checks, the value storage and both
//! `modelDescription.xml` files.

use super::variable::{
    Attributes, BaseType, Bounds, Causality, Flag, Initial, Int, Real, Reals, Spec, Start,
    Variability, Variable, TIME_VR,
};
use std::collections::{HashMap, HashSet};

/// Units a table may use, with their SI base-unit exponents `(kg, m, s, rad)`
/// (FMI 2.0 §2.2.2 and FMI 3.0 §2.4.3 `BaseUnit`).
pub const UNITS: &[(&str, [i32; 4])] = &[
    ("rad", [0, 0, 0, 1]),
    ("rad/s", [0, 0, -1, 1]),
    ("rad/s2", [0, 0, -2, 1]),
    ("N.m", [1, 2, -2, 0]),
    ("N.m.s/rad", [1, 2, -1, -1]),
    ("m", [0, 1, 0, 0]),
    ("m/s", [0, 1, -1, 0]),
    ("kg", [1, 0, 0, 0]),
    ("s", [0, 0, 1, 0]),
    ("1/s", [0, 0, -1, 0]),
    ("1/s2", [0, 0, -2, 0]),
    ("1/s3", [0, 0, -3, 0]),
    ("rad.s", [0, 0, 1, 1]),
    ("kg.m2", [1, 2, 0, 0]),
];

/// Collects a model's variables in declaration order, assigning value
/// references (consecutive from 1; `time` is 0) and storage slots, and hands
/// back typed handles. Mistakes (a start value of the wrong type, bounds of
/// the wrong length) are kept and reported by [`VarTable::validate`].
#[derive(Debug)]
pub struct TableBuilder {
    vars: Vec<Variable>,
    next_vr: u32,
    counts: [usize; 4],
    errors: Vec<String>,
}

impl Default for TableBuilder {
    fn default() -> Self {
        Self::new()
    }
}

fn broadcast<T: Clone>(v: Vec<T>, len: usize) -> Option<Vec<T>> {
    match v.len() {
        1 => Some(vec![v[0].clone(); len]),
        n if n == len => Some(v),
        _ => None,
    }
}

impl TableBuilder {
    /// A builder holding `time` (value reference 0, causality independent).
    pub fn new() -> Self {
        let mut b = Self {
            vars: Vec::new(),
            next_vr: TIME_VR,
            counts: [0; 4],
            errors: Vec::new(),
        };
        let time = Spec::new("time", Causality::Independent)
            .unit("s")
            .initial(None)
            .describe("Simulation time");
        b.add(time, BaseType::Float64, 1, false);
        b
    }

    fn add(&mut self, spec: Spec, base: BaseType, len: usize, array: bool) -> (u32, usize) {
        let vr = self.next_vr;
        let slot = self.counts[base.index()];
        self.next_vr += len as u32;
        self.counts[base.index()] += len;
        let mut errors = Vec::new();
        let (default_var, default_init) = match spec.causality {
            Causality::Parameter => (Variability::Fixed, Some(Initial::Exact)),
            Causality::Input | Causality::Independent => (Variability::Continuous, None),
            Causality::Output | Causality::Local => {
                (Variability::Continuous, Some(Initial::Calculated))
            }
        };
        let default_var = match (base, default_var) {
            (BaseType::Float64, v) | (_, v @ (Variability::Fixed | Variability::Tunable)) => v,
            _ => Variability::Discrete,
        };
        let mut start_of = |what: &str, ok: Option<Start>| -> Start {
            match ok {
                Some(s) => s,
                None => {
                    errors.push(format!("start value is not {what}"));
                    Start::None
                }
            }
        };
        let attributes = match base {
            BaseType::Float64 => {
                let start = match spec.start {
                    Start::None => Start::None,
                    Start::Float64(v) => {
                        start_of("one per element", broadcast(v, len).map(Start::Float64))
                    }
                    _ => start_of("a Float64", None),
                };
                let (min, max) = match spec.bounds {
                    Bounds::None => (None, None),
                    Bounds::Float64(r) => {
                        let lo = broadcast(r.iter().map(|b| b.0).collect(), len);
                        let hi = broadcast(r.iter().map(|b| b.1).collect(), len);
                        if lo.is_none() {
                            errors.push("bounds are not one pair or one per element".into());
                        }
                        (lo, hi)
                    }
                    Bounds::Int32(..) => {
                        errors.push("bounds of a Float64 must be Float64".into());
                        (None, None)
                    }
                };
                Attributes::Float64 {
                    start: match start {
                        Start::Float64(v) => Some(v),
                        _ => None,
                    },
                    min,
                    max,
                    unit: spec.unit,
                    nominal: spec.nominal,
                }
            }
            BaseType::Int32 => {
                let start = match spec.start {
                    Start::None => None,
                    Start::Int32(v) => broadcast(v, len),
                    _ => {
                        errors.push("start value is not an Int32".into());
                        None
                    }
                };
                let (min, max) = match spec.bounds {
                    Bounds::None => (None, None),
                    Bounds::Int32(lo, hi) => (Some(lo), Some(hi)),
                    Bounds::Float64(_) => {
                        errors.push("bounds of an Int32 must be Int32".into());
                        (None, None)
                    }
                };
                if spec.unit.is_some() || spec.nominal.is_some() {
                    errors.push("unit and nominal are for Float64 only".into());
                }
                Attributes::Int32 { start, min, max }
            }
            BaseType::Boolean => {
                let start = match spec.start {
                    Start::None => None,
                    Start::Boolean(v) => broadcast(v, len),
                    _ => {
                        errors.push("start value is not a Boolean".into());
                        None
                    }
                };
                if spec.bounds != Bounds::None || spec.unit.is_some() {
                    errors.push("a Boolean has no bounds or unit".into());
                }
                Attributes::Boolean { start }
            }
            BaseType::String => {
                let start = match spec.start {
                    Start::None => None,
                    Start::String(v) => broadcast(v, len),
                    _ => {
                        errors.push("start value is not a String".into());
                        None
                    }
                };
                Attributes::String { start }
            }
        };
        for e in errors {
            self.errors.push(format!("{}: {e}", spec.name));
        }
        self.vars.push(Variable {
            name: spec.name,
            vr,
            len,
            array,
            slot,
            attributes,
            causality: spec.causality,
            variability: spec.variability.unwrap_or(default_var),
            initial: spec.initial.unwrap_or(default_init),
            description: spec.description,
            elements: spec.elements,
            depends_on: spec.depends_on,
            derivative_of: spec.derivative_of,
        });
        (vr, slot)
    }

    /// Adds a scalar Float64.
    pub fn real(&mut self, spec: Spec) -> Real {
        let (vr, slot) = self.add(spec, BaseType::Float64, 1, false);
        Real { vr, slot }
    }
    /// Adds a Float64 array of `N` elements.
    pub fn reals<const N: usize>(&mut self, spec: Spec) -> Reals<N> {
        let (vr, slot) = self.add(spec, BaseType::Float64, N, true);
        Reals { vr, slot }
    }
    /// Adds a scalar Int32.
    pub fn int(&mut self, spec: Spec) -> Int {
        let (vr, slot) = self.add(spec, BaseType::Int32, 1, false);
        Int { vr, slot }
    }
    /// Adds a scalar Boolean.
    pub fn flag(&mut self, spec: Spec) -> Flag {
        let (vr, slot) = self.add(spec, BaseType::Boolean, 1, false);
        Flag { vr, slot }
    }
    /// Adds a scalar String (the models use none; the layer serves the
    /// type). Returns its value reference.
    pub fn string(&mut self, spec: Spec) -> u32 {
        self.add(spec, BaseType::String, 1, false).0
    }

    /// The finished table.
    pub fn finish(self) -> VarTable {
        VarTable::new(self.vars, self.counts, self.errors)
    }
}

/// What an FMI 3.0 value reference names: a whole variable (a scalar or an
/// array) or one element of an array that cannot be an FMI 3.0 array
/// (non-uniform bounds), published as the scalar `name[i]`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fmi3Item {
    /// Variable index in the table.
    Whole(usize),
    /// Variable index and element (0-based).
    Element(usize, usize),
}

/// The variable table of one model.
#[derive(Debug, Clone)]
pub struct VarTable {
    vars: Vec<Variable>,
    counts: [usize; 4],
    errors: Vec<String>,
    /// FMI 2.0 value reference → (variable, element).
    scalars: HashMap<u32, (usize, usize)>,
    /// FMI 3.0 value reference → item.
    fmi3: HashMap<u32, Fmi3Item>,
    /// Variables whose value depends directly on an input.
    input_dependent: Vec<bool>,
    /// (state, derivative) variable indices, in the order of the derivatives.
    states: Vec<(usize, usize)>,
}

impl VarTable {
    fn new(vars: Vec<Variable>, counts: [usize; 4], errors: Vec<String>) -> Self {
        let mut scalars = HashMap::new();
        let mut fmi3 = HashMap::new();
        let mut by_vr = HashMap::new();
        for (i, v) in vars.iter().enumerate() {
            by_vr.insert(v.vr, i);
            for e in 0..v.len {
                scalars.insert(v.vr + e as u32, (i, e));
            }
            if v.array && !v.uniform_bounds() {
                for e in 0..v.len {
                    fmi3.insert(v.vr + e as u32, Fmi3Item::Element(i, e));
                }
            } else {
                fmi3.insert(v.vr, Fmi3Item::Whole(i));
            }
        }
        let inputs: HashSet<u32> = vars
            .iter()
            .filter(|v| v.causality == Causality::Input)
            .map(|v| v.vr)
            .collect();
        let input_dependent = vars
            .iter()
            .map(|v| v.depends_on.iter().any(|d| inputs.contains(d)))
            .collect();
        let states = vars
            .iter()
            .enumerate()
            .filter_map(|(i, v)| v.derivative_of.and_then(|s| by_vr.get(&s).map(|s| (*s, i))))
            .collect();
        Self {
            vars,
            counts,
            errors,
            scalars,
            fmi3,
            input_dependent,
            states,
        }
    }

    /// All variables in declaration order (`time` first).
    pub fn variables(&self) -> &[Variable] {
        &self.vars
    }

    /// Number of stored values per base type.
    pub(crate) fn counts(&self) -> [usize; 4] {
        self.counts
    }

    /// The variable index and element of FMI 2.0 value reference `vr`.
    pub fn scalar_at(&self, vr: u32) -> Option<(usize, usize)> {
        self.scalars.get(&vr).copied()
    }

    /// The variable and element of FMI 2.0 value reference `vr`.
    pub fn scalar(&self, vr: u32) -> Option<(&Variable, usize)> {
        self.scalars.get(&vr).map(|(i, e)| (&self.vars[*i], *e))
    }

    /// What FMI 3.0 value reference `vr` names.
    pub fn fmi3_item(&self, vr: u32) -> Option<Fmi3Item> {
        self.fmi3.get(&vr).copied()
    }

    /// The FMI 3.0 items in declaration order (what the FMI 3.0 XML lists).
    pub fn fmi3_items(&self) -> Vec<Fmi3Item> {
        let mut out = Vec::new();
        for (i, v) in self.vars.iter().enumerate() {
            if v.array && !v.uniform_bounds() {
                out.extend((0..v.len).map(|e| Fmi3Item::Element(i, e)));
            } else {
                out.push(Fmi3Item::Whole(i));
            }
        }
        out
    }

    /// Variable `i`.
    pub fn get(&self, i: usize) -> &Variable {
        &self.vars[i]
    }

    /// Index of the variable whose first value reference is `vr`.
    pub fn index_of_vr(&self, vr: u32) -> Option<usize> {
        self.scalars
            .get(&vr)
            .filter(|(_, e)| *e == 0)
            .map(|(i, _)| *i)
    }

    /// The variable named `name` (arrays by their base name).
    pub fn find(&self, name: &str) -> Option<&Variable> {
        self.vars.iter().find(|v| v.name == name)
    }

    /// Whether variable `i` depends directly on an input, so that setting an
    /// input makes its value stale.
    pub fn input_dependent(&self, i: usize) -> bool {
        self.input_dependent.get(i).copied().unwrap_or(false)
    }

    /// Continuous states as (state variable, derivative variable) indices in
    /// the order of the state vector (the order of the derivatives).
    pub fn states(&self) -> &[(usize, usize)] {
        &self.states
    }

    /// Number of continuous states (elements).
    pub fn state_count(&self) -> usize {
        self.states.iter().map(|(s, _)| self.vars[*s].len).sum()
    }

    /// Checks the rules of FMI 2.0 (§2.2.7) and FMI 3.0 (§2.4.7) on the table:
    /// declaration errors, unique names, exactly one independent `time`,
    /// legal causality/variability/initial combinations, start values
    /// present where required and absent where forbidden, start within
    /// `[min, max]`, declared units, dependencies naming inputs or states,
    /// derivatives of Float64 states of the same length.
    pub fn validate(&self) -> Result<(), String> {
        if let Some(e) = self.errors.first() {
            return Err(e.clone());
        }
        let mut names = HashSet::new();
        let units: HashSet<&str> = UNITS.iter().map(|u| u.0).collect();
        let inputs: HashSet<u32> = self
            .vars
            .iter()
            .filter(|v| v.causality == Causality::Input)
            .map(|v| v.vr)
            .collect();
        let state_vrs: HashSet<u32> = self.vars.iter().filter_map(|v| v.derivative_of).collect();
        let independents = self
            .vars
            .iter()
            .filter(|v| v.causality == Causality::Independent)
            .count();
        if independents != 1
            || self.vars.first().map(|v| (v.vr, v.causality))
                != Some((TIME_VR, Causality::Independent))
        {
            return Err("exactly one independent variable, time, value reference 0".into());
        }
        use Causality as C;
        use Variability as V;
        for v in &self.vars {
            let n = &v.name;
            for e in 0..v.len {
                if !names.insert(v.element_name(e)) {
                    return Err(format!("duplicate variable name {}", v.element_name(e)));
                }
            }
            if v.array && !names.insert(v.name.clone()) {
                return Err(format!("array name {n} clashes with a scalar"));
            }
            let ok = matches!(
                (v.causality, v.variability, v.initial),
                (C::Parameter, V::Fixed | V::Tunable, Some(Initial::Exact))
                    | (C::Input, V::Continuous | V::Discrete, None)
                    | (C::Output | C::Local, V::Continuous | V::Discrete, Some(_))
                    | (C::Independent, V::Continuous, None)
            );
            if !ok {
                return Err(format!("{n}: illegal causality/variability/initial"));
            }
            if v.base() != BaseType::Float64 && v.variability == V::Continuous {
                return Err(format!("{n}: only Float64 variables can be continuous"));
            }
            if v.causality == C::Independent
                && (v.base() != BaseType::Float64 || v.attributes.has_start())
            {
                return Err(format!(
                    "{n}: the independent variable is a Float64 without start"
                ));
            }
            let needs_start = v.causality == C::Input
                || matches!(v.initial, Some(Initial::Exact | Initial::Approx));
            if needs_start && !v.attributes.has_start() {
                return Err(format!("{n}: start value required"));
            }
            if v.initial == Some(Initial::Calculated) && v.attributes.has_start() {
                return Err(format!("{n}: start value forbidden for initial=calculated"));
            }
            match &v.attributes {
                Attributes::Float64 {
                    start,
                    min,
                    max,
                    unit,
                    nominal,
                } => {
                    if let Some(u) = unit {
                        if !units.contains(u) {
                            return Err(format!("{n}: unit {u} not in UNITS"));
                        }
                    }
                    if nominal.is_some_and(|x| !(x.is_finite() && x > 0.0)) {
                        return Err(format!("{n}: nominal must be finite and > 0"));
                    }
                    for e in 0..v.len {
                        let lo = min.as_ref().map_or(f64::NEG_INFINITY, |m| m[e]);
                        let hi = max.as_ref().map_or(f64::INFINITY, |m| m[e]);
                        if lo.is_nan() || hi.is_nan() || lo > hi {
                            return Err(format!("{n}: min > max"));
                        }
                        if let Some(s) = start {
                            if !s[e].is_finite() || s[e] < lo || s[e] > hi {
                                return Err(format!(
                                    "{}: start {} not finite or outside [min, max]",
                                    v.element_name(e),
                                    s[e]
                                ));
                            }
                        }
                    }
                }
                Attributes::Int32 { start, min, max } => {
                    let lo = min.unwrap_or(i32::MIN);
                    let hi = max.unwrap_or(i32::MAX);
                    if lo > hi
                        || start
                            .as_ref()
                            .is_some_and(|s| s.iter().any(|s| *s < lo || *s > hi))
                    {
                        return Err(format!("{n}: bad integer range or start"));
                    }
                }
                _ => {}
            }
            if !v.depends_on.is_empty() && !matches!(v.causality, C::Output | C::Local) {
                return Err(format!("{n}: only outputs and locals declare dependencies"));
            }
            if v.causality == C::Local && v.derivative_of.is_none() && !v.depends_on.is_empty() {
                return Err(format!(
                    "{n}: only state derivatives among locals declare dependencies"
                ));
            }
            if let Some(d) = v
                .depends_on
                .iter()
                .find(|d| !inputs.contains(d) && !state_vrs.contains(d))
            {
                return Err(format!("{n}: dependency {d} is not an input or a state"));
            }
            if let Some(s) = v.derivative_of {
                let Some(state) = self.index_of_vr(s).map(|i| &self.vars[i]) else {
                    return Err(format!("{n}: derivative of unknown value reference {s}"));
                };
                if state.base() != BaseType::Float64
                    || v.base() != BaseType::Float64
                    || state.len != v.len
                    || state.variability != V::Continuous
                    || v.variability != V::Continuous
                {
                    return Err(format!(
                        "{n}: a derivative and its state are continuous Float64 of one length"
                    ));
                }
            }
        }
        Ok(())
    }
}

/// Declares a struct of variable handles and its `declare` function in one
/// place: each field is one variable (name, handle type, declaration), in
/// declaration order (value references follow it); a declaration may name
/// the fields above it (dependencies). Adding a variable is adding one
/// field.
///
/// ```
/// use eapf_fmu::declare_variables;
/// use eapf_fmu::fmi::{Real, Reals, Spec, TableBuilder};
/// declare_variables! {
///     /// Example signals.
///     pub struct Example(t) {
///         /// Input torque, N·m.
///         tau: Reals<2> = t.reals(Spec::input("tau").start(0.0).unit("N.m")),
///         /// Output angle, rad, directly depending on `tau`.
///         q: Real = t.real(Spec::output("q").unit("rad").depends_on([tau.vr()])),
///     }
/// }
/// let mut t = TableBuilder::new();
/// let v = Example::declare(&mut t);
/// assert_eq!((v.tau.vr(), v.q.vr()), (1, 3));
/// ```
#[macro_export]
macro_rules! declare_variables {
    (
        $(#[$meta:meta])*
        $vis:vis struct $name:ident($t:ident $(, $arg:ident : $argty:ty)* $(,)?) {
            $( $(#[$fmeta:meta])* $field:ident : $fty:ty = $init:expr ),* $(,)?
        }
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq)]
        $vis struct $name {
            $( $(#[$fmeta])* pub $field: $fty, )*
        }
        impl $name {
            /// Declares these variables in `t`, in this order, and returns
            /// their handles.
            #[allow(unused_variables)]
            pub fn declare($t: &mut $crate::fmi::table::TableBuilder $(, $arg: $argty)*) -> Self {
                $( let $field: $fty = $init; )*
                Self { $( $field, )* }
            }
        }
    };
}

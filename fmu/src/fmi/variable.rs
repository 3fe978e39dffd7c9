//! Variables as a model declares them: one [`Spec`] per variable, added to a
//! [`super::table::TableBuilder`] that assigns its value reference and storage slot and
//! hands back a typed handle ([`Real`], [`Reals`], [`Int`], [`Flag`]) the
//! model later reads and writes through [`super::values::Values`].
//!
//! One declaration serves both FMI versions: an array (`q`, 7 elements)
//! is one FMI 3.0 `<Float64>` with a `<Dimension>` and the FMI 2.0 scalars
//! `q[1]`…`q[7]` with consecutive value references; the FMI 3.0 array takes
//! the first of them. An array whose elements have different bounds (the
//! joint-limit ranges of `q0`) cannot be one FMI 3.0 array, whose `min` and
//! `max` hold for every element: it stays the scalars `q0[1]`…`q0[7]` in FMI
//! 3.0 too (structured naming allows `[i]` in a scalar's name).
//!
//! Value references are assigned in declaration order from 1 (0 is `time`,
//! the independent variable); nothing else in a model numbers them.

/// Value reference of `time`, the independent variable (always first).
pub const TIME_VR: u32 = 0;

/// The base types this layer serves (FMI 3.0 names; FMI 2.0 `Real`,
/// `Integer`, `Boolean`, `String`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum BaseType {
    /// `fmi2Real` / `fmi3Float64` (f64).
    Float64,
    /// `fmi2Integer` / `fmi3Int32` (i32).
    Int32,
    /// `fmi2Boolean` / `fmi3Boolean`.
    Boolean,
    /// `fmi2String` / `fmi3String`.
    String,
}

impl BaseType {
    /// The FMI 2.0 XML element name.
    pub fn fmi2(self) -> &'static str {
        match self {
            BaseType::Float64 => "Real",
            BaseType::Int32 => "Integer",
            BaseType::Boolean => "Boolean",
            BaseType::String => "String",
        }
    }
    /// The FMI 3.0 XML element name.
    pub fn fmi3(self) -> &'static str {
        match self {
            BaseType::Float64 => "Float64",
            BaseType::Int32 => "Int32",
            BaseType::Boolean => "Boolean",
            BaseType::String => "String",
        }
    }
    /// Index of this type's value storage.
    pub(crate) fn index(self) -> usize {
        self as usize
    }
}

/// Causality (FMI 2.0 §2.2.7, FMI 3.0 §2.4.7.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Set by the importer before initialisation (and, if tunable, later).
    Parameter,
    /// Set by the importer at communication points / in continuous time.
    Input,
    /// Computed by the model.
    Output,
    /// Internal, readable (state derivatives).
    Local,
    /// The independent variable, `time`.
    Independent,
}

impl Causality {
    /// The XML attribute value.
    pub fn xml(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        }
    }
}

/// Variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Fixed after initialisation.
    Fixed,
    /// May change between communication points (tunable parameter).
    Tunable,
    /// Changes only at communication points / events.
    Discrete,
    /// Changes continuously in time.
    Continuous,
}

impl Variability {
    /// The XML attribute value.
    pub fn xml(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// The `initial` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    /// The start value is the value.
    Exact,
    /// The start value is a guess.
    Approx,
    /// Computed during initialisation (no start value).
    Calculated,
}

impl Initial {
    /// The XML attribute value.
    pub fn xml(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        }
    }
}

/// How the FMI 2.0 scalars of an array are described: `"<description>,
/// joint i"`, `", x|y|z"` or `", element i"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Elements {
    /// Element i (1-based).
    Indexed,
    /// One element per joint.
    Joints,
    /// Cartesian components x, y, z.
    Xyz,
}

impl Elements {
    /// The label of element `i` (0-based).
    pub fn label(self, i: usize) -> String {
        match self {
            Elements::Indexed => format!("element {}", i + 1),
            Elements::Joints => format!("joint {}", i + 1),
            Elements::Xyz => ["x", "y", "z"]
                .get(i)
                .map_or_else(|| format!("element {}", i + 1), |c| (*c).to_string()),
        }
    }
}

/// Type-specific attributes, one entry per element where an attribute may
/// differ between elements.
#[derive(Debug, Clone, PartialEq)]
pub enum Attributes {
    /// Float64.
    Float64 {
        /// Start value per element (`None`: no start, `initial="calculated"`).
        start: Option<Vec<f64>>,
        /// Smallest allowed value per element.
        min: Option<Vec<f64>>,
        /// Largest allowed value per element.
        max: Option<Vec<f64>>,
        /// Unit, one of [`super::table::UNITS`].
        unit: Option<&'static str>,
        /// Nominal value (continuous states).
        nominal: Option<f64>,
    },
    /// Int32.
    Int32 {
        /// Start value per element.
        start: Option<Vec<i32>>,
        /// Smallest allowed value.
        min: Option<i32>,
        /// Largest allowed value.
        max: Option<i32>,
    },
    /// Boolean.
    Boolean {
        /// Start value per element.
        start: Option<Vec<bool>>,
    },
    /// String.
    String {
        /// Start value per element.
        start: Option<Vec<String>>,
    },
}

impl Attributes {
    /// The base type.
    pub fn base(&self) -> BaseType {
        match self {
            Attributes::Float64 { .. } => BaseType::Float64,
            Attributes::Int32 { .. } => BaseType::Int32,
            Attributes::Boolean { .. } => BaseType::Boolean,
            Attributes::String { .. } => BaseType::String,
        }
    }
    /// Whether a start value is declared.
    pub fn has_start(&self) -> bool {
        match self {
            Attributes::Float64 { start, .. } => start.is_some(),
            Attributes::Int32 { start, .. } => start.is_some(),
            Attributes::Boolean { start } => start.is_some(),
            Attributes::String { start } => start.is_some(),
        }
    }
}

/// One variable of a table (a scalar or a one-dimensional array).
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Name (an array: without index; FMI 2.0 scalars append `[i]`).
    pub name: String,
    /// Value reference of the first element; element i has `vr + i`.
    pub vr: u32,
    /// Number of elements (1 for a scalar).
    pub len: usize,
    /// Declared as an array (also when `len` is 1).
    pub array: bool,
    /// First slot in the value storage of its base type.
    pub slot: usize,
    /// Type and type-specific attributes.
    pub attributes: Attributes,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// `initial` (`None`: not written, for inputs and `time`).
    pub initial: Option<Initial>,
    /// Description with units and frame.
    pub description: String,
    /// How FMI 2.0 describes the elements of an array.
    pub elements: Elements,
    /// Value references (of variables) this one depends on directly: inputs
    /// for outputs (direct feedthrough), inputs and states for derivatives.
    pub depends_on: Vec<u32>,
    /// For a state derivative: the value reference of the state.
    pub derivative_of: Option<u32>,
}

impl Variable {
    /// The base type.
    pub fn base(&self) -> BaseType {
        self.attributes.base()
    }
    /// Value references of all elements.
    pub fn vrs(&self) -> impl Iterator<Item = u32> + '_ {
        (0..self.len as u32).map(move |i| self.vr + i)
    }
    /// The FMI 2.0 name of element `i` (0-based): `name[i+1]` for arrays,
    /// `der(name[i+1])` for the derivative `der(name)` of an array.
    pub fn element_name(&self, i: usize) -> String {
        if !self.array {
            return self.name.clone();
        }
        match self
            .name
            .strip_prefix("der(")
            .and_then(|n| n.strip_suffix(')'))
        {
            Some(inner) => format!("der({inner}[{}])", i + 1),
            None => format!("{}[{}]", self.name, i + 1),
        }
    }
    /// The FMI 2.0 description of element `i`.
    pub fn element_description(&self, i: usize) -> String {
        if self.array && !self.description.is_empty() {
            format!("{}, {}", self.description, self.elements.label(i))
        } else {
            self.description.clone()
        }
    }
    /// Whether every element has the same bounds, so that the variable can
    /// be one FMI 3.0 array (whose `min`/`max` hold for all elements).
    pub fn uniform_bounds(&self) -> bool {
        match &self.attributes {
            Attributes::Float64 { min, max, .. } => {
                let same = |v: &Option<Vec<f64>>| {
                    v.as_ref()
                        .is_none_or(|v| v.windows(2).all(|w| w[0].to_bits() == w[1].to_bits()))
                };
                same(min) && same(max)
            }
            _ => true,
        }
    }
}

/// A start value: one for all elements or one per element.
#[derive(Debug, Clone, PartialEq)]
pub enum Start {
    /// No start value.
    None,
    /// Float64.
    Float64(Vec<f64>),
    /// Int32.
    Int32(Vec<i32>),
    /// Boolean.
    Boolean(Vec<bool>),
    /// String.
    String(Vec<String>),
}

/// Something [`Spec::start`] accepts.
pub trait IntoStart {
    /// The start value.
    fn into_start(self) -> Start;
}
impl IntoStart for f64 {
    fn into_start(self) -> Start {
        Start::Float64(vec![self])
    }
}
impl<const N: usize> IntoStart for [f64; N] {
    fn into_start(self) -> Start {
        Start::Float64(self.to_vec())
    }
}
impl IntoStart for i32 {
    fn into_start(self) -> Start {
        Start::Int32(vec![self])
    }
}
impl IntoStart for bool {
    fn into_start(self) -> Start {
        Start::Boolean(vec![self])
    }
}
impl IntoStart for &str {
    fn into_start(self) -> Start {
        Start::String(vec![self.to_string()])
    }
}

/// Bounds of a spec.
#[doc(hidden)]
#[derive(Debug, Clone, PartialEq)]
pub enum Bounds {
    /// None.
    None,
    /// Float64 `[lo, hi]`, one pair or one per element.
    Float64(Vec<(f64, f64)>),
    /// Int32 `[lo, hi]`.
    Int32(i32, i32),
}

/// Something [`Spec::range`] accepts (f64 for Float64, i32 for Int32).
pub trait IntoBound: Copy + sealed::Sealed {
    /// `[lo, hi]` as bounds.
    #[doc(hidden)]
    fn bounds(lo: Self, hi: Self) -> BoundsOf;
}

mod sealed {
    pub trait Sealed {}
    impl Sealed for f64 {}
    impl Sealed for i32 {}
}

/// Bounds as [`IntoBound`] makes them (opaque).
#[derive(Debug, Clone, PartialEq)]
pub struct BoundsOf(pub(crate) Bounds);

impl IntoBound for f64 {
    fn bounds(lo: Self, hi: Self) -> BoundsOf {
        BoundsOf(Bounds::Float64(vec![(lo, hi)]))
    }
}
impl IntoBound for i32 {
    fn bounds(lo: Self, hi: Self) -> BoundsOf {
        BoundsOf(Bounds::Int32(lo, hi))
    }
}

/// The declaration of one variable, written where the model declares its
/// variables and added with [`super::table::TableBuilder::real`] etc. The defaults follow
/// the causality: a parameter is `fixed` and `exact`, an input `continuous`
/// (`discrete` unless Float64) with a start value, an output and a local
/// `continuous`/`discrete` and `calculated`.
#[derive(Debug, Clone, PartialEq)]
pub struct Spec {
    pub(crate) name: String,
    pub(crate) causality: Causality,
    pub(crate) variability: Option<Variability>,
    pub(crate) initial: Option<Option<Initial>>,
    pub(crate) start: Start,
    pub(crate) bounds: Bounds,
    pub(crate) unit: Option<&'static str>,
    pub(crate) nominal: Option<f64>,
    pub(crate) description: String,
    pub(crate) elements: Elements,
    pub(crate) depends_on: Vec<u32>,
    pub(crate) derivative_of: Option<u32>,
}

impl Spec {
    pub(crate) fn new(name: impl Into<String>, causality: Causality) -> Self {
        Self {
            name: name.into(),
            causality,
            variability: None,
            initial: None,
            start: Start::None,
            bounds: Bounds::None,
            unit: None,
            nominal: None,
            description: String::new(),
            elements: Elements::Indexed,
            depends_on: Vec::new(),
            derivative_of: None,
        }
    }
    /// A parameter (fixed, exact; needs a start value).
    pub fn parameter(name: impl Into<String>) -> Self {
        Self::new(name, Causality::Parameter)
    }
    /// An input (needs a start value).
    pub fn input(name: impl Into<String>) -> Self {
        Self::new(name, Causality::Input)
    }
    /// An output (calculated).
    pub fn output(name: impl Into<String>) -> Self {
        Self::new(name, Causality::Output)
    }
    /// A local variable (calculated), e.g. a state derivative.
    pub fn local(name: impl Into<String>) -> Self {
        Self::new(name, Causality::Local)
    }
    /// The start value (one for all elements, or one per element).
    pub fn start(mut self, x: impl IntoStart) -> Self {
        self.start = x.into_start();
        self
    }
    /// `[lo, hi]` for every element.
    pub fn range<B: IntoBound>(mut self, lo: B, hi: B) -> Self {
        self.bounds = B::bounds(lo, hi).0;
        self
    }
    /// `[lo, hi]` per element (Float64).
    pub fn ranges(mut self, r: &[(f64, f64)]) -> Self {
        self.bounds = Bounds::Float64(r.to_vec());
        self
    }
    /// The unit (Float64), one of [`super::table::UNITS`].
    pub fn unit(mut self, u: &'static str) -> Self {
        self.unit = Some(u);
        self
    }
    /// The nominal value (Float64; continuous states).
    pub fn nominal(mut self, x: f64) -> Self {
        self.nominal = Some(x);
        self
    }
    /// The description (units and frame).
    pub fn describe(mut self, d: impl Into<String>) -> Self {
        self.description = d.into();
        self
    }
    /// The elements are joints (FMI 2.0 descriptions `", joint i"`).
    pub fn joints(mut self) -> Self {
        self.elements = Elements::Joints;
        self
    }
    /// The elements are x, y, z (FMI 2.0 descriptions `", x"`…).
    pub fn xyz(mut self) -> Self {
        self.elements = Elements::Xyz;
        self
    }
    /// A tunable parameter (may be set between steps).
    pub fn tunable(mut self) -> Self {
        self.variability = Some(Variability::Tunable);
        self
    }
    /// Overrides the variability.
    pub fn variability(mut self, v: Variability) -> Self {
        self.variability = Some(v);
        self
    }
    /// Overrides `initial` (`None`: not written).
    pub fn initial(mut self, i: Option<Initial>) -> Self {
        self.initial = Some(i);
        self
    }
    /// Direct dependencies (value references of variables: inputs, or for
    /// a derivative inputs and states).
    pub fn depends_on(mut self, vrs: impl IntoIterator<Item = u32>) -> Self {
        self.depends_on = vrs.into_iter().collect();
        self
    }
    /// This variable is the time derivative of the state with value
    /// reference `vr` (same length).
    pub fn derivative_of(mut self, vr: u32) -> Self {
        self.derivative_of = Some(vr);
        self
    }
}

/// Handle of a scalar Float64 variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Real {
    pub(crate) vr: u32,
    pub(crate) slot: usize,
}

/// Handle of a Float64 array of `N` elements.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Reals<const N: usize> {
    pub(crate) vr: u32,
    pub(crate) slot: usize,
}

/// Handle of a scalar Int32 variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Int {
    pub(crate) vr: u32,
    pub(crate) slot: usize,
}

/// Handle of a scalar Boolean variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Flag {
    pub(crate) vr: u32,
    pub(crate) slot: usize,
}

macro_rules! vr_of {
    ($($t:ty),*) => {$(
        impl $t {
            /// Value reference (of the first element).
            pub fn vr(self) -> u32 {
                self.vr
            }
        }
    )*};
}
vr_of!(Real, Int, Flag);

impl<const N: usize> Reals<N> {
    /// Value reference of the first element (the FMI 3.0 array's).
    pub fn vr(self) -> u32 {
        self.vr
    }
    /// Value references of all elements (FMI 2.0 scalars).
    pub fn vrs(self) -> impl Iterator<Item = u32> {
        (0..N as u32).map(move |i| self.vr + i)
    }
}

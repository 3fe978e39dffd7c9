//! The trait a model implements to become an FMU ([`Model`]), and the entry
//! a model library hands to the layer ([`ModelEntry`]).

use super::error::ModelError;
use super::state::{Reader, Writer};
use super::table::{TableBuilder, VarTable};
use super::values::Values;
use std::fmt;
use std::sync::OnceLock;

/// The FMI version of an instance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FmiVersion {
    /// FMI 2.0.
    V2 = 0,
    /// FMI 3.0.
    V3 = 1,
}

/// The interface an instance was created for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interface {
    /// Co-simulation: the FMU integrates itself (`DoStep`).
    CoSimulation = 1,
    /// Model exchange: the importer integrates the continuous states.
    ModelExchange = 2,
}

/// `DefaultExperiment` of a model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DefaultExperiment {
    /// Start time, s.
    pub start_time: f64,
    /// Stop time, s.
    pub stop_time: f64,
    /// Communication step importers should use, s.
    pub step_size: f64,
    /// Relative tolerance for a Model Exchange importer's solver.
    pub tolerance: Option<f64>,
}

/// A model. The layer owns the values of every variable the model declares
/// ([`Model::declare`]), runs the FMI state machines and checks every value
/// set (type, causality, variability, NaN, `[min, max]`) before the model
/// sees it, so a model does physics only:
///
/// - [`Model::instantiate`] builds the model from the parameters (when
///   initialisation values are first read, and at the end of
///   initialisation);
/// - [`Model::calculate_outputs`] writes outputs (and state derivatives)
///   from the current state and inputs;
/// - [`Model::do_step`] advances from `t` to `t + h` (co-simulation);
/// - [`Model::set_continuous_states`] / [`Model::set_time`] (model
///   exchange: the importer's solver moves the state);
/// - [`Model::save`] / [`Model::restore`]: the model's own state for FMU
///   states (values only, little-endian).
pub trait Model: Send + Sized + 'static {
    /// The handles [`Model::declare`] returns (one per variable).
    type Vars: Copy + Send + Sync + 'static;
    /// `modelIdentifier`: a C identifier, the name of the shared library.
    const IDENTIFIER: &'static str;
    /// One-line description for `modelDescription.xml`.
    const DESCRIPTION: &'static str;
    /// Whether [`Model::do_step`] leaves every output that does not depend
    /// on the inputs current. If false, the layer recomputes all outputs
    /// (`calculate_outputs`) at the first read after a step, so a model
    /// whose outputs come from one costly evaluation computes it once.
    const STEP_WRITES_OUTPUTS: bool = true;
    /// Whether the model is also a Model Exchange FMU: its continuous
    /// states are the variables its derivatives name (`Spec::derivative_of`).
    const MODEL_EXCHANGE: bool = false;
    /// Declares every variable, once: the table and the handles.
    fn declare(t: &mut TableBuilder) -> Self::Vars;
    /// Default experiment.
    fn default_experiment() -> DefaultExperiment;
    /// Builds the model from the parameters in `values`.
    fn instantiate(vars: &Self::Vars, values: &Values) -> Result<Self, ModelError>;
    /// Writes the outputs (and state derivatives) of the current state and
    /// inputs into `values`.
    fn calculate_outputs(&mut self, values: &mut Values) -> Result<(), ModelError>;
    /// Advances from `t` by `h > 0` (s) under the inputs in `values` and
    /// writes the outputs that do not depend on the inputs (the layer
    /// recomputes the others when they are read; see
    /// [`Model::STEP_WRITES_OUTPUTS`]). On error the instance enters the
    /// error state.
    fn do_step(&mut self, values: &mut Values, t: f64, h: f64) -> Result<(), ModelError>;
    /// The end of initialisation (outputs were computed just before): a
    /// controller freezes its plan. `Some(why)` makes
    /// `ExitInitializationMode` return Warning with that message (the model
    /// runs on in a documented degraded mode).
    fn exit_initialization(&mut self, _values: &mut Values) -> Result<Option<String>, ModelError> {
        Ok(None)
    }
    /// Messages to log as warnings since the last call (drained after every
    /// model call): events that are not errors.
    fn take_messages(&mut self) -> Vec<String> {
        Vec::new()
    }
    /// Appends the model's own state (everything not in `values`).
    fn save(&self, w: &mut Writer);
    /// Rebuilds the model from the parameters in `values` and what
    /// [`Model::save`] wrote (all of it must be read).
    fn restore(vars: &Self::Vars, values: &Values, r: &mut Reader) -> Result<Self, ModelError>;
    /// Model exchange: the importer sets the continuous states (the order of
    /// the table's derivatives).
    fn set_continuous_states(&mut self, _x: &[f64]) -> Result<(), ModelError> {
        Err(ModelError::new("not a Model Exchange model"))
    }
    /// Model exchange: the importer sets the time, s.
    fn set_time(&mut self, _t: f64) -> Result<(), ModelError> {
        Ok(())
    }
    /// Model exchange: nominal values of the continuous states (> 0).
    fn nominals(&self, out: &mut [f64]) {
        out.fill(1.0);
    }
}

/// The object-safe part of [`Model`] the layer calls.
pub trait DynModel: Send {
    /// See [`Model::calculate_outputs`].
    fn calculate_outputs(&mut self, values: &mut Values) -> Result<(), ModelError>;
    /// See [`Model::do_step`].
    fn do_step(&mut self, values: &mut Values, t: f64, h: f64) -> Result<(), ModelError>;
    /// See [`Model::exit_initialization`].
    fn exit_initialization(&mut self, values: &mut Values) -> Result<Option<String>, ModelError>;
    /// See [`Model::take_messages`].
    fn take_messages(&mut self) -> Vec<String>;
    /// See [`Model::save`].
    fn save(&self, w: &mut Writer);
    /// See [`Model::set_continuous_states`].
    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), ModelError>;
    /// See [`Model::set_time`].
    fn set_time(&mut self, t: f64) -> Result<(), ModelError>;
    /// See [`Model::nominals`].
    fn nominals(&self, out: &mut [f64]);
}

impl<M: Model> DynModel for M {
    fn calculate_outputs(&mut self, values: &mut Values) -> Result<(), ModelError> {
        Model::calculate_outputs(self, values)
    }
    fn do_step(&mut self, values: &mut Values, t: f64, h: f64) -> Result<(), ModelError> {
        Model::do_step(self, values, t, h)
    }
    fn exit_initialization(&mut self, values: &mut Values) -> Result<Option<String>, ModelError> {
        Model::exit_initialization(self, values)
    }
    fn take_messages(&mut self) -> Vec<String> {
        Model::take_messages(self)
    }
    fn save(&self, w: &mut Writer) {
        Model::save(self, w)
    }
    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), ModelError> {
        Model::set_continuous_states(self, x)
    }
    fn set_time(&mut self, t: f64) -> Result<(), ModelError> {
        Model::set_time(self, t)
    }
    fn nominals(&self, out: &mut [f64]) {
        Model::nominals(self, out)
    }
}

type BuildFn = dyn Fn(&Values) -> Result<Box<dyn DynModel>, ModelError> + Send + Sync;
type RestoreFn =
    dyn Fn(&Values, &mut Reader) -> Result<Box<dyn DynModel>, ModelError> + Send + Sync;

/// A model as a library registers it with the layer: its table, its
/// description and how to build it. The FMI versions derive their
/// identifiers (GUID, instantiation token) from their XML on first use and
/// keep them here ([`ModelEntry::id`]).
pub struct ModelEntry {
    /// `modelIdentifier`.
    pub identifier: &'static str,
    /// Description.
    pub description: &'static str,
    /// The variable table.
    pub table: VarTable,
    /// Default experiment.
    pub experiment: DefaultExperiment,
    /// Also a Model Exchange FMU.
    pub model_exchange: bool,
    /// See [`Model::STEP_WRITES_OUTPUTS`].
    pub step_writes_outputs: bool,
    build: Box<BuildFn>,
    restore: Box<RestoreFn>,
    ids: [OnceLock<String>; 2],
}

impl ModelEntry {
    /// The entry of model `M`.
    pub fn of<M: Model>() -> Self {
        let mut t = TableBuilder::new();
        let vars = M::declare(&mut t);
        Self {
            identifier: M::IDENTIFIER,
            description: M::DESCRIPTION,
            table: t.finish(),
            experiment: M::default_experiment(),
            model_exchange: M::MODEL_EXCHANGE,
            step_writes_outputs: M::STEP_WRITES_OUTPUTS,
            build: Box::new(move |v| {
                M::instantiate(&vars, v).map(|m| Box::new(m) as Box<dyn DynModel>)
            }),
            restore: Box::new(move |v, r| {
                M::restore(&vars, v, r).map(|m| Box::new(m) as Box<dyn DynModel>)
            }),
            ids: [OnceLock::new(), OnceLock::new()],
        }
    }

    /// Builds the model from `values`.
    pub fn build(&self, values: &Values) -> Result<Box<dyn DynModel>, ModelError> {
        (self.build)(values)
    }

    /// Rebuilds the model from `values` and its saved bytes (all must be read).
    pub fn restore(&self, values: &Values, bytes: &[u8]) -> Result<Box<dyn DynModel>, ModelError> {
        let mut r = Reader::new(bytes);
        let m = (self.restore)(values, &mut r)?;
        if r.remaining() != 0 {
            return Err(ModelError::new(format!(
                "{} state: {} bytes left over",
                self.identifier,
                r.remaining()
            )));
        }
        Ok(m)
    }

    /// The identifier of this model for FMI `version` (GUID, instantiation
    /// token), derived by `derive` once and kept.
    pub fn id(&self, version: FmiVersion, derive: impl FnOnce(&Self) -> String) -> &str {
        self.ids[version as usize].get_or_init(|| derive(self))
    }
}

impl fmt::Debug for ModelEntry {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("ModelEntry")
            .field("identifier", &self.identifier)
            .field("variables", &self.table.variables().len())
            .finish()
    }
}

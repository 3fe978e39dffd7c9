//! One FMU instance, the same for FMI 2.0 and 3.0: its values, its model,
//! and the state machines of co-simulation and model exchange (modelled on
//! modelica/Reference-FMUs; see `shared/notes/fmi.md` §5). Safe Rust: the C
//! glue of each version only turns pointers into slices and calls these
//! methods.
//!
//! Every rejected call returns `Err(message)`; [`Instance::run`] logs it as
//! `"<function>: <message>"` with Error and puts the instance in
//! [`Mode::Error`], where only getters, setting an FMU state, reset and free
//! are accepted (FMI 2.0.5 §2.1.3; FMI 3.0 enters *Terminated* after an
//! error, with the same calls allowed).

use super::logger::{Logger, Status};
use super::model::{DynModel, FmiVersion, Interface, ModelEntry};
use super::state::{self, StateRecord};
use super::table::Fmi3Item;
use super::values::Values;
use super::variable::{Attributes, BaseType, Causality, Variability, Variable, TIME_VR};
use std::ffi::{c_char, CStr, CString};

/// Relative tolerance for comparing a communication point with the FMU's
/// time: `|t - time| <= 1e-9 * max(1, |time|)` (notes §6: never `==` on times).
pub const TIME_TOLERANCE: f64 = 1e-9;

/// States of the state machines. Co-simulation: Instantiated →
/// InitializationMode → StepMode ⇄ … → Terminated. Model exchange:
/// Instantiated → InitializationMode → EventMode ⇄ ContinuousTimeMode →
/// Terminated. Steps are synchronous: FMI 2.0's StepInProgress, StepFailed
/// and StepCanceled never occur; FMI 3.0's event, configuration and
/// intermediate-update modes are not used by co-simulation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// After instantiation or reset.
    Instantiated = 1,
    /// Between Enter- and ExitInitializationMode.
    InitializationMode = 2,
    /// Co-simulation: ready for DoStep (FMI 2.0's StepComplete).
    StepMode = 3,
    /// After Terminate.
    Terminated = 4,
    /// After any call returned Error.
    Error = 5,
    /// Model exchange: event mode.
    EventMode = 6,
    /// Model exchange: continuous-time mode.
    ContinuousTimeMode = 7,
}

impl Mode {
    /// From the byte stored in a serialised state.
    pub fn from_u8(b: u8) -> Option<Self> {
        Some(match b {
            1 => Mode::Instantiated,
            2 => Mode::InitializationMode,
            3 => Mode::StepMode,
            4 => Mode::Terminated,
            5 => Mode::Error,
            6 => Mode::EventMode,
            7 => Mode::ContinuousTimeMode,
            _ => return None,
        })
    }
    fn of_interface(self, i: Interface) -> bool {
        match self {
            Mode::StepMode => i == Interface::CoSimulation,
            Mode::EventMode | Mode::ContinuousTimeMode => i == Interface::ModelExchange,
            _ => true,
        }
    }
}

/// Result of a checked call: `Ok(status)` (OK, Warning or Discard) or an
/// error message.
pub type Outcome = Result<Status, String>;

/// A run of consecutive elements of one variable addressed by one value
/// reference (FMI 2.0: one element; FMI 3.0: a whole array or an element).
#[derive(Debug, Clone, Copy)]
struct Span {
    var: usize,
    first: usize,
    len: usize,
}

/// A validated FMU state, its rebuilt model and its mode, not yet applied.
type Parsed = (StateRecord, Option<Box<dyn DynModel>>, Mode);

/// An FMU instance.
pub struct Instance {
    entry: &'static ModelEntry,
    id: &'static str,
    version: FmiVersion,
    interface: Interface,
    pub(crate) logger: Logger,
    logging_on_at_instantiate: bool,
    values: Values,
    model: Option<Box<dyn DynModel>>,
    /// Every computed value must be recomputed before a read.
    stale_all: bool,
    /// Values that depend directly on inputs must be recomputed before one
    /// of them is read (after an input was set or a step taken).
    stale_dependent: bool,
    mode: Mode,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    tolerance: Option<f64>,
}

fn check_mode(mode: Mode, allowed: &[Mode]) -> Result<(), String> {
    if allowed.contains(&mode) {
        Ok(())
    } else {
        Err(format!(
            "illegal call sequence: not allowed in state {mode:?} (allowed in {allowed:?})"
        ))
    }
}

const STALE_ALL: u8 = 1;
const STALE_DEPENDENT: u8 = 2;

impl Instance {
    /// A new instance of `entry` (identified by `id`, its GUID or token) for
    /// `version` and `interface`, in [`Mode::Instantiated`] with start values.
    pub fn new(
        entry: &'static ModelEntry,
        id: &'static str,
        version: FmiVersion,
        interface: Interface,
        logger: Logger,
    ) -> Self {
        let logging_on_at_instantiate = logger.logging_on;
        Self {
            values: Values::new(&entry.table),
            entry,
            id,
            version,
            interface,
            logger,
            logging_on_at_instantiate,
            model: None,
            stale_all: true,
            stale_dependent: false,
            mode: Mode::Instantiated,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
        }
    }

    /// Current mode.
    pub fn mode(&self) -> Mode {
        self.mode
    }

    /// Current time, s.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The model entry.
    pub fn entry(&self) -> &'static ModelEntry {
        self.entry
    }

    /// The FMI version of this instance.
    pub fn version(&self) -> FmiVersion {
        self.version
    }

    /// The interface of this instance.
    pub fn interface(&self) -> Interface {
        self.interface
    }

    /// Runs `body` as the FMI function `func`: logs the call (logEvents), and
    /// on `Err` logs `"func: message"` as Error and enters the error state.
    pub fn run(&mut self, func: &str, body: impl FnOnce(&mut Self) -> Outcome) -> Status {
        self.logger.log(Status::Ok, func);
        match body(self) {
            Ok(s) => s,
            Err(msg) => self.fail(func, &msg),
        }
    }

    /// Logs `func: msg` as an error and enters the error state.
    pub fn fail(&mut self, func: &str, msg: &str) -> Status {
        self.logger.log(Status::Error, &format!("{func}: {msg}"));
        self.mode = Mode::Error;
        Status::Error
    }

    /// Logs `func: msg` as Discard (without entering the error state).
    pub fn discard(&mut self, func: &str, msg: &str) -> Outcome {
        self.logger.log(Status::Discard, &format!("{func}: {msg}"));
        Ok(Status::Discard)
    }

    /// `SetDebugLogging`.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Outcome {
        self.logger.set(on, categories).map_err(|e| e.0)?;
        Ok(Status::Ok)
    }

    /// `fmi2SetupExperiment`; FMI 3.0 passes the same to
    /// `fmi3EnterInitializationMode`.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Outcome {
        check_mode(self.mode, &[Mode::Instantiated])?;
        if let Some(t) = tolerance {
            if !(t.is_finite() && t > 0.0) {
                return Err(format!("tolerance = {t}, expected finite > 0"));
            }
        }
        if !start.is_finite() {
            return Err(format!("startTime = {start}, expected finite"));
        }
        if let Some(s) = stop {
            if !(s.is_finite() && s >= start) {
                return Err(format!(
                    "stopTime = {s}, expected finite >= startTime {start}"
                ));
            }
        }
        self.tolerance = tolerance;
        self.start_time = start;
        self.stop_time = stop;
        self.set_time_value(start);
        Ok(Status::Ok)
    }

    fn set_time_value(&mut self, t: f64) {
        self.time = t;
        if let Some(x) = self.values.reals.first_mut() {
            *x = t; // `time` is the first Float64 (value reference 0)
        }
    }

    /// `EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Outcome {
        check_mode(self.mode, &[Mode::Instantiated])?;
        self.mode = Mode::InitializationMode;
        self.stale_all = true;
        Ok(Status::Ok)
    }

    /// Rebuilds the model from the current parameters and computes outputs.
    fn rebuild(&mut self) -> Result<(), String> {
        let model = self.entry.build(&self.values).map_err(|e| e.0);
        self.model = Some(model?);
        self.stale_all = true;
        self.refresh()
    }

    /// Recomputes the outputs of the existing model (current inputs).
    fn refresh(&mut self) -> Result<(), String> {
        let Some(model) = self.model.as_mut() else {
            return Err("internal: no model".into());
        };
        let r = model.calculate_outputs(&mut self.values);
        self.drain_messages();
        r.map_err(|e| e.0)?;
        self.stale_all = false;
        self.stale_dependent = false;
        Ok(())
    }

    /// Logs the model's pending messages as warnings.
    fn drain_messages(&mut self) {
        if let Some(m) = self.model.as_mut() {
            for msg in m.take_messages() {
                self.logger.log(Status::Warning, &msg);
            }
        }
    }

    /// `ExitInitializationMode`: builds the model if no value was read, ends
    /// initialisation and returns Warning (with the model's message logged)
    /// when the model runs on in a degraded mode (a failed plan).
    pub fn exit_initialization_mode(&mut self) -> Outcome {
        check_mode(self.mode, &[Mode::InitializationMode])?;
        if self.model.is_none() {
            self.rebuild()?;
        } else if self.stale_all || self.stale_dependent {
            self.refresh()?;
        }
        let r = match self.model.as_mut() {
            Some(m) => m.exit_initialization(&mut self.values),
            None => return Err("internal: no model".into()),
        };
        self.drain_messages();
        let warning = r.map_err(|e| e.0)?;
        self.set_time_value(self.start_time);
        self.mode = match self.interface {
            Interface::CoSimulation => Mode::StepMode,
            Interface::ModelExchange => Mode::EventMode,
        };
        match warning {
            Some(msg) => {
                self.logger.log(Status::Warning, &msg);
                Ok(Status::Warning)
            }
            None => Ok(Status::Ok),
        }
    }

    /// `Terminate`.
    pub fn terminate(&mut self) -> Outcome {
        check_mode(
            self.mode,
            &[Mode::StepMode, Mode::EventMode, Mode::ContinuousTimeMode],
        )?;
        self.mode = Mode::Terminated;
        Ok(Status::Ok)
    }

    /// `Reset`: back to the state right after instantiation, every variable
    /// at its start value, time 0, no experiment, logging as at
    /// instantiation (fmi-standard #191).
    pub fn reset(&mut self) -> Outcome {
        self.values = Values::new(&self.entry.table);
        self.model = None;
        self.stale_all = true;
        self.stale_dependent = false;
        self.mode = Mode::Instantiated;
        self.time = 0.0;
        self.start_time = 0.0;
        self.stop_time = None;
        self.tolerance = None;
        self.logger.reset(self.logging_on_at_instantiate);
        Ok(Status::Ok)
    }

    fn type_name(&self, b: BaseType) -> &'static str {
        match self.version {
            FmiVersion::V2 => b.fmi2(),
            FmiVersion::V3 => b.fmi3(),
        }
    }

    /// The span of `vr` if it names a variable of base type `t`.
    fn span(&self, vr: u32, t: BaseType) -> Result<Span, String> {
        let table = &self.entry.table;
        let unknown = || format!("unknown value reference {vr}");
        let span = match self.version {
            FmiVersion::V2 => {
                let (var, e) = table.scalar_at(vr).ok_or_else(unknown)?;
                Span {
                    var,
                    first: e,
                    len: 1,
                }
            }
            FmiVersion::V3 => match table.fmi3_item(vr).ok_or_else(unknown)? {
                Fmi3Item::Whole(i) => Span {
                    var: i,
                    first: 0,
                    len: table.get(i).len,
                },
                Fmi3Item::Element(i, e) => Span {
                    var: i,
                    first: e,
                    len: 1,
                },
            },
        };
        let v = table.get(span.var);
        if v.base() != t {
            return Err(format!(
                "value reference {vr} ({}) is a {}, not a {}",
                v.name,
                self.type_name(v.base()),
                self.type_name(t)
            ));
        }
        Ok(span)
    }

    /// Resolves all `vrs` and checks that they cover `n_values` elements.
    fn spans(&self, vrs: &[u32], t: BaseType, n_values: usize) -> Result<Vec<Span>, String> {
        let spans = vrs
            .iter()
            .map(|vr| self.span(*vr, t))
            .collect::<Result<Vec<_>, _>>()?;
        let n: usize = spans.iter().map(|s| s.len).sum();
        if n != n_values {
            return Err(format!(
                "nValues = {n_values}, but the value references cover {n} values"
            ));
        }
        Ok(spans)
    }

    fn name_of(&self, s: &Span, k: usize) -> String {
        self.entry.table.get(s.var).element_name(s.first + k)
    }

    /// Whether `v` may be set in the current mode (FMI 2.0 §4.2.4 / §3.2.3,
    /// FMI 3.0 §2.3).
    fn check_settable(&self, v: &Variable) -> Result<(), String> {
        let c = v.causality;
        let ok = match self.mode {
            Mode::Instantiated | Mode::InitializationMode => {
                matches!(c, Causality::Parameter | Causality::Input)
            }
            Mode::StepMode | Mode::EventMode => {
                c == Causality::Input
                    || (c == Causality::Parameter && v.variability == Variability::Tunable)
            }
            Mode::ContinuousTimeMode => {
                c == Causality::Input && v.variability == Variability::Continuous
            }
            m => {
                return Err(format!(
                    "illegal call sequence: variables cannot be set in state {m:?}"
                ))
            }
        };
        if ok {
            return Ok(());
        }
        Err(match (self.mode, c) {
            (Mode::StepMode | Mode::EventMode, Causality::Parameter) => format!(
                "{} is a fixed parameter: it cannot be set after initialisation",
                v.name
            ),
            (Mode::Instantiated | Mode::InitializationMode, _) => format!(
                "{} has causality {}; only parameters and inputs can be set",
                v.name,
                c.xml()
            ),
            (Mode::ContinuousTimeMode, _) => format!(
                "{} is not a continuous-time input; only those can be set in continuous-time mode",
                v.name
            ),
            _ => format!(
                "{} has causality {}; only inputs and tunable parameters can be set",
                v.name,
                c.xml()
            ),
        })
    }

    /// After a successful set: before the end of initialisation a changed
    /// parameter invalidates the model (rebuilt at the next read or at the
    /// end of initialisation) and a changed input the outputs; later an
    /// input makes the input-dependent values stale.
    fn after_set(&mut self, spans: &[Span]) {
        let table = &self.entry.table;
        match self.mode {
            Mode::Instantiated | Mode::InitializationMode => {
                if spans
                    .iter()
                    .any(|s| table.get(s.var).causality == Causality::Parameter)
                {
                    self.model = None;
                }
                self.stale_all = true;
            }
            _ => {
                if spans
                    .iter()
                    .any(|s| table.get(s.var).causality == Causality::Parameter)
                {
                    self.stale_all = true;
                }
                self.stale_dependent = true;
            }
        }
    }

    fn prepare_set(&self, spans: &[Span]) -> Result<(), String> {
        for s in spans {
            self.check_settable(self.entry.table.get(s.var))?;
        }
        Ok(())
    }

    /// Sets Float64 (`Real`) values: all are checked (type, causality,
    /// finite, `[min, max]`) before any is written.
    pub fn set_float64(&mut self, vrs: &[u32], xs: &[f64]) -> Outcome {
        let spans = self.spans(vrs, BaseType::Float64, xs.len())?;
        self.prepare_set(&spans)?;
        let mut k = 0;
        for s in &spans {
            let v = self.entry.table.get(s.var);
            for e in 0..s.len {
                let x = xs[k + e];
                let name = self.name_of(s, e);
                if !x.is_finite() {
                    return Err(format!("{name} = {x}: value must be finite"));
                }
                if let Attributes::Float64 { min, max, unit, .. } = &v.attributes {
                    let i = s.first + e;
                    let lo = min.as_ref().map_or(f64::NEG_INFINITY, |m| m[i]);
                    let hi = max.as_ref().map_or(f64::INFINITY, |m| m[i]);
                    if x < lo || x > hi {
                        return Err(format!(
                            "{name} = {x} {}: outside [{lo}, {hi}]",
                            unit.unwrap_or("")
                        ));
                    }
                }
            }
            k += s.len;
        }
        let mut k = 0;
        for s in &spans {
            let slot = self.entry.table.get(s.var).slot + s.first;
            self.values.reals[slot..slot + s.len].copy_from_slice(&xs[k..k + s.len]);
            k += s.len;
        }
        self.after_set(&spans);
        Ok(Status::Ok)
    }

    /// Sets Int32 (`Integer`) values, checked against `[min, max]`.
    pub fn set_int32(&mut self, vrs: &[u32], xs: &[i32]) -> Outcome {
        let spans = self.spans(vrs, BaseType::Int32, xs.len())?;
        self.prepare_set(&spans)?;
        let mut k = 0;
        for s in &spans {
            if let Attributes::Int32 { min, max, .. } = &self.entry.table.get(s.var).attributes {
                let lo = min.unwrap_or(i32::MIN);
                let hi = max.unwrap_or(i32::MAX);
                for e in 0..s.len {
                    let x = xs[k + e];
                    if x < lo || x > hi {
                        return Err(format!(
                            "{} = {x}: outside [{lo}, {hi}]",
                            self.name_of(s, e)
                        ));
                    }
                }
            }
            k += s.len;
        }
        let mut k = 0;
        for s in &spans {
            let slot = self.entry.table.get(s.var).slot + s.first;
            self.values.ints[slot..slot + s.len].copy_from_slice(&xs[k..k + s.len]);
            k += s.len;
        }
        self.after_set(&spans);
        Ok(Status::Ok)
    }

    /// Sets Boolean values.
    pub fn set_boolean(&mut self, vrs: &[u32], xs: &[bool]) -> Outcome {
        let spans = self.spans(vrs, BaseType::Boolean, xs.len())?;
        self.prepare_set(&spans)?;
        let mut k = 0;
        for s in &spans {
            let slot = self.entry.table.get(s.var).slot + s.first;
            self.values.flags[slot..slot + s.len].copy_from_slice(&xs[k..k + s.len]);
            k += s.len;
        }
        self.after_set(&spans);
        Ok(Status::Ok)
    }

    /// Sets String values (a NULL string is refused).
    pub fn set_string(&mut self, vrs: &[u32], xs: &[Option<&CStr>]) -> Outcome {
        let spans = self.spans(vrs, BaseType::String, xs.len())?;
        self.prepare_set(&spans)?;
        let mut k = 0;
        for s in &spans {
            for e in 0..s.len {
                if xs[k + e].is_none() {
                    return Err(format!("{}: NULL string", self.name_of(s, e)));
                }
            }
            k += s.len;
        }
        let mut k = 0;
        for s in &spans {
            let slot = self.entry.table.get(s.var).slot + s.first;
            for e in 0..s.len {
                self.values.strings[slot + e] = xs[k + e].map(CString::from).unwrap_or_default();
            }
            k += s.len;
        }
        self.after_set(&spans);
        Ok(Status::Ok)
    }

    /// Before a read of `spans`: in initialisation mode build the model if
    /// needed; recompute stale values. FMI 3.0 also answers in
    /// Instantiated, with start values only.
    fn before_get(&mut self, spans: &[Span]) -> Result<(), String> {
        let mut allowed = vec![
            Mode::InitializationMode,
            Mode::StepMode,
            Mode::EventMode,
            Mode::ContinuousTimeMode,
            Mode::Terminated,
            Mode::Error,
        ];
        if self.version == FmiVersion::V3 {
            allowed.push(Mode::Instantiated);
        }
        check_mode(self.mode, &allowed)?;
        let table = &self.entry.table;
        match self.mode {
            Mode::Instantiated => {
                if let Some(s) = spans.iter().find(|s| {
                    let v = table.get(s.var);
                    !v.attributes.has_start() && v.vr != TIME_VR
                }) {
                    return Err(format!(
                        "{} has no value before initialisation mode (initial=calculated)",
                        table.get(s.var).name
                    ));
                }
            }
            Mode::InitializationMode if self.model.is_none() => self.rebuild()?,
            Mode::Error => {}
            _ if self.model.is_some() => {
                let dependent =
                    self.stale_dependent && spans.iter().any(|s| table.input_dependent(s.var));
                if self.stale_all || dependent {
                    self.refresh()?;
                }
            }
            _ => {}
        }
        Ok(())
    }

    fn read<T: Copy>(
        &mut self,
        vrs: &[u32],
        t: BaseType,
        out: &mut [T],
        store: impl Fn(&Values) -> &[T],
    ) -> Outcome {
        let spans = self.spans(vrs, t, out.len())?;
        self.before_get(&spans)?;
        let src = store(&self.values);
        let mut k = 0;
        for s in &spans {
            let slot = self.entry.table.get(s.var).slot + s.first;
            out[k..k + s.len].copy_from_slice(&src[slot..slot + s.len]);
            k += s.len;
        }
        Ok(Status::Ok)
    }

    /// Gets Float64 (`Real`) values.
    pub fn get_float64(&mut self, vrs: &[u32], out: &mut [f64]) -> Outcome {
        self.read(vrs, BaseType::Float64, out, |v| &v.reals)
    }

    /// Gets Int32 (`Integer`) values.
    pub fn get_int32(&mut self, vrs: &[u32], out: &mut [i32]) -> Outcome {
        self.read(vrs, BaseType::Int32, out, |v| &v.ints)
    }

    /// Gets Boolean values.
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Outcome {
        self.read(vrs, BaseType::Boolean, out, |v| &v.flags)
    }

    /// Gets String values as pointers into the instance's storage, valid
    /// until the next call that changes strings, a reset or free.
    pub fn get_string_ptrs(&mut self, vrs: &[u32], out: &mut [*const c_char]) -> Outcome {
        let spans = self.spans(vrs, BaseType::String, out.len())?;
        self.before_get(&spans)?;
        let mut k = 0;
        for s in &spans {
            let slot = self.entry.table.get(s.var).slot + s.first;
            for e in 0..s.len {
                out[k + e] = self.values.strings[slot + e].as_ptr();
            }
            k += s.len;
        }
        Ok(Status::Ok)
    }

    /// `DoStep` from communication point `t` by `h` seconds (co-simulation).
    pub fn do_step(&mut self, t: f64, h: f64) -> Outcome {
        if self.interface != Interface::CoSimulation {
            return Err("not a co-simulation instance".into());
        }
        check_mode(self.mode, &[Mode::StepMode])?;
        if !(h.is_finite() && h > 0.0) {
            return Err(format!("communicationStepSize = {h}, expected finite > 0"));
        }
        let tol = TIME_TOLERANCE * self.time.abs().max(1.0);
        if !t.is_finite() || (t - self.time).abs() > tol {
            return Err(format!(
                "currentCommunicationPoint = {t:.17}, expected the FMU's time {:.17} (relative tolerance {TIME_TOLERANCE})",
                self.time
            ));
        }
        if let Some(stop) = self.stop_time {
            if t + h > stop + TIME_TOLERANCE * stop.abs().max(1.0) {
                return Err(format!("step to {} passes stopTime {stop}", t + h));
            }
        }
        let model = self
            .model
            .as_mut()
            .ok_or("internal: no model in step mode")?;
        // The master's `t` is the time base (resync, notes §6).
        let r = model.do_step(&mut self.values, t, h);
        self.drain_messages();
        r.map_err(|e| format!("model step from t = {t} by {h} s failed: {e}"))?;
        self.set_time_value(t + h);
        // Values depending on inputs are computed when read, from the
        // inputs the master sets next (all values, for a model whose step
        // does not write its outputs).
        self.stale_dependent = true;
        self.stale_all = !self.entry.step_writes_outputs;
        Ok(Status::Ok)
    }

    /// The time of the last completed step (`LastSuccessfulTime`).
    pub fn last_successful_time(&self) -> f64 {
        self.time
    }

    fn require_me(&self) -> Result<(), String> {
        if self.interface == Interface::ModelExchange {
            Ok(())
        } else {
            Err("only for model exchange (this is a co-simulation instance)".into())
        }
    }

    /// Model exchange: `EnterEventMode` (from continuous-time mode).
    pub fn enter_event_mode(&mut self) -> Outcome {
        self.require_me()?;
        check_mode(self.mode, &[Mode::ContinuousTimeMode, Mode::EventMode])?;
        self.mode = Mode::EventMode;
        Ok(Status::Ok)
    }

    /// Model exchange: `NewDiscreteStates` / `UpdateDiscreteStates`: the
    /// plant has no discrete states or events, so nothing changes.
    pub fn update_discrete_states(&mut self) -> Outcome {
        self.require_me()?;
        check_mode(self.mode, &[Mode::EventMode])?;
        Ok(Status::Ok)
    }

    /// Model exchange: `EnterContinuousTimeMode`.
    pub fn enter_continuous_time_mode(&mut self) -> Outcome {
        self.require_me()?;
        check_mode(self.mode, &[Mode::EventMode])?;
        self.mode = Mode::ContinuousTimeMode;
        Ok(Status::Ok)
    }

    /// Model exchange: `CompletedIntegratorStep`: no step events.
    pub fn completed_integrator_step(&mut self) -> Outcome {
        self.require_me()?;
        check_mode(self.mode, &[Mode::ContinuousTimeMode])?;
        Ok(Status::Ok)
    }

    /// Model exchange: `SetTime` (any finite time; see the note on stopTime).
    pub fn set_time(&mut self, t: f64) -> Outcome {
        self.require_me()?;
        check_mode(self.mode, &[Mode::EventMode, Mode::ContinuousTimeMode])?;
        if !t.is_finite() {
            return Err(format!("time = {t}, expected finite"));
        }
        // No stopTime check: variable-step solvers (CVODE) evaluate the
        // right-hand side slightly past the end of the interval they were
        // asked for and interpolate back; the plant's equations hold there.
        let model = self.model.as_mut().ok_or("internal: no model")?;
        model.set_time(t).map_err(|e| e.0)?;
        self.set_time_value(t);
        self.stale_all = true;
        Ok(Status::Ok)
    }

    fn state_count(&self) -> usize {
        self.entry.table.state_count()
    }

    fn check_state_len(&self, n: usize) -> Result<(), String> {
        if n == self.state_count() {
            Ok(())
        } else {
            Err(format!(
                "nContinuousStates = {n}, the model has {}",
                self.state_count()
            ))
        }
    }

    /// Model exchange: `SetContinuousStates` (finite values, the order of
    /// the derivatives in the model structure).
    pub fn set_continuous_states(&mut self, x: &[f64]) -> Outcome {
        self.require_me()?;
        check_mode(self.mode, &[Mode::ContinuousTimeMode])?;
        self.check_state_len(x.len())?;
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return Err(format!("continuous state {i} = {}: must be finite", x[i]));
        }
        let model = self.model.as_mut().ok_or("internal: no model")?;
        model.set_continuous_states(x).map_err(|e| e.0)?;
        let table = &self.entry.table;
        let mut k = 0;
        for (s, _) in table.states() {
            let v = table.get(*s);
            self.values.reals[v.slot..v.slot + v.len].copy_from_slice(&x[k..k + v.len]);
            k += v.len;
        }
        self.stale_all = true;
        Ok(Status::Ok)
    }

    fn me_read(&mut self, n: usize) -> Result<(), String> {
        self.require_me()?;
        check_mode(
            self.mode,
            &[
                Mode::InitializationMode,
                Mode::EventMode,
                Mode::ContinuousTimeMode,
                Mode::Terminated,
                Mode::Error,
            ],
        )?;
        self.check_state_len(n)?;
        match self.mode {
            Mode::InitializationMode if self.model.is_none() => self.rebuild(),
            Mode::Error => Ok(()),
            _ if self.stale_all || self.stale_dependent => self.refresh(),
            _ => Ok(()),
        }
    }

    fn copy_states(&self, out: &mut [f64], derivative: bool) {
        let table = &self.entry.table;
        let mut k = 0;
        for (s, d) in table.states() {
            let v = table.get(if derivative { *d } else { *s });
            out[k..k + v.len].copy_from_slice(&self.values.reals[v.slot..v.slot + v.len]);
            k += v.len;
        }
    }

    /// Model exchange: `GetDerivatives` / `GetContinuousStateDerivatives`.
    pub fn get_derivatives(&mut self, out: &mut [f64]) -> Outcome {
        self.me_read(out.len())?;
        self.copy_states(out, true);
        Ok(Status::Ok)
    }

    /// Model exchange: `GetContinuousStates`.
    pub fn get_continuous_states(&mut self, out: &mut [f64]) -> Outcome {
        self.me_read(out.len())?;
        self.copy_states(out, false);
        Ok(Status::Ok)
    }

    /// Model exchange: `GetNominalsOfContinuousStates`.
    pub fn get_nominals(&mut self, out: &mut [f64]) -> Outcome {
        self.require_me()?;
        check_mode(
            self.mode,
            &[
                Mode::Instantiated,
                Mode::InitializationMode,
                Mode::EventMode,
                Mode::ContinuousTimeMode,
                Mode::Terminated,
                Mode::Error,
            ],
        )?;
        self.check_state_len(out.len())?;
        match &self.model {
            Some(m) => m.nominals(out),
            None => {
                // Before the model exists: the declared nominals.
                let table = &self.entry.table;
                let mut k = 0;
                for (s, _) in table.states() {
                    let v = table.get(*s);
                    let nominal = match &v.attributes {
                        Attributes::Float64 { nominal, .. } => nominal.unwrap_or(1.0),
                        _ => 1.0,
                    };
                    out[k..k + v.len].fill(nominal);
                    k += v.len;
                }
            }
        }
        Ok(Status::Ok)
    }

    /// Model exchange: `GetEventIndicators` (the plant has none).
    pub fn get_event_indicators(&mut self, n: usize) -> Outcome {
        self.require_me()?;
        check_mode(
            self.mode,
            &[
                Mode::InitializationMode,
                Mode::EventMode,
                Mode::ContinuousTimeMode,
                Mode::Terminated,
                Mode::Error,
            ],
        )?;
        if n != 0 {
            return Err(format!("nEventIndicators = {n}, the model has 0"));
        }
        Ok(Status::Ok)
    }

    /// `GetFMUstate`: a serialised snapshot of everything.
    pub fn snapshot(&self) -> Result<Vec<u8>, String> {
        check_mode(
            self.mode,
            &[
                Mode::Instantiated,
                Mode::InitializationMode,
                Mode::StepMode,
                Mode::EventMode,
                Mode::ContinuousTimeMode,
                Mode::Terminated,
            ],
        )?;
        let model = self.model.as_ref().map(|m| {
            let mut w = state::Writer::default();
            m.save(&mut w);
            w.0
        });
        let stale =
            ((self.stale_all as u8) * STALE_ALL) | ((self.stale_dependent as u8) * STALE_DEPENDENT);
        Ok(state::encode(&StateRecord {
            identifier: self.entry.identifier.to_string(),
            id: self.id.to_string(),
            interface: self.interface as u8,
            mode: self.mode as u8,
            stale,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            tolerance: self.tolerance,
            values: self.values.clone(),
            model,
        }))
    }

    /// Parses and validates `bytes` as a state of this model and interface
    /// (everything, including rebuilding the model), without applying it.
    fn parse(&self, bytes: &[u8]) -> Result<Parsed, String> {
        let rec = state::decode(bytes, self.entry.identifier, self.id, &self.values)?;
        if rec.interface != self.interface as u8 {
            return Err(format!(
                "FMU state of interface {}, this instance is {:?}",
                rec.interface, self.interface
            ));
        }
        let mode = Mode::from_u8(rec.mode)
            .filter(|m| m.of_interface(self.interface) && *m != Mode::Error)
            .ok_or("bad mode in FMU state")?;
        if rec.stale > (STALE_ALL | STALE_DEPENDENT) {
            return Err("bad flags in FMU state".into());
        }
        self.check_state_reals(&rec.values)?;
        let model = match &rec.model {
            Some(b) => Some(self.entry.restore(&rec.values, b).map_err(|e| e.0)?),
            None => None,
        };
        if model.is_none() && !matches!(mode, Mode::Instantiated | Mode::InitializationMode) {
            return Err("FMU state after initialisation without model state".into());
        }
        Ok((rec, model, mode))
    }

    /// The Float64 values of a state are finite, and those the importer
    /// writes (parameters, inputs) obey the `[min, max]` that `set_float64`
    /// enforces. A state is only ever made from such values, so anything
    /// else is a corrupted or forged state (found by the `fmu_state` fuzz
    /// target: a NaN parameter was restored and read back on OK).
    fn check_state_reals(&self, values: &Values) -> Result<(), String> {
        for v in self.entry.table.variables() {
            let Attributes::Float64 { min, max, .. } = &v.attributes else {
                continue;
            };
            for e in 0..v.len {
                let x = values.reals[v.slot + e];
                let settable = matches!(v.causality, Causality::Parameter | Causality::Input);
                let lo = min
                    .as_ref()
                    .filter(|_| settable)
                    .map_or(f64::NEG_INFINITY, |m| m[e]);
                let hi = max
                    .as_ref()
                    .filter(|_| settable)
                    .map_or(f64::INFINITY, |m| m[e]);
                if !x.is_finite() || x < lo || x > hi {
                    return Err(format!(
                        "FMU state: {} = {x} is not a value of the variable (finite, in [{lo}, {hi}])",
                        v.name
                    ));
                }
            }
        }
        Ok(())
    }

    /// Validates serialised bytes (`DeserializeFMUState`).
    pub fn validate_state(&self, bytes: &[u8]) -> Result<(), String> {
        self.parse(bytes).map(|_| ())
    }

    /// `SetFMUstate`: restores a snapshot after validating all of it; on
    /// error nothing changes (except that the layer then enters the error
    /// state).
    pub fn restore(&mut self, bytes: &[u8]) -> Outcome {
        let (rec, model, mode) = self.parse(bytes)?;
        self.values = rec.values;
        self.model = model;
        self.mode = mode;
        self.time = rec.time;
        self.start_time = rec.start_time;
        self.stop_time = rec.stop_time;
        self.tolerance = rec.tolerance;
        self.stale_all = rec.stale & STALE_ALL != 0;
        self.stale_dependent = rec.stale & STALE_DEPENDENT != 0;
        Ok(Status::Ok)
    }
}

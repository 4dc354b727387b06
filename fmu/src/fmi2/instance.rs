//! One FMU instance: the state machine, the value table and the model behind it.
//! Everything here is safe Rust; [`super::exports`] only converts C arguments.

use super::logger::{Category, Logger};
use super::state::{Func, State};
use super::types::Fmi2Status;
use crate::meta::info::ModelInfo;
use crate::meta::types::{Causality, TextFormat, Value, VarType, Variability, Vr};
use crate::meta::variable::Variable;
use crate::model::{Context, Log, Model, ModelError};
use crate::models::fuzzy_controller::FclError;
use crate::registry::Prototype;
use crate::values::{SnapValue, Values};
use serde::{Deserialize, Serialize};
use std::ffi::CString;

/// Marks a live instance, so that a stale or foreign handle is refused.
pub const MAGIC: u64 = 0x574d_5246_4d55_3201;

/// A failed call: the status to return and the reason to log.
#[derive(Debug)]
pub struct Fail {
    /// `fmi2Warning`, `fmi2Discard`, `fmi2Error` or `fmi2Fatal`.
    pub status: Fmi2Status,
    /// Why.
    pub msg: String,
}

impl Fail {
    /// An `fmi2Error` with `msg`.
    pub fn error(msg: impl Into<String>) -> Self {
        Fail {
            status: Fmi2Status::Error,
            msg: msg.into(),
        }
    }
}

impl From<ModelError> for Fail {
    fn from(e: ModelError) -> Self {
        match e {
            ModelError::Discard(m) => Fail {
                status: Fmi2Status::Discard,
                msg: m,
            },
            ModelError::Error(m) => Fail::error(m),
        }
    }
}

/// The outcome of an instance call.
pub type CallResult = Result<Fmi2Status, Fail>;

/// A saved FMU state (`fmi2FMUstate` points at one of these).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Snapshot {
    guid: String,
    state: State,
    time: u64,
    start_time: u64,
    stop_time: Option<u64>,
    last_successful_time: u64,
    dirty: bool,
    values: Vec<SnapValue>,
    model: serde_json::Value,
}

/// The bytes every serialized state starts with.
const STATE_MAGIC: &[u8] = b"WMR-FMI2-STATE-1\n";

/// Why a state cannot be serialized or deserialized.
#[derive(Debug, thiserror::Error)]
pub enum SerializeError {
    /// Serialization failed.
    #[error("cannot serialize: {0}")]
    Write(serde_json::Error),
    /// The bytes do not start with this FMU's header.
    #[error("not a serialized state of this FMU (wrong header)")]
    Header,
    /// The bytes after the header are not a state.
    #[error("corrupt serialized state: {0}")]
    Corrupt(serde_json::Error),
}

impl Snapshot {
    /// The serialized form: a magic line, then JSON.
    pub fn to_bytes(&self) -> Result<Vec<u8>, SerializeError> {
        let mut out = STATE_MAGIC.to_vec();
        serde_json::to_writer(&mut out, self).map_err(SerializeError::Write)?;
        Ok(out)
    }

    /// Parses bytes written by [`Snapshot::to_bytes`].
    pub fn from_bytes(bytes: &[u8]) -> Result<Snapshot, SerializeError> {
        let body = bytes
            .strip_prefix(STATE_MAGIC)
            .ok_or(SerializeError::Header)?;
        serde_json::from_slice(body).map_err(SerializeError::Corrupt)
    }
}

/// The check that compares communication points: masters accumulate times with
/// rounding, so equal means equal within a few ULPs of the larger magnitude.
pub fn same_time(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0)
}

/// One FMU instance.
pub struct Instance {
    /// [`MAGIC`] while alive.
    pub magic: u64,
    name: String,
    proto: Prototype,
    guid: String,
    ctx: Context,
    model: Box<dyn Model>,
    values: Values,
    state: State,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    last_successful_time: f64,
    dirty: bool,
    /// The master's logger.
    pub logger: Logger,
    strings: Vec<CString>,
    log: Log,
    /// The current call with its arguments (`fmi2DoStep(t=0, h=0.05)`), logged by
    /// [`Instance::finish`] with the status the call really returns.
    call: Option<String>,
    /// Real inputs, checked for NaN/inf before every step.
    real_inputs: Vec<Vr>,
    /// Real inputs and parameters, checked at fmi2ExitInitializationMode.
    real_settable: Vec<Vr>,
}

impl Instance {
    /// A new instance in state `instantiated`.
    pub fn new(
        name: &str,
        proto: impl Into<Prototype>,
        ctx: Context,
        logger: Logger,
    ) -> Result<Self, FclError> {
        let proto = proto.into();
        let model = crate::registry::create(&proto, &ctx)?;
        let info = &proto.info;
        let values = Values::from_start(info);
        let guid = info.guid();
        let reals = |cs: &[Causality]| -> Vec<Vr> {
            info.variables
                .iter()
                .filter(|v| v.ty == VarType::Real && cs.contains(&v.causality))
                .map(|v| v.vr)
                .collect()
        };
        let real_inputs = reals(&[Causality::Input]);
        let real_settable = reals(&[Causality::Input, Causality::Parameter]);
        Ok(Instance {
            magic: MAGIC,
            name: name.to_string(),
            proto,
            guid,
            ctx,
            model,
            values,
            state: State::Instantiated,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            last_successful_time: 0.0,
            dirty: true,
            logger,
            strings: Vec::new(),
            log: Log::default(),
            call: None,
            real_inputs,
            real_settable,
        })
    }

    /// The current state.
    pub fn state(&self) -> State {
        self.state
    }

    /// The model metadata.
    pub fn info(&self) -> &ModelInfo {
        &self.proto.info
    }

    /// Logs a message at `cat`.
    pub fn log(&self, status: Fmi2Status, cat: Category, msg: &str) {
        self.logger.log(status, cat, msg);
    }

    /// Finishes a call: logs it with the status it really returns (a traced
    /// lifecycle call in `logCalls`, a failure in its status category, both named
    /// by the function), escalates the state (`fmi2Error` → error, `fmi2Fatal` →
    /// fatal) and returns the status.
    pub fn finish(&mut self, func: &str, r: CallResult) -> Fmi2Status {
        self.flush_events();
        let call = self.call.take();
        match r {
            Ok(s) => {
                if let Some(call) = call {
                    self.log(s, Category::Calls, &format!("{call}: {}", status_word(s)));
                }
                s
            }
            Err(f) => {
                let mut cat = Category::for_status(f.status);
                if !self.logger.enabled(cat) && call.is_some() {
                    cat = Category::Calls;
                }
                let call = call.unwrap_or_else(|| func.to_string());
                self.log(
                    f.status,
                    cat,
                    &format!("{call}: {}: {}", status_word(f.status), f.msg),
                );
                match f.status {
                    // fatal is final: nothing but fmi2FreeInstance leaves it.
                    Fmi2Status::Error if self.state != State::Fatal => self.state = State::Error,
                    Fmi2Status::Fatal => self.state = State::Fatal,
                    _ => {}
                }
                f.status
            }
        }
    }

    /// Marks the instance fatal after a panic was caught.
    pub fn mark_fatal(&mut self, func: &str, why: &str) {
        self.state = State::Fatal;
        self.log(
            Fmi2Status::Fatal,
            Category::Fatal,
            &format!("{func}: internal error: {why}"),
        );
    }

    fn flush_events(&mut self) {
        if self.log.events.is_empty() {
            return;
        }
        let events = std::mem::take(&mut self.log.events);
        for e in events {
            self.log(Fmi2Status::Ok, Category::Events, &e);
        }
    }

    /// Records the current lifecycle call for `logCalls`; [`Instance::finish`]
    /// logs it once the status is known.
    fn trace(&mut self, msg: impl FnOnce() -> String) {
        if self.logger.enabled(Category::Calls) {
            self.call = Some(msg());
        }
    }

    /// Fails unless `func` may be called in the current state.
    pub fn check(&self, func: Func, name: &str) -> Result<(), Fail> {
        if func.allowed_in(self.state) {
            return Ok(());
        }
        let hint = match self.state {
            State::Error => {
                "; after fmi2Error only fmi2Reset, fmi2SetFMUstate, the getters \
                 (for diagnosis) and fmi2FreeInstance are allowed"
            }
            State::Fatal => "; after fmi2Fatal only fmi2FreeInstance is allowed",
            _ => "",
        };
        Err(Fail::error(format!(
            "{name} is not allowed in state {}{hint}",
            self.state.name()
        )))
    }

    /// Logs `fmi2Instantiate` (category `logCalls`) once the instance exists.
    pub fn log_instantiated(&self) {
        let info = &self.proto.info;
        self.log(
            Fmi2Status::Ok,
            Category::Calls,
            &format!(
                "fmi2Instantiate(\"{}\", model {}, GUID {}): OK",
                self.name, info.model_name, self.guid
            ),
        );
    }

    /// Logs `fmi2FreeInstance` (category `logCalls`) just before the instance goes.
    pub fn log_freed(&self) {
        self.log(
            Fmi2Status::Ok,
            Category::Calls,
            &format!("fmi2FreeInstance (state {}): OK", self.state.name()),
        );
    }

    /// `fmi2SetDebugLogging`.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> CallResult {
        self.check(Func::SetDebugLogging, "fmi2SetDebugLogging")?;
        let unknown = self.logger.set(on, categories);
        if unknown.is_empty() {
            Ok(Fmi2Status::Ok)
        } else {
            Err(Fail {
                status: Fmi2Status::Warning,
                msg: format!("unknown log categories ignored: {}", unknown.join(", ")),
            })
        }
    }

    /// `fmi2SetupExperiment` (the tolerance is accepted and unused: steps are exact).
    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> CallResult {
        self.check(Func::SetupExperiment, "fmi2SetupExperiment")?;
        self.trace(|| {
            let stop = stop.map_or_else(|| "undefined".to_string(), |s| s.to_string());
            format!("fmi2SetupExperiment(startTime={start}, stopTime={stop})")
        });
        if !start.is_finite() {
            return Err(Fail::error(format!("startTime {start} is not finite")));
        }
        if let Some(s) = stop {
            if !(s.is_finite() && s >= start) {
                return Err(Fail::error(format!(
                    "stopTime {s} is not a finite time at or after startTime {start}"
                )));
            }
        }
        self.start_time = start;
        self.time = start;
        self.last_successful_time = start;
        self.stop_time = stop;
        Ok(Fmi2Status::Ok)
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.check(Func::EnterInitializationMode, "fmi2EnterInitializationMode")?;
        self.trace(|| "fmi2EnterInitializationMode".into());
        self.state = State::InitializationMode;
        self.dirty = true;
        Ok(Fmi2Status::Ok)
    }

    /// `fmi2ExitInitializationMode`: checks parameters and inputs, then builds the model.
    pub fn exit_initialization_mode(&mut self) -> CallResult {
        self.check(Func::ExitInitializationMode, "fmi2ExitInitializationMode")?;
        self.trace(|| "fmi2ExitInitializationMode".into());
        if let Some(msg) = self.non_finite(&[Causality::Parameter, Causality::Input]) {
            return Err(Fail::error(msg));
        }
        self.model.initialize(&mut self.values, &mut self.log)?;
        self.dirty = false;
        self.state = State::StepComplete;
        Ok(Fmi2Status::Ok)
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> CallResult {
        self.check(Func::Terminate, "fmi2Terminate")?;
        self.trace(|| "fmi2Terminate".into());
        self.state = State::Terminated;
        Ok(Fmi2Status::Ok)
    }

    /// `fmi2Reset`: back to `instantiated` with start values, as if new.
    pub fn reset(&mut self) -> CallResult {
        self.check(Func::Reset, "fmi2Reset")?;
        self.trace(|| "fmi2Reset".into());
        self.model = crate::registry::create(&self.proto, &self.ctx)
            .map_err(|e| Fail::error(e.to_string()))?;
        self.values = Values::from_start(&self.proto.info);
        self.state = State::Instantiated;
        self.time = 0.0;
        self.start_time = 0.0;
        self.stop_time = None;
        self.last_successful_time = 0.0;
        self.dirty = true;
        Ok(Fmi2Status::Ok)
    }

    fn non_finite(&self, causalities: &[Causality]) -> Option<String> {
        let list = if causalities == [Causality::Input] {
            &self.real_inputs
        } else {
            &self.real_settable
        };
        list.iter()
            .filter_map(|&vr| self.proto.info.variable(vr))
            .filter(|v| causalities.contains(&v.causality))
            .find_map(|v| {
                let x = self.values.real(v.vr);
                (!x.is_finite()).then(|| format!("{} {} is {x}", v.causality.xml_name(), v.name))
            })
    }

    fn lookup(&self, vr: Vr, ty: VarType) -> Result<&Variable, Fail> {
        let var = self
            .proto
            .info
            .variable(vr)
            .ok_or_else(|| Fail::error(format!("unknown value reference {vr}")))?;
        if var.ty != ty {
            return Err(Fail::error(format!(
                "value reference {vr} ({}) is a {}, not a {}",
                var.name,
                var.ty.xml_name(),
                ty.xml_name()
            )));
        }
        Ok(var)
    }

    /// Brings outputs up to date before a read.
    fn refresh(&mut self) -> Result<(), Fail> {
        if !self.dirty {
            return Ok(());
        }
        match self.state {
            State::InitializationMode => {
                self.model.initialize(&mut self.values, &mut self.log)?;
            }
            State::StepComplete if self.non_finite(&[Causality::Input]).is_none() => {
                self.model.calculate(&mut self.values)?;
            }
            _ => {}
        }
        self.dirty = false;
        Ok(())
    }

    /// `fmi2Get*`: reads `vrs` of type `ty`, handing each value to `out`.
    pub fn get(
        &mut self,
        func: &str,
        ty: VarType,
        vrs: &[Vr],
        mut out: impl FnMut(usize, &Value),
    ) -> CallResult {
        self.check(Func::Get, func)?;
        for &vr in vrs {
            self.lookup(vr, ty)?;
        }
        self.refresh()?;
        for (i, &vr) in vrs.iter().enumerate() {
            if let Some(v) = self.values.get(vr) {
                out(i, v);
            }
        }
        Ok(Fmi2Status::Ok)
    }

    /// `fmi2GetString`: the strings stay valid until the next `fmi2GetString` call.
    pub fn get_strings(&mut self, vrs: &[Vr]) -> Result<Vec<*const std::ffi::c_char>, Fail> {
        let mut texts = Vec::with_capacity(vrs.len());
        self.get("fmi2GetString", VarType::String, vrs, |_, v| {
            if let Value::String(s) = v {
                texts.push(super::logger::to_cstring(s));
            }
        })?;
        self.strings = texts;
        Ok(self.strings.iter().map(|s| s.as_ptr()).collect())
    }

    /// `fmi2Set*`: checks every reference and permission first, then writes all
    /// values, so that a refused call changes nothing.
    pub fn set(&mut self, func: &str, ty: VarType, vrs: &[Vr], values: Vec<Value>) -> CallResult {
        self.check(Func::Set, func)?;
        for &vr in vrs {
            let var = self.lookup(vr, ty)?;
            let ok = match var.causality {
                Causality::Input => true,
                Causality::Parameter => match var.variability {
                    Variability::Fixed => {
                        matches!(self.state, State::Instantiated | State::InitializationMode)
                    }
                    Variability::Tunable => true,
                    _ => false,
                },
                _ => false,
            };
            if !ok {
                let what = match (var.causality, var.variability) {
                    (Causality::Parameter, Variability::Fixed) => {
                        "a fixed parameter, settable only before fmi2ExitInitializationMode"
                            .to_string()
                    }
                    (c, _) => format!("{} and cannot be set", describe(c)),
                };
                return Err(Fail::error(format!(
                    "{} (vr {vr}) is {what} (state {})",
                    var.name,
                    self.state.name()
                )));
            }
        }
        for (&vr, v) in vrs.iter().zip(&values) {
            if let Some(why) = self.proto.info.variable(vr).and_then(|var| refusal(var, v)) {
                return Err(Fail::error(format!(
                    "{why} (vr {vr}); no value of this call was set"
                )));
            }
        }
        for (&vr, v) in vrs.iter().zip(values) {
            self.values.put(vr, v);
        }
        self.dirty = true;
        Ok(Fmi2Status::Ok)
    }

    /// `fmi2DoStep`.
    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult {
        self.check(Func::DoStep, "fmi2DoStep")?;
        self.trace(|| format!("fmi2DoStep(t={t}, h={h})"));
        if !(h.is_finite() && h > 0.0) {
            return Err(Fail::error(format!(
                "communicationStepSize {h} must be finite and > 0"
            )));
        }
        if !t.is_finite() || !same_time(t, self.time) {
            return Err(Fail::error(format!(
                "currentCommunicationPoint {t} is not the FMU's time {}",
                self.time
            )));
        }
        if let Some(stop) = self.stop_time {
            if t + h > stop && !same_time(t + h, stop) {
                return Err(Fail::error(format!(
                    "the step to {} goes past stopTime {stop}",
                    t + h
                )));
            }
        }
        if let Some(msg) = self.non_finite(&[Causality::Input]) {
            self.state = State::StepFailed;
            return Err(Fail {
                status: Fmi2Status::Discard,
                msg: format!("{msg}; the step was not taken"),
            });
        }
        match self.model.do_step(&mut self.values, t, h, &mut self.log) {
            Ok(()) => {
                self.time = t + h;
                self.last_successful_time = self.time;
                self.dirty = false;
                Ok(Fmi2Status::Ok)
            }
            Err(ModelError::Discard(m)) => {
                self.state = State::StepFailed;
                Err(Fail {
                    status: Fmi2Status::Discard,
                    msg: m,
                })
            }
            Err(e) => Err(e.into()),
        }
    }

    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`.
    pub fn last_successful_time(&self) -> Result<f64, Fail> {
        self.check(Func::GetStatus, "fmi2GetRealStatus")?;
        Ok(self.last_successful_time)
    }

    /// `fmi2GetBooleanStatus(fmi2Terminated)`: these models never ask the master
    /// to stop, so this is false.
    pub fn terminated_status(&self) -> Result<bool, Fail> {
        self.check(Func::GetStatus, "fmi2GetBooleanStatus")?;
        Ok(false)
    }

    /// `fmi2GetFMUstate`.
    pub fn snapshot(&self) -> Result<Snapshot, Fail> {
        self.check(Func::FmuState, "fmi2GetFMUstate")?;
        let model = self
            .model
            .save_state()
            .map_err(|e| Fail::error(format!("cannot save the model state: {e}")))?;
        Ok(Snapshot {
            guid: self.guid.clone(),
            state: self.state,
            time: self.time.to_bits(),
            start_time: self.start_time.to_bits(),
            stop_time: self.stop_time.map(f64::to_bits),
            last_successful_time: self.last_successful_time.to_bits(),
            dirty: self.dirty,
            values: self.values.to_snapshot(),
            model,
        })
    }

    /// `fmi2SetFMUstate`.
    pub fn restore(&mut self, snap: &Snapshot) -> CallResult {
        self.check(Func::FmuState, "fmi2SetFMUstate")?;
        self.validate(snap)?;
        let values = Values::from_snapshot(&self.proto.info, &snap.values)
            .map_err(|e| Fail::error(e.to_string()))?;
        self.model
            .load_state(snap.model.clone(), &values)
            .map_err(|e| Fail::error(format!("cannot restore the model state: {e}")))?;
        self.values = values;
        self.state = snap.state;
        self.time = f64::from_bits(snap.time);
        self.start_time = f64::from_bits(snap.start_time);
        self.stop_time = snap.stop_time.map(f64::from_bits);
        self.last_successful_time = f64::from_bits(snap.last_successful_time);
        self.dirty = snap.dirty;
        Ok(Fmi2Status::Ok)
    }

    /// Checks that a (deserialized) state belongs to this model.
    pub fn validate(&self, snap: &Snapshot) -> Result<(), Fail> {
        if snap.guid != self.guid {
            return Err(Fail::error(format!(
                "the state belongs to GUID {}, this instance is {}",
                snap.guid, self.guid
            )));
        }
        if matches!(snap.state, State::Fatal) {
            return Err(Fail::error("the state was saved in state fatal"));
        }
        Values::from_snapshot(&self.proto.info, &snap.values)
            .map_err(|e| Fail::error(e.to_string()))?;
        Ok(())
    }

    /// The instance name.
    pub fn name(&self) -> &str {
        &self.name
    }
}

/// Why `value` may not be stored in `var`: NaN, ±inf or outside min/max for
/// Reals, outside min/max for Integers, text of the wrong form for Strings.
fn refusal(var: &Variable, value: &Value) -> Option<String> {
    match value {
        Value::Real(x) => var.refuse_real(*x),
        Value::Integer(i) => var.refuse_integer(*i),
        Value::Boolean(_) => None,
        Value::String(text) => match var.format? {
            // The parser's message names the variable, the segment and why.
            TextFormat::Obstacles => crate::models::obstacles::parse(text)
                .err()
                .map(|e| e.to_string()),
        },
    }
}

/// A status in plain words, as the log lines give it.
pub fn status_word(s: Fmi2Status) -> &'static str {
    match s {
        Fmi2Status::Ok => "OK",
        Fmi2Status::Warning => "warning",
        Fmi2Status::Discard => "discard",
        Fmi2Status::Error => "error",
        Fmi2Status::Fatal => "fatal",
        Fmi2Status::Pending => "pending",
    }
}

fn describe(c: Causality) -> &'static str {
    match c {
        Causality::Output => "an output",
        Causality::Local => "a local variable",
        Causality::CalculatedParameter => "a calculated parameter",
        Causality::Parameter => "a parameter",
        Causality::Input => "an input",
    }
}

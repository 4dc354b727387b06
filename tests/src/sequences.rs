//! The call sequences real masters use, replayed through the host.
//!
//! - [`fmpy`]: fmpy 0.3.32's `simulateCS`: Instantiate (resource URI without trailing
//!   slash, NULL component environment, loggingOn false), SetupExperiment(stopTimeDefined), start values,
//!   Enter/ExitInitializationMode, then DoStep from `t` to `start + (n+1)·h` (so step
//!   sizes jitter at the ULP level, exactly as fmpy's do), outputs read after each step,
//!   Terminate, FreeInstance.
//! - [`fmusim`]: the Reference FMUs' `fmusim`: resource URI with a trailing slash, start
//!   values set *before* SetupExperiment, fixed step size `h`.

use crate::instance::{Callbacks, FmiError, Instance, LoadedFmu};
use crate::logging::{self, LogMessage};
use crate::types::Status;
use crate::value::Value;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

/// The outputs of an FMU at one communication point.
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    /// The communication point.
    pub time: f64,
    /// Every output, in declaration order.
    pub outputs: Vec<(String, Value)>,
}

impl Sample {
    /// The output called `name`.
    pub fn get(&self, name: &str) -> Option<&Value> {
        self.outputs.iter().find(|(n, _)| n == name).map(|(_, v)| v)
    }

    /// The Real output called `name` (panics when absent or not Real).
    pub fn real(&self, name: &str) -> f64 {
        self.get(name)
            .and_then(Value::as_real)
            .unwrap_or_else(|| panic!("no Real output {name:?} at t={}", self.time))
    }
}

/// What to run: start values, interval and communication step.
#[derive(Debug, Clone)]
pub struct Experiment {
    /// Values set before initialization (and, for inputs, kept).
    pub start_values: Vec<(String, Value)>,
    /// Start time.
    pub start: f64,
    /// Stop time.
    pub stop: f64,
    /// Communication step (fmpy's `output_interval`).
    pub step: f64,
}

/// A failed sequence: which call failed, with everything logged.
#[derive(Debug, Clone, thiserror::Error)]
#[error("{call} failed: {cause}; log: {logs:#?}")]
pub struct SequenceError {
    /// The call, with its arguments.
    pub call: String,
    /// The status or host error.
    pub cause: String,
    /// Everything the FMU logged for this instance.
    pub logs: Vec<LogMessage>,
}

/// The result of a complete run.
#[derive(Debug, Clone)]
pub struct Run {
    /// Outputs after initialization and after each step.
    pub samples: Vec<Sample>,
    /// Everything the FMU logged.
    pub logs: Vec<LogMessage>,
}

fn unique_name(prefix: &str) -> String {
    static COUNTER: AtomicUsize = AtomicUsize::new(0);
    format!(
        "{prefix}-{}-{}",
        std::process::id(),
        COUNTER.fetch_add(1, Ordering::Relaxed)
    )
}

struct Tracker<'a> {
    instance: &'a Instance,
    orphan_name: Option<String>,
}

impl Tracker<'_> {
    fn logs(&self) -> Vec<LogMessage> {
        let mut logs = self.instance.logs();
        if let Some(name) = &self.orphan_name {
            logs.extend(
                logging::orphan_messages()
                    .into_iter()
                    .filter(|m| &m.instance == name),
            );
        }
        logs
    }

    fn status(&self, call: impl Into<String>, status: Status) -> Result<(), SequenceError> {
        if status == Status::Ok {
            Ok(())
        } else {
            Err(SequenceError {
                call: call.into(),
                cause: status.to_string(),
                logs: self.logs(),
            })
        }
    }

    fn host<T>(&self, call: impl Into<String>, r: Result<T, FmiError>) -> Result<T, SequenceError> {
        r.map_err(|e| SequenceError {
            call: call.into(),
            cause: e.to_string(),
            logs: self.logs(),
        })
    }

    fn apply(&self, values: &[(String, Value)]) -> Result<(), SequenceError> {
        for (name, value) in values {
            self.host(
                format!("set {name} = {value}"),
                self.instance.set(name, value),
            )?;
        }
        Ok(())
    }

    fn sample(&self, time: f64) -> Result<Sample, SequenceError> {
        let outputs = self.host(format!("outputs at t={time}"), self.instance.outputs())?;
        Ok(Sample { time, outputs })
    }
}

fn failed_instantiate(logs: Vec<LogMessage>) -> SequenceError {
    SequenceError {
        call: "fmi2Instantiate".into(),
        cause: "NULL".into(),
        logs,
    }
}

/// Runs `exp` with fmpy 0.3.32's co-simulation call sequence.
pub fn fmpy(fmu: &Arc<LoadedFmu>, exp: &Experiment) -> Result<Run, SequenceError> {
    let mut opts = fmu.options(&unique_name("fmpy"));
    opts.callbacks = Callbacks::NullEnvironment;
    opts.logging_on = false;
    let name = opts.name.clone();
    let instance = fmu.instantiate_with(&opts).map_err(|e| {
        let mut logs = e.logs;
        logs.extend(
            logging::orphan_messages()
                .into_iter()
                .filter(|m| m.instance == name),
        );
        failed_instantiate(logs)
    })?;
    let t = Tracker {
        instance: &instance,
        orphan_name: Some(name),
    };
    t.status(
        "fmi2SetupExperiment",
        instance.setup(None, exp.start, Some(exp.stop)),
    )?;
    t.apply(&exp.start_values)?;
    t.status("fmi2EnterInitializationMode", instance.enter_init())?;
    t.status("fmi2ExitInitializationMode", instance.exit_init())?;
    let mut samples = vec![t.sample(exp.start)?];
    let mut time = exp.start;
    let mut n_steps: u64 = 0;
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0);
    while !(time > exp.stop || close(time, exp.stop)) {
        let mut next = exp.start + (n_steps + 1) as f64 * exp.step;
        if next > exp.stop && !close(next, exp.stop) {
            next = exp.stop;
        }
        let h = next - time;
        t.status(
            format!("fmi2DoStep(t={time:e}, h={h:e})"),
            instance.step(time, h),
        )?;
        time = next;
        n_steps += 1;
        samples.push(t.sample(time)?);
    }
    t.status("fmi2Terminate", instance.terminate())?;
    let logs = t.logs();
    instance.free();
    Ok(Run { samples, logs })
}

/// Runs `exp` with the Reference FMUs' `fmusim` call sequence.
pub fn fmusim(fmu: &Arc<LoadedFmu>, exp: &Experiment) -> Result<Run, SequenceError> {
    let mut opts = fmu.options(&unique_name("fmusim"));
    opts.resource_uri = Some(fmu.resource_uri(true));
    let instance = fmu
        .instantiate_with(&opts)
        .map_err(|e| failed_instantiate(e.logs))?;
    let t = Tracker {
        instance: &instance,
        orphan_name: None,
    };
    t.apply(&exp.start_values)?;
    t.status(
        "fmi2SetupExperiment",
        instance.setup(None, exp.start, Some(exp.stop)),
    )?;
    t.status("fmi2EnterInitializationMode", instance.enter_init())?;
    t.status("fmi2ExitInitializationMode", instance.exit_init())?;
    let mut samples = vec![t.sample(exp.start)?];
    let n = ((exp.stop - exp.start) / exp.step).round() as u64;
    for k in 0..n {
        let time = exp.start + k as f64 * exp.step;
        t.status(
            format!("fmi2DoStep(t={time:e}, h={:e})", exp.step),
            instance.step(time, exp.step),
        )?;
        samples.push(t.sample(exp.start + (k + 1) as f64 * exp.step)?);
    }
    t.status("fmi2Terminate", instance.terminate())?;
    let logs = t.logs();
    instance.free();
    Ok(Run { samples, logs })
}

/// Steps an initialized instance `n` times from `t0` by `h` (time = t0 + k·h) and
/// returns the outputs after each step; stops at the first non-OK status.
pub fn steps(
    instance: &Instance,
    t0: f64,
    h: f64,
    n: usize,
) -> Result<Vec<Vec<(String, Value)>>, FmiError> {
    let mut out = Vec::with_capacity(n);
    for k in 0..n {
        let time = t0 + k as f64 * h;
        match instance.step(time, h) {
            Status::Ok => {}
            status => {
                return Err(FmiError::Call {
                    function: "fmi2DoStep",
                    status,
                })
            }
        }
        out.push(instance.outputs()?);
    }
    Ok(out)
}

//! The small trait each model implements. The FMI plumbing in [`crate::fmi2`]
//! does everything else (state machine, value table, logging, FMU state).

use crate::values::Values;
use std::path::PathBuf;

/// How a model call failed.
#[derive(Debug, Clone, PartialEq)]
pub enum ModelError {
    /// The step cannot be taken with these inputs; the instance stays usable
    /// (`fmi2Discard`, state `stepFailed`).
    Discard(String),
    /// The instance cannot go on (`fmi2Error`).
    Error(String),
}

impl ModelError {
    /// The message.
    pub fn message(&self) -> &str {
        match self {
            ModelError::Discard(m) | ModelError::Error(m) => m,
        }
    }
}

impl From<String> for ModelError {
    fn from(s: String) -> Self {
        ModelError::Error(s)
    }
}

/// Why a model's internal state could not be saved or restored.
#[derive(Debug, thiserror::Error)]
pub enum StateError {
    /// The state is not valid JSON of the model's state type.
    #[error("{0}")]
    Json(#[from] serde_json::Error),
    /// The model could not be rebuilt from the restored values.
    #[error("{0}")]
    Rebuild(String),
    /// The state was saved by a model with another number of robots.
    #[error("state has {found} robots, the model {expected}")]
    Robots {
        /// Robots in the state.
        found: usize,
        /// Robots in this model.
        expected: usize,
    },
}

/// Messages a model wants to pass to the master's logger (category `logEvents`).
#[derive(Debug, Default)]
pub struct Log {
    /// Pending event messages.
    pub events: Vec<String>,
}

impl Log {
    /// Records an event message (shown when `logEvents` is enabled).
    pub fn event(&mut self, msg: impl Into<String>) {
        self.events.push(msg.into());
    }
}

/// What a model gets when it is instantiated.
#[derive(Debug, Clone)]
pub struct Context {
    /// The FMU's `resources/` directory, if the master gave a usable location.
    pub resource_dir: Option<PathBuf>,
}

/// A co-simulation model behind the FMI plumbing.
///
/// Parameters and inputs are read from, and outputs written to, the [`Values`]
/// store; the model keeps only its own internal state.
pub trait Model: Send {
    /// Builds the internal state from the parameters (and start inputs) and writes
    /// the outputs at the start time. Called in initialization mode whenever the
    /// master reads outputs after changing values, and at `fmi2ExitInitializationMode`.
    fn initialize(&mut self, values: &mut Values, log: &mut Log) -> Result<(), ModelError>;

    /// Recomputes the outputs that depend directly on inputs, at the current time,
    /// after the master changed inputs between steps. The default does nothing
    /// (no direct feedthrough).
    fn calculate(&mut self, values: &mut Values) -> Result<(), ModelError> {
        let _ = values;
        Ok(())
    }

    /// Advances from `t` to `t + h` with the inputs held constant, and writes the
    /// outputs at `t + h`.
    fn do_step(
        &mut self,
        values: &mut Values,
        t: f64,
        h: f64,
        log: &mut Log,
    ) -> Result<(), ModelError>;

    /// The internal state (everything not in [`Values`]) as JSON.
    fn save_state(&self) -> Result<serde_json::Value, StateError>;

    /// Restores a state produced by [`Model::save_state`] of the same model;
    /// `values` are the restored values (parameters included), so a model that
    /// was not initialized yet can rebuild itself first.
    fn load_state(&mut self, state: serde_json::Value, values: &Values) -> Result<(), StateError>;
}

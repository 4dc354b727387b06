//! The fuzzy navigation controller of `rules/navigation.fcl` (paper §4.1-4.2).
//!
//! The fuzzy controller reads the FCL variables `left`, `front`, `right` (cm),
//! `delta_d` (cm) and `delta_theta` (rad) and writes `v_left`, `v_right` (cm/s).
//! Any rule file with these variable names can replace the bundled one.

use crate::control::reactive::NavInput;

/// The bundled navigation rules (`rules/navigation.fcl`).
pub const NAVIGATION_FCL: &str = include_str!("../../../rules/navigation.fcl");

/// Input variable names, in [`NavInput`] order.
pub const INPUT_NAMES: [&str; 5] = ["left", "front", "right", "delta_d", "delta_theta"];
/// Output variable names: left and right wheel speed.
pub const OUTPUT_NAMES: [&str; 2] = ["v_left", "v_right"];

/// Why a rule file cannot drive a controller.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RulesError {
    /// The FCL text did not load: the rendered diagnostics.
    #[error("{0}")]
    Fcl(String),
    /// The rules lack a variable the controller reads or writes.
    #[error("{context}the {rules} have no {kind} variable `{name}` (need {})", need.join(", "))]
    MissingVariable {
        /// A prefix naming the rule file (`formation.fcl: `), or empty.
        context: String,
        /// Which rules (`rules`, `formation rules`).
        rules: &'static str,
        /// `input` or `output`.
        kind: &'static str,
        /// The missing variable.
        name: &'static str,
        /// Every variable of that kind the controller needs.
        need: &'static [&'static str],
    },
}

impl RulesError {
    /// A navigation rule file without the `kind` variable `name`.
    fn missing(kind: &'static str, name: &'static str, need: &'static [&'static str]) -> Self {
        RulesError::MissingVariable {
            context: String::new(),
            rules: "rules",
            kind,
            name,
            need,
        }
    }
}

/// A fuzzy inference engine evaluated by index (implemented by `fuzzy_dsl::Engine`).
pub trait Inference: Send {
    /// Number of input variables.
    fn input_count(&self) -> usize;
    /// Number of output variables.
    fn output_count(&self) -> usize;
    /// The index of input `name`.
    fn input_position(&self, name: &str) -> Option<usize>;
    /// The index of output `name`.
    fn output_position(&self, name: &str) -> Option<usize>;
    /// Evaluates `inputs` (by index) into `outputs` (by index).
    fn run(&mut self, inputs: &[f64], outputs: &mut [f64]);
}

impl Inference for fuzzy_dsl::Engine {
    fn input_count(&self) -> usize {
        self.input_names().len()
    }
    fn output_count(&self) -> usize {
        self.output_names().len()
    }
    fn input_position(&self, name: &str) -> Option<usize> {
        self.input_index(name)
    }
    fn output_position(&self, name: &str) -> Option<usize> {
        self.output_index(name)
    }
    fn run(&mut self, inputs: &[f64], outputs: &mut [f64]) {
        self.evaluate(inputs, outputs);
    }
}

/// The fuzzy navigation controller: an engine plus the index map of its variables.
pub struct FuzzyNavigator {
    engine: Box<dyn Inference>,
    input_pos: [usize; 5],
    output_pos: [usize; 2],
    inputs: Vec<f64>,
    outputs: Vec<f64>,
}

impl std::fmt::Debug for FuzzyNavigator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FuzzyNavigator").finish_non_exhaustive()
    }
}

impl FuzzyNavigator {
    /// Compiles FCL source (its first function block) into a navigator.
    ///
    /// Errors carry the rendered diagnostics of the FCL loader.
    pub fn from_fcl(src: &str, file_name: &str) -> Result<FuzzyNavigator, RulesError> {
        let engine = fuzzy_dsl::Engine::from_fcl(src).map_err(|diags| {
            RulesError::Fcl(fuzzy_dsl::diag::render_all(&diags, src, file_name))
        })?;
        FuzzyNavigator::with_engine(Box::new(engine))
    }

    /// Wraps an engine, checking that it has the navigation variables.
    pub fn with_engine(engine: Box<dyn Inference>) -> Result<FuzzyNavigator, RulesError> {
        let mut input_pos = [0; 5];
        for (slot, name) in input_pos.iter_mut().zip(INPUT_NAMES) {
            *slot = engine
                .input_position(name)
                .ok_or_else(|| RulesError::missing("input", name, &INPUT_NAMES))?;
        }
        let mut output_pos = [0; 2];
        for (slot, name) in output_pos.iter_mut().zip(OUTPUT_NAMES) {
            *slot = engine
                .output_position(name)
                .ok_or_else(|| RulesError::missing("output", name, &OUTPUT_NAMES))?;
        }
        let inputs = vec![0.0; engine.input_count()];
        let outputs = vec![0.0; engine.output_count()];
        Ok(FuzzyNavigator {
            engine,
            input_pos,
            output_pos,
            inputs,
            outputs,
        })
    }

    /// Wheel speeds `(v_left, v_right)` for `input`.
    pub fn command(&mut self, input: &NavInput) -> (f64, f64) {
        let values = [
            input.left,
            input.front,
            input.right,
            input.delta_d,
            input.delta_theta,
        ];
        for (pos, v) in self.input_pos.iter().zip(values) {
            self.inputs[*pos] = v;
        }
        self.engine.run(&self.inputs, &mut self.outputs);
        (
            self.outputs[self.output_pos[0]],
            self.outputs[self.output_pos[1]],
        )
    }
}

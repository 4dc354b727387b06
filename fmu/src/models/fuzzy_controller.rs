//! `FuzzyController`: any FCL rule file as an FMU. Its inputs and outputs are
//! the file's `VAR_INPUT` and `VAR_OUTPUT`, evaluated by `fuzzy_dsl::Engine`.
//!
//! The FCL text travels in `resources/`; the GUID is derived from it, so
//! `fmi2Instantiate` recognises the model by reading the resource.

use crate::meta::{ModelInfo, Value, VarType, Variable};
use crate::model::{Log, Model, ModelError};
use crate::registry::ModelKind;
use crate::values::Values;
use fuzzy_dsl::Engine;
use std::path::Path;

/// The name of the FuzzyController that `wmr pack` makes from navigation.fcl.
pub const DEFAULT_NAME: &str = "FuzzyController";

/// Compiles `text`, or returns the rendered FCL diagnostics.
pub fn compile(text: &str, file_name: &str) -> Result<Engine, String> {
    Engine::from_fcl(text).map_err(|d| fuzzy_dsl::diag::render_all(&d, text, file_name))
}

/// The metadata of the FuzzyController for FCL `text` (stored as
/// `resources/<file_name>`), or the rendered diagnostics when it is invalid.
pub fn info(model_name: &str, file_name: &str, text: &str) -> Result<ModelInfo, String> {
    let engine = compile(text, file_name)?;
    let (file, _) =
        fuzzy_dsl::load(text).map_err(|d| fuzzy_dsl::diag::render_all(&d, text, file_name))?;
    let block = file
        .blocks
        .first()
        .ok_or("the file has no FUNCTION_BLOCK")?;
    let range_of = |name: &str| block.variable(name).and_then(|v| v.range);
    let describe = |name: &str, what: &str| match range_of(name) {
        Some((lo, hi)) => format!("FCL {what} {name}, RANGE {lo} .. {hi}"),
        None => format!("FCL {what} {name}"),
    };
    let n_in = engine.input_names().len() as u32;
    let inputs: Vec<u32> = (0..n_in).collect();
    let mut variables = Vec::new();
    for (i, name) in engine.input_names().iter().enumerate() {
        // Start inside the variable's range: 0 if it lies there, else the nearer bound.
        let start = match range_of(name) {
            Some((lo, hi)) if lo <= hi => 0.0_f64.clamp(lo, hi),
            _ => 0.0,
        };
        variables.push(
            Variable::input(i as u32, name, Value::Real(start)).doc(&describe(name, "input")),
        );
    }
    for (j, name) in engine.output_names().iter().enumerate() {
        variables.push(
            Variable::output(n_in + j as u32, name, VarType::Real)
                .doc(&describe(name, "output"))
                .depends(&inputs),
        );
    }
    Ok(ModelInfo {
        model_name: model_name.to_string(),
        description: format!(
            "Fuzzy controller `{}` from {file_name}, evaluated exactly by fuzzy-dsl",
            block.name
        ),
        kind: ModelKind::FuzzyController,
        variables,
        default_experiment: super::ROBOT_EXPERIMENT,
        resources: vec![(file_name.to_string(), text.as_bytes().to_vec())],
        guid_seed: text.to_string(),
    })
}

/// The FuzzyController defined by the one `.fcl` file in `dir`.
pub fn from_resources(dir: &Path) -> Result<ModelInfo, String> {
    let entries = std::fs::read_dir(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let mut fcl: Vec<_> = entries
        .filter_map(|e| e.ok())
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x.eq_ignore_ascii_case("fcl")))
        .collect();
    fcl.sort();
    let path = match fcl.as_slice() {
        [one] => one,
        [] => return Err(format!("no .fcl file in {}", dir.display())),
        _ => return Err(format!("more than one .fcl file in {}", dir.display())),
    };
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    info(DEFAULT_NAME, &name, &text)
}

/// The controller: the compiled engine and its index buffers.
pub struct FuzzyController {
    engine: Engine,
    inputs: Vec<f64>,
    outputs: Vec<f64>,
}

impl FuzzyController {
    /// Compiles the FCL carried by `info`.
    pub fn new(info: &ModelInfo) -> Result<Self, String> {
        let (name, text) = info
            .resources
            .first()
            .ok_or("the FuzzyController has no FCL resource")?;
        let text = std::str::from_utf8(text).map_err(|e| format!("{name}: {e}"))?;
        let engine = compile(text, name)?;
        let (n, m) = (engine.input_names().len(), engine.output_names().len());
        Ok(FuzzyController {
            engine,
            inputs: vec![0.0; n],
            outputs: vec![0.0; m],
        })
    }

    fn evaluate(&mut self, v: &mut Values) {
        let n = self.inputs.len();
        for (i, x) in self.inputs.iter_mut().enumerate() {
            *x = v.real(i as u32);
        }
        self.engine.evaluate(&self.inputs, &mut self.outputs);
        for (j, y) in self.outputs.iter().enumerate() {
            v.set_real((n + j) as u32, *y);
        }
    }
}

impl Model for FuzzyController {
    fn initialize(&mut self, v: &mut Values, _log: &mut Log) -> Result<(), ModelError> {
        self.engine.reset();
        self.evaluate(v);
        Ok(())
    }

    fn calculate(&mut self, v: &mut Values) -> Result<(), ModelError> {
        // Show the outputs for the new inputs without advancing the NC memory,
        // which only a step may change.
        let mem = self.engine.memory().to_vec();
        self.evaluate(v);
        self.engine
            .set_memory(&mem)
            .map_err(|e| ModelError::Error(e.to_string()))
    }

    fn do_step(
        &mut self,
        v: &mut Values,
        _t: f64,
        _h: f64,
        _log: &mut Log,
    ) -> Result<(), ModelError> {
        self.evaluate(v);
        Ok(())
    }

    fn save_state(&self) -> Result<serde_json::Value, String> {
        // NC memory may hold NaN, which JSON cannot: store the bit patterns.
        let bits: Vec<u64> = self.engine.memory().iter().map(|x| x.to_bits()).collect();
        serde_json::to_value(bits).map_err(|e| e.to_string())
    }

    fn load_state(&mut self, state: serde_json::Value, _values: &Values) -> Result<(), String> {
        let bits: Vec<u64> = serde_json::from_value(state).map_err(|e| e.to_string())?;
        let mem: Vec<f64> = bits.into_iter().map(f64::from_bits).collect();
        self.engine.set_memory(&mem).map_err(|e| e.to_string())
    }
}

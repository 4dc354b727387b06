//! `FuzzyController`: any FCL rule file as an FMU. Its inputs and outputs are
//! the file's `VAR_INPUT` and `VAR_OUTPUT`, evaluated by `fuzzy_dsl::Engine`.
//!
//! The FCL text travels in `resources/`; the GUID is derived from it, so
//! `fmi2Instantiate` recognises the model by reading the resource. The text is
//! parsed once: [`compile`] gives both the metadata and the engine.

use super::defaults::ROBOT_EXPERIMENT;
use crate::meta::info::{ModelInfo, ModelKind};
use crate::meta::types::{Value, VarType};
use crate::meta::variable::Variable;
use crate::model::{Log, Model, ModelError, StateError};
use crate::values::Values;
use fuzzy_dsl::{Diagnostic, Engine, EngineOptions, FunctionBlock};
use std::path::{Path, PathBuf};

/// The name of the FuzzyController that `wmr pack` makes from navigation.fcl.
pub const DEFAULT_NAME: &str = "FuzzyController";

/// The resource beside the FCL file that holds the model name: the GUID covers
/// the name, and `fmi2Instantiate` learns it from here (an FMU without it is
/// named [`DEFAULT_NAME`]).
pub const MODEL_NAME_FILE: &str = "modelName.txt";

/// Why an FCL file gives no FuzzyController.
#[derive(Debug, thiserror::Error)]
pub enum FclError {
    /// The FCL diagnostics, rendered against the file name.
    #[error("{0}")]
    Diagnostics(String),
    /// The resource directory cannot be listed.
    #[error("{}: {source}", dir.display())]
    ListDir {
        /// The directory.
        dir: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// No `.fcl` file in the resources.
    #[error("no .fcl file in {}", .0.display())]
    NoFile(PathBuf),
    /// Several `.fcl` files in the resources.
    #[error("more than one .fcl file in {}", .0.display())]
    ManyFiles(PathBuf),
    /// The file cannot be read.
    #[error("{}: {source}", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// The metadata carries no FCL resource.
    #[error("the FuzzyController has no FCL resource")]
    NoResource,
    /// The FCL resource is not UTF-8.
    #[error("{name}: {source}")]
    NotUtf8 {
        /// The resource name.
        name: String,
        /// The cause.
        source: std::str::Utf8Error,
    },
}

/// Parses and compiles `text` once: its first function block and the engine, or
/// the rendered FCL diagnostics.
fn parse(text: &str, file_name: &str) -> Result<(FunctionBlock, Engine), FclError> {
    let render =
        |d: &[Diagnostic]| FclError::Diagnostics(fuzzy_dsl::diag::render_all(d, text, file_name));
    let (file, _warnings) = fuzzy_dsl::load(text).map_err(|d| render(&d))?;
    let block = file.blocks.into_iter().next().ok_or_else(|| {
        render(&[Diagnostic::error(
            "the file has no FUNCTION_BLOCK",
            fuzzy_dsl::model::Span::new(0, 0),
        )])
    })?;
    let engine = Engine::compile(&block, &EngineOptions::default())
        .map_err(|e| render(&[Diagnostic::error(e.to_string(), block.span)]))?;
    Ok((block, engine))
}

/// The variables of a controller: the engine's inputs, then its outputs.
fn variables(block: &FunctionBlock, engine: &Engine) -> Vec<Variable> {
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
        let var = Variable::input(i as u32, name, Value::Real(start)).doc(&describe(name, "input"));
        variables.push(with_range(var, range_of(name)));
    }
    for (j, name) in engine.output_names().iter().enumerate() {
        let var = Variable::output(n_in + j as u32, name, VarType::Real)
            .doc(&describe(name, "output"))
            .depends(&inputs);
        variables.push(with_range(var, range_of(name)));
    }
    variables
}

/// `var` with min/max from its FCL RANGE, when the file gives a proper one.
fn with_range(var: Variable, range: Option<(f64, f64)>) -> Variable {
    match range {
        Some((lo, hi)) if lo <= hi && lo.is_finite() && hi.is_finite() => var.range(lo, hi),
        _ => var,
    }
}

/// The metadata of the FuzzyController for FCL `text` (stored as
/// `resources/<file_name>`) and its compiled engine, from one parse.
pub fn compile(
    model_name: &str,
    file_name: &str,
    text: &str,
) -> Result<(ModelInfo, Engine), FclError> {
    let (block, engine) = parse(text, file_name)?;
    let info = ModelInfo {
        model_name: model_name.to_string(),
        description: format!(
            "Fuzzy controller `{}` from {file_name}, evaluated exactly by fuzzy-dsl",
            block.name
        ),
        kind: ModelKind::FuzzyController,
        variables: variables(&block, &engine),
        default_experiment: ROBOT_EXPERIMENT,
        resources: vec![
            (file_name.to_string(), text.as_bytes().to_vec()),
            (MODEL_NAME_FILE.to_string(), model_name.as_bytes().to_vec()),
        ],
        guid_seed: text.to_string(),
    };
    Ok((info, engine))
}

/// The metadata of the FuzzyController for FCL `text`, or the rendered
/// diagnostics when it is invalid.
pub fn info(model_name: &str, file_name: &str, text: &str) -> Result<ModelInfo, FclError> {
    compile(model_name, file_name, text).map(|(info, _)| info)
}

/// The FuzzyController defined by the one `.fcl` file in `dir`, with its engine.
pub fn from_resources(dir: &Path) -> Result<(ModelInfo, Engine), FclError> {
    let entries = std::fs::read_dir(dir).map_err(|source| FclError::ListDir {
        dir: dir.to_owned(),
        source,
    })?;
    let mut fcl: Vec<_> = entries
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x.eq_ignore_ascii_case("fcl")))
        .collect();
    fcl.sort();
    let path = match fcl.as_slice() {
        [one] => one,
        [] => return Err(FclError::NoFile(dir.to_owned())),
        _ => return Err(FclError::ManyFiles(dir.to_owned())),
    };
    let text = std::fs::read_to_string(path).map_err(|source| FclError::Read {
        path: path.clone(),
        source,
    })?;
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let model_name = std::fs::read_to_string(dir.join(MODEL_NAME_FILE))
        .unwrap_or_else(|_| DEFAULT_NAME.to_string());
    compile(&model_name, &name, &text)
}

/// The controller: the compiled engine and its index buffers.
pub struct FuzzyController {
    engine: Engine,
    inputs: Vec<f64>,
    outputs: Vec<f64>,
}

impl FuzzyController {
    /// A controller running `engine` (compiled by [`compile`]).
    pub fn with_engine(engine: Engine) -> Self {
        let (n, m) = (engine.input_names().len(), engine.output_names().len());
        FuzzyController {
            engine,
            inputs: vec![0.0; n],
            outputs: vec![0.0; m],
        }
    }

    /// Compiles the FCL carried by `info` (when no engine was kept from [`compile`]).
    pub fn new(info: &ModelInfo) -> Result<Self, FclError> {
        let (name, text) = info.resources.first().ok_or(FclError::NoResource)?;
        let text = std::str::from_utf8(text).map_err(|source| FclError::NotUtf8 {
            name: name.clone(),
            source,
        })?;
        let (_, engine) = parse(text, name)?;
        Ok(Self::with_engine(engine))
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

    fn do_step(&mut self, v: &mut Values, _: f64, _: f64, _: &mut Log) -> Result<(), ModelError> {
        self.evaluate(v);
        Ok(())
    }

    fn save_state(&self) -> Result<serde_json::Value, StateError> {
        // NC memory may hold NaN, which JSON cannot: store the bit patterns.
        let bits: Vec<u64> = self.engine.memory().iter().map(|x| x.to_bits()).collect();
        Ok(serde_json::to_value(bits)?)
    }

    fn load_state(&mut self, state: serde_json::Value, _: &Values) -> Result<(), StateError> {
        let bits: Vec<u64> = serde_json::from_value(state)?;
        let mem: Vec<f64> = bits.into_iter().map(f64::from_bits).collect();
        self.engine
            .set_memory(&mem)
            .map_err(|e| StateError::Rebuild(e.to_string()))
    }
}

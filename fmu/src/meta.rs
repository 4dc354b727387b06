//! Variable metadata: the one source of truth for both the C ABI (value-reference
//! table, which variable may be set when) and the generated modelDescription.xml.

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

/// An FMI value reference. Value references are unique across all types of one
/// model, so a type mismatch (`fmi2GetInteger` on a Real) is detected and reported.
pub type Vr = u32;

/// The FMI base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum VarType {
    /// `fmi2Real` (f64).
    Real,
    /// `fmi2Integer` (i32).
    Integer,
    /// `fmi2Boolean` (a C `int`, 0 or 1 on the wire).
    Boolean,
    /// `fmi2String` (NUL-terminated UTF-8).
    String,
}

impl VarType {
    /// The XML element name (`Real`, `Integer`, …).
    pub fn xml_name(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        }
    }
}

/// FMI causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Causality {
    /// Set by the user before initialization.
    Parameter,
    /// Computed from parameters during initialization.
    CalculatedParameter,
    /// Set by the master at every communication point.
    Input,
    /// Computed by the FMU.
    Output,
    /// Internal, exposed for inspection.
    Local,
}

impl Causality {
    /// The XML attribute value.
    pub fn xml_name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
        }
    }
}

/// FMI variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Variability {
    /// Never changes.
    Constant,
    /// Fixed after initialization.
    Fixed,
    /// May change at communication points (between steps).
    Tunable,
    /// Changes only at communication points.
    Discrete,
    /// May change at any time (Real only).
    Continuous,
}

impl Variability {
    /// The XML attribute value.
    pub fn xml_name(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// FMI `initial` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Initial {
    /// Initialized with the start value.
    Exact,
    /// The start value is a guess.
    Approx,
    /// Computed by the FMU during initialization.
    Calculated,
}

impl Initial {
    /// The XML attribute value.
    pub fn xml_name(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        }
    }
}

/// A value of one of the four FMI types.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Value {
    /// A Real.
    Real(f64),
    /// An Integer.
    Integer(i32),
    /// A Boolean.
    Boolean(bool),
    /// A String.
    String(String),
}

impl Value {
    /// The type of this value.
    pub fn ty(&self) -> VarType {
        match self {
            Value::Real(_) => VarType::Real,
            Value::Integer(_) => VarType::Integer,
            Value::Boolean(_) => VarType::Boolean,
            Value::String(_) => VarType::String,
        }
    }

    /// The value as written in a `start` attribute.
    pub fn xml_text(&self) -> String {
        match self {
            Value::Real(x) => format_real(*x),
            Value::Integer(i) => i.to_string(),
            Value::Boolean(b) => b.to_string(),
            Value::String(s) => s.clone(),
        }
    }
}

/// Formats a Real so that it reads back exactly (Rust's shortest round-trip form).
pub fn format_real(x: f64) -> String {
    if x.is_finite() && x == x.trunc() && x.abs() < 1e15 {
        format!("{x:.1}")
    } else {
        format!("{x:?}")
    }
}

/// One model variable with everything modelDescription.xml says about it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Variable {
    /// Value reference (unique across types within a model).
    pub vr: Vr,
    /// Name, possibly structured (`leader.x`).
    pub name: String,
    /// Base type.
    pub ty: VarType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// `initial`, when it is written explicitly.
    pub initial: Option<Initial>,
    /// Start value (required for inputs, parameters and exact/approx initials).
    pub start: Option<Value>,
    /// Unit name declared in UnitDefinitions (`cm`, `s`, `rad`, `cm/s`, `rad/s`).
    pub unit: Option<String>,
    /// Human description.
    pub description: String,
    /// For outputs: the inputs it depends on directly (direct feedthrough).
    pub depends_on: Vec<Vr>,
}

impl Variable {
    fn new(vr: Vr, name: &str, start: Option<Value>, ty: VarType, causality: Causality) -> Self {
        let variability = match (causality, ty) {
            (Causality::Parameter | Causality::CalculatedParameter, _) => Variability::Fixed,
            (_, VarType::Real) => Variability::Continuous,
            _ => Variability::Discrete,
        };
        let initial = match causality {
            Causality::Parameter => Some(Initial::Exact),
            Causality::Input => None,
            Causality::Output | Causality::CalculatedParameter | Causality::Local => {
                Some(Initial::Calculated)
            }
        };
        Variable {
            vr,
            name: name.to_string(),
            ty,
            causality,
            variability,
            initial,
            start,
            unit: None,
            description: String::new(),
            depends_on: Vec::new(),
        }
    }

    /// A fixed parameter with its start value.
    pub fn parameter(vr: Vr, name: &str, start: Value) -> Self {
        let ty = start.ty();
        Variable::new(vr, name, Some(start), ty, Causality::Parameter)
    }

    /// An input with its start value (continuous for Reals, discrete otherwise).
    pub fn input(vr: Vr, name: &str, start: Value) -> Self {
        let ty = start.ty();
        Variable::new(vr, name, Some(start), ty, Causality::Input)
    }

    /// An output computed by the FMU (initial = calculated, no start value).
    pub fn output(vr: Vr, name: &str, ty: VarType) -> Self {
        Variable::new(vr, name, None, ty, Causality::Output)
    }

    /// A local variable computed by the FMU, exposed for inspection.
    pub fn local(vr: Vr, name: &str, ty: VarType) -> Self {
        Variable::new(vr, name, None, ty, Causality::Local)
    }

    /// Sets the unit.
    pub fn unit(mut self, unit: &str) -> Self {
        self.unit = Some(unit.to_string());
        self
    }

    /// Sets the description.
    pub fn doc(mut self, text: &str) -> Self {
        self.description = text.to_string();
        self
    }

    /// Makes a parameter tunable (settable between steps).
    pub fn tunable(mut self) -> Self {
        self.variability = Variability::Tunable;
        self
    }

    /// Declares the inputs this output depends on directly.
    pub fn depends(mut self, inputs: &[Vr]) -> Self {
        self.depends_on = inputs.to_vec();
        self
    }
}

/// The `DefaultExperiment` element.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DefaultExperiment {
    /// Start time, s.
    pub start_time: f64,
    /// Stop time, s.
    pub stop_time: f64,
    /// Suggested communication step, s.
    pub step_size: f64,
}

/// Everything known about one model: what the FMU serves and what the XML says.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelInfo {
    /// `modelName` (also the default `modelIdentifier`).
    pub model_name: String,
    /// One-line description.
    pub description: String,
    /// Which implementation serves it.
    pub kind: crate::registry::ModelKind,
    /// Variables, in value-reference order (vr = index).
    pub variables: Vec<Variable>,
    /// The default experiment.
    pub default_experiment: DefaultExperiment,
    /// Files that go into `resources/` (name, content).
    pub resources: Vec<(String, Vec<u8>)>,
    /// Content the GUID is derived from besides the variables (e.g. the FCL text).
    pub guid_seed: String,
}

impl ModelInfo {
    /// The stable GUID: a SHA-256 of the model kind, the variable metadata and the
    /// GUID seed, written as a braced UUID. It changes whenever the interface does.
    pub fn guid(&self) -> String {
        let mut h = Sha256::new();
        h.update(format!("{:?}\n", self.kind));
        h.update(serde_json::to_string(&self.variables).unwrap_or_default());
        h.update(b"\n");
        h.update(self.guid_seed.as_bytes());
        let d = h.finalize();
        let hex: String = d.iter().take(16).map(|b| format!("{b:02x}")).collect();
        format!(
            "{{{}-{}-{}-{}-{}}}",
            &hex[0..8],
            &hex[8..12],
            &hex[12..16],
            &hex[16..20],
            &hex[20..32]
        )
    }

    /// The variable with value reference `vr`.
    pub fn variable(&self, vr: Vr) -> Option<&Variable> {
        self.variables.get(vr as usize).filter(|v| v.vr == vr)
    }

    /// The variable named `name`.
    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// Checks the internal consistency every model must have: dense value
    /// references, unique names, start values of the declared type, dependencies
    /// that name inputs.
    pub fn check(&self) -> Result<(), String> {
        let mut names = std::collections::HashSet::new();
        for (i, v) in self.variables.iter().enumerate() {
            if v.vr as usize != i {
                return Err(format!("{}: vr {} at position {i}", v.name, v.vr));
            }
            if !names.insert(v.name.as_str()) {
                return Err(format!("duplicate variable name {}", v.name));
            }
            if let Some(s) = &v.start {
                if s.ty() != v.ty {
                    return Err(format!("{}: start value of the wrong type", v.name));
                }
            }
            let needs_start = matches!(v.causality, Causality::Parameter | Causality::Input)
                || matches!(v.initial, Some(Initial::Exact | Initial::Approx));
            if needs_start != v.start.is_some() {
                return Err(format!("{}: start value presence is wrong", v.name));
            }
            if v.ty != VarType::Real && v.variability == Variability::Continuous {
                return Err(format!("{}: only Reals may be continuous", v.name));
            }
            for d in &v.depends_on {
                match self.variable(*d) {
                    Some(dv) if dv.causality == Causality::Input => {}
                    _ => return Err(format!("{}: dependency {d} is not an input", v.name)),
                }
            }
        }
        Ok(())
    }
}

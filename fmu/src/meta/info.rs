//! Everything known about one model: its variables, default experiment,
//! resources and GUID.

use super::types::{Causality, Initial, VarType, Variability, Vr};
use super::variable::Variable;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

/// The units every FMU declares (name, BaseUnit attributes). `cm`, `s` and `rad`
/// are the model's units; `cm/s` and `rad/s` are their rates.
pub const UNITS: [(&str, &[(&str, &str)]); 5] = [
    ("cm", &[("m", "1"), ("factor", "0.01")]),
    ("s", &[("s", "1")]),
    ("rad", &[("rad", "1")]),
    ("cm/s", &[("m", "1"), ("s", "-1"), ("factor", "0.01")]),
    ("rad/s", &[("s", "-1"), ("rad", "1")]),
];

/// Which implementation serves a model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ModelKind {
    /// The WMRD block.
    Kinematics,
    /// The position-and-direction block.
    PositionDirection,
    /// The distance sensors with their memory.
    DistanceSensor,
    /// The complete robot.
    Robot,
    /// A controller from any FCL file.
    FuzzyController,
    /// A leader and its followers.
    Formation,
}

/// An inconsistency in a model's variable metadata (a defect of the model's table).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MetaError {
    /// Value references must equal the position in the table.
    #[error("{name}: vr {vr} at position {position}")]
    NotDense {
        /// The variable.
        name: String,
        /// Its value reference.
        vr: Vr,
        /// Its position.
        position: usize,
    },
    /// Two variables share a name.
    #[error("duplicate variable name {0}")]
    DuplicateName(String),
    /// A start value has another type than the variable.
    #[error("{0}: start value of the wrong type")]
    StartType(String),
    /// A start value is missing where FMI requires one, or present where it forbids one.
    #[error("{0}: start value presence is wrong")]
    StartPresence(String),
    /// A non-Real variable is continuous.
    #[error("{0}: only Reals may be continuous")]
    Continuous(String),
    /// A dependency names something other than an input.
    #[error("{name}: dependency {vr} is not an input")]
    Dependency {
        /// The output.
        name: String,
        /// The dependency.
        vr: Vr,
    },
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
    pub kind: ModelKind,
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
    /// The stable GUID: a SHA-256 of everything the modelDescription says about
    /// the model (name, description, kind, variables, default experiment) and of
    /// what it carries (the resources, the GUID seed: the FCL text of a
    /// controller), written as a braced UUID. A pure function of `self` (the
    /// runtime recognises built-in models by recomputing it): equal metadata
    /// gives equal GUIDs, and any change of name or interface a new one. The
    /// generation date is not part of it.
    pub fn guid(&self) -> String {
        let ModelInfo {
            model_name,
            description,
            kind,
            variables,
            default_experiment,
            resources,
            guid_seed,
        } = self;
        let mut h = Sha256::new();
        // Each part length-prefixed, so no two different models hash the same text.
        let mut part = |label: &str, bytes: &[u8]| {
            h.update(label.as_bytes());
            h.update((bytes.len() as u64).to_le_bytes());
            h.update(bytes);
        };
        part("modelName", model_name.as_bytes());
        part("description", description.as_bytes());
        part("kind", format!("{kind:?}").as_bytes());
        part(
            "variables",
            serde_json::to_string(variables)
                .unwrap_or_default()
                .as_bytes(),
        );
        part(
            "defaultExperiment",
            serde_json::to_string(default_experiment)
                .unwrap_or_default()
                .as_bytes(),
        );
        for (name, data) in resources {
            part("resourceName", name.as_bytes());
            part("resource", data);
        }
        part("guidSeed", guid_seed.as_bytes());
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
    pub fn check(&self) -> Result<(), MetaError> {
        let mut names = std::collections::HashSet::new();
        for (i, v) in self.variables.iter().enumerate() {
            let name = || v.name.clone();
            if v.vr as usize != i {
                return Err(MetaError::NotDense {
                    name: name(),
                    vr: v.vr,
                    position: i,
                });
            }
            if !names.insert(v.name.as_str()) {
                return Err(MetaError::DuplicateName(name()));
            }
            if v.start.as_ref().is_some_and(|s| s.ty() != v.ty) {
                return Err(MetaError::StartType(name()));
            }
            let needs_start = matches!(v.causality, Causality::Parameter | Causality::Input)
                || matches!(v.initial, Some(Initial::Exact | Initial::Approx));
            if needs_start != v.start.is_some() {
                return Err(MetaError::StartPresence(name()));
            }
            if v.ty != VarType::Real && v.variability == Variability::Continuous {
                return Err(MetaError::Continuous(name()));
            }
            for &d in &v.depends_on {
                match self.variable(d) {
                    Some(dv) if dv.causality == Causality::Input => {}
                    _ => {
                        return Err(MetaError::Dependency {
                            name: name(),
                            vr: d,
                        })
                    }
                }
            }
        }
        Ok(())
    }
}

//! The FMI vocabulary of a variable: base type, causality, variability,
//! `initial`, and values of the four types.

use serde::{Deserialize, Serialize};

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

impl Causality {
    /// The variability of a variable of this causality and type unless declared
    /// otherwise: parameters are fixed, other Reals continuous, the rest discrete.
    pub const fn default_variability(self, ty: VarType) -> Variability {
        match (self, ty) {
            (Causality::Parameter | Causality::CalculatedParameter, _) => Variability::Fixed,
            (_, VarType::Real) => Variability::Continuous,
            _ => Variability::Discrete,
        }
    }

    /// The `initial` attribute written for this causality (none for inputs).
    pub const fn default_initial(self) -> Option<Initial> {
        match self {
            Causality::Parameter => Some(Initial::Exact),
            Causality::Input => None,
            Causality::Output | Causality::CalculatedParameter | Causality::Local => {
                Some(Initial::Calculated)
            }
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

/// The form a String variable's text must have, checked by `fmi2SetString`
/// before the value is stored.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum TextFormat {
    /// Obstacle segments `"x1 y1 x2 y2; …"` in cm (`models::obstacles`).
    Obstacles,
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

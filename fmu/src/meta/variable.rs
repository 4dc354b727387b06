//! One resolved model variable: what modelDescription.xml says about it and what
//! the C ABI checks (type, causality, variability). Models declare their variables
//! in tables ([`super::table`]); this is the form those tables resolve to.

use super::types::{Causality, Initial, Value, VarType, Variability, Vr};
use serde::{Deserialize, Serialize};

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
        let variability = causality.default_variability(ty);
        let initial = causality.default_initial();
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

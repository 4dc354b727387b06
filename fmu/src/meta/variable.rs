//! One resolved model variable: what modelDescription.xml says about it and what
//! the C ABI checks (type, causality, variability). Models declare their variables
//! in tables ([`super::table`]); this is the form those tables resolve to.

use super::types::{format_real, Causality, Initial, TextFormat, Value, VarType, Variability, Vr};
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
    /// Smallest allowed value (Real and Integer; `min` in the XML). `fmi2Set*`
    /// refuses a value below it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min: Option<f64>,
    /// Largest allowed value (Real and Integer; `max` in the XML).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max: Option<f64>,
    /// For Strings: the form the text must have; `fmi2SetString` checks it at once.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub format: Option<TextFormat>,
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
            min: None,
            max: None,
            format: None,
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

    /// Sets the allowed range `min ..= max` (Real and Integer variables).
    pub fn range(mut self, min: f64, max: f64) -> Self {
        self.min = Some(min);
        self.max = Some(max);
        self
    }

    /// Sets the form a String variable's text must have.
    pub fn format(mut self, format: TextFormat) -> Self {
        self.format = Some(format);
        self
    }

    /// Why `x` is not an allowed value of this variable (NaN, ±inf, or outside
    /// `min ..= max`), or `None` when it is.
    pub fn refuse_real(&self, x: f64) -> Option<String> {
        if x.is_nan() {
            return Some(format!("{} cannot be set to NaN", self.name));
        }
        if x.is_infinite() {
            let sign = if x > 0.0 { "+" } else { "-" };
            return Some(format!("{} cannot be set to {sign}infinity", self.name));
        }
        self.refuse_outside(x, &format_real(x))
    }

    /// Why `i` is not an allowed value of this Integer (outside `min ..= max`),
    /// or `None` when it is.
    pub fn refuse_integer(&self, i: i32) -> Option<String> {
        self.refuse_outside(f64::from(i), &i.to_string())
    }

    fn refuse_outside(&self, x: f64, text: &str) -> Option<String> {
        let below = self.min.is_some_and(|m| x < m);
        let above = self.max.is_some_and(|m| x > m);
        if !(below || above) {
            return None;
        }
        let bound = |b: Option<f64>| b.map(|b| self.bound_text(b));
        let range = match (bound(self.min), bound(self.max)) {
            (Some(lo), Some(hi)) => format!("the range {lo} .. {hi}"),
            (Some(lo), None) => format!("the range from {lo} up"),
            (None, Some(hi)) => format!("the range up to {hi}"),
            (None, None) => String::new(),
        };
        let unit = self
            .unit
            .as_deref()
            .map(|u| format!(" {u}"))
            .unwrap_or_default();
        Some(format!(
            "{} cannot be set to {text}: outside {range}{unit}",
            self.name
        ))
    }

    /// A bound as written in the XML (an integer for Integer variables).
    pub fn bound_text(&self, b: f64) -> String {
        match self.ty {
            VarType::Integer if b.is_finite() => format!("{}", b as i64),
            _ => format_real(b),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_refuse_values_outside_them_in_plain_words() {
        let n = Variable::input(0, "n", Value::Integer(2)).range(1.0, 5.0);
        assert_eq!(n.refuse_integer(1), None);
        assert_eq!(n.refuse_integer(5), None);
        assert_eq!(
            n.refuse_integer(6).as_deref(),
            Some("n cannot be set to 6: outside the range 1 .. 5")
        );
        let x = Variable::input(1, "x", Value::Real(0.0))
            .unit("cm")
            .range(-0.5, 2.0);
        assert_eq!(x.refuse_real(2.0), None);
        assert_eq!(
            x.refuse_real(-0.75).as_deref(),
            Some("x cannot be set to -0.75: outside the range -0.5 .. 2.0 cm")
        );
        let mut low = Variable::input(2, "y", Value::Real(0.0));
        low.min = Some(0.0);
        assert_eq!(
            low.refuse_real(-1.0).as_deref(),
            Some("y cannot be set to -1.0: outside the range from 0.0 up")
        );
        // Without a range only NaN and infinities are refused.
        let free = Variable::input(3, "z", Value::Real(0.0));
        assert_eq!(free.refuse_real(1e300), None);
        assert_eq!(
            free.refuse_real(f64::NEG_INFINITY).as_deref(),
            Some("z cannot be set to -infinity")
        );
        assert_eq!(
            free.refuse_real(f64::NAN).as_deref(),
            Some("z cannot be set to NaN")
        );
        assert_eq!(free.refuse_integer(i32::MIN), None);
    }
}

//! A variable value of any FMI base type, compared bitwise.

/// The value of one scalar variable.
#[derive(Debug, Clone)]
pub enum Value {
    /// A Real.
    Real(f64),
    /// An Integer or Enumeration.
    Integer(i32),
    /// A Boolean.
    Boolean(bool),
    /// A String.
    String(String),
}

/// Bitwise equality: two Reals are equal only when their bit patterns are, so NaN equals
/// the same NaN and 0.0 differs from -0.0. This is what "bitwise identical" means in the
/// round-trip and isolation tests.
impl PartialEq for Value {
    fn eq(&self, other: &Value) -> bool {
        match (self, other) {
            (Value::Real(a), Value::Real(b)) => a.to_bits() == b.to_bits(),
            (Value::Integer(a), Value::Integer(b)) => a == b,
            (Value::Boolean(a), Value::Boolean(b)) => a == b,
            (Value::String(a), Value::String(b)) => a == b,
            _ => false,
        }
    }
}

impl Eq for Value {}

impl Value {
    /// The Real inside, if this is one.
    pub fn as_real(&self) -> Option<f64> {
        match self {
            Value::Real(v) => Some(*v),
            _ => None,
        }
    }
}

impl std::fmt::Display for Value {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Value::Real(v) => write!(f, "{v:e}"),
            Value::Integer(v) => write!(f, "{v}"),
            Value::Boolean(v) => write!(f, "{v}"),
            Value::String(v) => write!(f, "{v:?}"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reals_compare_by_bits() {
        assert_eq!(Value::Real(f64::NAN), Value::Real(f64::NAN));
        assert_ne!(Value::Real(0.0), Value::Real(-0.0));
        assert_ne!(Value::Real(1.0), Value::Real(1.0 + f64::EPSILON));
        assert_ne!(Value::Real(1.0), Value::Integer(1));
        assert_eq!(Value::String("a".into()), Value::String("a".into()));
    }
}

//! The error of a bad parameter value, shared by the blocks and controllers that
//! check their parameters (kinematics, sensors, memory, reflex, formation links and
//! switches).

use thiserror::Error;

/// A parameter that is out of its allowed range or not one of its allowed words.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ParamError {
    /// A number outside its allowed range.
    #[error("{name} must be {rule}, got {value}")]
    OutOfRange {
        /// The parameter, as the user knows it (e.g. `wheel_base`, `reflex margin`).
        name: String,
        /// What it must be (e.g. `> 0 cm`).
        rule: &'static str,
        /// What it is.
        value: f64,
    },
    /// A number that must not be below another parameter.
    #[error("{name} ({value}) must be finite and >= {bound_name} ({bound})")]
    Below {
        /// The parameter.
        name: &'static str,
        /// Its value.
        value: f64,
        /// The parameter it must not be below.
        bound_name: &'static str,
        /// That parameter's value.
        bound: f64,
    },
    /// A word that is not one of the allowed ones.
    #[error("unknown {what} \"{got}\" (expected {expected})")]
    UnknownWord {
        /// What the word names (e.g. `drop policy`).
        what: &'static str,
        /// The word given.
        got: String,
        /// The allowed words, for the message.
        expected: &'static str,
    },
    /// A sensor set without rays.
    #[error("at least one sensor angle is needed")]
    NoRays,
    /// A sensor angle that is not a finite number.
    #[error("sensor angle {0} is not finite")]
    NonFiniteAngle(f64),
}

impl ParamError {
    /// [`ParamError::OutOfRange`] for parameter `name`, which must be `rule`.
    pub fn out_of_range(name: impl Into<String>, rule: &'static str, value: f64) -> ParamError {
        ParamError::OutOfRange {
            name: name.into(),
            rule,
            value,
        }
    }
}

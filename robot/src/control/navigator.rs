//! The navigation controller a robot drives with: the fuzzy one or the reactive
//! baseline.

use super::fuzzy::FuzzyNavigator;
use super::reactive::{NavInput, ReactiveParams};

/// Either navigation controller.
#[derive(Debug)]
pub enum Navigator {
    /// The fuzzy controller.
    Fuzzy(FuzzyNavigator),
    /// The reactive baseline.
    Reactive(ReactiveParams),
}

impl Navigator {
    /// Wheel speeds `(v_left, v_right)` for `input`; `range` and `wheel_base` are the
    /// robot's sensor range and wheel base (used by the reactive baseline).
    pub fn command(&mut self, input: &NavInput, range: f64, wheel_base: f64) -> (f64, f64) {
        match self {
            Navigator::Fuzzy(f) => f.command(input),
            Navigator::Reactive(r) => r.command(input, range, wheel_base),
        }
    }
}

//! Fired conclusions and the T-norm of each activation operator.

use crate::model::{Activation, TNorm};

/// One conclusion that fired: term, degree and activation operator.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Act {
    pub term: u32,
    pub w: f64,
    pub act: Activation,
}

/// The T-norm an activation operator applies.
pub(crate) fn act_tnorm(a: Activation) -> TNorm {
    match a {
        Activation::Min => TNorm::Min,
        Activation::Prod => TNorm::Prod,
        Activation::BoundedDifference => TNorm::BoundedDifference,
        Activation::DrasticProduct => TNorm::DrasticProduct,
        Activation::EinsteinProduct => TNorm::EinsteinProduct,
        Activation::HamacherProduct => TNorm::HamacherProduct,
        Activation::NilpotentMinimum => TNorm::NilpotentMinimum,
    }
}

/// How many activation operators there are.
pub(crate) const N_ACT: usize = 7;

/// A dense index of an activation operator, below [`N_ACT`].
pub(crate) fn act_index(a: Activation) -> usize {
    match a {
        Activation::Min => 0,
        Activation::Prod => 1,
        Activation::BoundedDifference => 2,
        Activation::DrasticProduct => 3,
        Activation::EinsteinProduct => 4,
        Activation::HamacherProduct => 5,
        Activation::NilpotentMinimum => 6,
    }
}

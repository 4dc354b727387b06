//! fuzzylite's tolerant comparisons with a chosen tolerance (`1e-6` for
//! conformance, 0 for the exact shape).

use crate::engine::norms::{is_eq_tol, is_ge_tol, is_gt_tol, is_le_tol, is_lt_tol};

/// A comparison tolerance.
#[derive(Clone, Copy)]
pub(crate) struct Tol(pub f64);

impl Tol {
    #[inline]
    pub(crate) fn lt(self, a: f64, b: f64) -> bool {
        is_lt_tol(a, b, self.0)
    }
    #[inline]
    pub(crate) fn le(self, a: f64, b: f64) -> bool {
        is_le_tol(a, b, self.0)
    }
    #[inline]
    pub(crate) fn gt(self, a: f64, b: f64) -> bool {
        is_gt_tol(a, b, self.0)
    }
    #[inline]
    pub(crate) fn ge(self, a: f64, b: f64) -> bool {
        is_ge_tol(a, b, self.0)
    }
    #[inline]
    pub(crate) fn eq(self, a: f64, b: f64) -> bool {
        is_eq_tol(a, b, self.0)
    }
}

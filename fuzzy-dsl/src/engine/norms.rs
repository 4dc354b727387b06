//! T-norms, S-norms, hedges and fuzzylite's tolerant comparisons.
//!
//! Every formula is the one fuzzylite 6 uses, written in the same operation
//! order so that the `resolution` mode can reproduce its results bit for bit.
//! fuzzylite compares with an absolute tolerance of `1e-6` ([`MACHEPS`]) in
//! several places (drastic, nilpotent and Hamacher norms, rule firing); those
//! comparisons are reproduced here.

use crate::model::{Hedge, SNorm, TNorm};

/// fuzzylite's default comparison tolerance (`fuzzylite::macheps()`).
pub const MACHEPS: f64 = 1e-6;

/// `a == b` within `tol` (fuzzylite `Op::isEq`; NaN equals NaN).
#[inline]
pub(crate) fn is_eq_tol(a: f64, b: f64, tol: f64) -> bool {
    a == b || (a - b).abs() < tol || (a.is_nan() && b.is_nan())
}

/// fuzzylite `Op::isEq` with the default tolerance.
#[inline]
pub(crate) fn is_eq(a: f64, b: f64) -> bool {
    is_eq_tol(a, b, MACHEPS)
}

/// fuzzylite `Op::isLt`.
#[inline]
pub(crate) fn is_lt_tol(a: f64, b: f64, tol: f64) -> bool {
    !is_eq_tol(a, b, tol) && a < b
}

/// fuzzylite `Op::isLE`.
#[inline]
pub(crate) fn is_le_tol(a: f64, b: f64, tol: f64) -> bool {
    is_eq_tol(a, b, tol) || a < b
}

/// fuzzylite `Op::isGt`.
#[inline]
pub(crate) fn is_gt_tol(a: f64, b: f64, tol: f64) -> bool {
    !is_eq_tol(a, b, tol) && a > b
}

/// fuzzylite `Op::isGE`.
#[inline]
pub(crate) fn is_ge_tol(a: f64, b: f64, tol: f64) -> bool {
    is_eq_tol(a, b, tol) || a > b
}

/// fuzzylite `Op::isGt` with the default tolerance.
#[inline]
pub(crate) fn is_gt(a: f64, b: f64) -> bool {
    is_gt_tol(a, b, MACHEPS)
}

/// fuzzylite `Op::isLt` with the default tolerance.
#[inline]
pub(crate) fn is_lt(a: f64, b: f64) -> bool {
    is_lt_tol(a, b, MACHEPS)
}

/// fuzzylite `Op::isLE` with the default tolerance.
#[inline]
pub(crate) fn is_le(a: f64, b: f64) -> bool {
    is_le_tol(a, b, MACHEPS)
}

/// fuzzylite `Op::isGE` with the default tolerance.
#[inline]
pub(crate) fn is_ge(a: f64, b: f64) -> bool {
    is_ge_tol(a, b, MACHEPS)
}

/// fuzzylite `Op::min`: a NaN argument is ignored.
#[inline]
pub(crate) fn fl_min(a: f64, b: f64) -> f64 {
    if a.is_nan() {
        b
    } else if b.is_nan() || a < b {
        a
    } else {
        b
    }
}

/// fuzzylite `Op::max`: a NaN argument is ignored.
#[inline]
pub(crate) fn fl_max(a: f64, b: f64) -> f64 {
    if a.is_nan() {
        b
    } else if b.is_nan() || a > b {
        a
    } else {
        b
    }
}

/// Applies a T-norm (fuzzylite 6 formulas).
///
/// | norm | formula |
/// |---|---|
/// | MIN | min(a, b) |
/// | PROD | a·b |
/// | BDIF | max(0, a + b − 1) |
/// | DPROD | min(a, b) if max(a, b) = 1 (±1e-6), else 0 |
/// | EPROD | a·b / (2 − (a + b − a·b)) |
/// | HPROD | 0 if a + b = 0 (±1e-6), else a·b / (a + b − a·b) |
/// | NMIN | min(a, b) if a + b > 1 (beyond 1e-6), else 0 |
#[inline]
pub fn tnorm(norm: TNorm, a: f64, b: f64) -> f64 {
    match norm {
        TNorm::Min => fl_min(a, b),
        TNorm::Prod => a * b,
        TNorm::BoundedDifference => fl_max(0.0, a + b - 1.0),
        TNorm::DrasticProduct => {
            if is_eq(fl_max(a, b), 1.0) {
                fl_min(a, b)
            } else {
                0.0
            }
        }
        TNorm::EinsteinProduct => (a * b) / (2.0 - (a + b - a * b)),
        TNorm::HamacherProduct => {
            if is_eq(a + b, 0.0) {
                0.0
            } else {
                (a * b) / (a + b - a * b)
            }
        }
        TNorm::NilpotentMinimum => {
            if is_gt(a + b, 1.0) {
                fl_min(a, b)
            } else {
                0.0
            }
        }
    }
}

/// Applies an S-norm (fuzzylite 6 formulas).
///
/// | norm | formula |
/// |---|---|
/// | MAX | max(a, b) |
/// | ASUM / PROBOR | a + b − a·b |
/// | BSUM | min(1, a + b) |
/// | DSUM | max(a, b) if min(a, b) = 0 (±1e-6), else 1 |
/// | ESUM | (a + b) / (1 + a·b) |
/// | HSUM | 1 if a·b = 1 (±1e-6), else (a + b − 2ab) / (1 − ab) |
/// | NMAX | max(a, b) if a + b < 1 (beyond 1e-6), else 1 |
/// | NSUM | (a + b) / max(1, a + b) |
/// | SUM | a + b (jFuzzyLogic's unbounded sum) |
#[inline]
pub fn snorm(norm: SNorm, a: f64, b: f64) -> f64 {
    match norm {
        SNorm::Max => fl_max(a, b),
        SNorm::ProbabilisticSum => a + b - (a * b),
        SNorm::BoundedSum => fl_min(1.0, a + b),
        SNorm::DrasticSum => {
            if is_eq(fl_min(a, b), 0.0) {
                fl_max(a, b)
            } else {
                1.0
            }
        }
        SNorm::EinsteinSum => (a + b) / (1.0 + a * b),
        SNorm::HamacherSum => {
            if is_eq(a * b, 1.0) {
                1.0
            } else {
                (a + b - 2.0 * a * b) / (1.0 - a * b)
            }
        }
        SNorm::NilpotentMaximum => {
            if is_lt(a + b, 1.0) {
                fl_max(a, b)
            } else {
                1.0
            }
        }
        SNorm::NormalizedSum => (a + b) / fl_max(1.0, a + b),
        SNorm::UnboundedSum => a + b,
    }
}

/// Applies a hedge (fuzzylite 6 formulas).
///
/// * `not`: 1 − x
/// * `very`: x²
/// * `somewhat`: √x
/// * `extremely`: 2x² if x ≤ 0.5 (±1e-6), else 1 − 2(1 − x)² (fuzzylite's
///   contrast intensification; Octave/MATLAB use x³ instead)
/// * `seldom`: √(x/2) if x ≤ 0.5 (±1e-6), else 1 − √((1 − x)/2)
/// * `any`: 1
#[inline]
pub fn hedge(h: Hedge, x: f64) -> f64 {
    match h {
        Hedge::Not => 1.0 - x,
        Hedge::Very => x * x,
        Hedge::Somewhat => x.sqrt(),
        Hedge::Extremely => {
            if is_le(x, 0.5) {
                2.0 * x * x
            } else {
                1.0 - 2.0 * (1.0 - x) * (1.0 - x)
            }
        }
        Hedge::Seldom => {
            if is_le(x, 0.5) {
                (0.5 * x).sqrt()
            } else {
                1.0 - (0.5 * (1.0 - x)).sqrt()
            }
        }
        Hedge::Any => 1.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const ALL_T: [TNorm; 7] = [
        TNorm::Min,
        TNorm::Prod,
        TNorm::BoundedDifference,
        TNorm::DrasticProduct,
        TNorm::EinsteinProduct,
        TNorm::HamacherProduct,
        TNorm::NilpotentMinimum,
    ];
    const ALL_S: [SNorm; 9] = [
        SNorm::Max,
        SNorm::ProbabilisticSum,
        SNorm::BoundedSum,
        SNorm::DrasticSum,
        SNorm::EinsteinSum,
        SNorm::HamacherSum,
        SNorm::NilpotentMaximum,
        SNorm::NormalizedSum,
        SNorm::UnboundedSum,
    ];

    #[test]
    fn tnorms_hand_values() {
        let (a, b) = (0.6, 0.8);
        assert_eq!(tnorm(TNorm::Min, a, b), 0.6);
        assert!((tnorm(TNorm::Prod, a, b) - 0.48).abs() < 1e-15);
        assert!((tnorm(TNorm::BoundedDifference, a, b) - 0.4).abs() < 1e-15);
        assert_eq!(tnorm(TNorm::BoundedDifference, 0.3, 0.4), 0.0);
        assert_eq!(tnorm(TNorm::DrasticProduct, a, b), 0.0);
        assert_eq!(tnorm(TNorm::DrasticProduct, 1.0, b), 0.8);
        // 0.48 / (2 - 0.92) = 0.4444…
        assert!((tnorm(TNorm::EinsteinProduct, a, b) - 0.48 / 1.08).abs() < 1e-15);
        // 0.48 / 0.92
        assert!((tnorm(TNorm::HamacherProduct, a, b) - 0.48 / 0.92).abs() < 1e-15);
        assert_eq!(tnorm(TNorm::HamacherProduct, 0.0, 0.0), 0.0);
        assert_eq!(tnorm(TNorm::NilpotentMinimum, a, b), 0.6);
        assert_eq!(tnorm(TNorm::NilpotentMinimum, 0.3, 0.4), 0.0);
    }

    #[test]
    fn snorms_hand_values() {
        let (a, b) = (0.6, 0.8);
        assert_eq!(snorm(SNorm::Max, a, b), 0.8);
        assert!((snorm(SNorm::ProbabilisticSum, a, b) - 0.92).abs() < 1e-15);
        assert_eq!(snorm(SNorm::BoundedSum, a, b), 1.0);
        assert!((snorm(SNorm::BoundedSum, 0.2, 0.3) - 0.5).abs() < 1e-15);
        assert_eq!(snorm(SNorm::DrasticSum, a, b), 1.0);
        assert_eq!(snorm(SNorm::DrasticSum, 0.0, b), 0.8);
        assert!((snorm(SNorm::EinsteinSum, a, b) - 1.4 / 1.48).abs() < 1e-15);
        assert!((snorm(SNorm::HamacherSum, a, b) - (1.4 - 0.96) / 0.52).abs() < 1e-15);
        assert_eq!(snorm(SNorm::HamacherSum, 1.0, 1.0), 1.0);
        assert_eq!(snorm(SNorm::NilpotentMaximum, a, b), 1.0);
        assert_eq!(snorm(SNorm::NilpotentMaximum, 0.2, 0.3), 0.3);
        assert_eq!(snorm(SNorm::NormalizedSum, a, b), 1.0);
        assert!((snorm(SNorm::NormalizedSum, 0.2, 0.3) - 0.5).abs() < 1e-15);
        assert!((snorm(SNorm::UnboundedSum, a, b) - 1.4).abs() < 1e-15);
    }

    #[test]
    fn norm_identities() {
        for x in [0.0, 0.1, 0.5, 0.9, 1.0] {
            for t in ALL_T {
                assert!(
                    (tnorm(t, x, 1.0) - x).abs() < 1e-12,
                    "{t:?} identity at {x}"
                );
                assert_eq!(tnorm(t, x, 0.0), 0.0, "{t:?} annihilator at {x}");
            }
            for s in ALL_S {
                assert!(
                    (snorm(s, x, 0.0) - x).abs() < 1e-12,
                    "{s:?} identity at {x}"
                );
            }
        }
    }

    #[test]
    fn hedges_hand_values() {
        assert_eq!(hedge(Hedge::Not, 0.25), 0.75);
        assert_eq!(hedge(Hedge::Very, 0.5), 0.25);
        assert_eq!(hedge(Hedge::Somewhat, 0.25), 0.5);
        assert_eq!(hedge(Hedge::Extremely, 0.25), 0.125);
        assert!((hedge(Hedge::Extremely, 0.75) - 0.875).abs() < 1e-15);
        assert_eq!(hedge(Hedge::Seldom, 0.5), 0.5);
        assert!((hedge(Hedge::Seldom, 0.875) - 0.75).abs() < 1e-15);
        assert!((hedge(Hedge::Seldom, 0.125) - 0.25).abs() < 1e-15);
        assert_eq!(hedge(Hedge::Any, 0.0), 1.0);
    }

    #[test]
    fn nan_is_ignored_by_min_max() {
        assert_eq!(fl_min(f64::NAN, 0.3), 0.3);
        assert_eq!(fl_max(0.3, f64::NAN), 0.3);
        assert!(is_eq(1.0, 1.0 + 5e-7));
        assert!(!is_gt(5e-7, 0.0));
        assert!(is_gt(2e-6, 0.0));
    }
}

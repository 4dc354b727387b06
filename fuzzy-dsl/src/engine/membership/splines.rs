//! The quadratic-spline families, fuzzylite 6's formulas times the height
//! `h`: SShape, ZShape, PiShape.

use super::tol::Tol;

/// fuzzylite `SShape::membership` without the height.
#[inline]
fn s_curve((start, end): (f64, f64), x: f64, t: Tol) -> f64 {
    if t.le(x, start) {
        0.0
    } else if t.le(x, 0.5 * (start + end)) {
        let u = (x - start) / (end - start);
        2.0 * (u * u)
    } else if t.lt(x, end) {
        let u = (x - end) / (end - start);
        1.0 - 2.0 * (u * u)
    } else {
        1.0
    }
}

/// fuzzylite `ZShape::membership` without the height.
#[inline]
fn z_curve((start, end): (f64, f64), x: f64, t: Tol) -> f64 {
    if t.le(x, start) {
        1.0
    } else if t.le(x, 0.5 * (start + end)) {
        let u = (x - start) / (end - start);
        1.0 - 2.0 * (u * u)
    } else if t.lt(x, end) {
        let u = (x - end) / (end - start);
        2.0 * (u * u)
    } else {
        0.0
    }
}

/// fuzzylite `SShape::membership`, times `h`.
#[inline]
pub(crate) fn s_shape(h: f64, ends: (f64, f64), x: f64, t: Tol) -> f64 {
    h * s_curve(ends, x, t)
}

/// fuzzylite `ZShape::membership`, times `h`.
#[inline]
pub(crate) fn z_shape(h: f64, ends: (f64, f64), x: f64, t: Tol) -> f64 {
    h * z_curve(ends, x, t)
}

/// fuzzylite `PiShape::membership` (an S rising on `a..b` times a Z falling
/// on `c..d`), times `h`.
#[inline]
pub(crate) fn pi_shape(h: f64, (a, b, c, d): (f64, f64, f64, f64), x: f64, t: Tol) -> f64 {
    h * s_curve((a, b), x, t) * z_curve((c, d), x, t)
}

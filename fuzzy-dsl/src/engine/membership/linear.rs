//! The piecewise-linear families, fuzzylite 6's formulas (height applied by
//! the caller): point lists, triangle, trapezoid, rectangle, ramp, binary.

use super::tol::Tol;
use crate::engine::norms::fl_min;
use crate::model::Membership;

/// fuzzylite `Discrete::membership` over points sorted by x.
#[inline]
pub(crate) fn discrete(pts: &[(f64, f64)], x: f64, t: Tol) -> f64 {
    let n = pts.len();
    if n == 0 {
        return f64::NAN;
    }
    if t.le(x, pts[0].0) {
        return pts[0].1;
    }
    if t.ge(x, pts[n - 1].0) {
        return pts[n - 1].1;
    }
    // First index with x_i >= x (std::lower_bound); it exists because
    // x < x_{n-1} here.
    let mut lb = 0;
    while pts[lb].0 < x {
        lb += 1;
    }
    if t.eq(x, pts[lb].0) {
        return pts[lb].1;
    }
    // Now x_lb > x, so std::upper_bound is lb as well.
    let ((x0, y0), (x1, y1)) = (pts[lb - 1], pts[lb]);
    (y1 - y0) / (x1 - x0) * (x - x0) + y0
}

/// Returns `h·μ` as fuzzylite writes it (`h * (…)`), keeping its rounding.
#[inline]
pub(crate) fn triangle(h: f64, (a, b, c): (f64, f64, f64), x: f64, t: Tol) -> f64 {
    if t.lt(x, a) || t.gt(x, c) {
        return h * 0.0;
    }
    if t.eq(x, b) {
        return h * 1.0;
    }
    if t.lt(x, b) {
        if a == f64::NEG_INFINITY {
            return h * 1.0;
        }
        return h * (x - a) / (b - a);
    }
    if c == f64::INFINITY {
        return h * 1.0;
    }
    h * (c - x) / (c - b)
}

/// fuzzylite `Trapezoid::membership`, times `h`.
#[inline]
pub(crate) fn trapezoid(h: f64, (a, b, c, d): (f64, f64, f64, f64), x: f64, t: Tol) -> f64 {
    if t.lt(x, a) || t.gt(x, d) {
        return h * 0.0;
    }
    if t.lt(x, b) {
        if a == f64::NEG_INFINITY {
            return h * 1.0;
        }
        return h * fl_min(1.0, (x - a) / (b - a));
    }
    if t.le(x, c) {
        return h * 1.0;
    }
    if t.lt(x, d) {
        if d == f64::INFINITY {
            return h * 1.0;
        }
        return h * (d - x) / (d - c);
    }
    if d == f64::INFINITY {
        return h * 1.0;
    }
    h * 0.0
}

/// fuzzylite `Rectangle::membership`, times `h`.
#[inline]
pub(crate) fn rectangle(h: f64, (start, end): (f64, f64), x: f64, t: Tol) -> f64 {
    if t.ge(x, start) && t.le(x, end) {
        h * 1.0
    } else {
        h * 0.0
    }
}

/// fuzzylite `Ramp::membership`, times `h`.
#[inline]
pub(crate) fn ramp(h: f64, (start, end): (f64, f64), x: f64, t: Tol) -> f64 {
    if t.eq(start, end) {
        return h * 0.0;
    }
    if t.lt(start, end) {
        if t.le(x, start) {
            return h * 0.0;
        }
        if t.ge(x, end) {
            return h * 1.0;
        }
        h * (x - start) / (end - start)
    } else {
        if t.ge(x, start) {
            return h * 0.0;
        }
        if t.le(x, end) {
            return h * 1.0;
        }
        h * (start - x) / (start - end)
    }
}

/// fuzzylite `Binary::membership`, times `h`.
#[inline]
pub(crate) fn binary(h: f64, (start, direction): (f64, f64), x: f64, t: Tol) -> f64 {
    if direction > start && t.ge(x, start) {
        return h * 1.0;
    }
    if direction < start && t.le(x, start) {
        return h * 1.0;
    }
    h * 0.0
}

/// The knots `(x, μ)` (height `h` applied, flat extension beyond both ends)
/// of a piecewise-linear shape; `None` for the others. Infinite ends are
/// left out (the caller rejects what stays non-finite).
#[inline]
pub(crate) fn knots(shape: &Membership, h: f64) -> Option<Vec<(f64, f64)>> {
    Some(match *shape {
        Membership::Points(ref pts) | Membership::Discrete(ref pts) => {
            if pts.is_empty() {
                return None;
            }
            pts.iter().map(|&(x, y)| (x, h * y)).collect()
        }
        Membership::Triangle { a, b, c } => {
            let mut v = Vec::new();
            if a > f64::NEG_INFINITY {
                v.push((a, 0.0));
            }
            v.push((b, h));
            if c < f64::INFINITY {
                v.push((c, 0.0));
            }
            v
        }
        Membership::Trapezoid { a, b, c, d } => trapezoid_knots(h, (a, b, c, d)),
        Membership::Rectangle { start, end } => rectangle_knots(h, (start, end)),
        Membership::Ramp { start, end } => {
            if start == end {
                vec![(start, 0.0)]
            } else if start < end {
                vec![(start, 0.0), (end, h)]
            } else {
                vec![(end, h), (start, 0.0)]
            }
        }
        Membership::Binary { start, direction } => {
            if direction > start {
                vec![(start, 0.0), (start, h)]
            } else if direction < start {
                vec![(start, h), (start, 0.0)]
            } else {
                vec![(start, 0.0)]
            }
        }
        Membership::Constant(v) => vec![(0.0, v)],
        _ => return None,
    })
}

#[inline]
fn trapezoid_knots(h: f64, (a, b, c, d): (f64, f64, f64, f64)) -> Vec<(f64, f64)> {
    let mut v = Vec::new();
    if a > f64::NEG_INFINITY {
        v.push((a, 0.0));
    }
    if b > f64::NEG_INFINITY {
        v.push((b, h));
    }
    if c < f64::INFINITY {
        v.push((c, h));
    }
    if d < f64::INFINITY {
        v.push((d, 0.0));
    }
    if v.is_empty() {
        v.push((0.0, h));
    }
    v
}

#[inline]
fn rectangle_knots(h: f64, (start, end): (f64, f64)) -> Vec<(f64, f64)> {
    let mut v = Vec::new();
    if end < start {
        v.push((0.0, 0.0));
    } else {
        if start > f64::NEG_INFINITY {
            v.push((start, 0.0));
            v.push((start, h));
        }
        if end < f64::INFINITY {
            v.push((end, h));
            v.push((end, 0.0));
        }
        if v.is_empty() {
            v.push((0.0, h));
        }
    }
    v
}

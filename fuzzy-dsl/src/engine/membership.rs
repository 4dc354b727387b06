//! Compiled membership functions.
//!
//! [`Mf::eval`] reproduces fuzzylite 6's `Term::membership` formula by formula
//! (same operation order, same `1e-6` tolerant comparisons when `tol` is
//! [`MACHEPS`]), so that fuzzification and the
//! `resolution` mode match fuzzylite bit for bit. With `tol = 0` the comparisons
//! are exact, which is what the exact defuzzifiers integrate.
//!
//! Piecewise-linear shapes (points, triangle, trapezoid, rectangle, ramp,
//! discrete, binary, constant) also export their knots ([`Mf::knots`]): a list
//! of `(x, μ)` with flat extension beyond both ends, where two knots with the
//! same `x` are a jump.

use super::function::{Env, Program};
use super::norms::{is_eq_tol, is_ge, is_ge_tol, is_gt_tol, is_le_tol, is_lt_tol, MACHEPS};

/// Variable values a term may read (Sugeno `Linear`, `Function`).
#[derive(Clone, Copy)]
pub(crate) struct Vars<'a> {
    pub inputs: &'a [f64],
    pub outputs: &'a [f64],
}

/// A compiled shape. Parameters follow fuzzylite 6.
#[derive(Debug, Clone, PartialEq)]
#[allow(clippy::enum_variant_names)]
pub(crate) enum Shape {
    /// IEC points / fuzzylite Discrete, sorted by x (stable, so duplicates keep order).
    Discrete {
        xs: Vec<f64>,
        ys: Vec<f64>,
    },
    /// IEC singleton; only meaningful to the singleton defuzzifiers.
    Singletons {
        pts: Vec<(f64, f64)>,
    },
    Triangle {
        a: f64,
        b: f64,
        c: f64,
    },
    Trapezoid {
        a: f64,
        b: f64,
        c: f64,
        d: f64,
    },
    Rectangle {
        start: f64,
        end: f64,
    },
    Gaussian {
        mean: f64,
        sigma: f64,
    },
    GaussianProduct {
        ma: f64,
        sa: f64,
        mb: f64,
        sb: f64,
    },
    Bell {
        center: f64,
        width: f64,
        slope: f64,
    },
    Cosine {
        center: f64,
        width: f64,
    },
    Ramp {
        start: f64,
        end: f64,
    },
    Sigmoid {
        inflection: f64,
        slope: f64,
    },
    SigmoidDifference {
        left: f64,
        rising: f64,
        falling: f64,
        right: f64,
    },
    SigmoidProduct {
        left: f64,
        rising: f64,
        falling: f64,
        right: f64,
    },
    SShape {
        start: f64,
        end: f64,
    },
    ZShape {
        start: f64,
        end: f64,
    },
    PiShape {
        a: f64,
        b: f64,
        c: f64,
        d: f64,
    },
    Concave {
        inflection: f64,
        end: f64,
    },
    Spike {
        center: f64,
        width: f64,
    },
    Binary {
        start: f64,
        direction: f64,
    },
    Constant(f64),
    Linear(Vec<f64>),
    Function(Program),
}

/// A membership function: a shape and fuzzylite's height factor.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Mf {
    pub shape: Shape,
    pub height: f64,
}

impl Mf {
    /// Whether this is an IEC/jFuzzyLogic singleton (or singleton list).
    pub(crate) fn is_singleton(&self) -> bool {
        matches!(self.shape, Shape::Singletons { .. })
    }

    /// Whether this is a Sugeno output term (Constant, Linear, Function).
    pub(crate) fn is_sugeno(&self) -> bool {
        matches!(
            self.shape,
            Shape::Constant(_) | Shape::Linear(_) | Shape::Function(_)
        )
    }

    /// Whether μ does not depend on the inputs (everything but Linear and
    /// Functions that read variables).
    pub(crate) fn is_static(&self) -> bool {
        !matches!(self.shape, Shape::Linear(_) | Shape::Function(_))
    }

    /// The membership degree at `x`.
    ///
    /// `tol` is the comparison tolerance: fuzzylite's `1e-6` for fuzzylite
    /// conformance, or 0 for the mathematically exact shape.
    pub(crate) fn eval(&self, x: f64, tol: f64, vars: Vars<'_>) -> f64 {
        let h = self.height;
        let lt = |a: f64, b: f64| is_lt_tol(a, b, tol);
        let le = |a: f64, b: f64| is_le_tol(a, b, tol);
        let gt = |a: f64, b: f64| is_gt_tol(a, b, tol);
        let ge = |a: f64, b: f64| is_ge_tol(a, b, tol);
        let eq = |a: f64, b: f64| is_eq_tol(a, b, tol);
        match &self.shape {
            Shape::Constant(v) => return *v,
            Shape::Linear(coefs) => return linear(coefs, vars.inputs),
            Shape::Function(p) => {
                return p.eval(&Env {
                    x,
                    inputs: vars.inputs,
                    outputs: vars.outputs,
                })
            }
            _ => {}
        }
        if x.is_nan() {
            return f64::NAN;
        }
        match &self.shape {
            Shape::Discrete { xs, ys } => {
                let n = xs.len();
                if n == 0 {
                    return f64::NAN;
                }
                if le(x, xs[0]) {
                    return h * ys[0];
                }
                if ge(x, xs[n - 1]) {
                    return h * ys[n - 1];
                }
                // First index with xs[i] >= x (std::lower_bound); it exists
                // because x < xs[n - 1] here.
                let mut lb = 0;
                while xs[lb] < x {
                    lb += 1;
                }
                if eq(x, xs[lb]) {
                    return h * ys[lb];
                }
                // Now xs[lb] > x, so std::upper_bound is lb as well.
                let ub = lb;
                let lo = lb - 1;
                h * ((ys[ub] - ys[lo]) / (xs[ub] - xs[lo]) * (x - xs[lo]) + ys[lo])
            }
            Shape::Singletons { pts } => {
                // Zero-width spikes: only exactly at a singleton.
                let mut mu = 0.0f64;
                for &(px, py) in pts {
                    if x == px {
                        mu = mu.max(py);
                    }
                }
                h * mu
            }
            &Shape::Triangle { a, b, c } => {
                if lt(x, a) || gt(x, c) {
                    return h * 0.0;
                }
                if eq(x, b) {
                    return h * 1.0;
                }
                if lt(x, b) {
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
            &Shape::Trapezoid { a, b, c, d } => {
                if lt(x, a) || gt(x, d) {
                    return h * 0.0;
                }
                if lt(x, b) {
                    if a == f64::NEG_INFINITY {
                        return h * 1.0;
                    }
                    return h * super::norms::fl_min(1.0, (x - a) / (b - a));
                }
                if le(x, c) {
                    return h * 1.0;
                }
                if lt(x, d) {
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
            &Shape::Rectangle { start, end } => {
                if ge(x, start) && le(x, end) {
                    h * 1.0
                } else {
                    h * 0.0
                }
            }
            &Shape::Gaussian { mean, sigma } => {
                h * ((-(x - mean) * (x - mean)) / (2.0 * sigma * sigma)).exp()
            }
            &Shape::GaussianProduct { ma, sa, mb, sb } => {
                let mut a = 1.0;
                let mut b = 1.0;
                if lt(x, ma) {
                    a = ((-(x - ma) * (x - ma)) / (2.0 * sa * sa)).exp();
                }
                if gt(x, mb) {
                    b = ((-(x - mb) * (x - mb)) / (2.0 * sb * sb)).exp();
                }
                h * a * b
            }
            &Shape::Bell {
                center,
                width,
                slope,
            } => h * (1.0 / (1.0 + ((x - center) / width).abs().powf(2.0 * slope))),
            &Shape::Cosine { center, width } => {
                if lt(x, center - 0.5 * width) || gt(x, center + 0.5 * width) {
                    return h * 0.0;
                }
                let pi = 4.0 * 1.0f64.atan();
                h * (0.5 * (1.0 + (2.0 / width * pi * (x - center)).cos()))
            }
            &Shape::Ramp { start, end } => {
                if eq(start, end) {
                    return h * 0.0;
                }
                if lt(start, end) {
                    if le(x, start) {
                        return h * 0.0;
                    }
                    if ge(x, end) {
                        return h * 1.0;
                    }
                    h * (x - start) / (end - start)
                } else {
                    if ge(x, start) {
                        return h * 0.0;
                    }
                    if le(x, end) {
                        return h * 1.0;
                    }
                    h * (start - x) / (start - end)
                }
            }
            &Shape::Sigmoid { inflection, slope } => {
                h * 1.0 / (1.0 + (-slope * (x - inflection)).exp())
            }
            &Shape::SigmoidDifference {
                left,
                rising,
                falling,
                right,
            } => {
                let a = 1.0 / (1.0 + (-rising * (x - left)).exp());
                let b = 1.0 / (1.0 + (-falling * (x - right)).exp());
                h * (a - b).abs()
            }
            &Shape::SigmoidProduct {
                left,
                rising,
                falling,
                right,
            } => {
                let a = 1.0 + (-rising * (x - left)).exp();
                let b = 1.0 + (-falling * (x - right)).exp();
                h * 1.0 / (a * b)
            }
            &Shape::SShape { start, end } => {
                if le(x, start) {
                    return h * 0.0;
                }
                if le(x, 0.5 * (start + end)) {
                    let t = (x - start) / (end - start);
                    return h * (2.0 * (t * t));
                }
                if lt(x, end) {
                    let t = (x - end) / (end - start);
                    return h * (1.0 - 2.0 * (t * t));
                }
                h * 1.0
            }
            &Shape::ZShape { start, end } => {
                if le(x, start) {
                    return h * 1.0;
                }
                if le(x, 0.5 * (start + end)) {
                    let t = (x - start) / (end - start);
                    return h * (1.0 - 2.0 * (t * t));
                }
                if lt(x, end) {
                    let t = (x - end) / (end - start);
                    return h * (2.0 * (t * t));
                }
                h * 0.0
            }
            &Shape::PiShape { a, b, c, d } => {
                let s = if le(x, a) {
                    0.0
                } else if le(x, 0.5 * (a + b)) {
                    let t = (x - a) / (b - a);
                    2.0 * (t * t)
                } else if lt(x, b) {
                    let t = (x - b) / (b - a);
                    1.0 - 2.0 * (t * t)
                } else {
                    1.0
                };
                let z = if le(x, c) {
                    1.0
                } else if le(x, 0.5 * (c + d)) {
                    let t = (x - c) / (d - c);
                    1.0 - 2.0 * (t * t)
                } else if lt(x, d) {
                    let t = (x - d) / (d - c);
                    2.0 * (t * t)
                } else {
                    0.0
                };
                h * s * z
            }
            &Shape::Concave { inflection, end } => {
                if le(inflection, end) {
                    if lt(x, end) {
                        return h * (end - inflection) / (2.0 * end - inflection - x);
                    }
                } else if gt(x, end) {
                    return h * (inflection - end) / (inflection - 2.0 * end + x);
                }
                h * 1.0
            }
            &Shape::Spike { center, width } => h * (-(10.0 / width * (x - center)).abs()).exp(),
            &Shape::Binary { start, direction } => {
                if direction > start && ge(x, start) {
                    return h * 1.0;
                }
                if direction < start && le(x, start) {
                    return h * 1.0;
                }
                h * 0.0
            }
            Shape::Constant(_) | Shape::Linear(_) | Shape::Function(_) => unreachable!(),
        }
    }

    /// fuzzylite 6's `Term::tsukamoto(w, min, max)`: the inverse of a monotonic
    /// term (Ramp, Sigmoid, SShape, ZShape, Concave); `membership(w)` for all
    /// other terms, which makes Constant/Linear/Function terms Sugeno outputs.
    pub(crate) fn tsukamoto(&self, w: f64, min: f64, max: f64, vars: Vars<'_>) -> f64 {
        match self.shape {
            Shape::Ramp { start, end } => (end - start) / (1.0 - 0.0) * (w - 0.0) + start,
            Shape::Sigmoid { inflection, slope } => {
                if super::norms::is_eq(w, 1.0) {
                    if is_ge(slope, 0.0) {
                        max
                    } else {
                        min
                    }
                } else if super::norms::is_eq(w, 0.0) {
                    if is_ge(slope, 0.0) {
                        min
                    } else {
                        max
                    }
                } else {
                    inflection + ((1.0 / w - 1.0).ln() / -slope)
                }
            }
            Shape::SShape { start, end } => {
                let d = end - start;
                let a = start + (0.5 * w * d * d).sqrt();
                let b = end + (-0.5 * (w - 1.0) * d * d).sqrt();
                if (w - self.eval(a, MACHEPS, vars)).abs() < (w - self.eval(b, MACHEPS, vars)).abs()
                {
                    a
                } else {
                    b
                }
            }
            Shape::ZShape { start, end } => {
                let d = end - start;
                let a = start + (-0.5 * (w - 1.0) * d * d).sqrt();
                let b = end + (0.5 * w * d * d).sqrt();
                if (w - self.eval(a, MACHEPS, vars)).abs() < (w - self.eval(b, MACHEPS, vars)).abs()
                {
                    a
                } else {
                    b
                }
            }
            Shape::Concave { inflection, end } => {
                (inflection - end) / self.eval(w, MACHEPS, vars) + 2.0 * end - inflection
            }
            _ => self.eval(w, MACHEPS, vars),
        }
    }

    /// The shape as knots `(x, μ)` (height applied) with flat extension beyond
    /// both ends, or `None` when it is curved or depends on the inputs.
    pub(crate) fn knots(&self) -> Option<Vec<(f64, f64)>> {
        let h = self.height;
        let ninf = f64::NEG_INFINITY;
        let pinf = f64::INFINITY;
        let k: Vec<(f64, f64)> = match self.shape {
            Shape::Discrete { ref xs, ref ys } => {
                if xs.is_empty() {
                    return None;
                }
                xs.iter().zip(ys).map(|(&x, &y)| (x, h * y)).collect()
            }
            Shape::Triangle { a, b, c } => {
                let mut v = Vec::new();
                if a > ninf {
                    v.push((a, 0.0));
                }
                v.push((b, h));
                if c < pinf {
                    v.push((c, 0.0));
                }
                v
            }
            Shape::Trapezoid { a, b, c, d } => {
                let mut v = Vec::new();
                if a > ninf {
                    v.push((a, 0.0));
                }
                if b > ninf {
                    v.push((b, h));
                }
                if c < pinf {
                    v.push((c, h));
                }
                if d < pinf {
                    v.push((d, 0.0));
                }
                if v.is_empty() {
                    v.push((0.0, h));
                }
                v
            }
            Shape::Rectangle { start, end } => {
                let mut v = Vec::new();
                if end < start {
                    v.push((0.0, 0.0));
                } else {
                    if start > ninf {
                        v.push((start, 0.0));
                        v.push((start, h));
                    }
                    if end < pinf {
                        v.push((end, h));
                        v.push((end, 0.0));
                    }
                    if v.is_empty() {
                        v.push((0.0, h));
                    }
                }
                v
            }
            Shape::Ramp { start, end } => {
                if start == end {
                    vec![(start, 0.0)]
                } else if start < end {
                    vec![(start, 0.0), (end, h)]
                } else {
                    vec![(end, h), (start, 0.0)]
                }
            }
            Shape::Binary { start, direction } => {
                if direction > start {
                    vec![(start, 0.0), (start, h)]
                } else if direction < start {
                    vec![(start, h), (start, 0.0)]
                } else {
                    vec![(start, 0.0)]
                }
            }
            Shape::Constant(v) => vec![(0.0, v)],
            _ => return None,
        };
        if k.iter().any(|&(x, y)| !x.is_finite() || !y.is_finite()) {
            return None;
        }
        Some(k)
    }

    /// Pushes every x where the term crosses `level`, when that is known in
    /// closed form (a Gaussian: `mean ± σ·√(−2·ln(level / height))`, a
    /// Cosine: `center ± width/2π · acos(2·level/height − 1)`, a Bell:
    /// `center ± |width|·(height/level − 1)^(1/2·slope)`, a Sigmoid:
    /// `inflection − ln(height/level − 1)/slope`); `false` when the crossings
    /// have to be searched for.
    pub(crate) fn level_crossings(&self, level: f64, out: &mut Vec<f64>) -> bool {
        match self.shape {
            Shape::Cosine { center, width } if self.height > 0.0 && width > 0.0 => {
                let r = level / self.height;
                if r > 0.0 && r < 1.0 {
                    let d = width / std::f64::consts::TAU * (2.0 * r - 1.0).acos();
                    out.extend([center - d, center + d]);
                }
                true
            }
            Shape::Gaussian { mean, sigma } if self.height > 0.0 && sigma.is_finite() => {
                let r = level / self.height;
                if r > 0.0 && r < 1.0 {
                    let d = sigma.abs() * (-2.0 * r.ln()).sqrt();
                    out.extend([mean - d, mean + d]);
                }
                true
            }
            Shape::Bell {
                center,
                width,
                slope,
            } if self.height > 0.0 && width != 0.0 && slope != 0.0 && width.is_finite() => {
                // |(x − c)/w|^{2s} = 1/r − 1.
                let r = level / self.height;
                if r > 0.0 && r < 1.0 {
                    let d = width.abs() * (1.0 / r - 1.0).powf(0.5 / slope);
                    if d.is_finite() {
                        out.extend([center - d, center + d]);
                    }
                }
                true
            }
            Shape::Sigmoid { inflection, slope }
                if self.height > 0.0 && slope != 0.0 && slope.is_finite() =>
            {
                // exp(−a(x − c)) = 1/r − 1.
                let r = level / self.height;
                if r > 0.0 && r < 1.0 {
                    out.push(inflection - (1.0 / r - 1.0).ln() / slope);
                }
                true
            }
            _ => false,
        }
    }

    /// `(∫μ, ∫x·μ)` over `[a, b]` in closed form, for a piece `[a, b]` that
    /// lies between two consecutive kinks (so one formula of the shape
    /// holds throughout), for the families that have one:
    ///
    /// * Cosine: the antiderivatives of `½(1 + cos k(x − c))`;
    /// * Gaussian, and each region of a GaussianProduct (one half, the
    ///   other, both: a product of Gaussians is a scaled Gaussian, or 1):
    ///   `σ·√(π/2)·(erf(z_b) − erf(z_a))` (erfc in the tails), and
    ///   `∫x·μ = m·∫μ + σ²·(μ(a) − μ(b))`;
    /// * Spike: `∫e^{−k|x−c|}` on one side of the centre;
    /// * Concave: `∫ r/(D − x)` is a logarithm (ln_1p for small pieces);
    /// * piecewise polynomials (the PL shapes, SShape, ZShape, PiShape, of
    ///   degree ≤ 4, so `x·μ` has degree ≤ 5): the 4-node Gauss–Legendre
    ///   rule, exact for degree 7.
    ///
    /// `None` for the others (Bell, the sigmoids), which are integrated
    /// numerically.
    pub(crate) fn area_moment(&self, a: f64, b: f64) -> Option<(f64, f64)> {
        if !a.is_finite() || !b.is_finite() || b <= a {
            return None;
        }
        let h = self.height;
        let mid = 0.5 * (a + b);
        match self.shape {
            Shape::Cosine { center, width } => cosine_area_moment(h, center, width, a, b),
            Shape::Gaussian { mean, sigma } => gaussian_area_moment(h, mean, sigma, a, b),
            Shape::GaussianProduct { ma, sa, mb, sb } => {
                let (left, right) = (mid < ma, mid > mb);
                match (left, right) {
                    (false, false) => Some((h * (b - a), h * 0.5 * (b - a) * (a + b))),
                    (true, false) => gaussian_area_moment(h, ma, sa, a, b),
                    (false, true) => gaussian_area_moment(h, mb, sb, a, b),
                    (true, true) => {
                        // exp(−(x−ma)²/2sa² − (x−mb)²/2sb²) = C·exp(−(x−m)²/2s²).
                        let (va, vb) = (sa * sa, sb * sb);
                        let p = 1.0 / va + 1.0 / vb;
                        let m = (ma / va + mb / vb) / p;
                        let c = (-(ma - mb) * (ma - mb) / (2.0 * (va + vb))).exp();
                        gaussian_area_moment(h * c, m, p.recip().sqrt(), a, b)
                    }
                }
            }
            Shape::Spike { center, width } if width != 0.0 && width.is_finite() => {
                let k = 10.0 / width.abs();
                let (ea, eb) = (
                    (-k * (a - center).abs()).exp(),
                    (-k * (b - center).abs()).exp(),
                );
                if mid >= center {
                    // e^{−k(x−c)}: ∫ = −e/k, ∫x = −e·(x/k + 1/k²).
                    let area = (ea - eb) / k;
                    let moment = ea * (a / k + 1.0 / (k * k)) - eb * (b / k + 1.0 / (k * k));
                    Some((h * area, h * moment))
                } else {
                    // e^{k(x−c)}: ∫ = e/k, ∫x = e·(x/k − 1/k²).
                    let area = (eb - ea) / k;
                    let moment = eb * (b / k - 1.0 / (k * k)) - ea * (a / k - 1.0 / (k * k));
                    Some((h * area, h * moment))
                }
            }
            Shape::Concave { inflection, end } => {
                let flat = Some((h * (b - a), h * 0.5 * (b - a) * (a + b)));
                if inflection <= end {
                    if mid >= end {
                        return flat;
                    }
                    // r/(D − x), D = 2e − i > x.
                    let (r, d) = (end - inflection, 2.0 * end - inflection);
                    let area = r * ((b - a) / (d - b)).ln_1p();
                    Some((h * area, h * (d * area - r * (b - a))))
                } else {
                    if mid <= end {
                        return flat;
                    }
                    // r/(D + x), D = i − 2e > −x.
                    let (r, d) = (inflection - end, inflection - 2.0 * end);
                    let area = r * ((b - a) / (d + a)).ln_1p();
                    Some((h * area, h * (r * (b - a) - d * area)))
                }
            }
            Shape::SShape { .. }
            | Shape::ZShape { .. }
            | Shape::PiShape { .. }
            | Shape::Triangle { .. }
            | Shape::Trapezoid { .. }
            | Shape::Rectangle { .. }
            | Shape::Ramp { .. }
            | Shape::Discrete { .. }
            | Shape::Binary { .. } => {
                let vars = Vars {
                    inputs: &[],
                    outputs: &[],
                };
                let half = 0.5 * (b - a);
                let (mut area, mut moment) = (0.0, 0.0);
                for (t, w) in GL4 {
                    let x = mid + half * t;
                    let y = self.eval(x, 0.0, vars);
                    area += w * y;
                    moment += w * x * y;
                }
                Some((half * area, half * moment))
            }
            _ => None,
        }
    }

    /// Whether the shape is analytic between its kinks, so that the embedded
    /// Gauss–Legendre pair's error estimate holds there. A Bell whose
    /// exponent `2·slope` is not an even integer has a power singularity at
    /// its centre (`|t|^1.3`, say), and a `Function` may be anything.
    pub(crate) fn analytic_between_kinks(&self) -> bool {
        match self.shape {
            Shape::Bell { slope, .. } => {
                let e = 2.0 * slope;
                e >= 0.0 && e.fract() == 0.0 && e % 2.0 == 0.0
            }
            Shape::Function(_) => false,
            _ => true,
        }
    }

    /// Points where the shape has a kink or a jump (for the adaptive quadrature).
    pub(crate) fn kinks(&self, out: &mut Vec<f64>) {
        if let Some(k) = self.knots() {
            out.extend(k.iter().map(|p| p.0));
            return;
        }
        match self.shape {
            // The peak of a unimodal term is a breakpoint too, so that the
            // switch detection samples every term where it is highest.
            Shape::Gaussian { mean, .. } => out.push(mean),
            Shape::GaussianProduct { ma, mb, .. } => out.extend([ma, mb]),
            Shape::Cosine { center, width } => {
                out.extend([center - 0.5 * width, center, center + 0.5 * width])
            }
            Shape::SShape { start, end } | Shape::ZShape { start, end } => {
                out.extend([start, 0.5 * (start + end), end])
            }
            Shape::PiShape { a, b, c, d } => out.extend([a, 0.5 * (a + b), b, c, 0.5 * (c + d), d]),
            Shape::Concave { end, .. } => out.push(end),
            Shape::Spike { center, .. } => out.push(center),
            Shape::Bell { center, .. } => out.push(center),
            Shape::SigmoidDifference { left, right, .. } => out.extend([left, right]),
            _ => {}
        }
    }
}

/// The 4-node Gauss–Legendre rule on [-1, 1] (exact for degree 7).
const GL4: [(f64, f64); 4] = [
    (-0.861_136_311_594_052_6, 0.347_854_845_137_453_8),
    (-0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.861_136_311_594_052_6, 0.347_854_845_137_453_8),
];

/// `(∫, ∫x·)` over `[a, b]` of `h·exp(−(x − m)²/2σ²)`.
/// `(∫μ, ∫x·μ)` over `[a, b]` of the Cosine `h·½(1 + cos(2π(x − c)/W))`,
/// zero outside `c ± W/2`; `None` for a width that is not positive and finite.
pub(crate) fn cosine_area_moment(
    h: f64,
    center: f64,
    width: f64,
    a: f64,
    b: f64,
) -> Option<(f64, f64)> {
    if !(width > 0.0 && width.is_finite()) {
        return None;
    }
    let (lo, hi) = (a.max(center - 0.5 * width), b.min(center + 0.5 * width));
    if hi <= lo {
        return Some((0.0, 0.0));
    }
    let k = std::f64::consts::TAU / width;
    // Antiderivatives in y = x − c, so that a far centre costs no precision.
    let f = |x: f64| {
        let y = x - center;
        let (s, c) = (k * y).sin_cos();
        (y + s / k, 0.5 * y * y + y * s / k + c / (k * k))
    };
    let (f1, g1) = f(hi);
    let (f0, g0) = f(lo);
    let h = 0.5 * h;
    let area = h * (f1 - f0);
    // ∫x·μ = c·∫μ + ∫y·μ.
    Some((area, center * area + h * (g1 - g0)))
}

/// `(∫μ, ∫x·μ)` over `[a, b]` of the Gaussian `h·exp(−(x − m)²/2σ²)`.
pub(crate) fn gaussian_area_moment(
    h: f64,
    m: f64,
    sigma: f64,
    a: f64,
    b: f64,
) -> Option<(f64, f64)> {
    let s = sigma.abs();
    if !(s > 0.0 && s.is_finite() && m.is_finite()) {
        return None;
    }
    let k = std::f64::consts::SQRT_2 * s;
    let (za, zb) = ((a - m) / k, (b - m) / k);
    let (ea, eb) = ((-za * za).exp(), (-zb * zb).exp());
    let d = erf_diff((erfc_abs(za, ea), za < 0.0), (erfc_abs(zb, eb), zb < 0.0));
    let area = h * s * (0.5 * std::f64::consts::PI).sqrt() * d;
    let moment = m * area + h * s * s * (ea - eb);
    Some((area, moment))
}

/// `erfc(|z|)`, given `e = exp(−z²)`: the scaled `erfcx(|z|)` (a Chebyshev
/// table, no further exp) times `e`.
pub(crate) fn erfc_abs(z: f64, e: f64) -> f64 {
    use errorfunctions::RealErrorFunctions;
    z.abs().erfcx() * e
}

/// `erf(z_b) − erf(z_a)` from `(erfc(|z|), z < 0)` at both ends: a
/// difference of two small erfc values in the tails, so a far tail keeps
/// its relative accuracy.
pub(crate) fn erf_diff((ea, neg_a): (f64, bool), (eb, neg_b): (f64, bool)) -> f64 {
    match (neg_a, neg_b) {
        (false, false) => ea - eb,
        (true, true) => eb - ea,
        (true, false) => 2.0 - ea - eb,
        (false, true) => ea + eb - 2.0,
    }
}

/// Sugeno linear output: Σ cᵢ·inputᵢ plus the constant when there is one more
/// coefficient than inputs (fuzzylite `Linear::membership`).
pub(crate) fn linear(coefs: &[f64], inputs: &[f64]) -> f64 {
    let mut r = 0.0;
    for (i, &v) in inputs.iter().enumerate() {
        if i < coefs.len() {
            r += coefs[i] * v;
        }
    }
    if coefs.len() > inputs.len() {
        r += coefs[coefs.len() - 1];
    }
    r
}

/// Evaluates knots (flat extension) at `x`, taking the right limit at a jump.
pub(crate) fn knots_right(k: &[(f64, f64)], x: f64) -> f64 {
    // Last index with k.x <= x.
    let n = k.partition_point(|p| p.0 <= x);
    if n == 0 {
        return k[0].1;
    }
    let i = n - 1;
    if i + 1 >= k.len() {
        return k[i].1;
    }
    interp(k[i], k[i + 1], x)
}

/// Evaluates knots (flat extension) at `x`, taking the left limit at a jump.
pub(crate) fn knots_left(k: &[(f64, f64)], x: f64) -> f64 {
    // First index with k.x >= x.
    let j = k.partition_point(|p| p.0 < x);
    if j >= k.len() {
        return k[k.len() - 1].1;
    }
    if j == 0 {
        return k[0].1;
    }
    interp(k[j - 1], k[j], x)
}

/// Linear interpolation on a segment, exact at its ends.
#[inline]
pub(crate) fn interp(p0: (f64, f64), p1: (f64, f64), x: f64) -> f64 {
    if x == p0.0 {
        p0.1
    } else if x == p1.0 {
        p1.1
    } else {
        p0.1 + (p1.1 - p0.1) * ((x - p0.0) / (p1.0 - p0.0))
    }
}

/// Restricts knots to `[lo, hi]` (`lo < hi`): the result starts at `lo` with
/// the right limit there and ends at `hi` with the left limit.
pub(crate) fn restrict(k: &[(f64, f64)], lo: f64, hi: f64) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(k.len() + 2);
    out.push((lo, knots_right(k, lo)));
    for &p in k {
        if p.0 > lo && p.0 < hi {
            out.push(p);
        }
    }
    out.push((hi, knots_left(k, hi)));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const NOVARS: Vars<'static> = Vars {
        inputs: &[],
        outputs: &[],
    };

    fn mf(shape: Shape) -> Mf {
        Mf { shape, height: 1.0 }
    }

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-12
    }

    #[test]
    fn piecewise_linear_shapes() {
        let t = mf(Shape::Triangle {
            a: 0.0,
            b: 1.0,
            c: 3.0,
        });
        assert_eq!(t.eval(-1.0, MACHEPS, NOVARS), 0.0);
        assert!(close(t.eval(0.5, MACHEPS, NOVARS), 0.5));
        assert_eq!(t.eval(1.0, MACHEPS, NOVARS), 1.0);
        assert!(close(t.eval(2.0, MACHEPS, NOVARS), 0.5));
        assert_eq!(t.eval(3.5, MACHEPS, NOVARS), 0.0);

        let z = mf(Shape::Trapezoid {
            a: 0.0,
            b: 1.0,
            c: 2.0,
            d: 4.0,
        });
        assert!(close(z.eval(0.25, MACHEPS, NOVARS), 0.25));
        assert_eq!(z.eval(1.5, MACHEPS, NOVARS), 1.0);
        assert!(close(z.eval(3.0, MACHEPS, NOVARS), 0.5));

        let r = mf(Shape::Rectangle {
            start: 1.0,
            end: 2.0,
        });
        assert_eq!(r.eval(0.9, MACHEPS, NOVARS), 0.0);
        assert_eq!(r.eval(1.5, MACHEPS, NOVARS), 1.0);

        let up = mf(Shape::Ramp {
            start: 0.0,
            end: 2.0,
        });
        let down = mf(Shape::Ramp {
            start: 2.0,
            end: 0.0,
        });
        assert!(close(up.eval(0.5, MACHEPS, NOVARS), 0.25));
        assert!(close(down.eval(0.5, MACHEPS, NOVARS), 0.75));
        assert_eq!(up.eval(3.0, MACHEPS, NOVARS), 1.0);

        let d = mf(Shape::Discrete {
            xs: vec![0.0, 1.0, 3.0],
            ys: vec![0.2, 1.0, 0.0],
        });
        assert!(close(d.eval(-5.0, MACHEPS, NOVARS), 0.2));
        assert!(close(d.eval(0.5, MACHEPS, NOVARS), 0.6));
        assert!(close(d.eval(2.0, MACHEPS, NOVARS), 0.5));
        assert!(close(d.eval(9.0, MACHEPS, NOVARS), 0.0));

        let b = mf(Shape::Binary {
            start: 1.0,
            direction: 5.0,
        });
        assert_eq!(b.eval(0.5, MACHEPS, NOVARS), 0.0);
        assert_eq!(b.eval(1.5, MACHEPS, NOVARS), 1.0);
    }

    #[test]
    fn curved_shapes() {
        let g = mf(Shape::Gaussian {
            mean: 1.0,
            sigma: 2.0,
        });
        assert!(close(g.eval(3.0, MACHEPS, NOVARS), (-0.5f64).exp()));
        let b = mf(Shape::Bell {
            center: 0.0,
            width: 2.0,
            slope: 1.0,
        });
        assert!(close(b.eval(2.0, MACHEPS, NOVARS), 0.5));
        let c = mf(Shape::Cosine {
            center: 0.0,
            width: 2.0,
        });
        assert!(close(c.eval(0.5, MACHEPS, NOVARS), 0.5));
        assert_eq!(c.eval(1.5, MACHEPS, NOVARS), 0.0);
        let s = mf(Shape::Sigmoid {
            inflection: 1.0,
            slope: 3.0,
        });
        assert!(close(s.eval(1.0, MACHEPS, NOVARS), 0.5));
        let ss = mf(Shape::SShape {
            start: 0.0,
            end: 2.0,
        });
        assert!(close(ss.eval(0.5, MACHEPS, NOVARS), 0.125));
        assert!(close(ss.eval(1.5, MACHEPS, NOVARS), 0.875));
        let zs = mf(Shape::ZShape {
            start: 0.0,
            end: 2.0,
        });
        assert!(close(zs.eval(0.5, MACHEPS, NOVARS), 0.875));
        let pi = mf(Shape::PiShape {
            a: 0.0,
            b: 2.0,
            c: 4.0,
            d: 6.0,
        });
        assert!(close(pi.eval(3.0, MACHEPS, NOVARS), 1.0));
        assert!(close(pi.eval(0.5, MACHEPS, NOVARS), 0.125));
        let cc = mf(Shape::Concave {
            inflection: 0.0,
            end: 1.0,
        });
        // (1 - 0) / (2 - 0 - 0.5)
        assert!(close(cc.eval(0.5, MACHEPS, NOVARS), 1.0 / 1.5));
        let sp = mf(Shape::Spike {
            center: 0.0,
            width: 10.0,
        });
        assert!(close(sp.eval(1.0, MACHEPS, NOVARS), (-1.0f64).exp()));
        let gp = mf(Shape::GaussianProduct {
            ma: 0.0,
            sa: 1.0,
            mb: 2.0,
            sb: 1.0,
        });
        assert_eq!(gp.eval(1.0, MACHEPS, NOVARS), 1.0);
        assert!(close(gp.eval(3.0, MACHEPS, NOVARS), (-0.5f64).exp()));
        let sd = mf(Shape::SigmoidDifference {
            left: 0.0,
            rising: 10.0,
            falling: 10.0,
            right: 2.0,
        });
        assert!(sd.eval(1.0, MACHEPS, NOVARS) > 0.99);
        let spr = mf(Shape::SigmoidProduct {
            left: 0.0,
            rising: 10.0,
            falling: -10.0,
            right: 2.0,
        });
        assert!(spr.eval(1.0, MACHEPS, NOVARS) > 0.99);
    }

    #[test]
    fn height_scales() {
        let t = Mf {
            shape: Shape::Triangle {
                a: 0.0,
                b: 1.0,
                c: 2.0,
            },
            height: 0.5,
        };
        assert!(close(t.eval(0.5, MACHEPS, NOVARS), 0.25));
        assert_eq!(t.knots().unwrap()[1], (1.0, 0.5));
    }

    #[test]
    fn sugeno_terms() {
        let l = mf(Shape::Linear(vec![2.0, 3.0, 1.0]));
        let v = Vars {
            inputs: &[1.0, 2.0],
            outputs: &[],
        };
        assert_eq!(l.eval(0.3, MACHEPS, v), 9.0);
        assert_eq!(mf(Shape::Constant(0.7)).eval(123.0, MACHEPS, v), 0.7);
    }

    #[test]
    fn tsukamoto_inverts_monotonic_terms() {
        let r = mf(Shape::Ramp {
            start: 0.0,
            end: 10.0,
        });
        assert!(close(r.tsukamoto(0.3, 0.0, 10.0, NOVARS), 3.0));
        let s = mf(Shape::Sigmoid {
            inflection: 5.0,
            slope: 2.0,
        });
        let z = s.tsukamoto(0.3, 0.0, 10.0, NOVARS);
        assert!(close(s.eval(z, 0.0, NOVARS), 0.3));
        // fuzzylite's S/Z inverses pick the closer of two candidate roots;
        // hand-computed: S(0,4) at 0.2 → √(0.5·0.2·16); Z(0,4) at 0.2 → √(0.5·0.8·16).
        let ss = mf(Shape::SShape {
            start: 0.0,
            end: 4.0,
        });
        assert!(close(ss.tsukamoto(0.2, 0.0, 4.0, NOVARS), 1.6f64.sqrt()));
        let zs = mf(Shape::ZShape {
            start: 0.0,
            end: 4.0,
        });
        assert!(close(zs.tsukamoto(0.2, 0.0, 4.0, NOVARS), 6.4f64.sqrt()));
        let cc = mf(Shape::Concave {
            inflection: 0.0,
            end: 1.0,
        });
        // (i − e)/μ(w) + 2e − i with μ(0.5) = 1/1.5.
        assert!(close(cc.tsukamoto(0.5, 0.0, 1.0, NOVARS), -1.5 + 2.0));
    }

    #[test]
    fn knots_restrict_with_limits() {
        let k = vec![(1.0, 0.0), (1.0, 1.0), (3.0, 1.0), (3.0, 0.0)];
        let r = restrict(&k, 0.0, 2.0);
        assert_eq!(r, vec![(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (2.0, 1.0)]);
        let r = restrict(&k, 1.0, 3.0);
        assert_eq!(r, vec![(1.0, 1.0), (3.0, 1.0)]);
        let t = mf(Shape::Triangle {
            a: 0.0,
            b: 1.0,
            c: 2.0,
        });
        let r = restrict(&t.knots().unwrap(), -1.0, 1.5);
        assert_eq!(r, vec![(-1.0, 0.0), (0.0, 0.0), (1.0, 1.0), (1.5, 0.5)]);
    }

    /// `(∫μ, ∫xμ)` by composite Simpson on 200,000 panels (fourth order: far
    /// below 1e-12 on these smooth pieces).
    fn simpson(m: &Mf, a: f64, b: f64) -> (f64, f64) {
        let vars = Vars {
            inputs: &[],
            outputs: &[],
        };
        let n = 200_000;
        let h = (b - a) / n as f64;
        let (mut s0, mut s1) = (0.0, 0.0);
        for k in 0..=n {
            let x = a + k as f64 * h;
            let w = if k == 0 || k == n {
                1.0
            } else if k % 2 == 1 {
                4.0
            } else {
                2.0
            };
            let y = m.eval(x, 0.0, vars);
            s0 += w * y;
            s1 += w * x * y;
        }
        (s0 * h / 3.0, s1 * h / 3.0)
    }

    #[test]
    fn closed_form_areas_match_numerical_integration() {
        let shapes = [
            Shape::Gaussian {
                mean: 3.0,
                sigma: 0.2,
            },
            Shape::GaussianProduct {
                ma: 3.5,
                sa: 0.1,
                mb: 3.3,
                sb: 0.3,
            },
            Shape::GaussianProduct {
                ma: 1.0,
                sa: 0.4,
                mb: 2.0,
                sb: 0.7,
            },
            Shape::Spike {
                center: 3.64,
                width: 1.04,
            },
            Shape::Concave {
                inflection: 5.65,
                end: 6.25,
            },
            Shape::Concave {
                inflection: 0.85,
                end: 0.25,
            },
            Shape::Cosine {
                center: 3.25,
                width: 0.65,
            },
            Shape::PiShape {
                a: 4.0,
                b: 4.5,
                c: 4.5,
                d: 5.0,
            },
            Shape::SShape {
                start: 5.5,
                end: 6.5,
            },
            Shape::ZShape {
                start: 0.0,
                end: 1.0,
            },
            Shape::Triangle {
                a: 0.5,
                b: 1.0,
                c: 1.5,
            },
        ];
        for shape in shapes {
            let m = Mf { shape, height: 0.8 };
            // Pieces between consecutive kinks (and the range ends), each
            // also cut at an arbitrary inner point.
            let mut pts = vec![0.0, 6.5];
            m.kinks(&mut pts);
            if let Shape::GaussianProduct { ma, sa, mb, sb } = m.shape {
                let (pa, pb) = (1.0 / (sa * sa), 1.0 / (sb * sb));
                pts.push((ma * pa + mb * pb) / (pa + pb));
            }
            pts.retain(|x| (0.0..=6.5).contains(x));
            pts.sort_by(f64::total_cmp);
            pts.dedup();
            for w in pts.windows(2) {
                let cut = w[0] + 0.37 * (w[1] - w[0]);
                for (a, b) in [(w[0], w[1]), (w[0], cut), (cut, w[1])] {
                    let got = m.area_moment(a, b).expect("closed form");
                    let want = simpson(&m, a, b);
                    assert!(
                        (got.0 - want.0).abs() <= 1e-12 && (got.1 - want.1).abs() <= 1e-11,
                        "{:?} on [{a}, {b}]: {got:?} vs {want:?}",
                        m.shape
                    );
                }
            }
        }
        // A far Gaussian tail keeps its relative accuracy (erfc, not erf).
        let g = Mf {
            shape: Shape::Gaussian {
                mean: 0.0,
                sigma: 1.0,
            },
            height: 1.0,
        };
        let (area, _) = g.area_moment(8.0, 9.0).unwrap();
        let want = simpson(&g, 8.0, 9.0).0;
        assert!(((area - want) / want).abs() < 1e-9, "{area} vs {want}");
    }
}

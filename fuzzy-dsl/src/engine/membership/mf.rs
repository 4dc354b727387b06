//! A compiled membership function: a [`Membership`] of the model (point
//! lists sorted, a single singleton as a list), fuzzylite's height factor,
//! and the compiled program of a `Function` term.

use super::integrals::{cosine_area_moment, gaussian_area_moment, GL4};
use super::tol::Tol;
use super::{bells, linear, sigmoids, splines};
use crate::engine::function::{Env, Program};
use crate::engine::norms::{is_eq, is_ge, MACHEPS};
use crate::model::Membership;

/// Variable values a term may read (Sugeno `Linear`, `Function`).
#[derive(Clone, Copy)]
pub(crate) struct Vars<'a> {
    pub inputs: &'a [f64],
    pub outputs: &'a [f64],
}

/// A membership function. Parameters follow fuzzylite 6.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Mf {
    /// The shape; never `Points` (it becomes `Discrete`) nor `Singleton`
    /// (it becomes a one-point `Singletons`); point lists sorted by x
    /// (stable, so duplicates keep their order).
    pub shape: Membership,
    pub height: f64,
    /// The compiled expression of a `Function` shape.
    pub program: Option<Program>,
}

impl Mf {
    /// A membership function of `shape` (normalized as [`Mf::shape`] says).
    pub(crate) fn new(shape: &Membership, height: f64, program: Option<Program>) -> Mf {
        let sorted = |v: &[(f64, f64)]| {
            let mut p = v.to_vec();
            p.sort_by(|a, b| a.0.total_cmp(&b.0));
            p
        };
        let shape = match shape {
            Membership::Points(v) | Membership::Discrete(v) => Membership::Discrete(sorted(v)),
            Membership::Singleton(x) => Membership::Singletons(vec![(*x, 1.0)]),
            Membership::Singletons(v) => Membership::Singletons(sorted(v)),
            other => other.clone(),
        };
        Mf {
            shape,
            height,
            program,
        }
    }

    /// The points of an IEC/jFuzzyLogic singleton (or singleton list).
    pub(crate) fn singletons(&self) -> Option<&[(f64, f64)]> {
        match &self.shape {
            Membership::Singletons(pts) => Some(pts),
            _ => None,
        }
    }

    /// Whether this is an IEC/jFuzzyLogic singleton (or singleton list).
    pub(crate) fn is_singleton(&self) -> bool {
        self.singletons().is_some()
    }

    /// Whether this is a Sugeno output term (Constant, Linear, Function).
    pub(crate) fn is_sugeno(&self) -> bool {
        matches!(
            self.shape,
            Membership::Constant(_) | Membership::Linear(_) | Membership::Function { .. }
        )
    }

    /// Whether μ does not depend on the inputs (everything but Linear and
    /// Functions that read variables).
    pub(crate) fn is_static(&self) -> bool {
        !matches!(
            self.shape,
            Membership::Linear(_) | Membership::Function { .. }
        )
    }

    /// The membership degree at `x`.
    ///
    /// `tol` is the comparison tolerance: fuzzylite's `1e-6` for fuzzylite
    /// conformance, or 0 for the mathematically exact shape.
    pub(crate) fn eval(&self, x: f64, tol: f64, vars: Vars<'_>) -> f64 {
        match &self.shape {
            Membership::Constant(v) => *v,
            Membership::Linear(coefs) => sugeno_linear(coefs, vars.inputs),
            Membership::Function { .. } => self.program.as_ref().map_or(f64::NAN, |p| {
                p.eval(&Env {
                    x,
                    inputs: vars.inputs,
                    outputs: vars.outputs,
                })
            }),
            _ if x.is_nan() => f64::NAN,
            shape => eval_shape(shape, self.height, x, Tol(tol)),
        }
    }

    /// fuzzylite 6's `Term::tsukamoto(w, min, max)`: the inverse of a monotonic
    /// term (Ramp, Sigmoid, SShape, ZShape, Concave); `membership(w)` for all
    /// other terms, which makes Constant/Linear/Function terms Sugeno outputs.
    pub(crate) fn tsukamoto(&self, w: f64, min: f64, max: f64, vars: Vars<'_>) -> f64 {
        let closer = |a: f64, b: f64| {
            if (w - self.eval(a, MACHEPS, vars)).abs() < (w - self.eval(b, MACHEPS, vars)).abs() {
                a
            } else {
                b
            }
        };
        match self.shape {
            Membership::Ramp { start, end } => (end - start) / (1.0 - 0.0) * (w - 0.0) + start,
            Membership::Sigmoid { inflection, slope } => {
                let rising = is_ge(slope, 0.0);
                if is_eq(w, 1.0) {
                    if rising {
                        max
                    } else {
                        min
                    }
                } else if is_eq(w, 0.0) {
                    if rising {
                        min
                    } else {
                        max
                    }
                } else {
                    inflection + ((1.0 / w - 1.0).ln() / -slope)
                }
            }
            Membership::SShape { start, end } => {
                let d = end - start;
                let a = start + (0.5 * w * d * d).sqrt();
                let b = end + (-0.5 * (w - 1.0) * d * d).sqrt();
                closer(a, b)
            }
            Membership::ZShape { start, end } => {
                let d = end - start;
                let a = start + (-0.5 * (w - 1.0) * d * d).sqrt();
                let b = end + (0.5 * w * d * d).sqrt();
                closer(a, b)
            }
            Membership::Concave { inflection, end } => {
                (inflection - end) / self.eval(w, MACHEPS, vars) + 2.0 * end - inflection
            }
            _ => self.eval(w, MACHEPS, vars),
        }
    }

    /// The shape as knots `(x, μ)` (height applied) with flat extension beyond
    /// both ends, or `None` when it is curved or depends on the inputs.
    pub(crate) fn knots(&self) -> Option<Vec<(f64, f64)>> {
        let k = linear::knots(&self.shape, self.height)?;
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
        let r = level / self.height;
        let inside = r > 0.0 && r < 1.0;
        let up = self.height > 0.0;
        match self.shape {
            Membership::Cosine { center, width } if up && width > 0.0 => {
                if inside {
                    let d = width / std::f64::consts::TAU * (2.0 * r - 1.0).acos();
                    out.extend([center - d, center + d]);
                }
                true
            }
            Membership::Gaussian { mean, sigma } if up && sigma.is_finite() => {
                if inside {
                    let d = sigma.abs() * (-2.0 * r.ln()).sqrt();
                    out.extend([mean - d, mean + d]);
                }
                true
            }
            Membership::Bell {
                center,
                width,
                slope,
            } if up && width != 0.0 && slope != 0.0 && width.is_finite() => {
                // |(x − c)/w|^{2s} = 1/r − 1.
                if inside {
                    let d = width.abs() * (1.0 / r - 1.0).powf(0.5 / slope);
                    if d.is_finite() {
                        out.extend([center - d, center + d]);
                    }
                }
                true
            }
            Membership::Sigmoid { inflection, slope }
                if up && slope != 0.0 && slope.is_finite() =>
            {
                // exp(−a(x − c)) = 1/r − 1.
                if inside {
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
            Membership::Cosine { center, width } => cosine_area_moment(h, center, width, a, b),
            Membership::Gaussian { mean, sigma } => gaussian_area_moment(h, mean, sigma, a, b),
            Membership::GaussianProduct {
                mean_a,
                sigma_a,
                mean_b,
                sigma_b,
            } => super::integrals::gaussian_product_area_moment(
                h,
                (mean_a, sigma_a, mean_b, sigma_b),
                a,
                b,
            ),
            Membership::Spike { center, width } if width != 0.0 && width.is_finite() => {
                Some(super::integrals::spike_area_moment(h, center, width, a, b))
            }
            Membership::Concave { inflection, end } => Some(super::integrals::concave_area_moment(
                h, inflection, end, a, b,
            )),
            Membership::SShape { .. }
            | Membership::ZShape { .. }
            | Membership::PiShape { .. }
            | Membership::Triangle { .. }
            | Membership::Trapezoid { .. }
            | Membership::Rectangle { .. }
            | Membership::Ramp { .. }
            | Membership::Discrete(_)
            | Membership::Binary { .. } => {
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
            Membership::Bell { slope, .. } => {
                let e = 2.0 * slope;
                e >= 0.0 && e.fract() == 0.0 && e % 2.0 == 0.0
            }
            Membership::Function { .. } => false,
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
            Membership::Gaussian { mean, .. } => out.push(mean),
            Membership::GaussianProduct { mean_a, mean_b, .. } => out.extend([mean_a, mean_b]),
            Membership::Cosine { center, width } => {
                out.extend([center - 0.5 * width, center, center + 0.5 * width]);
            }
            Membership::SShape { start, end } | Membership::ZShape { start, end } => {
                out.extend([start, 0.5 * (start + end), end]);
            }
            Membership::PiShape { a, b, c, d } => {
                out.extend([a, 0.5 * (a + b), b, c, 0.5 * (c + d), d]);
            }
            Membership::Concave { end, .. } => out.push(end),
            Membership::Spike { center, .. } => out.push(center),
            Membership::Bell { center, .. } => out.push(center),
            Membership::SigmoidDifference { left, right, .. } => out.extend([left, right]),
            _ => {}
        }
    }
}

/// `h·μ(x)` of a shape that does not read variables, `x` not NaN.
fn eval_shape(shape: &Membership, h: f64, x: f64, t: Tol) -> f64 {
    match *shape {
        Membership::Points(ref pts) | Membership::Discrete(ref pts) => {
            h * linear::discrete(pts, x, t)
        }
        Membership::Singleton(px) => h * if x == px { 1.0 } else { 0.0 },
        Membership::Singletons(ref pts) => h * singletons(pts, x),
        Membership::Triangle { a, b, c } => linear::triangle(h, (a, b, c), x, t),
        Membership::Trapezoid { a, b, c, d } => linear::trapezoid(h, (a, b, c, d), x, t),
        Membership::Rectangle { start, end } => linear::rectangle(h, (start, end), x, t),
        Membership::Ramp { start, end } => linear::ramp(h, (start, end), x, t),
        Membership::Binary { start, direction } => linear::binary(h, (start, direction), x, t),
        Membership::Gaussian { mean, sigma } => bells::gaussian(h, (mean, sigma), x),
        Membership::GaussianProduct {
            mean_a,
            sigma_a,
            mean_b,
            sigma_b,
        } => bells::gaussian_product(h, (mean_a, sigma_a, mean_b, sigma_b), x, t),
        Membership::Bell {
            center,
            width,
            slope,
        } => bells::bell(h, (center, width, slope), x),
        Membership::Cosine { center, width } => bells::cosine(h, (center, width), x, t),
        Membership::Spike { center, width } => bells::spike(h, (center, width), x),
        Membership::Concave { inflection, end } => bells::concave(h, (inflection, end), x, t),
        Membership::Sigmoid { inflection, slope } => sigmoids::sigmoid(h, (inflection, slope), x),
        Membership::SigmoidDifference {
            left,
            rising,
            falling,
            right,
        } => sigmoids::difference(h, (left, rising, falling, right), x),
        Membership::SigmoidProduct {
            left,
            rising,
            falling,
            right,
        } => sigmoids::product(h, (left, rising, falling, right), x),
        Membership::SShape { start, end } => splines::s_shape(h, (start, end), x, t),
        Membership::ZShape { start, end } => splines::z_shape(h, (start, end), x, t),
        Membership::PiShape { a, b, c, d } => splines::pi_shape(h, (a, b, c, d), x, t),
        Membership::Constant(v) => v,
        Membership::Linear(_) | Membership::Function { .. } => f64::NAN,
    }
}

/// Zero-width spikes: the largest degree of a singleton exactly at `x`.
fn singletons(pts: &[(f64, f64)], x: f64) -> f64 {
    let mut mu = 0.0f64;
    for &(px, py) in pts {
        if x == px {
            mu = mu.max(py);
        }
    }
    mu
}

/// Sugeno linear output: Σ cᵢ·inputᵢ plus the constant when there is one more
/// coefficient than inputs (fuzzylite `Linear::membership`).
pub(crate) fn sugeno_linear(coefs: &[f64], inputs: &[f64]) -> f64 {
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

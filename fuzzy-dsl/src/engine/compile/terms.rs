//! Lowering membership terms, and what the integral defuzzifiers need to
//! know about an output's terms.

use crate::engine::error::EngineError;
use crate::engine::function::{Program, Slot};
use crate::engine::membership::Mf;
use crate::engine::tables::Singles;
use crate::model::Membership;

/// The compiled term `var.term`.
pub(crate) fn lower_term(
    var: &str,
    term: &str,
    m: &Membership,
    height: f64,
    resolve: &dyn Fn(&str) -> Option<Slot>,
) -> Result<Mf, EngineError> {
    let program = match m {
        Membership::Points(v) | Membership::Discrete(v) if v.is_empty() => {
            return Err(EngineError::Unsupported(format!(
                "term `{var}.{term}` has no points"
            )));
        }
        Membership::Function { text, expr } => {
            Some(Program::compile(expr, text, resolve).map_err(|e| match e {
                EngineError::Unsupported(msg) => {
                    EngineError::Unsupported(format!("term `{var}.{term}`: {msg}"))
                }
                other => other,
            })?)
        }
        _ => None,
    };
    Ok(Mf::new(m, height, program))
}

/// The singleton positions of an output whose terms are all singletons.
pub(crate) fn singles_of(terms: &[Mf]) -> Singles {
    let mut xs: Vec<f64> = Vec::new();
    for t in terms {
        if let Some(pts) = t.singletons() {
            xs.extend(pts.iter().map(|p| p.0));
        }
    }
    xs.sort_by(f64::total_cmp);
    xs.dedup();
    let map = terms
        .iter()
        .map(|t| match t.singletons() {
            Some(pts) => pts
                .iter()
                .map(|&(x, y)| {
                    let i = xs.partition_point(|&v| v < x);
                    (i, y * t.height)
                })
                .collect(),
            None => Vec::new(),
        })
        .collect();
    Singles { xs, map }
}

/// The smallest interval holding every knot, kink and singleton of `terms`.
pub(crate) fn term_span(terms: &[Mf]) -> Option<(f64, f64)> {
    let mut xs = Vec::new();
    for t in terms {
        t.kinks(&mut xs);
        if let Some(pts) = t.singletons() {
            xs.extend(pts.iter().map(|p| p.0));
        }
        match t.shape {
            Membership::Gaussian { mean, sigma } => {
                xs.extend([mean - 4.0 * sigma, mean + 4.0 * sigma]);
            }
            Membership::GaussianProduct {
                mean_a,
                sigma_a,
                mean_b,
                sigma_b,
            } => xs.extend([mean_a - 4.0 * sigma_a, mean_b + 4.0 * sigma_b]),
            _ => {}
        }
    }
    let lo = xs
        .iter()
        .copied()
        .filter(|x| x.is_finite())
        .fold(f64::INFINITY, f64::min);
    let hi = xs
        .iter()
        .copied()
        .filter(|x| x.is_finite())
        .fold(f64::NEG_INFINITY, f64::max);
    (lo < hi).then_some((lo, hi))
}

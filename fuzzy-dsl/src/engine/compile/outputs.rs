//! Lowering a defuzzified variable: its method, range, terms restricted to
//! the range, and the tables its route needs.

use super::terms::{lower_term, singles_of, term_span};
use crate::engine::error::EngineError;
use crate::engine::family::Family;
use crate::engine::function::Slot;
use crate::engine::membership::{restrict, Mf};
use crate::engine::monotone::Monotone;
use crate::engine::pl::{snorm_keeps_pl, Pt};
use crate::engine::sweep::Grid;
use crate::engine::tables::{IntegralKind, Method, OutVar, ScratchCaps};
use crate::model::{DefuzzMethod, SNorm, Variable};

/// What lowering an output needs from the rule blocks.
pub(crate) struct Firing {
    /// How many conclusions assign the output.
    pub conclusions: usize,
    /// The ACCU of the first rule block concluding on it.
    pub block_accu: Option<SNorm>,
}

/// Lowers the defuzzified variable `v`, growing `caps` to what it needs.
pub(crate) fn lower_output(
    v: &Variable,
    firing: &Firing,
    resolve: &dyn Fn(&str) -> Option<Slot>,
    caps: &mut ScratchCaps,
) -> Result<OutVar, EngineError> {
    let d = v.defuzzify.as_ref().ok_or_else(|| {
        EngineError::Unsupported(format!("output `{}` has no DEFUZZIFY block", v.name))
    })?;
    let terms = v
        .terms
        .iter()
        .map(|t| lower_term(&v.name, &t.name, &t.mf, t.height, resolve))
        .collect::<Result<Vec<_>, _>>()?;
    let all_single = !terms.is_empty() && terms.iter().all(Mf::is_singleton);
    let method = method_of(d.method, &terms);
    let (lo, hi) = range_of(v, method, &terms, all_single)?;
    let accu = d.accu.or(firing.block_accu);
    let agg = accu.unwrap_or(SNorm::Max);
    let finite = lo.is_finite() && hi.is_finite() && lo < hi;
    let mut pl = Vec::with_capacity(terms.len());
    let mut all_pl = finite;
    for t in &terms {
        match (finite && t.is_static(), t.knots()) {
            (true, Some(kn)) => pl.push(restrict(&kn, lo, hi)),
            _ => {
                all_pl = false;
                pl.push(Vec::new());
            }
        }
    }
    let singles = all_single.then(|| singles_of(&terms));
    let grid = if all_pl { Grid::build(&pl) } else { None };
    let mono = if all_pl {
        None
    } else {
        terms
            .iter()
            .map(|t| Monotone::of(t, lo, hi))
            .collect::<Option<Vec<_>>>()
    };
    let closed = if finite && !all_pl {
        Family::of(&terms, &pl)
    } else {
        None
    };
    let n_acts = firing.conclusions.max(1);
    grow_caps(caps, &terms, &pl, agg, n_acts, (&grid, &mono));
    if let Some(sg) = &singles {
        caps.brk = caps.brk.max(sg.xs.len() + 4);
    }
    Ok(OutVar {
        enabled: v.enabled,
        lock_range: v.lock_range,
        lock_previous: d.default.keep_previous || v.lock_previous,
        default: d.default.value,
        lo,
        hi,
        method,
        accu,
        agg,
        deg: vec![0.0; terms.len()],
        terms,
        pl,
        all_pl,
        singles,
        grid,
        mono,
        closed,
        acts: Vec::with_capacity(n_acts),
    })
}

/// The defuzzifier as written, or the default for the terms (weighted
/// average for Sugeno outputs, else COG).
fn method_of(m: Option<DefuzzMethod>, terms: &[Mf]) -> Method {
    let all_weighted = !terms.is_empty() && terms.iter().all(|t| t.is_singleton() || t.is_sugeno());
    match m {
        Some(DefuzzMethod::Cog) => Method::Integral(IntegralKind::Cog),
        Some(DefuzzMethod::Coa) => Method::Integral(IntegralKind::Coa),
        Some(DefuzzMethod::Lm) => Method::Integral(IntegralKind::Lm),
        Some(DefuzzMethod::Rm) => Method::Integral(IntegralKind::Rm),
        Some(DefuzzMethod::Mm) => Method::Integral(IntegralKind::Mm),
        Some(DefuzzMethod::Cogs) | Some(DefuzzMethod::WeightedAverage) => {
            Method::Weighted { sum: false }
        }
        Some(DefuzzMethod::WeightedSum) => Method::Weighted { sum: true },
        None if all_weighted => Method::Weighted { sum: false },
        None => Method::Integral(IntegralKind::Cog),
    }
}

/// RANGE (ordered), or the span of the terms for integral methods without one.
fn range_of(
    v: &Variable,
    method: Method,
    terms: &[Mf],
    all_single: bool,
) -> Result<(f64, f64), EngineError> {
    let (lo, hi) = match v.range {
        Some((a, b)) => (a.min(b), a.max(b)),
        None => match method {
            Method::Integral(_) => term_span(terms).ok_or_else(|| {
                EngineError::Unsupported(format!(
                    "output `{}` has no RANGE and its terms do not bound one",
                    v.name
                ))
            })?,
            Method::Weighted { .. } => (f64::NEG_INFINITY, f64::INFINITY),
        },
    };
    if matches!(method, Method::Integral(_))
        && lo.is_finite()
        && hi.is_finite()
        && lo >= hi
        && !all_single
    {
        return Err(EngineError::Unsupported(format!(
            "output `{}` has an empty RANGE ({lo} .. {hi})",
            v.name
        )));
    }
    Ok((lo, hi))
}

/// Scratch sizing: V = points of all activated terms, n = activations.
fn grow_caps(
    caps: &mut ScratchCaps,
    terms: &[Mf],
    pl: &[Vec<Pt>],
    agg: SNorm,
    n_acts: usize,
    (grid, mono): (&Option<Grid>, &Option<Vec<Monotone>>),
) {
    let mono_points = mono
        .as_ref()
        .map_or(0, |m| m.iter().map(|t| t.points.len()).max().unwrap_or(0));
    if let Some(g) = grid {
        caps.pl = caps.pl.max(g.cap);
    }
    let longest = pl.iter().map(Vec::len).max().unwrap_or(2);
    let v_pts = n_acts.min(2 * terms.len().max(1)).max(1) * (2 * longest + 2);
    let v_all = n_acts * (2 * longest + 2);
    let bound = if agg == SNorm::Max {
        v_pts * (2 * terms.len() + 1)
    } else if snorm_keeps_pl(agg) {
        if matches!(agg, SNorm::DrasticSum | SNorm::NilpotentMaximum) {
            4 * v_all * 4
        } else {
            2 * v_all
        }
    } else {
        v_all
    };
    caps.pl = caps.pl.max((bound + 16).min(1 << 20));
    let kinks_per_term = 8usize;
    caps.brk = caps
        .brk
        .max(v_all + n_acts * kinks_per_term.max(mono_points + 2) + 4);
    caps.terms = caps.terms.max(terms.len());
}

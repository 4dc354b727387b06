//! Defuzzification of one output: dispatch to the exact PL path, the
//! quadrature path, the singleton path, the weighted (Sugeno/Tsukamoto) path
//! or fuzzylite's sampled loops.

use super::compile::{Act, IntegralKind, Method, OutVar};
use super::membership::{knots_right, Vars};
use super::norms::{snorm, tnorm};
use super::pl::{self, snorm_keeps_pl, Pt};
use super::quadrature::{Generic, Quad};
use super::{sampled, weighted};
use crate::model::{Activation, SNorm, TNorm};

/// Buffers reused by every evaluation (sized at compile time).
#[derive(Debug, Clone, Default)]
pub(crate) struct Scratch {
    pub a: Vec<Pt>,
    pub b: Vec<Pt>,
    pub c: Vec<Pt>,
    pub arena: Vec<Pt>,
    pub spans: Vec<(usize, usize)>,
    pub brk: Vec<f64>,
    pub cum: Vec<f64>,
    pub disc: Vec<f64>,
    pub merged: Vec<Act>,
    /// Merged degrees per (activation operator, term).
    pub deg_by: Vec<f64>,
}

impl Scratch {
    pub(crate) fn with_capacity(pl: usize, brk: usize, terms: usize) -> Self {
        Scratch {
            a: Vec::with_capacity(pl),
            b: Vec::with_capacity(pl),
            c: Vec::with_capacity(pl),
            arena: Vec::with_capacity(brk),
            spans: Vec::with_capacity(brk),
            brk: Vec::with_capacity(brk),
            cum: Vec::with_capacity(brk),
            disc: Vec::with_capacity(brk),
            merged: Vec::with_capacity(N_ACT * terms),
            deg_by: vec![0.0; N_ACT * terms],
        }
    }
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

const N_ACT: usize = 7;

fn act_index(a: Activation) -> usize {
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

const ACTS: [Activation; N_ACT] = [
    Activation::Min,
    Activation::Prod,
    Activation::BoundedDifference,
    Activation::DrasticProduct,
    Activation::EinsteinProduct,
    Activation::HamacherProduct,
    Activation::NilpotentMinimum,
];

/// Defuzzifies a non-empty output.
pub(crate) fn defuzzify(
    o: &OutVar,
    vars: Vars<'_>,
    s: &mut Scratch,
    gl: &[Vec<(f64, f64)>],
    resolution: Option<usize>,
) -> f64 {
    let kind = match o.method {
        Method::Weighted { sum } => return weighted::weighted(o, vars, sum),
        Method::Integral(k) => k,
    };
    if let Some(single) = &o.singles {
        return singletons(o, single, kind, s);
    }
    if !(o.lo + o.hi).is_finite() {
        // fuzzylite: an integral defuzzifier over an unbounded range is NaN.
        return f64::NAN;
    }
    if let Some(n) = resolution {
        return sampled::integral(o, vars, kind, n);
    }
    if o.all_pl && snorm_keeps_pl(o.agg) && o.acts.iter().all(|a| pl::act_keeps_pl(a.act)) {
        exact_pl(o, kind, s)
    } else {
        quadrature(o, vars, kind, s, gl)
    }
}

/// With MAX accumulation, activations of the same term and operator merge
/// exactly: max(T(μ, a), T(μ, b)) = T(μ, max(a, b)) for every T-norm, since
/// T-norms are monotonic.
fn merge_max(o: &OutVar, s: &mut Scratch) {
    let n = o.terms.len();
    let mut used = [false; N_ACT];
    for a in &o.acts {
        used[act_index(a.act)] = true;
    }
    for (k, &u) in used.iter().enumerate() {
        if u {
            s.deg_by[k * n..(k + 1) * n].fill(0.0);
        }
    }
    for a in &o.acts {
        let i = act_index(a.act) * n + a.term as usize;
        s.deg_by[i] = s.deg_by[i].max(a.w);
    }
    s.merged.clear();
    for t in 0..n {
        for (k, &u) in used.iter().enumerate() {
            if u && s.deg_by[k * n + t] > 0.0 {
                s.merged.push(Act {
                    term: t as u32,
                    w: s.deg_by[k * n + t],
                    act: ACTS[k],
                });
            }
        }
    }
}

fn exact_pl(o: &OutVar, kind: IntegralKind, s: &mut Scratch) -> f64 {
    let use_merged = o.agg == SNorm::Max;
    if use_merged {
        merge_max(o, s);
    } else {
        s.merged.clear();
        s.merged.extend_from_slice(&o.acts);
    }
    // The aggregate folds from the zero function; MAX and SUM of 0 and f are f.
    s.b.clear();
    s.b.push((o.lo, 0.0));
    s.b.push((o.hi, 0.0));
    let identity_start = matches!(o.agg, SNorm::Max | SNorm::UnboundedSum);
    for (i, a) in s.merged.iter().enumerate() {
        let term = &o.pl[a.term as usize];
        if i == 0 && identity_start {
            pl::activate(term, a.w, a.act, &mut s.b);
            continue;
        }
        pl::activate(term, a.w, a.act, &mut s.a);
        pl::merge(&s.b, &s.a, o.agg, &mut s.c);
        std::mem::swap(&mut s.b, &mut s.c);
    }
    let p = &s.b;
    match kind {
        IntegralKind::Cog => pl::centroid(p),
        IntegralKind::Coa => pl::bisector(p),
        IntegralKind::Lm => pl::maxima(p).0,
        IntegralKind::Rm => pl::maxima(p).1,
        IntegralKind::Mm => pl::maxima(p).2,
    }
}

fn quadrature(
    o: &OutVar,
    vars: Vars<'_>,
    kind: IntegralKind,
    s: &mut Scratch,
    gl: &[Vec<(f64, f64)>],
) -> f64 {
    if o.agg == SNorm::Max {
        merge_max(o, s);
    } else {
        s.merged.clear();
        s.merged.extend_from_slice(&o.acts);
    }
    // PL activations go to the arena; their points are breakpoints.
    s.arena.clear();
    s.spans.clear();
    s.brk.clear();
    s.brk.push(o.lo);
    s.brk.push(o.hi);
    for a in &s.merged {
        let t = a.term as usize;
        let term = &o.pl[t];
        if term.is_empty() || !pl::act_keeps_pl(a.act) {
            s.spans.push((0, 0));
            let before = s.brk.len();
            o.terms[t].kinks(&mut s.brk);
            // Keep only the kinks inside the range.
            let mut j = before;
            for i in before..s.brk.len() {
                let x = s.brk[i];
                if x > o.lo && x < o.hi {
                    s.brk[j] = x;
                    j += 1;
                }
            }
            s.brk.truncate(j);
        } else {
            pl::activate(term, a.w, a.act, &mut s.a);
            let start = s.arena.len();
            s.arena.extend_from_slice(&s.a);
            s.spans.push((start, s.arena.len()));
            for &(x, _) in &s.a {
                if x > o.lo && x < o.hi {
                    s.brk.push(x);
                }
            }
        }
    }
    s.brk.sort_unstable_by(f64::total_cmp);
    s.brk.dedup();
    let acts = &s.merged;
    let arena = &s.arena;
    let spans = &s.spans;
    let agg = o.agg;
    let mut f = |x: f64| -> f64 {
        let mut mu = 0.0;
        for (a, &(b, e)) in acts.iter().zip(spans.iter()) {
            let v = if e > b {
                knots_right(&arena[b..e], x)
            } else {
                tnorm(
                    act_tnorm(a.act),
                    o.terms[a.term as usize].eval(x, 0.0, vars),
                    a.w,
                )
            };
            mu = snorm(agg, mu, v);
        }
        mu
    };
    // ASUM of PL terms is a polynomial of degree n between breakpoints.
    let n = acts.len();
    // x·μ has degree n + 1; m nodes are exact up to degree 2m − 1.
    let fixed_m = (n + 3) / 2;
    let polynomial =
        o.all_pl && agg == SNorm::ProbabilisticSum && acts.iter().all(|a| pl::act_keeps_pl(a.act));
    let quad = if polynomial && fixed_m < gl.len() {
        Quad::Fixed(&gl[fixed_m])
    } else {
        Quad::Adaptive(&gl[8])
    };
    let g = Generic { brk: &s.brk, quad };
    match kind {
        IntegralKind::Cog => g.centroid(&mut f, &mut s.cum),
        IntegralKind::Coa => g.bisector(&mut f, &mut s.cum),
        IntegralKind::Lm => g.maxima(&mut f).0,
        IntegralKind::Rm => g.maxima(&mut f).1,
        IntegralKind::Mm => g.maxima(&mut f).2,
    }
}

/// Integral methods over an output whose terms are all singletons: the
/// aggregate is a discrete fuzzy set (ACCU over ACT(μᵢ, w) at each position).
fn singletons(
    o: &OutVar,
    single: &super::compile::Singles,
    kind: IntegralKind,
    s: &mut Scratch,
) -> f64 {
    let n = single.xs.len();
    s.disc.clear();
    s.disc.resize(n, 0.0);
    for a in &o.acts {
        for &(i, mu) in &single.map[a.term as usize] {
            s.disc[i] = snorm(o.agg, s.disc[i], tnorm(act_tnorm(a.act), mu, a.w));
        }
    }
    let xs = &single.xs;
    let m = &s.disc;
    match kind {
        IntegralKind::Cog => {
            let (mut sw, mut sxw) = (0.0, 0.0);
            for i in 0..n {
                sw += m[i];
                sxw += xs[i] * m[i];
            }
            sxw / sw
        }
        IntegralKind::Coa => {
            let total: f64 = m.iter().sum();
            if total.is_nan() || total <= 0.0 {
                return f64::NAN;
            }
            let half = 0.5 * total;
            let mut acc = 0.0;
            let mut left = xs[n - 1];
            for i in 0..n {
                acc += m[i];
                if acc >= half {
                    left = xs[i];
                    break;
                }
            }
            let mut acc = 0.0;
            let mut right = xs[0];
            for i in (0..n).rev() {
                acc += m[i];
                if acc >= half {
                    right = xs[i];
                    break;
                }
            }
            0.5 * (left + right)
        }
        IntegralKind::Lm | IntegralKind::Rm | IntegralKind::Mm => {
            let h = m.iter().fold(f64::NEG_INFINITY, |a, &b| a.max(b));
            let thr = h - pl::PL_PLATEAU_REL_TOL * h.abs();
            let first = (0..n).find(|&i| m[i] >= thr).unwrap_or(0);
            let last = (0..n).rev().find(|&i| m[i] >= thr).unwrap_or(n - 1);
            match kind {
                IntegralKind::Lm => xs[first],
                IntegralKind::Rm => xs[last],
                _ => {
                    let mut end = first;
                    while end + 1 < n && m[end + 1] >= thr {
                        end += 1;
                    }
                    let (mut sum, mut cnt) = (0.0, 0.0);
                    for x in &xs[first..=end] {
                        sum += x;
                        cnt += 1.0;
                    }
                    sum / cnt
                }
            }
        }
    }
}

//! Defuzzification of one output: dispatch to the exact PL path, the
//! quadrature path, the singleton path, the weighted (Sugeno/Tsukamoto) path
//! or fuzzylite's sampled loops.

use super::compile::{Act, IntegralKind, Method, OutVar};
use super::membership::{knots_right, Vars};
use super::norms::{snorm, tnorm};
use super::pl::{self, snorm_keeps_pl, Pt};
use super::quadrature::{Generic, Gk15, Quad};
use super::sweep::{self, Piece};
use super::{closed_max, closed_sum, curved};
use super::{piecewise_cog, sampled, weighted};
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
    pub pieces: Vec<Piece>,
    pub ts: Vec<f64>,
    /// Pieces of the curved MAX centroid.
    pub curved: Vec<curved::CurvedPiece>,
    /// First-pass estimates of the piecewise COG.
    pub gk: Vec<Gk15>,
    /// Activations and candidate points of the closed-form MAX centroid.
    pub closed: Vec<closed_max::Curve>,
    pub closed_pts: Vec<f64>,
    /// Gaussian products of the closed-form ASUM centroid.
    pub products: Vec<closed_sum::Product>,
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
            pieces: Vec::with_capacity(N_ACT * terms),
            ts: Vec::with_capacity(N_ACT * terms + 2),
            curved: Vec::with_capacity(2 * brk),
            gk: Vec::with_capacity(2 * brk),
            closed: Vec::with_capacity(closed_max::MAX_CLOSED),
            // PL activations add their knots and crossings (beyond this
            // the closed form declines rather than allocate).
            closed_pts: Vec::with_capacity(
                closed_max::points_capacity(N_ACT * terms).max(2 * closed_max::MAX_CLOSED + 2)
                    + 16 * brk,
            ),
            products: Vec::with_capacity(closed_sum::products_capacity(closed_sum::MAX_ASUM)),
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
/// T-norms are monotonic. Fills `s.deg_by[off + t]` for each operator that
/// occurs and returns how many operators occur, listed in `kinds` / `offs`.
fn merged_degrees(
    o: &OutVar,
    s: &mut Scratch,
    kinds: &mut [Activation; N_ACT],
    offs: &mut [usize; N_ACT],
) -> usize {
    let n = o.terms.len();
    let mut nk = 0;
    for a in &o.acts {
        let off = act_index(a.act) * n;
        if !offs[..nk].contains(&off) {
            kinds[nk] = a.act;
            offs[nk] = off;
            nk += 1;
            s.deg_by[off..off + n].fill(0.0);
        }
        let i = off + a.term as usize;
        s.deg_by[i] = s.deg_by[i].max(a.w);
    }
    nk
}

/// The merged activations (see [`merged_degrees`]) as a list in `s.merged`.
fn merge_max(o: &OutVar, s: &mut Scratch) {
    let n = o.terms.len();
    let mut kinds = [Activation::Min; N_ACT];
    let mut offs = [0usize; N_ACT];
    let nk = merged_degrees(o, s, &mut kinds, &mut offs);
    s.merged.clear();
    for t in 0..n {
        for k in 0..nk {
            let w = s.deg_by[offs[k] + t];
            if w > 0.0 {
                s.merged.push(Act {
                    term: t as u32,
                    w,
                    act: kinds[k],
                });
            }
        }
    }
}

fn exact_pl(o: &OutVar, kind: IntegralKind, s: &mut Scratch) -> f64 {
    let use_merged = o.agg == SNorm::Max;
    if use_merged {
        if let Some(g) = &o.grid {
            let mut kinds = [Activation::Min; N_ACT];
            let mut offs = [0usize; N_ACT];
            let first = o.acts[0].act;
            // Under ACCU MAX with one activation operator, the per-term
            // degrees that rule firing accumulated are the merged degrees.
            let (nk, deg) = if o.accu == Some(SNorm::Max) && o.acts.iter().all(|a| a.act == first) {
                kinds[0] = first;
                (1, &o.deg[..])
            } else {
                (merged_degrees(o, s, &mut kinds, &mut offs), &s.deg_by[..])
            };
            let (kinds, offs) = (&kinds[..nk], &offs[..nk]);
            if kind == IntegralKind::Cog {
                // The centroid needs only two sums: take them while sweeping.
                let mut am = sweep::AreaMoment::default();
                sweep::envelope(g, kinds, offs, deg, &mut s.pieces, &mut s.ts, &mut am);
                return am.moment / am.area;
            }
            sweep::envelope(g, kinds, offs, deg, &mut s.pieces, &mut s.ts, &mut s.b);
            return integral_of(&s.b, kind);
        }
        merge_max(o, s);
    } else {
        s.merged.clear();
        s.merged.extend_from_slice(&o.acts);
    }
    // The aggregate folds from the zero function.
    s.b.clear();
    s.b.push((o.lo, 0.0));
    s.b.push((o.hi, 0.0));
    // MAX(E, 0) = SUM(E, 0) = E: only the support of each activation needs
    // merging, the rest of E is copied.
    let support_only = matches!(o.agg, SNorm::Max | SNorm::UnboundedSum);
    for (n, a) in s.merged.iter().enumerate() {
        let term = &o.pl[a.term as usize];
        if n == 0 && support_only {
            pl::activate(term, a.w, a.act, &mut s.b);
            continue;
        }
        pl::activate(term, a.w, a.act, &mut s.a);
        if support_only {
            let Some((i, j)) = pl::support(&s.a) else {
                continue;
            };
            pl::merge_support(&s.b, &s.a[i..=j], o.agg, &mut s.c);
        } else {
            pl::merge(&s.b, &s.a, o.agg, &mut s.c);
        }
        std::mem::swap(&mut s.b, &mut s.c);
    }
    integral_of(&s.b, kind)
}

fn integral_of(p: &[Pt], kind: IntegralKind) -> f64 {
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
        if kind == IntegralKind::Cog {
            if let Some(family) = o.closed {
                let buf = closed_max::Buffers {
                    curves: &mut s.closed,
                    pts: &mut s.closed_pts,
                    spans: &mut s.spans,
                    arena: &mut s.arena,
                    tmp: &mut s.a,
                };
                let terms = (&o.terms[..], &o.pl[..]);
                if let Some(r) = closed_max::centroid(family, terms, &s.merged, (o.lo, o.hi), buf) {
                    return r;
                }
            }
            return curved::max_centroid(
                o,
                &s.merged,
                vars,
                &mut s.brk,
                &mut s.cum,
                &mut s.curved,
                (&gl[16], &gl[8]),
            );
        }
    } else {
        if let (Some(family), IntegralKind::Cog) = (o.closed, kind) {
            let (c, pts, prods) = (&mut s.closed, &mut s.closed_pts, &mut s.products);
            let range = (o.lo, o.hi);
            if let Some(r) =
                closed_sum::centroid(family, o.agg, &o.terms, &o.acts, range, c, pts, prods)
            {
                return r;
            }
        }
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
            keep_inside(&mut s.brk, before, o.lo, o.hi);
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
    // Clipping a curved term at a level (MIN at w, BDIF and NMIN at 1 − w)
    // puts a kink or jump where the term crosses that level: find those
    // crossings and make them breakpoints, so that the quadrature only ever
    // integrates smooth pieces.
    s.cum.clear();
    for (a, &(b, e)) in s.merged.iter().zip(s.spans.iter()) {
        if e > b {
            continue;
        }
        let level = match a.act {
            Activation::Min => a.w,
            Activation::BoundedDifference | Activation::NilpotentMinimum => 1.0 - a.w,
            _ => continue,
        };
        let term = &o.terms[a.term as usize];
        let before = s.cum.len();
        if term.level_crossings(level, &mut s.cum) {
            keep_inside(&mut s.cum, before, o.lo, o.hi);
            continue;
        }
        let mut g = |x: f64| term.eval(x, 0.0, vars) - level;
        let span = o.hi - o.lo;
        for w in s.brk.windows(2) {
            let n = ((64.0 * (w[1] - w[0]) / span).ceil() as usize).max(4);
            crossings(&mut g, w[0], w[1], n, &mut s.cum);
        }
    }
    if !s.cum.is_empty() {
        s.brk.extend_from_slice(&s.cum);
        s.brk.sort_unstable_by(f64::total_cmp);
        s.brk.dedup();
    }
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
    // Smooth S-norms of activations that are smooth between the breakpoints
    // (every clipping point is one) give a smooth integrand; the others
    // (BSUM, NSUM, DSUM, NMAX) switch where the arguments reach a sum of 1 or
    // zero, which are not breakpoints, so the adaptive rule always splits first.
    let smooth = acts.len() == 1
        || matches!(
            agg,
            SNorm::ProbabilisticSum | SNorm::EinsteinSum | SNorm::HamacherSum | SNorm::UnboundedSum
        );
    let quad = if polynomial && fixed_m < gl.len() {
        Quad::Fixed(&gl[fixed_m])
    } else if smooth {
        Quad::Smooth(&gl[16], &gl[8])
    } else {
        Quad::Adaptive(&gl[8])
    };
    if kind == IntegralKind::Cog && !matches!(quad, Quad::Fixed(_)) {
        let (arena, spans) = (&s.arena, &s.spans);
        if let Some(c) =
            piecewise_cog::centroid(o, vars, acts, arena, spans, &s.brk, quad, &mut s.gk)
        {
            return c;
        }
    }
    let g = Generic { brk: &s.brk, quad };
    match kind {
        IntegralKind::Cog => g.centroid(&mut f, &mut s.cum),
        IntegralKind::Coa => g.bisector(&mut f, &mut s.cum),
        IntegralKind::Lm => g.maxima(&mut f).0,
        IntegralKind::Rm => g.maxima(&mut f).1,
        IntegralKind::Mm => g.maxima(&mut f).2,
    }
}

/// Drops the points of `v[from..]` that are not strictly inside `(lo, hi)`.
pub(crate) fn keep_inside(v: &mut Vec<f64>, from: usize, lo: f64, hi: f64) {
    let mut j = from;
    for i in from..v.len() {
        let x = v[i];
        if x > lo && x < hi {
            v[j] = x;
            j += 1;
        }
    }
    v.truncate(j);
}

/// Pushes the sign changes of `g` on `[a, b]`: `n` samples, a sample
/// interval halved (up to 8 times) when `g` changes there by more than its
/// distance from zero at both ends (two crossings may hide in it), then
/// bisection to full precision.
fn crossings(g: &mut dyn FnMut(f64) -> f64, a: f64, b: f64, n: usize, out: &mut Vec<f64>) {
    let dx = (b - a) / n as f64;
    let mut x0 = a;
    let mut g0 = g(a);
    for k in 1..=n {
        let x1 = if k == n { b } else { a + k as f64 * dx };
        let g1 = g(x1);
        crossings_between(g, x0, g0, x1, g1, 8, out);
        x0 = x1;
        g0 = g1;
    }
}

fn crossings_between(
    g: &mut dyn FnMut(f64) -> f64,
    x0: f64,
    g0: f64,
    x1: f64,
    g1: f64,
    refine: u32,
    out: &mut Vec<f64>,
) {
    if g0 * g1 < 0.0 {
        let (mut lo, mut hi, mut glo) = (x0, x1, g0);
        for _ in 0..100 {
            let m = 0.5 * (lo + hi);
            if m <= lo || m >= hi {
                break;
            }
            let gm = g(m);
            if (gm < 0.0) == (glo < 0.0) {
                lo = m;
                glo = gm;
            } else {
                hi = m;
            }
        }
        out.push(0.5 * (lo + hi));
    } else if refine > 0 && g0 * g1 > 0.0 && g0.abs().min(g1.abs()) < (g1 - g0).abs() {
        let xm = 0.5 * (x0 + x1);
        let gm = g(xm);
        crossings_between(g, x0, g0, xm, gm, refine - 1, out);
        crossings_between(g, xm, gm, x1, g1, refine - 1, out);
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

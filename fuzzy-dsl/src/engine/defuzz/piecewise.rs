//! Quadrature between breakpoints, for every aggregate without a closed
//! form: the breakpoints are the activated PL terms' points, the curved
//! terms' kinks and the crossings of each clipping level, so that every
//! interval holds one smooth piece; the COG goes piece by piece
//! ([`super::piecewise_cog`]), the other methods and the polynomial ASUM of
//! PL terms through [`Generic`].

use super::merge::Merged;
use super::piecewise_cog;
use crate::engine::act::{act_tnorm, Act};
use crate::engine::membership::{knots_right, Vars};
use crate::engine::norms::{snorm, tnorm};
use crate::engine::pl::{self, Pt};
use crate::engine::quadrature::{Generic, Gk15, Quad};
use crate::engine::roots::{crossings, keep_inside};
use crate::engine::tables::{IntegralKind, OutVar, ScratchCaps};
use crate::model::{Activation, SNorm};

/// Scratch of [`defuzzify`].
#[derive(Debug, Clone)]
pub(crate) struct Scratch {
    merged: Merged,
    /// The activated PL terms, `spans` of `arena` (`(0, 0)` for the others).
    arena: Vec<Pt>,
    spans: Vec<(usize, usize)>,
    /// One activated term.
    act: Vec<Pt>,
    brk: Vec<f64>,
    /// Clipping crossings, then the quadrature's cumulative sums.
    cum: Vec<f64>,
    /// First-pass estimates of the piecewise COG.
    gk: Vec<Gk15>,
}

impl Scratch {
    pub(crate) fn new(caps: &ScratchCaps) -> Scratch {
        Scratch {
            merged: Merged::new(caps),
            arena: Vec::with_capacity(caps.brk),
            spans: Vec::with_capacity(caps.brk),
            act: Vec::with_capacity(caps.pl),
            brk: Vec::with_capacity(caps.brk),
            cum: Vec::with_capacity(caps.brk),
            gk: Vec::with_capacity(2 * caps.brk),
        }
    }
}

/// The integral `kind` of `o`'s aggregate (activations merged under MAX).
pub(crate) fn defuzzify(
    o: &OutVar,
    vars: Vars<'_>,
    kind: IntegralKind,
    s: &mut Scratch,
    gl: &[Vec<(f64, f64)>],
) -> f64 {
    if o.agg == SNorm::Max {
        s.merged.merge_max(o);
    } else {
        s.merged.copy(o);
    }
    breakpoints(o, vars, s);
    let acts = &s.merged.acts;
    let (arena, spans) = (&s.arena[..], &s.spans[..]);
    let quad = rule(o, acts, gl);
    if kind == IntegralKind::Cog && !matches!(quad, Quad::Fixed(_)) {
        if let Some(c) =
            piecewise_cog::centroid(o, vars, acts, arena, spans, &s.brk, quad, &mut s.gk)
        {
            return c;
        }
    }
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
    let g = Generic { brk: &s.brk, quad };
    match kind {
        IntegralKind::Cog => g.centroid(&mut f, &mut s.cum),
        IntegralKind::Coa => g.bisector(&mut f, &mut s.cum),
        IntegralKind::Lm => g.maxima(&mut f).0,
        IntegralKind::Rm => g.maxima(&mut f).1,
        IntegralKind::Mm => g.maxima(&mut f).2,
    }
}

/// The rule between breakpoints: exact Gauss–Legendre for the polynomial
/// ASUM of PL terms, the embedded pair for smooth integrands, else the
/// adaptive rule.
fn rule<'g>(o: &OutVar, acts: &[Act], gl: &'g [Vec<(f64, f64)>]) -> Quad<'g> {
    let agg = o.agg;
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
    if polynomial && fixed_m < gl.len() {
        Quad::Fixed(&gl[fixed_m])
    } else if smooth {
        Quad::Smooth(&gl[16], &gl[8])
    } else {
        Quad::Adaptive(&gl[8])
    }
}

/// Fills `s.arena`/`s.spans` with the activated PL terms and `s.brk` with
/// the sorted breakpoints of `s.merged.acts`.
fn breakpoints(o: &OutVar, vars: Vars<'_>, s: &mut Scratch) {
    // PL activations go to the arena; their points are breakpoints.
    s.arena.clear();
    s.spans.clear();
    s.brk.clear();
    s.brk.push(o.lo);
    s.brk.push(o.hi);
    for a in &s.merged.acts {
        let t = a.term as usize;
        let term = &o.pl[t];
        if term.is_empty() || !pl::act_keeps_pl(a.act) {
            s.spans.push((0, 0));
            let before = s.brk.len();
            o.terms[t].kinks(&mut s.brk);
            keep_inside(&mut s.brk, before, o.lo, o.hi);
        } else {
            pl::activate(term, a.w, a.act, &mut s.act);
            let start = s.arena.len();
            s.arena.extend_from_slice(&s.act);
            s.spans.push((start, s.arena.len()));
            for &(x, _) in &s.act {
                if x > o.lo && x < o.hi {
                    s.brk.push(x);
                }
            }
        }
    }
    s.brk.sort_unstable_by(f64::total_cmp);
    s.brk.dedup();
    clip_crossings(o, vars, s);
}

/// Clipping a curved term at a level (MIN at w, BDIF and NMIN at 1 − w)
/// puts a kink or jump where the term crosses that level: finds those
/// crossings and makes them breakpoints, so that the quadrature only ever
/// integrates smooth pieces.
fn clip_crossings(o: &OutVar, vars: Vars<'_>, s: &mut Scratch) {
    s.cum.clear();
    for (a, &(b, e)) in s.merged.acts.iter().zip(s.spans.iter()) {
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
}

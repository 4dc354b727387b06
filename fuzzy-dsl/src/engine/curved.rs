//! COG of a MAX aggregate of curved terms, one smooth piece at a time.
//!
//! Under MAX accumulation the aggregate is, on each piece between
//! breakpoints, one activated term: either clipped flat at its degree (MIN) or
//! following its own smooth shape. The breakpoints are the terms' kinks and
//! peaks (a Gaussian's mean, a Bell's or Cosine's centre, …) plus the points
//! where the highest activation changes or the highest one starts or stops
//! being clipped; those are found by sampling the range at 64 points (at
//! least 4 per elementary interval), halving a sample interval (up to 8
//! times) wherever another activation changes by more than its distance below
//! the highest one, and solving for each change with safeguarded regula falsi
//! (Illinois) to full precision. Each piece is checked again at its ends and
//! middle before it is integrated; a piece whose state still changes inside
//! after 48 such splits is integrated as a whole aggregate by the adaptive
//! rule. A flat piece then integrates in closed form, and so does a smooth
//! piece of a Cosine term; other smooth pieces use the embedded
//! Gauss–Legendre pair of [`super::quadrature`], evaluating only their own
//! term. A change of the highest activation that starts and ends
//! between two samples without showing in the values at the samples or at a
//! peak (a term crossing above the highest one and back away from its own
//! peak) is not resolved.

use super::compile::{Act, OutVar};
use super::defuzz::{act_tnorm, keep_inside};
use super::membership::Vars;
use super::norms::tnorm;
use super::quadrature::{integrate, GaussRule, Quad};
use crate::model::Activation;

/// Samples over the whole range for locating switches (spread over the
/// elementary intervals by length, at least [`MIN_SAMPLES`] in each).
const SAMPLES: f64 = 64.0;
const MIN_SAMPLES: usize = 4;

/// The state of the aggregate at x: which activation is highest (lowest
/// index on ties), whether it is clipped at its degree, and its value.
#[derive(Clone, Copy, PartialEq)]
struct State {
    winner: usize,
    clipped: bool,
}

fn value(o: &OutVar, a: &Act, x: f64, vars: Vars<'_>) -> (f64, bool) {
    let mu = o.terms[a.term as usize].eval(x, 0.0, vars);
    let clipped = a.act == Activation::Min && mu >= a.w;
    (tnorm(act_tnorm(a.act), mu, a.w), clipped)
}

fn state(o: &OutVar, acts: &[Act], x: f64, vars: Vars<'_>) -> (State, f64) {
    let mut best = State {
        winner: 0,
        clipped: false,
    };
    let mut bv = f64::NEG_INFINITY;
    for (i, a) in acts.iter().enumerate() {
        let (v, c) = value(o, a, x, vars);
        if v > bv {
            bv = v;
            best = State {
                winner: i,
                clipped: c,
            };
        }
    }
    (best, bv)
}

/// A root of `g` in `[a, b]` with `g(a)·g(b) < 0` (Illinois method).
fn illinois(
    g: &mut dyn FnMut(f64) -> f64,
    mut a: f64,
    mut b: f64,
    mut ga: f64,
    mut gb: f64,
) -> f64 {
    let mut side = 0i32;
    for _ in 0..100 {
        let c = (a * gb - b * ga) / (gb - ga);
        let c = if c > a && c < b { c } else { 0.5 * (a + b) };
        let gc = g(c);
        if gc == 0.0 || (b - a) <= 4.0 * f64::EPSILON * a.abs().max(b.abs()) {
            return c;
        }
        if (gc < 0.0) == (gb < 0.0) {
            b = c;
            gb = gc;
            if side == -1 {
                ga *= 0.5;
            }
            side = -1;
        } else {
            a = c;
            ga = gc;
            if side == 1 {
                gb *= 0.5;
            }
            side = 1;
        }
    }
    0.5 * (a + b)
}

/// Activations tracked per sample for the close-call test.
const MAXK: usize = 64;
/// How many times a suspicious sample interval may be halved.
const REFINE: u32 = 8;

/// The state at x, with every activation's value in `out` (first `MAXK`).
fn values(o: &OutVar, acts: &[Act], x: f64, vars: Vars<'_>, out: &mut [f64; MAXK]) -> (State, f64) {
    let mut best = State {
        winner: 0,
        clipped: false,
    };
    let mut bv = f64::NEG_INFINITY;
    for (i, a) in acts.iter().enumerate() {
        let (v, c) = value(o, a, x, vars);
        if i < MAXK {
            out[i] = v;
        }
        if v > bv {
            bv = v;
            best = State {
                winner: i,
                clipped: c,
            };
        }
    }
    (best, bv)
}

/// Whether the highest activation at both ends of a sample interval could
/// be overtaken in between (or start being clipped): some other activation
/// changes by more than its distance below the winner, allowing for the
/// winner's own change.
fn close_call(acts: &[Act], l: &[f64; MAXK], r: &[f64; MAXK], w: usize) -> bool {
    if acts.len() > MAXK {
        return false;
    }
    let dw = (l[w] - r[w]).abs();
    let aw = &acts[w];
    if aw.act == Activation::Min && (aw.w - l[w].max(r[w])) < dw {
        return true;
    }
    (0..acts.len()).any(|i| {
        if i == w {
            return false;
        }
        let d = (l[i] - r[i]).abs() + dw;
        l[w] - l[i] < d || r[w] - r[i] < d
    })
}

type Sample<'a> = (f64, State, &'a [f64; MAXK]);

/// Records the switches between two samples: solved directly when the
/// states differ, or after halving a close call.
fn scan(
    o: &OutVar,
    acts: &[Act],
    vars: Vars<'_>,
    (xa, sa, va): Sample<'_>,
    (xb, sb, vb): Sample<'_>,
    refine: u32,
    extra: &mut Vec<f64>,
) {
    if sa == sb {
        if refine > 0 && close_call(acts, va, vb, sa.winner) {
            let xm = 0.5 * (xa + xb);
            let mut vm = [0.0f64; MAXK];
            let (sm, _) = values(o, acts, xm, vars, &mut vm);
            scan(
                o,
                acts,
                vars,
                (xa, sa, va),
                (xm, sm, &vm),
                refine - 1,
                extra,
            );
            scan(
                o,
                acts,
                vars,
                (xm, sm, &vm),
                (xb, sb, vb),
                refine - 1,
                extra,
            );
        }
        return;
    }
    // Several changes may fall between two samples: after each one, look
    // again from just right of it.
    let (mut from, mut s_from) = (xa, sa);
    for _ in 0..acts.len() + 2 {
        if s_from == sb {
            break;
        }
        let r = switch_point(o, acts, vars, from, xb, s_from, sb);
        extra.push(r);
        let probe = r + (xb - r) * 1e-9;
        if probe >= xb {
            break;
        }
        from = r;
        s_from = state(o, acts, probe, vars).0;
    }
}

/// The first point in `[a, b]` where the state changes from `sa` (at `a`)
/// towards `sb` (at `b`): the earlier of the end of the current winner's
/// clipping and its crossing with the winner at `b`, each solved on a smooth
/// difference; bisection on the state itself when neither changes sign.
fn switch_point(
    o: &OutVar,
    acts: &[Act],
    vars: Vars<'_>,
    a: f64,
    b: f64,
    sa: State,
    sb: State,
) -> f64 {
    let cur = &acts[sa.winner];
    let mut best = f64::INFINITY;
    if cur.act == Activation::Min {
        let mut g = |x: f64| o.terms[cur.term as usize].eval(x, 0.0, vars) - cur.w;
        let (ga, gb) = (g(a), g(b));
        if ga * gb < 0.0 {
            best = best.min(illinois(&mut g, a, b, ga, gb));
        }
    }
    if sa.winner != sb.winner {
        let next = &acts[sb.winner];
        let mut g = |x: f64| value(o, cur, x, vars).0 - value(o, next, x, vars).0;
        // A zero at `a` is a tie that the state at `a` already broke in
        // `cur`'s favour (equal values, as where both are clipped at the same
        // degree): the change lies to the right, so only a sign change counts.
        let (ga, gb) = (g(a), g(b));
        if ga * gb < 0.0 {
            best = best.min(illinois(&mut g, a, b, ga, gb));
        }
    }
    if best.is_finite() {
        return best;
    }
    let (mut lo, mut hi) = (a, b);
    for _ in 0..200 {
        let m = 0.5 * (lo + hi);
        if m <= lo || m >= hi {
            break;
        }
        if state(o, acts, m, vars).0 == sa {
            lo = m;
        } else {
            hi = m;
        }
    }
    0.5 * (lo + hi)
}

/// Adds `(∫μ, ∫xμ)` over `[a, b]` to `acc`, after checking that the state is
/// the same near both ends and in the middle; when it is not, a switch was
/// missed by the sampling: locate it and handle both halves.
#[allow(clippy::too_many_arguments)]
fn piece(
    o: &OutVar,
    acts: &[Act],
    vars: Vars<'_>,
    a: f64,
    b: f64,
    scale: f64,
    xs: f64,
    (hi, lo): (GaussRule<'_>, GaussRule<'_>),
    acc: &mut (f64, f64),
    depth: u32,
) {
    if b <= a {
        return;
    }
    let eps = 1e-9 * (b - a);
    let m = 0.5 * (a + b);
    let (sa, va) = state(o, acts, a + eps, vars);
    let (sm, v) = state(o, acts, m, vars);
    let (sb, vb) = state(o, acts, b - eps, vars);
    if depth > 0 && (sa != sm || sm != sb) {
        let r = if sa != sm {
            switch_point(o, acts, vars, a + eps, m, sa, sm)
        } else {
            switch_point(o, acts, vars, m, b - eps, sm, sb)
        };
        if r > a && r < b {
            piece(o, acts, vars, a, r, scale, xs, (hi, lo), acc, depth - 1);
            piece(o, acts, vars, r, b, scale, xs, (hi, lo), acc, depth - 1);
            return;
        }
    }
    if sa != sm || sm != sb {
        // Out of depth with the state still changing inside: integrate the
        // aggregate itself with the adaptive rule rather than one term.
        let mut f = |x: f64| state(o, acts, x, vars).1.max(0.0);
        let (ia, im) = integrate(&mut f, a, b, Quad::Adaptive(lo), scale, xs);
        acc.0 += ia;
        acc.1 += im;
        return;
    }
    // Zero at both ends and in the middle: taken as zero throughout, since
    // the peaks of the unimodal terms are breakpoints (between breakpoints
    // such a term is monotone). The middle alone does not tell: a narrow term
    // peaking at one end is zero there.
    if va == 0.0 && v == 0.0 && vb == 0.0 {
        return;
    }
    let act = &acts[sm.winner];
    if sm.clipped {
        acc.0 += act.w * (b - a);
        acc.1 += act.w * 0.5 * (b - a) * (a + b);
    } else {
        // Unclipped, the piece is μ (MIN) or w·μ (PROD): in closed form
        // where the term's family has one.
        let factor = match act.act {
            Activation::Min => Some(1.0),
            Activation::Prod => Some(act.w),
            _ => None,
        };
        let closed = factor.and_then(|k| {
            let (ia, im) = o.terms[act.term as usize].area_moment(a, b)?;
            Some((k * ia, k * im))
        });
        let (ia, im) = closed.unwrap_or_else(|| {
            let mut f = |x: f64| value(o, act, x, vars).0;
            integrate(&mut f, a, b, Quad::Smooth(hi, lo), scale, xs)
        });
        acc.0 += ia;
        acc.1 += im;
    }
}

/// COG of `max_i ACT_i(μ_{t_i}(x), w_i)` over `[o.lo, o.hi]`.
pub(crate) fn max_centroid(
    o: &OutVar,
    acts: &[Act],
    vars: Vars<'_>,
    brk: &mut Vec<f64>,
    extra: &mut Vec<f64>,
    hi: &[(f64, f64)],
    lo: &[(f64, f64)],
) -> f64 {
    brk.clear();
    brk.push(o.lo);
    brk.push(o.hi);
    for a in acts {
        let before = brk.len();
        o.terms[a.term as usize].kinks(brk);
        keep_inside(brk, before, o.lo, o.hi);
    }
    brk.sort_unstable_by(f64::total_cmp);
    brk.dedup();
    // Switch points.
    extra.clear();
    let mut scale = 0.0;
    let span = o.hi - o.lo;
    // Two sample buffers, swapped rather than copied; a window starts with
    // the values at the end of the previous one (the same point).
    let mut bufs = [[0.0f64; MAXK]; 2];
    let (first, second) = bufs.split_at_mut(1);
    let (mut va, mut vb) = (&mut first[0], &mut second[0]);
    let (mut sp, mut vp) = values(o, acts, brk[0], vars, va);
    for w in brk.windows(2) {
        let (a, b) = (w[0], w[1]);
        let n = ((SAMPLES * (b - a) / span).ceil() as usize).max(MIN_SAMPLES);
        let dx = (b - a) / n as f64;
        scale += vp.abs() * dx;
        let mut xp = a;
        for k in 1..=n {
            let x = if k == n { b } else { a + k as f64 * dx };
            let (st, v) = values(o, acts, x, vars, vb);
            scale += v.abs() * dx;
            scan(o, acts, vars, (xp, sp, va), (x, st, vb), REFINE, extra);
            sp = st;
            vp = v;
            xp = x;
            std::mem::swap(&mut va, &mut vb);
        }
    }
    if !extra.is_empty() {
        brk.extend_from_slice(extra);
        brk.sort_unstable_by(f64::total_cmp);
        brk.dedup();
    }
    // One smooth piece at a time.
    let xs = o.lo.abs().max(o.hi.abs()).max(1.0);
    let mut acc = (0.0, 0.0);
    for w in brk.windows(2) {
        piece(o, acts, vars, w[0], w[1], scale, xs, (hi, lo), &mut acc, 48);
    }
    let (area, moment) = acc;
    moment / area
}

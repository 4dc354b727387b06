//! COG of a MAX aggregate of curved terms, one smooth piece at a time.
//!
//! Under MAX accumulation the aggregate is, on each piece between
//! breakpoints, one activated term: either clipped flat at its degree (MIN) or
//! following its own smooth shape. The breakpoints are found in three steps.
//!
//! 1. **Fixed points.** When every term's monotone pieces are known
//!    ([`monotone`](crate::engine::monotone): kinks, peaks, and the sigmoid pairs' extrema found
//!    once when the engine is built), those points plus the closed-form clip
//!    crossings (Gaussian, Cosine) split the range so that every activation
//!    is monotone on each interval, and the samples are just these points
//!    (and the points beside a jump). Otherwise (a `Function` term) the range
//!    is sampled at 64 points as well, at least 4 per interval.
//! 2. **Scan.** Between two samples the end values bound every monotone
//!    activation. The interval is halved (up to 8 times) while another
//!    activation could overtake the winner ([`close_call_monotone`]: its larger
//!    end value exceeds the winner's smaller one) or, where the winner
//!    changes, while a third activation could be highest in between
//!    ([`third_party`]). A change is solved with safeguarded regula falsi
//!    (Illinois) to 1e-13 of the range, and both sides of it are scanned
//!    again, since the root found need not be the first one.
//! 3. **Check.** Each piece is checked near its ends and in the middle
//!    before it is integrated; a piece whose state still changes inside after
//!    48 splits is integrated as a whole aggregate by the adaptive rule.
//!
//! Pieces are then integrated in two passes: flat pieces and the families
//! with closed forms ([`Mf::area_moment`](crate::engine::membership::Mf::area_moment):
//! Cosine, Gaussian, GaussianProduct, Spike, Concave, the polynomial shapes)
//! exactly; the others (Bell, the sigmoids) get an 8-node estimate first,
//! whose sum with the exact areas sets the absolute tolerance (1e-10
//! relative) of the embedded Gauss–Legendre pair of [`quadrature`](crate::engine::quadrature)
//! (the adaptive rule for a Bell with a power singularity at its centre).
//! What is not resolved: a change of the highest activation that starts and
//! ends between two samples without showing in the bounds (only possible
//! where the halving depth runs out).

use crate::engine::act::{act_tnorm, Act};
use crate::engine::membership::Vars;
use crate::engine::monotone::Monotone;
use crate::engine::norms::tnorm;
use crate::engine::quadrature::{
    integrate, integrate_smooth_from, rule_integrate, GaussRule, Quad,
};
use crate::engine::roots::{illinois, keep_inside};
use crate::engine::tables::{OutVar, ScratchCaps};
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
    let term = &o.terms[a.term as usize];
    let mu = term.eval(x, 0.0, vars);
    // A clip at (or above) the term's height never flattens it; counting it
    // would make the state flicker on a peak that rounds to exactly w.
    let clipped = a.act == Activation::Min && a.w < term.height && mu >= a.w;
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

/// Switch points are solved to this fraction of the range.
const X_TOL: f64 = 1e-13;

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

/// Whether, where the highest activation changes from `wa` (left) to `wb`
/// (right), a third activation could be highest somewhere in between: its
/// larger end value reaches the largest smaller end value of any
/// activation, a lower bound of the aggregate on the interval when every
/// activation is monotone there.
fn third_party(acts: &[Act], l: &[f64; MAXK], r: &[f64; MAXK], wa: usize, wb: usize) -> bool {
    let n = acts.len().min(MAXK);
    let floor = (0..n)
        .map(|i| l[i].min(r[i]))
        .fold(f64::NEG_INFINITY, f64::max);
    (0..n).any(|i| i != wa && i != wb && l[i].max(r[i]) > floor)
}

/// [`close_call`] when every activation is monotone on the interval: the
/// winner `w` at both ends can be overtaken inside only by an activation
/// whose larger end value exceeds the winner's smaller one (the winner's
/// clipping cannot start inside either: `min(w, μ)` of a monotone μ that is
/// below `w` at both ends stays below).
fn close_call_monotone(acts: &[Act], l: &[f64; MAXK], r: &[f64; MAXK], w: usize) -> bool {
    let n = acts.len().min(MAXK);
    let low = l[w].min(r[w]);
    (0..n).any(|i| i != w && l[i].max(r[i]) > low)
}

type Sample<'a> = (f64, State, &'a [f64; MAXK]);

/// What the scan knows about the activations, and how far it may chase.
struct Mode {
    /// Every activation is monotone between the breakpoints.
    monotone: bool,
    /// How many more switches one sample interval may still be split at.
    hops: usize,
}

/// Records the switches between two samples: solved directly when the
/// states differ and only the two winners can be involved, after halving
/// the interval when a close call or a third activation could hide another
/// change.
#[allow(clippy::too_many_arguments)]
fn scan(
    o: &OutVar,
    acts: &[Act],
    vars: Vars<'_>,
    (xa, sa, va): Sample<'_>,
    (xb, sb, vb): Sample<'_>,
    refine: u32,
    mode: &mut Mode,
    extra: &mut Vec<f64>,
) {
    // Where the aggregate is zero the winner is only a tie-break: the
    // interval ends in (or starts from) zero rather than switching.
    // It is unclipped there, though: a clip starting or ending inside is a
    // change to find.
    let zero = |v: &[f64; MAXK], s: State| v.get(s.winner) == Some(&0.0);
    let unclipped = |s: State| State {
        winner: s.winner,
        clipped: false,
    };
    let (sa, sb) = match (zero(va, sa), zero(vb, sb)) {
        (false, true) => (sa, unclipped(sa)),
        (true, false) => (unclipped(sb), sb),
        _ => (sa, sb),
    };
    let suspect = if sa == sb {
        if mode.monotone {
            close_call_monotone(acts, va, vb, sa.winner)
        } else {
            close_call(acts, va, vb, sa.winner)
        }
    } else {
        third_party(acts, va, vb, sa.winner, sb.winner)
    };
    if refine > 0 && suspect {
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
            mode,
            extra,
        );
        scan(
            o,
            acts,
            vars,
            (xm, sm, &vm),
            (xb, sb, vb),
            refine - 1,
            mode,
            extra,
        );
        return;
    }
    // A change, then both sides of it as new sample intervals, from just
    // left and just right of it: the root found need not be the first one
    // (the same two terms may cross three times), and a close call or a
    // third activation on either side is checked again.
    if sa == sb || mode.hops == 0 {
        return;
    }
    let r = switch_point(o, acts, vars, xa, xb, sa, sb);
    extra.push(r);
    let gap = X_TOL * (o.hi - o.lo);
    mode.hops -= 1;
    let left = r - ((r - xa) * 1e-9).max(gap);
    if left > xa {
        let mut vl = [0.0f64; MAXK];
        let (sl, _) = values(o, acts, left, vars, &mut vl);
        scan(
            o,
            acts,
            vars,
            (xa, sa, va),
            (left, sl, &vl),
            refine,
            mode,
            extra,
        );
    }
    let right = r + ((xb - r) * 1e-9).max(gap);
    if right < xb {
        let mut vr = [0.0f64; MAXK];
        let (sr, _) = values(o, acts, right, vars, &mut vr);
        scan(
            o,
            acts,
            vars,
            (right, sr, &vr),
            (xb, sb, vb),
            refine,
            mode,
            extra,
        );
    }
    mode.hops += 1;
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
    let xtol = X_TOL * (o.hi - o.lo);
    if cur.act == Activation::Min {
        let mut g = |x: f64| o.terms[cur.term as usize].eval(x, 0.0, vars) - cur.w;
        let (ga, gb) = (g(a), g(b));
        if ga * gb < 0.0 {
            best = best.min(illinois(&mut g, (a, b), (ga, gb), xtol));
        } else if ga == 0.0 && sa.clipped {
            // Leaves its clipping level right at `a` (a closed-form
            // crossing is a breakpoint; rounding puts it on either side).
            best = a;
        } else if gb == 0.0 {
            best = b;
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
            best = best.min(illinois(&mut g, (a, b), (ga, gb), xtol));
        } else if gb == 0.0 {
            best = best.min(b);
        }
    }
    if best.is_finite() {
        return best;
    }
    let (mut lo, mut hi) = (a, b);
    for _ in 0..200 {
        let m = 0.5 * (lo + hi);
        if m <= lo || m >= hi || hi - lo <= xtol {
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

/// How one piece between breakpoints is integrated (the first pass
/// classifies the pieces and estimates their areas; the second integrates
/// them to a tolerance set by the sum of those estimates).
#[derive(Debug, Clone, Copy)]
pub(crate) enum CurvedPiece {
    /// Integrated already (flat, zero or in closed form): `(∫μ, ∫xμ)`.
    Done(f64, f64),
    /// One activation's own curve on `[a, b]`, with its 8-node estimate.
    Term {
        a: f64,
        b: f64,
        act: u32,
        est: (f64, f64),
    },
    /// The whole aggregate on `[a, b]`: a switch the sampling left
    /// unresolved after every split; with its 8-node estimate.
    Aggregate { a: f64, b: f64, est: (f64, f64) },
}

impl CurvedPiece {
    /// The (estimated) area, for the tolerance.
    fn area(&self) -> f64 {
        match *self {
            CurvedPiece::Done(a, _) => a,
            CurvedPiece::Term { est, .. } | CurvedPiece::Aggregate { est, .. } => est.0,
        }
    }
}

/// Classifies `[a, b]` into `out`, after checking that the state is the
/// same near both ends and in the middle; when it is not, a switch was
/// missed by the sampling: locate it and classify both halves.
fn classify(
    o: &OutVar,
    acts: &[Act],
    vars: Vars<'_>,
    (a, b): (f64, f64),
    lo: GaussRule<'_>,
    out: &mut Vec<CurvedPiece>,
    depth: u32,
) {
    if b <= a {
        return;
    }
    if b - a <= X_TOL * (o.hi - o.lo) {
        // A sliver between two switches solved to the same point.
        let v = state(o, acts, 0.5 * (a + b), vars).1.max(0.0);
        out.push(CurvedPiece::Done(v * (b - a), v * 0.5 * (b - a) * (a + b)));
        return;
    }
    let eps = 1e-9 * (b - a);
    let m = 0.5 * (a + b);
    let (sa, va) = state(o, acts, a + eps, vars);
    let (sm, v) = state(o, acts, m, vars);
    let (sb, vb) = state(o, acts, b - eps, vars);
    // A zero end says nothing about the winner (a tie-break among zeros),
    // only that it is not clipped there.
    let unclipped = State {
        winner: sm.winner,
        clipped: false,
    };
    let sa = if va == 0.0 { unclipped } else { sa };
    let sb = if vb == 0.0 { unclipped } else { sb };
    if depth > 0 && (sa != sm || sm != sb) {
        let r = if sa != sm {
            switch_point(o, acts, vars, a + eps, m, sa, sm)
        } else {
            switch_point(o, acts, vars, m, b - eps, sm, sb)
        };
        if r > a && r < b {
            classify(o, acts, vars, (a, r), lo, out, depth - 1);
            classify(o, acts, vars, (r, b), lo, out, depth - 1);
            return;
        }
    }
    if sa != sm || sm != sb {
        // Out of depth with the state still changing inside: integrate the
        // aggregate itself with the adaptive rule rather than one term.
        let mut f = |x: f64| state(o, acts, x, vars).1.max(0.0);
        let est = rule_integrate(&mut f, a, b, lo);
        out.push(CurvedPiece::Aggregate { a, b, est });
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
        out.push(CurvedPiece::Done(
            act.w * (b - a),
            act.w * 0.5 * (b - a) * (a + b),
        ));
        return;
    }
    // Unclipped, the piece is μ (MIN) or w·μ (PROD): in closed form where
    // the term's family has one.
    let factor = match act.act {
        Activation::Min => Some(1.0),
        Activation::Prod => Some(act.w),
        _ => None,
    };
    let closed = factor.and_then(|k| {
        let (ia, im) = o.terms[act.term as usize].area_moment(a, b)?;
        Some((k * ia, k * im))
    });
    out.push(match closed {
        Some((ia, im)) => CurvedPiece::Done(ia, im),
        None => {
            let mut f = |x: f64| value(o, act, x, vars).0;
            CurvedPiece::Term {
                a,
                b,
                act: sm.winner as u32,
                est: rule_integrate(&mut f, a, b, lo),
            }
        }
    });
}

/// `(∫μ, ∫xμ)` of the classified pieces; the sum of their areas (estimated
/// where not yet known) sets the absolute tolerance.
fn integrate_pieces(
    o: &OutVar,
    acts: &[Act],
    vars: Vars<'_>,
    pieces: &[CurvedPiece],
    (hi, lo): (GaussRule<'_>, GaussRule<'_>),
) -> (f64, f64) {
    let scale = pieces.iter().map(|p| p.area().abs()).sum::<f64>();
    let xs = o.lo.abs().max(o.hi.abs()).max(1.0);
    let mut acc = (0.0, 0.0);
    for p in pieces {
        let (ia, im) = match *p {
            CurvedPiece::Done(ia, im) => (ia, im),
            CurvedPiece::Term { a, b, act, est } => {
                let act = &acts[act as usize];
                let mut f = |x: f64| value(o, act, x, vars).0;
                if o.terms[act.term as usize].analytic_between_kinks() {
                    integrate_smooth_from(&mut f, a, b, est, (hi, lo), scale, xs)
                } else {
                    integrate(&mut f, a, b, Quad::Adaptive(lo), scale, xs)
                }
            }
            CurvedPiece::Aggregate { a, b, .. } => {
                let mut f = |x: f64| state(o, acts, x, vars).1.max(0.0);
                integrate(&mut f, a, b, Quad::Adaptive(lo), scale, xs)
            }
        };
        acc.0 += ia;
        acc.1 += im;
    }
    acc
}

/// Scratch of [`centroid`].
#[derive(Debug, Clone)]
pub(crate) struct Scratch {
    brk: Vec<f64>,
    extra: Vec<f64>,
    pieces: Vec<CurvedPiece>,
}

impl Scratch {
    pub(crate) fn new(caps: &ScratchCaps) -> Scratch {
        Scratch {
            brk: Vec::with_capacity(caps.brk),
            extra: Vec::with_capacity(caps.brk),
            pieces: Vec::with_capacity(2 * caps.brk),
        }
    }
}

/// COG of `max_i ACT_i(μ_{t_i}(x), w_i)` over `[o.lo, o.hi]` for the merged
/// activations `acts`.
pub(crate) fn centroid(
    o: &OutVar,
    acts: &[Act],
    vars: Vars<'_>,
    s: &mut Scratch,
    gl: &[Vec<(f64, f64)>],
) -> f64 {
    max_centroid(
        o,
        acts,
        vars,
        (&mut s.brk, &mut s.extra),
        &mut s.pieces,
        (&gl[16], &gl[8]),
    )
}

/// Fills `brk` with the range's ends and the sorted fixed points inside:
/// the monotone pieces' points and clip crossings of every activation when
/// `mono` is known, else the terms' kinks. Returns whether a term jumps.
fn fixed_points(o: &OutVar, acts: &[Act], mono: Option<&[Monotone]>, brk: &mut Vec<f64>) -> bool {
    brk.clear();
    brk.push(o.lo);
    brk.push(o.hi);
    let mut jumps = false;
    for a in acts {
        let before = brk.len();
        let term = &o.terms[a.term as usize];
        match mono {
            Some(m) => {
                let t = &m[a.term as usize];
                brk.extend_from_slice(&t.points);
                jumps |= t.jumps;
                if a.act == Activation::Min {
                    term.level_crossings(a.w, brk);
                }
            }
            None => term.kinks(brk),
        }
        keep_inside(brk, before, o.lo, o.hi);
    }
    brk.sort_unstable_by(f64::total_cmp);
    brk.dedup();
    jumps
}

/// COG of `max_i ACT_i(μ_{t_i}(x), w_i)` over `[o.lo, o.hi]`.
fn max_centroid(
    o: &OutVar,
    acts: &[Act],
    vars: Vars<'_>,
    (brk, extra): (&mut Vec<f64>, &mut Vec<f64>),
    pieces: &mut Vec<CurvedPiece>,
    (hi, lo): (GaussRule<'_>, GaussRule<'_>),
) -> f64 {
    // With every term's monotone pieces known, each activation is monotone
    // between the breakpoints, so the breakpoints themselves are the
    // samples (see `close_call`); otherwise sample the range as well.
    let mono = o.mono.as_deref().filter(|_| acts.len() <= MAXK);
    let jumps = fixed_points(o, acts, mono, brk);
    // Where a term jumps, its value at the breakpoint is one side's limit:
    // sample just inside each end of the window as well.
    let jump_at = |x: f64| {
        jumps
            && mono.is_some_and(|m| {
                acts.iter().any(|a| {
                    m[a.term as usize].jumps
                        && o.pl[a.term as usize]
                            .windows(2)
                            .any(|p| p[0].0 == x && p[1].0 == x)
                })
            })
    };
    // Switch points.
    extra.clear();
    let span = o.hi - o.lo;
    // Two sample buffers, swapped rather than copied; a window starts with
    // the values at the end of the previous one (the same point).
    let mut bufs = [[0.0f64; MAXK]; 2];
    let (first, second) = bufs.split_at_mut(1);
    let (mut va, mut vb) = (&mut first[0], &mut second[0]);
    let (mut sp, _) = values(o, acts, brk[0], vars, va);
    let mut xp = brk[0];
    let mut inside = [0.0f64; 3];
    let mut mode = Mode {
        monotone: mono.is_some(),
        hops: acts.len() + 2,
    };
    for w in brk.windows(2) {
        let (a, b) = (w[0], w[1]);
        // The sample points after `a` in this window, ending with `b`.
        let mut pts = 0;
        let mut n = 1;
        if mono.is_some() {
            let eps = 1e-9 * (b - a);
            if jump_at(a) {
                inside[pts] = a + eps;
                pts += 1;
            }
            if jump_at(b) {
                inside[pts] = b - eps;
                pts += 1;
            }
            inside[pts] = b;
            pts += 1;
        } else {
            n = ((SAMPLES * (b - a) / span).ceil() as usize).max(MIN_SAMPLES);
        }
        let dx = (b - a) / n as f64;
        let count = if mono.is_some() { pts } else { n };
        for k in 1..=count {
            let x = if mono.is_some() {
                inside[k - 1]
            } else if k == n {
                b
            } else {
                a + k as f64 * dx
            };
            let (st, _) = values(o, acts, x, vars, vb);
            scan(
                o,
                acts,
                vars,
                (xp, sp, va),
                (x, st, vb),
                REFINE,
                &mut mode,
                extra,
            );
            sp = st;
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
    pieces.clear();
    for w in brk.windows(2) {
        classify(o, acts, vars, (w[0], w[1]), lo, pieces, 48);
    }
    let (area, moment) = integrate_pieces(o, acts, vars, pieces, (hi, lo));
    moment / area
}

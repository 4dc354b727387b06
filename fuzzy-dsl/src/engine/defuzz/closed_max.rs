//! COG of a MAX aggregate of Gaussian terms, or of Cosine terms of one
//! width, possibly with piecewise-linear terms beside them, under MIN (clip)
//! or PROD (scale) activation.
//!
//! For the two families every crossing is known in closed form:
//!
//! * a curve `S·g(x)` and a clipping level `v`: `c ± σ·√(2·ln(S/v))` for a
//!   Gaussian, `c ± acos(2v/S − 1)/k` for a Cosine of wavenumber `k = 2π/W`;
//! * two Gaussian curves: their logarithms are parabolas, so they meet where
//!   a quadratic in `x` vanishes;
//! * two Cosine curves of one width: on the common support both are
//!   `S·cos²(k(x − c)/2)` with a non-negative cosine, so they meet where
//!   `√S₁·cos(u) = √S₂·cos(u − δ)` (`u = k(x − c₁)/2`, `δ = k(c₂ − c₁)/2`),
//!   that is `R·cos(u − φ) = 0`.
//!
//! PL activations add their knots, the crossings of their segments with
//! each other and with flat tops (closed form), and those with the curves,
//! which [`super::line_curve`] solves where the curve's convexity is fixed
//! (at most two roots there, found by a safeguarded search).
//!
//! The aggregate is made of pieces: each activation's curve where it is not
//! clipped, its flat top where it is, the PL segments, and zero outside every
//! Cosine's support. Between two consecutive points where two pieces cross
//! or one ends, the order of the pieces cannot change, so one evaluation in
//! the middle names the highest (for Gaussians alone in the log domain,
//! without an `exp`). Neighbouring intervals with the same highest piece
//! merge, and each merged piece is integrated in closed form
//! (`gaussian_area_moment`, `cosine_area_moment`,
//! trapezoids for the segments). There is no quadrature: the result is exact
//! up to rounding and the root searches' 1e-13 of the range.

use super::curve::{
    curve_area_moment, curve_of, half_width_at, supported, wavenumber, Curve, MAX_CLOSED,
};
use super::curved_max;
use super::line_curve;
use super::merge::Merged;
use crate::engine::act::Act;
use crate::engine::act::N_ACT;
use crate::engine::family::Family;
use crate::engine::membership::Vars;
use crate::engine::membership::{knots_right, Mf};
use crate::engine::pl::{self, Pt};
use crate::engine::tables::{OutVar, ScratchCaps};

/// Scratch of [`defuzzify`]: the merged activations, [`Buffers`], and the
/// piecewise curved route it falls back to.
#[derive(Debug, Clone)]
pub(crate) struct Scratch {
    merged: Merged,
    curves: Vec<Curve>,
    pts: Vec<f64>,
    spans: Vec<(usize, usize)>,
    arena: Vec<Pt>,
    tmp: Vec<Pt>,
    curved: curved_max::Scratch,
}

impl Scratch {
    pub(crate) fn new(caps: &ScratchCaps) -> Scratch {
        Scratch {
            merged: Merged::new(caps),
            curves: Vec::with_capacity(MAX_CLOSED),
            // PL activations add their knots and crossings (beyond this
            // the closed form declines rather than allocate).
            pts: Vec::with_capacity(
                points_capacity(N_ACT * caps.terms).max(2 * MAX_CLOSED + 2) + 16 * caps.brk,
            ),
            spans: Vec::with_capacity(caps.brk),
            arena: Vec::with_capacity(caps.brk),
            tmp: Vec::with_capacity(caps.pl),
            curved: curved_max::Scratch::new(caps),
        }
    }
}

/// The COG of `o`'s MAX aggregate in closed form, or by the piecewise
/// curved route ([`curved_max`]) when the closed form declines.
pub(crate) fn defuzzify(
    o: &OutVar,
    vars: Vars<'_>,
    s: &mut Scratch,
    gl: &[Vec<(f64, f64)>],
) -> f64 {
    s.merged.merge_max(o);
    if let Some(family) = o.closed {
        let buf = Buffers {
            curves: &mut s.curves,
            pts: &mut s.pts,
            spans: &mut s.spans,
            arena: &mut s.arena,
            tmp: &mut s.tmp,
        };
        let terms = (&o.terms[..], &o.pl[..]);
        if let Some(r) = centroid(family, terms, &s.merged.acts, (o.lo, o.hi), buf) {
            return r;
        }
    }
    curved_max::centroid(o, &s.merged.acts, vars, &mut s.curved, gl)
}

/// How many candidate points `n` activations can produce.
pub(crate) fn points_capacity(n: usize) -> usize {
    let n = n.min(MAX_CLOSED);
    3 * n * n + 5 * n + 2
}

/// Which piece is highest on an interval.
#[derive(Clone, Copy, PartialEq)]
enum Top {
    Zero,
    Curve(usize),
    Flat(usize),
    /// A piecewise-linear activation (its index among the polylines).
    Pl(usize),
}

/// Scratch of [`centroid`].
pub(crate) struct Buffers<'s> {
    pub curves: &'s mut Vec<Curve>,
    pub pts: &'s mut Vec<f64>,
    /// The activated PL terms: spans of `arena`, and one term's points.
    pub spans: &'s mut Vec<(usize, usize)>,
    pub arena: &'s mut Vec<Pt>,
    pub tmp: &'s mut Vec<Pt>,
}

/// The COG of `MAX_i ACT_i(μ_i, w_i)` over `[lo, hi]` for the curved
/// activations of one [`Family`] and any PL ones (`pl[t]` non-empty);
/// `None` when an activation is neither MIN nor PROD, there are more than
/// [`MAX_CLOSED`], or the candidate points outgrow their buffer.
pub(crate) fn centroid(
    family: Family,
    (terms, pl): (&[Mf], &[Vec<Pt>]),
    acts: &[Act],
    (lo, hi): (f64, f64),
    buf: Buffers<'_>,
) -> Option<f64> {
    let Buffers {
        curves,
        pts,
        spans,
        arena,
        tmp,
    } = buf;
    if !supported(acts) {
        return None;
    }
    let k = wavenumber(family);
    curves.clear();
    spans.clear();
    arena.clear();
    for a in acts {
        let knots = &pl[a.term as usize];
        if knots.is_empty() {
            curves.push(curve_of(family, k, &terms[a.term as usize], a)?);
        } else {
            pl::activate(knots, a.w, a.act, tmp);
            if arena.len() + tmp.len() > arena.capacity() {
                return None;
            }
            let start = arena.len();
            arena.extend_from_slice(tmp);
            spans.push((start, arena.len()));
        }
    }
    let polys = Polys { spans, arena };
    candidates(family, k, curves, (lo, hi), pts);
    if !polys.spans.is_empty() && !pl_candidates(family, k, curves, &polys, (lo, hi), pts) {
        return None;
    }
    let (mut area, mut moment) = (0.0, 0.0);
    let mut add = |top: Top, a: f64, b: f64| {
        let (da, dm) = match top {
            Top::Zero => return,
            Top::Flat(i) => {
                let v = curves[i].level;
                (v * (b - a), v * 0.5 * (b - a) * (a + b))
            }
            Top::Curve(i) => curve_area_moment(family, &curves[i], a, b),
            Top::Pl(i) => poly_area_moment(polys.get(i), a, b),
        };
        area += da;
        moment += dm;
    };
    let mut run: Option<(Top, f64)> = None;
    for w in pts.windows(2) {
        let (a, b) = (w[0], w[1]);
        if b <= a {
            continue;
        }
        let top = top_at(family, k, curves, &polys, 0.5 * (a + b));
        match run {
            Some((t, _)) if t == top => {}
            Some((t, start)) => {
                add(t, start, a);
                run = Some((top, a));
            }
            None => run = Some((top, a)),
        }
    }
    if let Some((t, start)) = run {
        add(t, start, hi);
    }
    Some(moment / area)
}

/// The activated PL terms.
struct Polys<'a> {
    spans: &'a [(usize, usize)],
    arena: &'a [Pt],
}

impl Polys<'_> {
    fn get(&self, i: usize) -> &[Pt] {
        let (b, e) = self.spans[i];
        &self.arena[b..e]
    }

    fn iter(&self) -> impl Iterator<Item = &[Pt]> {
        (0..self.spans.len()).map(|i| self.get(i))
    }
}

/// `(∫, ∫x·)` over `[a, b]` of the polyline `p` (flat beyond its ends).
fn poly_area_moment(p: &[Pt], a: f64, b: f64) -> (f64, f64) {
    let (mut area, mut moment) = (0.0, 0.0);
    let mut piece = |(u, yu): Pt, (v, yv): Pt| {
        area += 0.5 * (v - u) * (yu + yv);
        moment += (v - u) * (u * (2.0 * yu + yv) + v * (yu + 2.0 * yv)) / 6.0;
    };
    let (first, last) = (p[0], p[p.len() - 1]);
    if a < first.0 {
        let v = b.min(first.0);
        piece((a, first.1), (v, first.1));
    }
    if b > last.0 {
        let u = a.max(last.0);
        piece((u, last.1), (b, last.1));
    }
    for g in segments(p, (a, b)) {
        piece((g.u, g.at(g.u)), (g.v, g.at(g.v)));
    }
    (area, moment)
}

/// A sloped or flat segment of a polyline, from `(x0, y0)` to `(x1, y1)`,
/// cut to `[u, v]` (`u < v`) by a window.
#[derive(Clone, Copy)]
struct Segment {
    x0: f64,
    y0: f64,
    x1: f64,
    y1: f64,
    u: f64,
    v: f64,
}

impl Segment {
    /// The segment's line at `x`.
    fn at(&self, x: f64) -> f64 {
        self.y0 + (self.y1 - self.y0) * (x - self.x0) / (self.x1 - self.x0)
    }
}

/// The segments of the polyline `p` that overlap `[a, b]` (jumps skipped).
fn segments(p: &[Pt], (a, b): (f64, f64)) -> impl Iterator<Item = Segment> + '_ {
    p.windows(2).filter_map(move |w| {
        let ((x0, y0), (x1, y1)) = (w[0], w[1]);
        let (u, v) = (x0.max(a), x1.min(b));
        (x1 > x0 && v > u).then_some(Segment {
            x0,
            y0,
            x1,
            y1,
            u,
            v,
        })
    })
}

/// Fills `pts` with `lo`, `hi` and, sorted between them, every point inside
/// where two pieces of the aggregate cross or one of them ends.
fn candidates(family: Family, k: f64, curves: &[Curve], (lo, hi): (f64, f64), pts: &mut Vec<f64>) {
    pts.clear();
    pts.push(lo);
    pts.push(hi);
    let mut push = |x: f64| {
        if x > lo && x < hi {
            pts.push(x);
        }
    };
    for (i, p) in curves.iter().enumerate() {
        if p.clipped() {
            push(p.clip.0);
            push(p.clip.1);
        } else {
            // The peak: where a level or another top can touch the curve
            // without crossing it, and often the middle of an interval that
            // is symmetric about it, where a midpoint test would meet that
            // tie. (A clipped curve's peak lies inside its own flat top.)
            push(p.c);
        }
        if let Family::Cosine { .. } = family {
            push(p.c - p.spread);
            push(p.c + p.spread);
        }
        for (j, q) in curves.iter().enumerate() {
            if i == j {
                continue;
            }
            // Curve i meets the flat top of j (inside that top, where
            // curve i is not itself flat).
            if q.clipped() && q.level < p.s.min(p.level) {
                // A Cosine of q's scale meets q's level where q does.
                let d = if k != 0.0 && p.s == q.s {
                    0.5 * (q.clip.1 - q.clip.0)
                } else {
                    half_width_at(family, k, p, q.ln_level, q.level)
                };
                for x in [p.c - d, p.c + d] {
                    if x >= q.clip.0 && x <= q.clip.1 {
                        push(x);
                    }
                }
            }
            // Curve i meets curve j (once per pair).
            if j > i {
                let mut both = |x: f64| {
                    if !p.in_top(x) && !q.in_top(x) {
                        push(x);
                    }
                };
                match family {
                    Family::Gaussian => gaussian_crossings(p, q, &mut both),
                    Family::Cosine { .. } => cosine_crossing(k, p, q, &mut both),
                }
            }
        }
    }
    // Every other point lies strictly between `lo` and `hi`.
    pts.sort_unstable_by(f64::total_cmp);
    pts.dedup();
}

/// Adds to the sorted `pts` the knots of the PL activations and every point
/// where one of their segments meets another one, a curve or a curve's flat
/// top; `false` when `pts` would outgrow its capacity.
fn pl_candidates(
    family: Family,
    k: f64,
    curves: &[Curve],
    polys: &Polys<'_>,
    (lo, hi): (f64, f64),
    pts: &mut Vec<f64>,
) -> bool {
    let xtol = 1e-13 * (hi - lo);
    let mut full = false;
    let mut push = |x: f64| {
        if x > lo && x < hi {
            if pts.len() == pts.capacity() {
                full = true;
            } else {
                pts.push(x);
            }
        }
    };
    for (i, p) in polys.iter().enumerate() {
        for &(x, _) in p {
            push(x);
        }
        for seg in segments(p, (lo, hi)) {
            let Segment {
                x0,
                y0,
                x1,
                y1,
                u,
                v,
            } = seg;
            let line = |x: f64| seg.at(x);
            // Against another polyline's segments that overlap this one.
            for q in polys.iter().skip(i + 1) {
                for other in segments(q, (u, v)) {
                    let (s, t) = (other.u, other.v);
                    let (ds, dt) = (line(s) - other.at(s), line(t) - other.at(t));
                    if ds * dt < 0.0 {
                        push(s + ds / (ds - dt) * (t - s));
                    }
                }
            }
            for q in curves {
                // Against the flat top.
                if q.clipped() && y1 != y0 {
                    let x = x0 + (q.level - y0) / (y1 - y0) * (x1 - x0);
                    if x >= u && x <= v && x >= q.clip.0 && x <= q.clip.1 {
                        push(x);
                    }
                }
                // Against the curve, where it is not flat.
                let mut off_top = |x: f64| {
                    if !q.in_top(x) {
                        push(x);
                    }
                };
                if y1 == y0 {
                    // A level: the closed form.
                    if y0 > 0.0 && y0 < q.s {
                        let d = half_width_at(family, k, q, y0.ln(), y0);
                        for x in [q.c - d, q.c + d] {
                            if x >= u && x <= v {
                                off_top(x);
                            }
                        }
                    }
                } else {
                    let ends = ((u, line(u)), (v, line(v)));
                    line_curve::crossings(family, k, q, ends, xtol, &mut off_top);
                }
            }
        }
    }
    if full {
        return false;
    }
    pts.sort_unstable_by(f64::total_cmp);
    pts.dedup();
    true
}

/// Where `p.s·exp(−(x−p.c)²/2σp²) = q.s·exp(−(x−q.c)²/2σq²)`.
fn gaussian_crossings(p: &Curve, q: &Curve, out: &mut dyn FnMut(f64)) {
    // y = x − p.c: ln sp − ap·y² = ln sq − aq·(y − d)².
    let (ap, aq) = (0.5 / (p.spread * p.spread), 0.5 / (q.spread * q.spread));
    let d = q.c - p.c;
    let a = aq - ap;
    let b = -2.0 * aq * d;
    let c = aq * d * d + (p.ln_s - q.ln_s);
    if a.abs() <= 1e-14 * ap.max(aq) {
        if b != 0.0 {
            out(p.c - c / b);
        }
        return;
    }
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return;
    }
    let r = -0.5 * (b + b.signum() * disc.sqrt());
    if r == 0.0 {
        out(p.c);
        return;
    }
    out(p.c + r / a);
    out(p.c + c / r);
}

/// Where two Cosine curves of wavenumber `k` meet on their common support.
fn cosine_crossing(k: f64, p: &Curve, q: &Curve, out: &mut dyn FnMut(f64)) {
    use std::f64::consts::{FRAC_PI_2, PI};
    // u = k(x − p.c)/2 ∈ [−π/2, π/2] on p's support, u − δ on q's.
    let delta = 0.5 * k * (q.c - p.c);
    let (rp, rq) = (p.s.sqrt(), q.s.sqrt());
    // √sp·cos u − √sq·cos(u − δ) = P·cos u + Q·sin u.
    let big_p = rp - rq * delta.cos();
    let big_q = -rq * delta.sin();
    if big_p == 0.0 && big_q == 0.0 {
        return;
    }
    let (ulo, uhi) = (
        (-FRAC_PI_2).max(delta - FRAC_PI_2),
        FRAC_PI_2.min(delta + FRAC_PI_2),
    );
    if ulo > uhi {
        return;
    }
    // R·cos(u − φ) = 0 at u = φ + π/2 + mπ: the one in [ulo, ulo + π).
    let phi = big_q.atan2(big_p);
    let u = ulo + (phi + FRAC_PI_2 - ulo).rem_euclid(PI);
    if u <= uhi {
        out(p.c + 2.0 * u / k);
    }
}

/// The highest piece at `x` (the first on ties).
fn top_at(family: Family, k: f64, curves: &[Curve], polys: &Polys<'_>, x: f64) -> Top {
    let mut best = Top::Zero;
    if polys.spans.is_empty() {
        if let Family::Gaussian = family {
            // Compare logarithms: no exp.
            let mut bv = f64::NEG_INFINITY;
            for (i, q) in curves.iter().enumerate() {
                let y = (x - q.c) / q.spread;
                let v = q.ln_s - 0.5 * y * y;
                let (v, top) = if v >= q.ln_level {
                    (q.ln_level, Top::Flat(i))
                } else {
                    (v, Top::Curve(i))
                };
                if v > bv {
                    bv = v;
                    best = top;
                }
            }
            return best;
        }
    }
    let mut bv = 0.0;
    for (i, q) in curves.iter().enumerate() {
        let y = x - q.c;
        // Inside the flat top no exp or cosine is needed, nor where the
        // curve cannot beat the best so far.
        let (v, top) = if q.in_top(x) {
            (q.level, Top::Flat(i))
        } else if q.s.min(q.level) <= bv {
            continue;
        } else {
            let v = match family {
                Family::Gaussian => {
                    let t = y / q.spread;
                    q.s * (-0.5 * t * t).exp()
                }
                Family::Cosine { .. } if y.abs() > q.spread => continue,
                Family::Cosine { .. } => q.s * 0.5 * (1.0 + (k * y).cos()),
            };
            if v >= q.level {
                (q.level, Top::Flat(i))
            } else {
                (v, Top::Curve(i))
            }
        };
        if v > bv {
            bv = v;
            best = top;
        }
    }
    for (i, p) in polys.iter().enumerate() {
        let v = knots_right(p, x);
        if v > bv {
            bv = v;
            best = Top::Pl(i);
        }
    }
    best
}

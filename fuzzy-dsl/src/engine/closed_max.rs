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
//! ([`gaussian_area_moment`], [`super::membership::cosine_area_moment`],
//! trapezoids for the segments). There is no quadrature: the result is exact
//! up to rounding and the root searches' 1e-13 of the range.

use super::compile::Act;
use super::line_curve;
use super::membership::{gaussian_area_moment, knots_right, Mf, Shape};
use super::pl::{self, Pt};
use crate::model::Activation;

/// More activations than this take the general path (the candidate points
/// grow with the square of their number).
pub(crate) const MAX_CLOSED: usize = 16;

/// The family of an output whose terms all have closed-form crossings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Family {
    /// Every term is a Gaussian.
    Gaussian,
    /// Every term is a Cosine of this width.
    Cosine { width: f64 },
}

impl Family {
    /// The family of the curved `terms`, if they all belong to one (with
    /// positive, finite heights and parameters); the others must be
    /// piecewise linear (non-empty knots in `pl`). `None` without a curved
    /// term.
    pub(crate) fn of(terms: &[Mf], pl: &[Vec<Pt>]) -> Option<Family> {
        let mut curved = terms
            .iter()
            .zip(pl)
            .filter(|(_, k)| k.is_empty())
            .map(|(t, _)| t);
        let first = curved.next()?;
        let family = match first.shape {
            Shape::Gaussian { .. } => Family::Gaussian,
            Shape::Cosine { width, .. } => Family::Cosine { width },
            _ => return None,
        };
        let fits = |t: &Mf| {
            let h = t.height;
            h > 0.0
                && h.is_finite()
                && match (family, &t.shape) {
                    (Family::Gaussian, &Shape::Gaussian { mean, sigma }) => {
                        mean.is_finite() && sigma.is_finite() && sigma != 0.0
                    }
                    (Family::Cosine { width: w }, &Shape::Cosine { center, width }) => {
                        center.is_finite() && width == w && width > 0.0 && width.is_finite()
                    }
                    _ => false,
                }
        };
        (fits(first) && curved.all(fits)).then_some(family)
    }
}

/// One activation as the sweep sees it: the curve `s·g(x − c)`, and its flat
/// top `level` over `clip` when it is clipped.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Curve {
    pub c: f64,
    /// Gaussian: |σ|; Cosine: half the width.
    pub spread: f64,
    pub s: f64,
    /// `ln s` and `ln level` for Gaussians, which compare in the log domain
    /// (Cosines: `s` and `level` again, unused).
    pub ln_s: f64,
    /// The clipping level, `+∞` when the curve is not clipped.
    pub level: f64,
    pub ln_level: f64,
    /// Where the curve is at or above `level` (empty when not clipped).
    pub clip: (f64, f64),
    /// Cosines: `(sin, cos)` of `k·d` at the clip point `c + d`, known from
    /// the level without trigonometry (`cos = 2·level/s − 1`).
    clip_phase: (f64, f64),
}

impl Curve {
    pub(crate) fn clipped(&self) -> bool {
        self.level.is_finite()
    }

    /// Strictly inside the flat top.
    pub(crate) fn in_top(&self, x: f64) -> bool {
        x > self.clip.0 && x < self.clip.1
    }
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

/// At most [`MAX_CLOSED`] activations, each MIN or PROD.
fn supported(acts: &[Act]) -> bool {
    acts.len() <= MAX_CLOSED
        && acts
            .iter()
            .all(|a| matches!(a.act, Activation::Min | Activation::Prod))
}

/// The wavenumber `2π/W` of a Cosine family (0 for Gaussians).
pub(crate) fn wavenumber(family: Family) -> f64 {
    match family {
        Family::Gaussian => 0.0,
        Family::Cosine { width } => std::f64::consts::TAU / width,
    }
}

/// Fills `curves` with one [`Curve`] per activation and returns the
/// family's [`wavenumber`]; `None` when an activation is neither MIN nor
/// PROD, a term is not of the family, or there are more than [`MAX_CLOSED`].
pub(crate) fn curves_of(
    family: Family,
    terms: &[Mf],
    acts: &[Act],
    curves: &mut Vec<Curve>,
) -> Option<f64> {
    if !supported(acts) {
        return None;
    }
    let k = wavenumber(family);
    curves.clear();
    for a in acts {
        curves.push(curve_of(family, k, &terms[a.term as usize], a)?);
    }
    Some(k)
}

/// The [`Curve`] of activation `a` (MIN or PROD) of the term `t`.
fn curve_of(family: Family, k: f64, t: &Mf, a: &Act) -> Option<Curve> {
    let (c, spread) = match t.shape {
        Shape::Gaussian { mean, sigma } => (mean, sigma.abs()),
        Shape::Cosine { center, width } => (center, 0.5 * width),
        _ => return None,
    };
    let h = t.height;
    let clipped = a.act == Activation::Min && a.w < h;
    let s = if a.act == Activation::Prod {
        h * a.w
    } else {
        h
    };
    // Only the Gaussians compare in the log domain.
    let ln = |v: f64| if k == 0.0 { v.ln() } else { v };
    let mut curve = Curve {
        c,
        spread,
        s,
        ln_s: ln(s),
        level: f64::INFINITY,
        ln_level: f64::INFINITY,
        clip: (f64::INFINITY, f64::NEG_INFINITY),
        clip_phase: (0.0, 1.0),
    };
    if clipped {
        let d = half_width_at(family, k, &curve, ln(a.w), a.w);
        curve.level = a.w;
        curve.ln_level = ln(a.w);
        curve.clip = (c - d, c + d);
        if k != 0.0 {
            // 1 − cos = 2(s − w)/s keeps its relative precision near
            // the peak, so sin = √((1 − cos)(1 + cos)) does too.
            let one_minus = 2.0 * (s - a.w) / s;
            let cos = 1.0 - one_minus;
            curve.clip_phase = ((one_minus * (2.0 - one_minus)).max(0.0).sqrt(), cos);
        }
    }
    Some(curve)
}

/// `(∫, ∫x·)` of the curve (not clipped) over `[a, b]`.
pub(crate) fn curve_area_moment(family: Family, q: &Curve, a: f64, b: f64) -> (f64, f64) {
    match family {
        Family::Gaussian => {
            gaussian_area_moment(q.s, q.c, q.spread, a, b).unwrap_or((f64::NAN, f64::NAN))
        }
        Family::Cosine { .. } => cosine_piece(wavenumber(family), q, a, b),
    }
}

/// [`super::membership::cosine_area_moment`] of a Cosine curve, without trigonometry at the
/// ends that are its clip points or the ends of its support.
fn cosine_piece(k: f64, q: &Curve, a: f64, b: f64) -> (f64, f64) {
    let (lo, hi) = (q.c - q.spread, q.c + q.spread);
    if b <= lo || a >= hi {
        return (0.0, 0.0);
    }
    // Antiderivatives of ½(1 + cos ky) and y·½(1 + cos ky) (halved below),
    // in y = x − c, with (sin, cos) of k·y.
    let anti = |y: f64, (sn, cs): (f64, f64)| (y + sn / k, 0.5 * y * y + y * sn / k + cs / (k * k));
    let at = |x: f64| {
        let y = x - q.c;
        if q.clipped() && x == q.clip.1 {
            anti(y, q.clip_phase)
        } else if q.clipped() && x == q.clip.0 {
            anti(y, (-q.clip_phase.0, q.clip_phase.1))
        } else {
            anti(y, (k * y).sin_cos())
        }
    };
    // At a support end k·y = ±π.
    let (f1, g1) = if b >= hi {
        anti(q.spread, (0.0, -1.0))
    } else {
        at(b)
    };
    let (f0, g0) = if a <= lo {
        anti(-q.spread, (0.0, -1.0))
    } else {
        at(a)
    };
    let h = 0.5 * q.s;
    let area = h * (f1 - f0);
    (area, q.c * area + h * (g1 - g0))
}

/// Half the width of the set where `curve ≥ v` (`0 < v < s`), around its centre.
fn half_width_at(family: Family, k: f64, curve: &Curve, ln_v: f64, v: f64) -> f64 {
    match family {
        Family::Gaussian => curve.spread * (2.0 * (curve.ln_s - ln_v)).max(0.0).sqrt(),
        Family::Cosine { .. } => (2.0 * v / curve.s - 1.0).clamp(-1.0, 1.0).acos() / k,
    }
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

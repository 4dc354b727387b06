//! COG of a MAX aggregate of Gaussian terms, or of Cosine terms of one
//! width, under MIN (clip) or PROD (scale) activation, in closed form.
//!
//! For these two families every crossing is known in closed form:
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
//! The aggregate is made of pieces: each activation's curve where it is not
//! clipped, its flat top where it is, and zero outside every Cosine's
//! support. Between two consecutive points where two pieces cross or one
//! ends, the order of the pieces cannot change, so one evaluation in the
//! middle names the highest (for Gaussians in the log domain, without an
//! `exp`). Neighbouring intervals with the same highest piece merge, and each
//! merged piece is integrated in closed form ([`gaussian_area_moment`],
//! [`super::membership::cosine_area_moment`]). There is no search and no quadrature: the result
//! is exact up to rounding.

use super::compile::Act;
use super::membership::{gaussian_area_moment, Mf, Shape};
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
    /// The family of `terms`, if they all belong to one (with positive,
    /// finite heights and parameters).
    pub(crate) fn of(terms: &[Mf]) -> Option<Family> {
        let first = terms.first()?;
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
        terms.iter().all(fits).then_some(family)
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
    3 * n * n + 4 * n + 2
}

/// Which piece is highest on an interval.
#[derive(Clone, Copy, PartialEq)]
enum Top {
    Zero,
    Curve(usize),
    Flat(usize),
}

/// The closed-form COG of `MAX_i ACT_i(μ_i, w_i)` over `[lo, hi]`; `None`
/// when an activation is neither MIN nor PROD, or there are more than
/// [`MAX_CLOSED`]. `curves` and `pts` are scratch.
pub(crate) fn centroid(
    family: Family,
    terms: &[Mf],
    acts: &[Act],
    (lo, hi): (f64, f64),
    curves: &mut Vec<Curve>,
    pts: &mut Vec<f64>,
) -> Option<f64> {
    let k = curves_of(family, terms, acts, curves)?;
    candidates(family, k, curves, (lo, hi), pts);
    let (mut area, mut moment) = (0.0, 0.0);
    let mut add = |top: Top, a: f64, b: f64| {
        let (da, dm) = match top {
            Top::Zero => return,
            Top::Flat(i) => {
                let v = curves[i].level;
                (v * (b - a), v * 0.5 * (b - a) * (a + b))
            }
            Top::Curve(i) => curve_area_moment(family, &curves[i], a, b),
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
        let top = top_at(family, k, curves, 0.5 * (a + b));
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

/// The wavenumber `2π/W` of a Cosine family (0 for Gaussians).
pub(crate) fn wavenumber(family: Family) -> f64 {
    match family {
        Family::Gaussian => 0.0,
        Family::Cosine { width } => std::f64::consts::TAU / width,
    }
}

/// Fills `curves` with one [`Curve`] per activation and returns the
/// family's [`wavenumber`]; `None` when an activation is neither MIN nor
/// PROD, or there are more than [`MAX_CLOSED`].
pub(crate) fn curves_of(
    family: Family,
    terms: &[Mf],
    acts: &[Act],
    curves: &mut Vec<Curve>,
) -> Option<f64> {
    if acts.len() > MAX_CLOSED
        || acts
            .iter()
            .any(|a| !matches!(a.act, Activation::Min | Activation::Prod))
    {
        return None;
    }
    let k = wavenumber(family);
    curves.clear();
    for a in acts {
        let t = &terms[a.term as usize];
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
        curves.push(curve);
    }
    Some(k)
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
fn top_at(family: Family, k: f64, curves: &[Curve], x: f64) -> Top {
    let mut best = Top::Zero;
    match family {
        Family::Gaussian => {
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
        }
        Family::Cosine { .. } => {
            let mut bv = 0.0;
            for (i, q) in curves.iter().enumerate() {
                let y = x - q.c;
                // Inside the flat top no cosine is needed, nor where the
                // curve cannot beat the best so far.
                let (v, top) = if q.in_top(x) {
                    (q.level, Top::Flat(i))
                } else if y.abs() > q.spread || q.s.min(q.level) <= bv {
                    continue;
                } else {
                    let v = q.s * 0.5 * (1.0 + (k * y).cos());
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
        }
    }
    best
}

//! Activations of a closed-form [`Family`] as curves `s·g(x − c)` clipped
//! at a level, with their exact integrals: shared by the closed-form
//! centroids under MAX ([`super::closed_max`]) and under SUM/ASUM
//! ([`super::closed_sum`]).

use crate::engine::act::Act;
use crate::engine::family::Family;
use crate::engine::membership::{gaussian_area_moment, Mf};
use crate::model::{Activation, Membership};

/// More activations than this take the general path (the candidate points
/// grow with the square of their number).
pub(crate) const MAX_CLOSED: usize = 16;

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
    pub clip_phase: (f64, f64),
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

/// At most [`MAX_CLOSED`] activations, each MIN or PROD.
#[inline]
pub(crate) fn supported(acts: &[Act]) -> bool {
    acts.len() <= MAX_CLOSED
        && acts
            .iter()
            .all(|a| matches!(a.act, Activation::Min | Activation::Prod))
}

/// The wavenumber `2π/W` of a Cosine family (0 for Gaussians).
#[inline]
pub(crate) fn wavenumber(family: Family) -> f64 {
    match family {
        Family::Gaussian => 0.0,
        Family::Cosine { width } => std::f64::consts::TAU / width,
    }
}

/// Fills `curves` with one [`Curve`] per activation and returns the
/// family's [`wavenumber`]; `None` when an activation is neither MIN nor
/// PROD, a term is not of the family, or there are more than [`MAX_CLOSED`].
#[inline]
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
#[inline]
pub(crate) fn curve_of(family: Family, k: f64, t: &Mf, a: &Act) -> Option<Curve> {
    let (c, spread) = match t.shape {
        Membership::Gaussian { mean, sigma } => (mean, sigma.abs()),
        Membership::Cosine { center, width } => (center, 0.5 * width),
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
#[inline]
pub(crate) fn curve_area_moment(family: Family, q: &Curve, a: f64, b: f64) -> (f64, f64) {
    match family {
        Family::Gaussian => {
            gaussian_area_moment(q.s, q.c, q.spread, a, b).unwrap_or((f64::NAN, f64::NAN))
        }
        Family::Cosine { .. } => cosine_piece(wavenumber(family), q, a, b),
    }
}

/// `cosine_area_moment` of a Cosine curve, without trigonometry at the
/// ends that are its clip points or the ends of its support.
#[inline]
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
#[inline]
pub(crate) fn half_width_at(family: Family, k: f64, curve: &Curve, ln_v: f64, v: f64) -> f64 {
    match family {
        Family::Gaussian => curve.spread * (2.0 * (curve.ln_s - ln_v)).max(0.0).sqrt(),
        Family::Cosine { .. } => (2.0 * v / curve.s - 1.0).clamp(-1.0, 1.0).acos() / k,
    }
}

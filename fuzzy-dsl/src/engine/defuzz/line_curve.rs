//! Where a straight segment meets a Gaussian or Cosine curve.
//!
//! `h(x) = curve(x) − line(x)` has the curve's second derivative, so on each
//! interval where the curve's convexity is fixed (a Gaussian between and
//! beyond its inflection points `c ± σ`; a Cosine between `c ± W/4` and out
//! to its support's ends) `h` is convex or concave and has at most two
//! roots. With `h` of opposite signs at the ends there is exactly one;
//! with equal signs there are two only if `h` turns back across zero in
//! between, at the root of the monotone `h'`. Each root is solved with the
//! safeguarded regula falsi of [`roots::illinois`](crate::engine::roots::illinois) to `xtol`.

use super::curve::Curve;
use crate::engine::family::Family;
use crate::engine::roots::illinois;

/// The curve `s·g(x)` (not clipped) and its derivative.
fn curve_d(family: Family, k: f64, q: &Curve, x: f64) -> (f64, f64) {
    let y = x - q.c;
    match family {
        Family::Gaussian => {
            let t = y / q.spread;
            let g = q.s * (-0.5 * t * t).exp();
            (g, -t / q.spread * g)
        }
        Family::Cosine { .. } => {
            if y.abs() > q.spread {
                return (0.0, 0.0);
            }
            let (sn, cs) = (k * y).sin_cos();
            (0.5 * q.s * (1.0 + cs), -0.5 * q.s * k * sn)
        }
    }
}

/// Calls `out` with every x in `[x0, x1]` where the curve meets the line
/// through `(x0, y0)` and `(x1, y1)` (`x1 > x0`).
pub(crate) fn crossings(
    family: Family,
    k: f64,
    q: &Curve,
    ((x0, y0), (x1, y1)): ((f64, f64), (f64, f64)),
    xtol: f64,
    out: &mut dyn FnMut(f64),
) {
    let m = (y1 - y0) / (x1 - x0);
    let line = |x: f64| y0 + m * (x - x0);
    // Where the convexity changes (and, for a Cosine, where it ends).
    let cuts = match family {
        Family::Gaussian => [q.c - q.spread, q.c + q.spread, f64::NAN, f64::NAN],
        Family::Cosine { .. } => [
            q.c - q.spread,
            q.c - 0.5 * q.spread,
            q.c + 0.5 * q.spread,
            q.c + q.spread,
        ],
    };
    let mut p = x0;
    for &cut in cuts.iter().chain(std::iter::once(&x1)) {
        if cut.is_nan() || cut <= p {
            continue;
        }
        let r = cut.min(x1);
        if r > p {
            let mid = 0.5 * (p + r);
            let d = (mid - q.c).abs();
            let outside = family_is_cosine(family) && d > q.spread;
            if !outside {
                let convex = match family {
                    Family::Gaussian => d > q.spread,
                    Family::Cosine { .. } => d > 0.5 * q.spread,
                };
                on_fixed_convexity(family, k, q, &line, m, (p, r), convex, xtol, out);
            }
        }
        p = r;
        if p >= x1 {
            break;
        }
    }
}

fn family_is_cosine(family: Family) -> bool {
    matches!(family, Family::Cosine { .. })
}

/// The roots of `h = curve − line` on `[p, r]`, where `h` is convex
/// (`convex`) or concave.
#[allow(clippy::too_many_arguments)]
fn on_fixed_convexity(
    family: Family,
    k: f64,
    q: &Curve,
    line: &dyn Fn(f64) -> f64,
    m: f64,
    (p, r): (f64, f64),
    convex: bool,
    xtol: f64,
    out: &mut dyn FnMut(f64),
) {
    let mut h = |x: f64| curve_d(family, k, q, x).0 - line(x);
    let (hp, hr) = (h(p), h(r));
    if hp == 0.0 {
        out(p);
    }
    if hr == 0.0 {
        out(r);
    }
    if hp * hr < 0.0 {
        out(illinois(&mut h, (p, r), (hp, hr), xtol));
        return;
    }
    // Same signs: a convex h above zero at both ends may dip below it, a
    // concave one below zero may rise above it; the turn is where h' = 0.
    let may_turn = if convex { hp > 0.0 } else { hp < 0.0 };
    if !may_turn {
        return;
    }
    let mut dh = |x: f64| curve_d(family, k, q, x).1 - m;
    let (dp, dr) = (dh(p), dh(r));
    if dp * dr >= 0.0 {
        return;
    }
    let t = illinois(&mut dh, (p, r), (dp, dr), xtol);
    let ht = h(t);
    if ht * hp < 0.0 {
        out(illinois(&mut h, (p, t), (hp, ht), xtol));
        out(illinois(&mut h, (t, r), (ht, hr), xtol));
    }
}

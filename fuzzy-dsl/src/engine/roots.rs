//! Roots: one by the Illinois method, all sign changes by sampling and
//! bisection, and the filter that keeps those inside a range.

/// A root of `g` in `[a, b]` with `g(a)·g(b) < 0` (Illinois method), to
/// within `xtol`.
///
/// The aggregate is continuous across a switch between two continuous
/// pieces, so an error δ in the switch's position changes the integrals by
/// O(δ²); `xtol` is set far below what the quadrature tolerance needs. It
/// also ends the search where rounding noise in `g` would stall it.
pub(crate) fn illinois(
    g: &mut dyn FnMut(f64) -> f64,
    (mut a, mut b): (f64, f64),
    (mut ga, mut gb): (f64, f64),
    xtol: f64,
) -> f64 {
    let mut side = 0i32;
    for _ in 0..100 {
        let c = (a * gb - b * ga) / (gb - ga);
        let c = if c > a && c < b { c } else { 0.5 * (a + b) };
        if b - a <= xtol {
            return c;
        }
        let gc = g(c);
        if gc == 0.0 {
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
pub(crate) fn crossings(
    g: &mut dyn FnMut(f64) -> f64,
    a: f64,
    b: f64,
    n: usize,
    out: &mut Vec<f64>,
) {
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

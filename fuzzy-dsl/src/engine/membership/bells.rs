//! The bell-like families, fuzzylite 6's formulas times the height `h`:
//! Gaussian, GaussianProduct, Bell, Cosine, Spike, Concave.

use super::tol::Tol;

/// fuzzylite `Gaussian::membership`, times `h`.
#[inline]
pub(crate) fn gaussian(h: f64, (mean, sigma): (f64, f64), x: f64) -> f64 {
    h * ((-(x - mean) * (x - mean)) / (2.0 * sigma * sigma)).exp()
}

/// fuzzylite `GaussianProduct::membership`, times `h`.
#[inline]
pub(crate) fn gaussian_product(
    h: f64,
    (ma, sa, mb, sb): (f64, f64, f64, f64),
    x: f64,
    t: Tol,
) -> f64 {
    let mut a = 1.0;
    let mut b = 1.0;
    if t.lt(x, ma) {
        a = ((-(x - ma) * (x - ma)) / (2.0 * sa * sa)).exp();
    }
    if t.gt(x, mb) {
        b = ((-(x - mb) * (x - mb)) / (2.0 * sb * sb)).exp();
    }
    h * a * b
}

/// fuzzylite `Bell::membership`, times `h`.
#[inline]
pub(crate) fn bell(h: f64, (center, width, slope): (f64, f64, f64), x: f64) -> f64 {
    h * (1.0 / (1.0 + ((x - center) / width).abs().powf(2.0 * slope)))
}

/// fuzzylite `Cosine::membership`, times `h`.
#[inline]
pub(crate) fn cosine(h: f64, (center, width): (f64, f64), x: f64, t: Tol) -> f64 {
    if t.lt(x, center - 0.5 * width) || t.gt(x, center + 0.5 * width) {
        return h * 0.0;
    }
    let pi = 4.0 * 1.0f64.atan();
    h * (0.5 * (1.0 + (2.0 / width * pi * (x - center)).cos()))
}

/// fuzzylite `Spike::membership`, times `h`.
#[inline]
pub(crate) fn spike(h: f64, (center, width): (f64, f64), x: f64) -> f64 {
    h * (-(10.0 / width * (x - center)).abs()).exp()
}

/// fuzzylite `Concave::membership`, times `h`.
#[inline]
pub(crate) fn concave(h: f64, (inflection, end): (f64, f64), x: f64, t: Tol) -> f64 {
    if t.le(inflection, end) {
        if t.lt(x, end) {
            return h * (end - inflection) / (2.0 * end - inflection - x);
        }
    } else if t.gt(x, end) {
        return h * (inflection - end) / (inflection - 2.0 * end + x);
    }
    h * 1.0
}

//! Closed-form integrals `(∫μ, ∫x·μ)` of single curves.

/// The 4-node Gauss–Legendre rule on [-1, 1] (exact for degree 7).
pub(crate) const GL4: [(f64, f64); 4] = [
    (-0.861_136_311_594_052_6, 0.347_854_845_137_453_8),
    (-0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.861_136_311_594_052_6, 0.347_854_845_137_453_8),
];

/// `(∫μ, ∫x·μ)` over `[a, b]` of the Cosine `h·½(1 + cos(2π(x − c)/W))`,
/// zero outside `c ± W/2`; `None` for a width that is not positive and finite.
pub(crate) fn cosine_area_moment(
    h: f64,
    center: f64,
    width: f64,
    a: f64,
    b: f64,
) -> Option<(f64, f64)> {
    if !(width > 0.0 && width.is_finite()) {
        return None;
    }
    let (lo, hi) = (a.max(center - 0.5 * width), b.min(center + 0.5 * width));
    if hi <= lo {
        return Some((0.0, 0.0));
    }
    let k = std::f64::consts::TAU / width;
    // Antiderivatives in y = x − c, so that a far centre costs no precision.
    let f = |x: f64| {
        let y = x - center;
        let (s, c) = (k * y).sin_cos();
        (y + s / k, 0.5 * y * y + y * s / k + c / (k * k))
    };
    let (f1, g1) = f(hi);
    let (f0, g0) = f(lo);
    let h = 0.5 * h;
    let area = h * (f1 - f0);
    // ∫x·μ = c·∫μ + ∫y·μ.
    Some((area, center * area + h * (g1 - g0)))
}

/// `(∫μ, ∫x·μ)` over `[a, b]` of the Gaussian `h·exp(−(x − m)²/2σ²)`.
pub(crate) fn gaussian_area_moment(
    h: f64,
    m: f64,
    sigma: f64,
    a: f64,
    b: f64,
) -> Option<(f64, f64)> {
    let s = sigma.abs();
    if !(s > 0.0 && s.is_finite() && m.is_finite()) {
        return None;
    }
    let k = std::f64::consts::SQRT_2 * s;
    let (za, zb) = ((a - m) / k, (b - m) / k);
    let (ea, eb) = ((-za * za).exp(), (-zb * zb).exp());
    let d = erf_diff((erfc_abs(za, ea), za < 0.0), (erfc_abs(zb, eb), zb < 0.0));
    let area = h * s * (0.5 * std::f64::consts::PI).sqrt() * d;
    let moment = m * area + h * s * s * (ea - eb);
    Some((area, moment))
}

/// `erfc(|z|)`, given `e = exp(−z²)`: the scaled `erfcx(|z|)` (a Chebyshev
/// table, no further exp) times `e`.
pub(crate) fn erfc_abs(z: f64, e: f64) -> f64 {
    use errorfunctions::RealErrorFunctions;
    z.abs().erfcx() * e
}

/// `erf(z_b) − erf(z_a)` from `(erfc(|z|), z < 0)` at both ends: a
/// difference of two small erfc values in the tails, so a far tail keeps
/// its relative accuracy.
pub(crate) fn erf_diff((ea, neg_a): (f64, bool), (eb, neg_b): (f64, bool)) -> f64 {
    match (neg_a, neg_b) {
        (false, false) => ea - eb,
        (true, true) => eb - ea,
        (true, false) => 2.0 - ea - eb,
        (false, true) => ea + eb - 2.0,
    }
}

/// `(∫μ, ∫x·μ)` over `[a, b]` of a GaussianProduct `(ma, sa, mb, sb)` times
/// `h`, on a piece that lies in one of its regions (left of `ma`, right of
/// `mb`, between, or both when the means cross).
pub(crate) fn gaussian_product_area_moment(
    h: f64,
    (ma, sa, mb, sb): (f64, f64, f64, f64),
    a: f64,
    b: f64,
) -> Option<(f64, f64)> {
    let mid = 0.5 * (a + b);
    match (mid < ma, mid > mb) {
        (false, false) => Some((h * (b - a), h * 0.5 * (b - a) * (a + b))),
        (true, false) => gaussian_area_moment(h, ma, sa, a, b),
        (false, true) => gaussian_area_moment(h, mb, sb, a, b),
        (true, true) => {
            // exp(−(x−ma)²/2sa² − (x−mb)²/2sb²) = C·exp(−(x−m)²/2s²).
            let (va, vb) = (sa * sa, sb * sb);
            let p = 1.0 / va + 1.0 / vb;
            let m = (ma / va + mb / vb) / p;
            let c = (-(ma - mb) * (ma - mb) / (2.0 * (va + vb))).exp();
            gaussian_area_moment(h * c, m, p.recip().sqrt(), a, b)
        }
    }
}

/// `(∫μ, ∫x·μ)` over `[a, b]` (on one side of the centre) of the Spike
/// `h·e^{−10|x−c|/W}`, `W` non-zero and finite.
pub(crate) fn spike_area_moment(h: f64, center: f64, width: f64, a: f64, b: f64) -> (f64, f64) {
    let mid = 0.5 * (a + b);
    let k = 10.0 / width.abs();
    let (ea, eb) = (
        (-k * (a - center).abs()).exp(),
        (-k * (b - center).abs()).exp(),
    );
    if mid >= center {
        // e^{−k(x−c)}: ∫ = −e/k, ∫x = −e·(x/k + 1/k²).
        let area = (ea - eb) / k;
        let moment = ea * (a / k + 1.0 / (k * k)) - eb * (b / k + 1.0 / (k * k));
        (h * area, h * moment)
    } else {
        // e^{k(x−c)}: ∫ = e/k, ∫x = e·(x/k − 1/k²).
        let area = (eb - ea) / k;
        let moment = eb * (b / k - 1.0 / (k * k)) - ea * (a / k - 1.0 / (k * k));
        (h * area, h * moment)
    }
}

/// `(∫μ, ∫x·μ)` over `[a, b]` (on one side of `end`) of the Concave
/// `(inflection, end)` times `h`.
pub(crate) fn concave_area_moment(h: f64, inflection: f64, end: f64, a: f64, b: f64) -> (f64, f64) {
    let mid = 0.5 * (a + b);
    let flat = (h * (b - a), h * 0.5 * (b - a) * (a + b));
    if inflection <= end {
        if mid >= end {
            return flat;
        }
        // r/(D − x), D = 2e − i > x.
        let (r, d) = (end - inflection, 2.0 * end - inflection);
        let area = r * ((b - a) / (d - b)).ln_1p();
        (h * area, h * (d * area - r * (b - a)))
    } else {
        if mid <= end {
            return flat;
        }
        // r/(D + x), D = i − 2e > −x.
        let (r, d) = (inflection - end, inflection - 2.0 * end);
        let area = r * ((b - a) / (d + a)).ln_1p();
        (h * area, h * (r * (b - a) - d * area))
    }
}

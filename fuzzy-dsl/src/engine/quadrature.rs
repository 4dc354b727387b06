//! Gauss–Legendre quadrature and the defuzzifiers for aggregates that are not
//! piecewise linear.
//!
//! Two cases reach this module:
//!
//! * PL terms accumulated by ASUM (probabilistic sum): between two consecutive
//!   breakpoints of the activated terms each term is linear, so the fold
//!   `1 − Π(1 − aᵢ)` is a polynomial of degree `n` (the number of
//!   activations) and `x·μ` one of degree `n + 1`. A Gauss–Legendre rule with
//!   `⌈(n + 2)/2⌉` nodes is exact for both, so these integrals are exact up to
//!   rounding.
//! * Curved terms (Gaussian, Bell, sigmoids, Cosine, …) and the rational
//!   accumulations ESUM and HSUM: the breakpoints are the terms' own kinks
//!   plus the points where a clipped curved term crosses its clipping level
//!   (found by sampling and bisection), so each piece is smooth; each piece
//!   is integrated by adaptive bisection with an 8-node Gauss–Legendre rule on
//!   each half (always split at least three times, so that a feature between
//!   the nodes of both levels is not missed) until the two-level estimates
//!   agree to a relative 1e-10 (the issue asks for 1e-9). Pieces known to be
//!   smooth use an embedded pair instead: 16 nodes checked against 8 on the
//!   same interval, bisecting until they agree to the same tolerance.
//!
//! The bisector solves `∫ₗₒˣ μ = half` by safeguarded Newton steps; maxima are
//! found by sampling each elementary interval and refining with golden-section
//! search, then the plateau ends by bisection (to ~1e-15 of the range).

use super::pl::{Plateaus, PLATEAU_REL_TOL};

/// Nodes and weights of the `m`-point Gauss–Legendre rule on `[-1, 1]`.
pub(crate) fn gauss_legendre(m: usize) -> Vec<(f64, f64)> {
    let mut rule = Vec::with_capacity(m);
    for i in 1..=m {
        let mut x = (std::f64::consts::PI * (i as f64 - 0.25) / (m as f64 + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0f64, x);
            for k in 2..=m {
                let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
                p0 = p1;
                p1 = p2;
            }
            if m == 1 {
                p0 = 1.0;
                p1 = x;
            }
            dp = m as f64 * (x * p1 - p0) / (x * x - 1.0);
            let dx = p1 / dp;
            x -= dx;
            if dx.abs() < 1e-16 {
                break;
            }
        }
        // Recompute the derivative at the converged node for the weight.
        let (mut p0, mut p1) = (1.0f64, x);
        for k in 2..=m {
            let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
            p0 = p1;
            p1 = p2;
        }
        if m > 1 {
            dp = m as f64 * (x * p1 - p0) / (x * x - 1.0);
        }
        let w = if m == 1 {
            2.0
        } else {
            2.0 / ((1.0 - x * x) * dp * dp)
        };
        rule.push((if m == 1 { 0.0 } else { x }, w));
    }
    rule
}

/// `(∫f, ∫x·f)` on `[a, b]` with a fixed rule.
#[inline]
pub(crate) fn rule_integrate(
    f: &mut dyn FnMut(f64) -> f64,
    a: f64,
    b: f64,
    rule: &[(f64, f64)],
) -> (f64, f64) {
    let c = 0.5 * (a + b);
    let h = 0.5 * (b - a);
    let mut s = 0.0;
    let mut sx = 0.0;
    for &(t, w) in rule {
        let x = c + h * t;
        let y = f(x);
        s += w * y;
        sx += w * x * y;
    }
    (s * h, sx * h)
}

/// How to integrate between breakpoints.
#[derive(Clone, Copy)]
pub(crate) enum Quad<'r> {
    /// A rule exact for the integrand (polynomial between breakpoints).
    Fixed(&'r [(f64, f64)]),
    /// Adaptive bisection with the given 8-point rule, always splitting a few
    /// times first (for integrands whose kinks are not all breakpoints).
    Adaptive(&'r [(f64, f64)]),
    /// For an integrand known to be smooth on the interval: the first rule
    /// (16 nodes) checked against the second (8 nodes) on the same interval,
    /// bisecting until they agree.
    Smooth(&'r [(f64, f64)], &'r [(f64, f64)]),
}

/// A Gauss–Legendre rule on [-1, 1]: `(node, weight)` pairs.
pub(crate) type GaussRule<'r> = &'r [(f64, f64)];

const REL_TOL: f64 = 1e-10;
const MAX_DEPTH: u32 = 40;
const MIN_SPLITS: u32 = 3;

#[allow(clippy::too_many_arguments)]
fn adapt(
    f: &mut dyn FnMut(f64) -> f64,
    a: f64,
    b: f64,
    whole: (f64, f64),
    tol: f64,
    xscale: f64,
    rule: &[(f64, f64)],
    depth: u32,
) -> (f64, f64) {
    adapt_from(f, a, b, whole, tol, xscale, rule, depth, MIN_SPLITS)
}

#[allow(clippy::too_many_arguments)]
fn adapt_from(
    f: &mut dyn FnMut(f64) -> f64,
    a: f64,
    b: f64,
    whole: (f64, f64),
    tol: f64,
    xscale: f64,
    rule: &[(f64, f64)],
    depth: u32,
    min_splits: u32,
) -> (f64, f64) {
    let m = 0.5 * (a + b);
    let l = rule_integrate(f, a, m, rule);
    let r = rule_integrate(f, m, b, rule);
    let sum = (l.0 + r.0, l.1 + r.1);
    // Always split a few times first: a single rule can miss a feature that
    // falls between its nodes on both levels.
    let ok = MAX_DEPTH - depth >= min_splits
        && (sum.0 - whole.0).abs() <= tol
        && (sum.1 - whole.1).abs() <= tol * xscale;
    if ok || depth == 0 || m <= a || m >= b {
        return sum;
    }
    let l = adapt_from(f, a, m, l, 0.5 * tol, xscale, rule, depth - 1, min_splits);
    let r = adapt_from(f, m, b, r, 0.5 * tol, xscale, rule, depth - 1, min_splits);
    (l.0 + r.0, l.1 + r.1)
}

/// Embedded pair: accept the high-order estimate where the low-order one
/// agrees with it, else bisect.
///
/// For an integrand analytic on the interval the error of an n-node
/// Gauss–Legendre rule falls like ρ^(-2n) (ρ: the Bernstein ellipse of
/// analyticity), so the 16-node error is about the square of the 8-node
/// error `d = |G16 − G8|` relative to the integral `I`: d²/I. The estimate
/// is accepted when `d ≤ tol`, or when d²/I is below a hundredth of `tol`.
#[allow(clippy::too_many_arguments)]
fn smooth(
    f: &mut dyn FnMut(f64) -> f64,
    a: f64,
    b: f64,
    tol: f64,
    xscale: f64,
    hi: &[(f64, f64)],
    lo: &[(f64, f64)],
    depth: u32,
) -> (f64, f64) {
    smooth_given(f, a, b, tol, xscale, hi, lo, depth, None)
}

/// [`smooth`], with the `lo` estimate on `[a, b]` when already known.
#[allow(clippy::too_many_arguments)]
fn smooth_given(
    f: &mut dyn FnMut(f64) -> f64,
    a: f64,
    b: f64,
    tol: f64,
    xscale: f64,
    hi: &[(f64, f64)],
    lo: &[(f64, f64)],
    depth: u32,
    lo_known: Option<(f64, f64)>,
) -> (f64, f64) {
    let h = rule_integrate(f, a, b, hi);
    let l = lo_known.unwrap_or_else(|| rule_integrate(f, a, b, lo));
    let m = 0.5 * (a + b);
    let (d0, d1) = ((h.0 - l.0).abs(), (h.1 - l.1).abs() / xscale);
    let squared = 0.01 * tol * h.0.abs();
    if depth == 0
        || m <= a
        || m >= b
        || (d0 <= tol && d1 <= tol)
        || (d0 * d0 <= squared && d1 * d1 <= squared)
    {
        return h;
    }
    let p = smooth(f, a, m, 0.5 * tol, xscale, hi, lo, depth - 1);
    let q = smooth(f, m, b, 0.5 * tol, xscale, hi, lo, depth - 1);
    (p.0 + q.0, p.1 + q.1)
}

/// `(∫f, ∫x·f)` on `[a, b]`; `scale` is an estimate of `∫|f|` over the whole
/// domain, which sets the absolute tolerance of the adaptive rule.
pub(crate) fn integrate(
    f: &mut dyn FnMut(f64) -> f64,
    a: f64,
    b: f64,
    q: Quad<'_>,
    scale: f64,
    xscale: f64,
) -> (f64, f64) {
    if b <= a {
        return (0.0, 0.0);
    }
    match q {
        Quad::Fixed(rule) => rule_integrate(f, a, b, rule),
        Quad::Adaptive(rule) => {
            let whole = rule_integrate(f, a, b, rule);
            let tol = (REL_TOL * scale).max(1e-300);
            adapt(f, a, b, whole, tol, xscale, rule, MAX_DEPTH)
        }
        Quad::Smooth(hi, lo) => {
            let tol = (REL_TOL * scale).max(1e-300);
            smooth(f, a, b, tol, xscale, hi, lo, MAX_DEPTH)
        }
    }
}

/// `(∫f, ∫x·f)` on `[a, b]` for an `f` known to be analytic there, by the
/// embedded pair `(hi, lo)`, given the `lo` estimate on the whole interval
/// (already computed by the caller); `scale` as for [`integrate`].
pub(crate) fn integrate_smooth_from(
    f: &mut dyn FnMut(f64) -> f64,
    a: f64,
    b: f64,
    lo_whole: (f64, f64),
    (hi, lo): (GaussRule<'_>, GaussRule<'_>),
    scale: f64,
    xscale: f64,
) -> (f64, f64) {
    if b <= a {
        return (0.0, 0.0);
    }
    let tol = (REL_TOL * scale).max(1e-300);
    smooth_given(f, a, b, tol, xscale, hi, lo, MAX_DEPTH, Some(lo_whole))
}

/// Gauss–Kronrod 7/15 nodes on [0, 1] (the negative half by symmetry) and
/// weights: the Kronrod weights of all 15 nodes, and the Gauss weights of the
/// 7 Gauss nodes (odd indices here, and the centre).
const GK15_X: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];
const GK15_WK: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_2,
    0.140_653_259_715_525_9,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_727_8,
];
const GK15_WG: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

/// One Gauss–Kronrod 7/15 evaluation: the Kronrod estimate of `(∫f, ∫x·f)`
/// and its distance from the embedded Gauss estimate.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Gk15 {
    pub k: (f64, f64),
    pub d: (f64, f64),
}

/// [`Gk15`] on `[a, b]` (15 evaluations of `f`).
pub(crate) fn gk15(f: &mut dyn FnMut(f64) -> f64, a: f64, b: f64) -> Gk15 {
    let c = 0.5 * (a + b);
    let h = 0.5 * (b - a);
    let (mut k0, mut k1, mut g0, mut g1) = (0.0, 0.0, 0.0, 0.0);
    for (j, (&t, &wk)) in GK15_X.iter().zip(GK15_WK.iter()).enumerate() {
        let pts: &[f64] = if t == 0.0 {
            &[c]
        } else {
            &[c - h * t, c + h * t]
        };
        for &x in pts {
            let y = f(x);
            k0 += wk * y;
            k1 += wk * x * y;
            if j % 2 == 1 {
                let wg = GK15_WG[j / 2];
                g0 += wg * y;
                g1 += wg * x * y;
            }
        }
    }
    Gk15 {
        k: (k0 * h, k1 * h),
        d: (((k0 - g0) * h).abs(), ((k1 - g1) * h).abs()),
    }
}

/// Whether a [`Gk15`] estimate meets the absolute tolerance `tol` (moment:
/// `tol · xscale`). For an analytic integrand the Kronrod error is far below
/// the Gauss–Kronrod difference `d`: it falls about like `d^1.7` relative to
/// the integral (the 7-node Gauss error goes like ρ^-14, the 15-node
/// Kronrod rule's like ρ^-24, so the ratio of exponents is 24/14 ≈ 1.7);
/// QUADPACK's `(200·d/I)^1.5` is the same idea. Accepted when `d ≤ tol`,
/// or when `I·(d/I)^1.7` is below a tenth of `tol`.
fn gk_ok(g: &Gk15, tol: f64, xscale: f64) -> bool {
    let i = g.k.0.abs();
    let d1 = g.d.1 / xscale;
    if g.d.0 <= tol && d1 <= tol {
        return true;
    }
    let lim = 0.1 * tol;
    i > 0.0 && i * (g.d.0 / i).powf(1.7) <= lim && i * (d1 / i).powf(1.7) <= lim
}

/// `(∫f, ∫x·f)` on `[a, b]` for an `f` analytic there, given its [`Gk15`]
/// on the whole interval: accepted, or bisected until each part is.
/// `scale` (an estimate of the whole domain's `∫|f|`) sets the absolute
/// tolerance, as for [`integrate`].
pub(crate) fn integrate_gk_from(
    f: &mut dyn FnMut(f64) -> f64,
    (a, b): (f64, f64),
    first: Gk15,
    scale: f64,
    xscale: f64,
) -> (f64, f64) {
    let tol = (REL_TOL * scale).max(1e-300);
    gk_adapt(f, a, b, first, tol, xscale, MAX_DEPTH)
}

fn gk_adapt(
    f: &mut dyn FnMut(f64) -> f64,
    a: f64,
    b: f64,
    g: Gk15,
    tol: f64,
    xscale: f64,
    depth: u32,
) -> (f64, f64) {
    let m = 0.5 * (a + b);
    if depth == 0 || m <= a || m >= b || gk_ok(&g, tol, xscale) {
        return g.k;
    }
    let l = gk15(f, a, m);
    let r = gk15(f, m, b);
    let p = gk_adapt(f, a, m, l, 0.5 * tol, xscale, depth - 1);
    let q = gk_adapt(f, m, b, r, 0.5 * tol, xscale, depth - 1);
    (p.0 + q.0, p.1 + q.1)
}

/// Integral defuzzifiers for an aggregate given pointwise.
pub(crate) struct Generic<'a> {
    /// Sorted breakpoints, first = lo, last = hi.
    pub brk: &'a [f64],
    /// How to integrate between breakpoints.
    pub quad: Quad<'a>,
}

impl Generic<'_> {
    fn scale(&self, f: &mut dyn FnMut(f64) -> f64) -> (f64, f64) {
        // A coarse estimate of ∫|f| for the absolute tolerance.
        let mut s = 0.0;
        let lo = self.brk[0];
        let hi = self.brk[self.brk.len() - 1];
        let n = 16;
        let dx = (hi - lo) / n as f64;
        for i in 0..n {
            s += f(lo + (i as f64 + 0.5) * dx).abs() * dx;
        }
        (s.max(1e-300), lo.abs().max(hi.abs()).max(1.0))
    }

    /// `(∫μ, ∫xμ)` over the domain; per-interval areas go to `cum`.
    pub(crate) fn totals(&self, f: &mut dyn FnMut(f64) -> f64, cum: &mut Vec<f64>) -> (f64, f64) {
        let (scale, xs) = self.scale(f);
        cum.clear();
        let mut a = 0.0;
        let mut m = 0.0;
        for w in self.brk.windows(2) {
            let (ia, im) = integrate(f, w[0], w[1], self.quad, scale, xs);
            cum.push(ia);
            a += ia;
            m += im;
        }
        (a, m)
    }

    /// Centre of gravity.
    pub(crate) fn centroid(&self, f: &mut dyn FnMut(f64) -> f64, cum: &mut Vec<f64>) -> f64 {
        let (a, m) = self.totals(f, cum);
        m / a
    }

    /// Solves `∫ₐˣ f = r` for x in `[a, b]` (from the left) or `∫ₓᵇ f = r`
    /// (from the right), with safeguarded Newton steps.
    #[allow(clippy::too_many_arguments)]
    fn solve(
        &self,
        f: &mut dyn FnMut(f64) -> f64,
        a: f64,
        b: f64,
        r: f64,
        from_left: bool,
        scale: f64,
        xs: f64,
    ) -> f64 {
        let (mut lo, mut hi) = (a, b);
        let mut x = 0.5 * (a + b);
        for _ in 0..100 {
            let g = if from_left {
                integrate(f, a, x, self.quad, scale, xs).0 - r
            } else {
                integrate(f, x, b, self.quad, scale, xs).0 - r
            };
            // G is increasing in x from the left, decreasing from the right.
            let increasing_g = if from_left { g } else { -g };
            if increasing_g > 0.0 {
                hi = x;
            } else {
                lo = x;
            }
            if g.abs() <= 1e-15 * scale || hi - lo <= 1e-15 * xs {
                break;
            }
            let d = f(x);
            let step = if from_left { g / d } else { -g / d };
            let nx = x - step;
            x = if d > 0.0 && nx > lo && nx < hi {
                nx
            } else {
                0.5 * (lo + hi)
            };
        }
        x
    }

    /// Centre of area (bisector); the midpoint of the bisecting interval when
    /// a zero gap makes it an interval.
    pub(crate) fn bisector(&self, f: &mut dyn FnMut(f64) -> f64, cum: &mut Vec<f64>) -> f64 {
        let (total, _) = self.totals(f, cum);
        if total.is_nan() || total <= 0.0 {
            return f64::NAN;
        }
        let (scale, xs) = self.scale(f);
        let half = 0.5 * total;
        let n = cum.len();
        let mut left = self.brk[n];
        let mut acc = 0.0;
        for (j, &c) in cum.iter().enumerate() {
            if acc + c >= half {
                left = self.solve(f, self.brk[j], self.brk[j + 1], half - acc, true, scale, xs);
                break;
            }
            acc += c;
        }
        let mut right = self.brk[0];
        let mut acc = 0.0;
        for (j, &c) in cum.iter().enumerate().rev() {
            if acc + c >= half {
                right = self.solve(
                    f,
                    self.brk[j],
                    self.brk[j + 1],
                    half - acc,
                    false,
                    scale,
                    xs,
                );
                break;
            }
            acc += c;
        }
        0.5 * (left + right)
    }

    /// `(LM, RM, MM)` as in [`super::pl::maxima`], found numerically.
    pub(crate) fn maxima(&self, f: &mut dyn FnMut(f64) -> f64) -> (f64, f64, f64) {
        const S: usize = 48;
        let lo = self.brk[0];
        let hi = self.brk[self.brk.len() - 1];
        // Pass 1: the supremum, sampled then refined around local maxima.
        let mut h = f64::NEG_INFINITY;
        let mut cand = [(0.0f64, 0.0f64); 64];
        let mut ncand = 0usize;
        for w in self.brk.windows(2) {
            let (a, b) = (w[0], w[1]);
            if b <= a {
                continue;
            }
            let dx = (b - a) / S as f64;
            let mut prev2 = f64::NEG_INFINITY;
            let mut prev = f(a);
            h = h.max(prev);
            for k in 1..=S {
                let x = if k == S { b } else { a + k as f64 * dx };
                let y = f(x);
                h = h.max(y);
                if k >= 2 && prev >= prev2 && prev >= y {
                    let c = a + (k - 1) as f64 * dx;
                    let xm = golden_arg(f, c - dx, c + dx);
                    let ym = f(xm);
                    h = h.max(ym);
                    // Only a peak above its sample needs remembering (pass 2
                    // sees the sample itself); when the list is full, the
                    // lowest candidate gives way to a higher one.
                    if ym > prev {
                        if ncand < cand.len() {
                            cand[ncand] = (xm, ym);
                            ncand += 1;
                        } else {
                            let (i, low) =
                                cand.iter()
                                    .enumerate()
                                    .fold(
                                        (0, f64::INFINITY),
                                        |m, (i, c)| if c.1 < m.1 { (i, c.1) } else { m },
                                    );
                            if ym > low {
                                cand[i] = (xm, ym);
                            }
                        }
                    }
                }
                prev2 = prev;
                prev = y;
            }
        }
        let thr = h - PLATEAU_REL_TOL * h.abs();
        // Pass 2: the maximal set as a union of intervals, left to right.
        let mut set = Plateaus::new(1e-12 * (hi - lo));
        let mut x_prev = lo;
        let mut above_prev = f(lo) >= thr;
        if above_prev {
            set.add(lo, lo);
        }
        for w in self.brk.windows(2) {
            let (a, b) = (w[0], w[1]);
            if b <= a {
                continue;
            }
            let dx = (b - a) / S as f64;
            for k in 1..=S {
                let x = if k == S { b } else { a + k as f64 * dx };
                let above = f(x) >= thr;
                match (above_prev, above) {
                    (true, true) => set.add(x_prev, x),
                    (true, false) => set.add(x_prev, edge(f, x_prev, x, thr)),
                    (false, true) => set.add(edge(f, x, x_prev, thr), x),
                    (false, false) => {
                        // A narrow peak between two samples that are both below.
                        for &(xm, ym) in &cand[..ncand] {
                            if xm > x_prev && xm < x && ym >= thr {
                                set.add(edge(f, xm, x_prev, thr), edge(f, xm, x, thr));
                                break;
                            }
                        }
                    }
                }
                x_prev = x;
                above_prev = above;
            }
        }
        set.finish().unwrap_or((lo, hi, 0.5 * (lo + hi)))
    }
}

/// The boundary between `inside` (f ≥ thr) and `outside` (f < thr) by bisection.
fn edge(f: &mut dyn FnMut(f64) -> f64, inside: f64, outside: f64, thr: f64) -> f64 {
    let (mut a, mut b) = (inside, outside);
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if m == a || m == b {
            break;
        }
        if f(m) >= thr {
            a = m;
        } else {
            b = m;
        }
    }
    a
}

/// The arg max of f on `[a, b]` by golden-section search.
pub(crate) fn golden_arg(f: &mut dyn FnMut(f64) -> f64, a: f64, b: f64) -> f64 {
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut a, mut b) = (a, b);
    let mut c = b - g * (b - a);
    let mut d = a + g * (b - a);
    let mut fc = f(c);
    let mut fd = f(d);
    for _ in 0..120 {
        if (b - a).abs() <= 1e-15 * (a.abs() + b.abs()).max(1e-300) {
            break;
        }
        if fc >= fd {
            b = d;
            d = c;
            fd = fc;
            c = b - g * (b - a);
            fc = f(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + g * (b - a);
            fd = f(d);
        }
    }
    if fc >= fd {
        c
    } else {
        d
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn legendre_rules_are_exact_for_polynomials() {
        for m in 1..=12 {
            let r = gauss_legendre(m);
            let wsum: f64 = r.iter().map(|p| p.1).sum();
            assert!((wsum - 2.0).abs() < 1e-13, "m={m}");
            // ∫_0^2 x^(2m-1) dx = 2^(2m) / (2m)
            let deg = 2 * m - 1;
            let mut f = |x: f64| x.powi(deg as i32 - 1);
            let (_, got) = rule_integrate(&mut f, 0.0, 2.0, &r);
            let want = 2f64.powi(2 * m as i32) / (2 * m) as f64;
            assert!((got - want).abs() < 1e-11 * want, "m={m} {got} {want}");
        }
    }

    #[test]
    fn gauss_kronrod_is_exact_for_polynomials() {
        // Kronrod: degree 23; the embedded 7-node Gauss rule: degree 13.
        for deg in 0..=23 {
            let mut f = |x: f64| x.powi(deg);
            let g = gk15(&mut f, -0.5, 1.5);
            let want = (1.5f64.powi(deg + 1) - (-0.5f64).powi(deg + 1)) / (deg + 1) as f64;
            let want_x = (1.5f64.powi(deg + 2) - (-0.5f64).powi(deg + 2)) / (deg + 2) as f64;
            assert!(
                (g.k.0 - want).abs() <= 1e-12 * want.abs().max(1.0),
                "degree {deg}"
            );
            if deg < 23 {
                assert!(
                    (g.k.1 - want_x).abs() <= 1e-12 * want_x.abs().max(1.0),
                    "x·x^{deg}"
                );
            }
            if deg <= 13 {
                assert!(
                    g.d.0 <= 1e-12 * want.abs().max(1.0),
                    "Gauss part, degree {deg}"
                );
            }
        }
        // Not exact beyond: the pair disagrees on x^30.
        let g = gk15(&mut |x: f64| x.powi(30), -0.5, 1.5);
        assert!(g.d.0 > 1e-6);
    }

    #[test]
    fn gauss_kronrod_adaptive_meets_the_tolerance() {
        let mut f = |x: f64| (-(x - 3.0) * (x - 3.0) / 0.08).exp();
        let first = gk15(&mut f, 0.0, 10.0);
        let (a, m) = integrate_gk_from(&mut f, (0.0, 10.0), first, 0.5, 10.0);
        let want = (0.08f64 * std::f64::consts::PI).sqrt();
        assert!((a - want).abs() <= 1e-10 * want, "{a} vs {want}");
        assert!((m / a - 3.0).abs() <= 1e-10 * 3.0);
    }

    #[test]
    fn adaptive_gaussian_integral() {
        let r = gauss_legendre(8);
        let mut f = |x: f64| (-x * x / 2.0).exp();
        let (a, m) = integrate(&mut f, -10.0, 10.0, Quad::Adaptive(&r), 2.5, 10.0);
        assert!((a - (2.0 * std::f64::consts::PI).sqrt()).abs() < 1e-12);
        assert!(m.abs() < 1e-12);
    }

    #[test]
    fn generic_defuzzifiers_on_a_clipped_gaussian() {
        let r = gauss_legendre(8);
        // min(gauss(3, 1), 0.5) on [-4, 10]: plateau where gauss ≥ 0.5.
        let mut f = |x: f64| ((-(x - 3.0) * (x - 3.0)) / 2.0).exp().min(0.5);
        let brk = [-4.0, 10.0];
        let g = Generic {
            brk: &brk,
            quad: Quad::Adaptive(&r),
        };
        let mut cum = Vec::new();
        let c = g.centroid(&mut f, &mut cum);
        assert!((c - 3.0).abs() < 1e-6, "{c}");
        let b = g.bisector(&mut f, &mut cum);
        assert!((b - 3.0).abs() < 1e-6, "{b}");
        let (lm, rm, mm) = g.maxima(&mut f);
        let half_width = (2.0 * 2f64.ln()).sqrt();
        assert!((lm - (3.0 - half_width)).abs() < 1e-9, "{lm}");
        assert!((rm - (3.0 + half_width)).abs() < 1e-9, "{rm}");
        assert!((mm - 3.0).abs() < 1e-9, "{mm}");
    }

    #[test]
    fn generic_maxima_of_a_narrow_peak() {
        let r = gauss_legendre(8);
        let mut f = |x: f64| (-((x - 4.321) / 1e-3).powi(2)).exp();
        let brk = [0.0, 10.0];
        let g = Generic {
            brk: &brk,
            quad: Quad::Adaptive(&r),
        };
        let (lm, rm, mm) = g.maxima(&mut f);
        for v in [lm, rm, mm] {
            assert!((v - 4.321).abs() < 1e-6, "{lm} {rm} {mm}");
        }
    }
}

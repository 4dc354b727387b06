//! COG of a SUM or ASUM aggregate of the closed families of
//! [`super::closed_max`] (Gaussians; Cosines of one width under SUM), under
//! MIN or PROD activation, in closed form.
//!
//! * **SUM** integrates term by term: each activation is its curve outside
//!   its clip interval and flat inside it.
//! * **ASUM** (`1 − Π(1 − aᵢ)`) is split at the clip points, so that on each
//!   piece an activation is either a constant `wᵢ` or its curve `sᵢ·gᵢ`.
//!   With `C = Π(1 − wᵢ)` over the constant ones and `V` the curves,
//!   inclusion–exclusion gives
//!   `f = 1 − C + C·Σ_{∅≠S⊆V} (−1)^{|S|+1} Π_{i∈S} sᵢ·gᵢ`,
//!   and a product of Gaussians is a scaled Gaussian: precisions add, the
//!   centre is the precision-weighted mean, and each factor joined to a
//!   product of precision `τ` and centre `m` scales it by
//!   `exp(−½·τ·τᵢ/(τ + τᵢ)·(m − cᵢ)²)` (no cancellation). Every product's
//!   integral is an erf difference (erfc of `|z|` in the tails), its moment
//!   adds an exp; both are cached at the piece ends, which neighbouring
//!   pieces share.

use super::closed_max::points_capacity;
use super::curve::{curve_area_moment, curves_of, Curve, MAX_CLOSED};
use super::piecewise;
use crate::engine::act::Act;
use crate::engine::act::N_ACT;
use crate::engine::family::Family;
use crate::engine::membership::Vars;
use crate::engine::membership::{erf_diff, erfc_abs, Mf};
use crate::engine::tables::{IntegralKind, OutVar, ScratchCaps};
use crate::model::SNorm;

/// At most this many activations under ASUM (the products number `2ⁿ − 1`).
pub(crate) const MAX_ASUM: usize = 8;

/// A product of Gaussian curves: `amp·exp(−τ(x − m)²/2)`, with its
/// antiderivative pieces cached at the last end it was evaluated at.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Product {
    tau: f64,
    m: f64,
    ln_amp: f64,
    /// `exp(ln_amp)`, NaN until needed.
    amp: f64,
    /// The cache: `x`, `erfc(|z|)`, `z < 0`, `amp·exp(−z²)`.
    at: f64,
    erfc: f64,
    neg: bool,
    edge: f64,
}

impl Product {
    /// `erfc(|z|)`, `z < 0`, and `amp·exp(−z²)` at `x`.
    fn ends(&mut self, x: f64) -> (f64, bool, f64) {
        if x != self.at {
            if self.amp.is_nan() {
                self.amp = self.ln_amp.exp();
            }
            let z = (x - self.m) * (0.5 * self.tau).sqrt();
            let e = (-z * z).exp();
            self.at = x;
            self.erfc = erfc_abs(z, e);
            self.neg = z < 0.0;
            self.edge = self.amp * e;
        }
        (self.erfc, self.neg, self.edge)
    }

    /// `(∫, ∫x·)` over `[a, b]`.
    fn area_moment(&mut self, a: f64, b: f64) -> (f64, f64) {
        let (ea, na, ga) = self.ends(a);
        let (eb, nb, gb) = self.ends(b);
        let d = erf_diff((ea, na), (eb, nb));
        let area = self.amp * (std::f64::consts::FRAC_PI_2 / self.tau).sqrt() * d;
        (area, self.m * area + (ga - gb) / self.tau)
    }
}

/// Scratch of [`defuzzify`], with the piecewise quadrature it falls back to.
#[derive(Debug, Clone)]
pub(crate) struct Scratch {
    curves: Vec<Curve>,
    pts: Vec<f64>,
    products: Vec<Product>,
    piecewise: piecewise::Scratch,
}

impl Scratch {
    pub(crate) fn new(caps: &ScratchCaps) -> Scratch {
        Scratch {
            curves: Vec::with_capacity(MAX_CLOSED),
            pts: Vec::with_capacity(
                points_capacity(N_ACT * caps.terms).max(2 * MAX_CLOSED + 2) + 16 * caps.brk,
            ),
            products: Vec::with_capacity(products_capacity(MAX_ASUM)),
            piecewise: piecewise::Scratch::new(caps),
        }
    }
}

/// The COG of `o`'s SUM or ASUM aggregate in closed form, or by piecewise
/// quadrature when the closed form declines.
pub(crate) fn defuzzify(
    o: &OutVar,
    vars: Vars<'_>,
    s: &mut Scratch,
    gl: &[Vec<(f64, f64)>],
) -> f64 {
    if let Some(family) = o.closed {
        let (c, pts, prods) = (&mut s.curves, &mut s.pts, &mut s.products);
        let range = (o.lo, o.hi);
        if let Some(r) = centroid(family, o.agg, &o.terms, &o.acts, range, c, pts, prods) {
            return r;
        }
    }
    piecewise::defuzzify(o, vars, IntegralKind::Cog, &mut s.piecewise, gl)
}

/// How many products `n` activations need under ASUM.
pub(crate) fn products_capacity(n: usize) -> usize {
    1 << n.min(MAX_ASUM)
}

/// The closed-form COG of `ACCU_i ACT_i(μ_i, w_i)` for ACCU SUM (either
/// family) or ASUM (Gaussians); `None` for other cases, which take the
/// general path. `curves`, `pts` and `prods` are scratch.
#[allow(clippy::too_many_arguments)]
pub(crate) fn centroid(
    family: Family,
    agg: SNorm,
    terms: &[Mf],
    acts: &[Act],
    (lo, hi): (f64, f64),
    curves: &mut Vec<Curve>,
    pts: &mut Vec<f64>,
    prods: &mut Vec<Product>,
) -> Option<f64> {
    let (area, moment) = match (agg, family) {
        (SNorm::UnboundedSum, _) => {
            curves_of(family, terms, acts, curves)?;
            sum(family, curves, (lo, hi))
        }
        (SNorm::ProbabilisticSum, Family::Gaussian) if acts.len() <= MAX_ASUM => {
            curves_of(family, terms, acts, curves)?;
            probabilistic_sum(curves, (lo, hi), pts, prods)
        }
        _ => return None,
    };
    Some(moment / area)
}

/// `(∫, ∫x·)` of `Σ min(wᵢ, sᵢ·gᵢ)` over `[lo, hi]`, term by term.
fn sum(family: Family, curves: &[Curve], (lo, hi): (f64, f64)) -> (f64, f64) {
    let (mut area, mut moment) = (0.0, 0.0);
    for q in curves {
        let mut curve = |a: f64, b: f64| {
            if b > a {
                let (da, dm) = curve_area_moment(family, q, a, b);
                area += da;
                moment += dm;
            }
        };
        if !q.clipped() {
            curve(lo, hi);
            continue;
        }
        let (c0, c1) = (q.clip.0.clamp(lo, hi), q.clip.1.clamp(lo, hi));
        curve(lo, c0);
        curve(c1, hi);
        area += q.level * (c1 - c0);
        moment += q.level * 0.5 * (c1 - c0) * (c1 + c0);
    }
    (area, moment)
}

/// `(∫, ∫x·)` of `1 − Π(1 − min(wᵢ, sᵢ·gᵢ))` over `[lo, hi]` for Gaussian
/// curves, by inclusion–exclusion on each piece between clip points.
fn probabilistic_sum(
    curves: &[Curve],
    (lo, hi): (f64, f64),
    pts: &mut Vec<f64>,
    prods: &mut Vec<Product>,
) -> (f64, f64) {
    let n = curves.len();
    // Every product of the curves, by mask: a mask joins its lowest curve
    // to the product of the others.
    prods.clear();
    prods.push(Product {
        tau: 0.0,
        m: 0.0,
        ln_amp: 0.0,
        amp: 1.0,
        at: f64::NAN,
        erfc: 0.0,
        neg: false,
        edge: 0.0,
    });
    for mask in 1usize..1 << n {
        let i = mask.trailing_zeros() as usize;
        let q = &curves[i];
        let ti = 1.0 / (q.spread * q.spread);
        let rest = prods[mask & (mask - 1)];
        let tau = rest.tau + ti;
        let (m, ln_amp) = if rest.tau == 0.0 {
            (q.c, q.ln_s)
        } else {
            let d = rest.m - q.c;
            (
                (rest.tau * rest.m + ti * q.c) / tau,
                rest.ln_amp + q.ln_s - 0.5 * rest.tau * ti / tau * d * d,
            )
        };
        prods.push(Product {
            tau,
            m,
            ln_amp,
            amp: f64::NAN,
            at: f64::NAN,
            erfc: 0.0,
            neg: false,
            edge: 0.0,
        });
    }
    pts.clear();
    pts.push(lo);
    pts.push(hi);
    for q in curves.iter().filter(|q| q.clipped()) {
        for x in [q.clip.0, q.clip.1] {
            if x > lo && x < hi {
                pts.push(x);
            }
        }
    }
    pts.sort_unstable_by(f64::total_cmp);
    pts.dedup();
    let (mut area, mut moment) = (0.0, 0.0);
    for w in pts.windows(2) {
        let (a, b) = (w[0], w[1]);
        let mid = 0.5 * (a + b);
        let mut c = 1.0;
        let mut varying = 0usize;
        for (i, q) in curves.iter().enumerate() {
            if q.in_top(mid) {
                c *= 1.0 - q.level;
            } else {
                varying |= 1 << i;
            }
        }
        area += (1.0 - c) * (b - a);
        moment += (1.0 - c) * 0.5 * (b - a) * (a + b);
        if c == 0.0 {
            continue;
        }
        // Every non-empty subset of the varying curves.
        let mut sub = varying;
        while sub != 0 {
            let (da, dm) = prods[sub].area_moment(a, b);
            let sign = if sub.count_ones() % 2 == 1 { c } else { -c };
            area += sign * da;
            moment += sign * dm;
            sub = (sub - 1) & varying;
        }
    }
    (area, moment)
}

#[cfg(test)]
mod tests {
    use super::super::closed_max;
    use super::*;
    use crate::engine::membership::Vars;
    use crate::model::Activation;
    use crate::model::Membership;

    /// A small deterministic generator (xorshift64) for the random cases.
    struct Rng(u64);

    impl Rng {
        fn next(&mut self) -> f64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// The COG of the aggregate by a midpoint sum of `n` samples.
    fn midpoint_cog(f: &dyn Fn(f64) -> f64, (lo, hi): (f64, f64), n: usize) -> f64 {
        let dx = (hi - lo) / n as f64;
        let (mut a, mut m) = (0.0, 0.0);
        for i in 0..n {
            let x = lo + (i as f64 + 0.5) * dx;
            let y = f(x);
            a += y;
            m += x * y;
        }
        m / a
    }

    /// Both closed forms against a fine midpoint sum, on what the property
    /// tests do not generate: term heights below and above 1, MIN and PROD
    /// activations mixed, the same term activated twice, and a range far
    /// from the origin.
    #[test]
    fn closed_forms_match_a_fine_midpoint_sum() {
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
        let vars = Vars {
            inputs: &[],
            outputs: &[],
        };
        let (mut curves, mut pts, mut prods) = (Vec::new(), Vec::new(), Vec::new());
        let mut checked = 0;
        // Fewer cases in unoptimised builds, where the sums are slow.
        let cases = if cfg!(debug_assertions) { 16 } else { 48 };
        for case in 0..cases {
            let gaussian = case % 2 == 0;
            let offset = if case % 4 < 2 { 0.0 } else { 1000.0 };
            let range = (offset, offset + 10.0);
            let width = 0.5 + 7.5 * rng.next();
            let n = 1 + (rng.next() * 4.0) as usize;
            let terms: Vec<Mf> = (0..n)
                .map(|_| Mf {
                    shape: if gaussian {
                        Membership::Gaussian {
                            mean: offset - 1.0 + 12.0 * rng.next(),
                            sigma: 0.1 + 3.0 * rng.next(),
                        }
                    } else {
                        Membership::Cosine {
                            center: offset - 1.0 + 12.0 * rng.next(),
                            width,
                        }
                    },
                    height: 0.3 + 0.9 * rng.next(),
                    program: None,
                })
                .collect();
            let acts: Vec<Act> = (0..=n)
                .map(|i| Act {
                    term: (i % n) as u32,
                    w: 0.05 + 0.95 * rng.next(),
                    act: if rng.next() < 0.5 {
                        Activation::Min
                    } else {
                        Activation::Prod
                    },
                })
                .collect();
            let pl = vec![Vec::new(); terms.len()];
            let family = Family::of(&terms, &pl).expect("one family");
            for agg in [SNorm::Max, SNorm::ProbabilisticSum, SNorm::UnboundedSum] {
                let got = if agg == SNorm::Max {
                    let buf = closed_max::Buffers {
                        curves: &mut curves,
                        pts: &mut pts,
                        spans: &mut Vec::new(),
                        arena: &mut Vec::new(),
                        tmp: &mut Vec::new(),
                    };
                    closed_max::centroid(family, (&terms, &pl), &acts, range, buf)
                } else {
                    centroid(
                        family,
                        agg,
                        &terms,
                        &acts,
                        range,
                        &mut curves,
                        &mut pts,
                        &mut prods,
                    )
                };
                let Some(got) = got else {
                    assert!(agg == SNorm::ProbabilisticSum && !gaussian);
                    continue;
                };
                let f = |x: f64| {
                    acts.iter().fold(0.0f64, |m, a| {
                        let mu = terms[a.term as usize].eval(x, 0.0, vars);
                        let v = match a.act {
                            Activation::Min => mu.min(a.w),
                            _ => mu * a.w,
                        };
                        match agg {
                            SNorm::Max => m.max(v),
                            SNorm::ProbabilisticSum => m + v - m * v,
                            _ => m + v,
                        }
                    })
                };
                let want = midpoint_cog(&f, range, 400_000);
                if want.is_nan() {
                    assert!(got.is_nan(), "case {case} {agg:?}: want NaN, got {got}");
                    continue;
                }
                assert!(
                    (got - want).abs() <= 2e-8 * 10.0,
                    "case {case} {agg:?}: closed form {got} vs midpoint {want}"
                );
                checked += 1;
            }
        }
        assert!(checked >= 2 * cases, "only {checked} cases had an area");
    }
}

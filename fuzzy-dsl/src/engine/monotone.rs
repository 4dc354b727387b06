//! Monotone pieces of output terms, computed once when the engine is built.
//!
//! Between two consecutive points of [`monotone_points`] a term is smooth
//! and monotone (or constant). The MAX path of the curved COG
//! (`defuzz::curved_max`) relies on this: on such an interval every activated
//! term `min(w, μ)` or `w·μ` takes its extremes at the ends, so comparing the
//! values at the ends bounds every term inside, and samples are needed only
//! at these points (plus the halvings of close calls).
//!
//! The points are the term's kinks ([`Mf::kinks`]: support ends, corners,
//! peaks in closed form) and, for the shapes whose extrema have no closed
//! form here (SigmoidDifference, SigmoidProduct, a GaussianProduct whose
//! means are crossed), the extrema found numerically: 4,096 samples over the
//! range, each local extremum refined by golden-section search. A shape
//! whose value depends on the inputs (a `Function` term) has no monotone
//! pieces, and the caller falls back to sampling the whole range.

use super::membership::{Mf, Vars};
use super::quadrature::golden_arg;
use crate::model::Membership;

/// Samples over the range for the numerical extremum search.
const EXTREMUM_SAMPLES: usize = 4096;

/// A term's monotone pieces over the output range.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Monotone {
    /// Sorted points strictly inside the range between which the term is
    /// monotone.
    pub points: Vec<f64>,
    /// Whether the term jumps at one of them (a rectangle, a point list with
    /// two points at one x): its value there is one side's limit only.
    pub jumps: bool,
}

impl Monotone {
    /// The monotone pieces of `mf` over `[lo, hi]`, or `None` when they are
    /// not known for this shape.
    pub(crate) fn of(mf: &Mf, lo: f64, hi: f64) -> Option<Monotone> {
        let points = monotone_points(mf, lo, hi)?;
        let jumps = mf.knots().is_some_and(|k| {
            k.windows(2)
                .any(|p| p[0].0 == p[1].0 && p[0].1 != p[1].1 && p[0].0 > lo && p[0].0 < hi)
        });
        Some(Monotone { points, jumps })
    }
}

/// Sorted points strictly inside `(lo, hi)` between which `mf` is monotone,
/// or `None` when that is not known for this shape.
pub(crate) fn monotone_points(mf: &Mf, lo: f64, hi: f64) -> Option<Vec<f64>> {
    if !(lo.is_finite() && hi.is_finite() && lo < hi) {
        return None;
    }
    let mut pts = Vec::new();
    mf.kinks(&mut pts);
    match mf.shape {
        Membership::Function { .. }
        | Membership::Linear(_)
        | Membership::Constant(_)
        | Membership::Singletons(_) => return None,
        Membership::SigmoidDifference { .. } | Membership::SigmoidProduct { .. } => {
            numeric_extrema(mf, lo, hi, &mut pts);
        }
        Membership::GaussianProduct {
            mean_a: ma,
            sigma_a: sa,
            mean_b: mb,
            sigma_b: sb,
        } if ma > mb => {
            // Between the means both Gaussian halves apply: their product is
            // a Gaussian whose mean is the precision-weighted mean.
            let (pa, pb) = (1.0 / (sa * sa), 1.0 / (sb * sb));
            let peak = (ma * pa + mb * pb) / (pa + pb);
            if peak.is_finite() {
                pts.push(peak);
            }
        }
        _ => {}
    }
    pts.retain(|x| x.is_finite() && *x > lo && *x < hi);
    pts.sort_unstable_by(f64::total_cmp);
    pts.dedup();
    Some(pts)
}

/// Pushes the local extrema of `mf` over `[lo, hi]` found by sampling and
/// golden-section refinement.
fn numeric_extrema(mf: &Mf, lo: f64, hi: f64, out: &mut Vec<f64>) {
    let vars = Vars {
        inputs: &[],
        outputs: &[],
    };
    let f = |x: f64| mf.eval(x, 0.0, vars);
    let n = EXTREMUM_SAMPLES;
    let dx = (hi - lo) / n as f64;
    let at = |k: usize| if k == n { hi } else { lo + k as f64 * dx };
    let mut prev = f(at(0));
    let mut cur = f(at(1));
    for k in 1..n {
        let next = f(at(k + 1));
        let (a, b) = (at(k - 1), at(k + 1));
        // Rounding noise on a saturated stretch is not an extremum.
        let real = (cur - prev).abs().max((cur - next).abs()) > 1e-13;
        if real && cur > prev && cur >= next {
            out.push(golden_arg(&mut |x| f(x), a, b));
        } else if real && cur < prev && cur <= next {
            out.push(golden_arg(&mut |x| -f(x), a, b));
        }
        prev = cur;
        cur = next;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mf(shape: Membership) -> Mf {
        Mf::new(&shape, 1.0, None)
    }

    /// Checks that `mf` is monotone between consecutive points on a fine grid.
    fn assert_monotone(m: &Mf, lo: f64, hi: f64) {
        let pts = monotone_points(m, lo, hi).expect("monotone pieces");
        let vars = Vars {
            inputs: &[],
            outputs: &[],
        };
        let mut edges = vec![lo];
        edges.extend(&pts);
        edges.push(hi);
        for w in edges.windows(2) {
            let n = 200;
            let ys: Vec<f64> = (0..=n)
                .map(|k| m.eval(w[0] + (w[1] - w[0]) * k as f64 / n as f64, 0.0, vars))
                .collect();
            let up = ys.windows(2).all(|p| p[1] >= p[0] - 1e-12);
            let down = ys.windows(2).all(|p| p[1] <= p[0] + 1e-12);
            assert!(up || down, "{m:?} not monotone on {w:?}");
        }
    }

    #[test]
    fn sigmoid_difference_and_product_split_at_their_extrema() {
        let d = mf(Membership::SigmoidDifference {
            left: 4.75,
            rising: 10.0,
            falling: 30.0,
            right: 5.25,
        });
        assert_monotone(&d, 0.0, 6.5);
        let p = mf(Membership::SigmoidProduct {
            left: 5.25,
            rising: 20.0,
            falling: -10.0,
            right: 5.75,
        });
        assert_monotone(&p, 0.0, 6.5);
        // Without the numerical extremum the product is not monotone on
        // either side of its only kink-free range.
        assert!(!monotone_points(&p, 0.0, 6.5).unwrap().is_empty());
    }

    #[test]
    fn crossed_gaussian_product_peaks_between_its_means() {
        let g = mf(Membership::GaussianProduct {
            mean_a: 3.5,
            sigma_a: 0.1,
            mean_b: 3.3,
            sigma_b: 0.3,
        });
        assert_monotone(&g, 0.0, 6.5);
        let pts = monotone_points(&g, 0.0, 6.5).unwrap();
        let peak = (3.5 / 0.01 + 3.3 / 0.09) / (1.0 / 0.01 + 1.0 / 0.09);
        assert!(pts.iter().any(|&x| (x - peak).abs() < 1e-12), "{pts:?}");
    }

    #[test]
    fn unimodal_shapes_split_at_their_peaks() {
        for s in [
            Membership::Gaussian {
                mean: 3.0,
                sigma: 0.2,
            },
            Membership::Bell {
                center: 4.0,
                width: 0.25,
                slope: 3.0,
            },
            Membership::Cosine {
                center: 3.25,
                width: 0.65,
            },
            Membership::Spike {
                center: 3.64,
                width: 1.04,
            },
            Membership::PiShape {
                a: 4.0,
                b: 4.5,
                c: 4.5,
                d: 5.0,
            },
            Membership::Concave {
                inflection: 5.65,
                end: 6.25,
            },
        ] {
            assert_monotone(&mf(s), 0.0, 6.5);
        }
    }
}

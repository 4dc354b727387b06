//! Integral methods over an output whose terms are all singletons: the
//! aggregate is a discrete fuzzy set (ACCU over ACT(μᵢ, w) at each position).

use crate::engine::act::act_tnorm;
use crate::engine::norms::{snorm, tnorm};
use crate::engine::pl;
use crate::engine::tables::{IntegralKind, OutVar, ScratchCaps};

/// The aggregate's degree at each singleton position.
#[derive(Debug, Clone)]
pub(crate) struct Scratch {
    disc: Vec<f64>,
}

impl Scratch {
    pub(crate) fn new(caps: &ScratchCaps) -> Scratch {
        Scratch {
            disc: Vec::with_capacity(caps.brk),
        }
    }
}

/// Integral method `kind` over the discrete aggregate of `o`'s activations.
pub(crate) fn defuzzify(o: &OutVar, kind: IntegralKind, s: &mut Scratch) -> f64 {
    let Some(single) = &o.singles else {
        return f64::NAN;
    };
    let n = single.xs.len();
    s.disc.clear();
    s.disc.resize(n, 0.0);
    for a in &o.acts {
        for &(i, mu) in &single.map[a.term as usize] {
            s.disc[i] = snorm(o.agg, s.disc[i], tnorm(act_tnorm(a.act), mu, a.w));
        }
    }
    let xs = &single.xs;
    let m = &s.disc;
    match kind {
        IntegralKind::Cog => {
            let (mut sw, mut sxw) = (0.0, 0.0);
            for i in 0..n {
                sw += m[i];
                sxw += xs[i] * m[i];
            }
            sxw / sw
        }
        IntegralKind::Coa => {
            let total: f64 = m.iter().sum();
            if total.is_nan() || total <= 0.0 {
                return f64::NAN;
            }
            let half = 0.5 * total;
            let mut acc = 0.0;
            let mut left = xs[n - 1];
            for i in 0..n {
                acc += m[i];
                if acc >= half {
                    left = xs[i];
                    break;
                }
            }
            let mut acc = 0.0;
            let mut right = xs[0];
            for i in (0..n).rev() {
                acc += m[i];
                if acc >= half {
                    right = xs[i];
                    break;
                }
            }
            0.5 * (left + right)
        }
        IntegralKind::Lm | IntegralKind::Rm | IntegralKind::Mm => {
            let h = m.iter().fold(f64::NEG_INFINITY, |a, &b| a.max(b));
            let thr = h - pl::PL_PLATEAU_REL_TOL * h.abs();
            let first = (0..n).find(|&i| m[i] >= thr).unwrap_or(0);
            let last = (0..n).rev().find(|&i| m[i] >= thr).unwrap_or(n - 1);
            match kind {
                IntegralKind::Lm => xs[first],
                IntegralKind::Rm => xs[last],
                _ => {
                    let mut end = first;
                    while end + 1 < n && m[end + 1] >= thr {
                        end += 1;
                    }
                    let (mut sum, mut cnt) = (0.0, 0.0);
                    for x in &xs[first..=end] {
                        sum += x;
                        cnt += 1.0;
                    }
                    sum / cnt
                }
            }
        }
    }
}

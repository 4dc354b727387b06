//! fuzzylite 6's integral defuzzifiers, loop for loop.
//!
//! With `EngineOptions::resolution = Some(n)` the aggregate is sampled at the
//! midpoints `x = min + (i + 0.5)·dx`, `dx = (max − min)/n`, `i = 0 … n−1`,
//! exactly as `Centroid`, `Bisector`, `SmallestOfMaximum`, `LargestOfMaximum`
//! and `MeanOfMaximum` do in fuzzylite 6, including their `1e-6` tolerant
//! comparisons. The aggregate at `x` folds, in firing order and from 0,
//! `ACCU(μ, ACT(term(x), degree))` with fuzzylite's membership formulas.
//! With the same inputs this reproduces fuzzylite's numbers bit for bit.

use crate::engine::act::act_tnorm;
use crate::engine::membership::Vars;
use crate::engine::norms::{is_eq, is_ge, is_gt, is_le, is_lt, snorm, tnorm, MACHEPS};
use crate::engine::tables::{IntegralKind, OutVar};

fn aggregate(o: &OutVar, vars: Vars<'_>, x: f64) -> f64 {
    if x.is_nan() {
        return f64::NAN;
    }
    let mut mu = 0.0;
    for a in &o.acts {
        let v = tnorm(
            act_tnorm(a.act),
            o.terms[a.term as usize].eval(x, MACHEPS, vars),
            a.w,
        );
        mu = snorm(o.agg, mu, v);
    }
    mu
}

/// fuzzylite's sampled integral defuzzifier `kind` at resolution `n`.
pub(crate) fn integral(o: &OutVar, vars: Vars<'_>, kind: IntegralKind, n: usize) -> f64 {
    let (min, max) = (o.lo, o.hi);
    if !(min + max).is_finite() {
        return f64::NAN;
    }
    let res = n as i32;
    let dx = (max - min) / res as f64;
    match kind {
        IntegralKind::Cog => {
            let mut area = 0.0;
            let mut xc = 0.0;
            for i in 0..res {
                let x = min + (i as f64 + 0.5) * dx;
                let y = aggregate(o, vars, x);
                xc += y * x;
                area += y;
            }
            xc / area
        }
        IntegralKind::Coa => {
            let mut counter = res;
            let (mut left, mut right) = (0i32, 0i32);
            let (mut left_area, mut right_area) = (0.0, 0.0);
            let (mut x_left, mut x_right) = (min, max);
            while counter > 0 {
                counter -= 1;
                if is_le(left_area, right_area) {
                    x_left = min + (left as f64 + 0.5) * dx;
                    left_area += aggregate(o, vars, x_left);
                    left += 1;
                } else {
                    x_right = max - (right as f64 + 0.5) * dx;
                    right_area += aggregate(o, vars, x_right);
                    right += 1;
                }
            }
            (left_area * x_right + right_area * x_left) / (left_area + right_area)
        }
        IntegralKind::Lm => {
            let mut ymax = -1.0;
            let mut xs = min;
            for i in 0..res {
                let x = min + (i as f64 + 0.5) * dx;
                let y = aggregate(o, vars, x);
                if is_gt(y, ymax) {
                    xs = x;
                    ymax = y;
                }
            }
            xs
        }
        IntegralKind::Rm => {
            let mut ymax = -1.0;
            let mut xl = max;
            for i in 0..res {
                let x = min + (i as f64 + 0.5) * dx;
                let y = aggregate(o, vars, x);
                if is_ge(y, ymax) {
                    ymax = y;
                    xl = x;
                }
            }
            xl
        }
        IntegralKind::Mm => {
            let mut ymax = -1.0;
            let (mut xs, mut xl) = (min, max);
            let mut same = false;
            for i in 0..res {
                let x = min + (i as f64 + 0.5) * dx;
                let y = aggregate(o, vars, x);
                if is_gt(y, ymax) {
                    ymax = y;
                    xs = x;
                    xl = x;
                    same = true;
                } else if same && is_eq(y, ymax) {
                    xl = x;
                } else if is_lt(y, ymax) {
                    same = false;
                }
            }
            0.5 * (xl + xs)
        }
    }
}

//! Sugeno and Tsukamoto: fuzzylite 6's `WeightedAverage` and `WeightedSum`.
//!
//! Every fired conclusion contributes its degree `w` and a value `z`, in
//! firing order, without aggregation or activation (as in fuzzylite):
//!
//! * Constant, Linear and Function terms: `z` is the term's value (Linear:
//!   Σ cᵢ·inputᵢ + c₀; Function: the expression at `x = w`);
//! * monotonic terms (Ramp, Sigmoid, SShape, ZShape, Concave): `z` is the
//!   inverse membership at `w` (Tsukamoto), as fuzzylite's `Term::tsukamoto`;
//! * IEC singletons: `z` is the position; a jFuzzyLogic `SINGLETONS` list
//!   contributes each position with weight ACT(μᵢ, w);
//! * any other term: `z = μ(w)`, which is what fuzzylite computes.
//!
//! WeightedAverage returns Σ w·z / Σ w; WeightedSum returns Σ w·z.

use crate::engine::act::act_tnorm;
use crate::engine::membership::Vars;
use crate::engine::norms::tnorm;
use crate::engine::tables::OutVar;

pub(crate) fn weighted(o: &OutVar, vars: Vars<'_>, sum_only: bool) -> f64 {
    let mut sum = 0.0;
    let mut weights = 0.0;
    for a in &o.acts {
        let t = &o.terms[a.term as usize];
        let w = a.w;
        if let Some(pts) = t.singletons() {
            for &(x, mu) in pts {
                let wi = tnorm(act_tnorm(a.act), mu * t.height, w);
                sum += wi * x;
                weights += wi;
            }
        } else {
            let z = t.tsukamoto(w, o.lo, o.hi, vars);
            sum += w * z;
            weights += w;
        }
    }
    if sum_only {
        sum
    } else {
        sum / weights
    }
}

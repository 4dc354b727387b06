//! Rule firing: every rule of a block against the fuzzification table,
//! recording the fired conclusions on their outputs.

use super::act::Act;
use super::function;
use super::norms::{hedge, is_gt, snorm, tnorm};
use super::tables::{AOp, CBlock, OutVar};
use crate::model::Hedge;

fn apply_hedges(hs: &[Hedge], mut x: f64) -> f64 {
    for &h in hs.iter().rev() {
        x = hedge(h, x);
    }
    x
}

/// Evaluates every rule of a block and records the fired conclusions.
///
/// `nonzero` has bit i set when fuzzification slot i (< 64) is not zero; an
/// AND chain with a zero proposition is skipped without evaluating it (its
/// degree would be 0, or NaN for PROD with a NaN input: neither fires).
pub(crate) fn fire_block(b: &CBlock, fz: &[f64], nonzero: u64, outs: &mut [OutVar]) {
    let mut stack = [0.0f64; function::MAX_DEPTH];
    let prop = |op: &AOp| -> f64 {
        match *op {
            AOp::Const(v) => v,
            AOp::In { slot, h0, h1 } => {
                let mu = fz[slot as usize];
                if h0 == h1 {
                    mu
                } else {
                    apply_hedges(&b.hedges[h0 as usize..h1 as usize], mu)
                }
            }
            _ => unreachable!("not a proposition"),
        }
    };
    for r in &b.rules {
        if r.zero_mask & nonzero != r.zero_mask {
            continue;
        }
        let ops = &b.ops[r.ops.0 as usize..r.ops.1 as usize];
        let antecedent = if r.and_chain {
            // Left fold of AND; stop at the first zero.
            let mut acc = prop(&ops[0]);
            let mut k = 1;
            while k < ops.len() && acc != 0.0 {
                acc = tnorm(b.and, acc, prop(&ops[k]));
                k += 2;
            }
            acc
        } else {
            let mut sp = 0usize;
            for op in ops {
                match *op {
                    AOp::Const(_) | AOp::In { .. } => {
                        stack[sp] = prop(op);
                        sp += 1;
                    }
                    AOp::Out { var, term, h0, h1 } => {
                        let mu = outs[var as usize].deg[term as usize];
                        stack[sp] = apply_hedges(&b.hedges[h0 as usize..h1 as usize], mu);
                        sp += 1;
                    }
                    AOp::Not => stack[sp - 1] = 1.0 - stack[sp - 1],
                    AOp::And => {
                        sp -= 1;
                        stack[sp - 1] = tnorm(b.and, stack[sp - 1], stack[sp]);
                    }
                    AOp::Or => {
                        sp -= 1;
                        stack[sp - 1] = snorm(b.or, stack[sp - 1], stack[sp]);
                    }
                }
            }
            if sp > 0 {
                stack[sp - 1]
            } else {
                f64::NAN
            }
        };
        let mut degree = r.weight * antecedent;
        if !is_gt(degree, 0.0) {
            continue;
        }
        for c in &b.concl[r.concl.0 as usize..r.concl.1 as usize] {
            let o = &mut outs[c.out as usize];
            if !o.enabled {
                continue;
            }
            if c.h1 > c.h0 {
                degree = apply_hedges(&b.hedges[c.h0 as usize..c.h1 as usize], degree);
            }
            if c.weight <= 0.0 {
                continue;
            }
            let w = degree * c.weight;
            let t = c.term as usize;
            o.acts.push(Act {
                term: c.term,
                w,
                act: b.act,
            });
            o.deg[t] = match o.accu {
                Some(s) => snorm(s, o.deg[t], w),
                None => o.deg[t] + w,
            };
        }
    }
}

//! Lowering rule blocks: antecedents to postfix programs over the
//! fuzzification table, conclusions to (output, term, hedges, weight).

use super::names::{Names, VarRef};
use super::outputs::Firing;
use crate::engine::error::EngineError;
use crate::engine::function::MAX_DEPTH;
use crate::engine::norms::hedge;
use crate::engine::tables::{AOp, CBlock, CConcl, CRule, InputVar, OutVar};
use crate::model::{Activation, Antecedent, FunctionBlock, Hedge, Rule, SNorm, TNorm};

/// Per defuzzified variable: its conclusions and the first concluding
/// block's ACCU; an error for a conclusion on an input or an unknown name.
pub(crate) fn firing(fb: &FunctionBlock, names: &Names<'_>) -> Result<Vec<Firing>, EngineError> {
    let mut firing: Vec<Firing> = (0..names.outs.len())
        .map(|_| Firing {
            conclusions: 0,
            block_accu: None,
        })
        .collect();
    for rb in &fb.rule_blocks {
        for r in &rb.rules {
            for c in &r.conclusions {
                match names.lookup(&c.var) {
                    Some(VarRef::Out(k)) => {
                        firing[k].conclusions += 1;
                        if firing[k].block_accu.is_none() {
                            firing[k].block_accu = rb.accu;
                        }
                    }
                    Some(VarRef::In(_)) => {
                        return Err(EngineError::Unsupported(format!(
                            "a conclusion assigns the input variable `{}`",
                            c.var
                        )))
                    }
                    None => {
                        return Err(EngineError::UnknownVariable {
                            name: c.var.clone(),
                        })
                    }
                }
            }
        }
    }
    Ok(firing)
}

/// The compiled variables that propositions refer to.
pub(crate) struct Lowered<'a> {
    pub names: &'a Names<'a>,
    pub inputs: &'a [InputVar],
    pub outs: &'a [OutVar],
}

/// Lowers every rule block.
pub(crate) fn lower_blocks(
    fb: &FunctionBlock,
    vars: &Lowered<'_>,
) -> Result<Vec<CBlock>, EngineError> {
    let mut blocks = Vec::with_capacity(fb.rule_blocks.len());
    for rb in &fb.rule_blocks {
        let mut b = CBlock {
            enabled: rb.enabled,
            and: rb.and.unwrap_or(TNorm::Min),
            or: rb.or.unwrap_or(SNorm::Max),
            act: rb.act.unwrap_or(Activation::Min),
            ops: Vec::new(),
            rules: Vec::with_capacity(rb.rules.len()),
            concl: Vec::new(),
            hedges: Vec::new(),
        };
        for r in &rb.rules {
            let rule = lower_rule(r, vars, &mut b)?;
            b.rules.push(rule);
        }
        blocks.push(b);
    }
    Ok(blocks)
}

fn lower_rule(r: &Rule, vars: &Lowered<'_>, b: &mut CBlock) -> Result<CRule, EngineError> {
    let o0 = b.ops.len() as u32;
    lower_antecedent(&r.antecedent, vars, b)?;
    let o1 = b.ops.len() as u32;
    check_depth(&b.ops[o0 as usize..o1 as usize])?;
    let c0 = b.concl.len() as u32;
    for c in &r.conclusions {
        let Some(VarRef::Out(k)) = vars.names.lookup(&c.var) else {
            unreachable!("checked while counting conclusions")
        };
        let term = vars.names.outs[k]
            .terms
            .iter()
            .position(|t| t.name == c.term)
            .ok_or_else(|| EngineError::UnknownTerm {
                var: c.var.clone(),
                term: c.term.clone(),
            })?;
        let h0 = b.hedges.len() as u32;
        b.hedges.extend_from_slice(&c.hedges);
        let h1 = b.hedges.len() as u32;
        b.concl.push(CConcl {
            out: k as u32,
            term: term as u32,
            h0,
            h1,
            weight: c.weight.unwrap_or(1.0),
        });
    }
    let c1 = b.concl.len() as u32;
    let (and_chain, zero_mask) = and_chain(&b.ops[o0 as usize..o1 as usize], &b.hedges);
    Ok(CRule {
        ops: (o0, o1),
        and_chain,
        zero_mask,
        weight: r.weight.unwrap_or(1.0),
        concl: (c0, c1),
    })
}

/// Whether `ops` is a left fold of AND over propositions, and then the
/// slots whose zero membership makes the rule's degree zero.
fn and_chain(ops: &[AOp], hedges: &[Hedge]) -> (bool, u64) {
    let is_prop = |op: &AOp| matches!(op, AOp::In { .. } | AOp::Const(_));
    let and_chain = !ops.is_empty()
        && is_prop(&ops[0])
        && ops.len() % 2 == 1
        && ops[1..]
            .chunks(2)
            .all(|c| is_prop(&c[0]) && c[1] == AOp::And);
    let mut zero_mask = 0u64;
    if and_chain {
        for op in ops {
            if let AOp::In { slot, h0, h1 } = *op {
                let hs = &hedges[h0 as usize..h1 as usize];
                let at_zero = hs.iter().rev().fold(0.0, |x, &h| hedge(h, x));
                if slot < 64 && at_zero == 0.0 {
                    zero_mask |= 1u64 << slot;
                }
            }
        }
    }
    (and_chain, zero_mask)
}

fn check_depth(ops: &[AOp]) -> Result<(), EngineError> {
    let mut d = 0usize;
    for op in ops {
        match op {
            AOp::Const(_) | AOp::In { .. } | AOp::Out { .. } => {
                d += 1;
                if d > MAX_DEPTH {
                    return Err(EngineError::Unsupported(format!(
                        "a rule antecedent nests deeper than {MAX_DEPTH} levels"
                    )));
                }
            }
            AOp::Not => {}
            AOp::And | AOp::Or => d -= 1,
        }
    }
    Ok(())
}

fn lower_antecedent(a: &Antecedent, vars: &Lowered<'_>, b: &mut CBlock) -> Result<(), EngineError> {
    match a {
        Antecedent::Is(p) => {
            let var = vars
                .names
                .lookup(&p.var)
                .ok_or_else(|| EngineError::UnknownVariable {
                    name: p.var.clone(),
                })?;
            let enabled = match var {
                VarRef::In(i) => vars.inputs[i].enabled,
                VarRef::Out(k) => vars.outs[k].enabled,
            };
            // fuzzylite: `x is [hedges] any` names no term; its degree is 1 with
            // the other hedges (and `IS NOT`) applied right to left, and 0 on a
            // disabled variable.
            if p.hedges.last() == Some(&Hedge::Any) {
                let rest = &p.hedges[..p.hedges.len() - 1];
                let mut degree = rest.iter().rev().fold(1.0, |d, &h| hedge(h, d));
                if p.negated {
                    degree = 1.0 - degree;
                }
                b.ops.push(AOp::Const(if enabled { degree } else { 0.0 }));
                return Ok(());
            }
            let term = vars
                .names
                .var(var)
                .terms
                .iter()
                .position(|t| t.name == p.term)
                .ok_or_else(|| EngineError::UnknownTerm {
                    var: p.var.clone(),
                    term: p.term.clone(),
                })?;
            let h0 = b.hedges.len() as u32;
            // `IS NOT` is the outermost hedge; hedges apply right to left.
            if p.negated {
                b.hedges.push(Hedge::Not);
            }
            b.hedges.extend_from_slice(&p.hedges);
            let h1 = b.hedges.len() as u32;
            b.ops.push(if !enabled {
                // fuzzylite: a proposition on a disabled variable is 0.
                AOp::Const(0.0)
            } else {
                match var {
                    VarRef::In(i) => AOp::In {
                        slot: (input_offset(vars.inputs, i) + term) as u32,
                        h0,
                        h1,
                    },
                    VarRef::Out(k) => AOp::Out {
                        var: k as u32,
                        term: term as u32,
                        h0,
                        h1,
                    },
                }
            });
        }
        Antecedent::Not(inner) => {
            lower_antecedent(inner, vars, b)?;
            b.ops.push(AOp::Not);
        }
        Antecedent::And(l, r) => {
            lower_antecedent(l, vars, b)?;
            lower_antecedent(r, vars, b)?;
            b.ops.push(AOp::And);
        }
        Antecedent::Or(l, r) => {
            lower_antecedent(l, vars, b)?;
            lower_antecedent(r, vars, b)?;
            b.ops.push(AOp::Or);
        }
    }
    Ok(())
}

/// Where input `i`'s terms start in the fuzzification table.
pub(crate) fn input_offset(inputs: &[InputVar], i: usize) -> usize {
    inputs[..i].iter().map(|v| v.terms.len()).sum()
}

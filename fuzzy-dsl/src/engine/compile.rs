//! Lowering a validated [`FunctionBlock`] into flat tables.
//!
//! Names are resolved once here; evaluation works on indices only.

use super::function::{Program, Slot, MAX_DEPTH};
use super::membership::{restrict, Mf, Shape};
use super::pl::{snorm_keeps_pl, Pt};
use super::quadrature::gauss_legendre;
use super::sweep::Grid;
use super::EngineError;
use crate::model::{
    Activation, Antecedent, DefuzzMethod, FunctionBlock, Hedge, Membership, SNorm, TNorm, VarKind,
    Variable,
};

/// An input variable.
#[derive(Debug, Clone)]
pub(crate) struct InputVar {
    pub enabled: bool,
    /// `LOCK : RANGE` on an input clamps the value (fuzzylite `Variable::setValue`).
    pub lock: Option<(f64, f64)>,
    pub terms: Vec<Mf>,
}

/// Integral defuzzifiers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum IntegralKind {
    Cog,
    Coa,
    Lm,
    Rm,
    Mm,
}

/// How an output is defuzzified.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Method {
    Integral(IntegralKind),
    /// fuzzylite WeightedAverage (`sum = false`) or WeightedSum (`sum = true`).
    Weighted {
        sum: bool,
    },
}

/// One conclusion that fired: term, degree and activation operator.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Act {
    pub term: u32,
    pub w: f64,
    pub act: Activation,
}

/// The singleton positions of an output whose terms are all singletons.
#[derive(Debug, Clone)]
pub(crate) struct Singles {
    /// Sorted distinct positions.
    pub xs: Vec<f64>,
    /// Per term: `(index into xs, μ·height)`.
    pub map: Vec<Vec<(usize, f64)>>,
}

/// A defuzzified variable (an output, or a local with a DEFUZZIFY block).
#[derive(Debug, Clone)]
pub(crate) struct OutVar {
    pub enabled: bool,
    pub lock_range: bool,
    pub lock_previous: bool,
    pub default: f64,
    pub lo: f64,
    pub hi: f64,
    pub method: Method,
    /// ACCU as written (fuzzylite sums degrees for chaining when there is none).
    pub accu: Option<SNorm>,
    /// The S-norm the integral defuzzifiers aggregate with (ACCU, default MAX).
    pub agg: SNorm,
    pub terms: Vec<Mf>,
    /// Per term: its knots restricted to `[lo, hi]`, empty when not PL.
    pub pl: Vec<Vec<Pt>>,
    /// Every term is PL and static.
    pub all_pl: bool,
    /// Some when every term is a singleton.
    pub singles: Option<Singles>,
    /// Knot-union tables for the MAX sweep (when every term is PL).
    pub grid: Option<Grid>,
    /// Per term: the points between which it is monotone
    /// ([`super::monotone`]); `None` when some term has none (or the range
    /// is not finite), and for all-PL outputs, which never need them.
    pub mono: Option<Vec<super::monotone::Monotone>>,
    /// Some when every curved term is a Gaussian, or a Cosine of one width,
    /// and the others are PL: then the MAX centroid has a closed form
    /// ([`super::closed_max`]); without PL terms so have SUM and, for
    /// Gaussians, ASUM ([`super::closed_sum`]).
    pub closed: Option<super::closed_max::Family>,
    /// Fired conclusions of the current evaluation (capacity reserved).
    pub acts: Vec<Act>,
    /// Per term: aggregated activation degree, read by chained antecedents.
    pub deg: Vec<f64>,
}

/// Postfix antecedent operations.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum AOp {
    Const(f64),
    /// An input proposition: `slot` indexes the per-evaluation fuzzification
    /// table (input term offset + term), hedges `h0..h1`.
    In {
        slot: u32,
        h0: u32,
        h1: u32,
    },
    Out {
        var: u32,
        term: u32,
        h0: u32,
        h1: u32,
    },
    Not,
    And,
    Or,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct CRule {
    pub ops: (u32, u32),
    /// The antecedent is `p1 p2 AND p3 AND …` (a left fold of AND over input
    /// propositions), so evaluation may stop at the first zero: 0 is the
    /// annihilator of every T-norm.
    pub and_chain: bool,
    /// For AND chains: the fuzzification-table slots (bit i = slot i, slots
    /// below 64 only) whose propositions map a zero membership to a zero
    /// degree; if any of them is zero the rule cannot fire. 0 when unused.
    pub zero_mask: u64,
    pub weight: f64,
    pub concl: (u32, u32),
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct CConcl {
    pub out: u32,
    pub term: u32,
    pub h0: u32,
    pub h1: u32,
    pub weight: f64,
}

#[derive(Debug, Clone)]
pub(crate) struct CBlock {
    pub enabled: bool,
    pub and: TNorm,
    pub or: SNorm,
    pub act: Activation,
    pub ops: Vec<AOp>,
    pub rules: Vec<CRule>,
    pub concl: Vec<CConcl>,
    pub hedges: Vec<Hedge>,
}

/// Everything compile produces.
#[derive(Debug, Clone)]
pub(crate) struct Compiled {
    pub input_names: Vec<String>,
    pub output_names: Vec<String>,
    pub inputs: Vec<InputVar>,
    /// Outputs first (in declaration order), then locals.
    pub outs: Vec<OutVar>,
    pub blocks: Vec<CBlock>,
    /// Gauss–Legendre rules by node count (index 0 unused).
    pub gl: Vec<Vec<(f64, f64)>>,
    /// Capacity hints for the scratch buffers.
    pub cap_pl: usize,
    pub cap_brk: usize,
    pub cap_terms: usize,
}

#[derive(Clone, Copy)]
enum VarRef {
    In(usize),
    Out(usize),
}

pub(crate) fn compile(fb: &FunctionBlock) -> Result<Compiled, EngineError> {
    let inputs_m: Vec<&Variable> = fb.inputs().collect();
    let mut outs_m: Vec<&Variable> = fb.outputs().collect();
    let n_public = outs_m.len();
    for v in fb.variables.iter().filter(|v| v.kind == VarKind::Local) {
        if v.defuzzify.is_none() {
            return Err(EngineError::Unsupported(format!(
                "local variable `{}` has no DEFUZZIFY block, so no rule can give it a value",
                v.name
            )));
        }
        outs_m.push(v);
    }
    let lookup = |name: &str| -> Option<VarRef> {
        if let Some(i) = inputs_m.iter().position(|v| v.name == name) {
            return Some(VarRef::In(i));
        }
        outs_m.iter().position(|v| v.name == name).map(VarRef::Out)
    };
    let resolve_fn = |name: &str| -> Option<Slot> {
        if name == "x" {
            return Some(Slot::Arg);
        }
        match lookup(name) {
            Some(VarRef::In(i)) => Some(Slot::Input(i)),
            Some(VarRef::Out(k)) => Some(Slot::Output(k)),
            None => None,
        }
    };

    let mut inputs = Vec::with_capacity(inputs_m.len());
    for v in &inputs_m {
        let terms = v
            .terms
            .iter()
            .map(|t| lower_term(&v.name, &t.name, &t.mf, t.height, &resolve_fn))
            .collect::<Result<Vec<_>, _>>()?;
        let lock = match (v.lock_range, v.range) {
            (true, Some(r)) => Some(r),
            _ => None,
        };
        inputs.push(InputVar {
            enabled: v.enabled,
            lock,
            terms,
        });
    }

    // Conclusions per output, to size the activation buffers.
    let mut concl_count = vec![0usize; outs_m.len()];
    let mut block_accu: Vec<Option<SNorm>> = vec![None; outs_m.len()];
    for rb in &fb.rule_blocks {
        for r in &rb.rules {
            for c in &r.conclusions {
                match lookup(&c.var) {
                    Some(VarRef::Out(k)) => {
                        concl_count[k] += 1;
                        if block_accu[k].is_none() {
                            block_accu[k] = rb.accu;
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

    let mut outs = Vec::with_capacity(outs_m.len());
    let mut cap_pl = 16usize;
    let mut cap_brk = 16usize;
    let mut cap_terms = 1usize;
    let mut max_acts = 1usize;
    for (k, v) in outs_m.iter().enumerate() {
        let d = v.defuzzify.as_ref().ok_or_else(|| {
            EngineError::Unsupported(format!("output `{}` has no DEFUZZIFY block", v.name))
        })?;
        let terms = v
            .terms
            .iter()
            .map(|t| lower_term(&v.name, &t.name, &t.mf, t.height, &resolve_fn))
            .collect::<Result<Vec<_>, _>>()?;
        let all_single = !terms.is_empty() && terms.iter().all(Mf::is_singleton);
        let all_weighted =
            !terms.is_empty() && terms.iter().all(|t| t.is_singleton() || t.is_sugeno());
        let method = match d.method {
            Some(DefuzzMethod::Cog) => Method::Integral(IntegralKind::Cog),
            Some(DefuzzMethod::Coa) => Method::Integral(IntegralKind::Coa),
            Some(DefuzzMethod::Lm) => Method::Integral(IntegralKind::Lm),
            Some(DefuzzMethod::Rm) => Method::Integral(IntegralKind::Rm),
            Some(DefuzzMethod::Mm) => Method::Integral(IntegralKind::Mm),
            Some(DefuzzMethod::Cogs) | Some(DefuzzMethod::WeightedAverage) => {
                Method::Weighted { sum: false }
            }
            Some(DefuzzMethod::WeightedSum) => Method::Weighted { sum: true },
            None if all_weighted => Method::Weighted { sum: false },
            None => Method::Integral(IntegralKind::Cog),
        };
        let (lo, hi) = match v.range {
            Some((a, b)) => (a.min(b), a.max(b)),
            None => match method {
                Method::Integral(_) => term_span(&terms).ok_or_else(|| {
                    EngineError::Unsupported(format!(
                        "output `{}` has no RANGE and its terms do not bound one",
                        v.name
                    ))
                })?,
                Method::Weighted { .. } => (f64::NEG_INFINITY, f64::INFINITY),
            },
        };
        if matches!(method, Method::Integral(_))
            && lo.is_finite()
            && hi.is_finite()
            && lo >= hi
            && !all_single
        {
            return Err(EngineError::Unsupported(format!(
                "output `{}` has an empty RANGE ({lo} .. {hi})",
                v.name
            )));
        }
        let accu = d.accu.or(block_accu[k]);
        let agg = accu.unwrap_or(SNorm::Max);
        let finite = lo.is_finite() && hi.is_finite() && lo < hi;
        let mut pl = Vec::with_capacity(terms.len());
        let mut all_pl = finite;
        for t in &terms {
            match (finite && t.is_static(), t.knots()) {
                (true, Some(kn)) => pl.push(restrict(&kn, lo, hi)),
                _ => {
                    all_pl = false;
                    pl.push(Vec::new());
                }
            }
        }
        let singles = all_single.then(|| singles_of(&terms));
        if let Some(sg) = &singles {
            cap_brk = cap_brk.max(sg.xs.len() + 4);
        }
        let grid = if all_pl { Grid::build(&pl) } else { None };
        let mono = if all_pl {
            None
        } else {
            terms
                .iter()
                .map(|t| super::monotone::Monotone::of(t, lo, hi))
                .collect::<Option<Vec<_>>>()
        };
        let closed = if finite && !all_pl {
            super::closed_max::Family::of(&terms, &pl)
        } else {
            None
        };
        let mono_points = mono
            .as_ref()
            .map_or(0, |m| m.iter().map(|t| t.points.len()).max().unwrap_or(0));
        if let Some(g) = &grid {
            cap_pl = cap_pl.max(g.cap);
        }
        // Scratch sizing: V = points of all activated terms, n = activations.
        let n_acts = concl_count[k].max(1);
        max_acts = max_acts.max(n_acts);
        let longest = pl.iter().map(Vec::len).max().unwrap_or(2);
        let v_pts = n_acts.min(2 * terms.len().max(1)).max(1) * (2 * longest + 2);
        let v_all = n_acts * (2 * longest + 2);
        let bound = if agg == SNorm::Max {
            v_pts * (2 * terms.len() + 1)
        } else if snorm_keeps_pl(agg) {
            if matches!(agg, SNorm::DrasticSum | SNorm::NilpotentMaximum) {
                4 * v_all * 4
            } else {
                2 * v_all
            }
        } else {
            v_all
        };
        cap_pl = cap_pl.max((bound + 16).min(1 << 20));
        let kinks_per_term = 8usize;
        cap_brk = cap_brk.max(v_all + n_acts * kinks_per_term.max(mono_points + 2) + 4);
        cap_terms = cap_terms.max(terms.len());
        let deg = vec![0.0; terms.len()];
        outs.push(OutVar {
            enabled: v.enabled,
            lock_range: v.lock_range,
            lock_previous: d.default.keep_previous || v.lock_previous,
            default: d.default.value,
            lo,
            hi,
            method,
            accu,
            agg,
            terms,
            pl,
            all_pl,
            singles,
            grid,
            mono,
            closed,
            acts: Vec::with_capacity(n_acts),
            deg,
        });
    }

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
            let o0 = b.ops.len() as u32;
            lower_antecedent(
                &r.antecedent,
                &lookup,
                &inputs_m,
                &outs_m,
                &inputs,
                &outs,
                &mut b,
            )?;
            let o1 = b.ops.len() as u32;
            check_depth(&b.ops[o0 as usize..o1 as usize])?;
            let c0 = b.concl.len() as u32;
            for c in &r.conclusions {
                let k = match lookup(&c.var) {
                    Some(VarRef::Out(k)) => k,
                    _ => unreachable!("checked while counting conclusions"),
                };
                let term = outs_m[k]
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
            let ops = &b.ops[o0 as usize..o1 as usize];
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
                        let hs = &b.hedges[h0 as usize..h1 as usize];
                        let at_zero = hs.iter().rev().fold(0.0, |x, &h| super::norms::hedge(h, x));
                        if slot < 64 && at_zero == 0.0 {
                            zero_mask |= 1u64 << slot;
                        }
                    }
                }
            }
            b.rules.push(CRule {
                ops: (o0, o1),
                and_chain,
                zero_mask,
                weight: r.weight.unwrap_or(1.0),
                concl: (c0, c1),
            });
        }
        blocks.push(b);
    }

    // Gauss–Legendre rules: 8 and 16 nodes for the adaptive rules, and enough nodes to
    // integrate the ASUM polynomial of the largest activation count exactly.
    let max_m = 16.max(max_acts.min(512) / 2 + 2);
    let mut gl = vec![Vec::new()];
    for m in 1..=max_m {
        gl.push(gauss_legendre(m));
    }

    Ok(Compiled {
        input_names: inputs_m.iter().map(|v| v.name.clone()).collect(),
        output_names: outs_m[..n_public].iter().map(|v| v.name.clone()).collect(),
        inputs,
        outs,
        blocks,
        gl,
        cap_pl,
        cap_brk,
        cap_terms,
    })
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

#[allow(clippy::too_many_arguments)]
fn lower_antecedent(
    a: &Antecedent,
    lookup: &dyn Fn(&str) -> Option<VarRef>,
    inputs_m: &[&Variable],
    outs_m: &[&Variable],
    inputs: &[InputVar],
    outs: &[OutVar],
    b: &mut CBlock,
) -> Result<(), EngineError> {
    match a {
        Antecedent::Is(p) => {
            let var = lookup(&p.var).ok_or_else(|| EngineError::UnknownVariable {
                name: p.var.clone(),
            })?;
            let model_var = match var {
                VarRef::In(i) => inputs_m[i],
                VarRef::Out(k) => outs_m[k],
            };
            let enabled = match var {
                VarRef::In(i) => inputs[i].enabled,
                VarRef::Out(k) => outs[k].enabled,
            };
            // fuzzylite: `x is [hedges] any` names no term; its degree is 1 with
            // the other hedges (and `IS NOT`) applied right to left, and 0 on a
            // disabled variable.
            if p.hedges.last() == Some(&Hedge::Any) {
                let rest = &p.hedges[..p.hedges.len() - 1];
                let mut degree = rest
                    .iter()
                    .rev()
                    .fold(1.0, |d, &h| super::norms::hedge(h, d));
                if p.negated {
                    degree = 1.0 - degree;
                }
                b.ops.push(AOp::Const(if enabled { degree } else { 0.0 }));
                return Ok(());
            }
            let term = model_var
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
            let enabled = match var {
                VarRef::In(i) => inputs[i].enabled,
                VarRef::Out(k) => outs[k].enabled,
            };
            b.ops.push(if !enabled {
                // fuzzylite: a proposition on a disabled variable is 0.
                AOp::Const(0.0)
            } else {
                match var {
                    VarRef::In(i) => AOp::In {
                        slot: (input_offset(inputs, i) + term) as u32,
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
            lower_antecedent(inner, lookup, inputs_m, outs_m, inputs, outs, b)?;
            b.ops.push(AOp::Not);
        }
        Antecedent::And(l, r) => {
            lower_antecedent(l, lookup, inputs_m, outs_m, inputs, outs, b)?;
            lower_antecedent(r, lookup, inputs_m, outs_m, inputs, outs, b)?;
            b.ops.push(AOp::And);
        }
        Antecedent::Or(l, r) => {
            lower_antecedent(l, lookup, inputs_m, outs_m, inputs, outs, b)?;
            lower_antecedent(r, lookup, inputs_m, outs_m, inputs, outs, b)?;
            b.ops.push(AOp::Or);
        }
    }
    Ok(())
}

/// Where input `i`'s terms start in the fuzzification table.
pub(crate) fn input_offset(inputs: &[InputVar], i: usize) -> usize {
    inputs[..i].iter().map(|v| v.terms.len()).sum()
}

fn sorted_pairs(v: &[(f64, f64)]) -> (Vec<f64>, Vec<f64>) {
    let mut p = v.to_vec();
    p.sort_by(|a, b| a.0.total_cmp(&b.0));
    (
        p.iter().map(|q| q.0).collect(),
        p.iter().map(|q| q.1).collect(),
    )
}

fn lower_term(
    var: &str,
    term: &str,
    m: &Membership,
    height: f64,
    resolve: &dyn Fn(&str) -> Option<Slot>,
) -> Result<Mf, EngineError> {
    let shape = match m {
        Membership::Points(v) | Membership::Discrete(v) => {
            if v.is_empty() {
                return Err(EngineError::Unsupported(format!(
                    "term `{var}.{term}` has no points"
                )));
            }
            let (xs, ys) = sorted_pairs(v);
            Shape::Discrete { xs, ys }
        }
        Membership::Singleton(x) => Shape::Singletons {
            pts: vec![(*x, 1.0)],
        },
        Membership::Singletons(v) => {
            let mut pts = v.clone();
            pts.sort_by(|a, b| a.0.total_cmp(&b.0));
            Shape::Singletons { pts }
        }
        &Membership::Triangle { a, b, c } => Shape::Triangle { a, b, c },
        &Membership::Trapezoid { a, b, c, d } => Shape::Trapezoid { a, b, c, d },
        &Membership::Rectangle { start, end } => Shape::Rectangle { start, end },
        &Membership::Gaussian { mean, sigma } => Shape::Gaussian { mean, sigma },
        &Membership::GaussianProduct {
            mean_a,
            sigma_a,
            mean_b,
            sigma_b,
        } => Shape::GaussianProduct {
            ma: mean_a,
            sa: sigma_a,
            mb: mean_b,
            sb: sigma_b,
        },
        &Membership::Bell {
            center,
            width,
            slope,
        } => Shape::Bell {
            center,
            width,
            slope,
        },
        &Membership::Cosine { center, width } => Shape::Cosine { center, width },
        &Membership::Ramp { start, end } => Shape::Ramp { start, end },
        &Membership::Sigmoid { inflection, slope } => Shape::Sigmoid { inflection, slope },
        &Membership::SigmoidDifference {
            left,
            rising,
            falling,
            right,
        } => Shape::SigmoidDifference {
            left,
            rising,
            falling,
            right,
        },
        &Membership::SigmoidProduct {
            left,
            rising,
            falling,
            right,
        } => Shape::SigmoidProduct {
            left,
            rising,
            falling,
            right,
        },
        &Membership::SShape { start, end } => Shape::SShape { start, end },
        &Membership::ZShape { start, end } => Shape::ZShape { start, end },
        &Membership::PiShape { a, b, c, d } => Shape::PiShape { a, b, c, d },
        &Membership::Concave { inflection, end } => Shape::Concave { inflection, end },
        &Membership::Spike { center, width } => Shape::Spike { center, width },
        &Membership::Binary { start, direction } => Shape::Binary { start, direction },
        &Membership::Constant(v) => Shape::Constant(v),
        Membership::Linear(c) => Shape::Linear(c.clone()),
        Membership::Function { text, expr } => {
            let p = Program::compile(expr, text, resolve).map_err(|e| match e {
                EngineError::Unsupported(msg) => {
                    EngineError::Unsupported(format!("term `{var}.{term}`: {msg}"))
                }
                other => other,
            })?;
            Shape::Function(p)
        }
    };
    Ok(Mf { shape, height })
}

fn singles_of(terms: &[Mf]) -> Singles {
    let mut xs: Vec<f64> = Vec::new();
    for t in terms {
        if let Shape::Singletons { pts } = &t.shape {
            xs.extend(pts.iter().map(|p| p.0));
        }
    }
    xs.sort_by(f64::total_cmp);
    xs.dedup();
    let map = terms
        .iter()
        .map(|t| match &t.shape {
            Shape::Singletons { pts } => pts
                .iter()
                .map(|&(x, y)| {
                    let i = xs.partition_point(|&v| v < x);
                    (i, y * t.height)
                })
                .collect(),
            _ => Vec::new(),
        })
        .collect();
    Singles { xs, map }
}

/// The smallest interval holding every knot, kink and singleton of `terms`.
fn term_span(terms: &[Mf]) -> Option<(f64, f64)> {
    let mut xs = Vec::new();
    for t in terms {
        t.kinks(&mut xs);
        if let Shape::Singletons { pts } = &t.shape {
            xs.extend(pts.iter().map(|p| p.0));
        }
        match t.shape {
            Shape::Gaussian { mean, sigma } => xs.extend([mean - 4.0 * sigma, mean + 4.0 * sigma]),
            Shape::GaussianProduct { ma, sa, mb, sb } => xs.extend([ma - 4.0 * sa, mb + 4.0 * sb]),
            _ => {}
        }
    }
    let lo = xs
        .iter()
        .copied()
        .filter(|x| x.is_finite())
        .fold(f64::INFINITY, f64::min);
    let hi = xs
        .iter()
        .copied()
        .filter(|x| x.is_finite())
        .fold(f64::NEG_INFINITY, f64::max);
    (lo < hi).then_some((lo, hi))
}

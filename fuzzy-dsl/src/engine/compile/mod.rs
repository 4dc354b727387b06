//! Lowering a validated [`FunctionBlock`] into flat tables.
//!
//! Names are resolved once here ([`names`]); evaluation works on indices
//! only. Terms ([`terms`]), defuzzified variables ([`outputs`]) and rule
//! blocks ([`rules`]) are lowered in that order.

mod names;
mod outputs;
mod rules;
mod terms;

use super::error::EngineError;
use super::quadrature::gauss_legendre;
use super::tables::{CBlock, InputVar, OutVar, ScratchCaps};
use crate::model::FunctionBlock;
use names::Names;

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
    /// Capacities of the scratch buffers.
    pub caps: ScratchCaps,
}

pub(crate) fn compile(fb: &FunctionBlock) -> Result<Compiled, EngineError> {
    let names = Names::of(fb)?;
    let resolve = |name: &str| names.slot(name);
    let mut inputs = Vec::with_capacity(names.inputs.len());
    for v in &names.inputs {
        let terms = v
            .terms
            .iter()
            .map(|t| terms::lower_term(&v.name, &t.name, &t.mf, t.height, &resolve))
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
    let firing = rules::firing(fb, &names)?;
    let mut caps = ScratchCaps {
        pl: 16,
        brk: 16,
        terms: 1,
    };
    let mut outs = Vec::with_capacity(names.outs.len());
    for (v, f) in names.outs.iter().zip(&firing) {
        outs.push(outputs::lower_output(v, f, &resolve, &mut caps)?);
    }
    let lowered = rules::Lowered {
        names: &names,
        inputs: &inputs,
        outs: &outs,
    };
    let blocks = rules::lower_blocks(fb, &lowered)?;
    // Gauss–Legendre rules: 8 and 16 nodes for the adaptive rules, and enough nodes to
    // integrate the ASUM polynomial of the largest activation count exactly.
    let max_acts = firing
        .iter()
        .map(|f| f.conclusions.max(1))
        .fold(1, usize::max);
    let max_m = 16.max(max_acts.min(512) / 2 + 2);
    let mut gl = vec![Vec::new()];
    for m in 1..=max_m {
        gl.push(gauss_legendre(m));
    }
    Ok(Compiled {
        input_names: names.inputs.iter().map(|v| v.name.clone()).collect(),
        output_names: names.outs[..names.n_public]
            .iter()
            .map(|v| v.name.clone())
            .collect(),
        inputs,
        outs,
        blocks,
        gl,
        caps,
    })
}

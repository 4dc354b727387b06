//! Name resolution for lowering: which variable a name refers to.

use crate::engine::error::EngineError;
use crate::engine::function::Slot;
use crate::model::{FunctionBlock, VarKind, Variable};

/// A variable by kind and index.
#[derive(Clone, Copy)]
pub(crate) enum VarRef {
    In(usize),
    /// A defuzzified variable: an output, or a local with a DEFUZZIFY block.
    Out(usize),
}

/// The variables of a block: inputs, then outputs followed by locals.
pub(crate) struct Names<'a> {
    pub inputs: Vec<&'a Variable>,
    pub outs: Vec<&'a Variable>,
    /// How many of `outs` are outputs (the rest are locals).
    pub n_public: usize,
}

impl<'a> Names<'a> {
    pub(crate) fn of(fb: &'a FunctionBlock) -> Result<Names<'a>, EngineError> {
        let inputs: Vec<&Variable> = fb.inputs().collect();
        let mut outs: Vec<&Variable> = fb.outputs().collect();
        let n_public = outs.len();
        for v in fb.variables.iter().filter(|v| v.kind == VarKind::Local) {
            if v.defuzzify.is_none() {
                return Err(EngineError::Unsupported(format!(
                    "local variable `{}` has no DEFUZZIFY block, so no rule can give it a value",
                    v.name
                )));
            }
            outs.push(v);
        }
        Ok(Names {
            inputs,
            outs,
            n_public,
        })
    }

    /// The variable called `name`.
    pub(crate) fn lookup(&self, name: &str) -> Option<VarRef> {
        if let Some(i) = self.inputs.iter().position(|v| v.name == name) {
            return Some(VarRef::In(i));
        }
        self.outs
            .iter()
            .position(|v| v.name == name)
            .map(VarRef::Out)
    }

    /// Where a `Function` term reads `name` from (`x` is its argument).
    pub(crate) fn slot(&self, name: &str) -> Option<Slot> {
        if name == "x" {
            return Some(Slot::Arg);
        }
        match self.lookup(name) {
            Some(VarRef::In(i)) => Some(Slot::Input(i)),
            Some(VarRef::Out(k)) => Some(Slot::Output(k)),
            None => None,
        }
    }

    /// The model variable of `r`.
    pub(crate) fn var(&self, r: VarRef) -> &'a Variable {
        match r {
            VarRef::In(i) => self.inputs[i],
            VarRef::Out(k) => self.outs[k],
        }
    }
}

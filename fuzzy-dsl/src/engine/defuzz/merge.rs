//! With MAX accumulation, activations of the same term and operator merge
//! exactly: max(T(μ, a), T(μ, b)) = T(μ, max(a, b)) for every T-norm, since
//! T-norms are monotonic.

use crate::engine::act::{act_index, Act, N_ACT};
use crate::engine::tables::{OutVar, ScratchCaps};
use crate::model::Activation;

/// The merged activations of one evaluation.
#[derive(Debug, Clone)]
pub(crate) struct Merged {
    /// The list of merged (or copied) activations.
    pub acts: Vec<Act>,
    /// Merged degrees per (activation operator, term).
    pub deg_by: Vec<f64>,
}

/// The operators that occur among the activations, and where each one's
/// degrees start in [`Merged::deg_by`].
pub(crate) struct Operators {
    pub kinds: [Activation; N_ACT],
    pub offs: [usize; N_ACT],
    pub n: usize,
}

impl Merged {
    pub(crate) fn new(caps: &ScratchCaps) -> Merged {
        Merged {
            acts: Vec::with_capacity(N_ACT * caps.terms),
            deg_by: vec![0.0; N_ACT * caps.terms],
        }
    }

    /// Fills `deg_by[off + t]` for each operator that occurs and returns them.
    pub(crate) fn degrees(&mut self, o: &OutVar) -> Operators {
        let n = o.terms.len();
        let mut ops = Operators {
            kinds: [Activation::Min; N_ACT],
            offs: [0; N_ACT],
            n: 0,
        };
        for a in &o.acts {
            let off = act_index(a.act) * n;
            if !ops.offs[..ops.n].contains(&off) {
                ops.kinds[ops.n] = a.act;
                ops.offs[ops.n] = off;
                ops.n += 1;
                self.deg_by[off..off + n].fill(0.0);
            }
            let i = off + a.term as usize;
            self.deg_by[i] = self.deg_by[i].max(a.w);
        }
        ops
    }

    /// The merged activations (see [`Merged::degrees`]) as a list in
    /// [`Merged::acts`], by term and then operator.
    pub(crate) fn merge_max(&mut self, o: &OutVar) {
        let ops = self.degrees(o);
        self.acts.clear();
        for t in 0..o.terms.len() {
            for k in 0..ops.n {
                let w = self.deg_by[ops.offs[k] + t];
                if w > 0.0 {
                    self.acts.push(Act {
                        term: t as u32,
                        w,
                        act: ops.kinds[k],
                    });
                }
            }
        }
    }

    /// The activations unmerged, in firing order.
    pub(crate) fn copy(&mut self, o: &OutVar) {
        self.acts.clear();
        self.acts.extend_from_slice(&o.acts);
    }
}

//! The flat tables an [`Engine`](super::Engine) evaluates: variables, rule
//! blocks as postfix programs, outputs with their terms restricted to RANGE.

use super::act::Act;
use super::family::Family;
use super::membership::Mf;
use super::monotone::Monotone;
use super::pl::Pt;
use super::sweep::Grid;
use crate::model::{Activation, Hedge, SNorm, TNorm};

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
    /// ([`Monotone`]); `None` when some term has none (or the range
    /// is not finite), and for all-PL outputs, which never need them.
    pub mono: Option<Vec<Monotone>>,
    /// Some when every curved term is a Gaussian, or a Cosine of one width,
    /// and the others are PL: then the MAX centroid has a closed form
    /// (`defuzz::closed_max`); without PL terms so have SUM and, for
    /// Gaussians, ASUM (`defuzz::closed_sum`).
    pub closed: Option<Family>,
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

/// Capacities of the defuzzifiers' scratch buffers, the largest any output
/// needs (so that evaluation never allocates).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct ScratchCaps {
    /// Points of one PL function.
    pub pl: usize,
    /// Breakpoints (and points of all activated PL terms).
    pub brk: usize,
    /// Terms of one output.
    pub terms: usize,
}

//! Which route each output's defuzzification takes, chosen once when the
//! engine is compiled ([`Engine::route_of`](super::Engine::route_of)).
//!
//! The choice depends on the defuzzifier, the output's terms, its
//! accumulation (ACCU), the activation operators (ACT) of the rule blocks
//! that conclude on it, and the `resolution` option. A few routes still
//! decline at evaluation time for a given set of fired conclusions (a
//! closed form with more activations than it handles), and then take the
//! general route named in their reason.

use super::tables::{CBlock, IntegralKind, Method, OutVar};
use crate::model::{Activation, SNorm};
use std::fmt;

/// How one output is defuzzified.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Route {
    /// fuzzylite's WeightedAverage over every fired conclusion (Sugeno
    /// constants, linear and function terms, Tsukamoto inverses, singletons).
    WeightedAverage,
    /// fuzzylite's WeightedSum over every fired conclusion.
    WeightedSum,
    /// An integral defuzzifier over singletons only: the discrete aggregate
    /// at the singleton positions.
    DiscreteSingletons,
    /// An integral defuzzifier over an unbounded range: NaN, as in fuzzylite.
    UnboundedRange,
    /// fuzzylite's midpoint loops at `resolution` samples (the `resolution`
    /// option), bit for bit.
    Sampled {
        /// Samples over RANGE.
        resolution: usize,
    },
    /// Piecewise-linear terms under MAX: the aggregate's upper envelope in
    /// one sweep over the union of the terms' knots, integrated exactly.
    PlSweep,
    /// Piecewise-linear terms under a PL-preserving ACCU other than MAX (or
    /// MAX without a knot grid): the exact PL aggregate folded activation by
    /// activation, integrated exactly.
    PlFold,
    /// COG under MAX of Gaussians, or Cosines of one width, with MIN or
    /// PROD activation (PL terms beside them): every crossing and piece
    /// integral in closed form.
    ClosedMax,
    /// COG under SUM of Gaussians or Cosines of one width, or under ASUM of
    /// Gaussians: closed form term by term (inclusion–exclusion for ASUM).
    ClosedSum,
    /// COG under MAX of curved terms: the envelope's pieces between the
    /// switch points, each integrated (closed form where the term has one).
    CurvedMax,
    /// ASUM of piecewise-linear activations: a polynomial between the
    /// breakpoints, integrated by a Gauss–Legendre rule of its degree.
    PolynomialGauss,
    /// Adaptive Gauss–Legendre / Kronrod quadrature between the breakpoints
    /// (knots, kinks and clipping crossings), to a relative 1e-10.
    PiecewiseQuadrature,
    /// The rule blocks concluding on the output activate with operators of
    /// which only some keep terms piecewise linear: [`Route::PlSweep`] or
    /// [`Route::PlFold`] when only those fired, else quadrature.
    ByFiredActivation,
}

impl fmt::Display for Route {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Route::WeightedAverage => f.write_str("weighted average"),
            Route::WeightedSum => f.write_str("weighted sum"),
            Route::DiscreteSingletons => f.write_str("discrete aggregate of singletons"),
            Route::UnboundedRange => f.write_str("unbounded range (always NaN)"),
            Route::Sampled { resolution } => write!(f, "sampled at resolution {resolution}"),
            Route::PlSweep => f.write_str("closed-form PL under MAX"),
            Route::PlFold => f.write_str("closed-form PL fold"),
            Route::ClosedMax => f.write_str("closed-form curved under MAX"),
            Route::ClosedSum => f.write_str("closed-form curved under SUM/ASUM"),
            Route::CurvedMax => f.write_str("piecewise curved under MAX"),
            Route::PolynomialGauss => f.write_str("exact Gauss-Legendre of the polynomial"),
            Route::PiecewiseQuadrature => f.write_str("piecewise quadrature"),
            Route::ByFiredActivation => f.write_str("closed-form PL or quadrature by activation"),
        }
    }
}

/// The set of activation operators that can fire on one output.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct ActSet {
    bits: u8,
}

impl ActSet {
    /// The operators of the enabled `blocks` with a conclusion on output `k`.
    pub(crate) fn of(blocks: &[CBlock], k: usize) -> ActSet {
        let mut bits = 0u8;
        for b in blocks.iter().filter(|b| b.enabled) {
            if b.concl.iter().any(|c| c.out as usize == k) {
                bits |= 1 << super::act::act_index(b.act);
            }
        }
        ActSet { bits }
    }

    fn all(self, f: impl Fn(Activation) -> bool) -> bool {
        ALL_ACTS
            .iter()
            .all(|&a| self.bits & (1 << super::act::act_index(a)) == 0 || f(a))
    }

    fn any(self, f: impl Fn(Activation) -> bool) -> bool {
        !self.all(|a| !f(a))
    }

    fn is_empty(self) -> bool {
        self.bits == 0
    }
}

const ALL_ACTS: [Activation; super::act::N_ACT] = [
    Activation::Min,
    Activation::Prod,
    Activation::BoundedDifference,
    Activation::DrasticProduct,
    Activation::EinsteinProduct,
    Activation::HamacherProduct,
    Activation::NilpotentMinimum,
];

fn clips_or_scales(a: Activation) -> bool {
    matches!(a, Activation::Min | Activation::Prod)
}

/// The route of output `o` and why it was chosen.
pub(crate) fn choose(o: &OutVar, acts: ActSet, resolution: Option<usize>) -> (Route, String) {
    let kind = match o.method {
        Method::Weighted { sum: false } => {
            let why = "Takagi-Sugeno/Tsukamoto: Σ w·z / Σ w over the fired conclusions";
            return (Route::WeightedAverage, why.into());
        }
        Method::Weighted { sum: true } => {
            let why = "Takagi-Sugeno/Tsukamoto: Σ w·z over the fired conclusions";
            return (Route::WeightedSum, why.into());
        }
        Method::Integral(k) => k,
    };
    if o.singles.is_some() {
        return (
            Route::DiscreteSingletons,
            "every term is a singleton".into(),
        );
    }
    if !(o.lo + o.hi).is_finite() {
        return (Route::UnboundedRange, "RANGE is not finite".into());
    }
    if let Some(n) = resolution {
        return (
            Route::Sampled { resolution: n },
            "the resolution option is set".into(),
        );
    }
    let keeps = |a| super::pl::act_keeps_pl(a);
    if o.all_pl && super::pl::snorm_keeps_pl(o.agg) {
        let pl = pl_route(o);
        if acts.all(keeps) {
            return (pl.0, pl.1.into());
        }
        if acts.any(keeps) {
            let (other, _) = quadrature(o, kind, acts);
            let why = format!(
                "all terms piecewise linear, but some ACT does not keep them so: \
                 {} when only MIN/PROD/BDIF conclusions fired, else {other}",
                pl.0
            );
            return (Route::ByFiredActivation, why);
        }
    }
    let (route, why) = quadrature(o, kind, acts);
    (route, why.into())
}

/// The exact PL route of an output whose terms are all PL under an ACCU
/// that keeps them so.
pub(crate) fn pl_route(o: &OutVar) -> (Route, &'static str) {
    if o.agg == SNorm::Max && o.grid.is_some() {
        (Route::PlSweep, "all terms piecewise linear")
    } else {
        (
            Route::PlFold,
            "all terms piecewise linear, ACCU keeps them so",
        )
    }
}

/// The route of an output that the exact PL aggregate does not cover.
pub(crate) fn quadrature(o: &OutVar, kind: IntegralKind, acts: ActSet) -> (Route, &'static str) {
    let cog = kind == IntegralKind::Cog;
    let closed = o.closed.is_some() && acts.any(clips_or_scales);
    if o.agg == SNorm::Max && cog {
        return if closed {
            (
                Route::ClosedMax,
                "COG of Gaussians or Cosines of one width; piecewise curved \
                 when over 16 activations or an ACT other than MIN/PROD fire",
            )
        } else {
            (
                Route::CurvedMax,
                "COG under MAX of curved or non-PL activated terms",
            )
        };
    }
    if o.agg == SNorm::Max {
        return (
            Route::PiecewiseQuadrature,
            "not COG, curved or non-PL activated terms under MAX",
        );
    }
    let family_sum = match o.closed {
        Some(super::family::Family::Gaussian) => {
            matches!(o.agg, SNorm::UnboundedSum | SNorm::ProbabilisticSum)
        }
        Some(_) => o.agg == SNorm::UnboundedSum,
        None => false,
    };
    if cog && closed && family_sum {
        return (
            Route::ClosedSum,
            "COG of Gaussians or Cosines of one width; piecewise quadrature \
             when a PL term, an ACT other than MIN/PROD or over 8 ASUM activations fire",
        );
    }
    let keeps = |a| super::pl::act_keeps_pl(a);
    if o.all_pl && o.agg == SNorm::ProbabilisticSum && !acts.is_empty() && acts.all(keeps) {
        return (
            Route::PolynomialGauss,
            "ASUM of piecewise-linear activations",
        );
    }
    (
        Route::PiecewiseQuadrature,
        "curved terms or an ACCU without a closed form",
    )
}

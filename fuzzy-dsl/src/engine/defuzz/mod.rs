//! Defuzzification of one output along the route the plan chose for it
//! ([`super::plan`]). Each route is a module owning its scratch space,
//! sized when the engine is compiled; a [`Workspace`] is one output's route
//! with its scratch.

mod closed_max;
mod closed_sum;
mod curve;
mod curved_max;
mod line_curve;
mod merge;
mod piecewise;
mod piecewise_cog;
mod pl_exact;
mod sampled;
mod singletons;
mod weighted;

use super::membership::Vars;
use super::plan::{self, ActSet, Route};
use super::tables::{IntegralKind, Method, OutVar, ScratchCaps};
use merge::Merged;

/// One output's route and scratch.
#[derive(Debug, Clone)]
pub(crate) enum Workspace {
    /// fuzzylite WeightedAverage (`sum = false`) or WeightedSum.
    Weighted { sum: bool },
    /// An integral defuzzifier.
    Integral { kind: IntegralKind, path: Path },
}

/// The route of an integral defuzzifier, with its scratch.
#[derive(Debug, Clone)]
pub(crate) enum Path {
    Singletons(singletons::Scratch),
    Unbounded,
    Sampled(usize),
    PlSweep(Box<pl_exact::SweepScratch>),
    PlFold(Box<pl_exact::FoldScratch>),
    ClosedMax(Box<closed_max::Scratch>),
    ClosedSum(Box<closed_sum::Scratch>),
    CurvedMax(Box<(Merged, curved_max::Scratch)>),
    Piecewise(Box<piecewise::Scratch>),
    /// `(PL route, other route)`, by the activations that fired.
    ByFiredActivation(Box<(Path, Path)>),
}

impl Workspace {
    /// The workspace of `route` (from [`plan::choose`] for `o` and `acts`).
    pub(crate) fn new(o: &OutVar, route: Route, acts: ActSet, caps: &ScratchCaps) -> Workspace {
        match o.method {
            Method::Weighted { sum } => Workspace::Weighted { sum },
            Method::Integral(kind) => Workspace::Integral {
                kind,
                path: Path::new(o, kind, route, acts, caps),
            },
        }
    }
}

impl Path {
    fn new(o: &OutVar, kind: IntegralKind, route: Route, acts: ActSet, caps: &ScratchCaps) -> Path {
        match route {
            Route::DiscreteSingletons => Path::Singletons(singletons::Scratch::new(caps)),
            Route::Sampled { resolution } => Path::Sampled(resolution),
            Route::PlSweep => Path::PlSweep(Box::new(pl_exact::SweepScratch::new(caps))),
            Route::PlFold => Path::PlFold(Box::new(pl_exact::FoldScratch::new(caps))),
            Route::ClosedMax => Path::ClosedMax(Box::new(closed_max::Scratch::new(caps))),
            Route::ClosedSum => Path::ClosedSum(Box::new(closed_sum::Scratch::new(caps))),
            Route::CurvedMax => Path::CurvedMax(Box::new((
                Merged::new(caps),
                curved_max::Scratch::new(caps),
            ))),
            Route::PolynomialGauss | Route::PiecewiseQuadrature => {
                Path::Piecewise(Box::new(piecewise::Scratch::new(caps)))
            }
            Route::ByFiredActivation => {
                let pl = Path::new(o, kind, plan::pl_route(o).0, acts, caps);
                let other = Path::new(o, kind, plan::quadrature(o, kind, acts).0, acts, caps);
                Path::ByFiredActivation(Box::new((pl, other)))
            }
            Route::UnboundedRange | Route::WeightedAverage | Route::WeightedSum => Path::Unbounded,
        }
    }
}

/// Defuzzifies a non-empty output.
pub(crate) fn defuzzify(
    o: &OutVar,
    vars: Vars<'_>,
    ws: &mut Workspace,
    gl: &[Vec<(f64, f64)>],
) -> f64 {
    match ws {
        Workspace::Weighted { sum } => weighted::weighted(o, vars, *sum),
        Workspace::Integral { kind, path } => integral(o, vars, *kind, path, gl),
    }
}

fn integral(
    o: &OutVar,
    vars: Vars<'_>,
    kind: IntegralKind,
    path: &mut Path,
    gl: &[Vec<(f64, f64)>],
) -> f64 {
    match path {
        Path::Singletons(s) => singletons::defuzzify(o, kind, s),
        // fuzzylite: an integral defuzzifier over an unbounded range is NaN.
        Path::Unbounded => f64::NAN,
        Path::Sampled(n) => sampled::integral(o, vars, kind, *n),
        Path::PlSweep(s) => pl_exact::sweep(o, kind, s),
        Path::PlFold(s) => pl_exact::fold(o, kind, s),
        Path::ClosedMax(s) => closed_max::defuzzify(o, vars, s, gl),
        Path::ClosedSum(s) => closed_sum::defuzzify(o, vars, s, gl),
        Path::CurvedMax(s) => {
            let (merged, scratch) = &mut **s;
            merged.merge_max(o);
            curved_max::centroid(o, &merged.acts, vars, scratch, gl)
        }
        Path::Piecewise(s) => piecewise::defuzzify(o, vars, kind, s, gl),
        Path::ByFiredActivation(paths) => {
            let (pl, other) = &mut **paths;
            if o.acts.iter().all(|a| super::pl::act_keeps_pl(a.act)) {
                integral(o, vars, kind, pl, gl)
            } else {
                integral(o, vars, kind, other, gl)
            }
        }
    }
}

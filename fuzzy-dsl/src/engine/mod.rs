//! The compiled, allocation-free, exact evaluator.
//!
//! [`Engine::compile`] lowers a validated [`FunctionBlock`] into flat tables
//! (indices instead of names, postfix antecedent programs, membership
//! functions restricted to each output's range, scratch buffers sized up
//! front). [`Engine::evaluate`] then runs without allocating.
//!
//! # Semantics
//!
//! The engine follows fuzzylite 6 wherever fuzzylite defines a behaviour:
//!
//! * **Fuzzification** uses fuzzylite's membership formulas, including its
//!   `1e-6` tolerant comparisons at the breakpoints. Inputs outside their
//!   RANGE are **not** clamped; `LOCK : RANGE` on an input clamps it.
//! * **Hedges** apply right to left (the one next to the term first):
//!   `not` 1 − μ, `very` μ², `somewhat` √μ, `extremely` 2μ² if μ ≤ 0.5 else
//!   1 − 2(1 − μ)², `seldom` √(μ/2) if μ ≤ 0.5 else 1 − √((1 − μ)/2), `any` 1.
//!   IEC `IS NOT` is an outer `not`; `NOT (…)` is 1 − degree.
//! * **AND / OR** use the rule block's T-norm / S-norm (default MIN / MAX when
//!   the block names none); see [`norms`] for every formula.
//! * **Rules**: a rule's degree is `weight × antecedent` and the rule fires
//!   only when that degree is above 0 in fuzzylite's sense (`Op::isGt` with
//!   tolerance 1e-6, i.e. degrees below 1e-6 do not fire). Each conclusion
//!   adds its output term with that degree times the conclusion's own `WITH`
//!   weight (a conclusion with weight 0 is skipped); hedges on a conclusion
//!   modify the degree for it **and the following conclusions of the same
//!   rule**, as fuzzylite's `Consequent::modify` does.
//! * **ACT** is any T-norm (MIN clips, PROD scales), default MIN. **ACCU** folds the
//!   activated terms from 0. It is the ACCU of the DEFUZZIFY block, else the
//!   ACCU of the first rule block concluding on the output, else **MAX**
//!   (fuzzylite requires one; jFuzzyLogic's default would be SUM, which gives
//!   different numbers whenever two activated terms overlap).
//! * **Rule blocks** run in file order; disabled blocks are skipped.
//! * **Chaining**: an antecedent that tests an output variable reads that
//!   output's aggregated degree for the term so far (ACCU over the degrees of
//!   its fired conclusions, or their sum when the output has no ACCU), as
//!   fuzzylite's `Aggregated::activationDegree`.
//! * **DEFAULT / NC**: when no rule fired for an output, it takes its DEFAULT
//!   (NaN when none is given); with `NC` (or fuzzylite's `LOCK : PREVIOUS`) it
//!   keeps its last finite value instead, if there is one. The memory is per
//!   engine instance ([`Engine::memory`], [`Engine::reset`]).
//! * An output with fired rules but zero area defuzzifies to **NaN**, as in
//!   fuzzylite. `LOCK : RANGE` clamps the defuzzified value to RANGE.
//! * Norms and hedges use fuzzylite's 1e-6 tolerant comparisons everywhere
//!   except inside the exact PL aggregation, which compares exactly (e.g. a
//!   drastic sum treats only 0 as zero); the difference is at most a
//!   1e-6-wide sliver of membership.
//!
//! # Defuzzification
//!
//! * **COG** ∫xμ/∫μ, **COA** the bisector of the area (the midpoint of the
//!   bisecting interval when a zero gap makes it one), **LM / RM** the
//!   smallest / largest maximiser, **MM** the mean of the **first** maximal
//!   plateau (fuzzylite's choice; fuzzylite finds it on its sample grid with a
//!   1e-6 tolerance). The maximal set is `{x : μ(x) ≥ h(1 − ε)}` with
//!   `h = sup μ`, `ε = 1e-15` for PL aggregates (a few ulps: their plateaus
//!   are exactly flat) and `ε = 1e-10` for curved ones; each connected
//!   component is a plateau, a single maximal point one of width zero.
//!   Integrals run over RANGE (or, without RANGE, the span of the terms).
//! * **Exact** for piecewise-linear terms (points, triangles, trapezoids,
//!   rectangles, ramps, discrete, binary, constant) with MIN, PROD or BDIF
//!   activation under MAX, SUM, BSUM, NSUM, DSUM or NMAX accumulation: the
//!   aggregate is built as an exact PL function (module `engine::pl`; under MAX
//!   by one sweep over the union of the terms' knots, `engine::sweep`) and integrated in
//!   closed form. Under ASUM it is a polynomial between breakpoints and is
//!   integrated with a Gauss–Legendre rule of sufficient degree (exact); under
//!   ESUM/HSUM and for curved terms adaptive quadrature reaches a relative
//!   1e-10 (module `engine::quadrature`; COG under MAX piece by piece, module
//!   `engine::defuzz::curved_max`). COG under MAX of only Gaussians, or only Cosines of
//!   one width, with MIN or PROD activation has a closed form: every
//!   crossing and every piece's integral is known exactly (module
//!   `engine::defuzz::closed_max`; with PL terms beside them, a segment's crossings
//!   with a curve are solved on intervals of fixed convexity, module
//!   `engine::defuzz::line_curve`); so has COG under SUM of either family, and
//!   under ASUM of Gaussians, by inclusion–exclusion over products of
//!   Gaussians (module `engine::defuzz::closed_sum`).
//! * **COGS, WeightedAverage, WeightedSum** are fuzzylite's weighted
//!   defuzzifiers over every fired conclusion: Sugeno Constant/Linear/Function
//!   terms, singletons, and Tsukamoto for monotonic terms (module `engine::defuzz::weighted`).
//!   Integral methods over an output made only of singletons use the discrete
//!   aggregate (ACCU of ACT(μᵢ, w) at each position).
//! * [`EngineOptions::resolution`] `= Some(n)` replaces the exact integral
//!   defuzzifiers by fuzzylite's n-sample midpoint loops (module `engine::defuzz::sampled`),
//!   which reproduces fuzzylite's outputs bit for bit.
//!
//! Which of these paths an output takes is decided once, when the engine is
//! compiled (module `engine::plan`): [`Engine::route_of`] names the
//! [`Route`] and the reason, and `fcl explain FILE` prints them.

mod act;
mod compile;
mod defuzz;
mod error;
mod family;
mod firing;
mod function;
mod membership;
mod monotone;
pub mod norms;
mod pl;
mod plan;
mod quadrature;
mod roots;
mod sweep;
mod tables;

use crate::diag::Diagnostic;
use crate::model::FunctionBlock;
use defuzz::Workspace;
use membership::Vars;
use norms::MACHEPS;
use tables::{CBlock, InputVar, OutVar, ScratchCaps};

pub use error::EngineError;
pub use plan::Route;

/// Options for compiling an [`Engine`].
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct EngineOptions {
    /// `Some(n)`: defuzzify COG/COA/LM/RM/MM with fuzzylite's n-sample midpoint
    /// rule over RANGE (bit-compatible with fuzzylite) instead of exactly.
    pub resolution: Option<usize>,
    /// Which function block [`Engine::from_fcl_with`] compiles (default: the first).
    pub block: Option<String>,
}

/// A compiled function block; cheap to clone, one instance per controller.
#[derive(Debug, Clone)]
pub struct Engine {
    resolution: Option<usize>,
    input_names: Vec<String>,
    output_names: Vec<String>,
    inputs: Vec<InputVar>,
    outs: Vec<OutVar>,
    blocks: Vec<CBlock>,
    gl: Vec<Vec<(f64, f64)>>,
    /// Input values of the current evaluation (after LOCK : RANGE).
    xin: Vec<f64>,
    /// Membership degree of every input term at the current inputs.
    fz: Vec<f64>,
    /// `[value of each defuzzified variable…, last finite value of each…]`.
    mem: Vec<f64>,
    /// Per defuzzified variable: its route, and why the plan chose it.
    routes: Vec<(Route, String)>,
    /// Per defuzzified variable: its route's scratch.
    workspaces: Vec<Workspace>,
    /// The scratch capacities the workspaces were sized with (for tests
    /// that change the compiled tables and plan again).
    #[cfg(test)]
    caps: ScratchCaps,
}

impl Engine {
    /// Compiles a validated function block.
    pub fn compile(fb: &FunctionBlock, opts: &EngineOptions) -> Result<Engine, EngineError> {
        if opts.resolution == Some(0) {
            return Err(EngineError::ZeroResolution);
        }
        let c = compile::compile(fb)?;
        let n_out = c.outs.len();
        let (routes, workspaces) = plan_routes(&c.outs, &c.blocks, opts.resolution, &c.caps);
        Ok(Engine {
            resolution: opts.resolution,
            xin: vec![f64::NAN; c.inputs.len()],
            fz: vec![f64::NAN; c.inputs.iter().map(|v| v.terms.len()).sum()],
            mem: vec![f64::NAN; 2 * n_out],
            routes,
            workspaces,
            #[cfg(test)]
            caps: c.caps,
            input_names: c.input_names,
            output_names: c.output_names,
            inputs: c.inputs,
            outs: c.outs,
            blocks: c.blocks,
            gl: c.gl,
        })
    }

    /// Parses, validates and compiles the first function block of `src`.
    pub fn from_fcl(src: &str) -> Result<Engine, Vec<Diagnostic>> {
        Self::from_fcl_with(src, &EngineOptions::default())
    }

    /// Like [`Engine::from_fcl`], with options (block name, resolution).
    pub fn from_fcl_with(src: &str, opts: &EngineOptions) -> Result<Engine, Vec<Diagnostic>> {
        let (file, _warnings) = crate::load::load(src)?;
        let fb = match &opts.block {
            Some(name) => file
                .blocks
                .iter()
                .find(|b| &b.name == name)
                .ok_or_else(|| {
                    vec![Diagnostic::error(
                        format!("no FUNCTION_BLOCK named `{name}`"),
                        crate::model::Span::new(0, 0),
                    )]
                })?,
            None => file.blocks.first().ok_or_else(|| {
                vec![Diagnostic::error(
                    "the file has no FUNCTION_BLOCK",
                    crate::model::Span::new(0, 0),
                )]
            })?,
        };
        Engine::compile(fb, opts).map_err(|e| vec![Diagnostic::error(e.to_string(), fb.span)])
    }

    /// Input variable names, in declaration order (the order of `evaluate`'s inputs).
    pub fn input_names(&self) -> &[String] {
        &self.input_names
    }

    /// Output variable names, in declaration order (the order of `evaluate`'s outputs).
    pub fn output_names(&self) -> &[String] {
        &self.output_names
    }

    /// The index of input `name`.
    pub fn input_index(&self, name: &str) -> Option<usize> {
        self.input_names.iter().position(|n| n == name)
    }

    /// The index of output `name`.
    pub fn output_index(&self, name: &str) -> Option<usize> {
        self.output_names.iter().position(|n| n == name)
    }

    /// How output number `output` (as [`Engine::output_index`] numbers
    /// them) is defuzzified, and why that route was chosen; `None` for a
    /// bad index. The route is fixed when the engine is compiled.
    pub fn route_of(&self, output: usize) -> Option<(Route, &str)> {
        if output >= self.output_names.len() {
            return None;
        }
        self.routes.get(output).map(|(r, why)| (*r, why.as_str()))
    }

    /// The fuzzylite-compatible sampling resolution, if any.
    pub fn resolution(&self) -> Option<usize> {
        self.resolution
    }

    /// Evaluates once: `inputs` by input index, results into `outputs` by
    /// output index. Does not allocate.
    ///
    /// # Panics
    ///
    /// When `inputs.len()` or `outputs.len()` differ from the number of inputs
    /// or outputs.
    pub fn evaluate(&mut self, inputs: &[f64], outputs: &mut [f64]) {
        assert_eq!(
            inputs.len(),
            self.inputs.len(),
            "Engine::evaluate: expected {} inputs",
            self.inputs.len()
        );
        assert_eq!(
            outputs.len(),
            self.output_names.len(),
            "Engine::evaluate: expected {} outputs",
            self.output_names.len()
        );
        for (i, &v) in inputs.iter().enumerate() {
            self.xin[i] = match self.inputs[i].lock {
                Some((lo, hi)) => bound(v, lo, hi),
                None => v,
            };
        }
        for o in &mut self.outs {
            o.acts.clear();
            o.deg.fill(0.0);
        }
        let n = self.outs.len();
        // Fuzzify every input term once (fuzzylite's formulas and tolerance).
        let vars = Vars {
            inputs: &self.xin,
            outputs: &self.mem[..n],
        };
        let mut slot = 0;
        let mut nonzero = 0u64;
        for (i, v) in self.inputs.iter().enumerate() {
            for t in &v.terms {
                let mu = t.eval(self.xin[i], MACHEPS, vars);
                self.fz[slot] = mu;
                if mu != 0.0 && slot < 64 {
                    nonzero |= 1u64 << slot;
                }
                slot += 1;
            }
        }
        for b in &self.blocks {
            if b.enabled {
                firing::fire_block(b, &self.fz, nonzero, &mut self.outs);
            }
        }
        for k in 0..n {
            let o = &self.outs[k];
            if !o.enabled {
                continue;
            }
            let (vals, prevs) = self.mem.split_at_mut(n);
            if vals[k].is_finite() {
                prevs[k] = vals[k];
            }
            let result = if o.acts.is_empty() {
                if o.lock_previous && !prevs[k].is_nan() {
                    prevs[k]
                } else {
                    o.default
                }
            } else {
                let vars = Vars {
                    inputs: &self.xin,
                    outputs: vals,
                };
                defuzz::defuzzify(o, vars, &mut self.workspaces[k], &self.gl)
            };
            vals[k] = if o.lock_range {
                bound(result, o.lo, o.hi)
            } else {
                result
            };
        }
        outputs.copy_from_slice(&self.mem[..self.output_names.len()]);
    }

    /// Evaluates with inputs given by name; returns `(output name, value)` in
    /// output order. Every input must be given (a name given twice takes its
    /// last value). Allocates the result; use [`Engine::evaluate`] in loops.
    pub fn evaluate_named(
        &mut self,
        inputs: &[(&str, f64)],
    ) -> Result<Vec<(String, f64)>, EngineError> {
        let mut xs = vec![f64::NAN; self.input_names.len()];
        let mut seen = vec![false; xs.len()];
        for &(name, v) in inputs {
            let i = self
                .input_index(name)
                .ok_or_else(|| EngineError::UnknownInput(name.to_string()))?;
            xs[i] = v;
            seen[i] = true;
        }
        if let Some(i) = seen.iter().position(|s| !s) {
            return Err(EngineError::MissingInput(self.input_names[i].clone()));
        }
        let mut out = vec![0.0; self.output_names.len()];
        self.evaluate(&xs, &mut out);
        Ok(self.output_names.iter().cloned().zip(out).collect())
    }

    /// Forgets the NC memory (every value becomes NaN), as after compiling.
    pub fn reset(&mut self) {
        self.mem.fill(f64::NAN);
    }

    /// The state that `NC` depends on, for saving and restoring (e.g. FMU
    /// state): for each defuzzified variable (outputs in order, then locals
    /// with a DEFUZZIFY block) its current value, followed by the same
    /// variables' last finite values.
    pub fn memory(&self) -> &[f64] {
        &self.mem
    }

    /// Restores a state obtained from [`Engine::memory`].
    pub fn set_memory(&mut self, m: &[f64]) -> Result<(), EngineError> {
        if m.len() != self.mem.len() {
            return Err(EngineError::MemoryLength {
                expected: self.mem.len(),
                got: m.len(),
            });
        }
        self.mem.copy_from_slice(m);
        Ok(())
    }

    /// The membership degree at `x` of term number `term` (in declaration order)
    /// of input number `input`, for plots. Input-dependent terms (Linear,
    /// Function) see the inputs of the last evaluation. `None` for a bad index.
    pub fn input_term_degree(&self, input: usize, term: usize, x: f64) -> Option<f64> {
        let mf = self.inputs.get(input)?.terms.get(term)?;
        Some(mf.eval(x, 0.0, self.plot_vars()))
    }

    /// Like [`Engine::input_term_degree`], for term number `term` of output
    /// number `output` (as [`Engine::output_index`] numbers them).
    pub fn output_term_degree(&self, output: usize, term: usize, x: f64) -> Option<f64> {
        let mf = self.outs.get(output)?.terms.get(term)?;
        Some(mf.eval(x, 0.0, self.plot_vars()))
    }

    fn plot_vars(&self) -> Vars<'_> {
        Vars {
            inputs: &self.xin,
            outputs: &self.mem[..self.outs.len()],
        }
    }
}

/// Per defuzzified variable: the route the plan chooses, why, and its
/// workspace.
fn plan_routes(
    outs: &[OutVar],
    blocks: &[CBlock],
    resolution: Option<usize>,
    caps: &ScratchCaps,
) -> (Vec<(Route, String)>, Vec<Workspace>) {
    let mut routes = Vec::with_capacity(outs.len());
    let mut workspaces = Vec::with_capacity(outs.len());
    for (k, o) in outs.iter().enumerate() {
        let acts = plan::ActSet::of(blocks, k);
        let (route, why) = plan::choose(o, acts, resolution);
        workspaces.push(Workspace::new(o, route, acts, caps));
        routes.push((route, why));
    }
    (routes, workspaces)
}

#[cfg(test)]
impl Engine {
    /// Plans the routes again, after a test changed the compiled tables.
    fn replan(&mut self) {
        let (routes, workspaces) =
            plan_routes(&self.outs, &self.blocks, self.resolution, &self.caps);
        self.routes = routes;
        self.workspaces = workspaces;
    }
}

/// fuzzylite `Op::bound`: NaN passes through.
fn bound(x: f64, lo: f64, hi: f64) -> f64 {
    if x > hi {
        hi
    } else if x < lo {
        lo
    } else {
        x
    }
}

#[cfg(test)]
mod tests;

//! Semantic checks on a parsed [`crate::model::FclFile`]: errors and warnings.
//!
//! Errors: an undefined variable or term, a duplicate name or rule number, a
//! conclusion on an input, `RANGE` with lo ≥ hi, membership parameters that make
//! no sense, a weight outside [0, 1], an output whose universe is unbounded, an
//! empty rule block. Warnings: an unused term or input, an output no rule
//! concludes, AND/OR that are not a De Morgan pair, a term outside its RANGE.

use crate::diag::Diagnostic;
use crate::model::{
    Antecedent, DefuzzMethod, FclFile, FnExpr, FunctionBlock, Membership, RuleBlock, Span, Term,
    VarKind, Variable,
};
use crate::names::operators;
use crate::names::shapes::{row, shown as num};
use crate::names::suggest::did_you_mean;
use std::collections::{HashMap, HashSet};
use std::hash::{BuildHasherDefault, Hasher};

/// FNV-1a: the keys are short names from the file, and SipHash's resistance to
/// chosen collisions buys nothing here (it was a quarter of validation time on
/// a 10,000-rule file).
struct Fnv(u64);

impl Default for Fnv {
    fn default() -> Self {
        Fnv(0xcbf2_9ce4_8422_2325)
    }
}

impl Hasher for Fnv {
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0 ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3);
        }
    }

    fn finish(&self) -> u64 {
        self.0
    }
}

type Map<K, V> = HashMap<K, V, BuildHasherDefault<Fnv>>;
type Set<K> = HashSet<K, BuildHasherDefault<Fnv>>;

/// Every semantic error and warning in `file`, in source order.
pub fn validate(file: &FclFile) -> Vec<Diagnostic> {
    let mut out = Vec::new();
    let mut names: Set<&str> = Set::default();
    for fb in &file.blocks {
        if !fb.name.is_empty() && !names.insert(fb.name.as_str()) {
            out.push(Diagnostic::error(
                format!("duplicate FUNCTION_BLOCK `{}`", fb.name),
                fb.span,
            ));
        }
        block(fb, &mut out);
    }
    out.sort_by_key(|d| d.span.start);
    out
}

/// The universe an output is defuzzified over: its RANGE, or else the span of
/// its terms as jFuzzyLogic estimates it (a Gaussian reaches mean ± 4σ, a bell
/// centre ± 999^(1/2s)·w, a sigmoid inflection ± 9/|slope|). `None` when neither
/// gives finite bounds (e.g. a fuzzylite Ramp or Concave with no RANGE).
pub fn universe(v: &Variable) -> Option<(f64, f64)> {
    if let Some((lo, hi)) = v.range {
        return (lo.is_finite() && hi.is_finite() && lo < hi).then_some((lo, hi));
    }
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for t in &v.terms {
        let (a, b) = estimated_support(&t.mf)?;
        lo = lo.min(a);
        hi = hi.max(b);
    }
    (lo.is_finite() && hi.is_finite() && lo < hi).then_some((lo, hi))
}

/// Where a membership function is (practically) non-zero, as jFuzzyLogic
/// estimates it; `None` for shapes it has no estimate for.
fn estimated_support(mf: &Membership) -> Option<(f64, f64)> {
    support(mf).or_else(|| (row(mf.kind()).facts.estimate)(&mf.params()))
}

/// The closed interval outside which a membership function is 0 (or, for point
/// lists, the span of the points); `None` when it reaches infinity.
fn support(mf: &Membership) -> Option<(f64, f64)> {
    (row(mf.kind()).facts.support)(&mf.params())
}

/// Where a membership function is largest (a point or an interval), for the
/// "term outside its RANGE" warning; `None` for shapes without a natural peak.
fn core(t: &Term) -> Option<(f64, f64)> {
    (row(t.mf.kind()).facts.core)(&t.mf.params())
}

fn block(fb: &FunctionBlock, out: &mut Vec<Diagnostic>) {
    let mut vars: Map<&str, &Variable> = Map::default();
    for v in &fb.variables {
        if vars.contains_key(v.name.as_str()) {
            out.push(Diagnostic::error(
                format!("variable `{}` is declared twice", v.name),
                v.span,
            ));
        } else {
            vars.insert(v.name.as_str(), v);
        }
    }
    let inputs = fb.inputs().count();
    let mut used = Usage::default();
    for v in &fb.variables {
        variable(v, &vars, inputs, &mut used.vars, out);
    }

    let mut rb_names: Set<&str> = Set::default();
    for rb in &fb.rule_blocks {
        if !rb.name.is_empty() && !rb_names.insert(rb.name.as_str()) {
            out.push(Diagnostic::error(
                format!("duplicate RULEBLOCK `{}`", rb.name),
                rb.span,
            ));
        }
        rule_block(rb, &vars, &mut used, out);
    }
    unused(fb, &used, out);
}

/// What the rules of a function block use and conclude.
#[derive(Default)]
struct Usage<'m> {
    /// `(variable, term)` pairs used in antecedents or conclusions.
    terms: Set<(&'m str, &'m str)>,
    /// Variables used in antecedents (or in FUNCTION terms).
    vars: Set<&'m str>,
    /// Variables concluded by some rule.
    concluded: Set<&'m str>,
}

/// The checks of one rule block and its rules.
fn rule_block<'m>(
    rb: &'m RuleBlock,
    vars: &Map<&'m str, &'m Variable>,
    used: &mut Usage<'m>,
    out: &mut Vec<Diagnostic>,
) {
    if rb.rules.is_empty() {
        out.push(Diagnostic::error(
            format!("{} has no rules", rule_block_name(&rb.name)),
            rb.span,
        ));
    }
    if let (Some(and), Some(or)) = (rb.and, rb.or) {
        let dual = operators::dual(and);
        if dual != or {
            let and = operators::word(operators::TNORMS, and);
            let (or, dual) = (
                operators::word(operators::SNORMS, or),
                operators::word(operators::SNORMS, dual),
            );
            out.push(Diagnostic::warning(
                format!(
                    "AND : {and} and OR : {or} are not a De Morgan pair ({and} goes with {dual})"
                ),
                rb.span,
            ));
        }
    }
    let mut labels: Set<&str> = Set::default();
    for rule in &rb.rules {
        let what = rule_name(rule);
        if let Some(l) = &rule.label {
            if !labels.insert(l.as_str()) {
                out.push(Diagnostic::error(
                    format!("duplicate rule number {l} in {}", rule_block_name(&rb.name)),
                    rule.span,
                ));
            }
        }
        if let Some(w) = rule.weight {
            weight(w, &what, rule.span, out);
        }
        antecedent(&rule.antecedent, vars, &mut used.terms, &mut used.vars, out);
        for c in &rule.conclusions {
            if let Some(w) = c.weight {
                weight(w, &what, rule.span, out);
            }
            let Some(v) = vars.get(c.var.as_str()) else {
                out.push(undefined_variable(&c.var, c.var_span, vars));
                continue;
            };
            if v.kind == VarKind::Input {
                out.push(Diagnostic::error(
                    format!(
                        "`{}` is an input: a conclusion must name an output or a VAR",
                        c.var
                    ),
                    c.var_span,
                ));
                continue;
            }
            used.concluded.insert(v.name.as_str());
            if v.term(&c.term).is_none() {
                out.push(undefined_term(v, &c.term, c.term_span));
            } else {
                used.terms.insert((v.name.as_str(), c.term.as_str()));
            }
        }
    }
}

/// Warnings for inputs, outputs and terms that no rule uses.
fn unused(fb: &FunctionBlock, used: &Usage, out: &mut Vec<Diagnostic>) {
    let sugeno_inputs = fb
        .variables
        .iter()
        .flat_map(|v| &v.terms)
        .any(|t| matches!(t.mf, Membership::Linear(_)));
    for v in &fb.variables {
        match v.kind {
            VarKind::Input => {
                if !used.vars.contains(v.name.as_str()) && !sugeno_inputs {
                    out.push(Diagnostic::warning(
                        format!("input `{}` is never used in a rule", v.name),
                        v.span,
                    ));
                }
            }
            VarKind::Output => {
                if !used.concluded.contains(v.name.as_str()) {
                    out.push(Diagnostic::warning(
                        format!("no rule concludes output `{}`", v.name),
                        v.span,
                    ));
                }
            }
            VarKind::Local => {}
        }
        for t in &v.terms {
            if !used.terms.contains(&(v.name.as_str(), t.name.as_str()))
                && used_or_concluded(v, &used.vars, &used.concluded)
            {
                out.push(Diagnostic::warning(
                    format!("term `{}` of `{}` is never used", t.name, v.name),
                    t.span,
                ));
            }
        }
    }
}

/// Unused-term warnings only make sense for a variable the rules talk about.
fn used_or_concluded(v: &Variable, used: &Set<&str>, concluded: &Set<&str>) -> bool {
    used.contains(v.name.as_str()) || concluded.contains(v.name.as_str())
}

fn rule_block_name(name: &str) -> String {
    if name.is_empty() {
        "the RULEBLOCK".to_string()
    } else {
        format!("RULEBLOCK `{name}`")
    }
}

fn rule_name(rule: &crate::model::Rule) -> String {
    match &rule.label {
        Some(l) => format!("rule {l}"),
        None => "the rule".to_string(),
    }
}

fn weight(w: f64, what: &str, span: Span, out: &mut Vec<Diagnostic>) {
    if !(0.0..=1.0).contains(&w) {
        out.push(Diagnostic::error(
            format!("{what}: weight {} is outside [0, 1]", num(w)),
            span,
        ));
    }
}

fn antecedent<'m>(
    a: &'m Antecedent,
    vars: &Map<&str, &'m Variable>,
    used_terms: &mut Set<(&'m str, &'m str)>,
    used_vars: &mut Set<&'m str>,
    out: &mut Vec<Diagnostic>,
) {
    match a {
        Antecedent::Is(p) => {
            let Some(v) = vars.get(p.var.as_str()) else {
                if !p.var.is_empty() {
                    out.push(undefined_variable(&p.var, p.var_span, vars));
                }
                return;
            };
            used_vars.insert(v.name.as_str());
            if p.term.is_empty() && p.hedges.last() == Some(&crate::model::Hedge::Any) {
                return;
            }
            if v.term(&p.term).is_none() {
                out.push(undefined_term(v, &p.term, p.term_span));
            } else {
                used_terms.insert((v.name.as_str(), p.term.as_str()));
            }
        }
        Antecedent::Not(x) => antecedent(x, vars, used_terms, used_vars, out),
        Antecedent::And(x, y) | Antecedent::Or(x, y) => {
            antecedent(x, vars, used_terms, used_vars, out);
            antecedent(y, vars, used_terms, used_vars, out);
        }
    }
}

fn undefined_variable(name: &str, span: Span, vars: &Map<&str, &Variable>) -> Diagnostic {
    let mut known: Vec<&str> = vars.keys().copied().collect();
    known.sort_unstable();
    let hint = did_you_mean(name, &known);
    Diagnostic::error(format!("undefined variable `{name}`{hint}"), span)
}

fn undefined_term(v: &Variable, term: &str, span: Span) -> Diagnostic {
    let known: Vec<&str> = v.terms.iter().map(|t| t.name.as_str()).collect();
    let hint = did_you_mean(term, &known);
    let msg = if known.is_empty() {
        format!("undefined term `{term}`: `{}` has no terms", v.name)
    } else {
        format!("undefined term `{term}` of `{}`{hint}", v.name)
    };
    Diagnostic::error(msg, span)
}

fn variable<'m>(
    v: &'m Variable,
    vars: &Map<&str, &'m Variable>,
    inputs: usize,
    used_vars: &mut Set<&'m str>,
    out: &mut Vec<Diagnostic>,
) {
    let range_span = v.range_span.unwrap_or(v.span);
    if let Some((lo, hi)) = v.range {
        if lo.is_nan() || hi.is_nan() {
            out.push(Diagnostic::error(
                format!("RANGE of `{}` is not a number", v.name),
                range_span,
            ));
        } else if lo >= hi {
            out.push(Diagnostic::error(
                format!(
                    "RANGE of `{}` is empty: {} ≥ {} (lo must be below hi)",
                    v.name,
                    num(lo),
                    num(hi)
                ),
                range_span,
            ));
        }
    }
    let mut seen: Set<&str> = Set::default();
    for t in &v.terms {
        if !seen.insert(t.name.as_str()) {
            out.push(Diagnostic::error(
                format!("term `{}` of `{}` is defined twice", t.name, v.name),
                t.span,
            ));
        }
        if let Some(msg) = membership_problem(t, inputs) {
            out.push(Diagnostic::error(
                format!("term `{}` of `{}`: {msg}", t.name, v.name),
                t.span,
            ));
        } else if let (Some((lo, hi)), Some((a, b))) = (v.range, core(t)) {
            let tol = 1e-9 * (hi - lo).abs().max(1.0);
            if lo < hi && (b < lo - tol || a > hi + tol) {
                out.push(Diagnostic::warning(
                    format!(
                        "term `{}` of `{}` peaks outside its RANGE ({} .. {})",
                        t.name,
                        v.name,
                        num(lo),
                        num(hi)
                    ),
                    t.span,
                ));
            }
        }
        if let Membership::Function { expr, .. } = &t.mf {
            function_vars(expr, t, vars, used_vars, out);
        }
    }
    if v.kind != VarKind::Input && v.defuzzify.is_some() {
        unbounded(v, out);
    }
}

fn unbounded(v: &Variable, out: &mut Vec<Diagnostic>) {
    let method = v.defuzzify.as_ref().and_then(|d| d.method);
    let integral = !matches!(
        method,
        Some(DefuzzMethod::Cogs | DefuzzMethod::WeightedAverage | DefuzzMethod::WeightedSum)
    );
    if let Some((lo, hi)) = v.range {
        if lo.is_infinite() || hi.is_infinite() {
            out.push(Diagnostic::error(
                format!(
                    "output `{}` has an unbounded universe: RANGE := ({} .. {})",
                    v.name,
                    num(lo),
                    num(hi)
                ),
                v.range_span.unwrap_or(v.span),
            ));
        }
        return;
    }
    if !integral || v.terms.is_empty() {
        return;
    }
    if let Some(t) = v.terms.iter().find(|t| estimated_support(&t.mf).is_none()) {
        out.push(
            Diagnostic::error(
                format!(
                    "output `{}` has an unbounded universe: no RANGE, and term `{}` extends to infinity",
                    v.name, t.name
                ),
                v.span,
            )
            .with_note(format!("add RANGE := (lo .. hi); to DEFUZZIFY {}", v.name)),
        );
    } else if v.terms.iter().any(|t| support(&t.mf).is_none()) {
        if let Some((lo, hi)) = universe(v) {
            out.push(Diagnostic::warning(
                format!(
                    "output `{}` has no RANGE: its universe is cut to ({} .. {}) where its terms \
                     fade out, as jFuzzyLogic does",
                    v.name,
                    num(lo),
                    num(hi)
                ),
                v.span,
            ));
        }
    }
}

fn function_vars<'m>(
    e: &FnExpr,
    t: &Term,
    vars: &Map<&str, &'m Variable>,
    used_vars: &mut Set<&'m str>,
    out: &mut Vec<Diagnostic>,
) {
    match e {
        FnExpr::Number(_) => {}
        FnExpr::Var(name) => match vars.get(name.as_str()) {
            Some(v) => {
                used_vars.insert(v.name.as_str());
            }
            None => {
                let mut d = undefined_variable(name, t.span, vars);
                d.message = format!("term `{}`: {}", t.name, d.message);
                out.push(d);
            }
        },
        FnExpr::Neg(x) => function_vars(x, t, vars, used_vars, out),
        FnExpr::Binary(_, x, y) => {
            function_vars(x, t, vars, used_vars, out);
            function_vars(y, t, vars, used_vars, out);
        }
        FnExpr::Call(_, args) => {
            for a in args {
                function_vars(a, t, vars, used_vars, out);
            }
        }
    }
}

/// Why the parameters of `t` make no sense, if they do not.
fn membership_problem(t: &Term, inputs: usize) -> Option<String> {
    let h = t.height;
    if !(0.0..=1.0).contains(&h) {
        return Some(format!("height {} is outside [0, 1]", num(h)));
    }
    let params: Vec<f64> = t.mf.params();
    if !params.iter().all(|x| x.is_finite()) {
        return Some("a parameter is not a finite number".to_string());
    }
    (row(t.mf.kind()).facts.problem)(&params, inputs)
}

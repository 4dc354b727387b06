//! The fuzzylite-dialect writer: what fuzzylite 6's `FclImporter` reads.
//!
//! fuzzylite reads FCL line by line, so every statement gets its own line. Its
//! rules use lower-case `if`/`then`/`and`/`or`/`is`/`with`, join conclusions with
//! `and` and carry one weight at their end; `ACCU` lives in `DEFUZZIFY`; comments
//! are `//`. The mapping is exact:
//!
//! * a point list is a fuzzylite `Discrete` written as pairs, which fuzzylite
//!   evaluates the same way (linear in between, flat beyond the ends);
//! * a singleton of an output defuzzified by a weighted method is a `Constant`;
//! * `ACCU` written in a rule block goes to every output that block concludes;
//! * what the file leaves to defaults is written out with the engine's defaults
//!   (fuzzylite has none): `AND : MIN`, `OR : MAX`, `ACT : MIN`; `ACCU` is the
//!   output's own, else that of the first rule block concluding it, else `MAX`;
//!   `METHOD` is a weighted average when every term is a singleton or a Sugeno
//!   term, else `COG`;
//! * an output without `RANGE` gets the universe it is defuzzified over
//!   ([`crate::validate::universe`]);
//! * a `NOT (…)` around a compound antecedent (which fuzzylite would silently
//!   drop) is pushed down to the propositions by De Morgan's law, which requires
//!   the block's AND and OR to be dual (MIN/MAX, PROD/ASUM, …); a single `NOT`
//!   under MIN/MAX is bit-identical, anything else equal up to rounding;
//! * per-conclusion weights become rule weights, splitting a rule into adjacent
//!   rules when its conclusions have different weights (each output still sees its
//!   contributions in the same order). One edge differs: fuzzylite fires a rule
//!   when `weight × degree` exceeds its 1e-6 tolerance, while the engine tests the
//!   rule's degree before it applies a conclusion's own weight, so a conclusion
//!   whose weighted degree is at most 1e-6 counts as fired only in the engine.
//!
//! What has no exact fuzzylite counterpart is an error with a span: local
//! variables, several function blocks, `OPTION` blocks, jFuzzyLogic weighted
//! singletons, a singleton outside a weighted output, an output whose terms do
//! not bound it and that has no RANGE, a `NOT (…)` under non-dual operators, a
//! rule with both a rule weight and conclusion weights, conclusion weights in a
//! rule whose conclusions have hedges, and names fuzzylite reserves.

use super::comments::{Anchor, Placement, Setting, VarKindKey};
use super::iec::header;
use super::number::{number, shape_text, with_height};
use super::writer::{CommentStyle, Writer};
use crate::diag::Diagnostic;
use crate::model::{
    Activation, Antecedent, BinOp, Conclusion, DefuzzMethod, FclFile, FnExpr, FunctionBlock,
    Membership, Rule, RuleBlock, SNorm, Span, TNorm, Term, VarKind, Variable,
};
use crate::names::builtins::FUZZYLITE_FUNCTIONS;
use crate::names::operators::{self, fuzzylite_word, word};

/// Words fuzzylite's rule parser treats as keywords or hedges.
const RESERVED: [&str; 12] = [
    "if",
    "then",
    "and",
    "or",
    "is",
    "with",
    "not",
    "very",
    "somewhat",
    "extremely",
    "seldom",
    "any",
];

/// A construct fuzzylite cannot express exactly (reported at its span).
#[derive(Debug, thiserror::Error)]
enum Unwritable {
    #[error("fuzzylite cannot scale the term `{0}` by a height")]
    Height(String),
    #[error("fuzzylite has no singleton term; `{0}` could only be a Constant of a COGS output")]
    Singleton(String),
    #[error("fuzzylite has no weighted singletons (SINGLETONS) for `{0}`")]
    Singletons(String),
    #[error("fuzzylite has no shape for the term `{0}`")]
    Shape(String),
    #[error("fuzzylite's Function cannot hold the number {}", number(*.0))]
    NonFinite(f64),
    #[error("fuzzylite's Function has no function `{0}`")]
    Function(String),
    #[error("fuzzylite cannot read the rule label `{0}`")]
    Label(String),
    #[error("fuzzylite cannot weigh a single conclusion of a rule whose conclusions have hedges")]
    WeightedHedges,
    #[error("this rule has both a rule weight and a conclusion weight; fuzzylite has one weight per rule")]
    TwoWeights,
    #[error("fuzzylite drops a rule with NOT (…) around AND/OR; it can only be rewritten by De Morgan's law when the block's AND and OR are dual (MIN/MAX, PROD/ASUM, …)")]
    NotAroundNonDual,
}

pub(super) fn write(file: &FclFile, src: Option<&str>) -> Result<String, Vec<Diagnostic>> {
    let mut errors = Vec::new();
    let Some(fb) = file.blocks.first() else {
        return Err(vec![Diagnostic::error(
            "the file has no FUNCTION_BLOCK to write for fuzzylite",
            Span::default(),
        )]);
    };
    for extra in &file.blocks[1..] {
        errors.push(Diagnostic::error(
            "fuzzylite reads only the first FUNCTION_BLOCK of a file",
            extra.span,
        ));
    }
    let mut w = Writer::new(Placement::new(file, src), CommentStyle::SlashSlash, "  ");
    write_block(&mut w, fb, &mut errors);
    if errors.is_empty() {
        Ok(w.finish())
    } else {
        Err(errors)
    }
}

fn write_block(w: &mut Writer, fb: &FunctionBlock, errors: &mut Vec<Diagnostic>) {
    check_names(fb, errors);
    for option in &fb.options {
        errors.push(Diagnostic::error(
            "fuzzylite has no OPTION blocks; remove it to export for fuzzylite",
            option.span,
        ));
    }
    for var in fb.variables.iter().filter(|v| v.kind == VarKind::Local) {
        errors.push(Diagnostic::error(
            format!(
                "fuzzylite has no local variables (VAR); declare `{}` in VAR_OUTPUT to chain through it",
                var.name
            ),
            var.span,
        ));
    }

    w.line(
        0,
        &header("FUNCTION_BLOCK", &fb.name),
        Some(Anchor::Block(0)),
    );
    for (kind, keyword) in [
        (VarKind::Input, "VAR_INPUT"),
        (VarKind::Output, "VAR_OUTPUT"),
    ] {
        let section = Anchor::Section(0, VarKindKey::from(kind));
        let mut vars = fb
            .variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.kind == kind)
            .peekable();
        if vars.peek().is_none() {
            continue;
        }
        w.blank();
        w.line(0, keyword, Some(section));
        for (v, var) in vars {
            w.line(
                1,
                &format!("{}: REAL;", var.name),
                Some(Anchor::VarDecl(0, v)),
            );
        }
        w.close(0, 1, "END_VAR", section);
    }
    for (v, var) in fb.variables.iter().enumerate() {
        if var.kind == VarKind::Input {
            w.blank();
            write_fuzzify(w, v, var, errors);
        }
    }
    for (v, var) in fb.variables.iter().enumerate() {
        if var.kind == VarKind::Output {
            w.blank();
            write_defuzzify(w, fb, v, var, errors);
        }
    }
    for (r, rb) in fb.rule_blocks.iter().enumerate() {
        w.blank();
        write_rule_block(w, fb, r, rb, errors);
    }
    w.blank();
    w.close(0, 0, "END_FUNCTION_BLOCK", Anchor::Block(0));
}

fn check_names(fb: &FunctionBlock, errors: &mut Vec<Diagnostic>) {
    let reserved = |name: &str| RESERVED.contains(&name);
    for var in &fb.variables {
        if reserved(&var.name) {
            errors.push(Diagnostic::error(
                format!(
                    "fuzzylite reads `{}` as a rule keyword; rename the variable",
                    var.name
                ),
                var.span,
            ));
        }
        for term in &var.terms {
            if reserved(&term.name) {
                errors.push(Diagnostic::error(
                    format!(
                        "fuzzylite reads `{}` as a rule keyword; rename the term",
                        term.name
                    ),
                    term.span,
                ));
            }
        }
    }
}

fn range_line(lo: f64, hi: f64) -> String {
    format!("RANGE := ({} .. {});", number(lo), number(hi))
}

fn write_fuzzify(w: &mut Writer, v: usize, var: &Variable, errors: &mut Vec<Diagnostic>) {
    let anchor = Anchor::VarBlock(0, v);
    let setting = |s| Some(Anchor::VarSetting(0, v, s));
    w.line(0, &format!("FUZZIFY {}", var.name), Some(anchor));
    if let Some((lo, hi)) = var.range {
        w.line(1, &range_line(lo, hi), setting(Setting::Range));
    }
    for (t, term) in var.terms.iter().enumerate() {
        match term_text(term, None) {
            Ok(text) => w.line(
                1,
                &format!("TERM {} := {text};", term.name),
                Some(Anchor::Term(0, v, t)),
            ),
            Err(e) => errors.push(Diagnostic::error(e.to_string(), term.span)),
        }
    }
    if var.lock_previous || var.lock_range {
        errors.push(Diagnostic::error(
            format!("fuzzylite cannot LOCK the input `{}`", var.name),
            var.block_span.unwrap_or(var.span),
        ));
    }
    if !var.enabled {
        w.line(1, "ENABLED : FALSE;", setting(Setting::Enabled));
    }
    w.close(0, 1, "END_FUZZIFY", anchor);
}

/// The accumulation of `var` as the engine applies it: its own `ACCU`, else the
/// `ACCU` of the first rule block concluding it that has one.
fn accumulation(fb: &FunctionBlock, var: &Variable) -> Option<SNorm> {
    let own = var.defuzzify.as_ref().and_then(|d| d.accu);
    own.or_else(|| {
        fb.rule_blocks
            .iter()
            .filter(|rb| {
                rb.rules
                    .iter()
                    .any(|r| r.conclusions.iter().any(|c| c.var == var.name))
            })
            .find_map(|rb| rb.accu)
    })
}

/// The defuzzifier of `var` as the engine applies it: its `METHOD`, else a
/// weighted average when every term is a singleton or a Sugeno term, else COG.
fn effective_method(var: &Variable) -> DefuzzMethod {
    if let Some(m) = var.defuzzify.as_ref().and_then(|d| d.method) {
        return m;
    }
    let sugeno = |t: &Term| {
        matches!(
            t.mf,
            Membership::Singleton(_)
                | Membership::Constant(_)
                | Membership::Linear(_)
                | Membership::Function { .. }
        )
    };
    if !var.terms.is_empty() && var.terms.iter().all(sugeno) {
        DefuzzMethod::WeightedAverage
    } else {
        DefuzzMethod::Cog
    }
}

fn is_weighted(method: DefuzzMethod) -> bool {
    matches!(
        method,
        DefuzzMethod::Cogs | DefuzzMethod::WeightedAverage | DefuzzMethod::WeightedSum
    )
}

fn write_defuzzify(
    w: &mut Writer,
    fb: &FunctionBlock,
    v: usize,
    var: &Variable,
    errors: &mut Vec<Diagnostic>,
) {
    let anchor = Anchor::VarBlock(0, v);
    let setting = |s| Some(Anchor::VarSetting(0, v, s));
    let where_ = var.block_span.unwrap_or(var.span);
    let method = effective_method(var);
    w.line(0, &format!("DEFUZZIFY {}", var.name), Some(anchor));
    // Without RANGE the model defuzzifies over the universe its terms span, which
    // fuzzylite must be told (its default, ±inf, makes COG NaN).
    match var.range.or_else(|| crate::validate::universe(var)) {
        Some((lo, hi)) => w.line(1, &range_line(lo, hi), setting(Setting::Range)),
        None if is_weighted(method) && !var.lock_range => {}
        None => errors.push(Diagnostic::error(
            format!(
                "fuzzylite needs a RANGE for the output `{}`: its terms do not bound it",
                var.name
            ),
            where_,
        )),
    }
    for (t, term) in var.terms.iter().enumerate() {
        match term_text(term, Some(method)) {
            Ok(text) => w.line(
                1,
                &format!("TERM {} := {text};", term.name),
                Some(Anchor::Term(0, v, t)),
            ),
            Err(e) => errors.push(Diagnostic::error(e.to_string(), term.span)),
        }
    }
    let method_name = fuzzylite_word(operators::METHODS, method);
    w.line(
        1,
        &format!("METHOD : {method_name};"),
        setting(Setting::Method),
    );
    // The engine aggregates with MAX when nothing names an ACCU; fuzzylite needs it
    // spelled out for the integral methods.
    let accu = accumulation(fb, var).or((!is_weighted(method)).then_some(SNorm::Max));
    if let Some(accu) = accu {
        // fuzzylite spells jFuzzyLogic's SUM by its class name.
        let name = fuzzylite_word(operators::SNORMS, accu);
        w.line(1, &format!("ACCU : {name};"), setting(Setting::Accu));
    }
    // LOCK before DEFAULT: fuzzylite's LOCK line resets the previous-value flag,
    // its DEFAULT line only adds to it.
    match (var.lock_previous, var.lock_range) {
        (true, true) => w.line(1, "LOCK : PREVIOUS | RANGE;", setting(Setting::Lock)),
        (true, false) => w.line(1, "LOCK : PREVIOUS;", setting(Setting::Lock)),
        (false, true) => w.line(1, "LOCK : RANGE;", setting(Setting::Lock)),
        (false, false) => {}
    }
    let default = var
        .defuzzify
        .as_ref()
        .map(|d| d.default)
        .unwrap_or_default();
    let nc = if default.keep_previous { " | NC" } else { "" };
    w.line(
        1,
        &format!("DEFAULT := {}{nc};", number(default.value)),
        setting(Setting::Default),
    );
    if !var.enabled {
        w.line(1, "ENABLED : FALSE;", setting(Setting::Enabled));
    }
    w.close(0, 1, "END_DEFUZZIFY", anchor);
}

/// The text after `:=` of a term, for an input (`method` is `None`) or an output.
fn term_text(term: &Term, method: Option<DefuzzMethod>) -> Result<String, Unwritable> {
    let name = &term.name;
    let supports_height = !matches!(
        term.mf,
        Membership::Singleton(_)
            | Membership::Constant(_)
            | Membership::Linear(_)
            | Membership::Function { .. }
    );
    if term.height != 1.0 && !supports_height {
        return Err(Unwritable::Height(name.clone()));
    }
    let text = match &term.mf {
        Membership::Points(points) => points
            .iter()
            .map(|&(x, y)| format!("({}, {})", number(x), number(y)))
            .collect::<Vec<_>>()
            .join(" "),
        Membership::Singleton(x) => match method {
            Some(m) if is_weighted(m) => number(*x),
            _ => return Err(Unwritable::Singleton(name.clone())),
        },
        Membership::Singletons(_) => return Err(Unwritable::Singletons(name.clone())),
        Membership::Function { expr, .. } => {
            let mut out = String::from("Function ");
            function_expr(expr, &mut out)?;
            out
        }
        Membership::Constant(value) => number(*value),
        mf => {
            let Some((class, params)) = mf.fuzzylite_form() else {
                return Err(Unwritable::Shape(name.clone()));
            };
            return Ok(shape_text(class, &params, term.height));
        }
    };
    Ok(with_height(text, term.height))
}

/// Writes an expression the way fuzzylite's `Function` parses it: every compound
/// operand in parentheses, no unary minus (`0-x`), numbers in plain notation.
fn function_expr(e: &FnExpr, out: &mut String) -> Result<(), Unwritable> {
    let operand = |e: &FnExpr, out: &mut String| -> Result<(), Unwritable> {
        if matches!(e, FnExpr::Binary(..)) {
            out.push('(');
            function_expr(e, out)?;
            out.push(')');
            Ok(())
        } else {
            function_expr(e, out)
        }
    };
    match e {
        FnExpr::Number(x) => {
            if !x.is_finite() {
                return Err(Unwritable::NonFinite(*x));
            }
            if x.is_sign_negative() {
                out.push_str(&format!("(0-{})", -x));
            } else {
                out.push_str(&format!("{x}"));
            }
        }
        FnExpr::Var(name) => out.push_str(name),
        FnExpr::Neg(inner) => {
            out.push_str("(0-");
            operand(inner, out)?;
            out.push(')');
        }
        FnExpr::Binary(op, l, r) => {
            operand(l, out)?;
            out.push(match op {
                BinOp::Add => '+',
                BinOp::Sub => '-',
                BinOp::Mul => '*',
                BinOp::Div => '/',
                BinOp::Pow => '^',
                BinOp::Rem => '%',
            });
            operand(r, out)?;
        }
        FnExpr::Call(name, args) => {
            // The model's names are canonical: `ln` is fuzzylite's natural `log`.
            let lower = match name.to_ascii_lowercase().as_str() {
                "ln" => "log".to_string(),
                other => other.to_string(),
            };
            if !FUZZYLITE_FUNCTIONS.contains(&lower.as_str()) {
                return Err(Unwritable::Function(name.clone()));
            }
            out.push_str(&lower);
            out.push('(');
            for (i, arg) in args.iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                function_expr(arg, out)?;
            }
            out.push(')');
        }
    }
    Ok(())
}

fn write_rule_block(
    w: &mut Writer,
    fb: &FunctionBlock,
    r: usize,
    rb: &RuleBlock,
    errors: &mut Vec<Diagnostic>,
) {
    let anchor = Anchor::RuleBlock(0, r);
    let setting = |s| Some(Anchor::RuleSetting(0, r, s));
    w.line(0, &header("RULEBLOCK", &rb.name), Some(anchor));
    // fuzzylite has no default operators; the engine's are MIN, MAX and MIN.
    let ops = Operators::of(rb);
    let compound = rb.rules.iter().any(|r| has_operator(&r.antecedent));
    if rb.and.is_some() || compound {
        let line = format!("AND : {};", word(operators::TNORMS, ops.and));
        w.line(1, &line, setting(Setting::And));
    }
    if rb.or.is_some() || compound {
        let line = format!("OR : {};", word(operators::SNORMS, ops.or));
        w.line(1, &line, setting(Setting::Or));
    }
    let concludes_by_area = rb.rules.iter().flat_map(|r| &r.conclusions).any(|c| {
        fb.variable(&c.var)
            .is_some_and(|v| !is_weighted(effective_method(v)))
    });
    if rb.act.is_some() || concludes_by_area {
        let line = format!("ACT : {};", word(operators::ACTIVATIONS, ops.act));
        w.line(1, &line, setting(Setting::Act));
    }
    if !rb.enabled {
        w.line(1, "ENABLED : FALSE;", setting(Setting::Enabled));
    }
    for (k, rule) in rb.rules.iter().enumerate() {
        match rule_lines(ops, rule, k) {
            Ok(lines) => {
                for (i, line) in lines.iter().enumerate() {
                    let anchor = (i == 0).then_some(Anchor::Rule(0, r, k));
                    w.line(1, line, anchor);
                }
            }
            Err(e) => errors.push(Diagnostic::error(e.to_string(), rule.span)),
        }
    }
    w.close(0, 1, "END_RULEBLOCK", anchor);
}

/// Whether `a` contains an AND or an OR.
fn has_operator(a: &Antecedent) -> bool {
    match a {
        Antecedent::Is(_) => false,
        Antecedent::Not(inner) => has_operator(inner),
        Antecedent::And(..) | Antecedent::Or(..) => true,
    }
}

/// A rule block's operators as the engine applies them.
#[derive(Debug, Clone, Copy)]
struct Operators {
    and: TNorm,
    or: SNorm,
    act: Activation,
}

impl Operators {
    fn of(rb: &RuleBlock) -> Operators {
        Operators {
            and: rb.and.unwrap_or(TNorm::Min),
            or: rb.or.unwrap_or(SNorm::Max),
            act: rb.act.unwrap_or(Activation::Min),
        }
    }
}

/// One or more fuzzylite rule lines for `rule`.
fn rule_lines(ops: Operators, rule: &Rule, k: usize) -> Result<Vec<String>, Unwritable> {
    let label = rule.label.clone().unwrap_or_else(|| (k + 1).to_string());
    if label.contains(':') {
        return Err(Unwritable::Label(label));
    }
    let mut text = String::new();
    lower_antecedent(&rule.antecedent, 0, ops, &mut text)?;
    // The engine weighs a conclusion after its hedges (h(w·μ)·wc, the hedges
    // carrying over to the next conclusions); fuzzylite's only weight comes
    // before them (h(wc·μ)).
    let scaled = rule
        .conclusions
        .iter()
        .any(|c| c.weight.is_some_and(|w| w != 1.0));
    if scaled && rule.conclusions.iter().any(|c| !c.hedges.is_empty()) {
        return Err(Unwritable::WeightedHedges);
    }
    let weight_of = |c: &Conclusion| -> Result<Option<f64>, Unwritable> {
        match (rule.weight, c.weight) {
            (w, None) => Ok(w),
            (None, w) => Ok(w),
            (Some(_), Some(_)) => Err(Unwritable::TwoWeights),
        }
    };
    // One fuzzylite rule per distinct weight, in order of first appearance.
    let mut groups: Vec<(Option<f64>, Vec<&Conclusion>)> = Vec::new();
    for c in &rule.conclusions {
        let weight = weight_of(c)?;
        match groups.iter_mut().find(|(w, _)| same_weight(*w, weight)) {
            Some((_, members)) => members.push(c),
            None => groups.push((weight, vec![c])),
        }
    }
    let mut lines = Vec::new();
    for (weight, members) in groups {
        let conclusions: Vec<String> = members.iter().map(|c| conclusion(c)).collect();
        let mut line = format!(
            "RULE {label} : if {text} then {}",
            conclusions.join(" and ")
        );
        if let Some(weight) = weight {
            line.push_str(" with ");
            line.push_str(&number(weight));
        }
        lines.push(line);
    }
    Ok(lines)
}

fn same_weight(a: Option<f64>, b: Option<f64>) -> bool {
    match (a, b) {
        (None, None) => true,
        (Some(x), Some(y)) => x.to_bits() == y.to_bits(),
        _ => false,
    }
}

fn conclusion(c: &Conclusion) -> String {
    let mut text = format!("{} is", c.var);
    for h in &c.hedges {
        text.push(' ');
        text.push_str(word(operators::HEDGES, *h));
    }
    text.push(' ');
    text.push_str(&c.term);
    text
}

/// Writes `a` with `negations` pending `not`s pushed down to its propositions.
fn lower_antecedent(
    a: &Antecedent,
    negations: usize,
    ops: Operators,
    out: &mut String,
) -> Result<(), Unwritable> {
    match a {
        Antecedent::Is(p) => {
            out.push_str(&p.var);
            out.push_str(" is");
            let nots = negations + usize::from(p.negated);
            for _ in 0..nots {
                out.push_str(" not");
            }
            for h in &p.hedges {
                out.push(' ');
                out.push_str(word(operators::HEDGES, *h));
            }
            if !p.term.is_empty() {
                out.push(' ');
                out.push_str(&p.term);
            }
            Ok(())
        }
        Antecedent::Not(inner) => lower_antecedent(inner, negations + 1, ops, out),
        Antecedent::And(l, r) | Antecedent::Or(l, r) => {
            let is_and = matches!(a, Antecedent::And(..));
            // An even number of negations cancels; an odd one swaps AND and OR.
            let negate = negations % 2 == 1;
            if negate && operators::dual(ops.and) != ops.or {
                return Err(Unwritable::NotAroundNonDual);
            }
            let op_is_and = is_and != negate;
            let pending = usize::from(negate);
            let operand = |e: &Antecedent, out: &mut String| -> Result<(), Unwritable> {
                // Negations end up on the propositions, so only AND/OR need parentheses.
                let mut core = e;
                while let Antecedent::Not(inner) = core {
                    core = inner;
                }
                let compound = !matches!(core, Antecedent::Is(_));
                if compound {
                    out.push('(');
                    lower_antecedent(e, pending, ops, out)?;
                    out.push(')');
                    Ok(())
                } else {
                    lower_antecedent(e, pending, ops, out)
                }
            };
            operand(l, out)?;
            out.push_str(if op_is_and { " and " } else { " or " });
            operand(r, out)?;
            Ok(())
        }
    }
}

//! The canonical IEC writer. See the parent module for the canonical form.

use super::comments::{Anchor, Placement, Setting, VarKindKey};
use super::number::{number, shape_text, with_height};
use super::writer::{CommentStyle, Writer};
use crate::model::{
    Antecedent, Conclusion, FclFile, FunctionBlock, Membership, Proposition, Rule, RuleBlock, Term,
    VarKind, Variable,
};
use crate::names::operators::{self, word};

pub(super) fn write(file: &FclFile, src: Option<&str>) -> String {
    let mut w = Writer::new(Placement::new(file, src), CommentStyle::Verbatim, "    ");
    for (b, block) in file.blocks.iter().enumerate() {
        w.blank();
        write_block(&mut w, b, block);
    }
    w.finish()
}

fn write_block(w: &mut Writer, b: usize, fb: &FunctionBlock) {
    w.line(
        0,
        &header("FUNCTION_BLOCK", &fb.name),
        Some(Anchor::Block(b)),
    );
    for (kind, keyword) in [
        (VarKind::Input, "VAR_INPUT"),
        (VarKind::Output, "VAR_OUTPUT"),
        (VarKind::Local, "VAR"),
    ] {
        let section = Anchor::Section(b, VarKindKey::from(kind));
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
            w.line(1, &declaration(var), Some(Anchor::VarDecl(b, v)));
        }
        w.close(0, 1, "END_VAR", section);
    }
    for (v, var) in fb.variables.iter().enumerate() {
        if block_kind(var) == Some(BlockKind::Fuzzify) {
            w.blank();
            write_fuzzify(w, b, v, var);
        }
    }
    for (v, var) in fb.variables.iter().enumerate() {
        if block_kind(var) == Some(BlockKind::Defuzzify) {
            w.blank();
            write_defuzzify(w, b, v, var);
        }
    }
    for (r, rb) in fb.rule_blocks.iter().enumerate() {
        w.blank();
        write_rule_block(w, b, r, rb);
    }
    for (o, option) in fb.options.iter().enumerate() {
        w.blank();
        w.line(0, "OPTION", Some(Anchor::Option(b, o)));
        if !option.body.is_empty() {
            // Verbatim: the parser keeps the trimmed text between the keywords.
            w.line(0, &option.body, None);
        }
        w.line(0, "END_OPTION", None);
    }
    w.blank();
    w.close(0, 0, "END_FUNCTION_BLOCK", Anchor::Block(b));
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum BlockKind {
    Fuzzify,
    Defuzzify,
}

/// Which block describes `var`: an output's block is a DEFUZZIFY even when it sets
/// no METHOD, DEFAULT or ACCU (the model then has no [`crate::model::Defuzzify`]).
fn block_kind(var: &Variable) -> Option<BlockKind> {
    if var.defuzzify.is_some() || (var.kind == VarKind::Output && var.block_span.is_some()) {
        Some(BlockKind::Defuzzify)
    } else if var.block_span.is_some() {
        Some(BlockKind::Fuzzify)
    } else {
        None
    }
}

/// `KEYWORD name`, or the bare keyword for an anonymous block.
pub(super) fn header(keyword: &str, name: &str) -> String {
    if name.is_empty() {
        keyword.to_string()
    } else {
        format!("{keyword} {name}")
    }
}

fn declaration(var: &Variable) -> String {
    let ty = if var.ty.is_empty() { "REAL" } else { &var.ty };
    match (var.range, var.block_span) {
        // A range without a (DE)FUZZIFY block can only have come from the declaration.
        (Some((lo, hi)), None) => format!("{} : {ty}; RANGE := {};", var.name, range(lo, hi)),
        _ => format!("{} : {ty};", var.name),
    }
}

fn range(lo: f64, hi: f64) -> String {
    format!("({} .. {})", number(lo), number(hi))
}

fn write_fuzzify(w: &mut Writer, b: usize, v: usize, var: &Variable) {
    let anchor = Anchor::VarBlock(b, v);
    let setting = |s| Some(Anchor::VarSetting(b, v, s));
    w.line(0, &format!("FUZZIFY {}", var.name), Some(anchor));
    if let Some((lo, hi)) = var.range {
        w.line(
            1,
            &format!("RANGE := {};", range(lo, hi)),
            setting(Setting::Range),
        );
    }
    write_terms(w, b, v, var);
    write_flags(w, b, v, var);
    w.close(0, 1, "END_FUZZIFY", anchor);
}

fn write_defuzzify(w: &mut Writer, b: usize, v: usize, var: &Variable) {
    let anchor = Anchor::VarBlock(b, v);
    let setting = |s| Some(Anchor::VarSetting(b, v, s));
    w.line(0, &format!("DEFUZZIFY {}", var.name), Some(anchor));
    if let Some((lo, hi)) = var.range {
        w.line(
            1,
            &format!("RANGE := {};", range(lo, hi)),
            setting(Setting::Range),
        );
    }
    write_terms(w, b, v, var);
    if let Some(d) = &var.defuzzify {
        if let Some(method) = d.method {
            w.line(
                1,
                &format!("METHOD : {};", word(operators::METHODS, method)),
                setting(Setting::Method),
            );
        }
        if let Some(accu) = d.accu {
            w.line(
                1,
                &format!("ACCU : {};", word(operators::SNORMS, accu)),
                setting(Setting::Accu),
            );
        }
        let default = d.default;
        if default.explicit || default.keep_previous || !default.value.is_nan() {
            let text = match (default.value.is_nan(), default.keep_previous) {
                (true, true) => "NC".to_string(),
                (false, true) => format!("{} | NC", number(default.value)),
                (_, false) => number(default.value),
            };
            w.line(1, &format!("DEFAULT := {text};"), setting(Setting::Default));
        }
    }
    write_flags(w, b, v, var);
    w.close(0, 1, "END_DEFUZZIFY", anchor);
}

/// fuzzylite's `LOCK` and `ENABLED` lines, when they differ from the defaults.
fn write_flags(w: &mut Writer, b: usize, v: usize, var: &Variable) {
    let setting = |s| Some(Anchor::VarSetting(b, v, s));
    let lock = match (var.lock_previous, var.lock_range) {
        (true, true) => Some("PREVIOUS | RANGE"),
        (true, false) => Some("PREVIOUS"),
        (false, true) => Some("RANGE"),
        (false, false) => None,
    };
    if let Some(lock) = lock {
        w.line(1, &format!("LOCK : {lock};"), setting(Setting::Lock));
    }
    if !var.enabled {
        w.line(1, "ENABLED : FALSE;", setting(Setting::Enabled));
    }
}

fn write_terms(w: &mut Writer, b: usize, v: usize, var: &Variable) {
    for (t, term) in var.terms.iter().enumerate() {
        w.line(
            1,
            &format!("TERM {} := {};", term.name, membership(term)),
            Some(Anchor::Term(b, v, t)),
        );
    }
}

/// The text after `:=` of a term.
fn membership(term: &Term) -> String {
    let pairs = |points: &[(f64, f64)]| {
        points
            .iter()
            .map(|&(x, y)| format!("({}, {})", number(x), number(y)))
            .collect::<Vec<_>>()
            .join(" ")
    };
    let text = match &term.mf {
        // A point list has no height parameter; fuzzylite's Discrete is the same
        // function with one.
        Membership::Points(points) if term.height != 1.0 => {
            let flat: Vec<f64> = points.iter().flat_map(|&(x, y)| [x, y]).collect();
            return shape_text("Discrete", &flat, term.height);
        }
        Membership::Points(points) => pairs(points),
        Membership::Singleton(x) => number(*x),
        Membership::Singletons(points) => format!("SINGLETONS {}", pairs(points)),
        Membership::Function { text, .. } => format!("FUNCTION {text}"),
        mf => {
            let (word, params) = mf.spelling().expect("every other shape has a spelling");
            return shape_text(word, &params, term.height);
        }
    };
    with_height(text, term.height)
}

fn write_rule_block(w: &mut Writer, b: usize, r: usize, rb: &RuleBlock) {
    let anchor = Anchor::RuleBlock(b, r);
    let setting = |s| Some(Anchor::RuleSetting(b, r, s));
    w.line(0, &header("RULEBLOCK", &rb.name), Some(anchor));
    if let Some(and) = rb.and {
        w.line(
            1,
            &format!("AND : {};", word(operators::TNORMS, and)),
            setting(Setting::And),
        );
    }
    if let Some(or) = rb.or {
        w.line(
            1,
            &format!("OR : {};", word(operators::SNORMS, or)),
            setting(Setting::Or),
        );
    }
    if let Some(act) = rb.act {
        w.line(
            1,
            &format!("ACT : {};", word(operators::ACTIVATIONS, act)),
            setting(Setting::Act),
        );
    }
    if let Some(accu) = rb.accu {
        w.line(
            1,
            &format!("ACCU : {};", word(operators::SNORMS, accu)),
            setting(Setting::Accu),
        );
    }
    if !rb.enabled {
        w.line(1, "ENABLED : FALSE;", setting(Setting::Enabled));
    }
    for (k, rule) in rb.rules.iter().enumerate() {
        w.line(1, &rule_text(rule), Some(Anchor::Rule(b, r, k)));
    }
    w.close(0, 1, "END_RULEBLOCK", anchor);
}

fn rule_text(rule: &Rule) -> String {
    let conclusions: Vec<String> = rule.conclusions.iter().map(conclusion).collect();
    let mut text = match &rule.label {
        Some(label) => format!("RULE {label} : "),
        None => "RULE ".to_string(),
    };
    text.push_str("IF ");
    antecedent(&rule.antecedent, &mut text);
    text.push_str(" THEN ");
    text.push_str(&conclusions.join(", "));
    if let Some(weight) = rule.weight {
        text.push_str(" WITH ");
        text.push_str(&number(weight));
    }
    text.push(';');
    text
}

/// Binding strength: OR < AND < NOT and propositions.
fn precedence(a: &Antecedent) -> u8 {
    match a {
        Antecedent::Or(..) => 1,
        Antecedent::And(..) => 2,
        Antecedent::Not(_) | Antecedent::Is(_) => 3,
    }
}

/// Writes `a`; AND and OR associate to the left, so only a right operand of the
/// same operator (or a weaker operand) needs parentheses.
fn antecedent(a: &Antecedent, out: &mut String) {
    let operand = |child: &Antecedent, min: u8, out: &mut String| {
        if precedence(child) < min {
            out.push('(');
            antecedent(child, out);
            out.push(')');
        } else {
            antecedent(child, out);
        }
    };
    match a {
        Antecedent::Is(p) => proposition(p, out),
        Antecedent::Not(inner) => {
            out.push_str("NOT (");
            antecedent(inner, out);
            out.push(')');
        }
        Antecedent::And(l, r) => {
            operand(l, 2, out);
            out.push_str(" AND ");
            operand(r, 3, out);
        }
        Antecedent::Or(l, r) => {
            operand(l, 1, out);
            out.push_str(" OR ");
            operand(r, 2, out);
        }
    }
}

fn proposition(p: &Proposition, out: &mut String) {
    out.push_str(&p.var);
    out.push_str(" IS");
    if p.negated {
        out.push_str(" NOT");
    }
    for h in &p.hedges {
        out.push(' ');
        out.push_str(word(operators::HEDGES, *h));
    }
    if !p.term.is_empty() {
        out.push(' ');
        out.push_str(&p.term);
    }
}

fn conclusion(c: &Conclusion) -> String {
    let mut text = format!("{} IS", c.var);
    for h in &c.hedges {
        text.push(' ');
        text.push_str(word(operators::HEDGES, *h));
    }
    text.push(' ');
    text.push_str(&c.term);
    if let Some(weight) = c.weight {
        text.push_str(" WITH ");
        text.push_str(&number(weight));
    }
    text
}

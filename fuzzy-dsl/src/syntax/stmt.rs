//! The statements of an FCL file, as the statement readers (the grammar's
//! lowering and the direct rule reader) hand them to the assembler.

use crate::model::{
    Activation, Antecedent, Conclusion, DefaultValue, DefuzzMethod, OptionBlock, Rule, SNorm, Span,
    TNorm, Term, VarKind,
};

/// One lowered statement.
#[derive(Debug)]
pub(crate) enum Stmt {
    FbBegin {
        name: String,
        span: Span,
    },
    FbEnd(Span),
    VarBegin(VarKind, Span),
    EndVar(Span),
    FuzzifyBegin {
        var: String,
        var_span: Span,
        span: Span,
    },
    EndFuzzify(Span),
    DefuzzifyBegin {
        var: String,
        var_span: Span,
        span: Span,
    },
    EndDefuzzify(Span),
    RuleBlockBegin {
        name: String,
        span: Span,
    },
    EndRuleBlock(Span),
    Options(OptionBlock),
    VarDecl {
        names: Vec<(String, Span)>,
        ty: String,
        span: Span,
    },
    Term {
        term: Term,
        poisoned: bool,
    },
    Range {
        lo: f64,
        hi: f64,
        span: Span,
    },
    Method(Option<DefuzzMethod>, Span),
    Default(DefaultValue, Span),
    Accu(Option<SNorm>, Span),
    Act(Option<Activation>, Span),
    And(Option<TNorm>, Span),
    Or(Option<SNorm>, Span),
    Enabled(bool, Span),
    Lock {
        previous: bool,
        range: bool,
        span: Span,
    },
    Rule(Rule),
}

impl Stmt {
    /// The keyword that starts the statement, for messages.
    pub fn keyword(&self) -> &'static str {
        match self {
            Stmt::FbBegin { .. } => "FUNCTION_BLOCK",
            Stmt::FbEnd(_) => "END_FUNCTION_BLOCK",
            Stmt::VarBegin(VarKind::Input, _) => "VAR_INPUT",
            Stmt::VarBegin(VarKind::Output, _) => "VAR_OUTPUT",
            Stmt::VarBegin(VarKind::Local, _) => "VAR",
            Stmt::EndVar(_) => "END_VAR",
            Stmt::FuzzifyBegin { .. } => "FUZZIFY",
            Stmt::EndFuzzify(_) => "END_FUZZIFY",
            Stmt::DefuzzifyBegin { .. } => "DEFUZZIFY",
            Stmt::EndDefuzzify(_) => "END_DEFUZZIFY",
            Stmt::RuleBlockBegin { .. } => "RULEBLOCK",
            Stmt::EndRuleBlock(_) => "END_RULEBLOCK",
            Stmt::Options(_) => "OPTION",
            Stmt::VarDecl { .. } => "a variable declaration",
            Stmt::Term { .. } => "TERM",
            Stmt::Range { .. } => "RANGE",
            Stmt::Method(..) => "METHOD",
            Stmt::Default(..) => "DEFAULT",
            Stmt::Accu(..) => "ACCU",
            Stmt::Act(..) => "ACT",
            Stmt::And(..) => "AND",
            Stmt::Or(..) => "OR",
            Stmt::Enabled(..) => "ENABLED",
            Stmt::Lock { .. } => "LOCK",
            Stmt::Rule(_) => "RULE",
        }
    }

    /// Where the statement is.
    pub fn span(&self) -> Span {
        match self {
            Stmt::FbBegin { span, .. }
            | Stmt::FuzzifyBegin { span, .. }
            | Stmt::DefuzzifyBegin { span, .. }
            | Stmt::RuleBlockBegin { span, .. }
            | Stmt::VarDecl { span, .. }
            | Stmt::Range { span, .. }
            | Stmt::Lock { span, .. } => *span,
            Stmt::FbEnd(s)
            | Stmt::VarBegin(_, s)
            | Stmt::EndVar(s)
            | Stmt::EndFuzzify(s)
            | Stmt::EndDefuzzify(s)
            | Stmt::EndRuleBlock(s)
            | Stmt::Method(_, s)
            | Stmt::Default(_, s)
            | Stmt::Accu(_, s)
            | Stmt::Act(_, s)
            | Stmt::And(_, s)
            | Stmt::Or(_, s)
            | Stmt::Enabled(_, s) => *s,
            Stmt::Options(o) => o.span,
            Stmt::Term { term, .. } => term.span,
            Stmt::Rule(r) => r.span,
        }
    }
}

/// Where read statements go (the assembler), in file order.
pub(crate) trait StmtSink {
    /// Takes the next statement.
    fn push(&mut self, stmt: Stmt);
}

/// The deepest expression or condition tree the model accepts: deeper trees
/// would make every recursive consumer (validation, engine, drop) risk the stack.
pub(crate) const MAX_DEPTH: usize = 200;

/// A rule from its parts. A lone WITH after the last conclusion weighs the whole
/// rule (jFuzzyLogic, fuzzylite); WITH after earlier conclusions makes every WITH
/// per conclusion (IEC).
pub(crate) fn make_rule(
    label: Option<String>,
    span: Span,
    antecedent: Antecedent,
    mut conclusions: Vec<Conclusion>,
) -> Rule {
    let mut weight = None;
    let per_conclusion = conclusions
        .iter()
        .rev()
        .skip(1)
        .any(|k: &Conclusion| k.weight.is_some());
    if !per_conclusion {
        if let Some(last) = conclusions.last_mut() {
            weight = last.weight.take();
        }
    }
    Rule {
        label,
        span,
        antecedent,
        conclusions,
        weight,
    }
}

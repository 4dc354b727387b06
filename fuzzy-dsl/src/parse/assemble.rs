//! [`Stmt`]s → [`FclFile`]: block structure, and where each statement may go.
//!
//! The grammar already enforces nesting when a file parses; this state machine
//! is what reports a missing `END_*` or a misplaced statement in words when it
//! does not, while the parser resynchronises statement by statement.

use crate::diag::Diagnostic;
use crate::model::{Defuzzify, FclFile, FunctionBlock, RuleBlock, Span, VarKind, Variable};
use crate::names::suggest::did_you_mean;
use crate::span::line_col;
use crate::syntax::stmt::{Stmt, StmtSink};

/// The block the next statement belongs to.
#[derive(Clone, Copy)]
enum Section {
    None,
    Var(VarKind, Span),
    Fuzzify(usize, Span),
    Defuzzify(usize, Span),
    Rules(usize, Span),
}

impl Section {
    fn name(self) -> &'static str {
        match self {
            Section::None => "",
            Section::Var(VarKind::Input, _) => "VAR_INPUT",
            Section::Var(VarKind::Output, _) => "VAR_OUTPUT",
            Section::Var(VarKind::Local, _) => "VAR",
            Section::Fuzzify(..) => "FUZZIFY",
            Section::Defuzzify(..) => "DEFUZZIFY",
            Section::Rules(..) => "RULEBLOCK",
        }
    }

    /// `FUZZIFY block`, `RULEBLOCK`.
    fn block(self) -> String {
        match self {
            Section::Rules(..) => "RULEBLOCK".to_string(),
            s => format!("{} block", s.name()),
        }
    }

    fn closer(self) -> &'static str {
        match self {
            Section::None => "",
            Section::Var(..) => "END_VAR",
            Section::Fuzzify(..) => "END_FUZZIFY",
            Section::Defuzzify(..) => "END_DEFUZZIFY",
            Section::Rules(..) => "END_RULEBLOCK",
        }
    }

    fn span(self) -> Option<Span> {
        match self {
            Section::None => None,
            Section::Var(_, s)
            | Section::Fuzzify(_, s)
            | Section::Defuzzify(_, s)
            | Section::Rules(_, s) => Some(s),
        }
    }
}

/// Builds the model from statements in file order.
pub(crate) struct Assembler<'a> {
    src: &'a str,
    /// Structural errors.
    pub diags: Vec<Diagnostic>,
    /// The file built so far.
    pub file: FclFile,
    /// Spans of made-up items whose validation diagnostics must be dropped.
    pub poisoned: Vec<Span>,
    fb: Option<FunctionBlock>,
    section: Section,
    /// Settings already given in the current block (each may appear once).
    seen: Vec<&'static str>,
}

impl StmtSink for Assembler<'_> {
    fn push(&mut self, stmt: Stmt) {
        Assembler::push(self, stmt);
    }
}

impl<'a> Assembler<'a> {
    /// A fresh assembler over `src` (used for line numbers in notes).
    pub fn new(src: &'a str) -> Self {
        Assembler {
            src,
            diags: Vec::new(),
            file: FclFile::default(),
            poisoned: Vec::new(),
            fb: None,
            section: Section::None,
            seen: Vec::new(),
        }
    }

    fn err(&mut self, msg: impl Into<String>, span: Span) {
        self.diags.push(Diagnostic::error(msg, span));
    }

    fn line_of(&self, span: Span) -> usize {
        line_col(self.src, span.start).0
    }

    /// Reports the open section as unclosed at `at` (the statement that needed it closed).
    fn close_section(&mut self, at: Span, what: &str) {
        if let Some(open) = self.section.span() {
            let (name, closer) = (self.section.block(), self.section.closer());
            let line = self.line_of(open);
            self.diags.push(
                Diagnostic::error(format!("expected {closer} before {what}"), at)
                    .with_note(format!("the {name} opened on line {line} is not closed")),
            );
            self.end_section(at);
        }
    }

    fn end_section(&mut self, at: Span) {
        if let (Some(fb), Section::Fuzzify(i, s) | Section::Defuzzify(i, s)) =
            (self.fb.as_mut(), self.section)
        {
            if let Some(v) = fb.variables.get_mut(i) {
                if v.block_span.is_none_or(|b| b.start == s.start) {
                    v.block_span = Some(Span::new(s.start, at.end.max(s.start)));
                }
            }
        }
        if let (Some(fb), Section::Rules(i, s)) = (self.fb.as_mut(), self.section) {
            if let Some(rb) = fb.rule_blocks.get_mut(i) {
                rb.span = Span::new(s.start, at.end.max(s.start));
            }
        }
        self.section = Section::None;
        self.seen.clear();
    }

    /// Makes sure a function block is open (opening an anonymous one after an error).
    fn need_fb(&mut self, stmt: &Stmt) -> &mut FunctionBlock {
        if self.fb.is_none() {
            let span = stmt.span();
            self.err(format!("{} outside a FUNCTION_BLOCK", stmt.keyword()), span);
            self.fb = Some(FunctionBlock {
                span,
                ..FunctionBlock::default()
            });
        }
        self.fb.as_mut().expect("just opened")
    }

    /// Feeds one statement.
    pub fn push(&mut self, stmt: Stmt) {
        match stmt {
            Stmt::FbBegin { name, span } => {
                if self.fb.is_some() {
                    self.close_section(span, "FUNCTION_BLOCK");
                    let open = self.fb.as_ref().map_or(span, |f| f.span);
                    let line = self.line_of(open);
                    self.diags.push(
                        Diagnostic::error(
                            "expected END_FUNCTION_BLOCK before FUNCTION_BLOCK",
                            span,
                        )
                        .with_note(format!(
                            "the FUNCTION_BLOCK opened on line {line} is not closed"
                        )),
                    );
                    self.finish_fb(span);
                }
                self.fb = Some(FunctionBlock {
                    name,
                    span,
                    ..FunctionBlock::default()
                });
            }
            Stmt::FbEnd(span) => {
                if self.fb.is_none() {
                    self.err("END_FUNCTION_BLOCK without a matching FUNCTION_BLOCK", span);
                    return;
                }
                self.close_section(span, "END_FUNCTION_BLOCK");
                self.finish_fb(span);
            }
            Stmt::VarBegin(kind, span) => {
                let stmt = Stmt::VarBegin(kind, span);
                self.open(&stmt);
                self.section = Section::Var(kind, span);
            }
            Stmt::FuzzifyBegin {
                ref var,
                var_span,
                span,
            }
            | Stmt::DefuzzifyBegin {
                ref var,
                var_span,
                span,
            } => {
                let fuzzify = matches!(stmt, Stmt::FuzzifyBegin { .. });
                self.open(&stmt);
                let idx = self.attach(var, var_span, fuzzify);
                if !fuzzify {
                    self.defuzzify(idx);
                }
                self.section = if fuzzify {
                    Section::Fuzzify(idx, span)
                } else {
                    Section::Defuzzify(idx, span)
                };
            }
            Stmt::RuleBlockBegin { ref name, span } => {
                self.open(&stmt);
                let fb = self.fb.as_mut().expect("opened");
                fb.rule_blocks.push(RuleBlock {
                    name: name.clone(),
                    span,
                    and: None,
                    or: None,
                    act: None,
                    accu: None,
                    enabled: true,
                    rules: Vec::new(),
                });
                self.section = Section::Rules(fb.rule_blocks.len() - 1, span);
            }
            Stmt::Options(o) => {
                let stmt = Stmt::Options(o);
                self.open(&stmt);
                if let Stmt::Options(o) = stmt {
                    self.fb.as_mut().expect("opened").options.push(o);
                }
            }
            Stmt::EndVar(span) => {
                self.close(span, "END_VAR", matches!(self.section, Section::Var(..)));
            }
            Stmt::EndFuzzify(span) => self.close(
                span,
                "END_FUZZIFY",
                matches!(self.section, Section::Fuzzify(..)),
            ),
            Stmt::EndDefuzzify(span) => self.close(
                span,
                "END_DEFUZZIFY",
                matches!(self.section, Section::Defuzzify(..)),
            ),
            Stmt::EndRuleBlock(span) => self.close(
                span,
                "END_RULEBLOCK",
                matches!(self.section, Section::Rules(..)),
            ),
            other => self.inner(other),
        }
    }

    /// A block opener: needs a function block and no open section.
    fn open(&mut self, stmt: &Stmt) {
        self.need_fb(stmt);
        let span = stmt.span();
        self.close_section(span, stmt.keyword());
    }

    fn close(&mut self, span: Span, closer: &str, matches: bool) {
        if matches {
            self.end_section(span);
        } else if let Some(open) = self.section.span() {
            let (name, expected) = (self.section.name(), self.section.closer());
            let line = self.line_of(open);
            self.diags.push(
                Diagnostic::error(format!("expected {expected}, found {closer}"), span)
                    .with_note(format!("the open block is the {name} on line {line}")),
            );
            self.end_section(span);
        } else {
            let opener = closer.trim_start_matches("END_");
            self.err(format!("{closer} without a matching {opener}"), span);
        }
    }

    fn finish_fb(&mut self, end: Span) {
        if let Some(mut fb) = self.fb.take() {
            fb.span = Span::new(fb.span.start, end.end.max(fb.span.start));
            self.file.blocks.push(fb);
        }
    }

    /// The variable a FUZZIFY/DEFUZZIFY block describes (declaring it implicitly after an error).
    fn attach(&mut self, var: &str, var_span: Span, fuzzify: bool) -> usize {
        let (kw, wanted) = if fuzzify {
            ("FUZZIFY", "VAR_INPUT")
        } else {
            ("DEFUZZIFY", "VAR_OUTPUT")
        };
        let fb = self.fb.as_mut().expect("opened");
        match fb.variables.iter().position(|v| v.name == var) {
            Some(i) => {
                let v = &fb.variables[i];
                let wrong = match v.kind {
                    VarKind::Input => !fuzzify,
                    VarKind::Output => fuzzify,
                    VarKind::Local => false,
                };
                let twice = v.block_span.is_some();
                let kind = if v.kind == VarKind::Input {
                    "an input"
                } else {
                    "an output"
                };
                if wrong {
                    let other = if fuzzify { "DEFUZZIFY" } else { "FUZZIFY" };
                    self.err(
                        format!("{kw} `{var}`: `{var}` is {kind}, so it takes a {other} block"),
                        var_span,
                    );
                } else if twice {
                    self.err(format!("`{var}` already has a {kw} block"), var_span);
                }
                i
            }
            None => {
                let hint = did_you_mean(
                    var,
                    &fb.variables
                        .iter()
                        .map(|v| v.name.as_str())
                        .collect::<Vec<_>>(),
                );
                let msg = format!("{kw} `{var}`: no variable `{var}` is declared{hint}");
                let kind = if fuzzify {
                    VarKind::Input
                } else {
                    VarKind::Output
                };
                fb.variables
                    .push(new_variable(var.to_string(), var_span, kind, "REAL".into()));
                let i = fb.variables.len() - 1;
                self.diags.push(
                    Diagnostic::error(msg, var_span).with_note(format!("declare it in {wanted}")),
                );
                self.poisoned.push(var_span);
                i
            }
        }
    }

    /// Reports `kw` at `span` as not allowed in the open section.
    fn misplaced(&mut self, kw: &str, span: Span, allowed: &str) {
        let here = match self.section {
            Section::None => "outside any block".to_string(),
            s => format!("in a {}", s.block()),
        };
        self.err(
            format!("{kw} is not allowed {here}; it belongs in {allowed}"),
            span,
        );
    }

    /// A statement inside a block.
    fn inner(&mut self, stmt: Stmt) {
        let span = stmt.span();
        let kw = stmt.keyword();
        let section = self.section;
        let misplaced = |this: &mut Self, allowed: &str| this.misplaced(kw, span, allowed);
        match stmt {
            Stmt::VarDecl { names, ty, span } => self.var_decl(names, ty, span, kw),
            Stmt::Term { term, poisoned } => {
                let (Section::Fuzzify(i, _) | Section::Defuzzify(i, _)) = section else {
                    return misplaced(self, "FUZZIFY or DEFUZZIFY");
                };
                if poisoned {
                    self.poisoned.push(term.span);
                }
                self.fb.as_mut().expect("open").variables[i]
                    .terms
                    .push(term);
            }
            Stmt::Range { lo, hi, span } => self.range(lo, hi, span, kw),
            Stmt::Method(..) | Stmt::Default(..) => {
                let Section::Defuzzify(i, _) = section else {
                    return misplaced(self, "DEFUZZIFY");
                };
                if self.once(kw, span) {
                    let d = self.defuzzify(i);
                    match stmt {
                        Stmt::Method(m, _) => d.method = m,
                        Stmt::Default(v, _) => d.default = v,
                        _ => {}
                    }
                }
            }
            Stmt::Accu(a, span) => match section {
                Section::Defuzzify(i, _) => {
                    if self.once(kw, span) {
                        self.defuzzify(i).accu = a;
                    }
                }
                Section::Rules(i, _) => {
                    if self.once(kw, span) {
                        self.fb.as_mut().expect("open").rule_blocks[i].accu = a;
                    }
                }
                _ => misplaced(self, "RULEBLOCK or DEFUZZIFY"),
            },
            Stmt::Act(..) | Stmt::And(..) | Stmt::Or(..) | Stmt::Rule(_) => {
                let Section::Rules(i, _) = section else {
                    return misplaced(self, "RULEBLOCK");
                };
                if !matches!(stmt, Stmt::Rule(_)) && !self.once(kw, span) {
                    return;
                }
                let rb = &mut self.fb.as_mut().expect("open").rule_blocks[i];
                match stmt {
                    Stmt::Act(a, _) => rb.act = a,
                    Stmt::And(a, _) => rb.and = a,
                    Stmt::Or(o, _) => rb.or = o,
                    Stmt::Rule(r) => rb.rules.push(r),
                    _ => {}
                }
            }
            Stmt::Enabled(on, span) => {
                if !matches!(
                    section,
                    Section::Fuzzify(..) | Section::Defuzzify(..) | Section::Rules(..)
                ) {
                    return misplaced(self, "FUZZIFY, DEFUZZIFY or RULEBLOCK");
                }
                if !self.once(kw, span) {
                    return;
                }
                let fb = self.fb.as_mut().expect("open");
                match section {
                    Section::Fuzzify(i, _) | Section::Defuzzify(i, _) => {
                        fb.variables[i].enabled = on;
                    }
                    Section::Rules(i, _) => fb.rule_blocks[i].enabled = on,
                    _ => {}
                }
            }
            Stmt::Lock {
                previous,
                range,
                span,
            } => {
                let (Section::Fuzzify(i, _) | Section::Defuzzify(i, _)) = section else {
                    return misplaced(self, "FUZZIFY or DEFUZZIFY");
                };
                if previous && matches!(section, Section::Fuzzify(..)) {
                    self.err("LOCK : PREVIOUS only applies to outputs (DEFUZZIFY)", span);
                    return;
                }
                if self.once(kw, span) {
                    let v = &mut self.fb.as_mut().expect("open").variables[i];
                    v.lock_previous = previous;
                    v.lock_range = range;
                }
            }
            _ => {}
        }
    }

    /// Variables declared in the open VAR section.
    fn var_decl(&mut self, names: Vec<(String, Span)>, ty: String, span: Span, kw: &str) {
        let section = self.section;
        let Section::Var(kind, _) = section else {
            let first = names.first().map_or("", |n| n.0.as_str());
            let kws = [
                "TERM",
                "RANGE",
                "METHOD",
                "DEFAULT",
                "ACCU",
                "ACT",
                "ENABLED",
                "LOCK",
                "RULE",
                "FUZZIFY",
                "DEFUZZIFY",
                "RULEBLOCK",
                "VAR_INPUT",
                "VAR_OUTPUT",
                "END_VAR",
                "END_FUZZIFY",
                "END_DEFUZZIFY",
                "END_RULEBLOCK",
                "END_FUNCTION_BLOCK",
                "FUNCTION_BLOCK",
            ];
            let hint = did_you_mean(first, &kws);
            if !hint.is_empty() {
                let at = names.first().map_or(span, |n| n.1);
                self.err(
                    format!("unknown keyword `{first}`{}", hint.replace('`', "")),
                    at,
                );
            } else {
                self.misplaced(kw, span, "VAR_INPUT, VAR_OUTPUT or VAR");
            }
            return;
        };
        let fb = self.fb.as_mut().expect("open section");
        for (name, nspan) in names {
            fb.variables
                .push(new_variable(name, nspan, kind, ty.clone()));
        }
    }

    /// `RANGE := (lo .. hi)` for the variable of the open section.
    fn range(&mut self, lo: f64, hi: f64, span: Span, kw: &str) {
        let section = self.section;
        let fb = self.fb.as_mut();
        let target = match (section, fb) {
            (Section::Fuzzify(i, _) | Section::Defuzzify(i, _), Some(fb)) => Some((i, fb)),
            (Section::Var(..), Some(fb)) if section_has_var(fb, section) => {
                let i = fb.variables.len() - 1;
                Some((i, fb))
            }
            (Section::Var(..), Some(_)) => {
                self.err("RANGE must follow a variable declaration", span);
                return;
            }
            _ => None,
        };
        let Some((i, fb)) = target else {
            return self.misplaced(
                kw,
                span,
                "FUZZIFY, DEFUZZIFY or after a declaration in VAR_INPUT/VAR_OUTPUT",
            );
        };
        let v = &mut fb.variables[i];
        if let Some(prev) = v.range_span {
            let (name, line) = (v.name.clone(), line_col(self.src, prev.start).0);
            self.diags.push(
                Diagnostic::error(format!("RANGE of `{name}` is given twice"), span)
                    .with_note(format!("the first RANGE is on line {line}")),
            );
        } else {
            v.range = Some((lo, hi));
            v.range_span = Some(span);
        }
    }

    /// Records `kw` as set in the current block; an error if it already was.
    fn once(&mut self, kw: &'static str, span: Span) -> bool {
        if self.seen.contains(&kw) {
            let block = self.section.block();
            self.err(format!("{kw} is given twice in this {block}"), span);
            false
        } else {
            self.seen.push(kw);
            true
        }
    }

    fn defuzzify(&mut self, i: usize) -> &mut Defuzzify {
        let v = &mut self.fb.as_mut().expect("open").variables[i];
        v.defuzzify.get_or_insert_with(empty_defuzzify)
    }

    /// Ends the file: reports whatever is still open (unless a comment swallowed the rest).
    pub fn finish(mut self, eof: Span, quiet: bool) -> (FclFile, Vec<Diagnostic>, Vec<Span>) {
        if let Some(open) = self.section.span() {
            if !quiet {
                let (name, closer) = (self.section.block(), self.section.closer());
                let line = self.line_of(open);
                self.diags.push(
                    Diagnostic::error(format!("expected {closer} before the end of the file"), eof)
                        .with_note(format!("the {name} opened on line {line} is not closed")),
                );
            }
            self.end_section(eof);
        }
        if let Some(fb) = &self.fb {
            if !quiet {
                let line = self.line_of(fb.span);
                self.diags.push(
                    Diagnostic::error(
                        "expected END_FUNCTION_BLOCK before the end of the file",
                        eof,
                    )
                    .with_note(format!(
                        "the FUNCTION_BLOCK opened on line {line} is not closed"
                    )),
                );
            }
            self.finish_fb(eof);
        }
        if self.file.blocks.is_empty() && !quiet && self.diags.is_empty() {
            self.diags.push(Diagnostic::error(
                "expected FUNCTION_BLOCK: the file defines no function block",
                eof,
            ));
        }
        (self.file, self.diags, self.poisoned)
    }
}

fn section_has_var(fb: &FunctionBlock, section: Section) -> bool {
    match (section, fb.variables.last()) {
        (Section::Var(kind, open), Some(v)) => v.kind == kind && v.span.start > open.start,
        _ => false,
    }
}

/// A declared variable with no terms yet.
pub(crate) fn new_variable(name: String, span: Span, kind: VarKind, ty: String) -> Variable {
    Variable {
        name,
        span,
        kind,
        ty,
        range: None,
        range_span: None,
        terms: Vec::new(),
        enabled: true,
        lock_range: false,
        lock_previous: false,
        defuzzify: None,
        block_span: None,
    }
}

fn empty_defuzzify() -> Defuzzify {
    Defuzzify {
        method: None,
        default: Default::default(),
        accu: None,
    }
}

impl Assembler<'_> {
    /// The statement keywords that may come next, for "expected …" messages.
    pub fn expected_here(&self) -> &'static [&'static str] {
        match (self.fb.is_some(), self.section) {
            (false, _) => &["FUNCTION_BLOCK"],
            (true, Section::None) => &[
                "VAR_INPUT",
                "VAR_OUTPUT",
                "VAR",
                "FUZZIFY",
                "DEFUZZIFY",
                "RULEBLOCK",
                "OPTION",
                "END_FUNCTION_BLOCK",
            ],
            (true, Section::Var(..)) => &["a variable declaration (`name : REAL;`)", "END_VAR"],
            (true, Section::Fuzzify(..)) => &["TERM", "RANGE", "ENABLED", "END_FUZZIFY"],
            (true, Section::Defuzzify(..)) => &[
                "TERM",
                "METHOD",
                "DEFAULT",
                "RANGE",
                "ACCU",
                "LOCK",
                "ENABLED",
                "END_DEFUZZIFY",
            ],
            (true, Section::Rules(..)) => &[
                "RULE",
                "AND",
                "OR",
                "ACT",
                "ACCU",
                "ENABLED",
                "END_RULEBLOCK",
            ],
        }
    }

    /// Whether the current block is VAR_INPUT, VAR_OUTPUT or VAR.
    pub fn in_var_section(&self) -> bool {
        matches!(self.section, Section::Var(..))
    }

    /// Whether the current block is FUZZIFY or DEFUZZIFY.
    pub fn in_term_section(&self) -> bool {
        matches!(self.section, Section::Fuzzify(..) | Section::Defuzzify(..))
    }
}

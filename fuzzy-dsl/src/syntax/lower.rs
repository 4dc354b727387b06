//! pest pairs → [`Stmt`]s: one statement of the file, with names resolved.
//!
//! Lowering never fails: a problem becomes a diagnostic, and the statement is
//! still produced (marked `poisoned` where a value had to be made up) so that
//! later statements and the validator see as much of the file as possible.

use super::grammar::Rule as R;
use super::stmt::{make_rule, Stmt, StmtSink, MAX_DEPTH};
use crate::diag::Diagnostic;
use crate::model::{
    Antecedent, BinOp, Conclusion, DefaultValue, FnExpr, Hedge, Membership, OptionBlock,
    Proposition, Rule, Span, Term, VarKind,
};
use crate::names::builtins::{FUNCTIONS, TYPES};
use crate::names::operators::{self, Row};
use crate::names::shapes::{self, ShapeKind};
use crate::names::suggest::did_you_mean;
use pest::iterators::Pair;

type P<'i> = Pair<'i, R>;
type Pairs<'i> = pest::iterators::Pairs<'i, R>;

/// `[NOT] [hedges…] term [WITH w]` after `x IS`.
struct IsPart {
    negated: bool,
    not_span: Span,
    hedges: Vec<Hedge>,
    term: String,
    term_span: Span,
    weight: Option<f64>,
}

/// Lowering state: where the text sits in the file, and the diagnostics so far.
pub(crate) struct Lower {
    /// Byte offset of the parsed text within the file.
    pub base: usize,
    /// Problems found while lowering.
    pub diags: Vec<Diagnostic>,
    /// Nesting of the recursive lowering calls in progress.
    calls: usize,
}

impl Lower {
    /// Lowers text that starts at byte `base` of the file.
    pub fn new(base: usize) -> Self {
        Lower {
            base,
            diags: Vec::new(),
            calls: 0,
        }
    }

    /// Enters one level of recursion; `false` (after one error) when too deep.
    fn enter(&mut self, p: &P) -> bool {
        self.calls += 1;
        if self.calls > 8 * MAX_DEPTH {
            let s = self.span(p);
            self.too_deep(s);
            return false;
        }
        true
    }

    fn too_deep(&mut self, s: Span) {
        if !self
            .diags
            .iter()
            .any(|d| d.message.starts_with("nested more than"))
        {
            self.err(format!("nested more than {MAX_DEPTH} levels deep"), s);
        }
    }

    fn span(&self, p: &P) -> Span {
        let s = p.as_span();
        Span::new(self.base + s.start(), self.base + s.end())
    }

    fn err(&mut self, msg: impl Into<String>, span: Span) {
        self.diags.push(Diagnostic::error(msg, span));
    }

    /// Lowers every statement under `p` (a whole `file`, a block, or one `statement`).
    pub fn walk(&mut self, p: P, out: &mut impl StmtSink) {
        match p.as_rule() {
            R::file
            | R::function_block
            | R::var_block
            | R::fuzzify_block
            | R::defuzzify_block
            | R::rule_block
            | R::statement => {
                for c in p.into_inner() {
                    self.walk(c, out);
                }
            }
            R::EOI => {}
            _ => {
                if let Some(s) = self.statement(p) {
                    out.push(s);
                }
            }
        }
    }

    fn statement(&mut self, p: P) -> Option<Stmt> {
        let span = self.span(&p);
        let rule = p.as_rule();
        let inner = p.into_inner();
        match rule {
            R::var_decl => Some(self.var_decl(inner, span)),
            R::term_def => Some(self.term(inner, span)),
            R::rule_def => Some(Stmt::Rule(self.rule(inner, span))),
            R::range_def
            | R::method_def
            | R::default_def
            | R::accu_def
            | R::act_def
            | R::and_def
            | R::or_def
            | R::enabled_def
            | R::lock_def => self.setting(rule, inner, span),
            _ => self.block_edge(rule, inner, span),
        }
    }

    /// A statement that opens or closes a block (or an OPTION block).
    fn block_edge(&mut self, rule: R, mut inner: Pairs, span: Span) -> Option<Stmt> {
        Some(match rule {
            R::fb_begin => {
                inner.next();
                let name = inner
                    .next()
                    .map(|n| n.as_str().to_string())
                    .unwrap_or_default();
                Stmt::FbBegin { name, span }
            }
            R::fb_end => Stmt::FbEnd(span),
            R::var_begin => {
                let kind = match inner.next()?.as_rule() {
                    R::k_var_input => VarKind::Input,
                    R::k_var_output => VarKind::Output,
                    _ => VarKind::Local,
                };
                Stmt::VarBegin(kind, span)
            }
            R::end_var => Stmt::EndVar(span),
            R::fuzzify_begin | R::defuzzify_begin => {
                inner.next();
                let n = inner.next()?;
                let (var, var_span) = (n.as_str().to_string(), self.span(&n));
                if rule == R::fuzzify_begin {
                    Stmt::FuzzifyBegin {
                        var,
                        var_span,
                        span,
                    }
                } else {
                    Stmt::DefuzzifyBegin {
                        var,
                        var_span,
                        span,
                    }
                }
            }
            R::end_fuzzify => Stmt::EndFuzzify(span),
            R::end_defuzzify => Stmt::EndDefuzzify(span),
            R::ruleblock_begin => {
                inner.next();
                let name = inner
                    .next()
                    .map(|n| n.as_str().to_string())
                    .unwrap_or_default();
                Stmt::RuleBlockBegin { name, span }
            }
            R::end_ruleblock => Stmt::EndRuleBlock(span),
            R::option_block => {
                inner.next();
                let body = inner.next().map_or("", |b| b.as_str()).trim().to_string();
                Stmt::Options(OptionBlock { body, span })
            }
            _ => return None,
        })
    }

    /// A `NAME : value;` or `NAME := value;` setting inside a block.
    fn setting(&mut self, rule: R, inner: Pairs, span: Span) -> Option<Stmt> {
        Some(match rule {
            R::range_def => {
                let nums: Vec<f64> = inner
                    .filter(|c| c.as_rule() == R::number)
                    .map(|c| number(&c))
                    .collect();
                Stmt::Range {
                    lo: nums[0],
                    hi: nums[1],
                    span,
                }
            }
            R::method_def => {
                let n = nth_name(inner)?;
                Stmt::Method(
                    self.named(&n, operators::METHODS, "defuzzification method"),
                    span,
                )
            }
            R::default_def => Stmt::Default(self.default_value(inner), span),
            R::accu_def => {
                let n = nth_name(inner)?;
                Stmt::Accu(
                    self.named(&n, operators::SNORMS, "accumulation (S-norm)"),
                    span,
                )
            }
            R::act_def => {
                let n = nth_name(inner)?;
                Stmt::Act(
                    self.named(&n, operators::ACTIVATIONS, "activation method"),
                    span,
                )
            }
            R::and_def => {
                let n = nth_name(inner)?;
                Stmt::And(
                    self.named(&n, operators::TNORMS, "AND operator (T-norm)"),
                    span,
                )
            }
            R::or_def => {
                let n = nth_name(inner)?;
                Stmt::Or(
                    self.named(&n, operators::SNORMS, "OR operator (S-norm)"),
                    span,
                )
            }
            R::enabled_def => {
                let n = nth_name(inner)?;
                let on = match n.as_str().to_ascii_uppercase().as_str() {
                    "TRUE" => true,
                    "FALSE" => false,
                    _ => {
                        let s = self.span(&n);
                        self.err(
                            format!("ENABLED takes TRUE or FALSE, found `{}`", n.as_str()),
                            s,
                        );
                        true
                    }
                };
                Stmt::Enabled(on, span)
            }
            R::lock_def => {
                let (mut previous, mut range) = (false, false);
                for n in inner.filter(|c| c.as_rule() == R::name) {
                    match n.as_str().to_ascii_uppercase().as_str() {
                        "PREVIOUS" => previous = true,
                        "RANGE" => range = true,
                        other => {
                            let s = self.span(&n);
                            self.err(
                                format!(
                                    "LOCK takes PREVIOUS, RANGE or PREVIOUS | RANGE, found `{other}`"
                                ),
                                s,
                            );
                        }
                    }
                }
                Stmt::Lock {
                    previous,
                    range,
                    span,
                }
            }
            _ => return None,
        })
    }

    fn named<T: Copy>(&mut self, n: &P, table: &[Row<T>], what: &str) -> Option<T> {
        let word = n.as_str();
        if word.eq_ignore_ascii_case("NONE") {
            return None;
        }
        let found = operators::lookup(table, word);
        if found.is_none() {
            let all = operators::words(table);
            let hint = did_you_mean(word, &all);
            let msg = if hint.is_empty() {
                format!(
                    "unknown {what} `{word}`; expected one of {}",
                    all.join(", ")
                )
            } else {
                format!("unknown {what} `{word}`{hint}")
            };
            let s = self.span(n);
            self.err(msg, s);
        }
        found
    }

    fn var_decl(&mut self, inner: pest::iterators::Pairs<R>, span: Span) -> Stmt {
        let mut names_ = Vec::new();
        let mut ty = String::new();
        for c in inner {
            match c.as_rule() {
                R::var_names => {
                    for n in c.into_inner() {
                        names_.push((n.as_str().to_string(), self.span(&n)));
                    }
                }
                R::type_name => {
                    ty = c.as_str().to_ascii_uppercase();
                    if !TYPES.contains(&ty.as_str()) {
                        let hint = did_you_mean(c.as_str(), TYPES);
                        let s = self.span(&c);
                        self.err(format!("unknown type `{}`{hint}", c.as_str()), s);
                    }
                }
                _ => {}
            }
        }
        Stmt::VarDecl {
            names: names_,
            ty,
            span,
        }
    }

    fn default_value(&mut self, inner: pest::iterators::Pairs<R>) -> DefaultValue {
        let mut d = DefaultValue {
            value: f64::NAN,
            keep_previous: false,
            explicit: true,
        };
        if let Some(v) = inner.into_iter().find(|c| c.as_rule() == R::default_value) {
            for c in v.into_inner() {
                match c.as_rule() {
                    R::number => d.value = number(&c),
                    R::nc => d.keep_previous = true,
                    _ => {}
                }
            }
        }
        d
    }

    // ------------------------------------------------------------------ terms

    fn term(&mut self, inner: pest::iterators::Pairs<R>, span: Span) -> Stmt {
        let mut name = String::new();
        let mut mf = Membership::Points(Vec::new());
        let mut height = 1.0;
        let mut poisoned = true;
        for c in inner {
            match c.as_rule() {
                R::ident => name = c.as_str().to_string(),
                R::membership => {
                    if let Some(inner) = c.into_inner().next() {
                        if let Some((m, h)) = self.membership(inner) {
                            mf = m;
                            height = h;
                            poisoned = false;
                        }
                    }
                }
                _ => {}
            }
        }
        Stmt::Term {
            term: Term {
                name,
                span,
                mf,
                height,
            },
            poisoned,
        }
    }

    fn membership(&mut self, p: P) -> Option<(Membership, f64)> {
        match p.as_rule() {
            R::points => Some((Membership::Points(self.points(p)?), 1.0)),
            R::singletons => {
                let pts = p.into_inner().find(|c| c.as_rule() == R::points)?;
                Some((Membership::Singletons(self.points(pts)?), 1.0))
            }
            R::singleton => Some((Membership::Singleton(number(&p.into_inner().next()?)), 1.0)),
            R::function_mf => {
                let e = p.into_inner().find(|c| c.as_rule() == R::fn_expr)?;
                let text = e.as_str().trim().to_string();
                let expr = self.expr(e)?;
                Some((Membership::Function { text, expr }, 1.0))
            }
            R::shape => self.shape(p),
            _ => None,
        }
    }

    /// Numeric parameters; a variable parameter (jFuzzyLogic) is an error.
    fn params(&mut self, ps: Vec<P>) -> Option<Vec<f64>> {
        let mut out = Vec::with_capacity(ps.len());
        let mut ok = true;
        for p in ps {
            let v = p.into_inner().next()?;
            if v.as_rule() == R::number {
                out.push(number(&v));
            } else {
                let s = self.span(&v);
                self.err(
                    format!(
                        "membership function parameters must be numbers, found the name `{}` \
                         (jFuzzyLogic's variable parameters are not supported)",
                        v.as_str()
                    ),
                    s,
                );
                ok = false;
            }
        }
        ok.then_some(out)
    }

    fn points(&mut self, p: P) -> Option<Vec<(f64, f64)>> {
        let mut out = Vec::new();
        let mut ok = true;
        for pt in p.into_inner().filter(|c| c.as_rule() == R::point) {
            let ps: Vec<P> = pt
                .into_inner()
                .filter(|c| c.as_rule() == R::param)
                .collect();
            match self.params(ps) {
                Some(v) if v.len() == 2 => out.push((v[0], v[1])),
                _ => ok = false,
            }
        }
        ok.then_some(out)
    }

    fn shape(&mut self, p: P) -> Option<(Membership, f64)> {
        let mut inner = p.into_inner();
        let name_pair = inner.next()?;
        let name = name_pair.as_str();
        let name_span = self.span(&name_pair);
        let params = self.params(inner.collect())?;
        let n = params.len();
        match name {
            "Discrete" => {
                if n < 2 {
                    self.err(
                        format!("`Discrete` takes pairs `x y …` and an optional height, found {n} number{}", plural(n)),
                        name_span,
                    );
                    return None;
                }
                let h = if n % 2 == 1 { params[n - 1] } else { 1.0 };
                let pairs = params.chunks_exact(2).map(|c| (c[0], c[1])).collect();
                return Some((Membership::Discrete(pairs), h));
            }
            "Linear" => return Some((Membership::Linear(params), 1.0)),
            _ => {}
        }
        let Some((row, spelling)) = shapes::lookup(name) else {
            let hint = did_you_mean(name, &shapes::all_words());
            let mut d = Diagnostic::error(
                format!("unknown membership function `{name}`{hint}"),
                name_span,
            );
            if let Some(s) = shapes::fuzzylite_ignoring_case(name) {
                d = d.with_note(format!(
                    "fuzzylite names are case-sensitive: write `{}`",
                    s.word
                ));
            }
            self.diags.push(d);
            return None;
        };
        let arity = row
            .count
            .expect("a shape written `NAME p1 p2 …` has a fixed count");
        let fuzzylite = row.fuzzylite.is_some_and(|f| f.word == spelling.word);
        let with_height = fuzzylite && row.kind != ShapeKind::Constant;
        let build = |written: &[f64]| {
            let mut p = [0.0; 4];
            p[..arity].copy_from_slice(written);
            let p = (spelling.to_model)(p);
            Membership::from_params(row.kind, &p[..arity]).expect("the count is right")
        };
        if n == arity {
            Some((build(&params), 1.0))
        } else if with_height && n == arity + 1 {
            Some((build(&params[..arity]), params[n - 1]))
        } else {
            let (word, names) = (spelling.word, spelling.params);
            let msg = if with_height {
                format!(
                    "`{word}` takes {arity} parameters ({names}) and an optional height, found {n}"
                )
            } else {
                format!(
                    "`{word}` takes {arity} parameter{} ({names}), found {n}",
                    plural(arity)
                )
            };
            self.err(msg, name_span);
            None
        }
    }

    // ------------------------------------------------------------------ expressions

    fn expr(&mut self, p: P) -> Option<FnExpr> {
        let (e, _) = self.expr_depth(p)?;
        Some(e)
    }

    /// An expression and the depth of its tree (checked against [`MAX_DEPTH`]).
    fn expr_depth(&mut self, p: P) -> Option<(FnExpr, usize)> {
        self.guarded(p, Self::expr_inner)
    }

    /// `inner` on `p` inside the recursion guard: `None` past the nesting limit,
    /// and an error for a tree deeper than [`MAX_DEPTH`] (expressions and rule
    /// conditions alike).
    fn guarded<T>(
        &mut self,
        p: P,
        inner: impl FnOnce(&mut Self, P) -> Option<(T, usize)>,
    ) -> Option<(T, usize)> {
        let ok = self.enter(&p);
        let at = self.span(&p);
        let r = if ok { inner(self, p) } else { None };
        self.calls -= 1;
        match r {
            Some((_, d)) if d > MAX_DEPTH => {
                self.too_deep(at);
                None
            }
            r => r,
        }
    }

    fn expr_inner(&mut self, p: P) -> Option<(FnExpr, usize)> {
        match p.as_rule() {
            R::fn_expr | R::fn_product => {
                let mut inner = p.into_inner();
                let (mut acc, mut depth) = self.expr_depth(inner.next()?)?;
                while let Some(op) = inner.next() {
                    let (rhs, d) = self.expr_depth(inner.next()?)?;
                    let op = match op.as_str() {
                        "+" => BinOp::Add,
                        "-" => BinOp::Sub,
                        "*" => BinOp::Mul,
                        "/" => BinOp::Div,
                        _ => BinOp::Rem,
                    };
                    depth = depth.max(d) + 1;
                    if depth > MAX_DEPTH {
                        return Some((acc, depth));
                    }
                    acc = FnExpr::Binary(op, Box::new(acc), Box::new(rhs));
                }
                Some((acc, depth))
            }
            R::fn_unary => {
                let mut negs = 0;
                let mut value = None;
                for c in p.into_inner() {
                    if c.as_rule() == R::fn_neg {
                        negs += 1;
                    } else {
                        value = self.expr_depth(c);
                    }
                }
                let (mut v, depth) = value?;
                if depth + negs > MAX_DEPTH {
                    return Some((v, depth + negs));
                }
                for _ in 0..negs {
                    v = FnExpr::Neg(Box::new(v));
                }
                Some((v, depth + negs))
            }
            R::fn_power => {
                let mut inner = p.into_inner();
                let (base, d1) = self.expr_depth(inner.next()?)?;
                match (inner.next(), inner.next()) {
                    (Some(_), Some(e)) => {
                        let (exp, d2) = self.expr_depth(e)?;
                        let e = FnExpr::Binary(BinOp::Pow, Box::new(base), Box::new(exp));
                        Some((e, d1.max(d2) + 1))
                    }
                    _ => Some((base, d1)),
                }
            }
            R::fn_atom => {
                let c = p
                    .into_inner()
                    .find(|c| !matches!(c.as_rule(), R::lparen | R::rparen))?;
                self.expr_depth(c)
            }
            R::fn_number => Some((FnExpr::Number(p.as_str().parse().unwrap_or(f64::NAN)), 1)),
            R::fn_var => Some((FnExpr::Var(p.as_str().to_string()), 1)),
            R::fn_call => {
                let span = self.span(&p);
                let mut inner = p.into_inner();
                let name = inner.next()?;
                let mut args = Vec::new();
                let mut depth = 0;
                let mut ok = true;
                for a in inner.filter(|c| c.as_rule() == R::fn_expr) {
                    match self.expr_depth(a) {
                        Some((e, d)) => {
                            depth = depth.max(d);
                            args.push(e);
                        }
                        None => ok = false,
                    }
                }
                let canonical = self.function_name(&name, args.len(), span)?;
                ok.then_some((FnExpr::Call(canonical, args), depth + 1))
            }
            _ => None,
        }
    }

    /// The canonical (lower-case) function name. `LOG` (jFuzzyLogic) is `log10`,
    /// `log` (fuzzylite, case-sensitive) is the natural logarithm `ln`; `fabs` is `abs`.
    fn function_name(&mut self, name: &P, argc: usize, span: Span) -> Option<String> {
        let written = name.as_str();
        let lower = written.to_ascii_lowercase();
        let canonical = match lower.as_str() {
            "log" if written == "log" => "ln",
            "log" => "log10",
            "fabs" => "abs",
            other => other,
        };
        let Some(&(_, arity)) = FUNCTIONS.iter().find(|(n, _)| *n == lower) else {
            let all: Vec<&str> = FUNCTIONS.iter().map(|(n, _)| *n).collect();
            let hint = did_you_mean(written, &all);
            let s = self.span(name);
            self.err(format!("unknown function `{written}`{hint}"), s);
            return None;
        };
        if argc != arity {
            self.err(
                format!(
                    "`{written}` takes {arity} argument{}, found {argc}",
                    plural(arity)
                ),
                span,
            );
            return None;
        }
        Some(canonical.to_string())
    }

    // ------------------------------------------------------------------ rules

    fn rule(&mut self, inner: pest::iterators::Pairs<R>, span: Span) -> Rule {
        let mut label = None;
        let mut antecedent = None;
        let mut conclusions = Vec::new();
        for c in inner {
            match c.as_rule() {
                R::rule_label => label = Some(c.as_str().to_string()),
                R::condition => antecedent = self.condition(c),
                R::conclusions => {
                    for k in c.into_inner().filter(|k| k.as_rule() == R::conclusion) {
                        if let Some(k) = self.conclusion(k) {
                            conclusions.push(k);
                        }
                    }
                }
                _ => {}
            }
        }
        let antecedent = antecedent.unwrap_or_else(|| {
            Antecedent::Is(Proposition {
                var: String::new(),
                var_span: span,
                negated: false,
                hedges: Vec::new(),
                term: String::new(),
                term_span: span,
            })
        });
        make_rule(label, span, antecedent, conclusions)
    }

    fn condition(&mut self, p: P) -> Option<Antecedent> {
        let (a, _) = self.condition_depth(p)?;
        Some(a)
    }

    /// A condition and the depth of its tree (checked against [`MAX_DEPTH`]).
    fn condition_depth(&mut self, p: P) -> Option<(Antecedent, usize)> {
        self.guarded(p, Self::condition_inner)
    }

    /// `operand (AND|OR operand)*`, each operand `NOT* (( condition ) | proposition)`:
    /// NOT binds tightest, then AND, then OR; both operators are left-associative.
    fn condition_inner(&mut self, p: P) -> Option<(Antecedent, usize)> {
        match p.as_rule() {
            R::condition => {
                let mut ors: Vec<(Antecedent, usize)> = Vec::new();
                let mut and: Option<(Antecedent, usize)> = None;
                let mut nots = 0usize;
                let mut op_is_and = false;
                for c in p.into_inner() {
                    match c.as_rule() {
                        R::k_not => nots += 1,
                        R::k_and => op_is_and = true,
                        R::k_or => op_is_and = false,
                        R::lparen | R::rparen => {}
                        _ => {
                            let (mut e, mut d) = self.condition_depth(c)?;
                            if d + nots > MAX_DEPTH {
                                return Some((e, d + nots));
                            }
                            for _ in 0..nots {
                                e = Antecedent::Not(Box::new(e));
                            }
                            d += nots;
                            nots = 0;
                            and = Some(match and.take() {
                                Some((lhs, ld)) if op_is_and => {
                                    let depth = ld.max(d) + 1;
                                    if depth > MAX_DEPTH {
                                        return Some((lhs, depth));
                                    }
                                    (Antecedent::And(Box::new(lhs), Box::new(e)), depth)
                                }
                                Some(prev) => {
                                    ors.push(prev);
                                    (e, d)
                                }
                                None => (e, d),
                            });
                        }
                    }
                }
                ors.extend(and);
                let mut it = ors.into_iter();
                let (mut acc, mut depth) = it.next()?;
                for (e, d) in it {
                    depth = depth.max(d) + 1;
                    if depth > MAX_DEPTH {
                        return Some((acc, depth));
                    }
                    acc = Antecedent::Or(Box::new(acc), Box::new(e));
                }
                Some((acc, depth))
            }
            R::proposition => {
                let mut inner = p.into_inner();
                let var = inner.next()?;
                let part = self.is_part(inner, true)?;
                let prop = Proposition {
                    var: var.as_str().to_string(),
                    var_span: self.span(&var),
                    negated: part.negated,
                    hedges: part.hedges,
                    term: part.term,
                    term_span: part.term_span,
                };
                Some((Antecedent::Is(prop), 1))
            }
            _ => None,
        }
    }

    fn conclusion(&mut self, p: P) -> Option<Conclusion> {
        let mut inner = p.into_inner();
        let var = inner.next()?;
        let part = self.is_part(inner, false)?;
        if part.negated {
            self.err(
                "a conclusion cannot be negated: NOT belongs in the IF part",
                part.not_span,
            );
        }
        Some(Conclusion {
            var: var.as_str().to_string(),
            var_span: self.span(&var),
            hedges: part.hedges,
            term: part.term,
            term_span: part.term_span,
            weight: part.weight,
        })
    }

    /// What follows `x IS`: `[NOT] [hedges…] term [WITH w]`.
    fn is_part(&mut self, inner: pest::iterators::Pairs<R>, antecedent: bool) -> Option<IsPart> {
        let mut part = IsPart {
            negated: false,
            not_span: Span::default(),
            hedges: Vec::new(),
            term: String::new(),
            term_span: Span::default(),
            weight: None,
        };
        let mut ok = true;
        for c in inner {
            match c.as_rule() {
                R::k_not => {
                    part.negated = true;
                    part.not_span = self.span(&c);
                }
                R::hedge => match self.hedge(&c) {
                    Some(h) => part.hedges.push(h),
                    None => ok = false,
                },
                R::term_ident => {
                    part.term_span = self.span(&c);
                    if c.as_str().eq_ignore_ascii_case("any") {
                        if !antecedent {
                            self.err(
                                "`any` can only be used in the IF part of a rule",
                                part.term_span,
                            );
                            return None;
                        }
                        part.hedges.push(Hedge::Any);
                    } else {
                        part.term = c.as_str().to_string();
                    }
                }
                R::number => part.weight = Some(number(&c)),
                _ => {}
            }
        }
        ok.then_some(part)
    }

    fn hedge(&mut self, w: &P) -> Option<Hedge> {
        let found = operators::lookup(operators::HEDGES, w.as_str());
        if found.is_none() {
            let all = operators::words(operators::HEDGES);
            let hint = did_you_mean(w.as_str(), &all);
            let msg = if hint.is_empty() {
                format!(
                    "`{}` is not a hedge: only {} may stand between IS and the term",
                    w.as_str(),
                    all.join(", ")
                )
            } else {
                format!("unknown hedge `{}`{hint}", w.as_str())
            };
            let s = self.span(w);
            self.err(msg, s);
        }
        found
    }
}

fn nth_name(inner: pest::iterators::Pairs<R>) -> Option<P> {
    inner.into_iter().find(|c| c.as_rule() == R::name)
}

/// The value of a `number` token (the grammar guarantees the form).
pub(crate) fn number(p: &P) -> f64 {
    p.as_str().parse().unwrap_or(f64::NAN)
}

fn plural(n: usize) -> &'static str {
    if n == 1 {
        ""
    } else {
        "s"
    }
}

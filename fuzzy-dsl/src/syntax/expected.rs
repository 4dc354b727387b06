//! pest's "expected …" lists turned into sentences a user knows.

use super::grammar::Rule as R;
use super::tokens::{token_at, token_before};
use super::trivia::Trivia;
use crate::diag::Diagnostic;
use crate::model::{Hedge, Span};
use crate::names::keywords::is_keyword;
use crate::names::operators::HEDGES;
use crate::names::suggest::did_you_mean;
use crate::span::line_col;
use pest::error::{Error, ErrorVariant, InputLocation};

/// What the parser was doing, for words pest cannot know.
pub(crate) struct Context<'a> {
    /// The whole file.
    pub src: &'a str,
    /// Its comments.
    pub trivia: &'a Trivia,
    /// Offset of the parsed text in the file.
    pub base: usize,
    /// The statement keywords valid at this point (expands pest's `statement`).
    pub statements: &'a [&'static str],
}

/// The tokens around the place where pest stopped.
struct Site<'a> {
    src: &'a str,
    /// Where pest stopped (in the file).
    pos: usize,
    /// The token there, if any.
    found: Option<&'a str>,
    found_span: Span,
    /// The token before, and where it ends.
    prev: Option<&'a str>,
    prev_end: usize,
    prev_start: usize,
    /// The token before that.
    before_prev: Option<&'a str>,
}

impl<'a> Site<'a> {
    fn new(cx: &Context<'a>, pos: usize) -> Self {
        let src = cx.src;
        let found = token_at(src, pos);
        let prev_end = cx.trivia.token_end_before(src, pos);
        let prev = token_before(src, prev_end);
        let prev_start = prev_end - prev.map_or(0, str::len);
        let before_prev = token_before(src, cx.trivia.token_end_before(src, prev_start));
        Site {
            src,
            pos,
            found,
            found_span: Span::new(pos, pos + found.map_or(0, str::len)),
            prev,
            prev_end,
            prev_start,
            before_prev,
        }
    }

    /// Whether the previous token follows `IS`, `NOT` or a hedge (so it was read as a term).
    fn prev_after_is(&self) -> bool {
        self.before_prev.is_some_and(|b| {
            b.eq_ignore_ascii_case("IS") || b.eq_ignore_ascii_case("NOT") || is_hedge(b)
        })
    }

    fn prev_span(&self) -> Span {
        Span::new(self.prev_start, self.prev_end)
    }
}

/// Turns a pest error into one diagnostic.
pub(crate) fn diagnose(err: &Error<R>, cx: &Context) -> Diagnostic {
    let pos = cx.base
        + match err.location {
            InputLocation::Pos(p) => p,
            InputLocation::Span((s, _)) => s,
        };
    let positives: Vec<R> = match &err.variant {
        ErrorVariant::ParsingError { positives, .. } => positives.clone(),
        ErrorVariant::CustomError { message } => {
            // pest's own limits ("stack limit reached", "call limit reached").
            return Diagnostic::error(
                format!("the text nests too deeply to parse ({message})"),
                Span::new(pos, pos),
            );
        }
    };
    let site = Site::new(cx, pos);
    if let Some(tok) = site.found {
        let known = bad_number(&site, tok, &positives)
            .or_else(|| misplaced_word(&site, tok, &positives, cx))
            .or_else(|| {
                (tok == "=" && positives.contains(&R::assign)).then(|| {
                    Diagnostic::error(
                        format!("expected `:=` after {}, found `=`", show(site.prev)),
                        site.found_span,
                    )
                })
            });
        if let Some(d) = known {
            return d;
        }
    }
    expected_instead(&site, &positives, cx)
}

/// `1.2.3`, `5x` or `0,5` where a number should be.
fn bad_number(site: &Site, tok: &str, positives: &[R]) -> Option<Diagnostic> {
    let wants_number = positives.iter().any(|r| {
        matches!(
            r,
            R::number | R::param | R::fn_number | R::singleton | R::default_value
        )
    });
    if !wants_number {
        return None;
    }
    let numeric_start = tok
        .trim_start_matches(['+', '-'])
        .starts_with(|c: char| c.is_ascii_digit() || c == '.');
    if numeric_start && tok.parse::<f64>().is_err() {
        return Some(Diagnostic::error(
            format!("bad number `{tok}`"),
            site.found_span,
        ));
    }
    if tok == "," && site.prev.is_some_and(|p| p.parse::<f64>().is_ok()) {
        let (src, pos) = (site.src, site.pos);
        let after = token_at(src, pos + 1).unwrap_or("");
        if after.starts_with(|c: char| c.is_ascii_digit()) {
            let start = site.prev_start;
            let text = &src[start..pos + 1 + after.len()];
            return Some(Diagnostic::error(
                format!("bad number `{text}`: the decimal separator is `.`"),
                Span::new(start, pos + 1 + after.len()),
            ));
        }
    }
    None
}

/// A word in a rule where another kind of word belongs: a missing separator, a
/// keyword taken as a name, a word that is no hedge.
fn misplaced_word(site: &Site, tok: &str, positives: &[R], cx: &Context) -> Option<Diagnostic> {
    let prev = site.prev;
    // `… IS a b IS c`: the second word starts a new proposition, so a separator is missing.
    if tok.eq_ignore_ascii_case("IS") && prev.is_some_and(is_word) {
        let sep = if positives.contains(&R::k_then) {
            Some("AND, OR or THEN")
        } else if positives.contains(&R::conclusion_sep) {
            Some("`,` or AND")
        } else if positives.contains(&R::k_or) {
            Some("AND or OR")
        } else {
            None
        };
        if let Some(sep) = sep {
            return Some(Diagnostic::error(
                format!("expected {sep} before `{}`", prev.unwrap_or("")),
                site.prev_span(),
            ));
        }
    }
    let after_is = site.prev_after_is();
    let rule_word = |p: &&str| RULE_WORDS.iter().any(|k| k.eq_ignore_ascii_case(p));
    // `x IS OR …`: a keyword where the term should be (it was taken as the term).
    if let Some(p) = prev.filter(|p| after_is && rule_word(p)) {
        return Some(Diagnostic::error(
            format!(
                "expected a term name after {}, found `{p}`",
                show(site.before_prev)
            ),
            site.prev_span(),
        ));
    }
    // `THEN IS b`: a keyword where a variable should be (it was taken as the name).
    if let Some(p) = prev.filter(|p| positives.contains(&R::k_is) && rule_word(p)) {
        return Some(Diagnostic::error(
            format!(
                "expected a variable name after {}, found {}",
                show(site.before_prev),
                show(Some(p))
            ),
            site.prev_span(),
        ));
    }
    let after_term = positives.contains(&R::k_then) || positives.contains(&R::conclusion_sep);
    if !(after_term
        && is_word(tok)
        && !is_keyword(tok)
        && prev.is_some_and(|p| is_word(p) && !is_keyword(p)))
    {
        return None;
    }
    let next_pos = cx.trivia.skip(site.src, site.pos + tok.len());
    if token_at(site.src, next_pos).is_some_and(|n| n.eq_ignore_ascii_case("IS")) {
        // `… IS a  b IS c`: `b` starts the next proposition; a separator is missing.
        let sep = if positives.contains(&R::k_then) {
            "AND, OR or THEN"
        } else {
            "`,` or AND"
        };
        return Some(Diagnostic::error(
            format!("expected {sep} before `{tok}`"),
            site.found_span,
        ));
    }
    // `x IS quite tasty`: a word between IS and the term that is no hedge.
    after_is.then(|| {
        Diagnostic::error(
            format!(
                "`{}` is not a hedge: only not, very, somewhat, extremely, seldom or any \
                 may stand between IS and the term",
                prev.unwrap_or("")
            ),
            site.prev_span(),
        )
    })
}

/// `expected … after …, found …` from pest's list of what would have fitted, or
/// `unknown keyword` when the word found is close to one of them.
fn expected_instead(site: &Site, positives: &[R], cx: &Context) -> Diagnostic {
    let (src, prev) = (site.src, site.prev);
    let prev_upper = prev.map(str::to_ascii_uppercase);
    let prev_kw = prev_upper.as_deref().unwrap_or("");
    let (keywords, phrases) = expected_words(positives, prev, prev_kw, cx);

    // An unknown word where only keywords fit: most likely a misspelt keyword.
    if let Some(tok) = site.found {
        if phrases.is_empty() && !keywords.is_empty() && is_word(tok) {
            let hint = did_you_mean(tok, &keywords);
            if !hint.is_empty() {
                return Diagnostic::error(
                    format!("unknown keyword `{tok}`{}", hint.replace('`', "")),
                    site.found_span,
                );
            }
        }
    }

    let mut all: Vec<String> = phrases;
    all.extend(keywords.iter().map(ToString::to_string));
    let expected = join_or(&all);
    let found_text = match site.found {
        Some(t) => format!("`{t}`"),
        None => "the end of the file".to_string(),
    };
    let msg = match prev {
        Some(_) => format!(
            "expected {expected} after {}, found {found_text}",
            show(prev)
        ),
        None => format!("expected {expected}, found {found_text}"),
    };
    // A missing piece at the end of a line belongs right after the previous token.
    let at = match prev {
        Some(_) if line_col(src, site.prev_end).0 < line_col(src, site.pos).0 => {
            Span::new(site.prev_end, site.prev_end)
        }
        _ => site.found_span,
    };
    Diagnostic::error(msg, at)
}

/// The keywords and the phrases pest's `positives` stand for, without repeats.
fn expected_words(
    positives: &[R],
    prev: Option<&str>,
    prev_kw: &str,
    cx: &Context,
) -> (Vec<&'static str>, Vec<String>) {
    let mut keywords: Vec<&'static str> = Vec::new();
    let mut phrases: Vec<String> = Vec::new();
    // After a complete `x IS t`, pest also offers more words (hedges before a
    // term); they are never what the user missed.
    let continues = prev.is_some_and(|p| is_word(p) && !is_keyword(prev_kw));
    for r in positives {
        // `x IS NOT t`: NOT is optional there; the missing piece is the term.
        if matches!(r, R::k_not | R::hedge) && positives.contains(&R::term_ident) {
            continue;
        }
        if continues && matches!(r, R::term_ident | R::hedge | R::k_not) {
            continue;
        }
        match describe(*r, prev_kw) {
            Phrase::Keyword(k) => keywords.push(k),
            Phrase::Keywords(ks) => keywords.extend_from_slice(ks),
            Phrase::Statement => keywords.extend_from_slice(cx.statements),
            Phrase::Words(w) => phrases.push(w),
            Phrase::Skip => {}
        }
    }
    keywords.dedup();
    let mut seen = Vec::new();
    keywords.retain(|k| {
        let new = !seen.contains(k);
        seen.push(*k);
        new
    });
    phrases.dedup();
    (keywords, phrases)
}

enum Phrase {
    Keyword(&'static str),
    Keywords(&'static [&'static str]),
    Statement,
    Words(String),
    Skip,
}

fn describe(r: R, prev: &str) -> Phrase {
    use Phrase::*;
    let w = |s: &str| Words(s.to_string());
    match r {
        R::semi => w("`;`"),
        R::assign => w("`:=`"),
        R::colon => w("`:`"),
        R::lparen => w("`(`"),
        R::rparen => w("`)`"),
        R::comma => w("`,`"),
        R::dots => w("`..`"),
        R::pipe => w("`|`"),
        R::EOI => w("the end of the file"),
        R::fb_begin | R::k_function_block => Keyword("FUNCTION_BLOCK"),
        R::fb_end | R::k_end_function_block => Keyword("END_FUNCTION_BLOCK"),
        R::var_begin => Keywords(&["VAR_INPUT", "VAR_OUTPUT", "VAR"]),
        R::k_var_input => Keyword("VAR_INPUT"),
        R::k_var_output => Keyword("VAR_OUTPUT"),
        R::k_var => Keyword("VAR"),
        R::end_var | R::k_end_var => Keyword("END_VAR"),
        R::fuzzify_block | R::fuzzify_begin | R::k_fuzzify => Keyword("FUZZIFY"),
        R::end_fuzzify | R::k_end_fuzzify => Keyword("END_FUZZIFY"),
        R::defuzzify_block | R::defuzzify_begin | R::k_defuzzify => Keyword("DEFUZZIFY"),
        R::end_defuzzify | R::k_end_defuzzify => Keyword("END_DEFUZZIFY"),
        R::rule_block | R::ruleblock_begin | R::k_ruleblock => Keyword("RULEBLOCK"),
        R::end_ruleblock | R::k_end_ruleblock => Keyword("END_RULEBLOCK"),
        R::var_block => Keywords(&["VAR_INPUT", "VAR_OUTPUT", "VAR"]),
        R::function_block => Keyword("FUNCTION_BLOCK"),
        R::option_block | R::k_option => Keyword("OPTION"),
        R::k_end_option => Keyword("END_OPTION"),
        R::term_def | R::k_term => Keyword("TERM"),
        R::range_def | R::k_range => Keyword("RANGE"),
        R::method_def | R::k_method => Keyword("METHOD"),
        R::default_def | R::k_default => Keyword("DEFAULT"),
        R::accu_def | R::k_accu => Keyword("ACCU"),
        R::act_def | R::k_act => Keyword("ACT"),
        R::and_def => Keyword("AND"),
        R::or_def => Keyword("OR"),
        R::enabled_def | R::k_enabled => Keyword("ENABLED"),
        R::lock_def | R::k_lock => Keyword("LOCK"),
        R::rule_def | R::k_rule => Keyword("RULE"),
        R::k_if => Keyword("IF"),
        R::k_then => Keyword("THEN"),
        R::k_is => Keyword("IS"),
        R::k_and => Keyword("AND"),
        R::k_or => Keyword("OR"),
        R::k_not => Keyword("NOT"),
        R::k_with => Keyword("WITH"),
        R::k_singletons => Keyword("SINGLETONS"),
        R::k_function => Keyword("FUNCTION"),
        R::statement => Statement,
        R::var_decl | R::var_names | R::var_name => w("a variable declaration (`name : REAL;`)"),
        R::type_name => w("a type such as REAL"),
        R::number | R::param | R::fn_number | R::singleton => w("a number"),
        R::default_value => w("a number or NC"),
        R::nc => w("NC"),
        R::membership | R::points | R::point | R::shape => w(
            "a membership function (a point list, a number or a shape such as TRIAN or Triangle)",
        ),
        R::param_var => w("a number"),
        R::block_name => Skip,
        R::rule_label => w("a rule number"),
        R::condition | R::proposition => w("a condition (`variable IS term`)"),
        R::conclusions | R::conclusion => w("a conclusion (`variable IS term`)"),
        R::conclusion_sep => w("`,` or AND"),
        R::rule_ident => w("a variable name"),
        R::term_ident | R::hedge => w("a term name"),
        R::ident => match prev {
            "TERM" => w("a term name"),
            "FUZZIFY" => w("the name of an input variable"),
            "DEFUZZIFY" => w("the name of an output variable"),
            _ => w("a name"),
        },
        R::name => match prev {
            "METHOD" => w("a defuzzification method (COG, COGS, COA, LM, RM, MM)"),
            "ACCU" => w("an accumulation method (MAX, BSUM, NSUM, PROBOR, SUM, …)"),
            "ACT" => w("an activation method (MIN or PROD)"),
            "AND" => w("an AND operator (MIN, PROD, BDIF, …)"),
            "OR" => w("an OR operator (MAX, ASUM, BSUM, …)"),
            "ENABLED" => w("TRUE or FALSE"),
            "LOCK" | "|" => w("PREVIOUS or RANGE"),
            ":=" => w("a membership function"),
            _ => w("a name"),
        },
        R::fn_expr
        | R::fn_product
        | R::fn_unary
        | R::fn_power
        | R::fn_atom
        | R::fn_call
        | R::fn_var
        | R::fn_neg => w("an expression"),
        R::fn_add_op | R::fn_mul_op | R::fn_pow_op => w("an operator"),
        _ => Skip,
    }
}

/// `a`, `a or b`, `a, b or c`.
fn join_or(items: &[String]) -> String {
    match items {
        [] => "something else".to_string(),
        [a] => a.clone(),
        [rest @ .., last] => format!("{} or {last}", rest.join(", ")),
    }
}

/// Words that end a term inside a rule.
const RULE_WORDS: &[&str] = &[
    "IF",
    "IS",
    "THEN",
    "AND",
    "OR",
    "NOT",
    "WITH",
    "RULE",
    "END_RULEBLOCK",
];

/// A hedge other than `not` and `any` (which read as keyword and term there).
fn is_hedge(t: &str) -> bool {
    HEDGES
        .iter()
        .filter(|h| !matches!(h.value, Hedge::Not | Hedge::Any))
        .flat_map(|h| h.words)
        .any(|h| h.eq_ignore_ascii_case(t))
}

fn is_word(t: &str) -> bool {
    t.starts_with(|c: char| c.is_alphabetic() || c == '_')
}

/// How a previous token reads in a message: keywords bare, anything else quoted.
fn show(prev: Option<&str>) -> String {
    match prev {
        Some(p) if is_keyword(p) => p.to_ascii_uppercase(),
        Some(p) => format!("`{p}`"),
        None => String::new(),
    }
}

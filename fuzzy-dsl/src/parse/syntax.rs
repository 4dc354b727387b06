//! pest's "expected …" lists turned into sentences a user knows.

use super::grammar::Rule as R;
use super::names::did_you_mean;
use super::trivia::Trivia;
use crate::diag::{line_col, Diagnostic};
use crate::model::Span;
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
    let src = cx.src;
    let found = token_at(src, pos);
    let prev_end = cx.trivia.token_end_before(src, pos);
    let prev = token_before(src, prev_end);
    let prev_upper = prev.map(|p| p.to_ascii_uppercase());
    let prev_kw = prev_upper.as_deref().unwrap_or("");

    let found_span = Span::new(pos, pos + found.map_or(0, str::len));
    // A missing piece at the end of a line belongs right after the previous token.
    let at = match prev {
        Some(_) if line_col(src, prev_end).0 < line_col(src, pos).0 => {
            Span::new(prev_end, prev_end)
        }
        _ => found_span,
    };

    let wants_number = positives.iter().any(|r| {
        matches!(
            r,
            R::number | R::param | R::fn_number | R::singleton | R::default_value
        )
    });
    if let Some(tok) = found {
        let numeric_start = tok
            .trim_start_matches(['+', '-'])
            .starts_with(|c: char| c.is_ascii_digit() || c == '.');
        if wants_number && numeric_start && tok.parse::<f64>().is_err() {
            return Diagnostic::error(format!("bad number `{tok}`"), found_span);
        }
        if tok == "," && wants_number && prev.is_some_and(|p| p.parse::<f64>().is_ok()) {
            let after = token_at(src, pos + 1).unwrap_or("");
            if after.starts_with(|c: char| c.is_ascii_digit()) {
                let start = prev_end - prev.map_or(0, str::len);
                let text = &src[start..pos + 1 + after.len()];
                return Diagnostic::error(
                    format!("bad number `{text}`: the decimal separator is `.`"),
                    Span::new(start, pos + 1 + after.len()),
                );
            }
        }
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
                let start = prev_end - prev.map_or(0, str::len);
                return Diagnostic::error(
                    format!("expected {sep} before `{}`", prev.unwrap_or("")),
                    Span::new(start, prev_end),
                );
            }
        }
        let prev_start = prev_end - prev.map_or(0, str::len);
        let before_prev = token_before(src, cx.trivia.token_end_before(src, prev_start));
        let after_is = before_prev.is_some_and(|b| {
            b.eq_ignore_ascii_case("IS") || b.eq_ignore_ascii_case("NOT") || is_hedge(b)
        });
        // `x IS OR …`: a keyword where the term should be (it was taken as the term).
        if let Some(p) =
            prev.filter(|p| after_is && RULE_WORDS.iter().any(|k| k.eq_ignore_ascii_case(p)))
        {
            return Diagnostic::error(
                format!(
                    "expected a term name after {}, found `{p}`",
                    show(before_prev)
                ),
                Span::new(prev_start, prev_end),
            );
        }
        // `THEN IS b`: a keyword where a variable should be (it was taken as the name).
        if let Some(p) = prev.filter(|p| {
            positives.contains(&R::k_is) && RULE_WORDS.iter().any(|k| k.eq_ignore_ascii_case(p))
        }) {
            return Diagnostic::error(
                format!(
                    "expected a variable name after {}, found {}",
                    show(before_prev),
                    show(Some(p))
                ),
                Span::new(prev_start, prev_end),
            );
        }
        let after_term = positives.contains(&R::k_then) || positives.contains(&R::conclusion_sep);
        if after_term
            && is_word(tok)
            && !is_keyword(tok)
            && prev.is_some_and(|p| is_word(p) && !is_keyword(p))
        {
            let next_pos = cx.trivia.skip(src, pos + tok.len());
            if token_at(src, next_pos).is_some_and(|n| n.eq_ignore_ascii_case("IS")) {
                // `… IS a  b IS c`: `b` starts the next proposition; a separator is missing.
                let sep = if positives.contains(&R::k_then) {
                    "AND, OR or THEN"
                } else {
                    "`,` or AND"
                };
                return Diagnostic::error(format!("expected {sep} before `{tok}`"), found_span);
            }
            if after_is {
                // `x IS quite tasty`: a word between IS and the term that is no hedge.
                return Diagnostic::error(
                    format!(
                        "`{}` is not a hedge: only not, very, somewhat, extremely, seldom or any \
                         may stand between IS and the term",
                        prev.unwrap_or("")
                    ),
                    Span::new(prev_start, prev_end),
                );
            }
        }
        if tok == "=" && positives.contains(&R::assign) {
            return Diagnostic::error(
                format!("expected `:=` after {}, found `=`", show(prev)),
                found_span,
            );
        }
    }

    let mut keywords: Vec<&'static str> = Vec::new();
    let mut phrases: Vec<String> = Vec::new();
    // After a complete `x IS t`, pest also offers more words (hedges before a
    // term); they are never what the user missed.
    let continues = prev.is_some_and(|p| is_word(p) && !KEYWORDS.contains(&prev_kw));
    for r in &positives {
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

    // An unknown word where only keywords fit: most likely a misspelt keyword.
    if let Some(tok) = found {
        if phrases.is_empty() && !keywords.is_empty() && is_word(tok) {
            let hint = did_you_mean(tok, &keywords);
            if !hint.is_empty() {
                return Diagnostic::error(
                    format!("unknown keyword `{tok}`{}", hint.replace('`', "")),
                    found_span,
                );
            }
        }
    }

    let mut all: Vec<String> = phrases;
    all.extend(keywords.iter().map(|k| k.to_string()));
    let expected = join_or(&all);
    let found_text = match found {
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
    Diagnostic::error(msg, at)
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

fn is_hedge(t: &str) -> bool {
    ["very", "somewhat", "extremely", "seldom"]
        .iter()
        .any(|h| h.eq_ignore_ascii_case(t))
}

fn is_keyword(t: &str) -> bool {
    KEYWORDS.iter().any(|k| k.eq_ignore_ascii_case(t))
}

fn is_word(t: &str) -> bool {
    t.starts_with(|c: char| c.is_alphabetic() || c == '_')
}

const KEYWORDS: &[&str] = &[
    "FUNCTION_BLOCK",
    "END_FUNCTION_BLOCK",
    "VAR_INPUT",
    "VAR_OUTPUT",
    "VAR",
    "END_VAR",
    "FUZZIFY",
    "END_FUZZIFY",
    "DEFUZZIFY",
    "END_DEFUZZIFY",
    "RULEBLOCK",
    "END_RULEBLOCK",
    "TERM",
    "RANGE",
    "METHOD",
    "DEFAULT",
    "ACCU",
    "ACT",
    "AND",
    "OR",
    "NOT",
    "IF",
    "THEN",
    "IS",
    "WITH",
    "RULE",
    "ENABLED",
    "LOCK",
    "OPTION",
    "END_OPTION",
];

/// How a previous token reads in a message: keywords bare, anything else quoted.
fn show(prev: Option<&str>) -> String {
    match prev {
        Some(p) if KEYWORDS.iter().any(|k| k.eq_ignore_ascii_case(p)) => p.to_ascii_uppercase(),
        Some(p) => format!("`{p}`"),
        None => String::new(),
    }
}

/// The token starting at `pos`: a word or number, `:=`, `..`, or one character.
pub(crate) fn token_at(src: &str, pos: usize) -> Option<&str> {
    let rest = src.get(pos..)?;
    let first = rest.chars().next()?;
    let numberish = |c: char| c.is_alphanumeric() || matches!(c, '_' | '.' | '+' | '-');
    let len = if first.is_alphabetic() || first == '_' {
        rest.find(|c: char| !(c.is_alphanumeric() || c == '_'))
            .unwrap_or(rest.len())
    } else if first.is_ascii_digit()
        || (matches!(first, '.' | '+' | '-') && rest[1..].starts_with(|c: char| c.is_ascii_digit()))
    {
        // A number-like run (so that `1.2.3` or `5x` shows whole), but `0..10` stops at `..`.
        let mut end = first.len_utf8();
        let mut last = first;
        for c in rest[end..].chars() {
            if !numberish(c)
                || (c == '.' && rest[end + 1..].starts_with('.'))
                || (matches!(c, '+' | '-') && !matches!(last, 'e' | 'E'))
            {
                break;
            }
            end += c.len_utf8();
            last = c;
        }
        end
    } else if rest.starts_with(":=") || rest.starts_with("..") {
        2
    } else {
        first.len_utf8()
    };
    Some(&rest[..len])
}

/// The token that ends at `end`.
fn token_before(src: &str, end: usize) -> Option<&str> {
    if end == 0 {
        return None;
    }
    let before = &src[..end];
    let word_start = before
        .char_indices()
        .rev()
        .find(|&(_, c)| !(c.is_alphanumeric() || c == '_' || c == '.'))
        .map_or(0, |(i, c)| i + c.len_utf8());
    if word_start < end {
        // `0..10`: the previous token of `)` search stays a number; trim a leading `..`.
        let w = &before[word_start..];
        return Some(w.trim_start_matches('.'));
    }
    if before.ends_with(":=") || before.ends_with("..") {
        return Some(&before[end - 2..]);
    }
    let c = before.chars().next_back()?;
    Some(&before[end - c.len_utf8()..])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tokens() {
        assert_eq!(token_at("1.2.3 x", 0), Some("1.2.3"));
        assert_eq!(token_at("0..10", 0), Some("0"));
        assert_eq!(token_at(":= 3", 0), Some(":="));
        assert_eq!(token_at("1e-3;", 0), Some("1e-3"));
        assert_eq!(token_at("abc_1;", 0), Some("abc_1"));
        assert_eq!(token_at("", 0), None);
        assert_eq!(token_before("x IS", 4), Some("IS"));
        assert_eq!(token_before("a :=", 4), Some(":="));
    }
}

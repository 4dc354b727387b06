//! The FCL keywords: one row per word, saying where it may stand. The statement
//! splitter (`syntax::boundary`), the statement reader's "did you mean" and the
//! grammar's "expected …" messages (`syntax::expected`) all read this table.
//!
//! `OPTIONS` and `END_OPTIONS` are spellings that the grammar accepts for
//! `OPTION` and `END_OPTION` (jFuzzyLogic writes both). They are keywords
//! everywhere (the grammar reserves them) and start a statement like `OPTION`,
//! but messages and suggestions offer only the canonical spelling.

use std::sync::OnceLock;

/// Where a keyword may stand.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Place {
    /// Starts a statement when it begins a line (`FUZZIFY`, `TERM`, `RULE`, …).
    Statement,
    /// Starts a statement only before a `:` (`AND : MIN;`); elsewhere it joins
    /// the conditions of a rule.
    Setting,
    /// Only inside a statement (`IF`, `IS`, `NOT`, … in a rule; `END_OPTION`
    /// after an option body).
    Inner,
}

/// One keyword.
#[derive(Debug, Clone, Copy)]
pub struct Keyword {
    /// The word (FCL keywords are case-insensitive).
    pub word: &'static str,
    /// Where it may stand.
    pub place: Place,
    /// An accepted alternative spelling that messages and suggestions never offer.
    pub alias: bool,
}

const fn kw(word: &'static str, place: Place) -> Keyword {
    Keyword {
        word,
        place,
        alias: false,
    }
}

const fn alias(word: &'static str, place: Place) -> Keyword {
    Keyword {
        word,
        place,
        alias: true,
    }
}

use Place::{Inner, Setting, Statement};

/// Every keyword; the statement keywords in the order messages list them.
pub const KEYWORDS: &[Keyword] = &[
    kw("FUNCTION_BLOCK", Statement),
    kw("END_FUNCTION_BLOCK", Statement),
    kw("VAR_INPUT", Statement),
    kw("VAR_OUTPUT", Statement),
    kw("VAR", Statement),
    kw("END_VAR", Statement),
    kw("FUZZIFY", Statement),
    kw("END_FUZZIFY", Statement),
    kw("DEFUZZIFY", Statement),
    kw("END_DEFUZZIFY", Statement),
    kw("RULEBLOCK", Statement),
    kw("END_RULEBLOCK", Statement),
    kw("OPTION", Statement),
    alias("OPTIONS", Statement),
    kw("TERM", Statement),
    kw("RANGE", Statement),
    kw("METHOD", Statement),
    kw("DEFAULT", Statement),
    kw("ACCU", Statement),
    kw("ACT", Statement),
    kw("AND", Setting),
    kw("OR", Setting),
    kw("ENABLED", Statement),
    kw("LOCK", Statement),
    kw("RULE", Statement),
    kw("NOT", Inner),
    kw("IF", Inner),
    kw("THEN", Inner),
    kw("IS", Inner),
    kw("WITH", Inner),
    kw("END_OPTION", Inner),
    alias("END_OPTIONS", Inner),
];

fn find(word: &str) -> Option<&'static Keyword> {
    KEYWORDS.iter().find(|k| k.word.eq_ignore_ascii_case(word))
}

/// Whether `word` is a keyword (any case, aliases included).
pub fn is_keyword(word: &str) -> bool {
    find(word).is_some()
}

/// Whether `word` always starts a statement at the start of a line.
pub fn starts_statement(word: &str) -> bool {
    find(word).is_some_and(|k| k.place == Statement)
}

/// Whether `word` may start a statement (with or without a `:` after it).
pub fn is_statement_word(word: &str) -> bool {
    find(word).is_some_and(|k| k.place != Inner)
}

/// The canonical words that always start a statement, for "did you mean".
pub fn statement_suggestions() -> impl Iterator<Item = &'static str> {
    KEYWORDS
        .iter()
        .filter(|k| k.place == Statement && !k.alias)
        .map(|k| k.word)
}

/// Every canonical statement keyword, in table order (for "expected …" when the
/// context is unknown).
pub fn statements() -> &'static [&'static str] {
    static WORDS: OnceLock<Vec<&'static str>> = OnceLock::new();
    WORDS.get_or_init(|| {
        KEYWORDS
            .iter()
            .filter(|k| k.place != Inner && !k.alias)
            .map(|k| k.word)
            .collect()
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_word_once_and_the_places_as_the_grammar_has_them() {
        for k in KEYWORDS {
            assert_eq!(KEYWORDS.iter().filter(|o| o.word == k.word).count(), 1);
        }
        assert!(starts_statement("options") && is_keyword("END_OPTIONS"));
        assert!(!statements().contains(&"OPTIONS"));
        assert!(!statement_suggestions().any(|w| w == "OPTIONS"));
        assert!(is_statement_word("and") && !starts_statement("AND"));
        assert!(!is_statement_word("THEN") && is_keyword("then"));
        assert_eq!(statements().len(), 24);
        assert!(!is_keyword("TRIAN"));
    }
}

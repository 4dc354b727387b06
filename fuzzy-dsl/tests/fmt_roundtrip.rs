//! `fcl fmt` round trips on real files: the 18 fuzzylite examples, every accepted
//! file of the project's own corpus (`tests/corpus/`), and every file of the
//! external jFuzzyLogic corpus that parses (ignored when that corpus is absent). For each file the formatted text parses to
//! an equal model, formatting it again changes nothing, and every comment text
//! survives.

mod fmt_common;
mod own_corpus;

use fmt_common::{fuzzylite_examples, jfuzzylogic_corpus, sorted_by_kind};
use fuzzy_dsl::format::format_iec;
use fuzzy_dsl::parse::parse;
use std::path::Path;

/// Checks one file; returns `false` when the original does not parse.
fn round_trip(path: &Path) -> bool {
    let src = std::fs::read_to_string(path).unwrap();
    let Ok(original) = parse(&src) else {
        return false;
    };
    let name = path.display();
    let once = format_iec(&original, Some(&src));
    let reparsed = parse(&once).unwrap_or_else(|d| {
        panic!(
            "{name}: formatted text does not parse:\n{}\n{once}",
            fuzzy_dsl::diag::render_all(&d, &once, "formatted")
        )
    });
    // The canonical order groups declarations by kind; nothing else moves.
    let (mut a, mut b) = (original.clone(), reparsed.clone());
    a.comments.clear();
    b.comments.clear();
    assert_eq!(
        sorted_by_kind(a),
        sorted_by_kind(b),
        "{name}: model changed\n{once}"
    );

    let twice = format_iec(&reparsed, Some(&once));
    assert_eq!(once, twice, "{name}: formatting is not idempotent");

    let mut before: Vec<&str> = original.comments.iter().map(|c| c.text.as_str()).collect();
    let mut after: Vec<&str> = reparsed.comments.iter().map(|c| c.text.as_str()).collect();
    before.sort_unstable();
    after.sort_unstable();
    assert_eq!(before, after, "{name}: comments changed\n{once}");
    true
}

#[test]
fn fuzzylite_examples_round_trip() {
    let files = fuzzylite_examples();
    assert_eq!(files.len(), 18, "expected the 18 fuzzylite examples");
    for path in &files {
        assert!(round_trip(path), "{}: does not parse", path.display());
    }
}

#[test]
fn own_corpus_round_trips() {
    let files = own_corpus::accepted_paths();
    assert_eq!(files.len(), own_corpus::ACCEPTED.len());
    for path in &files {
        assert!(round_trip(path), "{}: does not parse", path.display());
    }
}

#[test]
#[cfg_attr(
    not(fcl_corpus),
    ignore = "external jFuzzyLogic corpus not found; set FCL_CORPUS_DIR"
)]
fn jfuzzylogic_corpus_round_trips() {
    let files = jfuzzylogic_corpus();
    let parsed = files.iter().filter(|p| round_trip(p)).count();
    eprintln!(
        "{parsed} of {} corpus files parse and round-trip",
        files.len()
    );
    // Most of the corpus parses; the rest is rejected with a diagnostic (see `fcl check`).
    assert!(
        parsed * 10 >= files.len() * 8,
        "only {parsed} of {} corpus files parse",
        files.len()
    );
}

#[test]
fn project_rule_files_round_trip() {
    let files = fmt_common::fcl_files(&fmt_common::workspace().join("rules"));
    assert!(!files.is_empty(), "no rule files in rules/");
    for path in &files {
        assert!(round_trip(path), "{}: does not parse", path.display());
    }
}

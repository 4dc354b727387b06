//! "Did you mean" suggestions for words that are not among the known ones.

/// Up to two candidates close to `word` (case-insensitive Jaro-Winkler ≥ 0.8),
/// kept in `candidates` order, e.g. `TRIANGLE` → `TRIAN`, `Triangle`.
pub fn suggest<'a>(word: &str, candidates: &[&'a str]) -> Vec<&'a str> {
    let w = word.to_ascii_lowercase();
    let mut scored: Vec<(f64, usize, &str)> = candidates
        .iter()
        .enumerate()
        .filter(|(_, c)| **c != word)
        .map(|(i, c)| (strsim::jaro_winkler(&w, &c.to_ascii_lowercase()), i, *c))
        .filter(|(s, _, _)| *s >= 0.8)
        .collect();
    scored.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
    scored.truncate(2);
    scored.sort_by_key(|&(_, i, _)| i);
    scored.into_iter().map(|(_, _, c)| c).collect()
}

/// The closest candidate to `word` (case-insensitive Jaro-Winkler ≥ 0.8).
pub fn best<'a>(word: &str, candidates: &[&'a str]) -> Option<&'a str> {
    let w = word.to_ascii_lowercase();
    candidates
        .iter()
        .map(|c| (strsim::jaro_winkler(&w, &c.to_ascii_lowercase()), *c))
        .filter(|(s, _)| *s >= 0.8)
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, c)| c)
}

/// `; did you mean `A` or `B`?` (empty when there is nothing close).
pub fn did_you_mean(word: &str, candidates: &[&str]) -> String {
    let s = suggest(word, candidates);
    match s.as_slice() {
        [] => String::new(),
        [a] => format!("; did you mean `{a}`?"),
        [a, b, ..] => format!("; did you mean `{a}` or `{b}`?"),
    }
}

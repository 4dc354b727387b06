//! Each file in `tests/malformed/` is one mistake users make (its `// mistake:`
//! line says which); its `// expect:` lines list exactly the errors `load`
//! reports, as `line:col: error: message`.

use std::collections::HashSet;
use std::path::Path;

#[test]
fn malformed_files_report_exactly_the_expected_errors() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/malformed");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .expect("tests/malformed exists")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "fcl"))
        .collect();
    files.sort();
    assert!(files.len() >= 40, "only {} malformed files", files.len());

    let mut mistakes = HashSet::new();
    let mut failures = Vec::new();
    for path in &files {
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let src = std::fs::read_to_string(path).expect("readable");
        let mistake = src
            .lines()
            .find_map(|l| l.strip_prefix("// mistake: "))
            .unwrap_or_else(|| panic!("{name}: no `// mistake:` line"));
        assert!(
            mistakes.insert(mistake.to_string()),
            "{name}: mistake repeated"
        );
        let expected: Vec<&str> = src
            .lines()
            .filter_map(|l| l.strip_prefix("// expect: "))
            .collect();
        assert!(!expected.is_empty(), "{name}: no `// expect:` line");
        let Err(diags) = fuzzy_dsl::load(&src) else {
            failures.push(format!("{name}: accepted, expected {expected:?}"));
            continue;
        };
        // Rendering works on every diagnostic (and never panics).
        let text = fuzzy_dsl::diag::render_all(&diags, &src, &name);
        assert!(text.starts_with(&format!("{name}:")), "{text}");
        let got: Vec<String> = diags
            .iter()
            .filter(|d| d.is_error())
            .map(|d| {
                let (l, c) = d.line_col(&src);
                format!("{l}:{c}: error: {}", d.message)
            })
            .collect();
        if got != expected {
            failures.push(format!(
                "{name}:\n  expected {expected:#?}\n  got      {got:#?}"
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

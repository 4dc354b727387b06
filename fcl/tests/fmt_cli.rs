//! The `fcl fmt` command line: printing, `--check`, `--write`, `--dialect` and errors.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const MESSY: &str = "function_block t
var_input x:real; end_var
var_output y:real; end_var
fuzzify x term lo := trian 0 0 10; term hi := trian 0 10 10; end_fuzzify
defuzzify y range := (0 .. 10); term lo := trian 0 0 10; term hi := trian 0 10 10;
  method : cog; accu : max; default := 0; end_defuzzify
ruleblock r and : min; act : min;
  rule 1 : if x is lo then y is hi;   // inverse
  rule 2 : if x is hi then y is lo;
end_ruleblock
end_function_block
";

fn fcl(args: &[&str], file: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_fcl"))
        .args(args)
        .arg(file)
        .output()
        .unwrap()
}

fn scratch(test: &str, content: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("fcl-fmt-cli-{test}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("rules.fcl");
    std::fs::write(&path, content).unwrap();
    path
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

#[test]
fn prints_canonical_fcl_and_leaves_the_file_alone() {
    let path = scratch("print", MESSY);
    let out = fcl(&["fmt"], &path);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.starts_with("FUNCTION_BLOCK t\n\nVAR_INPUT\n    x : REAL;\nEND_VAR\n"),
        "{text}"
    );
    assert!(
        text.contains("    RULE 1 : IF x IS lo THEN y IS hi; // inverse\n"),
        "{text}"
    );
    assert!(text.contains("    TERM lo := Triangle 0 0 10;\n"), "{text}");
    assert_eq!(std::fs::read_to_string(&path).unwrap(), MESSY);
}

#[test]
fn check_fails_on_an_unformatted_file_and_names_it() {
    let path = scratch("check", MESSY);
    let out = fcl(&["fmt", "--check"], &path);
    assert_eq!(out.status.code(), Some(1));
    assert!(out.stdout.is_empty());
    assert_eq!(stderr(&out), format!("{}: not formatted\n", path.display()));
}

#[test]
fn write_rewrites_the_file_and_then_check_passes() {
    let path = scratch("write", MESSY);
    let printed = fcl(&["fmt"], &path).stdout;
    let out = fcl(&["fmt", "--write"], &path);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(out.stdout.is_empty());
    assert_eq!(std::fs::read(&path).unwrap(), printed);
    let out = fcl(&["fmt", "--check"], &path);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(out.stderr.is_empty());
}

#[test]
fn syntax_errors_are_reported_with_their_position() {
    let path = scratch(
        "error",
        "FUNCTION_BLOCK t\nVAR_INPUT\n  x REAL;\nEND_VAR\nEND_FUNCTION_BLOCK\n",
    );
    for args in [&["fmt"][..], &["fmt", "--check"], &["fmt", "--write"]] {
        let out = fcl(args, &path);
        assert_eq!(out.status.code(), Some(1), "{args:?}");
        let err = stderr(&out);
        assert!(
            err.starts_with(&format!("{}:3:", path.display())),
            "{args:?}: {err}"
        );
        assert!(err.contains("error:"), "{err}");
    }
}

#[test]
fn fuzzylite_dialect_prints_fuzzylite_rules_or_explains_what_is_missing() {
    let path = scratch("dialect", MESSY);
    let out = fcl(&["fmt", "--dialect", "fuzzylite"], &path);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("  RULE 1 : if x is lo then y is hi // inverse\n"),
        "{text}"
    );
    assert!(text.contains("  ACCU : MAX;\n"), "{text}");

    // fuzzylite has no OPTION blocks, so this is an error at the block.
    let with_option = MESSY.replace(
        "end_function_block",
        "option seed = 1 end_option\nend_function_block",
    );
    let path = scratch("dialect-error", &with_option);
    let out = fcl(&["fmt", "--dialect", "fuzzylite"], &path);
    assert_eq!(out.status.code(), Some(1));
    assert!(out.stdout.is_empty());
    let err = stderr(&out);
    let expected = format!(
        "{}:11:1: error: fuzzylite has no OPTION blocks",
        path.display()
    );
    assert!(err.starts_with(&expected), "{err}");
}

#[test]
fn write_and_check_cannot_be_combined() {
    let path = scratch("conflict", MESSY);
    let out = fcl(&["fmt", "--write", "--check"], &path);
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(std::fs::read_to_string(&path).unwrap(), MESSY);
}

#[test]
fn the_projects_own_rule_files_are_formatted() {
    let rules = Path::new(env!("CARGO_MANIFEST_DIR")).join("../rules");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&rules)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "fcl"))
        .collect();
    files.sort();
    assert!(files.len() >= 2, "rules/*.fcl: {files:?}");
    for f in &files {
        let out = fcl(&["fmt", "--check"], f);
        assert!(
            out.status.success(),
            "{} is not in canonical form: run `fcl fmt --write {}`\n{}",
            f.display(),
            f.display(),
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

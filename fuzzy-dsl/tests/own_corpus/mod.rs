//! The project's own FCL corpus in `tests/corpus/` (jFuzzyLogic/IEC dialect,
//! written for these tests): which files are accepted, which are rejected and
//! with exactly which errors. Used by `parse_own_corpus.rs`, `corpus_features.rs`
//! and the `fmt_*` tests.

#![allow(dead_code)]

use std::path::{Path, PathBuf};

/// `tests/corpus/`.
pub fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/corpus")
}

/// The text of one corpus file.
pub fn read(name: &str) -> String {
    let p = dir().join(name);
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// Every `.fcl` file name on disk, sorted.
pub fn files_on_disk() -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir())
        .expect("readable corpus")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".fcl"))
        .collect();
    names.sort();
    names
}

/// The paths of the accepted files.
pub fn accepted_paths() -> Vec<PathBuf> {
    ACCEPTED.iter().map(|n| dir().join(n)).collect()
}

/// Files that pass `fuzzy_dsl::load` (warnings allowed).
pub const ACCEPTED: &[&str] = &[
    "aquarium_heater.fcl",
    "battery_charger.fcl",
    "bike_gears_crlf.fcl",
    "espresso_sugeno.fcl",
    "ferry_rudder.fcl",
    "greenhouse_misting.fcl",
    "kiln_lowercase.fcl",
    "orchard_two_blocks.fcl",
    "parcel_sorter.fcl",
    "pond_pump.fcl",
    "shape_gallery.fcl",
    "ski_lift_norms.fcl",
    "solar_tracker_range.fcl",
    "standby_no_rules.fcl",
];

/// Files that are rejected, why, and every error (`line:col: error: message`).
pub const REJECTED: &[(&str, &str, &[&str])] = &[
    (
        "reject_default_without_assign.fcl",
        "`DEFAULT = 1` without `:=` (and without `;`) is not FCL",
        &["14:13: error: expected `:=` after DEFAULT, found `=`"],
    ),
    (
        "reject_duplicate_rule_number.fcl",
        "two rules are numbered 3 in the same rule block",
        &["33:5: error: duplicate rule number 3 in RULEBLOCK `air`"],
    ),
    (
        "reject_point_variable.fcl",
        "point lists whose x values are input variables (a jFuzzyLogic extension the model cannot express)",
        &[
            "9:25: error: membership function parameters must be numbers, found the name `neap_mark` (jFuzzyLogic's variable parameters are not supported)",
            "10:20: error: membership function parameters must be numbers, found the name `neap_mark` (jFuzzyLogic's variable parameters are not supported)",
            "10:35: error: membership function parameters must be numbers, found the name `spring_mark` (jFuzzyLogic's variable parameters are not supported)",
        ],
    ),
    (
        "reject_shape_parameter_variable.fcl",
        "GAUSS parameters given by input variables (a jFuzzyLogic extension the model cannot express)",
        &[
            "14:28: error: membership function parameters must be numbers, found the name `preferred_lux` (jFuzzyLogic's variable parameters are not supported)",
            "14:42: error: membership function parameters must be numbers, found the name `tolerance` (jFuzzyLogic's variable parameters are not supported)",
        ],
    ),
];

/// The errors of `fuzzy_dsl::load` on `src`, as `line:col: error: message`.
pub fn errors(src: &str) -> Vec<String> {
    match fuzzy_dsl::load(src) {
        Ok(_) => Vec::new(),
        Err(diags) => diags
            .iter()
            .filter(|d| d.is_error())
            .map(|d| {
                let (l, c) = d.line_col(src);
                format!("{l}:{c}: error: {}", d.message)
            })
            .collect(),
    }
}

//! The project's own corpus (`tests/corpus/`, jFuzzyLogic/IEC dialect, written for
//! these tests): every accepted file passes `fuzzy_dsl::load`, every rejected file
//! gives exactly the listed errors, and the jFuzzyLogic constructs land in the
//! model as they mean. These are the checks `parse_jfuzzylogic_corpus.rs` makes on
//! the external corpus, on files that are always there.

mod own_corpus;

use fuzzy_dsl::model::*;
use own_corpus::{errors, read, ACCEPTED, REJECTED};

fn block(name: &str, index: usize) -> FunctionBlock {
    let (mut f, _) = fuzzy_dsl::load(&read(name)).expect("valid");
    f.blocks.remove(index)
}

fn mf(fb: &FunctionBlock, var: &str, term: &str) -> Membership {
    fb.variable(var)
        .and_then(|v| v.term(term))
        .map(|t| t.mf.clone())
        .unwrap_or_else(|| panic!("no term {var}.{term}"))
}

#[test]
fn the_table_covers_exactly_the_files_on_disk() {
    let mut listed: Vec<String> = ACCEPTED
        .iter()
        .map(ToString::to_string)
        .chain(REJECTED.iter().map(|r| r.0.to_string()))
        .collect();
    listed.sort();
    let before = listed.len();
    listed.dedup();
    assert_eq!(listed.len(), before, "a file is listed twice");
    assert_eq!(listed, own_corpus::files_on_disk());
    assert_eq!((ACCEPTED.len(), REJECTED.len()), (14, 4));
}

#[test]
fn accepted_files_pass_load() {
    for name in ACCEPTED {
        let src = read(name);
        if let Err(d) = fuzzy_dsl::load(&src) {
            panic!("{}", fuzzy_dsl::diag::render_all(&d, &src, name));
        }
    }
}

#[test]
fn rejected_files_give_exactly_these_errors() {
    for (name, why, expected) in REJECTED {
        let got = errors(&read(name));
        assert_eq!(got, *expected, "{name} ({why})");
    }
}

#[test]
fn accu_in_the_rule_block_weights_and_point_lists() {
    let fb = block("greenhouse_misting.fcl", 0);
    let rb = &fb.rule_blocks[0];
    assert_eq!(rb.name, "misting");
    assert_eq!(
        (rb.and, rb.act, rb.accu),
        (Some(TNorm::Min), Some(Activation::Min), Some(SNorm::Max))
    );
    let w: Vec<Option<f64>> = rb.rules.iter().map(|r| r.weight).collect();
    assert_eq!(w, [None, Some(0.7), None, Some(0.45)]);
    assert_eq!(
        mf(&fb, "mist_seconds", "short"),
        Membership::Points(vec![(2.0, 0.0), (8.0, 1.0), (14.0, 0.0)])
    );
    // The output's own DEFUZZIFY block has no ACCU: it stays in the rule block.
    let out = fb.variable("mist_seconds").unwrap();
    assert_eq!(out.defuzzify.as_ref().unwrap().accu, None);

    // Several conclusions with commas; the WITH at the end weighs the rule.
    let fb = block("battery_charger.fcl", 0);
    let rules = &fb.rule_blocks[0].rules;
    let heads: Vec<Vec<(&str, &str)>> = rules
        .iter()
        .map(|r| {
            r.conclusions
                .iter()
                .map(|c| (c.var.as_str(), c.term.as_str()))
                .collect()
        })
        .collect();
    assert_eq!(heads[0], [("current", "fast"), ("fan", "breeze")]);
    assert_eq!(heads[1], [("current", "standard"), ("fan", "still")]);
    assert_eq!(heads[3], [("current", "trickle")]);
    assert_eq!(rules[2].weight, Some(0.9));
}

#[test]
fn jfuzzylogic_shapes_map_onto_the_model() {
    let fb = block("shape_gallery.fcl", 0);
    let cases = [
        (
            "tri",
            "low",
            Membership::Triangle {
                a: 1.0,
                b: 3.0,
                c: 7.0,
            },
        ),
        (
            "trap",
            "mid",
            Membership::Trapezoid {
                a: 2.0,
                b: 4.5,
                c: 6.0,
                d: 9.5,
            },
        ),
        // GBELL width slope centre.
        (
            "bell",
            "wide",
            Membership::Bell {
                center: 7.0,
                width: 3.0,
                slope: 5.0,
            },
        ),
        (
            "bell",
            "narrow",
            Membership::Bell {
                center: 1.0,
                width: 0.5,
                slope: 2.0,
            },
        ),
        (
            "normal",
            "around_six",
            Membership::Gaussian {
                mean: 6.0,
                sigma: 1.5,
            },
        ),
        (
            "twosided",
            "plateau",
            Membership::GaussianProduct {
                mean_a: 3.0,
                sigma_a: 0.5,
                mean_b: 7.0,
                sigma_b: 2.5,
            },
        ),
        // SIGM gain inflection.
        (
            "logistic",
            "falling",
            Membership::Sigmoid {
                inflection: 12.0,
                slope: -3.0,
            },
        ),
        // DSIGM gain1 centre1 gain2 centre2.
        (
            "notch",
            "hump",
            Membership::SigmoidDifference {
                left: 2.0,
                rising: 6.0,
                falling: 3.0,
                right: 8.0,
            },
        ),
        // COSINE half-width centre: support centre ± half-width.
        (
            "wave",
            "crest",
            Membership::Cosine {
                center: 10.0,
                width: 5.0,
            },
        ),
        ("spike", "exactly_four", Membership::Singleton(4.0)),
        (
            "polyline",
            "zigzag",
            Membership::Points(vec![
                (0.0, 0.0),
                (1.0, 0.6),
                (2.0, 0.2),
                (3.5, 1.0),
                (5.0, 0.0),
            ]),
        ),
    ];
    for (var, term, expected) in cases {
        assert_eq!(mf(&fb, var, term), expected, "{var}.{term}");
    }
    // Several kinds of shape in one variable keep their written order.
    let assorted: Vec<&str> = fb
        .variable("assorted")
        .unwrap()
        .terms
        .iter()
        .map(|t| t.name.as_str())
        .collect();
    assert_eq!(assorted, ["a", "b", "c", "d"]);

    let fb = block("parcel_sorter.fcl", 0);
    assert_eq!(
        mf(&fb, "chute", "heavy_lane"),
        Membership::Singletons(vec![(3.0, 0.5), (4.0, 1.0), (5.0, 0.25)])
    );
}

fn negated(a: &Antecedent) -> bool {
    match a {
        Antecedent::Is(p) => p.negated,
        Antecedent::Not(x) => negated(x),
        Antecedent::And(x, y) | Antecedent::Or(x, y) => negated(x) || negated(y),
    }
}

#[test]
fn not_forms_and_parentheses() {
    let fb = block("ferry_rudder.fcl", 0);
    let rb = &fb.rule_blocks[0];
    assert_eq!(
        (rb.and, rb.act),
        (Some(TNorm::Prod), Some(Activation::Prod))
    );
    let a: Vec<&Antecedent> = rb.rules.iter().map(|r| &r.antecedent).collect();
    // NOT(drift IS port OR drift IS starboard)
    let Antecedent::Not(inner) = a[0] else {
        panic!("{:?}", a[0])
    };
    assert!(matches!(inner.as_ref(), Antecedent::Or(..)));
    // NOT(drift IS on_line) AND NOT(drift IS starboard)
    let Antecedent::And(l, r) = a[1] else {
        panic!("{:?}", a[1])
    };
    assert!(matches!(l.as_ref(), Antecedent::Not(_)) && matches!(r.as_ref(), Antecedent::Not(_)));
    // NOT drift IS on_line AND …: NOT binds tighter than AND.
    let Antecedent::And(l, _) = a[2] else {
        panic!("{:?}", a[2])
    };
    assert!(matches!(l.as_ref(), Antecedent::Not(x) if matches!(x.as_ref(), Antecedent::Is(_))));
    // current IS NOT slack is a negated proposition, not a NOT node.
    let Antecedent::And(_, r) = a[3] else {
        panic!("{:?}", a[3])
    };
    assert!(matches!(r.as_ref(), Antecedent::Is(p) if p.negated && p.term == "slack"));
    assert!(!negated(a[0]) && negated(a[3]));
    // ((drift IS port) AND (current IS strong)) OR (…): the parentheses group.
    let Antecedent::Or(l, r) = a[4] else {
        panic!("{:?}", a[4])
    };
    assert!(matches!(l.as_ref(), Antecedent::And(..)) && matches!(r.as_ref(), Antecedent::And(..)));
}

#[test]
fn range_after_a_declaration_and_after_the_terms() {
    let fb = block("solar_tracker_range.fcl", 0);
    assert_eq!(
        fb.variables[0].kind,
        VarKind::Output,
        "outputs declared first"
    );
    let sun = fb.variable("sun_offset").unwrap();
    assert_eq!(sun.range, Some((-30.0, 30.0)));
    let step = fb.variable("tilt_step").unwrap();
    assert_eq!(step.range, Some((-2.5, 2.5)));
    assert_eq!(step.defuzzify.as_ref().unwrap().default.value, 0.0);
    assert_eq!(
        mf(&fb, "tilt_step", "back"),
        Membership::Triangle {
            a: -2.4999999999999996,
            b: -1.2500000000000002,
            c: 0.0
        }
    );
    assert_eq!(fb.variable("cloud_cover").unwrap().range, None);
}

#[test]
fn takagi_sugeno_functions() {
    let fb = block("espresso_sugeno.fcl", 0);
    let out = fb.outputs().next().expect("output");
    assert_eq!(
        out.defuzzify.as_ref().and_then(|d| d.method),
        Some(DefuzzMethod::WeightedAverage),
        "COGF is a weighted average"
    );
    assert!(out
        .terms
        .iter()
        .all(|t| matches!(t.mf, Membership::Function { .. })));
    let Membership::Function { expr, .. } = mf(&fb, "grind_step", "settle") else {
        unreachable!()
    };
    // 0.4 * EXP(…) + ABS(…) * 0.05
    let FnExpr::Binary(BinOp::Add, l, r) = expr else {
        panic!("{expr:?}")
    };
    assert!(
        matches!(*l, FnExpr::Binary(BinOp::Mul, _, ref call) if matches!(call.as_ref(), FnExpr::Call(..)))
    );
    assert!(
        matches!(*r, FnExpr::Binary(BinOp::Mul, ref call, _) if matches!(call.as_ref(), FnExpr::Call(..)))
    );
}

#[test]
fn gaussian_outputs_without_range_get_the_jfuzzylogic_universe() {
    let fb = block("aquarium_heater.fcl", 0);
    let out = fb.variable("heater_duty").expect("output");
    assert_eq!(out.range, None);
    // GAUSS 2 3 … GAUSS 80 5: mean ± 4σ.
    assert_eq!(fuzzy_dsl::validate::universe(out), Some((-10.0, 100.0)));
}

#[test]
fn several_rule_blocks_keep_their_own_and() {
    let fb = block("ski_lift_norms.fcl", 0);
    let blocks: Vec<(&str, Option<TNorm>)> = fb
        .rule_blocks
        .iter()
        .map(|rb| (rb.name.as_str(), rb.and))
        .collect();
    assert_eq!(
        blocks,
        [
            ("bounded", Some(TNorm::BoundedDifference)),
            ("drastic", Some(TNorm::DrasticProduct)),
            ("nilpotent", Some(TNorm::NilpotentMinimum)),
            ("hamacher", Some(TNorm::HamacherProduct)),
        ]
    );
}

#[test]
fn several_function_blocks_an_unnamed_rule_block_and_unnumbered_rules() {
    let (file, _) = fuzzy_dsl::load(&read("orchard_two_blocks.fcl")).unwrap();
    let names: Vec<&str> = file.blocks.iter().map(|b| b.name.as_str()).collect();
    assert_eq!(names, ["dew_classes", "wind_machine"]);
    assert!(file.blocks[0].rule_blocks.is_empty());
    assert_eq!(file.blocks[0].outputs().count(), 0);
    let rb = &file.blocks[1].rule_blocks[0];
    assert_eq!(rb.name, "");
    assert_eq!(rb.rules.len(), 2);
    assert!(rb.rules.iter().all(|r| r.label.is_none()));
}

#[test]
fn keywords_in_any_case_and_tight_punctuation() {
    let fb = block("kiln_lowercase.fcl", 0);
    assert_eq!(fb.name, "kiln");
    assert_eq!(fb.inputs().count(), 1);
    assert_eq!(
        mf(&fb, "temp_error", "overshoot"),
        Membership::Triangle {
            a: -120.0,
            b: -60.0,
            c: 0.0
        }
    );
    let rb = &fb.rule_blocks[0];
    assert_eq!(rb.accu, Some(SNorm::Max));
    let labels: Vec<Option<&str>> = rb.rules.iter().map(|r| r.label.as_deref()).collect();
    assert_eq!(labels, [Some("01"), Some("02"), Some("03")]);
    let out = fb.variable("burner").unwrap().defuzzify.as_ref().unwrap();
    assert_eq!(
        (out.method, out.default.value),
        (Some(DefuzzMethod::Cog), 5.0)
    );
}

#[test]
fn a_windows_file_reads_like_its_unix_twin() {
    let src = read("bike_gears_crlf.fcl");
    assert!(src.starts_with('\u{FEFF}') && src.contains("\r\n") && !src.ends_with('\n'));
    let unix = src.trim_start_matches('\u{FEFF}').replace("\r\n", "\n") + "\n";
    let a = fuzzy_dsl::load(&src).expect("valid").0;
    let b = fuzzy_dsl::load(&unix).expect("valid").0;
    // Spans compare equal by design, so this compares the content.
    assert_eq!(a, b);
    assert_eq!(
        mf(&a.blocks[0], "cadence", "spinning"),
        Membership::Points(vec![(90.0, 0.0), (110.0, 1.0), (130.0, 1.0)])
    );
}

#[test]
fn defaults_methods_and_missing_settings() {
    let fb = block("battery_charger.fcl", 0);
    let fan = fb.variable("fan").unwrap().defuzzify.as_ref().unwrap();
    assert!(fan.default.keep_previous, "DEFAULT := NC");
    assert_eq!(fan.method, Some(DefuzzMethod::Cogs));

    let fb = block("pond_pump.fcl", 0);
    let pump = fb.variable("pump").unwrap();
    let d = pump.defuzzify.as_ref().unwrap();
    assert_eq!((d.method, d.default.value), (Some(DefuzzMethod::Cog), 0.0));
    assert_eq!(pump.terms.len(), 3, "terms after METHOD and DEFAULT");
    assert_eq!(
        mf(&fb, "pump", "rest"),
        Membership::Triangle {
            a: 0.0,
            b: 0.0,
            c: 0.0
        }
    );
    let lamp = fb.variable("lamp").unwrap().defuzzify.as_ref().unwrap();
    assert_eq!(lamp.method, None);
    assert!(!lamp.default.explicit);
    assert_eq!(fb.rule_blocks[0].act, None);

    let fb = block("standby_no_rules.fcl", 0);
    let out = fb.variable("setpoint").unwrap();
    assert!(out.terms.is_empty() && fb.rule_blocks.is_empty());
    assert_eq!(out.defuzzify.as_ref().unwrap().default.value, 21.5);
}

/// `build.rs` says how many tests it skips without the external corpus; that
/// number is the count of tests marked to be ignored then.
#[test]
fn the_build_script_counts_the_tests_it_skips() {
    let needle = concat!("not(", "fcl_corpus)");
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests");
    let mut marked = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "rs") {
            marked += std::fs::read_to_string(&path)
                .unwrap()
                .matches(needle)
                .count();
        }
    }
    let announced: usize = env!("FCL_CORPUS_SKIPPED").parse().unwrap();
    assert_eq!(marked, announced);
}

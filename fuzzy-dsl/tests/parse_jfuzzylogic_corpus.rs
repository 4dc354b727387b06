//! The external jFuzzyLogic corpus (64 files from the jFuzzyLogic repository, not
//! part of this repository): every file passes `fcl check`, or is rejected with
//! exactly the errors listed here, each with the reason it is rejected. The
//! build script looks for it at `$FCL_CORPUS_DIR`, else at
//! `../shared/fcl-corpus/jfuzzylogic` next to the workspace; when it is absent
//! these tests are ignored. `parse_own_corpus.rs` runs the same kinds of checks on
//! the project's own corpus, always.

use fuzzy_dsl::model::*;
use std::path::PathBuf;

/// The corpus directory the build script found (`FCL_CORPUS_DIR`, or
/// `../shared/fcl-corpus/jfuzzylogic` next to the workspace); without it every
/// test here is ignored.
fn corpus() -> PathBuf {
    PathBuf::from(env!("FCL_CORPUS_RESOLVED"))
}

fn read(name: &str) -> String {
    let p = corpus().join(name);
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// Files that pass `fcl check` (warnings allowed).
const ACCEPTED: &[&str] = &[
    "fcl_QoS_LarsenQoSFewRules.fcl",
    "fcl_QoS_LarsenQoSManyRules.fcl",
    "fcl_QoS_MamdaniQoSFewRules.fcl",
    "fcl_QoS_MamdaniQoSManyRules.fcl",
    "fcl_QoS_SingletonQoSFewRules.fcl",
    "fcl_QoS_SingletonQoSManyRules.fcl",
    "fcl_QoS_TSQoSFewRules.fcl",
    "fcl_QoS_TSQoSManyRules.fcl",
    "fcl_bathTub.fcl",
    "fcl_block.fcl",
    "fcl_ip.fcl",
    "fcl_ip2.fcl",
    "fcl_membershipFunctionsDemo.fcl",
    "fcl_qurat.fcl",
    "fcl_robot.fcl",
    "fcl_robot_optimized.fcl",
    "fcl_s2.fcl",
    "fcl_scarledOLD.fcl",
    "fcl_testDeMorgan_1.fcl",
    "fcl_testDeMorgan_2.fcl",
    "fcl_testDeMorgan_3.fcl",
    "fcl_testDeMorgan_4.fcl",
    "fcl_testDeMorgan_5.fcl",
    "fcl_testDeMorgan_6.fcl",
    "fcl_tipper.fcl",
    "fcl_tipper_with.fcl",
    "fcl_trust_LarsenFewRules.fcl",
    "fcl_trust_LarsenManyRules.fcl",
    "fcl_trust_MamdaniFewRules.fcl",
    "fcl_trust_MamdaniManyRules.fcl",
    "fcl_trust_SingletonFewRules.fcl",
    "fcl_trust_SingletonManyRules.fcl",
    "fcl_trust_TSFewRules.fcl",
    "fcl_trust_TSManyRules.fcl",
    "fcl_z.fcl",
    "html_fcl_tipper.fcl",
    "paper_caseStudy_robot.fcl",
    "src_net_sourceforge_jFuzzyLogic_demo_dynamics_IP_ip2.fcl",
    "src_net_sourceforge_jFuzzyLogic_demo_dynamics_arm_arm.fcl",
    "src_net_sourceforge_jFuzzyLogic_demo_dynamics_block_block.fcl",
    "src_net_sourceforge_jFuzzyLogic_demo_dynamics_tipper.fcl",
    "tests_junit1.fcl",
    "tests_junit2.fcl",
    "tests_junit3.fcl",
    "tests_junit4.fcl",
    "tests_junit_cosine.fcl",
    "tests_junit_dsigm.fcl",
    "tests_junit_gauss.fcl",
    "tests_junit_gbell.fcl",
    "tests_junit_piecewise_linear.fcl",
    "tests_junit_shashankrao.fcl",
    "tests_junit_sigmoid.fcl",
    "tests_junit_singletons.fcl",
    "tests_junit_tipper.fcl",
    "tests_junit_trape.fcl",
    "tests_junit_triang.fcl",
    "tests_noRules.fcl",
    "tests_tipper.fcl",
];

/// Files that are rejected, why, and every error (`line:col: error: message`).
const REJECTED: &[(&str, &str, &[&str])] = &[
    (
        "fcl_cinthia.fcl",
        "membership parameters given by input variables (a jFuzzyLogic extension the model cannot express)",
        &[
            "22:24: error: membership function parameters must be numbers, found the name `meanGood` (jFuzzyLogic's variable parameters are not supported)",
            "22:33: error: membership function parameters must be numbers, found the name `stdGood` (jFuzzyLogic's variable parameters are not supported)",
        ],
    ),
    (
        "fcl_qualify.fcl",
        "two rules are numbered 12 in the same rule block",
        &["106:2: error: duplicate rule number 12 in RULEBLOCK `No1`"],
    ),
    (
        "fcl_qualify_optimized.fcl",
        "two rules are numbered 12 in the same rule block",
        &["89:2: error: duplicate rule number 12 in RULEBLOCK `No1`"],
    ),
    (
        "tests_junit_functions.fcl",
        "`DEFAULT = 0` without `:=` (and without `;`) is not FCL",
        &["26:10: error: expected `:=` after DEFAULT, found `=`"],
    ),
    (
        "tests_membershipWithVariables.fcl",
        "point lists whose x values are input variables (a jFuzzyLogic extension the model cannot express)",
        &[
            "18:22: error: membership function parameters must be numbers, found the name `low` (jFuzzyLogic's variable parameters are not supported)",
            "18:31: error: membership function parameters must be numbers, found the name `mid` (jFuzzyLogic's variable parameters are not supported)",
            "19:18: error: membership function parameters must be numbers, found the name `low` (jFuzzyLogic's variable parameters are not supported)",
            "19:27: error: membership function parameters must be numbers, found the name `mid` (jFuzzyLogic's variable parameters are not supported)",
            "19:36: error: membership function parameters must be numbers, found the name `high` (jFuzzyLogic's variable parameters are not supported)",
            "20:16: error: membership function parameters must be numbers, found the name `mid` (jFuzzyLogic's variable parameters are not supported)",
            "20:25: error: membership function parameters must be numbers, found the name `high` (jFuzzyLogic's variable parameters are not supported)",
        ],
    ),
    (
        "tests_on_line_variable.fcl",
        "point lists whose x values are input variables (a jFuzzyLogic extension the model cannot express)",
        &[
            "19:36: error: membership function parameters must be numbers, found the name `inputZeroMin` (jFuzzyLogic's variable parameters are not supported)",
            "20:19: error: membership function parameters must be numbers, found the name `inputZeroMin` (jFuzzyLogic's variable parameters are not supported)",
            "20:37: error: membership function parameters must be numbers, found the name `inputZeroMed` (jFuzzyLogic's variable parameters are not supported)",
            "20:55: error: membership function parameters must be numbers, found the name `inputZeroMax` (jFuzzyLogic's variable parameters are not supported)",
            "21:24: error: membership function parameters must be numbers, found the name `inputZeroMax` (jFuzzyLogic's variable parameters are not supported)",
        ],
    ),
];

fn errors(src: &str) -> Vec<String> {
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

#[test]
#[cfg_attr(
    not(fcl_corpus),
    ignore = "external jFuzzyLogic corpus not found; set FCL_CORPUS_DIR"
)]
fn the_table_covers_exactly_the_64_files() {
    let mut on_disk: Vec<String> = std::fs::read_dir(corpus())
        .expect("readable corpus")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".fcl"))
        .collect();
    on_disk.sort();
    let mut listed: Vec<String> = ACCEPTED
        .iter()
        .map(ToString::to_string)
        .chain(REJECTED.iter().map(|r| r.0.to_string()))
        .collect();
    listed.sort();
    assert_eq!(on_disk.len(), 64);
    assert_eq!(listed, on_disk);
}

#[test]
#[cfg_attr(
    not(fcl_corpus),
    ignore = "external jFuzzyLogic corpus not found; set FCL_CORPUS_DIR"
)]
fn accepted_files_pass_check() {
    for name in ACCEPTED {
        let src = read(name);
        if let Err(d) = fuzzy_dsl::load(&src) {
            panic!("{}", fuzzy_dsl::diag::render_all(&d, &src, name));
        }
    }
}

#[test]
#[cfg_attr(
    not(fcl_corpus),
    ignore = "external jFuzzyLogic corpus not found; set FCL_CORPUS_DIR"
)]
fn rejected_files_give_exactly_these_errors() {
    for (name, why, expected) in REJECTED {
        let got = errors(&read(name));
        assert_eq!(got, *expected, "{name} ({why})");
    }
}

fn block(name: &str) -> FunctionBlock {
    let (mut f, _) = fuzzy_dsl::load(&read(name)).expect("valid");
    f.blocks.remove(0)
}

#[test]
#[cfg_attr(
    not(fcl_corpus),
    ignore = "external jFuzzyLogic corpus not found; set FCL_CORPUS_DIR"
)]
fn tipper_keeps_accu_in_the_rule_block_and_weights() {
    let fb = block("fcl_tipper.fcl");
    let rb = &fb.rule_blocks[0];
    assert_eq!(rb.name, "No1");
    assert_eq!(rb.accu, Some(SNorm::Max));
    assert_eq!(
        fb.variable("tip")
            .and_then(|v| v.term("average"))
            .map(|t| &t.mf),
        Some(&Membership::Points(vec![
            (10.0, 0.0),
            (15.0, 1.0),
            (20.0, 0.0)
        ]))
    );
    let fb = block("fcl_tipper_with.fcl");
    let w: Vec<Option<f64>> = fb.rule_blocks[0].rules.iter().map(|r| r.weight).collect();
    assert_eq!(&w[..2], [Some(0.8), Some(0.5)]);
}

#[test]
#[cfg_attr(
    not(fcl_corpus),
    ignore = "external jFuzzyLogic corpus not found; set FCL_CORPUS_DIR"
)]
fn jfuzzylogic_shapes_map_onto_the_model() {
    let fb = block("fcl_membershipFunctionsDemo.fcl");
    let mf = |v: &str, t: &str| fb.variable(v).and_then(|v| v.term(t)).map(|t| t.mf.clone());
    // GBELL a b mean: width a, slope b, centre mean.
    assert_eq!(
        mf("inVar4", "poor"),
        Some(Membership::Bell {
            center: 2.0,
            width: 2.0,
            slope: 4.0
        })
    );
    assert_eq!(
        mf("inVar5", "good"),
        Some(Membership::Gaussian {
            mean: 5.0,
            sigma: 2.0
        })
    );
    assert_eq!(
        mf("inVar5_1", "excellent"),
        Some(Membership::GaussianProduct {
            mean_a: 8.0,
            sigma_a: 2.0,
            mean_b: 12.0,
            sigma_b: 5.0
        })
    );
    // SIGM gain t0.
    assert_eq!(
        mf("inVar6", "poor"),
        Some(Membership::Sigmoid {
            inflection: 3.0,
            slope: -4.0
        })
    );
    assert_eq!(mf("inVar7", "good"), Some(Membership::Singleton(5.0)));
    assert_eq!(
        mf("inVar3", "good"),
        Some(Membership::Trapezoid {
            a: 3.0,
            b: 4.0,
            c: 5.0,
            d: 6.0
        })
    );

    let fb = block("tests_junit_cosine.fcl");
    let t = &fb
        .variables
        .iter()
        .find(|v| !v.terms.is_empty())
        .expect("terms")
        .terms;
    // COSINE net_max offset: support offset ± net_max.
    assert_eq!(
        t[1].mf,
        Membership::Cosine {
            center: 4.0,
            width: 8.0
        }
    );

    let fb = block("tests_junit_dsigm.fcl");
    let t = &fb
        .variables
        .iter()
        .find(|v| !v.terms.is_empty())
        .expect("terms")
        .terms;
    assert_eq!(
        t[2].mf,
        Membership::SigmoidDifference {
            left: 8.0,
            rising: 1.0,
            falling: 5.0,
            right: 9.0
        }
    );
}

#[test]
#[cfg_attr(
    not(fcl_corpus),
    ignore = "external jFuzzyLogic corpus not found; set FCL_CORPUS_DIR"
)]
fn not_forms_and_parentheses() {
    let fb = block("fcl_testDeMorgan_1.fcl");
    let rules = &fb.rule_blocks[0].rules;
    // NOT(x1 IS value OR x2 IS value2)
    let Antecedent::Not(inner) = &rules[0].antecedent else {
        panic!("{:?}", rules[0].antecedent)
    };
    assert!(matches!(inner.as_ref(), Antecedent::Or(..)));
    // NOT(x1 IS value) AND NOT(x2 IS value2)
    let Antecedent::And(a, b) = &rules[1].antecedent else {
        panic!("{:?}", rules[1].antecedent)
    };
    assert!(matches!(a.as_ref(), Antecedent::Not(_)) && matches!(b.as_ref(), Antecedent::Not(_)));
    assert_eq!(fb.rule_blocks[0].and, Some(TNorm::Min));

    let fb = block("fcl_testDeMorgan_4.fcl");
    assert_eq!(fb.rule_blocks[0].and, Some(TNorm::DrasticProduct));

    let fb = block("fcl_QoS_LarsenQoSManyRules.fcl");
    let has_is_not = fb.rule_blocks[0].rules.iter().any(|r| {
        fn walk(a: &Antecedent) -> bool {
            match a {
                Antecedent::Is(p) => p.negated,
                Antecedent::Not(x) => walk(x),
                Antecedent::And(x, y) | Antecedent::Or(x, y) => walk(x) || walk(y),
            }
        }
        walk(&r.antecedent)
    });
    assert!(has_is_not, "`clarity IS NOT high` is a negated proposition");
}

#[test]
#[cfg_attr(
    not(fcl_corpus),
    ignore = "external jFuzzyLogic corpus not found; set FCL_CORPUS_DIR"
)]
fn range_after_a_declaration_and_functions() {
    let fb = block("fcl_z.fcl");
    let t = fb.variable("temperature").expect("temperature");
    assert_eq!(t.range, Some((100.0, 150.0)));

    let fb = block("fcl_QoS_TSQoSFewRules.fcl");
    let out = fb.outputs().next().expect("output");
    assert_eq!(
        out.defuzzify.as_ref().and_then(|d| d.method),
        Some(DefuzzMethod::WeightedAverage)
    );
    assert!(out
        .terms
        .iter()
        .all(|t| matches!(t.mf, Membership::Function { .. })));
}

#[test]
#[cfg_attr(
    not(fcl_corpus),
    ignore = "external jFuzzyLogic corpus not found; set FCL_CORPUS_DIR"
)]
fn gaussian_outputs_without_range_get_the_jfuzzylogic_universe() {
    let fb = block("fcl_QoS_MamdaniQoSFewRules.fcl");
    let out = fb.variable("service_quality").expect("output");
    assert_eq!(out.range, None);
    // GAUSS 0 1 … GAUSS 5 1: mean ± 4σ.
    assert_eq!(fuzzy_dsl::validate::universe(out), Some((-4.0, 9.0)));
}

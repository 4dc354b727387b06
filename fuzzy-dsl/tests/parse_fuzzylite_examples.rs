//! The 18 `.fcl` examples of the Debian `fuzzylite` package parse and validate,
//! with fuzzylite's meaning (ACCU in DEFUZZIFY, `and` between conclusions,
//! hedges, `any`, chaining, ACT with any T-norm, rules without `;`).

use fuzzy_dsl::model::*;
use std::path::{Path, PathBuf};

const EXAMPLES: &str = "/usr/share/doc/fuzzylite/examples";

fn examples() -> Vec<PathBuf> {
    let root = Path::new(EXAMPLES);
    assert!(
        root.is_dir(),
        "{EXAMPLES} is missing: the fuzzylite package is not installed; run `bash scripts/setup.sh`"
    );
    let mut out = Vec::new();
    let mut stack = vec![root.to_path_buf()];
    while let Some(dir) = stack.pop() {
        for e in std::fs::read_dir(&dir).expect("readable directory") {
            let p = e.expect("directory entry").path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "fcl") {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

fn load(rel: &str) -> FunctionBlock {
    let path = Path::new(EXAMPLES).join(rel);
    let src = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{}: {e}; run `bash scripts/setup.sh`", path.display()));
    let (mut file, _) = fuzzy_dsl::load(&src).unwrap_or_else(|d| {
        panic!(
            "{}",
            fuzzy_dsl::diag::render_all(&d, &src, &path.display().to_string())
        )
    });
    assert_eq!(file.blocks.len(), 1);
    file.blocks.remove(0)
}

#[test]
fn all_18_examples_pass_check() {
    let files = examples();
    assert_eq!(
        files.len(),
        18,
        "expected the 18 fuzzylite examples: {files:?}"
    );
    for path in &files {
        let src = std::fs::read_to_string(path).expect("readable example");
        let name = path.display().to_string();
        match fuzzy_dsl::load(&src) {
            Ok((file, warnings)) => {
                assert_eq!(file.blocks.len(), 1, "{name}");
                let text = fuzzy_dsl::diag::render_all(&warnings, &src, &name);
                // The only warning in the whole set: Octave's tipper pairs PROD with MAX.
                if name.ends_with("mamdani_tip_calculator.fcl") {
                    assert_eq!(warnings.len(), 1, "{text}");
                    assert_eq!(
                        warnings[0].message,
                        "AND : PROD and OR : MAX are not a De Morgan pair (PROD goes with ASUM)"
                    );
                } else {
                    assert!(warnings.is_empty(), "{text}");
                }
            }
            Err(d) => panic!("{}", fuzzy_dsl::diag::render_all(&d, &src, &name)),
        }
    }
}

#[test]
fn tipper_has_accu_in_defuzzify_and_two_rule_blocks() {
    let fb = load("hybrid/tipper.fcl");
    assert_eq!(fb.name, "tipper");
    let mtip = fb.variable("mTip").expect("mTip");
    let d = mtip.defuzzify.as_ref().expect("DEFUZZIFY");
    assert_eq!(d.accu, Some(SNorm::Max));
    assert_eq!(d.method, Some(DefuzzMethod::Cog));
    assert!(d.default.explicit && d.default.value.is_nan() && !d.default.keep_previous);
    assert_eq!(mtip.range, Some((0.0, 30.0)));
    let ts = fb.variable("tsTip").expect("tsTip");
    assert_eq!(
        ts.term("average").map(|t| &t.mf),
        Some(&Membership::Singleton(15.0))
    );
    assert_eq!(
        ts.defuzzify.as_ref().and_then(|d| d.method),
        Some(DefuzzMethod::Cogs)
    );
    let names: Vec<&str> = fb.rule_blocks.iter().map(|r| r.name.as_str()).collect();
    assert_eq!(names, ["mamdani", "takagiSugeno"]);
    let rb = &fb.rule_blocks[0];
    assert_eq!(
        (rb.and, rb.or, rb.act),
        (
            Some(TNorm::Prod),
            Some(SNorm::ProbabilisticSum),
            Some(Activation::Min)
        )
    );
    assert_eq!(rb.accu, None);
    assert_eq!(rb.rules.len(), 4);
    let r3 = &rb.rules[2];
    assert_eq!(r3.label.as_deref(), Some("3"));
    assert_eq!(r3.weight, Some(0.5));
    assert!(matches!(r3.antecedent, Antecedent::Or(..)));
    assert_eq!(rb.rules[3].weight, Some(1.0));
    assert_eq!(rb.rules[1].weight, None);
}

#[test]
fn approximation_uses_any_functions_and_and_between_conclusions() {
    let fb = load("takagi-sugeno/approximation.fcl");
    let r10 = fb.rule_blocks[0].rules.last().expect("rule 10");
    match &r10.antecedent {
        Antecedent::Is(p) => {
            assert_eq!(p.var, "inputX");
            assert_eq!(p.hedges, [Hedge::Any]);
            assert_eq!(p.term, "");
        }
        other => panic!("{other:?}"),
    }
    let concl: Vec<(&str, &str)> = r10
        .conclusions
        .iter()
        .map(|c| (c.var.as_str(), c.term.as_str()))
        .collect();
    assert_eq!(concl, [("trueFx", "fx"), ("diffFx", "diff")]);
    let out = fb.variable("outputFx").expect("outputFx");
    let d = out.defuzzify.as_ref().expect("DEFUZZIFY").default;
    assert!(d.value.is_nan() && d.keep_previous);
    let fx = &fb.variable("trueFx").expect("trueFx").terms[0];
    let Membership::Function { text, expr } = &fx.mf else {
        panic!("{:?}", fx.mf)
    };
    assert_eq!(text, "sin(inputX)/inputX");
    assert_eq!(
        *expr,
        FnExpr::Binary(
            BinOp::Div,
            Box::new(FnExpr::Call(
                "sin".into(),
                vec![FnExpr::Var("inputX".into())]
            )),
            Box::new(FnExpr::Var("inputX".into()))
        )
    );
    let diff = &fb.variable("diffFx").expect("diffFx").terms[0];
    let Membership::Function { expr, .. } = &diff.mf else {
        panic!("{:?}", diff.mf)
    };
    assert!(
        matches!(expr, FnExpr::Call(name, _) if name == "abs"),
        "fabs is abs: {expr:?}"
    );
}

#[test]
fn chained_rules_test_an_output() {
    let fb = load("mamdani/SimpleDimmerChained.fcl");
    let rules = &fb.rule_blocks[0].rules;
    assert_eq!(rules.len(), 6);
    let Antecedent::Is(p) = &rules[3].antecedent else {
        panic!("{:?}", rules[3].antecedent)
    };
    assert_eq!((p.var.as_str(), p.term.as_str()), ("Power", "LOW"));
    assert_eq!(fb.variable("Power").map(|v| v.kind), Some(VarKind::Output));
    assert_eq!(fb.rule_blocks[0].and, None);
}

#[test]
fn hedges_not_and_einstein_operators() {
    let fb = load("mamdani/octave/investment_portfolio.fcl");
    let rb = &fb.rule_blocks[0];
    assert_eq!(rb.and, Some(TNorm::EinsteinProduct));
    assert_eq!(rb.or, Some(SNorm::EinsteinSum));
    assert_eq!(rb.act, Some(Activation::EinsteinProduct));
    let out = fb.variable("PercentageInStocks").expect("output");
    assert_eq!(
        out.defuzzify.as_ref().and_then(|d| d.accu),
        Some(SNorm::EinsteinSum)
    );
    // RULE 3 : if Age is not extremely Old and … with 0.500
    let r3 = &rb.rules[2];
    assert_eq!(r3.weight, Some(0.5));
    let Antecedent::And(left, _) = &r3.antecedent else {
        panic!("{:?}", r3.antecedent)
    };
    let Antecedent::Is(p) = left.as_ref() else {
        panic!("{left:?}")
    };
    assert!(p.negated);
    assert_eq!(p.hedges, [Hedge::Extremely]);
    assert_eq!(p.term, "Old");

    let fb = load("takagi-sugeno/octave/sugeno_tip_calculator.fcl");
    let r1 = &fb.rule_blocks[0].rules[0];
    let hedges: Vec<&[Hedge]> = r1.conclusions.iter().map(|c| c.hedges.as_slice()).collect();
    assert_eq!(
        hedges,
        [&[Hedge::Extremely][..], &[Hedge::Very][..], &[][..]]
    );
}

#[test]
fn all_terms_keep_fuzzylite_parameter_order() {
    let fb = load("mamdani/AllTerms.fcl");
    let v = fb.variable("AllInputTerms").expect("input");
    let mf = |name: &str| v.term(name).map(|t| t.mf.clone()).expect("term");
    assert_eq!(
        mf("A"),
        Membership::Sigmoid {
            inflection: 0.5,
            slope: -20.0
        }
    );
    assert_eq!(
        mf("B"),
        Membership::ZShape {
            start: 0.0,
            end: 1.0
        }
    );
    assert_eq!(
        mf("C"),
        Membership::Ramp {
            start: 1.0,
            end: 0.0
        }
    );
    assert_eq!(
        mf("F"),
        Membership::Concave {
            inflection: 0.85,
            end: 0.25
        }
    );
    assert_eq!(
        mf("G"),
        Membership::Rectangle {
            start: 1.75,
            end: 2.25
        }
    );
    assert_eq!(
        mf("H"),
        Membership::Points(vec![
            (2.0, 0.0),
            (2.25, 1.0),
            (2.5, 0.5),
            (2.75, 1.0),
            (3.0, 0.0)
        ])
    );
    assert_eq!(
        mf("J"),
        Membership::Cosine {
            center: 3.25,
            width: 0.65
        }
    );
    assert_eq!(
        mf("K"),
        Membership::GaussianProduct {
            mean_a: 3.5,
            sigma_a: 0.1,
            mean_b: 3.3,
            sigma_b: 0.3
        }
    );
    assert_eq!(
        mf("L"),
        Membership::Spike {
            center: 3.64,
            width: 1.04
        }
    );
    assert_eq!(
        mf("M"),
        Membership::Bell {
            center: 4.0,
            width: 0.25,
            slope: 3.0
        }
    );
    assert_eq!(
        mf("N"),
        Membership::PiShape {
            a: 4.0,
            b: 4.5,
            c: 4.5,
            d: 5.0
        }
    );
    assert_eq!(
        mf("P"),
        Membership::SigmoidDifference {
            left: 4.75,
            rising: 10.0,
            falling: 30.0,
            right: 5.25
        }
    );
    assert_eq!(
        mf("Q"),
        Membership::SigmoidProduct {
            left: 5.25,
            rising: 20.0,
            falling: -10.0,
            right: 5.75
        }
    );
    assert_eq!(
        mf("S"),
        Membership::SShape {
            start: 5.5,
            end: 6.5
        }
    );
    assert!(v.terms.iter().all(|t| t.height == 1.0));
    assert_eq!(fb.rule_blocks[0].rules.len(), 20);
}

#[test]
fn linear_terms_keep_their_coefficients() {
    let fb = load("takagi-sugeno/octave/linear_tip_calculator.fcl");
    let tip = fb.variable("Tip").expect("Tip");
    assert_eq!(
        tip.term("TenPercent").map(|t| &t.mf),
        Some(&Membership::Linear(vec![0.0, 0.0, 10.0]))
    );
}

//! The plan names one defuzzification route per output (`Engine::route_of`;
//! `fcl explain` is tested in `fcl/tests/explain_cli.rs`): each route is chosen for a file that needs it, and the
//! route's evaluation gives what the engine's semantics say.

use fuzzy_dsl::engine::Route;
use fuzzy_dsl::{Engine, EngineOptions};

/// A block with one input `x` on 0..10 (terms `lo`, `hi`) and one output
/// `y` whose DEFUZZIFY body is `out`; rule blocks `rules` (conclusions on
/// `y`'s terms `a` and `b`).
fn block(out: &str, rules: &str) -> String {
    format!(
        "FUNCTION_BLOCK t
VAR_INPUT x : REAL; END_VAR
VAR_OUTPUT y : REAL; END_VAR
FUZZIFY x
  TERM lo := (0, 1) (10, 0);
  TERM hi := (0, 0) (10, 1);
  RANGE := (0 .. 10);
END_FUZZIFY
DEFUZZIFY y
{out}
END_DEFUZZIFY
{rules}
END_FUNCTION_BLOCK
"
    )
}

/// One rule block with `ACCU`/`ACT` lines `head`.
fn rules(head: &str) -> String {
    format!(
        "RULEBLOCK r
  {head}
  RULE 1 : IF x IS lo THEN y IS a;
  RULE 2 : IF x IS hi THEN y IS b;
END_RULEBLOCK"
    )
}

fn route(src: &str, opts: &EngineOptions) -> (Route, String) {
    let engine = Engine::from_fcl_with(src, opts).expect("compiles");
    let (route, why) = engine.route_of(0).expect("output 0");
    assert!(engine.route_of(1).is_none());
    (route, why.to_string())
}

fn route_default(src: &str) -> Route {
    route(src, &EngineOptions::default()).0
}

const PL_TERMS: &str = "  TERM a := (0, 0) (3, 1) (6, 0);
  TERM b := (4, 0) (7, 1) (10, 0);
  RANGE := (0 .. 10);";

const GAUSS_TERMS: &str = "  TERM a := Gaussian 3 1;
  TERM b := Gaussian 7 1.5;
  RANGE := (0 .. 10);";

const BELL_TERMS: &str = "  TERM a := Bell 3 1 2;
  TERM b := Bell 7 1.5 2;
  RANGE := (0 .. 10);";

#[test]
fn piecewise_linear_terms_under_max_sweep() {
    let src = block(
        &format!("{PL_TERMS}\n  METHOD : COG;"),
        &rules("ACT : MIN;"),
    );
    let (r, why) = route(&src, &EngineOptions::default());
    assert_eq!(r, Route::PlSweep);
    assert_eq!(r.to_string(), "closed-form PL under MAX");
    assert_eq!(why, "all terms piecewise linear");
}

#[test]
fn piecewise_linear_terms_under_bounded_sum_fold() {
    let src = block(
        &format!("{PL_TERMS}\n  METHOD : COG;\n  ACCU : BSUM;"),
        &rules("ACT : MIN;"),
    );
    assert_eq!(route_default(&src), Route::PlFold);
}

#[test]
fn piecewise_linear_terms_under_asum_polynomial() {
    let src = block(
        &format!("{PL_TERMS}\n  METHOD : COG;\n  ACCU : ASUM;"),
        &rules("ACT : PROD;"),
    );
    assert_eq!(route_default(&src), Route::PolynomialGauss);
}

#[test]
fn gaussians_under_max_closed_form() {
    let src = block(
        &format!("{GAUSS_TERMS}\n  METHOD : COG;"),
        &rules("ACT : MIN;"),
    );
    assert_eq!(route_default(&src), Route::ClosedMax);
    // With no MIN or PROD activation the closed form never applies.
    let src = block(
        &format!("{GAUSS_TERMS}\n  METHOD : COG;"),
        &rules("ACT : EPROD;"),
    );
    assert_eq!(route_default(&src), Route::CurvedMax);
}

#[test]
fn gaussians_under_sum_and_asum_closed_form() {
    for accu in ["SUM", "ASUM"] {
        let src = block(
            &format!("{GAUSS_TERMS}\n  METHOD : COG;\n  ACCU : {accu};"),
            &rules("ACT : MIN;"),
        );
        assert_eq!(route_default(&src), Route::ClosedSum, "{accu}");
    }
}

#[test]
fn bells_under_max_piecewise_curved() {
    let src = block(
        &format!("{BELL_TERMS}\n  METHOD : COG;"),
        &rules("ACT : MIN;"),
    );
    assert_eq!(route_default(&src), Route::CurvedMax);
}

#[test]
fn other_methods_and_norms_over_curves_take_quadrature() {
    let src = block(
        &format!("{BELL_TERMS}\n  METHOD : COA;"),
        &rules("ACT : MIN;"),
    );
    assert_eq!(route_default(&src), Route::PiecewiseQuadrature);
    let src = block(
        &format!("{GAUSS_TERMS}\n  METHOD : COG;\n  ACCU : ESUM;"),
        &rules("ACT : MIN;"),
    );
    assert_eq!(route_default(&src), Route::PiecewiseQuadrature);
    // PL terms activated by an operator that bends them.
    let src = block(
        &format!("{PL_TERMS}\n  METHOD : MM;"),
        &rules("ACT : EPROD;"),
    );
    assert_eq!(route_default(&src), Route::PiecewiseQuadrature);
}

#[test]
fn mixed_activation_operators_decide_by_what_fired() {
    let two = "RULEBLOCK r1
  ACT : MIN;
  RULE 1 : IF x IS lo THEN y IS a;
END_RULEBLOCK
RULEBLOCK r2
  ACT : HPROD;
  RULE 1 : IF x IS hi THEN y IS b;
END_RULEBLOCK";
    let src = block(&format!("{PL_TERMS}\n  METHOD : COG;"), two);
    let (r, why) = route(&src, &EngineOptions::default());
    assert_eq!(r, Route::ByFiredActivation);
    assert!(why.contains("closed-form PL under MAX"), "{why}");
    assert!(why.contains("piecewise curved under MAX"), "{why}");
    // Both sides run: x = 0 fires only the MIN rule (exact PL), x = 10 only
    // the HPROD one; each agrees with a single-block engine of that operator.
    let mut mixed = Engine::from_fcl(&src).unwrap();
    for (x, act) in [(0.0, "MIN"), (10.0, "HPROD")] {
        let single = block(
            &format!("{PL_TERMS}\n  METHOD : COG;"),
            &rules(&format!("ACT : {act};")),
        );
        let mut one = Engine::from_fcl(&single).unwrap();
        let (mut a, mut b) = ([0.0], [0.0]);
        mixed.evaluate(&[x], &mut a);
        one.evaluate(&[x], &mut b);
        assert_eq!(a[0].to_bits(), b[0].to_bits(), "x = {x}");
    }
}

#[test]
fn singletons_weighted_and_sampled() {
    let single = "  TERM a := 2;\n  TERM b := 8;\n  RANGE := (0 .. 10);";
    let src = block(&format!("{single}\n  METHOD : COG;"), &rules("ACT : MIN;"));
    assert_eq!(route_default(&src), Route::DiscreteSingletons);
    let sugeno = "  TERM a := Constant 2;\n  TERM b := Constant 8;\n  RANGE := (0 .. 10);";
    let src = block(&format!("{sugeno}\n  METHOD : COGS;"), &rules(""));
    assert_eq!(route_default(&src), Route::WeightedAverage);
    let src = block(&format!("{sugeno}\n  METHOD : COGSS;"), &rules(""));
    assert_eq!(route_default(&src), Route::WeightedSum);
    let src = block(
        &format!("{PL_TERMS}\n  METHOD : COG;"),
        &rules("ACT : MIN;"),
    );
    let opts = EngineOptions {
        resolution: Some(100),
        block: None,
    };
    assert_eq!(route(&src, &opts).0, Route::Sampled { resolution: 100 });
    assert_eq!(
        Route::Sampled { resolution: 100 }.to_string(),
        "sampled at resolution 100"
    );
}

#[test]
fn an_unbounded_range_is_named() {
    // Validation rejects an unbounded output RANGE in a file; a model built
    // (or changed) in code can still have one.
    let src = block(
        &format!("{PL_TERMS}\n  METHOD : COG;"),
        &rules("ACT : MIN;"),
    );
    let (mut file, _) = fuzzy_dsl::load(&src).expect("valid");
    let fb = &mut file.blocks[0];
    for v in fb.variables.iter_mut().filter(|v| v.name == "y") {
        v.range = Some((f64::NEG_INFINITY, f64::INFINITY));
    }
    let mut engine = Engine::compile(fb, &EngineOptions::default()).expect("compiles");
    assert_eq!(engine.route_of(0).unwrap().0, Route::UnboundedRange);
    let mut y = [0.0];
    engine.evaluate(&[2.0], &mut y);
    assert!(y[0].is_nan());
}

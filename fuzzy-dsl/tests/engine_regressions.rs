//! Cases the exact engine once got wrong, on whole FCL files.

use fuzzy_dsl::engine::{Engine, EngineOptions};

/// A Ramp (unclipped) and a Bell clipped at 0.5428 whose curve, the ramp and
/// the clip level nearly meet at one point (x ≈ 6.6). The Bell's clip point
/// was not a breakpoint (no closed form then), the curved MAX scan's halving
/// ran out before it saw the short stretch where the Bell is on top, and the
/// COG was off by 3.8e-6 (found by a random seed of
/// `curved_cog_matches_brute_force`). Bell and Sigmoid clip points are now
/// closed-form breakpoints.
const THREE_WAY: &str = "FUNCTION_BLOCK t
VAR_INPUT a : REAL; END_VAR
VAR_OUTPUT y : REAL; END_VAR
FUZZIFY a
  RANGE := (0 .. 10);
  TERM t0 := Triangle -5 0 5.5;
  TERM t1 := Triangle 1 5 9;
  TERM t2 := Triangle 4.5 10 15;
END_FUZZIFY
DEFUZZIFY y
  RANGE := (0 .. 10);
  TERM b0 := Bell 9.613301010442504 2.874786159478126 1.1592724788248299;
  TERM c := Cosine 4.696999491849861 6.238893919941439;
  TERM b2 := Bell 9.024960282178712 2.5150137050271115 2.1267356597314055;
  TERM r := Ramp 3.2802958794648744 9.432029032412075;
  METHOD : COG;
  ACCU : MAX;
  DEFAULT := nan;
END_DEFUZZIFY
RULEBLOCK rb
  AND : MIN;
  ACT : MIN;
  RULE 1 : if a is not t0 then y is r
  RULE 2 : if a is t2 then y is b2 with 0.6737046884300935
END_RULEBLOCK
END_FUNCTION_BLOCK";

/// The exact COG of `src` at input `a` against 4,000,000 midpoint samples
/// (which err by far less than 1e-8 of the range on these continuous or
/// once-jumping aggregates).
fn check_against_samples(src: &str, a: f64, tol: f64) {
    let eval = |opts: &EngineOptions| {
        let mut e = Engine::from_fcl_with(src, opts).expect("compiles");
        let mut out = [0.0];
        e.evaluate(&[a], &mut out);
        out[0]
    };
    let exact = eval(&EngineOptions::default());
    let fine = eval(&EngineOptions {
        resolution: Some(4_000_000),
        ..Default::default()
    });
    assert!(
        (exact - fine).abs() <= tol,
        "exact {exact} vs 4,000,000 samples {fine}"
    );
}

#[test]
fn curved_max_cog_at_a_three_way_near_tie() {
    check_against_samples(THREE_WAY, 8.931283377208704, 1e-8 * 10.0);
}

/// A scaled Cosine whose peak just touches a scaled Rectangle's level
/// (PROD, both at 0.672): the Cosine's support is symmetric about its peak,
/// so the midpoint test of the closed-form MAX met the tie exactly there and
/// took the Cosine for the whole support (COG 1.328 instead of 1.382). Each
/// curve's peak is now a candidate point.
const TOUCHING_PEAK: &str = "FUNCTION_BLOCK t
VAR_INPUT a : REAL; END_VAR
VAR_OUTPUT y : REAL; END_VAR
FUZZIFY a
  RANGE := (0 .. 10);
  TERM t2 := Triangle 4.5 10 15;
END_FUZZIFY
DEFUZZIFY y
  RANGE := (0 .. 10);
  TERM c := Cosine 1.656010277907155 0.9159789810697954;
  TERM r := Rectangle -0.05035103582159171 2.7648458230455377;
  METHOD : COG;
  ACCU : MAX;
  DEFAULT := nan;
END_DEFUZZIFY
RULEBLOCK rb
  AND : MIN;
  ACT : PROD;
  RULE 1 : if a is t2 then y is r
  RULE 2 : if a is t2 then y is c
END_RULEBLOCK
END_FUNCTION_BLOCK";

#[test]
fn closed_form_max_cog_where_a_peak_touches_a_level() {
    // The Rectangle's jump costs the samples O(range/N).
    check_against_samples(TOUCHING_PEAK, 8.197753153927376, 1e-5);
}

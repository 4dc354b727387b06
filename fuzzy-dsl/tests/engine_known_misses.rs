//! Known misses of the exact engine, kept as ignored tests so that a fix can
//! be checked with `cargo test --release -p fuzzy-dsl --test
//! engine_known_misses -- --ignored`.

use fuzzy_dsl::engine::{Engine, EngineOptions};

/// A Ramp (unclipped) and a Bell clipped at 0.5428 whose curve, the ramp and
/// the clip level nearly meet at one point (x ≈ 6.6): the curved MAX scan
/// misses the short stretch where the Bell's curve is on top, and the COG is
/// off by 3.8e-6 (found by a random seed of `curved_cog_matches_brute_force`).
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

#[test]
#[ignore = "known miss of the curved MAX scan (a three-way near-tie), see the doc comment"]
fn curved_max_cog_at_a_three_way_near_tie() {
    let eval = |opts: &EngineOptions| {
        let mut e = Engine::from_fcl_with(THREE_WAY, opts).expect("compiles");
        let mut out = [0.0];
        e.evaluate(&[8.931283377208704], &mut out);
        out[0]
    };
    let exact = eval(&EngineOptions::default());
    // The midpoint rule with 4,000,000 samples errs by far less than 1e-9 here.
    let fine = eval(&EngineOptions {
        resolution: Some(4_000_000),
        ..Default::default()
    });
    assert!(
        (exact - fine).abs() <= 1e-8 * 10.0,
        "exact {exact} vs 4,000,000 samples {fine}"
    );
}

//! Comments survive formatting, in the place a reader expects: a comment on its
//! own line stays before the item that follows it, a comment after code stays on
//! that item's line, and items carry their comments when the canonical order
//! moves them.

use fuzzy_dsl::format::{format_fuzzylite, format_iec};
use fuzzy_dsl::parse::parse;

const MESSY: &str = "(* Header: a tipper *)
FUNCTION_BLOCK tipper   // the block
// outputs first, on purpose
VAR_OUTPUT              // Define output variables
    tip : REAL;         (* percent *)
END_VAR                 // end of outputs
VAR_INPUT
    service : REAL;
    // the food
    food : REAL;
    /* before END_VAR */
END_VAR

DEFUZZIFY tip           // Defuzzify 'tip'
    TERM cheap := (0,0) (5,1) (10,0);
    // the generous one
    TERM generous := (20,0) (25,1) (30,0);
    METHOD : COG;       // Use 'Center Of Gravity'
    # accumulation
    ACCU : MAX;
    DEFAULT := 0;
    (* before END_DEFUZZIFY *)
END_DEFUZZIFY           // done

FUZZIFY service
    TERM poor := (0, 1) (4, 0) ; TERM good := (1, 0) (4, 1) (6, 1) (9, 0);   // two terms
END_FUZZIFY

FUZZIFY food
    TERM rancid := TRIAN 0 1 3;
    TERM delicious := TRIAN 7 9 10;
END_FUZZIFY

RULEBLOCK No1
    AND : MIN;          // 'min' for AND
    ACT : MIN;
    RULE 1 : IF service IS poor (* poor! *) OR food IS rancid
             THEN tip IS cheap;     // first
    // a rule about good service
    RULE 2 : IF service IS good AND food IS delicious THEN tip IS generous;
END_RULEBLOCK

END_FUNCTION_BLOCK
// the end
";

const CANONICAL: &str = "(* Header: a tipper *)
FUNCTION_BLOCK tipper // the block

VAR_INPUT
    service : REAL;
    // the food
    food : REAL;
    /* before END_VAR */
END_VAR

// outputs first, on purpose
VAR_OUTPUT // Define output variables
    tip : REAL; (* percent *)
END_VAR // end of outputs

FUZZIFY service
    TERM poor := (0, 1) (4, 0);
    TERM good := (1, 0) (4, 1) (6, 1) (9, 0); // two terms
END_FUZZIFY

FUZZIFY food
    TERM rancid := Triangle 0 1 3;
    TERM delicious := Triangle 7 9 10;
END_FUZZIFY

DEFUZZIFY tip // Defuzzify 'tip'
    TERM cheap := (0, 0) (5, 1) (10, 0);
    // the generous one
    TERM generous := (20, 0) (25, 1) (30, 0);
    METHOD : COG; // Use 'Center Of Gravity'
    # accumulation
    ACCU : MAX;
    DEFAULT := 0;
    (* before END_DEFUZZIFY *)
END_DEFUZZIFY // done

RULEBLOCK No1
    AND : MIN; // 'min' for AND
    ACT : MIN;
    RULE 1 : IF service IS poor OR food IS rancid THEN tip IS cheap; (* poor! *) // first
    // a rule about good service
    RULE 2 : IF service IS good AND food IS delicious THEN tip IS generous;
END_RULEBLOCK

END_FUNCTION_BLOCK

// the end
";

fn texts(src: &str) -> Vec<String> {
    let mut t: Vec<String> = parse(src)
        .unwrap()
        .comments
        .into_iter()
        .map(|c| c.text)
        .collect();
    t.sort();
    t
}

#[test]
fn comments_stay_with_their_items() {
    let file = parse(MESSY).unwrap();
    let once = format_iec(&file, Some(MESSY));
    assert_eq!(once, CANONICAL);
    assert_eq!(texts(&once), texts(MESSY));
}

#[test]
fn canonical_text_is_a_fixed_point() {
    let file = parse(CANONICAL).unwrap();
    assert_eq!(format_iec(&file, Some(CANONICAL)), CANONICAL);
}

#[test]
fn without_source_every_comment_leads_its_item() {
    let file = parse(MESSY).unwrap();
    let text = format_iec(&file, None);
    assert!(
        text.contains("    // the generous one\n    TERM generous"),
        "{text}"
    );
    // The comment after `METHOD : COG;` leads the next item it precedes in the
    // file (the `ACCU` line has no span), which is the end of the block.
    assert!(
        text.contains("    (* before END_DEFUZZIFY *)\nEND_DEFUZZIFY"),
        "{text}"
    );
    assert_eq!(texts(&text), texts(MESSY));
    let again = format_iec(&parse(&text).unwrap(), None);
    assert_eq!(texts(&again), texts(MESSY));
}

#[test]
fn two_line_comments_on_one_item_do_not_merge() {
    let src = "FUNCTION_BLOCK t
VAR_INPUT x : REAL; END_VAR
VAR_OUTPUT y : REAL; END_VAR
FUZZIFY x TERM a := TRIAN 0 1 2; END_FUZZIFY
DEFUZZIFY y TERM b := TRIAN 0 1 2; END_DEFUZZIFY
RULEBLOCK r
  RULE 1 : IF x IS a // one
     THEN y IS b;    // two
END_RULEBLOCK
END_FUNCTION_BLOCK
";
    let once = format_iec(&parse(src).unwrap(), Some(src));
    assert_eq!(texts(&once), texts(src), "{once}");
    let twice = format_iec(&parse(&once).unwrap(), Some(&once));
    assert_eq!(once, twice);
}

#[test]
fn comments_in_options_and_functions_stay_verbatim() {
    let src = "FUNCTION_BLOCK t
VAR_INPUT x : REAL; END_VAR
VAR_OUTPUT y : REAL; END_VAR
DEFUZZIFY y
  TERM f := FUNCTION x (* times *) * 2;
  METHOD : COGS;
END_DEFUZZIFY
OPTION
  seed = 1 (* kept in the body *)
END_OPTION
END_FUNCTION_BLOCK
";
    let once = format_iec(&parse(src).unwrap(), Some(src));
    assert_eq!(once.matches("(* times *)").count(), 1, "{once}");
    assert_eq!(once.matches("(* kept in the body *)").count(), 1, "{once}");
    let twice = format_iec(&parse(&once).unwrap(), Some(&once));
    assert_eq!(once, twice);
}

#[test]
fn fuzzylite_dialect_turns_comments_into_line_comments() {
    // The missing OR becomes the engine's default MAX, the missing RANGE the
    // span of the output's terms.
    let out = format_fuzzylite(&parse(MESSY).unwrap(), Some(MESSY)).unwrap();
    assert!(
        !out.contains("(*") && !out.contains("/*") && !out.contains('#'),
        "{out}"
    );
    for line in [
        "// Header: a tipper",
        "FUNCTION_BLOCK tipper // the block",
        "  tip: REAL; // percent",
        "  // before END_VAR",
        "  RANGE := (0 .. 30);",
        "  METHOD : COG; // Use 'Center Of Gravity'",
        "  // accumulation",
        "  RULE 1 : if service is poor or food is rancid then tip is cheap // poor! // first",
        "// the end",
    ] {
        assert!(out.lines().any(|l| l == line), "missing `{line}` in\n{out}");
    }
}

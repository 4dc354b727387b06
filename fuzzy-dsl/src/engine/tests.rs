//! Engine tests on hand-built function blocks (independent of the parser).

use super::*;
use crate::model::*;

pub(crate) fn term(name: &str, mf: Membership) -> Term {
    Term {
        name: name.into(),
        span: Span::default(),
        mf,
        height: 1.0,
    }
}

pub(crate) fn tri(name: &str, a: f64, b: f64, c: f64) -> Term {
    term(name, Membership::Triangle { a, b, c })
}

pub(crate) fn input(name: &str, range: (f64, f64), terms: Vec<Term>) -> Variable {
    Variable {
        name: name.into(),
        span: Span::default(),
        kind: VarKind::Input,
        ty: "REAL".into(),
        range: Some(range),
        range_span: None,
        terms,
        enabled: true,
        lock_range: false,
        lock_previous: false,
        defuzzify: None,
        block_span: None,
    }
}

pub(crate) fn output(
    name: &str,
    range: (f64, f64),
    terms: Vec<Term>,
    method: DefuzzMethod,
    default: DefaultValue,
) -> Variable {
    Variable {
        name: name.into(),
        span: Span::default(),
        kind: VarKind::Output,
        ty: "REAL".into(),
        range: Some(range),
        range_span: None,
        terms,
        enabled: true,
        lock_range: false,
        lock_previous: false,
        defuzzify: Some(Defuzzify {
            method: Some(method),
            default,
            accu: None,
        }),
        block_span: None,
    }
}

pub(crate) fn is(var: &str, t: &str) -> Antecedent {
    Antecedent::Is(Proposition {
        var: var.into(),
        var_span: Span::default(),
        negated: false,
        hedges: vec![],
        term: t.into(),
        term_span: Span::default(),
    })
}

pub(crate) fn then(var: &str, t: &str) -> Conclusion {
    Conclusion {
        var: var.into(),
        var_span: Span::default(),
        hedges: vec![],
        term: t.into(),
        term_span: Span::default(),
        weight: None,
    }
}

pub(crate) fn rule(a: Antecedent, c: Vec<Conclusion>) -> Rule {
    Rule {
        label: None,
        span: Span::default(),
        antecedent: a,
        conclusions: c,
        weight: None,
    }
}

pub(crate) fn block(rules: Vec<Rule>) -> RuleBlock {
    RuleBlock {
        name: String::new(),
        span: Span::default(),
        and: Some(TNorm::Min),
        or: Some(SNorm::Max),
        act: Some(Activation::Min),
        accu: Some(SNorm::Max),
        enabled: true,
        rules,
    }
}

pub(crate) fn fb(variables: Vec<Variable>, rule_blocks: Vec<RuleBlock>) -> FunctionBlock {
    FunctionBlock {
        name: "t".into(),
        span: Span::default(),
        variables,
        rule_blocks,
        options: vec![],
    }
}

fn nan_default() -> DefaultValue {
    DefaultValue::default()
}

fn value_default(v: f64, nc: bool) -> DefaultValue {
    DefaultValue {
        value: v,
        keep_previous: nc,
        explicit: true,
    }
}

/// x ∈ [0,10] with lo/hi ramps as triangles; y ∈ [0,10] same, COG.
fn two_rule(method: DefuzzMethod, default: DefaultValue) -> FunctionBlock {
    fb(
        vec![
            input(
                "x",
                (0.0, 10.0),
                vec![tri("lo", -10.0, 0.0, 10.0), tri("hi", 0.0, 10.0, 20.0)],
            ),
            output(
                "y",
                (0.0, 10.0),
                vec![tri("lo", -10.0, 0.0, 10.0), tri("hi", 0.0, 10.0, 20.0)],
                method,
                default,
            ),
        ],
        vec![block(vec![
            rule(is("x", "lo"), vec![then("y", "lo")]),
            rule(is("x", "hi"), vec![then("y", "hi")]),
        ])],
    )
}

fn eval1(e: &mut Engine, x: f64) -> f64 {
    let mut out = [0.0];
    e.evaluate(&[x], &mut out);
    out[0]
}

#[test]
fn symmetric_cog_is_centre() {
    let mut e = Engine::compile(
        &two_rule(DefuzzMethod::Cog, nan_default()),
        &EngineOptions::default(),
    )
    .unwrap();
    assert_eq!(e.input_names(), ["x"]);
    assert_eq!(e.output_names(), ["y"]);
    let y = eval1(&mut e, 5.0);
    assert!((y - 5.0).abs() < 1e-12, "{y}");
}

#[test]
fn cog_hand_computed() {
    // x = 2: lo = 0.8, hi = 0.2. Aggregate on [0,10]: max(min(1 − y/10, 0.8), min(y/10, 0.2)).
    // Pieces: 0.8 on [0,2], 1 − y/10 on [2,8], 0.2 on [8,10].
    let mut e = Engine::compile(
        &two_rule(DefuzzMethod::Cog, nan_default()),
        &EngineOptions::default(),
    )
    .unwrap();
    let area = 0.8 * 2.0 + (0.8 + 0.2) / 2.0 * 6.0 + 0.2 * 2.0;
    // ∫ y(1 − y/10) on [2,8] = [y²/2 − y³/30] = (32 − 17.0666…) − (2 − 0.2666…)
    let mid = (32.0 - 512.0 / 30.0) - (2.0 - 8.0 / 30.0);
    let moment = 0.8 * 2.0 + mid + 0.2 * (100.0 - 64.0) / 2.0;
    let y = eval1(&mut e, 2.0);
    assert!(
        (y - moment / area).abs() < 1e-12,
        "{y} vs {}",
        moment / area
    );
}

#[test]
fn mm_lm_rm_on_plateaus() {
    for (m, want) in [
        (DefuzzMethod::Lm, 0.0),
        (DefuzzMethod::Rm, 2.0),
        (DefuzzMethod::Mm, 1.0),
    ] {
        let mut e =
            Engine::compile(&two_rule(m, nan_default()), &EngineOptions::default()).unwrap();
        let y = eval1(&mut e, 2.0);
        assert!((y - want).abs() < 1e-12, "{m:?}: {y}");
    }
}

#[test]
fn coa_hand_computed() {
    // x = 0: only lo fires at 1: μ = 1 − y/10 on [0,10]; area 5; F(b) = b − b²/20 = 2.5.
    let mut e = Engine::compile(
        &two_rule(DefuzzMethod::Coa, nan_default()),
        &EngineOptions::default(),
    )
    .unwrap();
    let y = eval1(&mut e, 0.0);
    let want = 10.0 - 50f64.sqrt();
    assert!((y - want).abs() < 1e-12, "{y} vs {want}");
}

#[test]
fn default_and_nc() {
    // An input outside both terms fires nothing.
    let mut e = Engine::compile(
        &two_rule(DefuzzMethod::Cog, value_default(7.0, false)),
        &EngineOptions::default(),
    )
    .unwrap();
    assert_eq!(eval1(&mut e, 50.0), 7.0);
    let mut e = Engine::compile(
        &two_rule(DefuzzMethod::Cog, value_default(f64::NAN, true)),
        &EngineOptions::default(),
    )
    .unwrap();
    assert!(eval1(&mut e, 50.0).is_nan(), "no previous value yet");
    let y = eval1(&mut e, 2.0);
    assert_eq!(eval1(&mut e, 50.0), y, "NC keeps the previous value");
    let m = e.memory().to_vec();
    e.reset();
    assert!(eval1(&mut e, 50.0).is_nan(), "reset forgets");
    e.set_memory(&m).unwrap();
    assert_eq!(eval1(&mut e, 50.0), y, "restored memory");
    assert!(e.set_memory(&[1.0]).is_err());
    // Inputs outside RANGE are not clamped: x = −5 still fires lo (μ = 0.5).
    let mut e = Engine::compile(
        &two_rule(DefuzzMethod::Cog, nan_default()),
        &EngineOptions::default(),
    )
    .unwrap();
    let y = eval1(&mut e, -5.0);
    assert!(y.is_finite() && y < 5.0);
}

#[test]
fn weights_and_hedges() {
    // One rule, weight 0.5: clip at 0.5 instead of 1 changes COG.
    let base = two_rule(DefuzzMethod::Cog, nan_default());
    let mut w = base.clone();
    w.rule_blocks[0].rules[1].weight = Some(0.5);
    let mut h = base.clone();
    if let Antecedent::Is(p) = &mut h.rule_blocks[0].rules[1].antecedent {
        p.hedges = vec![Hedge::Very];
    }
    let mut e0 = Engine::compile(&base, &EngineOptions::default()).unwrap();
    let mut ew = Engine::compile(&w, &EngineOptions::default()).unwrap();
    let mut eh = Engine::compile(&h, &EngineOptions::default()).unwrap();
    // At x = 10: only hi fires (1.0); weight 0.5 gives 0.5; very gives 1.
    let y0 = eval1(&mut e0, 10.0);
    let yw = eval1(&mut ew, 10.0);
    // hi clipped at 0.5 on [0,10]: min(y/10, .5): area 0.125*10... COG:
    // ∫ y·min(y/10,.5) = ∫0^5 y²/10 + ∫5^10 .5y = 125/30 + 18.75; area = 1.25 + 2.5
    let want = (125.0 / 30.0 + 18.75) / 3.75;
    assert!((yw - want).abs() < 1e-12, "{yw} {want}");
    assert!((y0 - 20.0 / 3.0).abs() < 1e-12, "{y0}");
    // x = 5: hi = 0.5, very → 0.25.
    let yh = eval1(&mut eh, 5.0);
    let y05 = eval1(&mut e0, 5.0);
    assert!(yh < y05, "very lowers hi: {yh} < {y05}");
}

#[test]
fn chaining_reads_aggregated_degree() {
    // y as before; z tests y's terms in a second rule block.
    let mut f = two_rule(DefuzzMethod::Cog, nan_default());
    f.variables.push(output(
        "z",
        (0.0, 1.0),
        vec![
            term("one", Membership::Singleton(1.0)),
            term("zero", Membership::Singleton(0.0)),
        ],
        DefuzzMethod::Cogs,
        nan_default(),
    ));
    let mut b2 = block(vec![
        rule(is("y", "hi"), vec![then("z", "one")]),
        rule(is("y", "lo"), vec![then("z", "zero")]),
    ]);
    b2.accu = None;
    f.rule_blocks.push(b2);
    let mut e = Engine::compile(&f, &EngineOptions::default()).unwrap();
    let mut out = [0.0; 2];
    e.evaluate(&[2.0], &mut out);
    // hi fired with 0.2, lo with 0.8: z = (0.2·1 + 0.8·0) / 1.0.
    assert!((out[1] - 0.2).abs() < 1e-12, "{out:?}");
}

#[test]
fn sugeno_linear_and_constant() {
    let f = fb(
        vec![
            input(
                "a",
                (0.0, 1.0),
                vec![tri("lo", -1.0, 0.0, 1.0), tri("hi", 0.0, 1.0, 2.0)],
            ),
            input("b", (0.0, 1.0), vec![tri("any", -1.0, 0.5, 2.0)]),
            output(
                "y",
                (0.0, 10.0),
                vec![
                    term("c", Membership::Constant(2.0)),
                    term("l", Membership::Linear(vec![1.0, 2.0, 3.0])),
                ],
                DefuzzMethod::WeightedAverage,
                nan_default(),
            ),
        ],
        vec![block(vec![
            rule(is("a", "lo"), vec![then("y", "c")]),
            rule(is("a", "hi"), vec![then("y", "l")]),
        ])],
    );
    let mut e = Engine::compile(&f, &EngineOptions::default()).unwrap();
    let r = e.evaluate_named(&[("a", 0.25), ("b", 0.5)]).unwrap();
    // w = .75 → 2, w = .25 → .25 + 1 + 3 = 4.25.
    let want = (0.75 * 2.0 + 0.25 * 4.25) / 1.0;
    assert!((r[0].1 - want).abs() < 1e-12, "{r:?}");
    assert!(e.evaluate_named(&[("a", 0.25)]).is_err());
    assert!(e
        .evaluate_named(&[("zz", 0.25), ("a", 1.0), ("b", 1.0)])
        .is_err());
}

#[test]
fn tsukamoto_ramps() {
    let f = fb(
        vec![
            input(
                "a",
                (0.0, 1.0),
                vec![tri("lo", -1.0, 0.0, 1.0), tri("hi", 0.0, 1.0, 2.0)],
            ),
            output(
                "y",
                (0.0, 10.0),
                vec![
                    term(
                        "down",
                        Membership::Ramp {
                            start: 10.0,
                            end: 0.0,
                        },
                    ),
                    term(
                        "up",
                        Membership::Ramp {
                            start: 0.0,
                            end: 10.0,
                        },
                    ),
                ],
                DefuzzMethod::WeightedAverage,
                nan_default(),
            ),
        ],
        vec![block(vec![
            rule(is("a", "lo"), vec![then("y", "down")]),
            rule(is("a", "hi"), vec![then("y", "up")]),
        ])],
    );
    let mut e = Engine::compile(&f, &EngineOptions::default()).unwrap();
    let y = eval1(&mut e, 0.3);
    // w_down = .7 → z = 10 − 7 = 3; w_up = .3 → z = 3.
    assert!((y - 3.0).abs() < 1e-12, "{y}");
}

#[test]
fn resolution_mode_is_midpoint_rule() {
    let opts = EngineOptions {
        resolution: Some(100),
        ..Default::default()
    };
    let mut e = Engine::compile(&two_rule(DefuzzMethod::Cog, nan_default()), &opts).unwrap();
    let y = eval1(&mut e, 0.0);
    // μ = 1 − y/10 sampled at (i + .5)/10.
    let (mut s, mut sx) = (0.0, 0.0);
    for i in 0..100 {
        let x = 0.0 + (i as f64 + 0.5) * 0.1;
        let m = 1.0 - x / 10.0;
        s += m;
        sx += m * x;
    }
    assert!((y - sx / s).abs() < 1e-12, "{y} {}", sx / s);
    assert!((y - 10.0 / 3.0).abs() > 1e-6, "sampling differs from exact");
    assert_eq!(
        Engine::compile(
            &two_rule(DefuzzMethod::Cog, nan_default()),
            &EngineOptions {
                resolution: Some(0),
                block: None
            }
        )
        .unwrap_err(),
        EngineError::ZeroResolution
    );
}

#[test]
fn lock_range_clamps_output() {
    let mut f = two_rule(DefuzzMethod::Cog, value_default(99.0, false));
    f.variables[1].lock_range = true;
    let mut e = Engine::compile(&f, &EngineOptions::default()).unwrap();
    assert_eq!(eval1(&mut e, 50.0), 10.0);
}

#[test]
fn compile_errors_are_clear() {
    let mut f = two_rule(DefuzzMethod::Cog, nan_default());
    f.rule_blocks[0].rules[0].conclusions[0].term = "nope".into();
    let e = Engine::compile(&f, &EngineOptions::default()).unwrap_err();
    assert_eq!(e.to_string(), "variable `y` has no term `nope`");
    let mut f = two_rule(DefuzzMethod::Cog, nan_default());
    f.rule_blocks[0].rules[0].antecedent = is("w", "lo");
    let e = Engine::compile(&f, &EngineOptions::default()).unwrap_err();
    assert_eq!(e.to_string(), "unknown variable `w`");
}

#[test]
fn engine_is_send_sync_clone() {
    fn check<T: Clone + Send + Sync + std::fmt::Debug>() {}
    check::<Engine>();
}

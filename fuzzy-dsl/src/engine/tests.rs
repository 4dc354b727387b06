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

#[test]
fn sweep_and_pairwise_merge_agree() {
    // Several overlapping terms, MAX: the knot-union sweep and the pairwise
    // merge build the same aggregate.
    let terms = vec![
        tri("a", 0.0, 2.0, 5.0),
        term(
            "b",
            Membership::Trapezoid {
                a: 1.0,
                b: 3.0,
                c: 4.0,
                d: 8.0,
            },
        ),
        term(
            "c",
            Membership::Points(vec![(3.0, 0.0), (6.0, 0.7), (7.0, 0.2), (10.0, 0.9)]),
        ),
        term(
            "d",
            Membership::Rectangle {
                start: 4.5,
                end: 6.5,
            },
        ),
        tri("e", 8.0, 9.0, 9.5),
    ];
    // All terms fired, or two with zero stretches before, between and after
    // them (the sweep skips the intervals outside the active terms).
    let fired = [[("a", "c"), ("b", "d")], [("a", "a"), ("e", "e")]];
    for ((t1, t2), (t3, t4)) in fired.map(|[p, q]| (p, q)) {
        for method in [
            DefuzzMethod::Cog,
            DefuzzMethod::Coa,
            DefuzzMethod::Lm,
            DefuzzMethod::Rm,
            DefuzzMethod::Mm,
        ] {
            for act in [Activation::Min, Activation::Prod] {
                let mut rb = block(vec![
                    rule(is("x", "lo"), vec![then("y", t1), then("y", t2)]),
                    rule(is("x", "hi"), vec![then("y", t3), then("y", t4)]),
                ]);
                rb.act = Some(act);
                let f = fb(
                    vec![
                        input(
                            "x",
                            (0.0, 10.0),
                            vec![tri("lo", -10.0, 0.0, 10.0), tri("hi", 0.0, 10.0, 20.0)],
                        ),
                        output("y", (0.0, 10.0), terms.clone(), method, nan_default()),
                    ],
                    vec![rb],
                );
                let mut fast = Engine::compile(&f, &EngineOptions::default()).unwrap();
                assert!(fast.outs[0].grid.is_some());
                let mut slow = fast.clone();
                slow.outs[0].grid = None;
                slow.replan();
                assert_eq!(fast.route_of(0).unwrap().0, Route::PlSweep);
                assert_eq!(slow.route_of(0).unwrap().0, Route::PlFold);
                for i in 0..=20 {
                    let x = i as f64 * 0.5;
                    let (a, b) = (eval1(&mut fast, x), eval1(&mut slow, x));
                    assert!(
                        (a - b).abs() < 1e-12,
                        "{method:?} {act:?} {t1}/{t3} x={x}: {a} vs {b}"
                    );
                }
            }
        }
    }
}

#[test]
fn not_antecedent_and_extremely_hedge() {
    let mut f = two_rule(DefuzzMethod::Cog, nan_default());
    // RULE 1: IF NOT (x IS hi) THEN y IS lo; RULE 2: IF x IS extremely hi THEN y IS hi.
    f.rule_blocks[0].rules[0].antecedent = Antecedent::Not(Box::new(is("x", "hi")));
    if let Antecedent::Is(p) = &mut f.rule_blocks[0].rules[1].antecedent {
        p.hedges = vec![Hedge::Extremely];
    }
    let mut e = Engine::compile(&f, &EngineOptions::default()).unwrap();
    let g = two_rule(DefuzzMethod::Cog, nan_default());
    // At x = 3: hi = 0.3, NOT hi = 0.7 = lo; extremely(0.3) = 0.18.
    // Same as the plain system with hi's rule weighted 0.6 (0.3 · 0.6 = 0.18).
    let mut g = g;
    g.rule_blocks[0].rules[1].weight = Some(0.6);
    let mut e2 = Engine::compile(&g, &EngineOptions::default()).unwrap();
    let (a, b) = (eval1(&mut e, 3.0), eval1(&mut e2, 3.0));
    assert!((a - b).abs() < 1e-12, "{a} vs {b}");
}

#[test]
fn conclusion_weights_and_cumulative_conclusion_hedges() {
    // z gets two conclusions from one rule; check the chained degrees.
    let mut f = two_rule(DefuzzMethod::Cog, nan_default());
    f.variables.push(output(
        "z",
        (0.0, 1.0),
        vec![
            term("p", Membership::Singleton(0.0)),
            term("q", Membership::Singleton(1.0)),
        ],
        DefuzzMethod::WeightedSum,
        nan_default(),
    ));
    let mut c1 = then("z", "p");
    c1.hedges = vec![Hedge::Very];
    let mut c2 = then("z", "q");
    c2.weight = Some(0.5);
    f.rule_blocks[0].rules[0].conclusions = vec![then("y", "lo"), c1, c2];
    let mut e = Engine::compile(&f, &EngineOptions::default()).unwrap();
    let mut out = [0.0; 2];
    e.evaluate(&[2.0], &mut out);
    // lo = 0.8; `very` makes it 0.64 for p and (as in fuzzylite) for the
    // following q too, whose WITH 0.5 gives 0.32. WeightedSum = 0.64·0 + 0.32·1.
    assert!((out[1] - 0.32).abs() < 1e-12, "{out:?}");
}

#[test]
fn disabled_blocks_and_outputs() {
    let mut f = two_rule(DefuzzMethod::Cog, value_default(-1.0, false));
    f.rule_blocks[0].enabled = false;
    let mut e = Engine::compile(&f, &EngineOptions::default()).unwrap();
    assert_eq!(eval1(&mut e, 2.0), -1.0, "no block ran: DEFAULT");
    let mut f = two_rule(DefuzzMethod::Cog, value_default(-1.0, false));
    f.variables[1].enabled = false;
    let mut e = Engine::compile(&f, &EngineOptions::default()).unwrap();
    assert!(
        eval1(&mut e, 2.0).is_nan(),
        "a disabled output keeps its (initial NaN) value"
    );
    let mut f = two_rule(DefuzzMethod::Cog, value_default(-1.0, false));
    f.variables[0].enabled = false;
    let mut e = Engine::compile(&f, &EngineOptions::default()).unwrap();
    assert_eq!(
        eval1(&mut e, 2.0),
        -1.0,
        "propositions on a disabled input are 0"
    );
}

#[test]
fn rule_blocks_run_in_order() {
    // Block 2 reads y's degrees; if it ran first it would see zeros.
    let mut f = two_rule(DefuzzMethod::Cog, nan_default());
    f.variables.push(output(
        "z",
        (0.0, 10.0),
        vec![tri("lo", -10.0, 0.0, 10.0), tri("hi", 0.0, 10.0, 20.0)],
        DefuzzMethod::Cog,
        value_default(-7.0, false),
    ));
    f.rule_blocks
        .push(block(vec![rule(is("y", "hi"), vec![then("z", "hi")])]));
    let mut e = Engine::compile(&f, &EngineOptions::default()).unwrap();
    let mut out = [0.0; 2];
    e.evaluate(&[10.0], &mut out);
    assert!((out[1] - 20.0 / 3.0).abs() < 1e-12, "{out:?}");
    // Reversed order: z's rule sees no degree yet and z takes DEFAULT.
    f.rule_blocks.swap(0, 1);
    let mut e = Engine::compile(&f, &EngineOptions::default()).unwrap();
    e.evaluate(&[10.0], &mut out);
    assert_eq!(out[1], -7.0);
}

#[test]
fn singletons_under_integral_methods() {
    let f = fb(
        vec![
            input(
                "x",
                (0.0, 10.0),
                vec![tri("lo", -10.0, 0.0, 10.0), tri("hi", 0.0, 10.0, 20.0)],
            ),
            output(
                "y",
                (0.0, 10.0),
                vec![
                    term("a", Membership::Singleton(2.0)),
                    term("b", Membership::Singleton(8.0)),
                ],
                DefuzzMethod::Cog,
                nan_default(),
            ),
        ],
        vec![block(vec![
            rule(is("x", "lo"), vec![then("y", "a")]),
            rule(is("x", "hi"), vec![then("y", "b")]),
        ])],
    );
    let mut e = Engine::compile(&f, &EngineOptions::default()).unwrap();
    // x = 2.5: a 0.75, b 0.25 → (1.5 + 2) / 1.
    assert!((eval1(&mut e, 2.5) - 3.5).abs() < 1e-12);
    let mut g = f.clone();
    g.variables[1].defuzzify.as_mut().unwrap().method = Some(DefuzzMethod::Mm);
    let mut e = Engine::compile(&g, &EngineOptions::default()).unwrap();
    assert_eq!(eval1(&mut e, 2.5), 2.0);
}

#[test]
fn curved_terms_integrate_to_tolerance() {
    // One Gaussian output term clipped at the rule degree: COG by symmetry,
    // and the area checked through COA on a half-Gaussian domain.
    let f = fb(
        vec![
            input("x", (0.0, 1.0), vec![tri("t", -1.0, 0.0, 1.0)]),
            output(
                "y",
                (-10.0, 10.0),
                vec![term(
                    "g",
                    Membership::Gaussian {
                        mean: 1.0,
                        sigma: 1.5,
                    },
                )],
                DefuzzMethod::Cog,
                nan_default(),
            ),
        ],
        vec![block(vec![rule(is("x", "t"), vec![then("y", "g")])])],
    );
    let mut e = Engine::compile(&f, &EngineOptions::default()).unwrap();
    // Domain asymmetric around the mean: COG = 1 + tail correction; compare with
    // a fine midpoint sum of min(gauss, 0.6) (x = 0.4 gives degree 0.6).
    let n = 2_000_000;
    let (mut a, mut m) = (0.0, 0.0);
    for i in 0..n {
        let y = -10.0 + (i as f64 + 0.5) * 20.0 / n as f64;
        let mu = (-(y - 1.0) * (y - 1.0) / (2.0 * 1.5 * 1.5)).exp().min(0.6);
        a += mu;
        m += mu * y;
    }
    let got = eval1(&mut e, 0.4);
    assert!((got - m / a).abs() < 1e-8, "{got} vs {}", m / a);
}

#[test]
fn function_terms_read_inputs() {
    let f = fb(
        vec![
            input("a", (0.0, 1.0), vec![tri("all", -1.0, 0.5, 2.0)]),
            output(
                "y",
                (0.0, 10.0),
                vec![term(
                    "f",
                    Membership::Function {
                        text: "2*a + 1".into(),
                        expr: FnExpr::Binary(
                            BinOp::Add,
                            Box::new(FnExpr::Binary(
                                BinOp::Mul,
                                Box::new(FnExpr::Number(2.0)),
                                Box::new(FnExpr::Var("a".into())),
                            )),
                            Box::new(FnExpr::Number(1.0)),
                        ),
                    },
                )],
                DefuzzMethod::WeightedAverage,
                nan_default(),
            ),
        ],
        vec![block(vec![rule(is("a", "all"), vec![then("y", "f")])])],
    );
    let mut e = Engine::compile(&f, &EngineOptions::default()).unwrap();
    assert!((eval1(&mut e, 0.75) - 2.5).abs() < 1e-12);
}

#[test]
fn probabilistic_sum_is_exact() {
    // Two full-height rectangles overlapping on [4,6], ASUM, degrees .5 and .5:
    // μ = .5 on [2,4) and (6,8], .75 on [4,6]. Area 2·1 + 1.5 = 3.5.
    let f = fb(
        vec![
            input("x", (0.0, 10.0), vec![tri("all", -1.0, 5.0, 11.0)]),
            output(
                "y",
                (0.0, 10.0),
                vec![
                    term(
                        "a",
                        Membership::Rectangle {
                            start: 2.0,
                            end: 6.0,
                        },
                    ),
                    term(
                        "b",
                        Membership::Rectangle {
                            start: 4.0,
                            end: 9.0,
                        },
                    ),
                ],
                DefuzzMethod::Cog,
                nan_default(),
            ),
        ],
        vec![{
            let mut b = block(vec![rule(
                is("x", "all"),
                vec![then("y", "a"), then("y", "b")],
            )]);
            b.accu = Some(SNorm::ProbabilisticSum);
            b
        }],
    );
    let mut e = Engine::compile(&f, &EngineOptions::default()).unwrap();
    // x = 2: degree (2 + 1)/6 = 0.5.
    let area = 0.5 * 2.0 + 0.75 * 2.0 + 0.5 * 3.0;
    let moment = 0.5 * (16.0 - 4.0) / 2.0 + 0.75 * (36.0 - 16.0) / 2.0 + 0.5 * (81.0 - 36.0) / 2.0;
    let got = eval1(&mut e, 2.0);
    assert!(
        (got - moment / area).abs() < 1e-12,
        "{got} vs {}",
        moment / area
    );
}

/// Area of the cosine term of width `w`, clipped at `h` (MIN activation),
/// in closed form: flat at `h` where `μ ≥ h`, the cosine outside.
fn clipped_cosine_area(w: f64, h: f64) -> f64 {
    let k = 2.0 * std::f64::consts::PI / w;
    let xh = (2.0 * h - 1.0).acos() / k;
    2.0 * (h * xh + 0.5 * ((0.5 * w - xh) - (k * xh).sin() / k))
}

#[test]
fn curved_cog_meets_the_relative_tolerance_in_closed_form() {
    // Two clipped cosine terms with disjoint supports: the COG is the
    // area-weighted mean of their centres, which is known in closed form.
    let cos =
        |name: &str, center: f64, width: f64| term(name, Membership::Cosine { center, width });
    let f = fb(
        vec![
            input(
                "x",
                (0.0, 10.0),
                vec![tri("lo", -10.0, 0.0, 10.0), tri("hi", 0.0, 10.0, 20.0)],
            ),
            output(
                "y",
                (0.0, 10.0),
                vec![cos("a", 2.5, 3.0), cos("b", 7.0, 4.0)],
                DefuzzMethod::Cog,
                nan_default(),
            ),
        ],
        vec![block(vec![
            rule(is("x", "lo"), vec![then("y", "a")]),
            rule(is("x", "hi"), vec![then("y", "b")]),
        ])],
    );
    // Disjoint supports: every S-norm with s(a, 0) = a gives the same
    // aggregate (MAX sweeps piece by piece, the others integrate it whole).
    // PROD scales a whole cosine, of area width/2, by its degree.
    for act in [Activation::Min, Activation::Prod] {
        for accu in [
            SNorm::Max,
            SNorm::ProbabilisticSum,
            SNorm::EinsteinSum,
            SNorm::BoundedSum,
        ] {
            let mut f = f.clone();
            f.rule_blocks[0].accu = Some(accu);
            f.rule_blocks[0].act = Some(act);
            let mut e = Engine::compile(&f, &EngineOptions::default()).unwrap();
            for x in [0.5, 1.0, 3.0, 5.0, 7.7, 9.9] {
                let (ha, hb) = (1.0 - x / 10.0, x / 10.0);
                let (aa, ab) = match act {
                    Activation::Min => (clipped_cosine_area(3.0, ha), clipped_cosine_area(4.0, hb)),
                    _ => (ha * 1.5, hb * 2.0),
                };
                let want = (2.5 * aa + 7.0 * ab) / (aa + ab);
                let got = eval1(&mut e, x);
                assert!(
                    (got - want).abs() <= 1e-9 * want.abs(),
                    "{act:?} {accu:?} x={x}: {got} vs closed form {want} (relative error {:.2e})",
                    (got - want).abs() / want.abs()
                );
            }
        }
    }
}

#[test]
fn maximum_at_a_jump_after_long_flat_stretches() {
    // ASUM of a PROD-scaled rectangle and ramp: the maximum is the left limit
    // at the rectangle's end, after flat stretches whose samples all look
    // like local maxima (they once filled the candidate list and hid it).
    let (end, ramp_end) = (9.326239553324003, 9.91062700318162);
    for (method, want) in [
        (DefuzzMethod::Lm, end),
        (DefuzzMethod::Rm, end),
        (DefuzzMethod::Mm, end),
    ] {
        let mut rb = block(vec![
            rule(is("x", "lo"), vec![then("y", "p")]),
            rule(is("x", "lo"), vec![then("y", "r")]),
        ]);
        rb.act = Some(Activation::Prod);
        rb.accu = Some(SNorm::ProbabilisticSum);
        let f = fb(
            vec![
                input("x", (0.0, 10.0), vec![tri("lo", -5.0, 0.0, 5.5)]),
                output(
                    "y",
                    (0.0, 10.0),
                    vec![
                        term(
                            "r",
                            Membership::Rectangle {
                                start: 6.739090598912083,
                                end,
                            },
                        ),
                        term(
                            "p",
                            Membership::Ramp {
                                start: 7.650050616392544,
                                end: ramp_end,
                            },
                        ),
                    ],
                    method,
                    nan_default(),
                ),
            ],
            vec![rb],
        );
        let mut e = Engine::compile(&f, &EngineOptions::default()).unwrap();
        let got = eval1(&mut e, 3.1602687666967384);
        assert!((got - want).abs() < 1e-6, "{method:?}: {got}, want {want}");
    }
}

/// One output on [0, 10] fed by rules on one input `x` (term `on` is 1 at
/// x = 0 and falls to 0 at x = 5.5): `terms` with the rules' conclusions.
fn curved_case(terms: Vec<Term>, concl: &[&str], act: Activation) -> Engine {
    let mut rb = block(
        concl
            .iter()
            .map(|t| rule(is("x", "on"), vec![then("y", t)]))
            .collect(),
    );
    rb.act = Some(act);
    let f = fb(
        vec![
            input("x", (0.0, 10.0), vec![tri("on", -5.0, 0.0, 5.5)]),
            output("y", (0.0, 10.0), terms, DefuzzMethod::Cog, nan_default()),
        ],
        vec![rb],
    );
    Engine::compile(&f, &EngineOptions::default()).unwrap()
}

#[test]
fn curved_cog_of_a_gaussian_peaking_at_the_range_end() {
    // A half Gaussian: its COG is σ·√(2/π). The middle of the range is far
    // in its tail (zero in f64), which once made the piece look empty.
    let sigma = 0.1;
    let g = term("g", Membership::Gaussian { mean: 0.0, sigma });
    let mut e = curved_case(vec![g], &["g"], Activation::Min);
    let want = sigma * (2.0 / std::f64::consts::PI).sqrt();
    let got = eval1(&mut e, 0.0);
    assert!((got - want).abs() <= 1e-9 * want, "{got} vs {want}");
}

#[test]
fn curved_cog_with_two_terms_clipped_at_the_same_degree() {
    // Bell and Gaussian clipped at one degree tie where both are clipped;
    // the switch search once stalled on the tie and lost the Bell's shoulder.
    // Reference: trapezoid rule on 2·10⁷ intervals (numpy).
    let terms = vec![
        term(
            "b",
            Membership::Bell {
                center: 4.187225544207691,
                width: 0.8203630294777758,
                slope: 3.1659986700590665,
            },
        ),
        term(
            "g",
            Membership::Gaussian {
                mean: 4.0970539081521125,
                sigma: 1.3675066458050404,
            },
        ),
    ];
    let mut e = curved_case(terms, &["g", "b"], Activation::Min);
    // x = 0.4822 gives both rules the degree 0.912169… of the original case.
    let x = 5.5 * (1.0 - 0.9121694531155856);
    let got = eval1(&mut e, x);
    assert!((got - 4.103476254070744).abs() < 1e-8, "{got}");
}

#[test]
fn curved_cog_finds_a_narrow_peak_between_samples() {
    // A narrow Gaussian rising above a point-list term (constant beyond its
    // points) only within ±0.05 of its mean: sampling alone misses it; the
    // mean as a breakpoint does not. Reference: trapezoid rule (numpy).
    let terms = vec![
        term(
            "g",
            Membership::Gaussian {
                mean: 4.252071357042763,
                sigma: 0.1,
            },
        ),
        term(
            "p",
            Membership::Points(vec![
                (7.737298652470391, 0.879220826152244),
                (8.54916867731906, 0.8364801003203504),
            ]),
        ),
    ];
    let mut e = curved_case(terms, &["g", "p"], Activation::Prod);
    let got = eval1(&mut e, 5.5 * (1.0 - 0.662968870005977));
    assert!((got - 4.962391540066978).abs() < 1e-8, "{got}");
}

#[test]
fn clipped_gaussians_agree_between_the_max_sweep_and_the_generic_path() {
    // One fired Gaussian per output: every S-norm gives the same aggregate.
    // Under MAX the clipping ends are found by the switch search, under ASUM
    // in closed form: two independent routes to the same COG.
    for (mean, sigma) in [(3.0, 0.7), (0.5, 2.0), (9.0, 0.2), (5.0, 4.0)] {
        let g = || {
            vec![
                term("g", Membership::Gaussian { mean, sigma }),
                tri("t", 20.0, 21.0, 22.0),
            ]
        };
        let mut max = curved_case(g(), &["g"], Activation::Min);
        let mut f_asum = max.clone();
        f_asum.outs[0].agg = SNorm::ProbabilisticSum;
        f_asum.outs[0].accu = Some(SNorm::ProbabilisticSum);
        f_asum.replan();
        assert_eq!(max.route_of(0).unwrap().0, Route::ClosedMax);
        assert_ne!(f_asum.route_of(0).unwrap().0, Route::ClosedMax);
        for x in [0.0, 0.3, 1.5, 4.0, 5.4] {
            let (a, b) = (eval1(&mut max, x), eval1(&mut f_asum, x));
            assert!(
                (a - b).abs() <= 1e-10 * a.abs().max(1.0),
                "N({mean}, {sigma}) x={x}: MAX {a} vs ASUM {b}"
            );
        }
    }
}

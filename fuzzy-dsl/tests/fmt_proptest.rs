//! Property: a random model survives `format_iec` then `parse` unchanged.
//!
//! The generator covers every membership-function variant (with heights where the
//! syntax has one), every norm, method and hedge, `DEFAULT` forms, fuzzylite
//! flags, rules with NOT, AND, OR, nested parentheses, hedges, `any`, rule and
//! per-conclusion weights, unlabelled rules, several rule blocks and function
//! blocks, and `OPTION` blocks. Numbers span the whole finite `f64` range, so the
//! shortest round-trip printing is exercised too. It only builds models in the
//! forms the parser produces (for instance a single `WITH` after the last
//! conclusion is always the rule's weight).

use fuzzy_dsl::format::{format_iec, number};
use fuzzy_dsl::model::*;
use fuzzy_dsl::parse::parse;
use proptest::prelude::*;
use proptest::strategy::BoxedStrategy;

fn num() -> BoxedStrategy<f64> {
    prop_oneof![
        (-50i32..50).prop_map(f64::from),
        (-4000i32..4000).prop_map(|k| f64::from(k) / 64.0),
        -1e3..1e3f64,
        any::<f64>().prop_filter("finite", |x| x.is_finite()),
        Just(-0.0),
        Just(1e-300),
    ]
    .boxed()
}

fn weight() -> BoxedStrategy<f64> {
    prop_oneof![Just(1.0), Just(0.5), 0.0..=1.0f64].boxed()
}

fn height() -> BoxedStrategy<f64> {
    prop_oneof![3 => Just(1.0), 1 => 0.0..1.0f64].boxed()
}

fn points(max: usize) -> BoxedStrategy<Vec<(f64, f64)>> {
    prop::collection::vec((num(), num()), 1..max).boxed()
}

/// `[a-zA-Z0-9_]{0,4}` after a fixed prefix, so no name is a keyword.
fn suffix() -> BoxedStrategy<String> {
    "[a-zA-Z0-9_]{0,4}".boxed()
}

/// The canonical function names the parser produces, with their arity.
const FUNCTIONS: &[(&str, usize)] = &[
    ("abs", 1),
    ("exp", 1),
    ("ln", 1),
    ("log10", 1),
    ("sin", 1),
    ("cos", 1),
    ("tanh", 1),
    ("sqrt", 1),
    ("floor", 1),
    ("round", 1),
    ("pow", 2),
    ("atan2", 2),
    ("fmod", 2),
    ("min", 2),
    ("max", 2),
    ("gt", 2),
];

fn fn_expr(vars: Vec<String>) -> BoxedStrategy<FnExpr> {
    let leaf = prop_oneof![
        num().prop_map(|x| FnExpr::Number(x.abs())),
        prop::sample::select(vars).prop_map(FnExpr::Var),
    ];
    leaf.prop_recursive(4, 24, 2, |inner| {
        prop_oneof![
            inner.clone().prop_map(|e| FnExpr::Neg(Box::new(e))),
            (
                prop::sample::select(vec![
                    BinOp::Add,
                    BinOp::Sub,
                    BinOp::Mul,
                    BinOp::Div,
                    BinOp::Pow,
                    BinOp::Rem
                ]),
                inner.clone(),
                inner.clone()
            )
                .prop_map(|(op, l, r)| FnExpr::Binary(op, Box::new(l), Box::new(r))),
            (prop::sample::select(FUNCTIONS), inner.clone(), inner).prop_map(
                |((name, arity), a, b)| {
                    let args = if arity == 1 { vec![a] } else { vec![a, b] };
                    FnExpr::Call(name.to_string(), args)
                }
            ),
        ]
    })
    .boxed()
}

/// FCL text for an expression; parentheses never become nodes, so the parser
/// reads it back to the same tree.
fn fn_text(e: &FnExpr) -> String {
    let atom = |e: &FnExpr| match e {
        FnExpr::Number(_) | FnExpr::Var(_) | FnExpr::Call(..) => fn_text(e),
        _ => format!("({})", fn_text(e)),
    };
    match e {
        FnExpr::Number(x) => number(*x),
        FnExpr::Var(v) => v.clone(),
        FnExpr::Neg(inner) => format!("-{}", atom(inner)),
        FnExpr::Binary(op, l, r) => {
            let op = match op {
                BinOp::Add => "+",
                BinOp::Sub => "-",
                BinOp::Mul => "*",
                BinOp::Div => "/",
                BinOp::Pow => "^",
                BinOp::Rem => "%",
            };
            format!("{} {op} {}", atom(l), atom(r))
        }
        FnExpr::Call(name, args) => {
            let args: Vec<String> = args.iter().map(fn_text).collect();
            format!("{name}({})", args.join(", "))
        }
    }
}

/// A membership function and its height.
fn membership(inputs: Vec<String>) -> BoxedStrategy<(Membership, f64)> {
    use Membership as M;
    let two = (num(), num());
    let four = (num(), num(), num(), num());
    prop_oneof![
        points(6).prop_map(|p| (M::Points(p), 1.0)),
        num().prop_map(|x| (M::Singleton(x), 1.0)),
        points(4).prop_map(|p| (M::Singletons(p), 1.0)),
        ((num(), num(), num()), height()).prop_map(|((a, b, c), h)| (M::Triangle { a, b, c }, h)),
        (four.clone(), height()).prop_map(|((a, b, c, d), h)| (M::Trapezoid { a, b, c, d }, h)),
        (two.clone(), height()).prop_map(|((start, end), h)| (M::Rectangle { start, end }, h)),
        (two.clone(), height()).prop_map(|((mean, sigma), h)| (M::Gaussian { mean, sigma }, h)),
        (four.clone(), height()).prop_map(|((mean_a, sigma_a, mean_b, sigma_b), h)| (
            M::GaussianProduct {
                mean_a,
                sigma_a,
                mean_b,
                sigma_b
            },
            h
        )),
        ((num(), num(), num()), height()).prop_map(|((center, width, slope), h)| (
            M::Bell {
                center,
                width,
                slope
            },
            h
        )),
        (two.clone(), height()).prop_map(|((center, width), h)| (M::Cosine { center, width }, h)),
        (two.clone(), height()).prop_map(|((start, end), h)| (M::Ramp { start, end }, h)),
        (two.clone(), height())
            .prop_map(|((inflection, slope), h)| (M::Sigmoid { inflection, slope }, h)),
        (four.clone(), height()).prop_map(|((left, rising, falling, right), h)| (
            M::SigmoidDifference {
                left,
                rising,
                falling,
                right
            },
            h
        )),
        (four.clone(), height()).prop_map(|((left, rising, falling, right), h)| (
            M::SigmoidProduct {
                left,
                rising,
                falling,
                right
            },
            h
        )),
        (two.clone(), height()).prop_map(|((start, end), h)| (M::SShape { start, end }, h)),
        (two.clone(), height()).prop_map(|((start, end), h)| (M::ZShape { start, end }, h)),
        (four, height()).prop_map(|((a, b, c, d), h)| (M::PiShape { a, b, c, d }, h)),
        (two.clone(), height())
            .prop_map(|((inflection, end), h)| (M::Concave { inflection, end }, h)),
        (two.clone(), height()).prop_map(|((center, width), h)| (M::Spike { center, width }, h)),
        (two, height()).prop_map(|((start, direction), h)| (M::Binary { start, direction }, h)),
        (points(4), height()).prop_map(|(p, h)| (M::Discrete(p), h)),
        num().prop_map(|x| (M::Constant(x), 1.0)),
        prop::collection::vec(num(), 1..5).prop_map(|c| (M::Linear(c), 1.0)),
        fn_expr(inputs).prop_map(|expr| (
            M::Function {
                text: fn_text(&expr),
                expr
            },
            1.0
        )),
    ]
    .boxed()
}

fn terms(inputs: Vec<String>) -> BoxedStrategy<Vec<Term>> {
    prop::collection::vec((suffix(), membership(inputs)), 0..5)
        .prop_map(|ts| {
            ts.into_iter()
                .enumerate()
                .map(|(i, (sfx, (mf, height)))| Term {
                    name: format!("t{i}{sfx}"),
                    span: Span::default(),
                    mf,
                    height,
                })
                .collect()
        })
        .boxed()
}

fn tnorm() -> BoxedStrategy<TNorm> {
    prop::sample::select(vec![
        TNorm::Min,
        TNorm::Prod,
        TNorm::BoundedDifference,
        TNorm::DrasticProduct,
        TNorm::EinsteinProduct,
        TNorm::HamacherProduct,
        TNorm::NilpotentMinimum,
    ])
    .boxed()
}

fn snorm() -> BoxedStrategy<SNorm> {
    prop::sample::select(vec![
        SNorm::Max,
        SNorm::ProbabilisticSum,
        SNorm::BoundedSum,
        SNorm::DrasticSum,
        SNorm::EinsteinSum,
        SNorm::HamacherSum,
        SNorm::NilpotentMaximum,
        SNorm::NormalizedSum,
        SNorm::UnboundedSum,
    ])
    .boxed()
}

fn activation() -> BoxedStrategy<Activation> {
    prop::sample::select(vec![
        Activation::Min,
        Activation::Prod,
        Activation::BoundedDifference,
        Activation::DrasticProduct,
        Activation::EinsteinProduct,
        Activation::HamacherProduct,
        Activation::NilpotentMinimum,
    ])
    .boxed()
}

fn method() -> BoxedStrategy<DefuzzMethod> {
    prop::sample::select(vec![
        DefuzzMethod::Cog,
        DefuzzMethod::Coa,
        DefuzzMethod::Lm,
        DefuzzMethod::Rm,
        DefuzzMethod::Mm,
        DefuzzMethod::Cogs,
        DefuzzMethod::WeightedAverage,
        DefuzzMethod::WeightedSum,
    ])
    .boxed()
}

fn default_value() -> BoxedStrategy<DefaultValue> {
    prop_oneof![
        Just(DefaultValue::default()),
        (prop_oneof![Just(f64::NAN), num()], any::<bool>()).prop_map(|(value, keep_previous)| {
            DefaultValue {
                value,
                keep_previous,
                explicit: true,
            }
        }),
    ]
    .boxed()
}

/// A `DEFUZZIFY` block's settings.
fn defuzzify() -> BoxedStrategy<Defuzzify> {
    (
        prop::option::of(method()),
        default_value(),
        prop::option::of(snorm()),
    )
        .prop_map(|(method, default, accu)| Defuzzify {
            method,
            default,
            accu,
        })
        .boxed()
}

fn variable(name: String, kind: VarKind, inputs: Vec<String>) -> BoxedStrategy<Variable> {
    let types = prop::sample::select(vec!["REAL", "LREAL", "INT", "BOOL"]);
    let range = prop::option::of((num(), num()));
    // Which block describes the variable: none, FUZZIFY, or DEFUZZIFY.
    let block = match kind {
        VarKind::Input => prop::sample::select(vec![0u8, 1]).boxed(),
        VarKind::Output => prop::sample::select(vec![0u8, 2]).boxed(),
        VarKind::Local => prop::sample::select(vec![0u8, 1, 2]).boxed(),
    };
    (
        types,
        range,
        block,
        terms(inputs),
        any::<(bool, bool, bool)>(),
        defuzzify(),
    )
        .prop_map(
            move |(ty, range, block, terms, (enabled, lock_range, lock_previous), defuzz)| {
                let has_block = block != 0;
                Variable {
                    name: name.clone(),
                    span: Span::default(),
                    kind,
                    ty: ty.to_string(),
                    range,
                    range_span: range.map(|_| Span::default()),
                    terms: if has_block { terms } else { Vec::new() },
                    enabled: enabled || !has_block,
                    lock_range: lock_range && has_block,
                    // fuzzylite allows LOCK : PREVIOUS on outputs only.
                    lock_previous: lock_previous && block == 2,
                    // The parser gives every DEFUZZIFY block its settings, even empty.
                    defuzzify: (block == 2).then_some(defuzz),
                    block_span: has_block.then(Span::default),
                }
            },
        )
        .boxed()
}

fn hedge() -> BoxedStrategy<Hedge> {
    prop::sample::select(vec![
        Hedge::Very,
        Hedge::Somewhat,
        Hedge::Extremely,
        Hedge::Seldom,
        Hedge::Not,
    ])
    .boxed()
}

/// Hedges as the parser builds them: a leading `not` is the negation, not a hedge.
fn hedges(first_may_be_not: bool) -> BoxedStrategy<Vec<Hedge>> {
    prop::collection::vec(hedge(), 0..3)
        .prop_map(move |mut hs| {
            if !first_may_be_not && hs.first() == Some(&Hedge::Not) {
                hs[0] = Hedge::Very;
            }
            hs
        })
        .boxed()
}

fn term_ref() -> BoxedStrategy<String> {
    (0..4usize, suffix())
        .prop_map(|(i, s)| format!("t{i}{s}"))
        .boxed()
}

fn proposition(vars: Vec<String>) -> BoxedStrategy<Antecedent> {
    (
        prop::sample::select(vars),
        any::<bool>(),
        hedges(true),
        term_ref(),
        prop::bool::weighted(0.1),
    )
        .prop_map(|(var, negated, mut hedges, term, any)| {
            while !negated && hedges.first() == Some(&Hedge::Not) {
                hedges.remove(0);
            }
            let term = if any {
                hedges.push(Hedge::Any);
                String::new()
            } else {
                term
            };
            Antecedent::Is(Proposition {
                var,
                var_span: Span::default(),
                negated,
                hedges,
                term,
                term_span: Span::default(),
            })
        })
        .boxed()
}

fn antecedent(vars: Vec<String>) -> BoxedStrategy<Antecedent> {
    proposition(vars)
        .prop_recursive(4, 16, 2, |inner| {
            prop_oneof![
                inner.clone().prop_map(|a| Antecedent::Not(Box::new(a))),
                (inner.clone(), inner.clone())
                    .prop_map(|(l, r)| Antecedent::And(Box::new(l), Box::new(r))),
                (inner.clone(), inner).prop_map(|(l, r)| Antecedent::Or(Box::new(l), Box::new(r))),
            ]
        })
        .boxed()
}

fn conclusion(vars: Vec<String>) -> BoxedStrategy<Conclusion> {
    (
        prop::sample::select(vars),
        hedges(false),
        term_ref(),
        prop::option::of(weight()),
    )
        .prop_map(|(var, hedges, term, weight)| Conclusion {
            var,
            var_span: Span::default(),
            hedges,
            term,
            term_span: Span::default(),
            weight,
        })
        .boxed()
}

fn rule(vars: Vec<String>, targets: Vec<String>) -> BoxedStrategy<Rule> {
    let label = prop_oneof![
        Just(None),
        (1..100u32).prop_map(|n| Some(n.to_string())),
        "[a-z][a-z0-9_.]{0,4}".prop_map(Some),
    ];
    (
        label,
        antecedent(vars),
        prop::collection::vec(conclusion(targets), 1..4),
        prop::option::of(weight()),
    )
        .prop_map(|(label, antecedent, mut conclusions, rule_weight)| {
            // The parser's reading of WITH: per conclusion as soon as a conclusion
            // other than the last has one; otherwise a WITH at the end weighs the rule.
            let per_conclusion = conclusions.iter().rev().skip(1).any(|c| c.weight.is_some());
            let weight = if per_conclusion {
                None
            } else {
                let last = conclusions.last_mut().unwrap().weight.take();
                for c in &mut conclusions {
                    c.weight = None;
                }
                last.or(rule_weight)
            };
            Rule {
                label,
                span: Span::default(),
                antecedent,
                conclusions,
                weight,
            }
        })
        .boxed()
}

fn rule_block(vars: Vec<String>, targets: Vec<String>) -> BoxedStrategy<RuleBlock> {
    (
        prop_oneof![Just(String::new()), suffix().prop_map(|s| format!("rb{s}"))],
        prop::option::of(tnorm()),
        prop::option::of(snorm()),
        prop::option::of(activation()),
        prop::option::of(snorm()),
        prop::bool::weighted(0.9),
        prop::collection::vec(rule(vars, targets), 0..5),
    )
        .prop_map(|(name, and, or, act, accu, enabled, rules)| RuleBlock {
            name,
            span: Span::default(),
            and,
            or,
            act,
            accu,
            enabled,
            rules,
        })
        .boxed()
}

fn option_block() -> BoxedStrategy<OptionBlock> {
    "[a-z0-9 =\n]{0,20}"
        .prop_map(|body| OptionBlock {
            body: body.trim().to_string(),
            span: Span::default(),
        })
        .boxed()
}

fn function_block() -> BoxedStrategy<FunctionBlock> {
    (
        prop_oneof![Just(String::new()), suffix().prop_map(|s| format!("fb{s}"))],
        1..4usize,
        1..3usize,
        0..2usize,
        suffix(),
    )
        .prop_flat_map(|(name, n_in, n_out, n_loc, sfx)| {
            let mut names = Vec::new();
            for (prefix, n, kind) in [
                ("in", n_in, VarKind::Input),
                ("out", n_out, VarKind::Output),
                ("loc", n_loc, VarKind::Local),
            ] {
                for i in 0..n {
                    names.push((format!("{prefix}{i}{sfx}"), kind));
                }
            }
            let inputs: Vec<String> = names
                .iter()
                .filter(|(_, k)| *k == VarKind::Input)
                .map(|(n, _)| n.clone())
                .collect();
            let all: Vec<String> = names.iter().map(|(n, _)| n.clone()).collect();
            let targets: Vec<String> = names
                .iter()
                .filter(|(_, k)| *k != VarKind::Input)
                .map(|(n, _)| n.clone())
                .collect();
            let variables: Vec<BoxedStrategy<Variable>> = names
                .into_iter()
                .map(|(n, k)| variable(n, k, inputs.clone()))
                .collect();
            (
                Just(name),
                variables,
                prop::collection::vec(rule_block(all, targets), 0..3),
                prop::collection::vec(option_block(), 0..2),
            )
        })
        .prop_map(|(name, variables, rule_blocks, options)| FunctionBlock {
            name,
            span: Span::default(),
            variables,
            rule_blocks,
            options,
        })
        .boxed()
}

fn file() -> BoxedStrategy<FclFile> {
    prop::collection::vec(function_block(), 1..3)
        .prop_map(|blocks| FclFile {
            blocks,
            comments: Vec::new(),
        })
        .boxed()
}

/// The first line where two debug dumps differ, with some context (spans aside,
/// since they never compare unequal).
fn first_difference(expected: &str, actual: &str) -> String {
    let clean = |s: &str| -> Vec<String> {
        s.lines()
            .filter(|l| {
                !l.trim_start().starts_with("start:") && !l.trim_start().starts_with("end:")
            })
            .map(String::from)
            .collect()
    };
    let (e, a) = (clean(expected), clean(actual));
    let i = e
        .iter()
        .zip(&a)
        .position(|(x, y)| x != y)
        .unwrap_or(e.len().min(a.len()));
    let from = i.saturating_sub(8);
    format!(
        "line {i}:\n--- generated\n{}\n--- parsed\n{}",
        e[from..(i + 2).min(e.len())].join("\n"),
        a[from..(i + 2).min(a.len())].join("\n")
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn random_models_survive_fmt_then_parse(model in file()) {
        let text = format_iec(&model, None);
        let parsed = match parse(&text) {
            Ok(parsed) => parsed,
            Err(diags) => {
                return Err(TestCaseError::fail(format!(
                    "formatted text does not parse:\n{}\n{text}",
                    fuzzy_dsl::diag::render_all(&diags, &text, "formatted")
                )))
            }
        };
        if parsed != model {
            return Err(TestCaseError::fail(format!(
                "model changed at {}\n{text}",
                first_difference(&format!("{model:#?}"), &format!("{parsed:#?}"))
            )));
        }
        prop_assert_eq!(format_iec(&parsed, Some(&text)), text);
    }
}

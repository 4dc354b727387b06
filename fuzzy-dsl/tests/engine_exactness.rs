//! Exactness: on random piecewise-linear Mamdani systems the exact engine
//! agrees with a brute-force midpoint integrator of 10⁶ samples (10⁵ in debug
//! builds) that shares no code with it.
//!
//! The brute force re-implements fuzzification, rule firing, activation and
//! accumulation from their definitions; its own error is O(range/N) near
//! jumps and O((range/N)²) elsewhere, so the tolerance is 2e-5 of the range
//! for COG and COA and 1e-4 for LM, RM and MM (whose brute-force answer is a
//! sample position).

use fuzzy_dsl::model::*;
use fuzzy_dsl::{Engine, EngineOptions};
use proptest::prelude::*;

const LO: f64 = 0.0;
const HI: f64 = 10.0;

#[derive(Debug, Clone)]
enum Shape {
    Tri(f64, f64, f64),
    Trap(f64, f64, f64, f64),
    Rect(f64, f64),
    Ramp(f64, f64),
    Points(Vec<(f64, f64)>),
    Gauss(f64, f64),
    Bell(f64, f64, f64),
    Cos(f64, f64),
}

impl Shape {
    fn membership(&self) -> Membership {
        match self.clone() {
            Shape::Tri(a, b, c) => Membership::Triangle { a, b, c },
            Shape::Trap(a, b, c, d) => Membership::Trapezoid { a, b, c, d },
            Shape::Rect(start, end) => Membership::Rectangle { start, end },
            Shape::Ramp(start, end) => Membership::Ramp { start, end },
            Shape::Points(p) => Membership::Points(p),
            Shape::Gauss(mean, sigma) => Membership::Gaussian { mean, sigma },
            Shape::Bell(center, width, slope) => Membership::Bell {
                center,
                width,
                slope,
            },
            Shape::Cos(center, width) => Membership::Cosine { center, width },
        }
    }

    /// Independent evaluation from the definitions.
    fn mu(&self, x: f64) -> f64 {
        fn lin(x0: f64, y0: f64, x1: f64, y1: f64, x: f64) -> f64 {
            y0 + (y1 - y0) * (x - x0) / (x1 - x0)
        }
        match *self {
            Shape::Tri(a, b, c) => {
                if x <= a || x >= c {
                    0.0
                } else if x <= b {
                    lin(a, 0.0, b, 1.0, x)
                } else {
                    lin(b, 1.0, c, 0.0, x)
                }
            }
            Shape::Trap(a, b, c, d) => {
                if x <= a || x >= d {
                    0.0
                } else if x < b {
                    lin(a, 0.0, b, 1.0, x)
                } else if x <= c {
                    1.0
                } else {
                    lin(c, 1.0, d, 0.0, x)
                }
            }
            Shape::Rect(s, e) => {
                if x >= s && x <= e {
                    1.0
                } else {
                    0.0
                }
            }
            Shape::Ramp(s, e) => {
                if s < e {
                    ((x - s) / (e - s)).clamp(0.0, 1.0)
                } else {
                    ((s - x) / (s - e)).clamp(0.0, 1.0)
                }
            }
            Shape::Points(ref p) => {
                if x <= p[0].0 {
                    return p[0].1;
                }
                for w in p.windows(2) {
                    if x <= w[1].0 {
                        return lin(w[0].0, w[0].1, w[1].0, w[1].1, x);
                    }
                }
                p[p.len() - 1].1
            }
            Shape::Gauss(m, sd) => (-(x - m) * (x - m) / (2.0 * sd * sd)).exp(),
            Shape::Bell(c, w, sl) => 1.0 / (1.0 + ((x - c) / w).abs().powf(2.0 * sl)),
            Shape::Cos(c, w) => {
                if (x - c).abs() > 0.5 * w {
                    0.0
                } else {
                    0.5 * (1.0 + (2.0 * std::f64::consts::PI / w * (x - c)).cos())
                }
            }
        }
    }
}

fn sorted(mut v: Vec<f64>) -> Vec<f64> {
    v.sort_by(f64::total_cmp);
    v
}

fn shape() -> impl Strategy<Value = Shape> {
    let pt = -2.0f64..12.0;
    prop_oneof![
        prop::collection::vec(pt.clone(), 3).prop_map(|v| {
            let v = sorted(v);
            Shape::Tri(v[0], v[1] + 0.01, v[2] + 0.02)
        }),
        prop::collection::vec(pt.clone(), 4).prop_map(|v| {
            let v = sorted(v);
            Shape::Trap(v[0], v[1] + 0.01, v[2] + 0.02, v[3] + 0.03)
        }),
        prop::collection::vec(pt.clone(), 2).prop_map(|v| {
            let v = sorted(v);
            Shape::Rect(v[0], v[1] + 0.05)
        }),
        (pt.clone(), pt.clone()).prop_filter_map("distinct", |(a, b)| {
            ((a - b).abs() > 0.05).then_some(Shape::Ramp(a, b))
        }),
        prop::collection::vec((pt, 0.0f64..1.0), 2..6).prop_map(|v| {
            let mut v = v;
            v.sort_by(|a, b| a.0.total_cmp(&b.0));
            for i in 1..v.len() {
                if v[i].0 <= v[i - 1].0 {
                    v[i].0 = v[i - 1].0 + 0.01;
                }
            }
            Shape::Points(v)
        }),
    ]
}

#[derive(Debug, Clone)]
struct RuleSpec {
    a_term: usize,
    b_term: Option<(usize, bool)>, // (term, is_and)
    negate_a: bool,
    out_term: usize,
    weight: Option<f64>,
}

#[derive(Debug, Clone)]
struct System {
    out_terms: Vec<Shape>,
    rules: Vec<RuleSpec>,
    act: Activation,
    accu: SNorm,
    method: DefuzzMethod,
    a: f64,
    b: f64,
}

fn rule_spec(n_out: usize) -> impl Strategy<Value = RuleSpec> {
    (
        0usize..3,
        prop::option::of((0usize..3, any::<bool>())),
        prop::bool::weighted(0.2),
        0..n_out,
        prop::option::of(0.2f64..1.0),
    )
        .prop_map(|(a_term, b_term, negate_a, out_term, weight)| RuleSpec {
            a_term,
            b_term,
            negate_a,
            out_term,
            weight,
        })
}

fn curved_shape() -> impl Strategy<Value = Shape> {
    prop_oneof![
        (-1.0f64..11.0, 0.1f64..3.0).prop_map(|(m, s)| Shape::Gauss(m, s)),
        (-1.0f64..11.0, 0.2f64..3.0, 0.5f64..4.0).prop_map(|(c, w, s)| Shape::Bell(c, w, s)),
        (-1.0f64..11.0, 0.5f64..8.0).prop_map(|(c, w)| Shape::Cos(c, w)),
        shape(),
    ]
}

/// Random systems with curved output terms, MAX accumulation and COG.
fn curved_system() -> impl Strategy<Value = System> {
    max_cog_system(prop::collection::vec(curved_shape(), 1..5))
}

/// Random systems whose output terms are all Gaussians, or all Cosines of
/// one width, under MAX and COG: the closed-form path of the engine.
fn closed_family_system() -> impl Strategy<Value = System> {
    max_cog_system(closed_family_terms())
}

/// Random systems that mix terms of one closed family with PL terms under
/// MAX and COG: the closed-form path, with root searches where a PL segment
/// meets a curve.
fn mixed_family_system() -> impl Strategy<Value = System> {
    let terms = (closed_family_terms(), prop::collection::vec(shape(), 1..4)).prop_map(
        |(mut curved, pl)| {
            curved.truncate(3);
            curved.extend(pl);
            curved
        },
    );
    max_cog_system(terms)
}

/// Rules, activation (MIN or PROD) and inputs for the given output terms,
/// under MAX accumulation and COG.
fn max_cog_system(terms: impl Strategy<Value = Vec<Shape>>) -> impl Strategy<Value = System> {
    terms.prop_flat_map(|out_terms| {
        let n = out_terms.len();
        (
            Just(out_terms),
            prop::collection::vec(rule_spec(n), 1..7),
            prop_oneof![Just(Activation::Min), Just(Activation::Prod)],
            0.0f64..10.0,
            0.0f64..10.0,
        )
            .prop_map(|(out_terms, rules, act, a, b)| System {
                out_terms,
                rules,
                act,
                accu: SNorm::Max,
                method: DefuzzMethod::Cog,
                a,
                b,
            })
    })
}

/// Random systems with curved output terms accumulated by a smooth S-norm
/// (ASUM, ESUM, HSUM, SUM) and COG: the piecewise path.
fn curved_sum_system() -> impl Strategy<Value = System> {
    sum_cog_system(prop::collection::vec(curved_shape(), 1..5))
}

/// Output terms of one closed family (only Gaussians, or only Cosines of
/// one width).
fn closed_family_terms() -> impl Strategy<Value = Vec<Shape>> {
    let gaussians = prop::collection::vec(
        (-1.0f64..11.0, 0.1f64..3.0).prop_map(|(m, s)| Shape::Gauss(m, s)),
        1..6,
    );
    let cosines = (0.5f64..8.0).prop_flat_map(|w| {
        prop::collection::vec((-1.0f64..11.0).prop_map(move |c| Shape::Cos(c, w)), 1..6)
    });
    prop_oneof![gaussians, cosines]
}

/// Rules, activation (MIN or PROD), a smooth S-norm (ASUM, ESUM, HSUM, SUM)
/// and inputs for the given output terms, with COG.
fn sum_cog_system(terms: impl Strategy<Value = Vec<Shape>>) -> impl Strategy<Value = System> {
    terms.prop_flat_map(|out_terms| {
        let n = out_terms.len();
        (
            Just(out_terms),
            prop::collection::vec(rule_spec(n), 1..7),
            prop_oneof![Just(Activation::Min), Just(Activation::Prod)],
            prop_oneof![
                Just(SNorm::ProbabilisticSum),
                Just(SNorm::EinsteinSum),
                Just(SNorm::HamacherSum),
                Just(SNorm::UnboundedSum),
            ],
            0.0f64..10.0,
            0.0f64..10.0,
        )
            .prop_map(|(out_terms, rules, act, accu, a, b)| System {
                out_terms,
                rules,
                act,
                accu,
                method: DefuzzMethod::Cog,
                a,
                b,
            })
    })
}

fn system() -> impl Strategy<Value = System> {
    prop::collection::vec(shape(), 1..5).prop_flat_map(|out_terms| {
        let n = out_terms.len();
        (
            Just(out_terms),
            prop::collection::vec(rule_spec(n), 1..7),
            prop_oneof![Just(Activation::Min), Just(Activation::Prod)],
            prop_oneof![
                Just(SNorm::Max),
                Just(SNorm::UnboundedSum),
                Just(SNorm::BoundedSum),
                Just(SNorm::NormalizedSum),
                Just(SNorm::ProbabilisticSum),
                Just(SNorm::DrasticSum),
                Just(SNorm::NilpotentMaximum),
            ],
            prop_oneof![
                Just(DefuzzMethod::Cog),
                Just(DefuzzMethod::Coa),
                Just(DefuzzMethod::Lm),
                Just(DefuzzMethod::Rm),
                Just(DefuzzMethod::Mm),
            ],
            0.0f64..10.0,
            0.0f64..10.0,
        )
            .prop_map(|(out_terms, rules, act, accu, method, a, b)| System {
                out_terms,
                rules,
                act,
                accu,
                method,
                a,
                b,
            })
    })
}

/// Input terms: three fixed triangles per input.
fn input_shapes() -> [Shape; 3] {
    [
        Shape::Tri(-5.0, 0.0, 5.5),
        Shape::Tri(1.0, 5.0, 9.0),
        Shape::Tri(4.5, 10.0, 15.0),
    ]
}

fn sp() -> Span {
    Span::default()
}

fn variable(name: &str, kind: VarKind, shapes: &[Shape], d: Option<Defuzzify>) -> Variable {
    Variable {
        name: name.into(),
        span: sp(),
        kind,
        ty: "REAL".into(),
        range: Some((LO, HI)),
        range_span: None,
        terms: shapes
            .iter()
            .enumerate()
            .map(|(i, s)| Term {
                name: format!("t{i}"),
                span: sp(),
                mf: s.membership(),
                height: 1.0,
            })
            .collect(),
        enabled: true,
        lock_range: false,
        lock_previous: false,
        defuzzify: d,
        block_span: None,
    }
}

fn prop_of(var: &str, term: usize, negated: bool) -> Antecedent {
    Antecedent::Is(Proposition {
        var: var.into(),
        var_span: sp(),
        negated,
        hedges: vec![],
        term: format!("t{term}"),
        term_span: sp(),
    })
}

fn build(s: &System) -> FunctionBlock {
    let ins = input_shapes();
    let rules = s
        .rules
        .iter()
        .map(|r| {
            let a = prop_of("a", r.a_term, r.negate_a);
            let antecedent = match r.b_term {
                None => a,
                Some((t, true)) => Antecedent::And(Box::new(a), Box::new(prop_of("b", t, false))),
                Some((t, false)) => Antecedent::Or(Box::new(a), Box::new(prop_of("b", t, false))),
            };
            Rule {
                label: None,
                span: sp(),
                antecedent,
                conclusions: vec![Conclusion {
                    var: "y".into(),
                    var_span: sp(),
                    hedges: vec![],
                    term: format!("t{}", r.out_term),
                    term_span: sp(),
                    weight: None,
                }],
                weight: r.weight,
            }
        })
        .collect();
    FunctionBlock {
        name: "random".into(),
        span: sp(),
        variables: vec![
            variable("a", VarKind::Input, &ins, None),
            variable("b", VarKind::Input, &ins, None),
            variable(
                "y",
                VarKind::Output,
                &s.out_terms,
                Some(Defuzzify {
                    method: Some(s.method),
                    default: DefaultValue::default(),
                    accu: Some(s.accu),
                }),
            ),
        ],
        rule_blocks: vec![RuleBlock {
            name: "r".into(),
            span: sp(),
            and: Some(TNorm::Min),
            or: Some(SNorm::Max),
            act: Some(s.act),
            accu: None,
            enabled: true,
            rules,
        }],
        options: vec![],
    }
}

fn snorm(s: SNorm, a: f64, b: f64) -> f64 {
    match s {
        SNorm::Max => a.max(b),
        SNorm::UnboundedSum => a + b,
        SNorm::BoundedSum | SNorm::NormalizedSum => (a + b).min(1.0),
        SNorm::ProbabilisticSum => a + b - a * b,
        SNorm::EinsteinSum => (a + b) / (1.0 + a * b),
        SNorm::HamacherSum => {
            // fuzzylite's `Op::isEq(a·b, 1)`, with its 1e-6 tolerance: the
            // engine keeps that, and near a peak of 1 it moves the COG by
            // about 1e-6.
            if a * b == 1.0 || (a * b - 1.0).abs() < 1e-6 {
                1.0
            } else {
                (a + b - 2.0 * a * b) / (1.0 - a * b)
            }
        }
        SNorm::DrasticSum => {
            if a.min(b) == 0.0 {
                a.max(b)
            } else {
                1.0
            }
        }
        SNorm::NilpotentMaximum => {
            if a + b < 1.0 {
                a.max(b)
            } else {
                1.0
            }
        }
    }
}

/// What [`brute_force`] returns for LM, RM or MM when the maximum is a tie.
const TIE: f64 = f64::INFINITY;

/// `None` when no rule fires; [`TIE`] when the maximum cannot be resolved.
fn brute_force(s: &System, n: usize) -> Option<f64> {
    let ins = input_shapes();
    let mut acts = Vec::new();
    for r in &s.rules {
        let mut a = ins[r.a_term].mu(s.a);
        if r.negate_a {
            a = 1.0 - a;
        }
        let d = match r.b_term {
            None => a,
            Some((t, true)) => a.min(ins[t].mu(s.b)),
            Some((t, false)) => a.max(ins[t].mu(s.b)),
        };
        let d = r.weight.unwrap_or(1.0) * d;
        if d >= 1e-6 {
            acts.push((r.out_term, d));
        }
    }
    if acts.is_empty() {
        return None;
    }
    let dx = (HI - LO) / n as f64;
    let mu = |x: f64| {
        let mut m = 0.0;
        for &(t, w) in &acts {
            let v = s.out_terms[t].mu(x);
            let v = match s.act {
                Activation::Prod => v * w,
                _ => v.min(w),
            };
            m = snorm(s.accu, m, v);
        }
        m
    };
    let ys: Vec<f64> = (0..n).map(|i| mu(LO + (i as f64 + 0.5) * dx)).collect();
    let xs = |i: usize| LO + (i as f64 + 0.5) * dx;
    Some(match s.method {
        DefuzzMethod::Cog => {
            let (mut a, mut m) = (0.0, 0.0);
            for (i, &y) in ys.iter().enumerate() {
                a += y;
                m += y * xs(i);
            }
            m / a
        }
        DefuzzMethod::Coa => {
            let total: f64 = ys.iter().sum();
            if total <= 0.0 {
                return Some(f64::NAN);
            }
            let mut acc = 0.0;
            let mut left = HI;
            for (i, &y) in ys.iter().enumerate() {
                if acc + y >= 0.5 * total {
                    left = xs(i) - 0.5 * dx + dx * (0.5 * total - acc) / y;
                    break;
                }
                acc += y;
            }
            let mut acc = 0.0;
            let mut right = LO;
            for (i, &y) in ys.iter().enumerate().rev() {
                if acc + y >= 0.5 * total {
                    right = xs(i) + 0.5 * dx - dx * (0.5 * total - acc) / y;
                    break;
                }
                acc += y;
            }
            0.5 * (left + right)
        }
        _ => {
            let h = ys.iter().fold(f64::NEG_INFINITY, |m, &y| m.max(y));
            // Two separate regions within 1e-4 of the maximum are a tie that
            // sampling cannot resolve (which peak a sample lands closest to is
            // chance); LM, RM and MM are discontinuous there, so skip the case.
            let near = h - 1e-4 * h.abs();
            let regions = ys
                .windows(2)
                .filter(|w| w[0] < near && w[1] >= near)
                .count()
                + usize::from(ys[0] >= near);
            if regions > 1 {
                return Some(TIE);
            }
            let thr = h - 1e-12 * h.abs();
            let first = ys.iter().position(|&y| y >= thr).unwrap();
            let last = ys.iter().rposition(|&y| y >= thr).unwrap();
            match s.method {
                DefuzzMethod::Lm => xs(first),
                DefuzzMethod::Rm => xs(last),
                _ => {
                    let mut end = first;
                    while end + 1 < n && ys[end + 1] >= thr {
                        end += 1;
                    }
                    0.5 * (xs(first) + xs(end))
                }
            }
        }
    })
}

fn samples() -> usize {
    if cfg!(debug_assertions) {
        100_000
    } else {
        1_000_000
    }
}

/// `ENGINE_EXACTNESS_CASES=n` runs a deeper search.
fn cases() -> u32 {
    if let Some(n) = std::env::var("ENGINE_EXACTNESS_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
    {
        return n;
    }
    if cfg!(debug_assertions) {
        12
    } else {
        96
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]

    #[test]
    fn exact_engine_matches_brute_force(s in system()) {
        let mut engine = Engine::compile(&build(&s), &EngineOptions::default()).unwrap();
        let mut out = [0.0];
        engine.evaluate(&[s.a, s.b], &mut out);
        let got = out[0];
        match brute_force(&s, samples()) {
            None => prop_assert!(got.is_nan(), "no rule fired, DEFAULT is NaN, got {got}"),
            Some(TIE) => {}
            Some(want) => {
                if want.is_nan() {
                    prop_assert!(got.is_nan(), "zero area: want NaN, got {got}");
                } else {
                    let tol = match s.method {
                        DefuzzMethod::Cog | DefuzzMethod::Coa => 2e-5,
                        _ => 1e-4,
                    } * (HI - LO);
                    prop_assert!((got - want).abs() <= tol, "exact {got} vs brute force {want} ({:?})", s.method);
                }
            }
        }
    }
}

/// The exact COG of a curved system against the brute force: within 1e-8
/// of the range on continuous aggregates, 2e-5 where a rectangle or a point
/// list puts a jump in the aggregate (the brute force errs by O(range/N)
/// there); looser in debug builds, which sample less.
fn check_curved_cog(s: &System) -> Result<(), TestCaseError> {
    let mut engine = Engine::compile(&build(s), &EngineOptions::default()).unwrap();
    let mut out = [0.0];
    engine.evaluate(&[s.a, s.b], &mut out);
    let got = out[0];
    match brute_force(s, samples()) {
        None => prop_assert!(got.is_nan()),
        Some(want) if want.is_nan() => prop_assert!(got.is_nan()),
        Some(want) => {
            let jumps = s
                .out_terms
                .iter()
                .any(|t| matches!(t, Shape::Rect(..) | Shape::Points(..)));
            let tol = match (jumps, cfg!(debug_assertions)) {
                (true, false) => 2e-5,
                (true, true) => 2e-4,
                (false, false) => 1e-8,
                (false, true) => 1e-5,
            } * (HI - LO);
            prop_assert!(
                (got - want).abs() <= tol,
                "exact {got} vs brute force {want}"
            );
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]

    /// Curved terms (Gaussian, Bell, Cosine, mixed with PL ones): COG within
    /// 1e-8 of the range on continuous aggregates (the brute force's own
    /// error reaches about 1e-9 of the range where a tiny clip level makes
    /// ramps a few samples wide; checked against the closed form in such a
    /// case), or the PL test's 2e-5 when a rectangle or a point list puts a
    /// jump in the aggregate (where the brute force's error is O(range/N)).
    #[test]
    fn curved_cog_matches_brute_force(s in curved_system()) {
        check_curved_cog(&s)?;
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]

    /// Only Gaussians, or only Cosines of one width, under MAX: the
    /// closed-form centroid within 1e-8 of the range.
    #[test]
    fn closed_form_max_cog_matches_brute_force(s in closed_family_system()) {
        check_curved_cog(&s)?;
    }

    /// One closed family mixed with PL terms under MAX: within 1e-8 of the
    /// range (2e-5 where a rectangle or a point list jumps).
    #[test]
    fn closed_form_max_cog_with_pl_terms_matches_brute_force(s in mixed_family_system()) {
        check_curved_cog(&s)?;
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]

    /// Curved terms under ASUM, ESUM, HSUM or SUM: COG within 1e-8 of the
    /// range on continuous aggregates (2e-5 with a jump, as above).
    #[test]
    fn curved_sums_match_brute_force(s in curved_sum_system()) {
        check_curved_cog(&s)?;
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]

    /// Only Gaussians, or only Cosines of one width, under ASUM, ESUM, HSUM
    /// or SUM (the closed forms of SUM, and of ASUM over Gaussians): COG
    /// within 1e-8 of the range.
    #[test]
    fn closed_form_sums_match_brute_force(s in sum_cog_system(closed_family_terms())) {
        check_curved_cog(&s)?;
    }
}

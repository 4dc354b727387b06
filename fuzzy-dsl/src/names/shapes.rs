//! The membership shapes: one [`ShapeRow`] per [`Membership`] variant, with its
//! words in each dialect and its parameters.
//!
//! The model's parameter order is fuzzylite 6's (`Bell center width slope`); a
//! jFuzzyLogic spelling that orders or scales its parameters differently says
//! how to map them ([`Spelling::to_model`]).

use crate::model::Membership;

/// Which [`Membership`] variant a term has, without its parameters.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[allow(missing_docs)]
pub enum ShapeKind {
    Points,
    Singleton,
    Singletons,
    Triangle,
    Trapezoid,
    Rectangle,
    Gaussian,
    GaussianProduct,
    Bell,
    Cosine,
    Ramp,
    Sigmoid,
    SigmoidDifference,
    SigmoidProduct,
    SShape,
    ZShape,
    PiShape,
    Concave,
    Spike,
    Binary,
    Discrete,
    Constant,
    Linear,
    Function,
}

/// How one dialect writes a shape: `WORD p1 p2 …`.
#[derive(Debug, Clone, Copy)]
pub struct Spelling {
    /// The word (fuzzylite's are case-sensitive, jFuzzyLogic's are not).
    pub word: &'static str,
    /// The parameter names in written order, for messages.
    pub params: &'static str,
    /// The written parameters in model order (the identity for most spellings).
    pub to_model: fn([f64; 4]) -> [f64; 4],
    /// The inverse of [`Spelling::to_model`]: model order to written order.
    pub from_model: fn([f64; 4]) -> [f64; 4],
}

/// One membership shape.
#[derive(Debug, Clone, Copy)]
pub struct ShapeRow {
    /// The model variant.
    pub kind: ShapeKind,
    /// The model's parameter names, in [`Membership::params`] order (empty when
    /// the list has any length).
    pub params: &'static [&'static str],
    /// The number of parameters; `None` when the list has any length.
    pub count: Option<usize>,
    /// The IEC / jFuzzyLogic spelling, if any (a point list and a singleton have
    /// a syntax of their own instead).
    pub jfuzzylogic: Option<Spelling>,
    /// The fuzzylite 6 spelling, if any.
    pub fuzzylite: Option<Spelling>,
    /// What the validator knows of the shape.
    pub facts: Facts,
}

/// What the validator knows of a shape, from its numbers in model order
/// ([`Membership::params`]; point lists as `x1 y1 x2 y2 …`).
#[derive(Debug, Clone, Copy)]
pub struct Facts {
    /// Why the numbers (all finite) make no sense, if they do not; the second
    /// argument is the block's number of inputs (a Sugeno `Linear` term needs one
    /// coefficient per input plus a constant).
    pub problem: fn(&[f64], usize) -> Option<String>,
    /// The closed interval outside which μ is 0 (for a point list, the span of
    /// its points); `None` when it reaches infinity.
    pub support: fn(&[f64]) -> Option<(f64, f64)>,
    /// Where μ is largest, for the "peaks outside its RANGE" warning; `None` for
    /// shapes without a natural peak.
    pub core: fn(&[f64]) -> Option<(f64, f64)>,
    /// jFuzzyLogic's estimate of where an unbounded μ is practically non-zero
    /// (a Gaussian: mean ± 4σ); `None` when it has none.
    pub estimate: fn(&[f64]) -> Option<(f64, f64)>,
}

/// A shape with nothing to say: any finite numbers are fine, no support, no
/// core, no estimate.
const UNKNOWN: Facts = Facts {
    problem: |_, _| None,
    support: |_| None,
    core: |_| None,
    estimate: |_| None,
};

impl ShapeRow {
    const fn problem(mut self, f: fn(&[f64], usize) -> Option<String>) -> ShapeRow {
        self.facts.problem = f;
        self
    }
    const fn support(mut self, f: fn(&[f64]) -> Option<(f64, f64)>) -> ShapeRow {
        self.facts.support = f;
        self
    }
    const fn core(mut self, f: fn(&[f64]) -> Option<(f64, f64)>) -> ShapeRow {
        self.facts.core = f;
        self
    }
    const fn estimate(mut self, f: fn(&[f64]) -> Option<(f64, f64)>) -> ShapeRow {
        self.facts.estimate = f;
        self
    }
}

/// A number as a user would write it in a message (`0.5`, `10`, `-inf`, `nan`).
pub fn shown(x: f64) -> String {
    if x.is_nan() {
        "nan".to_string()
    } else if x.is_infinite() {
        if x > 0.0 { "inf" } else { "-inf" }.to_string()
    } else {
        format!("{x}")
    }
}

/// `needs a ≤ b ≤ c, found …` unless `xs` is ascending.
fn ordered(names: &str, xs: &[f64]) -> Option<String> {
    (!xs.windows(2).all(|w| w[0] <= w[1])).then(|| {
        let found: Vec<String> = xs.iter().map(|&x| shown(x)).collect();
        format!("needs {names}, found {}", found.join(", "))
    })
}

/// `… must be positive, found …` unless `x > 0`.
fn positive(what: &str, x: f64) -> Option<String> {
    (x <= 0.0).then(|| format!("{what} must be positive, found {}", shown(x)))
}

/// `a <shape> needs <b> ≠ <a>, found … twice` when `a == b`.
fn distinct(shape: &str, names: &str, a: f64, b: f64) -> Option<String> {
    (a == b).then(|| format!("a {shape} needs {names}, found {} twice", shown(a)))
}

fn at(x: f64) -> Option<(f64, f64)> {
    Some((x, x))
}

fn between(a: f64, b: f64) -> Option<(f64, f64)> {
    Some((a.min(b), a.max(b)))
}

fn around(c: f64, d: f64) -> Option<(f64, f64)> {
    Some((c - d.abs(), c + d.abs()))
}

fn hull(a: Option<(f64, f64)>, b: Option<(f64, f64)>) -> Option<(f64, f64)> {
    let (a, b) = (a?, b?);
    Some((a.0.min(b.0), a.1.max(b.1)))
}

/// The span of a point list's x values.
fn span(p: &[f64]) -> Option<(f64, f64)> {
    let xs = p.chunks_exact(2).map(|q| q[0]);
    let lo = xs.clone().fold(f64::INFINITY, f64::min);
    let hi = xs.fold(f64::NEG_INFINITY, f64::max);
    Some((lo, hi))
}

/// Where a point list is highest.
fn peak(p: &[f64]) -> Option<(f64, f64)> {
    let m = p
        .chunks_exact(2)
        .map(|q| q[1])
        .fold(f64::NEG_INFINITY, f64::max);
    let xs = p.chunks_exact(2).filter(|q| q[1] == m).map(|q| q[0]);
    let lo = xs.clone().fold(f64::INFINITY, f64::min);
    let hi = xs.fold(f64::NEG_INFINITY, f64::max);
    (lo <= hi).then_some((lo, hi))
}

/// A point list's memberships outside [0, 1].
fn memberships(p: &[f64]) -> Option<String> {
    p.chunks_exact(2)
        .find(|q| !(0.0..=1.0).contains(&q[1]))
        .map(|q| {
            format!(
                "membership {} at x = {} is outside [0, 1]",
                shown(q[1]),
                shown(q[0])
            )
        })
}

/// A point list's problem: empty, x decreasing, or memberships outside [0, 1].
fn point_list(p: &[f64]) -> Option<String> {
    if p.is_empty() {
        return Some("the point list is empty".to_string());
    }
    if let Some(w) = p
        .chunks_exact(2)
        .collect::<Vec<_>>()
        .windows(2)
        .find(|w| w[1][0] < w[0][0])
    {
        return Some(format!(
            "points must have increasing x, but {} comes after {}",
            shown(w[1][0]),
            shown(w[0][0])
        ));
    }
    memberships(p)
}

/// `needs start < end, found …`.
fn order_lt(p: &[f64]) -> String {
    format!("needs start < end, found {}, {}", shown(p[0]), shown(p[1]))
}

fn sugeno_linear(c: &[f64], inputs: usize) -> Option<String> {
    (c.len() != inputs + 1).then(|| {
        format!(
            "Linear needs one coefficient per input plus a constant: {} expected, found {}",
            inputs + 1,
            c.len()
        )
    })
}

fn same(p: [f64; 4]) -> [f64; 4] {
    p
}

const fn spelled(word: &'static str, params: &'static str) -> Option<Spelling> {
    Some(Spelling {
        word,
        params,
        to_model: same,
        from_model: same,
    })
}

const fn shape(
    kind: ShapeKind,
    params: &'static [&'static str],
    jfuzzylogic: Option<Spelling>,
    fuzzylite: Option<Spelling>,
) -> ShapeRow {
    ShapeRow {
        kind,
        params,
        count: Some(params.len()),
        jfuzzylogic,
        fuzzylite,
        facts: UNKNOWN,
    }
}

const fn variadic(
    kind: ShapeKind,
    jfuzzylogic: Option<Spelling>,
    fuzzylite: Option<Spelling>,
) -> ShapeRow {
    ShapeRow {
        kind,
        params: &[],
        count: None,
        jfuzzylogic,
        fuzzylite,
        facts: UNKNOWN,
    }
}

use ShapeKind as K;

/// Every shape, in fuzzylite's order.
pub const SHAPES: &[ShapeRow] = &[
    variadic(K::Points, None, None)
        .problem(|p, _| point_list(p))
        .support(span)
        .core(peak),
    shape(K::Singleton, &["x"], None, None)
        .support(|p| at(p[0]))
        .core(|p| at(p[0])),
    variadic(K::Singletons, spelled("SINGLETONS", ""), None)
        .problem(|p, _| memberships(p))
        .support(span)
        .core(peak),
    shape(
        K::Triangle,
        &["a", "b", "c"],
        spelled("TRIAN", "a b c"),
        spelled("Triangle", "a b c"),
    )
    .problem(|p, _| ordered("a ≤ b ≤ c", p))
    .support(|p| Some((p[0], p[2])))
    .core(|p| at(p[1])),
    shape(
        K::Trapezoid,
        &["a", "b", "c", "d"],
        spelled("TRAPE", "a b c d"),
        spelled("Trapezoid", "a b c d"),
    )
    .problem(|p, _| ordered("a ≤ b ≤ c ≤ d", p))
    .support(|p| Some((p[0], p[3])))
    .core(|p| Some((p[1], p[2]))),
    shape(
        K::Rectangle,
        &["start", "end"],
        None,
        spelled("Rectangle", "start end"),
    )
    .problem(|p, _| ordered("start ≤ end", p))
    .support(|p| between(p[0], p[1]))
    .core(|p| between(p[0], p[1])),
    shape(
        K::Gaussian,
        &["mean", "sigma"],
        spelled("GAUSS", "mean sigma"),
        spelled("Gaussian", "mean sigma"),
    )
    .problem(|p, _| positive("the standard deviation", p[1]))
    .core(|p| at(p[0]))
    .estimate(|p| around(p[0], 4.0 * p[1])),
    shape(
        K::GaussianProduct,
        &["mean_a", "sigma_a", "mean_b", "sigma_b"],
        spelled("GAUSS2", "mean1 sigma1 mean2 sigma2"),
        spelled("GaussianProduct", "meanA sigmaA meanB sigmaB"),
    )
    .problem(|p, _| {
        positive("the first standard deviation", p[1])
            .or_else(|| positive("the second standard deviation", p[3]))
    })
    .core(|p| between(p[0], p[2]))
    .estimate(|p| hull(around(p[0], 4.0 * p[1]), around(p[2], 4.0 * p[3]))),
    // jFuzzyLogic MembershipFunctionGenBell(a, b, mean): width a, slope b, centre mean.
    shape(
        K::Bell,
        &["center", "width", "slope"],
        Some(Spelling {
            word: "GBELL",
            params: "width slope center",
            to_model: |[w, s, c, _]| [c, w, s, 0.0],
            from_model: |[c, w, s, _]| [w, s, c, 0.0],
        }),
        spelled("Bell", "center width slope"),
    )
    .problem(|p, _| positive("the width", p[1]).or_else(|| positive("the slope", p[2])))
    .core(|p| at(p[0]))
    .estimate(|p| around(p[0], 999f64.powf(1.0 / (2.0 * p[2])) * p[1])),
    // jFuzzyLogic COSINE net_max offset: (cos(π (x - offset) / net_max) + 1) / 2 on
    // offset ± net_max, i.e. fuzzylite's Cosine with width 2·net_max.
    shape(
        K::Cosine,
        &["center", "width"],
        Some(Spelling {
            word: "COSINE",
            params: "half-width center",
            to_model: |[h, c, _, _]| [c, 2.0 * h, 0.0, 0.0],
            from_model: |[c, w, _, _]| [w / 2.0, c, 0.0, 0.0],
        }),
        spelled("Cosine", "center width"),
    )
    .problem(|p, _| positive("the width", p[1]))
    .support(|p| Some((p[0] - p[1] / 2.0, p[0] + p[1] / 2.0)))
    .core(|p| at(p[0])),
    shape(
        K::Ramp,
        &["start", "end"],
        None,
        spelled("Ramp", "start end"),
    )
    .problem(|p, _| distinct("ramp", "start ≠ end", p[0], p[1]))
    .core(|p| at(p[1])),
    // jFuzzyLogic SIGM gain t0: 1 / (1 + exp(-gain (x - t0))).
    shape(
        K::Sigmoid,
        &["inflection", "slope"],
        Some(Spelling {
            word: "SIGM",
            params: "gain center",
            to_model: |[g, c, _, _]| [c, g, 0.0, 0.0],
            from_model: |[c, g, _, _]| [g, c, 0.0, 0.0],
        }),
        spelled("Sigmoid", "inflection slope"),
    )
    .core(|p| at(p[0]))
    .estimate(|p| around(p[0], 9.0 / p[1])),
    // jFuzzyLogic DSIGM a1 c1 a2 c2: sig(a1, c1) - sig(a2, c2).
    shape(
        K::SigmoidDifference,
        &["left", "rising", "falling", "right"],
        Some(Spelling {
            word: "DSIGM",
            params: "gain1 center1 gain2 center2",
            to_model: |[g1, c1, g2, c2]| [c1, g1, g2, c2],
            from_model: |[c1, g1, g2, c2]| [g1, c1, g2, c2],
        }),
        spelled("SigmoidDifference", "left rising falling right"),
    )
    .estimate(|p| hull(around(p[0], 9.0 / p[1]), around(p[3], 9.0 / p[2]))),
    shape(
        K::SigmoidProduct,
        &["left", "rising", "falling", "right"],
        None,
        spelled("SigmoidProduct", "left rising falling right"),
    ),
    shape(
        K::SShape,
        &["start", "end"],
        None,
        spelled("SShape", "start end"),
    )
    .problem(|p, _| (p[0] >= p[1]).then(|| order_lt(p)))
    .core(|p| at(p[1])),
    shape(
        K::ZShape,
        &["start", "end"],
        None,
        spelled("ZShape", "start end"),
    )
    .problem(|p, _| (p[0] >= p[1]).then(|| order_lt(p)))
    .core(|p| at(p[0])),
    shape(
        K::PiShape,
        &["a", "b", "c", "d"],
        None,
        spelled("PiShape", "bottomLeft topLeft topRight bottomRight"),
    )
    .problem(|p, _| ordered("bottom-left ≤ top-left ≤ top-right ≤ bottom-right", p))
    .support(|p| Some((p[0], p[3])))
    .core(|p| Some((p[1], p[2]))),
    shape(
        K::Concave,
        &["inflection", "end"],
        None,
        spelled("Concave", "inflection end"),
    )
    .problem(|p, _| distinct("concave", "inflection ≠ end", p[1], p[0])),
    shape(
        K::Spike,
        &["center", "width"],
        None,
        spelled("Spike", "center width"),
    )
    .problem(|p, _| positive("the width", p[1]))
    .core(|p| at(p[0])),
    shape(
        K::Binary,
        &["start", "direction"],
        None,
        spelled("Binary", "start direction"),
    )
    .problem(|p, _| distinct("binary", "direction ≠ start", p[0], p[1]))
    .core(|p| at(p[0])),
    shape(K::Constant, &["value"], None, spelled("Constant", "value")),
    variadic(K::Discrete, None, spelled("Discrete", "x1 y1 x2 y2 …"))
        .problem(|p, _| point_list(p))
        .support(span)
        .core(peak),
    variadic(K::Linear, None, spelled("Linear", "c1 c2 … constant")).problem(sugeno_linear),
    variadic(
        K::Function,
        spelled("FUNCTION", ""),
        spelled("Function", ""),
    ),
];

/// The row of `kind`.
pub fn row(kind: ShapeKind) -> &'static ShapeRow {
    SHAPES
        .iter()
        .find(|r| r.kind == kind)
        .expect("every shape has a row")
}

/// A fixed-length shape written `NAME p1 p2 …`: fuzzylite words exactly, then
/// jFuzzyLogic words case-insensitively. Returns the row and the spelling found.
pub fn lookup(name: &str) -> Option<(&'static ShapeRow, &'static Spelling)> {
    let fixed = || SHAPES.iter().filter(|r| r.count.is_some());
    fixed()
        .find_map(|r| Some((r, r.fuzzylite.as_ref().filter(|s| s.word == name)?)))
        .or_else(|| {
            fixed().find_map(|r| {
                Some((
                    r,
                    r.jfuzzylogic
                        .as_ref()
                        .filter(|s| s.word.eq_ignore_ascii_case(name))?,
                ))
            })
        })
}

/// The fuzzylite spelling that matches `name` ignoring case (for the hint that
/// fuzzylite names are case-sensitive).
pub fn fuzzylite_ignoring_case(name: &str) -> Option<&'static Spelling> {
    SHAPES
        .iter()
        .filter(|r| r.count.is_some())
        .filter_map(|r| r.fuzzylite.as_ref())
        .find(|s| s.word.eq_ignore_ascii_case(name))
}

/// The order in which suggestions list the jFuzzyLogic shape words (the fuzzylite
/// words follow in table order).
const JFUZZYLOGIC_ORDER: [ShapeKind; 8] = [
    K::Triangle,
    K::Trapezoid,
    K::Gaussian,
    K::GaussianProduct,
    K::Bell,
    K::Sigmoid,
    K::SigmoidDifference,
    K::Cosine,
];

/// Every shape word, for suggestions: the jFuzzyLogic words (fixed-length shapes
/// in [`JFUZZYLOGIC_ORDER`], then the others), then the fuzzylite words
/// (fixed-length shapes, then the others) in table order.
pub fn all_words() -> Vec<&'static str> {
    let rank = |r: &&ShapeRow| JFUZZYLOGIC_ORDER.iter().position(|k| *k == r.kind);
    let mut fixed_jfl: Vec<&ShapeRow> = SHAPES
        .iter()
        .filter(|r| r.count.is_some() && r.jfuzzylogic.is_some())
        .collect();
    fixed_jfl.sort_by_key(rank);
    let mut v: Vec<&'static str> = fixed_jfl
        .iter()
        .filter_map(|r| r.jfuzzylogic.map(|s| s.word))
        .collect();
    let words = |fixed: bool, dialect: fn(&ShapeRow) -> Option<Spelling>| {
        SHAPES
            .iter()
            .filter(move |r| r.count.is_some() == fixed)
            .filter_map(move |r| dialect(r).map(|s| s.word))
    };
    v.extend(words(false, |r| r.jfuzzylogic));
    v.extend(words(true, |r| r.fuzzylite));
    v.extend(words(false, |r| r.fuzzylite));
    v
}

impl Membership {
    /// The variant, without its parameters.
    pub fn kind(&self) -> ShapeKind {
        use Membership as M;
        match self {
            M::Points(_) => K::Points,
            M::Singleton(_) => K::Singleton,
            M::Singletons(_) => K::Singletons,
            M::Triangle { .. } => K::Triangle,
            M::Trapezoid { .. } => K::Trapezoid,
            M::Rectangle { .. } => K::Rectangle,
            M::Gaussian { .. } => K::Gaussian,
            M::GaussianProduct { .. } => K::GaussianProduct,
            M::Bell { .. } => K::Bell,
            M::Cosine { .. } => K::Cosine,
            M::Ramp { .. } => K::Ramp,
            M::Sigmoid { .. } => K::Sigmoid,
            M::SigmoidDifference { .. } => K::SigmoidDifference,
            M::SigmoidProduct { .. } => K::SigmoidProduct,
            M::SShape { .. } => K::SShape,
            M::ZShape { .. } => K::ZShape,
            M::PiShape { .. } => K::PiShape,
            M::Concave { .. } => K::Concave,
            M::Spike { .. } => K::Spike,
            M::Binary { .. } => K::Binary,
            M::Discrete(_) => K::Discrete,
            M::Constant(_) => K::Constant,
            M::Linear(_) => K::Linear,
            M::Function { .. } => K::Function,
        }
    }

    /// The numbers of the shape in model order (the order of [`ShapeRow::params`]):
    /// point lists flattened to `x1 y1 x2 y2 …`, a `Linear`'s coefficients, none
    /// for a `Function`.
    pub fn params(&self) -> Vec<f64> {
        use Membership as M;
        let pairs = |p: &[(f64, f64)]| p.iter().flat_map(|&(x, y)| [x, y]).collect();
        match *self {
            M::Points(ref p) | M::Singletons(ref p) | M::Discrete(ref p) => pairs(p),
            M::Singleton(x) | M::Constant(x) => vec![x],
            M::Triangle { a, b, c } => vec![a, b, c],
            M::Trapezoid { a, b, c, d } | M::PiShape { a, b, c, d } => vec![a, b, c, d],
            M::Rectangle { start, end }
            | M::Ramp { start, end }
            | M::SShape { start, end }
            | M::ZShape { start, end } => vec![start, end],
            M::Gaussian { mean, sigma } => vec![mean, sigma],
            M::GaussianProduct {
                mean_a,
                sigma_a,
                mean_b,
                sigma_b,
            } => vec![mean_a, sigma_a, mean_b, sigma_b],
            M::Bell {
                center,
                width,
                slope,
            } => vec![center, width, slope],
            M::Cosine { center, width } | M::Spike { center, width } => vec![center, width],
            M::Sigmoid { inflection, slope } => vec![inflection, slope],
            M::SigmoidDifference {
                left,
                rising,
                falling,
                right,
            }
            | M::SigmoidProduct {
                left,
                rising,
                falling,
                right,
            } => vec![left, rising, falling, right],
            M::Concave { inflection, end } => vec![inflection, end],
            M::Binary { start, direction } => vec![start, direction],
            M::Linear(ref c) => c.clone(),
            M::Function { .. } => Vec::new(),
        }
    }

    /// The membership function of `kind` with the numbers `p` in model order (the
    /// inverse of [`Membership::params`]). `None` for a `Function` (it needs its
    /// text), a wrong count, or an odd count for a point list.
    pub fn from_params(kind: ShapeKind, p: &[f64]) -> Option<Membership> {
        use Membership as M;
        let pairs =
            || (p.len() % 2 == 0).then(|| p.chunks_exact(2).map(|c| (c[0], c[1])).collect());
        match kind {
            K::Points => return pairs().map(M::Points),
            K::Singletons => return pairs().map(M::Singletons),
            K::Discrete => return pairs().map(M::Discrete),
            K::Linear => return Some(M::Linear(p.to_vec())),
            K::Function => return None,
            _ => {}
        }
        if Some(p.len()) != row(kind).count {
            return None;
        }
        Some(match kind {
            K::Singleton => M::Singleton(p[0]),
            K::Constant => M::Constant(p[0]),
            K::Triangle => M::Triangle {
                a: p[0],
                b: p[1],
                c: p[2],
            },
            K::Trapezoid => M::Trapezoid {
                a: p[0],
                b: p[1],
                c: p[2],
                d: p[3],
            },
            K::PiShape => M::PiShape {
                a: p[0],
                b: p[1],
                c: p[2],
                d: p[3],
            },
            K::Rectangle => M::Rectangle {
                start: p[0],
                end: p[1],
            },
            K::Ramp => M::Ramp {
                start: p[0],
                end: p[1],
            },
            K::SShape => M::SShape {
                start: p[0],
                end: p[1],
            },
            K::ZShape => M::ZShape {
                start: p[0],
                end: p[1],
            },
            K::Gaussian => M::Gaussian {
                mean: p[0],
                sigma: p[1],
            },
            K::GaussianProduct => M::GaussianProduct {
                mean_a: p[0],
                sigma_a: p[1],
                mean_b: p[2],
                sigma_b: p[3],
            },
            K::Bell => M::Bell {
                center: p[0],
                width: p[1],
                slope: p[2],
            },
            K::Cosine => M::Cosine {
                center: p[0],
                width: p[1],
            },
            K::Spike => M::Spike {
                center: p[0],
                width: p[1],
            },
            K::Sigmoid => M::Sigmoid {
                inflection: p[0],
                slope: p[1],
            },
            K::SigmoidDifference => M::SigmoidDifference {
                left: p[0],
                rising: p[1],
                falling: p[2],
                right: p[3],
            },
            K::SigmoidProduct => M::SigmoidProduct {
                left: p[0],
                rising: p[1],
                falling: p[2],
                right: p[3],
            },
            K::Concave => M::Concave {
                inflection: p[0],
                end: p[1],
            },
            K::Binary => M::Binary {
                start: p[0],
                direction: p[1],
            },
            K::Points | K::Singletons | K::Discrete | K::Linear | K::Function => {
                unreachable!("handled above")
            }
        })
    }

    /// fuzzylite's class name and parameters (in fuzzylite's order) of a
    /// parametric membership function; `None` for the IEC and jFuzzyLogic-only
    /// forms and for a `Function`.
    pub fn fuzzylite_form(&self) -> Option<(&'static str, Vec<f64>)> {
        let kind = self.kind();
        if kind == K::Function {
            return None;
        }
        let word = row(kind).fuzzylite?.word;
        Some((word, self.params()))
    }

    /// The word and written parameters a writer uses: the fuzzylite spelling
    /// ([`Membership::fuzzylite_form`]) when there is one, else the fixed-length
    /// IEC / jFuzzyLogic spelling in its own parameter order; `None` for the
    /// forms with a syntax of their own (point lists, singletons, functions).
    pub fn spelling(&self) -> Option<(&'static str, Vec<f64>)> {
        if let Some(form) = self.fuzzylite_form() {
            return Some(form);
        }
        let r = row(self.kind());
        let (spelling, n) = (r.jfuzzylogic?, r.count?);
        let mut p = [0.0; 4];
        p[..n].copy_from_slice(&self.params());
        Some((spelling.word, (spelling.from_model)(p)[..n].to_vec()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_kind_has_one_row_and_round_trips() {
        for r in SHAPES {
            assert_eq!(SHAPES.iter().filter(|s| s.kind == r.kind).count(), 1);
            let n = r.count.unwrap_or(4);
            let p: Vec<f64> = (1..=n).map(|i| i as f64).collect();
            if let Some(m) = Membership::from_params(r.kind, &p) {
                assert_eq!(m.kind(), r.kind);
                assert_eq!(m.params(), p);
            } else {
                assert_eq!(r.kind, K::Function);
            }
        }
        assert_eq!(SHAPES.len(), 24);
    }

    #[test]
    fn jfuzzylogic_spellings_map_onto_the_model() {
        let (r, s) = lookup("gbell").unwrap();
        let p = (s.to_model)([2.0, 3.0, 5.0, 0.0]);
        assert_eq!(
            Membership::from_params(r.kind, &p[..3]),
            Some(Membership::Bell {
                center: 5.0,
                width: 2.0,
                slope: 3.0
            })
        );
        let (r, s) = lookup("COSINE").unwrap();
        let p = (s.to_model)([2.0, 1.0, 0.0, 0.0]);
        assert_eq!(
            Membership::from_params(r.kind, &p[..2]),
            Some(Membership::Cosine {
                center: 1.0,
                width: 4.0
            })
        );
    }

    #[test]
    fn suggestions_list_every_word_once_in_dialect_order() {
        let words = all_words();
        let fixed_jfl = SHAPES
            .iter()
            .filter(|r| r.count.is_some() && r.jfuzzylogic.is_some());
        assert_eq!(fixed_jfl.count(), JFUZZYLOGIC_ORDER.len());
        assert_eq!(
            words[..10],
            [
                "TRIAN",
                "TRAPE",
                "GAUSS",
                "GAUSS2",
                "GBELL",
                "SIGM",
                "DSIGM",
                "COSINE",
                "SINGLETONS",
                "FUNCTION"
            ]
        );
        assert_eq!(words[10..13], ["Triangle", "Trapezoid", "Rectangle"]);
        assert_eq!(words[words.len() - 3..], ["Discrete", "Linear", "Function"]);
        assert_eq!(words.len(), 31);
    }

    #[test]
    fn every_spelling_maps_back_to_its_written_order() {
        for r in SHAPES {
            let n = r.count.unwrap_or(0).min(4);
            for s in r.jfuzzylogic.iter().chain(&r.fuzzylite) {
                let mut written = [0.0; 4];
                for (i, w) in written.iter_mut().enumerate().take(n) {
                    *w = 2.0 + i as f64;
                }
                assert_eq!((s.from_model)((s.to_model)(written)), written, "{}", s.word);
            }
        }
    }

    #[test]
    fn cosine_is_case_sensitive_for_fuzzylite_only() {
        assert_eq!(lookup("Cosine").unwrap().1.word, "Cosine");
        assert_eq!(lookup("cosine").unwrap().1.word, "COSINE");
        assert_eq!(lookup("COSINE").unwrap().1.word, "COSINE");
        assert!(lookup("triangle").is_none());
        assert!(lookup("trian").is_some());
        assert_eq!(
            fuzzylite_ignoring_case("triangle").unwrap().word,
            "Triangle"
        );
    }
}

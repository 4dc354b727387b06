//! The words FCL dialects use for shapes, norms, methods, hedges and types, and
//! "did you mean" suggestions for the words that are not among them.

use crate::model::{Activation, DefuzzMethod, Hedge, Membership, SNorm, TNorm};

/// A named membership function with its parameter count and constructor.
pub(crate) struct Shape {
    /// The name as the dialect spells it.
    pub name: &'static str,
    /// fuzzylite names are case-sensitive; jFuzzyLogic names are not.
    pub fuzzylite: bool,
    /// Parameter names, for messages.
    pub params: &'static str,
    /// Number of shape parameters (fuzzylite accepts one more: the height).
    pub arity: usize,
    /// Builds the membership function from exactly `arity` numbers.
    pub build: fn(&[f64]) -> Membership,
}

/// Every shape written as `NAME p1 p2 …`, jFuzzyLogic first.
pub(crate) const SHAPES: &[Shape] = &[
    Shape {
        name: "TRIAN",
        fuzzylite: false,
        params: "a b c",
        arity: 3,
        build: |p| Membership::Triangle {
            a: p[0],
            b: p[1],
            c: p[2],
        },
    },
    Shape {
        name: "TRAPE",
        fuzzylite: false,
        params: "a b c d",
        arity: 4,
        build: |p| Membership::Trapezoid {
            a: p[0],
            b: p[1],
            c: p[2],
            d: p[3],
        },
    },
    Shape {
        name: "GAUSS",
        fuzzylite: false,
        params: "mean sigma",
        arity: 2,
        build: |p| Membership::Gaussian {
            mean: p[0],
            sigma: p[1],
        },
    },
    Shape {
        name: "GAUSS2",
        fuzzylite: false,
        params: "mean1 sigma1 mean2 sigma2",
        arity: 4,
        build: |p| Membership::GaussianProduct {
            mean_a: p[0],
            sigma_a: p[1],
            mean_b: p[2],
            sigma_b: p[3],
        },
    },
    // jFuzzyLogic MembershipFunctionGenBell(a, b, mean): width a, slope b, centre mean.
    Shape {
        name: "GBELL",
        fuzzylite: false,
        params: "width slope center",
        arity: 3,
        build: |p| Membership::Bell {
            center: p[2],
            width: p[0],
            slope: p[1],
        },
    },
    // jFuzzyLogic SIGM gain t0: 1 / (1 + exp(-gain (x - t0))).
    Shape {
        name: "SIGM",
        fuzzylite: false,
        params: "gain center",
        arity: 2,
        build: |p| Membership::Sigmoid {
            inflection: p[1],
            slope: p[0],
        },
    },
    // jFuzzyLogic DSIGM a1 c1 a2 c2: sig(a1, c1) - sig(a2, c2).
    Shape {
        name: "DSIGM",
        fuzzylite: false,
        params: "gain1 center1 gain2 center2",
        arity: 4,
        build: |p| Membership::SigmoidDifference {
            left: p[1],
            rising: p[0],
            falling: p[2],
            right: p[3],
        },
    },
    // jFuzzyLogic COSINE net_max offset: (cos(π (x - offset) / net_max) + 1) / 2 on
    // offset ± net_max, i.e. fuzzylite's Cosine with width 2·net_max.
    Shape {
        name: "COSINE",
        fuzzylite: false,
        params: "half-width center",
        arity: 2,
        build: |p| Membership::Cosine {
            center: p[1],
            width: 2.0 * p[0],
        },
    },
    Shape {
        name: "Triangle",
        fuzzylite: true,
        params: "a b c",
        arity: 3,
        build: |p| Membership::Triangle {
            a: p[0],
            b: p[1],
            c: p[2],
        },
    },
    Shape {
        name: "Trapezoid",
        fuzzylite: true,
        params: "a b c d",
        arity: 4,
        build: |p| Membership::Trapezoid {
            a: p[0],
            b: p[1],
            c: p[2],
            d: p[3],
        },
    },
    Shape {
        name: "Rectangle",
        fuzzylite: true,
        params: "start end",
        arity: 2,
        build: |p| Membership::Rectangle {
            start: p[0],
            end: p[1],
        },
    },
    Shape {
        name: "Gaussian",
        fuzzylite: true,
        params: "mean sigma",
        arity: 2,
        build: |p| Membership::Gaussian {
            mean: p[0],
            sigma: p[1],
        },
    },
    Shape {
        name: "GaussianProduct",
        fuzzylite: true,
        params: "meanA sigmaA meanB sigmaB",
        arity: 4,
        build: |p| Membership::GaussianProduct {
            mean_a: p[0],
            sigma_a: p[1],
            mean_b: p[2],
            sigma_b: p[3],
        },
    },
    Shape {
        name: "Bell",
        fuzzylite: true,
        params: "center width slope",
        arity: 3,
        build: |p| Membership::Bell {
            center: p[0],
            width: p[1],
            slope: p[2],
        },
    },
    Shape {
        name: "Cosine",
        fuzzylite: true,
        params: "center width",
        arity: 2,
        build: |p| Membership::Cosine {
            center: p[0],
            width: p[1],
        },
    },
    Shape {
        name: "Ramp",
        fuzzylite: true,
        params: "start end",
        arity: 2,
        build: |p| Membership::Ramp {
            start: p[0],
            end: p[1],
        },
    },
    Shape {
        name: "Sigmoid",
        fuzzylite: true,
        params: "inflection slope",
        arity: 2,
        build: |p| Membership::Sigmoid {
            inflection: p[0],
            slope: p[1],
        },
    },
    Shape {
        name: "SigmoidDifference",
        fuzzylite: true,
        params: "left rising falling right",
        arity: 4,
        build: |p| Membership::SigmoidDifference {
            left: p[0],
            rising: p[1],
            falling: p[2],
            right: p[3],
        },
    },
    Shape {
        name: "SigmoidProduct",
        fuzzylite: true,
        params: "left rising falling right",
        arity: 4,
        build: |p| Membership::SigmoidProduct {
            left: p[0],
            rising: p[1],
            falling: p[2],
            right: p[3],
        },
    },
    Shape {
        name: "SShape",
        fuzzylite: true,
        params: "start end",
        arity: 2,
        build: |p| Membership::SShape {
            start: p[0],
            end: p[1],
        },
    },
    Shape {
        name: "ZShape",
        fuzzylite: true,
        params: "start end",
        arity: 2,
        build: |p| Membership::ZShape {
            start: p[0],
            end: p[1],
        },
    },
    Shape {
        name: "PiShape",
        fuzzylite: true,
        params: "bottomLeft topLeft topRight bottomRight",
        arity: 4,
        build: |p| Membership::PiShape {
            a: p[0],
            b: p[1],
            c: p[2],
            d: p[3],
        },
    },
    Shape {
        name: "Concave",
        fuzzylite: true,
        params: "inflection end",
        arity: 2,
        build: |p| Membership::Concave {
            inflection: p[0],
            end: p[1],
        },
    },
    Shape {
        name: "Spike",
        fuzzylite: true,
        params: "center width",
        arity: 2,
        build: |p| Membership::Spike {
            center: p[0],
            width: p[1],
        },
    },
    Shape {
        name: "Binary",
        fuzzylite: true,
        params: "start direction",
        arity: 2,
        build: |p| Membership::Binary {
            start: p[0],
            direction: p[1],
        },
    },
    Shape {
        name: "Constant",
        fuzzylite: true,
        params: "value",
        arity: 1,
        build: |p| Membership::Constant(p[0]),
    },
];

/// Shapes whose parameter list has a variable length (handled by the lowering).
pub(crate) const VARIADIC_SHAPES: &[&str] = &["Discrete", "Linear"];

/// Looks a shape name up: jFuzzyLogic names case-insensitively, fuzzylite names exactly.
pub(crate) fn shape(name: &str) -> Option<&'static Shape> {
    SHAPES
        .iter()
        .find(|s| s.fuzzylite && s.name == name)
        .or_else(|| {
            SHAPES
                .iter()
                .find(|s| !s.fuzzylite && s.name.eq_ignore_ascii_case(name))
        })
}

/// Every shape name, for suggestions (`SINGLETONS` and `FUNCTION`/`Function` included).
pub(crate) fn all_shape_names() -> Vec<&'static str> {
    let mut v: Vec<&'static str> = SHAPES.iter().map(|s| s.name).collect();
    v.insert(8, "SINGLETONS");
    v.insert(9, "FUNCTION");
    v.extend_from_slice(VARIADIC_SHAPES);
    v.push("Function");
    v
}

/// `AND : …` names (IEC, jFuzzyLogic and fuzzylite spellings).
pub(crate) const TNORMS: &[(&str, TNorm)] = &[
    ("MIN", TNorm::Min),
    ("PROD", TNorm::Prod),
    ("BDIF", TNorm::BoundedDifference),
    ("DPROD", TNorm::DrasticProduct),
    ("DMIN", TNorm::DrasticProduct),
    ("EPROD", TNorm::EinsteinProduct),
    ("HPROD", TNorm::HamacherProduct),
    ("HAMACHER", TNorm::HamacherProduct),
    ("NMIN", TNorm::NilpotentMinimum),
    ("NIPMIN", TNorm::NilpotentMinimum),
];

/// `OR : …` and `ACCU : …` names.
pub(crate) const SNORMS: &[(&str, SNorm)] = &[
    ("MAX", SNorm::Max),
    ("ASUM", SNorm::ProbabilisticSum),
    ("PROBOR", SNorm::ProbabilisticSum),
    ("BSUM", SNorm::BoundedSum),
    ("NSUM", SNorm::NormalizedSum),
    ("SUM", SNorm::UnboundedSum),
    ("DSUM", SNorm::DrasticSum),
    ("DMAX", SNorm::DrasticSum),
    ("ESUM", SNorm::EinsteinSum),
    ("EINSTEIN", SNorm::EinsteinSum),
    ("HSUM", SNorm::HamacherSum),
    ("NMAX", SNorm::NilpotentMaximum),
    ("NIPMAX", SNorm::NilpotentMaximum),
];

/// `ACT : …` names.
pub(crate) const ACTIVATIONS: &[(&str, Activation)] = &[
    ("MIN", Activation::Min),
    ("PROD", Activation::Prod),
    ("BDIF", Activation::BoundedDifference),
    ("DPROD", Activation::DrasticProduct),
    ("EPROD", Activation::EinsteinProduct),
    ("HPROD", Activation::HamacherProduct),
    ("NMIN", Activation::NilpotentMinimum),
];

/// `METHOD : …` names. fuzzylite writes COGS for WeightedAverage and COGSS for
/// WeightedSum; jFuzzyLogic's COGF (centre of gravity of functions) is a weighted average.
pub(crate) const METHODS: &[(&str, DefuzzMethod)] = &[
    ("COG", DefuzzMethod::Cog),
    ("COGS", DefuzzMethod::Cogs),
    ("COA", DefuzzMethod::Coa),
    ("LM", DefuzzMethod::Lm),
    ("RM", DefuzzMethod::Rm),
    ("MM", DefuzzMethod::Mm),
    ("COGF", DefuzzMethod::WeightedAverage),
    ("COGSS", DefuzzMethod::WeightedSum),
];

/// Hedge names (fuzzylite; `not` also in IEC).
pub(crate) const HEDGES: &[(&str, Hedge)] = &[
    ("not", Hedge::Not),
    ("very", Hedge::Very),
    ("somewhat", Hedge::Somewhat),
    ("extremely", Hedge::Extremely),
    ("seldom", Hedge::Seldom),
    ("any", Hedge::Any),
];

/// IEC 61131-3 elementary types accepted in declarations.
pub(crate) const TYPES: &[&str] = &[
    "REAL", "LREAL", "SINT", "INT", "DINT", "LINT", "USINT", "UINT", "UDINT", "ULINT", "BOOL",
    "BYTE", "WORD", "DWORD", "LWORD",
];

/// Functions usable in FUNCTION expressions (jFuzzyLogic and fuzzylite), with arity.
pub(crate) const FUNCTIONS: &[(&str, usize)] = &[
    ("abs", 1),
    ("fabs", 1),
    ("exp", 1),
    ("ln", 1),
    ("log", 1),
    ("log10", 1),
    ("log1p", 1),
    ("sin", 1),
    ("cos", 1),
    ("tan", 1),
    ("asin", 1),
    ("acos", 1),
    ("atan", 1),
    ("sinh", 1),
    ("cosh", 1),
    ("tanh", 1),
    ("asinh", 1),
    ("acosh", 1),
    ("atanh", 1),
    ("sqrt", 1),
    ("ceil", 1),
    ("floor", 1),
    ("round", 1),
    ("pow", 2),
    ("atan2", 2),
    ("fmod", 2),
    ("min", 2),
    ("max", 2),
    ("gt", 2),
    ("ge", 2),
    ("eq", 2),
    ("neq", 2),
    ("le", 2),
    ("lt", 2),
];

/// Case-insensitive lookup in a `(name, value)` table.
pub(crate) fn lookup<T: Copy>(table: &[(&str, T)], name: &str) -> Option<T> {
    table
        .iter()
        .find(|(n, _)| n.eq_ignore_ascii_case(name))
        .map(|&(_, v)| v)
}

/// Up to two candidates close to `word` (case-insensitive Jaro-Winkler ≥ 0.8),
/// kept in `candidates` order, e.g. `TRIANGLE` → `TRIAN`, `Triangle`.
pub(crate) fn suggest<'a>(word: &str, candidates: &[&'a str]) -> Vec<&'a str> {
    let w = word.to_ascii_lowercase();
    let mut scored: Vec<(f64, usize, &str)> = candidates
        .iter()
        .enumerate()
        .filter(|(_, c)| **c != word)
        .map(|(i, c)| (strsim::jaro_winkler(&w, &c.to_ascii_lowercase()), i, *c))
        .filter(|(s, _, _)| *s >= 0.8)
        .collect();
    scored.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
    scored.truncate(2);
    scored.sort_by_key(|&(_, i, _)| i);
    scored.into_iter().map(|(_, _, c)| c).collect()
}

/// The closest candidate to `word` (case-insensitive Jaro-Winkler ≥ 0.8).
pub(crate) fn best<'a>(word: &str, candidates: &[&'a str]) -> Option<&'a str> {
    let w = word.to_ascii_lowercase();
    candidates
        .iter()
        .map(|c| (strsim::jaro_winkler(&w, &c.to_ascii_lowercase()), *c))
        .filter(|(s, _)| *s >= 0.8)
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, c)| c)
}

/// `; did you mean `A` or `B`?` (empty when there is nothing close).
pub(crate) fn did_you_mean(word: &str, candidates: &[&str]) -> String {
    let s = suggest(word, candidates);
    match s.as_slice() {
        [] => String::new(),
        [a] => format!("; did you mean `{a}`?"),
        [a, b, ..] => format!("; did you mean `{a}` or `{b}`?"),
    }
}

/// The names of a `(name, value)` table, for suggestions and messages.
pub(crate) fn names<T>(table: &[(&'static str, T)]) -> Vec<&'static str> {
    table.iter().map(|(n, _)| *n).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn triangle_suggests_both_dialects() {
        assert_eq!(
            did_you_mean("TRIANGLE", &all_shape_names()),
            "; did you mean `TRIAN` or `Triangle`?"
        );
    }

    #[test]
    fn cosine_is_case_sensitive_for_fuzzylite_only() {
        assert!(shape("Cosine").unwrap().fuzzylite);
        assert!(!shape("cosine").unwrap().fuzzylite);
        assert!(!shape("COSINE").unwrap().fuzzylite);
        assert!(shape("triangle").is_none());
        assert!(shape("trian").is_some());
    }
}

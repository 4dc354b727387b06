//! The typed model of an FCL file.
//!
//! Parsing lowers the pest syntax tree into these types; validation checks them;
//! the formatter prints them; the engine compiles them. Every named item keeps the
//! [`Span`] it came from so that a late semantic error can still point at a column.
//!
//! Spans never take part in equality: two models that say the same thing are equal
//! even when they were written with different layout (this is what the `fmt`
//! round-trip tests rely on).

use serde::{Deserialize, Serialize};

pub use crate::span::Span;

/// A parsed FCL file: one or more function blocks plus the comments found in it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct FclFile {
    /// The function blocks, in file order.
    pub blocks: Vec<FunctionBlock>,
    /// Every comment with its span, in file order (the formatter re-attaches them).
    pub comments: Vec<Comment>,
}

/// A source comment, kept so that formatting does not lose it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Comment {
    /// The comment text including its delimiters, e.g. `(* hi *)` or `// hi`.
    pub text: String,
    /// Where it was.
    pub span: Span,
}

/// One `FUNCTION_BLOCK … END_FUNCTION_BLOCK`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct FunctionBlock {
    /// Block name (may be empty: jFuzzyLogic allows an anonymous block).
    pub name: String,
    /// Span of the whole block.
    pub span: Span,
    /// All variables (`VAR_INPUT`, `VAR_OUTPUT`, `VAR`) in declaration order.
    pub variables: Vec<Variable>,
    /// Rule blocks in file order; the engine evaluates them in this order.
    pub rule_blocks: Vec<RuleBlock>,
    /// `OPTION`/`OPTIONS` blocks, kept verbatim.
    pub options: Vec<OptionBlock>,
}

impl FunctionBlock {
    /// The variable named `name` (case-sensitive, as FCL identifiers are).
    pub fn variable(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// Input variables in declaration order.
    pub fn inputs(&self) -> impl Iterator<Item = &Variable> {
        self.variables.iter().filter(|v| v.kind == VarKind::Input)
    }

    /// Output variables in declaration order.
    pub fn outputs(&self) -> impl Iterator<Item = &Variable> {
        self.variables.iter().filter(|v| v.kind == VarKind::Output)
    }
}

/// Which declaration section a variable came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum VarKind {
    /// `VAR_INPUT`.
    Input,
    /// `VAR_OUTPUT`.
    Output,
    /// `VAR` (a local, usable as an intermediate in chained rule blocks).
    Local,
}

/// A linguistic variable: its declaration plus its `FUZZIFY`/`DEFUZZIFY` block.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Variable {
    /// Identifier.
    pub name: String,
    /// Span of the name in the declaration.
    pub span: Span,
    /// Section it was declared in.
    pub kind: VarKind,
    /// The IEC 61131 type as written (`REAL`, `INT`, …), upper-cased.
    pub ty: String,
    /// `RANGE := (lo .. hi)`, from the declaration or the (DE)FUZZIFY block.
    pub range: Option<(f64, f64)>,
    /// Span of the `RANGE` statement, if any (for diagnostics).
    #[serde(default)]
    pub range_span: Option<Span>,
    /// Terms in declaration order.
    pub terms: Vec<Term>,
    /// fuzzylite `ENABLED : FALSE` disables a variable; default `true`.
    pub enabled: bool,
    /// fuzzylite `LOCK : RANGE` (clamp defuzzified value to RANGE).
    pub lock_range: bool,
    /// fuzzylite `LOCK : PREVIOUS` (same as `DEFAULT := … | NC`).
    pub lock_previous: bool,
    /// Defuzzification settings; `Some` for variables that had a `DEFUZZIFY` block.
    pub defuzzify: Option<Defuzzify>,
    /// Span of the `FUZZIFY`/`DEFUZZIFY` block, if any.
    pub block_span: Option<Span>,
}

impl Variable {
    /// The term named `name`.
    pub fn term(&self, name: &str) -> Option<&Term> {
        self.terms.iter().find(|t| t.name == name)
    }
}

/// The settings of a `DEFUZZIFY` block.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Defuzzify {
    /// `METHOD : …`; `None` when the file gives no method (engines then default to COG).
    pub method: Option<DefuzzMethod>,
    /// `DEFAULT := …`.
    pub default: DefaultValue,
    /// `ACCU : …` when written inside DEFUZZIFY (fuzzylite and the IEC example).
    pub accu: Option<SNorm>,
}

/// `DEFAULT := value`, `DEFAULT := NC` or `DEFAULT := value | NC`.
///
/// Equality treats two NaN values as equal: `DEFAULT := nan` says the same thing
/// every time it is written.
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
pub struct DefaultValue {
    /// The value used when no rule fires (NaN when none was given or `nan` was written).
    /// In JSON a number, or the string `"nan"`, `"inf"` or `"-inf"`.
    #[serde(with = "non_finite")]
    pub value: f64,
    /// `NC`: keep the previous value when no rule fires.
    pub keep_previous: bool,
    /// Whether a `DEFAULT` line was present at all.
    pub explicit: bool,
}

/// An `f64` in JSON that keeps NaN and the infinities, which JSON numbers cannot
/// hold (serde_json would write `null` for all three): a finite value is a number,
/// the others are the strings `"nan"`, `"inf"` and `"-inf"`. Reading also takes
/// `null` as NaN.
mod non_finite {
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(v: &f64, s: S) -> Result<S::Ok, S::Error> {
        if v.is_nan() {
            s.serialize_str("nan")
        } else if v.is_infinite() {
            s.serialize_str(if *v > 0.0 { "inf" } else { "-inf" })
        } else {
            s.serialize_f64(*v)
        }
    }

    #[derive(Deserialize)]
    #[serde(untagged)]
    enum Repr {
        Number(f64),
        Text(String),
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
        match Option::<Repr>::deserialize(d)? {
            None => Ok(f64::NAN),
            Some(Repr::Number(v)) => Ok(v),
            Some(Repr::Text(t)) => match t.as_str() {
                "nan" => Ok(f64::NAN),
                "inf" => Ok(f64::INFINITY),
                "-inf" => Ok(f64::NEG_INFINITY),
                _ => Err(serde::de::Error::custom(format!(
                    "expected a number, \"nan\", \"inf\" or \"-inf\", found \"{t}\""
                ))),
            },
        }
    }
}

impl PartialEq for DefaultValue {
    fn eq(&self, other: &Self) -> bool {
        let same_value = self.value == other.value || (self.value.is_nan() && other.value.is_nan());
        same_value && self.keep_previous == other.keep_previous && self.explicit == other.explicit
    }
}

impl Default for DefaultValue {
    fn default() -> Self {
        DefaultValue {
            value: f64::NAN,
            keep_previous: false,
            explicit: false,
        }
    }
}

/// `METHOD : …`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum DefuzzMethod {
    /// Centre of gravity (fuzzylite `Centroid`).
    Cog,
    /// Centre of area / bisector (fuzzylite `Bisector`).
    Coa,
    /// Left-most maximum (fuzzylite `SmallestOfMaximum`).
    Lm,
    /// Right-most maximum (fuzzylite `LargestOfMaximum`).
    Rm,
    /// Mean of maximum (fuzzylite `MeanOfMaximum`).
    Mm,
    /// Centre of gravity for singletons: weighted average of singleton positions.
    Cogs,
    /// Sugeno / Tsukamoto weighted average (fuzzylite `WeightedAverage`).
    WeightedAverage,
    /// Sugeno / Tsukamoto weighted sum (fuzzylite `WeightedSum`).
    WeightedSum,
}

/// A T-norm, used for `AND` and for activation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum TNorm {
    /// `MIN`.
    Min,
    /// `PROD` (algebraic product).
    Prod,
    /// `BDIF`: bounded difference max(0, a + b − 1).
    BoundedDifference,
    /// fuzzylite `DPROD`: drastic product.
    DrasticProduct,
    /// fuzzylite `EPROD`: Einstein product.
    EinsteinProduct,
    /// fuzzylite `HPROD`: Hamacher product.
    HamacherProduct,
    /// fuzzylite `NMIN`: nilpotent minimum.
    NilpotentMinimum,
}

/// An S-norm (T-conorm), used for `OR` and for accumulation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum SNorm {
    /// `MAX`.
    Max,
    /// `ASUM` / `PROBOR`: a + b − ab.
    ProbabilisticSum,
    /// `BSUM`: min(1, a + b).
    BoundedSum,
    /// fuzzylite `DSUM`: drastic sum.
    DrasticSum,
    /// fuzzylite `ESUM`: Einstein sum.
    EinsteinSum,
    /// fuzzylite `HSUM`: Hamacher sum.
    HamacherSum,
    /// fuzzylite `NMAX`: nilpotent maximum.
    NilpotentMaximum,
    /// `NSUM`: normalized sum (fuzzylite: (a + b) / max(1, a + b)).
    NormalizedSum,
    /// jFuzzyLogic `SUM`: unbounded a + b.
    UnboundedSum,
}

/// `ACT : …`: how a rule's degree shapes its conclusion term.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Activation {
    /// Clip (Mamdani).
    Min,
    /// Scale (Larsen).
    Prod,
    /// fuzzylite `ACT : BDIF`: bounded difference.
    BoundedDifference,
    /// fuzzylite `ACT : DPROD`: drastic product.
    DrasticProduct,
    /// fuzzylite `ACT : EPROD`: Einstein product.
    EinsteinProduct,
    /// fuzzylite `ACT : HPROD`: Hamacher product.
    HamacherProduct,
    /// fuzzylite `ACT : NMIN`: nilpotent minimum.
    NilpotentMinimum,
}

/// A linguistic term: a name and its membership function.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Term {
    /// Identifier.
    pub name: String,
    /// Span of the whole `TERM … ;`.
    pub span: Span,
    /// Shape.
    pub mf: Membership,
    /// fuzzylite's optional trailing height (scales the membership); 1.0 otherwise.
    pub height: f64,
}

/// A membership function. Parameter names follow fuzzylite 6; jFuzzyLogic shapes
/// map onto these (e.g. `GBELL a b c` is `Bell { center: c, width: a, slope: b }`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Membership {
    /// IEC point list `(x, μ) …`: linear in between, flat beyond the ends.
    Points(Vec<(f64, f64)>),
    /// IEC singleton `TERM t := 3.0;` (μ = 1 at that x).
    Singleton(f64),
    /// jFuzzyLogic `SINGLETONS (x, μ) …`: several weighted singletons.
    Singletons(Vec<(f64, f64)>),
    /// Triangle `a ≤ b ≤ c`.
    Triangle {
        /// Left foot (μ = 0).
        a: f64,
        /// Peak (μ = 1).
        b: f64,
        /// Right foot (μ = 0).
        c: f64,
    },
    /// Trapezoid `a ≤ b ≤ c ≤ d`.
    Trapezoid {
        /// Left foot (μ = 0).
        a: f64,
        /// Start of the plateau (μ = 1).
        b: f64,
        /// End of the plateau (μ = 1).
        c: f64,
        /// Right foot (μ = 0).
        d: f64,
    },
    /// 1 on `[start, end]`, 0 elsewhere.
    Rectangle {
        /// Left edge of the interval where μ = 1.
        start: f64,
        /// Right edge of the interval where μ = 1.
        end: f64,
    },
    /// exp(−(x − mean)² / (2σ²)).
    Gaussian {
        /// Centre, where μ = 1.
        mean: f64,
        /// Standard deviation σ (the width).
        sigma: f64,
    },
    /// Left half of one Gaussian, 1 in between, right half of another.
    GaussianProduct {
        /// Centre of the left Gaussian; μ = 1 from here up to `mean_b`.
        mean_a: f64,
        /// σ of the left Gaussian (used below `mean_a`).
        sigma_a: f64,
        /// Centre of the right Gaussian, end of the μ = 1 span.
        mean_b: f64,
        /// σ of the right Gaussian (used above `mean_b`).
        sigma_b: f64,
    },
    /// Generalized bell 1 / (1 + |(x − c)/w|^(2s)).
    Bell {
        /// Centre `c`, where μ = 1.
        center: f64,
        /// Half-width `w`: μ = ½ at `c ± w`.
        width: f64,
        /// Exponent `s`: larger is steeper sides.
        slope: f64,
    },
    /// Raised cosine of the given width around `center`.
    Cosine {
        /// Centre, where μ = 1.
        center: f64,
        /// Full support width: μ = 0 outside `center ± width/2`.
        width: f64,
    },
    /// Linear ramp from 0 at `start` to 1 at `end` (either direction).
    Ramp {
        /// Where μ = 0 (and stays 0 on this side).
        start: f64,
        /// Where μ reaches 1 (and stays 1 beyond).
        end: f64,
    },
    /// 1 / (1 + exp(−slope (x − inflection))).
    Sigmoid {
        /// Point where μ = ½.
        inflection: f64,
        /// Steepness; negative makes a falling sigmoid.
        slope: f64,
    },
    /// |sig(left, rising) − sig(right, falling)|.
    SigmoidDifference {
        /// Inflection point of the first sigmoid.
        left: f64,
        /// Slope of the first sigmoid.
        rising: f64,
        /// Slope of the second sigmoid.
        falling: f64,
        /// Inflection point of the second sigmoid.
        right: f64,
    },
    /// sig(left, rising) · sig(right, falling).
    SigmoidProduct {
        /// Inflection point of the first sigmoid.
        left: f64,
        /// Slope of the first sigmoid.
        rising: f64,
        /// Slope of the second sigmoid.
        falling: f64,
        /// Inflection point of the second sigmoid.
        right: f64,
    },
    /// Spline S-curve from 0 at `start` to 1 at `end`.
    SShape {
        /// Where the curve leaves 0.
        start: f64,
        /// Where the curve reaches 1.
        end: f64,
    },
    /// Spline Z-curve from 1 at `start` to 0 at `end`.
    ZShape {
        /// Where the curve leaves 1.
        start: f64,
        /// Where the curve reaches 0.
        end: f64,
    },
    /// S-shape rising on `[a, b]`, Z-shape falling on `[c, d]`.
    PiShape {
        /// Start of the rise (μ = 0).
        a: f64,
        /// End of the rise (μ = 1).
        b: f64,
        /// Start of the fall (μ = 1).
        c: f64,
        /// End of the fall (μ = 0).
        d: f64,
    },
    /// fuzzylite Concave.
    Concave {
        /// Point where μ = ½.
        inflection: f64,
        /// Point where μ reaches 1 (and stays 1 beyond).
        end: f64,
    },
    /// fuzzylite Spike: exp(−|10 (x − center) / width|).
    Spike {
        /// Peak, where μ = 1.
        center: f64,
        /// Width; μ decays by e⁻¹⁰ over `width` from the peak.
        width: f64,
    },
    /// fuzzylite Binary: 1 on the side of `start` given by the sign of `direction`.
    Binary {
        /// Threshold where μ switches between 0 and 1.
        start: f64,
        /// Any value above `start` means μ = 1 for x ≥ start; below means x ≤ start.
        direction: f64,
    },
    /// fuzzylite Discrete `x1 y1 x2 y2 …` (linear interpolation, flat beyond the ends).
    Discrete(Vec<(f64, f64)>),
    /// Sugeno constant output.
    Constant(f64),
    /// Sugeno linear output: one coefficient per input, then the constant.
    Linear(Vec<f64>),
    /// An arithmetic expression over input variables (jFuzzyLogic `FUNCTION`,
    /// fuzzylite `Function`). `text` is the expression as written.
    Function {
        /// The expression's source text, as written.
        text: String,
        /// The parsed expression.
        expr: FnExpr,
    },
}

/// An arithmetic expression in a `FUNCTION` term.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum FnExpr {
    /// A literal.
    Number(f64),
    /// A variable reference (an input, or an output's previous value).
    Var(String),
    /// Unary minus.
    Neg(Box<FnExpr>),
    /// A binary operation.
    Binary(BinOp, Box<FnExpr>, Box<FnExpr>),
    /// A function call such as `sin(x)` or `max(a, b)`.
    Call(String, Vec<FnExpr>),
}

/// Binary arithmetic operators in [`FnExpr`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum BinOp {
    /// `+`
    Add,
    /// `-`
    Sub,
    /// `*`
    Mul,
    /// `/`
    Div,
    /// `^`
    Pow,
    /// `%`
    Rem,
}

/// fuzzylite hedges, applied to a term's membership degree.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Hedge {
    /// `not`: 1 − μ.
    Not,
    /// `very`: μ².
    Very,
    /// `somewhat`: √μ.
    Somewhat,
    /// `extremely`: fuzzylite's contrast intensification.
    Extremely,
    /// `seldom`: fuzzylite's inverse of `extremely`.
    Seldom,
    /// `any`: always 1.
    Any,
}

/// `RULEBLOCK name … END_RULEBLOCK`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RuleBlock {
    /// Block name (may be empty).
    pub name: String,
    /// Span of the whole block.
    pub span: Span,
    /// `AND : …`.
    pub and: Option<TNorm>,
    /// `OR : …`.
    pub or: Option<SNorm>,
    /// `ACT : …`.
    pub act: Option<Activation>,
    /// `ACCU : …` when written in the rule block (jFuzzyLogic, IEC grammar).
    pub accu: Option<SNorm>,
    /// fuzzylite `ENABLED : FALSE`; default `true`.
    pub enabled: bool,
    /// Rules in file order.
    pub rules: Vec<Rule>,
}

/// `RULE n : IF … THEN … [WITH w];`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Rule {
    /// The rule's label as written (`1`, `first`, …); `None` for fuzzylite's unlabelled rules.
    pub label: Option<String>,
    /// Span of the whole rule.
    pub span: Span,
    /// The `IF` part.
    pub antecedent: Antecedent,
    /// The `THEN` part, in order.
    pub conclusions: Vec<Conclusion>,
    /// A `WITH` weight for the whole rule (at its end); `None` means 1.
    pub weight: Option<f64>,
}

/// A rule antecedent. Precedence: parentheses, then `NOT`, then `AND`, then `OR`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Antecedent {
    /// `var IS [NOT] [hedges] term`.
    Is(Proposition),
    /// `NOT ( … )`.
    Not(Box<Antecedent>),
    /// `a AND b`.
    And(Box<Antecedent>, Box<Antecedent>),
    /// `a OR b`.
    Or(Box<Antecedent>, Box<Antecedent>),
}

/// `var IS [NOT] [hedges…] term` in an antecedent.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Proposition {
    /// The variable name.
    pub var: String,
    /// Span of the variable name.
    pub var_span: Span,
    /// `IS NOT` (IEC/jFuzzyLogic): 1 − μ.
    pub negated: bool,
    /// fuzzylite hedges in written order (applied right to left, innermost last).
    /// `negated` applies after all of them: `x IS NOT very t` is 1 − μ².
    pub hedges: Vec<Hedge>,
    /// The term name; empty when the last hedge is `any` (`x is any`).
    pub term: String,
    /// Span of the term name.
    pub term_span: Span,
}

/// One conclusion `var IS term [WITH w]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Conclusion {
    /// The output (or local) variable.
    pub var: String,
    /// Span of the variable name.
    pub var_span: Span,
    /// Hedges in written order (fuzzylite allows them in conclusions too).
    pub hedges: Vec<Hedge>,
    /// The term name.
    pub term: String,
    /// Span of the term name.
    pub term_span: Span,
    /// A `WITH` weight for this conclusion only.
    pub weight: Option<f64>,
}

/// `OPTION … END_OPTION` (or `OPTIONS`), kept verbatim.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OptionBlock {
    /// The text between the keywords, trimmed.
    pub body: String,
    /// Span of the block.
    pub span: Span,
}

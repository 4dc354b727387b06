//! The words for T-norms, S-norms, activations, defuzzifiers and hedges: one
//! [`Row`] per model variant, read by the parser, the validator and both writers.

use crate::model::{Activation, DefuzzMethod, Hedge, SNorm, TNorm};

/// One model variant and the words FCL dialects write for it.
#[derive(Debug, Clone, Copy)]
pub struct Row<T: 'static> {
    /// The model value.
    pub value: T,
    /// Every spelling the parser accepts (case-insensitively); the first is the
    /// one the IEC formatter writes.
    pub words: &'static [&'static str],
    /// What the fuzzylite writer writes (fuzzylite 6's `FclImporter` reads it).
    pub fuzzylite: &'static str,
}

/// A `Row` written the same in every dialect.
const fn row<T>(value: T, words: &'static [&'static str]) -> Row<T> {
    Row {
        value,
        words,
        fuzzylite: words[0],
    }
}

/// `AND : …` T-norms (IEC, jFuzzyLogic and fuzzylite spellings).
pub const TNORMS: &[Row<TNorm>] = &[
    row(TNorm::Min, &["MIN"]),
    row(TNorm::Prod, &["PROD"]),
    row(TNorm::BoundedDifference, &["BDIF"]),
    row(TNorm::DrasticProduct, &["DPROD", "DMIN"]),
    row(TNorm::EinsteinProduct, &["EPROD"]),
    row(TNorm::HamacherProduct, &["HPROD", "HAMACHER"]),
    row(TNorm::NilpotentMinimum, &["NMIN", "NIPMIN"]),
];

/// `OR : …` and `ACCU : …` S-norms. fuzzylite spells jFuzzyLogic's `SUM` by its
/// class name.
pub const SNORMS: &[Row<SNorm>] = &[
    row(SNorm::Max, &["MAX"]),
    row(SNorm::ProbabilisticSum, &["ASUM", "PROBOR"]),
    row(SNorm::BoundedSum, &["BSUM"]),
    row(SNorm::NormalizedSum, &["NSUM"]),
    Row {
        value: SNorm::UnboundedSum,
        words: &["SUM"],
        fuzzylite: "UnboundedSum",
    },
    row(SNorm::DrasticSum, &["DSUM", "DMAX"]),
    row(SNorm::EinsteinSum, &["ESUM", "EINSTEIN"]),
    row(SNorm::HamacherSum, &["HSUM"]),
    row(SNorm::NilpotentMaximum, &["NMAX", "NIPMAX"]),
];

/// `ACT : …` activations.
pub const ACTIVATIONS: &[Row<Activation>] = &[
    row(Activation::Min, &["MIN"]),
    row(Activation::Prod, &["PROD"]),
    row(Activation::BoundedDifference, &["BDIF"]),
    row(Activation::DrasticProduct, &["DPROD"]),
    row(Activation::EinsteinProduct, &["EPROD"]),
    row(Activation::HamacherProduct, &["HPROD"]),
    row(Activation::NilpotentMinimum, &["NMIN"]),
];

/// `METHOD : …` defuzzifiers. fuzzylite writes COGS for WeightedAverage and COGSS
/// for WeightedSum; jFuzzyLogic's COGF (centre of gravity of functions) is a
/// weighted average.
pub const METHODS: &[Row<DefuzzMethod>] = &[
    row(DefuzzMethod::Cog, &["COG"]),
    row(DefuzzMethod::Cogs, &["COGS"]),
    row(DefuzzMethod::Coa, &["COA"]),
    row(DefuzzMethod::Lm, &["LM"]),
    row(DefuzzMethod::Rm, &["RM"]),
    row(DefuzzMethod::Mm, &["MM"]),
    Row {
        value: DefuzzMethod::WeightedAverage,
        words: &["COGF"],
        fuzzylite: "COGS",
    },
    row(DefuzzMethod::WeightedSum, &["COGSS"]),
];

/// Hedges (fuzzylite; `not` also in IEC), written in lower case.
pub const HEDGES: &[Row<Hedge>] = &[
    row(Hedge::Not, &["not"]),
    row(Hedge::Very, &["very"]),
    row(Hedge::Somewhat, &["somewhat"]),
    row(Hedge::Extremely, &["extremely"]),
    row(Hedge::Seldom, &["seldom"]),
    row(Hedge::Any, &["any"]),
];

/// The De Morgan dual of each T-norm (the S-norm `OR` should be for `AND`).
pub const DUALS: &[(TNorm, SNorm)] = &[
    (TNorm::Min, SNorm::Max),
    (TNorm::Prod, SNorm::ProbabilisticSum),
    (TNorm::BoundedDifference, SNorm::BoundedSum),
    (TNorm::DrasticProduct, SNorm::DrasticSum),
    (TNorm::EinsteinProduct, SNorm::EinsteinSum),
    (TNorm::HamacherProduct, SNorm::HamacherSum),
    (TNorm::NilpotentMinimum, SNorm::NilpotentMaximum),
];

/// The value `name` spells (case-insensitive), if any.
pub fn lookup<T: Copy>(table: &[Row<T>], name: &str) -> Option<T> {
    table
        .iter()
        .find(|r| r.words.iter().any(|w| w.eq_ignore_ascii_case(name)))
        .map(|r| r.value)
}

/// Every accepted spelling in table order, for suggestions and messages.
pub fn words<T>(table: &[Row<T>]) -> Vec<&'static str> {
    table.iter().flat_map(|r| r.words.iter().copied()).collect()
}

/// The word the IEC formatter writes for `value`.
pub fn word<T: Copy + PartialEq>(table: &[Row<T>], value: T) -> &'static str {
    row_of(table, value).words[0]
}

/// The word the fuzzylite writer writes for `value`.
pub fn fuzzylite_word<T: Copy + PartialEq>(table: &[Row<T>], value: T) -> &'static str {
    row_of(table, value).fuzzylite
}

/// The De Morgan dual of `t`.
pub fn dual(t: TNorm) -> SNorm {
    DUALS
        .iter()
        .find(|(n, _)| *n == t)
        .map(|&(_, s)| s)
        .expect("every T-norm has a dual")
}

fn row_of<T: Copy + PartialEq>(table: &[Row<T>], value: T) -> &Row<T> {
    table
        .iter()
        .find(|r| r.value == value)
        .expect("every variant has a row")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_variant_has_one_row() {
        use crate::model::{
            Activation as A, DefuzzMethod as D, Hedge as H, SNorm as S, TNorm as T,
        };
        let t = [
            T::Min,
            T::Prod,
            T::BoundedDifference,
            T::DrasticProduct,
            T::EinsteinProduct,
            T::HamacherProduct,
            T::NilpotentMinimum,
        ];
        for v in t {
            assert_eq!(TNORMS.iter().filter(|r| r.value == v).count(), 1);
            assert_eq!(lookup(TNORMS, word(TNORMS, v)), Some(v));
            assert_eq!(lookup(SNORMS, word(SNORMS, dual(v))), Some(dual(v)));
        }
        assert_eq!(SNORMS.len(), 9);
        assert_eq!(ACTIVATIONS.len(), 7);
        for r in SNORMS {
            assert_eq!(lookup(SNORMS, word(SNORMS, r.value)), Some(r.value));
        }
        for r in ACTIVATIONS {
            assert_eq!(
                lookup(ACTIVATIONS, word(ACTIVATIONS, r.value)),
                Some(r.value)
            );
        }
        for r in METHODS {
            assert_eq!(lookup(METHODS, word(METHODS, r.value)), Some(r.value));
        }
        assert_eq!(fuzzylite_word(METHODS, D::WeightedAverage), "COGS");
        assert_eq!(fuzzylite_word(SNORMS, S::UnboundedSum), "UnboundedSum");
        assert_eq!(lookup(HEDGES, "VERY"), Some(H::Very));
        assert_eq!(word(ACTIVATIONS, A::NilpotentMinimum), "NMIN");
    }
}

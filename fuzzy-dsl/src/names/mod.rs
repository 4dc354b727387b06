//! The one table of FCL words: every keyword, membership shape, T-norm, S-norm,
//! activation, defuzzifier and hedge has one row, with its words in each dialect
//! (IEC / jFuzzyLogic and fuzzylite), its model variant and its parameters. The
//! parser, the validator and both writers read these rows; adding a shape or an
//! operator means adding a row here (and its variant in [`crate::model`]).
//!
//! ```
//! use fuzzy_dsl::names::{operators, shapes};
//! use fuzzy_dsl::model::{Membership, SNorm};
//! assert_eq!(operators::lookup(operators::SNORMS, "probor"), Some(SNorm::ProbabilisticSum));
//! let (row, spelling) = shapes::lookup("TRIAN").unwrap();
//! assert_eq!(spelling.params, "a b c");
//! let mf = Membership::from_params(row.kind, &[0.0, 1.0, 2.0]).unwrap();
//! assert_eq!(mf.fuzzylite_form(), Some(("Triangle", vec![0.0, 1.0, 2.0])));
//! ```

pub mod builtins;
pub mod keywords;
pub mod operators;
pub mod shapes;
pub mod suggest;

#[cfg(test)]
mod tests {
    #[test]
    fn triangle_suggests_both_dialects() {
        assert_eq!(
            super::suggest::did_you_mean("TRIANGLE", &super::shapes::all_words()),
            "; did you mean `TRIAN` or `Triangle`?"
        );
    }
}

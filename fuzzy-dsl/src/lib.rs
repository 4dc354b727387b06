//! `fuzzy-dsl`: FCL (IEC 61131-7 Fuzzy Control Language) for Rust.
//!
//! It reads the union of the IEC, jFuzzyLogic and fuzzylite 6 dialects, reports
//! every problem with `file:line:col` and a caret, formats files canonically, and
//! compiles a validated [`model::FunctionBlock`] into an [`engine::Engine`] that
//! evaluates exactly and without allocating.
//!
//! Data flows one way: text → [`syntax`] (statements) → [`parse`] (assembly) →
//! [`model`] → [`validate`] → [`engine`]. [`names`] is the one table of FCL
//! words that the parser, the validator and the writers in [`format`] share.
//!
//! ```
//! let src = "FUNCTION_BLOCK t
//! VAR_INPUT x : REAL; END_VAR
//! VAR_OUTPUT y : REAL; END_VAR
//! FUZZIFY x TERM lo := (0, 1) (10, 0); TERM hi := (0, 0) (10, 1); END_FUZZIFY
//! DEFUZZIFY y TERM lo := (0, 1) (10, 0); TERM hi := (0, 0) (10, 1);
//!   METHOD : COG; DEFAULT := 0; RANGE := (0 .. 10); END_DEFUZZIFY
//! RULEBLOCK r AND : MIN; ACT : MIN; ACCU : MAX;
//!   RULE 1 : IF x IS lo THEN y IS lo;
//!   RULE 2 : IF x IS hi THEN y IS hi;
//! END_RULEBLOCK
//! END_FUNCTION_BLOCK";
//! let (file, _warnings) = fuzzy_dsl::load(src).expect("valid FCL");
//! assert_eq!(file.blocks[0].name, "t");
//! ```

pub mod diag;
pub mod engine;
pub mod format;
pub mod load;
pub mod model;
pub mod names;
pub mod parse;
pub mod span;
pub mod syntax;
pub mod validate;

pub use diag::{Diagnostic, Severity};
pub use engine::{Engine, EngineOptions};
pub use load::load;
pub use model::{FclFile, FunctionBlock};

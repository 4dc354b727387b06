//! The pest parser generated from `fcl.pest`.

#![allow(missing_docs)]

/// The FCL grammar (see `src/syntax/fcl.pest`).
#[derive(pest_derive::Parser)]
#[grammar = "syntax/fcl.pest"]
pub struct FclParser;

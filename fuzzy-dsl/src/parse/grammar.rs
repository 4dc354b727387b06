//! The pest parser generated from `fcl.pest`.

#![allow(missing_docs)]

/// The FCL grammar (see `src/fcl.pest`).
#[derive(pest_derive::Parser)]
#[grammar = "fcl.pest"]
pub struct FclParser;

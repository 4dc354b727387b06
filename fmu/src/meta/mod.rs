//! Variable metadata, the one source of truth for both the C ABI (value-reference
//! table, which variable may be set when) and the packaged modelDescription.xml.
//!
//! [`types`] is the FMI vocabulary, [`table`] the declarative tables models write,
//! [`variable`] the resolved variables and [`info`] a model's complete metadata.

pub mod info;
pub mod table;
pub mod types;
pub mod variable;

pub use info::{DefaultExperiment, MetaError, ModelInfo, ModelKind, UNITS};
pub use table::{resolve, write_outputs, Get, Start, VarDecl};
pub use types::{format_real, Causality, Initial, TextFormat, Value, VarType, Variability, Vr};
pub use variable::Variable;

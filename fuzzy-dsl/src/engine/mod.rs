//! The compiled, allocation-free evaluator.

use crate::model::FunctionBlock;

/// Options for compiling an [`Engine`].
#[derive(Debug, Clone, Default)]
pub struct EngineOptions {
    /// `Some(n)`: defuzzify with fuzzylite's n-sample midpoint rule instead of exactly.
    pub resolution: Option<usize>,
}

/// A compiled function block.
#[derive(Debug, Clone)]
pub struct Engine {
    _private: (),
}

impl Engine {
    /// Compiles a validated function block.
    pub fn compile(fb: &FunctionBlock, options: &EngineOptions) -> Result<Engine, String> {
        let _ = (fb, options);
        Err("the engine is not built yet".into())
    }
}

//! The engine's typed errors.

/// Why a block cannot be compiled or an engine call was rejected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EngineError {
    /// A rule names a variable the block does not declare.
    #[error("unknown variable `{name}`")]
    UnknownVariable {
        /// The name as written.
        name: String,
    },
    /// A rule names a term its variable does not have.
    #[error("variable `{var}` has no term `{term}`")]
    UnknownTerm {
        /// The variable.
        var: String,
        /// The term as written.
        term: String,
    },
    /// Something the engine cannot evaluate, with the reason.
    #[error("{0}")]
    Unsupported(String),
    /// `evaluate_named` got a name that is not an input.
    #[error("`{0}` is not an input variable")]
    UnknownInput(String),
    /// `evaluate_named` did not get a value for this input.
    #[error("no value given for input `{0}`")]
    MissingInput(String),
    /// `set_memory` got a slice of the wrong length.
    #[error("memory has {expected} values, got {got}")]
    MemoryLength {
        /// [`Engine::memory`]'s length.
        expected: usize,
        /// The length given.
        got: usize,
    },
    /// The resolution option is zero.
    #[error("resolution must be at least 1")]
    ZeroResolution,
}

//! The errors of packaging.

use std::path::PathBuf;

/// Why an FMU or SSP could not be written.
#[derive(Debug, thiserror::Error)]
pub enum PackError {
    /// The model identifier is not a C identifier.
    #[error(
        "model name {0:?} is not a C identifier (letters, digits and _, not starting with a digit)"
    )]
    Identifier(String),
    /// No model name was given and the output file's stem is not one.
    #[error("{0}; pass --model-name")]
    NameFromStem(Box<PackError>),
    /// The FCL file to export has errors.
    #[error("{path} is not a valid FCL file:\n{diagnostics}")]
    InvalidFcl {
        /// The file, as the user named it.
        path: String,
        /// Its diagnostics, rendered with carets.
        diagnostics: String,
    },
    /// Reading or writing a file failed.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// Writing a zip archive failed.
    #[error("{}: {source}", path.display())]
    Zip {
        /// The archive.
        path: PathBuf,
        /// The cause.
        source: zip::result::ZipError,
    },
    /// The bundled FuzzyController's metadata could not be built.
    #[error(transparent)]
    Model(#[from] fmu::models::fuzzy_controller::FclError),
    /// A model `wmr pack` needs is missing from the packed list.
    #[error("no {0} model")]
    MissingModel(String),
    /// An SSP connection names a variable the component does not have.
    #[error("{component}: {model} has no variable {var}")]
    UnknownVariable {
        /// The element.
        component: String,
        /// Its model.
        model: String,
        /// The variable.
        var: String,
    },
    /// An SSP connection uses an output as an input or the other way round.
    #[error("{component}.{var} is not an {kind}")]
    WrongKind {
        /// The element.
        component: String,
        /// The variable.
        var: String,
        /// `input` or `output`.
        kind: String,
    },
    /// `SOURCE_DATE_EPOCH` is set but is not a whole number of seconds.
    #[error("SOURCE_DATE_EPOCH={0:?} is not a number of seconds since 1970-01-01 UTC")]
    SourceDateEpoch(String),
    /// A component input of an SSP system has no connection.
    #[error("{component}.{var} is an input but nothing is connected to it")]
    UnconnectedInput {
        /// The element.
        component: String,
        /// The input.
        var: String,
    },
    /// A bundled scenario does not parse (a build defect).
    #[error("the bundled scenario: {0}")]
    Scenario(String),
    /// An SSP connection names an element that is not in the system.
    #[error("connection names unknown element {0}")]
    UnknownElement(String),
}

impl PackError {
    /// An I/O error on `path`.
    pub fn io(path: &std::path::Path) -> impl Fn(std::io::Error) -> PackError + '_ {
        move |source| PackError::Io {
            path: path.to_owned(),
            source,
        }
    }

    /// A zip error on `path`.
    pub fn zip(path: &std::path::Path) -> impl Fn(zip::result::ZipError) -> PackError + '_ {
        move |source| PackError::Zip {
            path: path.to_owned(),
            source,
        }
    }
}

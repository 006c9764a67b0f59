//! The typed error of reading a model file: one line naming the file, the field, the value and
//! the constraint.

use crate::error::ModelError;
use std::path::PathBuf;

/// Why a model file could not be read. Every message starts with the file's path.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ModelFileError {
    /// The file could not be opened or read.
    #[error("{}: cannot read the model file: {source}", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// The extension is neither `.toml` nor `.json`.
    #[error("{}: unknown model file format: the name must end in .toml or .json", path.display())]
    UnknownFormat {
        /// The file.
        path: PathBuf,
    },
    /// The text is not valid TOML or JSON.
    #[error("{}:{line}:{column}: syntax error: {message}", path.display())]
    Syntax {
        /// The file.
        path: PathBuf,
        /// Line of the error, from 1.
        line: usize,
        /// Column of the error, from 1.
        column: usize,
        /// The parser's message.
        message: String,
    },
    /// Valid TOML or JSON that does not follow the schema: an unknown or missing field, a value of
    /// the wrong type.
    #[error("{}:{line}:{column}: {message}", path.display())]
    Schema {
        /// The file.
        path: PathBuf,
        /// Line of the error, from 1.
        line: usize,
        /// Column of the error, from 1.
        column: usize,
        /// What is wrong, naming the field.
        message: String,
    },
    /// A quantity was given without its unit (`radius = 3.875` instead of
    /// `radius = { value = 3.875, unit = "in" }`).
    #[error(
        "{}: {field} = {value}: missing unit: write {{ value = {value}, unit = \"...\" }} with one \
         of {accepted}",
        path.display()
    )]
    MissingUnit {
        /// The file.
        path: PathBuf,
        /// The quantity, e.g. `ring.radius`.
        field: String,
        /// The value given.
        value: f64,
        /// The accepted units, comma-separated.
        accepted: String,
    },
    /// A quantity has a unit but no value.
    #[error("{}: {field}: missing value: write {{ value = ..., unit = \"{unit}\" }}", path.display())]
    MissingValue {
        /// The file.
        path: PathBuf,
        /// The quantity.
        field: String,
        /// The unit given.
        unit: String,
    },
    /// The unit is not one this quantity accepts.
    #[error(
        "{}: {field} = {value} {unit}: unknown unit \"{unit}\" for a {kind}: must be one of \
         {accepted}",
        path.display()
    )]
    UnknownUnit {
        /// The file.
        path: PathBuf,
        /// The quantity.
        field: String,
        /// The value given.
        value: f64,
        /// The unit given.
        unit: String,
        /// The kind of quantity (`length`, `pressure`, ...).
        kind: &'static str,
        /// The accepted units, comma-separated.
        accepted: String,
    },
    /// The value broke a constraint of the model (non-finite, negative, zero, `wbar^2 >= 1`).
    #[error("{}: {field}: {source}", path.display())]
    Invalid {
        /// The file.
        path: PathBuf,
        /// The quantity.
        field: String,
        /// The model's error, quoting the value in the file's unit and the constraint.
        source: ModelError,
    },
}

impl ModelFileError {
    /// The field this error is about (`ring.radius`, ...), when it is about one quantity.
    pub fn field(&self) -> Option<&str> {
        match self {
            ModelFileError::MissingUnit { field, .. }
            | ModelFileError::MissingValue { field, .. }
            | ModelFileError::UnknownUnit { field, .. }
            | ModelFileError::Invalid { field, .. } => Some(field),
            _ => None,
        }
    }
}

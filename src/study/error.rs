//! Why the study or its output failed.

use crate::figures::FigureError;
use crate::methods::{Method, MethodError};
use shell::ModelError;
use std::path::PathBuf;

/// A failure of [`super::run_study`] or [`super::write_outputs`]. Nothing is written when one
/// is returned.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum StudyError {
    /// The model (or a speed or load derived from it) is not valid.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// A study option is out of range.
    #[error("study option {name} = {value}: {constraint}")]
    Option {
        /// The option.
        name: &'static str,
        /// The value given.
        value: f64,
        /// The constraint.
        constraint: &'static str,
    },
    /// The model's load is zero, so there is no deflection per load and no stiffness.
    #[error("load = 0 lb: the study needs a nonzero load (the stiffness is load / deflection)")]
    ZeroLoad,
    /// A method that must answer did not.
    #[error("at {rpm} rpm: {source}")]
    Method {
        /// The method.
        method: Method,
        /// The speed, rpm.
        rpm: f64,
        /// Why.
        source: Box<MethodError>,
    },
    /// A figure could not be drawn.
    #[error(transparent)]
    Figure(#[from] FigureError),
    /// The output directory is not usable.
    #[error("--out {}: {reason}", path.display())]
    OutputPath {
        /// The directory asked for.
        path: PathBuf,
        /// Why.
        reason: String,
    },
    /// Writing the output failed (nothing is left half-written).
    #[error("writing {}: {source}", path.display())]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// Encoding the results failed.
    #[error("encoding results.json: {0}")]
    Json(#[from] serde_json::Error),
}

//! Errors of the command line, each a single line naming the input.

use crate::methods::{Method, MethodError};
use shell::{ModelError, Parameter};

/// A command-line failure.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum CliError {
    /// A model input was rejected.
    #[error("{flag}: {source}")]
    Model {
        /// The flag that supplied the value.
        flag: &'static str,
        /// Why.
        source: ModelError,
    },
    /// The method refused the input (its message names the method).
    #[error("{source}")]
    Method {
        /// The method.
        method: Method,
        /// Why.
        source: MethodError,
    },
    /// An angle was bad.
    #[error("--theta: {source}")]
    Theta {
        /// Why.
        source: MethodError,
    },
    /// The model file was rejected.
    #[error(transparent)]
    ModelFile(Box<shell::model_file::ModelFileError>),
    /// A solver option is out of range (`--tol`, `--k`, `--max-intervals`).
    #[error("{flag}: {source}")]
    Option {
        /// The flag.
        flag: &'static str,
        /// Why.
        source: formulations::FormulationError,
    },
    /// A flag the chosen method does not use.
    #[error(
        "{flag}: {method} does not use it (only the collocation methods take --half-ring, \
         --tol, --k and --max-intervals); drop it, or choose a collocation method"
    )]
    IgnoredFlag {
        /// The flag.
        flag: &'static str,
        /// The method (or `auto`).
        method: String,
    },
    /// A flag this command cannot honour.
    #[error("{flag}: {reason}")]
    NotApplicable {
        /// The flag.
        flag: &'static str,
        /// Why.
        reason: &'static str,
    },
    /// Output failed.
    #[error("writing output: {0}")]
    Io(#[from] std::io::Error),
    /// `sweep` or `merge` failed (model file, grids, output).
    #[error(transparent)]
    Sweep(Box<crate::cli::sweep::SweepCommandError>),
    /// JSON serialization failed.
    #[error("writing JSON: {0}")]
    Json(#[from] serde_json::Error),
}

/// The flag that supplies `parameter`, for physical (`true`) or dimensionless input.
pub fn flag_for(parameter: Parameter, physical: bool) -> &'static str {
    match (parameter, physical) {
        (Parameter::Radius, _) => "--radius-in",
        (Parameter::Thickness, _) => "--thickness-in",
        (Parameter::Width, _) => "--width-in",
        (Parameter::Modulus, _) => "--modulus-psi",
        (Parameter::Density, _) => "--density-lb-s2-in4",
        (Parameter::Foundation, _) => "--foundation-lb-in3",
        (Parameter::Speed, _) | (Parameter::Wbar2, true) => "--rpm",
        (Parameter::Load, _) | (Parameter::Pstar, true) => "--load-lb",
        (Parameter::Alpha2, true) => "--thickness-in",
        (Parameter::Kbar, true) => "--foundation-lb-in3",
        (Parameter::Alpha2, false) => "--alpha2",
        (Parameter::Wbar2, false) => "--wbar2",
        (Parameter::Kbar, false) => "--kbar",
        (Parameter::Pstar, false) => "--pstar",
        _ => "input",
    }
}

impl CliError {
    /// Wraps a model error from physical (`true`) or dimensionless input.
    pub fn model(source: ModelError, physical: bool) -> Self {
        CliError::Model {
            flag: flag_for(source.parameter(), physical),
            source,
        }
    }
}

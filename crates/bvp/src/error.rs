//! Typed failures of problem set-up and of the solve.

use serde::Serialize;

/// Why the collocation system could not be solved reliably.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[non_exhaustive]
pub enum Singularity {
    /// Elimination met an exactly zero (or non-finite) pivot: the problem looks singular, i.e. its
    /// homogeneous version has a nontrivial solution, or the conditions do not fix one.
    ZeroPivot {
        /// Where elimination stopped (global system) or the local block that failed.
        index: usize,
    },
    /// The condition estimate grows under mesh halving like a power of `1/h` while the
    /// discretization error shrinks: the discrete systems approach a singular continuous
    /// problem, one whose homogeneous version has a nontrivial solution.
    LooksSingular {
        /// Condition estimate on the coarser mesh.
        coarse: f64,
        /// Condition estimate on the halved mesh.
        fine: f64,
    },
    /// The system factors, but its condition estimate exceeds what double precision can resolve:
    /// the problem is ill-posed (near a singular one) at these data.
    IllConditioned {
        /// 1-norm condition estimate of the condensed global system.
        condition_estimate: f64,
    },
}

/// Every way a set-up or a solve can fail. Each variant carries the values involved.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum BvpError {
    /// Sizes do not agree (orders, conditions, parameters, guesses, or user buffers).
    #[error("dimension mismatch in {what}: expected {expected}, got {got}")]
    DimensionMismatch {
        /// What was being sized.
        what: &'static str,
        /// The size the problem implies.
        expected: usize,
        /// The size supplied.
        got: usize,
    },
    /// An input value breaks a stated constraint.
    #[error("invalid input {name} = {value}: must satisfy {constraint}")]
    InvalidInput {
        /// The input's name.
        name: &'static str,
        /// The offending value.
        value: f64,
        /// The constraint it breaks.
        constraint: &'static str,
    },
    /// A user function returned a NaN or an infinity.
    #[error("{function} returned a non-finite value at x = {x} (region {region})")]
    NonFinite {
        /// Which user function.
        function: &'static str,
        /// Where it was evaluated (for conditions: the left end of the domain).
        x: f64,
        /// Region of `x`.
        region: usize,
    },
    /// The linearised collocation system is singular or too ill-conditioned to trust.
    #[error("singular collocation system on {intervals} subintervals: {kind:?}")]
    SingularSystem {
        /// What was detected.
        kind: Singularity,
        /// Mesh size when it happened.
        intervals: usize,
    },
    /// Damped Newton did not converge.
    #[error("Newton did not converge after {iterations} iterations (last scaled correction {last_correction:e}, last residual {last_residual:e})")]
    NewtonDiverged {
        /// Iterations taken.
        iterations: usize,
        /// Scaled norm of the last Newton correction.
        last_correction: f64,
        /// Max-norm of the last collocation and condition residual.
        last_residual: f64,
    },
    /// Mesh refinement would exceed the mesh limit.
    #[error("mesh limit of {max_intervals} subintervals reached; best scaled error {best_error:e} (1 means at tolerance) on {intervals} subintervals")]
    MeshLimit {
        /// The limit in force.
        max_intervals: usize,
        /// Subintervals of the best mesh reached.
        intervals: usize,
        /// Best error reached, scaled by the tolerance (the estimate divided by `atol + rtol |u|`).
        best_error: f64,
    },
    /// The point lies outside the domain.
    #[error("x = {x} lies outside the domain [{a}, {b}]")]
    OutsideDomain {
        /// The point asked for.
        x: f64,
        /// Left end.
        a: f64,
        /// Right end.
        b: f64,
    },
}

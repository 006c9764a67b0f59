//! Typed failures of problem set-up and of the solve.

use serde::Serialize;

use crate::diagnostics::NewtonAttempt;
use crate::solution::Solution;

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
    /// The factorization went through but solving with it overflowed or produced a NaN: the
    /// system is singular to working precision.
    NonFiniteSolve,
    /// The condition estimate grows under mesh halving like a power of `1/h` while the
    /// discretization error shrinks: the discrete systems approach a singular continuous
    /// problem, one whose homogeneous version has a nontrivial solution.
    LooksSingular {
        /// Condition estimate on the coarser mesh.
        coarse: f64,
        /// Condition estimate on the halved mesh.
        fine: f64,
    },
    /// The system factors, but its condition estimate exceeds
    /// [`SolverOptions::max_condition_estimate`](crate::SolverOptions::max_condition_estimate):
    /// the problem is ill-posed (near a singular one) at these data.
    IllConditioned {
        /// 1-norm condition estimate of the equilibrated condensed global system.
        condition_estimate: f64,
    },
}

impl std::fmt::Display for Singularity {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Singularity::ZeroPivot { index } => write!(
                f,
                "elimination met a zero pivot at row {index}: the conditions do not determine a \
                 unique solution, or the problem is singular"
            ),
            Singularity::NonFiniteSolve => write!(
                f,
                "solving with the factors overflowed: the system is singular to working precision"
            ),
            Singularity::LooksSingular { coarse, fine } => write!(
                f,
                "the condition estimate grows from {coarse:.3e} to {fine:.3e} under mesh \
                 halving, as that of a singular problem does"
            ),
            Singularity::IllConditioned { condition_estimate } => write!(
                f,
                "the condition estimate {condition_estimate:.3e} is above the limit \
                 max_condition_estimate"
            ),
        }
    }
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
    #[error("singular collocation system on {intervals} subintervals: {kind}")]
    // (`kind` formats through `Singularity`'s `Display`, in words, never its `Debug`.)
    SingularSystem {
        /// What was detected.
        kind: Singularity,
        /// Mesh size when it happened.
        intervals: usize,
    },
    /// A solve was asked of a linear system that was never factored (a solver bug, reported
    /// rather than panicking).
    #[error(
        "internal: the global system on {intervals} subintervals was solved before it was factored"
    )]
    NotFactored {
        /// Mesh size when it happened.
        intervals: usize,
    },
    /// Damped Newton did not converge, on the starting mesh nor on any of its halvings.
    #[error("Newton did not converge after {iterations} iterations (last scaled correction {last_correction:e}, last residual {last_residual:e}); tried {} meshes{}", attempts.len(), describe_attempts(attempts))]
    NewtonDiverged {
        /// Iterations taken on the last mesh tried.
        iterations: usize,
        /// Scaled norm of the last Newton correction.
        last_correction: f64,
        /// Max-norm of the last collocation and condition residual.
        last_residual: f64,
        /// Every mesh tried, with its iterations and smallest damping factor.
        attempts: Vec<NewtonAttempt>,
    },
    /// Mesh selection would exceed the mesh limit, or ran out of mesh selections.
    #[error("mesh limit of {max_intervals} subintervals (or of the mesh selections) reached; best scaled error {best_error:e} (1 means at tolerance) on {intervals} subintervals")]
    MeshLimit {
        /// The limit in force.
        max_intervals: usize,
        /// Subintervals of the best mesh reached.
        intervals: usize,
        /// Best error reached, scaled by the tolerance (the estimate divided by `atol + rtol |u|`).
        best_error: f64,
        /// The best solution reached (its diagnostics say how good), to restart from with
        /// [`Start::from_solution`](crate::Start::from_solution) or to use at its accuracy.
        best: Option<Box<Solution>>,
    },
    /// The tolerance asked for is below what rounding lets double precision attain at this
    /// problem's conditioning: `attainable` is the estimated rounding error (ten times the
    /// response of the solution to a coherent rounding-sized perturbation of every equation,
    /// see the crate documentation) where it comes closest to the tolerance.
    #[error("tolerance {requested:.2e} is below the attainable accuracy {attainable:.2e} (absolute, at the worst point; condition estimate {condition_estimate:.2e} of the equilibrated system on {intervals} subintervals)")]
    Unattainable {
        /// The tolerance `atol + rtol |u|` at the worst point (absolute).
        requested: f64,
        /// The estimated rounding error there (absolute).
        attainable: f64,
        /// The condition estimate it comes from.
        condition_estimate: f64,
        /// Mesh size when it was found.
        intervals: usize,
    },
    /// A continuation step failed, even with the parameter step bisected.
    #[error("continuation step {index} (parameter {value}) failed after {} solved steps: {source}", solved.len())]
    Continuation {
        /// Which step (0 for the first value).
        index: usize,
        /// The parameter value of that step.
        value: f64,
        /// Why it failed (the last attempt).
        source: Box<BvpError>,
        /// The solutions of the steps before it, in order.
        solved: Vec<Solution>,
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

fn describe_attempts(attempts: &[NewtonAttempt]) -> String {
    attempts
        .iter()
        .map(|a| format!("; {a}"))
        .collect::<Vec<_>>()
        .concat()
}

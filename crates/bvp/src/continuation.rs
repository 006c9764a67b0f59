//! Natural-parameter continuation: a sequence of problems `P(lambda_0), P(lambda_1), ...`, each
//! solve warm-started from the previous solution (its values, parameters and coarser mesh, so
//! that the mesh does not grow along the chain). A step that fails is bisected: the solver
//! goes through intermediate parameter values, up to [`MAX_BISECTIONS`] times per step.

use crate::conditions::Conditions;
use crate::error::BvpError;
use crate::options::SolverOptions;
use crate::problem::{OdeSystem, Problem};
use crate::solution::Solution;
use crate::solver::{solve_with, Start};
use crate::workspace::Workspace;

/// Bisections of one failing step before continuation gives up.
pub const MAX_BISECTIONS: usize = 8;

/// Solve `problem(v)` for every `v` of `values` in order, each from the previous solution; the
/// first from the default start. Returns one solution per value.
///
/// ```
/// use bvp::*;
/// // eps u'' + u' = 0 ... as a chain of decreasing eps: u(0) = 0, u(1) = 1.
/// let make = |eps: f64| {
///     let sys = FnSystem::new(vec![2], move |_x, z: &[f64], _p: &[f64], f: &mut [f64]| {
///         f[0] = -z[1] / eps
///     })
///     .linear();
///     let bc = LinearConditions::new()
///         .row(vec![Term::new(Endpoint::start(0), 0, 0, 1.0)], 0.0)
///         .row(vec![Term::new(Endpoint::end(0), 0, 0, 1.0)], 1.0);
///     Problem::new(sys, bc, Domain::interval(0.0, 1.0)?)
/// };
/// let chain = continuation(&[1e-1, 3e-2, 1e-2], make, &SolverOptions::default())?;
/// assert_eq!(chain.len(), 3);
/// # Ok::<(), BvpError>(())
/// ```
pub fn continuation<S, C, F>(
    values: &[f64],
    problem: F,
    options: &SolverOptions,
) -> Result<Vec<Solution>, BvpError>
where
    S: OdeSystem,
    C: Conditions,
    F: FnMut(f64) -> Result<Problem<S, C>, BvpError>,
{
    continuation_with(
        values,
        problem,
        options,
        &Start::default(),
        &mut Workspace::new(),
    )
}

/// [`continuation`] with the first solve from `start` and the buffers of `workspace`.
pub fn continuation_with<S, C, F>(
    values: &[f64],
    mut problem: F,
    options: &SolverOptions,
    start: &Start<'_>,
    workspace: &mut Workspace,
) -> Result<Vec<Solution>, BvpError>
where
    S: OdeSystem,
    C: Conditions,
    F: FnMut(f64) -> Result<Problem<S, C>, BvpError>,
{
    options.validate()?;
    let mut solved: Vec<Solution> = Vec::with_capacity(values.len());
    // The last solution reached (possibly at an intermediate value) and its parameter.
    let mut last: Option<(f64, Solution)> = None;
    for (index, &value) in values.iter().enumerate() {
        if !value.is_finite() {
            return Err(BvpError::InvalidInput {
                name: "continuation value",
                value,
                constraint: "finite",
            });
        }
        let mut bisections = 0;
        let mut target = value;
        loop {
            let p = problem(target)?;
            let outcome = match &last {
                Some((_, prev)) => solve_with(
                    &p,
                    options,
                    &Start::default().from_solution(prev),
                    workspace,
                ),
                None => solve_with(&p, options, start, workspace),
            };
            match outcome {
                Ok(sol) => {
                    last = Some((target, sol));
                    if target == value {
                        break;
                    }
                    // An intermediate value reached: go for the step's value again.
                    target = value;
                }
                Err(e) => {
                    let retry = matches!(e, BvpError::NewtonDiverged { .. });
                    match (&last, retry && bisections < MAX_BISECTIONS) {
                        (Some((from, _)), true) => {
                            bisections += 1;
                            target = 0.5 * (from + target);
                        }
                        _ => {
                            return Err(BvpError::Continuation {
                                index,
                                value,
                                source: Box::new(e),
                                solved,
                            })
                        }
                    }
                }
            }
        }
        if let Some((_, sol)) = &last {
            solved.push(sol.clone());
        }
    }
    Ok(solved)
}

//! Entry points and what every driver shares: the validated set-up and where a solve starts.
//!
//! The drivers: [`crate::adaptive`] (mesh selection, COLNEW's `contrl`), [`crate::fixed`] (one
//! given mesh), with [`crate::converge`] (Newton on one mesh, halving it when Newton fails),
//! [`crate::checks`] (conditioning) and [`crate::finish`] (the returned solution).

use crate::conditions::Conditions;
use crate::error::BvpError;
use crate::layout::Layout;
use crate::mesh::Mesh;
use crate::options::SolverOptions;
use crate::problem::{OdeSystem, Problem};
use crate::solution::Solution;
use crate::workspace::Workspace;

/// A guess of the state `(u_0, u_0', ..., u_1, ...)` at `x` in `region`.
pub type StateGuess<'a> = &'a dyn Fn(f64, usize, &mut [f64]);

/// Where a solve starts: mesh, first iterate and parameters. The default is the uniform mesh of
/// [`SolverOptions::initial_intervals`], a zero iterate and zero parameters.
#[derive(Default, Clone)]
pub struct Start<'a> {
    pub(crate) mesh: Option<Mesh>,
    pub(crate) guess: Option<StateGuess<'a>>,
    pub(crate) previous: Option<&'a Solution>,
    pub(crate) parameters: Option<Vec<f64>>,
}

impl<'a> Start<'a> {
    /// Start from `mesh`.
    pub fn mesh(mut self, mesh: Mesh) -> Self {
        self.mesh = Some(mesh);
        self
    }

    /// Start from a guessed state.
    pub fn guess(mut self, guess: StateGuess<'a>) -> Self {
        self.guess = Some(guess);
        self
    }

    /// Warm start from a previous solution (of this or a nearby problem): its values and
    /// parameters, unless parameters are also given, and the coarser of the two meshes its
    /// solve compared (so that a chain of warm starts does not double the mesh at every step),
    /// unless a mesh is also given.
    pub fn from_solution(mut self, previous: &'a Solution) -> Self {
        self.previous = Some(previous);
        self
    }

    /// Starting values of the unknown parameters.
    pub fn parameters(mut self, p: Vec<f64>) -> Self {
        self.parameters = Some(p);
        self
    }
}

/// Solve from the default start with a fresh [`Workspace`]. See [`solve_with`].
pub fn solve<S: OdeSystem, C: Conditions>(
    problem: &Problem<S, C>,
    options: &SolverOptions,
) -> Result<Solution, BvpError> {
    solve_with(problem, options, &Start::default(), &mut Workspace::new())
}

/// Solve `problem` to the tolerances of `options`, starting from `start`, with a fresh
/// [`Workspace`]. See [`solve_with`].
pub fn solve_from<S: OdeSystem, C: Conditions>(
    problem: &Problem<S, C>,
    options: &SolverOptions,
    start: &Start<'_>,
) -> Result<Solution, BvpError> {
    solve_with(problem, options, start, &mut Workspace::new())
}

/// Solve `problem` to the tolerances of `options`, starting from `start`, reusing the buffers
/// and tables of `workspace`.
///
/// The solver solves the collocation equations on a mesh and on its halving, estimates the
/// error of the finer solution from the difference, and either returns it or selects a new
/// mesh (or halves again, reusing the finer solution, when that is cheaper). When Newton fails
/// on a mesh it halves that mesh and tries again, up to
/// [`SolverOptions::newton_refinements`] times. `Ok` means the error estimate is within the
/// tolerance and the tolerance is above the rounding floor the conditioning allows
/// ([`BvpError::Unattainable`] otherwise).
pub fn solve_with<S: OdeSystem, C: Conditions>(
    problem: &Problem<S, C>,
    options: &SolverOptions,
    start: &Start<'_>,
    workspace: &mut Workspace,
) -> Result<Solution, BvpError> {
    let setup = Setup::new(problem, options, start, workspace)?;
    crate::adaptive::run(&setup, start, workspace)
}

/// Solve the collocation equations on exactly the mesh of `start` (the default uniform mesh if
/// it gives none, the previous solution's mesh for a warm start), without adapting it: for
/// convergence studies and fixed-grid comparisons. The diagnostics' error estimate is the
/// difference to the solution on the halved mesh, an estimate of this solution's own error;
/// the tolerances are not enforced.
pub fn solve_on_mesh<S: OdeSystem, C: Conditions>(
    problem: &Problem<S, C>,
    options: &SolverOptions,
    start: &Start<'_>,
) -> Result<Solution, BvpError> {
    solve_on_mesh_with(problem, options, start, &mut Workspace::new())
}

/// [`solve_on_mesh`] reusing `workspace`.
pub fn solve_on_mesh_with<S: OdeSystem, C: Conditions>(
    problem: &Problem<S, C>,
    options: &SolverOptions,
    start: &Start<'_>,
    workspace: &mut Workspace,
) -> Result<Solution, BvpError> {
    let setup = Setup::new(problem, options, start, workspace)?;
    crate::fixed::run(&setup, start, workspace)
}

/// A problem and options checked against each other, with the layout of the unknowns.
pub(crate) struct Setup<'p, S, C> {
    pub problem: &'p Problem<S, C>,
    pub options: &'p SolverOptions,
    pub lay: Layout,
    pub linear: bool,
    /// The starting mesh and parameters.
    pub mesh: Mesh,
    pub params: Vec<f64>,
}

impl<'p, S: OdeSystem, C: Conditions> Setup<'p, S, C> {
    fn new(
        problem: &'p Problem<S, C>,
        options: &'p SolverOptions,
        start: &Start<'_>,
        ws: &mut Workspace,
    ) -> Result<Self, BvpError> {
        options.validate()?;
        let sys = &problem.system;
        let np = sys.parameter_count();
        let mmax = sys.orders().iter().copied().max().unwrap_or(1);
        let lay = Layout::new(sys.orders(), np, ws.tables(options.k, mmax));
        let domain = &problem.domain;
        let mesh = match (&start.mesh, start.previous) {
            (Some(m), _) => m.clone(),
            (None, Some(prev)) => prev.start_mesh().clone(),
            (None, None) => Mesh::uniform(domain, options.initial_intervals),
        };
        if !mesh.fits(domain) {
            return Err(BvpError::DimensionMismatch {
                what: "starting mesh (same regions and ends as the domain, increasing points)",
                expected: domain.regions(),
                got: mesh.region_count(),
            });
        }
        let params = match (&start.parameters, start.previous) {
            (Some(p), _) => p.clone(),
            (None, Some(prev)) => prev.parameters().to_vec(),
            (None, None) => vec![0.0; np],
        };
        if params.len() != np {
            return Err(BvpError::DimensionMismatch {
                what: "starting parameters",
                expected: np,
                got: params.len(),
            });
        }
        if let Some(prev) = start.previous {
            if prev.orders() != sys.orders() {
                return Err(BvpError::DimensionMismatch {
                    what: "orders of the warm-start solution",
                    expected: sys.orders().len(),
                    got: prev.orders().len(),
                });
            }
        }
        if let Some(pairs) = &options.controlled {
            for &(i, j) in pairs {
                let order = sys.orders().get(i).copied();
                if order.is_none_or(|m| j >= m) {
                    return Err(BvpError::DimensionMismatch {
                        what: "controlled (component, derivative) pair: derivative below the component's order",
                        expected: order.unwrap_or(0),
                        got: j,
                    });
                }
            }
        }
        Ok(Self {
            problem,
            options,
            lay,
            linear: sys.is_linear(),
            mesh,
            params,
        })
    }
}

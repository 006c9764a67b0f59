//! Solver settings: a plain struct with a validating builder for every field.

use crate::error::BvpError;

/// Settings of [`solve`](crate::solve). Defaults (from [`SolverOptions::default`]):
///
/// | field | default | meaning |
/// |---|---|---|
/// | `k` | 5 | Gauss points per subinterval (1..=7) |
/// | `atol`, `rtol` | 1e-8, 1e-8 | accept when the estimated error of every `u_i^(j)`, `j < m_i`, is below `atol + rtol |u_i^(j)|` |
/// | `initial_intervals` | 4 | subintervals per region of the default starting mesh |
/// | `max_intervals` | 20_000 | limit on the total number of subintervals of any mesh solved |
/// | `max_newton` | 50 | Newton iterations per mesh |
/// | `min_damping` | 1e-4 | Newton gives up on a mesh when its damping factor falls below this |
/// | `newton_refinements` | 6 | how often a mesh on which Newton failed is halved and tried again |
/// | `pseudo_transient_steps` | 200 | pseudo-time steps allowed when Newton fails on the start mesh and all its halvings (`0` disables the continuation) |
/// | `max_mesh_iterations` | 40 | mesh selections |
/// | `max_condition_estimate` | 1e14 | condition estimates (of the equilibrated system) above this are reported as a singular system |
/// | `linear_solver` | `Banded` | how the condensed global system is factored |
/// | `controlled` | `None` | which `(component, derivative)` pairs the tolerance controls (COLNEW's `ltol`); `None`: all `u_i^(j)`, `j < m_i` |
///
/// Every field has a `with_*` builder that validates it:
///
/// ```
/// use bvp::SolverOptions;
/// let opts = SolverOptions::default()
///     .with_k(7)?
///     .with_rtol(1e-10)?
///     .with_atol(1e-12)?
///     .with_max_intervals(5000)?
///     .with_newton_refinements(4)?;
/// assert_eq!(opts.k, 7);
/// assert!(SolverOptions::default().with_max_condition_estimate(0.5).is_err());
/// # Ok::<(), bvp::BvpError>(())
/// ```
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SolverOptions {
    /// Gauss points per subinterval.
    pub k: usize,
    /// Absolute tolerance.
    pub atol: f64,
    /// Relative tolerance.
    pub rtol: f64,
    /// Subintervals per region of the default starting mesh.
    pub initial_intervals: usize,
    /// Limit on the total number of subintervals of any mesh solved.
    pub max_intervals: usize,
    /// Newton iterations allowed per mesh.
    pub max_newton: usize,
    /// Smallest damping factor Newton may take before it gives up on a mesh.
    #[serde(default = "default_min_damping")]
    pub min_damping: f64,
    /// How many times a mesh on which Newton failed is halved and Newton restarted (COLNEW's
    /// answer to a start too coarse for the nonlinearity).
    #[serde(default = "default_newton_refinements")]
    pub newton_refinements: usize,
    /// Pseudo-time steps allowed on a mesh when damped Newton from the start fails on the start
    /// mesh and on all its halvings (a nonlinear problem only; `0` disables it). See
    /// [`PseudoTransientRun`](crate::PseudoTransientRun) for what the diagnostics record.
    #[serde(default = "default_pseudo_transient_steps")]
    pub pseudo_transient_steps: usize,
    /// Mesh selections allowed.
    pub max_mesh_iterations: usize,
    /// Condition estimates (1-norm, of the row-equilibrated condensed system) above this make
    /// the solve fail with a singular-system error.
    #[serde(alias = "ill_conditioned")]
    pub max_condition_estimate: f64,
    /// How the condensed global system is factored.
    pub linear_solver: LinearSolver,
    /// The `(component, derivative)` pairs whose estimated error must meet the tolerance
    /// (each derivative below the component's order); `None` controls every one.
    pub controlled: Option<Vec<(usize, usize)>>,
}

fn default_min_damping() -> f64 {
    1e-4
}

fn default_newton_refinements() -> usize {
    6
}

fn default_pseudo_transient_steps() -> usize {
    200
}

/// Factorization of the condensed global system.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[non_exhaustive]
pub enum LinearSolver {
    /// Bordered band LU with partial pivoting (the default; see the crate docs).
    Banded,
    /// faer's general sparse LU with a fill-reducing ordering (for comparison, or for
    /// conditions that couple many distant points).
    SparseLu,
}

impl Default for SolverOptions {
    fn default() -> Self {
        Self {
            k: 5,
            atol: 1e-8,
            rtol: 1e-8,
            initial_intervals: 4,
            max_intervals: 20_000,
            max_newton: 50,
            min_damping: default_min_damping(),
            newton_refinements: default_newton_refinements(),
            pseudo_transient_steps: default_pseudo_transient_steps(),
            max_mesh_iterations: 40,
            max_condition_estimate: 1e14,
            linear_solver: LinearSolver::Banded,
            controlled: None,
        }
    }
}

fn invalid(name: &'static str, value: f64, constraint: &'static str) -> BvpError {
    BvpError::InvalidInput {
        name,
        value,
        constraint,
    }
}

impl SolverOptions {
    /// Same absolute and relative tolerance `tol`.
    pub fn with_tolerance(mut self, tol: f64) -> Result<Self, BvpError> {
        self.atol = tol;
        self.rtol = tol;
        self.validate()?;
        Ok(self)
    }

    /// Absolute tolerance (`finite, >= 0`; `atol + rtol > 0`).
    pub fn with_atol(mut self, atol: f64) -> Result<Self, BvpError> {
        self.atol = atol;
        self.validate()?;
        Ok(self)
    }

    /// Relative tolerance (`0` or in `[1e-14, 1)`).
    pub fn with_rtol(mut self, rtol: f64) -> Result<Self, BvpError> {
        self.rtol = rtol;
        self.validate()?;
        Ok(self)
    }

    /// `k` Gauss points per subinterval (`1..=7`).
    pub fn with_k(mut self, k: usize) -> Result<Self, BvpError> {
        self.k = k;
        self.validate()?;
        Ok(self)
    }

    /// Subintervals per region of the default starting mesh (`>= 1`).
    pub fn with_initial_intervals(mut self, n: usize) -> Result<Self, BvpError> {
        self.initial_intervals = n;
        self.validate()?;
        Ok(self)
    }

    /// Limit on the subintervals of any mesh solved (`>= 2`).
    pub fn with_max_intervals(mut self, n: usize) -> Result<Self, BvpError> {
        self.max_intervals = n;
        self.validate()?;
        Ok(self)
    }

    /// Newton iterations per mesh (`>= 1`).
    pub fn with_max_newton(mut self, n: usize) -> Result<Self, BvpError> {
        self.max_newton = n;
        self.validate()?;
        Ok(self)
    }

    /// Smallest damping factor (`0 < min_damping <= 1`).
    pub fn with_min_damping(mut self, lambda: f64) -> Result<Self, BvpError> {
        self.min_damping = lambda;
        self.validate()?;
        Ok(self)
    }

    /// Halvings of a mesh on which Newton failed (`0` disables the retry).
    pub fn with_newton_refinements(mut self, n: usize) -> Result<Self, BvpError> {
        self.newton_refinements = n;
        self.validate()?;
        Ok(self)
    }

    /// Pseudo-time steps of the continuation that runs when Newton fails on the start mesh and
    /// its halvings (`0` disables it; at most `100_000`).
    pub fn with_pseudo_transient_steps(mut self, n: usize) -> Result<Self, BvpError> {
        self.pseudo_transient_steps = n;
        self.validate()?;
        Ok(self)
    }

    /// Mesh selections allowed (`>= 1`).
    pub fn with_max_mesh_iterations(mut self, n: usize) -> Result<Self, BvpError> {
        self.max_mesh_iterations = n;
        self.validate()?;
        Ok(self)
    }

    /// Largest condition estimate accepted (`> 1`).
    pub fn with_max_condition_estimate(mut self, c: f64) -> Result<Self, BvpError> {
        self.max_condition_estimate = c;
        self.validate()?;
        Ok(self)
    }

    /// How the global system is factored.
    pub fn with_linear_solver(mut self, solver: LinearSolver) -> Self {
        self.linear_solver = solver;
        self
    }

    /// Control the error of these `(component, derivative)` pairs only (checked against the
    /// orders when solving).
    pub fn controlling(mut self, pairs: Vec<(usize, usize)>) -> Self {
        self.controlled = Some(pairs);
        self
    }

    /// [`controlling`](Self::controlling), refusing an empty list.
    pub fn with_controlled(self, pairs: Vec<(usize, usize)>) -> Result<Self, BvpError> {
        if pairs.is_empty() {
            return Err(invalid(
                "controlled",
                0.0,
                "at least one (component, derivative) pair",
            ));
        }
        Ok(self.controlling(pairs))
    }

    /// Checks every field.
    pub fn validate(&self) -> Result<(), BvpError> {
        if !(1..=7).contains(&self.k) {
            return Err(invalid("k", self.k as f64, "1 <= k <= 7"));
        }
        for (name, v) in [("atol", self.atol), ("rtol", self.rtol)] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(invalid(name, v, "finite and >= 0"));
            }
        }
        if self.atol == 0.0 && self.rtol == 0.0 {
            return Err(invalid("atol + rtol", 0.0, "> 0"));
        }
        if self.rtol > 0.0 && self.rtol < 1e-14 {
            return Err(invalid(
                "rtol",
                self.rtol,
                "0 or >= 1e-14 (double precision)",
            ));
        }
        if self.rtol >= 1.0 {
            return Err(invalid("rtol", self.rtol, "< 1"));
        }
        if self.initial_intervals == 0 {
            return Err(invalid("initial_intervals", 0.0, ">= 1"));
        }
        if self.max_intervals < 2 {
            return Err(invalid("max_intervals", self.max_intervals as f64, ">= 2"));
        }
        if self.max_newton == 0 {
            return Err(invalid("max_newton", 0.0, ">= 1"));
        }
        if self.pseudo_transient_steps > 100_000 {
            return Err(invalid(
                "pseudo_transient_steps",
                self.pseudo_transient_steps as f64,
                "<= 100000",
            ));
        }
        if self.max_mesh_iterations == 0 {
            return Err(invalid("max_mesh_iterations", 0.0, ">= 1"));
        }
        if !(self.min_damping > 0.0 && self.min_damping <= 1.0) {
            return Err(invalid(
                "min_damping",
                self.min_damping,
                "0 < min_damping <= 1",
            ));
        }
        if self.max_condition_estimate.is_nan() || self.max_condition_estimate <= 1.0 {
            return Err(invalid(
                "max_condition_estimate",
                self.max_condition_estimate,
                "> 1",
            ));
        }
        Ok(())
    }
}

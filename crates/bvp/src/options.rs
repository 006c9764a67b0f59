//! Solver settings, a plain struct with validated setters.

use crate::error::BvpError;

/// Settings of [`solve`](crate::solve). Defaults (from [`SolverOptions::default`]):
///
/// | field | default | meaning |
/// |---|---|---|
/// | `k` | 5 | Gauss points per subinterval (1..=7) |
/// | `atol`, `rtol` | 1e-8, 1e-8 | accept when the estimated error of every `u_i^(j)`, `j < m_i`, is below `atol + rtol |u_i^(j)|` |
/// | `initial_intervals` | 4 | subintervals per region of the default starting mesh |
/// | `max_intervals` | 20_000 | limit on the total number of subintervals (of the finer of the two meshes) |
/// | `max_newton` | 50 | Newton iterations per mesh |
/// | `max_mesh_iterations` | 40 | mesh selections |
/// | `ill_conditioned` | 1e14 | condition estimates above this are reported as a singular system |
/// | `linear_solver` | `Banded` | how the condensed global system is factored |
/// | `controlled` | `None` | which `(component, derivative)` pairs the tolerance controls (COLNEW's `ltol`); `None`: all `u_i^(j)`, `j < m_i` |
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
    /// Limit on the total number of subintervals.
    pub max_intervals: usize,
    /// Newton iterations allowed per mesh.
    pub max_newton: usize,
    /// Mesh selections allowed.
    pub max_mesh_iterations: usize,
    /// Condition estimates above this make the solve fail with a singular-system error.
    pub ill_conditioned: f64,
    /// How the condensed global system is factored.
    pub linear_solver: LinearSolver,
    /// The `(component, derivative)` pairs whose estimated error must meet the tolerance
    /// (each derivative below the component's order); `None` controls every one.
    pub controlled: Option<Vec<(usize, usize)>>,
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
            max_mesh_iterations: 40,
            ill_conditioned: 1e14,
            linear_solver: LinearSolver::Banded,
            controlled: None,
        }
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

    /// `k` Gauss points per subinterval.
    pub fn with_k(mut self, k: usize) -> Result<Self, BvpError> {
        self.k = k;
        self.validate()?;
        Ok(self)
    }

    /// Control the error of these `(component, derivative)` pairs only.
    pub fn controlling(mut self, pairs: Vec<(usize, usize)>) -> Self {
        self.controlled = Some(pairs);
        self
    }

    /// Checks every field.
    pub fn validate(&self) -> Result<(), BvpError> {
        if !(1..=7).contains(&self.k) {
            return Err(BvpError::InvalidInput {
                name: "k",
                value: self.k as f64,
                constraint: "1 <= k <= 7",
            });
        }
        for (name, v) in [("atol", self.atol), ("rtol", self.rtol)] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(BvpError::InvalidInput {
                    name,
                    value: v,
                    constraint: "finite and >= 0",
                });
            }
        }
        if self.atol == 0.0 && self.rtol == 0.0 {
            return Err(BvpError::InvalidInput {
                name: "atol + rtol",
                value: 0.0,
                constraint: "> 0",
            });
        }
        if self.rtol > 0.0 && self.rtol < 1e-14 {
            return Err(BvpError::InvalidInput {
                name: "rtol",
                value: self.rtol,
                constraint: "0 or >= 1e-14 (double precision)",
            });
        }
        if self.initial_intervals == 0 {
            return Err(BvpError::InvalidInput {
                name: "initial_intervals",
                value: 0.0,
                constraint: ">= 1",
            });
        }
        if self.max_intervals < 2 {
            return Err(BvpError::InvalidInput {
                name: "max_intervals",
                value: self.max_intervals as f64,
                constraint: ">= 2",
            });
        }
        if self.max_newton == 0 || self.max_mesh_iterations == 0 {
            return Err(BvpError::InvalidInput {
                name: "max_newton / max_mesh_iterations",
                value: 0.0,
                constraint: ">= 1",
            });
        }
        if self.ill_conditioned.is_nan() || self.ill_conditioned <= 1.0 {
            return Err(BvpError::InvalidInput {
                name: "ill_conditioned",
                value: self.ill_conditioned,
                constraint: "> 1",
            });
        }
        Ok(())
    }
}

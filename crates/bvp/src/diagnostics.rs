//! What a solve reports besides the solution.

/// Diagnostics of a converged solve, serialisable with serde.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Diagnostics {
    /// Gauss points per subinterval.
    pub k: usize,
    /// Subintervals of the final (fine) mesh.
    pub intervals: usize,
    /// Subintervals per region.
    pub intervals_per_region: Vec<usize>,
    /// Largest estimated error scaled by `atol + rtol |u|` (below 1 means within tolerance).
    pub scaled_error_estimate: f64,
    /// Largest absolute error estimate, per component and derivative `j < m_i`.
    pub error_estimate: Vec<Vec<f64>>,
    /// Max-norm of the collocation, continuity and condition residuals at the solution.
    pub residual: f64,
    /// Newton iterations over all meshes.
    pub newton_iterations: usize,
    /// Mesh selections made (each solves on a mesh and on its halving).
    pub mesh_iterations: usize,
    /// 1-norm condition estimate of the final condensed collocation system.
    pub condition_estimate: f64,
    /// Wall time of the whole solve.
    pub solve_seconds: f64,
    /// Tolerances in force.
    pub atol: f64,
    /// Tolerances in force.
    pub rtol: f64,
}

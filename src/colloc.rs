//! The collocation routes behind `ringstiff solve --method colloc-dodge | colloc-ring |
//! colloc-coupled`: the boundary-value formulations of `formulations` solved by `bvp`.
//!
//! | method | formulation |
//! |---|---|
//! | `colloc-dodge` | Eq. 6 with the Dodge closure (13a-f + modal conditions): reproduces Eq. 15 |
//! | `colloc-ring` | Eq. 6, six jumps at the load and periodicity: the complete ring |
//! | `colloc-coupled` | Eq. 5 (`z`, `psi`), jumps and periodicity: the complete ring, also at rest |
//!
//! `--half-ring` solves the complete-ring routes on `[0, pi]` by symmetry; `--tol` and `--k` set
//! the solver's tolerance (relative to the deflection, see `formulations`) and Gauss
//! points. The roots reported for every collocation route are the companion-matrix eigensolver's
//! (`formulations::Modes`), not the cubic formula's, when the cubic is subcritical.

use analytic::CubicRoots;
use formulations::{
    nearest_resonance, solve_route, FormulationError, Geometry, Modes, Route,
    RouteOptions as SolverSettings,
};
use num_complex::Complex64;
use serde::Serialize;
use shell::Coefficients;

/// The collocation solver's report, flattened into the route's `diagnostics`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CollocationDiagnostics {
    /// `two-region` (`[-pi, 0, pi]`) or `half-ring` (`[0, pi]`).
    pub geometry: Geometry,
    /// Gauss points per subinterval.
    pub k: usize,
    /// The route's tolerance (`--tol`).
    pub tol: f64,
    /// The solver's absolute tolerance (`tol` times the deflection scale).
    pub atol: f64,
    /// The solver's relative tolerance (`tol`).
    pub rtol: f64,
    /// Subintervals of the final mesh.
    pub intervals: usize,
    /// Subintervals per region.
    pub intervals_per_region: Vec<usize>,
    /// Largest estimated error scaled by `atol + rtol |u|` (below 1 is within tolerance).
    pub scaled_error_estimate: f64,
    /// Largest estimated absolute error of `z`.
    pub error_estimate_z: f64,
    /// Largest estimated absolute error per component and derivative.
    pub error_estimate: Vec<Vec<f64>>,
    /// Residual of the collocation and condition equations at the solution.
    pub residual: f64,
    /// Newton iterations (one per mesh for these linear problems).
    pub newton_iterations: usize,
    /// Mesh selections.
    pub mesh_iterations: usize,
    /// 1-norm condition estimate of the collocation system (large near a resonance).
    pub condition_estimate: f64,
    /// The solver's own time for the solve (seconds, this repeat).
    pub bvp_seconds: f64,
    /// The wavenumber `n` with the smallest `|D(n)|`.
    pub nearest_mode: u32,
    /// `D(n)/A2` there.
    pub relative_modal_stiffness: f64,
    /// The gauge parameter of the two-region coupled route (zero to solver tolerance).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gauge_parameter: Option<f64>,
}

/// What a collocation route gives back to `run_route`.
#[derive(Debug, Clone, PartialEq)]
pub struct CollocOutcome {
    /// `z` at the angles.
    pub z: Vec<f64>,
    /// `psi` at the angles.
    pub psi: Vec<f64>,
    /// The integral of `z` around the ring.
    pub integral_of_z: f64,
    /// The closure gap by `Coefficients::closure_gap`.
    pub closure_gap: f64,
    /// `psi(pi) - psi(-pi)` directly.
    pub psi_jump: f64,
    /// The eigensolver's roots in the cubic's notation, when subcritical.
    pub roots: Option<CubicRoots>,
    /// The solver's report.
    pub diagnostics: CollocationDiagnostics,
}

/// Solves `route` on the given geometry at tolerance `tol` with `k` Gauss points and evaluates
/// it at `thetas`.
///
/// # Errors
/// [`FormulationError`] from the route (regime, singular system, solver failure, bad option).
pub fn run(
    route: Route,
    c: &Coefficients,
    thetas: &[f64],
    half_ring: bool,
    tol: f64,
    k: usize,
) -> Result<CollocOutcome, FormulationError> {
    let settings = SolverSettings {
        tol,
        k,
        ..SolverSettings::default()
    };
    let geometry = if half_ring {
        Geometry::HalfRing
    } else {
        Geometry::TwoRegion
    };
    let s = solve_route(c, route, geometry, &settings)?;
    let modes = match s.modes() {
        Some(m) => Some(m.clone()),
        None => Modes::new(c).ok(),
    };
    let d = s.diagnostics();
    let (nearest_mode, relative_modal_stiffness) = nearest_resonance(c);
    Ok(CollocOutcome {
        z: thetas.iter().map(|&t| s.z(t)).collect(),
        psi: thetas.iter().map(|&t| s.psi(t)).collect(),
        integral_of_z: s.integral_of_z(),
        closure_gap: s.closure_gap(),
        psi_jump: s.psi_jump(),
        roots: modes.as_ref().map(cubic_roots),
        diagnostics: CollocationDiagnostics {
            geometry,
            k: d.k,
            tol,
            atol: d.atol,
            rtol: d.rtol,
            intervals: d.intervals,
            intervals_per_region: d.intervals_per_region.clone(),
            scaled_error_estimate: d.scaled_error_estimate,
            error_estimate_z: d
                .error_estimate
                .first()
                .and_then(|e| e.first())
                .copied()
                .unwrap_or(0.0),
            error_estimate: d.error_estimate.clone(),
            residual: d.residual,
            newton_iterations: d.newton_iterations,
            mesh_iterations: d.mesh_iterations,
            condition_estimate: d.condition_estimate,
            bvp_seconds: d.solve_seconds,
            nearest_mode,
            relative_modal_stiffness,
            gauge_parameter: s.solution().parameters().first().copied(),
        },
    })
}

/// The eigensolver's roots in the notation of Eq. 15: `Q1 = -b1^2`, `Q2 = (a2 + i b2)^2`.
fn cubic_roots(m: &Modes) -> CubicRoots {
    let q = Complex64::new(m.a2(), m.b2());
    CubicRoots {
        q1: -m.b1() * m.b1(),
        q2: q * q,
        b1: m.b1(),
        a2: m.a2(),
        b2: m.b2(),
    }
}

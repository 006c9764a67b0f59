//! The typed error of the collocation routes.

use bvp::BvpError;
use shell::{Method, Regime};

/// Why a collocation route could not give an answer. Never a NaN: every input outside a route's
/// range, and every failure of the solver, gives one of these.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum FormulationError {
    /// `Omega = 0` (`wbar^2 = 0`): `H3 = H4 = 0`, so Eq. 6 no longer fixes the uniform mode
    /// `z = const` and the sixth-order problem is singular. The coupled Eq. 5 route is regular
    /// there.
    #[error(
        "{method}: Omega = 0 (wbar^2 = 0) makes Eq. 6 singular (H3 = 0: the uniform mode z = \
         const is free); use the coupled Eq. 5 route (colloc-coupled) for the ring at rest"
    )]
    Static {
        /// The method that refused.
        method: Method,
    },
    /// The Dodge closure needs the subcritical roots (an imaginary pair `+-i b1` and two complex
    /// pairs off the imaginary axis); at or past the critical speed they do not exist.
    #[error(
        "{method}: wbar^2 = {wbar2:e} is at or past the ring's first critical speed \
         (wbar_c^2 = {critical_wbar2:e}; the cubic, Eq. 10, is {regime}); the Dodge closure needs modes that grow and decay away from the load"
    )]
    NotSubcritical {
        /// The method that refused.
        method: Method,
        /// The classification found.
        regime: Regime,
        /// The discriminant of the cubic at this speed.
        discriminant: f64,
        /// The speed group `wbar^2`.
        wbar2: f64,
        /// The ring's first critical `wbar^2` (`docs/MATH.md` section 3.2).
        critical_wbar2: f64,
    },
    /// The companion-matrix eigensolver failed.
    #[error("colloc-dodge: the eigensolver of the 6x6 companion matrix failed: {reason}")]
    Eigen {
        /// faer's report.
        reason: String,
    },
    /// The boundary-value problem is singular or too ill-conditioned to trust at these data:
    /// the ring is at (or numerically at) a modal resonance `D(n) = 0` or the critical speed.
    #[error(
        "{method}: the boundary-value problem is singular at these data (condition estimate \
         {condition_estimate:e} on {intervals} subintervals); nearest modal resonance: n = \
         {nearest_mode}, relative modal stiffness D(n)/A2 = {relative_modal_stiffness:e}"
    )]
    Singular {
        /// The method that failed.
        method: Method,
        /// The solver's condition estimate (infinite for an exactly zero pivot).
        condition_estimate: f64,
        /// Mesh size when the singularity was detected.
        intervals: usize,
        /// The wavenumber `n` with the smallest `|D(n)|` (docs/MATH.md section 6), `n <= 256`.
        nearest_mode: u32,
        /// `D(n) / A2` at that wavenumber.
        relative_modal_stiffness: f64,
    },
    /// The solver failed (its error estimate did not come down, or Newton diverged) at a speed
    /// where the complete ring is within `1e-4` (relative to `A2`) of a modal resonance
    /// `D(n) = 0` (docs/MATH.md section 6): the answer is dominated by rounding there.
    #[error(
        "{method}: the ring is at a modal resonance (D({nearest_mode})/A2 = \
         {relative_modal_stiffness:e}); the boundary-value problem is numerically singular \
         ({source})"
    )]
    Resonance {
        /// The method that failed.
        method: Method,
        /// The wavenumber `n` with the smallest `|D(n)|`.
        nearest_mode: u32,
        /// `D(n) / A2` there.
        relative_modal_stiffness: f64,
        /// The solver's error.
        #[source]
        source: BvpError,
    },
    /// The solver refined the mesh up to its limit without meeting the tolerance.
    #[error("{method}: {}", mesh_limit_text(*max_intervals, *intervals, *best_error))]
    MeshLimit {
        /// The method that failed.
        method: Method,
        /// The limit in force.
        max_intervals: usize,
        /// Subintervals of the best mesh.
        intervals: usize,
        /// The best scaled error estimate reached.
        best_error: f64,
    },
    /// Any other failure of the solver (Newton divergence, options out of range, ...).
    #[error("{method}: {source}")]
    Solver {
        /// The method that failed.
        method: Method,
        /// The solver's error.
        #[source]
        source: BvpError,
    },
    /// The requested tolerance is not finite and positive, or `k` is out of range.
    #[error("{name} = {}: {constraint}", shell::units::show(*value))]
    InvalidOption {
        /// The option's name.
        name: &'static str,
        /// The value given.
        value: f64,
        /// The constraint it breaks.
        constraint: &'static str,
    },
    /// The route has no form on this geometry (the Dodge closure is stated on two regions).
    #[error("{method}: {reason}")]
    UnsupportedGeometry {
        /// The method.
        method: Method,
        /// Why.
        reason: &'static str,
    },
    /// The solver returned, but a derived quantity came out non-finite.
    #[error("{method}: {quantity} is not finite ({value})")]
    NonFinite {
        /// The method.
        method: Method,
        /// Which quantity.
        quantity: &'static str,
        /// The value found.
        value: f64,
    },
}

/// The text of [`FormulationError::MeshLimit`]: what happened and what to change.
fn mesh_limit_text(max_intervals: usize, intervals: usize, best_error: f64) -> String {
    if intervals == 0 || !best_error.is_finite() {
        format!(
            "the mesh limit of {max_intervals} subintervals is below the solver's first mesh; \
             raise it with --max-intervals"
        )
    } else {
        format!(
            "the tolerance was not met within the mesh limit of {max_intervals} subintervals \
             (the best mesh tried, {intervals} subintervals, had a scaled error estimate of \
             {best_error:.3e}, where 1 means at tolerance); raise the limit with \
             --max-intervals, or loosen --tol"
        )
    }
}

//! # The ring as boundary-value problems for the `bvp` collocation solver
//!
//! Dodge checked Eq. 15 against a numerical solution of the sixth-order equation set. Here that
//! check becomes a family of collocation routes, each a [`bvp::Problem`] built from the
//! [`Coefficients`], solved to a tolerance and compared (in the root package's tests) with the
//! closed forms of the `analytic` crate:
//!
//! | [`Route`] | equations | conditions | answer |
//! |---|---|---|---|
//! | [`Route::DodgeClosure`] | Eq. 6 on `(-pi, 0)`, `(0, pi)` | 13a-f + modal closure ([`dodge::conditions`]) | Eq. 15 |
//! | [`Route::CompleteRing`] | Eq. 6 | six jumps at the load + periodicity ([`complete_ring`]) | the single-valued ring |
//! | [`Route::Coupled`] | Eq. 5, orders (4, 2) | four jumps of `z`, two of `psi`, periodicity, gauge ([`coupled`]) | the single-valued ring, also at `Omega = 0` |
//!
//! The complete-ring routes also come as the even half ring `[0, pi]` ([`Geometry::HalfRing`]).
//!
//! ## Scaling
//! The Eq. 6 routes solve in the stretched angle `x = L theta1`, `L = `[`eq6_scale`] (3.4 for the
//! paper's model), which balances the six state components; [`RingSolution`] converts back.
//!
//! ## Tolerance
//! [`RouteOptions::tol`] is passed to the solver as `rtol = tol` and `atol = tol * s`, where
//! `s = (|P*|/pi) (1/|A2| + 2 sum_{n=1}^{64} 1/|D(n)|)` bounds the amplitude of the Fourier
//! series of `z - z_p` ([`deflection_scale`]), i.e. the size of the load's deflection. The solver
//! accepts when the estimated error of every `z^(j)`, `j < 6` (and `psi`, `psi'`), is below
//! `atol + rtol |z^(j)|`: the higher derivatives are hundreds of times larger than `z` and are
//! held mainly by `rtol`, `z` itself by `atol`, so the error of `z` is about `tol` relative to
//! its largest value. The agreement measure used in the tests is
//! `max_theta |z_a - z_b| / max_theta |z_b|`.
//!
//! ## Regimes
//! - `Omega = 0`: the Eq. 6 routes return [`FormulationError::Static`] (Eq. 6 does not fix the
//!   uniform mode); use [`Route::Coupled`].
//! - At or past the critical speed the Dodge closure returns
//!   [`FormulationError::NotSubcritical`]; the complete-ring routes still solve.
//! - Near a modal resonance `D(n) = 0` or the critical speed, every answer carries the solver's
//!   condition estimate and the nearest resonance; where the collocation system is singular (or
//!   its condition estimate exceeds the solver's limit) the route returns
//!   [`FormulationError::Singular`]; where the solver fails within [`RESONANCE_WINDOW`] of a
//!   resonance, [`FormulationError::Resonance`]. No route returns NaN.
//!
//! ## Example
//! ```
//! use formulations::{solve_route, Geometry, Route, RouteOptions};
//! use shell::{Coefficients, Groups};
//!
//! let c = Coefficients::new(&Groups::new(3.121e-5, 4.068e-5, 0.04146, -1.0)?);
//! let opts = RouteOptions::default();
//! let ring = solve_route(&c, Route::CompleteRing, Geometry::HalfRing, &opts)?;
//! let coupled = solve_route(&c, Route::Coupled, Geometry::TwoRegion, &opts)?;
//! let dodge = solve_route(&c, Route::DodgeClosure, Geometry::TwoRegion, &opts)?;
//! // Public case 1 (40-digit reference): the complete ring and Eq. 15 at the load.
//! assert!((ring.z(0.0) + 0.0030143207106972879).abs() < 1e-12);
//! assert!((coupled.z(0.0) - ring.z(0.0)).abs() < 1e-12);
//! assert!((dodge.z(0.0) + 0.0032272215125287003).abs() < 1e-12);
//! // psi closes around the ring for the complete ring, not for Eq. 15 (MATH.md section 7).
//! assert!(ring.closure_gap().abs() < 1e-9 && dodge.closure_gap().abs() > 1e-3);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! ## References
//! Dodge (1965), Eqs. 5, 6-10, 13a-f, 14, 15; MATH.md sections 3-7.

pub mod complete_ring;
pub mod coupled;
pub mod dodge;
mod error;
mod modes;
mod solution;

pub use complete_ring::{eq6_scale, Eq6};
pub use coupled::Eq5;
pub use error::FormulationError;
pub use modes::Modes;
pub use solution::{Physical, RingSolution, RouteReport};

use bvp::{solve, BvpError, Domain, Problem, Singularity, SolverOptions};
use serde::Serialize;
use shell::Coefficients;
use shell::Regime;
use std::f64::consts::PI;

/// Which boundary-value problem to solve.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
#[non_exhaustive]
pub enum Route {
    /// Eq. 6 with the Dodge closure (13a-f and the modal conditions): reproduces Eq. 15.
    DodgeClosure,
    /// Eq. 6 with the six jumps at the load and periodicity: the single-valued ring.
    CompleteRing,
    /// The coupled Eq. 5 (`z` and `psi`): the single-valued ring, regular at `Omega = 0`.
    Coupled,
}

impl Route {
    /// The command-line name: `colloc-dodge`, `colloc-ring`, `colloc-coupled`.
    pub fn name(self) -> &'static str {
        match self {
            Route::DodgeClosure => "colloc-dodge",
            Route::CompleteRing => "colloc-ring",
            Route::Coupled => "colloc-coupled",
        }
    }
}

/// On which domain.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
#[non_exhaustive]
pub enum Geometry {
    /// `[-pi, 0, pi]`: two regions meeting at the load.
    TwoRegion,
    /// `[0, pi]`, using the symmetry of the radial load (`z` even, `psi` odd).
    HalfRing,
}

/// Settings of a route: the tolerance and the number of Gauss points.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RouteOptions {
    /// Relative tolerance on `z` (see the module documentation); default `1e-10`.
    pub tol: f64,
    /// Gauss points per subinterval, `1..=7`; default 7, the fastest at the default tolerance
    /// in `cargo bench --bench routes` (the sixth-order problems favour high k).
    pub k: usize,
    /// Limit on the solver's subintervals; default 20 000.
    pub max_intervals: usize,
}

impl Default for RouteOptions {
    fn default() -> Self {
        Self {
            tol: 1e-10,
            k: 7,
            max_intervals: 20_000,
        }
    }
}

impl RouteOptions {
    /// Default options at tolerance `tol`.
    ///
    /// # Errors
    /// [`FormulationError::InvalidOption`] unless `1e-14 <= tol < 1`.
    pub fn with_tolerance(tol: f64) -> Result<Self, FormulationError> {
        let o = Self {
            tol,
            ..Self::default()
        };
        o.validate()?;
        Ok(o)
    }

    /// Checks the fields.
    ///
    /// # Errors
    /// [`FormulationError::InvalidOption`] naming the bad field.
    pub fn validate(&self) -> Result<(), FormulationError> {
        if !(self.tol >= 1e-14 && self.tol < 1.0) {
            return Err(FormulationError::InvalidOption {
                name: "tol",
                value: self.tol,
                constraint: "1e-14 <= tol < 1",
            });
        }
        if !(1..=7).contains(&self.k) {
            return Err(FormulationError::InvalidOption {
                name: "k",
                value: self.k as f64,
                constraint: "1 <= k <= 7",
            });
        }
        if self.max_intervals < 2 {
            return Err(FormulationError::InvalidOption {
                name: "max_intervals",
                value: self.max_intervals as f64,
                constraint: ">= 2",
            });
        }
        Ok(())
    }

    /// The solver's options for `route` on coefficients `c`: `rtol = tol`, `atol = tol * s` with
    /// `s = `[`deflection_scale`]`(c)`, controlling the error of the answers only: `z`, and on the
    /// coupled route also `psi` (like COLNEW's `ltol`); the higher derivatives are then as accurate
    /// as `z`'s accuracy requires.
    pub fn solver_options(&self, c: &Coefficients, route: Route) -> SolverOptions {
        let controlled = if route == Route::Coupled {
            vec![(0, 0), (1, 0)]
        } else {
            vec![(0, 0)]
        };
        SolverOptions {
            k: self.k,
            atol: self.tol * deflection_scale(c).max(f64::MIN_POSITIVE),
            rtol: self.tol,
            max_intervals: self.max_intervals,
            ..SolverOptions::default()
        }
        .controlling(controlled)
    }
}

/// A bound on the amplitude of `z - z_p`, `(|P*|/pi) (1/|A2| + 2 sum_{n=1}^{64} 1/|D(n)|)`, from
/// the Fourier series of the complete ring (MATH.md section 6) without cancellation; used only to
/// scale the absolute tolerance. Zero for `P* = 0`.
pub fn deflection_scale(c: &Coefficients) -> f64 {
    let mut sum = 1.0 / c.a2.abs();
    for n in 1..=64 {
        let d = c.modal_stiffness(n as f64).abs();
        if d > 0.0 && d.is_finite() {
            sum += 2.0 / d;
        }
    }
    let s = c.pstar.abs() / PI * sum;
    if s.is_finite() {
        s
    } else {
        f64::MAX
    }
}

/// The wavenumber `n <= 256` with the smallest `|D(n)|` (MATH.md section 6) and `D(n) / A2`.
pub fn nearest_resonance(c: &Coefficients) -> (u32, f64) {
    (0..=256u32)
        .map(|n| (n, c.modal_stiffness(f64::from(n)) / c.a2))
        .filter(|(_, d)| d.is_finite())
        .min_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
        .unwrap_or((0, 1.0))
}

/// Solves one route.
///
/// # Errors
/// [`FormulationError::Static`] for the Eq. 6 routes at `Omega = 0`;
/// [`FormulationError::NotSubcritical`] for the Dodge closure at or past the critical speed, and
/// [`FormulationError::UnsupportedGeometry`] for it on the half ring (it is stated on two regions);
/// [`FormulationError::Singular`] where the collocation system is singular;
/// [`FormulationError::Solver`] for any other solver failure.
pub fn solve_route(
    c: &Coefficients,
    route: Route,
    geometry: Geometry,
    options: &RouteOptions,
) -> Result<RingSolution, FormulationError> {
    options.validate()?;
    let name = route.name();
    if route != Route::Coupled && c.regime() == Regime::Static {
        return Err(FormulationError::Static { route: name });
    }
    let opts = options.solver_options(c, route);
    let fail = |e: BvpError| map_error(c, name, e);
    // The Eq. 6 routes work in the stretched angle x = L theta1 (complete_ring::eq6_scale).
    let l = if route == Route::Coupled {
        1.0
    } else {
        eq6_scale(c)
    };
    let two = || Domain::new(vec![-PI * l, 0.0, PI * l]);
    let half = || Domain::interval(0.0, PI * l);
    let mut modes = None;
    let solution = match (route, geometry) {
        (Route::DodgeClosure, Geometry::TwoRegion) => {
            let m = Modes::new(c)?;
            let bc = dodge::conditions(c, &m, l);
            modes = Some(m);
            let problem =
                Problem::new(Eq6::with_scale(c, l), bc, two().map_err(fail)?).map_err(fail)?;
            solve(&problem, &opts).map_err(fail)?
        }
        (Route::DodgeClosure, _) => {
            return Err(FormulationError::UnsupportedGeometry {
                route: name,
                reason: "the Dodge closure is stated on the two regions (-pi, 0) and (0, pi); \
                         it has no half-ring form (drop --half-ring)",
            })
        }
        (Route::CompleteRing, Geometry::TwoRegion) => {
            let bc = complete_ring::two_region_conditions(c, l);
            let problem =
                Problem::new(Eq6::with_scale(c, l), bc, two().map_err(fail)?).map_err(fail)?;
            solve(&problem, &opts).map_err(fail)?
        }
        (Route::CompleteRing, _) => {
            let bc = complete_ring::half_ring_conditions(c, l);
            let problem =
                Problem::new(Eq6::with_scale(c, l), bc, half().map_err(fail)?).map_err(fail)?;
            solve(&problem, &opts).map_err(fail)?
        }
        (Route::Coupled, Geometry::TwoRegion) => {
            let bc = coupled::two_region_conditions(c);
            let problem =
                Problem::new(Eq5::with_gauge(c), bc, two().map_err(fail)?).map_err(fail)?;
            solve(&problem, &opts).map_err(fail)?
        }
        (Route::Coupled, _) => {
            let bc = coupled::half_ring_conditions(c);
            let problem = Problem::new(Eq5::new(c), bc, half().map_err(fail)?).map_err(fail)?;
            solve(&problem, &opts).map_err(fail)?
        }
    };
    RingSolution::new(*c, route, geometry, l, solution, modes)
}

/// A solver failure within `|D(n)| / A2 < RESONANCE_WINDOW` of a modal resonance is reported as
/// [`FormulationError::Resonance`].
pub const RESONANCE_WINDOW: f64 = 1e-4;

fn map_error(c: &Coefficients, route: &'static str, e: BvpError) -> FormulationError {
    match e {
        BvpError::SingularSystem { kind, intervals } => {
            let condition_estimate = match kind {
                Singularity::IllConditioned { condition_estimate } => condition_estimate,
                _ => f64::INFINITY,
            };
            let (nearest_mode, relative_modal_stiffness) = nearest_resonance(c);
            FormulationError::Singular {
                route,
                condition_estimate,
                intervals,
                nearest_mode,
                relative_modal_stiffness,
            }
        }
        source @ (BvpError::MeshLimit { .. } | BvpError::NewtonDiverged { .. }) => {
            let (nearest_mode, relative_modal_stiffness) = nearest_resonance(c);
            if relative_modal_stiffness.abs() < RESONANCE_WINDOW {
                FormulationError::Resonance {
                    route,
                    nearest_mode,
                    relative_modal_stiffness,
                    source,
                }
            } else {
                FormulationError::Solver { route, source }
            }
        }
        source => FormulationError::Solver { route, source },
    }
}

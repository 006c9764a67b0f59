//! The solution routes behind `ringstiff solve --method`: one enum, one entry point, one result
//! type. Later routes (collocation) add variants, options and diagnostics fields.

use analytic::{AnalyticError, CubicRoots, Eq15, RingClosed, RingSeries};
use serde::Serialize;
use shell::{Coefficients, Groups, Regime};
use std::time::Instant;

/// A way of solving the ring.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, clap::ValueEnum)]
#[serde(rename_all = "kebab-case")]
#[non_exhaustive]
pub enum Method {
    /// Eq. 15 as published (Dodge closure).
    Eq15,
    /// The complete (single-valued) ring, closed form.
    RingClosed,
    /// The complete ring, Fourier series of the coupled system.
    RingSeries,
    /// Collocation of Eq. 6 with the Dodge closure (reproduces Eq. 15).
    CollocDodge,
    /// Collocation of Eq. 6 with the six jumps and periodicity (the complete ring).
    CollocRing,
    /// Collocation of the coupled Eq. 5 (the complete ring, also at rest).
    CollocCoupled,
}

impl Method {
    /// The name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            Method::Eq15 => "eq15",
            Method::RingClosed => "ring-closed",
            Method::RingSeries => "ring-series",
            Method::CollocDodge => "colloc-dodge",
            Method::CollocRing => "colloc-ring",
            Method::CollocCoupled => "colloc-coupled",
        }
    }

    /// A one-line description for tables.
    pub fn describe(self) -> &'static str {
        match self {
            Method::Eq15 => "Eq. 15 as published (Dodge closure)",
            Method::RingClosed => "complete ring, closed form",
            Method::RingSeries => "complete ring, Fourier series of Eq. 5a",
            Method::CollocDodge => "collocation of Eq. 6, Dodge closure (Eq. 15)",
            Method::CollocRing => "complete ring, collocation of Eq. 6",
            Method::CollocCoupled => "complete ring, collocation of the coupled Eq. 5",
        }
    }

    /// The boundary-value formulation of a collocation method.
    pub fn collocation_route(self) -> Option<formulations::Route> {
        use formulations::Route;
        match self {
            Method::CollocDodge => Some(Route::DodgeClosure),
            Method::CollocRing => Some(Route::CompleteRing),
            Method::CollocCoupled => Some(Route::Coupled),
            _ => None,
        }
    }
}

/// Settings shared by the routes (a plain struct; later routes add mesh tolerances).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RouteOptions {
    /// Truncation tolerance of `ring-series`, relative to the load-point deflection scale
    /// ([`RingSeries::deflection_scale`]). Default `1e-15`.
    pub series_rel_tol: f64,
    /// Collocation routes: solve the complete ring on the half ring `[0, pi]`. Default `false`.
    pub half_ring: bool,
    /// Collocation routes: tolerance, relative to the deflection. Default `1e-10`.
    pub tol: f64,
    /// Collocation routes: Gauss points per subinterval. Default 7.
    pub k: usize,
}

impl Default for RouteOptions {
    fn default() -> Self {
        Self {
            series_rel_tol: 1e-15,
            half_ring: false,
            tol: 1e-10,
            k: 7,
        }
    }
}

/// The roots of the cubic (Eq. 10), when subcritical.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RootsReport {
    /// `Q1 = -b1^2`.
    pub q1: f64,
    /// `Re Q2`.
    pub q2_re: f64,
    /// `Im Q2 > 0`.
    pub q2_im: f64,
    /// `b1`.
    pub b1: f64,
    /// `a2`.
    pub a2: f64,
    /// `b2`.
    pub b2: f64,
}

impl From<&CubicRoots> for RootsReport {
    fn from(r: &CubicRoots) -> Self {
        Self {
            q1: r.q1,
            q2_re: r.q2.re,
            q2_im: r.q2.im,
            b1: r.b1,
            a2: r.a2,
            b2: r.b2,
        }
    }
}

/// How the solve went.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct Diagnostics {
    /// Wall time of the solve (construction and evaluation), seconds; the CLI reports the median
    /// over its repeats.
    pub solve_seconds: f64,
    /// How many solves the time is the median of.
    pub repeats: u32,
    /// Terms kept by `ring-series`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub series_terms: Option<u64>,
    /// Rigorous truncation bound on `z` (`ring-series`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub truncation_bound_z: Option<f64>,
    /// Rigorous truncation bound on `psi` (`ring-series`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub truncation_bound_psi: Option<f64>,
    /// The collocation solver's report (mesh, error estimate, iterations), collocation routes.
    #[serde(flatten, skip_serializing_if = "Option::is_none")]
    pub collocation: Option<crate::colloc::CollocationDiagnostics>,
}

/// The answer of a route at the requested angles.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RouteResult {
    /// The route.
    pub method: Method,
    /// The regime of the cubic.
    pub regime: Regime,
    /// Dimensionless radial displacement `z = w/a0` at each angle.
    pub z: Vec<f64>,
    /// Dimensionless tangential displacement `psi = v/a0`, where the route gives it.
    pub psi: Option<Vec<f64>>,
    /// `z_p = A4/A2`.
    pub z_particular: f64,
    /// The roots of the cubic, when subcritical.
    pub roots: Option<RootsReport>,
    /// The integral of `z` around the ring.
    pub integral_of_z: f64,
    /// The tangential closure gap (integral of `psi'` around the ring, MATH.md section 7).
    pub closure_gap: f64,
    /// `psi(pi) - psi(-pi)` taken directly from the solution (collocation routes).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub psi_jump: Option<f64>,
    /// How the solve went.
    pub diagnostics: Diagnostics,
}

/// Why a route failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum RouteError {
    /// The closed form or series refused the input.
    #[error(transparent)]
    Analytic(#[from] AnalyticError),
    /// A collocation route failed (regime, singular system, solver).
    #[error(transparent)]
    Formulation(#[from] formulations::FormulationError),
    /// An angle is not finite.
    #[error("theta[{index}] = {value}: must be finite")]
    Theta {
        /// Position in the list.
        index: usize,
        /// The value given.
        value: f64,
    },
    /// A result came out non-finite (never printed).
    #[error("{method}: {quantity} is not finite at these inputs")]
    NonFinite {
        /// The route.
        method: &'static str,
        /// Which result.
        quantity: &'static str,
    },
}

/// Solves the ring for `groups` by `method` at the angles `thetas` (radians from the load).
///
/// # Errors
/// [`RouteError::Theta`] for a non-finite angle, [`RouteError::Analytic`] when the route
/// refuses the input (regime, resonance), [`RouteError::NonFinite`] if any result is not finite.
pub fn run_route(
    method: Method,
    groups: &Groups,
    thetas: &[f64],
    options: &RouteOptions,
) -> Result<RouteResult, RouteError> {
    if let Some((index, &value)) = thetas.iter().enumerate().find(|(_, t)| !t.is_finite()) {
        return Err(RouteError::Theta { index, value });
    }
    let start = Instant::now();
    let c = Coefficients::new(groups);
    let mut diagnostics = Diagnostics {
        repeats: 1,
        ..Diagnostics::default()
    };
    let mut psi_jump = None;
    let (z, psi, integral_of_z, closure_gap, roots) = match method {
        Method::Eq15 => {
            let e = Eq15::new(&c)?;
            let z = thetas.iter().map(|t| e.z(*t)).collect();
            (
                z,
                None,
                e.integral_of_z(),
                e.closure_gap(),
                Some(*e.roots()),
            )
        }
        Method::RingClosed => {
            let r = RingClosed::new(&c)?;
            let z = thetas.iter().map(|t| r.z(*t)).collect();
            let psi = thetas.iter().map(|t| r.psi(*t)).collect();
            (
                z,
                Some(psi),
                r.integral_of_z(),
                r.closure_gap(),
                Some(*r.roots()),
            )
        }
        Method::RingSeries => {
            let s = RingSeries::with_relative_tolerance(&c, options.series_rel_tol)?;
            let (z, psi): (Vec<f64>, Vec<f64>) = thetas.iter().map(|t| s.z_psi(*t)).unzip();
            diagnostics.series_terms = Some(s.terms());
            diagnostics.truncation_bound_z = Some(s.bound_z());
            diagnostics.truncation_bound_psi = Some(s.bound_psi());
            let roots = CubicRoots::new(&c).ok();
            (z, Some(psi), s.integral_of_z(), s.closure_gap(), roots)
        }
        Method::CollocDodge | Method::CollocRing | Method::CollocCoupled => {
            let route = method.collocation_route().expect("a collocation method");
            let o = &options;
            let r = crate::colloc::run(route, &c, thetas, o.half_ring, o.tol, o.k)?;
            psi_jump = Some(r.psi_jump);
            diagnostics.collocation = Some(r.diagnostics);
            (r.z, Some(r.psi), r.integral_of_z, r.closure_gap, r.roots)
        }
    };
    diagnostics.solve_seconds = start.elapsed().as_secs_f64();
    let name = method.name();
    let bad = |quantity| {
        Err(RouteError::NonFinite {
            method: name,
            quantity,
        })
    };
    if !z.iter().all(|v: &f64| v.is_finite()) {
        return bad("z");
    }
    if !psi
        .as_ref()
        .is_none_or(|p: &Vec<f64>| p.iter().all(|v| v.is_finite()))
    {
        return bad("psi");
    }
    if !closure_gap.is_finite() || !integral_of_z.is_finite() {
        return bad("the closure gap");
    }
    Ok(RouteResult {
        method,
        regime: c.regime(),
        z,
        psi,
        z_particular: c.z_particular(),
        roots: roots.as_ref().map(RootsReport::from),
        integral_of_z,
        closure_gap,
        psi_jump,
        diagnostics,
    })
}

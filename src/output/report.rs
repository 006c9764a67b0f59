//! The JSON report of `ringstiff solve`.

use crate::routes::RouteResult;
use serde::Serialize;
use shell::{Coefficients, Groups, InchPound, Ring};

/// The dimensionless groups used.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct GroupsReport {
    /// `alpha^2`.
    pub alpha2: f64,
    /// `wbar^2`.
    pub wbar2: f64,
    /// `kbar`.
    pub kbar: f64,
    /// `P*`.
    pub pstar: f64,
}

impl From<&Groups> for GroupsReport {
    fn from(g: &Groups) -> Self {
        Self {
            alpha2: g.alpha2(),
            wbar2: g.wbar2(),
            kbar: g.kbar(),
            pstar: g.pstar(),
        }
    }
}

/// The ring in both unit systems.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct RingReport {
    /// Inch-pound-second values.
    pub inch_pound: InchPound,
    /// SI values.
    pub si: Ring,
}

/// Physical quantities, present when the input was physical.
#[derive(Debug, Clone, Serialize)]
pub struct PhysicalReport {
    /// The preset started from.
    pub preset: &'static str,
    /// The ring.
    pub ring: RingReport,
    /// Speed, rpm.
    pub rpm: f64,
    /// Speed, rad/s.
    pub rad_per_s: f64,
    /// Load, lb (outward positive).
    pub load_lb: f64,
    /// Load, N.
    pub load_n: f64,
    /// Radial displacement `w = a0 z` at each theta, inches.
    pub w_in: Vec<f64>,
    /// The same in metres.
    pub w_m: Vec<f64>,
    /// Load-point deflection `a0 (z(0) - z_p)` (what the dial gauge, set while running, reads),
    /// inches.
    pub load_point_deflection_in: f64,
    /// The same in metres.
    pub load_point_deflection_m: f64,
    /// Dynamic stiffness `P / w(0)` with `w(0) = a0 (z(0) - z_p)`, lb/in (absent at zero load).
    pub dynamic_stiffness_lb_per_in: Option<f64>,
    /// The same in N/m.
    pub dynamic_stiffness_n_per_m: Option<f64>,
    /// `a0 * closure_gap`: how far the tangential displacement fails to close, inches.
    pub closure_gap_in: f64,
    /// Critical speed of this ring (discriminant of Eq. 10 changes sign), rpm.
    pub critical_rpm: Option<f64>,
}

/// Everything `ringstiff solve --json` prints.
#[derive(Debug, Clone, Serialize)]
pub struct SolveReport<'a> {
    /// `"preset"` or `"groups"`.
    pub input: &'static str,
    /// The angles, radians from the load, as given.
    pub theta: &'a [f64],
    /// The route's answer (method, z, psi, z_particular, roots, closure_gap, diagnostics, ...).
    #[serde(flatten)]
    pub result: &'a RouteResult,
    /// The groups used.
    pub groups: GroupsReport,
    /// `A1..A5`, `H1..H4`, `mu^2`.
    pub coefficients: Coefficients,
    /// Physical quantities (physical input only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub physical: Option<PhysicalReport>,
}

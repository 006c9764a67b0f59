//! The JSON report of `ringstiff solve`, and the one physical report of the project.

use crate::methods::MethodResult;
use serde::Serialize;
use shell::units::{M_PER_IN, N_M_PER_LB_IN};
use shell::{Coefficients, Groups, InchPound, Model, Ring};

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

/// A method's answer in physical units, for a physical [`Model`]: the one physical report
/// (`ringstiff solve` prints it, `compare` and `table1` read their deflections off it).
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
    /// The first critical speed of this ring (the smallest `wbar^2 > 0` where the discriminant
    /// of Eq. 10 vanishes, `docs/MATH.md` section 3.2), rpm; absent if it has none.
    pub critical_rpm: Option<f64>,
}

impl PhysicalReport {
    /// The answer `r` in the units of the model `m` (started from the preset `preset`).
    pub fn new(preset: &'static str, m: &Model, r: &MethodResult) -> Self {
        let a0_in = m.ring.inch_pound().radius_in;
        let a0_m = m.ring.radius_m();
        let defl_in = a0_in * r.load_point_deflection;
        let stiffness = (defl_in != 0.0 && m.load.lb() != 0.0).then(|| m.load.lb() / defl_in);
        PhysicalReport {
            preset,
            ring: RingReport {
                inch_pound: m.ring.inch_pound(),
                si: m.ring,
            },
            rpm: m.speed.rpm(),
            rad_per_s: m.speed.rad_per_s(),
            load_lb: m.load.lb(),
            load_n: m.load.newtons(),
            w_in: r.z.iter().map(|z| a0_in * z).collect(),
            w_m: r.z.iter().map(|z| a0_m * z).collect(),
            load_point_deflection_in: defl_in,
            load_point_deflection_m: defl_in * M_PER_IN,
            dynamic_stiffness_lb_per_in: stiffness,
            dynamic_stiffness_n_per_m: stiffness.map(|s| s * N_M_PER_LB_IN),
            closure_gap_in: a0_in * r.closure_gap,
            critical_rpm: m.critical_speed().ok().map(|s| s.rpm()),
        }
    }
}

/// Everything `ringstiff solve --json` prints.
#[derive(Debug, Clone, Serialize)]
pub struct SolveReport<'a> {
    /// `"preset"` or `"groups"`.
    pub input: &'static str,
    /// The method's answer (method, theta, z, psi, z_particular, z_load, roots, closure_gap,
    /// diagnostics, ...).
    #[serde(flatten)]
    pub result: &'a MethodResult,
    /// The groups used.
    pub groups: GroupsReport,
    /// `A1..A5`, `H1..H4`, `mu^2`.
    pub coefficients: Coefficients,
    /// Physical quantities (physical input only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub physical: Option<PhysicalReport>,
}

//! `ringstiff compare`: every route side by side on the paper's model, the study's core table.
//!
//! Each route solves the same model (the `dodge1965` preset at `--rpm`, load `--load-lb`) and is
//! evaluated at 257 angles over `[-pi, pi]`. Two agreement measures are printed, each
//! `max_theta |z_a - z_b| / max_theta |z_b|`: against the complete ring in closed form, and
//! against Eq. 15. The closed forms and the collocation routes are computed independently: the
//! collocation routes find their own roots with an eigensolver.

use crate::cli::args::CompareArgs;
use crate::cli::error::CliError;
use crate::output::table::TextTable;
use crate::routes::{run_route, Method, RouteOptions, RouteResult};
use serde::Serialize;
use shell::{Load, Model, Ring, Speed};
use std::f64::consts::PI;
use std::io::Write;

/// The routes compared, with whether the collocation ones use the half ring.
pub const ROUTES: [(Method, bool); 8] = [
    (Method::Eq15, false),
    (Method::RingClosed, false),
    (Method::RingSeries, false),
    (Method::CollocDodge, false),
    (Method::CollocRing, false),
    (Method::CollocRing, true),
    (Method::CollocCoupled, false),
    (Method::CollocCoupled, true),
];

/// One route's line of the comparison.
#[derive(Debug, Clone, Serialize)]
pub struct CompareRow {
    /// Method name.
    pub method: &'static str,
    /// Half ring (collocation routes).
    pub half_ring: bool,
    /// Load-point deflection `a0 (z(0) - z_p)`, inches.
    pub deflection_in: f64,
    /// Dynamic stiffness `P / (a0 (z(0) - z_p))`, lb/in.
    pub stiffness_lb_per_in: f64,
    /// Tangential closure gap `a0 * integral(psi')`, inches.
    pub closure_gap_in: f64,
    /// `max |z - z_ring_closed| / max |z_ring_closed|` over the angles.
    pub vs_ring_closed: f64,
    /// `max |z - z_eq15| / max |z_eq15|` over the angles.
    pub vs_eq15: f64,
    /// Subintervals of the collocation mesh.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub intervals: Option<usize>,
    /// Median time of one route (solve and evaluation at the angles), microseconds.
    pub median_us: f64,
}

/// The whole comparison.
#[derive(Debug, Clone, Serialize)]
pub struct CompareReport {
    /// Speed, rpm.
    pub rpm: f64,
    /// Load, lb (outward positive).
    pub load_lb: f64,
    /// Number of angles compared.
    pub angles: usize,
    /// Collocation tolerance and Gauss points.
    pub tol: f64,
    /// Gauss points.
    pub k: usize,
    /// Repeats per route for the median time.
    pub repeats: u32,
    /// The routes.
    pub rows: Vec<CompareRow>,
}

fn relative_max(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let diff = a
        .iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    if scale > 0.0 {
        diff / scale
    } else {
        diff
    }
}

/// Builds the comparison.
///
/// # Errors
/// [`CliError`] for bad input or a failing route (at rest the Eq. 6 routes fail, by design).
pub fn compare(a: &CompareArgs) -> Result<CompareReport, CliError> {
    let ring = Ring::dodge1965();
    let speed = Speed::from_rpm(a.rpm).map_err(|e| CliError::model(e, true))?;
    let load = Load::from_lb(a.load_lb).map_err(|e| CliError::model(e, true))?;
    let groups = Model::new(ring, speed, load)
        .groups()
        .map_err(|e| CliError::model(e, true))?;
    let thetas: Vec<f64> = (0..257)
        .map(|i| -PI + 2.0 * PI * i as f64 / 256.0)
        .collect();
    let base = RouteOptions {
        tol: a.tol,
        k: a.k,
        ..RouteOptions::default()
    };
    let run = |method: Method, half_ring: bool| -> Result<(RouteResult, f64), CliError> {
        let opts = RouteOptions { half_ring, ..base };
        let mut times = Vec::with_capacity(a.repeat as usize);
        let mut last = None;
        for _ in 0..a.repeat {
            let r =
                run_route(method, &groups, &thetas, &opts).map_err(|source| CliError::Route {
                    method: method.name(),
                    source,
                })?;
            times.push(r.diagnostics.solve_seconds);
            last = Some(r);
        }
        times.sort_by(f64::total_cmp);
        let median = times[times.len() / 2];
        last.map(|r| (r, median)).ok_or(CliError::Route {
            method: method.name(),
            source: crate::routes::RouteError::NonFinite {
                method: method.name(),
                quantity: "the route (no repeat ran)",
            },
        })
    };
    let (closed, _) = run(Method::RingClosed, false)?;
    let (eq15, _) = run(Method::Eq15, false)?;
    let a0 = ring.inch_pound().radius_in;
    let p_lb = a.load_lb;
    let mid = thetas.len() / 2; // theta = 0
    let mut rows = Vec::new();
    for (method, half_ring) in ROUTES {
        let (r, median) = run(method, half_ring)?;
        let deflection_in = a0 * (r.z[mid] - r.z_particular);
        rows.push(CompareRow {
            method: method.name(),
            half_ring,
            deflection_in,
            stiffness_lb_per_in: p_lb / deflection_in,
            closure_gap_in: a0 * r.closure_gap,
            vs_ring_closed: relative_max(&r.z, &closed.z),
            vs_eq15: relative_max(&r.z, &eq15.z),
            intervals: r.diagnostics.collocation.as_ref().map(|c| c.intervals),
            median_us: median * 1e6,
        });
    }
    Ok(CompareReport {
        rpm: a.rpm,
        load_lb: a.load_lb,
        angles: thetas.len(),
        tol: a.tol,
        k: a.k,
        repeats: a.repeat,
        rows,
    })
}

/// Runs `ringstiff compare`.
///
/// # Errors
/// As [`compare`], or a failed write.
pub fn run(a: &CompareArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let report = compare(a)?;
    if a.json {
        writeln!(out, "{}", serde_json::to_string_pretty(&report)?)?;
        return Ok(());
    }
    let mut t = TextTable::new([
        "route",
        "a0 (z(0) - z_p) [in]",
        "P/w [lb/in]",
        "closure gap [in]",
        "vs ring-closed",
        "vs eq15",
        "mesh",
        "route + 257 evaluations [us]",
    ]);
    for r in &report.rows {
        t.row(vec![
            format!(
                "{}{}",
                r.method,
                if r.half_ring { " (half ring)" } else { "" }
            ),
            format!("{:.6}", r.deflection_in),
            format!("{:.3}", r.stiffness_lb_per_in),
            format!("{:.3e}", r.closure_gap_in),
            format!("{:.1e}", r.vs_ring_closed),
            format!("{:.1e}", r.vs_eq15),
            r.intervals.map_or("-".to_string(), |n| n.to_string()),
            format!("{:.1}", r.median_us),
        ]);
    }
    writeln!(
        out,
        "dodge1965 at {} rpm, load {} lb; {} angles on [-pi, pi]; collocation tol {:e}, k = {}; median of {} runs\n",
        report.rpm, report.load_lb, report.angles, report.tol, report.k, report.repeats
    )
    ?;
    write!(out, "{}", t.render())?;
    writeln!(
        out,
        "\nvs X: max over the angles of |z - z_X| / max |z_X|. The complete-ring routes agree with each\nother; Eq. 15 and the Dodge closure differ from them by what Eq. 15 leaves out (MATH.md section 7)."
    )
    ?;
    Ok(())
}

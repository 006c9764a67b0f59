//! `ringstiff solve`: build the input, run the method (repeatedly), print a table or JSON.

use crate::cli::args::SolveArgs;
use crate::cli::error::CliError;
use crate::methods::{run_method, MethodError};
use crate::output::report::{GroupsReport, PhysicalReport, SolveReport};
use crate::output::table::{sci, TextTable};
use formulations::Geometry;
use shell::{Coefficients, Groups, InchPound, Load, Model, Ring, Speed};
use std::f64::consts::PI;
use std::io::Write;

/// Default angles: 0, pi/16, pi/8, pi/4, pi/2, 3pi/4, pi.
pub const DEFAULT_THETA: [f64; 7] = [
    0.0,
    PI / 16.0,
    PI / 8.0,
    PI / 4.0,
    PI / 2.0,
    3.0 * PI / 4.0,
    PI,
];

/// The input as given: a physical model or bare groups.
#[derive(Debug, Clone, Copy)]
pub enum Input {
    /// A preset with overrides.
    Physical(Model),
    /// The four dimensionless groups.
    Groups(Groups),
}

impl Input {
    /// Builds the problem from the arguments, validating every value.
    ///
    /// # Errors
    /// [`CliError::Model`] naming the flag.
    pub fn from_args(a: &SolveArgs) -> Result<Self, CliError> {
        if a.uses_groups() {
            let get = |v: Option<f64>| v.unwrap_or(f64::NAN);
            let g = Groups::new(get(a.alpha2), get(a.wbar2), get(a.kbar), get(a.pstar))
                .map_err(|e| CliError::model(e, false))?;
            return Ok(Input::Groups(g));
        }
        let p = Ring::dodge1965().inch_pound();
        let ip = InchPound {
            radius_in: a.radius_in.unwrap_or(p.radius_in),
            thickness_in: a.thickness_in.unwrap_or(p.thickness_in),
            width_in: a.width_in.unwrap_or(p.width_in),
            modulus_psi: a.modulus_psi.unwrap_or(p.modulus_psi),
            density_lb_s2_in4: a.density_lb_s2_in4.unwrap_or(p.density_lb_s2_in4),
            foundation_lb_in3: a.foundation_lb_in3.unwrap_or(p.foundation_lb_in3),
        };
        let phys = |e| CliError::model(e, true);
        let ring = Ring::from_inch_pound(&ip).map_err(phys)?;
        let speed = Speed::from_rpm(a.rpm.unwrap_or(400.0)).map_err(phys)?;
        let load = Load::from_lb(a.load_lb.unwrap_or(-1.0)).map_err(phys)?;
        let model = Model::new(ring, speed, load);
        model.groups().map_err(phys)?;
        Ok(Input::Physical(model))
    }

    /// The dimensionless groups.
    pub fn groups(&self) -> Groups {
        match self {
            Input::Groups(g) => *g,
            Input::Physical(m) => m.groups().expect("validated in from_args"),
        }
    }
}

/// `ringstiff solve`.
///
/// # Errors
/// [`CliError`] for bad input or a failed write.
pub fn run(a: &SolveArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let input = Input::from_args(a)?;
    let groups = input.groups();
    let thetas = a.theta.clone().unwrap_or_else(|| DEFAULT_THETA.to_vec());
    let (_, result) = run_method(a.method, &groups, &thetas, &a.method_options(), a.repeat)
        .map_err(|source| match source {
            MethodError::Theta { .. } => CliError::Theta { source },
            source => CliError::Method {
                method: a.method,
                source,
            },
        })?;
    let physical = match &input {
        Input::Physical(m) => Some(PhysicalReport::new("dodge1965", m, &result)),
        Input::Groups(_) => None,
    };
    let report = SolveReport {
        input: if physical.is_some() {
            "preset"
        } else {
            "groups"
        },
        result: &result,
        groups: GroupsReport::from(&groups),
        coefficients: Coefficients::new(&groups),
        physical,
    };
    if a.json {
        serde_json::to_writer(&mut *out, &report)?;
        writeln!(out)?;
    } else {
        out.write_all(render(&report).as_bytes())?;
    }
    Ok(())
}

/// The readable form of a solve report.
pub fn render(r: &SolveReport<'_>) -> String {
    let res = r.result;
    let g = &r.groups;
    let mut s = format!(
        "ringstiff solve --method {}: {}\n",
        res.method.name(),
        res.method.describe()
    );
    if let Some(p) = &r.physical {
        let ip = &p.ring.inch_pound;
        s += &format!(
            "model: {} at {} rpm, load {} lb (outward positive)\n  a0 = {} in, h = {:.5} in, b = {} in, E = {} psi, rho = {} lb s^2/in^4, k = {} lb/in^3\n",
            p.preset, p.rpm, p.load_lb, ip.radius_in, ip.thickness_in, ip.width_in,
            sci(ip.modulus_psi, 4), sci(ip.density_lb_s2_in4, 4), ip.foundation_lb_in3
        );
    }
    s += &format!(
        "groups: alpha^2 = {}  wbar^2 = {}  kbar = {}  P* = {}\n",
        sci(g.alpha2, 6),
        sci(g.wbar2, 6),
        sci(g.kbar, 6),
        sci(g.pstar, 6)
    );
    s += &format!("regime: {}", res.regime);
    if let Some(c) = r.physical.as_ref().and_then(|p| p.critical_rpm) {
        s += &format!(" (critical speed {c:.1} rpm)");
    }
    if let Some(q) = &res.roots {
        s += &format!(
            "; roots b1 = {}, a2 = {}, b2 = {}",
            sci(q.b1, 9),
            sci(q.a2, 9),
            sci(q.b2, 9)
        );
    }
    s += "\n\n";
    let mut headers = vec!["theta [rad]", "theta [deg]", "z = w/a0", "psi = v/a0"];
    if r.physical.is_some() {
        headers.extend(["w [in]", "w - w_p [in]"]);
    }
    let mut t = TextTable::new(headers);
    for (i, th) in res.theta.iter().enumerate() {
        let z = res.z[i];
        let mut row = vec![
            format!("{th:.6}"),
            format!("{:.3}", th.to_degrees()),
            sci(z, 10),
            sci(res.psi[i], 10),
        ];
        if let Some(p) = &r.physical {
            let a0 = p.ring.inch_pound.radius_in;
            row.push(format!("{:.7}", a0 * z));
            row.push(format!("{:.7}", a0 * (z - res.z_particular)));
        }
        t.row(row);
    }
    s += &t.render();
    s += &format!("\nz_p = A4/A2 = {}\n", sci(res.z_particular, 10));
    match &r.physical {
        Some(p) => {
            s += &format!(
                "load-point deflection a0 (z(0) - z_p) = {:.6} in ({} m)\n",
                p.load_point_deflection_in,
                sci(p.load_point_deflection_m, 6)
            );
            if let (Some(k), Some(kn)) =
                (p.dynamic_stiffness_lb_per_in, p.dynamic_stiffness_n_per_m)
            {
                s += &format!(
                    "dynamic stiffness P / (a0 (z(0) - z_p)) = {k:.4} lb/in ({kn:.1} N/m)\n"
                );
            }
            s += &format!(
                "closure gap a0 * integral(psi') = {} in\n",
                sci(p.closure_gap_in, 4)
            );
        }
        None => s += &format!("closure gap integral(psi') = {}\n", sci(res.closure_gap, 4)),
    }
    let d = &res.diagnostics;
    if let Some(series) = &d.series {
        s += &format!(
            "series: {} terms, truncation bound on z {}\n",
            series.series_terms,
            sci(series.truncation_bound_z, 2)
        );
    }
    if let Some(c) = &d.collocation {
        s += &format!(
            "collocation ({}, k = {}, tol {}): {} subintervals, {} mesh passes, {} Newton steps, \
             scaled error estimate {}, condition estimate {}\n",
            if c.geometry == Geometry::HalfRing {
                "half ring"
            } else {
                "two regions"
            },
            c.solver.k,
            sci(c.tol, 1),
            c.solver.intervals,
            c.solver.mesh_iterations,
            c.solver.newton_iterations,
            sci(c.solver.scaled_error_estimate, 2),
            sci(c.solver.condition_estimate, 2)
        );
    }
    s += &format!(
        "solve time (median of {}): {:.2} us\n",
        d.repeats,
        d.solve_seconds * 1e6
    );
    s
}

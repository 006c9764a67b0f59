//! A first boundary-value problem with an exact solution, solved by `bvp`.
//!
//! `u'' = -u` on `[0, pi/2]` with `u(0) = 0`, `u(pi/2) = 1`: the exact solution is `sin x`.
//! The error is measured off the mesh (midpoints between mesh points), not at the mesh points,
//! where collocation is superconvergent.
//!
//! ```sh
//! cargo run --release --example first_bvp
//! ```

use bvp::{solve, Domain, Endpoint, FnSystem, LinearConditions, Problem, SolverOptions, Term};
use std::f64::consts::FRAC_PI_2;

fn main() -> Result<(), bvp::BvpError> {
    // One component of order 2; f receives z = (u, u') and writes u''.
    let system = FnSystem::new(vec![2], |_x, z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = -z[0]
    })
    .linear();
    // u(0) = 0 and u(pi/2) = 1, as rows of (terms, right-hand side).
    let conditions = LinearConditions::new()
        .row(vec![Term::new(Endpoint::start(0), 0, 0, 1.0)], 0.0)
        .row(vec![Term::new(Endpoint::end(0), 0, 0, 1.0)], 1.0);
    let problem = Problem::new(system, conditions, Domain::interval(0.0, FRAC_PI_2)?)?;
    let solution = solve(&problem, &SolverOptions::default().with_tolerance(1e-10)?)?;

    // The largest error at 1000 points that are not mesh points.
    let mut worst: f64 = 0.0;
    for i in 0..1000 {
        let x = FRAC_PI_2 * (i as f64 + 0.5) / 1000.0;
        worst = worst.max((solution.value(x, 0, 0)? - x.sin()).abs());
    }
    let d = solution.diagnostics();
    println!(
        "u'' = -u, u(0) = 0, u(pi/2) = 1: {} subintervals, scaled error estimate {:.2e}",
        d.intervals, d.scaled_error_estimate
    );
    println!("max |u - sin x| at 1000 off-mesh points: {worst:.2e}");
    assert!(
        worst < 1e-9,
        "the solution must meet the tolerance off the mesh"
    );
    Ok(())
}

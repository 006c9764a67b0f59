//! A multipoint problem with a jump at an interface: a string under a point load.
//!
//! `u'' = -1` on `[0, 1]` and `[1, 2]` (a uniform load), `u(0) = u(2) = 0`, with the interface
//! at `x = 1` carrying a point load `F`: `u` is continuous there and `u'` jumps by `-F`. The
//! exact solution is piecewise quadratic: `u = x (2 - x)/2 + F min(x, 2 - x)/2`.
//! The domain is split at the interface (`Domain::new(vec![0, 1, 2])`); the two regions meet
//! through conditions on `Endpoint::end(0)` and `Endpoint::start(1)`.
//!
//! ```sh
//! cargo run --release --example interface_jump
//! ```

use bvp::{solve, Domain, Endpoint, FnSystem, LinearConditions, Problem, SolverOptions, Term};

const F: f64 = 0.75;

fn exact(x: f64) -> f64 {
    x * (2.0 - x) / 2.0 + F * x.min(2.0 - x) / 2.0
}

fn main() -> Result<(), bvp::BvpError> {
    let system = FnSystem::new(vec![2], |_x, _z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = -1.0
    })
    .linear();
    let (left_end, right_start) = (Endpoint::end(0), Endpoint::start(1));
    let conditions = LinearConditions::new()
        // u(0) = 0, u(2) = 0
        .row(vec![Term::new(Endpoint::start(0), 0, 0, 1.0)], 0.0)
        .row(vec![Term::new(Endpoint::end(1), 0, 0, 1.0)], 0.0)
        // continuity: u(1+) - u(1-) = 0
        .row(
            vec![
                Term::new(right_start, 0, 0, 1.0),
                Term::new(left_end, 0, 0, -1.0),
            ],
            0.0,
        )
        // the jump: u'(1+) - u'(1-) = -F
        .row(
            vec![
                Term::new(right_start, 0, 1, 1.0),
                Term::new(left_end, 0, 1, -1.0),
            ],
            -F,
        );
    let problem = Problem::new(system, conditions, Domain::new(vec![0.0, 1.0, 2.0])?)?;
    let solution = solve(&problem, &SolverOptions::default().with_tolerance(1e-10)?)?;

    let mut worst: f64 = 0.0;
    for i in 0..998 {
        let x = 2.0 * (i as f64 + 0.5) / 998.0;
        worst = worst.max((solution.value(x, 0, 0)? - exact(x)).abs());
    }
    let jump = solution.value_in_region(1, 1.0, 0, 1)? - solution.value_in_region(0, 1.0, 0, 1)?;
    println!("u'' = -1 on [0, 2], point load F = {F} at x = 1");
    println!("jump of u' at the interface: {jump:.12} (exact {:.12})", -F);
    println!(
        "u(1) = {:.12} (exact {:.12})",
        solution.value(1.0, 0, 0)?,
        exact(1.0)
    );
    println!("max |u - exact| at 998 off-mesh points: {worst:.2e}");
    assert!((jump + F).abs() < 1e-10 && worst < 1e-10);
    Ok(())
}

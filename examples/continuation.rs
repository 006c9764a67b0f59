//! A nonlinear problem solved by continuation: Bratu's problem
//! `u'' + lambda e^u = 0` on `[0, 1]`, `u(0) = u(1) = 0`, followed in `lambda` from 0.5 to 3.5
//! (the turning point is at `lambda_c = 3.5138`), each solve warm-started from the previous
//! solution (`Start::default().from_solution(&previous)`).
//!
//! The lower branch is known exactly: `u = -2 ln(cosh((x - 1/2) t/2) / cosh(t/4))` where `t`
//! solves `t = sqrt(2 lambda) cosh(t/4)` (the smaller root). The example checks every step
//! against it, off the mesh.
//!
//! ```sh
//! cargo run --release --example continuation
//! ```

use bvp::{
    solve_from, Domain, Endpoint, FnSystem, LinearConditions, Mesh, Problem, SolverOptions, Start,
    Term,
};

/// The smaller root of `t = sqrt(2 lambda) cosh(t/4)`, by Newton from `t = 0`.
fn bratu_theta(lambda: f64) -> f64 {
    let s = (2.0 * lambda).sqrt();
    let mut t = 0.0_f64;
    for _ in 0..100 {
        let g = t - s * (t / 4.0).cosh();
        let dg = 1.0 - s * (t / 4.0).sinh() / 4.0;
        t -= g / dg;
    }
    t
}

fn exact(lambda: f64, x: f64) -> f64 {
    let t = bratu_theta(lambda);
    -2.0 * (((x - 0.5) * t / 2.0).cosh() / (t / 4.0).cosh()).ln()
}

fn main() -> Result<(), bvp::BvpError> {
    let options = SolverOptions::default().with_tolerance(1e-10)?;
    let mut previous = None;
    println!("  lambda    u(1/2)      exact     max error off mesh  subintervals  Newton steps");
    for step in 0..=12 {
        let lambda = 0.5 + 0.25 * step as f64;
        let system = FnSystem::new(vec![2], move |_x, z: &[f64], _p: &[f64], f: &mut [f64]| {
            f[0] = -lambda * z[0].exp()
        });
        let conditions = LinearConditions::new()
            .row(vec![Term::new(Endpoint::start(0), 0, 0, 1.0)], 0.0)
            .row(vec![Term::new(Endpoint::end(0), 0, 0, 1.0)], 0.0);
        let problem = Problem::new(system, conditions, Domain::interval(0.0, 1.0)?)?;
        // The warm start: the previous solution's values as the first iterate, on a coarse
        // uniform mesh (a previous solution's own mesh is the finer of its halving pair, so
        // reusing it would double the mesh at every step).
        let start = match &previous {
            Some(p) => Start::default()
                .from_solution(p)
                .mesh(Mesh::uniform(problem.domain(), 8)),
            None => Start::default(),
        };
        let solution = solve_from(&problem, &options, &start)?;
        let mut worst: f64 = 0.0;
        for i in 0..997 {
            let x = (i as f64 + 0.5) / 997.0;
            worst = worst.max((solution.value(x, 0, 0)? - exact(lambda, x)).abs());
        }
        let d = solution.diagnostics();
        println!(
            "  {lambda:6.2}  {:9.6}  {:9.6}  {worst:18.2e}  {:12}  {:12}",
            solution.value(0.5, 0, 0)?,
            exact(lambda, 0.5),
            d.intervals,
            d.newton_iterations
        );
        assert!(worst < 1e-8, "lambda = {lambda}: error {worst:e}");
        previous = Some(solution);
    }
    Ok(())
}

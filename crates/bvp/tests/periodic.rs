//! A periodic problem (non-separated conditions): `u'' = u - 2 cos x + 10 sin(3x)` on `[0, 2 pi]`
//! with `u(0) = u(2 pi)`, `u'(0) = u'(2 pi)`; exact `u = cos x - sin(3x)`.

mod common;
use bvp::*;
use common::*;
use std::f64::consts::PI;

fn exact(x: f64) -> f64 {
    x.cos() - (3.0 * x).sin()
}

fn problem() -> (Problem<impl OdeSystem, LinearConditions>, Domain) {
    let sys = FnSystem::new(vec![2], |x, z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = z[0] - 2.0 * x.cos() + 10.0 * (3.0 * x).sin();
    })
    .linear();
    let (a, b) = (Endpoint::start(0), Endpoint::end(0));
    let bc = LinearConditions::new()
        .row(vec![Term::new(a, 0, 0, 1.0), Term::new(b, 0, 0, -1.0)], 0.0)
        .row(vec![Term::new(a, 0, 1, 1.0), Term::new(b, 0, 1, -1.0)], 0.0);
    let domain = Domain::interval(0.0, 2.0 * PI).unwrap();
    (Problem::new(sys, bc, domain.clone()).unwrap(), domain)
}

#[test]
fn periodic_solution_to_tolerance_with_both_linear_solvers() {
    let (prob, _) = problem();
    for solver in [LinearSolver::Banded, LinearSolver::SparseLu] {
        let opts = SolverOptions {
            linear_solver: solver,
            ..SolverOptions::default().with_tolerance(1e-10).unwrap()
        };
        let sol = solve(&prob, &opts).unwrap();
        for i in 0..=60 {
            let x = 2.0 * PI * i as f64 / 60.0;
            let e = (sol.value(x, 0, 0).unwrap() - exact(x)).abs();
            assert!(e < 1e-9, "{solver:?} x={x}: error {e:e}");
        }
        let c = sol.diagnostics().condition_estimate;
        assert!(c.is_finite() && c > 1.0);
    }
}

#[test]
fn periodic_orders_match_theory() {
    let (prob, domain) = problem();
    let k = 4;
    let mut interior = Vec::new();
    let mut mesh = Vec::new();
    for n in [4, 8, 16] {
        let e = errors_on_uniform_mesh(&prob, &domain, k, n, 0, 0, &exact);
        interior.push(e.interior);
        mesh.push(e.mesh);
    }
    assert_order("interior", &interior, (k + 2) as f64, 0.4);
    assert_order("mesh", &mesh, (2 * k) as f64, 0.6);
}

#[test]
fn a_resonant_periodic_problem_is_reported_singular() {
    // u'' = -u has the periodic solutions cos x, sin x: the periodic problem is singular.
    let sys = FnSystem::new(vec![2], |_x, z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = -z[0]
    })
    .linear();
    let (a, b) = (Endpoint::start(0), Endpoint::end(0));
    let bc = LinearConditions::new()
        .row(vec![Term::new(a, 0, 0, 1.0), Term::new(b, 0, 0, -1.0)], 0.0)
        .row(vec![Term::new(a, 0, 1, 1.0), Term::new(b, 0, 1, -1.0)], 0.0);
    let prob = Problem::new(sys, bc, Domain::interval(0.0, 2.0 * PI).unwrap()).unwrap();
    match solve(&prob, &SolverOptions::default()) {
        Err(BvpError::SingularSystem { .. }) => {}
        other => panic!(
            "expected a singular system, got {:?}",
            other.map(|s| s.diagnostics().clone())
        ),
    }
}

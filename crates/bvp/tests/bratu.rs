//! Bratu's problem, nonlinear with two solutions: `u'' = -lambda e^u`, `u(0) = u(1) = 0`,
//! `lambda = 1`. Exact `u = -2 ln( cosh((x - 1/2) t / 2) / cosh(t / 4) )` where `t` solves
//! `t = sqrt(2 lambda) cosh(t / 4)` (two roots, about 1.517 and 10.939).

mod common;
use bvp::*;
use common::*;

const LAMBDA: f64 = 1.0;

fn theta_root(mut t: f64) -> f64 {
    for _ in 0..100 {
        let g = t - (2.0 * LAMBDA).sqrt() * (t / 4.0).cosh();
        let dg = 1.0 - (2.0 * LAMBDA).sqrt() * (t / 4.0).sinh() / 4.0;
        t -= g / dg;
    }
    t
}

fn exact(t: f64, x: f64) -> f64 {
    -2.0 * (((x - 0.5) * t / 2.0).cosh() / (t / 4.0).cosh()).ln()
}

fn problem() -> Problem<impl OdeSystem, LinearConditions> {
    let sys = FnSystem::new(vec![2], |_x, z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = -LAMBDA * z[0].exp()
    });
    let bc = LinearConditions::new()
        .row(vec![Term::new(Endpoint::start(0), 0, 0, 1.0)], 0.0)
        .row(vec![Term::new(Endpoint::end(0), 0, 0, 1.0)], 0.0);
    Problem::new(sys, bc, Domain::interval(0.0, 1.0).unwrap()).unwrap()
}

fn check(sol: &Solution, t: f64) {
    for i in 0..=20 {
        let x = i as f64 / 20.0;
        let e = (sol.value(x, 0, 0).unwrap() - exact(t, x)).abs();
        assert!(e < 1e-9 * (1.0 + exact(t, x).abs()), "x={x}: error {e:e}");
    }
}

#[test]
fn lower_solution_from_zero() {
    let sol = solve(
        &problem(),
        &SolverOptions::default().with_tolerance(1e-10).unwrap(),
    )
    .unwrap();
    check(&sol, theta_root(1.0));
    assert!(
        sol.diagnostics().newton_iterations > 2,
        "nonlinear: Newton iterates"
    );
}

#[test]
fn upper_solution_from_a_high_start() {
    let guess = |x: f64, _r: usize, z: &mut [f64]| {
        z[0] = 16.0 * x * (1.0 - x);
        z[1] = 16.0 * (1.0 - 2.0 * x);
    };
    let start = Start::default().guess(&guess);
    let sol = solve_from(
        &problem(),
        &SolverOptions::default().with_tolerance(1e-10).unwrap(),
        &start,
    )
    .unwrap();
    let t2 = theta_root(11.0);
    assert!(t2 > 10.0);
    check(&sol, t2);
}

#[test]
fn warm_start_on_a_new_mesh_reuses_the_solution() {
    let opts = SolverOptions::default().with_tolerance(1e-10).unwrap();
    let first = solve(&problem(), &opts).unwrap();
    let again = solve_from(&problem(), &opts, &Start::default().from_solution(&first)).unwrap();
    check(&again, theta_root(1.0));
    assert!(again.diagnostics().newton_iterations <= first.diagnostics().newton_iterations);
}

#[test]
fn no_solution_past_the_fold_is_a_newton_failure() {
    // lambda above the fold (about 3.51) has no solution.
    let sys = FnSystem::new(vec![2], |_x, z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = -5.0 * z[0].exp()
    });
    let bc = LinearConditions::new()
        .row(vec![Term::new(Endpoint::start(0), 0, 0, 1.0)], 0.0)
        .row(vec![Term::new(Endpoint::end(0), 0, 0, 1.0)], 0.0);
    let prob = Problem::new(sys, bc, Domain::interval(0.0, 1.0).unwrap()).unwrap();
    let opts = SolverOptions {
        max_newton: 30,
        ..Default::default()
    };
    match solve(&prob, &opts) {
        Err(BvpError::NewtonDiverged {
            iterations,
            last_correction,
            ..
        }) => {
            assert!(iterations >= 1 && last_correction.is_finite());
        }
        Err(BvpError::NonFinite { .. }) => {}
        other => panic!(
            "expected a Newton failure, got {:?}",
            other.map(|s| s.diagnostics().clone())
        ),
    }
}

#[test]
fn newton_on_fixed_meshes_converges_at_the_collocation_order() {
    let t = theta_root(1.0);
    let domain = Domain::interval(0.0, 1.0).unwrap();
    let prob = problem();
    let k = 3;
    let (mut interior, mut mesh) = (Vec::new(), Vec::new());
    for n in [2, 4, 8] {
        let e = errors_on_uniform_mesh(&prob, &domain, k, n, 0, 0, &|x| exact(t, x));
        interior.push(e.interior);
        mesh.push(e.mesh);
    }
    assert_order("interior", &interior, (k + 2) as f64, 0.4);
    assert_order("mesh", &mesh, (2 * k) as f64, 0.6);
}

/// Bratu with its analytic Jacobian, for comparison with the finite-difference default.
struct BratuWithJacobian(f64);

impl OdeSystem for BratuWithJacobian {
    fn orders(&self) -> &[usize] {
        &[2]
    }
    fn rhs(&self, _x: f64, _r: usize, z: &[f64], _p: &[f64], f: &mut [f64]) {
        f[0] = -self.0 * z[0].exp();
    }
    fn jacobian(
        &self,
        _x: f64,
        _r: usize,
        z: &[f64],
        _p: &[f64],
        dfdz: &mut [f64],
        _dfdp: &mut [f64],
    ) -> bool {
        dfdz[0] = -self.0 * z[0].exp();
        true
    }
}

fn bratu_conditions() -> LinearConditions {
    LinearConditions::new()
        .row(vec![Term::new(Endpoint::start(0), 0, 0, 1.0)], 0.0)
        .row(vec![Term::new(Endpoint::end(0), 0, 0, 1.0)], 0.0)
}

#[test]
fn analytic_and_finite_difference_jacobians_agree() {
    let opts = SolverOptions::default().with_tolerance(1e-10).unwrap();
    let fd = solve(&problem(), &opts).unwrap();
    let exact = Problem::new(
        BratuWithJacobian(LAMBDA),
        bratu_conditions(),
        Domain::interval(0.0, 1.0).unwrap(),
    )
    .unwrap();
    let an = solve(&exact, &opts).unwrap();
    for i in 0..=10 {
        let x = i as f64 / 10.0;
        assert!((an.value(x, 0, 0).unwrap() - fd.value(x, 0, 0).unwrap()).abs() < 1e-10);
    }
    check(&an, theta_root(1.0));
}

#[test]
fn warm_start_for_new_data_and_on_a_new_mesh() {
    // Continuation in lambda: the lambda = 1 solution starts lambda = 2 on a mesh of its own.
    let opts = SolverOptions::default().with_tolerance(1e-10).unwrap();
    let first = solve(&problem(), &opts).unwrap();
    let domain = Domain::interval(0.0, 1.0).unwrap();
    let next = Problem::new(BratuWithJacobian(2.0), bratu_conditions(), domain.clone()).unwrap();
    let start = Start::default()
        .from_solution(&first)
        .mesh(Mesh::uniform(&domain, 7));
    let sol = solve_from(&next, &opts, &start).unwrap();
    // lambda = 2: t solves t = 2 cosh(t / 4) (lower root), u = -2 ln(cosh((x - 1/2) t / 2) / cosh(t / 4)).
    let mut t: f64 = 2.0;
    for _ in 0..100 {
        t -= (t - 2.0 * (t / 4.0).cosh()) / (1.0 - 0.5 * (t / 4.0).sinh());
    }
    for i in 0..=20 {
        let x = i as f64 / 20.0;
        let exact = -2.0 * (((x - 0.5) * t / 2.0).cosh() / (t / 4.0).cosh()).ln();
        assert!((sol.value(x, 0, 0).unwrap() - exact).abs() < 1e-9, "x={x}");
    }
}

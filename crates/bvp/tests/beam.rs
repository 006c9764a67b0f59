//! A fourth-order beam on an elastic foundation: `u'''' = -4 u + f` on `[0, 1]`, simply
//! supported (`u = u'' = 0` at both ends), exact `u = sin(pi x)` with `f = (pi^4 + 4) sin(pi x)`.

mod common;
use bvp::*;
use common::*;
use std::f64::consts::PI;

fn problem() -> (Problem<impl OdeSystem, LinearConditions>, Domain) {
    let sys = FnSystem::new(vec![4], |x, z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = -4.0 * z[0] + (PI.powi(4) + 4.0) * (PI * x).sin();
    })
    .linear();
    let mut bc = LinearConditions::new();
    for e in [Endpoint::start(0), Endpoint::end(0)] {
        bc = bc
            .row(vec![Term::new(e, 0, 0, 1.0)], 0.0)
            .row(vec![Term::new(e, 0, 2, 1.0)], 0.0);
    }
    let domain = Domain::interval(0.0, 1.0).unwrap();
    (Problem::new(sys, bc, domain.clone()).unwrap(), domain)
}

#[test]
fn beam_solution_and_its_derivatives_to_tolerance() {
    let (prob, _) = problem();
    let opts = SolverOptions::default()
        .with_k(4)
        .unwrap()
        .with_tolerance(1e-10)
        .unwrap();
    let sol = solve(&prob, &opts).unwrap();
    for i in 0..=40 {
        let x = i as f64 / 40.0;
        for d in 0..=4usize {
            // d-th derivative of sin(pi x)
            let exact = PI.powi(d as i32) * (PI * x + d as f64 * PI / 2.0).sin();
            let tol = 1e-9 * PI.powi(d as i32) * 10f64.powi(d.saturating_sub(2) as i32);
            let e = (sol.value(x, 0, d).unwrap() - exact).abs();
            assert!(e <= tol, "x={x} d={d}: error {e:e} > {tol:e}");
        }
    }
}

#[test]
fn integral_of_the_solution_is_exact_for_its_polynomial() {
    let (prob, _) = problem();
    let opts = SolverOptions::default()
        .with_k(5)
        .unwrap()
        .with_tolerance(1e-10)
        .unwrap();
    let sol = solve(&prob, &opts).unwrap();
    // int_0^1 sin(pi x) dx = 2 / pi
    let v = sol.integral_in_region(0, 0).unwrap();
    assert!((v - 2.0 / PI).abs() < 1e-10, "integral {v}");
    assert!(sol.integral_in_region(1, 0).is_err());
    assert!(sol.integral_in_region(0, 3).is_err());
}

#[test]
fn beam_orders_match_theory() {
    let (prob, domain) = problem();
    for k in [2, 3, 4] {
        let mut interior = Vec::new();
        let mut mesh = Vec::new();
        let mut d3 = Vec::new();
        for n in [2, 4, 8] {
            interior.push(
                errors_on_uniform_mesh(&prob, &domain, k, n, 0, 0, &|x| (PI * x).sin()).interior,
            );
            mesh.push(errors_on_uniform_mesh(&prob, &domain, k, n, 0, 0, &|x| (PI * x).sin()).mesh);
            d3.push(
                errors_on_uniform_mesh(&prob, &domain, k, n, 0, 3, &|x| {
                    -PI.powi(3) * (PI * x).cos()
                })
                .interior,
            );
        }
        // m = 4: u is O(h^(k+4)) between mesh points (capped at 2k at mesh points), u''' O(h^(k+1)).
        assert_order(
            &format!("k={k} interior u"),
            &interior,
            (k + 4).min(2 * k) as f64,
            0.5,
        );
        assert_order(&format!("k={k} mesh u"), &mesh, (2 * k) as f64, 0.6);
        assert_order(&format!("k={k} interior u'''"), &d3, (k + 1) as f64, 0.4);
    }
}

//! A mixed-order system collocated directly, `m = (2, 1)`:
//! `u'' = v + g1(x)`, `v' = -u + g2(x)` on `[0, 1]`, with `u = cos x`, `v = x^2`:
//! `g1 = -cos x - x^2`, `g2 = 2x + cos x`. Conditions `u(0) = 1`, `u'(1) = -sin 1`, `v(0) = 0`.

mod common;
use bvp::*;
use common::*;

fn problem() -> (Problem<impl OdeSystem, LinearConditions>, Domain) {
    let sys = FnSystem::new(vec![2, 1], |x, z: &[f64], _p: &[f64], f: &mut [f64]| {
        // z = [u, u', v]
        f[0] = z[2] - x.cos() - x * x;
        f[1] = -z[0] + 2.0 * x + x.cos();
    })
    .linear();
    let bc = LinearConditions::new()
        .row(vec![Term::new(Endpoint::start(0), 0, 0, 1.0)], 1.0)
        .row(vec![Term::new(Endpoint::end(0), 0, 1, 1.0)], -(1f64.sin()))
        .row(vec![Term::new(Endpoint::start(0), 1, 0, 1.0)], 0.0);
    let domain = Domain::interval(0.0, 1.0).unwrap();
    (Problem::new(sys, bc, domain.clone()).unwrap(), domain)
}

#[test]
fn both_components_to_tolerance() {
    let (prob, _) = problem();
    let sol = solve(
        &prob,
        &SolverOptions::default().with_tolerance(1e-10).unwrap(),
    )
    .unwrap();
    for i in 0..=20 {
        let x = i as f64 / 20.0;
        assert!((sol.value(x, 0, 0).unwrap() - x.cos()).abs() < 1e-10);
        assert!(
            (sol.value(x, 0, 2).unwrap() + x.cos()).abs() < 1e-8,
            "u'' is available (derivative m)"
        );
        assert!((sol.value(x, 1, 0).unwrap() - x * x).abs() < 1e-10);
        assert!((sol.value(x, 1, 1).unwrap() - 2.0 * x).abs() < 1e-8);
    }
}

#[test]
fn each_component_converges_at_its_own_order() {
    let (prob, domain) = problem();
    let k = 3;
    let (mut eu, mut ev) = (Vec::new(), Vec::new());
    for n in [2, 4, 8] {
        eu.push(errors_on_uniform_mesh(&prob, &domain, k, n, 0, 0, &|x| x.cos()).interior);
        ev.push(errors_on_uniform_mesh(&prob, &domain, k, n, 1, 0, &|x| x * x).interior);
    }
    assert_order("u (m = 2)", &eu, (k + 2) as f64, 0.5);
    assert_order("v (m = 1)", &ev, (k + 1) as f64, 0.5);
}

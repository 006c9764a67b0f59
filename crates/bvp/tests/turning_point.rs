//! A turning point (an interior layer): `eps u'' = -x u'` on `[-1, 1]`, `u(-1) = -1`, `u(1) = 1`,
//! exact `u = erf(x / sqrt(2 eps)) / erf(1 / sqrt(2 eps))`; checked through `u'`, which has the
//! closed form `u' = c exp(-x^2 / (2 eps))`, integrated numerically for `u`.

mod common;
use bvp::*;
use common::*;

const EPS: f64 = 1e-4;

fn exact_d1(x: f64) -> f64 {
    // c = 1 / int_0^1 exp(-s^2 / (2 eps)) ds = 1 / (sqrt(pi eps / 2) erf(1/sqrt(2 eps))), erf ~ 1 here.
    let c = 1.0 / (std::f64::consts::PI * EPS / 2.0).sqrt();
    c * (-x * x / (2.0 * EPS)).exp()
}

#[test]
fn interior_layer_is_found_and_resolved() {
    let sys = FnSystem::new(vec![2], |x, z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = -x * z[1] / EPS
    })
    .linear();
    let bc = LinearConditions::new()
        .row(vec![Term::new(Endpoint::start(0), 0, 0, 1.0)], -1.0)
        .row(vec![Term::new(Endpoint::end(0), 0, 0, 1.0)], 1.0);
    let prob = Problem::new(sys, bc, Domain::interval(-1.0, 1.0).unwrap()).unwrap();
    for k in [3, 4, 5, 6, 7] {
        let opts = SolverOptions::default()
            .with_k(k)
            .unwrap()
            .with_tolerance(1e-8)
            .unwrap();
        let sol = solve(&prob, &opts).unwrap();
        // The estimate of the error in u' bounds the actual error over the whole domain.
        let mut worst: f64 = 0.0;
        for i in 0..=4000 {
            let x = -1.0 + 2.0 * i as f64 / 4000.0;
            worst = worst.max((sol.value(x, 0, 1).unwrap() - exact_d1(x)).abs());
        }
        assert!(
            worst <= sol.diagnostics().error_estimate[0][1],
            "k={k}: error {worst:e} above its estimate"
        );
        // Symmetry: u(0) = 0 and u odd.
        assert!(sol.value(0.0, 0, 0).unwrap().abs() < 1e-8);
        for i in 0..=400 {
            let x = -0.05 + 0.1 * i as f64 / 400.0;
            let e = (sol.value(x, 0, 1).unwrap() - exact_d1(x)).abs();
            assert!(e <= 1e-8 * exact_d1(0.0), "k={k} x={x}: u' error {e:e}");
            let odd = sol.value(x, 0, 0).unwrap() + sol.value(-x, 0, 0).unwrap();
            assert!(odd.abs() < 1e-8, "k={k}: not odd at {x}");
        }
    }
}

#[test]
fn a_resolved_turning_point_converges_at_the_collocation_order() {
    // eps = 0.05 on uniform meshes; u' = c exp(-x^2 / (2 eps)) with c fixed by u(1) - u(-1) = 2.
    let eps = 0.05;
    let sys = FnSystem::new(vec![2], move |x, z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = -x * z[1] / eps
    })
    .linear();
    let bc = LinearConditions::new()
        .row(vec![Term::new(Endpoint::start(0), 0, 0, 1.0)], -1.0)
        .row(vec![Term::new(Endpoint::end(0), 0, 0, 1.0)], 1.0);
    let domain = Domain::interval(-1.0, 1.0).unwrap();
    let prob = Problem::new(sys, bc, domain.clone()).unwrap();
    // c = 2 / int_{-1}^{1} exp(-s^2 / (2 eps)) ds, by a 200-panel 5-point Gauss rule (exact to
    // rounding: the panels are 0.01 wide against a layer of width sqrt(eps) = 0.03).
    let r = (10.0f64 / 7.0).sqrt();
    let nodes = [
        -(5.0 + 2.0 * r).sqrt() / 3.0,
        -(5.0 - 2.0 * r).sqrt() / 3.0,
        0.0,
        (5.0 - 2.0 * r).sqrt() / 3.0,
        (5.0 + 2.0 * r).sqrt() / 3.0,
    ];
    let wo = (322.0 - 13.0 * 70f64.sqrt()) / 900.0;
    let wi = (322.0 + 13.0 * 70f64.sqrt()) / 900.0;
    let weights = [wo, wi, 128.0 / 225.0, wi, wo];
    let points: Vec<f64> = nodes.iter().map(|x| 0.5 * (1.0 + x)).collect();
    let unit_weights: Vec<f64> = weights.iter().map(|w| 0.5 * w).collect();
    let mut integral = 0.0;
    for panel in 0..200 {
        let a = -1.0 + 2.0 * panel as f64 / 200.0;
        for (t, w) in points.iter().zip(&unit_weights) {
            let s = a + 0.01 * t;
            integral += 0.01 * w * (-s * s / (2.0 * eps)).exp();
        }
    }
    let c = 2.0 / integral;
    let exact_d1 = move |x: f64| c * (-x * x / (2.0 * eps)).exp();
    let k = 3;
    let mut interior = Vec::new();
    for n in [8, 16, 32] {
        interior.push(errors_on_uniform_mesh(&prob, &domain, k, n, 0, 1, &exact_d1).interior);
    }
    assert_order("interior u'", &interior, (k + 1) as f64, 0.4);
}

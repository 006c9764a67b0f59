//! A boundary layer: `eps u'' = -u'` on `[0, 1]`, `u(0) = 0`, `u(1) = 1`,
//! exact `u = (1 - e^(-x/eps)) / (1 - e^(-1/eps))`, layer of width `eps` at `x = 0`.

mod common;
use bvp::*;
use common::*;

const EPS: f64 = 1e-3;

fn exact(x: f64) -> f64 {
    (-(x / EPS)).exp_m1() / (-(1.0 / EPS)).exp_m1()
}

fn problem() -> Problem<impl OdeSystem, LinearConditions> {
    let sys = FnSystem::new(vec![2], |_x, z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = -z[1] / EPS
    })
    .linear();
    let bc = LinearConditions::new()
        .row(vec![Term::new(Endpoint::start(0), 0, 0, 1.0)], 0.0)
        .row(vec![Term::new(Endpoint::end(0), 0, 0, 1.0)], 1.0);
    Problem::new(sys, bc, Domain::interval(0.0, 1.0).unwrap()).unwrap()
}

#[test]
fn adaptive_mesh_resolves_the_layer_to_tolerance() {
    let prob = problem();
    for k in [3, 5, 7] {
        let opts = SolverOptions::default()
            .with_k(k)
            .unwrap()
            .with_tolerance(1e-8)
            .unwrap();
        let sol = solve(&prob, &opts).unwrap();
        let mut worst: f64 = 0.0;
        for i in 0..=2000 {
            let x = (i as f64 / 2000.0).powi(3);
            worst = worst.max((sol.value(x, 0, 0).unwrap() - exact(x)).abs());
        }
        assert!(worst <= 2e-8, "k={k}: max error {worst:e}");
        // The mesh concentrates in the layer: a uniform mesh would put 1% of its points within
        // 10 eps; require a fifth (k = 7 accepts a mesh of 82 subintervals with 17 of its
        // points there; mesh selection coarsens by at most 4 per pass outside the layer).
        let pts = sol.mesh().points(0);
        let inside = pts.iter().filter(|&&x| x < 10.0 * EPS).count();
        assert!(
            5 * inside >= pts.len(),
            "k={k}: {inside} of {} points in the layer",
            pts.len()
        );
    }
}

#[test]
fn mesh_limit_reports_the_best_error() {
    let prob = problem();
    let opts = SolverOptions {
        k: 3,
        atol: 1e-12,
        rtol: 1e-12,
        max_intervals: 40,
        ..Default::default()
    };
    match solve(&prob, &opts) {
        Err(BvpError::MeshLimit {
            max_intervals,
            best_error,
            ..
        }) => {
            assert_eq!(max_intervals, 40);
            assert!(best_error > 1.0 && best_error.is_finite());
        }
        other => panic!("expected a mesh-limit error, got {other:?}"),
    }
}

#[test]
fn a_resolved_layer_converges_at_the_collocation_order() {
    // eps = 0.05: the layer is resolved by uniform meshes of 16..64 subintervals.
    let eps = 0.05;
    let sys = FnSystem::new(vec![2], move |_x, z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = -z[1] / eps
    })
    .linear();
    let bc = LinearConditions::new()
        .row(vec![Term::new(Endpoint::start(0), 0, 0, 1.0)], 0.0)
        .row(vec![Term::new(Endpoint::end(0), 0, 0, 1.0)], 1.0);
    let domain = Domain::interval(0.0, 1.0).unwrap();
    let prob = Problem::new(sys, bc, domain.clone()).unwrap();
    let exact = move |x: f64| (-(x / eps)).exp_m1() / (-(1.0 / eps)).exp_m1();
    let k = 3;
    let mut interior = Vec::new();
    for n in [16, 32, 64] {
        interior.push(errors_on_uniform_mesh(&prob, &domain, k, n, 0, 0, &exact).interior);
    }
    assert_order("interior", &interior, (k + 2) as f64, 0.4);
}

//! A smooth linear second-order problem with variable coefficients:
//! `u'' = -x u' + u + f(x)` on `[0, 1]`, `u(0) = 0`, `u(1) = sin(1) e`, exact `u = e^x sin x`.

mod common;
use bvp::*;
use common::*;

fn exact(x: f64) -> f64 {
    x.exp() * x.sin()
}
fn exact_d1(x: f64) -> f64 {
    x.exp() * (x.sin() + x.cos())
}

fn problem() -> (Problem<impl OdeSystem, LinearConditions>, Domain) {
    // u'' = 2 e^x cos x for this u; write u'' = -x u' + u + f.
    let f = |x: f64| 2.0 * x.exp() * x.cos() + x * exact_d1(x) - exact(x);
    let sys = FnSystem::new(vec![2], move |x, z: &[f64], _p: &[f64], out: &mut [f64]| {
        out[0] = -x * z[1] + z[0] + f(x);
    })
    .linear();
    let bc = LinearConditions::new()
        .row(vec![Term::new(Endpoint::start(0), 0, 0, 1.0)], 0.0)
        .row(vec![Term::new(Endpoint::end(0), 0, 0, 1.0)], exact(1.0));
    let domain = Domain::interval(0.0, 1.0).unwrap();
    (Problem::new(sys, bc, domain.clone()).unwrap(), domain)
}

#[test]
fn adaptive_solve_meets_the_tolerance() {
    let (prob, _) = problem();
    for k in 3..=7 {
        let opts = SolverOptions::default()
            .with_k(k)
            .unwrap()
            .with_tolerance(1e-9)
            .unwrap();
        let sol = solve(&prob, &opts).unwrap();
        for i in 0..=50 {
            let x = i as f64 / 50.0;
            let err = (sol.value(x, 0, 0).unwrap() - exact(x)).abs();
            assert!(
                err <= 1e-9 * (1.0 + exact(x).abs()),
                "k={k} x={x} err={err:e}"
            );
            let err1 = (sol.value(x, 0, 1).unwrap() - exact_d1(x)).abs();
            assert!(
                err1 <= 1e-9 * (1.0 + exact_d1(x).abs()),
                "k={k} x={x} err'={err1:e}"
            );
        }
        assert!(sol.diagnostics().scaled_error_estimate <= 1.0);
        // One Newton step solves the linear collocation equations to rounding.
        assert!(
            sol.diagnostics().residual < 1e-10,
            "k={k}: residual {:e}",
            sol.diagnostics().residual
        );
        assert_eq!(
            sol.diagnostics().newton_iterations,
            sol.diagnostics().mesh_iterations,
            "linear: one step per mesh solved"
        );
    }
}

#[test]
fn orders_match_theory_between_and_at_mesh_points() {
    let (prob, domain) = problem();
    for k in 2..=5 {
        let mut interior = Vec::new();
        let mut mesh = Vec::new();
        let mut deriv = Vec::new();
        // Coarse meshes for large k, so that errors stay well above rounding.
        let ns: &[usize] = if k <= 3 { &[2, 4, 8] } else { &[1, 2, 4] };
        for &n in ns {
            let e = errors_on_uniform_mesh(&prob, &domain, k, n, 0, 0, &exact);
            interior.push(e.interior);
            mesh.push(e.mesh);
            deriv.push(errors_on_uniform_mesh(&prob, &domain, k, n, 0, 1, &exact_d1).interior);
        }
        // u: O(h^(k+m)) between mesh points, O(h^(2k)) at them; u': O(h^(k+m-1)).
        assert_order(&format!("k={k} interior u"), &interior, (k + 2) as f64, 0.4);
        assert_order(&format!("k={k} mesh u"), &mesh, (2 * k) as f64, 0.6);
        assert_order(&format!("k={k} interior u'"), &deriv, (k + 1) as f64, 0.4);
    }
}

#[test]
fn diagnostics_and_mesh_serialise() {
    let (prob, _) = problem();
    let sol = solve(&prob, &SolverOptions::default()).unwrap();
    let d: serde_json::Value = serde_json::to_value(sol.diagnostics()).unwrap();
    for key in [
        "k",
        "intervals",
        "scaled_error_estimate",
        "error_estimate",
        "residual",
        "newton_iterations",
        "mesh_iterations",
        "condition_estimate",
        "solve_seconds",
    ] {
        assert!(d.get(key).is_some(), "missing {key}");
    }
    assert_eq!(
        d["intervals"].as_u64().unwrap() as usize,
        sol.mesh().intervals()
    );
    let m: serde_json::Value = serde_json::to_value(sol.mesh()).unwrap();
    let back: Mesh = serde_json::from_value(m).unwrap();
    assert_eq!(&back, sol.mesh());
}

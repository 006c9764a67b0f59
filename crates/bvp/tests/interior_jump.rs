//! An interface with jumps: `u'' = -u` on `[0, 1]` and `[1, 2]`, `u(0) = 0`, `u(2) = 0`,
//! `[u](1) = 1`, `[u'](1) = 1/2`. Exact: `u = A sin x` left, `u = B sin(x - 2)` right, with
//! `B sin(-1) - A sin 1 = 1` and `B cos(-1) - A cos 1 = 1/2`.

mod common;
use bvp::*;
use common::*;

fn coefficients() -> (f64, f64) {
    // [-sin1, sin(-1); -cos1, cos(-1)] [A; B] = [1; 1/2]
    let (s, c) = (1f64.sin(), 1f64.cos());
    let (a11, a12, a21, a22) = (-s, -s, -c, c);
    let det = a11 * a22 - a12 * a21;
    ((1.0 * a22 - a12 * 0.5) / det, (a11 * 0.5 - a21 * 1.0) / det)
}

fn exact(x: f64, right: bool) -> f64 {
    let (a, b) = coefficients();
    if right {
        b * (x - 2.0).sin()
    } else {
        a * x.sin()
    }
}

fn problem() -> (Problem<impl OdeSystem, LinearConditions>, Domain) {
    let sys = FnSystem::new(vec![2], |_x, z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = -z[0]
    })
    .linear();
    let (left, right) = (Endpoint::end(0), Endpoint::start(1));
    let bc = LinearConditions::new()
        .row(vec![Term::new(Endpoint::start(0), 0, 0, 1.0)], 0.0)
        .row(
            vec![Term::new(right, 0, 0, 1.0), Term::new(left, 0, 0, -1.0)],
            1.0,
        )
        .row(
            vec![Term::new(right, 0, 1, 1.0), Term::new(left, 0, 1, -1.0)],
            0.5,
        )
        .row(vec![Term::new(Endpoint::end(1), 0, 0, 1.0)], 0.0);
    let domain = Domain::new(vec![0.0, 1.0, 2.0]).unwrap();
    (Problem::new(sys, bc, domain.clone()).unwrap(), domain)
}

#[test]
fn both_sides_of_the_jump_to_tolerance() {
    let (prob, _) = problem();
    let sol = solve(
        &prob,
        &SolverOptions::default().with_tolerance(1e-10).unwrap(),
    )
    .unwrap();
    let jump =
        sol.value_in_region(1, 1.0, 0, 0).unwrap() - sol.value_in_region(0, 1.0, 0, 0).unwrap();
    assert!((jump - 1.0).abs() < 1e-10, "jump {jump}");
    for i in 0..=20 {
        let x = i as f64 / 10.0;
        let right = x > 1.0;
        let e = (sol.value(x, 0, 0).unwrap() - exact(x, right)).abs();
        if x != 1.0 {
            assert!(e < 1e-10, "x={x}: error {e:e}");
        }
    }
    assert_eq!(sol.diagnostics().intervals_per_region.len(), 2);
}

#[test]
fn jump_problem_orders_match_theory() {
    let (prob, domain) = problem();
    let k = 3;
    let mut interior = Vec::new();
    for n in [2, 4, 8] {
        // Region-aware exact solution: left for x <= 1 in region 0 (the helper samples interiors).
        interior.push(
            errors_on_uniform_mesh(&prob, &domain, k, n, 0, 0, &|x| exact(x, x > 1.0)).interior,
        );
    }
    assert_order("interior", &interior, (k + 2) as f64, 0.4);
}

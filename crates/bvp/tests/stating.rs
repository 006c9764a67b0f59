//! Stating a problem: region-aware closures with analytic Jacobians, the condition helpers, and
//! the nodes and states in bulk (faer, and nalgebra through the `nalgebra` feature, which the
//! crate's dev-dependency on itself turns on for every `cargo test`).

use bvp::*;

/// `u'' = -c_r` with `c = (1, 4)` on `[0, 1] | [1, 2]`, `u(0) = u(2) = 0`, `u`, `u'` continuous:
/// `u = -x^2/2 + 7x/4` left, `u = -2(x-1)^2 + 3(x-1)/4 + 5/4` right.
fn exact_jump(x: f64) -> f64 {
    if x < 1.0 {
        -0.5 * x * x + 1.75 * x
    } else {
        let s = x - 1.0;
        -2.0 * s * s + 0.75 * s + 1.25
    }
}

fn jump_problem() -> Problem<impl OdeSystem, LinearConditions> {
    let c = [1.0, 4.0];
    let sys = FnSystem::with_regions(
        vec![2],
        move |_x, r, _z: &[f64], _p: &[f64], f: &mut [f64]| f[0] = -c[r],
    )
    .linear();
    let bc = LinearConditions::new()
        .dirichlet(Endpoint::start(0), 0, 0.0)
        .continuous(0, 0, 0)
        .continuous(0, 0, 1)
        .dirichlet(Endpoint::end(1), 0, 0.0);
    Problem::new(sys, bc, Domain::new(vec![0.0, 1.0, 2.0]).unwrap()).unwrap()
}

#[test]
fn the_closure_sees_the_region_so_a_coefficient_can_jump() {
    let sol = solve(&jump_problem(), &SolverOptions::default()).unwrap();
    for i in 0..=200 {
        let x = 2.0 * (i as f64 + 0.37) / 201.0;
        let e = (sol.value(x, 0, 0).unwrap() - exact_jump(x)).abs();
        assert!(e < 1e-12, "x = {x}: error {e:e}");
    }
    // u'' is -1 left and -4 right of the interface.
    assert!((sol.value_in_region(0, 1.0, 0, 2).unwrap() + 1.0).abs() < 1e-10);
    assert!((sol.value_in_region(1, 1.0, 0, 2).unwrap() + 4.0).abs() < 1e-10);
}

/// Bratu with a region-dependent `lambda`: `u'' = -lambda_r e^u`.
fn bratu_regions(analytic: bool) -> Solution {
    let lambda = [1.0, 2.0];
    let rhs = move |_x: f64, r: usize, z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = -lambda[r] * z[0].exp()
    };
    let bc = LinearConditions::new()
        .dirichlet(Endpoint::start(0), 0, 0.0)
        .continuous(0, 0, 0)
        .continuous(0, 0, 1)
        .dirichlet(Endpoint::end(1), 0, 0.0);
    let domain = Domain::new(vec![0.0, 0.4, 1.0]).unwrap();
    let opts = SolverOptions::default().with_tolerance(1e-10).unwrap();
    if analytic {
        let sys = FnSystem::with_regions(vec![2], rhs).with_jacobian(
            move |_x, r, z: &[f64], _p: &[f64], dfdz: &mut [f64], _dfdp: &mut [f64]| {
                dfdz[0] = -lambda[r] * z[0].exp()
            },
        );
        solve(&Problem::new(sys, bc, domain).unwrap(), &opts).unwrap()
    } else {
        let sys = FnSystem::with_regions(vec![2], rhs);
        solve(&Problem::new(sys, bc, domain).unwrap(), &opts).unwrap()
    }
}

#[test]
fn an_analytic_jacobian_is_used_and_agrees_with_finite_differences() {
    let exact = bratu_regions(true);
    let fd = bratu_regions(false);
    for i in 0..=100 {
        let x = (i as f64 + 0.5) / 101.0;
        let (a, b) = (exact.value(x, 0, 0).unwrap(), fd.value(x, 0, 0).unwrap());
        assert!((a - b).abs() < 1e-9, "x = {x}: {a} vs {b}");
    }
    // A wrong "analytic" Jacobian must change the Newton history: the solver really calls it.
    let lambda = [1.0, 2.0];
    let sys = FnSystem::with_regions(
        vec![2],
        move |_x, r, z: &[f64], _p: &[f64], f: &mut [f64]| f[0] = -lambda[r] * z[0].exp(),
    )
    .with_jacobian(
        |_x, _r, _z: &[f64], _p: &[f64], dfdz: &mut [f64], _dfdp: &mut [f64]| dfdz[0] = 0.0,
    );
    let bc = LinearConditions::new()
        .dirichlet(Endpoint::start(0), 0, 0.0)
        .continuous(0, 0, 0)
        .continuous(0, 0, 1)
        .dirichlet(Endpoint::end(1), 0, 0.0);
    let prob = Problem::new(sys, bc, Domain::new(vec![0.0, 0.4, 1.0]).unwrap()).unwrap();
    let opts = SolverOptions::default().with_tolerance(1e-10).unwrap();
    match solve(&prob, &opts) {
        Ok(s) => assert!(
            s.diagnostics().newton_iterations > exact.diagnostics().newton_iterations,
            "a zero Jacobian cannot converge as fast as the true one"
        ),
        Err(e) => assert!(matches!(e, BvpError::NewtonDiverged { .. }), "{e}"),
    }
}

#[test]
fn nodes_and_states_in_bulk_match_pointwise_evaluation() {
    // The (2, 1) system of tests/mixed_order.rs: u = cos x, v = x^2.
    let sys = FnSystem::new(vec![2, 1], |x, z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = z[2] - x.cos() - x * x;
        f[1] = -z[0] + 2.0 * x + x.cos();
    })
    .linear();
    let bc = LinearConditions::new()
        .dirichlet(Endpoint::start(0), 0, 1.0)
        .derivative(Endpoint::end(0), 0, 1, -(1f64.sin()))
        .dirichlet(Endpoint::start(0), 1, 0.0);
    let prob = Problem::new(sys, bc, Domain::interval(0.0, 1.0).unwrap()).unwrap();
    let sol = solve(&prob, &SolverOptions::default()).unwrap();
    let (x, y) = (sol.nodes(), sol.states());
    assert_eq!(x.len(), sol.diagnostics().intervals + 1);
    assert_eq!((y.nrows(), y.ncols()), (3, x.len()));
    assert!(x.windows(2).all(|w| w[1] > w[0]));
    for (j, &xj) in x.iter().enumerate() {
        assert!((y[(0, j)] - xj.cos()).abs() < 1e-8);
        assert!((y[(1, j)] + xj.sin()).abs() < 1e-8);
        assert!((y[(2, j)] - xj * xj).abs() < 1e-8);
    }
    let xs: Vec<f64> = (0..37).map(|i| (i as f64 + 0.3) / 37.0).collect();
    let at = sol.states_at(&xs).unwrap();
    let mut state = [0.0; 3];
    for (j, &xj) in xs.iter().enumerate() {
        sol.state_in_region(0, xj, &mut state).unwrap();
        for i in 0..3 {
            assert_eq!(at[(i, j)], state[i]);
        }
    }
    assert!(matches!(
        sol.states_at(&[0.5, f64::NAN]),
        Err(BvpError::OutsideDomain { .. })
    ));
}

#[test]
fn an_interface_node_appears_once_per_side_with_its_own_state() {
    // u'' = 0, u(0) = 0, u(2) = 2, u continuous at 1, u' jumping by 1: slopes 1/2 and 3/2.
    let sys = FnSystem::new(vec![2], |_x, _z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = 0.0
    })
    .linear();
    let bc = LinearConditions::new()
        .dirichlet(Endpoint::start(0), 0, 0.0)
        .continuous(0, 0, 0)
        .jump(0, 0, 1, 1.0)
        .dirichlet(Endpoint::end(1), 0, 2.0);
    let prob = Problem::new(sys, bc, Domain::new(vec![0.0, 1.0, 2.0]).unwrap()).unwrap();
    let sol = solve(&prob, &SolverOptions::default()).unwrap();
    let (x, regions, y) = (sol.nodes(), sol.node_regions(), sol.states());
    let at_one: Vec<usize> = (0..x.len()).filter(|&j| x[j] == 1.0).collect();
    assert_eq!(at_one.len(), 2);
    assert_eq!((regions[at_one[0]], regions[at_one[1]]), (0, 1));
    assert!((y[(1, at_one[0])] - 0.5).abs() < 1e-12);
    assert!((y[(1, at_one[1])] - 1.5).abs() < 1e-12);
    assert!((y[(0, at_one[0])] - y[(0, at_one[1])]).abs() < 1e-12);
}

#[test]
fn periodic_and_robin_helpers_state_what_they_say() {
    // u'' - u = -2 cos x + 0 on [0, 2 pi], periodic: u = cos x.
    let sys = FnSystem::new(vec![2], |x, z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = z[0] - 2.0 * x.cos()
    })
    .linear();
    let domain = Domain::new(vec![0.0, 2.0, 2.0 * std::f64::consts::PI]).unwrap();
    let bc = LinearConditions::new()
        .periodic(&domain, 0, 0)
        .periodic(&domain, 0, 1)
        .continuous(0, 0, 0)
        .continuous(0, 0, 1);
    let opts = SolverOptions::default().with_tolerance(1e-10).unwrap();
    let sol = solve(&Problem::new(sys, bc, domain).unwrap(), &opts).unwrap();
    for i in 0..50 {
        let x = 2.0 * std::f64::consts::PI * (i as f64 + 0.41) / 50.0;
        assert!((sol.value(x, 0, 0).unwrap() - x.cos()).abs() < 1e-9);
    }
    // u'' = u on [0, 1], u(0) = 1, u'(1) + 2 u(1) = 3 e: u = e^x.
    let sys = FnSystem::new(vec![2], |_x, z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = z[0]
    })
    .linear();
    let e = 1f64.exp();
    let bc = LinearConditions::new()
        .dirichlet(Endpoint::start(0), 0, 1.0)
        .robin(Endpoint::end(0), 0, 2.0, 1.0, 3.0 * e);
    let sol = solve(
        &Problem::new(sys, bc, Domain::interval(0.0, 1.0).unwrap()).unwrap(),
        &opts,
    )
    .unwrap();
    assert!((sol.value(0.5, 0, 0).unwrap() - 0.5f64.exp()).abs() < 1e-9);
}

#[test]
fn helpers_that_name_a_missing_derivative_are_refused_by_the_problem() {
    let sys = FnSystem::new(vec![2], |_x, _z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = 0.0
    });
    let bc = LinearConditions::new()
        .dirichlet(Endpoint::start(0), 0, 0.0)
        .derivative(Endpoint::end(0), 0, 2, 1.0);
    assert!(matches!(
        Problem::new(sys, bc, Domain::interval(0.0, 1.0).unwrap()),
        Err(BvpError::DimensionMismatch { .. })
    ));
}

#[test]
fn nalgebra_matrices_equal_the_faer_ones() {
    let sol = solve(&jump_problem(), &SolverOptions::default()).unwrap();
    let (x, y) = (sol.nodes(), sol.states());
    let (xn, yn) = (sol.nodes_dvector(), sol.states_dmatrix());
    assert_eq!(xn.len(), x.len());
    assert_eq!((yn.nrows(), yn.ncols()), (y.nrows(), y.ncols()));
    for j in 0..x.len() {
        assert_eq!(xn[j], x[j]);
        for i in 0..y.nrows() {
            assert_eq!(yn[(i, j)], y[(i, j)]);
        }
    }
    let xs = [0.1, 0.99, 1.0, 1.7];
    let (a, b) = (
        sol.states_at(&xs).unwrap(),
        sol.states_at_dmatrix(&xs).unwrap(),
    );
    for j in 0..xs.len() {
        for i in 0..2 {
            assert_eq!(a[(i, j)], b[(i, j)]);
        }
        assert!((b[(0, j)] - exact_jump(xs[j])).abs() < 1e-12);
    }
}

#[test]
fn a_uniform_start_fits_any_domain_end() {
    // `a + (b - a) * 3 / 3` misses `b = 1.7381387220055546` by rounding; the uniform starting
    // mesh used to end there and the solve was refused as a mesh mismatch (found by
    // tests/solver_properties.rs).
    let b = 1.738_138_722_005_554_6;
    let domain = Domain::interval(0.0, b).unwrap();
    let mesh = Mesh::uniform(&domain, 3);
    assert!(mesh.fits(&domain));
    let sys = FnSystem::new(vec![1], |_x, _z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = 1.0
    })
    .linear();
    let bc = LinearConditions::new().dirichlet(Endpoint::start(0), 0, 0.0);
    let opts = SolverOptions {
        initial_intervals: 3,
        ..Default::default()
    };
    let sol = solve(&Problem::new(sys, bc, domain).unwrap(), &opts).unwrap();
    assert!((sol.value(b, 0, 0).unwrap() - b).abs() < 1e-12);
}

/// `u'' = 0`, `u(0)^2 = 4`, `u'(1) = 1` from `u = 1 + x`, with the conditions' Jacobian scaled by
/// `scale` (1: exact).
fn nonlinear_conditions(scale: f64) -> Result<Solution, BvpError> {
    let sys = FnSystem::new(vec![2], |_x, _z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = 0.0
    });
    let (a, b) = (Endpoint::start(0), Endpoint::end(0));
    let bc = FnConditions::new(2, move |y: &EndValues<'_>, _p: &[f64], g: &mut [f64]| {
        g[0] = y.get(a, 0, 0).powi(2) - 4.0;
        g[1] = y.get(b, 0, 1) - 1.0;
    })
    .with_jacobian(
        move |y: &EndValues<'_>, _p: &[f64], dgdy: &mut [f64], _dgdp: &mut [f64]| {
            let ny = y.as_slice().len();
            dgdy[y.index(a, 0, 0)] = scale * 2.0 * y.get(a, 0, 0);
            dgdy[ny + y.index(b, 0, 1)] = 1.0;
        },
    );
    let guess = |x: f64, _r: usize, z: &mut [f64]| z.copy_from_slice(&[1.0 + x, 1.0]);
    let prob = Problem::new(sys, bc, Domain::interval(0.0, 1.0).unwrap()).unwrap();
    solve_from(
        &prob,
        &SolverOptions::default().with_tolerance(1e-10).unwrap(),
        &Start::default().guess(&guess),
    )
}

#[test]
fn an_analytic_conditions_jacobian_is_used() {
    let exact = nonlinear_conditions(1.0).unwrap();
    assert!((exact.value(0.3, 0, 0).unwrap() - 2.3).abs() < 1e-10);
    // A Jacobian off by a factor of 3 still converges (to the same answer), but only linearly.
    match nonlinear_conditions(3.0) {
        Ok(s) => {
            assert!((s.value(0.3, 0, 0).unwrap() - 2.3).abs() < 1e-8);
            assert!(
                s.diagnostics().newton_iterations > exact.diagnostics().newton_iterations,
                "{} vs {}",
                s.diagnostics().newton_iterations,
                exact.diagnostics().newton_iterations
            );
        }
        Err(e) => assert!(matches!(e, BvpError::NewtonDiverged { .. }), "{e}"),
    }
}

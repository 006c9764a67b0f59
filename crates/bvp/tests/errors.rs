//! Bad input gets a typed error carrying its values, never a panic: each variant of `BvpError`
//! that set-up or a solve can produce, on a small problem with a known answer otherwise.

use bvp::*;

fn conditions() -> LinearConditions {
    LinearConditions::new()
        .row(vec![Term::new(Endpoint::start(0), 0, 0, 1.0)], 0.0)
        .row(vec![Term::new(Endpoint::end(0), 0, 0, 1.0)], 1.0)
}

#[test]
fn a_nan_from_the_right_hand_side_is_reported_with_its_place() {
    let sys = FnSystem::new(vec![2], |x, _z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = if x > 0.5 { f64::NAN } else { 0.0 }
    });
    let prob = Problem::new(sys, conditions(), Domain::interval(0.0, 1.0).unwrap()).unwrap();
    match solve(&prob, &SolverOptions::default()) {
        Err(BvpError::NonFinite {
            function,
            x,
            region,
        }) => {
            assert_eq!(function, "rhs");
            assert!(x > 0.5 && x <= 1.0);
            assert_eq!(region, 0);
        }
        other => panic!(
            "expected NonFinite, got {:?}",
            other.map(|s| s.diagnostics().clone())
        ),
    }
}

#[test]
fn an_infinite_condition_residual_is_reported() {
    let sys = FnSystem::new(vec![2], |_x, _z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = 0.0
    })
    .linear();
    let bc = FnConditions::new(2, |y: &EndValues<'_>, _p: &[f64], g: &mut [f64]| {
        g[0] = y.get(Endpoint::start(0), 0, 0);
        g[1] = f64::INFINITY;
    });
    let prob = Problem::new(sys, bc, Domain::interval(0.0, 1.0).unwrap()).unwrap();
    assert!(matches!(
        solve(&prob, &SolverOptions::default()),
        Err(BvpError::NonFinite {
            function: "conditions",
            ..
        })
    ));
}

#[test]
fn options_out_of_range_name_the_option() {
    for (opts, name) in [
        (
            SolverOptions {
                k: 0,
                ..Default::default()
            },
            "k",
        ),
        (
            SolverOptions {
                k: 8,
                ..Default::default()
            },
            "k",
        ),
        (
            SolverOptions {
                atol: f64::NAN,
                ..Default::default()
            },
            "atol",
        ),
        (
            SolverOptions {
                rtol: -1.0,
                ..Default::default()
            },
            "rtol",
        ),
        (
            SolverOptions {
                atol: 0.0,
                rtol: 0.0,
                ..Default::default()
            },
            "atol + rtol",
        ),
        (
            SolverOptions {
                rtol: 1e-16,
                ..Default::default()
            },
            "rtol",
        ),
        (
            SolverOptions {
                initial_intervals: 0,
                ..Default::default()
            },
            "initial_intervals",
        ),
        (
            SolverOptions {
                max_condition_estimate: 0.5,
                ..Default::default()
            },
            "max_condition_estimate",
        ),
        (
            SolverOptions {
                min_damping: 0.0,
                ..Default::default()
            },
            "min_damping",
        ),
        (
            SolverOptions {
                max_mesh_iterations: 0,
                ..Default::default()
            },
            "max_mesh_iterations",
        ),
    ] {
        match opts.validate() {
            Err(BvpError::InvalidInput { name: n, .. }) => assert_eq!(n, name),
            other => panic!("{name}: expected InvalidInput, got {other:?}"),
        }
    }
}

#[test]
fn malformed_problems_are_refused_at_set_up() {
    // Breakpoints not increasing, or not finite.
    assert!(matches!(
        Domain::new(vec![0.0, 0.0]),
        Err(BvpError::InvalidInput { .. })
    ));
    assert!(matches!(
        Domain::new(vec![0.0, f64::INFINITY]),
        Err(BvpError::InvalidInput { .. })
    ));
    assert!(matches!(
        Domain::new(vec![1.0]),
        Err(BvpError::DimensionMismatch { .. })
    ));
    // A condition on a derivative the component does not have, a component or region that does
    // not exist, a non-finite coefficient.
    let sys = || {
        FnSystem::new(vec![2], |_x, _z: &[f64], _p: &[f64], f: &mut [f64]| {
            f[0] = 0.0
        })
        .linear()
    };
    let domain = || Domain::interval(0.0, 1.0).unwrap();
    let bad = [
        LinearConditions::new()
            .row(vec![Term::new(Endpoint::start(0), 0, 2, 1.0)], 0.0)
            .row(vec![], 0.0),
        LinearConditions::new()
            .row(vec![Term::new(Endpoint::start(0), 1, 0, 1.0)], 0.0)
            .row(vec![], 0.0),
        LinearConditions::new()
            .row(vec![Term::new(Endpoint::end(1), 0, 0, 1.0)], 0.0)
            .row(vec![], 0.0),
        LinearConditions::new()
            .row(vec![Term::new(Endpoint::start(0), 0, 0, f64::NAN)], 0.0)
            .row(vec![], 0.0),
    ];
    for bc in bad {
        assert!(Problem::new(sys(), bc, domain()).is_err());
    }
    // Order zero.
    let zero = FnSystem::new(vec![0], |_x, _z: &[f64], _p: &[f64], _f: &mut [f64]| {});
    assert!(matches!(
        Problem::new(zero, LinearConditions::new(), domain()),
        Err(BvpError::InvalidInput { .. })
    ));
}

#[test]
fn evaluating_outside_the_domain_or_a_missing_component_is_an_error() {
    let sys = FnSystem::new(vec![2], |_x, _z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = 0.0
    })
    .linear();
    let prob = Problem::new(sys, conditions(), Domain::interval(0.0, 1.0).unwrap()).unwrap();
    let sol = solve(&prob, &SolverOptions::default()).unwrap();
    assert!((sol.value(0.25, 0, 0).unwrap() - 0.25).abs() < 1e-12);
    assert!(matches!(
        sol.value(1.5, 0, 0),
        Err(BvpError::OutsideDomain { .. })
    ));
    assert!(matches!(
        sol.value(f64::NAN, 0, 0),
        Err(BvpError::OutsideDomain { .. })
    ));
    assert!(matches!(
        sol.value(0.5, 1, 0),
        Err(BvpError::DimensionMismatch { .. })
    ));
    assert!(matches!(
        sol.value(0.5, 0, 3),
        Err(BvpError::DimensionMismatch { .. })
    ));
    let mut state = [0.0; 3];
    assert!(matches!(
        sol.state_in_region(0, 0.5, &mut state),
        Err(BvpError::DimensionMismatch { .. })
    ));
}

#[test]
fn a_starting_mesh_that_does_not_fit_the_domain_is_refused() {
    let sys = FnSystem::new(vec![2], |_x, _z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = 0.0
    })
    .linear();
    let prob = Problem::new(sys, conditions(), Domain::interval(0.0, 1.0).unwrap()).unwrap();
    let bad = Mesh::from_points(vec![vec![0.0, 0.7, 0.5, 1.0]]);
    assert!(matches!(
        solve_from(
            &prob,
            &SolverOptions::default(),
            &Start::default().mesh(bad)
        ),
        Err(BvpError::DimensionMismatch { .. })
    ));
    let wrong_params = Start::default().parameters(vec![1.0]);
    assert!(matches!(
        solve_from(&prob, &SolverOptions::default(), &wrong_params),
        Err(BvpError::DimensionMismatch { .. })
    ));
}

//! An eigenvalue problem with the eigenvalue as unknown parameter: `u'' = -lambda u` on
//! `[0, pi]`, `u(0) = u(pi) = 0`, normalised by `u'(0) = 1`. Eigenpairs `lambda = n^2`,
//! `u = sin(n x) / n`.

use bvp::*;
use std::f64::consts::PI;

fn problem() -> Problem<impl OdeSystem, LinearConditions> {
    let sys = FnSystem::new(vec![2], |_x, z: &[f64], p: &[f64], f: &mut [f64]| {
        f[0] = -p[0] * z[0]
    })
    .with_parameters(1);
    let bc = LinearConditions::new()
        .row(vec![Term::new(Endpoint::start(0), 0, 0, 1.0)], 0.0)
        .row(vec![Term::new(Endpoint::start(0), 0, 1, 1.0)], 1.0)
        .row(vec![Term::new(Endpoint::end(0), 0, 0, 1.0)], 0.0);
    Problem::new(sys, bc, Domain::interval(0.0, PI).unwrap()).unwrap()
}

fn solve_near(n: f64, lambda0: f64) -> Solution {
    let guess = move |x: f64, _r: usize, z: &mut [f64]| {
        z[0] = (n * x).sin() / n;
        z[1] = (n * x).cos();
    };
    let start = Start::default().guess(&guess).parameters(vec![lambda0]);
    solve_from(
        &problem(),
        &SolverOptions::default().with_tolerance(1e-10).unwrap(),
        &start,
    )
    .unwrap()
}

#[test]
fn first_and_second_eigenpairs() {
    for (n, l0) in [(1.0, 1.3), (2.0, 3.6)] {
        let sol = solve_near(n, l0);
        let lambda = sol.parameters()[0];
        assert!((lambda - n * n).abs() < 1e-9, "n={n}: lambda = {lambda}");
        for i in 0..=10 {
            let x = PI * i as f64 / 10.0;
            assert!((sol.value(x, 0, 0).unwrap() - (n * x).sin() / n).abs() < 1e-9);
        }
    }
}

#[test]
fn wrong_number_of_conditions_is_a_dimension_error() {
    let sys = FnSystem::new(vec![2], |_x, z: &[f64], p: &[f64], f: &mut [f64]| {
        f[0] = -p[0] * z[0]
    })
    .with_parameters(1);
    let bc = LinearConditions::new()
        .row(vec![Term::new(Endpoint::start(0), 0, 0, 1.0)], 0.0)
        .row(vec![Term::new(Endpoint::end(0), 0, 0, 1.0)], 0.0);
    match Problem::new(sys, bc, Domain::interval(0.0, PI).unwrap()) {
        Err(BvpError::DimensionMismatch {
            expected: 3,
            got: 2,
            ..
        }) => {}
        other => panic!("expected a dimension mismatch, got {:?}", other.err()),
    }
}

#[test]
fn eigenvalue_converges_at_the_mesh_point_order() {
    // The eigenvalue is fixed by end values, so it inherits the O(h^(2k)) superconvergence.
    let mut errors = Vec::new();
    let k = 2;
    for n in [2, 4, 8] {
        let guess = |x: f64, _r: usize, z: &mut [f64]| {
            z[0] = x.sin();
            z[1] = x.cos();
        };
        let start = Start::default()
            .guess(&guess)
            .parameters(vec![1.2])
            .mesh(Mesh::uniform(&Domain::interval(0.0, PI).unwrap(), n));
        let opts = SolverOptions {
            k,
            ..Default::default()
        };
        let sol = solve_on_mesh(&problem(), &opts, &start).unwrap();
        errors.push((sol.parameters()[0] - 1.0).abs());
    }
    let orders: Vec<f64> = errors.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
    assert!(
        orders[orders.len() - 1] >= (2 * k) as f64 - 0.6,
        "orders {orders:?} from {errors:?}"
    );
}

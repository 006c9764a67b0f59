//! Linear systems declared with constant coefficients ([`FnSystem::constant_coefficients`]):
//! the solver condenses once per region and subinterval width and reuses the blocks. The
//! answers must be those of the same system without the declaration, region by region (the
//! coefficients jump at the interface here), and meet the tolerance against an exact solution
//! on a dense grid of points that are not mesh points.

use bvp::*;

/// `u'' = -4 u + x^2` on `[0, 1]`, `u(0) = u(1) = 0`: constant coefficients, a forcing that
/// varies. Exact `u = x^2/4 - 1/8 + cos(2x)/8 + B sin(2x)`.
fn exact(x: f64) -> f64 {
    let b = -((2.0f64).cos() / 8.0 + 1.0 / 8.0) / (2.0f64).sin();
    x * x / 4.0 - 1.0 / 8.0 + (2.0 * x).cos() / 8.0 + b * (2.0 * x).sin()
}

fn single_region(declared: bool) -> Problem<impl OdeSystem, LinearConditions> {
    let sys = FnSystem::new(vec![2], |x, z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = -4.0 * z[0] + x * x;
    })
    .with_jacobian(|_x, _r, _z: &[f64], _p: &[f64], d: &mut [f64], _: &mut [f64]| d[0] = -4.0);
    let sys = if declared {
        sys.constant_coefficients()
    } else {
        sys.linear()
    };
    let bc = LinearConditions::new()
        .dirichlet(Endpoint::start(0), 0, 0.0)
        .dirichlet(Endpoint::end(0), 0, 0.0);
    Problem::new(sys, bc, Domain::interval(0.0, 1.0).unwrap()).unwrap()
}

/// `u'''' = -c_r u'' - u + sin(3x)` on `[0, 1] | [1, 2]` with `c_0 = 2`, `c_1 = 30`: the
/// coefficient jumps at the interface, where `u .. u'''` are continuous; `u = u'' = 0` at both
/// ends.
fn two_regions(declared: bool) -> Problem<impl OdeSystem, LinearConditions> {
    let c = [2.0, 30.0];
    let sys = FnSystem::with_regions(
        vec![4],
        move |x, r, z: &[f64], _p: &[f64], f: &mut [f64]| {
            f[0] = -c[r] * z[2] - z[0] + (3.0 * x).sin();
        },
    )
    .with_jacobian(
        move |_x, r, _z: &[f64], _p: &[f64], d: &mut [f64], _: &mut [f64]| {
            d[0] = -1.0;
            d[2] = -c[r];
        },
    );
    let sys = if declared {
        sys.constant_coefficients()
    } else {
        sys.linear()
    };
    let (a, b) = (Endpoint::start(0), Endpoint::end(1));
    let mut bc = LinearConditions::new()
        .dirichlet(a, 0, 0.0)
        .derivative(a, 0, 2, 0.0)
        .dirichlet(b, 0, 0.0)
        .derivative(b, 0, 2, 0.0);
    for j in 0..4 {
        bc = bc.row(
            vec![
                Term::new(Endpoint::start(1), 0, j, 1.0),
                Term::new(Endpoint::end(0), 0, j, -1.0),
            ],
            0.0,
        );
    }
    Problem::new(sys, bc, Domain::new(vec![0.0, 1.0, 2.0]).unwrap()).unwrap()
}

/// Points `(i + 0.37) / n` of `[a, b]`, none a mesh point of the meshes these solves reach.
fn dense(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| a + (b - a) * (i as f64 + 0.37) / n as f64)
        .collect()
}

#[test]
fn declared_constant_coefficients_meet_the_tolerance_off_the_mesh() {
    let prob = single_region(true);
    for k in 3..=7 {
        for tol in [1e-6, 1e-10] {
            let opts = SolverOptions::default()
                .with_k(k)
                .unwrap()
                .with_tolerance(tol)
                .unwrap();
            let sol = solve(&prob, &opts).unwrap();
            for x in dense(0.0, 1.0, 997) {
                let u = exact(x);
                let err = (sol.value(x, 0, 0).unwrap() - u).abs();
                assert!(
                    err <= tol * (1.0 + u.abs()),
                    "k={k} tol={tol:e} x={x} err={err:e}"
                );
            }
        }
    }
}

#[test]
fn declaring_constant_coefficients_changes_nothing_but_rounding() {
    let (declared, plain) = (two_regions(true), two_regions(false));
    for k in 3..=7 {
        for tol in [1e-6, 1e-9] {
            let opts = SolverOptions::default()
                .with_k(k)
                .unwrap()
                .with_tolerance(tol)
                .unwrap();
            let a = solve(&declared, &opts).unwrap();
            let b = solve(&plain, &opts).unwrap();
            assert_eq!(
                a.diagnostics().intervals_per_region,
                b.diagnostics().intervals_per_region,
                "k={k} tol={tol:e}"
            );
            let scale = dense(0.0, 2.0, 1001)
                .iter()
                .map(|&x| b.value(x, 0, 0).unwrap().abs())
                .fold(0.0, f64::max);
            for x in dense(0.0, 2.0, 1001) {
                for j in 0..4 {
                    let (va, vb) = (a.value(x, 0, j).unwrap(), b.value(x, 0, j).unwrap());
                    assert!(
                        (va - vb).abs() <= 1e-11 * scale.max(vb.abs()) * 30f64.powi(j as i32),
                        "k={k} tol={tol:e} x={x} j={j}: {va:e} against {vb:e}"
                    );
                }
            }
        }
    }
}

#[test]
fn constant_coefficients_on_a_fixed_nonuniform_mesh_match_the_plain_solve() {
    // Subintervals of four different widths, then each halved: the halves share a block.
    let mesh = Mesh::from_points(vec![vec![0.0, 0.1, 0.35, 0.45, 1.0]]).halved();
    let opts = SolverOptions::default().with_k(5).unwrap();
    let start = Start::default().mesh(mesh);
    let a = solve_on_mesh(&single_region(true), &opts, &start).unwrap();
    let b = solve_on_mesh(&single_region(false), &opts, &start).unwrap();
    for x in dense(0.0, 1.0, 499) {
        let (va, vb) = (a.value(x, 0, 0).unwrap(), b.value(x, 0, 0).unwrap());
        assert!((va - vb).abs() <= 1e-14, "x={x}: {va:e} against {vb:e}");
    }
}

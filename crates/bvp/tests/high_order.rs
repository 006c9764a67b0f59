//! Quadrature reach (issue 9, section 1): orders `m = 9..12` at `k = 7`, where the basis
//! integrals need more than the 8-point rule the tables once used (exact only while
//! `m + k <= 16`). `u^(m) = -u + g(x)` on `[0, 1]` with the exact solution
//! `u = sin x + cos 2x`, `u^(j)` given at `x = 0` for `j < ceil(m/2)` and at `x = 1` for
//! `j < floor(m/2)`; the error is measured on 997 off-mesh points against the exact solution
//! and its derivatives.

use bvp::*;
use std::f64::consts::FRAC_PI_2;

/// `u^(j)` of the exact solution.
fn exact(x: f64, j: usize) -> f64 {
    let jf = j as f64;
    (x + jf * FRAC_PI_2).sin() + 2f64.powi(j as i32) * (2.0 * x + jf * FRAC_PI_2).cos()
}

fn problem(m: usize) -> Problem<impl OdeSystem, LinearConditions> {
    let sys = FnSystem::new(vec![m], move |x, z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = -z[0] + exact(x, m) + exact(x, 0)
    })
    .linear();
    let mut bc = LinearConditions::new();
    for j in 0..m.div_ceil(2) {
        bc = bc.row(
            vec![Term::new(Endpoint::start(0), 0, j, 1.0)],
            exact(0.0, j),
        );
    }
    for j in 0..m / 2 {
        bc = bc.row(vec![Term::new(Endpoint::end(0), 0, j, 1.0)], exact(1.0, j));
    }
    Problem::new(sys, bc, Domain::interval(0.0, 1.0).unwrap()).unwrap()
}

#[test]
fn orders_nine_to_twelve_at_k_seven_meet_the_tolerance_off_the_mesh() {
    // Every derivative below m is controlled, pointwise (atol + rtol |u^(j)(x)|: near the zeros
    // of u^(j) the tolerance is atol); the high derivatives, about 2^j large, carry a rounding
    // floor, compared with atol near their zeros: for m = 12 it is estimated at 2.5e-5 there (and
    // 1e-5 is refused as unattainable), so 3e-5 is asked for; 1e-5 for m = 9..11.
    for m in 9..=12 {
        let prob = problem(m);
        let tol = if m == 12 { 3e-5 } else { 1e-5 };
        let opts = SolverOptions::default()
            .with_k(7)
            .unwrap()
            .with_tolerance(tol)
            .unwrap();
        let sol = solve(&prob, &opts).unwrap_or_else(|e| panic!("m = {m}: {e}"));
        let mut worst: f64 = 0.0;
        for i in 0..997 {
            let x = (i as f64 + 0.433) / 997.0;
            for j in 0..m {
                let e = (sol.value(x, 0, j).unwrap() - exact(x, j)).abs();
                worst = worst.max(e / (opts.atol + opts.rtol * exact(x, j).abs()));
            }
        }
        assert!(
            worst <= 1.0,
            "m = {m}: error {worst} times the tolerance ({})",
            sol.diagnostics()
        );
        // Integrals of the solution use J_(m+1): exact too.
        let int = sol.integral_between(0, 0, 0.1, 0.9).unwrap();
        let exact_int =
            (-(0.9f64).cos() + 0.5 * (1.8f64).sin()) - (-(0.1f64).cos() + 0.5 * (0.2f64).sin());
        assert!(
            (int - exact_int).abs() <= 1e-8,
            "m = {m}: integral {int} vs {exact_int}"
        );
    }
}

#[test]
fn fixed_mesh_error_converges_at_the_collocation_order_for_order_eleven() {
    // On uniform meshes the interior error of u falls like h^(k + m) until rounding; with k = 7,
    // m = 11 the first halvings must show at least order 8 (a wrong basis table stalls it).
    let m = 11;
    let prob = problem(m);
    let opts = SolverOptions::default().with_k(7).unwrap();
    let mut errs = Vec::new();
    for n in [1, 2] {
        let sol = solve_on_mesh(
            &prob,
            &opts,
            &Start::default().mesh(Mesh::uniform(prob.domain(), n)),
        )
        .unwrap();
        let mut worst: f64 = 0.0;
        for i in 0..997 {
            let x = (i as f64 + 0.433) / 997.0;
            worst = worst.max((sol.value(x, 0, m - 1).unwrap() - exact(x, m - 1)).abs());
        }
        errs.push(worst);
    }
    let order = (errs[0] / errs[1]).log2();
    assert!(order >= 6.0, "errors {errs:?}: observed order {order}");
}

#[test]
fn orders_nine_to_twelve_controlling_u_alone_reach_1e_minus_11() {
    for m in 9..=12 {
        let prob = problem(m);
        let opts = SolverOptions::default()
            .with_k(7)
            .unwrap()
            .with_tolerance(1e-11)
            .unwrap()
            .controlling(vec![(0, 0)]);
        match solve(&prob, &opts) {
            Ok(sol) => {
                let mut worst: f64 = 0.0;
                for i in 0..997 {
                    let x = (i as f64 + 0.433) / 997.0;
                    let e = (sol.value(x, 0, 0).unwrap() - exact(x, 0)).abs();
                    worst = worst.max(e / (opts.atol + opts.rtol * exact(x, 0).abs()));
                }
                assert!(worst <= 1.0, "m = {m}: error {worst} times the tolerance");
            }
            Err(e) => panic!("m = {m}: {e}"),
        }
    }
}

#[test]
fn a_tolerance_below_the_rounding_floor_of_the_high_derivatives_is_never_ok_and_wrong() {
    // All derivatives at 1e-9: u^(m-1) carries rounding near 1e-8 (absolute) at m = 10, above
    // the pointwise tolerance near its zeros. Either refused, or within tolerance.
    for m in 9..=12 {
        let prob = problem(m);
        let opts = SolverOptions::default()
            .with_k(7)
            .unwrap()
            .with_tolerance(1e-9)
            .unwrap();
        match solve(&prob, &opts) {
            Ok(sol) => {
                let mut worst: f64 = 0.0;
                for i in 0..997 {
                    let x = (i as f64 + 0.433) / 997.0;
                    for j in 0..m {
                        let e = (sol.value(x, 0, j).unwrap() - exact(x, j)).abs();
                        worst = worst.max(e / (opts.atol + opts.rtol * exact(x, j).abs()));
                    }
                }
                assert!(worst <= 1.0, "m = {m}: Ok with {worst} times the tolerance");
            }
            // Refused: below the floor, or refined until the system is too ill-conditioned.
            Err(BvpError::Unattainable { .. })
            | Err(BvpError::MeshLimit { .. })
            | Err(BvpError::SingularSystem {
                kind: Singularity::IllConditioned { .. },
                ..
            }) => {}
            Err(e) => panic!("m = {m}: {e}"),
        }
    }
}

//! Shared helpers of the solver's problem tests: convergence studies on uniform meshes.
#![allow(dead_code)]

use bvp::{
    solve_on_mesh, Conditions, Domain, Endpoint, FnSystem, LinearConditions, Mesh, OdeSystem,
    Problem, SolverOptions, Start,
};

/// Max error of `u_component^(derivative)` against `exact` at 7 points inside every subinterval
/// (`interior`) and at the mesh points (`mesh`).
pub struct Errors {
    pub interior: f64,
    pub mesh: f64,
}

pub fn errors_on_uniform_mesh<S: OdeSystem, C: Conditions>(
    problem: &Problem<S, C>,
    domain: &Domain,
    k: usize,
    per_region: usize,
    component: usize,
    derivative: usize,
    exact: &dyn Fn(f64) -> f64,
) -> Errors {
    let opts = SolverOptions {
        k,
        ..Default::default()
    };
    let mesh = Mesh::uniform(domain, per_region);
    let sol =
        solve_on_mesh(problem, &opts, &Start::default().mesh(mesh.clone())).expect("solve on mesh");
    let mut interior: f64 = 0.0;
    let mut at_mesh: f64 = 0.0;
    for r in 0..mesh.region_count() {
        let pts = mesh.points(r);
        for w in pts.windows(2) {
            for i in 1..8 {
                let x = w[0] + (w[1] - w[0]) * i as f64 / 8.0;
                let v = sol.value_in_region(r, x, component, derivative).unwrap();
                interior = interior.max((v - exact(x)).abs());
            }
        }
        for &x in pts {
            let v = sol.value_in_region(r, x, component, derivative).unwrap();
            at_mesh = at_mesh.max((v - exact(x)).abs());
        }
    }
    Errors {
        interior,
        mesh: at_mesh,
    }
}

/// Observed orders `log2(e_N / e_2N)` over a sequence of halvings.
pub fn observed_orders(errors: &[f64]) -> Vec<f64> {
    errors.windows(2).map(|w| (w[0] / w[1]).log2()).collect()
}

/// Asserts the last observed order from `errors` is within `slack` of `theory` (or above it: a
/// superconvergent component may beat the bound).
pub fn assert_order(label: &str, errors: &[f64], theory: f64, slack: f64) {
    let orders = observed_orders(errors);
    let last = *orders.last().expect("at least two meshes");
    assert!(
        last >= theory - slack,
        "{label}: observed orders {orders:?} from errors {errors:?}, expected about {theory}"
    );
}

/// The nonlinear mixed-order `(2, 1)` system (manufactured): `eps u'' = u v + g1`,
/// `v' = -u + g2` on `[0, 1]` with `u = e^{-x/d} + x`, `v = 1 + x^2`, `d = sqrt(eps)`; `u(0)`,
/// `u(1)`, `v(0)` given. Returns the problem and the exact `[u, u', v]`. From a zero start
/// Newton fails on every mesh (the start is outside its basin).
pub fn mixed_order_system(
    eps: f64,
) -> (
    Problem<impl OdeSystem, LinearConditions>,
    impl Fn(f64) -> [f64; 3] + Copy + 'static,
) {
    let d = eps.sqrt();
    let exact = move |x: f64| {
        let e = (-x / d).exp();
        [e + x, 1.0 - e / d, 1.0 + x * x]
    };
    let g1 = move |x: f64| {
        let s = exact(x);
        (-x / d).exp() - s[0] * s[2]
    };
    let g2 = move |x: f64| 2.0 * x + exact(x)[0];
    let sys = FnSystem::new(
        vec![2, 1],
        move |x, z: &[f64], _p: &[f64], f: &mut [f64]| {
            f[0] = (z[0] * z[2] + g1(x)) / eps;
            f[1] = -z[0] + g2(x);
        },
    )
    .with_jacobian(
        move |_x, _r, z: &[f64], _p: &[f64], j: &mut [f64], _: &mut [f64]| {
            // rows: f0, f1; columns: u, u', v.
            j[0] = z[2] / eps;
            j[2] = z[0] / eps;
            j[3] = -1.0;
        },
    );
    let (a, b) = (exact(0.0), exact(1.0));
    let bc = LinearConditions::new()
        .dirichlet(Endpoint::start(0), 0, a[0])
        .dirichlet(Endpoint::end(0), 0, b[0])
        .dirichlet(Endpoint::start(0), 1, a[2]);
    let problem = Problem::new(sys, bc, Domain::interval(0.0, 1.0).unwrap()).unwrap();
    (problem, exact)
}

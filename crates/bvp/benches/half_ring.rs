//! Work-precision of the solver on Dodge's half-ring problem (`docs/MATH.md` section 5.2, and
//! section 6.3 for the coupled form): Eq. 6 on
//! `[0, pi]` as one sixth-order equation, and the coupled Eq. 5 as `m = (4, 2)`, each with six
//! separated conditions, solved from the default start (adaptive mesh selection included).
//!
//! The problem is stated here from its coefficients alone, so that the solver crate stays
//! independent of the model crate; the reference values are the 40-digit complete-ring values of
//! `data/reference/dodge-public-dense.json` on 998 angles that are not mesh points of any mesh
//! the solver builds (first case: the paper's model at 400 rpm).
//!
//! Run: `cargo bench -p ringstiff-bvp --bench half_ring -- --warm-up-time 1 --measurement-time 3`.
//! Besides criterion's timings it prints one line per configuration: `form k tol intervals
//! max_error`, where `max_error` is `max_theta |z - z_ref| / max_theta |z_ref|` over the 998
//! angles (and the same for `psi` on the coupled form). Every solve uses one [`Workspace`] held
//! across iterations, as a caller in a loop would; the group `fresh_workspace` times `solve`,
//! which builds one per call. The group `start_mesh` varies the start mesh (4, 5, 6, 8
//! subintervals) at tol 1e-6, for the comparison at equal dense-grid error with other solvers.
//! The group `dense_eval` times evaluating `z` and `int_0^theta z`
//! (the exact integral the Eq. 6 routes build `psi` from) at the 998 angles.

use std::time::Duration;

use bvp::*;
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};

struct Case {
    alpha2: f64,
    wbar2: f64,
    kbar: f64,
    pstar: f64,
    theta: Vec<f64>,
    z: Vec<f64>,
    psi: Vec<f64>,
}

fn reference() -> Case {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../data/reference/dodge-public-dense.json"
    );
    let text = std::fs::read_to_string(path).expect("reference file");
    let v: serde_json::Value = serde_json::from_str(&text).expect("reference JSON");
    let c = &v["cases"][0];
    let num = |x: &serde_json::Value| {
        x.as_str()
            .expect("string number")
            .parse::<f64>()
            .expect("number")
    };
    Case {
        alpha2: num(&c["alpha2"]),
        wbar2: num(&c["wbar2"]),
        kbar: num(&c["kbar"]),
        pstar: num(&c["pstar"]),
        theta: c["theta"]
            .as_array()
            .expect("theta")
            .iter()
            .map(num)
            .collect(),
        z: c["z_complete_ring"]
            .as_array()
            .expect("z")
            .iter()
            .map(num)
            .collect(),
        psi: c["psi_complete_ring"]
            .as_array()
            .expect("psi")
            .iter()
            .map(num)
            .collect(),
    }
}

/// Coefficients of Eq. 5a and Eq. 6 (`docs/MATH.md` sections 2 and 3).
#[derive(Clone, Copy)]
struct Coef {
    a1: f64,
    a2: f64,
    a3: f64,
    a4: f64,
    a5: f64,
    h1: f64,
    h2: f64,
    h3: f64,
    h4: f64,
}

fn coef(c: &Case) -> Coef {
    let (al, w, k) = (c.alpha2, c.wbar2, c.kbar);
    let a1 = 2.0 + w / al;
    let a2 = 1.0 + (1.0 + k - w) / al;
    let a3 = (1.0 - 2.0 * w) / al;
    let a4 = w / al;
    let a5 = (w - 1.0) / al;
    Coef {
        a1,
        a2,
        a3,
        a4,
        a5,
        h1: a1 - a4 / a5,
        h2: a2 - a4 * a1 / a5 + a3 * a3 / a5,
        h3: a4 * a2 / a5,
        h4: a4 * a4 / a5,
    }
}

/// Eq. 6: `z^VI = -H1 z^IV - H2 z'' + H3 z - H4`.
struct Sixth(Coef);

impl OdeSystem for Sixth {
    fn orders(&self) -> &[usize] {
        &[6]
    }
    fn is_linear(&self) -> bool {
        true
    }
    fn has_constant_coefficients(&self) -> bool {
        true
    }
    fn rhs(&self, _x: f64, _r: usize, z: &[f64], _p: &[f64], f: &mut [f64]) {
        let c = &self.0;
        f[0] = -c.h1 * z[4] - c.h2 * z[2] + c.h3 * z[0] - c.h4;
    }
    fn jacobian(
        &self,
        _x: f64,
        _r: usize,
        _z: &[f64],
        _p: &[f64],
        d: &mut [f64],
        _dp: &mut [f64],
    ) -> bool {
        let c = &self.0;
        d[0] = c.h3;
        d[2] = -c.h2;
        d[4] = -c.h1;
        true
    }
}

/// Eq. 5a: `z'''' = -A1 z'' - A2 z - A3 psi' + A4`, `psi'' = (A4 psi + A3 z') / A5`; state
/// `[z, z', z'', z''', psi, psi']`.
struct Coupled(Coef);

impl OdeSystem for Coupled {
    fn orders(&self) -> &[usize] {
        &[4, 2]
    }
    fn is_linear(&self) -> bool {
        true
    }
    fn has_constant_coefficients(&self) -> bool {
        true
    }
    fn rhs(&self, _x: f64, _r: usize, z: &[f64], _p: &[f64], f: &mut [f64]) {
        let c = &self.0;
        f[0] = -c.a1 * z[2] - c.a2 * z[0] - c.a3 * z[5] + c.a4;
        f[1] = (c.a4 * z[4] + c.a3 * z[1]) / c.a5;
    }
    fn jacobian(
        &self,
        _x: f64,
        _r: usize,
        _z: &[f64],
        _p: &[f64],
        d: &mut [f64],
        _dp: &mut [f64],
    ) -> bool {
        let c = &self.0;
        d[2] = -c.a1;
        d[0] = -c.a2;
        d[5] = -c.a3;
        d[6 + 4] = c.a4 / c.a5;
        d[6 + 1] = c.a3 / c.a5;
        true
    }
}

fn term(at: Endpoint, comp: usize, d: usize) -> Vec<Term> {
    vec![Term::new(at, comp, d, 1.0)]
}

/// `docs/MATH.md` section 5.2: `z'(0) = 0, z'''(0) = P*, z^V(0) = -A1 P*, z'(pi) = z'''(pi) = z^V(pi) = 0`.
fn sixth_problem(c: &Case) -> Problem<Sixth, LinearConditions> {
    let k = coef(c);
    let (a, b) = (Endpoint::start(0), Endpoint::end(0));
    let bc = LinearConditions::new()
        .row(term(a, 0, 1), 0.0)
        .row(term(a, 0, 3), c.pstar)
        .row(term(a, 0, 5), -k.a1 * c.pstar)
        .row(term(b, 0, 1), 0.0)
        .row(term(b, 0, 3), 0.0)
        .row(term(b, 0, 5), 0.0);
    Problem::new(
        Sixth(k),
        bc,
        Domain::interval(0.0, std::f64::consts::PI).expect("domain"),
    )
    .expect("problem")
}

/// The symmetric half of the coupled complete ring: z even, psi odd:
/// `z'(0) = 0, z'''(0) = P*, psi(0) = 0, z'(pi) = z'''(pi) = 0, psi(pi) = 0`.
fn coupled_problem(c: &Case) -> Problem<Coupled, LinearConditions> {
    let (a, b) = (Endpoint::start(0), Endpoint::end(0));
    let bc = LinearConditions::new()
        .row(term(a, 0, 1), 0.0)
        .row(term(a, 0, 3), c.pstar)
        .row(term(a, 1, 0), 0.0)
        .row(term(b, 0, 1), 0.0)
        .row(term(b, 0, 3), 0.0)
        .row(term(b, 1, 0), 0.0);
    Problem::new(
        Coupled(coef(c)),
        bc,
        Domain::interval(0.0, std::f64::consts::PI).expect("domain"),
    )
    .expect("problem")
}

/// Options for a target tolerance: the error of `z` is controlled, relative `tol`, absolute
/// `tol * |P*| * 1e-3` (z is of order 1e-3 |P*| for this model).
fn options(k: usize, tol: f64, pstar: f64) -> SolverOptions {
    SolverOptions {
        k,
        rtol: tol,
        atol: tol * pstar.abs() * 1e-3,
        ..Default::default()
    }
    .controlling(vec![(0, 0)])
}

/// `max |u - u_ref| / max |u_ref|` of component `comp` over the dense angles in `[0, pi]`.
fn max_error(sol: &Solution, c: &Case, comp: usize) -> f64 {
    let reference = if comp == 0 { &c.z } else { &c.psi };
    let mut scale = 0.0f64;
    let mut worst = 0.0f64;
    for (&t, &r) in c.theta.iter().zip(reference) {
        if !(0.0..=std::f64::consts::PI).contains(&t) {
            continue;
        }
        scale = scale.max(r.abs());
        worst = worst.max((sol.value(t, comp, 0).expect("in domain") - r).abs());
    }
    worst / scale
}

/// A benchmark group with the short sampling every group of this bench uses.
fn short_group<'a>(
    cr: &'a mut Criterion,
    name: &str,
) -> criterion::BenchmarkGroup<'a, criterion::measurement::WallTime> {
    let mut group = cr.benchmark_group(name);
    group
        .sample_size(20)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_millis(900));
    group
}

fn work_precision(cr: &mut Criterion) {
    let case = reference();
    let sixth = sixth_problem(&case);
    let coupled = coupled_problem(&case);
    let mut group = short_group(cr, "half_ring");
    let mut ws = Workspace::new();
    let start = Start::default();
    for k in 3..=7 {
        for tol in [1e-6, 1e-8, 1e-10] {
            let opts = options(k, tol, case.pstar);
            match solve(&sixth, &opts) {
                Ok(s) => {
                    println!(
                        "work-precision eq6 k={k} tol={tol:e} intervals={} solved={} max_error={:.2e}",
                        s.diagnostics().intervals,
                        s.diagnostics().intervals_solved,
                        max_error(&s, &case, 0)
                    );
                    group.bench_with_input(
                        BenchmarkId::new(format!("eq6_k{k}"), tol),
                        &opts,
                        |b, o| b.iter(|| solve_with(&sixth, o, &start, &mut ws).expect("solve")),
                    );
                }
                Err(e) => println!("work-precision eq6 k={k} tol={tol:e} refused: {e}"),
            }
            match solve(&coupled, &opts) {
                Ok(s) => {
                    println!(
                        "work-precision coupled k={k} tol={tol:e} intervals={} solved={} max_error={:.2e} psi_error={:.2e}",
                        s.diagnostics().intervals,
                        s.diagnostics().intervals_solved,
                        max_error(&s, &case, 0),
                        max_error(&s, &case, 1)
                    );
                    group.bench_with_input(
                        BenchmarkId::new(format!("coupled_k{k}"), tol),
                        &opts,
                        |b, o| b.iter(|| solve_with(&coupled, o, &start, &mut ws).expect("solve")),
                    );
                }
                Err(e) => println!("work-precision coupled k={k} tol={tol:e} refused: {e}"),
            }
        }
    }
    group.finish();
}

/// The start mesh as a work-precision variable, at a loose tolerance (1e-6) that the first pass
/// meets: COLNEW's configurations are compared this way in the README (the fastest solve whose
/// dense-grid error is below a target), and with `initial_intervals = 5` both solvers solve
/// 5 + 10 subintervals.
fn start_meshes(cr: &mut Criterion) {
    let case = reference();
    let sixth = sixth_problem(&case);
    let coupled = coupled_problem(&case);
    let mut group = short_group(cr, "start_mesh");
    let mut ws = Workspace::new();
    let start = Start::default();
    for k in [6, 7] {
        for n0 in [4, 5, 6, 8] {
            let opts = SolverOptions {
                initial_intervals: n0,
                ..options(k, 1e-6, case.pstar)
            };
            for (form, solved) in [
                ("eq6", solve(&sixth, &opts)),
                ("coupled", solve(&coupled, &opts)),
            ] {
                let Ok(s) = solved else {
                    println!("start-mesh {form} k={k} n0={n0} refused");
                    continue;
                };
                println!(
                    "start-mesh {form} k={k} tol=1e-6 n0={n0} intervals={} solved={} max_error={:.2e}",
                    s.diagnostics().intervals,
                    s.diagnostics().intervals_solved,
                    max_error(&s, &case, 0)
                );
                let id = BenchmarkId::new(format!("{form}_k{k}"), n0);
                if form == "eq6" {
                    group.bench_with_input(id, &opts, |b, o| {
                        b.iter(|| solve_with(&sixth, o, &start, &mut ws).expect("solve"))
                    });
                } else {
                    group.bench_with_input(id, &opts, |b, o| {
                        b.iter(|| solve_with(&coupled, o, &start, &mut ws).expect("solve"))
                    });
                }
            }
        }
    }
    group.finish();
}

/// `solve` (a fresh workspace per call: the basis tables are rebuilt) against `solve_with`.
fn fresh_workspace(cr: &mut Criterion) {
    let case = reference();
    let coupled = coupled_problem(&case);
    let mut group = short_group(cr, "fresh_workspace");
    let opts = options(7, 1e-10, case.pstar);
    group.bench_function("coupled_k7_1e-10_solve", |b| {
        b.iter(|| solve(&coupled, &opts).expect("solve"))
    });
    group.finish();
}

/// Dense evaluation at the 998 angles: `z`, and `int_0^theta z` (exact for the piecewise
/// polynomial), per point.
fn dense_eval(cr: &mut Criterion) {
    let case = reference();
    let sixth = sixth_problem(&case);
    let sol = solve(&sixth, &options(7, 1e-10, case.pstar)).expect("solve");
    let thetas: Vec<f64> = case
        .theta
        .iter()
        .copied()
        .filter(|t| (0.0..=std::f64::consts::PI).contains(t))
        .collect();
    let mut group = short_group(cr, "dense_eval");
    group.throughput(criterion::Throughput::Elements(thetas.len() as u64));
    group.bench_function("eq6_z", |b| {
        b.iter(|| {
            thetas
                .iter()
                .map(|&t| sol.value(t, 0, 0).expect("value"))
                .sum::<f64>()
        })
    });
    group.bench_function("eq6_integral_of_z", |b| {
        b.iter(|| {
            thetas
                .iter()
                .map(|&t| sol.integral_between(0, 0, 0.0, t).expect("integral"))
                .sum::<f64>()
        })
    });
    group.finish();
}

/// The same solve with each factorization of the global system: the measurement behind the
/// default `LinearSolver::Banded`.
fn linear_solvers(cr: &mut Criterion) {
    let case = reference();
    let sixth = sixth_problem(&case);
    let mut group = short_group(cr, "linear_solver");
    for solver in [LinearSolver::Banded, LinearSolver::SparseLu] {
        let opts = SolverOptions {
            linear_solver: solver,
            ..options(6, 1e-10, case.pstar)
        };
        let mut ws = Workspace::new();
        group.bench_function(format!("eq6_k6_{solver:?}"), |b| {
            b.iter(|| solve_with(&sixth, &opts, &Start::default(), &mut ws).expect("solve"))
        });
    }
    group.finish();
}

criterion_group!(
    benches,
    work_precision,
    start_meshes,
    fresh_workspace,
    dense_eval,
    linear_solvers
);
criterion_main!(benches);

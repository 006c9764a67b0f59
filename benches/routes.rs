//! Cost of one solve of each collocation method at tolerance 1e-10 (k = 7, the routes' default) on the paper's model
//! at 400 rpm (public case 1), from the coefficients to the solved problem with its closure gap.
//! Goals: the two-region complete ring <= 100 us, the half rings (Eq. 6 and coupled) <= 50 us.
//! The `solve` group times `bvp::solve` alone on the same problems, so that the cost of the
//! route's own work (building the conditions, the eigensolver of the Dodge closure, the solver's
//! quadrature of `z` for the closure gap) can be read off as the difference.
//! Run with `cargo bench --bench routes`.

use bvp::{solve, Domain, Problem};
use criterion::{criterion_group, criterion_main, Criterion};
use formulations::{
    complete_ring, coupled, dodge, eq6_scale, CollocationOptions, Eq5, Eq6, Formulation, Geometry,
    Modes,
};
use shell::{Coefficients, Groups};
use std::f64::consts::PI;
use std::hint::black_box;
use std::time::Duration;

fn routes(cr: &mut Criterion) {
    let c = Coefficients::new(&Groups::new(3.121e-5, 4.068e-5, 0.04146, -1.0).expect("valid"));
    let opts = CollocationOptions::with_tolerance(1e-10).expect("valid");
    let mut g = cr.benchmark_group("routes");
    for (name, route, geometry) in [
        (
            "colloc-ring/two-region",
            Formulation::CompleteRing,
            Geometry::TwoRegion,
        ),
        (
            "colloc-ring/half-ring",
            Formulation::CompleteRing,
            Geometry::HalfRing,
        ),
        (
            "colloc-coupled/two-region",
            Formulation::Coupled,
            Geometry::TwoRegion,
        ),
        (
            "colloc-coupled/half-ring",
            Formulation::Coupled,
            Geometry::HalfRing,
        ),
        (
            "colloc-dodge/two-region",
            Formulation::DodgeClosure,
            Geometry::TwoRegion,
        ),
    ] {
        let opts = opts.on(geometry);
        let s = formulations::solve(&c, route, &opts).expect("solves");
        let d = s.solver_diagnostics();
        eprintln!(
            "{name}: {} subintervals, {} mesh passes, scaled error estimate {:.2e}",
            d.intervals, d.mesh_iterations, d.scaled_error_estimate
        );
        g.bench_function(name, |b| {
            b.iter(|| {
                formulations::solve(black_box(&c), route, &opts)
                    .expect("solves")
                    .closure_gap()
            })
        });
    }
    g.finish();

    let so = opts.solver_options(&c, Formulation::CompleteRing);
    let so_coupled = opts.solver_options(&c, Formulation::Coupled);
    let l = eq6_scale(&c);
    let two = |l: f64| Domain::new(vec![-PI * l, 0.0, PI * l]).unwrap();
    let half = |l: f64| Domain::interval(0.0, PI * l).unwrap();
    let mut g = cr.benchmark_group("solve");
    let p = Problem::new(
        Eq6::with_scale(&c, l),
        complete_ring::two_region_conditions(&c, l),
        two(l),
    )
    .unwrap();
    g.bench_function("colloc-ring/two-region", |b| {
        b.iter(|| solve(black_box(&p), &so).unwrap())
    });
    let p = Problem::new(
        Eq6::with_scale(&c, l),
        complete_ring::half_ring_conditions(&c, l),
        half(l),
    )
    .unwrap();
    g.bench_function("colloc-ring/half-ring", |b| {
        b.iter(|| solve(black_box(&p), &so).unwrap())
    });
    let p = Problem::new(
        Eq5::with_gauge(&c),
        coupled::two_region_conditions(&c),
        two(1.0),
    )
    .unwrap();
    g.bench_function("colloc-coupled/two-region", |b| {
        b.iter(|| solve(black_box(&p), &so_coupled).unwrap())
    });
    let p = Problem::new(Eq5::new(&c), coupled::half_ring_conditions(&c), half(1.0)).unwrap();
    g.bench_function("colloc-coupled/half-ring", |b| {
        b.iter(|| solve(black_box(&p), &so_coupled).unwrap())
    });
    let m = Modes::new(&c).unwrap();
    let p = Problem::new(Eq6::with_scale(&c, l), dodge::conditions(&c, &m, l), two(l)).unwrap();
    g.bench_function("colloc-dodge/two-region", |b| {
        b.iter(|| solve(black_box(&p), &so).unwrap())
    });
    g.bench_function("modes (companion eigensolver)", |b| {
        b.iter(|| Modes::new(black_box(&c)).unwrap())
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(20)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(1));
    targets = routes
}
criterion_main!(benches);

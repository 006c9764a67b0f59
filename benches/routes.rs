//! Cost of one solve of each collocation route at tolerance 1e-10 (k = 6) on the paper's model
//! at 400 rpm (public case 1), from the coefficients to the solved problem with its closure gap.
//! Goals: the two-region complete ring <= 100 us, the half rings (Eq. 6 and coupled) <= 50 us.
//! Run with `cargo bench --bench routes`.

use criterion::{criterion_group, criterion_main, Criterion};
use shell::formulations::{solve_route, Geometry, Route, RouteOptions};
use shell::{Coefficients, Groups};
use std::hint::black_box;
use std::time::Duration;

fn routes(cr: &mut Criterion) {
    let c = Coefficients::new(&Groups::new(3.121e-5, 4.068e-5, 0.04146, -1.0).expect("valid"));
    let opts = RouteOptions::with_tolerance(1e-10).expect("valid");
    let mut g = cr.benchmark_group("routes");
    for (name, route, geometry) in [
        (
            "colloc-ring/two-region",
            Route::CompleteRing,
            Geometry::TwoRegion,
        ),
        (
            "colloc-ring/half-ring",
            Route::CompleteRing,
            Geometry::HalfRing,
        ),
        (
            "colloc-coupled/two-region",
            Route::Coupled,
            Geometry::TwoRegion,
        ),
        (
            "colloc-coupled/half-ring",
            Route::Coupled,
            Geometry::HalfRing,
        ),
        (
            "colloc-dodge/two-region",
            Route::DodgeClosure,
            Geometry::TwoRegion,
        ),
    ] {
        let s = solve_route(&c, route, geometry, &opts).expect("solves");
        let d = s.diagnostics();
        eprintln!(
            "{name}: {} subintervals, {} mesh passes, scaled error estimate {:.2e}",
            d.intervals, d.mesh_iterations, d.scaled_error_estimate
        );
        g.bench_function(name, |b| {
            b.iter(|| {
                solve_route(black_box(&c), route, geometry, &opts)
                    .expect("solves")
                    .closure_gap()
            })
        });
    }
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

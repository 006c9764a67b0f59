//! Cost of each closed form on the paper's model at 400 rpm: the roots, construction, and
//! evaluation per point. Run with `cargo bench --bench closed_forms`.

use analytic::{CubicRoots, Eq15, RingClosed, RingSeries};
use criterion::{criterion_group, criterion_main, Criterion};
use shell::{Coefficients, Groups};
use std::hint::black_box;
use std::time::Duration;

fn paper() -> Coefficients {
    Coefficients::new(&Groups::new(3.121e-5, 4.068e-5, 0.04146, -1.0).expect("valid"))
}

fn closed_forms(cr: &mut Criterion) {
    let c = paper();
    let mut g = cr.benchmark_group("closed_forms");
    g.bench_function("coefficients", |b| {
        let groups = Groups::new(3.121e-5, 4.068e-5, 0.04146, -1.0).unwrap();
        b.iter(|| Coefficients::new(black_box(&groups)))
    });
    // Groups::new locates the ring's first critical speed (docs/MATH.md section 3.2), memoised
    // per thread by (alpha^2, kbar): a new ring every iteration times the scan, the same ring
    // (another speed, as in a speed sweep) the memo.
    g.bench_function("groups (with the critical-speed scan)", |b| {
        let mut kbar = 0.04146f64;
        b.iter(|| {
            kbar = f64::from_bits(kbar.to_bits() + 1);
            Groups::new(black_box(3.121e-5), 4.068e-5, kbar, -1.0).unwrap()
        })
    });
    g.bench_function("groups (the same ring: memoised critical speed)", |b| {
        b.iter(|| Groups::new(black_box(3.121e-5), 4.068e-5, 0.04146, -1.0).unwrap())
    });
    g.bench_function("roots", |b| {
        b.iter(|| CubicRoots::new(black_box(&c), shell::Method::Eq15).unwrap())
    });
    g.bench_function("eq15/new", |b| b.iter(|| Eq15::new(black_box(&c)).unwrap()));
    let e = Eq15::new(&c).unwrap();
    g.bench_function("eq15/z per point", |b| b.iter(|| e.z(black_box(0.7))));
    g.bench_function("eq15/derivatives per point", |b| {
        b.iter(|| e.derivatives(black_box(0.7)))
    });
    g.bench_function("ring_closed/new", |b| {
        b.iter(|| RingClosed::new(black_box(&c)).unwrap())
    });
    let r = RingClosed::new(&c).unwrap();
    g.bench_function("ring_closed/z per point", |b| {
        b.iter(|| r.z(black_box(0.7)))
    });
    g.bench_function("ring_closed/psi per point", |b| {
        b.iter(|| r.psi(black_box(0.7)))
    });
    g.bench_function("ring_series/new rel 1e-15", |b| {
        b.iter(|| RingSeries::with_relative_tolerance(black_box(&c), 1e-15).unwrap())
    });
    let s = RingSeries::with_relative_tolerance(&c, 1e-15).unwrap();
    g.bench_function(
        format!("ring_series/z_psi per point ({} terms)", s.terms()),
        |b| b.iter(|| s.z_psi(black_box(0.7))),
    );
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(20)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_millis(800));
    targets = closed_forms
}
criterion_main!(benches);

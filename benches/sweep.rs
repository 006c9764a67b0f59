//! Sweep throughput: 1,000 cases of the Eq. 6 half ring (`colloc-ring --half-ring`, tol 1e-8)
//! over speed and foundation stiffness, on 1 and 2 worker threads (issue 7 asks for 30,000
//! solves per second on 2 cores and near-linear scaling). Criterion reports cases per second.
//!
//! `cargo bench --bench sweep -- --warm-up-time 1 --measurement-time 3`

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use formulations::{CollocationOptions, Geometry};
use ringstiff::methods::{Method, MethodOptions};
use ringstiff::sweep::{cases, collect_sweep, solve_case_with, Grid, Inputs, RunSettings};
use shell::{Load, Model, Ring, Speed};
use std::hint::black_box;

fn throughput(c: &mut Criterion) {
    let base = Model::new(
        Ring::dodge1965(),
        Speed::from_rpm(400.0).unwrap(),
        Load::from_lb(-1.0).unwrap(),
    );
    let grids: Vec<Grid> = ["rpm=100:2800:40", "foundation-lb-in3=log:2.7:270:25"]
        .iter()
        .map(|g| g.parse().unwrap())
        .collect();
    let all = cases(&Inputs::from_model(&base), &grids).unwrap();
    let options = MethodOptions {
        collocation: CollocationOptions {
            tol: 1e-8,
            geometry: Geometry::HalfRing,
            ..CollocationOptions::DEFAULT
        },
        ..MethodOptions::DEFAULT
    };
    let mut group = c.benchmark_group("sweep colloc-ring half ring tol 1e-8");
    group.throughput(Throughput::Elements(all.len() as u64));
    group.sample_size(10);
    for threads in [1, 2] {
        let settings = RunSettings {
            threads,
            progress: false,
        };
        group.bench_with_input(BenchmarkId::new("threads", threads), &threads, |b, _| {
            b.iter(|| {
                let records = collect_sweep(&all, &settings, bvp::Workspace::new, |ws, case| {
                    solve_case_with(Method::CollocRing, &options, case, ws)
                })
                .unwrap();
                black_box(records)
            })
        });
    }
    group.finish();
}

criterion_group!(benches, throughput);
criterion_main!(benches);

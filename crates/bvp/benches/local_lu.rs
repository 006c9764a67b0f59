//! The local collocation blocks are small (`k n x k n`, here 6x6 and 12x12): factor and solve
//! with `m* + 1` right-hand sides, as `local::linearize` does, with the crate's `SmallLu` and
//! with faer's dense partial-pivoting LU. The measurement behind `dense_lu.rs`.
//!
//! Run: `cargo bench -p ringstiff-bvp --bench local_lu`.

use std::time::Duration;

use bvp::bench_internals::SmallLu;
use criterion::{criterion_group, criterion_main, Criterion};
use faer::linalg::solvers::SolveCore;
use faer::{Conj, Mat};

fn matrix(n: usize) -> Vec<f64> {
    // Diagonally dominant, like I - (df/dz) h^q J.
    (0..n * n)
        .map(|e| {
            let (r, c) = (e / n, e % n);
            if r == c {
                1.0 + 0.1 * r as f64
            } else {
                0.01 * ((r * 7 + c * 3) % 11) as f64 - 0.05
            }
        })
        .collect()
}

fn bench(cr: &mut Criterion) {
    let mut group = cr.benchmark_group("local_lu");
    group
        .sample_size(30)
        .warm_up_time(Duration::from_millis(200))
        .measurement_time(Duration::from_millis(700));
    for (n, nrhs) in [(6usize, 7usize), (12, 7)] {
        let a = matrix(n);
        let b: Vec<f64> = (0..n * nrhs).map(|i| 1.0 + i as f64).collect();
        group.bench_function(format!("small_lu_{n}x{n}"), |bench| {
            let mut lu = SmallLu::default();
            let mut rhs = b.clone();
            bench.iter(|| {
                lu.factor(n, &a).expect("regular");
                rhs.copy_from_slice(&b);
                lu.solve_in_place(&mut rhs, nrhs);
                rhs[0]
            })
        });
        group.bench_function(format!("faer_partial_piv_lu_{n}x{n}"), |bench| {
            let m = Mat::<f64>::from_fn(n, n, |i, j| a[i * n + j]);
            let b0 = Mat::<f64>::from_fn(n, nrhs, |i, j| b[i * nrhs + j]);
            let mut rhs = b0.clone();
            bench.iter(|| {
                let lu = m.partial_piv_lu();
                rhs.copy_from(&b0);
                lu.solve_in_place_with_conj(Conj::No, rhs.as_mut());
                rhs[(0, 0)]
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

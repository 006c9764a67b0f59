//! Test support for the linear solvers: a reproducible stream of entries, and the right-hand
//! sides `A x` and `A^T x` of a dense copy, against which a solver's `x` is checked.

/// Entries in `[-0.5, 0.5)` from a linear congruential generator started at `seed`.
pub(crate) fn entries(seed: u64) -> impl FnMut() -> f64 {
    let mut state = seed;
    move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 33) as f64 / (1u64 << 31) as f64) - 0.5
    }
}

/// The solution `x_i = 1 + i` and the right-hand sides `A x` and `A^T x` of the row-major
/// `n x n` matrix `dense`.
pub(crate) fn problem(dense: &[f64], n: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let x: Vec<f64> = (0..n).map(|i| 1.0 + i as f64).collect();
    let b = (0..n)
        .map(|r| (0..n).map(|c| dense[r * n + c] * x[c]).sum())
        .collect();
    let bt = (0..n)
        .map(|c| (0..n).map(|r| dense[r * n + c] * x[r]).sum())
        .collect();
    (x, b, bt)
}

/// Asserts that `got` is `want` to `1e-9` in every entry.
pub(crate) fn assert_solution(got: &[f64], want: &[f64], what: &str) {
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        assert!((g - w).abs() < 1e-9, "{what} {i}: {g} vs {w}");
    }
}

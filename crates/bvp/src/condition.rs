//! Condition estimation from a factorization: Hager's 1-norm estimator with Higham's
//! safeguard (Higham, *Accuracy and Stability of Numerical Algorithms*, 2nd ed., Alg. 15.3).

/// `||A||_1 ||A^-1||_1` estimated with `solve` (`x <- A^-1 x`, `false` on failure) and
/// `solve_transpose` (`x <- A^-T x`); `INFINITY` if a solve fails or overflows.
pub(crate) fn condition_1norm(
    n: usize,
    norm_a: f64,
    mut solve: impl FnMut(&mut [f64]) -> bool,
    mut solve_transpose: impl FnMut(&mut [f64]),
) -> f64 {
    let mut x = vec![1.0 / n as f64; n];
    let mut y = vec![0.0; n];
    let mut z = vec![0.0; n];
    let mut est: f64 = 0.0;
    let mut last_j = usize::MAX;
    // Hager's iteration usually settles in two steps (Higham, section 15.3); the safeguard
    // below covers the cases where it has not.
    const STEPS: usize = 2;
    for step in 0..STEPS {
        y.copy_from_slice(&x);
        if !solve(&mut y) || y.iter().any(|v| !v.is_finite()) {
            return f64::INFINITY;
        }
        est = y.iter().map(|v| v.abs()).sum::<f64>();
        if step + 1 == STEPS {
            // The transposed solve below only chooses the next step's column.
            break;
        }
        for (zi, yi) in z.iter_mut().zip(&y) {
            *zi = if *yi >= 0.0 { 1.0 } else { -1.0 };
        }
        solve_transpose(&mut z);
        let (j, zmax) = z.iter().enumerate().fold((0, 0.0f64), |(bj, bv), (i, v)| {
            if v.abs() > bv {
                (i, v.abs())
            } else {
                (bj, bv)
            }
        });
        let ztx: f64 = z.iter().zip(&x).map(|(a, b)| a * b).sum();
        if zmax <= ztx || j == last_j {
            break;
        }
        last_j = j;
        x.iter_mut().for_each(|v| *v = 0.0);
        x[j] = 1.0;
    }
    // Higham's alternative lower bound guards against the estimator's known failure cases.
    for (i, v) in y.iter_mut().enumerate() {
        let s = if i % 2 == 0 { 1.0 } else { -1.0 };
        *v = s * (1.0 + i as f64 / (n as f64 - 1.0).max(1.0));
    }
    if solve(&mut y) {
        let alt = 2.0 * y.iter().map(|v| v.abs()).sum::<f64>() / (3.0 * n as f64);
        est = est.max(alt);
    }
    let c = norm_a * est;
    if c.is_finite() {
        c
    } else {
        f64::INFINITY
    }
}

//! In-place LU with partial pivoting for the small local collocation blocks.
//!
//! Each subinterval carries a `kn x kn` block (`k` collocation points, `n` equations), typically
//! 3x3 to 14x14. At that size faer's general dense LU spends most of its time on dispatch and
//! workspace setup; `benches/local_lu.rs` measures the two side by side, and this loop is what

/// A factored square matrix, row-major, with its row permutation.
#[derive(Debug, Clone, Default)]
pub struct SmallLu {
    n: usize,
    lu: Vec<f64>,
    perm: Vec<usize>,
}

/// The pivot at `index` was zero or not finite.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ZeroPivot {
    /// Elimination step at which no usable pivot was found.
    pub index: usize,
}

impl SmallLu {
    /// Factor the row-major `n x n` matrix `a` in place of the previous factorization.
    pub fn factor(&mut self, n: usize, a: &[f64]) -> Result<(), ZeroPivot> {
        self.n = n;
        self.lu.clear();
        self.lu.extend_from_slice(&a[..n * n]);
        self.perm.clear();
        self.perm.extend(0..n);
        let lu = &mut self.lu;
        for col in 0..n {
            let mut piv = col;
            let mut best = lu[col * n + col].abs();
            for r in col + 1..n {
                let v = lu[r * n + col].abs();
                if v > best {
                    best = v;
                    piv = r;
                }
            }
            if best == 0.0 || !best.is_finite() {
                return Err(ZeroPivot { index: col });
            }
            if piv != col {
                for c in 0..n {
                    lu.swap(col * n + c, piv * n + c);
                }
                self.perm.swap(col, piv);
            }
            let inv = 1.0 / lu[col * n + col];
            for r in col + 1..n {
                let f = lu[r * n + col] * inv;
                lu[r * n + col] = f;
                if f != 0.0 {
                    for c in col + 1..n {
                        lu[r * n + c] -= f * lu[col * n + c];
                    }
                }
            }
        }
        Ok(())
    }

    /// Solve `A X = B` in place for the row-major `n x ncols` block `b`.
    pub fn solve_in_place(&self, b: &mut [f64], ncols: usize, scratch: &mut Vec<f64>) {
        let n = self.n;
        scratch.clear();
        scratch.resize(n * ncols, 0.0);
        for (r, &p) in self.perm.iter().enumerate() {
            scratch[r * ncols..(r + 1) * ncols].copy_from_slice(&b[p * ncols..(p + 1) * ncols]);
        }
        let lu = &self.lu;
        for r in 0..n {
            for c in 0..r {
                let f = lu[r * n + c];
                if f != 0.0 {
                    for j in 0..ncols {
                        scratch[r * ncols + j] -= f * scratch[c * ncols + j];
                    }
                }
            }
        }
        for r in (0..n).rev() {
            for c in r + 1..n {
                let f = lu[r * n + c];
                if f != 0.0 {
                    for j in 0..ncols {
                        scratch[r * ncols + j] -= f * scratch[c * ncols + j];
                    }
                }
            }
            let inv = 1.0 / lu[r * n + r];
            for j in 0..ncols {
                scratch[r * ncols + j] *= inv;
            }
        }
        b[..n * ncols].copy_from_slice(&scratch[..n * ncols]);
    }
}

impl SmallLu {
    /// Solve `A^T x = b` in place for one right-hand side.
    pub fn solve_transpose_in_place(&self, b: &mut [f64], scratch: &mut Vec<f64>) {
        let n = self.n;
        let lu = &self.lu;
        scratch.clear();
        scratch.extend_from_slice(&b[..n]);
        // U^T y = b
        for r in 0..n {
            let mut v = scratch[r];
            for c in 0..r {
                v -= lu[c * n + r] * scratch[c];
            }
            scratch[r] = v / lu[r * n + r];
        }
        // L^T v = y
        for r in (0..n).rev() {
            let mut v = scratch[r];
            for c in r + 1..n {
                v -= lu[c * n + r] * scratch[c];
            }
            scratch[r] = v;
        }
        for (r, &p) in self.perm.iter().enumerate() {
            b[p] = scratch[r];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_permuted_system() {
        let a = [0.0, 2.0, 1.0, 1.0, 1.0, 0.0, 3.0, 0.0, 1.0];
        let x = [1.0, -2.0, 0.5];
        let mut b = [0.0; 3];
        for r in 0..3 {
            b[r] = (0..3).map(|c| a[r * 3 + c] * x[c]).sum();
        }
        let mut lu = SmallLu::default();
        lu.factor(3, &a).unwrap();
        let mut s = Vec::new();
        lu.solve_in_place(&mut b, 1, &mut s);
        for i in 0..3 {
            assert!((b[i] - x[i]).abs() < 1e-14);
        }
    }

    #[test]
    fn solves_the_transposed_system() {
        let a = [0.0, 2.0, 1.0, 1.0, 1.0, 0.0, 3.0, 0.0, 1.0];
        let x = [1.0, -2.0, 0.5];
        let mut b = [0.0; 3];
        for r in 0..3 {
            b[r] = (0..3).map(|c| a[c * 3 + r] * x[c]).sum();
        }
        let mut lu = SmallLu::default();
        lu.factor(3, &a).unwrap();
        let mut s = Vec::new();
        lu.solve_transpose_in_place(&mut b, &mut s);
        for i in 0..3 {
            assert!((b[i] - x[i]).abs() < 1e-14);
        }
    }

    #[test]
    fn reports_a_zero_pivot() {
        let a = [1.0, 2.0, 2.0, 4.0];
        assert_eq!(
            SmallLu::default().factor(2, &a),
            Err(ZeroPivot { index: 1 })
        );
    }
}

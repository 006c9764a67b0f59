//! In-place LU with partial pivoting for the small local collocation blocks.
//!
//! Each subinterval carries a `kn x kn` block (`k` collocation points, `n` equations), typically
//! 3x3 to 14x14. At that size faer's general dense LU spends most of its time on dispatch and
//! workspace setup; `benches/local_lu.rs` measures the two side by side, and this loop is what
//! the solver uses (0.38 us against faer's 0.87 us at 6x6; equal at 12x12, crate README).

/// A factored square matrix, row-major, with its row permutation.
#[derive(Debug, Clone, Default)]
pub struct SmallLu {
    n: usize,
    lu: Vec<f64>,
    /// `perm[r]`: original row now at position `r`.
    perm: Vec<usize>,
    /// `swaps[c]`: row exchanged with row `c` at elimination step `c` (LAPACK's `ipiv`).
    swaps: Vec<usize>,
}

/// The pivot at `index` was zero or not finite.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ZeroPivot {
    /// Elimination step at which no usable pivot was found.
    pub index: usize,
}

impl SmallLu {
    /// Overwrites this factorization with `other`'s, reusing the buffers.
    pub fn copy_from(&mut self, other: &SmallLu) {
        self.n = other.n;
        self.lu.clone_from(&other.lu);
        self.perm.clone_from(&other.perm);
        self.swaps.clone_from(&other.swaps);
    }

    /// Factor the row-major `n x n` matrix `a` in place of the previous factorization.
    pub fn factor(&mut self, n: usize, a: &[f64]) -> Result<(), ZeroPivot> {
        self.n = n;
        self.lu.clear();
        self.lu.extend_from_slice(&a[..n * n]);
        self.perm.clear();
        self.perm.extend(0..n);
        self.swaps.clear();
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
            self.swaps.push(piv);
            if piv != col {
                for c in 0..n {
                    lu.swap(col * n + c, piv * n + c);
                }
                self.perm.swap(col, piv);
            }
            let inv = 1.0 / lu[col * n + col];
            let (top, rest) = lu.split_at_mut((col + 1) * n);
            let pivot_row = &top[col * n + col + 1..col * n + n];
            for row in rest.chunks_exact_mut(n) {
                let f = row[col] * inv;
                row[col] = f;
                if f != 0.0 {
                    for (a, &b) in row[col + 1..].iter_mut().zip(pivot_row) {
                        *a -= f * b;
                    }
                }
            }
        }
        Ok(())
    }

    /// Solve `A X = B` in place for the row-major `n x ncols` block `b`.
    pub fn solve_in_place(&self, b: &mut [f64], ncols: usize) {
        // The condensation's block has `m* + np + 1` columns: with the width a constant the
        // row operations unroll (same operations, same order).
        match ncols {
            1 => self.solve_vector(b),
            2 => self.solve_block::<2>(b),
            3 => self.solve_block::<3>(b),
            4 => self.solve_block::<4>(b),
            5 => self.solve_block::<5>(b),
            6 => self.solve_block::<6>(b),
            7 => self.solve_block::<7>(b),
            8 => self.solve_block::<8>(b),
            9 => self.solve_block::<9>(b),
            _ => self.solve_columns(b, ncols),
        }
    }

    fn solve_block<const NCOLS: usize>(&self, b: &mut [f64]) {
        self.solve_columns(b, NCOLS);
    }

    #[inline(always)]
    fn solve_columns(&self, b: &mut [f64], ncols: usize) {
        let n = self.n;
        let b = &mut b[..n * ncols];
        for (c, &p) in self.swaps.iter().enumerate() {
            if p != c {
                for j in 0..ncols {
                    b.swap(c * ncols + j, p * ncols + j);
                }
            }
        }
        let lu = &self.lu;
        // Forward: row r -= L[r][c] row c, c < r.
        for r in 1..n {
            let (done, cur) = b.split_at_mut(r * ncols);
            let cur = &mut cur[..ncols];
            for (c, &f) in lu[r * n..r * n + r].iter().enumerate() {
                if f != 0.0 {
                    for (a, &v) in cur.iter_mut().zip(&done[c * ncols..(c + 1) * ncols]) {
                        *a -= f * v;
                    }
                }
            }
        }
        // Backward.
        for r in (0..n).rev() {
            let (cur, later) = b.split_at_mut((r + 1) * ncols);
            let cur = &mut cur[r * ncols..];
            for (c, &f) in lu[r * n + r + 1..(r + 1) * n].iter().enumerate() {
                if f != 0.0 {
                    for (a, &v) in cur.iter_mut().zip(&later[c * ncols..(c + 1) * ncols]) {
                        *a -= f * v;
                    }
                }
            }
            let inv = 1.0 / lu[r * n + r];
            for a in cur.iter_mut() {
                *a *= inv;
            }
        }
    }
}

impl SmallLu {
    /// [`solve_in_place`](Self::solve_in_place) for one right-hand side, with the same
    /// operations in the same order. The local solves of every Newton step and of the rounding
    /// probe take one column; through the general loop they took 7.1% of a sweep's time, and
    /// 4.1% this way (`perf record ringstiff sweep --threads 1 --method colloc-ring --half-ring
    /// --tol 1e-8 --grid rpm=100:2800:N --grid foundation-lb-in3=log:2.7:270:50 --out
    /// s.jsonl`, `N = 100` before and `200` after).
    fn solve_vector(&self, b: &mut [f64]) {
        let n = self.n;
        let b = &mut b[..n];
        for (c, &p) in self.swaps.iter().enumerate() {
            if p != c {
                b.swap(c, p);
            }
        }
        let lu = &self.lu;
        for r in 1..n {
            let mut a = b[r];
            for (&f, &v) in lu[r * n..r * n + r].iter().zip(&b[..r]) {
                if f != 0.0 {
                    a -= f * v;
                }
            }
            b[r] = a;
        }
        for r in (0..n).rev() {
            let mut a = b[r];
            for (&f, &v) in lu[r * n + r + 1..(r + 1) * n].iter().zip(&b[r + 1..]) {
                if f != 0.0 {
                    a -= f * v;
                }
            }
            b[r] = a * (1.0 / lu[r * n + r]);
        }
    }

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
        lu.solve_in_place(&mut b, 1);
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

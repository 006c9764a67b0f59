//! LU with partial pivoting of a band matrix in LAPACK's band storage (the algorithm of
//! `dgbtf2` and `dgbtrs`; Golub and Van Loan, *Matrix Computations*, 4.3.5): the fast path of
//! [`crate::banded`] when a system has no border columns (separated conditions and no unknown
//! parameters).
//!
//! With the rows sorted by their first column, row `i` spans columns `i - kl ..= i + ku`.
//! Pivoting among the `kl` rows below the diagonal widens `U` to `kl + ku` superdiagonals. The
//! candidates for the pivot of column `j` are the rows that reach column `j` and have not been
//! pivot rows yet, the same set as the general elimination's. Column `j` is stored contiguously
//! from row `j - kl - ku` to row `j + kl`, so each update of the elimination runs over
//! contiguous memory.
//!
//! Unlike `dgbtf2`, which updates the whole band, the elimination keeps each row's actual end
//! and each column's last nonzero below the diagonal, and updates only within them; the solves
//! use the same bounds. On the condensed collocation systems, whose continuity rows start at
//! different offsets below the diagonal, many entries of the band stay zero. An entry skipped is
//! an exact zero, so the factors and solutions are those of the full band (measured on the
//! sweep bench's cases: the same answers to the last bit, and 1% fewer instructions).

/// A band matrix and, after [`factor`](Self::factor), its LU factors with the pivots.
#[derive(Debug, Clone, Default)]
pub(crate) struct BandLu {
    n: usize,
    kl: usize,
    ku: usize,
    /// Column `j`, row `i` at `j * ld + i + kl + ku - j`, `ld = 2 kl + ku + 1`.
    ab: Vec<f64>,
    pivots: Vec<usize>,
    /// One past the last nonzero column of each row (of `U` after factoring).
    row_end: Vec<usize>,
    /// Nonzeros of `L` below the diagonal in each column.
    lower: Vec<usize>,
    /// The first row with a nonzero of `U` in each column.
    upper_top: Vec<usize>,
    /// `1 / U[j][j]`: the solves multiply (a division on the substitutions' critical path
    /// cost more than its rounding is worth).
    inv_diag: Vec<f64>,
    /// Largest magnitude in `U`.
    pub u_max: f64,
}

/// No usable pivot in this column.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ZeroPivot {
    pub column: usize,
}

impl BandLu {
    fn ld(&self) -> usize {
        2 * self.kl + self.ku + 1
    }

    #[cfg(test)]
    fn at(&self, i: usize, j: usize) -> usize {
        j * self.ld() + i + self.kl + self.ku - j
    }

    /// Clears to an `n x n` zero matrix with `kl` sub- and `ku` superdiagonals.
    pub fn reset(&mut self, n: usize, kl: usize, ku: usize) {
        self.n = n;
        self.kl = kl;
        self.ku = ku;
        self.ab.clear();
        self.ab.resize(n * (2 * kl + ku + 1), 0.0);
        self.pivots.clear();
        self.inv_diag.clear();
        self.row_end.clear();
        self.row_end.extend(0..n);
        self.lower.clear();
        self.upper_top.clear();
        self.u_max = 0.0;
    }

    /// Sets entry `(i, j)`, within the band (`j <= i + ku`, `i <= j + kl`).
    #[cfg(test)]
    pub fn set(&mut self, i: usize, j: usize, v: f64) {
        debug_assert!(j <= i + self.ku && i <= j + self.kl);
        let at = self.at(i, j);
        self.ab[at] = v;
        self.row_end[i] = self.row_end[i].max(j + 1);
    }

    /// Sets row `i` from column `first` on to `values` (within the band).
    pub fn set_row(&mut self, i: usize, first: usize, values: &[f64]) {
        debug_assert!(i <= first + self.kl && first + values.len() <= i + self.ku + 1);
        // Entry (i, c) sits at c (ld - 1) + i + kl + ku: one row is a stride of ld - 1.
        let stride = self.ld() - 1;
        let base = first * stride + i + self.kl + self.ku;
        for (t, &v) in values.iter().enumerate() {
            self.ab[base + t * stride] = v;
        }
        self.row_end[i] = self.row_end[i].max(first + values.len());
    }

    /// Factors in place: `P A = L U`, with the row interchanges in `pivots`.
    pub fn factor(&mut self) -> Result<(), ZeroPivot> {
        let (n, kl, ku, ld) = (self.n, self.kl, self.ku, self.ld());
        let diag = kl + ku;
        let mut u_max = 0.0f64;
        for j in 0..n {
            let km = kl.min(n - 1 - j);
            let col = &self.ab[j * ld + diag..j * ld + diag + km + 1];
            let mut jp = 0;
            let mut best = 0.0f64;
            for (t, v) in col.iter().enumerate() {
                if v.abs() > best {
                    best = v.abs();
                    jp = t;
                }
            }
            if best == 0.0 || !best.is_finite() {
                return Err(ZeroPivot { column: j });
            }
            self.pivots.push(j + jp);
            if jp != 0 {
                // Rows j and j + jp, over the columns where either has a nonzero.
                let end = self.row_end[j].max(self.row_end[j + jp]);
                for c in j..end {
                    let (a, b) = (c * ld + j + diag - c, c * ld + j + jp + diag - c);
                    self.ab.swap(a, b);
                }
                self.row_end.swap(j, j + jp);
            }
            let end = self.row_end[j];
            for c in j..end {
                u_max = u_max.max(self.ab[c * ld + j + diag - c].abs());
            }
            // The last nonzero below the pivot (rows further down start after column j).
            let below = &self.ab[j * ld + diag + 1..j * ld + diag + km + 1];
            let kt = below.iter().rposition(|&v| v != 0.0).map_or(0, |t| t + 1);
            self.lower.push(kt);
            let inv = 1.0 / self.ab[j * ld + diag];
            self.inv_diag.push(inv);
            if kt == 0 {
                continue;
            }
            for v in &mut self.ab[j * ld + diag + 1..j * ld + diag + kt + 1] {
                *v *= inv;
            }
            for c in j + 1..end {
                // Column c's rows j..=j + kt start at offset j + diag - c in its storage.
                let top = c * ld + j + diag - c;
                let a = self.ab[top];
                if a == 0.0 {
                    continue;
                }
                let (left, right) = self.ab.split_at_mut(c * ld);
                let l = &left[j * ld + diag + 1..j * ld + diag + kt + 1];
                for (x, &m) in right[top - c * ld + 1..top - c * ld + kt + 1]
                    .iter_mut()
                    .zip(l)
                {
                    *x -= m * a;
                }
            }
            for e in &mut self.row_end[j + 1..j + kt + 1] {
                *e = (*e).max(end);
            }
        }
        // Column j of U holds rows i <= j whose row reaches column j.
        self.upper_top.clear();
        for j in 0..n {
            let from = j.saturating_sub(diag);
            let top = (from..j).find(|&i| self.row_end[i] > j).unwrap_or(j);
            self.upper_top.push(top);
        }
        self.u_max = u_max;
        Ok(())
    }

    /// Solves `A x = b` in place.
    pub fn solve(&self, b: &mut [f64]) {
        let (n, kl, ku, ld) = (self.n, self.kl, self.ku, self.ld());
        let diag = kl + ku;
        for j in 0..n {
            let p = self.pivots[j];
            if p != j {
                b.swap(j, p);
            }
            let bj = b[j];
            let kt = self.lower[j];
            if bj != 0.0 && kt > 0 {
                let l = &self.ab[j * ld + diag + 1..j * ld + diag + kt + 1];
                for (x, &m) in b[j + 1..j + 1 + kt].iter_mut().zip(l) {
                    *x -= m * bj;
                }
            }
        }
        for j in (0..n).rev() {
            let xj = b[j] * self.inv_diag[j];
            b[j] = xj;
            if xj != 0.0 {
                let top = self.upper_top[j];
                let u = &self.ab[j * ld + top + diag - j..j * ld + diag];
                for (x, &v) in b[top..j].iter_mut().zip(u) {
                    *x -= v * xj;
                }
            }
        }
    }

    /// Solves `A^T x = c` in place.
    pub fn solve_transpose(&self, c: &mut [f64]) {
        let (n, kl, ku, ld) = (self.n, self.kl, self.ku, self.ld());
        let diag = kl + ku;
        // U^T y = c.
        for j in 0..n {
            let top = self.upper_top[j];
            let u = &self.ab[j * ld + top + diag - j..j * ld + diag];
            let s: f64 = c[top..j].iter().zip(u).map(|(a, b)| a * b).sum();
            c[j] = (c[j] - s) * self.inv_diag[j];
        }
        // L^T with the interchanges, backwards.
        for j in (0..n.saturating_sub(1)).rev() {
            let kt = self.lower[j];
            let l = &self.ab[j * ld + diag + 1..j * ld + diag + kt + 1];
            let s: f64 = c[j + 1..j + 1 + kt].iter().zip(l).map(|(a, b)| a * b).sum();
            c[j] -= s;
            let p = self.pivots[j];
            if p != j {
                c.swap(j, p);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Builds the `n x n` band matrix with entries `entry(i, j)` (zeros left out), factors it
    /// and checks both solves against its dense copy; returns the factors.
    fn factored_and_checked(
        n: usize,
        kl: usize,
        ku: usize,
        mut entry: impl FnMut(usize, usize) -> f64,
    ) -> BandLu {
        let mut dense = vec![0.0; n * n];
        let mut lu = BandLu::default();
        lu.reset(n, kl, ku);
        for i in 0..n {
            for j in i.saturating_sub(kl)..(i + ku + 1).min(n) {
                let v = entry(i, j);
                if v != 0.0 {
                    dense[i * n + j] = v;
                    lu.set(i, j, v);
                }
            }
        }
        let (x, mut b, mut bt) = crate::dense_check::problem(&dense, n);
        lu.factor().unwrap();
        lu.solve(&mut b);
        lu.solve_transpose(&mut bt);
        crate::dense_check::assert_solution(&b, &x, "solve");
        crate::dense_check::assert_solution(&bt, &x, "transpose");
        lu
    }

    /// A random band system against its dense product, both ways.
    #[test]
    fn solves_and_transposes_a_band_system() {
        let mut rnd = crate::dense_check::entries(7);
        factored_and_checked(11, 3, 2, |_, _| rnd());
    }

    /// Zeros inside the band (rows that end early, columns with few entries below the
    /// diagonal) and small diagonals, so that rows are interchanged and the elimination's
    /// bounds are exercised.
    #[test]
    fn solves_a_sparse_band_system_with_interchanges() {
        let mut rnd = crate::dense_check::entries(11);
        let lu = factored_and_checked(14, 4, 3, |i, j| {
            let keep = rnd();
            let v = rnd();
            match (i == j, keep > 0.0) {
                (true, _) => 1e-3 * v + 1e-4,
                (false, true) => v,
                (false, false) => 0.0,
            }
        });
        assert!(lu.pivots.iter().enumerate().any(|(j, &p)| p != j));
    }

    #[test]
    fn a_zero_column_is_reported() {
        let mut lu = BandLu::default();
        lu.reset(3, 1, 1);
        lu.set(0, 0, 1.0);
        lu.set(2, 2, 1.0);
        lu.set(0, 1, 2.0);
        assert_eq!(lu.factor(), Err(ZeroPivot { column: 1 }));
    }
}

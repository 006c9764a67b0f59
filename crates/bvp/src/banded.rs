//! Bordered band LU with partial pivoting for the condensed collocation system (COLNEW's block
//! linear algebra part, in the spirit of de Boor and Weiss's SOLVEBLOK).
//!
//! Band columns are the mesh states in order along the domain; every row touches a window of
//! them (a continuity row spans two neighbouring states). Border columns are dense: the unknown
//! parameters, and copies of end values that a non-separated condition needs far from where it
//! is placed (periodic conditions, for instance). A copy `y = s` is tied to its state by one extra
//! row, the device of Ascher and Russell (1981) that turns non-separated conditions into
//! separated ones; here it costs `nb` dense columns instead of `nb` extra states per mesh point.
//!
//! A system without border columns (separated conditions and no unknown parameters, as on the
//! half ring) is factored in LAPACK's band storage by [`crate::band_lu`], whose updates run over
//! contiguous memory.
//! Otherwise elimination runs over the band columns in order, choosing each pivot by partial
//! pivoting among the rows that have reached that column; the remaining `nb` rows then form a
//! dense Schur complement in the border columns. `benches/half_ring.rs` (group `linear_solver`)
//! compares this with faer's general sparse LU on the same systems: on these narrow-banded
//! systems it is several times faster, which is why it is the default.

use crate::band_lu::BandLu;
use crate::dense_lu::SmallLu;

/// The rows of the system and, after [`factor`](Self::factor), its LU factors.
#[derive(Debug, Clone, Default)]
pub(crate) struct BorderedBand {
    n_band: usize,
    nb: usize,
    w: usize,
    nrows: usize,
    start: Vec<usize>,
    end: Vec<usize>,
    band: Vec<f64>,
    border: Vec<f64>,
    order: Vec<usize>,
    active: Vec<usize>,
    pivot_row: Vec<usize>,
    elim_ptr: Vec<usize>,
    elim: Vec<(usize, f64)>,
    schur_rows: Vec<usize>,
    schur: SmallLu,
    schur_mat: Vec<f64>,
    scratch: Vec<f64>,
    ybuf: Vec<f64>,
    /// `||S A D||_1`, computed when the condition estimate first asks for it (the rows are
    /// kept intact by the band storage path) or before the general elimination changes them.
    norm1: Option<f64>,
    col_sums: Vec<f64>,
    /// Largest magnitude in the factors (pivot rows, their border parts and the Schur
    /// complement) over the largest of the equilibrated matrix (below 2): the growth factor of
    /// the elimination, whose size decides whether a solve is refined.
    growth: f64,
    /// The factors in band storage, used instead of the elimination lists when there are no
    /// border columns (`nb == 0`).
    banded: Option<BandLu>,
    /// Row equilibration: row `r` was multiplied by `row_scale[r]`, a power of two that brings
    /// its largest entry into `[1, 2)` (exact, and it makes partial pivoting and the condition
    /// estimate independent of how the equations are scaled).
    row_scale: Vec<f64>,
    /// Column scaling used only by the condition estimate: the estimate is that of `S A D`,
    /// independent of the units of the unknowns.
    col_scale: Vec<f64>,
}

/// Elimination found no usable pivot at this column.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct BandSingular {
    pub column: usize,
}

impl BorderedBand {
    /// Clears the system to `nrows` rows over `n_band + nb` columns, each row's band part a
    /// window of `w` columns.
    pub fn reset(&mut self, n_band: usize, nb: usize, w: usize) {
        self.n_band = n_band;
        self.nb = nb;
        self.w = w;
        self.nrows = 0;
        self.start.clear();
        self.end.clear();
        self.band.clear();
        self.border.clear();
    }

    /// Appends a zero row whose band part starts at column `start`; returns its index.
    pub fn push_row(&mut self, start: usize) -> usize {
        self.start.push(start);
        self.end.push(start);
        self.band.resize(self.band.len() + self.w, 0.0);
        self.border.resize(self.border.len() + self.nb, 0.0);
        self.nrows += 1;
        self.nrows - 1
    }

    /// Adds `v` at band column `col` of row `r` (within the row's window).
    pub fn add_band(&mut self, r: usize, col: usize, v: f64) {
        let off = col - self.start[r];
        debug_assert!(off < self.w);
        self.band[r * self.w + off] += v;
        self.end[r] = self.end[r].max(col + 1);
    }

    /// Adds `v` at border column `b` of row `r`.
    pub fn add_border(&mut self, r: usize, b: usize, v: f64) {
        self.border[r * self.nb + b] += v;
    }

    pub fn unknowns(&self) -> usize {
        self.n_band + self.nb
    }

    /// `||S A D||_1` of the row-equilibrated rows, after choosing the column scaling `D`
    /// (powers of two bringing each column's largest entry into `[1, 2)`).
    fn column_norm1(&mut self) -> f64 {
        let n = self.unknowns();
        let (w, nb, n_band) = (self.w, self.nb, self.n_band);
        // Column sums in `col_sums`, column maxima in `col_scale` (then turned into scales).
        let col = &mut self.col_sums;
        let big = &mut self.col_scale;
        col.clear();
        col.resize(n, 0.0);
        big.clear();
        big.resize(n, 0.0);
        for r in 0..self.nrows {
            let s = self.start[r];
            let len = self.end[r] - s;
            let row = &self.band[r * w..r * w + len];
            for ((c, m), v) in col[s..s + len]
                .iter_mut()
                .zip(&mut big[s..s + len])
                .zip(row)
            {
                *c += v.abs();
                *m = m.max(v.abs());
            }
            let border = &self.border[r * nb..(r + 1) * nb];
            for ((c, m), v) in col[n_band..].iter_mut().zip(&mut big[n_band..]).zip(border) {
                *c += v.abs();
                *m = m.max(v.abs());
            }
        }
        let mut norm = 0.0f64;
        for (m, c) in big.iter_mut().zip(col.iter()) {
            *m = binade_scale(*m);
            norm = norm.max(c * *m);
        }
        norm
    }

    /// Moves row `r`'s window to start at `new_start` (entries before it are zero).
    fn rebase(&mut self, r: usize, new_start: usize) {
        let shift = new_start - self.start[r];
        let row = &mut self.band[r * self.w..(r + 1) * self.w];
        row.copy_within(shift.min(self.w).., 0);
        for v in row[self.w - shift.min(self.w)..].iter_mut() {
            *v = 0.0;
        }
        self.start[r] = new_start;
        self.end[r] = self.end[r].max(new_start);
    }

    /// Scales every row by a power of two so that its largest entry lies in `[1, 2)`.
    fn equilibrate_rows(&mut self) {
        let (w, nb) = (self.w, self.nb);
        self.row_scale.clear();
        for r in 0..self.nrows {
            // Entries past the row's end are zero.
            let band = &mut self.band[r * w..r * w + self.end[r] - self.start[r]];
            let border = &mut self.border[r * nb..(r + 1) * nb];
            let scale = binade_scale(max_abs(border, max_abs(band, 0.0)));
            if scale != 1.0 {
                band.iter_mut().for_each(|v| *v *= scale);
                border.iter_mut().for_each(|v| *v *= scale);
            }
            self.row_scale.push(scale);
        }
    }

    /// LU factorization with partial pivoting of the row-equilibrated system.
    pub fn factor(&mut self) -> Result<(), BandSingular> {
        if self.nrows != self.unknowns() {
            return Err(BandSingular { column: 0 });
        }
        let (w, nb) = (self.w, self.nb);
        self.equilibrate_rows();
        self.norm1 = (nb > 0).then(|| self.column_norm1());
        self.order.clear();
        self.order.extend(0..self.nrows);
        // Rows are usually pushed in the order of their first column already.
        if !self.order.is_sorted_by_key(|&r| self.start[r]) {
            let start = std::mem::take(&mut self.start);
            self.order.sort_by_key(|&r| start[r]);
            self.start = start;
        }
        if nb == 0 {
            return self.factor_band();
        }
        self.active.clear();
        self.pivot_row.clear();
        self.elim_ptr.clear();
        self.elim.clear();
        self.elim_ptr.push(0);
        let mut next = 0;
        let mut big = 0.0f64;
        for j in 0..self.n_band {
            while next < self.nrows && self.start[self.order[next]] <= j {
                self.active.push(self.order[next]);
                next += 1;
            }
            // The pivot: the largest entry of column j among the active rows (each starts at
            // or before j; an entry past its window is zero).
            let mut best = 0.0;
            let mut at = usize::MAX;
            for (a, &r) in self.active.iter().enumerate() {
                let off = j - self.start[r];
                let v = if off < w { self.band[r * w + off] } else { 0.0 };
                if v.abs() > best {
                    best = v.abs();
                    at = a;
                }
            }
            if at == usize::MAX || !best.is_finite() {
                return Err(BandSingular { column: j });
            }
            let p = self.active.swap_remove(at);
            self.pivot_row.push(p);
            let (ps, pe) = (self.start[p], self.end[p]);
            let inv = 1.0 / self.band[p * w + j - ps];
            big = self.band[p * w + j - ps..p * w + pe - ps]
                .iter()
                .chain(&self.border[p * nb..(p + 1) * nb])
                .fold(big, |a, v| a.max(v.abs()));
            for a in 0..self.active.len() {
                let r = self.active[a];
                let off = j - self.start[r];
                let v = if off < w { self.band[r * w + off] } else { 0.0 };
                if v == 0.0 {
                    continue;
                }
                let l = v * inv;
                self.elim.push((r, l));
                if pe > self.start[r] + w {
                    self.rebase(r, j + 1);
                }
                let rs = self.start[r];
                // row r -= l * row p over columns j + 1..pe; column j becomes zero (row r
                // starts at or before j, or at j + 1 after a rebase).
                let (prow, row) = two_rows(&mut self.band, w, p, r);
                if j >= rs {
                    row[j - rs] = 0.0;
                }
                let from = (j + 1).max(rs);
                for (x, &y) in row[from - rs..pe - rs]
                    .iter_mut()
                    .zip(&prow[from - ps..pe - ps])
                {
                    *x -= l * y;
                }
                if pe > self.end[r] {
                    self.end[r] = pe;
                }
                if nb > 0 {
                    let (pborder, border) = two_rows(&mut self.border, nb, p, r);
                    for (x, &y) in border.iter_mut().zip(pborder.iter()) {
                        *x -= l * y;
                    }
                }
            }
            self.elim_ptr.push(self.elim.len());
        }
        // Remaining rows: the Schur complement on the border columns.
        self.schur_rows.clear();
        self.schur_rows.extend_from_slice(&self.active);
        self.schur_rows.extend_from_slice(&self.order[next..]);
        if self.schur_rows.len() != nb {
            return Err(BandSingular {
                column: self.n_band,
            });
        }
        self.schur_mat.clear();
        for &r in &self.schur_rows {
            self.schur_mat
                .extend_from_slice(&self.border[r * nb..(r + 1) * nb]);
        }
        big = self.schur_mat.iter().fold(big, |a, v| a.max(v.abs()));
        self.growth = big / 2.0;
        if nb > 0 {
            self.schur
                .factor(nb, &self.schur_mat)
                .map_err(|z| BandSingular {
                    column: self.n_band + z.index,
                })?;
        }
        Ok(())
    }

    /// [`factor`](Self::factor) without border columns: the rows in the order of their first
    /// column, as a band matrix, by [`BandLu`].
    fn factor_band(&mut self) -> Result<(), BandSingular> {
        let w = self.w;
        let (mut kl, mut ku) = (0, 0);
        for (i, &r) in self.order.iter().enumerate() {
            kl = kl.max(i.saturating_sub(self.start[r]));
            ku = ku.max(self.end[r].saturating_sub(i + 1));
        }
        let mut lu = self.banded.take().unwrap_or_default();
        lu.reset(self.n_band, kl, ku);
        for (i, &r) in self.order.iter().enumerate() {
            let s = self.start[r];
            lu.set_row(i, s, &self.band[r * w..r * w + self.end[r] - s]);
        }
        let outcome = lu.factor();
        self.growth = lu.u_max / 2.0;
        self.banded = Some(lu);
        outcome.map_err(|z| BandSingular { column: z.column })
    }

    /// The growth factor of the last factorization (see the field).
    pub fn growth(&self) -> f64 {
        self.growth
    }

    /// Solve `A x = b` in place: `b` is indexed by row on entry, by unknown on exit.
    pub fn solve(&mut self, b: &mut [f64]) {
        for (v, s) in b.iter_mut().zip(&self.row_scale) {
            *v *= s;
        }
        self.solve_equilibrated(b);
    }

    /// Solve with the equilibrated system `S A`.
    fn solve_equilibrated(&mut self, b: &mut [f64]) {
        if self.nb == 0 {
            if let Some(lu) = &self.banded {
                let mut y = std::mem::take(&mut self.scratch);
                y.clear();
                y.extend(self.order.iter().map(|&r| b[r]));
                lu.solve(&mut y);
                b.copy_from_slice(&y);
                self.scratch = y;
                return;
            }
        }
        let (w, nb, n_band) = (self.w, self.nb, self.n_band);
        for j in 0..n_band {
            let bp = b[self.pivot_row[j]];
            if bp != 0.0 {
                for &(r, l) in &self.elim[self.elim_ptr[j]..self.elim_ptr[j + 1]] {
                    b[r] -= l * bp;
                }
            }
        }
        // Reused buffers: the border unknowns and the solution.
        let mut y = std::mem::take(&mut self.ybuf);
        y.clear();
        y.extend(self.schur_rows.iter().map(|&r| b[r]));
        if nb > 0 {
            self.schur.solve_in_place(&mut y, 1);
        }
        let mut x = std::mem::take(&mut self.scratch);
        x.clear();
        x.resize(n_band + nb, 0.0);
        x[n_band..].copy_from_slice(&y);
        for j in (0..n_band).rev() {
            let p = self.pivot_row[j];
            let ps = self.start[p];
            let mut s = b[p];
            for c in j + 1..self.end[p] {
                s -= self.band[p * w + c - ps] * x[c];
            }
            for (bi, yb) in y.iter().enumerate() {
                s -= self.border[p * nb + bi] * yb;
            }
            x[j] = s / self.band[p * w + j - ps];
        }
        b.copy_from_slice(&x);
        self.scratch = x;
        self.ybuf = y;
    }

    /// Solve `A^T x = c` in place: `c` is indexed by unknown on entry, by row on exit.
    #[cfg(test)]
    pub fn solve_transpose(&mut self, c: &mut [f64]) {
        self.solve_transpose_equilibrated(c);
        for (v, s) in c.iter_mut().zip(&self.row_scale) {
            *v *= s;
        }
    }

    /// Solve with the transpose of the equilibrated system `S A`.
    fn solve_transpose_equilibrated(&mut self, c: &mut [f64]) {
        if self.nb == 0 {
            if let Some(lu) = &self.banded {
                lu.solve_transpose(c);
                let mut u = std::mem::take(&mut self.scratch);
                u.clear();
                u.resize(c.len(), 0.0);
                for (i, &r) in self.order.iter().enumerate() {
                    u[r] = c[i];
                }
                c.copy_from_slice(&u);
                self.scratch = u;
                return;
            }
        }
        let (w, nb, n_band) = (self.w, self.nb, self.n_band);
        let mut u = vec![0.0; self.nrows];
        let mut cc = c.to_vec();
        for j in 0..n_band {
            let p = self.pivot_row[j];
            let ps = self.start[p];
            let up = cc[j] / self.band[p * w + j - ps];
            u[p] = up;
            for col in j + 1..self.end[p] {
                cc[col] -= self.band[p * w + col - ps] * up;
            }
            for bi in 0..nb {
                cc[n_band + bi] -= self.border[p * nb + bi] * up;
            }
        }
        if nb > 0 {
            let mut ys = cc[n_band..].to_vec();
            self.schur
                .solve_transpose_in_place(&mut ys, &mut self.scratch);
            for (i, &r) in self.schur_rows.iter().enumerate() {
                u[r] = ys[i];
            }
        }
        for j in (0..n_band).rev() {
            let p = self.pivot_row[j];
            let mut acc = 0.0;
            for &(r, l) in &self.elim[self.elim_ptr[j]..self.elim_ptr[j + 1]] {
                acc += l * u[r];
            }
            u[p] -= acc;
        }
        c.copy_from_slice(&u);
    }
}

/// Rows `p` (read) and `r` (written, `r != p`) of a row-major array of rows of `width`.
fn two_rows(rows: &mut [f64], width: usize, p: usize, r: usize) -> (&[f64], &mut [f64]) {
    if p < r {
        let (a, b) = rows.split_at_mut(r * width);
        (&a[p * width..(p + 1) * width], &mut b[..width])
    } else {
        let (a, b) = rows.split_at_mut(p * width);
        (&b[..width], &mut a[r * width..(r + 1) * width])
    }
}

/// The largest of `from` and the magnitudes in `values` (NaN entries are passed over).
fn max_abs(values: &[f64], from: f64) -> f64 {
    values
        .iter()
        .fold(from, |m, v| if v.abs() > m { v.abs() } else { m })
}

/// The power of two that brings `m > 0` into `[1, 2)`: `2^-floor(log2 m)`, read off the
/// exponent bits for normal numbers; 1 for zero, non-finite or subnormal `m`.
fn binade_scale(m: f64) -> f64 {
    if !(m.is_normal() && m > 0.0) {
        return 1.0;
    }
    let e = ((m.to_bits() >> 52) & 0x7ff) as i64 - 1023;
    let biased = 1023 - e;
    if (1..=2046).contains(&biased) {
        f64::from_bits((biased as u64) << 52)
    } else {
        2f64.powi(-(e as i32))
    }
}

impl BorderedBand {
    /// Hager–Higham estimate of the 1-norm condition number `||S A D||_1 ||(S A D)^-1||_1` of
    /// the row- and column-equilibrated system from the factors (Higham, *Accuracy and Stability of Numerical
    /// Algorithms*, Alg. 15.3); `||S A D||_1` is taken from the rows before the general
    /// elimination changes them, or on first use (the band storage path keeps them).
    pub fn condition_estimate(&mut self) -> f64 {
        let norm_a = match self.norm1 {
            Some(norm) => norm,
            None => {
                let norm = self.column_norm1();
                self.norm1 = Some(norm);
                norm
            }
        };
        let n = self.unknowns();
        let this = std::cell::RefCell::new(self);
        crate::condition::condition_1norm(
            n,
            norm_a,
            // (S A D)^-1 = D^-1 (S A)^-1 and (S A D)^-T = (S A)^-T D^-1.
            |x| {
                let mut b = this.borrow_mut();
                b.solve_equilibrated(x);
                for (v, d) in x.iter_mut().zip(&b.col_scale) {
                    *v /= d;
                }
                true
            },
            |x| {
                let mut b = this.borrow_mut();
                for (v, d) in x.iter_mut().zip(&b.col_scale) {
                    *v /= d;
                }
                b.solve_transpose_equilibrated(x)
            },
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Dense check: a random-ish banded system with two border columns, and without (the
    /// band storage path).
    #[test]
    fn solves_and_transposes_a_bordered_band_system() {
        solves_and_transposes(2);
        solves_and_transposes(0);
    }

    fn solves_and_transposes(nb: usize) {
        let (n_band, w) = (8, 5);
        let n = n_band + nb;
        let mut dense = vec![0.0; n * n];
        let mut bb = BorderedBand::default();
        bb.reset(n_band, nb, w);
        let mut rnd = crate::dense_check::entries(1);
        // Without borders the rows are pushed in reverse, so that sorting them is exercised.
        for idx in 0..n {
            let r = if nb == 0 { n - 1 - idx } else { idx };
            let s = if r < n_band {
                r.saturating_sub(1)
            } else {
                (r - n_band) * 3
            };
            let row = bb.push_row(s);
            for c in s..(s + 3).min(n_band) {
                let v = rnd();
                bb.add_band(row, c, v);
                dense[row * n + c] += v;
            }
            for b in 0..nb {
                let v = rnd();
                bb.add_border(row, b, v);
                dense[row * n + n_band + b] += v;
            }
        }
        let (x, mut b, mut bt) = crate::dense_check::problem(&dense, n);
        bb.factor().unwrap();
        bb.solve(&mut b);
        bb.solve_transpose(&mut bt);
        crate::dense_check::assert_solution(&b, &x, "solve");
        crate::dense_check::assert_solution(&bt, &x, "transpose");
    }
}

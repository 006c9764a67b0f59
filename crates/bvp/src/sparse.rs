//! The condensed global system through faer's general sparse LU (the alternative to
//! [`crate::banded`]; chosen with [`crate::LinearSolver::SparseLu`]).
//!
//! Unknowns: every mesh state (interfaces carry two, one per side) and the parameters. Rows: the
//! conditions, then `m*` continuity rows per subinterval `[-Gamma | I | Pi]`. The pattern is fixed
//! for a mesh, so the symbolic factorization is computed once and reused by every Newton step on
//! that mesh.

use faer::linalg::solvers::SolveCore;
use faer::sparse::linalg::solvers::{Lu, SymbolicLu};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMat};
use faer::{Conj, MatMut};

use crate::error::{BvpError, Singularity};

/// Sparse pattern in generation order plus its CSC form.
pub(crate) struct SparseSystem {
    pub nrows: usize,
    symbolic: SymbolicSparseColMat<usize>,
    /// generation index -> CSC slot
    map: Vec<usize>,
    pub values: Vec<f64>,
    csc_values: Vec<f64>,
    lu_symbolic: Option<SymbolicLu<usize>>,
    lu: Option<Lu<usize, f64>>,
}

impl SparseSystem {
    /// Builds the CSC structure for `entries` (no duplicates) of an `n x n` system.
    pub fn new(n: usize, entries: Vec<(usize, usize)>) -> Self {
        let mut order: Vec<usize> = (0..entries.len()).collect();
        order.sort_unstable_by_key(|&e| (entries[e].1, entries[e].0));
        let mut col_ptr = vec![0usize; n + 1];
        let mut row_idx = Vec::with_capacity(entries.len());
        let mut map = vec![0usize; entries.len()];
        for (slot, &e) in order.iter().enumerate() {
            col_ptr[entries[e].1 + 1] += 1;
            row_idx.push(entries[e].0);
            map[e] = slot;
        }
        for c in 0..n {
            col_ptr[c + 1] += col_ptr[c];
        }
        let symbolic = SymbolicSparseColMat::new_checked(n, n, col_ptr, None, row_idx);
        let nnz = entries.len();
        Self {
            nrows: n,
            symbolic,
            map,
            values: vec![0.0; nnz],
            csc_values: vec![0.0; nnz],
            lu_symbolic: None,
            lu: None,
        }
    }

    /// Factor the matrix whose values (generation order) are in `self.values`.
    pub fn factor(&mut self) -> Result<(), BvpError> {
        for (e, &slot) in self.map.iter().enumerate() {
            self.csc_values[slot] = self.values[e];
        }
        if self.csc_values.iter().any(|v| !v.is_finite()) {
            return Err(self.singular(0));
        }
        if self.lu_symbolic.is_none() {
            let s = SymbolicLu::try_new(self.symbolic.as_ref()).map_err(|_| self.singular(0))?;
            self.lu_symbolic = Some(s);
        }
        let sym = self.lu_symbolic.clone().ok_or_else(|| self.singular(0))?;
        let mat = SparseColMatRef::new(self.symbolic.as_ref(), &self.csc_values);
        match Lu::try_new_with_symbolic(sym, mat) {
            Ok(lu) => {
                self.lu = Some(lu);
                Ok(())
            }
            Err(faer::sparse::linalg::LuError::SymbolicSingular { index }) => {
                Err(self.singular(index))
            }
            Err(_) => Err(self.singular(0)),
        }
    }

    fn singular(&self, index: usize) -> BvpError {
        BvpError::SingularSystem {
            kind: Singularity::ZeroPivot { index },
            intervals: 0,
        }
    }

    /// Solve in place with the last factorization; a non-finite result means a zero pivot.
    pub fn solve(&self, rhs: &mut [f64]) -> Result<(), BvpError> {
        let lu = self.lu.as_ref().ok_or_else(|| self.singular(0))?;
        lu.solve_in_place_with_conj(
            Conj::No,
            MatMut::from_column_major_slice_mut(rhs, self.nrows, 1),
        );
        if rhs.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(self.singular(0))
        }
    }

    fn solve_transpose(&self, rhs: &mut [f64]) {
        if let Some(lu) = self.lu.as_ref() {
            lu.solve_transpose_in_place_with_conj(
                Conj::No,
                MatMut::from_column_major_slice_mut(rhs, self.nrows, 1),
            );
        }
    }

    /// Hager–Higham estimate of the 1-norm condition number `||A||_1 ||A^-1||_1`
    /// (Higham, *Accuracy and Stability of Numerical Algorithms*, Alg. 15.3).
    pub fn condition_estimate(&self) -> f64 {
        let n = self.nrows;
        let col_ptr = self.symbolic.col_ptr();
        let mut norm_a: f64 = 0.0;
        for c in 0..n {
            let s: f64 = self.csc_values[col_ptr[c]..col_ptr[c + 1]]
                .iter()
                .map(|v| v.abs())
                .sum();
            norm_a = norm_a.max(s);
        }
        crate::condition::condition_1norm(
            n,
            norm_a,
            |x| self.solve(x).is_ok(),
            |x| self.solve_transpose(x),
        )
    }
}

//! The nodes and states of a [`Solution`] in bulk, like scipy's `sol.x` and `sol.y`: as faer
//! matrices, and as nalgebra ones behind the `nalgebra` feature.
//!
//! Nodes are the final mesh points region by region; an interface point appears once for each
//! side, with that side's one-sided state (the solution may jump there). The state at a node
//! stacks each component and its derivatives below its order, `(u_0, u_0', ..., u_1, ...)`, as
//! everywhere in the crate (`m* = sum m_i` rows).

use faer::{Mat, MatRef};

use super::Solution;
use crate::error::BvpError;

impl Solution {
    /// The final mesh points, region by region (an interface point once per side): scipy's
    /// `sol.x`. Column `j` of [`states`](Self::states) is the state at `nodes()[j]`.
    ///
    /// ```
    /// # use bvp::*;
    /// // u'' = -u on [0, pi/2], u(0) = 0, u(pi/2) = 1: u = sin x.
    /// let sys = FnSystem::new(vec![2], |_x, z: &[f64], _p: &[f64], f: &mut [f64]| f[0] = -z[0]).linear();
    /// let bc = LinearConditions::new()
    ///     .dirichlet(Endpoint::start(0), 0, 0.0)
    ///     .dirichlet(Endpoint::end(0), 0, 1.0);
    /// let sol = solve(&Problem::new(sys, bc, Domain::interval(0.0, std::f64::consts::FRAC_PI_2)?)?, &SolverOptions::default())?;
    /// let (x, y) = (sol.nodes(), sol.states());
    /// assert_eq!((y.nrows(), y.ncols()), (2, x.len()));
    /// for (j, &xj) in x.iter().enumerate() {
    ///     assert!((y[(0, j)] - xj.sin()).abs() < 1e-9); // u
    ///     assert!((y[(1, j)] - xj.cos()).abs() < 1e-9); // u'
    /// }
    /// # Ok::<(), BvpError>(())
    /// ```
    pub fn nodes(&self) -> Vec<f64> {
        (0..self.mesh.region_count())
            .flat_map(|r| self.mesh.points(r).iter().copied())
            .collect()
    }

    /// The region of each node of [`nodes`](Self::nodes).
    pub fn node_regions(&self) -> Vec<usize> {
        (0..self.mesh.region_count())
            .flat_map(|r| std::iter::repeat_n(r, self.mesh.points(r).len()))
            .collect()
    }

    /// The state at every node, `m* x nodes().len()`: scipy's `sol.y`, with the derivatives
    /// below each component's order as rows.
    pub fn states(&self) -> Mat<f64> {
        self.node_states().to_owned()
    }

    /// The state at each of `xs` (at an interface, the right-hand limit, as
    /// [`value`](Self::value)), `m* x xs.len()`: scipy's `sol.sol(x)`.
    ///
    /// # Errors
    /// [`BvpError::OutsideDomain`] for a point outside `[a, b]` (or not a number).
    ///
    /// ```
    /// # use bvp::*;
    /// // u' = u on [0, 1], u(0) = 1: u = e^x.
    /// let sys = FnSystem::new(vec![1], |_x, z: &[f64], _p: &[f64], f: &mut [f64]| f[0] = z[0]).linear();
    /// let bc = LinearConditions::new().dirichlet(Endpoint::start(0), 0, 1.0);
    /// let sol = solve(&Problem::new(sys, bc, Domain::interval(0.0, 1.0)?)?, &SolverOptions::default())?;
    /// let y = sol.states_at(&[0.1, 0.55, 0.9])?;
    /// assert!((y[(0, 1)] - 0.55f64.exp()).abs() < 1e-8);
    /// assert!(sol.states_at(&[1.5]).is_err());
    /// # Ok::<(), BvpError>(())
    /// ```
    pub fn states_at(&self, xs: &[f64]) -> Result<Mat<f64>, BvpError> {
        let mstar = self.lay.mstar;
        let mut flat = vec![0.0; mstar * xs.len()];
        for (&x, column) in xs.iter().zip(flat.chunks_exact_mut(mstar.max(1))) {
            let r = self.region_of(x)?;
            self.state_in_region(r, x, column)?;
        }
        Ok(MatRef::from_column_major_slice(&flat, mstar, xs.len()).to_owned())
    }

    /// The node states as a view of the solution's own storage, column by column.
    fn node_states(&self) -> MatRef<'_, f64> {
        let mstar = self.lay.mstar;
        let count = self.z.len() / mstar;
        debug_assert_eq!(
            count,
            self.mesh.intervals() + self.mesh.region_count(),
            "one state per node"
        );
        MatRef::from_column_major_slice(&self.z, mstar, count)
    }
}

#[cfg(feature = "nalgebra")]
impl Solution {
    /// [`nodes`](Self::nodes) as a nalgebra vector (feature `nalgebra`).
    pub fn nodes_dvector(&self) -> nalgebra::DVector<f64> {
        nalgebra::DVector::from_vec(self.nodes())
    }

    /// [`states`](Self::states) as a nalgebra matrix, `m* x nodes` (feature `nalgebra`).
    pub fn states_dmatrix(&self) -> nalgebra::DMatrix<f64> {
        let y = self.node_states();
        nalgebra::DMatrix::from_column_slice(y.nrows(), y.ncols(), &self.z)
    }

    /// [`states_at`](Self::states_at) as a nalgebra matrix, `m* x xs.len()` (feature
    /// `nalgebra`).
    ///
    /// # Errors
    /// As [`states_at`](Self::states_at).
    pub fn states_at_dmatrix(&self, xs: &[f64]) -> Result<nalgebra::DMatrix<f64>, BvpError> {
        let y = self.states_at(xs)?;
        Ok(nalgebra::DMatrix::from_fn(y.nrows(), y.ncols(), |i, j| {
            y[(i, j)]
        }))
    }
}

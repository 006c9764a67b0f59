//! The memory a solve reuses: buffers of finished solves and the basis tables per `(k, max m)`.

use std::collections::HashMap;
use std::sync::Arc;

use crate::discrete::Spare;
use crate::layout::Tables;

/// Spares of more subintervals than this are not kept.
const SPARE_LIMIT: usize = 4096;

/// Buffers and tables that solves reuse, held by the caller: one per thread.
///
/// A solver called in a loop (a sweep, a benchmark, a continuation) allocates its
/// per-subinterval blocks once and builds the basis tables of each `(k, max m)` once when it is
/// handed the same workspace. [`solve`](crate::solve) creates a fresh one per call;
/// [`solve_with`](crate::solve_with) takes one. A `Workspace` is `Send` but not shared: a
/// parallel sweep gives each worker its own (for example with rayon's `map_init`).
///
/// ```
/// use bvp::*;
/// let sys = FnSystem::new(vec![2], |_x, z: &[f64], _p: &[f64], f: &mut [f64]| f[0] = -z[0]).linear();
/// let bc = LinearConditions::new()
///     .row(vec![Term::new(Endpoint::start(0), 0, 0, 1.0)], 0.0)
///     .row(vec![Term::new(Endpoint::end(0), 0, 0, 1.0)], 1.0);
/// let problem = Problem::new(sys, bc, Domain::interval(0.0, 1.0)?)?;
/// let mut ws = Workspace::new();
/// for tol in [1e-6, 1e-8, 1e-10] {
///     let opts = SolverOptions::default().with_tolerance(tol)?;
///     let sol = solve_with(&problem, &opts, &Start::default(), &mut ws)?;
///     assert!(sol.diagnostics().scaled_error_estimate <= 1.0);
/// }
/// # Ok::<(), BvpError>(())
/// ```
#[derive(Default)]
pub struct Workspace {
    spares: Vec<Spare>,
    tables: HashMap<(usize, usize), Arc<Tables>>,
}

impl std::fmt::Debug for Workspace {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Workspace")
            .field("spares", &self.spares.len())
            .field("tables", &self.tables.keys().collect::<Vec<_>>())
            .finish()
    }
}

impl Workspace {
    /// An empty workspace.
    pub fn new() -> Self {
        Self::default()
    }

    /// The tables for `k` points and orders up to `mmax`, built on first use.
    pub(crate) fn tables(&mut self, k: usize, mmax: usize) -> Arc<Tables> {
        self.tables
            .entry((k, mmax))
            .or_insert_with(|| Arc::new(Tables::new(k, mmax)))
            .clone()
    }

    pub(crate) fn take_spare(&mut self) -> Spare {
        self.spares.pop().unwrap_or_default()
    }

    pub(crate) fn give_spare(&mut self, spare: Spare) {
        if self.spares.len() < 4 && spare.blocks() <= SPARE_LIMIT {
            self.spares.push(spare);
        }
    }
}

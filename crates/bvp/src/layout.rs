//! Sizes and index maps shared by assembly, solution and error estimation, and the basis tables
//! that depend only on `k` and the orders.

use std::sync::Arc;

use crate::basis::{taylor, Basis};
use crate::state_kernel::{self, Padded};

/// Orders, offsets and the tabulated basis for one `k`.
#[derive(Debug, Clone)]
pub(crate) struct Layout {
    pub orders: Vec<usize>,
    /// `offsets[i]`: where component `i` starts in the state.
    pub offsets: Vec<usize>,
    /// Number of components.
    pub n: usize,
    /// State size `sum m_i`.
    pub mstar: usize,
    /// Unknown parameters.
    pub np: usize,
    /// Basis tables for this `k` and the largest order, shared between solves through a
    /// [`Workspace`](crate::Workspace).
    pub t: Arc<Tables>,
}

/// The basis tabulated for one `k` up to one largest order; built once per `(k, max m)` and
/// kept by the [`Workspace`](crate::Workspace) (a few kilobytes each).
#[derive(Debug)]
pub(crate) struct Tables {
    pub basis: Basis,
    /// `jt[q][r * k + s] = J_q(t_r, s)` for `q = 0..=max m`.
    pub jt: Vec<Vec<f64>>,
    /// `jt_padded[r][q][s] = J_q(t_r, s)`, padded for [`state_kernel`].
    pub jt_padded: Vec<Padded>,
    /// `j1[q][s] = J_q(1, s)`.
    pub j1: Vec<Vec<f64>>,
    /// The same, padded for [`state_kernel`].
    pub j1_padded: Padded,
    /// `tt[r][p] = t_r^p / p!` for `p < max m`.
    pub tt: Vec<Vec<f64>>,
    /// Tables at the points error estimation and mesh transfer use.
    pub samples: Vec<PointTable>,
    /// `j_next[m * k + s] = J_(m+1)(1, s)`, `m <= max m`: integrals of the solution.
    pub j_next: Vec<f64>,
    /// Chebyshev series of the basis pieces, for dense evaluation (built on first use).
    cheb: std::sync::OnceLock<crate::dense::ChebTables>,
    mmax: usize,
}

impl Tables {
    /// The Chebyshev tables of dense evaluation.
    pub fn cheb(&self) -> &crate::dense::ChebTables {
        self.cheb
            .get_or_init(|| crate::dense::ChebTables::new(&self.basis, self.mmax))
    }

    pub(crate) fn new(k: usize, mmax: usize) -> Tables {
        let basis = Basis::gauss_for_order(k, mmax);
        let t = basis.points().to_vec();
        // J_q(t, s) for every q <= max m + 1 at once: one pass of the quadrature per (t, s).
        let all_q = |tp: f64, s: usize| -> Vec<f64> {
            let mut unit = vec![0.0; k];
            unit[s] = 1.0;
            let mut out = vec![0.0; mmax + 2];
            out[0] = basis.lagrange(tp, s);
            basis.integrals_of_interpolant(&unit, tp, mmax + 1, &mut out[1..]);
            out
        };
        let at_points: Vec<Vec<Vec<f64>>> = t
            .iter()
            .map(|&tr| (0..k).map(|s| all_q(tr, s)).collect())
            .collect();
        let at_one: Vec<Vec<f64>> = (0..k).map(|s| all_q(1.0, s)).collect();
        let jt = (0..=mmax)
            .map(|q| {
                let mut v = vec![0.0; k * k];
                for r in 0..k {
                    for s in 0..k {
                        v[r * k + s] = at_points[r][s][q];
                    }
                }
                v
            })
            .collect();
        let jt_padded = (0..k)
            .map(|r| state_kernel::padded(k, mmax, |q, s| at_points[r][s][q]))
            .collect();
        let j1 = (0..=mmax)
            .map(|q| (0..k).map(|s| at_one[s][q]).collect())
            .collect();
        let j1_padded = state_kernel::padded(k, mmax, |q, s| at_one[s][q]);
        let tt = t
            .iter()
            .map(|&tr| (0..mmax).map(|p| taylor(tr, p)).collect())
            .collect();
        let samples = SAMPLE_POINTS
            .iter()
            .map(|&ts| {
                let per_s: Vec<Vec<f64>> = (0..k).map(|s| all_q(ts, s)).collect();
                PointTable {
                    t: ts,
                    padded: state_kernel::padded(k, mmax, |q, s| per_s[s][q]),
                    taylor: (0..mmax).map(|p| taylor(ts, p)).collect(),
                    j: (0..=mmax)
                        .flat_map(|q| (0..k).map(move |s| (q, s)))
                        .map(|(q, s)| per_s[s][q])
                        .collect(),
                }
            })
            .collect();
        let j_next = (0..=mmax)
            .flat_map(|m| (0..k).map(move |s| (m, s)))
            .map(|(m, s)| at_one[s][m + 1])
            .collect();
        Tables {
            cheb: std::sync::OnceLock::new(),
            mmax,
            j_next,
            basis,
            jt,
            jt_padded,
            j1,
            j1_padded,
            tt,
            samples,
        }
    }
}

/// The basis tabulated at one point `t` of the unit interval.
#[derive(Debug, Clone)]
pub(crate) struct PointTable {
    pub t: f64,
    /// `taylor[p] = t^p / p!`, `p < max m`.
    taylor: Vec<f64>,
    /// `j[q * k + s] = J_q(t, s)`, `q <= max m`.
    j: Vec<f64>,
    /// The same, padded for [`state_kernel`].
    padded: Padded,
}

/// Sample points with tables.
pub(crate) const SAMPLE_POINTS: [f64; 15] = [
    0.0,
    0.5,
    1.0,
    1.0 / 8.0,
    3.0 / 8.0,
    5.0 / 8.0,
    7.0 / 8.0,
    1.0 / 16.0,
    3.0 / 16.0,
    5.0 / 16.0,
    7.0 / 16.0,
    9.0 / 16.0,
    11.0 / 16.0,
    13.0 / 16.0,
    15.0 / 16.0,
];

impl Layout {
    /// The layout of `orders` with `np` parameters on the tables `t` (of the problem's `k`
    /// and largest order).
    pub fn new(orders: &[usize], np: usize, t: Arc<Tables>) -> Self {
        let mut offsets = Vec::with_capacity(orders.len());
        let mut acc = 0;
        for &m in orders {
            offsets.push(acc);
            acc += m;
        }
        Self {
            orders: orders.to_vec(),
            offsets,
            n: orders.len(),
            mstar: acc,
            np,
            t,
        }
    }

    /// The table for sample point `t`, if `t` is one of [`SAMPLE_POINTS`].
    pub fn sample(&self, t: f64) -> Option<&PointTable> {
        self.t.samples.iter().find(|s| s.t == t)
    }

    /// Component `i`'s local values `w_{s,i}`, `s < k` (`k <= 7`), on the stack.
    pub(crate) fn local_values(&self, w: &[f64], i: usize) -> [f64; 8] {
        let mut wi = [0.0; 8];
        for (s, v) in wi.iter_mut().take(self.k()).enumerate() {
            *v = w[s * self.n + i];
        }
        wi
    }

    /// `sum_s w_{s,i} J_q(t, s)` for `q = 1..=qmax`, handed to `f` (a stack buffer for the
    /// orders met in practice, a heap one above 32).
    fn with_integrals<R>(
        &self,
        w: &[f64],
        i: usize,
        t: f64,
        qmax: usize,
        f: impl FnOnce(&[f64]) -> R,
    ) -> R {
        let wi = self.local_values(w, i);
        let k = self.k();
        let mut stack = [0.0; 32];
        let mut heap = Vec::new();
        let ints = if qmax <= stack.len() {
            &mut stack[..qmax]
        } else {
            heap.resize(qmax, 0.0);
            &mut heap[..]
        };
        self.t
            .basis
            .integrals_of_interpolant(&wi[..k], t, qmax, ints);
        f(ints)
    }

    pub fn k(&self) -> usize {
        self.t.basis.k()
    }

    /// Integral of `u_i` over a subinterval of length `h`, exactly: `h [sum_p z_p h^p / (p+1)! +
    /// h^m sum_s w_s J_(m+1)(1, s)]`.
    pub fn integral_over(&self, h: f64, z: &[f64], w: &[f64], i: usize) -> f64 {
        let m = self.orders[i];
        let off = self.offsets[i];
        let mut v = 0.0;
        let mut f = 1.0;
        for p in 0..m {
            f *= h / (p + 1) as f64;
            v += z[off + p] * f;
        }
        let j = &self.t.j_next;
        let acc: f64 = (0..self.k())
            .map(|s| w[s * self.n + i] * j[m * self.k() + s])
            .sum();
        v + h.powi(m as i32 + 1) * acc
    }

    /// Integral of `u_i` from the left end of a subinterval of length `h` to `t` in `[0, 1]`
    /// of it: `h [sum_p z_p h^p t^(p+1) / (p+1)! + h^m sum_s w_s J_(m+1)(t, s)]`.
    #[cfg(test)]
    pub fn partial_integral(&self, t: f64, h: f64, z: &[f64], w: &[f64], i: usize) -> f64 {
        let m = self.orders[i];
        let off = self.offsets[i];
        let mut v = 0.0;
        let mut f = 1.0;
        for p in 0..m {
            f *= h * t / (p + 1) as f64;
            v += z[off + p] * f;
        }
        v + h.powi(m as i32 + 1) * self.with_integrals(w, i, t, m + 1, |ints| ints[m])
    }

    /// [`state_at`](Self::state_at) from a table.
    pub fn state_with(&self, tab: &PointTable, h: f64, z: &[f64], w: &[f64], out: &mut [f64]) {
        let k = self.k();
        let mmax = self.orders.iter().copied().max().unwrap_or(0);
        // `hp[p] = h^p`, and `ht[p] = h^p t^p / p!` (`p <= max m`; orders above 8 take the
        // general path).
        if mmax > 8 || k > 8 {
            return self.state_at(tab.t, h, z, w, out);
        }
        let mut hp = [1.0f64; 9];
        let mut ht = [0.0f64; 9];
        // The running power stays in a register (read back from `hp`, the chain of stores and
        // loads was a third of this function's time under `perf annotate`).
        let mut power = 1.0;
        for v in &mut hp[1..=mmax] {
            power *= h;
            *v = power;
        }
        for (p, (t, &taylor)) in ht.iter_mut().zip(&tab.taylor).enumerate() {
            *t = hp[p] * taylor;
        }
        for (i, &m) in self.orders.iter().enumerate() {
            let off = self.offsets[i];
            let wi = self.local_values(w, i);
            let zi = &z[off..off + m];
            let term = |zv: f64, p: usize| zv * ht[p];
            let out = &mut out[off..off + m];
            if !state_kernel::component_state(m, zi, &wi, &tab.padded, &hp, term, out) {
                for j in 0..m {
                    let q = m - j;
                    let v: f64 = zi[j..].iter().zip(&ht[..q]).map(|(a, b)| a * b).sum();
                    let jq = &tab.j[q * k..(q + 1) * k];
                    let acc: f64 = wi[..k].iter().zip(jq).map(|(a, b)| a * b).sum();
                    out[j] = v + hp[q] * acc;
                }
            }
        }
    }

    /// Local unknowns per subinterval, `k n`.
    pub fn local(&self) -> usize {
        self.k() * self.n
    }

    /// The state at `t` in a subinterval of length `h` from its left state `z` and local
    /// unknowns `w` (`w[s * n + i]`), for every component and derivative `j < m_i`.
    pub fn state_at(&self, t: f64, h: f64, z: &[f64], w: &[f64], out: &mut [f64]) {
        for (i, &m) in self.orders.iter().enumerate() {
            let off = self.offsets[i];
            self.with_integrals(w, i, t, m, |ints| {
                for j in 0..m {
                    let mut v = 0.0;
                    let mut hp = 1.0;
                    for p in 0..(m - j) {
                        v += z[off + j + p] * hp;
                        hp *= h * t / (p + 1) as f64;
                    }
                    let q = m - j;
                    out[off + j] = v + h.powi(q as i32) * ints[q - 1];
                }
            });
        }
    }

    /// `u_i^(d)` at `t` for any `d <= m_i + k - 1` (above `m_i`: derivatives of the collocation
    /// polynomial's highest part).
    pub fn derivative_at(&self, t: f64, h: f64, z: &[f64], w: &[f64], i: usize, d: usize) -> f64 {
        let m = self.orders[i];
        let k = self.k();
        if d < m {
            let off = self.offsets[i];
            let mut v = 0.0;
            let mut hp = 1.0;
            for p in 0..(m - d) {
                v += z[off + d + p] * hp;
                hp *= h * t / (p + 1) as f64;
            }
            let q = m - d;
            v + h.powi(q as i32) * self.with_integrals(w, i, t, q, |ints| ints[q - 1])
        } else if d == m {
            self.t.basis.interpolate(&self.local_values(w, i)[..k], t)
        } else {
            let e = d - m;
            let acc: f64 = (0..k)
                .map(|s| w[s * self.n + i] * self.t.basis.lagrange_derivative(e, t, s))
                .sum();
            acc / h.powi(e as i32)
        }
    }
}

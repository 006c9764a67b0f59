//! The continuous solution: evaluate anywhere, with derivatives, plus its diagnostics.

use crate::diagnostics::Diagnostics;
use crate::discrete::Discrete;
use crate::error::BvpError;
use crate::layout::Layout;
use crate::mesh::Mesh;

mod bulk;

/// A converged collocation solution on its final mesh.
///
/// Between mesh points each component is the collocation polynomial of degree `k + m_i - 1`;
/// the state `(u_i, ..., u_i^(m_i - 1))` is continuous within a region. At an interface use
/// [`value_in_region`](Self::value_in_region) to pick a side.
#[derive(Clone)]
pub struct Solution {
    lay: Layout,
    mesh: Mesh,
    /// `(x, h, state index)` per subinterval, region by region.
    intervals: Vec<(usize, f64, f64, usize)>,
    z: Vec<f64>,
    w: Vec<f64>,
    p: Vec<f64>,
    diagnostics: Diagnostics,
    /// The coarser mesh of the error estimate, where a warm start from this solution begins.
    compared: Option<Mesh>,
    /// `cumulative[q * n + i]`: integral of `u_i` from the start of subinterval `q`'s region to
    /// the left end of `q` (exact), so that an integral costs one subinterval's work.
    cumulative: Vec<f64>,
    /// Chebyshev series per subinterval ([`crate::dense`]), built on the first evaluation that
    /// is not at a mesh point (values and integrals at mesh points come from the states).
    series: std::sync::OnceLock<Vec<f64>>,
}

impl std::fmt::Debug for Solution {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Solution")
            .field("orders", &self.lay.orders)
            .field("k", &self.lay.k())
            .field("intervals", &self.mesh.intervals())
            .field("parameters", &self.p)
            .field("diagnostics", &self.diagnostics)
            .finish_non_exhaustive()
    }
}

/// Two solutions are equal when they are the same piecewise polynomial: same orders, mesh,
/// unknowns and parameters (diagnostics are not compared).
impl PartialEq for Solution {
    fn eq(&self, other: &Self) -> bool {
        self.lay.orders == other.lay.orders
            && self.lay.k() == other.lay.k()
            && self.mesh == other.mesh
            && self.z == other.z
            && self.w == other.w
            && self.p == other.p
    }
}

impl Solution {
    pub(crate) fn from_discrete(
        d: &Discrete<'_>,
        diagnostics: Diagnostics,
        compared: Option<Mesh>,
    ) -> Self {
        let lay = d.lay;
        let (n, mstar, kn) = (lay.n, lay.mstar, lay.local());
        let mut cumulative = vec![0.0; d.intervals.len() * n];
        for i in 0..n {
            let mut acc = 0.0;
            let mut region = usize::MAX;
            for (q, iv) in d.intervals.iter().enumerate() {
                if iv.region != region {
                    region = iv.region;
                    acc = 0.0;
                }
                cumulative[q * n + i] = acc;
                acc += lay.integral_over(
                    iv.h,
                    &d.z[iv.state..iv.state + mstar],
                    &d.w[q * kn..(q + 1) * kn],
                    i,
                );
            }
        }
        Self {
            series: std::sync::OnceLock::new(),
            cumulative,
            lay: d.lay.clone(),
            mesh: d.mesh.clone(),
            intervals: d
                .intervals
                .iter()
                .map(|iv| (iv.region, iv.x, iv.h, iv.state))
                .collect(),
            z: d.z.clone(),
            w: d.w.clone(),
            p: d.p.clone(),
            diagnostics,
            compared,
        }
    }

    /// Every subinterval's Chebyshev series, built once.
    fn series(&self) -> &[f64] {
        self.series.get_or_init(|| {
            let mstar = self.lay.mstar;
            let kn = self.lay.local();
            let mut out = Vec::with_capacity(self.intervals.len() * self.series_stride());
            for (q, &(_, _, h, state)) in self.intervals.iter().enumerate() {
                crate::dense::interval_series(
                    &self.lay,
                    h,
                    &self.z[state..state + mstar],
                    &self.w[q * kn..(q + 1) * kn],
                    &mut out,
                );
            }
            out
        })
    }

    fn series_stride(&self) -> usize {
        let len = self.lay.t.cheb().len;
        self.lay.orders.iter().map(|m| (m + 2) * len).sum()
    }

    /// Series `slot` (0: integral from the left end, `1 + j`: derivative `j`) of `component`
    /// on subinterval `q`.
    fn piece(&self, q: usize, component: usize, slot: usize) -> &[f64] {
        let len = self.lay.t.cheb().len;
        let before: usize = self.lay.orders[..component]
            .iter()
            .map(|m| (m + 2) * len)
            .sum();
        let base = q * self.series_stride() + before + slot * len;
        &self.series()[base..base + len]
    }

    /// The mesh a warm start from this solution begins on: the coarser mesh of its error
    /// estimate (so that a chain of warm starts keeps its mesh instead of doubling it), or the
    /// solution's own mesh.
    pub(crate) fn start_mesh(&self) -> &Mesh {
        self.compared.as_ref().unwrap_or(&self.mesh)
    }

    /// The unknown parameters (empty if none).
    pub fn parameters(&self) -> &[f64] {
        &self.p
    }

    /// The final mesh.
    pub fn mesh(&self) -> &Mesh {
        &self.mesh
    }

    /// Orders of the components.
    pub fn orders(&self) -> &[usize] {
        &self.lay.orders
    }

    /// How the solve went.
    pub fn diagnostics(&self) -> &Diagnostics {
        &self.diagnostics
    }

    /// The region holding `x`: the one to the right at an interface, the last one at `b`.
    pub fn region_of(&self, x: f64) -> Result<usize, BvpError> {
        let nr = self.mesh.region_count();
        let a = self.mesh.points(0)[0];
        let last = self.mesh.points(nr - 1);
        let b = last[last.len() - 1];
        if !(x >= a && x <= b) {
            return Err(BvpError::OutsideDomain { x, a, b });
        }
        Ok((0..nr)
            .rev()
            .find(|&r| x >= self.mesh.points(r)[0])
            .unwrap_or(0))
    }

    fn locate(&self, region: usize, x: f64) -> Result<(usize, f64), BvpError> {
        if region >= self.mesh.region_count() {
            return Err(BvpError::DimensionMismatch {
                what: "region index (below the region count)",
                expected: self.mesh.region_count(),
                got: region,
            });
        }
        let pts = self.mesh.points(region);
        let (a, b) = (pts[0], pts[pts.len() - 1]);
        if !(x >= a && x <= b) {
            return Err(BvpError::OutsideDomain { x, a, b });
        }
        let first: usize = (0..region).map(|r| self.mesh.intervals_in(r)).sum();
        let l = match pts.binary_search_by(|p| p.total_cmp(&x)) {
            Ok(i) => i.min(pts.len() - 2),
            Err(i) => i - 1,
        };
        let q = first + l;
        let (_, x0, h, _) = self.intervals[q];
        Ok((q, (x - x0) / h))
    }

    /// `u_component^(derivative)(x)` taking `x` in `region` (one-sided at the region's ends).
    /// Derivatives up to `m_i` are available.
    pub fn value_in_region(
        &self,
        region: usize,
        x: f64,
        component: usize,
        derivative: usize,
    ) -> Result<f64, BvpError> {
        let Some(&m) = self.lay.orders.get(component) else {
            return Err(BvpError::DimensionMismatch {
                what: "component index",
                expected: self.lay.n,
                got: component,
            });
        };
        if derivative > m {
            return Err(BvpError::DimensionMismatch {
                what: "derivative (at most the component's order)",
                expected: m,
                got: derivative,
            });
        }
        let (q, t) = self.locate(region, x)?;
        if derivative < m && (t == 0.0 || t == 1.0) {
            // At a mesh point the state holds the value (to the continuity residual at a
            // subinterval's right end): the series need not be built for it.
            let (_, _, _, state) = self.intervals[q];
            let end = if t == 0.0 { 0 } else { self.lay.mstar };
            return Ok(self.z[state + end + self.lay.offsets[component] + derivative]);
        }
        Ok(crate::dense::clenshaw(
            self.piece(q, component, 1 + derivative),
            t,
        ))
    }

    /// `u_component^(derivative)(x)`; at an interface, the right-hand limit.
    ///
    /// ```
    /// # use bvp::*;
    /// // u'' = -u on [0, pi/2], u(0) = 0, u(pi/2) = 1: u = sin x.
    /// let sys = FnSystem::new(vec![2], |_x, z: &[f64], _p: &[f64], f: &mut [f64]| f[0] = -z[0]).linear();
    /// let bc = LinearConditions::new()
    ///     .row(vec![Term::new(Endpoint::start(0), 0, 0, 1.0)], 0.0)
    ///     .row(vec![Term::new(Endpoint::end(0), 0, 0, 1.0)], 1.0);
    /// let prob = Problem::new(sys, bc, Domain::interval(0.0, std::f64::consts::FRAC_PI_2)?)?;
    /// let sol = solve(&prob, &SolverOptions::default())?;
    /// assert!((sol.value(0.5, 0, 0)? - 0.5f64.sin()).abs() < 1e-8);
    /// assert!((sol.value(0.5, 0, 2)? + 0.5f64.sin()).abs() < 1e-6);
    /// # Ok::<(), bvp::BvpError>(())
    /// ```
    pub fn value(&self, x: f64, component: usize, derivative: usize) -> Result<f64, BvpError> {
        let r = self.region_of(x)?;
        self.value_in_region(r, x, component, derivative)
    }

    /// [`value`](Self::value) at many points.
    pub fn values(
        &self,
        xs: &[f64],
        component: usize,
        derivative: usize,
    ) -> Result<Vec<f64>, BvpError> {
        xs.iter()
            .map(|&x| self.value(x, component, derivative))
            .collect()
    }

    /// The whole state `(u_0, ..., u_0^(m_0-1), u_1, ...)` at `x` in `region` into `out`.
    pub fn state_in_region(&self, region: usize, x: f64, out: &mut [f64]) -> Result<(), BvpError> {
        if out.len() != self.lay.mstar {
            return Err(BvpError::DimensionMismatch {
                what: "state buffer",
                expected: self.lay.mstar,
                got: out.len(),
            });
        }
        let (q, t) = self.locate(region, x)?;
        let (_, _, h, state) = self.intervals[q];
        let kn = self.lay.local();
        self.lay.state_at(
            t,
            h,
            &self.z[state..state + self.lay.mstar],
            &self.w[q * kn..(q + 1) * kn],
            out,
        );
        Ok(())
    }

    /// Integral of `u_component` over region `region`, exact for the piecewise polynomial (one
    /// closed-form sum per subinterval).
    pub fn integral_in_region(&self, region: usize, component: usize) -> Result<f64, BvpError> {
        if component >= self.lay.n {
            return Err(BvpError::DimensionMismatch {
                what: "component index",
                expected: self.lay.n,
                got: component,
            });
        }
        if region >= self.mesh.region_count() {
            return Err(BvpError::DimensionMismatch {
                what: "region index",
                expected: self.mesh.region_count(),
                got: region,
            });
        }
        let kn = self.lay.local();
        let mstar = self.lay.mstar;
        let acc = self
            .intervals
            .iter()
            .enumerate()
            .filter(|(_, iv)| iv.0 == region)
            .map(|(q, &(_, _, h, state))| {
                self.lay.integral_over(
                    h,
                    &self.z[state..state + mstar],
                    &self.w[q * kn..(q + 1) * kn],
                    component,
                )
            })
            .sum();
        Ok(acc)
    }

    /// Integral of `u_component` over `[a, b]` inside region `region` (`b < a` gives the negative),
    /// exact for the piecewise polynomial.
    ///
    /// ```
    /// # use bvp::*;
    /// let sys = FnSystem::new(vec![1], |_x, _z: &[f64], _p: &[f64], f: &mut [f64]| f[0] = 1.0).linear();
    /// let bc = LinearConditions::new().row(vec![Term::new(Endpoint::start(0), 0, 0, 1.0)], 0.0);
    /// let sol = solve(&Problem::new(sys, bc, Domain::interval(0.0, 2.0)?)?, &SolverOptions::default())?;
    /// // u = x: the integral from 0.5 to 1.5 is 1.
    /// assert!((sol.integral_between(0, 0, 0.5, 1.5)? - 1.0).abs() < 1e-13);
    /// # Ok::<(), BvpError>(())
    /// ```
    pub fn integral_between(
        &self,
        region: usize,
        component: usize,
        a: f64,
        b: f64,
    ) -> Result<f64, BvpError> {
        Ok(self.antiderivative(region, component, b)?
            - self.antiderivative(region, component, a)?)
    }

    /// `int_{region start}^x u_component`.
    fn antiderivative(&self, region: usize, component: usize, x: f64) -> Result<f64, BvpError> {
        if component >= self.lay.n {
            return Err(BvpError::DimensionMismatch {
                what: "component index",
                expected: self.lay.n,
                got: component,
            });
        }
        let (q, t) = self.locate(region, x)?;
        let before = self.cumulative[q * self.lay.n + component];
        // At a mesh point the subinterval's part is nothing or its whole quadrature: the
        // series need not be built for it.
        if t == 0.0 {
            return Ok(before);
        }
        if t == 1.0 {
            let (_, _, h, state) = self.intervals[q];
            let (mstar, kn) = (self.lay.mstar, self.lay.local());
            return Ok(before
                + self.lay.integral_over(
                    h,
                    &self.z[state..state + mstar],
                    &self.w[q * kn..(q + 1) * kn],
                    component,
                ));
        }
        Ok(before + crate::dense::clenshaw(self.piece(q, component, 0), t))
    }

    /// Internal: the pieces needed to warm-start another solve.
    pub(crate) fn warm(
        &self,
        region: usize,
        x: f64,
        state: &mut [f64],
        top: &mut [f64],
    ) -> Result<(), BvpError> {
        self.state_in_region(region, x, state)?;
        for (i, &m) in self.lay.orders.iter().enumerate() {
            top[i] = self.value_in_region(region, x, i, m)?;
        }
        Ok(())
    }
}

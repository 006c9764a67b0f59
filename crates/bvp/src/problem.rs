//! Stating a problem: the mixed-order system, its domain with interfaces, and its conditions.

use crate::conditions::Conditions;
use crate::error::BvpError;

/// A system of mixed order `u_i^(m_i) = f_i(x, z(u), p)`, `i = 0..n`.
///
/// The state `z` stacks each component's value and derivatives below its order:
/// `z = [u_0, u_0', ..., u_0^(m_0 - 1), u_1, ...]`, `m* = sum m_i` entries.
///
/// Only [`orders`](OdeSystem::orders) and [`rhs`](OdeSystem::rhs) are required. Without
/// [`jacobian`](OdeSystem::jacobian) the solver differentiates `rhs` by finite differences.
pub trait OdeSystem {
    /// Orders `m_i >= 1` of the components.
    fn orders(&self) -> &[usize];

    /// Number of unknown parameters `p` (eigenvalues, periods, ...). Each needs one extra condition.
    fn parameter_count(&self) -> usize {
        0
    }

    /// Declares `f` affine in `z` and `p`: the solver then takes a single Newton step.
    fn is_linear(&self) -> bool {
        false
    }

    /// Declares, for a linear system, that `df/dz` and `df/dp` do not depend on `x` within a
    /// region (constant coefficients; the inhomogeneous part `f(x, 0, 0)` may still vary). The
    /// solver then condenses the collocation equations once per region and subinterval width
    /// and reuses the blocks on every subinterval of that width (a uniform mesh condenses
    /// once). Ignored unless [`is_linear`](OdeSystem::is_linear). Declaring it for coefficients
    /// that vary with `x` gives wrong answers.
    fn has_constant_coefficients(&self) -> bool {
        false
    }

    /// Writes `f_i(x, z, p)` into `f` (length `n`). `region` says which side of an interface `x`
    /// belongs to.
    fn rhs(&self, x: f64, region: usize, z: &[f64], p: &[f64], f: &mut [f64]);

    /// Writes `df/dz` (row-major `n x m*`) and `df/dp` (row-major `n x np`), both zeroed on entry,
    /// and returns `true`; or returns `false` (the default) to ask for finite differences.
    fn jacobian(
        &self,
        _x: f64,
        _region: usize,
        _z: &[f64],
        _p: &[f64],
        _dfdz: &mut [f64],
        _dfdp: &mut [f64],
    ) -> bool {
        false
    }
}

/// The Jacobian slot of an [`FnSystem`] built without an analytic Jacobian (finite differences).
pub type NoJacobian = fn(f64, usize, &[f64], &[f64], &mut [f64], &mut [f64]);

/// A system given by closures, for quick use.
///
/// Built with [`new`](FnSystem::<()>::new) (`f(x, z, p, out)`) or, when coefficients differ
/// between regions, [`with_regions`](FnSystem::<()>::with_regions) (`f(x, region, z, p, out)`),
/// then refined with [`linear`](Self::linear), [`with_parameters`](Self::with_parameters) and
/// [`with_jacobian`](Self::with_jacobian) (an analytic `df/dz`, `df/dp`; without one the solver
/// uses finite differences).
///
/// ```
/// use bvp::{FnSystem, OdeSystem};
/// // u'' = -u, one component of order 2.
/// let sys = FnSystem::new(vec![2], |_x, z: &[f64], _p: &[f64], f: &mut [f64]| f[0] = -z[0]).linear();
/// let mut f = [0.0];
/// sys.rhs(0.0, 0, &[2.0, 0.0], &[], &mut f);
/// assert_eq!(f[0], -2.0);
/// ```
///
/// A coefficient that jumps at an interface, with its analytic Jacobian:
///
/// ```
/// use bvp::{FnSystem, OdeSystem};
/// // u'' = c_r u with c_0 = 1 left of the interface and c_1 = 4 right of it.
/// let c = [1.0, 4.0];
/// let sys = FnSystem::with_regions(vec![2], move |_x, r, z: &[f64], _p: &[f64], f: &mut [f64]| {
///     f[0] = c[r] * z[0]
/// })
/// .with_jacobian(move |_x, r, _z: &[f64], _p: &[f64], dfdz: &mut [f64], _dfdp: &mut [f64]| {
///     dfdz[0] = c[r]
/// })
/// .linear();
/// let (mut f, mut dfdz) = ([0.0], [0.0; 2]);
/// sys.rhs(0.5, 1, &[2.0, 0.0], &[], &mut f);
/// assert_eq!(f[0], 8.0);
/// assert!(sys.jacobian(0.5, 1, &[2.0, 0.0], &[], &mut dfdz, &mut []));
/// assert_eq!(dfdz, [4.0, 0.0]);
/// ```
pub struct FnSystem<F, J = NoJacobian> {
    orders: Vec<usize>,
    rhs: F,
    jacobian: Option<J>,
    parameters: usize,
    linear: bool,
    constant: bool,
}

impl FnSystem<()> {
    /// A nonlinear system without parameters, `f(x, z, p, out)` the same in every region; see
    /// [`linear`](FnSystem::linear), [`with_parameters`](FnSystem::with_parameters) and
    /// [`with_jacobian`](FnSystem::with_jacobian).
    #[allow(clippy::new_ret_no_self, clippy::type_complexity)]
    pub fn new<G>(
        orders: Vec<usize>,
        rhs: G,
    ) -> FnSystem<impl Fn(f64, usize, &[f64], &[f64], &mut [f64])>
    where
        G: Fn(f64, &[f64], &[f64], &mut [f64]),
    {
        FnSystem::with_regions(
            orders,
            move |x: f64, _region: usize, z: &[f64], p: &[f64], f: &mut [f64]| rhs(x, z, p, f),
        )
    }

    /// A nonlinear system without parameters whose `f(x, region, z, p, out)` is told the region
    /// of `x` (region `r` spans breakpoints `r` and `r + 1` of the [`Domain`]; at an interface the
    /// solver evaluates each side in its own region), so that coefficients may jump there.
    pub fn with_regions<G>(orders: Vec<usize>, rhs: G) -> FnSystem<G>
    where
        G: Fn(f64, usize, &[f64], &[f64], &mut [f64]),
    {
        FnSystem {
            orders,
            rhs,
            jacobian: None,
            parameters: 0,
            linear: false,
            constant: false,
        }
    }
}

impl<F, J> FnSystem<F, J> {
    /// Declare the system affine (one Newton step).
    pub fn linear(mut self) -> Self {
        self.linear = true;
        self
    }

    /// Declare the system affine with coefficients that do not depend on `x` within a region
    /// (implies [`linear`](FnSystem::linear)); see [`OdeSystem::has_constant_coefficients`].
    ///
    /// ```
    /// use bvp::*;
    /// // u'' = -u + x: constant coefficients, a forcing that varies.
    /// let sys = FnSystem::new(vec![2], |x, z: &[f64], _p: &[f64], f: &mut [f64]| f[0] = -z[0] + x)
    ///     .constant_coefficients();
    /// let bc = LinearConditions::new()
    ///     .dirichlet(Endpoint::start(0), 0, 0.0)
    ///     .dirichlet(Endpoint::end(0), 0, 1.0);
    /// let sol = solve(&Problem::new(sys, bc, Domain::interval(0.0, 1.0)?)?, &SolverOptions::default())?;
    /// // u = x + (1 - 1) sin x / sin 1 = x.
    /// assert!((sol.value(0.3, 0, 0)? - 0.3).abs() < 1e-9);
    /// # Ok::<(), BvpError>(())
    /// ```
    pub fn constant_coefficients(mut self) -> Self {
        self.linear = true;
        self.constant = true;
        self
    }

    /// Declare `count` unknown parameters.
    pub fn with_parameters(mut self, count: usize) -> Self {
        self.parameters = count;
        self
    }

    /// Give the analytic Jacobian `jacobian(x, region, z, p, dfdz, dfdp)`: it writes `df/dz`
    /// (row-major `n x m*`) and `df/dp` (row-major `n x np`), both zeroed on entry, as
    /// [`OdeSystem::jacobian`] describes. Only the nonzero entries need writing.
    pub fn with_jacobian<K>(self, jacobian: K) -> FnSystem<F, K>
    where
        K: Fn(f64, usize, &[f64], &[f64], &mut [f64], &mut [f64]),
    {
        FnSystem {
            orders: self.orders,
            rhs: self.rhs,
            jacobian: Some(jacobian),
            parameters: self.parameters,
            linear: self.linear,
            constant: self.constant,
        }
    }
}

impl<F, J> OdeSystem for FnSystem<F, J>
where
    F: Fn(f64, usize, &[f64], &[f64], &mut [f64]),
    J: Fn(f64, usize, &[f64], &[f64], &mut [f64], &mut [f64]),
{
    fn orders(&self) -> &[usize] {
        &self.orders
    }
    fn parameter_count(&self) -> usize {
        self.parameters
    }
    fn is_linear(&self) -> bool {
        self.linear
    }
    fn has_constant_coefficients(&self) -> bool {
        self.constant
    }
    fn rhs(&self, x: f64, region: usize, z: &[f64], p: &[f64], f: &mut [f64]) {
        (self.rhs)(x, region, z, p, f)
    }
    fn jacobian(
        &self,
        x: f64,
        region: usize,
        z: &[f64],
        p: &[f64],
        dfdz: &mut [f64],
        dfdp: &mut [f64],
    ) -> bool {
        match &self.jacobian {
            Some(jac) => {
                jac(x, region, z, p, dfdz, dfdp);
                true
            }
            None => false,
        }
    }
}

/// The interval `[a, b]` split at interface points into regions `[c_r, c_{r+1}]`.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Domain {
    breakpoints: Vec<f64>,
}

impl Domain {
    /// `breakpoints = [a, c_1, ..., b]`, finite and strictly increasing, at least two.
    pub fn new(breakpoints: Vec<f64>) -> Result<Self, BvpError> {
        if breakpoints.len() < 2 {
            return Err(BvpError::DimensionMismatch {
                what: "domain breakpoints (at least 2)",
                expected: 2,
                got: breakpoints.len(),
            });
        }
        for (i, &x) in breakpoints.iter().enumerate() {
            if !x.is_finite() {
                return Err(BvpError::InvalidInput {
                    name: "breakpoint",
                    value: x,
                    constraint: "finite",
                });
            }
            if i > 0 && x <= breakpoints[i - 1] {
                return Err(BvpError::InvalidInput {
                    name: "breakpoint",
                    value: x,
                    constraint: "strictly greater than the previous breakpoint",
                });
            }
        }
        Ok(Self { breakpoints })
    }

    /// A single region `[a, b]`.
    pub fn interval(a: f64, b: f64) -> Result<Self, BvpError> {
        Self::new(vec![a, b])
    }

    /// Number of regions.
    pub fn regions(&self) -> usize {
        self.breakpoints.len() - 1
    }

    /// `[a, c_1, ..., b]`.
    pub fn breakpoints(&self) -> &[f64] {
        &self.breakpoints
    }

    /// Ends of region `r`.
    pub fn region_bounds(&self, r: usize) -> (f64, f64) {
        (self.breakpoints[r], self.breakpoints[r + 1])
    }
}

/// A boundary-value problem: system, conditions and domain, checked for consistent sizes.
pub struct Problem<S, C> {
    pub(crate) system: S,
    pub(crate) conditions: C,
    pub(crate) domain: Domain,
}

impl<S: OdeSystem, C: Conditions> Problem<S, C> {
    /// Checks that the orders are at least 1 and that there are `regions * m* + np` conditions.
    pub fn new(system: S, conditions: C, domain: Domain) -> Result<Self, BvpError> {
        let orders = system.orders();
        if orders.is_empty() {
            return Err(BvpError::DimensionMismatch {
                what: "number of components",
                expected: 1,
                got: 0,
            });
        }
        if let Some(&m) = orders.iter().find(|&&m| m == 0) {
            return Err(BvpError::InvalidInput {
                name: "order",
                value: m as f64,
                constraint: "m_i >= 1",
            });
        }
        let mstar: usize = orders.iter().sum();
        let expected = domain.regions() * mstar + system.parameter_count();
        if conditions.count() != expected {
            return Err(BvpError::DimensionMismatch {
                what: "conditions (regions * sum of orders + parameters)",
                expected,
                got: conditions.count(),
            });
        }
        conditions.check(orders, domain.regions(), system.parameter_count())?;
        Ok(Self {
            system,
            conditions,
            domain,
        })
    }

    /// The system.
    pub fn system(&self) -> &S {
        &self.system
    }

    /// The conditions.
    pub fn conditions(&self) -> &C {
        &self.conditions
    }

    /// The domain.
    pub fn domain(&self) -> &Domain {
        &self.domain
    }
}

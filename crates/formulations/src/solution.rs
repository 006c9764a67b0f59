//! The answer of a route: `z` and `psi` anywhere around the ring, the closure gap, a report.

use crate::error::FormulationError;
use crate::modes::Modes;
use crate::{nearest_resonance, Geometry, Route};
use bvp::{Diagnostics, Solution};
use serde::Serialize;
use shell::units::M_PER_IN;
use shell::Coefficients;
use shell::Model;
use std::f64::consts::PI;

/// A solved route: the collocation solution with the quantities derived from it.
///
/// Angles are reduced to `[-pi, pi]`; the half ring is extended by symmetry (`z` even, `psi`
/// odd). At the load `theta1 = 0` values are right limits (`z'''` and `z^V` jump there).
#[derive(Debug, Clone)]
pub struct RingSolution {
    coefficients: Coefficients,
    route: Route,
    geometry: Geometry,
    /// The stretch `L` of the angle: the solver's variable is `x = L theta1`.
    scale: f64,
    solution: Solution,
    modes: Option<Modes>,
    integral_of_z: f64,
    z3_at_pi: f64,
    closure_gap: f64,
}

impl RingSolution {
    pub(crate) fn new(
        coefficients: Coefficients,
        route: Route,
        geometry: Geometry,
        scale: f64,
        solution: Solution,
        modes: Option<Modes>,
    ) -> Result<Self, FormulationError> {
        let name = route.name();
        let e = |source| FormulationError::Solver {
            route: name,
            source,
        };
        // d/dtheta = L d/dx, dtheta = dx / L.
        let (l, l3) = (scale, scale.powi(3));
        let (integral_of_z, z3_at_pi) = match geometry {
            Geometry::TwoRegion => (
                (solution.integral_in_region(0, 0).map_err(e)?
                    + solution.integral_in_region(1, 0).map_err(e)?)
                    / l,
                // z'''(pi-) for an even solution; the half difference with z'''(-pi+) is the
                // same there and is what the integral of z'''' around the ring needs in general.
                0.5 * l3
                    * (solution.value_in_region(1, PI * l, 0, 3).map_err(e)?
                        - solution.value_in_region(0, -PI * l, 0, 3).map_err(e)?),
            ),
            _ => (
                2.0 * solution.integral_in_region(0, 0).map_err(e)? / l,
                l3 * solution.value_in_region(0, PI * l, 0, 3).map_err(e)?,
            ),
        };
        let closure_gap = coefficients.closure_gap(integral_of_z, z3_at_pi);
        let out = Self {
            coefficients,
            route,
            geometry,
            scale,
            solution,
            modes,
            // Exact for the piecewise polynomials of degree k + m - 1 <= 12.
            integral_of_z,
            z3_at_pi,
            closure_gap,
        };
        for (quantity, value) in [
            ("the integral of z", out.integral_of_z),
            ("the closure gap", out.closure_gap),
            ("z(0)", out.z(0.0)),
        ] {
            if !value.is_finite() {
                return Err(FormulationError::NonFinite {
                    route: name,
                    quantity,
                    value,
                });
            }
        }
        Ok(out)
    }

    /// The route solved.
    pub fn route(&self) -> Route {
        self.route
    }

    /// The domain it was solved on.
    pub fn geometry(&self) -> Geometry {
        self.geometry
    }

    /// The coefficients of the problem.
    pub fn coefficients(&self) -> &Coefficients {
        &self.coefficients
    }

    /// The collocation solution itself (components `z`, and `psi` for [`Route::Coupled`]), in
    /// the solver's variable `x = L theta1` ([`scale`](Self::scale)).
    pub fn solution(&self) -> &Solution {
        &self.solution
    }

    /// The stretch `L` of the solver's variable `x = L theta1` (1 for [`Route::Coupled`],
    /// [`crate::eq6_scale`] for the Eq. 6 routes).
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// The solver's diagnostics (mesh, error estimate, iterations, condition estimate, time).
    pub fn diagnostics(&self) -> &Diagnostics {
        self.solution.diagnostics()
    }

    /// For [`Route::DodgeClosure`], the eigensolver's roots and modal rows.
    pub fn modes(&self) -> Option<&Modes> {
        self.modes.as_ref()
    }

    /// `z(theta1)`.
    pub fn z(&self, theta: f64) -> f64 {
        self.z_derivative(theta, 0)
    }

    /// `z^(j)(theta1)`, `j <= 6` for Eq. 6 and `j <= 4` for Eq. 5 (clamped); right limit at the
    /// load.
    pub fn z_derivative(&self, theta: f64, j: usize) -> f64 {
        let max = if self.route == Route::Coupled { 4 } else { 6 };
        self.eval(theta, 0, j.min(max), true)
    }

    /// `z^(j)` one-sided at the load: `right` is `0+`, otherwise `0-`.
    pub fn z_derivative_on(&self, theta: f64, j: usize, right: bool) -> f64 {
        let max = if self.route == Route::Coupled { 4 } else { 6 };
        self.eval(theta, 0, j.min(max), right)
    }

    /// The tangential displacement `psi(theta1)`. For [`Route::Coupled`] the solution's second
    /// component; for the Eq. 6 routes recovered from the first of Eqs. 5,
    /// `A3 psi' = A4 - z'''' - A1 z'' - A2 z`, integrated from `psi(0) = 0`:
    ///
    /// ```text
    /// A3 psi(theta) = -(z'''(theta) - z'''(0+-)) - A1 (z'(theta) - z'(0)) - A2 int_0^theta (z - z_p)
    /// ```
    ///
    /// For the Dodge closure `psi` does not close: `psi(pi-) - psi(-pi+)` is the closure gap.
    pub fn psi(&self, theta: f64) -> f64 {
        self.psi_one_sided(reduce(theta), true)
    }

    fn psi_one_sided(&self, t: f64, _right: bool) -> f64 {
        if self.route == Route::Coupled {
            return self.eval(t, 1, 0, true);
        }
        let t = t.clamp(-PI, PI);
        if self.geometry == Geometry::HalfRing && t < 0.0 {
            return -self.psi_one_sided(-t, true);
        }
        let c = &self.coefficients;
        let right = t >= 0.0;
        let z3 = self.eval(t, 0, 3, right) - self.eval(0.0, 0, 3, right);
        let z1 = self.eval(t, 0, 1, right) - self.eval(0.0, 0, 1, right);
        // A4 theta - A2 int z = -A2 int (z - z_p), since A4 = A2 z_p: integrating z - z_p
        // avoids the cancellation between the two at high speed.
        (-z3 - c.a1 * z1 - c.a2 * self.integral_from_load(t)) / c.a3
    }

    /// `int_0^theta (z - z_p)` (signed), exact for the solver's piecewise polynomial.
    fn integral_from_load(&self, t: f64) -> f64 {
        let x = t * self.scale;
        let zp = self.coefficients.z_particular();
        let (region, lo, hi) = match self.geometry {
            Geometry::TwoRegion if x < 0.0 => (0, x, 0.0),
            Geometry::TwoRegion => (1, 0.0, x),
            _ => (0, 0.0, x.abs()),
        };
        let acc = self
            .solution
            .integral_between(region, 0, lo, hi)
            .map_or(0.0, |v| v - zp * (hi - lo));
        let sign = if self.geometry == Geometry::TwoRegion && x < 0.0 {
            -1.0
        } else {
            1.0
        };
        let value = sign * acc / self.scale;
        if self.geometry == Geometry::HalfRing && t < 0.0 {
            -value
        } else {
            value
        }
    }

    /// The integral of `z` around the ring (the solver's Gauss quadrature per region).
    pub fn integral_of_z(&self) -> f64 {
        self.integral_of_z
    }

    /// `z'''(pi)` as used in the closure gap.
    pub fn z3_at_pi(&self) -> f64 {
        self.z3_at_pi
    }

    /// The tangential closure gap (MATH.md section 7), the integral of `psi'` around the ring by
    /// [`Coefficients::closure_gap`] with [`integral_of_z`](Self::integral_of_z) and
    /// [`z3_at_pi`](Self::z3_at_pi): zero for the single-valued ring, `8.87e-3 in / a0` for
    /// Eq. 15 at 400 rpm under 1 lb on the paper's model.
    pub fn closure_gap(&self) -> f64 {
        self.closure_gap
    }

    /// `psi(pi-) - psi(-pi+)` directly: from the second component for [`Route::Coupled`], from
    /// the integrated first of Eqs. 5 for the Eq. 6 routes.
    /// Computed on request: for the Eq. 6 routes it integrates `z` over the whole ring.
    pub fn psi_jump(&self) -> f64 {
        self.psi_one_sided(PI, false) - self.psi_one_sided(-PI, false)
    }

    /// The load-point deflection measured from the running, unloaded state, `z(0) - z_p`.
    pub fn load_point_deflection(&self) -> f64 {
        self.z(0.0) - self.coefficients.z_particular()
    }

    /// A serialisable report on the angles `thetas`.
    pub fn report(&self, thetas: &[f64], model: Option<&Model>) -> RouteReport {
        let (nearest_mode, relative_modal_stiffness) = nearest_resonance(&self.coefficients);
        RouteReport {
            method: self.route.name(),
            geometry: self.geometry,
            theta: thetas.to_vec(),
            z: thetas.iter().map(|&t| self.z(t)).collect(),
            psi: thetas.iter().map(|&t| self.psi(t)).collect(),
            z_particular: self.coefficients.z_particular(),
            z_load: self.z(0.0),
            load_point_deflection: self.load_point_deflection(),
            integral_of_z: self.integral_of_z,
            closure_gap: self.closure_gap,
            psi_jump: self.psi_jump(),
            gauge_parameter: self.solution.parameters().first().copied(),
            roots: self.modes.as_ref().map(|m| m.roots.clone()),
            nearest_mode,
            relative_modal_stiffness,
            physical: model.map(|m| Physical::new(m, self)),
            diagnostics: self.diagnostics().clone(),
        }
    }

    /// `u_component^(derivative)` at `theta`, through the symmetry on the half ring.
    fn eval(&self, theta: f64, component: usize, derivative: usize, right: bool) -> f64 {
        let t = reduce(theta);
        let (region, x, sign) = match self.geometry {
            Geometry::TwoRegion => {
                let region = usize::from(t > 0.0 || (t == 0.0 && right));
                (region, t, 1.0)
            }
            _ => {
                // z even, psi odd: the k-th derivative of an even (odd) function has parity
                // (-1)^k (-(-1)^k).
                let odd = (derivative % 2 == 1) != (component == 1);
                let left = t < 0.0 || (t == 0.0 && !right);
                (0, t.abs(), if left && odd { -1.0 } else { 1.0 })
            }
        };
        let l = self.scale;
        sign * l.powi(derivative as i32)
            * self
                .solution
                .value_in_region(
                    region,
                    (x * l).clamp(-PI * l, PI * l),
                    component,
                    derivative,
                )
                .unwrap_or(f64::NAN)
    }
}

/// Reduces an angle to `[-pi, pi]` (values already there unchanged).
fn reduce(theta: f64) -> f64 {
    if (-PI..=PI).contains(&theta) {
        theta
    } else {
        (theta - 2.0 * PI * (theta / (2.0 * PI)).round()).clamp(-PI, PI)
    }
}

/// The load-point response in physical units, for a [`Model`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Physical {
    /// The load `P` (N).
    pub load_n: f64,
    /// `w(0) - w_p = a0 (z(0) - z_p)` (m): the deflection from the running, unloaded state, as
    /// the paper's dial gauge measured it (MATH.md section 8).
    pub deflection_m: f64,
    /// The same in inches.
    pub deflection_in: f64,
    /// The dynamic stiffness `P / (w(0) - w_p)` (N/m).
    pub stiffness_n_per_m: f64,
    /// The same in lb/in.
    pub stiffness_lb_per_in: f64,
    /// `a0` times the closure gap (m).
    pub closure_gap_m: f64,
    /// The same in inches.
    pub closure_gap_in: f64,
}

impl Physical {
    /// From the model (its radius and load) and a solution.
    pub fn new(model: &Model, s: &RingSolution) -> Self {
        let a0 = model.ring.radius_m();
        let p = model.load.newtons();
        let deflection_m = a0 * s.load_point_deflection();
        let stiffness_n_per_m = p / deflection_m;
        let per = shell::units::N_M_PER_LB_IN;
        Self {
            load_n: p,
            deflection_m,
            deflection_in: deflection_m / M_PER_IN,
            stiffness_n_per_m,
            stiffness_lb_per_in: stiffness_n_per_m / per,
            closure_gap_m: a0 * s.closure_gap(),
            closure_gap_in: a0 * s.closure_gap() / M_PER_IN,
        }
    }
}

/// A route's answer, serialisable (the command line's JSON).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RouteReport {
    /// `colloc-dodge`, `colloc-ring` or `colloc-coupled`.
    pub method: &'static str,
    /// Two regions or the half ring.
    pub geometry: Geometry,
    /// Angles from the load (rad).
    pub theta: Vec<f64>,
    /// `z(theta)`.
    pub z: Vec<f64>,
    /// `psi(theta)` (recovered from Eq. 5's first equation for the Eq. 6 routes).
    pub psi: Vec<f64>,
    /// `z_p = A4/A2`.
    pub z_particular: f64,
    /// `z(0)`.
    pub z_load: f64,
    /// `z(0) - z_p`.
    pub load_point_deflection: f64,
    /// The integral of `z` around the ring.
    pub integral_of_z: f64,
    /// The tangential closure gap (integral of `psi'`), by [`Coefficients::closure_gap`].
    pub closure_gap: f64,
    /// `psi(pi) - psi(-pi)` directly.
    pub psi_jump: f64,
    /// The gauge parameter `lambda` of the two-region coupled route (zero to solver tolerance).
    pub gauge_parameter: Option<f64>,
    /// The eigensolver's six roots `[re, im]` (Dodge closure only).
    pub roots: Option<Vec<[f64; 2]>>,
    /// The wavenumber with the smallest `|D(n)|`.
    pub nearest_mode: u32,
    /// `D(n) / A2` there.
    pub relative_modal_stiffness: f64,
    /// Physical units, when a model was given.
    pub physical: Option<Physical>,
    /// The solver's diagnostics.
    pub diagnostics: Diagnostics,
}

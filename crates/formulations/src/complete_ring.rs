//! The complete ring as Eq. 6: the six jumps at the load and periodicity (two regions), or the
//! even half ring `[0, pi]`.

use bvp::{Endpoint, LinearConditions, OdeSystem, Term};
use shell::Coefficients;

/// Eq. 6, `z^VI + H1 z^IV + H2 z'' - H3 z = -H4`, as a `bvp` system: one component of order 6,
/// `z^VI = -H1 z^IV - H2 z'' + H3 z - H4`, linear, with its exact Jacobian.
///
/// The independent variable is the stretched angle `x = L theta1` ([`Eq6::with_scale`]), so the
/// state is `(z, z_x, ..., z_x^(5))` with `z_x^(j) = z^(j) / L^j` and the coefficients become
/// `H1/L^2, H2/L^4, H3/L^6, H4/L^6`. [`eq6_scale`] chooses `L`; `L = 1` is Eq. 6 as printed.
///
/// ```
/// use bvp::OdeSystem;
/// use formulations::Eq6; use shell::{Coefficients, Groups};
/// let c = Coefficients::new(&Groups::new(3.121e-5, 4.068e-5, 0.04146, -1.0)?);
/// let eq6 = Eq6::with_scale(&c, 1.0);
/// // The particular solution z_p = H4/H3 (Eq. 8) makes the right-hand side vanish.
/// let mut f = [1.0];
/// eq6.rhs(0.5, 0, &[c.z_particular(), 0.0, 0.0, 0.0, 0.0, 0.0], &[], &mut f);
/// assert!(f[0].abs() < 1e-12 * c.h4.abs());
/// # Ok::<(), shell::ModelError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Eq6 {
    h1: f64,
    h2: f64,
    h3: f64,
    h4: f64,
}

impl Eq6 {
    /// Eq. 6 with the coefficients `H1..H4` of `c` (Eq. 7) in the stretched angle
    /// `x = scale * theta1`.
    pub fn with_scale(c: &Coefficients, scale: f64) -> Self {
        let l2 = scale * scale;
        let l4 = l2 * l2;
        let l6 = l4 * l2;
        Self {
            h1: c.h1 / l2,
            h2: c.h2 / l4,
            h3: c.h3 / l6,
            h4: c.h4 / l6,
        }
    }

    /// `[H1, H2, H3]` in the stretched angle: the characteristic polynomial of Eq. 6 (Eq. 9)
    /// is `s^6 + H1 s^4 + H2 s^2 - H3`.
    pub fn characteristic(&self) -> [f64; 3] {
        [self.h1, self.h2, self.h3]
    }
}

/// The stretch `L = max(1, |A2|^(1/4) / 4)` of the angle for the Eq. 6 routes.
///
/// The near-field wavenumbers of Eq. 6 are of order `|A2|^(1/4)` (13.5 for the paper's model,
/// above 20 for stiff foundations), so in `theta1` the state `(z, .., z^V)` spans five or six
/// orders of magnitude and rounding in the collocation system, relative to `z^V`, reaches
/// `1e-10` of `z` on two regions with periodic conditions. In `x = L theta1` the derivatives are
/// balanced (the collocation answer agrees with the closed form to about `1e-12` over random
/// rings), while `L` stays small enough that the long wave `cos(b1 theta1)` is not stretched
/// into an ill-conditioned, nearly constant mode.
pub fn eq6_scale(c: &Coefficients) -> f64 {
    (c.a2.abs().powf(0.25) / 4.0).max(1.0)
}

impl OdeSystem for Eq6 {
    fn orders(&self) -> &[usize] {
        &[6]
    }
    fn is_linear(&self) -> bool {
        true
    }
    fn has_constant_coefficients(&self) -> bool {
        true
    }
    fn rhs(&self, _x: f64, _region: usize, z: &[f64], _p: &[f64], f: &mut [f64]) {
        f[0] = -self.h1 * z[4] - self.h2 * z[2] + self.h3 * z[0] - self.h4;
    }
    fn jacobian(
        &self,
        _x: f64,
        _region: usize,
        _z: &[f64],
        _p: &[f64],
        dfdz: &mut [f64],
        _dfdp: &mut [f64],
    ) -> bool {
        dfdz[0] = self.h3;
        dfdz[2] = -self.h2;
        dfdz[4] = -self.h1;
        true
    }
}

/// The jump `u^(j)(0+) - u^(j)(0-) = value` of component `component` across the load, on the
/// two-region domain `[-pi, 0, pi]`.
pub(crate) fn jump(component: usize, derivative: usize, value: f64) -> (Vec<Term>, f64) {
    (
        vec![
            Term::new(Endpoint::start(1), component, derivative, 1.0),
            Term::new(Endpoint::end(0), component, derivative, -1.0),
        ],
        value,
    )
}

/// Periodicity `u^(j)(pi) = u^(j)(-pi)` on `[-pi, 0, pi]`.
pub(crate) fn periodic(component: usize, derivative: usize) -> (Vec<Term>, f64) {
    (
        vec![
            Term::new(Endpoint::end(1), component, derivative, 1.0),
            Term::new(Endpoint::start(0), component, derivative, -1.0),
        ],
        0.0,
    )
}

/// `u^(j)(at) = value`.
pub(crate) fn fixed(
    at: Endpoint,
    component: usize,
    derivative: usize,
    value: f64,
) -> (Vec<Term>, f64) {
    (vec![Term::new(at, component, derivative, 1.0)], value)
}

pub(crate) fn collect(rows: impl IntoIterator<Item = (Vec<Term>, f64)>) -> LinearConditions {
    rows.into_iter()
        .fold(LinearConditions::new(), |bc, (terms, rhs)| {
            bc.row(terms, rhs)
        })
}

/// The twelve conditions of the complete ring for Eq. 6 on `[-pi, 0, pi]` (docs/MATH.md sections 4
/// and 5): the six jumps at the load derived from Eq. 5 with the delta load,
///
/// ```text
/// [z] = [z'] = [z''] = 0,   [z'''] = 2 P*,   [z''''] = 0,   [z^V] = -2 A1 P*
/// ```
///
/// (13a-d are the first four), and periodicity `z^(k)(pi) = z^(k)(-pi)`, `k = 0..5` (13e-f are
/// `k = 0, 1`). In the stretched angle `x = scale * theta1` the jumps of `z_x^(k)` are those of
/// `z^(k)` divided by `scale^k`.
pub fn two_region_conditions(c: &Coefficients, scale: f64) -> LinearConditions {
    let p = c.pstar;
    let jumps = [0.0, 0.0, 0.0, 2.0 * p, 0.0, -2.0 * c.a1 * p];
    collect(
        jumps
            .iter()
            .enumerate()
            .map(|(k, &v)| jump(0, k, v / scale.powi(k as i32)))
            .chain((0..6).map(|k| periodic(0, k))),
    )
}

/// The six conditions of the even half ring `[0, pi]` for Eq. 6 (docs/MATH.md section 5):
/// `z'(0+) = 0, z'''(0+) = P*, z^V(0+) = -A1 P*` (half of each jump, `z` being even) and
/// `z'(pi) = z'''(pi) = z^V(pi) = 0` (odd derivatives of an even periodic function), in the
/// stretched angle `x = scale * theta1` (on `[0, scale * pi]`).
pub fn half_ring_conditions(c: &Coefficients, scale: f64) -> LinearConditions {
    let p = c.pstar;
    let (s, e) = (Endpoint::start(0), Endpoint::end(0));
    collect([
        fixed(s, 0, 1, 0.0),
        fixed(s, 0, 3, p / scale.powi(3)),
        fixed(s, 0, 5, -c.a1 * p / scale.powi(5)),
        fixed(e, 0, 1, 0.0),
        fixed(e, 0, 3, 0.0),
        fixed(e, 0, 5, 0.0),
    ])
}

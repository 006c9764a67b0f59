//! The complete ring as the coupled Eq. 5 (mixed orders 4 and 2), regular at `Omega = 0`.

use crate::complete_ring::{collect, fixed, jump, periodic};
use bvp::{Endpoint, LinearConditions, OdeSystem, Term};
use shell::Coefficients;

/// Eq. 5 (corrected, docs/MATH.md section 2) away from the load, as a `bvp` system with components
/// `z` (order 4) and `psi` (order 2), state `(z, z', z'', z''', psi, psi')`:
///
/// ```text
/// z''''  = A4 - A1 z'' - A2 z - A3 psi'
/// psi''  = (A4 psi + A3 z') / A5  +  lambda
/// ```
///
/// `lambda` is an unknown parameter ([`Eq5::with_gauge`]) that makes the two-region problem
/// regular at `Omega = 0`, where the rigid rotation `psi = const` is free: together with the gauge
/// condition `psi(0) = 0` it removes that null space, and integrating the second equation around
/// the ring (`psi` and `z` periodic) forces `2 pi lambda = -(A4/A5) (integral of psi)`, so
/// `lambda = 0` for the odd solution of a symmetric load, at every speed.
///
/// ```
/// use bvp::OdeSystem;
/// use formulations::Eq5; use shell::{Coefficients, Groups};
/// let c = Coefficients::new(&Groups::new(3.121e-5, 0.0, 0.04146, -1.0)?);
/// let eq5 = Eq5::with_gauge(&c);
/// assert_eq!(eq5.orders(), &[4, 2]);
/// assert_eq!(eq5.parameter_count(), 1);
/// # Ok::<(), shell::ModelError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Eq5 {
    a1: f64,
    a2: f64,
    a3: f64,
    a4: f64,
    a5: f64,
    gauge: bool,
}

impl Eq5 {
    /// Eq. 5 without a parameter (for the half ring, where `psi(0) = psi(pi) = 0` fix the rigid
    /// rotation).
    pub fn new(c: &Coefficients) -> Self {
        Self {
            a1: c.a1,
            a2: c.a2,
            a3: c.a3,
            a4: c.a4,
            a5: c.a5,
            gauge: false,
        }
    }

    /// Eq. 5 with the parameter `lambda` in the tangential equation (for the two-region ring with
    /// the gauge condition `psi(0+) = 0`).
    pub fn with_gauge(c: &Coefficients) -> Self {
        Self {
            gauge: true,
            ..Self::new(c)
        }
    }
}

impl OdeSystem for Eq5 {
    fn orders(&self) -> &[usize] {
        &[4, 2]
    }
    fn parameter_count(&self) -> usize {
        usize::from(self.gauge)
    }
    fn is_linear(&self) -> bool {
        true
    }
    fn has_constant_coefficients(&self) -> bool {
        true
    }
    fn rhs(&self, _x: f64, _region: usize, z: &[f64], p: &[f64], f: &mut [f64]) {
        f[0] = self.a4 - self.a1 * z[2] - self.a2 * z[0] - self.a3 * z[5];
        f[1] = (self.a4 * z[4] + self.a3 * z[1]) / self.a5;
        if self.gauge {
            f[1] += p[0];
        }
    }
    fn jacobian(
        &self,
        _x: f64,
        _region: usize,
        _z: &[f64],
        _p: &[f64],
        dfdz: &mut [f64],
        dfdp: &mut [f64],
    ) -> bool {
        // Row 0 (z''''), row 1 (psi''), each of length 6.
        dfdz[0] = -self.a2;
        dfdz[2] = -self.a1;
        dfdz[5] = -self.a3;
        dfdz[6 + 1] = self.a3 / self.a5;
        dfdz[6 + 4] = self.a4 / self.a5;
        if self.gauge {
            dfdp[1] = 1.0;
        }
        true
    }
}

/// The thirteen conditions of the coupled ring on `[-pi, 0, pi]` (docs/MATH.md section 6), for
/// [`Eq5::with_gauge`]: at the load `[z] = [z'] = [z''] = 0`, `[z'''] = 2 P*` (13a-d) and
/// `[psi] = [psi'] = 0`; all six state values periodic at `+-pi` (13e-f and four more); and
/// the gauge `psi(0+) = 0`.
pub fn two_region_conditions(c: &Coefficients) -> LinearConditions {
    let p = c.pstar;
    collect(
        (0..4)
            .map(|k| jump(0, k, if k == 3 { 2.0 * p } else { 0.0 }))
            .chain((0..2).map(|k| jump(1, k, 0.0)))
            .chain((0..4).map(|k| periodic(0, k)))
            .chain((0..2).map(|k| periodic(1, k)))
            .chain([(vec![Term::new(Endpoint::start(1), 1, 0, 1.0)], 0.0)]),
    )
}

/// The six conditions of the half ring `[0, pi]` for [`Eq5::new`], from the symmetry of a
/// radial point load (`z` even, `psi` odd): `z'(0+) = 0`, `z'''(0+) = P*` (half the jump),
/// `psi(0) = 0`, and `z'(pi) = z'''(pi) = 0`, `psi(pi) = 0` (an odd periodic function vanishes
/// at `pi`). The even derivatives `z''` and `psi'` are left free at both ends, as they are for an
/// even `z` and an odd `psi`.
pub fn half_ring_conditions(c: &Coefficients) -> LinearConditions {
    let p = c.pstar;
    let (s, e) = (Endpoint::start(0), Endpoint::end(0));
    collect([
        fixed(s, 0, 1, 0.0),
        fixed(s, 0, 3, p),
        fixed(s, 1, 0, 0.0),
        fixed(e, 0, 1, 0.0),
        fixed(e, 0, 3, 0.0),
        fixed(e, 1, 0, 0.0),
    ])
}

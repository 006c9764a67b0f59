//! The regime of the characteristic cubic (Eq. 10), set by the speed against the ring's first
//! critical speed (`docs/MATH.md` section 3.2).
//!
//! This module depends on [`crate::coefficients`] and never the other way round: the
//! coefficients carry the ring's first critical `wbar^2`, and this module compares.

use crate::coefficients::Coefficients;
use crate::error::ModelError;
use crate::groups::Groups;
use serde::Serialize;
use std::fmt;

/// The kind of roots of `Q^3 + H1 Q^2 + H2 Q - H3 = 0` (Eq. 10), by the speed against the first
/// critical speed `wbar_c^2` ([`critical_wbar2`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
#[non_exhaustive]
pub enum Regime {
    /// `Omega = 0`: `H3 = H4 = 0`, one root is `Q = 0`; Eq. 6 no longer fixes the uniform mode.
    Static,
    /// `0 < wbar^2 < wbar_c^2`: one negative real root `Q1 = -b1^2` and a complex pair
    /// `Q2 = (a2 + i b2)^2`, `Q3 = conj(Q2)`. The regime of Eq. 15.
    Subcritical,
    /// `wbar^2 >= wbar_c^2`: at or past the first critical speed. Just past it all three roots
    /// are real; on thick rings the discriminant turns negative again far past it, but the ring
    /// is still past its first critical speed and Eq. 15 does not apply.
    Supercritical,
}

impl Regime {
    /// Classifies the coefficients `c`: [`Regime::Static`] at `wbar^2 = 0`,
    /// [`Regime::Subcritical`] below the ring's first critical speed (or at any speed if it has
    /// none), [`Regime::Supercritical`] at or past it.
    pub fn of(c: &Coefficients) -> Self {
        if c.wbar2 == 0.0 {
            Regime::Static
        } else if c.critical_wbar2.is_none_or(|wc| c.wbar2 < wc) {
            Regime::Subcritical
        } else {
            Regime::Supercritical
        }
    }

    /// A short name (`static`, `subcritical`, `supercritical`).
    pub fn name(self) -> &'static str {
        match self {
            Regime::Static => "static",
            Regime::Subcritical => "subcritical",
            Regime::Supercritical => "supercritical",
        }
    }
}

impl fmt::Display for Regime {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl Coefficients {
    /// The regime of these coefficients ([`Regime::of`]).
    pub fn regime(&self) -> Regime {
        Regime::of(self)
    }
}

/// The first critical `wbar^2` of the ring of `groups` (its `alpha^2` and `kbar`; speed and load
/// do not matter): the smallest `wbar^2` in `(0, 1)` at which the discriminant of the cubic
/// (Eq. 10) vanishes (`docs/MATH.md` section 3.2), as [`Groups::critical_wbar2`].
///
/// # Errors
/// [`ModelError::NoCriticalSpeed`] if the discriminant stays negative up to `wbar^2 = 1`.
///
/// ```
/// use shell::{critical_wbar2, Groups};
/// let g = Groups::new(3.121e-5, 4.068e-5, 0.04146, -1.0)?;
/// let wc = critical_wbar2(&g)?;
/// assert!((wc / g.alpha2() - 74.9).abs() < 0.05); // docs/MATH.md section 3.2
/// # Ok::<(), shell::ModelError>(())
/// ```
pub fn critical_wbar2(groups: &Groups) -> Result<f64, ModelError> {
    groups.critical_wbar2()
}

//! Classification of the characteristic cubic (Eq. 10), by the sign of its discriminant.

use crate::coefficients::Coefficients;
use crate::groups::Groups;
use serde::Serialize;
use std::fmt;

/// The kind of roots of `Q^3 + H1 Q^2 + H2 Q - H3 = 0` (Eq. 10).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
#[non_exhaustive]
pub enum Regime {
    /// `Omega = 0`: `H3 = H4 = 0`, one root is `Q = 0`; Eq. 6 no longer fixes the uniform mode.
    Static,
    /// Discriminant `< 0`: one negative real root `Q1 = -b1^2` and a complex pair
    /// `Q2 = (a2 + i b2)^2`, `Q3 = conj(Q2)`. The regime of Eq. 15.
    Subcritical,
    /// Discriminant `>= 0`: at or past the critical speed, all three roots real (a double root at
    /// the critical speed itself). Eq. 15 no longer applies.
    Supercritical,
}

impl Regime {
    /// Classifies from `wbar^2` and the discriminant of the cubic.
    pub fn classify(wbar2: f64, discriminant: f64) -> Self {
        if wbar2 == 0.0 {
            Regime::Static
        } else if discriminant < 0.0 {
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

/// The discriminant of `Q^3 + H1 Q^2 + H2 Q - H3`:
/// `H1^2 H2^2 - 4 H2^3 + 4 H1^3 H3 - 18 H1 H2 H3 - 27 H3^2`.
pub fn cubic_discriminant(h1: f64, h2: f64, h3: f64) -> f64 {
    h1 * h1 * h2 * h2 - 4.0 * h2 * h2 * h2 + 4.0 * h1 * h1 * h1 * h3
        - 18.0 * h1 * h2 * h3
        - 27.0 * h3 * h3
}

/// The critical `wbar^2` for the ring of `groups` (its `alpha^2` and `kbar`): the smallest
/// `wbar^2 > 0` at which the discriminant of the cubic stops being negative, located by bisection
/// on its sign to a relative width of `1e-15`. `None` if the ring is not subcritical just above
/// rest, or stays subcritical up to `wbar^2 = 1`.
pub fn critical_wbar2(groups: &Groups) -> Option<f64> {
    let sub = |w2: f64| -> bool {
        groups
            .with_wbar2(w2)
            .map(|g| Coefficients::new(&g).regime() == Regime::Subcritical)
            .unwrap_or(false)
    };
    // Scan a geometric grid from tiny speeds upward for the first point that is not subcritical.
    let mut lo = 1e-14;
    if !sub(lo) {
        return None;
    }
    let mut hi = lo;
    loop {
        hi = (hi * 1.25).min(1.0 - f64::EPSILON);
        if !sub(hi) {
            break;
        }
        if hi >= 1.0 - f64::EPSILON {
            return None;
        }
        lo = hi;
    }
    while hi - lo > 1e-15 * hi {
        let mid = 0.5 * (lo + hi);
        if sub(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi))
}

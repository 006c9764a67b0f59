//! The coefficients `A1..A5`, `H1..H4` as plain formulas of `(alpha^2, kbar, wbar^2)`, and the
//! discriminant of the characteristic cubic (Eq. 10). A leaf module: [`crate::critical`] scans
//! it in `wbar^2`, [`crate::coefficients`] builds on it.

/// `A1..A5` (Eq. 5a, corrected) and `H1..H4` (Eq. 7) of the ring `(alpha2, kbar)` at `wbar2`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Raw {
    pub a1: f64,
    pub a2: f64,
    pub a3: f64,
    pub a4: f64,
    pub a5: f64,
    pub h1: f64,
    pub h2: f64,
    pub h3: f64,
    pub h4: f64,
}

/// The formulas of `docs/MATH.md` sections 2 and 3.
pub(crate) fn raw(al2: f64, k: f64, w2: f64) -> Raw {
    let a1 = 2.0 + w2 / al2;
    let a2 = 1.0 + (1.0 + k - w2) / al2;
    let a3 = (1.0 - 2.0 * w2) / al2;
    let a4 = w2 / al2;
    let a5 = (w2 - 1.0) / al2;
    Raw {
        a1,
        a2,
        a3,
        a4,
        a5,
        h1: a1 - a4 / a5,
        h2: a2 - a4 * a1 / a5 + a3 * a3 / a5,
        h3: a4 * a2 / a5,
        h4: a4 * a4 / a5,
    }
}

/// The discriminant of `Q^3 + H1 Q^2 + H2 Q - H3`:
/// `H1^2 H2^2 - 4 H2^3 + 4 H1^3 H3 - 18 H1 H2 H3 - 27 H3^2` (negative: one real root and a
/// complex pair; positive: three distinct real roots).
pub fn cubic_discriminant(h1: f64, h2: f64, h3: f64) -> f64 {
    h1 * h1 * h2 * h2 - 4.0 * h2 * h2 * h2 + 4.0 * h1 * h1 * h1 * h3
        - 18.0 * h1 * h2 * h3
        - 27.0 * h3 * h3
}

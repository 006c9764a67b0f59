//! The typed error of the closed forms.

use shell::Regime;

/// Why a closed form or the series could not be built. Never a NaN: every input outside a
/// formula's range of validity gives one of these.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum AnalyticError {
    /// `Omega = 0`: the cubic has the root `Q = 0` and the closed forms divide by
    /// `b1 sin(pi b1) = 0`. The Fourier series ([`crate::RingSeries`]) covers the static ring.
    #[error(
        "{method}: Omega = 0 (wbar^2 = 0) is outside this closed form (it divides by \
         b1 sin(pi b1) with b1 = 0); use the Fourier series (ring-series) for the static ring"
    )]
    Static {
        /// The closed form that refused.
        method: &'static str,
    },
    /// At or past the critical speed: the cubic (Eq. 10) no longer has one negative real root
    /// and a complex pair.
    #[error(
        "{method}: the cubic (Eq. 10) is {regime} (discriminant {discriminant:e} must be < 0, \
         i.e. below the critical speed); this closed form needs one negative root and a \
         complex pair"
    )]
    NotSubcritical {
        /// The closed form that refused.
        method: &'static str,
        /// The classification found.
        regime: Regime,
        /// The discriminant of the cubic.
        discriminant: f64,
    },
    /// `sinh(pi q) = 0` to rounding for a root `q = i b`: the long wave `cos(b theta)` fits the
    /// ring exactly and the closed form is at a resonance.
    #[error(
        "{method}: sin(pi b) vanishes to rounding at b = {wavenumber} (an integer): the ring \
         is at a modal resonance"
    )]
    Resonance {
        /// The closed form that refused.
        method: &'static str,
        /// The imaginary part `b` of the root `q = a + i b` whose `sinh(pi q)` vanishes.
        wavenumber: f64,
    },
    /// The modal stiffness `D(n)` of the complete ring vanishes to rounding (MATH.md section 6).
    #[error(
        "ring-series: the modal stiffness D({n}) = {stiffness:e} vanishes to rounding: the \
         complete ring is at a modal resonance"
    )]
    ModalResonance {
        /// The wavenumber.
        n: u64,
        /// `(n^2 - mu^2) D(n)`, the value found (free of the pole at `n = mu`).
        stiffness: f64,
    },
    /// The requested tolerance is not finite and positive.
    #[error("tolerance = {tol}: must be finite and > 0")]
    InvalidTolerance {
        /// The value given.
        tol: f64,
    },
    /// Meeting the tolerance would need more terms than the limit.
    #[error(
        "ring-series: tolerance {tol:e} needs more than {limit} terms; ask for a looser tolerance"
    )]
    TooManyTerms {
        /// The tolerance requested.
        tol: f64,
        /// The term limit.
        limit: u64,
    },
}

//! The user-facing ways of solving the ring ([`Method`]), one name per concept: the closed
//! forms of the `analytic` crate and the collocation formulations of the `formulations` crate.

use serde::Serialize;
use std::fmt;
use std::str::FromStr;

/// A way of solving the ring: what `ringstiff solve --method` names, what every error carries,
/// and what a [`crate::Response`] reports as its origin.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
#[non_exhaustive]
pub enum Method {
    /// Eq. 15 as published (the Dodge closure in closed form).
    Eq15,
    /// The complete (single-valued) ring in closed form.
    RingClosed,
    /// The complete ring as the Fourier series of the coupled system.
    RingSeries,
    /// Collocation of Eq. 6 under the Dodge closure (reproduces Eq. 15).
    CollocDodge,
    /// Collocation of Eq. 6 with the six jumps and periodicity (the complete ring).
    CollocRing,
    /// Collocation of the coupled Eq. 5 (the complete ring, also at rest).
    CollocCoupled,
}

impl Method {
    /// Every method, closed forms first.
    pub const ALL: [Method; 6] = [
        Method::Eq15,
        Method::RingClosed,
        Method::RingSeries,
        Method::CollocDodge,
        Method::CollocRing,
        Method::CollocCoupled,
    ];

    /// The name used on the command line and in JSON (`eq15`, `ring-closed`, ...).
    pub fn name(self) -> &'static str {
        match self {
            Method::Eq15 => "eq15",
            Method::RingClosed => "ring-closed",
            Method::RingSeries => "ring-series",
            Method::CollocDodge => "colloc-dodge",
            Method::CollocRing => "colloc-ring",
            Method::CollocCoupled => "colloc-coupled",
        }
    }

    /// A one-line description for tables.
    pub fn describe(self) -> &'static str {
        match self {
            Method::Eq15 => "Eq. 15 as published (Dodge closure)",
            Method::RingClosed => "complete ring, closed form",
            Method::RingSeries => "complete ring, Fourier series of Eq. 5a",
            Method::CollocDodge => "collocation of Eq. 6, Dodge closure (Eq. 15)",
            Method::CollocRing => "complete ring, collocation of Eq. 6",
            Method::CollocCoupled => "complete ring, collocation of the coupled Eq. 5",
        }
    }

    /// `true` for the collocation methods (they take a tolerance, `k` and a geometry).
    pub fn is_collocation(self) -> bool {
        matches!(
            self,
            Method::CollocDodge | Method::CollocRing | Method::CollocCoupled
        )
    }

    /// `true` for the methods whose answer is Eq. 15 (the Dodge closure) rather than the
    /// complete ring.
    pub fn is_dodge_closure(self) -> bool {
        matches!(self, Method::Eq15 | Method::CollocDodge)
    }
}

impl fmt::Display for Method {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A name that is not one of [`Method::ALL`].
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown method '{given}': must be one of eq15, ring-closed, ring-series, colloc-dodge, colloc-ring, colloc-coupled")]
pub struct UnknownMethod {
    /// The name given.
    pub given: String,
}

impl FromStr for Method {
    type Err = UnknownMethod;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Method::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or_else(|| UnknownMethod {
                given: s.to_string(),
            })
    }
}

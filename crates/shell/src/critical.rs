//! The first critical speed of a ring: the smallest `wbar^2 > 0` where the discriminant of the
//! cubic (Eq. 10) vanishes (`docs/MATH.md` section 3.2).

use crate::cubic::{cubic_discriminant, raw};

/// Ratio of the geometric scan of the discriminant's sign in `wbar^2`. Fine enough that a
/// window of positive discriminant narrower than 5% of its `wbar^2` is the only thing it can
/// step over; the bisection then pins the zero to rounding.
const SCAN_RATIO: f64 = 1.05;

/// Where the scan starts, relative to `alpha^2`. Below it the discriminant is
/// `H2^2 (H1^2 - 4 H2)` to a relative `1e-6 alpha^4`, and `H1^2 - 4 H2 < 0` for every valid
/// ring (`H1 ~ 2`, `H2 ~ (1 + kbar)/alpha^2`), so no zero can lie there.
const SCAN_START: f64 = 1e-6;

fn negative(alpha2: f64, kbar: f64, wbar2: f64) -> bool {
    let r = raw(alpha2, kbar, wbar2);
    cubic_discriminant(r.h1, r.h2, r.h3) < 0.0
}

/// The smallest zero of the discriminant in `(0, 1)` for the ring `(alpha2, kbar)`, or `None`
/// if it stays negative up to the membrane speed. Brackets the first sign change on a geometric
/// grid from `1e-6 alpha^2` (ratio 1.05), then bisects to a relative width of `4 eps`.
pub(crate) fn first_critical_wbar2(alpha2: f64, kbar: f64) -> Option<f64> {
    let upto = 1.0 - f64::EPSILON;
    let mut lo = (SCAN_START * alpha2).min(0.5);
    if !negative(alpha2, kbar, lo) {
        return Some(lo);
    }
    let mut hi;
    loop {
        hi = (lo * SCAN_RATIO).min(upto);
        if !negative(alpha2, kbar, hi) {
            break;
        }
        if hi >= upto {
            return None;
        }
        lo = hi;
    }
    while hi - lo > 4.0 * f64::EPSILON * hi {
        let mid = 0.5 * (lo + hi);
        if negative(alpha2, kbar, mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(hi)
}

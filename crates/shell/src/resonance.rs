//! The modal resonances of the complete ring: the speeds at which the modal stiffness `D(n)`
//! (`docs/MATH.md` section 6.2.1) vanishes, so that the steady response to the standing load is
//! unbounded in mode `n`.
//!
//! For a fixed ring (`alpha^2`, `kbar`) and wavenumber `n >= 2`, multiplying `alpha^2 D(n)` by
//! the denominator `den(w) = (n^2 + 1) w - n^2` of its last term (`w = wbar^2`) gives
//!
//! ```text
//! N_n(w) = alpha^2 D(n) den(w) = (c0 - (n^2 + 1) w) den(w) + n^2 (1 - 2 w)^2,
//! c0 = alpha^2 (n^2 - 1)^2 + 1 + kbar,
//! ```
//!
//! a quadratic in `w` with no pole, whose zeros with `den != 0` are exactly the zeros of `D(n)`
//! (`N_n` is `n^2 (1 - 2w)^2 > 0` at the pole, for `n >= 2`). `D(0) = A2 > 0` and
//! `D(1) = kbar / alpha^2 > 0` never vanish. The zeros are found by splitting `[0, wbar_b^2]`
//! at the vertex of `N_n` (so that `N_n` is monotone on each piece), checking each piece for a
//! sign change, and bisecting to rounding.

use crate::ring::{Ring, Speed};

/// The largest wavenumber searched (a safety cap; the search stops far earlier on any ring the
/// model accepts, see [`resonance_speeds`]).
const MAX_WAVENUMBER: u32 = 1_000_000;

/// `N_n(w)` in the factored form (no cancellation between the two parts of the product).
fn n_poly(alpha2: f64, kbar: f64, n: f64, w: f64) -> f64 {
    let q = n * n;
    let m = q + 1.0;
    let c0 = alpha2 * (q - 1.0) * (q - 1.0) + 1.0 + kbar;
    (c0 - m * w) * (m * w - q) + q * (1.0 - 2.0 * w) * (1.0 - 2.0 * w)
}

/// The zero of the monotone `N_n` on `[lo, hi]`, if it changes sign there.
fn bisect(alpha2: f64, kbar: f64, n: f64, mut lo: f64, mut hi: f64) -> Option<f64> {
    let f = |w| n_poly(alpha2, kbar, n, w);
    let (flo, fhi) = (f(lo), f(hi));
    if flo == 0.0 {
        return Some(lo);
    }
    if flo.signum() == fhi.signum() {
        return None;
    }
    let lo_negative = flo < 0.0;
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if (f(mid) < 0.0) == lo_negative {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi))
}

/// The speeds below `below` at which the complete ring is at a modal resonance `D(n) = 0`
/// (`docs/MATH.md` section 6), as `(n, speed)` sorted by speed. Empty if there are none (the
/// paper's ring has none below its first critical speed of about 3031 rpm).
///
/// The search runs over `n = 2, 3, ...` and stops once `n` is past
/// `((1 + kbar)/alpha^2)^(1/4) + 1` (where the lowest resonance speed of mode `n` starts to rise
/// with `n`) and mode `n` has no zero below `below`; see the module documentation for how each
/// zero is found.
///
/// ```
/// use shell::{resonance_speeds, Ring, Speed};
/// let ring = Ring::dodge1965();
/// let critical = ring.critical_speed()?;
/// assert!(resonance_speeds(&ring, critical).is_empty());
/// let found = resonance_speeds(&ring, Speed::from_rpm(8000.0)?);
/// assert!(!found.is_empty());
/// // each is a zero of D(n) at that speed
/// for (n, speed) in &found {
///     let g = shell::Model::new(ring, *speed, shell::Load::from_lb(-1.0)?).groups()?;
///     let c = shell::Coefficients::new(&g);
///     assert!((c.modal_stiffness(f64::from(*n)) / c.a2).abs() < 1e-9, "n = {n}");
/// }
/// # Ok::<(), shell::ModelError>(())
/// ```
pub fn resonance_speeds(ring: &Ring, below: Speed) -> Vec<(u32, Speed)> {
    let a = ring.radius_m();
    let omega = below.rad_per_s();
    let w_below =
        (omega * omega * a * a * ring.density_kg_m3() / ring.modulus_pa()).min(1.0 - f64::EPSILON);
    let t = ring.thickness_m() / a;
    let alpha2 = t * t / 12.0;
    let kbar = ring.foundation_n_m3() * a * a / (ring.modulus_pa() * ring.thickness_m());
    let mut out = Vec::new();
    if w_below.is_nan() || w_below <= 0.0 || !alpha2.is_finite() || !kbar.is_finite() {
        return out;
    }
    let turning = ((1.0 + kbar) / alpha2).powf(0.25) + 1.0;
    for n in 2..=MAX_WAVENUMBER {
        let nf = f64::from(n);
        let q = nf * nf;
        let m = q + 1.0;
        let c0 = alpha2 * (q - 1.0) * (q - 1.0) + 1.0 + kbar;
        // N_n(w) = qa w^2 + qb w + qc
        let qa = -(q - 1.0) * (q - 1.0);
        let qb = c0 * m + m * q - 4.0 * q;
        let vertex = -qb / (2.0 * qa);
        let mut pieces = vec![(0.0, w_below)];
        if vertex > 0.0 && vertex < w_below {
            pieces = vec![(0.0, vertex), (vertex, w_below)];
        }
        let mut found = false;
        for (lo, hi) in pieces {
            if let Some(w) = bisect(alpha2, kbar, nf, lo, hi) {
                let pole = q / m;
                if w > 0.0 && (w - pole).abs() > 4.0 * f64::EPSILON * pole {
                    out.push((n, ring.speed_for_wbar2(w)));
                    found = true;
                }
            }
        }
        if !found && nf > turning {
            break;
        }
    }
    out.sort_by(|x, y| x.1.rad_per_s().total_cmp(&y.1.rad_per_s()));
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Coefficients, Groups};

    #[test]
    fn zeros_of_n_are_zeros_of_d() {
        let ring = Ring::dodge1965();
        let found = resonance_speeds(&ring, Speed::from_rpm(20_000.0).unwrap());
        assert!(found.len() >= 4, "{found:?}");
        let g0 = crate::Model::new(ring, Speed::ZERO, crate::Load::from_lb(-1.0).unwrap())
            .groups()
            .unwrap();
        for (n, s) in &found {
            let w = ring.speed_for_wbar2(0.0).rad_per_s(); // 0, a sanity anchor
            assert_eq!(w, 0.0);
            let wbar2 = {
                let a = ring.radius_m();
                s.rad_per_s().powi(2) * a * a * ring.density_kg_m3() / ring.modulus_pa()
            };
            let g = Groups::new(g0.alpha2(), wbar2, g0.kbar(), -1.0).unwrap();
            let c = Coefficients::new(&g);
            let d = |w2: f64| {
                Coefficients::new(&Groups::new(g0.alpha2(), w2, g0.kbar(), -1.0).unwrap())
                    .modal_stiffness(f64::from(*n))
            };
            // D(n) changes sign across the reported speed (not a pole: the pole is elsewhere).
            assert!(
                d(wbar2 * (1.0 - 1e-9)) * d(wbar2 * (1.0 + 1e-9)) < 0.0,
                "n = {n}"
            );
            assert!((c.modal_stiffness(f64::from(*n)) / c.a2).abs() < 1e-8);
        }
        // sorted by speed
        assert!(found.windows(2).all(|p| p[0].1 <= p[1].1));
        // every mode with a sign change of D(n) on a fine scan below 20000 rpm is reported
        let a = ring.radius_m();
        let wmax =
            (20_000.0 * std::f64::consts::PI / 30.0_f64).powi(2) * a * a * ring.density_kg_m3()
                / ring.modulus_pa();
        for n in 2..60u32 {
            let pole = f64::from(n * n) / f64::from(n * n + 1);
            let mut changes = 0;
            let steps = 20_000;
            let mut prev = None;
            for i in 1..=steps {
                let w2 = wmax * i as f64 / steps as f64;
                let d = Coefficients::new(&Groups::new(g0.alpha2(), w2, g0.kbar(), -1.0).unwrap())
                    .modal_stiffness(f64::from(n));
                if let Some((pw, pd)) = prev {
                    let across_pole = pw < pole && w2 >= pole;
                    if f64::signum(pd) != f64::signum(d) && !across_pole {
                        changes += 1;
                    }
                }
                prev = Some((w2, d));
            }
            let reported = found.iter().filter(|(m, _)| *m == n).count();
            assert_eq!(reported, changes, "mode {n}");
        }
    }

    #[test]
    fn no_resonance_at_rest_or_below_critical() {
        let ring = Ring::dodge1965();
        assert!(resonance_speeds(&ring, Speed::ZERO).is_empty());
        assert!(resonance_speeds(&ring, ring.critical_speed().unwrap()).is_empty());
    }
}

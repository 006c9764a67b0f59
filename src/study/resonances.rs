//! The modal resonances of the complete ring, `D(n) = 0` (`docs/MATH.md` section 6.2), as speeds,
//! and the speed at which a function of the speed changes sign (bisection).
//!
//! Found here from the model's coefficients alone ([`shell::Coefficients::modal_stiffness`]):
//! for each wavenumber `n`, a scan of the sign of `D(n)` over the speed brackets each sign
//! change, and bisection pins it. (The method facade of issue 10 computes the same speeds; the
//! two should share one implementation once both are merged.)

use super::{Study, StudyError};
use serde::Serialize;

/// One resonance: `D(n) = 0` at `rpm`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Resonance {
    /// The wavenumber.
    pub n: u32,
    /// The speed, rpm.
    pub rpm: f64,
}

/// Wavenumbers scanned.
pub const MAX_WAVENUMBER: u32 = 64;

/// Every `D(n) = 0`, `1 <= n <= MAX_WAVENUMBER`, at speeds in `(0, max_rpm]`, sorted by speed.
/// The scan uses `scan` steps; a sign change of `D(n)` across its pole
/// (`A5 n^2 + A4 = 0`, near the membrane speed) is not a resonance and is skipped.
///
/// # Errors
/// [`StudyError::Model`] if a scanned speed is out of the model's range.
pub fn resonances(study: &Study, max_rpm: f64, scan: usize) -> Result<Vec<Resonance>, StudyError> {
    let load = study.load_lb();
    let mut out = Vec::new();
    for n in 1..=MAX_WAVENUMBER {
        let nf = f64::from(n);
        let d = |rpm: f64| -> Result<(f64, f64), StudyError> {
            let c = study.coefficients(rpm, load)?;
            Ok((c.modal_stiffness(nf), c.a5 * nf * nf + c.a4))
        };
        let mut prev = (0.0, d(0.0)?);
        for i in 1..=scan {
            let rpm = max_rpm * i as f64 / scan as f64;
            let cur = (rpm, d(rpm)?);
            let ((r0, (d0, p0)), (r1, (d1, p1))) = (prev, cur);
            if d0.signum() != d1.signum() && p0.signum() == p1.signum() {
                let f = |rpm: f64| d(rpm).map(|v| v.0);
                out.push(Resonance {
                    n,
                    rpm: bisect(f, r0, r1)?,
                });
            }
            prev = cur;
        }
    }
    out.sort_by(|a, b| a.rpm.total_cmp(&b.rpm));
    Ok(out)
}

/// The root of `f` in `[lo, hi]`, where `f(lo)` and `f(hi)` differ in sign, by bisection to a
/// relative width of 1e-12 (or 200 steps).
///
/// # Errors
/// Whatever `f` returns.
pub fn bisect(
    f: impl Fn(f64) -> Result<f64, StudyError>,
    mut lo: f64,
    mut hi: f64,
) -> Result<f64, StudyError> {
    let mut flo = f(lo)?;
    for _ in 0..200 {
        if (hi - lo).abs() <= 1e-12 * hi.abs().max(lo.abs()) {
            break;
        }
        let mid = 0.5 * (lo + hi);
        let fm = f(mid)?;
        if fm == 0.0 {
            return Ok(mid);
        }
        if fm.signum() == flo.signum() {
            lo = mid;
            flo = fm;
        } else {
            hi = mid;
        }
    }
    Ok(0.5 * (lo + hi))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bisection_pins_a_sign_change() {
        let r = bisect(|x| Ok(x * x - 2.0), 0.0, 2.0).unwrap();
        assert!((r - 2f64.sqrt()).abs() < 1e-11, "{r}");
    }

    #[test]
    fn the_paper_ring_resonates_first_in_n_6_just_past_critical() {
        let model = crate::cli::reproduce::preset_model();
        let study = Study::new(&model).unwrap();
        let r = resonances(&study, 3100.0, 400).unwrap();
        assert_eq!(r.iter().map(|r| r.n).collect::<Vec<_>>(), [6, 7]);
        assert!(r[0].rpm > study.critical_rpm && r[0].rpm < 3040.0, "{r:?}");
        let c = study.coefficients(r[0].rpm, -1.0).unwrap();
        assert!(
            c.modal_stiffness(6.0).abs() < 1e-6 * c.a2,
            "D(6) vanishes there"
        );
    }
}

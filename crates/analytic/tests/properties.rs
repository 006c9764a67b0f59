//! Property tests across sweeps of speed, stiffness, thickness and load: the closed form and the
//! series agree, Eq. 15 meets its conditions, and out-of-regime inputs give errors, not NaN.

mod common;

use analytic::{Eq15, LoadSide as Side, RingClosed, RingSeries};
use common::{jet_scale, ode6_residual};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;
use shell::{critical_wbar2, Coefficients, Groups, Regime};
use std::f64::consts::PI;

/// `(alpha^2, kbar, P*)` log-uniform over thin to moderately thick rings, soft to stiff
/// foundations, and loads of either sign.
fn ring() -> impl Strategy<Value = (f64, f64, f64)> {
    (-6.0f64..-3.0, -3.0f64..0.5, -20.0f64..20.0)
        .prop_map(|(la, lk, p)| (10f64.powf(la), 10f64.powf(lk), p))
}

/// Subcritical groups: `wbar^2` a fraction `f` of the critical value.
fn subcritical(alpha2: f64, kbar: f64, pstar: f64, f: f64) -> Option<Groups> {
    let g = Groups::new(alpha2, 1e-9, kbar, pstar).ok()?;
    let wc = critical_wbar2(&g).ok()?;
    g.with_wbar2(f * wc).ok()
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 128,
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(
            "tests/proptest-regressions/properties.txt",
        ))),
        ..ProptestConfig::default()
    })]

    #[test]
    fn closed_form_and_series_agree((alpha2, kbar, pstar) in ring(), f in 0.001f64..0.97) {
        let g = subcritical(alpha2, kbar, pstar, f);
        prop_assume!(g.is_some());
        let c = Coefficients::new(&g.unwrap());
        let closed = RingClosed::new(&c).unwrap();
        let series = RingSeries::with_relative_tolerance(&c, 1e-14).unwrap();
        let angles: Vec<f64> = (0..=24).map(|k| PI * (k as f64 / 12.0 - 1.0)).collect();
        let zs = angles.iter().map(|t| closed.z(*t).abs()).fold(0.0, f64::max);
        let ps = angles.iter().map(|t| closed.psi(*t).abs()).fold(0.0, f64::max);
        for t in angles {
            let (z, psi) = series.z_psi(t);
            prop_assert!((z - closed.z(t)).abs() <= 1e-12 * zs, "z at {}: {} vs {}", t, z, closed.z(t));
            prop_assert!((psi - closed.psi(t)).abs() <= 1e-12 * ps, "psi at {}: {} vs {}", t, psi, closed.psi(t));
        }
    }

    #[test]
    fn eq15_meets_its_conditions((alpha2, kbar, pstar) in ring(), f in 0.001f64..0.97) {
        let g = subcritical(alpha2, kbar, pstar, f);
        prop_assume!(g.is_some());
        let c = Coefficients::new(&g.unwrap());
        let e = match Eq15::new(&c) {
            Ok(e) => e,
            // sin(pi b1) = 0 is a genuine resonance of Eq. 15; anything else is a failure.
            Err(analytic::AnalyticError::Resonance { .. }) => return Ok(()),
            Err(err) => return Err(TestCaseError::fail(err.to_string())),
        };
        let scale = jet_scale(|t| e.derivatives(t));
        let (r, l) = (e.derivatives_on(0.0, Side::Right), e.derivatives_on(0.0, Side::Left));
        let want = [0.0, 0.0, 0.0, 2.0 * pstar];
        for k in 0..4 {
            prop_assert!((r[k] - l[k] - want[k]).abs() <= 1e-10 * scale[k], "13a-d, k = {}", k);
        }
        let (p, m) = (e.derivatives(PI), e.derivatives(-PI));
        prop_assert!((p[0] - m[0]).abs() <= 1e-10 * scale[0], "13e");
        prop_assert!((p[1] - m[1]).abs() <= 1e-10 * scale[1], "13f");
        for k in 1..=12 {
            let t = PI * k as f64 / 12.0;
            for t in [t, -t] {
                let (res, s) = ode6_residual(&c, &e.derivatives(t));
                prop_assert!(res.abs() <= 1e-10 * s, "Eq. 6 at {}: {} vs {}", t, res, s);
            }
        }
    }

    #[test]
    fn out_of_regime_gives_errors_not_nan((alpha2, kbar, pstar) in ring(), f in 0.0f64..1.0) {
        // Any speed up to wbar^2 = 0.999: the closed forms refuse every non-subcritical input,
        // and every answer given is finite.
        let g0 = Groups::new(alpha2, 1e-9, kbar, pstar).unwrap();
        let c = Coefficients::new(&g0.with_wbar2(0.999 * f).unwrap());
        let sub = c.regime() == Regime::Subcritical;
        let finite = |v: f64| v.is_finite();
        if let Ok(e) = Eq15::new(&c) {
            prop_assert!(sub);
            prop_assert!((0..=8).all(|k| finite(e.z(PI * k as f64 / 8.0))) && finite(e.closure_gap()));
        }
        if let Ok(r) = RingClosed::new(&c) {
            prop_assert!(sub);
            prop_assert!((0..=8).all(|k| finite(r.z(PI * k as f64 / 8.0)) && finite(r.psi(PI * k as f64 / 8.0))));
        }
        if let Ok(s) = RingSeries::with_relative_tolerance(&c, 1e-12) {
            for k in 0..=8 {
                let (z, psi) = s.z_psi(PI * k as f64 / 8.0);
                prop_assert!(finite(z) && finite(psi));
            }
        }
        // At rest: closed forms refuse, the series answers.
        let c0 = Coefficients::new(&g0.with_wbar2(0.0).unwrap());
        prop_assert!(Eq15::new(&c0).is_err() && RingClosed::new(&c0).is_err());
        let s0 = RingSeries::with_relative_tolerance(&c0, 1e-14).unwrap();
        prop_assert!(s0.z(0.0).is_finite() && s0.psi(1.0).is_finite());
    }
}

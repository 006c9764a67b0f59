//! Property sweeps over speed, foundation stiffness, thickness and load: the collocation routes
//! against the closed forms, measured as `max_theta |z_a - z_b| / max_theta |z_b|` over 257
//! angles (`colloc-dodge` vs `eq15` to 1e-9; the complete-ring routes vs `ring-closed` to 1e-10).
//! Speeds are a fraction of the critical speed of each ring (`shell::critical_wbar2`), where the
//! closed forms apply. Regressions are kept in `tests/proptest-regressions/`.

mod colloc_support;

use colloc_support::*;
use formulations::{Geometry, Route};
use proptest::prelude::*;
use shell::{critical_wbar2, Groups};

/// A subcritical case: `alpha^2` in `[1e-5, 1e-4]`, `kbar` log-uniform in `[0.01, 4]`, speed
/// a fraction `[0.01, 0.7]` of the critical `wbar^2`, `|P*|` in `[0.1, 10]` of either sign.
fn case() -> impl Strategy<Value = (f64, f64, f64, f64)> {
    (
        1e-5f64..1e-4,
        (0.01f64).ln()..(4.0f64).ln(),
        0.01f64..0.7,
        0.1f64..10.0,
        any::<bool>(),
    )
        .prop_map(|(alpha2, ln_kbar, fraction, load, inward)| {
            let kbar = ln_kbar.exp();
            let probe = Groups::new(alpha2, 0.0, kbar, 1.0).unwrap();
            let wbar2 = fraction * critical_wbar2(&probe).expect("subcritical above rest");
            (alpha2, wbar2, kbar, if inward { -load } else { load })
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    #[test]
    fn colloc_dodge_agrees_with_eq15((alpha2, wbar2, kbar, pstar) in case()) {
        let c = coefficients(alpha2, wbar2, kbar, pstar);
        let t = thetas();
        let s = solve(&c, Route::DodgeClosure, Geometry::TwoRegion);
        let rel = relative_max(&z_of(&s, &t), &eq15(&c, &t));
        prop_assert!(rel < DODGE_AGREEMENT, "colloc-dodge vs eq15: {:e}", rel);
    }

    #[test]
    fn complete_ring_routes_agree_with_ring_closed((alpha2, wbar2, kbar, pstar) in case()) {
        let c = coefficients(alpha2, wbar2, kbar, pstar);
        let t = thetas();
        let (closed, _) = ring_closed(&c, &t);
        for (route, geometry) in RING_ROUTES {
            let s = solve(&c, route, geometry);
            let rel = relative_max(&z_of(&s, &t), &closed);
            prop_assert!(rel < RING_AGREEMENT, "{:?} {:?} vs ring-closed: {:e}", route, geometry, rel);
        }
    }
}

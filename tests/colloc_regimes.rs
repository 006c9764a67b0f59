//! The collocation routes where the model changes character: at rest, past the critical speed,
//! at a modal resonance; and the conditioning of the two ways of stating the Dodge closure.

mod colloc_support;

use bvp::{Domain, Problem, SolverOptions};
use colloc_support::*;
use shell::formulations::{
    deflection_scale, dodge, eq6_scale, solve_route, Eq6, FormulationError, Geometry, Modes, Route,
    RouteOptions,
};
use shell::{critical_wbar2, Coefficients, Groups, Load, Model, Ring, Speed};
use std::f64::consts::PI;

fn paper(rpm: f64) -> Groups {
    Model::new(
        Ring::dodge1965(),
        Speed::from_rpm(rpm).unwrap(),
        Load::from_lb(-1.0).unwrap(),
    )
    .groups()
    .unwrap()
}

#[test]
fn at_rest_eq6_routes_refuse_and_point_to_the_coupled_route() {
    let c = Coefficients::new(&paper(0.0));
    for (route, geometry) in [
        (Route::DodgeClosure, Geometry::TwoRegion),
        (Route::CompleteRing, Geometry::TwoRegion),
        (Route::CompleteRing, Geometry::HalfRing),
    ] {
        let e = solve_route(&c, route, geometry, &RouteOptions::default()).unwrap_err();
        assert!(matches!(e, FormulationError::Static { .. }), "{e:?}");
        assert!(e.to_string().contains("colloc-coupled"), "{e}");
    }
}

#[test]
fn at_rest_the_coupled_route_matches_the_series() {
    let c = Coefficients::new(&paper(0.0));
    let t = thetas();
    let (z, psi) = ring_series(&c, &t);
    for geometry in [Geometry::TwoRegion, Geometry::HalfRing] {
        let s = solve(&c, Route::Coupled, geometry);
        let rel = relative_max(&z_of(&s, &t), &z);
        assert!(rel < RING_AGREEMENT, "{geometry:?}: z {rel:e}");
        let rel = relative_max(&psi_of(&s, &t), &psi);
        assert!(rel < RING_AGREEMENT, "{geometry:?}: psi {rel:e}");
        assert!(s.closure_gap().abs() < 1e-10 && s.psi_jump().abs() < 1e-12);
    }
}

#[test]
fn past_the_critical_speed_the_dodge_closure_refuses_and_the_ring_routes_solve() {
    let crit = critical_wbar2(&paper(400.0)).unwrap();
    // 3050 rpm: past the critical speed (3031 rpm), between the n = 6 and n = 7 resonances.
    let g = paper(3050.0);
    assert!(g.wbar2() > crit);
    let c = Coefficients::new(&g);
    let e = solve_route(
        &c,
        Route::DodgeClosure,
        Geometry::TwoRegion,
        &RouteOptions::default(),
    )
    .unwrap_err();
    assert!(
        matches!(e, FormulationError::NotSubcritical { .. }),
        "{e:?}"
    );
    let t = thetas();
    let (z, _) = ring_series(&c, &t);
    for (route, geometry) in RING_ROUTES {
        let s = solve(&c, route, geometry);
        let rel = relative_max(&z_of(&s, &t), &z);
        assert!(rel < RING_AGREEMENT, "{route:?} {geometry:?}: {rel:e}");
        assert!(s.diagnostics().condition_estimate.is_finite());
    }
}

/// The `wbar^2` of the paper's model where `D(6) = 0` (about 3035 rpm), by bisection.
fn resonance_wbar2() -> f64 {
    let base = paper(3000.0);
    let d = |w2: f64| Coefficients::new(&base.with_wbar2(w2).unwrap()).modal_stiffness(6.0);
    let crit = critical_wbar2(&base).unwrap();
    let (mut lo, mut hi) = (crit, 1.2 * crit);
    assert!(d(lo) > 0.0 && d(hi) < 0.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if d(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

#[test]
fn at_a_modal_resonance_every_route_gives_a_typed_error() {
    let w2 = resonance_wbar2();
    let c = Coefficients::new(&paper(3000.0).with_wbar2(w2).unwrap());
    for (route, geometry) in RING_ROUTES {
        match solve_route(&c, route, geometry, &RouteOptions::default()) {
            Err(FormulationError::Resonance { nearest_mode, .. }) => assert_eq!(nearest_mode, 6),
            Err(FormulationError::Singular { nearest_mode, .. }) => assert_eq!(nearest_mode, 6),
            other => panic!("{route:?} {geometry:?}: expected a resonance error, got {other:?}"),
        }
    }
}

#[test]
fn near_a_modal_resonance_the_answer_carries_its_conditioning() {
    // 1e-4 of wbar^2 away from D(6) = 0: a large but finite response.
    let w2 = resonance_wbar2() * (1.0 + 1e-4);
    let c = Coefficients::new(&paper(3000.0).with_wbar2(w2).unwrap());
    let t = thetas();
    let (z, _) = ring_series(&c, &t);
    let far = solve(
        &Coefficients::new(&paper(400.0)),
        Route::CompleteRing,
        Geometry::HalfRing,
    );
    for (route, geometry) in RING_ROUTES {
        let opts = RouteOptions {
            tol: TEST_TOL,
            ..RouteOptions::default()
        };
        let s = match solve_route(&c, route, geometry, &opts) {
            Ok(s) => s,
            // The coupled form's rounding floor near the resonance lies above 1e-11 (its answers
            // there were measured 2e-11 to 4e-11 off the series): refused, with the floor.
            Err(FormulationError::Solver {
                source: bvp::BvpError::Unattainable { .. },
                ..
            }) if route == Route::Coupled => continue,
            Err(e) => panic!("{route:?} {geometry:?}: {e}"),
        };
        let r = s.report(&t, None);
        assert_eq!(r.nearest_mode, 6);
        assert!(r.relative_modal_stiffness.abs() < 1e-4);
        assert!(r.z.iter().chain(&r.psi).all(|v| v.is_finite()));
        let rel = relative_max(&r.z, &z);
        assert!(rel < RING_AGREEMENT, "{route:?} {geometry:?}: {rel:e}");
        assert!(s.diagnostics().condition_estimate > far.diagnostics().condition_estimate);
    }
    // Closer still, the condition estimate grows with 1/D(6) (at 1e-8 of the resonance the
    // rounding floor is above 1e-8 relative: solved at 1e-6).
    let conds: Vec<f64> = [1e-4, 1e-6, 1e-8]
        .iter()
        .map(|d| {
            let c = Coefficients::new(
                &paper(3000.0)
                    .with_wbar2(resonance_wbar2() * (1.0 + d))
                    .unwrap(),
            );
            let opts = RouteOptions::with_tolerance(1e-6).unwrap();
            let s = solve_route(&c, Route::CompleteRing, Geometry::HalfRing, &opts)
                .unwrap_or_else(|e| panic!("{d:e}: {e}"));
            s.diagnostics().condition_estimate
        })
        .collect();
    assert!(conds[2] > 10.0 * conds[0], "{conds:?}");
}

#[test]
fn dodge_closure_at_the_load_is_ill_conditioned_and_at_the_far_ends_is_not() {
    // Both state the same twelve conditions (a mode's coefficient is zero at 0+ iff at pi-);
    // imposing the growing modes' conditions at the load costs a factor ~ e^{2 a2 pi}.
    let c = Coefficients::new(&paper(400.0));
    let m = Modes::new(&c).unwrap();
    let l = eq6_scale(&c);
    let opts = RouteOptions::default().solver_options(&c, Route::DodgeClosure);
    let cond = |bc| {
        let domain = Domain::new(vec![-PI * l, 0.0, PI * l]).unwrap();
        let p = Problem::new(Eq6::with_scale(&c, l), bc, domain).unwrap();
        // One pass on a fixed mesh, fine enough for a loose tolerance.
        let o = SolverOptions {
            atol: 1e-3,
            rtol: 1e-3,
            initial_intervals: 32,
            max_mesh_iterations: 1,
            ..opts.clone()
        };
        match bvp::solve(&p, &o) {
            Ok(s) => s.diagnostics().condition_estimate,
            Err(bvp::BvpError::MeshLimit { .. }) => f64::INFINITY,
            Err(e) => panic!("{e}"),
        }
    };
    let far = cond(dodge::conditions(&c, &m, l));
    let near = cond(dodge::conditions_at_load(&c, &m, l));
    assert!(
        near > 1e3 * far,
        "at the load {near:e}, at the far ends {far:e}"
    );
}

#[test]
fn options_out_of_range_are_typed_errors() {
    let c = Coefficients::new(&paper(400.0));
    for (tol, k) in [(0.0, 6), (f64::NAN, 6), (1e-10, 0), (1e-10, 8), (2.0, 6)] {
        let o = RouteOptions {
            tol,
            k,
            ..RouteOptions::default()
        };
        let e = solve_route(&c, Route::CompleteRing, Geometry::HalfRing, &o).unwrap_err();
        assert!(matches!(e, FormulationError::InvalidOption { .. }), "{e:?}");
    }
    let e = solve_route(
        &c,
        Route::DodgeClosure,
        Geometry::HalfRing,
        &RouteOptions::default(),
    );
    assert!(matches!(
        e,
        Err(FormulationError::UnsupportedGeometry { .. })
    ));
}

#[test]
fn tolerance_and_k_are_honoured() {
    // Looser tolerances give coarser meshes and still meet them against the closed form.
    let c = Coefficients::new(&paper(400.0));
    let t = thetas();
    let (z, _) = ring_closed(&c, &t);
    let mut last = usize::MAX;
    // Tolerances down to 1e-11; below that the Eq. 6 half ring meets its rounding floor (about
    // 1e-12 of max |z|), which the error estimate cannot see.
    for tol in [1e-11, 1e-10, 1e-8, 1e-6] {
        for k in [4, 5, 6, 7] {
            let o = RouteOptions {
                tol,
                k,
                ..RouteOptions::default()
            };
            let s = solve_route(&c, Route::CompleteRing, Geometry::HalfRing, &o).unwrap();
            // The solver's contract, pointwise: |error| <= atol + rtol |z| with
            // atol = tol * deflection_scale (RouteOptions::solver_options).
            let scale = deflection_scale(&c);
            for (a, b) in z_of(&s, &t).iter().zip(&z) {
                let err = (a - b).abs();
                assert!(
                    err <= tol * (scale + b.abs()),
                    "tol {tol:e} k {k}: error {err:e} at z = {b:e}; {:?}",
                    s.diagnostics()
                );
            }
            assert_eq!(s.diagnostics().k, k);
        }
        let s = solve_route(
            &c,
            Route::Coupled,
            Geometry::HalfRing,
            &RouteOptions::with_tolerance(tol).unwrap(),
        )
        .unwrap();
        assert!(s.diagnostics().intervals <= last);
        last = s.diagnostics().intervals;
    }
}

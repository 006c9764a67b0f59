//! The collocation routes where the model changes character: at rest, past the critical speed,
//! at a modal resonance; and the conditioning of the two ways of stating the Dodge closure.

mod colloc_support;

use colloc_support::*;
use formulations::{
    deflection_scale, solve, CollocationOptions, Formulation, FormulationError, Geometry,
};
use ringstiff::methods::{solve_method, Method, MethodError, MethodOptions};
use shell::{critical_wbar2, Coefficients, Groups, Load, Model, Ring, Speed};

/// The default options on `geometry`.
fn on(geometry: Geometry) -> CollocationOptions {
    CollocationOptions::DEFAULT.on(geometry)
}

/// The formulation of a collocation method.
fn form(m: Method) -> Formulation {
    Formulation::of(m).expect("a collocation method")
}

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
fn at_rest_the_coupled_route_matches_the_series() {
    let c = Coefficients::new(&paper(0.0));
    let t = thetas();
    let (z, psi) = ring_series(&c, &t);
    for geometry in [Geometry::TwoRegion, Geometry::HalfRing] {
        let s = collocation(&c, Method::CollocCoupled, geometry);
        let rel = agreement(&z_of(&s, &t), &z);
        assert!(rel < RING_AGREEMENT, "{geometry:?}: z {rel:e}");
        let rel = agreement(&psi_of(&s, &t), &psi);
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
    let e = solve(&c, Formulation::DodgeClosure, &on(Geometry::TwoRegion)).unwrap_err();
    assert!(
        matches!(e, FormulationError::NotSubcritical { .. }),
        "{e:?}"
    );
    let t = thetas();
    let (z, _) = ring_series(&c, &t);
    for (route, geometry) in ring_collocation() {
        let s = collocation(&c, route, geometry);
        let rel = agreement(&z_of(&s, &t), &z);
        assert!(rel < RING_AGREEMENT, "{route:?} {geometry:?}: {rel:e}");
        assert!(s.solver_diagnostics().condition_estimate.is_finite());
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
    for (route, geometry) in ring_collocation() {
        match solve(&c, form(route), &on(geometry)) {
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
    let far = collocation(
        &Coefficients::new(&paper(400.0)),
        Method::CollocRing,
        Geometry::HalfRing,
    );
    for (route, geometry) in ring_collocation() {
        let f = Formulation::of(route).expect("a collocation method");
        let s = match formulations::solve(&c, f, &options(geometry).collocation) {
            Ok(s) => s,
            // The coupled form's rounding floor near the resonance lies above 1e-11 (its answers
            // there were measured 2e-11 to 4e-11 off the series): refused, with the floor.
            Err(FormulationError::Solver {
                source: bvp::BvpError::Unattainable { .. },
                ..
            }) if route == Method::CollocCoupled => continue,
            Err(e) => panic!("{route:?} {geometry:?}: {e}"),
        };
        let d = s.diagnostics();
        assert_eq!(d.nearest_mode, 6);
        assert!(d.relative_modal_stiffness.abs() < 1e-4);
        let (zs, psis) = (z_of(&s, &t), psi_of(&s, &t));
        assert!(zs.iter().chain(&psis).all(|v| v.is_finite()));
        let rel = agreement(&zs, &z);
        assert!(rel < RING_AGREEMENT, "{route:?} {geometry:?}: {rel:e}");
        assert!(
            s.solver_diagnostics().condition_estimate > far.solver_diagnostics().condition_estimate
        );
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
            let o = CollocationOptions {
                tol: 1e-6,
                ..on(Geometry::HalfRing)
            };
            let s =
                solve(&c, Formulation::CompleteRing, &o).unwrap_or_else(|e| panic!("{d:e}: {e}"));
            s.solver_diagnostics().condition_estimate
        })
        .collect();
    assert!(conds[2] > 10.0 * conds[0], "{conds:?}");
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
            let o = CollocationOptions {
                tol,
                k,
                ..on(Geometry::HalfRing)
            };
            let s = solve(&c, Formulation::CompleteRing, &o).unwrap();
            // The solver's contract, pointwise: |error| <= atol + rtol |z| with
            // atol = tol * deflection_scale (CollocationOptions::solver_options).
            let scale = deflection_scale(&c);
            for (a, b) in z_of(&s, &t).iter().zip(&z) {
                let err = (a - b).abs();
                assert!(
                    err <= tol * (scale + b.abs()),
                    "tol {tol:e} k {k}: error {err:e} at z = {b:e}; {:?}",
                    s.solver_diagnostics()
                );
            }
            assert_eq!(s.solver_diagnostics().k, k);
        }
        let s = solve(
            &c,
            Formulation::Coupled,
            &CollocationOptions::with_tolerance(tol)
                .unwrap()
                .on(Geometry::HalfRing),
        )
        .unwrap();
        assert!(s.solver_diagnostics().intervals <= last);
        last = s.solver_diagnostics().intervals;
    }
}

/// Every method on one set of coefficients: either a finite answer or its typed error, never a
/// NaN or a panic (property 5 of issue 8).
fn every_method(c: &Coefficients) -> Vec<(Method, Geometry, Result<(), MethodError>)> {
    let mut out = Vec::new();
    for (m, geometry) in variants() {
        let opts = MethodOptions {
            collocation: on(geometry),
            ..MethodOptions::DEFAULT
        };
        let r = solve_method(m, c, &opts).map(|s| {
            let r = s.response();
            for t in dense_angles() {
                assert!(
                    r.z(t).is_finite() && r.psi(t).is_finite(),
                    "{m} {geometry:?} at {t}"
                );
            }
            assert!(r.closure_gap().is_finite());
        });
        if let Err(e) = &r {
            let text = e.to_string();
            assert!(
                !text.contains("NaN") && text.starts_with(m.name()),
                "{m}: {text}"
            );
        }
        out.push((m, geometry, r));
    }
    out
}

fn refused_not_subcritical(e: &Result<(), MethodError>) -> bool {
    matches!(
        e,
        Err(MethodError::Analytic(
            analytic::AnalyticError::NotSubcritical { .. }
        )) | Err(MethodError::Formulation(
            FormulationError::NotSubcritical { .. }
        ))
    )
}

#[test]
fn thick_rings_past_critical_where_the_discriminant_is_negative_again_are_supercritical() {
    // alpha^2 = 1e-3, kbar = 1: the first critical wbar^2 is about 0.065; the discriminant of
    // the cubic turns negative again past about 0.588 (docs/MATH.md section 3.2).
    let g = Groups::new(1e-3, 0.7, 1.0, -1.0).unwrap();
    let c = Coefficients::new(&g);
    let wc = g.critical_wbar2().unwrap();
    assert!((wc - 0.065).abs() < 0.001, "{wc}");
    assert!(c.discriminant() < 0.0, "the discriminant is negative again");
    assert_eq!(c.regime(), shell::Regime::Supercritical);
    for (m, geometry, r) in every_method(&c) {
        if matches!(m, Method::Eq15 | Method::CollocDodge | Method::RingClosed) {
            assert!(refused_not_subcritical(&r), "{m} {geometry:?}: {r:?}");
        }
    }
    // A ring with no critical speed below the membrane speed gets its typed error.
    let g = Groups::new(3e-2, 0.1, 30.0, -1.0).unwrap();
    assert!(matches!(
        g.critical_wbar2(),
        Err(shell::ModelError::NoCriticalSpeed { .. })
    ));
}

#[test]
fn at_the_critical_speed_the_subcritical_methods_refuse() {
    for (alpha2, kbar) in [(3.121e-5, 0.04146), (1e-4, 0.1), (1e-3, 1.0), (1e-6, 1e-4)] {
        let g = Groups::new(alpha2, 0.0, kbar, -1.0).unwrap();
        let wc = g.critical_wbar2().unwrap();
        let c = Coefficients::new(&g.with_wbar2(wc).unwrap());
        assert_eq!(c.regime(), shell::Regime::Supercritical);
        for (m, geometry, r) in every_method(&c) {
            if matches!(m, Method::Eq15 | Method::CollocDodge | Method::RingClosed) {
                assert!(refused_not_subcritical(&r), "{m} {geometry:?}: {r:?}");
            }
        }
        // Just below it they apply.
        let below = Coefficients::new(&g.with_wbar2(wc * (1.0 - 1e-6)).unwrap());
        assert!(analytic::Eq15::new(&below).is_ok());
    }
}

#[test]
fn near_and_at_rest_every_method_answers_or_refuses_cleanly() {
    for (alpha2, kbar) in [(3.121e-5, 0.04146), (1e-6, 1e-5), (1e-3, 100.0)] {
        for wbar2 in [0.0, 1e-14, 1e-10] {
            let c = Coefficients::new(&Groups::new(alpha2, wbar2, kbar, 1.0).unwrap());
            for (m, geometry, r) in every_method(&c) {
                if wbar2 == 0.0 && m != Method::RingSeries && m != Method::CollocCoupled {
                    assert!(r.is_err(), "{m} {geometry:?} at rest");
                }
                // The coupled route answers at rest, except on a very thin ring on a very soft
                // foundation, whose rounding floor lies above the tests' tolerance: there it
                // refuses with the attainable accuracy.
                if m == Method::CollocCoupled && wbar2 == 0.0 {
                    let floor_too_high = matches!(
                        &r,
                        Err(MethodError::Formulation(FormulationError::Solver {
                            source: bvp::BvpError::Unattainable { .. },
                            ..
                        }))
                    );
                    let soft_thin = alpha2 < 1e-5;
                    assert!(
                        r.is_ok() || (soft_thin && floor_too_high),
                        "{m} {geometry:?} at rest: {r:?}"
                    );
                }
            }
        }
    }
}

#[test]
fn at_resonances_past_critical_the_ring_methods_give_typed_errors() {
    // D(n) = 0 for n = 5..8 on the paper's ring, by bisection past the critical speed.
    let base = paper(3000.0);
    let crit = critical_wbar2(&base).unwrap();
    let mut tested = 0;
    for n in [5.0, 6.0, 7.0] {
        let d = |w2: f64| Coefficients::new(&base.with_wbar2(w2).unwrap()).modal_stiffness(n);
        let (mut lo, mut hi) = (crit, 2.0 * crit);
        if d(lo).signum() == d(hi).signum() {
            continue;
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if d(mid).signum() == d(lo).signum() {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let c = Coefficients::new(&base.with_wbar2(lo).unwrap());
        tested += 1;
        for (m, geometry, r) in every_method(&c) {
            if m.is_collocation() && !m.is_dodge_closure() {
                assert!(
                    matches!(
                        r,
                        Err(MethodError::Formulation(
                            FormulationError::Resonance { .. } | FormulationError::Singular { .. }
                        ))
                    ),
                    "n = {n}: {m} {geometry:?}: {r:?}"
                );
            }
        }
    }
    assert!(tested >= 2, "resonances found: {tested}");
}

#[test]
fn a_tolerance_below_the_rounding_floor_is_refused_before_the_mesh_limit() {
    // Eq. 6 on two regions at k = 4, tol 1e-12 (atol 5e-15 near the zeros of z): mesh
    // selection stalls at about the tolerance while the rounding floor is several times above
    // it. The solve must end with the floor, not run to the 20 000-subinterval limit.
    let c = Coefficients::new(&paper(400.0));
    let opts = CollocationOptions {
        tol: 1e-12,
        k: 4,
        ..on(Geometry::TwoRegion)
    };
    match solve(&c, form(Method::CollocRing), &opts) {
        Err(FormulationError::Solver {
            source:
                bvp::BvpError::Unattainable {
                    requested,
                    attainable,
                    intervals,
                    ..
                },
            ..
        }) => {
            assert!(
                attainable > requested,
                "{attainable:e} against {requested:e}"
            );
            assert!(intervals < 5000, "refused only on {intervals} subintervals");
        }
        other => panic!("expected Unattainable, got {other:?}"),
    }
}

//! The collocation formulations on their own (no closed form in sight: this crate and
//! `analytic` are peers): regimes and options that must be refused, the conditioning of the two
//! statements of the Dodge closure, the six jumps, and accuracy against the 40-digit dense
//! off-mesh reference of the complete ring (`data/reference/dodge-public-dense.json`).

use bvp::{Domain, Problem, SolverOptions};
use formulations::{
    dodge, eq6_scale, solve, CollocationOptions, Eq6, Formulation, FormulationError, Geometry,
    Modes,
};
use shell::{
    agreement, Coefficients, Groups, Load, LoadSide, Method, Model, Response, Ring, Speed,
};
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

fn on(geometry: Geometry) -> CollocationOptions {
    CollocationOptions::DEFAULT.on(geometry)
}

fn form(m: Method) -> Formulation {
    Formulation::of(m).expect("a collocation method")
}

#[test]
fn the_dense_reference_is_met_off_the_mesh_by_every_complete_ring_form() {
    let opts = CollocationOptions {
        tol: 1e-11,
        ..CollocationOptions::DEFAULT
    };
    for case in shell::reference::dense_cases().expect("the dense reference") {
        let c = Coefficients::new(&case.groups);
        for f in [Formulation::CompleteRing, Formulation::Coupled] {
            for geometry in [Geometry::TwoRegion, Geometry::HalfRing] {
                let s = solve(&c, f, &opts.on(geometry)).unwrap();
                // The reference angles pi i / 997 are not mesh points (apart from 0 and pi).
                let mesh = s.mesh_angles();
                let off: Vec<usize> = (1..case.theta.len() - 1)
                    .filter(|&i| mesh.iter().all(|m| (case.theta[i] - m.abs()).abs() > 1e-9))
                    .collect();
                assert!(off.len() > 990, "{}", off.len());
                let t: Vec<f64> = off.iter().map(|&i| case.theta[i]).collect();
                let z: Vec<f64> = t.iter().map(|&x| s.z(x)).collect();
                let want: Vec<f64> = off.iter().map(|&i| case.z[i]).collect();
                let rel = agreement(&z, &want);
                assert!(rel < 1e-10, "{f:?} {geometry:?}: z {rel:e}");
                let psi: Vec<f64> = t.iter().map(|&x| s.psi(x)).collect();
                let want: Vec<f64> = off.iter().map(|&i| case.psi[i]).collect();
                let rel = agreement(&psi, &want);
                assert!(rel < 1e-9, "{f:?} {geometry:?}: psi {rel:e}");
            }
        }
    }
}

#[test]
fn the_complete_ring_meets_all_six_jumps() {
    let c = Coefficients::new(&paper(400.0));
    let s = solve(&c, Formulation::CompleteRing, &on(Geometry::TwoRegion)).unwrap();
    let p = c.pstar;
    let expected = [0.0, 0.0, 0.0, 2.0 * p, 0.0, -2.0 * c.a1 * p];
    for (k, e) in expected.iter().enumerate() {
        let jump = s.z_derivative_on(0.0, k, LoadSide::Right).unwrap()
            - s.z_derivative_on(0.0, k, LoadSide::Left).unwrap();
        assert!(
            (jump - e).abs() < 1e-8 * (1.0 + e.abs()),
            "[z^({k})] = {jump}"
        );
    }
    assert!(s.closure_gap().abs() < 1e-10 && s.psi_jump().abs() < 1e-10);
}

#[test]
fn at_rest_eq6_routes_refuse_and_point_to_the_coupled_route() {
    let c = Coefficients::new(&paper(0.0));
    for (route, geometry) in [
        (Method::CollocDodge, Geometry::TwoRegion),
        (Method::CollocRing, Geometry::TwoRegion),
        (Method::CollocRing, Geometry::HalfRing),
    ] {
        let e = solve(&c, form(route), &on(geometry)).unwrap_err();
        assert!(matches!(e, FormulationError::Static { .. }), "{e:?}");
        assert!(e.to_string().contains("colloc-coupled"), "{e}");
    }
}

#[test]
fn dodge_closure_at_the_load_is_ill_conditioned_and_at_the_far_ends_is_not() {
    // Both state the same twelve conditions (a mode's coefficient is zero at 0+ iff at pi-);
    // imposing the growing modes' conditions at the load costs a factor ~ e^{2 a2 pi}.
    let c = Coefficients::new(&paper(400.0));
    let m = Modes::new(&c).unwrap();
    let l = eq6_scale(&c);
    let opts = CollocationOptions::DEFAULT.solver_options(&c, Formulation::DodgeClosure);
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
        let o = CollocationOptions {
            tol,
            k,
            ..on(Geometry::HalfRing)
        };
        let e = solve(&c, Formulation::CompleteRing, &o).unwrap_err();
        assert!(matches!(e, FormulationError::InvalidOption { .. }), "{e:?}");
    }
    let e = solve(&c, Formulation::DodgeClosure, &on(Geometry::HalfRing));
    assert!(matches!(
        e,
        Err(FormulationError::UnsupportedGeometry { .. })
    ));
}

/// The nearest resonance divides by `A2` once; it is the mode that scanning every `D(n) / A2`
/// finds, with the same value, from rest to past the critical speed and the resonances.
#[test]
fn the_nearest_resonance_is_the_scan_of_every_relative_modal_stiffness() {
    let stiff = |rpm: f64, foundation_lb_in3: f64| {
        let mut ip = Ring::dodge1965().inch_pound();
        ip.foundation_lb_in3 = foundation_lb_in3;
        let ring = Ring::from_inch_pound(&ip).unwrap();
        let load = Load::from_lb(-1.0).unwrap();
        Model::new(ring, Speed::from_rpm(rpm).unwrap(), load)
            .groups()
            .unwrap()
    };
    for step in 0..=360 {
        let rpm = 60.0 * (step % 121) as f64;
        let groups = match step / 121 {
            0 => paper(rpm),
            1 => stiff(rpm, 2.7),
            _ => stiff(rpm, 270.0),
        };
        let c = Coefficients::new(&groups);
        let scan = (0..=256u32)
            .map(|n| (n, c.modal_stiffness(f64::from(n)) / c.a2))
            .filter(|(_, d)| d.is_finite())
            .min_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
            .unwrap();
        assert_eq!(formulations::nearest_resonance(&c), scan, "{rpm} rpm");
    }
}

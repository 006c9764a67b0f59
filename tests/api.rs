//! The facade (`ringstiff::api`) gives the numbers the command line prints, for every method
//! and `auto`, in every regime.

mod cli_support;

use cli_support::json;
use ringstiff::api::{auto_method, stiffness, stiffness_with, ApiError, MethodChoice};
use ringstiff::methods::MethodOptions;
use shell::{Load, Method, Model, Regime, Ring, Speed};

fn model(rpm: f64, lb: f64) -> Model {
    Model::new(
        Ring::dodge1965(),
        Speed::from_rpm(rpm).unwrap(),
        Load::from_lb(lb).unwrap(),
    )
}

#[test]
fn the_facade_gives_the_numbers_solve_prints_for_every_method() {
    let m = model(400.0, -1.0);
    for method in Method::ALL {
        let k = stiffness(&m, method).unwrap();
        let v = json(&["solve", "--method", method.name(), "--json"]);
        let p = &v["physical"];
        assert_eq!(
            p["dynamic_stiffness_lb_per_in"].as_f64().unwrap(),
            k.lb_per_in,
            "{method}"
        );
        assert_eq!(
            p["dynamic_stiffness_n_per_m"].as_f64().unwrap(),
            k.n_per_m,
            "{method}"
        );
        assert_eq!(
            p["load_point_deflection_in"].as_f64().unwrap(),
            k.load_point_deflection_in,
            "{method}"
        );
        assert_eq!(k.method, method);
        assert!(!k.chosen_automatically);
    }
}

#[test]
fn auto_in_every_regime() {
    for (rpm, method, regime) in [
        (0.0, Method::RingSeries, Regime::Static),
        (400.0, Method::RingClosed, Regime::Subcritical),
        (3031.45, Method::RingClosed, Regime::Subcritical),
        (3031.47, Method::RingSeries, Regime::Supercritical),
        (5000.0, Method::RingSeries, Regime::Supercritical),
    ] {
        let m = model(rpm, -1.0);
        assert_eq!(auto_method(&m.groups().unwrap()), method, "{rpm}");
        let k = stiffness(&m, MethodChoice::Auto).unwrap();
        assert_eq!((k.method, k.regime), (method, regime), "{rpm}");
        assert!(k.chosen_automatically);
        assert!(k.lb_per_in.is_finite());
        // the exact methods agree where both apply
        if regime == Regime::Subcritical {
            let s = stiffness(&m, Method::RingSeries).unwrap();
            assert!(
                (s.lb_per_in - k.lb_per_in).abs() < 1e-8 * k.lb_per_in.abs(),
                "{rpm}"
            );
        }
    }
}

#[test]
fn zero_load_gives_the_limit_for_every_method_and_the_same_errors() {
    for method in Method::ALL {
        let k0 = stiffness(&model(400.0, 0.0), method).unwrap();
        let k1 = stiffness(&model(400.0, -3.0), method).unwrap();
        assert!(k0.zero_load_limit && !k1.zero_load_limit);
        assert_eq!(k0.load_point_deflection_in, 0.0);
        assert!(
            (k0.lb_per_in - k1.lb_per_in).abs() < 1e-7 * k1.lb_per_in,
            "{method}: {} vs {}",
            k0.lb_per_in,
            k1.lb_per_in
        );
    }
    // a method outside its regime refuses with its typed error, at zero load too
    let e = stiffness(&model(0.0, 0.0), Method::RingClosed).unwrap_err();
    assert!(matches!(e, ApiError::Method(_)), "{e}");
    assert!(e.to_string().starts_with("ring-closed: Omega = 0"), "{e}");
    // options reach the collocation methods
    let mut o = MethodOptions::DEFAULT;
    o.collocation.tol = 1e-6;
    let loose = stiffness_with(&model(400.0, -1.0), Method::CollocRing, &o).unwrap();
    let exact = stiffness(&model(400.0, -1.0), Method::RingClosed).unwrap();
    assert!((loose.lb_per_in - exact.lb_per_in).abs() < 1e-4 * exact.lb_per_in);
}

#[test]
fn a_bad_model_is_a_typed_error() {
    let mut m = model(400.0, -1.0);
    m.speed = Speed::from_rpm(70_000.0).unwrap(); // wbar^2 > 1
    let e = stiffness(&m, MethodChoice::Auto).unwrap_err();
    assert!(
        matches!(e, ApiError::Model(shell::ModelError::MembraneSpeed { .. })),
        "{e}"
    );
}

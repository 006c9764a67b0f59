//! The reference-data loader: the repository's files load, malformed ones give typed errors.

use shell::reference::{
    dense_cases, load_dense_cases, load_public_cases, public_cases, ReferenceError,
};

fn temp(name: &str, text: &str) -> std::path::PathBuf {
    let p = std::env::temp_dir().join(format!("ringstiff-shell-{}-{name}", std::process::id()));
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn the_repository_reference_loads() {
    let cases = public_cases().unwrap();
    assert_eq!(cases.len(), 2);
    assert!((cases[0].groups.alpha2() - 3.121e-5).abs() < 1e-20);
    assert_eq!(cases[0].theta.len(), cases[0].z_eq15.len());
    let dense = dense_cases().unwrap();
    assert!(dense
        .iter()
        .all(|c| c.theta.len() == 998 && c.z.len() == 998 && c.psi.len() == 998));
}

#[test]
fn malformed_files_are_typed_errors() {
    assert!(matches!(
        load_public_cases("/nonexistent/ringstiff.json"),
        Err(ReferenceError::Io { .. })
    ));
    let p = temp("notjson", "{ not json");
    assert!(matches!(
        load_public_cases(&p),
        Err(ReferenceError::Json { .. })
    ));
    let p = temp("nofield", r#"{"cases": [{"alpha2": "3e-5"}]}"#);
    let e = load_dense_cases(&p).unwrap_err();
    assert!(matches!(e, ReferenceError::Field { case: 0, .. }), "{e}");
    assert!(e.to_string().contains("must be a decimal string"), "{e}");
    let p = temp(
        "badgroups",
        r#"{"cases": [{"alpha2": "-1", "wbar2": "0", "kbar": "1", "pstar": "1",
            "theta": [], "z_complete_ring": [], "psi_complete_ring": []}]}"#,
    );
    let e = load_dense_cases(&p).unwrap_err();
    assert!(matches!(e, ReferenceError::Model { .. }), "{e}");
}

#[test]
fn a_ring_as_thick_as_its_radius_is_refused_in_the_unit_given() {
    use shell::{InchPound, ModelError, Ring};
    let mut p = Ring::dodge1965().inch_pound();
    p.thickness_in = 10.0;
    let e = Ring::from_inch_pound(&p).unwrap_err();
    assert!(matches!(e, ModelError::NotThin { unit: "in", .. }), "{e}");
    assert!(
        e.to_string()
            .starts_with("thickness h = 10 in is not below radius a0 = 3.875 in"),
        "{e}"
    );
    let e = Ring::new(0.1, 0.1, 0.02, 1e9, 1000.0, 1e6).unwrap_err();
    assert!(matches!(e, ModelError::NotThin { unit: "m", .. }), "{e}");
    p.thickness_in = 0.5; // h/a0 = 0.13: accepted (the CLI warns)
    let r = Ring::from_inch_pound(&InchPound { ..p }).unwrap();
    assert!(r.thickness_ratio() > shell::THICK_RING_RATIO);
}

//! The public reference cases (data/reference/dodge-public-cases.json, 40-digit arithmetic)
//! reproduced to 1e-12 relative by every closed form.

mod common;

use analytic::{CubicRoots, Eq15, RingClosed, RingSeries};
use common::{assert_rel, reference_cases};
use shell::Coefficients;

const REL: f64 = 1e-12;

#[test]
fn roots_and_particular_solution_match_reference() {
    for case in reference_cases() {
        let c = Coefficients::new(&case.groups);
        let r = CubicRoots::new(&c, shell::Method::Eq15).unwrap();
        assert_rel("b1", r.b1, case.b1, REL);
        assert_rel("a2", r.a2, case.a2, REL);
        assert_rel("b2", r.b2, case.b2, REL);
        assert_rel("z_p", c.z_particular(), case.z_particular, REL);
    }
}

#[test]
fn eq15_matches_reference() {
    for case in reference_cases() {
        let e = Eq15::new(&Coefficients::new(&case.groups)).unwrap();
        for (t, want) in case.theta.iter().zip(&case.z_eq15) {
            assert_rel(&format!("eq15 z({t})"), e.z(*t), *want, REL);
        }
    }
}

#[test]
fn complete_ring_closed_form_matches_reference() {
    for case in reference_cases() {
        let r = RingClosed::new(&Coefficients::new(&case.groups)).unwrap();
        for (t, want) in case.theta.iter().zip(&case.z_complete_ring) {
            assert_rel(&format!("ring-closed z({t})"), r.z(*t), *want, REL);
        }
    }
}

#[test]
fn complete_ring_series_matches_reference() {
    for case in reference_cases() {
        let s = RingSeries::new(&Coefficients::new(&case.groups), 1e-17).unwrap();
        for (t, want) in case.theta.iter().zip(&case.z_complete_ring) {
            assert_rel(&format!("ring-series z({t})"), s.z(*t), *want, REL);
        }
    }
}

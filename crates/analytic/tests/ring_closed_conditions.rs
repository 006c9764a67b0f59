//! The complete ring in closed form meets all six jump conditions at the load (docs/MATH.md
//! section 4), periodicity of z..z^V at +-pi, Eq. 6 and the coupled Eqs. 5a, to 1e-10 relative.

mod common;

use analytic::{LoadSide as Side, RingClosed};
use common::{assert_close, interior_angles, jet_scale, ode6_residual, paper, paper_speed_sweep};
use std::f64::consts::PI;

const REL: f64 = 1e-10;

fn check(wbar2: f64, pstar: f64) {
    let c = paper(wbar2, pstar);
    let r = RingClosed::new(&c).unwrap();
    let tag = format!("wbar2 = {wbar2:e}, P* = {pstar}");
    let scale = jet_scale(|t| r.derivatives(t));
    let (right, left) = (
        r.derivatives_on(0.0, Side::Right),
        r.derivatives_on(0.0, Side::Left),
    );
    let want = [0.0, 0.0, 0.0, 2.0 * pstar, 0.0, -2.0 * c.a1 * pstar];
    for k in 0..6 {
        assert_close(
            &format!("[z^({k})] ({tag})"),
            right[k] - left[k],
            want[k],
            REL,
            scale[k],
        );
    }
    let (p, m) = (r.derivatives(PI), r.derivatives(-PI));
    for k in 0..6 {
        assert_close(
            &format!("z^({k})(pi) = z^({k})(-pi) ({tag})"),
            p[k],
            m[k],
            REL,
            scale[k],
        );
    }
    for t in interior_angles() {
        let d = r.derivatives(t);
        let (res, s) = ode6_residual(&c, &d);
        assert!(
            res.abs() <= REL * s,
            "Eq. 6 at {t} ({tag}): residual {res:e}, scale {s:e}"
        );
        // Eqs. 5a with the tangential displacement.
        let psi = r.psi_derivatives(t);
        let t1 = [d[4], c.a1 * d[2], c.a2 * d[0], c.a3 * psi[1], -c.a4];
        let t2 = [c.a5 * psi[2], -c.a4 * psi[0], -c.a3 * d[1]];
        for (name, terms) in [("5a(1)", &t1[..]), ("5a(2)", &t2[..])] {
            let res: f64 = terms.iter().sum();
            let s: f64 = terms.iter().map(|x| x.abs()).sum();
            assert!(
                res.abs() <= REL * s,
                "{name} at {t} ({tag}): residual {res:e}, scale {s:e}"
            );
        }
    }
    // psi is continuous with psi' at the load and zero there and at +-pi (docs/MATH.md section 6).
    let (pr, pl) = (
        r.psi_derivatives_on(0.0, Side::Right),
        r.psi_derivatives_on(0.0, Side::Left),
    );
    let pscale = jet_scale(|t| r.psi_derivatives(t));
    for k in 0..4 {
        assert_close(
            &format!("[psi^({k})] ({tag})"),
            pr[k],
            pl[k],
            REL,
            pscale[k],
        );
    }
    assert_close(&format!("psi(pi) ({tag})"), r.psi(PI), 0.0, REL, pscale[0]);
}

#[test]
fn complete_ring_meets_all_conditions_over_speeds_and_loads() {
    for w in paper_speed_sweep() {
        for p in [-1.0, 0.37, -9.0 * 1.638] {
            check(w, p);
        }
    }
}

#[test]
fn complete_ring_closes() {
    for w in paper_speed_sweep() {
        let c = paper(w, -1.638);
        let r = RingClosed::new(&c).unwrap();
        // The gap is a difference of terms of size A2 * integral(z); compare against that.
        let scale = (c.a2 * r.integral_of_z()).abs().max(c.pstar.abs()) / c.a3;
        assert!(
            r.closure_gap().abs() <= 1e-12 * scale,
            "gap {:e} at wbar2 {w:e}",
            r.closure_gap()
        );
    }
}

#[test]
fn complete_ring_integral_of_z_matches_quadrature() {
    for w in [1e-6, 4.068e-5, 2.2e-3] {
        let r = RingClosed::new(&paper(w, -1.0)).unwrap();
        let q = common::quadrature(|t| r.z(t));
        assert_close(
            &format!("integral of z at wbar2 {w:e}"),
            r.integral_of_z(),
            q,
            1e-12,
            q.abs().max(r.z(0.0).abs()),
        );
    }
}

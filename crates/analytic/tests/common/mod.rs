//! Shared helpers for the analytic tests: the reference cases (read by `shell::reference`) and
//! tolerance checks.
#![allow(dead_code)]

use shell::{Coefficients, Groups};

/// The public reference cases, through the project's one loader (`shell::reference`).
pub fn reference_cases() -> Vec<shell::reference::PublicCase> {
    shell::reference::public_cases().expect("reference JSON is in data/reference")
}

/// The paper's ring (alpha^2, kbar) with the given speed group and load.
pub fn paper_groups(wbar2: f64, pstar: f64) -> Groups {
    Groups::new(3.121e-5, wbar2, 0.04146, pstar).expect("valid groups")
}

/// Coefficients of the paper's ring.
pub fn paper(wbar2: f64, pstar: f64) -> Coefficients {
    Coefficients::new(&paper_groups(wbar2, pstar))
}

/// `|a - b| <= rel * scale`, with a message.
pub fn assert_close(what: &str, a: f64, b: f64, rel: f64, scale: f64) {
    let err = (a - b).abs();
    assert!(
        err <= rel * scale,
        "{what}: {a:e} vs {b:e}, |diff| = {err:e} > {rel:e} * {scale:e}"
    );
}

/// Relative comparison against the reference value itself.
pub fn assert_rel(what: &str, got: f64, want: f64, rel: f64) {
    assert_close(what, got, want, rel, want.abs());
}

/// The residual of Eq. 6, `z^VI + H1 z^IV + H2 z'' - H3 z + H4`, and the sum of the magnitudes of
/// its terms (the scale for a relative check).
pub fn ode6_residual(c: &Coefficients, d: &[f64; 7]) -> (f64, f64) {
    let terms = [d[6], c.h1 * d[4], c.h2 * d[2], -c.h3 * d[0], c.h4];
    (terms.iter().sum(), terms.iter().map(|t| t.abs()).sum())
}

/// Angles away from the load point on both sides, including `+-pi`.
pub fn interior_angles() -> Vec<f64> {
    let pi = std::f64::consts::PI;
    let mut out = Vec::new();
    for k in 1..=16 {
        let t = pi * k as f64 / 16.0;
        out.push(t);
        out.push(-t);
    }
    out.push(1e-3);
    out.push(-1e-3);
    out
}

/// A sweep of speeds for the paper's ring: `wbar^2` from slow to near the critical speed.
pub fn paper_speed_sweep() -> Vec<f64> {
    vec![
        1e-8, 1e-6, 1e-5, 4.068e-5, 1.627e-4, 3.661e-4, 6.508e-4, 1.5e-3, 2.2e-3, 2.3e-3,
    ]
}

/// The integral over `(-pi, pi)` of an even function smooth on `(0, pi]`, by composite
/// 16-point Gauss-Legendre on 64 panels of `(0, pi)`, doubled.
pub fn quadrature(f: impl Fn(f64) -> f64) -> f64 {
    // 8 positive nodes and weights of the 16-point rule.
    const X: [f64; 8] = [
        0.095_012_509_837_637_44,
        0.281_603_550_779_258_9,
        0.458_016_777_657_227_4,
        0.617_876_244_402_643_8,
        0.755_404_408_355_003,
        0.865_631_202_387_831_8,
        0.944_575_023_073_232_6,
        0.989_400_934_991_649_9,
    ];
    const W: [f64; 8] = [
        0.189_450_610_455_068_5,
        0.182_603_415_044_923_6,
        0.169_156_519_395_002_5,
        0.149_595_988_816_576_7,
        0.124_628_971_255_533_9,
        0.095_158_511_682_492_78,
        0.062_253_523_938_647_89,
        0.027_152_459_411_754_1,
    ];
    let panels = 64;
    let h = std::f64::consts::PI / panels as f64;
    let mut s = 0.0;
    for p in 0..panels {
        let mid = (p as f64 + 0.5) * h;
        for (x, w) in X.iter().zip(W) {
            s += w * (f(mid + 0.5 * h * x) + f(mid - 0.5 * h * x));
        }
    }
    2.0 * 0.5 * h * s
}

/// For each order k, the largest `|z^(k)|` over the interior angles and both sides of the load:
/// the scale against which a condition on `z^(k)` is judged.
pub fn jet_scale(f: impl Fn(f64) -> [f64; 7]) -> [f64; 7] {
    let mut s = [0.0f64; 7];
    let mut angles = interior_angles();
    angles.push(0.0);
    angles.push(-0.0);
    for t in angles {
        let d = f(t);
        for k in 0..7 {
            s[k] = s[k].max(d[k].abs());
        }
    }
    s
}

//! Shared helpers of the collocation comparison tests.
#![allow(dead_code)]

use analytic::{Eq15, RingClosed, RingSeries};
use shell::formulations::{
    solve_route, FormulationError, Geometry, RingSolution, Route, RouteOptions,
};
use shell::{Coefficients, Groups};
use std::f64::consts::PI;

/// The agreement measure of the routes: `max_theta |a - b| / max_theta |b|` over `thetas`.
pub fn relative_max(a: &[f64], b: &[f64]) -> f64 {
    let diff = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    let scale = b.iter().map(|y| y.abs()).fold(0.0, f64::max);
    diff / scale
}

/// 257 angles over `[-pi, pi]` (including `0` and `+-pi`) plus both sides of the load.
pub fn thetas() -> Vec<f64> {
    let n = 256;
    let mut t: Vec<f64> = (0..=n)
        .map(|i| -PI + 2.0 * PI * i as f64 / n as f64)
        .collect();
    t.push(1e-9);
    t.push(-1e-9);
    t
}

pub fn coefficients(alpha2: f64, wbar2: f64, kbar: f64, pstar: f64) -> Coefficients {
    Coefficients::new(&Groups::new(alpha2, wbar2, kbar, pstar).expect("valid groups"))
}

/// Solver tolerance of the agreement tests: a decade below the tightest agreement they assert
/// (1e-10), since the solver's tolerance bounds each route's own error, and two routes' errors add.
pub const TEST_TOL: f64 = 1e-11;

pub fn solve(c: &Coefficients, route: Route, geometry: Geometry) -> RingSolution {
    let opts = RouteOptions {
        tol: TEST_TOL,
        ..RouteOptions::default()
    };
    match solve_route(c, route, geometry, &opts) {
        Ok(s) => s,
        // Some rings' rounding floor lies near 1e-11 (the solver refuses a tolerance below
        // it): solve at three times the tolerance, still a decade inside the agreements.
        Err(FormulationError::Solver {
            source: bvp::BvpError::Unattainable { .. },
            ..
        }) => {
            let opts = RouteOptions {
                tol: 3.0 * TEST_TOL,
                ..opts
            };
            solve_route(c, route, geometry, &opts)
                .unwrap_or_else(|e| panic!("{route:?} {geometry:?}: {e}"))
        }
        Err(e) => panic!("{route:?} {geometry:?}: {e}"),
    }
}

pub fn z_of(s: &RingSolution, t: &[f64]) -> Vec<f64> {
    t.iter().map(|&x| s.z(x)).collect()
}

pub fn psi_of(s: &RingSolution, t: &[f64]) -> Vec<f64> {
    t.iter().map(|&x| s.psi(x)).collect()
}

pub fn eq15(c: &Coefficients, t: &[f64]) -> Vec<f64> {
    let e = Eq15::new(c).expect("Eq. 15 applies");
    t.iter().map(|&x| e.z(x)).collect()
}

pub fn ring_closed(c: &Coefficients, t: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let r = RingClosed::new(c).expect("the closed form applies");
    (
        t.iter().map(|&x| r.z(x)).collect(),
        t.iter().map(|&x| r.psi(x)).collect(),
    )
}

pub fn ring_series(c: &Coefficients, t: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let s = RingSeries::with_relative_tolerance(c, 1e-15).expect("the series applies");
    t.iter().map(|&x| s.z_psi(x)).unzip()
}

/// The complete-ring collocation routes: Eq. 6 and Eq. 5, two regions and half ring.
pub const RING_ROUTES: [(Route, Geometry); 4] = [
    (Route::CompleteRing, Geometry::TwoRegion),
    (Route::CompleteRing, Geometry::HalfRing),
    (Route::Coupled, Geometry::TwoRegion),
    (Route::Coupled, Geometry::HalfRing),
];

/// Agreement required of `colloc-dodge` with `eq15`.
pub const DODGE_AGREEMENT: f64 = 1e-9;
/// Agreement required among the complete-ring routes.
pub const RING_AGREEMENT: f64 = 1e-10;
/// Agreement required of `psi` recovered from an Eq. 6 solution by integrating the first of
/// Eqs. 5 (it inherits `z`'s error, amplified by about `pi A2 / A3`, and `z^'''`'s).
pub const PSI_FROM_Z_AGREEMENT: f64 = 1e-9;

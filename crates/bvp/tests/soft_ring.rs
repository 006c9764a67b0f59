//! The rounding floor: a thin ring on a very soft foundation near rest (issue 9, section 1).
//!
//! Dodge's coupled Eq. 5 on the half ring `[0, pi]` (mixed orders `m = (4, 2)`, state
//! `(z, z', z'', z''', psi, psi')`), set up here directly (the crate does not depend on the ring
//! model), with `alpha^2` a few `1e-6`, `kbar / alpha^2 = 15` and a speed far below critical:
//!
//! ```text
//! z''''  = A4 - A1 z'' - A2 z - A3 psi'
//! psi''  = (A4 psi + A3 z') / A5
//! A1 = 2 + w/a   A2 = 1 + (1 + kbar - w)/a   A3 = (1 - 2 w)/a   A4 = w/a   A5 = (w - 1)/a
//! ```
//!
//! (`a = alpha^2`, `w = wbar^2`), with `z'(0) = 0`, `z'''(0) = P*`, `psi(0) = 0` and
//! `z'(pi) = z'''(pi) = psi(pi) = 0`. The exact solution is the Fourier series of MATH.md
//! section 6, summed here with the `1/n^4` (for `z`) and `1/n^5` (for `psi`) parts in closed form
//! (Bernoulli polynomials), so that 4000 terms leave a truncation error below `1e-17 |P*|`.
//!
//! The scales are far apart (`A2 ~ 3e5`, `z ~ 1e-2`, `z''' ~ 1`), which is what made the
//! unequilibrated solver lose digits: it returned `Ok` at `tol = 1e-10` with an error of `3e-10`.
//! Every `Ok` answer must now meet `atol + rtol |u|` on a dense off-mesh grid, and a tolerance
//! below the attainable accuracy must be refused with `BvpError::Unattainable`.

use bvp::*;
use std::f64::consts::PI;

#[derive(Clone, Copy)]
struct Ring {
    a1: f64,
    a2: f64,
    a3: f64,
    a4: f64,
    a5: f64,
    pstar: f64,
}

impl Ring {
    fn new(alpha2: f64, wbar2: f64, kbar: f64, pstar: f64) -> Self {
        Self {
            a1: 2.0 + wbar2 / alpha2,
            a2: 1.0 + (1.0 + kbar - wbar2) / alpha2,
            a3: (1.0 - 2.0 * wbar2) / alpha2,
            a4: wbar2 / alpha2,
            a5: (wbar2 - 1.0) / alpha2,
            pstar,
        }
    }

    fn modal_stiffness(&self, n: f64) -> f64 {
        let n2 = n * n;
        n2 * n2 - self.a1 * n2 + self.a2 + self.a3 * self.a3 * n2 / (self.a5 * n2 + self.a4)
    }

    /// `(z, psi)` at `t` in `[0, pi]` from the Fourier series.
    fn exact(&self, t: f64) -> (f64, f64) {
        let c = 2.0 * self.pstar / PI;
        let ratio = self.a3 / self.a5;
        // sum cos(n t)/n^4 and sum sin(n t)/n^5 on [0, 2 pi].
        let cos4 =
            PI.powi(4) / 90.0 - PI * PI * t * t / 12.0 + PI * t.powi(3) / 12.0 - t.powi(4) / 48.0;
        let sin5 = PI.powi(4) * t / 90.0 - PI * PI * t.powi(3) / 36.0 + PI * t.powi(4) / 48.0
            - t.powi(5) / 240.0;
        let (mut rz, mut rpsi) = (0.0, 0.0);
        for n in (1..=4000).rev() {
            let nf = n as f64;
            let d = self.modal_stiffness(nf);
            let n4 = nf.powi(4);
            rz += (1.0 / d - 1.0 / n4) * (nf * t).cos();
            let psi_n = self.a3 * nf / ((self.a5 * nf * nf + self.a4) * d);
            rpsi += (psi_n - ratio / (n4 * nf)) * (nf * t).sin();
        }
        let z = self.a4 / self.a2 + self.pstar / (PI * self.a2) + c * (cos4 + rz);
        let psi = c * (ratio * sin5 + rpsi);
        (z, psi)
    }

    /// The routes' absolute scale: `(|P*|/pi) (1/|A2| + 2 sum_{n<=64} 1/|D(n)|)`.
    fn deflection_scale(&self) -> f64 {
        let s: f64 = (1..=64)
            .map(|n| 1.0 / self.modal_stiffness(n as f64).abs())
            .sum();
        self.pstar.abs() / PI * (1.0 / self.a2.abs() + 2.0 * s)
    }
}

impl OdeSystem for Ring {
    fn orders(&self) -> &[usize] {
        &[4, 2]
    }
    fn is_linear(&self) -> bool {
        true
    }
    fn rhs(&self, _x: f64, _region: usize, z: &[f64], _p: &[f64], f: &mut [f64]) {
        f[0] = self.a4 - self.a1 * z[2] - self.a2 * z[0] - self.a3 * z[5];
        f[1] = (self.a4 * z[4] + self.a3 * z[1]) / self.a5;
    }
    fn jacobian(
        &self,
        _x: f64,
        _region: usize,
        _z: &[f64],
        _p: &[f64],
        dfdz: &mut [f64],
        _dfdp: &mut [f64],
    ) -> bool {
        dfdz[0] = -self.a2;
        dfdz[2] = -self.a1;
        dfdz[5] = -self.a3;
        dfdz[6 + 1] = self.a3 / self.a5;
        dfdz[6 + 4] = self.a4 / self.a5;
        true
    }
}

fn half_ring(ring: Ring) -> Problem<Ring, LinearConditions> {
    let (s, e) = (Endpoint::start(0), Endpoint::end(0));
    let bc = LinearConditions::new()
        .row(vec![Term::new(s, 0, 1, 1.0)], 0.0)
        .row(vec![Term::new(s, 0, 3, 1.0)], ring.pstar)
        .row(vec![Term::new(s, 1, 0, 1.0)], 0.0)
        .row(vec![Term::new(e, 0, 1, 1.0)], 0.0)
        .row(vec![Term::new(e, 0, 3, 1.0)], 0.0)
        .row(vec![Term::new(e, 1, 0, 1.0)], 0.0);
    Problem::new(ring, bc, Domain::interval(0.0, PI).unwrap()).unwrap()
}

/// The route's options: `rtol = tol`, `atol = tol * deflection scale`, controlling `z` and `psi`.
fn route_options(ring: &Ring, tol: f64, k: usize) -> SolverOptions {
    SolverOptions::default()
        .with_k(k)
        .unwrap()
        .with_rtol(tol)
        .unwrap()
        .with_atol(tol * ring.deflection_scale())
        .unwrap()
        .controlling(vec![(0, 0), (1, 0)])
}

/// Max over 997 off-mesh angles of `|error| / (atol + rtol |u|)` for `z` and `psi`.
fn worst_scaled_error(ring: &Ring, sol: &Solution, opts: &SolverOptions) -> (f64, f64) {
    let mut worst: f64 = 0.0;
    let mut worst_abs: f64 = 0.0;
    for i in 0..997 {
        let t = PI * (i as f64 + 0.371) / 997.0;
        let (z, psi) = ring.exact(t);
        for (c, exact) in [(0, z), (1, psi)] {
            let v = sol.value(t, c, 0).unwrap();
            let e = (v - exact).abs();
            worst_abs = worst_abs.max(e);
            worst = worst.max(e / (opts.atol + opts.rtol * exact.abs()));
        }
    }
    (worst, worst_abs)
}

/// The cases of the issue: `alpha^2` a few `1e-6`, `kbar / alpha^2 = 15`, `wbar^2 / alpha^2`
/// from rest to `1e-2` (the critical speed is at `wbar^2 / alpha^2` of order 10).
fn cases() -> Vec<Ring> {
    let mut out = Vec::new();
    for &alpha2 in &[2e-6, 5e-6] {
        for &speed in &[0.0, 1e-4, 1e-2] {
            out.push(Ring::new(alpha2, speed * alpha2, 15.0 * alpha2, -1.0));
        }
    }
    out
}

#[test]
fn series_reference_is_converged() {
    // The truncated remainders must not change the answer when the terms are doubled: compare
    // with a direct partial sum of many more terms at a few angles.
    let ring = cases()[1];
    for &t in &[0.3, 1.7, 2.9] {
        let (z, _) = ring.exact(t);
        let c = 2.0 * ring.pstar / PI;
        let mut direct = 0.0;
        for n in (1..=400_000).rev() {
            direct += (n as f64 * t).cos() / ring.modal_stiffness(n as f64);
        }
        let z_direct = ring.a4 / ring.a2 + ring.pstar / (PI * ring.a2) + c * direct;
        // The direct sum's own tail is about (2/pi) / (3 N^3) = 4e-18.
        assert!((z - z_direct).abs() < 1e-15, "t={t}: {z} vs {z_direct}");
    }
}

#[test]
fn soft_ring_ok_answers_meet_the_tolerance_off_the_mesh() {
    let (mut solved, mut refused) = (0, 0);
    for ring in cases() {
        let problem = half_ring(ring);
        for &k in &[5, 7] {
            for &tol in &[1e-8, 1e-10, 1e-12] {
                let opts = route_options(&ring, tol, k);
                match solve(&problem, &opts) {
                    Ok(sol) => {
                        let (worst, abs) = worst_scaled_error(&ring, &sol, &opts);
                        let d = sol.diagnostics();
                        eprintln!(
                            "a={:.0e} k={k} tol={tol:e}: {} intervals, cond {:.2e}, max |err| {abs:.2e}, scaled {worst:.2}",
                            ring.a2, d.intervals, d.condition_estimate
                        );
                        assert!(
                            worst <= 1.0,
                            "Ok at tol {tol:e}, k = {k} with error {worst} times the tolerance ({d})"
                        );
                        solved += 1;
                    }
                    Err(BvpError::Unattainable {
                        requested,
                        attainable,
                        ..
                    }) => {
                        eprintln!("k={k} tol={tol:e}: refused, attainable {attainable:e}");
                        assert!(attainable > requested && tol < 1e-9);
                        refused += 1;
                    }
                    // Below the floor the error estimate stops falling: mesh selection gives up
                    // with the best solution reached.
                    Err(BvpError::MeshLimit {
                        best, best_error, ..
                    }) if tol < 1e-9 => {
                        eprintln!("k={k} tol={tol:e}: mesh limit, best {best_error:e}");
                        assert!(best.is_some() && best_error > 1.0);
                    }
                    Err(e) => panic!("k = {k}, tol = {tol:e}: {e}"),
                }
            }
        }
    }
    // Every solve at 1e-8 succeeds; at 1e-10 the floor (about 3e-12 absolute against an
    // absolute tolerance of 8e-12 near the zeros of z and psi) is close, and some are refused.
    eprintln!("{solved} solved, {refused} refused as unattainable, of 36");
    assert!(solved >= 12, "only {solved} of 36 solved");
}

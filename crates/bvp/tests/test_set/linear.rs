//! The linear families of the test set: boundary and interior layers, turning points, an
//! oscillatory problem, fourth order with layers at both ends.

use bvp::*;

use super::problems::{on_grid, solve_with, Case};
use super::reference::erf;

/// `eps u'' = u`, `u(0) = 1`, `u(1) = 0`: boundary layer of width `sqrt(eps)` at `x = 0`
/// (Cash's problem 1). `u = sinh((1 - x)/d) / sinh(1/d)`, `d = sqrt(eps)`, evaluated as a
/// ratio of exponentials to avoid overflow.
pub fn reaction_layer(eps: f64) -> Case {
    let d = eps.sqrt();
    let sys = FnSystem::new(vec![2], move |_x, z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = z[0] / eps
    })
    .with_jacobian(
        move |_x, _r, _z: &[f64], _p: &[f64], j: &mut [f64], _: &mut [f64]| j[0] = 1.0 / eps,
    )
    .linear();
    let bc = LinearConditions::new()
        .dirichlet(Endpoint::start(0), 0, 1.0)
        .dirichlet(Endpoint::end(0), 0, 0.0);
    let exact = move |x: f64| {
        let den = 1.0 - (-2.0 / d).exp();
        let (e1, e2) = ((-x / d).exp(), ((x - 2.0) / d).exp());
        vec![(e1 - e2) / den, (-e1 - e2) / (d * den)]
    };
    Case {
        family: "reaction layer eps u'' = u",
        parameter: eps,
        solve: solve_with(Problem::new(sys, bc, Domain::interval(0.0, 1.0).unwrap()).unwrap()),
        reference: on_grid(0.0, 1.0, vec![0.0], exact),
    }
}

/// `eps u'' = u'`, `u(0) = 0`, `u(1) = 1`: convection layer of width `eps` at `x = 1`
/// (Cash's problem 2). `u = (e^{(x-1)/eps} - e^{-1/eps}) / (1 - e^{-1/eps})`.
pub fn convection_layer(eps: f64) -> Case {
    let sys = FnSystem::new(vec![2], move |_x, z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = z[1] / eps
    })
    .with_jacobian(
        move |_x, _r, _z: &[f64], _p: &[f64], j: &mut [f64], _: &mut [f64]| j[1] = 1.0 / eps,
    )
    .linear();
    let bc = LinearConditions::new()
        .dirichlet(Endpoint::start(0), 0, 0.0)
        .dirichlet(Endpoint::end(0), 0, 1.0);
    let exact = move |x: f64| {
        let (e, e0) = (((x - 1.0) / eps).exp(), (-1.0 / eps).exp());
        vec![(e - e0) / (1.0 - e0), e / (eps * (1.0 - e0))]
    };
    Case {
        family: "convection layer eps u'' = u'",
        parameter: eps,
        solve: solve_with(Problem::new(sys, bc, Domain::interval(0.0, 1.0).unwrap()).unwrap()),
        reference: on_grid(0.0, 1.0, vec![1.0], exact),
    }
}

/// Hemker's turning point: `eps u'' + x u' = -eps pi^2 cos(pi x) - pi x sin(pi x)` on
/// `[-1, 1]`, `u(-1) = -2`, `u(1) = 0`: an interior layer of width `sqrt(eps)` at the turning
/// point `x = 0` (Cash's problem 7 type). `u = cos(pi x) + erf(x/sqrt(2 eps)) / erf(1/sqrt(2 eps))`.
pub fn hemker_turning_point(eps: f64) -> Case {
    use std::f64::consts::PI;
    let sys = FnSystem::new(vec![2], move |x, z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = (-x * z[1] - eps * PI * PI * (PI * x).cos() - PI * x * (PI * x).sin()) / eps
    })
    .with_jacobian(
        move |x, _r, _z: &[f64], _p: &[f64], j: &mut [f64], _: &mut [f64]| j[1] = -x / eps,
    )
    .linear();
    let bc = LinearConditions::new()
        .dirichlet(Endpoint::start(0), 0, -2.0)
        .dirichlet(Endpoint::end(0), 0, 0.0);
    let s = (2.0 * eps).sqrt();
    let norm = erf(1.0 / s);
    let exact = move |x: f64| {
        vec![
            (PI * x).cos() + erf(x / s) / norm,
            -PI * (PI * x).sin() + 2.0 / (PI.sqrt() * s) * (-(x / s).powi(2)).exp() / norm,
        ]
    };
    Case {
        family: "turning point (Hemker) eps u'' + x u' = f",
        parameter: eps,
        solve: solve_with(Problem::new(sys, bc, Domain::interval(-1.0, 1.0).unwrap()).unwrap()),
        reference: on_grid(-1.0, 1.0, vec![0.0], exact),
    }
}

/// Cash's problem 4: `eps u'' + u' - (1 + eps) u = 0` on `[-1, 1]`, a boundary layer of width
/// `eps` at `x = -1`. `u = e^{x-1} + e^{-(1+eps)(1+x)/eps}`.
pub fn cash4(eps: f64) -> Case {
    let r = -(1.0 + eps) / eps;
    let sys = FnSystem::new(vec![2], move |_x, z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = ((1.0 + eps) * z[0] - z[1]) / eps
    })
    .with_jacobian(
        move |_x, _r, _z: &[f64], _p: &[f64], j: &mut [f64], _: &mut [f64]| {
            j[0] = (1.0 + eps) / eps;
            j[1] = -1.0 / eps;
        },
    )
    .linear();
    let exact = move |x: f64| {
        let (a, b) = ((x - 1.0).exp(), (r * (1.0 + x)).exp());
        vec![a + b, a + r * b]
    };
    let bc = LinearConditions::new()
        .dirichlet(Endpoint::start(0), 0, exact(-1.0)[0])
        .dirichlet(Endpoint::end(0), 0, exact(1.0)[0]);
    Case {
        family: "Cash 4 eps u'' + u' - (1+eps) u = 0",
        parameter: eps,
        solve: solve_with(Problem::new(sys, bc, Domain::interval(-1.0, 1.0).unwrap()).unwrap()),
        reference: on_grid(-1.0, 1.0, vec![-1.0], exact),
    }
}

/// Cash's problem 10: `eps u'' + x u' = 0` on `[-1, 1]`, `u(-1) = 0`, `u(1) = 2`: a shock-like
/// interior layer at the turning point. `u = 1 + erf(x/sqrt(2 eps)) / erf(1/sqrt(2 eps))`.
pub fn cash10(eps: f64) -> Case {
    use std::f64::consts::PI;
    let sys = FnSystem::new(vec![2], move |x, z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = -x * z[1] / eps
    })
    .with_jacobian(
        move |x, _r, _z: &[f64], _p: &[f64], j: &mut [f64], _: &mut [f64]| j[1] = -x / eps,
    )
    .linear();
    let bc = LinearConditions::new()
        .dirichlet(Endpoint::start(0), 0, 0.0)
        .dirichlet(Endpoint::end(0), 0, 2.0);
    let s = (2.0 * eps).sqrt();
    let norm = erf(1.0 / s);
    let exact = move |x: f64| {
        vec![
            1.0 + erf(x / s) / norm,
            2.0 / (PI.sqrt() * s) * (-(x / s).powi(2)).exp() / norm,
        ]
    };
    Case {
        family: "Cash 10 eps u'' + x u' = 0",
        parameter: eps,
        solve: solve_with(Problem::new(sys, bc, Domain::interval(-1.0, 1.0).unwrap()).unwrap()),
        reference: on_grid(-1.0, 1.0, vec![0.0], exact),
    }
}

/// `eps u'' + u = 0`, `u(0) = 1`, `u(1) = cos(1/sqrt(eps))`: oscillatory, `1/(2 pi sqrt(eps))`
/// periods. `u = cos(x / sqrt(eps))`.
pub fn oscillatory(eps: f64) -> Case {
    let w = 1.0 / eps.sqrt();
    let sys = FnSystem::new(vec![2], move |_x, z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = -z[0] / eps
    })
    .with_jacobian(
        move |_x, _r, _z: &[f64], _p: &[f64], j: &mut [f64], _: &mut [f64]| j[0] = -1.0 / eps,
    )
    .linear();
    let bc = LinearConditions::new()
        .dirichlet(Endpoint::start(0), 0, 1.0)
        .dirichlet(Endpoint::end(0), 0, w.cos());
    let exact = move |x: f64| vec![(w * x).cos(), -w * (w * x).sin()];
    Case {
        family: "oscillatory eps u'' + u = 0",
        parameter: eps,
        solve: solve_with(Problem::new(sys, bc, Domain::interval(0.0, 1.0).unwrap()).unwrap()),
        reference: on_grid(0.0, 1.0, vec![], exact),
    }
}

/// Fourth order with layers at both ends: `eps u'''' = u''` on `[0, 1]`, `u` and `u''` given
/// at both ends (a beam under tension, as in Cash's problem 11 family).
/// `u = e^{-x/d} + e^{(x-1)/d} + x`, `d = sqrt(eps)`.
pub fn beam_layers(eps: f64) -> Case {
    let d = eps.sqrt();
    let sys = FnSystem::new(vec![4], move |_x, z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = z[2] / eps
    })
    .with_jacobian(
        move |_x, _r, _z: &[f64], _p: &[f64], j: &mut [f64], _: &mut [f64]| j[2] = 1.0 / eps,
    )
    .linear();
    let exact = move |x: f64| {
        let (a, b) = ((-x / d).exp(), ((x - 1.0) / d).exp());
        vec![
            a + b + x,
            (b - a) / d + 1.0,
            (a + b) / eps,
            (b - a) / (eps * d),
        ]
    };
    let (u0, u1) = (exact(0.0), exact(1.0));
    let bc = LinearConditions::new()
        .dirichlet(Endpoint::start(0), 0, u0[0])
        .derivative(Endpoint::start(0), 0, 2, u0[2])
        .dirichlet(Endpoint::end(0), 0, u1[0])
        .derivative(Endpoint::end(0), 0, 2, u1[2]);
    Case {
        family: "fourth order eps u'''' = u''",
        parameter: eps,
        solve: solve_with(Problem::new(sys, bc, Domain::interval(0.0, 1.0).unwrap()).unwrap()),
        reference: on_grid(0.0, 1.0, vec![0.0, 1.0], exact),
    }
}

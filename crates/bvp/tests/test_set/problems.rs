//! The test-set problems: each a family over a small parameter, stated once with the crate's
//! helpers and analytic Jacobians, with an exact solution or an independent reference
//! (`reference.rs`). Modeled on Cash's BVP test set, COLNEW's examples and scipy's `solve_bvp`
//! documentation; "manufactured" marks problems whose forcing was chosen to make a layered
//! function exact.

use bvp::*;

use super::reference::{bratu_state, bratu_theta, carrier_verified, erf, Troesch};

/// A solve of one problem with given options, from the default start.
pub type SolveFn = Box<dyn Fn(&SolverOptions) -> Result<Solution, BvpError>>;

/// Check points with the exact state there. Given the answer under test, which only a reference
/// verified a posteriori (Carrier's problem) uses, as its starting point.
pub type ReferenceFn = Box<dyn Fn(&Solution) -> Vec<(f64, Vec<f64>)>>;

/// One problem at one parameter value.
pub struct Case {
    /// Family name.
    pub family: &'static str,
    /// The small (or large) parameter.
    pub parameter: f64,
    /// Solve with the given options from the default start.
    pub solve: SolveFn,
    /// Check points off the mesh with the exact state `(u_0, u_0', ..., u_1, ...)`.
    pub reference: ReferenceFn,
}

/// Check points on `[a, b]`: 997 uniformly spread with an irrational offset, plus geometric
/// clusters (offsets `10^-0.5 .. 10^-7` of the length) on both sides of every layer point.
pub fn dense_grid(a: f64, b: f64, layers: &[f64]) -> Vec<f64> {
    let len = b - a;
    let golden = 0.381_966_011_250_105_1;
    let mut xs: Vec<f64> = (0..997)
        .map(|i| a + len * (i as f64 + golden) / 997.0)
        .collect();
    for &c in layers {
        for s in 0..100 {
            let d = len * 10f64.powf(-0.5 - 6.5 * s as f64 / 100.0) * 0.917_3;
            for x in [c - d, c + d] {
                if x > a && x < b {
                    xs.push(x);
                }
            }
        }
    }
    xs.sort_by(f64::total_cmp);
    xs
}

fn on_grid(
    a: f64,
    b: f64,
    layers: Vec<f64>,
    exact: impl Fn(f64) -> Vec<f64> + 'static,
) -> ReferenceFn {
    Box::new(move |_| {
        dense_grid(a, b, &layers)
            .into_iter()
            .map(|x| (x, exact(x)))
            .collect()
    })
}

fn solve_with<S: OdeSystem + 'static, C: Conditions + 'static>(problem: Problem<S, C>) -> SolveFn {
    Box::new(move |o| solve(&problem, o))
}

/// `eps u'' = u`, `u(0) = 1`, `u(1) = 0`: boundary layer of width `sqrt(eps)` at `x = 0`
/// (Cash's problem 1). `u = sinh((1 - x)/d) / sinh(1/d)`, `d = sqrt(eps)`, evaluated as a
/// ratio of exponentials to avoid overflow.
fn reaction_layer(eps: f64) -> Case {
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
fn convection_layer(eps: f64) -> Case {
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
fn hemker_turning_point(eps: f64) -> Case {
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
fn cash4(eps: f64) -> Case {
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
fn cash10(eps: f64) -> Case {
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
fn oscillatory(eps: f64) -> Case {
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
fn beam_layers(eps: f64) -> Case {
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

/// A nonlinear mixed-order `(2, 1)` system (manufactured): `eps u'' = u v + g1`, `v' = -u + g2`
/// with `u = e^{-x/d} + x`, `v = 1 + x^2`, `d = sqrt(eps)`; `u(0)`, `u(1)`, `v(0)` given.
fn mixed_order_system(eps: f64) -> Case {
    let d = eps.sqrt();
    let exact = move |x: f64| {
        let e = (-x / d).exp();
        vec![e + x, 1.0 - e / d, 1.0 + x * x]
    };
    let g1 = move |x: f64| {
        let s = exact(x);
        (-x / d).exp() - s[0] * s[2]
    };
    let g2 = move |x: f64| 2.0 * x + exact(x)[0];
    let sys = FnSystem::new(
        vec![2, 1],
        move |x, z: &[f64], _p: &[f64], f: &mut [f64]| {
            f[0] = (z[0] * z[2] + g1(x)) / eps;
            f[1] = -z[0] + g2(x);
        },
    )
    .with_jacobian(
        move |_x, _r, z: &[f64], _p: &[f64], j: &mut [f64], _: &mut [f64]| {
            // rows: f0, f1; columns: u, u', v.
            j[0] = z[2] / eps;
            j[2] = z[0] / eps;
            j[3] = -1.0;
        },
    );
    let (a, b) = (exact(0.0), exact(1.0));
    let bc = LinearConditions::new()
        .dirichlet(Endpoint::start(0), 0, a[0])
        .dirichlet(Endpoint::end(0), 0, b[0])
        .dirichlet(Endpoint::start(0), 1, a[2]);
    Case {
        family: "(2,1) system eps u'' = uv + g, v' = -u + g",
        parameter: eps,
        solve: solve_with(Problem::new(sys, bc, Domain::interval(0.0, 1.0).unwrap()).unwrap()),
        reference: on_grid(0.0, 1.0, vec![0.0], exact),
    }
}

/// Bratu's problem `u'' + lambda e^u = 0`, `u(0) = u(1) = 0`, lower branch, up to the fold
/// `lambda_c = 3.5138...` (scipy's `solve_bvp` documentation example; COLNEW's).
fn bratu(lambda: f64) -> Case {
    let sys = FnSystem::new(vec![2], move |_x, z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = -lambda * z[0].exp()
    })
    .with_jacobian(
        move |_x, _r, z: &[f64], _p: &[f64], j: &mut [f64], _: &mut [f64]| {
            j[0] = -lambda * z[0].exp()
        },
    );
    let bc = LinearConditions::new()
        .dirichlet(Endpoint::start(0), 0, 0.0)
        .dirichlet(Endpoint::end(0), 0, 0.0);
    let theta = bratu_theta(lambda);
    Case {
        family: "Bratu u'' + lambda e^u = 0",
        parameter: lambda,
        solve: solve_with(Problem::new(sys, bc, Domain::interval(0.0, 1.0).unwrap()).unwrap()),
        reference: on_grid(0.0, 1.0, vec![], move |x| bratu_state(theta, x)),
    }
}

/// Troesch's problem `u'' = lambda sinh(lambda u)`, `u(0) = 0`, `u(1) = 1`: a boundary layer at
/// `x = 1` that sharpens as `lambda` grows; reference from the first integral.
fn troesch(lambda: f64) -> Case {
    let sys = FnSystem::new(vec![2], move |_x, z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = lambda * (lambda * z[0]).sinh()
    })
    .with_jacobian(
        move |_x, _r, z: &[f64], _p: &[f64], j: &mut [f64], _: &mut [f64]| {
            j[0] = lambda * lambda * (lambda * z[0]).cosh()
        },
    );
    let bc = LinearConditions::new()
        .dirichlet(Endpoint::start(0), 0, 0.0)
        .dirichlet(Endpoint::end(0), 0, 1.0);
    Case {
        family: "Troesch u'' = lambda sinh(lambda u)",
        parameter: lambda,
        solve: solve_with(Problem::new(sys, bc, Domain::interval(0.0, 1.0).unwrap()).unwrap()),
        reference: Box::new(move |_| Troesch::new(lambda).points()),
    }
}

/// `eps u'' + u u' - u = g` on `[0, 1]` (the Lagerstrom/O'Malley nonlinear layer problem, here
/// manufactured): `u = 1 + x + e^{-x/eps}` with `g = -(x + E) E / eps`, `E = e^{-x/eps}`; `u(0)`,
/// `u(1)` given. A boundary layer of width `eps` at `x = 0`, where `u > 0` convects away from it.
fn nonlinear_layer(eps: f64) -> Case {
    let g = move |x: f64| {
        let e = (-x / eps).exp();
        -(x + e) * e / eps
    };
    let sys = FnSystem::new(vec![2], move |x, z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = (z[0] - z[0] * z[1] + g(x)) / eps
    })
    .with_jacobian(
        move |_x, _r, z: &[f64], _p: &[f64], j: &mut [f64], _: &mut [f64]| {
            j[0] = (1.0 - z[1]) / eps;
            j[1] = -z[0] / eps;
        },
    );
    let exact = move |x: f64| {
        let e = (-x / eps).exp();
        vec![1.0 + x + e, 1.0 - e / eps]
    };
    let bc = LinearConditions::new()
        .dirichlet(Endpoint::start(0), 0, exact(0.0)[0])
        .dirichlet(Endpoint::end(0), 0, exact(1.0)[0]);
    Case {
        family: "nonlinear layer eps u'' + u u' - u = g",
        parameter: eps,
        solve: solve_with(Problem::new(sys, bc, Domain::interval(0.0, 1.0).unwrap()).unwrap()),
        reference: on_grid(0.0, 1.0, vec![0.0], exact),
    }
}

/// The Allen-Cahn front `eps u'' = u^3 - u` on `[-1, 1]`, `u(+-1) = +-tanh(1/sqrt(2 eps))`:
/// an interior layer at 0. `u = tanh(x / sqrt(2 eps))`. The front's position is fixed only
/// exponentially weakly by the boundary values, so small `eps` is ill-conditioned.
fn allen_cahn(eps: f64) -> Case {
    let a = 1.0 / (2.0 * eps).sqrt();
    let sys = FnSystem::new(vec![2], move |_x, z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = (z[0] * z[0] * z[0] - z[0]) / eps
    })
    .with_jacobian(
        move |_x, _r, z: &[f64], _p: &[f64], j: &mut [f64], _: &mut [f64]| {
            j[0] = (3.0 * z[0] * z[0] - 1.0) / eps
        },
    );
    let bc = LinearConditions::new()
        .dirichlet(Endpoint::start(0), 0, -a.tanh())
        .dirichlet(Endpoint::end(0), 0, a.tanh());
    let exact = move |x: f64| {
        let t = (a * x).tanh();
        vec![t, a * (1.0 - t * t)]
    };
    Case {
        family: "Allen-Cahn front eps u'' = u^3 - u",
        parameter: eps,
        solve: solve_with(Problem::new(sys, bc, Domain::interval(-1.0, 1.0).unwrap()).unwrap()),
        reference: on_grid(-1.0, 1.0, vec![0.0], exact),
    }
}

/// Carrier's problem `eps u'' + 2 (1 - x^2) u + u^2 = 1`, `u(+-1) = 0` (Carrier and Pearson;
/// Bender and Orszag section 9.7): boundary layers, and for small `eps` several solutions, some
/// with interior spikes. No closed form: an answer is verified by Chebyshev collocation started
/// from it (`reference::carrier_verified`), which converges to the true solution nearest it.
fn carrier(eps: f64) -> Case {
    let sys = FnSystem::new(vec![2], move |x, z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = (1.0 - 2.0 * (1.0 - x * x) * z[0] - z[0] * z[0]) / eps
    })
    .with_jacobian(
        move |x, _r, z: &[f64], _p: &[f64], j: &mut [f64], _: &mut [f64]| {
            j[0] = (-2.0 * (1.0 - x * x) - 2.0 * z[0]) / eps
        },
    );
    let bc = LinearConditions::new()
        .dirichlet(Endpoint::start(0), 0, 0.0)
        .dirichlet(Endpoint::end(0), 0, 0.0);
    Case {
        family: "Carrier eps u'' + 2(1-x^2) u + u^2 = 1",
        parameter: eps,
        solve: solve_with(Problem::new(sys, bc, Domain::interval(-1.0, 1.0).unwrap()).unwrap()),
        reference: Box::new(move |sol: &Solution| {
            let xs = dense_grid(-1.0, 1.0, &[-1.0, 1.0]);
            let start = |x: f64| sol.value(x, 0, 0).unwrap_or(0.0);
            let verified = carrier_verified(eps, &start, &xs).unwrap_or_else(|why| panic!("{why}"));
            xs.into_iter()
                .zip(verified)
                .map(|(x, v)| (x, v.to_vec()))
                .collect()
        }),
    }
}

/// Every problem of the suite at every parameter value.
pub fn all() -> Vec<Case> {
    let mut cases = Vec::new();
    for eps in [1e-1, 1e-2, 1e-3, 1e-4] {
        cases.push(reaction_layer(eps));
    }
    for eps in [1e-1, 1e-2, 1e-3, 1e-4] {
        cases.push(convection_layer(eps));
    }
    for eps in [1e-1, 1e-2, 1e-3, 1e-4] {
        cases.push(hemker_turning_point(eps));
    }
    for eps in [1e-1, 1e-2, 1e-3, 1e-4] {
        cases.push(cash4(eps));
    }
    for eps in [1e-1, 1e-2, 1e-3, 1e-4] {
        cases.push(cash10(eps));
    }
    for eps in [1e-2, 1e-3, 1e-4] {
        cases.push(oscillatory(eps));
    }
    for eps in [1e-2, 1e-3, 1e-4] {
        cases.push(beam_layers(eps));
    }
    for eps in [1e-2, 1e-3, 1e-4] {
        cases.push(mixed_order_system(eps));
    }
    for lambda in [1.0, 2.0, 3.0, 3.4, 3.5, 3.51] {
        cases.push(bratu(lambda));
    }
    for lambda in [1.0, 5.0, 10.0, 15.0, 20.0] {
        cases.push(troesch(lambda));
    }
    for eps in [1e-1, 1e-2, 1e-3, 1e-4] {
        cases.push(nonlinear_layer(eps));
    }
    for eps in [1e-1, 1e-2, 1e-3] {
        cases.push(allen_cahn(eps));
    }
    for eps in [1e-1, 1e-2, 1e-3] {
        cases.push(carrier(eps));
    }
    cases
}

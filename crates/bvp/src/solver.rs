//! The control loop: solve on a mesh and on its halving, estimate, select, repeat
//! (COLNEW's `contrl`).

use std::cell::RefCell;
use std::time::Instant;

use crate::conditions::Conditions;
use crate::diagnostics::Diagnostics;
use crate::discrete::{Discrete, Spare};
use crate::error::{BvpError, Singularity};
use crate::estimate::{estimate, next_mesh};
use crate::layout::Layout;
use crate::mesh::Mesh;
use crate::options::SolverOptions;
use crate::problem::{OdeSystem, Problem};
use crate::solution::Solution;

thread_local! {
    /// Buffers of finished solves on this thread, reused by the next solve: a solver called in
    /// a loop (sweeps, benchmarks, continuation) then allocates its per-subinterval blocks once.
    static SPARES: RefCell<Vec<Spare>> = const { RefCell::new(Vec::new()) };
}

/// Spares of more subintervals than this are not kept.
const SPARE_LIMIT: usize = 4096;

fn take_spare() -> Spare {
    SPARES.with(|s| s.borrow_mut().pop().unwrap_or_default())
}

fn give_spare(spare: Spare) {
    SPARES.with(|s| {
        let mut pool = s.borrow_mut();
        if pool.len() < 2 && spare.blocks() <= SPARE_LIMIT {
            pool.push(spare);
        }
    })
}

/// Condition estimates above this are checked for growth under mesh halving.
const SINGULAR_FLOOR: f64 = 1e9;
/// Growth of the condition estimate under halving that marks a singular continuous problem:
/// `2^(2k-2)`, at least 32. The smallest eigenvalue of the discrete problem then falls like its
/// error, `h^(2k)` for the superconvergent mesh values (`tests/periodic.rs`: a growth of 2443 for
/// `k = 5`); regular problems on under-resolved meshes were seen to grow by up to 186 (the coupled
/// ring, `k = 6`, whose estimates are inflated by the scale of `psi''`'s coefficients).
fn singular_growth(k: usize) -> f64 {
    2f64.powi(2 * k as i32 - 2).max(32.0)
}

/// A guess of the state `(u_0, u_0', ..., u_1, ...)` at `x` in `region`.
pub type StateGuess<'a> = &'a dyn Fn(f64, usize, &mut [f64]);

/// Where a solve starts: mesh, first iterate and parameters. The default is the uniform mesh of
/// [`SolverOptions::initial_intervals`], a zero iterate and zero parameters.
#[derive(Default, Clone)]
pub struct Start<'a> {
    mesh: Option<Mesh>,
    guess: Option<StateGuess<'a>>,
    previous: Option<&'a Solution>,
    parameters: Option<Vec<f64>>,
}

impl<'a> Start<'a> {
    /// Start from `mesh`.
    pub fn mesh(mut self, mesh: Mesh) -> Self {
        self.mesh = Some(mesh);
        self
    }

    /// Start from a guessed state.
    pub fn guess(mut self, guess: StateGuess<'a>) -> Self {
        self.guess = Some(guess);
        self
    }

    /// Warm start from a previous solution (of this or a nearby problem): its mesh, values and
    /// parameters, unless a mesh or parameters are also given.
    pub fn from_solution(mut self, previous: &'a Solution) -> Self {
        self.previous = Some(previous);
        self
    }

    /// Starting values of the unknown parameters.
    pub fn parameters(mut self, p: Vec<f64>) -> Self {
        self.parameters = Some(p);
        self
    }
}

/// Solve from the default start. See [`solve_from`].
pub fn solve<S: OdeSystem, C: Conditions>(
    problem: &Problem<S, C>,
    options: &SolverOptions,
) -> Result<Solution, BvpError> {
    solve_from(problem, options, &Start::default())
}

/// Solve `problem` to the tolerances of `options`, starting from `start`.
///
/// Each pass solves the collocation equations on a mesh and on its halving, estimates the error
/// of the finer solution from the difference, and either returns it or selects a new mesh. The
/// returned solution is the finer one.
pub fn solve_from<S: OdeSystem, C: Conditions>(
    problem: &Problem<S, C>,
    options: &SolverOptions,
    start: &Start<'_>,
) -> Result<Solution, BvpError> {
    run(problem, options, start, false)
}

/// Solve the collocation equations on exactly the mesh of `start` (the default uniform mesh if
/// it gives none), without adapting it: for convergence studies and fixed-grid comparisons. The
/// diagnostics' error estimate is the difference to the solution on the halved mesh, an estimate
/// of this solution's own error; the tolerances are not enforced.
pub fn solve_on_mesh<S: OdeSystem, C: Conditions>(
    problem: &Problem<S, C>,
    options: &SolverOptions,
    start: &Start<'_>,
) -> Result<Solution, BvpError> {
    run(problem, options, start, true)
}

fn run<S: OdeSystem, C: Conditions>(
    problem: &Problem<S, C>,
    options: &SolverOptions,
    start: &Start<'_>,
    fixed: bool,
) -> Result<Solution, BvpError> {
    let clock = Instant::now();
    options.validate()?;
    let sys = &problem.system;
    let np = sys.parameter_count();
    let lay = Layout::new(sys.orders(), np, options.k);
    let domain = &problem.domain;

    let mut mesh = match (&start.mesh, start.previous) {
        (Some(m), _) => m.clone(),
        (None, Some(prev)) => prev.mesh().clone(),
        (None, None) => Mesh::uniform(domain, options.initial_intervals),
    };
    if !mesh.fits(domain) {
        return Err(BvpError::DimensionMismatch {
            what: "starting mesh (same regions and ends as the domain, increasing points)",
            expected: domain.regions(),
            got: mesh.region_count(),
        });
    }
    let mut params = match (&start.parameters, start.previous) {
        (Some(p), _) => p.clone(),
        (None, Some(prev)) => prev.parameters().to_vec(),
        (None, None) => vec![0.0; np],
    };
    if params.len() != np {
        return Err(BvpError::DimensionMismatch {
            what: "starting parameters",
            expected: np,
            got: params.len(),
        });
    }
    if let Some(prev) = start.previous {
        if prev.orders() != sys.orders() {
            return Err(BvpError::DimensionMismatch {
                what: "orders of the warm-start solution",
                expected: sys.orders().len(),
                got: prev.orders().len(),
            });
        }
    }

    if let Some(pairs) = &options.controlled {
        for &(i, j) in pairs {
            let order = sys.orders().get(i).copied();
            if order.is_none_or(|m| j >= m) {
                return Err(BvpError::DimensionMismatch {
                    what: "controlled (component, derivative) pair: derivative below the component's order",
                    expected: order.unwrap_or(0),
                    got: j,
                });
            }
        }
    }
    let linear = sys.is_linear();
    let mut newton_total = 0;
    let mut best = (f64::INFINITY, 0usize);
    let mut source: Option<Solution> = None;
    let (mut spare_coarse, mut spare_fine) = (take_spare(), take_spare());
    for pass in 1..=options.max_mesh_iterations {
        if !fixed && 2 * mesh.intervals() > options.max_intervals {
            return Err(BvpError::MeshLimit {
                max_intervals: options.max_intervals,
                intervals: best.1,
                best_error: best.0,
            });
        }
        let mut coarse = Discrete::new(
            &lay,
            mesh.clone(),
            params.clone(),
            options.linear_solver,
            std::mem::take(&mut spare_coarse),
        );
        if !linear {
            let from = source.as_ref().or(start.previous);
            initialize(&mut coarse, sys, from, start.guess)?;
        }
        let coarse_report =
            coarse.newton(problem, options.atol, options.rtol, options.max_newton)?;
        newton_total += coarse_report.iterations;

        let mut fine = Discrete::new(
            &lay,
            mesh.halved(),
            coarse.p.clone(),
            options.linear_solver,
            std::mem::take(&mut spare_fine),
        );
        if !linear {
            interpolate_from(&mut fine, &coarse);
        }
        let report = fine.newton(problem, options.atol, options.rtol, options.max_newton)?;
        newton_total += report.iterations;

        let est = estimate(
            fixed,
            &coarse,
            &fine,
            options.atol,
            options.rtol,
            options.controlled.as_deref(),
        );
        if est.max_ratio < best.0 {
            best = (est.max_ratio, fine.mesh.intervals());
        }
        if fixed || est.max_ratio <= 1.0 {
            // The residual at the returned solution (Newton's last report is taken before its
            // last step for a linear problem).
            let residual = if fixed {
                coarse.residual(problem)?
            } else {
                fine.residual(problem)?
            };
            let cond = if fixed {
                coarse.condition_estimate()
            } else {
                fine.condition_estimate()
            };
            if !fixed && cond > SINGULAR_FLOOR {
                let coarse_cond = coarse.condition_estimate();
                if cond > singular_growth(options.k) * coarse_cond {
                    return Err(BvpError::SingularSystem {
                        kind: Singularity::LooksSingular {
                            coarse: coarse_cond,
                            fine: cond,
                        },
                        intervals: fine.mesh.intervals(),
                    });
                }
            }
            let chosen = if fixed { &coarse } else { &fine };
            if cond.is_nan() || cond > options.ill_conditioned {
                return Err(BvpError::SingularSystem {
                    kind: Singularity::IllConditioned {
                        condition_estimate: cond,
                    },
                    intervals: chosen.mesh.intervals(),
                });
            }
            let diagnostics = Diagnostics {
                k: options.k,
                intervals: chosen.mesh.intervals(),
                intervals_per_region: (0..chosen.mesh.region_count())
                    .map(|r| chosen.mesh.intervals_in(r))
                    .collect(),
                scaled_error_estimate: est.max_ratio,
                error_estimate: est.abs.clone(),
                residual,
                newton_iterations: newton_total,
                mesh_iterations: pass,
                condition_estimate: cond,
                solve_seconds: clock.elapsed().as_secs_f64(),
                atol: options.atol,
                rtol: options.rtol,
            };
            let solution = Solution::from_discrete(chosen, diagnostics);
            give_spare(coarse.into_spare());
            give_spare(fine.into_spare());
            return Ok(solution);
        }
        // Before refining, make sure the misses are not those of a singular system. (The growth
        // test of the accepting pass is not applied here: on under-resolved meshes the condition
        // estimate of a regular problem can still be climbing.)
        let cond = fine.condition_estimate();
        if cond.is_nan() || cond > options.ill_conditioned {
            return Err(BvpError::SingularSystem {
                kind: Singularity::IllConditioned {
                    condition_estimate: cond,
                },
                intervals: fine.mesh.intervals(),
            });
        }
        let next = next_mesh(&mesh, &est);
        params = fine.p.clone();
        if !linear {
            source = Some(Solution::from_discrete(
                &fine,
                placeholder_diagnostics(options),
            ));
        }
        mesh = next;
        spare_coarse = coarse.into_spare();
        spare_fine = fine.into_spare();
    }
    Err(BvpError::MeshLimit {
        max_intervals: options.max_intervals,
        intervals: best.1,
        best_error: best.0,
    })
}

fn placeholder_diagnostics(options: &SolverOptions) -> Diagnostics {
    Diagnostics {
        k: options.k,
        intervals: 0,
        intervals_per_region: Vec::new(),
        scaled_error_estimate: 0.0,
        error_estimate: Vec::new(),
        residual: 0.0,
        newton_iterations: 0,
        mesh_iterations: 0,
        condition_estimate: 0.0,
        solve_seconds: 0.0,
        atol: options.atol,
        rtol: options.rtol,
    }
}

/// First iterate on `d` from a previous solution, or a guess, or zero.
fn initialize<S: OdeSystem>(
    d: &mut Discrete<'_>,
    sys: &S,
    from: Option<&Solution>,
    guess: Option<StateGuess<'_>>,
) -> Result<(), BvpError> {
    let lay = d.lay;
    let (mstar, n, kn, k) = (lay.mstar, lay.n, lay.local(), lay.k());
    let mut state = vec![0.0; mstar];
    let mut top = vec![0.0; n];
    let mut f = vec![0.0; n];
    if from.is_none() && guess.is_none() {
        return Ok(());
    }
    let nr = d.mesh.region_count();
    for r in 0..nr {
        let pts = d.mesh.points(r).to_vec();
        for (l, &x) in pts.iter().enumerate() {
            let idx = d.region_state[r] + l * mstar;
            if let Some(prev) = from {
                prev.warm(r, x, &mut state, &mut top)?;
            } else if let Some(g) = guess {
                g(x, r, &mut state);
            }
            d.z[idx..idx + mstar].copy_from_slice(&state);
        }
    }
    let points = lay.t.basis.points().to_vec();
    for q in 0..d.intervals.len() {
        let iv = d.intervals[q];
        for (s, &t) in points.iter().enumerate().take(k) {
            let x = iv.x + iv.h * t;
            if let Some(prev) = from {
                prev.warm(iv.region, x, &mut state, &mut top)?;
                d.w[q * kn + s * n..q * kn + (s + 1) * n].copy_from_slice(&top);
            } else if let Some(g) = guess {
                g(x, iv.region, &mut state);
                sys.rhs(x, iv.region, &state, &d.p, &mut f);
                if f.iter().any(|v| !v.is_finite()) {
                    return Err(BvpError::NonFinite {
                        function: "rhs",
                        x,
                        region: iv.region,
                    });
                }
                d.w[q * kn + s * n..q * kn + (s + 1) * n].copy_from_slice(&f);
            }
        }
    }
    Ok(())
}

/// Iterate on the halved mesh from the coarse solution (exact polynomial restriction).
fn interpolate_from(fine: &mut Discrete<'_>, coarse: &Discrete<'_>) {
    let lay = coarse.lay;
    let (mstar, n, kn) = (lay.mstar, lay.n, lay.local());
    let mut state = vec![0.0; mstar];
    let points = lay.t.basis.points().to_vec();
    for (q, iv) in coarse.intervals.iter().enumerate() {
        let zc = &coarse.z[iv.state..iv.state + mstar];
        let wc = &coarse.w[q * kn..(q + 1) * kn];
        for half in 0..2 {
            let fq = 2 * q + half;
            let fiv = fine.intervals[fq];
            match lay.sample(0.5 * half as f64) {
                Some(tab) => lay.state_with(tab, iv.h, zc, wc, &mut state),
                None => lay.state_at(0.5 * half as f64, iv.h, zc, wc, &mut state),
            }
            fine.z[fiv.state..fiv.state + mstar].copy_from_slice(&state);
            for (s, &t) in points.iter().enumerate() {
                let tc = 0.5 * (half as f64 + t);
                for i in 0..n {
                    let m = lay.orders[i];
                    fine.w[fq * kn + s * n + i] = lay.derivative_at(tc, iv.h, zc, wc, i, m);
                }
            }
        }
        // Right end of the region's last subinterval.
        let last = 2 * q + 1;
        let fiv = fine.intervals[last];
        lay.state_at(1.0, iv.h, zc, wc, &mut state);
        fine.z[fiv.state + mstar..fiv.state + 2 * mstar].copy_from_slice(&state);
    }
}

//! Solver properties over random linear systems of random mixed orders (1 to 3 components,
//! orders 1 to 4) with manufactured exact solutions (sums of a sine and an exponential with
//! random coefficients; the forcing is computed from them), under separated, periodic and
//! interface (jump) conditions, with analytic Jacobians:
//! - the tolerance contract: an `Ok` answer has `|e| <= atol + rtol |u|` for every state entry
//!   `u_i^(j)`, `j < m_i`, on a dense grid of points that are not mesh points;
//! - the bordered band LU (default) and faer's sparse LU give the same solution on one mesh.
//!
//! Regressions are kept in `tests/proptest-regressions/` (the convention of
//! `crates/analytic/tests/`). Run: `cargo test -p ringstiff-bvp --release --test
//! solver_properties`.

use std::f64::consts::PI;

use bvp::*;
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

/// `A sin(w x + phi) + B e^{c x}`, differentiated exactly.
#[derive(Debug, Clone, Copy)]
struct Wave {
    a: f64,
    w: f64,
    phi: f64,
    b: f64,
    c: f64,
}

impl Wave {
    fn derivative(&self, x: f64, j: usize) -> f64 {
        let jf = j as f64;
        self.a * self.w.powi(j as i32) * (self.w * x + self.phi + 0.5 * PI * jf).sin()
            + self.b * self.c.powi(j as i32) * (self.c * x).exp()
    }
}

/// A random linear system `u_i^(m_i) = s_i u_i + sum_q C_iq z_q + g_i(x)` on every region, with
/// its exact solution per region.
#[derive(Debug, Clone)]
struct Manufactured {
    orders: Vec<usize>,
    /// `[region][component]`.
    exact: Vec<Vec<Wave>>,
    /// `s_i`, chosen so that `(i w)^m - s` stays away from 0 (periodic problems are regular).
    shift: Vec<f64>,
    /// `[region]`, row-major `n x m*`.
    coupling: Vec<Vec<f64>>,
}

impl Manufactured {
    fn mstar(&self) -> usize {
        self.orders.iter().sum()
    }

    fn offsets(&self) -> Vec<usize> {
        let mut o = vec![0];
        for &m in &self.orders {
            o.push(o.last().unwrap() + m);
        }
        o
    }

    /// The exact state `(u_0, u_0', ..., u_1, ...)` at `x` in `region`.
    fn state(&self, region: usize, x: f64) -> Vec<f64> {
        let mut z = Vec::with_capacity(self.mstar());
        for (i, &m) in self.orders.iter().enumerate() {
            for j in 0..m {
                z.push(self.exact[region][i].derivative(x, j));
            }
        }
        z
    }

    /// `df/dz` of the system, row-major `n x m*`.
    fn jacobian(&self, region: usize) -> Vec<f64> {
        let (n, ms) = (self.orders.len(), self.mstar());
        let off = self.offsets();
        let mut j = self.coupling[region].clone();
        for i in 0..n {
            j[i * ms + off[i]] += self.shift[i];
        }
        j
    }

    fn rhs(&self, x: f64, region: usize, z: &[f64], f: &mut [f64]) {
        let (n, ms) = (self.orders.len(), self.mstar());
        let jac = self.jacobian(region);
        let ze = self.state(region, x);
        for i in 0..n {
            let m = self.orders[i];
            // g_i = u_i^(m_i) - (J z)_i at the exact solution; f = J z + g.
            let mut v = self.exact[region][i].derivative(x, m);
            for q in 0..ms {
                v += jac[i * ms + q] * (z[q] - ze[q]);
            }
            f[i] = v;
        }
    }

    fn system(&self) -> impl OdeSystem + '_ {
        let jacobians: Vec<Vec<f64>> = (0..self.exact.len()).map(|r| self.jacobian(r)).collect();
        FnSystem::with_regions(
            self.orders.clone(),
            move |x, r, z: &[f64], _p: &[f64], f: &mut [f64]| self.rhs(x, r, z, f),
        )
        .with_jacobian(
            move |_x, r, _z: &[f64], _p: &[f64], dfdz: &mut [f64], _dfdp: &mut [f64]| {
                dfdz.copy_from_slice(&jacobians[r])
            },
        )
        .linear()
    }
}

fn wave(periodic_over: Option<f64>) -> impl Strategy<Value = Wave> {
    (
        -2.0f64..2.0,
        1usize..4,
        0.5f64..4.0,
        0.0f64..(2.0 * PI),
        -2.0f64..2.0,
        -2.0f64..2.0,
    )
        .prop_map(move |(a, k, w, phi, b, c)| match periodic_over {
            // A periodic exact solution: integer frequency, no exponential.
            Some(l) => Wave {
                a,
                w: 2.0 * PI * k as f64 / l,
                phi,
                b: 0.0,
                c: 0.0,
            },
            None => Wave { a, w, phi, b, c },
        })
}

/// Orders of 1 to 3 components, each 1 to 4.
fn orders() -> impl Strategy<Value = Vec<usize>> {
    prop::collection::vec(1usize..=4, 1..=3)
}

fn manufactured(
    orders: Vec<usize>,
    regions: usize,
    periodic_over: Option<f64>,
) -> impl Strategy<Value = Manufactured> {
    let n = orders.len();
    let mstar: usize = orders.iter().sum();
    let exact = prop::collection::vec(prop::collection::vec(wave(periodic_over), n), regions);
    // Small couplings (row sums below 0.3) keep the problems regular.
    let coupling = prop::collection::vec(
        prop::collection::vec(-0.3f64..0.3, n * mstar)
            .prop_map(move |c| c.into_iter().map(|v| v / mstar as f64).collect::<Vec<_>>()),
        regions,
    );
    (exact, coupling).prop_map(move |(exact, coupling)| Manufactured {
        shift: orders
            .iter()
            .map(|&m| if m == 4 { -1.0 } else { 1.0 })
            .collect(),
        orders: orders.clone(),
        exact,
        coupling,
    })
}

/// Separated conditions from the exact solution: `u_i^(j)(a)` for `j < p_i`, `u_i^(j)(b)` for
/// `j < m_i - p_i` (a Hermite split, so that `u^(m) = g` alone is uniquely solvable).
fn separated_ends(sys: &Manufactured, split: &[usize], a: f64, b: f64) -> LinearConditions {
    let last = sys.exact.len() - 1;
    let mut bc = LinearConditions::new();
    for (i, &m) in sys.orders.iter().enumerate() {
        let p = split[i] % (m + 1);
        for j in 0..p {
            bc = bc.derivative(Endpoint::start(0), i, j, sys.exact[0][i].derivative(a, j));
        }
        for j in 0..m - p {
            bc = bc.derivative(
                Endpoint::end(last),
                i,
                j,
                sys.exact[last][i].derivative(b, j),
            );
        }
    }
    bc
}

/// Max over a dense off-mesh grid and every state entry of `|e| / (atol + rtol |u|)`.
fn contract_ratio(
    sol: &Solution,
    sys: &Manufactured,
    domain: &Domain,
    opts: &SolverOptions,
) -> f64 {
    let mut state = vec![0.0; sys.mstar()];
    let mut worst = 0.0f64;
    for r in 0..domain.regions() {
        let (a, b) = domain.region_bounds(r);
        for i in 0..400 {
            let x = a + (b - a) * (i as f64 + 0.381_966_011_250_105) / 400.0;
            sol.state_in_region(r, x, &mut state).unwrap();
            for (v, u) in state.iter().zip(sys.state(r, x)) {
                worst = worst.max((v - u).abs() / (opts.atol + opts.rtol * u.abs()));
            }
        }
    }
    worst
}

fn options(k: usize, log_tol: f64) -> SolverOptions {
    SolverOptions::default()
        .with_k(k)
        .unwrap()
        .with_tolerance(10f64.powf(log_tol))
        .unwrap()
}

/// `(dense error / tolerance, subintervals)` of the solve, or its refusal.
fn contract(
    sys: &Manufactured,
    bc: LinearConditions,
    domain: Domain,
    opts: &SolverOptions,
) -> Result<(f64, usize), BvpError> {
    let problem = Problem::new(sys.system(), bc, domain.clone()).unwrap();
    let sol = solve(&problem, opts)?;
    Ok((
        contract_ratio(&sol, sys, &domain, opts),
        sol.diagnostics().intervals,
    ))
}

fn check_contract(
    sys: &Manufactured,
    bc: LinearConditions,
    domain: Domain,
    opts: &SolverOptions,
) -> Result<(), TestCaseError> {
    let result = contract(sys, bc, domain, opts);
    // A refusal as unattainable is within the contract when it is the pointwise tolerance that is
    // tight: `atol` near a zero of a large `u^(j)` (`u''' ~ 1e4` for the periodic draws) below
    // its rounding floor (the survey below: 1 of 300 periodic draws, 2.7e-9 against 2.3e-9).
    if let Err(BvpError::Unattainable {
        requested,
        attainable,
        ..
    }) = &result
    {
        prop_assert!(
            attainable > requested && *requested < 1e-7,
            "refused as unattainable at a loose tolerance: {:?}",
            result.err()
        );
        return Ok(());
    }
    prop_assert!(
        result.is_ok(),
        "a regular linear problem refused: {:?}",
        result.err()
    );
    let (ratio, intervals) = result.unwrap();
    prop_assert!(
        ratio <= 1.0,
        "Ok with a dense error {ratio:.3}x the tolerance on {intervals} subintervals"
    );
    Ok(())
}

fn config(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases,
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(
            "tests/proptest-regressions/solver_properties.txt",
        ))),
        ..ProptestConfig::default()
    }
}

fn separated_case() -> impl Strategy<Value = (Manufactured, Vec<usize>, f64)> {
    orders().prop_flat_map(|o| {
        let n = o.len();
        (
            manufactured(o, 1, None),
            prop::collection::vec(0usize..5, n),
            0.5f64..2.0,
        )
    })
}

proptest! {
    #![proptest_config(config(96))]

    #[test]
    fn separated_conditions_meet_the_tolerance(
        (sys, split, len) in separated_case(),
        k in 3usize..=7,
        log_tol in -9.0f64..-4.0,
    ) {
        let bc = separated_ends(&sys, &split, 0.0, len);
        check_contract(&sys, bc, Domain::interval(0.0, len).unwrap(), &options(k, log_tol))?;
    }

    #[test]
    fn periodic_conditions_meet_the_tolerance(
        (sys, len) in orders().prop_flat_map(|o| (0.5f64..2.0).prop_flat_map(move |l| {
            (manufactured(o.clone(), 1, Some(l)), Just(l))
        })),
        k in 3usize..=7,
        log_tol in -9.0f64..-4.0,
    ) {
        let domain = Domain::interval(0.0, len).unwrap();
        let mut bc = LinearConditions::new();
        for (i, &m) in sys.orders.iter().enumerate() {
            for j in 0..m {
                bc = bc.periodic(&domain, i, j);
            }
        }
        check_contract(&sys, bc, domain, &options(k, log_tol))?;
    }

    #[test]
    fn interface_jumps_meet_the_tolerance(
        (sys, split, len) in orders().prop_flat_map(|o| {
            let n = o.len();
            (manufactured(o, 2, None), prop::collection::vec(0usize..5, n), 0.5f64..2.0)
        }),
        at in 0.2f64..0.8,
        k in 3usize..=7,
        log_tol in -9.0f64..-4.0,
    ) {
        let c = at * len;
        let mut bc = separated_ends(&sys, &split, 0.0, len);
        for (i, &m) in sys.orders.iter().enumerate() {
            for j in 0..m {
                let jump = sys.exact[1][i].derivative(c, j) - sys.exact[0][i].derivative(c, j);
                bc = bc.jump(0, i, j, jump);
            }
        }
        check_contract(&sys, bc, Domain::new(vec![0.0, c, len]).unwrap(), &options(k, log_tol))?;
    }
}

proptest! {
    #![proptest_config(config(48))]

    /// The same collocation equations on one mesh, factored by the bordered band LU and by
    /// faer's sparse LU (a general solver with its own pivoting and ordering), give the same
    /// solution to rounding (scaled by the condition estimate); periodic conditions exercise the
    /// band LU's border.
    #[test]
    fn band_lu_agrees_with_sparse_lu(
        (sys, split, len) in separated_case(),
        periodic in any::<bool>(),
        k in 2usize..=7,
        intervals in 1usize..12,
    ) {
        let (sys, domain, bc) = if periodic {
            // Reuse the coupling and shifts; a periodic exact solution over [0, len].
            let mut p = sys.clone();
            for w in &mut p.exact[0] {
                w.w = 2.0 * PI / len;
                w.b = 0.0;
            }
            let domain = Domain::interval(0.0, len).unwrap();
            let mut bc = LinearConditions::new();
            for (i, &m) in p.orders.iter().enumerate() {
                for j in 0..m {
                    bc = bc.periodic(&domain, i, j);
                }
            }
            (p, domain, bc)
        } else {
            let bc = separated_ends(&sys, &split, 0.0, len);
            (sys, Domain::interval(0.0, len).unwrap(), bc)
        };
        let problem = Problem::new(sys.system(), bc, domain.clone()).unwrap();
        let start = Start::default().mesh(Mesh::uniform(&domain, intervals));
        let solve_with = |solver| {
            let opts = SolverOptions { k, linear_solver: solver, ..Default::default() };
            solve_on_mesh(&problem, &opts, &start).unwrap()
        };
        let (band, sparse) = (solve_with(LinearSolver::Banded), solve_with(LinearSolver::SparseLu));
        let (yb, ys) = (band.states(), sparse.states());
        prop_assert_eq!((yb.nrows(), yb.ncols()), (ys.nrows(), ys.ncols()));
        let scale = (0..yb.ncols())
            .flat_map(|j| (0..yb.nrows()).map(move |i| (i, j)))
            .map(|(i, j)| yb[(i, j)].abs())
            .fold(1.0, f64::max);
        let cond = band.diagnostics().condition_estimate.max(1.0);
        let bound = 1e3 * f64::EPSILON * cond * scale;
        for j in 0..yb.ncols() {
            for i in 0..yb.nrows() {
                let d = (yb[(i, j)] - ys[(i, j)]).abs();
                prop_assert!(d <= bound, "node {j}, entry {i}: band {} vs sparse {} (bound {bound:e})",
                    yb[(i, j)], ys[(i, j)]);
            }
        }
        // And both between the nodes.
        for t in [0.123, 0.5, 0.877] {
            let x = t * len;
            for i in 0..sys.orders.len() {
                let d = (band.value(x, i, 0).unwrap() - sparse.value(x, i, 0).unwrap()).abs();
                prop_assert!(d <= bound);
            }
        }
    }
}

/// Not a test but a survey (ignored by default): of 300 random problems under each kind of
/// conditions, how many are refused, how many get an `Ok` above the tolerance on the dense grid,
/// and by how much. Run:
/// `cargo test -p ringstiff-bvp --release --test solver_properties -- --ignored --nocapture`.
#[test]
#[ignore]
fn survey_of_the_tolerance_contract() {
    use proptest::strategy::ValueTree;
    use proptest::test_runner::TestRunner;
    let mut runner = TestRunner::deterministic();
    let settings = (3usize..=7, -9.0f64..-4.0);
    for kind in ["separated", "periodic", "interface"] {
        let (mut refused, mut above, mut worst) = (0, 0, 0.0f64);
        for _ in 0..300 {
            let (k, log_tol) = settings.new_tree(&mut runner).unwrap().current();
            let opts = options(k, log_tol);
            let ((sys, split, len), at) = (separated_case(), 0.2f64..0.8)
                .new_tree(&mut runner)
                .unwrap()
                .current();
            let (sys, bc, domain) = match kind {
                "separated" => {
                    let bc = separated_ends(&sys, &split, 0.0, len);
                    (sys, bc, Domain::interval(0.0, len).unwrap())
                }
                "periodic" => {
                    let sys = (orders(), 0.5f64..2.0)
                        .prop_flat_map(|(o, l)| {
                            manufactured(o, 1, Some(l)).prop_map(move |m| (m, l))
                        })
                        .new_tree(&mut runner)
                        .unwrap()
                        .current();
                    let (sys, len) = sys;
                    let domain = Domain::interval(0.0, len).unwrap();
                    let mut bc = LinearConditions::new();
                    for (i, &m) in sys.orders.iter().enumerate() {
                        for j in 0..m {
                            bc = bc.periodic(&domain, i, j);
                        }
                    }
                    (sys, bc, domain)
                }
                _ => {
                    let two = manufactured(sys.orders.clone(), 2, None)
                        .new_tree(&mut runner)
                        .unwrap()
                        .current();
                    let c = at * len;
                    let mut bc = separated_ends(&two, &split, 0.0, len);
                    for (i, &m) in two.orders.iter().enumerate() {
                        for j in 0..m {
                            let jump =
                                two.exact[1][i].derivative(c, j) - two.exact[0][i].derivative(c, j);
                            bc = bc.jump(0, i, j, jump);
                        }
                    }
                    (two, bc, Domain::new(vec![0.0, c, len]).unwrap())
                }
            };
            match contract(&sys, bc, domain, &opts) {
                Ok((ratio, n)) => {
                    worst = worst.max(ratio);
                    if ratio > 1.0 {
                        above += 1;
                        println!(
                            "{kind}: {ratio:.2}x on {n} subintervals, k = {k}, tol = {:.1e}, \
                             orders {:?}",
                            opts.rtol, sys.orders
                        );
                    }
                }
                Err(e) => {
                    refused += 1;
                    println!("{kind}: refused {e}");
                }
            }
        }
        println!(
            "survey {kind}: 300 problems, {refused} refused, {above} Ok above tolerance, worst \
             dense error {worst:.2}x the tolerance"
        );
    }
}

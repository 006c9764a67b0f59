//! Independent references: special functions and closed forms the test-set problems need, each
//! computed here from its definition (nothing from the solver).

use std::f64::consts::PI;

/// The error function to about 1e-15: the series `erf x = 2/sqrt(pi) e^{-x^2} sum 2^n x^{2n+1} /
/// (1 3 ... (2n+1))` (positive terms, no cancellation) below 3, the continued fraction of `erfc`
/// above (Abramowitz and Stegun 7.1.6 and 7.1.14).
pub fn erf(x: f64) -> f64 {
    let a = x.abs();
    let v = if a < 3.0 {
        let mut term = a;
        let mut sum = a;
        let mut n = 0.0;
        while term > 1e-17 * sum {
            n += 1.0;
            term *= 2.0 * a * a / (2.0 * n + 1.0);
            sum += term;
        }
        2.0 / PI.sqrt() * (-a * a).exp() * sum
    } else {
        // erfc a = e^{-a^2}/sqrt(pi) / (a + (1/2)/(a + 1/(a + (3/2)/(a + ...)))), evaluated
        // from the tail.
        let mut frac = a;
        for k in (1..=60).rev() {
            frac = a + 0.5 * k as f64 / frac;
        }
        1.0 - (-a * a).exp() / PI.sqrt() / frac
    };
    v.copysign(x)
}

/// `theta` of the lower branch of Bratu's problem `u'' + lambda e^u = 0`, `u(0) = u(1) = 0`:
/// the smaller root of `theta = sqrt(2 lambda) cosh(theta / 4)`, by bisection below the fold
/// (`theta/4 tanh(theta/4) = 1`, `lambda_c = 3.513830719...`).
pub fn bratu_theta(lambda: f64) -> f64 {
    let f = |t: f64| t - (2.0 * lambda).sqrt() * (t / 4.0).cosh();
    // Fold: theta/4 = 1.19967864025773...
    let (mut lo, mut hi) = (0.0, 4.0 * 1.199_678_640_257_734);
    assert!(f(hi) > 0.0, "lambda below the fold");
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(mid) < 0.0 {
            lo = mid
        } else {
            hi = mid
        }
    }
    0.5 * (lo + hi)
}

/// Bratu's exact lower-branch state `(u, u')`: `u = -2 ln(cosh((x - 1/2) theta/2) / cosh(theta/4))`.
pub fn bratu_state(theta: f64, x: f64) -> Vec<f64> {
    let s = (x - 0.5) * theta / 2.0;
    vec![
        -2.0 * (s.cosh() / (theta / 4.0).cosh()).ln(),
        -theta * s.tanh(),
    ]
}

/// Gauss-Legendre nodes and weights on `[0, 1]`, by Newton on the Legendre polynomial.
fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut dp = 1.0;
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, x);
                for k in 2..=n {
                    let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
                    p0 = p1;
                    p1 = p2;
                }
                dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
                let dx = p1 / dp;
                x -= dx;
                if dx.abs() < 1e-16 {
                    break;
                }
            }
            let w = 2.0 / ((1.0 - x * x) * dp * dp);
            (0.5 * (1.0 + x), 0.5 * w)
        })
        .collect()
}

/// Troesch's problem `u'' = lambda sinh(lambda u)`, `u(0) = 0`, `u(1) = 1`, from its first
/// integral `u'^2 = s^2 + 4 sinh^2(lambda u / 2)`, `s = u'(0)`. With `2 sinh(lambda u/2) =
/// s sinh t` the solution is, exactly,
/// `x(t) = (1/lambda) int_0^t dtau / sqrt(1 + (s^2/4) sinh^2 tau)`, `u = (2/lambda) asinh((s/2) sinh t)`,
/// `u' = s cosh t`; `s` is fixed by `x(t_1) = 1` at `u(t_1) = 1`. The integrand is smooth, so
/// composite Gauss-Legendre is accurate to rounding. Returns `(x, [u, u'])` at `points + 1`
/// values of `t` equally spaced over `[0, t_1]` (denser in `x` where the layer is).
pub struct Troesch {
    lambda: f64,
    s: f64,
}

impl Troesch {
    const PANELS: usize = 400;

    pub fn new(lambda: f64) -> Self {
        let mut t = Self { lambda, s: 1.0 };
        // x(t_1) decreases as s grows: bisect on ln s.
        let (mut lo, mut hi) = (-200.0f64, 10.0f64);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            t.s = mid.exp();
            if t.x_end() > 1.0 {
                lo = mid
            } else {
                hi = mid
            }
        }
        t.s = (0.5 * (lo + hi)).exp();
        t
    }

    fn t_end(&self) -> f64 {
        ((2.0 / self.s) * (self.lambda / 2.0).sinh()).asinh()
    }

    fn integrand(&self, tau: f64) -> f64 {
        let q = 0.5 * self.s * tau.sinh();
        1.0 / (self.lambda * (1.0 + q * q).sqrt())
    }

    /// `x` at the panel ends of `[0, t_end]` split into `panels`.
    fn x_at(&self, panels: usize) -> Vec<(f64, f64)> {
        let gl = gauss_legendre(10);
        let te = self.t_end();
        let h = te / panels as f64;
        let mut out = Vec::with_capacity(panels + 1);
        let mut x = 0.0;
        out.push((0.0, 0.0));
        for p in 0..panels {
            let t0 = p as f64 * h;
            x += gl
                .iter()
                .map(|&(r, w)| w * h * self.integrand(t0 + r * h))
                .sum::<f64>();
            out.push((t0 + h, x));
        }
        out
    }

    fn x_end(&self) -> f64 {
        self.x_at(Self::PANELS).last().expect("panels").1
    }

    /// `u'(0)`.
    pub fn slope_at_zero(&self) -> f64 {
        self.s
    }

    /// Check points strictly inside `(0, 1)` with the exact state.
    pub fn points(&self) -> Vec<(f64, Vec<f64>)> {
        // Two quadrature panels per check point: the reference accuracy does not depend on it.
        let tx = self.x_at(2 * Self::PANELS);
        tx.iter()
            .skip(1)
            .step_by(2)
            .filter(|&&(_, x)| x > 0.0 && x < 1.0)
            .map(|&(t, x)| {
                let u = 2.0 / self.lambda * (0.5 * self.s * t.sinh()).asinh();
                (x, vec![u, self.s * t.cosh()])
            })
            .collect()
    }
}

/// Carrier's problem `eps u'' + 2 (1 - x^2) u + u^2 = 1`, `u(+-1) = 0`, which has several
/// solutions for small `eps` and no closed form, verified a posteriori by an independent
/// discretization: Chebyshev collocation on `n + 1` points (Trefethen, *Spectral Methods in
/// MATLAB*, ch. 6) with Newton started from the answer under test (`start`), on `n = 64, 128,
/// ..., 1024` until two successive `n` at which Newton converges agree to `1e-11` at the check
/// points. Newton from a
/// nearby point converges to the isolated true solution close to that answer, so an answer far
/// from every solution is not confirmed. Returns `[u, u']` at each of `xs`, or why not.
pub fn carrier_verified(
    eps: f64,
    start: &dyn Fn(f64) -> f64,
    xs: &[f64],
) -> Result<Vec<[f64; 2]>, String> {
    let mut previous: Option<Vec<[f64; 2]>> = None;
    for n in [64usize, 128, 256, 512, 1024] {
        // Newton may fail on an under-resolving n: try the next.
        let Ok(values) = chebyshev_carrier(eps, start, n, xs) else {
            previous = None;
            continue;
        };
        if let Some(prev) = &previous {
            let diff = prev
                .iter()
                .zip(&values)
                .map(|(a, b)| {
                    (a[0] - b[0])
                        .abs()
                        .max((a[1] - b[1]).abs() / (1.0 + b[1].abs()))
                })
                .fold(0.0f64, f64::max);
            if diff < 1e-11 {
                return Ok(values);
            }
        }
        previous = Some(values);
    }
    Err(format!(
        "Carrier eps = {eps}: Chebyshev collocation did not settle by n = 1024"
    ))
}

fn chebyshev_carrier(
    eps: f64,
    start: &dyn Fn(f64) -> f64,
    n: usize,
    xs: &[f64],
) -> Result<Vec<[f64; 2]>, String> {
    use faer::linalg::solvers::Solve;
    use faer::Mat;
    let x: Vec<f64> = (0..=n).map(|j| (PI * j as f64 / n as f64).cos()).collect();
    let c =
        |j: usize| if j == 0 || j == n { 2.0 } else { 1.0 } * if j & 1 == 0 { 1.0 } else { -1.0 };
    // First-derivative matrix with the negative-sum trick for the diagonal.
    let mut d = Mat::<f64>::zeros(n + 1, n + 1);
    for i in 0..=n {
        let mut row = 0.0;
        for j in 0..=n {
            if i != j {
                let v = c(i) / c(j) / (x[i] - x[j]);
                d[(i, j)] = v;
                row += v;
            }
        }
        d[(i, i)] = -row;
    }
    let d2 = &d * &d;
    let mut y = Mat::<f64>::from_fn(n + 1, 1, |i, _| start(x[i]));
    let mut converged = false;
    for _ in 0..40 {
        let d2y = &d2 * &y;
        let mut jac = Mat::<f64>::zeros(n + 1, n + 1);
        let mut f = Mat::<f64>::zeros(n + 1, 1);
        for i in 0..=n {
            if i == 0 || i == n {
                jac[(i, i)] = 1.0;
                f[(i, 0)] = y[(i, 0)];
                continue;
            }
            for j in 0..=n {
                jac[(i, j)] = eps * d2[(i, j)];
            }
            let yi = y[(i, 0)];
            jac[(i, i)] += 2.0 * (1.0 - x[i] * x[i]) + 2.0 * yi;
            f[(i, 0)] = eps * d2y[(i, 0)] + 2.0 * (1.0 - x[i] * x[i]) * yi + yi * yi - 1.0;
        }
        let dy = jac.partial_piv_lu().solve(&f);
        let (mut step, mut size) = (0.0f64, 1.0f64);
        for i in 0..=n {
            y[(i, 0)] -= dy[(i, 0)];
            step = step.max(dy[(i, 0)].abs());
            size = size.max(y[(i, 0)].abs());
        }
        if !step.is_finite() {
            return Err(format!(
                "Carrier eps = {eps}: Chebyshev Newton blew up (n = {n})"
            ));
        }
        if converged {
            break; // one more step after convergence: at the rounding floor
        }
        // Quadratic convergence: a step below 1e-10 leaves an error at the rounding floor (which
        // grows like n^2 and stalls a stricter test at large n).
        converged = step < 1e-10 * size;
    }
    if !converged {
        return Err(format!(
            "Carrier eps = {eps}: Chebyshev Newton did not converge (n = {n})"
        ));
    }
    let dy = &d * &y;
    // Barycentric interpolation on Chebyshev points (weights (-1)^j, halved at the ends).
    let interp = |v: &Mat<f64>, t: f64| {
        let (mut num, mut den) = (0.0, 0.0);
        for j in 0..=n {
            let diff = t - x[j];
            if diff == 0.0 {
                return v[(j, 0)];
            }
            let w = 1.0 / c(j) / diff;
            num += w * v[(j, 0)];
            den += w;
        }
        num / den
    };
    Ok(xs
        .iter()
        .map(|&t| [interp(&y, t), interp(&dy, t)])
        .collect())
}

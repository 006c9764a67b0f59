use bvp::*;
fn main() {
    let (al, w, kb, ps) = (3.121e-5f64, 4.068e-5f64, 0.04146f64, -1.0f64);
    let a1 = 2.0 + w / al;
    let a2 = 1.0 + (1.0 + kb - w) / al;
    let a3 = (1.0 - 2.0 * w) / al;
    let a4 = w / al;
    let a5 = (w - 1.0) / al;
    let h1 = a1 - a4 / a5;
    let h2 = a2 - a4 * a1 / a5 + a3 * a3 / a5;
    let h3 = a4 * a2 / a5;
    let h4 = a4 * a4 / a5;
    struct Eq6 {
        h1: f64,
        h2: f64,
        h3: f64,
        h4: f64,
        fd: bool,
    }
    impl OdeSystem for Eq6 {
        fn orders(&self) -> &[usize] {
            &[6]
        }
        fn is_linear(&self) -> bool {
            true
        }
        fn rhs(&self, _x: f64, _r: usize, z: &[f64], _p: &[f64], f: &mut [f64]) {
            f[0] = -self.h1 * z[4] - self.h2 * z[2] + self.h3 * z[0] - self.h4;
        }
        fn jacobian(
            &self,
            _x: f64,
            _r: usize,
            _z: &[f64],
            _p: &[f64],
            d: &mut [f64],
            _dp: &mut [f64],
        ) -> bool {
            if self.fd {
                return false;
            }
            d[0] = self.h3;
            d[2] = -self.h2;
            d[4] = -self.h1;
            true
        }
    }
    let sys = Eq6 {
        h1,
        h2,
        h3,
        h4,
        fd: std::env::var("FD").is_ok(),
    };
    let s = Endpoint::start(0);
    let e = Endpoint::end(0);
    let bc = LinearConditions::new()
        .row(vec![Term::new(s, 0, 1, 1.0)], 0.0)
        .row(vec![Term::new(s, 0, 3, 1.0)], ps)
        .row(vec![Term::new(s, 0, 5, 1.0)], -a1 * ps)
        .row(vec![Term::new(e, 0, 1, 1.0)], 0.0)
        .row(vec![Term::new(e, 0, 3, 1.0)], 0.0)
        .row(vec![Term::new(e, 0, 5, 1.0)], 0.0);
    let prob = Problem::new(
        sys,
        bc,
        Domain::interval(0.0, std::f64::consts::PI).unwrap(),
    )
    .unwrap();
    let refs = [
        (0.0, -0.0030143207106972879),
        (0.39269908169872414, -0.00024309029966633122),
        (0.7853981633974483, 0.00042046293004818219),
        (1.5707963267948966, 0.00026224656377469326),
        (3.141592653589793, 0.00026885764752175622),
    ];
    let ks: Vec<usize> = std::env::var("KS")
        .map(|s| s.split(",").map(|x| x.parse().unwrap()).collect())
        .unwrap_or((3..=7).collect());
    let tols: Vec<f64> = std::env::var("TOLS")
        .map(|s| s.split(",").map(|x| x.parse().unwrap()).collect())
        .unwrap_or(vec![1e-6, 1e-8, 1e-10, 1e-12]);
    for &k in &ks {
        for &tol in &tols {
            let mut opts = SolverOptions::default()
                .with_k(k)
                .unwrap()
                .with_tolerance(tol)
                .unwrap();
            if let Ok(n) = std::env::var("FIXN") {
                opts.initial_intervals = n.parse().unwrap();
                opts.atol = 1.0;
                opts.rtol = 1.0;
            }
            if std::env::var("ZONLY").is_ok() {
                opts = opts.controlling(vec![(0, 0)]);
                opts.atol = tol * 1e-3;
            }
            let t0 = std::time::Instant::now();
            let n = 20000;
            let mut sol = None;
            for _ in 0..n {
                sol = Some(solve(&prob, &opts));
            }
            let dt = t0.elapsed().as_secs_f64() / n as f64;
            match sol.unwrap() {
                Ok(sol) => {
                    let err = refs
                        .iter()
                        .map(|(t, z)| ((sol.value(*t, 0, 0).unwrap() - z) / z).abs())
                        .fold(0.0, f64::max);
                    let d = sol.diagnostics();
                    println!("k={k} tol={tol:e}: {:.1} us, N={}, passes={}, est={:.2e}, maxrel={:.2e}, cond={:.2e}", dt * 1e6, d.intervals, d.mesh_iterations, d.scaled_error_estimate, err, d.condition_estimate);
                }
                Err(e) => println!("k={k} tol={tol:e}: error {e}"),
            }
        }
    }
}
#[allow(dead_code)]
fn unused() {}

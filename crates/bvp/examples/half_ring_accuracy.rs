//! Off-mesh accuracy of the half-ring solves of `benches/half_ring.rs`, for the peer comparison
//! (`benches/peers/compare.sh`): Dodge's Eq. 6 on `[0, pi]` (`m = 6`) and the coupled Eq. 5
//! (`m = (4, 2)`), the paper's model at 400 rpm, with the bench's options (the error of `z`
//! controlled, `rtol = tol`, `atol = 1e-3 tol |P*|`), from the default start.
//!
//! Error: `max_theta |z - z_ref| / max_theta |z_ref|` over the 998 angles of
//! `data/reference/dodge-public-dense.json` (none but 0 and pi a mesh point; MATH.md section 6
//! in 40 digits), not at the bench's five reference angles, which are mesh points of the
//! uniform meshes and flatter collocation (superconvergence).
//!
//! Run: `cargo run --release -p ringstiff-bvp --example half_ring_accuracy`. One line per
//! configuration: `dense-error FORM k=K tol=TOL intervals=N max_error=E`.

use bvp::*;

struct Case {
    alpha2: f64,
    wbar2: f64,
    kbar: f64,
    pstar: f64,
    theta: Vec<f64>,
    z: Vec<f64>,
}

fn reference() -> Case {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../data/reference/dodge-public-dense.json"
    );
    let text = std::fs::read_to_string(path).expect("dense reference file");
    let v: serde_json::Value = serde_json::from_str(&text).expect("reference JSON");
    let c = &v["cases"][0];
    let num = |x: &serde_json::Value| x.as_str().expect("string").parse::<f64>().expect("number");
    let list = |key: &str| c[key].as_array().expect(key).iter().map(num).collect();
    Case {
        alpha2: num(&c["alpha2"]),
        wbar2: num(&c["wbar2"]),
        kbar: num(&c["kbar"]),
        pstar: num(&c["pstar"]),
        theta: list("theta"),
        z: list("z_complete_ring"),
    }
}

/// Eq. 5a and Eq. 6 coefficients (MATH.md sections 2 and 3): `[A1..A5, H1..H4]`.
fn coefficients(c: &Case) -> [f64; 9] {
    let (al, w, k) = (c.alpha2, c.wbar2, c.kbar);
    let a1 = 2.0 + w / al;
    let a2 = 1.0 + (1.0 + k - w) / al;
    let a3 = (1.0 - 2.0 * w) / al;
    let a4 = w / al;
    let a5 = (w - 1.0) / al;
    [
        a1,
        a2,
        a3,
        a4,
        a5,
        a1 - a4 / a5,
        a2 - a4 * a1 / a5 + a3 * a3 / a5,
        a4 * a2 / a5,
        a4 * a4 / a5,
    ]
}

fn options(k: usize, tol: f64, pstar: f64) -> SolverOptions {
    SolverOptions {
        k,
        rtol: tol,
        atol: tol * pstar.abs() * 1e-3,
        ..Default::default()
    }
    .controlling(vec![(0, 0)])
}

fn max_error(sol: &Solution, c: &Case) -> f64 {
    let scale = c.z.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    c.theta
        .iter()
        .zip(&c.z)
        .map(|(&t, &z)| (sol.value(t, 0, 0).expect("in domain") - z).abs() / scale)
        .fold(0.0, f64::max)
}

fn main() -> Result<(), BvpError> {
    let c = reference();
    let [a1, a2, a3, a4, a5, h1, h2, h3, h4] = coefficients(&c);
    let p = c.pstar;
    let (a, b) = (Endpoint::start(0), Endpoint::end(0));
    let domain = Domain::interval(0.0, std::f64::consts::PI)?;
    // Eq. 6: z^VI = -H1 z^IV - H2 z'' + H3 z - H4.
    let sixth = FnSystem::new(vec![6], move |_x, z: &[f64], _p: &[f64], f: &mut [f64]| {
        f[0] = -h1 * z[4] - h2 * z[2] + h3 * z[0] - h4
    })
    .with_jacobian(
        move |_x, _r, _z: &[f64], _p: &[f64], d: &mut [f64], _: &mut [f64]| {
            d[0] = h3;
            d[2] = -h2;
            d[4] = -h1;
        },
    )
    .constant_coefficients();
    let sixth_bc = LinearConditions::new()
        .derivative(a, 0, 1, 0.0)
        .derivative(a, 0, 3, p)
        .derivative(a, 0, 5, -a1 * p)
        .derivative(b, 0, 1, 0.0)
        .derivative(b, 0, 3, 0.0)
        .derivative(b, 0, 5, 0.0);
    let sixth = Problem::new(sixth, sixth_bc, domain.clone())?;
    // Eq. 5a: z'''' = -A1 z'' - A2 z - A3 psi' + A4, psi'' = (A4 psi + A3 z') / A5.
    let coupled = FnSystem::new(
        vec![4, 2],
        move |_x, z: &[f64], _p: &[f64], f: &mut [f64]| {
            f[0] = -a1 * z[2] - a2 * z[0] - a3 * z[5] + a4;
            f[1] = (a4 * z[4] + a3 * z[1]) / a5;
        },
    )
    .with_jacobian(
        move |_x, _r, _z: &[f64], _p: &[f64], d: &mut [f64], _: &mut [f64]| {
            d[2] = -a1;
            d[0] = -a2;
            d[5] = -a3;
            d[6 + 4] = a4 / a5;
            d[6 + 1] = a3 / a5;
        },
    )
    .constant_coefficients();
    let coupled_bc = LinearConditions::new()
        .derivative(a, 0, 1, 0.0)
        .derivative(a, 0, 3, p)
        .dirichlet(a, 1, 0.0)
        .derivative(b, 0, 1, 0.0)
        .derivative(b, 0, 3, 0.0)
        .dirichlet(b, 1, 0.0);
    let coupled = Problem::new(coupled, coupled_bc, domain)?;
    for k in 3..=7 {
        for tol in [1e-6, 1e-8, 1e-10] {
            let opts = options(k, tol, p);
            for (form, sol) in [
                ("eq6", solve(&sixth, &opts)),
                ("coupled", solve(&coupled, &opts)),
            ] {
                match sol {
                    Ok(s) => println!(
                        "dense-error {form} k={k} tol={tol:e} intervals={} max_error={:.2e}",
                        s.diagnostics().intervals,
                        max_error(&s, &c)
                    ),
                    Err(e) => println!("dense-error {form} k={k} tol={tol:e} refused: {e}"),
                }
            }
        }
    }
    Ok(())
}

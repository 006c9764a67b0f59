//! Jacobians of the user functions: the user's own, or forward differences.

use crate::conditions::{Conditions, EndValues};
use crate::error::BvpError;
use crate::problem::OdeSystem;

/// Forward-difference step for `v`. A system declared linear is differentiated with unit-scale
/// steps, which are exact for affine functions up to rounding.
fn step(v: f64, linear: bool) -> f64 {
    if linear {
        v.abs().max(1.0)
    } else {
        f64::EPSILON.sqrt() * v.abs().max(1.0)
    }
}

/// `df/dz` (`n x m*`) and `df/dp` (`n x np`) at `(x, z, p)`, where `f0 = f(x, z, p)`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn rhs_jacobian<S: OdeSystem>(
    sys: &S,
    x: f64,
    region: usize,
    z: &[f64],
    p: &[f64],
    f0: &[f64],
    dfdz: &mut Vec<f64>,
    dfdp: &mut Vec<f64>,
    work: &mut Vec<f64>,
) -> Result<(), BvpError> {
    let n = f0.len();
    let (mstar, np) = (z.len(), p.len());
    dfdz.clear();
    dfdz.resize(n * mstar, 0.0);
    dfdp.clear();
    dfdp.resize(n * np, 0.0);
    if !sys.jacobian(x, region, z, p, dfdz, dfdp) {
        let linear = sys.is_linear();
        work.resize(n + mstar + np, 0.0);
        let (f1, rest) = work.split_at_mut(n);
        let (zz, pp) = rest.split_at_mut(mstar);
        zz.copy_from_slice(z);
        pp.copy_from_slice(p);
        for c in 0..mstar {
            let d = step(z[c], linear);
            zz[c] = z[c] + d;
            sys.rhs(x, region, zz, pp, f1);
            zz[c] = z[c];
            for i in 0..n {
                dfdz[i * mstar + c] = (f1[i] - f0[i]) / d;
            }
        }
        for c in 0..np {
            let d = step(p[c], linear);
            pp[c] = p[c] + d;
            sys.rhs(x, region, zz, pp, f1);
            pp[c] = p[c];
            for i in 0..n {
                dfdp[i * np + c] = (f1[i] - f0[i]) / d;
            }
        }
    }
    if dfdz.iter().chain(dfdp.iter()).all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(BvpError::NonFinite {
            function: "rhs Jacobian",
            x,
            region,
        })
    }
}

/// `dg/dY` and `dg/dp` at `(Y, p)`, where `g0 = g(Y, p)`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn conditions_jacobian<C: Conditions>(
    cond: &C,
    y: &[f64],
    offsets: &[usize],
    mstar: usize,
    p: &[f64],
    g0: &[f64],
    dgdy: &mut Vec<f64>,
    dgdp: &mut Vec<f64>,
    x_report: f64,
) -> Result<(), BvpError> {
    let nc = g0.len();
    let (ny, np) = (y.len(), p.len());
    dgdy.clear();
    dgdy.resize(nc * ny, 0.0);
    dgdp.clear();
    dgdp.resize(nc * np, 0.0);
    let ends = EndValues::new(y, offsets, mstar);
    if !cond.jacobian(&ends, p, dgdy, dgdp) {
        let mut yy = y.to_vec();
        let mut pp = p.to_vec();
        let mut g1 = vec![0.0; nc];
        for c in 0..ny {
            let d = step(y[c], false);
            yy[c] = y[c] + d;
            cond.residual(&EndValues::new(&yy, offsets, mstar), &pp, &mut g1);
            yy[c] = y[c];
            for i in 0..nc {
                dgdy[i * ny + c] = (g1[i] - g0[i]) / d;
            }
        }
        for c in 0..np {
            let d = step(p[c], false);
            pp[c] = p[c] + d;
            cond.residual(&EndValues::new(&yy, offsets, mstar), &pp, &mut g1);
            pp[c] = p[c];
            for i in 0..nc {
                dgdp[i * np + c] = (g1[i] - g0[i]) / d;
            }
        }
    }
    if dgdy.iter().chain(dgdp.iter()).all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(BvpError::NonFinite {
            function: "conditions Jacobian",
            x: x_report,
            region: 0,
        })
    }
}

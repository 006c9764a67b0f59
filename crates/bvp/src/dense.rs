//! Fast dense evaluation: every subinterval's pieces of the solution as Chebyshev series.
//!
//! On a subinterval, `u_i^(j)(t) = sum_p z_(j+p) h^p t^p / p! + h^(m-j) sum_s w_s J_(m-j)(t, s)`
//! and `int_0^t u_i = h [sum_p z_p h^p t^(p+1) / (p+1)! + h^m sum_s w_s J_(m+1)(t, s)]` are
//! polynomials in `t` of degree below `D = max m + k + 1`. The tables hold the Chebyshev
//! coefficients on `[0, 1]` of `t^p / p!` and of every `J_q(., s)` (interpolated at `D + 1`
//! Chebyshev points from the stable evaluation of [`crate::basis`], exact to rounding), so a
//! subinterval's series is a linear combination of table rows (about `(k + m) D` flops per
//! piece), and a value costs one Clenshaw recurrence of length `D`: tens of nanoseconds instead
//! of the quadrature of the repeated integrals (`2 N k` divisions).

use crate::basis::{taylor, Basis};
use crate::layout::Layout;

/// Chebyshev coefficients on `[0, 1]` of the basis pieces, for one `(k, max m)`.
#[derive(Debug, Clone)]
pub(crate) struct ChebTables {
    /// Number of coefficients per series, `D + 1`.
    pub len: usize,
    /// `t^p / p!`, `p <= max m + 1`: row `p`.
    pub taylor: Vec<f64>,
    /// `J_q(., s)`, `q <= max m + 1`: row `q k + s`.
    pub j: Vec<f64>,
}

/// Chebyshev coefficients (first halved, so that the series is `sum c_n T_n`) of `f` on
/// `[0, 1]`, interpolated at `len` Chebyshev points.
fn coefficients(len: usize, f: impl Fn(f64) -> f64) -> Vec<f64> {
    let nf = len as f64;
    let values: Vec<f64> = (0..len)
        .map(|l| {
            let theta = std::f64::consts::PI * (l as f64 + 0.5) / nf;
            f(0.5 * (1.0 + theta.cos()))
        })
        .collect();
    (0..len)
        .map(|n| {
            let s: f64 = values
                .iter()
                .enumerate()
                .map(|(l, v)| v * (std::f64::consts::PI * n as f64 * (l as f64 + 0.5) / nf).cos())
                .sum();
            let c = 2.0 * s / nf;
            if n == 0 {
                0.5 * c
            } else {
                c
            }
        })
        .collect()
}

impl ChebTables {
    pub fn new(basis: &Basis, mmax: usize) -> Self {
        let k = basis.k();
        let len = mmax + k + 2;
        let taylor_rows = (0..=mmax + 1)
            .flat_map(|p| coefficients(len, move |t| taylor(t, p)))
            .collect();
        let j = (0..=mmax + 1)
            .flat_map(|q| (0..k).map(move |s| (q, s)))
            .flat_map(|(q, s)| coefficients(len, |t| basis.integral(q, t, s)))
            .collect();
        Self {
            len,
            taylor: taylor_rows,
            j,
        }
    }
}

/// `sum c_n T_n(2 t - 1)` by Clenshaw's recurrence.
pub(crate) fn clenshaw(c: &[f64], t: f64) -> f64 {
    let x2 = 2.0 * (2.0 * t - 1.0);
    let (mut b1, mut b2) = (0.0, 0.0);
    for &cn in c[1..].iter().rev() {
        let b0 = cn + x2 * b1 - b2;
        b2 = b1;
        b1 = b0;
    }
    c[0] + 0.5 * x2 * b1 - b2
}

/// The series of one subinterval: per component `i`, `m_i + 2` series (slot 0 the integral from
/// the subinterval's left end, slot `1 + j` the derivative `j <= m_i`), `len` coefficients each.
pub(crate) fn interval_series(lay: &Layout, h: f64, z: &[f64], w: &[f64], out: &mut Vec<f64>) {
    let t = lay.t.cheb();
    let (k, n, len) = (lay.k(), lay.n, t.len);
    for (i, &m) in lay.orders.iter().enumerate() {
        let off = lay.offsets[i];
        // Slot 0: h [sum_p z_p h^p T_(p+1) + h^m sum_s w_s J_(m+1)].
        for slot in 0..m + 2 {
            let base = out.len();
            out.resize(base + len, 0.0);
            let series = &mut out[base..];
            let (first, shift, q, scale) = if slot == 0 {
                (0, 1, m + 1, h)
            } else {
                (slot - 1, 0, m - (slot - 1), 1.0)
            };
            let mut hp = 1.0;
            for p in 0..m - first {
                let zc = z[off + first + p] * hp * scale;
                let row = &t.taylor[(p + shift) * len..(p + shift + 1) * len];
                for (o, r) in series.iter_mut().zip(row) {
                    *o += zc * r;
                }
                hp *= h;
            }
            let hq = h.powi(q as i32 - if slot == 0 { 1 } else { 0 }) * scale;
            for s in 0..k {
                let ws = w[s * n + i] * hq;
                let row = &t.j[(q * k + s) * len..(q * k + s + 1) * len];
                for (o, r) in series.iter_mut().zip(row) {
                    *o += ws * r;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::layout::Tables;
    use std::sync::Arc;

    #[test]
    fn series_agree_with_the_direct_evaluation() {
        for (orders, k) in [
            (vec![6], 7),
            (vec![4, 2], 7),
            (vec![2, 1], 3),
            (vec![11], 7),
        ] {
            let mmax = *orders.iter().max().unwrap();
            let lay = Layout::new(&orders, 0, Arc::new(Tables::new(k, mmax)));
            let z: Vec<f64> = (0..lay.mstar).map(|i| 0.3 - 0.17 * i as f64).collect();
            let w: Vec<f64> = (0..lay.local()).map(|i| (i as f64 * 0.7).sin()).collect();
            let h = 0.37;
            let mut out = Vec::new();
            interval_series(&lay, h, &z, &w, &mut out);
            let len = lay.t.cheb().len;
            for &t in &[0.0, 0.013, 0.31, 0.5, 0.77, 1.0] {
                let mut base = 0;
                for (i, &m) in orders.iter().enumerate() {
                    let int = clenshaw(&out[base..base + len], t);
                    let direct = lay.partial_integral(t, h, &z, &w, i);
                    assert!(
                        (int - direct).abs() < 1e-14,
                        "{orders:?} t={t}: {int} vs {direct}"
                    );
                    for j in 0..=m {
                        let s = &out[base + (1 + j) * len..base + (2 + j) * len];
                        let v = clenshaw(s, t);
                        let d = lay.derivative_at(t, h, &z, &w, i, j);
                        assert!(
                            (v - d).abs() <= 1e-13 * (1.0 + d.abs()),
                            "{orders:?} i={i} j={j} t={t}: {v} vs {d}"
                        );
                    }
                    base += (m + 2) * len;
                }
            }
        }
    }
}

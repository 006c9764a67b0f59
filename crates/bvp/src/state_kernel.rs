//! The state of one component at one point of a subinterval, by loops of fixed length: the
//! kernel of [`Layout::state_with`](crate::layout::Layout::state_with) (error estimation, mesh
//! transfer) and of the states at the collocation points (`local::state_at_point`: the
//! rounding probe, Newton's residuals), and of the continuity residual at a subinterval's end,
//! for orders `m <= 8` and `k <= 8`.
//!
//! Derivative `j < m` of a component of order `m` is
//! `sum_(p < m - j) term(z_(j+p), p) + h^(m-j) sum_(s < 8) w_s J_(m-j)(t, s)`, with the local
//! values `w` and the table of `J_q(t, s)` padded with zeros past `k`. With `m` a constant the
//! loops unroll into straight-line code with no bounds checks. The loops they replace ran
//! over slices of varying length, and their loop control was most of the instructions of a
//! sweep's state evaluations (`valgrind --tool=callgrind` on `ringstiff sweep`, 14 instructions
//! per multiply-add). Each sum is taken in the same order as before (ascending `p`, then
//! ascending `s`; the padding adds exact zeros), so the values are the same.

/// `$kernel::<M>(args)` for the order `$m` as a constant `M` in `1..=8`; a larger order returns
/// `false` from the calling function.
macro_rules! by_order {
    ($m:expr, $kernel:ident($($arg:expr),*)) => {
        match $m {
            1 => $kernel::<1>($($arg),*),
            2 => $kernel::<2>($($arg),*),
            3 => $kernel::<3>($($arg),*),
            4 => $kernel::<4>($($arg),*),
            5 => $kernel::<5>($($arg),*),
            6 => $kernel::<6>($($arg),*),
            7 => $kernel::<7>($($arg),*),
            8 => $kernel::<8>($($arg),*),
            _ => return false,
        }
    };
}

/// Padded length of the `s` loop (`k <= PAD`); orders up to `PAD` use the kernel.
pub(crate) const PAD: usize = 8;

/// `table[q][s] = J_q(t, s)` for `q <= PAD`, `s < PAD`, zero past `k` and the largest order.
pub(crate) type Padded = [[f64; PAD]; PAD + 1];

/// The padded table of `j(q, s)` for `q <= mmax`, `s < k` (all zero if `k` or `mmax` exceeds
/// [`PAD`]: the kernel is then not used).
pub(crate) fn padded(k: usize, mmax: usize, j: impl Fn(usize, usize) -> f64) -> Padded {
    let mut table = [[0.0; PAD]; PAD + 1];
    if k <= PAD && mmax <= PAD {
        for (q, row) in table.iter_mut().enumerate().take(mmax + 1) {
            for (s, v) in row.iter_mut().enumerate().take(k) {
                *v = j(q, s);
            }
        }
    }
    table
}

/// Derivatives `0..m` of one component into `out[..m]`, from its left values `z[..m]`, its
/// padded local values `w`, the padded `table` at the point, the powers `hp[q] = h^q` and the
/// Taylor term `term(z_(j+p), p)`. `false`, with nothing written, for `m > PAD`.
#[inline]
pub(crate) fn component_state(
    m: usize,
    z: &[f64],
    w: &[f64; PAD],
    table: &Padded,
    hp: &[f64],
    term: impl Fn(f64, usize) -> f64,
    out: &mut [f64],
) -> bool {
    by_order!(m, fixed(z, w, table, hp, term, out));
    true
}

#[inline(always)]
fn fixed<const M: usize>(
    z: &[f64],
    w: &[f64; PAD],
    table: &Padded,
    hp: &[f64],
    term: impl Fn(f64, usize) -> f64,
    out: &mut [f64],
) {
    let (z, hp, out) = (&z[..M], &hp[..=M], &mut out[..M]);
    for j in 0..M {
        let q = M - j;
        let mut taylor = 0.0;
        for p in 0..q {
            taylor += term(z[j + p], p);
        }
        let mut integral = 0.0;
        for (ws, js) in w.iter().zip(&table[q]) {
            integral += ws * js;
        }
        out[j] = taylor + hp[q] * integral;
    }
}

/// The continuity residual of one component of order `m` into `e[..m]`:
/// `e_j = zr_j - sum_(p < m-j) zl_(j+p) hf[p] - hp[m-j] sum_s J_(m-j)(1, s) w_s`, the
/// subtractions in the order of the loop it replaces (`local::continuity_residual`), with
/// `table` the padded `J_q(1, s)`. `false`, with nothing written, for `m > PAD`.
#[allow(clippy::too_many_arguments)]
#[inline]
pub(crate) fn component_end_residual(
    m: usize,
    zl: &[f64],
    zr: &[f64],
    w: &[f64; PAD],
    table: &Padded,
    hp: &[f64],
    hf: &[f64],
    e: &mut [f64],
) -> bool {
    by_order!(m, end_fixed(zl, zr, w, table, hp, hf, e));
    true
}

#[inline(always)]
fn end_fixed<const M: usize>(
    zl: &[f64],
    zr: &[f64],
    w: &[f64; PAD],
    table: &Padded,
    hp: &[f64],
    hf: &[f64],
    e: &mut [f64],
) {
    let (zl, zr, hp, hf, e) = (&zl[..M], &zr[..M], &hp[..=M], &hf[..M], &mut e[..M]);
    for j in 0..M {
        let q = M - j;
        let mut v = zr[j];
        for p in 0..q {
            v -= zl[j + p] * hf[p];
        }
        let mut acc = 0.0;
        for (js, ws) in table[q].iter().zip(w) {
            acc += js * ws;
        }
        e[j] = v - hp[q] * acc;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against the loops it replaces, for every order and a short `k`.
    #[test]
    fn matches_the_loops_over_slices() {
        let k = 5;
        let j = |q: usize, s: usize| 0.1 * (q as f64 + 1.0) - 0.03 * (s as f64) * (q as f64);
        let table = padded(k, PAD, j);
        let mut w = [0.0; PAD];
        for (s, v) in w.iter_mut().enumerate().take(k) {
            *v = 1.0 / (s as f64 + 1.5);
        }
        let hp: Vec<f64> = (0..=PAD).map(|q| 0.7f64.powi(q as i32)).collect();
        let z: Vec<f64> = (0..PAD).map(|p| (p as f64 * 0.9).sin()).collect();
        let ht = |p: usize| 0.3f64.powi(p as i32) / (1..=p).product::<usize>().max(1) as f64;
        for m in 1..=PAD {
            let mut out = vec![f64::NAN; m];
            assert!(component_state(
                m,
                &z,
                &w,
                &table,
                &hp,
                |zv, p| zv * ht(p),
                &mut out
            ));
            for (jd, &got) in out.iter().enumerate() {
                let q = m - jd;
                let taylor: f64 = (0..q).map(|p| z[jd + p] * ht(p)).sum();
                let integral: f64 = (0..k).map(|s| w[s] * j(q, s)).sum();
                assert_eq!(got, taylor + hp[q] * integral, "m {m}, derivative {jd}");
            }
        }
        let mut out = vec![0.0; PAD + 1];
        assert!(!component_state(
            PAD + 1,
            &z,
            &w,
            &table,
            &hp,
            |zv, _| zv,
            &mut out
        ));
    }

    /// The continuity residual against the loop it replaces.
    #[test]
    fn the_end_residual_matches_its_loop() {
        let k = 6;
        let j = |q: usize, s: usize| 0.2 / (q as f64 + s as f64 + 1.0);
        let table = padded(k, PAD, j);
        let mut w = [0.0; PAD];
        for (s, v) in w.iter_mut().enumerate().take(k) {
            *v = (s as f64 * 1.3).cos();
        }
        let hp: Vec<f64> = (0..=PAD).map(|q| 0.4f64.powi(q as i32)).collect();
        let hf: Vec<f64> = (0..=PAD)
            .map(|p| 0.4f64.powi(p as i32) / (p + 1) as f64)
            .collect();
        let zl: Vec<f64> = (0..PAD).map(|p| 1.0 / (p as f64 + 2.0)).collect();
        let zr: Vec<f64> = (0..PAD).map(|p| (p as f64).sqrt()).collect();
        for m in 1..=PAD {
            let mut e = vec![f64::NAN; m];
            assert!(component_end_residual(
                m, &zl, &zr, &w, &table, &hp, &hf, &mut e
            ));
            for (jd, &got) in e.iter().enumerate() {
                let q = m - jd;
                let mut v = zr[jd];
                for p in 0..q {
                    v -= zl[jd + p] * hf[p];
                }
                let acc: f64 = (0..k).map(|s| j(q, s) * w[s]).sum();
                assert_eq!(got, v - hp[q] * acc, "m {m}, derivative {jd}");
            }
        }
    }
}

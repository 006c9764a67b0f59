//! The modal decomposition of Eq. 6 from an eigensolver (independent of the cubic formula).
//!
//! The six roots of the characteristic polynomial of Eq. 6 (Eq. 9),
//! `P6(q) = q^6 + H1 q^4 + H2 q^2 - H3`, are the eigenvalues of its 6x6 companion matrix,
//! computed with faer's nonsymmetric eigensolver and polished by Newton's method on `P6`.
//! A homogeneous solution of Eq. 6 with state `y = (z, z', ..., z^V)` decomposes as
//! `y(theta) - y_p = sum_j c_j(theta) (1, q_j, ..., q_j^5)`, `c_j(theta) = c_j e^{q_j theta}`, and
//! the coefficient `c_j(theta) = sum_r W[j][r] (y_r(theta) - y_{p,r})` is read off with the rows
//! of `W = V^{-1}`, `V[r][j] = q_j^r`. Row `j` of `W` holds the coefficients of the Lagrange
//! polynomial `L_j(q) = prod_{k != j} (q - q_k) / (q_j - q_k)`, since `sum_r W[j][r] q_i^r =
//! L_j(q_i) = delta_ij`.

use crate::error::FormulationError;
use faer::Mat;
use num_complex::Complex64;
use shell::Coefficients;
use shell::{Method, Regime};

/// The six roots of `P6(q) = q^6 + H1 q^4 + H2 q^2 - H3` (Eq. 9) in the subcritical regime,
/// grouped as the Dodge closure needs them, with the rows of the inverse Vandermonde matrix.
#[derive(Debug, Clone, PartialEq)]
pub struct Modes {
    /// All six roots, sorted by real part (then imaginary part): `[-a2 -+ i b2, -+ i b1,
    /// a2 -+ i b2]` in the notation of Eq. 15.
    pub roots: Vec<[f64; 2]>,
    /// The root `a2 + i b2` (`Re q > 0`, `Im q > 0`) of the pair that grows away from the load.
    pub growing: Complex64,
    /// The root `i b1` (`Im q > 0`) of the long wave.
    pub long_wave: Complex64,
    /// The root `-a2 + i b2` (`Re q < 0`, `Im q > 0`) of the pair that decays away from the load.
    pub decaying: Complex64,
    /// Largest `|P6(q)| / (|q|^6 + |H1| |q|^4 + |H2| |q|^2 + |H3|)` over the six roots after
    /// polishing (the relative backward error of the roots).
    pub residual: f64,
    rows_growing: [Complex64; 6],
    rows_long_wave: [Complex64; 6],
    rows_decaying: [Complex64; 6],
}

impl Modes {
    /// The roots for the coefficients `c`.
    ///
    /// # Errors
    /// [`FormulationError::Static`] at `Omega = 0`; [`FormulationError::NotSubcritical`] at or
    /// past the critical speed (the Dodge closure needs one imaginary pair and two complex
    /// pairs off the imaginary axis); [`FormulationError::Eigen`] if the eigensolver fails.
    pub fn new(c: &Coefficients) -> Result<Self, FormulationError> {
        match c.regime() {
            Regime::Static => {
                return Err(FormulationError::Static {
                    method: Method::CollocDodge,
                })
            }
            Regime::Subcritical => {}
            regime => {
                return Err(FormulationError::NotSubcritical {
                    method: Method::CollocDodge,
                    regime,
                    discriminant: c.discriminant(),
                    wbar2: c.wbar2,
                    critical_wbar2: c.critical_wbar2.unwrap_or(1.0),
                })
            }
        }
        // Companion matrix of q^6 + c5 q^5 + ... + c0: ones on the subdiagonal, -c in the last
        // column. Here c4 = H1, c2 = H2, c0 = -H3 and the odd coefficients vanish.
        let coeffs = [-c.h3, 0.0, c.h2, 0.0, c.h1, 0.0];
        let companion = Mat::<f64>::from_fn(6, 6, |i, j| {
            if j == 5 {
                -coeffs[i]
            } else if i == j + 1 {
                1.0
            } else {
                0.0
            }
        });
        let eig = companion
            .eigenvalues()
            .map_err(|_| FormulationError::Eigen {
                reason: "the QR iteration did not converge".to_string(),
            })?;
        let mut roots: Vec<Complex64> = eig
            .into_iter()
            .map(|q| polish(c, Complex64::new(q.re, q.im)))
            .collect();
        if roots.len() != 6
            || roots
                .iter()
                .any(|q| !(q.re.is_finite() && q.im.is_finite()))
        {
            return Err(FormulationError::Eigen {
                reason: "the companion eigensolver returned non-finite roots".into(),
            });
        }
        roots.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
        let residual = roots
            .iter()
            .map(|&q| relative_residual(c, q))
            .fold(0.0, f64::max);
        // Left pair (Re < 0), imaginary pair, right pair (Re > 0).
        let decaying = upper(roots[0], roots[1]);
        let long_wave = upper(roots[2], roots[3]);
        let growing = upper(roots[4], roots[5]);
        let separated = decaying.re < 0.0
            && growing.re > 0.0
            && long_wave.re.abs() < 1e-6 * growing.re
            && long_wave.im > 0.0;
        if !separated {
            return Err(FormulationError::NotSubcritical {
                method: Method::CollocDodge,
                regime: Regime::Supercritical,
                discriminant: c.discriminant(),
                wbar2: c.wbar2,
                critical_wbar2: c.critical_wbar2.unwrap_or(1.0),
            });
        }
        // The imaginary pair: make it exactly conjugate and on the axis (q = +-i b1).
        let b1 = 0.5 * (roots[3].im - roots[2].im).abs();
        let long_wave = Complex64::new(0.0, b1);
        roots[2] = long_wave.conj();
        roots[3] = long_wave;
        let all: [Complex64; 6] = [
            decaying.conj(),
            decaying,
            long_wave.conj(),
            long_wave,
            growing.conj(),
            growing,
        ];
        Ok(Self {
            roots: roots.iter().map(|q| [q.re, q.im]).collect(),
            growing,
            long_wave,
            decaying,
            residual,
            rows_growing: lagrange_row(&all, 5),
            rows_long_wave: lagrange_row(&all, 3),
            rows_decaying: lagrange_row(&all, 1),
        })
    }

    /// `b1` of Eq. 15 (the long wave `cos b1 theta`).
    pub fn b1(&self) -> f64 {
        self.long_wave.im
    }

    /// `a2` of Eq. 15.
    pub fn a2(&self) -> f64 {
        self.growing.re
    }

    /// `b2` of Eq. 15.
    pub fn b2(&self) -> f64 {
        self.growing.im
    }

    /// The complex row `W[j]` (so that `c_j = sum_r W[j][r] (y_r - y_p,r)`) for the upper root of
    /// the growing pair (`a2 + i b2`).
    pub fn row_growing(&self) -> &[Complex64; 6] {
        &self.rows_growing
    }

    /// The row for `i b1`.
    pub fn row_long_wave(&self) -> &[Complex64; 6] {
        &self.rows_long_wave
    }

    /// The row for `-a2 + i b2`.
    pub fn row_decaying(&self) -> &[Complex64; 6] {
        &self.rows_decaying
    }
}

/// Of a conjugate pair, the member with `Im >= 0`.
fn upper(a: Complex64, b: Complex64) -> Complex64 {
    if a.im >= b.im {
        a
    } else {
        b
    }
}

fn p6(c: &Coefficients, q: Complex64) -> (Complex64, Complex64) {
    let q2 = q * q;
    let value = ((q2 + c.h1) * q2 + c.h2) * q2 - c.h3;
    let slope = q * ((q2 * 6.0 + 4.0 * c.h1) * q2 + 2.0 * c.h2);
    (value, slope)
}

fn relative_residual(c: &Coefficients, q: Complex64) -> f64 {
    let r = q.norm_sqr();
    let scale = r * r * r + c.h1.abs() * r * r + c.h2.abs() * r + c.h3.abs();
    p6(c, q).0.norm() / scale
}

/// Newton's method on `P6`, keeping the iterate with the smallest residual.
fn polish(c: &Coefficients, mut q: Complex64) -> Complex64 {
    let mut best = (p6(c, q).0.norm(), q);
    for _ in 0..6 {
        let (v, d) = p6(c, q);
        if d.norm() == 0.0 {
            break;
        }
        q -= v / d;
        let r = p6(c, q).0.norm();
        if !r.is_finite() {
            break;
        }
        if r < best.0 {
            best = (r, q);
        } else {
            break;
        }
    }
    best.1
}

/// The coefficients of `L_j(q) = prod_{k != j} (q - q_k) / (q_j - q_k)`, lowest degree first.
fn lagrange_row(q: &[Complex64; 6], j: usize) -> [Complex64; 6] {
    let mut poly = [Complex64::new(0.0, 0.0); 6];
    poly[0] = Complex64::new(1.0, 0.0);
    let mut degree = 0;
    let mut denominator = Complex64::new(1.0, 0.0);
    for (k, &qk) in q.iter().enumerate() {
        if k == j {
            continue;
        }
        // poly *= (q - qk)
        degree += 1;
        for r in (0..=degree).rev() {
            let shifted = if r > 0 {
                poly[r - 1]
            } else {
                Complex64::new(0.0, 0.0)
            };
            poly[r] = shifted - qk * poly[r];
        }
        denominator *= q[j] - qk;
    }
    poly.map(|p| p / denominator)
}

#[cfg(test)]
mod tests {
    use super::*;
    use shell::Groups;

    #[test]
    fn rows_invert_the_vandermonde_matrix() {
        let g = Groups::new(3.121e-5, 4.068e-5, 0.04146, -1.0).unwrap();
        let m = Modes::new(&Coefficients::new(&g)).unwrap();
        for (row, q) in [
            (m.row_growing(), m.growing),
            (m.row_long_wave(), m.long_wave),
            (m.row_decaying(), m.decaying),
        ] {
            for &[re, im] in &m.roots {
                let qi = Complex64::new(re, im);
                let mut acc = Complex64::new(0.0, 0.0);
                let mut power = Complex64::new(1.0, 0.0);
                for w in row {
                    acc += w * power;
                    power *= qi;
                }
                let expected = if (qi - q).norm() < 1e-12 { 1.0 } else { 0.0 };
                assert!((acc - expected).norm() < 1e-12, "L({qi}) = {acc}");
            }
        }
        assert!(m.residual < 1e-14);
        // Public case 1 of the reference data.
        assert!((m.b1() - 0.0319238842373295).abs() < 1e-12);
        assert!((m.a2() - 4.17406746073213).abs() < 1e-12);
        assert!((m.b2() - 4.36738641919242).abs() < 1e-12);
    }
}

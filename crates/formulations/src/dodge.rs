//! The Dodge closure: the twelve conditions on Eq. 6 whose solution is Eq. 15.

use crate::complete_ring::{collect, jump, periodic};
use crate::modes::Modes;
use bvp::{Endpoint, LinearConditions, Term};
use num_complex::Complex64;
use shell::Coefficients;

/// The twelve conditions of the Dodge closure on `[-pi, 0, pi]` (docs/MATH.md section 5), whose
/// solution of Eq. 6 is Eq. 15 (with the constants of Eq. 14):
///
/// - 13a-d at the load: `[z] = [z'] = [z''] = 0`, `[z'''] = 2 P*`;
/// - 13e-f: `z(pi) = z(-pi)`, `z'(pi) = z'(-pi)`;
/// - the closure, on the modal coefficients `c_j(theta) = W_j . (y(theta) - y_p)` of
///   `y - y_p = sum_j c_j(theta) (1, q_j, .., q_j^5)` ([`Modes`]): zero coefficients on the two
///   modes with `Re q > 0` right of the load (`C3 = C4 = 0` in the paper), zero on the two with
///   `Re q < 0` left of it (the mirror image), and equal coefficients at `0+` and `0-` on the two
///   `+-i b1` modes (one long wave `C1 cos b1 theta + C2 sin b1 theta` shared across the load).
///
/// For a solution of Eq. 6 on a region, `c_j(theta) = c_j(0) e^{q_j theta}`, so "zero at `0+`"
/// (docs/MATH.md's wording) and "zero at `pi-`" are the same condition. This function imposes the
/// growing modes' conditions where those modes are largest, at `pi-` and `-pi+`: the problem is
/// then well conditioned. Imposed at the load ([`conditions_at_load`]) the same closure has a
/// condition number of order `e^{2 a2 pi}` (about `1e11` for the paper's model: a perturbation
/// of a growing mode at `0+` is amplified by `e^{a2 pi}` on its way to `+-pi`, where 13e-f act),
/// and the collocation answer stalls at about `1e-7` relative.
///
/// The jumps `[z''''] = 0` and `[z^V] = -2 A1 P*` of the single-valued ring are *not* imposed:
/// with all six jumps fixed, `y(0+) - y(0-)` would be known and the long-wave condition could
/// not hold. Each complex condition on a conjugate pair is its real and imaginary part, two real
/// rows; rows are scaled to unit largest coefficient.
///
/// `scale` is the stretch `L` of the angle ([`crate::Eq6::with_scale`]): in `x = L theta1` the
/// jump of `z_x'''` is `2 P* / L^3` and the modal rows act on `z^(r) = L^r z_x^(r)`.
pub fn conditions(c: &Coefficients, modes: &Modes, scale: f64) -> LinearConditions {
    build(c, modes, scale, Endpoint::end(1), Endpoint::start(0))
}

/// The Dodge closure with the growing modes' conditions at the load (`0+` and `0-`), literally
/// as docs/MATH.md section 5 states it. Mathematically the same problem as [`conditions`], but
/// ill-conditioned (condition number of order `e^{2 a2 pi}`); kept to document that choice.
pub fn conditions_at_load(c: &Coefficients, modes: &Modes, scale: f64) -> LinearConditions {
    build(c, modes, scale, Endpoint::start(1), Endpoint::end(0))
}

fn build(
    c: &Coefficients,
    modes: &Modes,
    scale: f64,
    right: Endpoint,
    left: Endpoint,
) -> LinearConditions {
    let p = c.pstar;
    let zp = c.z_particular();
    let mut bc = collect(
        (0..4)
            .map(|k| jump(0, k, if k == 3 { 2.0 * p / scale.powi(3) } else { 0.0 }))
            .chain((0..2).map(|k| periodic(0, k))),
    );
    // c_j = 0 on a2 +- i b2 right of the load, on -a2 +- i b2 left of it.
    for (row, at) in [(modes.row_growing(), right), (modes.row_decaying(), left)] {
        for part in [Part::Re, Part::Im] {
            let (terms, offset) = modal_terms(row, part, scale, &[(at, 1.0)]);
            // sum_r w_r (y_r - y_p,r) = 0 with y_p = (z_p, 0, ..): sum_r w_r y_r = w_0 z_p.
            bc = bc.row(terms, offset * zp);
        }
    }
    // c_j(0+) - c_j(0-) = 0 on +- i b1 (the particular solution cancels).
    for part in [Part::Re, Part::Im] {
        let (terms, _) = modal_terms(
            modes.row_long_wave(),
            part,
            scale,
            &[(Endpoint::start(1), 1.0), (Endpoint::end(0), -1.0)],
        );
        bc = bc.row(terms, 0.0);
    }
    bc
}

#[derive(Clone, Copy)]
enum Part {
    Re,
    Im,
}

/// The terms `sum_(at, sign) sign * sum_r part(w_r) L^r z_x^(r)(at)` (that is,
/// `part(w_r) z^(r)`), scaled so that the largest coefficient is 1, and the scaled `part(w_0)`.
fn modal_terms(
    row: &[Complex64; 6],
    part: Part,
    stretch: f64,
    at: &[(Endpoint, f64)],
) -> (Vec<Term>, f64) {
    let coefficient = |r: usize| {
        let w = row[r];
        let v = match part {
            Part::Re => w.re,
            Part::Im => w.im,
        };
        v * stretch.powi(r as i32)
    };
    let norm = (0..6).map(|r| coefficient(r).abs()).fold(0.0, f64::max);
    let norm = if norm > 0.0 { norm } else { 1.0 };
    let mut terms = Vec::with_capacity(6 * at.len());
    for &(end, sign) in at {
        for r in 0..6 {
            let v = coefficient(r) / norm;
            if v != 0.0 {
                terms.push(Term::new(end, 0, r, sign * v));
            }
        }
    }
    (terms, coefficient(0) / norm)
}

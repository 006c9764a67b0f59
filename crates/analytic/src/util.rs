//! Small numerical helpers shared by the closed forms.

use num_complex::Complex64;

/// `e^w - 1` without cancellation for small `|w|`.
pub(crate) fn expm1(w: Complex64) -> Complex64 {
    let (s, c) = w.im.sin_cos();
    let half = (0.5 * w.im).sin();
    Complex64::new(w.re.exp_m1() * c - 2.0 * half * half, w.re.exp() * s)
}

/// `sqrt(z)` on the principal branch (`Re >= 0`), without cancellation.
pub(crate) fn sqrt(z: Complex64) -> Complex64 {
    let r = z.norm();
    if r == 0.0 {
        return Complex64::new(0.0, 0.0);
    }
    if z.re >= 0.0 {
        let a = (0.5 * (r + z.re)).sqrt();
        Complex64::new(a, z.im / (2.0 * a))
    } else {
        let b = (0.5 * (r - z.re)).sqrt().copysign(z.im);
        Complex64::new(z.im / (2.0 * b), b)
    }
}

/// `true` if `|den|`, a difference of order-one quantities with an argument of size `arg`, is
/// zero to rounding.
pub(crate) fn vanishes(den: f64, arg: f64) -> bool {
    den.is_nan() || den.abs() <= 16.0 * f64::EPSILON * arg.abs().max(1.0)
}

/// Neumaier's compensated sum.
#[derive(Debug, Default, Clone, Copy)]
pub(crate) struct Sum {
    s: f64,
    c: f64,
}

impl Sum {
    pub(crate) fn add(&mut self, x: f64) {
        let t = self.s + x;
        if self.s.abs() >= x.abs() {
            self.c += (self.s - t) + x;
        } else {
            self.c += (x - t) + self.s;
        }
        self.s = t;
    }
    pub(crate) fn value(self) -> f64 {
        self.s + self.c
    }
}

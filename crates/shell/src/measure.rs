//! The one agreement measure and the one median of the project.

use crate::response::Response;

/// The agreement of `a` with the reference `b`: `max_i |a_i - b_i| / max_i |b_i|` (the absolute
/// difference if `b` is zero). The measure every comparison of the project reports.
///
/// ```
/// assert!((shell::agreement(&[1.0, 2.1], &[1.0, 2.0]) - 0.05).abs() < 1e-15);
/// ```
pub fn agreement(a: &[f64], b: &[f64]) -> f64 {
    let diff = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    let scale = b.iter().map(|y| y.abs()).fold(0.0, f64::max);
    if scale > 0.0 {
        diff / scale
    } else {
        diff
    }
}

/// [`agreement`] of two responses' `z` at the angles `thetas`.
pub fn agreement_z(a: &dyn Response, b: &dyn Response, thetas: &[f64]) -> f64 {
    let za: Vec<f64> = thetas.iter().map(|&t| a.z(t)).collect();
    let zb: Vec<f64> = thetas.iter().map(|&t| b.z(t)).collect();
    agreement(&za, &zb)
}

/// [`agreement`] of two responses' `psi` at the angles `thetas`.
pub fn agreement_psi(a: &dyn Response, b: &dyn Response, thetas: &[f64]) -> f64 {
    let pa: Vec<f64> = thetas.iter().map(|&t| a.psi(t)).collect();
    let pb: Vec<f64> = thetas.iter().map(|&t| b.psi(t)).collect();
    agreement(&pa, &pb)
}

/// The median of `values` (the mean of the middle two for an even count; `NaN`-free input
/// assumed, sorted with `total_cmp`). `None` for an empty slice.
///
/// ```
/// assert_eq!(shell::median(&[3.0, 1.0, 2.0]), Some(2.0));
/// assert_eq!(shell::median(&[4.0, 1.0, 2.0, 3.0]), Some(2.5));
/// ```
pub fn median(values: &[f64]) -> Option<f64> {
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    let n = v.len();
    match n {
        0 => None,
        _ if n % 2 == 1 => Some(v[n / 2]),
        _ => Some(0.5 * (v[n / 2 - 1] + v[n / 2])),
    }
}

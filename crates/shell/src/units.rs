//! Exact conversions between the paper's inch-pound-second units and SI.
//!
//! The model works in SI internally. All factors are exact by definition (international inch and
//! pound-force).

/// Metres per inch.
pub const M_PER_IN: f64 = 0.0254;
/// Newtons per pound-force.
pub const N_PER_LBF: f64 = 4.448_221_615_260_5;
/// Pascals per psi (lbf/in^2).
pub const PA_PER_PSI: f64 = N_PER_LBF / (M_PER_IN * M_PER_IN);
/// N/m^3 per lbf/in^3 (foundation modulus).
pub const N_M3_PER_LB_IN3: f64 = N_PER_LBF / (M_PER_IN * M_PER_IN * M_PER_IN);
/// kg/m^3 per lbf s^2/in^4 (mass density in the paper's units).
pub const KG_M3_PER_LB_S2_IN4: f64 = N_PER_LBF / (M_PER_IN * M_PER_IN * M_PER_IN * M_PER_IN);
/// N/m per lbf/in (stiffness).
pub const N_M_PER_LB_IN: f64 = N_PER_LBF / M_PER_IN;
/// rad/s per rpm.
pub const RAD_S_PER_RPM: f64 = std::f64::consts::PI / 30.0;

/// `x` rounded to 12 significant digits: the value to print after a unit conversion, so that
/// a user's `3100` rpm, stored in rad/s, prints as `3100` and not `3099.9999999999995` (the
/// conversions lose at most a few ulps, far below the 12th digit).
///
/// ```
/// use shell::units::{tidy, RAD_S_PER_RPM};
/// assert_eq!(tidy(3100.0 * RAD_S_PER_RPM / RAD_S_PER_RPM), 3100.0);
/// assert_eq!(format!("{}", tidy(5.999999999999999)), "6");
/// assert_eq!(tidy(0.07499101196143443), 0.0749910119614);
/// ```
pub fn tidy(x: f64) -> f64 {
    if !x.is_finite() || x == 0.0 {
        return x;
    }
    format!("{x:.11e}").parse().unwrap_or(x)
}

/// A number for a message: plain (`3.875`, `400`, `0.001`) between `1e-4` and `1e15`, and in
/// scientific notation (`1e-300`, `2.5e20`) outside, each with the shortest digits that round
/// trip after [`tidy`].
///
/// ```
/// use shell::units::show;
/// assert_eq!(show(-1e-10), "-1e-10");
/// assert_eq!(show(1e-300), "1e-300");
/// assert_eq!(show(3.875), "3.875");
/// assert_eq!(show(8.0), "8");
/// assert_eq!(show(f64::NAN), "NaN");
/// ```
pub fn show(x: f64) -> String {
    let t = tidy(x);
    let a = t.abs();
    if t == 0.0 || !t.is_finite() || (1e-4..1e15).contains(&a) {
        format!("{t}")
    } else {
        format!("{t:e}")
    }
}

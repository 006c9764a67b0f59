//! # shell: Dodge's (1965) rotating ring on an elastic foundation
//!
//! The model of R. N. Dodge, "The Dynamic Stiffness of a Pneumatic Tire Model", SAE 650491
//! (1965): a thin band of radius `a0`, thickness `h`, width `b`, extension modulus `E` and density
//! `rho`, on a radial elastic foundation of modulus `k`, spinning at `Omega` under a point load `P`
//! that stands still in space at `theta1 = 0`. In the space-fixed frame the steady state obeys
//! (Eq. 5a, corrected as in MATH.md section 2)
//!
//! ```text
//! z'''' + A1 z'' + A2 z + A3 psi' = A4 + 2 P* delta(theta1)
//! A5 psi'' - A4 psi - A3 z'       = 0
//! ```
//!
//! with `z = w/a0` (radial) and `psi = v/a0` (tangential), or, eliminating `psi`, the sixth-order
//! Eq. 6 `z^VI + H1 z^IV + H2 z'' - H3 z = -H4` with characteristic cubic (Eq. 10)
//! `Q^3 + H1 Q^2 + H2 Q - H3 = 0`.
//!
//! ## Main types
//! - [`Ring`] (SI inside; [`InchPound`] accepted and printed), [`Speed`], [`Load`], [`Model`];
//!   [`Ring::dodge1965`] is the paper's experimental model.
//! - [`Groups`]: `alpha^2`, `wbar^2`, `kbar`, `P*`, validated.
//! - [`Coefficients`]: `A1..A5`, `H1..H4`, `z_p`, `mu^2`, the modal stiffness `D(n)`, the
//!   discriminant and [`Regime`] of the cubic, and the tangential [`Coefficients::closure_gap`].
//! - [`model_file::ModelFile`]: a model read from TOML or JSON with every unit stated.
//! - [`ModelError`]: every rejected input, with the [`Parameter`], its value and the constraint.
//!
//! The closed forms (Eq. 15, the complete ring) live in the `analytic` crate.
//!
//! ## Limitations
//! `wbar^2 >= 1` is outside the model (rejected). At `Omega = 0` and at or past the critical speed
//! the cubic changes character ([`Regime`]); routes that need the subcritical roots must refuse
//! those inputs.
//!
//! ## References
//! Dodge (1965), Eqs. 1, 5, 5a, 6-10, 13; the corrected equations in `docs/MATH.md`.
//!
//! ## Example
//! ```
//! use shell::{Coefficients, Load, Model, Regime, Ring, Speed};
//!
//! let model = Model::new(Ring::dodge1965(), Speed::from_rpm(400.0)?, Load::from_lb(-1.0)?);
//! let groups = model.groups()?;
//! assert!((groups.alpha2() - 3.121e-5).abs() < 1e-12);
//! assert!((groups.pstar() + 1.638).abs() < 1e-3);
//! let c = Coefficients::new(&groups);
//! assert_eq!(c.regime(), Regime::Subcritical);
//! assert!((c.z_particular() - 3.906e-5).abs() < 1e-8);
//! # Ok::<(), shell::ModelError>(())
//! ```

mod coefficients;
mod error;
pub mod formulations;
mod groups;
pub mod model_file;
mod regime;
mod ring;
pub mod units;

pub use coefficients::Coefficients;
pub use error::{ModelError, Parameter};
pub use groups::Groups;
pub use regime::{critical_wbar2, cubic_discriminant, Regime};
pub use ring::{InchPound, Load, Model, Ring, Speed};

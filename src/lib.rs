//! # ringstiff: verification studies of Dodge's (1965) rotating-ring tire model
//!
//! The root package: the solution [`routes`] shared by every study, and the command line
//! ([`cli`]) with its output formats ([`output`]). The model is in the `shell` crate, the closed
//! forms in `analytic`.
//!
//! - [`routes::run_route`] solves the ring for a [`routes::Method`] (`eq15`, `ring-closed`,
//!   `ring-series`) at a set of angles and returns a [`routes::RouteResult`] (z, psi, roots,
//!   closure gap, diagnostics).
//! - `ringstiff solve` is the scripting contract (`--json`); `ringstiff table1` compares the
//!   paper's Table 1 with Eq. 15 and the complete ring.
//!
//! ## Example
//! ```
//! use ringstiff::routes::{run_route, Method, RouteOptions};
//! use shell::Groups;
//!
//! let g = Groups::new(3.121e-5, 4.068e-5, 0.04146, -1.0)?;
//! let r = run_route(Method::RingClosed, &g, &[0.0, 3.14], &RouteOptions::default())?;
//! assert!((r.z[0] + 0.0030143207106972879).abs() < 1e-15);
//! assert!(r.closure_gap.abs() < 1e-12);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod cli;
pub mod colloc;
pub mod figures;
pub mod output;
pub mod report_html;
pub mod routes;
pub mod sweep;

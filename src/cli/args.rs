//! Command-line arguments (clap derive). `solve`'s names are the scripting contract.

use crate::methods::{Method, MethodOptions};
use clap::builder::{PossibleValuesParser, TypedValueParser};
use clap::{ArgGroup, Args, Parser, Subcommand, ValueEnum};
use formulations::{CollocationOptions, Geometry};

/// Parses a method name (`eq15`, `ring-closed`, ...), listing the possible values in `--help`.
pub(crate) fn method_parser() -> impl TypedValueParser<Value = Method> {
    PossibleValuesParser::new(Method::ALL.map(Method::name)).try_map(|s| s.parse::<Method>())
}

/// The collocation defaults, defined once in `formulations`.
const COLLOCATION: CollocationOptions = CollocationOptions::DEFAULT;

/// Verification studies of Dodge's (1965) rotating-ring tire model.
#[derive(Debug, Parser)]
#[command(name = "ringstiff", version, about)]
pub struct Cli {
    /// What to run; with none, `reproduce` (writes `out/`).
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Solve the ring at a set of angles by one method.
    Solve(Box<SolveArgs>),
    /// The paper's Table 1 (400 rpm) beside Eq. 15 and the complete ring.
    Table1(Table1Args),
    /// Every route side by side on the paper's model: deflection, stiffness, closure gap,
    /// agreement and time.
    Compare(CompareArgs),
    /// Sweep model parameters over grids by one method, into JSON Lines or CSV (sharded,
    /// resumable).
    Sweep(Box<crate::cli::sweep::SweepArgs>),
    /// Join the outputs of sweep shards into one file ordered by case.
    Merge(crate::cli::sweep::MergeArgs),
    /// Dodge's study redone and extended: summary, figures, results.json, report.html (the
    /// default job).
    Reproduce(crate::cli::reproduce::ReproduceArgs),
}

/// A named physical model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Preset {
    /// The paper's experimental model (docs/MATH.md section 8).
    Dodge1965,
}

/// `ringstiff solve`: either a preset with physical overrides (the default: `--preset dodge1965`)
/// or the four dimensionless groups.
#[derive(Debug, Clone, Args)]
#[command(group(
    ArgGroup::new("physical")
        .multiple(true)
        .args(["preset", "rpm", "load_lb", "radius_in", "thickness_in", "width_in", "modulus_psi",
               "density_lb_s2_in4", "foundation_lb_in3"])
        .conflicts_with("dimensionless")
))]
#[command(group(
    ArgGroup::new("dimensionless").multiple(true).args(["alpha2", "wbar2", "kbar", "pstar"])
))]
pub struct SolveArgs {
    /// Physical model to start from (default when no groups are given).
    #[arg(long, value_enum)]
    pub preset: Option<Preset>,
    /// Spin speed, rpm (default 400).
    #[arg(long, allow_negative_numbers = true)]
    pub rpm: Option<f64>,
    /// Point load, lb, outward positive (default -1: 1 lb inward).
    #[arg(long, allow_negative_numbers = true)]
    pub load_lb: Option<f64>,
    /// Band radius a0, in.
    #[arg(long, allow_negative_numbers = true)]
    pub radius_in: Option<f64>,
    /// Band thickness h, in.
    #[arg(long, allow_negative_numbers = true)]
    pub thickness_in: Option<f64>,
    /// Band width b, in.
    #[arg(long, allow_negative_numbers = true)]
    pub width_in: Option<f64>,
    /// Extension modulus E, psi.
    #[arg(long, allow_negative_numbers = true)]
    pub modulus_psi: Option<f64>,
    /// Band density rho, lb s^2/in^4.
    #[arg(long, allow_negative_numbers = true)]
    pub density_lb_s2_in4: Option<f64>,
    /// Foundation modulus k, lb/in^3.
    #[arg(long, allow_negative_numbers = true)]
    pub foundation_lb_in3: Option<f64>,
    /// alpha^2 = h^2/(12 a0^2) (with --wbar2, --kbar, --pstar).
    #[arg(long, allow_negative_numbers = true, requires_all = ["wbar2", "kbar", "pstar"])]
    pub alpha2: Option<f64>,
    /// wbar^2 = Omega^2 a0^2 rho/E.
    #[arg(long, allow_negative_numbers = true, requires_all = ["alpha2", "kbar", "pstar"])]
    pub wbar2: Option<f64>,
    /// kbar = k a0^2/(E h).
    #[arg(long, allow_negative_numbers = true, requires_all = ["alpha2", "wbar2", "pstar"])]
    pub kbar: Option<f64>,
    /// P* = 6 a0^2 P/(b E h^3) (inward loads negative).
    #[arg(long, allow_negative_numbers = true, requires_all = ["alpha2", "wbar2", "kbar"])]
    pub pstar: Option<f64>,
    /// Angles from the load point, radians, comma-separated (default 0, pi/16, pi/8, pi/4,
    /// pi/2, 3pi/4, pi). Reduced to [-pi, pi].
    #[arg(long, value_delimiter = ',', allow_negative_numbers = true)]
    pub theta: Option<Vec<f64>>,
    /// Solution method.
    #[arg(long, default_value = "ring-closed", value_parser = method_parser())]
    pub method: Method,
    /// Collocation methods: solve the complete ring on the half ring [0, pi] by symmetry.
    #[arg(long)]
    pub half_ring: bool,
    /// Collocation methods: tolerance, relative to the load's deflection (1e-14 <= T < 1).
    #[arg(long, default_value_t = COLLOCATION.tol)]
    pub tol: f64,
    /// Collocation methods: Gauss points per subinterval (1..=7).
    #[arg(long, default_value_t = COLLOCATION.k)]
    pub k: usize,
    /// Repeat the solve N times (the reported time is the median).
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..))]
    pub repeat: u32,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// `ringstiff table1`.
#[derive(Debug, Clone, Args)]
pub struct Table1Args {
    /// Print one JSON object instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// Arguments of `ringstiff compare`.
#[derive(Debug, Clone, clap::Args)]
pub struct CompareArgs {
    /// Speed, rpm.
    #[arg(long, default_value_t = 400.0)]
    pub rpm: f64,
    /// Load, lb (outward positive).
    #[arg(long, default_value_t = -1.0, allow_negative_numbers = true)]
    pub load_lb: f64,
    /// Collocation tolerance (1e-14 <= T < 1).
    #[arg(long, default_value_t = COLLOCATION.tol)]
    pub tol: f64,
    /// Collocation Gauss points per subinterval (1..=7).
    #[arg(long, default_value_t = COLLOCATION.k)]
    pub k: usize,
    /// Runs per route; the time reported is the median.
    #[arg(long, default_value_t = 21, value_parser = clap::value_parser!(u32).range(1..))]
    pub repeat: u32,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    pub json: bool,
}

impl CompareArgs {
    /// The method options these arguments ask for (two regions; the comparison adds the half
    /// ring itself).
    pub fn method_options(&self) -> MethodOptions {
        MethodOptions {
            collocation: CollocationOptions {
                tol: self.tol,
                k: self.k,
                ..COLLOCATION
            },
            ..MethodOptions::DEFAULT
        }
    }
}

impl SolveArgs {
    /// The arguments of a bare `ringstiff solve` (the default job).
    pub fn defaults() -> Self {
        match Cli::parse_from(["ringstiff", "solve"]).command {
            Some(Command::Solve(a)) => *a,
            _ => unreachable!("`solve` parses to Command::Solve"),
        }
    }

    /// The method options these arguments ask for: the defaults with `--tol`, `--k` and
    /// `--half-ring` applied.
    pub fn method_options(&self) -> MethodOptions {
        MethodOptions {
            collocation: CollocationOptions {
                tol: self.tol,
                k: self.k,
                geometry: if self.half_ring {
                    Geometry::HalfRing
                } else {
                    Geometry::TwoRegion
                },
                ..COLLOCATION
            },
            ..MethodOptions::DEFAULT
        }
    }

    /// `true` if the four dimensionless groups were given.
    pub fn uses_groups(&self) -> bool {
        self.alpha2.is_some()
    }
}

//! One axis of a sweep: `NAME=START:STOP:COUNT` (linear, inclusive), `NAME=log:START:STOP:COUNT`
//! (logarithmic, inclusive) or `NAME=v1,v2,...` (a list).

use super::parameter::SweepParameter;
use std::str::FromStr;

/// The largest number of values one grid may hold.
pub const MAX_GRID_VALUES: usize = 10_000_000;

/// One swept parameter and its values, in the order they are run.
///
/// ```
/// use ringstiff::sweep::{Grid, SweepParameter};
///
/// let g: Grid = "load-lb=-5:-1:5".parse()?;
/// assert_eq!(g.parameter, SweepParameter::LoadLb);
/// assert_eq!(g.values, [-5.0, -4.0, -3.0, -2.0, -1.0]);
/// let g: Grid = "foundation-lb-in3=log:2.7:2700:4".parse()?;
/// assert_eq!(g.values[0], 2.7);
/// assert!((g.values[1] - 27.0).abs() < 1e-12);
/// assert_eq!(g.values[3], 2700.0);
/// let g: Grid = "rpm=0,400,1.2e3".parse()?;
/// assert_eq!(g.values, [0.0, 400.0, 1200.0]);
/// # Ok::<(), ringstiff::sweep::GridError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    /// The parameter.
    pub parameter: SweepParameter,
    /// Its values (finite), in the flag's unit.
    pub values: Vec<f64>,
}

/// Why a `--grid` spec was refused. Each message quotes the spec and says what is expected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum GridError {
    /// No `=` between the name and the values.
    #[error("grid \"{spec}\": must be NAME=START:STOP:COUNT, NAME=log:START:STOP:COUNT or NAME=v1,v2,...")]
    MissingEquals {
        /// The spec given.
        spec: String,
    },
    /// The name is not a sweepable parameter.
    #[error("grid \"{spec}\": unknown parameter \"{name}\": must be one of {known}")]
    UnknownParameter {
        /// The spec given.
        spec: String,
        /// The name given.
        name: String,
        /// The known names.
        known: String,
    },
    /// A range has other than three fields.
    #[error("grid \"{spec}\": a range has {found} fields: must be START:STOP:COUNT (or log:START:STOP:COUNT)")]
    RangeFields {
        /// The spec given.
        spec: String,
        /// How many `:`-separated fields there were.
        found: usize,
    },
    /// A value is not a number.
    #[error("grid \"{spec}\": \"{text}\" is not a number")]
    NotANumber {
        /// The spec given.
        spec: String,
        /// The text that failed to parse.
        text: String,
    },
    /// A value is NaN or infinite.
    #[error("grid \"{spec}\": {value} must be finite")]
    NonFinite {
        /// The spec given.
        spec: String,
        /// The value.
        value: f64,
    },
    /// The count is not a whole number in range.
    #[error("grid \"{spec}\": COUNT \"{text}\" must be a whole number from 1 to {max}")]
    BadCount {
        /// The spec given.
        spec: String,
        /// The count as written.
        text: String,
        /// The largest count.
        max: usize,
    },
    /// `COUNT = 1` with `START != STOP`: the single value is ambiguous.
    #[error("grid \"{spec}\": COUNT = 1 needs START = STOP (or use a list NAME=v)")]
    SingleValueRange {
        /// The spec given.
        spec: String,
    },
    /// Log spacing needs positive ends.
    #[error("grid \"{spec}\": log spacing needs START > 0 and STOP > 0, got {start} and {stop}")]
    LogNotPositive {
        /// The spec given.
        spec: String,
        /// START.
        start: f64,
        /// STOP.
        stop: f64,
    },
    /// A list has an empty entry (`1,,2` or nothing after `=`).
    #[error("grid \"{spec}\": empty value in the list")]
    EmptyValue {
        /// The spec given.
        spec: String,
    },
}

impl FromStr for Grid {
    type Err = GridError;

    fn from_str(spec: &str) -> Result<Self, GridError> {
        let owned = || spec.to_string();
        let (name, values) = spec
            .split_once('=')
            .ok_or_else(|| GridError::MissingEquals { spec: owned() })?;
        let name = name.trim();
        let parameter =
            SweepParameter::from_name(name).ok_or_else(|| GridError::UnknownParameter {
                spec: owned(),
                name: name.to_string(),
                known: SweepParameter::known_names(),
            })?;
        let values = values.trim();
        let values = if let Some(range) = values.strip_prefix("log:") {
            range_values(spec, range, true)?
        } else if values.contains(':') {
            range_values(spec, values, false)?
        } else {
            values
                .split(',')
                .map(|t| number(spec, t))
                .collect::<Result<Vec<_>, _>>()?
        };
        Ok(Grid { parameter, values })
    }
}

/// A finite number (surrounding spaces allowed).
fn number(spec: &str, text: &str) -> Result<f64, GridError> {
    let text = text.trim();
    if text.is_empty() {
        return Err(GridError::EmptyValue {
            spec: spec.to_string(),
        });
    }
    let value: f64 = text.parse().map_err(|_| GridError::NotANumber {
        spec: spec.to_string(),
        text: text.to_string(),
    })?;
    if value.is_finite() {
        Ok(value)
    } else {
        Err(GridError::NonFinite {
            spec: spec.to_string(),
            value,
        })
    }
}

/// `START:STOP:COUNT`, inclusive at both ends (the ends are exact), linear or logarithmic.
fn range_values(spec: &str, range: &str, log: bool) -> Result<Vec<f64>, GridError> {
    let fields: Vec<&str> = range.split(':').collect();
    if fields.len() != 3 {
        return Err(GridError::RangeFields {
            spec: spec.to_string(),
            found: fields.len(),
        });
    }
    let start = number(spec, fields[0])?;
    let stop = number(spec, fields[1])?;
    let count_text = fields[2].trim();
    let bad_count = || GridError::BadCount {
        spec: spec.to_string(),
        text: count_text.to_string(),
        max: MAX_GRID_VALUES,
    };
    let count: usize = count_text.parse().map_err(|_| bad_count())?;
    if count == 0 || count > MAX_GRID_VALUES {
        return Err(bad_count());
    }
    if log && !(start > 0.0 && stop > 0.0) {
        return Err(GridError::LogNotPositive {
            spec: spec.to_string(),
            start,
            stop,
        });
    }
    if count == 1 {
        return if start == stop {
            Ok(vec![start])
        } else {
            Err(GridError::SingleValueRange {
                spec: spec.to_string(),
            })
        };
    }
    let last = (count - 1) as f64;
    let values = (0..count)
        .map(|i| {
            if i == 0 {
                start
            } else if i == count - 1 {
                stop
            } else if log {
                let (l0, l1) = (start.log10(), stop.log10());
                10f64.powf(l0 + (l1 - l0) * (i as f64 / last))
            } else {
                start + (stop - start) * (i as f64 / last)
            }
        })
        .collect::<Vec<_>>();
    match values.iter().find(|v| !v.is_finite()) {
        // e.g. START and STOP near f64::MAX with opposite signs
        Some(&value) => Err(GridError::NonFinite {
            spec: spec.to_string(),
            value,
        }),
        None => Ok(values),
    }
}

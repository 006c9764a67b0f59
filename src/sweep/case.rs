//! The cases of a sweep: the Cartesian product of its grids over a base model, in a fixed order
//! with a stable index.

use super::grid::Grid;
use super::parameter::{Inputs, SweepParameter};
use shell::{Model, ModelError};

/// The largest number of cases one sweep may hold.
pub const MAX_CASES: usize = 100_000_000;

/// One case: its index in the sweep (from 0) and its physical inputs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Case {
    /// Position in the sweep's fixed order; the key of the case in outputs, shards and merges.
    pub index: usize,
    /// The inputs, in the flags' units.
    pub inputs: Inputs,
}

/// Why the cases of a sweep could not be built. Nothing is run or written when this happens.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum CaseError {
    /// The same parameter is swept by two grids.
    #[error("--grid {parameter}: given twice: each parameter may be swept by one grid")]
    DuplicateParameter {
        /// The parameter.
        parameter: SweepParameter,
    },
    /// The product is too large.
    #[error("the grids make more than {max} cases")]
    TooManyCases {
        /// The limit.
        max: usize,
    },
    /// A grid value makes an invalid model (the first such case is reported).
    #[error("case {index} ({values}): {source}")]
    InvalidModel {
        /// The case index.
        index: usize,
        /// The swept values of the case, `name=value` comma-separated.
        values: String,
        /// Why the model is invalid.
        source: ModelError,
    },
}

/// The cases of `grids` over `base`: the Cartesian product, with the first grid outermost and the
/// last varying fastest (as nested loops in the order the grids are given). Case `i` has the
/// mixed-radix digits of `i` as grid positions, so the index of a case depends only on the grids.
/// With no grids, the one case is `base`. Every case's model is validated here, so a bad value
/// is reported before anything runs.
///
/// ```
/// use ringstiff::sweep::{cases, Grid, Inputs};
/// use shell::{Load, Model, Ring, Speed};
///
/// let base = Model::new(Ring::dodge1965(), Speed::from_rpm(400.0)?, Load::from_lb(-1.0)?);
/// let grids: Vec<Grid> = vec!["rpm=0,400".parse()?, "load-lb=-1,-2,-3".parse()?];
/// let c = cases(&Inputs::from_model(&base), &grids)?;
/// assert_eq!(c.len(), 6);
/// assert_eq!((c[4].inputs.rpm, c[4].inputs.load_lb), (400.0, -2.0));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
///
/// # Errors
/// [`CaseError`]: a parameter in two grids, too many cases, or a value that makes an invalid
/// model (negative radius, `wbar^2 >= 1`, ...).
pub fn cases(base: &Inputs, grids: &[Grid]) -> Result<Vec<Case>, CaseError> {
    for (i, g) in grids.iter().enumerate() {
        if grids[..i].iter().any(|h| h.parameter == g.parameter) {
            return Err(CaseError::DuplicateParameter {
                parameter: g.parameter,
            });
        }
    }
    let total = grids.iter().try_fold(1usize, |n, g| {
        n.checked_mul(g.values.len()).filter(|&n| n <= MAX_CASES)
    });
    let total = total.ok_or(CaseError::TooManyCases { max: MAX_CASES })?;
    let mut out = Vec::with_capacity(total);
    for index in 0..total {
        let mut inputs = *base;
        let mut rest = index;
        for g in grids.iter().rev() {
            let n = g.values.len();
            inputs.set(g.parameter, g.values[rest % n]);
            rest /= n;
        }
        out.push(Case { index, inputs });
    }
    if let Some((case, source)) = out
        .iter()
        .find_map(|c| check(&c.inputs).err().map(|e| (c, e)))
    {
        let values = grids
            .iter()
            .map(|g| format!("{}={}", g.parameter, case.inputs.get(g.parameter)))
            .collect::<Vec<_>>()
            .join(", ");
        return Err(CaseError::InvalidModel {
            index: case.index,
            values,
            source,
        });
    }
    Ok(out)
}

fn check(inputs: &Inputs) -> Result<Model, ModelError> {
    inputs.model()
}

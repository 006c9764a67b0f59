//! Conditioning checks of an accepted (or refining) solution: a singular continuous problem, an
//! ill-conditioned discrete one, and the rounding floor the conditioning puts under the
//! tolerance.

use crate::discrete::Discrete;
use crate::error::{BvpError, Singularity};
use crate::estimate::Estimate;
use crate::options::SolverOptions;
use crate::problem::OdeSystem;

/// Condition estimates above this are checked for growth under mesh halving.
const SINGULAR_FLOOR: f64 = 1e9;

/// Growth of the condition estimate under halving that marks a singular continuous problem:
/// `2^(2k-2)`, at least 32. The smallest eigenvalue of the discrete problem then falls like its
/// error, `h^(2k)` for the superconvergent mesh values (`tests/periodic.rs`: a growth of 2443 for
/// `k = 5`); regular problems on under-resolved meshes were seen to grow by up to 186 (the coupled
/// ring, `k = 6`, before equilibration).
fn singular_growth(k: usize) -> f64 {
    2f64.powi(2 * k as i32 - 2).max(32.0)
}

/// Unit roundoff of `f64`.
const EPS: f64 = f64::EPSILON / 2.0;

/// The rounding floor is `ROUNDING_SAFETY` times the change of the solution under the rounding
/// probe ([`Discrete::rounding_probe`]). On the thin soft rings of `tests/soft_ring.rs` the
/// errors measured off the mesh reach about six times the probe where the rounding dominates
/// (an Ok answer with 1.16 times its tolerance was seen with a factor 3: 1e-11 absolute
/// against an absolute tolerance of 8e-12 near the zero of `z` at `pi`).
const ROUNDING_SAFETY: f64 = 6.0;

/// What the conditioning of the accepted system says.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Conditioning {
    /// Condition estimate of the row-equilibrated global system.
    pub estimate: f64,
    /// The rounding floor relative to the solution's scale.
    pub attainable: f64,
}

impl Conditioning {
    /// Only the condition estimate (the floor is then the classical `eps * cond`, reported but
    /// not enforced: fixed meshes).
    fn of(estimate: f64) -> Self {
        Self {
            estimate,
            attainable: (EPS * estimate).min(f64::MAX),
        }
    }
}

/// Checks at acceptance of `fine` (the halving of `coarse`): growth of the condition estimate
/// under halving, its size, and whether the tolerance is above the rounding floor. `Ok(None)`
/// when the estimate with the rounding floor added no longer meets the tolerance (refine).
pub(crate) fn accept<S: OdeSystem>(
    sys: &S,
    opts: &SolverOptions,
    coarse: &mut Discrete<'_>,
    fine: &mut Discrete<'_>,
    est: &mut Estimate,
) -> Result<Option<Conditioning>, BvpError> {
    let cond = fine.condition_estimate();
    if cond > SINGULAR_FLOOR {
        let coarse_cond = coarse.condition_estimate();
        if cond > singular_growth(opts.k) * coarse_cond {
            return Err(BvpError::SingularSystem {
                kind: Singularity::LooksSingular {
                    coarse: coarse_cond,
                    fine: cond,
                },
                intervals: fine.mesh.intervals(),
            });
        }
    }
    bounded(opts, fine, cond)?;
    // Refining does not lower the floor (it raises it slowly): a floor above the tolerance
    // is refused here rather than chased.
    let (change, floor) = floor_below_tolerance(sys, fine, est, |_| cond)?;
    let (_, _, relative) = rounding_floor(opts, fine, &change);
    let c = Conditioning {
        estimate: cond,
        attainable: relative,
    };
    // The error is the discretization error plus the rounding error: both must fit.
    est.add_floor(&floor);
    Ok((est.max_ratio <= 1.0).then_some(c))
}

/// From the rounding probe's change per state entry: the largest ratio of
/// `ROUNDING_SAFETY * change` to the tolerance `atol + rtol s` over the controlled entries
/// (`s` the entry's largest magnitude at the mesh points), and that entry's tolerance and
/// attainable accuracy relative to `s`.
fn rounding_floor(opts: &SolverOptions, d: &Discrete<'_>, change: &[f64]) -> (f64, f64, f64) {
    let lay = d.lay;
    let mut scale = vec![0.0f64; lay.mstar];
    for (i, v) in d.z.iter().enumerate() {
        scale[i % lay.mstar] = scale[i % lay.mstar].max(v.abs());
    }
    let (mut worst, mut requested, mut attainable) = (0.0f64, f64::INFINITY, 0.0f64);
    for (i, &m) in lay.orders.iter().enumerate() {
        for j in 0..m {
            if opts
                .controlled
                .as_ref()
                .is_some_and(|pairs| !pairs.contains(&(i, j)))
            {
                continue;
            }
            let c = lay.offsets[i] + j;
            let s = scale[c];
            let floor = ROUNDING_SAFETY * change[c];
            let ratio = floor / (opts.atol + opts.rtol * s);
            let rel = if s > 0.0 { floor / s } else { floor };
            if ratio > worst || (worst == 0.0 && rel > attainable) {
                worst = worst.max(ratio);
                requested = (opts.atol + opts.rtol * s) / s.max(f64::MIN_POSITIVE);
                attainable = rel;
            }
        }
    }
    (worst, requested, attainable)
}

/// The condition estimate of `d` (no attainability test: for fixed meshes).
pub(crate) fn measure(
    opts: &SolverOptions,
    d: &mut Discrete<'_>,
) -> Result<Conditioning, BvpError> {
    let cond = d.condition_estimate();
    bounded(opts, d, cond)?;
    Ok(Conditioning::of(cond))
}

/// Before refining: make sure the misses are not those of an ill-conditioned system. (The
/// growth test is not applied here: on under-resolved meshes the condition estimate of a
/// regular problem can still be climbing.)
pub(crate) fn refining(opts: &SolverOptions, fine: &mut Discrete<'_>) -> Result<(), BvpError> {
    let cond = fine.condition_estimate();
    bounded(opts, fine, cond)
}

/// When mesh selection has stalled near the tolerance (passes without a new best error): a
/// tolerance below the rounding floor, which refining does not lower, is refused rather than
/// chased to the mesh limit (a soft ring asked for `atol = 5e-15` ran to 20 000 subintervals
/// with its best error estimate at 1.07 of the tolerance). Not applied on every refining pass:
/// on meshes that do not yet resolve a layer the floor can exceed a tolerance that the final
/// mesh meets (Troesch's problem at `lambda = 20`, tol 1e-9, on 732 subintervals).
pub(crate) fn stalled<S: OdeSystem>(
    sys: &S,
    fine: &mut Discrete<'_>,
    est: &Estimate,
) -> Result<(), BvpError> {
    floor_below_tolerance(sys, fine, est, |d| d.condition_estimate()).map(|_| ())
}

/// The rounding probe's change per state entry and the floor (`ROUNDING_SAFETY` times it), or
/// [`BvpError::Unattainable`] if the floor alone exceeds the tolerance somewhere; `cond` gives
/// the condition estimate the error reports.
fn floor_below_tolerance<S: OdeSystem>(
    sys: &S,
    fine: &mut Discrete<'_>,
    est: &Estimate,
    cond: impl FnOnce(&mut Discrete<'_>) -> f64,
) -> Result<(Vec<f64>, Vec<f64>), BvpError> {
    let change = fine.rounding_probe(sys)?;
    let floor: Vec<f64> = change.iter().map(|c| ROUNDING_SAFETY * c).collect();
    let (worst, requested, attainable) = est.floor_ratio(&floor);
    if worst > 1.0 {
        return Err(BvpError::Unattainable {
            requested,
            attainable,
            condition_estimate: cond(fine),
            intervals: fine.mesh.intervals(),
        });
    }
    Ok((change, floor))
}

fn bounded(opts: &SolverOptions, d: &Discrete<'_>, cond: f64) -> Result<(), BvpError> {
    if cond.is_nan() || cond > opts.max_condition_estimate {
        return Err(BvpError::SingularSystem {
            kind: Singularity::IllConditioned {
                condition_estimate: cond,
            },
            intervals: d.mesh.intervals(),
        });
    }
    Ok(())
}

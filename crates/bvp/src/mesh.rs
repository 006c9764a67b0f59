//! Meshes per region, halving, and selection by equidistribution (COLNEW's mesh-selection part).

use crate::problem::Domain;

/// Mesh points of every region, each including the region's ends.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Mesh {
    regions: Vec<Vec<f64>>,
}

impl Mesh {
    /// `per_region` equal subintervals in each region.
    pub fn uniform(domain: &Domain, per_region: usize) -> Self {
        let regions = (0..domain.regions())
            .map(|r| {
                let (a, b) = domain.region_bounds(r);
                // The last point is `b` itself: `a + (b - a) * n / n` can miss it by rounding,
                // and the mesh would then not fit the domain.
                (0..=per_region)
                    .map(|i| match i {
                        i if i == per_region => b,
                        i => a + (b - a) * i as f64 / per_region as f64,
                    })
                    .collect()
            })
            .collect();
        Self { regions }
    }

    /// A mesh from explicit points (checked by the solver against the domain).
    pub fn from_points(regions: Vec<Vec<f64>>) -> Self {
        Self { regions }
    }

    /// Points of region `r`.
    pub fn points(&self, r: usize) -> &[f64] {
        &self.regions[r]
    }

    /// Number of regions.
    pub fn region_count(&self) -> usize {
        self.regions.len()
    }

    /// Subintervals of region `r`.
    pub fn intervals_in(&self, r: usize) -> usize {
        self.regions[r].len() - 1
    }

    /// Total subintervals.
    pub fn intervals(&self) -> usize {
        self.regions.iter().map(|p| p.len() - 1).sum()
    }

    /// Every subinterval split in two.
    pub fn halved(&self) -> Self {
        let regions = self
            .regions
            .iter()
            .map(|p| {
                let mut q = Vec::with_capacity(2 * p.len() - 1);
                for w in p.windows(2) {
                    q.push(w[0]);
                    q.push(0.5 * (w[0] + w[1]));
                }
                q.push(*p.last().unwrap_or(&0.0));
                q
            })
            .collect();
        Self { regions }
    }

    /// Whether the mesh fits the domain: same regions, same ends, strictly increasing points.
    pub fn fits(&self, domain: &Domain) -> bool {
        self.regions.len() == domain.regions()
            && self.regions.iter().enumerate().all(|(r, p)| {
                let (a, b) = domain.region_bounds(r);
                p.len() >= 2
                    && p[0] == a
                    && p[p.len() - 1] == b
                    && p.windows(2).all(|w| w[1] > w[0] && w[1].is_finite())
            })
    }
}

/// New points for one region from a piecewise-constant density `rho` (one value per current
/// subinterval, positive), placing `count` subintervals so that each holds an equal share of
/// the integral of `rho`.
pub(crate) fn equidistribute(points: &[f64], rho: &[f64], count: usize) -> Vec<f64> {
    let total: f64 = rho
        .iter()
        .zip(points.windows(2))
        .map(|(r, w)| r * (w[1] - w[0]))
        .sum();
    let mut out = Vec::with_capacity(count + 1);
    out.push(points[0]);
    let share = total / count as f64;
    let mut acc = 0.0;
    let mut target = share;
    for (r, w) in rho.iter().zip(points.windows(2)) {
        let mass = r * (w[1] - w[0]);
        while out.len() < count && acc + mass >= target {
            let frac = (target - acc) / mass;
            out.push(w[0] + frac * (w[1] - w[0]));
            target += share;
        }
        acc += mass;
    }
    while out.len() < count {
        out.push(points[points.len() - 1]);
    }
    out.push(points[points.len() - 1]);
    // Guard against rounding producing repeated points.
    out.dedup_by(|b, a| *b <= *a);
    if *out.last().unwrap_or(&f64::NAN) != points[points.len() - 1] {
        out.push(points[points.len() - 1]);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equidistribution_of_a_constant_density_is_uniform() {
        let p = [0.0, 0.5, 2.0];
        let q = equidistribute(&p, &[1.0, 1.0], 4);
        assert_eq!(q.len(), 5);
        for (i, x) in q.iter().enumerate() {
            assert!((x - 0.5 * i as f64).abs() < 1e-14);
        }
    }

    #[test]
    fn equidistribution_concentrates_where_density_is_high() {
        let p = [0.0, 1.0, 2.0];
        let q = equidistribute(&p, &[9.0, 1.0], 10);
        assert_eq!(q.len(), 11);
        assert!(q.iter().filter(|&&x| x < 1.0).count() >= 9);
    }
}

//! Plot-space helpers shared by the charts: axis scales, data ranges, and clipping polylines to
//! the plotted rectangle (so that a curve running off the chart, e.g. near a resonance, stops at
//! the frame instead of crossing the labels).

/// Linear or logarithmic (base 10) axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Scale {
    /// Linear.
    #[default]
    Linear,
    /// Base-10 logarithmic; only positive values are plotted.
    Log,
}

impl Scale {
    /// The value in plot space (`log10` for a log axis), `None` where it cannot be plotted.
    pub(crate) fn forward(self, v: f64) -> Option<f64> {
        match self {
            Scale::Linear => v.is_finite().then_some(v),
            Scale::Log => (v.is_finite() && v > 0.0).then(|| v.log10()),
        }
    }

    /// Back from plot space.
    pub(crate) fn inverse(self, t: f64) -> f64 {
        match self {
            Scale::Linear => t,
            Scale::Log => 10f64.powf(t),
        }
    }
}

/// One axis of a chart: its label (with the unit, e.g. `speed [rpm]`), scale and range.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// The label, unit included.
    pub label: String,
    /// Linear or log.
    pub scale: Scale,
    /// The range shown; `None` fits the data (with a 4% margin).
    pub range: Option<(f64, f64)>,
}

impl Axis {
    /// A linear axis fitted to the data.
    pub fn linear(label: impl Into<String>) -> Self {
        Self {
            label: label.into(),
            scale: Scale::Linear,
            range: None,
        }
    }

    /// A log axis fitted to the data.
    pub fn log(label: impl Into<String>) -> Self {
        Self {
            label: label.into(),
            scale: Scale::Log,
            range: None,
        }
    }

    /// The same axis with a fixed range.
    pub fn with_range(self, lo: f64, hi: f64) -> Self {
        Self {
            range: Some((lo, hi)),
            ..self
        }
    }

    /// The range to draw: the fixed one, or the data's (`values`) with a margin; never empty.
    pub(crate) fn resolve(&self, values: impl Iterator<Item = f64>) -> (f64, f64) {
        if let Some((lo, hi)) = self.range {
            return (lo, hi);
        }
        let s = self.scale;
        let (lo, hi) = values
            .filter_map(|v| s.forward(v))
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), t| {
                (lo.min(t), hi.max(t))
            });
        let (lo, hi) = if lo > hi {
            (0.0, 1.0)
        } else if lo == hi {
            (lo - 0.5, hi + 0.5)
        } else {
            let pad = 0.04 * (hi - lo);
            (lo - pad, hi + pad)
        };
        (s.inverse(lo), s.inverse(hi))
    }
}

/// Splits `points` into the runs that lie inside `[x0, x1] x [y0, y1]` (in plot space, given by
/// the scales), cutting each segment at the frame; non-finite and unplottable points break the
/// line.
pub(crate) fn clip_polyline(
    points: &[(f64, f64)],
    (xs, ys): (Scale, Scale),
    (x0, x1): (f64, f64),
    (y0, y1): (f64, f64),
) -> Vec<Vec<(f64, f64)>> {
    let fwd = |p: (f64, f64)| Some((xs.forward(p.0)?, ys.forward(p.1)?));
    let inv = |t: (f64, f64)| (xs.inverse(t.0), ys.inverse(t.1));
    let (Some(tx0), Some(tx1), Some(ty0), Some(ty1)) = (
        xs.forward(x0),
        xs.forward(x1),
        ys.forward(y0),
        ys.forward(y1),
    ) else {
        return Vec::new();
    };
    let bounds = (tx0.min(tx1), tx0.max(tx1), ty0.min(ty1), ty0.max(ty1));
    let mut runs: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut current: Vec<(f64, f64)> = Vec::new();
    let mut flush = |current: &mut Vec<(f64, f64)>| {
        if current.len() >= 2 {
            runs.push(std::mem::take(current));
        } else {
            current.clear();
        }
    };
    for w in points.windows(2) {
        match (fwd(w[0]), fwd(w[1])) {
            (Some(a), Some(b)) => match clip_segment(a, b, bounds) {
                Some((ca, cb, a_cut, b_cut)) => {
                    if a_cut || current.is_empty() {
                        flush(&mut current);
                        current.push(inv(ca));
                    }
                    current.push(inv(cb));
                    if b_cut {
                        flush(&mut current);
                    }
                }
                None => flush(&mut current),
            },
            _ => flush(&mut current),
        }
    }
    flush(&mut current);
    runs
}

/// Liang-Barsky: the part of segment `a`-`b` inside the box, and whether each end was cut.
#[allow(clippy::type_complexity)]
fn clip_segment(
    a: (f64, f64),
    b: (f64, f64),
    (xmin, xmax, ymin, ymax): (f64, f64, f64, f64),
) -> Option<((f64, f64), (f64, f64), bool, bool)> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [
        (-dx, a.0 - xmin),
        (dx, xmax - a.0),
        (-dy, a.1 - ymin),
        (dy, ymax - a.1),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
        }
    }
    if t0 > t1 {
        return None;
    }
    let at = |t: f64| (a.0 + t * dx, a.1 + t * dy);
    Some((at(t0), at(t1), t0 > 0.0, t1 < 1.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_curve_leaving_the_box_is_cut_at_the_frame_and_resumes() {
        let pts = [(0.0, 0.0), (1.0, 2.0), (2.0, 0.0), (3.0, 0.5)];
        let runs = clip_polyline(&pts, (Scale::Linear, Scale::Linear), (0.0, 3.0), (0.0, 1.0));
        assert_eq!(runs.len(), 2);
        assert_eq!(runs[0], [(0.0, 0.0), (0.5, 1.0)]);
        assert_eq!(runs[1], [(1.5, 1.0), (2.0, 0.0), (3.0, 0.5)]);
    }

    #[test]
    fn non_finite_points_break_the_line() {
        let pts = [(0.0, 0.1), (1.0, f64::NAN), (2.0, 0.2), (3.0, 0.3)];
        let runs = clip_polyline(&pts, (Scale::Linear, Scale::Linear), (0.0, 3.0), (0.0, 1.0));
        assert_eq!(runs, [vec![(2.0, 0.2), (3.0, 0.3)]]);
    }

    #[test]
    fn fitted_log_ranges_cover_the_positive_data() {
        let (lo, hi) = Axis::log("k").resolve([1.0, 100.0, -5.0].into_iter());
        assert!(lo < 1.0 && lo > 0.5 && hi > 100.0 && hi < 200.0);
    }
}

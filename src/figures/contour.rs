//! Contour lines of a field sampled on a rectangular grid (marching squares, linear
//! interpolation along the cell edges; saddles resolved by the cell's mean).

/// The segments of the level set `z = level` of `z[j][i]` sampled at `(x[i], y[j])`, as pairs of
/// end points in the coordinates `x`, `y` are given in (the caller passes plot-space coordinates,
/// e.g. `log10` of a log axis). Cells with a non-finite corner are skipped.
pub(crate) fn contour_segments(
    x: &[f64],
    y: &[f64],
    z: &[Vec<f64>],
    level: f64,
) -> Vec<((f64, f64), (f64, f64))> {
    let mut out = Vec::new();
    for j in 0..y.len().saturating_sub(1) {
        for i in 0..x.len().saturating_sub(1) {
            // Corners counter-clockwise from (i, j).
            let c = [
                (x[i], y[j], z[j][i]),
                (x[i + 1], y[j], z[j][i + 1]),
                (x[i + 1], y[j + 1], z[j + 1][i + 1]),
                (x[i], y[j + 1], z[j + 1][i]),
            ];
            if c.iter().any(|p| !p.2.is_finite()) {
                continue;
            }
            // The crossing on each edge (k, k+1) where the level separates the two corners.
            let cross: Vec<(usize, (f64, f64))> = (0..4)
                .filter_map(|k| {
                    let (a, b) = (c[k], c[(k + 1) % 4]);
                    let (da, db) = (a.2 - level, b.2 - level);
                    ((da < 0.0) != (db < 0.0)).then(|| {
                        let t = da / (da - db);
                        (k, (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1)))
                    })
                })
                .collect();
            match cross.len() {
                2 => out.push((cross[0].1, cross[1].1)),
                4 => {
                    // Saddle: join the crossings around the corners on the mean's other side.
                    let mean = c.iter().map(|p| p.2).sum::<f64>() / 4.0;
                    let first_high = c[0].2 >= level;
                    if (mean >= level) == first_high {
                        out.push((cross[0].1, cross[1].1));
                        out.push((cross[2].1, cross[3].1));
                    } else {
                        out.push((cross[3].1, cross[0].1));
                        out.push((cross[1].1, cross[2].1));
                    }
                }
                _ => {}
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::contour_segments;

    #[test]
    fn a_plane_has_a_straight_contour_at_the_right_place() {
        let x = [0.0, 1.0, 2.0];
        let y = [0.0, 1.0];
        // z = x: the level 1.5 is the line x = 1.5.
        let z = vec![vec![0.0, 1.0, 2.0], vec![0.0, 1.0, 2.0]];
        let segs = contour_segments(&x, &y, &z, 1.5);
        assert_eq!(segs.len(), 1);
        let ((x0, _), (x1, _)) = segs[0];
        assert!((x0 - 1.5).abs() < 1e-15 && (x1 - 1.5).abs() < 1e-15);
    }

    #[test]
    fn cells_with_nan_are_skipped() {
        let z = vec![vec![0.0, f64::NAN], vec![0.0, 2.0]];
        assert!(contour_segments(&[0.0, 1.0], &[0.0, 1.0], &z, 1.0).is_empty());
    }
}

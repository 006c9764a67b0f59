//! Heat maps of a field over two parameters (e.g. the Eq. 15 / complete-ring ratio over speed and
//! foundation stiffness), with a colour bar and labelled contour lines.

use super::contour::contour_segments;
use super::geometry::{Axis, Scale};
use super::line_chart::{noise_span, tick_label};
use super::style::Rgb;
use super::{draw_error, FigureError};
use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::coord::Shift;
use plotters::prelude::*;

/// A field `z[j][i]` sampled at `(x[i], y[j])`, drawn as coloured cells (viridis), with contour
/// lines at `contours`. Non-finite samples are drawn grey and named in the colour bar's caption.
///
/// ```
/// use ringstiff::figures::{Axis, HeatMap};
///
/// let x: Vec<f64> = (0..20).map(|i| 100.0 * i as f64).collect();
/// let y: Vec<f64> = (0..10).map(|j| 10f64.powf(0.3 * j as f64)).collect();
/// let z = y.iter().map(|&k| x.iter().map(|&s| 1.0 + s / (1e4 * k)).collect()).collect();
/// let map = HeatMap {
///     title: "ratio".into(),
///     x: Axis::linear("speed [rpm]"),
///     y: Axis::log("foundation modulus k [lb/in^3]"),
///     x_values: x,
///     y_values: y,
///     z,
///     z_label: "Eq. 15 / ring".into(),
///     contours: vec![1.01, 1.05],
///     ..HeatMap::default()
/// };
/// assert!(map.to_svg()?.contains("Eq. 15 / ring"));
/// # Ok::<(), ringstiff::figures::FigureError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct HeatMap {
    /// The caption.
    pub title: String,
    /// The x axis (its `range` is ignored: the grid fixes it).
    pub x: Axis,
    /// The y axis (its `range` is ignored).
    pub y: Axis,
    /// Sample positions along x, increasing.
    pub x_values: Vec<f64>,
    /// Sample positions along y, increasing.
    pub y_values: Vec<f64>,
    /// `z[j][i]` at `(x_values[i], y_values[j])`.
    pub z: Vec<Vec<f64>>,
    /// The colour bar's label, unit included.
    pub z_label: String,
    /// The colour range; `None` fits the finite samples. Samples outside it take the colour of
    /// the nearer end (the caption under the bar says so).
    pub z_range: Option<(f64, f64)>,
    /// Levels of the contour lines drawn over the cells.
    pub contours: Vec<f64>,
    /// What a grey (non-finite) cell means, for the caption under the colour bar.
    pub undefined_label: String,
    /// Width and height, px.
    pub size: (u32, u32),
}

impl Default for HeatMap {
    fn default() -> Self {
        Self {
            title: String::new(),
            x: Axis::linear("x"),
            y: Axis::linear("y"),
            x_values: Vec::new(),
            y_values: Vec::new(),
            z: Vec::new(),
            z_label: "z".into(),
            z_range: None,
            contours: Vec::new(),
            undefined_label: "grey: not defined".into(),
            size: (900, 600),
        }
    }
}

impl HeatMap {
    /// The map as an SVG document.
    ///
    /// # Errors
    /// [`FigureError::Shape`] if `z` is not `y_values.len()` rows of `x_values.len()`, fewer than
    /// two samples along an axis, positions not increasing or not plottable on the axis's scale;
    /// [`FigureError::NoData`] if no sample is finite; [`FigureError::Draw`].
    pub fn to_svg(&self) -> Result<String, FigureError> {
        let tx = plot_positions(&self.x, &self.x_values, "x_values")?;
        let ty = plot_positions(&self.y, &self.y_values, "y_values")?;
        if self.z.len() != ty.len() || self.z.iter().any(|row| row.len() != tx.len()) {
            return Err(FigureError::Shape {
                what: format!(
                    "z must have {} rows of {} values (one per y, one per x)",
                    ty.len(),
                    tx.len()
                ),
            });
        }
        let finite = self.z.iter().flatten().copied().filter(|v| v.is_finite());
        let (zmin, zmax) = self.z_range.unwrap_or_else(|| {
            finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(v), b.max(v))
            })
        });
        if !(zmin.is_finite() && zmax.is_finite()) {
            return Err(FigureError::NoData {
                title: self.title.clone(),
            });
        }
        let (zmin, zmax) = if zmin == zmax {
            (zmin - 0.5, zmax + 0.5)
        } else {
            (zmin, zmax)
        };
        let edges_x = cell_edges(&tx);
        let edges_y = cell_edges(&ty);
        let mut svg = String::new();
        {
            let root = SVGBackend::with_string(&mut svg, self.size).into_drawing_area();
            root.fill(&WHITE).map_err(draw_error)?;
            let (main, bar) = root.split_horizontally(self.size.0.saturating_sub(150));
            let xr = (
                self.x.scale.inverse(edges_x[0]),
                self.x.scale.inverse(edges_x[tx.len()]),
            );
            let yr = (
                self.y.scale.inverse(edges_y[0]),
                self.y.scale.inverse(edges_y[ty.len()]),
            );
            let grid = Grid {
                tx: &tx,
                ty: &ty,
                edges_x: &edges_x,
                edges_y: &edges_y,
                z: (zmin, zmax),
            };
            match (self.x.scale, self.y.scale) {
                (Scale::Linear, Scale::Linear) => self.draw(&main, xr.0..xr.1, yr.0..yr.1, &grid),
                (Scale::Log, Scale::Linear) => {
                    self.draw(&main, (xr.0..xr.1).log_scale(), yr.0..yr.1, &grid)
                }
                (Scale::Linear, Scale::Log) => {
                    self.draw(&main, xr.0..xr.1, (yr.0..yr.1).log_scale(), &grid)
                }
                (Scale::Log, Scale::Log) => self.draw(
                    &main,
                    (xr.0..xr.1).log_scale(),
                    (yr.0..yr.1).log_scale(),
                    &grid,
                ),
            }?;
            self.draw_colour_bar(&bar, zmin, zmax)?;
            root.present().map_err(draw_error)?;
        }
        Ok(svg)
    }

    /// Writes the SVG to `path`.
    ///
    /// # Errors
    /// As [`HeatMap::to_svg`], and [`FigureError::Io`].
    pub fn write_svg(&self, path: &std::path::Path) -> Result<(), FigureError> {
        super::write_file(path, &self.to_svg()?)
    }

    fn draw<X, Y>(
        &self,
        area: &DrawingArea<SVGBackend<'_>, Shift>,
        x_spec: X,
        y_spec: Y,
        g: &Grid<'_>,
    ) -> Result<(), FigureError>
    where
        X: AsRangedCoord<Value = f64>,
        Y: AsRangedCoord<Value = f64>,
        X::CoordDescType: ValueFormatter<f64>,
        Y::CoordDescType: ValueFormatter<f64>,
    {
        let mut chart = ChartBuilder::on(area)
            .caption(&self.title, ("sans-serif", 22))
            .margin(14)
            .x_label_area_size(48)
            .y_label_area_size(78)
            .build_cartesian_2d(x_spec, y_spec)
            .map_err(draw_error)?;
        let (xs, ys) = (self.x.scale, self.y.scale);
        let (zmin, zmax) = g.z;
        let cells = (0..g.ty.len()).flat_map(|j| (0..g.tx.len()).map(move |i| (i, j)));
        chart
            .draw_series(cells.map(|(i, j)| {
                let v = self.z[j][i];
                let color = if v.is_finite() {
                    ViridisRGB.get_color_normalized(v.clamp(zmin, zmax), zmin, zmax)
                } else {
                    Rgb::GREY.plotters()
                };
                let p0 = (xs.inverse(g.edges_x[i]), ys.inverse(g.edges_y[j]));
                let p1 = (xs.inverse(g.edges_x[i + 1]), ys.inverse(g.edges_y[j + 1]));
                Rectangle::new([p0, p1], color.filled())
            }))
            .map_err(draw_error)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(&self.x.label)
            .y_desc(&self.y.label)
            .x_label_formatter(&|v| {
                let r = (xs.inverse(g.edges_x[0]), xs.inverse(g.edges_x[g.tx.len()]));
                tick_label(*v, noise_span(&self.x, r))
            })
            .y_label_formatter(&|v| {
                let r = (ys.inverse(g.edges_y[0]), ys.inverse(g.edges_y[g.ty.len()]));
                tick_label(*v, noise_span(&self.y, r))
            })
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 16))
            .draw()
            .map_err(draw_error)?;
        for &level in &self.contours {
            let segs = contour_segments(g.tx, g.ty, &self.z, level);
            if segs.is_empty() {
                continue;
            }
            let back = |(a, b): (f64, f64)| (xs.inverse(a), ys.inverse(b));
            chart
                .draw_series(
                    segs.iter().map(|&(a, b)| {
                        PathElement::new(vec![back(a), back(b)], WHITE.stroke_width(2))
                    }),
                )
                .map_err(draw_error)?;
            // Label the level at the segment nearest the middle of its run.
            let (a, b) = segs[segs.len() / 2];
            let mid = back(((a.0 + b.0) / 2.0, (a.1 + b.1) / 2.0));
            chart
                .draw_series(std::iter::once(Text::new(
                    format!("{level}"),
                    mid,
                    ("sans-serif", 14).into_font().color(&WHITE),
                )))
                .map_err(draw_error)?;
        }
        Ok(())
    }

    fn draw_colour_bar(
        &self,
        area: &DrawingArea<SVGBackend<'_>, Shift>,
        zmin: f64,
        zmax: f64,
    ) -> Result<(), FigureError> {
        let mut bar = ChartBuilder::on(area)
            .margin_top(50)
            .margin_bottom(70)
            .margin_right(8)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..1.0, zmin..zmax)
            .map_err(draw_error)?;
        let steps = 100;
        bar.draw_series((0..steps).map(|k| {
            let a = zmin + (zmax - zmin) * k as f64 / steps as f64;
            let b = zmin + (zmax - zmin) * (k + 1) as f64 / steps as f64;
            let c = ViridisRGB.get_color_normalized((a + b) / 2.0, zmin, zmax);
            Rectangle::new([(0.0, a), (1.0, b)], c.filled())
        }))
        .map_err(draw_error)?;
        bar.configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_desc(&self.z_label)
            .y_label_formatter(&|v| tick_label(*v, zmax - zmin))
            .label_style(("sans-serif", 13))
            .axis_desc_style(("sans-serif", 15))
            .draw()
            .map_err(draw_error)?;
        let (_, h) = area.dim_in_pixel();
        let note = ("sans-serif", 12).into_font().color(&RGBColor(80, 80, 80));
        let mut lines = Vec::new();
        let finite = self.z.iter().flatten().filter(|v| v.is_finite());
        if finite.clone().any(|&v| v < zmin || v > zmax) {
            lines.push("beyond the bar: its ends".to_string());
        }
        if self.z.iter().flatten().any(|v| !v.is_finite()) {
            lines.push(self.undefined_label.clone());
        }
        for (k, line) in lines.into_iter().enumerate() {
            let y = h as i32 - 52 + 16 * k as i32;
            area.draw(&Text::new(line, (4, y), note.clone()))
                .map_err(draw_error)?;
        }
        Ok(())
    }
}

/// The grid in plot space, shared by the drawing steps.
struct Grid<'a> {
    tx: &'a [f64],
    ty: &'a [f64],
    edges_x: &'a [f64],
    edges_y: &'a [f64],
    z: (f64, f64),
}

/// The positions in plot space, checked: at least two, increasing, plottable.
fn plot_positions(axis: &Axis, values: &[f64], name: &str) -> Result<Vec<f64>, FigureError> {
    let t: Option<Vec<f64>> = values.iter().map(|&v| axis.scale.forward(v)).collect();
    let shape = |what: String| Err(FigureError::Shape { what });
    match t {
        None => shape(format!(
            "{name}: every value must be finite (and > 0 on a log axis)"
        )),
        Some(t) if t.len() < 2 => shape(format!("{name}: needs at least two values")),
        Some(t) if t.windows(2).any(|w| w[1] <= w[0]) => {
            shape(format!("{name}: values must be increasing"))
        }
        Some(t) => Ok(t),
    }
}

/// Cell edges around sample positions: midpoints inside, half a spacing beyond each end.
fn cell_edges(t: &[f64]) -> Vec<f64> {
    let n = t.len();
    let mut e = Vec::with_capacity(n + 1);
    e.push(t[0] - (t[1] - t[0]) / 2.0);
    e.extend(t.windows(2).map(|w| (w[0] + w[1]) / 2.0));
    e.push(t[n - 1] + (t[n - 1] - t[n - 2]) / 2.0);
    e
}

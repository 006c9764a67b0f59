//! Line charts: curves with legends, measured points, vertical markers (critical speed,
//! resonances), and an optional second y axis in other units (SI beside inch-pound).

use super::geometry::{clip_polyline, Axis, Scale};
use super::style::{Dash, LineStyle, Rgb};
use super::{draw_error, FigureError};
use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// One curve.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend entry.
    pub name: String,
    /// `(x, y)` in data units; non-finite values break the line.
    pub points: Vec<(f64, f64)>,
    /// How it is drawn.
    pub style: LineStyle,
}

/// Points drawn as filled circles (measurements), with a legend entry.
#[derive(Debug, Clone, PartialEq)]
pub struct Scatter {
    /// Legend entry.
    pub name: String,
    /// `(x, y)` in data units.
    pub points: Vec<(f64, f64)>,
    /// Fill colour.
    pub color: Rgb,
}

/// A labelled vertical line across the chart (a critical speed, a resonance).
#[derive(Debug, Clone, PartialEq)]
pub struct VerticalMarker {
    /// Where, in x's data units.
    pub x: f64,
    /// The label, written beside the line near the top.
    pub label: String,
}

/// A second y axis on the right: the left axis's values times `factor`, e.g. lb/in to N/m.
#[derive(Debug, Clone, PartialEq)]
pub struct SecondaryAxis {
    /// The label, unit included.
    pub label: String,
    /// Right value = left value * factor (linear axes only).
    pub factor: f64,
}

/// Where the legend goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LegendPosition {
    /// Top right (default).
    #[default]
    UpperRight,
    /// Top left.
    UpperLeft,
    /// Bottom right.
    LowerRight,
    /// Bottom left.
    LowerLeft,
}

/// A line chart, rendered to SVG.
///
/// ```
/// use ringstiff::figures::{Axis, LineChart, LineStyle, Series, VerticalMarker};
///
/// let chart = LineChart {
///     title: "Stiffness against speed".into(),
///     x: Axis::linear("speed [rpm]"),
///     y: Axis::linear("dynamic stiffness [lb/in]"),
///     series: vec![Series {
///         name: "complete ring".into(),
///         points: (0..30).map(|i| (100.0 * i as f64, 52.0 - 0.001 * i as f64)).collect(),
///         style: LineStyle::palette(0),
///     }],
///     markers: vec![VerticalMarker { x: 3031.5, label: "critical speed".into() }],
///     ..LineChart::default()
/// };
/// let svg = chart.to_svg()?;
/// assert!(svg.starts_with("<svg") && svg.contains("complete ring") && svg.contains("[rpm]"));
/// # Ok::<(), ringstiff::figures::FigureError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct LineChart {
    /// The caption.
    pub title: String,
    /// The x axis.
    pub x: Axis,
    /// The y axis.
    pub y: Axis,
    /// An optional second y axis in other units (linear y only).
    pub y2: Option<SecondaryAxis>,
    /// The curves.
    pub series: Vec<Series>,
    /// Measured points.
    pub scatter: Vec<Scatter>,
    /// Vertical markers.
    pub markers: Vec<VerticalMarker>,
    /// Legend placement.
    pub legend: LegendPosition,
    /// Width and height, px.
    pub size: (u32, u32),
}

impl Default for LineChart {
    fn default() -> Self {
        Self {
            title: String::new(),
            x: Axis::linear("x"),
            y: Axis::linear("y"),
            y2: None,
            series: Vec::new(),
            scatter: Vec::new(),
            markers: Vec::new(),
            legend: LegendPosition::default(),
            size: (900, 560),
        }
    }
}

impl LineChart {
    /// The chart as an SVG document.
    ///
    /// # Errors
    /// [`FigureError::NoData`] if no series or scatter has a plottable point;
    /// [`FigureError::BadRange`] for an empty or (on a log axis) non-positive fixed range;
    /// [`FigureError::Draw`] if plotters fails.
    pub fn to_svg(&self) -> Result<String, FigureError> {
        let xs = self
            .all_points()
            .map(|p| p.0)
            .chain(self.markers.iter().map(|m| m.x));
        let x_range = self.x.resolve(xs);
        let y_range = self.y.resolve(self.all_points().map(|p| p.1));
        check_range(&self.x, x_range)?;
        check_range(&self.y, y_range)?;
        let plottable = self
            .all_points()
            .any(|p| self.x.scale.forward(p.0).is_some() && self.y.scale.forward(p.1).is_some());
        if !plottable {
            return Err(FigureError::NoData {
                title: self.title.clone(),
            });
        }
        let mut svg = String::new();
        {
            let root = SVGBackend::with_string(&mut svg, self.size).into_drawing_area();
            root.fill(&WHITE).map_err(draw_error)?;
            let (x0, x1) = x_range;
            let (y0, y1) = y_range;
            match (self.x.scale, self.y.scale) {
                (Scale::Linear, Scale::Linear) => {
                    self.draw(&root, x0..x1, y0..y1, x_range, y_range)
                }
                (Scale::Log, Scale::Linear) => {
                    self.draw(&root, (x0..x1).log_scale(), y0..y1, x_range, y_range)
                }
                (Scale::Linear, Scale::Log) => {
                    self.draw(&root, x0..x1, (y0..y1).log_scale(), x_range, y_range)
                }
                (Scale::Log, Scale::Log) => self.draw(
                    &root,
                    (x0..x1).log_scale(),
                    (y0..y1).log_scale(),
                    x_range,
                    y_range,
                ),
            }?;
            root.present().map_err(draw_error)?;
        }
        Ok(svg)
    }

    /// Writes the SVG to `path`.
    ///
    /// # Errors
    /// As [`LineChart::to_svg`], and [`FigureError::Io`].
    pub fn write_svg(&self, path: &std::path::Path) -> Result<(), FigureError> {
        super::write_file(path, &self.to_svg()?)
    }

    fn all_points(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.series
            .iter()
            .flat_map(|s| s.points.iter().copied())
            .chain(self.scatter.iter().flat_map(|s| s.points.iter().copied()))
    }

    fn draw<X, Y>(
        &self,
        root: &DrawingArea<SVGBackend<'_>, Shift>,
        x_spec: X,
        y_spec: Y,
        x_range: (f64, f64),
        y_range: (f64, f64),
    ) -> Result<(), FigureError>
    where
        X: AsRangedCoord<Value = f64> + Clone,
        Y: AsRangedCoord<Value = f64>,
        X::CoordDescType: ValueFormatter<f64>,
        Y::CoordDescType: ValueFormatter<f64>,
    {
        let mut builder = ChartBuilder::on(root);
        builder
            .caption(&self.title, ("sans-serif", 22))
            .margin(14)
            .x_label_area_size(48)
            .y_label_area_size(78);
        let y2 = self.y2.as_ref().filter(|_| self.y.scale == Scale::Linear);
        if y2.is_some() {
            builder.right_y_label_area_size(84);
        }
        let chart = builder
            .build_cartesian_2d(x_spec.clone(), y_spec)
            .map_err(draw_error)?;
        let Some(axis) = y2 else {
            let mut chart = chart;
            self.draw_mesh(&mut chart, x_range, y_range)?;
            self.draw_content(&mut chart, x_range, y_range)?;
            return draw_legend(&mut chart, self.legend);
        };
        // The secondary coordinates take the right label area: set them before the mesh, so
        // that the primary labels stay on the left.
        let (lo, hi) = (y_range.0 * axis.factor, y_range.1 * axis.factor);
        let mut chart = chart.set_secondary_coord(x_spec, lo..hi);
        self.draw_mesh(&mut chart, x_range, y_range)?;
        chart
            .configure_secondary_axes()
            .y_desc(&axis.label)
            .y_label_formatter(&|v| tick_label(*v, hi - lo))
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 16))
            .draw()
            .map_err(draw_error)?;
        self.draw_content(&mut chart, x_range, y_range)?;
        draw_legend(&mut chart, self.legend)
    }

    fn draw_mesh<X, Y>(
        &self,
        chart: &mut ChartContext<'_, SVGBackend<'_>, Cartesian2d<X, Y>>,
        x_range: (f64, f64),
        y_range: (f64, f64),
    ) -> Result<(), FigureError>
    where
        X: Ranged<ValueType = f64> + ValueFormatter<f64>,
        Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
    {
        chart
            .configure_mesh()
            .x_desc(&self.x.label)
            .y_desc(&self.y.label)
            .x_label_formatter(&|v| tick_label(*v, noise_span(&self.x, x_range)))
            .y_label_formatter(&|v| tick_label(*v, noise_span(&self.y, y_range)))
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 16))
            .light_line_style(RGBColor(238, 238, 238))
            .bold_line_style(RGBColor(215, 215, 215))
            .draw()
            .map_err(draw_error)
    }

    fn draw_content<'a, X, Y>(
        &self,
        chart: &mut ChartContext<'a, SVGBackend<'a>, Cartesian2d<X, Y>>,
        x_range: (f64, f64),
        y_range: (f64, f64),
    ) -> Result<(), FigureError>
    where
        X: Ranged<ValueType = f64>,
        Y: Ranged<ValueType = f64>,
    {
        let scales = (self.x.scale, self.y.scale);
        for s in &self.series {
            let style = s.style;
            let color = style.color.plotters();
            let stroke = color.stroke_width(style.width);
            let mut first = true;
            for run in clip_polyline(&s.points, scales, x_range, y_range) {
                let anno = match style.dash {
                    Dash::Solid => chart.draw_series(LineSeries::new(run, stroke)),
                    Dash::Dashed => chart.draw_series(DashedLineSeries::new(run, 10, 6, stroke)),
                    Dash::Dotted => chart.draw_series(DashedLineSeries::new(run, 2, 4, stroke)),
                }
                .map_err(draw_error)?;
                if std::mem::take(&mut first) {
                    let dash = style.dash;
                    anno.label(&s.name).legend(move |(x, y)| {
                        let [a, b, c] = legend_strokes(dash);
                        let seg =
                            |(s, e): (i32, i32)| PathElement::new(vec![(s, 0), (e, 0)], stroke);
                        EmptyElement::at((x, y)) + seg(a) + seg(b) + seg(c)
                    });
                }
            }
        }
        for s in &self.scatter {
            let color = s.color.plotters();
            let inside = |p: &&(f64, f64)| {
                within(p.0, x_range, self.x.scale) && within(p.1, y_range, self.y.scale)
            };
            chart
                .draw_series(
                    s.points
                        .iter()
                        .filter(inside)
                        .map(|&p| Circle::new(p, 4, color.filled())),
                )
                .map_err(draw_error)?
                .label(&s.name)
                .legend(move |(x, y)| Circle::new((x + 12, y), 4, color.filled()));
        }
        let grey = Rgb::GREY.plotters();
        let (xs, ys) = scales;
        for (i, m) in self.markers.iter().enumerate() {
            if !within(m.x, x_range, xs) {
                continue;
            }
            chart
                .draw_series(DashedLineSeries::new(
                    [(m.x, y_range.0), (m.x, y_range.1)],
                    6,
                    4,
                    grey.stroke_width(1),
                ))
                .map_err(draw_error)?;
            let (Some(a), Some(b)) = (ys.forward(y_range.0), ys.forward(y_range.1)) else {
                continue;
            };
            // Stagger the labels of nearby markers down the chart; near the right edge the
            // label goes left of its line.
            let label_y = ys.inverse(b - (0.02 + 0.06 * (i % 4) as f64) * (b - a));
            let fraction = match (
                xs.forward(m.x),
                xs.forward(x_range.0),
                xs.forward(x_range.1),
            ) {
                (Some(t), Some(t0), Some(t1)) => (t - t0) / (t1 - t0),
                _ => 0.0,
            };
            let (text, anchor) = if fraction > 0.7 {
                (format!("{} ", m.label), HPos::Right)
            } else {
                (format!(" {}", m.label), HPos::Left)
            };
            let font = ("sans-serif", 13)
                .into_font()
                .color(&RGBColor(70, 70, 70))
                .pos(Pos::new(anchor, VPos::Top));
            chart
                .draw_series(std::iter::once(Text::new(text, (m.x, label_y), font)))
                .map_err(draw_error)?;
        }
        Ok(())
    }
}

/// A tick label without trailing zeros: `500`, `0.025`, `1.5e-5`; `span` is the axis's extent,
/// below a billionth of which a value is rounding noise and reads `0`.
pub(crate) fn tick_label(v: f64, span: f64) -> String {
    if v == 0.0 || v.abs() < 1e-9 * span.abs() {
        return "0".to_string();
    }
    let a = v.abs();
    if (1e-3..1e6).contains(&a) {
        let s = format!("{v:.6}");
        let s = s.trim_end_matches('0').trim_end_matches('.');
        if s == "-0" {
            "0".to_string()
        } else {
            s.to_string()
        }
    } else {
        let s = format!("{v:.3e}");
        match s.split_once('e') {
            Some((m, e)) => {
                let m = m.trim_end_matches('0').trim_end_matches('.');
                format!("{m}e{e}")
            }
            None => s,
        }
    }
}

/// The span below a billionth of which [`tick_label`] reads a tick as rounding noise: the
/// range's extent on a linear axis; none on a log axis, whose ticks are all positive and may be
/// far below the extent (1e-15 on an axis up to 1e-5).
pub(crate) fn noise_span(axis: &Axis, (lo, hi): (f64, f64)) -> f64 {
    match axis.scale {
        Scale::Linear => hi - lo,
        Scale::Log => 0.0,
    }
}

/// The strokes of a legend sample, relative to its anchor: `(start, end)` in px.
fn legend_strokes(dash: Dash) -> [(i32, i32); 3] {
    match dash {
        Dash::Solid => [(0, 9), (8, 17), (16, 24)],
        Dash::Dashed => [(0, 6), (9, 15), (18, 24)],
        Dash::Dotted => [(0, 2), (6, 8), (12, 14)],
    }
}

fn draw_legend<'a, DB, CT>(
    chart: &mut ChartContext<'a, DB, CT>,
    position: LegendPosition,
) -> Result<(), FigureError>
where
    DB: DrawingBackend + 'a,
    CT: plotters::coord::CoordTranslate,
{
    let position = match position {
        LegendPosition::UpperRight => SeriesLabelPosition::UpperRight,
        LegendPosition::UpperLeft => SeriesLabelPosition::UpperLeft,
        LegendPosition::LowerRight => SeriesLabelPosition::LowerRight,
        LegendPosition::LowerLeft => SeriesLabelPosition::LowerLeft,
    };
    chart
        .configure_series_labels()
        .position(position)
        .label_font(("sans-serif", 14))
        .background_style(WHITE.mix(0.9))
        .border_style(RGBColor(180, 180, 180))
        .draw()
        .map_err(draw_error)
}

fn within(v: f64, (lo, hi): (f64, f64), scale: Scale) -> bool {
    scale.forward(v).is_some() && v >= lo.min(hi) && v <= lo.max(hi)
}

fn check_range(axis: &Axis, (lo, hi): (f64, f64)) -> Result<(), FigureError> {
    let ok = lo.is_finite()
        && hi.is_finite()
        && lo != hi
        && (axis.scale == Scale::Linear || (lo > 0.0 && hi > 0.0));
    if ok {
        Ok(())
    } else {
        Err(FigureError::BadRange {
            axis: axis.label.clone(),
            lo,
            hi,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::tick_label;

    #[test]
    fn tick_labels_drop_trailing_zeros() {
        assert_eq!(tick_label(500.0, 1e3), "500");
        assert_eq!(tick_label(0.025, 0.1), "0.025");
        assert_eq!(tick_label(-2.5, 10.0), "-2.5");
        assert_eq!(tick_label(1.5e-5, 1e-4), "1.5e-5");
        assert_eq!(tick_label(2e7, 1e8), "2e7");
        assert_eq!(tick_label(0.0, 1.0), "0");
        assert_eq!(tick_label(-2.220446049250313e-16, 2.0), "0");
        // On a log axis no tick is noise.
        let log = super::Axis::log("error");
        assert_eq!(
            tick_label(1e-15, super::noise_span(&log, (1e-18, 1e-4))),
            "1e-15"
        );
    }
}

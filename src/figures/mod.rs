//! Figures: SVG line charts and heat maps drawn with plotters (SVG backend only; the text is SVG
//! `<text>`, drawn by the viewer's fonts, so no font files are needed).
//!
//! - [`LineChart`] (`line_chart.rs`): [`Series`] with legends and [`LineStyle`]s, measured
//!   points ([`Scatter`]), labelled [`VerticalMarker`]s (critical speed, resonances), linear or
//!   log [`Axis`]es labelled with units, and an optional [`SecondaryAxis`] in other units (SI
//!   beside inch-pound). Curves are clipped at the frame and broken at non-finite points.
//! - [`HeatMap`] (`heat_map.rs`): a field over two parameters as viridis cells with a colour bar
//!   and labelled contour lines (`contour.rs`, marching squares).

mod contour;
mod geometry;
mod heat_map;
mod line_chart;
mod style;

pub use geometry::{Axis, Scale};
pub use heat_map::HeatMap;
pub use line_chart::{LegendPosition, LineChart, Scatter, SecondaryAxis, Series, VerticalMarker};
pub use style::{Dash, LineStyle, Rgb};

use std::path::PathBuf;

/// Why a figure could not be made.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum FigureError {
    /// Nothing plottable (every point non-finite, or off a log axis).
    #[error("figure \"{title}\": no plottable data")]
    NoData {
        /// The figure's title.
        title: String,
    },
    /// An axis range is empty, non-finite, or not positive on a log axis.
    #[error(
        "axis \"{axis}\": range {lo} to {hi}: must be finite, non-empty, and > 0 on a log axis"
    )]
    BadRange {
        /// The axis label.
        axis: String,
        /// Low end.
        lo: f64,
        /// High end.
        hi: f64,
    },
    /// The data of a heat map do not have the grid's shape.
    #[error("heat map: {what}")]
    Shape {
        /// What is wrong.
        what: String,
    },
    /// plotters failed to draw.
    #[error("drawing the figure: {0}")]
    Draw(String),
    /// Writing the file failed.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
}

pub(crate) fn draw_error<E: std::fmt::Display>(e: E) -> FigureError {
    FigureError::Draw(e.to_string())
}

pub(crate) fn write_file(path: &std::path::Path, text: &str) -> Result<(), FigureError> {
    std::fs::write(path, text).map_err(|source| FigureError::Io {
        path: path.to_path_buf(),
        source,
    })
}

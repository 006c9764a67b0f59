//! The study's figures, built from its results with [`crate::figures`] (plotters SVG): one per
//! speed for load against deflection and for `w` and `v` around the ring, the stiffness against
//! speed (whole range and near the critical speed), the ratio map, and the work-precision of
//! the two forms of the solver.
//!
//! Curves that run off a chart (Eq. 15's stiffness near its zero, the ring's at a resonance)
//! are clipped at the frame; the captions say where a range is clipped.

use super::around_ring::AroundRing;
use super::load_deflection::{Role, SpeedLoadDeflection};
use super::results::StudyResults;
use super::work_precision::WorkPrecision;
use crate::figures::{
    Axis, FigureError, HeatMap, LegendPosition, LineChart, LineStyle, Rgb, Scatter, SecondaryAxis,
    Series, VerticalMarker,
};
use crate::methods::Method;
use shell::units::{M_PER_IN, N_PER_LBF};

/// A rendered figure: its file name, the SVG and a caption.
#[derive(Debug, Clone, PartialEq)]
pub struct NamedFigure {
    /// File name in the output directory (`*.svg`).
    pub file: String,
    /// The SVG document.
    pub svg: String,
    /// What it shows.
    pub caption: String,
}

/// Which part of the study a figure belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    /// Load against deflection.
    LoadDeflection,
    /// Around the ring.
    AroundRing,
    /// Stiffness against speed.
    StiffnessSpeed,
    /// The ratio map.
    RatioMap,
    /// Work-precision.
    WorkPrecision,
}

/// Every figure of the study, with the part it belongs to.
///
/// # Errors
/// [`FigureError`] if a figure cannot be drawn.
pub fn all(results: &StudyResults) -> Result<Vec<(Part, NamedFigure)>, FigureError> {
    let mut out = Vec::new();
    for s in &results.load_deflection {
        out.push((Part::LoadDeflection, load_deflection(s)?));
    }
    for a in &results.around_ring {
        out.push((Part::AroundRing, around_ring_w(a)?));
        out.push((Part::AroundRing, around_ring_v(a)?));
    }
    out.push((Part::StiffnessSpeed, stiffness(results, false)?));
    out.push((Part::StiffnessSpeed, stiffness(results, true)?));
    out.push((Part::RatioMap, ratio_map(results)?));
    for coupled in [false, true] {
        out.push((
            Part::WorkPrecision,
            work_precision(&results.work_precision, coupled)?,
        ));
    }
    Ok(out)
}

fn rpm_name(rpm: f64) -> String {
    format!("{rpm:.0}rpm")
}

fn style(role: Role) -> LineStyle {
    match role {
        Role::Eq15 => LineStyle {
            width: 4,
            ..LineStyle::palette(1)
        },
        Role::DodgeCollocation => LineStyle::palette(7).dashed(),
        Role::RingClosedForm => LineStyle {
            width: 4,
            ..LineStyle::palette(0)
        },
        Role::RingCollocation => LineStyle::palette(5).dashed(),
    }
}

fn load_deflection(s: &SpeedLoadDeflection) -> Result<NamedFigure, FigureError> {
    let mut series = Vec::new();
    let mut missing = Vec::new();
    for c in &s.curves {
        if c.points.is_empty() {
            missing.push(c.label);
            continue;
        }
        let name = match (c.method, c.role.method_at(s.rpm).1) {
            (Some(m), Some(_)) => format!("{}: not defined at rest, {m} answers", c.label),
            _ => c.label.to_string(),
        };
        series.push(Series {
            name,
            points: c
                .points
                .iter()
                .map(|p| (-p.deflection_in, -p.load_lb))
                .collect(),
            style: style(c.role),
        });
    }
    let scatter = if s.measured.is_empty() {
        Vec::new()
    } else {
        vec![Scatter {
            name: "Table 1, measured (Dodge 1965)".into(),
            points: s
                .measured
                .iter()
                .map(|m| (-m.deflection_in, -m.load_lb))
                .collect(),
            color: Rgb::BLACK,
        }]
    };
    let mut title = format!("Load against deflection at {:.0} rpm", s.rpm);
    if !missing.is_empty() {
        title.push_str(" (Eq. 15, Dodge closure: not defined at rest)");
    }
    let chart = LineChart {
        title,
        x: Axis::linear("inward load-point deflection a0 (z(0) - z_p) [in]"),
        y: Axis::linear("inward load [lb]"),
        y2: Some(SecondaryAxis {
            label: "inward load [N]".into(),
            factor: N_PER_LBF,
        }),
        series,
        scatter,
        legend: LegendPosition::LowerRight,
        ..LineChart::default()
    };
    let mut caption = format!(
        "Load against load-point deflection at {:.0} rpm (the dial gauge's a0 (z(0) - z_p), set \
         while running); every load solved on its own.",
        s.rpm
    );
    for c in &s.curves {
        if let Some(n) = &c.note {
            caption.push_str(&format!(" {}: {n}.", c.label));
        }
    }
    if !s.measured.is_empty() {
        caption.push_str(" Dots: Table 1 of the paper.");
    }
    Ok(NamedFigure {
        file: format!("load_deflection_{}.svg", rpm_name(s.rpm)),
        svg: chart.to_svg()?,
        caption,
    })
}

fn ring_series(
    a: &AroundRing,
    pick: impl Fn(&super::around_ring::RingCurve) -> &Vec<f64>,
) -> Vec<Series> {
    let mut out = vec![Series {
        name: format!("complete ring ({})", a.ring.method),
        points: a
            .theta_deg
            .iter()
            .copied()
            .zip(pick(&a.ring).iter().copied())
            .collect(),
        style: LineStyle {
            width: 3,
            ..LineStyle::palette(0)
        },
    }];
    if let Some(e) = &a.eq15 {
        out.push(Series {
            name: format!("Eq. 15, v(180) - v(-180) = {:.3e} in", e.closure_gap_in),
            points: a
                .theta_deg
                .iter()
                .copied()
                .zip(pick(e).iter().copied())
                .collect(),
            style: LineStyle::palette(1).dashed(),
        });
    }
    out
}

/// A title's note when Eq. 15 is not shown.
fn missing_eq15(a: &AroundRing) -> &'static str {
    match (&a.eq15, a.rpm == 0.0) {
        (Some(_), _) => "",
        (None, true) => " (Eq. 15: not defined at rest)",
        (None, false) => " (Eq. 15: not defined here)",
    }
}

fn load_text(lb: f64) -> String {
    if lb < 0.0 {
        format!("{} lb inward", -lb)
    } else {
        format!("{lb} lb outward")
    }
}

/// The axis fitted to every `v` of `a`, with room above the curves for the legend.
fn headroom(axis: Axis, a: &AroundRing) -> Axis {
    let all = a
        .ring
        .v_in
        .iter()
        .chain(a.eq15.iter().flat_map(|e| e.v_in.iter()));
    let (lo, hi) = all.fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| {
        (l.min(v), h.max(v))
    });
    if lo < hi {
        let span = hi - lo;
        axis.with_range(lo - 0.04 * span, hi + 0.3 * span)
    } else {
        axis
    }
}

fn around_ring_w(a: &AroundRing) -> Result<NamedFigure, FigureError> {
    let chart = LineChart {
        title: format!(
            "Radial deflection around the ring at {:.0} rpm, {}{}",
            a.rpm,
            load_text(a.load_lb),
            missing_eq15(a)
        ),
        x: Axis::linear("angle from the load theta [deg]").with_range(-180.0, 180.0),
        y: Axis::linear("radial w - w_p [in]"),
        y2: Some(SecondaryAxis {
            label: "radial w - w_p [mm]".into(),
            factor: M_PER_IN * 1e3,
        }),
        series: ring_series(a, |c| &c.w_minus_wp_in),
        legend: LegendPosition::LowerRight,
        ..LineChart::default()
    };
    let mut caption = format!(
        "w - w_p around the ring at {:.0} rpm (w_p = a0 z_p = {:.3e} in, the centrifugal \
         expansion). Outward positive; the load is at 0 deg.",
        a.rpm, a.wp_in
    );
    if let Some(n) = &a.eq15_note {
        caption.push_str(&format!(" {n}."));
    }
    Ok(NamedFigure {
        file: format!("around_ring_{}_w.svg", rpm_name(a.rpm)),
        svg: chart.to_svg()?,
        caption,
    })
}

fn around_ring_v(a: &AroundRing) -> Result<NamedFigure, FigureError> {
    let chart = LineChart {
        title: format!(
            "Tangential displacement around the ring at {:.0} rpm{}",
            a.rpm,
            missing_eq15(a)
        ),
        x: Axis::linear("angle from the load theta [deg]").with_range(-180.0, 180.0),
        y: headroom(Axis::linear("tangential v [in]"), a),
        y2: Some(SecondaryAxis {
            label: "tangential v [mm]".into(),
            factor: M_PER_IN * 1e3,
        }),
        series: ring_series(a, |c| &c.v_in),
        legend: LegendPosition::UpperLeft,
        ..LineChart::default()
    };
    let mut caption = format!(
        "v = a0 psi around the ring at {:.0} rpm. The complete ring closes (v(180 deg) = \
         v(-180 deg), a0 * gap = {:.1e} in)",
        a.rpm, a.ring.closure_gap_in
    );
    match &a.eq15 {
        Some(e) => caption.push_str(&format!(
            "; Eq. 15 does not: its v jumps by a0 * gap = {:.4e} in ({:.4} mm) at 180 deg \
             (docs/MATH.md section 7.1).",
            e.closure_gap_in, e.closure_gap_mm
        )),
        None => caption.push_str(&format!(". {}.", a.eq15_note.as_deref().unwrap_or(""))),
    }
    Ok(NamedFigure {
        file: format!("around_ring_{}_v.svg", rpm_name(a.rpm)),
        svg: chart.to_svg()?,
        caption,
    })
}

fn stiffness(results: &StudyResults, zoom: bool) -> Result<NamedFigure, FigureError> {
    let s = &results.stiffness_speed;
    let pts = |v: &[Option<f64>]| -> Vec<(f64, f64)> {
        s.rpm
            .iter()
            .zip(v)
            .map(|(&r, y)| (r, y.unwrap_or(f64::NAN)))
            .collect()
    };
    // The y range follows the ring at rest, so that the poles (Eq. 15's zero, the ring's
    // zeros between resonances) do not flatten the curves.
    let at_rest = s
        .ring_series_lb_per_in
        .iter()
        .flatten()
        .next()
        .copied()
        .unwrap_or(1.0)
        .abs();
    let (x0, x1) = (
        if zoom { 0.85 * s.critical_rpm } else { 0.0 },
        *s.rpm.last().unwrap_or(&1.0),
    );
    let (y0, y1) = if zoom {
        (-1.5 * at_rest, 1.5 * at_rest)
    } else {
        (-1.2 * at_rest, 2.4 * at_rest)
    };
    let mut markers = vec![VerticalMarker {
        x: s.critical_rpm,
        label: format!("critical {:.1}", s.critical_rpm),
    }];
    if let Some(z) = s.eq15_zero_rpm {
        markers.push(VerticalMarker {
            x: z,
            label: format!("Eq. 15 w(0) = 0: {z:.1}"),
        });
    }
    let shown: Vec<_> = s
        .resonances
        .iter()
        .filter(|r| r.rpm >= x0 && r.rpm <= x1)
        .collect();
    for r in shown.iter().take(if zoom { 8 } else { 1 }) {
        markers.push(VerticalMarker {
            x: r.rpm,
            label: format!("D({}) = 0", r.n),
        });
    }
    markers.sort_by(|a, b| a.x.total_cmp(&b.x));
    let chart = LineChart {
        title: if zoom {
            "Dynamic stiffness near the critical speed".into()
        } else {
            "Dynamic stiffness against speed".into()
        },
        x: Axis::linear(if zoom {
            "speed [rpm] (markers in rpm)"
        } else {
            "speed [rpm] (markers in rpm; all resonances in the next figure)"
        })
        .with_range(x0, x1),
        y: Axis::linear("dynamic stiffness P / (a0 (z(0) - z_p)) [lb/in]").with_range(y0, y1),
        y2: Some(SecondaryAxis {
            label: "dynamic stiffness [N/m]".into(),
            factor: s.n_per_m_per_lb_per_in,
        }),
        series: vec![
            Series {
                name: "complete ring, series".into(),
                points: pts(&s.ring_series_lb_per_in),
                style: LineStyle {
                    width: 3,
                    ..LineStyle::palette(0)
                },
            },
            Series {
                name: "complete ring, closed form (below critical)".into(),
                points: pts(&s.ring_closed_lb_per_in),
                style: LineStyle::palette(5).dashed(),
            },
            Series {
                name: "Eq. 15 (below critical)".into(),
                points: pts(&s.eq15_lb_per_in),
                style: LineStyle::palette(1),
            },
        ],
        markers,
        legend: LegendPosition::LowerLeft,
        ..LineChart::default()
    };
    let caption =
        format!(
        "Dynamic stiffness against speed, {} lb load{}. The y range is clipped to {:.0}..{:.0} \
         lb/in: at {} Eq. 15's load-point deflection passes through zero and its stiffness \
         runs to infinity and turns negative (it does so near rest too, where Eq. 15 diverges); \
         at each resonance D(n) = 0 the ring's stiffness passes through zero, and between \
         resonances its deflection does, so it runs to infinity there. Resonances in range: {}.",
        s.load_lb,
        if zoom { ", near the critical speed" } else { "" },
        y0,
        y1,
        s.eq15_zero_rpm.map_or("the critical speed".to_string(), |z| format!("{z:.1} rpm")),
        s.resonances
            .iter()
            .filter(|r| r.rpm <= x1)
            .map(|r| format!("n = {} at {:.1} rpm", r.n, r.rpm))
            .collect::<Vec<_>>()
            .join(", ")
    );
    Ok(NamedFigure {
        file: if zoom {
            "stiffness_speed_near_critical.svg".into()
        } else {
            "stiffness_speed.svg".into()
        },
        svg: chart.to_svg()?,
        caption,
    })
}

fn ratio_map(results: &StudyResults) -> Result<NamedFigure, FigureError> {
    let m = &results.ratio_map;
    let z: Vec<Vec<f64>> = m
        .ratio
        .iter()
        .map(|row| row.iter().map(|v| v.unwrap_or(f64::NAN)).collect())
        .collect();
    let map = HeatMap {
        title: "Eq. 15 / complete ring, load-point deflection".into(),
        x: Axis::linear("speed [rpm]"),
        y: Axis::log("foundation modulus k [lb/in^3]"),
        x_values: m.rpm.clone(),
        y_values: m.foundation_lb_in3.clone(),
        z,
        z_label: "Eq. 15 / complete ring [-]".into(),
        z_range: Some((0.9, 1.3)),
        contours: vec![1.02, 1.05, 1.1, 1.2],
        undefined_label: "grey: past critical".into(),
        ..HeatMap::default()
    };
    Ok(NamedFigure {
        file: "ratio_map.svg".into(),
        svg: map.to_svg()?,
        caption: format!(
            "Ratio of Eq. 15's load-point deflection to the complete ring's over speed and \
             foundation modulus ({:.3}..{:.0} lb/in^3, log scale; the paper's is {:.0}), {} lb. \
             White contours at 1.02, 1.05, 1.1, 1.2; colours clipped to 0.9..1.3. Grey: Eq. 15 \
             not defined (at or past that ring's first critical speed). Eq. 15 can be trusted \
             where the ratio is close to 1: stiff foundations, moderate speeds. Near rest Eq. \
             14b's long wave C1 ~ sin(pi b2) / b1^2 dominates Eq. 15, so the ratio leaves 1 there \
             and flips across the foundation moduli where b2 is an integer (b2 = 3, 4, 5 near \
             6, 19 and 50 lb/in^3); near each ring's critical speed Eq. 15's deflection passes \
             through zero (dark, then bright, just left of the grey).",
            m.foundation_lb_in3.first().copied().unwrap_or(0.0),
            m.foundation_lb_in3.last().copied().unwrap_or(0.0),
            results.model.ring.inch_pound.foundation_lb_in3,
            results.model.load_lb
        ),
    })
}

fn work_precision(w: &WorkPrecision, coupled: bool) -> Result<NamedFigure, FigureError> {
    let method = if coupled {
        Method::CollocCoupled
    } else {
        Method::CollocRing
    };
    let mut ks: Vec<usize> = w.points.iter().map(|p| p.k).collect();
    ks.sort_unstable();
    ks.dedup();
    let mut series = Vec::new();
    for form in super::work_precision::Form::ALL
        .into_iter()
        .filter(|f| f.method == method)
    {
        for &k in &ks {
            let mut pts: Vec<(f64, f64, f64)> = w
                .points
                .iter()
                .filter(|p| p.form == form && p.k == k)
                .filter_map(|p| Some((p.tol, p.seconds?, p.error_z?.max(1e-17))))
                .collect();
            pts.sort_by(|a, b| b.0.total_cmp(&a.0));
            let half = form.geometry == formulations::Geometry::HalfRing;
            let st = LineStyle::palette(k.saturating_sub(3));
            series.push(Series {
                name: format!(
                    "k = {k}, {}",
                    if half { "half ring" } else { "two regions" }
                ),
                points: pts.iter().map(|p| (p.1 * 1e6, p.2)).collect(),
                style: if half { st.dashed() } else { st },
            });
        }
    }
    let name = if coupled { "coupled Eq. 5" } else { "Eq. 6" };
    // Room below the curves for the legend (lower left, where the fast accurate points are not).
    let (lo, hi) = series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1))
        .fold((f64::INFINITY, 0.0f64), |(l, h), e| (l.min(e), h.max(e)));
    let y = Axis::log("max error of z off the mesh, relative [-]");
    let y = if lo > 0.0 && hi > lo {
        y.with_range(lo / 1e7, hi * 3.0)
    } else {
        y
    };
    let chart = LineChart {
        title: format!("Work-precision, complete ring by {name}, {:.0} rpm", w.rpm),
        x: Axis::log("solve time, median of repeats [us]"),
        y,
        series,
        legend: LegendPosition::LowerLeft,
        ..LineChart::default()
    };
    let tols: Vec<String> = {
        let mut t: Vec<f64> = w.points.iter().map(|p| p.tol).collect();
        t.sort_by(|a, b| b.total_cmp(a));
        t.dedup();
        t.iter().map(|t| format!("{t:.0e}")).collect()
    };
    Ok(NamedFigure {
        file: format!(
            "work_precision_{}.svg",
            if coupled { "eq5_coupled" } else { "eq6" }
        ),
        svg: chart.to_svg()?,
        caption: format!(
            "Error against time for the {name} collocation of the complete ring at {:.0} rpm: \
             max |z - z_ref| / max |z_ref| over {} off-mesh angles (+-pi i/997) against the \
             closed form; time = median of {} solves, measured when this report was made (so \
             it varies with the machine and its load). Each line runs over the tolerances {} \
             (left to right). Solid: two regions; dashed: half ring.{}",
            w.rpm,
            w.angles,
            w.repeats,
            tols.join(", "),
            findings(w, method)
                .iter()
                .map(|f| format!(" {f}"))
                .collect::<String>()
        ),
    })
}

/// The points of `method` where the solver failed or its error exceeds 10x the tolerance, one
/// sentence each.
pub fn findings(w: &WorkPrecision, method: Method) -> Vec<String> {
    let mut out = Vec::new();
    for p in w.points.iter().filter(|p| p.form.method == method) {
        match (p.error_z, &p.error) {
            (_, Some(e)) => out.push(format!(
                "{}, k = {}, tol {:.0e}: failed: {e}.",
                p.form.label(),
                p.k,
                p.tol
            )),
            (Some(ez), None) if ez > 10.0 * p.tol => out.push(format!(
                "{}, k = {}, tol {:.0e}: the error off the mesh, {ez:.1e}, is {:.0}x the tolerance.",
                p.form.label(),
                p.k,
                p.tol,
                ez / p.tol
            )),
            _ => {}
        }
    }
    out
}

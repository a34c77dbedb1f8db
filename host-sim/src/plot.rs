//! Line plots as SVG text (plotters' SVG backend: no system fonts or image libraries needed,
//! so the plots build on a fresh machine).
//!
//! Owns the figure layout shared by every command; callers hand over named series and
//! write the returned text where they like (atomically, through [`crate::output`]).

use plotters::prelude::*;

use crate::error::RunError;

/// One curve of a plot.
pub struct Series<'a> {
    /// Legend entry.
    pub label: &'a str,
    /// (x, y) points in order.
    pub points: &'a [(f64, f64)],
    /// Line colour.
    pub color: RGBColor,
    /// Dashed (for references and bounds) or solid.
    pub dashed: bool,
}

impl<'a> Series<'a> {
    /// A solid curve (measured or actual signals).
    #[must_use]
    pub fn solid(label: &'a str, points: &'a [(f64, f64)], color: RGBColor) -> Self {
        Self {
            label,
            points,
            color,
            dashed: false,
        }
    }

    /// A dashed curve (references and bounds).
    #[must_use]
    pub fn dashed(label: &'a str, points: &'a [(f64, f64)], color: RGBColor) -> Self {
        Self {
            label,
            points,
            color,
            dashed: true,
        }
    }
}

/// Colours used across figures, so "actual" and "desired" look the same everywhere.
pub mod colors {
    use plotters::style::RGBColor;
    /// Measured or actual signals.
    pub const ACTUAL: RGBColor = RGBColor(31, 119, 180);
    /// Desired or reference signals.
    pub const DESIRED: RGBColor = RGBColor(214, 39, 40);
    /// Constraint bounds.
    pub const BOUND: RGBColor = RGBColor(60, 60, 60);
    /// A second actual signal.
    pub const SECOND: RGBColor = RGBColor(44, 160, 44);
}

/// One plot with a title, axis labels and a legend, as SVG text (900×420).
pub fn line_plot(
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series<'_>],
) -> Result<String, RunError> {
    let mut svg = String::new();
    draw_line_plot(&mut svg, title, x_label, y_label, series).map_err(|e| RunError::Plot {
        title: title.to_owned(),
        message: e.to_string(),
    })?;
    Ok(svg)
}

fn draw_line_plot(
    svg: &mut String,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series<'_>],
) -> Result<(), Box<dyn std::error::Error>> {
    let (mut x_min, mut x_max, mut y_min, mut y_max) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for s in series {
        for &(x, y) in s
            .points
            .iter()
            .filter(|(x, y)| x.is_finite() && y.is_finite())
        {
            x_min = x_min.min(x);
            x_max = x_max.max(x);
            y_min = y_min.min(y);
            y_max = y_max.max(y);
        }
    }
    if !x_min.is_finite() || x_min >= x_max {
        return Err(format!("{title}: nothing to plot").into());
    }
    let pad = 0.06 * (y_max - y_min).max(1e-9);
    let root = SVGBackend::with_string(svg, (900, 420)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(x_min..x_max, (y_min - pad)..(y_max + pad))?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(y_label)
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;
    for s in series {
        let points = s
            .points
            .iter()
            .copied()
            .filter(|(x, y)| x.is_finite() && y.is_finite());
        let color = s.color;
        let style = color.stroke_width(if s.dashed { 1 } else { 2 });
        let drawn = if s.dashed {
            chart.draw_series(DashedLineSeries::new(points, 6, 4, style))?
        } else {
            chart.draw_series(LineSeries::new(points, style))?
        };
        // An empty label continues the previous entry (a second bound line, say).
        if !s.label.is_empty() {
            drawn.label(s.label).legend(move |(x, y)| {
                PathElement::new([(x, y), (x + 18, y)], color.stroke_width(2))
            });
        }
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperRight)
        .draw()?;
    root.present()?;
    Ok(())
}

//! Line plots as SVG text (plotters' SVG backend: no system fonts or image libraries needed,
//! so the plots build on a fresh machine).
//!
//! Owns the figure layout shared by every command; callers hand over named series, one
//! panel or a grid of them, and write the returned text where they like (atomically,
//! through [`crate::output`]).

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// Why a figure could not be drawn.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum PlotError {
    /// plotters' SVG backend failed.
    #[error("figure \"{title}\": {source}")]
    Backend {
        /// The figure's title.
        title: String,
        /// What plotters said.
        source: Box<dyn std::error::Error + Send + Sync>,
    },
    /// A figure that needs data (a step to tile, ticks to animate) has none.
    #[error("figure \"{title}\": {what}")]
    NoData {
        /// The figure's title.
        title: String,
        /// What is missing.
        what: String,
    },
}

type Drawn = Result<(), Box<dyn std::error::Error + Send + Sync>>;

/// `text` as SVG character data: `&`, `<`, `>` and quotes escaped, so a configuration's name
/// cannot break the document (plotters escapes its own text; the hand-written SVGs call
/// this).
#[must_use]
pub fn xml_text(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

/// One curve of a plot.
pub struct Series<'a> {
    /// Legend entry (empty: no entry, e.g. a second bound line).
    pub label: &'a str,
    /// (x, y) points in order; non-finite points are skipped.
    pub points: &'a [(f64, f64)],
    /// Line colour.
    pub color: RGBColor,
    /// Dashed (for references and bounds) or solid.
    pub dashed: bool,
    /// Drawn as unjoined points (one value per step or landing) instead of a line.
    pub markers: bool,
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
            markers: false,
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
            markers: false,
        }
    }

    /// Unjoined points (a value per step or per landing).
    #[must_use]
    pub fn points(label: &'a str, points: &'a [(f64, f64)], color: RGBColor) -> Self {
        Self {
            label,
            points,
            color,
            dashed: false,
            markers: true,
        }
    }
}

/// One panel of a figure: its own title, axes and curves.
pub struct Panel<'a> {
    /// Title above the panel.
    pub title: String,
    /// x-axis label.
    pub x_label: &'a str,
    /// y-axis label.
    pub y_label: &'a str,
    /// The curves.
    pub series: Vec<Series<'a>>,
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
    /// Further signals, in order (six joints, say).
    pub const CYCLE: [RGBColor; 6] = [
        RGBColor(31, 119, 180),
        RGBColor(255, 127, 14),
        RGBColor(44, 160, 44),
        RGBColor(214, 39, 40),
        RGBColor(148, 103, 189),
        RGBColor(140, 86, 75),
    ];
}

/// One plot with a title, axis labels and a legend, as SVG text (900×420).
pub fn line_plot(
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series<'_>],
) -> Result<String, PlotError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 420)).into_drawing_area();
        let failed = |source| PlotError::Backend {
            title: title.to_owned(),
            source,
        };
        draw_panel(&root, title, x_label, y_label, series, 20).map_err(failed)?;
        root.present().map_err(|e| failed(e.into()))?;
    }
    Ok(svg)
}

/// A grid of panels under one title, `columns` wide, each panel 600×300, as SVG text.
pub fn panel_grid(title: &str, panels: &[Panel<'_>], columns: usize) -> Result<String, PlotError> {
    let failed = |source| PlotError::Backend {
        title: title.to_owned(),
        source,
    };
    let columns = columns.max(1);
    let rows = panels.len().div_ceil(columns).max(1);
    let size = (600 * columns as u32, 300 * rows as u32 + 40);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| failed(e.into()))?;
        let body = root
            .titled(title, ("sans-serif", fitting_font(title, size.0, 24)))
            .map_err(|e| failed(e.into()))?;
        let cells = body.split_evenly((rows, columns));
        for (panel, cell) in panels.iter().zip(cells.iter()) {
            draw_panel(
                cell,
                &panel.title,
                panel.x_label,
                panel.y_label,
                &panel.series,
                16,
            )
            .map_err(failed)?;
        }
        root.present().map_err(|e| failed(e.into()))?;
    }
    Ok(svg)
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series<'_>],
    font: u32,
) -> Drawn
where
    DB::ErrorType: 'static,
{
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
    // A run that stopped on its first tick has one point or none: its panel is drawn with
    // axes around what there is (or [0, 1]) and says so in its caption.
    let empty = !x_min.is_finite();
    if empty {
        (x_min, x_max, y_min, y_max) = (0.0, 1.0, 0.0, 1.0);
    }
    if x_min >= x_max {
        (x_min, x_max) = (x_min - 0.5, x_max + 0.5);
    }
    let caption = if empty {
        format!("{title} (no data)")
    } else {
        title.to_owned()
    };
    let pad = 0.06 * (y_max - y_min).max(1e-9);
    let labelled = series.iter().any(|s| !s.label.is_empty());
    let (legend_at, headroom) = if labelled {
        legend_place(series, [x_min, x_max], [y_min - pad, y_max + pad])
    } else {
        (SeriesLabelPosition::UpperRight, 0.0)
    };
    let top = y_max + pad + headroom * (y_max - y_min + 2.0 * pad);
    area.fill(&WHITE)?;
    let font = fitting_font(&caption, area.dim_in_pixel().0, font);
    let mut chart = ChartBuilder::on(area)
        .caption(caption, ("sans-serif", font))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(x_min..x_max, (y_min - pad)..top)?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(y_label)
        .light_line_style(RGBColor(235, 235, 235))
        .max_light_lines(1)
        .draw()?;
    for s in series {
        let points = s
            .points
            .iter()
            .copied()
            .filter(|(x, y)| x.is_finite() && y.is_finite());
        let color = s.color;
        let style = color.stroke_width(if s.dashed { 1 } else { 2 });
        let drawn = if s.markers {
            chart.draw_series(points.map(|p| Circle::new(p, 4, color.filled())))?
        } else if s.dashed {
            chart.draw_series(DashedLineSeries::new(points, 6, 4, style))?
        } else {
            chart.draw_series(LineSeries::new(points, style))?
        };
        if !s.label.is_empty() {
            // The legend's sample is drawn as the curve is: dashed for a dashed one, a point
            // for points.
            let (dashed, markers) = (s.dashed, s.markers);
            drawn.label(s.label).legend(move |(x, y)| {
                let sample = [(x, y), (x + 24, y)];
                let style = color.stroke_width(if dashed { 1 } else { 2 });
                if markers {
                    Circle::new((x + 12, y), 4, color.filled()).into_dyn()
                } else if dashed {
                    DashedPathElement::new(sample, 6, 4, style).into_dyn()
                } else {
                    PathElement::new(sample, style).into_dyn()
                }
            });
        }
    }
    if labelled {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .position(legend_at)
            .draw()?;
    }
    Ok(())
}

/// A font size, at most `largest`, at which `text` fits in `width` pixels (sans-serif
/// averages about 0.55 of its size per character).
fn fitting_font(text: &str, width: u32, largest: u32) -> u32 {
    let chars = text.chars().count().max(1) as f64;
    let fits = (f64::from(width) * 0.94 / (0.55 * chars)).floor() as u32;
    fits.clamp(9, largest)
}

/// Where the legend goes: the corner of the plot whose region (a third of the width by a
/// third of the height) the curves cross least, counted on a 12 × 12 grid with each curve's
/// segments traced through it. When every corner is crossed, the plot gets headroom above
/// its data (the second value: the fraction of the data's height to add on top) and the
/// legend the upper right, above the data.
fn legend_place(series: &[Series<'_>], x: [f64; 2], y: [f64; 2]) -> (SeriesLabelPosition, f64) {
    const GRID: usize = 12;
    let (width, height) = (x[1] - x[0], y[1] - y[0]);
    let mut occupied = [[false; GRID]; GRID];
    let cell = |px: f64, py: f64| {
        let cx = (((px - x[0]) / width) * GRID as f64).clamp(0.0, GRID as f64 - 1.0) as usize;
        let cy = (((py - y[0]) / height) * GRID as f64).clamp(0.0, GRID as f64 - 1.0) as usize;
        (cx, cy)
    };
    for s in series {
        let finite: Vec<(f64, f64)> = s
            .points
            .iter()
            .copied()
            .filter(|(a, b)| a.is_finite() && b.is_finite())
            .collect();
        for pair in finite.windows(2) {
            let [(x0, y0), (x1, y1)] = [pair[0], pair[1]];
            for k in 0..=8 {
                let f = f64::from(k) / 8.0;
                let (cx, cy) = cell(x0 + f * (x1 - x0), y0 + f * (y1 - y0));
                occupied[cx][cy] = true;
            }
        }
        if let [(px, py)] = finite[..] {
            let (cx, cy) = cell(px, py);
            occupied[cx][cy] = true;
        }
    }
    let third = GRID / 3;
    let busy = |right: bool, top: bool| {
        let xs = if right { GRID - third..GRID } else { 0..third };
        let ys = if top { GRID - third..GRID } else { 0..third };
        xs.flat_map(|cx| ys.clone().map(move |cy| (cx, cy)))
            .filter(|&(cx, cy)| occupied[cx][cy])
            .count()
    };
    let corners = [
        (SeriesLabelPosition::UpperRight, busy(true, true)),
        (SeriesLabelPosition::UpperLeft, busy(false, true)),
        (SeriesLabelPosition::LowerRight, busy(true, false)),
        (SeriesLabelPosition::LowerLeft, busy(false, false)),
    ];
    let (best, crossed) = corners
        .into_iter()
        .min_by_key(|(_, n)| *n)
        .unwrap_or((SeriesLabelPosition::UpperRight, 0));
    if crossed == 0 {
        (best, 0.0)
    } else {
        (SeriesLabelPosition::UpperRight, 0.45)
    }
}

/// One group of bars in a [`bar_chart`]: a legend entry and one value per category.
pub struct BarGroup<'a> {
    /// Legend entry.
    pub label: &'a str,
    /// One value per category, in the categories' order.
    pub values: &'a [f64],
    /// Bar colour.
    pub color: RGBColor,
    /// Drawn as an outline instead of filled (a second variant of the same colour's group).
    pub outline: bool,
}

/// Horizontal grouped bars: one row per category (labelled on the left), one bar per group
/// in each row, values on [0, `x_max`], each bar's value printed at its end; as SVG text.
pub fn bar_chart(
    title: &str,
    x_label: &str,
    categories: &[String],
    groups: &[BarGroup<'_>],
    x_max: f64,
) -> Result<String, PlotError> {
    let failed = |source| PlotError::Backend {
        title: title.to_owned(),
        source,
    };
    if categories.is_empty() || groups.is_empty() {
        return Err(PlotError::NoData {
            title: title.to_owned(),
            what: "no rows to draw".into(),
        });
    }
    let rows = categories.len();
    // Below the bars, a strip for the legend: one entry per group, in two columns.
    let legend = 20 * groups.len().div_ceil(2) as u32 + 16;
    let height = 90 + 22 * (groups.len() as u32 + 1) * rows as u32 + legend;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1000, height)).into_drawing_area();
        draw_bars(&root, title, x_label, categories, groups, x_max).map_err(failed)?;
        root.present().map_err(|e| failed(e.into()))?;
    }
    Ok(svg)
}

fn draw_bars<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    x_label: &str,
    categories: &[String],
    groups: &[BarGroup<'_>],
    x_max: f64,
) -> Drawn
where
    DB::ErrorType: 'static,
{
    area.fill(&WHITE)?;
    let rows = categories.len();
    let legend_height = 20 * groups.len().div_ceil(2) as u32 + 16;
    let (width, height) = area.dim_in_pixel();
    let (area, legend) = area.split_vertically(height.saturating_sub(legend_height));
    // The legend sits under the bars, never over them.
    for (g, group) in groups.iter().enumerate() {
        let column = (g % 2) as i32;
        let x = 340 + column * ((width as i32 - 340) / 2);
        let y = 6 + 20 * (g / 2) as i32;
        let style = if group.outline {
            group.color.stroke_width(2)
        } else {
            group.color.filled()
        };
        legend.draw(&Rectangle::new([(x, y), (x + 14, y + 10)], style))?;
        legend.draw(&Text::new(
            group.label.to_owned(),
            (x + 20, y + 5),
            ("sans-serif", 13)
                .into_font()
                .color(&BLACK)
                .pos(Pos::new(HPos::Left, VPos::Center)),
        ))?;
    }
    let area = &area;
    // Row r spans [r, r + 1) on the y axis, drawn top-down; its bars share 80 % of it.
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(330)
        // Room right of x_max for the longest bar's value.
        .build_cartesian_2d(0.0..1.08 * x_max, (rows as f64)..0.0)?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .disable_y_mesh()
        .y_labels(rows * 2 + 1)
        .y_label_formatter(&|y| {
            // Labels at the rows' centres only.
            let centre = y - 0.5;
            let index = centre.round();
            if (centre - index).abs() < 1e-6 && index >= 0.0 && (index as usize) < rows {
                categories[index as usize].clone()
            } else {
                String::new()
            }
        })
        .light_line_style(RGBColor(235, 235, 235))
        .max_light_lines(1)
        .draw()?;
    let band = 0.8 / groups.len() as f64;
    for (g, group) in groups.iter().enumerate() {
        let color = group.color;
        let style = if group.outline {
            color.stroke_width(2)
        } else {
            color.filled()
        };
        let bars = group.values.iter().enumerate().map(move |(r, &v)| {
            let top = r as f64 + 0.1 + g as f64 * band;
            Rectangle::new([(0.0, top), (v.clamp(0.0, x_max), top + band * 0.9)], style)
        });
        chart.draw_series(bars)?;
        let values = group.values.iter().enumerate().map(move |(r, &v)| {
            let centre = r as f64 + 0.1 + (g as f64 + 0.45) * band;
            Text::new(
                format!("{v:.2}"),
                (v.clamp(0.0, x_max) + 0.01 * x_max, centre),
                ("sans-serif", 11)
                    .into_font()
                    .color(&BLACK)
                    .pos(Pos::new(HPos::Left, VPos::Center)),
            )
        });
        chart.draw_series(values)?;
    }
    Ok(())
}

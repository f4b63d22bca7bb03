//! One small line-chart writer on plotters' SVG backend: a title (and an
//! optional subtitle), axis labels, fixed x/y ranges, labelled series with a
//! legend, labelled horizontal reference lines and labelled point markers.
//!
//! It returns the SVG as a string and does no file IO. The output depends
//! only on the chart: no timestamps, every coordinate rounded to a pixel, and
//! every number in a label formatted with a fixed number of decimals by the
//! caller (tick labels with [`LineChart::x_decimals`]/[`LineChart::y_decimals`]).
//!
//! A point whose x or y is not finite breaks its series (a gap, e.g. at a
//! pole), and every line is clipped to the chart's ranges, so a curve that
//! leaves the range ends exactly at its edge.
//!
//! # Examples
//! ```
//! use redimu::outputs::plot::{render, Legend, LineChart, Series};
//! let mut c = LineChart::new("y = x²", "x", "y", (0.0, 1.0), (0.0, 1.0));
//! c.series.push(Series::new("x²", (0..=10).map(|i| (i as f64 / 10.0, (i * i) as f64 / 100.0)).collect()));
//! c.legend = Legend::UpperLeft;
//! let svg = render(&c).unwrap();
//! assert!(svg.starts_with("<svg") && svg.contains("x²"));
//! assert_eq!(svg, render(&c).unwrap());
//! ```

use crate::error::{Error, Result};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// The palette of the series, in order (colour-blind-friendly, after Okabe–Ito,
/// with black last).
pub const PALETTE: [RGBColor; 8] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(86, 180, 233),
    RGBColor(230, 159, 0),
    RGBColor(120, 120, 120),
    RGBColor(0, 0, 0),
];

/// How a series is stroked.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stroke {
    /// A solid line.
    Solid,
    /// A dashed line.
    Dashed,
}

/// One labelled curve.
#[derive(Clone, Debug)]
pub struct Series {
    /// Its label in the legend.
    pub label: String,
    /// Its points in order; a non-finite coordinate breaks the line.
    pub points: Vec<(f64, f64)>,
    /// Solid or dashed.
    pub stroke: Stroke,
    /// Its colour as an index into [`PALETTE`] (default: its own index).
    pub colour: Option<usize>,
}

impl Series {
    /// A solid series.
    pub fn new(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series {
            label: label.into(),
            points,
            stroke: Stroke::Solid,
            colour: None,
        }
    }

    /// The same series in colour `PALETTE[i]`.
    pub fn with_colour(mut self, i: usize) -> Self {
        self.colour = Some(i);
        self
    }

    /// The same series, dashed.
    pub fn dashed(mut self) -> Self {
        self.stroke = Stroke::Dashed;
        self
    }
}

/// A horizontal reference line across the chart (dashed grey): its label
/// goes into the legend, its optional short tag onto the line's left end.
#[derive(Clone, Debug)]
pub struct RefLine {
    /// Its height.
    pub y: f64,
    /// Its label in the legend.
    pub label: String,
    /// A short tag written just above the line at its left end.
    pub tag: Option<String>,
}

/// A marked point, drawn in the colour of a series, labelled below it.
#[derive(Clone, Debug)]
pub struct Marker {
    /// Where.
    pub x: f64,
    /// Where.
    pub y: f64,
    /// Its label.
    pub label: String,
    /// The index of the series whose colour it takes.
    pub series: usize,
}

/// Where the legend goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Legend {
    /// Outside the plotting area, to its right (never over a curve).
    Right,
    /// Inside, in the upper-left corner.
    UpperLeft,
    /// Inside, in the upper-right corner.
    UpperRight,
    /// Inside, in the lower-left corner.
    LowerLeft,
    /// Inside, in the lower-right corner.
    LowerRight,
}

/// A line chart.
#[derive(Clone, Debug)]
pub struct LineChart {
    /// The title.
    pub title: String,
    /// A smaller second line under the title.
    pub subtitle: Option<String>,
    /// The label of the x axis.
    pub x_label: String,
    /// The label of the y axis.
    pub y_label: String,
    /// The x range shown.
    pub x_range: (f64, f64),
    /// The y range shown.
    pub y_range: (f64, f64),
    /// The curves.
    pub series: Vec<Series>,
    /// Horizontal reference lines.
    pub ref_lines: Vec<RefLine>,
    /// Marked points.
    pub markers: Vec<Marker>,
    /// Where the legend goes.
    pub legend: Legend,
    /// Width and height in pixels.
    pub size: (u32, u32),
    /// About how many ticks on the x axis.
    pub x_ticks: usize,
    /// About how many ticks on the y axis.
    pub y_ticks: usize,
    /// Decimals of the x tick labels.
    pub x_decimals: usize,
    /// Decimals of the y tick labels.
    pub y_decimals: usize,
}

impl LineChart {
    /// An empty chart of 800 × 500 pixels with the legend on the right.
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
        x_range: (f64, f64),
        y_range: (f64, f64),
    ) -> Self {
        LineChart {
            title: title.into(),
            subtitle: None,
            x_label: x_label.into(),
            y_label: y_label.into(),
            x_range,
            y_range,
            series: Vec::new(),
            ref_lines: Vec::new(),
            markers: Vec::new(),
            legend: Legend::Right,
            size: (800, 500),
            x_ticks: 10,
            y_ticks: 10,
            x_decimals: 1,
            y_decimals: 1,
        }
    }
}

const FONT: &str = "sans-serif";
const TITLE_PX: u32 = 20;
const SUBTITLE_PX: u32 = 14;
const TEXT_PX: u32 = 14;
const LEGEND_LINE: i32 = 28;
const LEGEND_ROW: i32 = 20;

/// The estimated width in pixels of `text` at `px` (what a sans-serif font
/// needs on average; plotters without fonts cannot measure).
fn text_width(text: &str, px: u32) -> i32 {
    (text.chars().count() as f64 * px as f64 * 0.54).ceil() as i32
}

fn colour(c: &LineChart, i: usize) -> RGBColor {
    let k = c.series.get(i).and_then(|s| s.colour).unwrap_or(i);
    PALETTE[k % PALETTE.len()]
}

fn draw_err<E: std::fmt::Display>(title: &str) -> impl Fn(E) -> Error + '_ {
    move |e| Error::Inconsistency(format!("drawing the figure \"{title}\": {e}"))
}

/// The visible pieces of a polyline: split at non-finite points and clipped
/// to the box (Liang–Barsky on every segment).
pub fn clip_pieces(points: &[(f64, f64)], x: (f64, f64), y: (f64, f64)) -> Vec<Vec<(f64, f64)>> {
    let mut out: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut cur: Vec<(f64, f64)> = Vec::new();
    let finite = |p: &(f64, f64)| p.0.is_finite() && p.1.is_finite();
    let flush = |cur: &mut Vec<(f64, f64)>, out: &mut Vec<Vec<(f64, f64)>>| {
        if cur.len() >= 2 {
            out.push(std::mem::take(cur));
        } else {
            cur.clear();
        }
    };
    for w in points.windows(2) {
        let (a, b) = (w[0], w[1]);
        if !(finite(&a) && finite(&b)) {
            flush(&mut cur, &mut out);
            continue;
        }
        match clip_segment(a, b, x, y) {
            None => flush(&mut cur, &mut out),
            Some((p, q)) => {
                if cur.last() != Some(&p) {
                    flush(&mut cur, &mut out);
                    cur.push(p);
                }
                cur.push(q);
                if q != b {
                    flush(&mut cur, &mut out);
                }
            }
        }
    }
    flush(&mut cur, &mut out);
    out
}

fn clip_segment(
    a: (f64, f64),
    b: (f64, f64),
    x: (f64, f64),
    y: (f64, f64),
) -> Option<((f64, f64), (f64, f64))> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [
        (-dx, a.0 - x.0),
        (dx, x.1 - a.0),
        (-dy, a.1 - y.0),
        (dy, y.1 - a.1),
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
    let at = |t: f64| {
        if t == 0.0 {
            a
        } else if t == 1.0 {
            b
        } else {
            (a.0 + t * dx, a.1 + t * dy)
        }
    };
    Some((at(t0), at(t1)))
}

/// The chart as an SVG document.
pub fn render(c: &LineChart) -> Result<String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, c.size).into_drawing_area();
        draw(&root, c)?;
        root.present().map_err(draw_err(&c.title))?;
    }
    Ok(svg)
}

fn legend_width(c: &LineChart) -> i32 {
    let w = c
        .series
        .iter()
        .map(|s| &s.label)
        .chain(c.ref_lines.iter().map(|r| &r.label))
        .map(|l| text_width(l, TEXT_PX))
        .max()
        .unwrap_or(0);
    w + LEGEND_LINE + 24
}

fn draw(root: &DrawingArea<SVGBackend<'_>, Shift>, c: &LineChart) -> Result<()> {
    let err = draw_err(&c.title);
    root.fill(&WHITE).map_err(&err)?;
    let (w, _) = c.size;
    let text = |px: u32| TextStyle::from((FONT, px).into_font()).color(&BLACK);
    // Title and subtitle, centred over the whole figure.
    let top = 10;
    root.draw(&Text::new(
        c.title.clone(),
        (w as i32 / 2, top),
        text(TITLE_PX).pos(Pos::new(HPos::Center, VPos::Top)),
    ))
    .map_err(&err)?;
    let mut header = top + TITLE_PX as i32 + 6;
    if let Some(sub) = &c.subtitle {
        root.draw(&Text::new(
            sub.clone(),
            (w as i32 / 2, header),
            text(SUBTITLE_PX).pos(Pos::new(HPos::Center, VPos::Top)),
        ))
        .map_err(&err)?;
        header += SUBTITLE_PX as i32 + 6;
    }
    let (_, body) = root.split_vertically(header + 4);
    let (chart_area, legend_area) = if c.legend == Legend::Right {
        let lw = legend_width(c);
        let (a, b) = body.split_horizontally(w as i32 - lw - 14);
        (a, Some(b))
    } else {
        (body.clone(), None)
    };
    let (x0, x1) = c.x_range;
    let (y0, y1) = c.y_range;
    let mut chart = ChartBuilder::on(&chart_area)
        .margin_left(10)
        .margin_right(if legend_area.is_some() { 10 } else { 24 })
        .margin_top(6)
        .margin_bottom(10)
        .x_label_area_size(48)
        .y_label_area_size(64)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(&err)?;
    let xf = |v: &f64| format!("{:.*}", c.x_decimals, v);
    let yf = |v: &f64| format!("{:.*}", c.y_decimals, v);
    chart
        .configure_mesh()
        .x_labels(c.x_ticks)
        .y_labels(c.y_ticks)
        .x_label_formatter(&xf)
        .y_label_formatter(&yf)
        .max_light_lines(1)
        .bold_line_style(RGBColor(225, 225, 225))
        .light_line_style(RGBColor(245, 245, 245))
        .axis_style(BLACK)
        .label_style((FONT, 13))
        .axis_desc_style((FONT, 15))
        .x_desc(c.x_label.clone())
        .y_desc(c.y_label.clone())
        .draw()
        .map_err(&err)?;
    // Reference lines, under the curves.
    let ref_style = ShapeStyle::from(RGBColor(90, 90, 90)).stroke_width(1);
    for r in &c.ref_lines {
        for piece in clip_pieces(&[(x0, r.y), (x1, r.y)], c.x_range, c.y_range) {
            chart
                .draw_series(DashedLineSeries::new(piece, 6, 4, ref_style))
                .map_err(&err)?;
        }
    }
    // The curves.
    for (i, s) in c.series.iter().enumerate() {
        let style = ShapeStyle::from(colour(c, i)).stroke_width(2);
        for piece in clip_pieces(&s.points, c.x_range, c.y_range) {
            match s.stroke {
                Stroke::Solid => chart.draw_series(LineSeries::new(piece, style)).map(|_| ()),
                Stroke::Dashed => chart
                    .draw_series(DashedLineSeries::new(piece, 8, 5, style))
                    .map(|_| ()),
            }
            .map_err(&err)?;
        }
    }
    // Reference-line tags, at the left end just above the line.
    let (px, py) = chart.plotting_area().get_pixel_range();
    for r in &c.ref_lines {
        let Some(tag) = &r.tag else { continue };
        if r.y < y0 || r.y > y1 {
            continue;
        }
        let (_, y) = chart.backend_coord(&(x0, r.y));
        let at = (px.start + 6, y - 3);
        halo(root, at, tag, TEXT_PX, HPos::Left).map_err(&err)?;
        root.draw(&Text::new(
            tag.clone(),
            at,
            text(TEXT_PX)
                .color(&RGBColor(60, 60, 60))
                .pos(Pos::new(HPos::Left, VPos::Bottom)),
        ))
        .map_err(&err)?;
    }
    // Markers, each label placed below its point (under a minimum its own
    // curve is not there) and moved down past any label already placed
    // that it would overlap.
    let mut placed: Vec<(i32, i32, i32, i32)> = Vec::new();
    for m in &c.markers {
        if !(x0..=x1).contains(&m.x) || !(y0..=y1).contains(&m.y) {
            continue;
        }
        let (mx, my) = chart.backend_coord(&(m.x, m.y));
        let col = colour(c, m.series);
        root.draw(&Circle::new((mx, my), 4, ShapeStyle::from(col).filled()))
            .map_err(&err)?;
        root.draw(&Circle::new(
            (mx, my),
            4,
            ShapeStyle::from(BLACK).stroke_width(1),
        ))
        .map_err(&err)?;
        let tw = text_width(&m.label, TEXT_PX - 1);
        let th = TEXT_PX as i32;
        let left = (mx - tw / 2).clamp(px.start + 2, px.end - tw - 2);
        let mut bottom = my + 8 + th;
        loop {
            let bx = (left, bottom - th, left + tw, bottom);
            match placed
                .iter()
                .find(|p| bx.0 < p.2 && p.0 < bx.2 && bx.1 < p.3 && p.1 < bx.3)
            {
                Some(p) => bottom = p.3 + 2 + th,
                None => {
                    placed.push(bx);
                    break;
                }
            }
        }
        halo(
            root,
            (left + tw / 2, bottom),
            &m.label,
            TEXT_PX - 1,
            HPos::Center,
        )
        .map_err(&err)?;
        root.draw(&Text::new(
            m.label.clone(),
            (left + tw / 2, bottom),
            text(TEXT_PX - 1)
                .color(&col.mix(1.0))
                .pos(Pos::new(HPos::Center, VPos::Bottom)),
        ))
        .map_err(&err)?;
    }
    // The legend.
    let rows = c.series.len() + c.ref_lines.len();
    if rows == 0 {
        return Ok(());
    }
    let lw = legend_width(c);
    let lh = LEGEND_ROW * rows as i32 + 10;
    let (lx, ly) = match (c.legend, &legend_area) {
        (Legend::Right, Some(a)) => {
            let (ax, _) = a.get_pixel_range();
            (ax.start + 4, py.start)
        }
        (Legend::UpperLeft, _) => (px.start + 10, py.start + 10),
        (Legend::UpperRight, _) | (Legend::Right, None) => (px.end - lw - 10, py.start + 10),
        (Legend::LowerLeft, _) => (px.start + 10, py.end - lh - 10),
        (Legend::LowerRight, _) => (px.end - lw - 10, py.end - lh - 10),
    };
    root.draw(&Rectangle::new(
        [(lx, ly), (lx + lw, ly + lh)],
        ShapeStyle::from(WHITE).filled(),
    ))
    .map_err(&err)?;
    root.draw(&Rectangle::new(
        [(lx, ly), (lx + lw, ly + lh)],
        ShapeStyle::from(RGBColor(160, 160, 160)).stroke_width(1),
    ))
    .map_err(&err)?;
    for (i, s) in c.series.iter().enumerate() {
        let y = ly + 5 + LEGEND_ROW * i as i32 + LEGEND_ROW / 2;
        let style = ShapeStyle::from(colour(c, i)).stroke_width(2);
        let (a, b) = ((lx + 8, y), (lx + 8 + LEGEND_LINE - 6, y));
        match s.stroke {
            Stroke::Solid => root.draw(&PathElement::new(vec![a, b], style)),
            Stroke::Dashed => root
                .draw(&PathElement::new(vec![a, (a.0 + 8, y)], style))
                .and(root.draw(&PathElement::new(vec![(b.0 - 8, y), b], style))),
        }
        .map_err(&err)?;
        root.draw(&Text::new(
            s.label.clone(),
            (lx + 8 + LEGEND_LINE, y),
            text(TEXT_PX).pos(Pos::new(HPos::Left, VPos::Center)),
        ))
        .map_err(&err)?;
    }
    for (j, r) in c.ref_lines.iter().enumerate() {
        let y = ly + 5 + LEGEND_ROW * (c.series.len() + j) as i32 + LEGEND_ROW / 2;
        let style = ShapeStyle::from(RGBColor(90, 90, 90)).stroke_width(1);
        for k in 0..3 {
            let a = lx + 8 + 8 * k;
            root.draw(&PathElement::new(vec![(a, y), (a + 5, y)], style))
                .map_err(&err)?;
        }
        root.draw(&Text::new(
            r.label.clone(),
            (lx + 8 + LEGEND_LINE, y),
            text(TEXT_PX).pos(Pos::new(HPos::Left, VPos::Center)),
        ))
        .map_err(&err)?;
    }
    Ok(())
}

/// A white box behind a text whose bottom is at `at`, so that it stays
/// readable over grid and curves.
fn halo(
    root: &DrawingArea<SVGBackend<'_>, Shift>,
    at: (i32, i32),
    text: &str,
    px: u32,
    h: HPos,
) -> std::result::Result<(), DrawingAreaErrorKind<std::io::Error>> {
    let w = text_width(text, px);
    let x = match h {
        HPos::Left => at.0,
        HPos::Center => at.0 - w / 2,
        HPos::Right => at.0 - w,
    };
    root.draw(&Rectangle::new(
        [(x - 2, at.1 - px as i32 - 1), (x + w + 2, at.1 + 2)],
        ShapeStyle::from(WHITE.mix(0.8)).filled(),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clipping_splits_at_gaps_and_edges() {
        let pts = [
            (0.0, 0.5),
            (1.0, 2.0),
            (2.0, 0.5),
            (3.0, f64::NAN),
            (4.0, 0.2),
            (5.0, 0.4),
        ];
        let p = clip_pieces(&pts, (0.0, 5.0), (0.0, 1.0));
        assert_eq!(p.len(), 3);
        let near = |a: &[(f64, f64)], b: &[(f64, f64)]| {
            a.len() == b.len()
                && a.iter()
                    .zip(b)
                    .all(|(p, q)| (p.0 - q.0).abs() < 1e-12 && (p.1 - q.1).abs() < 1e-12)
        };
        assert!(near(&p[0], &[(0.0, 0.5), (1.0 / 3.0, 1.0)]));
        assert!(near(&p[1], &[(5.0 / 3.0, 1.0), (2.0, 0.5)]));
        assert!(near(&p[2], &[(4.0, 0.2), (5.0, 0.4)]));
    }

    #[test]
    fn render_is_deterministic_and_escapes_text() {
        let mut c = LineChart::new("a < b & c", "x", "y", (0.0, 1.0), (0.0, 1.0));
        c.series
            .push(Series::new("s", vec![(0.0, 0.0), (1.0, 1.0)]).dashed());
        c.ref_lines.push(RefLine {
            y: 0.5,
            label: "half".into(),
            tag: Some("½".into()),
        });
        c.markers.push(Marker {
            x: 0.5,
            y: 0.5,
            label: "m".into(),
            series: 0,
        });
        let a = render(&c).unwrap();
        assert_eq!(a, render(&c).unwrap());
        assert!(a.contains("a &lt; b &amp; c"));
    }
}

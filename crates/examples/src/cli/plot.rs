//! `--plot FILE.svg` of the sweeps: the cost along each self-motion loop (`self-motion`),
//! the cost and the task error against time (`track`), the cost per iteration (`optimize`).
//! Line charts in stacked panels, written through the paper figures' SVG writer (plotters).

use std::path::Path;

use plotters::prelude::*;

use super::common::CliResult;
use super::paper::figure::{write_svg, AFTER, BEFORE, GUIDE, OBJECT};

/// A curve of a panel: its points in order and how it is drawn.
#[derive(Debug, Clone)]
pub struct Curve {
    /// The legend entry (none: not listed).
    pub label: Option<String>,
    /// (x, y) in the panel's units, in drawing order.
    pub points: Vec<(f64, f64)>,
    /// Its colour.
    pub color: RGBColor,
    /// Its stroke width, px.
    pub width: u32,
}

/// What a marked point is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MarkKind {
    /// The largest value (a red ▲ with its value).
    Worst,
    /// The smallest value (a green ▼ with its value).
    Best,
    /// An interior local minimum (a small black ▼).
    LocalMin,
    /// An interior local maximum (a small black ▲).
    LocalMax,
    /// The start (a grey ●).
    Start,
}

/// A marked point of a panel.
#[derive(Debug, Clone, Copy)]
pub struct Mark {
    /// Where, in the panel's units.
    pub x: f64,
    /// Where, in the panel's units.
    pub y: f64,
    /// What it is.
    pub kind: MarkKind,
}

/// One chart of a plot.
#[derive(Debug, Clone)]
pub struct Panel {
    /// Its title.
    pub title: String,
    /// The x axis' description with unit.
    pub x_desc: String,
    /// The y axis' description with unit.
    pub y_desc: String,
    /// Logarithmic y (values ≤ 0 are drawn at the smallest positive one).
    pub log_y: bool,
    /// Its curves.
    pub curves: Vec<Curve>,
    /// Its marked points.
    pub marks: Vec<Mark>,
}

/// The colours of successive loops or series.
pub const PALETTE: [RGBColor; 6] =
    [BEFORE, AFTER, OBJECT, RGBColor(140, 60, 160), RGBColor(200, 150, 20), RGBColor(20, 150, 160)];

/// The range [lo, hi] of `values` widened by 6 % (or around a single value), on a log axis
/// over the positive values only.
fn range(values: impl Iterator<Item = f64>, log: bool) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite() && (!log || *v > 0.0))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| (l.min(v), h.max(v)));
    if !lo.is_finite() {
        return if log { (1e-16, 1.0) } else { (0.0, 1.0) };
    }
    if log {
        let (l, h) = (lo.log10(), hi.log10().max(lo.log10() + 1.0));
        let pad = 0.06 * (h - l);
        (10f64.powf(l - pad), 10f64.powf(h + pad))
    } else {
        let span = if hi > lo { hi - lo } else { lo.abs().max(1e-300) };
        (lo - 0.06 * span, hi + 0.06 * span)
    }
}

/// A y tick's label: `1e-15`, `2.5e-3` on a log axis; on a linear one plain decimals
/// (`0.018`, trimmed of float noise; 0 within 10⁻⁹ of the axis' `span`), or `2.5e-10` for
/// values below 10⁻³ or from 10⁶ on.
fn tick(v: f64, log: bool, span: f64) -> String {
    if log {
        let t = format!("{v:.1e}");
        t.replace(".0e", "e")
    } else if v.abs() <= 1e-9 * span {
        "0".into()
    } else if v.abs() < 1e-3 || v.abs() >= 1e6 {
        let t = format!("{v:.3e}");
        let (mantissa, exponent) = t.split_once('e').unwrap_or((&t, "0"));
        format!("{}e{exponent}", mantissa.trim_end_matches('0').trim_end_matches('.'))
    } else {
        let t = format!("{v:.6}");
        t.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

/// Writes `panels` stacked top to bottom as one SVG at `path`, `caption` (the numbers in
/// words) below them.
pub fn write_panels(path: &Path, panels: &[Panel], caption: &[String]) -> CliResult<()> {
    let height = 380 * panels.len().max(1) as u32;
    write_svg(path, (900, height), caption, |area| {
        let areas = area.split_evenly((panels.len().max(1), 1));
        for (panel, area) in panels.iter().zip(&areas) {
            draw_panel(area, panel)?;
        }
        Ok(())
    })
}

/// Draws one panel into `area`.
fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    p: &Panel,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let xs = p.curves.iter().flat_map(|c| c.points.iter().map(|q| q.0)).chain(p.marks.iter().map(|m| m.x));
    let (x0, x1) = range(xs, false);
    let ys = p.curves.iter().flat_map(|c| c.points.iter().map(|q| q.1)).chain(p.marks.iter().map(|m| m.y));
    let (y0, y1) = range(ys, p.log_y);
    let floor = |y: f64| if p.log_y { y.max(y0) } else { y };
    let mut builder = ChartBuilder::on(area);
    builder.caption(&p.title, ("sans-serif", 16)).margin(12).x_label_area_size(36).y_label_area_size(70);
    macro_rules! body {
        ($chart:ident) => {{
            $chart
                .configure_mesh()
                .x_desc(p.x_desc.as_str())
                .y_desc(p.y_desc.as_str())
                .y_label_formatter(&|v: &f64| tick(*v, p.log_y, y1 - y0))
                .draw()?;
            let mut labelled = false;
            for c in &p.curves {
                let s = $chart.draw_series(LineSeries::new(
                    c.points.iter().map(|&(x, y)| (x, floor(y))),
                    c.color.stroke_width(c.width),
                ))?;
                if let Some(label) = &c.label {
                    labelled = true;
                    let (color, width) = (c.color, c.width);
                    s.label(label.as_str()).legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(width))
                    });
                }
            }
            for m in &p.marks {
                let at = (m.x, floor(m.y));
                // a value's label goes left of a mark in the right third, so that it stays inside
                let dx = if m.x > x0 + 0.67 * (x1 - x0) { -120 } else { 8 };
                let red = RGBColor(200, 30, 30);
                let green = RGBColor(20, 140, 40);
                match m.kind {
                    MarkKind::Worst => {
                        $chart.draw_series(std::iter::once(TriangleMarker::new(at, 8, red.filled())))?;
                        $chart.draw_series(std::iter::once(
                            EmptyElement::at(at)
                                + Text::new(format!("worst {:.4e}", m.y), (dx, -16), ("sans-serif", 12)),
                        ))?;
                    }
                    MarkKind::Best => {
                        $chart.draw_series(std::iter::once(
                            EmptyElement::at(at)
                                + Polygon::new(vec![(-7, -6), (7, -6), (0, 7)], green.filled()),
                        ))?;
                        $chart.draw_series(std::iter::once(
                            EmptyElement::at(at)
                                + Text::new(format!("best {:.4e}", m.y), (dx, 6), ("sans-serif", 12)),
                        ))?;
                    }
                    MarkKind::LocalMin => {
                        $chart.draw_series(std::iter::once(
                            EmptyElement::at(at)
                                + Polygon::new(vec![(-4, -4), (4, -4), (0, 4)], BLACK.filled()),
                        ))?;
                    }
                    MarkKind::LocalMax => {
                        $chart.draw_series(std::iter::once(TriangleMarker::new(at, 5, BLACK.filled())))?;
                    }
                    MarkKind::Start => {
                        $chart.draw_series(std::iter::once(Circle::new(at, 5, GUIDE.filled())))?;
                    }
                }
            }
            if labelled {
                $chart
                    .configure_series_labels()
                    .position(SeriesLabelPosition::UpperRight)
                    .background_style(WHITE.mix(0.85))
                    .border_style(GUIDE)
                    .label_font(("sans-serif", 11))
                    .draw()?;
            }
        }};
    }
    if p.log_y {
        let mut chart = builder.build_cartesian_2d(x0..x1, (y0..y1).log_scale())?;
        body!(chart);
    } else {
        let mut chart = builder.build_cartesian_2d(x0..x1, y0..y1)?;
        body!(chart);
    }
    Ok(())
}

/// Splits `(x, y, inside)` points into curves: the runs inside the limits wide and in
/// `color`, the rest thin and grey; a run starts where the previous one ended.
pub fn split_by_feasibility(
    points: &[(f64, f64, bool)],
    color: RGBColor,
    label: Option<String>,
) -> Vec<Curve> {
    let mut curves: Vec<Curve> = Vec::new();
    let mut label = label;
    for (k, &(x, y, inside)) in points.iter().enumerate() {
        let starts_new = k == 0 || points[k - 1].2 != inside;
        if starts_new {
            let mut run = Curve {
                label: if inside { label.take() } else { None },
                points: Vec::new(),
                color: if inside { color } else { GUIDE },
                width: if inside { 2 } else { 1 },
            };
            if k > 0 {
                run.points.push((points[k - 1].0, points[k - 1].1));
            }
            curves.push(run);
        }
        if let Some(c) = curves.last_mut() {
            c.points.push((x, y));
        }
    }
    curves
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn feasibility_runs_join_where_they_change() {
        let pts = [(0.0, 1.0, true), (1.0, 2.0, true), (2.0, 3.0, false), (3.0, 4.0, true)];
        let c = split_by_feasibility(&pts, BEFORE, Some("loop 0".into()));
        assert_eq!(c.len(), 3);
        assert_eq!(c[0].points, vec![(0.0, 1.0), (1.0, 2.0)]);
        assert_eq!(c[1].points, vec![(1.0, 2.0), (2.0, 3.0)]);
        assert_eq!(c[2].points, vec![(2.0, 3.0), (3.0, 4.0)]);
        assert_eq!(c[0].label.as_deref(), Some("loop 0"));
        assert!(c[2].label.is_none(), "the legend names a loop once");
        assert_eq!((c[1].color, c[1].width), (GUIDE, 1));
    }

    #[test]
    fn log_range_ignores_zero_and_negative_values() {
        let (lo, hi) = range([0.0, -1.0, 1e-12, 1e-9].into_iter(), true);
        assert!(lo < 1e-12 && lo > 1e-14, "{lo}");
        assert!(hi > 1e-9 && hi < 1e-7, "{hi}");
        assert_eq!(tick(1e-15, true, 1.0), "1e-15");
        assert_eq!(tick(2.5e-3, true, 1.0), "2.5e-3");
        assert_eq!(tick(0.018000000000000002, false, 1.0), "0.018");
        assert_eq!(tick(-0.0, false, 1.0), "0");
        assert_eq!(tick(2.5e-10, false, 1e-9), "2.5e-10");
        assert_eq!(tick(1.4e-17, false, 0.02), "0");
        assert_eq!(tick(-4e7, false, 1.0), "-4e7");
        let (lo, hi) = range([2.0, 2.0].into_iter(), false);
        assert!(lo < 2.0 && hi > 2.0);
    }
}

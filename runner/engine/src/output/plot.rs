//! Plots declared in experiment files, drawn with plotters into PNG and SVG. Text is rendered with
//! an embedded DejaVu Sans (no system fonts), so output is identical on every machine.
//!
//! What makes them printable: a title per plot (its `title`, else "y vs x" with the `where`
//! filter), one series per distinct combination of the `series` columns, each with its own
//! colour, marker *and* dash pattern (coincident series stay visible), a legend titled with the
//! series columns in a panel beside the data (never over it), ticks chosen here — every decade a
//! log axis spans is labelled, and labels are printed with as many digits as it takes to make them
//! distinct — and reference lines: a constant, a column (e.g. the smooth limit) and a slope
//! triangle. The experiment file's `title`, `x_label` and `y_label` are the figures' markup
//! (`λ_{h}`, `h^2`, `\lambda`: real subscripts, superscripts and symbols in PNG and SVG); column
//! names and values are set as written.

use std::path::Path;

use plotters::coord::ranged1d::{AsRangedCoord, DefaultFormatting, KeyPointHint, Ranged};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::canonical::{cell_text, format_float};
use crate::config::model::{PlotSpec, PlotStyle, ReferenceSpec};
use crate::error::{Error, Result};
use crate::output::table::{parse_number, Table};
use crate::output::write_atomic;

/// Image size in pixels.
pub const SIZE: (u32, u32) = (1100, 640);
/// Width of the legend panel right of the data.
const LEGEND_WIDTH: u32 = 250;

/// One series: label, points, optional colour values, and the reference columns at its x values.
struct Series {
    label: String,
    points: Vec<(f64, f64)>,
    colors: Vec<f64>,
    references: Vec<Vec<(f64, f64)>>,
}

/// Colour-blind-safe palette (Okabe–Ito, black last).
const PALETTE: [RGBColor; 8] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(240, 228, 66),
    RGBColor(0, 0, 0),
];

/// Marker shapes, cycled with a period coprime to the palette's.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Marker {
    Disc,
    OpenSquare,
    Triangle,
    Cross,
    OpenCircle,
    Diamond,
    Plus,
}
const MARKERS: [Marker; 7] = [
    Marker::Disc,
    Marker::OpenSquare,
    Marker::Triangle,
    Marker::Cross,
    Marker::OpenCircle,
    Marker::Diamond,
    Marker::Plus,
];
/// Dash patterns (dash, gap) in pixels; `None` is solid.
const DASHES: [Option<(u32, u32)>; 3] = [None, Some((10, 5)), Some((3, 4))];

/// The look of series `i`: colour, marker and dash pattern all change with `i`.
fn style_of(i: usize) -> (RGBColor, Marker, Option<(u32, u32)>) {
    (PALETTE[i % PALETTE.len()], MARKERS[i % MARKERS.len()], DASHES[i % DASHES.len()])
}

/// Draws `spec` from `table` into `<dir>/<name>.png` and `.svg`.
pub fn draw(dir: &Path, spec: &PlotSpec, table: &Table) -> Result<()> {
    let png_path = dir.join(format!("{}.png", spec.name));
    let (png, svg) = render_both(spec, table).map_err(|m| Error::Other(format!("plot `{}`: {m}", spec.name)))?;
    write_atomic(&png_path, &png)?;
    write_atomic(&dir.join(format!("{}.svg", spec.name)), svg.as_bytes())
}

/// Whether some row of `table` passes the plot's `where` filter (an override can leave none). A
/// filter on a column the table lacks counts as selecting: drawing then names the column.
pub fn selects_rows(spec: &PlotSpec, table: &Table) -> bool {
    let filters: Option<Vec<(usize, String)>> =
        spec.filter.iter().map(|(k, v)| table.column(k).map(|c| (c, cell_text(v)))).collect();
    filters.is_none_or(|f| table.rows.iter().any(|row| f.iter().all(|(c, v)| &row[*c] == v)))
}

/// PNG bytes and SVG text of a plot.
pub fn render_both(spec: &PlotSpec, table: &Table) -> std::result::Result<(Vec<u8>, String), String> {
    polycmc_render::register_font();
    let series = collect_series(spec, table)?;
    let mut rgb = vec![0u8; 3 * (SIZE.0 * SIZE.1) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, SIZE).into_drawing_area();
        render(&root, spec, &series)?;
        root.present().map_err(|e| e.to_string())?;
    }
    let rgba: Vec<u8> = rgb.chunks_exact(3).flat_map(|c| [c[0], c[1], c[2], 255]).collect();
    let png = crate::output::artefacts::encode_png(SIZE.0, SIZE.1, &rgba)?;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        render(&root, spec, &series)?;
        root.present().map_err(|e| e.to_string())?;
    }
    Ok((png, svg))
}

fn collect_series(spec: &PlotSpec, table: &Table) -> std::result::Result<Vec<Series>, String> {
    let col = |name: &str| {
        table.column(name).ok_or(format!(
            "table `{}` has no column `{name}` (columns: {})",
            table.name,
            table.columns.join(", ")
        ))
    };
    let (xc, yc) = (col(&spec.x)?, col(&spec.y)?);
    let sc: Vec<usize> = spec.series_columns().into_iter().map(col).collect::<std::result::Result<_, _>>()?;
    let cc = spec.color.as_deref().map(col).transpose()?;
    let rc: Vec<usize> =
        spec.reference.iter().filter_map(|r| r.column.as_deref()).map(col).collect::<std::result::Result<_, _>>()?;
    let filters: Vec<(usize, String)> =
        spec.filter.iter().map(|(k, v)| Ok((col(k)?, cell_text(v)))).collect::<std::result::Result<_, String>>()?;
    let plottable = |v: f64, log: bool| v.is_finite() && (!log || v > 0.0);
    let mut series: Vec<Series> = Vec::new();
    for r in 0..table.rows.len() {
        if filters.iter().any(|(c, v)| &table.rows[r][*c] != v) {
            continue;
        }
        let (Some(x), Some(y)) = (table.number(r, xc), table.number(r, yc)) else { continue };
        if !plottable(x, spec.x_log) || !plottable(y, spec.y_log) {
            continue;
        }
        let label = if sc.is_empty() {
            spec.y.clone()
        } else {
            sc.iter().map(|&c| table.rows[r][c].as_str()).collect::<Vec<_>>().join(", ")
        };
        let i = match series.iter().position(|s| s.label == label) {
            Some(i) => i,
            None => {
                let references = vec![Vec::new(); rc.len()];
                series.push(Series { label, points: Vec::new(), colors: Vec::new(), references });
                series.len() - 1
            }
        };
        series[i].points.push((x, y));
        series[i].colors.push(cc.and_then(|c| parse_number(&table.rows[r][c])).unwrap_or(0.0));
        for (k, &c) in rc.iter().enumerate() {
            if let Some(v) = table.number(r, c).filter(|v| plottable(*v, spec.y_log)) {
                series[i].references[k].push((x, v));
            }
        }
    }
    if series.is_empty() {
        return Err(format!("no plottable rows in table `{}`", table.name));
    }
    Ok(series)
}

/// Least-squares slope of log y against log x (the observed convergence order).
pub fn log_log_slope(points: &[(f64, f64)]) -> Option<f64> {
    let pts: Vec<(f64, f64)> =
        points.iter().filter(|(x, y)| *x > 0.0 && *y > 0.0).map(|(x, y)| (x.ln(), y.ln())).collect();
    if pts.len() < 2 {
        return None;
    }
    let n = pts.len() as f64;
    let (mx, my) = (pts.iter().map(|p| p.0).sum::<f64>() / n, pts.iter().map(|p| p.1).sum::<f64>() / n);
    let sxx: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
    let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    (sxx > 0.0).then(|| sxy / sxx)
}

/// The data range padded by 5 % (of the decades on a log axis), or the spec's fixed range.
fn bounds(values: impl Iterator<Item = f64>, log: bool, fixed: Option<[f64; 2]>) -> (f64, f64) {
    if let Some([a, b]) = fixed {
        return (a, b);
    }
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if log {
        if lo == hi {
            return (lo / 2.0, hi * 2.0);
        }
        let f = (hi / lo).powf(0.05);
        (lo / f, hi * f)
    } else {
        let pad = if hi > lo { 0.05 * (hi - lo) } else { lo.abs().max(1.0) * 0.5 };
        (lo - pad, hi + pad)
    }
}

/// Ticks of an axis: labelled (bold) positions and unlabelled grid (light) positions.
#[derive(Debug, Clone, PartialEq)]
pub struct Ticks {
    /// Labelled positions, increasing.
    pub major: Vec<f64>,
    /// Grid-only positions.
    pub minor: Vec<f64>,
}

/// Ticks of a log axis on `[lo, hi]`: every decade inside, plus 2· and 5· when fewer than three
/// decades fall inside; minor grid at 2..9 per decade.
pub fn log_ticks(lo: f64, hi: f64) -> Ticks {
    let (k0, k1) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
    let inside = |v: f64| v >= lo * (1.0 - 1e-12) && v <= hi * (1.0 + 1e-12);
    let decades: Vec<f64> = (k0..=k1).map(|k| 10f64.powi(k)).filter(|&v| inside(v)).collect();
    let mut minor = Vec::new();
    for k in k0..=k1 {
        minor.extend((2..10).map(|m| f64::from(m) * 10f64.powi(k)).filter(|&v| inside(v)));
    }
    if decades.len() >= 3 {
        return Ticks { major: decades, minor };
    }
    let mut major: Vec<f64> =
        (k0..=k1).flat_map(|k| [1.0, 2.0, 5.0].map(|m| m * 10f64.powi(k))).filter(|&v| inside(v)).collect();
    if major.len() < 3 {
        major = linear_ticks(lo, hi).major.into_iter().filter(|v| *v > 0.0).collect();
    }
    Ticks { major, minor }
}

/// Ticks of a linear axis: a 1-2-5 step giving about 8 labels.
pub fn linear_ticks(lo: f64, hi: f64) -> Ticks {
    let raw = (hi - lo) / 8.0;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0].into_iter().map(|m| m * mag).find(|s| *s >= raw).unwrap_or(10.0 * mag);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    let major = (first..=last).map(|i| if i == 0 { 0.0 } else { i as f64 * step }).collect();
    Ticks { major, minor: Vec::new() }
}

const SUPERSCRIPT: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];

/// Tick labels: on a log axis decades as 10ⁿ (plain for 0.01 … 1000) and 2·/5· ticks with one
/// significant digit; on a linear axis every label with the decimals of the tick step (so labels
/// are distinct and exact), in scientific notation outside [10⁻³, 10⁵). Should two labels still
/// coincide, digits are added until they differ.
pub fn tick_labels(ticks: &[f64], log: bool) -> Vec<String> {
    for extra in 0..17 {
        let labels: Vec<String> =
            if log { ticks.iter().map(|&v| log_label(v, 1 + extra)).collect() } else { linear_labels(ticks, extra) };
        let mut sorted = labels.clone();
        sorted.sort();
        sorted.dedup();
        if sorted.len() == labels.len() {
            return labels;
        }
    }
    ticks.iter().map(|&v| format_float(v)).collect()
}

fn log_label(v: f64, digits: usize) -> String {
    let k = v.log10().round();
    if (v / 10f64.powf(k) - 1.0).abs() < 1e-9 && !(-2.0..=3.0).contains(&k) {
        let exp = k as i32;
        let digits: String =
            exp.unsigned_abs().to_string().chars().map(|c| SUPERSCRIPT[c as usize - '0' as usize]).collect();
        return format!("10{}{digits}", if exp < 0 { "⁻" } else { "" });
    }
    if (1e-3..1e5).contains(&v) {
        let decimals = (digits as i32 - 1 - v.log10().floor() as i32).max(0) as usize;
        trim_zeros(&format!("{v:.decimals$}"))
    } else {
        trim_zeros(&format!("{v:.prec$e}", prec = digits - 1))
    }
}

fn linear_labels(ticks: &[f64], extra: usize) -> Vec<String> {
    let step = ticks.windows(2).map(|w| w[1] - w[0]).fold(f64::INFINITY, f64::min);
    let max_abs = ticks.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let step = if step.is_finite() && step > 0.0 { step } else { max_abs.max(1.0) };
    let fixed = (1e-3..1e5).contains(&max_abs);
    ticks
        .iter()
        .map(|&v| {
            if v == 0.0 {
                "0".to_string()
            } else if fixed {
                let decimals = ((-step.log10() - 1e-9).ceil().max(0.0) as usize) + extra;
                trim_zeros(&format!("{v:.decimals$}"))
            } else {
                let digits = ((max_abs / step).log10().ceil().max(0.0) as usize) + 1 + extra;
                trim_zeros(&format!("{v:.prec$e}", prec = digits - 1))
            }
        })
        .collect()
}

fn trim_zeros(s: &str) -> String {
    match s.split_once('e') {
        Some((m, e)) => {
            format!("{}e{e}", if m.contains('.') { m.trim_end_matches('0').trim_end_matches('.') } else { m })
        }
        None if s.contains('.') => s.trim_end_matches('0').trim_end_matches('.').to_string(),
        None => s.to_string(),
    }
}

/// The default title: "y vs x", with the row filter.
pub fn default_title(spec: &PlotSpec) -> String {
    let (x, y) = (spec.x_label.as_deref().unwrap_or(&spec.x), spec.y_label.as_deref().unwrap_or(&spec.y));
    let filter: Vec<String> = spec.filter.iter().map(|(k, v)| format!("{k} = {}", cell_text(v))).collect();
    if filter.is_empty() {
        format!("{y} vs {x}")
    } else {
        format!("{y} vs {x} ({})", filter.join(", "))
    }
}

fn has_legend(spec: &PlotSpec) -> bool {
    spec.series.is_some() || spec.fit_slope || spec.reference.iter().any(|r| r.slope.is_none())
}

fn render<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    spec: &PlotSpec,
    series: &[Series],
) -> std::result::Result<(), String> {
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let title = spec.title.clone().unwrap_or_else(|| verbatim(&default_title(spec)));
    let (top, root) = root.split_vertically(TITLE_HEIGHT);
    let centre = ((SIZE.0 / 2) as i32, TITLE_HEIGHT as i32 - 10);
    draw_markup(&top, &title, centre, 24.0, Align::Centre).map_err(|e| e.to_string())?;
    let (data, legend) = if has_legend(spec) {
        let (a, b) = root.split_horizontally((SIZE.0 - LEGEND_WIDTH) as i32);
        (a, Some(b))
    } else {
        (root.clone(), None)
    };
    let refs_y = spec.reference.iter().filter_map(|r| r.y);
    let all_y =
        series.iter().flat_map(|s| s.points.iter().map(|p| p.1).chain(s.references.iter().flatten().map(|p| p.1)));
    let (x0, x1) = bounds(series.iter().flat_map(|s| s.points.iter().map(|p| p.0)), spec.x_log, spec.x_range);
    let (y0, y1) = bounds(all_y.chain(refs_y.filter(|v| !spec.y_log || *v > 0.0)), spec.y_log, spec.y_range);
    let xt = if spec.x_log { log_ticks(x0, x1) } else { linear_ticks(x0, x1) };
    let yt = if spec.y_log { log_ticks(y0, y1) } else { linear_ticks(y0, y1) };
    let ranges = Frame { x: (x0, x1), y: (y0, y1) };
    let entries = match (spec.x_log, spec.y_log) {
        (false, false) => chart(&data, spec, series, ranges, x0..x1, y0..y1, (&xt, &yt)),
        (true, false) => chart(&data, spec, series, ranges, (x0..x1).log_scale(), y0..y1, (&xt, &yt)),
        (false, true) => chart(&data, spec, series, ranges, x0..x1, (y0..y1).log_scale(), (&xt, &yt)),
        (true, true) => chart(&data, spec, series, ranges, (x0..x1).log_scale(), (y0..y1).log_scale(), (&xt, &yt)),
    }?;
    if let Some(area) = legend {
        draw_legend(&area, &spec.series_columns().join(", "), &entries)?;
    }
    Ok(())
}

#[derive(Clone, Copy)]
struct Frame {
    x: (f64, f64),
    y: (f64, f64),
}

/// A legend line: label and how its sample looks.
struct Entry {
    label: String,
    color: RGBColor,
    marker: Option<Marker>,
    dash: Option<(u32, u32)>,
    line: bool,
}

#[allow(clippy::too_many_arguments)]
fn chart<DB, X, Y>(
    area: &DrawingArea<DB, Shift>,
    spec: &PlotSpec,
    series: &[Series],
    frame: Frame,
    xr: X,
    yr: Y,
    ticks: (&Ticks, &Ticks),
) -> std::result::Result<Vec<Entry>, String>
where
    DB: DrawingBackend,
    X: AsRangedCoord<Value = f64>,
    Y: AsRangedCoord<Value = f64>,
{
    let e = |e: &dyn std::fmt::Display| e.to_string();
    let xs = Axis { inner: Into::<X::CoordDescType>::into(xr), ticks: ticks.0.clone() };
    let ys = Axis { inner: Into::<Y::CoordDescType>::into(yr), ticks: ticks.1.clone() };
    let xl = tick_labels(&ticks.0.major, spec.x_log);
    let yl = tick_labels(&ticks.1.major, spec.y_log);
    let label_of = |v: f64, major: &[f64], labels: &[String]| {
        major
            .iter()
            .position(|m| (m - v).abs() <= 1e-12 * m.abs().max(1e-300))
            .map(|i| labels[i].clone())
            .unwrap_or_default()
    };
    let mut c = ChartBuilder::on(area)
        .margin(16)
        .x_label_area_size(52)
        .y_label_area_size(84)
        .build_cartesian_2d(xs, ys)
        .map_err(|x| e(&x))?;
    c.configure_mesh()
        .x_label_formatter(&|v| label_of(*v, &ticks.0.major, &xl))
        .y_label_formatter(&|v| label_of(*v, &ticks.1.major, &yl))
        .label_style(("sans-serif", 15))
        .axis_desc_style(("sans-serif", 17))
        .light_line_style(RGBColor(235, 235, 235))
        .bold_line_style(RGBColor(200, 200, 200))
        .draw()
        .map_err(|x| e(&x))?;
    // Axis names in the figure markup, under the x axis and left of the y labels (rotated).
    let (w, h) = area.dim_in_pixel();
    let (px, py) = c.plotting_area().get_pixel_range();
    let base = area.get_base_pixel();
    let mid_x = (px.start + px.end) / 2 - base.0;
    let x_name = spec.x_label.clone().unwrap_or_else(|| verbatim(&spec.x));
    draw_markup(area, &x_name, (mid_x, h as i32 - 22), 17.0, Align::Centre).map_err(|x| e(&x))?;
    let mid_y = (py.start + py.end) / 2 - base.1;
    let y_name = spec.y_label.clone().unwrap_or_else(|| verbatim(&spec.y));
    draw_markup(area, &y_name, (30, mid_y), 17.0, Align::CentreUp).map_err(|x| e(&x))?;
    let _ = w;
    let mut entries = Vec::new();
    let to_area = |(x, y): (i32, i32)| (x - base.0, y - base.1);
    let inside = |p: &(f64, f64)| p.0 >= frame.x.0 && p.0 <= frame.x.1 && p.1 >= frame.y.0 && p.1 <= frame.y.1;
    // Reference constants and columns first, so the data is drawn over them.
    let grey = RGBColor(90, 90, 90);
    let mut column_ref = 0;
    for r in &spec.reference {
        let style = grey.stroke_width(1);
        if let Some(y) = r.y.filter(|y| *y >= frame.y.0 && *y <= frame.y.1) {
            c.draw_series(DashedLineSeries::new([(frame.x.0, y), (frame.x.1, y)], 6, 4, style)).map_err(|x| e(&x))?;
        }
        if let Some(x) = r.x.filter(|x| *x >= frame.x.0 && *x <= frame.x.1) {
            c.draw_series(DashedLineSeries::new([(x, frame.y.0), (x, frame.y.1)], 6, 4, style)).map_err(|x| e(&x))?;
        }
        if r.column.is_some() {
            for s in series {
                let mut pts = s.references[column_ref].clone();
                pts.sort_by(|a, b| a.0.total_cmp(&b.0));
                c.draw_series(LineSeries::new(pts, BLACK.stroke_width(1))).map_err(|x| e(&x))?;
            }
            column_ref += 1;
        }
        if r.slope.is_none() {
            let dash = if r.column.is_some() { None } else { Some((6, 4)) };
            let color = if r.column.is_some() { RGBColor(0, 0, 0) } else { grey };
            entries.push(Entry { label: reference_label(r), color, marker: None, dash, line: true });
        }
    }
    let (cmin, cmax) = color_range(series);
    for (i, s) in series.iter().enumerate() {
        let (color, marker, dash) = style_of(i);
        let mut label = s.label.clone();
        if spec.fit_slope {
            if let Some(k) = log_log_slope(&s.points) {
                label = format!("{label}: slope {}", format_float((k * 1000.0).round() / 1000.0));
            }
        }
        let line = spec.style == PlotStyle::Line;
        if line {
            let mut pts = s.points.clone();
            pts.sort_by(|a, b| a.0.total_cmp(&b.0));
            // Earlier series are drawn wider, so a later series on top of them leaves them visible.
            let style = color.stroke_width(if series.len() == 1 { 2 } else { 4u32.saturating_sub(i as u32).max(1) });
            match dash {
                None => c.draw_series(LineSeries::new(pts, style)).map(|_| ()),
                Some((d, g)) => c.draw_series(DashedLineSeries::new(pts, d, g, style)).map(|_| ()),
            }
            .map_err(|x| e(&x))?;
        }
        for (p, v) in s.points.iter().zip(&s.colors).filter(|(p, _)| inside(p)) {
            let fill = if spec.color.is_some() { ramp((v - cmin) / (cmax - cmin).max(1e-300)) } else { color };
            draw_marker(area, to_area(c.backend_coord(p)), marker, fill).map_err(|x| e(&x))?;
        }
        entries.push(Entry { label, color, marker: Some(marker), dash: if line { dash } else { None }, line });
    }
    for r in spec.reference.iter().filter(|r| r.slope.is_some()) {
        slope_triangle(area, |p| to_area(c.backend_coord(&p)), frame, r).map_err(|x| e(&x))?;
    }
    Ok(entries)
}

/// A plotters axis whose key points are our [`Ticks`] (labelled major, grid-only minor).
struct Axis<R> {
    inner: R,
    ticks: Ticks,
}

impl<R: Ranged<ValueType = f64>> Ranged for Axis<R> {
    type ValueType = f64;
    type FormatOption = DefaultFormatting;
    fn range(&self) -> std::ops::Range<f64> {
        self.inner.range()
    }
    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.inner.map(value, limit)
    }
    fn key_points<H: KeyPointHint>(&self, hint: H) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            self.ticks.major.iter().chain(&self.ticks.minor).copied().collect()
        } else {
            self.ticks.major.clone()
        }
    }
    fn axis_pixel_range(&self, limit: (i32, i32)) -> std::ops::Range<i32> {
        self.inner.axis_pixel_range(limit)
    }
}

fn reference_label(r: &ReferenceSpec) -> String {
    if let Some(l) = &r.label {
        return l.clone();
    }
    match (r.y, r.x, &r.column, r.slope) {
        (Some(y), ..) => format!("y = {}", format_float(y)),
        (_, Some(x), ..) => format!("x = {}", format_float(x)),
        (_, _, Some(c), _) => c.clone(),
        (.., Some(k)) => format!("slope {}", format_float(k)),
        _ => String::new(),
    }
}

/// A slope triangle in the lower right of a log–log frame: legs one fifth of the x decades wide
/// and `slope` times as high (in decades), labelled with the slope.
fn slope_triangle<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    to_px: impl Fn((f64, f64)) -> (i32, i32),
    frame: Frame,
    r: &ReferenceSpec,
) -> std::result::Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let Some(k) = r.slope else { return Ok(()) };
    let (lx, ly) = ((frame.x.1 / frame.x.0).log10(), (frame.y.1 / frame.y.0).log10());
    let mut dx = lx / 5.0;
    if k.abs() * dx > 0.4 * ly {
        dx = 0.4 * ly / k.abs();
    }
    let xa = frame.x.1 / 10f64.powf(0.08 * lx + dx);
    let ya =
        if k >= 0.0 { frame.y.0 * 10f64.powf(0.08 * ly) } else { frame.y.0 * 10f64.powf(0.08 * ly + k.abs() * dx) };
    let xb = xa * 10f64.powf(dx);
    let yb = ya * 10f64.powf(k * dx);
    let (a, b, corner) = (to_px((xa, ya)), to_px((xb, yb)), to_px((xb, ya)));
    let style = BLACK.stroke_width(1);
    area.draw(&PathElement::new(vec![a, corner, b, a], style))?;
    let text = r.label.clone().unwrap_or_else(|| format!("slope {}", format_float(k)));
    area.draw(&Text::new(text, (corner.0 + 6, (corner.1 + b.1) / 2 - 8), ("sans-serif", 15).into_font()))
}

fn draw_marker<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (x, y): (i32, i32),
    marker: Marker,
    color: RGBColor,
) -> std::result::Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let (filled, open) = (color.filled(), color.stroke_width(2));
    match marker {
        Marker::Disc => area.draw(&Circle::new((x, y), 4, filled)),
        Marker::OpenCircle => area.draw(&Circle::new((x, y), 6, open)),
        Marker::OpenSquare => area.draw(&Rectangle::new([(x - 5, y - 5), (x + 5, y + 5)], open)),
        Marker::Triangle => area.draw(&Polygon::new(vec![(x, y - 6), (x - 5, y + 4), (x + 5, y + 4)], filled)),
        Marker::Diamond => area.draw(&Polygon::new(vec![(x, y - 6), (x + 5, y), (x, y + 6), (x - 5, y)], filled)),
        Marker::Cross => {
            area.draw(&PathElement::new(vec![(x - 5, y - 5), (x + 5, y + 5)], open))?;
            area.draw(&PathElement::new(vec![(x - 5, y + 5), (x + 5, y - 5)], open))
        }
        Marker::Plus => {
            area.draw(&PathElement::new(vec![(x - 6, y), (x + 6, y)], open))?;
            area.draw(&PathElement::new(vec![(x, y - 6), (x, y + 6)], open))
        }
    }
}

/// The legend panel: the series columns as its title, then one sample line per entry (at most
/// as many as fit; the rest are counted).
fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    entries: &[Entry],
) -> std::result::Result<(), String> {
    let e = |x: DrawingAreaErrorKind<DB::ErrorType>| x.to_string();
    let (x0, mut y) = (12, 40);
    if !title.is_empty() {
        draw_markup(area, &verbatim(title), (x0, y + 14), 16.0, Align::Left).map_err(e)?;
        y += 26;
    }
    let room = (SIZE.1 as i32 - 40 - y) / 22;
    for (n, en) in entries.iter().enumerate() {
        if n as i32 >= room - 1 && entries.len() as i32 > room {
            let more = format!("… and {} more", entries.len() - n);
            area.draw(&Text::new(more, (x0, y), ("sans-serif", 14).into_font())).map_err(e)?;
            break;
        }
        let mid = y + 8;
        if en.line {
            let style = en.color.stroke_width(2);
            match en.dash {
                None => area.draw(&PathElement::new(vec![(x0, mid), (x0 + 36, mid)], style)).map_err(e)?,
                Some((d, g)) => {
                    let mut x = x0;
                    while x < x0 + 36 {
                        let end = (x + d as i32).min(x0 + 36);
                        area.draw(&PathElement::new(vec![(x, mid), (end, mid)], style)).map_err(e)?;
                        x = end + g as i32;
                    }
                }
            }
        }
        if let Some(m) = en.marker {
            draw_marker(area, (x0 + 18, mid), m, en.color).map_err(e)?;
        }
        draw_markup(area, &verbatim(&en.label), (x0 + 46, y + 13), 14.0, Align::Left).map_err(e)?;
        y += 22;
    }
    Ok(())
}

/// `text` as markup that draws it as written: column names and values (`source_on`) are not
/// markup, only the experiment file's `title`, `x_label` and `y_label` are.
fn verbatim(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        if matches!(c, '\\' | '_' | '^' | '{' | '}') {
            out.push('\\');
        }
        out.push(c);
    }
    out
}

/// Height of the title band above the plot.
const TITLE_HEIGHT: u32 = 44;

/// Where a markup string is anchored.
#[derive(Clone, Copy, PartialEq)]
enum Align {
    /// Its baseline starts at the point.
    Left,
    /// Its baseline is centred on the point.
    Centre,
    /// Rotated to read upwards, its baseline centred on the point.
    CentreUp,
}

/// Draws the figure markup `text` (`λ_{h}`, `h^2`, `\lambda`; see `polycmc_render::text`) at
/// `size` pixels on the baseline through `at`: each run of one size and baseline is a text
/// element of its own, scripts at 70 % of the size with their baselines shifted, in PNG and SVG
/// alike.
fn draw_markup<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    at: (i32, i32),
    size: f64,
    align: Align,
) -> std::result::Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let runs = polycmc_render::markup_runs(text);
    let font = |r: &polycmc_render::TextRun| {
        let f = ("sans-serif", size * r.scale as f64).into_font();
        if align == Align::CentreUp {
            f.transform(FontTransform::Rotate270)
        } else {
            f
        }
    };
    let width = |r: &polycmc_render::TextRun| {
        area.estimate_text_size(&r.text, &TextStyle::from(("sans-serif", size * r.scale as f64).into_font()))
            .map(|(w, _)| w as f64)
    };
    let mut total = 0.0;
    for r in &runs {
        total += width(r)?;
    }
    let mut pen = if align == Align::Left { 0.0 } else { -0.5 * total };
    // Anchored at the left end of the baseline (plotters places the bottom of the text's box at
    // the anchor: the descent, 0.24 of the size for DejaVu Sans, below the baseline).
    for r in &runs {
        let down = r.shift as f64 * size + 0.24 * size * r.scale as f64;
        let style = TextStyle::from(font(r)).pos(Pos::new(HPos::Left, VPos::Bottom));
        let (x, y) = match align {
            Align::CentreUp => (at.0 as f64 + down, at.1 as f64 - pen),
            _ => (at.0 as f64 + pen, at.1 as f64 + down),
        };
        area.draw(&Text::new(r.text.clone(), (x.round() as i32, y.round() as i32), style))?;
        pen += width(r)?;
    }
    Ok(())
}

fn color_range(series: &[Series]) -> (f64, f64) {
    let all = series.iter().flat_map(|s| s.colors.iter().copied());
    all.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)))
}

/// Blue → green → yellow ramp for t ∈ [0, 1].
fn ramp(t: f64) -> RGBColor {
    let t = t.clamp(0.0, 1.0);
    let (r, g, b) = if t < 0.5 {
        let s = 2.0 * t;
        (0.27 * (1.0 - s) + 0.13 * s, 0.0 * (1.0 - s) + 0.57 * s, 0.33 * (1.0 - s) + 0.55 * s)
    } else {
        let s = 2.0 * t - 1.0;
        (0.13 * (1.0 - s) + 0.99 * s, 0.57 * (1.0 - s) + 0.91 * s, 0.55 * (1.0 - s) + 0.14 * s)
    };
    RGBColor((r * 255.0) as u8, (g * 255.0) as u8, (b * 255.0) as u8)
}

#[cfg(test)]
#[path = "plot_tests.rs"]
mod tests;

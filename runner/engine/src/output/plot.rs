//! Plots declared in experiment files, drawn with plotters into PNG and SVG. Text is rendered with
//! an embedded DejaVu Sans (no system fonts), so output is identical on every machine.

use std::path::Path;
use std::sync::Once;

use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::prelude::*;

use crate::canonical::cell_text;
use crate::config::model::{PlotSpec, PlotStyle};
use crate::error::{Error, Result};
use crate::output::format_float;
use crate::output::table::{parse_number, Table};
use crate::output::write_atomic;

const SIZE: (u32, u32) = (960, 640);

pub(crate) fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, dejavu::sans::regular());
    });
}

/// One series: label, points, optional colour values.
struct Series {
    label: String,
    points: Vec<(f64, f64)>,
    colors: Vec<f64>,
}

/// Draws `spec` from `table` into `<dir>/<name>.png` and `.svg`.
pub fn draw(dir: &Path, title: &str, spec: &PlotSpec, table: &Table) -> Result<()> {
    register_font();
    let series = collect_series(spec, table).map_err(|m| Error::Other(format!("plot `{}`: {m}", spec.name)))?;
    let png_path = dir.join(format!("{}.png", spec.name));
    let mut rgb = vec![0u8; 3 * (SIZE.0 * SIZE.1) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, SIZE).into_drawing_area();
        render(&root, title, spec, &series).map_err(|m| Error::io(&png_path, m))?;
        root.present().map_err(|e| Error::io(&png_path, e))?;
    }
    let rgba: Vec<u8> = rgb.chunks_exact(3).flat_map(|c| [c[0], c[1], c[2], 255]).collect();
    let png = crate::output::artefacts::encode_png(SIZE.0, SIZE.1, &rgba).map_err(|m| Error::io(&png_path, m))?;
    write_atomic(&png_path, &png)?;
    let svg_path = dir.join(format!("{}.svg", spec.name));
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        render(&root, title, spec, &series).map_err(|m| Error::io(&svg_path, m))?;
        root.present().map_err(|e| Error::io(&svg_path, e))?;
    }
    write_atomic(&svg_path, svg.as_bytes())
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
    let sc = spec.series.as_deref().map(col).transpose()?;
    let cc = spec.color.as_deref().map(col).transpose()?;
    let filters: Vec<(usize, String)> =
        spec.filter.iter().map(|(k, v)| Ok((col(k)?, cell_text(v)))).collect::<std::result::Result<_, String>>()?;
    let mut series: Vec<Series> = Vec::new();
    for r in 0..table.rows.len() {
        if filters.iter().any(|(c, v)| &table.rows[r][*c] != v) {
            continue;
        }
        let (Some(x), Some(y)) = (table.number(r, xc), table.number(r, yc)) else { continue };
        if !x.is_finite() || !y.is_finite() || (spec.x_log && x <= 0.0) || (spec.y_log && y <= 0.0) {
            continue;
        }
        let label = sc.map(|c| table.rows[r][c].clone()).unwrap_or_else(|| spec.y.clone());
        let i = match series.iter().position(|s| s.label == label) {
            Some(i) => i,
            None => {
                series.push(Series { label, points: Vec::new(), colors: Vec::new() });
                series.len() - 1
            }
        };
        series[i].points.push((x, y));
        series[i].colors.push(cc.and_then(|c| parse_number(&table.rows[r][c])).unwrap_or(0.0));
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

fn bounds(values: impl Iterator<Item = f64>, log: bool) -> (f64, f64) {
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

fn render<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    title: &str,
    spec: &PlotSpec,
    series: &[Series],
) -> std::result::Result<(), String> {
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let (x0, x1) = bounds(series.iter().flat_map(|s| s.points.iter().map(|p| p.0)), spec.x_log);
    let (y0, y1) = bounds(series.iter().flat_map(|s| s.points.iter().map(|p| p.1)), spec.y_log);
    match (spec.x_log, spec.y_log) {
        (false, false) => chart(root, title, spec, series, x0..x1, y0..y1, (x1 - x0, y1 - y0)),
        (true, false) => chart(root, title, spec, series, (x0..x1).log_scale(), y0..y1, (0.0, y1 - y0)),
        (false, true) => chart(root, title, spec, series, x0..x1, (y0..y1).log_scale(), (x1 - x0, 0.0)),
        (true, true) => chart(root, title, spec, series, (x0..x1).log_scale(), (y0..y1).log_scale(), (0.0, 0.0)),
    }
}

/// `spans`: the extent of each linear axis (0 for log axes), to print ticks that are zero up to
/// rounding (like −5.55e−17) as 0.
#[allow(clippy::too_many_arguments)]
fn chart<DB, X, Y>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    title: &str,
    spec: &PlotSpec,
    series: &[Series],
    xr: X,
    yr: Y,
    spans: (f64, f64),
) -> std::result::Result<(), String>
where
    DB: DrawingBackend,
    X: AsRangedCoord<Value = f64>,
    Y: AsRangedCoord<Value = f64>,
    X::CoordDescType: ValueFormatter<f64>,
    Y::CoordDescType: ValueFormatter<f64>,
{
    let e = |e: &dyn std::fmt::Display| e.to_string();
    let mut c = ChartBuilder::on(root)
        .caption(spec.title.as_deref().unwrap_or(title), ("sans-serif", 24))
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(72)
        .build_cartesian_2d(xr, yr)
        .map_err(|x| e(&x))?;
    c.configure_mesh()
        .x_labels(10)
        .y_labels(10)
        .x_label_formatter(&|v| tick(*v, spans.0))
        .y_label_formatter(&|v| tick(*v, spans.1))
        .x_desc(spec.x_label.as_deref().unwrap_or(&spec.x))
        .y_desc(spec.y_label.as_deref().unwrap_or(&spec.y))
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 16))
        .draw()
        .map_err(|x| e(&x))?;
    let (cmin, cmax) = color_range(series);
    for (i, s) in series.iter().enumerate() {
        let color = Palette99::pick(i).to_rgba();
        let mut pts = s.points.clone();
        let mut label = s.label.clone();
        if spec.fit_slope {
            if let Some(k) = log_log_slope(&pts) {
                label = format!("{label}: slope {}", format_float((k * 1000.0).round() / 1000.0));
            }
        }
        if spec.style == PlotStyle::Line {
            pts.sort_by(|a, b| a.0.total_cmp(&b.0));
            c.draw_series(LineSeries::new(pts.clone(), color.stroke_width(2))).map_err(|x| e(&x))?;
        }
        let colored = spec.color.is_some();
        let anno = c
            .draw_series(s.points.iter().zip(&s.colors).map(|(&p, &v)| {
                let fill = if colored { ramp((v - cmin) / (cmax - cmin).max(1e-300)) } else { color };
                Circle::new(p, 3, fill.filled())
            }))
            .map_err(|x| e(&x))?;
        if spec.series.is_some() || spec.fit_slope {
            anno.label(label).legend(move |(x, y)| Rectangle::new([(x, y - 4), (x + 14, y + 4)], color.filled()));
        }
    }
    if spec.series.is_some() || spec.fit_slope {
        c.configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 14))
            .draw()
            .map_err(|x| e(&x))?;
    }
    Ok(())
}

/// Compact tick text: plain decimals in [1e-3, 1e5), otherwise mantissa·exponent, trailing zeros
/// dropped.
fn tick(v: f64, span: f64) -> String {
    let a = v.abs();
    let s = if v == 0.0 || a < 1e-9 * span {
        "0".to_string()
    } else if (1e-3..1e5).contains(&a) {
        format!("{v:.4}")
    } else {
        format!("{v:.2e}")
    };
    if let Some((m, e)) = s.split_once('e') {
        format!("{}e{e}", m.trim_end_matches('0').trim_end_matches('.'))
    } else if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

fn color_range(series: &[Series]) -> (f64, f64) {
    let all = series.iter().flat_map(|s| s.colors.iter().copied());
    all.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)))
}

/// Blue → green → yellow ramp for t ∈ [0, 1].
fn ramp(t: f64) -> RGBAColor {
    let t = t.clamp(0.0, 1.0);
    let (r, g, b) = if t < 0.5 {
        let s = 2.0 * t;
        (0.27 * (1.0 - s) + 0.13 * s, 0.0 * (1.0 - s) + 0.57 * s, 0.33 * (1.0 - s) + 0.55 * s)
    } else {
        let s = 2.0 * t - 1.0;
        (0.13 * (1.0 - s) + 0.99 * s, 0.57 * (1.0 - s) + 0.91 * s, 0.55 * (1.0 - s) + 0.14 * s)
    };
    RGBAColor((r * 255.0) as u8, (g * 255.0) as u8, (b * 255.0) as u8, 1.0)
}

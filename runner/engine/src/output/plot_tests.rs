//! Golden-image tests of plots: structure and pixel statistics (not byte equality), and the SVG's
//! text for tick labels.

use super::*;

fn spec(toml_text: &str) -> PlotSpec {
    toml::from_str(&format!("name = \"p\"\ntable = \"t\"\n{toml_text}")).unwrap()
}

fn table(columns: &[&str], rows: &[Vec<String>]) -> Table {
    Table { name: "t".into(), columns: columns.iter().map(|c| c.to_string()).collect(), rows: rows.to_vec() }
}

/// Renders and, when `POLYCMC_PLOT_TEST_OUT` names a directory, keeps the PNG there to look at.
fn render_kept(name: &str, s: &PlotSpec, t: &Table) -> (Vec<u8>, String) {
    let (png, svg) = render_both(s, t).unwrap();
    if let Some(dir) = std::env::var_os("POLYCMC_PLOT_TEST_OUT") {
        std::fs::write(Path::new(&dir).join(format!("{name}.png")), &png).unwrap();
    }
    (png, svg)
}

fn decode_png(png: &[u8]) -> image::RgbaImage {
    image::load_from_memory(png).unwrap().to_rgba8()
}

/// Pixels of exactly colour `c` in columns `x0..x1`.
fn count(img: &image::RgbaImage, c: RGBColor, x0: u32, x1: u32) -> usize {
    img.enumerate_pixels().filter(|(x, _, p)| (x0..x1).contains(x) && p.0[..3] == [c.0, c.1, c.2]).count()
}

/// The text of every `<text>` element of an SVG.
fn svg_texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| Some(t.split_once('>')?.1.split_once("</text>")?.0.trim().to_string()))
        .collect()
}

#[test]
fn coincident_series_stay_visible_and_the_legend_sits_beside_the_data() {
    // Two series with identical points (a double eigenvalue).
    let rows: Vec<Vec<String>> =
        (1..=6).flat_map(|i| ["a", "b"].map(|s| vec![s.to_string(), i.to_string(), (i * i).to_string()])).collect();
    let t = table(&["mode", "h", "err"], &rows);
    let (png, svg) = render_kept("coincident", &spec("x = \"h\"\ny = \"err\"\nseries = \"mode\""), &t);
    let img = decode_png(&png);
    let data_right = SIZE.0 - LEGEND_WIDTH;
    let (c0, c1) = (style_of(0).0, style_of(1).0);
    // Series 0 (solid line, discs) is drawn first and series 1 (dashed, open squares) over it:
    // both colours must keep a substantial number of pixels in the data area (a hidden series
    // would leave series 0 only a few pixels at dash gaps). 300 px ≈ a 2-px line over a sixth of
    // the plot width, far above the ~0 of a fully covered series.
    let (n0, n1) = (count(&img, c0, 0, data_right), count(&img, c1, 0, data_right));
    assert!(n0 > 300 && n1 > 300, "visible pixels: series 0 {n0}, series 1 {n1}");
    // Legend: outside the data area, titled with the series column, both entries.
    assert!(count(&img, c0, data_right, SIZE.0) > 0 && count(&img, c1, data_right, SIZE.0) > 0);
    let texts = svg_texts(&svg);
    assert!(texts.iter().any(|t| t == "mode"), "legend title: {texts:?}");
    assert!(texts.iter().any(|t| t == "a") && texts.iter().any(|t| t == "b"));
    assert!(texts.iter().any(|t| t == "err vs h"), "default title from the plot, not the experiment");
    assert_ne!(style_of(0).1, style_of(1).1, "markers differ");
    assert_ne!(style_of(0).2, style_of(1).2, "dash patterns differ");
}

#[test]
fn log_axes_label_every_decade_and_labels_are_distinct() {
    // y spans 1e-7 … 1e-1 (every decade labelled, the lowest included).
    let rows: Vec<Vec<String>> =
        (0..7).map(|k| vec![format!("{}", 2f64.powi(k)), format!("{:e}", 10f64.powi(-k - 1))]).collect();
    let t = table(&["n", "err"], &rows);
    let (_, svg) = render_kept("decades", &spec("x = \"n\"\ny = \"err\"\nx_log = true\ny_log = true"), &t);
    let texts = svg_texts(&svg);
    for label in ["0.1", "0.01", "10⁻³", "10⁻⁴", "10⁻⁵", "10⁻⁶", "10⁻⁷", "1", "10"] {
        assert!(texts.iter().any(|t| t == label), "missing tick label {label}: {texts:?}");
    }
    // A linear axis over 0.1 … 100 and a narrow one (1 ± 1e-6): no label printed twice.
    for (lo, hi) in [(0.1, 100.0), (1.0 - 1e-6, 1.0 + 1e-6), (0.1, 0.35)] {
        for log in [false, true] {
            let ticks = if log { log_ticks(lo, hi) } else { linear_ticks(lo, hi) };
            let labels = tick_labels(&ticks.major, log);
            let mut uniq = labels.clone();
            uniq.dedup();
            assert_eq!(uniq.len(), labels.len(), "{lo}..{hi} log={log}: {labels:?}");
            assert!(labels.len() >= 2, "{lo}..{hi} log={log}: {labels:?}");
        }
    }
    assert_eq!(log_ticks(0.1, 100.0).major, vec![0.1, 1.0, 10.0, 100.0]);
}

#[test]
fn series_by_several_columns_and_reference_lines() {
    // Two surfaces × two source types: four series, legend titled "surface, source_on".
    let mut rows = Vec::new();
    for (s, o) in [("torus", "vertex"), ("torus", "face"), ("cube", "vertex"), ("cube", "face")] {
        for i in 1..=4 {
            let h = 1.0 / f64::from(i);
            rows.push(vec![s.into(), o.into(), format_float(h), format_float(h * h), format_float(h * h * 1.1)]);
        }
    }
    let t = table(&["surface", "source_on", "h", "err", "smooth"], &rows);
    let s = spec(
        "x = \"h\"\ny = \"err\"\nx_log = true\ny_log = true\nseries = [\"surface\", \"source_on\"]\n\
         title = \"Errors\"\nreference = [{ y = 0.5 }, { column = \"smooth\" }, { slope = 2.0 }]",
    );
    let (png, svg) = render_kept("references", &s, &t);
    let texts = svg_texts(&svg);
    assert!(texts.iter().any(|t| t == "surface, source_on"), "{texts:?}");
    for l in ["torus, vertex", "torus, face", "cube, vertex", "cube, face", "y = 0.5", "smooth", "slope 2.0", "Errors"]
    {
        assert!(texts.iter().any(|t| t == l), "missing `{l}`: {texts:?}");
    }
    // The reference column is drawn in black inside the data area.
    let img = decode_png(&png);
    assert!(count(&img, RGBColor(0, 0, 0), 100, SIZE.0 - LEGEND_WIDTH - 20) > 200);
}

#[test]
fn default_title_names_the_filter() {
    let s = spec("x = \"h\"\ny = \"rel_error\"\nwhere = { pattern = \"ll_ur\" }");
    assert_eq!(default_title(&s), "rel_error vs h (pattern = ll_ur)");
}

#[test]
fn titles_and_axis_names_set_subscripts_and_superscripts() {
    let rows: Vec<Vec<String>> = (1..=4).map(|i| vec![i.to_string(), (i * i).to_string()]).collect();
    let t = table(&["h", "err"], &rows);
    let s = spec("x = \"h\"\ny = \"err\"\ntitle = \"\\\\lambda_{h}\"\nx_label = \"h^2\"\ny_label = \"λ_{h}\"");
    let (png, svg) = render_kept("markup", &s, &t);
    // PNG: the title band holds λ then a subscript h at 70 % size with its baseline 0.18 of the
    // size (24 px: 4.3 px) lower. The lowest ink row of the right third of the title's ink (the
    // h) lies below that of the left third (the λ, sitting on the baseline): by ≥ 3 px.
    let img = decode_png(&png);
    let ink: Vec<(u32, u32)> =
        img.enumerate_pixels().filter(|(_, y, p)| *y < TITLE_HEIGHT && p.0[0] < 128).map(|(x, y, _)| (x, y)).collect();
    let (x0, x1) = (ink.iter().map(|p| p.0).min().unwrap(), ink.iter().map(|p| p.0).max().unwrap());
    let third = (x1 - x0) / 3;
    let bottom = |r: std::ops::Range<u32>| ink.iter().filter(|p| r.contains(&p.0)).map(|p| p.1).max().unwrap();
    let (base, sub) = (bottom(x0..x0 + third), bottom(x1 - third..x1 + 1));
    assert!(sub >= base + 3, "subscript bottom row {sub}, base glyph bottom row {base}");
    // The subscript is smaller: its ink is at most 0.8 of the λ's height.
    let top = |r: std::ops::Range<u32>| ink.iter().filter(|p| r.contains(&p.0)).map(|p| p.1).min().unwrap();
    let (hl, hh) = (base - top(x0..x0 + third), sub - top(x1 - third..x1 + 1));
    assert!((hh as f64) < 0.85 * hl as f64, "heights λ {hl}, h {hh}");
    // SVG: each run a text element of its own (plotters writes sizes in its own unit, so
    // compared as ratios): the title's h at 0.7 of the λ's size with a lower baseline (larger y),
    // the x name's 2 at 0.7 of its h's size and higher.
    let elements: Vec<(String, f64, f64)> = svg
        .split("<text")
        .skip(1)
        .filter_map(|e| {
            let (attrs, rest) = e.split_once('>')?;
            let attr = |name: &str| -> Option<f64> {
                attrs.split_once(&format!(" {name}=\""))?.1.split_once('"')?.0.parse().ok()
            };
            Some((rest.split_once("</text>")?.0.trim().to_string(), attr("y")?, attr("font-size")?))
        })
        .collect();
    let find = |text: &'static str| elements.iter().filter(move |e| e.0 == text);
    let lambda = find("λ").max_by(|a, b| a.2.total_cmp(&b.2)).expect("the title's λ");
    let sub = find("h").find(|e| (e.2 / lambda.2 - 0.7).abs() < 1e-3).expect("h at 0.7 of the λ's size");
    assert!(sub.1 > lambda.1, "subscript y {} below the λ's {}", sub.1, lambda.1);
    let sup = find("2").find(|two| find("h").any(|h| (two.2 / h.2 - 0.7).abs() < 1e-3 && two.1 < h.1));
    assert!(sup.is_some(), "a raised 2 at 0.7 of its h: {elements:?}");
}

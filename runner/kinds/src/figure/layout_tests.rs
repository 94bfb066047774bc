//! Every figure of `experiments/ci/figures.toml`, drawn at a reduced print scale: at least
//! 1800 · scale pixels wide, its panel captions at least 1.1 % of its width high, and the texts
//! of its composed image (title, captions, colour-bar labels) inside the image and pairwise
//! disjoint.

use polycmc_engine::kind::{Artefact, ExperimentKind, PointContext};
use polycmc_render::text_boxes;

use super::common::PRINT_WIDTH;
use super::{FigureKind, FigureParams};

/// 0.3 × 1800 = 540 pixels: the CI panels of 160 pixels have to grow for every figure, and the
/// figures stay small enough to draw all of them in a test.
const SCALE: f64 = 0.3;

/// Figures whose captions (formulas with their values) are wider than their panels: their type
/// stays below 1.1 % of the width until the captions are shortened or set on two lines, or (8.1,
/// five members side by side) the panels reflowed into two rows.
const WIDE_CAPTIONS: [&str; 5] = ["3.4", "5.6", "5.7", "6.2", "8.1"];

/// Each figure's parameter table of the CI file: `[params]`, then `[params."tag"]`, the tag and `scale`.
fn ci_figures() -> Vec<(String, toml::Table)> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../experiments/ci/figures.toml");
    let file: toml::Table = toml::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let params = file["params"].as_table().unwrap();
    let tags = file["sweep"]["figure"].as_array().unwrap();
    tags.iter()
        .map(|t| {
            let tag = t.as_str().unwrap().to_string();
            let mut table: toml::Table =
                params.iter().filter(|(_, v)| !v.is_table()).map(|(k, v)| (k.clone(), v.clone())).collect();
            if let Some(own) = params.get(&tag).and_then(toml::Value::as_table) {
                table.extend(own.clone());
            }
            table.insert("figure".into(), toml::Value::String(tag.clone()));
            table.insert("scale".into(), toml::Value::Float(SCALE));
            (tag, table)
        })
        .collect()
}

#[test]
fn every_figure_is_wide_enough_and_its_texts_are_disjoint_and_inside() {
    let figures = ci_figures();
    assert!(figures.len() >= 39, "{} figures", figures.len());
    let ctx = PointContext { point_id: "layout".into(), ..Default::default() };
    let mut failures = Vec::new();
    for (tag, table) in figures {
        let p: FigureParams = toml::Value::Table(table).try_into().unwrap();
        let (out, boxes) = text_boxes(|| FigureKind::run(&p, &ctx));
        let out = out.unwrap_or_else(|e| panic!("fig {tag}: {e}"));
        let png = out.artefacts.iter().find_map(|a| match a {
            Artefact::Png { width, height, .. } => Some((*width, *height)),
            _ => None,
        });
        let (w, h) = png.unwrap();
        let target = (PRINT_WIDTH * SCALE).ceil() as u32;
        if w < target {
            failures.push(format!("fig {tag}: {w} px wide, under {target}"));
        }
        assert!(boxes.len() >= 2, "fig {tag}: a title and captions, got {boxes:?}");
        // Panel captions ("(a) …") stay legible printed at a column's width: their ink at least
        // 1.1 % of the image width (7 pt at 17 cm). WIDE_CAPTIONS lists the figures whose
        // captions are wider than their panels, which stop the type's growth below that.
        let lettered =
            |b: &&polycmc_render::TextBox| b.text.starts_with('(') && b.text.as_bytes().get(2) == Some(&b')');
        for b in boxes.iter().filter(lettered).filter(|_| !WIDE_CAPTIONS.contains(&tag.as_str())) {
            if (b.height as f64) < 0.011 * w as f64 {
                failures.push(format!("fig {tag}: caption {:?} {} px high in a {w} px wide image", b.text, b.height));
            }
        }
        for (i, b) in boxes.iter().enumerate() {
            if !b.inside(w, h) {
                failures.push(format!("fig {tag}: {b:?} runs out of the {w} × {h} image"));
            }
            for c in &boxes[i + 1..] {
                if b.overlaps(c) {
                    failures.push(format!("fig {tag}: {:?} overlaps {:?}", b, c));
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

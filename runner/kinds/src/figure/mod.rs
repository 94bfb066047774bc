//! `figure`: the thesis' figures as images named after the thesis (`fig-6.5.png` …), one point
//! per figure, each with the numbers it shows so the picture can be checked:
//!
//! - `panels`: per panel of the eigenvector figures of §6.5 (6.4–6.6, [`ch6`]);
//! - `data`: a long table, one row per checked quantity of any figure — the value the figure
//!   shows, an independent reference for it (exact formula, smooth limit, identity, the thesis'
//!   printed number) and their difference, so an `[[expect]]` can hold every figure to its
//!   reference with `where = { figure = "…", quantity = "…" }`.
//!
//! One file per chapter draws its figures; this module holds the parameters, the tables and the
//! dispatch.

use geom::Surface;

use polycmc_engine::kind::{in_range, ExperimentKind, KindError, PointContext, PointOutput, Rejection, Row, TableDoc};
use polycmc_engine::render::{Mesh, RenderOptions};
use polycmc_engine::{choice, params};

mod ch4_5;
mod ch6;

choice! {
    /// Which thesis figure to draw.
    pub enum Figure {
        // ── chapter 2 (ch2.rs) ──
        // ── chapters 4–5 (ch4_5.rs) ──
        /// Two complete discrete catenoids: growth depends on the dihedral symmetry.
        Fig4_1 = "4.1",
        /// The period problem: O,C-TO key frames τ = 0, 0.5, 1 as cube cells.
        Fig5_9 = "5.9",
        /// O,C-TO patches with 7, 31, 105 triangles and the 48-fold cube cell.
        Fig5_10 = "5.10",
        // ── chapter 6 (ch6.rs) ──
        /// Six first positive eigenvectors of the n = 15 square.
        Fig6_4 = "6.4",
        /// Catenoid λ₀ eigenvector beside the smooth Jacobi field.
        Fig6_5 = "6.5",
        /// Tangential and normal catenoid eigenvectors, projected.
        Fig6_6 = "6.6",
        // ── chapters 7–8 (ch7_8.rs) ──
    }
}

params! {
    /// Parameters of the `figure` kind.
    pub struct FigureParams {
        /// Thesis figure number (see `polycmc list`).
        figure: Figure,
        /// Panel width and height in pixels.
        size: u32 = 320,
        // ── chapter 2 ──
        // ── chapters 4–5 ──
        /// Meridians k of the coarser catenoid (4.1; the other has 16).
        growth_k: usize = 4,
        /// Ring spacing δ of the catenoids (4.1).
        growth_delta: f64 = 0.25,
        /// Rings above the waist (4.1).
        growth_rings: usize = 6,
        /// Length l1 of arc 1 of the O,C-TO contour (5.10).
        octo_l1: f64 = 0.3,
        /// Harmonic-map steps per O,C-TO evaluation (5.10).
        octo_steps: usize = 5,
        /// Handle ratio at τ = 0 of the root search (5.10).
        octo_t0: f64 = 0.05,
        /// Handle ratio at τ = 1 of the root search (5.10).
        octo_t1: f64 = 0.35,
        /// Triangles per fundamental patch of the key frames (5.9; the thesis: 291).
        keyframe_triangles: usize = 291,
        // ── chapter 6 ──
        /// Squares per side of the square (6.4).
        n: usize = 15,
        /// Catenoid meridians (6.5, 6.6).
        meridians: usize = 14,
        /// Catenoid rings including the two boundary rings (6.5, 6.6).
        rings: usize = 11,
        /// Catenoid boundary rings at z = ±height (6.5, 6.6).
        height: f64 = 1.91,
        // ── chapters 7–8 ──
    }
}

/// The figure kind.
pub struct FigureKind;

const BACKGROUND: [u8; 4] = [255, 255, 255, 255];
const SURFACE: [f32; 3] = [0.78, 0.8, 0.84];

impl ExperimentKind for FigureKind {
    type Params = FigureParams;
    const NAME: &'static str = "figure";
    const DOC: &'static str = "The thesis' figures as PNG images named after the thesis (fig-6.5.png …), with the \
        numbers each figure shows and an independent reference for each (tables `panels` and `data`)";

    fn tables() -> Vec<TableDoc> {
        vec![
            TableDoc::new(
                "panels",
                &[
                    ("panel", "", "panel of the figure"),
                    ("index", "", "position of the eigenvalue in the whole spectrum"),
                    ("lambda", "", "eigenvalue shown"),
                    ("thesis", "", "the value the thesis prints (empty if none)"),
                    ("smooth", "", "smooth reference eigenvalue"),
                    ("normal_fraction", "", "normal share of the eigenvector"),
                    ("overlap", "", "overlap with the smooth eigenspace"),
                    ("arrows_normal_fraction", "", "normal share of the drawn arrows"),
                    ("boundary_residual", "", "boundary-condition residual of the smooth field"),
                    ("row", "", "row of the figure"),
                ],
            ),
            TableDoc::new(
                "data",
                &[
                    ("panel", "", "panel of the figure the quantity belongs to"),
                    ("quantity", "", "what is measured (see the figure's module doc)"),
                    ("value", "", "the value the figure's data has"),
                    ("reference", "", "its independent reference"),
                    ("error", "", "|value − reference|"),
                    ("source", "", "where the reference comes from"),
                ],
            ),
        ]
    }

    fn validate(p: &FigureParams) -> Result<(), Rejection> {
        in_range("size", p.size, 64..=2048)?;
        ch4_5::validate(p)?;
        in_range("n", p.n, 4..=40)?;
        in_range("meridians", p.meridians, 3..=64)?;
        in_range("rings", p.rings, 3..=64)?;
        if !(p.height > 0.0 && p.height.is_finite()) {
            return Err(Rejection::new("height", "must be finite and > 0"));
        }
        Ok(())
    }

    fn run(p: &FigureParams, _ctx: &PointContext) -> Result<PointOutput, KindError> {
        let mut out = PointOutput::default();
        let image = match p.figure {
            // ── chapter 2 ──
            // ── chapters 4–5 ──
            Figure::Fig4_1 | Figure::Fig5_9 | Figure::Fig5_10 => ch4_5::draw(p, &mut out)?,
            Figure::Fig6_4 | Figure::Fig6_5 | Figure::Fig6_6 => ch6::draw(p, &mut out)?,
            // ── chapters 7–8 ──
        };
        out.artefact(image.into_png(&format!("fig-{}", p.figure)));
        Ok(out)
    }
}

/// One row of the `data` table: `quantity` of `panel` is `value`, against `reference` from `source`.
fn check(out: &mut PointOutput, panel: usize, quantity: &str, value: f64, reference: f64, source: &str) {
    out.push(
        "data",
        Row::new()
            .count("panel", panel)
            .text("quantity", quantity)
            .float("value", value)
            .float("reference", reference)
            .float("error", (value - reference).abs())
            .text("source", source),
    );
}

fn options(p: &FigureParams) -> RenderOptions {
    RenderOptions { width: p.size, height: p.size, background: BACKGROUND, ..RenderOptions::default() }
}

fn render_mesh(s: &Surface) -> Mesh {
    Mesh::new(s.positions.clone(), s.mesh.faces().to_vec())
}

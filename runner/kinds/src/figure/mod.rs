//! `figure`: the thesis' figures as images named after the thesis (`fig-6.5.png` …), one point
//! per figure, each with the numbers it shows so the picture can be checked:
//!
//! - `panels`: per panel of the eigenvector figures of §6.5 (6.4–6.6, `ch6`);
//! - `data`: a long table, one row per checked quantity of any figure — the value the figure
//!   shows, an independent reference for it (exact formula, smooth limit, identity, the thesis'
//!   printed number) and their difference, so an `[[expect]]` can hold every figure to its
//!   reference with `where = { figure = "…", quantity = "…" }`.
//!
//! One file per chapter draws its figures; this module holds the parameters, the tables and the
//! dispatch.

use geom::Surface;

use polycmc_engine::kind::{in_range, ExperimentKind, KindError, PointContext, PointOutput, Rejection, Row, TableDoc};
use polycmc_engine::{choice, params};
use polycmc_render::{Mesh, RenderOptions};

mod ch2;
mod ch4_5;
mod ch6;
mod ch7_8;

choice! {
    /// Which thesis figure to draw.
    pub enum Figure {
        // ── chapter 2 (ch2.rs) ──
        /// Dijkstra distance circles beside the geodesic flow of straightest geodesics.
        Fig2_1 = "2.1",
        /// Straightest geodesics through a spherical and a hyperbolic vertex.
        Fig2_4 = "2.4",
        /// Shortest geodesics cannot pass a spherical vertex and branch at a hyperbolic one.
        Fig2_5 = "2.5",
        /// Parallel translation along straightest geodesics γ₁, γ₂ and a polygon δ.
        Fig2_8 = "2.8",
        /// Geodesic Euler (step h) vs Runge–Kutta (step 4h) on the sphere's rotation field.
        Fig2_9 = "2.9",
        /// A point wave on the torus from the top circle: self-hit and swallow's tail.
        Fig2_10 = "2.10",
        /// A point wave on the cube branching at its corners: texture layers and stack heights.
        Fig2_11 = "2.11",
        /// Three layers behind a cube vertex: the split front and the corner's new sheet.
        Fig2_13 = "2.13",
        /// Texture layers at a cube vertex: the fronts and the stack height of every texel.
        Fig2_14 = "2.14",
        /// A point wave branching at a conjugate point and one stack of abstract texels (α, t).
        Fig2_16 = "2.16",
        /// A set of distance circles with the direction of movement; one step t → t + Δt.
        Fig2_15 = "2.15",
        /// Distance circles under the geodesic flow on the polyhedral pretzel and the torus.
        Fig2_17 = "2.17",
        // ── chapters 4–5 (ch4_5.rs) ──
        /// Two complete discrete catenoids: growth depends on the dihedral symmetry.
        Fig4_1 = "4.1",
        /// A discrete catenoid with its essential stencil (Lemma 105) beside a discrete helicoid.
        Fig4_4 = "4.4",
        /// The helicoid's essential stencils star(p) (Lemma 111) and star(p'), and a helicoid with x₀ = 0.
        Fig4_5 = "4.5",
        /// Lawson's ξ₂,₂ in S³ stereographically projected, and its CMC conjugate on the hexagonal grid.
        Fig5_5 = "5.5",
        /// The O,C-TO contour in S³ (stereographically projected) beside its conjugate CMC patch.
        Fig5_8 = "5.8",
        /// The period problem: O,C-TO key frames τ = 0, 0.5, 1 as cube cells.
        Fig5_9 = "5.9",
        /// O,C-TO patches with 7, 31, 105 triangles and the 48-fold cube cell.
        Fig5_10 = "5.10",
        /// The period-free CMC O,C-TO family along l1, both branches, as unit cube cells.
        Fig5_11 = "5.11",
        // ── chapter 6 (ch6.rs) ──
        /// Six first positive eigenvectors of the n = 15 square.
        Fig6_4 = "6.4",
        /// Catenoid λ₀ eigenvector beside the smooth Jacobi field.
        Fig6_5 = "6.5",
        /// Tangential and normal catenoid eigenvectors, projected.
        Fig6_6 = "6.6",
        // ── chapters 7–8 (ch7_8.rs) ──
        /// Tangential part of a rotation of space on the pretzel, decomposed.
        Fig7_1 = "7.1",
        /// A source and two vortices, decomposed.
        Fig7_2 = "7.2",
        /// Incompressible flow around a cylinder, decomposed.
        Fig7_3 = "7.3",
        /// The index-3 singularity z³, decomposed.
        Fig7_6 = "7.6",
        /// Rivara bisection at the refinement edge; children inherit refinement edges.
        Fig8_2 = "8.2",
        /// Two Rivara steps give the vertices of a 4-1 split.
        Fig8_3 = "8.3",
        /// One step of Alg. 177 with marked triangles and refinement edges.
        Fig8_4 = "8.4",
        /// Vertex numbering of the children: refinement edge opposite vertex 1.
        Fig8_5 = "8.5",
        /// View-dependent keyframes of a sphere and their interpolation.
        Fig8_9 = "8.9",
        /// A view-dependent representation: coarse behind, fine in front.
        Fig8_10 = "8.10",
        /// Interpolation in a two-parameter family of key hierarchies.
        Fig8_12 = "8.12",
    }
}

params! {
    /// Parameters of the `figure` kind.
    pub struct FigureParams {
        /// Thesis figure number (see `polycmc list`).
        figure: Figure,
        /// Panel width and height in pixels.
        size: u32 = 320,
        /// Squares per side of the flat grid (2.1) and of [−1, 1]² (7.2); rings of the annulus and
        /// the unit disk (7.3, 7.6). Even: 2.1's source is the centre vertex.
        grid: usize = 16,
        // ── chapter 2 ──
        /// Distance circles drawn (2.1).
        circles: usize = 5,
        /// Straightest geodesics per geodesic circle (2.1).
        rays: usize = 96,
        /// Subdivision of each unit cube face (2.4, 2.5, 2.8).
        subdivision: usize = 4,
        /// Geodesic Euler steps per revolution; Runge–Kutta takes a quarter of them (2.9).
        steps: usize = 16,
        /// Subdivision level of the icosphere (2.9).
        sphere_level: usize = 3,
        /// Resolution of the named cube surface of the point wave (2.11).
        wave_resolution: usize = 8,
        /// Base texel size of the branched texture map (2.11).
        wave_texel: f64 = 0.05,
        /// Radius of the last front of the point wave (2.11).
        wave_t_max: f64 = 2.8,
        /// Tube segments n of the torus R = 3, r = 1 (3n axial) of the point wave (2.10).
        torus_resolution: usize = 24,
        /// Radius of the last front of the torus wave (2.10).
        torus_t_max: f64 = 4.0,
        // ── chapters 4–5 ──
        /// Meridians k of the coarser catenoid (4.1; the other has 16).
        growth_k: usize = 4,
        /// Ring spacing δ of the catenoids (4.1).
        growth_delta: f64 = 0.25,
        /// Rings above the waist (4.1).
        growth_rings: usize = 6,
        /// Length l1 of arc 1 of the O,C-TO contour (5.10).
        octo_l1: f64 = 0.3,
        /// Harmonic-map steps per O,C-TO evaluation (5.8, 5.10, 5.11).
        octo_steps: usize = 5,
        /// Handle ratio at τ = 0 of the root search (5.10).
        octo_t0: f64 = 0.05,
        /// Handle ratio at τ = 1 of the root search (5.10).
        octo_t1: f64 = 0.35,
        /// Triangles per fundamental patch of the key frames (5.9; the thesis: 291) and the family (5.11).
        keyframe_triangles: usize = 291,
        /// Squares per side of the Lawson quadrilateral's grid (5.5; even, the order uses grid/2).
        lawson_grid: usize = 16,
        /// Harmonic-map steps of the Lawson Plateau solution (5.5).
        lawson_steps: usize = 10,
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
        /// Squares per unit edge of the pretzel (7.1).
        pretzel: usize = 2,
        /// Refinement tolerance of the view-dependent hierarchies (8.9, 8.10).
        tolerance: f64 = 0.01,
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
        in_range("grid", p.grid, 4..=128)?;
        if !p.grid.is_multiple_of(2) {
            return Err(Rejection::new("grid", "must be even (the source is the centre vertex)"));
        }
        in_range("circles", p.circles, 1..=50)?;
        in_range("rays", p.rays, 8..=4096)?;
        in_range("subdivision", p.subdivision, 1..=32)?;
        in_range("steps", p.steps, 8..=4096)?;
        if !p.steps.is_multiple_of(4) {
            return Err(Rejection::new("steps", "must be a multiple of 4 (Runge–Kutta takes steps/4 of 4h)"));
        }
        in_range("sphere_level", p.sphere_level, 1..=6)?;
        in_range("wave_resolution", p.wave_resolution, 1..=32)?;
        if !(p.wave_texel >= 0.005 && p.wave_texel <= 0.5) {
            return Err(Rejection::new("wave_texel", "must lie in [0.005, 0.5]"));
        }
        if !(p.wave_t_max > 1.5 && p.wave_t_max <= 3.5) {
            return Err(Rejection::new(
                "wave_t_max",
                "must lie in (1.5, 3.5]: past the corners, before the fronts meet",
            ));
        }
        in_range("torus_resolution", p.torus_resolution, 6..=96)?;
        if !(p.torus_t_max > 3.5 && p.torus_t_max <= 8.0) {
            return Err(Rejection::new("torus_t_max", "must lie in (3.5, 8]: past the self-hit at πr"));
        }
        ch4_5::validate(p)?;
        in_range("n", p.n, 4..=40)?;
        in_range("meridians", p.meridians, 3..=64)?;
        in_range("rings", p.rings, 3..=64)?;
        in_range("pretzel", p.pretzel, 1..=8)?;
        if !(p.tolerance >= 1e-4 && p.tolerance < 1.0) {
            return Err(Rejection::new("tolerance", "must be in [1e-4, 1)"));
        }
        if !(p.height > 0.0 && p.height.is_finite()) {
            return Err(Rejection::new("height", "must be finite and > 0"));
        }
        Ok(())
    }

    fn run(p: &FigureParams, _ctx: &PointContext) -> Result<PointOutput, KindError> {
        let mut out = PointOutput::default();
        let image = match p.figure {
            // ── chapter 2 ──
            Figure::Fig2_1
            | Figure::Fig2_4
            | Figure::Fig2_5
            | Figure::Fig2_8
            | Figure::Fig2_9
            | Figure::Fig2_10
            | Figure::Fig2_11
            | Figure::Fig2_13
            | Figure::Fig2_14
            | Figure::Fig2_16
            | Figure::Fig2_15
            | Figure::Fig2_17 => ch2::draw(p, &mut out)?,
            // ── chapters 4–5 ──
            Figure::Fig4_1
            | Figure::Fig4_4
            | Figure::Fig4_5
            | Figure::Fig5_5
            | Figure::Fig5_8
            | Figure::Fig5_9
            | Figure::Fig5_10
            | Figure::Fig5_11 => ch4_5::draw(p, &mut out)?,
            Figure::Fig6_4 | Figure::Fig6_5 | Figure::Fig6_6 => ch6::draw(p, &mut out)?,
            // ── chapters 7–8 ──
            Figure::Fig7_1 | Figure::Fig7_2 | Figure::Fig7_3 | Figure::Fig7_6 => ch7_8::draw(p, &mut out)?,
            Figure::Fig8_2 | Figure::Fig8_3 | Figure::Fig8_4 | Figure::Fig8_5 => ch7_8::draw_rivara(p, &mut out)?,
            Figure::Fig8_9 | Figure::Fig8_10 | Figure::Fig8_12 => ch7_8::draw_view_dependent(p, &mut out)?,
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

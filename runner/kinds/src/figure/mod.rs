//! `figure`: 62 figures of the thesis' chapters 1–8 as images named after the thesis
//! (`fig-2.1.png` … `fig-8.12.png`), one point per figure, each with the numbers it shows so the
//! picture can be checked:
//!
//! - `panels`: per panel of the eigenvector figures of §6.5 (6.4–6.6, `eigenvectors`; 6.7–6.9,
//!   `minimal_modes`, put their numbers in `data`);
//! - `data`: a long table, one row per checked quantity of any figure — the value the figure
//!   shows, an independent reference for it (exact formula, smooth limit, identity, the thesis'
//!   printed number) and their difference, so an `[[expect]]` can hold every figure to its
//!   reference with `where = { figure = "…", quantity = "…" }`.
//!
//! One file per family of figures (a shared construction and its parameters) draws them, each
//! with its own parameter block; `common` holds the drawing helpers they share; this module the
//! tagged parameters, the tables and the dispatch.

use polycmc_engine::kind::{Estimate, ExperimentKind, KindError, PointContext, PointOutput, Rejection, TableDoc};
use polycmc_engine::variants;

mod adaptive_family;
mod basic_notions;
mod bay_flow;
mod catenoid_stencils;
mod common;
mod cube_geodesics;
mod cube_sheets;
mod cube_wave;
mod delaunay_surfaces;
mod diagrams;
mod dual_paths;
mod eigenvectors;
mod exponential_map;
mod flat_grid;
mod free_boundary;
mod gauss_bonnet;
mod geodesic_curvature;
mod hierarchies;
mod hodge;
mod integrators;
mod keyframes;
mod lawson;
mod minimal_modes;
mod nonconforming;
mod octo;
mod rivara;
mod schwarz_cells;
mod tangential_freedom;
mod torus_waves;
mod unstable_graphs;
mod vertex_angles;
mod view_dependent;

pub use adaptive_family::AdaptiveFamily;
pub use basic_notions::MeanCurvatureVector;
pub use bay_flow::BayFlow;
pub use catenoid_stencils::CatenoidGrowth;
pub use common::{Grid, PanelSize};
pub use cube_geodesics::CubeGeodesics;
pub use cube_wave::PointWave;
pub use delaunay_surfaces::DelaunaySurfaces;
pub use dual_paths::DualPaths;
pub use eigenvectors::{CatenoidModes, SquareModes};
pub use exponential_map::ExponentialMap;
pub use flat_grid::FlatGridCircles;
pub use free_boundary::FreeBoundaryFamily;
pub use gauss_bonnet::GaussBonnet;
pub use geodesic_curvature::CurveCurvature;
pub use hodge::PretzelField;
pub use integrators::Integrators;
pub use keyframes::Keyframes;
pub use lawson::LawsonPatch;
pub use minimal_modes::{CostaModes, EnneperModes, TrinoidModes};
pub use nonconforming::NonConformingMaps;
pub use octo::{OctoBranches, OctoKeyframes, OctoRoot};
pub use schwarz_cells::SchwarzCells;
pub use tangential_freedom::TangentialFreedom;
pub use torus_waves::{CircleEvolution, TorusWave};
pub use unstable_graphs::{CatenoidPair, EnneperGraph};
pub use vertex_angles::VertexStars;
pub use view_dependent::ViewDependent;

variants! {
    /// Thesis figure number (see `polycmc list`); each figure takes `size` and the parameters
    /// listed with its number below.
    pub enum FigureParams : "figure" {
        // ── chapter 2 ──
        /// Dijkstra distance circles beside the geodesic flow of straightest geodesics.
        Fig2_1 = "2.1" (FlatGridCircles),
        /// Straightest geodesics through a spherical and a hyperbolic vertex.
        Fig2_4 = "2.4" (CubeGeodesics),
        /// Shortest geodesics cannot pass a spherical vertex and branch at a hyperbolic one.
        Fig2_5 = "2.5" (CubeGeodesics),
        /// Parallel translation along straightest geodesics γ₁, γ₂ and a polygon δ.
        Fig2_8 = "2.8" (CubeGeodesics),
        /// Geodesic Euler (step h) vs Runge–Kutta (step 4h) on the sphere's rotation field.
        Fig2_9 = "2.9" (Integrators),
        /// A point wave on the torus from the top circle: self-hit and swallow's tail.
        Fig2_10 = "2.10" (TorusWave),
        /// A point wave on the cube branching at its corners: texture layers and stack heights.
        Fig2_11 = "2.11" (PointWave),
        /// Three layers behind a cube vertex: the split front and the corner's new sheet.
        Fig2_13 = "2.13" (PointWave),
        /// Texture layers at a cube vertex: the fronts and the stack height of every texel.
        Fig2_14 = "2.14" (PointWave),
        /// A point wave branching at a conjugate point and one stack of abstract texels (α, t).
        Fig2_16 = "2.16" (PointWave),
        /// A set of distance circles with the direction of movement; one step t → t + Δt.
        Fig2_15 = "2.15" (Grid),
        /// Distance circles under the geodesic flow on the polyhedral pretzel and the torus.
        Fig2_17 = "2.17" (CircleEvolution),
        // ── chapters 4–5 ──
        /// Two complete discrete catenoids: growth depends on the dihedral symmetry.
        Fig4_1 = "4.1" (CatenoidGrowth),
        /// A discrete catenoid with its essential stencil (Lemma 105) beside a discrete helicoid.
        Fig4_4 = "4.4" (PanelSize),
        /// The helicoid's essential stencils star(p) (Lemma 111) and star(p'), and a helicoid with x₀ = 0.
        Fig4_5 = "4.5" (PanelSize),
        /// Lawson's ξ₂,₂ in S³ stereographically projected, and its CMC conjugate on the hexagonal grid.
        Fig5_5 = "5.5" (LawsonPatch),
        /// The O,C-TO contour in S³ (stereographically projected) beside its conjugate CMC patch.
        Fig5_8 = "5.8" (OctoRoot),
        /// The period problem: O,C-TO key frames τ = 0, 0.5, 1 as cube cells.
        Fig5_9 = "5.9" (OctoKeyframes),
        /// O,C-TO patches with 7, 31, 105 triangles and the 48-fold cube cell.
        Fig5_10 = "5.10" (OctoRoot),
        /// The period-free CMC O,C-TO family along l1, both branches, as unit cube cells.
        Fig5_11 = "5.11" (OctoBranches),
        // ── chapter 6 ──
        /// Six first positive eigenvectors of the n = 15 square.
        Fig6_4 = "6.4" (SquareModes),
        /// Catenoid λ₀ eigenvector beside the smooth Jacobi field.
        Fig6_5 = "6.5" (CatenoidModes),
        /// Tangential and normal catenoid eigenvectors, projected.
        Fig6_6 = "6.6" (CatenoidModes),
        // ── chapters 7–8 ──
        /// Tangential part of a rotation of space on the pretzel, decomposed.
        Fig7_1 = "7.1" (PretzelField),
        /// A source and two vortices, decomposed.
        Fig7_2 = "7.2" (Grid),
        /// Incompressible flow around a cylinder, decomposed.
        Fig7_3 = "7.3" (Grid),
        /// The index-3 singularity z³, decomposed.
        Fig7_6 = "7.6" (Grid),
        /// Rivara bisection at the refinement edge; children inherit refinement edges.
        Fig8_2 = "8.2" (PanelSize),
        /// Two Rivara steps give the vertices of a 4-1 split.
        Fig8_3 = "8.3" (PanelSize),
        /// One step of Alg. 177 with marked triangles and refinement edges.
        Fig8_4 = "8.4" (PanelSize),
        /// Vertex numbering of the children: refinement edge opposite vertex 1.
        Fig8_5 = "8.5" (PanelSize),
        /// View-dependent keyframes of a sphere and their interpolation.
        Fig8_9 = "8.9" (ViewDependent),
        /// A view-dependent representation: coarse behind, fine in front.
        Fig8_10 = "8.10" (ViewDependent),
        /// Interpolation in a two-parameter family of key hierarchies.
        Fig8_12 = "8.12" (ViewDependent),
        // ── chapter 6, the gallery's minimal surfaces ──
        /// The first eigenvector field of Enneper's portion (index 1).
        Fig6_7 = "6.7" (EnneperModes),
        /// The trinoid's three area-reducing fields; overhead views with the first positive one.
        Fig6_8 = "6.8" (TrinoidModes),
        /// Costa's five eigenvector fields of the negative eigenvalues.
        Fig6_9 = "6.9" (CostaModes),
        // ── chapters 4–5, Schwarz P ──
        /// Schwarz P's free-boundary piece by the discrete conjugate construction, coarse to fine.
        Fig4_2 = "4.2" (SchwarzCells),
        /// A triply periodic discrete minimal surface with Schwarz P's symmetry.
        Fig5_3 = "5.3" (SchwarzCells),
        // ── chapter 6, unstable discrete minimal surfaces ──
        /// An unstable discrete surface that is locally a graph; its quarters are stable.
        Fig6_1 = "6.1" (EnneperGraph),
        /// Two discrete minimal annuli with one boundary and structure; the unstable one's variation.
        Fig6_2 = "6.2" (CatenoidPair),
        // ── chapter 5, Delaunay surfaces ──
        /// Discrete cylinders and Delaunay surfaces (∇area = H∇vol at every vertex).
        Fig5_2 = "5.2" (DelaunaySurfaces),
        // ── chapter 2, Gauss–Bonnet ──
        /// Polyhedral Gauss–Bonnet with the boundary's discrete geodesic curvature.
        Fig2_7 = "2.7" (GaussBonnet),
        // ── chapters 1–2, definitions drawn on the voxel pretzel ──
        /// Vertices classified by angle excess, with unfolded stars.
        Fig1_2 = "1.2" (VertexStars),
        /// Left and right curve angles of straightest geodesics through three vertices.
        Fig2_3 = "2.3" (VertexStars),
        // ── chapter 8, interpolating hierarchies ──
        /// Red-green refinements overlap; Rivara hierarchies nest.
        Fig8_6 = "8.6" (PanelSize),
        /// Two hierarchies inside one infinite hierarchy, and their union.
        Fig8_7 = "8.7" (PanelSize),
        /// The central interpolation step: a refined T placed in the other realization of T.
        Fig8_8 = "8.8" (PanelSize),
        // ── chapter 3, non-conforming maps ──
        /// A non-conforming map by its values on edge midpoints, with Thm 66's notation.
        Fig3_2 = "3.2" (NonConformingMaps),
        /// The dual edge graph around a vertex.
        Fig3_3 = "3.3" (NonConformingMaps),
        // ── chapter 2, the exponential map ──
        /// Straightest geodesics from a point in all directions, through a spherical and a hyperbolic vertex.
        Fig2_12 = "2.12" (ExponentialMap),
        // ── chapter 2, discrete geodesic curvature ──
        /// κ_g of a curve as the normalized angle to the straightest geodesic continuing it.
        Fig2_6 = "2.6" (CurveCurvature),
        // ── chapter 6, the tangential freedom ──
        /// Two discrete minimal meshes with the same trace: the middle planar square re-meshed.
        Fig6_3 = "6.3" (TangentialFreedom),
        // ── chapters 3 and 5, cotangent weights and the dual map ──
        /// A pair of triangles: midpoints, opposite angles α, β and the weight ½(cot α + cot β).
        Fig3_4 = "3.4" (DualPaths),
        /// The dual 1-form *dF on the mid-perpendiculars of every triangle.
        Fig5_6 = "5.6" (DualPaths),
        /// The dual map F* along the paths γ of mid-perpendiculars: a dual cell per vertex.
        Fig5_7 = "5.7" (DualPaths),
        // ── chapter 7, a substitute for the Bay of Gdansk flow ──
        /// Vortices of a coastal flow from the clipped potential w of its divergence-free part.
        Fig7_4 = "7.4" (BayFlow),
        /// A coastal flow decomposed: rotation-free with potential, divergence-free, harmonic.
        Fig7_5 = "7.5" (BayFlow),
        // ── chapter 8, a parameter-dependent boundary value problem ──
        /// Members of a harmonic family, each adaptively refined over one marked root triangulation.
        Fig8_1 = "8.1" (AdaptiveFamily),
        // ── chapter 8, view-dependent keyframes of an animated scene ──
        /// Keyframes H(t₁), H(t₂) refined for a moving camera and the interpolated frame H(t).
        Fig8_11 = "8.11" (Keyframes),
        // ── chapter 4, a free-boundary problem as a Dirichlet family ──
        /// Schwarz P's free-boundary problem as the member of a Dirichlet family that closes in a cube.
        Fig4_3 = "4.3" (FreeBoundaryFamily),
        // ── chapter 3, the mean curvature vector ──
        /// The discrete mean curvature vector Δ_h id = ∇area at the vertices of a sphere and an ellipsoid.
        Fig3_1 = "3.1" (MeanCurvatureVector),
    }
}

/// The figure kind.
pub struct FigureKind;

impl ExperimentKind for FigureKind {
    type Params = FigureParams;
    const NAME: &'static str = "figure";
    const DOC: &'static str = "62 figures of the thesis' chapters 1–8 as PNG images named after the thesis \
        (fig-1.2.png … fig-8.12.png): straightest geodesics, geodesic integrators and point waves with \
        branched textures (ch. 2), discrete catenoids, helicoids, Schwarz P (free-boundary piece and periodic cell), O,C-TO and Lawson CMC patches (ch. 4–5), \
        Jacobi eigenvectors on the square, the catenoid and the gallery's Enneper, trinoid and Costa portions (ch. 6), Hodge decompositions (ch. 7) and Rivara hierarchies (ch. 8), each with \
        the numbers it shows and an independent reference for each (tables `panels` and `data`)";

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
        use FigureParams as F;
        common::print_scale(p)?;
        match p {
            F::Fig2_1(q) => q.validate(),
            F::Fig2_4(q) | F::Fig2_5(q) | F::Fig2_8(q) => q.validate(),
            F::Fig2_9(q) => q.validate(),
            F::Fig2_10(q) => q.validate(),
            F::Fig2_11(q) | F::Fig2_13(q) | F::Fig2_14(q) | F::Fig2_16(q) => q.validate(),
            F::Fig2_17(q) => q.validate(),
            F::Fig4_1(q) => q.validate(),
            F::Fig4_4(q) | F::Fig4_5(q) | F::Fig8_2(q) | F::Fig8_3(q) | F::Fig8_4(q) | F::Fig8_5(q) => q.validate(),
            F::Fig5_5(q) => q.validate(),
            F::Fig5_8(q) | F::Fig5_10(q) => q.validate(),
            F::Fig5_9(q) => q.validate(),
            F::Fig5_11(q) => q.validate(),
            F::Fig6_4(q) => q.validate(),
            F::Fig6_5(q) | F::Fig6_6(q) => q.validate(),
            F::Fig7_1(q) => q.validate(),
            F::Fig2_15(q) | F::Fig7_2(q) | F::Fig7_3(q) | F::Fig7_6(q) => q.validate(),
            F::Fig8_9(q) | F::Fig8_10(q) | F::Fig8_12(q) => q.validate(),
            F::Fig6_7(q) => q.validate(),
            F::Fig6_8(q) => q.validate(),
            F::Fig6_9(q) => q.validate(),
            F::Fig4_2(q) | F::Fig5_3(q) => q.validate(),
            F::Fig6_1(q) => q.validate(),
            F::Fig6_2(q) => q.validate(),
            F::Fig5_2(q) => q.validate(),
            F::Fig2_7(q) => q.validate(),
            F::Fig1_2(q) | F::Fig2_3(q) => q.validate(),
            F::Fig8_6(q) | F::Fig8_7(q) | F::Fig8_8(q) => q.validate(),
            F::Fig3_2(q) | F::Fig3_3(q) => q.validate(),
            F::Fig2_12(q) => q.validate(),
            F::Fig2_6(q) => q.validate(),
            F::Fig6_3(q) => q.validate(),
            F::Fig3_4(q) | F::Fig5_6(q) | F::Fig5_7(q) => q.validate(),
            F::Fig7_4(q) | F::Fig7_5(q) => q.validate(),
            F::Fig8_1(q) => q.validate(),
            F::Fig8_11(q) => q.validate(),
            F::Fig4_3(q) => q.validate(),
            F::Fig3_1(q) => q.validate(),
        }
    }

    /// The figure's measured draw grown to its `size` and print width (see
    /// [`crate::estimates::figure`]).
    fn estimate(p: &FigureParams) -> Estimate {
        let t = toml::Value::try_from(p).ok();
        let get = |k: &str| t.as_ref().and_then(|t| t.get(k)?.as_float().or(t.get(k)?.as_integer().map(|i| i as f64)));
        let target = common::PRINT_WIDTH * get("scale").unwrap_or(1.0);
        let (bytes, work) = crate::estimates::figure(p.tag(), get("size").unwrap_or(0.0), target);
        Estimate::new(bytes, work, &["scale", "size"])
    }

    fn run(p: &FigureParams, _ctx: &PointContext) -> Result<PointOutput, KindError> {
        let (mut out, image) = common::at_print_width(p, draw)?;
        out.artefact(image.into_png(&format!("fig-{}", p.tag())));
        Ok(out)
    }
}

/// The image of figure `p` (its numbers pushed to `o`).
fn draw(p: &FigureParams, o: &mut PointOutput) -> Result<polycmc_render::Image, KindError> {
    use FigureParams as F;
    Ok(match p {
        // ── chapter 2 ──
        F::Fig2_1(q) => flat_grid::distance_circles(q, o)?,
        F::Fig2_4(q) => cube_geodesics::through_vertices(q, o)?,
        F::Fig2_5(q) => cube_geodesics::shortest_at_vertices(q, o)?,
        F::Fig2_8(q) => cube_geodesics::parallel_translation(q, o)?,
        F::Fig2_9(q) => integrators::euler_and_runge_kutta(q, o)?,
        F::Fig2_10(q) => torus_waves::torus_wave(q, o)?,
        F::Fig2_11(q) => cube_wave::cube_wave(q, o)?,
        F::Fig2_13(q) => cube_wave::corner_layers(q, o)?,
        F::Fig2_14(q) => cube_sheets::corner_stacks(q, o)?,
        F::Fig2_16(q) => cube_sheets::texel_stack(q, o)?,
        F::Fig2_15(q) => flat_grid::circles_with_directions(q, o)?,
        F::Fig2_17(q) => torus_waves::circle_evolution(q, o)?,
        // ── chapters 4–5 ──
        F::Fig4_1(q) => catenoid_stencils::catenoid_growth(q, o)?,
        F::Fig4_4(q) => catenoid_stencils::catenoid_and_helicoid(q, o)?,
        F::Fig4_5(q) => catenoid_stencils::helicoid_stencils(q, o)?,
        F::Fig5_5(q) => lawson::lawson_surface(q, o)?,
        F::Fig5_8(q) => octo::octo_contour_and_patch(q, o)?,
        F::Fig5_9(q) => octo::octo_keyframes(q, o)?,
        F::Fig5_10(q) => octo::octo_patches(q, o)?,
        F::Fig5_11(q) => octo::octo_family(q, o)?,
        // ── chapter 6 ──
        F::Fig6_4(q) => eigenvectors::square_modes(q, o)?,
        F::Fig6_5(q) => eigenvectors::catenoid_lambda0(q, o)?,
        F::Fig6_6(q) => eigenvectors::catenoid_tangential(q, o)?,
        // ── chapters 7–8 ──
        F::Fig7_1(q) => hodge::pretzel_rotation(q, o)?,
        F::Fig7_2(q) => hodge::test_field(q, o)?,
        F::Fig7_3(q) => hodge::cylinder_flow(q, o)?,
        F::Fig7_6(q) => hodge::index_three(q, o)?,
        F::Fig8_2(q) => rivara::rivara_children(q, o)?,
        F::Fig8_3(q) => rivara::rivara_twice(q, o)?,
        F::Fig8_4(q) => rivara::rivara_step(q, o)?,
        F::Fig8_5(q) => rivara::rivara_numbering(q, o)?,
        F::Fig8_9(q) => view_dependent::sphere_keyframes(q, o)?,
        F::Fig8_10(q) => view_dependent::front_and_back(q, o)?,
        F::Fig8_12(q) => view_dependent::two_parameter_family(q, o)?,
        F::Fig6_7(q) => minimal_modes::enneper_mode(q, o)?,
        F::Fig6_8(q) => minimal_modes::trinoid_modes(q, o)?,
        F::Fig6_9(q) => minimal_modes::costa_modes(q, o)?,
        F::Fig4_2(q) => schwarz_cells::coarse_to_fine(q, o)?,
        F::Fig5_3(q) => schwarz_cells::periodic_cell(q, o)?,
        F::Fig6_1(q) => unstable_graphs::locally_graph(q, o)?,
        F::Fig6_2(q) => unstable_graphs::annular_pair(q, o)?,
        F::Fig5_2(q) => delaunay_surfaces::cylinders_and_delaunay(q, o)?,
        F::Fig2_7(q) => gauss_bonnet::gauss_bonnet(q, o)?,
        F::Fig1_2(q) => vertex_angles::vertex_classes(q, o)?,
        F::Fig2_3(q) => vertex_angles::curve_angles(q, o)?,
        F::Fig8_6(q) => hierarchies::red_green_drawback(q, o)?,
        F::Fig8_7(q) => hierarchies::two_in_one(q, o)?,
        F::Fig8_8(q) => hierarchies::central_step(q, o)?,
        F::Fig3_2(q) => nonconforming::midpoint_map(q, o)?,
        F::Fig3_3(q) => nonconforming::dual_edge_graph(q, o)?,
        F::Fig2_12(q) => exponential_map::exponential_map(q, o)?,
        F::Fig2_6(q) => geodesic_curvature::curve_curvature(q, o)?,
        F::Fig6_3(q) => tangential_freedom::two_minimal_meshes(q, o)?,
        F::Fig3_4(q) => dual_paths::triangle_pair(q, o)?,
        F::Fig5_6(q) => dual_paths::mid_perpendiculars(q, o)?,
        F::Fig5_7(q) => dual_paths::dual_map_figure(q, o)?,
        F::Fig7_4(q) => bay_flow::bay_vortices(q, o)?,
        F::Fig7_5(q) => bay_flow::bay_decomposition(q, o)?,
        F::Fig8_1(q) => adaptive_family::boundary_value_family(q, o)?,
        F::Fig8_11(q) => keyframes::keyframe_interpolation(q, o)?,
        F::Fig4_3(q) => free_boundary::dirichlet_family(q, o)?,
        F::Fig3_1(q) => basic_notions::mean_curvature_vector(q, o)?,
    })
}

#[cfg(test)]
mod layout_tests;

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<FigureParams, String> {
        toml::from_str::<FigureParams>(text).map_err(|e| e.message().to_string())
    }

    #[test]
    fn each_figure_takes_its_own_keys_with_the_defaults() {
        let p = parse("figure = \"2.1\"\ngrid = 8").unwrap();
        assert_eq!(p, FigureParams::Fig2_1(FlatGridCircles { size: 920, scale: 1.0, grid: 8, circles: 5, rays: 96 }));
        let p = parse("figure = \"5.11\"\nkeyframe_triangles = 31").unwrap();
        let want =
            OctoBranches { size: 620, scale: 1.0, octo_steps: 5, octo_t0: 0.05, octo_t1: 0.35, keyframe_triangles: 31 };
        assert_eq!(p, FigureParams::Fig5_11(want));
        assert_eq!(p.tag(), "5.11");
    }

    #[test]
    fn a_key_of_other_figures_is_rejected_naming_the_figures_that_take_it() {
        let e = parse("figure = \"6.4\"\ngrid = 16").unwrap_err();
        assert_eq!(
            e,
            "unknown field `grid`: figure = \"6.4\" does not take it; figure = \"2.1\", figure = \"2.15\", \
             figure = \"7.2\", figure = \"7.3\", figure = \"7.6\" take it"
        );
        let e = parse("figure = \"2.1\"\nkeyframe_triangles = 31").unwrap_err();
        assert!(e.ends_with("figure = \"5.9\", figure = \"5.11\" take it"), "{e}");
        let e = parse("figure = \"8.2\"\nbogus = 1").unwrap_err();
        assert!(e.starts_with("unknown field `bogus`, expected `size`"), "{e}");
    }
}

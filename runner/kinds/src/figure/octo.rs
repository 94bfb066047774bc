//! Figures 5.8–5.11: the discrete CMC O,C-TO surfaces of the conjugate surface construction
//! (thesis §5.4, Alg. 144), with a row of the `data` table for every number a picture shows:
//!
//! - 5.8: the two isometric fundamental patches of the conjugate surface construction at the
//!   period-free point of the 105-triangle O,C-TO patch (l1, branch +, Alg. 144 root in τ): left
//!   the five-arc contour Γ ⊂ S³ (red) and the discrete minimal patch M_{n+1} spanning it,
//!   stereographically projected from the antipode −c of the patch's normalised vertex mean c,
//!   σ(x) = (⟨x, b_k⟩)_k / (1 + ⟨x, c⟩) with (b_1, b_2, b_3) an orthonormal basis of c^⊥ (so c
//!   goes to the origin); right the conjugate CMC patch M*_{n+1} ⊂ ℝ³ (Thm 137) as its dual cells
//!   with its planar boundary arcs. Checked: Γ closes (contour residual against 0), the boundary
//!   vertices of M_{n+1} lie on Γ (distance from the nearest arc's great-circle 2-plane against
//!   0), σ maps each great-circle arc to a circle arc (max relative deviation of the projected arc
//!   samples from the circle through its two ends and midpoint, and from that circle's plane,
//!   against 0 — stereographic projection maps circles of S³ to circles), Thm 141 (1) (conjugate
//!   corner angles against the contour's), Thm 141 (3) (plane spread against 0) and the period at
//!   the root against 0.
//! - 5.9: the key frames τ = 0, 0.5, 1 of table 1 (l1 = 0.3, branch +, t = 0.05 + 0.25 τ, 10
//!   harmonic-map steps; the thesis uses 291 triangles) as cube cells inside the cube of the outer
//!   symmetry planes (the 48 images of arc 4's plane, half-size a about O*): the handle tops (arc
//!   2's planes) fall short of the cube faces at τ = 0 (period < 0) and overshoot them at τ = 0.5
//!   and 1. Checked: the plane spread against 0 (Thm 141 (3)) and, at 31 triangles, the periods
//!   against the `octo_period` kind's table-1 baseline.
//! - 5.10: the discrete CMC O,C-TO patches with 7, 31 and 105 triangles at their period-free
//!   point (Alg. 144, Brent root in τ) and the cube cell of the 105-triangle patch (48 copies under
//!   the reflections in the planes of arcs 1, 3, 5). The patch is the conjugate of Thm 137 drawn as
//!   its dual cells (Remark 138; the lines are the edges of the dual graph, X*(T_L)–X*(T_R), and
//!   the rim). Checked: the period at the root against 0, the plane spread against 0 (Thm 141
//!   (3)), t* of the 31-triangle patch against the `octo_period` kind's root baseline, and the rim
//!   diagnosis below.
//! - 5.11: the period-free CMC O,C-TO family along the contour size l1 for both branches (l1 =
//!   0.3, 0.1, 0.03 on branch −, then 0.03, 0.1, 0.3 on branch +; `keyframe_triangles`
//!   triangles, `octo_steps` steps, Brent root in τ) as 48-copy cube cells rescaled to cube
//!   half-size a = 1, so the conjugate's H = 1 becomes the dimensionless mean curvature H·a, signed
//!   by the branch (the minimal O,C-TO, H = 0, would sit between the two middle panels). Checked:
//!   the period at the root and the plane spread against 0; at l1 = 0.03 (nearly minimal) t*
//!   and a/l1 against Schoen's minimal O,C-TO (t ≈ 0.208, a ≈ 1.634 l1, K. Brakke's octoadj data,
//!   as in experiments/octo_period/family.toml); at 31 triangles and 5 steps t* and H·a against
//!   the `octo_period` kind's ci_octo_period_root baseline.
//!
//! **Saw-tooth and spikes.** The conjugate of a harmonic map into S³ has one point X*(T) per
//! triangle, joined across every edge by X*(T_L) − X*(T_R) = w Im(P⁻¹Q), w = ½(cot α + cot β)
//! from the domain (Def. 135, Thm 137). An edge opposite an obtuse domain angle has w < 0 and its
//! dual edge is reversed: at a rim edge X*(T) lies beyond the arc plane that holds X*(m_e) (Thm
//! 141 (3)), inside the dual cell folds. The pentagon meshes of the thesis' sizes have such angles
//! after the harmonic-map steps, so the dual cells of Remark 138 drawn through X*(T) are spiky,
//! with a saw-tooth rim, and their 48 reflected copies reach past the mirrors into each other
//! (blotches). That fold is a property of the dual graph, counted in `rim_edges_reversed`,
//! `interior_edges_reversed` and the `dual_cell_*` rows; it is not one of the conjugate surface:
//! closing Def. 135 off at every edge midpoint gives one point X*(m_e) per edge, the same from both
//! faces (Lemma 136), and in the Euclidean analogue X*(T) is the rotated circumcentre of T (outside
//! an obtuse T) while X*(m_e) is the rotated edge midpoint. The patches are drawn through the edge
//! points (`geom::conjugation::octo_patch_mesh`): one medial triangle per domain triangle (the
//! drawn lines) and the polygon of edge points around each domain vertex with a centre (Remark
//! 138), the rim the polygon of the X*(m_e) and one point per corner on the line of its two planes.
//! Checked per panel: no rim point with a neighbour beyond its plane (`rim_folds`), nothing beyond
//! any of the five planes (`beyond_planes`), no centre on the rim, every rim vertex in its
//! plane(s); for the cube cell the seam gap on the mirrors, no overlap of the copies, and closed
//! along every mirror (its only open edges are the 48 copies of the rims on arcs 2 and 4). The
//! S³ solve, the period and t* do not depend on the drawing.
//!
//! **Corner tips.** Near a contour corner the patch is a wedge between the corner's two arc
//! planes (reflection principle): its rim leaves the corner across the planes' line L at their
//! dihedral angle (π/2 at four corners, π/4 at the fifth, = the contour's corner angles by Thm 141
//! (1)). The `corner_angle` rows measure the drawn rim angle at each corner point (between the rim
//! edges to m_in and m_out) against that dihedral angle, `corner_reach` the largest |K − m| over
//! the following rim edge |m − m'| (½ for a corner point at the vertex and m at the edge
//! midpoint). Measured at the period-free point (l1 = 0.3, branch +, 5 steps), largest angle
//! error over the five corners with 7/31/105/291 triangles: 0.650/0.048/0.016/0.031 rad, reach
//! 2.14/1.02/1.12/0.69 — the corner point closes a wedge of the right angle and does not
//! overshoot. Extrapolating the rim edges before → m_in and m_out → after into L instead gave
//! 0.60/0.25/0.20/0.20 rad (the last rim edges are not perpendicular to L, so the extrapolation
//! overshoots along L). So the thin tips at the top and lower-left corners of (b), (c) are
//! wedges of the right angle (π/2 there) seen at a grazing angle, not an overshoot of the corner
//! point; (a)'s dark fold is the 7-triangle corner of arcs 2, 3 drawn at 2.22 rad for π/2.

use glam::{DMat3, DVec3, DVec4};

use geom::conjugation::{
    conjugate_patch_mesh, octo_patch_mesh, plane_sides, reflect_patch, reflection_group, solve_octo_root,
    BoundaryLabel, OctoEvaluation, OctoFamily, OctoSetup,
};
use geom::harmonic::domain_weights;
use geom::s3::Branch;

use super::common::{
    check, circle_deviation, facing, open_edges, options, panel_size, Stereographic, BACKGROUND, SURFACE,
};
use polycmc_engine::kind::{in_range, KindError, PointOutput, Rejection};
use polycmc_engine::params;
use polycmc_render::{compose, draw_scene, Camera, Image, Mesh, Panel, Polyline, Scene, Wireframe};

params! {
    /// Parameters of Figs. 5.8 and 5.10.
    pub struct OctoRoot {
        /// Panel width and height in pixels.
        size: u32 = 920,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Length l1 of arc 1 of the O,C-TO contour.
        octo_l1: f64 = 0.3,
        /// Harmonic-map steps per O,C-TO evaluation.
        octo_steps: usize = 5,
        /// Handle ratio at τ = 0 of the root search.
        octo_t0: f64 = 0.05,
        /// Handle ratio at τ = 1 of the root search.
        octo_t1: f64 = 0.35,
    }
}

impl OctoRoot {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        in_range("octo_steps", self.octo_steps, 1..=50)?;
        if !(self.octo_l1 > 0.0 && self.octo_l1 < 1.0) {
            return Err(Rejection::new("octo_l1", "must lie in (0, 1)"));
        }
        Ok(())
    }
}

params! {
    /// Parameters of Fig. 5.9.
    pub struct OctoKeyframes {
        /// Panel width and height in pixels.
        size: u32 = 620,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Triangles per fundamental patch of the key frames (5.9; the thesis: 291) and the family (5.11).
        keyframe_triangles: usize = 291,
    }
}

impl OctoKeyframes {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        in_range("keyframe_triangles", self.keyframe_triangles, 7..=1000)
    }
}

params! {
    /// Parameters of Fig. 5.11.
    pub struct OctoBranches {
        /// Panel width and height in pixels.
        size: u32 = 620,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Harmonic-map steps per O,C-TO evaluation.
        octo_steps: usize = 5,
        /// Handle ratio at τ = 0 of the root search.
        octo_t0: f64 = 0.05,
        /// Handle ratio at τ = 1 of the root search.
        octo_t1: f64 = 0.35,
        /// Triangles per fundamental patch of the family.
        keyframe_triangles: usize = 291,
    }
}

impl OctoBranches {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        in_range("octo_steps", self.octo_steps, 1..=50)?;
        in_range("keyframe_triangles", self.keyframe_triangles, 7..=1000)
    }
}

// ── Figure 5.10 ──

/// Triangles per fundamental patch of Figure 5.10.
const OCTO_TRIANGLES: [usize; 3] = [7, 31, 105];

/// t* of the 31-triangle patch at l1 = 0.3, branch +, 5 steps, t ∈ [0.05, 0.35] from the
/// `octo_period` kind (results/baselines/ci_octo_period_root/root.csv, point 1).
const OCTO_PERIOD_T_STAR_31: f64 = 0.10906144894837178;

/// Brent tolerance in τ of the period root (the `octo_period` root experiments' value).
const ROOT_TOLERANCE: f64 = 1e-10;

/// Distance of rim points from the planes that should hold them (Thm 141 (3)); 1e-9 is
/// `OctoSetup::plane_tolerance`.
const ON_PLANE: f64 = 1e-9;

/// Figure 5.10.
pub(super) fn octo_patches(p: &OctoRoot, out: &mut PointOutput) -> Result<Image, KindError> {
    let family = OctoFamily { t0: p.octo_t0, t1: p.octo_t1 };
    let mut panels = Vec::new();
    let mut cell = None;
    for (panel, &triangles) in OCTO_TRIANGLES.iter().enumerate() {
        let setup = OctoSetup::new(p.octo_l1, Branch::Plus, triangles, p.octo_steps)?;
        let root = solve_octo_root(&setup, family, ROOT_TOLERANCE)?;
        let e = &root.evaluation;
        check(out, panel, "period_at_root", e.period.period, 0.0, "Alg. 144 (5): Brent root of the period in τ");
        check(out, panel, "max_plane_spread", e.period.max_plane_spread, 0.0, "Thm 141 (3): planar symmetry arcs");
        if triangles == 31 && p.octo_steps == 5 && p.octo_l1 == 0.3 && family == (OctoFamily { t0: 0.05, t1: 0.35 }) {
            check(out, panel, "t_star", e.t, OCTO_PERIOD_T_STAR_31, "octo_period kind: ci_octo_period_root baseline");
        }
        let (pos, faces) = octo_patch_mesh(e)?;
        let sides = fold_checks(out, panel, e, &pos, &faces, &ALL_PLANES)?;
        let planes: Vec<(DVec3, f64)> = e.planes.iter().map(|q| (q.normal, q.height)).collect();
        let ne = e.patch.mesh.edge_count();
        let rim = open_edges(&faces);
        let centres_on_rim = rim.iter().flatten().filter(|&&v| v >= ne + planes.len()).count();
        check(out, panel, "rim_centre_vertices", centres_on_rim as f64, 0.0, "Remark 138 centres are not on the rim");
        let off = rim.iter().flatten().map(|&v| plane_distance(pos[v], &planes, v >= ne)).fold(0.0, f64::max);
        let wedges = corner_wedges(e, &pos, &rim);
        for w in &wedges {
            let why =
                "reflection principle: the patch is a wedge of the corner's two arc planes (their dihedral angle)";
            check(out, panel, "corner_angle", w.drawn, w.dihedral, why);
        }
        let worst = wedges.iter().map(|w| (w.drawn - w.dihedral).abs()).fold(0.0, f64::max);
        let reach = wedges.iter().map(|w| w.reach).fold(0.0, f64::max);
        let why = "corner point K at the vertex, m at its edge's midpoint: |K − m| ≈ ½ the rim edge m → m'";
        check(out, panel, "corner_reach", reach, 0.5, why);
        check(out, panel, "rim_plane_distance", off, 0.0, "Thm 141 (3): X*(m_e) in the arc planes");
        let mesh = Mesh::new(pos.clone(), faces.clone());
        let lines = medial_lines(e, &pos, &faces, &rim);
        let scene = Scene { colour: SURFACE, ..Scene::new(&mesh) }.curves(&lines);
        panels.push(Panel {
            image: draw_scene(&scene, &facing(&mesh), &options(p.size)),
            caption: format!("{triangles} triangles, corners ±{:.1}°", worst.to_degrees()),
        });
        if panel + 1 == OCTO_TRIANGLES.len() {
            let normals = [e.planes[0].normal, e.planes[2].normal, e.planes[4].normal];
            let group = reflection_group(&normals, 48)?;
            let free = rim_edges_on(&rim, &pos, &planes, &[1, 3]);
            let (cell_p, cell_f) = reflect_patch(&pos, &faces, e.period.centre, &group);
            let welded = weld(&cell_p, &cell_f, pos.len(), &rim);
            let open = open_edges(&welded);
            let a = e.period.half_size;
            let seam = rim_mirror_distance(&rim, &pos, &planes);
            let why = "reflected copies meet on the mirrors of arcs 1/3/5: gap = 2 × rim distance from the mirror, / a";
            check(out, panel, "cube_cell_seam_gap", 2.0 * seam / a, 0.0, why);
            let overlap = [0, 2, 4].map(|k| sides.drawn[k]).into_iter().fold(0.0, f64::max) / a;
            let why = "edge-point drawing: no copy reaches past a mirror into its neighbour (depth / a)";
            check(out, panel, "cube_cell_overlap", overlap, 0.0, why);
            let dual = [0, 2, 4].map(|k| sides.dual[k]).into_iter().fold(0.0, f64::max) / a;
            let why = "dual cells: copies overlap by the face points X*(T) beyond the mirrors (depth / a)";
            check(out, panel, "dual_cell_cube_cell_overlap", dual, sides.face_points_beyond_mirrors / a, why);
            check(
                out,
                panel,
                "cube_cell_open_edges",
                open.len() as f64,
                (group.len() * free) as f64,
                "48 copies closed along the mirrors of arcs 1/3/5: open only on arcs 2 and 4",
            );
            cell = Some(Mesh::new(cell_p, welded));
        }
    }
    let cell = cell.ok_or_else(|| KindError("no patch".into()))?;
    let scene = Scene { colour: SURFACE, ..Scene::new(&cell) };
    let camera = Camera::orbit(&cell.positions, -35.0, 25.0, 3.9, 30.0);
    panels.push(Panel { image: draw_scene(&scene, &camera, &options(p.size)), caption: "48 × 105".into() });
    let title = "Fig. 5.10: O,C-TO patches and cube cell";
    Ok(compose(&panels, 4, Some(title), None, BACKGROUND))
}

// ── Figure 5.8 ──

/// Samples per contour arc of Figure 5.8.
const ARC_SAMPLES: usize = 48;

/// Figure 5.8.
pub(super) fn octo_contour_and_patch(p: &OctoRoot, out: &mut PointOutput) -> Result<Image, KindError> {
    const CONTOUR: [f32; 3] = [0.75, 0.1, 0.1];
    let family = OctoFamily { t0: p.octo_t0, t1: p.octo_t1 };
    let triangles = OCTO_TRIANGLES[OCTO_TRIANGLES.len() - 1];
    let setup = OctoSetup::new(p.octo_l1, Branch::Plus, triangles, p.octo_steps)?;
    let e = solve_octo_root(&setup, family, ROOT_TOLERANCE)?.evaluation;
    let arcs = &e.contour.arcs;
    check(out, 0, "contour_closing_residual", e.contour.closing_residual(), 0.0, "Alg. 144 (1): Γ closes");
    let mesh = &e.patch.mesh;
    let on_contour = (0..e.image.len())
        .filter(|&v| mesh.is_boundary_vertex(v))
        .map(|v| arcs.iter().map(|a| a.distance_from_circle_plane(e.image[v])).fold(f64::INFINITY, f64::min))
        .fold(0.0, f64::max);
    check(out, 0, "boundary_on_contour", on_contour, 0.0, "Thm 141: the vertices of ∂M lie on Γ");
    let c = e.image.iter().fold(DVec4::ZERO, |acc, x| acc + *x).normalize();
    let sigma = Stereographic::new(c);
    let curves: Vec<Vec<DVec3>> = arcs
        .iter()
        .map(|a| (0..=ARC_SAMPLES).map(|i| sigma.project(a.point(a.length * i as f64 / ARC_SAMPLES as f64))).collect())
        .collect();
    let circle = curves.iter().map(|c| circle_deviation(c)).fold(0.0, f64::max);
    check(out, 0, "projected_arc_circle_deviation", circle, 0.0, "stereographic projection maps circles to circles");
    check(out, 1, "max_angle_error", e.max_angle_error(), 0.0, "Thm 141 (1): conjugate corner angles = contour's");
    check(out, 1, "max_plane_spread", e.period.max_plane_spread, 0.0, "Thm 141 (3): planar symmetry arcs");
    check(out, 1, "period_at_root", e.period.period, 0.0, "Alg. 144 (5): Brent root of the period in τ");
    let sphere = Mesh::new(e.image.iter().map(|x| sigma.project(*x)).collect(), mesh.faces().to_vec());
    let lines: Vec<Polyline> =
        curves.into_iter().map(|pts| Polyline { width: 2.5, ..Polyline::new(pts, CONTOUR) }).collect();
    let scene = Scene { colour: SURFACE, ..Scene::new(&sphere) }.curves(&lines).wireframe(Wireframe::default());
    let left = Panel {
        image: draw_scene(&scene, &facing(&sphere), &options(p.size)),
        caption: "Γ ⊂ S^3, projected".into(),
    };
    let (pos, faces) = octo_patch_mesh(&e)?;
    fold_checks(out, 1, &e, &pos, &faces, &ALL_PLANES)?;
    let patch = Mesh::new(pos.clone(), faces.clone());
    let graph = medial_lines(&e, &pos, &faces, &open_edges(&faces));
    let scene = Scene { colour: SURFACE, ..Scene::new(&patch) }.curves(&graph);
    let right = Panel {
        image: draw_scene(&scene, &facing(&patch), &options(p.size)),
        caption: format!("M^* ⊂ ℝ^3, t^* = {:.4}", e.t),
    };
    let title = format!("Fig. 5.8: O,C-TO contour and CMC patch, {triangles} triangles");
    Ok(compose(&[left, right], 2, Some(&title), None, BACKGROUND))
}

// ── Figure 5.11 ──

/// (branch, l1) of the panels of Figure 5.11: from the branch − end through the minimal surface
/// (between the middle two) to the branch + end.
const FAMILY: [(Branch, f64); 6] = [
    (Branch::Minus, 0.3),
    (Branch::Minus, 0.1),
    (Branch::Minus, 0.03),
    (Branch::Plus, 0.03),
    (Branch::Plus, 0.1),
    (Branch::Plus, 0.3),
];

/// (branch, l1, t*, H·a) of the `octo_period` kind at 31 triangles, 5 steps, t ∈ [0.05, 0.35]
/// (results/baselines/ci_octo_period_root/root.csv, points 0–3).
const FAMILY_ROOTS_31: [(Branch, f64, f64, f64); 4] = [
    (Branch::Plus, 0.03, 0.2047281242069831, 0.05008122579311325),
    (Branch::Plus, 0.3, 0.10906144894837178, 0.46694571415444813),
    (Branch::Minus, 0.03, 0.22127702044522868, -0.05068872920278802),
    (Branch::Minus, 0.3, 0.2518814140291571, -0.5166585344140017),
];

/// Schoen's minimal O,C-TO: t = l2/l1 ≈ 0.208 and cube half-size a ≈ 1.634 l1 (K. Brakke's
/// octoadj data, as in experiments/octo_period/family.toml).
const MINIMAL_T: f64 = 0.208;
const MINIMAL_A_OVER_L1: f64 = 1.634;

/// Figure 5.11.
pub(super) fn octo_family(p: &OctoBranches, out: &mut PointOutput) -> Result<Image, KindError> {
    let family = OctoFamily { t0: p.octo_t0, t1: p.octo_t1 };
    let baseline = p.keyframe_triangles == 31 && p.octo_steps == 5 && family == (OctoFamily { t0: 0.05, t1: 0.35 });
    let mut cells = Vec::new();
    for (panel, &(branch, l1)) in FAMILY.iter().enumerate() {
        let setup = OctoSetup::new(l1, branch, p.keyframe_triangles, p.octo_steps)?;
        let e = solve_octo_root(&setup, family, ROOT_TOLERANCE)?.evaluation;
        let (a, h_a) = (e.period.half_size, branch.sign() * e.period.half_size);
        check(out, panel, "period_at_root", e.period.period, 0.0, "Alg. 144 (5): Brent root of the period in τ");
        check(out, panel, "max_plane_spread", e.period.max_plane_spread, 0.0, "Thm 141 (3): planar symmetry arcs");
        if l1 == 0.03 {
            check(out, panel, "t_star_minimal", e.t, MINIMAL_T, "minimal O,C-TO t ≈ 0.208 (Brakke's octoadj)");
            check(out, panel, "a_over_l1_minimal", a / l1, MINIMAL_A_OVER_L1, "minimal O,C-TO a ≈ 1.634 l1 (octoadj)");
        }
        if let Some(&(_, _, t, h)) = FAMILY_ROOTS_31.iter().find(|r| baseline && r.0 == branch && r.1 == l1) {
            let source = "octo_period kind: ci_octo_period_root baseline";
            check(out, panel, "t_star", e.t, t, source);
            check(out, panel, "signed_h_a", h_a, h, source);
        }
        let (pos, faces) = octo_patch_mesh(&e)?;
        fold_checks(out, panel, &e, &pos, &faces, &ALL_PLANES)?;
        let normals = [e.planes[0].normal, e.planes[2].normal, e.planes[4].normal];
        let group = reflection_group(&normals, 48)?;
        let (cell_p, cell_f) = reflect_patch(&pos, &faces, e.period.centre, &group);
        let cell_f = weld(&cell_p, &cell_f, pos.len(), &open_edges(&faces));
        let unit: Vec<DVec3> = cell_p.iter().map(|x| (*x - e.period.centre) / a).collect();
        let cube = cube_edges(DVec3::ZERO, 1.0, e.planes[3].normal, &group);
        cells.push((Mesh::new(unit, cell_f), cube, format!("l_1 = {l1}: H·a = {h_a:+.3}")));
    }
    // One camera for all: every cell is rescaled to the unit cube, so the handles compare.
    let all: Vec<DVec3> = cells.iter().flat_map(|(m, _, _)| m.positions.iter().copied()).collect();
    let camera = Camera::orbit(&all, -35.0, 25.0, 3.9, 30.0);
    let panels: Vec<Panel> = cells
        .iter()
        .map(|(m, cube, caption)| {
            let scene = Scene { colour: SURFACE, ..Scene::new(m) }.curves(cube);
            Panel { image: draw_scene(&scene, &camera, &options(p.size)), caption: caption.clone() }
        })
        .collect();
    let title = format!("Fig. 5.11: CMC O,C-TO family, {} triangles", p.keyframe_triangles);
    Ok(compose(&panels, 3, Some(&title), None, BACKGROUND))
}

/// Periods of table 1 at 31 triangles (τ = 0, 0.5, 1; l1 = 0.3, branch +, t ∈ [0.05, 0.3], 10
/// steps) from the `octo_period` kind (results/baselines/ci_octo_period/period.csv, points 3–5).
const TABLE1_PERIODS_31: [f64; 3] = [-0.07101212304478388, 0.07136386961799457, 0.19308021834110967];

/// Figure 5.9.
pub(super) fn octo_keyframes(p: &OctoKeyframes, out: &mut PointOutput) -> Result<Image, KindError> {
    let family = OctoFamily { t0: 0.05, t1: 0.3 };
    let setup = OctoSetup::new(0.3, Branch::Plus, p.keyframe_triangles, 10)?;
    let mut panels = Vec::new();
    for (panel, tau) in [0.0, 0.5, 1.0].into_iter().enumerate() {
        let e = family.evaluate(&setup, tau)?;
        check(out, panel, "max_plane_spread", e.period.max_plane_spread, 0.0, "Thm 141 (3): planar symmetry arcs");
        if p.keyframe_triangles == 31 {
            check(
                out,
                panel,
                "period",
                e.period.period,
                TABLE1_PERIODS_31[panel],
                "octo_period kind: ci_octo_period baseline",
            );
        }
        let (pos, faces) = octo_patch_mesh(&e)?;
        // Off the root the planes of arcs 2 and 4 are not the cube's faces: the mirrors only.
        fold_checks(out, panel, &e, &pos, &faces, &MIRRORS)?;
        let normals = [e.planes[0].normal, e.planes[2].normal, e.planes[4].normal];
        let group = reflection_group(&normals, 48)?;
        let (cell_p, cell_f) = reflect_patch(&pos, &faces, e.period.centre, &group);
        let cell_f = weld(&cell_p, &cell_f, pos.len(), &open_edges(&faces));
        let cell = Mesh::new(cell_p, cell_f);
        let cube = cube_edges(e.period.centre, e.period.half_size, e.planes[3].normal, &group);
        let scene = Scene { colour: SURFACE, ..Scene::new(&cell) }.curves(&cube);
        let mut all = cell.positions.clone();
        all.extend(cube.iter().flat_map(|l| l.points.iter().copied()));
        let camera = Camera::orbit(&all, -35.0, 25.0, 3.9, 30.0);
        panels.push(Panel {
            image: draw_scene(&scene, &camera, &options(p.size)),
            caption: format!("τ = {tau}: {:+.4}", e.period.period),
        });
    }
    let title = format!("Fig. 5.9: period problem, {} triangles", p.keyframe_triangles);
    Ok(compose(&panels, 3, Some(&title), None, BACKGROUND))
}

/// The 12 edges of the cube with centre `c`, half-size `a` and face normals the images g·n of
/// `n` (the outer plane's normal) under `group`.
fn cube_edges(c: DVec3, a: f64, n: DVec3, group: &[DMat3]) -> Vec<Polyline> {
    let mut axes: Vec<DVec3> = Vec::new();
    for g in group {
        let d = *g * n;
        if !axes.iter().any(|u| u.cross(d).length() < 1e-9) {
            axes.push(d);
        }
    }
    let mut lines = Vec::new();
    for i in 0..axes.len().min(3) {
        let (u, v, w) = (axes[i], axes[(i + 1) % 3], axes[(i + 2) % 3]);
        for (s, t) in [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)] {
            let mid = c + a * (s * v + t * w);
            lines.push(Polyline::new(vec![mid - a * u, mid + a * u], [0.75, 0.1, 0.1]));
        }
    }
    lines
}

/// Distances beyond the five arc planes (per plane) of the edge-point drawing, the dual cells and
/// the face points X*(T), from [`fold_checks`].
struct SideDistances {
    drawn: Vec<f64>,
    dual: Vec<f64>,
    face_points_beyond_mirrors: f64,
}

/// All five arc planes (a period-free patch lies inside each).
const ALL_PLANES: [usize; 5] = [0, 1, 2, 3, 4];

/// The mirror planes of the cube cell (arcs 1, 3, 5).
const MIRRORS: [usize; 3] = [0, 2, 4];

/// Rows for the folds of the conjugate at the rim and inside. The dual graph: the reversed dual
/// edges read back from the conjugate points, against the edges whose cot weight is negative on
/// M_{n+1} (the image of the last harmonic map; its domain M_n is within the iteration's last step
/// of it). The drawings: rim points X*(m_e) with a neighbour beyond their arc plane and the largest
/// distance beyond the arc planes (over a), of the edge-point drawing `pos`/`faces` (both 0)
/// and of the dual cells (folded exactly where X*(T) lies beyond a plane), against the arc planes
/// `which` (0-based arcs; the distances are returned for these, in this order).
fn fold_checks(
    out: &mut PointOutput,
    panel: usize,
    e: &OctoEvaluation,
    pos: &[DVec3],
    faces: &[[usize; 3]],
    which: &[usize],
) -> Result<SideDistances, KindError> {
    let mesh = &e.patch.mesh;
    let realised = e.conjugate.realised_weights(mesh, &e.image);
    let cot = domain_weights(mesh, &e.image)?;
    let negative = |w: &[f64], rim: bool| {
        (0..mesh.edge_count()).filter(|&k| mesh.is_boundary_edge(k) == rim && w[k] < 0.0).count()
    };
    let source = "Def. 135: w = cot sum < 0 at obtuse angles of M_{n+1}";
    check(out, panel, "rim_edges_reversed", negative(&realised, true) as f64, negative(&cot, true) as f64, source);
    check(
        out,
        panel,
        "interior_edges_reversed",
        negative(&realised, false) as f64,
        negative(&cot, false) as f64,
        source,
    );
    let a = e.period.half_size;
    let max = |v: &[f64]| v.iter().copied().fold(0.0, f64::max);
    let planes: Vec<_> = which.iter().map(|&k| e.planes[k]).collect();
    let drawn = plane_sides(pos, faces, &planes, ON_PLANE);
    let (dp, df) = conjugate_patch_mesh(&e.patch, &e.conjugate, &e.planes);
    let dual = plane_sides(&dp, &df, &planes, ON_PLANE);
    let face_points = plane_sides(&e.conjugate.face_points, &[], &planes, ON_PLANE).beyond;
    let why = "edge-point drawing: no rim point X*(m_e) has a neighbour beyond its arc plane";
    check(out, panel, "rim_folds", drawn.rim_folds as f64, 0.0, why);
    let why =
        "edge-point drawing inside the arc half-spaces (all five at the root, mirrors off it; distance beyond / a)";
    check(out, panel, "beyond_planes", max(&drawn.beyond) / a, 0.0, why);
    let why = "dual cells: the rim points whose face point X*(T) is reversed (rim_edges_reversed)";
    check(out, panel, "dual_cell_rim_folds", dual.rim_folds as f64, negative(&realised, true) as f64, why);
    let why = "dual cells reach beyond the planes exactly as far as the face points X*(T) (/ a)";
    check(out, panel, "dual_cell_beyond_planes", max(&dual.beyond) / a, max(&face_points) / a, why);
    let mirror = |k: &usize| MIRRORS.contains(&which[*k]);
    let face_points_beyond_mirrors = (0..which.len()).filter(mirror).map(|k| face_points[k]).fold(0.0, f64::max);
    Ok(SideDistances { drawn: drawn.beyond, dual: dual.beyond, face_points_beyond_mirrors })
}

/// Largest distance of a rim vertex lying in a mirror plane (arcs 1, 3, 5) from that plane.
fn rim_mirror_distance(rim: &[[usize; 2]], pos: &[DVec3], planes: &[(DVec3, f64)]) -> f64 {
    rim.iter()
        .flatten()
        .flat_map(|&v| [0, 2, 4].map(|k| (pos[v].dot(planes[k].0) - planes[k].1).abs()))
        .filter(|&d| d < ON_PLANE)
        .fold(0.0, f64::max)
}

/// Distance of x from its nearest plane, or (corner point) from its second nearest.
fn plane_distance(x: DVec3, planes: &[(DVec3, f64)], corner: bool) -> f64 {
    let mut d: Vec<f64> = planes.iter().map(|(n, h)| (x.dot(*n) - h).abs()).collect();
    d.sort_by(f64::total_cmp);
    d[usize::from(corner)]
}

/// Number of rim edges with both ends in one of the planes `which`.
fn rim_edges_on(rim: &[[usize; 2]], pos: &[DVec3], planes: &[(DVec3, f64)], which: &[usize]) -> usize {
    let on = |v: usize, k: usize| (pos[v].dot(planes[k].0) - planes[k].1).abs() < ON_PLANE;
    rim.iter().filter(|&&[a, b]| which.iter().any(|&k| on(a, k) && on(b, k))).count()
}

/// The faces of the reflected cell with coincident rim vertices (closer than 1e-9 ·
/// diameter) identified, copies of `per_copy` patch vertices each.
fn weld(pos: &[DVec3], faces: &[[usize; 3]], per_copy: usize, rim: &[[usize; 2]]) -> Vec<[usize; 3]> {
    let mut rim_vertices: Vec<usize> = rim.iter().flatten().copied().collect();
    rim_vertices.sort_unstable();
    rim_vertices.dedup();
    let (lo, hi) = pos
        .iter()
        .fold((DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)), |(l, h), &q| (l.min(q), h.max(q)));
    let tol = ON_PLANE * (hi - lo).length();
    let copies = pos.len() / per_copy;
    let candidates: Vec<usize> =
        (0..copies).flat_map(|c| rim_vertices.iter().map(move |&v| c * per_copy + v)).collect();
    let mut rep: Vec<usize> = (0..pos.len()).collect();
    for (i, &a) in candidates.iter().enumerate() {
        if let Some(&b) = candidates[..i].iter().find(|&&b| rep[b] == b && (pos[a] - pos[b]).length() < tol) {
            rep[a] = b;
        }
    }
    faces.iter().map(|f| f.map(|v| rep[v])).collect()
}

/// The edges of the medial triangles (X*(m_ab), X*(m_bc), X*(m_ca)), the first faces of the
/// edge-point drawing, one per domain triangle, and the rim, as polylines.
fn medial_lines(e: &OctoEvaluation, pos: &[DVec3], faces: &[[usize; 3]], rim: &[[usize; 2]]) -> Vec<Polyline> {
    const INK: [f32; 3] = [0.15, 0.15, 0.2];
    let medial = &faces[..e.patch.mesh.face_count()];
    let mut lines: Vec<Polyline> = medial
        .iter()
        .flat_map(|f| (0..3).map(move |i| vec![pos[f[i]], pos[f[(i + 1) % 3]]]))
        .map(|pts| Polyline { width: 1.0, ..Polyline::new(pts, INK) })
        .collect();
    lines.extend(rim.iter().map(|&[a, b]| Polyline { width: 1.5, ..Polyline::new(vec![pos[a], pos[b]], INK) }));
    lines
}

/// One contour corner of a drawn patch: the rim's angle at the corner point against the
/// dihedral angle of the corner's two arc planes, and how far the corner point reaches.
#[derive(Debug, Clone, Copy)]
struct CornerWedge {
    /// Angle at the corner point K between the rim edges K → m_in and K → m_out.
    drawn: f64,
    /// Interior angle of the wedge of the two arc planes through K (the side of the patch).
    dihedral: f64,
    /// max(|K − m|/|m − m'|) over the two rim neighbours m of K, m' the next rim point.
    reach: f64,
}

/// The corner wedges of the edge-point drawing `pos` with rim `rim`: the corner points follow
/// the edge points, one per contour corner v (label Corner(k), between the planes of arcs k and
/// k + 1, 0-based k − 1 and k) in the order of v.
fn corner_wedges(e: &OctoEvaluation, pos: &[DVec3], rim: &[[usize; 2]]) -> Vec<CornerWedge> {
    let ne = e.patch.mesh.edge_count();
    let n = e.planes.len();
    let mean = pos.iter().fold(DVec3::ZERO, |a, &b| a + b) / pos.len() as f64;
    let next = |v: usize, not: usize| {
        rim.iter().find_map(|&[a, b]| match (a == v, b == v) {
            (true, _) if b != not => Some(b),
            (_, true) if a != not => Some(a),
            _ => None,
        })
    };
    let inward = |j: usize| {
        let p = &e.planes[j];
        p.normal * (mean.dot(p.normal) - p.height).signum()
    };
    let corners = e.patch.labels.iter().filter_map(|l| if let BoundaryLabel::Corner(k) = l { Some(*k) } else { None });
    corners
        .enumerate()
        .filter_map(|(i, k)| {
            let c = ne + i;
            let (na, nb) = (inward((k + n - 1) % n), inward(k));
            let m_in = next(c, usize::MAX)?;
            let m_out = next(c, m_in)?;
            let (u, v) = (pos[m_in] - pos[c], pos[m_out] - pos[c]);
            let reach = |m: usize| (pos[m] - pos[c]).length() / (pos[next(m, c).unwrap_or(m)] - pos[m]).length();
            Some(CornerWedge {
                drawn: u.angle_between(v),
                dihedral: std::f64::consts::PI - na.angle_between(nb),
                reach: reach(m_in).max(reach(m_out)),
            })
        })
        .collect()
}

//!
//! The discrete Plateau solution M_{n+1} on the quadrilateral P1 = 1 → Q1 = j → P2 = e^{iπ/3} →
//! Q2 = j·e^{iπ/3} (`lawson_grid`² squares, `lawson_steps` Pinkall–Polthier steps in S³, §5.3) is
//! reflected by the half-turns about its four great-circle arcs (Remark 126; R_C(x) = (P v P̄)·x·v̄,
//! derived in `geom::s3`'s reflection module) to the closed surface, the copies welded at their
//! common boundary vertices, and stereographically projected from j·e^{iπ/6}; the red curves are
//! the images of the four arcs, the symmetry great circles of the caption. Right: the conjugate
//! (Thm 137) as its dual cells (Remark 138) copied by the reflections in its arc planes (Def.
//! 140): arcs 1, 2 = 4 and 3 lie in vertical planes at 60° around an equilateral triangle, which
//! generate the hexagonal grid; 24 copies (the hexagon of side 2), rims in black.
//!
//! Checked (`data`, panel 0 = ξ₂,₂, panel 1 = CMC): the number of quadrilaterals (group order)
//! against 2(m+1)(k+1) = 18 — the caption's count, which the derivation confirms; χ of the welded
//! mesh against 2 − 2mk = −6, i.e. genus 4 (Lawson: ξ_{m,k} has genus mk; not −2 / genus 2); the
//! closed mesh's area against 18 × the piece's (identity of isometric copies); the balancing
//! residual (5.7) of the reflected harmonic map at every vertex, former boundary and corner
//! vertices included (Remark 126: along an arc the normal parts cancel between the two copies, at a
//! corner the 3-fold rotation sums them to zero); the corner angle sums against π/3 (60°, the
//! caption) with their observed order from grid/2 (chords: O(h²)); 36 symmetry arcs on 9 great
//! circles; circles stay circles under σ. Right: plane spread (Thm 141 (3)), the 120° normals and
//! the coplanarity of arcs 2 and 4, the conjugate corner angles (Thm 141 (1)), H = 1 (Lemma 117)
//! from the flux formula ∮ν = 2H∫N (`geom::conjugation::flux_mean_curvature`, boundary data
//! only) with its observed order, the rim lengths against π/2 (Remark 142), and the 24 tiles.

use std::f64::consts::PI;

use glam::{DMat3, DMat4, DVec3, DVec4};

use geom::conjugation::{
    arc_planes, conjugate_corner_angles, conjugate_patch_mesh, conjugate_s3, copy_patch, flux_mean_curvature,
    mirror_tiles, quadrilateral_polygon_mesh, ArcPlane, BoundaryLabel, ContourPatch, SphericalConjugate,
};
use geom::geometry::IntrinsicGeometry;
use geom::harmonic::{balancing_residuals_s3, domain_weights, pinkall_polthier_s3, HarmonicOptions};
use geom::s3::{half_turn_group, lawson_quadrilateral, reflect_patch_s3, HalfTurnGroup, SphericalContour};

use super::common::{check, circle_deviation, open_edges, options, panel_size, Stereographic, BACKGROUND, SURFACE};
use polycmc_engine::kind::{in_range, KindError, PointOutput, Rejection};
use polycmc_engine::params;
use polycmc_render::{compose, draw_scene, Camera, Image, Mesh, Panel, Polyline, Scene};

params! {
    /// Parameters of Fig. 5.5.
    pub struct LawsonPatch {
        /// Panel width and height in pixels.
        size: u32 = 920,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Squares per side of the Lawson quadrilateral's grid (even, the order uses grid/2).
        lawson_grid: usize = 16,
        /// Harmonic-map steps of the Lawson Plateau solution.
        lawson_steps: usize = 10,
    }
}

impl LawsonPatch {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        in_range("lawson_grid", self.lawson_grid, 4..=48)?;
        if !self.lawson_grid.is_multiple_of(2) {
            return Err(Rejection::new("lawson_grid", "must be even (the order is measured against grid/2)"));
        }
        in_range("lawson_steps", self.lawson_steps, 1..=50)
    }
}

/// Lawson's ξ_{m,k} with m = k = 2: angles π/3 at every corner (geom::s3 reflection module doc).
const LAWSON_MK: (usize, usize) = (2, 2);

/// Samples per symmetry arc drawn in Figure 5.5.
const LAWSON_ARC_SAMPLES: usize = 24;

/// Weld tolerance in ℝ⁴ for the reflected copies of the ξ₂,₂ patch: boundary vertices of
/// neighbouring copies coincide to rounding (they lie on the fixed great circle), distinct ones
/// are ≥ one edge (≥ 0.05 here) apart.
const LAWSON_WELD: f64 = 1e-10;

/// The discrete Plateau solution on the Lawson quadrilateral (Pinkall–Polthier in S³) and its
/// conjugate (Thm 137) with the arc planes (Thm 141 (3)).
struct LawsonPiece {
    patch: ContourPatch,
    domain: Vec<DVec4>,
    image: Vec<DVec4>,
    conjugate: SphericalConjugate,
    planes: Vec<ArcPlane>,
}

fn lawson_piece(grid: usize, steps: usize) -> Result<LawsonPiece, KindError> {
    let patch = ContourPatch::place(&quadrilateral_polygon_mesh(grid)?, &lawson_quadrilateral()?)?;
    let pp = pinkall_polthier_s3(&patch.mesh, &patch.constraints, &patch.positions, steps, HarmonicOptions::default())?;
    let conjugate = conjugate_s3(&patch.mesh, &pp.weights, &pp.image)?;
    let planes = arc_planes(&patch, &conjugate)?;
    Ok(LawsonPiece { patch, domain: pp.domain, image: pp.image, conjugate, planes })
}

/// max over the four corners of |angle sum of M_{n+1} at the corner (ℝ⁴ triangle angles,
/// Def. 119) − π/3|.
fn lawson_corner_angle_error(piece: &LawsonPiece) -> Result<f64, KindError> {
    let sums = IntrinsicGeometry::from_positions(&piece.patch.mesh, &piece.image)?.vertex_angle_sums(&piece.patch.mesh);
    Ok((0..piece.image.len())
        .filter(|&v| matches!(piece.patch.labels[v], BoundaryLabel::Corner(_)))
        .map(|v| (sums[v] - std::f64::consts::FRAC_PI_3).abs())
        .fold(0.0, f64::max))
}

/// The distinct images g(arc) of the contour arcs (by midpoint) and the number of distinct great
/// circles they lie on (by the projector onto their 2-plane).
fn lawson_symmetry_arcs(contour: &SphericalContour, group: &HalfTurnGroup) -> (Vec<Vec<DVec4>>, usize) {
    let mut arcs: Vec<Vec<DVec4>> = Vec::new();
    let mut circles: Vec<DMat4> = Vec::new();
    for g in &group.elements {
        for arc in &contour.arcs {
            let pts: Vec<DVec4> = (0..=LAWSON_ARC_SAMPLES)
                .map(|i| *g * arc.point(arc.length * i as f64 / LAWSON_ARC_SAMPLES as f64))
                .collect();
            let mid = pts[LAWSON_ARC_SAMPLES / 2];
            if arcs.iter().any(|a| (a[LAWSON_ARC_SAMPLES / 2] - mid).length() < 1e-9) {
                continue;
            }
            let (a, b) = (pts[0], (mid - mid.dot(pts[0]) * pts[0]).normalize());
            let outer = |e: DVec4| DMat4::from_cols(e * e.x, e * e.y, e * e.z, e * e.w);
            let projector = outer(a) + outer(b);
            if !circles.iter().any(|c| c.abs_diff_eq(projector, 1e-9)) {
                circles.push(projector);
            }
            arcs.push(pts);
        }
    }
    (arcs, circles.len())
}

/// The vertical line (as a point) where the mirrors ⟨x, a.normal⟩ = a.height and b meet, in the
/// plane through the origin normal to `axis`.
fn mirror_meet(a: &ArcPlane, b: &ArcPlane, axis: DVec3) -> DVec3 {
    DMat3::from_cols(a.normal, b.normal, axis).transpose().inverse() * DVec3::new(a.height, b.height, 0.0)
}

/// Figure 5.5.
pub(super) fn lawson_surface(p: &LawsonPatch, out: &mut PointOutput) -> Result<Image, KindError> {
    const LINES: [f32; 3] = [0.75, 0.1, 0.1];
    const INK: [f32; 3] = [0.15, 0.15, 0.2];
    let (m, k) = LAWSON_MK;
    let contour = lawson_quadrilateral()?;
    let fine = lawson_piece(p.lawson_grid, p.lawson_steps)?;
    let coarse = lawson_piece(p.lawson_grid / 2, p.lawson_steps)?;

    // Panel 0: ξ₂,₂ in S³ from 18 half-turn copies (Remark 126).
    let group = half_turn_group(&contour.arcs, 100)?;
    let lawson = "Lawson's ξ_{m,k}: 2(m+1)(k+1) quadrilaterals (geom::s3 reflection doc); caption: 18";
    check(out, 0, "fundamental_pieces", group.elements.len() as f64, (2 * (m + 1) * (k + 1)) as f64, lawson);
    let closed = reflect_patch_s3(&fine.patch.mesh, &fine.image, &group, LAWSON_WELD)?;
    check(out, 0, "weld_gap", closed.weld_gap, 0.0, "the copies' boundary vertices lie on the fixed great circles");
    check(out, 0, "open_edges", closed.mesh.boundary_loops().len() as f64, 0.0, "ξ₂,₂ is closed");
    let chi = closed.mesh.euler_characteristic() as f64;
    check(out, 0, "euler_characteristic", chi, 2.0 - 2.0 * (m * k) as f64, "χ = 2 − 2mk: genus mk = 4 (Lawson)");
    let area_closed = IntrinsicGeometry::from_positions(&closed.mesh, &closed.positions)?.total_area();
    let area_piece = IntrinsicGeometry::from_positions(&fine.patch.mesh, &fine.image)?.total_area();
    let copies = group.elements.len() as f64;
    check(out, 0, "area", area_closed, copies * area_piece, "18 × the fundamental piece (isometric copies, eq. 5.3)");
    let domain = closed.carry(&group, &fine.domain);
    let weights = domain_weights(&closed.mesh, &domain)?;
    let balance = balancing_residuals_s3(&closed.mesh, &weights, &closed.positions);
    let balance = balance.iter().map(|r| r.length()).fold(0.0, f64::max);
    check(out, 0, "closed_balancing_residual", balance, 0.0, "Remark 126: (5.7) holds at the welded boundary vertices");
    let (e_fine, e_coarse) = (lawson_corner_angle_error(&fine)?, lawson_corner_angle_error(&coarse)?);
    check(out, 0, "corner_angle_error", e_fine, 0.0, "caption: 60° angles (angle sum of M_{n+1} at the corners)");
    check(out, 0, "corner_angle_order", (e_coarse / e_fine).log2(), 2.0, "chords of the arcs: O(h²) (grid n/2 → n)");
    let (arcs, circles) = lawson_symmetry_arcs(&contour, &group);
    check(out, 0, "symmetry_arcs", arcs.len() as f64, 36.0, "every P–Q pair: 6 × 6 arcs of length π/2");
    check(out, 0, "symmetry_great_circles", circles as f64, 9.0, "36 arcs, 4 per great circle (P, Q, −P, −Q)");
    // Projection from the point of C2 = {z₁ = 0} midway between two Q's, j·e^{iπ/6}: C2 becomes a
    // line (the y axis) and C1 the unit circle around it. This pole is at distance π/6 from
    // ξ₂,₂, the largest distance any point of S³ has (a 40 000-point search found no farther
    // one): the surface fills S³ evenly, so every projection shows an outer shell.
    let pole = DVec4::new(0.0, (PI / 6.0).cos(), -(PI / 6.0).sin(), 0.0);
    let sigma = Stereographic::new(-pole);
    let lines: Vec<Vec<DVec3>> = arcs.iter().map(|a| a.iter().map(|x| sigma.project(*x)).collect()).collect();
    let circle = lines.iter().map(|c| circle_deviation(c)).fold(0.0, f64::max);
    check(out, 0, "projected_arc_circle_deviation", circle, 0.0, "stereographic projection maps circles to circles");
    let surface = Mesh::new(closed.positions.iter().map(|x| sigma.project(*x)).collect(), closed.mesh.faces().to_vec());
    let curves: Vec<Polyline> =
        lines.into_iter().map(|pts| Polyline { width: 1.5, ..Polyline::new(pts, LINES) }).collect();
    let scene = Scene { colour: SURFACE, ..Scene::new(&surface) }.curves(&curves);
    // Oblique view of the 3-fold axis (the image of C2 is the y axis): two tunnels in front.
    let camera = Camera::orbit(&surface.positions, 30.0, 45.0, 3.6, 30.0);
    let left = Panel {
        image: draw_scene(&scene, &camera, &options(p.size)),
        caption: format!("ξ_{{2,2}}: {} pieces", group.elements.len()),
    };

    // Panel 1: the conjugate CMC patch (Thm 137) reflected on the hexagonal grid.
    let pl = &fine.planes;
    check(
        out,
        1,
        "max_plane_spread",
        pl.iter().map(|q| q.spread).fold(0.0, f64::max),
        0.0,
        "Thm 141 (3): planar symmetry arcs",
    );
    let hexagonal = [(0, 1), (1, 2), (2, 0)]
        .iter()
        .map(|&(i, j)| (pl[i].normal.angle_between(pl[j].normal) - 2.0 * PI / 3.0).abs())
        .fold(0.0, f64::max);
    check(
        out,
        1,
        "mirror_normal_angle_error",
        hexagonal,
        0.0,
        "Remark 115: mirrors of arcs 1, 2, 3 at 60° (normals at 120°)",
    );
    let coplanar = (pl[1].normal - pl[3].normal).length() + (pl[1].height - pl[3].height).abs();
    check(out, 1, "arcs_2_4_coplanar", coplanar, 0.0, "arcs 2 and 4 have one Lie direction and mirror the same plane");
    let angles = conjugate_corner_angles(&fine.patch, &fine.conjugate, pl)?;
    let angle_error = angles.iter().map(|a| (a - PI / 3.0).abs().min((a - 2.0 * PI / 3.0).abs())).fold(0.0, f64::max);
    check(out, 1, "conjugate_corner_angle_error", angle_error, 0.0, "Thm 141 (1): the conjugate keeps the 60° angles");
    let (h_fine, h_coarse) = (
        flux_mean_curvature(&fine.patch, &fine.conjugate, pl)?,
        flux_mean_curvature(&coarse.patch, &coarse.conjugate, &coarse.planes)?,
    );
    check(out, 1, "flux_mean_curvature", h_fine.mean_curvature, 1.0, "Lemma 117: H = 1 (flux ∮ν = 2H∫N)");
    let order = ((h_coarse.mean_curvature - 1.0).abs() / (h_fine.mean_curvature - 1.0).abs()).log2();
    check(out, 1, "flux_mean_curvature_order", order, 2.0, "observed order of H − 1 (grid n/2 → n)");
    let lengths = h_fine.arc_lengths.iter().map(|l| (l - PI / 2.0).abs()).fold(0.0, f64::max);
    check(
        out,
        1,
        "arc_length_error",
        lengths,
        0.0,
        "Remark 142: conjugate arcs as long as the contour's (π/2) in the limit",
    );
    let axis = pl[0].normal.cross(pl[1].normal).normalize();
    let corners =
        [mirror_meet(&pl[0], &pl[1], axis), mirror_meet(&pl[1], &pl[2], axis), mirror_meet(&pl[2], &pl[0], axis)];
    let side = (corners[1] - corners[0]).length();
    let centroid = (corners[0] + corners[1] + corners[2]) / 3.0;
    let mirrors: Vec<(DVec3, f64)> = pl[..3].iter().map(|q| (q.normal, q.height)).collect();
    let tiles = mirror_tiles(&mirrors, centroid, corners[0], 1.6 * side, 200)?;
    check(
        out,
        1,
        "hexagon_tiles",
        tiles.len() as f64,
        24.0,
        "triangles of the hexagon of side 2 in the 60° mirror grid: 6·2²",
    );
    let (pos, faces) = conjugate_patch_mesh(&fine.patch, &fine.conjugate, pl);
    let rim = open_edges(&faces);
    let (cell_p, cell_f) = copy_patch(&pos, &faces, &tiles);
    // Frame with the mirror axis up and the hexagon's centre at the origin.
    let (e1, e3) = (pl[1].normal, axis);
    let e2 = e3.cross(e1);
    let frame = |x: DVec3| {
        let d = x - corners[0];
        DVec3::new(d.dot(e1), d.dot(e2), d.dot(e3))
    };
    let hexagon = Mesh::new(cell_p.iter().map(|&x| frame(x)).collect(), cell_f);
    let pos = &pos;
    let rims: Vec<Polyline> = tiles
        .iter()
        .flat_map(|g| rim.iter().map(move |&[a, b]| vec![frame(g.apply(pos[a])), frame(g.apply(pos[b]))]))
        .map(|pts| Polyline { width: 1.2, ..Polyline::new(pts, INK) })
        .collect();
    let scene = Scene { colour: SURFACE, ..Scene::new(&hexagon) }.curves(&rims);
    let camera = Camera::orbit(&hexagon.positions, -60.0, 35.0, 3.6, 30.0);
    let right = Panel {
        image: draw_scene(&scene, &camera, &options(p.size)),
        caption: format!("CMC: H = {:.4}", h_fine.mean_curvature),
    };
    let title = "Fig. 5.5: Lawson ξ_{2,2}";
    Ok(compose(&[left, right], 2, Some(title), None, BACKGROUND))
}

//! Figure 2.7 (thesis §2.3, Thm 42): the polyhedral Gauss–Bonnet theorem with the discrete
//! geodesic curvature of the boundary,
//!   Σ_{p ∈ Ω°} K(p) + Σ_{p ∈ Γ} (β/θ) K(p) + Σ_{p ∈ Γ} κ_g(p) = 2π χ(Ω),
//! on a polyhedral torus (R = 3, r = 1, 3n × n quads cut by diagonals), whose vertices are spherical outside
//! and hyperbolic inside: Ω is a geodesic heptagon (straightest sides, `geom::geodesics::
//! GeodesicPolygon`) around the vertex 60° up the tube from the outer equator, on the
//! spherical side (K > 0) up to the top circle; (a) its
//! corners inside faces (partial curvature only where a side passes a vertex), (b) its corners
//! snapped to mesh vertices (each corner carries the partial curvature (β/θ)K of Def. 41).
//! The vertices are coloured by their share of Ω's curvature: K(p) inside, (β/θ)K(p) on Γ, 0
//! outside (blue–white–red, with its key); Γ in crimson.
//!
//! `data` rows, per panel: `gauss_bonnet` (the three sums, against 2πχ(Ω) = 2π: Thm 42),
//! `complement` (the same for the complement, the reversed polygon's left side, against
//! 2π(χ(T²) − 1) = −2π), `interior_curvature` (Σ K over Ω's interior vertices against the same
//! sum recomputed here from the ambient corner angles, acos of the edge vectors' cosines),
//! `reshetnyak` (Σ K over Ω° + Σ_{p ∈ Γ} (π − β(p)), Reshetnyak's version used in the thesis'
//! proof, against 2π). (The reversed polygon's sides are shot from the other end and may pass a
//! vertex on its other side, so its corner angles are not those of Γ: the complement is a
//! domain of its own, not Γ's parts with the sign changed.)

use std::f64::consts::{PI, TAU};

use glam::DVec3;

use geom::geodesics::{FaceCharts, GeodesicPolygon, RegionCurvature, SurfacePoint};
use geom::surfaces::torus;
use geom::Surface;

use super::common::{check, line, marked_panel, nearest_vertex, panel_size, render_mesh, BACKGROUND, STRAIGHTEST};
use polycmc_engine::kind::{in_range, KindError, PointOutput, Rejection};
use polycmc_engine::params;
use polycmc_render::{compose, ColourMap, Image, Polyline, ScalarField, Scene, Values, Wireframe};

params! {
    /// Parameters of Fig. 2.7.
    pub struct GaussBonnet {
        /// Panel width and height in pixels.
        size: u32 = 900,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Geodesic radius of the heptagon's corners from its centre vertex.
        radius: f64 = 0.9,
        /// Tube segments n of the torus R = 3, r = 1 (3n segments around the axis).
        segments: usize = 12,
        /// Angle v of the heptagon's centre on the tube, from the outer equator (0°) to the top
        /// circle (90°): the vertex nearest (3 + cos v, 0, sin v).
        centre_deg: f64 = 60.0,
    }
}

impl GaussBonnet {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        if !(self.radius > 0.3 && self.radius <= 1.6) {
            return Err(Rejection::new("radius", "must lie in (0.3, 1.6] (a simple polygon on the torus)"));
        }
        in_range("segments", self.segments, 4..=64)?;
        if !(0.0..=180.0).contains(&self.centre_deg) {
            return Err(Rejection::new("centre_deg", "must lie in [0, 180]"));
        }
        Ok(())
    }
}

/// Corners of the heptagon.
const CORNERS: usize = 7;

/// Σ over `vertices` of 2π − Σ corner angles, from the ambient positions.
fn ambient_excess(surface: &Surface, vertices: &[usize]) -> f64 {
    let mut angle = vec![0.0; surface.positions.len()];
    for f in surface.mesh.faces() {
        for i in 0..3 {
            let [a, b, c] = [f[i], f[(i + 1) % 3], f[(i + 2) % 3]].map(|v| surface.positions[v]);
            angle[f[i]] += (b - a).normalize().dot((c - a).normalize()).clamp(-1.0, 1.0).acos();
        }
    }
    vertices.iter().map(|&v| TAU - angle[v]).sum()
}

/// Σ_{p ∈ Γ} (π − β(p)) over the polygon's face corners and mesh vertices.
fn reshetnyak_boundary(s: &FaceCharts, poly: &GeodesicPolygon) -> Result<f64, KindError> {
    let faces: f64 =
        poly.corners.iter().filter(|c| !matches!(c.point, SurfacePoint::Vertex(_))).map(|c| PI - c.beta).sum();
    let vertices: f64 = poly.curve_vertices(s)?.iter().map(|c| PI - c.beta).sum();
    Ok(faces + vertices)
}

/// One panel: the heptagon with corners in faces (`snap` false) or at vertices, its rows.
fn region_panel(
    p: &GaussBonnet,
    surface: &Surface,
    s: &FaceCharts,
    panel: usize,
    snap: bool,
    out: &mut PointOutput,
) -> Result<(polycmc_render::Panel, f64), KindError> {
    let v = p.centre_deg.to_radians();
    let centre = nearest_vertex(surface, DVec3::new(3.0 + v.cos(), 0.0, v.sin()));
    let corners = GeodesicPolygon::ring_corners(s, centre, p.radius, CORNERS, snap)?;
    let poly = GeodesicPolygon::through(s, &corners)?;
    let reversed: Vec<SurfacePoint> = corners.iter().rev().copied().collect();
    let back = GeodesicPolygon::through(s, &reversed)?;
    let region: RegionCurvature = poly.left_region(s)?;
    let complement = back.left_region(s)?;
    let total = region.total();
    check(out, panel, "gauss_bonnet", total, TAU, "Thm 42: 2πχ(Ω), Ω a disk");
    check(out, panel, "complement", complement.total(), -TAU, "Thm 42 on the complement: 2π(χ(T²) − 1)");
    let recomputed = ambient_excess(surface, &region.interior_vertices);
    check(out, panel, "interior_curvature", region.interior_curvature, recomputed, "Σ 2π − ambient corner angles");
    let reshetnyak = region.interior_curvature + reshetnyak_boundary(s, &poly)?;
    check(out, panel, "reshetnyak", reshetnyak, TAU, "Reshetnyak: Σ K(Ω°) + Σ_Γ (π − β) = 2π");
    let curve = poly.curve_vertices(s)?;

    // Colour: K inside, (β/θ)K on Γ, 0 outside.
    let mut share = vec![0.0; surface.positions.len()];
    for &v in &region.interior_vertices {
        share[v] = s.angle_excess(v);
    }
    for c in &curve {
        share[c.vertex] = c.beta / s.total_angle(c.vertex) * s.angle_excess(c.vertex);
    }
    let range = (0..surface.positions.len()).map(|v| s.angle_excess(v).abs()).fold(0.0, f64::max);
    let field = ScalarField { values: Values::Vertex(share), ..key(range) };
    let mesh = render_mesh(surface);
    let sides: Vec<Polyline> = poly.sides.iter().map(|t| Polyline { width: 2.5, ..line(s, t, STRAIGHTEST) }).collect();
    let scene = Scene::new(&mesh).scalar(&field).curves(&sides).wireframe(EDGES);
    let focus: Vec<DVec3> = sides.iter().flat_map(|c| c.points.iter().copied()).collect();
    let names: Vec<String> = (1..=poly.corners.len()).map(|i| format!("p_{{{i}}}")).collect();
    let marks: Vec<(DVec3, &str)> =
        poly.corners.iter().zip(&names).map(|(c, n)| (c.point.ambient(s), n.as_str())).collect();
    let kind = if snap { "corners at vertices" } else { "corners in faces" };
    let caption = format!(
        "{kind}: {:.4} + {:.4} + {:.4} = 2π {} {:.0e}",
        region.interior_curvature,
        region.partial_curvature,
        region.geodesic_curvature,
        if total < TAU { "−" } else { "+" },
        (total - TAU).abs()
    );
    let image = marked_panel(p.size, &scene, &focus, (20.0, 50.0), caption, &marks);
    Ok((image, total))
}

const EDGES: Wireframe = Wireframe { colour: [0.45, 0.47, 0.52], width: 0.5 };

/// The key: ± the largest |K| of the mesh.
fn key(range: f64) -> ScalarField {
    ScalarField {
        range: (-range, range),
        ..ScalarField::new(Values::Vertex(vec![-range, range]), ColourMap::Diverging, "share of K in Ω")
    }
}

/// Figure 2.7.
pub(super) fn gauss_bonnet(p: &GaussBonnet, out: &mut PointOutput) -> Result<Image, KindError> {
    let surface = torus(3.0, 1.0, 3 * p.segments, p.segments)?;
    let s = FaceCharts::new(&surface)?;
    let (a, _) = region_panel(p, &surface, &s, 0, false, out)?;
    let (b, _) = region_panel(p, &surface, &s, 1, true, out)?;
    let range = (0..surface.positions.len()).map(|v| s.angle_excess(v).abs()).fold(0.0, f64::max);
    let title = "Figure 2.7: polyhedral Gauss–Bonnet, Σ_{Ω°} K + Σ_{Γ} (β/θ)K + Σ_{Γ} κ_{g} = 2πχ(Ω)";
    Ok(compose(&[a, b], 2, Some(title), Some(&key(range)), BACKGROUND))
}

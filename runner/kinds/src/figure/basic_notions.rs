//! Figure 3.1 (thesis §3 opening, Def. 82, Lemma 81, Lemma 94): the discrete mean curvature
//! vector as the Laplace–Beltrami operator of the identity map,
//!   H⃗(p) = ∇_p area M_h = ∇_p E_D(id) = ½ Σ_{q ∼ p} (cot α_pq + cot β_pq)(p − q),
//! drawn as arrows at the vertices of (a) a polyhedral sphere of radius R (an icosphere) and
//! (b) the same mesh scaled to an ellipsoid (semi-axes R, R, `squash`·R). The arrows split into
//! their part along the vertex normal (crimson) and their tangential part (black); the surface is
//! coloured by |H⃗(p)| / A(p), A(p) = ⅓ Σ_{T ∋ p} area T the vertex' barycentric area.
//!
//! `data` rows: `laplace_equals_area_gradient` per panel (max over vertices of |cotan form −
//! ∇area| / max |∇area|, against 0: Lemma 81/94 are identities), and on the sphere, per
//! subdivision level ℓ (panel 10 + ℓ), `smooth_mean_curvature` (max over vertices of
//! |H⃗(p)/A_V(p) − (2/R) p/|p|| · R/2, A_V the Voronoi area, against 0: the smooth sphere's area gradient density is
//! 2H n, H = 1/R) and `smooth_order` (log₂ of the ratio of the last two levels' errors, the
//! measured order in h, against 1: the max-norm error near the valence-5 vertices is O(h), not the
//! O(h²) of regular meshes), and per panel `scaling_identity` (Σ⟨H⃗(p), p⟩ / (2 area), against 1:
//! area is homogeneous of degree 2 under scaling, an identity).

use glam::DVec3;

use geom::geometry::{face_points, IntrinsicGeometry};
use geom::operators::{area_gradient, mean_curvature_cotan};
use geom::surfaces::icosphere;
use geom::Surface;

use super::common::{check, panel, panel_size, render_mesh, BACKGROUND, GRID};
use polycmc_engine::kind::{in_range, KindError, PointOutput, Rejection};
use polycmc_engine::params;
use polycmc_render::{compose, Arrows, ColourMap, Image, ScalarField, Scene, Values};

params! {
    /// Parameters of Fig. 3.1.
    pub struct MeanCurvatureVector {
        /// Panel width and height in pixels.
        size: u32 = 900,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Subdivision level of the drawn icosphere (20·4^level triangles).
        level: usize = 2,
        /// Radius R of the sphere.
        radius: f64 = 1.0,
        /// The ellipsoid's third semi-axis over R.
        squash: f64 = 0.6,
        /// Finest icosphere level of the convergence rows (levels 1 … `finest`).
        finest: usize = 5,
    }
}

impl MeanCurvatureVector {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        in_range("level", self.level, 1..=4)?;
        in_range("finest", self.finest, 3..=6)?;
        if !(self.radius > 0.0 && self.radius.is_finite()) {
            return Err(Rejection::new("radius", "must be positive and finite"));
        }
        if !(self.squash >= 0.2 && self.squash <= 1.0) {
            return Err(Rejection::new("squash", "must lie in [0.2, 1]"));
        }
        Ok(())
    }
}

/// ⅓ Σ_{T ∋ p} area T at every vertex.
fn barycentric_areas(s: &Surface) -> Vec<f64> {
    let mut a = vec![0.0; s.positions.len()];
    for f in 0..s.mesh.face_count() {
        let [p, q, r] = face_points(&s.mesh, &s.positions, f);
        let third = (q - p).cross(r - p).length() / 6.0;
        for v in s.mesh.face(f) {
            a[v] += third;
        }
    }
    a
}

/// H⃗ as the cotangent Laplacian of id (Lemma 81) and as ∇area (eq. 4.3), and the largest
/// difference relative to the largest |∇area|.
fn mean_curvature_both(s: &Surface) -> Result<(Vec<DVec3>, f64), KindError> {
    let g = IntrinsicGeometry::from_positions(&s.mesh, &s.positions)?;
    let laplace = mean_curvature_cotan(&s.mesh, &g, &s.positions);
    let gradient = area_gradient(&s.mesh, &s.positions);
    let largest = gradient.iter().map(|h| h.length()).fold(0.0, f64::max);
    let diff = laplace.iter().zip(&gradient).map(|(a, b)| (*a - *b).length()).fold(0.0, f64::max);
    Ok((laplace, diff / largest))
}

/// ⅛ Σ_{q ∼ p} (cot α_pq + cot β_pq)|p − q|² at every vertex: the circumcentric (Voronoi)
/// area of p, which tiles the surface when every triangle is acute.
fn voronoi_areas(s: &Surface) -> Result<Vec<f64>, KindError> {
    let g = IntrinsicGeometry::from_positions(&s.mesh, &s.positions)?;
    let mut a = vec![0.0; s.positions.len()];
    for e in 0..s.mesh.edge_count() {
        let [p, q] = s.mesh.edge_vertices(e);
        let w = g.cotan_weight(&s.mesh, e) * (s.positions[p] - s.positions[q]).length_squared() / 4.0;
        a[p] += w;
        a[q] += w;
    }
    Ok(a)
}

/// max_p |H⃗(p)/A_V(p) − (2/R) p̂| · R/2 on the icosphere of `level`, A_V the Voronoi area.
fn sphere_error(radius: f64, level: usize) -> Result<f64, KindError> {
    let s = icosphere(radius, level)?;
    let h = area_gradient(&s.mesh, &s.positions);
    let a = voronoi_areas(&s)?;
    let smooth = 2.0 / radius;
    Ok(h.iter()
        .zip(&a)
        .zip(&s.positions)
        .map(|((h, a), x)| (*h / *a - smooth * x.normalize()).length())
        .fold(0.0, f64::max)
        / smooth)
}

/// One panel: the arrows H⃗(p) on `s`, coloured by |H⃗|/A.
fn arrow_panel(
    p: &MeanCurvatureVector,
    s: &Surface,
    idx: usize,
    name: &str,
    range: (f64, f64),
    out: &mut PointOutput,
) -> Result<polycmc_render::Panel, KindError> {
    let (h, identity) = mean_curvature_both(s)?;
    check(out, idx, "laplace_equals_area_gradient", identity, 0.0, "Lemma 81/94: ½Σ(cot α + cot β)(p − q) = ∇_p area");
    let area = geom::operators::area(&s.mesh, &s.positions);
    let moment: f64 = h.iter().zip(&s.positions).map(|(h, x)| h.dot(*x)).sum();
    check(out, idx, "scaling_identity", moment / (2.0 * area), 1.0, "area is 2-homogeneous: Σ⟨∇_p area, p⟩ = 2 area");
    let mesh = render_mesh(s);
    let mut arrows = Arrows::at_vertices(&mesh, &h);
    arrows.fit(0.1 * mesh.diameter());
    arrows.width = 1.8;
    let field = ScalarField { range, ..key(density(s, &h)) };
    let scene = Scene::new(&mesh).scalar(&field).arrows(&arrows).wireframe(GRID);
    let mut focus = mesh.positions.clone();
    focus.extend(arrows.base.iter().zip(&arrows.vector).map(|(b, v)| *b + arrows.scale * *v));
    let caption = format!("{name}: |Δ_{{h}} id − ∇area| / max|∇area| = {identity:.0e}");
    Ok(panel(p.size, &scene, &focus, (30.0, 25.0), caption))
}

/// |H⃗(p)| / A(p) at every vertex.
fn density(s: &Surface, h: &[DVec3]) -> Vec<f64> {
    h.iter().zip(barycentric_areas(s)).map(|(h, a)| h.length() / a).collect()
}

/// The colour key of |H⃗| / A.
fn key(values: Vec<f64>) -> ScalarField {
    ScalarField::new(Values::Vertex(values), ColourMap::Viridis, "|H(p)| / A(p)")
}

/// Figure 3.1.
pub(super) fn mean_curvature_vector(p: &MeanCurvatureVector, out: &mut PointOutput) -> Result<Image, KindError> {
    let sphere = icosphere(p.radius, p.level)?;
    let ellipsoid = Surface {
        positions: sphere.positions.iter().map(|x| DVec3::new(x.x, x.y, p.squash * x.z)).collect(),
        ..sphere.clone()
    };
    let mut errors = Vec::new();
    for level in 1..=p.finest {
        let e = sphere_error(p.radius, level)?;
        check(out, 10 + level, "smooth_mean_curvature", e, 0.0, "smooth sphere: ∇area density 2H n, H = 1/R");
        errors.push(e);
    }
    let n = errors.len();
    let order = (errors[n - 2] / errors[n - 1]).log2();
    check(out, 10 + p.finest, "smooth_order", order, 1.0, "measured O(h) in the max norm (irregular valence-5 rings)");
    let mut all = density(&sphere, &area_gradient(&sphere.mesh, &sphere.positions));
    all.extend(density(&ellipsoid, &area_gradient(&ellipsoid.mesh, &ellipsoid.positions)));
    let lo = all.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = all.iter().copied().fold(0.0, f64::max);
    let range = (lo.min(hi - 1e-9), hi);
    let a = arrow_panel(p, &sphere, 0, &format!("sphere, R = {}", p.radius), range, out)?;
    let b = arrow_panel(p, &ellipsoid, 1, &format!("ellipsoid, semi-axes R, R, {}R", p.squash), range, out)?;
    let title =
        "Figure 3.1: mean curvature vector H(p) = Δ_{h} id(p) = ∇_{p} area (normal part crimson, tangential black)";
    Ok(compose(&[a, b], 2, Some(title), Some(&ScalarField { range, ..key(all) }), BACKGROUND))
}

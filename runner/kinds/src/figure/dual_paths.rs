//! Figures 3.4, 5.6 and 5.7: a pair of triangles with its cotangent weight, the mid-perpendiculars
//! that carry the dual 1-form *dF, and the dual map F* of a discrete harmonic map — all on a flat
//! disk (geom's `surfaces::disk`, interior vertices moved by a fixed irregular offset so that no
//! two angles agree), seen straight from above.
//!
//! Facts used (derived here; the thesis states them in Lemma 136 and the proof of Thm 137): in a
//! triangle T with edge v = q − p opposite the angle α, the mid-perpendicular from the midpoint m
//! of v to the circumcentre c_T is w = c_T − m = ½ cot α |v| n̂ (n̂ the unit normal of v in T
//! pointing into T). For a linear map F on T the Euclidean dual 1-form is *dF(w) = dF(J_T w), so
//! F* is affine on T with F*(x) = dF_T(J_T x) + const, and *dF(w) = −½ cot α (F(q) − F(p)) when
//! T lies left of p → q. Across v the two halves are parallel to F(q) − F(p) (Lemma 136), and
//! F*(c_{T_2}) − F*(c_{T_1}) = ½ (cot α + cot β)(F(q) − F(p)), T_1 left of p → q; around a vertex
//! p these dual edges close exactly when Σ_q ½ (cot α + cot β)(F(q) − F(p)) = 0, the harmonicity
//! of F (Thm 137).
//!
//! `data` rows, 3.4: `cot_weight` (½(cot α + cot β) from the angles, against the signed distance
//! of the two circumcentres across the edge over the edge length); `gradient_identity` (eq. 3.16:
//! 2(u(m_{i−2}) − u(m_{i−1})) + 2(u(m_{i_1}) − u(m_{i_2})) from midpoint values of a linear u on
//! T_1 ∪ T_2 against the same from its vertex values). 5.6: `mid_perpendicular` (max over all
//! triangle sides of |c_T − m − ½ cot α |v| n̂| / |v|, against 0) and `dual_halves_parallel`
//! (max over interior edges of the sine between *dF(w_1) and *dF(w_2) for the discrete z + 0.3z², against
//! 0). 5.7: `closedness` (max over interior vertices of |Σ_q ½(cot α + cot β)(F(q) − F(p))|
//! over max |F|, against 0), `geom_closedness` (geom's `conjugate_harmonic_map` closedness, the
//! same sum formed from its midpoint increments), `dual_edge_cot_formula` (the dual edges of F*
//! from geom's midpoint values extended affinely to the circumcentres, against the cotangent
//! formula, relative to max |F(q) − F(p)|) and `rotated_identity` (F = id: max |F*(c_T) − J c_T −
//! (F*(c_0) − J c_0)| over the disk's radius, against 0 — the dual map of the planar identity is
//! the rotation by 90°).

use std::collections::HashMap;

use glam::DVec3;

use geom::conjugation::conjugate_harmonic_map;
use geom::hodge::harmonic_extension;
use geom::mesh::VertexId;
use geom::surfaces::disk;
use geom::Surface;

use super::common::{check, panel_size, BACKGROUND, STRAIGHTEST};
use super::diagrams::{category_key, Diagram};
use polycmc_engine::kind::{in_range, KindError, PointOutput, Rejection};
use polycmc_engine::params;
use polycmc_render::{compose, Image, Panel};

params! {
    /// Parameters of Figs. 3.4, 5.6 and 5.7.
    pub struct DualPaths {
        /// Panel width and height in pixels.
        size: u32 = 820,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Sectors of the disk.
        sectors: usize = 12,
        /// Rings of the disk (≥ 3: the vertex p of the figures lies on the first ring, its star
        /// inside the disk).
        rings: usize = 3,
    }
}

impl DualPaths {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        in_range("sectors", self.sectors, 5..=24)?;
        in_range("rings", self.rings, 3..=12)
    }
}

const EDGE: [f32; 3] = [0.25, 0.25, 0.3];
const FAINT: [f32; 3] = [0.72, 0.73, 0.78];
const T1: [f32; 3] = [0.95, 0.8, 0.55];
const T2: [f32; 3] = [0.7, 0.82, 0.95];
const STAR: [f32; 3] = [0.88, 0.9, 0.8];
const CELL: [f32; 3] = [0.98, 0.78, 0.78];
const DOT: [f32; 3] = [0.05, 0.05, 0.05];
const CIRCUMCENTRE: [f32; 3] = [0.1, 0.45, 0.2];
const MID_PERPENDICULAR: [f32; 3] = [0.15, 0.35, 0.85];
const WHITE: [f32; 3] = [1.0, 1.0, 1.0];

/// An interior edge p → q with (face, apex) of T_1 left of it and of T_2 right of it.
type InteriorEdge = (VertexId, VertexId, (usize, VertexId), (usize, VertexId));

/// The disk with irregular interior vertices, its circumcentres and an edge look-up.
struct Disk {
    surface: Surface,
    centres: Vec<DVec3>,
    edge: HashMap<(VertexId, VertexId), usize>,
}

impl Disk {
    fn new(p: &DualPaths) -> Result<Disk, KindError> {
        let mut surface = disk(1.0, p.sectors, p.rings)?;
        // A fixed offset of up to 0.3 of half the innermost chord at every interior vertex.
        let h = 0.3 * (std::f64::consts::PI / p.sectors as f64).sin() / p.rings as f64;
        for v in 0..surface.positions.len() {
            if !surface.mesh.is_boundary_vertex(v) {
                let t = v as f64;
                surface.positions[v] += h * DVec3::new((2.3 * t + 0.4).sin(), (1.7 * t + 1.1).cos(), 0.0);
            }
        }
        let centres = surface.mesh.faces().iter().map(|f| circumcentre(f.map(|v| surface.positions[v]))).collect();
        let edge = (0..surface.mesh.edge_count())
            .map(|e| {
                let [a, b] = surface.mesh.edge_vertices(e);
                ((a.min(b), a.max(b)), e)
            })
            .collect();
        Ok(Disk { surface, centres, edge })
    }

    fn pos(&self, v: VertexId) -> DVec3 {
        self.surface.positions[v]
    }

    fn edge_id(&self, a: VertexId, b: VertexId) -> usize {
        self.edge[&(a.min(b), a.max(b))]
    }

    /// cot of the angle at `v` between its neighbours a, b.
    fn cot(&self, v: VertexId, a: VertexId, b: VertexId) -> f64 {
        let (x, y) = (self.pos(a) - self.pos(v), self.pos(b) - self.pos(v));
        x.dot(y) / x.cross(y).length()
    }

    /// The face with the directed side p → q (counter-clockwise) and its third vertex.
    fn left_of(&self, p: VertexId, q: VertexId) -> Option<(usize, VertexId)> {
        self.surface
            .mesh
            .faces()
            .iter()
            .enumerate()
            .find_map(|(f, t)| (0..3).find(|&i| t[i] == p && t[(i + 1) % 3] == q).map(|i| (f, t[(i + 2) % 3])))
    }

    /// The interior edges as (p, q, T_1 left of p → q with apex a, T_2 right with apex b).
    fn interior_edges(&self) -> Vec<InteriorEdge> {
        let mut edges: Vec<_> = self.edge.keys().copied().collect();
        edges.sort_unstable();
        edges.into_iter().filter_map(|(p, q)| Some((p, q, self.left_of(p, q)?, self.left_of(q, p)?))).collect()
    }

    /// ½ (cot α + cot β) of the interior edge p → q (α in the face left of it).
    fn cot_weight(&self, p: VertexId, q: VertexId) -> Option<f64> {
        let ((_, a), (_, b)) = (self.left_of(p, q)?, self.left_of(q, p)?);
        Some(0.5 * (self.cot(a, p, q) + self.cot(b, q, p)))
    }

    /// The faces around interior vertex p, counter-clockwise, as (face, a, b) with (p, a, b) its
    /// corners in order.
    fn fan(&self, p: VertexId) -> Result<Vec<(usize, VertexId, VertexId)>, KindError> {
        let faces = self.surface.mesh.faces();
        let first = faces.iter().position(|t| t.contains(&p)).ok_or_else(|| KindError("p has no faces".into()))?;
        let rotate = |f: usize| {
            let t = faces[f];
            let i = t.iter().position(|&v| v == p).unwrap_or(0);
            (f, t[(i + 1) % 3], t[(i + 2) % 3])
        };
        let mut fan = vec![rotate(first)];
        loop {
            let (_, _, b) = fan[fan.len() - 1];
            let (f, _) = self.left_of(p, b).ok_or_else(|| KindError("p is a boundary vertex".into()))?;
            if f == first {
                return Ok(fan);
            }
            fan.push(rotate(f));
        }
    }

    /// Faces as filled triangles (`star` faces of `p` in STAR) with their outlines.
    fn drawn(&self, star_of: Option<VertexId>) -> Diagram {
        let mut d = Diagram::default();
        for f in self.surface.mesh.faces() {
            let tri = f.map(|v| self.pos(v));
            let in_star = star_of.is_some_and(|p| f.contains(&p));
            d.triangles.push((tri, if in_star { STAR } else { WHITE }));
            d.outline(lift(tri, 1.0), if in_star { EDGE } else { FAINT }, 1.0);
        }
        d
    }
}

/// `t` raised by `k` thousandths above the diagram plane (drawn over the fills).
fn lift(t: [DVec3; 3], k: f64) -> [DVec3; 3] {
    t.map(|q| q + DVec3::Z * 1e-3 * k)
}

fn up(q: DVec3, k: f64) -> DVec3 {
    q + DVec3::Z * 1e-3 * k
}

/// The circumcentre of a triangle (the standard formula from its sides, independent of angles).
fn circumcentre([a, b, c]: [DVec3; 3]) -> DVec3 {
    let (ab, ac) = (b - a, c - a);
    let n = ab.cross(ac);
    a + (ac.length_squared() * n.cross(ab) + ab.length_squared() * ac.cross(n)) / (2.0 * n.length_squared())
}

/// dF_T(w) for the linear map of domain triangle `dom` onto `img` and w in the plane of `dom`.
fn differential(dom: [DVec3; 3], img: [DVec3; 3], w: DVec3) -> DVec3 {
    let (e1, e2) = (dom[1] - dom[0], dom[2] - dom[0]);
    let (g11, g12, g22) = (e1.dot(e1), e1.dot(e2), e2.dot(e2));
    let det = g11 * g22 - g12 * g12;
    let (r1, r2) = (w.dot(e1), w.dot(e2));
    (img[1] - img[0]) * ((g22 * r1 - g12 * r2) / det) + (img[2] - img[0]) * ((g11 * r2 - g12 * r1) / det)
}

/// The discrete z + 0.3 z² on the disk (one-to-one: its derivative 1 + 0.6 z has no zero on
/// |z| ≤ 1): both coordinates harmonic with the boundary values of x + 0.3(x² − y²), y + 0.6xy.
fn discrete_map(s: &Surface) -> Result<Vec<DVec3>, KindError> {
    let (m, pos) = (&s.mesh, &s.positions);
    let re = harmonic_extension(m, pos, |q| q.x + 0.3 * (q.x * q.x - q.y * q.y))?;
    let im = harmonic_extension(m, pos, |q| q.y + 0.6 * q.x * q.y)?;
    Ok(re.iter().zip(&im).map(|(&x, &y)| DVec3::new(x, y, 0.0)).collect())
}

/// The dual map F* at every circumcentre: geom's midpoint values of F* extended affinely
/// (F*(c_T) = F*(m) + dF_T(J_T (c_T − m)), m the midpoint of side 0 of T).
fn dual_map(d: &Disk, image: &[DVec3]) -> Result<(Vec<DVec3>, f64), KindError> {
    let s = &d.surface;
    let c = conjugate_harmonic_map(&s.mesh, &s.positions, image)?;
    let closed = c.closedness.iter().fold(0.0f64, |a, &b| a.max(b));
    let at = (0..s.mesh.face_count())
        .map(|f| {
            let t = s.mesh.face(f);
            let (dom, img) = (t.map(|v| s.positions[v]), t.map(|v| image[v]));
            let n = (dom[1] - dom[0]).cross(dom[2] - dom[0]).normalize();
            let m = 0.5 * (dom[0] + dom[1]);
            c.midpoints[d.edge_id(t[0], t[1])] + differential(dom, img, n.cross(d.centres[f] - m))
        })
        .collect();
    Ok((at, closed))
}

/// An interior edge of the second ring (both triangles inside the disk): (p, q, a, b), a the apex
/// of T_1 left of p → q, b that of T_2.
fn the_pair(d: &Disk, sectors: usize) -> Result<(VertexId, VertexId, VertexId, VertexId), KindError> {
    let (p, q) = (1 + sectors, 2 + sectors);
    let (p, q) = if d.left_of(p, q).is_some() { (p, q) } else { (q, p) };
    match (d.left_of(p, q), d.left_of(q, p)) {
        (Some((_, a)), Some((_, b))) => Ok((p, q, a, b)),
        _ => Err(KindError("the edge of Fig. 3.4 is not interior".into())),
    }
}

/// Figure 3.4.
pub(super) fn triangle_pair(p: &DualPaths, out: &mut PointOutput) -> Result<Image, KindError> {
    let d = Disk::new(p)?;
    let (i, j, a, b) = the_pair(&d, p.sectors)?;
    let (f1, _) = d.left_of(i, j).ok_or_else(|| KindError("no left face".into()))?;
    let (f2, _) = d.left_of(j, i).ok_or_else(|| KindError("no right face".into()))?;
    let (alpha, beta) = (d.cot(a, i, j), d.cot(b, j, i));
    let weight = 0.5 * (alpha + beta);
    let (pi, pj) = (d.pos(i), d.pos(j));
    let m = 0.5 * (pi + pj);
    let v = pj - pi;
    // Signed distances of the circumcentres from the edge, positive into their own triangles.
    let into = |apex: VertexId| {
        let r = d.pos(apex) - m;
        (r - r.dot(v) / v.length_squared() * v).normalize()
    };
    let (c1, c2) = (d.centres[f1], d.centres[f2]);
    let dual = ((c1 - m).dot(into(a)) + (c2 - m).dot(into(b))) / v.length();
    check(out, 0, "cot_weight", weight, dual, "½(cot α + cot β) = |c_1 c_2| / |c_i| (circumcentres, signed)");
    // Eq. 3.16 for u linear on each triangle, u_1 on T_1 and u_2 on T_2, not continuous across
    // c_i (the derivation does not use edge continuity): midpoint against vertex form.
    let u1 = |q: DVec3| 0.7 * q.x - 1.3 * q.y + 0.2;
    let u2 = |q: DVec3| -0.4 * q.x + 0.9 * q.y - 0.5;
    let at = |u: &dyn Fn(DVec3) -> f64, x: VertexId, y: VertexId| u(0.5 * (d.pos(x) + d.pos(y)));
    let from_midpoints = 2.0 * (at(&u1, a, j) - at(&u1, a, i)) + 2.0 * (at(&u2, b, i) - at(&u2, b, j));
    let from_vertices = u1(d.pos(j)) - u1(d.pos(i)) + u2(d.pos(i)) - u2(d.pos(j));
    check(out, 0, "gradient_identity", from_midpoints, from_vertices, "eq. 3.16: midpoint differences are vertex ones");
    let angle = |x: f64| (1.0 / x).atan().to_degrees().rem_euclid(180.0);
    // Left: the disk with the pair; right: the pair with its notation.
    let mut whole = d.drawn(None);
    let mut pair = Diagram::default();
    for (f, colour) in [(f1, T1), (f2, T2)] {
        let tri = d.surface.mesh.face(f).map(|v| d.pos(v));
        whole.triangles.push((lift(tri, 0.5), colour));
        pair.triangles.push((tri, colour));
        pair.outline(lift(tri, 1.0), EDGE, 1.5);
    }
    pair.lines.push((up(c1, 2.0), up(c2, 2.0), CIRCUMCENTRE, 2.5));
    let centre = (d.pos(a) + d.pos(b) + pi + pj) / 4.0;
    let away = |q: DVec3, s: f64| q + s * (q - centre).normalize_or_zero() * v.length();
    for (x, name) in [(i, "V_{1}"), (j, "V_{2}"), (a, "V_{\\alpha}"), (b, "V_{\\beta}")] {
        pair.dots.push((up(d.pos(x), 3.0), DOT));
        pair.labels.push((up(away(d.pos(x), 0.18), 3.0), name.into()));
    }
    for (x, y, name) in [(a, i, "m_{i−1}"), (a, j, "m_{i−2}"), (b, i, "m_{i_1}"), (b, j, "m_{i_2}")] {
        let q = 0.5 * (d.pos(x) + d.pos(y));
        pair.dots.push((up(q, 3.0), DOT));
        pair.labels.push((up(away(q, 0.22), 3.0), name.into()));
    }
    pair.dots.push((up(m, 3.0), DOT));
    pair.labels.push((up(m + 0.14 * (pj - pi).length() * (d.pos(b) - m).normalize(), 3.0), "m_i".into()));
    for (c, name) in [(c1, "c_1"), (c2, "c_2")] {
        pair.dots.push((up(c, 3.0), CIRCUMCENTRE));
        pair.labels.push((up(c - 0.12 * v.length() * v.normalize(), 3.0), name.into()));
    }
    for (x, name) in [(a, "\\alpha"), (b, "\\beta")] {
        pair.labels.push((up(d.pos(x) + 0.25 * (m - d.pos(x)), 3.0), name.into()));
    }
    let edge_label = 0.3 * pi + 0.7 * pj + 0.1 * v.length() * into(a);
    pair.labels.push((up(edge_label, 3.0), "c_i".into()));
    let panels = vec![
        Panel { image: whole.top_view(p.size, &[]), caption: "the disk and the pair T_1 ∪ T_2".into() },
        Panel {
            image: pair.top_view(p.size, &[]),
            caption: format!(
                "\\alpha = {:.1}°, \\beta = {:.1}°: ½(cot \\alpha + cot \\beta) = {weight:.4} = |c_1c_2| / |c_i|",
                angle(alpha),
                angle(beta)
            ),
        },
        category_key(
            &[
                (T1, "T_1"),
                (T2, "T_2"),
                (DOT, "vertices V, edge midpoints m"),
                (CIRCUMCENTRE, "circumcentres c_1, c_2: dual edge"),
            ],
            p.size,
        ),
    ];
    let title = "Figure 3.4: notation of edge midpoints in a pair of triangles sharing the edge c_i";
    Ok(compose(&panels, 3, Some(title), None, BACKGROUND))
}

/// The interior vertex the fans of Figs. 5.6 and 5.7 surround: the first of the first ring.
const P: VertexId = 1;

/// Figure 5.6.
pub(super) fn mid_perpendiculars(p: &DualPaths, out: &mut PointOutput) -> Result<Image, KindError> {
    let d = Disk::new(p)?;
    let s = &d.surface;
    // Every side of every triangle: c_T − m = ½ cot α |v| n̂.
    let mut worst: f64 = 0.0;
    for (f, t) in s.mesh.faces().iter().enumerate() {
        for k in 0..3 {
            let (x, y, apex) = (t[k], t[(k + 1) % 3], t[(k + 2) % 3]);
            let (m, v) = (0.5 * (d.pos(x) + d.pos(y)), d.pos(y) - d.pos(x));
            let r = d.pos(apex) - m;
            let n = (r - r.dot(v) / v.length_squared() * v).normalize();
            let w = 0.5 * d.cot(apex, x, y) * v.length() * n;
            worst = worst.max((d.centres[f] - m - w).length() / v.length());
        }
    }
    check(out, 0, "mid_perpendicular", worst, 0.0, "w = c_T − m = ½ cot α |v| n̂ (Lemma 136's trigonometry)");
    // Lemma 136 for the discrete z + 0.3z²: both halves of *dF on the mid-perpendiculars across an edge
    // are parallel to F(q) − F(p).
    let image = discrete_map(s)?;
    let mut sine: f64 = 0.0;
    for (x, y, (f1, _), (f2, _)) in d.interior_edges() {
        let m = 0.5 * (d.pos(x) + d.pos(y));
        let half = |f: usize| {
            let t = s.mesh.face(f);
            let (dom, img) = (t.map(|v| d.pos(v)), t.map(|v| image[v]));
            let n = (dom[1] - dom[0]).cross(dom[2] - dom[0]).normalize();
            differential(dom, img, n.cross(d.centres[f] - m))
        };
        let (h1, h2) = (half(f1), half(f2));
        sine = sine.max(h1.cross(h2).length() / (h1.length() * h2.length()).max(f64::MIN_POSITIVE));
    }
    check(out, 1, "dual_halves_parallel", sine, 0.0, "Lemma 136: *dF(w_1) ∥ *dF(w_2) ∥ dF(v)");
    // The fan of P with the mid-perpendiculars of every triangle, and the labels of one edge.
    let fan = d.fan(P)?;
    let mut star = Diagram::default();
    for &(f, a, b) in &fan {
        let tri = [d.pos(P), d.pos(a), d.pos(b)];
        star.triangles.push((tri, STAR));
        star.outline(lift(tri, 1.0), EDGE, 1.2);
        for (x, y) in [(P, a), (a, b), (b, P)] {
            star.lines.push((up(0.5 * (d.pos(x) + d.pos(y)), 2.0), up(d.centres[f], 2.0), MID_PERPENDICULAR, 2.5));
        }
        star.dots.push((up(d.centres[f], 3.0), CIRCUMCENTRE));
    }
    let (f1, a1, b1) = fan[0];
    let (f2, _, b2) = fan[1];
    // Edge v = P → b1 between T_1 = (P, a1, b1) and T_2 = (P, b1, b2).
    let m = 0.5 * (d.pos(P) + d.pos(b1));
    let (cot_a, cot_b) = (d.cot(a1, b1, P), d.cot(b2, P, b1));
    star.dots.push((up(m, 3.0), DOT));
    star.lines.push((up(d.pos(P), 2.5), up(d.pos(b1), 2.5), STRAIGHTEST, 3.0));
    for (x, name) in [(a1, "\\alpha"), (b2, "\\beta")] {
        star.labels.push((up(d.pos(x) + 0.3 * (m - d.pos(x)), 3.0), name.into()));
    }
    for (f, name) in [(f1, "w_1"), (f2, "w_2")] {
        let side = 0.12 * (d.pos(b1) - d.pos(P)).length() * (d.centres[f] - m).normalize().perp_z();
        star.labels.push((up(0.5 * (m + d.centres[f]) + side, 3.0), name.into()));
    }
    star.labels.push((up(d.pos(P) + 0.25 * (d.pos(a1) - d.pos(P)), 3.0), "p".into()));
    star.labels.push((up(0.8 * d.pos(b1) + 0.2 * m - 0.15 * (d.pos(b1) - d.pos(P)).perp_z(), 3.0), "v".into()));
    let mut all = d.drawn(None);
    for (f, t) in s.mesh.faces().iter().enumerate() {
        for k in 0..3 {
            let mid = 0.5 * (d.pos(t[k]) + d.pos(t[(k + 1) % 3]));
            all.lines.push((up(mid, 2.0), up(d.centres[f], 2.0), MID_PERPENDICULAR, 1.5));
        }
    }
    let panels = vec![
        Panel {
            image: star.top_view(p.size, &[]),
            caption: format!(
                "w_1 = ½cot \\alpha J v, w_2 = ½cot \\beta J v: cot \\alpha = {cot_a:.3}, cot \\beta = {cot_b:.3}"
            ),
        },
        Panel { image: all.top_view(p.size, &[]), caption: "mid-perpendiculars of every triangle".into() },
        category_key(
            &[
                (STAR, "star of p"),
                (MID_PERPENDICULAR, "mid-perpendiculars w"),
                (CIRCUMCENTRE, "circumcentres"),
                (STRAIGHTEST, "edge v with midpoint"),
            ],
            p.size,
        ),
    ];
    let title = "Figure 5.6: the dual 1-form *dF is defined on the mid-perpendiculars in every triangle";
    Ok(compose(&panels, 3, Some(title), None, BACKGROUND))
}

trait PerpZ {
    fn perp_z(self) -> DVec3;
}

impl PerpZ for DVec3 {
    /// The vector turned by 90° about z.
    fn perp_z(self) -> DVec3 {
        DVec3::Z.cross(self)
    }
}

/// Figure 5.7.
pub(super) fn dual_map_figure(p: &DualPaths, out: &mut PointOutput) -> Result<Image, KindError> {
    let d = Disk::new(p)?;
    let s = &d.surface;
    let image = discrete_map(s)?;
    let (star_map, geom_closed) = dual_map(&d, &image)?;
    let top = image.iter().fold(0.0f64, |a, q| a.max(q.length()));
    let mut closed: f64 = 0.0;
    for v in (0..s.mesh.vertex_count()).filter(|&v| !s.mesh.is_boundary_vertex(v)) {
        let sum: DVec3 =
            d.fan(v)?.iter().map(|&(_, q, _)| d.cot_weight(v, q).unwrap_or(0.0) * (image[q] - image[v])).sum();
        closed = closed.max(sum.length() / top);
    }
    let why = "Thm 137: Σ_q ½(cot α + cot β)(F(q) − F(p)) = 0 at interior p for harmonic F";
    check(out, 0, "closedness", closed, 0.0, why);
    check(out, 0, "geom_closedness", geom_closed / top, 0.0, "geom's conjugate_harmonic_map around interior p");
    let mut worst: f64 = 0.0;
    let mut span: f64 = 0.0;
    for (x, y, (f1, _), (f2, _)) in d.interior_edges() {
        let w = d.cot_weight(x, y).unwrap_or(0.0);
        let want = w * (image[y] - image[x]);
        span = span.max((image[y] - image[x]).length());
        worst = worst.max((star_map[f2] - star_map[f1] - want).length());
    }
    let why = "F*(c_2) − F*(c_1) = ½(cot α + cot β)(F(q) − F(p)) (module doc)";
    check(out, 1, "dual_edge_cot_formula", worst / span, 0.0, why);
    let (id_map, _) = dual_map(&d, &s.positions)?;
    let offset = |f: usize| id_map[f] - d.centres[f].perp_z();
    let rotated = (0..id_map.len()).map(|f| (offset(f) - offset(0)).length()).fold(0.0, f64::max);
    check(out, 2, "rotated_identity", rotated, 0.0, "F = id on the flat disk: F*(c_T) = J c_T + const");
    // Panels: γ around p in N; the image F(N); the dual graph F*(N) with the dual cell of p.
    let fan = d.fan(P)?;
    let mut domain = d.drawn(Some(P));
    for &(f, a, b) in &fan {
        for x in [a, b] {
            let m = 0.5 * (d.pos(P) + d.pos(x));
            domain.lines.push((up(m, 2.0), up(d.centres[f], 2.0), STRAIGHTEST, 3.0));
        }
        domain.dots.push((up(d.centres[f], 3.0), CIRCUMCENTRE));
    }
    domain.labels.push((up(d.pos(P) + 0.3 * (d.pos(fan[0].1) - d.pos(P)), 3.0), "p".into()));
    let mut target = Diagram::default();
    for t in s.mesh.faces() {
        let tri = t.map(|v| image[v]);
        target.triangles.push((tri, if t.contains(&P) { STAR } else { WHITE }));
        target.outline(lift(tri, 1.0), if t.contains(&P) { EDGE } else { FAINT }, 1.0);
    }
    let mut dual = Diagram::default();
    let cell: Vec<DVec3> = fan.iter().map(|&(f, _, _)| star_map[f]).collect();
    let mid = cell.iter().sum::<DVec3>() / cell.len() as f64;
    for k in 0..cell.len() {
        dual.triangles.push(([mid, cell[k], cell[(k + 1) % cell.len()]], CELL));
    }
    for (_, _, (f1, _), (f2, _)) in d.interior_edges() {
        dual.lines.push((up(star_map[f1], 2.0), up(star_map[f2], 2.0), MID_PERPENDICULAR, 1.5));
    }
    for k in 0..cell.len() {
        dual.lines.push((up(cell[k], 2.5), up(cell[(k + 1) % cell.len()], 2.5), STRAIGHTEST, 3.0));
    }
    for &q in &star_map {
        dual.dots.push((up(q, 3.0), CIRCUMCENTRE));
    }
    let panels = vec![
        Panel {
            image: domain.top_view(p.size, &[]),
            caption: "N: the path \\gamma of mid-perpendiculars around p".into(),
        },
        Panel { image: target.top_view(p.size, &[]), caption: "M = F(N), F the discrete z + 0.3z^2".into() },
        Panel {
            image: dual.top_view(p.size, &[]),
            caption: format!("M^* = F^*(N): the dual cell of p, closed to {closed:.0e}"),
        },
        category_key(
            &[
                (STAR, "star of p and its image"),
                (STRAIGHTEST, "\\gamma in N, F^*(\\gamma) in M^*"),
                (CELL, "dual cell of p in M^*"),
                (MID_PERPENDICULAR, "dual edges F^*(c_1)F^*(c_2)"),
                (CIRCUMCENTRE, "circumcentres c_T, F^*(c_T)"),
            ],
            p.size,
        ),
    ];
    let title = "Figure 5.7: the dual map F^* : N \\to M^* along paths \\gamma orthogonal to edges";
    Ok(compose(&panels, 4, Some(title), None, BACKGROUND))
}

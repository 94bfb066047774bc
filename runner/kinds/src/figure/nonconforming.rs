//! Figures 3.2 and 3.3: non-conforming maps on a flat disk (geom's `surfaces::disk`, a centre
//! vertex and rings of sectors), drawn from computed functions: u ∈ S_h the discrete harmonic
//! function with boundary values x² − y² (geom's `harmonic_extension`), u* ∈ S*_h its conjugate
//! on the edge midpoints (`conjugate_harmonic`, Def. 67).
//!
//! - 3.2: the graph of u* as a non-conforming surface — one triangle per face through its three
//!   midpoint values, neighbours meeting only at the midpoints — and one interior edge c_i with
//!   its two triangles in the notation of Thm 66: the midpoints m_i, m_{i−1}, m_{i−2} (in T_1),
//!   m_{i_1}, m_{i_2} (in T_2) with their values, and the angles α_i, β_i opposite c_i.
//! - 3.3: the dual edge graph γ around an interior vertex p — through the midpoints m_1 … m_k of
//!   the edges at p, straight across each triangle — along which du* = *du integrates.
//!
//! `data` rows, 3.2: `energy_cot_formula` (Thm 66's Σ_T Σ_j cot α_j (v_{j+1} − v_{j−1})² for
//! v = u*, against geom's ½∫|∇v|² in S*_h), `conjugate_energy` (E(u*) against E(u), Prop. 70) and
//! `conjugate_residual` (∫|∇u* − J∇u|², against 0: J∇u is closed, Prop. 69). 3.3: `flux_harmonic`
//! (∫_γ *du = Σ_j ⟨J∇u|_{T_j}, m_{j+1} − m_j⟩ for the harmonic u, against 0, Prop. 69) and
//! `flux_r2` (the same for w = x² + y², against the cotangent formula ½ Σ_j (cot α_j + cot β_j)
//! (w_j − w_p) at p: the flux of ∇w through γ).

use std::collections::HashMap;

use glam::DVec3;

use geom::hodge::{conjugate_harmonic, dirichlet_energy, harmonic_extension, FunctionSpace};
use geom::mesh::VertexId;
use geom::surfaces::disk;
use geom::Surface;

use super::common::{check, options, panel_size, BACKGROUND, STRAIGHTEST};
use super::diagrams::{category_key, Diagram};
use polycmc_engine::kind::{in_range, KindError, PointOutput, Rejection};
use polycmc_engine::params;
use polycmc_render::{compose, draw_scene, ColourMap, Image, Mesh, Panel, ScalarField, Scene, Values, View, Wireframe};

params! {
    /// Parameters of Figs. 3.2 and 3.3.
    pub struct NonConformingMaps {
        /// Panel width and height in pixels.
        size: u32 = 760,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Sectors of the disk.
        sectors: usize = 10,
        /// Rings of the disk (≥ 3: the edge of Fig. 3.2 joins two vertices of the second ring).
        rings: usize = 4,
    }
}

impl NonConformingMaps {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        in_range("sectors", self.sectors, 5..=32)?;
        in_range("rings", self.rings, 3..=16)
    }
}

const EDGE: [f32; 3] = [0.25, 0.25, 0.3];
const FAINT: [f32; 3] = [0.75, 0.76, 0.8];
const T1: [f32; 3] = [0.95, 0.8, 0.55];
const T2: [f32; 3] = [0.7, 0.82, 0.95];
const STAR: [f32; 3] = [0.88, 0.9, 0.8];
const MIDPOINT: [f32; 3] = [0.05, 0.05, 0.05];

/// The disk, u harmonic with boundary values x² − y², u* on the edges, and an edge look-up.
struct Maps {
    surface: Surface,
    u: Vec<f64>,
    ustar: Vec<f64>,
    residual: f64,
    edge: HashMap<(VertexId, VertexId), usize>,
}

impl Maps {
    fn new(p: &NonConformingMaps) -> Result<Maps, KindError> {
        let surface = disk(1.0, p.sectors, p.rings)?;
        let (mesh, pos) = (&surface.mesh, &surface.positions);
        let u = harmonic_extension(mesh, pos, |q| q.x * q.x - q.y * q.y)?;
        let c = conjugate_harmonic(mesh, pos, &u, FunctionSpace::Conforming)?;
        let edge = (0..mesh.edge_count())
            .map(|e| {
                let [a, b] = mesh.edge_vertices(e);
                ((a.min(b), a.max(b)), e)
            })
            .collect();
        Ok(Maps { u, ustar: c.values, residual: c.residual, edge, surface })
    }

    /// u* at the midpoint of edge (a, b).
    fn at(&self, a: VertexId, b: VertexId) -> f64 {
        self.ustar[self.edge[&(a.min(b), a.max(b))]]
    }

    fn pos(&self, v: VertexId) -> DVec3 {
        self.surface.positions[v]
    }

    /// Angle of face corner `v` between its neighbours a, b.
    fn angle(&self, v: VertexId, a: VertexId, b: VertexId) -> f64 {
        (self.pos(a) - self.pos(v)).angle_between(self.pos(b) - self.pos(v))
    }
}

/// ∇ of the linear function with values `f` at the corners of face `t` (flat, z up).
fn gradient(m: &Maps, t: [VertexId; 3], f: &dyn Fn(VertexId) -> f64) -> DVec3 {
    let p = t.map(|v| m.pos(v));
    let n = (p[1] - p[0]).cross(p[2] - p[0]);
    let area2 = n.length();
    let n = n / area2;
    (0..3).map(|i| f(t[i]) * n.cross(p[(i + 2) % 3] - p[(i + 1) % 3]) / area2).sum()
}

/// Figure 3.2.
pub(super) fn midpoint_map(p: &NonConformingMaps, out: &mut PointOutput) -> Result<Image, KindError> {
    let m = Maps::new(p)?;
    let (mesh, pos) = (&m.surface.mesh, &m.surface.positions);
    // Thm 66 per triangle: cot α_j (v(m_{j+1}) − v(m_{j−1}))², m_{j±1} the edges at corner p_j.
    let mut cot_sum = 0.0;
    for &[a, b, c] in mesh.faces() {
        for (v, x, y) in [(a, b, c), (b, c, a), (c, a, b)] {
            cot_sum += (1.0 / m.angle(v, x, y).tan()) * (m.at(v, x) - m.at(v, y)).powi(2);
        }
    }
    let energy = dirichlet_energy(mesh, pos, &m.ustar, FunctionSpace::NonConforming)?;
    check(out, 0, "energy_cot_formula", cot_sum, energy, "Thm 66 (eq. 3.10) against ½∫|∇v|² in S*_h");
    let e_u = dirichlet_energy(mesh, pos, &m.u, FunctionSpace::Conforming)?;
    check(out, 0, "conjugate_energy", energy, e_u, "Prop. 70: u* has the energy of u");
    check(out, 0, "conjugate_residual", m.residual, 0.0, "Prop. 69: J∇u is closed for harmonic u");
    // The graph of u* over the disk, triangles through the midpoint values.
    let scale = 0.3 / m.ustar.iter().fold(0.0f64, |a, v| a.max(v.abs())).max(1e-300);
    let lift = |a: VertexId, b: VertexId| 0.5 * (m.pos(a) + m.pos(b)) + DVec3::Z * scale * m.at(a, b);
    let mids: Vec<[DVec3; 3]> = mesh.faces().iter().map(|&[a, b, c]| [lift(b, c), lift(c, a), lift(a, b)]).collect();
    let graph = Mesh::crouzeix_raviart(&mids);
    let heights: Vec<f64> = graph.positions.iter().map(|q| q.z / scale).collect();
    let field = ScalarField::new(Values::Vertex(heights), ColourMap::Diverging, "u^*");
    let scene = Scene::new(&graph).scalar(&field).wireframe(Wireframe { colour: EDGE, width: 0.6 });
    let camera = View::new(-60.0, 50.0, "").camera(&graph.positions);
    let left = Panel {
        image: draw_scene(&scene, &camera, &options(p.size)),
        caption: "u^* \\in S_h^*: triangles meet at edge midpoints".into(),
    };
    // An interior edge c_i = (j, k) of the second ring and its triangles T_1 (left), T_2.
    let (j, k) = (1 + p.sectors, 1 + p.sectors + 1);
    let faces_at: Vec<[VertexId; 3]> =
        mesh.faces().iter().copied().filter(|f| f.contains(&j) && f.contains(&k)).collect();
    if faces_at.len() != 2 {
        return Err(KindError("the chosen edge is not interior".into()));
    }
    let third = |f: [VertexId; 3]| f.into_iter().find(|&v| v != j && v != k).unwrap_or(f[0]);
    let (a, b) = (third(faces_at[0]), third(faces_at[1]));
    let mut d = Diagram::default();
    for (t, colour) in [(faces_at[0], T1), (faces_at[1], T2)] {
        let tri = t.map(|v| m.pos(v));
        d.triangles.push((tri, colour));
        d.outline(tri.map(|q| q + DVec3::Z * 1e-3), EDGE, 1.5);
    }
    let mid = |x: VertexId, y: VertexId| 0.5 * (m.pos(x) + m.pos(y)) + DVec3::Z * 2e-3;
    let centre = (m.pos(a) + m.pos(b) + m.pos(j) + m.pos(k)) / 4.0;
    let away = |q: DVec3, s: f64| q + s * (q - centre).normalize_or_zero() * m.pos(j).distance(m.pos(k));
    for (x, y, name) in [(j, k, "m_i"), (a, j, "m_{i−1}"), (a, k, "m_{i−2}"), (b, j, "m_{i_1}"), (b, k, "m_{i_2}")]
    {
        d.dots.push((mid(x, y), MIDPOINT));
        let label = format!("{name}: {:.3}", m.at(x, y));
        let at = if name == "m_i" { mid(x, y) + 0.3 * (m.pos(a) - mid(x, y)) } else { away(mid(x, y), 0.35) };
        d.labels.push((at, label));
    }
    for (v, name) in [(a, "\\alpha_i"), (b, "\\beta_i")] {
        d.labels.push((m.pos(v) + 0.3 * (0.5 * (m.pos(j) + m.pos(k)) - m.pos(v)), name.into()));
    }
    let right = Panel { image: d.top_view(p.size, &[]), caption: "edge c_i with T_1 ∪ T_2 (Thm 66)".into() };
    let key = category_key(&[(T1, "T_1"), (T2, "T_2"), (MIDPOINT, "edge midpoint: value of u^*")], p.size);
    let title = "Figure 3.2: a non-conforming map u^* \\in S_h^* is given by its values on edge midpoints";
    Ok(compose(&[left, right, key], 3, Some(title), Some(&field), BACKGROUND))
}

/// Figure 3.3.
pub(super) fn dual_edge_graph(p: &NonConformingMaps, out: &mut PointOutput) -> Result<Image, KindError> {
    let m = Maps::new(p)?;
    let mesh = &m.surface.mesh;
    // p: the first vertex of the first ring (interior, valence 6 on this disk).
    let centre: VertexId = 1;
    let star: Vec<[VertexId; 3]> = mesh.faces().iter().copied().filter(|f| f.contains(&centre)).collect();
    // Each face of the star rotated to (p, a, b), counter-clockwise.
    let unordered: Vec<(VertexId, VertexId)> = star
        .iter()
        .map(|f| {
            let i = f.iter().position(|&v| v == centre).unwrap_or(0);
            (f[(i + 1) % 3], f[(i + 2) % 3])
        })
        .collect();
    // Chained counter-clockwise around p: each face starts at the spoke the previous one ends at.
    let mut corners = vec![unordered[0]];
    while corners.len() < unordered.len() {
        let last = corners[corners.len() - 1].1;
        let next = unordered.iter().find(|c| c.0 == last).copied();
        corners.push(next.ok_or_else(|| KindError("the star of p is not a closed fan".into()))?);
    }
    // The path γ: in each face from the midpoint of (p, a) to that of (p, b).
    let mid = |v: VertexId| 0.5 * (m.pos(centre) + m.pos(v));
    let flux = |f: &dyn Fn(VertexId) -> f64| -> f64 {
        corners
            .iter()
            .map(|&(a, b)| {
                let g = gradient(&m, [centre, a, b], f);
                DVec3::Z.cross(g).dot(mid(b) - mid(a))
            })
            .sum()
    };
    let u = |v: VertexId| m.u[v];
    let w = |v: VertexId| m.pos(v).length_squared();
    // ½ Σ over the edges at p of (cot α + cot β)(w_j − w_p), the angles opposite each edge.
    let cot_flux = {
        let mut s = 0.0;
        for &(a, b) in &corners {
            // In face (p, a, b): the angle at b is opposite edge (p, a), the angle at a opposite (p, b).
            s += 0.5 / m.angle(b, centre, a).tan() * (w(a) - w(centre));
            s += 0.5 / m.angle(a, centre, b).tan() * (w(b) - w(centre));
        }
        s
    };
    let scale = corners.iter().map(|&(a, _)| m.pos(a).distance(m.pos(centre))).fold(0.0, f64::max);
    check(out, 0, "flux_harmonic", flux(&u) / scale, 0.0, "Prop. 69: ∫_γ *du = 0 for harmonic u (over |p − a|)");
    check(out, 1, "flux_r2", flux(&w), cot_flux, "½ Σ (cot α + cot β)(w_j − w_p): the flux of ∇w through γ");
    let mut d = Diagram::default();
    for &f in mesh.faces() {
        let tri = f.map(|v| m.pos(v));
        d.triangles.push((tri, if f.contains(&centre) { STAR } else { [1.0, 1.0, 1.0] }));
        d.outline(tri.map(|q| q + DVec3::Z * 1e-3), if f.contains(&centre) { EDGE } else { FAINT }, 1.0);
    }
    for (k, &(a, b)) in corners.iter().enumerate() {
        d.lines.push((mid(a) + DVec3::Z * 2e-3, mid(b) + DVec3::Z * 2e-3, STRAIGHTEST, 3.0));
        d.dots.push((mid(a) + DVec3::Z * 3e-3, MIDPOINT));
        // The label beside the dot, inside the face that follows the spoke.
        let side = DVec3::Z.cross(mid(a) - m.pos(centre)) * 0.35;
        d.labels.push((mid(a) + side + DVec3::Z * 3e-3, format!("m_{{{}}}", k + 1)));
    }
    d.dots.push((m.pos(centre) + DVec3::Z * 3e-3, MIDPOINT));
    let (a0, b0) = corners[0];
    let inside = (m.pos(centre) + m.pos(a0) + m.pos(b0)) / 3.0 - m.pos(centre);
    d.labels.push((m.pos(centre) + 0.45 * inside + DVec3::Z * 3e-3, "p".into()));
    let frame: Vec<DVec3> = star.iter().flat_map(|f| f.map(|v| m.pos(v))).collect();
    let zoom = Diagram { triangles: d.triangles.clone(), lines: d.lines.clone(), dots: d.dots.clone(), labels: vec![] };
    let panels = vec![
        Panel { image: zoom.top_view(p.size, &[]), caption: "the disk and the star of p".into() },
        Panel {
            image: star_only(&d, &frame).top_view(p.size, &[]),
            caption: format!("\\gamma through m_1 … m_{}: ∫_{{\\gamma}} du^* = {:.1e}", corners.len(), flux(&u)),
        },
        category_key(
            &[(STAR, "star of p"), (STRAIGHTEST, "dual edge graph \\gamma"), (MIDPOINT, "edge midpoints m_j")],
            p.size,
        ),
    ];
    let title = "Figure 3.3: the dual edge graph \\gamma around a vertex p";
    Ok(compose(&panels, 3, Some(title), None, BACKGROUND))
}

/// The parts of `d` inside the bounding box of `frame` (grown by a fifth).
fn star_only(d: &Diagram, frame: &[DVec3]) -> Diagram {
    let lo = frame.iter().fold(DVec3::INFINITY, |a, &b| a.min(b));
    let hi = frame.iter().fold(DVec3::NEG_INFINITY, |a, &b| a.max(b));
    let grow = 0.2 * (hi - lo);
    let inside =
        |q: DVec3| q.x >= lo.x - grow.x && q.x <= hi.x + grow.x && q.y >= lo.y - grow.y && q.y <= hi.y + grow.y;
    Diagram {
        triangles: d.triangles.iter().filter(|(t, _)| t.iter().all(|&q| inside(q))).cloned().collect(),
        lines: d.lines.iter().filter(|l| inside(l.0) && inside(l.1)).cloned().collect(),
        dots: d.dots.iter().filter(|x| inside(x.0)).cloned().collect(),
        labels: d.labels.iter().filter(|x| inside(x.0)).cloned().collect(),
    }
}

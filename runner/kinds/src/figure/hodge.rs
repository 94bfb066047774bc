//! Figures 7.1–7.6: the Hodge–Helmholtz decomposition of discrete vector fields (thesis ch. 7).
//! Each figure draws the computed parts as arrows (one per face, tangent colour) over the
//! potentials u and w (blue–white–red, each scaled to max |·| = 1) and checks in the `data` table:
//!
//! - `orthogonality_*`: |⟨a, b⟩_{L²}| / |ξ|² of each pair of parts (reference 0: Thm 176 on a
//!   closed surface; with zero boundary values, §7.5.1, the derivation in
//!   [`geom::hodge::hodge_decomposition_zero_boundary`]);
//! - `pythagoras`: (|du|² + |δ(wω)|² + |v|²) / |ξ|² (reference 1: the parts sum to ξ and are
//!   orthogonal);
//! - `max_div_harmonic`, `max_rot_harmonic`: div_h v, rot_h v at interior vertices relative to
//!   max |ξ| times the mean edge length (reference 0, Thm 176);
//! - `arrows_normal_fraction_*`: the drawn arrows are tangent fields (reference 0);
//! - per figure, the thesis' claim about the picture against an independent reference (below).
//!
//! 7.1: the genus-2 pretzel, ξ = tangential part of the rotation field a × x of space (axis a
//! tilted in the x–z plane), the complete decomposition (w ∈ S*_h, [`CoexactSpace`]) whose
//! harmonic part spans the 2g = 4 fields around the handles; checked: Poincaré–Hopf, the index
//! sum of the critical points of u and of w is χ = −2.
//!
//! 7.2, 7.3: planar fields built from known potentials, ξ = ∇f_h + J∇g_h with f_h, g_h ∈ S_h
//! the interpolants. With zero boundary values (§7.5.1) the decomposition is then known exactly:
//! u = f_h − H(f_h), w = g_h − H(g_h) and v = ∇H(f_h) + J∇H(g_h), H the discrete harmonic
//! extension of the boundary values (computed by [`harmonic_extension`], an independent
//! solver) — because ∇H(f_h), J∇H(g_h) are L²-orthogonal to ∇φ_p and J∇φ_p of every interior
//! hat function. `u_defect`, `w_defect`, `harmonic_defect` are these differences (reference 0).
//! 7.2: a source (f = −exp(−|x − s|²/σ²)) and two vortices of opposite sense (g = ±exp(…)) on
//! [−1, 1]²; `source_error`, `vortex*_error` are the distances of the detected extrema of u, w
//! from the true centres (reference 0 within the mesh size). 7.3: the incompressible potential
//! flow around a cylinder of radius ½ (stream function (r − R²/r) sin θ) plus two vortices
//! behind it (Gaussian stream functions ±a exp(−|x − c|²/σ²)) on the annulus ½ ≤ r ≤ 2.5; ξ is
//! discretely divergence-free (div*_h J∇g_h = rot*_h ∇g_h = 0, Lemma 167, Thm 163), so
//! `rotation_free_fraction` |∇u| / |ξ| is 0 to rounding (the thesis: "the rotation-free component
//! of the incompressible flow vanishes").
//!
//! 7.6: ξ(z) = z³ (as printed) sampled at face centroids on the unit disk. Smooth decomposition
//! with zero boundary values (derived here: ∇u₀ + J∇w₀ = z³ for u₀ = (x⁴ − y⁴)/2,
//! w₀ = xy(x² + y²); the boundary values of u₀, w₀ on r = 1 are cos 2θ/2 and sin 2θ/2, whose
//! harmonic extensions (x² − y²)/2, xy give ∇ + J∇ = (x, −y) + (−x, y) = 0): u = (x² − y²)(r² − 1)/2,
//! w = xy(r² − 1) and v = 0. `u_error`, `w_error` are max |u_h − u| / max |u| (reference 0,
//! O(h²)); `harmonic_fraction` |v| / |ξ| (reference 0); `field_index` the winding number of ξ
//! along the ring of faces around the centre (reference 3).

use glam::DVec3;

use geom::hodge::{
    self, critical_points, harmonic_extension, hodge_decomposition, hodge_decomposition_zero_boundary, CoexactSpace,
    CriticalKind, FaceField, HodgeDecomposition,
};
use geom::surfaces;
use geom::Surface;

use super::common::{check, options, panel_size, render_mesh, Grid, BACKGROUND, SURFACE};
use crate::hodge::vertex_average;
use polycmc_engine::kind::{in_range, KindError, PointOutput, Rejection};
use polycmc_engine::params;
use polycmc_render::{
    compose, draw_scene, Arrows, ColourMap, Image, Mesh, Panel, Polyline, ScalarField, Scene, Values, View, Wireframe,
};

params! {
    /// Parameters of Fig. 7.1.
    pub struct PretzelField {
        /// Panel width and height in pixels.
        size: u32 = 920,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Squares per unit edge of the pretzel.
        pretzel: usize = 2,
    }
}

impl PretzelField {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        in_range("pretzel", self.pretzel, 1..=8)
    }
}

/// A decomposed field on its surface, with the vertex values of w for drawing.
pub(super) struct Decomposed {
    pub surface: Surface,
    pub field: FaceField,
    pub parts: HodgeDecomposition,
    pub w_vertex: Vec<f64>,
}

const POTENTIAL_LABEL: &str = "u, w / max|·|";

/// The rows every decomposition figure checks (module doc).
pub(super) fn check_parts(out: &mut PointOutput, d: &Decomposed) {
    let (m, pos) = (&d.surface.mesh, &d.surface.positions);
    let ip = |a: &[DVec3], b: &[DVec3]| hodge::face_inner_product(m, pos, a, b);
    let total = ip(&d.field, &d.field);
    let parts = &d.parts;
    let source = "Thm 176 / §7.5.1: the three parts are L²-orthogonal";
    for (name, a, b) in [
        ("orthogonality_exact_coexact", &parts.exact, &parts.coexact),
        ("orthogonality_exact_harmonic", &parts.exact, &parts.harmonic),
        ("orthogonality_coexact_harmonic", &parts.coexact, &parts.harmonic),
    ] {
        check(out, 0, name, ip(a, b).abs() / total, 0.0, source);
    }
    let energy =
        ip(&parts.exact, &parts.exact) + ip(&parts.coexact, &parts.coexact) + ip(&parts.harmonic, &parts.harmonic);
    check(out, 0, "pythagoras", energy / total, 1.0, "ξ = du + δ(wω) + v with orthogonal parts (Thm 176)");
    let interior_max = |v: Vec<f64>| {
        (0..m.vertex_count()).filter(|&q| !m.is_boundary_vertex(q)).map(|q| v[q].abs()).fold(0.0, f64::max)
    };
    // div_h, rot_h are integrated (Def. 161/165): their scale is |ξ| times an edge length.
    let scale = d.field.iter().fold(0.0f64, |a, v| a.max(v.length())) * mesh_size(&d.surface);
    let div = interior_max(hodge::divergence(m, pos, &parts.harmonic)) / scale;
    let rot = interior_max(hodge::rotation(m, pos, &parts.harmonic)) / scale;
    check(out, 0, "max_div_harmonic", div, 0.0, "Thm 176: div_h v = 0 at interior vertices");
    check(out, 0, "max_rot_harmonic", rot, 0.0, "Thm 176: rot_h v = 0 at interior vertices");
}

/// |a − b|_∞ over two vertex functions.
fn max_difference(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}

fn max_abs(a: &[f64]) -> f64 {
    a.iter().fold(0.0, |m, x| m.max(x.abs()))
}

fn normalized(f: &[f64]) -> Vec<f64> {
    let m = max_abs(f).max(f64::MIN_POSITIVE);
    f.iter().map(|x| x / m).collect()
}

/// One arrow per cell of a cubic grid of side `spacing` (the first face, in face order, whose
/// centroid lies in the cell), `scale` world lengths per field unit.
fn face_arrows(mesh: &Mesh, field: &[DVec3], spacing: f64, scale: f64) -> Arrows {
    let all = Arrows::at_faces(mesh, field);
    let mut seen = std::collections::BTreeSet::new();
    let keep: Vec<usize> =
        (0..all.base.len()).filter(|&i| seen.insert((all.base[i] / spacing).floor().as_i64vec3().to_array())).collect();
    let pick = |v: &[DVec3]| keep.iter().map(|&i| v[i]).collect::<Vec<_>>();
    Arrows { base: pick(&all.base), vector: pick(&all.vector), normal: pick(&all.normal), scale, width: 1.2, ..all }
}

/// The panels of a decomposition figure in the thesis' order (rotation-free, divergence-free,
/// harmonic, original), each with the arrows of that part; u and w colour their panels.
pub(super) fn panels(
    size: u32,
    d: &Decomposed,
    view: &View,
    arrows: f64,
    curves: &[Polyline],
    out: &mut PointOutput,
) -> Vec<Panel> {
    let mesh = render_mesh(&d.surface);
    let (lo, hi) = mesh.bounds();
    let spacing = (hi - lo).max_element() / arrows;
    // One scale for all four panels: the longest arrow of any part is 0.9 cells long.
    let top = [&d.parts.exact, &d.parts.coexact, &d.parts.harmonic, &d.field]
        .iter()
        .flat_map(|f| f.iter().map(|v| v.length()))
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    let scale = 0.9 * spacing / top;
    let camera = view.camera(&mesh.positions);
    let field0 = ScalarField::new(Values::Vertex(vec![-1.0, 1.0]), ColourMap::Diverging, POTENTIAL_LABEL);
    let parts = [
        ("rotation-free ∇u", &d.parts.exact, Some(normalized(&d.parts.u))),
        ("divergence-free J∇w", &d.parts.coexact, Some(normalized(&d.w_vertex))),
        ("harmonic", &d.parts.harmonic, None),
        ("original field", &d.field, None),
    ];
    parts
        .into_iter()
        .enumerate()
        .map(|(k, (caption, field, potential))| {
            let arrows = face_arrows(&mesh, field, spacing, scale);
            let name = ["exact", "coexact", "harmonic", "field"][k];
            check(
                out,
                k,
                &format!("arrows_normal_fraction_{name}"),
                arrows.normal_fraction(),
                0.0,
                "tangent fields (§7.1)",
            );
            let scalar = potential.map(|v| ScalarField { values: Values::Vertex(v), ..field0.clone() });
            let mut scene = Scene { colour: SURFACE, ..Scene::new(&mesh) }.arrows(&arrows).curves(curves);
            if let Some(s) = &scalar {
                scene = scene.scalar(s);
            }
            let scene = scene.wireframe(Wireframe { colour: [0.55, 0.55, 0.6], width: 0.4 });
            Panel { image: draw_scene(&scene, &camera, &options(size)), caption: caption.into() }
        })
        .collect()
}

pub(super) fn compose_decomposition(panels: &[Panel], title: &str) -> Image {
    let bar = ScalarField::new(Values::Vertex(vec![-1.0, 1.0]), ColourMap::Diverging, POTENTIAL_LABEL);
    compose(panels, 2, Some(title), Some(&bar), BACKGROUND)
}

/// Axis of the rotation of Fig. 7.1: in the x–z plane, 30° from the pretzel's long axis.
const ROTATION_AXIS: DVec3 = DVec3::new(0.866_025_403_784_438_6, 0.0, 0.5);

/// Figure 7.1.
pub(super) fn pretzel_rotation(p: &PretzelField, out: &mut PointOutput) -> Result<Image, KindError> {
    let surface = surfaces::pretzel(1.0, p.pretzel, 3)?;
    let (m, pos) = (&surface.mesh, &surface.positions);
    let raw: Vec<DVec3> = (0..m.face_count()).map(|f| ROTATION_AXIS.cross(centroid(&surface, f))).collect();
    let field = hodge::tangential_part(m, pos, &raw);
    let parts = hodge_decomposition(m, pos, &field, CoexactSpace::NonConforming)?;
    let w_vertex = vertex_average(&surface, &parts.w);
    let d = Decomposed { surface, field, parts, w_vertex };
    check_parts(out, &d);
    let chi = d.surface.mesh.euler_characteristic() as f64;
    for (name, f) in [("index_sum_u", &d.parts.u), ("index_sum_w", &d.w_vertex)] {
        let sum: i32 = critical_points(&d.surface.mesh, f).iter().map(|c| c.index).sum();
        check(out, 0, name, f64::from(sum), chi, "Poincaré–Hopf on the genus-2 pretzel: χ = −2");
    }
    let panels = panels(p.size, &d, &View::new(-70.0, 55.0, ""), 18.0, &[], out);
    Ok(compose_decomposition(&panels, "Fig. 7.1: a rotation of space on the pretzel"))
}

fn centroid(s: &Surface, f: usize) -> DVec3 {
    s.mesh.face(f).iter().map(|&v| s.positions[v]).sum::<DVec3>() / 3.0
}

/// ξ = ∇f_h + J∇g_h on a planar surface with the exact-decomposition checks of the module doc.
pub(super) fn from_potentials(
    out: &mut PointOutput,
    surface: Surface,
    f: &dyn Fn(DVec3) -> f64,
    g: &dyn Fn(DVec3) -> f64,
) -> Result<Decomposed, KindError> {
    let (m, pos) = (&surface.mesh, &surface.positions);
    let fh: Vec<f64> = pos.iter().map(|&q| f(q)).collect();
    let gh: Vec<f64> = pos.iter().map(|&q| g(q)).collect();
    let (df, jg) = (hodge::gradient(m, pos, &fh), hodge::cogradient(m, pos, &gh));
    let field: FaceField = df.iter().zip(&jg).map(|(a, b)| *a + *b).collect();
    let parts = hodge_decomposition_zero_boundary(m, pos, &field)?;
    let (hf, hg) = (harmonic_extension(m, pos, f)?, harmonic_extension(m, pos, g)?);
    let u_ref: Vec<f64> = fh.iter().zip(&hf).map(|(a, b)| a - b).collect();
    let w_ref: Vec<f64> = gh.iter().zip(&hg).map(|(a, b)| a - b).collect();
    let source = "§7.5.1 zero boundary values: u = f_h − H(f_h), w = g_h − H(g_h) (harmonic_extension)";
    let scale = max_abs(&fh).max(max_abs(&gh));
    check(out, 0, "u_defect", max_difference(&parts.u, &u_ref) / scale, 0.0, source);
    check(out, 0, "w_defect", max_difference(&parts.w, &w_ref) / scale, 0.0, source);
    let (dh, jh) = (hodge::gradient(m, pos, &hf), hodge::cogradient(m, pos, &hg));
    let top = field.iter().fold(0.0f64, |a, v| a.max(v.length()));
    let harmonic = (0..m.face_count()).map(|t| (parts.harmonic[t] - dh[t] - jh[t]).length()).fold(0.0, f64::max);
    check(out, 0, "harmonic_defect", harmonic / top, 0.0, "v = ∇H(f_h) + J∇H(g_h)");
    let w_vertex = parts.w.clone();
    Ok(Decomposed { surface, field, parts, w_vertex })
}

pub(super) fn gaussian(c: [f64; 2], sigma: f64) -> impl Fn(DVec3) -> f64 {
    move |q: DVec3| (-((q.x - c[0]).powi(2) + (q.y - c[1]).powi(2)) / (sigma * sigma)).exp()
}

/// The extremum (minimum or maximum) of `f` nearest to `c` among the critical points, and its distance to c.
pub(super) fn extremum_error(s: &Surface, f: &[f64], kind: CriticalKind, c: [f64; 2]) -> f64 {
    let target = DVec3::new(c[0], c[1], 0.0);
    critical_points(&s.mesh, f)
        .iter()
        .filter(|cp| cp.kind == kind)
        .map(|cp| s.positions[cp.vertex].distance(target))
        .fold(f64::INFINITY, f64::min)
}

/// A vertical line through the centre of a generating potential (the thesis' "three lines").
fn centre_line(c: [f64; 2], colour: [f32; 3]) -> Polyline {
    Polyline::new(vec![DVec3::new(c[0], c[1], 0.0), DVec3::new(c[0], c[1], 0.6)], colour)
}

/// Mean edge length of a surface.
pub(super) fn mesh_size(s: &Surface) -> f64 {
    let m = &s.mesh;
    (0..m.edge_count()).map(|e| m.edge_vertices(e)).map(|[a, b]| s.positions[a].distance(s.positions[b])).sum::<f64>()
        / m.edge_count() as f64
}

const SOURCE: [f64; 2] = [-0.45, -0.3];
const VORTEX_CCW: [f64; 2] = [0.4, 0.35];
const VORTEX_CW: [f64; 2] = [0.3, -0.45];

/// Figure 7.2.
pub(super) fn test_field(p: &Grid, out: &mut PointOutput) -> Result<Image, KindError> {
    let mut s = surfaces::rectangle_grid(2.0, 2.0, p.grid, p.grid, surfaces::DiagonalPattern::Alternating)?;
    s.positions.iter_mut().for_each(|q| *q -= DVec3::new(1.0, 1.0, 0.0));
    let sigma = 0.3;
    let (src, ccw, cw) = (gaussian(SOURCE, sigma), gaussian(VORTEX_CCW, sigma), gaussian(VORTEX_CW, sigma));
    let f = move |q: DVec3| -src(q);
    let g = move |q: DVec3| ccw(q) - cw(q);
    let d = from_potentials(out, s, &f, &g)?;
    check_parts(out, &d);
    let h = mesh_size(&d.surface) * std::f64::consts::SQRT_2;
    let why = "§7.5.2: the extrema of u, w locate the generating potentials' centres (within the mesh size)";
    check(out, 0, "source_error", extremum_error(&d.surface, &d.parts.u, CriticalKind::Minimum, SOURCE), 0.0, why);
    check(
        out,
        1,
        "vortex_ccw_error",
        extremum_error(&d.surface, &d.parts.w, CriticalKind::Maximum, VORTEX_CCW),
        0.0,
        why,
    );
    check(
        out,
        1,
        "vortex_cw_error",
        extremum_error(&d.surface, &d.parts.w, CriticalKind::Minimum, VORTEX_CW),
        0.0,
        why,
    );
    check(out, 0, "mesh_size", h, h, "diagonal of a grid square: the tolerance of the centre errors");
    let curves = [
        centre_line(SOURCE, [0.1, 0.5, 0.1]),
        centre_line(VORTEX_CCW, [0.1, 0.5, 0.1]),
        centre_line(VORTEX_CW, [0.1, 0.5, 0.1]),
    ];
    let panels = panels(p.size, &d, &View::new(-90.0, 90.0, ""), 14.0, &curves, out);
    let title = "Fig. 7.2: a source and two vortices (green bars: the potentials' centres)";
    Ok(compose_decomposition(&panels, title))
}

/// Cylinder radius and outer radius of the annulus of Fig. 7.3.
const CYLINDER: f64 = 0.5;
const OUTER: f64 = 2.5;
const WAKE: [[f64; 2]; 2] = [[1.1, 0.45], [1.1, -0.45]];

/// The annulus CYLINDER ≤ r ≤ OUTER: `4n` sectors, `n` rings graded like r (square-ish cells).
fn annulus(n: usize) -> Result<Surface, KindError> {
    let sectors = 4 * n;
    let rings = n;
    let ratio = (OUTER / CYLINDER).powf(1.0 / rings as f64);
    let mut positions = Vec::new();
    for j in 0..=rings {
        let r = CYLINDER * ratio.powi(j as i32);
        positions.extend((0..sectors).map(|i| {
            let (s, c) = (std::f64::consts::TAU * i as f64 / sectors as f64).sin_cos();
            DVec3::new(r * c, r * s, 0.0)
        }));
    }
    let id = |i: usize, j: usize| j * sectors + i % sectors;
    let mut faces = Vec::new();
    for j in 0..rings {
        for i in 0..sectors {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            faces.extend([[a, b, c], [a, c, d]]);
        }
    }
    Ok(Surface::new(positions, faces)?)
}

/// Figure 7.3.
pub(super) fn cylinder_flow(p: &Grid, out: &mut PointOutput) -> Result<Image, KindError> {
    let s = annulus(p.grid)?;
    let sigma = 0.3;
    let (top, bottom) = (gaussian(WAKE[0], sigma), gaussian(WAKE[1], sigma));
    // Stream function ψ: uniform flow along +x around the cylinder (ψ = 0 on it), plus two
    // vortices behind it, clockwise above and counter-clockwise below (J∇ψ turns ∇ψ by +π/2).
    let psi = move |q: DVec3| {
        let r2 = (q.x * q.x + q.y * q.y).max(f64::MIN_POSITIVE);
        q.y * (1.0 - CYLINDER * CYLINDER / r2) - 0.35 * top(q) + 0.35 * bottom(q)
    };
    let d = from_potentials(out, s, &|_| 0.0, &psi)?;
    check_parts(out, &d);
    let m = &d.surface;
    let ip = |a: &[DVec3]| hodge::face_inner_product(&m.mesh, &m.positions, a, a);
    let fraction = (ip(&d.parts.exact) / ip(&d.field)).sqrt();
    check(
        out,
        0,
        "rotation_free_fraction",
        fraction,
        0.0,
        "ξ = J∇ψ_h is discretely divergence-free (Lemma 167, Thm 163)",
    );
    let h = mesh_size(m);
    let why = "§7.5: the extrema of w locate the vortices (within the mesh size)";
    check(out, 1, "vortex_top_error", extremum_error(m, &d.parts.w, CriticalKind::Minimum, WAKE[0]), 0.0, why);
    check(out, 1, "vortex_bottom_error", extremum_error(m, &d.parts.w, CriticalKind::Maximum, WAKE[1]), 0.0, why);
    check(out, 0, "mesh_size", 2.0 * h, 2.0 * h, "twice the mean edge length: the tolerance of the vortex errors");
    let all = panels(p.size, &d, &View::new(-90.0, 90.0, ""), 16.0, &[], out);
    // Thesis order: divergence-free (top), harmonic (middle), the flow (bottom); the vanishing
    // rotation-free part is in the data table.
    let shown: Vec<Panel> = all.into_iter().skip(1).collect();
    let bar = ScalarField::new(Values::Vertex(vec![-1.0, 1.0]), ColourMap::Diverging, "w / max|w|");
    Ok(compose(&shown, 3, Some("Fig. 7.3: incompressible flow around a cylinder"), Some(&bar), BACKGROUND))
}

/// Figure 7.6.
pub(super) fn index_three(p: &Grid, out: &mut PointOutput) -> Result<Image, KindError> {
    let s = surfaces::ParameterDomain::disk(1.0, p.grid, 8)?.flat_surface()?;
    let (m, pos) = (&s.mesh, &s.positions);
    let cube = |q: DVec3| DVec3::new(q.x.powi(3) - 3.0 * q.x * q.y * q.y, 3.0 * q.x * q.x * q.y - q.y.powi(3), 0.0);
    let field: FaceField = (0..m.face_count()).map(|f| cube(centroid(&s, f))).collect();
    let parts = hodge_decomposition_zero_boundary(m, pos, &field)?;
    let u_smooth: Vec<f64> = pos.iter().map(|q| 0.5 * (q.x * q.x - q.y * q.y) * (q.length_squared() - 1.0)).collect();
    let w_smooth: Vec<f64> = pos.iter().map(|q| q.x * q.y * (q.length_squared() - 1.0)).collect();
    let smooth = "smooth decomposition of z³ on the unit disk with zero boundary values (module doc)";
    check(out, 0, "u_error", max_difference(&parts.u, &u_smooth) / max_abs(&u_smooth), 0.0, smooth);
    check(out, 1, "w_error", max_difference(&parts.w, &w_smooth) / max_abs(&w_smooth), 0.0, smooth);
    let ip = |a: &[DVec3]| hodge::face_inner_product(m, pos, a, a);
    check(out, 2, "harmonic_fraction", (ip(&parts.harmonic) / ip(&field)).sqrt(), 0.0, smooth);
    check(
        out,
        3,
        "field_index",
        winding_number(&s, &field, p.grid / 2, p.grid),
        3.0,
        "z ↦ z³ has index 3 at 0 (thesis §7.5.2)",
    );
    let w_vertex = parts.w.clone();
    let d = Decomposed { surface: s, field, parts, w_vertex };
    check_parts(out, &d);
    let panels = panels(p.size, &d, &View::new(-90.0, 90.0, ""), 14.0, &[], out);
    Ok(compose_decomposition(&panels, "Fig. 7.6: the index-3 singularity z^3"))
}

/// Winding number of a face field along the band of faces between rings `ring` and `ring + 1`
/// of a ring disk ([`surfaces::ParameterDomain::disk`]) with `rings` rings (faces in angle order of their centroids).
fn winding_number(s: &Surface, field: &[DVec3], ring: usize, rings: usize) -> f64 {
    let (lo, hi) = (ring as f64 / rings as f64 - 1e-9, (ring + 1) as f64 / rings as f64 + 1e-9);
    let mut faces: Vec<(f64, usize)> = (0..s.mesh.face_count())
        .filter(|&f| s.mesh.face(f).iter().all(|&v| (lo..=hi).contains(&s.positions[v].length())))
        .map(|f| {
            let c = centroid(s, f);
            (c.y.atan2(c.x), f)
        })
        .collect();
    faces.sort_by(|a, b| a.0.total_cmp(&b.0));
    let angles: Vec<f64> = faces.iter().map(|&(_, f)| field[f].y.atan2(field[f].x)).collect();
    let tau = std::f64::consts::TAU;
    let total: f64 = (0..angles.len())
        .map(|i| {
            let d = angles[(i + 1) % angles.len()] - angles[i];
            d - tau * (d / tau).round()
        })
        .sum();
    total / tau
}

//! Figures 7.1–7.6 (the Hodge–Helmholtz decomposition of discrete vector fields, thesis ch. 7)
//! and 8.2–8.12 (Rivara hierarchies, thesis ch. 8). Each decomposition figure draws the computed
//! parts as arrows (one per face, tangent colour) over the potentials u and w (blue–white–red,
//! each scaled to max |·| = 1) and checks in the `data` table:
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

use geom::hierarchy::{interpolate, level_map, NodeId, TriangleHierarchy};
use geom::hodge::{
    self, critical_points, harmonic_extension, hodge_decomposition, hodge_decomposition_zero_boundary, CoexactSpace,
    CriticalKind, FaceField, HodgeDecomposition,
};
use geom::surfaces;
use geom::Surface;

use super::{check, options, render_mesh, Figure, FigureParams, BACKGROUND, SURFACE};
use crate::hierarchy::{area, deviation, key_hierarchy, Shape};
use crate::hodge::vertex_average;
use polycmc_engine::kind::{KindError, PointOutput};
use polycmc_render::{
    compose, draw_scene, draw_text, Arrows, Canvas, ColourMap, Image, Mesh, Panel, Polyline, ScalarField, Scene,
    Values, View, Wireframe,
};

/// Draws a chapter 7 or 8 figure.
pub(super) fn draw(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
    match p.figure {
        Figure::Fig7_1 => pretzel_rotation(p, out),
        Figure::Fig7_2 => test_field(p, out),
        Figure::Fig7_3 => cylinder_flow(p, out),
        _ => index_three(p, out),
    }
}

/// A decomposed field on its surface, with the vertex values of w for drawing.
struct Decomposed {
    surface: Surface,
    field: FaceField,
    parts: HodgeDecomposition,
    w_vertex: Vec<f64>,
}

const POTENTIAL_LABEL: &str = "u, w / max|·|";

/// The rows every decomposition figure checks (module doc).
fn check_parts(out: &mut PointOutput, d: &Decomposed) {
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
fn panels(
    p: &FigureParams,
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
            Panel { image: draw_scene(&scene, &camera, &options(p)), caption: caption.into() }
        })
        .collect()
}

fn compose_decomposition(panels: &[Panel], title: &str) -> Image {
    let bar = ScalarField::new(Values::Vertex(vec![-1.0, 1.0]), ColourMap::Diverging, POTENTIAL_LABEL);
    compose(panels, 2, Some(title), Some(&bar), BACKGROUND)
}

/// Axis of the rotation of Fig. 7.1: in the x–z plane, 30° from the pretzel's long axis.
const ROTATION_AXIS: DVec3 = DVec3::new(0.866_025_403_784_438_6, 0.0, 0.5);

/// Figure 7.1.
fn pretzel_rotation(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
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
    let panels = panels(p, &d, &View::new(-70.0, 55.0, ""), 18.0, &[], out);
    Ok(compose_decomposition(&panels, "Fig. 7.1: a rotation of space on the pretzel"))
}

fn centroid(s: &Surface, f: usize) -> DVec3 {
    s.mesh.face(f).iter().map(|&v| s.positions[v]).sum::<DVec3>() / 3.0
}

/// ξ = ∇f_h + J∇g_h on a planar surface with the exact-decomposition checks of the module doc.
fn from_potentials(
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

fn gaussian(c: [f64; 2], sigma: f64) -> impl Fn(DVec3) -> f64 {
    move |q: DVec3| (-((q.x - c[0]).powi(2) + (q.y - c[1]).powi(2)) / (sigma * sigma)).exp()
}

/// The extremum (minimum or maximum) of `f` nearest to `c` among the critical points, and its distance to c.
fn extremum_error(s: &Surface, f: &[f64], kind: CriticalKind, c: [f64; 2]) -> f64 {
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
fn mesh_size(s: &Surface) -> f64 {
    let m = &s.mesh;
    (0..m.edge_count()).map(|e| m.edge_vertices(e)).map(|[a, b]| s.positions[a].distance(s.positions[b])).sum::<f64>()
        / m.edge_count() as f64
}

const SOURCE: [f64; 2] = [-0.45, -0.3];
const VORTEX_CCW: [f64; 2] = [0.4, 0.35];
const VORTEX_CW: [f64; 2] = [0.3, -0.45];

/// Figure 7.2.
fn test_field(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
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
    let panels = panels(p, &d, &View::new(-90.0, 60.0, ""), 14.0, &curves, out);
    Ok(compose_decomposition(&panels, "Fig. 7.2: a source and two vortices"))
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
fn cylinder_flow(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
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
    let all = panels(p, &d, &View::new(-90.0, 90.0, ""), 16.0, &[], out);
    // Thesis order: divergence-free (top), harmonic (middle), the flow (bottom); the vanishing
    // rotation-free part is in the data table.
    let shown: Vec<Panel> = all.into_iter().skip(1).collect();
    let bar = ScalarField::new(Values::Vertex(vec![-1.0, 1.0]), ColourMap::Diverging, "w / max|w|");
    Ok(compose(&shown, 3, Some("Fig. 7.3: incompressible flow around a cylinder"), Some(&bar), BACKGROUND))
}

/// Figure 7.6.
fn index_three(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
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
    let panels = panels(p, &d, &View::new(-90.0, 60.0, ""), 14.0, &[], out);
    Ok(compose_decomposition(&panels, "Fig. 7.6: the index-3 singularity z³"))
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

// ── chapter 8: Rivara bisection (Alg. 177, §8.2) ──

/// Draws figure 8.2, 8.3, 8.4 or 8.5 (flat diagrams of a [`TriangleHierarchy`]).
pub(super) fn draw_rivara(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
    match p.figure {
        Figure::Fig8_2 => rivara_children(p, out),
        Figure::Fig8_3 => rivara_twice(p, out),
        Figure::Fig8_4 => rivara_step(p, out),
        _ => rivara_numbering(p, out),
    }
}

const REFINEMENT_EDGE: [f32; 3] = [0.85, 0.1, 0.1];
const MARKED: f64 = 0.55;
const CLOSURE: f64 = -0.45;

/// The leaf triangulation of `h` seen from above, faces coloured by `shade` (0 white, > 0 red,
/// < 0 blue), each leaf's refinement edge (opposite its first vertex) in red, inset towards
/// the leaf's centroid so that the two triangles at an edge show their own marks.
fn hierarchy_panel(
    p: &FigureParams,
    h: &TriangleHierarchy,
    shade: &[f64],
    caption: String,
) -> Result<Panel, KindError> {
    let s = h.leaf_surface()?;
    let mesh = render_mesh(&s);
    let leaves = h.leaves();
    let curves: Vec<Polyline> = leaves
        .iter()
        .map(|&n| {
            let [i, j, k] = h.vertices(n).map(|v| h.positions[v]);
            let c = (i + j + k) / 3.0;
            let inset = |q: DVec3| q + 0.12 * (c - q);
            Polyline { width: 2.5, ..Polyline::new(vec![inset(j), inset(k)], REFINEMENT_EDGE) }
        })
        .collect();
    let field = ScalarField::new(Values::Face(shade.to_vec()), ColourMap::Diverging, "").with_range(-1.0, 1.0);
    let scene =
        Scene::new(&mesh).scalar(&field).wireframe(Wireframe { colour: [0.1, 0.1, 0.15], width: 1.0 }).curves(&curves);
    let view = View { distance: 3.4, ..View::new(-90.0, 90.0, "") };
    Ok(Panel { image: draw_scene(&scene, &view.camera(&mesh.positions), &flat_options(p)), caption })
}

fn flat_options(p: &FigureParams) -> polycmc_render::RenderOptions {
    polycmc_render::RenderOptions { shading: polycmc_render::Shading::Flat, ..options(p) }
}

/// The triangle of Figs. 8.2/8.3/8.5: first vertex i at the top, refinement edge (j, k) below.
fn single_triangle() -> TriangleHierarchy {
    let positions = vec![DVec3::new(0.45, 0.85, 0.0), DVec3::new(0.0, 0.0, 0.0), DVec3::new(1.0, 0.0, 0.0)];
    TriangleHierarchy::from_marked_roots(positions, &[[0, 1, 2]])
}

fn midpoint(a: DVec3, b: DVec3) -> DVec3 {
    0.5 * (a + b)
}

fn triangle_area(h: &TriangleHierarchy, n: NodeId) -> f64 {
    let [a, b, c] = h.vertices(n).map(|v| h.positions[v]);
    0.5 * (b - a).cross(c - a).length()
}

/// Figure 8.2.
fn rivara_children(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
    let mut h = single_triangle();
    let mut panels = vec![hierarchy_panel(p, &h, &[0.0], "refinement edge".into())?];
    h.refine(&[0], &mut midpoint)?;
    let [c0, c1] = h.children(0).ok_or_else(|| KindError("the root was not bisected".into()))?;
    let [i, j, k] = h.vertices(0);
    let l = h.midpoint(j, k).ok_or_else(|| KindError("no vertex on the refinement edge".into()))?;
    check(
        out,
        1,
        "new_vertex_offset",
        h.positions[l].distance(midpoint(h.positions[j], h.positions[k])),
        0.0,
        "Alg. 177: the new vertex is the refinement edge's midpoint",
    );
    let half = "bisection halves the parent (flat, midpoint placement)";
    check(out, 1, "child0_area_ratio", triangle_area(&h, c0) / triangle_area(&h, 0), 0.5, half);
    check(out, 1, "child1_area_ratio", triangle_area(&h, c1) / triangle_area(&h, 0), 0.5, half);
    // Fig. 8.5: children {l, k, i} and {l, i, j}, so their refinement edges (opposite l) are the
    // parent's two other edges (k, i) and (i, j).
    let inherited = h.vertices(c0) == [l, k, i] && h.vertices(c1) == [l, i, j];
    check(out, 1, "children_inherit_edges", f64::from(u8::from(inherited)), 1.0, "§8.2: children {l, k, i}, {l, i, j}");
    panels.push(hierarchy_panel(p, &h, &[0.0; 2], "children".into())?);
    h.refine_uniformly(&mut midpoint)?;
    panels.push(hierarchy_panel(p, &h, &vec![0.0; h.leaves().len()], "next level".into())?);
    Ok(compose(&panels, 3, Some("Fig. 8.2: bisection at the refinement edge"), None, BACKGROUND))
}

/// Figure 8.3.
fn rivara_twice(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
    let mut h = single_triangle();
    let corners: Vec<DVec3> = h.positions.clone();
    let mut panels = vec![hierarchy_panel(p, &h, &[0.0], "level 0".into())?];
    for level in 1..=2 {
        h.refine_uniformly(&mut midpoint)?;
        panels.push(hierarchy_panel(p, &h, &vec![0.0; h.leaves().len()], format!("Rivara × {level}"))?);
    }
    // The 4-1 split of the same triangle: corners and the three edge midpoints.
    let mids = [midpoint(corners[1], corners[2]), midpoint(corners[2], corners[0]), midpoint(corners[0], corners[1])];
    let split_positions: Vec<DVec3> = corners.iter().chain(&mids).copied().collect();
    let split = Surface::new(split_positions.clone(), vec![[0, 5, 4], [5, 1, 3], [4, 3, 2], [3, 4, 5]])?;
    let four = TriangleHierarchy::from_marked_roots(split.positions.clone(), split.mesh.faces());
    panels.push(hierarchy_panel(p, &four, &[0.0; 4], "4-1 split".into())?);
    check(
        out,
        2,
        "vertices_after_two_steps",
        h.positions.len() as f64,
        split_positions.len() as f64,
        "Fig. 8.3: two Rivara steps insert the vertices of a 4-1 split",
    );
    let offset = h
        .positions
        .iter()
        .map(|q| split_positions.iter().map(|r| q.distance(*r)).fold(f64::INFINITY, f64::min))
        .fold(0.0, f64::max);
    check(out, 2, "vertex_set_offset", offset, 0.0, "Fig. 8.3: the same vertices as the 4-1 split");
    check(out, 2, "conforming", f64::from(u8::from(h.is_conforming())), 1.0, "Alg. 177 ends conforming");
    Ok(compose(&panels, 4, Some("Fig. 8.3: two Rivara steps and the 4-1 split"), None, BACKGROUND))
}

/// Smallest corner angle (radians) of the leaves of `h`.
fn min_angle(h: &TriangleHierarchy) -> f64 {
    h.leaves()
        .iter()
        .flat_map(|&n| {
            let q = h.vertices(n).map(|v| h.positions[v]);
            (0..3).map(move |i| (q[(i + 1) % 3] - q[i]).angle_between(q[(i + 2) % 3] - q[i]))
        })
        .fold(f64::INFINITY, f64::min)
}

/// Figure 8.4: a 4 × 3 grid, two triangles marked, one step of Alg. 177.
fn rivara_step(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
    let grid = surfaces::rectangle_grid(4.0, 3.0, 4, 3, surfaces::DiagonalPattern::Alternating)?;
    let mut h = TriangleHierarchy::from_surface(&grid);
    let marked: Vec<NodeId> = vec![9, 14];
    let before: Vec<f64> = (0..h.root_count()).map(|n| if marked.contains(&n) { MARKED } else { 0.0 }).collect();
    let angle0 = min_angle(&h);
    let mut panels = vec![hierarchy_panel(p, &h, &before, "marked".into())?];
    h.refine(&marked, &mut midpoint)?;
    let shade: Vec<f64> = h
        .leaves()
        .iter()
        .map(|&n| {
            let (root, steps) = h.path(n);
            match (marked.contains(&root), steps.is_empty()) {
                (_, true) => 0.0,
                (true, false) => MARKED,
                (false, false) => CLOSURE,
            }
        })
        .collect();
    panels.push(hierarchy_panel(p, &h, &shade, "after one step".into())?);
    let s = h.leaf_surface()?;
    check(out, 1, "conforming", f64::from(u8::from(h.is_conforming())), 1.0, "Alg. 177: the result is conforming");
    check(out, 1, "euler_characteristic", s.mesh.euler_characteristic() as f64, 1.0, "a refined disk stays a disk");
    let used: std::collections::BTreeSet<usize> = h.leaves().iter().flat_map(|&n| h.vertices(n)).collect();
    check(out, 1, "all_vertices_used", used.len() as f64, h.positions.len() as f64, "no hanging vertex");
    let margin = (0.5 - min_angle(&h) / angle0).max(0.0);
    check(out, 1, "angle_bound_margin", margin, 0.0, "§8.1: angles stay ≥ half the smallest initial angle (0 = holds)");
    Ok(compose(&panels, 2, Some("Fig. 8.4: one Rivara step"), None, BACKGROUND))
}

/// Figure 8.5: the children {l, k, i}, {l, i, j} of {i, j, k} with their vertex numbers 1, 2, 3;
/// the refinement edge is opposite vertex 1.
fn rivara_numbering(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
    let mut h = single_triangle();
    let mut panels = Vec::new();
    for step in 0..2 {
        if step == 1 {
            h.refine(&[0], &mut midpoint)?;
        }
        let leaves = h.leaves();
        let mut panel =
            hierarchy_panel(p, &h, &vec![0.0; leaves.len()], ["{i, j, k}", "{l, k, i}, {l, i, j}"][step].into())?;
        label_corners(p, &h, &leaves, &mut panel.image)?;
        panels.push(panel);
    }
    // Eq. 8.1: the level maps send each child's corners to their barycentric coordinates in the
    // parent; the points they give coincide with the child's vertices (flat, midpoint placement).
    let parent = h.vertices(0).map(|v| h.positions[v]);
    let children = h.children(0).ok_or_else(|| KindError("the root was not bisected".into()))?;
    let mut offset: f64 = 0.0;
    for (which, &c) in children.iter().enumerate() {
        for (corner, &v) in h.vertices(c).iter().enumerate() {
            let mut e = [0.0; 3];
            e[corner] = 1.0;
            let b = level_map(which, e);
            let q = b[0] * parent[0] + b[1] * parent[1] + b[2] * parent[2];
            offset = offset.max(q.distance(h.positions[v]));
        }
    }
    check(out, 1, "level_map_offset", offset, 0.0, "eq. 8.1 level maps (children in the order of Fig. 8.5)");
    Ok(compose(&panels, 2, Some("Fig. 8.5: refinement edge opposite 1"), None, BACKGROUND))
}

/// Writes 1, 2, 3 inside each leaf near its first, second and third vertex.
fn label_corners(p: &FigureParams, h: &TriangleHierarchy, leaves: &[NodeId], img: &mut Image) -> Result<(), KindError> {
    let s = h.leaf_surface()?;
    let view = View { distance: 3.4, ..View::new(-90.0, 90.0, "") };
    let canvas = Canvas::new(&view.camera(&s.positions), &flat_options(p));
    for &n in leaves {
        let q = h.vertices(n).map(|v| h.positions[v]);
        let c = (q[0] + q[1] + q[2]) / 3.0;
        for (k, &corner) in q.iter().enumerate() {
            if let Some((x, y)) = canvas.pixel_of(corner + 0.3 * (c - corner)) {
                let size = (p.size / 14).max(9);
                draw_text(
                    img,
                    x as i64 - size as i64 / 4,
                    y as i64 - size as i64 / 2,
                    &(k + 1).to_string(),
                    size,
                    [20, 20, 120, 255],
                );
            }
        }
    }
    Ok(())
}

// ── chapter 8: view-dependent hierarchies (§8.4) ──

/// Draws figure 8.9, 8.10 or 8.12.
pub(super) fn draw_view_dependent(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
    match p.figure {
        Figure::Fig8_9 => sphere_keyframes(p, out),
        Figure::Fig8_10 => front_and_back(p, out),
        _ => two_parameter_family(p, out),
    }
}

const CAMERA_MARK: [f32; 3] = [0.1, 0.45, 0.85];

/// The leaves of `h` from `view`, with a line from `camera` (if any) towards the centre, framed
/// to hold the shape and the points `frame`.
fn leaf_panel(
    p: &FigureParams,
    h: &TriangleHierarchy,
    view: &View,
    camera: Option<DVec3>,
    frame: &[DVec3],
    caption: String,
) -> Result<Panel, KindError> {
    let mesh = render_mesh(&h.leaf_surface()?);
    let curves: Vec<Polyline> = camera
        .into_iter()
        .map(|c| Polyline { width: 3.0, ..Polyline::new(vec![2.4 * c, 1.15 * c], CAMERA_MARK) })
        .collect();
    let scene = Scene { colour: SURFACE, ..Scene::new(&mesh) }
        .wireframe(Wireframe { colour: [0.2, 0.2, 0.3], width: 0.6 })
        .curves(&curves);
    let framed: Vec<DVec3> = mesh.positions.iter().chain(frame).copied().collect();
    Ok(Panel { image: draw_scene(&scene, &view.camera(&framed), &options(p)), caption })
}

/// (root, path) of every node of `h`: its place in the infinite Rivara hierarchy (Thm 179).
fn topological_nodes(h: &TriangleHierarchy) -> std::collections::BTreeSet<(NodeId, Vec<usize>)> {
    (0..h.node_count()).map(|n| h.path(n)).collect()
}

/// Figure 8.9: two keyframes of the unit sphere refined where they face their cameras, and the
/// interpolation at the midpoint time (Thm 180 with weights ½, ½).
fn sphere_keyframes(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
    let cameras = [DVec3::new(1.0, -0.6, 0.3).normalize(), DVec3::new(-0.6, 1.0, 0.3).normalize()];
    let keys: Vec<TriangleHierarchy> =
        cameras.iter().map(|&c| key_hierarchy(Shape::Sphere, Some(c), p.tolerance)).collect::<Result<_, _>>()?;
    let refs: Vec<&TriangleHierarchy> = keys.iter().collect();
    let middle = interpolate(&refs, &[0.5, 0.5])?;
    // Thm 180: the interpolated hierarchy is the union of the keys' trees; a forest with N nodes
    // over R roots has (N + R)/2 leaves.
    let union: std::collections::BTreeSet<_> = keys.iter().flat_map(topological_nodes).collect();
    let expected = (union.len() + middle.root_count()) / 2;
    check(out, 1, "union_leaves", middle.leaves().len() as f64, expected as f64, "Thm 180: the union of the key trees");
    check(
        out,
        1,
        "conforming",
        f64::from(u8::from(middle.is_conforming())),
        1.0,
        "Thm 179: keys refined by Rivara stay compatible",
    );
    for (i, key) in keys.iter().enumerate() {
        let mut w = [0.0; 2];
        w[i] = 1.0;
        let end = area(&interpolate(&refs, &w)?)?;
        let defect = (end - area(key)?).abs() / area(key)?;
        check(
            out,
            if i == 0 { 0 } else { 2 },
            &format!("key{i}_area_defect"),
            defect,
            0.0,
            "Thm 180: at a key's weight the union has the key's shape",
        );
    }
    let view = View { distance: 3.0, ..View::new(-10.0, 20.0, "") };
    let frame = cameras.map(|c| 2.4 * c);
    let panels = vec![
        leaf_panel(p, &keys[0], &view, Some(cameras[0]), &frame, format!("t₁: {}", keys[0].leaves().len()))?,
        leaf_panel(p, &middle, &view, None, &frame, format!("t: {}", middle.leaves().len()))?,
        leaf_panel(p, &keys[1], &view, Some(cameras[1]), &frame, format!("t₂: {}", keys[1].leaves().len()))?,
    ];
    Ok(compose(&panels, 3, Some("Fig. 8.9: view-dependent keyframes, interpolated"), None, BACKGROUND))
}

/// Figure 8.10: an ellipsoid refined only where it faces the camera, seen from behind (coarse)
/// and from the camera (fine).
fn front_and_back(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
    let camera = DVec3::X;
    let h = key_hierarchy(Shape::Ellipsoid, Some(camera), p.tolerance)?;
    let facing = |n: NodeId| h.vertices(n).iter().any(|&v| h.positions[v].normalize().dot(camera) > 0.0);
    let leaves = h.leaves();
    let front = leaves.iter().filter(|&&n| facing(n)).map(|&n| deviation(&h, n, Shape::Ellipsoid)).fold(0.0, f64::max);
    check(
        out,
        1,
        "front_deviation_margin",
        (front - p.tolerance).max(0.0),
        0.0,
        "§8.4: leaves facing the camera meet the tolerance (0 = all do)",
    );
    let back = leaves.iter().filter(|&&n| !facing(n)).map(|&n| deviation(&h, n, Shape::Ellipsoid)).fold(0.0, f64::max);
    let ico = key_hierarchy(Shape::Ellipsoid, None, 1.0 - 1e-9)?;
    let coarse = ico.leaves().iter().map(|&n| deviation(&ico, n, Shape::Ellipsoid)).fold(0.0, f64::max);
    check(out, 0, "back_deviation", back, coarse, "the back keeps (at most) the root icosahedron's deviation");
    let panels = vec![
        leaf_panel(p, &h, &View::new(180.0, 15.0, ""), None, &[], "back: coarse".into())?,
        leaf_panel(p, &h, &View::new(0.0, 15.0, ""), None, &[], "from the camera".into())?,
    ];
    Ok(compose(&panels, 2, Some("Fig. 8.10: view-dependent hierarchy"), None, BACKGROUND))
}

/// Figure 8.12: keys at the corners (ellipsoid, cushion = superellipsoid, star, bone) and the
/// centre (sphere) of the parameter square, split into the four triangles (corner, next corner,
/// centre); each key refined uniformly to `tolerance` (different combinatorics). The 3 × 3
/// panels show H(b) = b₁H₁ + b₂H₂ + b₃H₃ (eq. 8.5) at the corners, edge midpoints and centre.
fn two_parameter_family(p: &FigureParams, out: &mut PointOutput) -> Result<Image, KindError> {
    let shapes = [Shape::Ellipsoid, Shape::Superellipsoid, Shape::Star, Shape::Bone, Shape::Sphere];
    let keys: Vec<TriangleHierarchy> =
        shapes.iter().map(|&s| key_hierarchy(s, None, 2.0 * p.tolerance)).collect::<Result<_, _>>()?;
    // Corners of the square, counter-clockwise from (0, 0); key 4 at (½, ½).
    let corners = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
    // H at a domain point given as weights on the three keys of domain triangle t.
    let at = |t: usize, b: [f64; 3]| -> Result<TriangleHierarchy, KindError> {
        let refs = [&keys[t], &keys[(t + 1) % 4], &keys[4]];
        Ok(interpolate(&refs, &b)?)
    };
    let view = View { distance: 3.0, ..View::new(-50.0, 25.0, "") };
    let mut panels = Vec::new();
    let mut worst_key: f64 = 0.0;
    let mut worst_union: f64 = 0.0;
    for j in (0..3).rev() {
        for i in 0..3 {
            let (x, y) = (i as f64 / 2.0, j as f64 / 2.0);
            // The domain triangle holding (x, y) and its barycentric coordinates there.
            let t = (0..4)
                .find(|&t| barycentric(corners[t], corners[(t + 1) % 4], [x, y]).iter().all(|&b| b >= -1e-12))
                .unwrap_or(0);
            let b = barycentric(corners[t], corners[(t + 1) % 4], [x, y]);
            let h = at(t, b)?;
            let union: std::collections::BTreeSet<_> =
                [&keys[t], &keys[(t + 1) % 4], &keys[4]].iter().flat_map(|k| topological_nodes(k)).collect();
            worst_union =
                worst_union.max((h.leaves().len() as f64 - ((union.len() + h.root_count()) / 2) as f64).abs());
            if let Some(k) = b.iter().position(|&w| w == 1.0) {
                let key = [t, (t + 1) % 4, 4][k];
                worst_key = worst_key.max((area(&h)? - area(&keys[key])?).abs() / area(&keys[key])?);
            }
            panels.push(leaf_panel(p, &h, &view, None, &[], format!("({x}, {y}): {}", h.leaves().len()))?);
        }
    }
    check(out, 0, "key_area_defect", worst_key, 0.0, "eq. 8.5: at a domain vertex H(b) is that vertex's key");
    check(out, 0, "union_leaves_defect", worst_union, 0.0, "Thm 180: H(b) lives on the union of its three keys' trees");
    // Continuity across the interior domain edge from corner 1 to the centre: the same point
    // from both adjacent triangles gives the same surface (areas agree), although the two unions
    // differ in combinatorics.
    let left = at(0, [0.0, 0.5, 0.5])?;
    let right = at(1, [0.5, 0.0, 0.5])?;
    let jump = (area(&left)? - area(&right)?).abs() / area(&left)?;
    check(out, 1, "edge_area_jump", jump, 0.0, "Thm 180 / Fig. 8.12: continuous across domain edges");
    let conforming = f64::from(u8::from(left.is_conforming() && right.is_conforming()));
    check(out, 1, "conforming", conforming, 1.0, "Thm 179: keys with the same marked roots stay compatible");
    Ok(compose(&panels, 3, Some("Fig. 8.12: a two-parameter family of hierarchies"), None, BACKGROUND))
}

/// Barycentric coordinates of `q` in the domain triangle (a, b, centre (½, ½)).
fn barycentric(a: [f64; 2], b: [f64; 2], q: [f64; 2]) -> [f64; 3] {
    let c = [0.5, 0.5];
    let det = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
    let lb = ((q[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (q[1] - a[1])) / det;
    let lc = ((b[0] - a[0]) * (q[1] - a[1]) - (q[0] - a[0]) * (b[1] - a[1])) / det;
    [1.0 - lb - lc, lb, lc]
}

//! Figure 4.3: a free-boundary problem as a family of Dirichlet problems (thesis §4.6, Alg. 104;
//! geom's `conjugation::box_member`, whose module doc derives the construction).
//!
//! Schwarz P's piece in the octant of a cube meets the six faces at right angles; its conjugate
//! is bounded by the skew hexagon of box edges with z edges of length t (x and y edges 1). Every
//! t is a Dirichlet problem (computed on its half, a right-angled pentagon, with side vertices
//! sliding on their lines), whose conjugate solves the free-boundary problem in a box A × A × C;
//! the cube's problem is the member where the closing gap C/A − 1 vanishes. Drawn: top, three
//! Dirichlet problems (t = `t_low`, the root t*, `t_high`; the hexagon and its minimal surface,
//! the half-turn copy of the computed pentagon included); bottom, their conjugates (the pentagon's
//! conjugate and its mirror image) in their boxes; right, the closing gap over t with the root.
//!
//! `data` rows: per drawn member (panel 0, 1, 2) `plane_width_over_side` (slab width of the
//! conjugate boundary midpoints over each of the five planes, over A, against 0: Thm 100.4,
//! exact with sliding sides) and `closing_gap` (against the same member on the `check_triangles`
//! mesh, or 0 at the root); at the root (panel 1) `cube_root_t` (against 1: at t = 1 the hexagon
//! is the cube's Petrie polygon, whose 3-fold symmetry permutes the conjugate box's faces),
//! `unit_cell_area` (16 pieces' area over the cell volume^{2/3} against Schoen's 2.3451) and
//! `unit_cell_area_vs_schwarz_p` (against the `schwarz_p` construction's 48-piece cell at
//! `schwarz_resolution`, the construction of Fig. 4.2 from the Schwarz D quadrilateral).

use std::f64::consts::SQRT_2;

use glam::DVec3;

use geom::conjugation::{box_member, cube_member, schwarz_p, BoxFamily, BoxMember, SchwarzPOptions, SideVertices};
use geom::harmonic::HarmonicOptions;

use super::common::{check, options, panel_size, BACKGROUND, GRID, STRAIGHTEST};
use super::diagrams::{category_key, Diagram};
use polycmc_engine::kind::{in_range, KindError, PointOutput, Rejection};
use polycmc_engine::params;
use polycmc_render::{
    compose, draw_scene, Camera, ColourMap, Image, Mesh, Panel, Polyline, ScalarField, Scene, Values,
};

params! {
    /// Parameters of Fig. 4.3.
    pub struct FreeBoundaryFamily {
        /// Panel width and height in pixels.
        size: u32 = 480,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Triangles of the pentagon mesh (≥ 7).
        triangles: usize = 105,
        /// Triangles of the finer mesh that checks the drawn members' closing gaps.
        check_triangles: usize = 291,
        /// Pinkall–Polthier steps per member.
        steps: usize = 40,
        /// The drawn member below the root.
        t_low: f64 = 0.45,
        /// The drawn member above the root.
        t_high: f64 = 1.6,
        /// Squares per side of the Schwarz D quadrilateral of the `schwarz_p` reference.
        schwarz_resolution: usize = 4,
    }
}

impl FreeBoundaryFamily {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        in_range("triangles", self.triangles, 7..=2000)?;
        in_range("check_triangles", self.check_triangles, 7..=4000)?;
        in_range("steps", self.steps, 1..=2000)?;
        in_range("schwarz_resolution", self.schwarz_resolution, 2..=32)?;
        if !(self.t_low > 0.1 && self.t_low < 0.85) {
            return Err(Rejection::new("t_low", format!("{} is not in (0.1, 0.85), below the root", self.t_low)));
        }
        if !(self.t_high > 1.2 && self.t_high < 3.0) {
            return Err(Rejection::new("t_high", format!("{} is not in (1.2, 3), above the root", self.t_high)));
        }
        Ok(())
    }
}

/// The bracket of the cube root: the gap is positive at 0.85 and negative at 1.2 (it has a
/// second zero near t = 0.64, outside it).
const BRACKET: (f64, f64) = (0.85, 1.2);
/// The sampled parameters of the gap curve.
const SAMPLES: [f64; 11] = [0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.2, 1.4, 1.6];

const CONTOUR: [f32; 3] = STRAIGHTEST;
const BOX: [f32; 3] = [0.3, 0.3, 0.35];
const CURVE: [f32; 3] = [0.1, 0.3, 0.85];
const ROOT: [f32; 3] = [0.1, 0.55, 0.25];
const KEY: &str = "x₃ / its range";

/// Figure 4.3.
pub(super) fn dirichlet_family(p: &FreeBoundaryFamily, out: &mut PointOutput) -> Result<Image, KindError> {
    let family = BoxFamily::new(p.triangles, p.steps)?;
    let (root, at_root) = cube_member(&family, BRACKET.0, BRACKET.1, 1e-6)?;
    let low = box_member(&family, p.t_low)?;
    let high = box_member(&family, p.t_high)?;
    let check_family = BoxFamily::new(p.check_triangles, p.steps)?;
    let members = [&low, &at_root, &high];
    for (k, m) in members.iter().enumerate() {
        let why = "Thm 100.4: planar mirror sides (sliding side vertices)";
        check(out, k, "plane_width_over_side", m.plane_width(), 0.0, why);
        if k == 1 {
            check(out, k, "closing_gap", m.closing_gap(), 0.0, "Brent root of the closing gap");
        } else {
            let fine = box_member(&check_family, m.t)?;
            let source = format!("the member t = {} on {} triangles", m.t, p.check_triangles);
            check(out, k, "closing_gap", m.closing_gap(), fine.closing_gap(), &source);
        }
    }
    check(out, 1, "cube_root_t", root.x, 1.0, "3-fold symmetry of the cube's Petrie hexagon (t = 1)");
    check(out, 1, "unit_cell_area", at_root.unit_cell_area(), geom::conjugation::SCHWARZ_P_UNIT_CELL_AREA, SCHOEN);
    let options = SchwarzPOptions {
        n: p.schwarz_resolution,
        steps: 200,
        sides: SideVertices::Sliding,
        harmonic: HarmonicOptions::default(),
    };
    let reference = schwarz_p(&options)?.unit_cell_area();
    let source = format!("schwarz_p: 48 Schwarz D quarter pieces, n = {}", p.schwarz_resolution);
    check(out, 1, "unit_cell_area_vs_schwarz_p", at_root.unit_cell_area(), reference, &source);

    let mut curve = Vec::with_capacity(SAMPLES.len());
    for t in SAMPLES {
        curve.push((t, box_member(&family, t)?.closing_gap()));
    }
    let mut top = Vec::new();
    let mut bottom = Vec::new();
    for m in members {
        let name = if std::ptr::eq(m, &at_root) { format!("t* = {:.4}", m.t) } else { format!("t = {}", m.t) };
        let caption = format!("Dirichlet problem, {name}");
        top.push(surface_panel(&hexagon(&family, m), &[contour(m)], (-45.0, 38.0), p.size, caption));
        let caption = format!("conjugate, C/A = {:.4}", m.height / m.width);
        bottom.push(surface_panel(&mirrored_conjugate(&family, m), &box_edges(m), (-25.0, 28.0), p.size, caption));
    }
    let drawn: Vec<(f64, f64)> = members.iter().map(|m| (m.t, m.closing_gap())).collect();
    let plot = gap_plot(&curve, &drawn, root.x);
    top.push(Panel { image: plot.top_view(p.size, &[]), caption: "closing gap C/A − 1 over t".into() });
    bottom.push(category_key(
        &[
            (CONTOUR, "Dirichlet contour: hexagon of box edges 1, 1, t; (a)–(c) in (d)"),
            (BOX, "the conjugate's box A × A × C"),
            (CURVE, "closing gap of the Dirichlet members"),
            (ROOT, "root t* of (d): C = A, the cube, Schwarz P"),
        ],
        p.size,
    ));
    top.extend(bottom);
    let title = "Figure 4.3: Schwarz P's free-boundary problem as the member of a family of Dirichlet problems \
                 whose conjugate closes in a cube";
    let key = ScalarField::new(Values::Vertex(vec![0.0, 1.0]), ColourMap::Viridis, KEY);
    Ok(compose(&top, 4, Some(title), Some(&key), BACKGROUND))
}

const SCHOEN: &str = "Schoen 1970: smooth P surface, 2.3451 per unit cube";

/// The Plateau hexagon: the computed pentagon and its half-turn about the line through
/// (½, ½, t/2) along (1, 1, 0).
fn hexagon(family: &BoxFamily, m: &BoxMember) -> Mesh {
    let c = DVec3::new(0.5, 0.5, 0.5 * m.t);
    let u = DVec3::new(1.0, 1.0, 0.0) / SQRT_2;
    let turn = |x: DVec3| c + 2.0 * (x - c).dot(u) * u - (x - c);
    let n = m.plateau.len();
    let mut positions = m.plateau.clone();
    positions.extend(m.plateau.iter().map(|&x| turn(x)));
    let mut faces = family.mesh.faces().to_vec();
    faces.extend(family.mesh.faces().iter().map(|f| [f[0] + n, f[2] + n, f[1] + n]));
    Mesh::new(positions, faces)
}

/// The hexagon of box edges 1, 1, t.
fn contour(m: &BoxMember) -> Polyline {
    let t = m.t;
    let points = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [1.0, 1.0, t], [0.0, 1.0, t], [0.0, 0.0, t]];
    Polyline { width: 3.0, closed: true, ..Polyline::new(points.map(DVec3::from_array).to_vec(), CONTOUR) }
}

/// The conjugate pentagon and its mirror image in the plane of side 4: the piece in the octant,
/// drawn conforming through the conjugate edge midpoints (each face split in four at them, its
/// corners at the mean of the non-conforming corner images of the vertex), so that the
/// non-conforming triangles' gaps do not speckle the surface.
fn mirrored_conjugate(family: &BoxFamily, m: &BoxMember) -> Mesh {
    let mesh = &family.mesh;
    let (nv, ne) = (mesh.vertex_count(), mesh.edge_count());
    let mut positions = vec![DVec3::ZERO; nv + ne];
    let mut count = vec![0usize; nv];
    let mut faces = Vec::with_capacity(8 * mesh.face_count());
    for (f, c) in m.conjugate.corners.iter().enumerate() {
        let v = mesh.face(f);
        let e: Vec<usize> = (0..3).map(|i| nv + mesh.he_edge(mesh.face_halfedge(f, i))).collect();
        for i in 0..3 {
            positions[v[i]] += c[i];
            count[v[i]] += 1;
            positions[e[i]] = 0.5 * (c[i] + c[(i + 1) % 3]);
        }
        faces.extend([[v[0], e[0], e[2]], [e[0], v[1], e[1]], [e[2], e[1], v[2]], [e[0], e[1], e[2]]]);
    }
    for (p, &k) in positions.iter_mut().zip(&count) {
        *p /= k as f64;
    }
    let plane = m.planes[4];
    let mirror = |x: DVec3| x - 2.0 * (plane.normal.dot(x) - plane.offset) * plane.normal;
    let n = positions.len();
    let images: Vec<DVec3> = positions.iter().map(|&x| mirror(x)).collect();
    positions.extend(images);
    let copies: Vec<[usize; 3]> = faces.iter().map(|f| [f[0] + n, f[2] + n, f[1] + n]).collect();
    faces.extend(copies);
    Mesh::new(positions, faces)
}

/// The twelve edges of the conjugate's box: x from o₁ to s − o₂, y from o₂ to s − o₁, z from −o₀
/// to o₃ (geom's module doc).
fn box_edges(m: &BoxMember) -> Vec<Polyline> {
    let o: Vec<f64> = m.planes.iter().map(|p| p.offset).collect();
    let s = -SQRT_2 * o[4];
    let (x, y, z) = ([o[1], s - o[2]], [o[2], s - o[1]], [-o[0], o[3]]);
    let corner = |i: usize, j: usize, k: usize| DVec3::new(x[i], y[j], z[k]);
    let mut edges = Vec::new();
    for a in 0..2 {
        for b in 0..2 {
            edges.push([corner(0, a, b), corner(1, a, b)]);
            edges.push([corner(a, 0, b), corner(a, 1, b)]);
            edges.push([corner(a, b, 0), corner(a, b, 1)]);
        }
    }
    edges.into_iter().map(|e| Polyline { width: 1.5, ..Polyline::new(e.to_vec(), BOX) }).collect()
}

/// `mesh` coloured by x₃ over its range with `curves`, seen from (azimuth, elevation) `view`.
fn surface_panel(mesh: &Mesh, curves: &[Polyline], view: (f64, f64), size: u32, caption: String) -> Panel {
    let (lo, hi) = mesh.bounds();
    let values = mesh.positions.iter().map(|q| (q.z - lo.z) / (hi.z - lo.z)).collect();
    let field = ScalarField {
        values: Values::Vertex(values),
        range: (0.0, 1.0),
        ..ScalarField::new(Values::Vertex(vec![0.0, 1.0]), ColourMap::Viridis, KEY)
    };
    let scene = Scene::new(mesh).scalar(&field).curves(curves).wireframe(GRID);
    let mut focus = mesh.positions.clone();
    focus.extend(curves.iter().flat_map(|c| c.points.iter().copied()));
    let camera = Camera::orbit(&focus, view.0, view.1, 3.9, 30.0);
    Panel { image: draw_scene(&scene, &camera, &options(size)), caption }
}

/// The closing gap over t: the sampled curve, the drawn members and the root.
fn gap_plot(curve: &[(f64, f64)], members: &[(f64, f64)], root: f64) -> Diagram {
    const INK: [f32; 3] = [0.08, 0.08, 0.08];
    let (t0, t1) = (0.2, 1.7);
    let (g0, g1) = (-0.3, 0.1);
    let (w, ht) = (1.0, 0.8);
    let at = |t: f64, g: f64| DVec3::new(w * (t - t0) / (t1 - t0), ht * (g - g0) / (g1 - g0), 0.0);
    let mut d = Diagram::default();
    d.lines.push((at(t0, g0), at(t1, g0), INK, 1.0));
    d.lines.push((at(t0, g0), at(t0, g1), INK, 1.0));
    d.lines.push((at(t0, 0.0), at(t1, 0.0), [0.6, 0.6, 0.62], 1.0));
    for k in 0..=4 {
        let g = g0 + 0.1 * k as f64;
        d.lines.push((at(t0, g) - DVec3::X * 0.02, at(t0, g), INK, 1.0));
        d.labels.push((at(t0, g) - DVec3::X * 0.1, format!("{g:+.1}").replace('-', "−")));
    }
    for k in 0..=3 {
        let t = 0.25 + 0.5 * k as f64;
        d.lines.push((at(t, g0), at(t, g0) - DVec3::Y * 0.02, INK, 1.0));
        d.labels.push((at(t, g0) - DVec3::Y * 0.07, format!("{t}")));
    }
    d.labels.push((at(0.5 * (t0 + t1), g0) - DVec3::Y * 0.15, "contour parameter t".into()));
    let pts: Vec<DVec3> = curve.iter().map(|&(t, g)| at(t, g)).collect();
    for q in pts.windows(2) {
        d.lines.push((q[0], q[1], CURVE, 2.0));
    }
    d.dots.extend(pts.iter().map(|&q| (q, CURVE)));
    for (&(t, g), letter) in members.iter().zip(["a", "b", "c"]) {
        d.dots.push((at(t, g), CONTOUR));
        d.labels.push((at(t, g) + DVec3::new(-0.05, 0.05, 0.0), format!("({letter})")));
    }
    d.lines.push((at(root, g0), at(root, g1), ROOT, 2.0));
    d.labels.push((at(root, g1) + DVec3::new(0.12, 0.04, 0.0), format!("t* = {root:.4}")));
    d
}

//! Figures 4.2 and 5.3: Schwarz P by the discrete conjugate surface construction (thesis §4.6,
//! Alg. 104; geom's `conjugation::schwarz_p`, the construction of the `schwarz_p` kind):
//!
//! - 4.2: coarse to fine (n, 2n, 4n squares per side of the quadrilateral): the discrete Plateau
//!   solution on the Schwarz D contour beside its conjugate piece, which is bounded by four mirror
//!   planes (the free-boundary problem of the P surface);
//! - 5.3: a triply periodic discrete minimal surface with Schwarz P's symmetry: the 48 reflected
//!   copies of the conjugate piece in their cube, and 2 × 2 × 2 translates of that cell.
//!
//! Coloured by the height x₃ (4.2: over each piece's range; 5.3: over the cube side a, modulo a
//! in the block), Viridis with its key.
//!
//! `data` rows: per level (panel = level) `plane_width_over_side` (max slab width of the
//! conjugate's boundary midpoints over each mirror plane, over a, against 0: Thm 100.4, exactly
//! planar with sliding sides), `unit_cell_area` (48 · area(conjugate)/a² against Schoen's 2.3451
//! per unit cube) and `half_side_mismatch` (|half_side − half_side_check|/a against 0: the four
//! planes bound a cube); 5.3: `group_order` (against 48, the full octahedral group) and
//! `cell_extent_x`, `…_y`, `…_z` (bounding box of the cell over a, against 1: the cell fills its
//! cube, so translates by a continue it).

use glam::DVec3;

use geom::conjugation::{
    schwarz_p, SchwarzP, SchwarzPOptions, SideVertices, SphericalConjugate, SCHWARZ_P_UNIT_CELL_AREA,
};
use geom::harmonic::HarmonicOptions;

use super::common::{check, facing, options, panel_size, BACKGROUND};
use polycmc_engine::kind::{in_range, KindError, PointOutput, Rejection};
use polycmc_engine::params;
use polycmc_render::{
    compose, draw_scene, ColourMap, Image, Mesh, Panel, Polyline, ScalarField, Scene, Values, View, Wireframe,
};

params! {
    /// Parameters of Figs. 4.2 and 5.3.
    pub struct SchwarzCells {
        /// Panel width and height in pixels.
        size: u32 = 540,
        /// Print scale: the figure is drawn at least 1800 · `scale` pixels wide, its panels grown
        /// from `size` as needed.
        scale: f64 = 1.0,
        /// Squares per side of the coarsest quadrilateral mesh (4.2: levels n, 2n, 4n; 5.3: n).
        resolution: usize = 4,
        /// Pinkall–Polthier steps per level.
        steps: usize = 200,
    }
}

impl SchwarzCells {
    pub(super) fn validate(&self) -> Result<(), Rejection> {
        panel_size(self.size)?;
        in_range("resolution", self.resolution, 2..=32)?;
        in_range("steps", self.steps, 1..=2000)
    }
}

fn construct(n: usize, steps: usize) -> Result<SchwarzP, KindError> {
    let options = SchwarzPOptions { n, steps, sides: SideVertices::Sliding, harmonic: HarmonicOptions::default() };
    Ok(schwarz_p(&options)?)
}

const KEY: &str = "height x₃ / a";
const SCHOEN: &str = "Schoen 1970: smooth P surface, 2.3451 per unit cube";

/// The key of the height colour (x₃ − lo)/a ∈ [0, 1].
fn height_key() -> ScalarField {
    ScalarField { range: (0.0, 1.0), ..ScalarField::new(Values::Vertex(vec![0.0, 1.0]), ColourMap::Viridis, KEY) }
}

/// Height colouring (x₃ − lo)/a of `mesh`.
fn heights(mesh: &Mesh, lo: f64, a: f64) -> ScalarField {
    let values = mesh.positions.iter().map(|p| (p.z - lo) / a).collect();
    ScalarField { values: Values::Vertex(values), ..height_key() }
}

fn panel(mesh: &Mesh, field: &ScalarField, size: u32, view: (f64, f64), caption: String) -> Panel {
    let scene = Scene::new(mesh).scalar(field);
    let camera = View::new(view.0, view.1, "").camera(&mesh.positions);
    Panel { image: draw_scene(&scene, &camera, &options(size)), caption }
}

/// The non-conforming conjugate F*(M_i) drawn through its edge points X*(m_e) (Def. 135: a
/// non-conforming surface is determined by its values at the edge midpoints; the conjugate
/// triangles themselves meet only there, so drawn as triangles they gap and overlap at every
/// vertex): the medial triangles and a fan around each vertex cell
/// (`SphericalConjugate::midpoint_surface`, the boundary cells closed by the chord of their two
/// rim points, which lie in the mirror planes), with the medial net m_ab m_bc m_ca of every domain
/// triangle as its lines.
fn conjugate_midpoint_mesh(s: &SchwarzP) -> (Mesh, Vec<Polyline>) {
    let (positions, faces) = SphericalConjugate::midpoint_surface(&s.mesh, &s.conjugate.midpoints, &|_, _, _| None);
    let net = (0..s.mesh.face_count())
        .map(|f| {
            let points = [0, 1, 2].map(|i| s.conjugate.midpoints[s.mesh.he_edge(s.mesh.face_halfedge(f, i))]).to_vec();
            Polyline { width: 1.0, closed: true, ..Polyline::new(points, NET) }
        })
        .collect();
    (Mesh::new(positions, faces), net)
}

/// Colour of the drawn nets.
const NET: [f32; 3] = [0.25, 0.25, 0.3];

/// The level rows of `s` at panel `level`.
fn level_rows(out: &mut PointOutput, level: usize, s: &SchwarzP) {
    let a = s.cube_side();
    check(out, level, "plane_width_over_side", s.max_plane_width() / a, 0.0, "Thm 100.4: planar mirror sides");
    check(out, level, "unit_cell_area", s.unit_cell_area(), SCHWARZ_P_UNIT_CELL_AREA, SCHOEN);
    let mismatch = (s.half_side - s.half_side_check).abs() / a;
    check(out, level, "half_side_mismatch", mismatch, 0.0, "the four mirror planes bound a cube");
}

/// Figure 4.2.
pub(super) fn coarse_to_fine(p: &SchwarzCells, out: &mut PointOutput) -> Result<Image, KindError> {
    let (mut plateaus, mut conjugates) = (Vec::new(), Vec::new());
    for level in 0..3 {
        let n = p.resolution << level;
        let s = construct(n, p.steps)?;
        let plateau = Mesh::new(s.plateau.clone(), s.mesh.faces().to_vec());
        let caption = format!("Plateau piece, n = {n}");
        plateaus.push(facing_panel(&plateau, Lines::Edges, p.size, caption));
        let (conjugate, net) = conjugate_midpoint_mesh(&s);
        let caption = format!("conjugate piece, n = {n}");
        conjugates.push(facing_panel(&conjugate, Lines::Net(&net), p.size, caption));
        level_rows(out, level, &s);
    }
    plateaus.extend(conjugates);
    let title = "Figure 4.2: Schwarz P's free-boundary piece by the discrete conjugate construction, coarse to fine";
    let key = ScalarField {
        map: ColourMap::Viridis,
        ..ScalarField::new(Values::Vertex(vec![0.0, 1.0]), ColourMap::Viridis, PIECE_KEY)
    };
    Ok(compose(&plateaus, 3, Some(title), Some(&key), BACKGROUND))
}

const PIECE_KEY: &str = "x₃ / its range";

/// The lines drawn over a piece: its own edges, or a given net.
enum Lines<'a> {
    Edges,
    Net(&'a [Polyline]),
}

/// `mesh` coloured by x₃ over its own range, with its lines, seen along its mean normal.
fn facing_panel(mesh: &Mesh, lines: Lines, size: u32, caption: String) -> Panel {
    let (lo, hi) = bounds(&mesh.positions);
    let values = mesh.positions.iter().map(|q| (q.z - lo.z) / (hi.z - lo.z)).collect();
    let field = ScalarField {
        values: Values::Vertex(values),
        range: (0.0, 1.0),
        ..ScalarField::new(Values::Vertex(vec![0.0, 1.0]), ColourMap::Viridis, PIECE_KEY)
    };
    let scene = match lines {
        Lines::Edges => Scene::new(mesh).scalar(&field).wireframe(Wireframe { colour: NET, width: 0.5 }),
        Lines::Net(net) => Scene::new(mesh).scalar(&field).curves(net),
    };
    Panel { image: draw_scene(&scene, &facing(mesh), &options(size)), caption }
}

/// Figure 5.3.
pub(super) fn periodic_cell(p: &SchwarzCells, out: &mut PointOutput) -> Result<Image, KindError> {
    let s = construct(p.resolution, p.steps)?;
    let a = s.cube_side();
    let (positions, faces, order) = s.cell()?;
    let cell = Mesh::new(positions, faces);
    let (lo, hi) = bounds(&cell.positions);
    let mut block_positions = Vec::new();
    let mut block_faces = Vec::new();
    for shift in (0..8).map(|k| a * DVec3::new((k & 1) as f64, ((k >> 1) & 1) as f64, ((k >> 2) & 1) as f64)) {
        let base = block_positions.len();
        block_positions.extend(cell.positions.iter().map(|&q| q + shift));
        block_faces.extend(cell.faces.iter().map(|f| f.map(|v| v + base)));
    }
    let block = Mesh::new(block_positions, block_faces);
    let cell_field = heights(&cell, lo.z, a);
    let block_field = ScalarField {
        values: Values::Vertex(block.positions.iter().map(|q| ((q.z - lo.z) / a).rem_euclid(1.0)).collect()),
        ..height_key()
    };
    let panels = [
        panel(&cell, &cell_field, p.size, (30.0, 25.0), format!("48 copies in the cube, n = {}", p.resolution)),
        panel(&block, &block_field, p.size, (30.0, 25.0), "2 × 2 × 2 cells".into()),
    ];
    level_rows(out, 0, &s);
    check(out, 0, "group_order", order as f64, 48.0, "the octahedral group of the cube's mirror planes");
    for (axis, extent) in ["x", "y", "z"].iter().zip([hi.x - lo.x, hi.y - lo.y, hi.z - lo.z]) {
        check(out, 0, &format!("cell_extent_{axis}"), extent / a, 1.0, "the cell fills its cube of side a");
    }
    let title = "Figure 5.3: a triply periodic discrete minimal surface with Schwarz P's symmetry";
    Ok(compose(&panels, 2, Some(title), Some(&height_key()), BACKGROUND))
}

fn bounds(positions: &[DVec3]) -> (DVec3, DVec3) {
    let lo = positions.iter().fold(DVec3::splat(f64::INFINITY), |a, &b| a.min(b));
    let hi = positions.iter().fold(DVec3::splat(f64::NEG_INFINITY), |a, &b| a.max(b));
    (lo, hi)
}

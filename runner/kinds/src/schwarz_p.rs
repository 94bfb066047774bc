//! `schwarz_p`: the Schwarz P surface by the discrete conjugate surface construction (thesis §4.6,
//! Alg. 104, Fig. 4.2; geom's `conjugation::schwarz_p`, whose module doc derives the Schwarz D
//! contour): a Plateau solution on the quarter D quadrilateral, the conjugate of its last harmonic
//! map, the mirror planes, the cube and the 48-copy cell. One row per refinement level n, 2n, …
//! with the observed orders of the plane width and of the cell area's error against the smooth
//! P surface (2.3451 per unit cube, Schoen 1970), and Richardson extrapolations of the cell and
//! Plateau areas.

use std::time::Instant;

use geom::conjugation::{schwarz_p, SchwarzP, SchwarzPOptions, SideVertices, SCHWARZ_P_UNIT_CELL_AREA};
use geom::harmonic::HarmonicOptions;
use glam::DVec3;

use polycmc_engine::kind::{
    in_range, Artefact, ExperimentKind, KindError, PointContext, PointOutput, Rejection, Row, TableDoc,
};
use polycmc_engine::{choice, params};

choice! {
    /// How the side vertices of the Plateau problem are held.
    pub enum Sides {
        /// Sliding on their straight side (Def. 55): exactly planar conjugate sides.
        Sliding = "sliding",
        /// Fixed at equal spacing (Dirichlet, Alg. 104 as printed): planar in the limit.
        Fixed = "fixed",
    }
}

params! {
    /// Parameters of the `schwarz_p` kind.
    pub struct SchwarzPParams {
        /// Squares per side of the coarsest quadrilateral mesh (2n² triangles).
        resolution: usize = 8,
        /// Refinement levels n, 2n, 4n, … (orders and Richardson need ≥ 2).
        levels: usize = 2,
        /// Pinkall–Polthier steps per level.
        steps: usize = 200,
        /// sliding or fixed side vertices.
        sides: Sides = Sides::Sliding,
        /// Return the finest level's P cell (OBJ + PLY, a non-conforming triangle soup) and D piece.
        export_mesh: bool = false,
    }
}

/// The Schwarz P kind.
pub struct SchwarzPKind;

impl ExperimentKind for SchwarzPKind {
    type Params = SchwarzPParams;
    const NAME: &'static str = "schwarz_p";
    const DOC: &'static str = "Schwarz P by the discrete conjugate surface construction (thesis Alg. 104, \
        Fig. 4.2): Plateau solution on the Schwarz D quadrilateral, conjugate mirror planes, cube side and cell \
        area per unit cube against the smooth 2.3451 with observed orders";

    fn tables() -> Vec<TableDoc> {
        vec![TableDoc::new(
            "levels",
            &[
                ("seconds", "s", "wall time of the level (moved to timings.csv)"),
                ("n", "", "squares per side of the quadrilateral mesh"),
                ("vertices", "", "vertices of the piece"),
                ("faces", "", "triangles of the piece"),
                ("plateau_area", "", "area of the discrete Plateau solution M_{i+1} (contour of unit size)"),
                ("conjugate_area", "", "area of the non-conforming conjugate F*(M_i)"),
                ("minimality_residual", "", "max constrained |∇area| of M_{i+1}"),
                ("last_area_decrease", "", "area(M_i) − area(M_{i+1}) of the last step"),
                ("closedness", "", "max closedness defect of F* (0 for a harmonic F)"),
                ("plane_width_over_side", "", "max slab width of a conjugate side's midpoints / cube side"),
                ("plane_width_order", "", "log₂ of the width ratio to the previous level (NaN at rounding level)"),
                ("half_side", "", "distance of the cube centre (planes 1, 2, 3) to plane 0"),
                ("half_side_mismatch", "", "|half_side − distance of planes 0, 1, 2's point to plane 3| / side"),
                ("cube_side", "", "cube side a"),
                ("group_order", "", "order of the reflection group about the centre (48)"),
                ("unit_cell_area", "", "48 · conjugate area / a²"),
                ("reference_cell_area", "", "smooth Schwarz P per unit cube (Schoen 1970)"),
                ("cell_area_error", "", "unit_cell_area − reference"),
                ("cell_area_order", "", "log₂ of the error ratio to the previous level"),
                ("richardson_cell_area", "", "(4 A_n − A_{n/2})/3 with the previous level"),
                ("richardson_plateau_area", "", "(4 A_n − A_{n/2})/3 of the Plateau area"),
            ],
        )]
    }

    fn validate(p: &SchwarzPParams) -> Result<(), Rejection> {
        in_range("resolution", p.resolution, 2..=512)?;
        in_range("levels", p.levels, 1..=5)?;
        in_range("steps", p.steps, 1..=100_000)?;
        if p.resolution << (p.levels - 1) > 512 {
            return Err(Rejection::new("levels", "the finest level resolution · 2^(levels−1) must be ≤ 512"));
        }
        Ok(())
    }

    /// The finest level has (resolution · 2^(levels−1))² squares, two triangles each, and takes
    /// `steps` harmonic-map steps; the coarser levels add at most a third of its work.
    fn estimate(p: &SchwarzPParams) -> polycmc_engine::kind::Estimate {
        let side = p.resolution as f64 * 2f64.powi(p.levels.saturating_sub(1) as i32);
        let (bytes, work) = crate::estimates::harmonic_steps(2.0 * side * side, p.steps as f64);
        polycmc_engine::kind::Estimate::new(bytes, 4.0 / 3.0 * work, &["resolution", "levels", "steps"])
    }

    fn run(p: &SchwarzPParams, _ctx: &PointContext) -> Result<PointOutput, KindError> {
        let sides = match p.sides {
            Sides::Sliding => SideVertices::Sliding,
            Sides::Fixed => SideVertices::Fixed,
        };
        let mut out = PointOutput::default();
        let mut previous: Option<(f64, f64, f64)> = None; // (width, cell area, plateau area)
        let mut finest = None;
        for level in 0..p.levels {
            let start = Instant::now();
            let n = p.resolution << level;
            let s = schwarz_p(&SchwarzPOptions { n, steps: p.steps, sides, harmonic: HarmonicOptions::default() })?;
            let (row, now) = level_row(&s, n, previous)?;
            out.push("levels", row.float("seconds", start.elapsed().as_secs_f64()));
            previous = Some(now);
            finest = Some(s);
        }
        if let (true, Some(s)) = (p.export_mesh, finest) {
            let (cell, faces, _) = s.cell()?;
            out.artefact(mesh("schwarz_p_cell", &cell, faces));
            out.artefact(mesh("schwarz_d_piece", &s.plateau, s.mesh.faces().to_vec()));
        }
        Ok(out)
    }
}

/// The row of one level and its (width, cell area, Plateau area) for the next level's orders.
fn level_row(s: &SchwarzP, n: usize, previous: Option<(f64, f64, f64)>) -> Result<(Row, (f64, f64, f64)), KindError> {
    let a = s.cube_side();
    let width = s.max_plane_width() / a;
    let cell = s.unit_cell_area();
    let plateau = s.plateau_area();
    let error = cell - SCHWARZ_P_UNIT_CELL_AREA;
    let last = s.log.last().ok_or_else(|| KindError("empty Pinkall–Polthier log".into()))?;
    let (_, _, order) = s.cell()?;
    let nan = f64::NAN;
    let (w_order, e_order, r_cell, r_plateau) = match previous {
        Some((w0, c0, p0)) => (
            // Below 1e-10 the width is rounding (sliding sides): no order.
            if width > 1e-10 { (w0 / width).log2() } else { nan },
            ((c0 - SCHWARZ_P_UNIT_CELL_AREA) / error).abs().log2(),
            (4.0 * cell - c0) / 3.0,
            (4.0 * plateau - p0) / 3.0,
        ),
        None => (nan, nan, nan, nan),
    };
    let row = Row::new()
        .count("n", n)
        .count("vertices", s.mesh.vertex_count())
        .count("faces", s.mesh.face_count())
        .float("plateau_area", plateau)
        .float("conjugate_area", s.conjugate_area)
        .float("minimality_residual", s.minimality_residual)
        .float("last_area_decrease", last.domain_area - last.image_area)
        .float("closedness", s.conjugate.closedness.iter().copied().fold(0.0, f64::max))
        .float("plane_width_over_side", width)
        .float("plane_width_order", w_order)
        .float("half_side", s.half_side)
        .float("half_side_mismatch", (s.half_side - s.half_side_check).abs() / a)
        .float("cube_side", a)
        .count("group_order", order)
        .float("unit_cell_area", cell)
        .float("reference_cell_area", SCHWARZ_P_UNIT_CELL_AREA)
        .float("cell_area_error", error)
        .float("cell_area_order", e_order)
        .float("richardson_cell_area", r_cell)
        .float("richardson_plateau_area", r_plateau);
    Ok((row, (width, cell, plateau)))
}

fn mesh(name: &str, positions: &[DVec3], faces: Vec<[usize; 3]>) -> Artefact {
    Artefact::Mesh { name: name.into(), positions: positions.iter().map(|p| p.to_array()).collect(), faces }
}

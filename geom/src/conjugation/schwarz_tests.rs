//! Schwarz P by Alg. 104 against independent references: exact discrete identities (conjugate of
//! the identity map, planarity with sliding sides), the smooth P surface's unit-cell area 2.3451
//! (Schoen 1970) with the observed order, and Surface Evolver's area of the same Plateau problem.

use super::*;
use crate::harmonic::HarmonicOptions;

fn run(n: usize, sides: SideVertices) -> SchwarzP {
    schwarz_p(&SchwarzPOptions { n, steps: 200, sides, harmonic: HarmonicOptions::default() }).unwrap()
}

/// Richardson extrapolation of an O(h²) quantity from h and h/2, and the observed order from three
/// levels is checked separately.
fn richardson(coarse: f64, fine: f64) -> f64 {
    (4.0 * fine - coarse) / 3.0
}

/// Surface Evolver 2.70 on the same contour (experiments/data/evolver_schwarz_d_quarter.md):
/// areas after 4, 5, 6 refinements 1.279370585, 1.279288827, 1.279268385 (differences in ratio
/// 4.0: O(h²)); Richardson from the last two levels.
const EVOLVER_AREA: f64 = 1.279261571;

/// With domain = image the conjugate of the map is id* (Thm 103 vs Alg. 104 step 2): the same
/// midpoint values to rounding (1e-13 on a unit-size patch).
#[test]
fn conjugate_of_the_identity_map_is_the_conjugate_surface() {
    let s = run(6, SideVertices::Sliding);
    let a = conjugate_harmonic_map(&s.mesh, &s.plateau, &s.plateau).unwrap();
    let b = conjugate_conforming(&s.mesh, &s.plateau).unwrap();
    let d = a.midpoints.iter().zip(&b.midpoints).map(|(p, q)| (*p - *q).length()).fold(0.0, f64::max);
    assert!(d < 1e-13, "{d:e}");
}

/// Sliding side vertices: each conjugate side is planar with normal = the side's direction to
/// 1e-12 of the cube side (the solver's gradient tolerance 1e-13 times the edge count); the
/// cell is 48 copies; the half-cube distance measured from c and from c′ agree.
#[test]
fn sliding_sides_give_exact_mirror_planes_and_the_cube() {
    for n in [8, 16] {
        let s = run(n, SideVertices::Sliding);
        let a = s.cube_side();
        assert!(s.max_plane_width() < 1e-12 * a, "n = {n}: width {:e}", s.max_plane_width());
        assert!((s.half_side - s.half_side_check).abs() < 1e-12 * a);
        let (p, f, order) = s.cell().unwrap();
        assert_eq!(order, 48);
        assert_eq!(f.len(), 48 * s.mesh.face_count());
        // The cell lies in the cube of side a about c: the non-conforming corners leave the mirror
        // planes by at most one edge (only the edge midpoints lie on them).
        let reach = p.iter().map(|q| (*q - s.centre).abs().max_element()).fold(0.0, f64::max);
        assert!((reach - 0.5 * a).abs() < 2.0 * a / n as f64, "n = {n}: reach {reach} vs a/2 = {}", 0.5 * a);
    }
}

/// Fixed side vertices: the conjugate sides are planar only in the limit; the slab width falls at
/// the observed order ≈ 2 (measured 1.21e-4, 3.32e-5, 8.52e-6 of a at n = 8, 16, 32: orders 1.86,
/// 1.96; n = 32 is left to the experiment for time).
#[test]
fn fixed_sides_planarity_converges_at_second_order() {
    let w: Vec<f64> = [8, 16]
        .iter()
        .map(|&n| {
            let s = run(n, SideVertices::Fixed);
            s.max_plane_width() / s.cube_side()
        })
        .collect();
    let order = (w[0] / w[1]).log2();
    assert!(w[0] > 1e-5 && (1.6..2.4).contains(&order), "widths {w:?}, order {order}");
}

/// Area of the P cell per unit cube against Schoen's 2.3451 (5 digits: ±5e-5): the n = 8, 16
/// values (2.342081, 2.344329) differ from it by O(h²) and their Richardson extrapolation agrees
/// to 1e-4. The Plateau area against Surface Evolver: Richardson within 3e-5 (the O(h⁴) remainder
/// estimated from n = 32: the n = 16, 32 extrapolation is within 2e-6), and the conjugate is
/// isometric to the Plateau piece (Thm 103.4): areas equal to 1e-6 relative (F ≠ id by the last
/// step's motion).
#[test]
fn cell_area_matches_the_smooth_schwarz_p_and_evolver() {
    let runs: Vec<SchwarzP> = [8, 16].iter().map(|&n| run(n, SideVertices::Sliding)).collect();
    let cells: Vec<f64> = runs.iter().map(|s| s.unit_cell_area()).collect();
    for c in &cells {
        assert!(c < &SCHWARZ_P_UNIT_CELL_AREA && SCHWARZ_P_UNIT_CELL_AREA - c < 5e-3, "{cells:?}");
    }
    let cell = richardson(cells[0], cells[1]);
    assert!((cell - SCHWARZ_P_UNIT_CELL_AREA).abs() < 1e-4, "extrapolated cell area {cell}");
    let plateau: Vec<f64> = runs.iter().map(|s| s.plateau_area()).collect();
    let extrapolated = richardson(plateau[0], plateau[1]);
    assert!((extrapolated - EVOLVER_AREA).abs() < 3e-5, "Plateau area {plateau:?} → {extrapolated}");
    for s in &runs {
        assert!((s.conjugate_area / s.plateau_area() - 1.0).abs() < 1e-6);
    }
}

//! Figure 4.3 (`experiments/ci/figures.toml` restricted to it): Schwarz P's free-boundary problem
//! as the member of a family of Dirichlet problems on the hexagon of box edges 1, 1, t whose
//! conjugate closes in a cube (module doc of runner/kinds/src/figure/free_boundary.rs). The
//! `data` table holds the root against the symmetric t = 1, the drawn members' closing gaps
//! against a finer mesh, the mirror sides' planarity against 0 and the cell area against
//! Schoen's 2.3451 and the `schwarz_p` construction from the Schwarz D quadrilateral; the
//! decoded image shows the contours, boxes, gap curve and root in their key's colours.

mod common;
use common::{figure_png, figure_row, Sandbox};

#[test]
fn dirichlet_family_figure_closes_at_the_cube() {
    let sb = Sandbox::new("figures-more-e");
    let file = common::restricted_ci_figures(&sb, &["4.3"], 5, "figures_more_e.toml");
    let dir = common::run_all_expectations_hold(&sb, &file, "a", "1", "ci_figures");
    let rows = common::figure_data(&dir);
    // The root: the Petrie hexagon's 3-fold symmetry puts the smooth root at t = 1 (the mesh
    // lacks it: 0.0053 off at 105 triangles); the gap there is Brent's residual.
    let (t, one) = figure_row(&rows, "4.3", 1, "cube_root_t");
    assert!(one == 1.0 && (t - 1.0).abs() < 0.01 && t != 1.0, "t* = {t}");
    let (gap, zero) = figure_row(&rows, "4.3", 1, "closing_gap");
    assert!(zero == 0.0 && gap.abs() < 1e-6, "gap at the root {gap}");
    // The drawn members below and above the root do not close (gap < 0: C < A), and their gaps
    // agree with the 291-triangle mesh to its O(h²) error.
    for panel in [0, 2] {
        let (g, fine) = figure_row(&rows, "4.3", panel, "closing_gap");
        assert!(g < -0.05 && (g - fine).abs() < 0.004, "panel {panel}: {g} vs {fine}");
        let (w, _) = figure_row(&rows, "4.3", panel, "plane_width_over_side");
        assert!(w.abs() < 1e-12, "panel {panel}: planes {w}");
    }
    // The cell area of the root member against Schoen and against the 48-piece schwarz_p cell.
    let (area, schoen) = figure_row(&rows, "4.3", 1, "unit_cell_area");
    assert!(schoen == 2.3451 && (area - schoen).abs() < 0.012 && area < schoen, "{area}");
    let (same, schwarz) = figure_row(&rows, "4.3", 1, "unit_cell_area_vs_schwarz_p");
    assert!(same == area && (schwarz - schoen).abs() < 0.02 && (area - schwarz).abs() < 0.015, "{schwarz}");
    // The image: four panels a row; each key colour drawn beyond its swatch (12 × 12 pixels at
    // 160-pixel panels, + 50): the contours in three panels, the boxes in three, the curve and the
    // root's line (measured 216 pixels with its swatch).
    let png = figure_png(&dir, "4.3");
    let img = image::load_from_memory(&png).unwrap();
    assert!(img.width() >= 4 * 160 && img.height() >= 2 * 160, "{}×{}", img.width(), img.height());
    for (name, c) in [
        ("contour", [0.8, 0.1, 0.2]),
        ("box", [0.3, 0.3, 0.35]),
        ("curve", [0.1, 0.3, 0.85]),
        ("root", [0.1, 0.55, 0.25]),
    ] {
        let n = common::pixels_of(&png, c);
        assert!(n > 144 + 50, "{name}: {n} pixels");
    }
}

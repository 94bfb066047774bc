//! Figures 4.1, 4.4, 4.5, 5.8, 5.9, 5.10 and 5.11 (chapters 4–5) of `experiments/ci/figures.toml` (the whole file runs,
//! ~1.5 s: restricting the sweep would leave the other chapters' expectations without rows). The
//! data each picture draws is checked against references computed here — Thm 107's growth
//! exponent a = arccosh(1 + δ²/(1 + cos 2π/k))/δ, Lemma 105's and Lemma 111's next vertices against Thm 107's
//! cosh meridian and Thm 112's sinh spacing, zero period at the root (Alg. 144), the rim
//! diagnosis (closed rims; the dual graph's teeth are obtuse angles, the drawing through the edge
//! points has none) — and the images decode, have their size, show the surfaces, and are the same
//! bytes on a second run.

mod common;
use common::Sandbox;

/// Runs the file into `out` and returns (data rows by column name, the seven PNGs).
fn run(sb: &Sandbox, out: &str) -> (Vec<common::FigureRow>, [Vec<u8>; 7]) {
    let (dir, rows) = common::run_ci_figures(sb, out);
    let png = |figure: &str| common::figure_png(&dir, figure);
    (rows, [png("4.1"), png("5.9"), png("5.10"), png("5.8"), png("5.11"), png("4.4"), png("4.5")])
}

fn values(rows: &[std::collections::BTreeMap<String, String>], figure: &str, quantity: &str, col: &str) -> Vec<f64> {
    rows.iter()
        .filter(|r| r["figure"] == figure && r["quantity"] == quantity)
        .map(|r| r[col].parse::<f64>().unwrap())
        .collect()
}

/// Share of pixels differing from the white background.
fn ink(png: &[u8], width: u32) -> f64 {
    let img = image::load_from_memory(png).unwrap().to_rgba8();
    assert!(img.width() > width, "several panels side by side");
    img.pixels().filter(|p| p.0 != [255, 255, 255, 255]).count() as f64 / (img.width() * img.height()) as f64
}

#[test]
fn chapter_4_and_5_figures_draw_their_data() {
    let sb = Sandbox::new("figures-fig45");
    let (rows, pngs) = run(&sb, "a");

    // 4.1: k = 4 and k = 16 at δ = 0.25 (experiments/ci/figures.toml defaults).
    let delta: f64 = 0.25;
    let a = |k: f64| (1.0 + delta * delta / (1.0 + (std::f64::consts::TAU / k).cos())).acosh() / delta;
    let growth = values(&rows, "4.1", "growth_exponent", "value");
    assert_eq!(growth.len(), 2);
    // 1e-12: twelve ring steps of the recursion (4.17) in f64, measured ~1e-15.
    assert!((growth[0] - a(4.0)).abs() < 1e-12 && (growth[1] - a(16.0)).abs() < 1e-12, "{growth:?}");
    assert!(growth[0] > growth[1] + 0.35, "k = 4 grows faster than k = 16: {growth:?}");
    assert!(values(&rows, "4.1", "max_relative_area_gradient", "value").iter().all(|g| *g < 1e-12));

    // 4.4: Lemma 105's closed-form q4 is the next vertex of Thm 107's meridian x = cosh(a z) of the
    // drawn catenoid (12 meridians, 9 rings over |z| ≤ 1.2, so δ = 0.3; p on ring 5, q4 at z = 0.6),
    // a = arccosh(1 + δ²/(1 + cos 30°))/δ — computed here; 1e-12: closed forms, rounding ~1e-16.
    let d: f64 = 0.3;
    let a = (1.0 + d * d / (1.0 + (std::f64::consts::PI / 6.0).cos())).acosh() / d;
    let x = values(&rows, "4.4", "lemma105_x", "value");
    assert!(x.len() == 1 && (x[0] - (a * 0.6).cosh()).abs() < 1e-12, "{x:?}");
    assert!(values(&rows, "4.4", "lemma105_y", "value").iter().all(|y| (y - 0.6).abs() < 1e-12));
    // 4.5: Lemma 111's t from (s_1, s_2) is s_3 = r sinh(x0 + 3δ)/sin θ (θ = π/8, δ = r = 0.3, x0 = 0.15).
    let s3 = 0.3 * (0.15f64 + 0.9).sinh() / (std::f64::consts::PI / 8.0).sin();
    let t = values(&rows, "4.5", "lemma111_outer_radius", "value");
    assert!(t.len() == 1 && (t[0] - s3).abs() < 1e-12, "{t:?} vs {s3}");
    assert_eq!(values(&rows, "4.5", "z_axis_edges", "value"), [10.0]);
    // Identities (stencils area-critical, coplanar, helicoids minimal before and after moving every
    // p', vertices on the smooth helicoid): rounding ~1e-16 … 1e-15, bounds 1e-12 (1e-13 for planarity).
    for (figure, quantity, bound, count) in [
        ("4.4", "stencil_relative_area_gradient", 1e-12, 1),
        ("4.4", "stencil_coplanarity", 1e-13, 1),
        ("4.4", "max_relative_area_gradient", 1e-12, 1),
        ("4.4", "smooth_helicoid_distance", 1e-13, 1),
        ("4.5", "star_p_relative_area_gradient", 1e-12, 1),
        ("4.5", "star_p_prime_relative_area_gradient", 1e-12, 1),
        ("4.5", "star_p_prime_planarity", 1e-13, 1),
        ("4.5", "moved_p_prime_relative_area_gradient", 1e-12, 1),
        ("4.5", "moved_centres_max_relative_area_gradient", 1e-12, 1),
        ("4.5", "max_relative_area_gradient", 1e-12, 1),
        ("4.5", "smooth_helicoid_distance", 1e-13, 1),
    ] {
        let v = values(&rows, figure, quantity, "value");
        assert!(v.len() == count && v.iter().all(|x| x.abs() < bound), "{figure} {quantity}: {v:?}");
    }

    // 5.9: the key frames' periods change sign between τ = 0 and 0.5 (thesis §5.6: the handle top
    // moves from below to above the outer plane) and equal the octo_period kind's (31 triangles).
    let p = values(&rows, "5.9", "period", "value");
    assert!(p.len() == 3 && p[0] < 0.0 && 0.0 < p[1] && p[1] < p[2], "{p:?}");
    assert!(values(&rows, "5.9", "period", "error").iter().all(|e| *e < 1e-10));

    // 5.10: three period-free patches, rims of conjugate points in their planes, closed cube cell.
    let periods = values(&rows, "5.10", "period_at_root", "value");
    assert!(periods.len() == 3 && periods.iter().all(|p| p.abs() < 1e-9), "{periods:?}");
    assert_eq!(values(&rows, "5.10", "rim_centre_vertices", "value"), [0.0; 3]);
    assert!(values(&rows, "5.10", "rim_plane_distance", "value").iter().all(|d| *d < 1e-9));
    let open = values(&rows, "5.10", "cube_cell_open_edges", "value");
    let expected = values(&rows, "5.10", "cube_cell_open_edges", "reference");
    assert!(open.len() == 1 && open == expected && open[0] > 0.0 && open[0] % 48.0 == 0.0, "{open:?} vs {expected:?}");
    // The corner tips: at each of the five corners the drawn rim angle against the dihedral angle
    // of the two arc planes, which by Thm 141 (1) and the O,C-TO contour are π/2 at four corners
    // and π/4 at one (reference 1e-8: the angle bound evaluate_octo enforces). The drawn angle
    // converges with the mesh (measured 0.650/0.048/0.016 rad at 7/31/105 triangles; bounds 0.7,
    // 0.06, 0.03), and the corner point stays within O(1) rim edges of its neighbours (≤ 2.2, 1.2).
    let angle = |c: &str| {
        let rows: Vec<_> = rows.iter().filter(|r| r["figure"] == "5.10" && r["quantity"] == "corner_angle").collect();
        rows.iter().map(|r| (r["panel"].parse::<usize>().unwrap(), r[c].parse::<f64>().unwrap())).collect::<Vec<_>>()
    };
    let (drawn, dihedral) = (angle("value"), angle("reference"));
    assert_eq!(drawn.len(), 15, "five corners per panel: {drawn:?}");
    for panel in 0..3 {
        let mut wedges: Vec<f64> = dihedral.iter().filter(|(p, _)| *p == panel).map(|(_, d)| *d).collect();
        wedges.sort_by(f64::total_cmp);
        let exact = [
            std::f64::consts::FRAC_PI_4,
            std::f64::consts::FRAC_PI_2,
            std::f64::consts::FRAC_PI_2,
            std::f64::consts::FRAC_PI_2,
            std::f64::consts::FRAC_PI_2,
        ];
        assert!(wedges.iter().zip(exact).all(|(w, x)| (w - x).abs() < 1e-8), "panel {panel}: {wedges:?}");
        let worst = drawn
            .iter()
            .zip(&dihedral)
            .filter(|((p, _), _)| *p == panel)
            .map(|((_, a), (_, d))| (a - d).abs())
            .fold(0.0, f64::max);
        assert!(worst < [0.7, 0.06, 0.03][panel], "panel {panel}: corner angle error {worst}");
    }
    let reach = values(&rows, "5.10", "corner_reach", "value");
    assert!(reach.len() == 3 && reach[0] < 2.2 && reach[1] < 1.2 && reach[2] < 1.2, "{reach:?}");

    // 5.8: the closed contour Γ ⊂ S³ carries ∂M, its stereographic image is five circle arcs
    // (references: 0 — closing, incidence and circle-preservation are identities, rounding ~1e-16,
    // bound 1e-12), and the conjugate patch keeps Γ's corner angles (Thm 141 (1), 1e-8 rad, the
    // bound evaluate_octo enforces), has planar arcs (Thm 141 (3), 1e-9) and no period (Brent, 1e-9).
    for (quantity, bound) in [
        ("contour_closing_residual", 1e-12),
        ("boundary_on_contour", 1e-12),
        ("projected_arc_circle_deviation", 1e-12),
        ("max_angle_error", 1e-8),
        ("max_plane_spread", 1e-9),
        ("period_at_root", 1e-9),
    ] {
        let v = values(&rows, "5.8", quantity, "value");
        assert!(v.len() == 1 && v[0].abs() < bound, "5.8 {quantity}: {v:?}");
    }

    // 5.11: six period-free members, H·a signed by the branch and growing in |H·a| with l1 (the
    // conjugate has H = 1, so H·a = a ≈ 1.634 l1 near the minimal surface), the l1 = 0.03 members
    // within 0.015 of the minimal O,C-TO's t ≈ 0.208 (Brakke's octoadj; thesis: the minimal
    // surface is in the middle of the sequence), the ends equal to the octo_period roots (1e-10).
    let periods = values(&rows, "5.11", "period_at_root", "value");
    assert!(periods.len() == 6 && periods.iter().all(|p| p.abs() < 1e-9), "{periods:?}");
    let t_min = values(&rows, "5.11", "t_star_minimal", "value");
    assert!(t_min.len() == 2 && t_min.iter().all(|t| (t - 0.208).abs() < 0.015), "{t_min:?}");
    let h = values(&rows, "5.11", "signed_h_a", "value");
    assert!(h.len() == 4 && h[0] < h[1] && h[1] < 0.0 && 0.0 < h[2] && h[2] < h[3], "{h:?}");
    assert!((h[1] / 0.03 + 1.634).abs() < 0.06 && (h[2] / 0.03 - 1.634).abs() < 0.06, "{h:?}");
    assert!(values(&rows, "5.11", "t_star", "error").iter().all(|e| *e < 1e-10));

    // The dual graph's rim teeth are obtuse angles (reversed dual edges), counted two ways; the
    // dual cells through X*(T) fold there and reach beyond the arc planes (their face points'
    // distance), while the drawing through the edge points X*(m_e) has no rim fold and stays inside
    // every arc plane (1e-9 a, OctoSetup::plane_tolerance) in every O,C-TO figure.
    let reversed = values(&rows, "5.10", "rim_edges_reversed", "value");
    let obtuse = values(&rows, "5.10", "rim_edges_reversed", "reference");
    assert!(
        reversed.iter().zip(&obtuse).all(|(r, o)| (r - o).abs() <= 1.0) && reversed[2] > 0.0,
        "{reversed:?} {obtuse:?}"
    );
    let dual_folds = values(&rows, "5.10", "dual_cell_rim_folds", "value");
    assert!(dual_folds.len() == 3 && dual_folds.iter().all(|&f| f > 0.0), "{dual_folds:?}");
    let dual_beyond = values(&rows, "5.10", "dual_cell_beyond_planes", "value");
    let face_points = values(&rows, "5.10", "dual_cell_beyond_planes", "reference");
    assert!(dual_beyond.iter().zip(&face_points).all(|(d, f)| *d > 0.01 && (d - f).abs() < 1e-12), "{dual_beyond:?}");
    for figure in ["5.8", "5.9", "5.10", "5.11"] {
        let folds = values(&rows, figure, "rim_folds", "value");
        assert!(!folds.is_empty() && folds.iter().all(|&f| f == 0.0), "{figure} rim folds {folds:?}");
        let beyond = values(&rows, figure, "beyond_planes", "value");
        assert!(beyond.len() == folds.len() && beyond.iter().all(|&d| d < 1e-9), "{figure} beyond {beyond:?}");
    }
    let overlap = values(&rows, "5.10", "cube_cell_overlap", "value");
    let dual_overlap = values(&rows, "5.10", "dual_cell_cube_cell_overlap", "value");
    let gap = values(&rows, "5.10", "cube_cell_seam_gap", "value");
    assert!(overlap[0] < 1e-9 && gap[0] < 1e-9 && dual_overlap[0] > 0.01, "{overlap:?} {gap:?} {dual_overlap:?}");

    // Images: PNG, several 160-pixel panels, surfaces drawn (> 5 % ink), deterministic.
    for png in &pngs {
        assert_eq!(&png[1..4], b"PNG");
        let share = ink(png, 2 * 160);
        assert!(share > 0.05 && share < 0.9, "ink share {share}");
    }
    let (_, again) = run(&sb, "b");
    assert!(pngs == again, "same bytes on a second run");
}

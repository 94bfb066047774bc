//! Figures 1.2, 2.3, 3.2, 3.3 and 8.6–8.8 (`experiments/ci/figures.toml` restricted to them): vertex
//! classes and curve angles on the voxel pretzel, and the interpolation of Rivara hierarchies
//! (module docs of runner/kinds/src/figure/vertex_angles.rs, nonconforming.rs and
//! hierarchies.rs). The `data`
//! table holds each figure to its exact reference — Gauss–Bonnet Σ K = 2πχ = −4π, the exact cone
//! angles 3π/2, 2π, 5π/2 and their halves θ_l = θ_r, the red-green crossings (2) against none
//! for Rivara, the union and level-map identities exactly; the decoded images show every colour
//! their keys name (flat fills, so exact pixel colours), and are byte-identical on a second run
//! with another thread count.

use std::f64::consts::PI;

mod common;
use common::{figure_png, Sandbox};

const FIGURES: [&str; 7] = ["1.2", "2.3", "8.6", "8.7", "8.8", "3.2", "3.3"];

fn run(sb: &Sandbox, out: &str, threads: &str) -> std::path::PathBuf {
    let file = common::restricted_ci_figures(sb, &FIGURES, 30, "figures_more_b.toml");
    common::run_all_expectations_hold(sb, &file, out, threads, "ci_figures")
}

fn tint(c: [f32; 3], t: f32) -> [f32; 3] {
    c.map(|x| x + (1.0 - x) * t)
}

#[test]
fn definition_and_hierarchy_figures_show_their_data() {
    let sb = Sandbox::new("figures-more-b");
    let dir = run(&sb, "a", "1");
    let rows = common::figure_data(&dir);
    let get = |fig: &str, panel: usize, q: &str| common::figure_row(&rows, fig, panel, q);
    // 1.2: Gauss–Bonnet on the genus-2 pretzel, Σ K = −4π to rounding; the exact counts.
    let (sum, reference) = get("1.2", 0, "gauss_bonnet");
    assert!((reference + 4.0 * PI).abs() < 1e-14 && (sum - reference).abs() < 1e-12, "{sum}");
    assert_eq!(get("1.2", 0, "spherical_vertices"), (8.0, 8.0));
    assert_eq!(get("1.2", 0, "hyperbolic_vertices"), (16.0, 16.0));
    for (panel, theta) in [(1, 1.5 * PI), (2, 2.0 * PI), (3, 2.5 * PI)] {
        let (v, r) = get("1.2", panel, "theta");
        assert!((r - theta).abs() < 1e-15 && (v - theta).abs() < 1e-12, "panel {panel}: θ = {v}");
        assert!((get("1.2", panel, "excess").0 - (2.0 * PI - theta)).abs() < 1e-12);
        assert!(get("1.2", panel, "unfolding_isometry").0 < 1e-12);
    }
    // 2.3: straightest through each vertex, θ_l = θ_r = θ/2 from the traced 3-D points.
    for (panel, theta) in [(0, 1.5 * PI), (1, 2.0 * PI), (2, 2.5 * PI)] {
        assert!(get("2.3", panel, "theta_l_minus_theta_r").0.abs() < 1e-9);
        assert!((get("2.3", panel, "theta_l").0 - 0.5 * theta).abs() < 1e-9, "panel {panel}");
    }
    // 8.6: red-green overlays cross (new vertices at the midlines' midpoints), Rivara nests.
    assert_eq!(get("8.6", 2, "crossings"), (2.0, 2.0));
    assert!(get("8.6", 2, "crossing_offset").0 < 1e-12);
    assert_eq!(get("8.6", 5, "crossings"), (0.0, 0.0));
    assert_eq!(get("8.6", 5, "union_leaves_in_neither").0, 0.0);
    // 8.7 and 8.8: Thms 179–180 and eq. 8.1 exactly.
    assert_eq!(get("8.7", 1, "h1_nodes_outside").0, 0.0);
    assert_eq!(get("8.7", 2, "h2_nodes_outside").0, 0.0);
    assert_eq!(get("8.7", 3, "union_nodes_defect").0, 0.0);
    let (leaves, expected) = get("8.7", 3, "union_leaves");
    assert!(leaves == expected && leaves > 100.0, "{leaves}");
    for (panel, q) in
        [(0, "level_map_offset"), (2, "central_step_offset"), (1, "key_offset"), (3, "coarse_vertex_offset")]
    {
        assert!(get("8.8", panel, q).0 < 1e-12, "8.8 {q}");
    }

    // 3.2, 3.3: Thm 66's cotangent energy, Prop. 70's equal energies, Prop. 69's closed path.
    let (cot, energy) = get("3.2", 0, "energy_cot_formula");
    assert!((cot - energy).abs() < 1e-12 * energy && energy > 0.1, "{cot} {energy}");
    let (e_star, e_u) = get("3.2", 0, "conjugate_energy");
    assert!((e_star - e_u).abs() < 1e-12 * e_u, "{e_star} {e_u}");
    assert!(get("3.3", 0, "flux_harmonic").0.abs() < 1e-12);
    let (flux, cot_flux) = get("3.3", 1, "flux_r2");
    assert!((flux - cot_flux).abs() < 1e-12 && flux > 0.0, "{flux} {cot_flux}");

    // What the captions claim is visible: every key colour, as flat fills and swatches.
    let (red, green, blue) = ([0.85, 0.25, 0.2], [0.3, 0.65, 0.35], [0.2, 0.4, 0.85]);
    let png = figure_png(&dir, "1.2");
    let img = image::load_from_memory(&png).unwrap();
    // Five panels in two rows of three (160-pixel CI panels).
    assert!(img.width() >= 3 * 160 && img.height() >= 2 * 160, "{}×{}", img.width(), img.height());
    for (name, c) in [("spherical", red), ("Euclidean", green), ("hyperbolic", blue)] {
        assert!(common::pixels_of(&png, c) > 50, "1.2: the {name} swatch");
        assert!(common::pixels_of(&png, tint(c, 0.6)) > 200, "1.2: the {name} star's faces");
    }
    assert!(common::pixels_of(&png, tint(blue, 0.15)) > 200, "1.2: the hyperbolic star's second sheet");
    let png = figure_png(&dir, "2.3");
    for (name, c) in [("θ_l", [0.95, 0.6, 0.1]), ("θ_r", [0.55, 0.3, 0.75]), ("geodesic", [0.8, 0.1, 0.2])] {
        assert!(common::pixels_of(&png, c) > 200, "2.3: {name}");
    }
    let png = figure_png(&dir, "8.6");
    assert!(
        common::pixels_of(&png, [0.92, 0.45, 0.4]) > 500 && common::pixels_of(&png, [0.45, 0.78, 0.45]) > 500,
        "8.6: red, green"
    );
    assert!(common::pixels_of(&png, [0.05, 0.05, 0.05]) > 20, "8.6: the crossings");
    for fig in ["8.7", "8.8"] {
        let png = figure_png(&dir, fig);
        for c in [[0.93, 0.55, 0.45], [0.5, 0.65, 0.95], [0.8, 0.7, 0.9]] {
            assert!(common::pixels_of(&png, c) > 100, "{fig}: {c:?}");
        }
    }

    let png = figure_png(&dir, "3.2");
    for c in [[0.95, 0.8, 0.55], [0.7, 0.82, 0.95]] {
        assert!(common::pixels_of(&png, c) > 200, "3.2: T_1, T_2 {c:?}");
    }
    let png = figure_png(&dir, "3.3");
    assert!(
        common::pixels_of(&png, [0.88, 0.9, 0.8]) > 200 && common::pixels_of(&png, [0.8, 0.1, 0.2]) > 100,
        "3.3: star, γ"
    );

    let again = run(&sb, "b", "2");
    for fig in FIGURES {
        assert!(figure_png(&dir, fig) == figure_png(&again, fig), "{fig} differs between -j 1 and -j 2");
    }
    assert_eq!(std::fs::read(dir.join("data.csv")).unwrap(), std::fs::read(again.join("data.csv")).unwrap());
}

//! Figures 6.7–6.9, 4.2 and 5.3 (`experiments/ci/figures.toml` restricted to them): the
//! eigenvector fields of the gallery's Enneper, trinoid and Costa portions and Schwarz P by the
//! discrete conjugate construction. The images decode, show a coloured surface
//! with both ends of the diverging key and are byte-identical on a second run with another
//! thread count; the `data` table holds each figure to the thesis' indexes (1, 3, 5), the
//! trinoid's planar reference λ₀ (geom's noid tests: −18.6609), the exact double eigenvalue
//! and 3-fold axis of the trinoid and the certified positions (module doc of
//! runner/kinds/src/figure/minimal_modes.rs); Schwarz P's planar mirror sides, cube, group of
//! order 48 and cell area converging at O(h²) to Schoen's 2.3451 (schwarz_cells.rs).

mod common;
use common::{figure_png, Sandbox};

const FIGURES: [&str; 5] = ["6.7", "6.8", "6.9", "4.2", "5.3"];

/// experiments/ci/figures.toml with the sweep and the `[[expect]]` blocks of these figures only.
fn restricted_file(sb: &Sandbox) -> std::path::PathBuf {
    common::restricted_ci_figures(sb, &FIGURES, 24, "figures6x.toml")
}

/// Runs the restricted file with `threads`: every expectation holds (exit status 0).
fn run(sb: &Sandbox, out: &str, threads: &str) -> std::path::PathBuf {
    let file = restricted_file(sb);
    common::run_all_expectations_hold(sb, &file, out, threads, "ci_figures")
}

/// (pixels that are not background, strongly red, strongly blue) of a decoded image.
fn colours(png: &[u8]) -> (usize, usize, usize) {
    let img = image::load_from_memory(png).unwrap().to_rgba8();
    assert!(
        img.width() >= 3 * 160 && img.height() >= 150,
        "three 160-pixel panels (each cropped to its surface), captions: {}×{}",
        img.width(),
        img.height()
    );
    let px = || img.pixels().map(|p| p.0.map(i32::from));
    let ink = px().filter(|p| p[..3] != [255, 255, 255]).count();
    let red = px().filter(|p| p[0] > 150 && p[0] - p[2] > 80).count();
    let blue = px().filter(|p| p[2] > 150 && p[2] - p[0] > 80).count();
    (ink, red, blue)
}

#[test]
fn minimal_surface_eigenvector_figures_show_their_data() {
    let sb = Sandbox::new("figures-fig6x");
    let dir = run(&sb, "a", "1");
    let rows = common::figure_data(&dir);
    let get = |fig: &str, panel: usize, q: &str| common::figure_row(&rows, fig, panel, q);
    // The thesis' indexes (§6.5: Enneper 1, trinoid 3, Costa 5) as certified inertia counts.
    for (fig, index) in [("6.7", 1.0), ("6.8", 3.0), ("6.9", 5.0)] {
        assert_eq!(get(fig, 0, "index"), (index, index), "{fig}");
        let drawn = rows.iter().filter(|r| r.0 == fig && r.2 == "lambda" && r.3 < 0.0).count();
        assert_eq!(drawn as f64, index, "{fig}: the negative eigenvalues drawn");
        // Positions: the solve's cluster start equals the inertia count below it, exactly.
        for r in rows.iter().filter(|r| r.0 == fig && r.2 == "position") {
            assert_eq!(r.3, r.4, "{fig} panel {}", r.1);
        }
        // 0.01: operator normals (area-weighted) vs render-mesh vertex normals.
        for r in rows.iter().filter(|r| r.0 == fig && r.2 == "arrows_normal_fraction") {
            assert!(r.3 > 0.99 && r.3 <= 1.0 + 1e-12, "{fig} panel {}: {}", r.1, r.3);
        }
    }
    // Trinoid ρ = 0.3: planar reference −18.6609 (Richardson of 16/32 intervals, geom noid tests;
    // 8/16 here, within 5e-3) and the discrete λ₀ within the 8-interval O(h²) error of it.
    let (l0, mu0) = get("6.8", 0, "lambda");
    assert!((mu0 + 18.6609).abs() < 5e-3, "{mu0}");
    assert!((l0 - mu0).abs() < 1.0 && l0 < 0.0, "{l0}");
    // λ₁ = λ₂ (double), λ₃ > 0 the first positive one, drawn from above.
    let (l1, l2, l3) = (get("6.8", 1, "lambda").0, get("6.8", 2, "lambda").0, get("6.8", 3, "lambda").0);
    assert!((l1 - l2).abs() < 1e-10 * l1.abs() && l1 < 0.0 && l3 > 0.0, "{l1} {l2} {l3}");
    assert!(get("6.8", 0, "axis_symmetry").0 < 1e-12);
    // The thesis' −1.31/3.79 only to 0.25: its cut-off is not printed.
    let (ratio, thesis) = get("6.8", 1, "lambda1_over_lambda0");
    assert!((thesis + 1.31 / 3.79).abs() < 1e-12 && (ratio - thesis).abs() < 0.25, "{ratio}");
    // Costa: λ₄ < 0 < λ₅, D4's double λ₁ = λ₂.
    assert!(get("6.9", 4, "lambda").0 < 0.0 && get("6.9", 5, "lambda").0 > 0.0);
    assert!(get("6.9", 1, "double_split").0 < 1e-10);

    // Schwarz P (Schoen 1970: 2.3451 per unit cube): planar sides to rounding, a cube, the cell
    // area's error falling by ≈ 4 per halving of h (O(h²); measured 3.9, 3.9).
    for fig in ["4.2", "5.3"] {
        assert!(get(fig, 0, "plane_width_over_side").0 < 1e-12 && get(fig, 0, "half_side_mismatch").0 < 1e-12);
    }
    let errors: Vec<f64> = (0..3).map(|l| (get("4.2", l, "unit_cell_area").0 - 2.3451).abs()).collect();
    assert!(errors[0] < 0.015 && errors[0] / errors[1] > 3.0 && errors[1] / errors[2] > 3.0, "{errors:?}");
    assert_eq!(get("5.3", 0, "group_order"), (48.0, 48.0));
    for axis in ["x", "y", "z"] {
        assert!((get("5.3", 0, &format!("cell_extent_{axis}")).0 - 1.0).abs() < 5e-6);
    }

    let again = run(&sb, "b", "2");
    for fig in FIGURES {
        let png = figure_png(&dir, fig);
        let (ink, red, blue) = colours(&png);
        // A coloured surface with arrows: ≥ 5 % ink, both ends of the diverging key visible.
        let img = image::load_from_memory(&png).unwrap();
        let total = (img.width() * img.height()) as usize;
        assert!(ink > total / 20, "{fig}: ink {ink} of {total}");
        if fig.starts_with('6') {
            assert!(red > 200 && blue > 200, "{fig}: red {red}, blue {blue} of {total}");
        }
        assert!(png == figure_png(&again, fig), "{fig} differs between -j 1 and -j 2");
    }
    assert_eq!(std::fs::read(dir.join("data.csv")).unwrap(), std::fs::read(again.join("data.csv")).unwrap());
}

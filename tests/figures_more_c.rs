//! Figures 2.12, 2.6 and 6.3 (`experiments/ci/figures.toml` restricted to them; the print size from
//! `experiments/figures.toml`): the exponential map of straightest geodesics on the L-shaped
//! union of three unit cubes (module doc of runner/kinds/src/figure/exponential_map.rs) and the
//! discrete geodesic curvature of a parallel of the polyhedral torus against the straightest
//! geodesic continuing it (geodesic_curvature.rs), and two discrete minimal meshes with one trace
//! (tangential_freedom.rs: ∇area = 0 on both, the same area, Hausdorff distance 0). For 2.12 the
//! `data` table holds every ray's length t, the even split of the source's total angle (2π at a
//! face point, 5π/2 at the hyperbolic corner), κ_g = 0 at every vertex passed (Lemma 40), the rays
//! aimed at the spherical and hyperbolic corners passing through them, and Thm 42 / Lemma 44 on a
//! geodesic triangle around the spherical corner (∫_Δ K = π/2), to rounding; for 2.6 κ_g(p) as
//! the normalized angle to δ, κ_g(δ) = 0, Thm 42 on the band (an annulus, 0) to rounding, and the
//! parallel's total κ_g converging to −2π sin 60° at O(h²) (16 times closer on the mesh refined
//! 4×); each image decodes, shows its crimson and blue curves in both panels, is byte-identical
//! with another thread count and at print size is at least 1800 pixels wide.

mod common;
use common::{figure_png, project_root, Sandbox};

const FIGURES: [&str; 3] = ["2.12", "2.6", "6.3"];

/// Crimson (ray) and blue (circle) pixels in the columns [x0, x1) of a decoded image.
fn crimson_and_blue(img: &image::RgbaImage, x0: u32, x1: u32) -> (usize, usize) {
    let (mut crimson, mut blue) = (0, 0);
    for (x, _, p) in img.enumerate_pixels() {
        let [r, g, b, _] = p.0.map(i32::from);
        if x < x0 || x >= x1 {
            continue;
        }
        if r > 150 && r - g > 100 && r - b > 80 {
            crimson += 1;
        }
        if b > 150 && b - r > 100 {
            blue += 1;
        }
    }
    (crimson, blue)
}

#[test]
fn geodesic_and_tangential_freedom_figures_hold_their_identities() {
    let sb = Sandbox::new("figures-more-c");
    let file = common::restricted_ci_figures(&sb, &FIGURES, 23, "figures_more_c.toml");
    let dir = common::run_all_expectations_hold(&sb, &file, "a", "1", "ci_figures");
    let rows = common::figure_data(&dir);
    let find = |fig: &str, panel: usize, q: &str| common::figure_row(&rows, fig, panel, q);
    let get = |panel: usize, q: &str| find("2.12", panel, q);
    let (pi, tau) = (std::f64::consts::PI, std::f64::consts::TAU);
    for k in 0..2 {
        for q in ["ray_length", "angle_split", "kappa_g", "flat_circle"] {
            let (v, reference) = get(k, q);
            assert!(reference == 0.0 && v.abs() < 1e-13, "2.12 panel {k} {q}: {v}");
        }
        assert!(get(k, "developed_straightness").0 < 1e-11, "2.12 panel {k}");
    }
    // The total angles: Euclidean at the face point, five right angles at h.
    assert!((get(0, "source_angle").0 - tau).abs() < 1e-13);
    assert!((get(1, "source_angle").0 - 2.5 * pi).abs() < 1e-13);
    assert_eq!(get(0, "through_spherical"), (1.0, 1.0));
    assert_eq!(get(0, "through_hyperbolic"), (1.0, 1.0));
    // Thm 42 and Lemma 44 on the triangle holding s: K(s) = 2π − 3π/2.
    assert!((get(0, "gauss_bonnet").0 - tau).abs() < 1e-13);
    let (excess, k_delta) = get(0, "lemma_44");
    assert!((k_delta - pi / 2.0).abs() < 1e-13 && (excess - k_delta).abs() < 1e-13, "{excess} {k_delta}");

    // 2.6: Def. 38 = Def. 43 at p, δ straightest, Thm 42 on the annulus.
    let (angle, kappa) = find("2.6", 0, "normalized_angle");
    assert!(kappa < -0.1 && (angle - kappa).abs() < 1e-13, "{angle} {kappa}");
    assert!(find("2.6", 0, "delta_kappa_g").0.abs() < 1e-13);
    assert!(find("2.6", 0, "annulus_gauss_bonnet").0.abs() < 1e-12);
    // The smooth parallel v = 60° of the torus R = 3, r = 1: ∮κ_g = −2π sin v, O(h²).
    let smooth = -tau * (pi / 3.0).sin();
    let (coarse, reference) = find("2.6", 0, "ring_total");
    let (fine, _) = find("2.6", 0, "ring_total_fine");
    assert!((reference - smooth).abs() < 1e-14);
    let ratio = (coarse - smooth).abs() / (fine - smooth).abs();
    assert!((ratio - 16.0).abs() < 1.0, "refining 4× divides the error by {ratio}, not ≈ 16 (O(h²))");
    let (density, smooth_density) = find("2.6", 0, "kappa_g_density");
    assert!((smooth_density + (pi / 3.0).sin() / 3.5).abs() < 1e-15 && (density - smooth_density).abs() < 0.01);

    // 6.3: both meshes critical, Q planar, the same area and trace, different vertices.
    for k in 0..2 {
        assert!(find("6.3", k, "gradient_residual").0 < 1e-11, "6.3 panel {k}");
    }
    assert!(find("6.3", 0, "planarity").0 < 1e-12);
    let (area_b, area_a) = find("6.3", 1, "area");
    assert!(area_a > 4.0 && (area_b - area_a).abs() < 1e-12, "{area_a} {area_b}");
    assert!(find("6.3", 1, "hausdorff").0 < 1e-12);
    assert!(find("6.3", 1, "displacement").0 > 1e-3);
    assert_eq!(find("6.3", 1, "gauge_steps").0, 0.0);
    assert_eq!(find("6.3", 1, "vertices").0, find("6.3", 0, "vertices").0 + 4.0);

    let again = common::run_all_expectations_hold(&sb, &file, "b", "2", "ci_figures");
    for fig in FIGURES {
        let png = figure_png(&dir, fig);
        let img = image::load_from_memory(&png).unwrap().to_rgba8();
        if fig == "6.3" {
            // Grey surfaces with dark edges in both halves.
            for k in 0..2 {
                let (x0, x1) = (k * img.width() / 2, (k + 1) * img.width() / 2);
                let ink = img.enumerate_pixels().filter(|(x, _, p)| *x >= x0 && *x < x1 && p.0[0] < 60).count();
                assert!(ink > 200, "6.3 half {k}: {ink}");
            }
            assert!(png == figure_png(&again, fig), "{fig} differs between -j 1 and -j 2");
            continue;
        }
        for k in 0..2 {
            let (crimson, blue) = crimson_and_blue(&img, k * img.width() / 2, (k + 1) * img.width() / 2);
            assert!(crimson > 30 && blue > 30, "{fig} panel {k}: crimson {crimson}, blue {blue}");
        }
        assert!(png == figure_png(&again, fig), "{fig} differs between -j 1 and -j 2");
    }
    assert_eq!(std::fs::read(dir.join("data.csv")).unwrap(), std::fs::read(again.join("data.csv")).unwrap());

    // Print size: experiments/figures.toml draws it at least 1800 pixels wide.
    let text = std::fs::read_to_string(project_root().join("experiments/figures.toml")).unwrap();
    let start = text.find("figure = [").unwrap();
    let end = start + text[start..].find("\n]").unwrap() + 2;
    let head = text.split("\n[[expect]]").next().unwrap().len();
    let print =
        sb.write("print.toml", &format!("{}figure = [\"2.12\", \"2.6\", \"6.3\"]{}", &text[..start], &text[end..head]));
    let full = common::run_all_expectations_hold(&sb, &print, "print", "2", "figures");
    for fig in FIGURES {
        let img = image::load_from_memory(&figure_png(&full, fig)).unwrap();
        assert!(img.width() >= 1800, "{fig}: {} px wide", img.width());
        if fig == "6.3" {
            continue;
        }
        let (crimson, blue) = crimson_and_blue(&img.to_rgba8(), 0, img.width());
        assert!(crimson > 5_000 && blue > 5_000, "{fig} print: crimson {crimson}, blue {blue}");
    }
}

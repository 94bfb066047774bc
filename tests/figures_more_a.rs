//! Figures 6.1, 6.2, 5.2 and 2.7 (`experiments/ci/figures.toml` restricted to them; the print size
//! from `experiments/figures.toml`): unstable discrete minimal surfaces with their area-reducing
//! variation (module doc of runner/kinds/src/figure/unstable_graphs.rs) and the discrete
//! cylinders and Delaunay surfaces of §5.1 (delaunay_surfaces.rs) and the polyhedral
//! Gauss–Bonnet theorem (gauss_bonnet.rs). The `data` table holds
//! Enneper's index 1 (thesis §6.5) and its four stable, congruent quarters; the two catenoids
//! of Thm 107 through the same circles with index 1 and 0 as the smooth ones (h/a = 2.07 and
//! 0.59 against the critical 1.1997), each drawn eigenvalue equal to the second difference of
//! the area along the drawn field; Def. 113 at every vertex of the four surfaces of 5.2 and the
//! cylinder's H = 1/(a cos(π/12)) = 1.0352762; Thm 42's 2π for both heptagons of 2.7 and −2π
//! for their complements, to rounding; the images decode, show each panel's red field and both ends
//! of the diverging key, are byte-identical with another thread count and at print size are at
//! least 1800 pixels wide.

mod common;
use common::{figure_png, project_root, Sandbox};

const FIGURES: [&str; 4] = ["6.1", "6.2", "5.2", "2.7"];

/// Strongly red pixels in the columns [x0, x1) of a decoded image, and strongly blue ones anywhere.
fn red_and_blue(img: &image::RgbaImage, x0: u32, x1: u32) -> (usize, usize) {
    let px = |p: &image::Rgba<u8>| p.0.map(i32::from);
    let red =
        img.enumerate_pixels().filter(|(x, _, p)| *x >= x0 && *x < x1 && px(p)[0] > 150 && px(p)[0] - px(p)[2] > 80);
    let blue = img.pixels().filter(|p| px(p)[2] > 150 && px(p)[2] - px(p)[0] > 80).count();
    (red.count(), blue)
}

#[test]
fn unstable_minimal_surface_figures_show_their_variation() {
    let sb = Sandbox::new("figures-more-a");
    let file = common::restricted_ci_figures(&sb, &FIGURES, 29, "figures_more_a.toml");
    let dir = common::run_all_expectations_hold(&sb, &file, "a", "1", "ci_figures");
    let rows = common::figure_data(&dir);
    let get = |fig: &str, panel: usize, q: &str| common::figure_row(&rows, fig, panel, q);
    // 6.1: index 1 for 1 < r < √3, one negative eigenvalue drawn, the quarters stable and equal.
    assert_eq!(get("6.1", 0, "index"), (1.0, 1.0));
    assert!(get("6.1", 0, "lambda").0 < 0.0);
    assert_eq!(get("6.1", 2, "quarter_index"), (0.0, 0.0));
    assert!(get("6.1", 2, "quarter_congruence").0 < 1e-10);
    let (gap, _) = get("6.1", 2, "quarter_interlacing");
    assert!(gap > 0.0, "the quarter's λ₀ lies above the whole portion's (min–max): {gap}");
    // The smooth rim's max N₃ = (1.44 − 1)/(1.44 + 1) = 0.18033 within O(h).
    let (nz, smooth) = get("6.1", 0, "max_face_normal_z");
    assert!((smooth - 0.44 / 2.44).abs() < 1e-15 && (nz - smooth).abs() < 0.01, "{nz}");
    // 6.2: thin index 1 with λ₀ < 0, fat index 0 with λ₀ > 0; the smooth catenoids' λ₀ through
    // circles of radius 2 at ±1: waists a = 0.4700, 1.6966 (R = a cosh(1/a)).
    assert_eq!(get("6.2", 0, "index"), (1.0, 1.0));
    assert_eq!(get("6.2", 1, "index"), (0.0, 0.0));
    let (thin, fat) = (get("6.2", 0, "lambda"), get("6.2", 1, "lambda"));
    assert!(thin.0 < 0.0 && thin.1 < 0.0 && fat.0 > 0.0 && fat.1 > 0.0, "{thin:?} {fat:?}");
    for k in 0..2 {
        // The second difference of the area along the drawn field is its eigenvalue (O(ε²)).
        let (second, lambda) = get("6.2", k, "second_difference");
        assert!((second - lambda).abs() < 2e-6 * lambda.abs().max(1.0), "{k}: {second} {lambda}");
        assert!(get("6.2", k, "gradient_residual").0 < 1e-13);
        assert!((get("6.2", k, "boundary_radius").0 - 2.0).abs() < 1e-12);
    }
    // The drawn eigenvectors: 6.1's whole portion (panel 0) and quarter (2), 6.2's two catenoids.
    for (fig, panel) in [("6.1", 0), ("6.1", 2), ("6.2", 0), ("6.2", 1)] {
        let (position, count) = get(fig, panel, "position");
        assert_eq!(position, count, "{fig} panel {panel}");
        assert!(get(fig, panel, "arrows_normal_fraction").0 > 0.99);
    }
    // The thin one has the larger area, as the smooth unstable catenoid.
    assert!(get("6.2", 0, "area").0 > get("6.2", 1, "area").0);
    // 5.2: ∇area = H∇vol at every vertex of the four surfaces; the thesis' cylinder H.
    for k in 0..4 {
        assert!(get("5.2", k, "residual").0 < 1e-12, "5.2 panel {k}");
    }
    let (h, thesis) = get("5.2", 0, "mean_curvature");
    assert!((thesis - 1.035_276_180_410_083).abs() < 1e-15 && (h - thesis).abs() < 1e-12, "{h}");
    assert_eq!(get("5.2", 0, "h_independent_of_e").0, 0.0);
    assert!((get("5.2", 3, "mean_curvature").0 - 4.0 / 3.0).abs() < 1e-12);
    // 2.7: Thm 42 for the heptagon (χ = 1) and its complement on the torus (χ = −1).
    let tau = std::f64::consts::TAU;
    for k in 0..2 {
        assert!((get("2.7", k, "gauss_bonnet").0 - tau).abs() < 1e-13, "2.7 panel {k}");
        assert!((get("2.7", k, "complement").0 + tau).abs() < 1e-12, "2.7 panel {k}");
        assert!((get("2.7", k, "reshetnyak").0 - tau).abs() < 1e-13, "2.7 panel {k}");
        let (k_in, recomputed) = get("2.7", k, "interior_curvature");
        assert!(k_in > 0.1 && (k_in - recomputed).abs() < 1e-13, "2.7 panel {k}: {k_in}");
    }

    let again = common::run_all_expectations_hold(&sb, &file, "b", "2", "ci_figures");
    for fig in FIGURES {
        let png = figure_png(&dir, fig);
        let img = image::load_from_memory(&png).unwrap().to_rgba8();
        if fig == "2.7" {
            // Two panels with the crimson polygon and red (K > 0) vertices; the key's blue end.
            for k in 0..2 {
                let (red, _) = red_and_blue(&img, k * img.width() * 9 / 20, (k + 1) * img.width() * 9 / 20);
                assert!(red > 100, "2.7 panel {k}: red {red}");
            }
            assert!(red_and_blue(&img, 0, img.width()).1 > 50, "2.7: the key's blue end");
            assert!(png == figure_png(&again, fig), "{fig} differs between -j 1 and -j 2");
            continue;
        }
        if fig == "5.2" {
            // Four grey surfaces with dark edges: ink in each quarter of the width.
            for k in 0..4 {
                let (x0, x1) = (k * img.width() / 4, (k + 1) * img.width() / 4);
                let ink = img.enumerate_pixels().filter(|(x, _, p)| *x >= x0 && *x < x1 && p.0[0] < 200).count();
                assert!(ink > 1000, "5.2 panel {k}: {ink}");
            }
            assert!(png == figure_png(&again, fig), "{fig} differs between -j 1 and -j 2");
            continue;
        }
        // Every panel (3 in 6.1, 2 in 6.2) shows the red part of its field; the key both ends.
        let panels = if fig == "6.1" { 3 } else { 2 };
        let panel_w = (img.width() - img.width() / 12) / panels;
        for k in 0..panels {
            let (red, _) = red_and_blue(&img, k * panel_w, (k + 1) * panel_w);
            assert!(red > 100, "{fig} panel {k}: red {red}");
        }
        let (_, blue) = red_and_blue(&img, 0, img.width());
        assert!(blue > 50, "{fig}: the key's blue end, {blue}");
        assert!(png == figure_png(&again, fig), "{fig} differs between -j 1 and -j 2");
    }
    assert_eq!(std::fs::read(dir.join("data.csv")).unwrap(), std::fs::read(again.join("data.csv")).unwrap());

    // Print size: experiments/figures.toml draws each at least 1800 pixels wide.
    let text = std::fs::read_to_string(project_root().join("experiments/figures.toml")).unwrap();
    let start = text.find("figure = [").unwrap();
    let end = start + text[start..].find("\n]").unwrap() + 2;
    let head = text.split("\n[[expect]]").next().unwrap().len();
    let print = sb.write(
        "print.toml",
        &format!("{}figure = [\"6.1\", \"6.2\", \"5.2\", \"2.7\"]{}", &text[..start], &text[end..head]),
    );
    let full = common::run_all_expectations_hold(&sb, &print, "print", "2", "figures");
    for fig in FIGURES {
        let img = image::load_from_memory(&figure_png(&full, fig)).unwrap();
        assert!(img.width() >= 1800, "{fig}: {} px wide", img.width());
    }
}

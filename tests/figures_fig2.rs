//! The chapter 2 figures of `experiments/ci/figures.toml` (2.1, 2.4, 2.5, 2.8, 2.9, 2.10, 2.11, 2.13, 2.17, 2.15, 2.14, 2.16), run alone:
//! every image decodes, has its panels and its curves (pixels of the straightest-geodesic crimson
//! and the comparison blue; 2.11 its three stack-height colours and its zoom panel), 2.1 its colour bar, the same bytes on a second run; and every number
//! the figures draw equals its independent reference, recomputed here (cone angles, √2, sin(3π/8),
//! the enclosed curvature π/2) rather than read from the `reference` column.

use std::collections::BTreeMap;
use std::f64::consts::{FRAC_PI_2, PI, SQRT_2, TAU};
use std::path::{Path, PathBuf};

mod common;
use common::{polycmc, OutputText, Sandbox};

const FIGURES: [&str; 12] = ["2.1", "2.4", "2.5", "2.8", "2.9", "2.10", "2.11", "2.13", "2.17", "2.15", "2.14", "2.16"];

/// Runs the CI figure file restricted to the chapter 2 figures (their expectations are checked by
/// `polycmc check` on the whole file; here the numbers are asserted directly).
fn run(out: &Path) -> PathBuf {
    let file = common::project_root().join("experiments/ci/figures.toml");
    let sweep = format!("sweep.figure=[{}]", FIGURES.map(|f| format!("\"{f}\"")).join(","));
    let args =
        ["run", file.to_str().unwrap(), "--set", &sweep, "--set", "expect=[]", "--out", out.to_str().unwrap(), "-q"];
    let r = polycmc(&args);
    assert!(r.status.success(), "{}", r.stderr_text());
    out.join("ci_figures")
}

/// (figure, quantity) → (value, error) from data.csv.
fn data(dir: &Path) -> BTreeMap<(String, String), Vec<(f64, f64)>> {
    let csv = std::fs::read_to_string(dir.join("data.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let at = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (f, q, v, e) = (at("figure"), at("quantity"), at("value"), at("error"));
    let mut out: BTreeMap<(String, String), Vec<(f64, f64)>> = BTreeMap::new();
    for l in lines {
        let r: Vec<&str> = l.split(',').collect();
        out.entry((r[f].to_string(), r[q].to_string()))
            .or_default()
            .push((r[v].parse().unwrap(), r[e].parse().unwrap()));
    }
    out
}

/// Pixels within 40 (per channel) of an RGB colour.
fn count(img: &image::RgbaImage, rgb: [f32; 3]) -> usize {
    let c = rgb.map(|x| (x * 255.0).round() as i32);
    img.pixels().filter(|p| (0..3).all(|k| (p.0[k] as i32 - c[k]).abs() <= 40)).count()
}

/// Pixels whose colour scaled to max channel 1 is within 0.1 of `rgb` scaled likewise (a shaded
/// version of the colour; near-black pixels excluded).
fn count_hue(img: &image::RgbaImage, rgb: [f32; 3]) -> usize {
    let m = rgb.iter().fold(0.0f32, |a, &b| a.max(b));
    let c = rgb.map(|x| x / m);
    img.pixels()
        .filter(|p| {
            let q = [p.0[0], p.0[1], p.0[2]].map(f32::from);
            let mq = q.iter().fold(0.0f32, |a, &b| a.max(b));
            mq > 60.0 && (0..3).all(|k| (q[k] / mq - c[k]).abs() <= 0.1)
        })
        .count()
}

/// Whether the image has a colour bar (120 px wide at the right): viridis' dark purple end.
fn has_colour_bar(img: &image::RgbaImage) -> bool {
    let w = img.width();
    let strip = (w - 128..w).flat_map(|x| (0..img.height()).map(move |y| (x, y)));
    let dark = strip.filter(|&(x, y)| {
        let p = img.get_pixel(x, y).0;
        p[0] < 90 && p[1] < 30 && p[2] > 60
    });
    dark.count() > 20
}

#[test]
fn chapter_2_figures_show_their_data() {
    let sb = Sandbox::new("figures-fig2");
    let (a, b) = (run(&sb.path("a")), run(&sb.path("b")));
    for (k, fig) in FIGURES.iter().enumerate() {
        let rel = format!("{k:03}-figure={fig}/fig-{fig}.png");
        let bytes = std::fs::read(a.join(&rel)).unwrap();
        assert_eq!(bytes, std::fs::read(b.join(&rel)).unwrap(), "fig {fig}: same bytes on a second run");
        let img = image::load_from_memory(&bytes).unwrap().to_rgba8();
        // Two 160-pixel panels side by side (2.9 as well), each cropped to its object (the
        // torus of 2.10 seen from the side is less than 160 pixels high), plus the colour bar for 2.1.
        assert!(img.width() >= 2 * 140 && img.height() >= 140, "fig {fig}: {}×{}", img.width(), img.height());
        if *fig == "2.11" {
            // Third panel: the zoom with the triangles outlined (near-black) and the texel grid.
            assert!(img.width() >= 3 * 160, "fig 2.11 has its zoom panel: {}", img.width());
            // (the panel without its caption line)
            let zoom = image::imageops::crop_imm(&img, 2 * img.width() / 3, 0, img.width() / 3, img.height() - 24);
            let outline = count(&zoom.to_image(), [0.1, 0.1, 0.12]);
            assert!(outline > 1000, "fig 2.11: the zoom's triangle outlines ({outline} pixels)");
        }
        if *fig == "2.11" || *fig == "2.13" {
            // Stack heights 1, 2, 3 in the categorical colours, compared by hue (Lambert shading
            // scales a face's colour).
            let layers = [[0.35, 0.60, 0.85], [0.95, 0.65, 0.20], [0.85, 0.25, 0.25]].map(|c| count_hue(&img, c));
            assert!(layers.iter().all(|&n| n > 40), "fig {fig}: layer pixels {layers:?}");
        } else if *fig == "2.14" {
            // Left the fronts (blue source sheet, crimson corner sheets); right the stack heights
            // 1, 2, 3 in viridis at 1/3, 2/3, 1 of the colour bar's range 0 … 3 (hues, left of the
            // 128-pixel bar), and the bar itself.
            let (crimson, blue) = (count(&img, [0.8, 0.1, 0.2]), count(&img, [0.1, 0.3, 0.85]));
            assert!(crimson > 40 && blue > 40, "fig 2.14: front pixels crimson {crimson}, blue {blue}");
            let panels = image::imageops::crop_imm(&img, 0, 0, img.width() - 128, img.height()).to_image();
            let layers = [[0.2227, 0.3364, 0.5453], [0.1303, 0.5977, 0.5400], [0.993, 0.906, 0.144]]
                .map(|c| count_hue(&panels, c));
            assert!(layers.iter().all(|&n| n > 40), "fig 2.14: height pixels {layers:?}");
            assert!(has_colour_bar(&img), "fig 2.14 has its colour bar");
        } else if *fig == "2.16" {
            // Fronts and the stack's squares in blue and crimson, the black texel marker.
            let (crimson, blue) = (count(&img, [0.8, 0.1, 0.2]), count(&img, [0.1, 0.3, 0.85]));
            assert!(crimson > 200 && blue > 200, "fig 2.16: crimson {crimson}, blue {blue}");
            assert!(count(&img, [0.0, 0.0, 0.0]) > 10, "fig 2.16: the marked texel");
        } else {
            let (crimson, blue) = (count(&img, [0.8, 0.1, 0.2]), count(&img, [0.1, 0.3, 0.85]));
            assert!(crimson > 40 && blue > 40, "fig {fig}: curve pixels crimson {crimson}, blue {blue}");
        }
        if *fig == "2.1" {
            assert!(has_colour_bar(&img), "fig 2.1 has its colour bar");
        }
    }
    let d = data(&a);
    let value = |f: &str, q: &str| -> Vec<f64> {
        d.get(&(f.to_string(), q.to_string())).unwrap_or_else(|| panic!("{f} {q}")).iter().map(|r| r.0).collect()
    };
    let near = |f: &str, q: &str, want: &[f64], tol: f64| {
        let got = value(f, q);
        assert_eq!(got.len(), want.len(), "{f} {q}");
        for (g, w) in got.iter().zip(want) {
            assert!((g - w).abs() <= tol, "{f} {q}: {g} vs {w} (tol {tol})");
        }
    };
    // Rounding-level identities: sums of at most a few hundred f64 operations, ~1e-15 each.
    let exact = 1e-12;
    near("2.1", "dijkstra_minus_grid_metric", &[0.0], exact);
    near("2.1", "dijkstra_over_euclid_max", &[SQRT_2], exact);
    near("2.1", "dijkstra_over_euclid_min", &[1.0], exact);
    near("2.1", "geodesic_radius_error", &[0.0], exact);
    // 96-gon inscribed in the circle of radius 0.9 (grid 2 × 2: half side 1).
    near("2.1", "geodesic_circle_perimeter", &[2.0 * 96.0 * 0.9 * (PI / 96.0).sin()], exact);
    near("2.4", "vertex_angle", &[3.0 * FRAC_PI_2, 5.0 * FRAC_PI_2], exact);
    near("2.4", "left_minus_right_angle", &[0.0, 0.0], exact);
    near("2.5", "shortest_left_miss", &[0.0], exact);
    near("2.5", "shortest_right_miss", &[0.0], exact);
    near("2.5", "shortest_left_vertices_passed", &[0.0], 0.0);
    near("2.5", "shortest_right_vertices_passed", &[0.0], 0.0);
    near("2.5", "shortest_over_straightest", &[(3.0 * PI / 8.0).sin()], exact);
    near("2.5", "family_smallest_curve_angle", &[PI], exact);
    near("2.8", "vector_rotation_around_delta", &[FRAC_PI_2], exact);
    near("2.8", "holonomy_defect", &[TAU - FRAC_PI_2], exact);
    near("2.9", "drawn_segment_end_miss", &[0.0], exact);
    // Orders: Euler 1 (observed 0.98), RK4 4 before the polyhedral error floor (observed 4.3).
    near("2.9", "euler_order", &[1.0], 0.05);
    near("2.9", "rk4_order", &[4.0], 0.5);
    // Torus R = 3, r = 1, 24 tube segments: the halves of the polygonal meridian, 24 sin(π/24),
    // meet at the bottom point (hit distance 0.1, step 0.05: 0.03; measured 3.5e-4); the hit
    // point within 1 − cos 0.1 = 0.005 of z = −1 (0.01), y = 0 by mirror symmetry.
    near("2.10", "first_self_hit_time", &[24.0 * (PI / 24.0).sin()], 0.03);
    near("2.10", "first_self_hit_z", &[-1.0], 0.01);
    near("2.10", "first_self_hit_y", &[0.0], 1e-9);
    // The smooth torus R = 3, r = 1 from its top point, integrated independently (RK4 of the
    // geodesic and Jacobi equations, 4000 initial angles, step 0.002): the first conjugate point
    // at t ∈ (7.0, 7.25), near the bottom circle, and at t = 8 four cusps, two on each side of
    // y = 0, at mean |φ| = 2.097 and mean z = −0.975.
    near("2.10", "tails", &[2.0], 0.0);
    near("2.10", "tail_azimuth", &[2.097], 0.05);
    near("2.10", "tail_z", &[-0.975], 0.05);
    near("2.10", "fold_onset", &[7.12], 0.4);
    near("2.11", "branch_events", &[4.0], 0.0);
    near("2.11", "first_branch_time", &[SQRT_2], 1e-9);
    // π(T − √2)², T = 2.8: texels of 0.05 on the region boundaries, 6 % (measured 0.6 %).
    let sector = PI * (2.8 - SQRT_2).powi(2);
    near("2.11", "three_sheet_area", &[sector], 0.06 * sector);
    // The zoom window: 2 × 2 grid squares (of 0.25) on the 3 faces at the corner, 2 triangles
    // each; its texels against the area 0.75/δ² = 300 up to the lattice error of every triangle's
    // own texel grid, many centres exactly on edges (5 %, measured 12); the charts are isometric.
    near("2.11", "zoom_triangles", &[24.0], 0.0);
    near("2.11", "zoom_texels", &[0.75 / (0.05f64 * 0.05)], 15.0);
    near("2.11", "zoom_texels_outside_lattice_bounds", &[0.0], 0.0);
    near("2.11", "zoom_texel_edge_error", &[0.0], exact);
    // One corner's wedge, (π/4)(T − √2)²: 6 % as for 2.11 (measured 1.4 %).
    near("2.13", "corner_branch_time", &[SQRT_2], 1e-9);
    near("2.13", "corner_curvature", &[FRAC_PI_2], 1e-12);
    near("2.13", "corner_three_sheet_area", &[sector / 4.0], 0.06 * sector / 4.0);
    // Fig. 2.17: front lengths against the flat circle 2πt up to the chord error (s/t)²/24 of
    // chords ≤ s = 0.04 (pretzel t = 0.45: 9.3e-4, measured 2.8e-4; torus t = 0.25: 1.7e-3,
    // measured 1.05e-3 — the source on the top circle is flat to rounding); Gauss–Bonnet 2πχ.
    near("2.17", "pretzel_front_length_t0.45", &[TAU * 0.45], 1e-3);
    near("2.17", "torus_front_length_t0.25", &[TAU * 0.25], 2e-3);
    near("2.17", "pretzel_total_curvature", &[-2.0 * TAU], 1e-11);
    near("2.17", "torus_total_curvature", &[0.0], 1e-11);
    near("2.17", "torus_first_self_hit_time", &[24.0 * (PI / 24.0).sin()], 0.03);
    // Fig. 2.15 on the flat grid: straight geodesics (Lemma 37.1), exact to rounding.
    near("2.15", "particle_radius_error", &[0.0], exact);
    near("2.15", "direction_radial_error", &[0.0], exact);
    // Fig. 2.14 on the cube of edge 2 (T = 2.8, texel δ = 0.05): front particles at their
    // unfolded distances (rounding); heights 1 off the wedges and 2 + 1 = 3 behind a corner of
    // cone angle 3π/2; the exact height at every texel off the region borders; the source's
    // sheets cover πT² up to the texels cut by the last front, π(√2Tδ + δ²/2).
    near("2.14", "source_front_distance_error", &[0.0], exact);
    near("2.14", "corner_front_distance_error", &[0.0], exact);
    near("2.14", "stack_height_off_shadow", &[1.0], 0.0);
    near("2.14", "stack_height_behind_corner", &[3.0], 0.0);
    near("2.14", "height_mismatches", &[0.0], 0.0);
    near("2.14", "three_sheet_fraction_of_sector", &[1.0], 0.03);
    let (t, delta) = (2.8f64, 0.05f64);
    near("2.14", "source_sheet_area", &[PI * t * t], PI * (SQRT_2 * t * delta + delta * delta / 2.0));
    assert_eq!(value("2.14", "heights_identity").len(), 1);
    assert!(d[&("2.14".to_string(), "heights_identity".to_string())][0].1 == 0.0, "Σ heights identity");
    // Fig. 2.16: the stack of the texel behind the corner holds the three layers; each mean t̄
    // within δ/√2 of the exact distance at the texel centre (hits lie in the texel, distances are
    // 1-Lipschitz), each mean ᾱ within asin(δ/(√2 d)) of the direction to the centre's image at
    // distance d (d = 1.81 and 2.14 from the source, 0.75 from the corner).
    near("2.16", "front_distance_error", &[0.0], exact);
    near("2.16", "stack_entries", &[3.0], 0.0);
    let half_diagonal = delta / SQRT_2;
    for q in ["t_direct", "t_around", "t_corner"] {
        let e = d[&("2.16".to_string(), q.to_string())][0].1;
        assert!(e <= half_diagonal, "2.16 {q}: |t̄ − d| = {e} > δ/√2");
    }
    let e = d[&("2.16".to_string(), "alpha_around_minus_direct".to_string())][0].1;
    assert!(e <= (half_diagonal / 1.8).asin() + (half_diagonal / 2.13).asin(), "2.16 Δα error {e}");
    let e = d[&("2.16".to_string(), "alpha_corner_from_back".to_string())][0].1;
    assert!(e <= (half_diagonal / 0.74).asin(), "2.16 corner α error {e}");
    let t = value("2.16", "t_direct")[0];
    assert!(t < value("2.16", "t_around")[0] && t < value("2.16", "t_corner")[0], "the direct sheet arrives first");
    let ratio = value("2.9", "rk4_over_euler_error")[0];
    assert!(ratio > 0.0 && ratio < 1.0, "RK4 at 4h beats Euler at h: {ratio}");
    // Euler's final distance from the flow line against geodesic Euler on the smooth sphere (the
    // row's reference, sin φ' = sin φ cos(h cos φ)): the level-3 faces lie up to 4e-3 inside
    // the sphere, a fraction of that is allowed (measured 7.5e-5); RK4 ends nearer the line.
    let (euler, e) = d[&("2.9".to_string(), "euler_circle_distance".to_string())][0];
    assert!(e <= 1e-3 && euler > 0.3, "2.9 Euler drift {euler} off the smooth one by {e}");
    let rk = value("2.9", "rk4_circle_distance")[0];
    assert!(rk > 0.0 && rk < euler, "2.9 RK4 ends nearer the flow line: {rk} vs {euler}");
    // Every row's stored error is |value − reference|, all finite.
    assert!(d.values().flatten().all(|(v, e)| v.is_finite() && e.is_finite()));
}

/// Bad chapter 2 parameters are rejected with the parameter's name, before any work (and
/// 2.14/2.16 beyond the range of their exact sheets, T ≤ 2√2, with a typed error of the point).
#[test]
fn chapter_2_parameters_are_validated() {
    let file = common::project_root().join("experiments/ci/figures.toml");
    for (set, fig, name) in [
        ("params.grid=15", "2.1", "grid"),
        ("params.steps=18", "2.1", "steps"),
        ("params.sphere_level=9", "2.1", "sphere_level"),
        ("params.torus_t_max=2.0", "2.1", "torus_t_max"),
        ("params.wave_t_max=3.0", "2.14", "wave_t_max"),
        ("params.wave_t_max=3.0", "2.16", "wave_t_max"),
    ] {
        let sb = Sandbox::new(&format!("figures-fig2-bad-{name}-{fig}"));
        let out = sb.path("out");
        let r = polycmc(&[
            "run",
            file.to_str().unwrap(),
            "--set",
            set,
            "--set",
            &format!("sweep.figure=[\"{fig}\"]"),
            "--set",
            "expect=[]",
            "--out",
            out.to_str().unwrap(),
            "-q",
        ]);
        assert!(!r.status.success(), "{set} must be rejected");
        assert!(r.stderr_text().contains(name), "{set}: {}", r.stderr_text());
    }
}

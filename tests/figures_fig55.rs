//! Figure 5.5 (Lawson's ξ₂,₂ and its CMC conjugate) of `experiments/ci/figures.toml` (the whole file
//! runs, ~2 s: restricting the sweep would leave the other figures' expectations without rows).
//! The data the picture draws is checked against references derived here, independently of the
//! kind: Lawson's count N = 2(m+1)(k+1) quadrilaterals and χ = V − E + F with V = 2(m+1) + 2(k+1),
//! E = 2N (m = k = 2: 18 and −6), the 9 great circles, the flux H → 1 (Lemma 117) at second order;
//! the image decodes, has two panels with the surfaces drawn, and is the same bytes on a second run.

mod common;
use common::{polycmc, OutputText, Sandbox};

type Rows = Vec<common::FigureRow>;

/// Runs the file into `out` and returns the data rows of figure 5.5 and its PNG.
fn run(sb: &Sandbox, out: &str) -> (Rows, Vec<u8>) {
    let (dir, rows) = common::run_ci_figures(sb, out);
    let rows = rows.into_iter().filter(|r| r["figure"] == "5.5").collect();
    (rows, common::figure_png(&dir, "5.5"))
}

fn value(rows: &Rows, quantity: &str) -> f64 {
    let v: Vec<f64> =
        rows.iter().filter(|r| r["quantity"] == quantity).map(|r| r["value"].parse::<f64>().unwrap()).collect();
    assert_eq!(v.len(), 1, "{quantity}: {v:?}");
    v[0]
}

#[test]
fn lawson_surface_and_its_conjugate_draw_their_data() {
    let sb = Sandbox::new("figures-fig55");
    let (rows, png) = run(&sb, "a");
    let (m, k) = (2.0, 2.0);
    let n = 2.0 * (m + 1.0) * (k + 1.0);
    assert_eq!(value(&rows, "fundamental_pieces"), n, "the caption's 18 quadrilaterals");
    assert_eq!(value(&rows, "euler_characteristic"), 2.0 * (m + 1.0) + 2.0 * (k + 1.0) - 2.0 * n + n);
    assert_eq!(value(&rows, "open_edges"), 0.0);
    assert_eq!(value(&rows, "symmetry_arcs"), 2.0 * (k + 1.0) * 2.0 * (m + 1.0));
    assert_eq!(value(&rows, "symmetry_great_circles"), 9.0);
    assert_eq!(value(&rows, "hexagon_tiles"), 24.0);
    // Identities to rounding (bound 1e-12; measured ≤ 8e-15): welding, planarity (Thm 141 (3)),
    // the conjugate's 60° corners (Thm 141 (1)), circles under σ, balancing after reflection
    // (Remark 126; the solver stops at 1e-13 per vertex).
    for q in [
        "weld_gap",
        "closed_balancing_residual",
        "projected_arc_circle_deviation",
        "max_plane_spread",
        "mirror_normal_angle_error",
        "arcs_2_4_coplanar",
        "conjugate_corner_angle_error",
    ] {
        assert!(value(&rows, q).abs() < 1e-12, "{q}: {}", value(&rows, q));
    }
    // The area row is the closed mesh's own sum against 18 × the piece's (rounding of ~9000 terms).
    let area: Vec<(f64, f64)> = rows
        .iter()
        .filter(|r| r["quantity"] == "area")
        .map(|r| (r["value"].parse().unwrap(), r["reference"].parse().unwrap()))
        .collect();
    assert!(area.len() == 1 && (area[0].0 - area[0].1).abs() < 1e-10 * area[0].0, "{area:?}");
    // Discretization errors with their orders (h² for both; measured 4.7e-4 / 2.19 and 2.0e-3 / 2.10).
    let h = value(&rows, "flux_mean_curvature");
    assert!((h - 1.0).abs() < 5e-3, "H = {h}");
    assert!((value(&rows, "flux_mean_curvature_order") - 2.0).abs() < 0.3);
    assert!(value(&rows, "corner_angle_error") < 1e-3);
    assert!((value(&rows, "corner_angle_order") - 2.0).abs() < 0.5);
    assert!(value(&rows, "arc_length_error") < 1e-3);

    // Image: a PNG of two 160-pixel panels, both surfaces drawn (ink in each half), the red
    // symmetry circles visible, deterministic.
    assert_eq!(&png[1..4], b"PNG");
    let img = image::load_from_memory(&png).unwrap().to_rgba8();
    assert!(img.width() > 2 * 160 && img.height() > 160, "{}×{}", img.width(), img.height());
    let (w, hgt) = (img.width(), img.height());
    let ink = |x0: u32, x1: u32| {
        let mut c = 0usize;
        for y in 0..hgt {
            for x in x0..x1 {
                if img.get_pixel(x, y).0 != [255, 255, 255, 255] {
                    c += 1;
                }
            }
        }
        c as f64 / ((x1 - x0) * hgt) as f64
    };
    let (left, right) = (ink(0, w / 2), ink(w / 2, w));
    assert!(left > 0.1 && left < 0.9 && right > 0.1 && right < 0.9, "ink {left} {right}");
    let red = img.pixels().filter(|p| p.0[0] > 150 && p.0[1] < 80 && p.0[2] < 80).count();
    assert!(red > 50, "symmetry circles drawn in red: {red} pixels");
    let (_, again) = run(&sb, "b");
    assert!(png == again, "same bytes on a second run");
}

/// Bad parameters of 5.5 are typed rejections naming the key, not panics.
#[test]
fn bad_lawson_parameters_are_rejected() {
    let sb = Sandbox::new("figures-fig55-bad");
    for (key, value, says) in [
        ("lawson_grid", "5", "must be even"),
        ("lawson_grid", "2", "lawson_grid"),
        ("lawson_steps", "0", "lawson_steps"),
    ] {
        let file = sb.path(&format!("{key}-{value}.toml"));
        let text = format!(
            "name = \"bad55\"\nkind = \"figure\"\ndescription = \"bad\"\n[params]\nfigure = \"5.5\"\n{key} = {value}\n"
        );
        std::fs::write(&file, text).unwrap();
        let out = sb.path("out");
        let r = polycmc(&["run", file.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"]);
        assert!(!r.status.success(), "{key} = {value} accepted");
        let err = r.stderr_text();
        assert!(err.contains(key) && err.contains(says) && !err.contains("panicked"), "{err}");
    }
}

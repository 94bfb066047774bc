//! Figures 7.1–7.6 and 8.2–8.5 (`experiments/ci/figures.toml` restricted to them): the images
//! decode, have drawn content, are byte-identical on a second run, and the `data` table holds
//! each figure to its independent reference (module docs of runner/kinds/src/figure/hodge.rs, rivara.rs and view_dependent.rs):
//! orthogonality of the Hodge parts to 1e-10 (sparse LU rounding ~1e-13 on O(10³) unknowns),
//! the exact zero-boundary decomposition of ∇f_h + J∇g_h to 1e-10, the smooth z³ decomposition
//! at O(h²), Poincaré–Hopf exactly, and the Rivara identities exactly.

mod common;
use common::{polycmc, OutputText, Sandbox};

const FIGURES: [&str; 11] = ["7.1", "7.2", "7.3", "7.6", "8.2", "8.3", "8.4", "8.5", "8.9", "8.10", "8.12"];

/// experiments/ci/figures.toml with the sweep and the `[[expect]]` blocks of these figures only.
fn restricted_file(sb: &Sandbox) -> std::path::PathBuf {
    common::restricted_ci_figures(sb, &FIGURES, 63, "figures78.toml")
}

/// Runs the restricted file: every expectation of these figures holds (exit status 0).
fn run(sb: &Sandbox, out: &str) -> std::path::PathBuf {
    let file = restricted_file(sb);
    let out = sb.path(out);
    let r = polycmc(&["run", file.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q", "-j", "1"]);
    assert!(r.status.success(), "{}\n{}", r.stdout_text(), r.stderr_text());
    out.join("ci_figures")
}

/// (figure, quantity) → (value, reference) from data.csv.
fn data(dir: &std::path::Path) -> Vec<(String, String, f64, f64)> {
    let csv = std::fs::read_to_string(dir.join("data.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let at = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (f, q, v, r) = (at("figure"), at("quantity"), at("value"), at("reference"));
    lines
        .map(|l| {
            let c: Vec<&str> = l.split(',').collect();
            (c[f].to_string(), c[q].to_string(), c[v].parse().unwrap(), c[r].parse().unwrap())
        })
        .collect()
}

#[test]
fn chapter_7_8_figures_show_their_data() {
    let sb = Sandbox::new("figures-fig78");
    let dir = run(&sb, "a");
    let rows = data(&dir);
    let get = |fig: &str, q: &str| {
        let r = rows.iter().find(|r| r.0 == fig && r.1 == q).unwrap_or_else(|| panic!("{fig} {q} missing"));
        (r.2, r.3)
    };
    for fig in ["7.1", "7.2", "7.3", "7.6"] {
        for q in ["orthogonality_exact_coexact", "orthogonality_exact_harmonic", "orthogonality_coexact_harmonic"] {
            assert!(get(fig, q).0 < 1e-10, "{fig} {q} = {}", get(fig, q).0);
        }
        assert!((get(fig, "pythagoras").0 - 1.0).abs() < 1e-10, "{fig}");
        assert!(get(fig, "max_div_harmonic").0 < 1e-10 && get(fig, "max_rot_harmonic").0 < 1e-10, "{fig}");
        assert!(get(fig, "arrows_normal_fraction_field").0 < 1e-12, "{fig}: the arrows are tangent");
    }
    assert_eq!(get("7.1", "index_sum_u"), (-2.0, -2.0));
    assert_eq!(get("7.1", "index_sum_w"), (-2.0, -2.0));
    for fig in ["7.2", "7.3"] {
        for q in ["u_defect", "w_defect", "harmonic_defect"] {
            assert!(get(fig, q).0 < 1e-10, "{fig} {q} = {}", get(fig, q).0);
        }
    }
    let h72 = get("7.2", "mesh_size").0;
    for q in ["source_error", "vortex_ccw_error", "vortex_cw_error"] {
        assert!(get("7.2", q).0 <= h72, "7.2 {q} = {} > {h72}", get("7.2", q).0);
    }
    assert!(get("7.3", "rotation_free_fraction").0 < 1e-10);
    let h73 = get("7.3", "mesh_size").0;
    assert!(get("7.3", "vortex_top_error").0 <= h73 && get("7.3", "vortex_bottom_error").0 <= h73);
    assert!((get("7.6", "field_index").0 - 3.0).abs() < 1e-9, "winding number of z³");
    assert_eq!(get("8.2", "children_inherit_edges").0, 1.0);
    assert_eq!(get("8.2", "new_vertex_offset").0, 0.0);
    assert!((get("8.2", "child0_area_ratio").0 - 0.5).abs() < 1e-15, "bisection halves the area");
    assert_eq!(get("8.3", "vertices_after_two_steps"), (6.0, 6.0));
    assert_eq!(get("8.3", "vertex_set_offset").0, 0.0);
    assert_eq!(get("8.4", "conforming").0, 1.0);
    assert_eq!(get("8.4", "angle_bound_margin").0, 0.0);
    assert_eq!(get("8.5", "level_map_offset").0, 0.0);
    let (leaves, union) = get("8.9", "union_leaves");
    assert!(leaves == union && leaves > 500.0, "8.9: {leaves} leaves, union {union}");
    assert_eq!(get("8.10", "front_deviation_margin").0, 0.0);
    assert_eq!(get("8.12", "union_leaves_defect").0, 0.0);
    assert!(get("8.12", "key_area_defect").0 < 1e-12 && get("8.12", "edge_area_jump").0 < 1e-12);
    // Images: decode, size, drawn content (non-background pixels), colour bar on the ch. 7 ones.
    let again = run(&sb, "b");
    for (k, fig) in FIGURES.iter().enumerate() {
        let folder = format!("{k:03}-figure={fig}");
        let name = format!("fig-{fig}.png");
        let bytes = std::fs::read(dir.join(&folder).join(&name)).unwrap_or_else(|e| panic!("{folder}/{name}: {e}"));
        assert_eq!(bytes, std::fs::read(again.join(&folder).join(&name)).unwrap(), "{fig}: same bytes twice");
        let img = image::load_from_memory(&bytes).unwrap().to_rgba8();
        // Panels of 160 pixels cropped to their objects (8.10's strip of a hierarchy is wide and low).
        assert!(img.width() >= 2 * 140 && img.height() >= 120, "{fig}: {}×{}", img.width(), img.height());
        let ink = img.pixels().filter(|p| p.0 != [255, 255, 255, 255]).count();
        assert!(ink > img.width() as usize * img.height() as usize / 20, "{fig}: only {ink} drawn pixels");
        if fig.starts_with('7') {
            // The colour bar's strip: the diverging map's deep blue and red ends both appear.
            let has = |f: &dyn Fn(&image::Rgba<u8>) -> bool| img.pixels().any(f);
            assert!(
                has(&|p| p.0[2] > 150 && p.0[0] < 90) && has(&|p| p.0[0] > 150 && p.0[2] < 90),
                "{fig}: colour bar"
            );
        }
    }
    // The refinement edges are drawn in red on the Rivara diagrams.
    let img = image::open(dir.join("004-figure=8.2/fig-8.2.png")).unwrap().to_rgba8();
    assert!(img.pixels().filter(|p| p.0[0] > 180 && p.0[1] < 60 && p.0[2] < 60).count() > 50);
}

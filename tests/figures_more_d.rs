//! Figures 3.4, 5.6, 5.7, 7.4 and 7.5 (`experiments/ci/figures.toml` restricted to them): the
//! cotangent weight of a pair of triangles, the mid-perpendiculars carrying *dF and the dual map F*
//! of a discrete harmonic map (module doc of runner/kinds/src/figure/dual_paths.rs), and the Hodge
//! decomposition of a substitute coastal flow (bay_flow.rs): orthogonal parts summing to the flow,
//! the vortices put in found beyond the clip plane of w. The `data` table
//! holds each figure to an exact reference — ½(cot α + cot β) against the circumcentres' distance,
//! eq. 3.16's two forms, Lemma 136's mid-perpendiculars, Thm 137's closedness, the dual edges'
//! cotangent formula and the rotated identity — to machine precision; the decoded images show
//! every colour their keys name (flat fills) and are byte-identical on a second run with another
//! thread count.

mod common;
use common::{figure_png, Sandbox};

const FIGURES: [&str; 5] = ["3.4", "5.6", "5.7", "7.4", "7.5"];

fn run(sb: &Sandbox, out: &str, threads: &str) -> std::path::PathBuf {
    let file = common::restricted_ci_figures(sb, &FIGURES, 16, "figures_more_d.toml");
    common::run_all_expectations_hold(sb, &file, out, threads, "ci_figures")
}

#[test]
fn cotangent_and_dual_map_figures_show_their_data() {
    let sb = Sandbox::new("figures-more-d");
    let dir = run(&sb, "a", "1");
    let rows = common::csv_records(&dir.join("data.csv"));
    let get = |fig: &str, q: &str| {
        let r = rows.iter().find(|r| r["figure"] == fig && r["quantity"] == q);
        let r = r.unwrap_or_else(|| panic!("{fig} {q} missing"));
        (r["value"].parse::<f64>().unwrap(), r["reference"].parse::<f64>().unwrap())
    };
    // 3.4: the weight from the angles is the circumcentres' signed distance over |c_i|.
    let (w, dual) = get("3.4", "cot_weight");
    assert!((w - dual).abs() < 1e-13 && w > 0.1, "{w} {dual}");
    let (mid, vert) = get("3.4", "gradient_identity");
    assert!((mid - vert).abs() < 1e-13 && vert.abs() > 0.1, "{mid} {vert}");
    // 5.6, 5.7: identities to rounding (reference 0).
    for (fig, q, tol) in [
        ("5.6", "mid_perpendicular", 1e-12),
        ("5.6", "dual_halves_parallel", 1e-11),
        ("5.7", "closedness", 1e-12),
        ("5.7", "geom_closedness", 1e-12),
        ("5.7", "dual_edge_cot_formula", 1e-12),
        ("5.7", "rotated_identity", 1e-12),
        ("7.5", "sum_defect", 1e-12),
        ("7.5", "orthogonality_exact_coexact", 1e-12),
        ("7.5", "orthogonality_exact_harmonic", 1e-12),
        ("7.5", "orthogonality_coexact_harmonic", 1e-12),
        ("7.5", "u_defect", 1e-12),
        ("7.5", "w_defect", 1e-12),
    ] {
        let (v, r) = get(fig, q);
        assert!(r == 0.0 && v.abs() < tol, "{fig} {q}: {v}");
    }
    // What the keys name is visible.
    let png = figure_png(&dir, "3.4");
    for c in [[0.95, 0.8, 0.55], [0.7, 0.82, 0.95], [0.1, 0.45, 0.2]] {
        assert!(common::pixels_of(&png, c) > 30, "3.4: {c:?}");
    }
    let png = figure_png(&dir, "5.6");
    for c in [[0.88, 0.9, 0.8], [0.15, 0.35, 0.85], [0.1, 0.45, 0.2], [0.8, 0.1, 0.2]] {
        assert!(common::pixels_of(&png, c) > 30, "5.6: {c:?}");
    }
    let png = figure_png(&dir, "5.7");
    for c in [[0.88, 0.9, 0.8], [0.98, 0.78, 0.78], [0.15, 0.35, 0.85], [0.8, 0.1, 0.2], [0.1, 0.45, 0.2]] {
        assert!(common::pixels_of(&png, c) > 30, "5.7: {c:?}");
    }
    // 7.4: the vortices put in (two clockwise, one counter-clockwise), each within the mesh size.
    assert_eq!(get("7.4", "cw_vortices"), (2.0, 2.0));
    assert_eq!(get("7.4", "ccw_vortices"), (1.0, 1.0));
    let h = get("7.4", "mesh_size").0;
    for k in 0..3 {
        assert!(get("7.4", &format!("vortex_{k}_error")).0 < h, "7.4 vortex {k}");
    }
    let (pyth, one) = get("7.5", "pythagoras");
    assert!((pyth - one).abs() < 1e-12, "{pyth}");
    let png = figure_png(&dir, "7.4");
    for c in [[0.85, 0.25, 0.2], [0.3, 0.65, 0.35], [0.85, 0.87, 0.9]] {
        assert!(common::pixels_of(&png, c) > 30, "7.4: {c:?}");
    }
    let img = image::load_from_memory(&figure_png(&dir, "7.5")).unwrap();
    assert!(img.width() >= 2 * 160 && img.height() >= 160, "7.5: {}×{}", img.width(), img.height());
    let again = run(&sb, "b", "2");
    for fig in FIGURES {
        assert!(figure_png(&dir, fig) == figure_png(&again, fig), "{fig} differs between -j 1 and -j 2");
    }
    assert_eq!(std::fs::read(dir.join("data.csv")).unwrap(), std::fs::read(again.join("data.csv")).unwrap());
}

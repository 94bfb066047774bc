//! Figures 8.1 and 8.11 (`experiments/ci/figures.toml` restricted to them). 8.1: a
//! parameter-dependent boundary value problem whose members are refined adaptively over one marked root triangulation (module
//! doc of runner/kinds/src/figure/adaptive_family.rs). Its `data` rows hold each member to the
//! exact harmonic solution and to Euler's face count of a disk, and the interpolation property
//! (members inside their union, the union at a member's weight on its graph) to exact counts and
//! rounding; the family is mirror-symmetric (x → 2 − x sends the pole p(t) to p(1 − t) and the
//! marked roots to themselves), so members t and 1 − t must agree; the decoded image shows the
//! five surfaces. 8.11: view-dependent keys of a star for a moving camera (keyframes.rs), the
//! interpolated frame on the union of their trees (at least as many leaves as either key, as a
//! union of binary trees must have) and a reference refined for the frame's camera directly,
//! within the 2-pixel screen-space tolerance; every hierarchy a conforming sphere (Euler); the
//! camera's key colour visible. Both images are byte-identical on a second run with another
//! thread count.

mod common;
use common::{figure_png, figure_row, Sandbox};

const FIGURES: [&str; 2] = ["8.1", "8.11"];

fn run(sb: &Sandbox, out: &str, threads: &str) -> std::path::PathBuf {
    let file = common::restricted_ci_figures(sb, &FIGURES, 13, "figures_more_f.toml");
    common::run_all_expectations_hold(sb, &file, out, threads, "ci_figures")
}

/// Columns of `png` (split into `n` equal strips) holding non-white pixels, per strip.
fn inked_columns(png: &[u8], n: u32) -> Vec<u32> {
    let img = image::load_from_memory(png).unwrap().to_rgba8();
    let strip = img.width() / n;
    (0..n)
        .map(|k| {
            let inked = |x: u32| (0..img.height()).any(|y| img.get_pixel(x, y).0[..3].iter().any(|&c| c < 200));
            (k * strip..(k + 1) * strip).filter(|&x| inked(x)).count() as u32
        })
        .collect()
}

#[test]
fn adaptive_family_and_keyframes_keep_the_interpolation_property() {
    let sb = Sandbox::new("figures-more-f");
    let dir = run(&sb, "a", "1");
    let rows = common::figure_data(&dir);
    let tolerance = 0.002;
    for member in 0..4 {
        let get = |q: &str| figure_row(&rows, "8.1", member, q);
        // The exact solution at the vertices: of the order of the refinement tolerance, not 0.
        let (nodal, _) = get("nodal_error");
        assert!(nodal > 1e-5 && nodal < 2.0 * tolerance, "member {member}: nodal error {nodal}");
        let (leaves, disk) = get("leaves");
        assert!(leaves == disk && leaves > 100.0, "member {member}: {leaves} leaves, Euler {disk}");
        for q in ["deviation_margin", "hanging_vertices", "nodes_outside_union", "key_graph_offset"] {
            assert_eq!(get(q), (0.0, 0.0), "member {member}: {q}");
        }
    }
    // Mirror symmetry: t and 1 − t have the same combinatorics and errors.
    for (a, b) in [(0, 3), (1, 2)] {
        let (la, _) = figure_row(&rows, "8.1", a, "leaves");
        let (lb, _) = figure_row(&rows, "8.1", b, "leaves");
        assert_eq!(la, lb, "members {a}, {b}");
        let (ea, _) = figure_row(&rows, "8.1", a, "nodal_error");
        let (eb, _) = figure_row(&rows, "8.1", b, "nodal_error");
        assert!((ea - eb).abs() < 1e-12, "members {a}, {b}: {ea} {eb}");
    }
    // The interpolation of members 1 and 2 is finer than either and no finer than both together.
    let (union, expected) = figure_row(&rows, "8.1", 4, "union_leaves");
    let (l1, _) = figure_row(&rows, "8.1", 1, "leaves");
    assert!(union == expected && union > l1 && union < 2.0 * l1, "{union} {expected} {l1}");
    assert_eq!(figure_row(&rows, "8.1", 4, "hanging_vertices"), (0.0, 0.0));
    // Five surfaces side by side, each filling a good part of its fifth of the image.
    let png = figure_png(&dir, "8.1");
    let img = image::load_from_memory(&png).unwrap();
    assert!(img.width() >= 5 * 100 && img.height() >= 100, "{}×{}", img.width(), img.height());
    for (k, n) in inked_columns(&png, 5).into_iter().enumerate() {
        assert!(n > img.width() / 5 / 2, "panel {k}: {n} inked columns");
    }
    // 8.11: every hierarchy a closed conforming triangulation; the frame on the union of the keys.
    for panel in 0..4 {
        let (leaves, sphere) = figure_row(&rows, "8.11", panel, "leaves");
        assert!(leaves == sphere && leaves > 200.0, "8.11 panel {panel}: {leaves} leaves, Euler {sphere}");
        assert_eq!(figure_row(&rows, "8.11", panel, "hanging_vertices"), (0.0, 0.0), "8.11 panel {panel}");
    }
    let (frame, union) = figure_row(&rows, "8.11", 1, "union_leaves");
    let keys = [0, 2].map(|k| figure_row(&rows, "8.11", k, "leaves").0);
    assert!(frame == union && frame >= keys[0].max(keys[1]), "8.11: frame {frame}, union {union}, keys {keys:?}");
    // The reference meets the 2-pixel tolerance (and needed it: its worst leaf is close to it);
    // the interpolated frame errs by a few pixels on a few leaves.
    let (interpolated, direct) = figure_row(&rows, "8.11", 1, "screen_error");
    assert!(direct <= 2.0 && direct > 1.0, "8.11: reference screen error {direct}");
    assert!(interpolated < 8.0, "8.11: frame screen error {interpolated}");
    let (share, none) = figure_row(&rows, "8.11", 1, "share_over_tolerance");
    assert!(none == 0.0 && share < 0.05, "8.11: share over tolerance {share}");
    let png = figure_png(&dir, "8.11");
    assert!(common::pixels_of(&png, [0.1, 0.45, 0.85]) > 30, "8.11: the camera's colour");
    let again = run(&sb, "b", "2");
    for fig in FIGURES {
        assert!(figure_png(&dir, fig) == figure_png(&again, fig), "{fig} differs between -j 1 and -j 2");
    }
    assert_eq!(std::fs::read(dir.join("data.csv")).unwrap(), std::fs::read(again.join("data.csv")).unwrap());
}

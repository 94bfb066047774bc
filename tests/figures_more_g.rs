//! Figure 3.1 (`experiments/ci/figures.toml` restricted to it): the discrete mean curvature
//! vector H(p) = Δ_h id(p) = ∇_p area at the vertices of an icosphere and an ellipsoid (module
//! doc of runner/kinds/src/figure/basic_notions.rs). Its `data` rows hold the cotangent Laplacian
//! of id to the area gradient and Σ⟨H(p), p⟩ to 2 area (identities, rounding), and H(p)/A_V(p)
//! to the smooth sphere's 2H n with an error that halves with h; the decoded image shows crimson
//! (normal) arrows in both panels.

mod common;
use common::{figure_png, figure_row, Sandbox};

/// The arrows' normal colour (polycmc_render's `NORMAL_COLOUR`).
const CRIMSON: [f32; 3] = [0.85, 0.05, 0.25];

#[test]
fn mean_curvature_vector_is_the_area_gradient_and_converges() {
    let sb = Sandbox::new("figures-more-g");
    let file = common::restricted_ci_figures(&sb, &["3.1"], 4, "figures_more_g.toml");
    let dir = common::run_all_expectations_hold(&sb, &file, "a", "2", "ci_figures");
    let rows = common::figure_data(&dir);
    for panel in 0..2 {
        let (identity, _) = figure_row(&rows, "3.1", panel, "laplace_equals_area_gradient");
        assert!(identity < 1e-13, "panel {panel}: Lemma 81/94 off by {identity}");
        let (scaling, one) = figure_row(&rows, "3.1", panel, "scaling_identity");
        assert!((scaling - one).abs() < 1e-13, "panel {panel}: Σ⟨H, p⟩ / 2 area = {scaling}");
    }
    // Levels 2 … 5: each error half the last (O(h), h halving with every subdivision).
    let errors: Vec<f64> = (12..=15).map(|p| figure_row(&rows, "3.1", p, "smooth_mean_curvature").0).collect();
    for w in errors.windows(2) {
        let ratio = w[0] / w[1];
        assert!((1.9..2.1).contains(&ratio), "errors {errors:?}");
    }
    assert!(errors[3] < 0.003, "level 5 error {}", errors[3]);
    // Crimson (within 2 per channel) in the left (sphere) and right (ellipsoid) half.
    let img = image::load_from_memory(&figure_png(&dir, "3.1")).unwrap().to_rgba8();
    let want = CRIMSON.map(|c| (c * 255.0).round() as i32);
    let crimson = |x0: u32, x1: u32| {
        (x0..x1)
            .flat_map(|x| (0..img.height()).map(move |y| (x, y)))
            .filter(|&(x, y)| (0..3).all(|k| (img.get_pixel(x, y).0[k] as i32 - want[k]).abs() <= 2))
            .count()
    };
    let half = img.width() / 2;
    assert!(crimson(0, half) > 50, "sphere: crimson arrows missing");
    assert!(crimson(half, img.width()) > 50, "ellipsoid: crimson arrows missing");
}

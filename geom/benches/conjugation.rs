//! Benchmarks of the S³ harmonic-map solver, one O,C-TO period evaluation and a full period root
//! solve. Baseline measured in the same run: one evaluation of the Dirichlet gradient (the cost of a
//! Hessian-vector product, which dominates CG) at the same mesh size; ratios are printed against it.
//!
//! `cargo bench -p geom --bench conjugation`

use std::time::{Duration, Instant};

use geom::conjugation::{
    evaluate_octo, quadrilateral_polygon_mesh, solve_octo_root, ContourPatch, OctoFamily, OctoSetup,
};
use geom::harmonic::{domain_weights, euclidean_gradient, harmonic_map_s3, HarmonicOptions, S3Constraint};
use geom::s3::{clifford_quadrilateral, close_octo_contour, Branch};
use glam::DVec4;

fn median_time(repeats: usize, mut f: impl FnMut()) -> Duration {
    let mut times: Vec<Duration> = (0..repeats)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed()
        })
        .collect();
    times.sort();
    times[repeats / 2]
}

/// One harmonic-map solve into S³ on a Clifford rectangle with 2n² triangles, started from the
/// placed mesh with the interior pushed off by a smooth rotation-like bump.
fn harmonic_solve_bench(n: usize) {
    let contour = clifford_quadrilateral(0.6, 0.6).expect("contour");
    let patch = ContourPatch::place(&quadrilateral_polygon_mesh(n).expect("mesh"), &contour).expect("patch");
    let w = domain_weights(&patch.mesh, &patch.positions).expect("weights");
    let start: Vec<DVec4> = patch
        .positions
        .iter()
        .zip(&patch.constraints)
        .map(|(&p, c)| match c {
            S3Constraint::Free => (p + 0.05 * DVec4::new(p.w, -p.z, p.y, -p.x)).normalize(),
            _ => p,
        })
        .collect();
    let grad = median_time(5, || {
        std::hint::black_box(euclidean_gradient(&patch.mesh, &w, &start));
    });
    let t = Instant::now();
    let sol = harmonic_map_s3(&patch.mesh, &w, &patch.constraints, &start, HarmonicOptions::default()).expect("solve");
    let total = t.elapsed().as_secs_f64();
    let g = grad.as_secs_f64();
    println!(
        "harmonic map S³, {:>6} triangles: {:.3} s, {} Newton its ({:.3} s each), {} CG its, final gradient {:.1e}; \
         baseline gradient {:.3} ms: solve = {:.0}× baseline, one CG it = {:.2}× baseline",
        patch.mesh.face_count(),
        total,
        sol.newton_iterations,
        total / sol.newton_iterations.max(1) as f64,
        sol.cg_iterations,
        sol.max_gradient,
        g * 1e3,
        total / g,
        total / sol.cg_iterations.max(1) as f64 / g,
    );
}

fn main() {
    let setup = OctoSetup::new(0.3, Branch::Plus, 291, 10).expect("setup");
    let patch = ContourPatch::place(&setup.mesh, &close_octo_contour(0.3, 0.175, Branch::Plus).expect("contour"))
        .expect("patch");
    let w = domain_weights(&patch.mesh, &patch.positions).expect("weights");
    let grad = median_time(51, || {
        std::hint::black_box(euclidean_gradient(&patch.mesh, &w, &patch.positions));
    });
    let eval = median_time(5, || {
        std::hint::black_box(evaluate_octo(&setup, 0.175).expect("evaluation"));
    });
    println!(
        "O,C-TO period evaluation, 291 triangles, 10 steps: {:.2} ms (baseline gradient {:.2} µs → {:.0}×)",
        eval.as_secs_f64() * 1e3,
        grad.as_secs_f64() * 1e6,
        eval.as_secs_f64() / grad.as_secs_f64()
    );
    let t = Instant::now();
    let root = solve_octo_root(&setup, OctoFamily { t0: 0.05, t1: 0.3 }, 1e-10).expect("root");
    let rt = t.elapsed();
    println!(
        "O,C-TO root solve to 1e-10 in τ: {:.2} ms, {} period evaluations = {:.1} evaluation times, t* = {:.10}",
        rt.as_secs_f64() * 1e3,
        root.evaluations,
        rt.as_secs_f64() / eval.as_secs_f64(),
        root.evaluation.t
    );
    for n in [71, 224] {
        harmonic_solve_bench(n);
    }
}

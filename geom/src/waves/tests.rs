use std::f64::consts::{PI, SQRT_2, TAU};

use glam::DVec3;

use super::texture_atlas::build_wave_texture;
use super::*;
use crate::geodesics::{FaceCharts, SurfacePoint};
use crate::surfaces::{self, DiagonalPattern};

fn params(dt: f64, steps: usize, max_spacing: f64) -> WaveParams {
    WaveParams {
        dt,
        steps,
        initial_particles: 32,
        max_spacing,
        min_spacing: 0.2 * max_spacing,
        min_angle: 1e-9,
        branch_curvature: 0.3,
        max_particles: 200_000,
        hit_distance: 2.0 * dt,
    }
}

fn nearest_vertex(s: &FaceCharts, p: DVec3) -> usize {
    (0..s.mesh.vertex_count())
        .min_by(|&a, &b| s.positions[a].distance(p).total_cmp(&s.positions[b].distance(p)))
        .unwrap()
}

/// Flat patch: every front is the Euclidean circle of radius t (particles at distance t to
/// 1e-12) and its polygon length is 2πt up to the chord defect (spacing ≤ 0.02 at radius ≥ 0.1:
/// relative defect ≤ (0.02/0.1)²/24 < 2e-3).
#[test]
fn flat_fronts_are_euclidean_circles() {
    let sq = surfaces::rectangle_grid(4.0, 4.0, 30, 30, DiagonalPattern::Alternating).unwrap();
    let s = FaceCharts::new(&sq).unwrap();
    let source = SurfacePoint::Face { face: 930, bary: [0.2, 0.3, 0.5] };
    let c = source.ambient(&s);
    let mut w = DistanceCircles::new(&s, source, params(0.05, 30, 0.02)).unwrap();
    let mut worst_radius = 0.0f64;
    let mut worst_length = 0.0f64;
    for _ in 0..30 {
        w.step(&s, |_| {}).unwrap();
        for q in &w.front {
            worst_radius = worst_radius.max((q.x.distance(c) - w.t).abs());
        }
        let st = w.stats.last().unwrap();
        if st.t >= 0.1 {
            worst_length = worst_length.max((st.length / (TAU * st.t) - 1.0).abs());
        }
        assert_eq!(st.broken_links, 0);
    }
    eprintln!("flat: radius error {worst_radius:e}, relative length error {worst_length:e}");
    assert!(worst_radius < 1e-12);
    assert!(worst_length < 2e-3);
    assert!(w.first_self_hit.is_none() && w.first_conjugate.is_none());
}

/// Icosphere of radius R = 1 (level 5): the front length follows 2πR sin(t/R) and the front
/// collapses at t = πR, where the stretch changes sign (the antipode is conjugate to the source).
/// Tolerances: 1.5e-2·2πR in length (polyhedral approximation with edge ≈ 0.03 and chord
/// defect), 0.05 in the conjugate time (one step Δt = 0.05).
#[test]
fn icosphere_fronts_follow_the_spherical_circles() {
    let sph = surfaces::icosphere(1.0, 5).unwrap();
    let s = FaceCharts::new(&sph).unwrap();
    let source = SurfacePoint::face_centroid(17);
    let mut p = params(0.05, 70, 0.03);
    p.branch_curvature = 1.0; // polyhedral noise only: K ≈ 1e-3 per vertex
    let mut w = DistanceCircles::new(&s, source, p).unwrap();
    w.run(&s, |_| {}).unwrap();
    let mut worst = 0.0f64;
    let mut at_pi = f64::INFINITY;
    for st in &w.stats {
        let expected = TAU * st.t.sin();
        if st.t <= PI {
            worst = worst.max((st.length - expected).abs());
        }
        if (st.t - PI).abs() < 0.026 {
            at_pi = st.length;
        }
    }
    eprintln!("sphere: worst |L − 2π sin t| = {worst}, L(π) = {at_pi}, conjugate {:?}", w.first_conjugate);
    assert!(worst < 1.5e-2 * TAU, "{worst}");
    assert!(at_pi < 0.05 * TAU, "front length at t = π: {at_pi}");
    let tc = w.first_conjugate.expect("conjugate point");
    assert!((tc - PI).abs() < 0.05, "conjugate at {tc}");
}

/// Torus with R = 3r, source on the outer equator: the two halves of the front running around
/// the tube meet on the inner equator at t = πr (the injectivity radius). The polygonal meridian
/// of 48 segments has half-length 48 sin(π/48) r = 0.9993 πr; tolerance 0.03 (hit distance 0.04,
/// step 0.02).
#[test]
fn torus_injectivity_radius_is_pi_r() {
    let tor = surfaces::torus(3.0, 1.0, 144, 48).unwrap();
    let s = FaceCharts::new(&tor).unwrap();
    let source = SurfacePoint::Vertex(0);
    assert!(s.positions[0].distance(DVec3::new(4.0, 0.0, 0.0)) < 1e-12);
    let mut p = params(0.02, 175, 0.05);
    p.branch_curvature = 1.0;
    let mut w = DistanceCircles::new(&s, source, p).unwrap();
    w.run(&s, |_| {}).unwrap();
    let t = w.first_self_hit.expect("self-hit");
    let at = w.first_self_hit_point.unwrap();
    eprintln!("torus: first self-hit at t = {t} at {at}, conjugate {:?}", w.first_conjugate);
    assert!((t - PI).abs() < 0.03, "first self-hit at {t}");
    assert!(DVec3::new(at.x, at.y, 0.0).length() < 2.2, "hit not on the inner side: {at}");
}

/// Predicted number of sheets over a point of the cube [−1, 1]³ for a point wave from the top
/// centre (0, 0, 1) up to time T < 3, by unfolding: on a side face (mapped to x = 1) the direct
/// route over the top edge, the routes around the two vertical edges (valid for z < ±y), and
/// the two corner sheets (the wedge behind a corner, radius T − √2).
fn predicted_sheets(q: DVec3, t_max: f64) -> usize {
    if q.z > 1.0 - 1e-12 {
        return 1;
    }
    // Rotate about z so that the face is x = +1.
    let (y, z) = if q.x > 1.0 - 1e-12 {
        (q.y, q.z)
    } else if q.x < -1.0 + 1e-12 {
        (-q.y, q.z)
    } else if q.y > 1.0 - 1e-12 {
        (-q.x, q.z)
    } else if q.y < -1.0 + 1e-12 {
        (q.x, q.z)
    } else {
        return 0; // bottom face: not reached for T < 3
    };
    let mut n = 0;
    let reach = |d: f64| d <= t_max;
    if reach(((2.0 - z).powi(2) + y * y).sqrt()) {
        n += 1;
    }
    for sgn in [1.0, -1.0] {
        let ys = sgn * y;
        if z < ys && reach(((2.0 - ys).powi(2) + (2.0 - z).powi(2)).sqrt()) {
            n += 1;
        }
        let corner = DVec3::new(1.0, sgn, 1.0);
        if z < ys && DVec3::new(1.0, y, z).distance(corner) <= t_max - SQRT_2 {
            n += 1;
        }
    }
    n
}

/// Cube (edge 2), source at the top-face centre: the branched texture's stack heights equal the
/// unfolding prediction — 3 on the wedges behind the four top corners, 1 elsewhere (with thin
/// bands of 2 where only the two side sheets reach) — texel by texel up to texels near region
/// boundaries (≤ 3 % mismatches), and the areas per height agree within 5 %.
#[test]
fn cube_stack_heights_match_unfolding() {
    let cube = surfaces::cube(2.0, 8).unwrap();
    let s = FaceCharts::new(&cube).unwrap();
    let src = nearest_vertex(&s, DVec3::new(0.0, 0.0, 1.0));
    let t_max = 2.8;
    let delta = 0.025;
    let mut p = params(0.05, 56, 0.5 * delta);
    p.branch_curvature = 0.5;
    let mut w = DistanceCircles::new(&s, SurfacePoint::Vertex(src), p).unwrap();
    let atlas = TextureAtlas::new(&s, delta, 1024).unwrap();
    let tex = build_wave_texture(&s, &mut w, atlas).unwrap();
    assert_eq!(w.branches.len(), 4, "branches at {:?}", w.branches);
    for tv in w.branches.iter().map(|b| b.time) {
        assert!((tv - SQRT_2).abs() < 1e-9, "corner reached at {tv}");
    }
    let d2 = delta * delta;
    let (mut mismatch, mut total) = (0usize, 0usize);
    let mut predicted_area = [0.0f64; 5];
    let heights = tex.stack_heights();
    for (k, &owner) in tex.atlas.owner.iter().enumerate() {
        if owner == u32::MAX {
            continue;
        }
        let f = owner as usize;
        let r = tex.atlas.rects[f];
        let (i, j) = ((k as u32 % tex.atlas.width) - r.x0, (k as u32 / tex.atlas.width) - r.y0);
        let pc = r.min + glam::DVec2::new((i as f64 + 0.5) * delta, (j as f64 + 0.5) * delta);
        let q = s.ambient(f, pc);
        let pred = predicted_sheets(q, t_max);
        predicted_area[pred.min(4)] += d2;
        total += 1;
        if heights[k] as usize != pred {
            mismatch += 1;
        }
    }
    let areas = tex.area_by_height();
    let frac = mismatch as f64 / total as f64;
    eprintln!("cube: mismatching texels {frac:.4}, areas by height {areas:?}, predicted {predicted_area:?}");
    assert!(frac < 0.03, "mismatch fraction {frac}");
    assert!(areas.len() <= 4, "stacks higher than 3: {areas:?}");
    for h in [1, 3] {
        let rel = (areas[h] - predicted_area[h]).abs() / predicted_area[h];
        assert!(rel < 0.05, "height {h}: area {} vs predicted {}", areas[h], predicted_area[h]);
    }
    // Exact wedge area: four quarter-disks of angle K = π/2 and radius T − √2.
    let wedge = PI * (t_max - SQRT_2).powi(2);
    eprintln!("cube: area of height 3 = {} (four wedges π(T−√2)² = {wedge})", areas[3]);
}

/// Texel centres of every face's chart that lie in the closed triangle (barycentric ≥ −1e-9, a
/// rounding margin), mapped to ℝ³ and grouped by point (keys on a 1e-7 grid: two charts place one
/// point within ~1e-15, distinct centres are far apart): per point the number of charts sampling
/// it and the number of those that own it.
fn sampled_points(s: &FaceCharts, atlas: &TextureAtlas) -> std::collections::HashMap<[i64; 3], (u32, u32)> {
    let mut points = std::collections::HashMap::new();
    for (f, r) in atlas.rects.iter().enumerate() {
        for j in 0..r.h {
            for i in 0..r.w {
                let p = r.min + glam::DVec2::new((i as f64 + 0.5) * atlas.delta, (j as f64 + 0.5) * atlas.delta);
                if s.barycentric(f, p).iter().any(|&b| b < -1e-9) {
                    continue;
                }
                let q = s.ambient(f, p);
                let key = [q.x, q.y, q.z].map(|x| (x * 1e7).round() as i64);
                let e = points.entry(key).or_insert((0, 0));
                e.0 += 1;
                e.1 += (atlas.owner[((r.y0 + j) * atlas.width + r.x0 + i) as usize] == f as u32) as u32;
            }
        }
    }
    points
}

/// Flat 1 × 1 square, 4 × 4 grid squares with alternating diagonals, δ = 1/40 (10 texels per grid
/// square). Where two charts' lattices coincide (80 centres on diagonals, sampled by both
/// triangles of a square) the point has exactly one owner, and no point is owned twice. The count
/// lies between the open triangles' and the closed triangles' lattice counts (each face owns its
/// strict interior and a subset of its ties); each chart is its own lattice, so the count is a
/// lattice count per triangle, off by O(1) texel per triangle: 6 % tolerance (one texel per
/// triangle over 32 triangles is 2 %, measured 2.9 %).
#[test]
fn atlas_owns_each_lattice_point_of_a_flat_grid_once() {
    let sq = surfaces::rectangle_grid(1.0, 1.0, 4, 4, DiagonalPattern::Alternating).unwrap();
    let s = FaceCharts::new(&sq).unwrap();
    let delta = 1.0 / 40.0;
    let atlas = TextureAtlas::new(&s, delta, 256).unwrap();
    let points = sampled_points(&s, &atlas);
    let shared: Vec<_> = points.values().filter(|v| v.0 > 1).collect();
    let twice = points.values().filter(|v| v.1 > 1).count();
    let n = atlas.base_texel_count();
    let ratio = n as f64 * delta * delta;
    eprintln!(
        "flat grid: {} sampled points, {} in two charts, owned twice {twice}, {n} base texels, count·δ²/area {ratio}",
        points.len(),
        shared.len()
    );
    assert_eq!(shared.len(), 80);
    assert!(shared.iter().all(|v| v.1 == 1), "a shared diagonal centre without exactly one owner");
    assert_eq!(twice, 0);
    assert!(n <= points.len());
    assert!((ratio - 1.0).abs() < 0.06, "count·δ² = {ratio} vs area 1");
}

/// Cube of edge 2, 8 × 8 squares per face, δ = 0.05 (5 texels per grid square of 25 δ²). The lower
/// triangle of a square has a leg on its chart's x-axis, the upper one the diagonal, so no two
/// charts sample the same point (checked) and every tie is a centre on an edge of its own chart
/// (7 per square): rounding decided
/// 7 of 9 "outside" and still does (ties of a single chart are a lattice-count choice): 24
/// texels per square. No point is owned twice; the count is 24/25 of the area: the lattice count
/// of each triangle's own grid, off by O(1) texel per triangle (the rigorous lattice bound, one
/// texel per row cut by a triangle's border, is of the order of the area itself here), so the
/// reference is the hand count of one square: 10 + 12 centres strictly inside, 5 ties on the diagonal and 4 on a leg.
#[test]
fn atlas_owns_each_sampled_point_of_the_cube_once() {
    let cube = surfaces::cube(2.0, 8).unwrap();
    let s = FaceCharts::new(&cube).unwrap();
    let delta = 0.05;
    let atlas = TextureAtlas::new(&s, delta, 1024).unwrap();
    let points = sampled_points(&s, &atlas);
    let twice = points.values().filter(|v| v.1 > 1).count();
    let shared = points.values().filter(|v| v.0 > 1).count();
    let n = atlas.base_texel_count();
    let ratio = n as f64 * delta * delta / s.total_area();
    eprintln!("cube: {} sampled points ({shared} in several charts), owned twice {twice}; {n} base texels, count·δ²/area {ratio}", points.len());
    assert_eq!(twice, 0);
    assert_eq!(shared, 0);
    assert_eq!((n, points.len()), (24 * 384, 31 * 384), "count·δ²/area = {ratio}");
}

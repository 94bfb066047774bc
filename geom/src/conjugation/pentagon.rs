//! Meshes of the geodesic pentagon of the O,C-TO patch (thesis §5.6, Fig. 5.10): exactly 7, 31,
//! 105, 291 (or any N ≥ 7) triangles.
//!
//! Construction (documented because the thesis does not say how its meshes were made):
//! 1. The reference pentagon is the planar cyclic pentagon whose sides are proportional to given
//!    reference arc lengths (so that vertex density along the boundary follows arc length).
//! 2. The base mesh has two interior vertices u, w and the 7 triangles (C0,C1,u), (C1,C2,u),
//!    (u,C2,w), (C2,C3,w), (C3,C4,w), (C4,C0,w), (C0,u,w) (Ck starts side k); a disk has
//!    T = V_b + 2 V_int − 2 triangles, so 5 corners and 2 interior vertices give the 7 of Fig. 5.10.
//! 3. Larger meshes: global longest-edge bisection (Rivara, thesis §8.1, in its simplest form:
//!    the globally longest edge is the longest edge of both its triangles, so bisecting it keeps
//!    the mesh conforming). Bisecting an interior edge adds 2 triangles, a boundary edge 1; when
//!    exactly one triangle is missing the longest boundary edge is bisected. Ties are broken by
//!    the smaller vertex pair, so the result is deterministic.
//! 4. Side vertices are re-spaced uniformly along each side and interior vertices moved to the
//!    Tutte embedding ([`PlanarPolygonMesh::equalize`]).
//!
//! The same construction at increasing N is the refinable family for convergence studies
//! (h ∝ N^{-1/2}).

use std::f64::consts::{PI, TAU};

use glam::DVec2;

use super::polygon_patch::{side_fraction, BoundaryLabel, PlanarPolygonMesh};
use crate::error::{GeomError, Result};

/// The triangle counts of the thesis' O,C-TO meshes (tables 1 and 2, Fig. 5.10).
pub const THESIS_PENTAGON_SIZES: [usize; 4] = [7, 31, 105, 291];

/// Cyclic planar pentagon with side lengths proportional to `side_weights` (each > 0 and smaller
/// than the sum of the others), corners counter-clockwise on a circle.
fn cyclic_polygon(side_weights: &[f64]) -> Result<Vec<DVec2>> {
    let total: f64 = side_weights.iter().sum();
    for (k, &w) in side_weights.iter().enumerate() {
        if !(w.is_finite() && w > 0.0 && w < total - w) {
            return Err(GeomError::InvalidParameter {
                name: "side_weights",
                value: format!("side {} = {w}", k + 1),
                reason: "each side must be > 0 and shorter than the sum of the others".into(),
            });
        }
    }
    let max = side_weights.iter().cloned().fold(0.0, f64::max);
    // Σ 2 asin(l_k / 2R) = 2π for the circumradius R; the sum decreases in R. Bisection.
    let angle_sum = |r: f64| side_weights.iter().map(|&l| 2.0 * (l / (2.0 * r)).min(1.0).asin()).sum::<f64>();
    let (mut lo, mut hi) = (max / 2.0, total);
    if angle_sum(lo) < TAU {
        // The centre lies outside the polygon; for our (near regular) weights this does not occur.
        return Err(GeomError::InvalidParameter {
            name: "side_weights",
            value: format!("{side_weights:?}"),
            reason: "one side is too long for a cyclic polygon containing its circumcentre".into(),
        });
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if angle_sum(mid) > TAU {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let r = 0.5 * (lo + hi);
    let mut phi = PI / 2.0;
    let mut corners = Vec::with_capacity(side_weights.len());
    for &l in side_weights {
        corners.push(r * DVec2::new(phi.cos(), phi.sin()));
        phi += 2.0 * (l / (2.0 * r)).min(1.0).asin();
    }
    Ok(corners)
}

/// The 7-triangle base mesh of the pentagon.
fn base_pentagon(side_weights: &[f64; 5]) -> Result<PlanarPolygonMesh> {
    let c = cyclic_polygon(side_weights)?;
    let u = (c[0] + c[1] + c[2]) / 3.0;
    let w = (c[2] + c[3] + c[4] + c[0]) / 4.0;
    let mut positions = c.clone();
    positions.extend([u, w]);
    let (u, w) = (5, 6);
    let faces = vec![[0, 1, u], [1, 2, u], [u, 2, w], [2, 3, w], [3, 4, w], [4, 0, w], [0, u, w]];
    let mut labels: Vec<BoundaryLabel> = (0..5).map(BoundaryLabel::Corner).collect();
    labels.extend([BoundaryLabel::Interior, BoundaryLabel::Interior]);
    Ok(PlanarPolygonMesh { positions, faces, labels, sides: 5 })
}

/// The side shared by the two boundary vertices a and b.
fn common_side(m: &PlanarPolygonMesh, a: usize, b: usize) -> Option<(usize, f64, f64)> {
    (0..m.sides).find_map(|k| {
        let sa = side_fraction(m.labels[a], k, m.sides)?;
        let sb = side_fraction(m.labels[b], k, m.sides)?;
        Some((k, sa, sb))
    })
}

/// Bisects edge (a, b) at its midpoint in every triangle containing it.
fn bisect(m: &mut PlanarPolygonMesh, a: usize, b: usize, boundary: bool) {
    let mid = m.positions.len();
    m.positions.push(0.5 * (m.positions[a] + m.positions[b]));
    let label = if boundary {
        match common_side(m, a, b) {
            Some((k, sa, sb)) => BoundaryLabel::Side(k, 0.5 * (sa + sb)),
            None => BoundaryLabel::Interior,
        }
    } else {
        BoundaryLabel::Interior
    };
    m.labels.push(label);
    let mut new_faces = Vec::with_capacity(m.faces.len() + 2);
    for &f in &m.faces {
        let split = (0..3).find(|&i| {
            let (x, y) = (f[i], f[(i + 1) % 3]);
            (x, y) == (a, b) || (x, y) == (b, a)
        });
        match split {
            Some(i) => {
                let (x, y, z) = (f[i], f[(i + 1) % 3], f[(i + 2) % 3]);
                new_faces.push([x, mid, z]);
                new_faces.push([mid, y, z]);
            }
            None => new_faces.push(f),
        }
    }
    m.faces = new_faces;
}

/// All edges (a < b) with their face counts, sorted by (a, b).
fn edges(m: &PlanarPolygonMesh) -> Vec<((usize, usize), usize)> {
    let mut list: Vec<(usize, usize)> = m
        .faces
        .iter()
        .flat_map(|f| (0..3).map(move |i| (f[i].min(f[(i + 1) % 3]), f[i].max(f[(i + 1) % 3]))))
        .collect();
    list.sort_unstable();
    let mut out: Vec<((usize, usize), usize)> = Vec::new();
    for e in list {
        match out.last_mut() {
            Some((last, count)) if *last == e => *count += 1,
            _ => out.push((e, 1)),
        }
    }
    out
}

/// A pentagon mesh with exactly `triangles` triangles (≥ 7), built as described in the module
/// documentation, for reference side lengths `side_weights` (e.g. the Euclidean O,C-TO polygon
/// (1, t, √2, 1 − t, √2) at a fixed reference t, so that the combinatorics do not depend on the
/// contour being meshed).
pub fn pentagon_mesh(triangles: usize, side_weights: [f64; 5]) -> Result<PlanarPolygonMesh> {
    crate::error::require_at_least("triangles", triangles, 7)?;
    if triangles > 200_000 {
        return Err(GeomError::InvalidParameter {
            name: "triangles",
            value: triangles.to_string(),
            reason: "at most 200000 triangles (the bisection rebuilds the edge list per step)".into(),
        });
    }
    let mut m = base_pentagon(&side_weights)?;
    while m.faces.len() < triangles {
        let need_one = triangles - m.faces.len() == 1;
        let len = |(a, b): (usize, usize)| m.positions[a].distance(m.positions[b]);
        let candidates = edges(&m);
        let pick = candidates.iter().filter(|(_, count)| !need_one || *count == 1).fold(
            None::<((usize, usize), usize, f64)>,
            |best, &(e, count)| {
                let l = len(e);
                match best {
                    Some((_, _, bl)) if bl >= l => best,
                    _ => Some((e, count, l)),
                }
            },
        );
        let ((a, b), count, _) = pick.ok_or_else(|| GeomError::Degenerate {
            what: "pentagon bisection",
            reason: format!("no edge to bisect (target {triangles} triangles)"),
        })?;
        bisect(&mut m, a, b, count == 1);
    }
    m.equalize()?;
    Ok(m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::SurfaceMesh;

    /// The thesis sizes come out exactly, as disks (χ = 1, one boundary loop) with every side's
    /// vertices equally spaced, and with positive-area, counter-clockwise planar triangles.
    #[test]
    fn pentagon_meshes_have_the_thesis_sizes() {
        let r = 2f64.sqrt();
        for n in THESIS_PENTAGON_SIZES.into_iter().chain([8, 500]) {
            let m = pentagon_mesh(n, [1.0, 0.2, r, 0.8, r]).unwrap();
            assert_eq!(m.faces.len(), n);
            let mesh = SurfaceMesh::new(m.positions.len(), m.faces.clone()).unwrap();
            assert_eq!(mesh.euler_characteristic(), 1);
            let vb = m.labels.iter().filter(|l| **l != BoundaryLabel::Interior).count();
            let vi = m.labels.len() - vb;
            assert_eq!(n, vb + 2 * vi - 2, "T = V_b + 2 V_i − 2");
            for f in &m.faces {
                let [a, b, c] = f.map(|v| m.positions[v]);
                assert!((b - a).perp_dot(c - a) > 0.0);
            }
            for k in 0..5 {
                let mut s: Vec<f64> = m
                    .labels
                    .iter()
                    .filter_map(|l| match *l {
                        BoundaryLabel::Side(j, s) if j == k => Some(s),
                        _ => None,
                    })
                    .collect();
                s.sort_by(f64::total_cmp);
                for (i, x) in s.iter().enumerate() {
                    assert!((x - (i + 1) as f64 / (s.len() + 1) as f64).abs() < 1e-15);
                }
            }
        }
        assert!(pentagon_mesh(6, [1.0; 5]).is_err());
        assert!(pentagon_mesh(10, [1.0, 1.0, 1.0, 1.0, 5.0]).is_err());
    }
}

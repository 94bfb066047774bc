//! Boundary surfaces of unions of unit cubes: the subdivided cube and a genus-2 "pretzel" slab.
//! A polyhedral surface with exact vertex curvature (cube corners π/2, edges flat) is what the
//! geodesic and wave-texture tests on the cube need; the pretzel is optionally smoothed.

use std::collections::{BTreeSet, HashMap};

use glam::{DVec3, IVec3};

use crate::error::{require_at_least, GeomError, Result};
use crate::geometry::one_ring_centroid;
use crate::mesh::Surface;

/// Boundary of the union of the unit cubes `[c, c + 1]³` for `c ∈ cells`, each exposed cube face
/// split into `subdivision²` squares and each square into two triangles; outward orientation.
/// The union must be a manifold solid (no two cubes touching only along an edge or a corner).
pub fn voxel_surface(cells: &[IVec3], subdivision: usize) -> Result<Surface> {
    require_at_least("subdivision", subdivision, 1)?;
    let set: BTreeSet<(i32, i32, i32)> = cells.iter().map(|c| (c.x, c.y, c.z)).collect();
    // Lattice coordinates are (c + 1)·s in i32: a subdivision that overflows them is an error,
    // not a wrapped (e.g. zero) subdivision.
    let extent = cells.iter().flat_map(|c| [c.x, c.y, c.z]).map(|x| (x as i64).abs() + 1).max().unwrap_or(1);
    let s = i32::try_from(subdivision)
        .ok()
        .filter(|&s| extent.checked_mul(s as i64).is_some_and(|m| m <= i32::MAX as i64))
        .ok_or_else(|| GeomError::InvalidParameter {
            name: "subdivision",
            value: subdivision.to_string(),
            reason: format!("lattice coordinates must fit in i32 (at most {} here)", i32::MAX as i64 / extent),
        })?;
    let mut index: HashMap<IVec3, usize> = HashMap::new();
    let mut positions = Vec::new();
    let mut vertex = |p: IVec3, positions: &mut Vec<DVec3>| {
        *index.entry(p).or_insert_with(|| {
            positions.push(p.as_dvec3() / s as f64);
            positions.len() - 1
        })
    };
    let mut faces = Vec::new();
    for &(x, y, z) in &set {
        let cell = IVec3::new(x, y, z);
        for axis in 0..3 {
            for sign in [1, -1] {
                let mut step = IVec3::ZERO;
                step[axis] = sign;
                let n = cell + step;
                if set.contains(&(n.x, n.y, n.z)) {
                    continue;
                }
                let (b, c) = ((axis + 1) % 3, (axis + 2) % 3);
                let mut origin = cell * s;
                if sign > 0 {
                    origin[axis] += s;
                }
                for u in 0..s {
                    for v in 0..s {
                        let corner = |du: i32, dv: i32| {
                            let mut p = origin;
                            p[b] += u + du;
                            p[c] += v + dv;
                            p
                        };
                        let q = [corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)];
                        let q = q.map(|p| vertex(p, &mut positions));
                        // e_b × e_c = e_axis: the order (0,0),(1,0),(1,1),(0,1) faces +axis.
                        if sign > 0 {
                            faces.extend([[q[0], q[1], q[2]], [q[0], q[2], q[3]]]);
                        } else {
                            faces.extend([[q[0], q[2], q[1]], [q[0], q[3], q[2]]]);
                        }
                    }
                }
            }
        }
    }
    Surface::new(positions, faces)
}

/// Axis-aligned cube of edge length `size` centred at the origin, each face an
/// `subdivision × subdivision` grid of squares.
pub fn cube(size: f64, subdivision: usize) -> Result<Surface> {
    crate::error::require_positive("size", size)?;
    let mut s = voxel_surface(&[IVec3::ZERO], subdivision)?;
    for p in &mut s.positions {
        *p = (*p - DVec3::splat(0.5)) * size;
    }
    Ok(s)
}

/// Genus-2 slab: a 5 × 3 × 1 block of unit cubes with two holes, scaled by `size` per cube and
/// centred at the origin; `smoothing` Laplacian steps (λ = ½) round it off.
pub fn pretzel(size: f64, subdivision: usize, smoothing: usize) -> Result<Surface> {
    crate::error::require_positive("size", size)?;
    if smoothing > 10_000 {
        return Err(GeomError::InvalidParameter {
            name: "smoothing",
            value: smoothing.to_string(),
            reason: "must be at most 10000".into(),
        });
    }
    let cells: Vec<IVec3> = (0..5)
        .flat_map(|x| (0..3).map(move |y| IVec3::new(x, y, 0)))
        .filter(|c| !(c.y == 1 && (c.x == 1 || c.x == 3)))
        .collect();
    let mut s = voxel_surface(&cells, subdivision)?;
    for _ in 0..smoothing {
        let centroids: Vec<DVec3> =
            (0..s.positions.len()).map(|v| one_ring_centroid(&s.mesh, &s.positions, v)).collect();
        for (p, c) in s.positions.iter_mut().zip(centroids) {
            *p = 0.5 * (*p + c);
        }
    }
    for p in &mut s.positions {
        *p = (*p - DVec3::new(2.5, 1.5, 0.5)) * size;
    }
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn huge_subdivision_is_an_error_not_an_empty_surface() {
        // 2³² as i32 is 0: a wrapped count would give v = e = f = 0.
        for n in [1usize << 32, 1 << 31] {
            let e = cube(1.0, n).expect_err("rejected").to_string();
            assert!(e.contains("subdivision") && e.contains("i32"), "{n}: {e}");
        }
    }
}

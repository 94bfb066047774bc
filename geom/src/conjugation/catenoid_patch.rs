//! Half of a catenoid as an initial surface for the Pinkall–Polthier iteration (Alg. 98), a
//! simply connected test case for the Euclidean conjugation (Thm 103): φ ∈ [0, π], z ∈ [−h, h],
//! points (cosh z cos φ, cosh z sin φ, z). The circle arcs are Dirichlet boundaries, the two
//! meridians (planar symmetry curves in y = 0) slide in that plane (Def. 55). Not the explicit
//! discrete catenoid of Thm 107: the discrete minimal surface is computed by the iteration.

use std::f64::consts::PI;

use glam::DVec3;

use crate::error::{require_positive, Result};
use crate::harmonic::EuclideanConstraint;
use crate::mesh::Surface;
use crate::surfaces::{rectangle_grid, DiagonalPattern};

/// The half catenoid on an n × m grid (alternating diagonals) and its boundary constraints.
pub fn half_catenoid(height: f64, n: usize, m: usize) -> Result<(Surface, Vec<EuclideanConstraint>)> {
    require_positive("height", height)?;
    let g = rectangle_grid(PI, 2.0 * height, n, m, DiagonalPattern::Alternating)?;
    let positions: Vec<DVec3> = g
        .positions
        .iter()
        .map(|p| {
            let z = p.y - height;
            DVec3::new(z.cosh() * p.x.cos(), z.cosh() * p.x.sin(), z)
        })
        .collect();
    let eps = 1e-12 * height.max(1.0);
    let constraints = g
        .positions
        .iter()
        .map(|p| {
            let on_circle = p.y.abs() < eps || (p.y - 2.0 * height).abs() < eps;
            let on_meridian = p.x.abs() < 1e-12 || (p.x - PI).abs() < 1e-12;
            match (on_circle, on_meridian) {
                (true, _) => EuclideanConstraint::Fixed,
                (false, true) => EuclideanConstraint::Plane(DVec3::Y),
                _ => EuclideanConstraint::Free,
            }
        })
        .collect();
    Ok((Surface { mesh: g.mesh, positions }, constraints))
}

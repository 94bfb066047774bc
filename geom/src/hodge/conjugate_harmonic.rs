//! Conjugate harmonic functions (thesis §3.4): for u discrete harmonic in S_h the conjugate
//! u* ∈ S*_h solves ∇u*|_T = J∇u|_T on every triangle (Def. 67, Prop. 69/70), and conversely for
//! v harmonic in S*_h the conjugate lies in S_h (Thm 71.2); u** = −u (Thm 71.3) and both have the
//! same Dirichlet energy (Cor. 72).
//!
//! Instead of integrating along a spanning tree of the dual graph, the conjugate is computed as
//! the least-squares potential of the rotated gradient, min ∫ |∇w − J∇u|² over the other space.
//! When J∇u is closed (exactly when u is harmonic, Prop. 69) the minimum is zero and w is the
//! conjugate; the returned residual ∫ |∇w − J∇u|² measures the failure of closedness otherwise.

use glam::DVec3;

use super::decomposition::{edge_space, load, vertex_space, PiecewiseLinearSpace};
use super::face_field::{face_inner_product, FaceField};
use crate::error::{GeomError, Result};
use crate::geometry::IntrinsicGeometry;
use crate::linalg::{SparseLu, SparseMatrix};
use crate::mesh::SurfaceMesh;
use crate::operators::cotan_stiffness_triplets;

/// Which space a scalar function lives in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FunctionSpace {
    /// S_h: values at vertices.
    Conforming,
    /// S*_h: values at edge midpoints (Crouzeix–Raviart).
    NonConforming,
}

/// A conjugate function with its closedness residual.
#[derive(Debug, Clone)]
pub struct Conjugate {
    /// Values in the other space (midpoints for a conforming input, vertices otherwise), mean zero.
    pub values: Vec<f64>,
    /// ∫ |∇u* − J∇u|²: zero (to rounding) iff J∇u is closed.
    pub residual: f64,
    /// Dirichlet energy ½∫|∇u*|² of the conjugate.
    pub energy: f64,
}

/// The conjugate of `u` given in `space` (Def. 67).
pub fn conjugate_harmonic(
    mesh: &SurfaceMesh,
    positions: &[DVec3],
    u: &[f64],
    space: FunctionSpace,
) -> Result<Conjugate> {
    let geometry = IntrinsicGeometry::from_positions(mesh, positions)?;
    let (from, to) = match space {
        FunctionSpace::Conforming => (vertex_space(mesh, positions, &geometry), edge_space(mesh, positions, &geometry)),
        FunctionSpace::NonConforming => {
            (edge_space(mesh, positions, &geometry), vertex_space(mesh, positions, &geometry))
        }
    };
    check_len(u, &from)?;
    let target: FaceField = from.rotated_gradient(mesh, positions, u);
    let values = to.minimize(&load(mesh, positions, &target, &to, false))?;
    let grad = to.gradient(mesh, positions, &values);
    let diff: FaceField = grad.iter().zip(&target).map(|(a, b)| *a - *b).collect();
    Ok(Conjugate {
        residual: face_inner_product(mesh, positions, &diff, &diff),
        energy: 0.5 * face_inner_product(mesh, positions, &grad, &grad),
        values,
    })
}

/// Dirichlet energy ½∫|∇u|² of `u` in `space`.
pub fn dirichlet_energy(mesh: &SurfaceMesh, positions: &[DVec3], u: &[f64], space: FunctionSpace) -> Result<f64> {
    let geometry = IntrinsicGeometry::from_positions(mesh, positions)?;
    let s = match space {
        FunctionSpace::Conforming => vertex_space(mesh, positions, &geometry),
        FunctionSpace::NonConforming => edge_space(mesh, positions, &geometry),
    };
    check_len(u, &s)?;
    let g = s.gradient(mesh, positions, u);
    Ok(0.5 * face_inner_product(mesh, positions, &g, &g))
}

fn check_len(u: &[f64], s: &PiecewiseLinearSpace) -> Result<()> {
    if u.len() != s.dof_count() {
        return Err(GeomError::InvalidParameter {
            name: "u",
            value: u.len().to_string(),
            reason: format!("needs {} values for this space", s.dof_count()),
        });
    }
    Ok(())
}

/// The discrete harmonic function in S_h with the given values on boundary vertices: L u = 0 at
/// interior vertices (minimizer of the Dirichlet energy, Thm 56).
pub fn harmonic_extension(
    mesh: &SurfaceMesh,
    positions: &[DVec3],
    boundary: impl Fn(DVec3) -> f64,
) -> Result<Vec<f64>> {
    let geometry = IntrinsicGeometry::from_positions(mesh, positions)?;
    let n = mesh.vertex_count();
    let mut u: Vec<f64> =
        (0..n).map(|v| if mesh.is_boundary_vertex(v) { boundary(positions[v]) } else { 0.0 }).collect();
    let mut index = vec![usize::MAX; n];
    let interior: Vec<usize> = (0..n).filter(|&v| !mesh.is_boundary_vertex(v)).collect();
    for (i, &v) in interior.iter().enumerate() {
        index[v] = i;
    }
    if interior.is_empty() {
        return Ok(u);
    }
    let mut rhs = vec![0.0; interior.len()];
    let mut triplets = Vec::new();
    for (i, j, w) in cotan_stiffness_triplets(mesh, &geometry) {
        match (index[i], index[j]) {
            (usize::MAX, _) => {}
            (a, usize::MAX) => rhs[a] -= w * u[j],
            (a, b) => triplets.push((a, b, w)),
        }
    }
    let lu = SparseLu::factor(&SparseMatrix::from_triplets(interior.len(), &triplets)?)?;
    lu.solve_in_place(&mut rhs);
    for (i, &v) in interior.iter().enumerate() {
        u[v] = rhs[i];
    }
    Ok(u)
}

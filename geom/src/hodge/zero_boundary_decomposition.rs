//! Hodge–Helmholtz decomposition with zero boundary values for both potentials — the practical
//! algorithm of §7.5.1, used for the planar flows of Figs. 7.2, 7.3 and 7.6.
//!
//! §7.5.1 starts "with an arbitrary initial function u₀ ∈ S_h with zero-boundary values" and
//! minimizes F (7.11) by "modifying the interior function values", and the same for w with G
//! (7.13); §7.5.2 reads the consequence off Fig. 7.3: "the divergence-free component is
//! tangential at the boundary because of the zero-boundary condition". So here u, w ∈ S⁰_h
//! (piecewise linear, zero on ∂M_h) solve the interior Euler–Lagrange equations 7.12 and 7.14,
//!
//! ```text
//! ∫ ⟨∇u − ξ, ∇φ_p⟩ = 0,   ∫ ⟨J∇w − ξ, J∇φ_p⟩ = 0   for every interior vertex p,
//! ```
//!
//! and v = ξ − ∇u − J∇w. The three parts are mutually L²-orthogonal (derivation, since the
//! thesis states orthogonality only implicitly through uniqueness): v ⊥ ∇S⁰_h and v ⊥ J∇S⁰_h are
//! the two equations above; and for u, w ∈ S_h, Σ_T area_T ⟨∇u, J∇w⟩ = ∮_{∂M_h} u dw (on each
//! triangle ⟨∇u, J∇w⟩ area = ½ ∮_{∂T} u dw for linear u, w, and interior edges cancel by
//! continuity), which vanishes for u = 0 on ∂M_h. The equations say div_h v(p) = rot_h v(p) = 0
//! at every interior vertex (Def. 161/165 with 7.6, Lemma 167). On a closed surface there is no
//! boundary and this is the conforming decomposition of [`super::hodge_decomposition`].

use glam::DVec3;

use super::decomposition::{check_field, load, vertex_space, HodgeDecomposition};
use super::face_field::{cogradient, gradient};
use crate::error::{GeomError, Result};
use crate::geometry::IntrinsicGeometry;
use crate::mesh::SurfaceMesh;

/// Decomposes a tangential face field ξ = ∇u + J∇w + v with u = w = 0 on the boundary (§7.5.1).
pub fn hodge_decomposition_zero_boundary(
    mesh: &SurfaceMesh,
    positions: &[DVec3],
    xi: &[DVec3],
) -> Result<HodgeDecomposition> {
    check_field(mesh, xi)?;
    if (0..mesh.vertex_count()).all(|v| mesh.is_boundary_vertex(v)) {
        return Err(GeomError::InvalidParameter {
            name: "mesh",
            value: format!("{} vertices", mesh.vertex_count()),
            reason: "has no interior vertex: zero boundary values leave nothing to solve".into(),
        });
    }
    let geometry = IntrinsicGeometry::from_positions(mesh, positions)?;
    let space = vertex_space(mesh, positions, &geometry);
    let fixed: Vec<bool> = (0..mesh.vertex_count()).map(|v| mesh.is_boundary_vertex(v)).collect();
    let u = space.minimize_with_zeros(&load(mesh, positions, xi, &space, false), &fixed)?;
    let w = space.minimize_with_zeros(&load(mesh, positions, xi, &space, true), &fixed)?;
    let exact = gradient(mesh, positions, &u);
    let coexact = cogradient(mesh, positions, &w);
    let harmonic = (0..mesh.face_count()).map(|f| xi[f] - exact[f] - coexact[f]).collect();
    Ok(HodgeDecomposition { u, w, exact, coexact, harmonic })
}

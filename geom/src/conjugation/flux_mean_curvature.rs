//! The mean curvature of a conjugate patch bounded by planar symmetry lines, from the flux
//! (balancing) formula — it uses the conjugate's boundary data only, not the cell centres of the
//! drawing (Remark 138).
//!
//! Integrating Δx = 2H N (the identity in the proof of Lemma 117) over a patch S gives
//! ∮_{∂S} ν ds = 2H ∫_S N dA. Along a planar symmetry line (Def. 140) the surface meets its
//! mirror plane orthogonally, so the outward conormal is ν = ε_k n_k (n_k the plane's normal,
//! ε_k = ±1 pointing away from the patch), and ∫_S N dA = A = ½ ∮ x × dx is the vector area of the
//! boundary loop. Hence, for a CMC patch bounded by symmetry arcs of lengths L_k,
//!
//!   H = |Σ_k ε_k L_k n_k| / (2 |A|).
//!
//! Check: the octant of the unit sphere (three quarter circles, ν = −e_x, −e_y, −e_z, A = (π/4)(1,
//! 1, 1)) gives |π/2 (1, 1, 1)| / (2 · π√3/4) = 1. For the discrete conjugate (Thm 137) L_k and A
//! are taken from the rim polygon of [`conjugate_patch_mesh`] (X*(m_e) and the corner points, all
//! in their planes by Thm 141 (3)); A is the sum of the triangle vector areas of the triangulated
//! dual, which depends on that rim only. The estimate tends to the smooth H = 1 of Lemma 117 as
//! the mesh is refined (the lengths by Remark 142).

use glam::DVec3;

use super::patch_mesh::conjugate_patch_mesh;
use super::period::ArcPlane;
use super::spherical::SphericalConjugate;
use super::ContourPatch;
use crate::error::{GeomError, Result};

/// H from the flux formula and the data it uses.
#[derive(Debug, Clone, PartialEq)]
pub struct FluxMeanCurvature {
    /// |Σ ε_k L_k n_k| / (2|A|).
    pub mean_curvature: f64,
    /// L_k: length of the rim polygon in the plane of arc k (corner point to corner point).
    pub arc_lengths: Vec<f64>,
    /// A = ∫ N dA of the triangulated dual.
    pub vector_area: DVec3,
    /// Σ ε_k L_k n_k.
    pub conormal_flux: DVec3,
}

/// The flux mean curvature of the conjugate of `patch` (module doc).
pub fn flux_mean_curvature(
    patch: &ContourPatch,
    conjugate: &SphericalConjugate,
    planes: &[ArcPlane],
) -> Result<FluxMeanCurvature> {
    let (pos, faces) = conjugate_patch_mesh(patch, conjugate, planes);
    let nf = conjugate.face_points.len();
    // arc of every boundary point X*(m_e) (vertex nf + j of the triangulated dual)
    let mut arc_of = Vec::new();
    for (e, p) in conjugate.boundary_points.iter().enumerate() {
        if p.is_some() {
            let [a, b] = patch.mesh.edge_vertices(e);
            arc_of.push(patch.boundary_edge_arc(a, b).ok_or(GeomError::Degenerate {
                what: "patch",
                reason: format!("boundary edge {e} does not lie on one contour arc"),
            })?);
        }
    }
    let mut count = std::collections::BTreeMap::new();
    for f in &faces {
        for i in 0..3 {
            let (a, b) = (f[i], f[(i + 1) % 3]);
            *count.entry((a.min(b), a.max(b))).or_insert(0usize) += 1;
        }
    }
    let mut arc_lengths = vec![0.0; planes.len()];
    for (&(a, b), _) in count.iter().filter(|(_, &c)| c == 1) {
        let on = |v: usize| v.checked_sub(nf).and_then(|j| arc_of.get(j).copied());
        let k = on(a).or(on(b)).ok_or(GeomError::Degenerate {
            what: "conjugate rim",
            reason: format!("rim edge ({a}, {b}) joins two points that are not conjugate boundary points"),
        })?;
        arc_lengths[k] += (pos[a] - pos[b]).length();
    }
    let vector_area =
        faces.iter().fold(DVec3::ZERO, |acc, f| acc + 0.5 * (pos[f[1]] - pos[f[0]]).cross(pos[f[2]] - pos[f[0]]));
    let inside = conjugate.face_points.iter().fold(DVec3::ZERO, |a, &b| a + b) / nf as f64;
    let conormal_flux = planes.iter().zip(&arc_lengths).fold(DVec3::ZERO, |acc, (p, &l)| {
        let outward = -(inside.dot(p.normal) - p.height).signum();
        acc + outward * l * p.normal
    });
    let area = vector_area.length();
    if !(area > 0.0) {
        return Err(GeomError::Degenerate { what: "conjugate patch", reason: "zero vector area".into() });
    }
    Ok(FluxMeanCurvature {
        mean_curvature: conormal_flux.length() / (2.0 * area),
        arc_lengths,
        vector_area,
        conormal_flux,
    })
}

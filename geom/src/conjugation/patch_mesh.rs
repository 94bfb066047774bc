//! The conjugate of a contour patch as a triangle mesh (Remark 138), in two drawings with the same
//! rim — the conjugate boundary points X*(m_e) (which lie in the arc planes, Thm 141 (3)) and one
//! point per contour corner on the line of its two planes: the dual cells of Thm 137 with a centre
//! vertex each ([`conjugate_patch_mesh`]), and the surface through the conjugate edge points
//! ([`conjugate_midpoint_mesh`], [`SphericalConjugate::midpoint_surface`]).

use glam::{DVec3, DVec4};

use super::period::ArcPlane;
use super::spherical::SphericalConjugate;
use super::{BoundaryLabel, ContourPatch};
use crate::error::Result;

/// The triangulated dual of `conjugate` with the corner cells closed through the point of the
/// line of the corner's two arc planes nearest to the midpoint of the cell's two boundary points
/// m_in, m_out (see [`super::octo_patch_mesh`] for why not the projected cell mean).
pub fn conjugate_patch_mesh(
    patch: &ContourPatch,
    conjugate: &SphericalConjugate,
    planes: &[ArcPlane],
) -> (Vec<DVec3>, Vec<[usize; 3]>) {
    conjugate.triangulated_dual(&patch.mesh, &|v, m_in, m_out| corner_point(patch, planes, v, m_in, m_out))
}

/// The conjugate of the harmonic map `domain` → `image` drawn through its edge points (medial
/// triangles and vertex polygons, [`SphericalConjugate::midpoint_surface`]), the corners closed as
/// in [`conjugate_patch_mesh`].
pub fn conjugate_midpoint_mesh(
    patch: &ContourPatch,
    conjugate: &SphericalConjugate,
    domain: &[DVec4],
    image: &[DVec4],
    planes: &[ArcPlane],
) -> Result<(Vec<DVec3>, Vec<[usize; 3]>)> {
    let points = conjugate.edge_points(&patch.mesh, domain, image)?;
    let corner = |v, m_in, m_out| corner_point(patch, planes, v, m_in, m_out);
    Ok(SphericalConjugate::midpoint_surface(&patch.mesh, &points, &corner))
}

/// At a contour corner v: the point of the line of its two arc planes nearest to ½(m_in + m_out).
fn corner_point(patch: &ContourPatch, planes: &[ArcPlane], v: usize, m_in: DVec3, m_out: DVec3) -> Option<DVec3> {
    let BoundaryLabel::Corner(k) = patch.labels[v] else { return None };
    let n = planes.len();
    let project = |x: DVec3, p: &ArcPlane| x - (x.dot(p.normal) - p.height) * p.normal;
    let (a, b) = (&planes[(k + n - 1) % n], &planes[k]);
    // alternate projections converge to the nearest point of the intersection line; 60 rounds
    // suffice for the angles ≥ π/4 here (contraction cos²(π/4) = ½ per round).
    let mut x = 0.5 * (m_in + m_out);
    for _ in 0..60 {
        x = project(project(x, a), b);
    }
    Some(x)
}

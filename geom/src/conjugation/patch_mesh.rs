//! The conjugate of a contour patch as a triangle mesh (Remark 138): the dual cells of Thm 137
//! with a centre vertex each, the rim through the conjugate boundary points X*(m_e) (which lie in
//! the arc planes, Thm 141 (3)) and one point per contour corner on the line of its two planes.

use glam::DVec3;

use super::period::ArcPlane;
use super::spherical::SphericalConjugate;
use super::{BoundaryLabel, ContourPatch};

/// The triangulated dual of `conjugate` with the corner cells closed through the point of the
/// line of the corner's two arc planes nearest to the midpoint of the cell's two boundary points
/// m_in, m_out (see [`super::octo_patch_mesh`] for why not the projected cell mean).
pub fn conjugate_patch_mesh(
    patch: &ContourPatch,
    conjugate: &SphericalConjugate,
    planes: &[ArcPlane],
) -> (Vec<DVec3>, Vec<[usize; 3]>) {
    let n = planes.len();
    let project = |x: DVec3, p: &ArcPlane| x - (x.dot(p.normal) - p.height) * p.normal;
    let corner = |v: usize, m_in: DVec3, m_out: DVec3| -> Option<DVec3> {
        let BoundaryLabel::Corner(k) = patch.labels[v] else { return None };
        let (a, b) = (&planes[(k + n - 1) % n], &planes[k]);
        // alternate projections converge to the nearest point of the intersection line; 60 rounds
        // suffice for the angles ≥ π/4 here (contraction cos²(π/4) = ½ per round).
        let mut x = 0.5 * (m_in + m_out);
        for _ in 0..60 {
            x = project(project(x, a), b);
        }
        Some(x)
    };
    conjugate.triangulated_dual(&patch.mesh, &corner)
}

//! Extrinsic quantities of a mesh immersed in ℝ³: face normals, vertex normals, oriented areas.

use glam::DVec3;

use crate::mesh::{FaceId, SurfaceMesh, VertexId};

/// The corner positions of face `f`.
pub fn face_points(mesh: &SurfaceMesh, positions: &[DVec3], f: FaceId) -> [DVec3; 3] {
    mesh.face(f).map(|v| positions[v])
}

/// Area vector ½ (p₁ − p₀) × (p₂ − p₀) of face `f` (length = area, direction = unit normal).
pub(crate) fn face_area_vector(mesh: &SurfaceMesh, positions: &[DVec3], f: FaceId) -> DVec3 {
    let [a, b, c] = face_points(mesh, positions, f);
    0.5 * (b - a).cross(c - a)
}

/// Unit normal of every face (zero for degenerate faces).
pub fn face_normals(mesh: &SurfaceMesh, positions: &[DVec3]) -> Vec<DVec3> {
    (0..mesh.face_count()).map(|f| face_area_vector(mesh, positions, f).normalize_or_zero()).collect()
}

/// Angle-weighted vertex normals: Σ θ_f N_f over the star, normalized. The weighting is
/// independent of how the star is triangulated, which is why it is the default normal here.
pub(crate) fn vertex_normals_angle_weighted(mesh: &SurfaceMesh, positions: &[DVec3]) -> Vec<DVec3> {
    let mut n = vec![DVec3::ZERO; mesh.vertex_count()];
    for f in 0..mesh.face_count() {
        let pts = face_points(mesh, positions, f);
        let nf = (pts[1] - pts[0]).cross(pts[2] - pts[0]).normalize_or_zero();
        for i in 0..3 {
            let e1 = pts[(i + 1) % 3] - pts[i];
            let e2 = pts[(i + 2) % 3] - pts[i];
            n[mesh.face(f)[i]] += e1.angle_between(e2) * nf;
        }
    }
    n.into_iter().map(DVec3::normalize_or_zero).collect()
}

/// Area-weighted vertex normals: Σ area_f N_f = ½ Σ (p₁−p₀)×(p₂−p₀) over the star, normalized.
/// This is the direction of the volume gradient (thesis §4.2).
pub fn vertex_normals_area_weighted(mesh: &SurfaceMesh, positions: &[DVec3]) -> Vec<DVec3> {
    let mut n = vec![DVec3::ZERO; mesh.vertex_count()];
    for f in 0..mesh.face_count() {
        let a = face_area_vector(mesh, positions, f);
        for v in mesh.face(f) {
            n[v] += a;
        }
    }
    n.into_iter().map(DVec3::normalize_or_zero).collect()
}

/// Centroid of the star of `v` (used by smoothing in the surface generators).
pub(crate) fn one_ring_centroid(mesh: &SurfaceMesh, positions: &[DVec3], v: VertexId) -> DVec3 {
    let mut sum = DVec3::ZERO;
    let mut count = 0.0;
    for h in mesh.outgoing(v) {
        sum += positions[mesh.head(h)];
        count += 1.0;
        if mesh.is_boundary_vertex(v) && mesh.rotate_ccw(h).is_none() {
            sum += positions[mesh.opposite_vertex(h)];
            count += 1.0;
        }
    }
    sum / count
}

//! Discrete rotation (Def. 161) and divergence (Def. 165) of piecewise constant fields, at
//! vertices (functions in S_h) and at edge midpoints (functions in S*_h).

use glam::DVec3;

use crate::geometry::face_area_vector;
use crate::mesh::{HalfedgeId, SurfaceMesh};

fn edge_vector(mesh: &SurfaceMesh, positions: &[DVec3], h: HalfedgeId) -> DVec3 {
    positions[mesh.head(h)] - positions[mesh.tail(h)]
}

/// Inward edge normal J c = N × c of half-edge `h` in its face (length |c|).
fn inward_normal(mesh: &SurfaceMesh, positions: &[DVec3], h: HalfedgeId) -> DVec3 {
    face_area_vector(mesh, positions, mesh.he_face(h)).normalize_or_zero().cross(edge_vector(mesh, positions, h))
}

/// Sums ½ Σ over the oriented boundary of star p of `term(half-edge)`: the link edges of every
/// face around p and, at a boundary vertex, the two boundary edges at p.
fn star_boundary_sum(mesh: &SurfaceMesh, term: impl Fn(HalfedgeId) -> f64) -> Vec<f64> {
    let mut out = vec![0.0; mesh.vertex_count()];
    for (v, slot) in out.iter_mut().enumerate() {
        let mut s = 0.0;
        let mut last = None;
        for h in mesh.outgoing(v) {
            s += term(mesh.next(h));
            last = Some(h);
        }
        if mesh.is_boundary_vertex(v) {
            s += term(mesh.vertex_halfedge(v)) + term(mesh.prev(last.expect("a vertex has a face")));
        }
        *slot = 0.5 * s;
    }
    out
}

/// rot_h v(p) = ½ ∮_{∂ star p} v (Def. 161).
pub fn rotation(mesh: &SurfaceMesh, positions: &[DVec3], v: &[DVec3]) -> Vec<f64> {
    star_boundary_sum(mesh, |h| v[mesh.he_face(h)].dot(edge_vector(mesh, positions, h)))
}

/// div_h v(p) = ½ ∫_{∂ star p} ⟨v, ν⟩ (Def. 165), ν = −J c the outer normal.
pub fn divergence(mesh: &SurfaceMesh, positions: &[DVec3], v: &[DVec3]) -> Vec<f64> {
    star_boundary_sum(mesh, |h| -v[mesh.he_face(h)].dot(inward_normal(mesh, positions, h)))
}

/// Sums over the boundary of the (one or two) faces of each edge, without the edge itself.
fn edge_star_sum(mesh: &SurfaceMesh, term: impl Fn(HalfedgeId) -> f64) -> Vec<f64> {
    (0..mesh.edge_count())
        .map(|e| {
            let h = mesh.edge_halfedge(e);
            let around = |h: HalfedgeId| term(mesh.next(h)) + term(mesh.prev(h));
            around(h) + mesh.twin(h).map_or(0.0, around)
        })
        .collect()
}

/// rot*_h v(m) = ∮_{∂ star c} v at each edge midpoint (Def. 161); 0 on boundary edges.
pub fn rotation_at_edges(mesh: &SurfaceMesh, positions: &[DVec3], v: &[DVec3]) -> Vec<f64> {
    // On a face ∮ over all three edges vanishes, so the two other edges carry −⟨v, c⟩.
    (0..mesh.edge_count())
        .map(|e| {
            let h = mesh.edge_halfedge(e);
            match mesh.twin(h) {
                Some(t) => {
                    -v[mesh.he_face(h)].dot(edge_vector(mesh, positions, h))
                        - v[mesh.he_face(t)].dot(edge_vector(mesh, positions, t))
                }
                None => 0.0,
            }
        })
        .collect()
}

/// div*_h v(m) = ∫_{∂ star c} ⟨v, ν⟩ at each edge midpoint (Def. 165).
pub fn divergence_at_edges(mesh: &SurfaceMesh, positions: &[DVec3], v: &[DVec3]) -> Vec<f64> {
    edge_star_sum(mesh, |h| -v[mesh.he_face(h)].dot(inward_normal(mesh, positions, h)))
}

//! Euclidean conjugation of discrete minimal surfaces (Thm 103, Def. 102): d id* = *d id, i.e. on
//! every triangle T the conjugate is the triangle rotated by J_T = n_T × · (90° in its own plane).
//!
//! Conforming → non-conforming: values at edge midpoints, m*_bc − m*_ab = J_T (c − a)/2 inside
//! T = (a, b, c). Around an interior vertex p the increments sum to ½ Σ_T n_T × (q_{i+1} − q_i),
//! the area gradient of the star = Σ_q w_pq (p − q) (Lemma 94), so closedness ⇔ balancing.
//! Non-conforming → conforming: values at vertices, v*_b − v*_a = J_T (B_T − A_T) from the corner
//! values of each triangle; closedness around a midpoint is flux continuity.

use std::collections::VecDeque;

use glam::DVec3;

use crate::error::{GeomError, Result};
use crate::mesh::SurfaceMesh;

/// The non-conforming conjugate M* of a conforming surface.
#[derive(Debug, Clone)]
pub struct NonConformingConjugate {
    /// Conjugate value at every edge midpoint.
    pub midpoints: Vec<DVec3>,
    /// Corner positions of every conjugate triangle (A* = m*_ab + m*_ca − m*_bc, …).
    pub corners: Vec<[DVec3; 3]>,
    /// Closedness defect |Σ increments| around every interior vertex (0 on the boundary).
    pub closedness: Vec<f64>,
    /// Largest disagreement of an integrated midpoint value along a non-tree path.
    pub integration_mismatch: f64,
}

/// The conforming conjugate of a non-conforming surface.
#[derive(Debug, Clone)]
pub struct ConformingConjugate {
    /// Conjugate vertex positions.
    pub positions: Vec<DVec3>,
    /// Largest disagreement of the two triangles' increments along an edge.
    pub integration_mismatch: f64,
}

fn unit_normal(a: DVec3, b: DVec3, c: DVec3, f: usize) -> Result<DVec3> {
    let n = (b - a).cross(c - a);
    let l = n.length();
    if !(l > 0.0 && l.is_finite()) {
        return Err(GeomError::ZeroAreaFace {
            face: f,
            lengths: [(b - a).length(), (c - b).length(), (a - c).length()],
        });
    }
    Ok(n / l)
}

/// id* of a conforming surface, integrated by breadth-first search over edges from edge 0.
pub fn conjugate_conforming(mesh: &SurfaceMesh, positions: &[DVec3]) -> Result<NonConformingConjugate> {
    let ne = mesh.edge_count();
    let normals: Vec<DVec3> = (0..mesh.face_count())
        .map(|f| {
            let [a, b, c] = mesh.face(f).map(|v| positions[v]);
            unit_normal(a, b, c, f)
        })
        .collect::<Result<_>>()?;
    // Increment from the midpoint of side i (half-edge 3f+i) to side i+1 of face f:
    // side i runs corner i → i+1, side i+1 runs i+1 → i+2; m_{i+1} − m_i = (p_{i+2} − p_i)/2.
    let increment = |f: usize, i: usize| {
        let t = mesh.face(f);
        normals[f].cross(positions[t[(i + 2) % 3]] - positions[t[i]]) * 0.5
    };
    let mut m: Vec<Option<DVec3>> = vec![None; ne];
    m[0] = Some(DVec3::ZERO);
    let mut queue = VecDeque::from([0usize]);
    while let Some(e) = queue.pop_front() {
        let me = m[e].unwrap_or(DVec3::ZERO);
        let h0 = mesh.edge_halfedge(e);
        for h in std::iter::once(h0).chain(mesh.twin(h0)) {
            let f = mesh.he_face(h);
            let i = mesh.he_corner(h);
            let next = mesh.he_edge(mesh.face_halfedge(f, (i + 1) % 3));
            let prev = mesh.he_edge(mesh.face_halfedge(f, (i + 2) % 3));
            for (target, value) in [(next, me + increment(f, i)), (prev, me - increment(f, (i + 2) % 3))] {
                if m[target].is_none() {
                    m[target] = Some(value);
                    queue.push_back(target);
                }
            }
        }
    }
    let midpoints = super::all_reached(m, "edge")?;
    let mut mismatch: f64 = 0.0;
    let mut corners = Vec::with_capacity(mesh.face_count());
    for f in 0..mesh.face_count() {
        let s = [0, 1, 2].map(|i| midpoints[mesh.he_edge(mesh.face_halfedge(f, i))]);
        for i in 0..3 {
            mismatch = mismatch.max((s[(i + 1) % 3] - s[i] - increment(f, i)).length());
        }
        // corner i is shared by sides i−1 and i: p_i = m_{i−1} + m_i − m_{i+1}.
        corners.push([0, 1, 2].map(|i| s[(i + 2) % 3] + s[i] - s[(i + 1) % 3]));
    }
    let closedness = (0..mesh.vertex_count())
        .map(|v| {
            if mesh.is_boundary_vertex(v) {
                return 0.0;
            }
            // Around v: in each face, from the side leaving v to the side arriving at v.
            mesh.outgoing(v)
                .map(|h| {
                    let f = mesh.he_face(h);
                    let i = mesh.he_corner(h);
                    -increment(f, (i + 2) % 3)
                })
                .fold(DVec3::ZERO, |a, b| a + b)
                .length()
        })
        .collect();
    Ok(NonConformingConjugate { midpoints, corners, closedness, integration_mismatch: mismatch })
}

/// Conjugate of a non-conforming surface given by its triangles' corners (connectivity `mesh`),
/// integrated over vertices by breadth-first search from vertex 0.
pub fn conjugate_nonconforming(mesh: &SurfaceMesh, corners: &[[DVec3; 3]]) -> Result<ConformingConjugate> {
    let normals: Vec<DVec3> =
        corners.iter().enumerate().map(|(f, c)| unit_normal(c[0], c[1], c[2], f)).collect::<Result<_>>()?;
    let increment = |h: usize| {
        let (f, i) = (mesh.he_face(h), mesh.he_corner(h));
        normals[f].cross(corners[f][(i + 1) % 3] - corners[f][i])
    };
    let nv = mesh.vertex_count();
    let mut x: Vec<Option<DVec3>> = vec![None; nv];
    x[0] = Some(DVec3::ZERO);
    let mut queue = VecDeque::from([0usize]);
    while let Some(v) = queue.pop_front() {
        let xv = x[v].unwrap_or(DVec3::ZERO);
        for h in mesh.outgoing(v) {
            let w = mesh.head(h);
            if x[w].is_none() {
                x[w] = Some(xv + increment(h));
                queue.push_back(w);
            }
            let back = mesh.prev(h); // arrives at v from its tail
            let u = mesh.tail(back);
            if x[u].is_none() {
                x[u] = Some(xv - increment(back));
                queue.push_back(u);
            }
        }
    }
    let positions = super::all_reached(x, "vertex")?;
    let mismatch = (0..mesh.halfedge_count())
        .map(|h| (positions[mesh.head(h)] - positions[mesh.tail(h)] - increment(h)).length())
        .fold(0.0, f64::max);
    Ok(ConformingConjugate { positions, integration_mismatch: mismatch })
}

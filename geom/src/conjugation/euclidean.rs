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

fn face_normals(mesh: &SurfaceMesh, positions: &[DVec3]) -> Result<Vec<DVec3>> {
    (0..mesh.face_count())
        .map(|f| {
            let [a, b, c] = mesh.face(f).map(|v| positions[v]);
            unit_normal(a, b, c, f)
        })
        .collect()
}

/// id* of a conforming surface, integrated by breadth-first search over edges from edge 0.
pub fn conjugate_conforming(mesh: &SurfaceMesh, positions: &[DVec3]) -> Result<NonConformingConjugate> {
    let normals = face_normals(mesh, positions)?;
    // Increment from the midpoint of side i (half-edge 3f+i) to side i+1 of face f:
    // side i runs corner i → i+1, side i+1 runs i+1 → i+2; m_{i+1} − m_i = (p_{i+2} − p_i)/2.
    let increment = |f: usize, i: usize| {
        let t = mesh.face(f);
        normals[f].cross(positions[t[(i + 2) % 3]] - positions[t[i]]) * 0.5
    };
    integrate_midpoints(mesh, &increment)
}

/// The conjugate F* of a discrete harmonic map F: `domain` → `image` (Alg. 104 step 2; Thm 71 per
/// coordinate): inside a domain triangle T the increment between side midpoints is
/// dF_T(J_T (p_{i+2} − p_i)/2), J_T the 90° rotation in the plane of the *domain* triangle and dF_T
/// the linear map of T onto its image. Around an interior vertex the increments sum to the
/// Dirichlet gradient Σ_q w_pq (F(p) − F(q)) with the domain's cot weights (the per-triangle
/// identity area_T ∇φ_p = ½ J_T(opposite side)), so F* is closed exactly where F is harmonic, and
/// around a boundary vertex they sum to ∂E_D/∂F(p). With `domain == image` this is id*
/// ([`conjugate_conforming`]).
pub fn conjugate_harmonic_map(mesh: &SurfaceMesh, domain: &[DVec3], image: &[DVec3]) -> Result<NonConformingConjugate> {
    if domain.len() != mesh.vertex_count() || image.len() != mesh.vertex_count() {
        return Err(GeomError::InvalidParameter {
            name: "image",
            value: format!("{} domain and {} image positions", domain.len(), image.len()),
            reason: format!("the mesh has {} vertices", mesh.vertex_count()),
        });
    }
    let normals = face_normals(mesh, domain)?;
    let increment = |f: usize, i: usize| {
        let t = mesh.face(f);
        let w = normals[f].cross(domain[t[(i + 2) % 3]] - domain[t[i]]) * 0.5;
        let (e1, e2) = (domain[t[1]] - domain[t[0]], domain[t[2]] - domain[t[0]]);
        let (g11, g12, g22) = (e1.dot(e1), e1.dot(e2), e2.dot(e2));
        let det = g11 * g22 - g12 * g12; // > 0: the domain triangle has positive area (checked above)
        let (r1, r2) = (w.dot(e1), w.dot(e2));
        let alpha = (g22 * r1 - g12 * r2) / det;
        let beta = (g11 * r2 - g12 * r1) / det;
        (image[t[1]] - image[t[0]]) * alpha + (image[t[2]] - image[t[0]]) * beta
    };
    integrate_midpoints(mesh, &increment)
}

/// Midpoint values from per-face increments `increment(f, i)` (side i → side i+1 of face f), by
/// breadth-first search from edge 0, with the corners, closedness and integration mismatch.
fn integrate_midpoints(
    mesh: &SurfaceMesh,
    increment: &dyn Fn(usize, usize) -> DVec3,
) -> Result<NonConformingConjugate> {
    let ne = mesh.edge_count();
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

//! Conjugation of a discrete harmonic map F: N → M ⊂ S³ (Def. 135, Lemma 136, Thm 137): one
//! conjugate point X*(T) ∈ ℝ³ per triangle, with
//!   X*(T_L) − X*(T_R) = w_pq · Im(P⁻¹Q)        (P = F(p), Q = F(q), w from the domain N)
//! across every interior directed edge p → q with T_L on its left, because
//! *dF(w₁) = −P⁻¹ cot α π_P(Q − P) on the mid-perpendiculars and Im(P⁻¹Q) = P⁻¹ π_P(Q − P)
//! (Lemma 134). Going around an interior vertex p the differences sum to P⁻¹ Σ w π_P(Q − P),
//! so the dual 1-form is closed exactly where the balancing condition (5.7) holds.
//! Boundary edges get conjugate points X*(m_pq) = X*(T) − ½ cot α_T Im(P⁻¹Q) (the
//! edge formula above closed off at the boundary edge's midpoint with the one triangle T it has).

use std::collections::VecDeque;

use glam::{DVec3, DVec4};

use crate::error::{GeomError, Result};
use crate::geometry::IntrinsicGeometry;
use crate::mesh::{SurfaceMesh, VertexId};
use crate::s3::{im, qconj, qmul};

/// The conjugate of a harmonic map into S³.
#[derive(Debug, Clone)]
pub struct SphericalConjugate {
    /// X*(T) per face.
    pub face_points: Vec<DVec3>,
    /// X*(m_e) for boundary edges (None for interior edges), indexed by edge.
    pub boundary_points: Vec<Option<DVec3>>,
    /// |Σ_{q ~ p} w_pq Im(P⁻¹Q)| at interior vertices (0 at boundary vertices): the closedness
    /// defect of the dual cell of p.
    pub closedness: Vec<f64>,
    /// max over interior edges of |X*(T_L) − X*(T_R) − w Im(P⁻¹Q)| after integrating along a
    /// spanning tree of the dual graph (0 for edges of the tree).
    pub integration_mismatch: f64,
}

/// The left-translated edge vector Im(P⁻¹Q).
fn lie_edge(p: DVec4, q: DVec4) -> DVec3 {
    im(qmul(qconj(p), q))
}

/// Integrates the dual 1-form of F (image positions on S³, weights from the domain) over the dual
/// graph by breadth-first search from face 0 (X*(T₀) = 0).
pub fn conjugate_s3(mesh: &SurfaceMesh, weights: &[f64], image: &[DVec4]) -> Result<SphericalConjugate> {
    if image.len() != mesh.vertex_count() || weights.len() != mesh.edge_count() {
        return Err(GeomError::InvalidParameter {
            name: "image/weights",
            value: format!("{} / {}", image.len(), weights.len()),
            reason: "need one image point per vertex and one weight per edge".into(),
        });
    }
    if let Some(v) = image.iter().position(|p| !p.is_finite()) {
        return Err(GeomError::NonFinite { what: "image positions", index: v });
    }
    let nf = mesh.face_count();
    let mut x: Vec<Option<DVec3>> = vec![None; nf];
    let step = |h: usize| weights[mesh.he_edge(h)] * lie_edge(image[mesh.tail(h)], image[mesh.head(h)]);
    x[0] = Some(DVec3::ZERO);
    let mut queue = VecDeque::from([0usize]);
    while let Some(f) = queue.pop_front() {
        let xf = x[f].unwrap_or(DVec3::ZERO);
        for i in 0..3 {
            let h = mesh.face_halfedge(f, i); // f is T_L of h
            if let Some(t) = mesh.twin(h) {
                let g = mesh.he_face(t);
                if x[g].is_none() {
                    x[g] = Some(xf - step(h));
                    queue.push_back(g);
                }
            }
        }
    }
    let face_points = super::all_reached(x, "face")?;
    let mut mismatch: f64 = 0.0;
    let mut boundary_points = vec![None; mesh.edge_count()];
    for h in 0..mesh.halfedge_count() {
        match mesh.twin(h) {
            Some(t) => {
                let d = face_points[mesh.he_face(h)] - face_points[mesh.he_face(t)] - step(h);
                mismatch = mismatch.max(d.length());
            }
            None => boundary_points[mesh.he_edge(h)] = Some(face_points[mesh.he_face(h)] - step(h)),
        }
    }
    let closedness = (0..mesh.vertex_count()).map(|v| vertex_closedness(mesh, weights, image, v)).collect();
    Ok(SphericalConjugate { face_points, boundary_points, closedness, integration_mismatch: mismatch })
}

fn vertex_closedness(mesh: &SurfaceMesh, weights: &[f64], image: &[DVec4], v: VertexId) -> f64 {
    if mesh.is_boundary_vertex(v) {
        return 0.0;
    }
    mesh.outgoing(v)
        .map(|h| weights[mesh.he_edge(h)] * lie_edge(image[v], image[mesh.head(h)]))
        .fold(DVec3::ZERO, |a, b| a + b)
        .length()
}

impl SphericalConjugate {
    /// The edge weights the conjugate realises, read back from its points: for the half-edge
    /// h = p → q of edge e with face T_L, w_e = ⟨X*(T_L) − X*(T_R), L⟩/|L|² with L = Im(P⁻¹Q), and
    /// X*(m_e) in place of X*(T_R) on a boundary edge (the defining relations of [`conjugate_s3`]).
    /// w_e < 0 (an obtuse domain angle, cot < 0) reverses the dual edge: on a boundary edge X*(m_e)
    /// then lies behind X*(T_L), a tooth of the conjugate rim; inside, the dual cell folds.
    pub fn realised_weights(&self, mesh: &SurfaceMesh, image: &[DVec4]) -> Vec<f64> {
        (0..mesh.edge_count())
            .map(|e| {
                let h = mesh.edge_halfedge(e);
                let other = match mesh.twin(h) {
                    Some(t) => self.face_points[mesh.he_face(t)],
                    None => self.boundary_points[e].unwrap_or(self.face_points[mesh.he_face(h)]),
                };
                let l = lie_edge(image[mesh.tail(h)], image[mesh.head(h)]);
                (self.face_points[mesh.he_face(h)] - other).dot(l) / l.length_squared()
            })
            .collect()
    }

    /// The dual cells triangulated with one centre vertex each (Remark 138), the centre at the
    /// mean of the cell's polygon. Vertices: the face points X*(T), then the boundary points
    /// X*(m_e), then the extra corner points, then one centre per primal vertex. Interior cells are
    /// closed fans over X*(T₀), …, X*(T_n). The cell of a boundary vertex v is the polygon m_out,
    /// X*(T₀), …, X*(T_n), m_in closed through `corner(v, m_in, m_out)` when that is `Some` (a
    /// corner point between two symmetry planes) and by the chord m_in → m_out otherwise, so the
    /// patch's boundary runs through the conjugate boundary points X*(m_e) (and the corner points)
    /// only: it lies in the symmetry planes exactly where Thm 141 (3) puts X*(m_e), and copies
    /// reflected in those planes share it vertex for vertex.
    pub fn triangulated_dual(
        &self,
        mesh: &SurfaceMesh,
        corner: &dyn Fn(VertexId, DVec3, DVec3) -> Option<DVec3>,
    ) -> (Vec<DVec3>, Vec<[usize; 3]>) {
        let mut positions = self.face_points.clone();
        let mut boundary_index = vec![usize::MAX; mesh.edge_count()];
        for (e, p) in self.boundary_points.iter().enumerate() {
            if let Some(p) = p {
                boundary_index[e] = positions.len();
                positions.push(*p);
            }
        }
        let cells: Vec<Vec<usize>> = (0..mesh.vertex_count())
            .map(|v| {
                let fan: Vec<usize> = mesh.outgoing(v).collect();
                let mut chain: Vec<usize> = fan.iter().map(|&h| mesh.he_face(h)).collect();
                if mesh.is_boundary_vertex(v) {
                    let last = *fan.last().unwrap_or(&fan[0]);
                    let (m_out, m_in) =
                        (boundary_index[mesh.he_edge(fan[0])], boundary_index[mesh.he_edge(mesh.prev(last))]);
                    chain.insert(0, m_out);
                    chain.push(m_in);
                    let k = corner(v, positions[m_in], positions[m_out]);
                    close_at_corner(&mut positions, &mut chain, k);
                }
                chain
            })
            .collect();
        let faces = fan_cells(&mut positions, &cells);
        (positions, faces)
    }

    /// X*(m_e) at the midpoint of every edge e: X*(T) − ½ cot α_T Im(P⁻¹Q) for the half-edge
    /// p → q of e in its face T, α_T the angle opposite e in T measured in the domain N (the
    /// 1-form of Def. 135 integrated from X*(T) along the mid-perpendicular of e, Lemma 136).
    /// Both faces of an interior edge give this point, since X*(T_L) − X*(T_R) = ½(cot α + cot β)
    /// Im(P⁻¹Q); on a boundary edge it is `boundary_points[e]`. `domain` must be the domain whose
    /// weights the conjugate was integrated with.
    pub fn edge_points(&self, mesh: &SurfaceMesh, domain: &[DVec4], image: &[DVec4]) -> Result<Vec<DVec3>> {
        let g = IntrinsicGeometry::from_positions(mesh, domain)?;
        Ok((0..mesh.edge_count())
            .map(|e| {
                let h = mesh.edge_halfedge(e);
                let step = 0.5 * g.opposite_cot(mesh, h) * lie_edge(image[mesh.tail(h)], image[mesh.head(h)]);
                self.face_points[mesh.he_face(h)] - step
            })
            .collect())
    }

    /// The conjugate drawn through its edge points X*(m_e) (`edge_points`): one medial triangle
    /// (X*(m_ab), X*(m_bc), X*(m_ca)) per domain triangle (a, b, c), and the polygon of the edge
    /// points around each domain vertex triangulated with a centre at its mean (Remark 138), a
    /// boundary vertex's polygon closed like [`Self::triangulated_dual`]'s cells (through
    /// `corner`, else by the chord m_in → m_out). The face points X*(T) are not vertices: in the
    /// Euclidean analogue X*(T) is the rotated circumcentre of T, outside T when T is obtuse,
    /// while X*(m_e) is the rotated edge midpoint, so this drawing does not fold where the dual
    /// graph does (a negative cot weight reverses a dual edge, not the edge points' order). The
    /// rim is the same polygon as the dual cells' (X*(m_e) and the corner points). Vertices: the
    /// edge points (indexed by edge), the corner points, then one centre per domain vertex.
    pub fn midpoint_surface(
        mesh: &SurfaceMesh,
        edge_points: &[DVec3],
        corner: &dyn Fn(VertexId, DVec3, DVec3) -> Option<DVec3>,
    ) -> (Vec<DVec3>, Vec<[usize; 3]>) {
        let mut positions = edge_points.to_vec();
        let mut faces: Vec<[usize; 3]> =
            (0..mesh.face_count()).map(|f| [0, 1, 2].map(|i| mesh.he_edge(mesh.face_halfedge(f, i)))).collect();
        let cells: Vec<Vec<usize>> = (0..mesh.vertex_count())
            .map(|v| {
                let fan: Vec<usize> = mesh.outgoing(v).collect();
                let mut chain: Vec<usize> = fan.iter().map(|&h| mesh.he_edge(h)).collect();
                if mesh.is_boundary_vertex(v) {
                    let (m_out, m_in) = (chain[0], mesh.he_edge(mesh.prev(*fan.last().unwrap_or(&fan[0]))));
                    chain.push(m_in);
                    let k = corner(v, positions[m_in], positions[m_out]);
                    close_at_corner(&mut positions, &mut chain, k);
                }
                chain
            })
            .collect();
        faces.extend(fan_cells(&mut positions, &cells));
        (positions, faces)
    }
}

/// Appends the corner point `k` (if any) to `positions` and to the cell `chain`.
fn close_at_corner(positions: &mut Vec<DVec3>, chain: &mut Vec<usize>, k: Option<DVec3>) {
    if let Some(k) = k {
        chain.push(positions.len());
        positions.push(k);
    }
}

/// Triangulates every closed polygon of `cells` (indices into `positions`) as a fan around a
/// centre vertex at the polygon's mean (Remark 138), appending the centres to `positions`.
fn fan_cells(positions: &mut Vec<DVec3>, cells: &[Vec<usize>]) -> Vec<[usize; 3]> {
    let mut faces = Vec::new();
    for chain in cells {
        let n = chain.len();
        let c = positions.len();
        positions.push(chain.iter().map(|&i| positions[i]).fold(DVec3::ZERO, |a, b| a + b) / n as f64);
        faces.extend((0..n).map(|i| [c, chain[i], chain[(i + 1) % n]]));
    }
    faces
}

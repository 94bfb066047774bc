//! Connectivity of an oriented manifold triangle mesh (thesis Def. 10: a simplicial surface whose
//! vertex stars are disks or half-disks), stored as implicit half-edges.
//!
//! Half-edge `h = 3·f + i` runs from corner `i` of face `f` to corner `i + 1 (mod 3)`; the face lies
//! to its left. `next`, `prev` and `face` are arithmetic; only `twin` and the edge index are stored.
//! Boundary edges have a single half-edge, whose twin is `None`. No geometry lives here: lengths,
//! angles and positions are layered on top (see [`crate::geometry`]).

use std::collections::HashMap;

use crate::error::{GeomError, Result};

/// Index of a vertex.
pub type VertexId = usize;
/// Index of a triangle.
pub type FaceId = usize;
/// Index of an undirected edge.
pub type EdgeId = usize;
/// Index of a half-edge, `3·face + corner`.
pub type HalfedgeId = usize;

const NONE: u32 = u32::MAX;

/// A validated, consistently oriented, manifold (possibly bounded) triangle mesh.
#[derive(Debug, Clone, PartialEq)]
pub struct SurfaceMesh {
    faces: Vec<[VertexId; 3]>,
    vertex_count: usize,
    he_twin: Vec<u32>,
    he_edge: Vec<u32>,
    edge_he: Vec<u32>,
    /// For interior vertices any outgoing half-edge; for boundary vertices the outgoing boundary
    /// half-edge, which starts the counter-clockwise fan.
    vertex_he: Vec<u32>,
}

impl SurfaceMesh {
    /// Builds and validates connectivity for `vertex_count` vertices and the given triangles.
    ///
    /// Errors: out-of-range indices, repeated corners, unreferenced vertices, edges with more than
    /// two faces, inconsistently oriented neighbours, and vertices whose star is not one fan.
    pub fn new(vertex_count: usize, faces: Vec<[VertexId; 3]>) -> Result<Self> {
        check_face_indices(vertex_count, &faces)?;
        let (he_twin, he_edge, edge_he) = link_halfedges(&faces)?;
        let mut mesh = SurfaceMesh { faces, vertex_count, he_twin, he_edge, edge_he, vertex_he: Vec::new() };
        mesh.vertex_he = mesh.pick_vertex_halfedges()?;
        mesh.check_vertex_fans()?;
        Ok(mesh)
    }

    /// Number of vertices `v`.
    pub fn vertex_count(&self) -> usize {
        self.vertex_count
    }
    /// Number of undirected edges `e`.
    pub fn edge_count(&self) -> usize {
        self.edge_he.len()
    }
    /// Number of triangles `f`.
    pub fn face_count(&self) -> usize {
        self.faces.len()
    }
    /// Number of half-edges (three per face).
    pub fn halfedge_count(&self) -> usize {
        3 * self.faces.len()
    }
    /// All triangles as vertex triples in counter-clockwise order.
    pub fn faces(&self) -> &[[VertexId; 3]] {
        &self.faces
    }
    /// The three vertices of face `f`.
    pub fn face(&self, f: FaceId) -> [VertexId; 3] {
        self.faces[f]
    }

    /// The face to the left of half-edge `h`.
    pub fn he_face(&self, h: HalfedgeId) -> FaceId {
        h / 3
    }
    /// Corner index (0, 1, 2) of the tail of `h` within its face.
    pub fn he_corner(&self, h: HalfedgeId) -> usize {
        h % 3
    }
    /// Next half-edge counter-clockwise in the same face.
    pub fn next(&self, h: HalfedgeId) -> HalfedgeId {
        3 * (h / 3) + (h % 3 + 1) % 3
    }
    /// Previous half-edge in the same face.
    pub fn prev(&self, h: HalfedgeId) -> HalfedgeId {
        3 * (h / 3) + (h % 3 + 2) % 3
    }
    /// The oppositely oriented half-edge of the neighbouring face, `None` on the boundary.
    pub fn twin(&self, h: HalfedgeId) -> Option<HalfedgeId> {
        let t = self.he_twin[h];
        (t != NONE).then_some(t as usize)
    }
    /// Tail vertex of `h`.
    pub fn tail(&self, h: HalfedgeId) -> VertexId {
        self.faces[h / 3][h % 3]
    }
    /// Head vertex of `h`.
    pub fn head(&self, h: HalfedgeId) -> VertexId {
        self.faces[h / 3][(h % 3 + 1) % 3]
    }
    /// The vertex of the face of `h` opposite to `h`.
    pub fn opposite_vertex(&self, h: HalfedgeId) -> VertexId {
        self.faces[h / 3][(h % 3 + 2) % 3]
    }
    /// Undirected edge of `h`.
    pub fn he_edge(&self, h: HalfedgeId) -> EdgeId {
        self.he_edge[h] as usize
    }
    /// A half-edge of edge `e`; for boundary edges the only one.
    pub fn edge_halfedge(&self, e: EdgeId) -> HalfedgeId {
        self.edge_he[e] as usize
    }
    /// The two end vertices of edge `e` (tail and head of [`Self::edge_halfedge`]).
    pub fn edge_vertices(&self, e: EdgeId) -> [VertexId; 2] {
        let h = self.edge_halfedge(e);
        [self.tail(h), self.head(h)]
    }
    /// Whether edge `e` has only one face.
    pub fn is_boundary_edge(&self, e: EdgeId) -> bool {
        self.twin(self.edge_halfedge(e)).is_none()
    }
    /// Half-edge of face `f` leaving corner `i`.
    pub fn face_halfedge(&self, f: FaceId, i: usize) -> HalfedgeId {
        3 * f + i
    }
    /// The first outgoing half-edge of `v` in counter-clockwise order (the boundary one, if any).
    pub fn vertex_halfedge(&self, v: VertexId) -> HalfedgeId {
        self.vertex_he[v] as usize
    }
    /// Whether `v` lies on the boundary.
    pub fn is_boundary_vertex(&self, v: VertexId) -> bool {
        self.twin(self.vertex_halfedge(v)).is_none()
    }

    /// Outgoing half-edges of `v` in counter-clockwise order. For a boundary vertex the first one
    /// is the boundary half-edge leaving `v` and the iteration ends at the last face of the fan;
    /// the incoming boundary half-edge is then `prev` of the last item.
    pub fn outgoing(&self, v: VertexId) -> Outgoing<'_> {
        let start = self.vertex_halfedge(v);
        Outgoing { mesh: self, start, current: Some(start) }
    }

    /// Counter-clockwise successor of outgoing half-edge `h` around its tail, if it exists.
    pub fn rotate_ccw(&self, h: HalfedgeId) -> Option<HalfedgeId> {
        self.twin(self.prev(h))
    }
    /// Clockwise predecessor of outgoing half-edge `h` around its tail, if it exists.
    pub fn rotate_cw(&self, h: HalfedgeId) -> Option<HalfedgeId> {
        self.twin(h).map(|t| self.next(t))
    }

    /// Number of faces incident to `v`.
    pub fn valence(&self, v: VertexId) -> usize {
        self.outgoing(v).count()
    }

    /// Chooses each vertex's first outgoing half-edge; two outgoing boundary half-edges mean two fans.
    fn pick_vertex_halfedges(&self) -> Result<Vec<u32>> {
        let mut vertex_he = vec![NONE; self.vertex_count];
        for h in 0..self.halfedge_count() {
            let v = self.tail(h);
            let is_boundary = self.he_twin[h] == NONE;
            if vertex_he[v] == NONE || is_boundary {
                if is_boundary && vertex_he[v] != NONE && self.he_twin[vertex_he[v] as usize] == NONE {
                    // Two outgoing boundary half-edges: two fans meet at v.
                    return Err(GeomError::NonManifoldVertex { vertex: v, faces: self.incident_face_count(v) });
                }
                vertex_he[v] = h as u32;
            }
        }
        if let Some(v) = vertex_he.iter().position(|&h| h == NONE) {
            return Err(GeomError::UnreferencedVertex { vertex: v });
        }
        Ok(vertex_he)
    }

    fn incident_face_count(&self, v: VertexId) -> usize {
        self.faces.iter().filter(|f| f.contains(&v)).count()
    }

    /// Each vertex star must be exactly one fan: the rotation must reach every incident face.
    fn check_vertex_fans(&self) -> Result<()> {
        let mut incident = vec![0usize; self.vertex_count];
        for f in &self.faces {
            for &v in f {
                incident[v] += 1;
            }
        }
        for v in 0..self.vertex_count {
            let fan = self.outgoing(v).take(incident[v] + 1).count();
            if fan != incident[v] {
                return Err(GeomError::NonManifoldVertex { vertex: v, faces: incident[v] });
            }
        }
        Ok(())
    }
}

/// Iterator over the outgoing half-edges of a vertex; see [`SurfaceMesh::outgoing`].
pub struct Outgoing<'a> {
    mesh: &'a SurfaceMesh,
    start: HalfedgeId,
    current: Option<HalfedgeId>,
}

impl Iterator for Outgoing<'_> {
    type Item = HalfedgeId;
    fn next(&mut self) -> Option<HalfedgeId> {
        let h = self.current?;
        self.current = self.mesh.rotate_ccw(h).filter(|&n| n != self.start);
        Some(h)
    }
}

fn check_face_indices(vertex_count: usize, faces: &[[VertexId; 3]]) -> Result<()> {
    for (f, tri) in faces.iter().enumerate() {
        for (i, &v) in tri.iter().enumerate() {
            if v >= vertex_count {
                return Err(GeomError::VertexOutOfRange { face: f, vertex: v, vertex_count });
            }
            if tri[(i + 1) % 3] == v {
                return Err(GeomError::DegenerateFace { face: f, vertex: v });
            }
        }
    }
    Ok(())
}

/// Pairs half-edges into twins and numbers undirected edges in order of first appearance.
fn link_halfedges(faces: &[[VertexId; 3]]) -> Result<(Vec<u32>, Vec<u32>, Vec<u32>)> {
    let n_he = 3 * faces.len();
    let mut directed: HashMap<(VertexId, VertexId), usize> = HashMap::with_capacity(n_he);
    for (f, tri) in faces.iter().enumerate() {
        for i in 0..3 {
            let key = (tri[i], tri[(i + 1) % 3]);
            if let Some(&other) = directed.get(&key) {
                return Err(duplicate_directed_edge(faces, key, other / 3, f));
            }
            directed.insert(key, 3 * f + i);
        }
    }
    let mut he_twin = vec![NONE; n_he];
    let mut he_edge = vec![NONE; n_he];
    let mut edge_he = Vec::with_capacity(n_he / 2 + 1);
    for (f, tri) in faces.iter().enumerate() {
        for i in 0..3 {
            let h = 3 * f + i;
            if he_edge[h] != NONE {
                continue;
            }
            let e = edge_he.len() as u32;
            he_edge[h] = e;
            edge_he.push(h as u32);
            if let Some(&t) = directed.get(&(tri[(i + 1) % 3], tri[i])) {
                he_twin[h] = t as u32;
                he_twin[t] = h as u32;
                he_edge[t] = e;
            }
        }
    }
    Ok((he_twin, he_edge, edge_he))
}

/// Classifies a directed edge used twice: a third face on the edge makes it non-manifold,
/// otherwise two neighbours disagree on orientation.
fn duplicate_directed_edge(faces: &[[VertexId; 3]], (a, b): (VertexId, VertexId), f0: FaceId, f1: FaceId) -> GeomError {
    let on_edge = faces.iter().filter(|t| t.contains(&a) && t.contains(&b)).count();
    if on_edge > 2 {
        GeomError::NonManifoldEdge { a, b, faces: on_edge }
    } else {
        GeomError::InconsistentOrientation { a, b, f0, f1 }
    }
}

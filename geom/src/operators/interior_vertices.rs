//! Numbering of the free vertices of a permissible variation (thesis Def. 79: v_p = 0 on the
//! boundary): interior vertex p gets index k and the unknowns 3k, 3k+1, 3k+2 (x, y, z of v_p).

use crate::mesh::{SurfaceMesh, VertexId};

/// Map between mesh vertices and the interior (free) vertices, in increasing vertex order.
#[derive(Debug, Clone, PartialEq)]
pub struct InteriorVertices {
    /// `index[v]` = position of v among the interior vertices, `None` for boundary vertices.
    pub index: Vec<Option<usize>>,
    /// The interior vertices in increasing order.
    pub vertices: Vec<VertexId>,
}

impl InteriorVertices {
    /// All non-boundary vertices of `mesh` (every vertex of a closed mesh).
    pub fn of(mesh: &SurfaceMesh) -> Self {
        let mut index = vec![None; mesh.vertex_count()];
        let mut vertices = Vec::new();
        for (v, slot) in index.iter_mut().enumerate() {
            if !mesh.is_boundary_vertex(v) {
                *slot = Some(vertices.len());
                vertices.push(v);
            }
        }
        InteriorVertices { index, vertices }
    }
    /// Number of interior vertices n (the operators are 3n × 3n).
    pub fn len(&self) -> usize {
        self.vertices.len()
    }
    /// Whether there is no interior vertex.
    pub fn is_empty(&self) -> bool {
        self.vertices.is_empty()
    }
}

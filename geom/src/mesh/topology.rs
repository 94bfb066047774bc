//! Combinatorial invariants of a triangle mesh (thesis §1.2, eqs. 1.1–1.4).

use super::connectivity::{HalfedgeId, SurfaceMesh, VertexId};

impl SurfaceMesh {
    /// Euler characteristic χ = v − e + f (eq. 1.1).
    pub fn euler_characteristic(&self) -> i64 {
        self.vertex_count() as i64 - self.edge_count() as i64 + self.face_count() as i64
    }

    /// Boundary loops, each as the vertex sequence along the boundary with the surface on the left,
    /// starting at the loop's smallest boundary half-edge. Loops are ordered by that half-edge.
    pub fn boundary_loops(&self) -> Vec<Vec<VertexId>> {
        let mut seen = vec![false; self.halfedge_count()];
        let mut loops = Vec::new();
        for h in 0..self.halfedge_count() {
            if self.twin(h).is_some() || seen[h] {
                continue;
            }
            loops.push(self.walk_boundary(h, &mut seen));
        }
        loops
    }

    fn walk_boundary(&self, start: HalfedgeId, seen: &mut [bool]) -> Vec<VertexId> {
        let mut lp = Vec::new();
        let mut h = start;
        loop {
            seen[h] = true;
            lp.push(self.tail(h));
            // The outgoing boundary half-edge of the head continues the loop.
            h = self.vertex_halfedge(self.head(h));
            if h == start {
                return lp;
            }
        }
    }

    /// Number of boundary components b.
    pub fn boundary_component_count(&self) -> usize {
        self.boundary_loops().len()
    }

    /// Connected component label (0, 1, …, in order of the smallest vertex) of every vertex.
    /// Vertex stars are single fans, so connectivity through vertices and through edges agree.
    pub fn vertex_components(&self) -> Vec<usize> {
        let mut label = vec![usize::MAX; self.vertex_count()];
        let mut count = 0;
        let mut stack = Vec::new();
        for seed in 0..self.vertex_count() {
            if label[seed] != usize::MAX {
                continue;
            }
            label[seed] = count;
            stack.push(seed);
            while let Some(v) = stack.pop() {
                for h in self.outgoing(v) {
                    for q in [self.head(h), self.opposite_vertex(h)] {
                        if label[q] == usize::MAX {
                            label[q] = count;
                            stack.push(q);
                        }
                    }
                }
            }
            count += 1;
        }
        label
    }

    /// Number of connected components.
    pub fn connected_component_count(&self) -> usize {
        self.vertex_components().into_iter().max().map_or(0, |m| m + 1)
    }

    /// Genus of a connected oriented surface from 2 − 2g − χ = b (eq. 1.4), i.e. the genus of its
    /// closed companion. For c components the sum of the genera is returned: Σ(2 − 2gᵢ) = χ + b.
    pub fn genus(&self) -> i64 {
        let c = self.connected_component_count() as i64;
        (2 * c - self.euler_characteristic() - self.boundary_component_count() as i64) / 2
    }
}

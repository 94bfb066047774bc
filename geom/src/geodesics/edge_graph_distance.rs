//! Combinatorial distance circles (thesis Fig. 2.1, left; Dijkstra [33]): the shortest-path
//! distance from a vertex in the edge graph of the surface, each edge weighted by its length.
//!
//! d(source) = 0 and d(w) = min over edges (v, w) of d(v) + ℓ(v, w), found by Dijkstra's
//! algorithm with a binary heap (O(E log V)). Ties in the heap are broken by vertex index, so the
//! result does not depend on anything but the mesh. Unlike the straightest-geodesic distance
//! circles (§2.5.1) these circles follow the edges: on a flat grid with diagonals the circle of
//! radius r is a hexagon, not a circle (for spacing h and displacement (a, b)·h with the diagonals
//! along (1, 1): d = h(√2 min(|a|, |b|) + ||a| − |b||) if ab ≥ 0, else h(|a| + |b|)).

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use super::FaceCharts;
use crate::error::{GeomError, Result};
use crate::mesh::VertexId;

/// Heap key: a distance ordered as a total order (distances are finite and ≥ 0).
struct Key(f64, VertexId);
impl PartialEq for Key {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other).is_eq()
    }
}
impl Eq for Key {}
impl PartialOrd for Key {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Key {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&other.0).then(self.1.cmp(&other.1))
    }
}

/// Edge-graph distances from `source` to every vertex (Dijkstra; +∞ for vertices in another
/// component).
pub fn edge_graph_distances(s: &FaceCharts, source: VertexId) -> Result<Vec<f64>> {
    let n = s.mesh.vertex_count();
    if source >= n {
        return Err(GeomError::InvalidParameter {
            name: "source",
            value: source.to_string(),
            reason: format!("vertex index out of range (the mesh has {n} vertices)"),
        });
    }
    let mut neighbours: Vec<Vec<(VertexId, f64)>> = vec![Vec::new(); n];
    for e in 0..s.mesh.edge_count() {
        let [a, b] = s.mesh.edge_vertices(e);
        let l = s.geometry.edge_lengths[e];
        neighbours[a].push((b, l));
        neighbours[b].push((a, l));
    }
    let mut dist = vec![f64::INFINITY; n];
    dist[source] = 0.0;
    let mut heap = BinaryHeap::from([Reverse(Key(0.0, source))]);
    while let Some(Reverse(Key(d, v))) = heap.pop() {
        if d > dist[v] {
            continue;
        }
        for &(w, l) in &neighbours[v] {
            if d + l < dist[w] {
                dist[w] = d + l;
                heap.push(Reverse(Key(d + l, w)));
            }
        }
    }
    Ok(dist)
}

//! Rivara bisection with refinement edges (Alg. 177) and the triangle hierarchy of §8.2.
//!
//! A triangle {i, j, k} is refined at the edge opposite its first vertex: a vertex l is inserted
//! on edge (j, k) and the children are {l, k, i} and {l, i, j} (Fig. 8.5), so each child's
//! refinement edge is again opposite its first vertex (the newest vertex). Root triangles get
//! their longest edge as refinement edge, which is Rivara's "bisect at the longest edge".

use std::collections::HashMap;

use glam::DVec3;

use crate::error::{GeomError, Result};
use crate::mesh::Surface;
use crate::mesh::VertexId;

/// Index of a triangle (root or descendant) of a hierarchy.
pub type NodeId = usize;

#[derive(Debug, Clone, PartialEq)]
struct Node {
    vertices: [VertexId; 3],
    parent: Option<NodeId>,
    children: Option<[NodeId; 2]>,
}

/// A forest of bisection trees over a conforming root triangulation; the leaves form the current
/// triangulation.
#[derive(Debug, Clone, PartialEq)]
pub struct TriangleHierarchy {
    /// Global vertex array (the geometric realization).
    pub positions: Vec<DVec3>,
    nodes: Vec<Node>,
    roots: usize,
    /// Vertex inserted on each bisected edge (key: sorted vertex pair).
    midpoints: HashMap<(VertexId, VertexId), VertexId>,
}

fn edge_key(a: VertexId, b: VertexId) -> (VertexId, VertexId) {
    (a.min(b), a.max(b))
}

/// Barycentric coordinates in the parent of a point with coordinates `b` in child `which`
/// (0 = {l, k, i}, 1 = {l, i, j}) of the parent {i, j, k}, l = (j + k)/2 — eq. 8.1. (The thesis
/// prints these two maps with the children in the opposite order: its f₁ belongs to {l, i, j}.)
pub fn level_map(which: usize, b: [f64; 3]) -> [f64; 3] {
    if which == 0 {
        [b[2], 0.5 * b[0], 0.5 * b[0] + b[1]]
    } else {
        [b[1], 0.5 * b[0] + b[2], 0.5 * b[0]]
    }
}

impl TriangleHierarchy {
    /// Root triangles from a surface, each marked at its longest edge (ties: the first).
    pub fn from_surface(s: &Surface) -> Self {
        let faces = s.mesh.faces().iter().map(|&t| rotate_to_longest(t, &s.positions)).collect::<Vec<_>>();
        Self::from_marked_roots(s.positions.clone(), &faces)
    }

    /// Root triangles exactly as given: the refinement edge of each is opposite its first vertex
    /// (Condition 178.2: hierarchies to be interpolated must share this marking).
    pub fn from_marked_roots(positions: Vec<DVec3>, faces: &[[VertexId; 3]]) -> Self {
        let nodes = faces.iter().map(|&vertices| Node { vertices, parent: None, children: None }).collect::<Vec<_>>();
        TriangleHierarchy { positions, roots: nodes.len(), nodes, midpoints: HashMap::new() }
    }

    /// Number of root triangles.
    pub fn root_count(&self) -> usize {
        self.roots
    }
    /// Number of nodes (all levels).
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }
    /// Vertices of a node, first vertex opposite its refinement edge.
    pub fn vertices(&self, n: NodeId) -> [VertexId; 3] {
        self.nodes[n].vertices
    }
    /// Children of a node, if refined.
    pub fn children(&self, n: NodeId) -> Option<[NodeId; 2]> {
        self.nodes[n].children
    }
    /// Parent of a node (None for roots).
    pub fn parent(&self, n: NodeId) -> Option<NodeId> {
        self.nodes[n].parent
    }
    /// The vertex inserted on edge (a, b), if that edge was bisected.
    pub fn midpoint(&self, a: VertexId, b: VertexId) -> Option<VertexId> {
        self.midpoints.get(&edge_key(a, b)).copied()
    }

    /// Leaf triangles in depth-first order of the roots (deterministic).
    pub fn leaves(&self) -> Vec<NodeId> {
        let mut out = Vec::new();
        let mut stack: Vec<NodeId> = (0..self.roots).rev().collect();
        while let Some(n) = stack.pop() {
            match self.nodes[n].children {
                Some([a, b]) => {
                    stack.push(b);
                    stack.push(a);
                }
                None => out.push(n),
            }
        }
        out
    }

    /// Whether no leaf has a hanging vertex on one of its edges.
    pub fn is_conforming(&self) -> bool {
        self.leaves().iter().all(|&n| self.hanging_edge(n).is_none())
    }

    fn hanging_edge(&self, n: NodeId) -> Option<(VertexId, VertexId)> {
        let [a, b, c] = self.nodes[n].vertices;
        [(a, b), (b, c), (c, a)].into_iter().find(|&(x, y)| self.midpoints.contains_key(&edge_key(x, y)))
    }

    /// Bisects leaf `n` at its refinement edge; the new vertex (if the edge is bisected for the
    /// first time) is placed at `place(p_j, p_k)`.
    pub(super) fn bisect(&mut self, n: NodeId, place: &mut dyn FnMut(DVec3, DVec3) -> DVec3) {
        let [i, j, k] = self.nodes[n].vertices;
        let l = match self.midpoints.get(&edge_key(j, k)) {
            Some(&l) => l,
            None => {
                self.positions.push(place(self.positions[j], self.positions[k]));
                let l = self.positions.len() - 1;
                self.midpoints.insert(edge_key(j, k), l);
                l
            }
        };
        let first = self.nodes.len();
        self.nodes.push(Node { vertices: [l, k, i], parent: Some(n), children: None });
        self.nodes.push(Node { vertices: [l, i, j], parent: Some(n), children: None });
        self.nodes[n].children = Some([first, first + 1]);
    }

    /// Alg. 177: bisects the marked leaves, then keeps bisecting non-conforming leaves until the
    /// leaf triangulation is conforming. Non-leaf marks are ignored.
    pub fn refine(&mut self, marked: &[NodeId], place: &mut dyn FnMut(DVec3, DVec3) -> DVec3) -> Result<()> {
        if let Some(&bad) = marked.iter().find(|&&n| n >= self.nodes.len()) {
            return Err(GeomError::InvalidParameter {
                name: "marked",
                value: bad.to_string(),
                reason: format!("the hierarchy has {} nodes", self.nodes.len()),
            });
        }
        let mut work: Vec<NodeId> = marked.iter().copied().filter(|&n| self.nodes[n].children.is_none()).collect();
        while !work.is_empty() {
            for n in std::mem::take(&mut work) {
                if self.nodes[n].children.is_none() {
                    self.bisect(n, place);
                }
            }
            // Leaves with a hanging vertex: a conforming closure needs them refined too.
            work = self.leaves().into_iter().filter(|&n| self.hanging_edge(n).is_some()).collect();
        }
        Ok(())
    }

    /// Refines every leaf once (then closes conformingly).
    pub fn refine_uniformly(&mut self, place: &mut dyn FnMut(DVec3, DVec3) -> DVec3) -> Result<()> {
        let leaves = self.leaves();
        self.refine(&leaves, place)
    }

    /// The leaf triangulation as a validated surface (all hierarchy vertices are kept, so vertex
    /// ids agree with the hierarchy's).
    pub fn leaf_surface(&self) -> Result<Surface> {
        let faces = self.leaves().into_iter().map(|n| self.nodes[n].vertices).collect();
        Surface::new(self.positions.clone(), faces)
    }

    /// Path from the root to `n`: the root and the child indices (0 or 1) taken.
    pub fn path(&self, mut n: NodeId) -> (NodeId, Vec<usize>) {
        let mut steps = Vec::new();
        while let Some(p) = self.nodes[n].parent {
            steps.push(usize::from(self.nodes[p].children.expect("a parent has children")[1] == n));
            n = p;
        }
        steps.reverse();
        (n, steps)
    }

    /// Barycentric coordinates in its root of a point with coordinates `b` in node `n`: the
    /// composition of level maps f⁽ⁿ⁻¹⁾ of §8.2.
    pub fn barycentric_in_root(&self, n: NodeId, b: [f64; 3]) -> (NodeId, [f64; 3]) {
        let (root, steps) = self.path(n);
        (root, steps.iter().rev().fold(b, |acc, &w| level_map(w, acc)))
    }
}

fn rotate_to_longest(t: [VertexId; 3], p: &[DVec3]) -> [VertexId; 3] {
    // Edge opposite corner i is (i+1, i+2); pick the longest, keep the cyclic (orientation) order.
    let len = |i: usize| p[t[(i + 1) % 3]].distance_squared(p[t[(i + 2) % 3]]);
    let first = (0..3).fold(0, |best, i| if len(i) > len(best) { i } else { best });
    [t[first], t[(first + 1) % 3], t[(first + 2) % 3]]
}

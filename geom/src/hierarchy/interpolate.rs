//! Interpolation between hierarchies that satisfy the interpolation constraints (Condition 178):
//! H(b) = Σᵢ bᵢ Hᵢ on the union of their bisection trees (Thm 179, Thm 180, eq. 8.3).
//!
//! Where Hᵢ is coarser than the union, a union vertex is located topologically inside a leaf L of
//! Hᵢ by composing level maps (eq. 8.1) and placed at the barycentric combination of L's
//! geometric vertices; so the union at weights eᵢ has exactly the shape of Hᵢ.

use glam::DVec3;

use super::rivara::{NodeId, TriangleHierarchy};
use crate::error::{GeomError, Result};

type Mat3 = [[f64; 3]; 3];

const IDENTITY: Mat3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// Level maps of eq. 8.1 as matrices: child barycentric coordinates → parent coordinates.
const LEVEL: [Mat3; 2] =
    [[[0.0, 0.0, 1.0], [0.5, 0.0, 0.0], [0.5, 1.0, 0.0]], [[0.0, 1.0, 0.0], [0.5, 0.0, 1.0], [0.5, 0.0, 0.0]]];

fn mul(a: &Mat3, b: &Mat3) -> Mat3 {
    let mut c = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            c[i][j] = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    c
}

fn apply(a: &Mat3, b: [f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|i| (0..3).map(|k| a[i][k] * b[k]).sum())
}

/// Where a union node sits in one key hierarchy.
#[derive(Clone, Copy)]
enum Located {
    /// The same topological triangle exists in the key hierarchy.
    Exact(NodeId),
    /// Inside a leaf of the key hierarchy; the matrix maps union-node coordinates to the leaf's.
    Inside(NodeId, Mat3),
}

/// Bernstein weights B_{i,n}(t), i = 0..=n (§8.4, higher-order interpolation in time).
pub fn bernstein_weights(n: usize, t: f64) -> Vec<f64> {
    let binom = |k: usize| (0..k).fold(1.0, |acc, j| acc * (n - j) as f64 / (j + 1) as f64);
    (0..=n).map(|i| binom(i) * t.powi(i as i32) * (1.0 - t).powi((n - i) as i32)).collect()
}

/// Thm 180: the interpolated hierarchy Σ bᵢ Hᵢ over the union of the hierarchies. All key
/// hierarchies must have the same marked root triangles (Condition 178.1–2).
pub fn interpolate(keys: &[&TriangleHierarchy], weights: &[f64]) -> Result<TriangleHierarchy> {
    check_compatible(keys, weights)?;
    let first = keys[0];
    let root_faces: Vec<[usize; 3]> = (0..first.root_count()).map(|r| first.vertices(r)).collect();
    let root_vertex_count = root_faces.iter().flatten().max().map_or(0, |m| m + 1);
    let blend = |pick: &dyn Fn(&TriangleHierarchy, usize) -> DVec3| {
        keys.iter().zip(weights).enumerate().map(|(i, (h, w))| *w * pick(h, i)).sum::<DVec3>()
    };
    let positions = (0..root_vertex_count).map(|v| blend(&|h, _| h.positions[v])).collect();
    let mut union = TriangleHierarchy::from_marked_roots(positions, &root_faces);
    for root in 0..first.root_count() {
        let mut stack = vec![(root, vec![Located::Exact(root); keys.len()])];
        while let Some((node, located)) = stack.pop() {
            let refined =
                located.iter().zip(keys).any(|(l, h)| matches!(l, Located::Exact(n) if h.children(*n).is_some()));
            if !refined {
                continue;
            }
            let before = union.positions.len();
            union.bisect(node, &mut |_, _| DVec3::ZERO);
            let [c0, c1] = union.children(node).expect("just bisected");
            if union.positions.len() > before {
                let l = union.positions.len() - 1;
                union.positions[l] = blend(&|h, i| new_vertex_position(h, located[i]));
            }
            for (which, child) in [c0, c1].into_iter().enumerate() {
                let next = located.iter().zip(keys).map(|(&l, h)| descend(h, l, which)).collect();
                stack.push((child, next));
            }
        }
    }
    Ok(union)
}

/// Position in key hierarchy `h` of the vertex that bisects the refinement edge of a union node
/// located at `l`: barycentric (0, ½, ½) in that node.
fn new_vertex_position(h: &TriangleHierarchy, l: Located) -> DVec3 {
    let (leaf, map) = match l {
        Located::Exact(n) => match h.children(n) {
            Some([c0, _]) => return h.positions[h.vertices(c0)[0]],
            None => (n, IDENTITY),
        },
        Located::Inside(leaf, map) => (leaf, map),
    };
    let b = apply(&map, [0.0, 0.5, 0.5]);
    let v = h.vertices(leaf);
    (0..3).map(|k| b[k] * h.positions[v[k]]).sum()
}

fn descend(h: &TriangleHierarchy, l: Located, which: usize) -> Located {
    match l {
        Located::Exact(n) => match h.children(n) {
            Some(c) => Located::Exact(c[which]),
            None => Located::Inside(n, LEVEL[which]),
        },
        Located::Inside(leaf, map) => Located::Inside(leaf, mul(&map, &LEVEL[which])),
    }
}

fn check_compatible(keys: &[&TriangleHierarchy], weights: &[f64]) -> Result<()> {
    let bad =
        |reason: String| GeomError::InvalidParameter { name: "hierarchies", value: keys.len().to_string(), reason };
    if keys.is_empty() || keys.len() != weights.len() {
        return Err(bad(format!(
            "need one weight per hierarchy ({} hierarchies, {} weights)",
            keys.len(),
            weights.len()
        )));
    }
    if let Some(w) = weights.iter().find(|w| !w.is_finite()) {
        return Err(GeomError::NonFinite {
            what: "interpolation weights",
            index: weights.iter().position(|x| x == w).unwrap_or(0),
        });
    }
    let first = keys[0];
    for (i, h) in keys.iter().enumerate().skip(1) {
        if h.root_count() != first.root_count() || (0..first.root_count()).any(|r| h.vertices(r) != first.vertices(r)) {
            return Err(bad(format!(
                "hierarchy {i} has other root triangles or refinement edges than hierarchy 0 (Condition 178.1–2)"
            )));
        }
    }
    Ok(())
}

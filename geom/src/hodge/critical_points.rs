//! Critical points of piecewise linear potentials (§7.5): the singularities of the rotation-free
//! part are the critical points of u (sources, sinks), those of the divergence-free part the
//! critical points of w (centres of rotation), and saddles of either.
//!
//! A vertex p is classified by the number 2k of sign changes of f(q) − f(p) along its link
//! (Banchoff's PL Morse theory): k = 0 is an extremum (index +1), k = 1 a regular point, k ≥ 2 a
//! saddle of index 1 − k. Ties are broken by vertex index (a symbolic perturbation), so every
//! function is generic and on a closed surface the indices sum to χ (Poincaré–Hopf).

use crate::mesh::{SurfaceMesh, VertexId};

/// Type of a critical vertex.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CriticalKind {
    /// All neighbours higher.
    Minimum,
    /// All neighbours lower.
    Maximum,
    /// 2k ≥ 4 sign changes; index 1 − k.
    Saddle,
}

/// A critical vertex of a PL function.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CriticalPoint {
    /// The vertex.
    pub vertex: VertexId,
    /// Its type.
    pub kind: CriticalKind,
    /// Poincaré–Hopf index (+1 for extrema, 1 − k for saddles).
    pub index: i32,
}

/// Critical interior vertices of `f`, in vertex order. Boundary vertices are not classified.
pub fn critical_points(mesh: &SurfaceMesh, f: &[f64]) -> Vec<CriticalPoint> {
    let above = |q: VertexId, p: VertexId| f[q] > f[p] || (f[q] == f[p] && q > p);
    (0..mesh.vertex_count())
        .filter(|&p| !mesh.is_boundary_vertex(p))
        .filter_map(|p| {
            let signs: Vec<bool> = mesh.outgoing(p).map(|h| above(mesh.head(h), p)).collect();
            let changes = (0..signs.len()).filter(|&i| signs[i] != signs[(i + 1) % signs.len()]).count();
            let k = changes as i32 / 2;
            match k {
                0 if signs[0] => Some(CriticalPoint { vertex: p, kind: CriticalKind::Minimum, index: 1 }),
                0 => Some(CriticalPoint { vertex: p, kind: CriticalKind::Maximum, index: 1 }),
                1 => None,
                _ => Some(CriticalPoint { vertex: p, kind: CriticalKind::Saddle, index: 1 - k }),
            }
        })
        .collect()
}

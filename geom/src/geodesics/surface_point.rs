//! Points of a polyhedral surface: a vertex, a point on an edge, or a point inside a face
//! (thesis Def. 17/18: vertices carry the curvature; face and edge points are Euclidean, θ = 2π).

use std::f64::consts::TAU;

use glam::{DVec2, DVec3};

use super::FaceCharts;
use crate::error::{GeomError, Result};
use crate::mesh::{FaceId, HalfedgeId, VertexId};

/// A point of a polyhedral surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SurfacePoint {
    /// A mesh vertex.
    Vertex(VertexId),
    /// The point tail + t·(head − tail) of half-edge `halfedge`, 0 < t < 1.
    Edge {
        /// Half-edge (either of the two of the edge).
        halfedge: HalfedgeId,
        /// Parameter from the tail.
        t: f64,
    },
    /// A point of face `face` with barycentric coordinates (summing to 1) w.r.t. its corners.
    Face {
        /// Face.
        face: FaceId,
        /// Barycentric coordinates.
        bary: [f64; 3],
    },
}

impl SurfacePoint {
    /// Checks indices and coordinates against the surface (typed error on bad input).
    pub fn validate(&self, s: &FaceCharts) -> Result<()> {
        let bad = |name: &'static str, value: String, reason: &str| {
            Err(GeomError::InvalidParameter { name, value, reason: reason.to_string() })
        };
        match *self {
            SurfacePoint::Vertex(v) if v >= s.mesh.vertex_count() => {
                bad("vertex", v.to_string(), "vertex index out of range")
            }
            SurfacePoint::Edge { halfedge, t } => {
                if halfedge >= s.mesh.halfedge_count() {
                    bad("halfedge", halfedge.to_string(), "half-edge index out of range")
                } else if !(t.is_finite() && (0.0..=1.0).contains(&t)) {
                    bad("t", t.to_string(), "edge parameter must lie in [0, 1]")
                } else {
                    Ok(())
                }
            }
            SurfacePoint::Face { face, bary } => {
                if face >= s.mesh.face_count() {
                    bad("face", face.to_string(), "face index out of range")
                } else if bary.iter().any(|b| !b.is_finite() || *b < -1e-12)
                    || (bary.iter().sum::<f64>() - 1.0).abs() > 1e-9
                {
                    bad("bary", format!("{bary:?}"), "barycentric coordinates must be ≥ 0 and sum to 1")
                } else {
                    Ok(())
                }
            }
            _ => Ok(()),
        }
    }

    /// Total angle θ at the point: θ(v) at vertices, 2π elsewhere (Def. 17).
    pub fn total_angle(&self, s: &FaceCharts) -> f64 {
        match *self {
            SurfacePoint::Vertex(v) => s.total_angle(v),
            _ => TAU,
        }
    }

    /// The point in ℝ³.
    pub fn ambient(&self, s: &FaceCharts) -> DVec3 {
        match *self {
            SurfacePoint::Vertex(v) => s.positions[v],
            SurfacePoint::Edge { halfedge, t } => {
                let (a, b) = (s.mesh.tail(halfedge), s.mesh.head(halfedge));
                s.positions[a].lerp(s.positions[b], t)
            }
            SurfacePoint::Face { face, bary } => {
                let [a, b, c] = s.mesh.face(face).map(|v| s.positions[v]);
                bary[0] * a + bary[1] * b + bary[2] * c
            }
        }
    }

    /// A face containing the point and the point's coordinates in that face's chart.
    pub fn in_some_face(&self, s: &FaceCharts) -> (FaceId, DVec2) {
        match *self {
            SurfacePoint::Vertex(v) => {
                let h = s.mesh.vertex_halfedge(v);
                (s.mesh.he_face(h), s.chart(s.mesh.he_face(h))[s.mesh.he_corner(h)])
            }
            SurfacePoint::Edge { halfedge, t } => {
                let (f, i) = (s.mesh.he_face(halfedge), s.mesh.he_corner(halfedge));
                let c = s.chart(f);
                (f, c[i].lerp(c[(i + 1) % 3], t))
            }
            SurfacePoint::Face { face, bary } => (face, s.chart_point(face, bary)),
        }
    }

    /// A face-interior point from chart coordinates (barycentrics clamped to the triangle).
    pub fn from_chart(s: &FaceCharts, face: FaceId, p: DVec2) -> SurfacePoint {
        let mut b = s.barycentric(face, p).map(|x| x.max(0.0));
        let sum = b[0] + b[1] + b[2];
        b = b.map(|x| x / sum);
        SurfacePoint::Face { face, bary: b }
    }

    /// The face point at the centroid of `face`.
    pub fn face_centroid(face: FaceId) -> SurfacePoint {
        SurfacePoint::Face { face, bary: [1.0 / 3.0; 3] }
    }
}

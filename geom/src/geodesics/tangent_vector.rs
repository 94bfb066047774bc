//! Polyhedral tangent vectors (thesis Def. 35) and normalized angles (Def. 43).
//!
//! At a face or edge point a tangent vector is a 2D vector in the chart of an adjacent face. At a
//! vertex v with total angle θ it is an angle coordinate φ ∈ [0, θ) in the unfolded star (see
//! [`FaceCharts`]); its normalized angle is α = 2π φ / θ, so that the normalized angles of all
//! directions at any point fill [0, 2π) and the Euclidean angle ∠(v, w) ∈ [−θ/2, θ/2] scales to
//! α(v, w) = (2π/θ) ∠(v, w) (eq. 2.8).

use std::f64::consts::{PI, TAU};

use glam::DVec2;

use super::{FaceCharts, SurfacePoint};
use crate::error::{GeomError, Result};
use crate::mesh::{FaceId, VertexId};

/// The direction part of a polyhedral tangent vector.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Direction {
    /// A vector in the chart of `face` (the base point lies in the closure of that face).
    Face {
        /// Face whose chart the vector is expressed in.
        face: FaceId,
        /// Chart vector (unit for directions).
        dir: DVec2,
    },
    /// Angle coordinate φ ∈ [0, θ(v)) at a vertex base point.
    Vertex {
        /// Euclidean angle coordinate in the unfolded star.
        angle: f64,
    },
}

/// A polyhedral tangent vector: a base point and a direction (Def. 35).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TangentVector {
    /// Base point.
    pub point: SurfacePoint,
    /// Direction.
    pub direction: Direction,
}

impl TangentVector {
    /// Unit tangent vector at a face point with chart direction at angle `angle` from the
    /// chart's x-axis (half-edge 3f).
    pub fn in_face(face: FaceId, bary: [f64; 3], angle: f64) -> TangentVector {
        TangentVector {
            point: SurfacePoint::Face { face, bary },
            direction: Direction::Face { face, dir: DVec2::from_angle(angle) },
        }
    }

    /// Unit tangent vector at vertex `v` with normalized angle α (Def. 43): φ = θ α / 2π.
    pub fn at_vertex_normalized(s: &FaceCharts, v: VertexId, alpha: f64) -> TangentVector {
        let theta = s.total_angle(v);
        TangentVector { point: SurfacePoint::Vertex(v), direction: Direction::Vertex { angle: theta * alpha / TAU } }
    }

    /// Checks base point and direction (finite, non-zero, consistent with the base point).
    pub fn validate(&self, s: &FaceCharts) -> Result<()> {
        self.point.validate(s)?;
        let bad = |reason: &str| {
            Err(GeomError::InvalidParameter {
                name: "direction",
                value: format!("{:?}", self.direction),
                reason: reason.to_string(),
            })
        };
        match (self.point, self.direction) {
            (SurfacePoint::Vertex(_), Direction::Vertex { angle }) if angle.is_finite() => Ok(()),
            (SurfacePoint::Vertex(_), _) => bad("a vertex needs a finite angle coordinate"),
            (_, Direction::Face { face, dir }) => {
                if face >= s.mesh.face_count() {
                    bad("face index out of range")
                } else if !dir.is_finite() || dir.length_squared() == 0.0 {
                    bad("direction must be finite and non-zero")
                } else if !self.point_is_in_face(s, face) {
                    bad("the direction's face does not contain the base point")
                } else {
                    Ok(())
                }
            }
            _ => bad("face and edge points need a chart direction"),
        }
    }

    fn point_is_in_face(&self, s: &FaceCharts, face: FaceId) -> bool {
        match self.point {
            SurfacePoint::Face { face: f, .. } => f == face,
            SurfacePoint::Edge { halfedge, .. } => {
                s.mesh.he_face(halfedge) == face || s.mesh.twin(halfedge).is_some_and(|t| s.mesh.he_face(t) == face)
            }
            SurfacePoint::Vertex(v) => s.mesh.face(face).contains(&v),
        }
    }

    /// Normalized angle α ∈ [0, 2π) of the direction (Def. 43): at vertices 2πφ/θ; in a face
    /// chart the polar angle of the chart vector.
    pub fn normalized_angle(&self, s: &FaceCharts) -> f64 {
        match (self.point, self.direction) {
            (SurfacePoint::Vertex(v), Direction::Vertex { angle }) => TAU * angle / s.total_angle(v),
            (_, Direction::Face { dir, .. }) => dir.y.atan2(dir.x).rem_euclid(TAU),
            _ => f64::NAN,
        }
    }
}

/// Normalized signed angle α(v, w) = (2π/θ) ∠(v, w) between two angle coordinates at a vertex
/// with total angle θ, reduced to (−π, π] (Def. 43).
pub fn normalized_angle_between(theta: f64, phi_v: f64, phi_w: f64) -> f64 {
    let a = TAU * (phi_w - phi_v) / theta;
    let r = a.rem_euclid(TAU);
    if r > PI {
        r - TAU
    } else {
        r
    }
}

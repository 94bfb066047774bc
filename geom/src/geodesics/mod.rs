//! Discrete straightest geodesics and everything built on them (thesis ch. 2.2–2.4): surface
//! points, polyhedral tangent vectors with normalized angles, the straightest-geodesic initial
//! value problem, discrete geodesic curvature with partial Gauss curvature and Gauss–Bonnet,
//! parallel translation, the geodesic Euler / Runge–Kutta integrators, and, for comparison,
//! the combinatorial (Dijkstra) distance in the edge graph.
//!
//! Everything is intrinsic: each face is laid out isometrically in its own 2D chart
//! ([`FaceCharts`]); geodesics are traced by unfolding across edges and by the angle-bisecting
//! rule θ_l = θ_r = θ/2 at vertices. Ambient positions are only used to report 3D points.

mod edge_graph_distance;
mod face_charts;
mod geodesic_curvature;
mod geodesic_integrators;
mod parallel_translation;
mod straightest_geodesic;
mod surface_point;
mod tangent_vector;

pub use edge_graph_distance::edge_graph_distances;
pub use face_charts::FaceCharts;
pub use geodesic_curvature::{normalized_corner_angles, GeodesicPolygon, PolygonCorner, RegionCurvature};
pub use geodesic_integrators::{
    geodesic_euler, geodesic_runge_kutta, geodesic_runge_kutta_velocity, IntegratorStep, ProjectedField, TangentField,
};
pub use parallel_translation::{holonomy, translate_along_straightest, Holonomy};
pub use straightest_geodesic::chart_to_ambient;
pub use straightest_geodesic::{
    straightest_geodesic, straightest_segment_between, trace, GeodesicTrace, Segment, StopReason, TraceEvent,
    TraceOptions,
};
pub use surface_point::SurfacePoint;
pub use tangent_vector::{normalized_angle_between, Direction, TangentVector};

#[cfg(test)]
mod tests;

//! Discrete geodesic curvature of polygons on a polyhedral surface (thesis Def. 38), partial
//! Gauss curvature of boundary vertices of a domain (Def. 41) and the discrete Gauss–Bonnet
//! theorem for domains bounded by geodesic polygons (Thm 42).
//!
//! At a point p with total angle θ where the curve has inner (left) curve angle β,
//!   κ_g(p) = (2π/θ)(θ/2 − β)                         (eq. 2.5),
//! and a vertex p on the boundary of the domain Ω to the left of the curve carries the partial
//! curvature K_{|Ω}(p) = (β/θ) K(p) (eq. 2.6). Thm 42 states
//!   Σ_{p ∈ Ω°} K(p) + Σ_{p ∈ Γ} K_{|Ω}(p) + Σ_{p ∈ Γ} κ_g(p) = 2π χ(Ω).
//! A straightest side through a vertex has β = θ/2, so κ_g = 0 there but it still contributes
//! the partial curvature K/2.

use std::collections::BTreeSet;
use std::f64::consts::{PI, TAU};

use glam::DVec2;

use super::straightest_geodesic::{straightest_segment_between, TraceEvent};
use super::{Direction, FaceCharts, GeodesicTrace, SurfacePoint, TangentVector};
use crate::error::{GeomError, Result};
use crate::geometry::kahan_sum;
use crate::mesh::VertexId;

/// Discrete geodesic curvature κ_g = (2π/θ)(θ/2 − β) of a curve with curve angle β at a point of
/// total angle θ (Def. 38).
pub fn geodesic_curvature(theta: f64, beta: f64) -> f64 {
    TAU / theta * (0.5 * theta - beta)
}

/// Partial Gauss curvature (β/θ)·K of a domain at a boundary vertex with inner angle β (Def. 41).
pub fn partial_gauss_curvature(theta: f64, beta: f64) -> f64 {
    beta / theta * (TAU - theta)
}

/// One corner of a closed geodesic polygon.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PolygonCorner {
    /// The corner point.
    pub point: SurfacePoint,
    /// Total angle θ at the corner (2π off vertices).
    pub theta: f64,
    /// Inner (left) curve angle β ∈ [0, θ).
    pub beta: f64,
    /// κ_g = (2π/θ)(θ/2 − β).
    pub kappa_g: f64,
}

/// A vertex of the mesh on the polygon (corner or passed through by a side) with its left angle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurveVertex {
    /// Vertex.
    pub vertex: VertexId,
    /// Angle coordinate of the outgoing curve.
    pub out_angle: f64,
    /// Left curve angle β, swept counter-clockwise from the outgoing direction.
    pub beta: f64,
}

/// A closed polygon on the surface whose sides are straightest geodesic segments (a geodesic
/// polygon, §2.3), oriented so that the domain Ω it bounds lies to its left.
#[derive(Debug, Clone)]
pub struct GeodesicPolygon {
    /// Corners in order.
    pub corners: Vec<PolygonCorner>,
    /// Side i joins corner i to corner i + 1 (cyclically).
    pub sides: Vec<GeodesicTrace>,
    /// Initial tangent vector of each side.
    pub side_starts: Vec<TangentVector>,
}

/// The terms of Thm 42 for the domain to the left of a polygon.
#[derive(Debug, Clone, PartialEq)]
pub struct RegionCurvature {
    /// Vertices strictly inside Ω, ascending.
    pub interior_vertices: Vec<VertexId>,
    /// Σ K over interior vertices.
    pub interior_curvature: f64,
    /// Σ (β/θ) K over mesh vertices on the polygon (Def. 41).
    pub partial_curvature: f64,
    /// Σ κ_g over the corners (sides are straightest: κ_g = 0 elsewhere, Lemma 40).
    pub geodesic_curvature: f64,
}

impl RegionCurvature {
    /// Left-hand side of eq. 2.7.
    pub fn total(&self) -> f64 {
        self.interior_curvature + self.partial_curvature + self.geodesic_curvature
    }
    /// Eq. 2.7 residual for a domain of Euler characteristic χ.
    pub fn gauss_bonnet_residual(&self, chi: i64) -> f64 {
        self.total() - TAU * chi as f64
    }
}

impl GeodesicPolygon {
    /// Joins the given corners (≥ 3, in order, cyclically) by straightest segments found by
    /// shooting ([`straightest_segment_between`]), starting from the ambient chord direction.
    /// Face corners should lie strictly inside their faces; vertex corners must be interior.
    pub fn through(s: &FaceCharts, corners: &[SurfacePoint]) -> Result<GeodesicPolygon> {
        if corners.len() < 3 {
            return Err(GeomError::InvalidParameter {
                name: "corners",
                value: corners.len().to_string(),
                reason: "a polygon needs at least 3 corners".into(),
            });
        }
        let n = corners.len();
        let mut sides = Vec::with_capacity(n);
        let mut side_starts = Vec::with_capacity(n);
        for i in 0..n {
            let (a, b) = (corners[i], corners[(i + 1) % n]);
            a.validate(s)?;
            if let SurfacePoint::Vertex(v) = a {
                if s.is_boundary_vertex(v) {
                    return Err(GeomError::InvalidParameter {
                        name: "corners",
                        value: format!("vertex {v}"),
                        reason: "polygon corners must not be boundary vertices".into(),
                    });
                }
            }
            let (pa, pb) = (a.ambient(s), b.ambient(s));
            let guess = TangentVector::from_ambient(s, a, pb - pa);
            let (start, tr) = straightest_segment_between(s, &guess, b, pa.distance(pb))?;
            side_starts.push(start);
            sides.push(tr);
        }
        let mut poly = GeodesicPolygon { corners: Vec::with_capacity(n), sides, side_starts };
        for i in 0..n {
            let c = poly.corner_angles(s, i, corners[i])?;
            poly.corners.push(c);
        }
        Ok(poly)
    }

    /// Corners of a geodesic "circle" polygon around vertex `centre`: the end points of the
    /// straightest geodesics of length `radius` leaving `centre` at the normalized angles
    /// 2π(j + 0.37)/m (Def. 43); with `snap` each is replaced by the nearest vertex of its face
    /// (a polygon through vertices). Repeated consecutive corners are dropped.
    pub fn ring_corners(
        s: &FaceCharts,
        centre: VertexId,
        radius: f64,
        m: usize,
        snap: bool,
    ) -> Result<Vec<SurfacePoint>> {
        crate::error::require_positive("radius", radius)?;
        crate::error::require_at_least("corners", m, 3)?;
        if centre >= s.mesh.vertex_count() {
            return Err(GeomError::InvalidParameter {
                name: "centre",
                value: centre.to_string(),
                reason: "vertex index out of range".into(),
            });
        }
        let opts = super::TraceOptions { record: false, ..Default::default() };
        let mut out: Vec<SurfacePoint> = Vec::new();
        for j in 0..m {
            let t = TangentVector::at_vertex_normalized(s, centre, TAU * (j as f64 + 0.37) / m as f64);
            let tr = super::trace(s, &t, radius, &opts)?;
            let p = if snap {
                let (f, _) = tr.end.point.in_some_face(s);
                let q = tr.end.point.ambient(s);
                let mut best = s.mesh.face(f)[0];
                for v in s.mesh.face(f) {
                    if s.positions[v].distance(q) < s.positions[best].distance(q) {
                        best = v;
                    }
                }
                SurfacePoint::Vertex(best)
            } else {
                tr.end.point
            };
            if out.last() != Some(&p) && out.first() != Some(&p) {
                out.push(p);
            }
        }
        Ok(out)
    }

    /// Curve angles at corner i: incoming side i−1, outgoing side i.
    fn corner_angles(&self, s: &FaceCharts, i: usize, point: SurfacePoint) -> Result<PolygonCorner> {
        let n = self.sides.len();
        let incoming = &self.sides[(i + n - 1) % n];
        let out = &self.side_starts[i];
        let (theta, beta) = match point {
            SurfacePoint::Vertex(v) => {
                let back = arrival_back_angle(incoming)?;
                let Direction::Vertex { angle: out_angle } = out.direction else { unreachable!() };
                let theta = s.total_angle(v);
                (theta, (back - out_angle).rem_euclid(theta))
            }
            _ => {
                let (f_in, _, d_in) = incoming.end_chart;
                let Direction::Face { face: f_out, dir: d_out } = out.direction else { unreachable!() };
                let d_in = chart_direction_in(s, f_in, d_in, f_out)?;
                let back = -d_in;
                let beta = d_out.perp_dot(back).atan2(d_out.dot(back)).rem_euclid(TAU);
                (TAU, beta)
            }
        };
        Ok(PolygonCorner { point, theta, beta, kappa_g: geodesic_curvature(theta, beta) })
    }

    /// Mesh vertices on the polygon (corners and vertices passed by the sides), in curve order.
    pub fn curve_vertices(&self, s: &FaceCharts) -> Result<Vec<CurveVertex>> {
        let mut out = Vec::new();
        for (i, side) in self.sides.iter().enumerate() {
            if let (SurfacePoint::Vertex(v), Direction::Vertex { angle }) =
                (self.corners[i].point, self.side_starts[i].direction)
            {
                out.push(CurveVertex { vertex: v, out_angle: angle, beta: self.corners[i].beta });
            }
            for e in &side.events {
                if let TraceEvent::ThroughVertex { vertex, out_angle, .. } = *e {
                    out.push(CurveVertex { vertex, out_angle, beta: 0.5 * s.total_angle(vertex) });
                }
            }
        }
        let mut seen = BTreeSet::new();
        for c in &out {
            if !seen.insert(c.vertex) {
                return Err(GeomError::InvalidParameter {
                    name: "polygon",
                    value: format!("vertex {}", c.vertex),
                    reason: "the polygon passes a vertex twice (not a simple curve)".into(),
                });
            }
        }
        Ok(out)
    }

    /// Total geodesic curvature Σ κ_g over the corners.
    pub fn total_geodesic_curvature(&self) -> f64 {
        kahan_sum(&self.corners.iter().map(|c| c.kappa_g).collect::<Vec<_>>())
    }

    /// The terms of Thm 42 for the domain to the left of the polygon. The domain's vertices are
    /// found by flooding the edge graph from the left endpoints of crossed edges and from the
    /// left sectors at curve vertices, without crossing the curve; a vertex reachable from both
    /// sides means the polygon does not separate the surface (an error).
    pub fn left_region(&self, s: &FaceCharts) -> Result<RegionCurvature> {
        let curve = self.curve_vertices(s)?;
        let nv = s.mesh.vertex_count();
        let mut on_curve = vec![false; nv];
        for c in &curve {
            on_curve[c.vertex] = true;
        }
        let mut cut = vec![false; s.mesh.edge_count()];
        let (mut inside_seeds, mut outside_seeds) = (Vec::new(), Vec::new());
        for side in &self.sides {
            for e in &side.events {
                if let TraceEvent::CrossEdge { halfedge, .. } = *e {
                    cut[s.mesh.he_edge(halfedge)] = true;
                    inside_seeds.push(s.mesh.head(halfedge));
                    outside_seeds.push(s.mesh.tail(halfedge));
                }
            }
        }
        for c in &curve {
            for h in s.fan(c.vertex) {
                let rel = (s.halfedge_angle(h) - c.out_angle).rem_euclid(s.total_angle(c.vertex));
                let w = s.mesh.head(h);
                if rel > 1e-12 && rel < c.beta - 1e-12 {
                    inside_seeds.push(w);
                } else if rel > c.beta + 1e-12 {
                    outside_seeds.push(w);
                }
            }
        }
        let inside = flood(s, &inside_seeds, &on_curve, &cut);
        let outside = flood(s, &outside_seeds, &on_curve, &cut);
        if let Some(v) = (0..nv).find(|&v| inside[v] && outside[v]) {
            return Err(GeomError::InvalidParameter {
                name: "polygon",
                value: format!("vertex {v}"),
                reason: "vertex reachable from both sides: the polygon does not separate the surface".into(),
            });
        }
        let interior_vertices: Vec<VertexId> = (0..nv).filter(|&v| inside[v]).collect();
        let k: Vec<f64> = interior_vertices.iter().map(|&v| s.angle_excess(v)).collect();
        let partial: Vec<f64> =
            curve.iter().map(|c| partial_gauss_curvature(s.total_angle(c.vertex), c.beta)).collect();
        Ok(RegionCurvature {
            interior_vertices,
            interior_curvature: kahan_sum(&k),
            partial_curvature: kahan_sum(&partial),
            geodesic_curvature: self.total_geodesic_curvature(),
        })
    }
}

/// Back angle of a side that ended at its target vertex.
fn arrival_back_angle(side: &GeodesicTrace) -> Result<f64> {
    match side.events.last() {
        Some(TraceEvent::ArriveVertex { back_angle, .. }) => Ok(*back_angle),
        _ => Err(GeomError::NotConverged { method: "GeodesicPolygon", detail: "side did not reach its vertex".into() }),
    }
}

/// Expresses a chart direction of face `from` in the chart of face `to` (equal or adjacent).
pub(crate) fn chart_direction_in(s: &FaceCharts, from: usize, d: DVec2, to: usize) -> Result<DVec2> {
    if from == to {
        return Ok(d);
    }
    for i in 0..3 {
        let h = s.mesh.face_halfedge(from, i);
        if let Some(t) = s.mesh.twin(h) {
            if s.mesh.he_face(t) == to {
                return Ok(s.unfold_direction(h, t, d));
            }
        }
    }
    Err(GeomError::InvalidParameter {
        name: "corner",
        value: format!("faces {from}, {to}"),
        reason: "incoming and outgoing sides meet in non-adjacent faces; put face corners strictly inside a face"
            .into(),
    })
}

fn flood(s: &FaceCharts, seeds: &[VertexId], blocked: &[bool], cut: &[bool]) -> Vec<bool> {
    let mut mark = vec![false; s.mesh.vertex_count()];
    let mut stack: Vec<VertexId> = seeds.iter().copied().filter(|&v| !blocked[v]).collect();
    for &v in &stack {
        mark[v] = true;
    }
    while let Some(v) = stack.pop() {
        for h in s.fan(v) {
            // Both the outgoing edge and, at boundary vertices, the last incoming edge.
            let mut neighbours = vec![(s.mesh.head(h), s.mesh.he_edge(h))];
            if s.mesh.rotate_ccw(h).is_none() {
                let p = s.mesh.prev(h);
                neighbours.push((s.mesh.tail(p), s.mesh.he_edge(p)));
            }
            for (w, e) in neighbours {
                if !mark[w] && !blocked[w] && !cut[e] {
                    mark[w] = true;
                    stack.push(w);
                }
            }
        }
    }
    mark
}

/// Normalized interior angles αᵢ = π − κ_g(pᵢ) of a geodesic polygon's corners (eq. 2.10); for a
/// geodesic triangle Lemma 44 states α₁ + α₂ + α₃ − π = ∫_Δ K.
pub fn normalized_corner_angles(poly: &GeodesicPolygon) -> Vec<f64> {
    poly.corners.iter().map(|c| PI - c.kappa_g).collect()
}

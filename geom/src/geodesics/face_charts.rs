//! Isometric 2D charts of every face plus the angular coordinates of every vertex star (thesis
//! §1.4, Fig. 1.2: the star of a vertex unfolds isometrically to a cone of total angle θ).
//!
//! Chart of face f: corner 0 at the origin, corner 1 at (l₀, 0), corner 2 at l₂ (cos a₀, sin a₀),
//! where lᵢ is the length of half-edge 3f + i and a₀ the corner angle at corner 0. The face lies
//! to the left of each of its half-edges, so the charts are counter-clockwise.
//!
//! Angular coordinate at a vertex v: the outgoing half-edges h₀, h₁, … of v in counter-clockwise
//! order (starting at the boundary half-edge for boundary vertices) get φ(h_k) = Σ_{j<k} a_j with
//! a_j the corner angle of face(h_j) at v; a direction inside face(h_k) at Euclidean angle ψ from
//! h_k has coordinate φ(h_k) + ψ ∈ [0, θ(v)). The normalized angle (Def. 43) is 2π φ / θ.

use std::f64::consts::TAU;

use glam::{DVec2, DVec3};

use crate::error::{GeomError, Result};
use crate::geometry::IntrinsicGeometry;
use crate::mesh::Surface;
use crate::mesh::{FaceId, HalfedgeId, SurfaceMesh, VertexId};

/// A polyhedral surface prepared for intrinsic tracing: connectivity, metric, face charts and
/// vertex angle coordinates. Positions are kept only to report ambient points.
#[derive(Debug, Clone)]
pub struct FaceCharts {
    /// Connectivity.
    pub mesh: SurfaceMesh,
    /// Intrinsic metric (edge lengths, corner angles, areas).
    pub geometry: IntrinsicGeometry,
    /// Ambient positions (only used to report points in ℝ³).
    pub positions: Vec<DVec3>,
    layout: Vec<[DVec2; 3]>,
    theta: Vec<f64>,
    he_angle: Vec<f64>,
    fan_offset: Vec<u32>,
    fan: Vec<u32>,
    boundary: Vec<bool>,
}

impl FaceCharts {
    /// Prepares a surface (validates the metric: finite lengths, non-degenerate triangles).
    pub fn new(surface: &Surface) -> Result<Self> {
        Self::from_parts(surface.mesh.clone(), surface.positions.clone())
    }

    /// Prepares a mesh with ambient positions.
    pub fn from_parts(mesh: SurfaceMesh, positions: Vec<DVec3>) -> Result<Self> {
        if positions.len() != mesh.vertex_count() {
            return Err(GeomError::InvalidParameter {
                name: "positions",
                value: positions.len().to_string(),
                reason: format!("must have one entry per vertex ({})", mesh.vertex_count()),
            });
        }
        let geometry = IntrinsicGeometry::from_positions(&mesh, &positions)?;
        let layout = (0..mesh.face_count()).map(|f| face_layout(&mesh, &geometry, f)).collect();
        let theta = geometry.vertex_angle_sums(&mesh);
        let mut he_angle = vec![0.0; mesh.halfedge_count()];
        let mut fan_offset = Vec::with_capacity(mesh.vertex_count() + 1);
        let mut fan = Vec::with_capacity(mesh.halfedge_count());
        fan_offset.push(0u32);
        for v in 0..mesh.vertex_count() {
            let mut phi = 0.0;
            for h in mesh.outgoing(v) {
                he_angle[h] = phi;
                phi += geometry.tail_angle(h);
                fan.push(h as u32);
            }
            fan_offset.push(fan.len() as u32);
        }
        let boundary = (0..mesh.vertex_count()).map(|v| mesh.is_boundary_vertex(v)).collect();
        Ok(FaceCharts { mesh, geometry, positions, layout, theta, he_angle, fan_offset, fan, boundary })
    }

    /// The 2D chart of face `f` (corner positions).
    #[inline]
    pub fn chart(&self, f: FaceId) -> &[DVec2; 3] {
        &self.layout[f]
    }
    /// Total vertex angle θ(v) (Def. 17).
    #[inline]
    pub fn total_angle(&self, v: VertexId) -> f64 {
        self.theta[v]
    }
    /// Discrete Gauss curvature K(v) = 2π − θ(v) (Def. 19), for interior and boundary vertices
    /// alike (Def. 41 needs the excess at boundary vertices of a domain Ω, which are usually
    /// interior vertices of M_h).
    #[inline]
    pub fn angle_excess(&self, v: VertexId) -> f64 {
        TAU - self.theta[v]
    }
    /// Whether `v` lies on the boundary of the mesh.
    #[inline]
    pub fn is_boundary_vertex(&self, v: VertexId) -> bool {
        self.boundary[v]
    }
    /// Angular coordinate φ(h) of outgoing half-edge `h` at its tail.
    #[inline]
    pub fn halfedge_angle(&self, h: HalfedgeId) -> f64 {
        self.he_angle[h]
    }
    /// Outgoing half-edges of `v` in counter-clockwise order.
    #[inline]
    pub fn fan(&self, v: VertexId) -> impl Iterator<Item = HalfedgeId> + '_ {
        self.fan[self.fan_offset[v] as usize..self.fan_offset[v + 1] as usize].iter().map(|&h| h as usize)
    }
    /// Unit vector of half-edge `h` in the chart of its face.
    #[inline]
    pub fn halfedge_direction(&self, h: HalfedgeId) -> DVec2 {
        let (f, i) = (self.mesh.he_face(h), self.mesh.he_corner(h));
        (self.layout[f][(i + 1) % 3] - self.layout[f][i]).normalize()
    }

    /// The outgoing half-edge whose sector contains angle coordinate `phi` (taken mod θ for
    /// interior vertices, clamped to [0, θ] for boundary vertices) and the Euclidean angle ψ of
    /// the direction from that half-edge, clamped to the sector.
    pub fn sector(&self, v: VertexId, phi: f64) -> (HalfedgeId, f64) {
        let theta = self.theta[v];
        let phi = if self.boundary[v] { phi.clamp(0.0, theta) } else { phi.rem_euclid(theta) };
        let range = self.fan_offset[v] as usize..self.fan_offset[v + 1] as usize;
        let mut best = self.fan[range.start] as usize;
        for &h in &self.fan[range] {
            if self.he_angle[h as usize] <= phi {
                best = h as usize;
            } else {
                break;
            }
        }
        let a = self.geometry.tail_angle(best);
        (best, (phi - self.he_angle[best]).clamp(0.0, a))
    }

    /// Unit direction in the chart of face(h) at Euclidean angle ψ counter-clockwise from `h`.
    #[inline]
    pub fn direction_in_sector(&self, h: HalfedgeId, psi: f64) -> DVec2 {
        let e = self.halfedge_direction(h);
        let (s, c) = psi.sin_cos();
        DVec2::new(c * e.x - s * e.y, s * e.x + c * e.y)
    }

    /// Angle coordinate at the tail of `h` of a chart direction `d` of face(h) that points into
    /// the face from that corner (ψ clamped to the corner's sector).
    pub fn angle_of_direction(&self, h: HalfedgeId, d: DVec2) -> f64 {
        let e = self.halfedge_direction(h);
        let psi = e.perp_dot(d).atan2(e.dot(d)).clamp(0.0, self.geometry.tail_angle(h));
        self.he_angle[h] + psi
    }

    /// Ambient point of chart point `p` in face `f` (affine map of the chart onto the triangle).
    pub fn ambient(&self, f: FaceId, p: DVec2) -> DVec3 {
        let b = self.barycentric(f, p);
        let [a, c, d] = self.mesh.face(f).map(|v| self.positions[v]);
        b[0] * a + b[1] * c + b[2] * d
    }

    /// The face whose centroid (a + b + c)/3, evaluated as ⅓a + ⅓b + ⅓c, is nearest to `q`; the
    /// first such face on ties, `None` only for a mesh without faces.
    pub fn nearest_face_centroid(&self, q: DVec3) -> Option<FaceId> {
        let centroid = |f: FaceId| {
            let [a, b, c] = self.mesh.face(f).map(|v| self.positions[v]);
            (1.0 / 3.0) * a + (1.0 / 3.0) * b + (1.0 / 3.0) * c
        };
        (0..self.mesh.face_count()).min_by(|&a, &b| centroid(a).distance(q).total_cmp(&centroid(b).distance(q)))
    }

    /// Barycentric coordinates of chart point `p` of face `f`.
    pub fn barycentric(&self, f: FaceId, p: DVec2) -> [f64; 3] {
        let [a, b, c] = self.layout[f];
        let area2 = (b - a).perp_dot(c - a);
        let l1 = (c - b).perp_dot(p - b) / area2;
        let l2 = (a - c).perp_dot(p - c) / area2;
        let l0 = (b - a).perp_dot(p - a) / area2;
        // λ₀ belongs to corner 0 and is the signed area opposite to it (edge b→c), etc.
        [l1, l2, l0]
    }

    /// Chart point of barycentric coordinates in face `f`.
    #[inline]
    pub fn chart_point(&self, f: FaceId, bary: [f64; 3]) -> DVec2 {
        let [a, b, c] = self.layout[f];
        bary[0] * a + bary[1] * b + bary[2] * c
    }

    /// Maps a chart direction of face(h) across half-edge `h` into the chart of its twin
    /// (unfolding along the shared edge: the components along and across the edge are kept).
    #[inline]
    pub fn unfold_direction(&self, h: HalfedgeId, twin: HalfedgeId, d: DVec2) -> DVec2 {
        let e = self.halfedge_direction(h);
        let e2 = self.halfedge_direction(twin);
        let (c, s) = (e.dot(d), e.perp_dot(d));
        // In the twin's chart the edge runs the other way: ê' = −ê, Jê' = −Jê.
        -c * e2 - s * e2.perp()
    }

    /// Total area.
    pub fn total_area(&self) -> f64 {
        self.geometry.total_area()
    }
}

fn face_layout(mesh: &SurfaceMesh, geometry: &IntrinsicGeometry, f: FaceId) -> [DVec2; 3] {
    let l0 = geometry.length(mesh.he_edge(mesh.face_halfedge(f, 0)));
    let l2 = geometry.length(mesh.he_edge(mesh.face_halfedge(f, 2)));
    let a0 = geometry.corner_angles[f][0];
    let (s, c) = a0.sin_cos();
    [DVec2::ZERO, DVec2::new(l0, 0.0), DVec2::new(l2 * c, l2 * s)]
}

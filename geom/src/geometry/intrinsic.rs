//! Intrinsic geometry from edge lengths (thesis §1.3: a piecewise flat metric given by one length
//! per edge satisfying the triangle inequality on every face). Everything metric that ch. 1–6 need
//! — corner angles, cotangent weights, areas — is a function of the lengths alone.

use crate::error::{GeomError, Result};
use crate::geometry::AmbientPoint;
use crate::mesh::{EdgeId, FaceId, HalfedgeId, SurfaceMesh};

/// Edge lengths |p − q| of a mesh realized in some ℝⁿ, checked finite.
pub fn edge_lengths<P: AmbientPoint>(mesh: &SurfaceMesh, positions: &[P]) -> Result<Vec<f64>> {
    if let Some(i) = positions.iter().position(|p| !p.is_finite()) {
        return Err(GeomError::NonFinite { what: "vertex positions", index: i });
    }
    Ok((0..mesh.edge_count())
        .map(|e| {
            let [a, b] = mesh.edge_vertices(e);
            positions[a].distance(positions[b])
        })
        .collect())
}

/// The piecewise flat metric of a mesh: per face the three side lengths, with derived
/// corner angles and areas cached.
///
/// Corner `i` of face `f` sits at vertex `faces[f][i]`; the side opposite to it is half-edge
/// `3f + (i+1) % 3`.
#[derive(Debug, Clone)]
pub struct IntrinsicGeometry {
    /// Length of every undirected edge.
    pub edge_lengths: Vec<f64>,
    /// Interior angle at each corner, `corner_angles[f][i]`.
    pub corner_angles: Vec<[f64; 3]>,
    /// Area of each face.
    pub face_areas: Vec<f64>,
}

impl IntrinsicGeometry {
    /// Builds the metric from edge lengths; rejects non-finite lengths, violated triangle
    /// inequalities and zero-area faces.
    pub fn from_lengths(mesh: &SurfaceMesh, edge_lengths: Vec<f64>) -> Result<Self> {
        let mut corner_angles = Vec::with_capacity(mesh.face_count());
        let mut face_areas = Vec::with_capacity(mesh.face_count());
        for f in 0..mesh.face_count() {
            let l = face_side_lengths(mesh, &edge_lengths, f);
            if l.iter().any(|x| !x.is_finite()) {
                return Err(GeomError::NonFinite { what: "edge lengths", index: f });
            }
            let area = triangle_area_from_lengths(l);
            if !(area > 0.0) {
                let degenerate = l[0] + l[1] >= l[2] && l[1] + l[2] >= l[0] && l[2] + l[0] >= l[1];
                return Err(if degenerate {
                    GeomError::ZeroAreaFace { face: f, lengths: l }
                } else {
                    GeomError::TriangleInequality { face: f, lengths: l }
                });
            }
            corner_angles.push(corner_angles_from_lengths(l));
            face_areas.push(area);
        }
        Ok(IntrinsicGeometry { edge_lengths, corner_angles, face_areas })
    }

    /// Metric induced by an immersion into ℝⁿ.
    pub fn from_positions<P: AmbientPoint>(mesh: &SurfaceMesh, positions: &[P]) -> Result<Self> {
        Self::from_lengths(mesh, edge_lengths(mesh, positions)?)
    }

    /// Length of edge `e`.
    pub fn length(&self, e: EdgeId) -> f64 {
        self.edge_lengths[e]
    }

    /// Angle opposite to half-edge `h` (at the third vertex of its face).
    pub fn opposite_angle(&self, h: HalfedgeId) -> f64 {
        self.corner_angles[h / 3][(h % 3 + 2) % 3]
    }

    /// Angle at the tail of `h` inside its face.
    pub fn tail_angle(&self, h: HalfedgeId) -> f64 {
        self.corner_angles[h / 3][h % 3]
    }

    /// cot of the angle opposite to `h`, computed as (b² + c² − a²)/(4A) for accuracy.
    pub fn opposite_cot(&self, mesh: &SurfaceMesh, h: HalfedgeId) -> f64 {
        let f = h / 3;
        let a = self.edge_lengths[mesh.he_edge(h)];
        let b = self.edge_lengths[mesh.he_edge(mesh.next(h))];
        let c = self.edge_lengths[mesh.he_edge(mesh.prev(h))];
        (b * b + c * c - a * a) / (4.0 * self.face_areas[f])
    }

    /// Cotangent weight ½(cot α + cot β) of edge `e` (thesis eq. 3.6); one term on the boundary.
    pub fn cotan_weight(&self, mesh: &SurfaceMesh, e: EdgeId) -> f64 {
        let h = mesh.edge_halfedge(e);
        let mut w = self.opposite_cot(mesh, h);
        if let Some(t) = mesh.twin(h) {
            w += self.opposite_cot(mesh, t);
        }
        0.5 * w
    }

    /// Total vertex angle θ(p) (Def. 17) of every vertex.
    pub fn vertex_angle_sums(&self, mesh: &SurfaceMesh) -> Vec<f64> {
        let mut theta = vec![0.0; mesh.vertex_count()];
        for (f, tri) in mesh.faces().iter().enumerate() {
            for i in 0..3 {
                theta[tri[i]] += self.corner_angles[f][i];
            }
        }
        theta
    }

    /// Total area (Def. 16).
    pub fn total_area(&self) -> f64 {
        self.face_areas.iter().sum()
    }
}

/// Side lengths of face `f` in half-edge order: side i is half-edge `3f + i`.
pub(crate) fn face_side_lengths(mesh: &SurfaceMesh, edge_lengths: &[f64], f: FaceId) -> [f64; 3] {
    [0, 1, 2].map(|i| edge_lengths[mesh.he_edge(mesh.face_halfedge(f, i))])
}

/// Area from side lengths by Kahan's numerically stable Heron formula.
pub(crate) fn triangle_area_from_lengths(l: [f64; 3]) -> f64 {
    let mut s = l;
    s.sort_by(|x, y| y.total_cmp(x)); // a ≥ b ≥ c
    let [a, b, c] = s;
    let p = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
    if p <= 0.0 {
        0.0
    } else {
        0.25 * p.sqrt()
    }
}

/// Corner angles from side lengths where side i = half-edge 3f+i runs from corner i to i+1;
/// corner i is opposite to side i+1. Uses atan2 of (4A, b²+c²−a²) for accuracy at all angles.
pub(crate) fn corner_angles_from_lengths(l: [f64; 3]) -> [f64; 3] {
    let four_area = 4.0 * triangle_area_from_lengths(l);
    [0, 1, 2].map(|i| {
        let a = l[(i + 1) % 3]; // opposite side
        let b = l[i];
        let c = l[(i + 2) % 3];
        four_area.atan2(b * b + c * c - a * a)
    })
}

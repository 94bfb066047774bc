//! Meshes of geodesic polygons in S³ (the domains of the Plateau problems of §5.3–5.6): a planar
//! reference triangulation of an n-gon with labelled boundary, placed on a spherical contour with
//! boundary vertices equally spaced by arc length on their arcs and interior vertices by the
//! harmonic extension (planar cot weights, in ℝ⁴) projected radially to S³.

use glam::{DVec2, DVec3, DVec4};

use crate::error::{GeomError, Result};
use crate::harmonic::{domain_weights, harmonic_map_euclidean, EuclideanConstraint, HarmonicOptions, S3Constraint};
use crate::mesh::SurfaceMesh;
use crate::s3::SphericalContour;

/// Where a vertex of a polygon mesh sits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BoundaryLabel {
    /// Interior vertex.
    Interior,
    /// Corner k (start of side k).
    Corner(usize),
    /// On side k at fraction s ∈ (0, 1) from corner k towards corner k+1.
    Side(usize, f64),
}

/// A planar triangulation of a convex n-gon with corners `corners`, counter-clockwise.
#[derive(Debug, Clone)]
pub struct PlanarPolygonMesh {
    /// Vertex positions in the plane.
    pub positions: Vec<DVec2>,
    /// Counter-clockwise triangles.
    pub faces: Vec<[usize; 3]>,
    /// Boundary label per vertex.
    pub labels: Vec<BoundaryLabel>,
    /// Number of sides n.
    pub sides: usize,
}

impl PlanarPolygonMesh {
    /// Re-spaces the vertices of every side uniformly (fractions j/m in their order along the side)
    /// and moves interior vertices to the Tutte embedding (each the average of its neighbours),
    /// which is a valid triangulation for a convex polygon (Tutte's theorem).
    pub fn equalize(&mut self) -> Result<()> {
        let corners: Vec<DVec2> = (0..self.sides)
            .map(|k| {
                let v = self.labels.iter().position(|l| *l == BoundaryLabel::Corner(k)).unwrap_or(0);
                self.positions[v]
            })
            .collect();
        for k in 0..self.sides {
            let mut on_side: Vec<(f64, usize)> = self
                .labels
                .iter()
                .enumerate()
                .filter_map(|(v, l)| match *l {
                    BoundaryLabel::Side(j, s) if j == k => Some((s, v)),
                    _ => None,
                })
                .collect();
            on_side.sort_by(|a, b| a.0.total_cmp(&b.0));
            let m = on_side.len() + 1;
            for (j, &(_, v)) in on_side.iter().enumerate() {
                let s = (j + 1) as f64 / m as f64;
                self.labels[v] = BoundaryLabel::Side(k, s);
                self.positions[v] = corners[k].lerp(corners[(k + 1) % self.sides], s);
            }
        }
        let mesh = SurfaceMesh::new(self.positions.len(), self.faces.clone())?;
        let p3: Vec<DVec3> = self.positions.iter().map(|p| p.extend(0.0)).collect();
        let constraints: Vec<EuclideanConstraint> = self
            .labels
            .iter()
            .map(|l| if *l == BoundaryLabel::Interior { EuclideanConstraint::Free } else { EuclideanConstraint::Fixed })
            .collect();
        let uniform = vec![1.0; mesh.edge_count()];
        let sol = harmonic_map_euclidean(&mesh, &uniform, &constraints, &p3, tight())?;
        self.positions = sol.image.iter().map(|p| p.truncate()).collect();
        Ok(())
    }
}

fn tight() -> HarmonicOptions {
    HarmonicOptions { gradient_tolerance: 1e-13, max_newton_iterations: 10 }
}

/// A mesh of a geodesic polygon in S³: connectivity, positions on S³, and for every vertex its
/// constraint for the Plateau problem (corners fixed, side vertices on their great circle,
/// interior free) and its label.
#[derive(Debug, Clone)]
pub struct ContourPatch {
    /// Connectivity.
    pub mesh: SurfaceMesh,
    /// Positions on S³.
    pub positions: Vec<DVec4>,
    /// Plateau constraints (Def. 124 (1)).
    pub constraints: Vec<S3Constraint>,
    /// Which corner/side each vertex belongs to.
    pub labels: Vec<BoundaryLabel>,
    /// The contour.
    pub contour: SphericalContour,
}

impl ContourPatch {
    /// Places a planar polygon mesh on a closed contour with as many arcs as sides.
    pub fn place(reference: &PlanarPolygonMesh, contour: &SphericalContour) -> Result<Self> {
        if contour.arcs.len() != reference.sides {
            return Err(GeomError::InvalidParameter {
                name: "contour",
                value: contour.arcs.len().to_string(),
                reason: format!("the mesh is of a {}-gon", reference.sides),
            });
        }
        let mesh = SurfaceMesh::new(reference.positions.len(), reference.faces.clone())?;
        let boundary_point = |l: &BoundaryLabel| -> Option<DVec4> {
            match *l {
                BoundaryLabel::Interior => None,
                BoundaryLabel::Corner(k) => Some(contour.arcs[k].start),
                BoundaryLabel::Side(k, s) => Some(contour.arcs[k].point(s * contour.arcs[k].length)),
            }
        };
        // Harmonic extension in ℝ⁴ (components (x, y, z) and (w, 0, 0)) with planar cot weights.
        let planar: Vec<DVec3> = reference.positions.iter().map(|p| p.extend(0.0)).collect();
        let weights = domain_weights(&mesh, &planar)?;
        let fixed: Vec<EuclideanConstraint> = reference
            .labels
            .iter()
            .map(|l| if *l == BoundaryLabel::Interior { EuclideanConstraint::Free } else { EuclideanConstraint::Fixed })
            .collect();
        let start: Vec<DVec4> = reference.labels.iter().map(|l| boundary_point(l).unwrap_or(DVec4::ZERO)).collect();
        let xyz: Vec<DVec3> = start.iter().map(|p| p.truncate()).collect();
        let w: Vec<DVec3> = start.iter().map(|p| DVec3::new(p.w, 0.0, 0.0)).collect();
        let xyz = harmonic_map_euclidean(&mesh, &weights, &fixed, &xyz, tight())?.image;
        let w = harmonic_map_euclidean(&mesh, &weights, &fixed, &w, tight())?.image;
        let mut positions = Vec::with_capacity(start.len());
        for v in 0..start.len() {
            let p = xyz[v].extend(w[v].x);
            let n = p.length();
            if !(n > 1e-8) {
                return Err(GeomError::Degenerate {
                    what: "harmonic extension",
                    reason: format!(
                        "vertex {v}: the harmonic extension passes through the origin of ℝ⁴; the contour is too large"
                    ),
                });
            }
            positions.push(boundary_point(&reference.labels[v]).unwrap_or(p / n));
        }
        let constraints = reference
            .labels
            .iter()
            .map(|l| match *l {
                BoundaryLabel::Interior => S3Constraint::Free,
                BoundaryLabel::Corner(_) => S3Constraint::Fixed,
                BoundaryLabel::Side(k, _) => S3Constraint::GreatCircle(contour.arcs[k].plane_basis()),
            })
            .collect();
        Ok(ContourPatch { mesh, positions, constraints, labels: reference.labels.clone(), contour: contour.clone() })
    }

    /// The contour arc containing the boundary edge (a, b), if both ends lie on one arc.
    pub fn boundary_edge_arc(&self, a: usize, b: usize) -> Option<usize> {
        let n = self.contour.arcs.len();
        (0..n).find(|&k| side_fraction(self.labels[a], k, n).is_some() && side_fraction(self.labels[b], k, n).is_some())
    }

    /// Arc parameter of every side vertex of `positions` on its arc; errors if one has slid off
    /// its arc (parameter outside [0, l_k]) or past a neighbour on the same arc.
    pub fn check_boundary_order(&self, positions: &[DVec4]) -> Result<()> {
        for k in 0..self.contour.arcs.len() {
            let arc = &self.contour.arcs[k];
            let mut on_side: Vec<(f64, usize, f64)> = self
                .labels
                .iter()
                .enumerate()
                .filter_map(|(v, l)| match *l {
                    BoundaryLabel::Side(j, s) if j == k => Some((s, v, arc.parameter_of(positions[v]))),
                    _ => None,
                })
                .collect();
            on_side.sort_by(|a, b| a.0.total_cmp(&b.0));
            let mut last = 0.0;
            for &(_, v, s) in &on_side {
                if !(s > last && s < arc.length) {
                    return Err(GeomError::Degenerate { what: "harmonic map", reason: format!(
                            "arc {}: boundary vertex {v} slid to arc parameter {s} (previous {last}, arc length {}): the harmonic map folds the boundary",
                            k + 1,
                            arc.length
                        ) });
                }
                last = s;
            }
        }
        Ok(())
    }
}

/// Triangle \[0,1\]-simplex grid with n segments per side (n² triangles), corners (0,0), (1,0), (0,1)
/// as corners 0, 1, 2.
pub fn triangle_polygon_mesh(n: usize) -> Result<PlanarPolygonMesh> {
    crate::error::require_at_least("n", n, 1)?;
    let mut index = vec![vec![usize::MAX; n + 1]; n + 1];
    let mut positions = Vec::new();
    let mut labels = Vec::new();
    for j in 0..=n {
        for i in 0..=(n - j) {
            index[i][j] = positions.len();
            positions.push(DVec2::new(i as f64 / n as f64, j as f64 / n as f64));
            let label = match (i, j) {
                (0, 0) => BoundaryLabel::Corner(0),
                (i, 0) if i == n => BoundaryLabel::Corner(1),
                (0, j) if j == n => BoundaryLabel::Corner(2),
                (i, 0) => BoundaryLabel::Side(0, i as f64 / n as f64),
                (0, j) => BoundaryLabel::Side(2, 1.0 - j as f64 / n as f64),
                (i, j) if i + j == n => BoundaryLabel::Side(1, j as f64 / n as f64),
                _ => BoundaryLabel::Interior,
            };
            labels.push(label);
        }
    }
    let mut faces = Vec::new();
    for j in 0..n {
        for i in 0..(n - j) {
            faces.push([index[i][j], index[i + 1][j], index[i][j + 1]]);
            if i + j + 1 < n {
                faces.push([index[i + 1][j], index[i + 1][j + 1], index[i][j + 1]]);
            }
        }
    }
    Ok(PlanarPolygonMesh { positions, faces, labels, sides: 3 })
}

/// Unit-square grid with n × n squares (2n² triangles, alternating diagonals), corners (0,0),
/// (1,0), (1,1), (0,1) as corners 0..3.
pub fn quadrilateral_polygon_mesh(n: usize) -> Result<PlanarPolygonMesh> {
    crate::error::require_at_least("n", n, 1)?;
    let id = |i: usize, j: usize| j * (n + 1) + i;
    let f = |i: usize| i as f64 / n as f64;
    let mut positions = Vec::new();
    let mut labels = Vec::new();
    for j in 0..=n {
        for i in 0..=n {
            positions.push(DVec2::new(f(i), f(j)));
            labels.push(match (i, j) {
                (0, 0) => BoundaryLabel::Corner(0),
                (i, 0) if i == n => BoundaryLabel::Corner(1),
                (i, j) if i == n && j == n => BoundaryLabel::Corner(2),
                (0, j) if j == n => BoundaryLabel::Corner(3),
                (i, 0) => BoundaryLabel::Side(0, f(i)),
                (i, j) if i == n => BoundaryLabel::Side(1, f(j)),
                (i, j) if j == n => BoundaryLabel::Side(2, 1.0 - f(i)),
                (0, j) => BoundaryLabel::Side(3, 1.0 - f(j)),
                _ => BoundaryLabel::Interior,
            });
        }
    }
    let mut faces = Vec::new();
    for j in 0..n {
        for i in 0..n {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            if (i + j) % 2 == 0 {
                faces.extend([[a, b, c], [a, c, d]]);
            } else {
                faces.extend([[a, b, d], [b, c, d]]);
            }
        }
    }
    Ok(PlanarPolygonMesh { positions, faces, labels, sides: 4 })
}

/// Fraction of a boundary vertex along side `k` (corner k is 0, corner k+1 is 1), if it is on it.
pub fn side_fraction(label: BoundaryLabel, k: usize, sides: usize) -> Option<f64> {
    match label {
        BoundaryLabel::Corner(j) if j == k => Some(0.0),
        BoundaryLabel::Corner(j) if j == (k + 1) % sides => Some(1.0),
        BoundaryLabel::Side(j, s) if j == k => Some(s),
        _ => None,
    }
}

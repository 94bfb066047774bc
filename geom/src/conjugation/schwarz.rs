//! Schwarz P by the discrete conjugate surface construction (thesis §4.6, Alg. 104, Fig. 4.2).
//!
//! **The Schwarz D contour.** Take the regular tetrahedron (1,1,1), (1,−1,−1), (−1,−1,1),
//! (−1,1,−1) and Schwarz's skew quadrilateral of four of its edges. Projected along e_z it is the
//! square [−1,1]², and its edges are the graph of z = xy over the square's sides, so the Plateau
//! solution is a graph z(x, y) (Radó). The half-turns about the x- and y-axes map the contour to
//! itself ((x,y,z) ↦ (x,−y,−z) keeps z = xy on the sides), so by uniqueness z(x,−y) = −z(x,y):
//! the segments from the centre to the side midpoints (±1,0,0), (0,±1,0) lie on the surface
//! (Thm 100.4: a straight line on a minimal surface is a half-turn axis). They cut the
//! quadrilateral into four congruent pieces; one is the Plateau solution on the skew quadrilateral
//!
//!   c₀ = (0,0,0) → c₁ = (1,0,0) → c₂ = (1,1,1) → c₃ = (0,1,0) → c₀,
//!
//! with straight sides of directions d₀ = e_x, d₁ = (e_y+e_z)/√2, d₂ = (e_x+e_z)/√2, d₃ = e_y and
//! corner angles 90°, 90°, 60°, 90° (Gauss–Bonnet: total curvature 2π − Σ(π − αᵢ) = −π/6, so 48
//! pieces make the −8π of the genus-3 cell).
//!
//! **The conjugate piece.** By Thm 100.4/100.5 the conjugate is bounded by four planar symmetry
//! curves in planes with normals dₖ, meeting at the same angles. The discrete version: the Plateau
//! problem is solved by the Pinkall–Polthier iteration (Alg. 98) with corners fixed and side
//! vertices either fixed at equal spacing or sliding on their line (Def. 55), and the conjugate
//! F* of the last harmonic map F: M_i → M_{i+1} is taken (Alg. 104, non-conforming at edge
//! midpoints, [`super::conjugate_harmonic_map`]). Around a side vertex p the conjugate midpoint
//! values of its two boundary edges differ by ∂E_D/∂F(p); with sliding vertices its component
//! along dₖ vanishes, so the conjugate boundary midpoints of side k lie *exactly* in a plane
//! ⟨dₖ, x⟩ = oₖ (up to the solver tolerance); with fixed side vertices the planarity residual is a
//! discretization error that vanishes under refinement.
//!
//! **The cube.** The normals d₁, d₂, d₃ make angles 60°, 90°, 45°: they generate the octahedral
//! reflection group B₃ of order 48, and with the plane of side 0 (normal d₀ = e_x, parallel to a
//! cube face) the reflections generate the symmetry group of the P surface in the cubic lattice —
//! there is no period problem (D and P lie in one associate family). The planes of sides 1, 2, 3
//! meet in the cube centre c, and the distance from c to plane 0 is half the cube side a; the
//! planes of sides 0, 1, 2 meet in the centre c′ of the neighbouring (body-centred) cube, whose
//! distance to plane 3 is a/2 again — two independent measurements of a that must agree. The
//! cube's axes are e_x, e_y, e_z (the rotation taking dₖ to the walls of the cube's fundamental
//! tetrahedron fixes the coordinate frame). The cell is the 48 reflected copies of the piece about
//! c; its area is 48 × area(piece), and area/a² is compared with the smooth P surface's value in
//! the unit cube, 2.3451 (A. H. Schoen, *Infinite periodic minimal surfaces without
//! self-intersections*, NASA TN D-5541, 1970; also Anderson, Davis, Nitsche, Scriven, Adv. Chem.
//! Phys. 77, 1990, Table of surface-to-volume ratios). The conjugate is isometric to the Plateau
//! piece, so both areas converge to the same smooth value.

use glam::{DMat3, DVec2, DVec3};

use super::euclidean::{conjugate_harmonic_map, NonConformingConjugate};
use super::polygon_patch::{quadrilateral_polygon_mesh, side_fraction, BoundaryLabel};
use super::reflection::{reflect_patch, reflection_group};
use crate::error::{require_at_least, GeomError, Result};
use crate::harmonic::{
    domain_weights, euclidean_gradient, pinkall_polthier_euclidean, EuclideanConstraint, HarmonicOptions, StepLog,
};
use crate::mesh::SurfaceMesh;

/// Area of the smooth Schwarz P surface in a unit cube (Schoen 1970; see the module doc).
pub const SCHWARZ_P_UNIT_CELL_AREA: f64 = 2.3451;

/// The Schwarz D contour's corners c₀..c₃ (module doc).
pub const SCHWARZ_D_CORNERS: [DVec3; 4] =
    [DVec3::ZERO, DVec3::new(1.0, 0.0, 0.0), DVec3::new(1.0, 1.0, 1.0), DVec3::new(0.0, 1.0, 0.0)];

/// How the side vertices of the Plateau problem are held.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SideVertices {
    /// Fixed at equal spacing (Dirichlet, Alg. 104 as printed).
    Fixed,
    /// Sliding on their straight side (Def. 55): the conjugate boundary is exactly planar.
    Sliding,
}

/// Inputs of the construction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SchwarzPOptions {
    /// Squares per side of the quadrilateral mesh (2n² triangles).
    pub n: usize,
    /// Harmonic-map steps of the Pinkall–Polthier iteration.
    pub steps: usize,
    /// Fixed or sliding side vertices.
    pub sides: SideVertices,
    /// Solver tolerance of each harmonic map.
    pub harmonic: HarmonicOptions,
}

/// One mirror plane ⟨normal, x⟩ = offset of the conjugate piece.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MirrorPlane {
    /// The side's line direction dₖ (Thm 100.4: the plane normal).
    pub normal: DVec3,
    /// Mid-range of ⟨dₖ, m*⟩ over the side's conjugate boundary midpoints.
    pub offset: f64,
    /// max − min of ⟨dₖ, m*⟩ (the width of the slab holding them; 0 when planar).
    pub width: f64,
}

/// The Plateau piece, its conjugate and the cube they span.
#[derive(Debug, Clone)]
pub struct SchwarzP {
    /// Connectivity of the piece.
    pub mesh: SurfaceMesh,
    /// M_i, the domain of the last harmonic map.
    pub domain: Vec<DVec3>,
    /// M_{i+1}, the discrete Plateau solution.
    pub plateau: Vec<DVec3>,
    /// Pinkall–Polthier log.
    pub log: Vec<StepLog>,
    /// Largest constrained area gradient of M_{i+1} (its own cot weights): distance from minimality.
    pub minimality_residual: f64,
    /// The non-conforming conjugate F*(M_i).
    pub conjugate: NonConformingConjugate,
    /// Σ of the conjugate triangles' areas.
    pub conjugate_area: f64,
    /// The four mirror planes, side k = c_k → c_{k+1}.
    pub planes: [MirrorPlane; 4],
    /// Intersection of the planes of sides 1, 2, 3: the cube centre.
    pub centre: DVec3,
    /// Distance of the centre to plane 0.
    pub half_side: f64,
    /// Distance of the intersection of planes 0, 1, 2 to plane 3 (= half_side in the limit).
    pub half_side_check: f64,
}

impl SchwarzP {
    /// Cube side a = half_side + half_side_check.
    pub fn cube_side(&self) -> f64 {
        self.half_side + self.half_side_check
    }

    /// Area of the Plateau solution M_{i+1}.
    pub fn plateau_area(&self) -> f64 {
        (0..self.mesh.face_count()).map(|f| triangle_area(self.mesh.face(f).map(|v| self.plateau[v]))).sum()
    }

    /// Area of the P cell scaled to the unit cube: 48 · area(conjugate) / a².
    pub fn unit_cell_area(&self) -> f64 {
        48.0 * self.conjugate_area / self.cube_side().powi(2)
    }

    /// Largest slab width of the four planes.
    pub fn max_plane_width(&self) -> f64 {
        self.planes.iter().map(|p| p.width).fold(0.0, f64::max)
    }

    /// The cell: 48 reflected copies of the conjugate's triangles about the centre (a triangle soup,
    /// three vertices per triangle: the surface is non-conforming), and the group order.
    pub fn cell(&self) -> Result<(Vec<DVec3>, Vec<[usize; 3]>, usize)> {
        let normals = [self.planes[1].normal, self.planes[2].normal, self.planes[3].normal];
        let group = reflection_group(&normals, 48)?;
        let positions: Vec<DVec3> = self.conjugate.corners.iter().flatten().copied().collect();
        let faces: Vec<[usize; 3]> = (0..self.conjugate.corners.len()).map(|f| [3 * f, 3 * f + 1, 3 * f + 2]).collect();
        let (p, f) = reflect_patch(&positions, &faces, self.centre, &group);
        Ok((p, f, group.len()))
    }
}

pub(super) fn triangle_area([a, b, c]: [DVec3; 3]) -> f64 {
    0.5 * (b - a).cross(c - a).length()
}

/// Unit direction of side k of the contour.
fn side_direction(k: usize) -> DVec3 {
    (SCHWARZ_D_CORNERS[(k + 1) % 4] - SCHWARZ_D_CORNERS[k]).normalize()
}

/// The Plateau solution on the Schwarz D contour, its conjugate and the P cube (module doc).
pub fn schwarz_p(options: &SchwarzPOptions) -> Result<SchwarzP> {
    require_at_least("n", options.n, 2)?;
    require_at_least("steps", options.steps, 1)?;
    let reference = quadrilateral_polygon_mesh(options.n)?;
    let mesh = SurfaceMesh::new(reference.positions.len(), reference.faces.clone())?;
    // The bilinear patch (u, v, uv) spans the contour: its sides are the contour's sides.
    let initial: Vec<DVec3> = reference.positions.iter().map(|&DVec2 { x, y }| DVec3::new(x, y, x * y)).collect();
    let constraints: Vec<EuclideanConstraint> = reference
        .labels
        .iter()
        .map(|l| match (*l, options.sides) {
            (BoundaryLabel::Interior, _) => EuclideanConstraint::Free,
            (BoundaryLabel::Side(k, _), SideVertices::Sliding) => EuclideanConstraint::Line(side_direction(k)),
            _ => EuclideanConstraint::Fixed,
        })
        .collect();
    let pp = pinkall_polthier_euclidean(&mesh, &constraints, &initial, options.steps, options.harmonic)?;
    let minimality_residual = constrained_area_gradient(&mesh, &pp.image, &constraints)?;
    let conjugate = conjugate_harmonic_map(&mesh, &pp.domain, &pp.image)?;
    let conjugate_area = conjugate.corners.iter().map(|&c| triangle_area(c)).sum();
    let normals: Vec<DVec3> = (0..4).map(side_direction).collect();
    let planes = mirror_planes(&mesh, &reference.labels, &conjugate, &normals)?;
    let planes = [planes[0], planes[1], planes[2], planes[3]];
    let centre = plane_intersection([planes[1], planes[2], planes[3]])?;
    let other = plane_intersection([planes[0], planes[1], planes[2]])?;
    let distance = |q: DVec3, p: &MirrorPlane| (p.normal.dot(q) - p.offset).abs();
    Ok(SchwarzP {
        half_side: distance(centre, &planes[0]),
        half_side_check: distance(other, &planes[3]),
        mesh,
        domain: pp.domain,
        plateau: pp.image,
        log: pp.log,
        minimality_residual,
        conjugate,
        conjugate_area,
        planes,
        centre,
    })
}

/// max over non-fixed vertices of the area gradient (cot weights of `positions`) projected to the
/// vertex's constraint subspace.
pub(super) fn constrained_area_gradient(
    mesh: &SurfaceMesh,
    positions: &[DVec3],
    constraints: &[EuclideanConstraint],
) -> Result<f64> {
    let w = domain_weights(mesh, positions)?;
    let g = euclidean_gradient(mesh, &w, positions);
    Ok(g.iter()
        .zip(constraints)
        .map(|(g, c)| {
            let (basis, dim) = c.basis();
            basis[..dim].iter().map(|b| b.dot(*g).powi(2)).sum::<f64>().sqrt()
        })
        .fold(0.0, f64::max))
}

/// The plane of each side k (normal `normals[k]`, the side's direction) from the conjugate values
/// at the midpoints of its boundary edges.
pub(super) fn mirror_planes(
    mesh: &SurfaceMesh,
    labels: &[BoundaryLabel],
    conjugate: &NonConformingConjugate,
    normals: &[DVec3],
) -> Result<Vec<MirrorPlane>> {
    let sides = normals.len();
    let mut planes = Vec::with_capacity(sides);
    for (k, &normal) in normals.iter().enumerate() {
        let heights: Vec<f64> = (0..mesh.edge_count())
            .filter(|&e| {
                let [a, b] = mesh.edge_vertices(e);
                mesh.is_boundary_edge(e)
                    && side_fraction(labels[a], k, sides).is_some()
                    && side_fraction(labels[b], k, sides).is_some()
            })
            .map(|e| normal.dot(conjugate.midpoints[e]))
            .collect();
        if heights.is_empty() {
            return Err(GeomError::Degenerate { what: "contour mesh", reason: format!("side {k} has no edge") });
        }
        let (lo, hi) = heights.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &x| (l.min(x), h.max(x)));
        planes.push(MirrorPlane { normal, offset: 0.5 * (lo + hi), width: hi - lo });
    }
    Ok(planes)
}

/// The common point of three planes with independent normals.
fn plane_intersection(planes: [MirrorPlane; 3]) -> Result<DVec3> {
    let m = DMat3::from_cols(planes[0].normal, planes[1].normal, planes[2].normal).transpose();
    let det = m.determinant();
    if !(det.abs() > 1e-12) {
        return Err(GeomError::Degenerate {
            what: "mirror planes",
            reason: format!("normals dependent (det {det:e})"),
        });
    }
    Ok(m.inverse() * DVec3::new(planes[0].offset, planes[1].offset, planes[2].offset))
}

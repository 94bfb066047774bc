//! Schwarz P's free-boundary problem in a cube as one member of a family of Dirichlet problems
//! (thesis §4.6, Fig. 4.3; the discrete conjugate construction of Alg. 104).
//!
//! **The free-boundary problem.** In the octant [0, A]² × [0, C] of a box, find a minimal patch
//! meeting the six faces at right angles along planar symmetry curves; for A = C its reflections
//! in the faces are Schwarz P in the cube of side 2A. By Thm 100.4 its conjugate is
//! bounded by straight lines orthogonal to the six planes: the skew hexagon of box edges
//!
//!   v₀ = (0,0,0) → (1,0,0) → (1,1,0) → (1,1,t) → (0,1,t) → (0,0,t) → v₀
//!
//! (directions +x, +y, +z, −x, −y, −z; the edges along x and y have length 1 by scaling, the
//! z edges a free length t). Each t is a Dirichlet (Plateau) problem; its conjugate solves the
//! free-boundary problem in *some* box, of aspect ratio C/A = ρ(t). The cube's problem is the
//! member where the closing condition ρ(t) = 1 holds: a one-parameter family of Dirichlet
//! problems replaces the free boundary. At t = 1 the hexagon is the cube's Petrie polygon, whose
//! 3-fold symmetry about (1,1,1) permutes the x, y, z faces of the conjugate's box, so the smooth
//! root is t* = 1 (the reference of the discrete root t*_h, which differs by the discretization
//! error of a mesh without that symmetry).
//!
//! **The pentagon.** The half-turn about the line through the hexagon's centre (½, ½, t/2) in
//! direction (1,1,0) maps the hexagon to itself (v₀ ↔ v₅, v₁ ↔ v₄, v₂ ↔ v₃); the Plateau solution is
//! a graph over a plane transverse to it, hence unique and symmetric, so it contains the segment of
//! that line from (0,0,t/2) to (1,1,t/2) (Thm 100.4). The computed Dirichlet problem is the half:
//!
//!   P₀ = (0,0,t/2) → P₁ = (0,0,0) → P₂ = (1,0,0) → P₃ = (1,1,0) → P₄ = (1,1,t/2) → P₀,
//!
//! side directions d₀ = −e_z, d₁ = e_x, d₂ = e_y, d₃ = e_z, d₄ = −(e_x+e_y)/√2, all five corner
//! angles 90° (Gauss–Bonnet: total curvature 2π − 5·π/2 = −π/2, half the hexagon's −π). It is
//! solved by the Pinkall–Polthier iteration (Alg. 98) with corners fixed and side vertices sliding
//! on their side (Def. 55), and conjugated by Alg. 104 ([`super::conjugate_harmonic_map`]); the
//! conjugate boundary midpoints of side k then lie in planes ⟨d_k, x⟩ = o_k (as in
//! [`super::schwarz_p`]).
//!
//! **The box.** Side 0 and 3 give the bottom and top z = −o₀ and z = o₃: C = |o₃ + o₀|. Side 1
//! gives the face x = o₁, side 2 the face y = o₂, side 4 the mirror plane x + y = s, s = −√2 o₄,
//! of the half-turn line; the reflection (x, y) ↦ (s − y, s − x) in it maps the face y = o₂ to the
//! second x-face x = s − o₂, so A = |o₁ + o₂ − s|. The closing gap is ρ(t) − 1 = C/A − 1. The cell
//! of the periodic surface is 16 pentagon pieces in the box 2A × 2A × 2C; its area over
//! volume^{2/3}, 16·area/(8A²C)^{2/3} = 4·area/(A²C)^{2/3}, is scale-free and at the cube member
//! tends to Schwarz P's 2.3451 per unit cube ([`super::SCHWARZ_P_UNIT_CELL_AREA`]).

use std::f64::consts::SQRT_2;

use glam::DVec3;

use super::euclidean::{conjugate_harmonic_map, NonConformingConjugate};
use super::pentagon::pentagon_mesh;
use super::polygon_patch::{BoundaryLabel, PlanarPolygonMesh};
use super::root_bracket::{brent_root, BracketedRoot};
use super::schwarz::{constrained_area_gradient, mirror_planes, triangle_area, MirrorPlane};
use crate::error::{require_at_least, require_positive, Result};
use crate::harmonic::{
    domain_weights, harmonic_map_euclidean, pinkall_polthier_euclidean, EuclideanConstraint, HarmonicOptions,
};
use crate::mesh::SurfaceMesh;

/// The mesh and solver settings shared by every member of the family.
#[derive(Debug, Clone)]
pub struct BoxFamily {
    /// The planar pentagon mesh (proportions of the t = 1 pentagon; the same combinatorics for all t).
    pub reference: PlanarPolygonMesh,
    /// Its connectivity.
    pub mesh: SurfaceMesh,
    /// Harmonic-map steps of the Pinkall–Polthier iteration.
    pub steps: usize,
    /// Solver tolerance of each harmonic map.
    pub harmonic: HarmonicOptions,
}

impl BoxFamily {
    /// A family on a `triangles`-triangle pentagon mesh (≥ 7) with `steps` harmonic maps per member.
    pub fn new(triangles: usize, steps: usize) -> Result<BoxFamily> {
        require_at_least("steps", steps, 1)?;
        let reference = pentagon_mesh(triangles, [0.5, 1.0, 1.0, 0.5, SQRT_2])?;
        let mesh = SurfaceMesh::new(reference.positions.len(), reference.faces.clone())?;
        Ok(BoxFamily { reference, mesh, steps, harmonic: HarmonicOptions::default() })
    }
}

/// One member: the Dirichlet problem on the pentagon of edge length t, its conjugate and box.
#[derive(Debug, Clone)]
pub struct BoxMember {
    /// The contour parameter t (length of the hexagon's z edges).
    pub t: f64,
    /// The pentagon's corners P₀..P₄.
    pub corners: [DVec3; 5],
    /// M_{i+1}, the discrete Plateau solution.
    pub plateau: Vec<DVec3>,
    /// Largest constrained area gradient of M_{i+1}: distance from minimality.
    pub minimality_residual: f64,
    /// The non-conforming conjugate F*(M_i).
    pub conjugate: NonConformingConjugate,
    /// Σ of the conjugate triangles' areas.
    pub conjugate_area: f64,
    /// The five mirror planes, side k = P_k → P_{k+1}.
    pub planes: Vec<MirrorPlane>,
    /// The box's horizontal side A.
    pub width: f64,
    /// The box's height C.
    pub height: f64,
}

impl BoxMember {
    /// The closing gap ρ(t) − 1 = C/A − 1 (zero for the cube).
    pub fn closing_gap(&self) -> f64 {
        self.height / self.width - 1.0
    }

    /// Cell area over cell volume^{2/3}: 4·area/(A²C)^{2/3} (module doc).
    pub fn unit_cell_area(&self) -> f64 {
        4.0 * self.conjugate_area / (self.width * self.width * self.height).powf(2.0 / 3.0)
    }

    /// Largest slab width of the five planes over A (0: planar mirror sides).
    pub fn plane_width(&self) -> f64 {
        self.planes.iter().map(|p| p.width).fold(0.0, f64::max) / self.width
    }
}

/// The pentagon P₀..P₄ of parameter t (module doc).
pub fn box_pentagon(t: f64) -> [DVec3; 5] {
    let h = 0.5 * t;
    [DVec3::new(0.0, 0.0, h), DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::new(1.0, 1.0, h)]
}

/// The member of parameter t > 0.
pub fn box_member(family: &BoxFamily, t: f64) -> Result<BoxMember> {
    require_positive("t", t)?;
    let corners = box_pentagon(t);
    let directions: Vec<DVec3> = (0..5).map(|k| (corners[(k + 1) % 5] - corners[k]).normalize()).collect();
    let labels = &family.reference.labels;
    let on_contour = |l: &BoundaryLabel| match *l {
        BoundaryLabel::Interior => None,
        BoundaryLabel::Corner(k) => Some(corners[k]),
        BoundaryLabel::Side(k, s) => Some(corners[k].lerp(corners[(k + 1) % 5], s)),
    };
    // M_0: the harmonic extension of the boundary with the planar pentagon's cot weights.
    let planar: Vec<DVec3> = family.reference.positions.iter().map(|p| p.extend(0.0)).collect();
    let weights = domain_weights(&family.mesh, &planar)?;
    let fixed: Vec<EuclideanConstraint> = labels
        .iter()
        .map(|l| if *l == BoundaryLabel::Interior { EuclideanConstraint::Free } else { EuclideanConstraint::Fixed })
        .collect();
    let start: Vec<DVec3> = labels.iter().map(|l| on_contour(l).unwrap_or(DVec3::ZERO)).collect();
    let initial = harmonic_map_euclidean(&family.mesh, &weights, &fixed, &start, family.harmonic)?.image;
    let constraints: Vec<EuclideanConstraint> = labels
        .iter()
        .map(|l| match *l {
            BoundaryLabel::Interior => EuclideanConstraint::Free,
            BoundaryLabel::Corner(_) => EuclideanConstraint::Fixed,
            BoundaryLabel::Side(k, _) => EuclideanConstraint::Line(directions[k]),
        })
        .collect();
    let pp = pinkall_polthier_euclidean(&family.mesh, &constraints, &initial, family.steps, family.harmonic)?;
    let minimality_residual = constrained_area_gradient(&family.mesh, &pp.image, &constraints)?;
    let conjugate = conjugate_harmonic_map(&family.mesh, &pp.domain, &pp.image)?;
    let conjugate_area = conjugate.corners.iter().map(|&c| triangle_area(c)).sum();
    let planes = mirror_planes(&family.mesh, labels, &conjugate, &directions)?;
    let o: Vec<f64> = planes.iter().map(|p| p.offset).collect();
    let s = -SQRT_2 * o[4];
    Ok(BoxMember {
        t,
        corners,
        plateau: pp.image,
        minimality_residual,
        conjugate,
        conjugate_area,
        width: (o[1] + o[2] - s).abs(),
        height: (o[3] + o[0]).abs(),
        planes,
    })
}

/// The cube member: Brent's root of the closing gap in t ∈ [lo, hi] to `tolerance`, and the
/// member there.
pub fn cube_member(family: &BoxFamily, lo: f64, hi: f64, tolerance: f64) -> Result<(BracketedRoot, BoxMember)> {
    let root = brent_root(|t| Ok(box_member(family, t)?.closing_gap()), lo, hi, tolerance, 60)?;
    Ok((root, box_member(family, root.x)?))
}

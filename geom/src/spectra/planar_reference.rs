//! Smooth reference spectra for minimal surfaces given by Weierstrass data (not in the thesis): in
//! the conformal parameter w the Jacobi operator is L = Λ⁻²(−Δ₀ − V) with V = 8|g′|²/(1 + |g|²)²
//! and Λ² the conformal factor (derivation in [`crate::surfaces::WeierstrassData`]), so the
//! Dirichlet eigenvalues of L on X(Ω) are those of the planar weighted problem
//!
//! ```text
//! −Δ₀ φ − V φ = μ Λ² φ  in Ω,   φ = 0 on ∂Ω,
//! ```
//!
//! solved here by P1 finite elements on a triangulation of Ω: (K − M_V) φ = μ M_Λ φ with the flat
//! cotan stiffness K (eq. 3.6 on the planar mesh) and the weighted mass matrices
//! ∫ V φ_i φ_j, ∫ Λ² φ_i φ_j by the edge-midpoint rule (exact for quadratics, so the quadrature
//! error is O(h²) like the P1 error). Eigenvalues converge at O(h²) from the planar mesh alone —
//! independent of any discrete surface in ℝ³.
//!
//! Mixed conditions: boundary vertices flagged free are unknowns like interior ones, which imposes
//! the natural (Neumann) condition ∂φ/∂ν = 0 there. A surface that is the double of X(Ω) across
//! a mirror curve X(Γ), Γ ⊂ ∂Ω (the n-noid portions), has eigenfunctions even or odd under the
//! mirror (it commutes with the Jacobi operator); restricted to Ω they are the Neumann-on-Γ and
//! the Dirichlet-on-Γ eigenfunctions, so the doubled spectrum is the union of the two
//! ([`planar_jacobi_spectrum_doubled`]).
//!
//! Torus domains (Costa's portion, [`planar_jacobi_spectrum_torus`]): the same P1 problem on a
//! triangulated domain of ℂ/(ℤ + iℤ). The planar formula needs each triangle in the plane, so
//! the stiffness takes the flat torus metric (edge lengths |wrap(w_q − w_p)|, the nearest lattice
//! translate) and the mass quadrature each triangle's unwrapped corners ([`TorusDomain`]); V and Λ²
//! are Λ-periodic, so evaluating them at unwrapped midpoints is exact. Interior vertices on the
//! cell's sides are ordinary unknowns: periodicity is the mesh's connectivity.

use nalgebra::Complex;

use crate::error::{GeomError, Result};
use crate::geometry::IntrinsicGeometry;
use crate::linalg::Triplet;
use crate::linalg::{shift_invert_eigen, LanczosOptions};
use crate::mesh::SurfaceMesh;
use crate::operators::{cotan_stiffness_triplets, InteriorVertices};
use crate::surfaces::{ParameterDomain, TorusDomain, WeierstrassData};

/// The lowest `count` Dirichlet eigenvalues μ of −Δ₀ − V = μ Λ² on `domain`, ascending.
pub fn planar_jacobi_spectrum(data: WeierstrassData, domain: &ParameterDomain, count: usize) -> Result<Vec<f64>> {
    planar_jacobi_spectrum_mixed(data, domain, &vec![false; domain.points.len()], count)
}

/// The lowest `count` eigenvalues of the doubled domain Ω ∪_Γ Ω (Γ = the boundary vertices
/// flagged in `mirror`, Dirichlet on the rest of ∂Ω): the union of the Neumann-on-Γ (even) and
/// Dirichlet-on-Γ (odd) spectra, ascending.
pub fn planar_jacobi_spectrum_doubled(
    data: WeierstrassData,
    domain: &ParameterDomain,
    mirror: &[bool],
    count: usize,
) -> Result<Vec<f64>> {
    let mut all = planar_jacobi_spectrum_mixed(data, domain, mirror, count)?;
    all.extend(planar_jacobi_spectrum(data, domain, count)?);
    all.sort_by(f64::total_cmp);
    all.truncate(count);
    Ok(all)
}

/// The lowest `count` eigenvalues μ of −Δ₀ − V = μ Λ² on `domain`, Dirichlet on the boundary
/// vertices except those flagged in `free` (natural condition there), ascending.
pub fn planar_jacobi_spectrum_mixed(
    data: WeierstrassData,
    domain: &ParameterDomain,
    free: &[bool],
    count: usize,
) -> Result<Vec<f64>> {
    data.validate()?;
    crate::error::require_at_least("count", count, 1)?;
    if free.len() != domain.points.len() {
        return Err(GeomError::InvalidParameter {
            name: "free",
            value: free.len().to_string(),
            reason: format!("needs one flag per domain vertex ({})", domain.points.len()),
        });
    }
    if let Some(i) = domain.points.iter().position(|&w| !data.conformal_factor(w).is_finite()) {
        return Err(GeomError::NonFinite { what: "Weierstrass data at a domain vertex (an end?)", index: i });
    }
    let flat = domain.flat_surface()?;
    let geometry = IntrinsicGeometry::from_positions(&flat.mesh, &flat.positions)?;
    let corners = |f: usize| domain.faces[f].map(|v| domain.points[v]);
    weighted_p1_spectrum(data, &flat.mesh, &geometry, &corners, free, count, Shift::GlobalRatio)
}

/// The lowest `count` Dirichlet eigenvalues μ of −Δ₀ − V = μ Λ² on a domain of the unit square
/// torus (Costa's portion: Dirichlet on the cut-off circles, periodic elsewhere), ascending. The
/// stiffness is the cotan matrix of the flat torus metric and the mass quadrature runs on each
/// triangle's unwrapped copy ([`TorusDomain`]); the data must be ℤ + iℤ-periodic (Costa's is).
pub fn planar_jacobi_spectrum_torus(data: WeierstrassData, domain: &TorusDomain, count: usize) -> Result<Vec<f64>> {
    data.validate()?;
    crate::error::require_at_least("count", count, 1)?;
    let mesh = domain.mesh()?;
    let geometry = domain.flat_geometry(&mesh)?;
    let corners = |f: usize| domain.corners(f);
    let free = vec![false; domain.points.len()];
    weighted_p1_spectrum(data, &mesh, &geometry, &corners, &free, count, Shift::PointwiseRatio)
}

/// The lower bound σ of the spectrum used as the shift-invert pole.
#[derive(Clone, Copy, PartialEq)]
enum Shift {
    /// −max V / min Λ² − 1 (the original bound; kept for the disk and doubled domains, whose
    /// baselines are byte-identical with it).
    GlobalRatio,
    /// −max (V/Λ²) − 1 over the quadrature points: also a bound (each quadrature term of
    /// Q − σS is K-part + (−V − σΛ²) b ≥ Λ² b > 0), much tighter when V and Λ² peak in different
    /// places (Costa: Λ² ~ |z|⁻⁴ at the planar end), so Lanczos converges in far fewer steps.
    PointwiseRatio,
}

/// (K − M_V) φ = μ M_Λ φ on `mesh` with the flat metric `geometry` and the planar corners of each
/// face (for the edge-midpoint quadrature), unknowns: interior vertices and those flagged `free`.
fn weighted_p1_spectrum(
    data: WeierstrassData,
    mesh: &SurfaceMesh,
    geometry: &IntrinsicGeometry,
    corners: &dyn Fn(usize) -> [Complex<f64>; 3],
    free: &[bool],
    count: usize,
    shift: Shift,
) -> Result<Vec<f64>> {
    let interior = unknown_vertices(mesh, free);
    if interior.len() < count {
        return Err(GeomError::InvalidParameter {
            name: "count",
            value: count.to_string(),
            reason: format!("the domain mesh has only {} interior vertices", interior.len()),
        });
    }
    let restrict = |(i, j, w): Triplet| Some((interior.index[i]?, interior.index[j]?, w));
    let mut q: Vec<Triplet> = cotan_stiffness_triplets(mesh, geometry).into_iter().filter_map(restrict).collect();
    let mut s = Vec::new();
    let (mut max_v, mut min_weight, mut max_ratio) = (0.0f64, f64::INFINITY, 0.0f64);
    for (f, face) in mesh.faces().iter().enumerate() {
        let w = corners(f);
        let area = 0.5 * ((w[1] - w[0]).conj() * (w[2] - w[0])).im.abs();
        for e in 0..3 {
            // Midpoint of the edge opposite corner e: basis values ½ at the edge's ends, 0 at e.
            let (a, b) = ((e + 1) % 3, (e + 2) % 3);
            let m = 0.5 * (w[a] + w[b]);
            let (v, weight) = (data.jacobi_potential(m), data.conformal_factor(m));
            if !(v.is_finite() && weight.is_finite() && weight > 0.0) {
                return Err(GeomError::NonFinite {
                    what: "Weierstrass data on the domain (an end inside?)",
                    index: face[a],
                });
            }
            max_v = max_v.max(v);
            min_weight = min_weight.min(weight);
            max_ratio = max_ratio.max(v / weight);
            for (i, j) in [(a, a), (a, b), (b, a), (b, b)] {
                let (Some(ri), Some(rj)) = (interior.index[face[i]], interior.index[face[j]]) else { continue };
                let basis = 0.25 * area / 3.0;
                q.push((ri, rj, -v * basis));
                s.push((ri, rj, weight * basis));
            }
        }
    }
    // σ below the spectrum (K ≥ 0 and V ≤ max V·Λ²/min Λ²), so Q − σS is positive definite.
    let sigma = match shift {
        Shift::GlobalRatio => -max_v / min_weight - 1.0,
        Shift::PointwiseRatio => -max_ratio - 1.0,
    };
    let pairs = shift_invert_eigen(&q, &s, interior.len(), sigma, count, &LanczosOptions::default())?;
    Ok(pairs.values)
}

/// The unknowns: interior vertices and the boundary vertices flagged free.
fn unknown_vertices(mesh: &SurfaceMesh, free: &[bool]) -> InteriorVertices {
    let mut index = vec![None; mesh.vertex_count()];
    let mut vertices = Vec::new();
    for (v, slot) in index.iter_mut().enumerate() {
        if free[v] || !mesh.is_boundary_vertex(v) {
            *slot = Some(vertices.len());
            vertices.push(v);
        }
    }
    InteriorVertices { index, vertices }
}

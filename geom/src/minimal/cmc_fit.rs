//! The constant of Def. 113 fitted to a given surface, and how far the surface is from being
//! discrete CMC: with a_p = ∇_p area (eq. 4.3) and V_p = ∇_p vol (eq. 4.5) over the interior
//! vertices, the least-squares constant is
//!
//! ```text
//! H = Σ_p ⟨a_p, V_p⟩ / Σ_p |V_p|²,      residual_p = |a_p − H V_p|.
//! ```
//!
//! At interior vertices V_p does not depend on the origin (Remark 80), so neither does H. H is in
//! the thesis' normalization (κ₁ + κ₂ = twice the geometric mean curvature; 1/a on a cylinder of
//! radius a with outward orientation) and is what [`crate::spectra::JacobiOperator::new`] expects.
//! For a minimal surface pass H = 0 and read [`CmcFit::residual_for`].

use glam::DVec3;

use crate::error::{GeomError, Result};
use crate::mesh::Surface;
use crate::operators::{area_gradient, volume_gradient, InteriorVertices};

/// The fitted constant of Def. 113 and the residuals.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CmcFit {
    /// Least-squares H with ∇area ≈ H ∇vol at the interior vertices.
    pub mean_curvature: f64,
    /// max_p |∇_p area − H ∇_p vol| at the fitted H.
    pub max_residual: f64,
    /// max_p |∇_p area| (the minimality residual, H = 0).
    pub max_area_gradient: f64,
    /// A length scale of the surface: the diameter of its vertex bounding box. Residuals are
    /// naturally compared with it (∇area has the units of a length).
    pub scale: f64,
}

impl CmcFit {
    /// Fits H to the interior vertices of `surface`.
    pub fn of(surface: &Surface) -> Result<Self> {
        let interior = free_vertices(surface)?;
        if let Some(i) = surface.positions.iter().position(|p| !p.is_finite()) {
            return Err(GeomError::NonFinite { what: "positions", index: i });
        }
        let a = area_gradient(&surface.mesh, &surface.positions);
        let v = volume_gradient(&surface.mesh, &surface.positions);
        let (num, den) =
            interior.vertices.iter().fold((0.0, 0.0), |(n, d), &p| (n + a[p].dot(v[p]), d + v[p].length_squared()));
        let mean_curvature = if den > 0.0 { num / den } else { 0.0 };
        let max_of = |f: &dyn Fn(usize) -> f64| interior.vertices.iter().map(|&p| f(p)).fold(0.0, f64::max);
        Ok(CmcFit {
            mean_curvature,
            max_residual: max_of(&|p| (a[p] - mean_curvature * v[p]).length()),
            max_area_gradient: max_of(&|p| a[p].length()),
            scale: bounding_diameter(&surface.positions),
        })
    }

    /// max_p |∇_p area − h ∇_p vol| for a prescribed constant `h` (e.g. 0 for minimal surfaces).
    pub fn residual_for(surface: &Surface, h: f64) -> f64 {
        let interior = InteriorVertices::of(&surface.mesh);
        let a = area_gradient(&surface.mesh, &surface.positions);
        let v = volume_gradient(&surface.mesh, &surface.positions);
        interior.vertices.iter().map(|&p| (a[p] - h * v[p]).length()).fold(0.0, f64::max)
    }
}

/// The interior vertices of `surface`, an error if there is none (nothing to vary or fit).
pub(crate) fn free_vertices(surface: &Surface) -> Result<InteriorVertices> {
    let interior = InteriorVertices::of(&surface.mesh);
    if interior.is_empty() {
        return Err(GeomError::InvalidParameter {
            name: "surface",
            value: format!("{} vertices", surface.mesh.vertex_count()),
            reason: "has no interior vertex".into(),
        });
    }
    Ok(interior)
}

/// Diameter of the axis-aligned bounding box of `points` (0 for an empty set).
pub(crate) fn bounding_diameter(points: &[DVec3]) -> f64 {
    let Some(&first) = points.first() else { return 0.0 };
    let (lo, hi) = points.iter().fold((first, first), |(lo, hi), &p| (lo.min(p), hi.max(p)));
    (hi - lo).length()
}

//! The Delaunay-type surfaces of the `gallery` kind (thesis §5.1, Fig. 5.2), a child module of
//! `gallery` (it fills the parent's `Prepared` and reads its parameters):
//!
//! - `alternating_cylinder`: the second example of Fig. 5.2 (radii a and b alternating with the
//!   parity of j + ℓ, b solved by geom so that Def. 113 holds with one H at both vertex types),
//!   k sectors, ring spacing e = L/rings with rings ≈ L·k/(2πa) (square quads). It converges to
//!   the smooth cylinder of radius a (b → a, H → 1/a at O(1/k²)), so its spectrum of
//!   Q = Q^a − H Q^V (Prop. 153/154) is compared with −Δ − 1/a², λ = (πj/L)² + (m² − 1)/a².
//!   The surface is exactly discrete CMC (no Newton): H is the solved constant, checked against
//!   the least-squares fit over every interior vertex.
//! - `unduloid`: the smooth unduloid of bulge radius B = `radius` and neck radius n = `neck`
//!   (geom::surfaces::Unduloid, closed form in the conformal meridian parameter t), the portion
//!   t ∈ [−τ, τ], τ = `periods`·T/2 (T the conformal period; bulge at t = 0), sampled on k
//!   sectors × round(2τk/2π) rings (square quads in the conformal metric), then made discrete CMC
//!   with the same boundary and the smooth H = 2/(n + B) of Def. 113 held fixed: normal-gauge
//!   Newton, and with `relaxation = "full"` Levenberg–Marquardt with every vertex free
//!   (∇area = H∇vol to 1e-12·scale). Reference: the Sturm–Liouville spectrum of −Δ − |A|² per
//!   angular mode m with Dirichlet ends (geom::spectra::unduloid_eigenvalues by Chebyshev
//!   collocation; geom's tests check it against shooting and the cylinder). An integer
//!   `periods` puts both ends at necks or bulges, where the axial translation's Jacobi field
//!   ⟨e_z, N⟩ (odd in t, vanishing where r′ = 0) is a Dirichlet zero mode: the index is not
//!   defined and the reference's λ = ±1e-13 would count at random, so such portions are rejected.

use std::f64::consts::TAU;

use geom::minimal::{full_critical_point, normal_gauge_critical_point, CmcFit, NewtonOptions};
use geom::spectra::unduloid_eigenvalues;
use geom::surfaces::{AlternatingCylinder, Unduloid};

use super::{cylinder_rings, length, GalleryParams, GallerySurface, Prepared, Reference, Relaxation};
use polycmc_engine::kind::{require, KindError, Rejection};

/// The discrete surface of a Delaunay-type gallery entry at `resolution` sectors.
pub(super) fn prepare(p: &GalleryParams, resolution: usize) -> Result<Prepared, KindError> {
    if p.surface == GallerySurface::Unduloid {
        return discrete_unduloid(p, resolution);
    }
    let rings = cylinder_rings(p, resolution);
    let c = AlternatingCylinder::solve(p.radius, length(p) / rings as f64, resolution)?;
    let surface = c.surface(rings)?;
    // The fit over all interior vertices is independent of the two-vertex solve.
    let h = CmcFit::of(&surface)?.mean_curvature;
    Ok(Prepared { surface, h, expected_h: c.mean_curvature, newton_steps: 0, tangential_residual: 0.0 })
}

/// The smooth unduloid of the parameters and its portion [−τ, τ].
fn unduloid_portion(p: &GalleryParams) -> Result<(Unduloid, f64), KindError> {
    let u = Unduloid::new(p.neck, p.radius)?;
    let tau = 0.5 * p.periods * u.period();
    Ok((u, tau))
}

/// Rings of the portion at k sectors: conformal step ≈ 2π/k.
fn unduloid_rings(tau: f64, k: usize) -> usize {
    ((2.0 * tau * k as f64 / TAU).round() as usize).max(2)
}

/// Interior vertices of the unduloid grid (for the work estimate; 0 if the parameters are bad).
pub(super) fn unduloid_vertices(p: &GalleryParams) -> f64 {
    unduloid_portion(p).map_or(0.0, |(_, tau)| (p.resolution * unduloid_rings(tau, p.resolution)) as f64)
}

/// Sample, normal-gauge Newton at the smooth H, optionally Levenberg–Marquardt with all vertices free.
fn discrete_unduloid(p: &GalleryParams, k: usize) -> Result<Prepared, KindError> {
    let (u, tau) = unduloid_portion(p)?;
    let start = u.sample(-tau, tau, k, unduloid_rings(tau, k))?;
    let h = u.mean_curvature();
    let c = normal_gauge_critical_point(&start, h, &NewtonOptions::default())?;
    let mut prepared = Prepared {
        surface: c.surface,
        h,
        expected_h: h,
        newton_steps: c.residuals.len() - 1,
        tangential_residual: c.tangential_residual,
    };
    if p.relaxation == Relaxation::Full {
        // Measured: 24 accepted steps at k = 16, 80 at k = 32 (the vertices slide along the
        // meridian through the slow tangential cluster); 300 leaves room.
        let f = full_critical_point(&prepared.surface, h, &NewtonOptions { tolerance: 1e-12, max_steps: 300 })?;
        prepared.newton_steps += f.residuals.len() - 1;
        prepared.tangential_residual = *f.residuals.last().unwrap_or(&0.0);
        prepared.surface = f.surface;
    }
    Ok(prepared)
}

/// The lowest `modes` eigenvalues of the smooth unduloid portion (multiplicity expanded), labelled
/// by (j, m) with j = 1 the ground state of each angular mode (as for the cylinder).
pub(super) fn unduloid_references(p: &GalleryParams) -> Result<Vec<Reference>, KindError> {
    let (u, tau) = unduloid_portion(p)?;
    // m ≤ modes/2 + 1 and j ≤ modes/2 + 1 contain the lowest `modes` (each m ≥ 1 counts twice, λ
    // grows in both j and m).
    let reach = p.modes / 2 + 2;
    let modes = unduloid_eigenvalues(&u, -tau, tau, reach, reach, false)?;
    let mut list: Vec<Reference> = modes
        .iter()
        .flat_map(|m| {
            std::iter::repeat_n(
                Reference { label: format!("j={},m={}", m.j + 1, m.m), lambda: m.lambda },
                m.multiplicity,
            )
        })
        .collect();
    list.truncate(p.modes);
    Ok(list)
}

/// Parameter checks of the Delaunay-type surfaces (beyond the gallery's common ones).
pub(super) fn validate(p: &GalleryParams) -> Result<(), Rejection> {
    require(
        p.surface != GallerySurface::Unduloid || (p.neck > 0.0 && p.neck <= p.radius && p.neck >= 1e-3 * p.radius),
        "neck",
        "unduloid: need 1e-3·radius ≤ neck ≤ radius (radius is the bulge; neck = radius is the cylinder)",
    )?;
    require(
        p.surface != GallerySurface::Unduloid || (p.periods > 0.0 && p.periods <= 4.0),
        "periods",
        "unduloid: portion length in conformal periods, in (0, 4]",
    )?;
    require(
        p.surface != GallerySurface::Unduloid || (p.periods - p.periods.round()).abs() > 1e-3,
        "periods",
        "unduloid: an integer number of periods ends at necks/bulges, where the translation ⟨e_z, N⟩ is a zero mode",
    )?;
    require(
        p.surface != GallerySurface::AlternatingCylinder
            || (p.resolution.is_multiple_of(2) && (!p.observed_order || p.resolution.is_multiple_of(4))),
        "resolution",
        "alternating_cylinder needs an even number of sectors (and of the half resolution with observed_order)",
    )
}

#[cfg(test)]
mod tests {
    use super::super::Gallery;
    use super::*;
    use polycmc_engine::kind::ExperimentKind;

    fn params(text: &str) -> GalleryParams {
        toml::from_str(text).unwrap()
    }

    /// Each bad Delaunay-type parameter is rejected naming its key; good ones pass.
    #[test]
    fn delaunay_parameters_are_validated() {
        let key = |t: &str| Gallery::validate(&params(t)).err().and_then(|r| r.key);
        assert_eq!(
            key("surface = \"alternating_cylinder\"\nresolution = 10\nobserved_order = true").as_deref(),
            Some("resolution")
        );
        assert_eq!(key("surface = \"alternating_cylinder\"\nresolution = 9").as_deref(), Some("resolution"));
        assert_eq!(key("surface = \"unduloid\"\nneck = 1.5\nradius = 1.0").as_deref(), Some("neck"));
        assert_eq!(key("surface = \"unduloid\"\nperiods = 1.0").as_deref(), Some("periods"));
        assert_eq!(key("surface = \"unduloid\"\nperiods = 0.0").as_deref(), Some("periods"));
        assert_eq!(key("surface = \"unduloid\"\nperiods = 0.8\nneck = 0.5"), None);
        assert_eq!(key("surface = \"alternating_cylinder\"\nresolution = 16\nobserved_order = true"), None);
    }
}

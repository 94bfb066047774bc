//! Symmetric compact portions of the Jorge–Meeks n-noid (f = 1/(wⁿ − 1)², g = w^{n−1}; thesis
//! §6.5 uses the trinoid n = 3), with the point map in closed form.
//!
//! **Closed form.** With ω_k = e^{2πik/n} the ends and s(w) = (wⁿ − 1)/(w − ω) (so s(ω) = n/ω,
//! s′(ω) = n(n − 1)/(2ω²)), each component P(w)/(wⁿ − 1)² of the Weierstrass form (P₁ =
//! ½(1 − w^{2n−2}), P₂ = (i/2)(1 + w^{2n−2}), P₃ = w^{n−1}, all of degree < 2n) has the partial
//! fractions Σ_k a_k/(w − ω_k)² + b_k/(w − ω_k) with
//!
//! ```text
//! a = P(ω)/s(ω)² = P(ω) ω²/n²,   b = (P/s²)′(ω) = P′(ω) ω²/n² − (n − 1) P(ω) ω/n²,
//! ```
//!
//! so ∫Φ = Σ_k −a_k/(w − ω_k) + b_k log(w − ω_k). The residues b_k are real (the n-noid has no
//! real periods; e.g. n = 3: b = −(2/9) ω̄_k in the x-y plane, b₃ = 0), so Re(b log(w − ω)) =
//! b ln|w − ω| is single valued and X(w) = Re ∫₀^w Φ is elementary on the whole sphere minus the
//! ends — no quadrature path has to avoid the holes.
//!
//! **Symmetry.** Besides the rotations w ↦ ω_k w (g ↦ ω̄_k g: the rotation by −2πk/n about the
//! x₃-axis) and w ↦ w̄, the inversion w ↦ 1/w̄ maps g to 1/ḡ, i.e. N = (N₁, N₂, N₃) to (N₁, N₂, −N₃): it is the
//! reflection in a horizontal plane, fixing the unit circle. Since Re(1/(e^{iα} − 1)) = −½, the
//! third coordinate X₃ = Re(−1/(n(wⁿ − 1))) − 1/n is −1/(2n) on |w| = 1, so X + (0, 0, 1/(2n))
//! satisfies X(1/w̄) = (X₁, X₂, −X₃)(w).
//!
//! **Portion.** The ends are cut off by the disks bounded by the circles |w − cω_k| = ρ with
//! c = √(1 + ρ²): orthogonal to the unit circle, hence invariant under the inversion, so the
//! portion (the sphere minus the n disks) has the full symmetry: dihedral of order 2n times the
//! mirror. It is the lower piece L = {|w| ≤ 1} minus the disks, doubled across the unit-circle
//! arcs. L is 2n copies of the fundamental region F = {0 ≤ arg w ≤ π/n, |w| ≤ 1, |w − c| ≥ ρ}, a
//! curvilinear quadrilateral with corners 0, c − ρ, e^{iθ}, e^{iπ/n} (θ = arctan ρ: the hole
//! circle meets the unit circle at e^{±iθ}; F needs θ < π/n, i.e. ρ < tan(π/n)), meshed by a
//! Coons patch on an N × N grid.

use std::collections::HashMap;
use std::f64::consts::PI;

use glam::DVec3;
use nalgebra::Complex;

use super::parameter_domain::ParameterDomain;
use crate::error::{require_at_least, require_positive, GeomError, Result};
use crate::mesh::Surface;

type C = Complex<f64>;

/// X(w) = Re ∫₀^w Φ of the n-noid in closed form (X(0) = 0; see the module doc).
pub(crate) fn jorge_meeks_point(n: usize, w: C) -> DVec3 {
    let primitive = |z: C| -> [f64; 3] {
        let mut sum = [0.0; 3];
        for k in 0..n {
            let omega = C::from_polar(1.0, 2.0 * PI * k as f64 / n as f64);
            let d = z - omega;
            for (c, (p, dp)) in noid_numerators(n, omega).into_iter().enumerate() {
                let nn = (n * n) as f64;
                let a = p * omega * omega / nn;
                let b = dp * omega * omega / nn - (n - 1) as f64 * p * omega / nn;
                sum[c] += (-a / d).re + b.re * d.norm().ln();
            }
        }
        sum
    };
    let (x, o) = (primitive(w), primitive(C::new(0.0, 0.0)));
    DVec3::new(x[0] - o[0], x[1] - o[1], x[2] - o[2])
}

/// (P(ω), P′(ω)) for the three numerators P₁ = ½(1 − w^{2n−2}), P₂ = (i/2)(1 + w^{2n−2}),
/// P₃ = w^{n−1} of Φ·(wⁿ − 1)².
fn noid_numerators(n: usize, omega: C) -> [(C, C); 3] {
    let m = (n - 1) as f64;
    let (g2, dg2) = (omega.powu(2 * n as u32 - 2), 2.0 * m * omega.powu(2 * n as u32 - 3));
    let (half, i_half) = (C::new(0.5, 0.0), C::new(0.0, 0.5));
    let one = C::new(1.0, 0.0);
    [
        (half * (one - g2), -half * dg2),
        (i_half * (one + g2), i_half * dg2),
        (omega.powu(n as u32 - 1), m * omega.powu(n as u32 - 2)),
    ]
}

/// A symmetric portion of the n-noid: the lower parameter piece L and the doubled surface.
#[derive(Debug, Clone)]
pub struct NoidPortion {
    /// Number of ends n.
    pub ends: usize,
    /// Radius ρ of the cut-off circles |w − cω_k| = ρ, c = √(1 + ρ²).
    pub hole_radius: f64,
    /// The lower piece L = {|w| ≤ 1} minus the cut-off disks.
    pub lower: ParameterDomain,
    /// Per vertex of `lower`: on the mirror, i.e. on the unit circle and not on a hole circle
    /// (free/Neumann for the even modes of the doubled problem).
    pub mirror: Vec<bool>,
    /// The sampled surface X(L) ∪ reflection, vertices of L first (shifted so that the mirror
    /// plane is x₃ = 0), then the reflected copies of the vertices not on the unit circle.
    pub surface: Surface,
}

/// The symmetric n-noid portion with cut-off radius `hole_radius` and `resolution` grid
/// intervals per side of the fundamental region. Errors: n < 2, resolution < 1, ρ ∉ (0, tan(π/n)).
pub fn noid_portion(ends: usize, hole_radius: f64, resolution: usize) -> Result<NoidPortion> {
    require_at_least("ends", ends, 2)?;
    require_at_least("resolution", resolution, 1)?;
    require_positive("hole_radius", hole_radius)?;
    let limit = (PI / ends as f64).tan();
    if hole_radius >= limit {
        return Err(GeomError::InvalidParameter {
            name: "hole_radius",
            value: hole_radius.to_string(),
            reason: format!("the cut-off disks overlap for ρ ≥ tan(π/n) = {limit}"),
        });
    }
    let (lower, on_circle, on_hole) = lower_piece(ends, hole_radius, resolution);
    let mirror = on_circle.iter().zip(&on_hole).map(|(&c, &h)| c && !h).collect();
    let surface = doubled_surface(ends, &lower, &on_circle)?;
    Ok(NoidPortion { ends, hole_radius, lower, mirror, surface })
}

/// Vertices of L and its faces, with per-vertex flags (on the unit circle, on a hole circle).
fn lower_piece(n: usize, rho: f64, m: usize) -> (ParameterDomain, Vec<bool>, Vec<bool>) {
    let grid = fundamental_grid(n, rho, m);
    let idx = |i: usize, j: usize| j * (m + 1) + i;
    let mut cell_faces = Vec::new();
    for j in 0..m {
        for i in 0..m {
            cell_faces.push([idx(i, j), idx(i + 1, j), idx(i + 1, j + 1)]);
            cell_faces.push([idx(i, j), idx(i + 1, j + 1), idx(i, j + 1)]);
        }
    }
    let flags: Vec<(bool, bool)> = (0..=m).flat_map(|j| (0..=m).map(move |i| (j == m, i == m))).collect();
    let mut merged = MergedPoints::default();
    let (mut faces, mut on_circle, mut on_hole) = (Vec::new(), Vec::new(), Vec::new());
    for k in 0..n {
        let rotation = C::from_polar(1.0, 2.0 * PI * k as f64 / n as f64);
        for mirrored in [false, true] {
            let map: Vec<usize> = grid
                .iter()
                .zip(&flags)
                .map(|(&w, &(c, h))| {
                    let id = merged.insert(rotation * if mirrored { w.conj() } else { w });
                    if id == on_circle.len() {
                        on_circle.push(c);
                        on_hole.push(h);
                    }
                    id
                })
                .collect();
            faces.extend(cell_faces.iter().map(|f| {
                let g = f.map(|v| map[v]);
                if mirrored {
                    [g[0], g[2], g[1]]
                } else {
                    g
                }
            }));
        }
    }
    (ParameterDomain { points: merged.points, faces }, on_circle, on_hole)
}

/// The Coons patch of the fundamental region F on the (m + 1)² grid, row-major in (v, u).
fn fundamental_grid(n: usize, rho: f64, m: usize) -> Vec<C> {
    let beta = PI / n as f64;
    let theta = rho.atan();
    let c = (1.0 + rho * rho).sqrt();
    let bottom = |u: f64| C::new(u * (c - rho), 0.0);
    let right = |v: f64| C::new(c, 0.0) + C::from_polar(rho, PI - v * (0.5 * PI - theta));
    let top = |u: f64| C::from_polar(1.0, beta + u * (theta - beta));
    let left = |v: f64| C::from_polar(v, beta);
    super::coons_patch::coons_grid(m, bottom, right, top, left)
}

/// Points merged when they coincide to 1e-10 (the copies of F share their straight sides).
#[derive(Default)]
pub(crate) struct MergedPoints {
    pub(crate) points: Vec<C>,
    cells: HashMap<(i64, i64), Vec<usize>>,
}

impl MergedPoints {
    const TOLERANCE: f64 = 1e-10;
    const CELL: f64 = 1e-8;

    pub(crate) fn insert(&mut self, w: C) -> usize {
        let key = ((w.re / Self::CELL).floor() as i64, (w.im / Self::CELL).floor() as i64);
        for dx in -1..=1 {
            for dy in -1..=1 {
                if let Some(ids) = self.cells.get(&(key.0 + dx, key.1 + dy)) {
                    if let Some(&id) = ids.iter().find(|&&id| (self.points[id] - w).norm() < Self::TOLERANCE) {
                        return id;
                    }
                }
            }
        }
        let id = self.points.len();
        self.points.push(w);
        self.cells.entry(key).or_default().push(id);
        id
    }
}

/// X(L) (mirror plane x₃ = 0) glued to its reflection along the unit-circle vertices.
fn doubled_surface(n: usize, lower: &ParameterDomain, on_circle: &[bool]) -> Result<Surface> {
    let shift = DVec3::new(0.0, 0.0, 0.5 / n as f64);
    let mut positions: Vec<DVec3> = lower.points.iter().map(|&w| jorge_meeks_point(n, w) + shift).collect();
    let mut twin = vec![0usize; lower.points.len()];
    for (v, &on) in on_circle.iter().enumerate() {
        twin[v] = if on {
            v
        } else {
            let p = positions[v];
            positions.push(DVec3::new(p.x, p.y, -p.z));
            positions.len() - 1
        };
    }
    let mut faces = lower.faces.clone();
    faces.extend(lower.faces.iter().map(|f| [twin[f[0]], twin[f[2]], twin[f[1]]]));
    Surface::new(positions, faces)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::surfaces::WeierstrassData;

    /// The closed form equals the Gauss–Legendre quadrature of Φ along [0, w] (64 panels: error
    /// ~(|w|/(64 d))¹⁶ ≪ 1e-14 at distance d ≥ 0.1 from the ends) to 1e-12 for n = 2, 3, 4, at
    /// points in the unit disk on both sides of every branch cut of log(w − ω_k); and off the
    /// disk (where the segment would pass near an end) its central difference (ε = 1e-5,
    /// truncation ~ε² |X‴| ≲ 1e-8) equals Re Φ, proving the residues real.
    #[test]
    fn closed_form_matches_quadrature_and_form() {
        for n in [2usize, 3, 4] {
            let data = WeierstrassData::JorgeMeeks { ends: n };
            for w in [C::new(0.3, 0.4), C::new(0.85, -0.01), C::new(0.85, 0.01), C::new(-0.6, -0.5)] {
                let (closed, quad) = (jorge_meeks_point(n, w), data.integrate_form(w, 64));
                assert!((closed - quad).length() < 1e-12, "n={n} {w}: {closed} {quad}");
            }
            for w in [C::new(1.4, 0.3), C::new(-2.0, 1.1), C::new(0.2, -1.7)] {
                let eps = 1e-5;
                let du = (jorge_meeks_point(n, w + eps) - jorge_meeks_point(n, w - eps)) / (2.0 * eps);
                let phi = data.form(w);
                let expect = DVec3::new(phi[0].re, phi[1].re, phi[2].re);
                assert!((du - expect).length() < 1e-7 * (1.0 + expect.length()), "n={n} {w}: {du} {expect}");
            }
        }
    }

    /// X(1/w̄) is the mirror image (x₁, x₂, −x₃ − 1/n) of X(w) (inversion = reflection in the plane
    /// x₃ = −1/(2n)), and the rotation w ↦ e^{2πi/n} w is the rotation by −2π/n (g ↦ ω̄g):
    /// identities of the closed form to 1e-13.
    #[test]
    fn inversion_is_the_mirror_and_rotation_the_rotation() {
        for n in [2usize, 3, 5] {
            let w = C::new(0.41, 0.27);
            let (x, y) = (jorge_meeks_point(n, w), jorge_meeks_point(n, w.conj().inv()));
            let z0 = -0.5 / n as f64;
            assert!((y - DVec3::new(x.x, x.y, 2.0 * z0 - x.z)).length() < 1e-13, "{n}: {x} {y}");
            let turn = -2.0 * PI / n as f64;
            let r = jorge_meeks_point(n, C::from_polar(1.0, -turn) * w);
            let expect = DVec3::new(x.x * turn.cos() - x.y * turn.sin(), x.x * turn.sin() + x.y * turn.cos(), x.z);
            assert!((r - expect).length() < 1e-13, "{n}: {r} {expect}");
        }
    }

    /// The trinoid portion is a sphere with n holes (Euler characteristic 2 − n, n boundary
    /// loops), its lower piece is counter-clockwise with area equal to the exact area of the
    /// unit disk minus n lenses (lens area of orthogonal circles: ρ² (π/2 − θ) + θ − ρ, θ =
    /// arctan ρ, by the two circular segments) up to the polygon-vs-arc error O(h²) (0.3% at
    /// 16 intervals), and the doubled vertices on the mirror lie in the plane x₃ = 0 (1e-15).
    #[test]
    fn portion_is_symmetric_sphere_with_holes() {
        let (n, rho, m) = (3, 0.35, 16);
        let p = noid_portion(n, rho, m).unwrap();
        let mesh = &p.surface.mesh;
        assert_eq!(mesh.euler_characteristic(), 2 - n as i64);
        assert_eq!(mesh.boundary_loops().len(), n);
        let mut area = 0.0;
        for f in &p.lower.faces {
            let (a, b, c) = (p.lower.points[f[0]], p.lower.points[f[1]], p.lower.points[f[2]]);
            let signed = 0.5 * ((b - a).conj() * (c - a)).im;
            assert!(signed > 0.0);
            area += signed;
        }
        let theta = rho.atan();
        let lens = rho * rho * (0.5 * PI - theta) + theta - rho;
        let exact = PI - n as f64 * lens;
        assert!((area - exact).abs() < 3e-3 * exact, "{area} vs {exact}");
        for (v, &m) in p.mirror.iter().enumerate() {
            if m {
                assert!(p.surface.positions[v].z.abs() < 1e-15 && (p.lower.points[v].norm() - 1.0).abs() < 1e-15);
            }
        }
        assert!(noid_portion(3, 3f64.sqrt(), 4).is_err() && noid_portion(1, 0.2, 4).is_err());
    }
}

//! Triangulated planar parameter domains Ω ⊂ ℂ for Weierstrass data: the vertices are complex
//! numbers w = u + iv, the faces counter-clockwise triangles.

use std::f64::consts::TAU;

use glam::DVec3;
use nalgebra::Complex;

use crate::error::{require_at_least, require_positive, Result};
use crate::mesh::Surface;

/// A triangulated planar domain.
#[derive(Debug, Clone, PartialEq)]
pub struct ParameterDomain {
    /// Vertices w = u + iv.
    pub points: Vec<Complex<f64>>,
    /// Counter-clockwise triangles.
    pub faces: Vec<[usize; 3]>,
}

impl ParameterDomain {
    /// The disk |w| ≤ `radius` by concentric rings: ring j = 1..=`rings` at radius j·radius/rings
    /// carries `base`·j equally spaced vertices (angle offset 0), the centre is vertex 0, and
    /// consecutive rings are zipped by angle. `base` = 6 gives nearly equilateral triangles;
    /// `base` = 8 keeps the symmetry w ↦ i w (Enneper's rotation by π/2) exactly. Edge lengths are
    /// ≈ radius/rings everywhere (unlike a polar grid).
    pub fn disk(radius: f64, rings: usize, base: usize) -> Result<Self> {
        require_positive("radius", radius)?;
        require_at_least("rings", rings, 1)?;
        require_at_least("base", base, 3)?;
        let mut points = vec![Complex::new(0.0, 0.0)];
        let mut starts = vec![0usize];
        for j in 1..=rings {
            starts.push(points.len());
            let rho = radius * j as f64 / rings as f64;
            let count = base * j;
            points.extend((0..count).map(|i| Complex::from_polar(rho, TAU * i as f64 / count as f64)));
        }
        let mut faces = Vec::new();
        for j in 1..=rings {
            let (inner_n, outer_n) = (if j == 1 { 1 } else { base * (j - 1) }, base * j);
            let inner = |i: usize| starts[j - 1] + i % inner_n;
            let outer = |i: usize| starts[j] + i % outer_n;
            if j == 1 {
                faces.extend((0..outer_n).map(|i| [0, outer(i), outer(i + 1)]));
                continue;
            }
            // Zip: advance along whichever ring has the smaller next angle (fractions of a turn).
            let (mut a, mut b) = (0usize, 0usize);
            while a < inner_n || b < outer_n {
                let next_inner = (a + 1) as f64 / inner_n as f64;
                let next_outer = (b + 1) as f64 / outer_n as f64;
                if b < outer_n && (a == inner_n || next_outer <= next_inner) {
                    faces.push([inner(a), outer(b), outer(b + 1)]);
                    b += 1;
                } else {
                    faces.push([inner(a), outer(b), inner(a + 1)]);
                    a += 1;
                }
            }
        }
        Ok(ParameterDomain { points, faces })
    }

    /// The domain itself as a flat surface in the plane z = 0 (for planar finite elements).
    pub fn flat_surface(&self) -> Result<Surface> {
        Surface::new(self.points.iter().map(|w| DVec3::new(w.re, w.im, 0.0)).collect(), self.faces.clone())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The ring disk is a valid disk (Euler characteristic 1, one boundary loop of base·rings
    /// vertices on |w| = r), counter-clockwise (every signed area > 0), and its area is that of the
    /// inscribed polygon sum, r²·(n/2)·sin(2π/n) for the outer n-gon (exact up to rounding, 1e-12).
    #[test]
    fn ring_disk_is_a_ccw_disk() {
        let d = ParameterDomain::disk(1.5, 6, 8).unwrap();
        let s = d.flat_surface().unwrap();
        let loops = s.mesh.boundary_loops();
        assert_eq!(loops.len(), 1);
        assert_eq!(loops[0].len(), 48);
        assert_eq!(s.mesh.vertex_count() as i64 - s.mesh.edge_count() as i64 + s.mesh.face_count() as i64, 1);
        let mut area = 0.0;
        for f in &d.faces {
            let (a, b, c) = (d.points[f[0]], d.points[f[1]], d.points[f[2]]);
            let signed = 0.5 * ((b - a).conj() * (c - a)).im;
            assert!(signed > 0.0);
            area += signed;
        }
        let n = 48.0;
        assert!((area - 1.5f64.powi(2) * 0.5 * n * (TAU / n).sin()).abs() < 1e-12, "{area}");
        assert!(ParameterDomain::disk(1.0, 0, 6).is_err());
    }
}

//! Triangulated domains on the unit square torus ℂ/(ℤ + iℤ) (the parameter domain of Costa's
//! surface, thesis §6.5): vertices are stored as representatives in the cell [−½, ½)², a triangle
//! may straddle the cell's sides, and its geometry is that of its *unwrapped* copy in ℂ — corner 0
//! at its representative, corners 1, 2 at the nearest lattice translate of theirs
//! (w₀ + wrap(w_k − w₀), wrap(d) = d − round(d)). Edges are shorter than ½, so the nearest translate
//! is the one the triangle means (the flat torus metric is the quotient of |dw|).

use nalgebra::Complex;

use crate::error::Result;
use crate::geometry::IntrinsicGeometry;
use crate::mesh::SurfaceMesh;

type C = Complex<f64>;

/// A triangulated domain on the unit square torus.
#[derive(Debug, Clone, PartialEq)]
pub struct TorusDomain {
    /// Vertex representatives w = u + iv with u, v ∈ [−½, ½).
    pub points: Vec<C>,
    /// Triangles, counter-clockwise in their unwrapped copies.
    pub faces: Vec<[usize; 3]>,
}

impl TorusDomain {
    /// The unwrapped corners of face `f`: w₀, w₀ + wrap(w₁ − w₀), w₀ + wrap(w₂ − w₀).
    pub fn corners(&self, f: usize) -> [C; 3] {
        let [a, b, c] = self.faces[f].map(|v| self.points[v]);
        [a, a + wrap(b - a), a + wrap(c - a)]
    }

    /// The connectivity (validated).
    pub fn mesh(&self) -> Result<SurfaceMesh> {
        SurfaceMesh::new(self.points.len(), self.faces.clone())
    }

    /// The flat torus metric on `mesh` (= [`Self::mesh`]): edge lengths |wrap(w_q − w_p)|.
    pub fn flat_geometry(&self, mesh: &SurfaceMesh) -> Result<IntrinsicGeometry> {
        let lengths = (0..mesh.edge_count())
            .map(|e| {
                let [p, q] = mesh.edge_vertices(e);
                wrap(self.points[q] - self.points[p]).norm()
            })
            .collect();
        IntrinsicGeometry::from_lengths(mesh, lengths)
    }
}

/// d minus the nearest lattice point (components in [−½, ½]).
pub(crate) fn wrap(d: C) -> C {
    C::new(d.re - d.re.round(), d.im - d.im.round())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two triangles across the seam u = ±½: unwrapped corners are the translates (exact), the
    /// flat metric gives the straddling edge length 0.2, not 0.8.
    #[test]
    fn straddling_triangle_is_unwrapped() {
        let d = TorusDomain {
            points: vec![C::new(0.4, 0.0), C::new(-0.4, 0.0), C::new(0.4, 0.2), C::new(-0.4, 0.2)],
            faces: vec![[0, 1, 3], [0, 3, 2]],
        };
        let expect = [C::new(0.4, 0.0), C::new(0.6, 0.0), C::new(0.6, 0.2)];
        assert!(d.corners(0).iter().zip(&expect).all(|(a, b)| (a - b).norm() < 1e-15), "{:?}", d.corners(0));
        let mesh = d.mesh().unwrap();
        let g = d.flat_geometry(&mesh).unwrap();
        assert!(g.edge_lengths.iter().all(|&l| (l - 0.2).abs() < 1e-15 || (l - 0.2 * 2f64.sqrt()).abs() < 1e-15));
        assert!((g.total_area() - 0.04).abs() < 1e-15);
    }
}

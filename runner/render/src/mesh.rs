//! The triangle meshes figures draw: vertex/face normals, edges, copies under a symmetry group
//! (one picture of a surface and its reflections), and non-conforming surfaces.
//!
//! **Symmetry.** A fundamental patch P and a finite group G of orthogonal maps give the surface
//! ⋃_{g∈G} g(P); an orientation-reversing g (det g = −1, a reflection) reverses the triangle
//! orientation so normals stay consistent. A vector field X on P continues as g·X (a displacement
//! field moves the copy g(P) by g·X); scalars are copied.
//!
//! **Non-conforming surfaces** (Definition 31 and the paragraph after it, §1.6.1): a
//! Crouzeix–Raviart map is linear on each triangle and continuous only at edge midpoints, so its
//! image is a set of triangles that meet at the midpoints of their common edges and may be
//! twisted against each other. Given the images m₀, m₁, m₂ of the three edge midpoints of a triangle
//! (mᵢ on the edge opposite vertex i), linearity gives the image of vertex i as
//! vᵢ = mⱼ + mₖ − mᵢ ({i, j, k} = {0, 1, 2}), since mⱼ + mₖ − mᵢ = ½(vᵢ+vₖ) + ½(vᵢ+vⱼ) − ½(vⱼ+vₖ).
//! The surface is drawn as these triangles, each with its own three corners and its edges
//! outlined, so the midpoint contacts are visible — the way the thesis draws discrete conjugates.

use glam::{DMat3, DVec3};

/// A triangle mesh (the vertex indices of each face counter-clockwise seen from its normal).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Mesh {
    /// Vertex positions.
    pub positions: Vec<DVec3>,
    /// Faces.
    pub faces: Vec<[usize; 3]>,
}

/// Why a set of generators does not give a finite symmetry group.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SymmetryError {
    /// A generator is not orthogonal (|MᵀM − I| > 1e-9).
    #[error("generator {0} is not an orthogonal matrix")]
    NotOrthogonal(usize),
    /// The closure exceeded the bound (the generators do not generate a finite group of that size).
    #[error("the generated group has more than {0} elements")]
    TooLarge(usize),
}

impl Mesh {
    /// A mesh from positions and faces.
    pub fn new(positions: Vec<DVec3>, faces: Vec<[usize; 3]>) -> Mesh {
        Mesh { positions, faces }
    }

    /// A triangle soup: every triangle gets its own three vertices.
    pub fn from_triangles(tris: &[[DVec3; 3]]) -> Mesh {
        let positions = tris.iter().flatten().copied().collect();
        let faces = (0..tris.len()).map(|t| [3 * t, 3 * t + 1, 3 * t + 2]).collect();
        Mesh { positions, faces }
    }

    /// The non-conforming surface with edge-midpoint images `midpoints[t] = [m₀, m₁, m₂]` (mᵢ on
    /// the edge opposite vertex i): one triangle vᵢ = mⱼ + mₖ − mᵢ per face (see the module doc).
    pub fn crouzeix_raviart(midpoints: &[[DVec3; 3]]) -> Mesh {
        let tris: Vec<[DVec3; 3]> =
            midpoints.iter().map(|[a, b, c]| [*b + *c - *a, *c + *a - *b, *a + *b - *c]).collect();
        Mesh::from_triangles(&tris)
    }

    /// Unit face normals (zero for degenerate faces).
    pub fn face_normals(&self) -> Vec<DVec3> {
        self.faces
            .iter()
            .map(|&[a, b, c]| {
                let p = &self.positions;
                (p[b] - p[a]).cross(p[c] - p[a]).normalize_or_zero()
            })
            .collect()
    }

    /// Area-weighted unit vertex normals (zero at isolated vertices).
    pub fn vertex_normals(&self) -> Vec<DVec3> {
        let mut n = vec![DVec3::ZERO; self.positions.len()];
        for &[a, b, c] in &self.faces {
            let p = &self.positions;
            let w = (p[b] - p[a]).cross(p[c] - p[a]);
            for v in [a, b, c] {
                n[v] += w;
            }
        }
        n.into_iter().map(|v| v.normalize_or_zero()).collect()
    }

    /// Face centroids.
    pub fn centroids(&self) -> Vec<DVec3> {
        self.faces.iter().map(|f| f.iter().map(|&v| self.positions[v]).sum::<DVec3>() / 3.0).collect()
    }

    /// Every edge once, as (smaller index, larger index), sorted.
    pub fn edges(&self) -> Vec<[usize; 2]> {
        let mut e: Vec<[usize; 2]> = self
            .faces
            .iter()
            .flat_map(|&[a, b, c]| [[a, b], [b, c], [c, a]])
            .map(|[i, j]| [i.min(j), i.max(j)])
            .collect();
        e.sort_unstable();
        e.dedup();
        e
    }

    /// Corners of the axis-aligned bounding box (∓∞ for an empty mesh).
    pub fn bounds(&self) -> (DVec3, DVec3) {
        let lo = self.positions.iter().fold(DVec3::splat(f64::INFINITY), |a, &b| a.min(b));
        let hi = self.positions.iter().fold(DVec3::splat(f64::NEG_INFINITY), |a, &b| a.max(b));
        (lo, hi)
    }

    /// Length of the bounding-box diagonal.
    pub fn diameter(&self) -> f64 {
        let (lo, hi) = self.bounds();
        if self.positions.is_empty() {
            0.0
        } else {
            (hi - lo).length()
        }
    }

    /// The union of the copies g(self), g ∈ `group`, in group order; reflections reverse the
    /// face orientation.
    pub fn replicate(&self, group: &[DMat3]) -> Mesh {
        let n = self.positions.len();
        let mut out = Mesh::default();
        for (k, g) in group.iter().enumerate() {
            out.positions.extend(self.positions.iter().map(|&p| *g * p));
            let flip = g.determinant() < 0.0;
            out.faces.extend(self.faces.iter().map(|&[a, b, c]| {
                let o = k * n;
                if flip {
                    [a + o, c + o, b + o]
                } else {
                    [a + o, b + o, c + o]
                }
            }));
        }
        out
    }
}

/// Per-vertex vectors continued to [`Mesh::replicate`]'s copies: g·X on copy g.
pub fn replicate_vectors(vectors: &[DVec3], group: &[DMat3]) -> Vec<DVec3> {
    group.iter().flat_map(|g| vectors.iter().map(move |&v| *g * v)).collect()
}

/// Per-vertex (or per-face) values continued to [`Mesh::replicate`]'s copies.
pub fn replicate_values(values: &[f64], group: &[DMat3]) -> Vec<f64> {
    group.iter().flat_map(|_| values.iter().copied()).collect()
}

/// The reflection in the plane through the origin with normal `n`: I − 2nnᵀ/|n|².
pub fn reflection(n: DVec3) -> DMat3 {
    let n = n.normalize();
    DMat3::IDENTITY - 2.0 * DMat3::from_cols(n * n.x, n * n.y, n * n.z)
}

/// The finite group generated by orthogonal `generators` (identity first, then in order of
/// discovery by breadth-first multiplication), at most `max` elements.
pub fn generate_group(generators: &[DMat3], max: usize) -> Result<Vec<DMat3>, SymmetryError> {
    // Entries of products of orthogonal matrices stay in [−1, 1]; 1e-9 separates distinct
    // elements of any group of moderate order built from exact-ish generators.
    const TOL: f64 = 1e-9;
    for (i, g) in generators.iter().enumerate() {
        if !(g.transpose() * *g).abs_diff_eq(DMat3::IDENTITY, TOL) {
            return Err(SymmetryError::NotOrthogonal(i));
        }
    }
    let mut group = vec![DMat3::IDENTITY];
    let mut next = 0;
    while next < group.len() {
        let h = group[next];
        next += 1;
        for g in generators {
            let p = *g * h;
            if !group.iter().any(|q| q.abs_diff_eq(p, TOL)) {
                if group.len() == max {
                    return Err(SymmetryError::TooLarge(max));
                }
                group.push(p);
            }
        }
    }
    Ok(group)
}

//! The second variation restricted to normal variations v_p = φ_p N_p (not in the thesis; it
//! separates the normal spectrum from the tangential cluster near 0): with unit vertex normals
//! N_p, Q_N[p, q] = N_pᵀ Q_pq N_q and S_N[p, q] = M_pq ⟨N_p, N_q⟩, an n × n pencil
//! Q_N φ = λ S_N φ. By the Courant–Fischer principle its eigenvalues are Rayleigh–Ritz
//! approximations from the subspace of normal fields, so λ_j(normal) ≥ λ_j of the full pencil
//! restricted to that subspace; on a planar surface with constant normal Q_N is exactly the cotan
//! stiffness and the normal spectrum of the full operator is reproduced exactly.

use glam::DVec3;

use super::jacobi_operator::JacobiOperator;
use crate::error::Result;
use crate::linalg::Triplet;
use crate::linalg::{dense_from_triplets, generalized_eigen_dense, shift_invert_eigen, EigenPairs, LanczosOptions};
use crate::mesh::Surface;
use crate::operators::InteriorVertices;

/// The n × n normal-variation pencil over the interior vertices.
#[derive(Debug, Clone)]
pub struct NormalJacobiOperator {
    /// Interior vertices (unknown k is φ at `interior.vertices[k]`).
    pub interior: InteriorVertices,
    /// Q_N as triplets.
    pub q: Vec<Triplet>,
    /// S_N as triplets.
    pub s: Vec<Triplet>,
    /// The unit normals N_p used.
    pub normals: Vec<DVec3>,
}

impl NormalJacobiOperator {
    /// The normal operator of `surface` (mean curvature `mean_curvature`), assembled face by face
    /// without the 3n × 3n operator (equal to [`Self::from_full`]; see `normal_assembly`).
    pub fn new(surface: &Surface, mean_curvature: f64) -> Result<Self> {
        super::normal_assembly::assemble_normal_operator(surface, mean_curvature)
    }

    /// Nᵀ Q N and Nᵀ S N from the 3n × 3n triplets (entry (3p+r, 3q+c) contributes N_p\[r\]·w·N_q\[c\]).
    pub fn from_full(full: &JacobiOperator) -> Self {
        let project = |t: &[Triplet]| -> Vec<Triplet> {
            t.iter()
                .map(|&(i, j, w)| {
                    let (p, r, q, c) = (i / 3, i % 3, j / 3, j % 3);
                    (p, q, full.normals[p][r] * w * full.normals[q][c])
                })
                .collect()
        };
        NormalJacobiOperator {
            interior: full.interior.clone(),
            q: project(&full.q),
            s: project(&full.s),
            normals: full.normals.clone(),
        }
    }

    /// Dimension n.
    pub fn dim(&self) -> usize {
        self.interior.len()
    }

    /// All n eigenpairs (dense path).
    pub fn dense_spectrum(&self) -> Result<EigenPairs> {
        let n = self.dim();
        generalized_eigen_dense(&dense_from_triplets(n, &self.q), &dense_from_triplets(n, &self.s))
    }

    /// The `k` eigenpairs nearest `sigma` (sparse path).
    pub fn spectrum_near(&self, sigma: f64, k: usize, options: &LanczosOptions) -> Result<EigenPairs> {
        shift_invert_eigen(&self.q, &self.s, self.dim(), sigma, k, options)
    }
}

//! Hodge–Helmholtz decomposition ξ = du + δ(wω) + v (Thm 176).
//!
//! u ∈ S_h minimizes F(u) = ∫ |∇u|² − 2⟨∇u, ξ⟩ (7.11), i.e. L u = b with the cotan stiffness L
//! and b_p = ∫ ⟨ξ, ∇φ_p⟩. w minimizes G(w) = ∫ |J∇w|² − 2⟨J∇w, ξ⟩ (7.13) over a space of
//! potentials that the thesis leaves open between its statement (wω ∈ Λ²_h, vertex-based) and
//! its complex of Def. 174 (δ: Λ^{2,*}_h → Λ¹_h, edge-midpoint based):
//!
//! - [`CoexactSpace::NonConforming`] (default): w ∈ S*_h (Crouzeix–Raviart, values at edge
//!   midpoints). Counting dimensions on a closed surface, dim ∇S_h + dim J∇S*_h = (V − 1) + (E − 1)
//!   = 2F − 2g (Euler, 3F = 2E), so the harmonic remainder has dimension exactly 2g — the
//!   harmonic fields around the handles of Fig. 7.1. This is the complete decomposition.
//! - [`CoexactSpace::Conforming`]: w ∈ S_h, as Thm 176 is literally stated. The remainder then
//!   satisfies div_h v = rot_h v = 0 at every vertex but spans 2F − 2V + 2 dimensions, far more
//!   than the topological 2g.
//!
//! Both problems are Neumann problems, singular in the constants: one degree of freedom per
//! connected component is pinned, then ∫u = ∫w = 0 (Thm 176's normalization) fixes the constants.

use glam::DVec3;

use super::face_field::{cogradient, gradient, FaceField};
use crate::error::{GeomError, Result};
use crate::geometry::face_area_vector;
use crate::geometry::IntrinsicGeometry;
use crate::linalg::Triplet;
use crate::linalg::{SparseLu, SparseMatrix};
use crate::mesh::SurfaceMesh;
use crate::operators::cotan_stiffness_triplets;

/// Function space of the divergence-free potential w.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum CoexactSpace {
    /// w ∈ S*_h, one value per edge midpoint: the complete decomposition (harmonic dim 2g).
    #[default]
    NonConforming,
    /// w ∈ S_h, one value per vertex: Thm 176 as stated.
    Conforming,
}

/// The three components and the two potentials.
#[derive(Debug, Clone)]
pub struct HodgeDecomposition {
    /// Potential of the rotation-free part (vertex values, ∫u = 0).
    pub u: Vec<f64>,
    /// Potential of the divergence-free part (edge-midpoint or vertex values, ∫w = 0).
    pub w: Vec<f64>,
    /// du = ∇u.
    pub exact: FaceField,
    /// δ(wω) = J∇w.
    pub coexact: FaceField,
    /// v = ξ − ∇u − J∇w.
    pub harmonic: FaceField,
}

/// Decomposes a tangential face field ξ (Thm 176).
pub fn hodge_decomposition(
    mesh: &SurfaceMesh,
    positions: &[DVec3],
    xi: &[DVec3],
    space: CoexactSpace,
) -> Result<HodgeDecomposition> {
    check_field(mesh, xi)?;
    let geometry = IntrinsicGeometry::from_positions(mesh, positions)?;
    let vertices = vertex_space(mesh, positions, &geometry);
    let u = vertices.minimize(&load(mesh, positions, xi, &vertices, false))?;
    let exact = gradient(mesh, positions, &u);
    let (w, coexact) = match space {
        CoexactSpace::Conforming => {
            let w = vertices.minimize(&load(mesh, positions, xi, &vertices, true))?;
            let c = cogradient(mesh, positions, &w);
            (w, c)
        }
        CoexactSpace::NonConforming => {
            let edges = edge_space(mesh, positions, &geometry);
            let w = edges.minimize(&load(mesh, positions, xi, &edges, true))?;
            let c = edges.rotated_gradient(mesh, positions, &w);
            (w, c)
        }
    };
    let harmonic = (0..mesh.face_count()).map(|f| xi[f] - exact[f] - coexact[f]).collect();
    Ok(HodgeDecomposition { u, w, exact, coexact, harmonic })
}

/// One finite vector per face, or a typed error.
pub(super) fn check_field(mesh: &SurfaceMesh, xi: &[DVec3]) -> Result<()> {
    if xi.len() != mesh.face_count() {
        return Err(GeomError::InvalidParameter {
            name: "field",
            value: xi.len().to_string(),
            reason: format!("needs one vector per face ({})", mesh.face_count()),
        });
    }
    if let Some(f) = xi.iter().position(|v| !v.is_finite()) {
        return Err(GeomError::NonFinite { what: "vector field", index: f });
    }
    Ok(())
}

/// A piecewise linear function space on the faces: per face, the three basis functions' dofs
/// and their gradients times the face area; the stiffness matrix; the quadrature weights.
pub(super) struct PiecewiseLinearSpace {
    dofs: usize,
    /// Per face: (dof, area·∇basis) for its three basis functions.
    face_basis: Vec<[(usize, DVec3); 3]>,
    stiffness: Vec<Triplet>,
    /// ∫ basis_i (exact for the piecewise linear functions of the space).
    weights: Vec<f64>,
    /// Connected component of each dof.
    component: Vec<usize>,
}

/// S_h: hat functions φ_p, area·∇φ_p|_T = ½ J c_p (c_p the edge opposite p, counter-clockwise).
pub(super) fn vertex_space(
    mesh: &SurfaceMesh,
    positions: &[DVec3],
    geometry: &IntrinsicGeometry,
) -> PiecewiseLinearSpace {
    let face_basis = (0..mesh.face_count())
        .map(|f| {
            let n = face_area_vector(mesh, positions, f).normalize_or_zero();
            let tri = mesh.face(f);
            [0, 1, 2].map(|i| (tri[i], 0.5 * n.cross(positions[tri[(i + 2) % 3]] - positions[tri[(i + 1) % 3]])))
        })
        .collect();
    let mut weights = vec![0.0; mesh.vertex_count()];
    for f in 0..mesh.face_count() {
        for v in mesh.face(f) {
            weights[v] += geometry.face_areas[f] / 3.0;
        }
    }
    let component = mesh.vertex_components();
    PiecewiseLinearSpace {
        dofs: mesh.vertex_count(),
        face_basis,
        stiffness: cotan_stiffness_triplets(mesh, geometry),
        weights,
        component,
    }
}

/// S*_h: Crouzeix–Raviart functions ψ_e = 1 − 2φ_q on each face (q opposite to e), so
/// area·∇ψ_e|_T = −J c_e with c_e the edge itself, counter-clockwise in T.
pub(super) fn edge_space(
    mesh: &SurfaceMesh,
    positions: &[DVec3],
    geometry: &IntrinsicGeometry,
) -> PiecewiseLinearSpace {
    let face_basis: Vec<[(usize, DVec3); 3]> = (0..mesh.face_count())
        .map(|f| {
            let n = face_area_vector(mesh, positions, f).normalize_or_zero();
            [0, 1, 2].map(|i| {
                let h = mesh.face_halfedge(f, i);
                (mesh.he_edge(h), -n.cross(positions[mesh.head(h)] - positions[mesh.tail(h)]))
            })
        })
        .collect();
    let mut stiffness = Vec::with_capacity(9 * mesh.face_count());
    let mut weights = vec![0.0; mesh.edge_count()];
    for (f, basis) in face_basis.iter().enumerate() {
        let a = geometry.face_areas[f];
        for &(i, gi) in basis {
            weights[i] += a / 3.0;
            for &(j, gj) in basis {
                stiffness.push((i, j, gi.dot(gj) / a));
            }
        }
    }
    let vc = mesh.vertex_components();
    let component = (0..mesh.edge_count()).map(|e| vc[mesh.edge_vertices(e)[0]]).collect();
    PiecewiseLinearSpace { dofs: mesh.edge_count(), face_basis, stiffness, weights, component }
}

/// rhs_i = ∫ ⟨ξ, ∇basis_i⟩, or ∫ ⟨ξ, J∇basis_i⟩ when `rotated`.
pub(super) fn load(
    mesh: &SurfaceMesh,
    positions: &[DVec3],
    xi: &[DVec3],
    space: &PiecewiseLinearSpace,
    rotated: bool,
) -> Vec<f64> {
    let mut rhs = vec![0.0; space.dofs];
    for (f, basis) in space.face_basis.iter().enumerate() {
        let n = face_area_vector(mesh, positions, f).normalize_or_zero();
        for &(i, g) in basis {
            rhs[i] += xi[f].dot(if rotated { n.cross(g) } else { g });
        }
    }
    rhs
}

impl PiecewiseLinearSpace {
    /// Number of degrees of freedom.
    pub(super) fn dof_count(&self) -> usize {
        self.dofs
    }

    /// Solves the Neumann problem K x = rhs with one pinned dof per component, then subtracts
    /// the mean per component.
    pub(super) fn minimize(&self, rhs: &[f64]) -> Result<Vec<f64>> {
        let mut seen = std::collections::BTreeSet::new();
        let pinned: Vec<bool> = (0..self.dofs).map(|i| seen.insert(self.component[i])).collect();
        let mut x = self.solve_free(rhs, &pinned)?;
        let mut mean = std::collections::BTreeMap::<usize, (f64, f64)>::new();
        for i in 0..self.dofs {
            let e = mean.entry(self.component[i]).or_insert((0.0, 0.0));
            e.0 += self.weights[i] * x[i];
            e.1 += self.weights[i];
        }
        for (i, xi) in x.iter_mut().enumerate() {
            let (s, w) = mean[&self.component[i]];
            *xi -= s / w;
        }
        Ok(x)
    }

    /// Solves K x = rhs on the dofs not `fixed`, with x = 0 on the fixed ones (a Dirichlet
    /// problem: no mean is removed). On a closed surface (nothing fixed) this is [`Self::minimize`].
    pub(super) fn minimize_with_zeros(&self, rhs: &[f64], fixed: &[bool]) -> Result<Vec<f64>> {
        if !fixed.contains(&true) {
            return self.minimize(rhs);
        }
        self.solve_free(rhs, fixed)
    }

    /// K x = rhs restricted to the dofs not `fixed` (x = 0 on those), by sparse LU.
    fn solve_free(&self, rhs: &[f64], fixed: &[bool]) -> Result<Vec<f64>> {
        let mut next = 0;
        let reduced: Vec<Option<usize>> = fixed
            .iter()
            .map(|&f| {
                (!f).then(|| {
                    next += 1;
                    next - 1
                })
            })
            .collect();
        let triplets: Vec<Triplet> =
            self.stiffness.iter().filter_map(|&(i, j, w)| Some((reduced[i]?, reduced[j]?, w))).collect();
        let lu = SparseLu::factor(&SparseMatrix::from_triplets(next, &triplets)?)?;
        let mut r: Vec<f64> = rhs.iter().zip(&reduced).filter_map(|(&b, r)| r.map(|_| b)).collect();
        lu.solve_in_place(&mut r);
        Ok(reduced.iter().map(|ri| ri.map_or(0.0, |i| r[i])).collect())
    }

    /// ∇x per face.
    pub(super) fn gradient(&self, mesh: &SurfaceMesh, positions: &[DVec3], x: &[f64]) -> FaceField {
        self.face_basis
            .iter()
            .enumerate()
            .map(|(f, basis)| {
                basis.iter().map(|&(i, g)| x[i] * g).sum::<DVec3>()
                    / face_area_vector(mesh, positions, f).length().max(f64::MIN_POSITIVE)
            })
            .collect()
    }

    /// J∇x per face.
    pub(super) fn rotated_gradient(&self, mesh: &SurfaceMesh, positions: &[DVec3], x: &[f64]) -> FaceField {
        let g = self.gradient(mesh, positions, x);
        (0..mesh.face_count()).map(|f| face_area_vector(mesh, positions, f).normalize_or_zero().cross(g[f])).collect()
    }
}

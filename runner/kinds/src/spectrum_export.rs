//! Data of a spectrum point for other tools (`export = ["mesh", "eigenvectors", "matrices"]` of
//! `square_spectrum` and `catenoid_spectrum`): the full Jacobi operator's Q and S (thesis
//! Def. 157/159, Q x = λ S x on variation fields x ∈ ℝ³ⁿ over the n interior vertices, unknowns
//! 3k..3k+3 at interior vertex k) as MatrixMarket, the lowest normal eigenpairs as NumPy arrays, and
//! the surface with each exported eigenvector as per-vertex properties of a binary PLY.
//!
//! Exported eigenvectors are S-normalized (xᵀ S x = 1) and signed so that their largest component
//! is positive; the files are an independent record: Q x − λ S x and xᵢᵀ S xⱼ − δᵢⱼ can be checked
//! from them alone. The exports always use the full 3n operator (the thesis' operator), whatever
//! `operator` the point's tables use.

use std::collections::BTreeMap;

use glam::DVec3;

use geom::linalg::{EigenPairs, LanczosOptions, Triplet};
use geom::spectra::{JacobiOperator, SolverChoice, NORMAL_THRESHOLD};
use geom::Surface;

use crate::spectrum_options::{Operator, SpectrumRun};
use polycmc_engine::choice;
use polycmc_engine::kind::{Artefact, KindError};

choice! {
    /// One kind of exported data.
    pub enum Export {
        /// `mesh.ply`: the surface with `mode_k` (ℝ³ per vertex) and `phi_k` = ⟨mode_k, N⟩.
        Mesh = "mesh",
        /// `eigenvalues.npy` [k], `spectrum_index.npy` [k], `eigenvectors.npy` [k, 3n],
        /// `interior_vertices.npy` [n] (mesh vertex of each interior unknown triple).
        Eigenvectors = "eigenvectors",
        /// `Q.mtx`, `S.mtx`: symmetric 3n × 3n MatrixMarket (lower triangle).
        Matrices = "matrices",
    }
}

/// The lowest `modes` normal eigenpairs of the full operator of a minimal surface, S-normalized.
pub struct NormalPairs {
    /// The operator (Q, S, interior vertices, normals).
    pub operator: JacobiOperator,
    /// (position in the ascending spectrum, λ, S-normalized eigenvector).
    pub pairs: Vec<(usize, f64, Vec<f64>)>,
}

/// All eigenpairs (dense up to geom's automatic limit) or the `count` nearest `sigma`.
pub fn eigenpairs(operator: &JacobiOperator, sigma: f64, count: usize) -> Result<EigenPairs, KindError> {
    Ok(match SolverChoice::auto(operator.dim(), sigma, count) {
        SolverChoice::Dense => operator.dense_spectrum()?,
        SolverChoice::Sparse { sigma, count } => {
            operator.spectrum_near(sigma, count.min(operator.dim()), &LanczosOptions::default())?
        }
    })
}

/// Solves the full operator of `surface` (H = 0) and keeps the lowest `modes` normal eigenpairs.
pub fn normal_pairs(surface: &Surface, modes: usize, sigma: f64, count: usize) -> Result<NormalPairs, KindError> {
    let operator = JacobiOperator::new(surface, 0.0)?;
    let all = eigenpairs(&operator, sigma, count)?;
    let fractions = operator.normal_fractions(&all);
    let pairs = all
        .values
        .iter()
        .zip(all.vectors)
        .zip(fractions)
        .enumerate()
        .filter(|(_, (_, f))| *f >= NORMAL_THRESHOLD)
        .take(modes)
        .map(|(i, ((&l, v), _))| (i, l, normalized(&operator.s, v)))
        .collect();
    Ok(NormalPairs { operator, pairs })
}

/// x / √(xᵀ S x), signed so the component of largest modulus is positive.
pub fn normalized(s: &[Triplet], mut x: Vec<f64>) -> Vec<f64> {
    let norm = s.iter().map(|&(i, j, v)| x[i] * v * x[j]).sum::<f64>().sqrt();
    let big = x.iter().copied().fold(0.0f64, |a, b| if b.abs() > a.abs() { b } else { a });
    let scale = big.signum() / norm;
    x.iter_mut().for_each(|c| *c *= scale);
    x
}

/// The per-vertex ℝ³ field of a variation x ∈ ℝ³ⁿ (zero at boundary vertices).
pub fn vertex_field(operator: &JacobiOperator, vertex_count: usize, x: &[f64]) -> Vec<DVec3> {
    let mut field = vec![DVec3::ZERO; vertex_count];
    for (k, &v) in operator.interior.vertices.iter().enumerate() {
        field[v] = DVec3::new(x[3 * k], x[3 * k + 1], x[3 * k + 2]);
    }
    field
}

/// ⟨x_p, N_p⟩ per mesh vertex (zero at boundary vertices).
pub fn normal_component(operator: &JacobiOperator, vertex_count: usize, x: &[f64]) -> Vec<f64> {
    let mut phi = vec![0.0; vertex_count];
    for (k, (&v, n)) in operator.interior.vertices.iter().zip(&operator.normals).enumerate() {
        phi[v] = DVec3::new(x[3 * k], x[3 * k + 1], x[3 * k + 2]).dot(*n);
    }
    phi
}

/// The lower triangle of a symmetric matrix given by triplets, duplicates summed, in (i, j) order.
fn lower_triangle(triplets: &[Triplet]) -> Vec<(usize, usize, f64)> {
    let mut sum: BTreeMap<(usize, usize), f64> = BTreeMap::new();
    for &(i, j, v) in triplets.iter().filter(|t| t.0 >= t.1) {
        *sum.entry((i, j)).or_default() += v;
    }
    sum.into_iter().map(|((i, j), v)| (i, j, v)).collect()
}

/// The lowest `modes` normal eigenpairs of a solved point, S-normalized: its own eigenvectors when
/// it solved the full operator, else (normal-only points) the full operator's `count` pairs
/// nearest `sigma` from a solve of their own.
fn point_pairs(
    surface: &Surface,
    run: &SpectrumRun,
    modes: usize,
    sigma: f64,
    count: usize,
) -> Result<NormalPairs, KindError> {
    if run.operator != Operator::Full || run.spectrum.vectors.len() != run.spectrum.values.len() {
        return normal_pairs(surface, modes, sigma, count);
    }
    let operator = JacobiOperator::new(surface, 0.0)?;
    let vectors = &run.spectrum.vectors;
    let pairs = (run.normal.iter().take(modes))
        .map(|&(global, lambda, _)| (global, lambda, normalized(&operator.s, vectors[global - run.offset].clone())))
        .collect();
    Ok(NormalPairs { operator, pairs })
}

/// The artefacts `exports` asks for, of the lowest `modes` normal eigenpairs of the solved point
/// `run` on `surface` (`sigma`, `count`: the full operator's solve of a normal-only point, see
/// [`point_pairs`]). Matrices alone need no eigenpairs: the operator is assembled, not solved.
pub fn spectrum_exports(
    surface: &Surface,
    exports: &[Export],
    run: &SpectrumRun,
    modes: usize,
    sigma: f64,
    count: usize,
) -> Result<Vec<Artefact>, KindError> {
    if exports.is_empty() {
        return Ok(Vec::new());
    }
    let NormalPairs { operator, pairs } = if exports.iter().all(|e| *e == Export::Matrices) {
        NormalPairs { operator: JacobiOperator::new(surface, 0.0)?, pairs: Vec::new() }
    } else {
        point_pairs(surface, run, modes, sigma, count)?
    };
    let dim = operator.dim();
    let nv = surface.positions.len();
    let mut out = Vec::new();
    if exports.contains(&Export::Mesh) {
        let mut scalars = Vec::new();
        let mut vectors = Vec::new();
        for (k, (_, _, x)) in pairs.iter().enumerate() {
            scalars.push((format!("phi_{k}"), normal_component(&operator, nv, x)));
            let field = vertex_field(&operator, nv, x).iter().map(|v| v.to_array()).collect();
            vectors.push((format!("mode_{k}"), field));
        }
        out.push(Artefact::FieldMesh {
            name: "mesh".into(),
            positions: surface.positions.iter().map(|p| p.to_array()).collect(),
            faces: surface.mesh.faces().to_vec(),
            scalars,
            vectors,
        });
    }
    if exports.contains(&Export::Eigenvectors) {
        let k = pairs.len();
        let array = |name: &str, shape: Vec<usize>, data: Vec<f64>| Artefact::Array { name: name.into(), shape, data };
        out.push(array("eigenvalues", vec![k], pairs.iter().map(|p| p.1).collect()));
        out.push(array("spectrum_index", vec![k], pairs.iter().map(|p| p.0 as f64).collect()));
        out.push(array("eigenvectors", vec![k, dim], pairs.iter().flat_map(|p| p.2.iter().copied()).collect()));
        let interior = operator.interior.vertices.iter().map(|&v| v as f64).collect();
        out.push(array("interior_vertices", vec![operator.interior.len()], interior));
    }
    if exports.contains(&Export::Matrices) {
        for (name, t) in [("Q", &operator.q), ("S", &operator.s)] {
            let entries = lower_triangle(t);
            out.push(Artefact::Sparse { name: name.into(), rows: dim, cols: dim, entries, symmetric: true });
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spectrum_options::{solve_spectrum, SolveRequest, Solver};
    use geom::surfaces::{discrete_catenoid, DiscreteCatenoidParams};

    fn catenoid(meridians: usize, rings: usize) -> Surface {
        discrete_catenoid(&DiscreteCatenoidParams::symmetric(meridians, rings, 1.91, 1.0).unwrap()).unwrap()
    }

    fn request(solver: Solver, count: usize) -> SolveRequest {
        SolveRequest { operator: Operator::Full, solver, sigma: -1.0, count, index_only: false, index_epsilon: 1e-3 }
    }

    /// Matrices need no eigenpairs: exported from a point with no computed spectrum they are
    /// Q and S of the full operator (lower triangles: the sum of each matrix's triplets is the
    /// sum of the lower triangle plus its strictly-lower part mirrored).
    #[test]
    fn matrices_export_without_a_solve() {
        let surface = catenoid(14, 11);
        let mut run = solve_spectrum(&surface, &request(Solver::Certified, 0)).unwrap();
        run.spectrum.values.clear();
        run.spectrum.vectors.clear();
        run.normal.clear();
        let out = spectrum_exports(&surface, &[Export::Matrices], &run, 1, -1.0, 5).unwrap();
        let operator = JacobiOperator::new(&surface, 0.0).unwrap();
        assert_eq!(out.len(), 2);
        for (artefact, triplets) in out.iter().zip([&operator.q, &operator.s]) {
            let Artefact::Sparse { entries, rows, .. } = artefact else { panic!("{artefact:?}") };
            assert_eq!(*rows, 378);
            let total: f64 = triplets.iter().map(|t| t.2).sum();
            let mirrored: f64 = entries.iter().map(|&(i, j, v)| if i == j { v } else { 2.0 * v }).sum();
            assert!((total - mirrored).abs() <= 1e-12 * total.abs().max(1.0), "{total} vs {mirrored}");
        }
    }

    /// Eigenvectors come from the point's own certified solve (λ₀ of the 14 × 11 catenoid, the
    /// window [−1, −ε) of the index): the exported value is the point's value bit for bit, and
    /// the exported vector is an eigenvector of the dense generalized problem — S-normalized,
    /// with |Q x − λ S x| ≤ 1e-8 (Krylov tolerance on ν times ‖Q‖ ≈ 10²).
    #[test]
    fn eigenvectors_come_from_the_points_solve() {
        let surface = catenoid(14, 11);
        let run = solve_spectrum(&surface, &request(Solver::Certified, 0)).unwrap();
        let out = spectrum_exports(&surface, &[Export::Eigenvectors], &run, 1, -1.0, 5).unwrap();
        let array = |name: &str| match out.iter().find(|a| matches!(a, Artefact::Array { name: n, .. } if n == name)) {
            Some(Artefact::Array { data, .. }) => data.clone(),
            other => panic!("{name}: {other:?}"),
        };
        let (lambda, x) = (array("eigenvalues"), array("eigenvectors"));
        assert_eq!(lambda, vec![run.spectrum.values[0]]);
        let operator = JacobiOperator::new(&surface, 0.0).unwrap();
        let mut r = vec![0.0; x.len()];
        let mut sx = 0.0;
        for &(i, j, v) in &operator.q {
            r[i] += v * x[j];
        }
        for &(i, j, v) in &operator.s {
            r[i] -= lambda[0] * v * x[j];
            sx += x[i] * v * x[j];
        }
        assert!((sx - 1.0).abs() < 1e-12, "xᵀSx = {sx}");
        let residual = r.iter().map(|v| v * v).sum::<f64>().sqrt();
        assert!(residual < 1e-8, "‖Qx − λSx‖ = {residual}");
        let dense = operator.dense_spectrum().unwrap();
        assert!((dense.values[0] - lambda[0]).abs() < 1e-9, "dense λ₀ {} vs {}", dense.values[0], lambda[0]);
    }
}

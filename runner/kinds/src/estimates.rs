//! Memory and work models shared by the kinds' [`ExperimentKind::estimate`]s: what a point
//! allocates and loops over, as functions of its size, calibrated against the peak resident
//! memory (VmHWM, `/usr/bin/time -f %M`) of `polycmc run` on one point, release build, this
//! machine (2 cores, 24 GiB). Each model is within a factor ~2 of the measurement and above it:
//!
//! | model | measured point | VmHWM | model |
//! |---|---|---|---|
//! | [`BASE`] | topology cube n = 8 | 62 MiB | 64 MiB |
//! | [`mesh`] | topology cube n = 200 / 400 / 800 (f = 0.48 M / 1.9 M / 7.7 M) | 102 / 378 / 1491 MiB | 156 / 430 / 1529 MiB |
//! | [`dense_eigen`] | square_spectrum n = 20 / 28 full (dim 1083 / 2187), n = 40 normal dense (1521) | 96 / 350 / 189 MiB | 153 / 429 / 241 MiB |
//! | [`sparse_eigen`] | square_spectrum n = 60 / 120 full sparse (dim 10 443 / 42 483) | 86 / 224 MiB | 104 / 251 MiB |
//! | [`sparse_eigen`] | catenoid_spectrum 448 × 321 normal sparse, 20 modes (dim 142 912; block Krylov–Schur) | 550 MiB | 764 MiB |
//!
//! and the 448 × 321 full catenoid operator (428 736 unknowns, certified slicing), which the
//! experiment's own notes put at ~2 GB: the model gives 2.3 GiB.
//!
//! [`ExperimentKind::estimate`]: polycmc_engine::kind::ExperimentKind::estimate

use geom::spectra::SolverChoice;

/// Resident memory of the `polycmc` process before a point allocates anything (bytes).
pub const BASE: f64 = 64.0 * 1048576.0;

/// Bytes per face of a generated surface with its connectivity, geometry and per-face data
/// (measured 170–190 B per face at 2–8 M faces; 200 B leaves headroom).
const MESH_BYTES_PER_FACE: f64 = 200.0;

/// Peak memory of building and evaluating a triangle mesh with `faces` faces (bytes).
pub fn mesh(faces: f64) -> f64 {
    BASE + MESH_BYTES_PER_FACE * faces
}

/// Dense n × n f64 matrices alive at once in the generalized symmetric eigensolve (Q, S, their
/// copies, the eigenvectors and faer's workspace): 3.8–7.7 measured, 10 taken.
const DENSE_MATRICES: f64 = 10.0;

/// Peak memory of a dense generalized eigensolve of dimension `dim` (bytes).
pub fn dense_eigen(dim: f64) -> f64 {
    BASE + DENSE_MATRICES * 8.0 * dim * dim
}

/// Work of a dense symmetric eigensolve: ~10·n³ flops (tridiagonalization 4/3 n³, eigenvectors
/// and back-transformation ~6 n³, the Cholesky reduction of the pencil).
pub fn dense_eigen_work(dim: f64) -> f64 {
    10.0 * dim * dim * dim
}

/// Bytes per unknown and per log₂ of the unknowns of a sparse LLᵀ/LBLᵀ factor of a 2-D mesh
/// operator (fill-reducing ordering: O(N log N) fill) with its Lanczos basis: 180–260 measured,
/// 300 taken.
const SPARSE_BYTES_PER_UNKNOWN_LOG: f64 = 300.0;

/// Peak memory of a sparse factorization (and shift-invert Lanczos) of a 2-D mesh operator with
/// `unknowns` unknowns (bytes).
pub fn sparse_eigen(unknowns: f64) -> f64 {
    BASE + SPARSE_BYTES_PER_UNKNOWN_LOG * unknowns * unknowns.max(2.0).log2()
}

/// Work of a sparse factorization of a 2-D mesh operator: nested dissection costs O(N^{3/2})
/// flops (George 1973); 100·N^{3/2} covers the constant and a few dozen Lanczos solves.
pub fn sparse_eigen_work(unknowns: f64) -> f64 {
    100.0 * unknowns.powf(1.5)
}

/// (Memory, work) of the eigensolve of dimension `dim` on the path geom's `auto` takes (dense up
/// to its dense limit, asked of [`SolverChoice::auto`]), or the dense path if `dense` is forced.
pub fn eigen(dim: f64, dense: bool) -> (f64, f64) {
    // `as usize` saturates: a hostile dimension beyond 2⁶⁴ is simply "sparse".
    if dense || matches!(SolverChoice::auto(dim as usize, 0.0, 1), SolverChoice::Dense) {
        (dense_eigen(dim), dense_eigen_work(dim))
    } else {
        (sparse_eigen(dim), sparse_eigen_work(dim))
    }
}

/// (Memory, work) of `steps` harmonic-map (Pinkall–Polthier, Alg. 98) steps on a mesh of
/// `triangles` triangles, ~triangles/2 vertices: each step one sparse Dirichlet solve of the
/// cotan Laplacian, so the mesh plus one sparse factor at a time, and `steps` factorizations.
/// (Not calibrated against timings; the factor model is [`sparse_eigen`]'s, an upper bound for
/// the scalar Laplacian.)
pub fn harmonic_steps(triangles: f64, steps: f64) -> (f64, f64) {
    let vertices = 0.5 * triangles + 2.0;
    (mesh(triangles).max(sparse_eigen(vertices)), steps * sparse_eigen_work(vertices))
}

#[cfg(test)]
mod tests {
    use super::*;

    const MIB: f64 = 1048576.0;

    /// The models lie above the measured VmHWM of the table in the module doc, by less than 2×.
    #[test]
    fn models_bracket_the_measurements() {
        let cases = [
            ("mesh 0.48 M faces", mesh(480_000.0), 102.0),
            ("mesh 1.9 M faces", mesh(1_920_000.0), 378.0),
            ("mesh 7.7 M faces", mesh(7_680_000.0), 1491.0),
            ("dense 1083", dense_eigen(1083.0), 96.0),
            ("dense 2187", dense_eigen(2187.0), 350.0),
            ("dense 1521", dense_eigen(1521.0), 189.0),
            ("sparse 10443", sparse_eigen(10443.0), 86.0),
            ("sparse 42483", sparse_eigen(42483.0), 224.0),
        ];
        for (what, model, measured) in cases {
            let ratio = model / (measured * MIB);
            assert!((1.0..2.0).contains(&ratio), "{what}: model {:.0} MiB, measured {measured} MiB", model / MIB);
        }
    }
}

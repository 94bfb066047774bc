//! Linear algebra for the Jacobi spectra (thesis §6.4): one thin wrapper over faer.
//!
//! - [`SparseMatrix`]: compressed sparse columns built from (row, column, value) triplets with
//!   duplicates summed, and a sequential (deterministic) matrix–vector product.
//! - [`SparseCholesky`] / [`SparseLu`]: sparse L Lᵀ of an SPD matrix and sparse LU with partial
//!   pivoting of a general (here: symmetric indefinite Q − σS) one; [`ShiftedFactor`] picks one.
//! - [`generalized_eigen_dense`]: all eigenpairs of Q x = λ S x for symmetric Q and SPD S
//!   (Cholesky S = L Lᵀ, then the symmetric eigenproblem of L⁻¹ Q L⁻ᵀ).
//! - [`shift_invert_eigen`]: the k eigenpairs nearest σ: by block Krylov–Schur from one LLᵀ when
//!   σ lies below the spectrum, else by a Krylov–Schur (thick-restart) Lanczos on (Q − σS)⁻¹ S in
//!   the S inner product with locking passes.
//! - [`SymmetricPencil`]: (Q, S) on one pattern with one symbolic LBLᵀ analysis; its
//!   [`SymmetricPencil::count_below`] counts the eigenvalues below σ by Sylvester's law of inertia
//!   (checked, see the `inertia` module doc), without an eigensolve. Its ordering is AMD or, from
//!   [`NESTED_DISSECTION_MIN`] unknowns, METIS' nested dissection of the vertex graph
//!   (`nested_dissection`) when its symbolic factor is smaller.
//! - [`eigenpairs_in_window`] / [`lowest_eigenpairs_above`]: certified eigenpairs by spectrum
//!   slicing (two counts) and block Krylov–Schur on (Q − lo·S)⁻¹ S;
//!   [`lowest_eigenpairs_uncertified`]: the same search from one factorization, no count (what
//!   ARPACK's shift-invert `eigsh` computes).
//!
//! One Krylov core (`krylov`): the small dense symmetric eigensolve, the dot product, the
//! deterministic start vector and the thick-restart policy (`ThickRestart`, ranked by the wanted
//! end of the Ritz values) shared by both Krylov–Schur solvers. Two solvers remain because their
//! callers need both ends: the block Krylov–Schur finds the algebraically largest ν of
//! (Q − σS)⁻¹S (σ below the wanted eigenvalues: every certified search and `shift_invert_eigen`
//! below the spectrum); the locked single-vector Lanczos finds the largest |ν| for σ *inside* the
//! spectrum, the pairs nearest σ on both sides (`SolverChoice::Sparse` at σ = 0 on the square,
//! whose tangential eigenvalues are exactly 0; the gallery's mode export; the planar reference
//! spectra), where the block solver's LLᵀ does not exist.
//!
//! Every faer call runs with `Par::Seq`; the block Krylov step's memory-bound passes run as two
//! fixed halves, in parallel when the caller is not a rayon worker (`halves`): the split depends
//! only on the sizes, so results do not depend on the thread count.

mod block_krylov_schur;
mod dense_eigen;
pub(crate) mod halves;
mod inertia;
mod krylov;
mod lanczos;
mod nested_dissection;
pub(crate) mod sparse;
pub(crate) mod spectrum_slicing;

pub use block_krylov_schur::BlockKrylovOptions;
pub use dense_eigen::{
    dense_from_triplets, generalized_eigen_dense, generalized_eigen_dense_stages, DenseStageSeconds,
};
pub use halves::join;
pub use inertia::{EigenvalueCount, FillOrdering, Inertia, ShiftedLblt, SymmetricPencil, NESTED_DISSECTION_MIN};
pub use lanczos::{shift_invert_eigen, LanczosOptions};
pub use sparse::{ShiftedFactor, SparseCholesky, SparseLu, SparseMatrix};
pub use spectrum_slicing::{
    eigenpairs_below_count, eigenpairs_in_window, lowest_eigenpairs_above, lowest_eigenpairs_uncertified,
    ApproximateEigenPairs, CertifiedEigenPairs, SliceOptions,
};

/// A sparse matrix entry (row, column, value); duplicates are to be summed.
pub type Triplet = (usize, usize, f64);

/// Eigenpairs of Q x = λ S x, sorted by increasing λ; the vectors are S-orthonormal
/// (xᵢᵀ S xⱼ = δᵢⱼ).
#[derive(Debug, Clone, PartialEq)]
pub struct EigenPairs {
    /// Eigenvalues in increasing order.
    pub values: Vec<f64>,
    /// One vector per eigenvalue (same order).
    pub vectors: Vec<Vec<f64>>,
}

//! Sparse matrices from triplets and a sparse LU factorization, over faer.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::sparse::linalg::cholesky::{factorize_symbolic_cholesky, LltRef, SymbolicCholesky};
use faer::sparse::linalg::lu::{factorize_symbolic_lu, LuRef, NumericLu, SymbolicLu};
use faer::sparse::{SparseColMat, SymbolicSparseColMat};
use faer::{Conj, MatMut, Par, Side};

use super::halves::row_halves;
use super::Triplet;
use crate::error::{GeomError, Result};

/// Factors with more entries than this use faer's parallel dense kernels ([`factor_par`]):
/// 2²⁷ entries (1 GiB of values), where two factors no longer run side by side.
pub(crate) const PARALLEL_FACTOR_MIN: usize = 1 << 27;

/// faer's parallelism for a numeric factorization on `symbolic`: `Par::rayon(2)` for a factor of
/// more than [`PARALLEL_FACTOR_MIN`] entries when the caller is not a rayon worker (module doc of
/// `halves`), else `Par::Seq`. faer's supernodal factorization goes through the supernodes in
/// order and splits only each supernode's dense product, Cholesky and triangular solve, by
/// output blocks: every entry is the same sum in the same order, so the factor is bit-identical
/// to the sequential one whatever the thread count (checked by the tests).
pub(crate) fn factor_par(symbolic: &SymbolicCholesky<usize>) -> Par {
    if symbolic.len_val() > PARALLEL_FACTOR_MIN && rayon::current_thread_index().is_none() {
        Par::rayon(2)
    } else {
        Par::Seq
    }
}

/// The numeric LLᵀ factor values of `a` (lower triangle read) on `symbolic`'s structure, with
/// [`factor_par`]; `None` if `a` is not positive definite.
pub(crate) fn numeric_llt(
    symbolic: &SymbolicCholesky<usize>,
    a: faer::sparse::SparseColMatRef<'_, usize, f64>,
) -> Option<Vec<f64>> {
    numeric_llt_with(symbolic, a, factor_par(symbolic))
}

#[cfg(test)]
/// A numeric factorization with a given parallelism ([`numeric_llt_with`], [`numeric_ldlt_with`]).
pub(crate) type NumericWith =
    fn(&SymbolicCholesky<usize>, faer::sparse::SparseColMatRef<'_, usize, f64>, Par) -> Option<Vec<f64>>;

/// [`numeric_llt`] with parallelism `par`.
pub(crate) fn numeric_llt_with(
    symbolic: &SymbolicCholesky<usize>,
    a: faer::sparse::SparseColMatRef<'_, usize, f64>,
    par: Par,
) -> Option<Vec<f64>> {
    let mut values = vec![0.0; symbolic.len_val()];
    let mut buf = MemBuffer::new(symbolic.factorize_numeric_llt_scratch::<f64>(par, Default::default()));
    let ok = symbolic
        .factorize_numeric_llt(
            &mut values,
            a,
            Side::Lower,
            Default::default(),
            par,
            MemStack::new(&mut buf),
            Default::default(),
        )
        .is_ok();
    ok.then_some(values)
}

/// The numeric LDLᵀ (no pivoting) factor values of `a` (lower triangle read) on `symbolic`'s
/// structure, with [`factor_par`]; `None` on a zero pivot.
pub(crate) fn numeric_ldlt(
    symbolic: &SymbolicCholesky<usize>,
    a: faer::sparse::SparseColMatRef<'_, usize, f64>,
) -> Option<Vec<f64>> {
    numeric_ldlt_with(symbolic, a, factor_par(symbolic))
}

/// [`numeric_ldlt`] with parallelism `par`.
pub(crate) fn numeric_ldlt_with(
    symbolic: &SymbolicCholesky<usize>,
    a: faer::sparse::SparseColMatRef<'_, usize, f64>,
    par: Par,
) -> Option<Vec<f64>> {
    let mut values = vec![0.0; symbolic.len_val()];
    let mut buf = MemBuffer::new(symbolic.factorize_numeric_ldlt_scratch::<f64>(par, Default::default()));
    let stack = MemStack::new(&mut buf);
    let ok = symbolic
        .factorize_numeric_ldlt(&mut values, a, Side::Lower, Default::default(), par, stack, Default::default())
        .is_ok();
    ok.then_some(values)
}

/// A square sparse matrix in compressed sparse column form.
#[derive(Debug, Clone)]
pub struct SparseMatrix {
    inner: SparseColMat<usize, f64>,
}

impl SparseMatrix {
    /// n × n matrix Σ over triplets (duplicates summed in input order after a stable sort by
    /// (column, row), so the result is deterministic). Non-finite values or indices ≥ n are errors.
    pub fn from_triplets(n: usize, triplets: &[Triplet]) -> Result<Self> {
        for (k, &(i, j, v)) in triplets.iter().enumerate() {
            if !v.is_finite() {
                return Err(GeomError::NonFinite { what: "sparse matrix triplet", index: k });
            }
            if i >= n || j >= n {
                return Err(GeomError::LinearAlgebra(format!("triplet {k} ({i}, {j}) outside a {n} × {n} matrix")));
            }
        }
        // Counting sort by column, then a stable sort by row inside each column.
        let mut col_ptr = vec![0usize; n + 1];
        for &(_, j, _) in triplets {
            col_ptr[j + 1] += 1;
        }
        for j in 0..n {
            col_ptr[j + 1] += col_ptr[j];
        }
        let mut next = col_ptr.clone();
        let mut by_col: Vec<(usize, f64)> = vec![(0, 0.0); triplets.len()];
        for &(i, j, v) in triplets {
            by_col[next[j]] = (i, v);
            next[j] += 1;
        }
        let mut out_ptr = Vec::with_capacity(n + 1);
        let mut row_idx = Vec::with_capacity(triplets.len());
        let mut values = Vec::with_capacity(triplets.len());
        out_ptr.push(0usize);
        for j in 0..n {
            let column = &mut by_col[col_ptr[j]..col_ptr[j + 1]];
            column.sort_by_key(|&(i, _)| i);
            for &(i, v) in column.iter() {
                if row_idx.len() > out_ptr[j] && *row_idx.last().expect("nonempty") == i {
                    *values.last_mut().expect("nonempty") += v;
                } else {
                    row_idx.push(i);
                    values.push(v);
                }
            }
            out_ptr.push(row_idx.len());
        }
        let symbolic = SymbolicSparseColMat::new_checked(n, n, out_ptr, None, row_idx);
        Ok(SparseMatrix { inner: SparseColMat::new(symbolic, values) })
    }

    /// Dimension n.
    pub fn dim(&self) -> usize {
        self.inner.nrows()
    }

    /// Number of stored entries.
    pub fn nnz(&self) -> usize {
        self.inner.compute_nnz()
    }

    /// The faer matrix.
    pub fn faer(&self) -> &SparseColMat<usize, f64> {
        &self.inner
    }

    /// y = A x, column by column in storage order (deterministic).
    pub fn mul_vec(&self, x: &[f64], y: &mut [f64]) {
        y.iter_mut().for_each(|v| *v = 0.0);
        let a = self.inner.as_ref();
        let (col_ptr, row_idx, val) = (a.col_ptr(), a.row_idx(), a.val());
        for j in 0..self.dim() {
            let xj = x[j];
            for k in col_ptr[j]..col_ptr[j + 1] {
                y[row_idx[k]] += val[k] * xj;
            }
        }
    }

    /// y = A x for a symmetric A (full storage), as y_j = Σᵢ A_ij x_i over column j (a gather:
    /// Aᵀ x = A x). The terms are summed in the same order as by [`SparseMatrix::mul_vec`], so the
    /// result is the same when the stored values are exactly symmetric; about twice as fast (no
    /// scattered writes).
    pub fn mul_vec_symmetric(&self, x: &[f64], y: &mut [f64]) {
        let a = self.inner.as_ref();
        let (col_ptr, row_idx, val) = (a.col_ptr(), a.row_idx(), a.val());
        for (j, yj) in y.iter_mut().enumerate().take(self.dim()) {
            let range = col_ptr[j]..col_ptr[j + 1];
            *yj = row_idx[range.clone()].iter().zip(&val[range]).fold(0.0, |acc, (&i, &v)| acc + v * x[i]);
        }
    }

    /// Y = A X for a symmetric A and a block X of columns (column-major, length n each): each
    /// column exactly as by [`SparseMatrix::mul_vec_symmetric`] (same terms, same order), but A
    /// is read from memory once for the whole block instead of once per column.
    pub fn mul_block_symmetric(&self, x: &[f64], y: &mut [f64]) {
        let a = self.inner.as_ref();
        gather_block(a.col_ptr(), a.row_idx(), a.val(), x, y);
    }

    /// The entries (row, column, value) in storage order.
    pub fn triplets(&self) -> Vec<Triplet> {
        let a = self.inner.as_ref();
        let (col_ptr, row_idx, val) = (a.col_ptr(), a.row_idx(), a.val());
        (0..self.dim()).flat_map(|j| (col_ptr[j]..col_ptr[j + 1]).map(move |k| (row_idx[k], j, val[k]))).collect()
    }

    /// Matrix Market coordinate text (`general`, 1-based), e.g. for cross-checks with scipy.
    pub fn to_matrix_market(&self) -> String {
        let t = self.triplets();
        let mut s =
            format!("%%MatrixMarket matrix coordinate real general\n{} {} {}\n", self.dim(), self.dim(), t.len());
        for (i, j, v) in t {
            s.push_str(&format!("{} {} {:e}\n", i + 1, j + 1, v));
        }
        s
    }
}

/// Y = A X for a symmetric A in compressed columns (col_ptr, row_idx, vals) and a block X of
/// columns of length n = col_ptr.len() − 1: y_qj = Σ_k vals_k · x_q[row_idx_k] over column j (a
/// gather: Aᵀ = A), the terms of a column summed in storage order, the matrix read once for the
/// whole block. The two halves of the rows j run in parallel when the caller is not a rayon
/// worker ([`super::halves`]); every y_qj is the same sum either way.
pub(crate) fn gather_block(col_ptr: &[usize], row_idx: &[usize], vals: &[f64], x: &[f64], y: &mut [f64]) {
    let n = col_ptr.len().saturating_sub(1);
    let k = x.len() / n.max(1);
    let y = MatMut::from_column_major_slice_mut(y, n, k);
    row_halves(y, |mut part, first| {
        for r in 0..part.nrows() {
            let j = first + r;
            let range = col_ptr[j]..col_ptr[j + 1];
            let (rows, v) = (&row_idx[range.clone()], &vals[range]);
            for q in 0..k {
                let xq = &x[q * n..(q + 1) * n];
                part[(r, q)] = rows.iter().zip(v).fold(0.0, |acc, (&i, &m)| acc + m * xq[i]);
            }
        }
    });
}

/// Sparse LU with partial pivoting and a fill-reducing column ordering (faer, sequential).
#[derive(Debug)]
pub struct SparseLu {
    symbolic: SymbolicLu<usize>,
    numeric: NumericLu<usize, f64>,
    n: usize,
}

impl SparseLu {
    /// Factors `a`; a singular matrix is a `LinearAlgebra` error.
    pub fn factor(a: &SparseMatrix) -> Result<Self> {
        let m = a.faer().as_ref();
        let symbolic = factorize_symbolic_lu(m.symbolic(), Default::default())
            .map_err(|e| GeomError::LinearAlgebra(format!("symbolic LU: {e:?}")))?;
        let mut numeric = NumericLu::new();
        let par = Par::Seq;
        let mut buf = MemBuffer::new(symbolic.factorize_numeric_lu_scratch::<f64>(par, Default::default()));
        symbolic
            .factorize_numeric_lu(&mut numeric, m, par, MemStack::new(&mut buf), Default::default())
            .map_err(|e| GeomError::LinearAlgebra(format!("numeric LU (is Q − σS singular? move σ): {e:?}")))?;
        Ok(SparseLu { symbolic, numeric, n: a.dim() })
    }

    /// Solves A x = b in place.
    pub fn solve_in_place(&self, b: &mut [f64]) {
        let lu = LuRef::new_unchecked(&self.symbolic, &self.numeric);
        let par = Par::Seq;
        let mut buf = MemBuffer::new(self.symbolic.solve_in_place_scratch::<f64>(1, par));
        let rhs = MatMut::from_column_major_slice_mut(b, self.n, 1);
        lu.solve_in_place_with_conj(Conj::No, rhs, par, MemStack::new(&mut buf));
    }
}

/// Sparse Cholesky L Lᵀ with AMD ordering (faer, supernodal or simplicial, sequential) of a
/// symmetric positive definite matrix given in full storage (only the lower triangle is read).
#[derive(Debug)]
pub struct SparseCholesky {
    symbolic: SymbolicCholesky<usize>,
    values: Vec<f64>,
    n: usize,
}

impl SparseCholesky {
    /// Factors `a`; a matrix that is not positive definite is a `LinearAlgebra` error.
    pub fn factor(a: &SparseMatrix) -> Result<Self> {
        let m = a.faer().as_ref();
        let symbolic = factorize_symbolic_cholesky(m.symbolic(), Side::Lower, Default::default(), Default::default())
            .map_err(|e| GeomError::LinearAlgebra(format!("symbolic Cholesky: {e:?}")))?;
        let values = numeric_llt(&symbolic, m)
            .ok_or_else(|| GeomError::LinearAlgebra("matrix is not positive definite".into()))?;
        Ok(SparseCholesky { symbolic, values, n: a.dim() })
    }

    /// Number of stored entries of L.
    pub fn factor_nnz(&self) -> usize {
        self.values.len()
    }

    /// Solves A x = b in place.
    pub fn solve_in_place(&self, b: &mut [f64]) {
        let llt = LltRef::new(&self.symbolic, &self.values);
        let par = Par::Seq;
        let mut buf = MemBuffer::new(self.symbolic.solve_in_place_scratch::<f64>(1, par));
        let rhs = MatMut::from_column_major_slice_mut(b, self.n, 1);
        llt.solve_in_place_with_conj(Conj::No, rhs, par, MemStack::new(&mut buf));
    }
}

/// A factorization of Q − σS for shift-invert: Cholesky when it is positive definite (σ below the
/// spectrum), LU with partial pivoting otherwise.
#[derive(Debug)]
pub enum ShiftedFactor {
    /// Q − σS is SPD.
    Cholesky(SparseCholesky),
    /// Q − σS is indefinite.
    Lu(SparseLu),
}

impl ShiftedFactor {
    /// Tries Cholesky first, then LU.
    pub fn factor(a: &SparseMatrix) -> Result<Self> {
        match SparseCholesky::factor(a) {
            Ok(c) => Ok(ShiftedFactor::Cholesky(c)),
            Err(_) => Ok(ShiftedFactor::Lu(SparseLu::factor(a)?)),
        }
    }

    /// Solves A x = b in place.
    pub fn solve_in_place(&self, b: &mut [f64]) {
        match self {
            ShiftedFactor::Cholesky(c) => c.solve_in_place(b),
            ShiftedFactor::Lu(l) => l.solve_in_place(b),
        }
    }

    /// "cholesky" or "lu".
    pub fn kind(&self) -> &'static str {
        match self {
            ShiftedFactor::Cholesky(_) => "cholesky",
            ShiftedFactor::Lu(_) => "lu",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// faer's parallel supernodal factorization gives the sequential factor's bits: the LLᵀ at
    /// σ = −1 and the LDLᵀ at σ = −10⁻³ of the 112 × 81 catenoid's full operator (26 544
    /// unknowns, 2.9 M factor entries under METIS' ordering, supernodes up to a few hundred columns) with `Par::Seq`
    /// and with `Par::rayon(2)` and `Par::rayon(4)`, run on pools of 1 and 2 threads.
    #[test]
    fn parallel_factors_are_bit_identical_to_sequential() {
        use crate::spectra::JacobiOperator;
        use crate::surfaces::{discrete_catenoid, DiscreteCatenoidParams};
        let surface = discrete_catenoid(&DiscreteCatenoidParams::symmetric(112, 81, 1.91, 1.0).unwrap()).unwrap();
        let op = JacobiOperator::new(&surface, 0.0).unwrap();
        let pencil = super::super::SymmetricPencil::from_triplets(op.dim(), &op.q, &op.s).unwrap();
        for (sigma, numeric) in [(-1.0, numeric_llt_with as NumericWith), (-1e-3, numeric_ldlt_with)] {
            let factor = |par| pencil.numeric_with(sigma, numeric, par).expect("factor");
            let sequential = factor(Par::Seq);
            assert!(sequential.len() > 2_500_000);
            for threads in [1, 2] {
                let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
                for par in [Par::rayon(2), Par::rayon(4)] {
                    let parallel = pool.install(|| factor(par));
                    let same = sequential.iter().zip(&parallel).all(|(a, b)| a.to_bits() == b.to_bits());
                    assert!(same, "σ = {sigma}, {threads} thread(s), {par:?}");
                }
            }
        }
    }

    /// Duplicates are summed, y = A x is exact for small integers, and Cholesky/LU solve a 3 × 3
    /// SPD system to rounding.
    #[test]
    fn triplets_products_and_solves() {
        let t =
            [(0, 0, 4.0), (1, 1, 3.0), (0, 1, 1.0), (1, 0, 1.0), (2, 2, 2.0), (0, 0, 1.0), (2, 1, -1.0), (1, 2, -1.0)];
        let a = SparseMatrix::from_triplets(3, &t).unwrap();
        assert_eq!(a.nnz(), 7);
        let mut y = vec![0.0; 3];
        a.mul_vec(&[1.0, 2.0, 3.0], &mut y);
        assert_eq!(y, vec![7.0, 4.0, 4.0]);
        // The gather product of the symmetric A: the same hand-computed A x = (5·1 + 1·2, …).
        let mut y_sym = vec![f64::NAN; 3];
        a.mul_vec_symmetric(&[1.0, 2.0, 3.0], &mut y_sym);
        assert_eq!(y_sym, vec![7.0, 4.0, 4.0]);
        // Non-integer symmetric values: the same terms in the same order, so bit-identical.
        let n = 40;
        let val = |i: usize, j: usize| ((i * 7 + j * 7 + i * j) % 13) as f64 / 3.0 + 0.1;
        let t: Vec<Triplet> = (0..n)
            .flat_map(|i| (0..n).filter(move |j| (i * j + i + j) % 5 == 0).map(move |j| (i, j, val(i, j))))
            .collect();
        let b = SparseMatrix::from_triplets(n, &t).unwrap();
        let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin()).collect();
        let (mut y1, mut y2) = (vec![0.0; n], vec![0.0; n]);
        b.mul_vec(&x, &mut y1);
        b.mul_vec_symmetric(&x, &mut y2);
        assert_eq!(y1, y2);
        // A block of three columns: each bit-identical to its own product.
        let xs: Vec<f64> = (0..3 * n).map(|i| (i as f64 * 0.61).cos()).collect();
        let mut ys = vec![f64::NAN; 3 * n];
        b.mul_block_symmetric(&xs, &mut ys);
        for c in 0..3 {
            b.mul_vec_symmetric(&xs[c * n..(c + 1) * n], &mut y2);
            assert_eq!(&ys[c * n..(c + 1) * n], &y2[..]);
        }
        for solver in [ShiftedFactor::factor(&a).unwrap(), ShiftedFactor::Lu(SparseLu::factor(&a).unwrap())] {
            let mut b = y.clone();
            solver.solve_in_place(&mut b);
            for (x, e) in b.iter().zip([1.0, 2.0, 3.0]) {
                assert!((x - e).abs() < 1e-14);
            }
        }
        assert!(SparseMatrix::from_triplets(2, &[(0, 2, 1.0)]).is_err());
        assert!(SparseMatrix::from_triplets(2, &[(0, 0, f64::NAN)]).is_err());
    }
}

//! Nested dissection fill-reducing ordering of a symmetric sparsity pattern by METIS
//! (`METIS_NodeND`: Karypis & Kumar, *A fast and high quality multilevel scheme for partitioning
//! irregular graphs*, SIAM J. Sci. Comput. 20, 1998): the graph is coarsened by heavy-edge
//! matching, a vertex separator is found on the coarsest graph and refined on the way back up,
//! both sides are ordered recursively and the separator last; small parts are ordered by minimum
//! degree. On the meshes of §6.5 (a catenoid's vertex graph is a cylinder) the separators are
//! O(√n) vertices and the factor has O(n log n) entries.
//!
//! Unknowns that come in blocks of three with one pattern (the full operator's 3 × 3 blocks per
//! pair of interior vertices) are ordered as one vertex: the vertex graph is dissected and each
//! vertex expanded to its three consecutive unknowns (a third of the graph for METIS, and the
//! same separators as on the scalar graph, whose three copies of each vertex are
//! indistinguishable).
//!
//! The caller keeps the permutation only when its symbolic factor is smaller than AMD's (it
//! compares the exact counts of both symbolic factorizations).

use crate::error::{GeomError, Result};

/// The vertex graph (adjacency lists without self loops) of a column pattern, compressed by
/// `block` (1 or 3): vertex i/block for unknown i.
fn vertex_graph(n: usize, col_ptr: &[usize], row_idx: &[usize], block: usize) -> Vec<Vec<usize>> {
    let m = n / block;
    let mut adj = vec![Vec::new(); m];
    for j in 0..n {
        for &i in &row_idx[col_ptr[j]..col_ptr[j + 1]] {
            if i / block != j / block {
                adj[j / block].push(i / block);
            }
        }
    }
    for a in &mut adj {
        a.sort_unstable();
        a.dedup();
    }
    adj
}

/// 3 when the unknowns form 3 × 3 blocks of one pattern (every entry's whole block is stored).
fn block_size(n: usize, col_ptr: &[usize], row_idx: &[usize]) -> usize {
    if !n.is_multiple_of(3) {
        return 1;
    }
    let blocks = vertex_graph(n, col_ptr, row_idx, 3);
    let block_entries: usize = blocks.iter().map(|a| a.len() + 1).sum();
    if 9 * block_entries == row_idx.len() {
        3
    } else {
        1
    }
}

/// The options set beyond METIS' defaults: the random seed fixed (one seed makes the ordering a
/// function of the graph alone) and 0-based numbering.
const METIS_OPTIONS: [(metis_sys::moptions_et, i32); 2] =
    [(metis_sys::moptions_et_METIS_OPTION_SEED, 1), (metis_sys::moptions_et_METIS_OPTION_NUMBERING, 0)];

/// Serializes METIS calls: its random generator (GKlib's Mersenne twister) is one process-wide
/// state, reseeded at the start of each call, so two concurrent calls would interleave draws.
static METIS_LOCK: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// METIS' multilevel nested dissection (`METIS_NodeND`, Karypis & Kumar 1998) of the vertex
/// graph `adj`, seed fixed: the order new → old vertex.
fn metis_dissect(adj: &[Vec<usize>], set: &[(metis_sys::moptions_et, i32)]) -> Result<Vec<usize>> {
    use metis_sys as m;
    let too_big =
        || GeomError::LinearAlgebra(format!("a graph of {} vertices exceeds METIS' 32-bit indices", adj.len()));
    let idx = |v: usize| i32::try_from(v).map_err(|_| too_big());
    let mut nvtxs = idx(adj.len())?;
    let mut xadj = Vec::with_capacity(adj.len() + 1);
    xadj.push(0);
    let mut adjncy = Vec::with_capacity(adj.iter().map(Vec::len).sum());
    for a in adj {
        for &w in a {
            adjncy.push(idx(w)?);
        }
        xadj.push(idx(adjncy.len())?);
    }
    let mut options = [0; m::METIS_NOPTIONS as usize];
    let (mut perm, mut iperm) = (vec![0; adj.len()], vec![0; adj.len()]);
    let _serial = METIS_LOCK.lock().unwrap_or_else(|e| e.into_inner());
    // SAFETY: `options` has METIS_NOPTIONS entries; xadj (nvtxs + 1), adjncy (xadj[nvtxs]), perm
    // and iperm (nvtxs) are the lengths METIS_NodeND reads and writes; vwgt null means unit
    // weights; METIS keeps no pointer after returning.
    let status = unsafe {
        m::METIS_SetDefaultOptions(options.as_mut_ptr());
        for &(key, value) in set {
            options[key as usize] = value;
        }
        m::METIS_NodeND(
            &mut nvtxs,
            xadj.as_mut_ptr(),
            adjncy.as_mut_ptr(),
            std::ptr::null_mut(),
            options.as_mut_ptr(),
            perm.as_mut_ptr(),
            iperm.as_mut_ptr(),
        )
    };
    if status != m::rstatus_et_METIS_OK {
        return Err(GeomError::LinearAlgebra(format!("METIS_NodeND returned status {status}")));
    }
    // perm[new] = old (METIS manual §5.5: row i of the permuted matrix is row perm[i]).
    Ok(perm.into_iter().map(|v| v as usize).collect())
}

/// The nested dissection permutation (new → old unknown) of the symmetric pattern `col_ptr`,
/// `row_idx` (both triangles stored) of dimension `n`, on the vertex graph.
pub(crate) fn nested_dissection(n: usize, col_ptr: &[usize], row_idx: &[usize]) -> Result<Vec<usize>> {
    let block = block_size(n, col_ptr, row_idx);
    let order = metis_dissect(&vertex_graph(n, col_ptr, row_idx, block), &METIS_OPTIONS)?;
    Ok(order.into_iter().flat_map(|v| (0..block).map(move |c| block * v + c)).collect())
}

/// The inverse of a permutation.
pub(crate) fn inverse(forward: &[usize]) -> Vec<usize> {
    let mut inv = vec![0; forward.len()];
    for (new, &old) in forward.iter().enumerate() {
        inv[old] = new;
    }
    inv
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The pattern (both triangles) of a `w` × `h` grid graph with 3 × 3 blocks per edge.
    fn grid_blocks(w: usize, h: usize) -> (usize, Vec<usize>, Vec<usize>) {
        let id = |x: usize, y: usize| y * w + x;
        let mut cols = vec![Vec::new(); 3 * w * h];
        for y in 0..h {
            for x in 0..w {
                let mut nb = vec![id(x, y)];
                if x > 0 {
                    nb.push(id(x - 1, y));
                }
                if x + 1 < w {
                    nb.push(id(x + 1, y));
                }
                if y > 0 {
                    nb.push(id(x, y - 1));
                }
                if y + 1 < h {
                    nb.push(id(x, y + 1));
                }
                for c in 0..3 {
                    let col = &mut cols[3 * id(x, y) + c];
                    for &v in &nb {
                        col.extend((0..3).map(|d| 3 * v + d));
                    }
                    col.sort_unstable();
                }
            }
        }
        let mut col_ptr = vec![0];
        let mut row_idx = Vec::new();
        for c in &cols {
            row_idx.extend(c);
            col_ptr.push(row_idx.len());
        }
        (3 * w * h, col_ptr, row_idx)
    }

    /// A permutation of every unknown, blocks kept together, on a 30 × 40 grid graph with
    /// 3 × 3 blocks: each vertex once, its three unknowns consecutive.
    #[test]
    fn ordering_is_a_block_permutation() {
        let (n, col_ptr, row_idx) = grid_blocks(30, 40);
        assert_eq!(block_size(n, &col_ptr, &row_idx), 3);
        let p = nested_dissection(n, &col_ptr, &row_idx).unwrap();
        let mut sorted = p.clone();
        sorted.sort_unstable();
        assert_eq!(sorted, (0..n).collect::<Vec<_>>());
        assert!(p.chunks(3).all(|b| b[0] % 3 == 0 && b[1] == b[0] + 1 && b[2] == b[0] + 2));
        assert_eq!(inverse(&inverse(&p)), p);
    }

    /// The ordering is a function of the pattern alone: the same permutation from repeated calls,
    /// on one thread, inside rayon pools of one and two threads, and from two threads at once
    /// (METIS' random generator is one process-wide state, reseeded per call under a lock).
    #[test]
    fn ordering_is_deterministic() {
        let (n, col_ptr, row_idx) = grid_blocks(60, 50);
        let order = || nested_dissection(n, &col_ptr, &row_idx).unwrap();
        let first = order();
        assert_eq!(order(), first);
        for threads in [1, 2] {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
            let (a, b) = pool.install(|| rayon::join(order, order));
            assert_eq!(a, first, "{threads} threads");
            assert_eq!(b, first, "{threads} threads");
        }
        let (a, b) = std::thread::scope(|s| {
            let (a, b) = (s.spawn(order), s.spawn(order));
            (a.join().unwrap(), b.join().unwrap())
        });
        assert!(a == first && b == first);
    }

    /// The full operator of a 112 × 81 catenoid (26 544 unknowns, §6.5): the pencil keeps the
    /// ordering with the smaller symbolic factor (METIS' nested dissection: 2.88 M entries, AMD:
    /// 3.28 M, so METIS), and λ₀ (the window [−1, −10⁻³), certified) from the dissection-ordered
    /// factorization agrees with the AMD-ordered one to 1e-10 relative (both converge
    /// ν = 1/(λ − lo) to the Krylov tolerance 1e-11).
    #[test]
    fn ordering_choice_keeps_the_smaller_factor_and_the_eigenvalues() {
        use crate::linalg::inertia::OrderingsTried;
        use crate::linalg::{eigenpairs_in_window, FillOrdering, SliceOptions, SymmetricPencil};
        use crate::spectra::JacobiOperator;
        use crate::surfaces::{discrete_catenoid, DiscreteCatenoidParams};
        let surface = discrete_catenoid(&DiscreteCatenoidParams::symmetric(112, 81, 1.91, 1.0).unwrap()).unwrap();
        let op = JacobiOperator::new(&surface, 0.0).unwrap();
        let n = op.dim();
        let pencil = |t| SymmetricPencil::with_orderings(n, &op.q, &op.s, t).unwrap();
        let (nd, amd) = (pencil(OrderingsTried::Dissection), pencil(OrderingsTried::Amd));
        let chosen = SymmetricPencil::from_triplets(n, &op.q, &op.s).unwrap();
        assert_eq!(chosen.factor_nnz(), nd.factor_nnz().min(amd.factor_nnz()));
        assert!(nd.factor_nnz() < amd.factor_nnz());
        assert_eq!(chosen.ordering(), FillOrdering::NestedDissection);
        let lambda0 = |p: &SymmetricPencil| {
            let w = eigenpairs_in_window(p, -1.0, -1e-3, &SliceOptions::default()).unwrap();
            assert!(w.certified && w.pairs.values.len() == 1);
            w.pairs.values[0]
        };
        let (a, b) = (lambda0(&nd), lambda0(&amd));
        assert!((a - b).abs() <= 1e-10 * a.abs(), "{a} vs {b}");
        eprintln!("factor nnz: nested dissection {}, AMD {}", nd.factor_nnz(), amd.factor_nnz());
    }
}

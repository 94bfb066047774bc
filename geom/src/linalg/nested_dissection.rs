//! Nested dissection fill-reducing ordering of a symmetric sparsity pattern (George 1973, with
//! level-set separators: George & Liu, *Computer Solution of Large Sparse Positive Definite
//! Systems*, §8): a breadth-first level structure from a pseudo-peripheral vertex, the middle
//! level as separator, both sides ordered recursively, the separator last. On the meshes of
//! §6.5 (a catenoid's vertex graph is a cylinder) the level sets are rings, separators of
//! O(√n) vertices, and the factor has O(n log n) entries.
//!
//! Unknowns that come in blocks of three with one pattern (the full operator's 3 × 3 blocks per
//! pair of interior vertices) are ordered as one vertex: the vertex graph is dissected and each
//! vertex expanded to its three consecutive unknowns.
//!
//! [`fill_reducing_ordering`] returns the permutation only when its symbolic factor is smaller
//! than AMD's (the caller compares the exact counts of both symbolic factorizations).

/// Graphs with at most this many vertices are leaves of the dissection (kept in their order).
const LEAF: usize = 64;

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

/// Breadth-first levels of the vertices `inside` (marked by `mark[v] == tag`) from `root`.
fn levels(adj: &[Vec<usize>], mark: &[u32], tag: u32, root: usize, level: &mut [usize]) -> Vec<Vec<usize>> {
    let mut out = vec![vec![root]];
    level[root] = 0;
    let mut seen = vec![root];
    loop {
        let mut next = Vec::new();
        for &v in out.last().expect("one level") {
            for &w in &adj[v] {
                if mark[w] == tag && level[w] == usize::MAX {
                    level[w] = out.len();
                    next.push(w);
                    seen.push(w);
                }
            }
        }
        if next.is_empty() {
            break;
        }
        out.push(next);
    }
    for v in seen {
        level[v] = usize::MAX;
    }
    out
}

/// The dissection order (new → old vertex) of the vertex graph.
fn dissect(adj: &[Vec<usize>]) -> Vec<usize> {
    let m = adj.len();
    let mut mark = vec![0u32; m];
    let mut level = vec![usize::MAX; m];
    let mut order = Vec::with_capacity(m);
    let mut next_tag = 1u32;
    // Work list of (vertices, placed): a part is split into (side A, side B, separator); the
    // separator is emitted after both sides, so parts are pushed in reverse emission order.
    enum Task {
        Part(Vec<usize>),
        Emit(Vec<usize>),
    }
    let mut stack = vec![Task::Part((0..m).collect())];
    while let Some(task) = stack.pop() {
        let part = match task {
            Task::Emit(v) => {
                order.extend(v);
                continue;
            }
            Task::Part(p) => p,
        };
        if part.len() <= LEAF {
            order.extend(part);
            continue;
        }
        let tag = next_tag;
        next_tag += 1;
        part.iter().for_each(|&v| mark[v] = tag);
        // Pseudo-peripheral root: the last level's first vertex, twice.
        let mut root = part[0];
        let mut lv = levels(adj, &mark, tag, root, &mut level);
        for _ in 0..2 {
            let far = lv.last().expect("one level")[0];
            let again = levels(adj, &mark, tag, far, &mut level);
            if again.len() <= lv.len() {
                break;
            }
            (root, lv) = (far, again);
        }
        let _ = root;
        let reached: usize = lv.iter().map(Vec::len).sum();
        if reached < part.len() {
            // Disconnected: the component of the root, then the rest, as independent parts.
            let component: Vec<usize> = lv.concat();
            let inside: std::collections::HashSet<usize> = component.iter().copied().collect();
            let rest: Vec<usize> = part.into_iter().filter(|v| !inside.contains(v)).collect();
            stack.push(Task::Part(rest));
            stack.push(Task::Part(component));
            continue;
        }
        if lv.len() < 3 {
            order.extend(part);
            continue;
        }
        // The separator: the level where the cumulative count passes half.
        let mut acc = 0;
        let mut mid = 1;
        for (k, l) in lv.iter().enumerate() {
            acc += l.len();
            if 2 * acc >= part.len() {
                mid = k.clamp(1, lv.len() - 2);
                break;
            }
        }
        let below: Vec<usize> = lv[..mid].concat();
        let above: Vec<usize> = lv[mid + 1..].concat();
        stack.push(Task::Emit(lv[mid].clone()));
        stack.push(Task::Part(above));
        stack.push(Task::Part(below));
    }
    order
}

/// A nested dissection permutation (new → old unknown) of the symmetric pattern `col_ptr`,
/// `row_idx` (both triangles stored) of dimension `n`.
pub(crate) fn nested_dissection(n: usize, col_ptr: &[usize], row_idx: &[usize]) -> Vec<usize> {
    let block = block_size(n, col_ptr, row_idx);
    let order = dissect(&vertex_graph(n, col_ptr, row_idx, block));
    order.into_iter().flat_map(|v| (0..block).map(move |c| block * v + c)).collect()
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

    /// A permutation of every unknown, blocks kept together, on a 30 × 40 grid graph with
    /// 3 × 3 blocks: each vertex once, its three unknowns consecutive.
    #[test]
    fn ordering_is_a_block_permutation() {
        let (w, h) = (30, 40);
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
        let n = 3 * w * h;
        assert_eq!(block_size(n, &col_ptr, &row_idx), 3);
        let p = nested_dissection(n, &col_ptr, &row_idx);
        let mut sorted = p.clone();
        sorted.sort_unstable();
        assert_eq!(sorted, (0..n).collect::<Vec<_>>());
        assert!(p.chunks(3).all(|b| b[0] % 3 == 0 && b[1] == b[0] + 1 && b[2] == b[0] + 2));
        assert_eq!(inverse(&inverse(&p)), p);
    }

    /// The full operator of a 112 × 81 catenoid (26 544 unknowns, §6.5): the pencil keeps the
    /// ordering with the smaller symbolic factor (level-set dissection: 4.10 M entries, AMD:
    /// 3.28 M here, so AMD), and λ₀ (the window [−1, −10⁻³), certified) from the dissection-ordered
    /// factorization agrees with the AMD-ordered one to 1e-10 relative (both converge
    /// ν = 1/(λ − lo) to the Krylov tolerance 1e-11).
    #[test]
    fn ordering_choice_keeps_the_smaller_factor_and_the_eigenvalues() {
        use crate::linalg::inertia::OrderingsTried;
        use crate::linalg::{eigenpairs_in_window, SliceOptions, SymmetricPencil};
        use crate::spectra::JacobiOperator;
        use crate::surfaces::{discrete_catenoid, DiscreteCatenoidParams};
        let surface = discrete_catenoid(&DiscreteCatenoidParams::symmetric(112, 81, 1.91, 1.0).unwrap()).unwrap();
        let op = JacobiOperator::new(&surface, 0.0).unwrap();
        let n = op.dim();
        let pencil = |t| SymmetricPencil::with_orderings(n, &op.q, &op.s, t).unwrap();
        let (nd, amd) = (pencil(OrderingsTried::Dissection), pencil(OrderingsTried::Amd));
        let chosen = SymmetricPencil::from_triplets(n, &op.q, &op.s).unwrap();
        assert_eq!(chosen.factor_nnz(), nd.factor_nnz().min(amd.factor_nnz()));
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

//! Deterministic two-way parallelism for the memory-bound block operations of the Krylov step.
//!
//! Each operation is split into two fixed halves — rows of a tall block — that run under
//! `rayon::join`. The split depends only on the sizes, never on the thread count, so the results
//! are bit-identical on one thread or many. Why halves: a Gram–Schmidt pass streams the basis from
//! memory, and on this 2-core machine one core reads ≈ 5–11 GB/s while two read ≈ 19–23 GB/s
//! (measured), so a row-split pass over a 10⁵ × 96 basis takes 8–10 ms instead of 20 ms.
//!
//! The halves run in parallel only when the caller is not itself a rayon worker ([`join`]).
//! Inside a pool (the runner's sweep runs each point on one) the other threads are busy with
//! other work, and a thread waiting in a join steals whatever is queued — possibly a whole other
//! sweep point — and returns to this one only when that is done: with parallel halves inside
//! the runner's pool, `experiments/catenoid_spectrum.toml` took 58 s instead of 47 s (its
//! 448 × 321 full-operator point 25.5 s instead of 16 s). There the halves run one after the other.
//!
//! The block solve is split by columns only on request ([`column_halves`], the Krylov option
//! `split_solves`): faer's supernodal solve of 2 + 2 columns differs in the last bits from one
//! of 4 (measured on the bench's factor), so that split changes the results, and without an
//! idle core it only reads the factor twice.

use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, MatMut, MatRef, Par};

/// Fewer rows than this are not split (a join costs microseconds; a pass over 8192 rows of a
/// block of a few columns is about that).
const MIN_SPLIT_ROWS: usize = 8192;

/// The row where a tall block of `n` rows is split (a multiple of 8, for aligned halves), or
/// `None` when it is too short to split.
fn row_split(n: usize) -> Option<usize> {
    (n >= MIN_SPLIT_ROWS).then(|| n / 2 / 8 * 8)
}

/// `(a(), b())`, the two in parallel when the caller is not a rayon worker (module doc): for
/// work whose results do not depend on which thread runs it.
pub fn join<A, B, RA, RB>(a: A, b: B) -> (RA, RB)
where
    A: FnOnce() -> RA + Send,
    B: FnOnce() -> RB + Send,
    RA: Send,
    RB: Send,
{
    if rayon::current_thread_index().is_some() {
        (a(), b())
    } else {
        rayon::join(a, b)
    }
}

/// C = Aᵀ B (w × k) for tall A (n × w) and B (n × k): the two row halves' products, summed.
pub(crate) fn tall_inner(c: MatMut<'_, f64>, a: MatRef<'_, f64>, b: MatRef<'_, f64>) {
    let mut c = c;
    let Some(mid) = row_split(a.nrows()) else {
        matmul(c, Accum::Replace, a.transpose(), b, 1.0, Par::Seq);
        return;
    };
    let (a1, a2) = a.split_at_row(mid);
    let (b1, b2) = b.split_at_row(mid);
    let mut c2 = Mat::<f64>::zeros(c.nrows(), c.ncols());
    join(
        || matmul(c.as_mut(), Accum::Replace, a1.transpose(), b1, 1.0, Par::Seq),
        || matmul(c2.as_mut(), Accum::Replace, a2.transpose(), b2, 1.0, Par::Seq),
    );
    c += &c2;
}

/// X ← α A C (`Accum::Replace`) or X ← X + α A C (`Accum::Add`) for tall X (n × k) and A
/// (n × w), by row halves.
pub(crate) fn tall_update(x: MatMut<'_, f64>, accum: Accum, a: MatRef<'_, f64>, c: MatRef<'_, f64>, alpha: f64) {
    let Some(mid) = row_split(x.nrows()) else {
        matmul(x, accum, a, c, alpha, Par::Seq);
        return;
    };
    let (x1, x2) = x.split_at_row_mut(mid);
    let (a1, a2) = a.split_at_row(mid);
    join(|| matmul(x1, accum, a1, c, alpha, Par::Seq), || matmul(x2, accum, a2, c, alpha, Par::Seq));
}

/// `f` on the two row halves of a tall block (n × k), with the first row of each half.
pub(crate) fn row_halves<F>(x: MatMut<'_, f64>, f: F)
where
    F: Fn(MatMut<'_, f64>, usize) + Sync,
{
    let Some(mid) = row_split(x.nrows()) else {
        f(x, 0);
        return;
    };
    let (x1, x2) = x.split_at_row_mut(mid);
    join(|| f(x1, 0), || f(x2, mid));
}

/// `f` on the two column halves (⌊k/2⌋ and ⌈k/2⌉ columns) of a column-major block of k ≥ 2
/// columns of length n, through [`join`]; on the whole block when k < 2 or n is too short to
/// be split.
pub(crate) fn column_halves<F>(b: &mut [f64], n: usize, f: F)
where
    F: Fn(&mut [f64]) + Sync,
{
    let k = b.len() / n.max(1);
    if k < 2 || row_split(n).is_none() {
        f(b);
        return;
    }
    let (b1, b2) = b.split_at_mut(k / 2 * n);
    join(|| f(b1), || f(b2));
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tall(n: usize, k: usize, seed: usize) -> Mat<f64> {
        Mat::from_fn(n, k, |i, j| (((i * 31 + j * 17 + seed) % 101) as f64 - 50.0) / 37.0)
    }

    #[test]
    fn halves_agree_with_one_product() {
        // n above the split threshold, odd, so the halves are unequal.
        let n = 3 * MIN_SPLIT_ROWS + 5;
        let (a, b) = (tall(n, 7, 1), tall(n, 3, 2));
        let mut c = Mat::<f64>::zeros(7, 3);
        tall_inner(c.as_mut(), a.as_ref(), b.as_ref());
        let mut want = Mat::<f64>::zeros(7, 3);
        matmul(want.as_mut(), Accum::Replace, a.transpose(), b.as_ref(), 1.0, Par::Seq);
        // Summation order differs (two partial sums): rounding ≈ n·u·|a||b| ≈ 1e-10 here.
        assert!((&c - &want).norm_max() <= 1e-12 * want.norm_max() * n as f64);
        let mut x = tall(n, 3, 3);
        let mut y = x.clone();
        tall_update(x.as_mut(), Accum::Add, a.as_ref(), c.as_ref(), -0.5);
        matmul(y.as_mut(), Accum::Add, a.as_ref(), c.as_ref(), -0.5, Par::Seq);
        // Rows are independent: each row's product is the same computation.
        assert!((&x - &y).norm_max() <= 1e-14 * y.norm_max());
    }

    #[test]
    fn halves_do_not_depend_on_the_thread_count() {
        let n = 2 * MIN_SPLIT_ROWS + 3;
        let (a, b) = (tall(n, 5, 4), tall(n, 4, 5));
        let run = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("pool");
            // Inside the pool (halves one after the other) and from outside it (in parallel).
            let inside = pool.install(|| {
                let mut c = Mat::<f64>::zeros(5, 4);
                tall_inner(c.as_mut(), a.as_ref(), b.as_ref());
                c
            });
            let mut outside = Mat::<f64>::zeros(5, 4);
            tall_inner(outside.as_mut(), a.as_ref(), b.as_ref());
            assert_eq!(inside, outside);
            inside
        };
        assert_eq!(run(1), run(2));
    }
}

//! Certified counts and sliced eigenpairs against the dense generalized solver on the thesis'
//! small meshes (§6.5): the 15 × 15 square (588 unknowns, a 392-fold zero eigenvalue) and the
//! 14 × 11 catenoid (378 unknowns, double eigenvalues for every angular number m ≥ 1).

use std::f64::consts::PI;

use super::*;
use crate::error::GeomError;
use crate::linalg::{
    eigenpairs_below_count, eigenpairs_in_window, lowest_eigenpairs_above, BlockKrylovOptions, EigenPairs,
    SliceOptions, SymmetricPencil,
};
use crate::surfaces::{discrete_catenoid, rectangle_grid, DiagonalPattern, DiscreteCatenoidParams};

fn square() -> JacobiOperator {
    let s = rectangle_grid(PI, PI, 15, 15, DiagonalPattern::LowerLeftUpperRight).unwrap();
    JacobiOperator::new(&s, 0.0).unwrap()
}

fn catenoid() -> JacobiOperator {
    let c = discrete_catenoid(&DiscreteCatenoidParams::symmetric(14, 11, 1.91, 1.0).unwrap()).unwrap();
    JacobiOperator::new(&c, 0.0).unwrap()
}

/// (pencil, dense spectrum) of the full operator and of its normal restriction.
fn cases() -> Vec<(&'static str, SymmetricPencil, EigenPairs)> {
    let mut out = Vec::new();
    for (name, op) in [("square", square()), ("catenoid", catenoid())] {
        let normal = NormalJacobiOperator::from_full(&op);
        out.push((name, SymmetricPencil::from_triplets(op.dim(), &op.q, &op.s).unwrap(), op.dense_spectrum().unwrap()));
        out.push((
            name,
            SymmetricPencil::from_triplets(normal.dim(), &normal.q, &normal.s).unwrap(),
            normal.dense_spectrum().unwrap(),
        ));
    }
    out
}

fn dense_count(values: &[f64], sigma: f64) -> usize {
    values.iter().filter(|&&v| v < sigma).count()
}

/// Sylvester counts equal the dense counts at the midpoints of gaps between consecutive distinct
/// eigenvalues (relative gap > 1e-6, far above the 1e-13 rounding of either computation), at ~40
/// shifts spread over each spectrum, below it and above it; every such count is certified.
#[test]
fn inertia_counts_match_dense_solver() {
    for (name, pencil, dense) in cases() {
        let v = &dense.values;
        let mut shifts = vec![v[0] - 1.0, v[v.len() - 1] + 1.0];
        let stride = (v.len() / 40).max(1);
        for i in (1..v.len()).step_by(stride) {
            if v[i] - v[i - 1] > 1e-6 * (1.0 + v[i].abs()) {
                shifts.push(0.5 * (v[i - 1] + v[i]));
            }
        }
        if name == "square" && pencil.dim() == 588 {
            shifts.push(1e-3); // just above the 392-fold zero eigenvalue
        }
        for sigma in shifts {
            let (count, _) = pencil.count_below(sigma).unwrap();
            assert!(count.certified, "{name} n = {}: σ = {sigma} not certified: {count:?}", pencil.dim());
            assert_eq!(count.below, dense_count(v, sigma), "{name} n = {}: σ = {sigma}", pencil.dim());
        }
    }
}

/// The LDLᵀ shortcut on its own (no LBLᵀ fallback): at the gap midpoints of
/// `inertia_counts_match_dense_solver` the unpivoted LDLᵀ exists and passes the check at most
/// shifts, and every count it certifies is the dense count (so D is read correctly); the LBLᵀ
/// count agrees with it. At least 3/4 of the shifts must be certified by LDLᵀ alone, else the
/// shortcut would be a second factorization most of the time.
#[test]
fn ldlt_counts_match_dense_solver() {
    for (name, pencil, dense) in cases() {
        let v = &dense.values;
        let stride = (v.len() / 40).max(1);
        let shifts: Vec<f64> = (1..v.len())
            .step_by(stride)
            .filter(|&i| v[i] - v[i - 1] > 1e-6 * (1.0 + v[i].abs()))
            .map(|i| 0.5 * (v[i - 1] + v[i]))
            .collect();
        let mut certified = 0;
        for &sigma in &shifts {
            let Some(factor) = pencil.factor_ldlt_at(sigma).unwrap() else { continue };
            let Ok(count) = factor.checked_count() else { continue };
            if count.certified {
                certified += 1;
                assert_eq!(count.below, dense_count(v, sigma), "{name} n = {}: LDLᵀ at σ = {sigma}", pencil.dim());
                assert_eq!(count.below, pencil.count_below_lblt(sigma).unwrap().0.below);
            }
        }
        assert!(
            4 * certified >= 3 * shifts.len(),
            "{name} n = {}: {certified}/{} certified",
            pencil.dim(),
            shifts.len()
        );
    }
}

/// A shift at an eigenvalue (to the dense solver's rounding) — simple (catenoid λ₀), double
/// (the first catenoid pair) or 392-fold (the square's 0) — never gives a certified count: either
/// an error (a pivot overflowed) or a count flagged uncertain.
#[test]
fn inertia_at_an_eigenvalue_is_not_certified() {
    for (name, pencil, dense) in cases() {
        let v = &dense.values;
        let double = (1..v.len()).find(|&i| (v[i] - v[i - 1]).abs() < 1e-10 * (1.0 + v[i].abs()));
        let mut shifts = vec![v[0], v[v.len() / 2]];
        if let Some(i) = double {
            shifts.push(v[i]);
        }
        if name == "square" && pencil.dim() == 588 {
            shifts.push(0.0);
        }
        for sigma in shifts {
            if let Some(Ok(count)) = pencil.factor_ldlt_at(sigma).unwrap().map(|f| f.checked_count()) {
                assert!(!count.certified, "{name} n = {}: LDLᵀ at σ = {sigma} certified: {count:?}", pencil.dim());
            }
            if let Ok((count, _)) = pencil.count_below(sigma) {
                assert!(
                    !count.certified,
                    "{name} n = {}: σ = {sigma} at an eigenvalue certified: {count:?}",
                    pencil.dim()
                );
            }
        }
    }
}

/// Nearest dense eigenvalue to `x`.
fn nearest(values: &[f64], x: f64) -> f64 {
    values.iter().copied().min_by(|a, b| (a - x).abs().total_cmp(&(b - x).abs())).unwrap()
}

/// The sliced solver returns exactly the dense eigenvalues of a window (1e-9 relative: Krylov
/// tolerance 1e-11 on ν, amplified by |λ − lo|·(1 + |λ|)), every copy of the catenoid's double
/// eigenvalues, S-orthonormal vectors (1e-12), and residual bounds that hold.
#[test]
fn window_matches_dense_including_double_eigenvalues() {
    let op = catenoid();
    let dense = op.dense_spectrum().unwrap();
    let pencil = SymmetricPencil::from_triplets(op.dim(), &op.q, &op.s).unwrap();
    let (lo, hi) = (3.0, 7.0);
    let w = eigenpairs_in_window(&pencil, lo, hi, &SliceOptions::default()).unwrap();
    let expected: Vec<f64> = dense.values.iter().copied().filter(|&v| v >= lo && v < hi).collect();
    assert!(w.certified);
    assert_eq!(w.pairs.values.len(), expected.len());
    let doubles = expected.windows(2).filter(|p| p[1] - p[0] < 1e-9).count();
    assert!(doubles >= 10, "the window holds double eigenvalues ({doubles})");
    for ((a, b), bound) in w.pairs.values.iter().zip(&expected).zip(&w.error_bounds) {
        assert!((a - b).abs() < 1e-9 * (1.0 + b.abs()), "{a} vs {b}");
        assert!((a - nearest(&dense.values, *a)).abs() <= bound + 1e-12, "bound {bound} violated at {a}");
    }
    let error = orthonormality_error(&op.s, op.dim(), &w.pairs.vectors);
    assert!(error < 1e-12, "max |⟨xᵢ, xⱼ⟩_S − δᵢⱼ| = {error:e}");
}

/// max |⟨xᵢ, xⱼ⟩_S − δᵢⱼ| over the returned vectors. Bound used: 1e-12 — the Gram–Schmidt keeps
/// the basis S-orthonormal to ≈ 1e-14 (it subtracts every coefficient above 1e-14 and repeats a
/// pass below 1e-2 of the norm, `block_krylov_schur`), the Ritz vectors V·Y add √n·u.
fn orthonormality_error(s: &[crate::linalg::Triplet], n: usize, vectors: &[Vec<f64>]) -> f64 {
    let s = crate::linalg::SparseMatrix::from_triplets(n, s).unwrap();
    let mut sx = vec![0.0; n];
    let mut worst = 0.0f64;
    for (i, x) in vectors.iter().enumerate() {
        s.mul_vec(x, &mut sx);
        for (j, y) in vectors.iter().enumerate() {
            let g: f64 = y.iter().zip(&sx).map(|(a, b)| a * b).sum();
            worst = worst.max((g - f64::from(u8::from(i == j))).abs());
        }
    }
    worst
}

/// (name, Q, S, n, dense spectrum, lo, k).
type Run<'a> = (&'a str, &'a [crate::linalg::Triplet], &'a [crate::linalg::Triplet], usize, EigenPairs, f64, usize);

/// Lowest eigenpairs above a shift: the normal-only catenoid from below its spectrum (λ₀ < 0 and
/// the double m = 1, 2 modes), the full square just above its 392-fold zero (the thesis' 2.022,
/// 5.094, 5.148, …), and the full catenoid above −1 (λ₀ and the lowest tangential ones); with block
/// size 1 too, where a single Krylov sequence misses copies of double eigenvalues and the count at
/// `hi` forces the re-search. Each against the dense values to 1e-9 relative, certified.
#[test]
fn lowest_above_matches_dense() {
    let cat = catenoid();
    let sq = square();
    let normal = NormalJacobiOperator::from_full(&cat);
    let runs: Vec<Run> = vec![
        ("catenoid normal", &normal.q, &normal.s, normal.dim(), normal.dense_spectrum().unwrap(), -1.0, 8),
        ("square full", &sq.q, &sq.s, sq.dim(), sq.dense_spectrum().unwrap(), 1e-3, 6),
        ("catenoid full", &cat.q, &cat.s, cat.dim(), cat.dense_spectrum().unwrap(), -1.0, 5),
    ];
    for (name, q, s, n, dense, lo, k) in runs {
        let pencil = SymmetricPencil::from_triplets(n, q, s).unwrap();
        for block in [1, 2, 4] {
            let options =
                SliceOptions { krylov: BlockKrylovOptions { block, ..Default::default() }, ..Default::default() };
            let r = lowest_eigenpairs_above(&pencil, lo, k, &options).unwrap();
            let expected: Vec<f64> = dense.values.iter().copied().filter(|&v| v >= lo).collect();
            assert!(r.certified, "{name} block {block}");
            assert!(r.pairs.values.len() >= k, "{name} block {block}");
            for (a, b) in r.pairs.values.iter().zip(&expected) {
                assert!((a - b).abs() < 1e-9 * (1.0 + b.abs()), "{name} block {block}: {a} vs {b}");
            }
            // The window ends in a gap: the next dense eigenvalue is above hi.
            assert!(expected[r.pairs.values.len()] > r.upper.shift, "{name} block {block}");
            let error = orthonormality_error(s, n, &r.pairs.vectors);
            assert!(error < 1e-12, "{name} block {block}: S-orthonormal to {error:e}");
        }
    }
}

/// A window whose lower end is an eigenvalue is an error (shift-invert at a singular shift), never
/// a certified set.
#[test]
fn window_at_an_eigenvalue_is_not_certified() {
    let op = catenoid();
    let dense = op.dense_spectrum().unwrap();
    let pencil = SymmetricPencil::from_triplets(op.dim(), &op.q, &op.s).unwrap();
    let v = &dense.values;
    let i = (1..v.len()).find(|&i| v[i] > 3.0 && (v[i] - v[i - 1]).abs() < 1e-10).unwrap();
    let w = eigenpairs_in_window(&pencil, v[i], v[i] + 1.0, &SliceOptions::default());
    assert!(matches!(w, Err(GeomError::LinearAlgebra(_))), "{w:?}");
}

/// The face-by-face normal assembly equals the projection of the full operator (entrywise, to
/// 1e-14 relative: the same sums in a different order), for H = 0 and H ≠ 0.
#[test]
fn direct_normal_assembly_equals_projection() {
    let c = discrete_catenoid(&DiscreteCatenoidParams::symmetric(14, 11, 1.91, 1.0).unwrap()).unwrap();
    for h in [0.0, 0.7] {
        let projected = NormalJacobiOperator::from_full(&JacobiOperator::new(&c, h).unwrap());
        let direct = assemble_normal_operator(&c, h).unwrap();
        let n = direct.dim();
        assert_eq!(n, projected.dim());
        for (a, b) in [(&direct.q, &projected.q), (&direct.s, &projected.s)] {
            let (a, b) = (crate::linalg::dense_from_triplets(n, a), crate::linalg::dense_from_triplets(n, b));
            let scale = (0..n).map(|i| b[(i, i)].abs()).fold(0.0, f64::max);
            for j in 0..n {
                for i in 0..n {
                    assert!((a[(i, j)] - b[(i, j)]).abs() < 1e-14 * scale, "H = {h} ({i}, {j})");
                }
            }
        }
    }
}

/// The index from one factorization: 1 for the thesis catenoid (its single negative eigenvalue,
/// dense check), 0 for the square, on both operators; certified. ε = 1e-6 lies far above the
/// square's zero eigenvalues (|λ| < 1e-9) and below the catenoid's smallest |λ| ≈ 1e-3.
#[test]
fn index_from_one_factorization() {
    let sq = rectangle_grid(PI, PI, 15, 15, DiagonalPattern::LowerLeftUpperRight).unwrap();
    let cat = discrete_catenoid(&DiscreteCatenoidParams::symmetric(14, 11, 1.91, 1.0).unwrap()).unwrap();
    for (surface, expected) in [(&sq, 0), (&cat, 1)] {
        for operator in [OperatorChoice::Full, OperatorChoice::Normal] {
            let count = certified_index(surface, 0.0, operator, 1e-6).unwrap();
            assert!(count.certified && count.below == expected, "{operator:?}: {count:?}");
        }
    }
    let dense = JacobiOperator::new(&cat, 0.0).unwrap().dense_spectrum().unwrap();
    assert_eq!(dense.values.iter().filter(|&&v| v < -1e-6).count(), 1);
    assert!(certified_index(&cat, 0.0, OperatorChoice::Full, -1.0).is_err());
}

/// The SPD shortcut: below the spectrum LLᵀ succeeds (count 0, certified, and its solves invert
/// Q − σS: residual of one solve at rounding, 1e-10 relative allows a condition number ~10³ times
/// √n·u·‖A‖); inside the spectrum LLᵀ refuses and the fallback LBLᵀ gives the dense count.
#[test]
fn spd_shortcut_below_the_spectrum_and_fallback_inside() {
    for (name, pencil, dense) in cases() {
        let v = &dense.values;
        let below = v[0] - 0.5;
        assert!(pencil.factor_spd_at(below).unwrap().is_some(), "{name}: LLᵀ below the spectrum");
        let (count, factor) = pencil.count_below_prefer_spd(below).unwrap();
        assert!(count.certified && count.below == 0, "{name}: {count:?}");
        let n = pencil.dim();
        let b: Vec<f64> = (0..n).map(|i| ((i * 7 + 3) % 11) as f64 - 5.0).collect();
        let mut x = b.clone();
        factor.solve_in_place(&mut x);
        let (mut qx, mut sx) = (vec![0.0; n], vec![0.0; n]);
        pencil.q_mul(&x, &mut qx);
        pencil.s_mul(&x, &mut sx);
        let r: f64 = (0..n).map(|i| (qx[i] - below * sx[i] - b[i]).powi(2)).sum::<f64>().sqrt();
        let bn: f64 = b.iter().map(|t| t * t).sum::<f64>().sqrt();
        assert!(r < 1e-10 * bn, "{name}: LLᵀ solve residual {r:e}");
        let inside = 0.5 * (v[n / 2] + v[n / 2 + 1]);
        if v[n / 2 + 1] - v[n / 2] > 1e-6 * (1.0 + v[n / 2].abs()) {
            assert!(pencil.factor_spd_at(inside).unwrap().is_none(), "{name}: LLᵀ of an indefinite matrix");
            let (count, _) = pencil.count_below_prefer_spd(inside).unwrap();
            assert!(count.certified, "{name}: {count:?}");
            assert_eq!(count.below, dense_count(v, inside), "{name}: fallback count");
        }
    }
}

/// The reported error bounds are real bounds, not zeros: every one is positive and finite, below
/// 1e-8 (the Krylov tolerance 1e-11 on ν times (λ − lo)² ≲ 10²), and at least the distance to the
/// dense eigenvalue up to the dense solver's own rounding (1e-12 · (1 + |λ|): an O(n ε κ) error of
/// the 126-unknown normal pencil). Before the fix the bound 1/(θ − ρ) − 1/θ cancelled to exactly
/// 0.0 and the Krylov estimate ρ = ‖E y‖ dropped below the vector's rounding floor.
#[test]
fn error_bounds_are_positive_and_hold() {
    let op = catenoid();
    let normal = NormalJacobiOperator::from_full(&op);
    let dense = normal.dense_spectrum().unwrap();
    let pencil = SymmetricPencil::from_triplets(normal.dim(), &normal.q, &normal.s).unwrap();
    let w = lowest_eigenpairs_above(&pencil, -1.0, 8, &SliceOptions::default()).unwrap();
    assert!(w.error_bounds.len() >= 8);
    for (&l, &bound) in w.pairs.values.iter().zip(&w.error_bounds) {
        assert!(bound > 0.0 && bound < 1e-8, "bound {bound} at λ = {l}");
        let err = (l - nearest(&dense.values, l)).abs();
        assert!(err <= bound + 1e-12 * (1.0 + l.abs()), "λ = {l}: error {err:e} > bound {bound:e}");
    }
}

/// Values only (Kato–Temple stop): λ₀ of the thesis catenoid's full operator from the certified
/// window [−1, −10⁻⁶) (one eigenvalue; the next ones are ≥ −10⁻⁶, see
/// `index_from_one_factorization`) agrees with the dense λ₀ within the reported bound plus the
/// dense solver's rounding (1e-12), the bound is positive and below 1e-9 (tolerance 1e-11 on ν
/// times (λ₀ + 1)² < 1), and it takes fewer solves than the residual stop.
#[test]
fn values_only_lambda0_by_kato_temple() {
    let op = catenoid();
    let dense = op.dense_spectrum().unwrap();
    let pencil = SymmetricPencil::from_triplets(op.dim(), &op.q, &op.s).unwrap();
    let (upper, _) = pencil.count_below(-1e-6).unwrap();
    let strict = eigenpairs_below_count(&pencil, -1.0, upper, &SliceOptions::default()).unwrap();
    let values_only = SliceOptions { values_only: true, ..Default::default() };
    let fast = eigenpairs_below_count(&pencil, -1.0, upper, &values_only).unwrap();
    assert!(fast.certified && fast.pairs.values.len() == 1, "{fast:?}");
    let (l, bound) = (fast.pairs.values[0], fast.error_bounds[0]);
    assert!(bound > 0.0 && bound < 1e-9, "bound {bound:e}");
    assert!((l - dense.values[0]).abs() <= bound + 1e-12, "λ₀ {l} vs dense {}: bound {bound:e}", dense.values[0]);
    assert!(fast.applications < strict.applications, "{} vs {} solves", fast.applications, strict.applications);
}

/// The lower end of a window at an eigenvalue (the dense λ₀, to its rounding) never gives a
/// certified result: the LLᵀ at lo either fails (then the LDLᵀ/LBLᵀ count is uncertain) or
/// succeeds on a numerically singular matrix, and then the count checked from the Krylov solves'
/// probes (‖x‖/‖b‖ ~ 1/rounding) is uncertain: both are the "move lo" error.
#[test]
fn window_starting_at_an_eigenvalue_is_an_error() {
    for (name, pencil, dense) in cases() {
        let lo = dense.values[0];
        if let Ok(w) = lowest_eigenpairs_above(&pencil, lo, 2, &SliceOptions::default()) {
            assert!(!w.certified, "{name} n = {}: window from λ₀ = {lo} certified: {:?}", pencil.dim(), w.lower);
        }
    }
}

/// `split_solves` (block solves as two column halves, the halves on two cores): on the normal
/// operator of a 128 × 66 catenoid (8 320 unknowns, above the halves' 8192-row threshold, so the
/// split really happens) the 8 lowest certified eigenpairs agree with the unsplit run to 1e-10
/// relative (both converge to the Krylov tolerance 1e-11 on ν; the split only changes rounding),
/// the vectors are S-orthonormal to 1e-12, and the split results are bit-identical from a plain
/// thread (halves in parallel) and inside a one-thread rayon pool (halves one after the other).
#[test]
fn split_solves_change_only_rounding() {
    let c = discrete_catenoid(&DiscreteCatenoidParams::symmetric(128, 66, 1.91, 1.0).unwrap()).unwrap();
    let normal = super::assemble_normal_operator(&c, 0.0).unwrap();
    let pencil = SymmetricPencil::from_triplets(normal.dim(), &normal.q, &normal.s).unwrap();
    assert!(pencil.dim() >= 8192);
    let mut split = SliceOptions::default();
    split.krylov.split_solves = true;
    let plain = lowest_eigenpairs_above(&pencil, -1.0, 8, &SliceOptions::default()).unwrap();
    let parallel = lowest_eigenpairs_above(&pencil, -1.0, 8, &split).unwrap();
    let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
    let in_pool = pool.install(|| lowest_eigenpairs_above(&pencil, -1.0, 8, &split).unwrap());
    assert!(plain.certified && parallel.certified);
    assert_eq!(plain.pairs.values.len(), parallel.pairs.values.len());
    for (a, b) in plain.pairs.values.iter().zip(&parallel.pairs.values) {
        assert!((a - b).abs() <= 1e-10 * a.abs().max(1.0), "{a} vs {b}");
    }
    assert!(orthonormality_error(&normal.s, normal.dim(), &parallel.pairs.vectors) <= 1e-12);
    assert_eq!(parallel.pairs.values, in_pool.pairs.values);
    assert_eq!(parallel.pairs.vectors, in_pool.pairs.vectors);
    // The split ran: its rounding differs from the whole-block solves somewhere.
    assert_ne!(plain.pairs.vectors, parallel.pairs.vectors);
}

//! Helpers shared by the operator tests (deterministic random numbers, dense conversion).

use glam::DVec3;

use crate::linalg::Triplet;

/// xorshift64* in [−1, 1]³ — deterministic, no dependency.
pub fn random_vec(seed: &mut u64) -> DVec3 {
    let mut next = || {
        *seed ^= *seed >> 12;
        *seed ^= *seed << 25;
        *seed ^= *seed >> 27;
        let x = seed.wrapping_mul(0x2545_F491_4F6C_DD1D);
        (x >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    DVec3::new(next(), next(), next())
}

/// Row-major dense n × n matrix from triplets (duplicates summed).
pub fn triplets_to_dense(n: usize, t: &[Triplet]) -> Vec<f64> {
    let mut m = vec![0.0; n * n];
    for &(i, j, w) in t {
        m[i * n + j] += w;
    }
    m
}

/// Central difference (f(x + εe) − f(x − εe)) / 2ε of a function of all positions, for the
/// coordinate `c` of vertex `v`; `diff` subtracts two values of f and divides by 2ε.
pub fn central_difference<T>(
    positions: &[DVec3],
    v: usize,
    c: usize,
    eps: f64,
    f: impl Fn(&[DVec3]) -> T,
    diff: impl Fn(T, T, f64) -> T,
) -> T {
    let mut plus = positions.to_vec();
    let mut minus = positions.to_vec();
    plus[v][c] += eps;
    minus[v][c] -= eps;
    diff(f(&plus), f(&minus), 2.0 * eps)
}

/// Central difference of a vertex-vector-valued function (e.g. a gradient).
pub fn central_difference_vectors(
    positions: &[DVec3],
    v: usize,
    c: usize,
    eps: f64,
    f: impl Fn(&[DVec3]) -> Vec<DVec3>,
) -> Vec<DVec3> {
    central_difference(positions, v, c, eps, f, |a, b, h| a.iter().zip(&b).map(|(x, y)| (*x - *y) / h).collect())
}

/// Central difference of a scalar function (e.g. area or volume).
pub fn central_difference_scalar(
    positions: &[DVec3],
    v: usize,
    c: usize,
    eps: f64,
    f: impl Fn(&[DVec3]) -> f64,
) -> f64 {
    central_difference(positions, v, c, eps, f, |a, b, h| (a - b) / h)
}

//! Helpers shared by the operator tests (deterministic random numbers, dense conversion).

use glam::DVec3;

use super::Triplet;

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

//! Matrix-free preconditioned conjugate gradients for the Newton systems of the harmonic-map
//! solver, truncated on negative curvature (Steihaug): H d = −g.

/// Outcome of a truncated CG solve.
pub(crate) struct CgResult {
    /// Approximate solution.
    pub x: Vec<f64>,
    /// Iterations used.
    pub iterations: usize,
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Solves `apply(x) = b` by PCG with diagonal preconditioner `inv_diag`, stopping when
/// ‖r‖ ≤ `rel_tol`·‖b‖ or after `max_iter`. On a direction of non-positive curvature it returns
/// the current iterate (or the preconditioned right-hand side if that happens at once).
pub(crate) fn truncated_pcg(
    apply: &dyn Fn(&[f64], &mut [f64]),
    b: &[f64],
    inv_diag: &[f64],
    rel_tol: f64,
    max_iter: usize,
) -> CgResult {
    let n = b.len();
    let mut x = vec![0.0; n];
    let mut r = b.to_vec();
    let mut z: Vec<f64> = r.iter().zip(inv_diag).map(|(r, d)| r * d).collect();
    let mut p = z.clone();
    let mut rz = dot(&r, &z);
    let b_norm = dot(b, b).sqrt();
    let mut ap = vec![0.0; n];
    for it in 0..max_iter {
        if dot(&r, &r).sqrt() <= rel_tol * b_norm {
            return CgResult { x, iterations: it };
        }
        apply(&p, &mut ap);
        let curvature = dot(&p, &ap);
        if curvature <= 0.0 {
            if it == 0 {
                return CgResult { x: z, iterations: 0 };
            }
            return CgResult { x, iterations: it };
        }
        let alpha = rz / curvature;
        for i in 0..n {
            x[i] += alpha * p[i];
            r[i] -= alpha * ap[i];
        }
        for i in 0..n {
            z[i] = r[i] * inv_diag[i];
        }
        let rz_new = dot(&r, &z);
        let beta = rz_new / rz;
        rz = rz_new;
        for i in 0..n {
            p[i] = z[i] + beta * p[i];
        }
    }
    CgResult { x, iterations: max_iter }
}

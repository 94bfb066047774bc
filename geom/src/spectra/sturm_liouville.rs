//! Regular Sturm–Liouville problems −f'' + q(y) f = λ w(y) f on [a, b], f(a) = f(b) = 0, w > 0,
//! solved two independent ways (for the smooth references of thesis §6.2):
//!
//! 1. Chebyshev collocation: f at the Gauss–Lobatto points y_j = (a+b)/2 + (b−a)/2·cos(jπ/N),
//!    f'' by the squared Chebyshev differentiation matrix, Dirichlet rows removed, and the
//!    eigenvalues of W⁻¹(−D² + Q) on the interior points (spectrally accurate for smooth q, w).
//! 2. Shooting: integrate f'' = (q − λw) f from f(a) = 0, f'(a) = 1 by classical RK4, bracket the
//!    j-th eigenvalue by Sturm's oscillation theorem (f(·; λ) has exactly #{λ_i < λ} zeros in
//!    (a, b)), find the root of λ ↦ f(b; λ) with argmin's Brent solver, and remove the O(h⁴)
//!    integration error by Richardson extrapolation between N and 2N steps.

use argmin::core::{CostFunction, Error as ArgminError, Executor, State};
use argmin::solver::brent::BrentRoot;
use faer::diag::Diag;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::evd::{evd_real, evd_scratch, ComputeEigenvectors};
use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, MatRef, Par};

use crate::error::{GeomError, Result};

/// The problem data: interval, potential q and weight w.
pub struct SturmLiouville<'a> {
    /// Left end a.
    pub a: f64,
    /// Right end b > a.
    pub b: f64,
    /// Potential q(y).
    pub potential: &'a (dyn Fn(f64) -> f64 + Sync),
    /// Weight w(y) > 0.
    pub weight: &'a (dyn Fn(f64) -> f64 + Sync),
}

impl SturmLiouville<'_> {
    fn validate(&self) -> Result<()> {
        if !(self.a.is_finite() && self.b.is_finite() && self.b > self.a) {
            return Err(GeomError::InvalidParameter {
                name: "interval",
                value: format!("[{}, {}]", self.a, self.b),
                reason: "must be finite with a < b".into(),
            });
        }
        Ok(())
    }
}

/// Chebyshev differentiation matrix on the N + 1 points cos(jπ/N) (Trefethen, *Spectral Methods
/// in MATLAB*, ch. 6), with the diagonal from the negative row sums.
fn chebyshev_matrix(n: usize) -> (Vec<f64>, Mat<f64>) {
    let x: Vec<f64> = (0..=n).map(|j| (std::f64::consts::PI * j as f64 / n as f64).cos()).collect();
    let c = |j: usize| if j == 0 || j == n { 2.0 } else { 1.0 } * if j.is_multiple_of(2) { 1.0 } else { -1.0 };
    let mut d = Mat::<f64>::zeros(n + 1, n + 1);
    for i in 0..=n {
        for j in 0..=n {
            if i != j {
                d[(i, j)] = c(i) / c(j) / (x[i] - x[j]);
            }
        }
        let row_sum: f64 = (0..=n).filter(|&j| j != i).map(|j| d[(i, j)]).sum();
        d[(i, i)] = -row_sum;
    }
    (x, d)
}

/// The lowest `count` eigenvalues by Chebyshev collocation with `points` + 1 nodes.
pub fn chebyshev_eigenvalues(problem: &SturmLiouville<'_>, count: usize, points: usize) -> Result<Vec<f64>> {
    problem.validate()?;
    if points < count + 4 {
        return Err(GeomError::InvalidParameter {
            name: "points",
            value: points.to_string(),
            reason: format!("need at least count + 4 = {} collocation points", count + 4),
        });
    }
    let (x, d) = chebyshev_matrix(points);
    // Explicit `Par::Seq` (not faer's global parallelism, which follows the thread pool's size):
    // the eigenvalues must not depend on the thread count.
    let mut d2 = Mat::<f64>::zeros(points + 1, points + 1);
    matmul(d2.as_mut(), Accum::Replace, d.as_ref(), d.as_ref(), 1.0, Par::Seq);
    let half = 0.5 * (problem.b - problem.a);
    let mid = 0.5 * (problem.a + problem.b);
    let m = points - 1;
    let mut a = Mat::<f64>::zeros(m, m);
    for i in 0..m {
        let y = mid + half * x[i + 1];
        let w = (problem.weight)(y);
        for j in 0..m {
            a[(i, j)] = -d2[(i + 1, j + 1)] / (half * half) / w;
        }
        a[(i, i)] += (problem.potential)(y) / w;
    }
    let (re, im) = real_eigenvalues(a.as_ref())?;
    let mut real: Vec<f64> =
        re.iter().zip(&im).filter(|&(r, i)| i.abs() <= 1e-8 * (1.0 + r.abs())).map(|(&r, _)| r).collect();
    real.sort_by(f64::total_cmp);
    if real.len() < count {
        return Err(GeomError::NotConverged {
            method: "Chebyshev collocation",
            detail: format!("only {} real eigenvalues, {count} requested", real.len()),
        });
    }
    real.truncate(count);
    Ok(real)
}

/// The eigenvalues (real parts, imaginary parts) of a real square matrix, one thread.
fn real_eigenvalues(a: MatRef<'_, f64>) -> Result<(Vec<f64>, Vec<f64>)> {
    let n = a.nrows();
    let (mut re, mut im) = (Diag::<f64>::zeros(n), Diag::<f64>::zeros(n));
    let no = ComputeEigenvectors::No;
    let mut buf = MemBuffer::new(evd_scratch::<f64>(n, no, no, Par::Seq, Default::default()));
    evd_real(a, re.as_mut(), im.as_mut(), None, None, Par::Seq, MemStack::new(&mut buf), Default::default())
        .map_err(|e| GeomError::LinearAlgebra(format!("collocation eigenvalues: {e:?}")))?;
    Ok(((0..n).map(|i| re[i]).collect(), (0..n).map(|i| im[i]).collect()))
}

/// RK4 solution of f'' = (q − λw) f, f(a) = 0, f'(a) = 1, with `steps` steps: f(b) and the
/// number of sign changes of f in (a, b] (so sign f(b) = (−1)^count).
fn shoot(problem: &SturmLiouville<'_>, lambda: f64, steps: usize) -> (f64, usize) {
    let h = (problem.b - problem.a) / steps as f64;
    let rhs = |y: f64, f: f64| ((problem.potential)(y) - lambda * (problem.weight)(y)) * f;
    let (mut f, mut g) = (0.0f64, 1.0f64);
    let mut zeros = 0;
    for s in 0..steps {
        let y = problem.a + s as f64 * h;
        let (k1f, k1g) = (g, rhs(y, f));
        let (k2f, k2g) = (g + 0.5 * h * k1g, rhs(y + 0.5 * h, f + 0.5 * h * k1f));
        let (k3f, k3g) = (g + 0.5 * h * k2g, rhs(y + 0.5 * h, f + 0.5 * h * k2f));
        let (k4f, k4g) = (g + h * k3g, rhs(y + h, f + h * k3f));
        let f_new = f + h / 6.0 * (k1f + 2.0 * k2f + 2.0 * k3f + k4f);
        g += h / 6.0 * (k1g + 2.0 * k2g + 2.0 * k3g + k4g);
        if s > 0 && f_new.signum() != f.signum() {
            zeros += 1;
        }
        f = f_new;
    }
    (f, zeros)
}

struct Endpoint<'p, 'a> {
    problem: &'p SturmLiouville<'a>,
    steps: usize,
}

impl CostFunction for Endpoint<'_, '_> {
    type Param = f64;
    type Output = f64;
    fn cost(&self, lambda: &f64) -> std::result::Result<f64, ArgminError> {
        Ok(shoot(self.problem, *lambda, self.steps).0)
    }
}

/// The j-th eigenvalue (0-based) for a fixed step count: oscillation-count bracketing, then Brent.
fn shooting_eigenvalue(problem: &SturmLiouville<'_>, j: usize, steps: usize, guess: (f64, f64)) -> Result<f64> {
    let eval = |l: f64| shoot(problem, l, steps);
    let (mut lo, mut hi) = guess;
    let (mut flo, mut clo) = eval(lo);
    let (mut fhi, mut chi) = eval(hi);
    let mut guard = 0;
    while clo > j {
        lo = lo - 2.0 * (hi - lo).abs() - 1.0;
        (flo, clo) = eval(lo);
        guard += 1;
        if guard > 100 {
            return Err(GeomError::NotConverged { method: "shooting", detail: format!("no lower bracket for λ_{j}") });
        }
    }
    while chi <= j {
        hi = hi + 2.0 * (hi - lo).abs() + 1.0;
        (fhi, chi) = eval(hi);
        guard += 1;
        if guard > 200 {
            return Err(GeomError::NotConverged { method: "shooting", detail: format!("no upper bracket for λ_{j}") });
        }
    }
    // Bisect on the zero count until [lo, hi] holds exactly the j-th eigenvalue: count(lo) = j,
    // count(hi) = j + 1 and f(b; ·) changes sign once.
    for _ in 0..200 {
        if clo == j && chi == j + 1 && flo * fhi < 0.0 {
            break;
        }
        let mid = 0.5 * (lo + hi);
        let (fm, cm) = eval(mid);
        if cm <= j {
            (lo, flo, clo) = (mid, fm, cm);
        } else {
            (hi, fhi, chi) = (mid, fm, cm);
        }
    }
    let tol = 1e-15 * (1.0 + lo.abs().max(hi.abs()));
    let result = Executor::new(Endpoint { problem, steps }, BrentRoot::new(lo, hi, tol))
        .configure(|s| s.max_iters(200))
        .run()
        .map_err(|e| GeomError::NotConverged { method: "shooting (Brent)", detail: e.to_string() })?;
    result
        .state()
        .get_best_param()
        .copied()
        .ok_or_else(|| GeomError::NotConverged { method: "shooting (Brent)", detail: "no root".into() })
}

/// The lowest `count` eigenvalues by shooting with `steps` and 2·`steps` RK4 steps and Richardson
/// extrapolation (16 λ_{2N} − λ_N)/15.
pub fn shooting_eigenvalues(problem: &SturmLiouville<'_>, count: usize, steps: usize) -> Result<Vec<f64>> {
    problem.validate()?;
    let mut values: Vec<f64> = Vec::with_capacity(count);
    for j in 0..count {
        // Start the bracket search above the previous eigenvalue (the spectrum is increasing).
        let guess = match values.last() {
            Some(&prev) => (prev, prev + 1.0 + prev.abs()),
            None => (-1.0, 1.0),
        };
        let coarse = shooting_eigenvalue(problem, j, steps, guess)?;
        let fine = shooting_eigenvalue(
            problem,
            j,
            2 * steps,
            (coarse - 1e-3 * (1.0 + coarse.abs()), coarse + 1e-3 * (1.0 + coarse.abs())),
        )?;
        values.push((16.0 * fine - coarse) / 15.0);
    }
    Ok(values)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The collocation eigenvalues are bit-identical on one thread and on two (faer's global
    /// parallelism, which follows the pool size, changed the last digits of the catenoid's λ₀ at
    /// height 2.5 before: −0.5632197290347636 vs −0.5632197290349695).
    #[test]
    fn collocation_does_not_depend_on_the_thread_count() {
        let on = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("pool");
            let modes = pool.install(|| crate::spectra::catenoid_eigenvalues(-2.5, 2.5, 6, 5).expect("modes"));
            modes.iter().map(|m| m.lambda.to_bits()).collect::<Vec<u64>>()
        };
        assert_eq!(on(1), on(2));
    }

    /// −f'' = λ f on [0, π]: λ_j = (j+1)² exactly; both methods to 1e-10.
    #[test]
    fn both_methods_reproduce_the_sine_spectrum() {
        let zero = |_: f64| 0.0;
        let one = |_: f64| 1.0;
        let p = SturmLiouville { a: 0.0, b: std::f64::consts::PI, potential: &zero, weight: &one };
        let cheb = chebyshev_eigenvalues(&p, 6, 48).unwrap();
        let shot = shooting_eigenvalues(&p, 6, 2000).unwrap();
        for j in 0..6 {
            let exact = ((j + 1) * (j + 1)) as f64;
            assert!((cheb[j] - exact).abs() < 1e-10 * exact, "cheb {j}: {}", cheb[j]);
            assert!((shot[j] - exact).abs() < 1e-10 * exact, "shoot {j}: {}", shot[j]);
        }
    }
}

//! Benchmark of the Jacobi spectra (issue 3): a discrete catenoid (Thm 107) with ≥ 10⁵ interior
//! vertices — assembly, factorization of Q − σS and the 20 eigenpairs nearest σ, for the full
//! 3n × 3n operator and the normal-only n × n one — and the dense path on a 3000 × 3000 problem.
//! Baseline in the same run: scipy's `eigsh(Q, 20, M=S, sigma=σ)` on the same matrices (exported as
//! MatrixMarket to target/bench-jacobi/), if `python3` with scipy is available (set PYTHON to pick an
//! interpreter). Peak memory is the process high-water mark (VmHWM) after each stage.
//!
//! `cargo bench -p geom --bench jacobi` (BENCH_MERIDIANS / BENCH_RINGS override the mesh).
//!
//! Measured 2026-12-13 on the shared 2-core box (load ≈ 4, so absolute times are pessimistic):
//! 448 × 226 catenoid, 100 352 interior vertices — assembly 0.8 s; normal-only (n = 100 352):
//! Cholesky 0.4 s, 20 eigenpairs 11.8 s vs scipy eigsh 19.4 s (ratio 1.65); full (301 056
//! unknowns): Cholesky of Q + S 4.5 s, peak 2.4 GB. Full-operator eigenpairs at 112 × 60 (19 488
//! unknowns, tangential cluster): 116 s vs scipy 641 s (ratio 5.5). Dense 3000 × 3000: 26.5 s.

use std::process::Command;
use std::time::Instant;

use geom::linalg::Triplet;
use geom::linalg::{shift_invert_eigen, LanczosOptions, ShiftedFactor, SparseMatrix};
use geom::spectra::{JacobiOperator, NormalJacobiOperator};
use geom::surfaces::{discrete_catenoid, DiscreteCatenoidParams};

fn peak_memory_mb() -> f64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    status
        .lines()
        .find(|l| l.starts_with("VmHWM:"))
        .and_then(|l| l.split_whitespace().nth(1))
        .and_then(|kb| kb.parse::<f64>().ok())
        .map(|kb| kb / 1024.0)
        .unwrap_or(f64::NAN)
}

fn env_usize(name: &str, default: usize) -> usize {
    std::env::var(name).ok().and_then(|v| v.parse().ok()).unwrap_or(default)
}

/// Factor + 20 eigenpairs; prints the stage times and returns (total seconds, eigenvalues).
fn sparse_stage(label: &str, q: &[Triplet], s: &[Triplet], n: usize, sigma: f64, k: usize) -> (f64, Vec<f64>) {
    let t = Instant::now();
    let shifted: Vec<Triplet> = q.iter().copied().chain(s.iter().map(|&(i, j, v)| (i, j, -sigma * v))).collect();
    let a = SparseMatrix::from_triplets(n, &shifted).expect("matrix");
    let build = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let lu = ShiftedFactor::factor(&a).expect("factor");
    let how = lu.kind();
    let factor = t.elapsed().as_secs_f64();
    drop(lu);
    let t = Instant::now();
    let pairs = shift_invert_eigen(q, s, n, sigma, k, &LanczosOptions::default()).expect("eigenpairs");
    let total = t.elapsed().as_secs_f64();
    println!(
        "{label}: n = {n}, nnz(Q − σS) = {}, build {build:.2} s, {how} factor {factor:.2} s, {k} eigenpairs (incl. its own \
         factorization) {total:.2} s, peak {:.0} MB",
        a.nnz(),
        peak_memory_mb()
    );
    println!("{label}: λ = {:?}", &pairs.values[..pairs.values.len().min(8)]);
    (total, pairs.values)
}

fn scipy_baseline(label: &str, q: &[Triplet], s: &[Triplet], n: usize, sigma: f64, k: usize, ours: f64) {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/bench-jacobi");
    std::fs::create_dir_all(&dir).expect("bench dir");
    let qp = dir.join(format!("{label}_Q.mtx"));
    let sp = dir.join(format!("{label}_S.mtx"));
    std::fs::write(&qp, SparseMatrix::from_triplets(n, q).expect("Q").to_matrix_market()).expect("write Q");
    std::fs::write(&sp, SparseMatrix::from_triplets(n, s).expect("S").to_matrix_market()).expect("write S");
    let python = std::env::var("PYTHON").unwrap_or_else(|_| "python3".into());
    let script = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../bench/scipy_eigsh.py");
    let out = Command::new(&python).arg(&script).arg(&qp).arg(&sp).arg(sigma.to_string()).arg(k.to_string()).output();
    match out {
        Ok(o) if o.status.success() => {
            let text = String::from_utf8_lossy(&o.stdout);
            let secs = text
                .split_whitespace()
                .find_map(|w| w.strip_prefix("seconds="))
                .and_then(|v| v.parse::<f64>().ok())
                .unwrap_or(f64::NAN);
            println!("{label}: scipy eigsh {secs:.2} s → ratio scipy/ours = {:.2}", secs / ours);
        }
        Ok(o) => println!(
            "{label}: scipy baseline unavailable ({})",
            String::from_utf8_lossy(&o.stderr).lines().last().unwrap_or("")
        ),
        Err(e) => println!("{label}: scipy baseline unavailable ({python}: {e})"),
    }
}

fn main() {
    let k = 20;
    let sigma = -1.0;
    // 448 meridians × 226 rings: 448 × 224 = 100 352 interior vertices, 301 056 unknowns.
    let meridians = env_usize("BENCH_MERIDIANS", 448);
    let rings = env_usize("BENCH_RINGS", 226);
    let surface = discrete_catenoid(&DiscreteCatenoidParams::symmetric(meridians, rings, 1.91, 1.0).expect("params"))
        .expect("catenoid");

    let t = Instant::now();
    let full = JacobiOperator::new(&surface, 0.0).expect("assembly");
    println!(
        "assembly (Q^a + S, {} interior vertices, {} unknowns): {:.2} s, peak {:.0} MB",
        full.interior.len(),
        full.dim(),
        t.elapsed().as_secs_f64(),
        peak_memory_mb()
    );
    let t = Instant::now();
    let normal = NormalJacobiOperator::from_full(&full);
    println!("normal-only projection: {:.2} s", t.elapsed().as_secs_f64());

    let (normal_secs, _) = sparse_stage("normal", &normal.q, &normal.s, normal.dim(), sigma, k);
    scipy_baseline("normal", &normal.q, &normal.s, normal.dim(), sigma, k, normal_secs);
    if std::env::var("BENCH_FULL_EIGEN").is_ok() {
        let (full_secs, _) = sparse_stage("full", &full.q, &full.s, full.dim(), sigma, k);
        scipy_baseline("full", &full.q, &full.s, full.dim(), sigma, k, full_secs);
    } else {
        // The 20 eigenpairs nearest σ = −1 of the full operator are λ₀ and 19 members of the
        // tangential cluster near 0 (spacing ~1e-5 at this size): slow for any Krylov method. Measured at
        // 112 × 60 (19 488 unknowns): ours 116 s, scipy eigsh 641 s. Set BENCH_FULL_EIGEN=1 to run it here.
        let t = Instant::now();
        let shifted: Vec<Triplet> =
            full.q.iter().copied().chain(full.s.iter().map(|&(i, j, v)| (i, j, -sigma * v))).collect();
        let a = SparseMatrix::from_triplets(full.dim(), &shifted).expect("matrix");
        drop(shifted);
        let build = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let f = ShiftedFactor::factor(&a).expect("factor");
        println!(
            "full: n = {}, nnz(Q − σS) = {}, build {build:.2} s, {} factor {:.2} s, peak {:.0} MB (eigenpairs: BENCH_FULL_EIGEN=1)",
            full.dim(),
            a.nnz(),
            f.kind(),
            t.elapsed().as_secs_f64(),
            peak_memory_mb()
        );
    }
    drop(full);

    // Dense path: 40 meridians × 27 rings = 1000 interior vertices, 3000 × 3000.
    let small =
        discrete_catenoid(&DiscreteCatenoidParams::symmetric(40, 27, 1.91, 1.0).expect("params")).expect("mesh");
    let op = JacobiOperator::new(&small, 0.0).expect("assembly");
    let t = Instant::now();
    let dense = op.dense_spectrum().expect("dense");
    let dense_secs = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let sparse = op.spectrum_near(sigma, k, &LanczosOptions::default()).expect("sparse");
    let sparse_secs = t.elapsed().as_secs_f64();
    let max_diff = sparse
        .values
        .iter()
        .map(|v| dense.values.iter().map(|d| (d - v).abs()).fold(f64::INFINITY, f64::min))
        .fold(0.0, f64::max);
    println!(
        "dense {}×{}: all eigenpairs {dense_secs:.2} s; sparse 20 nearest σ {sparse_secs:.3} s (ratio dense/sparse {:.1}); \
         max |λ_sparse − λ_dense| = {max_diff:.1e}; peak {:.0} MB",
        op.dim(),
        op.dim(),
        dense_secs / sparse_secs,
        peak_memory_mb()
    );
}

//! Benchmark of the Jacobi spectra on a discrete catenoid (Thm 107) with ≥ 10⁵
//! interior vertices, every ratio measured in the same run on the same matrices:
//!
//! 1. full operator (3n unknowns): λ₀ + certified index (the index from one LBLᵀ of Q + εS, then the
//!    window [−1, −ε) with that count reused: one LLᵀ at −1 (SPD there) and block Krylov–Schur) vs one sparse Cholesky of Q + S, and vs scipy `eigsh(k=1, sigma=-1)`
//!    (SuperLU with COLAMD) on the exported matrices;
//! 2. normal-only (n unknowns): the 20 lowest eigenpairs (certified) vs one Cholesky + 40 solves,
//!    and vs scipy `eigsh(k=20, sigma=-1)`;
//! 3. full operator: λ₀ (with its normal fraction) and certified counts #{λ < σ} at σ = 0.5 … 3.5,
//!    which show that no isolated group of normal modes lies above a tangential cluster (README);
//! 4. peak memory: every stage runs in its own process (this binary re-executed with
//!    BENCH_STAGE=…), so each VmHWM is that stage's alone (assembly included);
//! 5. dense 3000 × 3000 generalized problem vs LAPACK (`scipy.linalg.eigh(Q, S)`, dsygvd via numpy's
//!    LAPACK) on the same matrices, back to back in BENCH_ROUNDS rounds, each stage beside its LAPACK
//!    counterpart (`BENCH_ONLY=dense` runs this stage alone).
//!
//! The Cholesky baselines are timed in both faer configurations, `Par::Seq` and `Par::rayon(2)`, and
//! the faster of each piece counts (ours runs its block passes on two cores).
//!
//! `cargo bench -p geom --bench jacobi` (BENCH_MERIDIANS / BENCH_RINGS override the mesh, BENCH_ROUNDS
//! (default 3) the interleaved repetitions of stages 1 and 2, reported as medians; PYTHON
//! picks the interpreter with numpy/scipy; the scipy columns are skipped with a message without it).

use std::process::Command;
use std::time::Instant;

use geom::linalg::Triplet;
use geom::linalg::{
    dense_from_triplets, eigenpairs_below_count, generalized_eigen_dense_stages, lowest_eigenpairs_above,
    lowest_eigenpairs_uncertified, SliceOptions, SparseMatrix, SymmetricPencil,
};
use geom::spectra::{assemble_normal_operator, JacobiOperator, JacobiPencil, OperatorChoice};
use geom::surfaces::{discrete_catenoid, DiscreteCatenoidParams};
use geom::Surface;

/// ε of the index #{λ < −ε}: far below the tangential cluster's width, far above rounding.
const INDEX_EPSILON: f64 = 1e-3;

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

/// CPU seconds of this process so far, all its threads (/proc/self/task/*/schedstat; the block
/// solver runs two halves of its passes on two threads), steadier than wall time on a loaded
/// machine.
fn cpu_seconds() -> f64 {
    let Ok(tasks) = std::fs::read_dir("/proc/self/task") else { return f64::NAN };
    tasks
        .filter_map(|t| std::fs::read_to_string(t.ok()?.path().join("schedstat")).ok())
        .filter_map(|s| s.split_whitespace().next().and_then(|ns| ns.parse::<f64>().ok()))
        .sum::<f64>()
        * 1e-9
}

fn env_usize(name: &str, default: usize) -> usize {
    std::env::var(name).ok().and_then(|v| v.parse().ok()).unwrap_or(default)
}

fn out_dir() -> std::path::PathBuf {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/bench-jacobi");
    std::fs::create_dir_all(&dir).expect("bench dir");
    dir
}

/// The dense stage's mesh: the 40 × 27 catenoid, 3000 unknowns in the full operator.
fn dense_case() -> Surface {
    catenoid(40, 27)
}

/// Writes the dense stage's pencil for the LAPACK peer.
fn export_dense() {
    let small = JacobiOperator::new(&dense_case(), 0.0).expect("dense case");
    write_mtx("dense_Q.mtx", small.dim(), &small.q);
    write_mtx("dense_S.mtx", small.dim(), &small.s);
}

fn catenoid(meridians: usize, rings: usize) -> Surface {
    discrete_catenoid(&DiscreteCatenoidParams::symmetric(meridians, rings, 1.91, 1.0).expect("params")).expect("mesh")
}

fn big() -> Surface {
    // 448 meridians × 226 rings: 448 × 224 = 100 352 interior vertices, 301 056 unknowns.
    catenoid(env_usize("BENCH_MERIDIANS", 448), env_usize("BENCH_RINGS", 226))
}

/// One result line for the parent: `RESULT key=value …`.
fn emit(stage: &str, fields: &[(&str, String)]) {
    let mut line = format!("RESULT stage={stage}");
    for (k, v) in fields {
        line.push_str(&format!(" {k}={v}"));
    }
    line.push_str(&format!(" peak_mb={:.0}", peak_memory_mb()));
    println!("{line}");
}

fn shifted(q: &[Triplet], s: &[Triplet], sigma: f64) -> Vec<Triplet> {
    q.iter().copied().chain(s.iter().map(|&(i, j, v)| (i, j, -sigma * v))).collect()
}

/// Wall and CPU seconds of one piece of work.
fn timed<T>(work: impl FnOnce() -> T) -> (T, f64, f64) {
    let (cpu0, t) = (cpu_seconds(), Instant::now());
    let out = work();
    (out, t.elapsed().as_secs_f64(), cpu_seconds() - cpu0)
}

/// The baseline "one Cholesky of Q + S (+ `solves` single solves)" in faer's best configuration:
/// the CSC matrix and its symbolic analysis (AMD) once, then the numeric factorization and the
/// solves both with `Par::Seq` and with `Par::rayon(2)`, each timed, and the faster of each
/// counted (ours runs its block passes on two cores, so the peer gets both too).
struct Baseline {
    /// Wall seconds: assembly + symbolic + the faster numeric + the faster solves.
    seconds: f64,
    /// CPU seconds of the same pieces.
    cpu: f64,
    factor_nnz: usize,
    /// (numeric, solves) wall seconds, sequential and on two threads.
    sequential: (f64, f64),
    parallel: (f64, f64),
}

/// (wall, CPU) seconds of the numeric factorization and of the solves in one configuration.
struct Timings {
    numeric: (f64, f64),
    solves: (f64, f64),
}

fn cholesky_seconds(q: &[Triplet], s: &[Triplet], n: usize, solves: usize) -> Baseline {
    use faer::dyn_stack::{MemBuffer, MemStack};
    use faer::sparse::linalg::cholesky::{factorize_symbolic_cholesky, LltRef};
    use faer::{Conj, MatMut, Par, Side};
    let ((a, symbolic), t_setup, cpu_setup) = timed(|| {
        let a = SparseMatrix::from_triplets(n, &shifted(q, s, -1.0)).expect("matrix");
        let symbolic =
            factorize_symbolic_cholesky(a.faer().symbolic(), Side::Lower, Default::default(), Default::default())
                .expect("symbolic");
        (a, symbolic)
    });
    let mut runs = Vec::new();
    for par in [Par::Seq, Par::rayon(2)] {
        let (values, t_num, cpu_num) = timed(|| {
            let mut values = vec![0.0; symbolic.len_val()];
            let mut buf = MemBuffer::new(symbolic.factorize_numeric_llt_scratch::<f64>(par, Default::default()));
            let stack = MemStack::new(&mut buf);
            symbolic
                .factorize_numeric_llt(
                    &mut values,
                    a.faer().as_ref(),
                    Side::Lower,
                    Default::default(),
                    par,
                    stack,
                    Default::default(),
                )
                .expect("SPD");
            values
        });
        let llt = LltRef::new(&symbolic, &values);
        let mut b = vec![1.0; n];
        let ((), t_solve, cpu_solve) = timed(|| {
            let mut buf = MemBuffer::new(symbolic.solve_in_place_scratch::<f64>(1, par));
            for _ in 0..solves {
                let rhs = MatMut::from_column_major_slice_mut(&mut b, n, 1);
                llt.solve_in_place_with_conj(Conj::No, rhs, par, MemStack::new(&mut buf));
            }
        });
        runs.push(Timings { numeric: (t_num, cpu_num), solves: (t_solve, cpu_solve) });
    }
    let faster = |a: (f64, f64), b: (f64, f64)| if a.0 <= b.0 { a } else { b };
    let numeric = faster(runs[0].numeric, runs[1].numeric);
    let solve = faster(runs[0].solves, runs[1].solves);
    Baseline {
        seconds: t_setup + numeric.0 + solve.0,
        cpu: cpu_setup + numeric.1 + solve.1,
        factor_nnz: symbolic.len_val(),
        sequential: (runs[0].numeric.0, runs[0].solves.0),
        parallel: (runs[1].numeric.0, runs[1].solves.0),
    }
}

/// The baseline's fields for [`emit`].
fn baseline_fields(b: &Baseline) -> Vec<(&'static str, String)> {
    vec![
        ("seconds", format!("{:.3}", b.seconds)),
        ("cpu", format!("{:.3}", b.cpu)),
        ("factor_nnz", b.factor_nnz.to_string()),
        ("seq_numeric_solves", format!("{:.3}/{:.3}", b.sequential.0, b.sequential.1)),
        ("par2_numeric_solves", format!("{:.3}/{:.3}", b.parallel.0, b.parallel.1)),
    ]
}

fn write_mtx(name: &str, n: usize, t: &[Triplet]) -> std::path::PathBuf {
    let path = out_dir().join(name);
    std::fs::write(&path, SparseMatrix::from_triplets(n, t).expect("matrix").to_matrix_market()).expect("write");
    path
}

/// The mesh as a Surface Evolver datafile (soapfilm model, area energy): vertices, edges and faces
/// as oriented edge loops, the boundary vertices and edges `fixed`, so that Evolver's Hessian acts on
/// the same 3n interior unknowns as the full operator.
fn write_evolver(name: &str, surface: &Surface) -> std::path::PathBuf {
    use std::fmt::Write as _;
    let mesh = &surface.mesh;
    let mut text = String::from("// discrete catenoid (Thm 107), boundary fixed\n\nvertices\n");
    for (v, p) in surface.positions.iter().enumerate() {
        let fixed = if mesh.is_boundary_vertex(v) { " fixed" } else { "" };
        let _ = writeln!(text, "{} {:.17e} {:.17e} {:.17e}{fixed}", v + 1, p.x, p.y, p.z);
    }
    let mut edges = std::collections::HashMap::new();
    let mut edge_lines = String::from("\nedges\n");
    let mut face_lines = String::from("\nfaces\n");
    for (f, corners) in mesh.faces().iter().enumerate() {
        let _ = write!(face_lines, "{}", f + 1);
        for k in 0..3 {
            let (a, b) = (corners[k], corners[(k + 1) % 3]);
            let next = edges.len() + 1;
            let id = *edges.entry((a.min(b), a.max(b))).or_insert_with(|| {
                let fixed = if mesh.is_boundary_vertex(a) && mesh.is_boundary_vertex(b) { " fixed" } else { "" };
                let _ = writeln!(edge_lines, "{next} {} {}{fixed}", a.min(b) + 1, a.max(b) + 1);
                next
            });
            let sign = if a < b { "" } else { "-" };
            let _ = write!(face_lines, " {sign}{id}");
        }
        face_lines.push('\n');
    }
    text.push_str(&edge_lines);
    text.push_str(&face_lines);
    let path = out_dir().join(name);
    std::fs::write(&path, text).expect("write");
    path
}

fn run_stage(stage: &str) {
    // A stage runs alone on the machine, so its block solves may use the idle second core
    // (`split_solves`; the runner keeps it off, its sweep points fill the cores).
    let mut options = SliceOptions::default();
    options.krylov.split_solves = true;
    match stage {
        "export" => {
            let surface = big();
            let full = JacobiOperator::new(&surface, 0.0).expect("full");
            write_mtx("full_Q.mtx", full.dim(), &full.q);
            write_mtx("full_S.mtx", full.dim(), &full.s);
            let normal = assemble_normal_operator(&surface, 0.0).expect("normal");
            write_mtx("normal_Q.mtx", normal.dim(), &normal.q);
            write_mtx("normal_S.mtx", normal.dim(), &normal.s);
            export_dense();
            write_evolver("big.fe", &surface);
            write_evolver("medium.fe", &catenoid(112, 81));
            emit(stage, &[("interior", full.interior.len().to_string()), ("full_dim", full.dim().to_string())]);
        }
        "full-cholesky" => {
            let full = JacobiOperator::new(&big(), 0.0).expect("full");
            let base = cholesky_seconds(&full.q, &full.s, full.dim(), 0);
            emit(stage, &baseline_fields(&base));
        }
        "full-l0-index" => {
            let full = JacobiOperator::new(&big(), 0.0).expect("full");
            let t = Instant::now();
            let cpu0 = cpu_seconds();
            let pencil = SymmetricPencil::from_triplets(full.dim(), &full.q, &full.s).expect("pencil");
            drop(full);
            let t_index = Instant::now();
            let (upper, factor) = pencil.count_below(-INDEX_EPSILON).expect("index");
            drop(factor);
            let index_secs = t_index.elapsed().as_secs_f64();
            // λ₀'s value is wanted (as from eigsh(return_eigenvectors=False)): Kato–Temple stop.
            let values_only = SliceOptions { values_only: true, ..options };
            let w = eigenpairs_below_count(&pencil, -1.0, upper, &values_only).expect("λ₀");
            let secs = t.elapsed().as_secs_f64();
            emit(
                stage,
                &[
                    ("seconds", format!("{secs:.3}")),
                    ("cpu", format!("{:.3}", cpu_seconds() - cpu0)),
                    ("lambda0", format!("{:.10}", w.pairs.values.first().copied().unwrap_or(f64::NAN))),
                    ("index_seconds", format!("{index_secs:.3}")),
                    ("index", w.upper.below.to_string()),
                    ("certified", w.certified.to_string()),
                    ("factor_nnz", pencil.factor_nnz().to_string()),
                    ("solves", w.applications.to_string()),
                    ("bound", format!("{:.1e}", w.error_bounds.first().copied().unwrap_or(f64::NAN))),
                    ("lower_gap_eta", format!("{:.3e}/{:.3e}", w.lower.gap, w.lower.backward_error)),
                ],
            );
        }
        "profile-full" | "profile-normal" => {
            let surface = big();
            let (n, q, s) = if stage == "profile-full" {
                let f = JacobiOperator::new(&surface, 0.0).expect("full");
                (f.dim(), f.q, f.s)
            } else {
                let f = assemble_normal_operator(&surface, 0.0).expect("normal");
                (f.dim(), f.q, f.s)
            };
            // Wall seconds / CPU seconds since the previous lap (CPU time is steadier under load).
            let cpu_mark = std::cell::Cell::new(cpu_seconds());
            let lap = |t: &mut Instant| {
                let e = t.elapsed().as_secs_f64();
                *t = Instant::now();
                let c = cpu_seconds();
                let dc = c - cpu_mark.replace(c);
                format!("{e:.3}/{dc:.3}")
            };
            let mut t = Instant::now();
            let pencil = SymmetricPencil::from_triplets(n, &q, &s).expect("pencil");
            let mut f = vec![("pencil", lap(&mut t))];
            let lblt = pencil.factor_at(-INDEX_EPSILON).expect("lblt");
            f.push(("lblt", lap(&mut t)));
            let c = lblt.checked_count().expect("count");
            f.push(("lblt_check", lap(&mut t)));
            f.push(("lblt_gap_eta", format!("{:.3e}/{:.3e}", c.gap, c.backward_error)));
            let old = lblt.checked_count_with(1, 8).expect("count");
            f.push(("lblt_check_1x8", lap(&mut t)));
            f.push(("lblt_1x8_gap_eta", format!("{:.3e}/{:.3e}", old.gap, old.backward_error)));
            let mut b = vec![1.0; n];
            lblt.solve_in_place(&mut b);
            f.push(("lblt_solve", lap(&mut t)));
            drop(lblt);
            if let Some(ldlt) = pencil.factor_ldlt_at(-INDEX_EPSILON).expect("ldlt") {
                f.push(("ldlt", lap(&mut t)));
                let cd = ldlt.checked_count().expect("count");
                f.push(("ldlt_check", lap(&mut t)));
                f.push((
                    "ldlt_count_gap_eta",
                    format!("{}:{}:{:.3e}/{:.3e}", cd.below, cd.certified, cd.gap, cd.backward_error),
                ));
            } else {
                f.push(("ldlt", "zero-pivot".to_string()));
            }
            let llt = pencil.factor_spd_at(-1.0).expect("llt").expect("spd");
            f.push(("llt", lap(&mut t)));
            let cl = llt.checked_count().expect("count");
            f.push(("llt_check", lap(&mut t)));
            f.push(("llt_gap_eta", format!("{:.3e}/{:.3e}", cl.gap, cl.backward_error)));
            let old = llt.checked_count_with(1, 8).expect("count");
            f.push(("llt_check_1x8", lap(&mut t)));
            f.push(("llt_1x8_gap_eta", format!("{:.3e}/{:.3e}", old.gap, old.backward_error)));
            llt.solve_in_place(&mut b);
            f.push(("llt_solve", lap(&mut t)));
            for (name, cols) in [("llt_solve2", 2), ("llt_solve4", 4), ("llt_solve8", 8)] {
                let mut bk = vec![1.0; cols * n];
                let _ = lap(&mut t);
                llt.solve_in_place(&mut bk);
                f.push((name, lap(&mut t)));
            }
            let mut y = vec![0.0; n];
            pencil.s_mul(&b, &mut y);
            f.push(("s_mul", lap(&mut t)));
            drop(llt);
            let cpu0 = cpu_seconds();
            let mut options = options;
            options.krylov.block = env_usize("BENCH_BLOCK", options.krylov.block);
            options.krylov.max_dim = env_usize("BENCH_MAXDIM", options.krylov.max_dim);
            let r = if stage == "profile-full" {
                options.values_only = std::env::var("BENCH_VALUES_ONLY").is_ok_and(|v| v == "1");
                eigenpairs_below_count(&pencil, -1.0, c, &options).expect("λ₀")
            } else {
                lowest_eigenpairs_above(&pencil, -1.0, 20, &options).expect("pairs")
            };
            f.push(("eigenpairs", lap(&mut t)));
            f.push(("eigenpairs_cpu", format!("{:.3}", cpu_seconds() - cpu0)));
            f.push(("applications", r.applications.to_string()));
            f.push(("lambda0", format!("{:.10}", r.pairs.values[0])));
            let cpu0 = cpu_seconds();
            let k = if stage == "profile-full" { 1 } else { 20 };
            options.krylov.block = env_usize("BENCH_UBLOCK", options.krylov.block);
            let u = lowest_eigenpairs_uncertified(&pencil, -1.0, k, &options).expect("uncertified");
            f.push(("uncertified", lap(&mut t)));
            f.push(("uncertified_cpu", format!("{:.3}", cpu_seconds() - cpu0)));
            f.push(("uncertified_applications", u.applications.to_string()));
            f.push(("uncertified_last", format!("{:.10}", u.pairs.values[u.pairs.values.len() - 1])));
            f.push(("index", c.below.to_string()));
            f.push(("factor_nnz", pencil.factor_nnz().to_string()));
            emit(stage, &f.iter().map(|(k, v)| (*k, v.clone())).collect::<Vec<_>>());
        }
        "normal-cholesky40" => {
            let normal = assemble_normal_operator(&big(), 0.0).expect("normal");
            let base = cholesky_seconds(&normal.q, &normal.s, normal.dim(), 40);
            emit(stage, &baseline_fields(&base));
        }
        "normal-20" | "normal-20-uncertified" => {
            let normal = assemble_normal_operator(&big(), 0.0).expect("normal");
            let t = Instant::now();
            let cpu0 = cpu_seconds();
            let pencil = SymmetricPencil::from_triplets(normal.dim(), &normal.q, &normal.s).expect("pencil");
            drop(normal);
            let (pairs, certified, solves) = if stage == "normal-20" {
                let r = lowest_eigenpairs_above(&pencil, -1.0, 20, &options).expect("20 lowest");
                (r.pairs, r.certified, r.applications)
            } else {
                let r = lowest_eigenpairs_uncertified(&pencil, -1.0, 20, &options).expect("20 lowest");
                (r.pairs, false, r.applications)
            };
            let secs = t.elapsed().as_secs_f64();
            let v = &pairs.values;
            emit(
                stage,
                &[
                    ("seconds", format!("{secs:.3}")),
                    ("cpu", format!("{:.3}", cpu_seconds() - cpu0)),
                    ("count", v.len().to_string()),
                    ("certified", certified.to_string()),
                    ("solves", solves.to_string()),
                    ("lambda0", format!("{:.10}", v[0])),
                    ("lambda19", format!("{:.10}", v[19.min(v.len() - 1)])),
                    ("factor_nnz", pencil.factor_nnz().to_string()),
                ],
            );
        }
        "full-normal20" => {
            let t = Instant::now();
            let pencil = JacobiPencil::new(&big(), 0.0, OperatorChoice::Full).expect("pencil");
            let assembly = t.elapsed().as_secs_f64();
            let t = Instant::now();
            let below = pencil.window(-1.0, -INDEX_EPSILON, &options).expect("λ₀");
            // The tangential spectrum is not a cluster at 0 on these meshes: it fills [0, ∞) densely
            // (7 399 of the 2n tangential eigenvalues lie in [0, 0.5) at 112 × 60), so the normal
            // eigenpairs above λ₀ are embedded in it. Certified counts by inertia show how many
            // full-operator eigenvalues lie below each shift (one LBLᵀ each, no eigensolve).
            let mut counts = Vec::new();
            for sigma in [0.5, 1.0, 2.0, 3.5] {
                let c = pencil.pencil.count_below(sigma).expect("count").0;
                counts.push(format!("{sigma}:{}{}", c.below, if c.certified { "" } else { "?" }));
            }
            let secs = t.elapsed().as_secs_f64();
            emit(
                stage,
                &[
                    ("seconds", format!("{secs:.3}")),
                    ("assembly", format!("{assembly:.3}")),
                    ("lambda0", format!("{:.10}", below.values.first().copied().unwrap_or(f64::NAN))),
                    (
                        "lambda0_normal_fraction",
                        format!("{:.4}", below.normal_fractions.first().copied().unwrap_or(f64::NAN)),
                    ),
                    ("certified", below.certified.to_string()),
                    ("counts", counts.join(",")),
                ],
            );
        }
        "export-dense" => export_dense(),
        "dense" | "dense-profile" => {
            // The dense path with the wall time of its stages; the profile adds faer's
            // tridiagonalization alone (on a copy of Q: same size and flops as on C) to split it
            // from the rest of the symmetric EVD, and one n³ product, the machine's flop rate in
            // that minute. Neither is part of generalized_eigen_dense.
            use faer::dyn_stack::{MemBuffer, MemStack};
            use faer::linalg::evd::tridiag::{tridiag_in_place, tridiag_in_place_scratch};
            use faer::{Mat, Par};
            let small = JacobiOperator::new(&dense_case(), 0.0).expect("dense case");
            let n = small.dim();
            let (q, s) = (dense_from_triplets(n, &small.q), dense_from_triplets(n, &small.s));
            let (t, cpu) = (Instant::now(), cpu_seconds());
            let (e, parts) = generalized_eigen_dense_stages(&q, &s).expect("dense");
            let mut f = vec![
                ("seconds", format!("{:.3}", t.elapsed().as_secs_f64())),
                ("cpu", format!("{:.3}", cpu_seconds() - cpu)),
                ("dim", n.to_string()),
                ("lambda0", format!("{:.12}", e.values[0])),
                ("cholesky", format!("{:.3}", parts.cholesky)),
                ("reduction", format!("{:.3}", parts.reduction)),
                ("symmetric_evd", format!("{:.3}", parts.symmetric_evd)),
                ("back_substitution", format!("{:.3}", parts.back_substitution)),
            ];
            if stage == "dense-profile" {
                drop(e);
                let par = Par::rayon(2);
                let t = Instant::now();
                let mut trid = q.clone();
                let bs = 128; // faer's block size for n > 2048 (qr::recommended_block_size)
                let mut h = Mat::<f64>::zeros(bs, n - 1);
                let mut buf = MemBuffer::new(tridiag_in_place_scratch::<f64>(n, par, Default::default()));
                tridiag_in_place(trid.as_mut(), h.as_mut(), par, MemStack::new(&mut buf), Default::default());
                f.push(("tridiag", format!("{:.3}", t.elapsed().as_secs_f64())));
                let t = Instant::now();
                let mut m = Mat::<f64>::zeros(n, n);
                faer::linalg::matmul::matmul(m.as_mut(), faer::Accum::Replace, q.as_ref(), s.as_ref(), 1.0, par);
                f.push(("gemm", format!("{:.3}", t.elapsed().as_secs_f64())));
                // The same product on one part: what the split gains (or loses) on this machine.
                let t = Instant::now();
                faer::linalg::matmul::matmul(m.as_mut(), faer::Accum::Replace, q.as_ref(), s.as_ref(), 1.0, Par::Seq);
                f.push(("gemm_seq", format!("{:.3}", t.elapsed().as_secs_f64())));
            }
            emit(stage, &f);
        }
        other => panic!("unknown BENCH_STAGE {other}"),
    }
}

/// The RESULT fields of one stage run.
type Fields = std::collections::BTreeMap<String, String>;

/// Runs the stages `rounds` times interleaved (a, b, c, a, b, c, …), each run in a fresh process,
/// so that the slow and fast phases of a shared machine (its memory bandwidth varies by ±30 %
/// from minute to minute here) hit every stage alike; returns each stage's runs.
fn spawn_rounds(stages: &[&str], rounds: usize) -> Vec<Vec<Fields>> {
    let mut runs = vec![Vec::new(); stages.len()];
    for _ in 0..rounds {
        for (stage, out) in stages.iter().zip(&mut runs) {
            out.push(spawn(stage));
        }
    }
    runs
}

/// The run with the median wall seconds, with every run's seconds in `runs` ("a/b/c").
fn median_run(runs: &[Fields]) -> Fields {
    let mut order: Vec<usize> = (0..runs.len()).collect();
    order.sort_by(|&a, &b| num(&runs[a], "seconds").total_cmp(&num(&runs[b], "seconds")));
    let mut m = runs[order[runs.len() / 2]].clone();
    let all: Vec<String> = runs.iter().map(|r| format!("{:.2}", num(r, "seconds"))).collect();
    m.insert("runs".into(), all.join("/"));
    m
}

/// The median over rounds of ours/base in `key` (each round's two runs are adjacent in time).
fn median_ratio(ours: &[Fields], base: &[Fields], key: &str) -> f64 {
    let mut r: Vec<f64> = ours.iter().zip(base).map(|(o, b)| num(o, key) / num(b, key)).collect();
    r.sort_by(f64::total_cmp);
    r[r.len() / 2]
}

/// Runs one stage in a fresh process; returns its RESULT fields.
fn spawn(stage: &str) -> std::collections::BTreeMap<String, String> {
    spawn_with(stage, &[])
}

/// [`spawn`] with extra environment variables; adds `process_seconds`, the wall time of the whole
/// process (mesh, assembly and start-up included).
fn spawn_with(stage: &str, envs: &[(&str, String)]) -> Fields {
    let exe = std::env::current_exe().expect("bench executable");
    let t = Instant::now();
    let out = Command::new(exe)
        .env("BENCH_STAGE", stage)
        .envs(envs.iter().map(|(k, v)| (k, v)))
        .output()
        .expect("stage process");
    let process_seconds = t.elapsed().as_secs_f64();
    let text = String::from_utf8_lossy(&out.stdout);
    if !out.status.success() {
        panic!("stage {stage} failed: {}\n{}", text, String::from_utf8_lossy(&out.stderr));
    }
    let mut fields = parse_result(&text);
    fields.insert("process_seconds".into(), format!("{process_seconds:.3}"));
    fields
}

/// The sparse factorizations behind scipy's `eigsh` (bench/scipy_eigsh.py), in the table's order.
const PEERS: [(&str, &str); 3] =
    [("pardiso", "MKL PARDISO"), ("cholmod", "CHOLMOD (METIS)"), ("superlu", "SuperLU (COLAMD)")];

/// Each peer's `eigsh(k)` at σ = −1 on the exported pencil `name`_Q/S.mtx, in its best thread
/// configuration: every count of BENCH_PEER_THREADS (default "1,2") is run and the fastest counts
/// (SuperLU is single-threaded: run once). `None`: the peer is not installed.
fn peer_runs(dir: &std::path::Path, name: &str, k: usize) -> Vec<Option<Fields>> {
    let threads = std::env::var("BENCH_PEER_THREADS").unwrap_or_else(|_| "1,2".into());
    let p = |m: &str| dir.join(format!("{name}_{m}.mtx")).display().to_string();
    PEERS
        .iter()
        .map(|&(peer, _)| {
            let counts: Vec<&str> = if peer == "superlu" { vec!["1"] } else { threads.split(',').collect() };
            counts
                .iter()
                .filter_map(|t| {
                    python("scipy_eigsh.py", &[peer.into(), p("Q"), p("S"), "-1".into(), k.to_string(), t.to_string()])
                })
                .min_by(|a, b| num(a, "seconds").total_cmp(&num(b, "seconds")))
        })
        .collect()
}

/// One peer's cell: factorization + eigsh − callback overhead = total.
fn peer_cell(run: &Option<Fields>) -> String {
    match run {
        Some(r) => format!(
            "{:.2} + {:.2} − {:.2} = **{:.2} s** (CPU {:.2} s; {} solves, {})",
            num(r, "factor_seconds"),
            num(r, "eigsh_seconds"),
            num(r, "overhead_seconds"),
            num(r, "seconds"),
            num(r, "cpu"),
            r["solves"],
            r["blas"].replace('_', " ")
        ),
        None => "skipped (not installed)".into(),
    }
}

/// The fastest installed peer's (name, wall seconds, CPU seconds).
fn fastest_peer(runs: &[Option<Fields>]) -> Option<(&'static str, f64, f64)> {
    PEERS
        .iter()
        .zip(runs)
        .filter_map(|(&(_, label), r)| r.as_ref().map(|r| (label, num(r, "seconds"), num(r, "cpu"))))
        .min_by(|a, b| a.1.total_cmp(&b.1))
}

/// Surface Evolver's `ritz(σ, k)` on a datafile written by the export stage, after `eigenprobe −ε`
/// (its index, as polycmc's certified index), as a whole process (`evolver-nox-d -f CMD FILE`,
/// killed after BENCH_EVOLVER_TIMEOUT seconds, default 600): (wall seconds, the Eigencounts lines
/// of the probe and of ritz, the eigenvalues printed) or why it was skipped.
fn evolver_ritz(datafile: &std::path::Path, sigma: f64, k: usize) -> Result<(f64, String, String), String> {
    let timeout = env_usize("BENCH_EVOLVER_TIMEOUT", 600);
    let evolver = std::env::var("EVOLVER").unwrap_or_else(|_| "evolver-nox-d".into());
    let cmd = out_dir().join("ritz.cmd");
    std::fs::write(
        &cmd,
        format!(
            "linear_metric_mix := 1\nlinear_metric\nhessian_normal off\neigenprobe {}\nritz({sigma},{k})\nq\nq\n",
            -INDEX_EPSILON
        ),
    )
    .expect("write");
    let t = Instant::now();
    let out = Command::new("timeout")
        .arg(timeout.to_string())
        .arg(&evolver)
        .arg("-f")
        .arg(&cmd)
        .arg(datafile)
        .stdin(std::process::Stdio::null())
        .output()
        .map_err(|e| format!("skipped ({evolver}: {e})"))?;
    let seconds = t.elapsed().as_secs_f64();
    let text = String::from_utf8_lossy(&out.stdout);
    if out.status.code() == Some(124) {
        return Err(format!("did not finish in {timeout} s"));
    }
    let counts: Vec<String> = text
        .lines()
        .filter(|l| l.contains("Eigencounts"))
        .map(|l| l.split_whitespace().skip(1).collect::<Vec<_>>().join(" "))
        .collect();
    let counts = counts.join("; ");
    if counts.is_empty() {
        let why = String::from_utf8_lossy(&out.stderr).lines().last().unwrap_or("no Eigencounts line").to_string();
        return Err(format!("skipped ({evolver}: {why})"));
    }
    // The eigenvalues follow the counts, one `i  value` per line.
    let values: Vec<&str> = text
        .lines()
        .skip_while(|l| !l.contains("ritz"))
        .skip_while(|l| !l.contains("Eigencounts"))
        .skip(1)
        .filter_map(|l| {
            let mut w = l.split_whitespace();
            (w.next()?.trim_end_matches('.').parse::<usize>().is_ok()).then_some(())?;
            w.next().filter(|v| v.parse::<f64>().is_ok())
        })
        .take(k)
        .collect();
    Ok((seconds, counts, values.join(",")))
}

fn parse_result(text: &str) -> std::collections::BTreeMap<String, String> {
    text.lines()
        .filter(|l| l.starts_with("RESULT"))
        .flat_map(|l| l.split_whitespace().skip(1))
        .filter_map(|kv| kv.split_once('=').map(|(k, v)| (k.to_string(), v.to_string())))
        .collect()
}

/// Runs a Python peer script; `None` (with a message) when Python/scipy is missing. The OpenBLAS
/// tuning variables of this machine are unset for the peer only.
fn python(script: &str, args: &[String]) -> Option<std::collections::BTreeMap<String, String>> {
    let python = std::env::var("PYTHON").unwrap_or_else(|_| "python3".into());
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../bench").join(script);
    let out = Command::new(&python)
        .arg(&path)
        .args(args)
        .env_remove("OPENBLAS_CORETYPE")
        .env_remove("OPENBLAS_L2_SIZE")
        .output();
    match out {
        Ok(o) if o.status.success() => Some(parse_result(&String::from_utf8_lossy(&o.stdout))),
        Ok(o) => {
            println!("  ({script} unavailable: {})", String::from_utf8_lossy(&o.stderr).lines().last().unwrap_or(""));
            None
        }
        Err(e) => {
            println!("  ({script} unavailable: {python}: {e})");
            None
        }
    }
}

/// Stage 5's runs: per round, ours (`dense-profile`), then LAPACK's dsygvd on each of
/// BENCH_PEER_THREADS (default 1,2) OpenBLAS threads, then dsygvd's parts on the faster count.
struct DenseRounds {
    ours: Vec<Fields>,
    /// The faster dsygvd run of each round (`None`: the peer is missing).
    lapack: Vec<Option<Fields>>,
    lapack_parts: Vec<Option<Fields>>,
    /// Load average (1 min) at each round's start.
    load: Vec<String>,
}

fn dense_rounds(dir: &std::path::Path, rounds: usize) -> DenseRounds {
    let p = |name: &str| dir.join(name).display().to_string();
    let threads = std::env::var("BENCH_PEER_THREADS").unwrap_or_else(|_| "1,2".into());
    let mut r = DenseRounds { ours: Vec::new(), lapack: Vec::new(), lapack_parts: Vec::new(), load: Vec::new() };
    for _ in 0..rounds {
        let load = std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
        r.load.push(load.split_whitespace().next().unwrap_or("?").to_string());
        r.ours.push(spawn("dense-profile"));
        let best = threads
            .split(',')
            .filter_map(|t| python("scipy_dense_eigh.py", &[p("dense_Q.mtx"), p("dense_S.mtx"), t.to_string()]))
            .min_by(|a, b| num(a, "seconds").total_cmp(&num(b, "seconds")));
        let parts = best.as_ref().and_then(|b| {
            python("scipy_dense_eigh.py", &[p("dense_Q.mtx"), p("dense_S.mtx"), b["threads"].clone(), "parts".into()])
        });
        r.lapack.push(best);
        r.lapack_parts.push(parts);
    }
    r
}

/// The median of `key` over the runs that have it.
fn median_of<'a>(runs: impl Iterator<Item = &'a Fields>, key: impl Fn(&Fields) -> f64) -> f64 {
    let mut v: Vec<f64> = runs.map(key).filter(|x| x.is_finite()).collect();
    v.sort_by(f64::total_cmp);
    v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
}

/// Stage 5's rows: the whole solve against dsygvd (medians over rounds, the ratio as the median of
/// the per-round ratios) and each stage against its LAPACK counterpart.
fn print_dense_rows(d: &DenseRounds) {
    let ours = median_run(&d.ours);
    let dim = &ours["dim"];
    let lapack: Vec<Fields> = d.lapack.iter().flatten().cloned().collect();
    if lapack.is_empty() {
        println!("| 5. dense {dim}×{dim} | {} s | (LAPACK peer missing) | | |", ours["seconds"]);
        return;
    }
    let base = median_run(&lapack);
    let threads: Vec<&str> = lapack.iter().map(|l| l["threads"].as_str()).collect();
    // The rounds where the peer ran, ours and its run side by side.
    let (paired_ours, paired_lapack): (Vec<Fields>, Vec<Fields>) =
        d.ours.iter().zip(&d.lapack).filter_map(|(o, l)| Some((o.clone(), l.clone()?))).unzip();
    let ratio = median_ratio(&paired_ours, &paired_lapack, "seconds");
    println!(
        "| 5. dense {dim}×{dim} all eigenpairs | {:.2} s (runs {}) | LAPACK dsygvd (scipy.linalg.eigh), best of 1 / 2 OpenBLAS threads: {:.2} s (runs {}, threads {}) | ours/LAPACK {ratio:.2}, median of {} rounds (≤ 1.2×: {}; load {}) | peak {} MB |",
        num(&ours, "seconds"),
        ours["runs"],
        num(&base, "seconds"),
        base["runs"],
        threads.join("/"),
        d.ours.len(),
        if ratio <= 1.2 { "met" } else { "not met" },
        d.load.join("/"),
        ours.get("peak_mb").map(String::as_str).unwrap_or("?")
    );
    println!(
        "|   CPU seconds (all threads) | {:.2} s | dsygvd {:.2} s | {:.2} | |",
        median_of(d.ours.iter(), |f| num(f, "cpu")),
        median_of(lapack.iter(), |f| num(f, "cpu")),
        median_ratio(&paired_ours, &paired_lapack, "cpu")
    );
    let parts: Vec<&Fields> = d.lapack_parts.iter().flatten().collect();
    let mine = |key: &str| median_of(d.ours.iter(), |f| num(f, key));
    let theirs = |key: &dyn Fn(&Fields) -> f64| median_of(parts.iter().copied(), key);
    let rows: [(&str, f64, &str, f64); 7] = [
        ("Cholesky", mine("cholesky"), "dpotrf", theirs(&|f| num(f, "dpotrf"))),
        ("reduction C = L⁻¹QL⁻ᵀ", mine("reduction"), "dsygst", theirs(&|f| num(f, "dsygst"))),
        ("tridiagonalization (alone)", mine("tridiag"), "dsytrd", theirs(&|f| num(f, "dsytrd"))),
        (
            "rest of the symmetric EVD",
            median_of(d.ours.iter(), |f| num(f, "symmetric_evd") - num(f, "tridiag")),
            "dsyevd − dsytrd",
            theirs(&|f| num(f, "dsyevd") - num(f, "dsytrd")),
        ),
        ("back-substitution x = L⁻ᵀy", mine("back_substitution"), "dtrsm", theirs(&|f| num(f, "dtrsm"))),
        ("one n³ product (flop rate), 2 parts", mine("gemm"), "dgemm", theirs(&|f| num(f, "dgemm"))),
        ("one n³ product, 1 part", mine("gemm_seq"), "dgemm", theirs(&|f| num(f, "dgemm"))),
    ];
    for (what, t, name, base) in rows {
        println!("|   {what} | {t:.2} s | {name} {base:.2} s | {:.2} | |", t / base);
    }
}

fn num(m: &std::collections::BTreeMap<String, String>, k: &str) -> f64 {
    m.get(k).and_then(|v| v.parse().ok()).unwrap_or(f64::NAN)
}

fn main() {
    if let Ok(stage) = std::env::var("BENCH_STAGE") {
        run_stage(&stage);
        return;
    }
    let dir = out_dir();
    if std::env::var("BENCH_ONLY").is_ok_and(|v| v == "dense") {
        spawn("export-dense");
        print_dense_rows(&dense_rounds(&dir, env_usize("BENCH_ROUNDS", 3).max(1)));
        return;
    }
    let export = spawn("export");
    println!(
        "catenoid: {} interior vertices, full operator {} unknowns (matrices in {})",
        export["interior"],
        export["full_dim"],
        dir.display()
    );
    let rounds = env_usize("BENCH_ROUNDS", 3).max(1);
    let full_runs = spawn_rounds(&["full-cholesky", "full-l0-index"], rounds);
    let (chol, ours) = (median_run(&full_runs[0]), median_run(&full_runs[1]));
    let peers1 = peer_runs(&dir, "full", 1);
    let scipy1 = peers1[2].clone();
    let normal_runs = spawn_rounds(&["normal-cholesky40", "normal-20", "normal-20-uncertified"], rounds);
    let (nchol, n20, n20u) = (median_run(&normal_runs[0]), median_run(&normal_runs[1]), median_run(&normal_runs[2]));
    let ratio =
        |ours: &[Fields], base: &[Fields]| (median_ratio(ours, base, "seconds"), median_ratio(ours, base, "cpu"));
    let ratios = [
        ratio(&full_runs[1], &full_runs[0]),
        ratio(&normal_runs[1], &normal_runs[0]),
        ratio(&normal_runs[2], &normal_runs[0]),
    ];
    let peers20 = peer_runs(&dir, "normal", 20);
    let scipy20 = peers20[2].clone();
    let fnormal = spawn("full-normal20");
    let dense = dense_rounds(&dir, rounds);
    // The field's own tool on the 112 × 81 catenoid and on the big mesh, against this bench's
    // full-l0-index stage on the same mesh, both timed as whole processes.
    let evolver_cases: Vec<_> =
        [("medium.fe", 112, 81), ("big.fe", env_usize("BENCH_MERIDIANS", 448), env_usize("BENCH_RINGS", 226))]
            .into_iter()
            .map(|(file, m, r)| {
                let ours =
                    spawn_with("full-l0-index", &[("BENCH_MERIDIANS", m.to_string()), ("BENCH_RINGS", r.to_string())]);
                (m, r, ours, evolver_ritz(&dir.join(file), -1.0, 1))
            })
            .collect();

    // Peak memory against what must be stored: one factor (8 bytes per entry; the counts' second
    // factor and the Krylov basis come on top, so peak/factor over-states the ratio to
    // "factor + stored vectors").
    let memory = |what: &str, m: &std::collections::BTreeMap<String, String>| {
        let factor_mb = num(m, "factor_nnz") * 8.0 / (1024.0 * 1024.0);
        println!(
            "| 4. memory {what}: peak {} MB, one factor {factor_mb:.0} MB, peak/factor {:.2} (target ≤ 3 × (factor + vectors)) | | | | |",
            m.get("peak_mb").map(String::as_str).unwrap_or("?"),
            num(m, "peak_mb") / factor_mb
        );
    };
    // Repeated stages: medians of `rounds` interleaved runs, the ratio as the median of the
    // per-round ratios (wall and CPU seconds; CPU is steadier on a shared machine).
    let rounds_row = |what: &str, ours: &Fields, base: &Fields, base_name: &str, (wall, cpu): (f64, f64)| {
        println!(
            "| {what} | {:.2} s (runs {}) | {base_name} {:.2} s (runs {}) | ratio ours/base {wall:.2} (CPU {cpu:.2}), median of {rounds} rounds | peak {} MB |",
            num(ours, "seconds"),
            ours["runs"],
            num(base, "seconds"),
            base["runs"],
            ours.get("peak_mb").map(String::as_str).unwrap_or("?")
        );
    };
    // scipy's wall and CPU seconds against ours (`None`: the peer is missing, no row).
    let scipy_row = |k: &str, scipy: &Option<Fields>, ours: &Fields| {
        if let Some(s) = scipy {
            println!(
                "|   vs scipy eigsh(k={k}, σ=−1) | | scipy {:.2} s (CPU {:.2} s) | scipy/ours {:.1} (CPU {:.1}) | |",
                num(s, "seconds"),
                num(s, "cpu"),
                num(s, "seconds") / num(ours, "seconds"),
                num(s, "cpu") / num(ours, "cpu")
            );
        }
    };
    // The baseline in both faer configurations (the faster of each piece is counted).
    let configs = |base: &Fields| {
        println!(
            "|   baseline numeric / solves, wall s: Par::Seq {}, Par::rayon(2) {} (the faster of each counted) | | | | |",
            base["seq_numeric_solves"], base["par2_numeric_solves"]
        );
    };
    println!("| stage | polycmc | baseline (same run) | ratio | peak memory |");
    println!("|---|---|---|---|---|");
    rounds_row("1. full λ₀ + certified index", &ours, &chol, "one Cholesky of Q + S", ratios[0]);
    scipy_row("1", &scipy1, &ours);
    println!(
        "|   λ₀ = {} (bound {}), index = {} (certified {}; its count at −ε (LDLᵀ, LBLᵀ fallback) + check {} s, the rest: LLᵀ at −1 + Krylov with {} solves, its first 8 the LLᵀ count's probes: gap/backward error {}), factor nnz {} vs Cholesky {} | | | | Cholesky peak {} MB |",
        ours["lambda0"], ours["bound"], ours["index"], ours["certified"], ours["index_seconds"], ours["solves"], ours["lower_gap_eta"], ours["factor_nnz"], chol["factor_nnz"], chol["peak_mb"]
    );
    configs(&chol);
    memory("full λ₀ + index", &ours);
    memory("full Cholesky baseline", &chol);
    rounds_row("2. normal-only 20 lowest (certified)", &n20, &nchol, "Cholesky + 40 solves", ratios[1]);
    scipy_row("20", &scipy20, &n20);
    println!(
        "|   {} pairs, certified {}, {} Krylov solves, λ₀ = {}, λ₁₉ = {} | | | | Cholesky+40 peak {} MB |",
        n20["count"], n20["certified"], n20["solves"], n20["lambda0"], n20["lambda19"], nchol["peak_mb"]
    );
    configs(&nchol);
    rounds_row("2. normal-only 20 lowest (uncertified, like eigsh)", &n20u, &nchol, "Cholesky + 40 solves", ratios[2]);
    scipy_row("20", &scipy20, &n20u);
    println!(
        "|   {} pairs, one factorization, no counts, {} Krylov solves, λ₀ = {}, λ₁₉ = {} | | | | |",
        n20u["count"], n20u["solves"], n20u["lambda0"], n20u["lambda19"]
    );
    memory("normal 20 lowest", &n20);
    memory("normal 20 lowest uncertified", &n20u);
    memory("normal Cholesky + 40 solves baseline", &nchol);
    println!(
        "| 3. full: λ₀ (window) + 4 certified counts | {:.2} s (+ assembly {} s) | | | peak {} MB |",
        num(&fnormal, "seconds"),
        fnormal["assembly"],
        fnormal["peak_mb"]
    );
    println!(
        "|   λ₀ = {} (normal fraction {}, certified {}); #{{λ < σ}} (σ:count, ? = uncertain): {} | | | | |",
        fnormal["lambda0"], fnormal["lambda0_normal_fraction"], fnormal["certified"], fnormal["counts"]
    );
    print_dense_rows(&dense);
    let load = std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
    println!();
    println!(
        "Peers (eigsh(Q, k, M=S, sigma=−1, OPinv=factor, tol=1e-12): factorization + eigsh − Python callback overhead; load average {}, {} cores):",
        load.split_whitespace().take(3).collect::<Vec<_>>().join(" "),
        std::thread::available_parallelism().map_or(0, |n| n.get())
    );
    println!("| work | polycmc | {} | fastest peer / polycmc (target) |", PEERS.map(|p| p.1).join(" | "));
    println!("|---|---|---|---|---|---|");
    // Wall-time ratio (the target), CPU-time ratio beside it (steadier on a loaded machine).
    let target_row = |what: &str, mine: &Fields, runs: &[Option<Fields>], target: f64| {
        let ours = num(mine, "seconds");
        let ratio = match fastest_peer(runs) {
            Some((name, t, cpu)) => format!(
                "{name}: **{:.2}×** wall, {:.2}× CPU (≥ {target}×: {})",
                t / ours,
                cpu / num(mine, "cpu"),
                if t / ours >= target { "met" } else { "not met" }
            ),
            None => "skipped: no peer installed".into(),
        };
        let cells: Vec<String> = runs.iter().map(peer_cell).collect();
        println!("| {what} | {ours:.2} s (CPU {:.2} s) | {} | {ratio} |", num(mine, "cpu"), cells.join(" | "));
    };
    target_row("1. full λ₀ (polycmc: + certified index)", &ours, &peers1, 2.0);
    target_row("2. normal 20 lowest (polycmc: certified)", &n20, &peers20, 3.0);
    target_row("2. normal 20 lowest (polycmc: uncertified)", &n20u, &peers20, 3.0);
    let nnz: Vec<String> = peers1
        .iter()
        .zip(PEERS)
        .map(|(r, (peer, _))| match r {
            Some(r) if peer == "superlu" => format!("{} (L + U)", r["factor_nnz"]),
            Some(r) => r["factor_nnz"].clone(),
            None => "skipped".into(),
        })
        .collect();
    let metis = peers1[1].as_ref().map(|r| num(r, "factor_nnz"));
    println!(
        "| 3. factor nnz, full operator | {} | {} | {} |",
        ours["factor_nnz"],
        nnz.join(" | "),
        match metis {
            Some(m) => {
                let r = num(&ours, "factor_nnz") / m;
                format!("polycmc / METIS **{r:.3}** (≤ 1: {})", if r <= 1.0 { "met" } else { "not met" })
            }
            None => "skipped: CHOLMOD not installed".into(),
        }
    );
    println!();
    println!("Surface Evolver (linear_metric_mix := 1; linear_metric; hessian_normal off; ritz(−1, 1)), both sides whole processes (mesh, assembly, λ₀; polycmc also its certified index):");
    println!("| mesh | polycmc full λ₀ + index | Surface Evolver ritz(−1, 1) | Evolver / polycmc |");
    println!("|---|---|---|---|");
    for (m, r, ours, evolver) in &evolver_cases {
        let mine = num(ours, "process_seconds");
        let (cell, ratio) = match evolver {
            Ok((t, counts, values)) => (format!("{t:.2} s ({counts}; λ = {values})"), format!("{:.2}×", t / mine)),
            Err(why) => (why.clone(), String::new()),
        };
        println!(
            "| {m} × {r} catenoid, {} unknowns | {mine:.2} s (λ₀ = {}, index {}) | {cell} | {ratio} |",
            3 * m * (r - 2),
            ours["lambda0"],
            ours["index"]
        );
    }
}

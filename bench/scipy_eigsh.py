#!/usr/bin/env python3
"""Times shift-invert `eigsh` with each sparse factorization a Python user would put behind it, on the
MatrixMarket matrices exported by `cargo bench -p geom --bench jacobi`.

Usage: scipy_eigsh.py PEER Q.mtx S.mtx SIGMA K [THREADS]
  PEER: superlu  scipy's default sparse LU (`splu`, COLAMD), what `eigsh(sigma=…)` uses by itself;
        pardiso  MKL PARDISO through pypardiso, mtype=2 (real SPD) on the upper triangle, MKL's
                 default nested-dissection (METIS) ordering;
        cholmod  CHOLMOD through scikit-sparse, METIS ordering, supernodal, on the BLAS behind
                 libblas.so.3 (named in the output).
  THREADS (default 2) pins OMP/MKL/OPENBLAS_NUM_THREADS before numpy loads.

The factorization of A = Q − σS (SPD for σ below the spectrum) is timed apart from eigsh(Q, k, M=S,
sigma=σ, OPinv=A⁻¹, which="LM", tol=1e-12), the same call for every peer. eigsh calls OPinv once per
Lanczos step through a Python callback; that callback's own cost (a LinearOperator whose matvec
returns its input) is measured and subtracted per call. Prints one line
`RESULT peer=… factor_seconds=… eigsh_seconds=… overhead_seconds=… seconds=<factor + eigsh − overhead>
cpu=… solves=… factor_nnz=… lambda=… threads=… blas=… peak_mb=…`.
"""
import os
import sys

PEER = sys.argv[1]
THREADS = sys.argv[6] if len(sys.argv) > 6 else "2"
for var in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS"):
    os.environ[var] = THREADS

import resource  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402
import scipy.io  # noqa: E402
import scipy.sparse  # noqa: E402
import scipy.sparse.linalg as sla  # noqa: E402


def blas_behind_libblas() -> str:
    """The shared object libblas.so.3 resolves to (Debian's alternatives), which CHOLMOD links."""
    path = f"/usr/lib/{os.uname().machine}-linux-gnu/libblas.so.3"
    if os.path.exists(path):
        target = os.path.realpath(path)
        for name in ("openblas-pthread", "openblas-openmp", "openblas-serial", "blis", "atlas"):
            if name in target:
                return name
        return "reference BLAS" if "/blas/" in target else target
    return "unknown"


def factorize(a: scipy.sparse.csc_matrix):
    """(solve, factor nnz or -1, BLAS name) for one peer; the factorization happens here."""
    n = a.shape[0]
    if PEER == "superlu":
        lu = sla.splu(a)  # scipy's defaults: COLAMD, as eigsh(sigma=…) without OPinv
        return lu.solve, lu.L.nnz + lu.U.nnz - n, "none (SuperLU's own kernels)"
    if PEER == "pardiso":
        import pypardiso

        solver = pypardiso.PyPardisoSolver(mtype=2)
        solver.set_iparm(18, -1)  # report the factor's nonzeros in iparm(18)
        upper = scipy.sparse.triu(a, format="csr")
        upper.sort_indices()
        solver.factorize(upper)
        # Solves by phase 33 directly: pypardiso's `solve` would hash the matrix on every call.
        solver.set_phase(33)

        def solve(b):
            return solver._call_pardiso(upper, np.ascontiguousarray(b, dtype=np.float64))

        return solve, int(solver.iparm[17]), f"MKL {THREADS} threads"
    if PEER == "cholmod":
        from sksparse.cholmod import cholesky

        factor = cholesky(a, ordering_method="metis")
        return factor, -2, f"{blas_behind_libblas()} {THREADS} threads"
    raise SystemExit(f"unknown peer {PEER!r} (superlu, pardiso, cholmod)")


def callback_overhead(n: int, calls: int = 2000) -> float:
    """Seconds per OPinv call that are Python's, not the peer's: eigsh's LinearOperator wrapping a
    function that returns its input."""
    x = np.ones(n)
    op = sla.LinearOperator((n, n), matvec=lambda b: b, dtype=np.float64)
    start = time.perf_counter()
    for _ in range(calls):
        op.matvec(x)
    return (time.perf_counter() - start) / calls


def main() -> None:
    q = scipy.io.mmread(sys.argv[2]).tocsc()
    s = scipy.io.mmread(sys.argv[3]).tocsc()
    sigma, k = float(sys.argv[4]), int(sys.argv[5])
    n = q.shape[0]
    a = (q - sigma * s).tocsc()
    a.sort_indices()
    per_call = callback_overhead(n)
    start, cpu_start = time.perf_counter(), time.process_time()
    solve, nnz, blas = factorize(a)
    factor_seconds = time.perf_counter() - start
    calls = [0]

    def opinv(b):
        calls[0] += 1
        return solve(b)

    op = sla.LinearOperator((n, n), matvec=opinv, dtype=np.float64)
    t = time.perf_counter()
    values = sla.eigsh(q, k=k, M=s, sigma=sigma, which="LM", OPinv=op, return_eigenvectors=False, tol=1e-12)
    eigsh_seconds = time.perf_counter() - t
    cpu = time.process_time() - cpu_start
    overhead = per_call * calls[0]
    if nnz == -2:  # CHOLMOD: entries of L (supernodal storage converted, after the timing)
        nnz = solve.L().nnz
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(
        f"RESULT peer={PEER} factor_seconds={factor_seconds:.4f} eigsh_seconds={eigsh_seconds:.4f}"
        f" overhead_seconds={overhead:.4f} seconds={factor_seconds + eigsh_seconds - overhead:.4f} cpu={cpu:.4f}"
        f" solves={calls[0]} factor_nnz={nnz} lambda={','.join(f'{v:.12e}' for v in np.sort(values))}"
        f" threads={THREADS} blas={blas.replace(' ', '_')} peak_mb={peak:.0f}"
    )


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Times LAPACK's dense generalized symmetric eigensolver (scipy.linalg.eigh(Q, S): dsygvd through
numpy/scipy's LAPACK) on the MatrixMarket matrices exported by `cargo bench -p geom --bench jacobi`.

Usage: scipy_dense_eigh.py Q.mtx S.mtx [THREADS] [parts]
THREADS (default 2) pins OMP/OPENBLAS/MKL_NUM_THREADS before numpy loads. Prints
`RESULT seconds=<t> cpu=<CPU seconds, all threads> lambda0=<smallest eigenvalue> threads=<THREADS> peak_mb=<VmHWM>`
(all eigenpairs computed).
With `parts`, times instead dsygvd's pieces one by one, the counterparts of the bench's dense-profile
stage: dpotrf (Cholesky of S), dsygst (C = L⁻¹QL⁻ᵀ), dsytrd (tridiagonalization), dsyevd of C (so
divide and conquer + back-transform = dsyevd − dsytrd), the back-substitution x = L⁻ᵀy (dtrsm) and
one n³ product (dgemm).
"""
import os
import sys

THREADS = next((a for a in sys.argv[3:] if a.isdigit()), "2")
for var in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS"):
    os.environ[var] = THREADS

import resource  # noqa: E402
import time  # noqa: E402

import scipy.io  # noqa: E402
import scipy.linalg  # noqa: E402
import scipy.linalg.lapack as lapack  # noqa: E402


def parts(q, s) -> None:
    laps = []
    t = time.perf_counter()

    def lap(name):
        nonlocal t
        laps.append(f"{name}={time.perf_counter() - t:.3f}")
        t = time.perf_counter()

    l, info = lapack.dpotrf(s, lower=1)
    lap("dpotrf")
    c, info = lapack.dsygst(q, l, lower=1)
    lap("dsygst")
    # The wrapper's default workspace (n) makes dsytrd fall back to its unblocked dsytd2; the
    # optimal one (dsytrd_lwork) is what dsyevd gives it.
    lwork, info = lapack.dsytrd_lwork(c.shape[0], lower=1)
    lapack.dsytrd(c, lower=1, lwork=int(lwork))
    lap("dsytrd")
    _, y = scipy.linalg.eigh(c, lower=True, driver="evd")
    lap("dsyevd")
    scipy.linalg.solve_triangular(l, y, trans="T", lower=True, overwrite_b=True, check_finite=False)
    lap("dtrsm")
    q @ s
    lap("dgemm")
    print(f"RESULT {' '.join(laps)} threads={THREADS}")


def main() -> None:
    q = scipy.io.mmread(sys.argv[1]).toarray()
    s = scipy.io.mmread(sys.argv[2]).toarray()
    if "parts" in sys.argv[3:]:
        parts(q, s)
        return
    start, cpu = time.perf_counter(), time.process_time()
    values, _ = scipy.linalg.eigh(q, s)
    seconds, cpu = time.perf_counter() - start, time.process_time() - cpu
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(
        f"RESULT seconds={seconds:.6f} cpu={cpu:.3f} lambda0={values[0]:.12e} threads={THREADS} peak_mb={peak:.0f}"
    )


if __name__ == "__main__":
    main()

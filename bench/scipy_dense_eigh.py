#!/usr/bin/env python3
"""Times LAPACK's dense generalized symmetric eigensolver (scipy.linalg.eigh(Q, S): dsygvd through
numpy/scipy's LAPACK) on the MatrixMarket matrices exported by `cargo bench -p geom --bench jacobi`.

Usage: scipy_dense_eigh.py Q.mtx S.mtx
Prints `RESULT seconds=<t> lambda0=<smallest eigenvalue> peak_mb=<VmHWM>` (all eigenpairs computed).
"""
import resource
import sys
import time

import scipy.io
import scipy.linalg


def main() -> None:
    q = scipy.io.mmread(sys.argv[1]).toarray()
    s = scipy.io.mmread(sys.argv[2]).toarray()
    start = time.perf_counter()
    values, _ = scipy.linalg.eigh(q, s)
    seconds = time.perf_counter() - start
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"RESULT seconds={seconds:.6f} lambda0={values[0]:.12e} peak_mb={peak:.0f}")


if __name__ == "__main__":
    main()

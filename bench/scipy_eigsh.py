#!/usr/bin/env python3
"""Times scipy's shift-invert eigsh on the MatrixMarket matrices exported by `cargo bench -p geom --bench jacobi`.

Usage: scipy_eigsh.py Q.mtx S.mtx SIGMA K
Prints one line `RESULT seconds=<t> cpu=<CPU seconds of all threads> lambda=<comma-separated eigenvalues> peak_mb=<VmHWM>`: eigsh(Q, k, M=S, sigma=SIGMA)
in normal shift-invert mode (sparse LU of Q − σS via SuperLU, ARPACK Lanczos in the S inner product).
"""
import resource
import sys
import time

import numpy as np
import scipy.io
import scipy.sparse.linalg


def main() -> None:
    q = scipy.io.mmread(sys.argv[1]).tocsc()
    s = scipy.io.mmread(sys.argv[2]).tocsc()
    sigma = float(sys.argv[3])
    k = int(sys.argv[4])
    start, cpu_start = time.perf_counter(), time.process_time()
    values = scipy.sparse.linalg.eigsh(q, k=k, M=s, sigma=sigma, which="LM", return_eigenvectors=False, tol=1e-12)
    seconds = time.perf_counter() - start
    cpu = time.process_time() - cpu_start
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"RESULT seconds={seconds:.6f} cpu={cpu:.6f} lambda={','.join(f'{v:.12e}' for v in np.sort(values))} peak_mb={peak:.0f}")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Reference throughput of geometry-central's geodesic tracer through potpourri3d (optional).

Same setup as geom/benches/geodesics.rs: a torus R = 3, r = 1 with 384 x 130 quads split along
the (i, j)-(i+1, j+1) diagonal (99 840 faces), traces of 3 and 20 mean edge lengths from random
face points in random tangent directions, one core. Prints, per length, the time per call, the
per-call overhead of the binding (the same calls with a zero-length trace) and their difference,
the core time: `RESULT edges=<e> per_call_us=<t> overhead_us=<o> core_us=<t - o>`.

    pip install potpourri3d numpy && python3 bench/potpourri3d_trace.py
"""
import math
import sys
import time

import numpy as np

try:
    import potpourri3d as pp3d
except ImportError:  # optional benchmark
    sys.exit("potpourri3d is not installed (pip install potpourri3d)")


def torus(R=3.0, r=1.0, nu=384, nv=130):
    u = np.arange(nu) / nu * 2 * math.pi
    v = np.arange(nv) / nv * 2 * math.pi
    uu, vv = np.meshgrid(u, v)
    V = np.stack([(R + r * np.cos(vv)) * np.cos(uu), (R + r * np.cos(vv)) * np.sin(uu), r * np.sin(vv)], -1).reshape(-1, 3)
    F = []
    for j in range(nv):
        for i in range(nu):
            a, b = j * nu + i, j * nu + (i + 1) % nu
            c, d = ((j + 1) % nv) * nu + (i + 1) % nu, ((j + 1) % nv) * nu + i
            F += [[a, b, c], [a, c, d]]
    return V, np.array(F, dtype=np.int64)


def main():
    V, F = torus()
    E = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    mean_edge = np.linalg.norm(V[E[:, 0]] - V[E[:, 1]], axis=1).mean()
    tracer = pp3d.GeodesicTracer(V, F)
    rng = np.random.default_rng(1)
    for edges, n in [(3, 30000), (20, 10000)]:
        faces = rng.integers(0, len(F), n)
        bary = rng.dirichlet([1, 1, 1], n)
        # Inputs prepared outside the timed loops (unit tangent directions in each face's plane).
        dirs = []
        for f in faces:
            p = V[F[f]]
            e1, e2 = p[1] - p[0], p[2] - p[0]
            x = e1 / np.linalg.norm(e1)
            y = np.cross(np.cross(e1, e2), x)
            y /= np.linalg.norm(y)
            phi = rng.uniform(0, 2 * math.pi)
            dirs.append(math.cos(phi) * x + math.sin(phi) * y)
        calls = [(int(f), b, d) for f, b, d in zip(faces, bary, dirs)]
        zero = np.zeros(3)
        # Per-call overhead of the Python binding: the same calls with a zero-length trace.
        t0 = time.perf_counter()
        for f, b, _ in calls:
            tracer.trace_geodesic_from_face(f, b, zero)
        overhead = (time.perf_counter() - t0) / n
        scale = edges * mean_edge
        t0 = time.perf_counter()
        for f, b, d in calls:
            tracer.trace_geodesic_from_face(f, b, d * scale)
        per_call = (time.perf_counter() - t0) / n
        core = per_call - overhead
        print(f"RESULT edges={edges} per_call_us={per_call * 1e6:.3f} overhead_us={overhead * 1e6:.3f} core_us={core * 1e6:.3f}")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Times Debian's cvxopt (the Robotarium's QP solver) on the QP sequences of
tests/data/qp, one solve per step, with the Robotarium's options and with the
defaults. Prints one line per file and mode: `name median_us max_error`.
Run with Debian's interpreter: /usr/bin/python3 tests/bench/qp_cvxopt.py [DATA_DIR]"""
import os
import struct
import sys
import time

import numpy as np
from cvxopt import matrix, solvers, spmatrix


def load(path, dense=True, max_steps=None):
    data = open(path, "rb").read()
    N, n, m, nnz, steps, box = struct.unpack_from("<6i", data, 0)
    (umax,) = struct.unpack_from("<d", data, 24)
    at = 32
    rowptr = np.frombuffer(data, "<i4", m + 1, at); at += 4 * (m + 1)
    colidx = np.frombuffer(data, "<i4", nnz, at); at += 4 * nnz
    out = []
    for _ in range(steps if max_steps is None else min(steps, max_steps)):
        vals = np.frombuffer(data, "<f8", nnz, at); at += 8 * nnz
        b = np.frombuffer(data, "<f8", m, at); at += 8 * m
        f = np.frombuffer(data, "<f8", n, at); at += 8 * n
        xref = np.frombuffer(data, "<f8", n, at); at += 8 * n
        if dense:
            A = np.zeros((m, n))
            for i in range(m):
                A[i, colidx[rowptr[i]:rowptr[i + 1]]] = vals[rowptr[i]:rowptr[i + 1]]
        else:  # cvxopt's sparse matrices (XL's dense A would be 98 MB a step)
            rows = np.repeat(np.arange(m), np.diff(rowptr))
            A = spmatrix([float(v) for v in vals], [int(r) for r in rows], [int(c) for c in colidx], (m, n))
        out.append((A, b.copy(), f.copy(), xref.copy()))
    return n, bool(box), umax, out


def solve_all(n, box, umax, steps, options):
    solvers.options.clear()
    solvers.options.update(options)
    times, worst = [], 0.0
    for A, b, f, xref in steps:
        # cvxopt: minimize ½xᵀPx + qᵀx s.t. Gx ≤ h.
        if isinstance(A, spmatrix):
            from cvxopt import sparse, spdiag
            G = -A
            h = -b
            if box:
                I = spdiag([1.0] * n)
                G = sparse([G, I, -I])
                h = np.concatenate([h, umax * np.ones(n), umax * np.ones(n)])
            P, q, Gm, hm = spdiag([1.0] * n), matrix(f), G, matrix(h)
        else:
            G, h = -A, -b
            if box:
                G = np.vstack([G, np.eye(n), -np.eye(n)])
                h = np.concatenate([h, umax * np.ones(n), umax * np.ones(n)])
            P, q, Gm, hm = matrix(np.eye(n)), matrix(f), matrix(G), matrix(h)
        t0 = time.perf_counter()
        sol = solvers.qp(P, q, Gm, hm)
        times.append((time.perf_counter() - t0) * 1e6)
        worst = max(worst, float(np.max(np.abs(np.array(sol["x"]).ravel() - xref))))
    return float(np.median(times)), worst


def main():
    data_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "data", "qp")
    robotarium = {"show_progress": False, "reltol": 1e-2, "feastol": 1e-2, "maxiters": 50}
    default = {"show_progress": False}
    for name in ("S", "Sb", "M", "L"):
        n, box, umax, steps = load(os.path.join(data_dir, name + ".bin"))
        if name == "L":
            steps = steps[:20]  # cvxopt takes ~0.1 s per step here
        for mode, options in (("robotarium", robotarium), ("default", default)):
            median, worst = solve_all(n, box, umax, steps, options)
            print(f"cvxopt_{mode}/{name} {median:.2f} {worst:.3g}")
    # XL (1000 robots), read where the shared set is; sparse matrices, 3 steps.
    xl = os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "bench", "qp", "XL.bin")
    if os.path.exists(xl):
        n, box, umax, steps = load(xl, dense=False, max_steps=3)
        median, worst = solve_all(n, box, umax, steps, robotarium)
        print(f"cvxopt_robotarium/XL {median:.2f} {worst:.3g}")


if __name__ == "__main__":
    main()

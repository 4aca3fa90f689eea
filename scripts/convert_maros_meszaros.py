#!/usr/bin/env python3
"""Converts Maros–Meszaros problems from .mat files to the plain text read by tests/qp/maros_meszaros.cpp.

A maintainer's tool, run once; its output is committed under tests/qp/data/maros_meszaros/.
Input: the .mat files of github.com/qpsolvers/maros_meszaros_qpbenchmark (data/, Apache-2.0),
made by proxqp_benchmark's sif2mat.m: min ½xᵀPx + qᵀx + r s.t. l ≤ Ax ≤ u, where the last n rows
of A are the identity (the variable bounds) and ±1e20 means infinite.
Needs Debian's python3-scipy:  /usr/bin/python3 scripts/convert_maros_meszaros.py MAT_DIR OUT_DIR NAME...
"""
import os
import sys

import numpy as np
import scipy.io as sio
import scipy.sparse as sp

INF_MARK = 9e19


def fmt(v):
    if np.isposinf(v):
        return "inf"
    if np.isneginf(v):
        return "-inf"
    return repr(float(v))


def open_infinite(v):
    v = v.astype(float).copy()
    v[v > INF_MARK] = np.inf
    v[v < -INF_MARK] = -np.inf
    return v


def convert(mat_path, out_path, name):
    d = sio.loadmat(mat_path)
    n = int(d["n"][0, 0])
    m = int(d["m"][0, 0])
    P = sp.csc_matrix(d["P"].astype(float))
    A = sp.csr_matrix(d["A"].astype(float))
    q = d["q"].flatten().astype(float)
    r = float(d["r"].flatten()[0]) if "r" in d else 0.0
    l = open_infinite(d["l"].flatten())
    u = open_infinite(d["u"].flatten())
    assert A.shape == (m, n) and P.shape == (n, n)
    asym = abs(P - P.T).max() if P.nnz else 0.0
    assert asym <= 1e-12 * max(1.0, abs(P).max()), f"{name}: P is not symmetric ({asym})"
    bounds = A[m - n:, :]
    assert abs(bounds - sp.identity(n, format="csr")).max() == 0.0, f"{name}: last n rows are not I"
    C = sp.coo_matrix(A[: m - n, :])
    H = sp.coo_matrix(sp.tril(P))
    rows = m - n
    with open(out_path, "w") as f:
        f.write(f"# {name}: Maros–Meszaros convex QP test set (I. Maros, Cs. Meszaros, 1999).\n")
        f.write("# Converted by scripts/convert_maros_meszaros.py from data/" + name + ".mat of\n")
        f.write("# github.com/qpsolvers/maros_meszaros_qpbenchmark (Apache-2.0).\n")
        f.write("# min 1/2 x'Hx + g'x + constant  s.t.  l <= Cx <= u,  lb <= x <= ub; l = u is an equality.\n")
        f.write("# Triplets are 0-based 'row col value'; H lists its lower triangle.\n")
        f.write(f"name {name}\nvars {n}\nrows {rows}\nconstant {fmt(r)}\n")
        f.write(f"H {H.nnz}\n")
        for i, j, v in sorted(zip(H.row, H.col, H.data)):
            f.write(f"{i} {j} {fmt(v)}\n")
        f.write("g\n" + "\n".join(fmt(v) for v in q) + "\n")
        f.write(f"C {C.nnz}\n")
        for i, j, v in sorted(zip(C.row, C.col, C.data)):
            f.write(f"{i} {j} {fmt(v)}\n")
        for key, vec in (("l", l[:rows]), ("u", u[:rows]), ("lb", l[rows:]), ("ub", u[rows:])):
            f.write(key + "\n" + "".join(fmt(v) + "\n" for v in vec))
    return n, rows, H.nnz, C.nnz


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    mat_dir, out_dir = sys.argv[1], sys.argv[2]
    for name in sys.argv[3:]:
        n, rows, hnz, cnz = convert(os.path.join(mat_dir, name + ".mat"),
                                    os.path.join(out_dir, name + ".txt"), name)
        print(f"{name}: {n} vars, {rows} rows, nnz(H lower) {hnz}, nnz(C) {cnz}")


if __name__ == "__main__":
    main()

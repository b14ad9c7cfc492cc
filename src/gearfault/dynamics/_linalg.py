"""Small dense LU factorisation with partial pivoting, shared by the compiled time-integration kernels."""

from __future__ import annotations

import numba
import numpy as np


@numba.njit(cache=True)
def lu_factor(a):  # pragma: no cover - compiled
    """In-place LU with partial pivoting; returns the pivot vector."""
    n = a.shape[0]
    piv = np.arange(n)
    for col in range(n):
        p = col
        best = abs(a[col, col])
        for r in range(col + 1, n):
            if abs(a[r, col]) > best:
                best = abs(a[r, col])
                p = r
        if p != col:
            for c in range(n):
                tmp = a[col, c]
                a[col, c] = a[p, c]
                a[p, c] = tmp
            tmp2 = piv[col]
            piv[col] = piv[p]
            piv[p] = tmp2
        inv = 1.0 / a[col, col]
        for r in range(col + 1, n):
            a[r, col] *= inv
            f = a[r, col]
            if f != 0.0:
                for c in range(col + 1, n):
                    a[r, c] -= f * a[col, c]
    return piv


@numba.njit(cache=True)
def lu_solve(lu, piv, b):  # pragma: no cover - compiled
    """Solve with the factors of :func:`lu_factor`; returns x."""
    x = np.empty(b.shape[0])
    lu_solve_into(lu, piv, b, x)
    return x


@numba.njit(cache=True)
def lu_solve_into(lu, piv, b, x):  # pragma: no cover - compiled
    """Solve with the factors of :func:`lu_factor` into ``x`` (no allocation)."""
    n = b.shape[0]
    for i in range(n):
        x[i] = b[piv[i]]
    for i in range(n):
        s = x[i]
        for k in range(i):
            s -= lu[i, k] * x[k]
        x[i] = s
    for i in range(n - 1, -1, -1):
        s = x[i]
        for k in range(i + 1, n):
            s -= lu[i, k] * x[k]
        x[i] = s / lu[i, i]

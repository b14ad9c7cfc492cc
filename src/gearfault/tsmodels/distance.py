"""Piccolo's AR(infinity) distance between time-varying models, frozen in time (thesis eq 5.23, Fig 7.3).

For invertible A(B) x = C(B) w, the pi-weights of Pi(B) = A(B)/C(B) = 1 + sum_j p_j B^j follow

    p_0 = 1,   p_j = a_j - sum_{i=1}^{min(j, nc)} c_i p_{j-i}   (a_j = 0 for j > na),

and d(X, Y) = [sum_{j>=1} (p_j^X - p_j^Y)^2]^(1/2) (Piccolo 1990; the innovation variance plays no part).
Frozen at each normalised time tau, this gives d(tau). For pure AR models p_j = a_j and d is the Euclidean
distance of the zero-padded coefficient vectors. The weights of an MA part decay like rho^j, rho the largest
MA root modulus, so the series is cut at J = na + ceil(ln tol / ln rho) (at most ``max_weights``); an
instant whose MA part is not invertible (rho >= 1) has no distance and is returned as NaN.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import require_int, require_positive
from gearfault.tsmodels.frozen import frozen_poles


@dataclass(frozen=True)
class ARDistance:
    """d(tau) between two models on a common normalised time grid.

    Attributes
    ----------
    tau : ndarray, shape (M,)
        Normalised time (t - 1)/(N - 1) in [0, 1] [-].
    distance : ndarray, shape (M,)
        d(tau) [-] (the coefficients are dimensionless); NaN where either model is frozen-time
        non-invertible.
    n_weights : int
        pi-weights summed (J).
    non_invertible : ndarray of bool, shape (M,)
        True where the MA part of either model has a frozen root on or outside the unit circle.
    regridded : bool
        True if the two models had different lengths and were interpolated onto one grid.
    """

    tau: FloatArray
    distance: FloatArray
    n_weights: int
    non_invertible: np.ndarray
    regridded: bool


def pi_weights(a: FloatArray, c: FloatArray | None, n_weights: int) -> FloatArray:
    """Frozen pi-weights p_1..p_J of A/C at every time, by the recursion of the module docstring.

    Parameters
    ----------
    a : ndarray, shape (na, N)
        AR coefficient trajectories [-]; a 1-D array is one lag over N times.
    c : ndarray, shape (nc, N), or None
        MA coefficient trajectories [-]; None for a pure AR model.
    n_weights : int
        Number J of weights, at least 1.

    Returns
    -------
    ndarray, shape (J, N)
        p_1..p_J at every time [-].

    Raises
    ------
    InputError
        If ``n_weights`` is not an integer >= 1.
    """
    aa = np.atleast_2d(np.asarray(a, dtype=float))
    na, n = aa.shape
    cc = np.zeros((0, n)) if c is None else np.atleast_2d(np.asarray(c, dtype=float))
    nc = cc.shape[0]
    j_max = require_int(n_weights, "n_weights", minimum=1)
    p = np.zeros((j_max + 1, n))
    p[0] = 1.0
    for j in range(1, j_max + 1):
        acc = aa[j - 1].copy() if j <= na else np.zeros(n)
        for i in range(1, min(j, nc) + 1):
            acc -= cc[i - 1] * p[j - i]
        p[j] = acc
    return p[1:]


def _regrid(m: FloatArray, n: int) -> FloatArray:
    src = np.linspace(0.0, 1.0, m.shape[1])
    dst = np.linspace(0.0, 1.0, n)
    return np.vstack([np.interp(dst, src, row) for row in m])


def _parts(model: Any) -> tuple[FloatArray, FloatArray | None]:
    if isinstance(model, tuple):
        a, c = model
        return np.atleast_2d(np.asarray(a, dtype=float)), None if c is None else np.atleast_2d(
            np.asarray(c, dtype=float)
        )
    a = np.atleast_2d(np.asarray(model.a, dtype=float))
    c = getattr(model, "c", None)
    return a, None if c is None else np.atleast_2d(np.asarray(c, dtype=float))


def ar_distance(
    model_a: Any, model_b: Any, *, tol: float = 1e-10, max_weights: int = 2000, regrid: bool = False
) -> ARDistance:
    """Frozen-time AR(infinity) distance d(tau) between two fitted models.

    Parameters
    ----------
    model_a, model_b : FSTARResult, FSTARMAResult or (a, c) tuples
        ``a`` has shape (na, N); ``c`` (nc, N) or None. Orders may differ (zero-padding).
    tol : float
        Truncation: the weights beyond J contribute below ``tol`` relative to the first (J - na =
        ceil(ln tol / ln rho), rho the largest invertible MA root modulus). Pure AR models need J = na.
    max_weights : int
        Cap on J (a cap below na also cuts the AR coefficients).
    regrid : bool
        Allow models of different lengths N, interpolated linearly onto the shorter one's tau grid; without
        it different lengths are an error (they usually mean different angular grids).

    Returns
    -------
    ARDistance
        d(tau) on the common grid, the number of weights summed and where d is undefined.

    Raises
    ------
    InputError
        If ``tol`` is not positive, ``max_weights`` is not an integer >= 1, or the models have different
        lengths and ``regrid`` is False.
    """
    tol_ = require_positive(tol, "tol")
    cap = require_int(max_weights, "max_weights", minimum=1)
    a1, c1 = _parts(model_a)
    a2, c2 = _parts(model_b)
    n1, n2 = a1.shape[1], a2.shape[1]
    regridded = False
    if n1 != n2:
        if not regrid:
            raise InputError(
                f"the models have {n1} and {n2} samples: fitted on different angular grids or records. Average "
                "both on the same grid (samples_per_rev, revolutions), or pass regrid=True to interpolate"
            )
        n = min(n1, n2)
        a1, a2 = _regrid(a1, n), _regrid(a2, n)
        c1 = None if c1 is None else _regrid(c1, n)
        c2 = None if c2 is None else _regrid(c2, n)
        regridded = True
    n = a1.shape[1]
    bad = np.zeros(n, dtype=bool)
    rho = 0.0
    for c in (c1, c2):
        if c is not None and c.shape[0]:
            mod = np.max(np.abs(frozen_poles(c)), axis=1)
            bad |= mod >= 1.0
            if np.any(~bad):
                rho = max(rho, float(np.max(mod[~bad])))
    na = max(a1.shape[0], a2.shape[0])
    if rho > 0:
        j = na + int(math.ceil(math.log(tol_) / math.log(rho)))
    else:
        j = na
    j = min(max(j, na), cap)
    d = np.sqrt(np.sum((pi_weights(a1, c1, j) - pi_weights(a2, c2, j)) ** 2, axis=0))
    d[bad] = np.nan
    return ARDistance(tau=np.linspace(0.0, 1.0, n), distance=d, n_weights=j, non_invertible=bad, regridded=regridded)

"""The FS-TAR order grid over (na, pa) by BIC, fast (REFERENCE-fstar section 5, Algorithm G).

Every model on the grid uses the same estimation sample t = na_max..N-1. The regressor of the largest
model, lag-major, holds every other model's regressor as a column subset: for a fixed pa the columns of
lags 1..na are the *leading* block of the subset I(pa) = {(i, j): j < pa}. So one Gram matrix
G = Phi^T Phi serves the whole grid, and one Cholesky factorisation of G[I, I] (column-equilibrated)
serves every na at that pa, with

    RSS(na) = RSS_top + sum_{j > na pa} z_j^2,   z = L^-1 b[I],

where RSS_top is computed explicitly (the tail sum avoids the cancellation of yy - |z|^2). A pa whose
Cholesky fails, whose Gram block has a condition estimate above 1e15, or whose explicit RSS_top and
normal-equations yy - |z|^2 disagree by more than 1e-6 (relative) falls back to Householder QR (same
tail-sum identity). The last check matters for nearly deterministic signals: at RSS/SSS = 3e-8 the
error of z is amplified 3e7 times, and the Gram path there misplaced BICs by hundreds.

The QR path factorises once for the whole grid (:class:`_GridQR`): one Householder QR of the largest
regressor with its columns in *basis-major* order and y appended, [Phi_bm | y] = Q [[R, z], [0, rho]].
In that order the subset I(pa) is the leading block of na_max pa columns, so R[:k, :k] and z[:k] are that
model's factor and projected data, and its RSS is rho^2 + sum_{j >= k} z_j^2 without any cancellation.
The nested na models at that pa need I(pa) lag-major again; a QR of the small k x (k + 1) matrix
[R[:k, :k] P | z[:k]] re-triangularises it, and the tail sums of its last column give every na. The
large factorisation costs what one fit of the largest model costs, and the per-pa work is O(k^3) with
k <= na_max pa_max instead of O(N' k^2): on the workflow's own 8 192-sample averages, where every pa of
the Gram path falls back, the whole grid costs about one QR of the 8 192 x 600 regressor.
With a time-varying variance (ps > 1) each model's residual series is formed from the same factor and
the variance fitted by IRLS. ``ps="pa"`` ties the variance basis to the AR basis, FS-TAR(na)[pa, pa]: one
functional subspace of size pa for every trajectory, as the thesis's extended model FS-TAR(na)[13, 13] has
(section 7.1.1). A planet that passes the sensor changes the innovations' variance as much as the dynamics,
and a grid with a constant variance cannot see that part of the non-stationarity. The variance fits are
most of a tied grid's cost, so each model's residual series is formed from the lagged signal (na pa N'
operations, not the largest regressor's na_max pa_max N') and its IRLS starts from the neighbouring model's
variance, where a few Newton steps reach the maximum that an OLS start reaches in about twice as many.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import scipy.linalg
import scipy.linalg.blas
import scipy.linalg.lapack

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import require_choice, require_int
from gearfault.tsmodels._common import (
    ar_regressors,
    bic_thesis_printed,
    checked_signal,
    fit_variance,
    gaussian_loglik,
    householder,
)
from gearfault.tsmodels.basis import FAMILIES, Basis
from gearfault.tsmodels.fstar import FSTARResult, fit_fstar

_COND_FALLBACK = 1e15  # reciprocal-condition limit of the equilibrated Gram block
_RSS_AGREEMENT = 1e-6  # relative agreement of the explicit and the normal-equations RSS


@dataclass(frozen=True)
class OrderGrid:
    """The BIC table of an FS-TAR order grid.

    Attributes
    ----------
    na_values : ndarray of int
        The AR orders of the grid, increasing (rows of the tables).
    pa_values : ndarray of int
        The AR basis sizes, increasing (columns of the tables).
    bic : ndarray, shape (len(na_values), len(pa_values))
        BIC = -2 ln L + (na pa + ps) ln N' on the common estimation sample.
    bic_thesis_printed : ndarray, same shape
        Eq 5.19 as printed (E-TS-2), for comparison.
    rss_sss : ndarray, same shape
        RSS/SSS as a ratio [-].
    best_na : int
        AR order at the BIC minimum.
    best_pa : int
        AR basis size at the BIC minimum.
    t0 : int
        The common estimation sample starts here (na_max).
    solver : tuple of str
        "cholesky", "qr" or "lstsq" for each pa.
    model : FSTARResult
        The chosen model refitted by QR on the same sample.
    ps : int
        Size of the chosen model's variance basis (every model's, unless ``ps_tied``).
    family : str
        Family of the AR and variance bases.
    ps_tied : bool
        Each model's variance basis had the size of its AR basis (FS-TAR(na)[pa, pa]).
    """

    na_values: np.ndarray
    pa_values: np.ndarray
    bic: FloatArray
    bic_thesis_printed: FloatArray
    rss_sss: FloatArray
    best_na: int
    best_pa: int
    t0: int
    solver: tuple[str, ...]
    model: FSTARResult
    ps: int
    family: str
    ps_tied: bool = False

    def minimum_on_edges(self) -> tuple[str, ...]:
        """The edges of the grid that its BIC minimum lies on, where a wider grid might move it.

        The lower edge pa = 1 is not one: a stationary AR is a model of its own, not a limit of the grid.

        Returns
        -------
        tuple of str
            ``"na_max"``, ``"na_min"`` and/or ``"pa_max"``; empty when the minimum is inside (or the grid has a
            single value along that axis).
        """
        edges = []
        if self.na_values.size > 1 and self.best_na == int(self.na_values[-1]):
            edges.append("na_max")
        if self.na_values.size > 1 and self.best_na == int(self.na_values[0]):
            edges.append("na_min")
        if self.pa_values.size > 1 and self.best_pa == int(self.pa_values[-1]):
            edges.append("pa_max")
        return tuple(edges)


def _range(values: Sequence[int] | range, name: str) -> np.ndarray:
    v = np.array(sorted({require_int(x, name, minimum=1) for x in values}), dtype=int)
    if v.size == 0:
        raise InputError(f"{name}: empty range")
    return v


def select_fstar_order(
    x: FloatArray,
    *,
    na_range: Sequence[int] | range,
    pa_range: Sequence[int] | range,
    ps: int | str = 1,
    basis: str = "thesis",
    variance: str = "irls",
    method: str = "qr",
    progress: Callable[[int, int], None] | None = None,
    name: str = "signal",
) -> OrderGrid:
    """BIC over the (na, pa) grid with complete bases G_0..G_{pa-1} (thesis section 5.1.2.2, stage I).

    Parameters
    ----------
    x : ndarray, shape (N,)
        The signal, as :func:`~gearfault.tsmodels.fstar.fit_fstar` accepts it (any unit).
    na_range, pa_range : sequences of int
        The AR orders and AR basis sizes to try (deduplicated and sorted). The thesis's grid is na = 2..40
        and pa = 1..15.
    ps : int or "pa"
        Size of the (complete) variance basis of every model; 1 is a constant variance. ``"pa"`` gives each
        model a variance basis of its AR basis size, FS-TAR(na)[pa, pa], and the BIC counts both.
    basis : str
        Family of the AR and variance bases.
    variance : {"irls", "ols"}
        Variance estimation when ps > 1.
    method : {"qr", "gram", "lstsq"}
        One Householder QR for the whole grid (robust; the default), Gram + Cholesky (faster on
        well-conditioned signals, falling back to that QR for each pa it cannot trust), or a naive
        least-squares fit of every model (the reference, a few hundred times slower).
    progress : callable, optional
        Called as progress(done, total) after each pa.
    name : str
        Name of the signal in error messages.

    Returns
    -------
    OrderGrid
        The BIC, BIC-as-printed and RSS/SSS tables over the grid, their minimum, and its model refitted.

    Raises
    ------
    InputError
        If the signal is unusable, a range is empty or holds a value that is not an integer >= 1, ``ps``,
        ``basis`` or ``method`` is invalid, or the largest model has more than half as many parameters as
        the estimation sample has samples.
    """
    a = checked_signal(x, name)
    nas = _range(na_range, "na_range")
    pas = _range(pa_range, "pa_range")
    tied = isinstance(ps, str)
    if tied and ps != "pa":
        raise InputError(f"ps = {ps!r}: give an integer >= 1 (one variance basis for every model) or 'pa' (tied)")
    n_s = int(pas[-1]) if tied else require_int(ps, "ps", minimum=1)
    require_choice(basis, FAMILIES, "basis")
    require_choice(method, ("gram", "qr", "lstsq"), "method")
    na_max, pa_max = int(nas[-1]), int(pas[-1])
    t0 = na_max
    n = a.size
    n_used = n - t0
    if n_used < 2 * (na_max * pa_max + n_s):
        fit_na = (n - 2 * n_s) // (2 * pa_max + 1)  # largest na with n - na >= 2 (na pa_max + ps)
        # largest pa at na_max: na pa + ps <= (n - na) / 2, with ps = pa when tied
        fit_pa = ((n - na_max) // 2) // (na_max + 1) if tied else ((n - na_max) // 2 - n_s) // na_max
        hints = [f"lower na_range to at most {fit_na} at this pa_range"] if fit_na >= 1 else []
        hints += [f"pa_range to at most {fit_pa} at this na_range"] if fit_pa >= 1 else []
        raise InputError(
            f"{name}: the largest grid model FS-TAR({na_max})[{pa_max},{n_s}] (na_range up to {na_max}, pa_range up "
            f"to {pa_max}) has {na_max * pa_max + n_s} parameters, but the {n}-sample record leaves "
            f"{max(n_used, 0)} samples to estimate them; need two per parameter: "
            + ", or ".join([*hints, "use a longer record"])
        )
    scale = float(np.sqrt(np.mean(a**2)))
    xs = a / scale
    g_a = Basis.complete(basis, pa_max).evaluate(n)
    g_s_full = Basis.complete(basis, n_s).evaluate(n)[:, t0:]  # a complete basis: size p is its first p rows
    phi = ar_regressors(xs, na_max, g_a, t0)  # (N', na_max pa_max), Fortran order
    y = xs[t0:]
    sss = float(np.sum(a[t0:] ** 2))
    gram = b = None
    pred = _Prediction(xs, g_a, na_max, t0)
    tri = _GridQR(phi, y, na_max, pa_max, pred) if method == "qr" else None
    if method == "gram":
        gram = scipy.linalg.blas.dsyrk(1.0, phi, trans=1, lower=0)  # upper triangle of Phi^T Phi
        gram = np.triu(gram) + np.triu(gram, 1).T
        b = phi.T @ y
    bic_t = np.full((nas.size, pas.size), np.nan)
    bic_p = np.full_like(bic_t, np.nan)
    rss_t = np.full_like(bic_t, np.nan)
    solvers = []
    log_n = float(np.log(n_used))
    starts: dict[int, FloatArray] = {}  # the last variance fit at each na: where the next one starts
    for jp, pa in enumerate(pas):
        cols = np.array([i * pa_max + j for i in range(na_max) for j in range(pa)])
        found = None
        if method == "lstsq":
            found = _naive(phi, y, cols, nas, pa), None, "lstsq"
        elif method == "gram":
            assert gram is not None and b is not None
            found = _gram(phi, y, cols, nas, pa, gram, b, pred)
        if found is None:  # the QR method, or a pa the Gram path cannot trust: the grid's one factorisation
            tri = tri if tri is not None else _GridQR(phi, y, na_max, pa_max, pred)
            found = tri.rss(nas, pa)
        rss, resid_of, solver = found
        solvers.append(solver)
        n_sj = int(pa) if tied else n_s
        g_s = g_s_full[:n_sj]
        for jn, na in enumerate(nas):
            k = int(na) * int(pa)
            c2 = scale**2  # back to the data's units: e scales by scale, sigma^2 by scale^2
            if n_sj == 1:
                s2 = rss[jn] * c2 / n_used
                ll = -0.5 * n_used * (np.log(2 * np.pi * s2) + 1.0)
                printed = n_used * np.log(s2) + n_used / s2 + k * log_n  # sum e^2 / s2^2 = N' / s2
            else:
                e = resid_of(jn) if resid_of is not None else _naive_resid(phi, y, cols[:k])
                # IRLS starts from the neighbouring model's variance (na - 1 at this pa, else na at pa - 1 padded
                # with a zero coefficient, the same variance): a few Newton steps instead of an OLS fit and ten
                # (the maximum is the same; the comparison with one fit per model holds the BIC to 1e-7)
                prev = starts.get(int(nas[jn - 1])) if jn > 0 else None  # this pa's, fitted just before
                prev = starts.get(int(na)) if prev is None else prev  # the previous pa's at this na
                start = None if prev is None else np.pad(prev, (0, n_sj - prev.size))
                vf = fit_variance(e**2, g_s, method=variance, name=name, start=start)
                starts[int(na)] = vf.s
                sig = g_s.T @ vf.s
                ll = gaussian_loglik(e * scale, sig * c2)
                printed = bic_thesis_printed(e * scale, sig * c2, k, n_used)
            bic_t[jn, jp] = -2.0 * ll + (k + n_sj) * log_n
            bic_p[jn, jp] = printed
            rss_t[jn, jp] = rss[jn] * c2 / sss
        if progress is not None:
            progress(jp + 1, pas.size)
    jn, jp = np.unravel_index(int(np.nanargmin(bic_t)), bic_t.shape)
    best_na, best_pa = int(nas[jn]), int(pas[jp])
    best_ps = best_pa if tied else n_s
    model = fit_fstar(a, na=best_na, pa=best_pa, ps=best_ps, basis=basis, t0=t0, variance=variance, name=name)
    return OrderGrid(
        na_values=nas,
        pa_values=pas,
        bic=bic_t,
        bic_thesis_printed=bic_p,
        rss_sss=rss_t,
        best_na=best_na,
        best_pa=best_pa,
        t0=t0,
        solver=tuple(solvers),
        model=model,
        ps=best_ps,
        family=basis,
        ps_tied=tied,
    )


def _gram(
    phi: FloatArray,
    y: FloatArray,
    cols: np.ndarray,
    nas: np.ndarray,
    pa: int,
    gram: FloatArray,
    b: FloatArray,
    pred: Callable[[FloatArray, int], FloatArray] | None = None,
) -> tuple[FloatArray, Callable[[int], FloatArray], str] | None:
    """RSS for every na at one pa from the Gram matrix, and model jn's residual series; None if untrustworthy.
    ``pred(theta, pa)`` is Phi theta (default: the product with ``phi``, a single-pa grid's)."""
    if pred is None:

        def pred(theta: FloatArray, pa: int) -> FloatArray:
            full = np.zeros(phi.shape[1])
            full[cols[: theta.size]] = theta
            return phi @ full

    g = gram[np.ix_(cols, cols)]
    d = 1.0 / np.sqrt(np.diag(g))
    ge = g * d[:, None] * d[None, :]
    try:
        chol = scipy.linalg.cholesky(ge, lower=True, check_finite=False)
        # LAPACK's reciprocal condition estimate of the equilibrated Gram matrix (O(k^2) from the factor)
        rcond, info = scipy.linalg.lapack.dpocon(chol, np.linalg.norm(ge, 1), uplo="L")
        if info != 0 or rcond < 1.0 / _COND_FALLBACK:
            return None
    except np.linalg.LinAlgError:
        return None
    z = scipy.linalg.solve_triangular(chol, d * b[cols], lower=True, check_finite=False)

    def resid(k: int) -> FloatArray:
        theta = d[:k] * scipy.linalg.solve_triangular(chol[:k, :k].T, z[:k], lower=False, check_finite=False)
        return y - pred(theta, pa)

    rss_top = float(np.sum(resid(cols.size) ** 2))
    # a posteriori check: the explicit RSS of the largest model against the normal-equations value
    # yy - |z|^2; they part when the squared condition number has eaten the digits the RSS needs
    # (a small RSS/SSS amplifies the error in z by SSS/RSS)
    if abs(rss_top - (float(y @ y) - float(z @ z))) > _RSS_AGREEMENT * rss_top:
        return None
    return _nested(rss_top, z, nas, pa, resid, "cholesky")


def _nested(
    rss_top: float, z: FloatArray, nas: np.ndarray, pa: int, resid: Callable[[int], FloatArray], solver: str
) -> tuple[FloatArray, Callable[[int], FloatArray], str]:
    """RSS(na) = RSS_top + sum_{j >= na pa} z_j^2 for nested models whose columns lead z's order."""
    tail = np.concatenate([np.cumsum((z**2)[::-1])[::-1], [0.0]])  # tail[k] = sum_{j >= k} z_j^2
    rss = np.array([rss_top + tail[int(na) * pa] for na in nas])

    def resid_of(jn: int) -> FloatArray:
        return resid(int(nas[jn]) * pa)

    return rss, resid_of, solver


def _product(phi: FloatArray, pa_max: int) -> Callable[[FloatArray, int], FloatArray]:
    """Phi theta with the lag-major regressor itself, for a lag-major theta of I(pa)."""

    def product(theta: FloatArray, pa: int) -> FloatArray:
        full = np.zeros(phi.shape[1])
        na = theta.size // pa
        full.reshape(-1, pa_max)[:na, :pa] = theta.reshape(na, pa)
        return phi @ full

    return product


class _Prediction:
    """Phi theta of a grid model without its regressor: for the lag-major theta of FS-TAR(na)[pa],

        (Phi theta)[t] = -sum_j g_j[t] sum_i theta_ij x[t - i],

    one (N' x na) (na x pa) product with the lagged signal, na pa N' multiply-adds. The grid's regressor
    product costs na_max pa_max N' whatever the model, which made the residual series of the small models as
    dear as the largest one's."""

    def __init__(self, x: FloatArray, g: FloatArray, na_max: int, t0: int) -> None:
        n = x.size
        self.lags = np.stack([x[t0 - i : n - i] for i in range(1, na_max + 1)], axis=1)  # (N', na_max)
        self.gt = np.ascontiguousarray(g[:, t0:].T)  # (N', pa_max)

    def __call__(self, theta: FloatArray, pa: int) -> FloatArray:
        """Phi theta for ``theta`` of length na pa, lag-major (the leading na pa columns of I(pa))."""
        na = theta.size // pa
        return -np.einsum("tj,tj->t", self.lags[:, :na] @ theta.reshape(na, pa), self.gt[:, :pa])


class _GridQR:
    """One Householder QR of the grid's largest regressor, basis-major, with y appended (module docstring)."""

    def __init__(
        self,
        phi: FloatArray,
        y: FloatArray,
        na_max: int,
        pa_max: int,
        pred: Callable[[FloatArray, int], FloatArray] | None = None,
    ) -> None:
        k_all = na_max * pa_max
        self.y, self.na_max, self.pa_max = y, na_max, pa_max
        self.pred = pred if pred is not None else _product(phi, pa_max)
        self.scale = np.sqrt(np.einsum("ij,ij->j", phi, phi))  # per lag-major column
        bm = np.array([i * pa_max + j for j in range(pa_max) for i in range(na_max)])  # basis-major order
        aug = np.empty((phi.shape[0], k_all + 1), order="F")
        aug[:, :k_all] = phi[:, bm] / self.scale[bm]
        aug[:, k_all] = y
        qr = householder(aug, "order grid")[0]
        r = np.triu(qr[: k_all + 1, : k_all + 1])
        del qr, aug
        self.r, self.z, self.rho2 = r[:k_all, :k_all], r[:k_all, k_all], float(r[k_all, k_all] ** 2)
        self.tail = np.concatenate([np.cumsum((self.z**2)[::-1])[::-1], [0.0]])

    def rss(self, nas: np.ndarray, pa: int) -> tuple[FloatArray, Callable[[int], FloatArray], str]:
        """RSS for every na at one pa, and a function giving model jn's residual series."""
        na_max, pa_max, k = self.na_max, self.pa_max, self.na_max * pa
        perm = np.array([j * na_max + i for i in range(na_max) for j in range(pa)])  # I(pa) lag-major, bm positions
        small = np.empty((k, k + 1), order="F")
        small[:, :k] = self.r[:k, :k][:, perm]
        small[:, k] = self.z[:k]
        r2 = scipy.linalg.qr(small, mode="r", overwrite_a=True, check_finite=False)[0]
        r2, z2 = np.triu(r2[:, :k]), r2[:, k]
        cols = np.array([i * pa_max + j for i in range(na_max) for j in range(pa)])  # lag-major columns of phi

        def resid(kk: int) -> FloatArray:
            theta = scipy.linalg.solve_triangular(r2[:kk, :kk], z2[:kk], check_finite=False)
            return self.y - self.pred(theta / self.scale[cols[:kk]], pa)

        return _nested(self.rho2 + float(self.tail[k]), z2, nas, pa, resid, "qr")


def _naive(phi: FloatArray, y: FloatArray, cols: np.ndarray, nas: np.ndarray, pa: int) -> FloatArray:
    return np.array([float(np.sum(_naive_resid(phi, y, cols[: int(na) * pa]) ** 2)) for na in nas])


def _naive_resid(phi: FloatArray, y: FloatArray, cols: np.ndarray) -> FloatArray:
    """One SVD least-squares fit (LAPACK gelsd) of the column-equilibrated model, no singular value cut off above
    machine precision: numpy's default cut-off (eps max(M, N)) drops directions of the workflow's averages, whose
    largest models reach condition numbers of 1e14, and moves their RSS by 0.3 %."""
    sub = phi[:, cols]
    scale = np.sqrt(np.einsum("ij,ij->j", sub, sub))
    theta = scipy.linalg.lstsq(sub / scale, y, cond=np.finfo(float).eps, lapack_driver="gelsd", check_finite=False)[0]
    return y - sub @ (theta / scale)

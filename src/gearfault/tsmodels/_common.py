"""Shared pieces of the FS-TAR/FS-TARMA estimators: checks, regressors, the variance fit, likelihood."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg
import scipy.linalg.blas
import scipy.linalg.lapack

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import require_choice

#: Above this condition number of the column-scaled regressor the least-squares problem is refused: QR keeps
#: the residuals accurate, but theta's forward error, up to cond x eps, would pass 2 %.
MAX_CONDITION = 1e14
#: RMS range of a signal the estimators accept: squares, variances and Gram matrices stay normal floats.
MIN_RMS, MAX_RMS = 1e-150, 1e150


def checked_signal(x: FloatArray, name: str = "signal") -> FloatArray:
    """A finite, non-constant 1-D float array, or an :class:`InputError` that says what is wrong."""
    a = np.asarray(x, dtype=float)
    if a.ndim != 1:
        raise InputError(f"{name}: shape {a.shape}; need a 1-D signal")
    if a.size < 8:
        raise InputError(f"{name}: {a.size} samples; an FS-TAR model needs far more (at least 8, typically thousands)")
    bad = int(np.sum(~np.isfinite(a)))
    if bad:
        raise InputError(f"{name}: {bad} NaN or Inf samples (first at index {int(np.flatnonzero(~np.isfinite(a))[0])})")
    if np.ptp(a) == 0:
        raise InputError(f"{name}: the signal is constant ({a[0]:g}); there is nothing to model")
    peak = float(np.max(np.abs(a)))
    rms = peak * float(np.sqrt(np.mean((a / peak) ** 2)))  # no under- or overflow in the squares
    if not (MIN_RMS <= rms <= MAX_RMS):
        raise InputError(
            f"{name}: the signal's RMS is {rms:.3g}; its power (RMS^2) under- or overflows in the least squares: "
            f"rescale it into [{MIN_RMS:.0e}, {MAX_RMS:.0e}] (e.g. express it in SI units)"
        )
    return a


def require_samples(n_used: int, n_params: int, name: str, what: str) -> None:
    """At least two samples per parameter in the estimation sample."""
    if n_used < 2 * n_params:
        raise InputError(
            f"{name}: {what} has {n_params} parameters but the estimation sample holds {n_used} samples; "
            f"need at least {2 * n_params} (two per parameter): use a longer record or a smaller model"
        )


def ar_regressors(
    x: FloatArray, na: int, g: FloatArray, t0: int, column_major: bool = True, extra_columns: int = 0
) -> FloatArray:
    """Lag-major FS-TAR regressor: row t (t = t0..N-1) is [-x[t-1] g[:, t], ..., -x[t-na] g[:, t]].

    ``g`` has shape (p, N): the basis at the current time t (not t - i), as in the Fassois-school code.
    ``extra_columns`` more columns are left unset at the end (for y, say).
    """
    n = x.size
    p = g.shape[0]
    gt = g[:, t0:].T  # (N', p)
    phi = np.empty((n - t0, na * p + extra_columns), order="F" if column_major else "C")
    for i in range(1, na + 1):
        phi[:, (i - 1) * p : i * p] = -x[t0 - i : n - i, None] * gt
    return phi


#: Above this condition number of the equilibrated regressor the normal equations lose more than ~6
#: digits (the Gram matrix squares it); solver="normal" then falls back to QR.
NORMAL_MAX_CONDITION = 1e5
SOLVERS = ("qr", "normal")


def solve_ls(phi: FloatArray, y: FloatArray, name: str, solver: str = "qr") -> tuple[FloatArray, float]:
    """Least squares on the column-equilibrated regressor; returns (theta, condition number of phi).

    ``solver="qr"`` is Householder QR (the reference). ``"normal"`` forms the Gram matrix once (BLAS
    ``syrk``, about a quarter of QR's work for N >> columns) and solves it by Cholesky; it is used only
    while the regressor's condition number (from the Cholesky factor) is below
    :data:`NORMAL_MAX_CONDITION`, else QR runs, so the answer keeps at least ~6 correct digits.
    """
    require_choice(solver, SOLVERS, "solver")
    scale = np.sqrt(np.einsum("ij,ij->j", phi, phi))
    if np.any(scale == 0):
        raise InputError(
            f"{name}: the regressor has an all-zero column (a lag or basis function without signal); "
            "the model is singular: lower na or pa"
        )
    if solver == "normal":
        ps = phi / scale
        gram = scipy.linalg.blas.dsyrk(1.0, ps, trans=1, lower=0)
        try:
            c = scipy.linalg.cholesky(gram, lower=False, check_finite=False)
        except np.linalg.LinAlgError:
            c = None
        if c is not None:
            dc = np.abs(np.diag(c))
            cond = float(np.linalg.cond(c)) if dc.min() > 0 else np.inf
            if np.isfinite(cond) and cond <= NORMAL_MAX_CONDITION:
                theta = scipy.linalg.cho_solve((c, False), ps.T @ y, check_finite=False) / scale
                return theta, cond
    k = phi.shape[1]
    aug = np.empty((phi.shape[0], k + 1), order="F")  # [phi / scale | y]: its R holds Q^T y, no Q is formed
    np.divide(phi, scale, out=aug[:, :k])
    aug[:, k] = y
    return _qr_solve(aug, scale, name)


def householder(a: FloatArray, name: str) -> tuple[FloatArray, FloatArray]:
    """LAPACK dgeqrf of a Fortran-ordered array, in place: (its R in the upper triangle and the reflectors below,
    the reflectors' tau). No Q is formed: with y appended as the last column, R's last column is Q^T y."""
    lwork = int(scipy.linalg.lapack.dgeqrf_lwork(*a.shape)[0])
    qr, tau, _, info = scipy.linalg.lapack.dgeqrf(a, lwork=max(lwork, 1), overwrite_a=True)
    if info != 0:
        raise InputError(f"{name}: the QR factorisation failed (LAPACK dgeqrf info = {info})")
    return qr, tau


def _qr_solve(aug: FloatArray, scale: FloatArray, name: str) -> tuple[FloatArray, float]:
    """theta of min |y - phi theta| from [phi / scale | y] (Fortran order, overwritten) by one Householder QR."""
    k = aug.shape[1] - 1
    qr = householder(aug, name)[0]
    r, z = np.triu(qr[:k, :k]), qr[:k, k].copy()
    del qr
    d = np.abs(np.diag(r))
    cond = float(np.linalg.cond(r)) if d.min() > 0 else np.inf
    if not np.isfinite(cond) or cond > MAX_CONDITION:
        raise InputError(
            f"{name}: the regressor matrix is singular to working precision (condition number {cond:.3g} > "
            f"{MAX_CONDITION:.0e} after column scaling): lower na or pa, or check the signal"
        )
    theta = scipy.linalg.solve_triangular(r, z, check_finite=False) / scale
    return theta, cond


def solve_ls_consuming(aug: FloatArray, name: str) -> tuple[FloatArray, float]:
    """:func:`solve_ls` by QR on [phi | y] given as one Fortran-ordered array, which it overwrites.

    For the largest regressors (a 196 608-sample record of order 40): the only copy of the regressor in memory
    is the caller's, where :func:`solve_ls` makes a second.
    """
    k = aug.shape[1] - 1
    phi = aug[:, :k]
    scale = np.sqrt(np.einsum("ij,ij->j", phi, phi))
    if np.any(scale == 0):
        raise InputError(
            f"{name}: the regressor has an all-zero column (a lag or basis function without signal); "
            "the model is singular: lower na or pa"
        )
    np.divide(phi, scale, out=phi)
    return _qr_solve(aug, scale, name)


@dataclass(frozen=True)
class VarianceFit:
    """Innovations-variance coefficients s with sigma2[t] = g_s[t]^T s > 0."""

    s: FloatArray
    n_iter: int
    converged: bool
    method: str


def fit_variance(
    e2: FloatArray,
    gs: FloatArray,
    *,
    method: str = "irls",
    max_iter: int = 100,
    tol: float = 1e-9,
    name: str = "model",
    positive_on: FloatArray | None = None,
    start: FloatArray | None = None,
) -> VarianceFit:
    """Variance coefficients from squared residuals (REFERENCE-fstar A2).

    ``ols``: s0 = argmin sum (e2 - g^T s)^2 (unbiased, since E e^2 = sigma^2). ``irls``: then maximum
    likelihood. Each step is Newton's, on the observed information, where that is positive definite, and
    otherwise Fisher scoring's (weighted least squares of e2 on the basis with weights 1/sigma^4 at the
    current s: the IRLS step); it is halved until sigma^2 stays positive at every sample and the likelihood
    does not fall. Both converge to the same maximum; Fisher scoring alone creeps there linearly (about 90
    steps for a 13-function variance basis on a gear average), Newton's steps reach it in about 5. Where
    that maximum would put sigma^2 <= 0 off the estimation sample (``positive_on``), the steps stop at the
    first boundary point they meet, which is not a maximum and depends on the start: the fit then reports
    ``converged=False``.

    Parameters
    ----------
    e2 : ndarray, shape (N',)
        Squared residuals over the estimation sample.
    gs : ndarray, shape (p_s, N')
        Variance basis over the same sample.
    positive_on : ndarray, shape (p_s, N), optional
        The variance basis over the whole record, where sigma^2 must stay positive too (the model's
        trajectory covers the samples before the estimation sample); default ``gs``.
    start : ndarray, shape (p_s,), optional
        Where IRLS starts (for instance a neighbouring model's coefficients), used when sigma^2 is positive
        there; otherwise, and by default, it starts from the OLS fit. The maximum it converges to is the same.
    """
    if method not in ("ols", "irls"):
        raise InputError(f"variance method = {method!r}: must be 'ols' or 'irls'")
    chk = gs if positive_on is None else positive_on
    if method == "irls" and start is not None and start.shape == (gs.shape[0],) and np.min(chk.T @ start) > 0:
        s = np.asarray(start, dtype=float)
    else:
        s, *_ = np.linalg.lstsq(gs.T, e2, rcond=None)
    sig = chk.T @ s
    if np.min(sig) <= 0:
        if method == "ols":
            raise InputError(
                f"{name}: the OLS variance fit goes non-positive (min sigma^2 = {np.min(sig):.3g}); use "
                "variance='irls', fewer variance functions, or a basis with the constant G_0"
            )
        const = _constant_start(gs, float(np.mean(e2)))
        if const is None:
            raise InputError(
                f"{name}: the variance fit goes non-positive (min sigma^2 = {np.min(sig):.3g}) and the variance "
                "basis has no constant function to restart from: include index 0"
            )
        s = const
    if method == "ols":
        return VarianceFit(s=s, n_iter=0, converged=True, method="ols")
    floor = 1e-12 * float(np.mean(e2))
    sig = gs.T @ s
    ll = _loglik(e2, sig)
    work = np.empty_like(gs)
    for it in range(1, max_iter + 1):
        w = 1.0 / sig**2
        grad = gs @ (w * (e2 - sig))  # twice the score
        np.multiply(gs, w * (2.0 * e2 / sig - 1.0), out=work)
        observed = work @ gs.T  # twice the observed information
        try:
            step = scipy.linalg.cho_solve(
                scipy.linalg.cho_factor(observed, check_finite=False), grad, check_finite=False
            )
        except np.linalg.LinAlgError:
            fisher = np.multiply(gs, w, out=work) @ gs.T  # twice the expected information
            try:
                step = np.linalg.solve(fisher, grad)
            except np.linalg.LinAlgError:
                step = np.linalg.lstsq(fisher, grad, rcond=None)[0]
        outside = False  # the step was cut because sigma^2 went non-positive off the estimation sample
        for _ in range(60):
            cand = s + step
            sc = gs.T @ cand
            if np.min(sc) > floor:
                if chk is not gs and np.min(chk.T @ cand) <= floor:
                    outside = True
                else:
                    ll_c = _loglik(e2, sc)
                    if ll_c >= ll - 1e-9 * abs(ll):
                        break
            step = step / 2
        else:
            return VarianceFit(s=s, n_iter=it, converged=False, method="irls")
        s, ll, sig = cand, ll_c, sc
        if np.max(np.abs(step)) <= tol * max(np.max(np.abs(s)), 1e-300):
            # a step cut to nothing by positivity where the likelihood does not reach (t < t0) is the boundary, not
            # a maximum: the halving stops at the first boundary point it meets, which depends on the start
            return VarianceFit(s=s, n_iter=it, converged=not outside, method="irls")
    return VarianceFit(s=s, n_iter=max_iter, converged=False, method="irls")


def _constant_start(gs: FloatArray, level: float) -> FloatArray | None:
    const = np.flatnonzero(np.all(np.isclose(gs, gs[:, :1]), axis=1) & (np.abs(gs[:, 0]) > 0))
    if const.size == 0:
        return None
    s = np.zeros(gs.shape[0])
    s[const[0]] = level / gs[const[0], 0]
    return s


def _loglik(e2: FloatArray, sig: FloatArray) -> float:
    return float(-0.5 * np.sum(np.log(2 * np.pi) + np.log(sig) + e2 / sig))


def gaussian_loglik(e: FloatArray, sigma2: FloatArray) -> float:
    """ln L = -1/2 sum [ln 2 pi + ln sigma^2[t] + e^2[t]/sigma^2[t]] over the estimation sample."""
    return _loglik(np.asarray(e) ** 2, np.asarray(sigma2))


def bic(loglik: float, n_params: int, n_used: int) -> float:
    """BIC = -2 ln L + dim(theta) ln N' (erratum E-TS-2: dim counts every parameter, N' the used samples)."""
    return -2.0 * loglik + n_params * float(np.log(n_used))


def bic_thesis_printed(e: FloatArray, sigma2: FloatArray, n_ar_params: int, n_used: int) -> float:
    """Eq 5.19 as printed: sum [ln sigma^2 + e^2/sigma^4] + dim(a) ln N (E-TS-2; not scale invariant)."""
    e = np.asarray(e)
    sigma2 = np.asarray(sigma2)
    return float(np.sum(np.log(sigma2) + e**2 / sigma2**2) + n_ar_params * np.log(n_used))

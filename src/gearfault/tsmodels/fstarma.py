"""FS-TARMA by two-stage least squares (REFERENCE-fstar A6), and TAR/TARMA simulation.

x[t] + sum_{i=1}^{na} a_i[t] x[t-i] = w[t] + sum_{i=1}^{nc} c_i[t] w[t-i],  w[t] ~ N(0, sigma^2[t]).

1. A long FS-TAR(n_long) on a basis containing the AR and MA bases gives residuals e_hat.
2. Linear regression of x[t] on [-x[t-i] g_a[t], e_hat[t-i] g_c[t]] gives the AR and MA projections.
3. The true prediction errors are recomputed recursively, e[t] = x[t] + sum a_i x[t-i] - sum c_i e[t-i],
   and the variance and BIC come from them; frozen-time invertibility (roots of z^nc + c_1 z^(nc-1) + ...
   inside the unit circle) is checked at every t.
4. Optionally, pseudo-linear refinement: stage 2 again with the recursive errors, ``n_refine`` times.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import require_int
from gearfault.tsmodels._common import (
    ar_regressors,
    bic,
    checked_signal,
    fit_variance,
    gaussian_loglik,
    require_samples,
    solve_ls,
)
from gearfault.tsmodels.basis import Basis
from gearfault.tsmodels.frozen import FrozenTimeAnalysis, frozen_unstable
from gearfault.tsmodels.fstar import fit_fstar


@dataclass(frozen=True)
class FSTARMAResult(FrozenTimeAnalysis):
    """An FS-TARMA(na, nc)[pa, pc, ps] model.

    Attributes
    ----------
    a : ndarray, shape (na, N)
        AR trajectories a_i[t] [-].
    c : ndarray, shape (nc, N)
        MA trajectories c_i[t] [-].
    sigma2 : ndarray, shape (N,)
        Innovations variance trajectory [(signal unit)^2].
    theta_a : ndarray, shape (na, pa)
        AR projections on ``ar_basis`` [-], lag-major.
    theta_c : ndarray, shape (nc, pc)
        MA projections on ``ma_basis`` [-], lag-major.
    s : ndarray, shape (ps,)
        Variance projections on ``var_basis`` [(signal unit)^2].
    residuals : ndarray, shape (N,)
        Recursive prediction errors [signal unit] (NaN before t0).
    t0 : int
        Start of the estimation sample, n_long + nc.
    rss_sss : float
        RSS/SSS of the recursive errors from t0 on, a ratio [-].
    log_likelihood : float
        Gaussian ln L of those errors under ``sigma2``.
    bic : float
        -2 ln L + n_params ln N', N' = N - t0.
    n_params : int
        na pa + nc pc + ps.
    invertible : bool
        Frozen-time MA invertibility at every t.
    non_invertible_fraction : float
        Share of the times t at which the frozen MA polynomial is not invertible [-].
    n_long : int
        Order of the stage-1 long FS-TAR.
    ar_basis : Basis
        Complete basis of pa functions for ``a``.
    ma_basis : Basis
        Complete basis of pc functions for ``c``.
    var_basis : Basis
        Complete basis of ps functions for ``sigma2``.
    condition_number : float
        Of the column-scaled stage-2 regressor (of the last pass when refined).
    """

    a: FloatArray
    c: FloatArray
    sigma2: FloatArray
    theta_a: FloatArray
    theta_c: FloatArray
    s: FloatArray
    residuals: FloatArray
    t0: int
    rss_sss: float
    log_likelihood: float
    bic: float
    n_params: int
    invertible: bool
    non_invertible_fraction: float
    n_long: int
    ar_basis: Basis
    ma_basis: Basis
    var_basis: Basis
    condition_number: float

    @property
    def structure(self) -> str:
        """The structure, e.g. ``"FS-TARMA(2,1)[3,2,1]"``."""
        return (
            f"FS-TARMA({self.a.shape[0]},{self.c.shape[0]})"
            f"[{self.ar_basis.size},{self.ma_basis.size},{self.var_basis.size}]"
        )


def _recursive_errors(x: FloatArray, a: FloatArray, c: FloatArray, t0: int) -> FloatArray:
    na, nc = a.shape[0], c.shape[0]
    e = np.zeros(x.size)
    for t in range(t0, x.size):
        acc = x[t]
        for i in range(1, na + 1):
            acc += a[i - 1, t] * x[t - i]
        for i in range(1, nc + 1):
            acc -= c[i - 1, t] * e[t - i]
        e[t] = acc
    return e


def fit_fstarma(
    x: FloatArray,
    *,
    na: int,
    nc: int,
    pa: int,
    pc: int,
    ps: int = 1,
    basis: str = "thesis",
    n_long: int | None = None,
    n_refine: int = 0,
    variance: str = "irls",
    name: str = "signal",
) -> FSTARMAResult:
    """Fit FS-TARMA(na, nc)[pa, pc, ps] by 2SLS (optionally refined pseudo-linearly).

    The steps are those of the module docstring; the three bases are complete ones of one family.

    Parameters
    ----------
    x : ndarray, shape (N,)
        The signal, as :func:`~gearfault.tsmodels.fstar.fit_fstar` accepts it (any unit).
    na, nc : int
        AR and MA orders, at least 1 each.
    pa, pc, ps : int
        Sizes of the AR, MA and variance bases (ps default 1, a constant variance).
    basis : str
        Family of the three bases (default "thesis").
    n_long : int, optional
        Order of the stage-1 long FS-TAR (on a complete basis of max(pa, pc) functions); at least na + nc,
        default 2 (na + nc).
    n_refine : int
        Pseudo-linear refinement passes (default 0).
    variance : {"irls", "ols"}
        Estimation of the final variance trajectory (the stage-1 model uses OLS).
    name : str
        Name of the signal in error messages.

    Returns
    -------
    FSTARMAResult
        The fitted model, with its frozen-time invertibility.

    Raises
    ------
    InputError
        If the signal is unusable, an order, size, ``n_long`` or ``n_refine`` is invalid, the sample from
        t0 = n_long + nc on holds fewer than two samples per parameter, a regressor is singular, or the
        variance fit fails.
    """
    xa = checked_signal(x, name)
    n_a = require_int(na, "na", minimum=1)
    n_c = require_int(nc, "nc", minimum=1)
    ar_b, ma_b, var_b = Basis.complete(basis, pa), Basis.complete(basis, pc), Basis.complete(basis, ps)
    nl = 2 * (n_a + n_c) if n_long is None else require_int(n_long, "n_long", minimum=n_a + n_c)
    refine = require_int(n_refine, "n_refine", minimum=0)
    n = xa.size
    t0 = nl + n_c
    k = n_a * pa + n_c * pc
    require_samples(n - t0, k + ps, name, f"FS-TARMA({n_a},{n_c})[{pa},{pc},{ps}]")
    scale = float(np.sqrt(np.mean(xa**2)))
    xs = xa / scale
    long = fit_fstar(xs, na=nl, pa=max(pa, pc), basis=basis, variance="ols", name=f"{name} (stage-1 long FS-TAR)")
    e_hat = np.nan_to_num(long.residuals)  # zero before the long model's sample
    g_a, g_c, g_s = ar_b.evaluate(n), ma_b.evaluate(n), var_b.evaluate(n)
    y = xs[t0:]
    phi_a = ar_regressors(xs, n_a, g_a, t0)
    cond = np.nan
    for _ in range(refine + 1):
        phi_c = -ar_regressors(e_hat, n_c, g_c, t0)  # +e[t-i] g_c[t]
        theta, cond = solve_ls(np.hstack([phi_a, phi_c]), y, name)
        th_a = theta[: n_a * pa].reshape(n_a, pa)
        th_c = theta[n_a * pa :].reshape(n_c, pc)
        a_tr, c_tr = th_a @ g_a, th_c @ g_c
        e_hat = _recursive_errors(xs, a_tr, c_tr, t0)
    e = e_hat[t0:]
    vf = fit_variance(e**2, g_s[:, t0:], method=variance, name=name, positive_on=g_s)
    sigma2 = g_s.T @ vf.s * scale**2
    ll = gaussian_loglik(e * scale, sigma2[t0:])
    bad = frozen_unstable(c_tr)
    resid = np.full(n, np.nan)
    resid[t0:] = e * scale
    return FSTARMAResult(
        a=a_tr,
        c=c_tr,
        sigma2=sigma2,
        theta_a=th_a,
        theta_c=th_c,
        s=vf.s * scale**2,
        residuals=resid,
        t0=t0,
        rss_sss=float(np.sum(e**2) / np.sum(xs[t0:] ** 2)),
        log_likelihood=ll,
        bic=bic(ll, k + ps, n - t0),
        n_params=k + ps,
        invertible=not bool(np.any(bad)),
        non_invertible_fraction=float(np.mean(bad)),
        n_long=nl,
        ar_basis=ar_b,
        ma_basis=ma_b,
        var_basis=var_b,
        condition_number=float(cond),
    )


def simulate_tarma(
    a: FloatArray,
    sigma2: FloatArray,
    *,
    rng: np.random.Generator,
    c: FloatArray | None = None,
) -> FloatArray:
    """A TAR or TARMA realisation with given coefficient and variance trajectories.

    The process starts from rest (x = w = 0 before t = 0); discard a burn-in if the start matters.

    Parameters
    ----------
    a : ndarray, shape (na, N)
        AR trajectories [-] (a 1-D array is one lag).
    sigma2 : ndarray, shape (N,)
        Innovations variance, positive at every sample [(signal unit)^2].
    rng : numpy.random.Generator
        Source of the Gaussian innovations.
    c : ndarray, shape (nc, N), optional
        MA trajectories [-]; None for a TAR process.

    Returns
    -------
    ndarray, shape (N,)
        The realisation x[t] [signal unit].

    Raises
    ------
    InputError
        If ``rng`` is not a Generator, ``a`` or ``c`` does not have N samples, or ``sigma2`` is not positive.
    """
    if not isinstance(rng, np.random.Generator):
        raise InputError(f"rng = {rng!r}: pass a numpy.random.Generator (numpy.random.default_rng(seed))")
    aa = np.atleast_2d(np.asarray(a, dtype=float))
    s2 = np.asarray(sigma2, dtype=float)
    n = s2.size
    if aa.shape[1] != n:
        raise InputError(f"a has {aa.shape[1]} samples and sigma2 {n}; they must match")
    if np.any(s2 <= 0):
        raise InputError("sigma2 must be positive at every sample")
    cc = np.zeros((0, n)) if c is None else np.atleast_2d(np.asarray(c, dtype=float))
    if cc.shape[1] != n:
        raise InputError(f"c has {cc.shape[1]} samples and sigma2 {n}; they must match")
    w = rng.standard_normal(n) * np.sqrt(s2)
    x = np.zeros(n)
    na, nc = aa.shape[0], cc.shape[0]
    for t in range(n):
        acc = w[t]
        for i in range(1, min(na, t) + 1):
            acc -= aa[i - 1, t] * x[t - i]
        for i in range(1, min(nc, t) + 1):
            acc += cc[i - 1, t] * w[t - i]
        x[t] = acc
    return x

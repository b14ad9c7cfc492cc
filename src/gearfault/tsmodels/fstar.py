"""FS-TAR estimation: x[t] + sum_i a_i[t] x[t-i] = w[t], w[t] ~ N(0, sigma^2[t]).

Convention (stated once; erratum E-TS-8): the AR polynomial is on the left-hand side, so statsmodels'
``AutoReg`` parameters are the negatives of ``a``. The coefficients are functional series

    a_i[t] = sum_j theta[i, j] G_{b_a(j)}[t],   sigma^2[t] = sum_j s_j G_{b_s(j)}[t],

over a :class:`~gearfault.tsmodels.basis.Basis` each. ``theta`` is estimated by least squares (QR with
column scaling; thesis eq 5.18), ``s`` from the squared residuals by OLS and then maximum likelihood
(IRLS; the thesis's sigma_w^2 = E{e^2} made time-dependent, E-TS-6), optionally alternating with weighted
least squares for theta (multi-stage WLS, the conditional ML).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import require_int
from gearfault.tsmodels._common import (
    ar_regressors,
    bic,
    bic_thesis_printed,
    checked_signal,
    fit_variance,
    gaussian_loglik,
    require_samples,
    solve_ls,
    solve_ls_consuming,
)
from gearfault.tsmodels.basis import Basis, as_basis
from gearfault.tsmodels.frozen import FrozenTimeAnalysis, model_psd


@dataclass(frozen=True)
class FSTARResult(FrozenTimeAnalysis):
    """An estimated FS-TAR(na)[pa, ps] model.

    Attributes
    ----------
    na : int
        AR order.
    ar_basis : Basis
        Basis of the AR trajectories (pa functions).
    var_basis : Basis
        Basis of the variance trajectory (ps functions).
    theta : ndarray, shape (na, pa)
        AR projection coefficients [-] (lag-major: row i is lag i + 1).
    s : ndarray, shape (ps,)
        Variance projection coefficients [(signal unit)^2].
    a : ndarray, shape (na, N)
        Coefficient trajectories a_i[t] [-].
    sigma2 : ndarray, shape (N,)
        Innovations variance trajectory over the whole record [(signal unit)^2].
    residuals : ndarray, shape (N,)
        One-step prediction errors [signal unit]; NaN before the estimation sample starts (t < t0).
    t0 : int
        First sample of the estimation sample (0-based).
    rss_sss : float
        Residual over series sum of squares on the estimation sample, as a ratio (E-TS-7: the thesis's
        "0.1 %" is 1e-3); :attr:`rss_sss_percent` gives the percent form.
    log_likelihood : float
        Gaussian log-likelihood ln L of the residuals on the estimation sample.
    bic : float
        BIC = -2 ln L + n_params ln N' (eq 5.19 corrected, E-TS-2).
    bic_thesis_printed : float
        Eq 5.19 as printed (e^2 / sigma^4, dim(a) only); not scale invariant, for comparison only.
    n_params : int
        na * pa + ps.
    condition_number : float
        Of the column-scaled regressor matrix of the last least-squares stage.
    variance_method : str
        "irls" or "ols".
    variance_converged : bool
        Whether the IRLS iteration converged (always True for OLS).
    """

    na: int
    ar_basis: Basis
    var_basis: Basis
    theta: FloatArray
    s: FloatArray
    a: FloatArray
    sigma2: FloatArray
    residuals: FloatArray
    t0: int
    rss_sss: float
    log_likelihood: float
    bic: float
    bic_thesis_printed: float
    n_params: int
    condition_number: float
    variance_method: str
    variance_converged: bool
    _signal: FloatArray = field(repr=False)

    @property
    def pa(self) -> int:
        """Size of the AR basis."""
        return self.ar_basis.size

    @property
    def ps(self) -> int:
        """Size of the variance basis."""
        return self.var_basis.size

    @property
    def n_samples(self) -> int:
        """Samples N of the record."""
        return int(self.sigma2.size)

    @property
    def n_used(self) -> int:
        """Samples in the estimation sample, N'."""
        return self.n_samples - self.t0

    @property
    def rss_sss_percent(self) -> float:
        """RSS/SSS in percent (the Fassois school's reporting form)."""
        return 100.0 * self.rss_sss

    @property
    def prediction(self) -> FloatArray:
        """One-step-ahead prediction x[t] - e[t] (NaN before t0)."""
        return self._signal - self.residuals

    @property
    def structure(self) -> str:
        """The structure, e.g. ``"FS-TAR(2)[1,1]"``."""
        return f"FS-TAR({self.na})[{self.pa},{self.ps}]"

    def psd(self, *, fs_hz: float, **kw: object) -> tuple[FloatArray, FloatArray]:
        """Model PSD S(f, t) of the fitted trajectories (:func:`~gearfault.tsmodels.frozen.model_psd`).

        Parameters
        ----------
        fs_hz : float
            Sampling rate of the modelled signal [Hz].
        **kw
            The other keywords of :func:`~gearfault.tsmodels.frozen.model_psd`: ``frequencies_hz``,
            ``n_frequencies``, ``one_sided``.

        Returns
        -------
        frequency_hz : ndarray, shape (F,)
            Frequencies [Hz].
        psd : ndarray, shape (N, F)
            S(f, t) at every sample of the record [(signal unit)^2/Hz].
        """
        return model_psd(self.a, self.sigma2, fs_hz=fs_hz, **kw)  # type: ignore[arg-type]


def fit_fstar(
    x: FloatArray,
    *,
    na: int,
    pa: int | None = None,
    ps: int | None = None,
    basis: Basis | str = "thesis",
    var_basis: Basis | str | None = None,
    t0: int | None = None,
    variance: str = "irls",
    wls_stages: int = 0,
    solver: str = "qr",
    name: str = "signal",
) -> FSTARResult:
    """Fit an FS-TAR(na)[pa, ps] model.

    Parameters
    ----------
    x : ndarray, shape (N,)
        The signal, in any unit: finite, not constant, at least 8 samples, RMS within [1e-150, 1e150].
    na : int
        AR order.
    pa : int, optional
        Size of a complete AR basis (G_0..G_{pa-1}) of family ``basis`` (default 1); or give ``basis`` as
        a Basis.
    ps : int, optional
        Size of a complete variance basis of the same family; default 1 (constant variance), or give
        ``var_basis``.
    basis, var_basis : Basis or family name
        The AR and variance bases, or the families of complete ones of sizes ``pa`` and ``ps``;
        ``var_basis`` defaults to the AR basis's family. With a Basis, ``pa`` (``ps``) must be None or
        its size.
    t0 : int, optional
        First sample of the estimation sample (default na); a common t0 makes BICs comparable.
    variance : {"irls", "ols"}
        IRLS maximum likelihood (default) or the OLS start only.
    wls_stages : int
        Extra stages of weighted least squares for theta with weights 1/sigma^2[t], each followed by a
        new variance fit (block-coordinate ascent of the likelihood; REFERENCE-fstar A3).
    solver : {"qr", "normal"}
        Householder QR (default), or the normal equations by Cholesky while the equilibrated regressor's
        condition number stays below 1e5 (about 4x faster for long records; QR beyond).
    name : str
        Name of the signal in error messages.

    Returns
    -------
    FSTARResult
        The fitted model, its trajectories over the whole record.

    Raises
    ------
    InputError
        If the signal is unusable, an order, size, ``t0``, ``wls_stages``, ``variance`` or ``solver`` is
        invalid, the estimation sample holds fewer than two samples per parameter, the regressor is singular
        to working precision, or the variance fit turns non-positive.

    Examples
    --------
    >>> rng = np.random.default_rng(0)
    >>> w = rng.standard_normal(4000)
    >>> x = np.zeros(4000)
    >>> for t in range(2, 4000):
    ...     x[t] = 1.5 * x[t - 1] - 0.8 * x[t - 2] + w[t]
    >>> m = fit_fstar(x, na=2)
    >>> np.round(m.theta[:, 0], 1).tolist(), m.structure
    ([-1.5, 0.8], 'FS-TAR(2)[1,1]')
    """
    a_sig = checked_signal(x, name)
    n_a = require_int(na, "na", minimum=1)
    ar_b = as_basis(basis, pa, "basis")
    if isinstance(var_basis, Basis):
        var_b = as_basis(var_basis, ps, "var_basis")
    else:
        var_b = Basis.complete(var_basis or ar_b.family, 1 if ps is None else ps)
    start = n_a if t0 is None else require_int(t0, "t0", minimum=n_a)
    n = a_sig.size
    k = n_a * ar_b.size
    if start >= n:
        what = f"na = {n_a}" if t0 is None else f"t0 = {start}"
        raise InputError(f"{name}: {what} leaves no samples of the {n}-sample record to estimate the model on")
    require_samples(n - start, k + var_b.size, name, f"FS-TAR({n_a})[{ar_b.size},{var_b.size}]")
    stages = require_int(wls_stages, "wls_stages", minimum=0)
    scale = float(np.sqrt(np.mean(a_sig**2)))
    xs = a_sig / scale  # estimation on a unit-RMS copy; results are mapped back
    g_a = ar_b.evaluate(n)
    g_s = var_b.evaluate(n)
    y = xs[start:]

    def solve(w: FloatArray | None) -> tuple[FloatArray, float]:
        if solver != "qr":
            phi = ar_regressors(xs, n_a, g_a, start)
            return solve_ls(phi if w is None else phi * w[:, None], y if w is None else y * w, name, solver)
        aug = ar_regressors(xs, n_a, g_a, start, extra_columns=1)  # the one copy of the regressor, consumed
        aug[:, k] = y
        if w is not None:
            aug *= w[:, None]
        return solve_ls_consuming(aug, name)

    def residuals(theta: FloatArray) -> FloatArray:
        # e[t] = x[t] + sum_i a_i[t] x[t - i], from the trajectories: no regressor needed
        traj = theta.reshape(n_a, ar_b.size) @ g_a[:, start:]
        return y + np.einsum("it,it->t", np.stack([xs[start - i : n - i] for i in range(1, n_a + 1)]), traj)

    theta, cond = solve(None)
    e = residuals(theta)
    vf = fit_variance(e**2, g_s[:, start:], method=variance, name=name, positive_on=g_s)
    for _ in range(stages):
        w = 1.0 / np.sqrt(g_s[:, start:].T @ vf.s)
        theta, cond = solve(w)
        e = residuals(theta)
        vf = fit_variance(e**2, g_s[:, start:], method=variance, name=name, positive_on=g_s)
    return _result(a_sig, scale, n_a, ar_b, var_b, theta, vf, e, start, cond, g_a, g_s)


def _result(
    x: FloatArray,
    scale: float,
    na: int,
    ar_b: Basis,
    var_b: Basis,
    theta: FloatArray,
    vf: object,
    e_scaled: FloatArray,
    t0: int,
    cond: float,
    g_a: FloatArray,
    g_s: FloatArray,
) -> FSTARResult:
    th = theta.reshape(na, ar_b.size)
    s = vf.s * scale**2  # type: ignore[attr-defined]
    sigma2 = g_s.T @ s
    e = e_scaled * scale
    resid = np.full(x.size, np.nan)
    resid[t0:] = e
    ll = gaussian_loglik(e, sigma2[t0:])
    k = na * ar_b.size + var_b.size
    return FSTARResult(
        na=na,
        ar_basis=ar_b,
        var_basis=var_b,
        theta=th,
        s=s,
        a=th @ g_a,
        sigma2=sigma2,
        residuals=resid,
        t0=t0,
        rss_sss=float(np.sum(e**2) / np.sum(x[t0:] ** 2)),
        log_likelihood=ll,
        bic=bic(ll, k, x.size - t0),
        bic_thesis_printed=bic_thesis_printed(e, sigma2[t0:], na * ar_b.size, x.size - t0),
        n_params=k,
        condition_number=cond,
        variance_method=vf.method,  # type: ignore[attr-defined]
        variance_converged=bool(vf.converged),  # type: ignore[attr-defined]
        _signal=x,
    )


def prediction_errors(a: FloatArray, x: FloatArray, *, name: str = "signal") -> FloatArray:
    """One-step prediction errors of ``x`` under the AR trajectories ``a`` of a fitted model:
    e[t] = x[t] + sum_i a_i[t] x[t-i] for t >= na, NaN before.

    Run a healthy model over a new record of the same length and angle grid to get the residual whose
    variance, over the model's own, is the classical model-based detection statistic.

    Parameters
    ----------
    a : ndarray, shape (na, N)
        AR coefficient trajectories [-] (a 1-D array is one lag).
    x : ndarray, shape (N,)
        The record [signal unit].
    name : str
        Name of the record in error messages.

    Returns
    -------
    ndarray, shape (N,)
        The prediction errors [signal unit]; NaN for t < na.

    Raises
    ------
    InputError
        If ``x`` is not a 1-D record of N samples.
    """
    aa = np.atleast_2d(np.asarray(a, dtype=float))
    xs = np.asarray(x, dtype=float)
    na, n = aa.shape
    if xs.ndim != 1 or xs.size != n:
        raise InputError(
            f"{name}: {xs.size} samples for a model of {n} time points; the record must be averaged on the same "
            "angle grid (samples_per_rev, revolutions) as the model"
        )
    e = xs.copy()
    for i in range(1, na + 1):
        e[i:] += aa[i - 1, i:] * xs[:-i]
    e[:na] = np.nan
    return e

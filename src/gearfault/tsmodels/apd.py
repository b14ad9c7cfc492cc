"""APD basis refinement: backward elimination of single basis functions (thesis eqs 5.20-5.21, corrected).

Start from the extended model FS-TAR(na)[pa_max, ps_max] and keep its trajectories as the reference
(it stays the reference; it is never the previous step). At every step each remaining AR and variance
function (G_0 is kept) is removed in turn and the model refitted; the averaged percentage deviation

    APD = sum_k sum_t |a_k^in[t] - a_k^c[t]| / sum_t |a_k^in[t]|
          + sum_t |sigma2^in[t] - sigma2^c[t]| / sum_t sigma2^in[t]

(erratum E-TS-3: the absolute value in the denominator, no index k on sigma) picks the removal that
changes the model least. The path records the structure, APD, BIC and RSS/SSS after each removal; the
result is the structure of minimum BIC along it (or the last one before the APD threshold is crossed).

AR removals reuse one QR factorisation of the extended regressor: a candidate's least-squares problem
reduces to the K x k system R[:, kept] theta = Q^T y (K = na pa_max), solved by a small QR, which keeps
QR accuracy on ill-conditioned regressors (a Gram/Cholesky shortcut would square the condition number).
A variance removal leaves theta unchanged.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import scipy.linalg

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import require_int, require_positive
from gearfault.tsmodels._common import ar_regressors, bic, checked_signal, fit_variance, gaussian_loglik
from gearfault.tsmodels.basis import FAMILIES, Basis
from gearfault.tsmodels.fstar import FSTARResult, fit_fstar


@dataclass(frozen=True)
class APDStep:
    """One step of the elimination path (step 0 is the extended model).

    Attributes
    ----------
    removed_kind : str
        Which basis lost a function at this step: "ar" or "var"; "" at step 0.
    removed_index : int
        Basis index of the function removed; -1 at step 0.
    apd : float
        APD of this step's model against the extended one (:func:`apd`) [-]; 0 at step 0.
    bic : float
        BIC of this step's model on the extended model's estimation sample.
    rss_sss : float
        RSS/SSS of this step's model, as a ratio [-].
    ar_indices : tuple of int
        AR basis indices left after this step.
    var_indices : tuple of int
        Variance basis indices left after this step.
    """

    removed_kind: str  # "", "ar" or "var"
    removed_index: int  # -1 at step 0
    apd: float
    bic: float
    rss_sss: float
    ar_indices: tuple[int, ...]
    var_indices: tuple[int, ...]


@dataclass(frozen=True)
class APDRefinement:
    """Result of :func:`refine_basis`.

    Attributes
    ----------
    extended : FSTARResult
        FS-TAR(na)[pa_max, ps_max], the reference.
    path : tuple of APDStep
        The elimination path, step 0 the extended model.
    chosen_step : int
        Index into ``path`` of the final structure.
    model : FSTARResult
        The final FS-TAR(na)[pa, ps], refitted by QR on the same sample.
    """

    extended: FSTARResult
    path: tuple[APDStep, ...]
    chosen_step: int
    model: FSTARResult

    @property
    def ar_indices(self) -> tuple[int, ...]:
        """AR basis indices of the final model."""
        return self.model.ar_basis.indices

    @property
    def var_indices(self) -> tuple[int, ...]:
        """Variance basis indices of the final model."""
        return self.model.var_basis.indices


def apd(a_ref: FloatArray, s2_ref: FloatArray, a_c: FloatArray, s2_c: FloatArray) -> float:
    """Eq 5.21 corrected (E-TS-3): AR deviations over sum |a_k^in|, plus the variance deviation.

    Parameters
    ----------
    a_ref : ndarray, shape (na, N)
        AR coefficient trajectories a_k^in[t] of the reference (extended) model [-].
    s2_ref : ndarray, shape (N,)
        Its innovations variance trajectory sigma2^in[t] [(signal unit)^2].
    a_c, s2_c : ndarray
        The candidate model's trajectories a_k^c[t] and sigma2^c[t], shaped and in units as the reference's.

    Returns
    -------
    float
        The APD [-], a sum of relative deviations (a fraction, not a percentage). A lag whose reference
        trajectory is zero throughout adds its absolute deviation sum.
    """
    num = np.sum(np.abs(a_ref - a_c), axis=1)
    den = np.sum(np.abs(a_ref), axis=1)
    ar = float(np.sum(num / np.where(den > 0, den, 1.0)))
    return ar + float(np.sum(np.abs(s2_ref - s2_c)) / np.sum(s2_ref))


def refine_basis(
    x: FloatArray,
    *,
    na: int,
    pa_max: int = 13,
    ps_max: int = 13,
    basis: str = "thesis",
    threshold: float | None = None,
    max_removals: int | None = None,
    variance: str = "irls",
    progress: Callable[[int, int], None] | None = None,
    name: str = "signal",
) -> APDRefinement:
    """APD backward elimination from FS-TAR(na)[pa_max, ps_max] (thesis section 5.1.2.2, stage II).

    Parameters
    ----------
    x : ndarray, shape (N,)
        The signal (any unit), as :func:`~gearfault.tsmodels.fstar.fit_fstar` accepts it.
    na : int
        AR order (from :func:`~gearfault.tsmodels.grid.select_fstar_order`).
    pa_max, ps_max : int
        Sizes of the extended AR and variance bases (the thesis: 13).
    basis : str
        Family of both bases, one of :data:`~gearfault.tsmodels.basis.FAMILIES`.
    threshold : float, optional
        Stop before a removal whose APD (on the fraction scale of :func:`apd`) exceeds this; the last
        structure is then chosen. Without it, the whole path is walked and the minimum-BIC structure chosen.
    max_removals : int, optional
        At most this many removals; default all of them, until G_0 alone is left in both bases. A
        removal whose variance fit fails is skipped, and the walk ends when no removal is left.
    variance : {"irls", "ols"}
        Variance estimation of every model, as in :func:`~gearfault.tsmodels.fstar.fit_fstar`.
    progress : callable, optional
        progress(step, max_steps) after each removal.
    name : str
        Name of the signal in error messages.

    Returns
    -------
    APDRefinement
        The extended model, the elimination path, and the chosen structure refitted.

    Raises
    ------
    InputError
        If the signal is unusable, ``na`` or ``max_removals`` is not a valid integer, the family is unknown,
        ``threshold`` is not positive, or the extended model cannot be fitted (too few samples for its
        parameters, a singular regressor, a failing variance fit).
    """
    a = checked_signal(x, name)
    n_a = require_int(na, "na", minimum=1)
    if basis not in FAMILIES:
        raise InputError(f"basis = {basis!r}: must be one of {', '.join(FAMILIES)}")
    thr = None if threshold is None else require_positive(threshold, "threshold")
    ext = fit_fstar(a, na=n_a, pa=pa_max, ps=ps_max, basis=basis, variance=variance, name=name)
    t0, n = ext.t0, a.size
    n_used = n - t0
    scale = float(np.sqrt(np.mean(a**2)))
    xs = a / scale
    g_a = ext.ar_basis.evaluate(n)
    g_s_full = ext.var_basis.evaluate(n)
    phi = ar_regressors(xs, n_a, g_a, t0)
    y = xs[t0:]
    # one QR of the column-scaled extended regressor; a candidate's least squares is then the small problem
    # min |z - R[:, cols] theta| (R is K x K), as accurate as a fresh QR and without squaring the condition
    col_scale = np.sqrt(np.einsum("ij,ij->j", phi, phi))
    q, r_ext = scipy.linalg.qr(phi / col_scale, mode="economic", check_finite=False)
    z = q.T @ y
    del q
    sss = float(np.sum(a[t0:] ** 2))
    a_ref, s2_ref = ext.a, ext.sigma2

    def fit(ar_idx: tuple[int, ...], var_idx: tuple[int, ...]) -> tuple[FloatArray, FloatArray, float, float]:
        pos = [ext.ar_basis.indices.index(j) for j in ar_idx]
        cols = np.array([i * pa_max + p for i in range(n_a) for p in pos])
        qs, rs = scipy.linalg.qr(r_ext[:, cols], mode="economic", check_finite=False)
        theta = scipy.linalg.solve_triangular(rs, qs.T @ z, check_finite=False) / col_scale[cols]
        full = np.zeros(phi.shape[1])
        full[cols] = theta
        e = y - phi @ full  # a matrix-vector product; no copy of the column subset
        vpos = [ext.var_basis.indices.index(j) for j in var_idx]
        gs = g_s_full[vpos]
        vf = fit_variance(e**2, gs[:, t0:], method=variance, name=name, positive_on=gs)
        s2 = gs.T @ vf.s * scale**2
        traj = theta.reshape(n_a, len(pos)) @ g_a[pos]
        ll = gaussian_loglik(e * scale, s2[t0:])
        k = n_a * len(pos) + len(var_idx)
        return traj, s2, bic(ll, k, n_used), float(np.sum(e**2) * scale**2 / sss)

    ar_idx, var_idx = ext.ar_basis.indices, ext.var_basis.indices
    path = [APDStep("", -1, 0.0, ext.bic, ext.rss_sss, ar_idx, var_idx)]
    total = (len(ar_idx) - 1) + (len(var_idx) - 1)
    limit = total if max_removals is None else min(total, require_int(max_removals, "max_removals", minimum=0))
    stopped_by_threshold = False
    for step in range(1, limit + 1):
        best: tuple[float, str, int, float, float] | None = None
        for kind, idx in (("ar", ar_idx), ("var", var_idx)):
            for j in idx:
                if j == 0 or len(idx) == 1:
                    continue
                cand_ar = tuple(i for i in ar_idx if i != j) if kind == "ar" else ar_idx
                cand_var = tuple(i for i in var_idx if i != j) if kind == "var" else var_idx
                try:
                    traj, s2, bic_c, rss_c = fit(cand_ar, cand_var)
                except InputError:
                    continue  # a removal the variance fit cannot survive is not a candidate
                d = apd(a_ref, s2_ref, traj, s2)
                if best is None or d < best[0]:
                    best = (d, kind, j, bic_c, rss_c)
        if best is None:
            break
        d, kind, j, bic_c, rss_c = best
        if thr is not None and d > thr:
            stopped_by_threshold = True
            break
        if kind == "ar":
            ar_idx = tuple(i for i in ar_idx if i != j)
        else:
            var_idx = tuple(i for i in var_idx if i != j)
        path.append(APDStep(kind, j, d, bic_c, rss_c, ar_idx, var_idx))
        if progress is not None:
            progress(step, limit)
    chosen = len(path) - 1 if stopped_by_threshold else int(np.argmin([p.bic for p in path]))
    pick = path[chosen]
    model = fit_fstar(
        a,
        na=n_a,
        basis=Basis(basis, pick.ar_indices),
        var_basis=Basis(basis, pick.var_indices),
        t0=t0,
        variance=variance,
        name=name,
    )
    return APDRefinement(extended=ext, path=tuple(path), chosen_step=chosen, model=model)

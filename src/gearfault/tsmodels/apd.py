"""APD basis refinement: backward elimination of single basis functions (thesis eqs 5.20-5.21, corrected).

Start from the extended model FS-TAR(na)[pa_max, ps_max] and keep its trajectories as the reference
(it stays the reference; it is never the previous step). At every step each remaining AR and variance
function (G_0 is kept) is removed in turn and the model refitted; the averaged percentage deviation

    APD = (1/na) sum_k sum_t |a_k^in[t] - a_k^c[t]| / sum_t |a_k^in[t]|
          + sum_t |sigma2^in[t] - sigma2^c[t]| / sum_t sigma2^in[t]

(erratum E-TS-3: the absolute value in the denominator, no index k on sigma; the AR part averaged over
the na lags) picks the removal that changes the model least. Eq 5.20 sums the lags (``ar_deviation="sum"``):
each variance function is then na times cheaper to remove than an AR one, and at na = 32 the walk strips the
whole variance basis before it touches the AR basis, so a variance that changes within the revolution is the
first thing lost. The thesis's own refined FS-TAR(32)[7,11] keeps 11 of its 13 variance functions, which
the sum cannot give there. The path records the structure, APD, BIC and RSS/SSS after each removal; the
result is the structure of minimum BIC along it (or the last one before the APD threshold is crossed).

AR removals downdate a QR factor instead of refitting. The current model's regressor is kept factorised
with its columns in *basis-major* order (the na lags of one basis function side by side), [Phi | y] ->
[[R, z], [0, rho]]. Removing basis function q deletes one block of na columns; the columns before it keep
their factor, and only the trailing block [R[q na:, (q+1) na:] | z[q na:]], upper triangular with na
extra subdiagonals, is re-triangularised by one small Householder QR (LAPACK dgeqrf, no Q formed). That
keeps QR accuracy on ill-conditioned regressors (a Gram/Cholesky shortcut would square the condition
number) at a cost that falls with q, instead of a fresh QR of every candidate. A variance removal leaves
theta unchanged. An AR candidate's variance fit starts from the current model's variance coefficients
(same basis, nearby maximum); a variance candidate's starts from OLS, as a fresh fit does.

The walk makes thousands of small BLAS and LAPACK calls, which a multithreaded BLAS slows down (its threads
synchronise on every call): :func:`refine_basis` runs with BLAS limited to one thread (threadpoolctl), which
on two cores takes FS-TAR(40)[13,13] on an 8 192-sample average from 5.4 s to 1.9 s.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import scipy.linalg
import scipy.linalg.lapack
from threadpoolctl import threadpool_limits

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import require_choice, require_int, require_positive
from gearfault.tsmodels._common import (
    ar_regressors,
    bic,
    checked_signal,
    fit_variance,
    gaussian_loglik,
    householder,
)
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


def apd(
    a_ref: FloatArray, s2_ref: FloatArray, a_c: FloatArray, s2_c: FloatArray, *, ar_deviation: str = "mean"
) -> float:
    """Eq 5.21 corrected (E-TS-3): AR deviations over sum |a_k^in|, plus the variance deviation.

    Parameters
    ----------
    a_ref : ndarray, shape (na, N)
        AR coefficient trajectories a_k^in[t] of the reference (extended) model [-].
    s2_ref : ndarray, shape (N,)
        Its innovations variance trajectory sigma2^in[t] [(signal unit)^2].
    a_c, s2_c : ndarray
        The candidate model's trajectories a_k^c[t] and sigma2^c[t], shaped and in units as the reference's.
    ar_deviation : {"mean", "sum"}
        The AR part as the mean of the na lags' relative deviations (the default, on the variance part's
        scale), or their sum, as eq 5.20 prints it.

    Returns
    -------
    float
        The APD [-], a sum of relative deviations (a fraction, not a percentage). A lag whose reference
        trajectory is zero throughout adds its absolute deviation sum.
    """
    d = np.subtract(a_ref, a_c)
    num = np.abs(d, out=d).sum(axis=1)  # in place: a second large temporary costs ten times the arithmetic
    den = np.abs(a_ref).sum(axis=1)
    require_choice(ar_deviation, ("mean", "sum"), "ar_deviation")
    per_lag = num / np.where(den > 0, den, 1.0)
    ar = float(np.mean(per_lag) if ar_deviation == "mean" else np.sum(per_lag))
    return ar + float(np.abs(np.subtract(s2_ref, s2_c)).sum() / np.sum(s2_ref))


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
    ar_deviation: str = "mean",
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
    ar_deviation : {"mean", "sum"}
        How :func:`apd` weighs the AR part: the mean over the lags (default) or eq 5.20's sum (see the module
        docstring).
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
    with threadpool_limits(limits=1, user_api="blas"):  # see the module docstring
        return _refine(x, na, pa_max, ps_max, basis, threshold, max_removals, variance, ar_deviation, progress, name)


def _refine(
    x: FloatArray,
    na: int,
    pa_max: int,
    ps_max: int,
    basis: str,
    threshold: float | None,
    max_removals: int | None,
    variance: str,
    ar_deviation: str,
    progress: Callable[[int, int], None] | None,
    name: str,
) -> APDRefinement:
    a = checked_signal(x, name)
    n_a = require_int(na, "na", minimum=1)
    ar_weight = 1.0 / n_a if require_choice(ar_deviation, ("mean", "sum"), "ar_deviation") == "mean" else 1.0
    if basis not in FAMILIES:
        raise InputError(f"basis = {basis!r}: must be one of {', '.join(FAMILIES)}")
    thr = None if threshold is None else require_positive(threshold, "threshold")
    variance_method = variance
    ext = fit_fstar(a, na=n_a, pa=pa_max, ps=ps_max, basis=basis, variance=variance_method, name=name)
    t0, n = ext.t0, a.size
    n_used = n - t0
    scale = float(np.sqrt(np.mean(a**2)))
    xs = a / scale
    g_a = ext.ar_basis.evaluate(n)
    g_s_full = ext.var_basis.evaluate(n)
    phi = ar_regressors(xs, n_a, g_a, t0)  # lag-major: column i pa_max + p is lag i + 1 of basis position p
    y = xs[t0:]
    col_scale = np.sqrt(np.einsum("ij,ij->j", phi, phi))
    sss = float(np.sum(a[t0:] ** 2))
    a_ref, s2_ref = np.ascontiguousarray(ext.a), np.ascontiguousarray(ext.sigma2)
    ar_pos = {j: p for p, j in enumerate(ext.ar_basis.indices)}
    var_pos = {j: p for p, j in enumerate(ext.var_basis.indices)}

    def lag_major(positions: list[int]) -> np.ndarray:
        """phi's columns of these basis positions in basis-major order (block b: lags 1..na of positions[b])."""
        return np.array([i * pa_max + p for p in positions for i in range(n_a)])

    r_cur, z_cur = _triangularise(phi[:, lag_major(list(range(pa_max)))] / col_scale[lag_major(list(range(pa_max)))], y)

    lags = np.stack([xs[t0 - i : n - i] for i in range(1, n_a + 1)])  # x[t - i], t = t0..N-1
    den = np.abs(a_ref).sum(axis=1)
    den = np.where(den > 0, den, 1.0)
    block = 1024
    traj_buf, diff_buf = np.empty((n_a, block)), np.empty((n_a, block))

    def ar_model(positions: list[int], r: FloatArray, z: FloatArray) -> tuple[FloatArray, float]:
        """The residual series and the AR part of the APD (:func:`apd`) of the AR part factorised as (r, z).

        The trajectories a_i[t] are formed a block of times at a time and never whole (they would not stay in
        cache): e[t] = x[t] + sum_i a_i[t] x[t - i], which costs na N' instead of the regressor's na pa N', and
        sum_t |a_i^in[t] - a_i[t]| accumulate block by block."""
        cols = lag_major(positions)
        theta = scipy.linalg.solve_triangular(r, z, check_finite=False) / col_scale[cols]
        th = np.zeros((n_a, pa_max))
        th[:, positions] = theta.reshape(len(positions), n_a).T
        num = np.zeros(n_a)
        e = np.empty(n_used)
        for b0 in range(0, n, block):
            b1 = min(b0 + block, n)
            w = b1 - b0
            tb, db = (traj_buf, diff_buf) if w == block else (np.empty((n_a, w)), np.empty((n_a, w)))
            np.matmul(th, g_a[:, b0:b1], out=tb)
            np.subtract(a_ref[:, b0:b1], tb, out=db)
            num += np.abs(db, out=db).sum(axis=1)
            lo = max(b0, t0)
            if lo < b1:
                e[lo - t0 : b1 - t0] = y[lo - t0 : b1 - t0] + np.einsum(
                    "it,it->t", lags[:, lo - t0 : b1 - t0], tb[:, lo - b0 :]
                )
        return e, float(np.sum(num / den))

    s2_ref_sum = float(np.sum(s2_ref))

    def variance(e: FloatArray, var_idx: tuple[int, ...], start: FloatArray | None) -> tuple[FloatArray, FloatArray]:
        gs = g_s_full[[var_pos[j] for j in var_idx]]
        vf = fit_variance(e**2, gs[:, t0:], method=variance_method, name=name, positive_on=gs, start=start)
        return vf.s, gs.T @ vf.s * scale**2

    def scored(e: FloatArray, s2: FloatArray, n_ar: int, n_var: int) -> tuple[float, float]:
        ll = gaussian_loglik(e * scale, s2[t0:])
        return bic(ll, n_a * n_ar + n_var, n_used), float(np.sum(e**2) * scale**2 / sss)

    positions = list(range(pa_max))
    # the extended model is the reference: its own residuals, and an AR deviation of exactly zero (a re-solve
    # from the factor above would differ in the last digits of theta, which a regressor of condition 1e14 turns
    # into trajectory deviations of 1e-3)
    e_cur, ar_apd_cur = np.asarray(ext.residuals, dtype=float)[-n_used:] / scale, 0.0
    s_cur = variance(e_cur, ext.var_basis.indices, None)[0]

    ar_idx, var_idx = ext.ar_basis.indices, ext.var_basis.indices
    path = [APDStep("", -1, 0.0, ext.bic, ext.rss_sss, ar_idx, var_idx)]
    total = (len(ar_idx) - 1) + (len(var_idx) - 1)
    limit = total if max_removals is None else min(total, require_int(max_removals, "max_removals", minimum=0))
    stopped_by_threshold = False
    for step in range(1, limit + 1):
        best = None
        for kind, idx in (("ar", ar_idx), ("var", var_idx)):
            for j in idx:
                if j == 0 or len(idx) == 1:
                    continue
                cand_var = tuple(i for i in var_idx if i != j) if kind == "var" else var_idx
                try:
                    if kind == "ar":
                        q = positions.index(ar_pos[j])
                        r_c, z_c = _delete_block(r_cur, z_cur, q * n_a, n_a)
                        cand_pos = positions[:q] + positions[q + 1 :]
                        e, ar_apd = ar_model(cand_pos, r_c, z_c)
                        s_c, s2 = variance(e, cand_var, s_cur)
                    else:  # the AR part, its residuals and its APD stay
                        r_c, z_c, cand_pos, e, ar_apd = r_cur, z_cur, positions, e_cur, ar_apd_cur
                        s_c, s2 = variance(e, cand_var, None)  # from OLS, as a fresh fit: the likelihood is
                        # flat enough along a thinned variance basis that a warm start would end elsewhere on it
                except InputError:
                    continue  # a removal the variance fit cannot survive is not a candidate
                # = apd(a_ref, s2_ref, a, s2, ar_deviation=ar_deviation)
                d = ar_weight * ar_apd + float(np.abs(np.subtract(s2_ref, s2)).sum()) / s2_ref_sum
                if best is None or d < best[0]:
                    best = (d, kind, j, (r_c, z_c, cand_pos, e, ar_apd, s_c, s2, cand_var))
        if best is None:
            break
        d, kind, j, state = best
        if thr is not None and d > thr:
            stopped_by_threshold = True
            break
        r_cur, z_cur, positions, e_cur, ar_apd_cur, s_cur, s2_cur, var_idx = state
        if kind == "ar":
            ar_idx = tuple(i for i in ar_idx if i != j)
        bic_c, rss_c = scored(e_cur, s2_cur, len(ar_idx), len(var_idx))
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
        variance=variance_method,
        name=name,
    )
    return APDRefinement(extended=ext, path=tuple(path), chosen_step=chosen, model=model)


def _triangularise(a: FloatArray, y: FloatArray) -> tuple[FloatArray, FloatArray]:
    """R and z = Q^T y of the Householder QR of a (m x k, m > k), without forming Q."""
    k = a.shape[1]
    aug = np.empty((a.shape[0], k + 1), order="F")
    aug[:, :k], aug[:, k] = a, y
    r = householder(aug, "APD refinement")[0]
    return np.triu(r[:k, :k]), r[:k, k].copy()


def _delete_block(r: FloatArray, z: FloatArray, lo: int, width: int) -> tuple[FloatArray, FloatArray]:
    """The factor (R, z) of the least-squares problem with columns lo..lo + width - 1 deleted.

    The columns before the block keep their rows; the trailing block [R[lo:, hi:] | z[lo:]], upper
    triangular with ``width`` extra subdiagonals, is re-triangularised panel by panel
    (:func:`_retriangularise_banded`).
    """
    k, hi = r.shape[0], lo + width
    m = k - hi
    out_r = np.zeros((k - width, k - width))
    out_r[:lo, :lo] = r[:lo, :lo]
    out_r[:lo, lo:] = r[:lo, hi:]
    out_z = np.empty(k - width)
    out_z[:lo] = z[:lo]
    if m:
        blk = np.empty((k - lo, m + 1), order="F")
        blk[:, :m], blk[:, m] = r[lo:, hi:], z[lo:]
        _retriangularise_banded(blk, m, width)
        out_r[lo:, lo:] = np.triu(blk[:m, :m])
        out_z[lo:] = blk[:m, m]
    return out_r, out_z


def _retriangularise_banded(t: FloatArray, n_cols: int, bandwidth: int, panel: int = 48) -> None:
    """Householder QR, in place, of the first ``n_cols`` columns of t (lower bandwidth ``bandwidth``), applied to
    the columns after them too.

    A panel of b columns has nonzeros in b + bandwidth rows only: one LAPACK QR of that small panel (dgeqrf)
    and its reflectors applied to the same rows of the columns to its right (dormqr). That costs about
    2 (b + bandwidth) n_cols^2 flops instead of the dense QR's (4/3) n_cols^3.
    """
    rows = t.shape[0]
    for c in range(0, n_cols, panel):
        b = min(panel, n_cols - c)
        r_end = min(c + b + bandwidth, rows)
        qr, tau = householder(np.asfortranarray(t[c:r_end, c : c + b]), "APD refinement")
        t[c:r_end, c : c + b] = qr
        if c + b < t.shape[1]:
            rest = np.asfortranarray(t[c:r_end, c + b :])
            cq, _, info = scipy.linalg.lapack.dormqr(
                b"L", b"T", qr, tau, rest, max(rest.shape[1] * 64, 1), overwrite_c=1
            )
            if info != 0:
                raise InputError(f"APD refinement: applying the QR reflectors failed (LAPACK dormqr info = {info})")
            t[c:r_end, c + b :] = cq

"""Frozen-time analysis of a time-varying AR polynomial: poles, natural frequencies, damping, model PSD.

At every t the polynomial A(z, t) = 1 + a_1[t] z^-1 + ... + a_na[t] z^-na is "frozen" and analysed as if
it were stationary (thesis eqs 5.10 and 6.5).
"""

from __future__ import annotations

import numpy as np

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import require_positive

_BLOCK = 512  # time samples per block of the PSD evaluation


def _coefficients(a: FloatArray) -> FloatArray:
    arr = np.asarray(a, dtype=float)
    if arr.ndim == 1:
        arr = arr[:, None]
    if arr.ndim != 2 or arr.shape[0] < 1:
        raise InputError(f"AR coefficients have shape {arr.shape}; need (na, N)")
    return arr


def frozen_poles(a: FloatArray) -> np.ndarray:
    """Roots of z^na + a_1[t] z^(na-1) + ... + a_na[t] at every t.

    Eigenvalues of the stacked companion matrices (one batched LAPACK call).

    Parameters
    ----------
    a : ndarray, shape (na, N)
        Coefficient trajectories a_i[t] [-] (AR, or MA for the zeros); a 1-D array is the na coefficients
        of a single time.

    Returns
    -------
    ndarray of complex, shape (N, na)
        The roots at every t, in LAPACK's order [-].

    Raises
    ------
    InputError
        If ``a`` is not 1-D or 2-D, or holds no coefficient.
    """
    arr = _coefficients(a)
    na, n = arr.shape
    comp = np.zeros((n, na, na))
    comp[:, 0, :] = -arr.T
    if na > 1:
        comp[:, np.arange(1, na), np.arange(na - 1)] = 1.0
    return np.linalg.eigvals(comp)


#: A step-down whose reflection coefficients all stay this far inside (or one this far outside) the unit interval
#: decides on its own; closer to |k| = 1 the instant is decided by the roots themselves.
_STEP_DOWN_MARGIN = 1e-5


def frozen_unstable(a: FloatArray) -> np.ndarray:
    """Times at which the frozen polynomial has a root on or outside the unit circle.

    For AR coefficients this is frozen-time instability; for MA coefficients, non-invertibility.

    The Schur-Cohn test by the Levinson step-down recursion, vectorised over the times: k_p = a_p, then
    a_i <- (a_i - k_p a_{p-i}) / (1 - k_p^2) for p = na..1; every root lies strictly inside the unit circle if and
    only if every |k_p| < 1. That costs na^2 operations per time and no matrix, where the roots cost an eigenvalue
    problem of the na x na companion matrix (for a 196 608-sample model of order 40: 60 s and 2.5 GB). A time at
    which some |k_p| lies within 1e-5 of 1 (a root close to the circle, where the recursion's divisions lose
    digits: at 1e-6 a few in a thousand such polynomials were decided otherwise than by their roots) is decided by
    its roots (:func:`frozen_poles`), as before.

    Parameters
    ----------
    a : ndarray, shape (na, N)
        Coefficient trajectories, as for :func:`frozen_poles`.

    Returns
    -------
    ndarray of bool, shape (N,)
        True where some root has modulus >= 1.

    Raises
    ------
    InputError
        As :func:`frozen_poles`.
    """
    arr = _coefficients(a)
    na, n = arr.shape
    bad = np.zeros(n, dtype=bool)
    close = np.zeros(n, dtype=bool)
    for b0 in range(0, n, 8192):
        c = arr[:, b0 : b0 + 8192].copy()
        kb, cb = bad[b0 : b0 + 8192], close[b0 : b0 + 8192]
        for p in range(na, 0, -1):
            k = c[p - 1].copy()
            mag = np.abs(k)
            kb |= mag >= 1.0 + _STEP_DOWN_MARGIN
            cb |= np.abs(mag - 1.0) < _STEP_DOWN_MARGIN
            if p == 1:
                break
            with np.errstate(divide="ignore", invalid="ignore"):
                scale = 1.0 / (1.0 - k * k)
                c[: p - 1] = (c[: p - 1] - k * c[p - 2 :: -1][: p - 1]) * scale
            # a time already decided unstable may blow up from here on: its values no longer matter
            c[:, kb] = 0.0
        cb &= ~kb
    if np.any(close):
        idx = np.flatnonzero(close)
        bad[idx] = np.any(np.abs(frozen_poles(arr[:, idx])) >= 1.0, axis=1)
    return bad


def modal_parameters(poles: np.ndarray, *, fs_hz: float) -> tuple[FloatArray, FloatArray]:
    """Natural frequency and damping ratio of each frozen pole (thesis eq 5.10).

    omega_n = |ln lambda| / T_s and zeta = -cos(arg ln lambda). Each row is sorted by frequency; a
    real pole gives the frequency of its continuous-time equivalent |ln lambda| / (2 pi T_s).

    Parameters
    ----------
    poles : ndarray of complex, shape (N, na)
        Frozen poles lambda (:func:`frozen_poles`); any shape, sorted along the last axis.
    fs_hz : float
        Sampling rate 1/T_s of the modelled signal [Hz].

    Returns
    -------
    frequency_hz : ndarray, shape (N, na)
        Natural frequencies omega_n / (2 pi), increasing along each row [Hz].
    damping : ndarray, shape (N, na)
        Damping ratios zeta in the same order [-]; 1 for a pole at z = 1.

    Raises
    ------
    InputError
        If ``fs_hz`` is not positive.
    """
    fs = require_positive(fs_hz, "fs_hz")
    lam = np.asarray(poles, dtype=complex)
    with np.errstate(divide="ignore"):
        s = np.log(lam) * fs
    wn = np.abs(s)
    zeta = np.where(wn > 0, -np.real(s) / np.where(wn > 0, wn, 1), 1.0)
    f = wn / (2 * np.pi)
    order = np.argsort(f, axis=-1)
    return np.take_along_axis(f, order, -1), np.take_along_axis(zeta, order, -1)


def model_psd(
    a: FloatArray,
    sigma2: FloatArray,
    *,
    fs_hz: float,
    frequencies_hz: FloatArray | None = None,
    n_frequencies: int = 1025,
    one_sided: bool = False,
) -> tuple[FloatArray, FloatArray]:
    """Frozen-time model PSD S(f, t) = sigma2[t] T_s / |A(e^{j 2 pi f T_s}, t)|^2 (eq 6.5 corrected, E-TS-1).

    Parameters
    ----------
    a : ndarray, shape (na, N)
        AR coefficient trajectories [-] (a 1-D array is a single time, as for :func:`frozen_poles`).
    sigma2 : ndarray, shape (N,)
        Innovations variance trajectory [(signal unit)^2].
    fs_hz : float
        Sampling rate 1/T_s [Hz].
    frequencies_hz : ndarray, optional
        Frequencies to evaluate [Hz], any 1-D grid in [0, fs/2]; default ``n_frequencies`` equally spaced
        points from 0 to fs/2. Evaluated by two real matrix products per block of times.
    n_frequencies : int
        Points of the default grid, at least 2 (default 1025); unused with ``frequencies_hz``.
    one_sided : bool
        Double the density (0 < f < fs/2) for a one-sided PSD.

    Returns
    -------
    frequency_hz : ndarray, shape (F,)
        The frequency grid [Hz].
    psd : ndarray, shape (N, F)
        S(f, t) [(signal unit)^2/Hz].

    Raises
    ------
    InputError
        If ``a`` has a bad shape, ``fs_hz`` is not positive, ``sigma2`` is not of shape (N,),
        ``n_frequencies`` is below 2, or ``frequencies_hz`` is not a 1-D grid inside [0, fs/2].
    """
    arr = _coefficients(a)
    fs = require_positive(fs_hz, "fs_hz")
    s2 = np.asarray(sigma2, dtype=float)
    na, n = arr.shape
    if s2.shape != (n,):
        raise InputError(f"sigma2 has shape {s2.shape}; need ({n},) to match the coefficients")
    poly = np.vstack([np.ones(n), arr]).T  # (N, na + 1)
    if frequencies_hz is None:
        if n_frequencies < 2:
            raise InputError(f"n_frequencies = {n_frequencies}: need at least 2")
        freq = np.linspace(0.0, fs / 2, n_frequencies)
    else:
        freq = np.asarray(frequencies_hz, dtype=float)
        if freq.ndim != 1 or np.any(freq < 0) or np.any(freq > fs / 2):
            raise InputError(f"frequencies_hz must be a 1-D grid inside [0, {fs / 2:g}] Hz")
    # A(e^{j w}) = sum_r poly_r e^{-j w r}: two real matrix products per block of times (BLAS), no complex temporaries
    arg = 2 * np.pi * np.outer(np.arange(na + 1), freq) / fs  # (na + 1, F)
    cos_m, sin_m = np.cos(arg), np.sin(arg)
    psd = np.empty((n, freq.size))
    for b in range(0, n, _BLOCK):
        blk = poly[b : b + _BLOCK]
        re = blk @ cos_m
        im = blk @ sin_m
        re *= re
        im *= im
        re += im
        np.divide((s2[b : b + _BLOCK] / fs)[:, None], re, out=psd[b : b + _BLOCK])
    if one_sided:
        inner = (freq > 0) & (freq < fs / 2)
        psd[:, inner] *= 2
    return freq, psd


def harmonic_power(
    frequency_hz: FloatArray, psd: FloatArray, *, mesh_frequency_hz: float, n_harmonics: int
) -> FloatArray:
    """PSD at the grid point nearest each mesh harmonic k f_m, k = 1..n_harmonics.

    Harmonics above the grid's last frequency are NaN.

    Parameters
    ----------
    frequency_hz : ndarray, shape (F,)
        Increasing frequency grid of ``psd`` [Hz], as :func:`model_psd` returns it.
    psd : ndarray, shape (N, F)
        PSD at every time [(signal unit)^2/Hz].
    mesh_frequency_hz : float
        Mesh frequency f_m [Hz].
    n_harmonics : int
        Number of harmonics.

    Returns
    -------
    ndarray, shape (N, n_harmonics)
        Column k - 1 holds the PSD at harmonic k [(signal unit)^2/Hz].

    Raises
    ------
    InputError
        If ``mesh_frequency_hz`` is not positive.
    """
    fm = require_positive(mesh_frequency_hz, "mesh_frequency_hz")
    f = np.asarray(frequency_hz)
    out = np.full((psd.shape[0], n_harmonics), np.nan)
    for k in range(1, n_harmonics + 1):
        if k * fm <= f[-1]:
            out[:, k - 1] = psd[:, int(np.argmin(np.abs(f - k * fm)))]
    return out


def dominant_harmonics(
    frequency_hz: FloatArray, psd: FloatArray, *, mesh_frequency_hz: float, n_harmonics: int, n_dominant: int = 5
) -> np.ndarray:
    """The ``n_dominant`` mesh-harmonic numbers k with the most power at each t.

    Parameters
    ----------
    frequency_hz, psd : ndarray
        The frequency grid [Hz] and the PSD, as for :func:`harmonic_power`.
    mesh_frequency_hz : float
        Mesh frequency f_m [Hz].
    n_harmonics : int
        Harmonics k = 1..n_harmonics to rank.
    n_dominant : int
        How many to return (default 5).

    Returns
    -------
    ndarray of int, shape (N, n_dominant)
        Harmonic numbers k, strongest first; harmonics above the grid rank last. There are only
        ``n_harmonics`` columns if that is fewer.

    Raises
    ------
    InputError
        If ``mesh_frequency_hz`` is not positive.
    """
    p = harmonic_power(frequency_hz, psd, mesh_frequency_hz=mesh_frequency_hz, n_harmonics=n_harmonics)
    order = np.argsort(np.nan_to_num(p, nan=-np.inf), axis=1)[:, ::-1]
    return (order[:, :n_dominant] + 1).astype(int)


class FrozenTimeAnalysis:
    """Frozen-time analysis of a fitted model's AR part, for any result with AR coefficients ``a`` (na, N).

    A mixin: the class that inherits it provides the attribute ``a``.
    """

    a: FloatArray

    def poles(self) -> np.ndarray:
        """Frozen-time AR poles.

        Returns
        -------
        ndarray of complex, shape (N, na)
            The roots of A(z, t) at every t (:func:`frozen_poles`).
        """
        return frozen_poles(self.a)

    def stability(self) -> tuple[bool, float]:
        """Whether the frozen AR part is stable at every t.

        Returns
        -------
        stable : bool
            True if every frozen pole lies inside the unit circle.
        unstable_fraction : float
            Fraction of times with a pole on or outside the unit circle.
        """
        bad = frozen_unstable(self.a)
        return (not bool(np.any(bad))), float(np.mean(bad))

    def modal(self, *, fs_hz: float) -> tuple[FloatArray, FloatArray]:
        """Frozen natural frequencies and damping ratios of the AR part.

        Parameters
        ----------
        fs_hz : float
            Sampling rate of the modelled signal [Hz].

        Returns
        -------
        frequency_hz : ndarray, shape (N, na)
            Natural frequencies, sorted at each t [Hz].
        damping : ndarray, shape (N, na)
            Damping ratios [-].
        """
        return modal_parameters(self.poles(), fs_hz=fs_hz)

"""Amplitude spectra."""

from __future__ import annotations

import numpy as np

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import require_int, require_positive


def _signal(x: FloatArray, name: str = "x") -> FloatArray:
    a = np.asarray(x, dtype=float)
    if a.ndim != 1 or a.size < 2:
        raise InputError(f"{name} has shape {a.shape}: need a 1-D signal of at least 2 samples")
    if not np.all(np.isfinite(a)):
        raise InputError(f"{name} contains {int(np.sum(~np.isfinite(a)))} NaN or Inf samples")
    return a


def amplitude_spectrum(x: FloatArray, *, fs_hz: float, window: str = "rect") -> tuple[FloatArray, FloatArray]:
    """Single-sided amplitude spectrum, rectangular or Hann window (amplitude corrected).

    A sine of amplitude A at a bin frequency gives a line of height A. With the
    rectangular window use a record that spans an integer number of periods of
    the lines of interest; the Hann window tolerates lines between bins.

    Parameters
    ----------
    x : ndarray, shape (n,)
        Signal (any unit U).
    fs_hz : float
        Sampling rate (Hz).

    Returns
    -------
    frequency_hz : ndarray, shape (n // 2 + 1,)
    amplitude : ndarray, shape (n // 2 + 1,)
        In U.

    Examples
    --------
    >>> t = np.arange(1000) / 1000.0
    >>> f, a = amplitude_spectrum(3.0 * np.sin(2 * np.pi * 50 * t), fs_hz=1000.0)
    >>> float(f[np.argmax(a)]), round(float(a.max()), 12)
    (50.0, 3.0)
    """
    a = _signal(x)
    fs = require_positive(fs_hz, "fs_hz")
    n = a.size
    if window == "hann":
        w = np.hanning(n)
        amp = np.abs(np.fft.rfft((a - a.mean()) * w)) / w.sum()
    elif window == "rect":
        amp = np.abs(np.fft.rfft(a)) / n
    else:
        raise InputError(f"window = {window!r}: must be 'rect' or 'hann'")
    if window == "hann":
        amp[1 : (n + 1) // 2] *= 2.0
        return np.fft.rfftfreq(n, d=1.0 / fs), amp
    amp[1 : (n + 1) // 2] *= 2.0
    return np.fft.rfftfreq(n, d=1.0 / fs), amp


def harmonic_amplitudes(
    frequency_hz: FloatArray, amplitude: FloatArray, *, fundamental_hz: float, n_harmonics: int
) -> FloatArray:
    """Amplitude of the spectral line nearest to each multiple k f_0, k = 1..n_harmonics."""
    f0 = require_positive(fundamental_hz, "fundamental_hz")
    n = require_int(n_harmonics, "n_harmonics", minimum=1)
    f = np.asarray(frequency_hz, dtype=float)
    if n * f0 > f[-1]:
        raise InputError(
            f"n_harmonics = {n}: harmonic {n} at {n * f0:g} Hz is above the Nyquist frequency {f[-1]:g} Hz"
        )
    idx = [int(np.argmin(np.abs(f - k * f0))) for k in range(1, n + 1)]
    return np.asarray(amplitude, dtype=float)[idx]

"""Waveform statistics used as simple condition indicators."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gearfault.core.typing import FloatArray
from gearfault.signals.spectra import _signal


@dataclass(frozen=True, slots=True)
class WaveformStatistics:
    """RMS, peak (max |x|), crest factor (peak/RMS) and kurtosis (Pearson, 3 for a Gaussian).

    Attributes
    ----------
    rms : float
        Root mean square, in the unit of the signal (e.g. [m/s^2]).
    peak : float
        Largest absolute sample, in the unit of the signal.
    crest_factor : float
        ``peak / rms`` [-]; NaN for a zero signal.
    kurtosis : float
        Fourth standardised moment [-] (not the excess: 3 for Gaussian noise, 1.5 for a sine); NaN for a zero
        signal.
    """

    rms: float
    peak: float
    crest_factor: float
    kurtosis: float


def waveform_statistics(x: FloatArray, *, remove_mean: bool = True) -> WaveformStatistics:
    """Statistics of a signal, optionally after removing its mean.

    Parameters
    ----------
    x : ndarray, shape (n,)
        The signal (any unit), at least 2 finite samples.
    remove_mean : bool
        Subtract the mean before computing the statistics (default True).

    Returns
    -------
    WaveformStatistics
        RMS and peak in the unit of ``x``, crest factor and kurtosis [-].

    Raises
    ------
    InputError
        When ``x`` is not 1-D, has fewer than 2 samples, or holds NaN or Inf.

    Examples
    --------
    >>> s = waveform_statistics(np.sin(2 * np.pi * np.arange(1000) / 100))
    >>> round(s.rms, 6), round(s.crest_factor, 6), round(s.kurtosis, 6)
    (0.707107, 1.414214, 1.5)
    """
    import scipy.stats  # imported where used (docs/CONVENTIONS.md, Imports)

    a = _signal(x)
    if remove_mean:
        a = a - a.mean()
    rms = float(np.sqrt(np.mean(a * a)))
    peak = float(np.max(np.abs(a)))
    return WaveformStatistics(
        rms=rms,
        peak=peak,
        crest_factor=peak / rms if rms > 0 else float("nan"),
        kurtosis=float(scipy.stats.kurtosis(a, fisher=False)) if rms > 0 else float("nan"),
    )

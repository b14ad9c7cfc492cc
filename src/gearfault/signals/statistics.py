"""Waveform statistics used as simple condition indicators."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.stats

from gearfault.core.typing import FloatArray
from gearfault.signals.spectra import _signal


@dataclass(frozen=True, slots=True)
class WaveformStatistics:
    """RMS, peak (max |x|), crest factor (peak/RMS) and kurtosis (Pearson, 3 for a Gaussian)."""

    rms: float
    peak: float
    crest_factor: float
    kurtosis: float


def waveform_statistics(x: FloatArray, *, remove_mean: bool = True) -> WaveformStatistics:
    """Statistics of a signal, optionally after removing its mean.

    Examples
    --------
    >>> s = waveform_statistics(np.sin(2 * np.pi * np.arange(1000) / 100))
    >>> round(s.rms, 6), round(s.crest_factor, 6), round(s.kurtosis, 6)
    (0.707107, 1.414214, 1.5)
    """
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

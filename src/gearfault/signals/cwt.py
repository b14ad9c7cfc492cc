"""Continuous wavelet transform with MATLAB's 'bump' wavelet (the thesis's), Morlet or generalized Morse.

The transform itself is ssqueezepy's (its bump wavelet is modelled on MATLAB's);
this module fixes the frequency axis (ascending, in Hz), returns magnitudes and
adds a cone of influence: at time t the coefficients below ``coi_hz(t)`` feel the
record's edges, because the wavelet's e**-2 half-width there, ``n_c / f``,
exceeds the distance to the nearer edge. ``n_c`` (in cycles) is measured once
per wavelet from the transform of a unit impulse.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from functools import cache
from typing import Literal

import numpy as np

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import require_choice, require_int, require_positive

WaveletName = Literal["bump", "morlet", "gmw"]
os.environ.setdefault("SSQ_PARALLEL", "0")  # one thread per job: the workflow runs jobs in parallel


@dataclass(frozen=True)
class Scalogram:
    """|CWT| on an ascending frequency axis.

    Attributes
    ----------
    magnitude : ndarray, shape (n_freqs, n_times)
        Modulus of the coefficients (units of the signal).
    frequency_hz : ndarray, shape (n_freqs,)
        Frequency of each row [Hz], increasing: the wavelet's peak frequency at each scale, c / scale, with c
        read off the FFT grid at the smallest scales (ssqueezepy's ``scale_to_freq`` rounds the large scales to
        FFT bins, so neighbouring low-frequency rows would share one).
    time_s : ndarray, shape (n_times,)
        Time of each column [s], from 0 at the first sample.
    coi_hz : ndarray, shape (n_times,)
        Cone of influence [Hz]: frequencies below it are affected by the record's edges.
    wavelet : str
        The wavelet, ``"bump"``, ``"morlet"`` or ``"gmw"``.
    """

    magnitude: FloatArray
    frequency_hz: FloatArray
    time_s: FloatArray
    coi_hz: FloatArray
    wavelet: str

    def ridge_hz(self) -> FloatArray:
        """Frequency of the largest coefficient at every time (Hz).

        Returns
        -------
        ndarray, shape (n_times,)
            The ridge frequency [Hz] of each column of :attr:`magnitude`.
        """
        return self.frequency_hz[np.argmax(self.magnitude, axis=0)]


def _raw(x: FloatArray, fs: float, wavelet: str, nv: int) -> tuple[np.ndarray, np.ndarray]:
    import ssqueezepy
    from ssqueezepy.experimental import scale_to_freq

    wx, scales = ssqueezepy.cwt(np.asarray(x, dtype=float), wavelet, fs=fs, nv=nv)
    s = np.asarray(scales, dtype=float).ravel()
    f_bins = np.asarray(scale_to_freq(scales, wavelet, len(x), fs=fs), dtype=float)
    # scale_to_freq reads each scale's peak off the FFT grid, so neighbouring low-frequency scales share a bin;
    # the peak frequency of a dilated wavelet is exactly c / scale, with c read where the grid is fine (the
    # smallest scales, hundreds of bins per octave): one frequency per scale, strictly monotonic
    fine = s <= np.quantile(s, 0.25)
    c = float(np.median(f_bins[fine] * s[fine]))
    return np.abs(wx), c / s


@cache
def _half_width_cycles(wavelet: str, nv: int) -> float:
    n = 4096
    imp = np.zeros(n)
    imp[n // 2] = 1.0
    mag, f = _raw(imp, 1.0, wavelet, nv)
    widths = []
    for row, fr in zip(mag, f, strict=True):
        if not (0.01 < fr < 0.2) or row.max() <= 0:
            continue
        above = np.flatnonzero(row >= row.max() * np.exp(-2))
        widths.append((above[-1] - above[0]) / 2 * fr)
    return float(np.median(widths))


def cwt_scalogram(
    x: FloatArray,
    *,
    fs_hz: float,
    wavelet: WaveletName = "bump",
    voices_per_octave: int = 32,
    f_min_hz: float | None = None,
    f_max_hz: float | None = None,
) -> Scalogram:
    """Scalogram of ``x`` with a cone of influence.

    Rows at or above 0.999 times the Nyquist frequency are always dropped.

    Parameters
    ----------
    x : ndarray, shape (n,)
        The signal (any unit), at least 64 finite samples.
    fs_hz : float
        Its sampling rate [Hz].
    wavelet : {"bump", "morlet", "gmw"}
        MATLAB-compatible bump (thesis), Morlet, or generalized Morse (MATLAB's default family).
    voices_per_octave : int
        Scales per octave, >= 4 (default 32).
    f_min_hz, f_max_hz : float, optional
        Keep only this band [Hz] (bounds included); ``f_max_hz`` may not exceed the Nyquist frequency.

    Returns
    -------
    Scalogram
        The magnitudes on an ascending frequency axis, the sample times and the cone of influence.

    Raises
    ------
    InputError
        When ``fs_hz`` is not positive, ``wavelet`` is unknown, ``voices_per_octave`` is not an integer >= 4,
        ``x`` is not 1-D with 64+ samples or holds NaN or Inf, or ``f_max_hz`` is above the Nyquist frequency.
    """
    a = np.asarray(x, dtype=float)
    fs = require_positive(fs_hz, "fs_hz")
    require_choice(wavelet, ("bump", "morlet", "gmw"), "wavelet")
    nv = require_int(voices_per_octave, "voices_per_octave", minimum=4)
    if a.ndim != 1 or a.size < 64:
        raise InputError(f"signal has shape {a.shape}: need a 1-D signal of at least 64 samples")
    if not np.all(np.isfinite(a)):
        raise InputError("signal contains NaN or Inf samples")
    mag, f = _raw(a, fs, wavelet, nv)
    order = np.argsort(f)
    mag, f = mag[order], f[order]
    keep = np.ones(f.size, dtype=bool)
    if f_min_hz is not None:
        keep &= f >= f_min_hz
    if f_max_hz is not None:
        if f_max_hz > fs / 2:
            raise InputError(f"f_max_hz = {f_max_hz:g}: above the Nyquist frequency {fs / 2:g} Hz")
        keep &= f <= f_max_hz
    keep &= f < fs / 2 * 0.999
    t = np.arange(a.size) / fs
    edge = np.minimum(t, t[-1] - t) + 0.5 / fs
    coi = _half_width_cycles(wavelet, nv) / edge
    return Scalogram(magnitude=mag[keep], frequency_hz=f[keep], time_s=t, coi_hz=coi, wavelet=wavelet)

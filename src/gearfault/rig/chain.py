"""The measurement chain of a synthetic rig: speed and load that drift, a tacho, tones that do not belong to the
gears, and sensor noise.

Every random draw comes from the ``numpy.random.Generator`` passed in, in a fixed order, so a seed fixes the
record.
"""

from __future__ import annotations

import math

import numpy as np

from gearfault.core.typing import FloatArray
from gearfault.core.validation import require_non_negative, require_positive


def crossings(angle_rev: FloatArray, time_s: FloatArray, offset: float = 0.0) -> FloatArray:
    """Times at which a monotonic angle passes whole revolutions (plus ``offset``), by linear interpolation.

    Parameters
    ----------
    angle_rev : ndarray, shape (n,)
        Increasing angle [rev].
    time_s : ndarray, shape (n,)
        Its sample times [s].
    offset : float
        Fraction of a revolution added to the crossings [rev].

    Returns
    -------
    ndarray
        The crossing times [s], increasing.
    """
    a = np.asarray(angle_rev, dtype=float) - offset
    t = np.asarray(time_s, dtype=float)
    k = np.floor(a)
    idx = np.flatnonzero(np.diff(k) > 0)
    frac = (np.ceil(a[idx]) - a[idx]) / (a[idx + 1] - a[idx])
    return t[idx] + frac * (t[idx + 1] - t[idx])


def tacho_waveform(angle_rev: FloatArray, *, high_v: float = 5.0, duty: float = 0.1) -> FloatArray:
    """A once-per-revolution tacho: ``high_v`` for the first ``duty`` of every revolution, 0 otherwise.

    Parameters
    ----------
    angle_rev : ndarray
        Shaft angle at each sample [rev].
    high_v : float
        Pulse level [V].
    duty : float
        Fraction of a revolution the pulse lasts [-].

    Returns
    -------
    ndarray
        The waveform [V], of the shape of ``angle_rev``.
    """
    return np.where(np.mod(np.asarray(angle_rev, dtype=float), 1.0) < duty, high_v, 0.0)


def slow_fluctuation(rng: np.random.Generator, time_s: FloatArray, *, bandwidth_hz: float, rms: float) -> FloatArray:
    """A slow random fluctuation: white noise low-passed at ``bandwidth_hz``, scaled to ``rms``.

    The noise is drawn on a coarse grid (20 points per period of the bandwidth), filtered forwards and backwards by
    a second-order Butterworth low-pass, set to the RMS asked for and interpolated (cubic) to ``time_s``.

    Parameters
    ----------
    rng : numpy.random.Generator
        The source of the noise.
    time_s : ndarray, shape (n,)
        Increasing sample times [s], from 0.
    bandwidth_hz : float
        Cut-off of the fluctuation [Hz].
    rms : float
        Its RMS [-] (a fraction of the mean quantity it modulates); 0 gives zeros (and draws nothing).

    Returns
    -------
    ndarray, shape (n,)
        The fluctuation [-], mean 0 over the coarse grid and RMS ``rms``.
    """
    t = np.asarray(time_s, dtype=float)
    bw = require_positive(bandwidth_hz, "fluctuation bandwidth_hz")
    if require_non_negative(rms, "fluctuation rms") == 0.0:
        return np.zeros_like(t)
    import scipy.interpolate  # imported where used (docs/CONVENTIONS.md, Imports)
    import scipy.signal

    fs_c = 20.0 * bw
    n_c = int(math.ceil(t[-1] * fs_c)) + 16
    coarse = rng.standard_normal(n_c)
    sos = scipy.signal.butter(2, bw, fs=fs_c, output="sos")
    smooth = scipy.signal.sosfiltfilt(sos, coarse)
    smooth = (smooth - smooth.mean()) / np.std(smooth) * rms
    grid = (np.arange(n_c) - 8) / fs_c
    return scipy.interpolate.CubicSpline(grid, smooth)(t)


def cumulative_angle(speed_hz: FloatArray, time_s: FloatArray, *, start_rev: float = 0.0) -> FloatArray:
    """The angle a shaft turns through at a sampled speed (trapezoidal rule).

    Parameters
    ----------
    speed_hz : ndarray, shape (n,)
        Speed at each sample [Hz] (revolutions per second).
    time_s : ndarray, shape (n,)
        Sample times [s].
    start_rev : float
        Angle at the first sample [rev].

    Returns
    -------
    ndarray, shape (n,)
        The angle [rev].
    """
    f = np.asarray(speed_hz, dtype=float)
    t = np.asarray(time_s, dtype=float)
    out = np.empty_like(f)
    out[0] = start_rev
    out[1:] = start_rev + np.cumsum(0.5 * (f[1:] + f[:-1]) * np.diff(t))
    return out


def tones(rng: np.random.Generator, phase_rev: FloatArray, amplitudes: tuple[float, ...]) -> FloatArray:
    """Harmonics of a rotating or electrical source: ``sum_k A_k cos(2 pi k phase + phi_k)``, random phases.

    Parameters
    ----------
    rng : numpy.random.Generator
        Draws the phases phi_k (one uniform draw per harmonic, even for a zero amplitude).
    phase_rev : ndarray
        The source's phase at each sample [rev] (a shaft angle, or f t for a fixed frequency).
    amplitudes : tuple of float
        Amplitude of harmonic 1, 2, ... [m/s^2].

    Returns
    -------
    ndarray
        The tones [m/s^2], of the shape of ``phase_rev``.
    """
    p = np.asarray(phase_rev, dtype=float)
    out = np.zeros_like(p)
    phases = rng.uniform(0.0, 2 * math.pi, size=len(amplitudes))
    for k, (a, ph) in enumerate(zip(amplitudes, phases, strict=True), start=1):
        if a:
            out += a * np.cos(2 * math.pi * k * p + ph)
    return out


def white_noise(rng: np.random.Generator, signal: FloatArray, *, snr_db: float) -> FloatArray:
    """Broadband sensor noise at a signal-to-noise ratio relative to the signal's power.

    Parameters
    ----------
    rng : numpy.random.Generator
        The noise source.
    signal : ndarray
        The signal the ratio refers to [m/s^2].
    snr_db : float
        Signal-to-noise power ratio [dB].

    Returns
    -------
    ndarray
        Gaussian white noise of power ``mean(signal^2) / 10^(snr_db / 10)`` [m/s^2], of the signal's shape.
    """
    x = np.asarray(signal, dtype=float)
    sigma = math.sqrt(float(np.mean(x**2)) / 10 ** (snr_db / 10))
    return rng.standard_normal(x.shape) * sigma

"""Shaft angle from a tacho: pulse detection and smooth angle interpolation.

Between pulses the angle is interpolated with a cubic spline of pulse time
against revolution number, not with a constant speed per revolution (with a
few percent of speed fluctuation that misplaces the angle by radians at carrier
order 1000). The spline's own error grows with the speed-fluctuation frequency
relative to the pulse rate: a reference with several pulses per fluctuation
period (for instance the input shaft, or n pulses per revolution) keeps it small.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import float_array, require_positive, require_real

if TYPE_CHECKING:
    import scipy.interpolate


def pulse_times_from_tacho(
    tacho: FloatArray, *, fs_hz: float, threshold: float | None = None, name: str = "tacho"
) -> FloatArray:
    """Rising-edge crossing times of a tacho waveform, with linear sub-sample interpolation (s).

    A rising edge is a sample below ``threshold`` followed by one at or above it; its time is interpolated
    linearly between the two.

    Parameters
    ----------
    tacho : ndarray, shape (n,)
        Tacho signal (any unit, e.g. [V]), n >= 3.
    fs_hz : float
        Sampling rate [Hz].
    threshold : float, optional
        Crossing level, in the unit of ``tacho``; the mid-range of the signal by default.
    name : str
        Name used in error messages (e.g. the recording's file).

    Returns
    -------
    ndarray, shape (n_pulses,)
        Pulse times [s] from the first sample, increasing, at least 2 of them.

    Raises
    ------
    InputError
        When ``fs_hz`` is not positive, the tacho is not numeric, not 1-D, shorter than 3 samples, holds NaN
        or Inf, is constant, or crosses the level upwards fewer than twice; or when ``fs_hz`` is so small
        that the times overflow.
    """
    x = float_array(tacho, "tacho samples", name)
    fs = require_positive(fs_hz, "fs_hz")
    if x.ndim != 1 or x.size < 3:
        raise InputError(f"{name}: tacho has shape {x.shape}; need a 1-D signal of at least 3 samples")
    if not np.all(np.isfinite(x)):
        raise InputError(f"{name}: tacho contains NaN or Inf samples")
    if np.ptp(x) == 0:
        raise InputError(
            f"{name}: tacho is constant ({x[0]:g} throughout), so it has no pulses; check the tacho channel, or "
            "give nominal_speed_hz instead"
        )
    level = 0.5 * (x.max() + x.min()) if threshold is None else require_real(threshold, "threshold")
    above = x >= level
    idx = np.flatnonzero(~above[:-1] & above[1:])
    if idx.size < 2:
        raise InputError(
            f"{name}: tacho has {idx.size} rising edge(s) through {level:g} in {x.size / fs:.4g} s; a speed needs "
            "at least 2 pulses: check the tacho channel, record longer, or give nominal_speed_hz instead"
        )
    frac = (level - x[idx]) / (x[idx + 1] - x[idx])
    with np.errstate(over="ignore"):
        times = (idx + frac) / fs
    if not np.all(np.isfinite(times)):
        raise InputError(
            f"{name}: fs_hz = {fs!r} puts the tacho pulses beyond the floating-point range ({times[-1]!r} s); give "
            "the sampling rate in Hz"
        )
    return times


def check_pulses(pulse_times_s: FloatArray, *, max_speed_jump: float = 0.2, name: str = "tacho") -> FloatArray:
    """Validate pulse times: at least 2, strictly increasing, no interval changing by more than ``max_speed_jump``.

    Parameters
    ----------
    pulse_times_s : ndarray, shape (n_pulses,)
        Tacho pulse times [s].
    max_speed_jump : float
        Largest relative change between successive pulse intervals [-], |d_(i+1) - d_i| / d_i (0.2 is
        20 %); a larger one suggests a missed or an extra pulse. Not checked itself.
    name : str
        Name of the recording in error messages.

    Returns
    -------
    ndarray, shape (n_pulses,)
        The pulse times [s] as a float array.

    Raises
    ------
    InputError
        When the times are not numeric, not 1-D, fewer than 2, not finite, not strictly increasing, or two
        successive intervals differ by more than ``max_speed_jump``.
    """
    p = float_array(pulse_times_s, "tacho pulse times", name)
    if p.ndim != 1 or p.size < 2:
        raise InputError(f"{name}: {p.size} tacho pulse(s); need at least 2 to define a speed")
    if not np.all(np.isfinite(p)):
        raise InputError(f"{name}: tacho pulse times contain NaN or Inf")
    d = np.diff(p)
    if np.any(d <= 0):
        i = int(np.flatnonzero(d <= 0)[0])
        raise InputError(
            f"{name}: tacho pulse times must increase strictly; pulse {i + 1} at {p[i + 1]:.6g} s follows {p[i]:.6g} s"
        )
    if d.size >= 2:
        jump = np.abs(np.diff(d)) / d[:-1]
        if np.any(jump > max_speed_jump):
            i = int(np.argmax(jump))
            raise InputError(
                f"{name}: the speed changes by {jump[i] * 100:.1f} % between pulse intervals {i + 1} and {i + 2} "
                f"(limit {max_speed_jump * 100:.0f} %): a missed or extra pulse? Raise max_speed_jump if it is real"
            )
    return p


def revolution_times(pulse_times_s: FloatArray, *, pulses_per_rev: float = 1) -> scipy.interpolate.CubicSpline:
    """Cubic spline t(r): time at which the shaft has turned r revolutions since the first pulse.

    ``pulses_per_rev`` may be fractional: a once-per-revolution tacho on the sun gives
    (Z_s + Z_r)/Z_s pulses per carrier revolution. Pulse i is at r = i / ``pulses_per_rev``; the spline is
    not-a-knot and extrapolates beyond the pulses (its callers stop at the last one).

    Parameters
    ----------
    pulse_times_s : ndarray, shape (n_pulses,)
        Pulse times [s], already checked by :func:`check_pulses`.
    pulses_per_rev : float
        Tacho pulses per revolution of the shaft [1/rev].

    Returns
    -------
    scipy.interpolate.CubicSpline
        Maps revolutions r [rev] to times [s].

    Raises
    ------
    InputError
        When ``pulses_per_rev`` is not positive, or together with the pulse spacing gives no finite,
        positive shaft speed.
    """
    ppr = require_positive(pulses_per_rev, "pulses_per_rev")
    p = np.asarray(pulse_times_s, dtype=float)
    r = np.arange(p.size) / ppr
    with np.errstate(over="ignore", divide="ignore", invalid="ignore"):
        slope = np.diff(p) / np.diff(r)
    if not (np.all(np.diff(r) > 0) and np.all(np.isfinite(slope)) and np.all(slope > 0)):
        raise InputError(
            f"pulses_per_rev = {ppr:g} with pulses {float(np.min(np.diff(p))):.3g} s to "
            f"{float(np.max(np.diff(p))):.3g} s apart gives no finite shaft speed: check pulses_per_rev (tacho "
            "pulses per revolution) and the pulse times"
        )
    import scipy.interpolate  # imported where used (docs/CONVENTIONS.md, Imports)

    try:
        return scipy.interpolate.CubicSpline(r, p, bc_type="not-a-knot", extrapolate=True)
    except ValueError as exc:  # overflow in the spline's slopes: absurd pulses_per_rev against the pulse spacing
        raise InputError(
            f"pulses_per_rev = {ppr:g} against pulses {float(np.min(np.diff(p))):.3g} s apart: no usable speed "
            f"({exc}); check pulses_per_rev and the pulse times"
        ) from None

"""Zero-phase Butterworth band-pass in second-order sections (thesis: 10 Hz - 10 kHz)."""

from __future__ import annotations

import numpy as np

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import require_int, require_positive


def bandpass(
    x: FloatArray, *, fs_hz: float, low_hz: float = 10.0, high_hz: float = 10000.0, order: int = 4, name: str = "signal"
) -> FloatArray:
    """Forward-backward (zero-phase) Butterworth band-pass, ``scipy.signal.sosfiltfilt``.

    The effective order is twice ``order`` (the filter runs both ways) and the phase is exactly zero.

    Parameters
    ----------
    x : ndarray, shape (n,)
        The signal (any unit), finite.
    fs_hz : float
        Its sampling rate [Hz].
    low_hz, high_hz : float
        Band edges [Hz], 0 < low < high < fs/2 (default 10 Hz and 10 kHz).
    order : int
        Butterworth order of each pass, >= 1.
    name : str
        Recording name in error messages.

    Returns
    -------
    ndarray, shape (n,)
        The filtered signal, in the unit of ``x``.

    Raises
    ------
    InputError
        When ``fs_hz``, ``low_hz`` or ``high_hz`` is not positive, ``order`` is not an integer >= 1,
        ``high_hz`` is at or above the Nyquist frequency, ``low_hz >= high_hz``, or ``x`` is not 1-D or holds
        NaN or Inf.
    """
    fs = require_positive(fs_hz, "fs_hz")
    lo = require_positive(low_hz, "low_hz")
    hi = require_positive(high_hz, "high_hz")
    n = require_int(order, "order", minimum=1)
    if hi >= fs / 2:
        raise InputError(
            f"{name}: band-pass edge high_hz = {hi:g} Hz is at or above the Nyquist frequency {fs / 2:g} Hz "
            f"(fs = {fs:g} Hz); choose high_hz < {fs / 2:g}"
        )
    if lo >= hi:
        raise InputError(f"{name}: low_hz = {lo:g} Hz must be below high_hz = {hi:g} Hz")
    a = np.asarray(x, dtype=float)
    if a.ndim != 1:
        raise InputError(f"{name}: signal has shape {a.shape}; need a 1-D signal")
    if not np.all(np.isfinite(a)):
        raise InputError(f"{name}: the signal contains NaN or Inf samples")
    import scipy.signal  # imported where used (docs/CONVENTIONS.md, Imports)

    sos = scipy.signal.butter(n, [lo, hi], btype="bandpass", fs=fs, output="sos")
    padlen = min(3 * (2 * sos.shape[0] + 1), a.size - 1)
    return scipy.signal.sosfiltfilt(sos, a, padlen=padlen)

"""A vibration recording: one channel in SI units, its sampling rate and its speed reference."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.signals.speed import SpeedReference


@dataclass(frozen=True)
class Recording:
    """One measured or synthetic channel.

    Parameters
    ----------
    signal : ndarray, shape (n,)
        Samples in ``units`` (SI, e.g. acceleration [m/s^2]); at least 2, all finite. Stored as a float
        array.
    fs_hz : float
        Sampling rate [Hz], a positive Python ``int`` or ``float``.
    channel : str
        Channel name.
    units : str
        Units of ``signal`` (UDUNITS form, ``"m s-2"`` by default).
    source : str
        File the data came from, or "synthetic"; it prefixes the error messages.
    tacho : ndarray, shape (n,), optional
        Tacho waveform sampled with the signal (any unit, e.g. [V]).
    speed : SpeedReference, optional
        How the revolutions of a shaft are counted over the record (tacho pulses, a nominal speed or a
        sampled angle); None when the record has none yet.
    metadata : mapping
        Free-form labels (gear set, condition, "synthetic": 1, ...).

    Raises
    ------
    InputError
        When ``signal`` is not 1-D, has fewer than 2 samples or a NaN/Inf sample, when ``fs_hz`` is not a
        positive finite ``int`` or ``float`` (a bool or a numpy scalar other than ``float64`` is refused), or
        when ``tacho`` does not have the signal's shape.
    """

    signal: FloatArray
    fs_hz: float
    channel: str
    units: str = "m s-2"
    source: str = "unknown"
    tacho: FloatArray | None = None
    speed: SpeedReference | None = None
    metadata: Mapping[str, str | float | int] = field(default_factory=dict)

    def __post_init__(self) -> None:
        x = np.asarray(self.signal, dtype=float)
        if x.ndim != 1:
            raise InputError(f"{self.source}: channel {self.channel!r} has shape {x.shape}; need a 1-D signal")
        if x.size < 2:
            raise InputError(f"{self.source}: channel {self.channel!r} has {x.size} sample(s); need at least 2")
        bad = int(np.sum(~np.isfinite(x)))
        if bad:
            first = int(np.flatnonzero(~np.isfinite(x))[0])
            raise InputError(
                f"{self.source}: channel {self.channel!r} has {bad} NaN/Inf samples (first at sample {first}); "
                "clean or cut the recording"
            )
        if isinstance(self.fs_hz, bool) or not (
            isinstance(self.fs_hz, int | float) and np.isfinite(self.fs_hz) and self.fs_hz > 0
        ):
            raise InputError(f"{self.source}: fs_hz = {self.fs_hz!r}: must be a positive sampling rate in Hz")
        object.__setattr__(self, "signal", x)
        if self.tacho is not None:
            tac = np.asarray(self.tacho, dtype=float)
            if tac.shape != x.shape:
                raise InputError(f"{self.source}: tacho has {tac.size} samples, the signal {x.size}")
            object.__setattr__(self, "tacho", tac)

    @property
    def duration_s(self) -> float:
        """Record length [s]: the number of samples over the sampling rate."""
        return self.signal.size / self.fs_hz

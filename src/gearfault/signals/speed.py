"""The speed reference of a record: how the revolutions of one shaft are counted over it.

Angle-domain processing (synchronous averaging, order tracking, planet separation) needs the time at
which the reference shaft has turned r revolutions. A record gets it from one of three sources:

==============  ========================================================  ======================================
kind            what it holds                                             t(r)
==============  ========================================================  ======================================
``pulses``      tacho pulse times, ``pulses_per_rev`` per revolution       cubic spline through the pulses
                                                                          (:func:`~gearfault.signals.angle.
                                                                          revolution_times`)
``nominal``     a constant speed; revolution 0 at t = 0                    r / f
``angle``       a shaft angle sampled in time (a phase-refined tacho, or  linear interpolation of the inverse
                an angle estimated from the vibration alone)             angle
==============  ========================================================  ======================================

A reference belongs to a named shaft. :meth:`SpeedReference.on_shaft` carries it over to another shaft
of a known speed ratio: a once-per-revolution tacho on a 23/24/73 sun is (Z_s + Z_r)/Z_s = 96/23 pulses
per carrier revolution (the ratio comes from :func:`gearfault.gears.kinematics.speed_ratio`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Literal

import numpy as np

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import float_array, require_positive, require_real
from gearfault.signals.angle import check_pulses, revolution_times

SpeedKind = Literal["pulses", "nominal", "angle"]
SPEED_KINDS: tuple[str, ...] = ("pulses", "nominal", "angle")


def _scaled(value: float, ratio: Fraction | float) -> float:
    """value x ratio, a Fraction as value x numerator / denominator (the float rounding of the tooth-count
    ratio written out, as the callers of the kinematics write it)."""
    if isinstance(ratio, Fraction):
        return value * ratio.numerator / ratio.denominator
    return value * float(ratio)


@dataclass(frozen=True)
class SpeedReference:
    """How the revolutions of ``shaft`` are counted over a record (see the module docstring).

    Build one with :meth:`from_pulses`, :meth:`from_nominal_speed` or :meth:`from_angle`, which check their
    inputs; the constructor itself checks only that ``kind`` is known and its data are given.

    Parameters
    ----------
    kind : {"pulses", "nominal", "angle"}
        The source of the revolutions (:data:`SPEED_KINDS`).
    shaft : str
        The shaft whose revolutions are counted ("input", "sun", "carrier", ...).
    pulse_times_s : ndarray, optional
        Pulse times [s], from the record's first sample, for ``kind = "pulses"``.
    pulses_per_rev : float
        Pulses per revolution of ``shaft`` [1/rev]; fractional once carried to another shaft.
    nominal_speed_hz : float, optional
        The constant speed of ``shaft`` [Hz] for ``kind = "nominal"``.
    angle_time_s : ndarray, optional
        Sample times [s] of the shaft angle, increasing, for ``kind = "angle"``.
    angle_rev : ndarray, optional
        The shaft angle [rev] at ``angle_time_s``, increasing, for ``kind = "angle"``.
    origin : str
        Where the reference came from ("tacho", "nominal speed", "refined tacho", "vibration", ...).

    Raises
    ------
    InputError
        When ``kind`` is not one of :data:`SPEED_KINDS`, or the data its kind needs are None.
    """

    kind: SpeedKind
    shaft: str
    pulse_times_s: FloatArray | None = field(default=None, repr=False)
    pulses_per_rev: float = 1.0
    nominal_speed_hz: float | None = None
    angle_time_s: FloatArray | None = field(default=None, repr=False)
    angle_rev: FloatArray | None = field(default=None, repr=False)
    origin: str = ""

    def __post_init__(self) -> None:
        if self.kind not in SPEED_KINDS:
            raise InputError(f"speed reference kind = {self.kind!r}: must be one of {', '.join(SPEED_KINDS)}")
        if self.kind == "pulses" and self.pulse_times_s is None:
            raise InputError("a 'pulses' speed reference needs pulse_times_s")
        if self.kind == "nominal" and self.nominal_speed_hz is None:
            raise InputError("a 'nominal' speed reference needs nominal_speed_hz")
        if self.kind == "angle" and (self.angle_time_s is None or self.angle_rev is None):
            raise InputError("an 'angle' speed reference needs angle_time_s and angle_rev")

    # ------------------------------------------------------------------ constructors
    @classmethod
    def from_pulses(
        cls, pulse_times_s: FloatArray, *, pulses_per_rev: float = 1.0, shaft: str = "input", origin: str = "tacho"
    ) -> SpeedReference:
        """Tacho pulses, ``pulses_per_rev`` per revolution of ``shaft``.

        Parameters
        ----------
        pulse_times_s : ndarray, shape (n_pulses,)
            Pulse times [s], counted from the record's first sample; checked when used
            (:meth:`revolutions`).
        pulses_per_rev : float
            Pulses per revolution of ``shaft`` [1/rev].
        shaft : str
            The shaft carrying the tacho.
        origin : str
            A label for reports.

        Returns
        -------
        SpeedReference
            A ``"pulses"`` reference.

        Raises
        ------
        InputError
            When the pulse times are not numeric or ``pulses_per_rev`` is not a positive number.
        """
        return cls(
            "pulses",
            shaft,
            pulse_times_s=float_array(pulse_times_s, "tacho pulse times", f"{shaft} speed reference"),
            pulses_per_rev=require_positive(pulses_per_rev, "pulses_per_rev"),
            origin=origin,
        )

    @classmethod
    def from_nominal_speed(
        cls, speed_hz: float, *, shaft: str = "carrier", origin: str = "nominal speed"
    ) -> SpeedReference:
        """A constant speed of ``shaft`` (Hz); revolution 0 at the record's first sample.

        Parameters
        ----------
        speed_hz : float
            Shaft speed [Hz] (revolutions per second). Only its finiteness is checked here; a zero or negative
            speed is refused by :meth:`revolutions`.
        shaft : str
            The shaft that turns at this speed.
        origin : str
            A label for reports.

        Returns
        -------
        SpeedReference
            A ``"nominal"`` reference.

        Raises
        ------
        InputError
            When ``speed_hz`` is not a finite real number.
        """
        return cls("nominal", shaft, nominal_speed_hz=require_real(speed_hz, "nominal_speed_hz"), origin=origin)

    @classmethod
    def from_angle(
        cls, time_s: FloatArray, angle_rev: FloatArray, *, shaft: str = "carrier", origin: str = "vibration"
    ) -> SpeedReference:
        """A shaft angle sampled in time: revolutions ``angle_rev`` (increasing) at ``time_s``.

        Parameters
        ----------
        time_s : ndarray, shape (n,)
            Times [s] from the record's first sample, increasing, n >= 2.
        angle_rev : ndarray, shape (n,)
            Shaft angle [rev] at those times, increasing; revolutions are counted from ``angle_rev[0]``.
        shaft : str
            The shaft whose angle this is.
        origin : str
            A label for reports (``"vibration"`` for an angle estimated from the signal).

        Returns
        -------
        SpeedReference
            An ``"angle"`` reference.

        Raises
        ------
        InputError
            When the arrays are not numeric, not 1-D of one length >= 2, not finite, or not strictly
            increasing.
        """
        t = float_array(time_s, "angle reference times", f"{shaft} speed reference")
        a = float_array(angle_rev, "angle reference angles", f"{shaft} speed reference")
        if t.ndim != 1 or t.shape != a.shape or t.size < 2:
            raise InputError(f"angle reference: time_s {t.shape} and angle_rev {a.shape} need one equal length >= 2")
        if not (
            np.all(np.isfinite(t)) and np.all(np.isfinite(a)) and np.all(np.diff(t) > 0) and np.all(np.diff(a) > 0)
        ):
            raise InputError("angle reference: time_s and angle_rev must be finite and strictly increasing")
        return cls("angle", shaft, angle_time_s=t, angle_rev=a, origin=origin)

    # ------------------------------------------------------------------ derived references
    def on_shaft(self, shaft: str, *, ratio: Fraction | float) -> SpeedReference:
        """The same reference counting revolutions of ``shaft``.

        Parameters
        ----------
        shaft : str
            The shaft whose revolutions the new reference counts.
        ratio : Fraction or float
            Revolutions of this reference's shaft per revolution of ``shaft`` [-] (for a sun tacho carried to
            the carrier, ring fixed: (Z_s + Z_r)/Z_s). A Fraction scales ``pulses_per_rev`` by its numerator
            and denominator exactly as the kinematics write it.

        Returns
        -------
        SpeedReference
            The reference of ``shaft``: pulses per revolution times ``ratio``, a nominal speed or an angle
            divided by it; the pulse times, sample times and origin are kept.

        Raises
        ------
        InputError
            When ``ratio`` is not a finite positive number.
        """
        r = float(ratio)
        if not (np.isfinite(r) and r > 0):
            raise InputError(f"speed ratio {ratio!r} from {self.shaft} to {shaft}: must be a positive number")
        if self.kind == "pulses":
            return SpeedReference(
                "pulses",
                shaft,
                pulse_times_s=self.pulse_times_s,
                pulses_per_rev=_scaled(self.pulses_per_rev, ratio),
                origin=self.origin,
            )
        if self.kind == "nominal":
            assert self.nominal_speed_hz is not None
            return SpeedReference("nominal", shaft, nominal_speed_hz=self.nominal_speed_hz / r, origin=self.origin)
        assert self.angle_rev is not None
        return SpeedReference(
            "angle", shaft, angle_time_s=self.angle_time_s, angle_rev=self.angle_rev / r, origin=self.origin
        )

    # ------------------------------------------------------------------ use
    def revolutions(
        self, *, duration_s: float, max_speed_jump: float = 0.2, name: str = "signal"
    ) -> tuple[Callable[[FloatArray], FloatArray], float]:
        """t(r), the time (s) at r revolutions of the shaft, and the revolutions the record covers.

        Pulses are checked by :func:`~gearfault.signals.angle.check_pulses`; a spline through them never
        extrapolates past the last pulse.

        r = 0 is the first pulse (``"pulses"``), t = 0 (``"nominal"``) or the first angle sample
        (``"angle"``, whose t(r) interpolates linearly and is held constant outside the samples).

        Parameters
        ----------
        duration_s : float
            Time of the record's last sample [s].
        max_speed_jump : float
            Largest relative change between successive pulse intervals [-] (pulses only; see
            :func:`~gearfault.signals.angle.check_pulses`).
        name : str
            The record's name in error messages.

        Returns
        -------
        t_of_rev : callable
            Maps revolutions [rev] (array) to times [s].
        total_revs : float
            Revolutions from r = 0 to the end of the record [rev]: for pulses up to the last pulse inside the
            record, for an angle up to the last angle sample inside it.

        Raises
        ------
        InputError
            For pulses: when ``max_speed_jump`` is not positive, :func:`~gearfault.signals.angle.check_pulses`
            or :func:`~gearfault.signals.angle.revolution_times` refuse the pulses, or the first pulse lies
            outside ``[0, duration_s]``. For a nominal speed: when it is not positive.
        """
        t_end = float(duration_s)
        if self.kind == "pulses":
            jump = require_positive(max_speed_jump, "max_speed_jump")
            p = check_pulses(self.pulse_times_s, max_speed_jump=jump, name=name)
            if p[0] < 0 or p[0] > t_end:
                raise InputError(
                    f"{name}: the first tacho pulse at {p[0]:.6g} s lies outside the record (0 to {t_end:.6g} s); "
                    "pulse times are seconds from the record's first sample"
                )
            t_of_rev = revolution_times(p, pulses_per_rev=self.pulses_per_rev)
            total_revs = (np.searchsorted(p, t_end, side="right") - 1) / self.pulses_per_rev
            return t_of_rev, min(total_revs, (p.size - 1) / self.pulses_per_rev)
        if self.kind == "nominal":
            f = require_positive(self.nominal_speed_hz, "nominal_speed_hz")

            def at_nominal(r: FloatArray) -> FloatArray:
                return np.asarray(r) / f

            return at_nominal, t_end * f
        assert self.angle_time_s is not None and self.angle_rev is not None
        t, a = self.angle_time_s, self.angle_rev - self.angle_rev[0]

        def from_angle(r: FloatArray) -> FloatArray:
            return np.interp(np.asarray(r, dtype=float), a, t)

        end = float(np.interp(min(t_end, t[-1]), t, a))
        return from_angle, end

    def mean_speed_hz(self, duration_s: float | None = None) -> float:
        """Mean speed of the shaft (Hz): over the pulses, the nominal value, or over the sampled angle.

        Parameters
        ----------
        duration_s : float, optional
            Record length [s]; unused by every kind (the pulses and the angle samples give their own span),
            kept for a uniform signature.

        Returns
        -------
        float
            Revolutions per second [Hz] from the first to the last pulse or angle sample, or the nominal speed
            as given (unchecked, so possibly zero or negative).
        """
        del duration_s
        if self.kind == "pulses":
            p = np.asarray(self.pulse_times_s)
            return float((p.size - 1) / float(self.pulses_per_rev) / (p[-1] - p[0]))
        if self.kind == "nominal":
            return float(self.nominal_speed_hz)
        assert self.angle_time_s is not None and self.angle_rev is not None
        return float((self.angle_rev[-1] - self.angle_rev[0]) / (self.angle_time_s[-1] - self.angle_time_s[0]))

    def describe(self, duration_s: float) -> str:
        """How the revolutions were counted, for error messages.

        Parameters
        ----------
        duration_s : float
            Record length [s], quoted for a nominal speed.

        Returns
        -------
        str
            The number of pulses and ``pulses_per_rev``, the nominal speed over the record, or the sampled
            angle's shaft, origin and size.
        """
        if self.kind == "pulses":
            return (
                f"{np.size(self.pulse_times_s)} tacho pulses, {self.pulses_per_rev:g} per revolution of the averaged "
                "shaft (pulses_per_rev)"
            )
        if self.kind == "nominal":
            return f"{duration_s:.4g} s at nominal_speed_hz = {self.nominal_speed_hz:g}"
        return f"a sampled {self.shaft} angle ({self.origin}) of {np.size(self.angle_rev)} points"

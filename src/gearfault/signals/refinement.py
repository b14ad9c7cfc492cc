"""Shaft angle refined from the vibration: computed order tracking by the phase of a strong gear-mesh line.

A tacho with one pulse per carrier revolution samples the carrier angle far too coarsely for the high orders:
with a 3 % speed fluctuation at 2 Hz on a 6 Hz carrier, a spline through the pulses misplaces the angle by
about 1e-2 revolution between pulses, and carrier order 1000 keeps under a tenth of its amplitude after the
synchronous average. Without a tacho, a nominal speed is worse. The vibration itself carries the angle: a
gear-mesh line at order m has the phase 2 pi m theta(t) + const, so its phase, once demodulated, is the angle
to 1/m of the phase noise (Bonnardot, Badaoui, Randall, Daniere and Guillet 2005, "Use of the acceleration
signal of a gearbox in order to perform angular resampling"; MATLAB's ``rpmtrack`` follows a line the same
way).

:func:`refine_speed` iterates from a seed reference (the tacho, or a nominal speed):

1. resample the record on the current angle estimate (:func:`~gearfault.signals.order_track`);
2. keep the band of +-B orders around the tracked line m in the order spectrum and take the phase psi of that
   analytic signal;
3. the angle at each grid point is psi / (2 pi m), less its mean (the line's own phase); that is the next
   estimate, a sampled-angle :class:`~gearfault.signals.SpeedReference`.

The band must hold the line's phase modulation and exclude its neighbours: on a planetary gearbox seen
from the ring, the mesh lines stand N orders apart (the planet-pass modulation), so the first pass keeps
B = 0.45 N, narrow against the smeared neighbours, and later passes 0.65 N, once the line is sharp. Among the
candidate orders the caller gives (the true orders of the gear's lines, which the angle scale is read from),
the two strongest in the seed's order spectrum (power within half an order) are tracked, and the one whose
line the refined angle gathers best is kept (a fluctuation may smear the strongest line onto a neighbour). The origin of the seed (its revolution 0) is kept on
average; the refined reference counts revolutions from it.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import require_int, require_positive
from gearfault.signals.speed import SpeedReference
from gearfault.signals.synchronous_average import checked_signal, order_track

#: Demodulation band of the first pass and of the later ones, as fractions of the line spacing.
BAND_FRACTIONS = (0.45, 0.65)
#: Angle samples per revolution kept in the refined reference (its correction is band-limited to B orders).
STORED_SAMPLES_PER_REV = 256


@dataclass(frozen=True)
class RefinedSpeed:
    """The result of :func:`refine_speed`.

    Attributes
    ----------
    speed : SpeedReference
        The refined reference: a sampled angle of the seed's shaft (``origin`` "refined tacho" from a tacho,
        "vibration" from a nominal speed), revolution 0 at the seed's.
    tracked_order : float
        The line whose phase gave the angle [orders of the shaft].
    bandwidths_orders : tuple of float
        The half-width of the demodulation band of each pass [orders].
    corrections_rev : tuple of float
        RMS change of the angle made by each pass [rev]; it falls as the passes converge.
    line_share : float
        Share of the power in the first band around the tracked line that lies within two spectral lines
        (2 / revolutions) of it, on the seed's angle [-]: a speed fluctuation smears the line over the band.
    line_share_refined : float
        The same share on the refined angle [-]; it exceeds :attr:`line_share` when the refinement gathered
        the line back.
    followed : bool
        Whether a line could be followed: tracking the wrong line (or slipping cycles) changes the mean speed
        by its orders' ratio, more than half an order's worth from the seed's. When none could, :attr:`speed`
        is the seed itself.
    """

    speed: SpeedReference
    tracked_order: float
    bandwidths_orders: tuple[float, ...]
    corrections_rev: tuple[float, ...]
    line_share: float
    line_share_refined: float
    followed: bool = True

    @property
    def improved(self) -> bool:
        """Whether a line was followed and the refined angle gathers more of it than the seed did."""
        return bool(self.followed and self.line_share_refined > self.line_share)


def _angle_of(ref: SpeedReference, times_s: FloatArray, duration_s: float) -> FloatArray:
    """The shaft angle [rev] of a reference at the given times, from its revolution 0."""
    t_of_rev, total = ref.revolutions(duration_s=duration_s)
    r = np.linspace(0.0, total, max(int(np.ceil(total * 64)), 2))
    return np.interp(times_s, t_of_rev(r), r)


def _from_origin(times: FloatArray, angle: FloatArray) -> tuple[FloatArray, FloatArray]:
    """The samples of an angle that start at angle 0 (a sampled-angle reference counts from its first sample):
    the crossing of 0 interpolated, or extrapolated back at the first step's speed while it stays in the record."""
    if angle[0] < 0:
        k = int(np.searchsorted(angle, 0.0))
        t0 = float(np.interp(0.0, angle[k - 1 : k + 1], times[k - 1 : k + 1]))
        return np.r_[t0, times[k:]], np.r_[0.0, angle[k:]]
    t0 = times[0] - angle[0] * (times[1] - times[0]) / (angle[1] - angle[0])
    if angle[0] > 0 and t0 >= 0:
        return np.r_[t0, times], np.r_[0.0, angle]
    return times, angle


def refine_speed(
    x: FloatArray,
    *,
    fs_hz: float,
    speed: SpeedReference,
    orders: Sequence[float],
    spacing_orders: float,
    n_passes: int = 3,
    name: str = "signal",
) -> RefinedSpeed:
    """The shaft angle from the phase of the strongest of ``orders``, seeded by ``speed``.

    Parameters
    ----------
    x : ndarray, shape (n,)
        The record, finite.
    fs_hz : float
        Its sampling rate [Hz].
    speed : SpeedReference
        The seed: tacho pulses, a nominal speed or a sampled angle, of the shaft whose orders ``orders`` are.
    orders : sequence of float
        Candidate lines, each a true order of a line the record carries (for a planetary gearbox seen from
        the ring: the mesh order Z_r and its planet-pass sidebands Z_r + l N, in carrier orders). The
        strongest in the seed's spectrum is tracked; its order sets the angle scale.
    spacing_orders : float
        Distance to the neighbouring lines [orders] (N on a planetary gearbox), which bounds the
        demodulation band (:data:`BAND_FRACTIONS`).
    n_passes : int
        Passes, 1 to 20 (default 3): the first at the narrow band, the others at the wide one.
    name : str
        The record's name in error messages.

    Returns
    -------
    RefinedSpeed
        The refined reference, the tracked order, the bands and the correction of each pass.

    Raises
    ------
    InputError
        When the signal or the seed is refused (as by :func:`~gearfault.signals.order_track`), ``orders`` is
        empty or holds a value that is not a positive order at least ``spacing_orders`` above 0, the spacing
        is not positive, or ``n_passes`` is out of range.
    """
    a = checked_signal(x, name)
    fs = require_positive(fs_hz, "fs_hz")
    spacing = require_positive(spacing_orders, "spacing_orders")
    passes = require_int(n_passes, "n_passes", minimum=1, maximum=20)
    cands = np.asarray(list(orders), dtype=float)
    if cands.ndim != 1 or cands.size == 0 or not np.all(np.isfinite(cands)) or np.any(cands <= spacing):
        raise InputError(
            f"{name}: orders = {list(orders)!r}: give the orders of one or more lines the record carries, each "
            f"above spacing_orders = {spacing:g} (for a planetary gearbox: the ring's tooth count and its "
            "planet-pass sidebands)"
        )
    duration = (a.size - 1) / fs
    bands = tuple(spacing * (BAND_FRACTIONS[0] if i == 0 else BAND_FRACTIONS[1]) for i in range(passes))
    spr = 1 << int(np.ceil(np.log2(8 * (float(cands.max()) + max(bands)))))
    ot = order_track(a, fs_hz=fs, speed=speed, samples_per_rev=spr, name=name)
    spec = np.fft.fft(ot.signal)
    order_axis = np.fft.fftfreq(spec.size, d=1.0 / spr)
    power = np.abs(spec) ** 2
    # each candidate's power within half an order (a neighbour's line never counts for it); a speed
    # fluctuation may smear the strongest line onto a neighbour, so the two strongest are tried
    strength = np.array([power[np.abs(order_axis - c) < 0.5].sum() for c in cands])
    tried = [_track(a, fs, speed, float(c), bands, spr, duration, name) for c in cands[np.argsort(-strength)[:2]]]
    # tracking a line at the wrong order rescales the angle by the orders' ratio: the mean speed then leaves the
    # seed's by more than half an order's worth, and that candidate is not the line it was taken for
    seed_speed = speed.mean_speed_hz(duration)
    plausible = [r for r in tried if abs(r.speed.mean_speed_hz() / seed_speed - 1) < 0.5 / r.tracked_order]
    best = max(plausible or tried, key=lambda r: r.line_share_refined)
    seed_share = _share(spec, order_axis, best.tracked_order, bands[0])
    if not plausible:  # no line could be followed: the seed stands, and the result says so
        return RefinedSpeed(speed, best.tracked_order, bands, best.corrections_rev, seed_share, seed_share, False)
    return RefinedSpeed(
        best.speed, best.tracked_order, bands, best.corrections_rev, seed_share, best.line_share_refined
    )


def _track(
    a: np.ndarray,
    fs: float,
    speed: SpeedReference,
    tracked: float,
    bands: tuple[float, ...],
    spr: int,
    duration: float,
    name: str,
) -> RefinedSpeed:
    """The passes of :func:`refine_speed` on one line (``line_share`` left NaN)."""
    seed_origin = {"pulses": "refined tacho", "nominal": "vibration"}.get(speed.kind, "refined angle")
    ref, corrections = speed, []
    for band in bands:
        ot = order_track(a, fs_hz=fs, speed=ref, samples_per_rev=spr, name=name)
        t_of_rev, total = ref.revolutions(duration_s=duration, name=name)
        n = ot.signal.size
        phi = np.arange(n) / spr
        spec = np.fft.fft(ot.signal)
        order_axis = np.fft.fftfreq(n, d=1.0 / spr)
        spec[np.abs(order_axis - tracked) > band] = 0.0
        psi = np.unwrap(np.angle(np.fft.ifft(spec)))
        delta = psi / (2 * np.pi * tracked) - phi
        delta -= delta.mean()  # the line's own phase: the seed's origin is kept on average
        corrections.append(float(np.sqrt(np.mean(delta**2))))
        keep = slice(None, None, max(spr // STORED_SAMPLES_PER_REV, 1))
        # past the last whole revolution, the current angle continues, shifted to join the refined one
        tail = np.arange(n / spr, total, 1.0 / STORED_SAMPLES_PER_REV)
        times = np.r_[t_of_rev(phi[keep]), t_of_rev(tail)]
        angle = np.r_[(phi + delta)[keep], tail + delta[-1]]
        ok = np.concatenate([[True], np.diff(angle) > 0])  # a phase slip at the record's ends: drop the sample
        times, angle = _from_origin(times[ok], angle[ok])
        ref = SpeedReference.from_angle(times, angle, shaft=speed.shaft, origin=seed_origin)
    ot = order_track(a, fs_hz=fs, speed=ref, samples_per_rev=spr, name=name)
    spec = np.fft.fft(ot.signal)
    refined_share = _share(spec, np.fft.fftfreq(spec.size, d=1.0 / spr), tracked, bands[0])
    return RefinedSpeed(ref, tracked, bands, tuple(corrections), float("nan"), refined_share)


def _share(spec: np.ndarray, order_axis: np.ndarray, order: float, band: float) -> float:
    """Share of the power within +-``band`` of ``order`` that lies in the line's own two bins either side (a
    line smeared by a speed fluctuation spreads over the band)."""
    power = np.abs(spec) ** 2
    near = np.abs(order_axis - order)
    step = float(order_axis[1] - order_axis[0])
    in_band = max(float(power[near <= band].sum()), float(np.finfo(float).tiny))
    return float(power[near <= 2.01 * step].sum() / in_band)

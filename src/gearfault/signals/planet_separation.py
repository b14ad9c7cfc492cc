"""McFadden planet separation: windowed synchronous averages per planet and for the sun.

A ring-top sensor hears each planet mostly while that planet passes beneath it.
McFadden (1991, 1994) therefore averages each planet separately: the signal is
taken only inside a window around the moments planet n passes the sensor,
mapped to the angle of that planet relative to the carrier (the planet turns
Z_r / Z_p times per carrier revolution, ring fixed) and accumulated, weighted by
the window, over many carrier revolutions. The sun average does the same on the
sun's angle relative to the carrier (Z_r / Z_s turns per carrier revolution),
shifting each planet's window by that planet's position so that one sun tooth
lands in one place whichever planet it meets.

The average of planet n at planet angle u is

    sum_j w_n(t_j) x(t_j) / sum_j w_n(t_j)   over all t_j with theta_pc(t_j) = u (mod 1),

and the same with the sun angle for the sun. A Hann (or Tukey) window removes
the errors that a rectangular window's edges cause (McFadden 1994). The default
width, 1/N carrier revolution, gives each planet its own sector of the ring and
covers about Z_r / (N Z_p) planet revolutions per passage (1.01 for 23/24/73),
so every planet tooth is seen on every carrier revolution.

Angles are in revolutions. The carrier angle starts at the speed reference's
first pulse, and each planet's angle starts with it: the tooth numbering on a
planet is arbitrary, only its fault's *location* on the planet angle is
compared between records.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import require_choice, require_int, require_positive, require_real
from gearfault.signals.speed import SpeedReference
from gearfault.signals.synchronous_average import (
    INTERPOLATIONS,
    Interpolation,
    check_grid,
    checked_signal,
    resample_at,
)

Window = Literal["hann", "tukey", "rectangular"]
WINDOWS: tuple[str, ...] = ("hann", "tukey", "rectangular")


@dataclass(frozen=True)
class PlanetSeparatedAverages:
    """Result of :func:`planet_separation`.

    Attributes
    ----------
    planets : ndarray, shape (n_planets, samples_per_planet_rev)
        Windowed average of each planet over one revolution relative to the carrier, in the unit of the
        signal; ``samples_per_planet_rev = n_teeth_planet * samples_per_tooth``.
    planet_angle_rev : ndarray, shape (samples_per_planet_rev,)
        Planet angle relative to the carrier [rev], 0 to 1.
    sun : ndarray, shape (samples_per_sun_rev,)
        Windowed average of the sun over one revolution relative to the carrier, in the unit of the signal;
        ``samples_per_sun_rev = n_teeth_sun * samples_per_tooth``.
    sun_angle_rev : ndarray, shape (samples_per_sun_rev,)
        Sun angle relative to the carrier [rev], 0 to 1.
    planet_weight : ndarray, shape (n_planets, samples_per_planet_rev)
        Sum of window weights behind each planet-average sample (a coverage map) [-].
    sun_weight : ndarray, shape (samples_per_sun_rev,)
        Sum of window weights behind each sun-average sample, over all planets [-].
    carrier_revs : float
        Carrier revolutions used [rev].
    window : str
        The window, one of :data:`WINDOWS`.
    window_width_rev : float
        Window width [rev] (carrier revolutions).
    n_teeth_planet : int
        Planet tooth number Z_p: the planet orders of the tooth mesh.
    n_teeth_sun : int
        Sun tooth number Z_s: the sun orders of the tooth mesh.
    """

    planets: FloatArray
    planet_angle_rev: FloatArray
    sun: FloatArray
    sun_angle_rev: FloatArray
    planet_weight: FloatArray
    sun_weight: FloatArray
    carrier_revs: float
    window: str
    window_width_rev: float
    n_teeth_planet: int
    n_teeth_sun: int

    def planet_residuals(self, *, n_harmonics: int | None = None, n_sidebands: int = 1) -> FloatArray:
        """Each planet average less its tooth-mesh orders k Z_p +- n_sidebands (k = 1..n_harmonics) and its mean.

        What is left is the planet's local, non-mesh content, where a tooth fault shows. The orders are per
        planet revolution relative to the carrier.

        Parameters
        ----------
        n_harmonics : int, optional
            Tooth-mesh harmonics removed, >= 1; None (default) removes every one the average holds (to its
            Nyquist order, samples_per_tooth / 2 harmonics): a band-passed record holds none above the band's
            edge, and a real gearbox carries far more than three.
        n_sidebands : int
            Orders removed either side of each harmonic, >= 0.

        Returns
        -------
        ndarray, shape (n_planets, samples_per_planet_rev)
            The residual of each planet, in the unit of the signal.

        Raises
        ------
        InputError
            When ``n_harmonics`` or ``n_sidebands`` is not an integer in its range.
        """
        return np.vstack([_without_mesh(p, self.n_teeth_planet, n_harmonics, n_sidebands) for p in self.planets])

    def sun_residual(self, *, n_harmonics: int | None = None, n_sidebands: int = 1) -> FloatArray:
        """The sun average less its tooth-mesh orders k Z_s +- n_sidebands and its mean.

        Parameters
        ----------
        n_harmonics : int, optional
            As for :meth:`planet_residuals` (every harmonic by default), in sun orders relative to the carrier.
        n_sidebands : int
            As for :meth:`planet_residuals`.

        Returns
        -------
        ndarray, shape (samples_per_sun_rev,)
            The sun's residual, in the unit of the signal.

        Raises
        ------
        InputError
            As for :meth:`planet_residuals`.
        """
        return _without_mesh(self.sun, self.n_teeth_sun, n_harmonics, n_sidebands)


def _without_mesh(avg: FloatArray, z: int, n_harmonics: int | None, n_sidebands: int) -> FloatArray:
    ns = require_int(n_sidebands, "n_sidebands", minimum=0)
    c = np.fft.rfft(avg)
    o = np.arange(c.size)
    # every harmonic the average holds (to its Nyquist order), unless a count is given
    kk = max(1, (c.size - 1) // z) if n_harmonics is None else require_int(n_harmonics, "n_harmonics", minimum=1)
    drop = o == 0
    for k in range(1, kk + 1):
        drop |= np.abs(o - k * z) <= ns
    return np.fft.irfft(np.where(drop, 0, c), n=avg.size)


def _weights(distance_rev: FloatArray, width_rev: float, window: str) -> FloatArray:
    """Window weight of a planet at ``distance_rev`` carrier revolutions from the sensor."""
    d = np.mod(distance_rev + 0.5, 1.0) - 0.5  # in [-0.5, 0.5)
    u = d / width_rev + 0.5  # 0..1 inside the window
    inside = (u >= 0) & (u <= 1)
    if window == "rectangular":
        w = np.ones_like(u)
    elif window == "hann":
        w = np.sin(np.pi * u) ** 2
    else:  # Tukey, cosine tapers over a quarter of the width at each end
        import scipy.signal  # imported where used (docs/CONVENTIONS.md, Imports)

        w = scipy.signal.windows.tukey(1025, alpha=0.5)[np.clip(np.round(u * 1024).astype(int), 0, 1024)]
    return np.where(inside, w, 0.0)


def _accumulate(values: FloatArray, weights: FloatArray, index: np.ndarray, n: int) -> tuple[FloatArray, FloatArray]:
    num = np.bincount(index, weights=weights * values, minlength=n)
    den = np.bincount(index, weights=weights, minlength=n)
    return num, den


def planet_separation(
    x: FloatArray,
    *,
    fs_hz: float,
    n_teeth_sun: int,
    n_teeth_planet: int,
    n_teeth_ring: int,
    planet_angles_rad: Sequence[float],
    speed: SpeedReference,
    sensor_angle_rad: float = 0.0,
    window: Window = "hann",
    window_width_rev: float | None = None,
    samples_per_tooth: int = 128,
    interpolation: Interpolation = "cubic",
    max_speed_jump: float = 0.2,
    name: str = "signal",
) -> PlanetSeparatedAverages:
    """Windowed synchronous averages of each planet and of the sun (McFadden 1991, 1994).

    Parameters
    ----------
    x : ndarray, shape (n,)
        Signal of a sensor fixed to the ring, sampled at ``fs_hz``.
    fs_hz : float
        Sampling rate [Hz].
    n_teeth_sun, n_teeth_planet, n_teeth_ring : int
        Tooth numbers (ring fixed), each >= 3.
    planet_angles_rad : sequence of float
        Planet positions on the carrier [rad], in its sense of rotation; one per planet.
    speed : SpeedReference
        Revolutions of the *carrier* (a sun tacho carried over with ``speed.on_shaft("carrier", ratio=(Z_s +
        Z_r)/Z_s)``).
    sensor_angle_rad : float
        Carrier angle [rad], counted from the speed reference's r = 0, at which a planet at position 0 is
        beneath the sensor (planet n at position psi_n passes at ``sensor_angle_rad - psi_n``); unknown on
        most rigs, found by trying a few and keeping the one with the most mesh energy (D'Elia et al.).
    window : {"hann", "tukey", "rectangular"}
        One of :data:`WINDOWS`: the weight of a planet against its distance from the sensor.
    window_width_rev : float, optional
        Window width [rev] (carrier revolutions), in (0, 1]; default 1/N.
    samples_per_tooth : int
        Angle-grid points per tooth of the averaged gear, 4 to 65536.
    interpolation, max_speed_jump
        As for :func:`~gearfault.signals.synchronous_average.synchronous_average`.
    name : str
        Name of the recording in error messages.

    Returns
    -------
    PlanetSeparatedAverages
        The planet and sun averages, their angle grids and window weights, and the settings used.

    Raises
    ------
    InputError
        When a number is out of range, ``planet_angles_rad`` is not a finite 1-D sequence, ``window`` or
        ``interpolation`` is unknown, ``speed`` is not a :class:`SpeedReference` of the carrier or refuses
        the record, the signal is not a finite 1-D array of 4+ samples, the record covers fewer than 2 carrier
        revolutions, the grid has too many points per sample, or some planet or sun angle has no window
        weight (record too short or window too narrow).
    """
    a = np.asarray(x, dtype=float)
    fs = require_positive(fs_hz, "fs_hz")
    zs = require_int(n_teeth_sun, "n_teeth_sun", minimum=3)
    zp = require_int(n_teeth_planet, "n_teeth_planet", minimum=3)
    zr = require_int(n_teeth_ring, "n_teeth_ring", minimum=3)
    psi = np.asarray(planet_angles_rad, dtype=float)
    if psi.ndim != 1 or psi.size < 1 or not np.all(np.isfinite(psi)):
        raise InputError(f"planet_angles_rad = {planet_angles_rad!r}: need one finite angle per planet")
    psi = np.mod(psi, 2 * np.pi)  # any angle names a position; the sun's resampling needs them in [0, 2 pi)
    n_pl = psi.size
    require_choice(window, WINDOWS, "window")
    require_choice(interpolation, INTERPOLATIONS, "interpolation")
    width = 1.0 / n_pl if window_width_rev is None else require_positive(window_width_rev, "window_width_rev")
    if width > 1:
        raise InputError(f"window_width_rev = {width}: must be in (0, 1] carrier revolutions")
    spt = require_int(samples_per_tooth, "samples_per_tooth", minimum=4, maximum=1 << 16)
    sensor = require_real(sensor_angle_rad, "sensor_angle_rad") / (2 * np.pi)
    if not isinstance(speed, SpeedReference):
        raise InputError(f"{name}: speed = {speed!r}: pass a gearfault.signals.SpeedReference of the carrier")
    if speed.shaft != "carrier":
        raise InputError(
            f"{name}: planet separation counts carrier revolutions, but the speed reference is of the {speed.shaft!r}; "
            "carry it over with speed.on_shaft('carrier', ratio=speed_ratio(gearset, shaft, 'carrier'))"
        )
    a = checked_signal(a, name)
    t_of_rev, revs = speed.revolutions(duration_s=(a.size - 1) / fs, max_speed_jump=max_speed_jump, name=name)
    ref = speed.describe(a.size / fs)
    if revs < 2:
        raise InputError(
            f"{name}: the record covers {revs:.2f} carrier revolutions; planet separation needs at least 2 "
            f"(revolutions counted from {ref}): record longer, or check the speed reference"
        )
    check_grid(revs * zr * spt * (1 + n_pl), a.size, name, what="planet separation", reference=ref)

    # planets: one grid in planet angle, shared by every planet (all turn alike relative to the carrier)
    spp = zp * spt
    m = int(np.floor(revs * zr / zp * spp))
    j = np.arange(m)
    r_carrier = j / spp * zp / zr
    y = resample_at(a, t_of_rev(r_carrier) * fs, interpolation=interpolation)
    planets, pw = np.empty((n_pl, spp)), np.empty((n_pl, spp))
    for n, ps in enumerate(psi):
        w = _weights(r_carrier + ps / (2 * np.pi) - sensor, width, window)
        num, den = _accumulate(y, w, j % spp, spp)
        planets[n], pw[n] = num / np.where(den > 0, den, 1.0), den
    # sun: the sun tooth in contact with planet n sits at sun angle theta_sc - psi_n; resample per planet
    sps = zs * spt
    msun = int(np.floor((revs - 1.0) * zr / zs * sps))
    js = np.arange(msun)
    num_s, den_s = np.zeros(sps), np.zeros(sps)
    for ps in psi:
        r_c = (js / sps + ps / (2 * np.pi)) * zs / zr  # carrier revolutions at which sun angle - psi_n = js/sps
        ok = r_c <= revs
        ys = resample_at(a, t_of_rev(r_c[ok]) * fs, interpolation=interpolation)
        w = _weights(r_c[ok] + ps / (2 * np.pi) - sensor, width, window)
        nu, de = _accumulate(ys, w, js[ok] % sps, sps)
        num_s += nu
        den_s += de
    for what, den in (("planet", pw.min(axis=0)), ("sun", den_s)):
        if np.any(den <= 0):
            raise InputError(
                f"{name}: the {what} average has angles no window covered ({revs:.1f} carrier revolutions, window "
                f"{width:g} rev); record longer or widen window_width_rev"
            )
    return PlanetSeparatedAverages(
        planets=planets,
        planet_angle_rev=np.arange(spp) / spp,
        sun=num_s / den_s,
        sun_angle_rev=np.arange(sps) / sps,
        planet_weight=pw,
        sun_weight=den_s,
        carrier_revs=float(revs),
        window=window,
        window_width_rev=float(width),
        n_teeth_planet=zp,
        n_teeth_sun=zs,
    )


def planet_pass_angle(average: FloatArray, *, n_planets: int, mesh_order: float) -> tuple[float, float]:
    """Where a planet passes beneath a ring sensor, from the envelope of the mesh band over a carrier revolution.

    A sensor on the ring hears each planet's meshes loudest while the planet passes beneath it, so the
    envelope of the mesh band in the one-revolution carrier TSA rises N times a revolution. The phase of the
    envelope's order N gives the carrier angle of the passes, modulo 1 / N revolution: which pass is planet 0's
    cannot be told from equally spaced planets (the answer is the one in [0, 2 pi / N)), which only relabels the
    planets, consistently when every record is aligned to one reference.

    Parameters
    ----------
    average : ndarray, shape (samples_per_rev,)
        The one-revolution carrier TSA, revolution 0 at the speed reference's origin.
    n_planets : int
        N, >= 1.
    mesh_order : float
        The mesh order in carrier orders (Z_r); orders below half of it are left out of the envelope.

    Returns
    -------
    angle_rad : float
        Carrier angle of a planet pass, in [0, 2 pi / N) [rad]: a ``sensor_angle_rad`` for planet separation.
    depth : float
        The envelope's order-N amplitude over its mean [-]: near 0, the passes cannot be heard and the angle
        means little.

    Raises
    ------
    InputError
        If the average is not 1-D with at least 4 N samples per revolution, or the counts are invalid.
    """
    n = require_int(n_planets, "n_planets", minimum=1)
    x = np.asarray(average, dtype=float)
    if x.ndim != 1 or x.size < 4 * n or not np.all(np.isfinite(x)):
        raise InputError(f"average of shape {x.shape}: need a finite 1-D average of {4 * n} samples or more")
    c = np.fft.fft(x)
    orders = np.fft.fftfreq(x.size, d=1.0 / x.size)
    c[orders < float(mesh_order) / 2] = 0.0  # the mesh band alone, one-sided: the analytic signal
    env = np.abs(np.fft.ifft(2 * c)) ** 2
    e = np.fft.rfft(env)
    depth = float(2 * abs(e[n]) / abs(e[0])) if abs(e[0]) > 0 else 0.0
    angle = float(np.mod(-np.angle(e[n]) / n, 2 * np.pi / n))
    return angle, depth

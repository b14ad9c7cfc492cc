"""From the mesh forces of a planetary gearbox to the acceleration of a ring-top sensor.

Two routes carry each planet's mesh forces to a sensor on the ring at angle ``sensor_angle_rad``:

- **round the ring**: the ring-planet mesh force enters the ring under planet n and travels to the sensor both
  ways round, losing ``exp(-arc / decay)`` on each; :func:`ring_path_weight` is the sum of the two,
  ``w(phi) = exp(-phi / phi_0) + exp(-(2 pi - phi) / phi_0)`` with ``phi`` the angle from the sensor to the planet
  (0 <= phi < 2 pi), 1 + exp(-2 pi / phi_0) beneath the sensor. As the carrier turns, each planet's weight
  rises and falls once per revolution: McFadden & Smith's (1985) modulation, from which only the carrier orders
  that are multiples of N survive the sum over equally spaced planets. Waves of higher frequency die out sooner
  round a ring, so each structural mode has its own decay angle (:attr:`HousingMode.path_decay_rad`): a planet far
  from the sensor is heard in the low modes only, and the spectrum at the sensor changes as the planets go round;
- **through the bearings and the housing**: a planet's pin carries the sum of its two mesh forces (the rotational
  model's constraint force), the carrier sums the pins' forces and its bearings pass the resultant to the
  housing. :func:`bearing_path_force` is that resultant's component along the sensor's axis, the same for every
  planet position but turning with the carrier.

The housing answers the force at the sensor with a sum of structural modes (:class:`HousingMode`), each an
accelerance ``g_j s^2 / (s^2 + 2 zeta_j w_j s + w_j^2)`` [(m/s^2)/N], discretised by the bilinear transform with
its resonance pre-warped to the exact frequency (:func:`housing_response`). Mesh harmonics that fall near a mode
are amplified by up to 1/(2 zeta_j): the spectrum at the sensor is shaped by the structure, as measured ones are.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import require_positive


@dataclass(frozen=True, slots=True)
class HousingMode:
    """One structural mode of the gearbox housing as seen at the sensor.

    Parameters
    ----------
    frequency_hz : float
        Natural frequency [Hz].
    damping_ratio : float
        Modal damping ratio [-], in (0, 1).
    gain_m_s2_per_n : float
        Modal accelerance gain g_j [(m/s^2)/N]: the acceleration per newton far above the resonance (one over the
        mode's effective mass at the sensor).
    path_decay_rad : float
        Angle over which a ring-mesh force's contribution to this mode falls by 1/e on its way round the ring to
        the sensor [rad] (:func:`ring_path_weight`).

    Raises
    ------
    InputError
        If the frequency or gain is not positive, or the damping ratio is not in (0, 1).
    """

    frequency_hz: float
    damping_ratio: float
    gain_m_s2_per_n: float
    path_decay_rad: float = 1.0

    def __post_init__(self) -> None:
        require_positive(self.frequency_hz, "housing mode frequency_hz")
        require_positive(self.gain_m_s2_per_n, "housing mode gain_m_s2_per_n")
        require_positive(self.path_decay_rad, "housing mode path_decay_rad")
        if not 0.0 < self.damping_ratio < 1.0:
            raise InputError(f"housing mode damping_ratio = {self.damping_ratio!r}: must lie in (0, 1), e.g. 0.02")

    def accelerance(self, frequency_hz: FloatArray) -> FloatArray:
        """The mode's accelerance at real frequencies.

        Parameters
        ----------
        frequency_hz : ndarray
            Frequencies [Hz].

        Returns
        -------
        ndarray of complex
            ``g (i w)^2 / ((i w)^2 + 2 zeta w_j i w + w_j^2)`` [(m/s^2)/N].
        """
        s = 2j * np.pi * np.asarray(frequency_hz, dtype=float)
        w = 2 * np.pi * self.frequency_hz
        return self.gain_m_s2_per_n * s**2 / (s**2 + 2 * self.damping_ratio * w * s + w**2)


def ring_path_weight(angle_rad: FloatArray, *, decay_rad: float) -> FloatArray:
    """Transmission weight round the ring from a planet at ``angle_rad`` from the sensor, both ways.

    Parameters
    ----------
    angle_rad : ndarray
        Angle from the sensor to the planet [rad], any real value (taken modulo 2 pi).
    decay_rad : float
        Angle over which the vibration falls by 1/e along the ring [rad].

    Returns
    -------
    ndarray
        ``exp(-phi / phi_0) + exp(-(2 pi - phi) / phi_0)`` [-], of the shape of ``angle_rad``.

    Raises
    ------
    InputError
        If ``decay_rad`` is not positive.
    """
    phi0 = require_positive(decay_rad, "ring_path_decay_rad")
    phi = np.mod(np.asarray(angle_rad, dtype=float), 2 * math.pi)
    return np.exp(-phi / phi0) + np.exp(-(2 * math.pi - phi) / phi0)


def bearing_path_force(
    sun_forces: FloatArray,
    ring_forces: FloatArray,
    planet_angle_rad: FloatArray,
    *,
    pressure_angle_sun_rad: float,
    pressure_angle_ring_rad: float,
) -> FloatArray:
    """The carrier-bearing force along the sensor's axis: the sum over planets of each pin's two mesh forces.

    Parameters
    ----------
    sun_forces, ring_forces : ndarray, shape (N, n)
        Sun-planet and ring-planet mesh forces of each planet along their lines of action [N].
    planet_angle_rad : ndarray, shape (N, n)
        Each planet's angle from the sensor [rad].
    pressure_angle_sun_rad, pressure_angle_ring_rad : float
        Operating pressure angles of the two meshes [rad]: the lines of action lean by them from the tangent.

    Returns
    -------
    ndarray, shape (n,)
        ``sum_n F_sn cos(phi_n + pi/2 - a_s) + F_rn cos(phi_n + pi/2 + a_r)`` [N]: the tangential forces' resultant
        projected on the sensor's radial axis.
    """
    phi = np.asarray(planet_angle_rad, dtype=float)
    return np.sum(
        np.asarray(sun_forces) * np.cos(phi + math.pi / 2 - pressure_angle_sun_rad)
        + np.asarray(ring_forces) * np.cos(phi + math.pi / 2 + pressure_angle_ring_rad),
        axis=0,
    )


def housing_response(
    forces_n: FloatArray | Sequence[FloatArray], *, fs_hz: float, modes: Sequence[HousingMode]
) -> FloatArray:
    """The housing's acceleration at the sensor: the sum of its modes' responses to the forces that excite them.

    Parameters
    ----------
    forces_n : ndarray, shape (n,), or sequence of ndarray
        Force at the sensor's point [N], sampled at ``fs_hz``: one for every mode, or one per mode (what reaches
        each mode along its own path). Its mean does not excite an accelerance.
    fs_hz : float
        Sampling rate [Hz]; every mode must lie below fs/2.
    modes : sequence of HousingMode
        The structural modes.

    Returns
    -------
    ndarray, shape (n,)
        Acceleration [m/s^2]; each mode a second-order section (bilinear transform, resonance pre-warped), run
        causally from rest.

    Raises
    ------
    InputError
        If there is no mode, a mode is at or above fs/2, or the forces are not one per mode.
    """
    fs = require_positive(fs_hz, "fs_hz")
    if not modes:
        raise InputError("housing modes: give at least one structural mode")
    per_mode = np.atleast_2d(np.asarray(forces_n, dtype=float))
    if per_mode.shape[0] == 1:
        per_mode = np.repeat(per_mode, len(modes), axis=0)
    if per_mode.shape[0] != len(modes):
        raise InputError(f"housing_response: {per_mode.shape[0]} force signals for {len(modes)} modes")
    import scipy.signal  # imported where used (docs/CONVENTIONS.md, Imports)

    out = np.zeros(per_mode.shape[1])
    for mode, x in zip(modes, per_mode, strict=True):
        if mode.frequency_hz >= fs / 2:
            raise InputError(
                f"housing mode at {mode.frequency_hz:g} Hz: at or above the simulation's Nyquist frequency {fs / 2:g} Hz"
            )
        w = 2 * fs * math.tan(math.pi * mode.frequency_hz / fs)  # pre-warped, so the resonance lands on w_j
        b, a = scipy.signal.bilinear([mode.gain_m_s2_per_n, 0.0, 0.0], [1.0, 2 * mode.damping_ratio * w, w * w], fs=fs)
        out += scipy.signal.lfilter(b, a, x - x.mean())
    return out

"""Surface pitting as a decaying sinusoidal force pulse (thesis section 3.2.1.3, eqs 3.43-3.45).

The pit adds ``k_h f x(t)`` to the mesh force whenever it passes through contact,
where ``k_h`` is the Hertzian stiffness per unit width, ``f`` the pit width along
the face and ``x(t)`` the pulse of eq 3.43 with height ``k`` (a length),

``x(t) = k / sqrt(1 - z**2) exp(-z w0 t) sin(sqrt(1 - z**2) w0 t + asin(2 z sqrt(1 - z**2)))``,

``w0 = pi / dt`` and pulse width ``dt = b / v_a``: the pit length b along the
profile over the sliding velocity v_a at the pit (the difference of the two
flank velocities at the contact point), ``v_a = (w_1 + w_2) |s - s_P|``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from gearfault.core.errors import GeometryError, InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import require_in_open_interval, require_int, require_positive
from gearfault.gears.mesh_stiffness import hertz_stiffness_per_width
from gearfault.gears.spur_pair import SpurPair


@dataclass(frozen=True, slots=True)
class ToothPitting:
    """A pit on one pinion tooth flank.

    The dimensions are checked against a gear pair by :meth:`check`.

    Parameters
    ----------
    radius_m : float
        Radius on the pinion where the pit sits [m]; must lie on the active profile
        and off the pitch circle (no sliding there).
    length_m : float
        Pit length b along the profile [m].
    width_m : float
        Pit width f along the face [m]; at most the face width.
    height_m : float
        Pulse height k of eq 3.43 [m].
    damping_ratio : float
        Damping ratio of the pulse [-], in (0, 1).
    tooth : int
        Index of the pitted pinion tooth (0 enters mesh at pinion angle 0).

    Raises
    ------
    InputError
        If a dimension is not > 0, the damping ratio lies outside (0, 1) or ``tooth`` is not an integer >= 0.
    """

    radius_m: float
    length_m: float
    width_m: float
    height_m: float
    damping_ratio: float = 0.1
    tooth: int = 0

    def __post_init__(self) -> None:
        for key in ("radius_m", "length_m", "width_m", "height_m"):
            require_positive(getattr(self, key), f"pitting {key}")
        require_in_open_interval(self.damping_ratio, "pitting damping_ratio", 0.0, 1.0)
        require_int(self.tooth, "pitting tooth", minimum=0)

    def check(self, pair: SpurPair) -> None:
        """Check the pit against the gear pair's geometry.

        Parameters
        ----------
        pair : SpurPair
            The gear pair whose pinion carries the pit.

        Raises
        ------
        InputError
            If the pit is wider than the face, its tooth is not below Z_1, or it is not shorter than the path of
            contact (``contact_length_m``).
        GeometryError
            If ``radius_m`` lies outside the active profile, from the start-of-contact radius to the tip radius.
        """
        if self.width_m > pair.face_width_m:
            raise InputError(
                f"pitting width_m = {self.width_m * 1e3:.3f} mm is larger than the tooth: the face width is "
                f"{pair.face_width_m * 1e3:.3f} mm"
            )
        if self.tooth >= pair.n_teeth_pinion:
            raise InputError(
                f"pitting tooth = {self.tooth}: must be below the pinion tooth count {pair.n_teeth_pinion}"
            )
        r_lo = math.hypot(pair.base_radius(1), pair.contact_start_m)
        r_hi = pair.tip_radius(1)
        if not r_lo <= self.radius_m <= r_hi:
            raise GeometryError(
                f"pitting radius_m = {self.radius_m * 1e3:.3f} mm: must lie on the active profile of the pinion, "
                f"[{r_lo * 1e3:.3f}, {r_hi * 1e3:.3f}] mm"
            )
        active_len = pair.contact_length_m
        if self.length_m >= active_len:
            raise InputError(
                f"pitting length_m = {self.length_m * 1e3:.3f} mm: must be shorter than the active profile "
                f"({active_len * 1e3:.3f} mm)"
            )

    def position_m(self, pair: SpurPair) -> float:
        """Position of the pit on T1T2, from T1.

        Parameters
        ----------
        pair : SpurPair
            The pair; its pinion base radius is used.

        Returns
        -------
        float
            ``sqrt(radius**2 - r_b1**2)`` [m].
        """
        return math.sqrt(self.radius_m**2 - pair.base_radius(1) ** 2)

    def sliding_velocity_m_s(self, pair: SpurPair, pinion_speed_rad_s: float) -> float:
        """Sliding velocity at the pit, (w_1 + w_2) |s - s_P|.

        Parameters
        ----------
        pair : SpurPair
            The pair, for its gear ratio and pitch point.
        pinion_speed_rad_s : float
            Pinion speed w_1 [rad/s]; the gear turns at w_1 / gear ratio.

        Returns
        -------
        float
            v_a [m/s].
        """
        w1 = pinion_speed_rad_s
        w2 = w1 / pair.gear_ratio
        return (w1 + w2) * abs(self.position_m(pair) - pair.pitch_point_m)

    def pulse_width_s(self, pair: SpurPair, pinion_speed_rad_s: float) -> float:
        """Pulse width dt = b / v_a.

        Parameters
        ----------
        pair : SpurPair
            The gear pair carrying the pit.
        pinion_speed_rad_s : float
            Angular speed of the pinion [rad/s].

        Returns
        -------
        float
            dt [s].

        Raises
        ------
        GeometryError
            If the pulse would last a mesh period or longer (a pit at or near the pitch circle).
        """
        v = self.sliding_velocity_m_s(pair, pinion_speed_rad_s)
        mesh_period = 2 * math.pi / (pinion_speed_rad_s * pair.n_teeth_pinion)
        if v * mesh_period <= self.length_m:
            raise GeometryError(
                f"pitting radius_m = {self.radius_m * 1e3:.3f} mm is (nearly) on the pitch circle "
                f"({math.hypot(pair.base_radius(1), pair.pitch_point_m) * 1e3:.3f} mm): the sliding velocity "
                f"{v:.3g} m/s gives a pulse longer than a mesh period; move the pit towards the root or the tip"
            )
        return self.length_m / v

    def contact_angle_rad(self, pair: SpurPair) -> float:
        """Pinion angle at which the pit reaches the contact line (mod 2 pi).

        Parameters
        ----------
        pair : SpurPair
            The pair; the pitted tooth enters contact at 2 pi ``tooth`` / Z_1.

        Returns
        -------
        float
            Pinion angle in [0, 2 pi) [rad].
        """
        z = pair.n_teeth_pinion
        return (2 * math.pi * self.tooth / z + (self.position_m(pair) - pair.contact_start_m) / pair.base_radius(1)) % (
            2 * math.pi
        )

    def force_amplitude_n(self, pair: SpurPair) -> float:
        """k_h f k: the force scale of eq 3.45 (N).

        Parameters
        ----------
        pair : SpurPair
            The pair, for E and nu in the Hertzian stiffness per width k_h.

        Returns
        -------
        float
            Force amplitude [N].
        """
        return hertz_stiffness_per_width(pair.youngs_modulus_pa, pair.poisson_ratio) * self.width_m * self.height_m


def decaying_pulse(t_s: FloatArray, *, height: float, damping_ratio: float, width_s: float) -> FloatArray:
    """The decaying sinusoidal pulse x(t) of eq 3.43; zero for t < 0.

    Parameters
    ----------
    t_s : ndarray
        Time since the pulse starts [s].
    height : float
        Pulse height k, in the unit of the result (a length [m] in eq 3.43).
    damping_ratio : float
        z [-], in (0, 1); not checked here.
    width_s : float
        Pulse width dt [s], giving w0 = pi / dt.

    Returns
    -------
    ndarray
        x(t) in the unit of ``height``, of the shape of ``t_s``.
    """
    t = np.asarray(t_s, dtype=float)
    z = damping_ratio
    w0 = math.pi / width_s
    wd = math.sqrt(1 - z * z) * w0
    phase = math.asin(2 * z * math.sqrt(1 - z * z))
    x = height / math.sqrt(1 - z * z) * np.exp(-z * w0 * t) * np.sin(wd * t + phase)
    return np.where(t >= 0, x, 0.0)

"""Involute geometry of an external spur-gear pair (pinion 1 drives gear 2).

Lengths in metres, angles in radians. Profile shifts follow the usual
convention: tip radius ``m (Z/2 + h_a + x)``, root radius ``m (Z/2 - h_f + x)``,
operating pressure angle from ``inv a' = inv a + 2 tan a (x_1 + x_2)/(Z_1 + Z_2)``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from gearfault.core.errors import GeometryError
from gearfault.core.validation import (
    require_in_open_interval,
    require_int,
    require_positive,
    require_real,
)
from gearfault.gears._line_of_action import LineOfActionMixin
from gearfault.gears.geometry import base_thickness_from_pitch, inverse_involute, involute


@dataclass(frozen=True, slots=True)
class SpurPair(LineOfActionMixin):
    """An external spur-gear pair.

    Methods that take ``gear`` accept 1 for the pinion and 2 for the driven gear. Positions on the line of
    action (``contact_start_m``, ``contact_end_m``, ``pitch_point_m``, the ``s_m`` of :meth:`contact_radii`) are
    measured from T1, the pinion's base tangent point.

    Parameters
    ----------
    n_teeth_pinion : int
        Tooth count Z_1 of the driving pinion (>= 6).
    n_teeth_gear : int
        Tooth count Z_2 of the driven gear (>= 6).
    module_m : float
        Module m [m].
    pressure_angle_rad : float
        Standard pressure angle [rad], in (0, 45 deg).
    face_width_m : float
        Effective face width in contact [m]: the narrower of the two gears.
    profile_shift_pinion : float
        Addendum-modification (profile-shift) coefficient X_1 of the pinion [-], in (-1, 1.5).
    profile_shift_gear : float
        The same coefficient X_2 for gear 2 [-].
    addendum_coefficient : float
        h_a in modules [-]; 1.0 by default and in Table 3.3.
    dedendum_coefficient : float
        h_f in modules [-]: 1.25 by default, 1.4 in Table 3.3.
    youngs_modulus_pa : float
        E [Pa]; 206 GPa steel by default.
    poisson_ratio : float
        nu [-], in (0, 0.5).

    Raises
    ------
    InputError
        If a tooth count is not an integer >= 6, a length, coefficient or E is not > 0, or the pressure angle,
        Poisson's ratio or a profile shift lies outside its interval.
    GeometryError
        If the contact ratio is below 1 or a root radius is not positive.
    """

    n_teeth_pinion: int
    n_teeth_gear: int
    module_m: float
    pressure_angle_rad: float
    face_width_m: float
    profile_shift_pinion: float = 0.0
    profile_shift_gear: float = 0.0
    addendum_coefficient: float = 1.0
    dedendum_coefficient: float = 1.25
    youngs_modulus_pa: float = 2.06e11
    poisson_ratio: float = 0.3

    def __post_init__(self) -> None:
        for key in ("n_teeth_pinion", "n_teeth_gear"):
            object.__setattr__(self, key, require_int(getattr(self, key), key, minimum=6))
        for key in ("module_m", "face_width_m", "addendum_coefficient", "dedendum_coefficient", "youngs_modulus_pa"):
            object.__setattr__(self, key, require_positive(getattr(self, key), key))
        a = require_real(self.pressure_angle_rad, "pressure_angle_rad")
        require_in_open_interval(math.degrees(a), "pressure_angle (deg)", 0.0, 45.0, unit="deg")
        require_in_open_interval(self.poisson_ratio, "poisson_ratio", 0.0, 0.5)
        for key in ("profile_shift_pinion", "profile_shift_gear"):
            require_in_open_interval(getattr(self, key), key, -1.0, 1.5)
        if self.contact_ratio < 1.0:
            raise GeometryError(
                f"contact ratio = {self.contact_ratio:.4f}: must be >= 1 for continuous meshing (contact length "
                f"{self.contact_length_m * 1e3:.3f} mm < base pitch {self.base_pitch_m * 1e3:.3f} mm); "
                "increase the addendum or reduce the profile shifts"
            )
        for gear in (1, 2):
            if self.root_radius(gear) <= 0:
                raise GeometryError(f"root radius of gear {gear} is not positive: check dedendum_coefficient")

    # ------------------------------------------------------------ radii
    def _z_x(self, gear: int) -> tuple[int, float]:
        return (
            (self.n_teeth_pinion, self.profile_shift_pinion)
            if gear == 1
            else (self.n_teeth_gear, self.profile_shift_gear)
        )

    def pitch_radius(self, gear: int) -> float:
        """Reference (generating) pitch radius ``m Z / 2``.

        Parameters
        ----------
        gear : int
            1 (pinion) or 2.

        Returns
        -------
        float
            Pitch radius [m].
        """
        z, _ = self._z_x(gear)
        return self.module_m * z / 2

    def base_radius(self, gear: int) -> float:
        """Base radius, the reference pitch radius times the cosine of the standard pressure angle.

        Parameters
        ----------
        gear : int
            Which gear: 1 is the pinion, 2 the driven gear.

        Returns
        -------
        float
            r_b [m].
        """
        return self.pitch_radius(gear) * math.cos(self.pressure_angle_rad)

    def tip_radius(self, gear: int) -> float:
        """Tip radius ``m (Z/2 + h_a + x)``.

        Parameters
        ----------
        gear : int
            The pinion (1) or gear 2.

        Returns
        -------
        float
            Radius of the addendum circle [m].
        """
        z, x = self._z_x(gear)
        return self.module_m * (z / 2 + self.addendum_coefficient + x)

    def root_radius(self, gear: int) -> float:
        """Root radius ``m (Z/2 - h_f + x)``.

        Parameters
        ----------
        gear : int
            Gear number, 1 or 2.

        Returns
        -------
        float
            Radius of the dedendum (root) circle [m].
        """
        z, x = self._z_x(gear)
        return self.module_m * (z / 2 - self.dedendum_coefficient + x)

    def base_thickness(self, gear: int) -> float:
        """Tooth thickness on the base circle.

        From the reference thickness ``m (pi/2 + 2 x tan a)`` on the pitch circle, through
        :func:`~gearfault.gears.geometry.base_thickness_from_pitch`.

        Parameters
        ----------
        gear : int
            1 for the pinion's tooth, 2 for that of the driven gear.

        Returns
        -------
        float
            Circular thickness on the base circle [m].
        """
        _, x = self._z_x(gear)
        s = self.module_m * (math.pi / 2 + 2 * x * math.tan(self.pressure_angle_rad))
        return base_thickness_from_pitch(s, self.pitch_radius(gear), self.pressure_angle_rad)

    # ------------------------------------------------------------ mesh
    @property
    def operating_pressure_angle_rad(self) -> float:
        """Operating pressure angle a' (rad)."""
        xs = self.profile_shift_pinion + self.profile_shift_gear
        if xs == 0.0:
            return self.pressure_angle_rad
        a = self.pressure_angle_rad
        return inverse_involute(involute(a) + 2 * math.tan(a) * xs / (self.n_teeth_pinion + self.n_teeth_gear))

    @property
    def centre_distance_m(self) -> float:
        """Operating centre distance a' (m)."""
        a0 = self.pitch_radius(1) + self.pitch_radius(2)
        return a0 * math.cos(self.pressure_angle_rad) / math.cos(self.operating_pressure_angle_rad)

    @property
    def line_of_action_m(self) -> float:
        """Distance T1T2 between the base tangent points, a' sin a' (m)."""
        return self.centre_distance_m * math.sin(self.operating_pressure_angle_rad)

    @property
    def contact_start_m(self) -> float:
        """Start of contact on T1T2, measured from T1 (the gear tip circle) (m)."""
        return self.line_of_action_m - math.sqrt(self.tip_radius(2) ** 2 - self.base_radius(2) ** 2)

    #: An external pair: gear 2 is not an internal (ring) gear.
    internal_gear = False

    def contact_radii(self, s_m):  # type: ignore[no-untyped-def]
        """Radii of the contact point on gear 1 and gear 2 at position(s) ``s_m`` on T1T2.

        Parameters
        ----------
        s_m : float or array_like
            Position(s) along the line of action, measured from T1 [m].

        Returns
        -------
        r1, r2 : ndarray
            Contact radius on the pinion, ``hypot(r_b1, s)``, and on gear 2, ``hypot(r_b2, T1T2 - s)`` [m], each
            of the shape of ``s_m``.
        """
        s = np.asarray(s_m, dtype=float)
        return np.hypot(self.base_radius(1), s), np.hypot(self.base_radius(2), self.line_of_action_m - s)


def parey_2006_pair(**overrides: float) -> SpurPair:
    """The spur pair of Parey et al. (2006), thesis Table 3.3.

    Z = 20/21, module 10 mm, 20 deg, addendum 1.0 and dedendum 1.4 modules,
    face widths 15/30 mm (15 mm in contact), steel.

    Parameters
    ----------
    **overrides : float
        :class:`SpurPair` fields that replace the table's values (lengths [m], angles [rad], E [Pa]).

    Returns
    -------
    SpurPair
        The pair, validated as any :class:`SpurPair`.
    """
    params = dict(
        n_teeth_pinion=20,
        n_teeth_gear=21,
        module_m=0.01,
        pressure_angle_rad=math.radians(20.0),
        face_width_m=0.015,
        addendum_coefficient=1.0,
        dedendum_coefficient=1.4,
    )
    params.update(overrides)
    return SpurPair(**params)  # type: ignore[arg-type]

"""Quantities shared by every mesh described along its line of action (external pairs and planetary meshes)."""

from __future__ import annotations

import math


class LineOfActionMixin:
    """Derived contact geometry; the class provides ``base_radius(g)``, ``tip_radius(g)``, ``n_teeth_pinion``,
    ``n_teeth_gear``, ``operating_pressure_angle_rad`` and ``contact_start_m`` (which depends on whether gear 2
    is internal). Positions are measured along the line of action from T1, gear 1's base tangent point."""

    __slots__ = ()

    @property
    def contact_end_m(self) -> float:
        """End of contact (the tip circle of gear 1), from T1 (m)."""
        return math.sqrt(self.tip_radius(1) ** 2 - self.base_radius(1) ** 2)  # type: ignore[attr-defined]

    @property
    def pitch_point_m(self) -> float:
        """Position of the pitch point, from T1 (m)."""
        return self.base_radius(1) * math.tan(self.operating_pressure_angle_rad)  # type: ignore[attr-defined]

    @property
    def contact_length_m(self) -> float:
        """Length of the path of contact (m)."""
        return self.contact_end_m - self.contact_start_m  # type: ignore[attr-defined]

    @property
    def base_pitch_m(self) -> float:
        """Base pitch of gear 1, 2 pi r_b1 / Z_1 (m); pi m cos a for standard spur gears."""
        return 2 * math.pi * self.base_radius(1) / self.n_teeth_pinion  # type: ignore[attr-defined]

    @property
    def contact_ratio(self) -> float:
        """Transverse contact ratio: contact length / base pitch."""
        return self.contact_length_m / self.base_pitch_m

    @property
    def gear_ratio(self) -> float:
        """Z_2 / Z_1."""
        return self.n_teeth_gear / self.n_teeth_pinion  # type: ignore[attr-defined]

"""The two meshes of a planetary set as lines of action, for the mesh-stiffness model.

:class:`MeshLine` offers the same interface as :class:`~gearfault.gears.spur_pair.SpurPair`
(gear 1 external, gear 2 external or internal), built from a
:class:`~gearfault.gears.planetary.PlanetaryGearSet`'s base and tip radii and
operating pressure angles, so that :func:`~gearfault.gears.mesh_stiffness.mesh_stiffness_curve`
applies to the sun-planet and ring-planet meshes unchanged.

The Kuang & Yang tooth-stiffness fit needs a module and a pitch radius per gear;
for a set given by radii they are taken on the operating pitch circle,
``R = r_b / cos a'`` and ``m = 2 R / Z``, with zero profile shift. For the
internal ring tooth the fit is applied with the load position mirrored about
the pitch circle (its tip points inwards); Kuang & Yang fitted external teeth
only, so this is an approximation, stated in the artefacts.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np

from gearfault.core.errors import GeometryError
from gearfault.core.validation import require_choice, require_positive
from gearfault.gears._line_of_action import LineOfActionMixin
from gearfault.gears.planetary import PlanetaryGearSet


@dataclass(frozen=True, slots=True)
class MeshLine(LineOfActionMixin):
    """One mesh (gear 1 external, gear 2 external or internal) given by radii along its line of action.

    Built by :func:`planetary_mesh_line` from a gear set; positions ``s`` on the line of action are measured from
    T1, gear 1's base tangent point, and methods taking ``gear`` accept 1 or 2.

    Parameters
    ----------
    n_teeth_pinion : int
        Z_1, teeth of gear 1 (the sun or a planet).
    n_teeth_gear : int
        Z_2, teeth of the mating gear 2.
    base_radii_m : tuple of float
        Base radii (r_b1, r_b2) of gears 1 and 2 [m].
    tip_radii_m : tuple of float
        Tip radii (r_a1, r_a2) [m]; for an internal gear 2 its inner radius.
    pressure_angle_rad : float
        Operating pressure angle a' of this mesh [rad].
    internal_gear : bool
        True if gear 2 is an internal (ring) gear.
    face_width_m : float
        Face width in contact [m], > 0.
    base_thickness_pinion_m : float
        Circular tooth thickness of gear 1 on its base circle [m] (for a crack's beam model).
    youngs_modulus_pa : float
        Young's modulus E of both gears [Pa]; steel's 206 GPa by default.
    poisson_ratio : float
        Their Poisson's ratio nu [-], 0.3 by default.
    profile_shift_pinion : float
        Profile-shift coefficient of gear 1 given to the Kuang & Yang fit [-]; 0 for a set given by radii.
    profile_shift_gear : float
        Gear 2's coefficient for that fit [-], likewise 0.

    Raises
    ------
    InputError
        If the face width is not > 0.
    GeometryError
        If the contact ratio is below 1.
    """

    n_teeth_pinion: int
    n_teeth_gear: int
    base_radii_m: tuple[float, float]
    tip_radii_m: tuple[float, float]
    pressure_angle_rad: float
    internal_gear: bool
    face_width_m: float
    base_thickness_pinion_m: float
    youngs_modulus_pa: float = 2.06e11
    poisson_ratio: float = 0.3
    profile_shift_pinion: float = 0.0
    profile_shift_gear: float = 0.0

    def __post_init__(self) -> None:
        require_positive(self.face_width_m, "face_width_m")
        if self.contact_ratio < 1.0:
            raise GeometryError(f"contact ratio = {self.contact_ratio:.4f}: must be >= 1 for continuous meshing")

    @property
    def operating_pressure_angle_rad(self) -> float:
        """Operating pressure angle (rad)."""
        return self.pressure_angle_rad

    def base_radius(self, gear: int) -> float:
        """Base radius of gear 1 or 2.

        Parameters
        ----------
        gear : int
            1 or 2, an index into ``base_radii_m``.

        Returns
        -------
        float
            r_b [m].
        """
        return self.base_radii_m[gear - 1]

    def tip_radius(self, gear: int) -> float:
        """Tip radius; for the internal gear its inner radius.

        Parameters
        ----------
        gear : int
            Gear 1 or gear 2 of the mesh.

        Returns
        -------
        float
            The entry of ``tip_radii_m`` [m].
        """
        return self.tip_radii_m[gear - 1]

    def pitch_radius(self, gear: int) -> float:
        """Operating pitch radius r_b / cos a'.

        Parameters
        ----------
        gear : int
            Which of the two gears (1 or 2).

        Returns
        -------
        float
            Radius of the operating pitch circle [m].
        """
        return self.base_radius(gear) / math.cos(self.pressure_angle_rad)

    @property
    def module_m(self) -> float:
        """Module on the operating pitch circle of gear 1, 2 R_1 / Z_1 (m)."""
        return 2 * self.pitch_radius(1) / self.n_teeth_pinion

    def root_radius(self, gear: int) -> float:
        """Root radius, taken as the base radius less 0.25 module (for the crack's moment arm).

        Parameters
        ----------
        gear : int
            1 or 2; the same rule is used for an internal gear 2, whose real root lies outside its tip circle.

        Returns
        -------
        float
            ``r_b - 0.25 m`` [m], with m the :attr:`module_m` of gear 1.
        """
        return self.base_radius(gear) - 0.25 * self.module_m

    def base_thickness(self, gear: int) -> float:
        """Tooth thickness of gear 1 on its base circle.

        Parameters
        ----------
        gear : int
            Accepted for the :class:`~gearfault.gears.spur_pair.SpurPair` interface and not used: the value is
            always gear 1's.

        Returns
        -------
        float
            ``base_thickness_pinion_m`` [m].
        """
        return self.base_thickness_pinion_m

    @property
    def line_of_action_m(self) -> float:
        """Distance between the two base tangent points (m)."""
        if self.internal_gear:
            return (self.base_radius(2) - self.base_radius(1)) * math.tan(self.pressure_angle_rad)
        return (self.base_radius(1) + self.base_radius(2)) * math.tan(self.pressure_angle_rad)

    def contact_radii(self, s_m):  # type: ignore[no-untyped-def]
        """Radii of the contact point on gear 1 and gear 2 at position(s) ``s_m`` from T1.

        Parameters
        ----------
        s_m : float or array_like
            Distance(s) from T1 along this mesh's line of action [m].

        Returns
        -------
        r1, r2 : ndarray
            Radius of the contact point on gear 1 and on gear 2 [m], shaped as ``s_m``; for an internal gear 2,
            ``hypot(r_b2, s + T1T2)``.
        """
        s = np.asarray(s_m, dtype=float)
        if self.internal_gear:
            return np.hypot(self.base_radius(1), s), np.hypot(self.base_radius(2), s + self.line_of_action_m)
        return np.hypot(self.base_radius(1), s), np.hypot(self.base_radius(2), self.line_of_action_m - s)

    @property
    def contact_start_m(self) -> float:
        """Start of contact, from T1 (m)."""
        r2 = math.sqrt(self.tip_radius(2) ** 2 - self.base_radius(2) ** 2)
        return r2 - self.line_of_action_m if self.internal_gear else self.line_of_action_m - r2


Mesh = Literal["sun_planet", "planet_sun", "planet_ring"]


def planetary_mesh_line(gearset: PlanetaryGearSet, mesh: Mesh, *, face_width_m: float) -> MeshLine:
    """A mesh of the gear set as a :class:`MeshLine`.

    Parameters
    ----------
    gearset : PlanetaryGearSet
        The gear set: tooth counts, base and tip radii and operating pressure angles. Its planet base thickness
        is used when known, else half the planet's base pitch; the sun's tooth is given the standard thickness
        (half the circular pitch on its operating pitch circle).
    mesh : {"sun_planet", "planet_sun", "planet_ring"}
        "sun_planet" has the sun as gear 1 (for a sun-tooth crack), "planet_sun"
        the planet (for a planet-tooth crack on the sun side), "planet_ring" the
        planet meshing with the internal ring.
    face_width_m : float
        Face width in contact [m].

    Returns
    -------
    MeshLine
        The mesh, with steel's default elastic constants and zero profile shifts.

    Raises
    ------
    InputError
        If ``mesh`` is not one of the three names or the face width is not > 0.
    GeometryError
        If the mesh's contact ratio is below 1.
    """
    require_choice(mesh, ("sun_planet", "planet_sun", "planet_ring"), "mesh")
    g = gearset
    zs, zp, zr = g.n_teeth_sun, g.n_teeth_planet, g.n_teeth_ring
    if g.planet_base_thickness_m is not None:
        tb_planet = g.planet_base_thickness_m
    else:
        tb_planet = g.base_pitch_of("planet") / 2
    # A standard-proportioned sun tooth (half the base pitch less the involute allowance) when none is given.
    r_w_sun = g.base_radius_sun_m / math.cos(g.pressure_angle_sun_rad)
    s_sun = math.pi * r_w_sun / zs
    tb_sun = g.base_radius_sun_m * (
        s_sun / r_w_sun + 2 * (math.tan(g.pressure_angle_sun_rad) - g.pressure_angle_sun_rad)
    )
    # (gear 1, gear 2, pressure angle of the mesh, internal gear 2, base thickness of gear 1's tooth)
    pinion, gear, alpha, internal, tb = {
        "sun_planet": ("sun", "planet", g.pressure_angle_sun_rad, False, tb_sun),
        "planet_sun": ("planet", "sun", g.pressure_angle_sun_rad, False, tb_planet),
        "planet_ring": ("planet", "ring", g.pressure_angle_ring_rad, True, tb_planet),
    }[mesh]
    teeth = {"sun": zs, "planet": zp, "ring": zr}
    return MeshLine(
        teeth[pinion],
        teeth[gear],
        (getattr(g, f"base_radius_{pinion}_m"), getattr(g, f"base_radius_{gear}_m")),
        (getattr(g, f"tip_radius_{pinion}_m"), getattr(g, f"tip_radius_{gear}_m")),
        alpha,
        internal,
        face_width_m,
        tb,
    )

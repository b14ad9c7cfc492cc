"""The planetary gear set: tooth counts, planets, radii, pressure angles and arrangement."""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Literal, get_args

from gearfault.core.errors import GeometryError, InputError
from gearfault.core.validation import (
    require_bool,
    require_choice,
    require_in_open_interval,
    require_int,
    require_positive,
    require_real,
)
from gearfault.gears.geometry import (
    base_pitch,
    base_thickness_from_pitch,
    inverse_involute,
    involute,
    roll_length,
)

Member = Literal["sun", "carrier", "ring"]
Direction = Literal["cw", "ccw"]

#: Relative tolerance on the two centre distances for the set to count as concentric.
CONCENTRICITY_RTOL = 1e-3
#: Relative tolerance on the three base pitches (rounded published radii differ by ~0.3 %).
BASE_PITCH_RTOL = 1e-2
_MAX_PRESSURE_ANGLE_RAD = math.radians(45.0)


@dataclass(frozen=True, slots=True)
class PlanetaryGearSet:
    """A single-stage planetary (epicyclic) gear set with spur gears.

    The geometry is given by base and tip radii and the two operating pressure
    angles, which is what the thesis tabulates (Table 3.5). Use
    :meth:`from_module` to build a set from a module, a standard pressure angle
    and profile shifts.

    Parameters
    ----------
    n_teeth_sun : int
        Tooth count Z_s of the sun (>= 3).
    n_teeth_planet : int
        Tooth count Z_p of each planet (>= 3).
    n_teeth_ring : int
        Tooth count Z_r of the ring, > Z_p.
    n_planets : int
        Number of planets N (>= 3).
    base_radius_sun_m : float
        Base-circle radius of the sun [m].
    base_radius_planet_m : float
        The planets' base-circle radius [m].
    base_radius_ring_m : float
        Base radius of the ring gear [m]; the three base pitches 2 pi r_b / Z must agree within
        :data:`BASE_PITCH_RTOL`.
    tip_radius_sun_m : float
        Tip (addendum) radius of the sun [m], > its base radius.
    tip_radius_planet_m : float
        A planet's tip radius [m], also used for the clearance between neighbouring planets.
    tip_radius_ring_m : float
        Tip radius of the internal ring gear, i.e. its *inner* radius [m]. The
        thesis's Table 3.5 calls this the "root radius" (see docs/ERRATA.md).
    pressure_angle_sun_rad : float
        Operating pressure angle of the sun-planet mesh [rad], in (0, 45 deg).
    pressure_angle_ring_rad : float
        That of the ring-planet mesh [rad], in the same interval.
    planet_base_thickness_m : float or None
        Planet tooth thickness on its base circle [m], needed for the sun-ring
        mesh phase gamma_rs. None if unknown.
    planet_angles_rad : tuple of float or None
        Angular positions psi_n of the planets [rad], counter-clockwise, first at 0,
        strictly increasing within [0, 2 pi). None means equally spaced, psi_n = 2 pi (n - 1) / N.
    fixed_member : {"ring", "sun", "carrier"}
        The member held at rest.
    input_member : {"ring", "sun", "carrier"}
        The driven member; it must differ from ``fixed_member``.
    input_direction : {"cw", "ccw"}
        Sense of rotation of the input member.
    allow_nonconcentric : bool
        Accept a set whose sun-planet and ring-planet centre distances differ.
    allow_unassemblable : bool
        Accept planets at angles the assembly condition does not allow, and
        neighbouring planets whose tip circles overlap. The thesis's 28/36/100
        set with three equally spaced planets needs this.
    name : str
        A label used in artefacts and error messages; non-empty.

    Raises
    ------
    InputError
        If a tooth count, the number of planets, a radius, a pressure angle, a planet angle, a member, the
        direction, a flag or the name is invalid, or the fixed and input members are the same.
    GeometryError
        If a tip radius does not exceed its base radius or the base pitches differ; unless
        ``allow_nonconcentric``, if the two centre distances differ by more than :data:`CONCENTRICITY_RTOL`;
        unless ``allow_unassemblable``, if neighbouring planets overlap or a planet angle breaks the assembly
        condition.
    """

    n_teeth_sun: int
    n_teeth_planet: int
    n_teeth_ring: int
    n_planets: int
    base_radius_sun_m: float
    base_radius_planet_m: float
    base_radius_ring_m: float
    tip_radius_sun_m: float
    tip_radius_planet_m: float
    tip_radius_ring_m: float
    pressure_angle_sun_rad: float
    pressure_angle_ring_rad: float
    planet_base_thickness_m: float | None = None
    planet_angles_rad: tuple[float, ...] | None = None
    fixed_member: Member = "ring"
    input_member: Member = "sun"
    input_direction: Direction = "cw"
    allow_nonconcentric: bool = False
    allow_unassemblable: bool = False
    name: str = "gearset"
    _angles: tuple[float, ...] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        for key in ("n_teeth_sun", "n_teeth_planet", "n_teeth_ring"):
            object.__setattr__(self, key, require_int(getattr(self, key), key, minimum=3))
        object.__setattr__(self, "n_planets", require_int(self.n_planets, "n_planets", minimum=3))
        if self.n_teeth_ring <= self.n_teeth_planet:
            raise InputError(f"n_teeth_ring = {self.n_teeth_ring}: must exceed n_teeth_planet = {self.n_teeth_planet}")
        for key in (
            "base_radius_sun_m",
            "base_radius_planet_m",
            "base_radius_ring_m",
            "tip_radius_sun_m",
            "tip_radius_planet_m",
            "tip_radius_ring_m",
        ):
            object.__setattr__(self, key, require_positive(getattr(self, key), key))
        for key in ("pressure_angle_sun_rad", "pressure_angle_ring_rad"):
            value = require_real(getattr(self, key), key)
            require_in_open_interval(math.degrees(value), key.replace("_rad", " (deg)"), 0.0, 45.0, unit="deg")
            object.__setattr__(self, key, value)
        if self.planet_base_thickness_m is not None:
            object.__setattr__(
                self,
                "planet_base_thickness_m",
                require_positive(self.planet_base_thickness_m, "planet_base_thickness_m"),
            )
        require_choice(self.fixed_member, get_args(Member), "fixed_member")
        require_choice(self.input_member, get_args(Member), "input_member")
        require_choice(self.input_direction, get_args(Direction), "input_direction")
        if self.fixed_member == self.input_member:
            raise InputError(
                f"input_member = {self.input_member!r}: must differ from fixed_member = {self.fixed_member!r}"
            )
        require_bool(self.allow_nonconcentric, "allow_nonconcentric")
        require_bool(self.allow_unassemblable, "allow_unassemblable")
        if not isinstance(self.name, str) or not self.name:
            raise InputError(f"name = {self.name!r}: must be a non-empty string")
        object.__setattr__(self, "_angles", self._validated_angles())
        self._check_tip_circles()
        self._check_base_pitches()
        if not self.allow_nonconcentric:
            self._check_concentric()
        if not self.allow_unassemblable:
            self._check_planet_clearance()
            self._check_assembly()

    # ------------------------------------------------------------------ checks
    def _validated_angles(self) -> tuple[float, ...]:
        n = self.n_planets
        if self.planet_angles_rad is None:
            return tuple(2.0 * math.pi * k / n for k in range(n))
        angles = tuple(require_real(a, f"planet_angles_rad[{i}]") for i, a in enumerate(self.planet_angles_rad))
        if len(angles) != n:
            raise InputError(f"planet_angles_rad has {len(angles)} entries: must have one per planet (n_planets = {n})")
        if abs(angles[0]) > 1e-12:
            raise InputError(f"planet_angles_rad[0] = {angles[0]}: the first planet must be at 0 rad")
        if any(b <= a for a, b in itertools.pairwise(angles)) or angles[-1] >= 2 * math.pi:
            raise InputError(f"planet_angles_rad = {angles}: must increase strictly within [0, 2 pi)")
        return angles

    def _check_tip_circles(self) -> None:
        for member in ("sun", "planet", "ring"):
            rb = getattr(self, f"base_radius_{member}_m")
            ra = getattr(self, f"tip_radius_{member}_m")
            if ra <= rb:
                raise GeometryError(
                    f"tip_radius_{member}_m = {ra * 1e3:.4f} mm: must exceed base_radius_{member}_m = "
                    f"{rb * 1e3:.4f} mm (an involute starts at the base circle)"
                )

    def _check_base_pitches(self) -> None:
        pitches = {m: self.base_pitch_of(m) for m in ("sun", "planet", "ring")}
        ref = pitches["planet"]
        for member, p in pitches.items():
            if abs(p - ref) > BASE_PITCH_RTOL * ref:
                raise GeometryError(
                    f"base pitch of the {member} = {p * 1e3:.4f} mm differs from the planet's "
                    f"{ref * 1e3:.4f} mm by {abs(p / ref - 1) * 100:.2f} %: meshing gears need equal base "
                    f"pitches (2 pi r_b / Z); check base_radius_{member}_m and n_teeth_{member}"
                )

    def _check_planet_clearance(self) -> None:
        """Neighbouring planets must not overlap (an assembly condition): centres 2 a sin(gap / 2) apart > 2 r_a."""
        angles = self._angles
        gaps = [b - a for a, b in itertools.pairwise((*angles, angles[0] + 2 * math.pi))]
        i = next(k for k, g in enumerate(gaps) if g <= min(gaps) + 1e-9)
        a = self.centre_distance_sun_planet_m
        apart = 2 * a * math.sin(gaps[i] / 2)
        tip = 2 * self.tip_radius_planet_m
        if apart <= tip:
            fit = math.floor(math.pi / math.asin(min(1.0, self.tip_radius_planet_m / a))) if tip < 2 * a else 0
            raise GeometryError(
                f"gear set {self.name!r}: planets {i + 1} and {(i + 1) % len(angles) + 1} overlap: their centres are "
                f"{apart * 1e3:.4f} mm apart but a planet's tip circle is {tip * 1e3:.4f} mm across; use fewer "
                f"planets (at most {fit} fit, equally spaced), smaller planets or a larger sun "
                "(allow_unassemblable: true skips this check, for kinematics only)"
            )

    def _check_concentric(self) -> None:
        a_sp, a_rp = self.centre_distance_sun_planet_m, self.centre_distance_ring_planet_m
        if abs(a_sp - a_rp) > CONCENTRICITY_RTOL * a_sp:
            zs, zp, zr = self.n_teeth_sun, self.n_teeth_planet, self.n_teeth_ring
            raise GeometryError(
                f"gear set {self.name!r} is not concentric: sun-planet centre distance {a_sp * 1e3:.4f} mm, "
                f"ring-planet {a_rp * 1e3:.4f} mm (difference {abs(a_sp - a_rp) * 1e3:.4f} mm; "
                f"Z_s + 2 Z_p = {zs + 2 * zp}, Z_r = {zr}). Use profile-shifted geometry "
                f"(PlanetaryGearSet.from_module with a centre distance) or set allow_nonconcentric: true"
            )

    def _check_assembly(self) -> None:
        violations = self.assembly_violations()
        if violations:
            zs, zr, n = self.n_teeth_sun, self.n_teeth_ring, self.n_planets
            ratio = Fraction(zs + zr, n)
            worst = max(violations, key=lambda v: v[1])
            raise GeometryError(
                f"gear set {self.name!r} cannot be assembled: planet {worst[0] + 1} at "
                f"{math.degrees(self._angles[worst[0]]):.3f} deg is {worst[1]:.4f} of a tooth off the "
                f"nearest allowed position (angles must be multiples of 360/(Z_s + Z_r) = "
                f"{360 / (zs + zr):.4f} deg; with equal spacing (Z_s + Z_r)/N = {zs + zr}/{n} = "
                f"{float(ratio):.4f} must be an integer). Choose allowed angles or set allow_unassemblable: true"
            )

    # -------------------------------------------------------------- properties
    @property
    def planet_angles(self) -> tuple[float, ...]:
        """Planet angles psi_n (rad), counter-clockwise from planet 1."""
        return self._angles

    @property
    def equally_spaced(self) -> bool:
        """True if the planets are equally spaced."""
        n = self.n_planets
        return all(abs(a - 2 * math.pi * k / n) < 1e-12 for k, a in enumerate(self._angles))

    def base_pitch_of(self, member: str) -> float:
        """Base pitch 2 pi r_b / Z of one of the three gears.

        Parameters
        ----------
        member : {"sun", "planet", "ring"}
            The gear whose base radius and tooth count are used.

        Returns
        -------
        float
            Base pitch [m].

        Raises
        ------
        InputError
            If ``member`` is not one of the three gears.
        """
        require_choice(member, ("sun", "planet", "ring"), "member")
        return base_pitch(getattr(self, f"base_radius_{member}_m"), getattr(self, f"n_teeth_{member}"))

    @property
    def centre_distance_sun_planet_m(self) -> float:
        """Operating centre distance of the sun-planet mesh, (r_bs + r_bp)/cos(alpha_s) (m)."""
        return (self.base_radius_sun_m + self.base_radius_planet_m) / math.cos(self.pressure_angle_sun_rad)

    @property
    def centre_distance_ring_planet_m(self) -> float:
        """Operating centre distance of the ring-planet mesh, (r_br - r_bp)/cos(alpha_r) (m)."""
        return (self.base_radius_ring_m - self.base_radius_planet_m) / math.cos(self.pressure_angle_ring_rad)

    @property
    def concentricity_error_m(self) -> float:
        """Sun-planet minus ring-planet centre distance (m); 0 for a concentric set."""
        return self.centre_distance_sun_planet_m - self.centre_distance_ring_planet_m

    @property
    def assembly_ratio(self) -> float:
        """(Z_s + Z_r)/N, an integer when equally spaced planets can be assembled."""
        return (self.n_teeth_sun + self.n_teeth_ring) / self.n_planets

    def assembly_violations(self) -> list[tuple[int, float]]:
        """Planets whose angle is not a multiple of 2 pi/(Z_s + Z_r) (eq 3.57).

        Returns
        -------
        list of (int, float)
            Zero-based planet index and the offset from the nearest allowed
            position, as a fraction of 2 pi/(Z_s + Z_r).
        """
        zsum = self.n_teeth_sun + self.n_teeth_ring
        out = []
        for k, psi in enumerate(self._angles):
            x = psi * zsum / (2.0 * math.pi)
            off = abs(x - round(x))
            if off > 1e-6:
                out.append((k, off))
        return out

    @property
    def contact_length_sun_planet_m(self) -> float:
        """Length of the sun-planet path of contact B1E1 (eq 3.62) (m)."""
        return (
            roll_length(self.tip_radius_sun_m, self.base_radius_sun_m)
            + roll_length(self.tip_radius_planet_m, self.base_radius_planet_m)
            - (self.base_radius_sun_m + self.base_radius_planet_m) * math.tan(self.pressure_angle_sun_rad)
        )

    @property
    def contact_length_ring_planet_m(self) -> float:
        """Length of the ring-planet path of contact B2E2 (eq 3.65, sign corrected; see ERRATA) (m)."""
        return (
            self.centre_distance_ring_planet_m * math.sin(self.pressure_angle_ring_rad)
            + roll_length(self.tip_radius_planet_m, self.base_radius_planet_m)
            - roll_length(self.tip_radius_ring_m, self.base_radius_ring_m)
        )

    @property
    def contact_ratio_sun_planet(self) -> float:
        """Transverse contact ratio of the sun-planet mesh (planet base pitch)."""
        return self.contact_length_sun_planet_m / self.base_pitch_of("planet")

    @property
    def contact_ratio_ring_planet(self) -> float:
        """Transverse contact ratio of the ring-planet mesh (planet base pitch)."""
        return self.contact_length_ring_planet_m / self.base_pitch_of("planet")

    # -------------------------------------------------------------- builders
    @classmethod
    def from_module(
        cls,
        *,
        n_teeth_sun: int,
        n_teeth_planet: int,
        n_teeth_ring: int,
        n_planets: int,
        module_m: float,
        pressure_angle_rad: float,
        centre_distance_m: float | None = None,
        profile_shift_planet: float | None = None,
        addendum_coefficient: float = 1.0,
        **kwargs: object,
    ) -> PlanetaryGearSet:
        """Build a set from a module, a standard pressure angle and an operating centre distance.

        Standard spur gears are concentric only when Z_r = Z_s + 2 Z_p. Otherwise
        the gears are profile shifted so that both meshes run at one operating
        centre distance a'. The shift sums follow from the involute equations

        ``inv a'_sp = inv a + 2 tan a (x_s + x_p)/(Z_s + Z_p)`` and
        ``inv a'_rp = inv a + 2 tan a (x_r - x_p)/(Z_r - Z_p)``,

        where ``cos a'_sp = m (Z_s + Z_p) cos a / (2 a')`` and
        ``cos a'_rp = m (Z_r - Z_p) cos a / (2 a')``. Unless given, the planet
        takes half of the sun-planet shift sum. Tip radii are
        ``m (Z/2 + h_a + x)`` (external) and ``m (Z_r/2 - h_a + x_r)``
        (internal), without tip shortening.

        Parameters
        ----------
        n_teeth_sun, n_teeth_planet, n_teeth_ring, n_planets : int
            Tooth counts and number of planets.
        module_m : float
            Module m [m].
        pressure_angle_rad : float
            Standard (generating) pressure angle a [rad], in (0, 45 deg).
        centre_distance_m : float or None
            Operating centre distance a' [m]. None gives the standard centre
            distance when the set is concentric with standard gears, and
            otherwise the ring-planet standard distance m (Z_r - Z_p)/2, so that
            the whole correction goes to the external sun-planet mesh.
        profile_shift_planet : float or None
            Planet profile-shift coefficient; None splits the sun-planet sum equally.
        addendum_coefficient : float
            Addendum coefficient h_a (1 for standard teeth).
        **kwargs
            Further :class:`PlanetaryGearSet` fields (arrangement, name, flags).

        Returns
        -------
        PlanetaryGearSet
            The set, with base radii ``m Z cos a / 2``, the two operating pressure angles and the planet's base
            thickness from its shifted reference thickness ``m (pi/2 + 2 x_p tan a)``.

        Raises
        ------
        InputError
            If a tooth count, the module, the pressure angle, the addendum coefficient or the centre distance is
            invalid, or Z_r <= Z_p.
        GeometryError
            If no involute mesh reaches the centre distance, or the resulting set fails a check of the class.
        """
        zs = require_int(n_teeth_sun, "n_teeth_sun", minimum=3)
        zp = require_int(n_teeth_planet, "n_teeth_planet", minimum=3)
        zr = require_int(n_teeth_ring, "n_teeth_ring", minimum=3)
        m = require_positive(module_m, "module_m")
        alpha = require_real(pressure_angle_rad, "pressure_angle_rad")
        require_in_open_interval(math.degrees(alpha), "pressure_angle (deg)", 0.0, 45.0, unit="deg")
        if zr <= zp:
            raise InputError(f"n_teeth_ring = {zr}: must exceed n_teeth_planet = {zp}")
        ha = require_positive(addendum_coefficient, "addendum_coefficient")
        if centre_distance_m is None:
            centre_distance_m = m * (zs + zp) / 2 if zr == zs + 2 * zp else m * (zr - zp) / 2
        a_w = require_positive(centre_distance_m, "centre_distance_m")
        rbs, rbp, rbr = (m * z * math.cos(alpha) / 2 for z in (zs, zp, zr))
        cos_sp, cos_rp = (rbs + rbp) / a_w, (rbr - rbp) / a_w
        if not (0.0 < cos_sp < 1.0 and 0.0 < cos_rp < 1.0):
            fit = (
                f"; Z_s + 2 Z_p = {zs + 2 * zp} against Z_r = {zr}: the sun and the planets cannot both mesh in "
                "this ring (a concentric set has Z_r = Z_s + 2 Z_p, or close to it with profile shift)"
                if abs(zr - zs - 2 * zp) > max(4, 0.1 * zr)
                else ""
            )
            raise GeometryError(
                f"centre_distance_m = {a_w * 1e3:.4f} mm: no involute mesh reaches it (needs a' > "
                f"{max(rbs + rbp, rbr - rbp) * 1e3:.4f} mm, the base-circle distance){fit}; give the centre "
                "distance of profile-shifted gears (centre_distance_m) or check the tooth counts"
            )
        alpha_sp, alpha_rp = math.acos(cos_sp), math.acos(cos_rp)
        sum_sp = (involute(alpha_sp) - involute(alpha)) * (zs + zp) / (2 * math.tan(alpha))
        diff_rp = (involute(alpha_rp) - involute(alpha)) * (zr - zp) / (2 * math.tan(alpha))
        xp = sum_sp / 2 if profile_shift_planet is None else require_real(profile_shift_planet, "profile_shift_planet")
        xs, xr = sum_sp - xp, xp + diff_rp
        rp_ref = m * zp / 2
        s_ref = m * (math.pi / 2 + 2 * xp * math.tan(alpha))
        return cls(
            n_teeth_sun=zs,
            n_teeth_planet=zp,
            n_teeth_ring=zr,
            n_planets=n_planets,
            base_radius_sun_m=rbs,
            base_radius_planet_m=rbp,
            base_radius_ring_m=rbr,
            tip_radius_sun_m=m * (zs / 2 + ha + xs),
            tip_radius_planet_m=m * (zp / 2 + ha + xp),
            tip_radius_ring_m=m * (zr / 2 - ha + xr),
            pressure_angle_sun_rad=alpha_sp,
            pressure_angle_ring_rad=alpha_rp,
            planet_base_thickness_m=base_thickness_from_pitch(s_ref, rp_ref, alpha),
            **kwargs,  # type: ignore[arg-type]
        )


def profile_shifts(gearset: PlanetaryGearSet, *, module_m: float, pressure_angle_rad: float) -> dict[str, float]:
    """Profile-shift sums implied by a set's operating pressure angles.

    The inverse of the involute equations of :meth:`PlanetaryGearSet.from_module`: for a set given by radii, the
    shifts its operating pressure angles imply for a module and standard pressure angle.

    Parameters
    ----------
    gearset : PlanetaryGearSet
        The gear set; its tooth counts and operating pressure angles are used.
    module_m : float
        Module [m]. It does not enter the formulas, which need only the tooth counts and angles.
    pressure_angle_rad : float
        Standard pressure angle [rad].

    Returns
    -------
    dict of str to float
        ``sum_sun_planet`` = x_s + x_p and ``diff_ring_planet`` = x_r - x_p [-].
    """
    alpha = pressure_angle_rad
    zs, zp, zr = gearset.n_teeth_sun, gearset.n_teeth_planet, gearset.n_teeth_ring
    return {
        "sum_sun_planet": (involute(gearset.pressure_angle_sun_rad) - involute(alpha))
        * (zs + zp)
        / (2 * math.tan(alpha)),
        "diff_ring_planet": (involute(gearset.pressure_angle_ring_rad) - involute(alpha))
        * (zr - zp)
        / (2 * math.tan(alpha)),
    }


__all__ = ["Direction", "Member", "PlanetaryGearSet", "inverse_involute", "profile_shifts"]

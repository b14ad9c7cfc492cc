"""Mesh phasing of a planetary gear set (Parker & Lin 2004; thesis section 3.2.2.2-3.2.2.4).

All phases are fractions of the mesh period T_m. Following the thesis, only the
decimal part is kept, ``dec(x) = x - trunc(x)``, in (-1, 1); a positive value
is a phase lag.

- ``gamma_sn``: the n-th sun-planet mesh relative to the first (eqs 3.54/3.55).
- ``gamma_rn``: the n-th ring-planet mesh relative to the first.
- ``gamma_rs``: the ring-planet mesh of planet 1 relative to its sun-planet mesh,
  from the contact geometry (eqs 3.62-3.70, with the eq 3.63 sign corrected) and,
  independently, from the angular positions of the planet's tooth flanks.
- ``gamma_rs_per_planet``: ``gamma_rs^(n) = gamma_rs^(1) -/+ (Z_s + Z_r) psi_n / 2 pi``
  (eq 3.56); it is the same for all planets only if the assembly condition holds.

Corrections against the printed thesis are listed in docs/ERRATA.md (E-MP-*).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Literal, get_args

from gearfault.core.validation import require_choice
from gearfault.gears.geometry import involute, roll_length
from gearfault.gears.kinematics import planet_rotation_relative_to_carrier
from gearfault.gears.planetary import PlanetaryGearSet

BasePitchChoice = Literal["planet", "sun", "ring"]
Variant = Literal["corrected", "thesis"]

#: Thesis Table 3.4: contact progression on the lines of action by (fixed, input) member.
#: The planet sense of rotation in that table follows from the kinematics and is
#: computed, not looked up (a test checks it against the table).
CONTACT_PROGRESSION: dict[tuple[str, str], str] = {
    ("ring", "sun"): "B->E",
    ("ring", "carrier"): "E->B",
    ("sun", "carrier"): "B->E",
    ("sun", "ring"): "E->B",
    ("carrier", "sun"): "B->E",
    ("carrier", "ring"): "E->B",
}

#: The planet sense of rotation printed in Table 3.4, keyed by (fixed, input, input sense).
TABLE_3_4_PLANET_ROTATION: dict[tuple[str, str, str], str] = {
    ("ring", "sun", "cw"): "ccw",
    ("ring", "sun", "ccw"): "cw",
    ("ring", "carrier", "cw"): "ccw",
    ("ring", "carrier", "ccw"): "cw",
    ("sun", "carrier", "cw"): "cw",
    ("sun", "carrier", "ccw"): "ccw",
    ("sun", "ring", "cw"): "cw",
    ("sun", "ring", "ccw"): "ccw",
    ("carrier", "sun", "cw"): "ccw",
    ("carrier", "sun", "ccw"): "cw",
    ("carrier", "ring", "cw"): "cw",
    ("carrier", "ring", "ccw"): "ccw",
}


def dec(x: float) -> float:
    """Decimal part keeping the sign, ``x - trunc(x)``, in (-1, 1); NaN stays NaN.

    Parameters
    ----------
    x : float
        A phase in mesh periods [-].

    Returns
    -------
    float
        ``dec(x)``, of the sign of ``x``.
    """
    if math.isnan(x):
        return x
    return x - math.trunc(x)


def wrap01(x: float) -> float:
    """``x`` modulo 1, in [0, 1).

    Parameters
    ----------
    x : float
        Any real number (a phase in mesh periods).

    Returns
    -------
    float
        ``x - floor(x)``, with values within 1e-12 of 1 returned as 0.
    """
    y = x - math.floor(x)
    return 0.0 if y >= 1.0 - 1e-12 else y


@dataclass(frozen=True, slots=True)
class ContactGeometry:
    """Lengths along the lines of action used by eqs 3.62-3.70 (m).

    B1E1 lies on the sun-planet line of action and B2E2 on the ring-planet one (B where contact starts, E where
    it ends, P the pitch point).

    Attributes
    ----------
    b1e1_m : float
        Sun-planet path of contact B1E1, eq 3.62 [m].
    b1p1_m : float
        B1P1, start of sun-planet contact to the pitch point, eq 3.63 with its sign corrected [m].
    o1o2_m : float
        Sun-planet centre distance O1O2 = (r_bs + r_bp) / cos alpha_s [m].
    b2e2_m : float
        Ring-planet path of contact B2E2, eq 3.65 [m].
    b2p2_m : float
        B2P2 = r_br tan alpha_r - sqrt(r_ar**2 - r_br**2), eq 3.66 [m].
    p1p2_m : float
        P1P2 = r_bp (tan alpha_s + pi - alpha_s - alpha_r + tan alpha_r), the first bracket of eq 3.68 [m].
    q2b2_m : float
        Q2B2 = P1P2 - B2P2 - planet base thickness, eq 3.68 [m]; NaN when the thickness is unknown.
    b2q3_m : float
        B2Q3 = p - p dec(Q2B2 / p), eq 3.69 [m]; NaN likewise.
    base_pitch_m : float
        The base pitch p used [m] (the planet's, sun's or ring's).
    """

    b1e1_m: float
    b1p1_m: float
    o1o2_m: float
    b2e2_m: float
    b2p2_m: float
    p1p2_m: float
    q2b2_m: float
    b2q3_m: float
    base_pitch_m: float


@dataclass(frozen=True, slots=True)
class MeshPhasingResult:
    """Mesh phases of one gear set in one arrangement (fractions of the mesh period).

    Returned by :func:`mesh_phasing`; the phases are dimensionless, in mesh periods T_m.

    Attributes
    ----------
    gearset_name : str
        ``name`` of the gear set.
    fixed_member : str
        The member held ("ring", "sun" or "carrier").
    input_member : str
        The driven member.
    input_direction : str
        Its sense of rotation, "cw" or "ccw".
    planet_rotation : str
        Sense of the planets' spin relative to the carrier (:func:`planet_rotation_relative_to_carrier`).
    progression : str
        Contact progression on the lines of action, "B->E" or "E->B" (:data:`CONTACT_PROGRESSION`).
    gamma_sn : tuple of float
        Sun-planet mesh phase of each planet relative to planet 1 (eqs 3.54/3.55), one per planet [-].
    gamma_rn : tuple of float
        Ring-planet mesh phase of each planet relative to planet 1 [-].
    gamma_rs : float
        Ring-planet mesh of planet 1 relative to its sun-planet mesh, from the contact geometry (eq 3.70) [-].
    gamma_rs_tooth_angle : float
        The same phase from the planet's flank angles (:func:`gamma_rs_tooth_angle`), in [0, 1), or NaN.
    gamma_rs_per_planet : tuple of float
        ``gamma_rs^(n)`` of eq 3.56 for each planet [-].
    gamma_rn_hat : tuple of float
        ``dec(gamma_rn + gamma_rs)`` for each planet [-].
    q3_before_p2 : bool
        True if B2Q3 < B2P2; in the corrected variant it makes gamma_rs positive.
    contact_ratio_sun_planet : float
        B1E1 over the base pitch used [-].
    contact_ratio_ring_planet : float
        B2E2 over that base pitch [-].
    base_pitch_member : str
        Whose base pitch was used: "planet", "sun" or "ring".
    variant : str
        "corrected" or "thesis" (see :func:`mesh_phasing`).
    geometry : ContactGeometry
        The lengths behind gamma_rs.
    """

    gearset_name: str
    fixed_member: str
    input_member: str
    input_direction: str
    planet_rotation: str
    progression: str
    gamma_sn: tuple[float, ...]
    gamma_rn: tuple[float, ...]
    gamma_rs: float
    gamma_rs_tooth_angle: float
    gamma_rs_per_planet: tuple[float, ...]
    gamma_rn_hat: tuple[float, ...]
    q3_before_p2: bool
    contact_ratio_sun_planet: float
    contact_ratio_ring_planet: float
    base_pitch_member: str
    variant: str
    geometry: ContactGeometry

    @property
    def routes_agree(self) -> bool:
        """True if the geometric and tooth-angle gamma_rs agree modulo 1 (to 1e-6)."""
        if math.isnan(self.gamma_rs_tooth_angle):
            return False
        d = wrap01(self.gamma_rs - self.gamma_rs_tooth_angle)
        return min(d, 1.0 - d) < 1e-6


def contact_geometry(gearset: PlanetaryGearSet, *, base_pitch: BasePitchChoice = "planet") -> ContactGeometry:
    """Lengths of eqs 3.62-3.69 for the sun-planet and ring-planet lines of action.

    Parameters
    ----------
    gearset : PlanetaryGearSet
        The gear set; ``planet_base_thickness_m`` must be known for Q2B2/B2Q3,
        otherwise those are NaN.
    base_pitch : {"planet", "sun", "ring"}
        Whose base pitch to use for ``p``. The planet's is consistent with the
        construction (lengths wrapped on the planet base circle); "sun"
        reproduces the thesis's printed |gamma_rs| = 0.2811 (ERRATA E-MP-2).

    Returns
    -------
    ContactGeometry
        B1E1, B1P1, O1O2, B2E2, B2P2, P1P2, Q2B2, B2Q3 and the base pitch [m].

    Raises
    ------
    InputError
        If ``base_pitch`` is not "planet", "sun" or "ring".
    """
    require_choice(base_pitch, get_args(BasePitchChoice), "base_pitch")
    g = gearset
    a1, a2 = g.pressure_angle_sun_rad, g.pressure_angle_ring_rad
    rsb, rpb, rrb = g.base_radius_sun_m, g.base_radius_planet_m, g.base_radius_ring_m
    l_so = roll_length(g.tip_radius_sun_m, rsb)
    l_po = roll_length(g.tip_radius_planet_m, rpb)
    l_ro = roll_length(g.tip_radius_ring_m, rrb)
    b1e1 = l_so + l_po - (rsb + rpb) * math.tan(a1)  # eq 3.62
    b1p1 = rsb * math.tan(a1) - (l_so - b1e1)  # eq 3.63 with M1P1 - M1B1 (printed "+")
    o1o2 = (rsb + rpb) / math.cos(a1)
    b2e2 = o1o2 * math.sin(a2) + l_po - l_ro  # eq 3.65
    b2p2 = rrb * math.tan(a2) - l_ro  # eq 3.66
    p1p2 = rpb * (math.tan(a1) + math.pi - a1 - a2 + math.tan(a2))  # eq 3.68, first bracket
    p = g.base_pitch_of(base_pitch)
    if g.planet_base_thickness_m is None:
        q2b2 = b2q3 = math.nan
    else:
        q2b2 = p1p2 - b2p2 - g.planet_base_thickness_m  # eq 3.68
        frac = q2b2 / p - math.trunc(q2b2 / p)
        b2q3 = p - p * frac  # eq 3.69
    return ContactGeometry(b1e1, b1p1, o1o2, b2e2, b2p2, p1p2, q2b2, b2q3, p)


def gamma_rs_tooth_angle(gearset: PlanetaryGearSet) -> float:
    """Sun-ring mesh phase of planet 1 from the planet's flank angles, in [0, 1).

    In the carrier frame the sun pitch event is a planet flank crossing the
    sun-side pitch point (polar angle pi, radius r_bp/cos alpha_s) and the ring
    pitch event is the opposite flank crossing the ring-side pitch point (angle
    0, radius r_bp/cos alpha_r). The angle between the two events is
    ``pi - (s_b/r_bp - inv alpha_s - inv alpha_r)``, so

    ``gamma_rs = Z_p/2 - (Z_p/2pi)(s_b/r_bp - inv alpha_s - inv alpha_r)  (mod 1)``,

    which for equal pressure angles is ``Z_p/2 - s_p/p_c`` with s_p the tooth
    thickness and p_c the circular pitch on the operating pitch circle. It uses
    neither the tip radii nor a base pitch, so it checks eqs 3.62-3.70
    independently. Mirroring the gearbox swaps the flanks and the sense of
    rotation together, so the result does not depend on the sense of rotation.

    Parameters
    ----------
    gearset : PlanetaryGearSet
        The gear set: Z_p, the planet base radius and base thickness, and both operating pressure angles.

    Returns
    -------
    float
        gamma_rs in [0, 1) [-]; NaN when the planet base thickness is unknown.
    """
    g = gearset
    if g.planet_base_thickness_m is None:
        return math.nan
    h = (
        g.planet_base_thickness_m / g.base_radius_planet_m
        - involute(g.pressure_angle_sun_rad)
        - involute(g.pressure_angle_ring_rad)
    )
    return wrap01(g.n_teeth_planet / 2.0 - g.n_teeth_planet * h / (2.0 * math.pi))


def mesh_phasing(
    gearset: PlanetaryGearSet,
    *,
    base_pitch: BasePitchChoice = "planet",
    variant: Variant = "corrected",
) -> MeshPhasingResult:
    """Mesh phases gamma_sn, gamma_rn and gamma_rs of a planetary gear set.

    Parameters
    ----------
    gearset : PlanetaryGearSet
        Gear set with its arrangement (fixed and input member, input sense).
    base_pitch : {"planet", "sun", "ring"}
        Base pitch used in eqs 3.68-3.70 (see :func:`contact_geometry`).
    variant : {"corrected", "thesis"}
        "corrected" takes the sign of gamma_rs from where Q3 lies (before P2:
        positive), as the thesis's own rule says. "thesis" reproduces the
        printed Table 3.6 value: the sun's base pitch and a negative sign, from
        the thesis's claim that contact progresses B2-P2-Q3-E2 (ERRATA E-MP-2).

    Returns
    -------
    MeshPhasingResult
        The phases of every planet, the contact geometry and the arrangement they were computed for.

    Raises
    ------
    InputError
        If ``variant`` or ``base_pitch`` is not one of its choices.

    Examples
    --------
    >>> from gearfault.gears.examples import thesis_simulation_gearset
    >>> r = mesh_phasing(thesis_simulation_gearset())
    >>> [round(x, 4) for x in r.gamma_sn], round(r.gamma_rs, 4)
    ([0.0, -0.3333, -0.6667], 0.3264)
    """
    require_choice(variant, get_args(Variant), "variant")
    if variant == "thesis":
        base_pitch = "sun"
    g = gearset
    rot = planet_rotation_relative_to_carrier(g)
    progression = CONTACT_PROGRESSION[(g.fixed_member, g.input_member)]
    sgn = 1.0 if rot == "cw" else -1.0  # eq 3.54 (cw) / eq 3.55 (ccw)
    zs, zr = g.n_teeth_sun, g.n_teeth_ring
    psi = g.planet_angles
    gamma_sn = tuple(dec(sgn * zs * p / (2 * math.pi)) + 0.0 for p in psi)
    gamma_rn = tuple(dec(-sgn * zr * p / (2 * math.pi)) + 0.0 for p in psi)
    geo = contact_geometry(g, base_pitch=base_pitch)
    q3_before_p2 = bool(geo.b2q3_m < geo.b2p2_m)
    magnitude = abs(geo.b2q3_m - geo.b2p2_m) / geo.base_pitch_m  # eq 3.70
    if variant == "thesis":
        gamma_rs = -magnitude
    else:
        # Q3 before P2 -> positive (the thesis's own rule); = (B2P2 - B2Q3)/p in both cases. The decimal
        # part covers a B2P2 longer than one base pitch, which eq 3.70 does not foresee.
        gamma_rs = dec(magnitude if q3_before_p2 else -magnitude)
    per_planet = tuple(dec(gamma_rs - sgn * (zs + zr) * p / (2 * math.pi)) + 0.0 for p in psi)
    rn_hat = tuple(dec(grn + gamma_rs) + 0.0 for grn in gamma_rn)
    return MeshPhasingResult(
        gearset_name=g.name,
        fixed_member=g.fixed_member,
        input_member=g.input_member,
        input_direction=g.input_direction,
        planet_rotation=rot,
        progression=progression,
        gamma_sn=gamma_sn,
        gamma_rn=gamma_rn,
        gamma_rs=gamma_rs,
        gamma_rs_tooth_angle=gamma_rs_tooth_angle(g),
        gamma_rs_per_planet=per_planet,
        gamma_rn_hat=rn_hat,
        q3_before_p2=q3_before_p2,
        contact_ratio_sun_planet=geo.b1e1_m / geo.base_pitch_m,
        contact_ratio_ring_planet=geo.b2e2_m / geo.base_pitch_m,
        base_pitch_member=base_pitch,
        variant=variant,
        geometry=geo,
    )


def all_configurations(gearset: PlanetaryGearSet, **options: str) -> list[MeshPhasingResult]:
    """Mesh phasing for every arrangement of thesis Table 3.4 (12 in all).

    Parameters
    ----------
    gearset : PlanetaryGearSet
        Gear set; its own arrangement is ignored.
    **options
        Passed to :func:`mesh_phasing`.

    Returns
    -------
    list of MeshPhasingResult
        One result per (fixed, input, input sense) key of :data:`TABLE_3_4_PLANET_ROTATION`, in its order.
    """
    out = []
    for fixed, inp, direction in TABLE_3_4_PLANET_ROTATION:
        g = dataclasses.replace(gearset, fixed_member=fixed, input_member=inp, input_direction=direction)
        out.append(mesh_phasing(g, **options))  # type: ignore[arg-type]
    return out

"""Rigid-body kinematics of a planetary gear set and its characteristic frequencies.

Sign convention: speeds are in Hz (revolutions per second), counter-clockwise
positive. The Willis equation ``(f_s - f_c)/(f_r - f_c) = -Z_r/Z_s`` ties the
sun, carrier and ring together; the fixed member has speed 0.

Characteristic frequencies follow Feng & Zuo (2012, J. Sound Vib. 331):

- mesh frequency ``f_m = Z_r |f_r - f_c| = Z_s |f_s - f_c|``;
- sun local fault ``N |f_s - f_c|`` (the faulty sun tooth meets N planets);
- planet local fault ``f_m / Z_p`` per flank side, ``2 f_m / Z_p`` for the sun
  and ring sides together;
- ring local fault ``N |f_r - f_c|`` (N planets pass the faulty ring tooth);
- planet pass ``N |f_c|`` (past a sensor fixed to the housing).

Hunting periods count revolutions of the carrier relative to the ring. A local
planet fault meets the ring at the same place again after
``Z_p / gcd(Z_p, Z_r)`` of them, and a sun fault meets the same planet at the
same place after ``Z_s / gcd(Z_s, Z_r)``.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from fractions import Fraction

from gearfault.core.errors import InputError
from gearfault.core.validation import require_positive
from gearfault.gears.planetary import PlanetaryGearSet


@dataclass(frozen=True, slots=True)
class KinematicsResult:
    """Speeds and characteristic frequencies of a gear set at one operating point.

    Speeds are signed (counter-clockwise positive, Hz). Frequencies are positive (Hz).

    Attributes
    ----------
    gearset_name : str
        ``name`` of the gear set.
    sun_speed_hz : float
        Signed sun speed f_s [Hz]; 0 when the sun is fixed.
    carrier_speed_hz : float
        Signed carrier speed f_c [Hz].
    ring_speed_hz : float
        Signed ring speed f_r [Hz], 0 for the usual fixed ring.
    planet_speed_rel_carrier_hz : float
        A planet's spin relative to the carrier, ``Z_r (f_r - f_c) / Z_p`` [Hz], signed.
    planet_speed_abs_hz : float
        The planet's absolute spin, the relative one plus f_c [Hz].
    mesh_frequency_hz : float
        ``f_m = Z_r |f_r - f_c|`` [Hz].
    sun_fault_hz : float
        Sun local fault frequency ``N |f_s - f_c|`` [Hz].
    planet_fault_one_side_hz : float
        Planet local fault, one flank side: ``f_m / Z_p`` [Hz].
    planet_fault_both_sides_hz : float
        Planet local fault meeting the sun and the ring: ``2 f_m / Z_p`` [Hz].
    ring_fault_hz : float
        Ring local fault frequency ``N |f_r - f_c|`` [Hz].
    planet_pass_hz : float
        Planet-pass frequency ``N |f_c|`` past a sensor on the housing [Hz].
    mesh_period_s : float
        ``1 / f_m`` [s].
    carrier_period_s : float
        One carrier revolution, ``1 / |f_c|`` [s]; inf when the carrier is fixed.
    mesh_order_carrier : float
        Meshes per carrier revolution, ``f_m / |f_c|`` [-]; inf when the carrier is fixed.
    hunting_period_planet_fault_carrier_revs : int
        Carrier revolutions (relative to the ring) until a planet fault meets the ring at the same place,
        ``Z_p / gcd(Z_p, Z_r)`` [rev].
    hunting_period_sun_fault_carrier_revs : int
        The same count for a sun fault meeting the same planet, ``Z_s / gcd(Z_s, Z_r)`` [rev].
    concentricity_error_m : float
        Sun-planet minus ring-planet centre distance [m].
    assembly_ratio : float
        ``(Z_s + Z_r) / N`` [-].
    assemblable : bool
        True if every planet angle satisfies the assembly condition (no
        :meth:`~gearfault.gears.planetary.PlanetaryGearSet.assembly_violations`).
    concentric : bool
        True if ``|concentricity_error_m|`` is at most 1e-3 of the sun-planet centre distance.
    """

    gearset_name: str
    sun_speed_hz: float
    carrier_speed_hz: float
    ring_speed_hz: float
    planet_speed_rel_carrier_hz: float
    planet_speed_abs_hz: float
    mesh_frequency_hz: float
    sun_fault_hz: float
    planet_fault_one_side_hz: float
    planet_fault_both_sides_hz: float
    ring_fault_hz: float
    planet_pass_hz: float
    mesh_period_s: float
    carrier_period_s: float
    mesh_order_carrier: float
    hunting_period_planet_fault_carrier_revs: int
    hunting_period_sun_fault_carrier_revs: int
    concentricity_error_m: float
    assembly_ratio: float
    assemblable: bool
    concentric: bool

    def as_dict(self) -> dict[str, float | int | str | bool]:
        """All fields as a plain dictionary.

        Returns
        -------
        dict
            Field name to value, as :func:`dataclasses.asdict` gives them.
        """
        return asdict(self)


def _willis(zs: int, zr: int, fixed: str, given: str, value: float) -> tuple[float, float, float]:
    """Signed (sun, carrier, ring) speeds from one given speed with the fixed member at rest."""
    # Willis: Z_s f_s + Z_r f_r = (Z_s + Z_r) f_c.
    if fixed == "ring":
        if given == "sun":
            fs = value
            fc = zs * fs / (zs + zr)
        else:
            fc = value
            fs = (zs + zr) * fc / zs
        return fs, fc, 0.0
    if fixed == "sun":
        if given == "carrier":
            fc = value
            fr = (zs + zr) * fc / zr
        else:
            fr = value
            fc = zr * fr / (zs + zr)
        return 0.0, fc, fr
    # carrier fixed
    if given == "sun":
        fs = value
        fr = -zs * fs / zr
    else:
        fr = value
        fs = -zr * fr / zs
    return fs, 0.0, fr


def kinematics(
    gearset: PlanetaryGearSet,
    *,
    sun_speed_hz: float | None = None,
    carrier_speed_hz: float | None = None,
    ring_speed_hz: float | None = None,
) -> KinematicsResult:
    """Speeds and characteristic frequencies from exactly one member speed.

    Parameters
    ----------
    gearset : PlanetaryGearSet
        The gear set; its ``fixed_member`` is at rest and its input member
        turns in ``input_direction``.
    sun_speed_hz, carrier_speed_hz, ring_speed_hz : float, optional
        Magnitude of one member's speed [Hz], > 0. Give exactly one, and not
        that of the fixed member; the signs follow from ``input_direction``.

    Returns
    -------
    KinematicsResult
        Signed speeds, frequencies, hunting periods and geometry flags.

    Raises
    ------
    InputError
        If not exactly one speed is given, the speed given is the fixed member's, or it is not > 0.

    Examples
    --------
    The thesis's simulated set (28/36/100) at a 360 rpm sun:

    >>> from gearfault.gears.examples import thesis_simulation_gearset
    >>> k = kinematics(thesis_simulation_gearset(), sun_speed_hz=6.0)
    >>> round(k.mesh_frequency_hz, 4), round(abs(k.carrier_speed_hz), 4)
    (131.25, 1.3125)
    """
    given = {
        name: value
        for name, value in (("sun", sun_speed_hz), ("carrier", carrier_speed_hz), ("ring", ring_speed_hz))
        if value is not None
    }
    if len(given) != 1:
        raise InputError(
            f"kinematics() got speeds for {sorted(given) or 'no member'}: give exactly one of "
            "sun_speed_hz, carrier_speed_hz or ring_speed_hz"
        )
    ((member, value),) = given.items()
    if member == gearset.fixed_member:
        raise InputError(
            f"{member}_speed_hz = {value}: the {member} is the fixed member of gear set "
            f"{gearset.name!r}; give the speed of a rotating member"
        )
    value = require_positive(value, f"{member}_speed_hz")
    zs, zp, zr, n = gearset.n_teeth_sun, gearset.n_teeth_planet, gearset.n_teeth_ring, gearset.n_planets
    fs, fc, fr = _willis(zs, zr, gearset.fixed_member, member, value)
    speeds = {"sun": fs, "carrier": fc, "ring": fr}
    sense = 1.0 if gearset.input_direction == "ccw" else -1.0
    if speeds[gearset.input_member] * sense < 0:
        fs, fc, fr = -fs + 0.0, -fc + 0.0, -fr + 0.0
    f_pc = zr * (fr - fc) / zp
    f_m = zr * abs(fr - fc)
    return KinematicsResult(
        gearset_name=gearset.name,
        sun_speed_hz=fs,
        carrier_speed_hz=fc,
        ring_speed_hz=fr,
        planet_speed_rel_carrier_hz=f_pc,
        planet_speed_abs_hz=f_pc + fc,
        mesh_frequency_hz=f_m,
        sun_fault_hz=n * abs(fs - fc),
        planet_fault_one_side_hz=f_m / zp,
        planet_fault_both_sides_hz=2 * f_m / zp,
        ring_fault_hz=n * abs(fr - fc),
        planet_pass_hz=n * abs(fc),
        mesh_period_s=1.0 / f_m,
        carrier_period_s=math.inf if fc == 0 else 1.0 / abs(fc),
        mesh_order_carrier=math.inf if fc == 0 else f_m / abs(fc),
        hunting_period_planet_fault_carrier_revs=zp // math.gcd(zp, zr),
        hunting_period_sun_fault_carrier_revs=zs // math.gcd(zs, zr),
        concentricity_error_m=gearset.concentricity_error_m,
        assembly_ratio=gearset.assembly_ratio,
        assemblable=not gearset.assembly_violations(),
        concentric=abs(gearset.concentricity_error_m) <= 1e-3 * gearset.centre_distance_sun_planet_m,
    )


#: The shafts whose speed ratios :func:`speed_ratio` gives; "planet" is a planet's absolute spin, "planet_relative"
#: its spin relative to the carrier, "input" the gear set's input member and "output" the member that is neither
#: input nor fixed.
SHAFTS = ("sun", "carrier", "ring", "planet", "planet_relative", "input", "output")


def speed_ratio(gearset: PlanetaryGearSet, shaft: str, reference: str) -> Fraction:
    """|speed of ``shaft`` / speed of ``reference``|, exactly, from the tooth numbers (Willis, fixed member at rest).

    It is also the number of revolutions ``shaft`` makes per revolution of ``reference``: a once-per-revolution
    tacho on the sun of a ring-fixed set gives ``speed_ratio(g, "sun", "carrier") = (Z_s + Z_r)/Z_s`` pulses per
    carrier revolution (96/23 for 23/24/73).

    Parameters
    ----------
    gearset : PlanetaryGearSet
        The gear set; only its tooth counts and its fixed and input members matter.
    shaft, reference : {"sun", "carrier", "ring", "planet", "planet_relative", "input", "output"}
        The two shafts (see :data:`SHAFTS`); the reference must turn.

    Returns
    -------
    fractions.Fraction
        The exact ratio (1 = same speed).

    Raises
    ------
    InputError
        If a shaft name is not in :data:`SHAFTS`, or the reference is the fixed member.

    Examples
    --------
    >>> from gearfault.gears.examples import thesis_rig_gearset
    >>> speed_ratio(thesis_rig_gearset(), "sun", "carrier")
    Fraction(96, 23)
    """
    for name, value in (("shaft", shaft), ("reference", reference)):
        if value not in SHAFTS:
            raise InputError(f"{name} = {value!r}: must be one of {', '.join(SHAFTS)}")
    zs, zp, zr = gearset.n_teeth_sun, gearset.n_teeth_planet, gearset.n_teeth_ring
    member = "sun" if gearset.fixed_member != "sun" else "carrier"
    fs, fc, fr = _willis(zs, zr, gearset.fixed_member, member, Fraction(1))
    rel = Fraction(zr) * (fr - fc) / zp
    speeds = {"sun": fs, "carrier": fc, "ring": fr, "planet": rel + fc, "planet_relative": rel}
    output = next(m for m in ("sun", "carrier", "ring") if m not in (gearset.fixed_member, gearset.input_member))
    speeds |= {"input": speeds[gearset.input_member], "output": speeds[output]}
    if speeds[reference] == 0:
        raise InputError(
            f"reference = {reference!r}: it does not turn in gear set {gearset.name!r} (the fixed member); count "
            "revolutions of a turning shaft"
        )
    return abs(Fraction(speeds[shaft]) / speeds[reference])


def planet_rotation_relative_to_carrier(gearset: PlanetaryGearSet) -> str:
    """Sense ("cw" or "ccw") in which the planets spin relative to the carrier.

    Parameters
    ----------
    gearset : PlanetaryGearSet
        The gear set; its arrangement (fixed and input member, input sense) decides the sense.

    Returns
    -------
    str
        "ccw" if the planet's speed relative to the carrier is positive, else "cw".
    """
    member = "sun" if gearset.fixed_member != "sun" else "carrier"
    k = kinematics(gearset, **{f"{member}_speed_hz": 1.0})
    return "ccw" if k.planet_speed_rel_carrier_hz > 0 else "cw"


def long_average_cycles(n_revs: int, n_planets: int, z_ring: int, z_planet: int) -> tuple[int, ...]:
    """Cycles per K-revolution record at which a planetary TSA's model varies (ring fixed): the carrier
    revolution (K, 2K), the planet passes (N K) and a planet's rotation relative to the carrier
    (K Z_r / Z_p, rounded: exact over the hunting period).

    Parameters
    ----------
    n_revs : int
        Carrier revolutions K in the record.
    n_planets : int
        Number of planets N.
    z_ring, z_planet : int
        Tooth counts Z_r and Z_p.

    Returns
    -------
    tuple of int
        The distinct cycle counts per record, in increasing order.
    """
    k = int(n_revs)
    return tuple(sorted({k, 2 * k, int(n_planets) * k, round(k * int(z_ring) / int(z_planet))}))

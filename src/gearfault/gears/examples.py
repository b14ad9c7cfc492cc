"""The thesis's two gear sets as ready objects, and the constants the thesis prints about them.

- :func:`thesis_simulation_gearset` -- Table 3.5, 28/36/100, used in the chapter 3 simulations.
- :func:`thesis_rig_gearset` -- Table 4.1, 23/24/73, the Coventry rig of chapters 4-7.

:data:`PRINTED_CONSTANTS` lists every kinematic constant the thesis prints for
them, with where it is printed, so that :func:`compare_printed_constants` can
put each beside the value computed from the tooth counts (docs/ERRATA.md E-K-*).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from gearfault.gears.kinematics import KinematicsResult, kinematics
from gearfault.gears.planetary import PlanetaryGearSet

#: Relative difference under which a printed constant counts as consistent.
CONSISTENCY_RTOL = 0.01

#: Printed planet tooth thickness on the base circle (Table 3.5). It equals the
#: planet's base pitch 2 pi 32.7/36 mm, which is suspicious (ERRATA E-MP-4).
THESIS_PLANET_BASE_THICKNESS_M = 5.7072e-3


def thesis_simulation_gearset(**overrides: Any) -> PlanetaryGearSet:
    """Thesis Table 3.5: Z = 28/36/100, three planets at 0, 120 and 240 deg.

    Ring fixed, sun input turning clockwise, so the planets turn
    counter-clockwise (Table 3.4), as the thesis assumes in section 3.2.2.4.
    ``(Z_s + Z_r)/N = 128/3`` is not an integer, so equally spaced planets
    cannot actually be assembled; the set carries ``allow_unassemblable=True``
    because the thesis uses it anyway (ERRATA E-MP-5).

    Parameters
    ----------
    **overrides
        Any :class:`PlanetaryGearSet` field to change.

    Returns
    -------
    PlanetaryGearSet
        The set named "thesis_simulation", with the printed planet base thickness
        :data:`THESIS_PLANET_BASE_THICKNESS_M`.
    """
    params: dict[str, Any] = dict(
        n_teeth_sun=28,
        n_teeth_planet=36,
        n_teeth_ring=100,
        n_planets=3,
        base_radius_sun_m=25.5e-3,
        base_radius_planet_m=32.7e-3,
        base_radius_ring_m=90.9e-3,
        tip_radius_sun_m=30.2e-3,
        tip_radius_planet_m=38.2e-3,
        tip_radius_ring_m=97.8e-3,
        pressure_angle_sun_rad=math.radians(24.6),
        pressure_angle_ring_rad=math.radians(24.6),
        planet_base_thickness_m=THESIS_PLANET_BASE_THICKNESS_M,
        fixed_member="ring",
        input_member="sun",
        input_direction="cw",
        allow_unassemblable=True,
        name="thesis_simulation",
    )
    params.update(overrides)
    return PlanetaryGearSet(**params)


#: Module assumed for the rig (Table 4.1 prints only pitch radii, which disagree with each other).
THESIS_RIG_MODULE_M = 2.0e-3


def thesis_rig_gearset(*, allow_nonconcentric: bool = False, **overrides: Any) -> PlanetaryGearSet:
    """Thesis Table 4.1: Z = 23/24/73, three equally spaced planets, 20 deg pressure angle.

    ``Z_s + 2 Z_p = 71 != 73``, so standard gears cannot be concentric. By
    default the gears are profile shifted to one operating centre distance, the
    ring-planet standard distance ``m (Z_r - Z_p)/2 = 49 mm`` with module 2 mm
    (the module closest to the printed sun pitch radius 22.85 mm). The internal
    mesh then runs at 20 deg and the external sun-planet mesh at 25.66 deg with
    a shift sum of about +1.14, split equally between sun and planet.

    Parameters
    ----------
    allow_nonconcentric : bool
        If True, use standard (unshifted) gears and accept the 2 mm
        centre-distance mismatch instead.
    **overrides
        Passed to :meth:`PlanetaryGearSet.from_module`. With ``allow_nonconcentric`` its ``module_m``,
        ``pressure_angle_rad`` and ``addendum_coefficient`` still apply, ``centre_distance_m`` and
        ``profile_shift_planet`` are ignored, and the rest go to :class:`PlanetaryGearSet`.

    Returns
    -------
    PlanetaryGearSet
        The set named "thesis_rig", ring fixed and sun input turning clockwise.
    """
    params: dict[str, Any] = dict(
        n_teeth_sun=23,
        n_teeth_planet=24,
        n_teeth_ring=73,
        n_planets=3,
        module_m=THESIS_RIG_MODULE_M,
        pressure_angle_rad=math.radians(20.0),
        fixed_member="ring",
        input_member="sun",
        input_direction="cw",
        name="thesis_rig",
    )
    if allow_nonconcentric:
        m, zs, zp = params["module_m"], params["n_teeth_sun"], params["n_teeth_planet"]
        params.update(centre_distance_m=m * (zs + zp) / 2, allow_nonconcentric=True, profile_shift_planet=0.0)
    params.update(overrides)
    if allow_nonconcentric:
        return _standard_nonconcentric(**params)
    return PlanetaryGearSet.from_module(**params)


def _standard_nonconcentric(**params: Any) -> PlanetaryGearSet:
    """Standard unshifted gears (both meshes at the standard pressure angle), not concentric."""
    m, alpha = params.pop("module_m"), params.pop("pressure_angle_rad")
    params.pop("centre_distance_m", None)
    params.pop("profile_shift_planet", None)
    ha = params.pop("addendum_coefficient", 1.0)
    zs, zp, zr = params["n_teeth_sun"], params["n_teeth_planet"], params["n_teeth_ring"]
    from gearfault.gears.geometry import base_thickness_from_pitch

    return PlanetaryGearSet(
        base_radius_sun_m=m * zs * math.cos(alpha) / 2,
        base_radius_planet_m=m * zp * math.cos(alpha) / 2,
        base_radius_ring_m=m * zr * math.cos(alpha) / 2,
        tip_radius_sun_m=m * (zs / 2 + ha),
        tip_radius_planet_m=m * (zp / 2 + ha),
        tip_radius_ring_m=m * (zr / 2 - ha),
        pressure_angle_sun_rad=alpha,
        pressure_angle_ring_rad=alpha,
        planet_base_thickness_m=base_thickness_from_pitch(m * math.pi / 2, m * zp / 2, alpha),
        **params,
    )


# ----------------------------------------------------------------- printed constants
@dataclass(frozen=True, slots=True)
class PrintedConstant:
    """A kinematic constant printed in the thesis, and how to compute it.

    Parameters
    ----------
    key : str
        Identifier of the constant, e.g. "rig_mesh_frequency".
    gearset : str
        Name of the gear set it belongs to: "thesis_simulation" or "thesis_rig".
    quantity : str
        What the thesis calls it.
    printed : float
        The value as printed, in ``unit``.
    unit : str
        Unit of ``printed`` and of the computed value: "Hz", "m", or "1" for a pure number.
    where : str
        The section or table that prints it.
    operating_point : tuple of (str, float)
        A member and its speed [Hz], passed to :func:`~gearfault.gears.kinematics.kinematics`.
    compute : callable
        ``compute(kinematics_result, gearset)`` gives the value to compare, in ``unit``.
    errata : str
        The docs/ERRATA.md id (E-K-*) of a discrepancy, "reference" for the value the rig's speed is taken
        from, or "" when consistent.
    explanation : str
        One or two sentences on how the printed and computed values relate.
    """

    key: str
    gearset: str
    quantity: str
    printed: float
    unit: str
    where: str
    operating_point: tuple[str, float]
    compute: Callable[[KinematicsResult, PlanetaryGearSet], float]
    errata: str
    explanation: str


def _rig_carrier_from_mesh(f_m: float = 438.09) -> float:
    return f_m / 73.0


PRINTED_CONSTANTS: tuple[PrintedConstant, ...] = (
    PrintedConstant(
        "sim_mesh_frequency",
        "thesis_simulation",
        "mesh frequency",
        600.0,
        "Hz",
        "section 3.2.2.7",
        ("sun", 6.0),
        lambda k, g: k.mesh_frequency_hz,
        "E-K-1",
        "At a 360 rpm sun with the ring fixed, f_c = 6*28/128 = 1.3125 Hz and f_m = Z_r f_c = 131.25 Hz. "
        "600 Hz is Z_r * f_sun, which has no physical meaning here.",
    ),
    PrintedConstant(
        "rig_mesh_frequency",
        "thesis_rig",
        "mesh frequency",
        438.09,
        "Hz",
        "section 4.2.1",
        ("carrier", _rig_carrier_from_mesh()),
        lambda k, g: k.mesh_frequency_hz,
        "reference",
        "Taken as the reference speed of the rig: the carrier speed follows as 438.09/73 = 6.0012 Hz.",
    ),
    PrintedConstant(
        "rig_carrier_speed",
        "thesis_rig",
        "carrier speed",
        6.0,
        "Hz",
        "Table 4.2",
        ("carrier", _rig_carrier_from_mesh()),
        lambda k, g: abs(k.carrier_speed_hz),
        "",
        "Consistent with the 438.09 Hz mesh frequency.",
    ),
    PrintedConstant(
        "rig_sun_speed",
        "thesis_rig",
        "sun speed",
        23.33,
        "Hz",
        "Table 4.2",
        ("carrier", _rig_carrier_from_mesh()),
        lambda k, g: abs(k.sun_speed_hz),
        "E-K-2",
        "A 6.0012 Hz carrier needs a 25.05 Hz sun (f_s = f_c (Z_s + Z_r)/Z_s). A 23.33 Hz sun would give "
        "f_c = 5.59 Hz and f_m = 408.0 Hz, so 23.33 Hz belongs to another speed.",
    ),
    PrintedConstant(
        "rig_planet_speed",
        "thesis_rig",
        "planet speed",
        17.0,
        "Hz",
        "Table 4.2",
        ("carrier", _rig_carrier_from_mesh()),
        lambda k, g: abs(k.planet_speed_rel_carrier_hz),
        "E-K-2",
        "Relative to the carrier the planet turns at f_m/Z_p = 18.25 Hz (absolute 12.25 Hz). 17.00 Hz "
        "equals f_m/Z_p only for the 23.33 Hz sun of the same table: a planet speed relative to the "
        "carrier at another operating point.",
    ),
    PrintedConstant(
        "ch7_carrier_speed",
        "thesis_rig",
        "carrier speed (chapter 7)",
        5.98,
        "Hz",
        "section 7.2",
        ("carrier", _rig_carrier_from_mesh()),
        lambda k, g: abs(k.carrier_speed_hz),
        "",
        "Within 0.4 % of the carrier speed implied by the 438.09 Hz mesh frequency.",
    ),
    PrintedConstant(
        "ch7_planet_speed",
        "thesis_rig",
        "planet speed f_p (chapter 7)",
        24.18,
        "Hz",
        "section 7.2",
        ("carrier", 5.98),
        lambda k, g: abs(k.planet_speed_rel_carrier_hz),
        "E-K-3",
        "At f_c = 5.98 Hz the planet turns at 18.19 Hz relative to the carrier and 12.21 Hz absolute. "
        "24.18 Hz reproduces f_c (Z_r/Z_p + 1) = 24.17 Hz: a sign error.",
    ),
    PrintedConstant(
        "ch7_planet_to_carrier",
        "thesis_rig",
        "f_p / f_c (chapter 7)",
        4.04,
        "1",
        "section 7.2",
        ("carrier", 5.98),
        lambda k, g: abs(k.planet_speed_rel_carrier_hz / k.carrier_speed_hz),
        "E-K-3",
        "The faulty planet tooth meets the ring Z_r/Z_p = 3.04 times per carrier revolution, which is what "
        "the text's 'three to four contacts' describes; 4.04 follows from the sign error above.",
    ),
    PrintedConstant(
        "rig_ring_teeth_concentric",
        "thesis_rig",
        "Z_s + 2 Z_p (must equal Z_r for standard gears)",
        73.0,
        "1",
        "Table 4.1",
        ("carrier", _rig_carrier_from_mesh()),
        lambda k, g: float(g.n_teeth_sun + 2 * g.n_teeth_planet),
        "E-K-4",
        "23 + 2*24 = 71, not 73: standard gears cannot be concentric. gearfault profile-shifts the gears "
        "to a common 49 mm centre distance (or accepts the mismatch with allow_nonconcentric).",
    ),
    PrintedConstant(
        "rig_sun_pitch_radius",
        "thesis_rig",
        "sun pitch radius",
        22.85e-3,
        "m",
        "Table 4.1",
        ("carrier", _rig_carrier_from_mesh()),
        lambda k, g: THESIS_RIG_MODULE_M * g.n_teeth_sun / 2,
        "E-K-5",
        "Module 2 mm gives a 23.0 mm reference radius; the printed value suggests a module of 1.987 mm.",
    ),
    PrintedConstant(
        "rig_planet_pitch_radius",
        "thesis_rig",
        "planet pitch radius",
        23.0e-3,
        "m",
        "Table 4.1",
        ("carrier", _rig_carrier_from_mesh()),
        lambda k, g: THESIS_RIG_MODULE_M * g.n_teeth_planet / 2,
        "E-K-5",
        "A 24-tooth planet meshing with a 23-tooth sun of radius 22.85 mm has a 23.85 mm pitch radius "
        "(24.0 mm at module 2), not 23 mm.",
    ),
    PrintedConstant(
        "rig_ring_pitch_radius",
        "thesis_rig",
        "ring pitch radius",
        149e-3,
        "m",
        "Table 4.1",
        ("carrier", _rig_carrier_from_mesh()),
        lambda k, g: THESIS_RIG_MODULE_M * g.n_teeth_ring / 2,
        "E-K-5",
        "A 73-tooth ring of module 2 has a 73 mm pitch radius (146 mm diameter); 149 mm is closer to a "
        "diameter or an outside radius.",
    ),
)


@dataclass(frozen=True, slots=True)
class PrintedComparison:
    """One printed constant beside its computed value.

    Attributes
    ----------
    key : str
        The :class:`PrintedConstant` identifier.
    gearset : str
        Name of its gear set.
    quantity : str
        The thesis's name for the constant.
    unit : str
        Unit of both values ("Hz", "m" or "1").
    where : str
        Where the thesis prints it.
    printed : float
        The printed value, in ``unit``.
    computed : float
        The value computed from the tooth counts at the constant's operating point, in ``unit``.
    relative_difference : float
        ``|computed - printed| / |printed|`` [-].
    consistent : bool
        True if ``relative_difference`` is at most the tolerance of :func:`compare_printed_constants`.
    is_reference : bool
        True for the constant the rig's operating speed is taken from (errata "reference").
    errata : str
        ERRATA id, "reference" or "", as in :class:`PrintedConstant`.
    explanation : str
        The constant's explanation.
    """

    key: str
    gearset: str
    quantity: str
    unit: str
    where: str
    printed: float
    computed: float
    relative_difference: float
    consistent: bool
    is_reference: bool
    errata: str
    explanation: str


def compare_printed_constants(
    gearsets: dict[str, PlanetaryGearSet] | None = None, *, rtol: float = CONSISTENCY_RTOL
) -> list[PrintedComparison]:
    """Every printed kinematic constant beside the value computed from the tooth counts.

    Parameters
    ----------
    gearsets : dict of str to PlanetaryGearSet, optional
        The gear sets by name; defaults to the two thesis sets. Constants of a set not given are skipped.
    rtol : float
        Relative difference [-] at or under which a constant counts as consistent; default
        :data:`CONSISTENCY_RTOL`.

    Returns
    -------
    list of PrintedComparison
        One row per constant of :data:`PRINTED_CONSTANTS` whose gear set is given, in that order.
    """
    if gearsets is None:
        gearsets = {"thesis_simulation": thesis_simulation_gearset(), "thesis_rig": thesis_rig_gearset()}
    rows = []
    for c in PRINTED_CONSTANTS:
        if c.gearset not in gearsets:
            continue
        g = gearsets[c.gearset]
        member, speed = c.operating_point
        k = kinematics(g, **{f"{member}_speed_hz": speed})
        value = float(c.compute(k, g))
        rel = abs(value - c.printed) / abs(c.printed)
        rows.append(
            PrintedComparison(
                c.key,
                c.gearset,
                c.quantity,
                c.unit,
                c.where,
                c.printed,
                value,
                rel,
                rel <= rtol,
                c.errata == "reference",
                c.errata,
                c.explanation,
            )
        )
    return rows

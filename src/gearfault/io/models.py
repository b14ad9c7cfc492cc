"""Models from a validated config: gear sets, the Lin & Parker model, the spur pair and model, the planetary models.

Unit conversions from the config's degrees to radians happen here and nowhere else. Every parameter a model refuses
becomes a :class:`~gearfault.core.errors.ConfigError` naming the config key (:mod:`gearfault.io.config` validates
the config itself).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping
from typing import Any

from gearfault.core.errors import ConfigError, GearfaultError
from gearfault.dynamics.lin_parker import LinParkerModel
from gearfault.gears.planetary import PlanetaryGearSet


def named_gearset(cfg: Mapping[str, Any], key: str, name: str, *, source: str = "config") -> PlanetaryGearSet:
    """The gear set ``name`` that config key ``key`` refers to, built from ``cfg["gearsets"][name]``.

    A name the ``gearsets`` section does not define is a :class:`ConfigError` naming the key, the value and
    the names that are defined (not a ``KeyError`` from deep inside a stage).

    Parameters
    ----------
    cfg : mapping
        A validated config (its ``gearsets`` section is read).
    key : str
        The config key that names the gear set (``"measured.gearset"``), for messages.
    name : str
        The gear set's name under ``gearsets``.
    source : str
        Where the config came from (a file name), the first word of every message.

    Returns
    -------
    PlanetaryGearSet
        As :func:`gearset_from_config` builds it.

    Raises
    ------
    ConfigError
        If ``gearsets`` has no entry ``name``, or the entry does not build.
    """
    sets = cfg.get("gearsets") or {}
    if name not in sets:
        raise ConfigError(
            f"{source}: config key {key!r} = {name!r}: not under 'gearsets' (defined: "
            f"{', '.join(sorted(sets)) or 'none'}); define it there or name one of those"
        )
    return gearset_from_config(name, sets[name], source=source)


def gearset_from_config(name: str, spec: Mapping[str, Any], *, source: str = "config") -> PlanetaryGearSet:
    """Build a :class:`PlanetaryGearSet` from the config entry ``gearsets.<name>``.

    The entry gives either tabulated ``radii`` (base and tip radii [m], pressure angles [deg]) or a ``module``
    (module [m], pressure angle [deg], optional centre distance and planet profile shift); the angles, and the
    optional ``planet_angles_deg``, are converted to radians here.

    Parameters
    ----------
    name : str
        The gear set's name (``gearsets.<name>``), also given to the gear set.
    spec : mapping
        The entry: tooth numbers, ``n_planets``, members and direction, and ``radii`` or ``module``.
    source : str
        As for :func:`named_gearset`.

    Returns
    -------
    PlanetaryGearSet
        The validated gear set, named ``name``.

    Raises
    ------
    ConfigError
        Naming ``gearsets.<name>``: both or neither of ``radii`` and ``module``, planet angles that are not one
        per planet, 0 first and strictly increasing below 360 deg, or a gear set the geometry refuses.
    """
    key = f"gearsets.{name}"
    has_r, has_m = "radii" in spec, "module" in spec
    if has_r == has_m:
        raise ConfigError(
            f"{source}: config key {key!r}: give exactly one of 'radii' (tabulated base/tip radii) or "
            f"'module' (module and profile shift); got {'both' if has_r else 'neither'}"
        )
    common: dict[str, Any] = dict(
        n_teeth_sun=spec["n_teeth_sun"],
        n_teeth_planet=spec["n_teeth_planet"],
        n_teeth_ring=spec["n_teeth_ring"],
        n_planets=spec["n_planets"],
        fixed_member=spec.get("fixed_member", "ring"),
        input_member=spec.get("input_member", "sun"),
        input_direction=spec.get("input_direction", "cw"),
        allow_nonconcentric=spec.get("allow_nonconcentric", False),
        allow_unassemblable=spec.get("allow_unassemblable", False),
        name=name,
    )
    angles = spec.get("planet_angles_deg")
    if angles is not None:
        _check_planet_angles(angles, spec["n_planets"], f"{source}: config key '{key}.planet_angles_deg'")
        common["planet_angles_rad"] = tuple(math.radians(a) for a in angles)
    try:
        if has_r:
            r = spec["radii"]
            return PlanetaryGearSet(
                base_radius_sun_m=r["base_radius_sun_m"],
                base_radius_planet_m=r["base_radius_planet_m"],
                base_radius_ring_m=r["base_radius_ring_m"],
                tip_radius_sun_m=r["tip_radius_sun_m"],
                tip_radius_planet_m=r["tip_radius_planet_m"],
                tip_radius_ring_m=r["tip_radius_ring_m"],
                pressure_angle_sun_rad=math.radians(r["pressure_angle_sun_deg"]),
                pressure_angle_ring_rad=math.radians(r["pressure_angle_ring_deg"]),
                planet_base_thickness_m=r.get("planet_base_thickness_m"),
                **common,
            )
        m = spec["module"]
        return PlanetaryGearSet.from_module(
            module_m=m["module_m"],
            pressure_angle_rad=math.radians(m["pressure_angle_deg"]),
            centre_distance_m=m.get("centre_distance_m"),
            profile_shift_planet=m.get("profile_shift_planet"),
            addendum_coefficient=m.get("addendum_coefficient", 1.0),
            **common,
        )
    except GearfaultError as exc:
        raise ConfigError(f"{source}: config key {key!r}: {exc}") from None


def _check_planet_angles(angles: list[float], n_planets: int, where: str) -> None:
    """The planet angles in degrees, as the config gives them: one per planet, 0 first, increasing below 360."""
    if not angles or len(angles) != n_planets:
        raise ConfigError(f"{where} = {angles}: give one angle per planet (n_planets = {n_planets}), or null")
    if angles[0] != 0:
        raise ConfigError(f"{where} = {angles}: the first planet is the reference, at 0 deg")
    if any(b <= a for a, b in itertools.pairwise(angles)) or angles[-1] >= 360:
        raise ConfigError(f"{where} = {angles}: angles must increase strictly, counter-clockwise, below 360 deg")


def lin_parker_from_config(model: Mapping[str, Any], *, n_planets: int, source: str = "config") -> LinParkerModel:
    """Build a :class:`LinParkerModel` from ``modal_table.model`` (degrees converted to radians).

    Parameters
    ----------
    model : mapping
        The model's parameters as :class:`LinParkerModel` names them, with ``pressure_angle_sun_deg`` and
        ``pressure_angle_ring_deg`` [deg] in place of the angles in radians.
    n_planets : int
        Number of planets of the model.
    source : str
        As for :func:`named_gearset`.

    Returns
    -------
    LinParkerModel
        The model with ``n_planets`` planets.

    Raises
    ------
    ConfigError
        Naming ``modal_table.model`` (also for the planetary section's model, which this builds too), if a
        parameter is unknown, missing or refused by the model.
    """
    params = {k: v for k, v in model.items() if not k.endswith("_deg")}
    try:
        return LinParkerModel(
            n_planets=n_planets,
            pressure_angle_sun_rad=math.radians(model["pressure_angle_sun_deg"]),
            pressure_angle_ring_rad=math.radians(model["pressure_angle_ring_deg"]),
            **params,
        )
    except GearfaultError as exc:
        raise ConfigError(f"{source}: config key 'modal_table.model': {exc}") from None
    except TypeError as exc:
        raise ConfigError(f"{source}: config key 'modal_table.model': {exc}") from None


def spur_pair_from_config(pair: Mapping[str, Any], *, profile_shift: float = 0.0, source: str = "config") -> Any:
    """Build a :class:`~gearfault.gears.spur_pair.SpurPair` from ``spur.pair`` (X_1 = -X_2 = profile_shift).

    Parameters
    ----------
    pair : mapping
        The ``spur.pair`` section: the :class:`~gearfault.gears.spur_pair.SpurPair` parameters, with
        ``pressure_angle_deg`` [deg] for the pressure angle.
    profile_shift : float
        Profile shift coefficient X_1 of the pinion [-]; the gear gets -X_1.
    source : str
        As for :func:`named_gearset`.

    Returns
    -------
    SpurPair
        The pinion-gear pair, shifted by +-``profile_shift``.

    Raises
    ------
    ConfigError
        Naming ``spur.pair``, if the pair refuses its parameters.
    """
    from gearfault.gears.spur_pair import SpurPair

    params = {k: v for k, v in pair.items() if k != "pressure_angle_deg"}
    try:
        return SpurPair(
            pressure_angle_rad=math.radians(pair["pressure_angle_deg"]),
            profile_shift_pinion=profile_shift,
            profile_shift_gear=-profile_shift,
            **params,
        )
    except GearfaultError as exc:
        raise ConfigError(f"{source}: config key 'spur.pair': {exc}") from None


def spur_model_from_config(spur: Mapping[str, Any], case: str, *, source: str = "config") -> Any:
    """Build the :class:`~gearfault.dynamics.spur.SpurModel` of one case (healthy, pitted, cracked).

    Parameters
    ----------
    spur : mapping
        The ``spur`` section: ``pair``, ``model`` and the ``crack`` and ``pitting`` parameters.
    case : str
        "cracked" adds the tooth crack of ``spur.crack.depth_ratio``, "pitted" the pitting of ``spur.pitting``;
        any other value builds the healthy model.
    source : str
        As for :func:`named_gearset`.

    Returns
    -------
    SpurModel
        The 6-DOF spur-pair model of the case.

    Raises
    ------
    ConfigError
        Naming ``spur.pair``, ``spur.model``, ``spur.crack.depth_ratio`` or ``spur.pitting`` (the last also for
        an error of the model itself).
    """
    from gearfault.dynamics.spur import SpurModel, SpurModelParams
    from gearfault.gears.faults import ToothPitting
    from gearfault.gears.mesh_stiffness import ToothCrack

    pair = spur_pair_from_config(spur["pair"], source=source)
    try:
        params = SpurModelParams(**spur["model"])
    except GearfaultError as exc:
        raise ConfigError(f"{source}: config key 'spur.model': {exc}") from None
    crack = pitting = None
    try:
        if case == "cracked":
            crack = ToothCrack(depth_ratio=spur["crack"]["depth_ratio"])
    except GearfaultError as exc:
        raise ConfigError(f"{source}: config key 'spur.crack.depth_ratio': {exc}") from None
    try:
        if case == "pitted":
            pitting = ToothPitting(**spur["pitting"])
        return SpurModel(pair=pair, params=params, crack=crack, pitting=pitting)
    except GearfaultError as exc:
        raise ConfigError(f"{source}: config key 'spur.pitting': {exc}") from None


def planetary_model_from_config(cfg: Mapping[str, Any], kind: str, case: str, *, source: str = "config") -> Any:
    """Build the rotational or 15-DOF planetary model of one case from a validated config.

    Parameters
    ----------
    cfg : mapping
        A validated config: its ``planetary`` section and the gear set it names under ``gearsets``.
    kind : str
        "rotational" for :class:`~gearfault.dynamics.planetary_rotational.RotationalPlanetaryModel`; any other
        value builds the 15-DOF :class:`~gearfault.dynamics.planetary_nonlinear.NonlinearPlanetaryModel`.
    case : str
        "sun_crack" or "planet_crack" cracks the configured sun or planet tooth (depth
        ``planetary.crack_depth_ratio``); any other value is healthy.
    source : str
        As for :func:`named_gearset`.

    Returns
    -------
    RotationalPlanetaryModel or NonlinearPlanetaryModel
        The model of ``planetary.gearset`` at ``planetary.sun_speed_hz`` and ``planetary.input_torque_n_m``.

    Raises
    ------
    ConfigError
        Naming the key, if the gear set, the Lin & Parker parameters, the crack or the model are refused.
    """
    from gearfault.dynamics.planetary_nonlinear import NonlinearPlanetaryModel
    from gearfault.dynamics.planetary_rotational import Damping, RotationalPlanetaryModel
    from gearfault.gears.mesh_stiffness import ToothCrack

    p = cfg["planetary"]
    name = p["gearset"]
    gearset = named_gearset(cfg, "planetary.gearset", name, source=source)
    params = lin_parker_from_config(p["model"], n_planets=gearset.n_planets, source=source)
    try:
        sun_crack = ToothCrack(p["crack_depth_ratio"], tooth=p["faulty_sun_tooth"]) if case == "sun_crack" else None
        planet_crack = (
            ToothCrack(p["crack_depth_ratio"], tooth=p["faulty_planet_tooth"]) if case == "planet_crack" else None
        )
    except GearfaultError as exc:
        raise ConfigError(f"{source}: config key 'planetary.crack_depth_ratio': {exc}") from None
    common = dict(
        sun_speed_hz=p["sun_speed_hz"],
        input_torque_n_m=p["input_torque_n_m"],
        sun_fault=sun_crack,
        planet_fault=planet_crack,
        faulty_planet=p["faulty_planet"],
        points_per_mesh=p["points_per_mesh"],
        face_width_m=p["face_width_m"],
    )
    try:
        if kind == "rotational":
            return RotationalPlanetaryModel(
                gearset,
                params,
                damping=Damping(p["damping_model"], p["damping_ratio"], p["damping_reference_hz"]),
                stiffness_form=p["stiffness_form"],
                n_harmonics=p["n_harmonics"],
                **common,
            )
        return NonlinearPlanetaryModel(
            gearset, params, damping_ratio=p["damping_ratio"], damping_reference_hz=p["damping_reference_hz"], **common
        )
    except GearfaultError as exc:
        raise ConfigError(f"{source}: config key 'planetary': {exc}") from None


def dynamic_rig_from_config(measured: Mapping[str, Any], *, source: str = "config") -> Any:
    """The :class:`~gearfault.rig.dynamic.DynamicRigParameters` of a validated ``measured`` section.

    Parameters
    ----------
    measured : mapping
        The ``measured`` section: ``carrier_speed_hz``, ``bandpass`` aside, and the ``dynamic_rig`` parameters.
    source : str
        Names the config in error messages.

    Returns
    -------
    DynamicRigParameters
        The rig at the section's carrier speed, its housing modes as
        :class:`~gearfault.rig.transfer.HousingMode`.

    Raises
    ------
    ConfigError
        Naming ``measured.dynamic_rig`` and the refused value, when the rig's checks refuse a combination the
        schema allows (a housing mode above the Nyquist frequency, an odd ``steps_per_sample``).
    """
    from gearfault.rig.dynamic import DynamicRigParameters
    from gearfault.rig.transfer import HousingMode

    spec = dict(measured["dynamic_rig"])
    try:
        modes = tuple(HousingMode(**mode) for mode in spec.pop("housing_modes"))
        return DynamicRigParameters(
            carrier_speed_hz=measured["carrier_speed_hz"],
            housing_modes=modes,
            motor_order_amplitudes_m_s2=tuple(spec.pop("motor_order_amplitudes_m_s2")),
            line_amplitudes_m_s2=tuple(spec.pop("line_amplitudes_m_s2")),
            **spec,
        )
    except GearfaultError as exc:
        raise ConfigError(f"{source}: config key 'measured.dynamic_rig': {exc}") from None

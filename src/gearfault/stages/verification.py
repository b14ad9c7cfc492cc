"""Verification stages: kinematics, the Lin & Parker modal table and mesh phasing.

Each stage function takes the stage's config (a plain dict as the workflow
passes it), computes, and writes one netCDF artefact.
"""

from __future__ import annotations

import dataclasses
import logging
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from gearfault.core.errata import errata_attr
from gearfault.dynamics.lin_parker import lin_parker_1999_example
from gearfault.dynamics.modal import modal_analysis
from gearfault.dynamics.reference import LIN_PARKER_1999_TABLE_2, THESIS_TABLE_3_2_COMPUTED
from gearfault.gears.examples import compare_printed_constants
from gearfault.gears.geometry import base_thickness_from_pitch
from gearfault.gears.kinematics import kinematics
from gearfault.gears.phasing import TABLE_3_4_PLANET_ROTATION, all_configurations, mesh_phasing
from gearfault.io.artefacts import write_artefact
from gearfault.io.config import lin_parker_from_config, named_gearset, validate_config
from gearfault.io.schemas import SCHEMA_KINEMATICS, SCHEMA_MODAL, SCHEMA_PHASING

log = logging.getLogger(__name__)


FLAG = {"flag_values": np.array([0, 1], dtype=np.int8), "flag_meanings": "false true", "units": "1"}


def _flag(values: Any) -> np.ndarray:
    return np.asarray(values, dtype=np.int8)


def _str(values: Any) -> np.ndarray:
    return np.asarray(values, dtype=object)


def _validated(stage_config: Mapping[str, Any]) -> dict[str, Any]:
    return validate_config(stage_config, source="stage parameters")


# --------------------------------------------------------------------------- kinematics
_KIN_VARS: dict[str, tuple[str, str]] = {
    "sun_speed_hz": ("Hz", "sun speed (signed, counter-clockwise positive)"),
    "carrier_speed_hz": ("Hz", "carrier speed (signed)"),
    "ring_speed_hz": ("Hz", "ring speed (signed)"),
    "planet_speed_rel_carrier_hz": ("Hz", "planet speed relative to the carrier (signed)"),
    "planet_speed_abs_hz": ("Hz", "absolute planet speed (signed)"),
    "mesh_frequency_hz": ("Hz", "mesh frequency Z_r |f_r - f_c|"),
    "sun_fault_hz": ("Hz", "sun local-fault frequency N |f_s - f_c|"),
    "planet_fault_one_side_hz": ("Hz", "planet local-fault frequency, one flank side, f_m / Z_p"),
    "planet_fault_both_sides_hz": ("Hz", "planet local-fault frequency, sun and ring sides, 2 f_m / Z_p"),
    "ring_fault_hz": ("Hz", "ring local-fault frequency N |f_r - f_c|"),
    "planet_pass_hz": ("Hz", "planet-pass frequency past a housing-fixed sensor, N |f_c|"),
    "mesh_period_s": ("s", "mesh period"),
    "carrier_period_s": ("s", "carrier revolution period"),
    "mesh_order_carrier": ("1", "mesh frequency in carrier orders"),
    "hunting_period_planet_fault_carrier_revs": (
        "1",
        "hunting period of a planet fault, Z_p/gcd(Z_p, Z_r), carrier revolutions",
    ),
    "hunting_period_sun_fault_carrier_revs": (
        "1",
        "hunting period of a sun fault, Z_s/gcd(Z_s, Z_r), carrier revolutions",
    ),
    "concentricity_error_m": ("m", "sun-planet minus ring-planet operating centre distance"),
    "assembly_ratio": ("1", "(Z_s + Z_r)/N; an integer when equally spaced planets can be assembled"),
}


def run_kinematics(stage_config: Mapping[str, Any], out: str | Path) -> Path:
    """Stage ``kinematics``: frequencies of each gear set and the thesis's printed constants.

    Parameters
    ----------
    stage_config : mapping
        ``{"gearsets": {...}, "kinematics": {...}}`` as in the workflow config.
    out : path-like
        Output netCDF file.
    """
    cfg = _validated(stage_config)
    kcfg = cfg["kinematics"]
    names = list(kcfg["gearsets"])
    sets = {n: named_gearset(cfg, "kinematics.gearsets", n, source="stage parameters") for n in names}
    results = []
    for n in names:
        ((member, speed),) = kcfg["operating_points"][n].items()
        results.append(kinematics(sets[n], **{member: speed}))
        log.info("kinematics %s: f_m = %.4f Hz", n, results[-1].mesh_frequency_hz)
    ds = xr.Dataset(coords={"gearset": ("gearset", _str(names), {"units": "1", "long_name": "gear set name"})})
    for key, (unit, long_name) in _KIN_VARS.items():
        ds[key] = (
            "gearset",
            np.array([getattr(r, key) for r in results], dtype=float),
            {"units": unit, "long_name": long_name},
        )
    for key in ("n_teeth_sun", "n_teeth_planet", "n_teeth_ring", "n_planets"):
        ds[key] = ("gearset", np.array([getattr(sets[n], key) for n in names], dtype=np.int32), {"units": "1"})
    ds["assemblable"] = ("gearset", _flag([r.assemblable for r in results]), dict(FLAG))
    ds["concentric"] = ("gearset", _flag([r.concentric for r in results]), dict(FLAG))
    ds["contact_ratio_sun_planet"] = (
        "gearset",
        np.array([sets[n].contact_ratio_sun_planet for n in names]),
        {"units": "1"},
    )
    ds["contact_ratio_ring_planet"] = (
        "gearset",
        np.array([sets[n].contact_ratio_ring_planet for n in names]),
        {"units": "1"},
    )
    rows = compare_printed_constants(sets, rtol=kcfg["consistency_rtol"])
    ds = ds.assign_coords(
        printed=("printed", _str([r.key for r in rows]), {"units": "1", "long_name": "constant printed in the thesis"})
    )
    ds["printed_gearset"] = ("printed", _str([r.gearset for r in rows]), {"units": "1"})
    ds["printed_quantity"] = ("printed", _str([r.quantity for r in rows]), {"units": "1"})
    ds["printed_where"] = ("printed", _str([r.where for r in rows]), {"units": "1"})
    ds["printed_unit"] = ("printed", _str([r.unit for r in rows]), {"units": "1"})
    ds["printed_value"] = (
        "printed",
        np.array([r.printed for r in rows]),
        {"units": "mixed: see printed_unit", "long_name": "value printed in the thesis"},
    )
    ds["computed_value"] = (
        "printed",
        np.array([r.computed for r in rows]),
        {"units": "mixed: see printed_unit", "long_name": "value computed by gearfault"},
    )
    ds["relative_difference"] = ("printed", np.array([r.relative_difference for r in rows]), {"units": "1"})
    ds["consistent"] = ("printed", _flag([r.consistent for r in rows]), dict(FLAG))
    ds["is_reference"] = ("printed", _flag([r.is_reference for r in rows]), dict(FLAG))
    ds["errata_id"] = ("printed", _str([r.errata for r in rows]), {"units": "1"})
    ds["explanation"] = ("printed", _str([r.explanation for r in rows]), {"units": "1"})
    ids = sorted({r.errata for r in rows if r.errata.startswith("E-")})
    return write_artefact(
        ds,
        out,
        schema=SCHEMA_KINEMATICS,
        config=stage_config,
        title="Kinematics of the thesis gear sets and the constants the thesis prints",
        extra_attrs={"errata": errata_attr(*ids), "n_inconsistent_printed": int(sum(not r.consistent for r in rows))},
    )


# --------------------------------------------------------------------------- modal table
def run_modal_table(stage_config: Mapping[str, Any], out: str | Path) -> Path:
    """Stage ``modal-table``: Lin & Parker (1999) natural frequencies, types and shapes.

    Parameters
    ----------
    stage_config : mapping
        ``{"gearsets": {...}, "modal_table": {...}}``.
    out : path-like
        Output netCDF file.
    """
    cfg = _validated(stage_config)
    mcfg = cfg["modal_table"]
    ns = sorted(set(mcfg["n_planets"]))
    results = {n: modal_analysis(lin_parker_from_config(mcfg["model"], n_planets=n)) for n in ns}
    n_modes = max(3 * (n + 3) for n in ns)
    freq = np.full((len(ns), n_modes), np.nan)
    kind = np.full((len(ns), n_modes), "", dtype=object)
    mult = np.zeros((len(ns), n_modes), dtype=np.int32)
    shape = np.full((len(ns), n_modes, n_modes), np.nan)
    labels = np.full((len(ns), n_modes), "", dtype=object)
    for i, n in enumerate(ns):
        r = results[n]
        k = r.frequencies_hz.size
        freq[i, :k] = r.frequencies_hz
        kind[i, :k] = r.mode_type
        mult[i, :k] = r.multiplicity
        shape[i, :k, :k] = r.shapes
        labels[i, :k] = r.dof_labels
    # Comparison table: every distinct frequency per (N, type) against the published one.
    t_n, t_type, t_ref, t_thesis, t_ours, t_mult = [], [], [], [], [], []
    is_default_model = lin_parker_from_config(mcfg["model"], n_planets=3) == lin_parker_1999_example(3)
    for n in ns:
        r = results[n]
        for t in ("rotational", "translational", "planet"):
            ours = r.of_type(t)
            ref = np.asarray(LIN_PARKER_1999_TABLE_2.get(n, {}).get(t, ()), dtype=float)
            thesis = np.asarray(THESIS_TABLE_3_2_COMPUTED.get(t, ()) if n == 3 else (), dtype=float)
            for j, f in enumerate(ours):
                t_n.append(n)
                t_type.append(t)
                t_ours.append(f)
                t_ref.append(ref[j] if ref.size == ours.size and is_default_model else np.nan)
                t_thesis.append(thesis[j] if thesis.size == ours.size and is_default_model else np.nan)
                t_mult.append(1 if t == "rotational" else (2 if t == "translational" else n - 3))
    t_ref_a, t_ours_a = np.array(t_ref), np.array(t_ours)
    with np.errstate(invalid="ignore", divide="ignore"):
        rel = np.where(
            t_ref_a > 0, np.abs(t_ours_a - t_ref_a) / t_ref_a, np.where(t_ref_a == 0, np.abs(t_ours_a), np.nan)
        )
    checked = ~np.isnan(rel)
    max_rel = float(np.max(rel[checked])) if checked.any() else math.nan
    passes = bool(checked.any() and max_rel <= mcfg["reference_rtol"])
    log.info("modal table: max relative error against Lin & Parker = %.3e (%s)", max_rel, "pass" if passes else "FAIL")
    ds = xr.Dataset(
        {
            "frequency_hz": (("n_planets", "mode"), freq, {"units": "Hz", "long_name": "undamped natural frequency"}),
            "mode_type": (("n_planets", "mode"), kind, {"units": "1", "long_name": "rotational/translational/planet"}),
            "multiplicity": (("n_planets", "mode"), mult, {"units": "1"}),
            "mode_shape": (
                ("n_planets", "dof", "mode"),
                shape,
                {"units": "kg-1/2", "long_name": "mass-normalised mode shape"},
            ),
            "dof_label": (("n_planets", "dof"), labels, {"units": "1"}),
            "table_n_planets": ("row", np.array(t_n, dtype=np.int32), {"units": "1"}),
            "table_mode_type": ("row", _str(t_type), {"units": "1"}),
            "table_multiplicity": ("row", np.array(t_mult, dtype=np.int32), {"units": "1"}),
            "reference_hz": ("row", t_ref_a, {"units": "Hz", "long_name": "Lin & Parker (1999) Table 2"}),
            "thesis_computed_hz": (
                "row",
                np.array(t_thesis),
                {"units": "Hz", "long_name": "thesis Table 3.2 'Computed' column (not reproducible, E-LP-2)"},
            ),
            "gearfault_hz": ("row", t_ours_a, {"units": "Hz"}),
            "relative_error": ("row", rel, {"units": "1", "long_name": "|gearfault - reference| / reference"}),
        },
        coords={
            "n_planets": ("n_planets", np.array(ns, dtype=np.int32), {"units": "1"}),
            "mode": ("mode", np.arange(n_modes, dtype=np.int32), {"units": "1"}),
            "dof": ("dof", np.arange(n_modes, dtype=np.int32), {"units": "1"}),
            "row": ("row", np.arange(len(t_n), dtype=np.int32), {"units": "1"}),
        },
    )
    return write_artefact(
        ds,
        out,
        schema=SCHEMA_MODAL,
        config=stage_config,
        title="Natural frequencies of the Lin & Parker (1999) planetary model",
        extra_attrs={
            "errata": errata_attr("E-LP-1", "E-LP-2"),
            "reference": "Lin & Parker (1999), J. Vib. Acoust. 121:316-321, Table 2",
            "max_relative_error": max_rel,
            "reference_rtol": float(mcfg["reference_rtol"]),
            "reference_check_passed": int(passes),
            "model_is_lin_parker_example": int(is_default_model),
        },
    )


# --------------------------------------------------------------------------- mesh phasing
THESIS_TABLE_3_6 = {"gamma_sn": (0.0, -1 / 3, -2 / 3), "gamma_rn": (0.0, 1 / 3, 2 / 3), "gamma_rs": -0.2811}


def _standard_planet(gearset: Any) -> Any:
    """The same set with a standard planet tooth (half the circular pitch on the operating pitch circle)."""
    r_w = gearset.base_radius_planet_m / math.cos(gearset.pressure_angle_sun_rad)
    s = math.pi * r_w / gearset.n_teeth_planet
    tb = base_thickness_from_pitch(s, r_w, gearset.pressure_angle_sun_rad)
    return dataclasses.replace(gearset, planet_base_thickness_m=tb), tb


def run_mesh_phasing(stage_config: Mapping[str, Any], out: str | Path) -> Path:
    """Stage ``mesh-phasing``: gamma_sn, gamma_rn, gamma_rs for each gear set and arrangement.

    Parameters
    ----------
    stage_config : mapping
        ``{"gearsets": {...}, "mesh_phasing": {...}}``.
    out : path-like
        Output netCDF file.
    """
    cfg = _validated(stage_config)
    pcfg = cfg["mesh_phasing"]
    names = list(pcfg["gearsets"])
    sets = [named_gearset(cfg, "mesh_phasing.gearsets", n, source="stage parameters") for n in names]
    bp = pcfg["base_pitch"]
    res = [mesh_phasing(g, base_pitch=bp) for g in sets]
    thesis = [mesh_phasing(g, variant="thesis") for g in sets]
    std = [_standard_planet(g) for g in sets]
    std_res = [mesh_phasing(g2, base_pitch=bp) for g2, _ in std]
    n_pl = max(g.n_planets for g in sets)

    def per_planet(attr: str, results: list[Any]) -> np.ndarray:
        a = np.full((len(sets), n_pl), np.nan)
        for i, r in enumerate(results):
            v = getattr(r, attr)
            a[i, : len(v)] = v
        return a

    geo_fields = [f.name for f in dataclasses.fields(res[0].geometry)]
    ds = xr.Dataset(
        coords={
            "gearset": ("gearset", _str(names), {"units": "1"}),
            "planet": ("planet", np.arange(1, n_pl + 1, dtype=np.int32), {"units": "1"}),
        }
    )
    angles = np.full((len(sets), n_pl), np.nan)
    for i, g in enumerate(sets):
        angles[i, : g.n_planets] = np.degrees(g.planet_angles)
    ds["planet_angle_deg"] = (("gearset", "planet"), angles, {"units": "degree"})
    for attr, long in (
        ("gamma_sn", "sun-planet mesh phase of planet n relative to planet 1 (eqs 3.54/3.55)"),
        ("gamma_rn", "ring-planet mesh phase of planet n relative to planet 1"),
        ("gamma_rs_per_planet", "ring-planet relative to sun-planet mesh phase of planet n (eq 3.56)"),
        ("gamma_rn_hat", "ring-planet mesh of planet n relative to the sun-planet mesh of planet 1 (eq 3.58)"),
    ):
        ds[attr] = (
            ("gearset", "planet"),
            per_planet(attr, res),
            {"units": "1", "long_name": long + ", fraction of T_m"},
        )
    ds["gamma_rs"] = (
        "gearset",
        np.array([r.gamma_rs for r in res]),
        {"units": "1", "long_name": "gamma_rs of planet 1 from the contact geometry (eqs 3.62-3.70, corrected)"},
    )
    ds["gamma_rs_tooth_angle"] = (
        "gearset",
        np.array([r.gamma_rs_tooth_angle for r in res]),
        {"units": "1", "long_name": "gamma_rs from the planet flank angles (independent route), mod 1"},
    )
    ds["routes_agree"] = ("gearset", _flag([r.routes_agree for r in res]), dict(FLAG))
    ds["gamma_rs_thesis_variant"] = (
        "gearset",
        np.array([r.gamma_rs for r in thesis]),
        {"units": "1", "long_name": "thesis variant: sun base pitch, printed sign (E-MP-2)"},
    )
    ds["gamma_rs_standard_planet"] = (
        "gearset",
        np.array([r.gamma_rs for r in std_res]),
        {"units": "1", "long_name": "gamma_rs with a standard planet tooth thickness (E-MP-4)"},
    )
    ds["planet_base_thickness_m"] = (
        "gearset",
        np.array([g.planet_base_thickness_m or np.nan for g in sets]),
        {"units": "m"},
    )
    ds["standard_planet_base_thickness_m"] = ("gearset", np.array([tb for _, tb in std]), {"units": "m"})
    ds["q3_before_p2"] = ("gearset", _flag([r.q3_before_p2 for r in res]), dict(FLAG))
    ds["assemblable"] = ("gearset", _flag([not g.assembly_violations() for g in sets]), dict(FLAG))
    ds["contact_ratio_sun_planet"] = ("gearset", np.array([r.contact_ratio_sun_planet for r in res]), {"units": "1"})
    ds["contact_ratio_ring_planet"] = ("gearset", np.array([r.contact_ratio_ring_planet for r in res]), {"units": "1"})
    for f in geo_fields:
        ds[f"geometry_{f}"] = (
            "gearset",
            np.array([getattr(r.geometry, f) for r in res]),
            {"units": "m", "long_name": f"{f.removesuffix('_m').upper()} (eqs 3.62-3.69)"},
        )
    ds["planet_rotation"] = ("gearset", _str([r.planet_rotation for r in res]), {"units": "1"})
    ds["progression"] = ("gearset", _str([r.progression for r in res]), {"units": "1"})
    # Every arrangement of thesis Table 3.4.
    confs = list(TABLE_3_4_PLANET_ROTATION)
    ds = ds.assign_coords(configuration=("configuration", np.arange(len(confs), dtype=np.int32), {"units": "1"}))
    ds["config_fixed"] = ("configuration", _str([c[0] for c in confs]), {"units": "1"})
    ds["config_input"] = ("configuration", _str([c[1] for c in confs]), {"units": "1"})
    ds["config_input_direction"] = ("configuration", _str([c[2] for c in confs]), {"units": "1"})
    ds["config_planet_rotation_table_3_4"] = (
        "configuration",
        _str([TABLE_3_4_PLANET_ROTATION[c] for c in confs]),
        {"units": "1"},
    )
    allc = [all_configurations(g, base_pitch=bp) for g in sets]
    ds["config_planet_rotation"] = (
        ("gearset", "configuration"),
        _str([[r.planet_rotation for r in rs] for rs in allc]),
        {"units": "1", "long_name": "planet sense of rotation from the kinematics"},
    )
    ds["config_progression"] = (
        ("gearset", "configuration"),
        _str([[r.progression for r in rs] for rs in allc]),
        {"units": "1"},
    )
    gsn = np.full((len(sets), len(confs), n_pl), np.nan)
    grs = np.full((len(sets), len(confs), n_pl), np.nan)
    for i, rs in enumerate(allc):
        for j, r in enumerate(rs):
            gsn[i, j, : len(r.gamma_sn)] = r.gamma_sn
            grs[i, j, : len(r.gamma_rs_per_planet)] = r.gamma_rs_per_planet
    ds["config_gamma_sn"] = (("gearset", "configuration", "planet"), gsn, {"units": "1"})
    ds["config_gamma_rs_per_planet"] = (("gearset", "configuration", "planet"), grs, {"units": "1"})
    # The thesis's Table 3.6, for the set it was printed for.
    ds["thesis_table_3_6_gamma_sn"] = (
        "planet",
        np.resize(np.array(THESIS_TABLE_3_6["gamma_sn"]), n_pl),
        {"units": "1", "long_name": "Table 3.6 (28/36/100)"},
    )
    ds["thesis_table_3_6_gamma_rn"] = (
        "planet",
        np.resize(np.array(THESIS_TABLE_3_6["gamma_rn"]), n_pl),
        {"units": "1", "long_name": "Table 3.6 (28/36/100)"},
    )
    explanation = (
        "Thesis Table 3.6 prints gamma_rs = -0.2811. Eqs 3.68-3.70 give |gamma_rs| = 0.2811 only with the SUN's "
        "base pitch (5.7222 mm); the construction wraps lengths on the PLANET base circle, whose pitch (5.7072 mm) "
        "gives 0.3264. Q3 lies before P2 (B2Q3 < B2P2), so by the thesis's own rule the sign is positive. An "
        "independent formula from the planet flank angles, gamma_rs = Z_p/2 - Z_p (s_b/r_bp - inv a_s - inv a_r)/2pi "
        "(mod 1), gives the same 0.3264. The printed base thickness 5.7072 mm equals the planet base pitch; a "
        "standard planet tooth gives gamma_rs = 0.5. (Z_s + Z_r)/N = 128/3, so gamma_rs differs per planet."
    )
    return write_artefact(
        ds,
        out,
        schema=SCHEMA_PHASING,
        config=stage_config,
        title="Mesh phasing of the thesis gear sets (Parker & Lin 2004)",
        extra_attrs={
            "errata": errata_attr("E-MP-1", "E-MP-2", "E-MP-3", "E-MP-4", "E-MP-5", "E-MP-6"),
            "thesis_printed_gamma_rs": THESIS_TABLE_3_6["gamma_rs"],
            "gamma_rs_explanation": explanation,
            "base_pitch": bp,
            "reference": "Parker & Lin (2004), J. Mech. Des. 126:365-370; thesis eqs 3.54-3.70, Tables 3.4-3.6",
        },
    )

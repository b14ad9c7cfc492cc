"""Verification stages: kinematics, the Lin & Parker modal table and mesh phasing.

Each stage function takes the stage's config (a plain dict as the workflow
passes it), computes, and writes one netCDF artefact. ``THESIS_TABLE_3_6`` holds
the mesh phases thesis Table 3.6 prints, stored beside gearfault's; ``log`` is the
module's logger.
"""

from __future__ import annotations

import dataclasses
import logging
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from gearfault.core.errata import errata_attr
from gearfault.dynamics.lin_parker import lin_parker_1999_example
from gearfault.dynamics.modal import modal_analysis
from gearfault.dynamics.reference import LIN_PARKER_1999_TABLE_2, THESIS_TABLE_3_2_COMPUTED
from gearfault.gears.examples import compare_printed_constants
from gearfault.gears.geometry import base_thickness_from_pitch
from gearfault.gears.kinematics import kinematics
from gearfault.gears.phasing import TABLE_3_4_PLANET_ROTATION, all_configurations, mesh_phasing
from gearfault.io.codecs.verification import (
    KINEMATIC_QUANTITIES,
    KINEMATICS,
    MESH_PHASING,
    MODAL_TABLE,
    PLANET_PHASES,
    KinematicsArtefact,
    MeshPhasingArtefact,
    ModalTableArtefact,
)
from gearfault.io.config import validate_config
from gearfault.io.models import lin_parker_from_config, named_gearset

log = logging.getLogger(__name__)


def _validated(stage_config: Mapping[str, Any]) -> dict[str, Any]:
    return validate_config(stage_config, source="stage parameters")


# --------------------------------------------------------------------------- kinematics
def run_kinematics(stage_config: Mapping[str, Any], out: str | Path) -> Path:
    """Stage ``kinematics``: frequencies of each gear set and the thesis's printed constants.

    Parameters
    ----------
    stage_config : mapping
        ``{"gearsets": {...}, "kinematics": {...}}`` as in the workflow config: it reads
        ``kinematics.gearsets`` (names under ``gearsets``), ``kinematics.operating_points`` (one member's speed
        per gear set) and ``kinematics.consistency_rtol`` (the tolerance of the printed-constant check).
    out : path-like
        Output netCDF file (``results/verification/kinematics.nc``).

    Returns
    -------
    Path
        The kinematics artefact's path.

    Raises
    ------
    ConfigError
        If the config is invalid, a listed gear set is not defined, or one has no operating point.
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
    rows = compare_printed_constants(sets, rtol=kcfg["consistency_rtol"])
    ids = sorted({r.errata for r in rows if r.errata.startswith("E-")})
    record = KinematicsArtefact(
        gearset=np.array(names),
        quantities={key: np.array([getattr(r, key) for r in results], dtype=float) for key in KINEMATIC_QUANTITIES},
        **{
            key: np.array([getattr(sets[n], key) for n in names])
            for key in ("n_teeth_sun", "n_teeth_planet", "n_teeth_ring", "n_planets")
        },
        assemblable=np.array([r.assemblable for r in results]),
        concentric=np.array([r.concentric for r in results]),
        contact_ratio_sun_planet=np.array([sets[n].contact_ratio_sun_planet for n in names]),
        contact_ratio_ring_planet=np.array([sets[n].contact_ratio_ring_planet for n in names]),
        printed=np.array([r.key for r in rows]),
        printed_gearset=np.array([r.gearset for r in rows]),
        printed_quantity=np.array([r.quantity for r in rows]),
        printed_where=np.array([r.where for r in rows]),
        printed_unit=np.array([r.unit for r in rows]),
        printed_value=np.array([r.printed for r in rows]),
        computed_value=np.array([r.computed for r in rows]),
        relative_difference=np.array([r.relative_difference for r in rows]),
        consistent=np.array([r.consistent for r in rows]),
        is_reference=np.array([r.is_reference for r in rows]),
        errata_id=np.array([r.errata for r in rows]),
        explanation=np.array([r.explanation for r in rows]),
        errata=errata_attr(*ids),
        n_inconsistent_printed=int(sum(not r.consistent for r in rows)),
    )
    return KINEMATICS.write(record, out, config=stage_config)


# --------------------------------------------------------------------------- modal table
def run_modal_table(stage_config: Mapping[str, Any], out: str | Path) -> Path:
    """Stage ``modal-table``: Lin & Parker (1999) natural frequencies, types and shapes.

    Each model's distinct frequencies are compared with Lin & Parker's Table 2 (and, for N = 3, the thesis's
    Table 3.2) when the configured model is their example (else the reference columns are NaN).

    Parameters
    ----------
    stage_config : mapping
        ``{"modal_table": {...}}`` (``gearsets`` may be empty: no gear set is used). It reads
        ``modal_table.n_planets``, ``modal_table.model`` (the lumped parameters) and ``modal_table.reference_rtol``
        (the tolerance of the check against the paper).
    out : path-like
        Output netCDF file (``results/verification/modal_table.nc``).

    Returns
    -------
    Path
        Where the modal table was written.

    Raises
    ------
    ConfigError
        If the config is invalid or the model refuses its parameters.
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
    record = ModalTableArtefact(
        n_planets=np.array(ns),
        frequency_hz=freq,
        mode_type=kind,
        multiplicity=mult,
        mode_shape=shape,
        dof_label=labels,
        table_n_planets=np.array(t_n),
        table_mode_type=np.array(t_type, dtype=object),
        table_multiplicity=np.array(t_mult),
        reference_hz=t_ref_a,
        thesis_computed_hz=np.array(t_thesis),
        gearfault_hz=t_ours_a,
        relative_error=rel,
        errata=errata_attr("E-LP-1", "E-LP-2"),
        reference="Lin & Parker (1999), J. Vib. Acoust. 121:316-321, Table 2",
        max_relative_error=max_rel,
        reference_rtol=float(mcfg["reference_rtol"]),
        reference_check_passed=passes,
        model_is_lin_parker_example=is_default_model,
    )
    return MODAL_TABLE.write(record, out, config=stage_config)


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

    Beside the configured base pitch, each gear set is also phased by the thesis's variant and with a standard
    planet tooth, and every arrangement of thesis Table 3.4 is computed.

    Parameters
    ----------
    stage_config : mapping
        ``{"gearsets": {...}, "mesh_phasing": {...}}``: it reads ``mesh_phasing.gearsets`` (names under
        ``gearsets``) and ``mesh_phasing.base_pitch`` (``planet``, ``sun`` or ``ring``; E-MP-2).
    out : path-like
        Output netCDF file (``results/verification/mesh_phasing.nc``).

    Returns
    -------
    Path
        The mesh-phasing artefact, ``out``.

    Raises
    ------
    ConfigError
        If the config is invalid or names a gear set that is not defined.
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
    angles = np.full((len(sets), n_pl), np.nan)
    for i, g in enumerate(sets):
        angles[i, : g.n_planets] = np.degrees(g.planet_angles)
    # Every arrangement of thesis Table 3.4.
    confs = list(TABLE_3_4_PLANET_ROTATION)
    allc = [all_configurations(g, base_pitch=bp) for g in sets]
    gsn = np.full((len(sets), len(confs), n_pl), np.nan)
    grs = np.full((len(sets), len(confs), n_pl), np.nan)
    for i, rs in enumerate(allc):
        for j, r in enumerate(rs):
            gsn[i, j, : len(r.gamma_sn)] = r.gamma_sn
            grs[i, j, : len(r.gamma_rs_per_planet)] = r.gamma_rs_per_planet
    explanation = (
        "Thesis Table 3.6 prints gamma_rs = -0.2811. Eqs 3.68-3.70 give |gamma_rs| = 0.2811 only with the SUN's "
        "base pitch (5.7222 mm); the construction wraps lengths on the PLANET base circle, whose pitch (5.7072 mm) "
        "gives 0.3264. Q3 lies before P2 (B2Q3 < B2P2), so by the thesis's own rule the sign is positive. An "
        "independent formula from the planet flank angles, gamma_rs = Z_p/2 - Z_p (s_b/r_bp - inv a_s - inv a_r)/2pi "
        "(mod 1), gives the same 0.3264. The printed base thickness 5.7072 mm equals the planet base pitch; a "
        "standard planet tooth gives gamma_rs = 0.5. (Z_s + Z_r)/N = 128/3, so gamma_rs differs per planet."
    )
    record = MeshPhasingArtefact(
        gearset=np.array(names),
        planet=np.arange(1, n_pl + 1),
        planet_angle_deg=angles,
        phases={attr: per_planet(attr, res) for attr in PLANET_PHASES},
        gamma_rs=np.array([r.gamma_rs for r in res]),
        gamma_rs_tooth_angle=np.array([r.gamma_rs_tooth_angle for r in res]),
        routes_agree=np.array([r.routes_agree for r in res]),
        gamma_rs_thesis_variant=np.array([r.gamma_rs for r in thesis]),
        gamma_rs_standard_planet=np.array([r.gamma_rs for r in std_res]),
        planet_base_thickness_m=np.array([g.planet_base_thickness_m or np.nan for g in sets]),
        standard_planet_base_thickness_m=np.array([tb for _, tb in std]),
        q3_before_p2=np.array([r.q3_before_p2 for r in res]),
        assemblable=np.array([not g.assembly_violations() for g in sets]),
        contact_ratio_sun_planet=np.array([r.contact_ratio_sun_planet for r in res]),
        contact_ratio_ring_planet=np.array([r.contact_ratio_ring_planet for r in res]),
        geometry={f: np.array([getattr(r.geometry, f) for r in res]) for f in geo_fields},
        planet_rotation=np.array([r.planet_rotation for r in res]),
        progression=np.array([r.progression for r in res]),
        config_fixed=np.array([c[0] for c in confs]),
        config_input=np.array([c[1] for c in confs]),
        config_input_direction=np.array([c[2] for c in confs]),
        config_planet_rotation_table_3_4=np.array([TABLE_3_4_PLANET_ROTATION[c] for c in confs]),
        config_planet_rotation=np.array([[r.planet_rotation for r in rs] for rs in allc]),
        config_progression=np.array([[r.progression for r in rs] for rs in allc]),
        config_gamma_sn=gsn,
        config_gamma_rs_per_planet=grs,
        thesis_table_3_6_gamma_sn=np.resize(np.array(THESIS_TABLE_3_6["gamma_sn"]), n_pl),
        thesis_table_3_6_gamma_rn=np.resize(np.array(THESIS_TABLE_3_6["gamma_rn"]), n_pl),
        errata=errata_attr("E-MP-1", "E-MP-2", "E-MP-3", "E-MP-4", "E-MP-5", "E-MP-6"),
        thesis_printed_gamma_rs=THESIS_TABLE_3_6["gamma_rs"],
        gamma_rs_explanation=explanation,
        base_pitch=bp,
        reference="Parker & Lin (2004), J. Mech. Des. 126:365-370; thesis eqs 3.54-3.70, Tables 3.4-3.6",
    )
    return MESH_PHASING.write(record, out, config=stage_config)

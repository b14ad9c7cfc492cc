"""Diagnosis stages (thesis section 7.2): the AR(infinity) distance of each condition from the reference
(healthy) model, and the localisation table over all conditions."""

from __future__ import annotations

import json
import logging
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from gearfault.core.atomic import write_text_atomic
from gearfault.core.errors import ConfigError, InputError
from gearfault.diagnosis import WitnessEnergies, localize, witness_energies
from gearfault.io.artefacts import read_artefact, write_artefact
from gearfault.io.codecs.measured import SIDEBANDS, TSA, SidebandsArtefact, TsaArtefact
from gearfault.io.config import named_gearset, validate_config
from gearfault.io.schemas import SCHEMA_DISTANCE, SCHEMA_LOCALIZATION, SCHEMA_MODEL
from gearfault.tsmodels import ar_distance

log = logging.getLogger(__name__)


def _comparable(t: TsaArtefact) -> dict[str, Any]:
    """What two averages must share to be compared."""
    return {
        "sampling_rate_hz": t.sampling_rate_hz,
        "n_teeth_ring": t.n_teeth_ring,
        "n_teeth_planet": t.n_teeth_planet,
        "planet0_sensor_carrier_angle_rad": t.planet0_sensor_carrier_angle_rad,
        "samples_per_rev": t.one_rev.samples_per_rev,
    }


def _check_comparable(ref: Mapping[str, Any], other: Mapping[str, Any], ref_path: Any, other_path: Any) -> None:
    """Same sampling rate, same gear set, same angular origin and grid: else the distance means nothing."""
    for key, what, rtol in (
        # angle-domain averages: the grid must match exactly; the time-equivalent rate follows the mean speed
        ("sampling_rate_hz", "sampling rates (more than 1 % apart)", 0.01),
        ("n_teeth_ring", "gear sets (ring teeth)", 0.0),
        ("n_teeth_planet", "gear sets (planet teeth)", 0.0),
        ("planet0_sensor_carrier_angle_rad", "angular origins (carrier angle of the first pulse)", 1e-9),
        ("samples_per_rev", "angle grids (samples per revolution)", 0.0),
    ):
        a, b = ref.get(key), other.get(key)
        if a is None or b is None:
            continue
        if not np.isclose(float(a), float(b), rtol=rtol, atol=1e-12):
            raise InputError(
                f"{other_path}: {key} = {b} but the reference {ref_path} has {a}; models on different {what} "
                "cannot be compared: average both records the same way"
            )


def _witness_energies(t: TsaArtefact, n_planets: int) -> WitnessEnergies:
    """The witness energies of a TSA artefact (its planet and sun residuals, its one-revolution TSA)."""
    return witness_energies(
        t.planet_residual, t.sun_residual, t.one_rev, n_teeth_ring=t.n_teeth_ring, n_planets=n_planets
    )


def _sideband_sun_excess(sb: SidebandsArtefact, condition: str) -> float:
    """Median change (dB) of the resolved sun-order lines less that of the resolved carrier-only lines."""
    row = sb.row(condition)
    if row is None:
        return float("nan")
    change = sb.change_db[row]
    resolved = sb.resolved & np.isfinite(change)
    sun = np.array(["fs" in str(lab) for lab in sb.label])
    if not np.any(resolved & sun) or not np.any(resolved & ~sun):
        return float("nan")
    return float(np.median(change[resolved & sun]) - np.median(change[resolved & ~sun]))


def run_distance(
    stage_config: Mapping[str, Any],
    ref_model: str | Path,
    model: str | Path,
    tsa: str | Path,
    sidebands: str | Path,
    ref_tsa: str | Path,
    out: str | Path,
) -> Path:
    """d(tau) of one condition's FS-TAR models from the reference's, one revolution and the long record,
    with the localisation it implies (thesis Fig 7.3): the distance's contact rates, the separated averages
    against the reference's (planet, sun, one-revolution synchronous) and the sideband table's sun lines."""
    cfg = validate_config(stage_config, source="stage parameters")
    m = cfg["measured"]
    g = named_gearset(cfg, "measured.gearset", m["gearset"], source="stage parameters")
    ref = read_artefact(ref_model, schema=SCHEMA_MODEL)
    cur = read_artefact(model, schema=SCHEMA_MODEL)
    t = TSA.read(tsa)
    rt = TSA.read(ref_tsa)
    sb = SIDEBANDS.read(sidebands)
    _check_comparable(ref.attrs, cur.attrs, ref_model, model)
    _check_comparable(_comparable(rt), _comparable(t), ref_tsa, tsa)
    d1 = ar_distance((ref["a"].values, None), (cur["a"].values, None))
    revs_long = int(cur.attrs["long_average_revs"]) if "a_long" in cur else 0
    d_long = None
    if "a_long" in cur and "a_long" in ref:
        d_long = ar_distance((ref["a_long"].values, None), (cur["a_long"].values, None))
    w = _witness_energies(t, g.n_planets).ratios(_witness_energies(rt, g.n_planets))
    contrast, sun_ratio, sync_ratio = w["planet"], w["sun"], w["ring"]
    cond = str(cur.attrs["condition"])
    sb_excess = _sideband_sun_excess(sb, cond)
    loc = localize(
        d1.distance,
        n_teeth_sun=g.n_teeth_sun,
        n_teeth_planet=g.n_teeth_planet,
        n_teeth_ring=g.n_teeth_ring,
        n_planets=g.n_planets,
        long_distance=None if d_long is None else d_long.distance,
        long_revolutions=revs_long or None,
        planet_contrast=contrast,
        sun_contrast=sun_ratio,
        synchronous_contrast=sync_ratio,
        sideband_sun_excess_db=sb_excess,
    )
    row = sb.row(cond)
    sideband_change = float(sb.median_change_db[row]) if row is not None else float("nan")
    data: dict[str, Any] = {
        "distance": ("tau", d1.distance, {"units": "1", "long_name": "AR(inf) distance over one carrier revolution"}),
    }
    coords: dict[str, Any] = {"tau": ("tau", d1.tau, {"units": "1", "long_name": "normalised time in the revolution"})}
    if d_long is not None:
        n2 = int(round(d_long.tau.size * 2 / revs_long))
        data["distance_long"] = (
            "tau_long",
            d_long.distance,
            {"units": "1", "long_name": f"over {revs_long} revolutions"},
        )
        data["distance_two_revolutions"] = (
            "tau_two",
            d_long.distance[:n2],
            {"units": "1", "long_name": "the first two revolutions of the long-record distance (Fig 7.3-b)"},
        )
        coords["tau_long"] = ("tau_long", d_long.tau * revs_long, {"units": "1", "long_name": "carrier revolutions"})
        coords["tau_two"] = ("tau_two", d_long.tau[:n2] * revs_long, {"units": "1", "long_name": "carrier revolutions"})
    attrs = {
        "condition": cond,
        "reference_condition": str(ref.attrs["condition"]),
        "synthetic": int(cur.attrs["synthetic"]),
        "component": loc.component,
        "confidence": loc.confidence,
        "decided_by": loc.decided_by,
        "detection": loc.detection,
        "peak_rate_per_rev": loc.peak_rate_per_rev,
        "evidence_json": json.dumps(loc.evidence, sort_keys=True),
        "planet_separation_contrast": contrast,
        "sun_separation_ratio": sun_ratio,
        "synchronous_difference_ratio": sync_ratio,
        "sideband_sun_excess_db": sb_excess,
        "detection_threshold": "uncalibrated peak-to-median rule (0.5); the calibrated thresholds are the "
        "detection study's (results/diagnosis/detection_study.nc), on its own averaging",
        "sideband_median_change_db": sideband_change,
        "distance_mean": float(np.nanmean(d1.distance)),
        "distance_peak": float(np.nanmax(d1.distance)),
        "true_fault_location": _true_location(cond, int(cur.attrs["synthetic"])),
    }
    return write_artefact(
        xr.Dataset(data, coords=coords),
        out,
        schema=SCHEMA_DISTANCE,
        config=stage_config,
        title=f"AR(inf) distance, {cond} against {ref.attrs['condition']}",
        extra_attrs=attrs,
    )


def _true_location(condition: str, synthetic: int) -> str:
    """The rig's fault location for a synthetic condition; "unknown" for recordings."""
    from gearfault.rig import CONDITIONS

    if synthetic and condition in CONDITIONS:
        return CONDITIONS[condition][0]
    return "unknown"


def run_localization(
    stage_config: Mapping[str, Any], distances: list[str | Path], out: str | Path, markdown: str | Path
) -> Path:
    """The localisation of every condition in one table."""
    validate_config(stage_config, source="stage parameters")
    if not distances:
        raise ConfigError("config key 'measured.conditions': no condition besides the reference to localise")
    rows = [read_artefact(p, schema=SCHEMA_DISTANCE) for p in distances]
    conds = [str(r.attrs["condition"]) for r in rows]
    ds = xr.Dataset(
        {
            "component": ("condition", np.array([r.attrs["component"] for r in rows], dtype=str), {"units": "1"}),
            "confidence": ("condition", np.array([float(r.attrs["confidence"]) for r in rows]), {"units": "1"}),
            "detection": ("condition", np.array([float(r.attrs["detection"]) for r in rows]), {"units": "1"}),
            "distance_peak": ("condition", np.array([float(r.attrs["distance_peak"]) for r in rows]), {"units": "1"}),
            "distance_mean": ("condition", np.array([float(r.attrs["distance_mean"]) for r in rows]), {"units": "1"}),
            "planet_separation_contrast": (
                "condition",
                np.array([float(r.attrs["planet_separation_contrast"]) for r in rows]),
                {"units": "1"},
            ),
            "sun_separation_ratio": (
                "condition",
                np.array([float(r.attrs["sun_separation_ratio"]) for r in rows]),
                {"units": "1", "long_name": "sun residual energy over the reference's"},
            ),
            "synchronous_difference_ratio": (
                "condition",
                np.array([float(r.attrs["synchronous_difference_ratio"]) for r in rows]),
                {"units": "1", "long_name": "one-revolution TSA difference energy over the reference's"},
            ),
            "sideband_sun_excess": (
                "condition",
                np.array([float(r.attrs["sideband_sun_excess_db"]) for r in rows]),
                {"units": "dB", "long_name": "sun-order lines' median change less the carrier lines'"},
            ),
            "sideband_median_change": (
                "condition",
                np.array([float(r.attrs["sideband_median_change_db"]) for r in rows]),
                {"units": "dB"},
            ),
            "decided_by": ("condition", np.array([r.attrs["decided_by"] for r in rows], dtype=str), {"units": "1"}),
            "true_location": (
                "condition",
                np.array([r.attrs["true_fault_location"] for r in rows], dtype=str),
                {"units": "1"},
            ),
        },
        coords={"condition": ("condition", np.array(conds, dtype=str), {"units": "1"})},
    )
    synthetic = int(all(int(r.attrs["synthetic"]) for r in rows))
    path = write_artefact(
        ds,
        out,
        schema=SCHEMA_LOCALIZATION,
        config=stage_config,
        title="Fault localisation over the conditions",
        extra_attrs={"synthetic": synthetic, "reference_condition": str(rows[0].attrs["reference_condition"])},
    )
    lines = [
        f"# Fault localisation against `{rows[0].attrs['reference_condition']}`",
        "",
        f"Data: {'the synthetic rig (not measurements)' if synthetic else 'recordings'}.",
        "",
        "| condition | true location | localised | confidence | AR(inf) peak / mean | planet contrast | sun ratio |"
        " synchronous ratio | sideband change (dB) | decided by |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for i, c in enumerate(conds):
        lines.append(
            f"| {c} | {ds['true_location'].values[i]} | {ds['component'].values[i]} | {ds['confidence'].values[i]:.2f} | "
            f"{ds['distance_peak'].values[i]:.3g} / {ds['distance_mean'].values[i]:.3g} | "
            f"{ds['planet_separation_contrast'].values[i]:.2f} | {ds['sun_separation_ratio'].values[i]:.2f} | "
            f"{ds['synchronous_difference_ratio'].values[i]:.2f} | {ds['sideband_median_change'].values[i]:+.1f} | "
            f"{ds['decided_by'].values[i]} |"
        )
    write_text_atomic(markdown, lines)
    return path

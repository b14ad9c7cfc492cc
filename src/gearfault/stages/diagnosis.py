"""Diagnosis stages (thesis section 7.2): the AR(infinity) distance of each condition from the reference
(healthy) model, and the localisation table over all conditions.

:func:`run_distance` writes one condition's distance and the evidence the localisation reads;
:func:`run_localization` decides every condition's location and writes the table, also as markdown
(:func:`localization_markdown`). ``log`` is the module's logger.
"""

from __future__ import annotations

import logging
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from gearfault.core.atomic import write_text_atomic
from gearfault.core.errors import ConfigError, InputError
from gearfault.diagnosis.localization import (
    WitnessEnergies,
    decide_location,
    explain_location,
    localization_evidence,
    witness_energies,
)
from gearfault.io.codecs.diagnosis import DISTANCE, LOCALIZATION, DistanceArtefact, LocalizationArtefact
from gearfault.io.codecs.fstar import FSTAR_MODEL
from gearfault.io.codecs.measured import SIDEBANDS, TSA, SidebandsArtefact, TsaArtefact
from gearfault.io.config import validate_config
from gearfault.io.models import named_gearset
from gearfault.tsmodels import ar_distance

log = logging.getLogger(__name__)


def _comparable(t: TsaArtefact) -> dict[str, Any]:
    """What two averages must share to be compared (the angle grid, not the time-equivalent rate: both are
    averaged on carrier angle, so records at other mean speeds or sampling rates share the grid)."""
    return {
        "n_teeth_ring": t.n_teeth_ring,
        "n_teeth_planet": t.n_teeth_planet,
        "planet0_sensor_carrier_angle_rad": t.planet0_sensor_carrier_angle_rad,
        "samples_per_rev": t.one_rev.samples_per_rev,
    }


def _check_comparable(ref: Mapping[str, Any], other: Mapping[str, Any], ref_path: Any, other_path: Any) -> None:
    """Same sampling rate, same gear set, same angular origin and grid: else the distance means nothing."""
    for key, what, rtol in (
        ("n_teeth_ring", "gear sets (ring teeth)", 0.0),
        ("n_teeth_planet", "gear sets (planet teeth)", 0.0),
        ("planet0_sensor_carrier_angle_rad", "angular origins (carrier angle of the first pulse)", 1e-9),
        ("samples_per_rev", "angle grids (samples per revolution)", 0.0),
    ):
        a, b = ref.get(key), other.get(key)
        if a is None or b is None:
            continue
        if not np.isclose(float(a), float(b), rtol=rtol, atol=1e-12):
            fix = {
                "samples_per_rev": "average both with the same measured.samples_per_rev (rerun the TSA stage of both)",
                "planet0_sensor_carrier_angle_rad": "give both records the same measured.recordings.<condition>."
                "sensor_angle_rad, or leave it out of both so that it is estimated",
            }.get(key, "compare records of the same gearbox (measured.gearset)")
            raise InputError(
                f"{other_path}: {key} = {b} but the reference {ref_path} has {a}; models on different {what} "
                f"cannot be compared: {fix}"
            )


#: Mean carrier speeds further apart than this make the comparison unequal: the housing's resonances stay in Hz
#: and move in carrier orders by as much as the speed changes.
SPEED_MISMATCH = 0.01


def _speed_kind(t: TsaArtefact) -> str:
    """ "nominal" when the average's angle came from a nominal speed alone, else "measured" (a tacho, or the
    angle refined from the vibration)."""
    return "nominal" if str(t.speed_reference).strip().startswith("nominal speed") else "measured"


def comparison_caveats(ref: TsaArtefact, cur: TsaArtefact, ref_path: Any, cur_path: Any) -> tuple[list[str], float]:
    """Why a distance between two averages is not a like-for-like comparison, and what is left of its confidence.

    Parameters
    ----------
    ref, cur : TsaArtefact
        The reference's and the condition's averages.
    ref_path, cur_path : str or Path
        Their files, for the messages.

    Returns
    -------
    caveats : list of str
        One sentence per caveat: mean carrier speeds more than :data:`SPEED_MISMATCH` apart; one average on a
        nominal speed alone and the other on a measured angle (a tacho, or refined from the vibration).
    factor : float
        0.5 per caveat: the localisation's confidence is multiplied by it [-].
    """
    out = []
    f_ref, f_cur = float(ref.sampling_rate_hz), float(cur.sampling_rate_hz)
    spr = float(cur.one_rev.samples_per_rev)
    if f_ref > 0 and f_cur > 0 and abs(f_cur / f_ref - 1) > SPEED_MISMATCH:
        out.append(
            f"{cur_path} ran at a mean carrier speed of {f_cur / spr:.4g} Hz and the reference {ref_path} at "
            f"{f_ref / spr:.4g} Hz ({100 * abs(f_cur / f_ref - 1):.1f} % apart): the housing's resonances, fixed in "
            "Hz, sit at other carrier orders, so part of the distance is the speed's; compare records taken at "
            "the same speed where you can"
        )
    kinds = _speed_kind(ref), _speed_kind(cur)
    if kinds[0] != kinds[1]:
        nominal = cur_path if kinds[1] == "nominal" else ref_path
        out.append(
            f"{nominal} is averaged on a nominal speed alone and the other record on a measured angle: its high "
            "orders are smeared by the speed's fluctuation, which the distance sees as a difference; give it a "
            "tacho channel, or let measured.angle_refinement follow the mesh"
        )
    return out, 0.5 ** len(out)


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
    """d(tau) of one condition's FS-TAR models from the reference's, one revolution and the long record, with the
    evidence the localisation reads (thesis Fig 7.3): the distance's contact rates, the separated averages against
    the reference's (planet, sun, one-revolution synchronous) and the sideband table's sun lines.

    Parameters
    ----------
    stage_config : mapping
        The config; it reads ``measured.gearset`` and that gear set under ``gearsets`` (tooth numbers and planet
        count for the contact rates and witness energies).
    ref_model, model : str or Path
        The reference condition's and this condition's FS-TAR model artefacts (``results/fstar/*_model.nc``).
    tsa : str or Path
        This condition's TSA artefact.
    sidebands : str or Path
        The sideband table over all conditions (``results/spectra/sidebands.nc``).
    ref_tsa : str or Path
        The reference condition's TSA artefact.
    out : str or Path
        The distance artefact to write (``results/diagnosis/{condition}_distance.nc``).

    Returns
    -------
    Path
        The distance artefact's path, ``out``.

    Raises
    ------
    ConfigError
        If the config is invalid or names an undefined gear set.
    InputError
        If the two averages' gear sets, angular origins or angle grids differ: their distance would mean nothing.
        Records at other mean speeds or sampling rates share the angle grid and are compared, with a caveat
        (:func:`comparison_caveats`) that the artefact stores and the localisation's confidence reflects.
    """
    cfg = validate_config(stage_config, source="stage parameters")
    m = cfg["measured"]
    g = named_gearset(cfg, "measured.gearset", m["gearset"], source="stage parameters")
    ref = FSTAR_MODEL.read(ref_model)
    cur = FSTAR_MODEL.read(model)
    t = TSA.read(tsa)
    rt = TSA.read(ref_tsa)
    sb = SIDEBANDS.read(sidebands)
    _check_comparable(_comparable(rt), _comparable(t), ref_tsa, tsa)
    caveats, factor = comparison_caveats(rt, t, ref_tsa, tsa)
    for c in caveats:
        log.warning("%s: unequal comparison: %s (the localisation's confidence is lowered)", tsa, c)
    d1 = ar_distance((ref.a, None), (cur.a, None))
    d_long = None
    revs_long = cur.long.revs if cur.long is not None else 0
    if cur.long is not None and ref.long is not None:
        d_long = ar_distance((ref.long.a, None), (cur.long.a, None))
    cond = cur.context.condition
    evidence = localization_evidence(
        d1.distance,
        n_teeth_sun=g.n_teeth_sun,
        n_teeth_planet=g.n_teeth_planet,
        n_teeth_ring=g.n_teeth_ring,
        n_planets=g.n_planets,
        long_distance=None if d_long is None else d_long.distance,
        long_revolutions=revs_long or None,
        witnesses=_witness_energies(t, g.n_planets).ratios(_witness_energies(rt, g.n_planets)),
        sideband_sun_excess_db=_sideband_sun_excess(sb, cond),
    )
    row = sb.row(cond)
    long_parts: dict[str, Any] = dict.fromkeys(("tau_long", "distance_long", "tau_two", "distance_two_revolutions"))
    if d_long is not None:
        n2 = int(round(d_long.tau.size * 2 / revs_long))
        long_parts = {
            "tau_long": d_long.tau * revs_long,
            "distance_long": d_long.distance,
            "tau_two": d_long.tau[:n2] * revs_long,
            "distance_two_revolutions": d_long.distance[:n2],
        }
    record = DistanceArtefact(
        condition=cond,
        reference_condition=ref.context.condition,
        synthetic=cur.context.synthetic,
        tau=d1.tau,
        distance=d1.distance,
        long_revolutions=revs_long if d_long is not None else 0,
        **long_parts,
        evidence=evidence,
        detection_threshold="uncalibrated peak-to-median rule (0.5); the calibrated thresholds are the "
        "detection study's (results/diagnosis/detection_study.nc), on its own averaging",
        sideband_median_change_db=float(sb.median_change_db[row]) if row is not None else float("nan"),
        true_fault_location=_true_location(cond, int(cur.context.synthetic)),
        caveats=tuple(caveats),
        confidence_factor=factor,
    )
    return DISTANCE.write(record, out, config=stage_config)


def _true_location(condition: str, synthetic: int) -> str:
    """The rig's fault location for a synthetic condition; "unknown" for recordings."""
    from gearfault.rig import CONDITIONS

    if synthetic and condition in CONDITIONS:
        return CONDITIONS[condition][0]
    return "unknown"


def run_localization(
    stage_config: Mapping[str, Any], distances: list[str | Path], out: str | Path, markdown: str | Path
) -> Path:
    """The localisation of every condition: the decision from each distance artefact's evidence, in one table.

    Parameters
    ----------
    stage_config : mapping
        The config, validated and stored as the artefact's provenance; no key of it changes the decisions.
    distances : list of str or Path
        The distance artefacts of the conditions to localise (every one but the reference); the first one's
        reference names the table's.
    out : str or Path
        The localisation table to write (``results/diagnosis/localization.nc``).
    markdown : str or Path
        The same table as markdown (:func:`localization_markdown`).

    Returns
    -------
    Path
        ``out``, the netCDF table.

    Raises
    ------
    ConfigError
        If the config is invalid, or ``distances`` is empty (no condition besides the reference).
    """
    validate_config(stage_config, source="stage parameters")
    if not distances:
        raise ConfigError("config key 'measured.conditions': no condition besides the reference to localise")
    rows = [DISTANCE.read(p) for p in distances]
    decisions = [decide_location(r.evidence) for r in rows]
    table = LocalizationArtefact(
        conditions=[r.condition for r in rows],
        reference_condition=rows[0].reference_condition,
        synthetic=all(r.synthetic for r in rows),
        component=np.array([d.component for d in decisions], dtype=str),
        confidence=np.array([d.confidence * r.confidence_factor for r, d in zip(rows, decisions, strict=True)]),
        detection=np.array([r.evidence.detection for r in rows]),
        distance_peak=np.array([r.distance_peak for r in rows]),
        distance_mean=np.array([r.distance_mean for r in rows]),
        planet_separation_ratio=np.array([r.evidence.witnesses["planet"] for r in rows]),
        sun_separation_ratio=np.array([r.evidence.witnesses["sun"] for r in rows]),
        synchronous_difference_ratio=np.array([r.evidence.witnesses["ring"] for r in rows]),
        sideband_sun_excess_db=np.array([r.evidence.sideband_sun_excess_db for r in rows], dtype=float),
        sideband_median_change_db=np.array([r.sideband_median_change_db for r in rows]),
        decided_by=np.array(
            [
                explain_location(r.evidence, d) + "".join(f"; confidence halved: {c}" for c in r.caveats)
                for r, d in zip(rows, decisions, strict=True)
            ],
            dtype=str,
        ),
        true_location=np.array([r.true_fault_location for r in rows], dtype=str),
    )
    path = LOCALIZATION.write(table, out, config=stage_config)
    write_text_atomic(markdown, localization_markdown(table))
    return path


def localization_markdown(t: LocalizationArtefact) -> list[str]:
    """The localisation table as markdown.

    Parameters
    ----------
    t : LocalizationArtefact
        The table :func:`run_localization` builds.

    Returns
    -------
    list of str
        The markdown lines: a title naming the reference, whether the data are synthetic, and one row per
        condition (true and localised component, confidence, distance peak and mean, witness ratios, sideband
        change [dB], what decided).
    """
    lines = [
        f"# Fault localisation against `{t.reference_condition}`",
        "",
        f"Data: {'the synthetic rig (not measurements)' if t.synthetic else 'recordings'}.",
        "",
        "| condition | true location | localised | confidence | AR(inf) peak / mean | planet ratio | sun ratio |"
        " synchronous ratio | sideband change (dB) | decided by |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for i, c in enumerate(t.conditions):
        lines.append(
            f"| {c} | {t.true_location[i]} | {t.component[i]} | {t.confidence[i]:.2f} | "
            f"{t.distance_peak[i]:.3g} / {t.distance_mean[i]:.3g} | "
            f"{t.planet_separation_ratio[i]:.2f} | {t.sun_separation_ratio[i]:.2f} | "
            f"{t.synchronous_difference_ratio[i]:.2f} | {t.sideband_median_change_db[i]:+.1f} | "
            f"{t.decided_by[i]} |"
        )
    return lines

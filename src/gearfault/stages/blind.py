"""The blind trial of the calibrated diagnosis (:mod:`gearfault.rig.blind`): ``results/diagnosis/blind_trial.{nc,md}``.

Each rig of ``blind_trial.rigs`` draws a gearbox whose sensor angle, record start angles and mean speeds the
workflow is not told, a healthy baseline and later healthy and faulty records. Every rig's baseline calibrates the
chain, and every rig's records are assessed against every baseline: with two rigs, two same-rig pairs and the
two transfer pairs (references and thresholds from one rig, records from the other).

The records are sampled and averaged as the detection study's (``detection_study``: sampling rate, band-pass,
angle grid) and modelled as the calibrated detection's (``detection.na``, ``detection.detector``); the trial's
own keys are under ``blind_trial``. The stage is :func:`run_blind_trial_stage`;
:func:`trial_from_config` reads the config and :func:`blind_markdown` writes the tables.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from gearfault.core.atomic import write_text_atomic
from gearfault.core.errors import ConfigError, InputError
from gearfault.diagnosis.design import StudyDesign
from gearfault.diagnosis.detection import pfa_rank_size
from gearfault.io.codecs.diagnosis import BLIND_TRIAL, BlindTrialArtefact
from gearfault.io.config import validate_config
from gearfault.io.models import named_gearset
from gearfault.rig.blind import BlindTrial, assess_blind_records, blind_baseline
from gearfault.stages._progress import Progress

log = logging.getLogger(__name__)
_PROCESSING = ("fs_hz", "bandpass_low_hz", "bandpass_high_hz", "samples_per_rev", "long_average_revs")
_TRIAL = (
    "locations",
    "severities",
    "seeds_per_severity",
    "n_healthy",
    "baseline_segments",
    "baseline_records",
    "pfa",
    "snr_db",
    "speed_fluctuation",
    "speed_spread",
    "seed",
)


def trial_from_config(stage_config: Mapping[str, Any]) -> tuple[BlindTrial, StudyDesign, Any, tuple[str, ...], int]:
    """The trial, its processing, the gear set, the rigs and the bootstrap size, from a validated config.

    Parameters
    ----------
    stage_config : mapping
        The config (validated here): ``blind_trial``, the processing keys of ``detection_study`` (sampling rate,
        band-pass, angle grid, long-average revolutions), ``detection.na`` and ``detection.detector``,
        ``measured.carrier_speed_hz`` and ``measured.gearset``.

    Returns
    -------
    trial : BlindTrial
        Its size and what it hides.
    design : StudyDesign
        The processing, with the trial's ``n_reference`` and ``pfa``.
    gearset : PlanetaryGearSet
        The measured gear set both rigs simulate.
    rigs : tuple of str
        The rigs, each calibrating and drawing records.
    n_bootstrap : int
        Bootstrap resamples of every AUC interval.

    Raises
    ------
    ConfigError
        If the config is invalid or a ``blind_trial`` value is refused (the message names the section).
    """
    cfg = validate_config(stage_config, source="stage parameters")
    b, s, d, m = cfg["blind_trial"], cfg["detection_study"], cfg["detection"], cfg["measured"]
    g = named_gearset(cfg, "measured.gearset", m["gearset"], source="stage parameters")
    keys = {k: (tuple(b[k]) if isinstance(b[k], list) else b[k]) for k in _TRIAL}
    try:
        trial = BlindTrial(**keys)
        design = StudyDesign(
            carrier_speed_hz=float(m["carrier_speed_hz"]),
            n_reference=int(b["n_reference"]),
            pfa=float(b["pfa"]),
            n_healthy=max(2, math.ceil(1 / float(b["pfa"]) - 1e-9)),
            na=int(d["na"]),
            detector=str(d["detector"]),
            **{k: s[k] for k in _PROCESSING},
        )
    except InputError as exc:
        raise ConfigError(f"config section 'blind_trial': {exc}") from None
    need = pfa_rank_size(trial.pfa, 1)
    if trial.baseline_segments - design.n_reference < need:
        raise ConfigError(
            f"config key 'blind_trial.baseline_segments' = {trial.baseline_segments}: with n_reference = "
            f"{design.n_reference}, a PFA of {trial.pfa:g} needs {design.n_reference + need} segments or more"
        )
    return trial, design, g, tuple(b["rigs"]), int(b["n_bootstrap"])


def run_blind_trial_stage(stage_config: Mapping[str, Any], out: str | Path, markdown: str | Path) -> Path:
    """Every rig's baseline and records, every (calibration rig, record rig) pair scored, the artefact and tables.

    Parameters
    ----------
    stage_config : mapping
        The config (:func:`trial_from_config`).
    out : str or Path
        The artefact (``results/diagnosis/blind_trial.nc``).
    markdown : str or Path
        Its tables (:func:`blind_markdown`).

    Returns
    -------
    Path
        ``out``.

    Raises
    ------
    ConfigError
        If the config is invalid.
    """
    trial, design, g, rigs, n_boot = trial_from_config(stage_config)
    baselines = []
    for rig in rigs:
        with Progress(f"blind trial: {rig} baseline, segments averaged then measured", "segment") as bar:
            baselines.append(blind_baseline(rig, trial, design=design, gearset=g, progress=bar.update))
    scored = {}
    for rec_rig in rigs:
        # each later record is drawn once and assessed against every baseline, one record in memory at a time
        with Progress(f"blind trial: {rec_rig} later records drawn and assessed", "record") as bar:
            for b, r in zip(
                baselines,
                assess_blind_records(
                    baselines, rec_rig, trial, design=design, gearset=g, n_bootstrap=n_boot, progress=bar.update
                ),
                strict=True,
            ):
                scored[b.gearbox.rig, rec_rig] = r
    results = [scored[c, r] for c in rigs for r in rigs]
    for r in results:
        log.info(
            "%s baseline, %s records: false alarms %.3f, AUC %s, accuracy %s",
            r.calibration_rig,
            r.record_rig,
            r.false_alarm_rate,
            np.round(r.auc, 3).tolist(),
            np.round(r.accuracy, 3).tolist(),
        )
    art = BlindTrialArtefact(tuple(results), trial)
    path = BLIND_TRIAL.write(art, out, config=stage_config)
    write_text_atomic(markdown, blind_markdown(art))
    return path


def _binomial_upper(k: int, n: int, level: float = 0.95) -> float:
    """One-sided upper Clopper-Pearson bound of a rate seen k times in n."""
    from scipy.stats import beta

    return 1.0 if k >= n else float(beta.ppf(level, k + 1, n - k))


def blind_markdown(art: BlindTrialArtefact) -> list[str]:
    """The trial as markdown: one table per pair (AUC with its interval and accuracy per location and severity),
    the false alarms with a 95 % upper bound, and the goals measured.

    Parameters
    ----------
    art : BlindTrialArtefact
        The trial.

    Returns
    -------
    list of str
        The markdown's lines.
    """
    t = art.trial
    r0 = art.results[0]
    lines = [
        "# Blind trial of the calibrated diagnosis (synthetic rigs)",
        "",
        f"Each rig's gearbox hides its sensor angle; every record starts at a random carrier angle and runs at a mean "
        f"speed drawn within +-{100 * t.speed_spread:g} % of the nominal, with a {100 * t.speed_fluctuation:g} % "
        f"slow speed fluctuation and {t.snr_db:g} dB noise. The baseline: {t.baseline_segments} segments of two "
        f"hunting periods from {t.baseline_records} healthy recording(s) (the first make the reference, the "
        f"others the null); PFA {t.pfa:g}, detector `{r0.detector}`. Later records: {t.n_healthy} "
        f"healthy, {t.seeds_per_severity} per location and severity. Accuracy counts 'none' and 'undetermined' as "
        "wrong; a false alarm is a healthy record whose answer is not 'none'. Severities are on each record rig's "
        "own scale (analytic: impact over the first mesh harmonic; dynamic: multiples of the severe pitting).",
        "",
        "| baseline rig | record rig | false alarms (95 % upper bound) | location | severity | AUC [95 % CI] | "
        "localisation accuracy |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in art.results:
        healthy = [a for a, x in zip(r.answers, r.truth, strict=True) if x == "none"]
        k = sum(a != "none" for a in healthy)
        far = f"{k}/{len(healthy)} = {r.false_alarm_rate:.2f} (<= {_binomial_upper(k, len(healthy)):.2f})"
        for li, loc in enumerate(r.locations):
            for si, sev in enumerate(r.severities):
                lines.append(
                    f"| {r.calibration_rig} | {r.record_rig} | {far} | {loc} | {sev:g} | {r.auc[li, si]:.3f} "
                    f"[{r.auc_low[li, si]:.3f}, {r.auc_high[li, si]:.3f}] | {r.accuracy[li, si]:.3f} |"
                )
                far = ""
    lines += ["", "## Goals", "", "| baseline rig | record rig | goal | measured | met |", "|---|---|---|---|---|"]
    for r in art.results:
        sev = np.asarray(r.severities)
        moderate, severe = sev >= 0.25 - 1e-12, sev >= 0.6 - 1e-12
        goals = []
        if np.any(moderate):
            v = float(np.nanmin(r.auc[:, moderate]))
            goals.append(("AUC >= 0.95 from severity 0.25", f"{v:.3f} (worst location)", v >= 0.95))
        if np.any(severe):
            v = float(np.nanmin(r.accuracy[:, severe]))
            goals.append(("localisation >= 95 % from severity 0.6", f"{v:.3f} (worst location)", v >= 0.95))
        goals.append(
            ("false alarms <= PFA", f"{r.false_alarm_rate:.3f} against {r.pfa:g}", r.false_alarm_rate <= r.pfa)
        )
        for name, value, met in goals:
            lines.append(f"| {r.calibration_rig} | {r.record_rig} | {name} | {value} | {'yes' if met else 'no'} |")
    lines += [
        "",
        "The sensor angle was estimated on each baseline from the mesh band's envelope: "
        + "; ".join(
            f"{r.calibration_rig} {r.sensor_angle_rad:.4f} rad (modulation {r.envelope_depth:.2f})"
            for r in art.results
            if r.record_rig == r.calibration_rig
        )
        + ".",
    ]
    return lines


__all__ = ["blind_markdown", "run_blind_trial_stage", "trial_from_config"]

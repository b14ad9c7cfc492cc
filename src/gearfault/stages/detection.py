"""Detection calibrated on the healthy recordings (:mod:`gearfault.diagnosis.calibration`): the calibration of
``measured.reference_conditions``, each other condition's assessment, and the table over all of them.

No fixed threshold applies: the healthy recordings, cut into segments of two hunting periods, give the null
distribution of every statistic and witness, and each condition gets a p-value per statistic and a decision at
``detection.pfa``. Recordings get the carrier angle refined from the vibration first where
``measured.angle_refinement`` says so, as the thesis chain does.
"""

from __future__ import annotations

import logging
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from gearfault.core.atomic import write_text_atomic
from gearfault.core.errors import ConfigError, InputError
from gearfault.diagnosis.calibration import assess, calibrate
from gearfault.diagnosis.design import CONFORMAL_STATISTICS, StudyDesign
from gearfault.diagnosis.study import carrier_reference
from gearfault.io.codecs.diagnosis import (
    ASSESSMENT,
    CALIBRATION,
    DETECTION,
    TREND,
    AssessmentArtefact,
    CalibrationArtefact,
    DetectionArtefact,
    TrendArtefact,
)
from gearfault.io.codecs.measured import RECORDING, RecordingArtefact
from gearfault.io.config import validate_config
from gearfault.io.models import named_gearset
from gearfault.signals import Recording
from gearfault.stages._progress import Progress

log = logging.getLogger(__name__)


def reference_conditions(cfg: Mapping[str, Any]) -> list[str]:
    """The healthy conditions the detection is calibrated on: ``measured.reference_conditions``, or the reference.

    Parameters
    ----------
    cfg : mapping
        A validated config.

    Returns
    -------
    list of str
        The conditions, each in ``measured.conditions``.

    Raises
    ------
    ConfigError
        If one is not among ``measured.conditions``.
    """
    m = cfg["measured"]
    refs = list(m["reference_conditions"] or [m["reference_condition"] or m["conditions"][0]])
    missing = [c for c in refs if c not in m["conditions"]]
    if missing:
        raise ConfigError(
            f"config key 'measured.reference_conditions' names {missing}, which are not among measured.conditions "
            f"({', '.join(m['conditions'])}); list each healthy recording under measured.conditions and the manifest"
        )
    return refs


def _design(cfg: Mapping[str, Any], fs_hz: float, carrier_speed_hz: float) -> StudyDesign:
    m, d = cfg["measured"], cfg["detection"]
    pfa = float(d["pfa"])
    try:
        return StudyDesign(
            locations=("planet",),
            severities=(1.0,),
            seeds_per_cell=2,
            n_healthy=max(2, int(np.ceil(1 / pfa))),
            pfa=pfa,
            snr_db=(0.0,),
            speed_fluctuation=(0.0,),
            carrier_speed_hz=carrier_speed_hz,
            fs_hz=fs_hz,
            bandpass_low_hz=m["bandpass_low_hz"],
            bandpass_high_hz=m["bandpass_high_hz"],
            samples_per_rev=m["samples_per_rev"],
            long_average_revs=m["long_average_revs"],
            na=d["na"],
            n_reference=d["n_reference"],
            detector=d["detector"],
        )
    except InputError as exc:
        raise ConfigError(f"config sections 'detection' and 'measured': {exc}") from None


def _recording(cfg: Mapping[str, Any], g: Any, r: RecordingArtefact, name: str) -> Recording:
    """A recording artefact as a :class:`Recording` on its carrier angle (refined where configured)."""
    from gearfault.stages.measured import _refined_speed

    m = cfg["measured"]
    speed = carrier_reference(r.speed, g)
    if m["angle_refinement"] == "always" or (m["angle_refinement"] == "auto" and not r.synthetic):
        speed, _how = _refined_speed(r.signal, r.fs_hz, speed, g, m, name=name)
    return Recording(r.signal, r.fs_hz, r.condition, units=r.units, source=name, speed=speed)


def _setup(stage_config: Mapping[str, Any], first: RecordingArtefact) -> tuple[dict[str, Any], Any, StudyDesign]:
    cfg = validate_config(stage_config, source="stage parameters")
    m = cfg["measured"]
    g = named_gearset(cfg, "measured.gearset", m["gearset"], source="stage parameters")
    fc = carrier_reference(first.speed, g).mean_speed_hz((first.signal.size - 1) / first.fs_hz)
    return cfg, g, _design(cfg, first.fs_hz, fc)


def run_calibration(stage_config: Mapping[str, Any], recordings: Sequence[str | Path], out: str | Path) -> Path:
    """The calibration of the healthy recordings: reference, null distributions, thresholds at the PFA.

    Parameters
    ----------
    stage_config : mapping
        The config; it reads ``measured`` (gear set, band-pass, angle grid, long average, refinement) and
        ``detection`` (``pfa``, ``na``, ``n_reference``, ``detector``).
    recordings : sequence of str or Path
        The recording artefacts of ``measured.reference_conditions`` (``results/rig/{condition}.nc``).
    out : str or Path
        The calibration artefact (``results/diagnosis/calibration.nc``).

    Returns
    -------
    Path
        ``out``.

    Raises
    ------
    ConfigError
        If the config is invalid or the design refuses its values.
    InputError
        If the healthy recordings are too short for the PFA (naming them, the smallest PFA they support and
        how much more they need), or one cannot be averaged.
    """
    if not recordings:
        raise ConfigError("config key 'measured.reference_conditions': no healthy recording to calibrate on")
    arts = [RECORDING.read(p) for p in recordings]
    cfg, g, design = _setup(stage_config, arts[0])
    recs = [_recording(cfg, g, a, str(p)) for a, p in zip(arts, recordings, strict=True)]
    try:
        with Progress("calibration: healthy segments averaged, then measured", "segment") as bar:
            cal = calibrate(
                recs,
                gearset=g,
                design=design,
                sensor_angle_rad=arts[0].planet0_sensor_carrier_angle_rad,
                names=[str(p) for p in recordings],
                progress=bar.update,
            )
    except InputError as exc:
        raise InputError(f"{exc} (config keys detection.pfa = {design.pfa:g}, measured.reference_conditions)") from None
    if len(recs) == 1:
        log.warning(
            "%s: the only healthy recording; its segments share one speed, load and mounting, so the null "
            "distribution understates how much healthy recordings differ from one another (on the dynamic rig's blind "
            "trial, 13 of 20 later healthy records were then called faulty at PFA 0.1, 1 of 20 with 13 recordings): "
            "list several healthy recordings in measured.reference_conditions",
            recordings[0],
        )
    advice = cal.null_size_advice()
    if advice:
        log.warning("%s: %s (config key detection.pfa, measured.reference_conditions)", recordings[0], advice)
    log.info(
        "calibrated on %d healthy segments of %d carrier revolutions (%d in the null): smallest PFA %.3g",
        cal.n_segments,
        cal.segment_revs,
        cal.n_null,
        cal.smallest_pfa,
    )
    record = CalibrationArtefact(cal, tuple(a.condition for a in arts), all(a.synthetic for a in arts))
    return CALIBRATION.write(record, out, config=stage_config)


def run_assessment(
    stage_config: Mapping[str, Any], calibration: str | Path, recording: str | Path, out: str | Path
) -> Path:
    """One condition against the calibration: aligned to the reference, p-values, decisions and location.

    Parameters
    ----------
    stage_config : mapping
        The config, as for :func:`run_calibration`.
    calibration : str or Path
        The calibration artefact.
    recording : str or Path
        The condition's recording artefact.
    out : str or Path
        The assessment artefact (``results/diagnosis/{condition}_detection.nc``).

    Returns
    -------
    Path
        ``out``.

    Raises
    ------
    InputError
        If the record is shorter than one segment once aligned, or cannot be averaged.
    """
    from gearfault.stages.diagnosis import _true_location

    c = CALIBRATION.read(calibration)
    art = RECORDING.read(recording)
    cfg, g, design = _setup(stage_config, art)
    if design.pfa != c.calibration.pfa:
        raise InputError(
            f"{calibration}: calibrated at PFA {c.calibration.pfa:g}, but detection.pfa = {design.pfa:g}; rerun the "
            "calibration"
        )
    with Progress(f"assessment of {art.condition}", "segment") as bar:
        a = assess(
            _recording(cfg, g, art, str(recording)),
            c.calibration,
            gearset=g,
            design=design,
            name=str(recording),
            progress=bar.update,
        )
    cal = c.calibration
    thresholds = {k: cal.threshold(k) for k in (*cal.null, *cal.null_witnesses)}
    record = AssessmentArtefact(
        art.condition, a, thresholds, cal.pfa, cal.detector, art.synthetic, _true_location(art.condition, art.synthetic)
    )
    log.info("%s: %s", art.condition, a.reasoning)
    return ASSESSMENT.write(record, out, config=stage_config)


def run_detection_table(
    stage_config: Mapping[str, Any],
    calibration: str | Path,
    assessments: Sequence[str | Path],
    out: str | Path,
    markdown: str | Path,
) -> Path:
    """Every condition's calibrated detection in one table, and as markdown (:func:`detection_markdown`).

    Parameters
    ----------
    stage_config : mapping
        The config, validated and stored as provenance.
    calibration : str or Path
        The calibration artefact.
    assessments : sequence of str or Path
        The conditions' assessment artefacts.
    out : str or Path
        The table (``results/diagnosis/detection.nc``).
    markdown : str or Path
        The markdown table (``results/diagnosis/detection.md``).

    Returns
    -------
    Path
        ``out``.

    Raises
    ------
    ConfigError
        If there is no condition to assess.
    """
    validate_config(stage_config, source="stage parameters")
    if not assessments:
        raise ConfigError(
            "config keys 'measured.conditions' and 'measured.reference_conditions': no condition to assess besides "
            "the healthy ones"
        )
    c = CALIBRATION.read(calibration)
    table = DetectionArtefact(
        tuple(ASSESSMENT.read(p) for p in assessments), c.reference_conditions, c.calibration.smallest_pfa
    )
    path = DETECTION.write(table, out, config=stage_config)
    write_text_atomic(markdown, detection_markdown(table, c))
    return path


def _rule(detector: str, threshold: float) -> str:
    """How the detector decides, in words: its threshold, or for a conformal statistic its p-value."""
    if detector in CONFORMAL_STATISTICS:
        return f"by its conformal p-value; the null scored without a record reaches {threshold:.3g}"
    return f"threshold {threshold:.3g}"


def detection_markdown(t: DetectionArtefact, c: CalibrationArtefact | None = None) -> list[str]:
    """The calibrated detection as markdown: the calibration, then one row and one sentence per condition.

    Parameters
    ----------
    t : DetectionArtefact
        The table.
    c : CalibrationArtefact, optional
        The calibration, for its segments and thresholds.

    Returns
    -------
    list of str
        The lines.
    """
    r0 = t.rows[0]
    lines = [
        f"# Calibrated detection against {', '.join(f'`{x}`' for x in t.reference_conditions)}",
        "",
        f"Data: {'the synthetic rig (not measurements)' if all(r.synthetic for r in t.rows) else 'recordings'}.",
        "",
    ]
    if c is not None:
        cal = c.calibration
        lines += [
            f"The healthy recordings give {cal.n_segments} segments of {cal.segment_revs} carrier revolutions: "
            f"{cal.n_segments - cal.n_null} make the reference and {cal.n_null} the null distribution of every "
            f"statistic. Decisions at PFA {cal.pfa:g} (the smallest these data support: {cal.smallest_pfa:.3g}); "
            f"detection by `{cal.detector}` ({_rule(cal.detector, cal.threshold(cal.detector))}).",
            "",
        ]
        advice = cal.null_size_advice()
        if advice:
            lines += [f"**Caution:** {advice[0].upper()}{advice[1:]}.", ""]
    lines += [
        f"| condition | true location | detected | located | {r0.detector} p | planet p | sun p | ring p |"
        " carrier offset (rev) |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in t.rows:
        a = r.assessment
        lines.append(
            f"| {r.condition} | {r.true_location} | {'yes' if a.detected else 'no'} | {a.component} | "
            f"{a.p_values[r.detector]:.3g} | {a.witness_p_values['planet']:.3g} | {a.witness_p_values['sun']:.3g} | "
            f"{a.witness_p_values['ring']:.3g} | {a.offset.offset_rev:.3f} |"
        )
    lines += ["", "## Why", ""]
    lines += [f"- **{r.condition}**: {r.assessment.component}: {r.assessment.reasoning}." for r in t.rows]
    return lines


def recording_dates(cfg: Mapping[str, Any], conditions: Sequence[str]) -> list[str]:
    """Each condition's ``date`` from the manifest, as an ISO 8601 string, checked.

    Parameters
    ----------
    cfg : mapping
        A validated config with a manifest (``measured.recordings``).
    conditions : sequence of str
        The conditions of the trend.

    Returns
    -------
    list of str
        The dates, as given.

    Raises
    ------
    ConfigError
        Naming the key, when a condition has no manifest entry, no date, or one that is not ISO 8601.
    """
    import datetime as dt

    manifest = cfg["measured"]["recordings"]
    out = []
    for c in conditions:
        key = f"measured.recordings.{c}.date"
        d = manifest.get(c, {}).get("date")
        if d is None:
            raise ConfigError(
                f"config key '{key}' is not set: a trend needs the date of every recording; give it as ISO 8601 "
                "(e.g. 2026-03-01 or 2026-03-01T14:30)"
            )
        try:
            dt.datetime.fromisoformat(str(d))
        except ValueError:
            raise ConfigError(
                f"config key '{key}' = {d!r} is not an ISO 8601 date; write it as 2026-03-01 or 2026-03-01T14:30"
            ) from None
        out.append(str(d))
    return out


def run_trend(
    stage_config: Mapping[str, Any],
    calibration: str | Path,
    assessments: Sequence[str | Path],
    out: str | Path,
    markdown: str | Path,
    figure: str | Path,
) -> Path:
    """The calibrated detection over a dated series: every statistic per recording in date order, the first
    alarm, as markdown and as a figure (:func:`gearfault.figures.trend.trend_figure`).

    Parameters
    ----------
    stage_config : mapping
        The config; the dates are the manifest's ``measured.recordings.<condition>.date``, and
        ``figures.dpi`` the figure's resolution.
    calibration : str or Path
        The calibration artefact.
    assessments : sequence of str or Path
        The dated conditions' assessment artefacts, in any order.
    out, markdown, figure : str or Path
        ``results/diagnosis/trend.nc``, ``trend.md`` and ``results/figures/ch7/trend.<ext>``.

    Returns
    -------
    Path
        ``out``.

    Raises
    ------
    ConfigError
        If a recording of the trend has no date, or one that is not ISO 8601 (naming its key).
    """
    import datetime as dt

    from gearfault.figures.trend import trend_figure

    cfg = validate_config(stage_config, source="stage parameters")
    if not assessments:
        raise ConfigError("config key 'measured.conditions': no dated recording besides the healthy ones")
    rows = [ASSESSMENT.read(p) for p in assessments]
    dates = recording_dates(cfg, [r.condition for r in rows])
    order = sorted(range(len(rows)), key=lambda i: dt.datetime.fromisoformat(dates[i]))
    c = CALIBRATION.read(calibration)
    table = DetectionArtefact(tuple(rows[i] for i in order), c.reference_conditions, c.calibration.smallest_pfa)
    trend = TrendArtefact(table, tuple(dates[i] for i in order), dict(rows[0].thresholds))
    path = TREND.write(trend, out, config=stage_config)
    write_text_atomic(markdown, trend_markdown(trend))
    trend_figure(trend, figure, dpi=int(cfg["figures"]["dpi"]))
    return path


def trend_markdown(t: TrendArtefact) -> list[str]:
    """The trend as markdown: one row per recording in date order, and the first alarm.

    Parameters
    ----------
    t : TrendArtefact
        The trend.

    Returns
    -------
    list of str
        The lines.
    """
    rows = t.detection.rows
    det = rows[0].detector
    i = t.first_alarm
    first = "none" if i is None else f"{t.dates[i]} ({rows[i].condition}: {rows[i].assessment.component})"
    lines = [
        f"# Calibrated detection over time, against {', '.join(f'`{x}`' for x in t.detection.reference_conditions)}",
        "",
        f"Decisions at PFA {rows[0].pfa:g}; `{det}`: {_rule(det, t.thresholds[det])}. First alarm: {first}.",
        "",
        f"| date | recording | {det} | p | detected | located | planet / sun / ring witness |",
        "|---|---|---|---|---|---|---|",
    ]
    for d, r in zip(t.dates, rows, strict=True):
        a = r.assessment
        w = " / ".join(f"{a.witnesses[k]:.2f}" for k in ("planet", "sun", "ring"))
        lines.append(
            f"| {d} | {r.condition} | {a.statistics[det]:.3g} | {a.p_values[det]:.3g} | "
            f"{'yes' if a.detected else 'no'} | {a.component} | {w} |"
        )
    return lines

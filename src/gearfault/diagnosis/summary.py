"""The detection study's population: the per-record table and its summary (AUC, detection rate at a PFA,
localisation accuracy, the goals), from the records that :mod:`gearfault.diagnosis.study` processes.

:class:`StudyRecords` holds one entry per record (group, severity, replicate, cell, every statistic, the
localisation); :func:`summarize_study` calibrates the detection thresholds on each cell's healthy population,
places each record by its witnesses against the same population (:func:`calibrated_locations`), and tabulates
the rest in a :class:`StudySummary`.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.diagnosis.design import CLASSICAL_STATISTICS, FSTAR_STATISTICS, STATISTICS, StudyDesign
from gearfault.diagnosis.detection import (
    auc_interval,
    confusion_matrix,
    log_null_rise,
    log_null_score,
    monotonicity,
    pfa_rank,
    threshold_at_pfa,
)
from gearfault.diagnosis.localization import CANDIDATES, WITNESSES
from gearfault.diagnosis.study import RecordResult


@dataclass(frozen=True)
class StudyRecords:
    """The per-record table of a detection study (or of one of its jobs): one entry per record.

    Attributes
    ----------
    group : ndarray of str
        "healthy" or the fault location.
    severity : ndarray
        0 for healthy records.
    replicate : ndarray of int
        Number of each record within its cell, group and severity.
    cell : ndarray of int
        Index of each record's cell in :attr:`StudyDesign.cells`.
    statistics : dict of str to ndarray
        Every statistic of :data:`STATISTICS`.
    localized : ndarray of str
        The component each record would be localised to if detected.
    confidence : ndarray
        The localisation's confidence, in [0, 1].
    decided_by : ndarray of str
        What decided each localisation, in words.
    witnesses : dict of str to ndarray
        The witness ratios (:data:`gearfault.diagnosis.localization.WITNESSES`).
    """

    group: np.ndarray
    severity: FloatArray
    replicate: np.ndarray
    cell: np.ndarray
    statistics: dict[str, FloatArray]
    localized: np.ndarray
    confidence: FloatArray
    decided_by: np.ndarray
    witnesses: dict[str, FloatArray]

    @classmethod
    def of(
        cls,
        results: Sequence[RecordResult],
        *,
        group: Sequence[str],
        severity: Sequence[float],
        replicate: Sequence[int],
        cell: Sequence[int],
    ) -> StudyRecords:
        """The table of ``results`` and each record's group, severity, replicate and cell.

        Parameters
        ----------
        results : sequence of RecordResult
            One per record.
        group : sequence of str
            "healthy" or the fault location of each record.
        severity : sequence of float
            Severity of each record [-], 0 for healthy ones.
        replicate, cell : sequence of int
            Replicate number and cell index of each record.

        Returns
        -------
        StudyRecords
            The table; the lengths of the sequences are not checked against each other.
        """
        return cls(
            group=np.array(list(group), dtype=str),
            severity=np.array(list(severity), dtype=float),
            replicate=np.array(list(replicate), dtype=np.int32),
            cell=np.array(list(cell), dtype=np.int32),
            statistics={k: np.array([r.statistics[k] for r in results], dtype=float) for k in STATISTICS},
            localized=np.array([r.localized for r in results], dtype=str),
            confidence=np.array([r.confidence for r in results], dtype=float),
            decided_by=np.array([r.decided_by for r in results], dtype=str),
            witnesses={k: np.array([r.witnesses[k] for r in results], dtype=float) for k in WITNESSES},
        )

    @classmethod
    def concatenate(cls, parts: Sequence[StudyRecords]) -> StudyRecords:
        """The records of several jobs, in order.

        Parameters
        ----------
        parts : sequence of StudyRecords
            The jobs' tables.

        Returns
        -------
        StudyRecords
            One table of all their records.

        Raises
        ------
        InputError
            If ``parts`` is empty.
        """
        if not parts:
            raise InputError("StudyRecords.concatenate: no parts")

        def cat(get: Callable[[StudyRecords], np.ndarray]) -> np.ndarray:
            return np.concatenate([get(p) for p in parts])

        return cls(
            group=cat(lambda p: p.group),
            severity=cat(lambda p: p.severity),
            replicate=cat(lambda p: p.replicate),
            cell=cat(lambda p: p.cell),
            statistics={k: cat(lambda p, k=k: p.statistics[k]) for k in parts[0].statistics},
            localized=cat(lambda p: p.localized),
            confidence=cat(lambda p: p.confidence),
            decided_by=cat(lambda p: p.decided_by),
            witnesses={k: cat(lambda p, k=k: p.witnesses[k]) for k in parts[0].witnesses},
        )


@dataclass(frozen=True)
class StudySummary:
    """Detection quality over the study (:func:`summarize_study`).

    Arrays are indexed (statistic, cell, location, severity) for ``auc*`` and ``detection_rate``,
    (statistic, cell) for ``threshold`` and ``false_alarm_rate``, (statistic, cell, location) for
    ``monotonicity``, and (severity, truth, predicted) over :data:`~gearfault.diagnosis.localization.CANDIDATES`
    for ``confusion`` (the healthy population is in every severity's "none" row). ``accuracy`` is (severity,
    location). ``auc*`` and ``detection_rate`` are NaN where a combination has fewer than 2 finite faulty
    values, ``accuracy`` where it has no record.

    Attributes
    ----------
    statistics : tuple of str
        The statistics, in the order of the first axis.
    cells : tuple of tuple of float
        (SNR [dB], speed fluctuation [-]) of each cell.
    locations : tuple of str
        The fault locations.
    severities : tuple of float
        The fault severities [-].
    auc : ndarray
        AUC of the faulty records against the cell's healthy population [-].
    auc_low : ndarray
        Lower end of its bootstrap interval [-].
    auc_high : ndarray
        Upper end of its bootstrap interval [-].
    detection_rate : ndarray
        Share of faulty records above the cell's threshold [-].
    threshold : ndarray
        The cell's threshold at ``pfa``, in the statistic's unit.
    monotonicity : ndarray
        Spearman correlation of the statistic with severity, the healthy records at severity 0 included.
    confusion : ndarray of int
        Localisation counts of :attr:`located`, all cells pooled, with the detection decision of ``detector``.
    accuracy : ndarray
        The share of faulty records localised (:attr:`located`) to their true component, cells pooled (not
        detected counts as wrong).
    false_alarm_rate : ndarray
        Share of the healthy records above the threshold [-].
    detector : str
        The statistic that decided detection for the localisation.
    goals : dict
        The study's three goals, measured: ``*_met`` flags (0 or 1) with the numbers behind them.
    located : ndarray of str, shape (n_records,)
        Where each record is localised if detected: by its witnesses against its cell's healthy population
        (:func:`calibrated_locations`) when the study had them, else the chain's location; ``confusion`` and
        ``accuracy`` count these. Empty for a summary read from an artefact written without it.
    """

    statistics: tuple[str, ...]
    cells: tuple[tuple[float, float], ...]
    locations: tuple[str, ...]
    severities: tuple[float, ...]
    auc: FloatArray
    auc_low: FloatArray
    auc_high: FloatArray
    detection_rate: FloatArray
    threshold: FloatArray
    monotonicity: FloatArray
    confusion: np.ndarray
    accuracy: FloatArray
    false_alarm_rate: FloatArray
    detector: str
    goals: dict[str, object] = field(default_factory=dict)
    located: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=str))


def calibrated_locations(
    localized: Sequence[str],
    witnesses: Mapping[str, FloatArray],
    *,
    group: Sequence[str],
    cell: Sequence[int],
    n_cells: int,
    pfa: float,
) -> np.ndarray:
    """Each record's location by its witnesses against its cell's healthy population.

    Each witness's healthy ratios in the cell are its null, and a record's score for that witness is its distance
    beyond them on a log scale (:func:`~gearfault.diagnosis.detection.log_null_score`). A record's largest score is
    compared with the healthy records' largest scores: above their threshold at ``pfa``
    (:func:`~gearfault.diagnosis.detection.threshold_at_pfa`, the rule the study's detector uses), the record goes
    to the witness, of those whose score is above it, that rose most over its healthy level (its log ratio over the
    null's median). The threshold is on the largest of the three scores, so a healthy record crosses it at the PFA
    whichever witness crosses, not three times as often. The rise, not the score, chooses among the witnesses
    beyond it: a witness with a tight null scores high for a small leak of another component's fault (a planet fault
    of severity 1.2 on the analytic rig, 20 dB and 5 % fluctuation, raises its planet's average 181 times and the
    one-revolution TSA's 5.4 times, which is 57 null standard deviations against the planet's 45). No fixed ratio
    decides. A record whose largest score stays inside keeps ``localized``; so does every record of a cell where a
    witness has fewer than 2 usable healthy values, or the healthy records are too few for ``pfa``.

    Parameters
    ----------
    localized : sequence of str
        Each record's location by the chain's own rules (:attr:`RecordResult.localized`).
    witnesses : mapping of str to ndarray, shape (n,)
        Each witness ratio of every record [-], keyed by the location it testifies for (a subset of "planet",
        "sun" and "ring").
    group : sequence of str
        "healthy" or the fault location of each record.
    cell : sequence of int
        Each record's cell index, in [0, n_cells).
    n_cells : int
        Number of cells.
    pfa : float
        False-alarm probability of the threshold [-], in (0, 1).

    Returns
    -------
    ndarray of str, shape (n,)
        The locations: a witness's name, or the record's ``localized``.

    Raises
    ------
    InputError
        If ``localized``, ``cell`` or a witness differs in length from ``group``, a witness is not named after a
        location, a cell index is outside [0, n_cells), or ``pfa`` is outside (0, 1).

    Examples
    --------
    >>> import numpy as np
    >>> group = ["healthy"] * 20 + ["planet", "sun"]
    >>> rng = np.random.default_rng(0)
    >>> w = {"planet": np.r_[rng.uniform(0.9, 1.3, 20), 3.0, 1.4], "sun": np.r_[rng.uniform(0.95, 1.05, 20), 1.0, 1.6]}
    >>> calibrated_locations(["ring"] * 22, w, group=group, cell=[0] * 22, n_cells=1, pfa=0.05)[-2:].tolist()
    ['planet', 'sun']
    """
    grp = np.asarray(group, dtype=str)
    cel = np.asarray(cell, dtype=int)
    out = np.asarray(localized, dtype=str).astype(object)
    for name, arr in (("localized", out), ("cell", cel)):
        if arr.shape != grp.shape:
            raise InputError(f"{name} has shape {arr.shape}; expected {grp.shape} like group")
    unknown = sorted(set(witnesses) - set(CANDIDATES[:-1]))
    if unknown:
        raise InputError(f"witnesses {unknown}: each is named after a location, one of {', '.join(CANDIDATES[:-1])}")
    if not 0 < pfa < 1:
        raise InputError(f"pfa = {pfa}: must be in (0, 1)")
    if cel.size and (cel.min() < 0 or cel.max() >= n_cells):
        raise InputError(f"cell indices {sorted(set(cel.tolist()))}: must lie in [0, {n_cells})")
    names = list(witnesses)
    columns = [np.asarray(witnesses[k], dtype=float) for k in names]
    for name, col in zip(names, columns, strict=True):
        if col.shape != grp.shape:
            raise InputError(f"witness {name!r} has shape {col.shape}; expected {grp.shape} like group")
    vals = np.array(columns).reshape(len(names), grp.size)
    for ci in range(n_cells):
        idx = np.flatnonzero(cel == ci)
        healthy = grp[idx] == "healthy"
        nulls = []
        for v in vals[:, idx]:
            h = v[healthy]
            nulls.append(h[np.isfinite(h) & (h > 0)])
        if not names or min(h.size for h in nulls) < 2:
            continue
        score = np.array([[log_null_score(h, x) for x in v] for h, v in zip(nulls, vals[:, idx], strict=True)])
        best = score.max(axis=0)
        null_best = best[healthy & np.isfinite(best)]
        if null_best.size < 2 or pfa_rank(null_best.size, pfa) < 1:
            continue
        thr = threshold_at_pfa(null_best, pfa)
        # among the witnesses beyond the threshold, the one that rose most over its healthy level (log ratio over
        # the null's median): a witness whose null is tight scores high for a modest leak of another's fault
        rise = np.array([[log_null_rise(h, x) for x in v] for h, v in zip(nulls, vals[:, idx], strict=True)])
        rise = np.where(score > thr, rise, -np.inf)
        top = np.argmax(rise, axis=0)
        for j in np.flatnonzero(best > thr):
            out[idx[j]] = names[top[j]]
    return out.astype(str)


def summarize_study(
    statistics: Mapping[str, FloatArray],
    *,
    group: Sequence[str],
    severity: FloatArray,
    cell: Sequence[int],
    localized: Sequence[str],
    design: StudyDesign,
    detector: str | None = None,
    witnesses: Mapping[str, FloatArray] | None = None,
    rng: np.random.Generator,
) -> StudySummary:
    """AUC with bootstrap intervals, detection rate at ``design.pfa``, monotonicity, and the localisation
    confusion matrix with the detection decision of ``detector`` at its calibrated threshold.

    A record counts as detected when its ``detector`` value is above its cell's threshold; a record not
    detected is localised to "none". With ``witnesses``, a detected record is localised by them against its cell's
    healthy population (:func:`calibrated_locations`): when a witness lies further beyond its healthy null than
    healthy records' furthest witnesses reach at ``design.pfa``, by the one of those that rose most over its
    healthy median; otherwise by ``localized``.

    Parameters
    ----------
    statistics : mapping of str to ndarray, shape (n,)
        Each statistic's value for every record.
    group : sequence of str
        "healthy" or the fault location of each record.
    severity : ndarray, shape (n,)
        Severity of each record [-], 0 for healthy records; matched to ``design.severities``.
    cell : sequence of int
        Index of each record's cell in ``design.cells``.
    localized : sequence of str
        Where each record would be localised if detected (:attr:`RecordResult.localized`).
    design : StudyDesign
        The cells, locations, severities, ``pfa``, ``n_bootstrap`` and the goals' severities.
    detector : str, optional
        The statistic that decides detection; default ``design.detector``.
    witnesses : mapping of str to ndarray, shape (n,), optional
        Each witness ratio of every record (:data:`~gearfault.diagnosis.localization.WITNESSES`); None: every
        detected record takes ``localized``.
    rng : numpy.random.Generator
        Source of the bootstrap resamples.

    Returns
    -------
    StudySummary
        The detection quality and the goals.

    Raises
    ------
    InputError
        If ``rng`` is not a Generator, an array's length differs from ``group``'s, ``detector`` is not among
        the statistics, a cell has fewer than 2 finite healthy values or too few for ``design.pfa``, or a
        monotonicity has fewer than 3 values.
    """
    if not isinstance(rng, np.random.Generator):
        raise InputError(f"rng = {rng!r}: pass a numpy.random.Generator")
    grp = np.asarray(group, dtype=str)
    sev = np.asarray(severity, dtype=float)
    cel = np.asarray(cell, dtype=int)
    loc_pred = np.asarray(localized, dtype=str)
    n = grp.size
    for name, arr in (("severity", sev), ("cell", cel), ("localized", loc_pred)):
        if arr.shape != (n,):
            raise InputError(f"{name} has shape {arr.shape}; expected ({n},) like group")
    names = tuple(statistics)
    detector = design.detector if detector is None else detector
    if detector not in names:
        raise InputError(f"detector = {detector!r}: not among the statistics {list(names)}")
    cells = tuple(design.cells)
    locs, sevs = tuple(design.locations), tuple(design.severities)
    shape = (len(names), len(cells), len(locs), len(sevs))
    a, lo, hi, dr = (np.full(shape, np.nan) for _ in range(4))
    thr = np.full((len(names), len(cells)), np.nan)
    far = np.full((len(names), len(cells)), np.nan)
    mono = np.full((len(names), len(cells), len(locs)), np.nan)
    for si, name in enumerate(names):
        v = np.asarray(statistics[name], dtype=float)
        if v.shape != (n,):
            raise InputError(f"statistic {name!r} has shape {v.shape}; expected ({n},)")
        for ci in range(len(cells)):
            healthy = v[(grp == "healthy") & (cel == ci)]
            healthy = healthy[np.isfinite(healthy)]
            if healthy.size < 2:
                raise InputError(
                    f"cell {ci} {cells[ci]}: {healthy.size} healthy records; the study needs its population"
                )
            thr[si, ci] = threshold_at_pfa(healthy, design.pfa)
            far[si, ci] = float(np.mean(healthy > thr[si, ci]))
            for li, loc in enumerate(locs):
                sel_loc = (grp == loc) & (cel == ci)
                for ki, s in enumerate(sevs):
                    f = v[sel_loc & np.isclose(sev, s)]
                    f = f[np.isfinite(f)]
                    if f.size < 2:
                        continue
                    iv = auc_interval(healthy, f, rng=rng, n_boot=design.n_bootstrap)
                    a[si, ci, li, ki], lo[si, ci, li, ki], hi[si, ci, li, ki] = iv.auc, iv.low, iv.high
                    dr[si, ci, li, ki] = float(np.mean(f > thr[si, ci]))
                both = ((grp == "healthy") | (grp == loc)) & (cel == ci) & np.isfinite(v)
                mono[si, ci, li] = monotonicity(sev[both], v[both])
    # localisation: detected records take their localisation, the rest "none"
    di = names.index(detector)
    det = np.zeros(n, dtype=bool)
    v = np.asarray(statistics[detector], dtype=float)
    for ci in range(len(cells)):
        sel = cel == ci
        det[sel] = v[sel] > thr[di, ci]
    if witnesses is not None:
        loc_pred = calibrated_locations(loc_pred, witnesses, group=grp, cell=cel, n_cells=len(cells), pfa=design.pfa)
    predicted = np.where(det, loc_pred, "none")
    truth = np.where(grp == "healthy", "none", grp)
    conf = np.zeros((len(sevs), len(CANDIDATES), len(CANDIDATES)), dtype=int)
    acc = np.full((len(sevs), len(locs)), np.nan)
    for ki, s in enumerate(sevs):
        sel = (grp == "healthy") | np.isclose(sev, s)
        conf[ki] = confusion_matrix(list(truth[sel]), list(predicted[sel]), CANDIDATES)
        for li, loc in enumerate(locs):
            f = (grp == loc) & np.isclose(sev, s)
            if np.any(f):
                acc[ki, li] = float(np.mean(predicted[f] == loc))
    return StudySummary(
        statistics=names,
        cells=cells,
        locations=locs,
        severities=sevs,
        auc=a,
        auc_low=lo,
        auc_high=hi,
        detection_rate=dr,
        threshold=thr,
        monotonicity=mono,
        confusion=conf,
        accuracy=acc,
        false_alarm_rate=far,
        detector=detector,
        goals=_goals(names, a, acc, sevs, design),
        located=loc_pred,
    )


def _goals(
    names: tuple[str, ...], a: FloatArray, acc: FloatArray, sevs: tuple[float, ...], design: StudyDesign
) -> dict[str, object]:
    """The study's three goals, measured: met or not, with the numbers behind the answer.

    AUCs are the worst (SNR, fluctuation) cell's. The distance goal is given for the peak and the mean of
    d(tau); "FS-TAR beats every classical indicator at the lowest severity" compares, per location, the
    best FS-TAR statistic with the best classical one.
    """
    sv = np.asarray(sevs)
    moderate = sv >= design.moderate_severity - 1e-12
    severe = sv >= design.severe_severity - 1e-12
    worst = np.nanmin(a, axis=1)  # (statistic, location, severity)
    out: dict[str, object] = {}
    for stat in ("fstar_distance_peak", "fstar_distance_mean"):
        if stat in names and np.any(moderate):
            v = float(np.nanmin(worst[names.index(stat)][:, moderate]))
            out[f"auc_{stat}_from_moderate_min"] = v
            out[f"auc_{stat}_from_moderate_met"] = int(v >= 0.95)
    min_acc = float(np.nanmin(acc[severe])) if np.any(severe) else float("nan")
    out["accuracy_from_severe_min"] = min_acc
    out["accuracy_from_severe_met"] = int(min_acc >= 0.95)
    fstar = [i for i, n in enumerate(names) if n in FSTAR_STATISTICS]
    classical = [i for i, n in enumerate(names) if n in CLASSICAL_STATISTICS]
    beats = []
    for li, loc in enumerate(design.locations):
        if not fstar or not classical:
            continue
        bf = int(fstar[int(np.nanargmax(worst[fstar, li, 0]))])
        bc = int(classical[int(np.nanargmax(worst[classical, li, 0]))])
        out[f"lowest_severity_{loc}_best_fstar"] = f"{names[bf]} {worst[bf, li, 0]:.3f}"
        out[f"lowest_severity_{loc}_best_classical"] = f"{names[bc]} {worst[bc, li, 0]:.3f}"
        beats.append(bool(worst[bf, li, 0] > worst[bc, li, 0]))
    out["fstar_beats_classical_at_lowest_met"] = int(bool(beats) and all(beats))
    return out

"""Detection-quality measures: ROC and AUC with bootstrap intervals, detection rate at a false-alarm
probability set on a healthy population, monotonicity against severity, and the confusion matrix.

Scores are "larger means more faulty". The AUC is the Mann-Whitney probability P(faulty > healthy) + 1/2
P(tie); its interval is the percentile bootstrap over both samples with an explicit Generator. The
threshold for a false-alarm probability p is the k-th largest of the n healthy values, k = floor(p (1 + n)) (the
p-value rule: a new healthy record alarms with probability at most p), so a p below 1 / (1 + n) cannot be set and
is refused with the number of records it needs.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import require_in_open_interval, require_int


def _scores(x: FloatArray, name: str) -> FloatArray:
    a = np.asarray(x, dtype=float).ravel()
    if a.size < 2 or not np.all(np.isfinite(a)):
        raise InputError(
            f"{name}: need at least 2 finite scores, got {a.size} ({int(np.sum(~np.isfinite(a)))} non-finite)"
        )
    return a


def auc(healthy: FloatArray, faulty: FloatArray) -> float:
    """Area under the ROC curve, P(faulty > healthy) + P(tie)/2.

    Parameters
    ----------
    healthy, faulty : array_like
        Scores of the healthy and of the faulty records, at least 2 finite values each (flattened).

    Returns
    -------
    float
        The AUC, in [0, 1] [-].

    Raises
    ------
    InputError
        If either sample has fewer than 2 values or a non-finite one.
    """
    h, f = _scores(healthy, "healthy"), _scores(faulty, "faulty")
    import scipy.stats  # imported where used (docs/CONVENTIONS.md, Imports)

    u = scipy.stats.mannwhitneyu(f, h, alternative="two-sided").statistic
    return float(u / (h.size * f.size))


@dataclass(frozen=True)
class AUCInterval:
    """An AUC and its percentile-bootstrap interval (:func:`auc_interval`).

    Attributes
    ----------
    auc : float
        AUC of the two samples as given (:func:`auc`) [-].
    low : float
        Lower end of the interval, the (1 - level)/2 quantile of the resampled AUCs [-].
    high : float
        Upper end, their (1 + level)/2 quantile [-].
    n_boot : int
        Bootstrap resamples drawn.
    """

    auc: float
    low: float
    high: float
    n_boot: int


def auc_interval(
    healthy: FloatArray, faulty: FloatArray, *, rng: np.random.Generator, n_boot: int = 1000, level: float = 0.95
) -> AUCInterval:
    """AUC with a percentile-bootstrap interval (both samples resampled with replacement).

    Parameters
    ----------
    healthy, faulty : array_like
        The scores, as for :func:`auc`.
    rng : numpy.random.Generator
        Source of the resamples.
    n_boot : int
        Resamples, at least 10 (default 1000).
    level : float
        Coverage of the interval (default 0.95): its ends are the (1 - level)/2 and (1 + level)/2 quantiles
        of the resampled AUCs. Not validated.

    Returns
    -------
    AUCInterval
        The AUC and its interval.

    Raises
    ------
    InputError
        If ``rng`` is not a Generator, ``n_boot`` is not an integer >= 10, or the scores are as :func:`auc`
        refuses them.
    """
    if not isinstance(rng, np.random.Generator):
        raise InputError(f"rng = {rng!r}: pass a numpy.random.Generator")
    h, f = _scores(healthy, "healthy"), _scores(faulty, "faulty")
    b = require_int(n_boot, "n_boot", minimum=10)
    # vectorised: the AUC of each resample from its ranks
    hi = rng.integers(0, h.size, size=(b, h.size))
    fi = rng.integers(0, f.size, size=(b, f.size))
    hs, fs = h[hi], f[fi]
    both = np.concatenate([fs, hs], axis=1)
    import scipy.stats  # imported where used (docs/CONVENTIONS.md, Imports)

    ranks = scipy.stats.rankdata(both, axis=1)
    u = ranks[:, : f.size].sum(axis=1) - f.size * (f.size + 1) / 2
    boot = u / (h.size * f.size)
    alpha = (1 - level) / 2
    return AUCInterval(auc(h, f), float(np.quantile(boot, alpha)), float(np.quantile(boot, 1 - alpha)), b)


def roc_curve(healthy: FloatArray, faulty: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    """(false-alarm rate, detection rate, threshold) at every distinct score, from strict to lenient.

    A score counts as an alarm when it is at or above the threshold.

    Parameters
    ----------
    healthy, faulty : array_like
        The scores, as for :func:`auc`.

    Returns
    -------
    false_alarm_rate : ndarray, shape (M + 1,)
        Share of healthy scores >= each threshold [-], starting at 0.
    detection_rate : ndarray, shape (M + 1,)
        Share of faulty scores >= each threshold [-], starting at 0.
    threshold : ndarray, shape (M + 1,)
        Inf, then the M distinct scores in decreasing order.

    Raises
    ------
    InputError
        If the scores are as :func:`auc` refuses them.
    """
    h, f = _scores(healthy, "healthy"), _scores(faulty, "faulty")
    thr = np.unique(np.concatenate([h, f]))[::-1]
    pfa = np.array([np.mean(h >= t) for t in thr])
    pd = np.array([np.mean(f >= t) for t in thr])
    return np.r_[0.0, pfa], np.r_[0.0, pd], np.r_[np.inf, thr]


def threshold_at_pfa(healthy: FloatArray, pfa: float) -> float:
    """The alarm threshold at ``pfa`` on a healthy population: an observed value, above which is an alarm.

    The rule is the p-value's: a score s above the k-th largest of the n healthy scores has p-value
    (1 + #{healthy >= s}) / (1 + n) <= k / (1 + n), so the threshold is the k-th largest with k = floor(pfa (1 + n)).
    A new healthy record, exchangeable with the population, then alarms with probability at most ``pfa``; the
    population's own records alarm at (k - 1) / n. The calibrated assessment's thresholds
    (:meth:`~gearfault.diagnosis.calibration.Calibration.threshold`) use the same rule.

    Parameters
    ----------
    healthy : array_like
        Healthy scores, at least 2 finite values.
    pfa : float
        False-alarm probability [-], in (0, 1) and at least 1 / (1 + len(healthy)).

    Returns
    -------
    float
        The threshold, in the unit of the scores: the k-th largest healthy score.

    Raises
    ------
    InputError
        If ``pfa`` is outside (0, 1) or below 1 / (1 + len(healthy)), or the scores are unusable.

    Examples
    --------
    >>> threshold_at_pfa([0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0], 0.2)
    7.0
    """
    h = _scores(healthy, "healthy")
    if not 0 < pfa < 1:
        raise InputError(f"pfa = {pfa}: must be in (0, 1)")
    k = pfa_rank(h.size, pfa)
    if k < 1:
        raise InputError(
            f"pfa = {pfa:g} needs at least {pfa_rank_size(pfa, 1)} healthy records; the population has {h.size}"
        )
    return float(np.sort(h)[::-1][k - 1])


def pfa_rank(n: int, pfa: float) -> int:
    """The rank k of the threshold at ``pfa`` among ``n`` healthy values: floor(pfa (1 + n)), at most n.

    The threshold is the k-th largest value (:func:`threshold_at_pfa`). A relative 1e-9 absorbs the rounding of
    pfa (1 + n), as in 0.29 * 100 = 28.999999999999996.

    Parameters
    ----------
    n : int
        Number of healthy values.
    pfa : float
        False-alarm probability [-].

    Returns
    -------
    int
        k; 0 when ``n`` values cannot resolve ``pfa`` (it is below 1 / (1 + n)).

    Examples
    --------
    >>> pfa_rank(20, 0.1), pfa_rank(99, 0.01), pfa_rank(98, 0.01)
    (2, 1, 0)
    """
    return min(n, int(math.floor(pfa * (1 + n) * (1 + 1e-9))))


def pfa_rank_size(pfa: float, rank: int) -> int:
    """The fewest healthy values whose threshold at ``pfa`` is their ``rank``-th largest or lower: the inverse of
    :func:`pfa_rank`.

    Parameters
    ----------
    pfa : float
        False-alarm probability [-], in (0, 1).
    rank : int
        The rank k wanted, >= 1.

    Returns
    -------
    int
        The smallest n with ``pfa_rank(n, pfa) >= rank``: ceil(k / pfa - 1).

    Raises
    ------
    InputError
        If ``pfa`` is outside (0, 1) or ``rank`` is not a positive integer.

    Examples
    --------
    >>> pfa_rank_size(0.1, 1), pfa_rank_size(0.1, 2), pfa_rank_size(0.05, 2)
    (9, 19, 39)
    """
    p = require_in_open_interval(pfa, "pfa", 0.0, 1.0)
    k = require_int(rank, "rank", minimum=1)
    n = max(int(math.ceil(k / p - 1 - 1e-9)), k)
    while pfa_rank(n, p) < k:  # the floor's rounding guard of pfa_rank
        n += 1
    return n


def log_null_score(null: FloatArray, value: float) -> float:
    """How far a positive ratio lies beyond a healthy null of such ratios, in the null's own spread.

    Witness ratios are energies over a reference's: their spread grows with their level, so they are compared on a
    log scale, where the spread of different witnesses can be set side by side.

    Parameters
    ----------
    null : array_like
        The ratio on healthy records [-]; only its positive finite values count.
    value : float
        The observed ratio [-].

    Returns
    -------
    float
        (ln value - mean(ln null)) / sd(ln null) [-], the standard deviation (ddof 1) at least 1e-3; -inf for a value
        that is not positive and finite, or a null with fewer than 2 usable values.

    Examples
    --------
    >>> round(log_null_score([0.5, 1.0, 2.0], 4.0), 6)
    2.0
    """
    logs = _usable_logs(null)
    if not (np.isfinite(value) and value > 0) or logs.size < 2:
        return float("-inf")
    return float((np.log(value) - logs.mean()) / max(float(logs.std(ddof=1)), 1e-3))


def combined_score(values: Mapping[str, float], nulls: Mapping[str, FloatArray], statistics: Sequence[str]) -> float:
    """The largest of several statistics' log-scores beyond their healthy nulls: one detector from several.

    Each statistic is scored in its own null's spread on a log scale (:func:`log_null_score`), so a statistic
    whose healthy values are large or widely spread does not outweigh the others; the largest score is the
    combined statistic. Decide by :func:`combined_p_value`, which scores each healthy value against the others and
    the record, so that the decision at a PFA allows for taking the largest of several and one outlying healthy
    value does not set it.

    Parameters
    ----------
    values : mapping of str to float
        Each statistic's value for the record (positive ratios, as the witness ratios and the low-order deviation).
    nulls : mapping of str to array_like
        Each statistic's values on healthy records that do not include the record.
    statistics : sequence of str
        The statistics to combine, each a key of both.

    Returns
    -------
    float
        The largest finite score [-]; NaN when none is finite (no statistic with 2 usable null values).

    Raises
    ------
    InputError
        If a statistic is missing from ``values`` or ``nulls``.

    Examples
    --------
    >>> combined_score({"a": 4.0, "b": 1.0}, {"a": [0.5, 1.0, 2.0], "b": [0.9, 1.0, 1.1]}, ("a", "b"))
    2.0
    """
    missing = [s for s in statistics if s not in values or s not in nulls]
    if missing or not statistics:
        raise InputError(
            f"combined_score: statistics {list(statistics)} need a value and a null each; missing {missing}"
        )
    scores = np.array([log_null_score(nulls[s], float(values[s])) for s in statistics])
    finite = scores[np.isfinite(scores)]
    return float(finite.max()) if finite.size else float("nan")


def combined_p_value(values: Mapping[str, float], nulls: Mapping[str, FloatArray], statistics: Sequence[str]) -> float:
    """The conformal p-value of :func:`combined_score`: the record scored against the null, and each null value
    against the other null values and the record.

    Scoring each null value against the others alone (leave one out) would not treat it as the record is treated:
    an outlying healthy value, set against a tight remainder, scores far higher than a record set against a null
    that holds that outlier, and its score would set the threshold. Here every one of the n + 1 values (the null's
    and the record's) is scored against the other n, so under exchangeability (the record healthy like the null)
    the record's rank is uniform and the p-value (1 + #{null scores >= the record's}) / (1 + n) raises false alarms
    at most at the PFA, as a single statistic's p-value does.

    Parameters
    ----------
    values, nulls, statistics
        As for :func:`combined_score`; every null of ``statistics`` has the same length n (one value per healthy
        segment).

    Returns
    -------
    float
        The p-value in (0, 1] [-]; 1 when the record's score is not finite.

    Raises
    ------
    InputError
        If a statistic is missing, or the nulls differ in length.

    Examples
    --------
    >>> nulls = {"a": [1.0, 1.1, 0.9, 1.05, 0.95], "b": [2.0, 2.2, 1.8, 2.1, 1.9]}
    >>> round(combined_p_value({"a": 5.0, "b": 2.0}, nulls, ("a", "b")), 6)
    0.166667
    """
    t = combined_score(values, nulls, statistics)
    arrays = {s: np.asarray(nulls[s], dtype=float).ravel() for s in statistics}
    sizes = {a.size for a in arrays.values()}
    if len(sizes) != 1:
        raise InputError(f"combined_p_value: the nulls of {list(statistics)} differ in length {sorted(sizes)}")
    n = sizes.pop()
    if not np.isfinite(t):
        return 1.0
    others = [
        combined_score(
            {s: arrays[s][i] for s in statistics},
            {s: np.append(np.delete(arrays[s], i), float(values[s])) for s in statistics},
            statistics,
        )
        for i in range(n)
    ]
    return float((1 + np.sum(np.asarray(others) >= t)) / (1 + n))


def _usable_logs(null: FloatArray) -> FloatArray:
    """The logs of a null's positive finite ratios."""
    v = np.asarray(null, dtype=float).ravel()
    return np.log(v[np.isfinite(v) & (v > 0)])


def log_null_rise(null: FloatArray, value: float) -> float:
    """How much a positive ratio rose over the healthy level of such ratios: ln(value) - median(ln null).

    Unlike :func:`log_null_score` it is not divided by the null's spread, so witnesses whose nulls differ in
    spread are compared by how much each rose: a tight null makes a small leak of another component's fault score
    high, not rise high.

    Parameters
    ----------
    null : array_like
        The ratio on healthy records [-]; only its positive finite values count.
    value : float
        The observed ratio [-].

    Returns
    -------
    float
        The log rise [-]; -inf for a value that is not positive and finite, or a null with no usable value.

    Examples
    --------
    >>> round(log_null_rise([0.5, 1.0, 2.0], 4.0), 6) == round(float(np.log(4.0)), 6)
    True
    """
    logs = _usable_logs(null)
    if not (np.isfinite(value) and value > 0) or logs.size < 1:
        return float("-inf")
    return float(np.log(value) - np.median(logs))


def detection_rate(healthy: FloatArray, faulty: FloatArray, *, pfa: float = 0.01) -> tuple[float, float]:
    """(detection rate, threshold) with the threshold set at ``pfa`` on the healthy population.

    Parameters
    ----------
    healthy, faulty : array_like
        The scores, as for :func:`auc`.
    pfa : float
        False-alarm probability [-] (default 0.01), as for :func:`threshold_at_pfa`.

    Returns
    -------
    rate : float
        Share of faulty scores strictly above the threshold [-].
    threshold : float
        :func:`threshold_at_pfa` of the healthy scores.

    Raises
    ------
    InputError
        As :func:`threshold_at_pfa`, or if the faulty scores are unusable.
    """
    t = threshold_at_pfa(healthy, pfa)
    return float(np.mean(_scores(faulty, "faulty") > t)), t


def monotonicity(severity: FloatArray, score: FloatArray) -> float:
    """Spearman rank correlation of a statistic with severity (1: strictly increasing).

    Parameters
    ----------
    severity : array_like
        Severity of each record [-].
    score : array_like
        The statistic of each record, same shape, at least 3 values.

    Returns
    -------
    float
        The correlation, in [-1, 1] [-]; NaN if either input is constant.

    Raises
    ------
    InputError
        If the shapes differ or there are fewer than 3 values.
    """
    s, v = np.asarray(severity, dtype=float), np.asarray(score, dtype=float)
    if s.shape != v.shape or s.size < 3:
        raise InputError(f"severity and score need the same shape with 3+ values, got {s.shape} and {v.shape}")
    import scipy.stats  # imported where used (docs/CONVENTIONS.md, Imports)

    return float(scipy.stats.spearmanr(s, v).statistic)


def confusion_matrix(truth: Sequence[str], predicted: Sequence[str], labels: Sequence[str]) -> np.ndarray:
    """Counts, rows = true label, columns = predicted label, in the order of ``labels``.

    Parameters
    ----------
    truth : sequence of str
        True label of each record.
    predicted : sequence of str
        Predicted label of each record, as many.
    labels : sequence of str
        Every label that may occur, in the order of the rows and columns.

    Returns
    -------
    ndarray of int, shape (len(labels), len(labels))
        Entry (i, j): records of true label i predicted as j.

    Raises
    ------
    InputError
        If ``truth`` and ``predicted`` differ in length, or hold a label not in ``labels``.
    """
    if len(truth) != len(predicted):
        raise InputError(f"{len(truth)} true labels but {len(predicted)} predictions")
    idx = {lab: i for i, lab in enumerate(labels)}
    bad = sorted({x for x in (*truth, *predicted) if x not in idx})
    if bad:
        raise InputError(f"labels {bad} are not among {list(labels)}")
    m = np.zeros((len(labels), len(labels)), dtype=int)
    for t, p in zip(truth, predicted, strict=True):
        m[idx[t], idx[p]] += 1
    return m

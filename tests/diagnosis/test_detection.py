"""crosscheck + analytic + badinput: AUC, bootstrap interval, threshold at a PFA, monotonicity, confusion."""

import numpy as np
import pytest
from scipy.stats import norm

from gearfault.core.errors import InputError
from gearfault.diagnosis.detection import (
    auc,
    auc_interval,
    combined_p_value,
    combined_score,
    confusion_matrix,
    detection_rate,
    monotonicity,
    pfa_rank,
    pfa_rank_size,
    roc_curve,
    threshold_at_pfa,
)


@pytest.mark.analytic
def test_auc_of_two_gaussians_is_phi_of_d_over_sqrt2():
    rng = np.random.default_rng(0)
    d = 1.0
    h, f = rng.standard_normal(4000), d + rng.standard_normal(4000)
    assert auc(h, f) == pytest.approx(norm.cdf(d / np.sqrt(2)), abs=0.01)  # 0.760
    assert auc(h, h) == pytest.approx(0.5)
    assert auc([0, 1], [2, 3]) == 1.0 and auc([2, 3], [0, 1]) == 0.0


@pytest.mark.crosscheck
def test_auc_equals_the_area_under_the_roc_curve():
    rng = np.random.default_rng(1)
    h, f = rng.standard_normal(300), 0.7 + rng.standard_normal(200)
    pfa, pd, _thr = roc_curve(h, f)
    assert np.trapezoid(pd, pfa) == pytest.approx(auc(h, f), abs=1e-12)


@pytest.mark.property
def test_bootstrap_interval_covers_and_is_reproducible():
    rng = np.random.default_rng(2)
    h, f = rng.standard_normal(40), 1.0 + rng.standard_normal(40)
    a = auc_interval(h, f, rng=np.random.default_rng(7), n_boot=2000)
    b = auc_interval(h, f, rng=np.random.default_rng(7), n_boot=2000)
    assert a == b
    assert a.low < a.auc < a.high and 0.05 < a.high - a.low < 0.4


@pytest.mark.analytic
def test_threshold_and_detection_rate():
    h = np.arange(100.0)  # 0..99
    assert threshold_at_pfa(h, 0.01) == 99.0
    rate, thr = detection_rate(h, [98.5, 99.5, 150.0, 10.0], pfa=0.01)
    assert thr == 99.0 and rate == 0.5
    with pytest.raises(InputError, match="pfa = 0.001 needs at least 999 healthy records; the population has 100"):
        threshold_at_pfa(h, 0.001)


@pytest.mark.analytic
@pytest.mark.parametrize("pfa", [0.5, 0.29, 0.2, 0.1, 0.05, 0.01, 0.003])
@pytest.mark.parametrize("rank", [1, 2, 3, 7])
def test_pfa_rank_size_is_the_fewest_values_that_reach_the_rank(pfa, rank):
    n = pfa_rank_size(pfa, rank)
    # by brute force: the first n whose threshold at pfa is the rank-th largest value or a lower one
    assert pfa_rank(n, pfa) >= rank and all(pfa_rank(m, pfa) < rank for m in range(n))
    # and the threshold-at-pfa rule agrees on the values 0..n-1: the rank-th largest is the threshold
    if n >= 2:
        assert threshold_at_pfa(np.arange(float(n)), pfa) <= n - rank


@pytest.mark.badinput
def test_pfa_rank_size_refuses_a_pfa_outside_the_unit_interval_and_a_rank_below_one():
    with pytest.raises(InputError, match="pfa"):
        pfa_rank_size(1.0, 2)
    with pytest.raises(InputError, match="rank"):
        pfa_rank_size(0.1, 0)


def test_monotonicity_and_confusion():
    assert monotonicity([0.1, 0.2, 0.5, 1.0], [1, 2, 3, 10]) == pytest.approx(1.0)
    assert monotonicity([0.1, 0.2, 0.5, 1.0], [4, 3, 2, 1]) == pytest.approx(-1.0)
    m = confusion_matrix(["planet", "sun", "planet"], ["planet", "ring", "none"], ["planet", "sun", "ring", "none"])
    assert m.tolist() == [[1, 0, 0, 1], [0, 0, 1, 0], [0, 0, 0, 0], [0, 0, 0, 0]]
    with pytest.raises(InputError, match="labels \\['gear'\\] are not among"):
        confusion_matrix(["gear"], ["planet"], ["planet"])


@pytest.mark.analytic
def test_combined_score_is_the_largest_log_score_of_its_statistics():
    """Hand values: a = 4 against [0.5, 1, 2] lies ln 4 / ln 2 = 2 null standard deviations out on the log scale, b =
    e^0.3 against logs (-0.1, 0, 0.1) lies 3 out; the larger decides, whatever the two statistics' own scales. A
    statistic with fewer than 2 usable null values drops out, and with none left the score is NaN."""
    nulls = {"a": [0.5, 1.0, 2.0], "b": np.exp([-0.1, 0.0, 0.1])}
    assert combined_score({"a": 4.0, "b": 1.0}, nulls, ("a", "b")) == pytest.approx(2.0, rel=1e-12)
    assert combined_score({"a": 4.0, "b": np.exp(0.3)}, nulls, ("a", "b")) == pytest.approx(3.0, rel=1e-12)
    assert combined_score({"a": 4.0, "b": 1e6}, {**nulls, "b": [1.0]}, ("a", "b")) == pytest.approx(2.0, rel=1e-12)
    assert np.isnan(combined_score({"a": 4.0}, {"a": [np.nan, 1.0]}, ("a",)))


@pytest.mark.badinput
def test_combined_score_names_a_missing_statistic():
    with pytest.raises(InputError, match=r"missing \['b'\]"):
        combined_score({"a": 1.0}, {"a": [1.0, 2.0]}, ("a", "b"))


@pytest.mark.analytic
def test_combined_p_value_is_conformal_and_an_outlying_null_segment_does_not_set_it():
    """Property: a healthy record drawn as the null's 10 values are (two statistics, one heavy-tailed) has a uniform
    rank among the 11 scores, so p <= 0.1 (the record's score above all 10) happens with probability 1/11.
    Analytic: with one outlying healthy value (1.5 among values near 1) a record at 1.6 is the most extreme of the
    11 and gets p = 1/11, while the null scored leave one out puts the outlier at 15 null standard deviations, far
    above the record's own score against the null that holds the outlier."""
    rng = np.random.default_rng(11)
    hits = 0
    trials = 1000
    for _ in range(trials):
        a = np.exp(rng.standard_t(3, 11) * 0.1)
        b = np.exp(rng.normal(0.0, 0.2, 11))
        hits += combined_p_value({"a": a[0], "b": b[0]}, {"a": a[1:], "b": b[1:]}, ("a", "b")) <= 0.1
    assert hits / trials == pytest.approx(1 / 11, abs=0.03)  # binomial sd 0.009
    a = np.array([1.0, 1.02, 0.98, 1.01, 0.99, 1.0, 1.03, 0.97, 1.0, 1.5])
    b = np.exp(np.linspace(-0.2, 0.2, 10))
    nulls = {"a": a, "b": b}
    assert combined_p_value({"a": 1.6, "b": 1.0}, nulls, ("a", "b")) == pytest.approx(1 / 11)
    loo = combined_score({"a": 1.5, "b": b[-1]}, {"a": a[:-1], "b": b[:-1]}, ("a", "b"))
    assert loo > 15 > combined_score({"a": 1.6, "b": 1.0}, nulls, ("a", "b"))

"""The detection study's pieces: design checks, the summary's measures against hand counts, and the chain
on single rig records (physics of the separated averages and the statistics)."""

import numpy as np
import pytest
import scipy.stats

from gearfault.core.errors import InputError
from gearfault.diagnosis.study import (
    STATISTICS,
    StudyDesign,
    average_record,
    healthy_reference,
    low_order_deviation,
    low_order_power,
    low_order_rise,
    low_order_spread,
    record_statistics,
)
from gearfault.diagnosis.summary import summarize_study
from gearfault.gears.examples import thesis_rig_gearset
from gearfault.rig import RigParameters, simulate_recording
from gearfault.signals import SynchronousAverage

SMALL = dict(severities=(0.6,), seeds_per_cell=3, n_healthy=10, pfa=0.1, snr_db=(20.0,), speed_fluctuation=(0.01,))


@pytest.mark.badinput
@pytest.mark.parametrize(
    ("kw", "match"),
    [
        ({"pfa": 0.01, "n_healthy": 50}, "needs at least 100 healthy records"),
        ({"severities": (0.6, 0.25)}, "increasing"),
        ({"locations": ("planet", "gear")}, "distinct values among"),
        ({"bandpass_high_hz": 9000.0}, "angle grid's"),
        ({"speed_fluctuation": (0.6,)}, r"\[0, 0.5\)"),
    ],
)
def test_bad_designs_are_refused(kw, match):
    with pytest.raises(InputError, match=match):
        StudyDesign(**{**SMALL, **kw})


def test_record_seeds_are_distinct_and_independent_of_the_split():
    d = StudyDesign(**SMALL)
    a = np.random.default_rng(d.record_seed(0, "planet", 0, 2)).standard_normal(3)
    b = np.random.default_rng(d.record_seed(0, "planet", 0, 2)).standard_normal(3)
    c = np.random.default_rng(d.record_seed(0, "sun", 0, 2)).standard_normal(3)
    np.testing.assert_array_equal(a, b)
    assert not np.allclose(a, c)
    assert d.n_records == 4 + 10 + 3 * 1 * 3  # four reference records per cell


def _table(rng, shift):
    """10 healthy N(0,1) records and 3 x 3 faulty N(shift,1) records per location, one cell."""
    group = ["healthy"] * 10 + ["planet"] * 3 + ["sun"] * 3 + ["ring"] * 3
    sev = [0.0] * 10 + [0.6] * 9
    x = np.r_[rng.standard_normal(10), shift + rng.standard_normal(9)]
    return group, np.array(sev), x


def test_summary_measures_against_hand_counts():
    """analytic: the AUC is the Mann-Whitney U share, the detection rate counts records above the healthy
    threshold at PFA 0.1 (the k-th largest of 10, k = floor(0.1 * 11) = 1), undetected records are localised to
    none, and accuracy counts them wrong."""
    rng = np.random.default_rng(3)
    group, sev, x = _table(rng, 1.5)
    localized = ["planet"] * 10 + ["planet", "planet", "ring"] + ["sun"] * 3 + ["ring"] * 3
    stats = {name: x for name in STATISTICS}
    stats["rms"] = -x  # an indicator that falls with the fault
    d = StudyDesign(**SMALL, n_bootstrap=200)
    s = summarize_study(
        stats, group=group, severity=sev, cell=[0] * 19, localized=localized, design=d, rng=np.random.default_rng(0)
    )
    h = x[:10]
    thr = np.sort(h)[-1]  # k = 1: the largest healthy value
    for li, loc in enumerate(("planet", "sun", "ring")):
        f = x[10 + 3 * li : 13 + 3 * li]
        u = scipy.stats.mannwhitneyu(f, h).statistic / 30
        assert s.auc[0, 0, li, 0] == pytest.approx(u)
        assert s.auc_low[0, 0, li, 0] <= s.auc[0, 0, li, 0] <= s.auc_high[0, 0, li, 0]
        assert s.detection_rate[0, 0, li, 0] == pytest.approx(np.mean(f > thr))
        det = f > thr
        right = np.array(localized[10 + 3 * li : 13 + 3 * li]) == loc
        assert s.accuracy[0, li] == pytest.approx(np.mean(det & right))
    ri = STATISTICS.index("rms")
    assert s.auc[ri, 0, 0, 0] == pytest.approx(1 - s.auc[0, 0, 0, 0])
    assert s.threshold[0, 0] == thr and s.false_alarm_rate[0, 0] == pytest.approx(0.0)
    # the healthy population sits in the none row; rows add up to the records
    assert s.confusion[0].sum() == 19 and s.confusion[0][3].sum() == 10
    assert set(s.goals) >= {"auc_fstar_distance_peak_from_moderate_met", "accuracy_from_severe_met"}


@pytest.mark.badinput
def test_summary_refuses_mismatched_tables():
    group, sev, x = _table(np.random.default_rng(0), 1.0)
    d = StudyDesign(**SMALL)
    with pytest.raises(InputError, match="detector"):
        summarize_study(
            {"rms": x},
            group=group,
            severity=sev,
            cell=[0] * 19,
            localized=["none"] * 19,
            design=d,
            rng=np.random.default_rng(0),
        )
    with pytest.raises(InputError, match="shape"):
        summarize_study(
            {"fstar_distance_peak": x},
            group=group,
            severity=sev[:-1],
            cell=[0] * 19,
            localized=["none"] * 19,
            design=d,
            rng=np.random.default_rng(0),
        )


@pytest.fixture(scope="module")
def chain():
    g = thesis_rig_gearset()
    d = StudyDesign(**SMALL)
    params = RigParameters(fs_hz=d.fs_hz, snr_db=20.0, mesh_phases_rad=(0.3, 1.1, 2.0))

    def averaged(condition, severity, seed):
        rec = simulate_recording(
            condition=condition,
            severity=severity,
            duration_s=d.duration_s,
            rng=np.random.default_rng(seed),
            gearset=g,
            params=params,
        )
        return average_record(
            rec, gearset=g, design=d, sensor_angle_rad=rec.metadata["planet0_sensor_carrier_angle_rad"]
        )

    ref = healthy_reference(averaged("healthy", 0.0, 1), gearset=g, design=d)
    return g, d, ref, averaged


@pytest.mark.parametrize(
    ("condition", "location"), [("severe_pitting", "planet"), ("sun_fault", "sun"), ("ring_fault", "ring")]
)
def test_each_location_stands_out_in_its_own_average(chain, condition, location):
    """Physics of the separated averages: at severity 0.6 the faulty component's witness is the largest,
    by more than 1.5x (a ring fault also lifts the sun average: 132x against 62x), and the FS-TAR statistics are far above a healthy record's."""
    g, d, ref, averaged = chain
    healthy = record_statistics(averaged("healthy", 0.0, 2), ref, gearset=g, design=d)
    faulty = record_statistics(averaged(condition, 0.6, 3), ref, gearset=g, design=d)
    assert faulty.localized == location
    w = faulty.witnesses
    assert w[location] > 1.5 * max(v for k, v in w.items() if k != location)
    # the witnesses' detection statistic is the largest ratio: the faulty component's, far above a healthy record's
    assert faulty.statistics["witness_peak"] == w[location]
    assert healthy.statistics["witness_peak"] == max(healthy.witnesses.values()) < 2.0 < w[location]
    assert healthy.statistics["fstar_variance_ratio"] == pytest.approx(1.0, abs=0.03)
    assert faulty.statistics["fstar_variance_ratio"] > 1.1
    assert faulty.statistics["fstar_distance_peak"] > 3 * healthy.statistics["fstar_distance_peak"]
    assert max(healthy.witnesses.values()) < 2.5


def test_witnesses_localise_against_the_cells_healthy_null_not_a_fixed_ratio():
    """analytic: a record is placed by its witnesses when its furthest beyond its healthy null (log scale, in null
    standard deviations) lies further than the healthy records' furthest reach at the PFA, on the one of those beyond
    it that rose most over its healthy median. A sun witness of 1.6 against a null of 0.95-1.05
    decides (below the fixed 2x rule); a planet rise of 3.4 beside a sun witness of 980 does not; a record whose
    witnesses all stay inside keeps the chain's answer, and so does every record of a cell whose null is too small
    for the PFA or lacks a witness."""
    from gearfault.diagnosis.detection import log_null_score
    from gearfault.diagnosis.summary import calibrated_locations

    rng = np.random.default_rng(5)
    group = ["healthy"] * 10 + ["sun", "sun", "planet", "planet", "ring", "ring"]
    w = {
        "planet": np.r_[rng.uniform(0.9, 1.4, 10), 1.2, 3.4, 2.6, 3.0, 1.1, 1.2],
        "sun": np.r_[rng.uniform(0.95, 1.05, 10), 1.6, 980.0, 1.02, 1.0, 1.0, 1.01],
        "ring": np.r_[rng.uniform(0.95, 1.05, 10), 1.0, 1.5, 1.0, 1.01, 1.01, 1.3],
    }
    # the chain's answers: the first ring record's is wrong, and its witnesses all lie inside the healthy ones
    chain = ["ring"] * 14 + ["planet", "ring"]
    got = calibrated_locations(chain, w, group=group, cell=[0] * 16, n_cells=1, pfa=0.1)
    assert got[10:].tolist() == ["sun", "sun", "planet", "planet", "planet", "ring"]
    # a tight null does not let a leak win: a planet fault raising its planet 181x and the one-revolution TSA 5.4x
    # (the analytic rig at severity 1.2, 20 dB, 5 %) lies further beyond the ring's null in its spread, but rose less
    leak = {k: np.r_[v[:10], {"planet": 181.0, "sun": 1.9, "ring": 5.4}[k]] for k, v in w.items()}
    assert log_null_score(leak["ring"][:10], 5.4) > log_null_score(leak["planet"][:10], 181.0)
    one = calibrated_locations(["ring"] * 11, leak, group=[*group[:10], "planet"], cell=[0] * 11, n_cells=1, pfa=0.1)
    assert one[-1] == "planet"
    # at PFA 0.1 the threshold is the largest of the 10 healthy records' furthest witnesses: none lies beyond it
    assert got[:10].tolist() == chain[:10]
    # a PFA the 10 healthy records cannot set, or a witness with one usable healthy value, leaves the chain's answers
    assert calibrated_locations(chain, w, group=group, cell=[0] * 16, n_cells=1, pfa=0.05).tolist() == chain
    gap = {**w, "ring": np.r_[np.full(9, np.nan), w["ring"][9:]]}
    assert calibrated_locations(chain, gap, group=group, cell=[0] * 16, n_cells=1, pfa=0.1).tolist() == chain
    # the summary's accuracy counts the calibrated locations, which it also returns per record
    stats = {name: np.r_[np.zeros(10), np.ones(6)] + np.linspace(0, 0.01, 16) for name in STATISTICS}
    d = StudyDesign(**{**SMALL, "seeds_per_cell": 2}, n_bootstrap=50)
    sev = np.r_[np.zeros(10), np.full(6, 0.6)]
    kw = dict(group=group, severity=sev, cell=[0] * 16, localized=chain, design=d)
    plain = summarize_study(stats, **kw, rng=np.random.default_rng(0))
    calibrated = summarize_study(stats, **kw, witnesses=w, rng=np.random.default_rng(0))
    assert plain.accuracy[0].tolist() == [0.0, 0.0, 0.5]  # the chain said "ring" for all but one ring record
    assert calibrated.accuracy[0].tolist() == [1.0, 1.0, 0.5]
    assert calibrated.located.tolist() == got.tolist() and plain.located.tolist() == chain


@pytest.mark.badinput
@pytest.mark.parametrize(
    ("kw", "match"),
    [
        ({"localized": ["ring"] * 3}, "localized has shape"),
        ({"witnesses": {"gear": np.ones(4)}}, "named after a location"),
        ({"cell": [0, 0, 1, 0]}, r"must lie in \[0, 1\)"),
        ({"pfa": 1.5}, "must be in"),
        ({"witnesses": {"sun": np.ones(4), "ring": np.ones(3)}}, r"witness 'ring' has shape \(3,\)"),
        ({"witnesses": {"sun": np.ones(5)}}, r"witness 'sun' has shape \(5,\)"),
    ],
)
def test_calibrated_locations_refuses_inconsistent_tables(kw, match):
    from gearfault.diagnosis.summary import calibrated_locations

    args = dict(
        localized=["ring"] * 4, witnesses={"sun": np.ones(4)}, group=["healthy"] * 4, cell=[0] * 4, n_cells=1, pfa=0.5
    )
    args.update(kw)
    with pytest.raises(InputError, match=match):
        calibrated_locations(args.pop("localized"), args.pop("witnesses"), **args)


def test_witness_peak_is_the_largest_finite_ratio():
    """analytic: NaN ratios (a reference without the witnesses' energies) are skipped; none finite gives NaN."""
    from gearfault.diagnosis.study import witness_peak

    assert witness_peak({"planet": 1.2, "sun": 0.9, "ring": 3.5}) == 3.5
    assert witness_peak({"planet": float("nan"), "sun": 0.9, "ring": 0.8}) == 0.9
    assert np.isnan(witness_peak({"planet": float("nan"), "sun": float("nan")}))


def test_low_order_power_is_the_dft_power_below_the_first_mesh_sidebands():
    """analytic: a cosine of amplitude A at carrier order 9 in a 24-revolution average has power (A/2)^2 on line
    9 x 24 and none elsewhere; order 80 lies above the band, which ends below Z_r - N_p = 70 (line 24 x 70 - 1)."""
    g = thesis_rig_gearset()
    k, spr = 24, 256
    ang = np.arange(k * spr) / spr
    x = 0.3 * np.cos(2 * np.pi * 9 * ang + 0.4) + 0.1 * np.cos(2 * np.pi * 80 * ang) + 5.0
    p = low_order_power(SynchronousAverage(x, ang, 1, spr, k), g)
    assert p.size == k * (g.n_teeth_ring - g.n_planets) - 1 == 1679
    assert p[9 * k - 1] == pytest.approx(0.15**2, rel=1e-12)
    assert np.delete(p, 9 * k - 1).max() < 1e-25


def test_low_order_rise_against_hand_values():
    """analytic: the reference itself rises by 0; one line raised by 3 local levels adds 3 / J; the local level is
    the reference averaged over one carrier order (25 lines for K = 24), so a line where the reference is twice as
    high locally rises half as much."""
    j = 1679
    r = np.ones(j)
    assert low_order_rise(r, r, revs=24) == 0.0
    p = r.copy()
    p[100] += 3.0
    assert low_order_rise(p, r, revs=24) == pytest.approx(3.0 / j, rel=1e-12)
    r2 = r.copy()
    r2[88:113] = 2.0  # the 25 lines around line 100 twice as high
    p2 = r2.copy()
    p2[100] += 3.0
    assert low_order_rise(p2, r2, revs=24) == pytest.approx(1.5 / j, rel=1e-12)


@pytest.mark.badinput
def test_low_order_rise_refuses_averages_of_other_lengths():
    with pytest.raises(InputError, match="same revolutions, with the same gear set"):
        low_order_rise(np.ones(1679), np.ones(69), revs=24)


def test_low_order_spread_and_deviation_against_hand_values():
    """analytic: segments scattering by +-1 local level at every line have spread 1 (their mean square, with one
    more segment's worth at the neighbours' level); a line where they scatter by 3 gets (n 9 + V) / (n + 1) with V
    the median mean square over the 49 lines about it (1: one line of 49 is 9), and so do not its neighbours; a
    record one line off by D where the spread is s deviates by (D / s)^2 / J, and the reference itself by 0."""
    j, n = 1679, 4
    r = np.ones(j)
    signs = np.array([1.0, -1.0, 1.0, -1.0])[:, None]
    segs = r + signs * np.ones(j)
    assert np.allclose(low_order_spread(segs, r, revs=24), 1.0, rtol=1e-12)
    segs[:, 500] = 1.0 + 3.0 * signs[:, 0]
    s = low_order_spread(segs, r, revs=24)
    assert s[500] == pytest.approx(np.sqrt((n * 9.0 + 1.0) / (n + 1)), rel=1e-12)
    assert s[520] == pytest.approx(1.0, rel=1e-12)  # line 500 is within its 49 lines, and the median ignores it
    assert low_order_deviation(r, r, s, revs=24) == 0.0
    p = r.copy()
    p[500] += 2.0
    assert low_order_deviation(p, r, s, revs=24) == pytest.approx((2.0 / s[500]) ** 2 / j, rel=1e-12)


def test_a_healthy_record_deviates_by_about_one_spread_squared():
    """Property: records whose lines scatter about the reference as the healthy segments do (exponential power
    about a line-dependent mean, as noise lines of a TSA spectrum) deviate by about 1 on average, where the mean
    rise would stay at 0 for any scale; lines that wander ten times as much in every segment do not raise it."""
    rng = np.random.default_rng(5)
    j = 1679
    mean = np.exp(rng.normal(0.0, 1.0, j))
    mean[::7] *= 10.0  # lines of steady deterministic content
    wander = np.ones(j)
    wander[300:340] = 10.0  # lines that wander in every healthy record
    draw = lambda m: mean * (1 + wander * (rng.exponential(1.0, (m, j)) - 1) / 10)  # noqa: E731
    ref = draw(3).mean(axis=0)
    spread = low_order_spread(draw(40), ref, revs=24)
    dev = np.array([low_order_deviation(p, ref, spread, revs=24) for p in draw(50)])
    assert np.mean(dev) == pytest.approx(1.0, abs=0.15)
    faulty = draw(1)[0]
    faulty[9 * 24 - 1 :: 3 * 24][:11] += 5 * mean[9 * 24 - 1 :: 3 * 24][:11]  # planet-pass multiples 9, 12 ... 39
    assert low_order_deviation(faulty, ref, spread, revs=24) > np.max(dev) + 1.0


@pytest.mark.badinput
def test_low_order_deviation_refuses_a_spread_of_another_length():
    with pytest.raises(InputError, match="same averaging and gear set"):
        low_order_deviation(np.ones(1679), np.ones(1679), np.ones(69), revs=24)
    with pytest.raises(InputError, match="same revolutions, with the same gear set"):
        low_order_spread(np.ones((3, 1679)), np.ones(69), revs=24)


def test_low_order_rise_sees_planet_pass_lines_that_a_healthy_record_does_not_have(chain):
    """Physics: a healthy record's rise over the reference stays near 0; the same record with lines at the
    planet-pass multiples 9, 12 ... 39 (where the dynamic rig's ring fault puts its lines), each of 0.5 % of the TSA's
    RMS, rises far beyond it (healthy records of this chain: 0.02 to 0.05; these lines: 1.75), while its witness peak
    does not move."""
    import dataclasses

    g, d, ref, averaged = chain
    a = averaged("healthy", 0.0, 2)
    long = a.long
    ang = long.angle_rev
    lines = sum(np.cos(2 * np.pi * q * ang + q) for q in range(9, 40, 3))
    lines *= 0.005 * np.std(long.average) / np.std(lines) * np.sqrt(11)
    moved = dataclasses.replace(a, long=dataclasses.replace(long, average=long.average + lines))
    h = record_statistics(a, ref, gearset=g, design=d).statistics
    f = record_statistics(moved, ref, gearset=g, design=d).statistics
    assert abs(h["low_order_rise"]) < 0.2
    assert f["low_order_rise"] > h["low_order_rise"] + 1.0
    assert f["witness_peak"] == h["witness_peak"]

"""analytic + badinput: localisation from the rate of the distance peaks and the long record."""

import numpy as np
import pytest

from gearfault.core.errors import InputError
from gearfault.diagnosis import contact_rates, localize

GEAR = dict(n_teeth_sun=23, n_teeth_planet=24, n_teeth_ring=73, n_planets=3)


def _peaks(times_rev, revs, n=4096, width=0.004, heights=None):
    tau = np.linspace(0, revs, n * int(np.ceil(revs)), endpoint=False)
    d = np.full(tau.size, 0.1)
    for i, t in enumerate(times_rev):
        h = 1.0 if heights is None else heights[i]
        d += h * np.exp(-0.5 * ((tau - t) / width) ** 2)
    return d


def _train(rate, revs, phase=0.1):
    return np.arange(phase, revs, 1 / rate)


def test_contact_rates_of_the_thesis_rig():
    r = contact_rates(**GEAR)
    assert r["planet"] == pytest.approx((73 / 24, 73 / 12))
    assert r["sun"] == pytest.approx((3 * 73 / 23,))
    assert r["ring"] == (3.0,)


def test_sun_fault_is_told_by_its_rate_alone():
    loc = localize(_peaks(_train(3 * 73 / 23, 1), 1), **GEAR)
    assert loc.component == "sun" and loc.confidence > 0.5
    assert loc.peak_rate_per_rev == pytest.approx(9.52, abs=0.3)


def test_planet_and_ring_need_the_long_record():
    zr_zp = 73 / 24
    ring_side = _train(zr_zp, 24)
    sun_side = ring_side + 0.5 / zr_zp  # half a planet revolution later, weaker
    times = np.sort(np.r_[ring_side, sun_side])
    heights = np.where(np.isin(times, ring_side), 1.0, 0.3)
    planet_long = _peaks(times, 24, n=1024, heights=heights)
    ring_long = _peaks(_train(3.0, 24), 24, n=1024)
    one_rev = planet_long[:1024]
    alone = localize(one_rev, **GEAR)
    assert alone.component in ("planet", "ring") and "not separable" in alone.decided_by
    p = localize(one_rev, long_distance=planet_long, long_revolutions=24, **GEAR)
    r = localize(ring_long[:1024], long_distance=ring_long, long_revolutions=24, **GEAR)
    assert p.component == "planet" and "24-revolution distance" in p.decided_by
    assert r.component == "ring"
    assert p.evidence["planet"]["long_record_share"] > p.evidence["planet"].get("long_record_share", 0) * 0.99


def test_flat_distance_is_no_fault():
    rng = np.random.default_rng(0)
    loc = localize(1.0 + 0.01 * rng.standard_normal(2048), **GEAR)
    assert loc.component == "none"


@pytest.mark.badinput
def test_too_short_distance():
    with pytest.raises(InputError, match="need 16"):
        localize(np.ones(5), **GEAR)


def test_witnesses_decide_where_the_rate_cannot():
    """Within one revolution planet and ring share a rate; the separated average that rose most over its healthy one
    decides, and the decision names it (each fault's own witness in the analytic rig's detection study at severity
    0.6: planet 9.9x for a planet fault, sun 44x for a sun fault, ring 23x for a ring fault)."""
    zr_zp = 73 / 24
    one_rev = _peaks(_train(zr_zp, 1), 1)
    p = localize(one_rev, witnesses={"planet": 9.9, "sun": 1.0, "ring": 1.1}, **GEAR)
    assert p.component == "planet" and p.decided_by.startswith("planet separation")
    r = localize(one_rev, witnesses={"planet": 1.1, "sun": 11.8, "ring": 23.7}, **GEAR)
    assert r.component == "ring" and r.decided_by.startswith("one-revolution TSA")
    assert "points at" in r.decided_by or "agrees" in r.decided_by
    s = localize(one_rev, witnesses={"planet": 1.3, "sun": 53.0, "ring": 1.8}, **GEAR)
    assert s.component == "sun" and "points at planet" in s.decided_by
    # confidence grows with the witness's margin over the runner-up
    assert s.confidence > r.confidence
    # a missing planet tooth on the analytic rig raises every average, its own planet's most (the DAG's values)
    m = localize(one_rev, witnesses={"planet": 3303.0, "sun": 10.1, "ring": 3.7}, **GEAR)
    assert m.component == "planet" and m.decided_by.startswith("planet separation")
    weak = localize(one_rev, witnesses={"planet": 1.2, "sun": 1.3, "ring": 1.1}, **GEAR)
    assert "no separated average stands out" in weak.decided_by


def test_a_strong_sun_or_ring_fault_that_also_raises_the_planets_is_not_called_planet():
    """A sun or ring fault of severity 1.2 on the analytic rig raises the planet-separated averages 3.4 and 3.6 times
    (past WITNESS_RATIO), its own 980 and 510 times: the witness that rose most decides, none goes first."""
    one_rev = _peaks(_train(73 / 24, 1), 1)
    assert localize(one_rev, witnesses={"planet": 3.4, "sun": 980.0, "ring": 1.5}, **GEAR).component == "sun"
    assert localize(one_rev, witnesses={"planet": 3.6, "sun": 1.9, "ring": 510.0}, **GEAR).component == "ring"


def test_sideband_vote_for_the_sun_without_witnesses():
    one_rev = _peaks(_train(73 / 24, 1), 1)
    loc = localize(one_rev, sideband_sun_excess_db=6.0, **GEAR)
    assert loc.component == "sun" and "sun-order sidebands rose" in loc.decided_by
    assert loc.evidence["sun"]["sideband_sun_excess_db"] == 6.0
    assert localize(one_rev, sideband_sun_excess_db=0.5, **GEAR).component != "sun"


def test_calibrated_detection_overrides_the_peak_rule():
    one_rev = _peaks(_train(3 * 73 / 23, 1), 1)
    assert localize(one_rev, detected=False, **GEAR).component == "none"
    rng = np.random.default_rng(1)
    flat = 1.0 + 0.01 * rng.standard_normal(2048)
    assert localize(flat, detected=True, **GEAR).component != "none"


def test_a_long_distance_alone_is_read_at_its_own_length():
    ring_long = _peaks(_train(3.0, 24), 24, n=1024)
    planet_long = _peaks(_train(73 / 24, 24), 24, n=1024)
    assert localize(ring_long, revolutions=24, **GEAR).component == "ring"
    assert localize(planet_long, revolutions=24, **GEAR).component == "planet"


def test_the_planet_witness_is_each_planets_rise_over_its_own_healthy_energy():
    """analytic: a fault the structure carries to the sensor whichever planet is near raises every planet's separated
    average alike (the dynamic rig: 2.6-3.7 times at severity 1); the witness is that rise, not 1. A static load-share
    difference between planets, which the reference has too, cancels; one planet raised alone gives its rise."""
    from gearfault.diagnosis import WitnessEnergies

    ref = WitnessEnergies(np.array([250.0, 230.0, 280.0]), 1.3, 2.6)
    every = WitnessEnergies(ref.planet_residual_energy * 2.6, 1.3, 2.6).ratios(ref)
    assert every == pytest.approx({"planet": 2.6, "sun": 1.0, "ring": 1.0})
    assert WitnessEnergies(ref.planet_residual_energy.copy(), 1.3, 2.6).ratios(ref)["planet"] == pytest.approx(1.0)
    one = WitnessEnergies(ref.planet_residual_energy * np.array([1.0, 9.9, 1.0]), 1.3, 2.6).ratios(ref)
    assert one["planet"] == pytest.approx(9.9)
    # without the reference's planet energies the rise is undefined, as the sun's and ring's are without theirs
    flat = WitnessEnergies(np.zeros(3), 0.0, 2.6)
    undefined = WitnessEnergies(np.array([1.0, 4.0, 1.0]), 1.3, 2.6).ratios(flat)
    assert np.isnan(undefined["planet"]) and np.isnan(undefined["sun"]) and undefined["ring"] == 1.0

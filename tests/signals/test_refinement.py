"""crosscheck + property: the angle refined from a gear-mesh line keeps carrier order 1000 through the TSA.

The record is written here, independently of the project's rigs: a 23/24/73 planetary gearbox seen from the
ring, three sequentially phased planets (mesh phases 0, 1/3, 2/3 of a tooth) each transmitted through a
Hann-squared window as it passes the sensor (5 % floor far from it), three mesh harmonics, white noise at
20 dB, and a weak carrier order 1000 (6 kHz at 6 Hz) whose amplitude after the TSA is the measure. The
carrier speed fluctuates sinusoidally at 2 Hz. Targets: with one tacho pulse per carrier revolution at +-3 %,
order 1000 keeps at least 0.95 of its amplitude (0.07-0.08 with the tacho alone); with no tacho at all at
+-1 %, at least 0.9.
"""

from __future__ import annotations

import numpy as np
import pytest

from gearfault.core.errors import InputError
from gearfault.signals import SpeedReference, synchronous_average
from gearfault.signals.refinement import refine_speed

FS, FC, FFL, ZR, N, TONE = 51200.0, 6.0, 2.0, 73, 3, 0.05


def _record(fluctuation: float, seed: int, duration_s: float = 8.0):
    rng = np.random.default_rng(seed)
    t = np.arange(int(FS * duration_s)) / FS
    theta = FC * (t + fluctuation * (1 - np.cos(2 * np.pi * FFL * t)) / (2 * np.pi * FFL))  # carrier [rev]

    def window(u):
        u = np.mod(u + 0.5, 1.0) - 0.5
        return 0.05 + 0.95 * np.where(np.abs(u) < 1 / N, np.cos(np.pi * u * N / 2) ** 2, 0.0)

    x = np.zeros_like(t)
    for k, amplitude in zip((1, 2, 3), (5.0, 2.0, 1.0), strict=True):
        phase = rng.uniform(0, 2 * np.pi)
        for n in range(N):
            x += amplitude * window(theta + n / N) * np.cos(2 * np.pi * k * ZR * (theta + n / N) + phase)
    x += rng.standard_normal(t.size) * np.std(x) * 10 ** (-20 / 20)
    x += TONE * np.cos(2 * np.pi * 1000 * theta)
    pulses = np.interp(np.arange(int(theta[-1]) + 1), theta, t)  # one per carrier revolution, at theta = 0, 1, ...
    return t, theta, x, pulses


def _kept_at_order_1000(x: np.ndarray, speed: SpeedReference) -> float:
    avg = synchronous_average(x, fs_hz=FS, speed=speed, samples_per_rev=8192).average
    return float(2 * abs(np.fft.rfft(avg)[1000]) / avg.size / TONE)


CANDIDATES = list(range(ZR - N, ZR + N + 1))  # the mesh order and its planet-pass neighbours


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_one_pulse_per_revolution_at_3_percent_keeps_order_1000(seed):
    _t, _theta, x, pulses = _record(0.03, seed)
    tacho = SpeedReference.from_pulses(pulses, shaft="carrier")
    assert _kept_at_order_1000(x, tacho) < 0.15  # what the tacho alone gives
    refined = refine_speed(x, fs_hz=FS, speed=tacho, orders=CANDIDATES, spacing_orders=N)
    assert _kept_at_order_1000(x, refined.speed) >= 0.95
    assert refined.tracked_order in (72.0, 75.0)  # a multiple of N: where sequential phasing puts the line
    assert refined.speed.origin == "refined tacho" and refined.speed.kind == "angle"
    assert refined.corrections_rev[-1] < 0.1 * refined.corrections_rev[0]  # the passes converge


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_no_tacho_at_1_percent_keeps_order_1000(seed):
    _t, _theta, x, _pulses = _record(0.01, seed)
    nominal = SpeedReference.from_nominal_speed(FC, shaft="carrier")
    assert _kept_at_order_1000(x, nominal) < 0.15
    refined = refine_speed(x, fs_hz=FS, speed=nominal, orders=CANDIDATES, spacing_orders=N)
    assert _kept_at_order_1000(x, refined.speed) >= 0.9
    assert refined.speed.origin == "vibration"


def test_the_refined_angle_keeps_the_tachos_origin():
    """Revolution 0 stays at the first pulse (to well under a tooth), so planet separation keeps its sensor angle."""
    t, theta, x, pulses = _record(0.03, 4)
    sp = refine_speed(
        x, fs_hz=FS, speed=SpeedReference.from_pulses(pulses, shaft="carrier"), orders=CANDIDATES, spacing_orders=N
    ).speed
    error = np.interp(sp.angle_time_s, t, theta) - (sp.angle_rev - sp.angle_rev[0])
    assert abs(float(np.median(error))) < 0.02 / ZR  # 2 % of a ring tooth
    assert float(np.percentile(np.abs(error), 90)) < 2e-4  # rev


def test_a_wrong_nominal_speed_is_refined_too():
    """A nominal speed 0.2 % off drifts by 0.1 rev over the record; the line's phase takes the drift out."""
    _t, _theta, x, _pulses = _record(0.01, 5)
    off = SpeedReference.from_nominal_speed(FC * 1.002, shaft="carrier")
    assert _kept_at_order_1000(x, off) < 0.05
    refined = refine_speed(x, fs_hz=FS, speed=off, orders=CANDIDATES, spacing_orders=N)
    assert _kept_at_order_1000(x, refined.speed) >= 0.9


@pytest.mark.badinput
@pytest.mark.parametrize(
    ("kw", "match"),
    [
        ({"orders": []}, r"orders = \[\]: give the orders of one or more lines"),
        ({"orders": [2.0]}, r"each above spacing_orders = 3"),
        ({"spacing_orders": 0.0}, r"spacing_orders"),
        ({"n_passes": 0}, r"n_passes"),
    ],
)
def test_bad_settings_are_refused_by_name(kw, match):
    _t, _theta, x, pulses = _record(0.01, 6, duration_s=1.0)
    args = {
        "fs_hz": FS,
        "speed": SpeedReference.from_pulses(pulses, shaft="carrier"),
        "orders": CANDIDATES,
        "spacing_orders": N,
    } | kw
    with pytest.raises(InputError, match=match):
        refine_speed(x, **args)


def test_the_refined_angle_gathers_the_smeared_line():
    _t, _theta, x, pulses = _record(0.03, 7)
    refined = refine_speed(
        x, fs_hz=FS, speed=SpeedReference.from_pulses(pulses, shaft="carrier"), orders=CANDIDATES, spacing_orders=N
    )
    assert refined.improved and refined.line_share < 0.9 < 0.99 < refined.line_share_refined


def test_a_line_that_cannot_be_followed_leaves_the_seed_and_says_so():
    """At +-3 % without a tacho the first pass cannot hold the line (its phase swings by 6.5 rad at order 72); every
    candidate then changes the mean speed, and the seed is returned as it was."""
    _t, _theta, x, _pulses = _record(0.03, 7)
    nominal = SpeedReference.from_nominal_speed(FC, shaft="carrier")
    refined = refine_speed(x, fs_hz=FS, speed=nominal, orders=CANDIDATES, spacing_orders=N)
    assert not refined.followed and not refined.improved
    assert refined.speed is nominal

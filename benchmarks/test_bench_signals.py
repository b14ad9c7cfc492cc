"""benchmark: angle-domain TSA of one 8.2 s rig recording (420 k samples at 51.2 kHz, 49 carrier revolutions).

- ``test_tsa[linear|cubic|bandlimited]``: the hunting-period TSA (24 revolutions x 8192 samples) for each
  interpolation; the bandlimited test stores its time ratio to cubic, measured in the same run.
- ``test_planet_separation``: McFadden planet and sun averages (64 samples per tooth).

`make test` runs each body once without timing, as a correctness check.
"""

from __future__ import annotations

import time

import numpy as np
import pytest

from gearfault.rig import simulate_recording
from gearfault.signals import planet_separation, synchronous_average

PPR = 96 / 23  # sun tacho pulses per carrier revolution


@pytest.fixture(scope="module")
def rec():
    return simulate_recording(condition="severe_pitting", duration_s=8.2, rng=np.random.default_rng(0))


def _tsa(rec, method):
    return synchronous_average(
        rec.signal,
        fs_hz=rec.fs_hz,
        pulse_times_s=rec.pulse_times_s,
        pulses_per_rev=PPR,
        samples_per_rev=8192,
        revs_per_average=24,
        interpolation=method,
    )


@pytest.mark.parametrize("method", ["linear", "cubic", "bandlimited"])
def test_tsa(benchmark, rec, method):
    ratio = None
    if method == "bandlimited":
        t = time.perf_counter()
        _tsa(rec, "cubic")
        t_cubic = time.perf_counter() - t
    r = benchmark.pedantic(_tsa, args=(rec, method), rounds=3)
    assert r.n_averages == 2
    if method == "bandlimited" and benchmark.stats:
        ratio = benchmark.stats.stats.mean / t_cubic
        benchmark.extra_info.update(bandlimited_over_cubic=ratio)


def test_planet_separation(benchmark, rec):
    sep = benchmark.pedantic(
        planet_separation,
        args=(rec.signal,),
        kwargs=dict(
            fs_hz=rec.fs_hz,
            n_teeth_sun=23,
            n_teeth_planet=24,
            n_teeth_ring=73,
            planet_angles_rad=[0.0, 2 * np.pi / 3, 4 * np.pi / 3],
            pulse_times_s=rec.pulse_times_s,
            pulses_per_rev=PPR,
            samples_per_tooth=64,
        ),
        rounds=3,
    )
    assert sep.planets.shape == (3, 24 * 64)

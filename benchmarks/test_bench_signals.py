"""benchmark: angle-domain TSA of one 8.2 s rig recording (420 k samples at 51.2 kHz, 49 carrier revolutions).

- ``test_tsa[linear|cubic|bandlimited]``: the hunting-period TSA (24 revolutions x 8192 samples) for each
  interpolation; the bandlimited test stores its time ratio to cubic, measured in the same run.
- ``test_tsa_spline_loop``: the same cubic TSA the way a per-revolution script does it: one
  ``scipy.interpolate.CubicSpline`` per revolution over that revolution's samples (64-sample margins),
  checked equal to the fast TSA; stores its time ratio to the fast cubic TSA, measured in the same run.
- ``test_planet_separation``: McFadden planet and sun averages (64 samples per tooth).
- ``test_rig_generation``: the synthetic rig's 8.2 s severe-pitting recording (420 k samples at 51.2 kHz:
  planetary mesh model, faults, transfer paths, noise, tacho).
- ``test_dynamic_rig_record``: the dynamic rig's 8.2 s severe-pitting recording (3.4 M steps of the rotational
  planetary model, transfer path, measurement chain): the cost per simulated record; stores its time per second
  of record and its ratio to the analytic rig's record, measured in the same run.

`make test` runs each body once without timing, as a correctness check.
"""

from __future__ import annotations

import time

import numpy as np
import pytest
import scipy.interpolate

from gearfault.rig import simulate_dynamic_recording, simulate_recording
from gearfault.signals import planet_separation, synchronous_average
from gearfault.signals.angle import revolution_times

PPR = 96 / 23  # sun tacho pulses per carrier revolution


@pytest.fixture(scope="module")
def rec():
    return simulate_recording(condition="severe_pitting", duration_s=8.2, rng=np.random.default_rng(0))


def _tsa(rec, method):
    return synchronous_average(
        rec.signal,
        fs_hz=rec.fs_hz,
        speed=rec.speed.on_shaft("carrier", ratio=PPR),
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
            speed=rec.speed.on_shaft("carrier", ratio=PPR),
            samples_per_tooth=64,
        ),
        rounds=3,
    )
    assert sep.planets.shape == (3, 24 * 64)


def _tsa_spline_loop(rec, spr=8192, k=24, margin=64):
    """Cubic TSA by one spline per revolution (the loop the block-wise resampler replaces)."""
    pulses = rec.speed.pulse_times_s
    t_of_rev = revolution_times(pulses, pulses_per_rev=PPR)
    t_end = (rec.signal.size - 1) / rec.fs_hz
    total = (np.searchsorted(pulses, t_end, side="right") - 1) / PPR
    total = min(total, (pulses.size - 1) / PPR)
    n_avg = int(np.floor(total / k + 1e-9))
    y = np.empty(n_avg * k * spr)
    for r in range(n_avg * k):
        pos = t_of_rev(r + np.arange(spr) / spr) * rec.fs_hz
        i0 = max(int(np.floor(pos[0])) - margin, 0)
        i1 = min(int(np.ceil(pos[-1])) + margin + 1, rec.signal.size)
        spline = scipy.interpolate.CubicSpline(np.arange(i0, i1), rec.signal[i0:i1])
        y[r * spr : (r + 1) * spr] = spline(pos)
    return y.reshape(n_avg, k * spr).mean(axis=0)


def test_tsa_spline_loop(benchmark, rec):
    t = time.perf_counter()
    fast = _tsa(rec, "cubic")
    t_fast = time.perf_counter() - t
    loop = benchmark.pedantic(_tsa_spline_loop, args=(rec,), rounds=3)
    rms = np.sqrt(np.mean(fast.average**2))
    np.testing.assert_allclose(loop, fast.average, rtol=0, atol=1e-6 * rms)
    if benchmark.stats:
        benchmark.extra_info.update(loop_over_fast=benchmark.stats.stats.median / t_fast)


def test_rig_generation(benchmark):
    r = benchmark.pedantic(
        simulate_recording,
        kwargs=dict(condition="severe_pitting", duration_s=8.2, rng=np.random.default_rng(1)),
        rounds=3,
    )
    assert r.signal.size == int(round(8.2 * r.fs_hz)) and np.all(np.isfinite(r.signal))


def test_dynamic_rig_record(benchmark):
    kw = dict(condition="severe_pitting", duration_s=8.2)
    simulate_dynamic_recording(rng=np.random.default_rng(1), condition="healthy", duration_s=0.2)  # compile once
    r = benchmark.pedantic(simulate_dynamic_recording, kwargs=dict(rng=np.random.default_rng(1), **kw), rounds=2)
    assert r.signal.size == int(round(8.2 * r.fs_hz)) and np.all(np.isfinite(r.signal))
    if benchmark.stats:
        t0 = time.perf_counter()
        simulate_recording(rng=np.random.default_rng(1), **kw)
        analytic = time.perf_counter() - t0
        median = benchmark.stats.stats.median
        benchmark.extra_info.update(seconds_per_record_second=median / 8.2, dynamic_over_analytic=median / analytic)

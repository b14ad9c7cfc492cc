"""analytic + property: the classical gear condition indicators on known signals."""

from fractions import Fraction

import numpy as np
import pytest

from gearfault.rig import simulate_recording
from gearfault.signals import bandpass, synchronous_average
from gearfault.signals.indicators import gear_indicators
from gearfault.signals.synchronous_average import SynchronousAverage


def _avg(x, spr):
    return SynchronousAverage(
        average=x, angle_rev=np.arange(x.size) / spr, n_averages=1, samples_per_rev=spr, revs_per_average=1
    )


@pytest.mark.analytic
def test_pure_mesh_tone():
    """x = A cos(Z theta): FM0 = 2A / A = 2, no difference signal energy (ER = 0), crest factor sqrt(2)."""
    spr, z = 4096, 73
    th = np.arange(spr) / spr
    g = gear_indicators(_avg(3.0 * np.cos(2 * np.pi * z * th), spr), mesh_order=z)
    assert g.fm0 == pytest.approx(2.0, rel=1e-9)
    assert g.crest_factor == pytest.approx(np.sqrt(2), rel=1e-3)
    assert g.kurtosis == pytest.approx(1.5, rel=1e-6)
    assert g.er < 1e-12


@pytest.mark.analytic
def test_gaussian_difference_signal_moments():
    """Gaussian difference signal: FM4 = 3, M6A = 15, M8A = 105 (the normal moments), NA4 = kurtosis."""
    rng = np.random.default_rng(0)
    spr, z = 1 << 18, 73
    th = np.arange(spr) / spr
    x = np.cos(2 * np.pi * z * th) + 0.3 * rng.standard_normal(spr)
    g = gear_indicators(_avg(x, spr), mesh_order=z)
    assert g.fm4 == pytest.approx(3.0, rel=0.02)
    assert g.m6a == pytest.approx(15.0, rel=0.05)
    assert g.m8a == pytest.approx(105.0, rel=0.12)
    assert g.na4 == pytest.approx(3.0, rel=0.02)
    # NA4 against a quieter history: the residual's variance grew, so NA4 grows as (var now / mean var)^2
    quiet = [0.5 * np.asarray(0.3 * rng.standard_normal(spr))]
    assert gear_indicators(_avg(x, spr), mesh_order=z, history=quiet).na4 > 1.5 * g.na4


@pytest.mark.property
def test_fm4_rises_with_a_localised_fault_on_the_rig():
    out = {}
    for cond in ("healthy", "chipped_tooth"):
        r = simulate_recording(condition=cond, duration_s=8.2, rng=np.random.default_rng(4))
        x = bandpass(r.signal, fs_hz=r.fs_hz, low_hz=10.0, high_hz=10_000.0)
        a = synchronous_average(
            x,
            fs_hz=r.fs_hz,
            speed=r.speed.on_shaft("carrier", ratio=Fraction(96, 23)),
            samples_per_rev=8192,
            revs_per_average=24,
        )
        out[cond] = gear_indicators(a, mesh_order=73)
    assert out["chipped_tooth"].fm4 > 1.5 * out["healthy"].fm4
    assert out["chipped_tooth"].er > out["healthy"].er

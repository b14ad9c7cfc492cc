"""analytic + property + badinput: the synthetic rig's physics (McFadden sidebands, hunting period, severity)."""

import dataclasses
import itertools

import numpy as np
import pytest

from gearfault.core.errors import InputError
from gearfault.io.readers import read_recording, write_recording
from gearfault.rig import CONDITIONS, simulate_recording
from gearfault.rig.synthetic import RigParameters, without_noise
from gearfault.signals import synchronous_average
from gearfault.signals.speed import SpeedReference

QUIET = dataclasses.replace(without_noise(), speed_fluctuation=0.0)  # carrier exactly 6 Hz
FS = QUIET.fs_hz


@pytest.mark.analytic
def test_only_multiples_of_n_survive_at_the_ring_sensor():
    """McFadden & Smith: orders 72 and 75 dominate around the 73-tooth mesh, 73 itself vanishes."""
    r = simulate_recording(condition="healthy", duration_s=4.0, rng=np.random.default_rng(1), params=QUIET)
    avg = synchronous_average(r.signal, fs_hz=FS, speed=SpeedReference.from_nominal_speed(6.0), samples_per_rev=16384)
    _orders, amp = avg.order_spectrum()
    band = amp[60:91]
    top = np.argsort(band)[::-1][:2] + 60
    assert set(top) == {72, 75}
    for k in range(60, 91):
        if k % 3:
            assert amp[k] < 1e-3 * amp[72], k
    assert amp[73] < 1e-3 * amp[72]


@pytest.mark.analytic
def test_planet_fault_repeats_with_the_hunting_period():
    """The fault signal repeats after Z_p/gcd(Z_p, Z_r) = 24 carrier revolutions (4 s), not after 3 (0.5 s)."""
    kw = dict(duration_s=9.0, params=QUIET)
    h = simulate_recording(condition="healthy", rng=np.random.default_rng(3), **kw)
    f = simulate_recording(condition="severe_pitting", rng=np.random.default_rng(3), **kw)
    d = f.signal - h.signal
    s24, s3 = int(4.0 * FS), int(0.5 * FS)
    seg = slice(int(0.1 * FS), int(4.5 * FS))
    norm = np.linalg.norm(d[seg])
    assert np.linalg.norm(d[seg.start + s24 : seg.stop + s24] - d[seg]) / norm < 1e-6
    assert np.linalg.norm(d[seg.start + s3 : seg.stop + s3] - d[seg]) / norm > 0.5


@pytest.mark.analytic
def test_one_revolution_tsa_loses_most_of_a_planet_fault():
    """A carrier TSA over 1 revolution keeps ~9 % of the fault energy; over the 24-revolution hunting period ~99 %."""
    kw = dict(duration_s=8.05, params=QUIET)
    d = (
        simulate_recording(condition="severe_pitting", rng=np.random.default_rng(3), **kw).signal
        - simulate_recording(condition="healthy", rng=np.random.default_rng(3), **kw).signal
    )
    kept = {}
    for k in (1, 24):
        a = synchronous_average(
            d, fs_hz=FS, speed=SpeedReference.from_nominal_speed(6.0), samples_per_rev=8192, revs_per_average=k
        )
        kept[k] = np.mean(a.average**2) / np.mean(d[: int(a.n_averages * k * FS / 6.0)] ** 2)
    assert kept[1] < 0.2
    assert kept[24] > 0.9


@pytest.mark.property
def test_severity_raises_the_fault_energy_monotonically():
    energies = []
    for sev in (0.0, 0.1, 0.3, 0.6, 1.2, 2.5):
        r = simulate_recording(
            condition="severe_pitting",
            severity=sev,
            duration_s=8.05,
            rng=np.random.default_rng(11),
            params=RigParameters(speed_fluctuation=0.0),
        )
        a = synchronous_average(
            r.signal, fs_hz=FS, speed=SpeedReference.from_nominal_speed(6.0), samples_per_rev=8192, revs_per_average=24
        )
        f, amp = np.fft.rfftfreq(a.average.size, 1 / (8192 * 6.0 / 24)), np.abs(np.fft.rfft(a.average))
        energies.append(np.sum(amp[(f > 1000) & (f < 8000)] ** 2))  # the resonance band the impacts ring
    assert all(b > a for a, b in itertools.pairwise(energies)), energies


@pytest.mark.analytic
def test_labelled_synthetic_and_reproducible(tmp_path):
    a = simulate_recording(condition="chipped_tooth", duration_s=0.5, rng=np.random.default_rng(5))
    b = simulate_recording(condition="chipped_tooth", duration_s=0.5, rng=np.random.default_rng(5))
    np.testing.assert_array_equal(a.signal, b.signal)
    assert a.metadata["synthetic"] == 1 and a.source == "synthetic"
    assert np.diff(a.speed.pulse_times_s) == pytest.approx(1 / (6.0 * 96 / 23), rel=0.05)
    path = write_recording(a, tmp_path / "rig.h5")
    back = read_recording(path, channel="ring_top", tacho_channel="tacho")
    np.testing.assert_array_equal(back.signal, a.signal)


@pytest.mark.analytic
@pytest.mark.parametrize("condition", sorted(CONDITIONS))
def test_every_condition_runs(condition):
    r = simulate_recording(condition=condition, duration_s=0.3, rng=np.random.default_rng(0))
    assert np.all(np.isfinite(r.signal)) and r.metadata["condition"] == condition


@pytest.mark.badinput
def test_bad_rig_inputs():
    with pytest.raises(InputError, match="condition = 'cracked': must be one of"):
        simulate_recording(condition="cracked", duration_s=1.0, rng=np.random.default_rng(0))
    with pytest.raises(InputError, match="pass a numpy.random.Generator"):
        simulate_recording(condition="healthy", duration_s=1.0, rng=42)  # type: ignore[arg-type]
    with pytest.raises(InputError, match="severity = -0.5: must be >= 0"):
        simulate_recording(condition="mild_pitting", severity=-0.5, duration_s=1.0, rng=np.random.default_rng(0))
    with pytest.raises(InputError, match="at or above Nyquist"):
        RigParameters(fs_hz=10000.0)

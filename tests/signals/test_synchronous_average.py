"""analytic + badinput: angle-domain time-synchronous averaging."""

import numpy as np
import pytest
from scipy.optimize import brentq

from gearfault.core.errors import InputError
from gearfault.signals.angle import check_pulses, pulse_times_from_tacho
from gearfault.signals.speed import SpeedReference
from gearfault.signals.synchronous_average import resample_at, synchronous_average

FS = 51200.0
F0, EPS, FM = 25.0, 0.02, 0.5  # a 25 Hz input shaft with 2 % speed fluctuation at 0.5 Hz


def _revs(t):
    w = 2 * np.pi * FM
    return F0 * (t + EPS * (1 - np.cos(w * t)) / w)


@pytest.fixture(scope="module")
def record():
    t = np.arange(int(4.0 * FS)) / FS
    pulses = np.array([brentq(lambda tt, k=k: _revs(tt) - k, 0, 4.0, xtol=1e-14) for k in range(int(_revs(t[-1])) + 1)])
    return t, _revs(t), pulses


@pytest.mark.analytic
@pytest.mark.parametrize(("interpolation", "limit"), [("cubic", 0.01), ("linear", 0.1), ("bandlimited", 1e-3)])
def test_recovers_an_angle_periodic_waveform_at_varying_speed(record, interpolation, limit):
    """Orders up to 400 (10 kHz at 25 Hz) recovered under 1 % RMS error with cubic interpolation."""
    _t, rev, pulses = record
    orders = (3, 10, 150, 399, 400)
    x = sum(np.cos(2 * np.pi * o * rev + 0.3 * o) for o in orders)
    r = synchronous_average(
        x, fs_hz=FS, speed=SpeedReference.from_pulses(pulses), samples_per_rev=4096, interpolation=interpolation
    )
    ref = sum(np.cos(2 * np.pi * o * r.angle_rev + 0.3 * o) for o in orders)
    err = np.sqrt(np.mean((r.average - ref) ** 2)) / np.sqrt(np.mean(ref**2))
    assert err < limit
    if interpolation == "cubic":
        assert err < 0.01
        orders_f, amp = r.order_spectrum()
        assert amp[np.isin(np.round(orders_f), orders)] == pytest.approx(1.0, abs=0.02)


@pytest.mark.analytic
def test_noise_is_attenuated_as_one_over_sqrt_n(record):
    t, _rev, pulses = record
    rng = np.random.default_rng(1)
    noise = rng.standard_normal(t.size)
    stds = {}
    for k in (1, 4, 16):
        r = synchronous_average(
            noise, fs_hz=FS, speed=SpeedReference.from_pulses(pulses), samples_per_rev=2048, revs_per_average=k
        )
        stds[k] = (np.std(r.average), r.n_averages)
    for k, (s, n) in stds.items():
        # resampling 51.2 kHz onto 2048/rev (51.2 kHz at 25 Hz) keeps the noise variance
        assert s == pytest.approx(1 / np.sqrt(n), rel=0.15), k


@pytest.mark.analytic
def test_non_synchronous_tone_is_attenuated(record):
    t, _rev, pulses = record
    tone = np.cos(2 * np.pi * 1234.567 * t)  # not locked to the shaft
    r = synchronous_average(tone, fs_hz=FS, speed=SpeedReference.from_pulses(pulses), samples_per_rev=2048)
    assert np.max(np.abs(r.average)) < 3 / np.sqrt(r.n_averages)


@pytest.mark.analytic
@pytest.mark.parametrize("n", [4, 16, 64])
def test_non_synchronous_tone_follows_the_dirichlet_kernel(n):
    """At constant speed, N averages keep |sin(N phi/2) / (N sin(phi/2))| of a tone, phi = 2 pi f / f_shaft.

    Its envelope 1/(N sin(phi/2)) falls as 1/N; incoherent content (noise, or tones smeared by speed
    fluctuation) falls as 1/sqrt(N) (the noise test above).
    """
    f_shaft = 25.0
    t = np.arange(int((n + 0.5) / f_shaft * FS)) / FS
    for f in (1234.567, 333.3, 2001.0):
        a = synchronous_average(
            np.cos(2 * np.pi * f * t), fs_hz=FS, speed=SpeedReference.from_nominal_speed(f_shaft), samples_per_rev=512
        )
        assert a.n_averages == n
        phi = 2 * np.pi * f / f_shaft
        expected = abs(np.sin(n * phi / 2) / (n * np.sin(phi / 2)))
        assert np.sqrt(2 * np.mean(a.average**2)) == pytest.approx(expected, abs=2e-3)
        assert expected <= 1 / (n * abs(np.sin(phi / 2)))


@pytest.mark.analytic
def test_nominal_speed_equals_exact_pulses_at_constant_speed():
    t = np.arange(int(2.0 * FS)) / FS
    x = np.cos(2 * np.pi * 7 * 25.0 * t)
    a = synchronous_average(x, fs_hz=FS, speed=SpeedReference.from_nominal_speed(25.0), samples_per_rev=1024)
    b = synchronous_average(
        x, fs_hz=FS, speed=SpeedReference.from_pulses(np.arange(0, 2.0, 1 / 25.0)), samples_per_rev=1024
    )
    np.testing.assert_allclose(a.average[: b.average.size], b.average, atol=1e-6)


@pytest.mark.analytic
def test_pulses_from_a_tacho_waveform():
    t = np.arange(int(1.0 * FS)) / FS
    tacho = (np.mod(t * 25.0, 1.0) < 0.1).astype(float) * 5.0
    p = pulse_times_from_tacho(tacho, fs_hz=FS)
    assert np.diff(p) == pytest.approx(1 / 25.0, abs=1 / FS)


@pytest.mark.badinput
def test_bad_speed_references():
    with pytest.raises(InputError, match="1 tacho pulse"):
        check_pulses([0.1], name="run1.tdms")
    with pytest.raises(InputError, match=r"run1\.tdms: tacho pulse times must increase strictly"):
        check_pulses([0.1, 0.2, 0.15], name="run1.tdms")
    with pytest.raises(InputError, match=r"speed changes by 100\.0 %.*missed or extra pulse"):
        check_pulses([0.0, 0.04, 0.08, 0.16, 0.20], name="run1.tdms")
    x = np.zeros(int(FS))
    with pytest.raises(InputError, match=r"covers .* revolutions; averaging over 24 revolution\(s\) needs at least 48"):
        synchronous_average(x, fs_hz=FS, speed=SpeedReference.from_nominal_speed(25.0), revs_per_average=24)
    x[10] = np.nan
    with pytest.raises(InputError, match="1 NaN or Inf samples"):
        synchronous_average(x, fs_hz=FS, speed=SpeedReference.from_nominal_speed(25.0))
    with pytest.raises(InputError, match="pass a gearfault.signals.SpeedReference"):
        synchronous_average(np.zeros(100), fs_hz=FS, speed=25.0)


@pytest.mark.analytic
def test_regular_residual_and_difference_signals():
    """regular + difference = TSA; the residual keeps the sidebands, the difference drops them too."""
    t = np.arange(int(3.0 * FS)) / FS
    f_shaft, zr = 6.0, 73
    x = (
        np.cos(2 * np.pi * zr * f_shaft * t)
        + 0.5 * np.cos(2 * np.pi * 2 * zr * f_shaft * t)
        + 0.3 * np.cos(2 * np.pi * (zr + 1) * f_shaft * t)
        + 0.1 * np.cos(2 * np.pi * 40 * f_shaft * t)
    )
    a = synchronous_average(x, fs_hz=FS, speed=SpeedReference.from_nominal_speed(f_shaft), samples_per_rev=4096)
    th = a.angle_rev
    reg = a.regular(mesh_order=zr, n_harmonics=2, n_sidebands=1)
    dif = a.difference(mesh_order=zr, n_harmonics=2, n_sidebands=1)
    res = a.residual(mesh_order=zr, n_harmonics=2, n_sidebands=1)
    np.testing.assert_allclose(reg + dif, a.average, atol=1e-12)
    np.testing.assert_allclose(dif, 0.1 * np.cos(2 * np.pi * 40 * th), atol=1e-6)
    np.testing.assert_allclose(
        res, 0.3 * np.cos(2 * np.pi * (zr + 1) * th) + 0.1 * np.cos(2 * np.pi * 40 * th), atol=1e-6
    )


@pytest.mark.analytic
@pytest.mark.parametrize(
    ("f_hz", "linear", "cubic", "bandlimited"),
    [(1000.0, 2e-3, 1e-4, 1e-4), (5000.0, 0.05, 1e-3, 1e-4), (10000.0, 0.2, 0.01, 1e-4)],
)
def test_interpolation_error_table(f_hz, linear, cubic, bandlimited):
    """The module docstring's table: RMS error of each method on a tone sampled at 51.2 kHz."""
    n = 600_000  # over two interpolation blocks, so the block joins are inside the test
    x = np.cos(2 * np.pi * f_hz * np.arange(n) / FS + 0.3)
    pos = np.linspace(100.0, n - 101.0, 400_001) + 0.37
    ref = np.cos(2 * np.pi * f_hz * pos / FS + 0.3)
    for method, limit in (("linear", linear), ("cubic", cubic), ("bandlimited", bandlimited)):
        err = np.sqrt(np.mean((resample_at(x, pos, interpolation=method) - ref) ** 2)) / np.sqrt(0.5)
        assert err < limit, (method, err)


@pytest.mark.analytic
def test_blockwise_cubic_equals_one_global_spline():
    """Interpolating block by block changes nothing against one spline over the whole record."""
    import scipy.interpolate

    rng = np.random.default_rng(5)
    x = rng.standard_normal(700_000)
    pos = np.sort(rng.uniform(0, x.size - 1, 600_000))
    whole = scipy.interpolate.CubicSpline(np.arange(x.size), x)(pos)
    np.testing.assert_allclose(resample_at(x, pos, interpolation="cubic"), whole, atol=1e-12)

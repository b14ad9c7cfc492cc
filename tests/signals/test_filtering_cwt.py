"""analytic + crosscheck + badinput: band-pass filtering and the CWT scalogram."""

import numpy as np
import pytest
import pywt

from gearfault.core.errors import InputError
from gearfault.signals.cwt import cwt_scalogram
from gearfault.signals.filtering import bandpass

FS = 51200.0


@pytest.mark.analytic
def test_bandpass_passes_the_band_with_zero_phase():
    t = np.arange(int(4 * FS)) / FS
    inside = np.sin(2 * np.pi * 1000 * t)
    y = bandpass(inside + np.sin(2 * np.pi * 2 * t) + np.sin(2 * np.pi * 20000 * t), fs_hz=FS)
    mid = slice(int(FS), int(3 * FS))
    np.testing.assert_allclose(y[mid], inside[mid], atol=2e-3)  # no delay, unit gain


@pytest.mark.badinput
def test_bandpass_edge_at_nyquist():
    with pytest.raises(InputError, match=r"high_hz = 25600 Hz is at or above the Nyquist frequency 25600 Hz"):
        bandpass(np.zeros(1000), fs_hz=FS, high_hz=25600.0)
    with pytest.raises(InputError, match="must be below high_hz"):
        bandpass(np.zeros(1000), fs_hz=FS, low_hz=500.0, high_hz=100.0)


@pytest.fixture(scope="module")
def chirp():
    fs = 8000.0
    t = np.arange(8000) / fs
    return fs, t, np.cos(2 * np.pi * (200 * t + 400 * t**2)), 200 + 800 * t  # instantaneous frequency


@pytest.mark.analytic
@pytest.mark.parametrize("wavelet", ["bump", "morlet"])
def test_ridge_follows_the_instantaneous_frequency(chirp, wavelet):
    fs, t, x, inst = chirp
    s = cwt_scalogram(x, fs_hz=fs, wavelet=wavelet)
    inside = (t > 0.1) & (t < 0.9)
    err = np.abs(s.ridge_hz()[inside] - inst[inside]) / inst[inside]
    assert err.max() < 0.03
    assert np.all(np.diff(s.frequency_hz) >= 0)  # ssqueezepy maps scales onto FFT-bin frequencies
    assert s.coi_hz[0] > s.coi_hz[len(t) // 2]  # the cone narrows away from the edges


@pytest.mark.crosscheck
def test_morlet_ridge_agrees_with_pywavelets_cmor(chirp):
    fs, t, x, inst = chirp
    ours = cwt_scalogram(x, fs_hz=fs, wavelet="morlet").ridge_hz()
    freqs = np.geomspace(100, 2000, 200)
    coef, fr = pywt.cwt(
        x, pywt.frequency2scale("cmor1.5-1.0", freqs / fs), "cmor1.5-1.0", sampling_period=1 / fs, method="fft"
    )
    theirs = fr[np.argmax(np.abs(coef), axis=0)]
    inside = (t > 0.1) & (t < 0.9)
    assert np.max(np.abs(ours[inside] - theirs[inside]) / inst[inside]) < 0.05


@pytest.mark.badinput
def test_cwt_bad_inputs():
    with pytest.raises(InputError, match="wavelet = 'haar': must be one of"):
        cwt_scalogram(np.zeros(1000), fs_hz=1000.0, wavelet="haar")
    with pytest.raises(InputError, match="NaN or Inf"):
        cwt_scalogram(np.full(1000, np.nan), fs_hz=1000.0)
    with pytest.raises(InputError, match="above the Nyquist frequency"):
        cwt_scalogram(np.zeros(1000), fs_hz=1000.0, wavelet="morlet", f_max_hz=600.0)


def test_the_frequency_axis_is_strictly_increasing_and_follows_the_scales():
    """One frequency per row, c / scale (a CF coordinate must be strictly monotonic): ssqueezepy's scale_to_freq
    rounds the large scales to FFT bins, where neighbouring rows used to share one frequency."""
    from gearfault.signals.cwt import cwt_scalogram

    x = np.random.default_rng(0).standard_normal(4096)
    f = cwt_scalogram(x, fs_hz=12800.0, voices_per_octave=16).frequency_hz
    assert np.all(np.diff(f) > 0)
    assert np.unique(f).size == f.size
    ratio = f[1:] / f[:-1]
    # 16 voices per octave; ssqueezepy's log-piecewise scales keep 4 per octave at the largest scales
    fine = np.isclose(ratio, 2 ** (1 / 16), rtol=1e-6)  # the scales are float32
    assert np.all(fine | np.isclose(ratio, 2 ** (1 / 4), rtol=1e-6)) and fine.mean() > 0.8

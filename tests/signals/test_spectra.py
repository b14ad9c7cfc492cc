"""analytic + badinput: amplitude spectra, the sideband family k f_m + l f_c + p f_s and line amplitudes."""

import numpy as np
import pytest

from gearfault.core.errors import InputError
from gearfault.signals.spectra import amplitude_spectrum, line_amplitudes, sideband_lines


@pytest.mark.analytic
@pytest.mark.parametrize("offset_bins", [0.0, 0.25, 0.5])
def test_flat_top_reads_a_line_between_bins(offset_bins):
    """Flat-top: under 0.2 % (0.02 dB) amplitude error anywhere between bins; Hann loses up to 15 % (1.42 dB) mid-bin."""
    n, fs = 4096, 4096.0
    t = np.arange(n) / fs
    f0 = 300.0 + offset_bins
    x = 2.5 * np.cos(2 * np.pi * f0 * t + 0.7)
    f, a = amplitude_spectrum(x, fs_hz=fs, window="flattop")
    assert a.max() == pytest.approx(2.5, rel=2e-3)
    assert abs(f[np.argmax(a)] - f0) <= 0.5
    _, h = amplitude_spectrum(x, fs_hz=fs, window="hann")
    if offset_bins == 0.5:
        assert h.max() == pytest.approx(2.5 * 0.8488, rel=2e-3)  # Hann scalloping loss, 1.42 dB


@pytest.mark.analytic
def test_sideband_family_in_carrier_orders():
    s = sideband_lines(n_teeth_sun=23, n_teeth_ring=73, n_harmonics=2, carrier_orders=2, sun_orders=1)
    assert s.order.size == 2 * 5 * 3
    assert np.all(np.diff(s.order) >= 0)
    labels = dict(zip(s.labels(), s.order, strict=True))
    assert labels["fm"] == 73
    assert labels["2fm-2fc"] == 144
    assert labels["fm+fs"] == pytest.approx(73 + 96 / 23)
    assert labels["2fm+fc-fs"] == pytest.approx(146 + 1 - 96 / 23)


@pytest.mark.analytic
def test_line_amplitudes_pick_each_line():
    spr, revs = 1024, 46  # 46 carrier revolutions: 2 x 23 puts the sun orders on bins
    r = np.arange(spr * revs) / spr
    fs_order = 96 / 23
    x = (
        1.0 * np.cos(2 * np.pi * 72 * r)
        + 0.6 * np.cos(2 * np.pi * 75 * r)
        + 0.2 * np.cos(2 * np.pi * (72 + fs_order) * r)
    )
    orders, amp = amplitude_spectrum(x, fs_hz=spr, window="flattop")
    s = sideband_lines(n_teeth_sun=23, n_teeth_ring=73, n_harmonics=1, carrier_orders=3, sun_orders=1)
    got = dict(zip(s.labels(), line_amplitudes(orders, amp, s.order, tolerance=1.5 / revs), strict=True))
    assert got["fm-fc"] == pytest.approx(1.0, rel=2e-3)
    assert got["fm+2fc"] == pytest.approx(0.6, rel=2e-3)
    assert got["fm-fc+fs"] == pytest.approx(0.2, rel=5e-3)
    assert got["fm"] < 1e-3
    assert np.isnan(line_amplitudes(orders, amp, [1e6], tolerance=0.1))[0]


@pytest.mark.badinput
def test_unknown_window():
    with pytest.raises(InputError, match="window = 'kaiser': must be one of rect, hann, flattop"):
        amplitude_spectrum(np.ones(8), fs_hz=1.0, window="kaiser")

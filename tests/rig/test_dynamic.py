"""analytic + badinput: the dynamic rig's realism at the ring sensor, with the values asserted.

- McFadden & Smith's sideband rule: around each mesh harmonic only carrier orders that are multiples of N survive;
- the strongest mesh-harmonic families are those nearest the housing modes;
- a planet fault repeats at the hunting period: the one-revolution TSA keeps a small share of its energy, the
  hunting-period TSA nearly all of it;
- the healthy one-revolution TSA, band-passed as the workflow does and modelled by AR(32), leaves RSS/SSS between
  1e-4 and 1e-2 (the thesis: 1e-3);
- on that TSA the BIC of the thesis's grid, FS-TAR(na)[pa, pa] over eq 7.1's basis, has its minimum inside the grid
  and non-stationary (the thesis: n_a = 32, p_a = 9), and a grid with a constant variance, or the rig without its
  random mesh forces, leaves a stationary AR;
- APD from FS-TAR(32)[13, 13] keeps a time-varying variance with the lag-averaged APD, and eq 5.20's sum strips
  the variance basis first;
- the same seed gives the same samples.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from gearfault.core.errors import InputError
from gearfault.gears.examples import thesis_rig_gearset
from gearfault.gears.kinematics import speed_ratio
from gearfault.io.config import config_schema
from gearfault.rig.chain import crossings
from gearfault.rig.dynamic import (
    DynamicRecord,
    DynamicRigParameters,
    simulate_dynamic_parts,
    simulate_dynamic_recording,
    tooth_fault,
    without_noise,
)
from gearfault.rig.transfer import HousingMode
from gearfault.signals import SpeedReference, bandpass, synchronous_average
from gearfault.tsmodels import fit_fstar, refine_basis, select_fstar_order

G = thesis_rig_gearset()
QUIET = without_noise()
FS = QUIET.fs_hz
ZR, ZP = G.n_teeth_ring, G.n_teeth_planet


def _carrier(parts) -> SpeedReference:
    return SpeedReference.from_pulses(
        crossings(parts.carrier_angle_rev, parts.time_s), pulses_per_rev=1, shaft="carrier"
    )


def _family_amplitudes(average: np.ndarray, n_harmonics: int) -> np.ndarray:
    """RMS of the carrier orders 73 k - 3 .. 73 k + 3 of a one-revolution average, k = 1..n_harmonics."""
    a = np.abs(np.fft.rfft(average)) / (average.size / 2)
    return np.array([np.sqrt(np.sum(a[ZR * k - 3 : ZR * k + 4] ** 2)) for k in range(1, n_harmonics + 1)])


@pytest.fixture(scope="module")
def quiet_healthy():
    return simulate_dynamic_parts(DynamicRecord("healthy", 8.3, params=QUIET), np.random.default_rng(5))


@pytest.fixture(scope="module")
def quiet_missing():
    return simulate_dynamic_parts(DynamicRecord("missing_tooth", 8.3, params=QUIET), np.random.default_rng(5))


@pytest.mark.analytic
def test_only_multiples_of_n_survive_at_the_ring_sensor(quiet_healthy):
    """McFadden & Smith (1985): around the 73-tooth mesh orders 72 and 75 dominate, 73 and 74 nearly vanish."""
    avg = synchronous_average(
        quiet_healthy.vibration_m_s2, fs_hz=FS, speed=_carrier(quiet_healthy), samples_per_rev=8192
    )
    amp = np.abs(np.fft.rfft(avg.average)) / 4096
    for k in (1, 2, 3):
        band = np.arange(ZR * k - 4, ZR * k + 5)
        top = band[np.argmax(amp[band])]
        assert top % 3 == 0, (k, top)
        off = [o for o in band if o % 3]
        assert np.max(amp[off]) < 0.05 * amp[top], (k, amp[band].round(4))
    assert set(np.argsort(amp[68:80])[::-1][:2] + 68) == {72, 75}


@pytest.mark.analytic
def test_the_strongest_mesh_harmonics_are_those_nearest_the_housing_modes():
    """With three housing modes far from the default ones, the three strongest harmonic families are the ones
    nearest them (2.19, 4.82 and 8.32 kHz for harmonics 5, 11 and 19 of the 438 Hz mesh)."""
    modes = (
        HousingMode(2200.0, 0.01, 0.05, 1.0),
        HousingMode(4800.0, 0.01, 0.05, 1.0),
        HousingMode(8300.0, 0.01, 0.05, 1.0),
    )
    p = dataclasses.replace(QUIET, housing_modes=modes, gear_damping_ratio=0.1)
    parts = simulate_dynamic_parts(DynamicRecord("healthy", 2.0, params=p), np.random.default_rng(1))
    avg = synchronous_average(parts.vibration_m_s2, fs_hz=FS, speed=_carrier(parts), samples_per_rev=8192)
    fam = _family_amplitudes(avg.average, 22)
    f_mesh = ZR * p.carrier_speed_hz
    nearest = {int(round(m.frequency_hz / f_mesh)) for m in modes}
    assert nearest == {5, 11, 19}
    assert set((np.argsort(fam)[::-1][:3] + 1).tolist()) == nearest


@pytest.mark.analytic
def test_a_planet_fault_repeats_at_the_hunting_period(quiet_healthy, quiet_missing):
    """The missing planet tooth's signature repeats after Z_p / gcd(Z_p, Z_r) = 24 carrier revolutions: the
    one-revolution TSA keeps under 10 % of its energy, the 24-revolution TSA over 90 %."""
    d = quiet_missing.vibration_m_s2 - quiet_healthy.vibration_m_s2
    speed = _carrier(quiet_healthy)
    spr = 2048
    one = synchronous_average(d, fs_hz=FS, speed=speed, samples_per_rev=spr, revs_per_average=1)
    long = synchronous_average(d, fs_hz=FS, speed=speed, samples_per_rev=spr, revs_per_average=24)
    assert long.n_averages == 2
    # the energy of d on the same angle grid: the order-tracked record over the two hunting periods
    from gearfault.signals import order_track

    tracked = order_track(d, fs_hz=FS, speed=speed, samples_per_rev=spr).signal[: 48 * spr]
    total = np.mean(tracked**2)
    assert np.mean(one.average**2) / total < 0.10
    assert np.mean(long.average**2) / total > 0.90


@pytest.mark.analytic
def _workflow_tsa(params: DynamicRigParameters | None = None) -> np.ndarray:
    """The healthy one-revolution TSA as the workflow makes it: 10 Hz - 10 kHz band-pass of the schema's order,
    8192-point carrier TSA over 8.2 s."""
    measured = config_schema()["properties"]["measured"]["properties"]
    order = measured["bandpass_order"]["default"]
    rec = simulate_dynamic_recording(
        condition="healthy", duration_s=8.2, rng=np.random.default_rng(20261214), params=params
    )
    x = bandpass(rec.signal, fs_hz=rec.fs_hz, low_hz=10.0, high_hz=10000.0, order=order)
    carrier = rec.speed.on_shaft("carrier", ratio=speed_ratio(G, rec.speed.shaft, "carrier"))
    return synchronous_average(x, fs_hz=rec.fs_hz, speed=carrier, samples_per_rev=8192).average


@pytest.fixture(scope="module")
def healthy_tsa() -> np.ndarray:
    return _workflow_tsa()


def test_the_healthy_tsa_leaves_the_thesis_prediction_error_to_an_ar32(healthy_tsa):
    """At the default noise levels, AR(32) leaves RSS/SSS in [1e-4, 1e-2] (thesis section 7.1.1: 1e-3)."""
    rss_sss = fit_fstar(healthy_tsa, na=32, pa=1, ps=1).rss_sss
    assert 1e-4 <= rss_sss <= 1e-2, rss_sss


def test_the_bic_minimum_lies_inside_the_grid_and_is_non_stationary(healthy_tsa):
    """The tied grid FS-TAR(na)[pa, pa] over eq 7.1's basis (the workflow's default grid, here on na 24..40 and
    pa 1..12) has its minimum inside, at pa > 1, clear of the best stationary AR by more than 100. On this draw it
    is the thesis's (32, 9); the default record of ``make reproduce`` is another draw (docs/user-guide.md).

    The two parts of the rig that make it so are checked by taking them away: with a constant variance (ps = 1)
    the same TSA selects a stationary AR, and so does the rig without its random mesh forces and direct route."""
    grid = dict(na_range=range(24, 41), pa_range=range(1, 13), basis="thesis")
    tied = select_fstar_order(healthy_tsa, ps="pa", **grid)
    assert tied.minimum_on_edges() == () and 24 < tied.best_na < 40 and 1 < tied.best_pa < 12
    stationary_margin = float(np.nanmin(tied.bic[:, 0]) - np.nanmin(tied.bic))
    assert stationary_margin > 100.0, stationary_margin
    assert select_fstar_order(healthy_tsa, ps=1, **grid).best_pa == 1
    plain = dataclasses.replace(DynamicRigParameters(), random_force_rms_n=0.0, direct_path_gain_m_s2_per_n=0.0)
    assert select_fstar_order(_workflow_tsa(plain), ps="pa", **grid).best_pa == 1


def test_apd_keeps_the_variance_that_changes_within_the_revolution(healthy_tsa):
    """From FS-TAR(32)[13, 13] over eq 7.1's basis, APD with the AR part averaged over the lags (erratum E-TS-3)
    keeps at least half of the variance functions, at a BIC far below the stationary AR's. Eq 5.20's sum drops all
    12 removable variance functions before any AR function, and its path never comes back below the stationary
    AR: the refined model is FS-TAR(32)[1,1]."""
    kw = dict(na=32, pa_max=13, ps_max=13, basis="thesis")
    mean = refine_basis(healthy_tsa, **kw)
    stationary = mean.path[-1]
    assert (len(stationary.ar_indices), len(stationary.var_indices)) == (1, 1)
    assert len(mean.var_indices) >= 7, mean.model.structure
    assert mean.path[mean.chosen_step].bic < stationary.bic - 1000.0
    summed = refine_basis(healthy_tsa, ar_deviation="sum", **kw)
    assert [s.removed_kind for s in summed.path[1:13]] == ["var"] * 12
    assert summed.model.structure == "FS-TAR(32)[1,1]"


def test_the_same_seed_gives_the_same_samples():
    kw = dict(condition="severe_pitting", duration_s=0.4)
    a = simulate_dynamic_recording(rng=np.random.default_rng(11), **kw)
    b = simulate_dynamic_recording(rng=np.random.default_rng(11), **kw)
    c = simulate_dynamic_recording(rng=np.random.default_rng(12), **kw)
    assert np.array_equal(a.signal, b.signal) and np.array_equal(a.speed.pulse_times_s, b.speed.pulse_times_s)
    assert not np.array_equal(a.signal, c.signal)
    assert a.metadata["synthetic"] == 1 and a.metadata["rig"] == "dynamic"


@pytest.mark.analytic
def test_every_condition_and_location_makes_its_fault_model():
    assert tooth_fault("healthy") is None
    assert tooth_fault("mild_pitting", severity=0.0) is None
    mild, severe = tooth_fault("mild_pitting"), tooth_fault("severe_pitting")
    assert mild.width_m == severe.width_m == 0.007
    assert (severe.radius_to_m - severe.radius_from_m) == pytest.approx(3 * (mild.radius_to_m - mild.radius_from_m))
    assert type(tooth_fault("missing_tooth", location="ring")).__name__ == "MissingTooth"
    chip = tooth_fault("chipped_tooth", location="ring")
    assert chip.radius_from_m == pytest.approx(G.tip_radius_ring_m)  # the ring's tip points inwards
    assert tooth_fault("root_crack", severity=5.0).depth_ratio == 0.79


@pytest.mark.badinput
def test_bad_rig_inputs():
    with pytest.raises(InputError, match="root crack is modelled on external teeth only"):
        tooth_fault("root_crack", location="ring")
    with pytest.raises(InputError, match="steps_per_sample = 3: must be even"):
        DynamicRigParameters(steps_per_sample=3)
    with pytest.raises(
        InputError, match="housing mode at 30000 Hz: at or above the record's Nyquist frequency 25600 Hz"
    ):
        DynamicRigParameters(housing_modes=(HousingMode(30000.0, 0.02, 0.01),))
    with pytest.raises(InputError, match="damping_ratio = 1.5: must lie in"):
        HousingMode(3000.0, 1.5, 0.01)
    with pytest.raises(InputError, match="pass a numpy.random.Generator"):
        simulate_dynamic_recording(condition="healthy", duration_s=1.0, rng=42)

"""analytic + property + badinput: McFadden planet separation (windowed averages per planet and sun)."""

import dataclasses

import numpy as np
import pytest

from gearfault.core.errors import InputError
from gearfault.gears.examples import thesis_rig_gearset
from gearfault.rig import simulate_recording
from gearfault.rig.synthetic import without_noise
from gearfault.signals.planet_separation import planet_separation
from gearfault.signals.speed import SpeedReference

FS = 51200.0
ZS, ZP, ZR = 23, 24, 73
PSI = 2 * np.pi * np.arange(3) / 3
FC = 6.0

CARRIER = SpeedReference.from_nominal_speed(FC)


def _planet_wave(n, u):
    """A distinct planet-periodic waveform per planet (u: planet revolutions relative to the carrier)."""
    return np.cos(2 * np.pi * ZP * u + n) + (n + 1) * 0.3 * np.cos(2 * np.pi * (3 + 2 * n) * u)


@pytest.mark.analytic
@pytest.mark.parametrize("window", ["rectangular", "hann", "tukey"])
def test_separates_planets_that_own_their_sectors(window):
    """Each planet is heard only inside its own third of the ring: every window recovers each waveform."""
    t = np.arange(int(5.0 * FS)) / FS
    rc = FC * t
    u = rc * ZR / ZP
    owner = np.floor(np.mod(rc + 1 / 6, 1.0) * 3).astype(int)  # planet n owns carrier angles near -n/3
    owner = (-owner) % 3
    x = np.choose(owner, [_planet_wave(n, u) for n in range(3)])
    sep = planet_separation(
        x,
        fs_hz=FS,
        n_teeth_sun=ZS,
        n_teeth_planet=ZP,
        n_teeth_ring=ZR,
        planet_angles_rad=PSI,
        speed=SpeedReference.from_nominal_speed(FC),
        window=window,
        window_width_rev=0.3 if window == "rectangular" else 1 / 3,
    )
    for n in range(3):
        ref = _planet_wave(n, sep.planet_angle_rev)
        err = np.sqrt(np.mean((sep.planets[n] - ref) ** 2)) / np.sqrt(np.mean(ref**2))
        assert err < 1e-3, (window, n, err)


@pytest.mark.analytic
def test_sun_average_recombines_every_planets_view_of_one_sun_tooth():
    """A sun-periodic waveform heard through all three planets comes back whole on the sun angle grid."""
    t = np.arange(int(5.0 * FS)) / FS
    rc = FC * t
    theta_sc = rc * ZR / ZS

    def g(u):  # a sun-body waveform: tooth mesh plus a once-per-sun-revolution feature
        return np.cos(2 * np.pi * ZS * u) + 0.5 * np.cos(2 * np.pi * 2 * u + 0.4)

    # planet n touches the sun at sun angle theta_sc - n/3 and is heard while it owns the sensor's sector
    owner = (-np.floor(np.mod(rc + 1 / 6, 1.0) * 3).astype(int)) % 3
    x = np.choose(owner, [g(theta_sc - n / 3) for n in range(3)])
    sep = planet_separation(
        x, fs_hz=FS, n_teeth_sun=ZS, n_teeth_planet=ZP, n_teeth_ring=ZR, planet_angles_rad=PSI, speed=CARRIER
    )
    ref = g(sep.sun_angle_rev)
    # Z_s / 3 is not a whole number of teeth: without the per-planet shift the three views would cancel
    assert np.sqrt(np.mean((sep.sun - ref) ** 2)) / np.sqrt(np.mean(ref**2)) < 1e-3


@pytest.mark.property
@pytest.mark.parametrize("faulty", [0, 1, 2])
def test_localises_the_faulty_planet_on_the_rig(faulty):
    """On the synthetic rig, the planet with the pitted tooth has by far the most impulsive average."""
    params = dataclasses.replace(without_noise(), snr_db=20.0)
    r = simulate_recording(
        condition="severe_pitting",
        duration_s=4.2,
        rng=np.random.default_rng(2),
        params=params,
        faulty_planet=faulty,
    )
    sep = planet_separation(
        r.signal,
        fs_hz=FS,
        n_teeth_sun=ZS,
        n_teeth_planet=ZP,
        n_teeth_ring=ZR,
        planet_angles_rad=PSI,
        speed=r.speed.on_shaft("carrier", ratio=(ZS + ZR) / ZS),
        sensor_angle_rad=-r.metadata["carrier_angle_at_first_pulse_rad"],
    )
    res = sep.planet_residuals(n_harmonics=3, n_sidebands=2)
    energy = [float(np.sum(r**2) / np.sum((p - p.mean()) ** 2)) for r, p in zip(res, sep.planets, strict=True)]
    spec = np.abs(np.fft.rfft(res, axis=1))
    assert np.max(spec[:, [0, 22, 23, 24, 25, 26, 48, 72]]) < 1e-9 * np.max(spec)  # the mesh orders are gone
    assert int(np.argmax(energy)) == faulty, energy
    others = [e for i, e in enumerate(energy) if i != faulty]
    assert energy[faulty] > 3 * max(others), energy


@pytest.mark.badinput
def test_bad_inputs_name_the_recording():
    x = np.zeros(int(FS))
    kw = dict(fs_hz=FS, n_teeth_sun=ZS, n_teeth_planet=ZP, n_teeth_ring=ZR, planet_angles_rad=PSI, name="run7.tdms")
    with pytest.raises(InputError, match=r"run7\.tdms: the record covers 6\.00 carrier revolutions|at least 2"):
        planet_separation(x[:5000], speed=CARRIER, **kw)
    with pytest.raises(InputError, match="window_width_rev = 1.5"):
        planet_separation(x, speed=CARRIER, window_width_rev=1.5, **kw)
    with pytest.raises(InputError, match="window"):
        planet_separation(x, speed=CARRIER, window="gauss", **kw)
    with pytest.raises(InputError, match="counts carrier revolutions, but the speed reference is of the 'sun'"):
        planet_separation(x, speed=SpeedReference.from_nominal_speed(25.0, shaft="sun"), **kw)
    with pytest.raises(InputError, match="angles no window covered"):
        planet_separation(x, speed=CARRIER, window_width_rev=0.01, **kw)


def test_the_planet_pass_angle_is_read_from_the_mesh_band_envelope():
    """crosscheck: on the analytic rig, whose metadata say where planet 0 passes, the envelope's planet-pass
    phase finds it modulo 2 pi / N to 0.01 rad, from the one-revolution TSA alone; a record started later by a
    quarter revolution finds it a quarter revolution earlier."""
    from gearfault.gears.kinematics import speed_ratio
    from gearfault.signals import bandpass, synchronous_average
    from gearfault.signals.planet_separation import planet_pass_angle

    g = thesis_rig_gearset()
    rec = simulate_recording(condition="healthy", duration_s=8.2, rng=np.random.default_rng(3))
    carrier = rec.speed.on_shaft("carrier", ratio=speed_ratio(g, rec.speed.shaft, "carrier"))
    x = bandpass(rec.signal, fs_hz=rec.fs_hz, low_hz=10.0, high_hz=10_000.0)
    avg = synchronous_average(x, fs_hz=rec.fs_hz, speed=carrier, samples_per_rev=8192).average
    angle, depth = planet_pass_angle(avg, n_planets=3, mesh_order=73)
    truth = rec.metadata["planet0_sensor_carrier_angle_rad"] % (2 * np.pi / 3)
    assert abs(angle - truth) < 0.01 and depth > 0.1
    later, _ = planet_pass_angle(np.roll(avg, -2048), n_planets=3, mesh_order=73)
    assert abs(((later - (truth - np.pi / 2)) + np.pi / 3) % (2 * np.pi / 3) - np.pi / 3) < 0.01

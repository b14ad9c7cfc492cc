"""Synthetic ring-sensor signal of a planetary gearbox (McFadden & Smith 1985; Inalpolat & Kahraman 2009).

The model (REFERENCE-signals section 2.3), ring fixed, sun input:

1. Carrier angle from a fluctuating speed, ``f_c(t) = f_c0 (1 + a sin(2 pi f_fl t + phi))``; the sun
   (input shaft) turns (Z_s + Z_r)/Z_s times faster and carries the once-per-revolution tacho.
2. Each planet n meshes at ``sum_k A_k cos(2 pi k (Z_r theta_c + Z_r psi_n / 2 pi) + phi_k)`` (theta_c in
   revolutions), with a small amplitude modulation at the sun and planet rotation rates relative to the
   carrier (gear errors).
3. The vibration reaches the sensor through a window ``w`` of the planet's angle from the sensor: a Hann
   lobe over a floor. Summed over equally spaced planets, only carrier orders that are multiples of N survive
   (for 73 teeth: 72 and 75, not 73).
4. A local fault makes an impact on each contact, which rings the gearbox's structural resonances
   (1-10 kHz) and is weighted by the window at that instant:
   - planet tooth: meets the ring once per planet revolution relative to the carrier, and the sun half a
     revolution later (weaker path, gain 0.3); its carrier angle drifts from revolution to revolution and
     repeats after Z_p / gcd(Z_p, Z_r) revolutions (the hunting period);
   - sun tooth: meets a planet every 1/(N |f_s - f_c|);
   - ring tooth: passed by a planet N times per carrier revolution, at a fixed place.
   A missing tooth also removes most of that planet's mesh vibration while it is in contact.
5. White noise at a given SNR (relative to the healthy gear-mesh signal).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from gearfault.core.errors import InputError
from gearfault.core.validation import require_choice, require_non_negative, require_positive
from gearfault.gears.examples import thesis_rig_gearset
from gearfault.gears.kinematics import speed_ratio
from gearfault.gears.planetary import PlanetaryGearSet
from gearfault.signals import Recording, SpeedReference

#: Conditions and the default severity of each (impact amplitude relative to the first mesh harmonic).
CONDITIONS: dict[str, tuple[str, float]] = {
    "healthy": ("none", 0.0),
    "mild_pitting": ("planet", 0.25),
    "severe_pitting": ("planet", 0.6),
    "chipped_tooth": ("planet", 1.2),
    "missing_tooth": ("planet", 2.5),
    "sun_fault": ("sun", 0.6),
    "ring_fault": ("ring", 0.6),
}


@dataclass(frozen=True, slots=True)
class RigParameters:
    """Parameters of the synthetic rig (SI units).

    Parameters
    ----------
    carrier_speed_hz : float
        Mean carrier speed f_c0 [Hz], > 0 (default 6).
    fs_hz : float
        Sampling rate [Hz], > 0 (default 51.2 kHz).
    speed_fluctuation : float
        Relative amplitude a of the sinusoidal speed fluctuation [-], in [0, 0.5).
    fluctuation_hz : float
        Frequency f_fl of the speed fluctuation [Hz], > 0.
    mesh_amplitudes_m_s2 : tuple of float
        Amplitude A_k of mesh harmonic k = 1, 2, ... at the sensor, beneath it [m/s^2]; the first also
        scales the fault impacts.
    gear_error_modulation : float
        Relative depth of the amplitude modulation at the sun's and the planets' rotation rates relative
        to the carrier [-], >= 0.
    window_floor : float
        Transmission weight of a planet far from the sensor [-], >= 0 (1 beneath it).
    window_power : float
        Exponent of the Hann lobe of the transmission window [-]; larger is narrower.
    sensor_angle_rad : float
        Angular position of the sensor on the ring [rad], in the frame of the planet angles
        ``2 pi theta_c + psi_n`` (carrier angle 0 at t = 0): planet n is beneath it when they are equal.
    resonances_hz : tuple of float
        Structural resonance frequencies the impacts ring [Hz], each below the Nyquist frequency.
    resonance_damping : tuple of float
        Damping ratio of each resonance [-].
    resonance_gains : tuple of float
        Gain of each resonance in the impact response [-].
    sun_side_gain : float
        Gain of a planet-tooth impact on the sun relative to the ring [-], >= 0 (default 0.3).
    snr_db : float
        Signal-to-noise ratio of the white noise, against the power of the gear-mesh component [dB].
    mesh_phases_rad : tuple of float, optional
        Phase phi_k of each mesh harmonic [rad], one per amplitude; None draws them from the generator.

    Raises
    ------
    InputError
        When ``mesh_phases_rad`` and ``mesh_amplitudes_m_s2`` differ in length, a speed or the sampling rate
        is not positive, a fluctuation, modulation, floor or gain is negative, ``speed_fluctuation >= 0.5``,
        the three resonance tuples differ in length, or a resonance is at or above the Nyquist frequency.
    """

    carrier_speed_hz: float = 6.0
    fs_hz: float = 51200.0
    speed_fluctuation: float = 0.01
    fluctuation_hz: float = 0.5
    mesh_amplitudes_m_s2: tuple[float, ...] = (5.0, 2.0, 1.0)
    gear_error_modulation: float = 0.05
    window_floor: float = 0.05
    window_power: float = 2.0
    sensor_angle_rad: float = 0.0
    resonances_hz: tuple[float, ...] = (1800.0, 3200.0, 6500.0)
    resonance_damping: tuple[float, ...] = (0.04, 0.03, 0.02)
    resonance_gains: tuple[float, ...] = (1.0, 0.8, 0.5)
    sun_side_gain: float = 0.3
    snr_db: float = 30.0
    #: Phases of the mesh harmonics (rad); None draws them from the generator (a different gearbox per record).
    #: Fixed phases model one gearbox recorded again and again, as a monitoring study needs.
    mesh_phases_rad: tuple[float, ...] | None = None

    def __post_init__(self) -> None:
        if self.mesh_phases_rad is not None and len(self.mesh_phases_rad) != len(self.mesh_amplitudes_m_s2):
            raise InputError(
                f"mesh_phases_rad has {len(self.mesh_phases_rad)} values for {len(self.mesh_amplitudes_m_s2)} "
                "mesh harmonics: give one phase per harmonic, or None to draw them"
            )
        for key in ("carrier_speed_hz", "fs_hz", "fluctuation_hz"):
            require_positive(getattr(self, key), key)
        for key in ("speed_fluctuation", "gear_error_modulation", "window_floor", "sun_side_gain"):
            require_non_negative(getattr(self, key), key)
        if self.speed_fluctuation >= 0.5:
            raise InputError(
                f"speed_fluctuation = {self.speed_fluctuation}: must be below 0.5 (a fraction of the speed)"
            )
        if not (len(self.resonances_hz) == len(self.resonance_damping) == len(self.resonance_gains)):
            raise InputError("resonances_hz, resonance_damping and resonance_gains need the same length")
        if max(self.resonances_hz) >= self.fs_hz / 2:
            raise InputError(f"resonance at {max(self.resonances_hz)} Hz is at or above Nyquist ({self.fs_hz / 2} Hz)")


def _window(phi: np.ndarray, floor: float, power: float) -> np.ndarray:
    """Transmission-path weight of a planet at angle ``phi`` (rad) from the sensor: Hann lobe over a floor."""
    c = 0.5 * (1.0 + np.cos(np.angle(np.exp(1j * phi))))
    return floor + (1.0 - floor) * c**power


def _impacts(times: np.ndarray, weights: np.ndarray, n: int, fs: float) -> np.ndarray:
    """An impulse train on the sample grid (linear split between the two nearest samples)."""
    train = np.zeros(n)
    pos = times * fs
    i = np.floor(pos).astype(int)
    f = pos - i
    ok = (i >= 0) & (i + 1 < n)
    np.add.at(train, i[ok], weights[ok] * (1 - f[ok]))
    np.add.at(train, i[ok] + 1, weights[ok] * f[ok])
    return train


def _crossings(angle: np.ndarray, t: np.ndarray, offset: float = 0.0) -> np.ndarray:
    """Times at which a monotonic angle (in cycles) passes integers + offset."""
    a = angle - offset
    k = np.floor(a)
    idx = np.flatnonzero(np.diff(k) > 0)
    frac = (np.ceil(a[idx]) - a[idx]) / (a[idx + 1] - a[idx])
    return t[idx] + frac * (t[idx + 1] - t[idx])


def simulate_recording(
    *,
    condition: str,
    duration_s: float,
    rng: np.random.Generator,
    severity: float | None = None,
    gearset: PlanetaryGearSet | None = None,
    params: RigParameters | None = None,
    faulty_planet: int = 0,
) -> Recording:
    """One synthetic ring-top accelerometer recording.

    Parameters
    ----------
    condition : str
        One of :data:`CONDITIONS`.
    duration_s : float
        Record length [s].
    rng : numpy.random.Generator
        The only source of randomness (speed-fluctuation phase, mesh phases unless fixed, noise).
    severity : float, optional
        Impact amplitude relative to the first mesh harmonic [-], >= 0; the condition's default if None.
    gearset : PlanetaryGearSet, optional
        Default: the thesis's rig, 23/24/73 with three planets. It must have a fixed ring and a sun input.
    params : RigParameters, optional
        The rig's speeds, transmission path, resonances and noise; ``RigParameters()`` by default.
    faulty_planet : int
        Which planet carries a planet fault, 0 to N - 1 (checked for every condition).

    Returns
    -------
    Recording
        Acceleration [m/s^2] of channel ``"ring_top"``, the sun-shaft tacho waveform (5 V pulses of 10 %
        duty, one per sun revolution) and its pulse times as a ``"sun"`` :class:`SpeedReference`, and
        metadata (``synthetic = 1``, condition, severity, speeds [Hz], SNR [dB], angles [rad]).

    Raises
    ------
    InputError
        When ``condition`` is not in :data:`CONDITIONS`, ``rng`` is not a ``numpy.random.Generator``,
        ``severity`` is negative, ``duration_s`` is not positive, the gear set's ring is not fixed or its
        input is not the sun, or ``faulty_planet`` is not a planet's index.
    """
    require_choice(condition, tuple(CONDITIONS), "condition")
    if not isinstance(rng, np.random.Generator):
        raise InputError(f"rng = {rng!r}: pass a numpy.random.Generator (e.g. numpy.random.default_rng(seed))")
    g = gearset or thesis_rig_gearset()
    p = params or RigParameters()
    kind, default = CONDITIONS[condition]
    sev = default if severity is None else require_non_negative(severity, "severity")
    dur = require_positive(duration_s, "duration_s")
    if g.fixed_member != "ring" or g.input_member != "sun":
        raise InputError(f"gear set {g.name!r}: the synthetic rig models a fixed ring and a sun input")
    if not 0 <= faulty_planet < g.n_planets:
        raise InputError(f"faulty_planet = {faulty_planet}: must be in [0, {g.n_planets})")
    fs = p.fs_hz
    n = int(round(dur * fs))
    t = np.arange(n) / fs
    zp, zr, nplan = g.n_teeth_planet, g.n_teeth_ring, g.n_planets
    # 1. angles (cycles)
    phase0 = rng.uniform(0, 2 * np.pi)
    w_fl = 2 * np.pi * p.fluctuation_hz
    theta_c = p.carrier_speed_hz * (t + p.speed_fluctuation * (np.cos(phase0) - np.cos(w_fl * t + phase0)) / w_fl)
    sun_per_carrier = speed_ratio(g, "sun", "carrier")  # (Z_s + Z_r)/Z_s, ring fixed
    theta_s = theta_c * sun_per_carrier.numerator / sun_per_carrier.denominator
    theta_pc = theta_c * zr / zp  # planet relative to carrier
    psi = np.asarray(g.planet_angles)
    # 2.-3. mesh vibration per planet through the window
    if p.mesh_phases_rad is None:
        mesh_phases = rng.uniform(0, 2 * np.pi, size=len(p.mesh_amplitudes_m_s2))
    else:
        mesh_phases = np.asarray(p.mesh_phases_rad, dtype=float)
    am = 1 + p.gear_error_modulation * (np.cos(2 * np.pi * (theta_s - theta_c)) + np.cos(2 * np.pi * theta_pc))
    x_mesh = np.zeros(n)
    windows = []
    missing_gate = np.ones(n)
    if condition == "missing_tooth":
        rel = np.mod(theta_pc, 1.0)
        missing_gate = np.where(rel < 1.6 / zp, 0.2, 1.0)  # the gap silences most of that planet's mesh
    for i, ps in enumerate(psi):
        w = _window(2 * np.pi * theta_c + ps - p.sensor_angle_rad, p.window_floor, p.window_power)
        windows.append(w)
        v = np.zeros(n)
        for k, (a_k, ph) in enumerate(zip(p.mesh_amplitudes_m_s2, mesh_phases, strict=True), start=1):
            v += a_k * np.cos(2 * np.pi * k * zr * (theta_c + ps / (2 * np.pi)) + ph)
        gate = missing_gate if (condition == "missing_tooth" and i == faulty_planet) else 1.0
        x_mesh += w * v * am * gate
    # 4. impacts through the structural resonances
    amp = sev * p.mesh_amplitudes_m_s2[0]
    times = np.empty(0)
    weights = np.empty(0)
    if kind == "planet" and sev > 0:
        ring_t = _crossings(theta_pc, t)
        sun_t = _crossings(theta_pc, t, offset=0.5)
        wf = windows[faulty_planet]
        times = np.r_[ring_t, sun_t]
        weights = np.r_[np.interp(ring_t, t, wf), p.sun_side_gain * np.interp(sun_t, t, wf)]
    elif kind == "sun" and sev > 0:
        contact = _crossings(nplan * (theta_s - theta_c), t)
        # the k-th contact is with planet (k mod N); its window weights the impact
        which = np.arange(contact.size) % nplan
        weights = np.array([np.interp(tc, t, windows[j]) for tc, j in zip(contact, which, strict=True)])
        times = contact
    elif kind == "ring" and sev > 0:
        times = np.concatenate([_crossings(theta_c + ps / (2 * np.pi), t) for ps in psi])
        weights = np.full(
            times.size, _window(np.array(p.sensor_angle_rad * 0.0 + 0.3), p.window_floor, p.window_power).item()
        )
    x_fault = np.zeros(n)
    if times.size:
        import scipy.signal  # imported where used (docs/CONVENTIONS.md, Imports)

        train = _impacts(times, amp * weights, n, fs)
        tk = np.arange(int(0.02 * fs)) / fs
        kernel = sum(
            gain * np.exp(-z * 2 * np.pi * f * tk) * np.sin(2 * np.pi * f * math.sqrt(1 - z * z) * tk)
            for f, z, gain in zip(p.resonances_hz, p.resonance_damping, p.resonance_gains, strict=True)
        )
        x_fault = scipy.signal.fftconvolve(train, kernel)[:n]
    # 5. noise relative to the gear-mesh signal
    p_sig = float(np.mean(x_mesh**2))
    noise = rng.standard_normal(n) * math.sqrt(p_sig / 10 ** (p.snr_db / 10))
    x = x_mesh + x_fault + noise
    # tacho on the sun (input) shaft: a 5 V pulse of 10 % duty per revolution
    pulses = _crossings(theta_s, t)
    tacho = np.where(np.mod(theta_s, 1.0) < 0.1, 5.0, 0.0)
    first_pulse_carrier_rad = 2 * math.pi * sun_per_carrier.denominator / sun_per_carrier.numerator
    meta = {
        "synthetic": 1,
        "condition": condition,
        "severity": float(sev),
        "fault_location": kind,
        "gearset": g.name,
        "carrier_speed_hz": p.carrier_speed_hz,
        "sun_speed_hz": p.carrier_speed_hz * sun_per_carrier.numerator / sun_per_carrier.denominator,
        "speed_fluctuation": p.speed_fluctuation,
        "snr_db": p.snr_db,
        "faulty_planet": faulty_planet,
        # the sun tacho's first pulse (sun angle 1 rev from t = 0) finds the carrier at Z_s/(Z_s+Z_r) rev; planet
        # separation needs it, since planet 0 passes the sensor at carrier angle sensor_angle_rad
        "carrier_angle_at_first_pulse_rad": first_pulse_carrier_rad,
        "sensor_angle_rad": p.sensor_angle_rad,
        # what planet separation takes: the carrier angle, counted from the first pulse, at which planet 0
        # passes the sensor
        "planet0_sensor_carrier_angle_rad": p.sensor_angle_rad - first_pulse_carrier_rad,
    }
    return Recording(
        signal=x,
        fs_hz=fs,
        channel="ring_top",
        units="m s-2",
        source="synthetic",
        tacho=tacho,
        speed=SpeedReference.from_pulses(pulses, pulses_per_rev=1, shaft="sun"),
        metadata=meta,
    )


def without_noise(params: RigParameters | None = None) -> RigParameters:
    """The same parameters with the noise switched off (for tests and illustrations).

    Parameters
    ----------
    params : RigParameters, optional
        The parameters to copy; ``RigParameters()`` by default.

    Returns
    -------
    RigParameters
        A copy with ``snr_db = 300`` (noise 300 dB below the mesh signal); everything else unchanged.
    """
    return replace(params or RigParameters(), snr_db=300.0)

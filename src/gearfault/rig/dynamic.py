"""A rig driven by the dynamics: ring-top accelerometer recordings of the 23/24/73 gearbox from its planetary model.

Where :mod:`gearfault.rig.synthetic` writes down the signal a ring sensor hears (mesh harmonics, a window, impacts),
this rig computes it, in four steps:

1. **The gearbox.** The rotational planetary model (:class:`~gearfault.dynamics.planetary_rotational.\
RotationalPlanetaryModel`, N + 3 DOFs) of the rig's gear set at the operating point: a carrier speed and a load
   torque on the sun. Its mesh stiffnesses come from the tooth geometry (Kuang & Yang teeth, Hertz contact, the
   face width), their means included, phased per planet as Parker & Lin (2004) prescribe; masses and inertias
   follow the thesis's Table 4.1 where it gives them. A fault is one of the project's tooth-fault models on one
   tooth: surface damage for pitting and a chipped tip (:class:`~gearfault.gears.mesh_stiffness.SurfaceDamage`),
   a missing tooth (no contact over its engagement) or a root crack; on a planet tooth it acts on both flanks,
   the one that meets the sun and the one that meets the ring. The model is integrated with generalized-alpha at
   ``steps_per_sample`` steps per output sample and gives every mesh's force.
   The rotational model, not the 15-DOF one: it costs 1 us per step against about 7 us, so a record of 8.2 s is
   seconds, not a minute, and the translational motion that the 15-DOF model adds reaches the sensor in this rig
   through the bearing path below, which takes the pins' constraint forces.
2. **Speed and load.** Both drift slowly at random (:func:`~gearfault.rig.chain.slow_fluctuation`). The gearbox is
   simulated at the mean speed and its mesh forces are carried to the fluctuating carrier angle (the mesh forces
   are functions of the angle; a 1 % drift moves the structural resonances below by 1 %, which this neglects). The
   forces scale with the load, which the model's linearity makes exact for a load that changes slowly.
3. **The transfer path** (:mod:`gearfault.rig.transfer`): each planet's ring-mesh force round the ring to the
   sensor both ways, plus the carrier-bearing resultant of all the mesh forces, into a housing with several
   structural modes between 1 and 10 kHz. Mesh harmonics near a mode dominate the spectrum. A third, direct route
   carries the dynamic part of the ring-mesh force of a planet close to the sensor into the ring segment beneath
   it (``direct_path_gain_m_s2_per_n``, a flat, mass-controlled accelerance, falling off round the ring over
   ``direct_path_decay_rad``): the sensor hears a passing planet broadband, and the others only through the
   housing's modes.
4. **Random mesh forces.** Each ring-mesh force carries a random part (``random_force_rms_n``: surface roughness,
   friction and the oil film; white, independent per planet) that takes the same three routes. It is what a
   one-revolution TSA cannot average out completely, and what its AR model cannot predict: the innovations.
   Since a planet is heard broadband only while it passes the sensor, their variance and their colour change
   three times per carrier revolution, which is the non-stationarity that FS-TAR models (thesis chapter 7).
5. **The measurement chain** (:mod:`gearfault.rig.chain`): a tacho on the input (sun) shaft, optionally one on the
   carrier; motor-shaft orders and a line-frequency tone that the gears do not make; broadband sensor noise at an
   SNR. The record is sampled at ``fs_hz`` after an anti-alias decimation of the simulation's doubled rate.

Every record is labelled synthetic (``metadata["synthetic"] = 1``, ``metadata["rig"] = "dynamic"``).

Calibration against the thesis's measured data. The sensor's own noise is 40 dB below the gear vibration; what
the one-revolution TSA cannot average out is the machine's random vibration, 50 N RMS per ring mesh through the
three routes. With the workflow's processing (10 Hz - 10 kHz zero-phase band-pass of order 1, 8192-point TSA) the
healthy one-revolution TSA, modelled by a stationary AR(32), leaves RSS/SSS of about 3e-3, against the 1e-3 of the
thesis's FS-TAR(32) on its recordings (section 7.1.1); ``tests/rig/test_dynamic.py`` asserts the band 1e-4 to 1e-2.
The random part and the direct route together give the thesis's order grid, FS-TAR(na)[pa, pa] over eq 7.1's
basis, its interior minimum at the thesis's n_a = 32, p_a = 9 on each of the five default conditions (the periodic
basis: n_a 32-36, p_a = 7, where its functions first hold the planet-pass rate, 3 per revolution). Without them (white
sensor noise at 10 dB, the housing route alone, as this rig had before) the same grid selects a stationary AR at
its largest order. The band-pass order matters: the one-revolution TSA averages the noise down 48-fold, and an
order-4 band-pass leaves a TSA so smooth that an AR(32) predicts it to about 1e-6.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from gearfault.core.errors import InputError
from gearfault.core.validation import require_choice, require_int, require_non_negative, require_positive
from gearfault.dynamics.lin_parker import LinParkerModel
from gearfault.gears.examples import thesis_rig_gearset
from gearfault.gears.kinematics import kinematics, speed_ratio
from gearfault.gears.mesh_line import planetary_mesh_line
from gearfault.gears.mesh_stiffness import MissingTooth, SurfaceDamage, ToothCrack, ToothFault, mesh_stiffness_curve
from gearfault.gears.planetary import PlanetaryGearSet
from gearfault.rig.chain import (
    crossings,
    cumulative_angle,
    slow_fluctuation,
    tacho_waveform,
    tones,
    white_noise,
)
from gearfault.rig.transfer import HousingMode, bearing_path_force, housing_response, ring_path_weight
from gearfault.signals import Recording, SpeedReference

#: The conditions of the dynamic rig: the thesis's five (section 4.1) and a root crack, each the fault model it uses.
DYNAMIC_CONDITIONS: dict[str, str] = {
    "healthy": "none",
    "mild_pitting": "pitting",
    "severe_pitting": "pitting",
    "chipped_tooth": "chip",
    "missing_tooth": "missing",
    "root_crack": "crack",
}

#: Where a fault may sit.
LOCATIONS: tuple[str, ...] = ("planet", "sun", "ring")

#: The default housing: five structural modes between 1 and 10 kHz, 2-3 % damping (assumed: the thesis does not
#: measure the housing; the frequencies sit near mesh harmonics 7, 12, 15, 18 and 22 of the 438 Hz mesh, which
#: dominate the thesis's healthy model PSD, section 7.3).
DEFAULT_HOUSING_MODES: tuple[HousingMode, ...] = (
    HousingMode(2950.0, 0.02, 0.02, 1.5),
    HousingMode(5350.0, 0.025, 0.015, 1.0),
    HousingMode(6480.0, 0.02, 0.015, 0.8),
    HousingMode(7950.0, 0.03, 0.012, 0.65),
    HousingMode(9550.0, 0.03, 0.01, 0.55),
)


@dataclass(frozen=True)
class DynamicRigParameters:
    """Parameters of the dynamic rig (SI units; the thesis's values where it gives them, else stated assumptions).

    Parameters
    ----------
    carrier_speed_hz : float
        Mean carrier speed [Hz] (thesis: 6 Hz).
    input_torque_n_m : float
        Mean torque on the sun [N m] (assumed: the thesis does not state the load).
    fs_hz : float
        Sampling rate of the record [Hz] (thesis: 51.2 kHz).
    face_width_m : float
        Face width of every gear [m] (assumed; the pits of section 4.1 are 7 mm wide "over the face width").
    mass_sun_kg : float
        Sun mass [kg] (Table 4.1: 309 g).
    mass_planet_kg : float
        Mass of one planet [kg] (Table 4.1 prints 1816 g for the planets; taken as their total).
    mass_ring_kg : float
        Ring mass [kg] (Table 4.1: 1224 g).
    mass_carrier_kg : float
        Carrier mass [kg] (assumed).
    inertia_sun_kg_m2 : float
        Sun moment of inertia [kg m^2] (a solid disc of its mass and tip radius).
    inertia_planet_kg_m2 : float
        Planet moment of inertia [kg m^2] (likewise).
    inertia_carrier_kg_m2 : float
        Carrier moment of inertia [kg m^2] (assumed).
    inertia_ring_kg_m2 : float
        Ring moment of inertia [kg m^2] (a thin ring of its mass at its pitch radius).
    ring_support_stiffness_n_m : float
        Torsional support of the fixed ring, along its base circle [N/m].
    gear_damping_ratio : float
        Modal damping ratio of the gear train's modes [-].
    pit_width_m : float
        Width of the pits along the face [m] (thesis section 4.1: 7 mm).
    mild_pit_length_m : float
        Radial extent of the pitted band of the profile, mild pitting [m] (assumed; the thesis gives its depth,
        0.04 mm, which a surface-contact model does not see).
    severe_pit_length_m : float
        The same for severe pitting [m] (thesis depth 0.11 mm; assumed to have spread over a wider band).
    chip_width_m : float
        Width of the chipped corner along the face [m] (assumed).
    chip_height_m : float
        Radial extent of the chip, from the tip [m] (assumed).
    crack_depth_ratio : float
        Depth of the root crack over the tooth thickness [-].
    planet_fault_flanks : {"both", "ring", "sun"}
        The planet tooth's flanks a planet fault acts on.
    bearing_path_gain : float
        Weight of the carrier-bearing route against a planet beneath the sensor [-].
    direct_path_gain_m_s2_per_n : float
        Accelerance of the ring segment beneath the sensor to the dynamic ring-mesh force of a planet there
        [(m/s^2)/N] (assumed: flat, the segment's mass line).
    direct_path_decay_rad : float
        Angle round the ring over which that direct route falls by 1/e [rad] (assumed).
    random_force_rms_n : float
        RMS of the white random part of every ring-mesh force in the record's band, 0 to fs/2, independent per
        planet [N] (assumed: the calibration against the thesis's prediction error, module docstring).
    sensor_angle_rad : float
        Angle of the sensor on the ring, counter-clockwise from planet 0's position at t = 0 [rad].
    housing_modes : tuple of HousingMode
        The housing's structural modes at the sensor.
    snr_db : float
        Signal-to-noise power ratio of the sensor noise [dB].
    speed_fluctuation : float
        RMS of the slow speed fluctuation, a fraction of the mean speed [-].
    load_fluctuation : float
        RMS of the slow load fluctuation, a fraction of the mean torque [-].
    fluctuation_bandwidth_hz : float
        Bandwidth of both fluctuations [Hz].
    motor_speed_ratio : float
        Motor speed over input-shaft speed [-] (1: the motor drives the sun directly).
    motor_order_amplitudes_m_s2 : tuple of float
        Amplitudes of motor-shaft orders 1, 2, ... at the sensor [m/s^2].
    line_frequency_hz : float
        Mains frequency [Hz].
    line_amplitudes_m_s2 : tuple of float
        Amplitudes of its harmonics 1, 2, ... [m/s^2].
    carrier_tacho : bool
        Reference the record to a carrier tacho instead of the input-shaft one (both are simulated).
    steps_per_sample : int
        Integration steps per output sample (even; the simulation runs at twice ``fs_hz`` and is decimated).
    transient_s : float
        Simulated time dropped before the record starts [s] (the start from the static deflection).

    Raises
    ------
    InputError
        Naming the parameter, for a value out of its range.
    """

    carrier_speed_hz: float = 6.0
    input_torque_n_m: float = 30.0
    fs_hz: float = 51200.0
    face_width_m: float = 0.02
    mass_sun_kg: float = 0.309
    mass_planet_kg: float = 0.605
    mass_ring_kg: float = 1.224
    mass_carrier_kg: float = 1.5
    inertia_sun_kg_m2: float = 1.06e-4
    inertia_planet_kg_m2: float = 2.23e-4
    inertia_carrier_kg_m2: float = 2.7e-3
    inertia_ring_kg_m2: float = 6.5e-3
    ring_support_stiffness_n_m: float = 1.0e9
    gear_damping_ratio: float = 0.03
    pit_width_m: float = 0.007
    mild_pit_length_m: float = 0.5e-3
    severe_pit_length_m: float = 1.5e-3
    chip_width_m: float = 0.01
    chip_height_m: float = 1.2e-3
    crack_depth_ratio: float = 0.3
    planet_fault_flanks: str = "both"
    bearing_path_gain: float = 0.3
    direct_path_gain_m_s2_per_n: float = 0.1
    direct_path_decay_rad: float = 0.3
    random_force_rms_n: float = 50.0
    sensor_angle_rad: float = 0.0
    housing_modes: tuple[HousingMode, ...] = field(default=DEFAULT_HOUSING_MODES)
    snr_db: float = 40.0
    speed_fluctuation: float = 0.003
    load_fluctuation: float = 0.02
    fluctuation_bandwidth_hz: float = 0.5
    motor_speed_ratio: float = 1.0
    motor_order_amplitudes_m_s2: tuple[float, ...] = (0.3, 0.1)
    line_frequency_hz: float = 50.0
    line_amplitudes_m_s2: tuple[float, ...] = (0.1, 0.05)
    carrier_tacho: bool = False
    steps_per_sample: int = 8
    transient_s: float = 0.05

    def __post_init__(self) -> None:
        for key in (
            "carrier_speed_hz",
            "fs_hz",
            "face_width_m",
            "mass_sun_kg",
            "mass_planet_kg",
            "mass_ring_kg",
            "mass_carrier_kg",
            "inertia_sun_kg_m2",
            "inertia_planet_kg_m2",
            "inertia_carrier_kg_m2",
            "inertia_ring_kg_m2",
            "ring_support_stiffness_n_m",
            "pit_width_m",
            "mild_pit_length_m",
            "severe_pit_length_m",
            "chip_width_m",
            "chip_height_m",
            "fluctuation_bandwidth_hz",
            "motor_speed_ratio",
            "line_frequency_hz",
            "direct_path_decay_rad",
        ):
            require_positive(getattr(self, key), key)
        for key in (
            "input_torque_n_m",
            "gear_damping_ratio",
            "bearing_path_gain",
            "direct_path_gain_m_s2_per_n",
            "random_force_rms_n",
            "speed_fluctuation",
            "load_fluctuation",
            "transient_s",
        ):
            require_non_negative(getattr(self, key), key)
        require_choice(self.planet_fault_flanks, ("both", "ring", "sun"), "planet_fault_flanks")
        steps = require_int(self.steps_per_sample, "steps_per_sample", minimum=2)
        if steps % 2:
            raise InputError(f"steps_per_sample = {steps}: must be even (the simulation runs at twice fs_hz)")
        if self.speed_fluctuation >= 0.2 or self.load_fluctuation >= 0.5:
            raise InputError(
                f"speed_fluctuation = {self.speed_fluctuation}, load_fluctuation = {self.load_fluctuation}: "
                "slow drifts of a few per cent are modelled; keep them below 0.2 and 0.5"
            )
        if max(m.frequency_hz for m in self.housing_modes) >= self.fs_hz / 2:
            raise InputError(
                f"housing mode at {max(m.frequency_hz for m in self.housing_modes):g} Hz: at or above the record's "
                f"Nyquist frequency {self.fs_hz / 2:g} Hz"
            )

    def lin_parker(self, gearset: PlanetaryGearSet) -> LinParkerModel:
        """The gear train's lumped parameters for the rotational model, mean mesh stiffnesses from the geometry.

        Parameters
        ----------
        gearset : PlanetaryGearSet
            The rig's gear set.

        Returns
        -------
        LinParkerModel
            Masses [kg], inertias over squared base radii [kg], the geometric mean mesh stiffnesses [N/m] at this
            face width and the ring support [N/m] (the bearing stiffnesses, unused by the rotational model, are
            set to the mesh stiffness's order).
        """
        g = gearset
        means = [
            float(mesh_stiffness_curve(planetary_mesh_line(g, m, face_width_m=self.face_width_m)).stiffness_n_m.mean())
            for m in ("sun_planet", "planet_ring")
        ]
        return LinParkerModel(
            n_planets=g.n_planets,
            mass_carrier_kg=self.mass_carrier_kg,
            mass_ring_kg=self.mass_ring_kg,
            mass_sun_kg=self.mass_sun_kg,
            mass_planet_kg=self.mass_planet_kg,
            inertia_carrier_kg=self.inertia_carrier_kg_m2 / g.centre_distance_sun_planet_m**2,
            inertia_ring_kg=self.inertia_ring_kg_m2 / g.base_radius_ring_m**2,
            inertia_sun_kg=self.inertia_sun_kg_m2 / g.base_radius_sun_m**2,
            inertia_planet_kg=self.inertia_planet_kg_m2 / g.base_radius_planet_m**2,
            mesh_stiffness_sun_n_m=means[0],
            mesh_stiffness_ring_n_m=means[1],
            bearing_stiffness_carrier_n_m=1e8,
            bearing_stiffness_ring_n_m=1e8,
            bearing_stiffness_sun_n_m=1e8,
            bearing_stiffness_planet_n_m=1e8,
            torsional_stiffness_carrier_n_m=0.0,
            torsional_stiffness_ring_n_m=self.ring_support_stiffness_n_m,
            torsional_stiffness_sun_n_m=0.0,
            pressure_angle_sun_rad=g.pressure_angle_sun_rad,
            pressure_angle_ring_rad=g.pressure_angle_ring_rad,
        )


def tooth_fault(
    condition: str,
    *,
    location: str = "planet",
    gearset: PlanetaryGearSet | None = None,
    params: DynamicRigParameters | None = None,
    severity: float = 1.0,
    tooth: int = 0,
) -> ToothFault | None:
    """The tooth-fault model of a condition, on a tooth of the sun, a planet or the ring.

    Pitting takes ``pit_width_m`` of the face out of contact over a band of the profile centred on the gear's
    reference pitch radius (``mild_pit_length_m`` or ``severe_pit_length_m`` long); a chip takes ``chip_width_m``
    over ``chip_height_m`` from the tip; a missing tooth carries nothing; a root crack has ``crack_depth_ratio``.

    Parameters
    ----------
    condition : str
        One of :data:`DYNAMIC_CONDITIONS`.
    location : {"planet", "sun", "ring"}
        The member whose tooth is faulty.
    gearset : PlanetaryGearSet, optional
        Default: the thesis's rig.
    params : DynamicRigParameters, optional
        The fault sizes.
    severity : float
        Multiplies the fault's size [-]: the damaged width (up to the face width) or the crack depth (up to
        0.79); 0 is no fault, and a missing tooth is missing at any severity above 0.
    tooth : int
        Index of the faulty tooth.

    Returns
    -------
    ToothCrack, SurfaceDamage, MissingTooth or None
        None for "healthy" or severity 0.

    Raises
    ------
    InputError
        For an unknown condition or location, a negative severity, or a root crack on the ring (modelled on
        external teeth only).
    """
    require_choice(condition, tuple(DYNAMIC_CONDITIONS), "condition")
    require_choice(location, LOCATIONS, "fault location")
    sev = require_non_negative(severity, "severity")
    kind = DYNAMIC_CONDITIONS[condition]
    if kind == "none" or sev == 0.0:
        return None
    g = gearset or thesis_rig_gearset()
    p = params or DynamicRigParameters()
    if kind == "missing":
        return MissingTooth(tooth)
    if kind == "crack":
        if location == "ring":
            raise InputError("condition 'root_crack' on the ring: a root crack is modelled on external teeth only")
        return ToothCrack(min(p.crack_depth_ratio * sev, 0.79), tooth=tooth)
    # the operating pitch radius of the gear's mesh (the planet's with the ring)
    mesh, gear = {"sun": ("sun_planet", 1), "planet": ("planet_ring", 1), "ring": ("planet_ring", 2)}[location]
    pitch = planetary_mesh_line(g, mesh, face_width_m=p.face_width_m).pitch_radius(gear)
    width = min(sev * (p.pit_width_m if kind == "pitting" else p.chip_width_m), p.face_width_m)
    if kind == "pitting":
        half = 0.5 * (p.mild_pit_length_m if condition == "mild_pitting" else p.severe_pit_length_m)
        return SurfaceDamage(width, pitch - half, pitch + half, tooth=tooth)
    tip = getattr(g, f"tip_radius_{location}_m")
    if location == "ring":  # the ring's tip points inwards: the chip runs from its tip circle outwards
        return SurfaceDamage(width, tip, tip + p.chip_height_m, tooth=tooth)
    return SurfaceDamage(width, tip - p.chip_height_m, tip + 1e-9, tooth=tooth)


@dataclass(frozen=True)
class DynamicRecord:
    """What one record of the dynamic rig is: the condition, its length, the fault's place and size, the rig.

    Attributes
    ----------
    condition : str
        One of :data:`DYNAMIC_CONDITIONS`.
    duration_s : float
        Record length [s].
    location : {"planet", "sun", "ring"}
        The member with the faulty tooth.
    severity : float
        Multiplier of the condition's fault size [-] (:func:`tooth_fault`).
    gearset : PlanetaryGearSet
        Default: the thesis's rig, 23/24/73 with three planets.
    params : DynamicRigParameters
        The rig; default ``DynamicRigParameters()``.
    faulty_planet : int
        Which planet carries a planet fault.
    faulty_tooth : int
        Index of the faulty tooth.
    """

    condition: str
    duration_s: float
    location: str = "planet"
    severity: float = 1.0
    gearset: PlanetaryGearSet = field(default_factory=thesis_rig_gearset)
    params: DynamicRigParameters = field(default_factory=DynamicRigParameters)
    faulty_planet: int = 0
    faulty_tooth: int = 0

    def __post_init__(self) -> None:
        require_positive(self.duration_s, "duration_s")

    def fault(self) -> ToothFault | None:
        """The faulty tooth of this record (:func:`tooth_fault`); None for the healthy condition.

        Returns
        -------
        ToothFault or None
            The fault's geometry on the faulty member's tooth.
        """
        return tooth_fault(
            self.condition,
            location=self.location,
            gearset=self.gearset,
            params=self.params,
            severity=self.severity,
            tooth=self.faulty_tooth,
        )


@dataclass(frozen=True)
class DynamicRecordingParts:
    """The pieces of one dynamic-rig record before noise, for tests and figures.

    Attributes
    ----------
    time_s : ndarray, shape (n,)
        Sample times [s].
    vibration_m_s2 : ndarray, shape (n,)
        The gear vibration at the sensor, through the transfer path [m/s^2].
    extraneous_m_s2 : ndarray, shape (n,)
        Motor orders and line tones [m/s^2].
    noise_m_s2 : ndarray, shape (n,)
        Sensor noise [m/s^2].
    carrier_angle_rev : ndarray, shape (n,)
        Carrier angle [rev], in its sense of rotation.
    sun_angle_rev : ndarray, shape (n,)
        Sun (input-shaft) angle [rev].
    mesh_forces_n : ndarray, shape (2 N, n)
        Every mesh's force at the record's samples [N] (sun meshes, then ring meshes; the ring meshes' random
        part included).
    """

    time_s: np.ndarray
    vibration_m_s2: np.ndarray
    extraneous_m_s2: np.ndarray
    noise_m_s2: np.ndarray
    carrier_angle_rev: np.ndarray
    sun_angle_rev: np.ndarray
    mesh_forces_n: np.ndarray


def simulate_dynamic_parts(record: DynamicRecord, rng: np.random.Generator) -> DynamicRecordingParts:
    """Simulate one record of the dynamic rig and return its pieces (see :func:`simulate_dynamic_recording`).

    Parameters
    ----------
    record : DynamicRecord
        The condition, length, fault and rig.
    rng : numpy.random.Generator
        The only source of randomness: the fluctuations, the random mesh forces, the tones' phases and the noise,
        drawn in that order.

    Returns
    -------
    DynamicRecordingParts
        The vibration, the extraneous tones and the noise, the shaft angles and the mesh forces.

    Raises
    ------
    InputError
        For an argument out of range (naming it), or a gear set the rotational model refuses.
    """
    # The planetary model and its compiled kernels load here, not at import: the stages that read this module's
    # conditions and parameters without simulating (TSA, detection, the study's summaries) do not pay for numba.
    from gearfault.dynamics.integrators import GeneralizedAlpha
    from gearfault.dynamics.planetary_rotational import Damping, RotationalPlanetaryModel

    if not isinstance(rng, np.random.Generator):
        raise InputError(f"rng = {rng!r}: pass a numpy.random.Generator (e.g. numpy.random.default_rng(seed))")
    g, p, dur = record.gearset, record.params, record.duration_s
    fault = record.fault()
    location, faulty_planet = record.location, record.faulty_planet
    kin = kinematics(g, carrier_speed_hz=p.carrier_speed_hz)
    sun_per_carrier = speed_ratio(g, "sun", "carrier")
    over = 2
    fs_sim = p.fs_hz * over
    n_out = int(round(dur * p.fs_hz))
    t_sim = np.arange(n_out * over) / fs_sim  # real time at the simulation's rate
    # 2. slow speed and load, in real time; the gearbox is simulated in the time tau of its mean speed
    xi_speed = slow_fluctuation(rng, t_sim, bandwidth_hz=p.fluctuation_bandwidth_hz, rms=p.speed_fluctuation)
    xi_load = slow_fluctuation(rng, t_sim, bandwidth_hz=p.fluctuation_bandwidth_hz, rms=p.load_fluctuation)
    n = g.n_planets
    # white at the simulation's rate, twice the record's: sqrt(over) puts random_force_rms_n in the record's band
    rms_sim = p.random_force_rms_n * math.sqrt(over)
    random_ring = rms_sim * rng.standard_normal((n, t_sim.size)) if p.random_force_rms_n else 0.0
    f_c0 = abs(kin.carrier_speed_hz)
    theta_c = cumulative_angle(f_c0 * (1.0 + xi_speed), t_sim, start_rev=f_c0 * p.transient_s)
    tau = theta_c / f_c0
    # 1. the gearbox at its mean speed, from the static deflection
    h = 1.0 / (p.fs_hz * p.steps_per_sample)
    every = p.steps_per_sample // over
    t_end = float(tau[-1]) + 4.0 / fs_sim
    model = RotationalPlanetaryModel(
        g,
        p.lin_parker(g),
        sun_speed_hz=abs(kin.sun_speed_hz),
        input_torque_n_m=p.input_torque_n_m,
        damping=Damping("modal", p.gear_damping_ratio),
        sun_fault=fault if location == "sun" else None,
        planet_fault=fault if location == "planet" else None,
        ring_fault=fault if location == "ring" else None,
        faulty_planet=faulty_planet,
        face_width_m=p.face_width_m,
        planet_fault_flanks=p.planet_fault_flanks,
        max_mesh_periods=int(math.ceil(t_end * kin.mesh_frequency_hz)) + 2,
    )
    solution = model.simulate(duration_s=t_end, method=GeneralizedAlpha(step_s=h, tol=1e-10), output_every=every)
    forces_tau = model.mesh_forces(solution)
    import scipy.interpolate  # imported where used (docs/CONVENTIONS.md, Imports)
    import scipy.signal

    spline = scipy.interpolate.make_interp_spline(solution.time_s, forces_tau.T, k=3)
    forces = spline(tau).T * (1.0 + xi_load)
    forces[n:] += random_ring
    # 3. round the ring and through the bearings, into the housing; the segment beneath the sensor directly
    sense = 1.0 if kin.carrier_speed_hz > 0 else -1.0
    psi = np.asarray(g.planet_angles)[:, None]
    angle_from_sensor = psi + sense * 2 * math.pi * theta_c[None, :] - p.sensor_angle_rad
    bearing = bearing_path_force(
        forces[:n],
        forces[n:],
        angle_from_sensor,
        pressure_angle_sun_rad=g.pressure_angle_sun_rad,
        pressure_angle_ring_rad=g.pressure_angle_ring_rad,
    )
    per_mode = [
        np.sum(ring_path_weight(angle_from_sensor, decay_rad=mode.path_decay_rad) * forces[n:], axis=0)
        + p.bearing_path_gain * bearing
        for mode in p.housing_modes
    ]
    accel = housing_response(per_mode, fs_hz=fs_sim, modes=p.housing_modes)
    if p.direct_path_gain_m_s2_per_n:
        dynamic_ring = forces[n:] - forces[n:].mean(axis=1, keepdims=True)  # the static load is no acceleration
        near = ring_path_weight(angle_from_sensor, decay_rad=p.direct_path_decay_rad)
        accel += p.direct_path_gain_m_s2_per_n * np.sum(near * dynamic_ring, axis=0)
    vibration = scipy.signal.decimate(accel, over, ftype="fir", zero_phase=True)
    t = t_sim[::over]
    # 4. the measurement chain
    theta_s = theta_c * float(sun_per_carrier)
    extraneous = tones(rng, theta_s[::over] * p.motor_speed_ratio, p.motor_order_amplitudes_m_s2) + tones(
        rng, p.line_frequency_hz * t, p.line_amplitudes_m_s2
    )
    noise = white_noise(rng, vibration, snr_db=p.snr_db)
    return DynamicRecordingParts(
        time_s=t,
        vibration_m_s2=vibration,
        extraneous_m_s2=extraneous,
        noise_m_s2=noise,
        carrier_angle_rev=theta_c[::over],
        sun_angle_rev=theta_s[::over],
        mesh_forces_n=forces[:, ::over],
    )


def simulate_dynamic_recording(
    *,
    condition: str,
    duration_s: float,
    rng: np.random.Generator,
    location: str = "planet",
    severity: float = 1.0,
    gearset: PlanetaryGearSet | None = None,
    params: DynamicRigParameters | None = None,
    faulty_planet: int = 0,
    faulty_tooth: int = 0,
) -> Recording:
    """One ring-top accelerometer recording of the dynamic rig (see the module docstring).

    Parameters
    ----------
    condition, duration_s, rng, location, severity, gearset, params, faulty_planet, faulty_tooth
        The fields of :class:`DynamicRecord` (the condition, the record's length [s], where the fault sits and its
        size, the gear set, the rig, the faulty planet and tooth; None for the default gear set and rig) and the
        random generator, as for :func:`simulate_dynamic_parts`.

    Returns
    -------
    Recording
        Acceleration [m/s^2] with the input-shaft tacho (or the carrier's, with ``carrier_tacho``), its pulse times
        and metadata (``synthetic = 1``, ``rig = "dynamic"``, condition, fault, speeds, the sensor's carrier angle).

    Raises
    ------
    InputError
        For an argument out of range, naming it.
    """
    g, p = gearset or thesis_rig_gearset(), params or DynamicRigParameters()
    record = DynamicRecord(condition, duration_s, location, severity, g, p, faulty_planet, faulty_tooth)
    parts = simulate_dynamic_parts(record, rng)
    x = parts.vibration_m_s2 + parts.extraneous_m_s2 + parts.noise_m_s2
    shaft, angle = ("carrier", parts.carrier_angle_rev) if p.carrier_tacho else ("sun", parts.sun_angle_rev)
    pulses = crossings(angle, parts.time_s)
    if pulses.size < 2:
        raise InputError(f"duration_s = {duration_s:g} s: too short for two tacho pulses on the {shaft} shaft")
    kin = kinematics(g, carrier_speed_hz=p.carrier_speed_hz)
    sense = 1.0 if kin.carrier_speed_hz > 0 else -1.0
    # the carrier angle (in its sense of rotation, from the first pulse) at which planet 0 passes the sensor
    first = float(np.interp(pulses[0], parts.time_s, parts.carrier_angle_rev))
    at_sensor = (sense * (p.sensor_angle_rad - g.planet_angles[0]) / (2 * math.pi)) % 1.0
    fault = record.fault()
    meta = {
        "synthetic": 1,
        "rig": "dynamic",
        "condition": condition,
        "severity": float(severity) if fault is not None else 0.0,
        "fault_location": location if fault is not None else "none",
        "fault_model": type(fault).__name__ if fault is not None else "none",
        "gearset": g.name,
        "carrier_speed_hz": p.carrier_speed_hz,
        "sun_speed_hz": p.carrier_speed_hz * float(speed_ratio(g, "sun", "carrier")),
        "speed_fluctuation": p.speed_fluctuation,
        "load_fluctuation": p.load_fluctuation,
        "input_torque_n_m": p.input_torque_n_m,
        "snr_db": p.snr_db,
        "faulty_planet": faulty_planet,
        "sensor_angle_rad": p.sensor_angle_rad,
        "planet0_sensor_carrier_angle_rad": 2 * math.pi * ((at_sensor - first) % 1.0),
        # planet n passes the sensor -sense * psi_n after planet 0 in carrier angle (psi counter-clockwise): planet
        # separation, which takes planet n to pass psi_n before planet 0, needs the angles times this sign
        "planet_angles_sign": sense,
    }
    return Recording(
        signal=x,
        fs_hz=p.fs_hz,
        channel="ring_top",
        units="m s-2",
        source="synthetic",
        tacho=tacho_waveform(angle),
        speed=SpeedReference.from_pulses(pulses, pulses_per_rev=1, shaft=shaft),
        metadata=meta,
    )


def without_noise(params: DynamicRigParameters | None = None) -> DynamicRigParameters:
    """The same rig without sensor noise, tones or fluctuations (for tests and illustrations).

    Parameters
    ----------
    params : DynamicRigParameters, optional
        The rig to quiet; the default rig if None.

    Returns
    -------
    DynamicRigParameters
        A copy with SNR 300 dB, no random mesh forces, no extraneous tones and no speed or load fluctuation.
    """
    return replace(
        params or DynamicRigParameters(),
        snr_db=300.0,
        random_force_rms_n=0.0,
        motor_order_amplitudes_m_s2=(),
        line_amplitudes_m_s2=(),
        speed_fluctuation=0.0,
        load_fluctuation=0.0,
    )

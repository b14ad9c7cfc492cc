"""The built-in synthetic test rigs: ring-top accelerometer recordings of a planetary gearbox.

Every recording they make is labelled synthetic (``metadata["synthetic"] = 1``) and carries an input-shaft tacho,
so that the signal-processing and diagnosis layers can be run and tested without measured data. Two rigs:

- the **analytic** rig (:mod:`gearfault.rig.synthetic`) writes down what a ring sensor hears: mesh harmonics
  through a transmission window, gear-error modulation, fault impacts that ring the structure, and noise;
- the **dynamic** rig (:mod:`gearfault.rig.dynamic`) computes it: the rotational planetary model with the
  project's tooth-fault models gives the mesh forces, a transfer path (:mod:`gearfault.rig.transfer`: round the
  ring, through the bearings, into a modal housing) takes them to the sensor, and a measurement chain
  (:mod:`gearfault.rig.chain`) adds drifting speed and load, tachos, extraneous tones and noise.

Names are imported lazily (PEP 562): the analytic rig does not pay for the dynamic one's numba.

Analytic rig (synthetic)
------------------------
simulate_recording
    One recording of a condition at a severity, from an explicit ``numpy.random.Generator``.
CONDITIONS
    The conditions it knows: the thesis's five (planet faults) plus local sun and ring faults, each with
    its fault location and default severity.
RigParameters
    Speeds [Hz], sampling rate, mesh amplitudes [m/s^2], transmission window, resonances and SNR [dB].
without_noise
    The same parameters with the noise switched off.

Dynamic rig (dynamic)
---------------------
simulate_dynamic_recording, simulate_dynamic_parts, DynamicRecord, DynamicRecordingParts
    One recording of a condition, and its pieces before noise (vibration, tones, noise, angles, mesh forces) for
    a record's specification.
DYNAMIC_CONDITIONS, LOCATIONS
    Its conditions (the thesis's five and a root crack, each a tooth-fault model) and where a fault may sit.
DynamicRigParameters, DEFAULT_HOUSING_MODES
    Its parameters (gearbox, fault sizes, transfer path, measurement chain) and the default housing modes.
tooth_fault
    The tooth-fault model of a condition on a sun, planet or ring tooth.

Transfer path (transfer)
------------------------
HousingMode
    One structural mode at the sensor: frequency [Hz], damping, accelerance gain [(m/s^2)/N], ring-path decay.
ring_path_weight, bearing_path_force, housing_response
    The weight round the ring both ways, the carrier-bearing resultant along the sensor's axis [N], and the
    housing's acceleration [m/s^2] under the forces reaching each mode.

Measurement chain (chain)
-------------------------
slow_fluctuation, cumulative_angle
    A slow random drift of speed or load, and the angle [rev] a shaft turns through at a sampled speed.
crossings, tacho_waveform
    Pulse times [s] of whole revolutions, and a once-per-revolution tacho waveform [V].
tones, white_noise
    Harmonics of a rotating or electrical source, and broadband noise at an SNR [dB].

Blind trial of the calibrated diagnosis (blind; exported here)
--------------------------------------------------------------
BlindTrial, run_blind_trial, BlindTrialResult
    A trial's size and what it hides, and its scores: AUC, localisation accuracy and false-alarm rate of the
    calibrated chain on records whose sensor angle, start angle and mean speed the workflow is not told; the
    baseline may come from the other rig (a transfer trial).
blind_baseline, BlindBaseline, blind_records, BlindRecords
    One rig's calibrated healthy baseline (sensor angle estimated), and its later healthy and faulty records.
assess_blind_records, blind_plan, blind_later_record
    A rig's later records drawn one at a time and assessed against several baselines; the plan of later records,
    and one record of it.
hidden_gearbox, HiddenGearbox, blind_recording, BLIND_RIGS
    What a rig's gearbox hides, and one cropped record of it.
"""

from __future__ import annotations

from gearfault.core.lazy import lazy_exports

_EXPORTS = {
    "CONDITIONS": "gearfault.rig.synthetic",
    "RigParameters": "gearfault.rig.synthetic",
    "simulate_recording": "gearfault.rig.synthetic",
    **{
        name: "gearfault.rig.dynamic"
        for name in (
            "DEFAULT_HOUSING_MODES",
            "DYNAMIC_CONDITIONS",
            "DynamicRecord",
            "DynamicRecordingParts",
            "DynamicRigParameters",
            "LOCATIONS",
            "simulate_dynamic_parts",
            "simulate_dynamic_recording",
            "tooth_fault",
        )
    },
    "HousingMode": "gearfault.rig.transfer",
    **{
        name: "gearfault.rig.blind"
        for name in (
            "BLIND_RIGS",
            "BlindBaseline",
            "BlindRecords",
            "BlindTrial",
            "BlindTrialResult",
            "HiddenGearbox",
            "assess_blind_records",
            "blind_later_record",
            "blind_plan",
            "blind_baseline",
            "blind_recording",
            "blind_records",
            "hidden_gearbox",
            "run_blind_trial",
        )
    },
}
__all__, __getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)

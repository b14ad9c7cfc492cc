"""The built-in synthetic test rig: ring-top accelerometer signals of a planetary gearbox.

Every recording it makes is labelled synthetic (``metadata["synthetic"] = 1``). The model (module
:mod:`gearfault.rig.synthetic`) turns a gear set (:mod:`gearfault.gears`) and a set of rig parameters into a
:class:`~gearfault.signals.Recording` with a sun-shaft tacho, so that the signal-processing and diagnosis
layers can be run and tested without measured data.

Recordings
----------
simulate_recording
    One recording of a condition at a severity, from an explicit ``numpy.random.Generator``.
CONDITIONS
    The conditions it knows: the thesis's five (planet faults) plus local sun and ring faults, each with
    its fault location and default severity.

Rig parameters
--------------
RigParameters
    Speeds [Hz], sampling rate, mesh amplitudes [m/s^2], transmission window, resonances and SNR [dB].
without_noise
    The same parameters with the noise switched off.
"""

from gearfault.rig.synthetic import CONDITIONS, RigParameters, simulate_recording

__all__ = ["CONDITIONS", "RigParameters", "simulate_recording"]

"""The built-in synthetic test rig: ring-top accelerometer signals of a planetary gearbox.

Every recording it makes is labelled synthetic (``metadata["synthetic"] = 1``).

Public API
----------
simulate_recording
    One recording of a condition at a severity, from an explicit ``numpy.random.Generator``.
CONDITIONS
    The conditions it knows: the thesis's five (planet faults) plus local sun and ring faults.
"""

from gearfault.rig.synthetic import CONDITIONS, RigParameters, simulate_recording

__all__ = ["CONDITIONS", "RigParameters", "simulate_recording"]

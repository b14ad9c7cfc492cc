"""Gear-set geometry, kinematics and mesh phasing.

Public API
----------
PlanetaryGearSet
    Frozen, validated description of a planetary gear set.
kinematics
    Speeds, mesh and fault frequencies and hunting periods from one speed.
KinematicsResult
    Result of :func:`kinematics`.
mesh_phasing
    gamma_sn, gamma_rn and gamma_rs (Parker & Lin 2004; thesis eqs 3.54-3.70).
MeshPhasingResult
    Result of :func:`mesh_phasing`.
examples
    The thesis's two gear sets, :func:`~gearfault.gears.examples.thesis_simulation_gearset`
    and :func:`~gearfault.gears.examples.thesis_rig_gearset`.
"""

from gearfault.gears import examples
from gearfault.gears.kinematics import KinematicsResult, kinematics
from gearfault.gears.phasing import MeshPhasingResult, all_configurations, mesh_phasing
from gearfault.gears.planetary import PlanetaryGearSet

__all__ = [
    "KinematicsResult",
    "MeshPhasingResult",
    "PlanetaryGearSet",
    "all_configurations",
    "examples",
    "kinematics",
    "mesh_phasing",
]

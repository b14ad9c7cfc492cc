"""Gear-set geometry, kinematics and mesh phasing.

A :class:`PlanetaryGearSet` (or a :class:`~gearfault.gears.spur_pair.SpurPair`) describes the gears; the
involute helpers of :mod:`~gearfault.gears.geometry` serve both. From a gear set, :func:`kinematics` gives speeds
and characteristic frequencies, :func:`mesh_phasing` the relative phases of the planet meshes, and
:mod:`~gearfault.gears.mesh_stiffness` the time-varying mesh stiffness of a spur pair or, through
:func:`~gearfault.gears.mesh_line.planetary_mesh_line`, of a planetary mesh, with a tooth crack or a pit as the
fault. This is a science layer: it imports only from :mod:`gearfault.core`. The package re-exports the names of
``__all__``; the others are imported from their modules.

Gear sets
---------
PlanetaryGearSet
    Frozen, validated description of a planetary gear set.
Member, Direction
    The literal types of a member ("sun", "carrier", "ring") and a sense of rotation ("cw", "ccw").
CONCENTRICITY_RTOL, BASE_PITCH_RTOL
    Relative tolerances on the two centre distances and on the three base pitches of a set.
profile_shifts
    Profile-shift sums implied by a set's operating pressure angles.
SpurPair
    An external spur-gear pair (pinion 1 drives gear 2), from a module and profile shifts.
parey_2006_pair
    The spur pair of Parey et al. (2006), thesis Table 3.3.

Involute geometry
-----------------
involute, inverse_involute
    ``inv(a) = tan(a) - a`` and its inverse by Newton iteration (angles in rad).
roll_length
    Length of the line of action from the base tangent point to the tip circle (m).
base_pitch
    Base pitch ``2 pi r_b / Z`` (m).
thickness_at_radius, base_thickness_from_pitch
    Circular tooth thickness at a radius from that on the base circle, and the base thickness from a pitch
    circle's (m).

Kinematics
----------
kinematics
    Speeds, mesh and fault frequencies and hunting periods from one speed.
KinematicsResult
    Result of :func:`kinematics`.
SHAFTS
    The shaft names :func:`speed_ratio` knows.
speed_ratio
    Exact speed ratio of two shafts (a Fraction), from the tooth numbers.
planet_rotation_relative_to_carrier
    Sense ("cw" or "ccw") of the planets' spin relative to the carrier.
long_average_cycles
    Cycles per K-revolution record at which a planetary TSA's model varies.

Mesh phasing
------------
mesh_phasing
    gamma_sn, gamma_rn and gamma_rs (Parker & Lin 2004; thesis eqs 3.54-3.70).
MeshPhasingResult
    Result of :func:`mesh_phasing`.
all_configurations
    :func:`mesh_phasing` for the 12 arrangements of thesis Table 3.4.
contact_geometry, ContactGeometry
    The lengths along the two lines of action of eqs 3.62-3.69 (m), and their record.
gamma_rs_tooth_angle
    gamma_rs from the planet's flank angles, an independent check of the geometric route.
dec, wrap01
    Signed decimal part ``x - trunc(x)`` and ``x`` modulo 1.
BasePitchChoice, Variant
    Literal types: whose base pitch to use, and the "corrected" or "thesis" computation.
CONTACT_PROGRESSION, TABLE_3_4_PLANET_ROTATION
    Thesis Table 3.4: contact progression by (fixed, input) member, and the printed planet sense of rotation.

Mesh stiffness
--------------
mesh_stiffness_curve, MeshStiffnessCurve
    Mesh stiffness over one pinion revolution (N/m), summing the pairs in contact, and its record.
FourierStiffness
    Fourier series of a healthy stiffness curve over one mesh period, callable at pinion angles.
pair_stiffness
    Stiffness of one tooth pair at a contact position (N/m), eqs 3.32-3.35.
contact_positions
    Position on the line of action of every pinion tooth at given pinion angles (m).
kuang_yang_coefficients, tooth_stiffness_per_width, KY_UNIT_N_M2
    Kuang & Yang's tooth-stiffness fit (eqs 3.27-3.31), per unit face width (N/m^2), and its unit in N/m^2.
hertz_stiffness_per_width
    Hertzian contact stiffness per unit width (N/m^2), eq 3.26.
MeshLine, Mesh, planetary_mesh_line
    A planetary mesh as a line of action with the :class:`~gearfault.gears.spur_pair.SpurPair` interface, the
    mesh names ("sun_planet", "planet_sun", "planet_ring") and the builder from a gear set.

Tooth faults
------------
ToothFault
    Any local tooth fault that the mesh-stiffness model takes: a crack, surface damage or a missing tooth.
ToothCrack, chondros_j
    A root crack on one pinion tooth (Chondros's cracked-beam spring, eq 3.46) and its compliance J(a/h).
SurfaceDamage, MissingTooth
    Part of a tooth's face width out of contact over a band of its profile (pitting, a chip), and a missing tooth.
faulty_pair_stiffness
    Stiffness (N/m) of the tooth pair that holds the faulty tooth, on either gear of the pair.
ToothPitting, decaying_pulse
    A pit on one pinion flank and the decaying sinusoidal force pulse x(t) it adds (eqs 3.43-3.45).

The thesis's gear sets
----------------------
examples
    The thesis's two gear sets, :func:`~gearfault.gears.examples.thesis_simulation_gearset`
    and :func:`~gearfault.gears.examples.thesis_rig_gearset`.
thesis_simulation_gearset, THESIS_PLANET_BASE_THICKNESS_M
    Table 3.5, 28/36/100, and its printed planet base thickness (m).
thesis_rig_gearset, THESIS_RIG_MODULE_M
    Table 4.1, 23/24/73, and the module assumed for it (m).
PRINTED_CONSTANTS, PrintedConstant
    Every kinematic constant the thesis prints for the two sets, and its record.
compare_printed_constants, PrintedComparison, CONSISTENCY_RTOL
    Each printed constant beside its computed value, the row, and the default tolerance.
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

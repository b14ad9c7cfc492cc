"""Lumped-parameter dynamic models of gear systems, their time integration and their modal analysis.

The physics layer between the gear geometry (:mod:`gearfault.gears`, which supplies the mesh stiffness) and the
stages that simulate vibration signals. Three models: the six-DOF spur pair (:mod:`~gearfault.dynamics.spur`,
fixed-step RK4), the purely rotational planetary model and the fifteen-DOF nonlinear planetary model. The two
planetary models share the Lin & Parker parameters, the phased mesh excitation and one generalized-alpha
integrator; the linear Lin & Parker model is the reference for their modal checks. The package namespace exports
:class:`LinParkerModel`, :func:`lin_parker_1999_example`, :func:`modal_analysis`, :class:`ModalResult` and
:func:`classify_modes`; import the other names from their modules. The private modules hold the compiled LU
solver of the step loops and the progress hook (``_progress.progress_hook``) the stages install.

Time integration (integrators, linear_systems)
----------------------------------------------
GeneralizedAlpha
    The generalized-alpha scheme: spectral radius rho_inf, step [s], Newton tolerance and iteration limit.
TimeIntegration
    A sampled solution (times [s], displacement, velocity, acceleration) with the integrator's statistics.
ConvergenceError
    Raised when the Newton iteration of a step does not converge.
ResidualKernel, RESIDUAL_SIGNATURE, ITERATION_MATRIX_SIGNATURE
    A model's compiled residual and the data it reads; the numba signatures of a residual and an iteration matrix.
no_iteration_matrix
    The placeholder iteration matrix of a kernel that uses finite differences.
integrate, integrate_reference
    The compiled step loop over a residual kernel, and the same algorithm in numpy over Python callables.
checked_initial_state
    Initial displacement and velocity as float copies, checked for shape and finiteness.
LinearTimeVaryingSystem
    ``M a + C(t) v + K(t) d = f`` with periodic spring-stiffness tables [N/m].
integrate_linear, linear_systems.Engine
    Integrate a linear time-varying system with the compiled loop ("numba") or the numpy reference ("numpy").

Lin & Parker model and modal analysis (lin_parker, modal, reference)
--------------------------------------------------------------------
LinParkerModel, CENTRAL_MEMBERS
    Linear planetary model of Lin & Parker (1999), its central members carrier, ring and sun.
lin_parker_1999_example
    Their published example system.
LinearModel
    What :func:`modal_analysis` needs: mass and stiffness matrices and DOF labels.
modal_analysis, ModalResult
    Natural frequencies [Hz], mass-normalised shapes and mode classification, and its result.
classify_modes, ModeType
    Rotational, translational or planet mode (else "mixed") from the shape, and the three mode types.
lab_coord
    The coordinate part of a DOF label (``"sun.x" -> "x"``).
LIN_PARKER_1999_TABLE_2, THESIS_TABLE_3_2_COMPUTED
    Published natural frequencies [Hz] of the example system, and the thesis's irreproducible ones (E-LP-2).

Planetary models (mesh_excitation, planetary_rotational, planetary_nonlinear)
-----------------------------------------------------------------------------
PlanetaryMeshExcitation, StiffnessForm, PlanetFlanks
    Phased, time-varying mesh stiffness [N/m] of every mesh, with an optional fault on a sun, planet or ring
    tooth (on the planet's sun flank, ring flank or both); geometric or Fourier.
pitch_referenced_curve, gear_tooth_ratio
    Mesh stiffness over one revolution of gear 1, referenced to a pitch-point contact, and the faulty-to-healthy
    ratio over one tooth cycle of either gear.
validate_planetary_model
    The checks both planetary models make of their gear set, operating point and tooth faults.
RotationalPlanetaryModel, ROTATIONAL_DEFAULT_STEP_S
    Purely rotational planetary model (N + 3 DOFs), a linear time-varying system, and its default step [s].
Damping, DampingModel
    Its damping: constant modal ratio, stiffness- or mass-proportional.
NonlinearPlanetaryModel, NONLINEAR_DEFAULT_STEP_S, REFRESH_EVERY
    Fifteen-DOF nonlinear planetary model with translations, integrated through its compiled residual and its
    analytic iteration matrix; its default step [s], and the steps between refreshes of that matrix.
lin_parker_clamped_ring
    Lin & Parker mass and stiffness matrices with the ring's DOFs removed, for validation.

Spur pair (spur)
----------------
SpurModel, SpurModelParams
    Six-DOF nonlinear spur-pair model (Parey et al. 2006) with backlash, crack and pitting, and its parameters.
SpurResponse, DOF_LABELS
    The named channels of a spur simulation, and the names of its six DOFs.
spur.Engine
    The spur model's kernels: compiled ("numba") or the same code uncompiled ("python").
"""

from gearfault.dynamics.lin_parker import LinParkerModel, lin_parker_1999_example
from gearfault.dynamics.modal import ModalResult, classify_modes, modal_analysis

__all__ = ["LinParkerModel", "ModalResult", "classify_modes", "lin_parker_1999_example", "modal_analysis"]

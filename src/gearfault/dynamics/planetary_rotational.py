"""Purely rotational planetary model with time-varying, phased mesh stiffness and local tooth faults
(thesis section 3.2.2).

It is the Lin & Parker (1999) model of :mod:`gearfault.dynamics.lin_parker`
with every translation constrained: the planet pins move with the carrier
(eta_n = u_c, zeta_n = 0), so the mesh deflections are

    delta_sn = u_s + u_n - u_c cos(a_s),   delta_rn = u_r - u_n - u_c cos(a_r),

with ``u = r theta`` (base radii; the carrier's r is the planet-centre radius)
and DOFs ``[u_c, u_r, u_s, u_1 .. u_N]`` (N + 3; six for three planets, as in
the thesis). The carrier's mass includes the planets' translation, I_c/r_c**2 + N m_p.
The ring is held by its torsional support k_ru (fixed ring); the sun is driven
by a torque and the carrier carries the balancing load torque.

Its mesh stiffnesses are the phased, time-varying tables of
:class:`~gearfault.dynamics.mesh_excitation.PlanetaryMeshExcitation`, with an optional root crack on a sun or
a planet tooth.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
import scipy.linalg

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import require_choice, require_int, require_non_negative, require_positive
from gearfault.dynamics.integrators import GeneralizedAlpha, TimeIntegration
from gearfault.dynamics.lin_parker import LinParkerModel
from gearfault.dynamics.linear_systems import LinearTimeVaryingSystem, integrate_linear
from gearfault.dynamics.mesh_excitation import (
    PlanetaryMeshExcitation,
    PlanetFlanks,
    StiffnessForm,
    validate_planetary_model,
)
from gearfault.gears.kinematics import KinematicsResult, kinematics
from gearfault.gears.mesh_stiffness import ToothFault
from gearfault.gears.planetary import PlanetaryGearSet

DampingModel = Literal["modal", "stiffness", "mass"]

#: Default generalized-alpha step [s]: the largest step of 5 us / 2^k whose acceleration output has <= 1 % RMS
#: error on every DOF against scipy's DOP853 (rtol 1e-9) after the start transient, on the thesis's
#: simulation gear set: 0.54 % at 0.625 us, 2.2 % at 1.25 us, 37 % at 5 us. The sun is worst: its 11.2 kHz mode,
#: damped 2 %, amplifies the step's frequency error. ``tests/dynamics/test_planetary.py`` asserts it.
ROTATIONAL_DEFAULT_STEP_S = 6.25e-7


@dataclass(frozen=True, slots=True)
class Damping:
    """Damping model: a constant modal ratio, stiffness-proportional (C = beta K(t)) or mass-proportional (C = alpha M).

    ``ratio`` is the modal damping ratio for "modal"; for "stiffness" and "mass"
    the proportionality constant is chosen so that the mode at ``reference_hz``
    has that ratio (beta = 2 zeta / w, alpha = 2 zeta w).

    Parameters
    ----------
    model : {"modal", "stiffness", "mass"}
        The damping model; default "modal".
    ratio : float
        Damping ratio zeta [-] (>= 0); default 0.02.
    reference_hz : float
        Frequency at which a proportional model has the ratio ``ratio`` [Hz] (> 0); unused by "modal".

    Raises
    ------
    InputError
        If ``model`` is not one of the three, ``ratio`` is negative or ``reference_hz`` is not positive.
    """

    model: DampingModel = "modal"
    ratio: float = 0.02
    reference_hz: float = 1000.0

    def __post_init__(self) -> None:
        require_choice(self.model, ("modal", "stiffness", "mass"), "damping model")
        require_non_negative(self.ratio, "damping ratio")
        require_positive(self.reference_hz, "damping reference_hz")

    def describe(self) -> str:
        """One line for artefacts.

        Returns
        -------
        str
            The damping model, its ratio and, for a proportional model, the reference frequency in Hz.
        """
        if self.model == "modal":
            return f"constant modal damping ratio {self.ratio:g} on the mean-stiffness modes"
        if self.model == "stiffness":
            return f"stiffness-proportional C = beta K(t), ratio {self.ratio:g} at {self.reference_hz:g} Hz"
        return f"mass-proportional C = alpha M, ratio {self.ratio:g} at {self.reference_hz:g} Hz"


@dataclass(frozen=True)
class RotationalPlanetaryModel:
    """The purely rotational planetary model (see the module docstring).

    The speed, faults and the fields from ``faulty_planet`` on define its mesh excitation
    (:class:`PlanetaryMeshExcitation`, :attr:`excitation`).

    Parameters
    ----------
    gearset : PlanetaryGearSet
        Geometry and arrangement (ring fixed, sun input).
    params : LinParkerModel
        Masses, inertias, mean mesh stiffnesses, ring support and pressure
        angles (the translational stiffnesses are not used).
    sun_speed_hz : float
        Sun speed [Hz] (> 0).
    input_torque_n_m : float
        Torque on the sun [N m] (>= 0); the carrier carries the balancing load.
    damping : Damping
        Modal, stiffness- or mass-proportional damping.
    sun_fault : ToothCrack, SurfaceDamage or MissingTooth, optional
        Local fault on a sun tooth.
    planet_fault : ToothCrack, SurfaceDamage or MissingTooth, optional
        Local fault on a tooth of planet ``faulty_planet``; on the flanks ``planet_fault_flanks`` names (the
        thesis's planet crack opens on the sun side and reduces that planet's sun-mesh stiffness, section 3.2.3).
    faulty_planet : int
        Zero-based index of the planet that carries ``planet_fault``.
    stiffness_form : {"geometry", "fourier"}
        Mesh stiffness as computed from the geometry, or as its Fourier series (the thesis's form).
    n_harmonics : int
        Mesh harmonics that series keeps besides the mean (>= 1; the thesis's 15).
    points_per_mesh : int
        Points of the stiffness tables per mesh period (>= 16).
    face_width_m : float
        Face width of the tooth-stiffness shape [m] (the curve is scaled to the mean stiffness).
    ring_fault : SurfaceDamage or MissingTooth, optional
        Local fault on a ring tooth.
    planet_fault_flanks : {"sun", "ring", "both"}
        The planet tooth's flanks the planet fault acts on.
    max_mesh_periods : int, optional
        Cap on the stiffness tables' length in mesh periods (:class:`PlanetaryMeshExcitation`); a ring fault makes
        them lcm(Z_s, Z_p, Z_r) mesh periods long, which a short simulation does not need.

    Raises
    ------
    InputError
        If :func:`~gearfault.dynamics.mesh_excitation.validate_planetary_model` refuses the gear set, operating point
        or faults, ``stiffness_form`` is neither "geometry" nor "fourier", or ``n_harmonics`` is not an integer >= 1.
    """

    gearset: PlanetaryGearSet
    params: LinParkerModel
    sun_speed_hz: float = 6.0
    input_torque_n_m: float = 100.0
    damping: Damping = field(default_factory=Damping)
    sun_fault: ToothFault | None = None
    planet_fault: ToothFault | None = None
    faulty_planet: int = 0
    stiffness_form: StiffnessForm = "geometry"
    n_harmonics: int = 15
    points_per_mesh: int = 64
    face_width_m: float = 0.02
    ring_fault: ToothFault | None = None
    planet_fault_flanks: PlanetFlanks = "sun"
    max_mesh_periods: int | None = None

    def __post_init__(self) -> None:
        validate_planetary_model(self)
        require_choice(self.stiffness_form, ("geometry", "fourier"), "stiffness_form")
        require_int(self.n_harmonics, "n_harmonics", minimum=1)

    @property
    def kin(self) -> KinematicsResult:
        """Kinematics at the model's sun speed."""
        return kinematics(self.gearset, sun_speed_hz=self.sun_speed_hz)

    @property
    def n_dof(self) -> int:
        """N + 3."""
        return self.gearset.n_planets + 3

    @property
    def dof_labels(self) -> tuple[str, ...]:
        """``carrier.u``, ``ring.u``, ``sun.u``, ``planet1.u`` ..."""
        return ("carrier.u", "ring.u", "sun.u", *(f"planet{n}.u" for n in range(1, self.gearset.n_planets + 1)))

    @property
    def radii_m(self) -> FloatArray:
        """Radius that converts each u to an angle: planet-centre radius, ring, sun and planet base radii (m)."""
        g = self.gearset
        return np.array(
            [
                g.centre_distance_sun_planet_m,
                g.base_radius_ring_m,
                g.base_radius_sun_m,
                *([g.base_radius_planet_m] * g.n_planets),
            ]
        )

    def mass_matrix(self) -> FloatArray:
        """Diagonal mass matrix in u coordinates (kg).

        Returns
        -------
        ndarray, shape (N + 3, N + 3)
            ``diag(I_c/r_c**2 + N m_p, I_r/r_r**2, I_s/r_s**2, I_p/r_p**2, ...)`` [kg].
        """
        p = self.params
        n = self.gearset.n_planets
        return np.diag(
            [
                p.inertia_carrier_kg + n * p.mass_planet_kg,
                p.inertia_ring_kg,
                p.inertia_sun_kg,
                *([p.inertia_planet_kg] * n),
            ]
        )

    def spring_vectors(self) -> FloatArray:
        """Deflection vectors: rows 0..N-1 sun meshes, N..2N-1 ring meshes.

        Returns
        -------
        ndarray, shape (2 N, N + 3)
            Rows b_j with mesh deflection ``delta_j = b_j . u`` [-] (the module docstring's delta_sn, delta_rn).
        """
        n = self.gearset.n_planets
        cs, cr = math.cos(self.params.pressure_angle_sun_rad), math.cos(self.params.pressure_angle_ring_rad)
        b = np.zeros((2 * n, self.n_dof))
        for i in range(n):
            b[i, [2, 3 + i, 0]] = (1.0, 1.0, -cs)
            b[n + i, [1, 3 + i, 0]] = (1.0, -1.0, -cr)
        return b

    def support_stiffness(self) -> FloatArray:
        """Torsional supports (ring fixed through k_ru; k_su, k_cu if given).

        Returns
        -------
        ndarray, shape (N + 3, N + 3)
            Diagonal K_0 with k_cu, k_ru, k_su on the carrier, ring and sun DOFs [N/m].
        """
        p = self.params
        k = np.zeros((self.n_dof, self.n_dof))
        k[0, 0], k[1, 1], k[2, 2] = (
            p.torsional_stiffness_carrier_n_m,
            p.torsional_stiffness_ring_n_m,
            p.torsional_stiffness_sun_n_m,
        )
        return k

    def external_forces(self) -> FloatArray:
        """Generalised forces: sun torque / r_bs and the carrier load that balances it exactly.

        Along the rigid-body mode u_s = u_c (cos a_s + cos a_r), so the carrier force is
        -F_s (cos a_s + cos a_r); for consistent radii this is the load torque T_s (r_bs + r_br)/r_bs.

        Returns
        -------
        ndarray, shape (N + 3,)
            Generalised forces on the u coordinates [N]: F_s on the sun, the balancing force on the carrier,
            zero elsewhere.
        """
        g = self.gearset
        f = np.zeros(self.n_dof)
        t_s = self.input_torque_n_m * (1 if self.kin.sun_speed_hz > 0 else -1)
        f[2] = t_s / g.base_radius_sun_m
        f[0] = -f[2] * (math.cos(self.params.pressure_angle_sun_rad) + math.cos(self.params.pressure_angle_ring_rad))
        return f

    # ------------------------------------------------------------------ stiffness tables
    @property
    def excitation(self) -> PlanetaryMeshExcitation:
        """The phased mesh-stiffness excitation of this model's meshes."""
        return PlanetaryMeshExcitation.of_model(
            self,
            stiffness_form=self.stiffness_form,
            n_harmonics=self.n_harmonics,
            ring_fault=self.ring_fault,
            planet_fault_flanks=self.planet_fault_flanks,
            max_mesh_periods=self.max_mesh_periods,
        )

    def stiffness_tables(self) -> tuple[FloatArray, float]:
        """Tables k_j(t) of every mesh and their time step (s): :attr:`PlanetaryMeshExcitation.tables`.

        Returns
        -------
        tables : ndarray, shape (2 N, p)
            A writeable copy of the excitation's tables, sun meshes then ring meshes [N/m].
        dt : float
            Their time step [s].
        """
        tab, dt = self.excitation.tables
        return np.array(tab), dt

    def natural_frequencies_hz(self) -> FloatArray:
        """Natural frequencies at the mean mesh stiffness (Hz).

        Returns
        -------
        ndarray, shape (N + 3,)
            Undamped natural frequencies of :meth:`mean_stiffness` and :meth:`mass_matrix`, ascending [Hz].
        """
        k = self.mean_stiffness()
        lam = scipy.linalg.eigh(k, self.mass_matrix(), eigvals_only=True)
        return np.sqrt(np.clip(lam, 0, None)) / (2 * math.pi)

    def mean_stiffness(self) -> FloatArray:
        """K at the mean mesh stiffnesses.

        Returns
        -------
        ndarray, shape (N + 3, N + 3)
            Supports plus every mesh spring at its mean stiffness [N/m].
        """
        b = self.spring_vectors()
        n = self.gearset.n_planets
        kk = np.r_[np.full(n, self.params.mesh_stiffness_sun_n_m), np.full(n, self.params.mesh_stiffness_ring_n_m)]
        return self.support_stiffness() + np.einsum("j,ji,jk->ik", kk, b, b)

    def system(self) -> LinearTimeVaryingSystem:
        """The linear time-varying system M a + C(t) v + K(t) d = f.

        Returns
        -------
        LinearTimeVaryingSystem
            The mass matrix, the damping of :attr:`damping` (modal: C_0 from the mean-stiffness modes), the supports
            as K_0, the mesh springs with their stiffness tables, and :meth:`external_forces`.
        """
        tables, dt = self.stiffness_tables()
        m = self.mass_matrix()
        k0 = self.support_stiffness()
        d = self.damping
        c0 = np.zeros_like(m)
        beta_k = 0.0
        w_ref = 2 * math.pi * d.reference_hz
        if d.model == "modal":
            lam, phi = scipy.linalg.eigh(self.mean_stiffness(), m)
            w = np.sqrt(np.clip(lam, 0, None))
            c0 = m @ phi @ np.diag(2 * d.ratio * w) @ phi.T @ m
        elif d.model == "stiffness":
            beta_k = 2 * d.ratio / w_ref
            c0 = beta_k * k0
        else:
            c0 = 2 * d.ratio * w_ref * m
        return LinearTimeVaryingSystem(m, c0, k0, self.spring_vectors(), tables, dt, beta_k, self.external_forces())

    def static_deflection(self) -> FloatArray:
        """Static deflection under the torques at mean stiffness, with the carrier held (u_c = 0).

        Returns
        -------
        ndarray, shape (N + 3,)
            The deflection u of every DOF [m], zero for the carrier.
        """
        k = self.mean_stiffness()
        f = self.external_forces()
        free = list(range(1, self.n_dof))
        d = np.zeros(self.n_dof)
        d[free] = np.linalg.solve(k[np.ix_(free, free)], f[free])
        return d

    def mesh_forces(self, solution: TimeIntegration) -> FloatArray:
        """The dynamic force of every mesh along a simulated trajectory, along its line of action.

        Parameters
        ----------
        solution : TimeIntegration
            A trajectory of this model (:meth:`simulate`), its time counted from the tables' t = 0.

        Returns
        -------
        ndarray, shape (2 N, n_t)
            ``k_j(t) delta_j`` (plus the stiffness-proportional damping force, with that damping) of each mesh, rows
            as :attr:`PlanetaryMeshExcitation.mesh_labels` [N]; the static load appears as the mean.
        """
        return self.system().spring_forces(solution.time_s, solution.displacement, solution.velocity)

    def simulate(
        self,
        *,
        duration_s: float,
        method: GeneralizedAlpha | None = None,
        output_every: int = 1,
        engine: Literal["numba", "numpy"] = "numba",
    ) -> TimeIntegration:
        """Integrate with generalized-alpha from the static deflection.

        No modal truncation (thesis eq 3.138) is offered: dropping even the
        highest mode changes the response below 3 kHz by 15-60 %, because the
        mesh-stiffness excitation acts through the quasi-static deflection that
        the high modes carry.

        Parameters
        ----------
        duration_s : float
            Simulated time [s]; at least one mesh period.
        method : GeneralizedAlpha, optional
            Spectral radius, step and Newton tolerance; the default is rho_inf = 0.8, a step of
            :data:`ROTATIONAL_DEFAULT_STEP_S` (0.625 us) and a tolerance of 1e-10.
        output_every : int
            Keep every n-th step.
        engine : {"numba", "numpy"}
            The compiled step loop or the numpy reference.

        Returns
        -------
        TimeIntegration
            Displacements u = r theta of every DOF (m) and their rates.

        Raises
        ------
        InputError
            If ``duration_s`` is not positive or is shorter than one mesh period, or :func:`integrate_linear`
            refuses ``engine`` or ``output_every``.
        ConvergenceError
            If the integration does not converge (see :func:`~gearfault.dynamics.integrators.integrate`).
        """
        ga = method if method is not None else GeneralizedAlpha(step_s=ROTATIONAL_DEFAULT_STEP_S, tol=1e-10)
        mesh_period = self.kin.mesh_period_s
        if require_positive(duration_s, "duration_s") < mesh_period:
            raise InputError(
                f"duration_s = {duration_s:g} s: shorter than one mesh period ({mesh_period:.4g} s at "
                f"{self.kin.mesh_frequency_hz:g} Hz)"
            )
        n_steps = round(duration_s / ga.step_s)
        return integrate_linear(
            self.system(),
            self.static_deflection(),
            np.zeros(self.n_dof),
            method=ga,
            n_steps=n_steps,
            output_every=output_every,
            engine=engine,
        )


__all__ = ["Damping", "RotationalPlanetaryModel"]

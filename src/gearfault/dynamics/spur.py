"""Six-DOF nonlinear spur-pair model (Parey et al. 2006; thesis section 3.2.1, eqs 3.12-3.17, corrected).

Degrees of freedom (vibratory, about the nominal rigid rotation at constant speed)::

    q = [phi_D, phi_1, phi_2, phi_L, y_1, y_2]

prime-mover, pinion, gear and load rotations (rad) and the pinion and gear
lateral motions along the line of action (m). The mesh deflection is

    delta = r_b1 phi_1 - r_b2 phi_2 + y_1 - y_2 - e(t)

with a gear (static transmission) error ``e(t) = e_0 sin(w_m t)``. The mesh force
``F = k_m(theta) delta + c_m delta'`` acts in contact, is zero inside the
backlash and acts on the back flank beyond it (eqs 3.50/3.51), and
``c_m = 2 zeta sqrt(k_m m_e)`` (eqs 3.36/3.37). The equations of motion are

    M q'' + C_s q' + K_s q + b F = f,   b = [0, r_b1, -r_b2, 0, 1, -1],
    f = [T_D, 0, 0, -T_D r_b2 / r_b1, 0, 0],

with symmetric shaft/bearing matrices K_s and C_s (the printed eqs 3.19/3.20
shift rows 3-4 by one column, and eq 3.14 lacks k_t2; docs/ERRATA.md
E-DY-5/6/7/8). The masses of Table 3.3 are weights in N: 3.67 and 8.15 kg (E-DY-9).

Integration is an explicit fixed-step fourth-order Runge-Kutta scheme: the
model's stiffest mode is a few kHz (see :meth:`SpurModel.natural_frequencies_hz`),
so a step of about 1/50 of the shortest period is both stable and accurate, and
the fixed step suits the non-smooth contact force. The kernel is compiled with
numba; ``engine="python"`` runs the identical code uncompiled as a reference.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Literal

import numba
import numpy as np
import scipy.linalg

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import (
    require_choice,
    require_in_open_interval,
    require_int,
    require_non_negative,
    require_positive,
)
from gearfault.dynamics._progress import tick as _progress_tick
from gearfault.dynamics.integrators import TimeIntegration
from gearfault.gears.faults import ToothPitting
from gearfault.gears.mesh_stiffness import MeshStiffnessCurve, ToothCrack, mesh_stiffness_curve
from gearfault.gears.spur_pair import SpurPair, parey_2006_pair

DOF_LABELS = ("motor", "pinion", "gear", "load", "pinion_y", "gear_y")


@dataclass(frozen=True, slots=True)
class SpurModelParams:
    """Parameters of the 6-DOF model (thesis Table 3.3 unless stated). SI units.

    ``inertia_pinion_kg_m2``/``inertia_gear_kg_m2`` default to solid discs of the
    pitch radius, ``m r**2 / 2``. The prime-mover and load inertias, the mesh
    damping ratio, the backlash and the gear error are not given in the thesis;
    the defaults are stated assumptions.

    Shaft 1 joins the prime mover to the pinion, shaft 2 the gear to the load; the bearings act on the lateral
    motions y_1, y_2 along the line of action.

    Parameters
    ----------
    mass_pinion_kg : float
        Pinion mass [kg] (Table 3.3 prints it as a weight; E-DY-9).
    mass_gear_kg : float
        Gear mass [kg].
    inertia_pinion_kg_m2 : float, optional
        Pinion polar moment of inertia [kg m^2]; None for the solid disc.
    inertia_gear_kg_m2 : float, optional
        Gear polar moment of inertia [kg m^2]; None for the solid disc.
    inertia_motor_kg_m2 : float
        Prime-mover inertia [kg m^2] (assumed).
    inertia_load_kg_m2 : float
        Load inertia [kg m^2] (assumed).
    shaft_stiffness_pinion_n_m_rad : float
        Torsional stiffness k_t1 of shaft 1 [N m/rad].
    shaft_stiffness_gear_n_m_rad : float
        Torsional stiffness k_t2 of shaft 2 [N m/rad].
    shaft_damping_pinion_n_m_s_rad : float
        Torsional damping c_t1 of shaft 1 [N m s/rad].
    shaft_damping_gear_n_m_s_rad : float
        Torsional damping c_t2 of shaft 2 [N m s/rad].
    bearing_stiffness_pinion_n_m : float
        Pinion bearing stiffness k_1 [N/m].
    bearing_stiffness_gear_n_m : float
        Gear bearing stiffness k_2 [N/m].
    bearing_damping_pinion_n_s_m : float
        Pinion bearing damping c_1 [N s/m].
    bearing_damping_gear_n_s_m : float
        Gear bearing damping c_2 [N s/m].
    mesh_damping_ratio : float
        zeta of the mesh damping ``c_m = 2 zeta sqrt(k_m m_e)`` [-] (assumed).
    drive_torque_n_m : float
        Prime-mover torque T_D [N m].
    pinion_speed_hz : float
        Nominal pinion speed [Hz] (1000 rpm by default).
    backlash_m : float
        Backlash along the line of action [m] (assumed).
    gear_error_m : float
        Amplitude e_0 of the gear error ``e(t) = e_0 sin(w_m t)`` [m] (assumed).

    Raises
    ------
    InputError
        If a mass, an inertia, a shaft or bearing stiffness or the speed is not positive, or a damping value, the
        torque, the backlash or the gear error is negative (or not a finite number).
    """

    mass_pinion_kg: float = 3.67
    mass_gear_kg: float = 8.15
    inertia_pinion_kg_m2: float | None = None
    inertia_gear_kg_m2: float | None = None
    inertia_motor_kg_m2: float = 0.1
    inertia_load_kg_m2: float = 0.1
    shaft_stiffness_pinion_n_m_rad: float = 1917.0
    shaft_stiffness_gear_n_m_rad: float = 3383.0
    shaft_damping_pinion_n_m_s_rad: float = 0.268881
    shaft_damping_gear_n_m_s_rad: float = 0.357188
    bearing_stiffness_pinion_n_m: float = 1e8
    bearing_stiffness_gear_n_m: float = 1e9
    bearing_damping_pinion_n_s_m: float = 8740.15
    bearing_damping_gear_n_s_m: float = 8740.15
    mesh_damping_ratio: float = 0.07
    drive_torque_n_m: float = 200.0
    pinion_speed_hz: float = 1000.0 / 60.0
    backlash_m: float = 1e-4
    gear_error_m: float = 2e-6

    def __post_init__(self) -> None:
        for key in (
            "mass_pinion_kg",
            "mass_gear_kg",
            "inertia_motor_kg_m2",
            "inertia_load_kg_m2",
            "shaft_stiffness_pinion_n_m_rad",
            "shaft_stiffness_gear_n_m_rad",
            "bearing_stiffness_pinion_n_m",
            "bearing_stiffness_gear_n_m",
            "pinion_speed_hz",
        ):
            require_positive(getattr(self, key), key)
        for key in ("inertia_pinion_kg_m2", "inertia_gear_kg_m2"):
            if getattr(self, key) is not None:
                require_positive(getattr(self, key), key)
        for key in (
            "shaft_damping_pinion_n_m_s_rad",
            "shaft_damping_gear_n_m_s_rad",
            "bearing_damping_pinion_n_s_m",
            "bearing_damping_gear_n_s_m",
            "mesh_damping_ratio",
            "drive_torque_n_m",
            "gear_error_m",
        ):
            require_non_negative(getattr(self, key), key)
        b = self.backlash_m
        if not isinstance(b, int | float) or isinstance(b, bool) or not math.isfinite(b) or b < 0:
            raise InputError(f"backlash_m = {b!r}: must be >= 0 (m)")


@dataclass(frozen=True)
class SpurResponse:
    """Time response of the 6-DOF model, sampled at ``fs_hz``: the named channels of a spur model's
    :class:`~gearfault.dynamics.integrators.TimeIntegration` (:meth:`SpurModel.response`).

    Attributes
    ----------
    time_s : ndarray, shape (n,)
        Sample times [s].
    displacement : ndarray, shape (6, n)
        DOFs in the order of :data:`DOF_LABELS`: rotations [rad], lateral motions [m].
    velocity : ndarray, shape (6, n)
        Their rates, [rad/s] and [m/s].
    acceleration : ndarray, shape (6, n)
        Their second derivatives, [rad/s^2] and [m/s^2].
    mesh_force_n : ndarray, shape (n,)
        Dynamic tooth load, including the pitting pulse (N).
    mesh_deflection_m : ndarray, shape (n,)
        delta along the line of action, lateral motions and gear error included [m].
    transmission_error_m : ndarray, shape (n,)
        Dynamic transmission error r_b1 phi_1 - r_b2 phi_2 [m].
    mesh_stiffness_n_m : ndarray, shape (n,)
        Mesh stiffness k_m at each sample [N/m].
    contact_state : ndarray of int8, shape (n,)
        1 drive-flank contact, 0 separated, -1 back-flank contact.
    fs_hz : float
        Sampling rate of the channels [Hz].
    mesh_frequency_hz : float
        Mesh frequency Z_1 f_1 [Hz].
    pitch_radius_pinion_m : float
        Pinion pitch radius r_p1 [m], for :attr:`pitch_acceleration_pinion`.
    pitch_radius_gear_m : float
        Gear pitch radius r_p2 [m], for :attr:`pitch_acceleration_gear`.
    """

    time_s: FloatArray
    displacement: FloatArray
    velocity: FloatArray
    acceleration: FloatArray
    mesh_force_n: FloatArray
    mesh_deflection_m: FloatArray
    transmission_error_m: FloatArray
    mesh_stiffness_n_m: FloatArray
    contact_state: np.ndarray
    fs_hz: float
    mesh_frequency_hz: float
    pitch_radius_pinion_m: float
    pitch_radius_gear_m: float

    @property
    def bearing_acceleration_pinion(self) -> FloatArray:
        """Pinion bearing (lateral) acceleration (m/s**2)."""
        return self.acceleration[4]

    @property
    def bearing_acceleration_gear(self) -> FloatArray:
        """Gear bearing (lateral) acceleration (m/s**2)."""
        return self.acceleration[5]

    @property
    def pitch_acceleration_pinion(self) -> FloatArray:
        """Tangential acceleration of the pinion at its pitch point, r_p1 phi_1'' (m/s**2)."""
        return self.pitch_radius_pinion_m * self.acceleration[1]

    @property
    def pitch_acceleration_gear(self) -> FloatArray:
        """Tangential acceleration of the gear at its pitch point, r_p2 phi_2'' (m/s**2)."""
        return self.pitch_radius_gear_m * self.acceleration[2]

    @property
    def separation_share(self) -> float:
        """Share of the time with the teeth out of drive-flank contact."""
        return float(np.mean(self.contact_state != 1))


@numba.njit(cache=True)
def _mesh_force(t, q, v, p_geo, ktab, dtheta, pit):  # pragma: no cover - compiled
    r1 = p_geo[0]
    r2 = p_geo[1]
    omega = p_geo[2]
    cm_coef = p_geo[3]
    backlash = p_geo[4]
    e0 = p_geo[5]
    wm = p_geo[6]
    theta = omega * t
    n = ktab.shape[0]
    x = theta / dtheta
    i0 = int(math.floor(x))
    frac = x - i0
    i0 = i0 % n
    i1 = (i0 + 1) % n
    km = ktab[i0] * (1.0 - frac) + ktab[i1] * frac
    cm = cm_coef * math.sqrt(km)
    delta = r1 * q[1] - r2 * q[2] + q[4] - q[5] - e0 * math.sin(wm * t)
    ddelta = r1 * v[1] - r2 * v[2] + v[4] - v[5] - e0 * wm * math.cos(wm * t)
    state = 0
    force = 0.0
    if delta > 0.0:
        force = km * delta + cm * ddelta
        state = 1
        if force < 0.0:
            force = 0.0
    elif delta < -backlash:
        force = km * (delta + backlash) + cm * ddelta
        state = -1
        if force > 0.0:
            force = 0.0
    if pit[0] > 0.0 and state == 1:
        # pit = [enabled, first contact time, period, amplitude, zeta, w0]
        period = pit[2]
        k = math.floor((t - pit[1]) / period)
        tau = t - (pit[1] + k * period)
        if tau >= 0.0:
            z = pit[4]
            w0 = pit[5]
            sq = math.sqrt(1.0 - z * z)
            force += pit[3] / sq * math.exp(-z * w0 * tau) * math.sin(sq * w0 * tau + math.asin(2.0 * z * sq))
    return force, delta, km, state


@numba.njit(cache=True)
def _accel(t, q, v, minv, ks, cs, fext, p_geo, ktab, dtheta, pit, a):  # pragma: no cover - compiled
    force, delta, km, state = _mesh_force(t, q, v, p_geo, ktab, dtheta, pit)
    r1 = p_geo[0]
    r2 = p_geo[1]
    for i in range(6):
        s = fext[i]
        for j in range(6):
            s -= ks[i, j] * q[j] + cs[i, j] * v[j]
        a[i] = s
    a[1] -= r1 * force
    a[2] += r2 * force
    a[4] -= force
    a[5] += force
    for i in range(6):
        a[i] *= minv[i]
    return force, delta, km, state


@numba.njit(cache=True)
def _rk4_kernel(q0, v0, h, n_steps, every, minv, ks, cs, fext, p_geo, ktab, dtheta, pit):  # pragma: no cover
    n_out = n_steps // every + 1
    out_q = np.empty((6, n_out))
    out_v = np.empty((6, n_out))
    out_a = np.empty((6, n_out))
    out_f = np.empty(n_out)
    out_d = np.empty(n_out)
    out_k = np.empty(n_out)
    out_s = np.empty(n_out, dtype=np.int8)
    q = q0.copy()
    v = v0.copy()
    k1q = np.empty(6)
    k1v = np.empty(6)
    k2q = np.empty(6)
    k2v = np.empty(6)
    k3q = np.empty(6)
    k3v = np.empty(6)
    k4q = np.empty(6)
    k4v = np.empty(6)
    qt = np.empty(6)
    vt = np.empty(6)
    a = np.empty(6)
    j = 0
    pstep = max(n_steps // 100, 1)
    for step in range(n_steps + 1):
        t = step * h
        if step % every == 0:
            f, d, km, st = _accel(t, q, v, minv, ks, cs, fext, p_geo, ktab, dtheta, pit, a)
            for i in range(6):
                out_q[i, j] = q[i]
                out_v[i, j] = v[i]
                out_a[i, j] = a[i]
            out_f[j] = f
            out_d[j] = d
            out_k[j] = km
            out_s[j] = st
            j += 1
        if step == n_steps:
            break
        if (step + 1) % pstep == 0:
            with numba.objmode():
                _progress_tick(step + 1, n_steps)
        _accel(t, q, v, minv, ks, cs, fext, p_geo, ktab, dtheta, pit, k1v)
        for i in range(6):
            k1q[i] = v[i]
            qt[i] = q[i] + 0.5 * h * k1q[i]
            vt[i] = v[i] + 0.5 * h * k1v[i]
        _accel(t + 0.5 * h, qt, vt, minv, ks, cs, fext, p_geo, ktab, dtheta, pit, k2v)
        for i in range(6):
            k2q[i] = vt[i]
            qt[i] = q[i] + 0.5 * h * k2q[i]
            vt[i] = v[i] + 0.5 * h * k2v[i]
        _accel(t + 0.5 * h, qt, vt, minv, ks, cs, fext, p_geo, ktab, dtheta, pit, k3v)
        for i in range(6):
            k3q[i] = vt[i]
            qt[i] = q[i] + h * k3q[i]
            vt[i] = v[i] + h * k3v[i]
        _accel(t + h, qt, vt, minv, ks, cs, fext, p_geo, ktab, dtheta, pit, k4v)
        for i in range(6):
            k4q[i] = vt[i]
            q[i] += h / 6.0 * (k1q[i] + 2.0 * k2q[i] + 2.0 * k3q[i] + k4q[i])
            v[i] += h / 6.0 * (k1v[i] + 2.0 * k2v[i] + 2.0 * k3v[i] + k4v[i])
    return out_q, out_v, out_a, out_f, out_d, out_k, out_s


Engine = Literal["numba", "python"]


@dataclass(frozen=True)
class SpurModel:
    """A spur pair, its parameters and an optional pinion fault, ready to simulate.

    Parameters
    ----------
    pair : SpurPair
        Gear geometry (default: Parey et al. 2006, Table 3.3).
    params : SpurModelParams
        Dynamic parameters.
    crack : ToothCrack, optional
        Root crack on a pinion tooth (changes the mesh stiffness).
    pitting : ToothPitting, optional
        Pit on a pinion tooth (adds a force pulse).
    constant_mesh_stiffness : bool
        Use the mean mesh stiffness (for analytic tests).
    points_per_mesh : int
        Resolution of the mesh-stiffness table per mesh period (>= 16, checked when the curve is computed).

    Raises
    ------
    InputError
        If the pit does not fit the pinion (:meth:`ToothPitting.check`, its pulse width) or the crack's tooth is
        not below the pinion's tooth count.
    """

    pair: SpurPair = field(default_factory=parey_2006_pair)
    params: SpurModelParams = field(default_factory=SpurModelParams)
    crack: ToothCrack | None = None
    pitting: ToothPitting | None = None
    constant_mesh_stiffness: bool = False
    points_per_mesh: int = 256

    def __post_init__(self) -> None:
        if self.pitting is not None:
            self.pitting.check(self.pair)
            self.pitting.pulse_width_s(self.pair, self.pinion_speed_rad_s)
        if self.crack is not None and self.crack.tooth >= self.pair.n_teeth_pinion:
            raise InputError(f"crack tooth = {self.crack.tooth}: must be below {self.pair.n_teeth_pinion}")

    # ------------------------------------------------------------------ matrices
    @property
    def pinion_speed_rad_s(self) -> float:
        """Nominal pinion speed (rad/s)."""
        return 2 * math.pi * self.params.pinion_speed_hz

    @property
    def mesh_frequency_hz(self) -> float:
        """Mesh frequency Z_1 f_1 (Hz)."""
        return self.pair.n_teeth_pinion * self.params.pinion_speed_hz

    def inertias(self) -> tuple[float, float]:
        """Pinion and gear polar inertias (kg m**2).

        Returns
        -------
        i_1, i_2 : float
            The given inertias, or solid discs of the pitch radius ``m r**2 / 2`` [kg m^2].
        """
        p = self.params
        i1 = p.inertia_pinion_kg_m2 or p.mass_pinion_kg * self.pair.pitch_radius(1) ** 2 / 2
        i2 = p.inertia_gear_kg_m2 or p.mass_gear_kg * self.pair.pitch_radius(2) ** 2 / 2
        return i1, i2

    def mass_matrix(self) -> FloatArray:
        """Diagonal mass matrix.

        Returns
        -------
        ndarray, shape (6, 6)
            Inertias [kg m^2] on the four rotations, masses [kg] on the two lateral motions.
        """
        p = self.params
        i1, i2 = self.inertias()
        return np.diag([p.inertia_motor_kg_m2, i1, i2, p.inertia_load_kg_m2, p.mass_pinion_kg, p.mass_gear_kg])

    def structural_matrices(self) -> tuple[FloatArray, FloatArray]:
        """Shaft and bearing stiffness and damping (K_s, C_s), symmetric (E-DY-6).

        Returns
        -------
        stiffness : ndarray, shape (6, 6)
            Shaft stiffnesses [N m/rad] between the rotations, bearing stiffnesses [N/m] on y_1, y_2.
        damping : ndarray, shape (6, 6)
            The same pattern of the shaft [N m s/rad] and bearing [N s/m] damping.
        """
        p = self.params

        def build(kt1: float, kt2: float, k1: float, k2: float) -> FloatArray:
            m = np.zeros((6, 6))
            m[np.ix_([0, 1], [0, 1])] += kt1 * np.array([[1, -1], [-1, 1]])
            m[np.ix_([2, 3], [2, 3])] += kt2 * np.array([[1, -1], [-1, 1]])
            m[4, 4] += k1
            m[5, 5] += k2
            return m

        ks = build(
            p.shaft_stiffness_pinion_n_m_rad,
            p.shaft_stiffness_gear_n_m_rad,
            p.bearing_stiffness_pinion_n_m,
            p.bearing_stiffness_gear_n_m,
        )
        cs = build(
            p.shaft_damping_pinion_n_m_s_rad,
            p.shaft_damping_gear_n_m_s_rad,
            p.bearing_damping_pinion_n_s_m,
            p.bearing_damping_gear_n_s_m,
        )
        return ks, cs

    def mesh_vector(self) -> FloatArray:
        """b with delta = b . q (without the gear error).

        Returns
        -------
        ndarray, shape (6,)
            ``[0, r_b1, -r_b2, 0, 1, -1]``: base radii [m] on the pinion and gear rotations, 1 on the lateral
            motions.
        """
        return np.array([0.0, self.pair.base_radius(1), -self.pair.base_radius(2), 0.0, 1.0, -1.0])

    def equivalent_mass_kg(self) -> float:
        """m_e = I_1 I_2 / (I_1 r_b2**2 + I_2 r_b1**2), eq 3.37 (base radii: the line of action).

        Returns
        -------
        float
            The equivalent mass of the mesh [kg].
        """
        i1, i2 = self.inertias()
        r1, r2 = self.pair.base_radius(1), self.pair.base_radius(2)
        return i1 * i2 / (i1 * r2**2 + i2 * r1**2)

    def stiffness_curve(self) -> MeshStiffnessCurve:
        """Mesh stiffness over one pinion revolution (with the crack, if any).

        Returns
        -------
        MeshStiffnessCurve
            At ``points_per_mesh`` points per mesh period, even when ``constant_mesh_stiffness`` is set.
        """
        return mesh_stiffness_curve(self.pair, points_per_mesh=self.points_per_mesh, fault=self.crack)

    def natural_frequencies_hz(self, mesh_stiffness_n_m: float | None = None) -> FloatArray:
        """Undamped natural frequencies with the mesh in contact (max stiffness by default) (Hz).

        Parameters
        ----------
        mesh_stiffness_n_m : float, optional
            Mesh stiffness [N/m]; by default the maximum of :meth:`stiffness_curve`.

        Returns
        -------
        ndarray, shape (6,)
            Ascending natural frequencies [Hz]; the first is the free rigid-body rotation, 0.
        """
        if mesh_stiffness_n_m is None:
            mesh_stiffness_n_m = float(self.stiffness_curve().stiffness_n_m.max())
        ks, _ = self.structural_matrices()
        b = self.mesh_vector()
        lam = scipy.linalg.eigh(ks + mesh_stiffness_n_m * np.outer(b, b), self.mass_matrix(), eigvals_only=True)
        return np.sqrt(np.clip(lam, 0, None)) / (2 * math.pi)

    def static_deflection(self, mesh_stiffness_n_m: float) -> FloatArray:
        """Static deflection under the drive torque with the load held (thesis section 3.2.1.5).

        Parameters
        ----------
        mesh_stiffness_n_m : float
            The mesh stiffness of the static contact [N/m].

        Returns
        -------
        ndarray, shape (6,)
            q with phi_L = 0: rotations [rad] and lateral motions [m].
        """
        ks, _ = self.structural_matrices()
        b = self.mesh_vector()
        k = ks + mesh_stiffness_n_m * np.outer(b, b)
        f = self.external_forces()
        free = [0, 1, 2, 4, 5]
        q = np.zeros(6)
        q[free] = np.linalg.solve(k[np.ix_(free, free)], f[free])
        return q

    def external_forces(self) -> FloatArray:
        """[T_D, 0, 0, -T_L, 0, 0] with the load torque balancing the drive torque.

        Returns
        -------
        ndarray, shape (6,)
            Drive torque T_D and load torque ``T_L = T_D r_b2 / r_b1`` [N m] on the motor and load rotations.
        """
        t = self.params.drive_torque_n_m
        return np.array([t, 0.0, 0.0, -t * self.pair.base_radius(2) / self.pair.base_radius(1), 0.0, 0.0])

    # ------------------------------------------------------------------ simulate
    def simulate(
        self,
        *,
        duration_s: float,
        time_step_s: float,
        output_every: int = 10,
        max_step_fraction: float = 0.1,
        engine: Engine = "numba",
        initial: Literal["static", "rest"] = "static",
        initial_velocity: FloatArray | None = None,
    ) -> TimeIntegration:
        """Integrate the equations of motion with fixed-step RK4.

        Parameters
        ----------
        duration_s : float
            Simulated time [s]; at least one mesh period.
        time_step_s : float
            Integration step h [s]; at most ``max_step_fraction`` of the shortest
            natural period.
        output_every : int
            Store every n-th step (output rate 1/(n h)).
        max_step_fraction : float
            Largest allowed h as a fraction of the shortest natural period, in (0, 0.5) [-].
        engine : {"numba", "python"}
            Compiled kernel, or the same code run by the Python interpreter.
        initial : {"static", "rest"}
            Start from the static deflection under the drive torque (thesis), or from rest.
        initial_velocity : ndarray, shape (6,), optional
            Initial DOF velocities (rad/s, m/s); zero by default.

        Returns
        -------
        TimeIntegration
            The DOFs of :data:`DOF_LABELS`, and as outputs the mesh force (N), the mesh deflection (m), the mesh
            stiffness (N/m) and the contact state; :meth:`response` names them.

        Raises
        ------
        InputError
            If an option is not one of its choices or out of its range, ``duration_s`` is shorter than one mesh
            period, ``time_step_s`` exceeds ``max_step_fraction`` of the shortest natural period,
            ``initial_velocity`` is not six finite values, or the state becomes non-finite (the run diverged).
        """
        require_choice(engine, ("numba", "python"), "engine")
        require_choice(initial, ("static", "rest"), "initial")
        h = require_positive(time_step_s, "time_step_s")
        duration = require_positive(duration_s, "duration_s")
        every = require_int(output_every, "output_every", minimum=1)
        require_in_open_interval(max_step_fraction, "max_step_fraction", 0.0, 0.5)
        mesh_period = 1.0 / self.mesh_frequency_hz
        if duration < mesh_period:
            raise InputError(
                f"duration_s = {duration:g} s: shorter than one mesh period ({mesh_period:g} s at "
                f"{self.mesh_frequency_hz:g} Hz)"
            )
        curve = self.stiffness_curve()
        ktab = curve.stiffness_n_m.copy()
        if self.constant_mesh_stiffness:
            ktab[:] = ktab.mean()
        f_max = float(self.natural_frequencies_hz(float(ktab.max()))[-1])
        t_min = 1.0 / f_max
        if h > max_step_fraction * t_min:
            raise InputError(
                f"time_step_s = {h:g} s: larger than {max_step_fraction:g} of the shortest natural period "
                f"{t_min:.4g} s (mode at {f_max:.1f} Hz); use time_step_s <= {max_step_fraction * t_min:.3g}"
            )
        n_steps = int(round(duration / h))
        m = self.mass_matrix()
        ks, cs = self.structural_matrices()
        fext = self.external_forces()
        p = self.params
        r1, r2 = self.pair.base_radius(1), self.pair.base_radius(2)
        wm = 2 * math.pi * self.mesh_frequency_hz
        p_geo = np.array(
            [
                r1,
                r2,
                self.pinion_speed_rad_s,
                2 * p.mesh_damping_ratio * math.sqrt(self.equivalent_mass_kg()),
                p.backlash_m,
                p.gear_error_m,
                wm,
            ]
        )
        pit = np.zeros(6)
        if self.pitting is not None:
            pt = self.pitting
            width = pt.pulse_width_s(self.pair, self.pinion_speed_rad_s)
            pit[:] = [
                1.0,
                pt.contact_angle_rad(self.pair) / self.pinion_speed_rad_s,
                1.0 / p.pinion_speed_hz,
                pt.force_amplitude_n(self.pair),
                pt.damping_ratio,
                math.pi / width,
            ]
        q0 = self.static_deflection(float(ktab.mean())) if initial == "static" else np.zeros(6)
        v0 = np.zeros(6) if initial_velocity is None else np.asarray(initial_velocity, dtype=float).copy()
        if v0.shape != (6,) or not np.all(np.isfinite(v0)):
            raise InputError(f"initial_velocity has shape {v0.shape}: need 6 finite values (one per DOF)")
        kernel = _rk4_kernel if engine == "numba" else _rk4_kernel.py_func
        minv = 1.0 / np.diag(m)
        out = kernel(
            q0,
            v0,
            h,
            n_steps,
            every,
            minv,
            ks,
            cs,
            fext,
            p_geo,
            ktab,
            float(curve.angle_rad[1] - curve.angle_rad[0]),
            pit,
        )
        oq, ov, oa, of, od, ok, os_ = out
        t = np.arange(oq.shape[1]) * h * every
        if not np.all(np.isfinite(oq)):
            raise InputError("the simulation diverged (non-finite state): reduce time_step_s")
        outputs = {"mesh_force_n": of, "mesh_deflection_m": od, "mesh_stiffness_n_m": ok, "contact_state": os_}
        return TimeIntegration(t, oq, ov, oa, f"explicit RK4, fixed step {h:g} s", h, outputs=outputs)

    def response(self, integration: TimeIntegration) -> SpurResponse:
        """The named channels of a :meth:`simulate` result.

        Parameters
        ----------
        integration : TimeIntegration
            A result of this model's :meth:`simulate` (its outputs carry the mesh channels).

        Returns
        -------
        SpurResponse
            The DOFs, the mesh force, deflection, stiffness and contact state, the transmission error and the
            pitch radii of this model's pair.
        """
        o, q = integration.outputs, integration.displacement
        r1, r2 = self.pair.base_radius(1), self.pair.base_radius(2)
        return SpurResponse(
            time_s=integration.time_s,
            displacement=q,
            velocity=integration.velocity,
            acceleration=integration.acceleration,
            mesh_force_n=o["mesh_force_n"],
            mesh_deflection_m=o["mesh_deflection_m"],
            transmission_error_m=r1 * q[1] - r2 * q[2],
            mesh_stiffness_n_m=o["mesh_stiffness_n_m"],
            contact_state=o["contact_state"],
            fs_hz=integration.fs_hz,
            mesh_frequency_hz=self.mesh_frequency_hz,
            pitch_radius_pinion_m=self.pair.pitch_radius(1),
            pitch_radius_gear_m=self.pair.pitch_radius(2),
        )

    def energy(self, response: SpurResponse | TimeIntegration) -> FloatArray:
        """Kinetic plus potential energy (J) for a constant-stiffness model in contact (analytic tests).

        Parameters
        ----------
        response : SpurResponse or TimeIntegration
            A simulated response (its displacement and velocity are read).

        Returns
        -------
        ndarray, shape (n_out,)
            ``1/2 v^T M v + 1/2 q^T K q`` at each sample, K with the mean mesh stiffness [J].
        """
        m = self.mass_matrix()
        ks, _ = self.structural_matrices()
        b = self.mesh_vector()
        k = ks + float(self.stiffness_curve().stiffness_n_m.mean()) * np.outer(b, b)
        q, v = response.displacement, response.velocity
        return 0.5 * np.einsum("in,ij,jn->n", v, m, v) + 0.5 * np.einsum("in,ij,jn->n", q, k, q)

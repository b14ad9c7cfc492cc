"""Linear time-varying systems ``M a + C(t) v + K(t) d = f`` with periodic spring-stiffness tables, integrated
with generalized-alpha (:mod:`gearfault.dynamics.integrators`).

:class:`LinearTimeVaryingSystem` holds the constant matrices, the deflection vectors of the time-varying springs
and their stiffness tables; its :meth:`~LinearTimeVaryingSystem.kernel` is the compiled residual with the analytic
iteration matrix, so the compiled loop needs one Newton iteration per step. :func:`integrate_linear` runs it with
the compiled loop or the numpy reference.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numba
import numpy as np

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import require_positive
from gearfault.dynamics.integrators import (
    ITERATION_MATRIX_SIGNATURE,
    RESIDUAL_SIGNATURE,
    GeneralizedAlpha,
    ResidualKernel,
    TimeIntegration,
    checked_initial_state,
    integrate,
    integrate_reference,
)


@dataclass(frozen=True)
class LinearTimeVaryingSystem:
    """``M a + C(t) v + K(t) d = f`` with time-varying spring stiffnesses given as periodic tables.

    The units are those of the coordinates d; for coordinates in metres (the rotational planetary model's
    u = r theta) they are the ones given below.

    Parameters
    ----------
    mass : ndarray, shape (n, n)
        Mass matrix M [kg].
    damping : ndarray, shape (n, n)
        Constant part C_0 of the damping [N s/m].
    stiffness : ndarray, shape (n, n)
        Constant part K_0 of the stiffness [N/m].
    springs : ndarray, shape (m, n)
        Deflection vectors b_j of the time-varying springs (delta_j = b_j . d) [-].
    stiffness_tables : ndarray, shape (m, p)
        k_j sampled at t = i * table_dt, periodic with period p * table_dt [N/m].
    table_dt : float
        Sampling interval of the tables [s].
    stiffness_damping : float
        beta_k: the springs contribute beta_k k_j(t) b_j b_j^T to C [s].
    force : ndarray, shape (n,)
        Constant external force f [N].

    Raises
    ------
    InputError
        If the matrices are not all (n, n), ``springs`` is not (m, n), ``stiffness_tables`` does not have one row
        per spring, ``force`` is not (n,), or ``table_dt`` is not positive.
    """

    mass: FloatArray
    damping: FloatArray
    stiffness: FloatArray
    springs: FloatArray
    stiffness_tables: FloatArray
    table_dt: float
    stiffness_damping: float
    force: FloatArray

    def __post_init__(self) -> None:
        n = self.mass.shape[0]
        for name in ("mass", "damping", "stiffness"):
            if getattr(self, name).shape != (n, n):
                raise InputError(f"{name} has shape {getattr(self, name).shape}: must be ({n}, {n})")
        if self.springs.ndim != 2 or self.springs.shape[1] != n:
            raise InputError(f"springs has shape {self.springs.shape}: must be (m, {n})")
        if self.stiffness_tables.shape[0] != self.springs.shape[0]:
            raise InputError("stiffness_tables needs one row per spring")
        if self.force.shape != (n,):
            raise InputError(f"force has shape {self.force.shape}: must be ({n},)")
        require_positive(self.table_dt, "table_dt")

    def spring_stiffness(self, t: float) -> FloatArray:
        """k_j(t) by linear interpolation in the periodic tables (N/m).

        Parameters
        ----------
        t : float
            Time (s).

        Returns
        -------
        ndarray, shape (m,)
            The stiffness of each spring at ``t`` [N/m].
        """
        p = self.stiffness_tables.shape[1]
        x = t / self.table_dt
        i0 = math.floor(x)
        fr = x - i0
        i0 %= p
        return self.stiffness_tables[:, i0] * (1 - fr) + self.stiffness_tables[:, (i0 + 1) % p] * fr

    def spring_forces(self, time_s: FloatArray, displacement: FloatArray, velocity: FloatArray) -> FloatArray:
        """The force in each time-varying spring along a trajectory: ``k_j(t) (b_j . d) + beta_k k_j(t) (b_j . v)``.

        Parameters
        ----------
        time_s : ndarray, shape (n_t,)
            Times [s] (the tables repeat, so any time is valid).
        displacement, velocity : ndarray, shape (n, n_t)
            The trajectory at those times, in the system's coordinates (as :class:`TimeIntegration` holds it).

        Returns
        -------
        ndarray, shape (m, n_t)
            Elastic plus stiffness-proportional damping force of each spring [N] (positive in compression of
            ``delta_j = b_j . d``); a constant damping ``C_0`` is not split among the springs and is left out.
        """
        t = np.asarray(time_s, dtype=float)
        p = self.stiffness_tables.shape[1]
        x = t / self.table_dt
        i0 = np.floor(x)
        fr = x - i0
        i0 = i0.astype(np.int64) % p
        k = self.stiffness_tables[:, i0] * (1 - fr) + self.stiffness_tables[:, (i0 + 1) % p] * fr
        return k * (self.springs @ displacement + self.stiffness_damping * (self.springs @ velocity))

    def matrices(self, t: float) -> tuple[FloatArray, FloatArray]:
        """C(t) and K(t).

        Parameters
        ----------
        t : float
            Time (s).

        Returns
        -------
        C : ndarray, shape (n, n)
            Damping ``C_0 + beta_k sum_j k_j(t) b_j b_j^T`` [N s/m].
        K : ndarray, shape (n, n)
            Stiffness ``K_0 + sum_j k_j(t) b_j b_j^T`` [N/m].
        """
        k = self.spring_stiffness(t)
        km = np.einsum("j,ji,jk->ik", k, self.springs, self.springs)
        return self.damping + self.stiffness_damping * km, self.stiffness + km

    def kernel(self) -> ResidualKernel:
        """The system as a compiled residual kernel with its analytic iteration matrix.

        Returns
        -------
        ResidualKernel
            For :func:`~gearfault.dynamics.integrators.integrate`, with the iteration matrix formed anew every 8
            steps (K(t) moves little in 8 steps: about 1.001 Newton iterations per step at a 0.6 us step, against
            1.0 when it is formed at every step at twice the cost) and the Newton tolerance relative to the
            largest force.
        """
        n, m = self.mass.shape[0], self.springs.shape[0]
        arrays = np.vstack([self.mass, self.damping, self.stiffness, self.springs])
        params = np.concatenate([[float(n), float(m), float(self.table_dt), float(self.stiffness_damping)], self.force])
        return ResidualKernel(
            _linear_residual,
            params,
            arrays,
            np.ascontiguousarray(self.stiffness_tables, dtype=float),
            eps=np.full(n, 1e-9),
            eps_weight=np.ones(n),
            force_scale=max(1.0, float(np.max(np.abs(self.force)))),
            iteration_matrix=_linear_iteration_matrix,
            work_size=m,
            refresh_every=8,
        )


@numba.njit(cache=True)
def _springs_at(t, params, tables, kk):  # pragma: no cover - compiled
    """k_j(t) of the periodic tables (linear interpolation) into kk."""
    tab_dt = params[2]
    p = tables.shape[1]
    x = t / tab_dt
    i0 = int(math.floor(x))
    fr = x - i0
    i0 = i0 % p
    i1 = (i0 + 1) % p
    for j in range(kk.shape[0]):
        kk[j] = tables[j, i0] * (1.0 - fr) + tables[j, i1] * fr


@numba.njit(RESIDUAL_SIGNATURE, cache=True)
def _linear_residual(q, v, a, t, params, arrays, tables, work, out):  # pragma: no cover - compiled
    n = int(params[0])
    m = int(params[1])
    beta_k = params[3]
    kk = work[:m]
    _springs_at(t, params, tables, kk)
    for r in range(n):
        s = -params[4 + r]
        for c in range(n):
            s += arrays[r, c] * a[c] + arrays[n + r, c] * v[c] + arrays[2 * n + r, c] * q[c]
        out[r] = s
    for j in range(m):
        b = 3 * n + j
        dq = 0.0
        dv = 0.0
        for c in range(n):
            dq += arrays[b, c] * q[c]
            dv += arrays[b, c] * v[c]
        fj = kk[j] * (dq + beta_k * dv)
        for r in range(n):
            out[r] += fj * arrays[b, r]


@numba.njit(ITERATION_MATRIX_SIGNATURE, cache=True)
def _linear_iteration_matrix(q, v, a, t, params, arrays, tables, work, bp, gp, s):  # pragma: no cover - compiled
    n = int(params[0])
    m = int(params[1])
    beta_k = params[3]
    kk = work[:m]
    _springs_at(t, params, tables, kk)
    for r in range(n):
        for c in range(n):
            s[r, c] = bp * arrays[r, c] + gp * arrays[n + r, c] + arrays[2 * n + r, c]
    for j in range(m):
        b = 3 * n + j
        w = kk[j] * (1.0 + gp * beta_k)
        for r in range(n):
            for c in range(n):
                s[r, c] += w * arrays[b, r] * arrays[b, c]


Engine = Literal["numba", "numpy"]


def integrate_linear(
    system: LinearTimeVaryingSystem,
    d0: FloatArray,
    v0: FloatArray,
    *,
    method: GeneralizedAlpha,
    n_steps: int,
    output_every: int = 1,
    engine: Engine = "numba",
) -> TimeIntegration:
    """Integrate a linear time-varying system with generalized-alpha.

    The initial acceleration is ``M^-1 (f - C v_0 - K d_0)`` (eq 3.86).

    Parameters
    ----------
    system : LinearTimeVaryingSystem
        The matrices, springs, stiffness tables and force.
    d0, v0 : ndarray, shape (n,)
        Initial displacement and velocity, in the system's coordinates ([m] and [m/s] for the planetary model).
    method : GeneralizedAlpha
        Spectral radius, step and Newton tolerance.
    n_steps : int
        Number of steps.
    output_every : int
        Keep every n-th step.
    engine : {"numba", "numpy"}
        The compiled loop (:func:`integrate`) or the numpy reference (:func:`integrate_reference`).

    Returns
    -------
    TimeIntegration
        The sampled displacement, velocity and acceleration from t = 0, with the integrator's statistics.

    Raises
    ------
    InputError
        If d0 or v0 is not n finite values, ``engine`` is neither "numba" nor "numpy", or ``n_steps`` or
        ``output_every`` is not an integer >= 1.
    ConvergenceError
        If a step does not converge or the solution is not finite (see :func:`integrate`).
    """
    n = system.mass.shape[0]
    d, v = checked_initial_state(d0, v0, n)
    c0, k0 = system.matrices(0.0)
    if engine == "numpy":
        return integrate_reference(
            lambda x: system.mass,
            lambda x, xd, t: (lambda ck: ck[0] @ xd + ck[1] @ x)(system.matrices(t)),
            lambda x, xd, a, t: system.matrices(t)[::-1],
            lambda t: system.force,
            d,
            v,
            method=method,
            n_steps=n_steps,
            output_every=output_every,
        )
    if engine != "numba":
        raise InputError(f"engine = {engine!r}: must be 'numba' or 'numpy'")
    a0 = np.linalg.solve(system.mass, system.force - c0 @ v - k0 @ d)  # eq 3.86
    return integrate(system.kernel(), d, v, a0, method=method, n_steps=n_steps, output_every=output_every)

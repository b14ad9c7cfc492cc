"""Generalized-alpha time integration (Chung & Hulbert 1993), parameterised by the spectral radius rho_inf.

Chung & Hulbert's convention (the thesis's eqs 3.81-3.92)::

    alpha_m = (2 rho - 1)/(rho + 1),  alpha_f = rho/(rho + 1),
    gamma = 1/2 - alpha_m + alpha_f,  beta = (1 - alpha_m + alpha_f)**2 / 4.

``rho_inf`` is the spectral radius of the amplification matrix as omega h -> inf:
1 means no numerical dissipation at all (the thesis's alpha_m = alpha_f = 1/2 is
exactly this case, the trapezoidal rule; docs/ERRATA.md E-DY-15), smaller values
damp spurious high-frequency modes while keeping second-order accuracy. The
default is 0.8.

Two forms are provided:

- :func:`integrate_linear` for ``M a + C(t) v + K(t) d = f`` with
  ``K(t) = K_0 + sum_j k_j(t) b_j b_j^T`` and ``C(t) = C_0 + beta_k sum_j k_j(t) b_j b_j^T``,
  the stiffnesses k_j(t) given as periodic tables. One compiled (numba, cached)
  kernel and one plain numpy implementation sit behind the same interface.
- :func:`integrate_nonlinear` for ``M(x) x'' + N(x, x', t) = f(t)`` by Newton
  iteration in the form of Arnold & Bruels (2007), which enforces equilibrium at
  t_{n+1}; a step whose Newton iteration does not converge raises an error
  naming the time and the residual.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

import numba
import numpy as np

from gearfault.core.errors import GearfaultError, InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import require_int, require_positive, require_real
from gearfault.dynamics._linalg import lu_factor, lu_solve
from gearfault.dynamics._progress import tick as _progress_tick


class ConvergenceError(GearfaultError, RuntimeError):
    """Newton iteration of an implicit step did not converge."""


@dataclass(frozen=True, slots=True)
class GeneralizedAlpha:
    """Algorithmic parameters of the generalized-alpha method for a spectral radius ``rho_inf`` in [0, 1]."""

    rho_inf: float = 0.8

    def __post_init__(self) -> None:
        r = require_real(self.rho_inf, "rho_inf")
        if not 0.0 <= r <= 1.0:
            raise InputError(f"rho_inf = {r:g}: must lie in [0, 1] (1: no numerical dissipation)")

    @property
    def alpha_m(self) -> float:
        """(2 rho - 1)/(rho + 1)."""
        return (2 * self.rho_inf - 1) / (self.rho_inf + 1)

    @property
    def alpha_f(self) -> float:
        """rho/(rho + 1)."""
        return self.rho_inf / (self.rho_inf + 1)

    @property
    def gamma(self) -> float:
        """1/2 - alpha_m + alpha_f."""
        return 0.5 - self.alpha_m + self.alpha_f

    @property
    def beta(self) -> float:
        """(1 - alpha_m + alpha_f)**2 / 4."""
        return 0.25 * (1 - self.alpha_m + self.alpha_f) ** 2

    def amplification_matrix(self, omega_h: float, zeta: float = 0.0) -> FloatArray:
        """Amplification matrix of one step for the SDOF ``a + 2 zeta w v + w**2 d = 0`` (state d, h v, h**2 a)."""
        am, af, g, b = self.alpha_m, self.alpha_f, self.gamma, self.beta
        w2 = omega_h**2
        c = 2 * zeta * omega_h
        # Unknown state y_{n+1} = (d, hv, h^2 a)_{n+1}; A1 y_{n+1} = A0 y_n.
        a1 = np.array(
            [
                [1.0, 0.0, -b],
                [0.0, 1.0, -g],
                [(1 - af) * w2, (1 - af) * c, 1 - am],
            ]
        )
        a0 = np.array(
            [
                [1.0, 1.0, 0.5 - b],
                [0.0, 1.0, 1 - g],
                [-af * w2, -af * c, -am],
            ]
        )
        return np.linalg.solve(a1, a0)

    def spectral_radius(self, omega_h: float, zeta: float = 0.0) -> float:
        """Largest eigenvalue modulus of :meth:`amplification_matrix`."""
        return float(np.max(np.abs(np.linalg.eigvals(self.amplification_matrix(omega_h, zeta)))))


@dataclass(frozen=True)
class LinearTimeVaryingSystem:
    """``M a + C(t) v + K(t) d = f`` with time-varying spring stiffnesses given as periodic tables.

    Parameters
    ----------
    mass : ndarray, shape (n, n)
    damping : ndarray, shape (n, n)
        Constant part C_0 of the damping.
    stiffness : ndarray, shape (n, n)
        Constant part K_0 of the stiffness.
    springs : ndarray, shape (m, n)
        Deflection vectors b_j of the time-varying springs (delta_j = b_j . d).
    stiffness_tables : ndarray, shape (m, p)
        k_j sampled at t = i * table_dt, periodic with period p * table_dt (N/m).
    table_dt : float
        Sampling interval of the tables (s).
    stiffness_damping : float
        beta_k: the springs contribute beta_k k_j(t) b_j b_j^T to C (s).
    force : ndarray, shape (n,)
        Constant external force f.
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
        """k_j(t) by linear interpolation in the periodic tables (N/m)."""
        p = self.stiffness_tables.shape[1]
        x = t / self.table_dt
        i0 = math.floor(x)
        fr = x - i0
        i0 %= p
        return self.stiffness_tables[:, i0] * (1 - fr) + self.stiffness_tables[:, (i0 + 1) % p] * fr

    def matrices(self, t: float) -> tuple[FloatArray, FloatArray]:
        """C(t) and K(t)."""
        k = self.spring_stiffness(t)
        km = np.einsum("j,ji,jk->ik", k, self.springs, self.springs)
        return self.damping + self.stiffness_damping * km, self.stiffness + km


@dataclass(frozen=True)
class TimeIntegration:
    """Sampled solution: time (n_out,), displacement/velocity/acceleration (n_dof, n_out)."""

    time_s: FloatArray
    displacement: FloatArray
    velocity: FloatArray
    acceleration: FloatArray
    rho_inf: float
    step_s: float


def _check_common(h: float, n_steps: int, every: int, d0: FloatArray, v0: FloatArray, n: int) -> None:
    require_positive(h, "step_s")
    require_int(n_steps, "n_steps", minimum=1)
    require_int(every, "output_every", minimum=1)
    for name, x in (("d0", d0), ("v0", v0)):
        if x.shape != (n,) or not np.all(np.isfinite(x)):
            raise InputError(f"{name} has shape {x.shape}: need {n} finite values")


def _linear_numpy(sys: LinearTimeVaryingSystem, d0, v0, h, n_steps, every, ga: GeneralizedAlpha):  # type: ignore[no-untyped-def]
    am, af, g, b = ga.alpha_m, ga.alpha_f, ga.gamma, ga.beta
    m = sys.mass
    c0, k0 = sys.matrices(0.0)
    d, v = d0.copy(), v0.copy()
    a = np.linalg.solve(m, sys.force - c0 @ v - k0 @ d)  # eq 3.86
    n_out = n_steps // every + 1
    out = np.empty((3, d.size, n_out))
    j = 0
    for step in range(n_steps + 1):
        if step % every == 0:
            out[0, :, j], out[1, :, j], out[2, :, j] = d, v, a
            j += 1
        if step == n_steps:
            break
        _progress_tick(step + 1, n_steps)
        t_af = (step + 1 - af) * h
        c, k = sys.matrices(t_af)
        d_pred = d + h * v + h * h * (0.5 - b) * a
        v_pred = v + h * (1 - g) * a
        lhs = (1 - am) * m + (1 - af) * h * g * c + (1 - af) * h * h * b * k
        rhs = sys.force - am * (m @ a) - c @ ((1 - af) * v_pred + af * v) - k @ ((1 - af) * d_pred + af * d)
        a_new = np.linalg.solve(lhs, rhs)
        d = d_pred + h * h * b * a_new
        v = v_pred + h * g * a_new
        a = a_new
    return out


@numba.njit(cache=True)
def _solve_inplace(a, b):  # pragma: no cover - compiled
    """Solve a x = b with partial pivoting; overwrites a."""
    piv = lu_factor(a)
    return lu_solve(a, piv, b)


@numba.njit(cache=True)
def _linear_kernel(
    m, c0, k0, springs, tables, tab_dt, beta_k, force, d0, v0, h, n_steps, every, am, af, g, b
):  # pragma: no cover
    n = d0.shape[0]
    ns = springs.shape[0]
    p = tables.shape[1]
    kk = np.empty(ns)

    def build(t, cmat, kmat):
        x = t / tab_dt
        i0 = int(math.floor(x))
        fr = x - i0
        i0 = i0 % p
        i1 = (i0 + 1) % p
        for j in range(ns):
            kk[j] = tables[j, i0] * (1.0 - fr) + tables[j, i1] * fr
        for r in range(n):
            for cc in range(n):
                s = 0.0
                for j in range(ns):
                    s += kk[j] * springs[j, r] * springs[j, cc]
                kmat[r, cc] = k0[r, cc] + s
                cmat[r, cc] = c0[r, cc] + beta_k * s

    cmat = np.empty((n, n))
    kmat = np.empty((n, n))
    lhs = np.empty((n, n))
    rhs = np.empty(n)
    build(0.0, cmat, kmat)
    d = d0.copy()
    v = v0.copy()
    for r in range(n):
        s = force[r]
        for cc in range(n):
            s -= cmat[r, cc] * v[cc] + kmat[r, cc] * d[cc]
        rhs[r] = s
        for cc in range(n):
            lhs[r, cc] = m[r, cc]
    a = _solve_inplace(lhs, rhs)
    n_out = n_steps // every + 1
    out = np.empty((3, n, n_out))
    dp = np.empty(n)
    vp = np.empty(n)
    j = 0
    pstep = max(n_steps // 100, 1)
    for step in range(n_steps + 1):
        if step % every == 0:
            for r in range(n):
                out[0, r, j] = d[r]
                out[1, r, j] = v[r]
                out[2, r, j] = a[r]
            j += 1
        if step == n_steps:
            break
        if (step + 1) % pstep == 0:
            with numba.objmode():
                _progress_tick(step + 1, n_steps)
        build((step + 1 - af) * h, cmat, kmat)
        for r in range(n):
            dp[r] = d[r] + h * v[r] + h * h * (0.5 - b) * a[r]
            vp[r] = v[r] + h * (1.0 - g) * a[r]
        for r in range(n):
            s = force[r]
            for cc in range(n):
                s -= am * m[r, cc] * a[cc]
                s -= cmat[r, cc] * ((1.0 - af) * vp[cc] + af * v[cc])
                s -= kmat[r, cc] * ((1.0 - af) * dp[cc] + af * d[cc])
                lhs[r, cc] = (
                    (1.0 - am) * m[r, cc] + (1.0 - af) * h * g * cmat[r, cc] + (1.0 - af) * h * h * b * kmat[r, cc]
                )
            rhs[r] = s
        a_new = _solve_inplace(lhs, rhs)
        for r in range(n):
            d[r] = dp[r] + h * h * b * a_new[r]
            v[r] = vp[r] + h * g * a_new[r]
            a[r] = a_new[r]
    return out


Engine = Literal["numba", "numpy"]


def integrate_linear(
    system: LinearTimeVaryingSystem,
    d0: FloatArray,
    v0: FloatArray,
    *,
    step_s: float,
    n_steps: int,
    rho_inf: float = 0.8,
    output_every: int = 1,
    engine: Engine = "numba",
) -> TimeIntegration:
    """Integrate a linear time-varying system with generalized-alpha (CH93 form, eq 3.83).

    The initial acceleration is ``M^-1 (f - C v_0 - K d_0)`` (eq 3.86).

    Parameters
    ----------
    system : LinearTimeVaryingSystem
    d0, v0 : ndarray, shape (n,)
        Initial displacement and velocity.
    step_s : float
        Time step h (s, > 0).
    n_steps : int
        Number of steps.
    rho_inf : float
        Spectral radius at infinite frequency, in [0, 1].
    output_every : int
        Keep every n-th step.
    engine : {"numba", "numpy"}
        Compiled kernel or the numpy reference implementation (same algorithm).
    """
    ga = GeneralizedAlpha(rho_inf)
    d0 = np.asarray(d0, dtype=float)
    v0 = np.asarray(v0, dtype=float)
    _check_common(step_s, n_steps, output_every, d0, v0, system.mass.shape[0])
    if engine == "numpy":
        out = _linear_numpy(system, d0, v0, step_s, n_steps, output_every, ga)
    elif engine == "numba":
        out = _linear_kernel(
            np.ascontiguousarray(system.mass, dtype=float),
            np.ascontiguousarray(system.damping, dtype=float),
            np.ascontiguousarray(system.stiffness, dtype=float),
            np.ascontiguousarray(system.springs, dtype=float),
            np.ascontiguousarray(system.stiffness_tables, dtype=float),
            float(system.table_dt),
            float(system.stiffness_damping),
            np.ascontiguousarray(system.force, dtype=float),
            d0,
            v0,
            float(step_s),
            int(n_steps),
            int(output_every),
            ga.alpha_m,
            ga.alpha_f,
            ga.gamma,
            ga.beta,
        )
    else:
        raise InputError(f"engine = {engine!r}: must be 'numba' or 'numpy'")
    if not np.all(np.isfinite(out)):
        raise ConvergenceError("generalized-alpha produced non-finite values: check the system matrices and the step")
    t = np.arange(out.shape[2]) * step_s * output_every
    return TimeIntegration(t, out[0], out[1], out[2], rho_inf, step_s)


def integrate_nonlinear(
    mass: Callable[[FloatArray], FloatArray],
    internal: Callable[[FloatArray, FloatArray, float], FloatArray],
    tangent: Callable[[FloatArray, FloatArray, FloatArray, float], tuple[FloatArray, FloatArray]],
    force: Callable[[float], FloatArray],
    d0: FloatArray,
    v0: FloatArray,
    *,
    step_s: float,
    n_steps: int,
    rho_inf: float = 0.8,
    output_every: int = 1,
    tol: float = 1e-10,
    max_iter: int = 20,
) -> TimeIntegration:
    """Integrate ``M(x) x'' + N(x, x', t) = f(t)`` (Arnold & Bruels 2007 generalized-alpha, Newton).

    Parameters
    ----------
    mass : callable ``mass(x) -> (n, n)``
    internal : callable ``internal(x, v, t) -> (n,)``
        N(x, x', t): velocity-dependent and elastic forces.
    tangent : callable ``tangent(x, v, a, t) -> (K_t, C_t)``
        ``K_t = d(M(x) a + N)/dx`` and ``C_t = dN/dv``.
    force : callable ``force(t) -> (n,)``
    d0, v0 : ndarray, shape (n,)
    step_s, n_steps, rho_inf, output_every
        As in :func:`integrate_linear`.
    tol : float
        Newton tolerance on the residual, relative to the force scale.
    max_iter : int
        Newton iterations per step before :class:`ConvergenceError`.

    Notes
    -----
    The initial acceleration solves ``M(x_0) a_0 = f(0) - N(x_0, v_0, 0)``; the
    thesis's eq 3.137 omits f(0) (docs/ERRATA.md E-DY-14).
    """
    ga = GeneralizedAlpha(rho_inf)
    d = np.asarray(d0, dtype=float).copy()
    v = np.asarray(v0, dtype=float).copy()
    _check_common(step_s, n_steps, output_every, d, v, d.size)
    h = step_s
    am, af, g, b = ga.alpha_m, ga.alpha_f, ga.gamma, ga.beta
    acc = np.linalg.solve(mass(d), force(0.0) - internal(d, v, 0.0))
    pseudo = acc.copy()
    bp = (1 - am) / (h * h * b * (1 - af))
    gp = g / (h * b)
    n_out = n_steps // output_every + 1
    out = np.empty((3, d.size, n_out))
    j = 0
    for step in range(n_steps + 1):
        if step % output_every == 0:
            out[0, :, j], out[1, :, j], out[2, :, j] = d, v, acc
            j += 1
        if step == n_steps:
            break
        t1 = (step + 1) * h
        a_new = (af * acc - am * pseudo) / (1 - am)
        d = d + h * v + h * h * (0.5 - b) * pseudo + h * h * b * a_new
        v = v + h * (1 - g) * pseudo + h * g * a_new
        x_acc = np.zeros_like(d)
        f1 = force(t1)
        scale = max(1.0, float(np.max(np.abs(f1))))
        for it in range(max_iter):
            r = mass(d) @ x_acc + internal(d, v, t1) - f1
            if not np.all(np.isfinite(r)):
                raise ConvergenceError(f"generalized-alpha: non-finite residual at t = {t1:.6g} s; reduce the step")
            kt, ct = tangent(d, v, x_acc, t1)
            s = bp * mass(d) + gp * ct + kt
            dx = np.linalg.solve(s, -r)
            d += dx
            v += gp * dx
            x_acc += bp * dx
            if np.max(np.abs(r)) <= tol * scale and it > 0:
                break
        else:
            r = mass(d) @ x_acc + internal(d, v, t1) - f1
            raise ConvergenceError(
                f"Newton iteration did not converge at t = {t1:.6g} s after {max_iter} iterations "
                f"(residual {np.max(np.abs(r)):.3e}, tolerance {tol * scale:.3e}); reduce the step or rho_inf"
            )
        a_new = a_new + (1 - af) / (1 - am) * x_acc
        pseudo = a_new
        acc = x_acc
    t = np.arange(out.shape[2]) * h * output_every
    return TimeIntegration(t, out[0], out[1], out[2], rho_inf, h)

"""Generalized-alpha time integration (Chung & Hulbert 1993), parameterised by the spectral radius rho_inf.

Chung & Hulbert's convention (the thesis's eqs 3.81-3.92)::

    alpha_m = (2 rho - 1)/(rho + 1),  alpha_f = rho/(rho + 1),
    gamma = 1/2 - alpha_m + alpha_f,  beta = (1 - alpha_m + alpha_f)**2 / 4.

``rho_inf`` is the spectral radius of the amplification matrix as omega h -> inf: 1 means no numerical
dissipation at all (the thesis's alpha_m = alpha_f = 1/2 is exactly this case, the trapezoidal rule;
docs/ERRATA.md E-DY-15); smaller values damp spurious high-frequency modes while keeping second-order
accuracy. The default is 0.8.

Every model integrates with one algorithm: the form of Arnold & Bruels (2007), which enforces equilibrium
``r(q, q', q'', t) = M(q) q'' + N(q, q', t) - f(t) = 0`` at t_{n+1} and carries a pseudo-acceleration ``a``
with ``(1 - alpha_m) a_{n+1} + alpha_m a_n = (1 - alpha_f) q''_{n+1} + alpha_f q''_n``; each step is a Newton
iteration on the displacement with the iteration matrix ``S = beta' M + gamma' C_t + K_t``. Its acceleration
output is q''(t_n) itself, second-order accurate. (In Chung & Hulbert's original form the acceleration variable
is the pseudo-acceleration, which approximates q'' at t_n + (alpha_m - alpha_f) h, h/9 early at rho_inf = 0.8:
a first-order error in an acceleration output, measured at 1.0 % against 0.39 % on the rotational planetary model
at h = 1.25 us.)

Two implementations of the same algorithm:

- :func:`integrate`, one compiled (numba, cached) step loop over a model's residual kernel, a compiled
  function of the fixed signature :data:`RESIDUAL_SIGNATURE` into which the model packs its data
  (:class:`ResidualKernel`); the iteration matrix is the model's analytic one or finite differences of the
  residual, reused (modified Newton) until convergence slows;
- :func:`integrate_reference`, the plain numpy loop over Python callables, the reference the tests compare with.

:func:`gearfault.dynamics.linear_systems.integrate_linear` integrates a linear time-varying system with either.
A step whose Newton iteration does not converge raises :class:`ConvergenceError` naming the time and the residual.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import numba
import numpy as np
from numba import types

from gearfault.core.errors import GearfaultError, InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import require_int, require_positive, require_real
from gearfault.dynamics._linalg import lu_factor, lu_solve_into
from gearfault.dynamics._progress import tick as _progress_tick


class ConvergenceError(GearfaultError, RuntimeError):
    """Newton iteration of an implicit step did not converge."""


@dataclass(frozen=True, slots=True)
class GeneralizedAlpha:
    """The generalized-alpha method: spectral radius, step and Newton iteration.

    Parameters
    ----------
    rho_inf : float
        Spectral radius at infinite frequency, in [0, 1] [-]; default 0.8.
    step_s : float
        Time step h [s]; default 5e-6.
    tol : float
        Newton tolerance on the residual, relative to the largest generalised force (at least 1) [-].
    max_iter : int
        Newton iterations per step before :class:`ConvergenceError`.

    Raises
    ------
    InputError
        If ``rho_inf`` is not a real number in [0, 1], ``step_s`` or ``tol`` is not positive, or ``max_iter`` is not an
        integer >= 1.
    """

    rho_inf: float = 0.8
    step_s: float = 5e-6
    tol: float = 1e-7
    max_iter: int = 25

    def __post_init__(self) -> None:
        r = require_real(self.rho_inf, "rho_inf")
        if not 0.0 <= r <= 1.0:
            raise InputError(f"rho_inf = {r:g}: must lie in [0, 1] (1: no numerical dissipation)")
        require_positive(self.step_s, "step_s")
        require_positive(self.tol, "tol")
        require_int(self.max_iter, "max_iter", minimum=1)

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

    def describe(self) -> str:
        """One line for artefacts.

        Returns
        -------
        str
            The scheme, its form, ``rho_inf`` and the step in seconds.
        """
        return f"generalized-alpha (Arnold & Bruels form), rho_inf = {self.rho_inf:g}, step {self.step_s:g} s"

    def amplification_matrix(self, omega_h: float, zeta: float = 0.0) -> FloatArray:
        """Amplification matrix of one step for the SDOF ``a + 2 zeta w v + w**2 d = 0`` (state d, h v, h**2 a).

        Parameters
        ----------
        omega_h : float
            Natural frequency times step, omega h [rad].
        zeta : float
            Damping ratio [-].

        Returns
        -------
        ndarray, shape (3, 3)
            The matrix A with ``y_{n+1} = A y_n`` for the state ``y = (d, h v, h**2 a)`` of the step.
        """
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
        """Largest eigenvalue modulus of :meth:`amplification_matrix` (same parameters).

        Parameters
        ----------
        omega_h, zeta : float
            As for :meth:`amplification_matrix`.

        Returns
        -------
        float
            The spectral radius of one step; :attr:`rho_inf` as omega_h grows without bound.
        """
        return float(np.max(np.abs(np.linalg.eigvals(self.amplification_matrix(omega_h, zeta)))))


@dataclass(frozen=True)
class TimeIntegration:
    """A sampled solution and how it was obtained.

    Attributes
    ----------
    time_s : ndarray, shape (n_out,)
        Output times, from 0 in steps of ``output_every`` integration steps [s].
    displacement : ndarray, shape (n_dof, n_out)
        Generalised coordinates q in the model's coordinates [m] or [rad].
    velocity : ndarray, shape (n_dof, n_out)
        Their rates q' [m/s] or [rad/s].
    acceleration : ndarray, shape (n_dof, n_out)
        Their second derivatives q'' [m/s^2] or [rad/s^2].
    method : str
        The integrator and its parameters (:meth:`GeneralizedAlpha.describe` for generalized-alpha).
    step_s : float
        Integration step [s].
    statistics : mapping
        What the integrator reports: ``newton_iterations_per_step`` and, from the compiled loop,
        ``matrix_refreshes``; empty for the spur model's RK4.
    outputs : mapping of str to ndarray, shape (n_out,)
        Further sampled quantities of the model (mesh forces, contact states, ...); empty unless the model adds some.
    """

    time_s: FloatArray
    displacement: FloatArray
    velocity: FloatArray
    acceleration: FloatArray
    method: str
    step_s: float
    statistics: Mapping[str, float] = field(default_factory=dict)
    outputs: Mapping[str, np.ndarray] = field(default_factory=dict)

    @property
    def fs_hz(self) -> float:
        """Output rate (Hz)."""
        return 1.0 / float(self.time_s[1] - self.time_s[0]) if self.time_s.size > 1 else float("nan")


# ------------------------------------------------------------------------------------------------ compiled loop
_F1 = types.float64[::1]
_F2 = types.float64[:, ::1]
#: ``residual(q, v, a, t, params, arrays, tables, work, out)``: out = M(q) a + N(q, v, t) - f(t). A model packs its
#: data into a vector of parameters, a stack of matrices (rows) and its periodic tables; ``work`` is scratch space of
#: the kernel's ``work_size`` (nothing is allocated inside the step loop).
RESIDUAL_SIGNATURE = types.void(_F1, _F1, _F1, types.float64, _F1, _F2, _F2, _F1, _F1)
#: ``iteration_matrix(q, v, a, t, params, arrays, tables, work, bp, gp, S)``: S = bp M + gp C_t + K_t.
ITERATION_MATRIX_SIGNATURE = types.void(
    _F1, _F1, _F1, types.float64, _F1, _F2, _F2, _F1, types.float64, types.float64, _F2
)


@numba.njit(ITERATION_MATRIX_SIGNATURE, cache=True)
def no_iteration_matrix(q, v, a, t, params, arrays, tables, work, bp, gp, s):  # pragma: no cover - compiled
    """The placeholder of a model without an analytic iteration matrix (finite differences are used).

    It has :data:`ITERATION_MATRIX_SIGNATURE`, so that the compiled loop has a function to receive; the loop never
    calls it, and a call only writes NaN into ``s[0, 0]``.

    Parameters
    ----------
    q, v, a, t, params, arrays, tables, work, bp, gp : ndarray or float
        The arguments of an iteration matrix (see :data:`ITERATION_MATRIX_SIGNATURE`), unused.
    s : ndarray, shape (n, n)
        Output matrix; only ``s[0, 0]`` is written (NaN).
    """
    s[0, 0] = np.nan


@dataclass(frozen=True)
class ResidualKernel:
    """A model's compiled residual and the data it reads (see :data:`RESIDUAL_SIGNATURE`).

    Attributes
    ----------
    residual : numba function of :data:`RESIDUAL_SIGNATURE`
        Writes ``M(q) a + N(q, v, t) - f(t)`` (generalised forces, [N] or [N m]) into its last argument.
    params : ndarray, shape (p,)
        The model's packed parameters (the kernel's own layout).
    arrays : ndarray, shape (r, c)
        The model's stacked matrices (rows), e.g. M, C_0, K_0 and the spring vectors of a linear system.
    tables : ndarray, shape (m, k)
        Periodic tables the residual interpolates, e.g. mesh stiffness [N/m] sampled in time.
    eps : ndarray, shape (n,)
        Finite-difference step of each DOF for the iteration matrix, in the DOF's unit ([m] or [rad]).
    eps_weight : ndarray, shape (n,)
        Lengths that convert a correction of each DOF to a displacement (m per unit), for the step test.
    force_scale : float
        The largest generalised force (at least 1): the Newton tolerance is relative to it.
    iteration_matrix : numba function of :data:`ITERATION_MATRIX_SIGNATURE`, optional
        Analytic S; finite differences of the residual otherwise.
    work_size : int
        Scratch space the kernels need (floats).
    refresh_every : int
        Form the iteration matrix anew at the first iteration of a step once this many steps have passed since it
        was last formed (1: every step, exact Newton, one iteration for a linear residual); 0: only when
        convergence slows (modified Newton). Either way it is formed again whenever an iteration reduces the
        residual by less than 4x.
    """

    residual: object
    params: FloatArray
    arrays: FloatArray
    tables: FloatArray
    eps: FloatArray
    eps_weight: FloatArray
    force_scale: float
    iteration_matrix: object = None
    work_size: int = 1
    refresh_every: int = 0


@numba.njit(
    types.Tuple((types.float64[:, :, ::1], types.int64, types.int64, types.float64, types.float64))(
        types.FunctionType(RESIDUAL_SIGNATURE),
        types.FunctionType(ITERATION_MATRIX_SIGNATURE),
        types.boolean,
        types.int64,
        _F1,
        _F2,
        _F2,
        _F1,
        _F1,
        _F1,
        _F1,
        types.float64,
        types.int64,
        types.int64,
        types.float64,
        types.float64,
        types.float64,
        types.float64,
        types.float64,
        types.int64,
        _F1,
        _F1,
        types.float64,
    ),
    cache=True,
)
def _step_loop(
    residual,
    iteration_matrix,
    analytic,
    refresh_every,
    params,
    arrays,
    tables,
    work,
    q0,
    v0,
    a0,
    h,
    n_steps,
    every,
    am,
    af,
    g,
    bt,
    tol,
    max_iter,
    eps,
    eps_w,
    scale,
):  # pragma: no cover - compiled
    n = q0.shape[0]
    n_out = n_steps // every + 1
    out = np.empty((3, n, n_out))
    q = q0.copy()
    v = v0.copy()
    acc = a0.copy()
    acc_prev = a0.copy()
    acc_prev2 = a0.copy()
    a_first = np.empty(n)
    pseudo = a0.copy()
    bp = (1.0 - am) / (h * h * bt * (1.0 - af))
    gp = g / (h * bt)
    r = np.empty(n)
    r2 = np.empty(n)
    s_mat = np.empty((n, n))
    piv = np.arange(n)
    have_s = False
    x_acc = np.zeros(n)
    qt = np.empty(n)
    vt = np.empty(n)
    at = np.empty(n)
    rhs = np.empty(n)
    dx = np.empty(n)
    total_iter = 0
    n_refresh = 0
    last_refresh = 0
    j = 0
    fail_t = -1.0
    fail_res = 0.0
    pstep = max(n_steps // 100, 1)
    for step in range(n_steps + 1):
        if step % every == 0:
            for k in range(n):
                out[0, k, j] = q[k]
                out[1, k, j] = v[k]
                out[2, k, j] = acc[k]
            j += 1
        if step == n_steps:
            break
        if (step + 1) % pstep == 0:
            with numba.objmode():
                _progress_tick(step + 1, n_steps)
        t1 = (step + 1) * h
        for k in range(n):
            # Predictor: x''_{n+1} extrapolated quadratically from x''_n, x''_{n-1}, x''_{n-2} (linearly on the
            # second step, x''_n on the first): closer than Arnold & Bruels's 0, x''_n alone or the linear
            # extrapolation (15-DOF model at 5 us: 1.75 Newton corrections per step against 1.96 linear); the same
            # fixed point, fewer iterations.
            if step > 1:
                a_pred = 3.0 * acc[k] - 3.0 * acc_prev[k] + acc_prev2[k]
            elif step == 1:
                a_pred = 2.0 * acc[k] - acc_prev[k]
            else:
                a_pred = acc[k]
            a_first[k] = a_pred
            anew = ((1.0 - af) * a_pred + af * acc[k] - am * pseudo[k]) / (1.0 - am)
            q[k] = q[k] + h * v[k] + h * h * (0.5 - bt) * pseudo[k] + h * h * bt * anew
            v[k] = v[k] + h * (1.0 - g) * pseudo[k] + h * g * anew
            pseudo[k] = anew  # holds the predicted pseudo-acceleration for now
            x_acc[k] = a_pred
        converged = False
        prev = 1e300
        res = 0.0
        for it in range(max_iter):
            residual(q, v, x_acc, t1, params, arrays, tables, work, r)
            res = 0.0
            for k in range(n):
                if abs(r[k]) > res:
                    res = abs(r[k])
            if res != res:  # NaN
                break
            if res <= tol * scale:
                converged = True
                break
            if (
                (not have_s)
                or (it == 0 and refresh_every > 0 and step - last_refresh >= refresh_every)
                or (it > 0 and res > 0.25 * prev)
            ):
                if analytic:
                    iteration_matrix(q, v, x_acc, t1, params, arrays, tables, work, bp, gp, s_mat)
                else:
                    # Iteration matrix by finite differences along (dq, gp dq, bp dq).
                    for c in range(n):
                        for k in range(n):
                            qt[k] = q[k]
                            vt[k] = v[k]
                            at[k] = x_acc[k]
                        e = eps[c]
                        qt[c] += e
                        vt[c] += gp * e
                        at[c] += bp * e
                        residual(qt, vt, at, t1, params, arrays, tables, work, r2)
                        for k in range(n):
                            s_mat[k, c] = (r2[k] - r[k]) / e
                piv = lu_factor(s_mat)
                have_s = True
                n_refresh += 1
                last_refresh = step
            prev = res
            for k in range(n):
                rhs[k] = -r[k]
            lu_solve_into(s_mat, piv, rhs, dx)
            step_norm = 0.0
            for k in range(n):
                q[k] += dx[k]
                v[k] += gp * dx[k]
                x_acc[k] += bp * dx[k]
                if abs(dx[k]) * eps_w[k] > step_norm:
                    step_norm = abs(dx[k]) * eps_w[k]
            total_iter += 1
            # The residual has a round-off floor (total angles are large): also accept a correction that
            # moves no contact point by more than 1e-14 m.
            if step_norm < 1e-14 and it > 0:
                converged = True
                break
        if not converged:
            fail_t = t1
            fail_res = res
            break
        for k in range(n):
            pseudo[k] += (1.0 - af) / (1.0 - am) * (x_acc[k] - a_first[k])
            acc_prev2[k] = acc_prev[k]
            acc_prev[k] = acc[k]
            acc[k] = x_acc[k]
    return out, total_iter, n_refresh, fail_t, fail_res


def _c_array(x: FloatArray, ndim: int) -> FloatArray:
    """A C-contiguous, writeable float array of ``ndim`` dimensions (the compiled loop's argument types)."""
    a = np.atleast_2d(x) if ndim == 2 else np.ravel(x)
    return np.require(a, dtype=float, requirements=("C", "W"))


def checked_initial_state(
    d0: FloatArray, v0: FloatArray, n: int, names: tuple[str, str] = ("d0", "v0")
) -> tuple[FloatArray, FloatArray]:
    """Initial displacement and velocity as fresh, C-contiguous float copies, checked for shape and finiteness.

    Parameters
    ----------
    d0, v0 : array_like, shape (n,)
        Initial displacement and velocity, in the model's coordinates ([m] or [rad], and their rates).
    n : int
        Number of degrees of freedom.
    names : tuple of str
        The two arrays' names in error messages.

    Returns
    -------
    d0, v0 : ndarray, shape (n,)
        Float copies of the inputs (the caller may change them in place).

    Raises
    ------
    InputError
        If either does not have shape ``(n,)`` or holds a non-finite value; the message gives its name.
    """
    out = []
    for name, x in zip(names, (d0, v0), strict=True):
        a = np.ascontiguousarray(x, dtype=float)
        if a.shape != (n,) or not np.all(np.isfinite(a)):
            raise InputError(f"{name} has shape {a.shape}: need {n} finite values")
        out.append(a.copy())
    return out[0], out[1]


def integrate(
    kernel: ResidualKernel,
    d0: FloatArray,
    v0: FloatArray,
    a0: FloatArray,
    *,
    method: GeneralizedAlpha,
    n_steps: int,
    output_every: int = 1,
) -> TimeIntegration:
    """Integrate a model's residual kernel with generalized-alpha (the compiled loop).

    Parameters
    ----------
    kernel : ResidualKernel
        The model's compiled residual, its data and, optionally, its analytic iteration matrix.
    d0, v0, a0 : ndarray, shape (n,)
        Initial displacement, velocity and acceleration (a0 in equilibrium with d0, v0 at t = 0), in the model's
        coordinates ([m] or [rad], and their rates).
    method : GeneralizedAlpha
        Spectral radius, step, Newton tolerance and iteration limit.
    n_steps : int
        Number of steps of ``method.step_s`` (>= 1); the run spans ``n_steps * step_s`` seconds.
    output_every : int
        Keep every n-th step.

    Returns
    -------
    TimeIntegration
        ``n_steps // output_every + 1`` samples from t = 0, with the Newton iterations per step and the
        iteration-matrix refreshes as statistics.

    Raises
    ------
    InputError
        If ``n_steps`` or ``output_every`` is not an integer >= 1, or an initial vector is not ``n`` finite values.
    ConvergenceError
        If a step's Newton iteration does not converge within ``method.max_iter`` iterations (or meets a NaN), or
        the solution is not finite.
    """
    steps = require_int(n_steps, "n_steps", minimum=1)
    every = require_int(output_every, "output_every", minimum=1)
    n = int(np.size(d0))
    q0, v0_ = checked_initial_state(d0, v0, n)
    a0_, _ = checked_initial_state(a0, v0, n, names=("a0", "v0"))
    analytic = kernel.iteration_matrix is not None
    out, iters, refresh, fail_t, fail_res = _step_loop(
        kernel.residual,
        kernel.iteration_matrix if analytic else no_iteration_matrix,
        analytic,
        int(kernel.refresh_every),
        _c_array(kernel.params, 1),
        _c_array(kernel.arrays, 2),
        _c_array(kernel.tables, 2),
        np.zeros(max(int(kernel.work_size), 1)),
        q0,
        v0_,
        a0_,
        float(method.step_s),
        steps,
        every,
        method.alpha_m,
        method.alpha_f,
        method.gamma,
        method.beta,
        float(method.tol),
        int(method.max_iter),
        _c_array(kernel.eps, 1),
        _c_array(kernel.eps_weight, 1),
        float(kernel.force_scale),
    )
    if fail_t >= 0:
        raise ConvergenceError(
            f"Newton iteration did not converge at t = {fail_t:.6g} s (residual {fail_res:.3e}); "
            "reduce step_s or rho_inf"
        )
    if not np.all(np.isfinite(out)):
        raise ConvergenceError("generalized-alpha produced non-finite values: check the system matrices and the step")
    t = np.arange(out.shape[2]) * method.step_s * every
    stats = {"newton_iterations_per_step": iters / steps, "matrix_refreshes": float(refresh)}
    return TimeIntegration(t, out[0], out[1], out[2], method.describe(), method.step_s, stats)


def integrate_reference(
    mass: Callable[[FloatArray], FloatArray],
    internal: Callable[[FloatArray, FloatArray, float], FloatArray],
    tangent: Callable[[FloatArray, FloatArray, FloatArray, float], tuple[FloatArray, FloatArray]],
    force: Callable[[float], FloatArray],
    d0: FloatArray,
    v0: FloatArray,
    *,
    method: GeneralizedAlpha,
    n_steps: int,
    output_every: int = 1,
) -> TimeIntegration:
    """The same algorithm as :func:`integrate` in plain numpy over Python callables (the tests' reference).

    Parameters
    ----------
    mass : callable ``mass(x) -> (n, n)``
        The mass matrix M(x) at the displacement x.
    internal : callable ``internal(x, v, t) -> (n,)``
        N(x, x', t): velocity-dependent and elastic forces.
    tangent : callable ``tangent(x, v, a, t) -> (K_t, C_t)``
        ``K_t = d(M(x) a + N)/dx`` and ``C_t = dN/dv``.
    force : callable ``force(t) -> (n,)``
        The external generalised force f(t) at the time t [s].
    d0, v0 : ndarray, shape (n,)
        Initial displacement and velocity ([m] or [rad], and their rates); the initial acceleration follows.
    method : GeneralizedAlpha
        Spectral radius, step, Newton tolerance and iteration limit, as for :func:`integrate`.
    n_steps, output_every : int
        Number of steps and the output stride, as for :func:`integrate`.

    Returns
    -------
    TimeIntegration
        The sampled solution, with the Newton iterations per step as its only statistic.

    Raises
    ------
    InputError
        If ``n_steps`` or ``output_every`` is not an integer >= 1, or d0 or v0 is not n finite values.
    ConvergenceError
        If a residual is not finite or a step's Newton iteration does not converge within ``method.max_iter``.

    Notes
    -----
    The initial acceleration solves ``M(x_0) a_0 = f(0) - N(x_0, v_0, 0)``; the thesis's eq 3.137 omits f(0)
    (docs/ERRATA.md E-DY-14). The Newton tolerance is ``method.tol`` relative to the largest force (at least 1),
    and a step is also accepted once the residual stopped falling after an iteration (its round-off floor).
    """
    d = np.asarray(d0, dtype=float).copy()
    v = np.asarray(v0, dtype=float).copy()
    d, v = checked_initial_state(d, v, d.size)
    steps = require_int(n_steps, "n_steps", minimum=1)
    every = require_int(output_every, "output_every", minimum=1)
    h, tol, max_iter = method.step_s, method.tol, method.max_iter
    am, af, g, b = method.alpha_m, method.alpha_f, method.gamma, method.beta
    acc = np.linalg.solve(mass(d), force(0.0) - internal(d, v, 0.0))
    pseudo = acc.copy()
    bp = (1 - am) / (h * h * b * (1 - af))
    gp = g / (h * b)
    out = np.empty((3, d.size, steps // every + 1))
    j = 0
    total_iter = 0
    for step in range(steps + 1):
        if step % every == 0:
            out[0, :, j], out[1, :, j], out[2, :, j] = d, v, acc
            j += 1
        if step == steps:
            break
        _progress_tick(step + 1, steps)
        t1 = (step + 1) * h
        a_new = (acc - am * pseudo) / (1 - am)
        d = d + h * v + h * h * (0.5 - b) * pseudo + h * h * b * a_new
        v = v + h * (1 - g) * pseudo + h * g * a_new
        x_acc = acc.copy()
        f1 = force(t1)
        scale = max(1.0, float(np.max(np.abs(f1))))
        prev = np.inf
        for _it in range(max_iter):
            r = mass(d) @ x_acc + internal(d, v, t1) - f1
            if not np.all(np.isfinite(r)):
                raise ConvergenceError(f"generalized-alpha: non-finite residual at t = {t1:.6g} s; reduce the step")
            res = float(np.max(np.abs(r)))
            # converged, or at the residual's round-off floor just above the tolerance (it no longer falls)
            if res <= tol * scale or (res <= 1e3 * tol * scale and res > 0.5 * prev):
                break
            prev = res
            kt, ct = tangent(d, v, x_acc, t1)
            dx = np.linalg.solve(bp * mass(d) + gp * ct + kt, -r)
            d += dx
            v += gp * dx
            x_acc += bp * dx
            total_iter += 1
        else:
            r = mass(d) @ x_acc + internal(d, v, t1) - f1
            raise ConvergenceError(
                f"Newton iteration did not converge at t = {t1:.6g} s after {max_iter} iterations "
                f"(residual {np.max(np.abs(r)):.3e}, tolerance {tol * scale:.3e}); reduce the step or rho_inf"
            )
        pseudo = a_new + (1 - af) / (1 - am) * (x_acc - acc)
        acc = x_acc
    t = np.arange(out.shape[2]) * h * every
    stats = {"newton_iterations_per_step": total_iter / steps}
    return TimeIntegration(t, out[0], out[1], out[2], method.describe() + " (numpy reference)", h, stats)

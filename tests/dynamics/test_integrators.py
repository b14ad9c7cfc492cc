"""analytic + crosscheck + badinput: generalized-alpha (Chung & Hulbert 1993; Arnold & Bruels 2007 form): the compiled
step loop against the numpy reference, convergence orders, energy, and the acceleration output."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from gearfault.core.errors import InputError
from gearfault.dynamics.integrators import ConvergenceError, GeneralizedAlpha, integrate_reference
from gearfault.dynamics.linear_systems import LinearTimeVaryingSystem, integrate_linear


def GA(step_s, rho_inf=0.8, **kw):
    return GeneralizedAlpha(rho_inf=rho_inf, step_s=step_s, **kw)


W = 2 * np.pi * 10.0


def _sdof(zeta=0.0):
    m, k, c = np.eye(1), np.array([[W * W]]), np.array([[2 * zeta * W]])
    return LinearTimeVaryingSystem(m, c, k, np.zeros((1, 1)), np.zeros((1, 4)), 1.0, 0.0, np.zeros(1))


@pytest.mark.literature
def test_chung_hulbert_parameters():
    """REFERENCE-dynamics 4.1: alpha_m, alpha_f and spectral radii for rho_inf = 0.9, 0.8, 0.5."""
    table = {0.9: (0.4211, 0.4737), 0.8: (1 / 3, 4 / 9), 0.5: (0.0, 1 / 3), 1.0: (0.5, 0.5)}
    for rho, (am, af) in table.items():
        ga = GeneralizedAlpha(rho)
        assert (ga.alpha_m, ga.alpha_f) == pytest.approx((am, af), abs=5e-5)
        assert ga.beta >= 0.25 + 0.5 * (ga.alpha_f - ga.alpha_m) - 1e-15  # unconditional stability
    assert [round(GeneralizedAlpha(0.8).spectral_radius(x), 3) for x in (0.1, 10, 1e3)] == [1.0, 0.930, 0.808]


@pytest.mark.analytic
@pytest.mark.parametrize("rho", [0.0, 0.5, 0.8, 0.9, 1.0])
def test_high_frequency_spectral_radius_equals_rho(rho):
    # The limit is approached slowly (a defective triple eigenvalue): 1e-5 close at omega h = 1e8.
    assert GeneralizedAlpha(rho).spectral_radius(1e8) == pytest.approx(rho, abs=1e-5)


@pytest.mark.analytic
@pytest.mark.parametrize("zeta", [0.0, 0.05])
def test_second_order_convergence(zeta):
    wd = W * np.sqrt(1 - zeta**2)
    errs = []
    for h in (2e-3, 1e-3, 5e-4):
        n = round(0.5 / h)
        r = integrate_linear(_sdof(zeta), np.array([1.0]), np.array([0.0]), method=GA(h, tol=1e-12), n_steps=n)
        t = r.time_s
        exact = np.exp(-zeta * W * t) * (np.cos(wd * t) + zeta * W / wd * np.sin(wd * t))
        # the acceleration of the exact solution, from the equation of motion: -2 zeta W x' - W^2 x
        dexact = np.exp(-zeta * W * t) * (-W * W / wd) * np.sin(wd * t)
        acc_exact = -2 * zeta * W * dexact - W * W * exact
        errs.append((np.max(np.abs(r.displacement[0] - exact)), np.max(np.abs(r.acceleration[0] - acc_exact))))
    e = np.array(errs)
    orders = np.log2(e[:-1] / e[1:])
    # second order in displacement and in acceleration: the output acceleration is q''(t_n), not Chung & Hulbert's
    # auxiliary one (which lags by (alpha_f - alpha_m) h and converges at first order)
    assert orders.ravel() == pytest.approx([2.0] * 4, abs=0.15)


@pytest.mark.analytic
def test_rho_one_conserves_energy_of_undamped_system():
    rng = np.random.default_rng(3)
    a = rng.standard_normal((4, 4))
    k = a @ a.T + 4 * np.eye(4)
    m = np.diag([1.0, 2.0, 0.5, 1.5])
    sys = LinearTimeVaryingSystem(m, np.zeros((4, 4)), k, np.zeros((1, 4)), np.zeros((1, 3)), 1.0, 0.0, np.zeros(4))
    r = integrate_linear(
        sys, rng.standard_normal(4), rng.standard_normal(4), method=GA(0.05, 1.0, tol=1e-13), n_steps=4000
    )
    e = 0.5 * np.einsum("in,ij,jn->n", r.velocity, m, r.velocity) + 0.5 * np.einsum(
        "in,ij,jn->n", r.displacement, k, r.displacement
    )
    assert np.max(np.abs(e / e[0] - 1)) < 1e-10
    r8 = integrate_linear(sys, r.displacement[:, 0], r.velocity[:, 0], method=GA(0.05, 0.8), n_steps=4000)
    e8 = 0.5 * np.einsum("in,ij,jn->n", r8.velocity, m, r8.velocity) + 0.5 * np.einsum(
        "in,ij,jn->n", r8.displacement, k, r8.displacement
    )
    assert e8[-1] < 0.99 * e8[0]  # rho < 1 dissipates


@pytest.mark.crosscheck
def test_numba_kernel_equals_numpy_reference():
    rng = np.random.default_rng(11)
    n, m_springs = 6, 3
    a = rng.standard_normal((n, n))
    k0 = a @ a.T + n * np.eye(n)
    b = rng.standard_normal((m_springs, n))
    tables = 1.0 + 0.5 * rng.random((m_springs, 64))
    sys = LinearTimeVaryingSystem(
        np.diag(1 + rng.random(n)), 0.01 * k0, k0, b, tables, 1e-3, 1e-3, rng.standard_normal(n)
    )
    kw = dict(method=GA(2e-4, 0.7, tol=1e-13), n_steps=3000, output_every=7)
    x = integrate_linear(sys, np.zeros(n), np.ones(n), engine="numba", **kw)
    y = integrate_linear(sys, np.zeros(n), np.ones(n), engine="numpy", **kw)
    # one algorithm, two implementations: they part only by the Newton tolerance (the compiled loop reuses its
    # iteration matrix while the numpy one refactors it every iteration)
    np.testing.assert_allclose(x.displacement, y.displacement, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(x.acceleration, y.acceleration, rtol=1e-9, atol=1e-9)


@pytest.mark.crosscheck
def test_nonlinear_form_against_solve_ivp():
    """A forced, damped Duffing oscillator: second-order convergence to an rtol 1e-12 DOP853 reference."""
    eps = 5e3

    def mass(x):
        return np.eye(1)

    def internal(x, v, t):
        return np.array([W * W * x[0] + eps * x[0] ** 3 + 0.5 * v[0]])

    def tangent(x, v, a, t):
        return np.array([[W * W + 3 * eps * x[0] ** 2]]), np.array([[0.5]])

    def force(t):
        return np.array([10 * np.sin(30 * t)])

    ref = solve_ivp(
        lambda t, y: [y[1], 10 * np.sin(30 * t) - W * W * y[0] - eps * y[0] ** 3 - 0.5 * y[1]],
        (0, 0.5),
        [0.1, 0.0],
        method="DOP853",
        rtol=1e-12,
        atol=1e-14,
        dense_output=True,
    )
    errs = []
    for h in (1e-3, 5e-4, 2.5e-4):
        r = integrate_reference(
            mass,
            internal,
            tangent,
            force,
            np.array([0.1]),
            np.array([0.0]),
            method=GA(h, tol=1e-12),
            n_steps=round(0.5 / h),
        )
        errs.append(np.max(np.abs(r.displacement[0] - ref.sol(r.time_s)[0])))
    assert np.log2(errs[0] / errs[1]) == pytest.approx(2.0, abs=0.2)
    assert errs[-1] < 1e-4


@pytest.mark.crosscheck
def test_linear_system_through_the_reference_equals_its_compiled_kernel():
    """The same SDOF, once as a LinearTimeVaryingSystem through the compiled loop and once as Python callables
    through the numpy reference: one algorithm, equal to the Newton tolerance."""
    sys = _sdof(0.02)
    lin = integrate_linear(sys, np.array([1.0]), np.array([0.0]), method=GA(1e-3, tol=1e-12), n_steps=300)
    non = integrate_reference(
        lambda x: np.eye(1),
        lambda x, v, t: sys.stiffness @ x + sys.damping @ v,
        lambda x, v, a, t: (sys.stiffness, sys.damping),
        lambda t: np.zeros(1),
        np.array([1.0]),
        np.array([0.0]),
        method=GA(1e-3, tol=1e-12),
        n_steps=300,
    )
    np.testing.assert_allclose(lin.displacement, non.displacement, rtol=0, atol=1e-10)
    assert lin.statistics["newton_iterations_per_step"] <= 2.0


@pytest.mark.badinput
@pytest.mark.parametrize("rho", [-0.1, 1.5])
def test_rho_outside_range(rho):
    with pytest.raises(InputError, match=r"rho_inf = .*must lie in \[0, 1\]"):
        GeneralizedAlpha(rho)


@pytest.mark.badinput
@pytest.mark.parametrize("h", [0.0, -1e-3])
def test_non_positive_step(h):
    with pytest.raises(InputError, match=r"step_s = .*must be > 0"):
        integrate_linear(_sdof(), np.array([1.0]), np.array([0.0]), method=GA(h), n_steps=10)


@pytest.mark.badinput
def test_newton_failure_names_time_and_residual():
    def internal(x, v, t):
        return np.array([np.sign(x[0]) * 1e6 + x[0]])  # discontinuous: Newton cannot converge

    with pytest.raises(ConvergenceError, match=r"did not converge at t = .* s after 5 iterations \(residual"):
        integrate_reference(
            lambda x: np.eye(1),
            internal,
            lambda x, v, a, t: (np.eye(1), np.zeros((1, 1))),
            lambda t: np.zeros(1),
            np.array([0.5]),
            np.array([0.0]),
            method=GA(1e-3, max_iter=5),
            n_steps=10,
        )

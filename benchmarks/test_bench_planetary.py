"""benchmark: the 15-DOF planetary model under generalized-alpha, against scipy solve_ivp (Radau, LSODA).

- ``test_genalpha_us_per_step``: 20 000 steps of the default step (extra_info: us per step; goal <= 2 us on 2
  cores). Its
  in-run baseline (``finite_difference_over_analytic``) is the same steps with the iteration matrix by finite
  differences, reused until convergence slows: the model's Newton before it had an analytic matrix;
- ``test_genalpha_one_carrier_revolution``: one carrier revolution (0.762 s) at the default step, output at
  20 kHz;
- ``test_solve_ivp_*``: one mesh period (7.6 ms) with the compiled first-order right-hand side (the same
  residual and mass matrix) at rtol 1e-3, against gen-alpha at the largest step whose error (against a DOP853
  rtol 1e-11 reference) is no worse, found by bisection to within 2**(-5) of a factor of two: matched accuracy.
  extra_info holds the errors and the time ratio.

`make test` runs each body once without timing, as a correctness check.
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from gearfault.dynamics.integrators import GeneralizedAlpha, integrate
from gearfault.dynamics.lin_parker import lin_parker_1999_example
from gearfault.dynamics.planetary_nonlinear import NONLINEAR_DEFAULT_STEP_S, NonlinearPlanetaryModel
from gearfault.gears.examples import thesis_simulation_gearset

MODEL = NonlinearPlanetaryModel(thesis_simulation_gearset(), lin_parker_1999_example(3), points_per_mesh=64)
H = NONLINEAR_DEFAULT_STEP_S  # the step users run (1.25 us: <= 1 % RMS acceleration error)


@pytest.fixture(scope="module")
def window():
    """One mesh period: a DOP853 rtol 1e-11 reference, solve_ivp errors at rtol 1e-3 and the largest gen-alpha
    step whose error is no worse (matched accuracy). Computed once, untimed."""
    t_end = MODEL.kin.mesh_period_s
    rhs, y0 = MODEL.first_order_rhs()
    ref = solve_ivp(rhs, (0, t_end), y0, method="DOP853", rtol=1e-11, atol=1e-14, dense_output=True)
    n = MODEL.n_dof
    sel = [0, 1, 3, 4] + [6 + 3 * i for i in range(3)] + [7 + 3 * i for i in range(3)]

    def err(times, q):
        exact = ref.sol(times)[:n]
        return float(np.max(np.abs(q[sel] - exact[sel])) / np.max(np.abs(exact[sel])))

    ga = {}
    for h in (5e-6, 2.5e-6, 1.25e-6, 6.25e-7, 3.125e-7):
        sol = MODEL.simulate(duration_s=t_end, method=GeneralizedAlpha(step_s=h))
        ga[h] = err(sol.time_s, sol.displacement)

    def ga_err(h):
        if h not in ga:
            sol = MODEL.simulate(duration_s=t_end, method=GeneralizedAlpha(step_s=h))
            ga[h] = err(sol.time_s, sol.displacement)
        return ga[h]

    matched = {}
    for method in ("Radau", "LSODA"):
        s = solve_ivp(rhs, (0, t_end), y0, method=method, rtol=1e-3, atol=1e-12, dense_output=True)
        times = np.linspace(0, t_end, 400)
        e = err(times, s.sol(times)[:n])
        ok = [h for h, ge in ga.items() if ge <= e]
        if not ok:
            matched[method] = (e, min(ga))
            continue
        # the grid halves the step: bisect (in log step) between the largest step no worse and the next one up,
        # so that gen-alpha is not run at up to twice the steps matched accuracy needs
        lo = max(ok)
        hi = min((h for h in ga if h > lo), default=2 * lo)
        for _ in range(5):
            mid = float(np.sqrt(lo * hi))
            lo, hi = (mid, hi) if ga_err(mid) <= e else (lo, mid)
        matched[method] = (e, lo)
    return {"t_end": t_end, "rhs": rhs, "y0": y0, "ga": ga, "matched": matched}


def test_genalpha_us_per_step(benchmark):
    MODEL.simulate(
        duration_s=0.008, method=GeneralizedAlpha(step_s=H)
    )  # compile and fill the model's setup cache outside the timing
    n_steps = 20000
    res = benchmark.pedantic(
        MODEL.simulate,
        kwargs=dict(duration_s=n_steps * H, method=GeneralizedAlpha(step_s=H), output_every=20),
        rounds=3,
        iterations=1,
    )
    sol = res
    benchmark.extra_info.update(sol.statistics)
    if benchmark.stats is not None:
        benchmark.extra_info["us_per_step"] = benchmark.stats.stats.median / n_steps * 1e6
    benchmark.extra_info["goal_us_per_step"] = 2.0
    assert np.all(np.isfinite(sol.acceleration))
    # The in-run baseline: the iteration matrix by finite differences, reused until convergence slows (same
    # residual, same predictor). Timed alternately with the analytic matrix, so that a noisy host slows both alike.
    kernel = MODEL.kernel()
    fd_kernel = dataclasses.replace(kernel, iteration_matrix=None, refresh_every=0)
    q0, v0 = MODEL.initial_state()
    a0 = sol.acceleration[:, 0].copy()
    method = GeneralizedAlpha(step_s=H)
    times: dict[str, list[float]] = {"analytic": [], "fd": []}
    runs = {}
    for _ in range(3 if benchmark.stats is not None else 1):
        for name, k in (("analytic", kernel), ("fd", fd_kernel)):
            t0 = time.perf_counter()
            runs[name] = integrate(k, q0, v0, a0, method=method, n_steps=n_steps, output_every=20)
            times[name].append(time.perf_counter() - t0)
    fd = runs["fd"]
    benchmark.extra_info["finite_difference_iterations_per_step"] = fd.statistics["newton_iterations_per_step"]
    if benchmark.stats is not None:
        benchmark.extra_info["finite_difference_over_analytic"] = float(
            np.median(times["fd"]) / np.median(times["analytic"])
        )
    scale = np.abs(fd.acceleration).max(axis=1)
    assert np.max(np.abs(fd.acceleration - sol.acceleration).max(axis=1) / scale) < 1e-4  # the same solution


def test_genalpha_one_carrier_revolution(benchmark):
    t_rev = 1 / abs(MODEL.kin.carrier_speed_hz)
    sol = benchmark.pedantic(
        MODEL.simulate,
        kwargs=dict(duration_s=t_rev, method=GeneralizedAlpha(step_s=H), output_every=40),
        rounds=3,
        iterations=1,
    )
    benchmark.extra_info["carrier_revolution_s"] = t_rev
    benchmark.extra_info.update(sol.statistics)
    assert sol.time_s[-1] == pytest.approx(t_rev, abs=2 * H * 40)


@pytest.mark.parametrize("method", ["Radau", "LSODA"])
def test_solve_ivp_one_mesh_period(benchmark, window, method):
    e, h = window["matched"][method]
    MODEL.simulate(duration_s=window["t_end"], method=GeneralizedAlpha(step_s=h))  # setup cached, as solve_ivp's
    ga_times = []
    for _ in range(3):  # as many rounds as solve_ivp's, and their median
        t0 = time.perf_counter()
        MODEL.simulate(duration_s=window["t_end"], method=GeneralizedAlpha(step_s=h))
        ga_times.append(time.perf_counter() - t0)
    ga_time = float(np.median(ga_times))
    out = benchmark.pedantic(
        solve_ivp,
        args=(window["rhs"], (0, window["t_end"]), window["y0"]),
        kwargs=dict(method=method, rtol=1e-3, atol=1e-12),
        rounds=3,
        iterations=1,
    )
    benchmark.extra_info.update(
        {
            "rtol": 1e-3,
            "goal_min_ratio_to_genalpha": 20.0,
            "error": e,
            "genalpha_step_s": h,
            "genalpha_error": window["ga"][h],
            "genalpha_time_s": ga_time,
            "genalpha_errors": {str(k): v for k, v in window["ga"].items()},
        }
    )
    if benchmark.stats is not None:
        benchmark.extra_info["ratio_to_genalpha"] = benchmark.stats.stats.median / ga_time
    assert out.success

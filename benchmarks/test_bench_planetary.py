"""benchmark: the 15-DOF planetary model under generalized-alpha, against scipy solve_ivp (Radau, LSODA).

- ``test_genalpha_us_per_step``: 20 000 steps of 5 us (extra_info: us per step; goal <= 3 us on 2 cores);
- ``test_genalpha_one_carrier_revolution``: one carrier revolution (0.762 s) at 5 us, 10 points per period
  of 20 kHz;
- ``test_solve_ivp_*``: one mesh period (7.6 ms) with a Python right-hand side around the same compiled
  residual, at the loosest rtol whose error against a tight Radau reference is no worse than gen-alpha's at
  5 us (chosen once, untimed); extra_info holds the errors and the time ratio.

`make test` runs each body once without timing, as a correctness check.
"""

from __future__ import annotations

import time

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from gearfault.dynamics.lin_parker import lin_parker_1999_example
from gearfault.dynamics.planetary_nonlinear import NonlinearPlanetaryModel
from gearfault.gears.examples import thesis_simulation_gearset

MODEL = NonlinearPlanetaryModel(thesis_simulation_gearset(), lin_parker_1999_example(3), points_per_mesh=64)
H = 5e-6


def _rhs_factory(model):
    q0, v0 = model.initial_state()
    n = model.n_dof
    z = np.zeros(n)

    def rhs(t, y):
        q, v = y[:n], y[n:]
        r0 = model.residual(q, v, z, t)
        m = model.mass_matrix(q)
        return np.concatenate([v, np.linalg.solve(m, -r0)])

    return rhs, np.concatenate([q0, v0])


@pytest.fixture(scope="module")
def window():
    """Reference over one mesh period, gen-alpha's error at 5 us, and the matching solve_ivp tolerances."""
    t_end = MODEL._rot.kin.mesh_period_s
    rhs, y0 = _rhs_factory(MODEL)
    ref = solve_ivp(rhs, (0, t_end), y0, method="Radau", rtol=1e-10, atol=1e-14, dense_output=True)
    sol, _ = MODEL.simulate(duration_s=t_end, step_s=H, static_start=True)
    n = MODEL.n_dof

    def err(times, q):
        exact = ref.sol(times)[:n]
        sel = [0, 1, 3, 4] + [6 + 3 * i for i in range(3)] + [7 + 3 * i for i in range(3)]
        return float(np.max(np.abs(q[sel] - exact[sel])) / np.max(np.abs(exact[sel])))

    ga_err = err(sol.time_s, sol.displacement)
    chosen = {}
    for method in ("Radau", "LSODA"):
        for rtol in (1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8):
            s = solve_ivp(rhs, (0, t_end), y0, method=method, rtol=rtol, atol=1e-12, dense_output=True)
            e = err(sol.time_s, s.sol(sol.time_s)[:n])
            if e <= ga_err:
                chosen[method] = (rtol, e)
                break
        else:
            chosen[method] = (1e-8, e)
    return {"t_end": t_end, "rhs": rhs, "y0": y0, "ga_err": ga_err, "chosen": chosen}


def test_genalpha_us_per_step(benchmark):
    MODEL.simulate(duration_s=0.008, step_s=H)  # compile outside the timing
    n_steps = 20000
    res = benchmark.pedantic(
        MODEL.simulate, kwargs=dict(duration_s=n_steps * H, step_s=H, output_every=20), rounds=3, iterations=1
    )
    sol, stats = res
    benchmark.extra_info.update(stats)
    if benchmark.stats is not None:
        benchmark.extra_info["us_per_step"] = benchmark.stats.stats.median / n_steps * 1e6
    assert np.all(np.isfinite(sol.acceleration))


def test_genalpha_one_carrier_revolution(benchmark):
    t_rev = 1 / abs(MODEL._rot.kin.carrier_speed_hz)
    sol, stats = benchmark.pedantic(
        MODEL.simulate, kwargs=dict(duration_s=t_rev, step_s=H, output_every=10), rounds=1, iterations=1
    )
    benchmark.extra_info["carrier_revolution_s"] = t_rev
    benchmark.extra_info.update(stats)
    assert sol.time_s[-1] == pytest.approx(t_rev, abs=2 * H * 10)


@pytest.mark.parametrize("method", ["Radau", "LSODA"])
def test_solve_ivp_one_mesh_period(benchmark, window, method):
    rtol, e = window["chosen"][method]
    t0 = time.perf_counter()
    MODEL.simulate(duration_s=window["t_end"], step_s=H)
    ga_time = time.perf_counter() - t0
    out = benchmark.pedantic(
        solve_ivp,
        args=(window["rhs"], (0, window["t_end"]), window["y0"]),
        kwargs=dict(method=method, rtol=rtol, atol=1e-12),
        rounds=1,
        iterations=1,
    )
    benchmark.extra_info.update(
        {"rtol": rtol, "error": e, "genalpha_error": window["ga_err"], "genalpha_time_s": ga_time}
    )
    if benchmark.stats is not None:
        benchmark.extra_info["ratio_to_genalpha"] = benchmark.stats.stats.median / ga_time
    assert out.success

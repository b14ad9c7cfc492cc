"""benchmark: the FS-TAR order grid and the model PSD map (thesis chapter 7 sizes).

- ``test_order_grid_full``: the thesis grid na = 2..40 x pa = 1..15 (585 models, ps = 1) on 8 533 samples
  (one carrier revolution at 51.2 kHz), Gram + Cholesky; goal <= 0.5 s on 2 cores.
- ``test_order_grid_subgrid_fast`` / ``test_order_grid_subgrid_naive``: the same sub-grid (na = 30..34 x
  pa = 7..9, 15 models) by the fast path and by one numpy lstsq per model, in the same run; the naive test
  stores the time ratio and an extrapolation of the naive loop to the full grid (cost ~ N' k^2 per model).
- ``test_psd_map``: the model PSD of an FS-TAR(32) at 8 533 times x 2 048 frequencies; goal <= 0.2 s.

`make test` runs each body once without timing, as a correctness check.
"""

from __future__ import annotations

import time

import numpy as np
import pytest

from gearfault.tsmodels import Basis, fit_fstar, model_psd, select_fstar_order, simulate_tarma

N = 8533
SUB = dict(na_range=range(30, 35), pa_range=range(7, 10))


@pytest.fixture(scope="module")
def signal():
    """A TAR(4) with coefficients on 5 functions of the thesis basis: a realistic grid problem."""
    g = Basis.complete("thesis", 5).evaluate(N)
    r = 0.9
    base = np.convolve([1, -2 * r * np.cos(2 * np.pi * 0.08), r * r], [1, -2 * r * np.cos(2 * np.pi * 0.27), r * r])
    theta = np.zeros((4, 5))
    theta[:, 0] = base[1:]
    theta[0, 1:] = [0.05, -0.04, 0.04, 0.03]
    theta[1, 1:] = [-0.03, 0.04, 0.03, -0.04]
    return simulate_tarma(theta @ g, np.ones(N), rng=np.random.default_rng(0))


def test_order_grid_full(benchmark, signal):
    g = benchmark.pedantic(
        select_fstar_order, args=(signal,), kwargs=dict(na_range=range(2, 41), pa_range=range(1, 16)), rounds=5
    )
    assert g.bic.shape == (39, 15) and set(g.solver) <= {"cholesky", "qr"}
    benchmark.extra_info.update(best=(g.best_na, g.best_pa), goal_s=0.5)


def test_order_grid_subgrid_fast(benchmark, signal):
    g = benchmark.pedantic(select_fstar_order, args=(signal,), kwargs=SUB, rounds=3)
    assert g.bic.shape == (5, 3)


def test_order_grid_subgrid_naive(benchmark, signal):
    t = time.perf_counter()
    fast = select_fstar_order(signal, **SUB)
    t_fast = time.perf_counter() - t
    t = time.perf_counter()
    select_fstar_order(signal, na_range=range(2, 41), pa_range=range(1, 16))
    t_fast_full = time.perf_counter() - t
    g = benchmark.pedantic(select_fstar_order, args=(signal,), kwargs=dict(SUB, method="lstsq"), rounds=3)
    np.testing.assert_allclose(g.rss_sss, fast.rss_sss, rtol=1e-6)
    t_naive = benchmark.stats.stats.mean if benchmark.stats else float("nan")
    k2_sub = sum((na * pa) ** 2 for na in SUB["na_range"] for pa in SUB["pa_range"])
    k2_full = sum((na * pa) ** 2 for na in range(2, 41) for pa in range(1, 16))
    naive_full = t_naive * k2_full / k2_sub
    benchmark.extra_info.update(
        fast_subgrid_s=t_fast,
        naive_over_fast_subgrid=t_naive / t_fast,
        fast_full_grid_s=t_fast_full,
        naive_full_grid_estimate_s=naive_full,
        naive_over_fast_full_grid=naive_full / t_fast_full,
    )


def test_psd_map(benchmark, signal):
    m = fit_fstar(signal, na=32, pa=3)
    _f, s = benchmark.pedantic(
        model_psd, args=(m.a, m.sigma2), kwargs=dict(fs_hz=51200.0, n_frequencies=2048), rounds=10
    )
    assert s.shape == (N, 2048) and np.all(s > 0)
    benchmark.extra_info.update(goal_s=0.2)

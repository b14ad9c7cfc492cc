"""benchmark: the FS-TAR order grid and the model PSD map (thesis chapter 7 sizes).

- ``test_order_grid_full``: the thesis grid na = 2..40 x pa = 1..15 (585 models, ps = 1) on 8 533 samples
  (one carrier revolution at 51.2 kHz) of an easy TAR(4), by the default (QR) path; goal <= 0.5 s on 2 cores.
- ``test_order_grid_rig_average[analytic|dynamic]``: the same grid on the workflow's own one-revolution averages
  of both synthetic rigs (healthy, 8.2 s, 10 Hz - 10 kHz, 8 192 points), where every pa of the Gram path falls
  back; goal <= 0.5 s. extra_info: the Gram path's time in the same run (``gram_over_qr``) and the path each pa
  took. ``tied`` is the workflow's default grid, FS-TAR(na)[pa, pa] with one IRLS variance fit per model (each
  started from its neighbour's); its extra_info holds its time over the constant-variance grid's in the same run.
- ``test_apd_rig_average[analytic|dynamic]``: APD from FS-TAR(40)[13,13] on those averages; goal <= 3 s.
  extra_info: the first step refitted candidate by candidate with ``fit_fstar`` in the same run, extrapolated to
  the whole walk's candidate count (``refit_over_walk``). The dynamic rig's cases run only under ``make bench``.
- ``test_order_grid_subgrid_fast`` / ``test_order_grid_subgrid_naive``: the same sub-grid (na = 30..34 x
  pa = 7..9, 15 models) by the fast path and by one numpy lstsq per model, in the same run; the naive test
  stores the time ratio and an extrapolation of the naive loop to the full grid (cost ~ N' k^2 per model).
- ``test_psd_map``: the model PSD of an FS-TAR(32) at 8 533 times x 2 048 frequencies; goal <= 0.2 s.
- ``test_psd_map_direct``: the same map by direct evaluation, one ``scipy.signal.freqz`` per time, on 512 of the
  times (checked equal to the fast map there); stores the direct/fast ratio extrapolated to all times, both
  timed in the same run.
- ``test_ar_distance``: d(tau) between two FS-TARMA(8, 2) models at 8 533 times (pi-weights to 1e-10);
  ``test_ar_distance_direct`` computes the pi-weights of 256 times by ``scipy.signal.lfilter`` of an impulse
  through A/C, one time at a time (checked equal), and stores the ratio extrapolated to all times.

`make test` runs each body once without timing, as a correctness check.
"""

from __future__ import annotations

import time

import numpy as np
import pytest
import scipy.signal

from gearfault.tsmodels import (
    Basis,
    apd,
    ar_distance,
    fit_fstar,
    fit_fstarma,
    model_psd,
    pi_weights,
    refine_basis,
    select_fstar_order,
    simulate_tarma,
)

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
    assert g.bic.shape == (39, 15) and set(g.solver) == {"qr"}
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


def _psd_direct(a, sigma2, fs_hz, freq, times):
    """S(f, t) = sigma2 Ts / |A(e^{jw}, t)|^2 by one freqz per time: the textbook loop the fast map replaces."""
    out = np.empty((len(times), freq.size))
    for k, t in enumerate(times):
        _w, h = scipy.signal.freqz([1.0], np.r_[1.0, a[:, t]], worN=freq, fs=fs_hz)
        out[k] = sigma2[t] / fs_hz * np.abs(h) ** 2
    return out


def test_psd_map_direct(benchmark, signal):
    m = fit_fstar(signal, na=32, pa=3)
    fs = 51200.0
    t = time.perf_counter()
    freq, fast = model_psd(m.a, m.sigma2, fs_hz=fs, n_frequencies=2048)
    t_fast = time.perf_counter() - t
    times = np.linspace(0, N - 1, 512).astype(int)
    direct = benchmark.pedantic(_psd_direct, args=(m.a, m.sigma2, fs, freq, times), rounds=3)
    np.testing.assert_allclose(direct, fast[times], rtol=1e-8)
    if benchmark.stats:
        full = benchmark.stats.stats.median * N / times.size
        benchmark.extra_info.update(direct_full_map_estimate_s=full, direct_over_fast=full / t_fast)


@pytest.fixture(scope="module")
def tarma_pair(signal):
    kw = dict(na=8, nc=2, pa=3, pc=2)
    return fit_fstarma(signal, **kw), fit_fstarma(signal[::-1].copy(), **kw)


def test_ar_distance(benchmark, tarma_pair):
    m1, m2 = tarma_pair
    d = benchmark.pedantic(ar_distance, args=(m1, m2), rounds=5)
    ok = ~d.non_invertible
    assert d.distance.shape == (N,) and ok.mean() > 0.9 and np.all(d.distance[ok] >= 0)


def _pi_direct(a, c, n_weights, times):
    impulse = np.zeros(n_weights + 1)
    impulse[0] = 1.0
    return np.stack(
        [scipy.signal.lfilter(np.r_[1.0, a[:, t]], np.r_[1.0, c[:, t]], impulse)[1:] for t in times], axis=1
    )


def test_ar_distance_direct(benchmark, tarma_pair):
    m1, _m2 = tarma_pair
    t = time.perf_counter()
    d = ar_distance(*tarma_pair)
    t_fast = time.perf_counter() - t
    j = int(d.n_weights)
    times = np.linspace(0, N - 1, 256).astype(int)
    direct = benchmark.pedantic(_pi_direct, args=(m1.a, m1.c, j, times), rounds=3)
    np.testing.assert_allclose(direct, pi_weights(m1.a, m1.c, j)[:, times], rtol=1e-9, atol=1e-12)
    if benchmark.stats:
        # both models' weights, as the distance needs
        full = 2 * benchmark.stats.stats.median * N / times.size
        benchmark.extra_info.update(direct_pi_weights_estimate_s=full, direct_over_fast=full / t_fast)


@pytest.fixture(scope="module")
def rig_averages():
    """The workflow's one-revolution averages of the analytic and the dynamic rig (healthy, 8.2 s, seed 20261214),
    band-passed 10 Hz - 10 kHz at the workflow's order 1 and averaged on 8 192 points per carrier revolution, as the
    measured stage does."""
    from gearfault.gears.examples import thesis_rig_gearset
    from gearfault.gears.kinematics import speed_ratio
    from gearfault.rig import simulate_recording
    from gearfault.rig.dynamic import simulate_dynamic_recording
    from gearfault.signals import bandpass, synchronous_average

    g = thesis_rig_gearset()
    cache = {}

    def average(rig: str) -> np.ndarray:
        if rig not in cache:
            simulate = simulate_recording if rig == "analytic" else simulate_dynamic_recording
            rec = simulate(condition="healthy", duration_s=8.2, rng=np.random.default_rng(20261214), gearset=g)
            xb = bandpass(rec.signal, fs_hz=rec.fs_hz, low_hz=10.0, high_hz=10_000.0, order=1)  # the workflow's
            carrier = rec.speed.on_shaft("carrier", ratio=speed_ratio(g, rec.speed.shaft, "carrier"))
            cache[rig] = synchronous_average(xb, fs_hz=rec.fs_hz, speed=carrier, samples_per_rev=8192).average
        return cache[rig]

    return average


def _timed_only(benchmark, rig: str) -> None:
    if benchmark.disabled and rig == "dynamic":
        pytest.skip("the dynamic rig's record costs 5 s to simulate: timed under make bench only")


@pytest.mark.parametrize("ps", [1, "pa"], ids=["ps1", "tied"])
@pytest.mark.parametrize("rig", ["analytic", "dynamic"])
def test_order_grid_rig_average(benchmark, rig_averages, rig, ps):
    _timed_only(benchmark, rig)
    if ps == "pa" and benchmark.disabled:
        pytest.skip("the tied grid's 546 variance fits: timed under make bench only (tests/tsmodels check them)")
    x = rig_averages(rig)
    grid = dict(na_range=range(2, 41), pa_range=range(1, 16), ps=ps)
    t = time.perf_counter()
    gram = select_fstar_order(x, method="gram", **grid)
    t_gram = time.perf_counter() - t
    g = benchmark.pedantic(select_fstar_order, args=(x,), kwargs=grid, rounds=5 if ps == 1 else 3)
    assert set(g.solver) == {"qr"} and (g.best_na, g.best_pa) == (gram.best_na, gram.best_pa)
    np.testing.assert_allclose(g.bic, gram.bic, rtol=0, atol=0.05)  # the Gram path's guard admits 1e-6 of RSS
    t_qr = benchmark.stats.stats.median if benchmark.stats else float("nan")
    info = dict(goal_s=0.5, best=(g.best_na, g.best_pa), gram_solvers="".join(s[0] for s in gram.solver))
    info.update(gram_over_qr=t_gram / t_qr)
    if ps == "pa" and benchmark.stats:  # what the variance fits cost: the constant-variance grid, same run
        t = time.perf_counter()
        select_fstar_order(x, na_range=range(2, 41), pa_range=range(1, 16))
        info.update(tied_over_constant_variance=t_qr / (time.perf_counter() - t))
    benchmark.extra_info.update(info)


@pytest.mark.parametrize("rig", ["analytic", "dynamic"])
def test_apd_rig_average(benchmark, rig_averages, rig):
    _timed_only(benchmark, rig)
    x = rig_averages(rig)
    r = benchmark.pedantic(refine_basis, args=(x,), kwargs=dict(na=40, pa_max=13, ps_max=13), rounds=3)
    n_candidates = sum(len(s.ar_indices) + len(s.var_indices) - 2 for s in r.path[:-1])
    assert len(r.path) == 25 and n_candidates == 300
    info = dict(goal_s=3.0, chosen=r.path[r.chosen_step].ar_indices, candidate_fits=n_candidates)
    if benchmark.stats:  # the first step refitted candidate by candidate, for the in-run ratio
        ext = r.extended
        t = time.perf_counter()
        best = None
        for kind, idx in (("ar", ext.ar_basis.indices), ("var", ext.var_basis.indices)):
            for j in idx[1:]:
                ar_c = tuple(i for i in ext.ar_basis.indices if i != j or kind != "ar")
                var_c = tuple(i for i in ext.var_basis.indices if i != j or kind != "var")
                m = fit_fstar(x, na=40, basis=Basis("thesis", ar_c), var_basis=Basis("thesis", var_c), t0=ext.t0)
                d = apd(ext.a, ext.sigma2, m.a, m.sigma2)
                best = (d, kind, j) if best is None or d < best[0] else best
        t_step = time.perf_counter() - t
        assert best[1:] == (r.path[1].removed_kind, r.path[1].removed_index)
        refit_walk = t_step / 24 * n_candidates
        info.update(refit_walk_estimate_s=refit_walk, refit_over_walk=refit_walk / benchmark.stats.stats.median)
    benchmark.extra_info.update(info)

"""crosscheck + analytic + property + badinput: FS-TAR/FS-TARMA estimation, order grid, APD, frozen analysis."""

from fractions import Fraction

import numpy as np
import pytest
import scipy.signal
from statsmodels.tsa.ar_model import AutoReg, ar_select_order

from gearfault.core.errors import InputError
from gearfault.tsmodels import (
    Basis,
    apd,
    fit_fstar,
    fit_fstarma,
    frozen_poles,
    modal_parameters,
    model_psd,
    prediction_errors,
    refine_basis,
    select_fstar_order,
    simulate_tarma,
)
from gearfault.tsmodels._common import fit_variance

N = 8000


@pytest.fixture(scope="module")
def arma_signal():
    """A stationary ARMA(2,1)-like signal (the peer tests need no time variation)."""
    rng = np.random.default_rng(0)
    w = rng.standard_normal(6000)
    return scipy.signal.lfilter([1, 0.4], [1, -1.2, 0.6], w)


@pytest.fixture(scope="module")
def tar4():
    """TAR(4): two resonances whose AR coefficients follow 5 periodic Fourier functions."""
    g = Basis.complete("fourier", 5).evaluate(N)
    r = 0.87
    base = np.convolve([1, -2 * r * np.cos(2 * np.pi * 0.08), r * r], [1, -2 * r * np.cos(2 * np.pi * 0.27), r * r])
    theta = np.zeros((4, 5))
    theta[:, 0] = base[1:]
    theta[0, 1:] = [0.12, -0.10, 0.10, 0.08]
    theta[1, 1:] = [-0.08, 0.10, 0.08, -0.10]
    theta[2, 1:] = [0.05, 0.05, -0.06, 0.05]
    theta[3, 1:] = [0.0, 0.04, 0.0, -0.04]
    a = theta @ g
    assert np.max(np.abs(frozen_poles(a))) < 0.98  # frozen-stable everywhere
    return a, simulate_tarma(a, np.ones(N), rng=np.random.default_rng(3))


@pytest.mark.crosscheck
def test_pa_1_equals_statsmodels_autoreg(arma_signal):
    x = arma_signal
    for na in (1, 5, 12):
        m = fit_fstar(x, na=na)
        r = AutoReg(x, na, trend="n").fit()
        np.testing.assert_allclose(m.theta[:, 0], -r.params, atol=1e-8)
        assert m.sigma2[0] == pytest.approx(r.sigma2, rel=1e-10)
        assert m.log_likelihood == pytest.approx(r.llf, rel=1e-10)


@pytest.mark.crosscheck
def test_bic_argmin_equals_statsmodels_ar_select_order(arma_signal):
    x = arma_signal
    g = select_fstar_order(x, na_range=range(1, 21), pa_range=[1])
    s = ar_select_order(x, 20, trend="n", ic="bic")
    assert g.best_na == max(s.ar_lags)
    # same sample (hold_back = maxlag), same likelihood: the BICs themselves agree (statsmodels counts sigma^2 too)
    for na in (3, 8, 15):
        assert g.bic[na - 1, 0] == pytest.approx(s.bic[tuple(range(1, na + 1))], rel=1e-10)


@pytest.mark.crosscheck
@pytest.mark.parametrize("method", ["gram", "qr"])
def test_fast_grid_rss_equals_naive_lstsq(tar4, method):
    _a, x = tar4
    kw = dict(na_range=range(2, 10), pa_range=range(1, 7), basis="thesis")
    fast = select_fstar_order(x, method=method, **kw)
    naive = select_fstar_order(x, method="lstsq", **kw)
    np.testing.assert_allclose(fast.rss_sss, naive.rss_sss, rtol=1e-6)
    np.testing.assert_allclose(fast.bic, naive.bic, rtol=1e-9)
    assert set(fast.solver) == {"cholesky" if method == "gram" else "qr"}


@pytest.mark.crosscheck
@pytest.mark.parametrize("ps", [2, 3])
def test_grid_with_time_varying_variance_equals_individual_fits(tar4, ps):
    _a, x = tar4
    g = select_fstar_order(x, na_range=[3, 4, 5], pa_range=[2, 4], ps=ps, basis="fourier")
    for i, na in enumerate(g.na_values):
        for j, pa in enumerate(g.pa_values):
            m = fit_fstar(x, na=int(na), pa=int(pa), ps=ps, basis="fourier", t0=g.t0)
            assert g.bic[i, j] == pytest.approx(m.bic, rel=1e-7)


@pytest.mark.crosscheck
def test_tied_grid_fits_each_model_with_a_variance_basis_of_its_ar_basis_size(tar4):
    """ps="pa": the model at (na, pa) is FS-TAR(na)[pa, pa], as one fit of that model gives it (BIC to 1e-7)."""
    _a, x = tar4
    g = select_fstar_order(x, na_range=[3, 4], pa_range=[1, 2, 3], ps="pa", basis="thesis")
    assert g.ps_tied and g.ps == g.best_pa == g.model.var_basis.size
    for i, na in enumerate(g.na_values):
        for j, pa in enumerate(g.pa_values):
            m = fit_fstar(x, na=int(na), pa=int(pa), ps=int(pa), basis="thesis", t0=g.t0)
            assert g.bic[i, j] == pytest.approx(m.bic, rel=1e-7), (na, pa)
    with pytest.raises(InputError, match="ps = 'na': give an integer >= 1"):
        select_fstar_order(x, na_range=[3], pa_range=[1], ps="na")


@pytest.mark.property
def test_recovers_a_tar4_with_5_fourier_functions(tar4):
    a, x = tar4
    g = select_fstar_order(x, na_range=range(2, 9), pa_range=range(1, 9), basis="fourier")
    assert abs(g.best_na - 4) + abs(g.best_pa - 5) <= 1, (g.best_na, g.best_pa)
    m = fit_fstar(x, na=4, pa=5, basis="fourier")
    rel = np.sqrt(np.sum((m.a - a) ** 2, axis=1) / np.sum(a**2, axis=1))
    assert np.all(rel < 0.06), rel
    assert m.variance_converged and np.all(m.sigma2 > 0)
    assert m.sigma2.mean() == pytest.approx(1.0, rel=0.05)


@pytest.mark.property
def test_scaling_the_signal_leaves_the_bic_argmin_unchanged(tar4):
    """The corrected BIC shifts by N' ln 100 under x -> 10 x; eq 5.19 as printed does not shift uniformly."""
    _a, x = tar4
    kw = dict(na_range=range(2, 8), pa_range=range(1, 7), basis="fourier")
    g1 = select_fstar_order(x, **kw)
    g10 = select_fstar_order(10 * x, **kw)
    assert (g1.best_na, g1.best_pa) == (g10.best_na, g10.best_pa)
    np.testing.assert_allclose(g10.bic - g1.bic, (x.size - g1.t0) * np.log(100.0), rtol=1e-9)
    shift = g10.bic_thesis_printed - g1.bic_thesis_printed
    assert np.ptp(shift) > 1.0  # not a constant shift: the printed form's ranking depends on the units


@pytest.mark.analytic
def test_variance_ols_and_irls_recover_a_known_trajectory():
    rng = np.random.default_rng(5)
    n = 20000
    gs = Basis.complete("fourier", 3).evaluate(n)
    s_true = np.array([2.0, 0.8, -0.5])
    sig = gs.T @ s_true
    assert np.all(sig > 0)
    e2 = (rng.standard_normal(n) * np.sqrt(sig)) ** 2
    ols = fit_variance(e2, gs, method="ols")
    ml = fit_variance(e2, gs, method="irls")
    np.testing.assert_allclose(ols.s, s_true, atol=0.08)
    np.testing.assert_allclose(ml.s, s_true, atol=0.05)
    assert ml.converged and np.all(gs.T @ ml.s > 0)

    def ll(s):
        v = gs.T @ s
        return -0.5 * np.sum(np.log(v) + e2 / v)

    assert ll(ml.s) >= ll(ols.s)


@pytest.mark.analytic
def test_a_variance_held_at_the_positivity_boundary_off_the_estimation_sample_is_not_called_converged():
    """sigma^2[t] = (t - 500)/N on t >= t0 = 1000 with the basis {1, t}: the maximum on the estimation sample puts
    sigma^2 < 0 at t < 500, which the record's positivity forbids. The halved steps stop on that boundary, a point
    that depends on the start and is no maximum: converged=False. On the estimation sample alone the maximum is
    interior and is found."""
    rng = np.random.default_rng(7)
    n, t0 = 20000, 1000
    t = np.arange(n)
    g = np.vstack([np.ones(n), t / n])
    sig = (t[t0:] - 500.0) / n
    e2 = (rng.standard_normal(n - t0) * np.sqrt(sig)) ** 2
    free = fit_variance(e2, g[:, t0:], method="irls")
    assert free.converged and (g.T @ free.s)[0] < 0  # the unconstrained maximum is negative at t = 0
    np.testing.assert_allclose(free.s, [-500.0 / n, 1.0], atol=0.02)
    held = fit_variance(e2, g[:, t0:], method="irls", positive_on=g)
    assert not held.converged and np.all(g.T @ held.s > 0)


@pytest.mark.crosscheck
def test_model_psd_equals_freqz_for_frozen_coefficients():
    fs = 2000.0
    a = np.array([-1.2, 0.6, 0.1])
    n = 5
    coef = np.repeat(a[:, None], n, axis=1)
    sigma2 = np.linspace(1.0, 2.0, n)
    f, s = model_psd(coef, sigma2, fs_hz=fs, n_frequencies=513)
    _w, h = scipy.signal.freqz([1.0], np.r_[1.0, a], worN=f, fs=fs)
    for t in range(n):
        np.testing.assert_allclose(s[t], sigma2[t] / fs * np.abs(h) ** 2, rtol=1e-10)
    f2, s2 = model_psd(coef, sigma2, fs_hz=fs, frequencies_hz=np.array([0.0, 123.4, 1000.0]))
    _w, h2 = scipy.signal.freqz([1.0], np.r_[1.0, a], worN=f2, fs=fs)
    np.testing.assert_allclose(s2[2], sigma2[2] / fs * np.abs(h2) ** 2, rtol=1e-10)


@pytest.mark.analytic
def test_exactly_discretised_mode_gives_back_its_frequency_and_damping():
    fs, fn, zeta = 51200.0, 2000.0, 0.02
    wn = 2 * np.pi * fn
    s = -zeta * wn + 1j * wn * np.sqrt(1 - zeta**2)
    lam = np.exp(s / fs)
    a = np.array([[-2 * lam.real], [abs(lam) ** 2]])  # z^2 + a1 z + a2 with roots lam, conj(lam)
    f, z = modal_parameters(frozen_poles(a), fs_hz=fs)
    np.testing.assert_allclose(f[0], [fn, fn], rtol=1e-10)
    np.testing.assert_allclose(z[0], [zeta, zeta], rtol=1e-8)


@pytest.mark.property
def test_apd_refinement_removes_the_functions_the_model_lacks(tar4):
    """Functions 5-7 are not in the true model: they go first, at near-zero APD; G_0 is never removed."""
    _a, x = tar4
    r = refine_basis(x, na=4, pa_max=8, ps_max=3, basis="fourier")
    assert r.extended.structure == "FS-TAR(4)[8,3]"
    removed = [(s.removed_kind, s.removed_index) for s in r.path[1:]]
    first_ar = [j for k, j in removed if k == "ar"][:3]
    assert set(first_ar) == {5, 6, 7}, removed
    assert 0 in r.ar_indices and 0 in r.var_indices
    assert set(r.ar_indices) >= {0, 1, 2, 3, 4}  # the true functions survive at the BIC minimum
    assert r.path[r.chosen_step].bic == min(s.bic for s in r.path)
    assert all(s.apd < 0.05 for s in r.path[1:4])


@pytest.mark.analytic
def test_apd_uses_absolute_denominators():
    """A trajectory oscillating about zero: the printed denominator (sum a) is ~0, the corrected one is not."""
    t = np.linspace(0, 1, 1000)
    a_in = np.sin(2 * np.pi * t)[None, :]
    s2 = np.ones(1000)
    d = apd(a_in, s2, 0.9 * a_in, s2)
    assert d == pytest.approx(0.1, rel=1e-9)


@pytest.mark.analytic
def test_apd_averages_the_lags_and_eq_5_20_sums_them():
    """Three lags off by 10 %, 20 % and 30 %, the variance by 5 %: mean 0.2 + 0.05, eq 5.20's sum 0.6 + 0.05."""
    t = np.linspace(0, 1, 500)
    a_in = np.stack([np.cos(2 * np.pi * t) + 2.0] * 3)
    a_c = a_in * np.array([[0.9], [0.8], [0.7]])
    s2 = np.full(500, 2.0)
    assert apd(a_in, s2, a_c, 1.05 * s2) == pytest.approx(0.25, rel=1e-12)
    assert apd(a_in, s2, a_c, 1.05 * s2, ar_deviation="sum") == pytest.approx(0.65, rel=1e-12)
    with pytest.raises(InputError, match="ar_deviation"):
        apd(a_in, s2, a_c, s2, ar_deviation="max")


@pytest.mark.property
def test_fstarma_2sls_recovers_a_tvarma():
    rng = np.random.default_rng(8)
    n = 12000
    g = Basis.complete("fourier", 3).evaluate(n)
    a = np.vstack([-1.2 + 0.1 * g[1], 0.6 + 0.05 * g[2]])
    c = (0.5 + 0.1 * g[1])[None, :]
    x = simulate_tarma(a, np.ones(n), rng=rng, c=c)
    m = fit_fstarma(x, na=2, nc=1, pa=3, pc=3, basis="fourier", n_refine=2)
    assert np.sqrt(np.mean((m.a - a) ** 2)) < 0.03
    assert np.sqrt(np.mean((m.c - c) ** 2)) < 0.05
    assert m.invertible and m.structure == "FS-TARMA(2,1)[3,3,1]"
    assert m.stability() == (True, 0.0)
    f, _z = m.modal(fs_hz=1000.0)
    assert f.shape == (n, 2)
    tar = fit_fstar(x, na=2, pa=3, basis="fourier")
    assert m.bic < tar.bic  # the MA part is real


@pytest.mark.badinput
def test_bad_inputs_get_clear_errors():
    rng = np.random.default_rng(1)
    x = rng.standard_normal(500)
    with pytest.raises(InputError, match=r"has 963 parameters .* need at least 1926"):
        fit_fstar(x, na=32, pa=30, ps=3)
    with pytest.raises(InputError, match="constant"):
        fit_fstar(np.zeros(500), na=2)
    with pytest.raises(InputError, match="constant"):
        fit_fstar(np.full(500, 3.0), na=2)
    y = x.copy()
    y[7] = np.nan
    with pytest.raises(InputError, match="1 NaN or Inf samples"):
        fit_fstar(y, na=2)
    with pytest.raises(InputError, match="index 5000 out of range"):
        Basis("thesis", (0, 5000))
    with pytest.raises(InputError, match="must be"):
        Basis("wavelets", (0,))
    tone = np.cos(0.3 * np.arange(2000))  # exactly AR(2): more lags make the regressor singular
    with pytest.raises(InputError, match=r"singular to working precision \(condition number"):
        fit_fstar(tone, na=6)
    with pytest.raises(InputError, match="OLS variance fit goes non-positive"):
        fit_fstar(x, na=2, var_basis=Basis("thesis", (1, 2)), variance="ols")


@pytest.mark.property
def test_unstable_frozen_model_is_flagged():
    n = 3000
    x = simulate_tarma(np.full((1, n), -1.001), np.ones(n), rng=np.random.default_rng(2))  # explosive AR(1)
    m = fit_fstar(x, na=1)
    stable, bad = m.stability()
    assert not stable and bad == 1.0


@pytest.mark.property
def test_multistage_wls_never_lowers_the_likelihood():
    """Strongly time-varying variance: WLS for theta, then the variance again, is block-coordinate ascent."""
    n = 8000
    g = Basis.complete("fourier", 3).evaluate(n)
    sigma2 = 1.0 + 0.9 * g[1]  # between 0.1 and 1.9
    a = np.vstack([np.full(n, -1.5), np.full(n, 0.8)])
    x = simulate_tarma(a, sigma2, rng=np.random.default_rng(11))
    ols = fit_fstar(x, na=2, ps=3, basis="fourier")
    wls = fit_fstar(x, na=2, ps=3, basis="fourier", wls_stages=3)
    assert wls.log_likelihood >= ols.log_likelihood - 1e-6
    np.testing.assert_allclose(wls.sigma2, sigma2, atol=0.15)
    err_ols = np.abs(ols.theta[:, 0] - [-1.5, 0.8]).max()
    err_wls = np.abs(wls.theta[:, 0] - [-1.5, 0.8]).max()
    assert err_wls < 0.03 and err_ols < 0.05


@pytest.mark.crosscheck
def test_gram_path_falls_back_on_a_nearly_deterministic_signal():
    """Five tones and 1e-5 noise (RSS/SSS ~ 1e-10): the normal equations lose the RSS; the grid must notice."""
    rng = np.random.default_rng(2)
    t = np.arange(6000)
    x = sum(np.cos(0.05 * k * t + k) for k in range(1, 6)) + 1e-5 * rng.standard_normal(t.size)
    kw = dict(na_range=range(8, 25, 4), pa_range=range(1, 4), basis="thesis")
    fast = select_fstar_order(x, method="gram", **kw)
    qr = select_fstar_order(x, method="qr", **kw)
    np.testing.assert_allclose(fast.bic, qr.bic, rtol=1e-6)
    assert (fast.best_na, fast.best_pa) == (qr.best_na, qr.best_pa)
    assert "qr" in fast.solver


@pytest.mark.crosscheck
def _known_condition_regression(
    n_rows: int, singular_values: np.ndarray, rss_sss: float, seed: int
) -> tuple[np.ndarray, np.ndarray]:
    """A regressor Phi = U diag(s) V^T with exactly these singular values, and y = Phi theta + r with r
    orthogonal to the range of Phi and |r|^2 / |y|^2 = rss_sss (equal energy along every singular direction)."""
    rng = np.random.default_rng(seed)
    k = singular_values.size
    q, _ = np.linalg.qr(rng.standard_normal((n_rows, k + 1)))
    v, _ = np.linalg.qr(rng.standard_normal((k, k)))
    phi = np.asfortranarray((q[:, :k] * singular_values) @ v.T)
    y = q[:, :k].sum(axis=1) + q[:, k] * np.sqrt(rss_sss * k / (1 - rss_sss))
    return phi, y


def test_rss_agreement_check_catches_what_the_condition_estimate_lets_through(monkeypatch):
    """analytic: a regressor of condition number 1e6 (Gram 1e12, inside the condition guard's 1e15) whose best fit
    leaves RSS/SSS = 1e-13, as a nearly deterministic average does. The normal equations then lose every digit the
    RSS needs (the error in theta is amplified by cond(G) and the RSS is 1e13 times smaller than SSS), on any BLAS
    kernel: the condition estimate lets the Cholesky path through, the explicit-RSS check sends it to QR, and the
    guarded result matches an SVD least-squares fit. Built from known singular values, so every margin is orders of
    magnitude on every machine (measured: unguarded RSS 5.5x to 250x too large, guarded within 1.1e-6)."""
    import scipy.linalg.blas

    import gearfault.tsmodels.grid as grid

    phi, y = _known_condition_regression(6000, np.logspace(0, -6, 24), 1e-13, seed=0)
    gram = scipy.linalg.blas.dsyrk(1.0, phi, trans=1, lower=0)
    gram = np.triu(gram) + np.triu(gram, 1).T
    b = phi.T @ y
    cols, nas = np.arange(24), np.array([6, 12, 24])
    lstsq = np.array([np.sum((y - phi[:, :k] @ np.linalg.lstsq(phi[:, :k], y, rcond=None)[0]) ** 2) for k in nas])
    assert grid._gram(phi, y, cols, nas, 1, gram, b) is None  # refused: the grid's QR takes this pa
    rss, _, solver = grid._GridQR(phi, y, 24, 1).rss(nas, 1)
    assert solver == "qr"
    np.testing.assert_allclose(rss, lstsq, rtol=1e-5)
    monkeypatch.setattr(grid, "_RSS_AGREEMENT", np.inf)  # the condition estimate alone
    rss_unguarded, _, solver_unguarded = grid._gram(phi, y, cols, nas, 1, gram, b)
    assert solver_unguarded == "cholesky"
    assert rss_unguarded[-1] > 1.001 * lstsq[-1]


def test_guarded_gram_grid_matches_qr_on_the_rigs_average():
    """crosscheck: on the analytic rig's band-passed one-revolution TSA (RSS/SSS ~ 3e-8) the guarded Gram grid gives
    the QR grid's BICs to 1e-6, whichever path each pa takes on this machine's BLAS."""
    from gearfault.rig import simulate_recording
    from gearfault.signals import bandpass, synchronous_average

    rec = simulate_recording(condition="healthy", duration_s=1.2, rng=np.random.default_rng(1))
    xb = bandpass(rec.signal, fs_hz=rec.fs_hz, low_hz=10.0, high_hz=10_000.0)
    x = synchronous_average(
        xb, fs_hz=rec.fs_hz, speed=rec.speed.on_shaft("carrier", ratio=Fraction(96, 23)), samples_per_rev=8192
    ).average
    kw = dict(na_range=range(30, 41, 2), pa_range=range(1, 3))
    gram, qr = select_fstar_order(x, method="gram", **kw), select_fstar_order(x, method="qr", **kw)
    np.testing.assert_allclose(gram.bic, qr.bic, rtol=1e-6)


def test_prediction_errors_reproduce_the_fit_and_follow_scipy(tar4):
    """analytic: on its own record the model's prediction errors are its residuals; with frozen
    coefficients they are scipy.signal.lfilter(A, 1, x); a changed record raises them."""
    _, x = tar4
    m = fit_fstar(x, na=4, pa=5, basis="fourier")
    e = prediction_errors(m.a, x)
    np.testing.assert_allclose(e[4:], m.residuals[4:], rtol=1e-9, atol=1e-12)
    a_frozen = np.tile(np.array([[-1.2], [0.6]]), (1, 500))
    y = np.random.default_rng(5).standard_normal(500)
    np.testing.assert_allclose(prediction_errors(a_frozen, y)[2:], scipy.signal.lfilter([1, -1.2, 0.6], [1], y)[2:])
    bumped = x.copy()
    bumped[4000:4010] += 5 * np.std(x)
    assert np.nanmean(prediction_errors(m.a, bumped) ** 2) > 1.05 * np.nanmean(e**2)
    with pytest.raises(InputError, match="same angle grid"):
        prediction_errors(m.a, x[:-1])


def test_normal_equations_solver_agrees_with_qr_and_falls_back(tar4):
    """analytic: while well conditioned, Cholesky on the equilibrated Gram matrix gives QR's theta to
    1e-9; an ill-conditioned regressor (a near-sinusoid, cond > 1e5) takes the QR path (same answer)."""
    _, x = tar4
    q = fit_fstar(x, na=4, pa=5, basis="fourier")
    n = fit_fstar(x, na=4, pa=5, basis="fourier", solver="normal")
    np.testing.assert_allclose(n.theta, q.theta, rtol=1e-9, atol=1e-12)
    assert n.condition_number == pytest.approx(q.condition_number, rel=1e-6)
    t = np.arange(4000)
    tone = np.sin(0.05 * t) + 1e-6 * np.random.default_rng(0).standard_normal(t.size)
    qt = fit_fstar(tone, na=6)
    nt = fit_fstar(tone, na=6, solver="normal")
    assert qt.condition_number > 1e5
    np.testing.assert_array_equal(nt.theta, qt.theta)
    with pytest.raises(InputError, match="solver"):
        fit_fstar(x, na=2, solver="svd")


@pytest.fixture(scope="module")
def rig_averages():
    """The workflow's one-revolution averages of both synthetic rigs (healthy, 8.2 s, 10 Hz - 10 kHz band-pass of
    the workflow's order 1, 8192 points), the signals on which every pa of the Gram path falls back; and the
    analytic rig's with an order-4 band-pass, nearly deterministic (RSS/SSS 3e-9), as a harder case."""
    from gearfault.gears.examples import thesis_rig_gearset
    from gearfault.gears.kinematics import speed_ratio
    from gearfault.rig import simulate_recording
    from gearfault.rig.dynamic import simulate_dynamic_recording
    from gearfault.signals import bandpass, synchronous_average

    g = thesis_rig_gearset()
    out = {}
    for rig, simulate in (("analytic", simulate_recording), ("dynamic", simulate_dynamic_recording)):
        rec = simulate(condition="healthy", duration_s=8.2, rng=np.random.default_rng(20261214), gearset=g)
        carrier = rec.speed.on_shaft("carrier", ratio=speed_ratio(g, rec.speed.shaft, "carrier"))
        for name, order in ((rig, 1), (f"{rig}-order4", 4)):
            if name == "dynamic-order4":
                continue
            xb = bandpass(rec.signal, fs_hz=rec.fs_hz, low_hz=10.0, high_hz=10_000.0, order=order)
            out[name] = synchronous_average(xb, fs_hz=rec.fs_hz, speed=carrier, samples_per_rev=8192).average
    return out


@pytest.mark.crosscheck
@pytest.mark.parametrize("rig", ["analytic", "dynamic", "analytic-order4"])
def test_grid_qr_equals_one_lstsq_fit_per_model_on_the_rigs_averages(rig_averages, rig):
    """On the workflow's own averages, the grid's single factorisation gives every model's RSS as one SVD
    least-squares fit of that model (LAPACK gelsd) on the same sample does, from the smallest model to the largest
    of the thesis grid (na 40, pa 15: 600 parameters), to 1e-6.

    Measured on an AMD EPYC (OpenBLAS Haswell kernel): 3e-10 (analytic) and 6e-11 (dynamic) at worst. The harder
    order-4 case reaches a condition number of 1.9e14 at RSS/SSS 3e-9 and agrees to 7.5e-6 at pa 15 (a BIC error
    of 0.06; LAPACK's own drivers differ by 3e-7 there), 5e-9 up to pa 7. Every bound keeps a margin of ten or
    more over those figures, so that another BLAS kernel's rounding cannot fail it."""
    x = rig_averages[rig]
    kw = dict(na_range=[2, 17, 32, 40], pa_range=[1, 7, 15])
    qr = select_fstar_order(x, method="qr", **kw)
    naive = select_fstar_order(x, method="lstsq", **kw)
    assert set(qr.solver) == {"qr"}
    hard = rig == "analytic-order4"
    np.testing.assert_allclose(qr.rss_sss[:, :2], naive.rss_sss[:, :2], rtol=1e-6)  # pa 1 and 7
    np.testing.assert_allclose(qr.rss_sss, naive.rss_sss, rtol=1e-4 if hard else 1e-6)
    np.testing.assert_allclose(qr.bic, naive.bic, rtol=0, atol=1.0 if hard else 1e-3)
    # how far each signal is from white noise: the dynamic rig's random mesh forces leave 2.8e-3 at (40, 15)
    assert qr.rss_sss.min() < {"analytic": 3e-6, "dynamic": 4e-3, "analytic-order4": 1e-8}[rig]


@pytest.mark.crosscheck
@pytest.mark.parametrize("deviation", ["mean", "sum"])
def test_apd_walk_equals_refitting_every_candidate(tar4, deviation):
    """The walk's downdated factor and warm-started variance fits give what refitting every candidate model with
    fit_fstar gives: the same removal at every step, its APD (eq 5.21 corrected, either AR weighting) and BIC to
    1e-6 relative."""
    _a, x = tar4
    kw = dict(na=4, pa_max=7, ps_max=3, basis="fourier", ar_deviation=deviation)
    fast = refine_basis(x, **kw)
    ext = fast.extended
    ar_idx, var_idx = ext.ar_basis.indices, ext.var_basis.indices
    for step in fast.path[1:]:
        best = None
        for kind, idx in (("ar", ar_idx), ("var", var_idx)):
            for j in idx[1:]:
                ar_c = tuple(i for i in ar_idx if i != j) if kind == "ar" else ar_idx
                var_c = tuple(i for i in var_idx if i != j) if kind == "var" else var_idx
                m = fit_fstar(x, na=4, basis=Basis("fourier", ar_c), var_basis=Basis("fourier", var_c), t0=ext.t0)
                d = apd(ext.a, ext.sigma2, m.a, m.sigma2, ar_deviation=deviation)
                if best is None or d < best[0]:
                    best = (d, kind, j, m.bic, ar_c, var_c)
        d, kind, j, bic_ref, ar_idx, var_idx = best
        assert (step.removed_kind, step.removed_index) == (kind, j)
        assert step.apd == pytest.approx(d, rel=1e-6)
        assert step.bic == pytest.approx(bic_ref, rel=1e-6)
        assert (step.ar_indices, step.var_indices) == (ar_idx, var_idx)


def _from_roots(roots: np.ndarray) -> np.ndarray:
    return np.real(np.poly(roots))[1:]


@pytest.mark.crosscheck
def test_step_down_stability_agrees_with_the_roots_near_and_far_from_the_circle():
    """The Schur-Cohn step-down decides as the companion matrices' eigenvalues do, on 3000 order-40 polynomials
    built from roots, one pair of them at moduli from 0.5 to 1.2, at least 1e-3 from the unit circle (closer, the
    eigenvalues of a clustered order-40 polynomial are themselves unreliable: the exact test below covers it).
    (On the workflow's FS-TAR(40)[13] of both rigs' averages, 8 192 times each, unstable at 15 % and 0.6 % of
    them, it decided every time alone and as the roots do, 200 times faster.)"""
    from gearfault.tsmodels import frozen_poles, frozen_unstable

    rng = np.random.default_rng(0)
    cols = []
    for _ in range(3000):
        r = rng.uniform(0.2, 1.0, 20)
        r[0] = rng.choice([0.5, 0.99, 0.999, 1.001, 1.01, 1.2])
        th = rng.uniform(0, np.pi, 20)
        cols.append(_from_roots(np.r_[r * np.exp(1j * th), r * np.exp(-1j * th)]))
    a = np.array(cols).T
    by_roots = np.any(np.abs(frozen_poles(a)) >= 1.0, axis=1)
    assert 0.3 < by_roots.mean() < 0.6
    np.testing.assert_array_equal(frozen_unstable(a), by_roots)


@pytest.mark.analytic
def test_step_down_matches_exact_rational_arithmetic():
    """It is the exact Schur-Cohn test: the same recursion in rational arithmetic on the same float coefficients
    gives the same answer, for order-8 polynomials with a root pair 1e-4 inside or outside the circle too."""
    from fractions import Fraction

    from gearfault.tsmodels import frozen_unstable

    def exact(coef):
        c = [Fraction(float(v)) for v in coef]
        for p in range(len(c), 0, -1):
            k = c[p - 1]
            if abs(k) >= 1:
                return True
            c = [(c[i] - k * c[p - 2 - i]) / (1 - k * k) for i in range(p - 1)]
        return False

    rng = np.random.default_rng(3)
    cols = []
    for _ in range(100):
        r = rng.uniform(0.3, 0.98, 4)
        r[0] = rng.choice([0.9, 0.9999, 1.0001, 1.01, 1.3])
        th = rng.uniform(0.1, 3.0, 4)
        cols.append(_from_roots(np.r_[r * np.exp(1j * th), r * np.exp(-1j * th)]))
    a = np.array(cols).T
    assert [exact(a[:, i]) for i in range(a.shape[1])] == frozen_unstable(a).tolist()

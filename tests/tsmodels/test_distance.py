"""crosscheck + analytic + property + badinput: Piccolo's AR(infinity) distance, frozen in time."""

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from statsmodels.tsa.arima_process import arma2ar

from gearfault.core.errors import InputError
from gearfault.tsmodels.distance import ar_distance, pi_weights


def _const(coefs, n=5):
    return np.repeat(np.asarray(coefs, dtype=float)[:, None], n, axis=1)


@pytest.mark.crosscheck
def test_pi_weights_equal_statsmodels_arma2ar():
    a, c = [-0.9, 0.4, 0.1], [0.5, -0.2]
    ref = arma2ar(np.r_[1, a], np.r_[1, c], lags=40)  # includes lag 0
    p = pi_weights(_const(a), _const(c), 39)[:, 0]
    np.testing.assert_allclose(p, ref[1:], atol=1e-14)


@pytest.mark.analytic
def test_arma11_closed_forms():
    a, c = 0.6, 0.3
    p = pi_weights(_const([a]), _const([c]), 30)[:, 0]
    np.testing.assert_allclose(p, (a - c) * (-c) ** np.arange(30), atol=1e-15)
    white = (np.zeros((1, 5)), None)
    d = ar_distance((_const([a]), _const([c])), white)
    np.testing.assert_allclose(d.distance, np.sqrt((a - c) ** 2 / (1 - c**2)), rtol=1e-9)
    d1 = ar_distance((_const([0.7]), None), (_const([-0.2]), None))
    np.testing.assert_allclose(d1.distance, 0.9, atol=1e-15)


@pytest.mark.analytic
def test_pure_ar_models_of_different_orders_zero_pad():
    d = ar_distance((_const([-1.2, 0.5]), None), (_const([-1.0, 0.5, 0.1, -0.05]), None))
    np.testing.assert_allclose(d.distance, np.sqrt(0.2**2 + 0.1**2 + 0.05**2), atol=1e-14)
    assert d.n_weights == 4


_models = st.lists(st.floats(-0.6, 0.6), min_size=1, max_size=4).flatmap(
    lambda a: st.tuples(st.just(a), st.lists(st.floats(-0.7, 0.7), min_size=0, max_size=2))
)


@pytest.mark.property
@settings(max_examples=60, deadline=None)
@given(_models, _models, _models)
def test_metric_properties(x, y, z):
    def model(m):
        a, c = m
        return (_const(a, 3), _const(c, 3) if c else None)

    for _a, c in (x, y, z):  # Piccolo's metric is defined on invertible models
        assume(not c or np.max(np.abs(np.roots(np.r_[1.0, c]))) < 0.95)
    mx, my, mz = model(x), model(y), model(z)
    dxy = ar_distance(mx, my).distance
    dyx = ar_distance(my, mx).distance
    np.testing.assert_allclose(ar_distance(mx, mx).distance, 0.0, atol=1e-12)
    np.testing.assert_allclose(dxy, dyx, atol=1e-9)
    assert np.all(dxy <= ar_distance(mx, mz).distance + ar_distance(mz, my).distance + 1e-9)


@pytest.mark.badinput
def test_non_invertible_instants_and_grids():
    c = np.array([[0.5, 1.2, 0.5]])  # the MA root passes outside the unit circle at t = 1
    d = ar_distance((np.zeros((1, 3)), c), (np.zeros((1, 3)), None))
    assert np.isnan(d.distance[1]) and np.all(np.isfinite(d.distance[[0, 2]]))
    assert list(d.non_invertible) == [False, True, False]
    with pytest.raises(InputError, match="5 and 7 samples: fitted on different angular grids"):
        ar_distance((np.zeros((1, 5)), None), (np.zeros((1, 7)), None))
    r = ar_distance((np.zeros((1, 5)), None), (np.ones((1, 7)), None), regrid=True)
    assert r.regridded and r.distance.size == 5

"""benchmark: modal analysis of the Lin & Parker model, against a generic eigen-solver baseline.

`make bench` times these; `make test` runs each body once (timing disabled) as a correctness check.
"""

import numpy as np
import pytest

from gearfault.dynamics import lin_parker_1999_example, modal_analysis


@pytest.mark.parametrize("n_planets", [3, 8])
def test_modal_analysis(benchmark, n_planets):
    """gearfault: symmetric generalized eigenproblem (scipy.linalg.eigh) plus mode classification."""
    model = lin_parker_1999_example(n_planets)
    res = benchmark(modal_analysis, model)
    assert np.sum(res.frequencies_hz == 0) == 1


@pytest.mark.parametrize("n_planets", [3, 8])
def test_baseline_general_eig(benchmark, n_planets):
    """Baseline: numpy.linalg.eig of M^-1 K (non-symmetric, no classification), the MATLAB-style eig(K, M)."""
    model = lin_parker_1999_example(n_planets)
    m, k = model.mass_matrix(), model.stiffness_matrix()

    def baseline():
        lam = np.linalg.eig(np.linalg.solve(m, k)).eigenvalues.real
        return np.sort(np.sqrt(np.clip(lam, 0, None)) / (2 * np.pi))

    f = benchmark(baseline)
    assert f[1] == pytest.approx(modal_analysis(model).frequencies_hz[1], rel=1e-6)

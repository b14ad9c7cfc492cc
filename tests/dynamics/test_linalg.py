"""crosscheck: the kernels' LU solver against numpy.linalg.solve."""

import numpy as np
import pytest

from gearfault.dynamics._linalg import lu_factor, lu_solve


@pytest.mark.crosscheck
@pytest.mark.parametrize("n", [1, 6, 15, 30])
def test_lu_matches_numpy(n):
    rng = np.random.default_rng(n)
    a = rng.standard_normal((n, n)) + n * np.eye(n) * 0.1
    b = rng.standard_normal(n)
    lu = a.copy()
    piv = lu_factor(lu)
    np.testing.assert_allclose(lu_solve(lu, piv, b), np.linalg.solve(a, b), rtol=1e-10, atol=1e-12)

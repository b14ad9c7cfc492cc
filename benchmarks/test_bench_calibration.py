"""Calibration kernels: how fast this machine is, measured beside the benchmarks in the same run.

The gate (benchmarks/gate.py) divides every median by the geometric mean of these two medians, so that a
baseline recorded on one CPU judges a run on another: a CPU that is uniformly 1.8x slower makes every benchmark
and both kernels 1.8x slower, and the normalised medians do not move. The two kernels span what the benchmarks
spend their time on: BLAS (a float64 GEMM, one thread as every DAG job runs) and the interpreter (a pure-Python
loop).
"""

from __future__ import annotations

import numpy as np
import pytest

#: Names the gate looks for (benchmark ids).
KERNELS = ("test_calibration_gemm", "test_calibration_python_loop")


@pytest.fixture(scope="module")
def matrices() -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(0)
    return rng.standard_normal((384, 384)), rng.standard_normal((384, 384))


def test_calibration_gemm(benchmark, matrices):
    a, b = matrices
    c = benchmark(np.matmul, a, b)
    assert c.shape == (384, 384) and np.isfinite(c).all()


def _loop(n: int) -> int:
    total = 0
    for i in range(n):
        total += i * i % 7
    return total


def test_calibration_python_loop(benchmark):
    assert benchmark(_loop, 300_000) == sum(i * i % 7 for i in range(300_000))

"""golden: gearfault's own results at fixed seeds against the committed snapshot (tests/data/golden/values.json).

A failure names every value that moved. If the change is intended, regenerate with
``python -m tests.golden.regenerate`` and review the diff.
"""

import json

import pytest

from tests.golden.regenerate import SNAPSHOT, compare, compute

#: Relative tolerance: the rounding differences of BLAS kernels and SIMD paths, far below any real change.
RTOL = 1e-8


@pytest.mark.golden
def test_results_match_the_snapshot():
    want = json.loads(SNAPSHOT.read_text())
    diffs = compare(compute(), want, RTOL)
    assert not diffs, "changed against the golden snapshot (python -m tests.golden.regenerate):\n" + "\n".join(diffs)

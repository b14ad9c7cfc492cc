"""benchmark: one detection-study record and the fixed-structure FS-TAR fit it spends most on.

- ``test_fit_study_model[qr|normal]``: FS-TAR(24) on the Fourier basis at 24/48/72/73 cycles (9 functions,
  216 regressors) of a 24-revolution TSA at 2 560 points per revolution (61 440 samples): Householder QR
  (the reference) and the normal equations by Cholesky (the study's solver), in the same run; the normal
  test stores the ratio and the largest difference of theta.
- ``test_study_record``: one record of the default study end to end (rig at 25.6 kHz, 8.2 s; band-pass,
  TSAs, planet separation, model, distance, indicators, localisation): the default study is ~1 250 of
  these, in 20 jobs over 2 cores.

`make test` runs each body once without timing, as a correctness check.
"""

from __future__ import annotations

import time

import numpy as np
import pytest

from gearfault.diagnosis.study import StudyDesign, average_record, healthy_reference, record_statistics
from gearfault.gears.examples import thesis_rig_gearset
from gearfault.rig import RigParameters, simulate_recording
from gearfault.tsmodels import Basis, fit_fstar

DESIGN = StudyDesign()
GEARSET = thesis_rig_gearset()
BASIS = Basis.fourier_at((24, 48, 72, 73))


def _averaged(condition, severity, seed):
    rec = simulate_recording(
        condition=condition,
        severity=severity,
        duration_s=DESIGN.duration_s,
        rng=np.random.default_rng(seed),
        gearset=GEARSET,
        params=RigParameters(fs_hz=DESIGN.fs_hz, snr_db=10.0, mesh_phases_rad=(0.3, 1.1, 2.0)),
    )
    return average_record(
        rec, gearset=GEARSET, design=DESIGN, sensor_angle_rad=rec.metadata["planet0_sensor_carrier_angle_rad"]
    )


@pytest.fixture(scope="module")
def healthy():
    return _averaged("healthy", 0.0, 1)


@pytest.mark.parametrize("solver", ["qr", "normal"])
def test_fit_study_model(benchmark, healthy, solver):
    x = healthy.long.average
    kw = dict(na=DESIGN.na, basis=BASIS, variance="ols")
    m = benchmark.pedantic(fit_fstar, args=(x,), kwargs=dict(kw, solver=solver), rounds=7)
    assert m.condition_number < 1e5
    if solver == "normal":
        t = time.perf_counter()
        q = fit_fstar(x, **kw, solver="qr")
        t_qr = time.perf_counter() - t
        t = time.perf_counter()
        fit_fstar(x, **kw, solver="normal")
        t_normal = time.perf_counter() - t
        benchmark.extra_info.update(
            qr_over_normal=t_qr / t_normal, max_theta_difference=float(np.max(np.abs(q.theta - m.theta)))
        )
        np.testing.assert_allclose(m.theta, q.theta, rtol=1e-8, atol=1e-10)


def test_study_record(benchmark, healthy):
    ref = healthy_reference([healthy], gearset=GEARSET, design=DESIGN)

    def one():
        return record_statistics(_averaged("severe_pitting", 0.6, 7), ref, gearset=GEARSET, design=DESIGN)

    res = benchmark.pedantic(one, rounds=5)
    assert res.localized == "planet"

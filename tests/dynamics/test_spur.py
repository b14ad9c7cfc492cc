"""analytic + crosscheck + badinput: the 6-DOF nonlinear spur-pair model."""

import dataclasses
import math

import numpy as np
import pytest

from gearfault.core.errors import InputError
from gearfault.dynamics.spur import SpurModel, SpurModelParams
from gearfault.gears.faults import ToothPitting
from gearfault.gears.mesh_stiffness import ToothCrack
from gearfault.signals import waveform_statistics

UNDAMPED = dict(
    shaft_damping_pinion_n_m_s_rad=0.0,
    shaft_damping_gear_n_m_s_rad=0.0,
    bearing_damping_pinion_n_s_m=0.0,
    bearing_damping_gear_n_s_m=0.0,
    mesh_damping_ratio=0.0,
    gear_error_m=0.0,
)


def _run(model, **kw):
    """The named channels of one simulation (SpurModel.response of SpurModel.simulate)."""
    return model.response(model.simulate(**kw))


def test_mesh_frequency():
    assert SpurModel().mesh_frequency_hz == pytest.approx(1000 / 60 * 20)


@pytest.mark.analytic
def test_matrices_symmetric_and_one_rigid_mode():
    m = SpurModel()
    ks, cs = m.structural_matrices()
    assert np.array_equal(ks, ks.T) and np.array_equal(cs, cs.T)
    f = m.natural_frequencies_hz()
    assert f[0] == pytest.approx(0.0, abs=1e-3)
    assert f[1] > 1.0


@pytest.mark.analytic
def test_mean_mesh_force_balances_the_drive_torque():
    m = SpurModel()
    r = _run(m, duration_s=0.12, time_step_s=2e-6, output_every=5)
    assert r.mesh_force_n[r.time_s > 0.06].mean() == pytest.approx(200.0 / m.pair.base_radius(1), rel=2e-3)


@pytest.mark.analytic
def test_undamped_constant_stiffness_conserves_energy():
    """With damping and gear error off and k_m constant, E = T + V - f.q is conserved to RK4's order."""
    drifts = []
    for h in (4e-6, 2e-6):
        params = SpurModelParams(**UNDAMPED)
        model = SpurModel(params=params, constant_mesh_stiffness=True)
        q0 = model.static_deflection(float(model.stiffness_curve().stiffness_n_m.mean()))
        v0 = np.array([0.0, 0.5, -0.3, 0.0, 0.01, -0.02])
        resp = _run(model, duration_s=0.02, time_step_s=h, output_every=int(round(4e-6 / h)), initial_velocity=v0)
        assert np.all(resp.contact_state == 1)
        e = model.energy(resp) - model.external_forces() @ resp.displacement
        scale = np.max(np.abs(0.5 * np.einsum("in,ij,jn->n", resp.velocity, model.mass_matrix(), resp.velocity)))
        assert scale > 0
        drifts.append(np.max(np.abs(e - e[0])) / scale)
        assert np.all(np.abs(resp.displacement[:, 0] - q0) < 1e-15)
    assert drifts[0] < 2e-5
    assert drifts[0] / drifts[1] > 8  # fourth order: ~16


@pytest.mark.crosscheck
def test_compiled_kernel_equals_python_reference():
    pit = ToothPitting(radius_m=0.104, length_m=1e-3, width_m=5e-3, height_m=5e-6)
    m = SpurModel(pitting=pit, crack=ToothCrack(0.3, tooth=3))
    a = _run(m, duration_s=0.004, time_step_s=2e-6, output_every=5, engine="numba")
    b = _run(m, duration_s=0.004, time_step_s=2e-6, output_every=5, engine="python")
    np.testing.assert_allclose(a.acceleration, b.acceleration, rtol=1e-10, atol=1e-9)
    np.testing.assert_array_equal(a.contact_state, b.contact_state)


@pytest.mark.analytic
def test_time_step_convergence():
    m = SpurModel()
    ref = _run(m, duration_s=0.02, time_step_s=5e-7, output_every=40).bearing_acceleration_pinion
    errs = []
    for h, every in ((4e-6, 5), (2e-6, 10), (1e-6, 20)):
        x = _run(m, duration_s=0.02, time_step_s=h, output_every=every).bearing_acceleration_pinion
        errs.append(np.sqrt(np.mean((x - ref) ** 2)) / np.std(ref))
    assert errs[0] > errs[1] > errs[2]
    assert errs[0] < 1e-2
    assert math.log2(errs[0] / errs[1]) > 0.8


@pytest.mark.analytic
def test_separation_under_light_load_only():
    light = _run(SpurModel(params=SpurModelParams(drive_torque_n_m=1.0)), duration_s=0.1, time_step_s=2e-6)
    design = _run(SpurModel(), duration_s=0.1, time_step_s=2e-6)
    assert light.separation_share > 0.05
    assert design.separation_share == 0.0


@pytest.mark.analytic
def test_faults_raise_impulsiveness():
    healthy = _run(SpurModel(), duration_s=0.12, time_step_s=2e-6, output_every=5)
    pit = ToothPitting(radius_m=0.104, length_m=1e-3, width_m=5e-3, height_m=5e-6)
    pitted = _run(SpurModel(pitting=pit), duration_s=0.12, time_step_s=2e-6, output_every=5)
    cracked = _run(SpurModel(crack=ToothCrack(0.3)), duration_s=0.12, time_step_s=2e-6, output_every=5)
    w = healthy.time_s >= 0.06
    sh, sp, sc = (waveform_statistics(r.bearing_acceleration_pinion[w]) for r in (healthy, pitted, cracked))
    assert sp.kurtosis > 1.5 * sh.kurtosis and sp.crest_factor > 1.3 * sh.crest_factor
    assert sc.peak > sh.peak
    assert cracked.mesh_stiffness_n_m.min() < healthy.mesh_stiffness_n_m.min()


@pytest.mark.badinput
def test_step_too_large_names_the_mode():
    with pytest.raises(
        InputError, match=r"time_step_s = 5e-05 s: larger than 0.1 of the shortest natural period .* Hz"
    ):
        SpurModel().simulate(duration_s=0.01, time_step_s=5e-5)


@pytest.mark.badinput
def test_negative_backlash():
    with pytest.raises(InputError, match=r"backlash_m = -1e-05: must be >= 0"):
        SpurModelParams(backlash_m=-1e-5)


@pytest.mark.badinput
def test_shorter_than_a_mesh_period():
    with pytest.raises(InputError, match="shorter than one mesh period"):
        SpurModel().simulate(duration_s=1e-3, time_step_s=1e-6)


@pytest.mark.badinput
def test_bad_mass():
    with pytest.raises(InputError, match=r"mass_pinion_kg = 0\.0: must be > 0"):
        dataclasses.replace(SpurModelParams(), mass_pinion_kg=0.0)

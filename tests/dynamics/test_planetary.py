"""analytic + literature + crosscheck + badinput: the rotational and 15-DOF planetary models."""

import dataclasses
import math

import numpy as np
import pytest
import scipy.linalg
from scipy.integrate import solve_ivp

from gearfault.core.errors import InputError
from gearfault.dynamics.integrators import ConvergenceError, GeneralizedAlpha
from gearfault.dynamics.lin_parker import lin_parker_1999_example
from gearfault.dynamics.planetary_nonlinear import (
    NONLINEAR_DEFAULT_STEP_S,
    NonlinearPlanetaryModel,
    lin_parker_clamped_ring,
)
from gearfault.dynamics.planetary_rotational import ROTATIONAL_DEFAULT_STEP_S, Damping, RotationalPlanetaryModel
from gearfault.gears.examples import thesis_simulation_gearset
from gearfault.gears.mesh_stiffness import MissingTooth, SurfaceDamage, ToothCrack
from gearfault.gears.phasing import mesh_phasing, wrap01
from gearfault.signals import amplitude_spectrum

G = thesis_simulation_gearset()
P = lin_parker_1999_example(3)


@pytest.fixture(scope="module")
def rot():
    return RotationalPlanetaryModel(G, P)


def test_mesh_frequency_of_the_thesis_speed(rot):
    assert rot.kin.mesh_frequency_hz == pytest.approx(131.25)


@pytest.mark.analytic
def test_tables_carry_the_mesh_phasing(rot):
    """k_sn(t) = k_s1(t - gamma_sn T_m) and k_rn(t) = k_r1(t - (gamma_rn_hat - gamma_rs) T_m), to the table step."""
    tab, _ = rot.stiffness_tables()
    ppm = rot.points_per_mesh
    ph = mesh_phasing(G)
    for n in range(1, 3):
        for row, gamma in ((n, ph.gamma_sn[n]), (3 + n, ph.gamma_rn_hat[n] - ph.gamma_rn_hat[0])):
            shift = round(wrap01(gamma) * ppm)
            ref = tab[0] if row < 3 else tab[3]
            a, b = np.roll(ref, shift)[: ppm * 20], tab[row][: ppm * 20]
            # the shift is rounded to the table step: only the samples next to a stiffness jump may differ
            assert np.mean(np.abs(a - b) / b > 0.02) < 6 / ppm, (n, row)


@pytest.mark.analytic
def test_sun_crack_meets_each_planet_at_the_sun_fault_period():
    """The cracked sun tooth reduces one planet's stiffness every 1/(N |f_s - f_c|) (eqs 3.73-3.77 corrected)."""
    healthy, dt = RotationalPlanetaryModel(G, P).stiffness_tables()
    cracked, _ = RotationalPlanetaryModel(G, P, sun_fault=ToothCrack(0.3)).stiffness_tables()
    onsets = []
    for n in range(3):
        low = cracked[n] < healthy[n] * (1 - 1e-6)
        start = np.flatnonzero(low & ~np.roll(low, 1))
        onsets += list(start * dt)
    onsets = np.sort(np.array(onsets))
    kin = RotationalPlanetaryModel(G, P).kin
    period = 1 / kin.sun_fault_hz
    assert np.diff(onsets) == pytest.approx(period, abs=2 * dt)
    assert np.all(cracked[3:] == healthy[3:])  # ring meshes untouched


@pytest.mark.analytic
def test_planet_crack_only_touches_its_sun_mesh():
    healthy, _ = RotationalPlanetaryModel(G, P).stiffness_tables()
    cracked, _ = RotationalPlanetaryModel(G, P, planet_fault=ToothCrack(0.3), faulty_planet=1).stiffness_tables()
    changed = np.any(cracked != healthy, axis=1)
    assert changed.tolist() == [False, True, False, False, False, False]
    share = np.mean(cracked[1] < healthy[1] * (1 - 1e-6))
    assert share == pytest.approx(G.contact_ratio_sun_planet / G.n_teeth_planet, rel=0.1)


@pytest.mark.analytic
def test_gear_tooth_ratio_of_gear_1_agrees_with_the_pitch_referenced_curves():
    """The tooth-cycle ratio (built pair by pair from mesh counts) equals faulty/healthy of the angle-domain curve."""
    from gearfault.dynamics.mesh_excitation import gear_tooth_ratio, pitch_referenced_curve
    from gearfault.gears.mesh_line import planetary_mesh_line

    line = planetary_mesh_line(G, "planet_ring", face_width_m=0.02)
    fault = ToothCrack(0.4)
    healthy, _ = pitch_referenced_curve(line, points_per_mesh=64)
    faulty, _ = pitch_referenced_curve(line, points_per_mesh=64, fault=fault)
    ratio = gear_tooth_ratio(line, fault, gear=1, points_per_mesh=64)
    # the curves are rolled to their pitch point to the nearest grid point (here 0.05 of a step off): they agree
    # to the crack's slope over that offset, except at the pair's entry and exit steps
    off = np.abs(ratio / (faulty / healthy) - 1)
    assert np.sum(off > 2e-3) <= 4
    assert np.median(off[ratio < 1]) < 1e-3


@pytest.mark.analytic
def test_a_planet_tooth_on_both_flanks_meets_sun_and_ring_once_per_planet_revolution():
    """Z_p mesh periods apart on each mesh, the ring contact about half a planet revolution after the sun one."""
    fault = MissingTooth(0)
    healthy, _ = RotationalPlanetaryModel(G, P).stiffness_tables()
    both, _ = RotationalPlanetaryModel(G, P, planet_fault=fault, planet_fault_flanks="both").stiffness_tables()
    ppm, zp = 64, G.n_teeth_planet
    changed = np.any(both != healthy, axis=1)
    assert changed.tolist() == [True, False, False, True, False, False]
    onsets = {}
    for row in (0, 3):
        low = both[row] < healthy[row] * (1 - 1e-9)
        onsets[row] = np.flatnonzero(low & ~np.roll(low, 1)) / ppm  # in mesh periods
        assert np.diff(onsets[row]) == pytest.approx(zp, abs=0.05)
    lag = (onsets[3][0] - onsets[0][0]) % zp
    assert abs(lag - zp / 2) <= 1.0


@pytest.mark.analytic
def test_a_ring_tooth_is_passed_by_each_planet_once_per_carrier_revolution():
    # over the whole ring tooth: from inside its tip circle to beyond its root
    damage = SurfaceDamage(width_m=0.01, radius_from_m=0.9 * G.tip_radius_ring_m, radius_to_m=1.2 * G.tip_radius_ring_m)
    healthy, _ = RotationalPlanetaryModel(G, P, max_mesh_periods=400).stiffness_tables()
    faulty, _ = RotationalPlanetaryModel(G, P, ring_fault=damage, max_mesh_periods=400).stiffness_tables()
    assert faulty.shape[1] == 400 * 64  # lcm(28, 36, 100) = 6300 mesh periods, capped
    healthy, faulty = healthy[:, : 252 * 64], faulty[:, : 252 * 64]  # healthy tables repeat after lcm(28, 36)
    assert np.all(faulty[:3] == healthy[:3])  # sun meshes untouched
    ppm, zr, n = 64, G.n_teeth_ring, G.n_planets
    starts = []
    for row in range(3, 6):
        low = faulty[row] < healthy[row] * (1 - 1e-9)
        on = (np.flatnonzero(low[1:] & ~low[:-1]) + 1) / ppm
        assert np.diff(on) == pytest.approx(zr, abs=0.05)
        starts.append(on[0])
    # the three planets pass the tooth Z_r / N mesh periods apart
    assert np.diff(np.sort(np.array(starts) % zr)) == pytest.approx(zr / n, abs=0.05)


@pytest.mark.analytic
def test_mesh_forces_balance_the_equations_of_motion():
    """M a + C_0 v + K_0 d + B^T F(t) = f at every output step, F the mesh forces (stiffness-proportional damping)."""
    model = RotationalPlanetaryModel(G, P, damping=Damping("stiffness", 0.02, 3000.0), input_torque_n_m=50.0)
    sol = model.simulate(duration_s=0.02, method=GeneralizedAlpha(step_s=2e-6, tol=1e-12), output_every=10)
    forces = model.mesh_forces(sol)
    system = model.system()
    lhs = (
        system.mass @ sol.acceleration
        + system.damping @ sol.velocity
        + system.stiffness @ sol.displacement
        + system.springs.T @ forces
    )
    scale = np.max(np.abs(system.force))
    assert np.max(np.abs(lhs - system.force[:, None])) < 1e-6 * scale
    # the static load: the sun meshes together carry T / r_bs (compressive: negative in this sign convention)
    assert -np.mean(np.sum(forces[:3], axis=0)) == pytest.approx(50.0 / G.base_radius_sun_m, rel=0.01)


@pytest.mark.analytic
def test_rotational_rigid_mode_and_balance(rot):
    f = rot.natural_frequencies_hz()
    assert f[0] == pytest.approx(0.0, abs=1e-2)
    assert f[1] > 100.0
    # The forces do no work along the rigid-body mode (torques balance).
    _, phi = scipy.linalg.eigh(rot.mean_stiffness(), rot.mass_matrix())
    assert abs(rot.external_forces() @ phi[:, 0]) < 1e-9 * np.abs(rot.external_forces()).max()


@pytest.mark.crosscheck
def test_fourier_form_is_close_to_the_geometric_form(rot):
    tab, _ = rot.stiffness_tables()
    four, _ = dataclasses.replace(rot, stiffness_form="fourier").stiffness_tables()
    assert four.mean(axis=1) == pytest.approx(tab.mean(axis=1), rel=1e-9)
    assert np.sqrt(np.mean((four - tab) ** 2)) / tab.mean() < 0.06


@pytest.mark.analytic
@pytest.mark.parametrize("model", ["modal", "stiffness", "mass"])
def test_damping_choices_are_stated_and_dissipative(model):
    r = RotationalPlanetaryModel(G, P, damping=Damping(model, 0.02, 2000.0))
    c = r.system().damping
    assert np.all(np.linalg.eigvalsh(0.5 * (c + c.T)) >= -1e-9 * np.abs(c).max())
    assert model in r.damping.describe() or "modal" in r.damping.describe()


@pytest.mark.crosscheck
def test_rotational_numba_equals_numpy(rot):
    """One algorithm, two implementations: equal to what the Newton tolerance (1e-10 of the largest force) leaves."""
    a = rot.simulate(duration_s=0.01, method=GeneralizedAlpha(step_s=1e-5, tol=1e-10), engine="numba")
    b = rot.simulate(duration_s=0.01, method=GeneralizedAlpha(step_s=1e-5, tol=1e-10), engine="numpy")
    np.testing.assert_allclose(a.acceleration, b.acceleration, rtol=0, atol=1e-6 * np.abs(b.acceleration).max())


@pytest.mark.parametrize("engine", ["numba", "numpy"])
def test_progress_hook_reports_the_steps_and_changes_nothing(rot, engine):
    """The integrators report progress about a hundred times through the hook; the results are
    bit-identical with and without it."""
    from gearfault.dynamics._progress import progress_hook

    calls = []
    with progress_hook(lambda done, total: calls.append((done, total))):
        a = rot.simulate(duration_s=0.01, method=GeneralizedAlpha(step_s=1e-5), engine=engine)
    b = rot.simulate(duration_s=0.01, method=GeneralizedAlpha(step_s=1e-5), engine=engine)
    np.testing.assert_array_equal(a.acceleration, b.acceleration)
    assert calls and calls[-1] == (1000, 1000) and all(t == 1000 for _, t in calls)
    assert 10 <= len(calls) <= 1000 and [d for d, _ in calls] == sorted(d for d, _ in calls)


# ----------------------------------------------------------------------------- 15-DOF model
@pytest.fixture(scope="module")
def non():
    return NonlinearPlanetaryModel(G, P)


@pytest.mark.literature
def test_linearisation_matches_lin_parker_with_fixed_ring(non):
    """Validation (b): the 15-DOF model linearised at rest has Lin & Parker's frequencies (ring DOFs removed)."""
    m, k = lin_parker_clamped_ring(P)
    ref = np.sqrt(np.clip(scipy.linalg.eigh(k, m, eigvals_only=True), 0, None)) / (2 * math.pi)
    assert non.natural_frequencies_hz()[1:] == pytest.approx(ref[1:], rel=1e-9)


@pytest.mark.analytic
def test_equations_of_motion_against_a_finite_difference_lagrangian(non):
    """M(q) a + h(q, v) + dV/dq = d/dt(dL/dv) - dL/dq, with L = T - V differentiated numerically."""
    rng = np.random.default_rng(5)
    q = 1e-5 * rng.standard_normal(non.n_dof)
    q[[2, 5]] += (0.3, 0.1)
    q[[8, 11, 14]] += 0.2
    v = 0.5 * rng.standard_normal(non.n_dof)
    v[[2, 5, 8, 11, 14]] = (-37.7, -8.2, 30.0, 30.0, 30.0)
    a = 100 * rng.standard_normal(non.n_dof)
    t = 0.01

    def lagr(qq, vv):
        return non.kinetic_energy(qq, vv) - non.potential_energy(qq, t)

    n = non.n_dof
    h = np.where(np.array([lab.endswith("theta") for lab in non.dof_labels]), 1e-6, 1e-9)
    dl_dq = np.array(
        [(lagr(q + h[i] * np.eye(n)[i], v) - lagr(q - h[i] * np.eye(n)[i], v)) / (2 * h[i]) for i in range(n)]
    )
    # d/dt (M(q) v) = M(q) a + sum_k dM/dq_k v_k v
    m = non.mass_matrix(q)
    dm = sum(
        ((non.mass_matrix(q + h[k] * np.eye(n)[k]) - non.mass_matrix(q - h[k] * np.eye(n)[k])) / (2 * h[k])) * v[k]
        for k in range(n)
    )
    lagrange = m @ a + dm @ v - dl_dq
    ours = non.residual(q, v, a, t, beta=0.0, include_force=False)
    scale = np.abs(ours).max()
    assert np.max(np.abs(ours - lagrange)) < 2e-5 * scale


def _kernel_matrices(model, q, v, a, t, h):
    """The analytic iteration matrix at (q, v, a, t) for a generalized-alpha step h, and its residual's tangent
    ``bp dr/da + gp dr/dv + dr/dq`` by central differences along (dq, gp dq, bp dq)."""
    ga = GeneralizedAlpha(step_s=h)
    bp = (1 - ga.alpha_m) / (h * h * ga.beta * (1 - ga.alpha_f))
    gp = ga.gamma / (h * ga.beta)
    k = model.kernel()
    n = model.n_dof
    work = np.zeros(k.work_size)

    def res(qq, vv, aa):
        out = np.empty(n)
        k.residual(qq, vv, aa, t, k.params, k.arrays, k.tables, work, out)
        return out

    s = np.empty((n, n))
    k.iteration_matrix(q, v, a, t, k.params, k.arrays, k.tables, work, bp, gp, s)
    fd = np.empty((n, n))
    for c in range(n):
        e = np.zeros(n)
        e[c] = 10 * k.eps[c]
        fd[:, c] = (res(q + e, v + gp * e, a + bp * e) - res(q - e, v - gp * e, a - bp * e)) / (2 * e[c])
    return s, fd


@pytest.mark.analytic
def test_analytic_iteration_matrix_is_the_residual_tangent(non):
    """At rest without load every term of the tangent is in S: it equals central differences of the residual."""
    still = dataclasses.replace(non, input_torque_n_m=0.0)
    n = still.n_dof
    s, fd = _kernel_matrices(still, np.zeros(n), np.zeros(n), np.zeros(n), 0.0031, 5e-6)
    scale = np.sqrt(np.outer(np.abs(np.diag(fd)), np.abs(np.diag(fd))))  # [N/m], [N/rad], [N m/rad] alike
    assert np.max(np.abs(s - fd) / scale) < 1e-9


@pytest.mark.analytic
def test_iteration_matrix_left_out_terms_barely_slow_newton(non):
    """Running under load, S leaves out the geometric and centripetal stiffness and d(M a)/dq. Newton's contraction
    with S, the spectral radius of I - S^-1 S_exact, is 8e-7 at the default step and 1.1e-5 at 4x it (bounds 1e-5
    and 1e-4): one correction takes a residual from 1e4 tolerances to a tenth of one. Leaving out the gyroscopic
    terms too would make it 4e-5."""
    sol = non.simulate(duration_s=0.009, method=GeneralizedAlpha(step_s=5e-6))
    q, v, a = (np.ascontiguousarray(x[:, -1]) for x in (sol.displacement, sol.velocity, sol.acceleration))
    for h, bound in ((5e-6, 1e-5), (2e-5, 1e-4)):
        s, fd = _kernel_matrices(non, q, v, a, float(sol.time_s[-1]), h)
        contraction = np.max(np.abs(np.linalg.eigvals(np.eye(non.n_dof) - np.linalg.solve(s, fd))))
        assert 0 < contraction < bound, h


@pytest.mark.analytic
def test_energy_is_conserved_without_damping_and_forcing(non):
    """Validation (c): rho_inf = 1, constant stiffness, no damping, no load; the variation falls ~h^2."""
    cons = dataclasses.replace(non, input_torque_n_m=0.0, damping_ratio=0.0, constant_mesh_stiffness=True)
    rng = np.random.default_rng(0)
    pert = (1e-6 * rng.standard_normal(15), 1e-3 * rng.standard_normal(15))
    var = []
    for h in (1e-5, 5e-6):
        s = cons.simulate(
            duration_s=0.01,
            method=GeneralizedAlpha(rho_inf=1.0, step_s=h, tol=1e-9, max_iter=50),
            static_start=False,
            perturbation=pert,
        )
        idx = range(0, s.time_s.size, 20)
        e = np.array(
            [
                cons.kinetic_energy(s.displacement[:, i], s.velocity[:, i])
                + cons.potential_energy(s.displacement[:, i])
                for i in idx
            ]
        )
        pot = np.array([cons.potential_energy(s.displacement[:, i]) for i in idx])
        var.append((e.max() - e.min()) / pot.max())
    assert var[0] < 2e-5
    assert var[0] / var[1] > 2.5


@pytest.mark.crosscheck
def test_stiff_bearings_reproduce_the_rotational_model():
    """Validation (a): with 1e11 N/m bearings the sun's mesh-harmonic amplitudes match the rotational model's."""
    stiff = dataclasses.replace(
        P,
        bearing_stiffness_sun_n_m=1e11,
        bearing_stiffness_carrier_n_m=1e11,
        bearing_stiffness_planet_n_m=1e11,
        torsional_stiffness_ring_n_m=1e13,
    )
    damping = Damping("stiffness", 0.02, 3000.0)
    r = RotationalPlanetaryModel(G, stiff, damping=damping, points_per_mesh=32)
    n = NonlinearPlanetaryModel(G, stiff, damping_ratio=0.02, damping_reference_hz=3000.0, points_per_mesh=32)
    sr = r.simulate(duration_s=0.25, method=GeneralizedAlpha(step_s=5e-6, tol=1e-10), output_every=10)
    sn = n.simulate(duration_s=0.25, method=GeneralizedAlpha(step_s=5e-6), output_every=10)
    w = sr.time_s > 0.05
    f, ar = amplitude_spectrum(sr.acceleration[2, w] / r.radii_m[2], fs_hz=2e4, window="hann")
    _, an = amplitude_spectrum(sn.acceleration[2, w], fs_hz=2e4, window="hann")
    fm = r.kin.mesh_frequency_hz
    idx = [int(np.argmin(np.abs(f - k * fm))) for k in range(1, 9)]
    ratios = np.array([an[i - 1 : i + 2].max() / ar[i - 1 : i + 2].max() for i in idx])
    assert ratios == pytest.approx(np.ones(8), abs=0.15)


@pytest.mark.badinput
def test_bad_inputs():
    with pytest.raises(InputError, match=r"duration_s = 0.001 s: shorter than one mesh period"):
        RotationalPlanetaryModel(G, P).simulate(duration_s=1e-3, method=GeneralizedAlpha(step_s=1e-5))
    with pytest.raises(InputError, match=r"duration_s = 0.001 s: shorter than one mesh period"):
        NonlinearPlanetaryModel(G, P).simulate(duration_s=1e-3, method=GeneralizedAlpha(step_s=1e-5))
    with pytest.raises(InputError, match=r"sun_fault.tooth = 28: must be below the sun's tooth count 28"):
        RotationalPlanetaryModel(G, P, sun_fault=ToothCrack(0.3, tooth=28))
    with pytest.raises(InputError, match=r"planet_fault.tooth = 40: must be below the planet's tooth count 36"):
        NonlinearPlanetaryModel(G, P, planet_fault=ToothCrack(0.3, tooth=40))
    with pytest.raises(InputError, match=r"crack depth_ratio = 0\.9"):
        ToothCrack(0.9)
    with pytest.raises(InputError, match=r"rho_inf = 1\.2"):
        GeneralizedAlpha(rho_inf=1.2, step_s=1e-5)
    with pytest.raises(InputError, match=r"step_s = -1e-05"):
        GeneralizedAlpha(step_s=-1e-5)
    with pytest.raises(InputError, match="ring fixed and the sun as input"):
        RotationalPlanetaryModel(dataclasses.replace(G, input_member="carrier"), P)


@pytest.mark.badinput
def test_newton_failure_is_an_error_not_nan(non):
    with pytest.raises(ConvergenceError, match=r"did not converge at t = .* s \(residual"):
        non.simulate(duration_s=0.01, method=GeneralizedAlpha(step_s=5e-6, max_iter=1))


@pytest.mark.crosscheck
def test_compiled_15dof_kernel_equals_the_numpy_integrator(non):
    """The compiled step loop over the model's residual kernel and gearfault.dynamics.integrators.integrate_reference
    (numpy, Newton with finite-difference tangents) follow the same Arnold & Bruels algorithm: equal trajectories."""
    from gearfault.dynamics.integrators import integrate_reference

    n = non.n_dof
    h, steps = 5e-6, 1560  # just over one mesh period (7.6 ms)
    q0, v0 = non.initial_state()
    f = non.forces()

    def internal(x, v, t):
        return non.residual(x, v, np.zeros(n), t, include_force=False)

    def tangent(x, v, a, t):
        eps = np.where(np.array([lab.endswith("theta") for lab in non.dof_labels]), 1e-8, 1e-10)
        r0 = non.residual(x, v, a, t, include_force=False)
        kt, ct = np.empty((n, n)), np.empty((n, n))
        for c in range(n):
            e = np.zeros(n)
            e[c] = eps[c]
            kt[:, c] = (non.residual(x + e, v, a, t, include_force=False) - r0) / eps[c]
            ct[:, c] = (non.residual(x, v + e, a, t, include_force=False) - r0) / eps[c]
        return kt, ct

    ref = integrate_reference(
        non.mass_matrix,
        internal,
        tangent,
        lambda t: f,
        q0,
        v0,
        method=GeneralizedAlpha(step_s=h, tol=1e-11, max_iter=30),
        n_steps=steps,
    )
    ours = non.simulate(duration_s=steps * h, method=GeneralizedAlpha(step_s=h, tol=1e-9, max_iter=40))
    scale = np.abs(ref.acceleration).max(axis=1, keepdims=True)
    assert np.max(np.abs(ours.acceleration - ref.acceleration) / scale) < 1e-4
    dscale = np.abs(ref.displacement).max(axis=1, keepdims=True)
    assert np.max(np.abs(ours.displacement - ref.displacement) / dscale) < 1e-5  # Newton tolerances differ


def _dop853_acceleration(model, kind, duration_s):
    """The acceleration as a function of time from scipy's DOP853, an integrator independent of ours, on the
    model's first-order form (rtol 1e-9: far below the errors measured)."""
    if kind == "nonlinear":
        rhs, y0 = model.first_order_rhs()
    else:
        system, n = model.system(), model.n_dof
        m_inv, outer = np.linalg.inv(system.mass), np.einsum("ji,jk->jik", system.springs, system.springs)

        def rhs(t, y):  # M a = f - C(t) v - K(t) d, as LinearTimeVaryingSystem.matrices has C and K
            km = np.tensordot(system.spring_stiffness(t), outer, 1)
            c, k = system.damping + system.stiffness_damping * km, system.stiffness + km
            return np.concatenate([y[n:], m_inv @ (system.force - c @ y[n:] - k @ y[:n])])

        y0 = np.concatenate([model.static_deflection(), np.zeros(n)])
    ref = solve_ivp(rhs, (0, duration_s), y0, method="DOP853", rtol=1e-9, atol=1e-13, dense_output=True)
    n = model.n_dof
    return lambda times: np.array([rhs(t, ref.sol(t))[n:] for t in times]).T


@pytest.mark.crosscheck
@pytest.mark.parametrize(
    ("kind", "h", "tol"),
    [("rotational", ROTATIONAL_DEFAULT_STEP_S, 1e-10), ("nonlinear", NONLINEAR_DEFAULT_STEP_S, 1e-7)],
)
def test_default_step_keeps_the_acceleration_within_one_percent(kind, h, tol):
    """Against scipy's DOP853 at rtol 1e-9, after the start transient, the default step's acceleration output has
    <= 1 % RMS error on every DOF (15-DOF 0.49 %, rotational 0.54 %); its double has more (2.0 %, 2.2 %): the
    default is the largest step of 5 us / 2^k that keeps 1 %, and the error is second order."""
    model = RotationalPlanetaryModel(G, P) if kind == "rotational" else NonlinearPlanetaryModel(G, P)
    duration_s, transient_s = 0.04, 0.015
    exact = _dop853_acceleration(model, kind, duration_s)
    err = {}
    for step in (h, 2 * h):
        sol = model.simulate(
            duration_s=duration_s, method=GeneralizedAlpha(step_s=step, tol=tol), output_every=round(1e-5 / step)
        )
        late = sol.time_s > transient_s
        ref = exact(sol.time_s[late])
        a = sol.acceleration[:, late]
        err[step] = float(np.max(np.sqrt(np.mean((a - ref) ** 2, axis=1) / np.mean(ref**2, axis=1))))
    assert err[h] <= 0.01
    assert err[2 * h] > 0.01
    assert err[2 * h] / err[h] == pytest.approx(4.0, rel=0.15)  # second order

"""literature + analytic + badinput: spur-pair geometry, Kuang & Yang mesh stiffness, crack and pitting."""

import itertools
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gearfault.core.errors import GeometryError, InputError
from gearfault.gears.faults import ToothPitting, decaying_pulse
from gearfault.gears.mesh_stiffness import (
    MissingTooth,
    SurfaceDamage,
    ToothCrack,
    chondros_j,
    faulty_pair_stiffness,
    hertz_stiffness_per_width,
    kuang_yang_coefficients,
    mesh_stiffness_curve,
    pair_stiffness,
)
from gearfault.gears.spur_pair import parey_2006_pair


@pytest.mark.literature
def test_parey_contact_ratio():
    """Parey's pair (20/21, m = 10 mm, 20 deg, addendum 1.0): CR = 1.563 from the geometry."""
    assert round(parey_2006_pair().contact_ratio, 3) == 1.563


@pytest.mark.literature
def test_kuang_yang_and_hertz_values():
    """At the pitch point k1 = 25.69, k2 = 26.30, pair 12.11 N/(mm um) -> 1.82e8 N/m (REFERENCE-dynamics 3.2)."""
    a20 = kuang_yang_coefficients(20)
    a21 = kuang_yang_coefficients(21)
    assert a20[0] == pytest.approx(25.69, abs=0.005)
    assert a21[0] == pytest.approx(26.30, abs=0.005)
    assert hertz_stiffness_per_width(2.06e11, 0.3) / 1e9 == pytest.approx(177.8, abs=0.05)
    p = parey_2006_pair()
    k = pair_stiffness(p, np.array([p.pitch_point_m]))[0]
    assert k / p.face_width_m / 1e9 == pytest.approx(12.11, abs=0.01)
    assert k == pytest.approx(1.82e8, rel=3e-3)


@pytest.mark.literature
def test_mesh_stiffness_range_over_one_cycle():
    """1.78-3.19e8 N/m, mean 2.56e8 N/m over one pitch (REFERENCE-dynamics worked example)."""
    k = mesh_stiffness_curve(parey_2006_pair()).stiffness_n_m
    assert k.min() == pytest.approx(1.78e8, rel=3e-3)
    assert k.max() == pytest.approx(3.19e8, rel=3e-3)
    assert k.mean() == pytest.approx(2.56e8, rel=3e-3)


@pytest.mark.analytic
def test_periodic_with_mesh_period_and_contact_shares():
    p = parey_2006_pair()
    c = mesh_stiffness_curve(p, points_per_mesh=400)
    per = 400
    k = c.stiffness_n_m
    assert np.array_equal(np.roll(k, -per)[:-per], k[per:]) or np.allclose(np.roll(k, -per), k, rtol=1e-12)
    share_double = np.mean(c.n_in_contact == 2)
    assert share_double == pytest.approx(p.contact_ratio - 1, abs=1.5 / per)  # eq 3.41
    assert np.mean(c.n_in_contact == 1) == pytest.approx(2 - p.contact_ratio, abs=1.5 / per)  # eq 3.42
    assert set(np.unique(c.n_in_contact)) == {1, 2}


@pytest.mark.analytic
def test_fourier_series_converges():
    c = mesh_stiffness_curve(parey_2006_pair())
    err = [np.sqrt(np.mean((c.fourier(n)(c.angle_rad) - c.stiffness_n_m) ** 2)) for n in (5, 15, 60)]
    assert err[0] > err[1] > err[2]
    assert c.fourier(15).mean_n_m == pytest.approx(c.stiffness_n_m.mean(), rel=1e-12)


@pytest.mark.literature
def test_chondros_j_values():
    assert chondros_j([0.1, 0.2, 0.3]) == pytest.approx([0.0160, 0.0608, 0.1402], abs=5e-5)


@pytest.mark.property
@settings(max_examples=30, deadline=None)
@given(st.lists(st.integers(1, 79), min_size=2, max_size=5, unique=True))
def test_crack_lowers_stiffness_monotonically(percent):
    p = parey_2006_pair()
    depths = sorted(x / 100 for x in percent)
    curves = [mesh_stiffness_curve(p, points_per_mesh=64, fault=ToothCrack(d)) for d in depths]
    healthy = mesh_stiffness_curve(p, points_per_mesh=64).stiffness_n_m
    win = curves[0].faulty_in_contact
    assert np.all(curves[0].stiffness_n_m[win] < healthy[win])
    assert np.all(curves[0].stiffness_n_m[~win] == healthy[~win])
    for a, b in itertools.pairwise(curves):
        assert np.all(b.stiffness_n_m[win] < a.stiffness_n_m[win])


@pytest.mark.analytic
def test_crack_reduction_largest_in_single_contact_zone():
    p = parey_2006_pair()
    healthy = mesh_stiffness_curve(p)
    cracked = mesh_stiffness_curve(p, fault=ToothCrack(0.3))
    win = cracked.faulty_in_contact
    ratio = cracked.stiffness_n_m[win] / healthy.stiffness_n_m[win]
    n = healthy.n_in_contact[win]
    assert ratio[n == 1].mean() < ratio[n == 2].mean()
    assert 1 - ratio[n == 1].max() > 1 - ratio[n == 2].min()


@pytest.mark.analytic
def test_pulse_shape():
    """Eq 3.43: x(0) = 2 zeta k, zero before t = 0, decaying envelope."""
    t = np.linspace(-1e-3, 5e-3, 6001)
    x = decaying_pulse(t, height=1e-6, damping_ratio=0.1, width_s=5e-4)
    assert x[t < 0] == pytest.approx(0.0)
    assert decaying_pulse(0.0, height=1e-6, damping_ratio=0.1, width_s=5e-4) == pytest.approx(2 * 0.1 * 1e-6)
    w0 = math.pi / 5e-4
    envelope = 1e-6 / math.sqrt(1 - 0.01) * np.exp(-0.1 * w0 * np.clip(t, 0, None))
    assert np.all(np.abs(x) <= envelope + 1e-18)


@pytest.mark.analytic
def test_pulse_width_from_sliding_velocity():
    p = parey_2006_pair()
    pit = ToothPitting(radius_m=0.104, length_m=1e-3, width_m=5e-3, height_m=5e-6)
    w1 = 2 * math.pi * 1000 / 60
    s = math.sqrt(0.104**2 - p.base_radius(1) ** 2)
    v = (w1 + w1 * 20 / 21) * abs(s - p.pitch_point_m)
    assert pit.sliding_velocity_m_s(p, w1) == pytest.approx(v, rel=1e-12)
    assert pit.pulse_width_s(p, w1) == pytest.approx(1e-3 / v, rel=1e-12)


@pytest.mark.badinput
@pytest.mark.parametrize("depth", [-0.1, 0.8, 1.2])
def test_crack_depth_outside_range(depth):
    with pytest.raises(InputError, match=r"crack depth_ratio = .*(must lie in \[0, 0\.8\)|must be >= 0)"):
        ToothCrack(depth)


@pytest.mark.badinput
def test_pitting_wider_than_tooth():
    with pytest.raises(InputError, match=r"pitting width_m = 20\.000 mm is larger than the tooth"):
        ToothPitting(radius_m=0.104, length_m=1e-3, width_m=0.02, height_m=1e-6).check(parey_2006_pair())


@pytest.mark.badinput
def test_pitting_on_the_pitch_circle():
    p = parey_2006_pair()
    r_pitch = math.hypot(p.base_radius(1), p.pitch_point_m)
    pit = ToothPitting(radius_m=r_pitch, length_m=1e-3, width_m=5e-3, height_m=1e-6)
    with pytest.raises(GeometryError, match="on the pitch circle"):
        pit.pulse_width_s(p, 100.0)


@pytest.mark.badinput
def test_contact_ratio_below_one():
    with pytest.raises(GeometryError, match=r"contact ratio = 0\.\d+: must be >= 1"):
        parey_2006_pair(addendum_coefficient=0.5)


@pytest.mark.analytic
def test_surface_damage_takes_its_width_out_of_contact_in_its_band_only():
    """Over the damaged band the pair carries (f - w)/f of its stiffness (every term scales with the loaded
    width); outside it, and on the other teeth, nothing changes."""
    p = parey_2006_pair()
    r_pitch = p.pitch_radius(1)
    damage = SurfaceDamage(width_m=p.face_width_m / 4, radius_from_m=r_pitch - 2e-3, radius_to_m=r_pitch + 2e-3)
    s = np.linspace(p.contact_start_m, p.contact_end_m, 400)
    r1 = p.contact_radii(s)[0]
    ratio = faulty_pair_stiffness(p, s, damage) / pair_stiffness(p, s)
    inside = (r1 >= r_pitch - 2e-3) & (r1 <= r_pitch + 2e-3)
    assert inside.any() and (~inside).any()
    assert ratio[inside] == pytest.approx(0.75, rel=1e-12)
    assert ratio[~inside] == pytest.approx(1.0, rel=1e-12)
    healthy = mesh_stiffness_curve(p, points_per_mesh=64)
    pitted = mesh_stiffness_curve(p, points_per_mesh=64, fault=damage)
    lower = pitted.stiffness_n_m < healthy.stiffness_n_m
    assert np.all(pitted.faulty_in_contact[lower])  # lower only while tooth 0 is in contact
    assert np.all(pitted.stiffness_n_m <= healthy.stiffness_n_m)


@pytest.mark.analytic
def test_a_missing_tooth_leaves_the_mesh_without_stiffness_in_its_single_contact_zone():
    p = parey_2006_pair()
    healthy = mesh_stiffness_curve(p, points_per_mesh=64)
    missing = mesh_stiffness_curve(p, points_per_mesh=64, fault=MissingTooth(0))
    alone = missing.faulty_in_contact & (healthy.n_in_contact == 1)
    assert alone.any()
    assert np.all(missing.stiffness_n_m[alone] == 0.0)
    # in double contact the other pair remains: the mesh keeps the neighbour's stiffness
    both = missing.faulty_in_contact & (healthy.n_in_contact == 2)
    assert np.all((missing.stiffness_n_m[both] > 0) & (missing.stiffness_n_m[both] < healthy.stiffness_n_m[both]))


@pytest.mark.analytic
def test_the_ring_tooth_is_loaded_at_its_pitch_radius_at_the_pitch_point():
    """An internal gear's tooth gets the external fit at its load position mirrored about the pitch circle: at
    the pitch point both mirror and true radius are the pitch radius, so the pair is symmetric there."""
    from gearfault.gears.examples import thesis_rig_gearset
    from gearfault.gears.mesh_line import planetary_mesh_line
    from gearfault.gears.mesh_stiffness import tooth_stiffness_per_width

    line = planetary_mesh_line(thesis_rig_gearset(), "planet_ring", face_width_m=0.02)
    s_p = line.pitch_point_m
    assert line.contact_radii(s_p)[1] == pytest.approx(line.pitch_radius(2), rel=1e-12)
    f = line.face_width_m
    k1 = f * tooth_stiffness_per_width(
        line.pitch_radius(1), n_teeth=line.n_teeth_pinion, pitch_radius_m=line.pitch_radius(1), module_m=line.module_m
    )
    k2 = f * tooth_stiffness_per_width(
        line.pitch_radius(2), n_teeth=line.n_teeth_gear, pitch_radius_m=line.pitch_radius(2), module_m=line.module_m
    )
    kh = f * hertz_stiffness_per_width(line.youngs_modulus_pa, line.poisson_ratio)
    assert pair_stiffness(line, s_p) == pytest.approx(1 / (1 / k1 + 1 / k2 + 1 / kh), rel=1e-12)


@pytest.mark.badinput
def test_tooth_fault_inputs():
    p = parey_2006_pair()
    with pytest.raises(InputError, match="radius_to_m = 1 mm: must exceed radius_from_m = 2 mm"):
        SurfaceDamage(width_m=1e-3, radius_from_m=2e-3, radius_to_m=1e-3)
    with pytest.raises(InputError, match="wider than the face"):
        faulty_pair_stiffness(p, np.array([p.pitch_point_m]), SurfaceDamage(1.0, 0.01, 0.2))
    with pytest.raises(InputError, match="root crack is modelled on an external tooth"):
        faulty_pair_stiffness(p, np.array([p.pitch_point_m]), ToothCrack(0.2), gear=2)
    with pytest.raises(InputError, match="faulty tooth = 25: must be below the pinion tooth count 20"):
        mesh_stiffness_curve(p, fault=MissingTooth(25))

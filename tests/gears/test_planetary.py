"""badinput + analytic: construction and validation of PlanetaryGearSet."""

import dataclasses
import math

import pytest

from gearfault.core.errors import GeometryError, InputError
from gearfault.gears import PlanetaryGearSet
from gearfault.gears.examples import thesis_rig_gearset, thesis_simulation_gearset
from gearfault.gears.geometry import inverse_involute, involute, thickness_at_radius


def _base(**kw):
    p = dict(n_teeth_sun=28, n_teeth_planet=36, n_teeth_ring=100, n_planets=4)
    p.update(kw)
    return PlanetaryGearSet.from_module(module_m=2e-3, pressure_angle_rad=math.radians(20), **p)


@pytest.mark.badinput
@pytest.mark.parametrize(
    ("key", "value", "match"),
    [
        ("n_teeth_sun", 0, r"n_teeth_sun = 0: must be an integer >= 3"),
        ("n_teeth_planet", -5, r"n_teeth_planet = -5: must be an integer >= 3"),
        ("n_teeth_ring", 100.5, r"n_teeth_ring = 100.5 \(float\): must be an integer"),
        ("n_teeth_sun", "28", r"n_teeth_sun = '28' \(str\): must be an integer"),
    ],
)
def test_bad_tooth_counts(key, value, match):
    g = thesis_simulation_gearset()
    with pytest.raises(InputError, match=match):
        dataclasses.replace(g, **{key: value})


@pytest.mark.badinput
@pytest.mark.parametrize("n", [0, 1, 2])
def test_fewer_than_three_planets(n):
    with pytest.raises(InputError, match=rf"n_planets = {n}: must be an integer >= 3"):
        thesis_simulation_gearset(n_planets=n)


@pytest.mark.badinput
@pytest.mark.parametrize("deg", [0.0, -3.0, 45.0, 60.0])
def test_pressure_angle_outside_range(deg):
    with pytest.raises(InputError, match=r"pressure_angle_sun \(deg\) = .*open interval \(0, 45\) deg"):
        thesis_simulation_gearset(pressure_angle_sun_rad=math.radians(deg))


@pytest.mark.badinput
@pytest.mark.parametrize("key", ["base_radius_sun_m", "tip_radius_ring_m"])
@pytest.mark.parametrize("value", [0.0, -0.01])
def test_non_positive_radius(key, value):
    with pytest.raises(InputError, match=rf"{key} = .*must be > 0"):
        thesis_simulation_gearset(**{key: value})


@pytest.mark.badinput
def test_tip_inside_base_circle():
    with pytest.raises(GeometryError, match=r"tip_radius_sun_m = 25\.0000 mm: must exceed base_radius_sun_m"):
        thesis_simulation_gearset(tip_radius_sun_m=25.0e-3)


@pytest.mark.badinput
def test_base_pitch_mismatch():
    with pytest.raises(GeometryError, match=r"base pitch of the sun .* differs"):
        thesis_simulation_gearset(base_radius_sun_m=27.0e-3, base_radius_ring_m=92.4e-3)


@pytest.mark.badinput
def test_fixed_equals_input():
    with pytest.raises(InputError, match="input_member = 'ring': must differ from fixed_member"):
        thesis_simulation_gearset(input_member="ring")


@pytest.mark.badinput
def test_unknown_member():
    with pytest.raises(InputError, match="fixed_member = 'housing': must be one of"):
        thesis_simulation_gearset(fixed_member="housing")


@pytest.mark.badinput
def test_rig_is_not_concentric_with_standard_gears():
    """23/24/73: Z_s + 2 Z_p = 71 != 73 -- the error says which condition and by how much."""
    with pytest.raises(GeometryError, match=r"not concentric: .*47\.0000 mm, ring-planet 49\.0000 mm.*2\.0000 mm"):
        dataclasses.replace(thesis_rig_gearset(allow_nonconcentric=True), allow_nonconcentric=False)


@pytest.mark.badinput
def test_simulation_set_cannot_be_assembled():
    with pytest.raises(GeometryError, match=r"cannot be assembled.*128/3 = 42\.6667 must be an integer"):
        thesis_simulation_gearset(allow_unassemblable=False)


@pytest.mark.badinput
def test_planet_angles_wrong_length():
    with pytest.raises(InputError, match="one per planet"):
        thesis_simulation_gearset(planet_angles_rad=(0.0, 1.0))


def test_rig_profile_shift_makes_it_concentric():
    g = thesis_rig_gearset()
    assert abs(g.concentricity_error_m) < 1e-12
    assert g.centre_distance_sun_planet_m == pytest.approx(0.049, rel=1e-12)
    assert math.degrees(g.pressure_angle_ring_rad) == pytest.approx(20.0, rel=1e-12)
    assert g.contact_ratio_sun_planet > 1.0
    assert g.contact_ratio_ring_planet > 1.0


def test_rig_nonconcentric_flag_accepts_standard_gears():
    g = thesis_rig_gearset(allow_nonconcentric=True)
    assert g.concentricity_error_m == pytest.approx(-2.0e-3, rel=1e-9)


@pytest.mark.analytic
def test_from_module_standard_set_is_standard():
    """Z_r = Z_s + 2 Z_p with standard gears: no shift, both meshes at the standard angle."""
    g = PlanetaryGearSet.from_module(
        n_teeth_sun=20,
        n_teeth_planet=30,
        n_teeth_ring=80,
        n_planets=4,
        module_m=3e-3,
        pressure_angle_rad=math.radians(20),
    )
    assert math.degrees(g.pressure_angle_sun_rad) == pytest.approx(20.0, abs=1e-12)
    assert g.tip_radius_sun_m == pytest.approx(3e-3 * 11, rel=1e-12)
    # Standard tooth: half the pitch on the reference circle.
    s = thickness_at_radius(g.planet_base_thickness_m, g.base_radius_planet_m, 45e-3)
    assert s == pytest.approx(math.pi * 3e-3 / 2, rel=1e-12)


@pytest.mark.analytic
def test_inverse_involute_roundtrip():
    for deg in (5.0, 14.5, 20.0, 25.66, 40.0):
        a = math.radians(deg)
        assert inverse_involute(involute(a)) == pytest.approx(a, rel=1e-12)


def test_frozen():
    g = thesis_simulation_gearset()
    with pytest.raises(dataclasses.FrozenInstanceError):
        g.n_planets = 4  # type: ignore[misc]


def test_equal_spacing_default():
    g = _base()
    assert g.equally_spaced
    assert g.planet_angles == pytest.approx((0, math.pi / 2, math.pi, 3 * math.pi / 2))

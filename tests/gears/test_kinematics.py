"""analytic + literature + badinput: planetary kinematics and the thesis's printed constants."""

import dataclasses
import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gearfault.core.errors import InputError
from gearfault.gears import PlanetaryGearSet, kinematics
from gearfault.gears.examples import compare_printed_constants, thesis_rig_gearset, thesis_simulation_gearset
from gearfault.gears.kinematics import planet_rotation_relative_to_carrier
from gearfault.gears.phasing import TABLE_3_4_PLANET_ROTATION


@pytest.mark.analytic
@settings(max_examples=200, deadline=None)
@given(
    zs=st.integers(12, 60),
    zp=st.integers(12, 60),
    n=st.integers(3, 7),
    speed=st.floats(0.1, 200.0),
    fixed=st.sampled_from(["ring", "sun", "carrier"]),
)
def test_kinematic_identities(zs, zp, n, speed, fixed):
    """f_m = Z_r |f_r - f_c| = Z_s |f_s - f_c| = Z_p |f_p/c| for every arrangement (Willis)."""
    zr = zs + 2 * zp
    inp = "sun" if fixed != "sun" else "carrier"
    g = PlanetaryGearSet.from_module(
        n_teeth_sun=zs,
        n_teeth_planet=zp,
        n_teeth_ring=zr,
        n_planets=n,
        module_m=2e-3,
        pressure_angle_rad=math.radians(20),
        fixed_member=fixed,
        input_member=inp,
        allow_unassemblable=True,
    )
    k = kinematics(g, **{f"{inp}_speed_hz": speed})
    fm = k.mesh_frequency_hz
    assert fm == pytest.approx(zr * abs(k.ring_speed_hz - k.carrier_speed_hz), rel=1e-12)
    assert fm == pytest.approx(zs * abs(k.sun_speed_hz - k.carrier_speed_hz), rel=1e-12)
    assert fm == pytest.approx(zp * abs(k.planet_speed_rel_carrier_hz), rel=1e-12)
    assert {"sun": k.sun_speed_hz, "carrier": k.carrier_speed_hz, "ring": k.ring_speed_hz}[fixed] == 0.0
    # Willis: Z_s f_s + Z_r f_r = (Z_s + Z_r) f_c
    assert zs * k.sun_speed_hz + zr * k.ring_speed_hz == pytest.approx((zs + zr) * k.carrier_speed_hz, abs=1e-9 * fm)


@pytest.mark.literature
def test_thesis_simulation_mesh_frequency():
    """ERRATA E-K-1: 360 rpm sun on 28/36/100 gives f_c = 1.3125 Hz and f_m = 131.25 Hz (not 600 Hz)."""
    k = kinematics(thesis_simulation_gearset(), sun_speed_hz=6.0)
    assert abs(k.carrier_speed_hz) == pytest.approx(1.3125, rel=1e-12)
    assert k.mesh_frequency_hz == pytest.approx(131.25, rel=1e-12)
    assert k.sun_fault_hz == pytest.approx(14.0625, rel=1e-12)
    assert abs(k.planet_speed_rel_carrier_hz) == pytest.approx(3.6458333, rel=1e-6)
    assert k.carrier_period_s == pytest.approx(0.7619, rel=1e-4)
    assert k.mesh_order_carrier == pytest.approx(100.0, rel=1e-12)


@pytest.mark.literature
@pytest.mark.parametrize(
    ("member", "speed", "fs", "fc", "fm", "fpc", "fpabs", "sun", "planet1", "ring"),
    [
        # REFERENCE-signals.md section 2.1 (values to the printed precision)
        ("carrier", 438.09 / 73, 25.05, 6.001, 438.09, 18.25, 12.25, 57.14, 18.25, 18.00),
        ("sun", 23.33, 23.33, 5.590, 408.03, 17.00, 11.41, 53.22, 17.00, 16.77),
        ("carrier", 5.98, 24.96, 5.980, 436.54, 18.19, 12.21, 56.94, 18.19, 17.94),
        ("sun", 25.0, 25.00, 5.990, 437.24, 18.22, 12.23, 57.03, 18.22, 17.97),
    ],
)
def test_rig_frequencies(member, speed, fs, fc, fm, fpc, fpabs, sun, planet1, ring):
    k = kinematics(thesis_rig_gearset(), **{f"{member}_speed_hz": speed})
    got = (
        abs(k.sun_speed_hz),
        abs(k.carrier_speed_hz),
        k.mesh_frequency_hz,
        abs(k.planet_speed_rel_carrier_hz),
        abs(k.planet_speed_abs_hz),
        k.sun_fault_hz,
        k.planet_fault_one_side_hz,
        k.ring_fault_hz,
    )
    assert got == pytest.approx((fs, fc, fm, fpc, fpabs, sun, planet1, ring), abs=0.006)
    assert k.planet_fault_both_sides_hz == pytest.approx(2 * k.planet_fault_one_side_hz)
    assert k.planet_pass_hz == pytest.approx(k.ring_fault_hz)  # ring fixed
    # The ratio the thesis misprints as 4.04 (E-K-3)
    assert abs(k.planet_speed_rel_carrier_hz / k.carrier_speed_hz) == pytest.approx(73 / 24, rel=1e-12)


@pytest.mark.analytic
def test_hunting_periods():
    rig = kinematics(thesis_rig_gearset(), carrier_speed_hz=6.0)
    assert rig.hunting_period_planet_fault_carrier_revs == 24  # Z_p/gcd(24, 73)
    assert rig.hunting_period_sun_fault_carrier_revs == 23
    sim = kinematics(thesis_simulation_gearset(), sun_speed_hz=6.0)
    assert sim.hunting_period_planet_fault_carrier_revs == 9  # 36/gcd(36, 100) = 36/4
    assert sim.hunting_period_sun_fault_carrier_revs == 7  # 28/gcd(28, 100) = 28/4


@pytest.mark.analytic
def test_planet_fault_drift_per_revolution():
    """The faulty planet tooth meets the ring 4.93 deg earlier each carrier revolution (ERRATA, ch. 4-7)."""
    k = kinematics(thesis_rig_gearset(), carrier_speed_hz=6.0)
    contacts_per_rev = abs(k.planet_speed_rel_carrier_hz / k.carrier_speed_hz)
    # Three contacts take 3/3.0417 of a revolution: the fourth comes 4.93 deg of carrier angle early.
    assert 360.0 * (1 - 3 / contacts_per_rev) == pytest.approx(4.93, abs=0.01)


@pytest.mark.literature
def test_table_3_4_planet_rotation_from_kinematics():
    """The planet sense printed in Table 3.4 follows from the kinematics for all 12 arrangements."""
    g = thesis_simulation_gearset()
    for (fixed, inp, direction), expected in TABLE_3_4_PLANET_ROTATION.items():
        gg = dataclasses.replace(g, fixed_member=fixed, input_member=inp, input_direction=direction)
        assert planet_rotation_relative_to_carrier(gg) == expected, (fixed, inp, direction)


@pytest.mark.literature
def test_printed_constants_flags():
    """Each constant printed in the thesis beside the computed value; the inconsistent ones are flagged."""
    rows = {r.key: r for r in compare_printed_constants()}
    inconsistent = {k for k, r in rows.items() if not r.consistent}
    assert inconsistent == {
        "sim_mesh_frequency",
        "rig_sun_speed",
        "rig_planet_speed",
        "ch7_planet_speed",
        "ch7_planet_to_carrier",
        "rig_ring_teeth_concentric",
        "rig_planet_pitch_radius",
        "rig_ring_pitch_radius",
    }
    assert rows["sim_mesh_frequency"].computed == pytest.approx(131.25)
    assert rows["ch7_planet_speed"].computed == pytest.approx(18.19, abs=0.005)
    assert rows["ch7_planet_to_carrier"].computed == pytest.approx(3.0417, abs=1e-4)
    assert rows["rig_mesh_frequency"].is_reference
    assert all(r.errata for r in rows.values() if not r.consistent)


@pytest.mark.badinput
def test_exactly_one_speed():
    g = thesis_rig_gearset()
    with pytest.raises(InputError, match="give exactly one of"):
        kinematics(g, sun_speed_hz=25.0, carrier_speed_hz=6.0)
    with pytest.raises(InputError, match="give exactly one of"):
        kinematics(g)


@pytest.mark.badinput
def test_speed_of_fixed_member():
    with pytest.raises(InputError, match="ring is the fixed member"):
        kinematics(thesis_rig_gearset(), ring_speed_hz=1.0)


@pytest.mark.badinput
@pytest.mark.parametrize("speed", [0.0, -6.0, math.nan])
def test_non_positive_speed(speed):
    with pytest.raises(InputError, match="carrier_speed_hz"):
        kinematics(thesis_rig_gearset(), carrier_speed_hz=speed)

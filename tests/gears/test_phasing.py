"""literature + analytic + crosscheck: mesh phasing (Parker & Lin 2004; thesis Tables 3.4-3.6)."""

import dataclasses
import math

import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from gearfault.core.errors import GeometryError, InputError
from gearfault.gears import PlanetaryGearSet, all_configurations, mesh_phasing
from gearfault.gears.examples import thesis_rig_gearset, thesis_simulation_gearset
from gearfault.gears.phasing import contact_geometry, wrap01


@pytest.mark.literature
def test_table_3_6_planet_phases(literature):
    ref = literature("thesis_table_3_6")
    r = mesh_phasing(thesis_simulation_gearset())
    assert r.planet_rotation == "ccw"
    assert r.progression == "B->E"
    assert r.gamma_sn == pytest.approx(ref["gamma_sn"], abs=1e-9)
    assert r.gamma_rn == pytest.approx(ref["gamma_rn"], abs=1e-9)


@pytest.mark.literature
def test_thesis_variant_reproduces_printed_gamma_rs(literature):
    """E-MP-2: the printed -0.2811 = sun base pitch + the thesis's (wrong) sign."""
    ref = literature("thesis_table_3_6")
    r = mesh_phasing(thesis_simulation_gearset(), variant="thesis")
    assert r.gamma_rs == pytest.approx(ref["gamma_rs_printed"], abs=5e-5)
    assert r.base_pitch_member == "sun"


@pytest.mark.literature
def test_contact_lengths_of_table_3_5():
    """Eqs 3.62-3.69 on the Table 3.5 data (REFERENCE-dynamics section 2.2, independently reproduced)."""
    geo = contact_geometry(thesis_simulation_gearset())
    mm = {k: getattr(geo, k) * 1e3 for k in ("b1e1_m", "b1p1_m", "o1o2_m", "b2e2_m", "b2p2_m", "p1p2_m", "q2b2_m")}
    assert mm == pytest.approx(
        {
            "b1e1_m": 9.2810,
            "b1p1_m": 4.7759,
            "o1o2_m": 64.0098,
            "b2e2_m": 10.3095,
            "b2p2_m": 5.5336,
            "p1p2_m": 104.5930,
            "q2b2_m": 93.3522,
        },
        abs=6e-5,
    )
    g = thesis_simulation_gearset()
    assert g.contact_ratio_sun_planet == pytest.approx(1.626, abs=5e-4)
    assert g.contact_ratio_ring_planet == pytest.approx(1.806, abs=5e-4)


@pytest.mark.literature
@pytest.mark.parametrize(("pitch", "expected"), [("sun", 0.28112), ("planet", 0.3264), ("ring", 0.3137)])
def test_gamma_rs_depends_on_the_base_pitch(pitch, expected):
    r = mesh_phasing(thesis_simulation_gearset(), base_pitch=pitch)
    assert abs(r.gamma_rs) == pytest.approx(expected, abs=1e-4)
    assert r.q3_before_p2  # B2Q3 < B2P2 in every variant: the sign is positive


@pytest.mark.crosscheck
def test_two_routes_agree_on_thesis_sets():
    for g in (thesis_simulation_gearset(), thesis_rig_gearset()):
        r = mesh_phasing(g)
        assert r.routes_agree, (g.name, r.gamma_rs, r.gamma_rs_tooth_angle)
    assert mesh_phasing(thesis_simulation_gearset()).gamma_rs == pytest.approx(0.3264, abs=1e-4)


@pytest.mark.analytic
def test_standard_planet_gives_one_half():
    """A standard planet tooth (half the circular pitch) and an even Z_p give gamma_rs = 0.5 (E-MP-4)."""
    g = thesis_simulation_gearset()
    r_w = g.base_radius_planet_m / math.cos(g.pressure_angle_sun_rad)
    from gearfault.gears.geometry import base_thickness_from_pitch

    tb = base_thickness_from_pitch(math.pi * r_w / 36, r_w, g.pressure_angle_sun_rad)
    assert tb * 1e3 == pytest.approx(4.7165, abs=5e-4)
    r = mesh_phasing(dataclasses.replace(g, planet_base_thickness_m=tb))
    assert wrap01(r.gamma_rs) == pytest.approx(0.5, abs=1e-9)
    assert r.routes_agree


@pytest.mark.property
@settings(max_examples=150, deadline=None)
@given(
    zs=st.integers(14, 50),
    zp=st.integers(14, 50),
    shift=st.floats(-0.3, 0.6),
    alpha_deg=st.floats(17.0, 25.0),
    xp=st.floats(-0.3, 0.5),
)
def test_geometric_and_tooth_angle_routes_agree(zs, zp, shift, alpha_deg, xp):
    """With the planet base pitch, eqs 3.62-3.70 equal the flank-angle formula mod 1 for any geometry."""
    m = 2e-3
    zr = zs + 2 * zp
    a0 = m * (zs + zp) / 2
    try:
        g = PlanetaryGearSet.from_module(
            n_teeth_sun=zs,
            n_teeth_planet=zp,
            n_teeth_ring=zr,
            n_planets=3,
            module_m=m,
            pressure_angle_rad=math.radians(alpha_deg),
            centre_distance_m=a0 + shift * m,
            profile_shift_planet=xp,
            allow_unassemblable=True,
        )
    except GeometryError:
        assume(False)
    r = mesh_phasing(g)
    assert r.routes_agree
    assert -1.0 < r.gamma_rs < 1.0


@pytest.mark.analytic
def test_per_planet_gamma_rs_when_assembly_fails():
    """28/36/100: gamma_rs^(n) = gamma_rs^(1) + (Z_s + Z_r) psi_n / 2 pi (planets ccw), per planet."""
    r = mesh_phasing(thesis_simulation_gearset(), variant="thesis")
    assert [wrap01(x) for x in r.gamma_rs_per_planet] == pytest.approx([0.7189, 0.3855, 0.0522], abs=1e-4)
    r = mesh_phasing(thesis_simulation_gearset())
    assert r.gamma_rs_per_planet == pytest.approx([0.3264, 0.9931, 0.6597], abs=1e-4)
    # gamma_rn != gamma_sn here (the thesis claims equality)
    diffs = [wrap01(a - b) for a, b in zip(r.gamma_rn, r.gamma_sn, strict=True)]
    assert diffs == pytest.approx([0.0, 2 / 3, 1 / 3], abs=1e-9)


@pytest.mark.analytic
def test_assemblable_set_has_one_gamma_rs():
    r = mesh_phasing(thesis_rig_gearset())
    assert len(set(round(x, 12) for x in r.gamma_rs_per_planet)) == 1


@pytest.mark.analytic
def test_all_twelve_configurations():
    rs = all_configurations(thesis_simulation_gearset())
    assert len(rs) == 12
    for r in rs:
        sgn = 1 if r.planet_rotation == "cw" else -1
        expected = [sgn * 28 * k / 3 - math.trunc(sgn * 28 * k / 3) for k in range(3)]
        assert r.gamma_sn == pytest.approx(expected, abs=1e-9)
        assert r.progression in ("B->E", "E->B")
    # gamma_rs does not depend on the arrangement (thesis section 3.2.2.3)
    assert len({round(r.gamma_rs, 12) for r in rs}) == 1


@pytest.mark.badinput
def test_unknown_base_pitch():
    with pytest.raises(InputError, match="base_pitch = 'carrier'"):
        mesh_phasing(thesis_simulation_gearset(), base_pitch="carrier")


def test_unknown_thickness_gives_nan_tooth_angle():
    r = mesh_phasing(thesis_simulation_gearset(planet_base_thickness_m=None))
    assert math.isnan(r.gamma_rs_tooth_angle)
    assert not r.routes_agree

"""literature + analytic: the Lin & Parker (1999) model and its modal analysis."""

import math

import numpy as np
import pytest
import scipy.linalg

from gearfault.core.errors import InputError
from gearfault.dynamics import LinParkerModel, lin_parker_1999_example, modal_analysis
from gearfault.dynamics.reference import LIN_PARKER_1999_TABLE_2


@pytest.mark.literature
@pytest.mark.parametrize("n", [3, 4, 5])
def test_lin_parker_table_2(literature, n):
    """Every published frequency within 0.1 % (the required tolerance; N = 3 actually agrees to 0.005 %)."""
    ref = literature("lin_parker_1999_table2")["frequencies"][str(n)]
    res = modal_analysis(lin_parker_1999_example(n))
    for kind in ("rotational", "translational", "planet"):
        ours = res.of_type(kind)
        assert ours.size == len(ref[kind]), kind
        expected = np.asarray(ref[kind])
        assert ours[expected == 0] == pytest.approx(0.0, abs=1e-6)
        assert ours[expected > 0] == pytest.approx(expected[expected > 0], rel=1e-3), kind
    if n == 3:
        assert res.of_type("rotational")[1:] == pytest.approx(ref["rotational"][1:], rel=5e-5)
        assert res.of_type("translational") == pytest.approx(ref["translational"], rel=5e-5)


def test_library_table_matches_literature_file(literature):
    ref = literature("lin_parker_1999_table2")["frequencies"]
    for n, table in LIN_PARKER_1999_TABLE_2.items():
        for kind, values in table.items():
            assert list(values) == ref[str(n)][kind]


@pytest.mark.analytic
@pytest.mark.parametrize("n", [3, 4, 5, 6, 7])
def test_multiplicity_structure(n):
    """6 rotational (m=1), 6 translational pairs (m=2), 3 planet modes of multiplicity N-3."""
    res = modal_analysis(lin_parker_1999_example(n))
    kinds = np.array(res.mode_type)
    assert set(kinds) <= {"rotational", "translational", "planet"}
    assert np.sum(kinds == "rotational") == 6
    assert np.sum(kinds == "translational") == 12
    assert np.sum(kinds == "planet") == 3 * (n - 3)
    assert np.all(res.multiplicity[kinds == "rotational"] == 1)
    assert np.all(res.multiplicity[kinds == "translational"] == 2)
    if n > 3:
        assert np.all(res.multiplicity[kinds == "planet"] == n - 3)


@pytest.mark.analytic
@pytest.mark.parametrize("n", [4, 5, 6, 9])
def test_planet_modes_equal_clamped_single_planet(n):
    """In planet modes the central members are at rest, so their frequencies are those of one planet
    with carrier, ring and sun clamped -- a 3x3 problem independent of N."""
    model = lin_parker_1999_example(n)
    a_s, a_r = model.pressure_angle_sun_rad, model.pressure_angle_ring_rad
    ks, kr, kp = model.mesh_stiffness_sun_n_m, model.mesh_stiffness_ring_n_m, model.bearing_stiffness_planet_n_m
    bs = np.array([-math.sin(a_s), -math.cos(a_s), 1.0])
    br = np.array([math.sin(a_r), -math.cos(a_r), -1.0])
    k = ks * np.outer(bs, bs) + kr * np.outer(br, br) + kp * np.diag([1.0, 1.0, 0.0])
    m = np.diag([model.mass_planet_kg, model.mass_planet_kg, model.inertia_planet_kg])
    f = np.sqrt(scipy.linalg.eigh(k, m, eigvals_only=True)) / (2 * np.pi)
    assert modal_analysis(model).of_type("planet") == pytest.approx(np.sort(f), rel=1e-9)


@pytest.mark.analytic
@pytest.mark.parametrize("n", [3, 4, 5])
def test_one_rigid_body_mode_and_psd_stiffness(n):
    model = lin_parker_1999_example(n)
    k = model.stiffness_matrix()
    assert np.array_equal(k, k.T)
    eig = np.linalg.eigvalsh(k)
    assert eig.min() > -1e-6 * eig.max()
    res = modal_analysis(model)
    assert np.sum(res.frequencies_hz == 0.0) == 1
    # The rigid mode: carrier, sun and planets turn together, nothing translates.
    assert res.mode_type[0] == "rotational"


@pytest.mark.analytic
def test_shapes_are_mass_normalised():
    model = lin_parker_1999_example(4)
    res = modal_analysis(model)
    phi, m, k = res.shapes, model.mass_matrix(), model.stiffness_matrix()
    assert phi.T @ m @ phi == pytest.approx(np.eye(model.n_dof), abs=1e-9)
    omega2 = (2 * np.pi * res.frequencies_hz) ** 2
    assert phi.T @ k @ phi == pytest.approx(np.diag(omega2), abs=1e-6 * omega2.max())


@pytest.mark.literature
def test_conventions_matter():
    """REFERENCE-dynamics 1.4: the same tilt on both meshes or k_c = 0 break the agreement."""
    import dataclasses

    base = lin_parker_1999_example(3)
    no_kc = dataclasses.replace(base, bearing_stiffness_carrier_n_m=0.0)
    f = modal_analysis(no_kc).of_type("translational")
    assert abs(f[0] / 743.2 - 1) > 0.01
    free_ring = dataclasses.replace(base, torsional_stiffness_ring_n_m=0.0)
    assert np.sum(modal_analysis(free_ring).frequencies_hz == 0.0) == 2


@pytest.mark.badinput
@pytest.mark.parametrize(
    ("key", "value", "match"),
    [
        ("mass_sun_kg", 0.0, "mass_sun_kg = 0.0: must be > 0"),
        ("inertia_planet_kg", -1.0, "inertia_planet_kg = -1.0: must be > 0"),
        ("mesh_stiffness_sun_n_m", 0.0, "mesh_stiffness_sun_n_m = 0.0: must be > 0"),
        ("bearing_stiffness_sun_n_m", -5.0, "bearing_stiffness_sun_n_m = -5.0: must be >= 0"),
        ("n_planets", 2, "n_planets = 2: must be an integer >= 3"),
        ("pressure_angle_ring_rad", 1.0, r"pressure_angle_ring \(deg\) = 57.2958 deg"),
    ],
)
def test_bad_model_parameters(key, value, match):
    import dataclasses

    with pytest.raises(InputError, match=match):
        dataclasses.replace(lin_parker_1999_example(3), **{key: value})


def test_model_is_frozen_dataclass():
    assert LinParkerModel.__dataclass_params__.frozen  # type: ignore[attr-defined]

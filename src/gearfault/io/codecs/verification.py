"""Codecs of the verification artefacts: the kinematics of each gear set beside the constants the thesis prints, the
Lin & Parker (1999) modal table, and the mesh phasing (Parker & Lin 2004) of every arrangement.

These artefacts are tables: each record holds one array per column, and the layouts below name each column's
variable, dimensions, units and meaning.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields
from typing import Any

import numpy as np
import xarray as xr

from gearfault.core.typing import FloatArray
from gearfault.io.codecs._codec import Codec, Layout, Provenance, Var, attrs, var
from gearfault.io.schemas import SCHEMA_KINEMATICS, SCHEMA_MODAL, SCHEMA_PHASING

__all__ = [
    "KINEMATICS",
    "MESH_PHASING",
    "MODAL_TABLE",
    "KinematicsArtefact",
    "MeshPhasingArtefact",
    "ModalTableArtefact",
]

FLAG = {"flag_values": np.array([0, 1], dtype=np.int8), "flag_meanings": "false true"}


def _flag(name: str, dims: str | tuple[str, ...], long_name: str | None = None) -> Var:
    return Var(name, dims, "1", long_name, flag=True, extra=FLAG)


def _text(name: str, dims: str | tuple[str, ...], long_name: str | None = None, **kw: Any) -> Var:
    return Var(name, dims, "1", long_name, dtype=object, **kw)


def _record(cls: type, ds: xr.Dataset, layout: Layout, provenance: Provenance, **more: Any) -> Any:
    """A record of ``cls`` from a layout's fields (object columns as str), ``more`` and the provenance."""
    values = layout.decode(ds)
    for f in fields(cls):
        v = values.get(f.name)
        if isinstance(v, np.ndarray) and v.dtype == object:
            values[f.name] = v.astype(str)
    return cls(**values, **more, provenance=provenance)


# ------------------------------------------------------------------------------------------------ kinematics
#: The kinematic quantities of each gear set (fields of :class:`gearfault.gears.kinematics.KinematicsResult`).
KINEMATIC_QUANTITIES: dict[str, tuple[str, str]] = {
    "sun_speed_hz": ("Hz", "sun speed (signed, counter-clockwise positive)"),
    "carrier_speed_hz": ("Hz", "carrier speed (signed)"),
    "ring_speed_hz": ("Hz", "ring speed (signed)"),
    "planet_speed_rel_carrier_hz": ("Hz", "planet speed relative to the carrier (signed)"),
    "planet_speed_abs_hz": ("Hz", "absolute planet speed (signed)"),
    "mesh_frequency_hz": ("Hz", "mesh frequency Z_r |f_r - f_c|"),
    "sun_fault_hz": ("Hz", "sun local-fault frequency N |f_s - f_c|"),
    "planet_fault_one_side_hz": ("Hz", "planet local-fault frequency, one flank side, f_m / Z_p"),
    "planet_fault_both_sides_hz": ("Hz", "planet local-fault frequency, sun and ring sides, 2 f_m / Z_p"),
    "ring_fault_hz": ("Hz", "ring local-fault frequency N |f_r - f_c|"),
    "planet_pass_hz": ("Hz", "planet-pass frequency past a housing-fixed sensor, N |f_c|"),
    "mesh_period_s": ("s", "mesh period"),
    "carrier_period_s": ("s", "carrier revolution period"),
    "mesh_order_carrier": ("1", "mesh frequency in carrier orders"),
    "hunting_period_planet_fault_carrier_revs": (
        "1",
        "hunting period of a planet fault, Z_p/gcd(Z_p, Z_r), carrier revolutions",
    ),
    "hunting_period_sun_fault_carrier_revs": (
        "1",
        "hunting period of a sun fault, Z_s/gcd(Z_s, Z_r), carrier revolutions",
    ),
    "concentricity_error_m": ("m", "sun-planet minus ring-planet operating centre distance"),
    "assembly_ratio": ("1", "(Z_s + Z_r)/N; an integer when equally spaced planets can be assembled"),
}


@dataclass(frozen=True)
class KinematicsArtefact:
    """Speeds and characteristic frequencies of each gear set, and every kinematic constant the thesis prints
    beside the value computed from the tooth numbers.

    Attributes
    ----------
    gearset : ndarray of str
    quantities : dict of str to ndarray
        Each of :data:`KINEMATIC_QUANTITIES` per gear set.
    n_teeth_sun, n_teeth_planet, n_teeth_ring, n_planets : ndarray of int
    assemblable, concentric : ndarray of bool
    contact_ratio_sun_planet, contact_ratio_ring_planet : ndarray
    printed : ndarray of str
        The printed constants' keys.
    printed_gearset, printed_quantity, printed_where, printed_unit : ndarray of str
    printed_value, computed_value, relative_difference : ndarray
    consistent, is_reference : ndarray of bool
    errata_id, explanation : ndarray of str
    errata : str
    n_inconsistent_printed : int
    """

    gearset: np.ndarray
    quantities: dict[str, FloatArray]
    n_teeth_sun: np.ndarray
    n_teeth_planet: np.ndarray
    n_teeth_ring: np.ndarray
    n_planets: np.ndarray
    assemblable: np.ndarray
    concentric: np.ndarray
    contact_ratio_sun_planet: FloatArray
    contact_ratio_ring_planet: FloatArray
    printed: np.ndarray
    printed_gearset: np.ndarray
    printed_quantity: np.ndarray
    printed_where: np.ndarray
    printed_unit: np.ndarray
    printed_value: FloatArray
    computed_value: FloatArray
    relative_difference: FloatArray
    consistent: np.ndarray
    is_reference: np.ndarray
    errata_id: np.ndarray
    explanation: np.ndarray
    errata: str
    n_inconsistent_printed: int
    provenance: Provenance | None = field(default=None, compare=False)

    def of(self, gearset: str, quantity: str) -> float:
        """One kinematic quantity of one gear set."""
        return float(self.quantities[quantity][list(self.gearset).index(gearset)])


_MIXED = "mixed: see printed_unit"
_KINEMATICS = Layout(
    variables=(
        *(
            Var(k, "gearset", "1", dtype=np.int32)
            for k in ("n_teeth_sun", "n_teeth_planet", "n_teeth_ring", "n_planets")
        ),
        _flag("assemblable", "gearset"),
        _flag("concentric", "gearset"),
        Var("contact_ratio_sun_planet", "gearset", "1"),
        Var("contact_ratio_ring_planet", "gearset", "1"),
        _text("printed_gearset", "printed"),
        _text("printed_quantity", "printed"),
        _text("printed_where", "printed"),
        _text("printed_unit", "printed"),
        Var("printed_value", "printed", _MIXED, "value printed in the thesis"),
        Var("computed_value", "printed", _MIXED, "value computed by gearfault"),
        Var("relative_difference", "printed", "1"),
        _flag("consistent", "printed"),
        _flag("is_reference", "printed"),
        _text("errata_id", "printed"),
        _text("explanation", "printed"),
    ),
    coords=(
        _text("gearset", "gearset", "gear set name"),
        _text("printed", "printed", "constant printed in the thesis"),
    ),
    attributes=attrs("errata", ("n_inconsistent_printed", int)),
)


def kinematics_to_dataset(k: KinematicsArtefact) -> xr.Dataset:
    ds = _KINEMATICS.encode(k)
    for name, (unit, long_name) in KINEMATIC_QUANTITIES.items():
        ds[name] = var(np.asarray(k.quantities[name], dtype=float), "gearset", unit, long_name)
    return ds


def kinematics_from_dataset(ds: xr.Dataset, provenance: Provenance) -> KinematicsArtefact:
    return _record(
        KinematicsArtefact,
        ds,
        _KINEMATICS,
        provenance,
        quantities={k: ds[k].values for k in KINEMATIC_QUANTITIES},
    )


KINEMATICS = Codec(
    SCHEMA_KINEMATICS,
    kinematics_to_dataset,
    kinematics_from_dataset,
    lambda k: "Kinematics of the thesis gear sets and the constants the thesis prints",
)


# ------------------------------------------------------------------------------------------------ modal table
@dataclass(frozen=True)
class ModalTableArtefact:
    """Natural frequencies, mode types and shapes of the Lin & Parker (1999) model for several planet counts, and
    the comparison table against the paper.

    Attributes
    ----------
    n_planets : ndarray of int
    frequency_hz : ndarray, shape (n_models, n_modes)
        NaN where a model has fewer modes.
    mode_type : ndarray of str, shape (n_models, n_modes)
    multiplicity : ndarray of int, shape (n_models, n_modes)
    mode_shape : ndarray, shape (n_models, n_dof, n_modes)
        Mass-normalised (kg-1/2).
    dof_label : ndarray of str, shape (n_models, n_dof)
    table_n_planets, table_multiplicity : ndarray of int
    table_mode_type : ndarray of str
    reference_hz, thesis_computed_hz, gearfault_hz, relative_error : ndarray
    errata, reference : str
    max_relative_error, reference_rtol : float
    reference_check_passed, model_is_lin_parker_example : bool
    """

    n_planets: np.ndarray
    frequency_hz: FloatArray
    mode_type: np.ndarray
    multiplicity: np.ndarray
    mode_shape: FloatArray
    dof_label: np.ndarray
    table_n_planets: np.ndarray
    table_mode_type: np.ndarray
    table_multiplicity: np.ndarray
    reference_hz: FloatArray
    thesis_computed_hz: FloatArray
    gearfault_hz: FloatArray
    relative_error: FloatArray
    errata: str
    reference: str
    max_relative_error: float
    reference_rtol: float
    reference_check_passed: bool
    model_is_lin_parker_example: bool
    provenance: Provenance | None = field(default=None, compare=False)

    def model(self, n_planets: int) -> int:
        """Row of the ``n_planets`` model."""
        return [int(n) for n in self.n_planets].index(int(n_planets))


_MODAL = Layout(
    variables=(
        Var("frequency_hz", ("n_planets", "mode"), "Hz", "undamped natural frequency"),
        _text("mode_type", ("n_planets", "mode"), "rotational/translational/planet"),
        Var("multiplicity", ("n_planets", "mode"), "1", dtype=np.int32),
        Var("mode_shape", ("n_planets", "dof", "mode"), "kg-1/2", "mass-normalised mode shape"),
        _text("dof_label", ("n_planets", "dof")),
        Var("table_n_planets", "row", "1", dtype=np.int32),
        _text("table_mode_type", "row"),
        Var("table_multiplicity", "row", "1", dtype=np.int32),
        Var("reference_hz", "row", "Hz", "Lin & Parker (1999) Table 2"),
        Var("thesis_computed_hz", "row", "Hz", "thesis Table 3.2 'Computed' column (not reproducible, E-LP-2)"),
        Var("gearfault_hz", "row", "Hz"),
        Var("relative_error", "row", "1", "|gearfault - reference| / reference"),
    ),
    coords=(Var("n_planets", "n_planets", "1", dtype=np.int32),),
    attributes=attrs(
        "errata",
        "reference",
        ("max_relative_error", float),
        ("reference_rtol", float),
        ("reference_check_passed", bool),
        ("model_is_lin_parker_example", bool),
    ),
)


def modal_to_dataset(m: ModalTableArtefact) -> xr.Dataset:
    n_modes, n_rows = m.frequency_hz.shape[1], m.reference_hz.size
    return _MODAL.encode(m).assign_coords(
        mode=var(np.arange(n_modes, dtype=np.int32), "mode", "1"),
        dof=var(np.arange(m.mode_shape.shape[1], dtype=np.int32), "dof", "1"),
        row=var(np.arange(n_rows, dtype=np.int32), "row", "1"),
    )


def modal_from_dataset(ds: xr.Dataset, provenance: Provenance) -> ModalTableArtefact:
    return _record(ModalTableArtefact, ds, _MODAL, provenance)


MODAL_TABLE = Codec(
    SCHEMA_MODAL,
    modal_to_dataset,
    modal_from_dataset,
    lambda m: "Natural frequencies of the Lin & Parker (1999) planetary model",
)


# ------------------------------------------------------------------------------------------------ mesh phasing
#: Per-planet phases: field, then the start of its long name (", fraction of T_m" is added).
PLANET_PHASES = {
    "gamma_sn": "sun-planet mesh phase of planet n relative to planet 1 (eqs 3.54/3.55)",
    "gamma_rn": "ring-planet mesh phase of planet n relative to planet 1",
    "gamma_rs_per_planet": "ring-planet relative to sun-planet mesh phase of planet n (eq 3.56)",
    "gamma_rn_hat": "ring-planet mesh of planet n relative to the sun-planet mesh of planet 1 (eq 3.58)",
}


@dataclass(frozen=True)
class MeshPhasingArtefact:
    """Mesh phases of each gear set (Parker & Lin 2004) with the thesis's printed values, the thesis variant, a
    standard-planet variant, the contact geometry, and every arrangement of thesis Table 3.4.

    Attributes
    ----------
    gearset : ndarray of str
    planet : ndarray of int
        1..N.
    planet_angle_deg : ndarray, shape (n_gearsets, n_planets)
    phases : dict of str to ndarray
        :data:`PLANET_PHASES`, each (n_gearsets, n_planets), fractions of the mesh period.
    gamma_rs, gamma_rs_tooth_angle, gamma_rs_thesis_variant, gamma_rs_standard_planet : ndarray
    routes_agree, q3_before_p2, assemblable : ndarray of bool
    planet_base_thickness_m, standard_planet_base_thickness_m : ndarray
    contact_ratio_sun_planet, contact_ratio_ring_planet : ndarray
    geometry : dict of str to ndarray
        The contact-geometry lengths of eqs 3.62-3.69 (m), by field name.
    planet_rotation, progression : ndarray of str
    config_fixed, config_input, config_input_direction, config_planet_rotation_table_3_4 : ndarray of str
        The arrangements of Table 3.4.
    config_planet_rotation, config_progression : ndarray of str, shape (n_gearsets, n_configurations)
    config_gamma_sn, config_gamma_rs_per_planet : ndarray, shape (n_gearsets, n_configurations, n_planets)
    thesis_table_3_6_gamma_sn, thesis_table_3_6_gamma_rn : ndarray
    errata, gamma_rs_explanation, base_pitch, reference : str
    thesis_printed_gamma_rs : float
    """

    gearset: np.ndarray
    planet: np.ndarray
    planet_angle_deg: FloatArray
    phases: dict[str, FloatArray]
    gamma_rs: FloatArray
    gamma_rs_tooth_angle: FloatArray
    routes_agree: np.ndarray
    gamma_rs_thesis_variant: FloatArray
    gamma_rs_standard_planet: FloatArray
    planet_base_thickness_m: FloatArray
    standard_planet_base_thickness_m: FloatArray
    q3_before_p2: np.ndarray
    assemblable: np.ndarray
    contact_ratio_sun_planet: FloatArray
    contact_ratio_ring_planet: FloatArray
    geometry: dict[str, FloatArray]
    planet_rotation: np.ndarray
    progression: np.ndarray
    config_fixed: np.ndarray
    config_input: np.ndarray
    config_input_direction: np.ndarray
    config_planet_rotation_table_3_4: np.ndarray
    config_planet_rotation: np.ndarray
    config_progression: np.ndarray
    config_gamma_sn: FloatArray
    config_gamma_rs_per_planet: FloatArray
    thesis_table_3_6_gamma_sn: FloatArray
    thesis_table_3_6_gamma_rn: FloatArray
    errata: str
    thesis_printed_gamma_rs: float
    gamma_rs_explanation: str
    base_pitch: str
    reference: str
    provenance: Provenance | None = field(default=None, compare=False)

    def row(self, gearset: str) -> int:
        """Row of a gear set."""
        return list(self.gearset).index(gearset)


_GS, _GC, _GCP = "gearset", ("gearset", "configuration"), ("gearset", "configuration", "planet")
_PHASING = Layout(
    variables=(
        Var("planet_angle_deg", ("gearset", "planet"), "degree"),
        Var("gamma_rs", _GS, "1", "gamma_rs of planet 1 from the contact geometry (eqs 3.62-3.70, corrected)"),
        Var("gamma_rs_tooth_angle", _GS, "1", "gamma_rs from the planet flank angles (independent route), mod 1"),
        _flag("routes_agree", _GS),
        Var("gamma_rs_thesis_variant", _GS, "1", "thesis variant: sun base pitch, printed sign (E-MP-2)"),
        Var("gamma_rs_standard_planet", _GS, "1", "gamma_rs with a standard planet tooth thickness (E-MP-4)"),
        Var("planet_base_thickness_m", _GS, "m"),
        Var("standard_planet_base_thickness_m", _GS, "m"),
        _flag("q3_before_p2", _GS),
        _flag("assemblable", _GS),
        Var("contact_ratio_sun_planet", _GS, "1"),
        Var("contact_ratio_ring_planet", _GS, "1"),
        _text("planet_rotation", _GS),
        _text("progression", _GS),
        _text("config_fixed", "configuration"),
        _text("config_input", "configuration"),
        _text("config_input_direction", "configuration"),
        _text("config_planet_rotation_table_3_4", "configuration"),
        _text("config_planet_rotation", _GC, "planet sense of rotation from the kinematics"),
        _text("config_progression", _GC),
        Var("config_gamma_sn", _GCP, "1"),
        Var("config_gamma_rs_per_planet", _GCP, "1"),
        Var("thesis_table_3_6_gamma_sn", "planet", "1", "Table 3.6 (28/36/100)"),
        Var("thesis_table_3_6_gamma_rn", "planet", "1", "Table 3.6 (28/36/100)"),
    ),
    coords=(_text("gearset", _GS), Var("planet", "planet", "1", dtype=np.int32)),
    attributes=attrs("errata", ("thesis_printed_gamma_rs", float), "gamma_rs_explanation", "base_pitch", "reference"),
)


def phasing_to_dataset(m: MeshPhasingArtefact) -> xr.Dataset:
    ds = _PHASING.encode(m)
    for name, long_name in PLANET_PHASES.items():
        ds[name] = var(m.phases[name], ("gearset", "planet"), "1", long_name + ", fraction of T_m")
    for name, values in m.geometry.items():
        ds[f"geometry_{name}"] = var(values, _GS, "m", f"{name.removesuffix('_m').upper()} (eqs 3.62-3.69)")
    n_conf = m.config_fixed.size
    return ds.assign_coords(configuration=var(np.arange(n_conf, dtype=np.int32), "configuration", "1"))


def phasing_from_dataset(ds: xr.Dataset, provenance: Provenance) -> MeshPhasingArtefact:
    geometry = {str(k)[len("geometry_") :]: ds[k].values for k in ds.data_vars if str(k).startswith("geometry_")}
    return _record(
        MeshPhasingArtefact,
        ds,
        _PHASING,
        provenance,
        phases={k: ds[k].values for k in PLANET_PHASES},
        geometry=geometry,
    )


MESH_PHASING = Codec(
    SCHEMA_PHASING,
    phasing_to_dataset,
    phasing_from_dataset,
    lambda m: "Mesh phasing of the thesis gear sets (Parker & Lin 2004)",
)

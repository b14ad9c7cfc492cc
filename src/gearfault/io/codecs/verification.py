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
from gearfault.io.codecs._codec import Codec, Layout, Provenance, Var, attrs, flag_attrs, units_per_row, var
from gearfault.io.schemas import SCHEMA_KINEMATICS, SCHEMA_MODAL, SCHEMA_PHASING

__all__ = [
    "KINEMATICS",
    "MESH_PHASING",
    "MODAL_TABLE",
    "KinematicsArtefact",
    "MeshPhasingArtefact",
    "ModalTableArtefact",
]

FLAG = flag_attrs("false true")


def _flag(name: str, dims: str | tuple[str, ...], long_name: str, meanings: str) -> Var:
    return Var(name, dims, "1", long_name, flag=True, extra=flag_attrs(meanings))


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
    gearset : ndarray of str, shape (n_gearset,)
        The gear sets (``kinematics.gearsets``; coordinate ``gearset``).
    quantities : dict of str to ndarray
        Each of :data:`KINEMATIC_QUANTITIES` per gear set at its operating point, in the units that table gives
        (Hz, s, m or 1); one variable each.
    n_teeth_sun : ndarray of int, shape (n_gearset,)
        Sun teeth Z_s of each gear set.
    n_teeth_planet : ndarray of int, shape (n_gearset,)
        Planet teeth Z_p.
    n_teeth_ring : ndarray of int, shape (n_gearset,)
        Ring teeth Z_r.
    n_planets : ndarray of int, shape (n_gearset,)
        Number of planets N.
    assemblable : ndarray of bool, shape (n_gearset,)
        True if every planet angle satisfies the assembly condition (stored as a 0/1 flag).
    concentric : ndarray of bool, shape (n_gearset,)
        True if the concentricity error is at most 1e-3 of the sun-planet centre distance.
    contact_ratio_sun_planet : ndarray, shape (n_gearset,)
        Contact ratio of the sun-planet mesh [-].
    contact_ratio_ring_planet : ndarray, shape (n_gearset,)
        Contact ratio of the ring-planet mesh [-].
    printed : ndarray of str, shape (n_printed,)
        The printed constants' keys (coordinate ``printed``).
    printed_gearset : ndarray of str, shape (n_printed,)
        The gear set each constant belongs to.
    printed_quantity : ndarray of str, shape (n_printed,)
        What the thesis calls it.
    printed_where : ndarray of str, shape (n_printed,)
        The section or table that prints it.
    printed_unit : ndarray of str, shape (n_printed,)
        Unit of the printed and computed values ("Hz", "m" or "1").
    printed_value : ndarray, shape (n_printed,)
        The value printed in the thesis, in ``printed_unit``.
    computed_value : ndarray, shape (n_printed,)
        The value computed by gearfault at the constant's operating point, in ``printed_unit``.
    relative_difference : ndarray, shape (n_printed,)
        abs(computed - printed) / abs(printed) [-].
    consistent : ndarray of bool, shape (n_printed,)
        True if the relative difference is at most ``kinematics.consistency_rtol``.
    is_reference : ndarray of bool, shape (n_printed,)
        True for the constant the rig's operating speed is taken from.
    errata_id : ndarray of str, shape (n_printed,)
        The ERRATA id of a discrepancy (E-K-*), "reference", or "".
    explanation : ndarray of str, shape (n_printed,)
        How the printed and computed values relate.
    errata : str
        The errata ids found among the constants, one ``ID: summary`` line each.
    n_inconsistent_printed : int
        How many printed constants are not consistent.
    provenance : Provenance or None
        Where the record was read from; None for one built in memory.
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
        """One kinematic quantity of one gear set.

        Parameters
        ----------
        gearset : str
            A name of :attr:`gearset`.
        quantity : str
            A key of :data:`KINEMATIC_QUANTITIES`.

        Returns
        -------
        float
            The value, in the unit :data:`KINEMATIC_QUANTITIES` gives it.

        Raises
        ------
        KeyError
            If ``quantity`` is not a stored quantity.
        ValueError
            If the record has no such gear set.
        """
        return float(self.quantities[quantity][list(self.gearset).index(gearset)])


#: Each printed constant has its own unit (Hz, m or 1): the value columns carry no ``units`` and name the string
#: variable that holds each row's udunits string instead (:func:`~gearfault.io.codecs._codec.units_per_row`).
_PER_ROW = units_per_row("printed_unit")
_TEETH = {
    "n_teeth_sun": "sun teeth Z_s",
    "n_teeth_planet": "planet teeth Z_p",
    "n_teeth_ring": "ring teeth Z_r",
    "n_planets": "number of planets N",
}
_KINEMATICS = Layout(
    variables=(
        *(Var(k, "gearset", "1", long_name, dtype=np.int32) for k, long_name in _TEETH.items()),
        _flag(
            "assemblable",
            "gearset",
            "1 if every planet angle satisfies the assembly condition",
            "not_assemblable assemblable",
        ),
        _flag(
            "concentric",
            "gearset",
            "1 if the concentricity error is at most 1e-3 of the sun-planet centre distance",
            "not_concentric concentric",
        ),
        Var("contact_ratio_sun_planet", "gearset", "1", "contact ratio of the sun-planet mesh"),
        Var("contact_ratio_ring_planet", "gearset", "1", "contact ratio of the ring-planet mesh"),
        _text("printed_gearset", "printed", "gear set of the printed constant"),
        _text("printed_quantity", "printed", "what the thesis calls the constant"),
        _text("printed_where", "printed", "section or table of the thesis that prints the constant"),
        _text("printed_unit", "printed", "udunits string of the printed and computed values"),
        Var("printed_value", "printed", None, "value printed in the thesis, in printed_unit", extra=_PER_ROW),
        Var("computed_value", "printed", None, "value computed by gearfault, in printed_unit", extra=_PER_ROW),
        Var("relative_difference", "printed", "1", "abs(computed - printed) / abs(printed)"),
        _flag(
            "consistent",
            "printed",
            "1 if the relative difference is at most kinematics.consistency_rtol",
            "inconsistent consistent",
        ),
        _flag(
            "is_reference",
            "printed",
            "1 for the constant the rig's operating speed is taken from",
            "not_reference reference",
        ),
        _text("errata_id", "printed", "ERRATA id of a discrepancy (E-K-*), reference, or empty"),
        _text("explanation", "printed", "how the printed and computed values relate"),
    ),
    coords=(
        _text("gearset", "gearset", "gear set name"),
        _text("printed", "printed", "constant printed in the thesis"),
    ),
    attributes=attrs("errata", ("n_inconsistent_printed", int)),
)


def kinematics_to_dataset(k: KinematicsArtefact) -> xr.Dataset:
    """The dataset of a :class:`KinematicsArtefact`, one variable per quantity (writer of :data:`KINEMATICS`).

    Parameters
    ----------
    k : KinematicsArtefact
        Per-gear-set kinematics and the printed-constant table.

    Returns
    -------
    xarray.Dataset
        Its layout on ``gearset`` and ``printed``, and one variable per :data:`KINEMATIC_QUANTITIES` entry.
    """
    ds = _KINEMATICS.encode(k)
    for name, (unit, long_name) in KINEMATIC_QUANTITIES.items():
        ds[name] = var(np.asarray(k.quantities[name], dtype=float), "gearset", unit, long_name)
    return ds


def kinematics_from_dataset(ds: xr.Dataset, provenance: Provenance) -> KinematicsArtefact:
    """The :class:`KinematicsArtefact` of a kinematics dataset (the reader half of :data:`KINEMATICS`).

    Parameters
    ----------
    ds, provenance
        The kinematics dataset (quantities one variable each) and the record's provenance.

    Returns
    -------
    KinematicsArtefact
        With text columns as str.
    """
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

    The per-model arrays are padded to the largest model: NaN, "" or 0 beyond a model's own modes and DOFs.

    Attributes
    ----------
    n_planets : ndarray of int, shape (n_models,)
        Planet count of each model (``modal_table.n_planets``; coordinate ``n_planets``).
    frequency_hz : ndarray, shape (n_models, n_modes)
        Undamped natural frequencies [Hz]; NaN where a model has fewer modes.
    mode_type : ndarray of str, shape (n_models, n_modes)
        "rotational", "translational" or "planet".
    multiplicity : ndarray of int, shape (n_models, n_modes)
        Multiplicity of each mode.
    mode_shape : ndarray, shape (n_models, n_dof, n_modes)
        Mass-normalised mode shapes [kg^-1/2].
    dof_label : ndarray of str, shape (n_models, n_dof)
        The DOF of each row of a mode shape.
    table_n_planets : ndarray of int, shape (n_row,)
        Planet count of each comparison row (one row per distinct frequency and mode type).
    table_mode_type : ndarray of str, shape (n_row,)
        Mode type of each row.
    table_multiplicity : ndarray of int, shape (n_row,)
        1 for rotational, 2 for translational, N - 3 for planet modes.
    reference_hz : ndarray, shape (n_row,)
        Lin & Parker (1999) Table 2 [Hz]; NaN where the paper has none or the config's model is not the paper's.
    thesis_computed_hz : ndarray, shape (n_row,)
        Thesis Table 3.2 'Computed' column [Hz] (not reproducible, E-LP-2); N = 3 only, NaN elsewhere.
    gearfault_hz : ndarray, shape (n_row,)
        gearfault's frequency of the row [Hz].
    relative_error : ndarray, shape (n_row,)
        abs(gearfault - reference) / reference [-] (abs(gearfault) where the reference is 0); NaN without one.
    errata : str
        The thesis errata on the table (E-LP-1, E-LP-2), one ``ID: summary`` line each.
    reference : str
        The paper compared with.
    max_relative_error : float
        Largest ``relative_error`` [-]; NaN when no row has a reference.
    reference_rtol : float
        Tolerance of the check [-] (``modal_table.reference_rtol``).
    reference_check_passed : bool
        True if some row was compared and every compared row is within ``reference_rtol``.
    model_is_lin_parker_example : bool
        True if the config's model is Lin & Parker's 1999 example (only then are the reference columns filled).
    provenance : Provenance or None
        Where the table was read from; None for one built in memory.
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
        """Row of the ``n_planets`` model.

        Parameters
        ----------
        n_planets : int
            A planet count of :attr:`n_planets`.

        Returns
        -------
        int
            Its row in the per-model arrays.

        Raises
        ------
        ValueError
            If the table has no model with that planet count.
        """
        return [int(n) for n in self.n_planets].index(int(n_planets))


_MODAL = Layout(
    variables=(
        Var("frequency_hz", ("n_planets", "mode"), "Hz", "undamped natural frequency"),
        _text("mode_type", ("n_planets", "mode"), "mode type (rotational, translational or planet)"),
        Var("multiplicity", ("n_planets", "mode"), "1", "multiplicity of the mode", dtype=np.int32),
        Var("mode_shape", ("n_planets", "dof", "mode"), "kg-1/2", "mass-normalised mode shape"),
        _text("dof_label", ("n_planets", "dof"), "degree of freedom of each row of a mode shape"),
        Var("table_n_planets", "row", "1", "planet count of the comparison row", dtype=np.int32),
        _text("table_mode_type", "row", "mode type of the comparison row"),
        Var("table_multiplicity", "row", "1", "multiplicity of the comparison row's mode", dtype=np.int32),
        Var("reference_hz", "row", "Hz", "Lin & Parker (1999) Table 2"),
        Var("thesis_computed_hz", "row", "Hz", "thesis Table 3.2 'Computed' column (not reproducible, E-LP-2)"),
        Var("gearfault_hz", "row", "Hz", "natural frequency of the row computed by gearfault"),
        Var("relative_error", "row", "1", "|gearfault - reference| / reference"),
    ),
    coords=(Var("n_planets", "n_planets", "1", "planet count of the model", dtype=np.int32),),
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
    """A :class:`ModalTableArtefact` as a dataset with its index coordinates (for :data:`MODAL_TABLE`).

    Parameters
    ----------
    m : ModalTableArtefact
        Modes of every planet count and the comparison rows.

    Returns
    -------
    xarray.Dataset
        Its layout, with ``mode``, ``dof`` and ``row`` index coordinates.
    """
    n_modes, n_rows = m.frequency_hz.shape[1], m.reference_hz.size
    return _MODAL.encode(m).assign_coords(
        mode=var(np.arange(n_modes, dtype=np.int32), "mode", "1"),
        dof=var(np.arange(m.mode_shape.shape[1], dtype=np.int32), "dof", "1", "row of a mode shape (see dof_label)"),
        row=var(np.arange(n_rows, dtype=np.int32), "row", "1"),
    )


def modal_from_dataset(ds: xr.Dataset, provenance: Provenance) -> ModalTableArtefact:
    """The :class:`ModalTableArtefact` of a modal-table dataset (the reader half of :data:`MODAL_TABLE`).

    Parameters
    ----------
    ds, provenance
        A modal table whose text columns are stored as objects; provenance.

    Returns
    -------
    ModalTableArtefact
        With the text columns as str.
    """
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

    Phases are fractions of the mesh period T_m [-]; per-planet arrays are padded with NaN to the largest
    planet count.

    Attributes
    ----------
    gearset : ndarray of str, shape (n_gearsets,)
        The gear sets (``mesh_phasing.gearsets``).
    planet : ndarray of int, shape (n_planets,)
        Planet numbers 1..N.
    planet_angle_deg : ndarray, shape (n_gearsets, n_planets)
        Planet angles [deg].
    phases : dict of str to ndarray
        :data:`PLANET_PHASES`, each (n_gearsets, n_planets), fractions of the mesh period.
    gamma_rs : ndarray, shape (n_gearsets,)
        gamma_rs of planet 1 from the contact geometry (eqs 3.62-3.70, corrected).
    gamma_rs_tooth_angle : ndarray, shape (n_gearsets,)
        gamma_rs from the planet flank angles (an independent route), mod 1.
    routes_agree : ndarray of bool, shape (n_gearsets,)
        True if the two routes agree modulo 1 (to 1e-6).
    gamma_rs_thesis_variant : ndarray, shape (n_gearsets,)
        The thesis's variant: sun base pitch, printed sign (E-MP-2).
    gamma_rs_standard_planet : ndarray, shape (n_gearsets,)
        gamma_rs with a standard planet tooth thickness (E-MP-4).
    planet_base_thickness_m : ndarray, shape (n_gearsets,)
        The planet's base tooth thickness [m]; NaN where the gear set does not give it.
    standard_planet_base_thickness_m : ndarray, shape (n_gearsets,)
        Base thickness of a standard planet tooth (half the circular pitch on the operating pitch circle) [m].
    q3_before_p2 : ndarray of bool, shape (n_gearsets,)
        True if Q3 lies before P2 (B2Q3 < B2P2), which sets the sign of gamma_rs.
    assemblable : ndarray of bool, shape (n_gearsets,)
        True if the gear set has no assembly violation.
    contact_ratio_sun_planet : ndarray, shape (n_gearsets,)
        Contact ratio of the sun-planet mesh [-].
    contact_ratio_ring_planet : ndarray, shape (n_gearsets,)
        Contact ratio of the ring-planet mesh [-].
    geometry : dict of str to ndarray
        The contact-geometry lengths of eqs 3.62-3.69 [m], by field name (variables ``geometry_<name>``).
    planet_rotation : ndarray of str, shape (n_gearsets,)
        Planet sense of rotation in the gear set's own arrangement.
    progression : ndarray of str, shape (n_gearsets,)
        Contact progression on the lines of action in that arrangement (thesis Table 3.4).
    config_fixed : ndarray of str, shape (n_configurations,)
        Fixed member of each arrangement of Table 3.4.
    config_input : ndarray of str, shape (n_configurations,)
        Its input member.
    config_input_direction : ndarray of str, shape (n_configurations,)
        Its input direction ("cw" or "ccw").
    config_planet_rotation_table_3_4 : ndarray of str, shape (n_configurations,)
        The planet sense of rotation Table 3.4 prints.
    config_planet_rotation : ndarray of str, shape (n_gearsets, n_configurations)
        The planet sense of rotation from the kinematics.
    config_progression : ndarray of str, shape (n_gearsets, n_configurations)
        The contact progression of each arrangement.
    config_gamma_sn : ndarray, shape (n_gearsets, n_configurations, n_planets)
        gamma_sn of each arrangement.
    config_gamma_rs_per_planet : ndarray, shape (n_gearsets, n_configurations, n_planets)
        gamma_rs of each planet in each arrangement.
    thesis_table_3_6_gamma_sn : ndarray, shape (n_planets,)
        gamma_sn as Table 3.6 prints it (28/36/100 set).
    thesis_table_3_6_gamma_rn : ndarray, shape (n_planets,)
        gamma_rn as Table 3.6 prints it.
    errata : str
        The thesis errata on mesh phasing (E-MP-1 to E-MP-6), one ``ID: summary`` line each.
    thesis_printed_gamma_rs : float
        The gamma_rs Table 3.6 prints (-0.2811).
    gamma_rs_explanation : str
        Why the printed gamma_rs differs from the computed one.
    base_pitch : str
        Whose base pitch the contact geometry uses ("planet", "sun" or "ring"; ``mesh_phasing.base_pitch``).
    reference : str
        The paper and thesis equations followed.
    provenance : Provenance or None
        Where the record was read from; None for one built in memory.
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
        """Row of a gear set.

        Parameters
        ----------
        gearset : str
            One of the names in :attr:`gearset`.

        Returns
        -------
        int
            Its row in the per-gear-set arrays.

        Raises
        ------
        ValueError
            If the record has no such gear set.
        """
        return list(self.gearset).index(gearset)


_GS, _GC, _GCP = "gearset", ("gearset", "configuration"), ("gearset", "configuration", "planet")
_PHASING = Layout(
    variables=(
        Var("planet_angle_deg", ("gearset", "planet"), "degree", "planet angle in the gear set"),
        Var("gamma_rs", _GS, "1", "gamma_rs of planet 1 from the contact geometry (eqs 3.62-3.70, corrected)"),
        Var("gamma_rs_tooth_angle", _GS, "1", "gamma_rs from the planet flank angles (independent route), mod 1"),
        _flag("routes_agree", _GS, "1 if the two routes to gamma_rs agree modulo 1", "disagree agree"),
        Var("gamma_rs_thesis_variant", _GS, "1", "thesis variant: sun base pitch, printed sign (E-MP-2)"),
        Var("gamma_rs_standard_planet", _GS, "1", "gamma_rs with a standard planet tooth thickness (E-MP-4)"),
        Var("planet_base_thickness_m", _GS, "m", "base tooth thickness of the planet"),
        Var(
            "standard_planet_base_thickness_m",
            _GS,
            "m",
            "base tooth thickness of a standard planet tooth (half the circular pitch)",
        ),
        _flag("q3_before_p2", _GS, "1 if Q3 lies before P2 (B2Q3 < B2P2)", "q3_after_p2 q3_before_p2"),
        _flag("assemblable", _GS, "1 if the gear set has no assembly violation", "assembly_violation assemblable"),
        Var("contact_ratio_sun_planet", _GS, "1", "contact ratio of the sun-planet mesh"),
        Var("contact_ratio_ring_planet", _GS, "1", "contact ratio of the ring-planet mesh"),
        _text("planet_rotation", _GS, "planet sense of rotation in the gear set's own arrangement"),
        _text("progression", _GS, "contact progression on the lines of action (thesis Table 3.4)"),
        _text("config_fixed", "configuration", "fixed member of the arrangement"),
        _text("config_input", "configuration", "input member of the arrangement"),
        _text("config_input_direction", "configuration", "input direction of the arrangement (cw or ccw)"),
        _text("config_planet_rotation_table_3_4", "configuration", "planet sense of rotation Table 3.4 prints"),
        _text("config_planet_rotation", _GC, "planet sense of rotation from the kinematics"),
        _text("config_progression", _GC, "contact progression of the arrangement"),
        Var("config_gamma_sn", _GCP, "1", "sun-planet mesh phase gamma_sn in the arrangement, fraction of T_m"),
        Var(
            "config_gamma_rs_per_planet",
            _GCP,
            "1",
            "ring-planet relative to sun-planet mesh phase in the arrangement, fraction of T_m",
        ),
        Var("thesis_table_3_6_gamma_sn", "planet", "1", "Table 3.6 (28/36/100)"),
        Var("thesis_table_3_6_gamma_rn", "planet", "1", "Table 3.6 (28/36/100)"),
    ),
    coords=(_text("gearset", _GS, "gear set"), Var("planet", "planet", "1", "planet number 1..N", dtype=np.int32)),
    attributes=attrs("errata", ("thesis_printed_gamma_rs", float), "gamma_rs_explanation", "base_pitch", "reference"),
)


def phasing_to_dataset(m: MeshPhasingArtefact) -> xr.Dataset:
    """The dataset of a :class:`MeshPhasingArtefact` (the writer half of :data:`MESH_PHASING`).

    Parameters
    ----------
    m : MeshPhasingArtefact
        Phases, geometry and arrangements of every gear set.

    Returns
    -------
    xarray.Dataset
        Its layout, the :data:`PLANET_PHASES` on (``gearset``, ``planet``), ``geometry_<name>`` [m], and a
        ``configuration`` index.
    """
    ds = _PHASING.encode(m)
    for name, long_name in PLANET_PHASES.items():
        ds[name] = var(m.phases[name], ("gearset", "planet"), "1", long_name + ", fraction of T_m")
    for name, values in m.geometry.items():
        ds[f"geometry_{name}"] = var(values, _GS, "m", f"{name.removesuffix('_m').upper()} (eqs 3.62-3.69)")
    n_conf = m.config_fixed.size
    configurations = np.arange(n_conf, dtype=np.int32)
    return ds.assign_coords(configuration=var(configurations, "configuration", "1", "arrangement of thesis Table 3.4"))


def phasing_from_dataset(ds: xr.Dataset, provenance: Provenance) -> MeshPhasingArtefact:
    """The :class:`MeshPhasingArtefact` of a mesh-phasing dataset (the reader half of :data:`MESH_PHASING`).

    Parameters
    ----------
    ds, provenance
        What :func:`phasing_to_dataset` wrote, with its ``geometry_*`` variables, and the provenance.

    Returns
    -------
    MeshPhasingArtefact
        With text columns as str and the geometry from the ``geometry_*`` variables.
    """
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

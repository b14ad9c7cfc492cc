"""CF completeness of the artefacts (CF-1.11): the rules every variable of every artefact keeps, checked on
artefacts the codecs write, and shown to catch a variable that breaks them.

The rules (:func:`cf_problems`; tests/workflow/test_cf_artefacts.py applies them to every artefact of the CI DAG):

- every variable and coordinate has a ``long_name`` in words (not its identifier);
- ``units`` is a udunits string cf_units parses, or, for rows with units of their own, ``units_variable`` names
  a string variable on the first dimension whose every value parses;
- a level in dB (long name "... level in dB") has units ``"1"``, a ``decibel_reference`` (what 0 dB is) and a
  parseable ``decibel_reference_units``;
- a flag (bool, int8 holding only 0 and 1, or any variable with flag attributes) has ``flag_values`` of its own dtype, as many
  ``flag_meanings`` words, and no value outside them;
- a time coordinate (``time``, ``time_*``, ``*_time``, or marked as one) has ``standard_name = "time"``,
  ``axis = "T"`` and units ``s since <date>``; ``axis`` is only ever X, Y, Z or T.

:func:`compliance_failures` runs compliance-checker's CF 1.11 check on a file; :data:`KNOWN_FAILURES` and
:data:`KNOWN_CHECKER_ERRORS` are what it still reports on gearfault artefacts and why.
"""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path

import netCDF4
import numpy as np
import pytest
import xarray as xr

from gearfault.core.errors import ArtefactError
from gearfault.io.artefacts import write_artefact
from gearfault.io.codecs.diagnosis import LOCALIZATION, LocalizationArtefact
from gearfault.io.codecs.dynamics import (
    PLANETARY_CASE,
    SPUR_CASE,
    SPUR_RESPONSES,
    SPUR_SPECTRA,
    PlanetaryCaseArtefact,
    SpurCaseArtefact,
)
from gearfault.io.codecs.fstar import PSD, PsdArtefact
from gearfault.io.codecs.measured import RECORDING, SIDEBANDS, RecordingArtefact, SidebandsArtefact
from gearfault.io.codecs.verification import KINEMATIC_QUANTITIES, KINEMATICS, KinematicsArtefact
from gearfault.io.schemas import SCHEMA_MODEL, SCHEMA_PSD
from gearfault.signals import SpeedReference

_FLAG_WORD = re.compile(r"^[A-Za-z0-9_.+@-]+$")
_TIME_UNITS = re.compile(r"^s since \d{4}-\d{2}-\d{2}")

#: compliance-checker failures (high or medium) that gearfault artefacts still show: (schema, message pattern,
#: why). The workflow test fails on any other, and also if one of these no longer occurs (then drop it here).
KNOWN_FAILURES: tuple[tuple[str, str, str], ...] = (
    (
        SCHEMA_PSD,
        r"spatio-temporal dimensions are not in the recommended order",
        "psd_db, harmonic_power_db and dominant_harmonic are stored (time, frequency|harmonic|rank); CF 2.4 "
        "recommends the time dimension last. Transposing them is a layout change (a new schema version, and "
        "tests/stages/test_fstar.py indexes psd_db by position).",
    ),
    (
        SCHEMA_MODEL,
        r"spatio-temporal dimensions are not in the recommended order",
        "frozen_frequency and frozen_damping are stored (time_mode, pole); as for the PSD, transposing them is a "
        "new schema version.",
    ),
)
#: compliance-checker checks that raise on gearfault artefacts instead of reporting, and why.
KNOWN_CHECKER_ERRORS = {
    "check_coordinate_variables_strict_monotonicity": (
        "compliance-checker 6.1.0 subtracts the values of a string-valued coordinate variable (condition, "
        "statistic, dof, gearset, ...) and raises TypeError; CF's coordinate variables are numeric, so these "
        "label coordinates would have to become auxiliary coordinates (new schema versions)"
    ),
}


# ------------------------------------------------------------------------------------------------ the rules
def _udunits(units: object) -> bool:
    import cf_units

    if not isinstance(units, str) or not units.strip():
        return False
    try:
        cf_units.Unit(units)
    except ValueError:
        return False
    return True


def _is_time_coordinate(name: str, a: dict) -> bool:
    return (
        name == "time"
        or name.startswith("time_")
        or name.endswith("_time")
        or a.get("standard_name") == "time"
        or a.get("axis") == "T"
        or " since " in str(a.get("units", ""))
    )


def _is_zero_one(v: netCDF4.Variable) -> bool:
    """A boolean variable, or an int8 one (the codecs' flag dtype) holding only 0 and 1 (not a count of 1 or 2)."""
    if v.dtype not in (np.int8, np.bool_):
        return False
    return bool(np.isin(np.asarray(v[:]), (0, 1)).all())


def _flag_problems(v: netCDF4.Variable, a: dict) -> list[str]:
    if "flag_values" not in a or "flag_meanings" not in a:
        return ["a 0/1 or flag variable without flag_values and flag_meanings"]
    values = np.atleast_1d(np.asarray(a["flag_values"]))
    meanings = str(a["flag_meanings"]).split()
    out = []
    if values.dtype != v.dtype:
        out.append(f"flag_values of dtype {values.dtype}, the data {v.dtype}")
    if len(meanings) != values.size:
        out.append(f"{values.size} flag_values but {len(meanings)} flag_meanings")
    out += [f"flag meaning {w!r} is not one word of CF's characters" for w in meanings if not _FLAG_WORD.match(w)]
    data = np.asarray(v[:])
    if data.size and not np.isin(data, values).all():
        out.append(f"values {sorted(set(np.unique(data)) - set(values))} outside flag_values")
    return out


def _variable_problems(nc: netCDF4.Dataset, name: str) -> list[str]:
    v = nc.variables[name]
    a = {k: v.getncattr(k) for k in v.ncattrs()}
    out = []
    long_name = a.get("long_name")
    if not isinstance(long_name, str) or not long_name.strip():
        out.append("no long_name")
    elif long_name.strip().lower() in {name.lower(), name.replace("_", " ").lower()}:
        out.append(f"long_name {long_name!r} is its identifier, not words")
    if "units" in a:
        if not _udunits(a["units"]):
            out.append(f"units {a['units']!r} are not udunits")
    elif "units_variable" in a:
        uv = str(a["units_variable"])
        if uv not in nc.variables or nc.variables[uv].dtype is not str:
            out.append(f"units_variable {uv!r} is not a string variable of the file")
        elif nc.variables[uv].dimensions != v.dimensions[:1]:
            out.append(f"units_variable {uv!r} is not on the first dimension {v.dimensions[:1]}")
        else:
            out += [
                f"{uv} holds {u!r}, not udunits" for u in sorted(set(nc.variables[uv][:].ravel())) if not _udunits(u)
            ]
    else:
        out.append("neither units nor units_variable")
    if "level in dB" in str(long_name):
        if a.get("units") != "1":
            out.append(f"a level in dB with units {a.get('units')!r}, not '1'")
        if not str(a.get("decibel_reference", "")).strip():
            out.append("a level in dB without decibel_reference")
        if not _udunits(a.get("decibel_reference_units")):
            out.append(f"decibel_reference_units {a.get('decibel_reference_units')!r} are not udunits")
    if "flag_values" in a or "flag_meanings" in a or _is_zero_one(v):
        out += _flag_problems(v, a)
    if "axis" in a and a["axis"] not in ("X", "Y", "Z", "T"):
        out.append(f"axis {a['axis']!r}: CF knows X, Y, Z and T only")
    if v.dimensions == (name,) and _is_time_coordinate(name, a):
        if a.get("axis") != "T" or a.get("standard_name") != "time":
            out.append(f"a time coordinate with axis {a.get('axis')!r} and standard_name {a.get('standard_name')!r}")
        if not _TIME_UNITS.match(str(a.get("units", ""))):
            out.append(f"a time coordinate in {a.get('units')!r}, not 's since <date>'")
    return out


def cf_problems(path: str | Path) -> list[str]:
    """Every breach of the rules of this module in the netCDF file at ``path``, as ``file:variable: what``."""
    with netCDF4.Dataset(path) as nc:
        nc.set_auto_mask(False)
        return [f"{Path(path).name}:{name}: {p}" for name in nc.variables for p in _variable_problems(nc, name)]


def compliance_failures(path: str | Path) -> tuple[str, list[str], dict[str, str]]:
    """compliance-checker's CF 1.11 check of ``path``: (schema, failures of high or medium priority as
    ``section: message``, checks that raised, by name)."""
    from compliance_checker.base import BaseCheck
    from compliance_checker.runner import CheckSuite

    CheckSuite.load_all_available_checkers()
    suite = CheckSuite()
    ds = suite.load_dataset(str(path))
    try:
        schema = str(getattr(ds, "gearfault_schema", ""))
        results, errors = suite.run_all(ds, ["cf:1.11"], skip_checks=[])["cf:1.11"]
    finally:
        ds.close()
    failed = []
    for r in results:
        passed = r.value[0] >= r.value[1] if isinstance(r.value, tuple) else bool(r.value)
        if not passed and r.weight >= BaseCheck.MEDIUM:
            failed += [f"{r.name}: {m}" for m in r.msgs] or [f"{r.name}: (no message)"]
    return schema.split("/")[0], failed, {name: repr(err[0]) for name, err in errors.items()}


def is_known(schema: str, failure: str) -> bool:
    """Whether a compliance failure of an artefact of ``schema`` (name without version) is a known one."""
    return any(schema == s.split("/")[0] and re.search(p, failure) for s, p, _ in KNOWN_FAILURES)


# ------------------------------------------------------------------------------------------------ records
def _same(a, b, path="record"):
    """Field by field equality of two records (arrays exactly, NaN equal to NaN), provenance left out."""
    if dataclasses.is_dataclass(a) and not isinstance(a, type):
        for f in dataclasses.fields(a):
            if f.name != "provenance":
                _same(getattr(a, f.name), getattr(b, f.name), f"{path}.{f.name}")
    elif isinstance(a, dict):
        assert set(a) == set(b), path
        for k in a:
            _same(a[k], b[k], f"{path}[{k!r}]")
    elif isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        a, b = np.asarray(a), np.asarray(b)
        assert a.shape == b.shape, path
        if a.dtype.kind in "fc":
            assert np.array_equal(a, b, equal_nan=True), path
        else:
            assert (a.astype(str) == b.astype(str)).all() if a.dtype.kind in "OUS" else (a == b).all(), path
    elif isinstance(a, float) and np.isnan(a):
        assert np.isnan(b), path
    else:
        assert a == b, (path, a, b)


def _psd() -> PsdArtefact:
    rng = np.random.default_rng(0)
    stable = np.array([True, True, False, True])
    psd = rng.normal(-40, 5, (4, 8)).astype(np.float32)
    psd[~stable] = np.nan
    return PsdArtefact(
        condition="healthy",
        synthetic=True,
        sampling_rate_hz=1000.0,
        structure="FS-TAR(4)[2,1]",
        units="m s-2",
        time_s=np.arange(4) / 1000.0,
        frequency_hz=np.linspace(0.0, 500.0, 8),
        psd_db=psd,
        harmonic_power_db=rng.normal(-30, 5, (4, 3)),
        dominant_harmonic=np.tile(np.array([2, 1, 3], dtype=np.int32), (4, 1)),
        frozen_stable=stable,
        mesh_frequency_hz=100.0,
        masked_unstable_times=1,
        dominant_harmonics="2 1 3",
        thesis_dominant_harmonics="7 12 15 18 22",
        errata="E-TS-1: test",
    )


def _sidebands() -> SidebandsArtefact:
    return SidebandsArtefact(
        conditions=["healthy", "severe_pitting"],
        reference_condition="healthy",
        synthetic=True,
        units="m s-2",
        amplitude=np.array([[1.0, 2.0, np.nan], [1.5, 8.0, 0.1]]),
        change_db=np.array([[0.0, 0.0, np.nan], [3.5, 12.0, -1.0]]),
        lines_risen=np.array([0, 1], dtype=np.int32),
        median_change_db=np.array([0.0, 3.5]),
        resolved=np.array([True, True, False]),
        healthy_pattern=np.array([True, False, False]),
        label=np.array(["fm", "fm+fc", "fm+fs"]),
        order=np.array([73.0, 74.0, 76.2]),
        frequency_hz=np.array([730.0, 740.0, 762.0]),
    )


def _recording() -> RecordingArtefact:
    return RecordingArtefact(
        condition="healthy",
        signal=np.sin(np.arange(2000) / 10.0).astype(np.float32).astype(float),  # stored as float32
        fs_hz=1000.0,
        units="m s-2",
        speed=SpeedReference.from_pulses(np.array([0.1, 0.6, 1.1, 1.6]), pulses_per_rev=1.0, shaft="carrier"),
        planet0_sensor_carrier_angle_rad=0.5,
        source_file="synthetic",
        synthetic=True,
        labels={"severity": 0.0, "comment": "a label of the rig"},
    )


def _planetary_case() -> PlanetaryCaseArtefact:
    dof = np.array(["sun.x", "sun.theta"])
    return PlanetaryCaseArtefact(
        model="nonlinear",
        case="healthy",
        gearset="test",
        dof=dof,
        dof_units=np.array(["m s-2", "rad s-2"]),
        mesh=np.array(["sun_planet1", "ring_planet1"]),
        time_s=0.02 + np.arange(6) / 100.0,
        frequency_hz=np.arange(4) * 25.0,
        acceleration=np.arange(12.0).reshape(2, 6),
        acceleration_spectrum=np.arange(8.0).reshape(2, 4),
        mesh_stiffness_n_m=np.full((2, 6), 1e8),
        natural_frequency_hz=np.array([120.0, 480.0]),
        mesh_frequency_hz=100.0,
        carrier_frequency_hz=1.0,
        sun_frequency_hz=5.0,
        sun_fault_frequency_hz=12.0,
        planet_fault_frequency_hz=4.0,
        sampling_rate_hz=100.0,
        damping="2 %",
        integrator="generalised-alpha",
        analysis_window="1 revolution",
        mesh_stiffness="square wave",
        errata="E-DY-1: test",
    )


def _spur_case() -> SpurCaseArtefact:
    n = 8
    return SpurCaseArtefact(
        case="healthy",
        time_s=0.06 + np.arange(n) * 1e-5,
        frequency_hz=np.arange(5) * 1000.0,
        responses={k: np.linspace(0.0, 1.0, n) for k in SPUR_RESPONSES},
        spectra={k: np.ones(5) for k in SPUR_SPECTRA},
        contact_state=np.array([1, 1, 0, -1, 1, 1, 1, 0], dtype=np.int8),
        natural_frequency_hz=np.array([1e3, 5e3]),
        mesh_frequency_hz=500.0,
        sampling_rate_hz=1e5,
        errata="E-DY-5: test",
        integrator="RK4",
        analysis_window="8 samples",
        assumptions="none",
    )


def _kinematics() -> KinematicsArtefact:
    return KinematicsArtefact(
        gearset=np.array(["a"]),
        quantities={k: np.array([1.5]) for k in KINEMATIC_QUANTITIES},
        n_teeth_sun=np.array([24], dtype=np.int32),
        n_teeth_planet=np.array([24], dtype=np.int32),
        n_teeth_ring=np.array([72], dtype=np.int32),
        n_planets=np.array([3], dtype=np.int32),
        assemblable=np.array([True]),
        concentric=np.array([False]),
        contact_ratio_sun_planet=np.array([1.6]),
        contact_ratio_ring_planet=np.array([1.8]),
        printed=np.array(["a.mesh", "a.centre"]),
        printed_gearset=np.array(["a", "a"]),
        printed_quantity=np.array(["mesh frequency", "centre distance"]),
        printed_where=np.array(["Table 3.1", "section 3.2"]),
        printed_unit=np.array(["Hz", "m"]),
        printed_value=np.array([100.0, 0.05]),
        computed_value=np.array([100.0, 0.0501]),
        relative_difference=np.array([0.0, 0.002]),
        consistent=np.array([True, False]),
        is_reference=np.array([True, False]),
        errata_id=np.array(["reference", "E-K-1"]),
        explanation=np.array(["equal", "rounded"]),
        errata="E-K-1: test",
        n_inconsistent_printed=1,
    )


def _localization() -> LocalizationArtefact:
    two = np.array([0.5, 1.5])
    return LocalizationArtefact(
        conditions=["healthy", "severe_pitting"],
        reference_condition="healthy",
        synthetic=True,
        component=np.array(["none", "sun"]),
        confidence=two,
        detection=two,
        distance_peak=two,
        distance_mean=two,
        planet_separation_ratio=two,
        sun_separation_ratio=two,
        synchronous_difference_ratio=two,
        sideband_sun_excess_db=np.array([0.0, 4.5]),
        sideband_median_change_db=np.array([0.0, 6.0]),
        decided_by=np.array(["no detection", "the sun witness"]),
        true_location=np.array(["none", "sun"]),
    )


CASES = {
    "psd": (PSD, _psd),
    "sidebands": (SIDEBANDS, _sidebands),
    "recording": (RECORDING, _recording),
    "planetary_case": (PLANETARY_CASE, _planetary_case),
    "spur_case": (SPUR_CASE, _spur_case),
    "kinematics": (KINEMATICS, _kinematics),
    "localization": (LOCALIZATION, _localization),
}


@pytest.mark.parametrize("kind", sorted(CASES))
def test_a_codec_writes_a_cf_complete_artefact_and_reads_the_record_back(kind, tmp_path):
    codec, build = CASES[kind]
    record = build()
    path = codec.write(record, tmp_path / f"{kind}.nc", config={"k": 1})
    assert cf_problems(path) == []
    _same(record, codec.read(path))


@pytest.mark.parametrize("kind", ["planetary_case", "sidebands", "spur_case", "kinematics"])
def test_compliance_checker_finds_no_high_or_medium_failure(kind, tmp_path):
    codec, build = CASES[kind]
    schema, failed, errors = compliance_failures(codec.write(build(), tmp_path / f"{kind}.nc", config={}))
    assert [f for f in failed if not is_known(schema, f)] == []
    assert set(errors) <= set(KNOWN_CHECKER_ERRORS), errors


def test_time_coordinates_are_elapsed_seconds_read_back_as_numbers(tmp_path):
    path = PLANETARY_CASE.write(_planetary_case(), tmp_path / "p.nc", config={})
    with netCDF4.Dataset(path) as nc:
        t = nc["time"]
        assert (t.standard_name, t.axis) == ("time", "T") and t.units.startswith("s since ")
    back = PLANETARY_CASE.read(path)
    assert back.time_s.dtype == float and np.array_equal(back.time_s, _planetary_case().time_s)


def test_levels_in_db_have_units_1_and_say_what_0_db_is(tmp_path):
    path = PSD.write(_psd(), tmp_path / "psd.nc", config={})
    with netCDF4.Dataset(path) as nc:
        v = nc["psd_db"]
        assert v.units == "1" and "level in dB" in v.long_name
        assert v.decibel_reference == "1 (m s-2)2 Hz-1" and v.decibel_reference_units == "(m s-2)2 Hz-1"
    assert PSD.read(path).units == "m s-2"


def test_a_psd_written_before_the_decibel_attributes_still_reads_its_units(tmp_path):
    ds = PSD.to_dataset(_psd())
    for name in ("psd_db", "harmonic_power_db"):
        del ds[name].attrs["decibel_reference"], ds[name].attrs["decibel_reference_units"]
    assert PSD.decode(ds).units == "m s-2"


def test_rows_with_units_of_their_own_name_the_variable_that_holds_them(tmp_path):
    path = KINEMATICS.write(_kinematics(), tmp_path / "k.nc", config={})
    with netCDF4.Dataset(path) as nc:
        for name in ("printed_value", "computed_value"):
            assert "units" not in nc[name].ncattrs() and nc[name].units_variable == "printed_unit"
    ds = xr.Dataset({"x": ("row", np.ones(2), {"units_variable": "missing", "long_name": "x"})})
    with pytest.raises(ArtefactError, match="without a 'units' attribute: x"):
        write_artefact(ds, tmp_path / "bad.nc", schema="test/1", config={}, title="t")


def test_a_recording_label_named_like_a_cf_attribute_comes_back(tmp_path):
    back = RECORDING.read(RECORDING.write(_recording(), tmp_path / "r.nc", config={}))
    assert back.labels == {"severity": 0.0, "comment": "a label of the rig"}


# ------------------------------------------------------------------------------------------------ the rules can fail
def _write(tmp_path, **variables) -> Path:
    ds = xr.Dataset(variables, coords={"time": ("time", np.arange(3.0), {"units": "s", "long_name": "time"})})
    return write_artefact(ds, tmp_path / "t.nc", schema="test/1", config={}, title="t")


def test_the_rules_catch_a_variable_without_long_name(tmp_path):
    problems = cf_problems(_write(tmp_path, x=("time", np.ones(3), {"units": "m"})))
    assert "t.nc:x: no long_name" in problems


def test_the_rules_catch_a_long_name_that_is_the_identifier(tmp_path):
    problems = cf_problems(_write(tmp_path, mesh_force=("time", np.ones(3), {"units": "N", "long_name": "mesh force"})))
    assert any("mesh_force: long_name 'mesh force' is its identifier" in p for p in problems)


def test_the_rules_catch_units_that_are_not_udunits(tmp_path):
    problems = cf_problems(
        _write(tmp_path, x=("time", np.ones(3), {"units": "dB", "long_name": "sound pressure level in dB"}))
    )
    assert "t.nc:x: units 'dB' are not udunits" in problems
    assert "t.nc:x: a level in dB without decibel_reference" in problems


def test_the_rules_catch_an_incomplete_flag_and_a_time_coordinate_without_axis(tmp_path):
    flag = ("time", np.array([0, 1, 1], dtype=np.int8), {"units": "1", "long_name": "1 where stable"})
    problems = cf_problems(_write(tmp_path, stable=flag))
    assert "t.nc:stable: a 0/1 or flag variable without flag_values and flag_meanings" in problems
    assert "t.nc:time: a time coordinate with axis None and standard_name None" in problems
    assert "t.nc:time: a time coordinate in 's', not 's since <date>'" in problems

"""badinput: a matrix of bad inputs through the real command line, each a one-line error that says what to fix.

Every case runs ``gearfault <stage> ...`` (in-process through :func:`gearfault.cli.main`, a few of them
again as a real ``.venv/bin/gearfault`` process) and must

- exit with status 2 (a user error; 3 would be an internal error, a bug),
- print exactly one line to stderr, ``gearfault <stage>: error: <message>``, and log no warning,
- name the key or the file and the value in that line, and what would be valid or what to do,
- show no ``Traceback`` (``--debug`` shows it: :func:`test_debug_shows_the_traceback`).

Categories: config files and values, gear-set geometry, recordings (files, formats, channels, samples,
sampling rate), the tacho (pulses, pulses per revolution), FS-TAR model orders, and artefacts. The unit
tests of the same checks (tests/io, tests/signals, tests/tsmodels) call the library; these prove that
the message reaches the user of the command line intact.
"""

from __future__ import annotations

import json
import logging
import os
import subprocess
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import h5py
import netCDF4
import numpy as np
import pytest
import scipy.io
import scipy.io.wavfile

from gearfault.cli import main
from gearfault.io.artefacts import read_artefact, write_artefact
from gearfault.io.config import load_yaml
from gearfault.io.readers import write_recording
from gearfault.signals.recording import Recording
from tests.limits import HUNG_S

pytestmark = pytest.mark.badinput

REPO = Path(__file__).resolve().parents[1]
GEARFAULT = Path(sys.executable).with_name("gearfault")
FS = 51200.0
CARRIER_HZ = 6.0
SUN_HZ = CARRIER_HZ * (23 + 73) / 23  # the thesis rig's input shaft, where the tacho is


@dataclass
class Env:
    """A folder of inputs shared by the cases: good recordings and artefacts to spoil."""

    d: Path
    gearsets: dict
    good_h5: Path
    rig: Path
    tsa: Path

    def file(self, name: str) -> Path:
        return self.d / name


def _signal(duration_s: float = 1.2) -> tuple[np.ndarray, np.ndarray]:
    t = np.arange(int(FS * duration_s)) / FS
    x = np.sin(2 * np.pi * 73 * CARRIER_HZ * t) + 0.1 * np.random.default_rng(5).standard_normal(t.size)
    tacho = ((t * SUN_HZ) % 1.0 < 0.05).astype(float)
    return x, tacho


def _measured(env: Env, entry: dict | None = None, **over) -> dict:
    m = {"source": "recordings", "conditions": ["run1"], "samples_per_rev": 1024, "long_average_revs": 2}
    m["data_folders"] = [str(env.d)]
    if entry is not None:
        m["recordings"] = {"run1": entry}
    m.update(over)
    return {"measured": m, "gearsets": {"thesis_rig": env.gearsets["thesis_rig"]}}


@pytest.fixture(scope="module")
def env(tmp_path_factory) -> Env:
    from gearfault.stages.measured import run_recording, run_tsa

    d = tmp_path_factory.mktemp("badinput")
    gearsets = load_yaml(REPO / "config/config.yaml")["gearsets"]
    x, tacho = _signal()
    good = write_recording(Recording(x, FS, "accel", tacho=tacho), d / "good.h5")
    e = Env(d=d, gearsets=gearsets, good_h5=good, rig=d / "rig.nc", tsa=d / "tsa.nc")
    cfg = _measured(e, {"path": str(good), "channel": "accel", "tacho_channel": "tacho"})
    run_recording(cfg, "run1", e.rig)
    run_tsa(cfg, e.rig, e.tsa)
    return e


# ------------------------------------------------------------------------------------- argument builders
Case = tuple[list[str], list[str]]  # (argv, substrings the error line must contain)


def _validate(env: Env, name: str, text: str | bytes) -> tuple[list[str], Path]:
    p = env.file(f"{name}.yaml")
    if isinstance(text, bytes):
        p.write_bytes(text)
    else:
        p.write_text(text)
    return ["validate-config", str(p)], p


def _gearset_yaml(**over: object) -> str:
    g = {"n_teeth_sun": 24, "n_teeth_planet": 24, "n_teeth_ring": 72, "n_planets": 3}
    g |= {"module": {"module_m": 0.002, "pressure_angle_deg": 20.0}}
    g.update(over)
    return json.dumps({"gearsets": {"g": g}})  # JSON is YAML


def _record(env: Env, entry: dict, **over) -> list[str]:
    params = json.dumps(_measured(env, entry, **over))
    return ["measured", "recording", "--condition", "run1", "--params", params, "--out", str(env.file("out.nc"))]


def _tsa(env: Env, rig: Path, **over) -> list[str]:
    params = json.dumps(_measured(env, {"path": str(env.good_h5), "channel": "accel"}, **over))
    return ["measured", "tsa", "--inputs", str(rig), "--params", params, "--out", str(env.file("out_tsa.nc"))]


def _grid(env: Env, tsa: Path, **fstar) -> list[str]:
    params = {"fstar": {"na_range": [2, 6], "pa_range": [1, 3], **fstar}, "measured": {"gearset": "thesis_rig"}}
    params["gearsets"] = {"thesis_rig": env.gearsets["thesis_rig"]}
    return ["fstar", "grid", "--inputs", str(tsa), "--params", json.dumps(params), "--out", str(env.file("g.nc"))]


def _rig_with_pulses(env: Env, name: str, change: Callable[[np.ndarray], np.ndarray]) -> Path:
    """The good recording artefact with its pulse times changed (a tampered or foreign tacho)."""
    ds = read_artefact(env.rig)
    ds["pulse_time"].values[:] = change(ds["pulse_time"].values.copy())
    return write_artefact(ds, env.file(f"{name}.nc"), schema=ds.attrs["gearfault_schema"], config={}, title="x")


def _rig_from(env: Env, name: str, entry: dict) -> Path:
    """A recording artefact made by the recording stage from a manifest entry that it accepts."""
    from gearfault.stages.measured import run_recording

    return run_recording(_measured(env, entry), "run1", env.file(f"{name}.nc"))


def _npz(env: Env, name: str, **arrays) -> Path:
    p = env.file(f"{name}.npz")
    with open(p, "wb") as fh:
        np.savez(fh, **arrays)
    return p


def _truncated(env: Env, name: str, src: Path, fraction: float = 0.4) -> Path:
    p = env.file(name)
    data = src.read_bytes()
    p.write_bytes(data[: int(len(data) * fraction)])
    return p


# ------------------------------------------------------------------------------------------------ config
def c_yaml_syntax(env):
    argv, p = _validate(env, "syntax", "measured:\n  conditions: [healthy\n")
    return argv, [str(p), "line 3", "not valid YAML", "expected ','"]


def c_yaml_tab_indent(env):
    argv, p = _validate(env, "tab", "measured:\n\tsource: synthetic\n")
    return argv, [str(p), "line 2, column 1", "'\\t'"]


def c_yaml_duplicate_key(env):
    argv, p = _validate(env, "dup", "measured:\n  seed: 1\n  seed: 2\n")
    return argv, [str(p), "line 3", "'measured.seed' is given twice", "first on line 2", "delete one"]


def c_yaml_alias(env):
    argv, p = _validate(env, "alias", "measured:\n  conditions: &c [healthy]\nfstar:\n  pa_range: *c\n")
    return argv, [str(p), "line 2", "YAML anchor &c", "no anchors or aliases", "write the value out"]


def c_yaml_alias_expansion(env):
    # nine levels of ten aliases each: 10^9 strings once expanded, from eleven short lines
    lines = ["a0: &a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol, lol]"]
    lines += [f"a{i}: &a{i} [{', '.join([f'*a{i - 1}'] * 10)}]" for i in range(1, 10)]
    argv, p = _validate(env, "laughs", "\n".join(lines) + "\n")
    return argv, [str(p), "line 1", "YAML anchor &a0", "can expand without bound"]


def c_yaml_recursive_alias(env):
    argv, p = _validate(env, "recursive", "measured:\n  conditions: &loop [healthy, *loop]\n")
    return argv, [str(p), "line 2", "YAML anchor &loop", "write the value out"]


def c_yaml_nested_too_deep(env):
    argv, p = _validate(env, "deep", "measured:\n  conditions: " + "[" * 40 + "]" * 40 + "\n")
    return argv, [str(p), "line 2", "nested 17 levels deep", "more than the 16", "check the indentation"]


def c_params_duplicate_key(env):
    argv = ["modal-table", "--params", '{"modal_table": {}, "modal_table": {}}', "--out", str(env.file("m.nc"))]
    return argv, ["--params gives the key 'modal_table' twice", "delete one"]


def c_params_nested_too_deep(env):
    argv = ["modal-table", "--params", '{"a": ' + "[" * 30 + "]" * 30 + "}", "--out", str(env.file("m.nc"))]
    return argv, ["--params nests deeper than the 16 levels"]


def c_params_nesting_beyond_the_parser(env):
    argv = ["modal-table", "--params", '{"a": ' + "[" * 100_000 + "]" * 100_000 + "}", "--out", str(env.file("m.nc"))]
    return argv, ["--params nests deeper than the 16 levels"]


def c_yaml_key_not_text(env):
    argv, p = _validate(env, "int_key", "measured:\n  recordings:\n    1: {path: a.h5, channel: x}\n")
    return argv, [str(p), "line 3", "'measured.recordings.1' is read as a YAML int", "quote it, as '1'"]


def c_yaml_key_read_as_a_boolean(env):
    argv, p = _validate(env, "bool_key", "measured:\n  conditions: [on]\n  recordings:\n    on: {path: a}\n")
    return argv, [str(p), "line 4", "'measured.recordings.on' is read as a YAML bool", "quote it"]


def c_yaml_not_utf8(env):
    argv, p = _validate(env, "latin1", "measured:\n  source: synth\xe9tic\n".encode("latin-1"))
    return argv, [str(p), "line 2", "not UTF-8", "0xe9", "save the file as UTF-8"]


def c_config_top_level_list(env):
    argv, p = _validate(env, "toplist", "- measured\n- fstar\n")
    return argv, [str(p), "top level must be a mapping", "got list"]


def c_params_without_the_gear_sets(env):
    out = str(env.file("kin.nc"))
    return ["kinematics", "--params", "{}", "--out", out], [
        "config key 'kinematics.gearsets' = 'thesis_simulation'",
        "not under 'gearsets' (defined: none)",
        "define it there",
    ]


def c_config_file_missing(env):
    p = env.file("no_such_config.yaml")
    return ["validate-config", str(p)], [str(p), "config file not found"]


def c_config_path_is_a_folder(env):
    p = env.file("a_folder.yaml")
    p.mkdir(exist_ok=True)
    return ["validate-config", str(p)], [str(p), "is a folder, not a config file"]


def c_config_unknown_key(env):
    argv, p = _validate(env, "typo", "measured:\n  sampels_per_rev: 1024\n")
    return argv, [str(p), "unknown config key 'measured.sampels_per_rev'", "did you mean 'samples_per_rev'?"]


def c_config_wrong_type(env):
    argv, p = _validate(env, "type", "measured:\n  samples_per_rev: lots\n")
    return argv, [str(p), "'measured.samples_per_rev' = 'lots' (str)", "must be of type integer"]


def c_config_float_for_an_integer(env):
    argv, p = _validate(env, "float_int", "measured:\n  samples_per_rev: 2048.0\n")
    return argv, [str(p), "'measured.samples_per_rev' = 2048.0 (float)", "must be of type integer", "write 2048"]


def c_config_out_of_range(env):
    argv, p = _validate(env, "range", "measured:\n  speed_fluctuation: 0.7\n")
    return argv, [str(p), "'measured.speed_fluctuation' = 0.7", "must be >= 0 and < 0.5"]


def c_config_wrong_enum(env):
    argv, p = _validate(env, "enum", "measured:\n  interpolation: quadratic\n")
    return argv, [str(p), "'measured.interpolation' = 'quadratic'", "must be one of 'cubic', 'linear', 'bandlimited'"]


def c_config_nan(env):
    argv, p = _validate(env, "nan", "measured:\n  duration_s: .nan\n")
    return argv, [str(p), "'measured.duration_s' = nan", "must be a finite number"]


def c_config_infinity(env):
    argv, p = _validate(env, "inf", "fstar:\n  apd_threshold: .inf\n")
    return argv, [str(p), "'fstar.apd_threshold' = inf", "must be a finite number"]


def c_config_list_too_short(env):
    argv, p = _validate(env, "short_list", "fstar:\n  pa_range: [3]\n")
    return argv, [str(p), "'fstar.pa_range' = [3]", "must have at least 2 items"]


def c_params_not_an_object(env):
    argv = ["modal-table", "--params", "[1, 2]", "--out", str(env.file("m.nc"))]
    return argv, ["--params must be a JSON object", "got list"]


def c_manifest_entry_missing(env):
    argv, p = _validate(
        env,
        "manifest",
        "measured:\n  source: recordings\n  conditions: [baseline, week12]\n"
        "  recordings:\n    baseline: {path: b.tdms, channel: accel}\n",
    )
    return argv, [str(p), "'measured.recordings' has no entry for condition 'week12'", "add one with its path"]


def _two_wavs(env: Env, rates: tuple[float, float]) -> tuple[Path, Path]:
    from gearfault.io.readers import write_recording
    from gearfault.signals.recording import Recording

    out = []
    for name, fs in zip(("base", "later"), rates, strict=True):
        x = np.sin(2 * np.pi * 438.0 * np.arange(int(fs * 0.5)) / fs)
        p = env.file(f"{name}_{int(fs)}.wav")
        write_recording(Recording(signal=x, fs_hz=fs, channel="0", units="m s-2", source=str(p)), p)
        out.append(p)
    return out[0], out[1]


def _manifest_yaml(env: Env, a: Path, b: Path, extra: str = "") -> str:
    return (
        "measured:\n  source: recordings\n  conditions: [base, later]\n"
        f"  data_folders: [{env.d}]\n  recordings:\n"
        f"    base: {{path: {a}, channel: '0', nominal_speed_hz: 6.0}}\n"
        f"    later: {{path: {b}, channel: '0', nominal_speed_hz: 6.0{extra}}}\n"
    )


def c_manifest_two_sampling_rates(env):
    """Known from the headers before any job runs: both files and both rates, and a fix that can be followed."""
    a, b = _two_wavs(env, (51200.0, 25600.0))
    argv, _p = _validate(env, "tworates", _manifest_yaml(env, a, b))
    return argv, [
        "sampled at different rates",
        f"base ({a}) at 51200 Hz",
        f"later ({b}) at 25600 Hz",
        "nothing above 12800 Hz",
        "resample_poly",
    ]


def c_manifest_rate_disagrees_with_the_header(env):
    a, b = _two_wavs(env, (51200.0, 51200.0))
    argv, _p = _validate(env, "fsdiff", _manifest_yaml(env, a, b, ", fs_hz: 50000.0"))
    return argv, ["'measured.recordings.later.fs_hz' = 50000 Hz", "says 51200 Hz", "fix the manifest"]


def c_manifest_channel_not_in_the_file(env):
    a, b = _two_wavs(env, (51200.0, 51200.0))
    text = _manifest_yaml(env, a, b).replace(
        "later: {path: " + str(b) + ", channel: '0'", f"later: {{path: {b}, channel: '3'"
    )
    argv, _p = _validate(env, "nochan", text)
    return argv, ["'measured.recordings.later'", str(b), "'3'"]


def c_manifest_entry_without_path(env):
    argv, p = _validate(
        env, "nopath", "measured:\n  source: recordings\n  conditions: [a]\n  recordings:\n    a: {channel: accel}\n"
    )
    return argv, [str(p), "'measured.recordings.a'", "'path' is a required property"]


def c_reference_condition_not_listed(env):
    argv, p = _validate(env, "ref", "measured:\n  conditions: [healthy, mild_pitting]\n  reference_condition: base\n")
    return argv, [str(p), "'measured.reference_condition' = 'base'", "must be one of measured.conditions"]


def c_condition_name_not_a_file_name(env):
    argv, p = _validate(env, "cname", "measured:\n  conditions: [healthy, run/2]\n")
    return argv, [str(p), "'measured.conditions' has 'run/2'", "letters, digits, '_' or '-'"]


# ---------------------------------------------------------------------------------------------- geometry
def g_not_concentric(env):
    argv, p = _validate(env, "nonconc", _gearset_yaml(n_teeth_sun=20, n_teeth_planet=30, n_teeth_ring=72))
    return argv, [str(p), "'gearsets.g'", "centre_distance_m = 42.0000 mm", "no involute mesh", "check the tooth"]


def g_cannot_be_assembled(env):
    argv, p = _validate(env, "assembly", _gearset_yaml(n_planets=5))
    return argv, [str(p), "'gearsets.g'", "cannot be assembled", "(Z_s + Z_r)/N = 96/5", "allow_unassemblable"]


def g_planets_overlap(env):
    argv, p = _validate(env, "overlap", _gearset_yaml(n_teeth_sun=10, n_teeth_planet=40, n_teeth_ring=90, n_planets=5))
    return argv, [str(p), "'gearsets.g'", "planets 1 and 2 overlap", "84.0000 mm across", "at most 3 fit"]


def g_ring_too_small(env):
    argv, p = _validate(env, "ring", _gearset_yaml(n_teeth_sun=50, n_teeth_planet=30, n_teeth_ring=40))
    return argv, [str(p), "'gearsets.g'", "Z_s + 2 Z_p = 110 against Z_r = 40", "cannot both mesh"]


def g_ring_not_larger_than_planet(env):
    argv, p = _validate(env, "ringplanet", _gearset_yaml(n_teeth_ring=24))
    return argv, [str(p), "'gearsets.g'", "n_teeth_ring = 24: must exceed n_teeth_planet = 24"]


def g_module_not_positive(env):
    argv, p = _validate(env, "module", _gearset_yaml(module={"module_m": 0.0, "pressure_angle_deg": 20.0}))
    return argv, [str(p), "'gearsets.g.module.module_m' = 0.0 m", "must be > 0 m"]


def g_planet_angles_count(env):
    argv, p = _validate(env, "angles", _gearset_yaml(planet_angles_deg=[0, 120]))
    return argv, [str(p), "'gearsets.g.planet_angles_deg' = [0, 120]", "one angle per planet (n_planets = 3)"]


def g_planet_angles_not_increasing(env):
    argv, p = _validate(env, "angles2", _gearset_yaml(planet_angles_deg=[0, 240, 120]))
    return argv, [str(p), "'gearsets.g.planet_angles_deg' = [0, 240, 120]", "must increase strictly"]


def g_input_is_the_fixed_member(env):
    argv, p = _validate(env, "members", _gearset_yaml(fixed_member="sun", input_member="sun"))
    return argv, [str(p), "'gearsets.g'", "input_member = 'sun': must differ from fixed_member = 'sun'"]


def g_neither_radii_nor_module(env):
    argv, p = _validate(env, "neither", _gearset_yaml(module=None).replace(', "module": null', ""))
    return argv, [str(p), "'gearsets.g'", "give exactly one of 'radii'", "got neither"]


def g_tip_inside_base_circle(env):
    radii = dict(load_yaml(REPO / "config/config.yaml")["gearsets"]["thesis_simulation"]["radii"])
    radii["tip_radius_sun_m"] = 0.02
    g = {"n_teeth_sun": 28, "n_teeth_planet": 36, "n_teeth_ring": 100, "n_planets": 3, "radii": radii}
    argv, p = _validate(env, "tip", json.dumps({"gearsets": {"g": g | {"allow_unassemblable": True}}}))
    return argv, [str(p), "'gearsets.g'", "tip_radius_sun_m = 20.0000 mm: must exceed base_radius_sun_m"]


# -------------------------------------------------------------------------------------------- recordings
def r_file_missing(env):
    p = env.file("nope.h5")
    return _record(env, {"path": str(p), "channel": "accel"}), [str(p), "recording not found", "check the path"]


def r_unknown_extension(env):
    p = env.file("run1.xyz")
    p.write_text("1,2,3\n")
    return _record(env, {"path": str(p), "channel": "accel"}), [str(p), "unknown recording format '.xyz'", ".tdms"]


def r_wrong_format_for_extension(env):
    p = env.file("text.npz")
    p.write_text("time,accel\n0,1\n")
    return _record(env, {"path": str(p), "channel": "accel"}), [
        str(p),
        "cannot read as npz",
        "gearfault never unpickles",
        "is the file complete and in this format?",
    ]


def r_truncated_hdf5(env):
    p = _truncated(env, "trunc.h5", env.good_h5)
    return _record(env, {"path": str(p), "channel": "accel"}), [
        str(p),
        "HDF5 superblock declares",
        "truncated",
        "copy it again",
    ]


def r_truncated_mat(env):
    x, _ = _signal()
    src = env.file("full.mat")
    scipy.io.savemat(src, {"accel": x, "fs_hz": FS})
    p = _truncated(env, "trunc.mat", src)
    return _record(env, {"path": str(p), "channel": "accel"}), [
        str(p),
        "MAT data elements",
        "truncated",
        "copy it again",
    ]


def r_pickled_npy(env):
    p = env.file("objects.npy")
    np.save(p, np.array([{"accel": 1.0}], dtype=object))
    entry = {"path": str(p), "channel": "0", "fs_hz": FS, "nominal_speed_hz": CARRIER_HZ}
    return _record(env, entry), [str(p), "cannot read as npy", "Python objects"]


def r_missing_channel(env):
    entry = {"path": str(env.good_h5), "channel": "vib", "tacho_channel": "tacho"}
    return _record(env, entry), [str(env.good_h5), "channel 'vib' not found", "the file has 'accel', 'tacho'"]


def r_missing_tacho_channel(env):
    entry = {"path": str(env.good_h5), "channel": "accel", "tacho_channel": "rpm"}
    return _record(env, entry), [str(env.good_h5), "tacho channel 'rpm' not found", "the file has 'accel', 'tacho'"]


def r_nan_samples(env):
    x, _ = _signal()
    x[37] = np.nan
    p = _npz(env, "nan", accel=x, fs_hz=FS)
    entry = {"path": str(p), "channel": "accel", "nominal_speed_hz": CARRIER_HZ}
    return _record(env, entry), [str(p), "'accel' has 1 NaN/Inf samples (first at sample 37)", "clean or cut"]


def _matrix_case(env, ext: str):
    x, _ = _signal()
    m = np.vstack([x, x, x])
    p = env.file(f"matrix{ext}")
    if ext == ".npz":
        np.savez(p, accel=m, fs_hz=FS)
    elif ext == ".mat":
        scipy.io.savemat(p, {"accel": m, "fs_hz": FS})
    else:
        with h5py.File(p, "w") as f:
            f.create_dataset("accel", data=m)
            f.attrs["fs_hz"] = FS
    entry = {"path": str(p), "channel": "accel", "nominal_speed_hz": CARRIER_HZ}
    return _record(env, entry), [str(p), f"channel 'accel' has shape (3, {x.size})", "one row or column"]


def r_matrix_channel_npz(env):
    return _matrix_case(env, ".npz")


def r_matrix_channel_mat(env):
    return _matrix_case(env, ".mat")


def r_matrix_channel_hdf5(env):
    return _matrix_case(env, ".h5")


def r_netcdf_fill_values(env):
    x, _ = _signal()
    p = env.file("gap.nc")
    with netCDF4.Dataset(p, "w") as d:
        d.createDimension("time", x.size)
        v = d.createVariable("accel", "f8", ("time",), fill_value=-999.0)
        v[:1234] = x[:1234]  # the rest is never written: it reads as the fill value
        d.fs_hz = FS
    entry = {"path": str(p), "channel": "accel", "nominal_speed_hz": CARRIER_HZ}
    return _record(env, entry), [str(p), "missing samples", "first at sample 1234", "_FillValue", "fill the gap"]


def r_hdf5_missing_value(env):
    x, _ = _signal()
    x[5000:5010] = -1e20
    p = env.file("missing.h5")
    with h5py.File(p, "w") as f:
        f.create_dataset("accel", data=x).attrs["missing_value"] = -1e20
        f.attrs["fs_hz"] = FS
    entry = {"path": str(p), "channel": "accel", "nominal_speed_hz": CARRIER_HZ}
    return _record(env, entry), [str(p), "10 missing samples", "first at sample 5000", "missing_value"]


def r_recording_is_a_device(env):
    # a .h5 name for /dev/null: a regression would read an empty file and fail on another message, never hang
    p = env.file("device.h5")
    if not p.is_symlink():
        p.symlink_to("/dev/null")
    entry = {"path": str(p), "channel": "accel", "fs_hz": FS, "nominal_speed_hz": CARRIER_HZ}
    argv = _record(env, entry, data_folders=[str(env.d), "/dev"])  # the link resolves to /dev/null
    return argv, [f"{p}: is a device, not a regular file", "give the path of a recording file"]


def r_recording_under_a_symlink_loop(env):
    loop = env.file("rec_loop")
    if not loop.is_symlink():
        loop.symlink_to(loop)
    entry = {"path": str(loop / "run.h5"), "channel": "accel", "nominal_speed_hz": CARRIER_HZ}
    return _record(env, entry), [
        "'measured.recordings.run1.path'",
        str(loop / "run.h5"),
        "a symbolic link on the path points back at itself",
    ]


def r_csv_time_gap(env):
    x, _ = _signal()
    t = np.arange(x.size) / FS
    keep = np.r_[0:3000, 3005 : x.size]  # five samples lost
    p = env.file("gap.csv")
    p.write_text(
        "time,accel\n" + "".join(f"{float(t[k])!r},{float(x[k])!r}\n" for k in keep.tolist()), encoding="utf-8"
    )
    entry = {"path": str(p), "channel": "accel", "nominal_speed_hz": CARRIER_HZ}
    return _record(env, entry), [str(p), "at data row 3001", "6 times its usual step", "samples are missing"]


def r_csv_decimal_commas(env):
    p = env.file("comma.csv")
    p.write_text("time;accel\n0,0;1,5\n0,001;2,5\n0,002;3,5\n", encoding="utf-8")
    entry = {"path": str(p), "channel": "accel", "nominal_speed_hz": CARRIER_HZ}
    return _record(env, entry), [str(p), "line 2 writes numbers with a decimal comma", "export the file with a decimal"]


def r_no_sampling_rate(env):
    x, _ = _signal()
    p = env.file("nofs.npy")
    np.save(p, x)
    entry = {"path": str(p), "channel": "0", "nominal_speed_hz": CARRIER_HZ}
    return _record(env, entry), [str(p), "stores no sampling rate", "give fs_hz in the manifest"]


def r_sampling_rate_disagrees(env):
    entry = {"path": str(env.good_h5), "channel": "accel", "tacho_channel": "tacho", "fs_hz": 48000}
    return _record(env, entry), [str(env.good_h5), "fs_hz = 48000 Hz in the manifest", "says 51200 Hz", "fix"]


def r_sampling_rate_not_positive(env):
    entry = {"path": str(env.good_h5), "channel": "accel", "fs_hz": 0}
    return _record(env, entry), ["'measured.recordings.run1.fs_hz' = 0 Hz", "must be > 0 Hz"]


def r_stored_sampling_rate_invalid(env):
    x, _ = _signal()
    p = _npz(env, "fsneg", accel=x, fs_hz=-51200.0)
    entry = {"path": str(p), "channel": "accel", "nominal_speed_hz": CARRIER_HZ}
    return _record(env, entry), [str(p), "sampling rate stored in the file (fs_hz) is -51200.0 Hz", "fix the file"]


def r_too_short(env):
    p = _npz(env, "short", accel=np.array([0.5]), fs_hz=FS)
    entry = {"path": str(p), "channel": "accel", "nominal_speed_hz": CARRIER_HZ}
    return _record(env, entry), [str(p), "channel 'accel' has 1 sample(s)", "needs at least 2"]


def r_csv_header_only(env):
    p = env.file("header.csv")
    p.write_text("time,accel\n")
    entry = {"path": str(p), "channel": "accel", "nominal_speed_hz": CARRIER_HZ}
    return _record(env, entry), [str(p), "a header row (time, accel) but no data rows", "is the file complete?"]


def r_csv_time_not_increasing(env):
    p = env.file("time.csv")
    p.write_text("time,accel\n0.0,1\n0.5,2\n0.5,3\n1.0,4\n")
    entry = {"path": str(p), "channel": "accel", "nominal_speed_hz": CARRIER_HZ}
    return _record(env, entry), [str(p), "column 'time' must increase", "data row 3 has 0.5 after 0.5"]


def r_complex_samples(env):
    x, _ = _signal()
    p = env.file("complex.npy")
    np.save(p, x.astype(complex))
    entry = {"path": str(p), "channel": "0", "fs_hz": FS, "nominal_speed_hz": CARRIER_HZ}
    return _record(env, entry), [str(p), "channel '0' holds samples complex numbers", "real samples"]


def r_path_is_a_folder(env):
    p = env.file("folder.h5")
    p.mkdir(exist_ok=True)
    return _record(env, {"path": str(p), "channel": "accel"}), [str(p), "is a folder, not a recording file"]


def r_values_beyond_float32(env):
    x, _ = _signal()
    p = _npz(env, "huge", accel=x * 1e300, fs_hz=FS)
    entry = {"path": str(p), "channel": "accel", "nominal_speed_hz": CARRIER_HZ}
    return _record(env, entry), [str(p), "channel 'accel' reaches", "beyond the float32 range", "sensitivity"]


def r_too_short_for_the_average(env):
    x, tacho = _signal(0.2)
    rig = _rig_from(
        env,
        "short_rig",
        {
            "path": str(_npz(env, "short_run", accel=x, tacho=tacho, fs_hz=FS)),
            "channel": "accel",
            "tacho_channel": "tacho",
        },
    )
    return _tsa(env, rig), [str(rig), "covers 0.96 revolutions", "needs at least 2", "record longer"]


def r_sensitivity_zero(env):
    entry = {"path": str(env.good_h5), "channel": "accel", "tacho_channel": "tacho", "sensitivity": 0}
    return _record(env, entry), [str(env.good_h5), "sensitivity = 0", "must be a finite non-zero number"]


# ------------------------------------------------------------------------------------------------- tacho
def t_no_pulses(env):
    x, _ = _signal()
    p = _npz(env, "flat_tacho", accel=x, tacho=np.zeros(x.size), fs_hz=FS)
    entry = {"path": str(p), "channel": "accel", "tacho_channel": "tacho"}
    return _record(env, entry), [str(p), "tacho is constant (0 throughout)", "give nominal_speed_hz instead"]


def t_one_pulse(env):
    x, _ = _signal()
    tacho = np.zeros(x.size)
    tacho[1000:1100] = 5.0
    p = _npz(env, "one_pulse", accel=x, tacho=tacho, fs_hz=FS)
    entry = {"path": str(p), "channel": "accel", "tacho_channel": "tacho"}
    return _record(env, entry), [str(p), "tacho has 1 rising edge(s) through 2.5 in 1.2 s", "at least 2 pulses"]


def t_nan_in_tacho(env):
    x, tacho = _signal()
    tacho[99] = np.nan
    p = _npz(env, "nan_tacho", accel=x, tacho=tacho, fs_hz=FS)
    entry = {"path": str(p), "channel": "accel", "tacho_channel": "tacho"}
    return _record(env, entry), [str(p), "tacho contains NaN or Inf samples"]


def t_tacho_length(env):
    x, tacho = _signal()
    p = _npz(env, "tacho_len", accel=x, tacho=tacho[:1000], fs_hz=FS)
    entry = {"path": str(p), "channel": "accel", "tacho_channel": "tacho"}
    return _record(env, entry), [str(p), "tacho has 1000 samples, the signal 61440"]


def t_non_monotonic_pulses(env):
    def swap(p):
        p[4], p[5] = p[5], p[4]
        return p

    rig = _rig_with_pulses(env, "swapped", swap)
    return _tsa(env, rig), [str(rig), "tacho pulse times must increase strictly", "pulse 5 at"]


def t_pulses_after_the_record(env):
    rig = _rig_with_pulses(env, "late", lambda p: p + 100.0)
    return _tsa(env, rig), [str(rig), "first tacho pulse at 100", "outside the record (0 to 1.19998 s)", "seconds"]


def t_pulses_per_rev_inconsistent(env):
    rig = _rig_from(
        env, "ppr50", {"path": str(env.good_h5), "channel": "accel", "tacho_channel": "tacho"} | {"pulses_per_rev": 50}
    )
    return _tsa(env, rig), [str(rig), "covers 0.14 revolutions", "208.696 per revolution", "(pulses_per_rev)"]


def t_pulses_per_rev_zero(env):
    entry = {"path": str(env.good_h5), "channel": "accel", "tacho_channel": "tacho", "pulses_per_rev": 0}
    return _record(env, entry), ["'measured.recordings.run1.pulses_per_rev' = 0", "must be > 0"]


def t_no_speed_reference(env):
    return _record(env, {"path": str(env.good_h5), "channel": "accel"}), [
        "'measured.recordings.run1'",
        "give tacho_channel or nominal_speed_hz",
    ]


def t_nominal_speed_absurd(env):
    rig = _rig_from(env, "fast", {"path": str(env.good_h5), "channel": "accel", "nominal_speed_hz": 1e6})
    return _tsa(env, rig), [str(rig), "1.23e+09 angle-grid points", "nominal_speed_hz = 1e+06", "check the speed"]


# ------------------------------------------------------------------------------------------ model orders
def m_na_range_empty(env):
    return _grid(env, env.tsa, na_range=[6, 2]), ["'fstar.na_range' = [6, 2]", "first value must not exceed"]


def m_na_range_negative(env):
    return _grid(env, env.tsa, na_range=[-3, 2]), ["'fstar.na_range.0' = -3", "must be >= 1"]


def m_pa_range_zero(env):
    return _grid(env, env.tsa, pa_range=[0, 3]), ["'fstar.pa_range.0' = 0", "must be >= 1"]


def m_na_range_not_integer(env):
    return _grid(env, env.tsa, na_range=[2.5, 4]), ["'fstar.na_range.0' = 2.5 (float)", "must be of type integer"]


def m_na_larger_than_the_data(env):
    return _grid(env, env.tsa, na_range=[2, 2000]), [
        str(env.tsa),
        "FS-TAR(2000)[3,3] (na_range up to 2000",
        "1024-sample record",
        "lower na_range to at most 145",
    ]


def m_pa_larger_than_the_data(env):
    return _grid(env, env.tsa, pa_range=[1, 600]), [
        str(env.tsa),
        "pa_range up to 600",
        "pa_range to at most 72",
    ]


def m_variance_basis_zero(env):
    return _grid(env, env.tsa, ps_grid=0), ["'fstar.ps_grid' = 0", "must be >= 1"]


def m_extended_basis_below_the_grid(env):
    argv = _grid(env, env.tsa, pa_range=[3, 5], extended_basis=2)
    argv[1:3] = ["model", "--inputs"]
    argv.insert(4, str(env.file("grid_not_needed.nc")))
    return argv, ["'fstar.extended_basis' = 2", "must be at least fstar.pa_range[0]"]


# --------------------------------------------------------------------------------------------- artefacts
def a_missing(env):
    p = env.file("no_tsa.nc")
    return _grid(env, p), [str(p), "artefact not found", "run the stage that writes it"]


def a_not_netcdf(env):
    p = env.file("notes.nc")
    p.write_text("not a netCDF file\n")
    return _grid(env, p), [str(p), "not a readable netCDF file", "rerun the stage that writes it"]


def a_empty_file(env):
    p = env.file("empty.nc")
    p.write_bytes(b"")
    return _grid(env, p), [str(p), "not a readable netCDF file", "delete it"]


def a_truncated(env):
    p = _truncated(env, "trunc_tsa.nc", env.tsa, 0.5)
    return _grid(env, p), [str(p), "not a readable netCDF file", "delete it and rerun"]


def a_wrong_schema(env):
    return _grid(env, env.rig), [
        str(env.rig),
        "artefact schema 'gearfault.measured.recording/4'",
        "expected 'gearfault.measured.tsa/3'",
    ]


def a_foreign_netcdf(env):
    import xarray as xr

    p = env.file("foreign.nc")
    xr.Dataset({"x": ("t", np.arange(3.0))}).to_netcdf(p)
    return _grid(env, p), [str(p), "a netCDF file, but not a gearfault artefact"]


def a_path_is_a_folder(env):
    p = env.file("a_folder.nc")
    p.mkdir(exist_ok=True)
    return _grid(env, p), [str(p), "a folder, not an artefact file"]


def _altered(env, name, drop_var=None, drop_attr=None):
    import netCDF4

    p = env.file(name)
    p.write_bytes(env.tsa.read_bytes())
    with netCDF4.Dataset(p, "a") as nc:
        if drop_attr:
            nc.delncattr(drop_attr)
        if drop_var:
            nc.renameVariable(drop_var, "something_else")
    return p


def a_variable_removed(env):
    var = next(v for v in read_artefact(env.tsa).data_vars)
    p = _altered(env, "altered_var.nc", drop_var=var)
    return _grid(env, p), [str(p), f"lacks {var}", "altered after it was written", "rerun the stage"]


def a_attribute_removed(env):
    p = _altered(env, "altered_attr.nc", drop_attr="samples_per_rev")
    return _grid(env, p), [str(p), "lacks attribute samples_per_rev", "delete it and rerun"]


def _kinematics_to(env: Env, out: Path) -> list[str]:
    kinematics = {"gearsets": ["thesis_rig"], "operating_points": {"thesis_rig": {"carrier_speed_hz": 6.0}}}
    params = {"gearsets": {"thesis_rig": env.gearsets["thesis_rig"]}, "kinematics": kinematics}
    return ["kinematics", "--params", json.dumps(params), "--out", str(out)]


def a_out_is_a_fifo(env):
    p = env.file("out_fifo.nc")
    if not p.exists():
        os.mkfifo(p)
    return _kinematics_to(env, p), [str(p), "the output path is a FIFO, not a regular file", "give a file path"]


def a_out_is_a_folder(env):
    p = env.file("out_folder.nc")
    p.mkdir(exist_ok=True)
    return _kinematics_to(env, p), [str(p), "the output path is a folder, not a regular file"]


def a_out_name_too_long(env):
    p = env.file("k" * 250 + ".nc")
    return _kinematics_to(env, p), [str(p), "cannot write the output (File name too long)", "shorten the file"]


def a_out_under_a_symlink_loop(env):
    loop = env.file("loop")
    if not loop.is_symlink():
        loop.symlink_to(loop)
    p = loop / "k.nc"
    return _kinematics_to(env, p), [str(p), "Too many levels of symbolic links", "points back at itself"]


def a_wrong_number_of_inputs(env):
    argv = _grid(env, env.tsa)
    argv.insert(argv.index("--params"), str(env.tsa))
    return argv, ["gearfault fstar grid: give 1 input artefact(s) with --inputs"]


# ------------------------------------------------- what the readers verify: length, indirection, layout, time
def _nominal(p: Path, **over) -> dict:
    return {"path": str(p), "channel": "accel", "nominal_speed_hz": CARRIER_HZ} | over


def _written(env: Env, name: str, **kw) -> Path:
    x, tacho = _signal()
    return write_recording(Recording(x, FS, "accel", tacho=tacho), env.file(name), **kw)


def r_truncated_wav(env):
    p = _truncated(env, "trunc.wav", _written(env, "full.wav"), 0.7)
    return _record(env, _nominal(p, channel="0")), [
        str(p),
        "the WAV header declares",
        "the file is truncated",
        "copy it again",
    ]


def r_unfinished_wav(env):
    src = _written(env, "stream.wav")
    raw = bytearray(src.read_bytes())
    at = raw.index(b"data") + 4
    raw[at : at + 4] = b"\xff\xff\xff\xff"  # what a recorder writes before it knows the length
    p = env.file("unfinished.wav")
    p.write_bytes(bytes(raw))
    return _record(env, _nominal(p, channel="0")), [str(p), "0xFFFFFFFF", "never finalised", "finalise the file"]


def r_truncated_npy(env):
    p = _truncated(env, "trunc.npy", _written(env, "full.npy"), 0.9)
    return _record(env, _nominal(p, channel="0", fs_hz=FS)), [
        str(p),
        "NPY header declares an array of shape (2, 61440)",
        "truncated",
    ]


def r_truncated_npz(env):
    p = _truncated(env, "trunc.npz", _written(env, "full.npz"), 0.9)
    return _record(env, _nominal(p)), [str(p), "cannot read as npz", "is the file complete"]


def r_truncated_mat73(env):
    p = _truncated(env, "trunc73.mat", _written(env, "full73.mat", mat_version="7.3"), 0.9)
    return _record(env, _nominal(p)), [str(p), "HDF5 superblock declares", "truncated", "copy it again"]


def r_truncated_netcdf4(env):
    p = _truncated(env, "trunc4.nc", _written(env, "full4.nc"), 0.9)
    return _record(env, _nominal(p)), [str(p), "HDF5 superblock declares", "truncated", "copy it again"]


def r_truncated_netcdf3(env):
    x, _ = _signal()
    src = env.file("full3.nc")
    with netCDF4.Dataset(src, "w", format="NETCDF3_CLASSIC") as d:
        d.createDimension("time", x.size)
        d.createVariable("accel", "f8", ("time",))[:] = x
        d.fs_hz = FS
    p = _truncated(env, "trunc3.nc", src, 0.9)
    return _record(env, _nominal(p)), [str(p), "netCDF-3 file holds", "fewer than its header declares", "truncated"]


def r_truncated_tdms(env):
    p = _truncated(env, "trunc.tdms", _written(env, "full.tdms"), 0.9)
    entry = _nominal(p, channel="data/accel")
    return _record(env, entry), [str(p), "last segment declares more data than the file holds", "truncated"]


def r_csv_last_row_cut(env):
    p = env.file("cut.csv")
    p.write_text("time,accel,tacho\n0.0,1.0,0\n0.001,2.0,0\n0.002,3.0\n")
    return _record(env, _nominal(p)), [
        str(p),
        "the last line ('0.002,3.0') has 2 of the header's 3 columns",
        "truncated",
    ]


def r_csv_without_a_last_line_end(env):
    p = env.file("noend.csv")
    p.write_text("time,accel\n0.0,1.0\n0.001,2.0\n0.002,3.0")
    return _record(env, _nominal(p)), [str(p), "the last line ('0.002,3.0') has no line end", "end it with a newline"]


def r_csv_time_jitter(env):
    x, _ = _signal()
    t = np.arange(x.size) / FS
    t[20000:] += 0.3 / FS  # the logger's clock slipped by a third of a sample
    p = env.file("slip.csv")
    p.write_text("time,accel\n" + "".join(f"{a!r},{b!r}\n" for a, b in zip(t.tolist(), x.tolist(), strict=True)))
    return _record(env, _nominal(p)), [str(p), "column 'time' is off the uniform time grid at data row", "resample"]


def _indirect(env: Env, name: str, kind: str, ext: str = ".h5") -> Path:
    """A good recording plus a channel 'accel2' whose samples live in another file."""
    other = env.file("elsewhere.h5")
    if not other.exists():
        with h5py.File(other, "w") as f:
            f["x"] = _signal()[0]
    p = _written(env, name + ext, **({"mat_version": "7.3"} if ext == ".mat" else {}))
    with h5py.File(p, "a") as f:
        if kind == "link":
            f["accel2"] = h5py.ExternalLink(str(other), "/x")
        elif kind == "virtual":
            n = f["accel"].shape[0]
            layout = h5py.VirtualLayout(shape=(n,), dtype="f8")
            layout[:] = h5py.VirtualSource(str(other), "x", shape=(n,))
            f.create_virtual_dataset("accel2", layout)
        else:
            raw = env.file("elsewhere.bin")
            _signal()[0].tofile(raw)
            f.create_dataset(
                "accel2", shape=(_signal()[0].size,), dtype="f8", external=[(str(raw), 0, _signal()[0].size * 8)]
            )
    return p


def r_hdf5_external_link(env):
    p = _indirect(env, "extlink", "link")
    return _record(env, _nominal(p, channel="accel2")), [
        str(p),
        "'accel2' is an external link to",
        "copy the samples into the file",
    ]


def r_hdf5_virtual_dataset(env):
    p = _indirect(env, "virtual", "virtual")
    return _record(env, _nominal(p, channel="accel2")), [
        str(p),
        "'accel2' is a virtual dataset of samples in",
        "h5copy",
    ]


def r_hdf5_external_raw_storage(env):
    p = _indirect(env, "extraw", "raw")
    return _record(env, _nominal(p, channel="accel2")), [
        str(p),
        "stored in the raw file",
        "elsewhere.bin",
        "copy the samples",
    ]


def r_netcdf_external_link(env):
    p = _indirect(env, "extlink_nc", "link", ".nc")
    return _record(env, _nominal(p, channel="accel2")), [
        str(p),
        "'accel2' is an external link to",
        "measured.data_folders",
    ]


def r_mat73_virtual_dataset(env):
    p = _indirect(env, "virtual73", "virtual", ".mat")
    return _record(env, _nominal(p, channel="accel2")), [str(p), "'accel2' is a virtual dataset", "copy the samples"]


def _matrix_npz(env: Env) -> Path:
    x, tacho = _signal()
    return _npz(env, "matrix2", data=np.c_[x, tacho], fs_hz=FS)


def r_matrix_index_out_of_range(env):
    p = _matrix_npz(env)
    entry = _nominal(p, channel="data", channel_axis=1, channel_index=2)
    return _record(env, entry), [str(p), "channel_index = 2", "has 2 columns along channel_axis = 1", "from 0 to 1"]


def r_matrix_pick_on_a_vector(env):
    x, _ = _signal()
    p = _npz(env, "vector", accel=x, fs_hz=FS)
    entry = _nominal(p, channel_axis=0, channel_index=0)
    return _record(env, entry), [str(p), f"channel 'accel' has shape ({x.size},)", "remove them from the manifest"]


def r_matrix_index_without_axis(env):
    p = _matrix_npz(env)
    return _record(env, _nominal(p, channel="data", channel_index=0)), [
        str(p),
        "without channel_axis",
        "give channel_axis",
    ]


def r_matrix_axis_without_index(env):
    p = _matrix_npz(env)
    return _record(env, _nominal(p, channel="data", channel_axis=1)), [
        str(p),
        "without channel_index",
        "give the row or column",
    ]


def r_matrix_tacho_index_without_tacho(env):
    p = _matrix_npz(env)
    entry = _nominal(p, channel="data", channel_axis=1, channel_index=0, tacho_index=1)
    return _record(env, entry), [str(p), "tacho_index is given without tacho_channel", "name the tacho's variable"]


def r_matrix_of_three_axes(env):
    p = env.file("cube.h5")
    with h5py.File(p, "w") as f:
        f["data"] = np.zeros((2, 3, 1000))
    entry = _nominal(p, channel="data", channel_axis=0, channel_index=0, fs_hz=FS)
    return _record(env, entry), [
        str(p),
        "channel 'data' has shape (2, 3, 1000)",
        "pick a row or column of a 2-D variable",
    ]


def r_npy_channel_index(env):
    p = _written(env, "rows.npy")
    entry = _nominal(p, channel="0", fs_hz=FS, channel_axis=1, channel_index=0)
    return _record(env, entry), [str(p), "NPY file's channels are named by their index", "give channel: '<index>'"]


def r_pick_on_a_wav(env):
    p = _written(env, "pick.wav")
    entry = _nominal(p, channel="0", channel_axis=0, channel_index=0)
    return _record(env, entry), [str(p), "WAV channels are 1-D", "remove channel_axis"]


def r_tacho_at_another_rate(env):
    x, tacho = _signal()
    p = env.file("two_rates.h5")
    with h5py.File(p, "w") as f:
        f["accel"], f["tacho"] = x, tacho
        f["accel"].attrs["fs_hz"], f["tacho"].attrs["fs_hz"] = FS, FS / 2
    entry = {"path": str(p), "channel": "accel", "tacho_channel": "tacho"}
    return _record(env, entry), [str(p), "sampled at 51200 Hz", "'tacho' at 25600 Hz", "the tacho must share"]


def r_channel_rate_not_positive(env):
    x, _ = _signal()
    p = env.file("bad_channel_rate.h5")
    with h5py.File(p, "w") as f:
        f["accel"] = x
        f["accel"].attrs["fs_hz"] = -5.0
    return _record(env, _nominal(p)), [str(p), "(accel's fs_hz) is -5.0 Hz", "must be a positive number"]


def r_recording_is_a_fifo(env):
    p = env.file("fifo.csv")
    if not p.exists():
        os.mkfifo(p)
    return _record(env, _nominal(p)), [f"{p}: is a FIFO, not a regular file", "give the path of a recording file"]


def r_recording_is_a_symlink_to_a_folder(env):
    p = env.file("dir_link.h5")
    if not p.is_symlink():
        p.symlink_to(env.d)
    return _record(env, _nominal(p)), [f"{p}: is a folder, not a recording file", "give the path of the file"]


# ------------------------------------------------------------------------------------- more config values
def c_manifest_channel_axis_not_0_or_1(env):
    argv, p = _validate(
        env, "axis2", "measured:\n  recordings:\n    run1: {path: a.mat, channel: data, channel_axis: 2}\n"
    )
    return argv, [str(p), "'measured.recordings.run1.channel_axis' = 2", "must be one of 0, 1, None"]


def c_manifest_channel_index_negative(env):
    text = "measured:\n  recordings:\n    run1: {path: a.mat, channel: data, channel_axis: 1, channel_index: -1}\n"
    argv, p = _validate(env, "index_neg", text)
    return argv, [str(p), "'measured.recordings.run1.channel_index' = -1", "must be >= 0"]


def c_manifest_unknown_key(env):
    argv, p = _validate(env, "chanel", "measured:\n  recordings:\n    run1: {path: a.mat, chanel: accel}\n")
    return argv, [str(p), "'measured.recordings.run1.chanel'", "did you mean 'channel'?"]


def c_data_folders_empty(env):
    argv, p = _validate(env, "nofolders", "measured:\n  data_folders: []\n")
    return argv, [str(p), "'measured.data_folders' = []", "must not be empty"]


def c_seed_negative(env):
    argv, p = _validate(env, "seed", "measured:\n  seed: -1\n")
    return argv, [str(p), "'measured.seed' = -1", "must be >= 0"]


def c_pfa_not_a_probability(env):
    argv, p = _validate(env, "pfa", "detection_study:\n  pfa: 1.5\n")
    return argv, [str(p), "'detection_study.pfa' = 1.5", "must be > 0 and < 1"]


def c_severities_empty(env):
    argv, p = _validate(env, "sev", "detection_study:\n  severities: []\n")
    return argv, [str(p), "'detection_study.severities' = []", "must not be empty"]


def c_locations_repeated(env):
    argv, p = _validate(env, "locs", "detection_study:\n  locations: [sun, sun]\n")
    return argv, [str(p), "'detection_study.locations'", "sun"]


def c_params_json_syntax(env):
    argv = ["modal-table", "--params", '{"modal_table": {', "--out", str(env.file("m.nc"))]
    return argv, ["--params", "not valid JSON"]


def c_figure_dpi_too_high(env):
    argv, p = _validate(env, "dpi", "figures:\n  dpi: 100000\n")
    return argv, [str(p), "'figures.dpi' = 100000", "must be >= 30 and <= 600"]


# ----------------------------------------------------------------------------------- more artefact cases
def a_flipped_bit(env):
    import netCDF4

    p = env.file("flipped_tsa.nc")
    p.write_bytes(env.tsa.read_bytes())
    with netCDF4.Dataset(p) as ds:  # where a numeric variable's first chunk lies in the file
        name = next(v for v in ds.variables.values() if v.ndim and v.dtype.kind == "f" and v.size > 100).name
    with h5py.File(p, "r") as f:
        offset = f[name].id.get_chunk_info(0).byte_offset
    raw = bytearray(p.read_bytes())
    raw[offset + 3] ^= 0x10
    p.write_bytes(bytes(raw))
    return _grid(env, p), [str(p), f"variable {name} fails its Fletcher-32 checksum", "delete it and rerun"]


def a_attribute_of_the_wrong_type(env):
    import netCDF4

    p = env.file("attr_type.nc")
    p.write_bytes(env.tsa.read_bytes())
    with netCDF4.Dataset(p, "a") as ds:
        ds.setncattr("samples_per_rev", "many")
    return _grid(env, p), [str(p), "attribute samples_per_rev = 'many' is not what", "delete it and rerun"]


def a_schema_of_a_newer_version(env):
    import netCDF4

    p = env.file("newer.nc")
    p.write_bytes(env.tsa.read_bytes())
    with netCDF4.Dataset(p, "a") as ds:
        ds.setncattr("gearfault_schema", "gearfault.measured.tsa/99")
    return _grid(env, p), [str(p), "'gearfault.measured.tsa/99'", "expected 'gearfault.measured.tsa/3'"]


def a_input_is_a_recording_not_an_artefact(env):
    return _grid(env, env.good_h5), [str(env.good_h5), "not a gearfault artefact", "give the artefact"]


def a_out_over_an_input(env):
    argv = _grid(env, env.tsa)
    argv[argv.index("--out") + 1] = str(env.tsa)
    return argv, [str(env.tsa), "--out is also one of the --inputs", "give another output path"]


# ---------------------------------------------------------------------------------- more orders and tachos
def m_pa_range_empty(env):
    return _grid(env, env.tsa, pa_range=[5, 2]), ["'fstar.pa_range' = [5, 2]", "first value must not exceed"]


def m_na_range_three_values(env):
    return _grid(env, env.tsa, na_range=[2, 4, 6]), ["'fstar.na_range'", "[2, 4, 6]", "2"]


def t_pulses_per_rev_negative(env):
    entry = {"path": str(env.good_h5), "channel": "accel", "tacho_channel": "tacho", "pulses_per_rev": -2}
    return _record(env, entry), ["'measured.recordings.run1.pulses_per_rev' = -2", "must be > 0"]


def t_tacho_channel_missing(env):
    entry = {"path": str(env.good_h5), "channel": "accel", "tacho_channel": "speed"}
    return _record(env, entry), [str(env.good_h5), "tacho channel 'speed' not found", "the file has 'accel', 'tacho'"]


def t_constant_tacho(env):
    x, _ = _signal()
    p = _npz(env, "flat_tacho", accel=x, tacho=np.ones_like(x), fs_hz=FS)
    return _record(env, {"path": str(p), "channel": "accel", "tacho_channel": "tacho"}), [str(p), "pulse"]


def g_too_few_planets(env):
    argv, p = _validate(env, "twoplanets", _gearset_yaml(n_planets=2))
    return argv, [str(p), "'gearsets.g.n_planets' = 2", "must be >= 3"]


def g_too_few_teeth(env):
    argv, p = _validate(env, "teeth", _gearset_yaml(n_teeth_sun=2))
    return argv, [str(p), "'gearsets.g.n_teeth_sun' = 2", "must be >= 3"]


CASES: dict[str, Callable[[Env], Case]] = {
    f.__name__[2:].replace("_", "-"): f
    for f in [v for k, v in dict(globals()).items() if k[:2] in ("c_", "g_", "r_", "t_", "m_", "a_") and callable(v)]
}
CATEGORY = {"c": "config", "g": "geometry", "r": "recording", "t": "tacho", "m": "model-orders", "a": "artefact"}
IDS = [f"{CATEGORY[f.__name__[0]]}:{name}" for name, f in CASES.items()]


def test_the_matrix_covers_every_category_with_150_cases():
    counts = {c: sum(i.startswith(c + ":") for i in IDS) for c in CATEGORY.values()}
    assert len(set(IDS)) >= 150 and min(counts.values()) >= 8, counts


def _check(rc: int, err: str, command: str, expect: list[str]) -> None:
    lines = [line for line in err.splitlines() if line.strip()]
    assert rc == 2, err
    assert len(lines) == 1, err
    assert lines[0].startswith(f"gearfault {command}: error: "), lines[0]
    assert "Traceback" not in err
    missing = [s for s in expect if s not in lines[0]]
    assert not missing, f"{missing} not in: {lines[0]}"


@pytest.mark.parametrize("case", list(CASES.values()), ids=IDS)
def test_bad_input_is_one_clear_line(env, case, capsys, caplog):
    argv, expect = case(env)
    capsys.readouterr()
    with caplog.at_level(logging.WARNING):
        rc = main(argv)
    _check(rc, capsys.readouterr().err, argv[0], expect)
    assert not [r for r in caplog.records if r.levelno >= logging.WARNING], caplog.text  # would be more lines


PROCESS = ["config:yaml-syntax", "recording:file-missing", "tacho:no-pulses", "model-orders:na-larger-than-the-data"]
PROCESS += ["artefact:truncated", "geometry:planets-overlap"]


@pytest.mark.parametrize("case_id", PROCESS)
def test_bad_input_in_a_real_process(env, case_id):
    """The installed command prints the same single line, with exit status 2, from a real process."""
    argv, expect = CASES[case_id.split(":", 1)[1]](env)
    r = subprocess.run([str(GEARFAULT), *argv], capture_output=True, text=True, timeout=HUNG_S, cwd=env.d)
    _check(r.returncode, r.stderr, argv[0], expect)
    assert r.stdout == ""


def test_debug_shows_the_traceback(env):
    """--debug re-raises: the traceback ends in the project's error type with the same message."""
    argv, expect = CASES["file-missing"](env)
    r = subprocess.run([str(GEARFAULT), "--debug", *argv], capture_output=True, text=True, timeout=HUNG_S, cwd=env.d)
    assert r.returncode not in (0, 2)
    assert "Traceback (most recent call last)" in r.stderr
    assert "gearfault.core.errors.InputError: " in r.stderr and expect[0] in r.stderr.splitlines()[-1]
    assert "gearfault measured: error:" not in r.stderr


def test_a_python_warning_is_one_log_line(env, capsys, caplog):
    """A warning on the way (here a clipped channel) is one log line naming its category, not two with source."""
    x, tacho = _signal()
    p = _npz(env, "clipped", accel=np.clip(x, -0.5, 0.5), tacho=tacho, fs_hz=FS)
    # the sensor angle given: a pure tone has no planet passes to estimate it from (another warning)
    argv = _record(env, {"path": str(p), "channel": "accel", "tacho_channel": "tacho", "sensor_angle_rad": 0.0})
    with caplog.at_level(logging.WARNING):
        assert main(argv) == 0
    (rec,) = [r for r in caplog.records if r.levelno >= logging.WARNING]
    assert rec.name == "gearfault.warnings"
    assert rec.getMessage() == f"ClippingWarning: {p}: channel 'accel' looks clipped at +-0.5"
    assert capsys.readouterr().err == ""


# ------------------------------------------------------------------ the file system refusing a write, for real
def _kinematics_argv(env: Env, out: Path) -> list[str]:
    return [str(GEARFAULT), *_kinematics_to(env, out)]


def test_a_file_size_limit_is_one_line_and_leaves_nothing(env):
    """netCDF reports a refused write as "NetCDF: HDF error"; the cause (here ``ulimit -f``, which any process
    can set) is found and named, and no temporary file is left."""
    import resource

    folder = env.file("fsize")
    folder.mkdir(exist_ok=True)
    out = folder / "k.nc"

    def limit() -> None:
        resource.setrlimit(resource.RLIMIT_FSIZE, (8192, 8192))

    r = subprocess.run(_kinematics_argv(env, out), capture_output=True, text=True, timeout=HUNG_S, preexec_fn=limit)
    _check(r.returncode, r.stderr, "kinematics", [str(out), "(File too large)", "file-size limit (ulimit -f)"])
    assert list(folder.iterdir()) == []


@pytest.fixture
def tiny_tmpfs(tmp_path):
    """A 256 KiB tmpfs (needs the right to mount, which root in a container may lack: then the test is skipped)."""
    mnt = tmp_path / "tiny"
    mnt.mkdir()
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=256k", "tmpfs", str(mnt)], capture_output=True)
    if r.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here: {r.stderr.decode().strip()}")
    try:
        yield mnt
    finally:
        subprocess.run(["umount", str(mnt)], check=False)


def test_a_full_disk_is_one_line_and_leaves_nothing(env, tiny_tmpfs):
    (tiny_tmpfs / "fill").write_bytes(b"0" * 200 * 1024)
    out = tiny_tmpfs / "k.nc"
    r = subprocess.run(_kinematics_argv(env, out), capture_output=True, text=True, timeout=HUNG_S)
    _check(r.returncode, r.stderr, "kinematics", [str(out), "(No space left on device)", "free some space"])
    assert sorted(p.name for p in tiny_tmpfs.iterdir()) == ["fill"]


def test_a_read_only_file_system_is_one_line(env, tiny_tmpfs):
    subprocess.run(["mount", "-o", "remount,ro", str(tiny_tmpfs)], check=True)
    out = tiny_tmpfs / "k.nc"
    r = subprocess.run(_kinematics_argv(env, out), capture_output=True, text=True, timeout=HUNG_S)
    _check(r.returncode, r.stderr, "kinematics", [str(out), "(Read-only file system)", "write elsewhere"])

"""Rerun recordings: files verify with the rerun CLI, read back with the expected entities and sample
counts, carry the artefacts' provenance, and are written atomically."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from rerun.chunk import RrdReader

from gearfault.io.artefacts import read_artefact
from gearfault.io.config import load_yaml
from gearfault.io.recordings import Recorder, angle_index
from gearfault.stages.fstar import run_model, run_order_grid, run_psd
from gearfault.stages.measured import run_cwt, run_recording, run_tsa
from gearfault.stages.recordings import run_record

RERUN = str(Path(sys.executable).parent / "rerun")


def _rows(path):
    store = RrdReader(str(path)).stream().collect()
    rows: dict[str, int] = {}
    cols: dict[str, set] = {}
    for ch in store.stream():
        e = str(ch.entity_path)
        b = ch.to_record_batch()
        rows[e] = rows.get(e, 0) + b.num_rows
        cols.setdefault(e, set()).update(b.schema.names)
    return rows, cols


@pytest.fixture(scope="module")
def condition(repo, tmp_path_factory):
    tmp = tmp_path_factory.mktemp("rec")
    cfg = {
        "gearsets": load_yaml(repo / "config/config.yaml")["gearsets"],
        "measured": {
            "conditions": ["severe_pitting"],
            "duration_s": 1.2,
            "long_average_revs": 2,
            "samples_per_rev": 2048,
        },
        "fstar": {"na_range": [2, 8], "pa_range": [1, 3], "extended_basis": 3, "psd_frequencies": 64},
    }
    rig = run_recording(cfg, "severe_pitting", tmp / "rig.nc")
    tsa = run_tsa(cfg, rig, tmp / "tsa.nc")
    cwt = run_cwt(cfg, tsa, tmp / "cwt.nc")
    grid = run_order_grid(cfg, tsa, tmp / "grid.nc")
    model = run_model(cfg, tsa, grid, tmp / "model.nc")
    psd = run_psd(cfg, model, tmp / "psd.nc")
    return cfg, [rig, tsa, cwt, grid, model, psd], tmp


def test_measured_recording_verifies_and_reads_back(condition):
    cfg, inputs, tmp = condition
    out = tmp / "measured_severe_pitting.rrd"
    counts = run_record(cfg, "measured", "measured_severe_pitting", inputs, out)
    r = subprocess.run([RERUN, "rrd", "verify", str(out)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    rows, cols = _rows(out)
    rig, tsa, _cwt, grid, model, _psd = (read_artefact(p) for p in inputs)
    assert rows["/rig/acceleration"] == rig.sizes["time"] == counts["rig/acceleration"]
    assert rows["/tsa/one_revolution"] == tsa.sizes["angle"]
    assert rows["/tsa/hunting_period"] == tsa.sizes["angle_long"]
    assert rows["/fstar/sigma2"] == model.sizes["time"]
    assert rows["/fstar/a"] == model.sizes["time"] + 1  # + the static series names
    for e in ("/cwt/scalogram", "/fstar/psd", "/fstar/bic"):
        assert rows[e] == 1 and "Tensor:data" in cols[e]
    assert "carrier_angle" in cols["/tsa/hunting_period"] and "time" in cols["/rig/acceleration"]
    props = {e for e in rows if e.startswith("/__properties/")}
    assert props == {f"/__properties/{n}" for n in ("rig", "tsa", "cwt", "order_grid", "model", "psd")}
    assert "config_sha256" in cols["/__properties/model"] and "/provenance" in rows
    assert counts["fstar/bic"] == grid["bic"].size


def test_spur_and_planetary_recordings(tmp_path):
    from gearfault.io.codecs.dynamics import SPUR_RESPONSES, SPUR_SPECTRA, PlanetaryCaseArtefact, SpurCaseArtefact
    from gearfault.io.recordings import record_planetary, record_spur

    t = np.arange(200) / 1e4
    spur = SpurCaseArtefact(
        case="x",
        time_s=t,
        frequency_hz=np.arange(101.0),
        responses={k: np.sin(t * i) for i, k in enumerate(SPUR_RESPONSES, start=1)},
        spectra={k: np.ones(101) for k in SPUR_SPECTRA},
        contact_state=np.ones(200, dtype=np.int8),
        natural_frequency_hz=np.ones(6),
        mesh_frequency_hz=333.3,
        sampling_rate_hz=1e4,
        errata="",
        integrator="",
        analysis_window="",
        assumptions="",
    )
    c = record_spur(spur, tmp_path / "s.rrd", "spur_x")
    assert c["spur/acceleration/pinion_bearing_acceleration"] == 200 and "spur/mesh/mesh_force" in c
    pl = PlanetaryCaseArtefact(
        model="rotational",
        case="healthy",
        gearset="g",
        dof=np.array(["x_s", "y_s", "u_s"]),
        dof_units=np.array(["m s-2"] * 3),
        mesh=np.array(["sun-p0", "ring-p0"]),
        time_s=t,
        frequency_hz=np.arange(101.0),
        acceleration=np.ones((3, 200)),
        acceleration_spectrum=np.ones((3, 101)),
        mesh_stiffness_n_m=np.ones((2, 200)),
        natural_frequency_hz=np.ones(6),
        **dict.fromkeys(
            (
                "mesh_frequency_hz",
                "carrier_frequency_hz",
                "sun_frequency_hz",
                "sun_fault_frequency_hz",
                "planet_fault_frequency_hz",
                "sampling_rate_hz",
            ),
            1.0,
        ),
        **dict.fromkeys(("damping", "integrator", "analysis_window", "mesh_stiffness", "errata"), ""),
    )
    record_planetary(pl, tmp_path / "p.rrd", "planetary_x")
    rows, _cols = _rows(tmp_path / "p.rrd")
    assert rows["/planetary/acceleration"] == 200 + 1  # + the static series names
    r = subprocess.run([RERUN, "rrd", "verify", str(tmp_path / "s.rrd"), str(tmp_path / "p.rrd")], capture_output=True)
    assert r.returncode == 0


def test_a_failed_recording_leaves_nothing(tmp_path):
    out = tmp_path / "x.rrd"
    with pytest.raises(RuntimeError, match="boom"), Recorder("x", out) as r:
        r.series("a", np.ones(10), time_s=np.arange(10.0))
        raise RuntimeError("boom")
    assert list(tmp_path.iterdir()) == []


def test_angle_timeline_is_millidegrees():
    np.testing.assert_array_equal(angle_index(np.array([0.0, 0.5, 24.0])), [0, 180_000, 8_640_000])
    a = np.arange(24 * 8192) / 8192
    assert np.unique(angle_index(a)).size == a.size  # distinct at 8192 points per revolution

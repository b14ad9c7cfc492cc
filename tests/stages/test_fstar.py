"""workflow-level (no Snakemake) + badinput: the FS-TAR stages on the synthetic rig's averages."""

import numpy as np
import pytest

from gearfault.core.errors import ConfigError
from gearfault.io.artefacts import read_artefact
from gearfault.stages.fstar import long_basis_indices, run_model, run_order_grid, run_psd
from gearfault.stages.measured import run_recording, run_tsa


@pytest.fixture(scope="module")
def tsa(stage_config, tmp_path_factory):
    tmp = tmp_path_factory.mktemp("fstar")
    cfg = stage_config(
        measured={"conditions": ["severe_pitting"], "duration_s": 1.2, "long_average_revs": 2, "samples_per_rev": 2048},
        fstar={"na_range": [2, 10], "pa_range": [1, 4], "extended_basis": 4, "psd_frequencies": 128},
    )
    r = run_recording(cfg, "severe_pitting", tmp / "rig.nc")
    return cfg, run_tsa(cfg, r, tmp / "tsa.nc"), tmp


def test_grid_model_and_psd_artefacts(tsa):
    cfg, t, tmp = tsa
    g = run_order_grid(cfg, t, tmp / "grid.nc")
    m = run_model(cfg, t, g, tmp / "model.nc")
    p = run_psd(cfg, m, tmp / "psd.nc")
    grid = read_artefact(g)
    assert grid["bic"].shape == (9, 4)
    bn, bp = int(grid.attrs["best_na"]), int(grid.attrs["best_pa"])
    assert float(grid["bic"].sel(na=bn, pa=bp)) == pytest.approx(float(np.nanmin(grid["bic"].values)))
    assert int(grid.attrs["synthetic"]) == 1 and "E-TS-2" in grid.attrs["errata"]
    model = read_artefact(m)
    assert model.attrs["structure"].startswith(f"FS-TAR({bn})[")
    assert model["a"].shape == (bn, model.sizes["time"])
    kept = [int(i) for i in model.attrs["ar_indices"].split()]
    assert 0 in kept and list(model["ar_index"].values) == kept
    res = model["residual"].values[bn:]
    sig = model["signal"].values[bn:]
    assert np.sum(res**2) / np.sum(sig**2) == pytest.approx(float(model.attrs["rss_sss"]), rel=1e-6)
    assert float(model.attrs["baseline_bic"]) > -np.inf and "E-TS-3" in model.attrs["errata"]
    assert model.attrs["long_structure"].startswith(f"FS-TAR({bn})[")
    psd = read_artefact(p)
    assert psd["psd_db"].shape[1] == 128 and "E-TS-1" in psd.attrs["errata"]
    assert float(psd.attrs["mesh_frequency_hz"]) == pytest.approx(73 * 6.0, rel=0.01)


def test_a_minimum_on_the_grid_edge_is_said_in_the_artefact_and_the_log(tsa, caplog):
    """A grid of na = 2..3 cannot hold the minimum of a mesh-harmonic signal: the stage says which edge and which
    key widens it; the module's grid (na = 2..10) says whatever it finds, and an interior minimum says nothing."""
    import logging

    cfg, t, tmp = tsa
    narrow = {**cfg, "fstar": {**cfg["fstar"], "na_range": [2, 3], "pa_range": [1, 2]}}
    with caplog.at_level(logging.WARNING, logger="gearfault.stages.fstar"):
        g = read_artefact(run_order_grid(narrow, t, tmp / "narrow.nc"))
    assert int(g.attrs["best_na"]) == 3
    assert "na = 3 is the largest AR order of the grid" in g.attrs["minimum_on_edge"]
    assert "widen fstar.na_range" in caplog.text and "BIC minimum on the grid's edge" in caplog.text
    wide = read_artefact(run_order_grid(cfg, t, tmp / "wide.nc"))
    interior = 2 < int(wide.attrs["best_na"]) < 10 and int(wide.attrs["best_pa"]) < 4
    assert (wide.attrs["minimum_on_edge"] == "") == interior


def test_long_basis_follows_the_kinematics():
    # 24 revolutions of 23/24/73: carrier 24 and 48, planet passes 72, planet rotation 73 cycles per record
    assert long_basis_indices(24, 3, 73, 24) == (0, 47, 48, 95, 96, 143, 144, 145, 146)


@pytest.mark.badinput
def test_bad_fstar_config(tsa):
    cfg, t, tmp = tsa
    bad = {**cfg, "fstar": {**cfg["fstar"], "na_range": [10, 2]}}
    with pytest.raises(ConfigError, match=r"'fstar.na_range' = \[10, 2\]: the first value must not exceed"):
        run_order_grid(bad, t, tmp / "x.nc")
    bad = {**cfg, "fstar": {**cfg["fstar"], "basis": "wavelet"}}
    with pytest.raises(ConfigError, match="fstar.basis"):
        run_order_grid(bad, t, tmp / "x.nc")


def test_distance_and_localisation_stages(tsa, repo):

    from gearfault.stages.diagnosis import _check_comparable, run_distance, run_localization
    from gearfault.stages.measured import run_sidebands, run_spectra

    cfg, t, tmp = tsa
    m = tmp / "model.nc"
    if not m.exists():
        run_model(cfg, t, run_order_grid(cfg, t, tmp / "grid.nc"), m)
    sp = run_spectra(cfg, tmp / "rig.nc", t, tmp / "spectra.nc")
    sb = run_sidebands(cfg, [sp], tmp / "sb.nc", tmp / "sb.md")
    d = run_distance(cfg, m, m, t, sb, t, tmp / "dist.nc")
    ds = read_artefact(d)
    assert np.nanmax(ds["distance"].values) == 0.0  # a model against itself
    assert ds.attrs["detection"] == 0.0 and ds.attrs["true_fault_location"] == "planet"
    assert "component" not in ds.attrs  # the decision is the localisation stage's
    loc = run_localization(cfg, [d], tmp / "loc.nc", tmp / "loc.md")
    assert read_artefact(loc)["component"].values[0] == "none"
    assert "| severe_pitting | planet | none |" in (tmp / "loc.md").read_text()
    a = {"sampling_rate_hz": 49152.0, "planet0_sensor_carrier_angle_rad": -1.5}
    b = {"sampling_rate_hz": 49200.0, "planet0_sensor_carrier_angle_rad": -1.2}
    from gearfault.core.errors import InputError

    with pytest.raises(InputError, match="planet0_sensor_carrier_angle_rad = -1.2 but the reference"):
        _check_comparable(a, b, "healthy_model.nc", "run2_model.nc")


def test_a_model_unstable_at_every_time_is_said_in_the_psd_artefact_and_the_log(tsa, caplog):
    """A tampered model whose first AR coefficient puts a pole at 2.5 at every time: the PSD map is all NaN,
    the artefact counts every time as masked and the log says why and what to change."""
    import dataclasses
    import logging

    from gearfault.io.codecs.fstar import FSTAR_MODEL

    cfg, t, tmp = tsa
    m = FSTAR_MODEL.read(run_model(cfg, t, run_order_grid(cfg, t, tmp / "g1.nc"), tmp / "m1.nc"))
    a = np.zeros_like(m.a)
    a[0] = 2.5
    bad = FSTAR_MODEL.write(dataclasses.replace(m, a=a), tmp / "unstable.nc", config=cfg)
    with caplog.at_level(logging.WARNING, logger="gearfault.stages.fstar"):
        psd = read_artefact(run_psd(cfg, bad, tmp / "psd_unstable.nc"))
    assert np.isnan(psd["psd_db"].values).all()
    assert int(psd.attrs["masked_unstable_times"]) == psd.sizes["time"]
    assert "unstable at every one of its" in caplog.text and "fstar.na_range" in caplog.text


def test_a_job_log_shows_the_grid_move(tsa, tmp_path):
    """Under Snakemake a job's output goes to its log, not a terminal: the CLI stage writes progress lines there
    (percent, rate, time left) and a last one when it ends, instead of a tqdm bar nobody sees."""
    import json
    import os
    import subprocess
    import sys

    cfg, t, _ = tsa
    log = tmp_path / "grid.log"
    with open(log, "w") as fh:
        subprocess.run(
            [
                sys.executable,
                "-m",
                "gearfault.cli",
                "-v",
                "fstar",
                "grid",
                "--inputs",
                str(t),
                "--params",
                json.dumps(cfg),
                "--out",
                str(tmp_path / "grid.nc"),
            ],
            stdout=fh,
            stderr=subprocess.STDOUT,
            check=True,
            env={**os.environ, "GEARFAULT_PROGRESS_INTERVAL_S": "1e-9"},
        )
    lines = [ln for ln in log.read_text().splitlines() if "gearfault.progress" in ln]
    assert any("BIC grid severe_pitting: 1/4 p_a columns (25 %)" in ln and "left" in ln for ln in lines), lines
    assert "BIC grid severe_pitting: 4/4 p_a columns (100 %)" in lines[-1] and "done in" in lines[-1]


def test_progress_lines_come_at_the_interval_and_say_how_long_is_left(caplog):
    import logging

    from gearfault.stages._progress import Progress

    now = [0.0]
    with caplog.at_level(logging.INFO, logger="gearfault.progress"):
        with Progress("APD x", "removal", total=40, interval_s=10.0, clock=lambda: now[0]) as p:
            for k in range(1, 41):
                now[0] = k * 1.0  # one removal a second
                p.update(k)
    msgs = [r.getMessage() for r in caplog.records]
    assert msgs[0] == "APD x: 10/40 removals (25 %), 1 removals/s, about 0:00:30 left"
    assert len(msgs) == 5 and msgs[-1] == "APD x: 40/40 removals (100 %), 1 removals/s, done in 0:00:40"
    caplog.clear()
    with caplog.at_level(logging.INFO, logger="gearfault.progress"):  # an integrator's last tick is short of the total
        with Progress("run", total=1000, interval_s=1e9, clock=lambda: now[0]) as p:
            p.update(996)
    assert caplog.records[-1].getMessage().endswith(", done in 0:00:00")
    caplog.clear()
    with caplog.at_level(logging.INFO, logger="gearfault.progress"):
        with Progress("quiet", total=3, enabled=False, interval_s=0.0) as p:
            p.update(3)
    assert caplog.records == []


def test_records_at_other_speeds_and_speed_references_are_compared_with_a_caveat(tsa, caplog):
    """Both averages lie on the same carrier-angle grid, so a record 5 % faster, averaged on a nominal speed, is
    compared with the tacho-referenced reference (it was refused after the whole chain had run); the distance
    artefact and the log say why the comparison is unequal, and the localisation's confidence is lowered."""
    import dataclasses
    import logging

    from gearfault.io.codecs.diagnosis import DISTANCE
    from gearfault.io.codecs.measured import TSA
    from gearfault.stages.diagnosis import comparison_caveats, run_distance, run_localization
    from gearfault.stages.measured import run_sidebands, run_spectra

    cfg, t, tmp = tsa
    m = tmp / "model.nc"
    if not m.exists():
        run_model(cfg, t, run_order_grid(cfg, t, tmp / "grid.nc"), m)
    ref = TSA.read(t)
    faster = dataclasses.replace(ref, sampling_rate_hz=1.05 * ref.sampling_rate_hz, speed_reference="nominal speed")
    caveats, factor = comparison_caveats(ref, faster, "healthy.nc", "run2.nc")
    assert len(caveats) == 2 and factor == 0.25
    assert "5.0 % apart" in caveats[0] and "run2.nc is averaged on a nominal speed alone" in caveats[1]
    assert comparison_caveats(ref, ref, "a", "b") == ([], 1.0)
    t2 = TSA.write(faster, tmp / "tsa_faster.nc", config=cfg)
    sb = run_sidebands(cfg, [run_spectra(cfg, tmp / "rig.nc", t, tmp / "spectra.nc")], tmp / "sb.nc", tmp / "sb.md")
    with caplog.at_level(logging.WARNING, logger="gearfault.stages.diagnosis"):
        d = run_distance(cfg, m, m, t2, sb, t, tmp / "dist_faster.nc")
    assert caplog.text.count("unequal comparison") == 2
    art = DISTANCE.read(d)
    assert art.confidence_factor == 0.25 and art.caveats == tuple(
        c.replace("run2.nc", str(t2)).replace("healthy.nc", str(t)) for c in caveats
    )
    loc = read_artefact(run_localization(cfg, [d], tmp / "loc2.nc", tmp / "loc2.md"))
    assert "confidence halved" in str(loc["decided_by"].values[0])

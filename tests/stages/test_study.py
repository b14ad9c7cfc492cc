"""workflow-level (no Snakemake) + badinput: the detection-study stages on a CI-sized grid."""

import numpy as np
import pytest

from gearfault.core.errors import ConfigError, InputError
from gearfault.io.artefacts import read_artefact
from gearfault.stages.figures import run_figure_study
from gearfault.stages.study import (
    cell_reference,
    design_from_config,
    read_study_reference,
    run_study_job,
    run_study_reference,
    run_study_summary,
    study_jobs,
    study_references,
)

STUDY = {
    "severities": [0.6],
    "seeds_per_cell": 2,
    "n_healthy": 10,
    "pfa": 0.1,
    "n_bootstrap": 50,
    "snr_db": [20.0],
    "speed_fluctuation": [0.01],
    "duration_s": 1.2,
    "long_average_revs": 2,
    "locations": ["planet", "ring"],
    "n_reference": 2,
}


@pytest.fixture(scope="module")
def study_config(stage_config):
    """``study_config(**keys)``: the study section of these tests over the tiny stage config."""

    def build(**kw):
        return stage_config(detection_study={**STUDY, **kw})

    return build


@pytest.fixture(scope="module")
def study(study_config, tmp_path_factory):
    tmp = tmp_path_factory.mktemp("study")
    cfg = study_config(chunk_records=6)
    design, _g, chunk = design_from_config(cfg)
    jobs = study_jobs(design, chunk)
    assert study_references(design) == ["c0-reference"]
    ref = run_study_reference(cfg, "c0-reference", tmp / "c0-reference.nc")
    paths = [run_study_job(cfg, j, ref, tmp / f"{j}.nc") for j in jobs]
    return cfg, jobs, paths, tmp


def test_jobs_cover_every_record_and_the_split_does_not_change_values(study_config, study, tmp_path):
    _c, jobs, paths, _ = study
    assert jobs == ["c0-healthy-0", "c0-healthy-1", "c0-planet-0", "c0-ring-0"]
    parts = [read_artefact(p) for p in paths]
    assert sum(p.sizes["record"] for p in parts) == 10 + 2 * 2
    # the same healthy records in one job of 10: identical values (each record has its own SeedSequence)
    cfg10 = study_config(chunk_records=10)
    ref10 = run_study_reference(cfg10, "c0-reference", tmp_path / "r.nc")
    one = read_artefact(run_study_job(cfg10, "c0-healthy-0", ref10, tmp_path / "h.nc"))
    both = np.r_[parts[0]["fstar_distance_peak"].values, parts[1]["fstar_distance_peak"].values]
    np.testing.assert_array_equal(one["fstar_distance_peak"].values, both)


def test_reference_artefact_round_trips_exactly(study_config, study):
    cfg, _jobs, _paths, tmp = study
    design, g, _chunk = design_from_config(cfg)
    direct = cell_reference(design, g, 0)
    back = read_study_reference(tmp / "c0-reference.nc", cfg, "c0-planet-0")
    np.testing.assert_array_equal(back.a, direct.a)
    np.testing.assert_array_equal(back.residual, direct.residual)
    np.testing.assert_array_equal(back.witnesses.planet_residual_energy, direct.witnesses.planet_residual_energy)
    assert back.residual_variance == direct.residual_variance and back.structure == direct.structure


def test_summary_artefact_table_and_figures(study):
    cfg, _jobs, paths, tmp = study
    out = run_study_summary(cfg, paths, tmp / "detection_study.nc", tmp / "detection_study.md")
    ds = read_artefact(out)
    assert ds.sizes["record"] == 14 and int(ds.attrs["synthetic"]) == 1
    assert ds["auc"].dims == ("statistic", "cell_index", "location", "severity_level")
    assert ds["confusion"].values.sum() == 14
    fd = list(ds["statistic"].values).index("fstar_distance_peak")
    assert np.all(ds["auc"].values[fd] > 0.9)  # severity 0.6 against 10 healthy records
    md = (tmp / "detection_study.md").read_text()
    assert "synthetic rig, not measurements" in md and "Confusion matrices" in md and "## Goals" in md
    for what in ("roc", "auc"):
        p = run_figure_study(what, [out], tmp / f"{what}.png", {"dpi": 50})
        assert p.stat().st_size > 5000


@pytest.mark.badinput
def test_bad_jobs_and_missing_pieces(study_config, study, tmp_path):
    cfg, _jobs, paths, tmp = study
    ref = tmp / "c0-reference.nc"
    with pytest.raises(ConfigError, match="not one of this config's 4 jobs"):
        run_study_job(cfg, "c1-healthy-0", ref, tmp_path / "x.nc")
    with pytest.raises(
        ConfigError, match=r"study reference 'c2-reference' is not one of this config's 1 \(c0-reference\)"
    ):
        run_study_reference(cfg, "c2-reference", tmp_path / "x.nc")
    # a reference of another config (here: another na) is refused, by file and reason
    with pytest.raises(InputError, match=r"c0-reference.nc: written for another detection_study config"):
        run_study_job(study_config(chunk_records=6, na=8), "c0-healthy-0", ref, tmp_path / "x.nc")
    with pytest.raises(InputError, match=r"missing \['c0-ring-0'\]"):
        run_study_summary(cfg, paths[:-1], tmp_path / "s.nc", tmp_path / "s.md")
    with pytest.raises(ConfigError, match="detection_study.*needs at least 100 healthy"):
        design_from_config(study_config(pfa=0.01))
    assert not (tmp_path / "s.nc").exists() and not (tmp_path / "x.nc").exists()


def test_the_study_draws_from_the_dynamic_rig_when_asked(study_config, tmp_path):
    """detection_study.rig = dynamic: the records come from the dynamic rig (its label in the study's table), each
    severity a multiple of the severe pitting, and differ from the analytic rig's records of the same seeds; the
    analytic study's table sets the dynamic one beside it when given (detection_study.compare)."""
    grid = dict(locations=["planet"], severities=[2.0], n_healthy=4, pfa=0.25, chunk_records=8)
    runs = {}
    for rig, root in (("dynamic", tmp_path / "comparison" / "dynamic"), ("analytic", tmp_path)):
        cfg = study_config(rig=rig, **grid)
        design, _g, chunk = design_from_config(cfg)
        assert design.rig == rig
        jobs = study_jobs(design, chunk)
        ref = run_study_reference(cfg, "c0-reference", root / "c0-reference.nc")
        runs[rig] = (cfg, [run_study_job(cfg, j, ref, root / f"{j}.nc") for j in jobs], root)
    cfg, paths, root = runs["dynamic"]
    dyn = run_study_summary(cfg, paths, root / "study.nc", root / "study.md")
    assert "dynamic synthetic rig" in (root / "study.md").read_text()
    peak = read_artefact(dyn)["fstar_distance_peak"].values
    assert peak.size == 4 + 2 and np.all(np.isfinite(peak))
    cfg, paths, root = runs["analytic"]
    ana = run_study_summary(cfg, paths, root / "study.nc", root / "study.md", compare=dyn)
    assert not np.allclose(read_artefact(ana)["fstar_distance_peak"].values, peak)
    md = (root / "study.md").read_text()
    assert "## Side by side: the analytic rig (above) and the dynamic rig" in md
    rows = [line for line in md.splitlines() if line.startswith("| analytic |") or line.startswith("| dynamic |")]
    assert len(rows) == 2 and all("| planet | 2 |" in r for r in rows)

"""workflow: snakemake --lint, a dry run, a real run of the CI config, no-op rerun and selective reruns.

The DAG runs in a temporary working directory with the repository's Snakefile
and `.test/config/config.yaml` merged over the default config.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest

from gearfault.io.artefacts import read_artefact
from gearfault.io.readers import write_recording
from gearfault.io.schemas import SCHEMA_PLANETARY_CASE, SCHEMA_RIG
from gearfault.rig import simulate_recording
from tests.limits import HUNG_S
from tests.workflow.conftest import REPO, planned_rules, snakemake

pytestmark = pytest.mark.workflow

SPUR_RULES = {
    "spur_stiffness",
    "spur_case",
    "spur_convergence",
    "spur_comparison",
    "figure_spur_stiffness",
    "figure_spur_case",
    "figure_spur_comparison",
}
PLANETARY_RULES = {
    "planetary_case",
    "planetary_sidebands",
    "planetary_validation",
    "figure_planetary_stiffness",
    "figure_planetary_case",
    "figure_planetary_comparison",
    "figure_planetary_validation",
}
MEASURED_RULES = {
    "measured_recording",
    "measured_tsa",
    "measured_spectra",
    "measured_cwt",
    "measured_sidebands",
    "figure_measured_recording",
    "figure_measured_condition",
    "figure_measured_comparison",
}
FSTAR_RULES = {"fstar_order_grid", "fstar_model", "fstar_psd", "figure_fstar"}
DIAGNOSIS_RULES = {"diagnosis_distance", "diagnosis_localization", "figure_distance"}
DETECTION_RULES = {"detection_calibration", "detection_assessment", "detection_table", "detection_trend"}
BLIND_RULES = {"blind_trial"}  # not in `all` unless blind_trial.enabled
STUDY_RULES = {"study_reference", "study_job", "detection_study", "figure_detection_study"}
RECORDING_RULES = {"recording_spur", "recording_planetary", "recording_measured"}
REPORT_RULES = {"figure_gallery", "reproduction"}
VERIFICATION_RULES = {"kinematics", "modal_table", "mesh_phasing", "figure_modes"}


def test_lint_only_flags_missing_conda_envs(tmp_path):
    """The only lint is the request for a conda env per rule: gearfault deploys with its pinned venv
    (constraints.txt) instead, which `make` builds. Any other lint fails this test."""
    r = snakemake(tmp_path, "--lint")
    text = r.stdout + r.stderr
    lints = set(re.findall(r"^\s+\* (.+?):\s*$", text, flags=re.M))
    assert lints <= {"Specify a conda environment or container for each rule."}, lints


def test_dry_run_plans_every_stage(tmp_path):
    r = snakemake(tmp_path, "-n")
    assert r.returncode == 0, r.stderr[-2000:]
    every = VERIFICATION_RULES | SPUR_RULES | PLANETARY_RULES | MEASURED_RULES | FSTAR_RULES | DIAGNOSIS_RULES
    every |= STUDY_RULES | RECORDING_RULES | REPORT_RULES
    assert planned_rules(r) == every | {"all"}


def test_run_writes_checked_artefacts(workdir):
    kin = read_artefact(workdir / "results/verification/kinematics.nc", schema="gearfault.verification.kinematics/1")
    fm = dict(zip(kin["gearset"].values, kin["mesh_frequency_hz"].values, strict=True))
    assert fm["thesis_simulation"] == pytest.approx(131.25)
    assert fm["thesis_rig"] == pytest.approx(438.0876, abs=1e-3)
    assert int(kin.attrs["n_inconsistent_printed"]) == 8
    modal = read_artefact(workdir / "results/verification/modal_table.nc")
    assert list(modal["n_planets"].values) == [3, 4]  # the CI config
    assert modal.attrs["reference_check_passed"] == 1
    assert float(modal.attrs["max_relative_error"]) < 1e-3
    ph = read_artefact(workdir / "results/verification/mesh_phasing.nc")
    sim = ph.sel(gearset="thesis_simulation")
    assert float(sim["gamma_rs"]) == pytest.approx(0.3264, abs=1e-4)
    assert float(sim["gamma_rs_thesis_variant"]) == pytest.approx(-0.2811, abs=1e-4)
    assert float(ph.attrs["thesis_printed_gamma_rs"]) == -0.2811
    assert "E-MP-2" in ph.attrs["errata"]
    for n in (3, 4):
        png = workdir / f"results/figures/ch3/modes_N{n}.png"
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (workdir / "logs/verification/kinematics.log").exists()
    for case in ("healthy", "pitted", "cracked"):
        ds = read_artefact(workdir / f"results/spur/{case}.nc", schema="gearfault.spur.case/1")
        assert ds.attrs["case"] == case
        assert float(ds.attrs["mesh_frequency_hz"]) == pytest.approx(1000 / 60 * 20)
        assert "E-DY-9" in ds.attrs["errata"]
        assert (workdir / f"results/figures/ch3/spur_{case}.png").exists()
    comp = read_artefact(workdir / "results/spur/comparison.nc")
    assert list(comp["case"].values) == ["healthy", "pitted", "cracked"]
    assert float(comp["kurtosis"].sel(case="pitted")) > float(comp["kurtosis"].sel(case="healthy"))
    assert "333.33 Hz" in (workdir / "results/spur/comparison.md").read_text()
    for model in ("rotational", "nonlinear"):
        for case in ("healthy", "sun_crack", "planet_crack"):
            ds = read_artefact(workdir / f"results/planetary/{model}_{case}.nc", schema=SCHEMA_PLANETARY_CASE)
            assert float(ds.attrs["mesh_frequency_hz"]) == pytest.approx(131.25)
            assert ds["acceleration"].shape[0] == (6 if model == "rotational" else 15)
            assert (workdir / f"results/figures/ch3/planetary_{model}_{case}.png").exists()
    val = read_artefact(workdir / "results/planetary/validation.nc")
    assert float(val.attrs["max_relative_frequency_difference"]) < 1e-9
    ratio = val["nonlinear_harmonic_amplitude"] / val["rotational_harmonic_amplitude"]
    assert np.all(np.abs(ratio.values - 1) < 0.15)
    sb = read_artefact(workdir / "results/planetary/sidebands.nc")
    assert set(sb["case"].values) <= {"sun_crack", "planet_crack"}
    assert "k·f_m + l·f_c + p·f_s" in (workdir / "results/planetary/sidebands.md").read_text()
    for cond in ("healthy", "severe_pitting"):
        rig = read_artefact(workdir / f"results/rig/{cond}.nc", schema=SCHEMA_RIG)
        assert int(rig.attrs["synthetic"]) == 1
        sp = read_artefact(workdir / f"results/spectra/{cond}.nc", schema="gearfault.measured.spectra/2")
        assert int(sp.attrs["synthetic"]) == 1
        a = sp["order_spectrum"]
        assert float(a.sel(order=73)) < 0.1 * float(a.sel(order=72))  # McFadden: 73 vanishes at the ring sensor
        cwt = read_artefact(workdir / f"results/cwt/{cond}.nc", schema="gearfault.measured.cwt/1")
        assert cwt["magnitude"].shape[1] == cwt["coi"].size
        assert (workdir / f"results/figures/ch4/measured_{cond}.png").exists()
        assert (workdir / f"results/figures/ch4/recording_{cond}.png").exists()
        tsa = read_artefact(workdir / f"results/tsa/{cond}.nc", schema="gearfault.measured.tsa/3")
        assert tsa["planet_average"].shape[0] == 3 and int(tsa.attrs["synthetic"]) == 1
    sbm = read_artefact(workdir / "results/spectra/sidebands.nc", schema="gearfault.measured.sidebands/1")
    assert list(sbm["condition"].values) == ["healthy", "severe_pitting"] and int(sbm.attrs["synthetic"]) == 1
    assert "against `healthy`" in (workdir / "results/spectra/sidebands.md").read_text()
    for cond in ("healthy", "severe_pitting"):
        for kind in ("order_grid", "model", "psd"):
            ds = read_artefact(workdir / f"results/fstar/{cond}_{kind}.nc")
            assert int(ds.attrs["synthetic"]) == 1
            assert (workdir / f"results/figures/ch7/fstar_{kind}_{cond}.png").exists()
    loc = read_artefact(workdir / "results/diagnosis/localization.nc")
    assert list(loc["condition"].values) == ["severe_pitting"] and int(loc.attrs["synthetic"]) == 1
    assert (workdir / "results/figures/ch7/distance_severe_pitting.png").exists()
    study = read_artefact(
        workdir / "results/diagnosis/detection_study.nc", schema="gearfault.diagnosis.detection_study/4"
    )
    assert study.sizes["record"] == 10 + 3 * 3 and int(study.attrs["synthetic"]) == 1  # the CI grid
    assert "## Goals" in (workdir / "results/diagnosis/detection_study.md").read_text()
    for what in ("roc", "auc"):
        assert (workdir / f"results/figures/ch7/detection_study_{what}.png").exists()
    rrds = sorted((workdir / "results/recordings").glob("*.rrd"))
    assert {p.stem for p in rrds} == (
        {f"spur_{c}" for c in ("healthy", "pitted", "cracked")}
        | {f"planetary_{m}_{c}" for m in ("rotational", "nonlinear") for c in ("healthy", "sun_crack", "planet_crack")}
        | {"measured_healthy", "measured_severe_pitting"}
    )
    rerun = str(Path(sys.executable).parent / "rerun")
    v = subprocess.run([rerun, "rrd", "verify", *map(str, rrds)], capture_output=True, text=True)
    assert v.returncode == 0 and f"{len(rrds)} files verified" in v.stdout + v.stderr
    # the gallery lists every figure of the DAG, each exists, each names its thesis figure
    gallery = (workdir / "results/figures/gallery.md").read_text()
    listed = re.findall(r"^### (.+?): `(.+?)`$", gallery, flags=re.M)
    figures = sorted(
        str(p.relative_to(workdir / "results/figures")) for p in (workdir / "results/figures").rglob("*.png")
    )
    assert sorted(f for _, f in listed) == figures and len(figures) > 30
    assert all(t.startswith("Fig") or t.startswith("—") for t, _ in listed)
    rep = (workdir / "results/reproduction.md").read_text()
    for section in (
        "Modal table",
        "Mesh phasing",
        "Kinematics",
        "Spur pair against Parey",
        "Planetary sidebands",
        "FS-TAR models",
        "Fault detection and localisation",
        "Detection study",
    ):
        assert f"## {section}" in rep, section
    assert "+0.3264" in rep and "(../docs/ERRATA.md#e-mp-2)" in rep
    errata = rep.split("## Errata that changed a number")[1]
    for eid in ("E-LP-1", "E-MP-2", "E-DY-9", "E-K-1", "E-SG-1", "E-TS-2"):
        assert f"[{eid}](../docs/ERRATA.md#{eid.lower()})" in errata, eid
    assert "<table>" in (workdir / "results/reproduction.html").read_text()


def test_report_is_offline_html_with_captions(workdir):
    r = snakemake(workdir, "--report", "results/report.html")
    assert r.returncode == 0, r.stderr[-2000:]
    html = (workdir / "results/report.html").read_text()
    assert "Thesis Fig 7.1" in html and "Chapter 3" in html
    assert not re.search(r"<script[^>]+src=\"https?://", html)  # no external scripts
    assert not list((workdir / "results").rglob("*.tmp"))
    # run directly, as a user would, the report command prints no Python warnings (the Makefile filters nothing)
    noise = [ln for ln in (r.stdout + r.stderr).splitlines() if "Warning" in ln or "never awaited" in ln]
    assert noise == [], noise[:6]
    # and the captions say whose data the chapters 4-7 figures show (here: the CI config's synthetic rig)
    assert "the dynamic synthetic rig, not measurements" in html


def test_second_run_is_a_no_op(workdir):
    r = snakemake(workdir, "-n")
    assert r.returncode == 0
    assert "Nothing to be done" in r.stdout + r.stderr


def test_changed_stage_parameter_reruns_only_that_stage(workdir, tmp_path):
    # every case but the recordings' redraws a figure (the gallery follows) and rewrites an artefact that the
    # reproduction table reads
    cases = [
        ("modal_table:\n  model:\n    mesh_stiffness_sun_n_m: 4.0e+8\n", {"modal_table", "figure_modes"}),
        # the rig's geometry feeds the kinematics, the phasing and the measured-data path, not the 28/36/100 stages
        (
            "gearsets:\n  thesis_rig:\n    module:\n      pressure_angle_deg: 22.5\n",
            {"kinematics", "mesh_phasing", "recording_measured"}
            | MEASURED_RULES
            | FSTAR_RULES
            | DIAGNOSIS_RULES
            | STUDY_RULES,
        ),
        ("planetary:\n  crack_depth_ratio: 0.35\n", PLANETARY_RULES | {"recording_planetary"}),
        ("measured:\n  snr_db: 15.0\n", MEASURED_RULES | FSTAR_RULES | DIAGNOSIS_RULES | {"recording_measured"}),
        ("fstar:\n  psd_frequencies: 200\n", {"fstar_psd", "figure_fstar", "recording_measured"}),
        # the FS-TAR grid range: the grid, the model, its PSD, the distance and the report, not the rig or the TSA
        ("fstar:\n  na_range: [2, 10]\n", FSTAR_RULES | DIAGNOSIS_RULES | {"recording_measured"}),
        (
            "fstar:\n  extended_basis: 4\n",
            {"fstar_model", "fstar_psd", "figure_fstar", "recording_measured"} | DIAGNOSIS_RULES,
        ),
        ("spur:\n  crack:\n    depth_ratio: 0.4\n", SPUR_RULES | {"recording_spur"}),
        ("recordings:\n  max_raw_samples: 4096\n", RECORDING_RULES),
        # the record jobs do not read the bootstrap: only the summary and its figures rerun
        ("detection_study:\n  n_bootstrap: 200\n", {"detection_study", "figure_detection_study"}),
        ("detection_study:\n  na: 6\n", STUDY_RULES),
    ]

    def plan(i: int, text: str) -> set[str]:
        over = tmp_path / f"over{i}.yaml"
        over.write_text(text)
        return planned_rules(snakemake(workdir, "-n", configfiles=(over,)))

    # two dry runs at a time (a dry run takes no lock and writes nothing): each is ~7 s of one core's DAG building
    with ThreadPoolExecutor(2) as pool:
        planned = list(pool.map(plan, range(len(cases)), [text for text, _ in cases]))
    for (text, expected), rules in zip(cases, planned, strict=True):
        extra = set() if expected == RECORDING_RULES else REPORT_RULES
        assert rules == expected | extra | {"all"}, text


def test_bad_config_is_one_clear_error(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("gearsets:\n  thesis_rig:\n    n_planets: 2\n")
    r = snakemake(tmp_path, "-n", configfiles=(bad,))
    assert r.returncode != 0
    assert "config key 'gearsets.thesis_rig.n_planets' = 2: must be >= 3" in r.stdout + r.stderr
    assert "Traceback" not in r.stdout + r.stderr


def test_a_config_file_with_an_alias_is_refused_before_any_job(tmp_path):
    """Snakemake reads --configfile itself; the Snakefile reads each file again as the CLI does."""
    bad = tmp_path / "alias.yaml"
    bad.write_text("measured:\n  conditions: &c [healthy]\n  reference_condition: healthy\nfstar:\n  x: *c\n")
    r = snakemake(tmp_path, "-n", configfiles=(bad,))
    out = r.stdout + r.stderr
    assert r.returncode != 0
    assert f"{bad}: line 2: YAML anchor &c: configs take no anchors or aliases" in out, out[-2000:]
    assert "Traceback" not in out


def test_replacing_a_recording_reruns_its_jobs(tmp_path):
    """A manifest recording is an input of its record job: replacing the file plans that job (and what follows)
    again, and only for its condition; adding a recording plans only its own jobs."""
    for c in ("run1", "run2"):
        rec = simulate_recording(condition="healthy", duration_s=0.3, rng=np.random.default_rng(len(c)))
        write_recording(rec, tmp_path / f"{c}.h5")
    over = tmp_path / "manifest.yaml"
    entry = "{{path: {c}.h5, channel: ring_top, tacho_channel: tacho}}"
    over.write_text(
        "measured:\n  source: recordings\n  conditions: [run1, run2]\n  recordings:\n"
        + "".join(f"    {c}: {entry.format(c=c)}\n" for c in ("run1", "run2"))
    )
    targets = ("--", "results/rig/run1.nc", "results/rig/run2.nc")
    r = snakemake(tmp_path, *targets, configfiles=(over,))
    assert r.returncode == 0, r.stderr[-3000:]
    time.sleep(1.1)  # a new modification time on file systems with 1 s resolution
    rec = simulate_recording(condition="severe_pitting", duration_s=0.3, rng=np.random.default_rng(9))
    (tmp_path / "new").mkdir()
    write_recording(rec, tmp_path / "new" / "run2.h5")
    os.replace(tmp_path / "new" / "run2.h5", tmp_path / "run2.h5")
    r = snakemake(tmp_path, "-n", *targets, configfiles=(over,))
    out = r.stdout + r.stderr
    assert "output: results/rig/run2.nc" in out and "output: results/rig/run1.nc" not in out, out[-3000:]
    assert "Updated input files: run2.h5" in out, out[-3000:]
    # a recording added to the manifest plans its own jobs alone: the others' parameters do not name it
    rec = simulate_recording(condition="healthy", duration_s=0.3, rng=np.random.default_rng(3))
    write_recording(rec, tmp_path / "run3.h5")
    over.write_text(
        "measured:\n  source: recordings\n  conditions: [run1, run2, run3]\n  recordings:\n"
        + "".join(f"    {c}: {entry.format(c=c)}\n" for c in ("run1", "run2", "run3"))
    )
    r = snakemake(tmp_path, "-n", "--", "results/rig/run1.nc", "results/rig/run3.nc", configfiles=(over,))
    out = r.stdout + r.stderr
    assert "output: results/rig/run3.nc" in out and "output: results/rig/run1.nc" not in out, out[-3000:]


def _rule_blocks() -> dict[str, str]:
    """Each rule's text in workflow/rules/*.smk and the Snakefile."""
    blocks = {}
    for f in [*sorted((REPO / "workflow" / "rules").glob("*.smk")), REPO / "Snakefile"]:
        for m in re.finditer(r"^(?:local)?rule (\w+):\n((?:(?:[ \t].*)?\n)*)", f.read_text(), flags=re.M):
            blocks[m.group(1)] = m.group(2)
    return blocks


def test_every_job_rule_declares_threads_and_resources():
    """A scheduler places a job by its threads, mem_mb and runtime: every rule that runs something states them
    (the aggregate targets `all` and `study` run nothing)."""
    blocks = _rule_blocks()
    every = VERIFICATION_RULES | SPUR_RULES | PLANETARY_RULES | MEASURED_RULES | FSTAR_RULES | DIAGNOSIS_RULES
    every |= DETECTION_RULES | BLIND_RULES
    every |= STUDY_RULES | RECORDING_RULES | REPORT_RULES | {"all", "study"}
    assert set(blocks) == every
    missing = {}
    for name, body in blocks.items():
        if not re.search(r"^\s+(shell|run|script):", body, flags=re.M):
            assert name in {"all", "study"}, name
            continue
        need = [k for k in ("threads:", "mem_mb=", "runtime=") if k not in body]
        if need:
            missing[name] = need
    assert not missing, missing


def test_jobs_ran_with_blas_pinned_to_their_threads(workdir):
    """Snakemake sets OMP/OPENBLAS/MKL_NUM_THREADS to a job's threads; each gearfault job logs the thread pools
    it ran with (threadpoolctl). Every rule has threads: 1, so two jobs on two cores never oversubscribe them;
    unpinned, OpenBLAS would start one thread per core."""
    pools = {}
    for log in (workdir / "logs").rglob("*.log"):
        m = re.search(r"gearfault\.cli: threads: (.+)$", log.read_text(errors="replace"), flags=re.M)
        if m:
            pools[log.relative_to(workdir).as_posix()] = m.group(1)
    # every job that runs gearfault with -v (all but the figure jobs) logs the line
    assert len(pools) >= 50, sorted(pools)
    assert any("blas=" in v for v in pools.values())
    wrong = {k: v for k, v in pools.items() if set(re.findall(r"=(\d+)", v)) != {"1"}}
    assert not wrong, wrong


def test_sweep_config_expands_into_hundreds_of_jobs(tmp_path):
    """config/sweep.yaml over the default config: 4 cells x (100 healthy + 3 x 4 x 8 faulty) records in jobs of 4,
    one reference per cell, gathered into the detection study (a dry run; `-- study` builds only the study)."""
    cmd = [sys.executable, "-m", "snakemake", "-s", str(REPO / "Snakefile"), "--directory", str(tmp_path)]
    cmd += ["--configfile", str(REPO / "config" / "sweep.yaml"), "-n", "--", "study"]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=HUNG_S)
    assert r.returncode == 0, r.stderr[-2000:]
    stats = r.stdout + r.stderr
    table = stats[stats.index("Job stats:") :].split("\n\n")[0]
    counts = {m.group(1): int(m.group(2)) for m in re.finditer(r"^(\w+)\s+(\d+)$", table, flags=re.M)}
    assert counts == {
        "study_reference": 4,
        "study_job": 196,
        "detection_study": 1,
        "figure_detection_study": 2,
        "study": 1,
        "total": 204,
    }


def test_recordings_with_dates_plan_the_calibrated_detection_and_the_trend(tmp_path):
    """For recordings (detection.enabled: auto) the DAG calibrates on the healthy conditions, assesses every other
    one and, when every one has a date, draws the trend; the synthetic default plans none of it."""
    for c in ("base", "w1", "w2"):
        rec = simulate_recording(condition="healthy", duration_s=0.3, rng=np.random.default_rng(len(c)))
        write_recording(rec, tmp_path / f"{c}.h5")
    over = tmp_path / "manifest.yaml"
    over.write_text(
        "measured:\n  source: recordings\n  conditions: [base, w1, w2]\n  reference_conditions: [base]\n"
        "  recordings:\n"
        + "".join(
            f"    {c}: {{path: {c}.h5, channel: ring_top, tacho_channel: tacho, date: '2026-02-0{i + 1}'}}\n"
            for i, c in enumerate(("base", "w1", "w2"))
        )
    )
    r = snakemake(tmp_path, "-n", configfiles=(over,))
    assert r.returncode == 0, r.stderr[-3000:]
    assert DETECTION_RULES <= planned_rules(r)
    out = r.stdout + r.stderr
    for target in (
        "results/diagnosis/w1_detection.nc",
        "results/diagnosis/w2_detection.nc",
        "results/diagnosis/trend.md",
    ):
        assert target in out, target
    assert "results/diagnosis/base_detection.nc" not in out


def test_every_job_left_a_benchmark_file_that_the_resources_table_reads(workdir):
    """Every rule has a benchmark: directive: each job that left a log left results/benchmarks/{rule}/...tsv, and
    `gearfault job-resources` turns them into the per-rule table (time and peak memory, against 1 GiB)."""
    from gearfault.stages.resources import job_resources, job_resources_markdown

    logs = {p.relative_to(workdir / "logs").with_suffix("").as_posix() for p in (workdir / "logs").rglob("*.log")}
    bench = workdir / "results" / "benchmarks"
    tsvs = {p.relative_to(bench).with_suffix("").as_posix() for p in bench.rglob("*.tsv")}
    per_rule = {t.split("/", 1)[1] for t in tsvs}
    assert logs <= per_rule, sorted(logs - per_rule)[:10]
    rules = job_resources(bench)
    assert sum(r.jobs for r in rules) == len(tsvs) >= 50
    assert all(r.max_rss_mib > 10 and r.total_s > 0 for r in rules)
    md = job_resources_markdown(bench)
    assert md.count("\n| `") == len(rules)


def test_the_blind_trial_is_planned_only_when_enabled_or_asked_for(tmp_path):
    """It takes about 26 minutes on two cores: `make reproduce` leaves it out unless blind_trial.enabled."""
    r = snakemake(tmp_path, "-n")
    assert r.returncode == 0, r.stderr[-2000:]
    assert "blind_trial" not in planned_rules(r)
    over = tmp_path / "blind.yaml"
    over.write_text("blind_trial:\n  enabled: true\n")
    r = snakemake(tmp_path, "-n", configfiles=(over,))
    assert r.returncode == 0, r.stderr[-2000:]
    assert "blind_trial" in planned_rules(r)
    r = snakemake(tmp_path, "-n", "blind_trial")
    assert r.returncode == 0 and planned_rules(r) == {"blind_trial"}, r.stdout[-2000:]

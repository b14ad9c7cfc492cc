"""reliability: nothing is lost when a run is killed, and two cold runs give the same bytes.

- Determinism: a second cold run of the CI DAG (in another folder; through the local SLURM cluster where the
  machine can host one, see tests/workflow/conftest.py) gives byte-identical ``.nc`` artefacts, and its Rerun
  recordings compare equal with ``rerun rrd compare --unordered`` (the same data; chunk order may differ).
- Fault injection: ``kill -9`` a run during long rules, three times at different points (twice the whole process
  group, as when a node dies; once only Snakemake, so that its job runs on as an orphan and still writes its
  output), then run again. The killed run builds the targets that hold the long rules (a nonlinear planetary
  simulation, the measured chain to the AR(inf) distance, the detection study: 20 jobs) to keep the test short. After each kill no artefact under its final name is truncated; the resumed run
  completes, leaves no temporary files, and its artefacts are byte-identical to the clean run's.
"""

from __future__ import annotations

import hashlib
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from gearfault.io.artefacts import read_artefact
from tests.limits import HUNG_S
from tests.workflow.conftest import SLURM_TARGETS, snakemake, snakemake_cmd

pytestmark = [pytest.mark.workflow, pytest.mark.reliability]


def digests(root: Path, pattern: str = "*.nc") -> dict[str, str]:
    return {
        p.relative_to(root).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted((root / "results").rglob(pattern))
    }


def assert_same_bytes(a: Path, b: Path) -> int:
    da, db = digests(a), digests(b)
    assert sorted(da) == sorted(db)
    differ = [k for k in da if da[k] != db[k]]
    assert not differ, f"{len(differ)} of {len(da)} artefacts differ: {differ[:10]}"
    return len(da)


def test_two_cold_runs_give_byte_identical_artefacts(workdir, second_cold_run):
    other = second_cold_run.path
    n = assert_same_bytes(workdir, other)
    assert n >= 40
    rrds = sorted((workdir / "results").rglob("*.rrd"))
    assert len(rrds) == 11  # CI config: 3 spur cases, 6 planetary simulations, 2 measured conditions
    rerun = str(Path(sys.executable).parent / "rerun")
    for a in rrds:
        b = other / a.relative_to(workdir)
        # --unordered: Rerun's pipelines are asynchronous, so the order of chunks in the file can differ between
        # runs with the data the same (seen once, under 50 % CPU steal: one chunk of /planetary/acceleration
        # written before /planetary/mesh_stiffness); the comparison is of the data, as Rerun's docs advise.
        r = subprocess.run(
            [rerun, "rrd", "compare", "--unordered", str(a), str(b)], capture_output=True, text=True, timeout=HUNG_S
        )
        assert r.returncode == 0, f"{a.name}: {r.stdout[-500:]} {r.stderr[-500:]}"


def _wait_for(path: Path, proc: subprocess.Popen, timeout: float) -> None:
    t0 = time.monotonic()
    while not path.exists():
        assert proc.poll() is None, f"the run ended (rc {proc.returncode}) before {path.name} started"
        assert time.monotonic() - t0 < timeout, f"{path} did not appear within {timeout} s"
        time.sleep(0.1)


def _no_truncated_artefacts(wd: Path) -> int:
    """Every .nc under its final name opens as a complete artefact."""
    files = sorted((wd / "results").rglob("*.nc"))
    for p in files:
        read_artefact(p).close()
    return len(files)


# (log file whose appearance means the long job has started, seconds to let it run, what to kill)
KILL_POINTS = [
    ("logs/planetary/nonlinear_planet_crack.log", 1.5, "group"),
    ("logs/fstar/severe_pitting_order_grid.log", 0.5, "snakemake"),
    ("logs/diagnosis/study/c0-planet-0.log", 1.0, "group"),
]


TARGETS = list(SLURM_TARGETS)


def test_kill_9_during_long_rules_then_resume_is_byte_identical(workdir, tmp_path):
    wd = tmp_path / "killed"
    wd.mkdir()
    cmd = snakemake_cmd(wd, "--", *TARGETS)
    for log, after_s, what in KILL_POINTS:
        proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
        try:
            _wait_for(wd / log, proc, timeout=HUNG_S)
            time.sleep(after_s)
        finally:
            if what == "group":
                os.killpg(proc.pid, signal.SIGKILL)  # the node died: Snakemake and its jobs
            else:
                os.kill(proc.pid, signal.SIGKILL)  # Snakemake died; its job runs on as an orphan
            proc.wait(timeout=HUNG_S)
        assert proc.returncode == -signal.SIGKILL
        _no_truncated_artefacts(wd)
        # Snakemake's lock survives SIGKILL: `--unlock` is the documented first step after a crash
        r = snakemake(wd, "--unlock")
        assert r.returncode == 0, r.stderr[-2000:]
    # orphaned jobs of the second kill may still be writing; the resumed run reruns incomplete jobs itself
    r = snakemake(wd, "--", *TARGETS)
    assert r.returncode == 0, r.stderr[-3000:]
    # the 15-DOF planet-crack case; two conditions' recording, TSA, spectra, grid and model, the sidebands and the
    # distance; the study's reference, its 4 record jobs and the summary
    assert _no_truncated_artefacts(wd) == 1 + 12 + 6
    left = [p for p in (wd / "results").rglob("*.tmp")]
    assert not left, left
    mine, clean = digests(wd), digests(workdir)
    assert set(mine) <= set(clean) and len(mine) == 19
    differ = [k for k in mine if mine[k] != clean[k]]
    assert not differ, f"{len(differ)} of {len(mine)} artefacts differ from the clean run's: {differ}"
    r = snakemake(wd, "-n", "--", *TARGETS)
    assert "Nothing to be done" in r.stdout + r.stderr

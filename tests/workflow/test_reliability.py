"""reliability: nothing is lost when a run is killed, and two cold runs give the same bytes.

- Determinism: a second cold run of the CI DAG (in another folder; through the local SLURM cluster where the
  machine can host one, see tests/workflow/conftest.py) gives byte-identical ``.nc`` artefacts, and its Rerun
  recordings compare equal with ``rerun rrd compare --unordered`` (the same data; chunk order may differ).
- Fault injection: the same second run's local part is killed with ``kill -9`` during long jobs, three times
  (twice the whole process group, as when a node dies; once only Snakemake, so that its job runs on as an orphan
  and still writes its output), then run again. After each kill no artefact under its final name is truncated;
  the resumed run completes, leaves no temporary files, and its artefacts are byte-identical to the clean run's.
  One run serves both tests: a killed and resumed run that equals a clean one byte for byte is the stronger
  determinism check, and it spares `make test` a third run of the long jobs.
"""

from __future__ import annotations

import hashlib
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from tests.limits import HUNG_S
from tests.workflow.conftest import KILLS, snakemake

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


def test_kill_9_during_long_rules_then_resume_is_byte_identical(workdir, second_cold_run):
    """The second cold run's local part was killed three times during long jobs and resumed (`_killed_and_resumed`
    in tests/workflow/conftest.py): after each kill every artefact under its final name is complete and
    `--unlock` works; the resumed run leaves no temporary files, its artefacts are byte-identical to the clean
    run's, and a dry run then has nothing to do."""
    kills = second_cold_run.kills
    assert [k.what for k in kills] == [what for _, what in KILLS]
    assert len({k.log for k in kills}) == len(KILLS), [k.log for k in kills]  # three different long jobs
    for k in kills:
        assert k.returncode == -signal.SIGKILL, k
        assert not k.truncated, f"after the kill during {k.log}: {k.truncated}"
        assert k.unlock_returncode == 0, k
    wd = second_cold_run.path
    left = [p for p in (wd / "results").rglob("*.tmp")]
    assert not left, left
    assert assert_same_bytes(workdir, wd) >= 40
    r = snakemake(wd, "-n", "--", *second_cold_run.targets)
    assert "Nothing to be done" in r.stdout + r.stderr

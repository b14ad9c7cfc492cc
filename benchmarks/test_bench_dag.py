"""benchmark: the cold CI-sized DAG (`.test/config/config.yaml`, 86 jobs) with `snakemake -c2` in an empty folder.

One round (a few minutes): the figure that matters to a user rerunning the workflow, and the one that catches
a slow import or a stage that grew. Per-job start-up (Python, numpy/scipy/xarray imports: ~2.5 s) is most of
it; `extra_info` stores the job count and the seconds per job.

`make test` runs the body once without timing on the three verification targets only (the full cold DAG runs
in the workflow tests already, twice).
"""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
SMALL = ["results/verification/kinematics.nc", "results/verification/modal_table.nc"]


def _cold_dag(workdir: Path, targets: list[str]) -> int:
    cmd = [sys.executable, "-m", "snakemake", "-s", str(REPO / "Snakefile"), "--directory", str(workdir)]
    cmd += ["--cores", "2", "--configfile", str(REPO / ".test" / "config" / "config.yaml"), "--", *targets]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=1800)
    assert r.returncode == 0, r.stderr[-3000:]
    done = re.findall(r"^(\d+) of (\d+) steps \(100%\) done", r.stderr, flags=re.M)
    assert done, r.stderr[-2000:]
    return int(done[-1][1])


def test_cold_ci_dag(benchmark, tmp_path):
    counter = iter(range(100))

    def setup():
        wd = tmp_path / f"run{next(counter)}"
        wd.mkdir()
        return (wd, [] if not benchmark.disabled else SMALL), {}

    jobs = benchmark.pedantic(_cold_dag, setup=setup, rounds=1, iterations=1)
    assert jobs >= (80 if not benchmark.disabled else 2)
    if benchmark.stats:
        benchmark.extra_info.update(jobs=jobs, seconds_per_job=benchmark.stats.stats.median / jobs)

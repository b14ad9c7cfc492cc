"""slurm: the CI DAG run through Snakemake's SLURM executor on a real single-node cluster equals a local run.

The session fixture brings the cluster up with scripts/slurm/start_local_slurm.sh (installing the Debian packages
when they are missing; the GEARFAULT_SLURM_* settings of the environment apply) and stops it at the end only if
it was not up before. The test runs the CI-sized DAG with profiles/slurm and profiles/slurm-local in a temporary
directory, checks that its jobs went through SLURM (their SLURM job ids, completed with exit status 0 in
slurmctld's log), and that every results/**/*.nc is byte-identical to the session's cold local run of the same
DAG (the `workdir` fixture).

On the 2-core CI machine the SLURM run takes 6 to 8 minutes against 3 to 4 for the local run: each of its ~50
SLURM jobs starts Snakemake twice (batch step and job step), about 4 s of CPU each (docs/cluster.md).
"""

from __future__ import annotations

import os
import re
import shutil
import signal
import subprocess
import time
from pathlib import Path

import pytest

from gearfault.io.artefacts import read_artefact
from tests.workflow.conftest import REPO, snakemake_cmd

pytestmark = [
    pytest.mark.slurm,
    pytest.mark.workflow,
    pytest.mark.skipif(
        os.geteuid() != 0,
        reason="the local SLURM cluster needs root (start_local_slurm.sh installs packages and runs daemons)",
    ),
]

START = REPO / "scripts" / "slurm" / "start_local_slurm.sh"
STOP = REPO / "scripts" / "slurm" / "stop_local_slurm.sh"
STATE = Path(os.environ.get("GEARFAULT_SLURM_DIR", REPO / ".slurm"))
PROFILE_ARGS = (
    "--profile",
    str(REPO / "profiles" / "slurm"),
    "--profile",
    str(REPO / "profiles" / "slurm-local"),
    # profiles/default would otherwise override the SLURM profile's cores and default-resources (docs/cluster.md)
    "--workflow-profile",
    "none",
)
#: exit status of start_local_slurm.sh when the machine cannot host the cluster (not root, packages unavailable)
CANNOT_HOST = 2
#: seconds before the SLURM run counts as hung (it takes 6 to 8 minutes on the 2-core CI machine)
RUN_TIMEOUT = 1800
DAEMONS = ("munged", "slurmctld", "slurmd")


def _cluster_up() -> bool:
    """Whether the daemons that start_local_slurm.sh recorded in the state folder all still run."""
    for name in DAEMONS:
        try:
            pid = (STATE / "pids" / f"{name}.pid").read_text().strip()
            if Path(f"/proc/{pid}/comm").read_text().strip() != name:
                return False
        except (OSError, ValueError):
            return False
    return True


@pytest.fixture(scope="session")
def slurm_cluster():
    """The local SLURM cluster, up; stopped at teardown only if it was not up before.

    Session-scoped and requested before `workdir`, so that a machine that cannot host it skips before the local run.
    """
    if shutil.which("apt-get") is None and shutil.which("slurmctld") is None:
        pytest.skip("no apt-get to install SLURM from Debian packages, and no SLURM installed")
    was_up = _cluster_up()
    r = subprocess.run(["bash", str(START)], capture_output=True, text=True, timeout=900, stdin=subprocess.DEVNULL)
    if r.returncode == CANNOT_HOST:
        pytest.skip(f"this machine cannot host the local SLURM cluster: {r.stderr.strip()}")
    assert r.returncode == 0, f"start_local_slurm.sh failed:\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}"
    yield STATE
    if not was_up:
        s = subprocess.run(["bash", str(STOP)], capture_output=True, text=True, timeout=300)
        assert s.returncode == 0, f"stop_local_slurm.sh failed:\n{s.stdout}\n{s.stderr}"


def _run(cmd: list[str], timeout: float) -> tuple[int, str, float]:
    """Run ``cmd`` with stdout and stderr merged; on timeout, interrupt it so snakemake cancels its SLURM jobs."""
    t0 = time.monotonic()
    with subprocess.Popen(
        cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, stdin=subprocess.DEVNULL
    ) as proc:
        try:
            out, _ = proc.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            proc.send_signal(signal.SIGINT)
            try:
                out, _ = proc.communicate(timeout=60)
            except subprocess.TimeoutExpired:
                proc.kill()
                out, _ = proc.communicate()
            pytest.fail(f"the SLURM run did not finish within {timeout} s:\n{out[-4000:]}")
    return proc.returncode, out, time.monotonic() - t0


def _artefacts(root: Path) -> dict[str, Path]:
    return {str(p.relative_to(root)): p for p in sorted((root / "results").rglob("*.nc"))}


def _attribute_differences(a: Path, b: Path) -> str:
    """What differs between two artefacts: global attributes first, then variables."""
    da, db = read_artefact(a), read_artefact(b)
    diffs = [
        f"attribute {k}: local {da.attrs.get(k)!r} != slurm {db.attrs.get(k)!r}"
        for k in sorted(set(da.attrs) | set(db.attrs))
        if str(da.attrs.get(k)) != str(db.attrs.get(k))
    ]
    if set(da.variables) != set(db.variables):
        diffs.append(f"variables: {sorted(da.variables)} != {sorted(db.variables)}")
    else:
        diffs += [f"variable {v} differs" for v in sorted(da.variables) if not da[v].identical(db[v])]
    return "; ".join(diffs) or "same attributes and data; the netCDF encoding differs"


def test_slurm_run_equals_local_run(slurm_cluster, workdir, tmp_path_factory):
    wd = tmp_path_factory.mktemp("slurm_dag")
    # --cores 2, as in the local run: under the SLURM executor it caps each job's threads (and so its BLAS threads)
    # as locally, and at the node's two CPUs, not the number of jobs at once.
    rc, out, seconds = _run(snakemake_cmd(wd, *PROFILE_ARGS, cores=2), timeout=RUN_TIMEOUT)
    print(f"CI DAG through SLURM: {seconds:.0f} s")
    assert rc == 0, out[-5000:]

    # Every job that is not a local rule went through SLURM, and SLURM ran it to exit status 0.
    remote_jobs = set(re.findall(r"^rule \w+:\n(?:    .*\n)*?    jobid: (\d+)$", out, flags=re.M))
    submitted = dict(re.findall(r"^Job (\d+) has been submitted with SLURM jobid (\d+)", out, flags=re.M))
    assert remote_jobs, "no job was planned for SLURM:\n" + out[-3000:]
    assert set(submitted) == remote_jobs, f"jobs not submitted to SLURM: {sorted(remote_jobs - set(submitted))}"
    ctld_log = (slurm_cluster / "log" / "slurmctld.log").read_text()
    completed = set(re.findall(r"_job_complete: JobId=(\d+) WEXITSTATUS 0$", ctld_log, flags=re.M))
    missing = sorted(set(submitted.values()) - completed, key=int)
    assert not missing, f"SLURM jobs without a successful completion in slurmctld.log: {missing}"

    local, slurm = _artefacts(workdir), _artefacts(wd)
    assert local, "the local run wrote no artefacts"
    assert set(slurm) == set(local), f"artefact sets differ: {sorted(set(slurm) ^ set(local))}"
    different = {
        rel: _attribute_differences(local[rel], slurm[rel])
        for rel in local
        if local[rel].read_bytes() != slurm[rel].read_bytes()
    }
    assert not different, "artefacts that differ between the local and the SLURM run:\n" + "\n".join(
        f"  {rel}: {why}" for rel, why in sorted(different.items())
    )

"""Shared by the workflow tests: two cold runs of the CI-sized DAG per session, and a snakemake runner.

The DAG runs in a temporary working directory with the repository's Snakefile and `.test/config/config.yaml`
merged over the default config. `workdir` is a local run of the whole DAG; `second_cold_run` is a second cold run,
in another folder, of every netCDF artefact and Rerun recording the first wrote (not the figures and markdown
tables, which nothing compares). Where this machine can host the local test cluster (root, apt-get or SLURM
installed), the jobs of :data:`SLURM_TARGETS` go through Snakemake's SLURM executor first and a local run in the
same folder then builds the rest; otherwise all of it runs locally. That local part is killed with kill -9 three
times during long jobs and resumed (:func:`_killed_and_resumed`). The determinism test compares the two runs
(two cold runs, byte for byte), the kill test checks what each kill left, and the SLURM test checks what went
through SLURM: one DAG run serves all three, which keeps `make test` within its budget.

Why a subset through SLURM: each SLURM job starts Snakemake twice (batch step and job step), so the whole ~50-job
set took 5:20 through SLURM on 2 cores, its jobs' wall times summing to 730 s for 243 s of CPU, where the same
jobs run locally in about 4 minutes. The subset holds every kind of job the executor must get right: a
multi-threaded nonlinear simulation, the measured chain from recording to AR(inf) distance for one condition (2
conditions' recordings and TSAs, grids, models), and the detection study with its reference, record jobs and
summary: 20 jobs.
"""

from __future__ import annotations

import os
import re
import shutil
import signal
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import pytest

from tests.limits import HUNG_S

REPO = Path(__file__).resolve().parents[2]
CI_CONFIG = REPO / ".test" / "config" / "config.yaml"


def snakemake_cmd(workdir: Path, *args: str, configfiles: tuple[Path, ...] = (), cores: int = 2) -> list[str]:
    """The command line of a snakemake run of the repository's Snakefile on the CI config in ``workdir``."""
    return [
        sys.executable,
        "-m",
        "snakemake",
        "-s",
        str(REPO / "Snakefile"),
        "--directory",
        str(workdir),
        "--cores",
        str(cores),
        "--configfile",
        str(CI_CONFIG),
        *map(str, configfiles),
        *args,
    ]


def snakemake(
    workdir: Path, *args: str, configfiles: tuple[Path, ...] = (), cores: int = 2, timeout: float = HUNG_S
) -> subprocess.CompletedProcess:
    cmd = snakemake_cmd(workdir, *args, configfiles=configfiles, cores=cores)
    return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)


def planned_rules(result: subprocess.CompletedProcess) -> set[str]:
    return set(re.findall(r"^(?:local)?rule (\w+):", result.stdout + result.stderr, flags=re.M))


#: The targets the SLURM executor builds in `second_cold_run` (20 jobs: module docstring).
SLURM_TARGETS = (
    "results/planetary/nonlinear_planet_crack.nc",
    "results/diagnosis/severe_pitting_distance.nc",
    "results/diagnosis/detection_study.nc",
)


@pytest.fixture(scope="session")
def workdir(tmp_path_factory) -> Path:
    wd = tmp_path_factory.mktemp("dag")
    r = snakemake(wd)
    assert r.returncode == 0, r.stderr[-3000:]
    return wd


# ---------------------------------------------------------------- the local SLURM test cluster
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
    """The local SLURM cluster, up; stopped at teardown only if it was not up before. Skips (once per session)
    where the machine cannot host it; fails if it could but the start script failed."""
    if os.geteuid() != 0:
        pytest.skip("the local SLURM cluster needs root (start_local_slurm.sh installs packages and runs daemons)")
    if shutil.which("apt-get") is None and shutil.which("slurmctld") is None:
        pytest.skip("no apt-get to install SLURM from Debian packages, and no SLURM installed")
    was_up = _cluster_up()
    r = subprocess.run(["bash", str(START)], capture_output=True, text=True, timeout=HUNG_S, stdin=subprocess.DEVNULL)
    if r.returncode == CANNOT_HOST:
        pytest.skip(f"this machine cannot host the local SLURM cluster: {r.stderr.strip()}")
    assert r.returncode == 0, f"start_local_slurm.sh failed:\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}"
    yield STATE
    if not was_up:
        s = subprocess.run(["bash", str(STOP)], capture_output=True, text=True, timeout=HUNG_S)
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
                out, _ = proc.communicate(timeout=HUNG_S)
            except subprocess.TimeoutExpired:
                proc.kill()
                out, _ = proc.communicate()
            pytest.fail(f"the run did not finish within {timeout} s:\n{out[-4000:]}")
    return proc.returncode, out, time.monotonic() - t0


#: The long jobs of the second cold run's local part, outside SLURM_TARGETS (so they run locally with or without the
#: cluster): (the job's log, its artefact). Each kill -9 lands in whichever starts first of those not yet killed.
KILL_CANDIDATES = (
    ("logs/planetary/nonlinear_sun_crack.log", "results/planetary/nonlinear_sun_crack.nc"),
    ("logs/cwt/severe_pitting.log", "results/cwt/severe_pitting.nc"),
    ("logs/spur/cracked.log", "results/spur/cracked.nc"),
    ("logs/planetary/nonlinear_healthy.log", "results/planetary/nonlinear_healthy.nc"),
    ("logs/cwt/healthy.log", "results/cwt/healthy.nc"),
    ("logs/planetary/rotational_sun_crack.log", "results/planetary/rotational_sun_crack.nc"),
)
#: The three kills: seconds into the chosen job, and what dies ("group": Snakemake and its jobs, as when a node
#: dies; "snakemake": only Snakemake, so that its job runs on as an orphan and still writes its output).
KILLS = ((1.5, "group"), (0.5, "snakemake"), (1.0, "group"))


@dataclass(frozen=True)
class Kill:
    """One kill -9 of the second cold run's local part and what it left."""

    log: str  # the log of the job it landed in
    what: str  # "group" or "snakemake"
    returncode: int  # Snakemake's exit status (-9)
    complete: int  # artefacts under their final names, each opened as a complete artefact
    truncated: tuple[str, ...]  # those that did not open, with the error
    unlock_returncode: int  # of `snakemake --unlock`, the documented first step after a crash


@dataclass(frozen=True)
class ColdRun:
    """A finished cold run of the CI DAG: its folder, how it ran, the merged output of its SLURM part (of the local
    part's last run when local), its wall time, the artefacts it built and the kills its local part survived."""

    path: Path
    executor: str  # "slurm" (SLURM_TARGETS through SLURM, the rest locally) or "local"
    cluster: Path | None  # the SLURM state folder (logs) when executor == "slurm"
    output: str
    seconds: float
    targets: tuple[str, ...] = ()
    kills: tuple[Kill, ...] = ()


def _fresh(path: Path, since: float) -> bool:
    """``path`` exists and was written at or after ``since`` (a job's log is truncated when the job starts)."""
    try:
        return path.stat().st_mtime >= since
    except FileNotFoundError:
        return False


def _complete_artefacts(wd: Path) -> tuple[int, tuple[str, ...]]:
    """How many .nc under their final names open as complete artefacts, and those that do not, with the error."""
    from gearfault.io.artefacts import read_artefact

    ok, bad = 0, []
    for p in sorted((wd / "results").rglob("*.nc")):
        try:
            read_artefact(p).close()
            ok += 1
        except Exception as exc:
            bad.append(f"{p.relative_to(wd)}: {type(exc).__name__}: {exc}")
    return ok, tuple(bad)


def _killed_and_resumed(wd: Path, targets: list[str]) -> tuple[tuple[Kill, ...], str, float]:
    """Build ``targets`` locally in ``wd``, killing Snakemake (:data:`KILLS`) three times during long jobs
    (:data:`KILL_CANDIDATES`), each time checking the artefacts and unlocking; then run to the end."""
    cmd = snakemake_cmd(wd, "--", *targets, cores=2)
    t0 = time.monotonic()
    kills, used = [], set()
    for after_s, what in KILLS:
        # Watch every long job not yet killed and not finished, and kill in whichever starts first: waiting for one
        # chosen job would let Snakemake run the others to the end first, leaving none for the next kill.
        watched = [log for log, artefact in KILL_CANDIDATES if log not in used and not (wd / artefact).exists()]
        assert watched, f"every long job of {KILL_CANDIDATES} finished or was used before kill {len(kills) + 1}"
        started = time.time()
        proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
        try:
            while not (begun := [x for x in watched if _fresh(wd / x, started)]):
                assert proc.poll() is None, f"the run ended (rc {proc.returncode}) before any of {watched} started"
                assert time.time() - started < HUNG_S, f"none of {watched} started within {HUNG_S} s"
                time.sleep(0.1)
            log = begun[0]
            used.add(log)
            time.sleep(after_s)
        finally:
            if what == "group":
                os.killpg(proc.pid, signal.SIGKILL)  # the node died: Snakemake and its jobs
            else:
                os.kill(proc.pid, signal.SIGKILL)  # Snakemake died; its job runs on as an orphan
            proc.wait(timeout=HUNG_S)
        complete, truncated = _complete_artefacts(wd)
        unlock = snakemake(wd, "--unlock")
        kills.append(Kill(log, what, proc.returncode, complete, truncated, unlock.returncode))
    # orphaned jobs of the snakemake-only kill may still be writing; the resumed run reruns incomplete jobs itself
    rc, out, _ = _run(cmd, timeout=HUNG_S)
    assert rc == 0, out[-5000:]
    return tuple(kills), out, time.monotonic() - t0


@pytest.fixture(scope="session")
def second_cold_run(request, workdir, tmp_path_factory) -> ColdRun:
    """A second cold run of the CI DAG in its own folder, after `workdir`: through SLURM where possible, and its
    local part killed with kill -9 three times and resumed (the reliability test's fault injection)."""
    try:
        cluster = request.getfixturevalue("slurm_cluster")
    except pytest.skip.Exception:
        cluster = None
    wd = tmp_path_factory.mktemp("dag2")
    # --cores 2, as in the local run: under the SLURM executor it caps each job's threads (and so its BLAS threads)
    # as locally, and at the node's two CPUs, not the number of jobs at once.
    args = PROFILE_ARGS if cluster is not None else ()
    # Every artefact the two tests compare (netCDF and Rerun recordings), with all the jobs they need; not the
    # figures, markdown tables and gallery, which neither compares (about a third of the local run's CPU time).
    compared = sorted(
        p.relative_to(workdir).as_posix() for pattern in ("*.nc", "*.rrd") for p in (workdir / "results").rglob(pattern)
    )
    seconds = 0.0
    out = ""
    if cluster is not None:
        rc, out, seconds = _run(snakemake_cmd(wd, *args, "--", *SLURM_TARGETS, cores=2), timeout=HUNG_S)
        assert rc == 0, out[-5000:]
    kills, rest, rest_s = _killed_and_resumed(wd, compared)
    executor = "slurm" if cluster is not None else "local"
    print(f"second cold run of the CI DAG ({executor}): {seconds:.0f} s through SLURM, {rest_s:.0f} s locally")
    return ColdRun(
        wd, executor, cluster, out if cluster is not None else rest, seconds + rest_s, tuple(compared), kills
    )

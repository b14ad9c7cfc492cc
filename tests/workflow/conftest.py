"""Shared by the workflow tests: one cold run of the CI-sized DAG per session, and a snakemake runner.

The DAG runs in a temporary working directory with the repository's Snakefile and
`.test/config/config.yaml` merged over the default config.
"""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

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
    workdir: Path, *args: str, configfiles: tuple[Path, ...] = (), cores: int = 2, timeout: float = 600
) -> subprocess.CompletedProcess:
    cmd = snakemake_cmd(workdir, *args, configfiles=configfiles, cores=cores)
    return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)


def planned_rules(result: subprocess.CompletedProcess) -> set[str]:
    return set(re.findall(r"^(?:local)?rule (\w+):", result.stdout + result.stderr, flags=re.M))


@pytest.fixture(scope="session")
def workdir(tmp_path_factory) -> Path:
    wd = tmp_path_factory.mktemp("dag")
    r = snakemake(wd)
    assert r.returncode == 0, r.stderr[-3000:]
    return wd

"""slurm: the CI DAG run through Snakemake's SLURM executor on a real single-node cluster equals a local run.

The session fixture `slurm_cluster` (tests/workflow/conftest.py) brings the cluster up with
scripts/slurm/start_local_slurm.sh (installing the Debian packages when they are missing; the GEARFAULT_SLURM_*
settings of the environment apply) and stops it at the end only if it was not up before. `second_cold_run` runs
the CI-sized DAG's long-rule targets (`SLURM_TARGETS`, 20 jobs) with profiles/slurm and profiles/slurm-local in a
temporary directory, then the rest of its artefacts locally in the same folder; this test checks that the SLURM
part's jobs went through SLURM (their SLURM job ids, completed with exit status 0 in slurmctld's log), and that
every results/**/*.nc is byte-identical to the session's cold local run of the same DAG (the `workdir` fixture),
the SLURM-built ones among them. The determinism test compares the same two runs' recordings.

Each SLURM job starts Snakemake twice (batch step and job step), about 3 s of CPU each (docs/cluster.md): the
whole ~50-job set took 5:20 through SLURM on the 2-core CI machine, hence the subset.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from gearfault.io.artefacts import read_artefact

pytestmark = [pytest.mark.slurm, pytest.mark.workflow]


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


def test_slurm_run_equals_local_run(request, second_cold_run, workdir):
    request.getfixturevalue("slurm_cluster")  # skips, with the reason, where the machine cannot host the cluster
    assert second_cold_run.executor == "slurm"
    wd, out, slurm_cluster = second_cold_run.path, second_cold_run.output, second_cold_run.cluster

    # Every job that is not a local rule went through SLURM, and SLURM ran it to exit status 0.
    remote_jobs = set(re.findall(r"^rule \w+:\n(?:    .*\n)*?    jobid: (\d+)$", out, flags=re.M))
    submitted = dict(re.findall(r"^Job (\d+) has been submitted with SLURM jobid (\d+)", out, flags=re.M))
    assert len(remote_jobs) >= 12, f"{len(remote_jobs)} jobs planned for SLURM:\n" + out[-3000:]
    ran = set(re.findall(r"^rule (\w+):", out, flags=re.M))
    assert {"planetary_case", "fstar_model", "diagnosis_distance", "study_job"} <= ran, ran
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

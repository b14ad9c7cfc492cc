"""CF-1.11 over every netCDF artefact of the CI DAG run (the session's `workdir`; no run of its own).

Two checks: compliance-checker's CF 1.11 check (no failure of high or medium priority beyond the known ones of
:data:`tests.io.test_cf.KNOWN_FAILURES`, which must still occur) and this project's rules
(:func:`tests.io.test_cf.cf_problems`: long names in words, udunits units, complete flags, time axes). The checker
runs in two processes: about 0.25 s an artefact.
"""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Iterator
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import pytest

from tests.io.test_cf import KNOWN_CHECKER_ERRORS, KNOWN_FAILURES, cf_problems, compliance_failures, is_known

pytestmark = pytest.mark.workflow


@pytest.fixture(scope="module")
def artefacts(workdir) -> list[Path]:
    found = sorted((workdir / "results").rglob("*.nc"))
    assert len(found) > 30, f"the CI DAG wrote only {len(found)} artefacts"
    return found


@pytest.fixture(scope="module")
def compliance(artefacts) -> dict[Path, tuple[str, list[str], dict[str, str]]]:
    """compliance-checker's result of every artefact: (schema name, high/medium failures, checks that raised)."""
    workers = max(1, min(2, os.cpu_count() or 1))
    with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn")) as pool:
        return dict(zip(artefacts, pool.map(compliance_failures, artefacts), strict=True))


def _relative(path: Path) -> str:
    parts = path.parts
    return "/".join(parts[parts.index("results") :])


def test_every_artefact_keeps_the_cf_rules(artefacts):
    problems = [f"{_relative(p)}: {problem}" for p in artefacts for problem in cf_problems(p)]
    assert not problems, f"{len(problems)} breaches of the CF rules:\n" + "\n".join(problems)


def test_compliance_checker_finds_no_high_or_medium_failure(compliance):
    failures = [
        f"{_relative(p)} ({schema}): {f}"
        for p, (schema, failed, _) in compliance.items()
        for f in failed
        if not is_known(schema, f)
    ]
    raised = [
        f"{_relative(p)}: check {name} raised {err}"
        for p, (_, _, errors) in compliance.items()
        for name, err in errors.items()
        if name not in KNOWN_CHECKER_ERRORS
    ]
    assert not failures + raised, "compliance-checker (CF 1.11):\n" + "\n".join(failures + raised)


def _seen(compliance) -> Iterator[tuple[str, str]]:
    for schema, failed, _ in compliance.values():
        for f in failed:
            yield schema, f


def test_each_known_failure_still_occurs(compliance):
    """A known failure that no artefact shows any more was fixed: remove it from KNOWN_FAILURES."""
    import re

    seen = list(_seen(compliance))
    gone = [
        f"{s}: {p}"
        for s, p, _ in KNOWN_FAILURES
        if not any(schema == s.split("/")[0] and re.search(p, f) for schema, f in seen)
    ]
    assert not gone, "known CF failures no artefact shows any more (drop them from KNOWN_FAILURES):\n" + "\n".join(gone)

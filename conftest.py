"""Repository-level pytest configuration: which source files doctests may import, which tests use the CI DAG's
cold runs, and how pytest-xdist shares the tests between workers.

``make test`` runs in two phases: every test but those that use the session's cold runs of the CI DAG
(``-m "not coldrun"``) on two pytest-xdist workers, then those (``-m coldrun``) in one process, since each cold
run already keeps both cores busy and runs once per process.
"""

import pytest

collect_ignore = ["src/gearfault/__main__.py", "Snakefile", "workflow"]

#: The session fixtures of tests/workflow/conftest.py that run the CI DAG cold (minutes each).
COLD_RUN_FIXTURES = frozenset({"workdir", "second_cold_run", "slurm_cluster"})


@pytest.hookimpl(tryfirst=True)
def pytest_collection_modifyitems(config, items):
    """Mark ``coldrun`` every test that uses a cold run of the CI DAG, and every reliability or SLURM test."""
    for item in items:
        uses = COLD_RUN_FIXTURES & set(getattr(item, "fixturenames", ()))
        if uses or item.get_closest_marker("reliability") or item.get_closest_marker("slurm"):
            item.add_marker(pytest.mark.coldrun)


@pytest.hookimpl(optionalhook=True)
def pytest_xdist_make_scheduler(config, log):
    """One file's tests on one worker (a module fixture is built once), and every workflow test on the same
    worker (the session's cold runs of the CI DAG, tests/workflow/conftest.py, happen once, not once per
    worker); the other files go to whichever worker is free."""
    from xdist.scheduler import LoadScopeScheduling

    class ByFileWorkflowTogether(LoadScopeScheduling):
        def _split_scope(self, nodeid: str) -> str:
            path = nodeid.split("::", 1)[0]
            return "tests/workflow" if path.startswith("tests/workflow/") else path

    return ByFileWorkflowTogether(config, log)

"""Repository-level pytest configuration: which source files doctests may import, and how pytest-xdist shares
the tests between workers (``make test`` runs ``pytest -n 2``)."""

import pytest

collect_ignore = ["src/gearfault/__main__.py", "Snakefile", "workflow"]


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

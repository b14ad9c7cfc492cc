"""Shared fixtures."""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest
from hypothesis import settings

# Property-based tests draw their examples from a seed derived from each test's source ("ci", the default), so that
# every run of the suite, on every machine, tries the same inputs: a failure is then the code's, never the draw's.
# `make fuzz` explores instead ("explore": fresh random examples, many more of them, failures kept in .hypothesis/
# and replayed first next time); add what it finds to the tests as @example.
settings.register_profile("ci", derandomize=True, database=None, deadline=None, print_blob=True)
settings.register_profile("explore", max_examples=2000, deadline=None, print_blob=True)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))

DATA = Path(__file__).parent / "data"
REPO = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def literature():
    """Load a literature table from tests/data/literature by file stem."""

    def load(name: str) -> dict:
        return json.loads((DATA / "literature" / f"{name}.json").read_text())

    return load


@pytest.fixture(scope="session")
def repo() -> Path:
    """The repository root."""
    return REPO

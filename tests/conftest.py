"""Shared fixtures."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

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

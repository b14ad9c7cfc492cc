"""Shared by the stage tests: one tiny stage config, the CI config's sizes, that each test overrides by section."""

from __future__ import annotations

import copy
from collections.abc import Callable
from typing import Any

import pytest

from gearfault.io.config import load_yaml


def _merge(base: dict[str, Any], over: dict[str, Any]) -> dict[str, Any]:
    out = copy.deepcopy(base)
    for k, v in over.items():
        out[k] = _merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else copy.deepcopy(v)
    return out


@pytest.fixture(scope="session")
def stage_config(repo) -> Callable[..., dict[str, Any]]:
    """``stage_config(measured={...}, fstar={...}, ...)``: the default config's gear sets and the CI config's
    measured, fstar and detection_study sections (seconds-long runs), with the given sections merged over them."""
    base = load_yaml(repo / "config" / "config.yaml")
    ci = load_yaml(repo / ".test" / "config" / "config.yaml")
    tiny = {"gearsets": base["gearsets"], **{k: ci[k] for k in ("measured", "fstar", "detection_study")}}

    def build(**sections: Any) -> dict[str, Any]:
        return _merge(tiny, sections)

    return build

"""Figures drawn from artefacts (matplotlib, non-interactive Agg backend)."""

from __future__ import annotations

import importlib
from typing import Any

# Lazy (PEP 562): a job imports the figure module it draws, not every figure module.
_EXPORTS = {
    "mode_shape_gallery": "gearfault.figures.modes",
}
__all__ = sorted(_EXPORTS)


def __getattr__(name: str) -> Any:
    if name in _EXPORTS:
        return getattr(importlib.import_module(_EXPORTS[name]), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__() -> list[str]:
    return __all__

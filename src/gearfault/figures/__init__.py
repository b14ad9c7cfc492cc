"""Figures drawn from artefacts (matplotlib, non-interactive Agg backend)."""

from __future__ import annotations

from gearfault.core.lazy import lazy_exports

# Lazy (PEP 562): a job imports the figure module it draws, not every figure module.
_EXPORTS = {
    "mode_shape_gallery": "gearfault.figures.modes",
}
__all__, __getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)

"""Figures drawn from artefacts (matplotlib, non-interactive Agg backend)."""

from gearfault.figures.modes import mode_shape_gallery

__all__ = ["mode_shape_gallery"]

"""Shared matplotlib setup: the Agg backend and a quiet, readable house style.

Importing this module selects matplotlib's non-interactive Agg backend. The figure modules make their figures
with :func:`new_figure` (the 3-D BIC surface excepted) and write them with :func:`save`, both under ``RC``, the
house style's rcParams (no top and right spines, 9 pt text, tight bounding box, constrained layout, and a fixed SVG
hash salt so that equal figures give equal SVG files).
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt

from gearfault.core.atomic import atomic_path

RC = {
    "figure.dpi": 100,
    "axes.grid": False,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "font.size": 9,
    "savefig.bbox": "tight",
    "svg.hashsalt": "gearfault",  # deterministic SVG ids
    "pdf.compression": 6,
    "figure.constrained_layout.use": True,
}


def new_figure(*args, **kwargs):  # type: ignore[no-untyped-def]
    """``plt.subplots`` under the house style.

    Parameters
    ----------
    *args, **kwargs
        Passed to :func:`matplotlib.pyplot.subplots` (``nrows, ncols``, ``figsize`` [inch], ``squeeze`` ...).

    Returns
    -------
    fig : matplotlib.figure.Figure
        The new figure.
    axes : matplotlib.axes.Axes or ndarray of Axes
        Its axes, as ``plt.subplots`` returns them.
    """
    with plt.rc_context(RC):
        return plt.subplots(*args, **kwargs)


def save(fig, path, *, dpi: int, title: str | None = None, title_size: float = 11) -> Path:  # type: ignore[no-untyped-def]
    """Save a figure without timestamps in the metadata, so equal figures give equal files, and close it.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure.
    path : str or Path
        Where to write it; the suffix (png, svg, pdf) picks the format. Written atomically.
    dpi : int
        Resolution of raster formats [1/inch].
    title : str, optional
        The figure's title (``suptitle``).
    title_size : float
        Its font size [pt] (default 11).

    Returns
    -------
    Path
        ``path``.
    """
    if title is not None:
        fig.suptitle(title, fontsize=title_size)
    meta = {"Software": "gearfault", "CreationDate": None} if str(path).endswith(".pdf") else {"Software": "gearfault"}
    if str(path).endswith(".svg"):
        meta = {"Date": None, "Creator": "gearfault"}
    try:
        with atomic_path(path) as tmp, plt.rc_context(RC):
            fig.savefig(tmp, dpi=dpi, metadata=meta, format=Path(path).suffix.lstrip("."))
    finally:
        plt.close(fig)
    return Path(path)

"""Shared matplotlib setup: the Agg backend, a quiet, readable house style, and a checker of figures.

Importing this module selects matplotlib's non-interactive Agg backend. The figure modules make their figures
with :func:`new_figure` (the 3-D BIC surface excepted) and write them with :func:`save`, both under ``RC``, the
house style's rcParams (no top and right spines, 9 pt text, tight bounding box, constrained layout, and a fixed SVG
hash salt so that equal figures give equal SVG files).

Before writing, :func:`save` runs :func:`figure_problems` over the figure: every axes that shows data has x and y
labels in words with a unit in square brackets (``"Frequency [Hz]"``; ``"[-]"`` for a dimensionless quantity),
every colour-mapped image, mesh or scatter has a colour bar, and an axes with several differently labelled lines
has a legend. It logs each problem as a warning, naming the file, or raises when the environment variable
``GEARFAULT_STRICT_FIGURES`` is ``1``. An axes that is deliberately without some of these (a schematic drawing, a
legend-only or text-only panel) says so with :func:`exempt`.
"""

from __future__ import annotations

import logging
import os
import re
from pathlib import Path

import matplotlib
import numpy as np

matplotlib.use("Agg")

import matplotlib.pyplot as plt

from gearfault.core.atomic import atomic_path

_log = logging.getLogger(__name__)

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

#: The environment variable that turns the checker's warnings into an error in :func:`save`.
STRICT_ENV = "GEARFAULT_STRICT_FIGURES"
#: The checks of :func:`figure_problems`, the names :func:`exempt` takes.
CHECKS = ("labels", "units", "colorbar", "legend")
_EXEMPT_ATTR = "_gearfault_exempt"
_UNIT = re.compile(r"\[[^\[\]]+\]")
_SUPERSCRIPT = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")
_TOKEN = re.compile(r"^([A-Za-z]+)(-?\d+)?$")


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


def unit_text(units: str, *, power: int = 1) -> str:
    """An artefact's units attribute (``"m s-2"``, ``"rad s-2"``, ``"N m-1"``, ``"1"``) as an axis unit.

    Parameters
    ----------
    units : str
        Space-separated factors, each a symbol with an optional integer exponent (UDUNITS style, as the
        artefacts store them); ``"1"`` or ``""`` for a dimensionless quantity.
    power : int
        Raise the units to this power first (2 for a variance or a power) (default 1).

    Returns
    -------
    str
        ``"m/s²"``, ``"rad/s²"``, ``"N/m"``, ``"m²/s⁴"`` (``power`` 2), or ``"-"`` when dimensionless; a string the
        parser does not recognise comes back unchanged (raised to ``power`` in parentheses).
    """
    text = str(units).strip()
    if text in ("", "1", "-"):
        return "-"
    num, den = [], []
    for tok in text.split():
        m = _TOKEN.match(tok)
        if m is None:
            return text if power == 1 else f"({text}){str(power).translate(_SUPERSCRIPT)}"
        exp = int(m.group(2) or 1) * power
        part = (num if exp > 0 else den, abs(exp))
        part[0].append(m.group(1) + (str(part[1]).translate(_SUPERSCRIPT) if part[1] != 1 else ""))
    top = " ".join(num) if num else "1"
    return f"{top}/{' '.join(den)}" if den else top


def axis_label(quantity: str, units: str, *, power: int = 1) -> str:
    """``"Quantity [unit]"`` from a quantity in words and an artefact's units attribute.

    Parameters
    ----------
    quantity : str
        The quantity in words (``"Sun angular acceleration"``).
    units : str
        Its units as the artefact stores them (``"rad s-2"``), see :func:`unit_text`.
    power : int
        Raise the units to this power (default 1).

    Returns
    -------
    str
        ``"Sun angular acceleration [rad/s²]"``.
    """
    return f"{quantity} [{unit_text(units, power=power)}]"


def to_db(amplitude: np.ndarray, *, floor_db: float = -300.0) -> np.ndarray:
    """An amplitude as decibels re one unit, ``20 log10(|a| / 1)``, with zeros at ``floor_db``.

    Parameters
    ----------
    amplitude : ndarray
        Amplitudes in the quantity's unit (an amplitude spectrum, not a power).
    floor_db : float
        The value of zero amplitudes [dB] (default -300).

    Returns
    -------
    ndarray
        The levels [dB re 1 unit], the shape of ``amplitude``.
    """
    a = np.abs(np.asarray(amplitude, dtype=float))
    with np.errstate(divide="ignore"):
        return np.maximum(20.0 * np.log10(a), floor_db)


def minmax_envelope(t: np.ndarray, x: np.ndarray, bins: int = 2000) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Decimate a long trace to its minimum and maximum in each of ``bins`` consecutive bins.

    Drawn as ``fill_between(tc, lo, hi)``, the envelope shows the shape of a trace that has many more samples
    than the panel has pixel columns (which a line plot draws as a solid block); peaks are kept exactly.

    Parameters
    ----------
    t : ndarray, shape (n,)
        Abscissae, increasing (time [s], angle ...).
    x : ndarray, shape (n,)
        The trace.
    bins : int
        Number of bins, about the panel's width in pixels (default 2000); a trace of at most ``bins`` samples
        comes back sample by sample (``lo`` = ``hi`` = ``x``).

    Returns
    -------
    tc : ndarray, shape (m,)
        Each bin's mean abscissa.
    lo, hi : ndarray, shape (m,)
        Each bin's minimum and maximum of ``x``.
    """
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    if x.size <= bins:
        return t, x, x
    edges = np.linspace(0, x.size, bins + 1).astype(int)
    starts = edges[:-1]
    lo = np.minimum.reduceat(x, starts)
    hi = np.maximum.reduceat(x, starts)
    tc = np.add.reduceat(t, starts) / np.diff(edges)
    return tc, lo, hi


def exempt(ax, *checks: str, reason: str) -> None:  # type: ignore[no-untyped-def]
    """Exempt one axes from some (or all) checks of :func:`figure_problems`, saying why.

    For panels that are meant to lack them: a schematic drawing without axes, a legend-only or text-only panel.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes.
    *checks : str
        Names from :data:`CHECKS` (``"labels"``, ``"units"``, ``"colorbar"``, ``"legend"``); none exempts it from
        all of them.
    reason : str
        Why, for the reader of the figure code (required, non-empty).

    Raises
    ------
    ValueError
        If a check is not in :data:`CHECKS` or ``reason`` is empty.
    """
    bad = [c for c in checks if c not in CHECKS]
    if bad or not reason.strip():
        raise ValueError(f"exempt: unknown checks {bad} (known: {CHECKS}) or empty reason {reason!r}")
    current = dict(getattr(ax, _EXEMPT_ATTR, {}))
    for c in checks or CHECKS:
        current[c] = reason
    setattr(ax, _EXEMPT_ATTR, current)


def _exempted(ax, check: str) -> bool:  # type: ignore[no-untyped-def]
    return check in getattr(ax, _EXEMPT_ATTR, {})


def _is_colorbar(ax) -> bool:  # type: ignore[no-untyped-def]
    return getattr(ax, "_colorbar", None) is not None


def _has_data(ax) -> bool:  # type: ignore[no-untyped-def]
    return bool(ax.lines or ax.collections or ax.images or ax.patches)


def _mappables(ax) -> list:  # type: ignore[no-untyped-def]
    """The colour-mapped artists of an axes: images, meshes, contour sets and scatters coloured by value."""
    out = list(ax.images)
    for c in ax.collections:
        if c.get_array() is not None:
            out.append(c)
    return out


def _label_ok(text: str) -> bool:
    return bool(_UNIT.search(text))


def _sibling_labels(ax, which: str) -> list[str]:  # type: ignore[no-untyped-def]
    """The labels on ``which`` ("x" or "y") of the axes sharing that axis with ``ax`` (``ax`` excluded)."""
    grouper = ax.get_shared_x_axes() if which == "x" else ax.get_shared_y_axes()
    get = "get_xlabel" if which == "x" else "get_ylabel"
    return [getattr(s, get)() for s in grouper.get_siblings(ax) if s is not ax]


def _axis_names(ax) -> tuple[str, ...]:  # type: ignore[no-untyped-def]
    return ("x", "y", "z") if getattr(ax, "name", "") == "3d" else ("x", "y")


def figure_problems(fig) -> list[str]:  # type: ignore[no-untyped-def]
    """The problems of a figure's axes, in words; an empty list for a figure that passes.

    Each axes that shows data (lines, collections, images or patches; colour-bar axes are checked with their
    mappable) is checked, unless :func:`exempt` exempted it from a check:

    - ``labels``: it has an x and a y label (and a z label in 3-D). An unlabelled axis passes if an axes it shares
      that axis with (``sharex``/``sharey`` small multiples), or the figure's ``supxlabel``/``supylabel``, labels it.
    - ``units``: each of those labels states a unit in square brackets (``"[Hz]"``, ``"[dB re 1 m/s²]"``;
      ``"[-]"`` for a dimensionless quantity).
    - ``colorbar``: each colour-mapped image, mesh, contour set or value-coloured scatter has a colour bar (its own,
      or one of another mappable with the same norm), and the colour bar's label states a unit.
    - ``legend``: an axes with two or more differently labelled lines or scatters (labels not starting with
      ``_``) has a legend, or the figure has one.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure, fully drawn (before :func:`save`).

    Returns
    -------
    list of str
        One message per problem, naming the axes by its index in ``fig.axes`` and its title.
    """
    problems: list[str] = []
    mappables = [m for ax in fig.axes if not _is_colorbar(ax) for m in _mappables(ax)]
    bar_norms = [m.norm for m in mappables if getattr(m, "colorbar", None) is not None]
    sup = {
        "x": getattr(fig, "_supxlabel", None),
        "y": getattr(fig, "_supylabel", None),
    }
    sup_text = {k: (v.get_text() if v is not None else "") for k, v in sup.items()}
    for i, ax in enumerate(fig.axes):
        if _is_colorbar(ax):
            cb = ax._colorbar
            label = cb.ax.get_ylabel() if cb.orientation == "vertical" else cb.ax.get_xlabel()
            if not _label_ok(label):
                problems.append(f"colour bar {i}: label {label!r} states no unit in [brackets]")
            continue
        if not _has_data(ax):
            continue
        name = f"axes {i} ({ax.get_title() or 'untitled'!r})"
        for which in _axis_names(ax):
            label = getattr(ax, f"get_{which}label")()
            if not label.strip():
                if which in sup_text and sup_text[which].strip():
                    label = sup_text[which]
                elif which in ("x", "y"):
                    shared = [s for s in _sibling_labels(ax, which) if s.strip()]
                    label = shared[0] if shared else ""
            if not label.strip():
                if not _exempted(ax, "labels"):
                    problems.append(f"{name}: no {which} label")
            elif not _label_ok(label) and not _exempted(ax, "units"):
                problems.append(f"{name}: {which} label {label!r} states no unit in [brackets]")
        if not _exempted(ax, "colorbar"):
            for m in _mappables(ax):
                if getattr(m, "colorbar", None) is None and not any(m.norm is n for n in bar_norms):
                    problems.append(f"{name}: colour-mapped {type(m).__name__} without a colour bar")
        if not _exempted(ax, "legend"):
            labels = {
                a.get_label()
                for a in [*ax.lines, *ax.collections]
                if a.get_label() and not str(a.get_label()).startswith("_")
            }
            if len(labels) >= 2 and ax.get_legend() is None and not fig.legends:
                problems.append(f"{name}: {len(labels)} labelled lines ({', '.join(sorted(labels))}) but no legend")
    return problems


def save(fig, path, *, dpi: int, title: str | None = None, title_size: float = 11) -> Path:  # type: ignore[no-untyped-def]
    """Check a figure, save it without timestamps in the metadata (equal figures give equal files), and close it.

    The checker :func:`figure_problems` runs first: its problems are logged as warnings naming the file, or,
    when the environment variable ``GEARFAULT_STRICT_FIGURES`` is ``1``, raised (and nothing is written).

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

    Raises
    ------
    ValueError
        If ``GEARFAULT_STRICT_FIGURES=1`` and the figure has problems (the figure is closed, no file written).
    """
    if title is not None:
        fig.suptitle(title, fontsize=title_size)
    problems = figure_problems(fig)
    if problems:
        if os.environ.get(STRICT_ENV, "") == "1":
            plt.close(fig)
            raise ValueError(f"figure {path}: " + "; ".join(problems))
        for p in problems:
            _log.warning("figure %s: %s", path, p)
    meta = {"Software": "gearfault", "CreationDate": None} if str(path).endswith(".pdf") else {"Software": "gearfault"}
    if str(path).endswith(".svg"):
        meta = {"Date": None, "Creator": "gearfault"}
    try:
        with atomic_path(path) as tmp, plt.rc_context(RC):
            fig.savefig(tmp, dpi=dpi, metadata=meta, format=Path(path).suffix.lstrip("."))
    finally:
        plt.close(fig)
    return Path(path)

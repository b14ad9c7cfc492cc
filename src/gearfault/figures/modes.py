"""Mode-shape figures of the planetary model (thesis Figs 3.6-3.11), from the modal-table artefact."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from matplotlib.lines import Line2D
from matplotlib.patches import Circle

from gearfault.figures.style import exempt, new_figure, save
from gearfault.io.codecs.verification import ModalTableArtefact

# Drawing radii (arbitrary units): ring, carrier (planet-centre circle), sun, planet.
_R = {"ring": 1.0, "carrier": 0.62, "sun": 0.30, "planet": 0.26}
_COLOURS = {"ring": "0.35", "carrier": "tab:green", "sun": "tab:orange", "planet": "tab:blue"}


def _draw_body(ax, centre, radius, angle, colour, *, ghost: bool) -> None:  # type: ignore[no-untyped-def]
    style = dict(fill=False, lw=0.8 if ghost else 1.4, ls="--" if ghost else "-", ec="0.75" if ghost else colour)
    ax.add_patch(Circle(centre, radius, **style))
    # A radius marker shows the rotation.
    ax.plot(
        [centre[0], centre[0] + radius * math.cos(angle)],
        [centre[1], centre[1] + radius * math.sin(angle)],
        color=style["ec"],
        lw=style["lw"],
    )


def draw_mode(ax, shape: np.ndarray, labels: list[str], n_planets: int, *, amplitude: float = 0.12) -> None:  # type: ignore[no-untyped-def]
    """Draw one mode shape of the Lin & Parker model on ``ax`` (undeformed dashed, deformed solid).

    Ring, sun, carrier circle and planets are drawn at fixed radii (ring 1); each body moves by its translations
    and turns by its rotation ``u`` (shown by a radius marker), the shape scaled so that its largest translation,
    or half its largest rotation, is drawn as ``amplitude``.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The panel to draw on; its ticks and spines are removed.
    shape : ndarray, shape (n_dof,)
        One mass-normalised mode shape [kg^-1/2], in the order of ``labels``.
    labels : list of str
        The DOF labels (``ring.x``, ``sun.u``, ``carrier.y``, ``planet1.zeta`` ...; translations and the
        rotational coordinates ``u`` of every member and of planets 1 to ``n_planets``).
    n_planets : int
        Number of planets of the model.
    amplitude : float
        Drawn size of the largest motion, in drawing units (ring radius 1) [-] (default 0.12).
    """
    values = dict(zip(labels, shape, strict=True))
    trans = [abs(values[k]) for k in labels if k.endswith((".x", ".y", ".zeta", ".eta"))]
    rot = [abs(values[k]) for k in labels if k.endswith(".u")]
    scale = amplitude / max(max(trans), max(rot) * 0.5, 1e-300)
    for ghost in (True, False):
        s = 0.0 if ghost else scale
        for member in ("ring", "sun"):
            c = (s * values[f"{member}.x"], s * values[f"{member}.y"])
            _draw_body(
                ax,
                c,
                _R[member],
                s * values[f"{member}.u"] / _R[member] * 2.5 + math.pi / 2,
                _COLOURS[member],
                ghost=ghost,
            )
        cc = np.array([s * values["carrier.x"], s * values["carrier.y"]])
        carrier_rot = s * values["carrier.u"] / _R["carrier"] * 2.5
        ax.add_patch(Circle(tuple(cc), _R["carrier"], fill=False, lw=0.6, ls=":", ec="0.75" if ghost else "tab:green"))
        for n in range(1, n_planets + 1):
            psi = 2 * math.pi * (n - 1) / n_planets
            er, et = np.array([math.cos(psi), math.sin(psi)]), np.array([-math.sin(psi), math.cos(psi)])
            base = cc + _R["carrier"] * (math.cos(carrier_rot) * er + math.sin(carrier_rot) * et)
            centre = (
                _R["carrier"] * er
                if ghost
                else base + s * (values[f"planet{n}.zeta"] * er + values[f"planet{n}.eta"] * et)
            )
            _draw_body(
                ax,
                tuple(centre),
                _R["planet"],
                psi + s * values[f"planet{n}.u"] / _R["planet"] * 2.5,
                _COLOURS["planet"],
                ghost=ghost,
            )
    ax.set_xlim(-1.2, 1.2)
    ax.set_ylim(-1.2, 1.2)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    for sp in ax.spines.values():
        sp.set_visible(False)


def _legend_handles() -> list[Line2D]:
    """Proxy artists of the gallery's legend: the members' colours and the undeformed (dashed) outline."""
    names = {"sun": "sun", "planet": "planets", "ring": "ring", "carrier": "carrier (planet-centre circle)"}
    handles = [
        Line2D(
            [],
            [],
            color=_COLOURS[k],
            lw=0.6 if k == "carrier" else 1.4,
            ls=":" if k == "carrier" else "-",
            label=f"{label}, deformed",
        )
        for k, label in names.items()
    ]
    handles.append(Line2D([], [], color="0.75", lw=0.8, ls="--", label="undeformed"))
    return handles


def mode_shape_gallery(modal: ModalTableArtefact, n_planets: int, path: str | Path, *, dpi: int = 120) -> Path:
    """One panel per distinct non-zero frequency of the ``n_planets`` model (thesis Figs 3.6-3.11).

    A legend below the panels names the members by colour (sun, planets, ring, carrier) and the undeformed
    outline (dashed grey).

    Parameters
    ----------
    modal : ModalTableArtefact
        A ``modal_table`` artefact's record.
    n_planets : int
        Which model of the artefact to draw.
    path : path-like
        Output image file; its folder is created if needed, its suffix (png, svg, pdf) picks the format.
    dpi : int
        Raster resolution [1/inch] (default 120).

    Returns
    -------
    Path
        ``path``, written.

    Raises
    ------
    ValueError
        If the artefact holds no model with ``n_planets`` planets (:meth:`ModalTableArtefact.model`).
    """
    row = modal.model(n_planets)
    freqs = modal.frequency_hz[row]
    valid = ~np.isnan(freqs)
    labels = [str(x) for x in modal.dof_label[row][valid]]
    picks: list[int] = []
    for j in np.flatnonzero(valid):
        if freqs[j] <= 1e-6:
            continue
        if picks and abs(freqs[j] - freqs[picks[-1]]) <= 1e-6 * freqs[j]:
            continue
        picks.append(int(j))
    ncol = 4
    nrow = math.ceil(len(picks) / ncol)
    fig, axes = new_figure(nrow, ncol, figsize=(2.4 * ncol, 2.5 * nrow))
    for ax in np.ravel(axes):
        ax.set_axis_off()
    for ax, j in zip(np.ravel(axes), picks, strict=False):
        ax.set_axis_on()
        shape = modal.mode_shape[row][valid][:, j]
        draw_mode(ax, shape, labels, n_planets)
        kind = str(modal.mode_type[row][j])
        ax.set_title(f"{freqs[j]:.1f} Hz\n{kind} (m = {int(modal.multiplicity[row][j])})", fontsize=8)
        exempt(ax, "labels", "units", reason="a schematic drawing of a mode shape, in drawing units without axes")
    fig.legend(handles=_legend_handles(), loc="outside lower center", ncol=6, fontsize=8, frameon=False)
    fig.suptitle(
        f"Mode shapes, Lin & Parker (1999) example, N = {n_planets} (thesis Figs 3.6-3.11)\n"
        "radius markers show each body's rotation",
        fontsize=9,
    )
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    return save(fig, path, dpi=dpi)

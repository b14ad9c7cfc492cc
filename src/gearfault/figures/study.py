"""Detection-study figures: ROC curves and AUC against severity (results/diagnosis/detection_study.nc)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from gearfault.diagnosis import roc_curve
from gearfault.figures.style import new_figure, save
from gearfault.io.codecs.diagnosis import StudyArtefact

_FSTAR_STYLE = {"lw": 2.0}
_CLASSICAL_STYLE = {"lw": 0.9, "alpha": 0.8}


def _is_fstar(name: str) -> bool:
    return name.startswith("fstar")


def _hardest_cell(st: StudyArtefact) -> int:
    """The cell of lowest SNR and, among those, the largest speed fluctuation."""
    snr = np.array([c[0] for c in st.summary.cells])
    fl = np.array([c[1] for c in st.summary.cells])
    return int(np.lexsort((-fl, snr))[0])


def roc_figure(st: StudyArtefact, path: str | Path, *, dpi: int = 120) -> Path:
    """ROC of every statistic in the hardest (SNR, fluctuation) cell, one panel per (location, severity),
    against that cell's healthy population (pooling cells would mix populations whose levels differ).

    The hardest cell is the one of lowest SNR and, among those, largest speed fluctuation. FS-TAR statistics are
    drawn thick, classical indicators thin; a dashed line marks the study's false-alarm probability.

    Parameters
    ----------
    st : StudyArtefact
        The detection study (``results/diagnosis/detection_study.nc``).
    path, dpi
        As in :func:`~gearfault.figures.style.save`: the image file and its resolution.

    Returns
    -------
    Path
        The ROC figure's file.
    """
    sm, rec = st.summary, st.records
    locs, sevs, stats = list(sm.locations), list(sm.severities), list(sm.statistics)
    fig, axes = new_figure(
        len(locs),
        len(sevs),
        figsize=(2.6 * len(sevs) + 1.5, 2.4 * len(locs) + 0.6),
        squeeze=False,
        sharex=True,
        sharey=True,
    )
    cell = _hardest_cell(st)
    in_cell = rec.cell == cell
    group = np.where(in_cell, rec.group, "")
    sev = rec.severity
    cmap = __import__("matplotlib").colormaps["tab20"]
    for li, loc in enumerate(locs):
        for ki, s in enumerate(sevs):
            ax = axes[li][ki]
            healthy_sel = group == "healthy"
            fault_sel = (group == loc) & np.isclose(sev, s)
            for si, name in enumerate(stats):
                v = rec.statistics[name]
                h, f = v[healthy_sel], v[fault_sel]
                h, f = h[np.isfinite(h)], f[np.isfinite(f)]
                if h.size < 2 or f.size < 2:
                    continue
                pfa, pd, _ = roc_curve(h, f)
                style = _FSTAR_STYLE if _is_fstar(name) else _CLASSICAL_STYLE
                ax.step(pfa, pd, where="post", color=cmap(si % 20), label=name, **style)
            ax.plot([0, 1], [0, 1], color="0.7", lw=0.6, ls=":")
            ax.axvline(st.pfa, color="0.5", lw=0.6, ls="--")
            ax.set(xlim=(0, 1), ylim=(0, 1.02), title=f"{loc}, severity {s:g}")
            if ki == 0:
                ax.set_ylabel("Detection rate [-]")
            if li == len(locs) - 1:
                ax.set_xlabel("False-alarm rate [-]")
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside right center", fontsize=7, frameon=False)
    return save(
        fig,
        path,
        dpi=dpi,
        title=f"Detection study (synthetic rig): ROC of FS-TAR statistics (thick) and classical indicators in the "
        f"hardest cell ({sm.cells[cell][0]:g} dB SNR, ±{100 * sm.cells[cell][1]:g} % speed); dashed: PFA {st.pfa:g}",
        title_size=10,
    )


def auc_figure(st: StudyArtefact, path: str | Path, *, dpi: int = 120) -> Path:
    """AUC against severity, the worst cell of each statistic, with the bootstrap interval of the FS-TAR
    statistics; and the localisation accuracy.

    One panel per fault location (dashed: AUC 0.95), and a last panel with the localisation accuracy of each
    location against severity (dashed: 95 %).

    Parameters
    ----------
    st : StudyArtefact
        The detection study whose summary is drawn.
    path, dpi
        Image destination and dpi, as :func:`~gearfault.figures.style.save` takes them.

    Returns
    -------
    Path
        ``path``, the AUC figure written.
    """
    s = st.summary
    locs, sevs, stats = list(s.locations), np.array(s.severities), list(s.statistics)
    fig, axes = new_figure(1, len(locs) + 1, figsize=(3.3 * (len(locs) + 1) + 1.5, 3.4), squeeze=False)
    cmap = __import__("matplotlib").colormaps["tab20"]
    auc = s.auc  # statistic, cell, location, severity
    for li, loc in enumerate(locs):
        ax = axes[0][li]
        for si, name in enumerate(stats):
            col = auc[si, :, li, :]
            worst_cell = np.nanargmin(np.where(np.isnan(col), np.inf, col), axis=0)
            y = col[worst_cell, np.arange(sevs.size)]
            style = _FSTAR_STYLE if _is_fstar(name) else _CLASSICAL_STYLE
            ax.plot(sevs, y, marker="o", ms=3, color=cmap(si % 20), label=name, **style)
            if _is_fstar(name):
                lo = s.auc_low[si, worst_cell, li, np.arange(sevs.size)]
                hi = s.auc_high[si, worst_cell, li, np.arange(sevs.size)]
                ax.fill_between(sevs, lo, hi, color=cmap(si % 20), alpha=0.15, lw=0)
        ax.axhline(0.95, color="0.5", lw=0.6, ls="--")
        ax.set(
            xscale="log",
            ylim=(0.3, 1.02),
            xlabel="Severity, impact / first mesh harmonic [-]",
            ylabel="AUC, worst (SNR, fluctuation) cell [-]",
            title=f"{loc} faults",
        )
    ax = axes[0][-1]
    acc = s.accuracy
    for li, loc in enumerate(locs):
        ax.plot(sevs, 100 * acc[:, li], marker="s", label=loc)
    ax.axhline(95, color="0.5", lw=0.6, ls="--")
    ax.set(
        xscale="log",
        ylim=(0, 102),
        xlabel="Severity, impact / first mesh harmonic [-]",
        ylabel="Localisation accuracy [%]",
        title="Localisation accuracy",
    )
    ax.legend(fontsize=7, frameon=False)
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside right center", fontsize=7, frameon=False)
    return save(
        fig,
        path,
        dpi=dpi,
        title="Detection study (synthetic rig): AUC against severity; dashed: AUC 0.95 and 95 % accuracy",
        title_size=10,
    )

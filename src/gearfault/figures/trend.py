"""The trend figure: the calibrated detection's statistics against the recordings' dates
(``results/diagnosis/trend.nc``), with the thresholds at the PFA and the first alarm marked."""

from __future__ import annotations

import datetime as dt
from pathlib import Path

import numpy as np

from gearfault.diagnosis.design import CONFORMAL_STATISTICS
from gearfault.figures.style import new_figure, save
from gearfault.io.codecs.diagnosis import TrendArtefact

_WITNESS_LABELS = {
    "planet": "planet witness\n(over the baseline) [-]",
    "sun": "sun witness\n(over the baseline) [-]",
    "ring": "ring witness\n(over the baseline) [-]",
}


def trend_figure(t: TrendArtefact, path: str | Path, *, dpi: int = 120) -> Path:
    """The detector statistic and the three witnesses against date, each with its threshold at the PFA (dashed)
    and the first alarm (a vertical line, labelled with its date).

    Parameters
    ----------
    t : TrendArtefact
        The trend (rows in date order).
    path, dpi
        As in :func:`~gearfault.figures.style.save`: the image file and its resolution.

    Returns
    -------
    Path
        ``path``.
    """
    rows = t.detection.rows
    det = rows[0].detector
    dates = [dt.datetime.fromisoformat(d) for d in t.dates]
    fig, axes = new_figure(4, 1, figsize=(7.5, 8.5), sharex=True)
    series = [(det, f"{det.replace('_', ' ')}\n(detector) [-]", [r.assessment.statistics[det] for r in rows])]
    series += [(w, _WITNESS_LABELS[w], [r.assessment.witnesses[w] for r in rows]) for w in ("planet", "sun", "ring")]
    first = t.first_alarm
    for ax, (key, label, values) in zip(axes, series, strict=True):
        v = np.asarray(values, dtype=float)
        alarm = np.asarray([r.assessment.detected for r in rows]) if key == det else v >= t.thresholds[key]
        ax.plot(dates, v, "-", color="0.6", lw=1.0)
        # one legend, on the first panel, explains the markers of all four
        first_panel = key == det
        ax.plot(
            [d for d, a in zip(dates, alarm, strict=True) if not a],
            v[~alarm],
            "o",
            color="tab:blue",
            label=("no alarm" if det in CONFORMAL_STATISTICS else "below the threshold") if first_panel else "_below",
        )
        ax.plot(
            [d for d, a in zip(dates, alarm, strict=True) if a],
            v[alarm],
            "o",
            color="tab:red",
            label="alarm" if first_panel else "_alarm",
        )
        thr = t.thresholds[key]
        if np.isfinite(thr):
            ax.axhline(
                thr,
                ls="--",
                color="tab:red",
                lw=1.0,
                label=(
                    f"threshold at PFA {rows[0].pfa:g}"
                    + (" (null without the record; p conformal)" if det in CONFORMAL_STATISTICS else "")
                )
                if first_panel
                else "_threshold",
            )
        if first is not None:
            ax.axvline(dates[first], color="tab:red", lw=0.8, alpha=0.6)
        ax.set_ylabel(label, fontsize=8)
    if first is not None:
        axes[0].annotate(
            f"first alarm {t.dates[first]} ({rows[first].condition})",
            xy=(dates[first], axes[0].get_ylim()[1]),
            xytext=(4, -12),
            textcoords="offset points",
            fontsize=8,
            color="tab:red",
        )
    axes[0].legend(fontsize=7, loc="upper left")
    axes[-1].set_xlabel("Date of the recording [YYYY-MM-DD]")
    fig.autofmt_xdate()
    data = "synthetic rig" if all(r.synthetic for r in rows) else "recordings"
    return save(fig, path, dpi=dpi, title=f"Calibrated detection over time ({data})")

"""Figures drawn from artefacts (matplotlib, non-interactive Agg backend).

Each figure function takes the record of one or more artefacts (:mod:`gearfault.io.codecs`), draws it under the
house style and writes one image file (png, svg or pdf, by the path's suffix), returning its path; the figure
stages (:mod:`gearfault.stages.figures`) read the artefacts and call them. This layer sits between the stages and
io: it draws records and reads no file itself, and no layer below it imports matplotlib.

House style and checker (:mod:`gearfault.figures.style`)
--------------------------------------------------------
RC
    The rcParams of every figure (no top/right spines, 9 pt text, constrained layout, deterministic SVG ids).
new_figure
    ``plt.subplots`` under the house style.
save
    Check a figure, write it atomically, without timestamps in its metadata, with an optional title, and close it.
figure_problems, CHECKS, exempt, STRICT_ENV
    The checker :func:`save` runs: axes with data but without labels in words with a unit in [brackets],
    colour-mapped images without a colour bar, several labelled lines without a legend; its checks; the
    explicit opt-out of one axes (a schematic drawing, a text or legend-only panel); and the environment
    variable (``GEARFAULT_STRICT_FIGURES=1``) that makes :func:`save` raise instead of warning.
axis_label, unit_text, to_db, minmax_envelope
    ``"Quantity [unit]"`` from an artefact's units attribute (``"m s-2"`` as ``m/s²``); amplitudes in dB re 1
    unit; a long trace as its minimum and maximum per bin (drawn as an envelope, not a solid block).

Chapter 3: dynamic models
-------------------------
mode_shape_gallery, draw_mode
    Mode shapes of the Lin & Parker model, one panel per natural frequency (Figs 3.6-3.11), and one mode on one
    panel (:mod:`~gearfault.figures.modes`).
stiffness_figure, response_figure, comparison_figure
    Spur pair (:mod:`~gearfault.figures.spur`): mesh stiffness against profile shift and crack depth (Figs
    3.15-3.17, 3.23), one case's responses (Figs 3.24-3.38), the cases' bearing accelerations side by side.
stiffness_figure, case_figure, comparison_figure, validation_figure
    Planetary gear set (:mod:`~gearfault.figures.planetary`): mesh stiffnesses with phasing (Figs 3.43-3.44),
    one case's accelerations and spectra (Figs 3.45-3.72), healthy against faulty sun spectra (Fig 3.55), and
    the 15-DOF model's validation (Fig 3.62).

Chapters 4 and 6: measured data (:mod:`gearfault.figures.measured`)
-------------------------------------------------------------------
recording_figure
    A raw recording: waveform with tacho pulses, speed, spectrum (Fig 4.2).
condition_figure
    One condition's averages, order spectrum, CWT scalogram and planet and sun residuals (Figs 4.3-4.4, 6.1-6.2).
spectra_comparison_figure
    Each condition's order spectrum around the first mesh harmonic against the reference, risen sidebands
    labelled (Figs 4.3-4.4).

Chapters 6 and 7: FS-TAR models and diagnosis (:mod:`gearfault.figures.fstar`)
-------------------------------------------------------------------------------
grid_figure
    BIC over the (na, pa) order grid, surface and map (Fig 7.1).
model_figure
    The APD-refined model: prediction, residuals, AR trajectories, variance, frozen modes, APD path (Fig 7.2).
psd_figure
    The frozen-time model PSD and the mesh harmonics' power over time (Figs 6.3-6.4).
distance_figure
    The AR(inf) distance over one and two revolutions, with the localisation (Fig 7.3).

Calibrated detection over time (:mod:`gearfault.figures.trend`)
---------------------------------------------------------------
trend_figure
    The detector statistic and the three witnesses against the recordings' dates, thresholds and first alarm.

Detection study (:mod:`gearfault.figures.study`)
------------------------------------------------
roc_figure
    ROC curves of every statistic in the hardest (SNR, speed fluctuation) cell.
auc_figure
    AUC against severity in each statistic's worst cell, and the localisation accuracy.

Gallery (:mod:`gearfault.figures.gallery`)
------------------------------------------
GalleryEntry, ENTRIES
    One kind of figure (rule, file pattern, chapter, thesis figures, caption, config keys) and the registry of
    them all.
CHAPTERS
    The thesis chapters the gallery groups figures by.
entry_for
    The entry and wildcards of a figure path.
gallery_markdown
    ``results/figures/gallery.md``: every figure by chapter, with its caption and config values.
caption_rst, report_rules
    A figure rule's Snakemake report caption, and the rules whose figures go into the report.
data_sentence, DATA_SENTENCE_RST, DATA_CHAPTERS
    Whose data the chapter 4-7 figures show (the synthetic rig, which one, or the recordings, which files): for
    the gallery, as the report captions' Jinja template, and the chapters it is said for.
"""

from __future__ import annotations

from gearfault.core.lazy import lazy_exports

# Lazy (PEP 562): a job imports the figure module it draws, not every figure module.
_EXPORTS = {
    "mode_shape_gallery": "gearfault.figures.modes",
}
__all__, __getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)

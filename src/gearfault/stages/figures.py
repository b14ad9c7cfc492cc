"""Figure stages: read an artefact, draw, write image files.

Each ``run_figure_*`` reads its artefacts, calls a drawing function of :mod:`gearfault.figures` and returns the
image's path. Their ``params`` is the config's ``figures`` section, of which they read ``dpi`` (default 120; the
image format is the output path's suffix). :func:`run_figure_gallery` writes the gallery page and
:func:`write_report_captions` the Snakemake report's captions.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from gearfault.core.errors import InputError
from gearfault.figures.modes import mode_shape_gallery
from gearfault.figures.spur import comparison_figure, response_figure, stiffness_figure


def run_figure_modes(modal_artefact: str | Path, n_planets: int, out: str | Path, params: Mapping[str, Any]) -> Path:
    """Mode-shape gallery of the ``n_planets`` model from a modal-table artefact.

    Parameters
    ----------
    modal_artefact : str or Path
        The modal-table artefact (``results/verification/modal_table.nc``).
    n_planets : int
        Which of its models to draw.
    out : str or Path
        The image to write (png, svg or pdf).
    params : mapping
        The ``figures`` config section; ``dpi`` [1/inch] is read.

    Returns
    -------
    Path
        The image's path.

    Raises
    ------
    InputError
        If the artefact holds no model with ``n_planets`` planets.
    """
    from gearfault.io.codecs.verification import MODAL_TABLE

    ds = MODAL_TABLE.read(modal_artefact)
    available = [int(n) for n in ds.n_planets]
    if n_planets not in available:
        raise InputError(f"n_planets = {n_planets}: {modal_artefact} holds models for N = {available}")
    return mode_shape_gallery(ds, n_planets, out, dpi=int(params.get("dpi", 120)))


def run_figure_spur_stiffness(artefact: str | Path, out: str | Path, params: Mapping[str, Any]) -> Path:
    """Mesh-stiffness figures (thesis Figs 3.15-3.17 and 3.23).

    Parameters
    ----------
    artefact : str or Path
        The spur pair's mesh-stiffness artefact (``results/spur/mesh_stiffness.nc``).
    out : str or Path
        Output image.
    params : mapping
        Figure settings (the ``figures`` section: ``dpi``).

    Returns
    -------
    Path
        ``out``.
    """
    from gearfault.io.codecs.dynamics import SPUR_STIFFNESS

    return stiffness_figure(SPUR_STIFFNESS.read(artefact), out, dpi=int(params.get("dpi", 120)))


def run_figure_spur_case(artefact: str | Path, out: str | Path, params: Mapping[str, Any]) -> Path:
    """Response figure of one spur case (thesis Figs 3.24-3.38).

    Parameters
    ----------
    artefact : str or Path
        One case artefact (``results/spur/{case}.nc``).
    out : str or Path
        The figure file to write.
    params : mapping
        The config's ``figures`` section, for its ``dpi``.

    Returns
    -------
    Path
        Where the figure went (``out``).
    """
    from gearfault.io.codecs.dynamics import SPUR_CASE

    return response_figure(SPUR_CASE.read(artefact), out, dpi=int(params.get("dpi", 120)))


def run_figure_spur_comparison(artefacts: list[str | Path], out: str | Path, params: Mapping[str, Any]) -> Path:
    """Healthy-against-faulty figure of the spur cases.

    Parameters
    ----------
    artefacts : list of str or Path
        The case artefacts to overlay.
    out : str or Path
        Image file.
    params : mapping
        ``figures`` config section (its ``dpi`` is used).

    Returns
    -------
    Path
        The written image, ``out``.
    """
    from gearfault.io.codecs.dynamics import SPUR_CASE

    return comparison_figure([SPUR_CASE.read(a) for a in artefacts], out, dpi=int(params.get("dpi", 120)))


def run_figure_planetary(what: str, artefacts: list[str | Path], out: str | Path, params: Mapping[str, Any]) -> Path:
    """Planetary figures: ``stiffness`` (one case), ``case`` (one case), ``comparison`` (cases), ``validation``.

    Parameters
    ----------
    what : str
        ``"stiffness"``, ``"case"``, ``"comparison"`` or ``"validation"``.
    artefacts : list of str or Path
        The case artefacts (``results/planetary/{model}_{case}.nc``; the first one only for ``stiffness`` and
        ``case``), or for ``validation`` the validation artefact.
    out : str or Path
        The image to draw into.
    params : mapping
        The ``figures`` section; only ``dpi`` matters.

    Returns
    -------
    Path
        Path of the image.

    Raises
    ------
    InputError
        If ``what`` is none of the four.
    """
    from gearfault.figures import planetary as fig
    from gearfault.io.codecs.dynamics import PLANETARY_CASE, PLANETARY_VALIDATION

    dpi = int(params.get("dpi", 120))
    if what == "validation":
        return fig.validation_figure(PLANETARY_VALIDATION.read(artefacts[0]), out, dpi=dpi)
    data = [PLANETARY_CASE.read(a) for a in artefacts]
    if what == "stiffness":
        return fig.stiffness_figure(data[0], out, dpi=dpi)
    if what == "case":
        return fig.case_figure(data[0], out, dpi=dpi)
    if what == "comparison":
        return fig.comparison_figure(data, out, dpi=dpi)
    raise InputError(f"figure {what!r}: must be stiffness, case, comparison or validation")


def run_figure_measured(what: str, artefacts: list[str | Path], out: str | Path, params: Mapping[str, Any]) -> Path:
    """Measured-data figures: ``recording`` (one rig artefact), ``condition`` (tsa, spectra, cwt of one condition)
    or ``comparison`` (sidebands, then the spectra).

    Parameters
    ----------
    what : str
        ``"recording"`` or ``"condition"``; any other value draws the comparison.
    artefacts : list of str or Path
        The artefacts in the order above: one recording; exactly a TSA, a spectra and a CWT artefact; or the
        sideband table followed by every condition's spectra.
    out : str or Path
        Output image path.
    params : mapping
        Drawing options: the ``figures`` section, whose ``dpi`` is read.

    Returns
    -------
    Path
        The image, at ``out``.
    """
    from gearfault.figures import measured as fig
    from gearfault.io.codecs.measured import CWT, RECORDING, SIDEBANDS, SPECTRA, TSA

    dpi = int(params.get("dpi", 120))
    if what == "recording":
        return fig.recording_figure(RECORDING.read(artefacts[0]), out, dpi=dpi)
    if what == "condition":
        tsa, sp, cw = artefacts
        return fig.condition_figure(TSA.read(tsa), SPECTRA.read(sp), CWT.read(cw), out, dpi=dpi)
    sidebands, *spectra = artefacts
    return fig.spectra_comparison_figure(SIDEBANDS.read(sidebands), [SPECTRA.read(a) for a in spectra], out, dpi=dpi)


def run_figure_fstar(what: str, artefacts: list[str | Path], out: str | Path, params: Mapping[str, Any]) -> Path:
    """FS-TAR figures: ``grid``, ``model`` or ``psd``, the figure of one FS-TAR artefact; ``distance``, a distance
    artefact and the localisation table.

    Parameters
    ----------
    what : str
        ``"grid"``, ``"model"``, ``"psd"`` or ``"distance"``.
    artefacts : list of str or Path
        The order-grid, model or PSD artefact (the first one is read); for ``distance``, the distance artefact and
        the localisation table.
    out : str or Path
        Where to save the figure.
    params : mapping
        Config section ``figures`` (``dpi``).

    Returns
    -------
    Path
        The saved figure's path.

    Raises
    ------
    InputError
        If ``distance`` is not given exactly two artefacts.
    KeyError
        If ``what`` is none of the four.
    """
    from gearfault.figures import fstar as fig
    from gearfault.io.codecs.fstar import FSTAR_MODEL, ORDER_GRID, PSD

    dpi = int(params.get("dpi", 120))
    if what == "distance":
        from gearfault.io.codecs.diagnosis import DISTANCE, LOCALIZATION  # the diagnosis layer, for this one only

        if len(artefacts) != 2:
            raise InputError("gearfault figure-fstar distance: --inputs DISTANCE LOCALIZATION")
        return fig.distance_figure(DISTANCE.read(artefacts[0]), LOCALIZATION.read(artefacts[1]), out, dpi=dpi)
    codec, draw = {
        "grid": (ORDER_GRID, fig.grid_figure),
        "model": (FSTAR_MODEL, fig.model_figure),
        "psd": (PSD, fig.psd_figure),
    }[what]
    return draw(codec.read(artefacts[0]), out, dpi=dpi)


def run_figure_study(what: str, artefacts: list[str | Path], out: str | Path, params: Mapping[str, Any]) -> Path:
    """Detection-study figures: ``roc`` or ``auc``.

    Parameters
    ----------
    what : str
        ``"roc"`` (:func:`~gearfault.figures.study.roc_figure`) or ``"auc"``
        (:func:`~gearfault.figures.study.auc_figure`).
    artefacts : list of str or Path
        The study artefact (``results/diagnosis/detection_study.nc``) first; others are ignored.
    out : str or Path
        The figure's file.
    params : mapping
        The figure config (``figures`` section), read for ``dpi``.

    Returns
    -------
    Path
        ``out``, drawn.

    Raises
    ------
    KeyError
        If ``what`` is neither.
    """
    from gearfault.figures import study as fig
    from gearfault.io.codecs.diagnosis import STUDY

    draw = {"roc": fig.roc_figure, "auc": fig.auc_figure}[what]
    return draw(STUDY.read(artefacts[0]), out, dpi=int(params.get("dpi", 120)))


def run_figure_gallery(figures: list[str | Path], out: str | Path, config: Mapping[str, Any]) -> Path:
    """``results/figures/gallery.md``: every figure with its thesis numbers, caption and config keys.

    ``config`` maps dotted keys ("measured.snr_db") or nests sections; either way the captions quote it.

    Parameters
    ----------
    figures : list of str or Path
        The figure files; each must exist and lie under ``out``'s folder, and its path relative to that folder
        must match a gallery entry.
    out : str or Path
        The markdown file to write.
    config : mapping
        The config values the captions quote: dotted keys (what the workflow passes, only the keys of the
        entries' ``config_keys``) or nested sections.

    Returns
    -------
    Path
        ``out`` as a Path.

    Raises
    ------
    InputError
        If a listed figure does not exist.
    KeyError
        If a figure is in no gallery entry.
    ValueError
        If a figure does not lie under ``out``'s folder.
    """
    from gearfault.core.atomic import write_text_atomic
    from gearfault.figures.gallery import gallery_markdown

    out = Path(out)
    rel = []
    for f in figures:
        p = Path(f)
        if not p.exists():
            raise InputError(f"figure {p} listed for the gallery does not exist")
        rel.append(str(p.resolve().relative_to(out.resolve().parent)))
    nested: dict[str, Any] = {}
    for key, value in config.items():
        if "." in key:
            d = nested
            *head, last = key.split(".")
            for h in head:
                d = d.setdefault(h, {})
            d[last] = value
        else:
            nested[key] = value
    write_text_atomic(out, gallery_markdown(rel, config=nested))
    return out


def write_report_captions(out_dir: str | Path) -> list[Path]:
    """The Snakemake report's captions (workflow/report/*.rst) from the gallery registry.

    Parameters
    ----------
    out_dir : str or Path
        The folder to write into (created if needed): one ``{rule}.rst`` per figure rule and ``workflow.rst``,
        the report's introduction.

    Returns
    -------
    list of Path
        The files written, the rules' captions first and ``workflow.rst`` last.
    """
    from gearfault.core.atomic import write_text_atomic
    from gearfault.figures.gallery import CHAPTERS, caption_rst, report_rules

    d = Path(out_dir)
    d.mkdir(parents=True, exist_ok=True)
    paths = []
    for rule in report_rules():
        p = d / f"{rule}.rst"
        write_text_atomic(p, caption_rst(rule).splitlines())
        paths.append(p)
    intro = [
        "gearfault reproduces the thesis *Fault detection of a planetary gear system based on non-linear dynamic "
        "modeling and vibration signals via non-stationary time series models* as a Snakemake DAG.",
        "",
        "The figures are grouped by thesis chapter: " + "; ".join(CHAPTERS.values()) + ". Each caption names the "
        "thesis figure it reproduces and the config keys behind it. "
        "{% if snakemake.config['measured']['source'] == 'recordings' %}The data of chapters 4-7 are **your "
        "recordings**: {% for c, e in snakemake.config['measured']['recordings'].items() %}``{{ c }}`` from "
        "``{{ e['path'] }}``{% if not loop.last %}; {% endif %}{% endfor %}.{% else %}The data of chapters 4-7 are "
        "**the {{ snakemake.config['measured']['rig'] }} synthetic rig, not measurements** (the thesis's recordings "
        "are not available).{% endif %} The detection study runs on the synthetic rig. The side-by-side "
        "table of thesis, reference and gearfault values is ``results/reproduction.md``; the misprints the "
        "project corrects are in ``docs/ERRATA.md``.",
        "",
        "Config: ``measured.source`` = {{ snakemake.config['measured']['source'] }}, ``measured.seed`` = "
        "{{ snakemake.config['measured']['seed'] }}.",
    ]
    p = d / "workflow.rst"
    write_text_atomic(p, intro)
    return [*paths, p]

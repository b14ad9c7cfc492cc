"""Figure stages: read an artefact, draw, write image files."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from gearfault.core.errors import InputError
from gearfault.figures.modes import mode_shape_gallery
from gearfault.figures.spur import comparison_figure, response_figure, stiffness_figure


def run_figure_modes(modal_artefact: str | Path, n_planets: int, out: str | Path, params: Mapping[str, Any]) -> Path:
    """Mode-shape gallery of the ``n_planets`` model from a modal-table artefact."""
    from gearfault.io.codecs.verification import MODAL_TABLE

    ds = MODAL_TABLE.read(modal_artefact)
    available = [int(n) for n in ds.n_planets]
    if n_planets not in available:
        raise InputError(f"n_planets = {n_planets}: {modal_artefact} holds models for N = {available}")
    return mode_shape_gallery(ds, n_planets, out, dpi=int(params.get("dpi", 120)))


def run_figure_spur_stiffness(artefact: str | Path, out: str | Path, params: Mapping[str, Any]) -> Path:
    """Mesh-stiffness figures (thesis Figs 3.15-3.17 and 3.23)."""
    from gearfault.io.codecs.dynamics import SPUR_STIFFNESS

    return stiffness_figure(SPUR_STIFFNESS.read(artefact), out, dpi=int(params.get("dpi", 120)))


def run_figure_spur_case(artefact: str | Path, out: str | Path, params: Mapping[str, Any]) -> Path:
    """Response figure of one spur case (thesis Figs 3.24-3.38)."""
    from gearfault.io.codecs.dynamics import SPUR_CASE

    return response_figure(SPUR_CASE.read(artefact), out, dpi=int(params.get("dpi", 120)))


def run_figure_spur_comparison(artefacts: list[str | Path], out: str | Path, params: Mapping[str, Any]) -> Path:
    """Healthy-against-faulty figure of the spur cases."""
    from gearfault.io.codecs.dynamics import SPUR_CASE

    return comparison_figure([SPUR_CASE.read(a) for a in artefacts], out, dpi=int(params.get("dpi", 120)))


def run_figure_planetary(what: str, artefacts: list[str | Path], out: str | Path, params: Mapping[str, Any]) -> Path:
    """Planetary figures: ``stiffness`` (one case), ``case`` (one case), ``comparison`` (cases), ``validation``."""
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
    """``recording`` (one rig artefact), ``condition`` (tsa, spectra, cwt of one condition) or ``comparison``
    (sidebands, then the spectra)."""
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
    """``grid``, ``model`` or ``psd``: the figure of one FS-TAR artefact; ``distance``: a distance artefact and the
    localisation table."""
    from gearfault.figures import fstar as fig
    from gearfault.io.codecs.diagnosis import DISTANCE, LOCALIZATION
    from gearfault.io.codecs.fstar import FSTAR_MODEL, ORDER_GRID, PSD

    dpi = int(params.get("dpi", 120))
    if what == "distance":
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
    """``roc`` or ``auc``: a figure of the detection study."""
    from gearfault.figures import study as fig
    from gearfault.io.codecs.diagnosis import STUDY

    draw = {"roc": fig.roc_figure, "auc": fig.auc_figure}[what]
    return draw(STUDY.read(artefacts[0]), out, dpi=int(params.get("dpi", 120)))


def run_figure_gallery(figures: list[str | Path], out: str | Path, config: Mapping[str, Any]) -> Path:
    """``results/figures/gallery.md``: every figure with its thesis numbers, caption and config keys.

    ``config`` maps dotted keys ("measured.snr_db") or nests sections; either way the captions quote it."""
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
    """The Snakemake report's captions (workflow/report/*.rst) from the gallery registry."""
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
        "thesis figure it reproduces and the config keys behind it. The data of chapters 4-7 are **the "
        "synthetic rig, not measurements**, unless ``measured.source`` is ``recordings``. The side-by-side "
        "table of thesis, reference and gearfault values is ``results/reproduction.md``; the misprints the "
        "project corrects are in ``docs/ERRATA.md``.",
        "",
        "Config: ``measured.source`` = {{ snakemake.config['measured']['source'] }}, ``measured.seed`` = "
        "{{ snakemake.config['measured']['seed'] }}.",
    ]
    p = d / "workflow.rst"
    write_text_atomic(p, intro)
    return [*paths, p]

"""Every figure of the CI DAG passes the figure checker (:func:`gearfault.figures.style.figure_problems`).

PNGs cannot be inspected, so each figure the CI DAG wrote under ``results/figures/`` is drawn again in-process, from
that run's artefacts (the session fixture ``workdir``: no second DAG run), by the stage function its rule calls, into
a temporary folder, at a low dpi to keep it quick. Every figure given to ``save`` is checked, and
``GEARFAULT_STRICT_FIGURES=1`` is set, as a rule's job would run in strict mode. The set of figures redrawn must
equal the set the DAG wrote, so that no figure escapes the check.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import pytest
import yaml

from gearfault.figures import style
from gearfault.figures.gallery import entry_for
from gearfault.stages import figures as stages
from tests.workflow.conftest import CI_CONFIG, REPO

pytestmark = pytest.mark.workflow

FIGURE_SUFFIXES = {".png", ".svg", ".pdf"}
PARAMS = {"dpi": 30}  # the check does not depend on the resolution


def _merged(base: dict, over: dict) -> dict:
    out = dict(base)
    for k, v in over.items():
        out[k] = _merged(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


def _config() -> dict:
    """The CI DAG's config: .test/config/config.yaml over config/config.yaml, as the workflow merges them."""
    base = yaml.safe_load((REPO / "config" / "config.yaml").read_text())
    return _merged(base, yaml.safe_load(CI_CONFIG.read_text()))


def _drawer(rel: str, r: Path, cfg: dict) -> Callable[[Path], object]:
    """How the figure ``rel`` (relative to results/figures/) is drawn: its rule's stage call, with its inputs."""
    if Path(rel).with_suffix("").as_posix() == "ch7/trend":  # drawn by the detection_trend stage, not a figure rule
        from gearfault.figures.trend import trend_figure
        from gearfault.io.codecs.diagnosis import TREND

        return lambda out: trend_figure(TREND.read(r / "diagnosis/trend.nc"), out, dpi=PARAMS["dpi"])
    entry, w = entry_for(rel)
    rule = entry.rule
    if rule == "figure_modes":
        return lambda out: stages.run_figure_modes(r / "verification/modal_table.nc", int(w["n"]), out, PARAMS)
    if rule == "figure_spur_stiffness":
        return lambda out: stages.run_figure_spur_stiffness(r / "spur/mesh_stiffness.nc", out, PARAMS)
    if rule == "figure_spur_case":
        return lambda out: stages.run_figure_spur_case(r / f"spur/{w['case']}.nc", out, PARAMS)
    if rule == "figure_spur_comparison":
        ins = [r / f"spur/{c}.nc" for c in cfg["spur"]["cases"]]
        return lambda out: stages.run_figure_spur_comparison(ins, out, PARAMS)
    if rule == "figure_planetary_stiffness":
        ins = [r / f"planetary/rotational_{w['case']}.nc"]
        return lambda out: stages.run_figure_planetary("stiffness", ins, out, PARAMS)
    if rule == "figure_planetary_case":
        ins = [r / f"planetary/{w['model']}_{w['case']}.nc"]
        return lambda out: stages.run_figure_planetary("case", ins, out, PARAMS)
    if rule == "figure_planetary_comparison":
        pl = cfg["planetary"]
        ins = [r / f"planetary/{m}_{c}.nc" for m in pl["models"] for c in pl["cases"]]
        return lambda out: stages.run_figure_planetary("comparison", ins, out, PARAMS)
    if rule == "figure_planetary_validation":
        return lambda out: stages.run_figure_planetary("validation", [r / "planetary/validation.nc"], out, PARAMS)
    if rule == "figure_measured_recording":
        return lambda out: stages.run_figure_measured("recording", [r / f"rig/{w['condition']}.nc"], out, PARAMS)
    if rule == "figure_measured_condition":
        c = w["condition"]
        ins = [r / f"tsa/{c}.nc", r / f"spectra/{c}.nc", r / f"cwt/{c}.nc"]
        return lambda out: stages.run_figure_measured("condition", ins, out, PARAMS)
    if rule == "figure_measured_comparison":
        ins = [r / "spectra/sidebands.nc", *(r / f"spectra/{c}.nc" for c in cfg["measured"]["conditions"])]
        return lambda out: stages.run_figure_measured("comparison", ins, out, PARAMS)
    if rule == "figure_fstar":
        kind = Path(entry.pattern).name.removeprefix("fstar_").removesuffix("_{condition}")
        what = {"order_grid": "grid", "model": "model", "psd": "psd"}[kind]
        ins = [r / f"fstar/{w['condition']}_{kind}.nc"]
        return lambda out: stages.run_figure_fstar(what, ins, out, PARAMS)
    if rule == "figure_distance":
        ins = [r / f"diagnosis/{w['condition']}_distance.nc", r / "diagnosis/localization.nc"]
        return lambda out: stages.run_figure_fstar("distance", ins, out, PARAMS)
    if rule == "figure_detection_study":
        return lambda out: stages.run_figure_study(w["what"], [r / "diagnosis/detection_study.nc"], out, PARAMS)
    raise AssertionError(f"{rel}: rule {rule} has no redraw in this test; add it to _drawer")


def test_every_ci_figure_passes_the_checker(workdir, tmp_path, monkeypatch):
    results = workdir / "results"
    written = sorted(
        p.relative_to(results / "figures").as_posix()
        for p in (results / "figures").rglob("*")
        if p.suffix in FIGURE_SUFFIXES
    )
    assert written, f"the CI DAG wrote no figures under {results / 'figures'}"
    checked: dict[str, list[str]] = {}
    real = style.figure_problems

    def recording(fig):  # type: ignore[no-untyped-def]
        problems = real(fig)
        checked[current] = checked.get(current, []) + problems
        return problems

    monkeypatch.setattr(style, "figure_problems", recording)
    monkeypatch.setenv(style.STRICT_ENV, "1")
    # the checker reads the figure before it is rendered: an empty file stands for the render (most of the cost)
    import matplotlib.figure

    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", lambda self, fname, **kw: Path(fname).write_bytes(b""))
    cfg = _config()
    failures = {}
    for current in written:
        out = tmp_path / current
        out.parent.mkdir(parents=True, exist_ok=True)
        try:
            _drawer(current, results, cfg)(out)
        except ValueError as e:  # the strict checker's error; the problems are also in ``checked``
            failures[current] = str(e)
    problems = {rel: p for rel, p in checked.items() if p}
    assert not problems, "figures with problems:\n" + "\n".join(f"{k}: {v}" for k, v in problems.items())
    assert not failures, failures
    assert set(checked) == set(written), f"not checked: {sorted(set(written) - set(checked))}"
    drawn = sorted(p.relative_to(tmp_path).as_posix() for p in tmp_path.rglob("*") if p.suffix in FIGURE_SUFFIXES)
    assert drawn == written

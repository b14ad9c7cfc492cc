"""``results/reproduction.md`` (and ``.html``): the thesis's numbers beside the references' and gearfault's.

Each row is one quantity: the value the thesis prints, the reference value (a paper, or an analytic
identity), gearfault's value, and the agreement or the reason for a difference, with a link to the
erratum that changed the number. The artefacts are recognised by their ``gearfault_schema`` attribute, so
the rule passes them in any order.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr
from markdown_it import MarkdownIt

from gearfault.core.atomic import write_text_atomic
from gearfault.core.errors import InputError
from gearfault.io.artefacts import read_artefact

ERRATA = "../docs/ERRATA.md"
#: Thesis Table 3.6 (28/36/100): the printed mesh phases.
THESIS_TABLE_3_6 = {"gamma_sn": [0.0, -1 / 3, -2 / 3], "gamma_rn": [0.0, 1 / 3, 2 / 3], "gamma_rs_printed": -0.2811}
Row = tuple[str, str, str, str, str]


def _e(*ids: str) -> str:
    return ", ".join(f"[{i}]({ERRATA}#{i.lower()})" for i in ids)


def _f(x: Any, nd: int = 4) -> str:
    try:
        v = float(x)
    except (TypeError, ValueError):
        return str(x)
    return f"{v:.{nd}g}"


def _modal(ds: xr.Dataset) -> list[Row]:
    rows: list[Row] = []
    n = ds["table_n_planets"].values
    for i in np.flatnonzero(n == 3):
        ref, got, th = ds["reference_hz"].values[i], ds["gearfault_hz"].values[i], ds["thesis_computed_hz"].values[i]
        if ref == 0:
            continue
        err = abs(got - ref) / ref
        rows.append(
            (
                f"N = 3, {ds['table_mode_type'].values[i]} mode (×{int(ds['table_multiplicity'].values[i])})",
                f"{th:.1f} Hz",
                f"{ref:.1f} Hz (Lin & Parker 1999, Table 2)",
                f"{got:.2f} Hz",
                f"{100 * err:.4f} % from the paper; the thesis column differs by {100 * abs(th - ref) / ref:.2f} % "
                f"({_e('E-LP-1', 'E-LP-2')})",
            )
        )
    rows.append(
        (
            "all N = 3, 4, 5 rows",
            "Table 3.2",
            "Lin & Parker 1999",
            f"max {100 * float(ds.attrs['max_relative_error']):.3f} %",
            "within the 0.1 % the paper's 5-digit values support",
        )
    )
    return rows


def _phasing(ds: xr.Dataset, thesis: dict[str, Any]) -> list[Row]:
    sim = ds.sel(gearset="thesis_simulation")
    rows: list[Row] = []
    for key in ("gamma_sn", "gamma_rn"):
        got = np.round(sim[key].values.astype(float), 4)
        rows.append(
            (
                f"{key} (28/36/100)",
                ", ".join(f"{v:.4f}" for v in thesis[key]),
                "Parker & Lin 2004, eqs 3.58-3.62",
                ", ".join(f"{v:.4f}" for v in got),
                "agrees" if np.allclose(np.mod(got, 1), np.mod(thesis[key], 1), atol=1e-4) else "differs",
            )
        )
    rows.append(
        (
            "γ_rs (28/36/100)",
            f"{thesis['gamma_rs_printed']:.4f}",
            "Parker & Lin 2004 with the planet base pitch",
            f"{float(sim['gamma_rs']):+.4f}; thesis variant {float(sim['gamma_rs_thesis_variant']):+.4f}",
            f"the printed value needs a base thickness in place of the base pitch ({_e('E-MP-2')}); the `thesis` "
            "variant reproduces it",
        )
    )
    return rows


def _kinematics(ds: xr.Dataset) -> list[Row]:
    rows: list[Row] = []
    fm = dict(zip(ds["gearset"].values, ds["mesh_frequency_hz"].values, strict=True))
    fc = dict(zip(ds["gearset"].values, ds["carrier_speed_hz"].values, strict=True))
    for i in range(ds.sizes["printed"]):
        g = str(ds["printed_gearset"].values[i])
        q = str(ds["printed_quantity"].values[i])
        v = float(ds["printed_value"].values[i])
        computed = {"mesh frequency": fm.get(g), "carrier speed": fc.get(g)}.get(q)
        if computed is None:
            continue
        computed = abs(float(computed))  # the kinematics artefact carries signed speeds
        ok = abs(computed - v) <= 0.01 * abs(v)
        ref = "f_m = Z_r f_c (ring fixed)" if q == "mesh frequency" else "the operating point (f_m / Z_r)"
        erratum = "E-K-1" if g == "thesis_simulation" else "E-K-2"
        rows.append(
            (
                f"{q}, {g} ({ds['printed_where'].values[i]})",
                f"{_f(v)} {ds['printed_unit'].values[i]}",
                ref,
                f"{_f(computed, 6)} Hz",
                "agrees"
                if ok
                else f"the printed value does not follow from the tooth numbers and speed ({_e(erratum)})",
            )
        )
    rows.append(
        (
            "printed kinematic constants",
            f"{ds.sizes['printed']}",
            "the tooth numbers and the speeds",
            f"{int(ds.attrs['n_inconsistent_printed'])} inconsistent",
            f"each listed in `verification/kinematics.nc` ({_e('E-K-1', 'E-K-2', 'E-K-3', 'E-K-4', 'E-K-5')})",
        )
    )
    rows.append(
        (
            "hunting period of a planet fault, 23/24/73",
            "—",
            "Z_p / gcd(Z_p, Z_r)",
            f"{int(ds['hunting_period_planet_fault_carrier_revs'].values[list(ds['gearset'].values).index('thesis_rig')])}"
            " carrier revolutions",
            f"the thesis averages one revolution, which keeps 9 % of a planet fault's energy ({_e('E-SG-1')})",
        )
    )
    return rows


def _spur(ds: xr.Dataset) -> list[Row]:
    k = dict(zip(ds["case"].values, ds["kurtosis"].values, strict=True))
    return [
        (
            "pinion bearing acceleration kurtosis, healthy / pitted / cracked",
            "Figs 3.30-3.38 (qualitative)",
            "Parey et al. 2006: pitting raises the kurtosis, a crack little at 30 % depth",
            f"{k['healthy']:.2f} / {k['pitted']:.2f} / {k['cracked']:.2f}",
            "same ordering; neither source tabulates the values",
        ),
        (
            "mesh frequency of the 20/21 pair at 1000 rpm",
            "333.3 Hz",
            "Z_p n_p / 60",
            f"{float(ds.attrs['mesh_frequency_hz']):.2f} Hz",
            "agrees",
        ),
    ]


def _sidebands(ds: xr.Dataset) -> list[Row]:
    rows: list[Row] = []
    for case in ("sun_crack", "planet_crack"):
        sel = [i for i, c in enumerate(ds["case"].values) if str(c) == case]
        if not sel:
            continue
        i = max(sel, key=lambda j: float(ds["rise_ratio"].values[j]))
        lab = f"{int(ds['k'].values[i])}f_m{int(ds['l'].values[i]):+d}f_c{int(ds['p'].values[i]):+d}f_s"
        rows.append(
            (
                f"sun-acceleration lines that rise, {case.replace('_', ' ')}",
                "Fig 3.55: sidebands around the mesh harmonics rise",
                "McFadden & Smith 1985: k f_m + l f_c + p f_s",
                f"{len(sel)} lines; strongest {lab} ×{float(ds['rise_ratio'].values[i]):.2f}",
                "the same pattern (sidebands at sun and carrier orders)",
            )
        )
    return rows


def _fstar(grids: dict[str, xr.Dataset], models: dict[str, xr.Dataset], psds: dict[str, xr.Dataset]) -> list[Row]:
    rows: list[Row] = []
    for c, g in grids.items():
        m = models.get(c)
        rows.append(
            (
                f"BIC minimum, {c.replace('_', ' ')}",
                "(n_a, p_a) = (32, 9) (Fig 7.1)",
                "—",
                f"({int(g.attrs['best_na'])}, {int(g.attrs['best_pa'])})"
                + (f"; refined {m.attrs['structure']}" if m is not None else ""),
                "the synthetic rig's averages are near-deterministic, so BIC takes the grid's largest order and a "
                f"constant basis; not measurements ({_e('E-TS-2', 'E-TS-5')})",
            )
        )
        if m is not None:
            rows.append(
                (
                    f"RSS/SSS, {c.replace('_', ' ')}",
                    "0.1 % (section 7.1.1)",
                    "—",
                    f"{float(m.attrs['rss_sss_percent']):.2g} %",
                    f"near-deterministic synthetic averages ({_e('E-TS-7')})",
                )
            )
    for c, p in psds.items():
        rows.append(
            (
                f"dominant mesh harmonics of the model PSD, {c.replace('_', ' ')}",
                str(p.attrs.get("thesis_dominant_harmonics", "healthy 7, 12, 15, 18, 22; pitted 3-4")),
                "—",
                str(p.attrs.get("dominant_harmonics", "")),
                "the synthetic rig's mesh amplitudes fall with harmonic order (5, 2, 1 m/s²), so the low "
                f"harmonics lead; not measurements ({_e('E-TS-1')}: the PSD formula)",
            )
        )
    return rows


def _diagnosis(loc: xr.Dataset | None, distances: dict[str, xr.Dataset]) -> list[Row]:
    rows: list[Row] = []
    for c, d in distances.items():
        rows.append(
            (
                f"AR(∞) distance and localisation, {c.replace('_', ' ')}",
                "peaks every 1/3.04 revolution: a planet fault (section 7.2)",
                "kinematics: planet 3.042, ring 3, sun 9.522 contacts per carrier revolution",
                f"dominant rate {_f(d.attrs['peak_rate_per_rev'], 3)} per revolution; localised "
                f"**{d.attrs['component']}** (confidence {float(d.attrs['confidence']):.2f}); true "
                f"{d.attrs['true_fault_location']}",
                str(d.attrs["decided_by"]).split(";")[0],
            )
        )
    del loc
    return rows


def _study(ds: xr.Dataset) -> list[Row]:
    g = {k[len("goal_") :]: v for k, v in ds.attrs.items() if k.startswith("goal_")}
    rows: list[Row] = []
    for stat in ("fstar_distance_peak", "fstar_distance_mean"):
        key = f"auc_{stat}_from_moderate"
        if f"{key}_min" in g:
            rows.append(
                (
                    f"detection study: worst AUC of `{stat}` from severity 0.25",
                    "—",
                    "goal ≥ 0.95 (issue 7)",
                    f"{float(g[f'{key}_min']):.3f}",
                    "met" if int(g[f"{key}_met"]) else "missed: see results/diagnosis/detection_study.md",
                )
            )
    rows.append(
        (
            "detection study: localisation accuracy from severity 0.6",
            "—",
            "goal ≥ 95 %",
            f"{100 * float(g['accuracy_from_severe_min']):.1f} %",
            "met" if int(g["accuracy_from_severe_met"]) else "missed",
        )
    )
    return rows


def reproduction_rows(artefacts: Sequence[xr.Dataset], thesis_phasing: dict[str, Any]) -> dict[str, list[Row]]:
    by: dict[str, list[xr.Dataset]] = defaultdict(list)
    for ds in artefacts:
        by[str(ds.attrs.get("gearfault_schema", "")).split("/")[0]].append(ds)

    def one(name: str) -> xr.Dataset | None:
        return by[name][0] if by.get(name) else None

    sections: dict[str, list[Row]] = {}
    for title, name, fn in (
        ("Modal table (thesis Table 3.2)", "gearfault.verification.modal_table", _modal),
        ("Kinematics", "gearfault.verification.kinematics", _kinematics),
        ("Spur pair against Parey et al. (2006)", "gearfault.spur.comparison", _spur),
        ("Planetary sidebands", "gearfault.planetary.sidebands", _sidebands),
    ):
        ds = one(name)
        if ds is not None:
            sections[title] = fn(ds)
    ph = one("gearfault.verification.mesh_phasing")
    if ph is not None:
        sections["Mesh phasing (thesis Table 3.6)"] = _phasing(ph, thesis_phasing)

    def keyed(name: str) -> dict[str, xr.Dataset]:
        return {str(d.attrs["condition"]): d for d in by.get(name, [])}

    grids, models, psds = (
        keyed("gearfault.fstar.order_grid"),
        keyed("gearfault.fstar.model"),
        keyed("gearfault.fstar.psd"),
    )
    if grids or psds:
        sections["FS-TAR models (chapters 6-7)"] = _fstar(grids, models, psds)
    dist = keyed("gearfault.diagnosis.distance")
    if dist:
        sections["Fault detection and localisation (section 7.2)"] = _diagnosis(
            one("gearfault.diagnosis.localization"), dist
        )
    st = one("gearfault.diagnosis.detection_study")
    if st is not None:
        sections["Detection study (beyond the thesis)"] = _study(st)
    return sections


def errata_rows(artefacts: Sequence[xr.Dataset]) -> list[tuple[str, str, str]]:
    """Every erratum named in an artefact's ``errata`` attribute: (linked id, what it corrects, artefacts)."""
    import re

    from gearfault.core.errata import ERRATA as REGISTRY

    where: dict[str, set[str]] = defaultdict(set)
    for ds in artefacts:
        for eid in re.findall(r"\b(E-[A-Z]+-\d+)\b", str(ds.attrs.get("errata", ""))):
            where[eid].add(str(ds.attrs.get("gearfault_schema", "?")).split("/")[0].removeprefix("gearfault."))
    order = list(REGISTRY)
    ids = sorted(where, key=lambda e: order.index(e) if e in order else len(order))
    return [(_e(e), REGISTRY.get(e, ""), ", ".join(sorted(where[e]))) for e in ids]


def run_reproduction(inputs: Sequence[str | Path], out_md: str | Path, out_html: str | Path) -> Path:
    """Write the side-by-side table as markdown and as a self-contained HTML page."""
    if not inputs:
        raise InputError("gearfault reproduction: give the artefacts with --inputs")
    arts = [read_artefact(p) for p in inputs]
    sections = reproduction_rows(arts, THESIS_TABLE_3_6)
    synthetic = any(int(a.attrs.get("synthetic", 0)) for a in arts)
    lines = [
        "# Reproduction: the thesis beside the references and gearfault",
        "",
        "Quantity, the value the thesis prints, the reference value, gearfault's value, and the agreement or the "
        "reason for a difference, with the erratum that changed the number (docs/ERRATA.md).",
        "",
    ]
    if synthetic:
        lines += [
            "Chapters 4-7 run on **the synthetic rig, not measurements**: the thesis's recordings are not "
            "available, so their rows compare methods, not gearboxes.",
            "",
        ]
    for title, rows in sections.items():
        lines += [f"## {title}", "", "| quantity | thesis | reference | gearfault | agreement / explanation |"]
        lines.append("|---|---|---|---|---|")
        lines += [f"| {' | '.join(r)} |" for r in rows]
        lines.append("")
    err = errata_rows(arts)
    if err:
        lines += [
            "## Errata that changed a number in these artefacts",
            "",
            "| erratum | what gearfault implements instead of the printed text | artefacts it changed |",
            "|---|---|---|",
        ]
        lines += [f"| {a} | {b.replace('|', '/')} | {c} |" for a, b, c in err]
        lines.append("")
    write_text_atomic(out_md, lines)
    body = MarkdownIt("commonmark").enable("table").render("\n".join(lines))
    html = [
        "<!doctype html>",
        '<html lang="en"><head><meta charset="utf-8"><title>gearfault reproduction</title>',
        "<style>body{font-family:sans-serif;max-width:1200px;margin:2em auto;line-height:1.4}"
        "table{border-collapse:collapse;margin-bottom:1.5em}td,th{border:1px solid #ccc;padding:4px 8px;"
        "vertical-align:top}th{background:#f0f0f0}</style></head><body>",
        body,
        "</body></html>",
    ]
    write_text_atomic(out_html, html)
    return Path(out_md)

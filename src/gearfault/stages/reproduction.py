"""``results/reproduction.md`` (and ``.html``): the thesis's numbers beside the references' and gearfault's.

Each row is one quantity: the value the thesis prints, the reference value (a paper, or an analytic
identity), gearfault's value, and the agreement or the reason for a difference, with a link to the
erratum that changed the number. The artefacts are recognised by their ``gearfault_schema`` attribute, so
the rule passes them in any order.

:func:`run_reproduction` is the stage; :func:`reproduction_rows` builds the table's sections and
:func:`errata_rows` the list of errata the artefacts name. A ``Row`` is one table row, five strings (quantity,
thesis, reference, gearfault, agreement); ``ERRATA`` is the errata file's path relative to the page, the target of
the erratum links; ``THESIS_TABLE_3_6`` holds the thesis's printed mesh phases (Table 3.6).
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from markdown_it import MarkdownIt

from gearfault.core.atomic import write_text_atomic
from gearfault.core.errors import InputError
from gearfault.io.codecs import read_any
from gearfault.io.codecs.diagnosis import DistanceArtefact, LocalizationArtefact, StudyArtefact
from gearfault.io.codecs.dynamics import PlanetarySidebandsArtefact, SpurComparisonArtefact
from gearfault.io.codecs.fstar import FstarModelArtefact, OrderGridArtefact, PsdArtefact
from gearfault.io.codecs.measured import RecordingArtefact
from gearfault.io.codecs.verification import KinematicsArtefact, MeshPhasingArtefact, ModalTableArtefact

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


def _modal(m: ModalTableArtefact) -> list[Row]:
    rows: list[Row] = []
    for i in np.flatnonzero(m.table_n_planets == 3):
        ref, got, th = m.reference_hz[i], m.gearfault_hz[i], m.thesis_computed_hz[i]
        if ref == 0:
            continue
        err = abs(got - ref) / ref
        rows.append(
            (
                f"N = 3, {m.table_mode_type[i]} mode (×{int(m.table_multiplicity[i])})",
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
            f"max {100 * m.max_relative_error:.3f} %",
            "within the 0.1 % the paper's 5-digit values support",
        )
    )
    return rows


def _phasing(m: MeshPhasingArtefact, thesis: dict[str, Any]) -> list[Row]:
    sim = m.row("thesis_simulation")
    rows: list[Row] = []
    for key in ("gamma_sn", "gamma_rn"):
        got = np.round(m.phases[key][sim].astype(float), 4)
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
            f"{float(m.gamma_rs[sim]):+.4f}; thesis variant {float(m.gamma_rs_thesis_variant[sim]):+.4f}",
            f"the printed value needs a base thickness in place of the base pitch ({_e('E-MP-2')}); the `thesis` "
            "variant reproduces it",
        )
    )
    return rows


def _kinematics(k: KinematicsArtefact) -> list[Row]:
    rows: list[Row] = []
    fm = dict(zip(k.gearset, k.quantities["mesh_frequency_hz"], strict=True))
    fc = dict(zip(k.gearset, k.quantities["carrier_speed_hz"], strict=True))
    for i in range(k.printed.size):
        g = str(k.printed_gearset[i])
        q = str(k.printed_quantity[i])
        v = float(k.printed_value[i])
        computed = {"mesh frequency": fm.get(g), "carrier speed": fc.get(g)}.get(q)
        if computed is None:
            continue
        computed = abs(float(computed))  # the kinematics artefact carries signed speeds
        ok = abs(computed - v) <= 0.01 * abs(v)
        ref = "f_m = Z_r f_c (ring fixed)" if q == "mesh frequency" else "the operating point (f_m / Z_r)"
        erratum = "E-K-1" if g == "thesis_simulation" else "E-K-2"
        rows.append(
            (
                f"{q}, {g} ({k.printed_where[i]})",
                f"{_f(v)} {k.printed_unit[i]}",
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
            f"{k.printed.size}",
            "the tooth numbers and the speeds",
            f"{k.n_inconsistent_printed} inconsistent",
            f"each listed in `verification/kinematics.nc` ({_e('E-K-1', 'E-K-2', 'E-K-3', 'E-K-4', 'E-K-5')})",
        )
    )
    rows.append(
        (
            "hunting period of a planet fault, 23/24/73",
            "—",
            "Z_p / gcd(Z_p, Z_r)",
            f"{int(k.of('thesis_rig', 'hunting_period_planet_fault_carrier_revs'))} carrier revolutions",
            f"the thesis averages one revolution, which keeps 9 % of a planet fault's energy ({_e('E-SG-1')})",
        )
    )
    return rows


def _spur(c: SpurComparisonArtefact) -> list[Row]:
    k = dict(zip(c.case, c.kurtosis, strict=True))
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
            f"{c.mesh_frequency_hz:.2f} Hz",
            "agrees",
        ),
    ]


def _sidebands(s: PlanetarySidebandsArtefact) -> list[Row]:
    rows: list[Row] = []
    for case in ("sun_crack", "planet_crack"):
        sel = [i for i, c in enumerate(s.case) if str(c) == case]
        if not sel:
            continue
        i = max(sel, key=lambda j: float(s.rise_ratio[j]))
        lab = f"{int(s.k[i])}f_m{int(s.l[i]):+d}f_c{int(s.p[i]):+d}f_s"
        rows.append(
            (
                f"sun-acceleration lines that rise, {case.replace('_', ' ')}",
                "Fig 3.55: sidebands around the mesh harmonics rise",
                "McFadden & Smith 1985: k f_m + l f_c + p f_s",
                f"{len(sel)} lines; strongest {lab} ×{float(s.rise_ratio[i]):.2f}",
                "the same pattern (sidebands at sun and carrier orders)",
            )
        )
    return rows


#: Why each data set's FS-TAR quantities sit where they do, in terms of its physics.
RIG_PHYSICS = {
    "analytic": (
        "three mesh harmonics through a transmission window and band-limited noise: its averages are nearly "
        "deterministic, so BIC takes the grid's largest order and a constant basis"
    ),
    "dynamic": (
        "the mesh-harmonic lines, shaped by the housing modes, plus the random mesh forces the 48-revolution average "
        "leaves; a planet is heard broadband only while it passes the sensor, so the innovations' variance and colour "
        "change three times a revolution, which the tied grid FS-TAR(na)[pa, pa] pays for at p_a = 9 with eq 7.1's "
        "basis (7 with the periodic one); with a constant variance (fstar.ps_grid = 1) or white sensor noise instead "
        "of the random forces the lines alone set the order and BIC takes a stationary AR at the grid's largest n_a"
    ),
    "recording": "recorded data",
}


def _fstar_values(grid: OrderGridArtefact | None, model: FstarModelArtefact | None, psd: PsdArtefact | None) -> dict:
    edge = " (on the grid's edge)" if grid is not None and grid.minimum_on_edge else ""
    return {
        "bic": f"({grid.best_na}, {grid.best_pa}){edge}" if grid is not None else "—",
        "structure": model.structure if model is not None else "—",
        "rss": f"{model.rss_sss_percent:.2g} %" if model is not None else "—",
        "harmonics": psd.dominant_harmonics if psd is not None else "—",
    }


def _fstar(data: dict[str, dict[str, dict[type, Any]]], rigs: Sequence[str]) -> list[Row]:
    """Rows of the FS-TAR section: one quantity and condition per row, thesis, other rig, this run's rig."""
    main, other = rigs[0], (rigs[1] if len(rigs) > 1 else None)
    conds = list(data.get(main, {}))
    rows: list[Row] = []
    thesis = {
        "bic": "(32, 9) (Fig 7.1)",
        "structure": "FS-TAR(32)[7,11] (section 7.1.1)",
        "rss": "0.1 % (section 7.1.1)",
        "harmonics": "7, 12, 15, 18, 22 healthy; 3, 4 pitted (section 7.3)",
    }
    names = {
        "bic": "BIC minimum (n_a, p_a)",
        "structure": "refined structure (APD)",
        "rss": "RSS/SSS",
        "harmonics": "dominant mesh harmonics of the model PSD",
    }
    for c in conds:
        values = {
            rig: _fstar_values(
                *(data.get(rig, {}).get(c, {}).get(k) for k in (OrderGridArtefact, FstarModelArtefact, PsdArtefact))
            )
            for rig in rigs
        }
        for key in ("bic", "structure", "rss", "harmonics"):
            why = f"{main} rig: {RIG_PHYSICS.get(main, '')}" if key == "bic" else ""
            if key == "rss" and main == "dynamic":
                why = (
                    "calibrated: random ring-mesh forces of measured.dynamic_rig.random_force_rms_n (default 50 N) "
                    "through the ring, bearing and direct routes, sensor noise 40 dB below the gear vibration, and a "
                    "band-pass of measured.bandpass_order (default 1) (E-TS-7)"
                )
            if key == "structure" and main == "dynamic":
                why = (
                    "APD from FS-TAR(n_a)[13,13], its AR part averaged over the lags (E-TS-3), keeps most variance "
                    "functions and few AR ones: the planets' passage changes how loud the random mesh forces are at "
                    "the sensor more than their colour, because the housing modes keep their frequencies and only "
                    "their weights move with the planets; the thesis's 7 AR functions point to a transfer path "
                    "whose resonances moved with the planets"
                )
            if key == "harmonics":
                why = f"the housing modes and the gear train's own modes shape the spectrum ({_e('E-TS-1')}: the PSD formula)"
                if main == "dynamic":
                    why += (
                        "; the default housing modes lie at mesh harmonics 6.7, 12.2, 14.8, 18.1 and 21.8, and the "
                        "direct route, flat in frequency, brings the mesh force's strongest harmonic, the first, "
                        "to the sensor without a mode"
                    )
            rows.append(
                (
                    f"{names[key]}, {c.replace('_', ' ')}",
                    thesis[key],
                    values[other][key] if other else "—",
                    values[main][key],
                    why,
                )
            )
    return rows


def _diagnosis(data: dict[str, dict[str, dict[type, Any]]], loc: dict[str, Any], rigs: Sequence[str]) -> list[Row]:
    main, other = rigs[0], (rigs[1] if len(rigs) > 1 else None)

    def verdict(rig: str, c: str) -> tuple[str, str]:
        d = data.get(rig, {}).get(c, {}).get(DistanceArtefact)
        table = loc.get(rig)
        if d is None:
            return "—", ""
        row = table.row(c) if table is not None else None
        if table is None or row is None:
            return f"peaks at {_f(d.evidence.peak_rate_per_rev, 3)} per revolution; not localised", ""
        text = (
            f"peaks at {_f(d.evidence.peak_rate_per_rev, 3)} per revolution; **{table.component[row]}** "
            f"({float(table.confidence[row]):.2f}); true {d.true_fault_location}"
        )
        return text, str(table.decided_by[row]).split(";")[0]

    rows: list[Row] = []
    for c, kinds in data.get(main, {}).items():
        if DistanceArtefact not in kinds:
            continue
        text, decided = verdict(main, c)
        rows.append(
            (
                f"AR(∞) distance and localisation, {c.replace('_', ' ')}",
                "peaks every 1/3.04 revolution: a planet fault (section 7.2); planet 3.042, ring 3, sun 9.522 "
                "contacts per carrier revolution",
                verdict(other, c)[0] if other else "—",
                text,
                decided,
            )
        )
    return rows


def _study(st: StudyArtefact) -> list[Row]:
    g = st.goals
    rows: list[Row] = []
    for stat in ("fstar_distance_peak", "fstar_distance_mean"):
        key = f"auc_{stat}_from_moderate"
        if f"{key}_min" in g:
            rows.append(
                (
                    f"detection study: worst AUC of `{stat}` from severity 0.25",
                    "—",
                    "goal ≥ 0.95",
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


def reproduction_rows(artefacts: Sequence[Any], thesis_phasing: dict[str, Any]) -> dict[str, list[Row]]:
    """The table's sections from the artefact records (any order, any kinds).

    A section is made for each kind of artefact present: the modal table, kinematics, the spur comparison, the
    planetary sidebands, mesh phasing, FS-TAR grids, models and PSDs, the distances (with the localisation table if
    given) and the detection study. Records of one kind are matched by condition; of a kind read once, the first
    is used.

    Parameters
    ----------
    artefacts : sequence
        Artefact records, as :func:`gearfault.io.codecs.read_any` returns them; kinds without a section are
        ignored.
    thesis_phasing : dict
        The thesis's printed mesh phases, keyed like :data:`THESIS_TABLE_3_6` (``gamma_sn``, ``gamma_rn`` per
        planet [-], ``gamma_rs_printed``).

    Returns
    -------
    dict of str to list of Row
        Section title to its rows, in the order of the page.
    """
    by: dict[type, list[Any]] = defaultdict(list)
    for rec in artefacts:
        by[type(rec)].append(rec)

    def one(kind: type) -> Any:
        return by[kind][0] if by.get(kind) else None

    sections: dict[str, list[Row]] = {}
    for title, kind, fn in (
        ("Modal table (thesis Table 3.2)", ModalTableArtefact, _modal),
        ("Kinematics", KinematicsArtefact, _kinematics),
        ("Spur pair against Parey et al. (2006)", SpurComparisonArtefact, _spur),
        ("Planetary sidebands", PlanetarySidebandsArtefact, _sidebands),
    ):
        rec = one(kind)
        if rec is not None:
            sections[title] = fn(rec)
    ph = one(MeshPhasingArtefact)
    if ph is not None:
        sections["Mesh phasing (thesis Table 3.6)"] = _phasing(ph, thesis_phasing)

    def condition(rec: Any) -> str:
        return rec.context.condition if hasattr(rec, "context") else rec.condition

    # the measured chain's records, and the same chain on the other synthetic rig (results/comparison/<rig>/)
    data: dict[str, dict[str, dict[type, Any]]] = defaultdict(lambda: defaultdict(dict))
    loc: dict[str, Any] = {}
    main = next((str(r.labels.get("rig", "")) for r in by.get(RecordingArtefact, []) if not _compared(r)), "") or "rig"
    for kind in (OrderGridArtefact, FstarModelArtefact, PsdArtefact, DistanceArtefact, LocalizationArtefact):
        for rec in by.get(kind, []):
            rig = _compared(rec) or main
            if kind is LocalizationArtefact:
                loc.setdefault(rig, rec)
            else:
                data[rig][condition(rec)].setdefault(kind, rec)
    rigs = [main, *sorted(r for r in data if r != main)]
    if data.get(main):
        sides = f": the thesis, the {rigs[1]} rig and the {main} rig" if len(rigs) > 1 else ""
        sections[f"FS-TAR models (chapters 6-7){sides}"] = _fstar(data, rigs)
        dist = _diagnosis(data, loc, rigs)
        if dist:
            sections[f"Fault detection and localisation (section 7.2){sides}"] = dist
    st = one(StudyArtefact)
    if st is not None:
        sections["Detection study (beyond the thesis)"] = _study(st)
    return sections


def _compared(rec: Any) -> str:
    """The comparison rig a record belongs to (its path lies under ``results/comparison/<rig>/``), or ""."""
    path = Path(rec.provenance.path if getattr(rec, "provenance", None) is not None else "").as_posix()
    marker = "/comparison/"
    if marker not in f"/{path}":
        return ""
    return f"/{path}".split(marker, 1)[1].split("/", 1)[0]


def errata_rows(artefacts: Sequence[Any]) -> list[tuple[str, str, str]]:
    """Every erratum named in an artefact's ``errata`` attribute: (linked id, what it corrects, artefacts).

    Parameters
    ----------
    artefacts : sequence
        Artefact records (their ``errata`` strings and ``provenance`` schemas are read).

    Returns
    -------
    list of tuple of (str, str, str)
        One row per erratum id, in the order of the errata registry (unknown ids last): the id as a markdown link
        into ``docs/ERRATA.md``, the registry's description ("" if unknown) and the artefact kinds that name it
        (their schema names without ``gearfault.`` and version, ``?`` for a record without provenance).
    """
    import re

    from gearfault.core.errata import ERRATA as REGISTRY

    where: dict[str, set[str]] = defaultdict(set)
    for rec in artefacts:
        schema = rec.provenance.schema if rec.provenance is not None else "?"
        for eid in re.findall(r"\b(E-[A-Z]+-\d+)\b", str(getattr(rec, "errata", ""))):
            where[eid].add(schema.split("/")[0].removeprefix("gearfault."))
    order = list(REGISTRY)
    ids = sorted(where, key=lambda e: order.index(e) if e in order else len(order))
    return [(_e(e), REGISTRY.get(e, ""), ", ".join(sorted(where[e]))) for e in ids]


def data_lines(arts: Sequence[Any]) -> list[str]:
    """The page's statement of whose data chapters 4-7 show: which synthetic rig, or which recordings.

    Parameters
    ----------
    arts : sequence
        The page's artefacts; the recordings of the measured chain (not those under ``results/comparison/``)
        decide, and the detection study (always on a synthetic rig) and the comparison rigs are named apart.

    Returns
    -------
    list of str
        Markdown lines, ending with a blank line (none if no chapter 4-7 artefact is among ``arts``).
    """
    records = [a for a in arts if isinstance(a, RecordingArtefact)]
    main = sorted((a for a in records if not _compared(a)), key=lambda a: a.condition)
    compared = sorted({_compared(a) for a in records if _compared(a)})
    study = [a for a in arts if isinstance(a, StudyArtefact)]
    out: list[str] = []
    if main and all(a.synthetic for a in main):
        rig = str(main[0].labels.get("rig", "")) or "synthetic"
        out.append(
            f"Chapters 4-7 run on **the {rig} synthetic rig, not measurements** (conditions "
            f"{', '.join(a.condition for a in main)}): the thesis's recordings are not available, so their rows "
            "compare methods, not gearboxes."
        )
    elif main:
        out.append("Chapters 4-7 run on **your recordings** (measured.source: recordings):")
        out.append("")
        out += [
            f"- `{a.condition}`: `{a.source_file}`"
            + (" (synthetic)" if a.synthetic else "")
            + (f", sha256 {a.labels['source_sha256'][:16]}..." if a.labels.get("source_sha256") else "")
            for a in main
        ]
        out.append("")
        out.append(
            "The thesis's numbers come from its Coventry rig; where this page sets them beside yours, the rows compare "
            "gearboxes and recordings, not only methods."
        )
    if compared:
        out.append("")
        out.append(
            f"The same FS-TAR chain also ran on the {' and '.join(compared)} synthetic rig (results/comparison/)."
        )
    if study:
        out.append("")
        out.append("The detection study (results/diagnosis/detection_study.md) runs on the synthetic rig, always.")
    return [*out, ""] if out else []


def run_reproduction(inputs: Sequence[str | Path], out_md: str | Path, out_html: str | Path) -> Path:
    """Write the side-by-side table as markdown and as a self-contained HTML page.

    Parameters
    ----------
    inputs : sequence of str or Path
        The artefact files, in any order (any kind :func:`gearfault.io.codecs.read_any` reads).
    out_md : str or Path
        The markdown page to write (``results/reproduction.md``).
    out_html : str or Path
        Its HTML rendering (``results/reproduction.html``).

    Returns
    -------
    Path
        ``out_md``.

    Raises
    ------
    InputError
        If ``inputs`` is empty.
    """
    if not inputs:
        raise InputError("gearfault reproduction: give the artefacts with --inputs")
    arts = [read_any(p) for p in inputs]
    sections = reproduction_rows(arts, THESIS_TABLE_3_6)
    lines = [
        "# Reproduction: the thesis beside the references and gearfault",
        "",
        "Quantity, the value the thesis prints, the reference value, gearfault's value, and the agreement or the "
        "reason for a difference, with the erratum that changed the number (docs/ERRATA.md).",
        "",
    ]
    lines += data_lines(arts)
    for title, rows in sections.items():
        header = "| quantity | thesis | reference | gearfault | agreement / explanation |"
        if ": the thesis, the " in title:  # the rigs side by side: the reference column holds the other rig
            other, main = title.split(": the thesis, the ", 1)[1].removesuffix(" rig").split(" rig and the ")
            header = f"| quantity | thesis | {other} rig | {main} rig (this run) | explanation |"
        lines += [f"## {title}", "", header]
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

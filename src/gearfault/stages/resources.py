"""What each rule of a run cost: Snakemake's per-job benchmark files gathered into one table.

Every rule writes ``results/benchmarks/{rule}/{its log path}.tsv`` (Snakemake's ``benchmark:`` directive: wall
seconds, peak resident memory, CPU seconds). :func:`job_resources` reads them all and :func:`job_resources_markdown`
gives one row per rule: jobs, total and largest wall time, largest peak memory, against a per-job memory budget.
The table is not an artefact of the DAG (timings differ from run to run, the artefacts do not): ``make reproduce``
writes it to ``results/job_resources.md`` after the run.
"""

from __future__ import annotations

import csv
import logging
from dataclasses import dataclass
from pathlib import Path

from gearfault.core.atomic import write_text_atomic
from gearfault.core.errors import InputError

log = logging.getLogger(__name__)

#: The per-job peak memory the workflow aims at [MiB]
MEMORY_BUDGET_MIB = 1024.0


@dataclass(frozen=True)
class RuleResources:
    """The jobs of one rule in one run.

    Attributes
    ----------
    rule : str
        The rule's name (the first folder under the benchmarks folder).
    jobs : int
        Benchmark files read.
    total_s : float
        Wall time of all its jobs [s].
    max_s : float
        Wall time of its slowest job [s].
    max_rss_mib : float
        Largest peak resident memory of a job [MiB].
    cpu_s : float
        CPU time of all its jobs [s].
    slowest : str
        The slowest job's benchmark file, relative to the rule's folder.
    """

    rule: str
    jobs: int
    total_s: float
    max_s: float
    max_rss_mib: float
    cpu_s: float
    slowest: str


def _number(row: dict[str, str], key: str, path: Path) -> float:
    value = row.get(key, "")
    try:
        return float(value) if value not in ("", "NA", "-") else 0.0
    except ValueError:
        raise InputError(
            f"{path}: column {key!r} holds {value!r}, not a number (a Snakemake benchmark file?)"
        ) from None


def job_resources(bench_dir: str | Path) -> list[RuleResources]:
    """One :class:`RuleResources` per rule folder under ``bench_dir``, slowest rule first.

    Parameters
    ----------
    bench_dir : path
        The benchmarks folder (``results/benchmarks``).

    Returns
    -------
    list of RuleResources
        By total wall time, largest first.

    Raises
    ------
    InputError
        If the folder does not exist or holds no benchmark file, or a file lacks the columns ``s`` and
        ``max_rss`` (naming it).
    """
    root = Path(bench_dir)
    files = sorted(root.rglob("*.tsv")) if root.is_dir() else []
    if not files:
        raise InputError(
            f"{root}: no Snakemake benchmark files (*.tsv) here; run the workflow first (make reproduce), whose "
            "rules write them under results/benchmarks/"
        )
    per_rule: dict[str, list[tuple[float, float, float, str]]] = {}
    for f in files:
        with f.open(newline="") as fh:
            rows = list(csv.DictReader(fh, delimiter="\t"))
        if not rows or "s" not in rows[0] or "max_rss" not in rows[0]:
            raise InputError(f"{f}: not a Snakemake benchmark file (needs the columns 's' and 'max_rss')")
        rule = f.relative_to(root).parts[0]
        for row in rows:
            per_rule.setdefault(rule, []).append(
                (
                    _number(row, "s", f),
                    _number(row, "max_rss", f),
                    _number(row, "cpu_time", f),
                    f.relative_to(root / rule).as_posix(),
                )
            )
    out = []
    for rule, jobs in per_rule.items():
        slow = max(jobs, key=lambda j: j[0])
        out.append(
            RuleResources(
                rule=rule,
                jobs=len(jobs),
                total_s=sum(j[0] for j in jobs),
                max_s=slow[0],
                max_rss_mib=max(j[1] for j in jobs),
                cpu_s=sum(j[2] for j in jobs),
                slowest=slow[3],
            )
        )
    return sorted(out, key=lambda r: r.total_s, reverse=True)


def job_resources_markdown(
    bench_dir: str | Path, out: str | Path | None = None, *, budget_mib: float = MEMORY_BUDGET_MIB
) -> str:
    """The per-rule table of :func:`job_resources` as markdown, written to ``out`` if given.

    Parameters
    ----------
    bench_dir : path
        The benchmarks folder.
    out : path, optional
        Where to write the markdown (atomically).
    budget_mib : float
        Peak memory per job that the table marks as over budget [MiB].

    Returns
    -------
    str
        The markdown.

    Raises
    ------
    InputError
        As :func:`job_resources`.
    """
    rules = job_resources(bench_dir)
    wall = sum(r.total_s for r in rules)
    over = [r for r in rules if r.max_rss_mib > budget_mib]
    lines = [
        "# Time and memory per rule",
        "",
        f"From the {sum(r.jobs for r in rules)} Snakemake benchmark files under `{bench_dir}` (one per job). The "
        f"jobs' wall times add up to {wall:.0f} s (the run took less: jobs run side by side). Peak memory is each "
        f"job's resident set; the budget per job is {budget_mib:.0f} MiB"
        + (
            f", which {len(over)} rule(s) exceed: {', '.join(r.rule for r in over)}."
            if over
            else ", which every job keeps."
        ),
        "",
        "| rule | jobs | total wall | slowest job | its wall | peak memory | CPU |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in rules:
        mem = f"{r.max_rss_mib:.0f} MiB" + (" (over budget)" if r.max_rss_mib > budget_mib else "")
        lines.append(
            f"| `{r.rule}` | {r.jobs} | {r.total_s:.1f} s | `{r.slowest}` | {r.max_s:.1f} s | {mem} | {r.cpu_s:.1f} s |"
        )
    text = "\n".join([*lines, ""])
    if out is not None:
        write_text_atomic(out, lines)
        log.info("wrote %s (%d rules)", out, len(rules))
    return text

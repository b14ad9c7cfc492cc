"""Benchmark summary and regression gate over pytest-benchmark JSON.

A baseline is the per-benchmark median over several runs (three or more: one run's medians move 20–40 %
on this machine between runs).

    python benchmarks/gate.py results/bench/latest.json --baseline benchmarks/baseline.json \
        --summary results/bench/summary.md            # exit 1 if a median regressed past the tolerance
    python benchmarks/gate.py run1.json run2.json run3.json --write-baseline benchmarks/baseline.json
    python benchmarks/gate.py run1.json run2.json --baseline benchmarks/baseline.json \
        --write-baseline benchmarks/baseline.json --only-new      # add new benchmarks, keep the others' medians
                                                                  # (scaled to the baseline machine's calibration)

The gate compares **medians** (robust to the one slow round a 2-core machine throws in) with a relative
tolerance, 30 % by default: µs-scale benchmarks move 20–30 % from run to run here, so a tighter gate would
fail on noise. A benchmark missing from the baseline is reported as new, not failed; one missing from the
run is reported as missing. The in-run ratios the benchmarks store in ``extra_info`` (naive over fast,
QR over normal equations, ...) go into the summary beside the medians.

Across machines the gate compares **calibration-normalised** medians: every run also times two fixed kernels
(benchmarks/test_bench_calibration.py: a GEMM and a pure-Python loop), and each median is divided by the
geometric mean of theirs before it is set against the baseline's, normalised the same way. A CPU that is
uniformly slower moves the kernels as much as the benchmarks, and the gate judges the code, not the machine.
Without the kernels in both runs the raw medians are compared (and the summary says so).

On a virtual machine the hypervisor may give this guest's CPU to others ("steal"): each benchmark records the
fraction of CPU time stolen while it ran (benchmarks/conftest.py, from /proc/stat). The summary shows it, a
regression measured under more than 5 % steal says so (the code may not be slower: rerun on a quiet host), and
a baseline records the largest steal of the runs it was written from.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
from dataclasses import dataclass
from pathlib import Path

DEFAULT_TOLERANCE = 0.30
#: The calibration kernels' benchmark names (benchmarks/test_bench_calibration.py)
CALIBRATION = ("test_calibration_gemm", "test_calibration_python_loop")
#: CPU steal above which a median is not comparable to one measured on a quiet host
STEAL_WARN = 0.05


@dataclass(frozen=True)
class Row:
    name: str
    median_s: float
    baseline_s: float | None
    status: str  # "ok", "regressed", "faster", "new", "missing"

    @property
    def ratio(self) -> float | None:
        return None if self.baseline_s in (None, 0) else self.median_s / self.baseline_s


def load_medians(path: str | Path) -> tuple[dict[str, float], dict[str, dict], dict]:
    """(name -> median seconds, name -> extra_info, machine_info) of a pytest-benchmark JSON file."""
    data = json.loads(Path(path).read_text())
    med, extra = {}, {}
    for b in data.get("benchmarks", []):
        med[b["fullname"].split("::", 1)[-1]] = float(b["stats"]["median"])
        extra[b["fullname"].split("::", 1)[-1]] = b.get("extra_info", {})
    return med, extra, data.get("machine_info", {})


def machine_unit(medians: dict[str, float]) -> float | None:
    """The geometric mean of the calibration kernels' medians [s], or None unless both were run."""
    if not all(k in medians and medians[k] > 0 for k in CALIBRATION):
        return None
    return statistics.geometric_mean(medians[k] for k in CALIBRATION)


def compare(latest: dict[str, float], baseline: dict[str, float], tolerance: float = DEFAULT_TOLERANCE) -> list[Row]:
    """One row per benchmark of either run; normalised by the calibration kernels when both runs have them.

    A row's ``baseline_s`` is then the baseline's median scaled to this machine (baseline median times this run's
    calibration unit over the baseline's), so its ratio is the calibration-normalised ratio; the kernels
    themselves are listed with status "calibration" and never fail.
    """
    if not 0 < tolerance < 10:
        raise ValueError(f"tolerance = {tolerance}: give a fraction such as 0.3")
    unit_now, unit_base = machine_unit(latest), machine_unit(baseline)
    scale = unit_now / unit_base if unit_now is not None and unit_base is not None else 1.0
    rows = []
    for name in sorted(set(latest) | set(baseline)):
        if name in CALIBRATION:
            base = baseline.get(name)
            rows.append(Row(name, latest.get(name, float("nan")), base, "calibration"))
            continue
        if name not in latest:
            rows.append(Row(name, float("nan"), baseline[name] * scale, "missing"))
            continue
        base = baseline.get(name)
        if base is None:
            rows.append(Row(name, latest[name], None, "new"))
            continue
        r = latest[name] / (base * scale)
        status = "regressed" if r > 1 + tolerance else ("faster" if r < 1 / (1 + tolerance) else "ok")
        rows.append(Row(name, latest[name], base * scale, status))
    return rows


def _fmt(s: float | None) -> str:
    if s is None or s != s:
        return "—"
    for unit, f in (("s", 1.0), ("ms", 1e-3), ("µs", 1e-6)):
        if s >= f:
            return f"{s / f:.3g} {unit}"
    return f"{s / 1e-9:.3g} ns"


def summary_markdown(
    rows: list[Row], extra: dict[str, dict], machine: dict, tolerance: float, scale: float | None = None
) -> list[str]:
    norm = (
        f"Medians are compared **calibration-normalised**: this machine ran the calibration kernels {scale:.3g}x "
        "as long as the baseline's, and the baseline medians below are scaled by that factor."
        if scale is not None
        else "The calibration kernels are missing from this run or the baseline: raw medians are compared."
    )
    lines = [
        "# Benchmarks",
        "",
        f"Machine: {machine.get('node', '?')}, {machine.get('machine', '?')}, "
        f"{machine.get('cpu', {}).get('brand_raw', machine.get('processor', '?'))}, "
        f"Python {machine.get('python_version', '?')}. Gate: median within +{100 * tolerance:.0f} % of "
        "`benchmarks/baseline.json`.",
        "",
        norm,
        "",
    ]
    run_steal = machine.get("cpu_steal_fraction")
    if isinstance(run_steal, int | float):
        lines += [
            f"CPU steal during the run: {100 * run_steal:.1f} % of CPU time"
            + (
                f" (above {100 * STEAL_WARN:.0f} %: the hypervisor ran other guests on these CPUs, so medians are "
                "not comparable to a quiet host's; rerun before reading a regression into them)."
                if run_steal > STEAL_WARN
                else "."
            ),
            "",
        ]
    head = "baseline median (scaled)" if scale is not None else "baseline median"
    lines += [f"| benchmark | median | {head} | ratio | status | CPU steal |", "|---|---|---|---|---|---|"]
    for r in rows:
        ratio = "—" if r.ratio is None or r.ratio != r.ratio else f"{r.ratio:.2f}"
        st = extra.get(r.name, {}).get("cpu_steal_fraction")
        steal = f"{100 * st:.0f} %" if isinstance(st, int | float) else "—"
        lines.append(f"| `{r.name}` | {_fmt(r.median_s)} | {_fmt(r.baseline_s)} | {ratio} | {r.status} | {steal} |")
    goals = goal_rows(rows, extra)
    if goals:
        lines += [
            "",
            "## Goals",
            "",
            "A benchmark's `goal_<quantity>` in extra_info sets an upper limit on its median (`goal_s`) or on the value "
            "it stores under that quantity's name (`goal_us_per_step` on `us_per_step`); `goal_min_<quantity>` sets a "
            "lower one (`goal_min_ratio_to_genalpha` on `ratio_to_genalpha`).",
            "",
            "| benchmark | measured | goal | met |",
            "|---|---|---|---|",
        ]
        lines += [f"| `{n}` | {m} | {g} | {ok} |" for n, m, g, ok in goals]
    ratios = [
        (name, k, v)
        for name, info in sorted(extra.items())
        for k, v in sorted(info.items())
        if isinstance(v, int | float) and ("_over_" in k or k.startswith("ratio_") or k.endswith("_ratio"))
    ]
    if ratios:
        lines += ["", "## Ratios against a baseline measured in the same run", "", "| benchmark | ratio | value |"]
        lines.append("|---|---|---|")
        lines += [f"| `{n}` | {k} | {v:.3g} |" for n, k, v in ratios]
    return [*lines, ""]


def goal_rows(rows: list[Row], extra: dict[str, dict]) -> list[tuple[str, str, str, str]]:
    """(benchmark, measured, goal, "met"/"missed") for every ``goal_*`` a benchmark stored in its extra_info: an
    upper limit, or with ``goal_min_`` a lower one; the goal is shown with its comparison ("≤ 500 ms")."""
    medians = {r.name: r.median_s for r in rows}
    out = []
    for name, info in sorted(extra.items()):
        for key, limit in sorted(info.items()):
            if not key.startswith("goal_") or not isinstance(limit, int | float):
                continue
            quantity = key[len("goal_") :]
            at_least = quantity.startswith("min_")
            quantity = quantity[len("min_") :] if at_least else quantity
            if quantity == "s":
                value, shown, goal = medians.get(name), _fmt(medians.get(name)), _fmt(float(limit))
            else:
                value = info.get(quantity)
                value = float(value) if isinstance(value, int | float) else None
                shown, goal = (f"{value:.3g}" if value is not None else "—"), f"{limit:.3g} ({quantity})"
            ok = None if value is None else (value >= limit if at_least else value <= limit)
            met = "—" if ok is None else ("met" if ok else "**missed**")
            out.append((name, shown, f"{'≥' if at_least else '≤'} {goal}", met))
    return out


def _rerun(rows: list[Row], latest_path: Path) -> dict[str, float]:
    """Medians of a second pytest-benchmark run of the given benchmarks (their node ids from the JSON)."""
    import subprocess
    import tempfile

    data = json.loads(latest_path.read_text())
    ids = [b["fullname"] for b in data["benchmarks"] if b["fullname"].split("::", 1)[-1] in {r.name for r in rows}]
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "rerun.json"
        cmd = [
            sys.executable,
            "-m",
            "pytest",
            *ids,
            "-q",
            "-p",
            "no:cacheprovider",
            "--benchmark-enable",
            f"--benchmark-json={out}",
        ]
        # a pytest-xdist worker's variables would make pytest-benchmark in the child think it runs under xdist,
        # and it then times nothing
        env = {k: v for k, v in os.environ.items() if not k.startswith("PYTEST_XDIST")}
        subprocess.run(
            cmd, cwd=Path(__file__).resolve().parents[1], capture_output=True, text=True, check=False, env=env
        )
        return load_medians(out)[0] if out.exists() else {}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("latest", nargs="+", help="pytest-benchmark JSON of this run (several with --write-baseline)")
    p.add_argument("--baseline", help="committed baseline (name -> median seconds)")
    p.add_argument("--summary", help="write the markdown summary here")
    p.add_argument("--tolerance", type=float, default=DEFAULT_TOLERANCE)
    p.add_argument("--write-baseline", help="write this run's medians as a new baseline and stop")
    p.add_argument(
        "--only-new",
        action="store_true",
        help="with --write-baseline and --baseline: add only the benchmarks the baseline lacks, keep its medians",
    )
    p.add_argument(
        "--confirm",
        action="store_true",
        help="rerun the benchmarks that regressed once (pytest, same machine) and fail only if they regress again",
    )
    a = p.parse_args(argv)
    runs = [load_medians(p) for p in a.latest]
    for path, (med, _e, _m) in zip(a.latest, runs, strict=True):
        if not med:
            print(f"gate: {path} holds no benchmarks (was --benchmark-enable given?)", file=sys.stderr)
            return 2
    if a.only_new and not (a.write_baseline and a.baseline):
        print("gate: --only-new needs --write-baseline and --baseline", file=sys.stderr)
        return 2
    if a.write_baseline:
        names = sorted(set().union(*(r[0] for r in runs)))
        medians = {n: statistics.median(r[0][n] for r in runs if n in r[0]) for n in names}
        if a.only_new:
            kept = json.loads(Path(a.baseline).read_text())
            added = sorted(set(medians) - set(kept["medians_s"]))
            # in the baseline machine's units: a median measured on a machine whose calibration kernels ran k
            # times as long is stored divided by k, so the baseline stays one machine's
            u_now, u_base = machine_unit(medians), machine_unit(kept["medians_s"])
            to_base = u_base / u_now if u_now is not None and u_base is not None else 1.0
            kept["medians_s"].update({n: medians[n] * to_base for n in added})
            for n in added:
                st = [r[1][n]["cpu_steal_fraction"] for r in runs if "cpu_steal_fraction" in r[1].get(n, {})]
                steal = f", CPU steal up to {100 * max(st):.0f} %" if st else ", CPU steal not recorded"
                scaled = f", scaled by {to_base:.3g} to the baseline machine's calibration" if to_base != 1.0 else ""
                kept.setdefault("added", {})[n] = f"median of {len(runs)} runs{steal}{scaled}"
            Path(a.write_baseline).write_text(json.dumps(kept, indent=1, sort_keys=True) + "\n")
            print(f"gate: added {len(added)} benchmarks to {a.write_baseline}: {', '.join(added) or 'none'}")
            return 0
        steals = [r[2]["cpu_steal_fraction"] for r in runs if isinstance(r[2].get("cpu_steal_fraction"), int | float)]
        out = {"machine": runs[0][2].get("node", "?"), "runs": len(runs), "medians_s": medians}
        if steals:
            out["cpu_steal_max"] = max(steals)
            if max(steals) > STEAL_WARN:
                print(
                    f"gate: warning: up to {100 * max(steals):.0f} % CPU steal in these runs; the baseline is slow "
                    "by about that much (write it on a quiet host)",
                    file=sys.stderr,
                )
        Path(a.write_baseline).write_text(json.dumps(out, indent=1, sort_keys=True) + "\n")
        print(f"gate: wrote {len(medians)} medians (median of {len(runs)} runs) to {a.write_baseline}")
        return 0
    if len(runs) > 1:
        print("gate: compare one run at a time (several files only with --write-baseline)", file=sys.stderr)
        return 2
    latest, extra, machine = runs[0]
    baseline = json.loads(Path(a.baseline).read_text())["medians_s"] if a.baseline else {}
    rows = compare(latest, baseline, a.tolerance)
    if a.confirm and any(r.status == "regressed" for r in rows):
        again = _rerun([r for r in rows if r.status == "regressed"], Path(a.latest[0]))
        for name, med in again.items():
            print(f"gate: {name} rerun: median {_fmt(med)} (first run {_fmt(latest[name])})")
            latest[name] = min(latest[name], med)  # a regression must reproduce
        rows = compare(latest, baseline, a.tolerance)
    if a.summary:
        u_now, u_base = machine_unit(latest), machine_unit(baseline)
        scale = u_now / u_base if u_now is not None and u_base is not None else None
        Path(a.summary).parent.mkdir(parents=True, exist_ok=True)
        Path(a.summary).write_text("\n".join(summary_markdown(rows, extra, machine, a.tolerance, scale)))
    bad = [r for r in rows if r.status == "regressed"]
    for r in bad:
        st = extra.get(r.name, {}).get("cpu_steal_fraction")
        why = (
            f"; {100 * st:.0f} % of CPU time was stolen by the hypervisor meanwhile: rerun on a quiet host"
            if isinstance(st, int | float) and st > STEAL_WARN
            else ""
        )
        print(
            f"gate: {r.name} regressed: median {_fmt(r.median_s)} is {r.ratio:.2f}x the baseline "
            f"{_fmt(r.baseline_s)} (tolerance +{100 * a.tolerance:.0f} %){why}",
            file=sys.stderr,
        )
    print(f"gate: {len(rows)} benchmarks, {len(bad)} regressed" + (f"; summary in {a.summary}" if a.summary else ""))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())

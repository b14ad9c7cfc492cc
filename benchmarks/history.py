"""Benchmark history across commits and machines, and a trend figure per benchmark.

    python benchmarks/history.py append results/bench/latest.json --dir results/bench/history
    python benchmarks/history.py trend --dir results/bench/history --out results/bench/trend

``append`` adds one JSON line per run to ``<dir>/<machine>.jsonl``: the commit (with ``-dirty`` for a modified
tree), the date, the machine (CPU model, BLAS kernel, cores, node), every median [s], the calibration unit (the
geometric mean of the calibration kernels' medians, benchmarks/gate.py) and each median over that unit. The
machine key is the CPU model and the BLAS kernel, so runs on two CPUs are two files, and the normalised medians of
both sit on one scale.

``trend`` draws, per benchmark, the normalised median against the run (in commit order, one line per machine),
into ``<out>/<benchmark>.png``.

The history lives under results/, which a fresh clone does not have. To keep it between clones, point
``make bench`` at a folder outside the clone: ``make bench BENCH_HISTORY=~/.local/share/gearfault/bench-history``
(or commit the folder's files to a branch of their own).
"""

from __future__ import annotations

import argparse
import datetime
import json
import re
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import gate

REPO = Path(__file__).resolve().parents[1]


def commit() -> str:
    """The source tree's commit, with ``-dirty`` when it has uncommitted changes, or "unknown"."""
    try:
        head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=REPO, capture_output=True, text=True, check=True)
        dirty = subprocess.run(
            ["git", "status", "--porcelain", "--untracked-files=no"],
            cwd=REPO,
            capture_output=True,
            text=True,
            check=True,
        )
    except (OSError, subprocess.CalledProcessError):
        return "unknown"
    return head.stdout.strip()[:12] + ("-dirty" if dirty.stdout.strip() else "")


def blas_kernel() -> str:
    """The BLAS library and the kernel it runs on this CPU (threadpoolctl), e.g. "openblas SkylakeX"."""
    try:
        import numpy  # noqa: F401  (loads the BLAS threadpoolctl reports)
        from threadpoolctl import threadpool_info
    except ImportError:
        return "unknown"
    for p in threadpool_info():
        if p.get("user_api") == "blas":
            return f"{p.get('internal_api', '?')} {p.get('architecture', '?')}"
    return "unknown"


def machine_key(machine: dict) -> str:
    """A file name for the machine: CPU model and BLAS kernel, lower case, words joined by '-'."""
    text = f"{machine.get('cpu', '?')} {machine.get('blas', '?')}"
    return re.sub(r"[^a-z0-9]+", "-", text.lower()).strip("-") or "unknown"


def record(latest: Path) -> dict:
    """The history line of one pytest-benchmark JSON run."""
    medians, _extra, info = gate.load_medians(latest)
    unit = gate.machine_unit(medians)
    machine = {
        "cpu": info.get("cpu", {}).get("brand_raw", info.get("processor", "?")),
        "blas": blas_kernel(),
        "cores": info.get("cpu", {}).get("count"),
        "node": info.get("node", "?"),
        "python": info.get("python_version", "?"),
    }
    return {
        "commit": commit(),
        "date": datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
        "machine": machine,
        "machine_key": machine_key(machine),
        "calibration_unit_s": unit,
        "cpu_steal_fraction": info.get("cpu_steal_fraction"),
        "medians_s": medians,
        "normalised": {k: v / unit for k, v in medians.items()} if unit else None,
    }


def append(latest: Path, folder: Path) -> Path:
    """Append the run's line to ``folder/<machine>.jsonl``; returns that file."""
    line = record(latest)
    folder.mkdir(parents=True, exist_ok=True)
    out = folder / f"{line['machine_key']}.jsonl"
    with out.open("a", encoding="utf-8") as fh:
        fh.write(json.dumps(line, sort_keys=True) + "\n")
    return out


def load(folder: Path) -> list[dict]:
    """Every line of every machine's history file, oldest first within each machine."""
    rows = []
    for f in sorted(folder.glob("*.jsonl")):
        rows += [json.loads(ln) for ln in f.read_text(encoding="utf-8").splitlines() if ln.strip()]
    return rows


def trend(folder: Path, out: Path) -> list[Path]:
    """One PNG per benchmark: its normalised median (raw where a run had no calibration) against the run."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = load(folder)
    names = sorted({n for r in rows for n in r["medians_s"] if n not in gate.CALIBRATION})
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for name in names:
        fig, ax = plt.subplots(figsize=(7, 3.2))
        normalised = all(r.get("normalised") for r in rows if name in r["medians_s"])
        for key in sorted({r["machine_key"] for r in rows}):
            runs = [r for r in rows if r["machine_key"] == key and name in r["medians_s"]]
            if not runs:
                continue
            y = [(r["normalised"] or {})[name] if normalised else r["medians_s"][name] for r in runs]
            ax.plot(range(1, len(runs) + 1), y, "o-", label=key)
            for i, r in enumerate(runs, start=1):
                ax.annotate(
                    r["commit"][:7], (i, y[i - 1]), fontsize=6, rotation=45, xytext=(2, 2), textcoords="offset points"
                )
        ax.set_xlabel("Run, in the order appended [-]")
        ax.set_ylabel("Median over the calibration unit [-]" if normalised else "Median [s]")
        ax.set_title(name, fontsize=9)
        ax.legend(fontsize=7, title="machine (CPU, BLAS kernel)", title_fontsize=7)
        path = out / f"{re.sub(r'[^A-Za-z0-9_.-]+', '_', name)}.png"
        fig.tight_layout()
        fig.savefig(path, dpi=100)
        plt.close(fig)
        written.append(path)
    return written


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = p.add_subparsers(dest="what", required=True)
    a = sub.add_parser("append", help="add a run to the history")
    a.add_argument("latest", help="pytest-benchmark JSON of the run")
    a.add_argument("--dir", required=True, help="the history folder")
    t = sub.add_parser("trend", help="draw a trend figure per benchmark")
    t.add_argument("--dir", required=True, help="the history folder")
    t.add_argument("--out", required=True, help="folder of the figures")
    args = p.parse_args(argv)
    if args.what == "append":
        f = append(Path(args.latest), Path(args.dir).expanduser())
        print(f"history: appended {args.latest} to {f}")
    else:
        figs = trend(Path(args.dir).expanduser(), Path(args.out))
        print(f"history: {len(figs)} trend figures in {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

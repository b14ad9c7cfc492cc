"""Run the numerical tests under every BLAS kernel, BLAS thread count and numpy SIMD level this CPU can execute.

Floating-point results differ in their last bits between machines for three reasons this script reproduces on one
machine:

- the OpenBLAS kernel (``OPENBLAS_CORETYPE``: Haswell on AVX2 CPUs, SkylakeX on AVX-512 Intel, Zen on AMD);
- the number of BLAS threads (a threaded GEMM sums in another order);
- numpy's own SIMD loops (``NPY_DISABLE_CPU_FEATURES``): an AVX-512 machine evaluates sin, exp and the like with
  other instructions than an AVX2 machine, so a synthetic signal differs in its last bits.

A test that passes under every combination does not depend on a particular machine's rounding. Core types the CPU
cannot execute (SkylakeX without AVX-512) are skipped and listed as such; forcing them would only die of an illegal
instruction. So are combinations that would repeat a run bit for bit (a core type for which OpenBLAS reports a
kernel already run: "Zen" is Haswell in this build) and those no machine has (the SkylakeX kernel with numpy's AVX2
loops): an AVX-512 Intel machine then makes 6 runs instead of 12, an AVX2 machine 2 instead of 4.

Usage: ``python scripts/portability_matrix.py [--out results/portability] [--workers 2] [pytest args ...]`` (``make
test-portability``). Exit status 1 if any combination fails.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import re
import subprocess
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
CORE_TYPES = {
    # OpenBLAS core type: the CPU flags its kernels use
    "Haswell": ("avx2", "fma"),
    "SkylakeX": ("avx512f", "avx512cd", "avx512bw", "avx512dq", "avx512vl"),
    "Zen": ("avx2", "fma"),
}
THREADS = (1, 2)
#: The numerical tests: everything but the DAG runs (tests/workflow, minutes each and no arithmetic of their own).
DEFAULT_PYTEST_ARGS = ("tests", "src/gearfault", "--ignore=tests/workflow")
#: numpy dispatch targets above x86-64-v3 (AVX2): disabling those present makes numpy compute as on an AVX2 CPU
ABOVE_AVX2 = ("X86_V4", "AVX512_SKX", "AVX512_CLX", "AVX512_CNL", "AVX512_ICL", "AVX512_SPR")


def cpu_flags() -> set[str]:
    """The CPU's feature flags (/proc/cpuinfo), empty where there is none."""
    try:
        text = Path("/proc/cpuinfo").read_text()
    except OSError:
        return set()
    m = re.search(r"^flags\s*:\s*(.*)$", text, flags=re.M)
    return set(m.group(1).split()) if m else set()


def cpu_model() -> str:
    """The CPU's model name."""
    try:
        m = re.search(r"^model name\s*:\s*(.*)$", Path("/proc/cpuinfo").read_text(), flags=re.M)
    except OSError:
        m = None
    return m.group(1).strip() if m else platform.processor() or "unknown"


def numpy_simd_found() -> list[str]:
    """numpy's dispatch targets (its SIMD code paths beyond the baseline) that this CPU runs."""
    code = (
        "import numpy._core._multiarray_umath as m, json;"
        "print(json.dumps([k for k in m.__cpu_dispatch__ if m.__cpu_features__.get(k)]))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    return json.loads(out)


def blas_architecture(env: dict[str, str]) -> str:
    """The kernel OpenBLAS reports under ``env`` (threadpoolctl), to show that the core type took effect."""
    code = (
        "import numpy, scipy.linalg, threadpoolctl, json;"
        "print(json.dumps(sorted({i.get('architecture', '?') for i in threadpoolctl.threadpool_info()"
        " if i['user_api'] == 'blas'})))"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
    return "/".join(json.loads(r.stdout)) if r.returncode == 0 else f"error: {r.stderr.strip()[-200:]}"


def _redundant(core: str, arch: str, threads: int, simd: str, done: dict[tuple[str, int, str], str]) -> str:
    """Why a combination need not run, or "" if it must.

    - OpenBLAS runs the same kernel under another core type (this OpenBLAS build gives "Zen" its Haswell kernel):
      the run would repeat one already made, bit for bit.
    - An AVX-512 kernel with numpy's AVX2 loops: no machine computes that way, since a CPU that runs the SkylakeX
      kernel has AVX-512 and numpy uses it there. Each such run cost 6-7 minutes of CI's 90.
    """
    if (arch, threads, simd) in done:
        return f"skipped: under {core} OpenBLAS runs its {arch} kernel, as in the {done[arch, threads, simd]} run above"
    if core == "SkylakeX" and simd == "AVX2":
        return "skipped: no CPU runs the SkylakeX kernel with numpy's AVX2 loops (it has AVX-512, which numpy uses)"
    return ""


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, default=REPO / "results" / "portability")
    ap.add_argument(
        "--workers",
        type=int,
        default=2,
        help="pytest-xdist workers per run (default 2; 0 runs the tests in the pytest process). Each worker has the "
        "run's BLAS kernel and thread count, so the arithmetic is that of the combination whatever the workers",
    )
    ap.add_argument("pytest_args", nargs="*", default=list(DEFAULT_PYTEST_ARGS))
    args = ap.parse_args(argv)
    flags = cpu_flags()
    found = numpy_simd_found()
    disable_for_avx2 = [f for f in ABOVE_AVX2 if f in found]
    simd_levels = [("native", None)]
    if disable_for_avx2:
        simd_levels.append(("AVX2", " ".join(disable_for_avx2)))
    rows = []
    failed = 0
    done: dict[tuple[str, int, str], str] = {}  # (kernel OpenBLAS reports, threads, numpy SIMD) -> core type run
    for core, need in CORE_TYPES.items():
        missing = [f for f in need if f not in flags]
        if missing:
            rows.append(
                {"core": core, "threads": "-", "simd": "-", "status": f"skipped: CPU lacks {', '.join(missing)}"}
            )
            continue
        for threads in THREADS:
            for simd, disabled in simd_levels:
                env = dict(os.environ, OPENBLAS_CORETYPE=core, OPENBLAS_NUM_THREADS=str(threads))
                env.update(OMP_NUM_THREADS=str(threads), MKL_NUM_THREADS=str(threads), MPLBACKEND="Agg")
                env.pop("NPY_DISABLE_CPU_FEATURES", None)
                if disabled:
                    env["NPY_DISABLE_CPU_FEATURES"] = disabled
                arch = blas_architecture(env)
                why_not = _redundant(core, arch, threads, simd, done)
                if why_not:
                    rows.append(
                        {"core": core, "threads": threads, "simd": simd, "blas_reported": arch, "status": why_not}
                    )
                    print(f"{core:9s} threads={threads} numpy SIMD={simd:6s} BLAS={arch:10s} {why_not}", flush=True)
                    continue
                done[(arch, threads, simd)] = core
                t0 = time.monotonic()
                r = subprocess.run(
                    [
                        sys.executable,
                        "-m",
                        "pytest",
                        "-q",
                        "-p",
                        "no:cacheprovider",
                        "--durations=0",
                        "-n",
                        str(args.workers),
                        *args.pytest_args,
                    ],
                    capture_output=True,
                    text=True,
                    env=env,
                    cwd=REPO,
                )
                seconds = time.monotonic() - t0
                summary = next(
                    (ln.strip("= ") for ln in reversed(r.stdout.splitlines()) if re.search(r"\d+ (passed|failed)", ln)),
                    r.stdout.strip().splitlines()[-1] if r.stdout.strip() else r.stderr.strip()[-300:],
                )
                bad = re.findall(r"^(?:FAILED|ERROR) (\S+)", r.stdout, flags=re.M)
                status = "passed" if r.returncode == 0 else "FAILED"
                failed += r.returncode != 0
                rows.append(
                    {
                        "core": core,
                        "threads": threads,
                        "simd": simd,
                        "blas_reported": arch,
                        "status": status,
                        "summary": summary,
                        "failures": bad,
                        "seconds": round(seconds, 1),
                    }
                )
                print(
                    f"{core:9s} threads={threads} numpy SIMD={simd:6s} BLAS={arch:10s} {status}: {summary}", flush=True
                )
    args.out.mkdir(parents=True, exist_ok=True)
    head = {
        "cpu": cpu_model(),
        "numpy_simd_found": found,
        "avx2_emulation_disables": disable_for_avx2,
        "pytest_args": args.pytest_args,
    }
    (args.out / "matrix.json").write_text(json.dumps({**head, "runs": rows}, indent=2) + "\n")
    lines = [
        "# Numerical tests under BLAS kernels, thread counts and numpy SIMD levels",
        "",
        f"CPU: {head['cpu']}. numpy SIMD targets found: {', '.join(found) or 'none'}. 'AVX2' runs disable "
        f"{', '.join(disable_for_avx2) or 'nothing (none present)'} (NPY_DISABLE_CPU_FEATURES), as on an AVX2-only CPU.",
        "",
        f"Tests: `pytest {' '.join(args.pytest_args)}`.",
        "",
        "| OPENBLAS_CORETYPE | BLAS threads | numpy SIMD | kernel OpenBLAS reports | result | time (s) |",
        "|---|---|---|---|---|---|",
    ]
    for row in rows:
        result = row["status"] if row["status"] != "passed" else row.get("summary", "passed")
        if row.get("failures"):
            result += ": " + ", ".join(row["failures"][:5])
        lines.append(
            f"| {row['core']} | {row['threads']} | {row['simd']} | {row.get('blas_reported', '-')} | {result} | "
            f"{row.get('seconds', '-')} |"
        )
    (args.out / "matrix.md").write_text("\n".join(lines) + "\n")
    print(f"wrote {args.out / 'matrix.md'}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

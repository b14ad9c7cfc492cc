"""Compare two ``results/`` trees artefact by artefact: are the data the same?

Every netCDF artefact is compared variable by variable (names, dimensions, dtype and every value, NaN where NaN)
and attribute by attribute, except the provenance that names the source tree (``git_commit``) and the list of
what the writer stored (``gearfault_contents``, compared as a set). Markdown tables are compared line by line.
Figures and Rerun recordings are not compared (their bytes carry renderer and chunk-id details); their inputs are.

Usage: ``python scripts/compare_results.py BEFORE AFTER [--ignore-attr NAME ...]``. Prints one line per difference
and exits 1 if there is any, so that a refactoring that should not change a single number can prove it.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import xarray as xr

PROVENANCE = ("git_commit",)


def _same_values(a: np.ndarray, b: np.ndarray) -> bool:
    if a.dtype != b.dtype or a.shape != b.shape:
        return False
    if a.dtype.kind == "f" or a.dtype.kind == "c":
        return bool(np.array_equal(a, b, equal_nan=True))
    return bool(np.array_equal(a, b))


def compare_artefacts(before: Path, after: Path, ignore: tuple[str, ...]) -> list[str]:
    """The differences between two netCDF artefacts, one line each."""
    out = []
    with (
        xr.open_dataset(before, engine="netcdf4", decode_times=False) as a,
        xr.open_dataset(after, engine="netcdf4", decode_times=False) as b,
    ):
        a.load()
        b.load()
        va, vb = set(map(str, a.variables)), set(map(str, b.variables))
        for name in sorted(va ^ vb):
            out.append(f"variable {name!r} only in {'before' if name in va else 'after'}")
        for name in sorted(va & vb):
            x, y = a[name], b[name]
            if x.dims != y.dims:
                out.append(f"variable {name!r}: dims {x.dims} -> {y.dims}")
            elif not _same_values(x.values, y.values):
                detail = ""
                if x.dtype.kind == "f" and x.shape == y.shape:
                    with np.errstate(invalid="ignore", divide="ignore"):
                        rel = np.nanmax(np.abs(x.values - y.values) / np.maximum(np.abs(x.values), 1e-300))
                    detail = f" (max relative difference {rel:.3g})"
                out.append(f"variable {name!r}: values differ{detail}")
            for k in sorted(set(x.attrs) | set(y.attrs)):
                if str(x.attrs.get(k)) != str(y.attrs.get(k)):
                    out.append(f"variable {name!r} attribute {k!r}: {x.attrs.get(k)!r} -> {y.attrs.get(k)!r}")
        for k in sorted(set(a.attrs) | set(b.attrs)):
            if k in PROVENANCE or k in ignore:
                continue
            x, y = a.attrs.get(k), b.attrs.get(k)
            if k == "gearfault_contents" and x is not None and y is not None:
                cx, cy = json.loads(x), json.loads(y)
                if {t: sorted(v) for t, v in cx.items()} == {t: sorted(v) for t, v in cy.items()}:
                    continue
            if str(x) != str(y):
                out.append(f"attribute {k!r}: {str(x)[:120]!r} -> {str(y)[:120]!r}")
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("before", type=Path)
    ap.add_argument("after", type=Path)
    ap.add_argument("--ignore-attr", action="append", default=[], help="a global attribute not to compare")
    args = ap.parse_args(argv)
    n_files = n_diff = 0
    names = sorted(
        {p.relative_to(args.before) for p in args.before.rglob("*") if p.suffix in (".nc", ".md")}
        | {p.relative_to(args.after) for p in args.after.rglob("*") if p.suffix in (".nc", ".md")}
    )
    for rel in names:
        a, b = args.before / rel, args.after / rel
        if not a.exists() or not b.exists():
            print(f"{rel}: only in {'before' if a.exists() else 'after'}")
            n_diff += 1
            continue
        n_files += 1
        if rel.suffix == ".md":
            if a.read_text() != b.read_text():
                print(f"{rel}: text differs")
                n_diff += 1
            continue
        diffs = compare_artefacts(a, b, tuple(args.ignore_attr))
        for d in diffs:
            print(f"{rel}: {d}")
        n_diff += bool(diffs)
    print(f"{n_files} files compared, {n_diff} differ")
    return 1 if n_diff else 0


if __name__ == "__main__":
    sys.exit(main())

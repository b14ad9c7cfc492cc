"""Architecture: the science layers never import I/O, plotting or workflow packages.

import-linter (run by `make lint`) enforces the layers of STYLE.md; this test
also catches a new science package that pyproject.toml's contract does not yet list.
"""

import ast
import tomllib
from pathlib import Path

import gearfault

PKG = Path(gearfault.__file__).parent
SCIENCE = ("core", "gears", "dynamics", "signals", "tsmodels", "diagnosis", "rig")
FORBIDDEN = {"xarray", "rerun", "snakemake", "matplotlib", "yaml", "netCDF4", "h5py"}


def _imports(path: Path):
    tree = ast.parse(path.read_text())
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                yield a.name.split(".")[0]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            yield node.module.split(".")[0]


def test_science_layers_import_no_io_packages():
    bad = []
    for layer in SCIENCE:
        for f in (PKG / layer).rglob("*.py") if (PKG / layer).exists() else []:
            bad += [f"{f.relative_to(PKG)}: {m}" for m in _imports(f) if m in FORBIDDEN]
    assert not bad, bad


def test_import_linter_contract_lists_every_science_package(repo):
    cfg = tomllib.loads((repo / "pyproject.toml").read_text())
    contracts = cfg["tool"]["importlinter"]["contracts"]
    forbidden = next(c for c in contracts if c["type"] == "forbidden")
    listed = set(forbidden["source_modules"])
    present = {f"gearfault.{p}" for p in SCIENCE if (PKG / p).is_dir()}
    assert present <= listed

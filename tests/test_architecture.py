"""Architecture: the science layers never import I/O, plotting or workflow packages.

import-linter (run by `make lint`) enforces the layers of STYLE.md; this test
also catches a new science package that pyproject.toml's contract does not yet list.
"""

import ast
import tomllib
from pathlib import Path

import gearfault
from tests.limits import HUNG_S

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


def test_planning_the_dag_imports_neither_xarray_nor_scipy_stats():
    """Snakemake parses the Snakefile for every run and twice per cluster job; what common.smk imports
    (gearfault.io.config, gearfault.stages.plan) stays light: the lazy package exports must not pull in the stages."""
    import subprocess
    import sys

    code = (
        "import sys, gearfault.io.config, gearfault.stages.plan, gearfault.diagnosis, gearfault.io, gearfault.stages;"
        "print(sorted(m for m in ('xarray', 'scipy.stats', 'matplotlib', 'netCDF4', 'gearfault.stages.measured')"
        " if m in sys.modules))"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=HUNG_S, check=True)
    assert r.stdout.strip() == "[]"


#: scipy subpackages whose import costs a workflow job more than its work, often (scipy.signal pulls in scipy.stats,
#: scipy.optimize and scipy.spatial: about 2 s of CPU per process on the 2-core test machine); imported where used
HEAVY_AT_IMPORT = ("scipy.signal", "scipy.stats", "scipy.interpolate", "scipy.optimize")


def test_no_stage_module_imports_scipy_signal_stats_or_interpolate_before_it_needs_them():
    """Every DAG job is a new process that imports one stage module; the science layers import the heavy scipy
    subpackages inside the functions that use them (docs/CONVENTIONS.md, Imports), so a job that does not filter,
    interpolate or rank does not pay for them."""
    import subprocess
    import sys

    stages = sorted(p.stem for p in (PKG / "stages").glob("*.py") if not p.stem.startswith("_"))
    code = (
        "import importlib, sys\n"
        f"for s in {stages!r}:\n"
        "    importlib.import_module('gearfault.stages.' + s)\n"
        "    importlib.import_module('gearfault.cli')\n"
        f"print(sorted(m for m in {HEAVY_AT_IMPORT!r} if m in sys.modules))"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=HUNG_S, check=True)
    assert r.stdout.strip() == "[]", r.stdout


def test_lazy_exports_resolve_to_the_named_objects():
    import gearfault.diagnosis as diagnosis
    import gearfault.io as io
    from gearfault.diagnosis.localization import localize
    from gearfault.io.artefacts import read_artefact

    assert diagnosis.localize is localize and callable(diagnosis.localize)
    assert io.read_artefact is read_artefact
    assert set(dir(diagnosis)) == set(diagnosis.__all__) >= {"auc", "StudyDesign", "witness_energies"}
    try:
        diagnosis.no_such_name  # noqa: B018
    except AttributeError as exc:
        assert "gearfault.diagnosis" in str(exc)
    else:
        raise AssertionError("an unknown name resolved")


def _layering_from_contract(repo) -> str:
    cfg = tomllib.loads((repo / "pyproject.toml").read_text())
    layers = next(c for c in cfg["tool"]["importlinter"]["contracts"] if c["type"] == "layers")["layers"]
    parts = []
    for layer in layers:
        names = [n.strip().removeprefix("gearfault.") for n in layer.split("|")]
        parts.append(names[0] if len(names) == 1 else "{" + ", ".join(names) + "}")
    return " -> ".join(parts)


def test_one_description_of_the_layers(repo):
    """README, docs/CONVENTIONS.md and the package docstring give the import-linter contract's layer order."""
    expected = _layering_from_contract(repo)
    assert expected.startswith("cli -> stages -> ") and expected.endswith(" -> core")
    texts = {
        "README.md": (repo / "README.md").read_text(),
        "docs/CONVENTIONS.md": (repo / "docs" / "CONVENTIONS.md").read_text(),
        "gearfault.__doc__": gearfault.__doc__ or "",
    }
    for name, text in texts.items():
        flat = " ".join(text.replace("→", "->").split())
        assert expected in flat, f"{name} does not state the layers as {expected!r}"

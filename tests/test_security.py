"""badinput + security: no code runs from data, and a manifest cannot silently read outside its data folders.

1. A scan of the syntax trees (not a grep) of every Python file in ``src/``, ``workflow/``,
   ``benchmarks/`` and ``tests/``: YAML is read only by ``yaml.safe_load`` (no ``yaml.load``,
   ``unsafe_load``, ``full_load``, no ``Loader=``; the other readers are in ``gearfault/io/config.py``:
   ``yaml.SafeLoader``'s node API, which composes nodes to find repeated keys and builds no object, and
   ``yaml.CSafeLoader``, libyaml's build of the same safe loader, for the project's own schema);
   no ``pickle``, ``cPickle``, ``dill``, ``marshal`` or ``shelve``; no ``eval``, ``exec`` or ``compile``
   builtins (save the listed uses in ``tests/test_docs.py``, which runs the documentation's own
   examples); no ``np.load(..., allow_pickle=True)``. The Snakefile and the ``.smk`` rules are not
   Python, so they are scanned as text for the same patterns. The scanners are tested on sources
   that break each rule.
2. The recordings of a manifest (``measured.recordings``) are resolved (symlinks and ``..``), logged,
   and one that lies outside every folder of ``measured.data_folders`` gives a warning that names the
   entry, the resolved file, the folders and the key that silences it.
"""

from __future__ import annotations

import ast
import logging
import re
import subprocess
import sys
from pathlib import Path

import pytest

from gearfault.io.config import check_recording_paths, load_yaml, validate_config
from tests.limits import HUNG_S

REPO = Path(__file__).resolve().parents[1]
PY_ROOTS = ("src", "workflow", "benchmarks", "tests")
SNAKE_FILES = [REPO / "Snakefile", *sorted((REPO / "workflow").rglob("*.smk"))]
FORBIDDEN_MODULES = {"pickle", "cPickle", "_pickle", "dill", "marshal", "shelve"}
UNSAFE_YAML = {"load", "load_all", "unsafe_load", "unsafe_load_all", "full_load", "full_load_all"}
UNSAFE_YAML |= {"Loader", "UnsafeLoader", "FullLoader", "CLoader", "CUnsafeLoader", "CFullLoader", "add_constructor"}
SAFE_LOADER_USERS = {"src/gearfault/io/config.py"}  # composes nodes only (duplicate keys), see the docstring
BUILTINS = {"eval", "exec", "compile"}
#: Known uses, each with its reason; the scan fails if one disappears (then delete it here).
ALLOWED_BUILTIN_CALLS = {
    ("tests/test_docs.py", "exec()"): "runs the user guide's and README's own examples (repository text, not data)",
    ("tests/test_docs.py", "compile()"): "the same, so that a failing example names its block",
}


def python_files() -> list[Path]:
    files = []
    for root in PY_ROOTS:
        files += [p for p in sorted((REPO / root).rglob("*.py")) if ".venv" not in p.parts]
    return files


def _is_true(node: ast.AST) -> bool:
    return not (isinstance(node, ast.Constant) and node.value in (False, None))


def scan_python(source: str, rel: str) -> list[str]:
    """Every violation of the rules in one Python source, as ``file:line: what``."""
    tree = ast.parse(source, filename=rel)
    yaml_names = {"yaml"}  # names bound to the yaml module (import yaml as y)
    found = []

    def bad(node: ast.AST, what: str) -> None:
        found.append(f"{rel}:{getattr(node, 'lineno', 0)}: {what}")

    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                if a.name.split(".")[0] in FORBIDDEN_MODULES:
                    bad(node, f"import {a.name}")
                if a.name == "yaml" and a.asname:
                    yaml_names.add(a.asname)
        elif isinstance(node, ast.ImportFrom):
            mod = (node.module or "").split(".")[0]
            if mod in FORBIDDEN_MODULES:
                bad(node, f"from {node.module} import ...")
            if mod == "yaml":
                for a in node.names:
                    if a.name in UNSAFE_YAML or a.name == "*":
                        bad(node, f"from yaml import {a.name}")
            if mod in ("builtins", "__builtin__"):
                for a in node.names:
                    if a.name in BUILTINS:
                        bad(node, f"from builtins import {a.name}")
        elif isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id in yaml_names:
            if node.attr in UNSAFE_YAML:
                bad(node, f"yaml.{node.attr}")
            if node.attr in ("SafeLoader", "CSafeLoader") and rel not in SAFE_LOADER_USERS:
                bad(node, f"yaml.{node.attr} outside io/config.py (use yaml.safe_load)")
        elif isinstance(node, ast.Call):
            f = node.func
            if isinstance(f, ast.Name) and f.id in BUILTINS:
                bad(node, f"{f.id}()")
            if isinstance(f, ast.Attribute) and f.attr in BUILTINS and isinstance(f.value, ast.Name):
                if f.value.id in ("builtins", "__builtins__"):
                    bad(node, f"builtins.{f.attr}()")
            for kw in node.keywords:
                if kw.arg == "Loader":
                    bad(node, "Loader= keyword")
                if kw.arg == "allow_pickle" and _is_true(kw.value):
                    name = f.attr if isinstance(f, ast.Attribute) else getattr(f, "id", "")
                    if name == "load":
                        bad(node, "np.load(..., allow_pickle=True)")
    return found


_TEXT_RULES = [
    (re.compile(r"\byaml\s*\.\s*(" + "|".join(sorted(UNSAFE_YAML)) + r")\b"), "unsafe yaml"),
    (re.compile(r"\bLoader\s*="), "Loader= keyword"),
    (re.compile(r"^\s*(import|from)\s+(" + "|".join(sorted(FORBIDDEN_MODULES)) + r")\b", re.M), "pickle-like import"),
    (re.compile(r"(?<![\w.])(eval|exec|compile)\s*\("), "eval/exec/compile builtin"),
    (re.compile(r"allow_pickle\s*=\s*True"), "allow_pickle=True"),
]


def scan_text(source: str, rel: str) -> list[str]:
    """The same rules on a Snakemake file, by pattern (comments removed first)."""
    code = "\n".join(line.split("#", 1)[0] for line in source.splitlines())
    found = []
    for rx, what in _TEXT_RULES:
        for m in rx.finditer(code):
            found.append(f"{rel}:{code.count(chr(10), 0, m.start()) + 1}: {what}")
    return found


VIOLATIONS = [
    "import yaml\nyaml.load(open('c.yaml'))",
    "import yaml\nyaml.load(s, Loader=yaml.FullLoader)",
    "import yaml as y\ny.unsafe_load(s)",
    "import yaml\nyaml.full_load(s)",
    "from yaml import load\nload(s)",
    "from yaml import *",
    "import yaml\nyaml.SafeLoader(s)",
    "import yaml\nyaml.CSafeLoader(s)",
    "import pickle",
    "import cPickle",
    "from dill import loads",
    "import marshal",
    "import shelve.x",
    "eval('1 + 1')",
    "exec('x = 1')",
    "compile('x', 'f', 'exec')",
    "import builtins\nbuiltins.eval('1')",
    "import numpy as np\nnp.load('a.npy', allow_pickle=True)",
    "import numpy\nnumpy.load('a.npz', allow_pickle=1)",
    "f(x, Loader=L)",
]
ALLOWED = [
    "import yaml\nyaml.safe_load(s)\nyaml.safe_dump(d)",
    "import re\nre.compile('x')",
    "import numpy as np\nnp.load('a.npy', allow_pickle=False)\nnp.load('b.npy')",
    "x = 'yaml.load(s) and eval() in a string'",
    "model.eval_legendre(3)",
]


@pytest.mark.parametrize("source", VIOLATIONS)
def test_the_python_scanner_catches(source):
    assert scan_python(source, "x.py"), source


@pytest.mark.parametrize("source", ALLOWED)
def test_the_python_scanner_allows(source):
    assert scan_python(source, "x.py") == []


@pytest.mark.parametrize(
    "source",
    [
        'rule a:\n    run:\n        import yaml\n        c = yaml.load(open("x"))',
        "rule a:\n    run:\n        import pickle",
        'x = eval(config["expr"])',
        'import numpy as np\nnp.load("a", allow_pickle=True)',
        "yaml.full_load(s)",
    ],
)
def test_the_text_scanner_catches(source):
    assert scan_text(source, "x.smk"), source


def test_the_text_scanner_allows():
    src = 'import yaml\nc = yaml.safe_load(f)  # never yaml.load(f)\nrx = re.compile("x")\nnp.load("a")\n'
    assert scan_text(src, "x.smk") == []


def test_python_sources_have_no_unsafe_deserialisation_or_eval():
    files = python_files()
    assert any(p.name == "config.py" for p in files) and len(files) > 50  # the scan sees the tree
    found = []
    for p in files:
        found += scan_python(p.read_text(encoding="utf-8"), p.relative_to(REPO).as_posix())
    allowed = [f for f in found if (f.split(":")[0], f.split(": ", 1)[1]) in ALLOWED_BUILTIN_CALLS]
    assert not sorted(set(found) - set(allowed)), "\n".join(sorted(set(found) - set(allowed)))
    used = {(f.split(":")[0], f.split(": ", 1)[1]) for f in allowed}
    assert used == set(ALLOWED_BUILTIN_CALLS), f"stale allowances: {set(ALLOWED_BUILTIN_CALLS) - used}"


def test_snakemake_files_have_no_unsafe_deserialisation_or_eval():
    assert SNAKE_FILES[0].is_file() and len(SNAKE_FILES) > 3
    found = []
    for p in SNAKE_FILES:
        found += scan_text(p.read_text(encoding="utf-8"), p.relative_to(REPO).as_posix())
    assert not found, "\n".join(found)


# ------------------------------------------------------------------------------- manifest data folders
def _manifest(**recordings) -> dict:
    entries = {k: {"path": v, "channel": "accel"} for k, v in recordings.items()}
    return {"source": "recordings", "conditions": list(entries), "recordings": entries}


@pytest.fixture
def project(tmp_path, monkeypatch):
    """A working directory with data/ inside, a recording outside, and a symlink from data/ to it."""
    work, outside = tmp_path / "work", tmp_path / "elsewhere"
    (work / "data").mkdir(parents=True)
    outside.mkdir()
    (work / "data" / "run1.h5").write_bytes(b"")
    (outside / "secret.h5").write_bytes(b"")
    (work / "data" / "link.h5").symlink_to(outside / "secret.h5")
    monkeypatch.chdir(work)
    return work, outside


def _warnings(caplog) -> list[str]:
    return [r.getMessage() for r in caplog.records if r.levelno == logging.WARNING]


def test_recordings_inside_the_working_directory_are_logged_not_warned(project, caplog):
    work, _ = project
    with caplog.at_level(logging.INFO, logger="gearfault.io.config"):
        out = check_recording_paths(_manifest(run1="data/run1.h5", run2="./data/../data/run1.h5"))
    assert out == {"run1": work / "data" / "run1.h5", "run2": work / "data" / "run1.h5"}
    assert not _warnings(caplog)
    info = [r.getMessage() for r in caplog.records if r.levelno == logging.INFO]
    assert any(
        f"measured.recordings.run2.path = './data/../data/run1.h5' -> {work / 'data' / 'run1.h5'}" in m for m in info
    )


@pytest.mark.parametrize(
    ("path", "why"),
    [("../elsewhere/secret.h5", "dot-dot"), ("data/link.h5", "symlink"), ("ABSOLUTE", "absolute")],
)
def test_a_recording_outside_the_data_folders_is_a_warning(project, caplog, path, why):
    work, outside = project
    path = str(outside / "secret.h5") if path == "ABSOLUTE" else path
    with caplog.at_level(logging.INFO, logger="gearfault.io.config"):
        out = check_recording_paths(_manifest(run1=path), source="my_rig.yaml")
    assert out["run1"] == outside / "secret.h5"
    (msg,) = _warnings(caplog)
    for part in ("my_rig.yaml", "measured.recordings.run1.path", repr(path), str(outside / "secret.h5")):
        assert part in msg, (part, msg)
    assert f"outside the data folders ({work})" in msg and "add its folder to measured.data_folders" in msg


def test_data_folders_silence_the_warning_and_name_every_folder(project, caplog):
    work, outside = project
    m = _manifest(run1="data/run1.h5", run2=str(outside / "secret.h5"))
    with caplog.at_level(logging.WARNING, logger="gearfault.io.config"):
        check_recording_paths({**m, "data_folders": ["data", str(outside)]})
    assert not _warnings(caplog)
    with caplog.at_level(logging.WARNING, logger="gearfault.io.config"):
        check_recording_paths({**m, "data_folders": ["data"]})
    (msg,) = _warnings(caplog)
    assert "measured.recordings.run2.path" in msg and f"({work / 'data'})" in msg and "[default" not in msg


def test_validate_config_checks_the_manifest(project, caplog, repo):
    _, outside = project
    gearsets = {"thesis_rig": load_yaml(repo / "config/config.yaml")["gearsets"]["thesis_rig"]}
    cfg = {"gearsets": gearsets, "measured": _manifest(week12=str(outside / "secret.h5"))}
    with caplog.at_level(logging.WARNING, logger="gearfault.io.config"):
        validate_config(cfg, source="my_rig.yaml")
    (msg,) = _warnings(caplog)
    assert "my_rig.yaml: measured.recordings.week12.path" in msg
    caplog.clear()
    with caplog.at_level(logging.WARNING, logger="gearfault.io.config"):  # the synthetic rig reads no file
        validate_config({**cfg, "measured": {**cfg["measured"], "source": "synthetic"}})
    assert not _warnings(caplog)


def test_the_warning_is_one_line_of_the_command(project, repo):
    """From a real process: validation succeeds and stderr carries one WARNING line naming the entry."""
    import numpy as np

    from gearfault.io.readers import write_recording
    from gearfault.signals.recording import Recording

    work, outside = project
    # validate-config reads the recording's header (channels, rate): the file must be a real recording
    x = np.sin(np.arange(4096) / 10.0)
    write_recording(Recording(x, 25600.0, "accel", "m s-2", "secret"), outside / "secret.h5")
    cfg = work / "my_rig.yaml"
    cfg.write_text(
        "measured:\n  source: recordings\n  conditions: [week12]\n"
        "  recordings:\n    week12: {path: ../elsewhere/secret.h5, channel: accel, nominal_speed_hz: 6.0}\n"
    )
    gearfault = Path(sys.executable).with_name("gearfault")
    r = subprocess.run(
        [str(gearfault), "validate-config", str(repo / "config/config.yaml"), str(cfg)],
        capture_output=True,
        text=True,
        timeout=HUNG_S,
        cwd=work,
    )
    assert r.returncode == 0, r.stderr
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1, r.stderr
    assert lines[0].startswith("WARNING gearfault.io.config: ")
    assert "measured.recordings.week12.path = '../elsewhere/secret.h5'" in lines[0]
    assert str(outside / "secret.h5") in lines[0] and "measured.data_folders" in lines[0]

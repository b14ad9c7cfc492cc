"""Docstrings as a contract: numpydoc sections for every public callable, units for every dimensioned name, and
each package's docstring as the table of contents of its public names.

A *public* name is one without a leading underscore, defined (not imported) in a module whose dotted path has no
underscore part. The checks are numpydoc's own validator (``numpydoc.validate``), restricted to the codes below, and
two of this project's rules:

- a parameter, return value or field whose name ends in a unit suffix (``_hz``, ``_s``, ``_n_m`` ...) states that
  unit in square brackets in its description (``fs_hz : float`` / ``Sampling rate [Hz].``);
- every public name of a package's modules appears in the package's docstring, and the top-level docstring names
  every subpackage.
"""

from __future__ import annotations

import ast
import dataclasses
import importlib
import inspect
import pkgutil
import re
from collections.abc import Iterator
from functools import cache
from pathlib import Path

import pytest
from numpydoc.docscrape import ClassDoc, FunctionDoc
from numpydoc.validate import validate

import gearfault

PKG = Path(gearfault.__file__).parent

# numpydoc.validate codes enforced (the others are typographic: capitals, full stops, summary length).
CODES = {
    "GL08": "no docstring",
    "PR01": "a parameter is not documented",
    "PR02": "a documented parameter does not exist",
    "PR03": "parameters documented in another order",
    "PR07": "a parameter has no description",
    "PR10": "no space before the colon of a parameter",
    "RT01": "no Returns section, but the function returns a value",
    "RT03": "a return value has no description",
}

# Unit suffixes, longest first, and the bracketed units that state them. ``_n_m`` stands for N m (torque) and N/m
# (stiffness) in this code base; the bracket says which.
SUFFIX_UNITS: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("_n_m_s_rad", ("[N m s/rad]",)),
    ("_n_m_rad", ("[N m/rad]",)),
    ("_n_s_m", ("[N s/m]",)),
    ("_kg_m2", ("[kg m^2]",)),
    ("_m_s2", ("[m/s^2]",)),
    ("_rad_s", ("[rad/s]",)),
    ("_n_m", ("[N m]", "[N/m]")),
    ("_per_rev", ("[1/rev]",)),
    ("_hz", ("[Hz]",)),
    ("_kg", ("[kg]",)),
    ("_rad", ("[rad]",)),
    ("_deg", ("[deg]",)),
    ("_db", ("[dB]",)),
    ("_pa", ("[Pa]",)),
    ("_rev", ("[rev]",)),
    ("_s", ("[s]",)),
    ("_m", ("[m]",)),
)
# Names that end like a unit but are not one: the best AR order p_a, a one-revolution average.
NOT_UNITS = {"best_pa", "grid_best_pa", "one_rev"}


def unit_of(name: str) -> tuple[str, ...] | None:
    """The bracketed units a name's suffix requires, or None."""
    if name in NOT_UNITS:
        return None
    for suffix, units in SUFFIX_UNITS:
        if name.endswith(suffix):
            return units
    return None


def _public_modules() -> Iterator[str]:
    yield "gearfault"
    for info in pkgutil.walk_packages(gearfault.__path__, "gearfault."):
        if not any(part.startswith("_") for part in info.name.split(".")):
            yield info.name


@cache
def _module_names(module: str) -> tuple[str, ...]:
    """Public names a module defines at its top level (functions, classes, constants), from its source."""
    mod = importlib.import_module(module)
    tree = ast.parse(Path(mod.__file__).read_text())
    names = []
    for node in tree.body:
        if isinstance(node, ast.FunctionDef | ast.ClassDef):
            names.append(node.name)
        elif isinstance(node, ast.Assign):
            names += [t.id for t in node.targets if isinstance(t, ast.Name)]
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names.append(node.target.id)
    return tuple(n for n in names if not n.startswith("_") and not n.startswith("__"))


def _callables() -> Iterator[tuple[str, object]]:
    """(dotted name, object) of every public function, method and class."""
    for module in _public_modules():
        mod = importlib.import_module(module)
        for name in _module_names(module):
            obj = getattr(mod, name, None)
            if inspect.isfunction(obj):
                yield f"{module}.{name}", obj
            elif inspect.isclass(obj):
                yield f"{module}.{name}", obj
                for attr, member in vars(obj).items():
                    if attr.startswith("_"):
                        continue
                    if isinstance(member, staticmethod | classmethod):
                        member = member.__func__
                    if inspect.isfunction(member):
                        yield f"{module}.{name}.{attr}", member


CALLABLES = dict(_callables())


def _documented_fields(cls: type) -> dict[str, str]:
    doc = ClassDoc(cls, config={"show_class_members": False})
    return {p.name: " ".join(p.desc) + " " + p.type for p in [*doc["Parameters"], *doc["Attributes"]]}


def test_the_inventory_is_not_empty():
    """The walk finds the library: a broken walk would make every check below pass vacuously."""
    assert len(CALLABLES) > 300
    assert "gearfault.signals.synchronous_average.synchronous_average" in CALLABLES
    assert "gearfault.tsmodels.fstar.FSTARResult" in CALLABLES


def _in_module(module: str) -> list[str]:
    return sorted(name for name in CALLABLES if _module_of(name) == module)


def _module_of(name: str) -> str:
    parts = name.split(".")
    for k in range(len(parts) - 1, 0, -1):
        if ".".join(parts[:k]) in PUBLIC_MODULES:
            return ".".join(parts[:k])
    raise AssertionError(name)


PUBLIC_MODULES = set(_public_modules())
MODULES = sorted({_module_of(name) for name in CALLABLES})


def _numpydoc_errors(name: str) -> list[str]:
    obj = CALLABLES[name]
    # A class's constructor parameters are its fields, checked below; numpydoc's PR codes would also ask a result
    # record (documented under Attributes) for a Parameters section.
    codes = {"GL08"} if inspect.isclass(obj) else set(CODES)
    return [f"{name}: {c} ({CODES[c]}): {m}" for c, m in validate(name)["errors"] if c in codes]


def _field_errors(name: str) -> list[str]:
    cls = CALLABLES[name]
    if not (inspect.isclass(cls) and dataclasses.is_dataclass(cls)):
        return []
    documented = _documented_fields(cls)
    missing = [f.name for f in dataclasses.fields(cls) if not f.name.startswith("_") and f.name not in documented]
    return [f"{name}: fields {missing} are in neither Parameters nor Attributes"] if missing else []


@pytest.mark.parametrize("module", MODULES)
def test_numpydoc_sections(module):
    errors = [e for name in _in_module(module) for e in _numpydoc_errors(name)]
    assert not errors, "\n".join(errors)


@pytest.mark.parametrize("module", MODULES)
def test_every_field_of_a_record_is_documented(module):
    errors = [e for name in _in_module(module) for e in _field_errors(name)]
    assert not errors, "\n".join(errors)


def _unit_failures(name: str, obj: object) -> list[str]:
    if inspect.isclass(obj):
        entries = _documented_fields(obj) if dataclasses.is_dataclass(obj) else {}
    else:
        doc = FunctionDoc(obj)
        entries = {p.name: " ".join(p.desc) + " " + p.type for p in [*doc["Parameters"], *doc["Returns"]]}
    bad = []
    for entry, text in entries.items():
        for part in re.split(r"[,\s]+", entry.strip("*")):
            units = unit_of(part)
            if units and not any(u in text for u in units):
                bad.append(f"{name}: {part!r} needs {' or '.join(units)} in its description")
    return bad


@pytest.mark.parametrize("module", MODULES)
def test_dimensioned_names_state_their_unit(module):
    bad = [e for name in _in_module(module) for e in _unit_failures(name, CALLABLES[name])]
    assert not bad, "\n".join(bad)


def test_the_unit_rule_catches_a_missing_unit():
    def sample(fs_hz: float, duration_s: float) -> float:
        """Sample.

        Parameters
        ----------
        fs_hz : float
            Sampling rate.
        duration_s : float
            Length [s].

        Returns
        -------
        float
            Nothing useful.
        """
        return fs_hz * duration_s

    assert _unit_failures("sample", sample) == ["sample: 'fs_hz' needs [Hz] in its description"]
    assert unit_of("bearing_stiffness_sun_n_m") == ("[N m]", "[N/m]")
    assert unit_of("shaft_stiffness_gear_n_m_rad") == ("[N m/rad]",)
    assert unit_of("best_pa") is None


def _packages() -> list[str]:
    return [m for m in _public_modules() if (PKG.parent / m.replace(".", "/") / "__init__.py").exists()]


def _words(text: str) -> set[str]:
    return set(re.findall(r"[A-Za-z_][A-Za-z0-9_]*", text))


@pytest.mark.parametrize("package", _packages())
def test_the_package_docstring_lists_every_public_name(package):
    """scipy's way: the package docstring is its table of contents, by theme."""
    pkg = importlib.import_module(package)
    words = _words(pkg.__doc__ or "")
    children = [
        info.name
        for info in pkgutil.iter_modules(pkg.__path__, package + ".")
        if not info.name.rsplit(".", 1)[1].startswith("_")
    ]
    missing = []
    for child in children:
        if (PKG.parent / child.replace(".", "/") / "__init__.py").exists():
            # a subpackage is listed by name, its names in its own docstring
            if child.rsplit(".", 1)[1] not in words:
                missing.append(child)
            continue
        missing += [f"{child}.{n}" for n in _module_names(child) if n not in words]
    missing += [f"{package}.{n}" for n in getattr(pkg, "__all__", ()) if n not in words and n != "__version__"]
    assert not missing, f"{package}'s docstring does not name: {missing}"

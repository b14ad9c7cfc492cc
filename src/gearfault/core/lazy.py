"""Lazy package exports (PEP 562): a package names its public objects without importing their modules.

A workflow job, or Snakemake parsing the Snakefile, imports only the module it needs; ``import gearfault.io.config``
then does not pull in xarray, nor ``gearfault.diagnosis.design`` scipy.stats.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Mapping
from typing import Any


def lazy_exports(
    package: str, exports: Mapping[str, str]
) -> tuple[list[str], Callable[[str], Any], Callable[[], list[str]]]:
    """``__all__``, ``__getattr__`` and ``__dir__`` for `package`, whose name -> module table is `exports`."""
    table = dict(exports)
    names = sorted(table)

    def __getattr__(name: str) -> Any:
        if name in table:
            return getattr(importlib.import_module(table[name]), name)
        raise AttributeError(f"module {package!r} has no attribute {name!r}")

    def __dir__() -> list[str]:
        return names

    return names, __getattr__, __dir__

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
    """``__all__``, ``__getattr__`` and ``__dir__`` for `package`, whose name -> module table is `exports`.

    A package assigns the three at its top level (``__all__, __getattr__, __dir__ = lazy_exports(__name__,
    _EXPORTS)``); a name is imported from its module only when it is first looked up.

    Parameters
    ----------
    package : str
        The package's dotted name (its ``__name__``), used in the error message.
    exports : mapping of str to str
        Public name -> dotted name of the module that defines it.

    Returns
    -------
    names : list of str
        The public names, sorted: the package's ``__all__``.
    __getattr__ : callable
        ``__getattr__(name)`` imports the module of ``name`` and returns the object; it raises
        ``AttributeError`` for a name that is not in ``exports``.
    __dir__ : callable
        ``__dir__()`` returns ``names``.
    """
    table = dict(exports)
    names = sorted(table)

    def __getattr__(name: str) -> Any:
        if name in table:
            return getattr(importlib.import_module(table[name]), name)
        raise AttributeError(f"module {package!r} has no attribute {name!r}")

    def __dir__() -> list[str]:
        return names

    return names, __getattr__, __dir__

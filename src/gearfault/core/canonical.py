"""Canonical JSON: sorted keys, no whitespace, numpy scalars and arrays as plain numbers and lists.

The one serialisation of a config or a parameter set that is hashed into artefacts and passed to workflow rules:
equal contents give equal text.
"""

from __future__ import annotations

import json
from typing import Any

import numpy as np


def canonical_json(obj: Any) -> str:
    """JSON with sorted keys and no whitespace: the form that is hashed and compared.

    Parameters
    ----------
    obj : object
        Mappings, sequences, numbers, strings, numpy scalars and arrays (tuples become lists).

    Returns
    -------
    str
        The JSON text: keys sorted, separators ``,`` and ``:`` without spaces, numpy values as plain numbers
        and nested lists.

    Raises
    ------
    TypeError
        When ``obj`` holds an object JSON cannot represent (neither a JSON type nor a numpy scalar or array).

    Examples
    --------
    >>> canonical_json({"b": (1, 2), "a": np.float64(0.5)})
    '{"a":0.5,"b":[1,2]}'
    """
    return json.dumps(obj, sort_keys=True, separators=(",", ":"), default=_json_default)


def _json_default(o: Any) -> Any:
    if isinstance(o, np.integer | np.floating):
        return o.item()
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, tuple):
        return list(o)
    raise TypeError(f"cannot serialise {type(o).__name__} to JSON")

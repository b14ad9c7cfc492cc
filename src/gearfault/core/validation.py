"""Validation helpers that raise :class:`~gearfault.core.errors.InputError`.

They are called in ``__post_init__`` of the frozen parameter dataclasses and at
the top of public functions. Each message has the form
``"<name> = <value>: <what is valid>"`` so that a user can see at once which
parameter to fix.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Iterable
from typing import Any

import numpy as np

from gearfault.core.errors import InputError


def _fmt(value: Any) -> str:
    return repr(value)


def require_int(value: Any, name: str, *, minimum: int | None = None, maximum: int | None = None) -> int:
    """Return ``value`` as ``int`` if it is an integer (not bool) of at least ``minimum`` and at most ``maximum``."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        if isinstance(value, numbers.Real) and not isinstance(value, bool) and float(value).is_integer():
            value = int(value)
        else:
            kind = type(value).__name__
            raise InputError(
                f"{name} = {_fmt(value)} ({kind}): must be an integer"
                + (f" >= {minimum}" if minimum is not None else "")
            )
    value = int(value)
    if minimum is not None and value < minimum:
        raise InputError(f"{name} = {value}: must be an integer >= {minimum}")
    if maximum is not None and value > maximum:
        text = str(value) if len(str(value)) <= 20 else f"{str(value)[:6]}... ({len(str(value))} digits)"
        raise InputError(f"{name} = {text}: must be an integer <= {maximum}")
    return value


def require_real(value: Any, name: str) -> float:
    """Return ``value`` as a finite ``float``; strings and booleans are refused."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        kind = type(value).__name__
        raise InputError(f"{name} = {_fmt(value)} ({kind}): must be a finite real number")
    value = float(value)
    if not math.isfinite(value):
        raise InputError(f"{name} = {value}: must be finite")
    return value


def require_positive(value: Any, name: str) -> float:
    """Return ``value`` as ``float`` if it is finite and strictly positive."""
    value = require_real(value, name)
    if value <= 0.0:
        raise InputError(f"{name} = {value}: must be > 0")
    return value


def require_non_negative(value: Any, name: str) -> float:
    """Return ``value`` as ``float`` if it is finite and >= 0."""
    value = require_real(value, name)
    if value < 0.0:
        raise InputError(f"{name} = {value}: must be >= 0")
    return value


def require_in_open_interval(value: Any, name: str, low: float, high: float, *, unit: str = "") -> float:
    """Return ``value`` as ``float`` if ``low < value < high``."""
    value = require_real(value, name)
    if not (low < value < high):
        u = f" {unit}" if unit else ""
        raise InputError(f"{name} = {value:g}{u}: must lie in the open interval ({low:g}, {high:g}){u}")
    return value


def require_choice(value: Any, choices: Iterable[str], name: str) -> str:
    """Return ``value`` if it is one of ``choices``."""
    options = tuple(choices)
    if not isinstance(value, str) or value not in options:
        raise InputError(f"{name} = {_fmt(value)}: must be one of {', '.join(map(repr, options))}")
    return value


def require_bool(value: Any, name: str) -> bool:
    """Return ``value`` if it is a real ``bool`` (not 0/1, not a string)."""
    if not isinstance(value, bool):
        raise InputError(f"{name} = {_fmt(value)}: must be true or false")
    return value


def float_array(value: object, what: str, name: str) -> np.ndarray:
    """``value`` as a float array, or an :class:`InputError` saying that ``what`` of ``name`` are not numbers."""
    try:
        return np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise InputError(f"{name}: {what} are not numbers ({exc})") from None

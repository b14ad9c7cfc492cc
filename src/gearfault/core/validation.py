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

#: the deepest nesting of mappings and lists a config file (or ``--params``) may have; here, not in
#: :mod:`gearfault.io.config`, so that every job reads its JSON parameters without importing jsonschema
MAX_CONFIG_DEPTH = 16


def _fmt(value: Any) -> str:
    return repr(value)


def require_int(value: Any, name: str, *, minimum: int | None = None, maximum: int | None = None) -> int:
    """Return ``value`` as ``int`` if it is an integer (not bool) of at least ``minimum`` and at most ``maximum``.

    A real number with an integral value (``3.0``) is accepted and converted.

    Parameters
    ----------
    value : object
        The value to check.
    name : str
        The parameter's name, for the message.
    minimum, maximum : int, optional
        Inclusive bounds; None for no bound.

    Returns
    -------
    int
        ``value`` as a Python ``int``.

    Raises
    ------
    InputError
        When ``value`` is a bool, not a real number, a non-integral real, below ``minimum`` or above
        ``maximum``.
    """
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
    """Return ``value`` as a finite ``float``; strings and booleans are refused.

    Parameters
    ----------
    value : object
        Any real number (Python or numpy scalar).
    name : str
        The parameter's name, for the message.

    Returns
    -------
    float
        ``value`` converted to ``float``.

    Raises
    ------
    InputError
        When ``value`` is a bool, not a real number (a string, None, a complex, an array ...), or NaN or
        infinite.
    """
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        kind = type(value).__name__
        raise InputError(f"{name} = {_fmt(value)} ({kind}): must be a finite real number")
    value = float(value)
    if not math.isfinite(value):
        raise InputError(f"{name} = {value}: must be finite")
    return value


def require_positive(value: Any, name: str) -> float:
    """Return ``value`` as ``float`` if it is finite and strictly positive.

    Parameters
    ----------
    value, name
        As for :func:`require_real`.

    Returns
    -------
    float
        ``value``, > 0.

    Raises
    ------
    InputError
        When :func:`require_real` refuses ``value``, or it is zero or negative.
    """
    value = require_real(value, name)
    if value <= 0.0:
        raise InputError(f"{name} = {value}: must be > 0")
    return value


def require_non_negative(value: Any, name: str) -> float:
    """Return ``value`` as ``float`` if it is finite and >= 0.

    Parameters
    ----------
    value : object
        Checked by :func:`require_real` first.
    name : str
        Named in the message.

    Returns
    -------
    float
        ``value``, zero or positive.

    Raises
    ------
    InputError
        For a value :func:`require_real` refuses, or a negative one.
    """
    value = require_real(value, name)
    if value < 0.0:
        raise InputError(f"{name} = {value}: must be >= 0")
    return value


def require_in_open_interval(value: Any, name: str, low: float, high: float, *, unit: str = "") -> float:
    """Return ``value`` as ``float`` if ``low < value < high``.

    Parameters
    ----------
    value, name
        As for :func:`require_real`.
    low, high : float
        The open interval's bounds, in the unit of ``value``.
    unit : str
        Unit written after the numbers in the message (e.g. ``"deg"``); none by default.

    Returns
    -------
    float
        ``value``, strictly between ``low`` and ``high``.

    Raises
    ------
    InputError
        When :func:`require_real` refuses ``value``, or it lies outside the open interval (the bounds
        included).
    """
    value = require_real(value, name)
    if not (low < value < high):
        u = f" {unit}" if unit else ""
        raise InputError(f"{name} = {value:g}{u}: must lie in the open interval ({low:g}, {high:g}){u}")
    return value


def require_choice(value: Any, choices: Iterable[str], name: str) -> str:
    """Return ``value`` if it is one of ``choices``.

    Parameters
    ----------
    value : object
        The value to check; only a ``str`` can pass.
    choices : iterable of str
        The valid values, listed in the message.
    name : str
        The parameter's name, for the message.

    Returns
    -------
    str
        ``value`` unchanged.

    Raises
    ------
    InputError
        When ``value`` is not a string or not one of ``choices``.
    """
    options = tuple(choices)
    if not isinstance(value, str) or value not in options:
        raise InputError(f"{name} = {_fmt(value)}: must be one of {', '.join(map(repr, options))}")
    return value


def require_bool(value: Any, name: str) -> bool:
    """Return ``value`` if it is a real ``bool`` (not 0/1, not a string).

    Parameters
    ----------
    value : object
        The flag to check (``True`` or ``False``, e.g. read from a configuration file).
    name : str
        Its key, for the message.

    Returns
    -------
    bool
        ``value`` unchanged.

    Raises
    ------
    InputError
        When ``value`` is anything but ``True`` or ``False`` (numpy's ``bool_`` included).
    """
    if not isinstance(value, bool):
        raise InputError(f"{name} = {_fmt(value)}: must be true or false")
    return value


def float_array(value: object, what: str, name: str) -> np.ndarray:
    """``value`` as a float array, or an :class:`InputError` saying that ``what`` of ``name`` are not numbers.

    Only the conversion is checked: the array may have any shape and hold NaN or Inf (``None`` becomes NaN,
    a numeric string its number).

    Parameters
    ----------
    value : object
        Anything :func:`numpy.asarray` can turn into floats (array, list, scalar).
    what : str
        What the values are, for the message (e.g. ``"tacho pulse times"``).
    name : str
        Whose values they are, for the message (e.g. the recording's name).

    Returns
    -------
    ndarray
        ``value`` as a float array (not copied when it already is one).

    Raises
    ------
    InputError
        When numpy cannot convert ``value`` to floats (a non-numeric string, a ragged list ...).
    """
    try:
        return np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise InputError(f"{name}: {what} are not numbers ({exc})") from None

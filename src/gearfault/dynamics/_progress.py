"""A progress hook for the compiled integrators.

The numba kernels call :func:`tick` (through ``numba.objmode``) about a hundred times per run; it does
nothing unless a caller installed a callback with :func:`progress_hook`, so the science layer needs no
progress-bar package and the results do not depend on it (the hook only reads the step count).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager

_HOOK: list[Callable[[int, int], None] | None] = [None]


def tick(done: int, total: int) -> None:
    """Report ``done`` of ``total`` steps to the installed callback, if any."""
    cb = _HOOK[0]
    if cb is not None:
        cb(int(done), int(total))


@contextmanager
def progress_hook(callback: Callable[[int, int], None] | None) -> Iterator[None]:
    """Install ``callback(done_steps, total_steps)`` for the integrations run inside the block."""
    previous = _HOOK[0]
    _HOOK[0] = callback
    try:
        yield
    finally:
        _HOOK[0] = previous

"""Benchmark fixtures: ``GEARFAULT_BENCH_SLOWDOWN=module:function:seconds`` wraps one function with a sleep
before the benchmark modules import it, so a test can show that the regression gate fails on a slowed
function (the wrapper lives only in the process that set the variable)."""

from __future__ import annotations

import functools
import importlib
import os
import time


def _slow_down(spec: str) -> None:
    module, name, seconds = spec.rsplit(":", 2)
    mod = importlib.import_module(module)
    original = getattr(mod, name)
    delay = float(seconds)

    @functools.wraps(original)
    def slowed(*args, **kwargs):  # type: ignore[no-untyped-def]
        time.sleep(delay)
        return original(*args, **kwargs)

    setattr(mod, name, slowed)


if os.environ.get("GEARFAULT_BENCH_SLOWDOWN"):
    _slow_down(os.environ["GEARFAULT_BENCH_SLOWDOWN"])

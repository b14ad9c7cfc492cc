"""Benchmark fixtures: ``GEARFAULT_BENCH_SLOWDOWN=module:function:seconds`` wraps one function with a sleep
before the benchmark modules import it, so a test can show that the regression gate fails on a slowed
function (the wrapper lives only in the process that set the variable)."""

from __future__ import annotations

import functools
import importlib
import os
import time

import pytest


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


# ---------------------------------------------------------------- CPU steal
# On a virtual machine the hypervisor can give this guest's CPU time to other guests ("steal", the `st` column
# of vmstat): a benchmark then runs slower with no change in the code. Each benchmark records the fraction of
# the CPU time it wanted that was stolen while it ran, and the gate shows it beside a regression (benchmarks/gate.py).


def cpu_times() -> tuple[int, int] | None:
    """(steal, busy) jiffies of all CPUs since boot, from /proc/stat (busy: every state but idle and iowait, so
    that an idle second CPU does not dilute the steal a single-threaded benchmark suffers); None off Linux."""
    try:
        with open("/proc/stat", encoding="ascii") as f:
            fields = f.readline().split()
    except OSError:
        return None
    if fields[:1] != ["cpu"] or len(fields) < 9:
        return None
    values = [int(v) for v in fields[1:9]]  # user nice system idle iowait irq softirq steal (guest is in user)
    return values[7], sum(values) - values[3] - values[4]


def steal_fraction(before: tuple[int, int] | None, after: tuple[int, int] | None) -> float | None:
    if before is None or after is None or after[1] <= before[1]:
        return None
    return (after[0] - before[0]) / (after[1] - before[1])


@pytest.fixture(autouse=True)
def _record_cpu_steal(request):
    if "benchmark" not in request.fixturenames:
        yield
        return
    bench = request.getfixturevalue("benchmark")
    before = cpu_times()
    yield
    frac = steal_fraction(before, cpu_times())
    if frac is not None and not bench.disabled:
        bench.extra_info["cpu_steal_fraction"] = round(frac, 4)


_SESSION_START = cpu_times()


def pytest_benchmark_update_machine_info(config, machine_info):
    frac = steal_fraction(_SESSION_START, cpu_times())
    if frac is not None:
        machine_info["cpu_steal_fraction"] = round(frac, 4)

"""Progress of the long stages: a tqdm bar on a terminal, and log lines in a job's log everywhere else.

Snakemake runs every job with its output redirected to ``logs/...``, where a bar would be a single line rewritten
in place (or nothing: tqdm turns itself off without a terminal). There the stages log a line at most every
:data:`INTERVAL_S` seconds (``GEARFAULT_PROGRESS_INTERVAL_S``, default 15) and one when the work ends, so that
``tail -f logs/fstar/healthy_model.log`` shows it move::

    gearfault.progress INFO APD healthy: 12/40 removals (30 %), 1.6 removals/s, about 0:00:18 left

The lines go through :mod:`logging` (logger ``gearfault.progress``, level INFO, which ``gearfault -v`` shows);
a stage that is asked to be quiet passes ``enabled=False``.
"""

from __future__ import annotations

import datetime
import logging
import os
import sys
import time
from collections.abc import Callable, Iterable, Iterator
from contextlib import contextmanager
from typing import Any, TypeVar

from tqdm import tqdm

from gearfault.dynamics._progress import progress_hook

T = TypeVar("T")

log = logging.getLogger("gearfault.progress")


def _interval_s() -> float:
    raw = os.environ.get("GEARFAULT_PROGRESS_INTERVAL_S", "15")
    try:
        value = float(raw)
    except ValueError:
        value = 15.0
    return value if value > 0 else 15.0


#: Seconds between two progress lines in a log (``GEARFAULT_PROGRESS_INTERVAL_S`` overrides it per process).
INTERVAL_S: float = _interval_s()


def _on_terminal() -> bool:
    try:
        return sys.stderr.isatty()
    except (AttributeError, ValueError):
        return False


class Progress:
    """How far a long loop has got: a tqdm bar on a terminal, else a log line every :data:`INTERVAL_S` seconds.

    Parameters
    ----------
    desc : str
        What is being done, e.g. ``"BIC grid healthy"``.
    unit : str
        What one step counts, e.g. ``"record"``.
    total : int, optional
        Steps in all, if known now (:meth:`update` may set it later).
    enabled : bool, optional
        ``False``: silent; ``None`` (default): a bar on a terminal, log lines elsewhere; ``True``: the same.
    interval_s : float, optional
        Seconds between log lines (default :data:`INTERVAL_S`).
    clock : callable, optional
        The clock (``time.monotonic``); tests pass their own.
    """

    def __init__(
        self,
        desc: str,
        unit: str = "step",
        *,
        total: int | None = None,
        enabled: bool | None = None,
        interval_s: float | None = None,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        self.desc, self.unit, self.total = desc, unit, total
        self.done = 0
        self._clock = clock
        self._interval = INTERVAL_S if interval_s is None else float(interval_s)
        self._start = self._last = clock()
        self._silent = enabled is False
        self._bar: Any = None
        if not self._silent and _on_terminal():
            self._bar = tqdm(total=total or 1, desc=desc, unit=unit, leave=False, mininterval=1.0)

    def update(self, done: int, total: int | None = None) -> None:
        """Set how many steps are done (and the total, if it changed), and report when it is time.

        Parameters
        ----------
        done : int
            Steps done so far.
        total : int, optional
            Steps in all.
        """
        self.done = int(done)
        if total is not None:
            self.total = int(total)
        if self._silent:
            return
        if self._bar is not None:
            self._bar.total = self.total or 1
            self._bar.n = self.done
            self._bar.refresh()
            return
        now = self._clock()
        if now - self._last >= self._interval:
            self._last = now
            log.info("%s", self.line(now))

    def line(self, now: float | None = None, *, final: bool = False) -> str:
        """The progress line: done of total, percent, rate and the time left (or, at the end, the time taken).

        Parameters
        ----------
        now : float, optional
            The clock's reading (default: now).
        final : bool
            The closing line: says how long the work took, also when the last report fell a few steps short of
            the total (an integrator reports about a hundred times a run).

        Returns
        -------
        str
            E.g. ``"APD healthy: 12/40 removals (30 %), 1.6 removals/s, about 0:00:18 left"``.
        """
        elapsed = max((self._clock() if now is None else now) - self._start, 1e-9)
        rate = self.done / elapsed
        units = self.unit if self.unit.endswith("s") else f"{self.unit}s"
        if self.total:
            text = f"{self.desc}: {self.done}/{self.total} {units} ({100.0 * self.done / self.total:.0f} %)"
        else:
            text = f"{self.desc}: {self.done} {units}"
        text += f", {rate:.3g} {units}/s"
        if final or (self.total and self.done >= self.total):
            text += f", done in {datetime.timedelta(seconds=round(elapsed))}"
        elif self.total and 0 < self.done < self.total and rate > 0:
            left = datetime.timedelta(seconds=round((self.total - self.done) / rate))
            text += f", about {left} left"
        return text

    def close(self) -> None:
        """End the report: close the bar, or log the final line."""
        if self._bar is not None:
            self._bar.close()
            self._bar = None
        elif not self._silent and self.done:
            log.info("%s", self.line(final=True))
        self._silent = True

    def __enter__(self) -> Progress:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def progress_bar(desc: str, unit: str = "step") -> tuple[Progress, Callable[[int, int], None]]:
    """A :class:`Progress` and its ``update(done, total)`` callback, for the science layer's progress hooks.

    Parameters
    ----------
    desc : str
        What is being done.
    unit : str
        What one step counts (default ``"step"``).

    Returns
    -------
    bar : Progress
        Use it as a context manager to end the report.
    update : callable
        ``update(done, total)``.
    """
    bar = Progress(desc, unit)
    return bar, bar.update


def progress_iter(
    items: Iterable[T], desc: str, unit: str = "step", *, total: int | None = None, enabled: bool | None = None
) -> Iterator[T]:
    """Iterate over ``items``, reporting progress as :class:`Progress` does.

    Parameters
    ----------
    items : iterable
        What to iterate over.
    desc : str
        What is being done.
    unit : str
        What one item is.
    total : int, optional
        How many items (default ``len(items)`` when it has one).
    enabled : bool, optional
        ``False`` for silence (see :class:`Progress`).

    Yields
    ------
    object
        The items, in order.
    """
    if total is None and hasattr(items, "__len__"):
        total = len(items)  # type: ignore[arg-type]
    with Progress(desc, unit, total=total, enabled=enabled) as p:
        for i, item in enumerate(items):
            yield item
            p.update(i + 1)


@contextmanager
def integration_progress(desc: str) -> Iterator[None]:
    """Progress over the time steps of every integration run inside the block.

    Parameters
    ----------
    desc : str
        What is being integrated.

    Yields
    ------
    None
        While the block runs, the integrators report their steps.
    """
    bar, update = progress_bar(desc)
    with bar, progress_hook(update):
        yield

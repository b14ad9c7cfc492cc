"""Progress bars of the long stages: on a terminal only (tqdm's ``disable=None``), so CI logs and
Snakemake job logs stay quiet."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager

from tqdm import tqdm

from gearfault.dynamics._progress import progress_hook


def progress_bar(desc: str, unit: str = "step") -> tuple[tqdm, Callable[[int, int], None]]:
    """A bar and its ``update(done, total)`` callback.

    Parameters
    ----------
    desc : str
        The bar's label.
    unit : str
        What one step counts (default ``"step"``).

    Returns
    -------
    bar : tqdm.tqdm
        The bar (disabled off a terminal); use it as a context manager to close it.
    update : callable
        ``update(done, total)`` sets the bar's position and total and redraws it.
    """
    bar = tqdm(total=1, desc=desc, unit=unit, leave=False, mininterval=1.0, disable=None)

    def update(done: int, total: int) -> None:
        bar.total = total
        bar.n = done
        bar.refresh()

    return bar, update


@contextmanager
def integration_progress(desc: str) -> Iterator[None]:
    """A bar over the time steps of every integration run inside the block.

    Parameters
    ----------
    desc : str
        The bar's label.

    Yields
    ------
    None
        While the block runs, the integrators report their steps to the bar.
    """
    bar, update = progress_bar(desc)
    with bar, progress_hook(update):
        yield

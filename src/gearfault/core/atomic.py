"""Atomic file creation: write to a temporary file beside the target, then rename."""

from __future__ import annotations

import contextlib
import os
import re
import socket
import tempfile
from collections.abc import Iterator
from pathlib import Path


@contextlib.contextmanager
def atomic_path(target: str | os.PathLike[str]) -> Iterator[Path]:
    """Yield a temporary path in the target's folder; on success fsync and rename it onto ``target``.

    On any exception (including KeyboardInterrupt) the temporary file is
    removed and ``target`` is left untouched, so a failed or killed job never
    leaves a partial file under the final name. The file gets the usual
    permissions (0666 minus the umask), not mkstemp's 0600.

    A process killed with SIGKILL cannot clean up: its temporary file is named after the host and the
    process id (``.{stem}.{host}.{pid}.*{suffix}.tmp``), and the next write of the same target removes the
    temporary files of processes of this host that no longer exist.

    Parameters
    ----------
    target : str or os.PathLike
        The final file; its folder is created if missing.

    Yields
    ------
    pathlib.Path
        An empty temporary file (made by :func:`temporary_path`) to write to; the ``with`` block must leave
        the complete content in it. If the block writes nothing, ``target`` becomes an empty file.

    Raises
    ------
    BaseException
        Whatever the ``with`` block raised, re-raised after the temporary file is removed.
    """
    target = Path(target)
    tmp = temporary_path(target)
    try:
        yield tmp
        with open(tmp, "rb+") as fh:
            os.fsync(fh.fileno())
        os.replace(tmp, target)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            tmp.unlink()
        raise


def temporary_path(target: str | os.PathLike[str]) -> Path:
    """A new empty temporary file beside ``target`` (its folder is created), after removing stale ones.

    The stale ones are those :func:`remove_stale_temporaries` finds. The file is named
    ``.{stem}.{host}.{pid}.<random>{suffix}.tmp`` and has the permissions 0666 minus the umask.

    Parameters
    ----------
    target : str or os.PathLike
        The file the temporary one will replace.

    Returns
    -------
    pathlib.Path
        Path of the new, empty temporary file, in ``target``'s folder.
    """
    target = Path(target)
    target.parent.mkdir(parents=True, exist_ok=True)
    remove_stale_temporaries(target)
    fd, name = tempfile.mkstemp(
        prefix=f".{target.stem}.{_host()}.{os.getpid()}.", suffix=f"{target.suffix}.tmp", dir=target.parent
    )
    os.close(fd)
    # the usual permissions (0666 minus the umask), not mkstemp's 0600, whoever renames the file
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(name, 0o666 & ~umask)
    return Path(name)


def _host() -> str:
    return re.sub(r"[^A-Za-z0-9_-]", "_", socket.gethostname()) or "host"


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # another user's live process
        return True
    return True


def remove_stale_temporaries(target: str | os.PathLike[str]) -> list[Path]:
    """Remove the temporary files that dead processes of this host left for ``target``; returns them.

    A temporary file of ``target`` written on this host is removed when the process id in its name is not
    this process's and no such process exists any more. Files of other hosts are left alone.

    Parameters
    ----------
    target : str or os.PathLike
        The file whose temporaries are looked for in its folder.

    Returns
    -------
    list of pathlib.Path
        The files removed; empty when there were none, or when ``target``'s folder does not exist.
    """
    target = Path(target)
    pattern = re.compile(
        rf"^\.{re.escape(target.stem)}\.{re.escape(_host())}\.(\d+)\..*{re.escape(target.suffix)}\.tmp$"
    )
    removed = []
    if not target.parent.is_dir():
        return removed
    for p in target.parent.iterdir():
        m = pattern.match(p.name)
        if m and int(m.group(1)) != os.getpid() and not _alive(int(m.group(1))):
            with contextlib.suppress(FileNotFoundError):
                p.unlink()
                removed.append(p)
    return removed


def write_text_atomic(target: str | os.PathLike[str], lines: list[str]) -> Path:
    """Write ``lines`` (joined by newlines, with a final newline) to ``target`` as UTF-8, atomically.

    Parameters
    ----------
    target : str or os.PathLike
        The file to write (replaced if it exists; its folder is created), through :func:`atomic_path`.
    lines : list of str
        The lines, without their newlines.

    Returns
    -------
    pathlib.Path
        ``target``.
    """
    with atomic_path(target) as tmp:
        tmp.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return Path(target)

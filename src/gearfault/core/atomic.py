"""Atomic file creation: write to a temporary file beside the target, then rename."""

from __future__ import annotations

import contextlib
import errno
import os
import re
import socket
import stat
import tempfile
from collections.abc import Iterator
from pathlib import Path

from gearfault.core.errors import ArtefactError

#: errors of the file system a user can cause and fix (no space, read-only, no permission, name too long, ...)
_WRITE_ERRNOS = {errno.ENOSPC, errno.EROFS, errno.EACCES, errno.EPERM, errno.ENAMETOOLONG, errno.EDQUOT, errno.ELOOP}
_WRITE_ERRNOS |= {errno.ENOTDIR, errno.EEXIST, errno.EISDIR, errno.EFBIG}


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
    ArtefactError
        ``target`` exists and is not a regular file (a folder, a device, a FIFO), or the file system refused
        the write (no space left, read-only, no permission, a name too long, a symlink loop), naming the path
        and the cause.
    BaseException
        Whatever else the ``with`` block raised, re-raised after the temporary file is removed.
    """
    target = Path(target)
    tmp = temporary_path(target)
    try:
        yield tmp
        with open(tmp, "rb+") as fh:
            os.fsync(fh.fileno())
        os.replace(tmp, target)
    except BaseException as exc:
        with contextlib.suppress(OSError):
            tmp.unlink()
        if isinstance(exc, OSError) and not isinstance(exc, ArtefactError) and exc.errno in _WRITE_ERRNOS:
            raise _write_error(target, exc) from None
        raise


def library_write_error(target: str | os.PathLike[str], tmp: Path, exc: Exception) -> ArtefactError | None:
    """The one-line error for a write a library refused without an errno (netCDF's "NetCDF: HDF error"), by
    finding the file system's cause: a full disk, a file-size limit (``ulimit -f``) or a folder without write
    permission; None when none of them is the cause.

    Parameters
    ----------
    target : str or os.PathLike
        The final file, for the message.
    tmp : pathlib.Path
        The temporary file that was being written.
    exc : Exception
        What the library raised.

    Returns
    -------
    ArtefactError or None
        The error naming the path, the cause and the fix.
    """
    import resource
    import shutil

    target = Path(target)
    folder = tmp.parent
    try:
        free = shutil.disk_usage(folder).free
    except OSError:
        free = None
    written = tmp.stat().st_size if tmp.exists() else 0
    soft, _hard = resource.getrlimit(resource.RLIMIT_FSIZE)
    if soft != resource.RLIM_INFINITY and written >= soft - (1 << 16):
        return _write_error(target, OSError(errno.EFBIG, os.strerror(errno.EFBIG)))
    if free is not None and free < (1 << 20):  # under 1 MiB left: the disk filled while the file was written
        return _write_error(target, OSError(errno.ENOSPC, os.strerror(errno.ENOSPC)))
    if not os.access(folder, os.W_OK):
        return _write_error(target, OSError(errno.EACCES, os.strerror(errno.EACCES)))
    return None


def _write_error(target: Path, exc: OSError) -> ArtefactError:
    """The one-line error for a write the file system refused."""
    fix = {
        errno.EFBIG: "the file would exceed this process's file-size limit (ulimit -f): raise it or write less",
        errno.ENOSPC: "free some space or write elsewhere",
        errno.EDQUOT: "free some of your quota or write elsewhere",
        errno.EROFS: "the file system is read-only: write elsewhere",
        errno.ENAMETOOLONG: "shorten the file or folder name",
        errno.ELOOP: "a symbolic link on the path points back at itself: fix or remove it",
    }.get(exc.errno or 0, "check the folder's permissions or write elsewhere")
    return ArtefactError(f"{target}: cannot write the output ({os.strerror(exc.errno or 0)}); {fix}")


def check_output_target(target: str | os.PathLike[str]) -> Path:
    """Refuse an output path that exists and is not a regular file: writing would replace a folder's entry,
    a device node or a FIFO.

    Parameters
    ----------
    target : str or os.PathLike
        The output file.

    Returns
    -------
    pathlib.Path
        ``target`` as a path.

    Raises
    ------
    ArtefactError
        Naming the path and what it is.
    """
    target = Path(target)
    try:
        mode = os.stat(target).st_mode
    except FileNotFoundError:
        return target  # new file (or a dangling symlink, which the rename replaces)
    except OSError as exc:
        raise _write_error(target, exc) from None
    if not stat.S_ISREG(mode):
        raise ArtefactError(
            f"{target}: the output path is {file_kind(mode)}, not a regular file; give a file path to write"
        )
    return target


def file_kind(mode: int) -> str:
    """What a path is, from its ``st_mode``: "a regular file", "a folder", "a device", "a FIFO", "a socket".

    Parameters
    ----------
    mode : int
        ``os.stat(path).st_mode``.

    Returns
    -------
    str
        The kind, with its article, for messages.
    """
    if stat.S_ISREG(mode):
        return "a regular file"
    if stat.S_ISDIR(mode):
        return "a folder"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISFIFO(mode):
        return "a FIFO"
    return "a socket" if stat.S_ISSOCK(mode) else "not a regular file"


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

    Raises
    ------
    ArtefactError
        As :func:`check_output_target`, or when the folder cannot be created or written.
    """
    target = check_output_target(target)
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        remove_stale_temporaries(target)
        fd, name = tempfile.mkstemp(
            prefix=f".{target.stem}.{_host()}.{os.getpid()}.", suffix=f"{target.suffix}.tmp", dir=target.parent
        )
    except OSError as exc:
        if exc.errno in _WRITE_ERRNOS:
            raise _write_error(target, exc) from None
        raise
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

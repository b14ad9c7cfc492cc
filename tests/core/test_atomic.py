"""Atomic writes: a SIGKILLed writer leaves only a temporary file, which the next write of the target removes."""

from __future__ import annotations

import errno
import os
import signal
import subprocess
import sys
import time

import pytest

from gearfault.core.atomic import atomic_path, remove_stale_temporaries, temporary_path
from gearfault.core.errors import ArtefactError
from tests.limits import HUNG_S

WRITER = """
import sys, time
from gearfault.core.atomic import atomic_path
with atomic_path(sys.argv[1]) as tmp:
    tmp.write_bytes(b"partial")
    print(tmp, flush=True)
    time.sleep(60)
"""


def test_killed_writer_leaves_no_target_and_its_temporary_is_cleaned(tmp_path):
    target = tmp_path / "out" / "artefact.nc"
    proc = subprocess.Popen([sys.executable, "-c", WRITER, str(target)], stdout=subprocess.PIPE, text=True)
    tmp = proc.stdout.readline().strip()
    assert tmp and os.path.exists(tmp)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait(timeout=HUNG_S)
    assert not target.exists()  # nothing under the final name
    assert os.path.exists(tmp)  # SIGKILL: no cleanup possible
    with atomic_path(target) as new:
        new.write_bytes(b"complete")
    assert target.read_bytes() == b"complete"
    assert sorted(p.name for p in target.parent.iterdir()) == ["artefact.nc"]


def test_live_writers_temporaries_are_kept(tmp_path):
    target = tmp_path / "a.rrd"
    mine = temporary_path(target)  # this process is alive: its file stays
    sleeper = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(30)"])
    try:
        other = mine.with_name(mine.name.replace(f".{os.getpid()}.", f".{sleeper.pid}."))
        other.write_bytes(b"x")
        assert remove_stale_temporaries(target) == []
        assert mine.exists() and other.exists()
    finally:
        sleeper.kill()
        sleeper.wait()
    time.sleep(0.05)
    assert remove_stale_temporaries(target) == [other]
    assert mine.exists()


def test_failure_inside_removes_the_temporary(tmp_path):
    target = tmp_path / "b.nc"
    with pytest.raises(RuntimeError), atomic_path(target) as tmp:
        tmp.write_bytes(b"half")
        raise RuntimeError("boom")
    assert list(tmp_path.iterdir()) == []


def test_files_get_the_usual_permissions_not_mkstemps(tmp_path):
    umask = os.umask(0o022)
    try:
        with atomic_path(tmp_path / "c.nc") as tmp:
            tmp.write_bytes(b"x")
        bare = temporary_path(tmp_path / "d.rrd")  # what the Rerun recorder writes to, then renames
    finally:
        os.umask(umask)
    assert (tmp_path / "c.nc").stat().st_mode & 0o777 == 0o644
    assert bare.stat().st_mode & 0o777 == 0o644


@pytest.mark.parametrize(
    ("code", "fix"),
    [(errno.ENOSPC, "free some space"), (errno.EROFS, "read-only"), (errno.EACCES, "permissions")],
)
def test_a_refused_write_is_one_error_naming_the_path_and_leaves_nothing(tmp_path, code, fix):
    """A full disk, a read-only file system or a folder without write permission (which root, as in CI, does
    not meet) raised inside the write: ArtefactError with the cause and the fix, no temporary, no target."""
    target = tmp_path / "artefact.nc"
    with pytest.raises(ArtefactError) as info:
        with atomic_path(target) as tmp:
            tmp.write_bytes(b"half")
            raise OSError(code, os.strerror(code))
    assert str(info.value).startswith(f"{target}: cannot write the output ({os.strerror(code)})")
    assert fix in str(info.value)
    assert list(tmp_path.iterdir()) == []


def test_an_error_that_is_not_the_file_systems_passes_through(tmp_path):
    with pytest.raises(KeyError):
        with atomic_path(tmp_path / "a.nc"):
            raise KeyError("x")
    assert list(tmp_path.iterdir()) == []

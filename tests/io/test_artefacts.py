"""Artefact I/O: CF attributes, provenance, byte reproducibility, atomic writes, refusal of bad files."""

import hashlib
import json
import shutil
import subprocess

import numpy as np
import pytest
import xarray as xr

from gearfault.core.errors import ArtefactError
from gearfault.io.artefacts import config_sha256, read_artefact, source_commit, write_artefact


def _ds():
    t = np.arange(5000) / 1000.0
    return xr.Dataset(
        {"x": ("time", np.sin(t), {"units": "m s-2"}), "flag": ("time", (t > 1).astype(np.int8), {"units": "1"})},
        coords={"time": ("time", t, {"units": "s"})},
    )


def test_roundtrip_and_attributes(tmp_path):
    cfg = {"b": 2, "a": [1, 2]}
    p = write_artefact(_ds(), tmp_path / "a.nc", schema="test/1", config=cfg, title="t")
    ds = read_artefact(p, schema="test/1")
    assert ds.attrs["Conventions"] == "CF-1.11"
    assert json.loads(ds.attrs["config_json"]) == cfg
    assert ds.attrs["config_sha256"] == config_sha256(cfg)
    assert ds.attrs["config_sha256"] == hashlib.sha256(b'{"a":[1,2],"b":2}').hexdigest()
    versions = json.loads(ds.attrs["software_versions"])
    assert {"numpy", "xarray", "gearfault"} <= set(versions)
    assert ds.attrs["git_commit"]
    assert ds["x"].attrs["units"] == "m s-2"
    xr.testing.assert_identical(ds[["x"]].drop_attrs(), _ds()[["x"]].drop_attrs())


@pytest.mark.skipif(shutil.which("git") is None, reason="needs git")
def test_git_commit_says_dirty_when_src_is_modified_from_any_subfolder(tmp_path):
    """Provenance names the commit, and "-dirty" once a tracked file under src/ changes, asked from deep inside
    src/ as the installed package does (a bare "src" pathspec is relative to the asking folder and never matched)."""
    repo, pkg = tmp_path / "repo", tmp_path / "repo" / "src" / "pkg" / "io"
    pkg.mkdir(parents=True)
    (pkg / "m.py").write_text("x = 1\n")
    (repo / "README").write_text("r\n")
    env = {"GIT_AUTHOR_NAME": "t", "GIT_AUTHOR_EMAIL": "t@t", "GIT_COMMITTER_NAME": "t", "GIT_COMMITTER_EMAIL": "t@t"}

    def git(*args):
        return subprocess.run(["git", *args], cwd=repo, check=True, capture_output=True, text=True, env=env).stdout

    git("init", "-q")
    git("add", ".")
    git("commit", "-q", "-m", "c")
    sha = git("rev-parse", "HEAD").strip()
    assert source_commit(pkg) == sha
    (repo / "README").write_text("changed outside src\n")
    assert source_commit(pkg) == sha
    (pkg / "m.py").write_text("x = 20\n")  # another size: git cannot take it for racily clean
    assert source_commit(pkg) == sha + "-dirty"
    assert source_commit(tmp_path) == "unknown"


def test_byte_identical(tmp_path):
    """No wall-clock timestamps: equal inputs give byte-identical files."""
    a = write_artefact(_ds(), tmp_path / "a.nc", schema="test/1", config={"k": 1}, title="t")
    b = write_artefact(_ds(), tmp_path / "b.nc", schema="test/1", config={"k": 1}, title="t")
    assert a.read_bytes() == b.read_bytes()


def test_units_required(tmp_path):
    ds = _ds()
    ds["y"] = ("time", np.zeros(5000))
    with pytest.raises(ArtefactError, match="without a 'units' attribute: y"):
        write_artefact(ds, tmp_path / "a.nc", schema="test/1", config={}, title="t")
    assert not list(tmp_path.iterdir())


def test_failed_write_leaves_nothing(tmp_path, monkeypatch):
    target = tmp_path / "a.nc"
    target.write_bytes(b"old complete artefact")

    def boom(self, path, **kw):
        with open(path, "wb") as fh:
            fh.write(b"partial")
        raise KeyboardInterrupt  # as if the job were killed mid-write

    monkeypatch.setattr(xr.Dataset, "to_netcdf", boom)
    with pytest.raises(KeyboardInterrupt):
        write_artefact(_ds(), target, schema="test/1", config={}, title="t")
    assert target.read_bytes() == b"old complete artefact"
    assert [p.name for p in tmp_path.iterdir()] == ["a.nc"]


@pytest.mark.badinput
def test_missing_file(tmp_path):
    with pytest.raises(ArtefactError, match=r"nope\.nc: artefact not found"):
        read_artefact(tmp_path / "nope.nc")


@pytest.mark.badinput
def test_corrupt_file(tmp_path):
    p = write_artefact(_ds(), tmp_path / "a.nc", schema="test/1", config={}, title="t")
    data = p.read_bytes()
    p.write_bytes(data[: len(data) // 3])
    with pytest.raises(ArtefactError, match=r"a\.nc: not a readable netCDF file"):
        read_artefact(p)


@pytest.mark.badinput
def test_not_netcdf(tmp_path):
    p = tmp_path / "x.nc"
    p.write_text("hello")
    with pytest.raises(ArtefactError, match="not a readable netCDF file"):
        read_artefact(p)


@pytest.mark.badinput
def test_foreign_netcdf(tmp_path):
    p = tmp_path / "foreign.nc"
    _ds().to_netcdf(p)
    with pytest.raises(ArtefactError, match="not a gearfault artefact"):
        read_artefact(p)


@pytest.mark.badinput
def test_wrong_schema(tmp_path):
    p = write_artefact(_ds(), tmp_path / "a.nc", schema="test/1", config={}, title="t")
    with pytest.raises(ArtefactError, match="schema 'test/1', expected 'other/2'"):
        read_artefact(p, schema="other/2")


def test_a_flipped_bit_in_a_variable_is_refused_on_read(tmp_path):
    """Every numeric variable carries HDF5's Fletcher-32 checksum: one changed byte in the middle of a variable's
    data (small enough to be stored uncompressed, so the change would otherwise read back as a wrong value) makes
    the read fail with an ArtefactError naming the file, where it would have returned the altered number."""
    values = np.full(1000, 1.2345678901234567)
    ds = xr.Dataset({"x": ("n", values, {"units": "1"})})
    p = write_artefact(ds, tmp_path / "a.nc", schema="test/1", config={}, title="t")
    raw = bytearray(p.read_bytes())
    at = raw.find(values[:8].tobytes())
    assert at > 0, "the variable's bytes are not stored as written"
    raw[at + 4000] ^= 0x01
    bad = tmp_path / "flipped.nc"
    bad.write_bytes(bytes(raw))
    assert read_artefact(p)["x"].values.tolist() == values.tolist()
    with pytest.raises(ArtefactError, match=str(bad)):
        read_artefact(bad)

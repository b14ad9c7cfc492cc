"""badinput: the command line prints one-line errors (exit 2) and no traceback unless --debug."""

import json
import subprocess
import sys

import pytest

from gearfault.cli import main
from gearfault.core.errors import ConfigError
from tests.limits import HUNG_S

pytestmark = pytest.mark.badinput


def _run(*args):
    return subprocess.run([sys.executable, "-m", "gearfault", *args], capture_output=True, text=True, timeout=HUNG_S)


def test_bad_params_one_line(tmp_path):
    params = {"gearsets": {}, "modal_table": {"model": {"mass_sun_kg": -1.0}}}
    r = _run("modal-table", "--params", json.dumps(params), "--out", str(tmp_path / "m.nc"))
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1, r.stderr
    assert "modal_table.model.mass_sun_kg" in lines[0] and "-1.0" in lines[0] and "must be > 0" in lines[0]
    assert "Traceback" not in r.stderr
    assert not (tmp_path / "m.nc").exists()


def test_debug_shows_traceback(tmp_path):
    params = {"gearsets": {}, "modal_table": {"n_planets": [2]}}
    r = _run("--debug", "modal-table", "--params", json.dumps(params), "--out", str(tmp_path / "m.nc"))
    assert r.returncode != 0
    assert "Traceback" in r.stderr


def test_invalid_json(capsys, tmp_path):
    assert main(["kinematics", "--params", "{not json", "--out", str(tmp_path / "k.nc")]) == 2
    err = capsys.readouterr().err
    assert "--params is not valid JSON" in err


def test_missing_artefact(capsys, tmp_path):
    rc = main(
        [
            "figure-modes",
            "--input",
            str(tmp_path / "none.nc"),
            "--n-planets",
            "3",
            "--out",
            str(tmp_path / "f.png"),
            "--params",
            "{}",
        ]
    )
    assert rc == 2
    assert "none.nc: artefact not found" in capsys.readouterr().err


def test_validate_config(capsys, repo):
    assert main(["validate-config", str(repo / "config/config.yaml"), str(repo / ".test/config/config.yaml")]) == 0
    assert "valid" in capsys.readouterr().out


def test_validate_config_reads_the_manifest_headers(tmp_path, capsys, caplog):
    """validate-config lists every recording from its header (format, rate, length, speed reference) and warns when
    tacho-referenced and nominal-speed records would be compared."""
    import logging

    import numpy as np

    from gearfault.io.readers import write_recording
    from gearfault.signals.recording import Recording

    fs = 25600.0
    t = np.arange(int(2 * fs)) / fs
    paths = {}
    for name in ("base", "later"):
        p = tmp_path / f"{name}.h5"
        tacho = ((t * 6.0) % 1.0 < 0.1).astype(float)
        write_recording(Recording(np.sin(2 * np.pi * 438 * t), fs, "acc", "m s-2", str(p), tacho=tacho), p)
        paths[name] = p
    cfg = tmp_path / "own.yaml"
    cfg.write_text(
        "measured:\n  source: recordings\n  conditions: [base, later]\n"
        f"  data_folders: [{tmp_path}]\n  recordings:\n"
        f"    base: {{path: {paths['base']}, channel: acc, tacho_channel: tacho, tacho_shaft: carrier}}\n"
        f"    later: {{path: {paths['later']}, channel: acc, nominal_speed_hz: 6.0}}\n"
    )
    with caplog.at_level(logging.WARNING, logger="gearfault.io.config"):
        assert main(["validate-config", str(cfg)]) == 0
    out = capsys.readouterr().out
    assert f"base: {paths['base']} (hdf5, 25600 Hz, 2 s, tacho (carrier, 1 pulses/rev))" in out
    assert f"later: {paths['later']} (hdf5, 25600 Hz, 2 s, nominal speed)" in out
    assert "later have a nominal speed only, the others a tacho" in caplog.text


def test_a_json_params_file_is_read_as_json(tmp_path):
    """The rules pass parameters as .json files: read as JSON, 4e-06 stays a number (YAML 1.1 reads it as text)."""
    import argparse

    from gearfault.cli import _params

    p = tmp_path / "p.json"
    p.write_text('{"spur": {"convergence_steps_s": [4e-06, 2e-06]}}')
    assert _params(argparse.Namespace(params_file=str(p), params=None)) == {
        "spur": {"convergence_steps_s": [4e-06, 2e-06]}
    }
    p.write_text('{"a": 1, "a": 2}')
    with pytest.raises(ConfigError, match=f"--params-file {p} gives the key 'a' twice"):
        _params(argparse.Namespace(params_file=str(p), params=None))

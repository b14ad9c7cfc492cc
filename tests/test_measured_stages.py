"""workflow-level (no Snakemake) + badinput: the measured-data stages on the synthetic rig and on a manifest."""

import numpy as np
import pytest

from gearfault.core.errors import ConfigError
from gearfault.io.artefacts import read_artefact
from gearfault.io.config import load_yaml
from gearfault.io.readers import write_recording
from gearfault.rig import simulate_recording
from gearfault.stages.measured import run_cwt, run_recording, run_spectra, run_tsa


@pytest.fixture(scope="module")
def gearsets(repo):
    return load_yaml(repo / "config/config.yaml")["gearsets"]


def test_manifest_recordings_run_through_the_same_stages(tmp_path, gearsets):
    """A recording file named in the manifest replaces the synthetic rig with nothing else changed."""
    rec = simulate_recording(condition="severe_pitting", duration_s=1.2, rng=np.random.default_rng(2))
    path = write_recording(rec, tmp_path / "run7.h5")
    cfg = {
        "gearsets": gearsets,
        "measured": {
            "source": "recordings",
            "conditions": ["run7"],
            "long_average_revs": 2,
            "samples_per_rev": 2048,
            "recordings": {"run7": {"path": str(path), "channel": "ring_top", "tacho_channel": "tacho"}},
        },
    }
    r = run_recording(cfg, "run7", tmp_path / "rig.nc")
    t = run_tsa(cfg, r, tmp_path / "tsa.nc")
    s = run_spectra(cfg, t, tmp_path / "spectra.nc")
    run_cwt(cfg, t, tmp_path / "cwt.nc")
    rig = read_artefact(r)
    assert int(rig.attrs["synthetic"]) == 0 and rig.attrs["source_file"] == str(path)
    spec = read_artefact(s)
    assert float(spec["order_spectrum"].sel(order=72)) > 100 * float(spec["order_spectrum"].sel(order=73))


@pytest.mark.badinput
def test_missing_manifest_entry_and_unknown_condition(tmp_path, gearsets):
    cfg = {"gearsets": gearsets, "measured": {"source": "recordings", "conditions": ["run1"]}}
    with pytest.raises(ConfigError, match="'measured.recordings' has no entry for condition 'run1'"):
        run_recording(cfg, "run1", tmp_path / "r.nc")
    cfg = {"gearsets": gearsets, "measured": {"conditions": ["broken_shaft"]}}
    with pytest.raises(ConfigError, match="the synthetic rig knows healthy, mild_pitting"):
        run_recording(cfg, "broken_shaft", tmp_path / "r.nc")

"""workflow-level (no Snakemake): the reproduction table sets the two synthetic rigs side by side.

The FS-TAR chain runs on the dynamic rig (this run's data) and, under ``comparison/analytic/``, on the analytic rig,
as the workflow lays them out; the table's FS-TAR and localisation sections then give both, column by column.
"""

from __future__ import annotations

import pytest

from gearfault.io.codecs import read_any
from gearfault.stages.diagnosis import run_distance, run_localization
from gearfault.stages.fstar import run_model, run_order_grid, run_psd
from gearfault.stages.measured import run_recording, run_sidebands, run_spectra, run_tsa
from gearfault.stages.reproduction import THESIS_TABLE_3_6, reproduction_rows, run_reproduction

CONDITIONS = ("healthy", "severe_pitting")


def _chain(cfg, root):
    """Recording to localisation for both conditions, written under ``root`` as the workflow names them."""
    files, models, tsas = [], {}, {}
    spectra = []
    for c in CONDITIONS:
        r = run_recording(cfg, c, root / "rig" / f"{c}.nc")
        tsas[c] = run_tsa(cfg, r, root / "tsa" / f"{c}.nc")
        spectra.append(run_spectra(cfg, r, tsas[c], root / "spectra" / f"{c}.nc"))
        g = run_order_grid(cfg, tsas[c], root / "fstar" / f"{c}_order_grid.nc")
        models[c] = run_model(cfg, tsas[c], g, root / "fstar" / f"{c}_model.nc")
        files += [r, g, models[c], run_psd(cfg, models[c], root / "fstar" / f"{c}_psd.nc")]
    sb = run_sidebands(cfg, spectra, root / "spectra" / "sidebands.nc", root / "spectra" / "sidebands.md")
    d = run_distance(
        cfg,
        models["healthy"],
        models["severe_pitting"],
        tsas["severe_pitting"],
        sb,
        tsas["healthy"],
        root / "diagnosis" / "severe_pitting_distance.nc",
    )
    loc = run_localization(cfg, [d], root / "diagnosis" / "localization.nc", root / "diagnosis" / "localization.md")
    return [*files, d, loc]


@pytest.fixture(scope="module")
def both(stage_config, tmp_path_factory):
    tmp = tmp_path_factory.mktemp("reproduction")
    small = {"duration_s": 1.2, "long_average_revs": 2, "samples_per_rev": 1024, "conditions": list(CONDITIONS)}
    fstar = {"na_range": [2, 8], "pa_range": [1, 3], "extended_basis": 3, "psd_frequencies": 64}
    dynamic = stage_config(measured={**small, "rig": "dynamic"}, fstar=fstar)
    analytic = stage_config(measured={**small, "rig": "analytic"}, fstar=fstar)
    return _chain(dynamic, tmp / "results") + _chain(analytic, tmp / "results" / "comparison" / "analytic"), tmp


def test_the_rigs_stand_side_by_side(both):
    files, tmp = both
    sections = reproduction_rows([read_any(f) for f in files], THESIS_TABLE_3_6)
    title = "FS-TAR models (chapters 6-7): the thesis, the analytic rig and the dynamic rig"
    assert title in sections
    rows = {r[0]: r for r in sections[title]}
    bic = rows["BIC minimum (n_a, p_a), severe pitting"]
    assert bic[1].startswith("(32, 9)")
    assert bic[2].startswith("(") and bic[3].startswith("(")  # the analytic and the dynamic rig's minimum
    assert "dynamic rig:" in bic[4]
    loc = sections["Fault detection and localisation (section 7.2): the thesis, the analytic rig and the dynamic rig"]
    assert len(loc) == 1 and "true planet" in loc[0][2] and "true planet" in loc[0][3]
    md = run_reproduction(files, tmp / "reproduction.md", tmp / "reproduction.html").read_text()
    assert "| quantity | thesis | analytic rig | dynamic rig (this run) | explanation |" in md


def test_without_a_comparison_the_table_keeps_one_column(both):
    files, _tmp = both
    own = [f for f in files if "comparison" not in str(f)]
    sections = reproduction_rows([read_any(f) for f in own], THESIS_TABLE_3_6)
    assert "FS-TAR models (chapters 6-7)" in sections
    rows = sections["FS-TAR models (chapters 6-7)"]
    assert all(r[2] == "—" for r in rows)


def test_the_page_says_whose_data_it_shows(both):
    """On the synthetic rig the page names the rig; on a user's recordings it names each condition's file (and
    its checksum), and no longer says the synthetic rig made them."""
    import dataclasses

    from gearfault.io.codecs.measured import RecordingArtefact
    from gearfault.stages.reproduction import data_lines

    files, _tmp = both
    arts = [read_any(f) for f in files]
    text = "\n".join(data_lines(arts))
    assert "the dynamic synthetic rig, not measurements" in text and "healthy, severe_pitting" in text
    assert "also ran on the analytic synthetic rig" in text
    own = [a for a in arts if "comparison" not in str(a.provenance.path)]
    users = [
        dataclasses.replace(
            a,
            synthetic=False,
            source_file=f"/data/gearbox/{a.condition}.wav",
            labels={"rig": "recording", "source_sha256": "ab" * 32},
        )
        if isinstance(a, RecordingArtefact)
        else a
        for a in own
    ]
    text = "\n".join(data_lines(users))
    assert "your recordings" in text and "synthetic rig, not measurements" not in text
    assert "- `healthy`: `/data/gearbox/healthy.wav`, sha256 abababababababab..." in text
    assert "- `severe_pitting`: `/data/gearbox/severe_pitting.wav`" in text

"""The user guide's Python examples run as written (block 3 reads a file the reader does not have)."""

import re

import pytest

SKIP = ('read_recording("run12.tdms"',)


def _blocks(repo):
    text = (repo / "docs/user-guide.md").read_text()
    return [b for b in re.findall(r"```python\n(.*?)```", text, re.S) if not any(s in b for s in SKIP)]


def test_there_are_examples(repo):
    assert len(_blocks(repo)) >= 5


@pytest.mark.parametrize("index", range(6))
def test_user_guide_example_runs(repo, index, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    code = _blocks(repo)[index]
    if 'read_artefact("results/verification/kinematics.nc")' in code:  # the example reads the DAG's artefact
        from gearfault.io.config import load_yaml
        from gearfault.stages.verification import run_kinematics

        cfg = load_yaml(repo / "config/config.yaml")
        run_kinematics(
            {"kinematics": cfg["kinematics"], "gearsets": cfg["gearsets"]},
            tmp_path / "results/verification/kinematics.nc",
        )
    exec(compile(code, f"docs/user-guide.md block {index}", "exec"), {"__name__": "__docs__"})


def test_readme_example_runs_and_prints_what_it_says(repo):
    code = re.findall(r"```python\n(.*?)```", (repo / "README.md").read_text(), re.S)[0]
    ns: dict = {}
    exec(compile(code, "README.md", "exec"), ns)
    k = ns["k"]
    assert (round(k.mesh_frequency_hz, 1), round(k.planet_fault_one_side_hz, 2)) == (438.0, 18.25)
    assert round(float(ns["mesh_phasing"](ns["thesis_simulation_gearset"]()).gamma_rs), 4) == 0.3264

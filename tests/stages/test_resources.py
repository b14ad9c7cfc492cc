"""analytic + badinput: the per-rule time and memory table from Snakemake benchmark files."""

from __future__ import annotations

import pytest

from gearfault.core.errors import InputError
from gearfault.stages.resources import job_resources, job_resources_markdown

HEADER = "s\th:m:s\tmax_rss\tmax_vms\tmax_uss\tmax_pss\tio_in\tio_out\tmean_load\tcpu_time\n"


def _tsv(path, s, rss, cpu):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(HEADER + f"{s}\t0:00:{int(s):02d}\t{rss}\t900.0\t{rss}\t{rss}\t0.1\t0.2\t95.0\t{cpu}\n")


def test_rules_are_summed_and_their_largest_job_named(tmp_path):
    """Snakemake's benchmark columns s, max_rss [MiB] and cpu_time: totals, maxima and the slowest job per rule,
    slowest rule first; a job over the 1 GiB budget is marked."""
    b = tmp_path / "benchmarks"
    _tsv(b / "fstar_model" / "fstar" / "healthy_model.tsv", 12.5, 700.0, 12.0)
    _tsv(b / "fstar_model" / "fstar" / "missing_tooth_model.tsv", 20.25, 1300.5, 19.5)
    _tsv(b / "kinematics" / "verification" / "kinematics.tsv", 2.0, 150.0, 1.5)
    rules = job_resources(b)
    assert [r.rule for r in rules] == ["fstar_model", "kinematics"]
    m = rules[0]
    assert (m.jobs, m.total_s, m.max_s, m.max_rss_mib, m.cpu_s) == (2, 32.75, 20.25, 1300.5, 31.5)
    assert m.slowest == "fstar/missing_tooth_model.tsv"
    md = job_resources_markdown(b, tmp_path / "out.md")
    assert (tmp_path / "out.md").read_text() == md
    assert "| `fstar_model` | 2 | 32.8 s | `fstar/missing_tooth_model.tsv` | 20.2 s | 1300 MiB (over budget) |" in md
    assert "which 1 rule(s) exceed: fstar_model" in md
    assert "add up to 35 s" in md


def test_no_benchmark_files_is_refused_with_what_to_do(tmp_path):
    with pytest.raises(InputError, match="no Snakemake benchmark files.*make reproduce"):
        job_resources(tmp_path / "missing")


def test_a_foreign_tsv_is_refused_by_name(tmp_path):
    p = tmp_path / "b" / "rule" / "x.tsv"
    p.parent.mkdir(parents=True)
    p.write_text("a\tb\n1\t2\n")
    with pytest.raises(InputError, match=r"x\.tsv: not a Snakemake benchmark file"):
        job_resources(tmp_path / "b")

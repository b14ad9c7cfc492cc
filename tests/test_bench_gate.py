"""The benchmark regression gate (benchmarks/gate.py): medians against a committed baseline with a
noise-aware tolerance, and a deliberately slowed function fails it."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from tests.limits import HUNG_S

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "benchmarks"))
import gate  # noqa: E402


def _json(path, medians, extra=None):
    path.write_text(
        json.dumps(
            {
                "machine_info": {"node": "test", "machine": "x86_64", "python_version": "3.11"},
                "benchmarks": [
                    {
                        "fullname": f"benchmarks/x.py::{k}",
                        "stats": {"median": v},
                        "extra_info": (extra or {}).get(k, {}),
                    }
                    for k, v in medians.items()
                ],
            }
        )
    )
    return path


def test_compare_is_noise_aware():
    rows = {
        r.name: r
        for r in gate.compare({"a": 1.25, "b": 1.35, "c": 0.5, "new": 1.0}, {"a": 1.0, "b": 1.0, "c": 1.0, "gone": 1.0})
    }
    assert rows["a"].status == "ok"  # +25 %: inside the 30 % a 2-core machine needs
    assert rows["b"].status == "regressed" and rows["b"].ratio == pytest.approx(1.35)
    assert rows["c"].status == "faster" and rows["new"].status == "new" and rows["gone"].status == "missing"
    with pytest.raises(ValueError, match="fraction"):
        gate.compare({}, {}, tolerance=30)


def test_cli_writes_the_summary_and_the_baseline(tmp_path):
    latest = _json(tmp_path / "l.json", {"t_fast": 0.01, "t_naive": 1.0}, {"t_naive": {"naive_over_fast": 100.0}})
    assert gate.main([str(latest), "--write-baseline", str(tmp_path / "base.json")]) == 0
    slow = _json(tmp_path / "s.json", {"t_fast": 0.02, "t_naive": 1.0})
    rc = gate.main([str(slow), "--baseline", str(tmp_path / "base.json"), "--summary", str(tmp_path / "s.md")])
    assert rc == 1
    assert gate.main([str(latest), "--baseline", str(tmp_path / "base.json"), "--summary", str(tmp_path / "l.md")]) == 0
    md = (tmp_path / "l.md").read_text()
    assert "| `t_naive` | 1 s | 1 s | 1.00 | ok | — |" in md and "naive_over_fast | 100" in md


def test_only_new_adds_benchmarks_and_keeps_the_baseline_medians(tmp_path):
    old = _json(tmp_path / "o.json", {"t_a": 1.0})
    assert gate.main([str(old), "--write-baseline", str(tmp_path / "base.json")]) == 0
    r1, r2 = (_json(tmp_path / f"r{i}.json", {"t_a": 9.0, "t_new": v}) for i, v in ((1, 2.0), (2, 4.0)))
    base = str(tmp_path / "base.json")
    assert gate.main([str(r1), str(r2), "--baseline", base, "--write-baseline", base, "--only-new"]) == 0
    medians = json.loads((tmp_path / "base.json").read_text())["medians_s"]
    assert medians == {"t_a": 1.0, "t_new": 3.0}
    assert json.loads((tmp_path / "base.json").read_text())["added"] == {
        "t_new": "median of 2 runs, CPU steal not recorded"
    }
    assert gate.main([str(r1), "--write-baseline", base, "--only-new"]) == 2


def test_regressions_under_cpu_steal_say_so(tmp_path, capsys):
    """A benchmark slowed while the hypervisor stole the CPU still fails the gate, but the message says why it
    may not be the code; the summary shows each benchmark's steal and warns about the run's."""
    base = _json(tmp_path / "b.json", {"t_a": 1.0, "t_b": 1.0})
    assert gate.main([str(base), "--write-baseline", str(tmp_path / "base.json")]) == 0
    slow = _json(
        tmp_path / "s.json",
        {"t_a": 1.6, "t_b": 1.6},
        {"t_a": {"cpu_steal_fraction": 0.31}, "t_b": {"cpu_steal_fraction": 0.01}},
    )
    data = json.loads(slow.read_text())
    data["machine_info"]["cpu_steal_fraction"] = 0.2
    slow.write_text(json.dumps(data))
    capsys.readouterr()
    rc = gate.main([str(slow), "--baseline", str(tmp_path / "base.json"), "--summary", str(tmp_path / "s.md")])
    err = capsys.readouterr().err
    assert rc == 1
    (line_a,) = [ln for ln in err.splitlines() if "t_a regressed" in ln]
    (line_b,) = [ln for ln in err.splitlines() if "t_b regressed" in ln]
    assert "31 % of CPU time was stolen" in line_a and "stolen" not in line_b
    md = (tmp_path / "s.md").read_text()
    assert "CPU steal during the run: 20.0 %" in md and "not comparable" in md
    assert "| `t_a` | 1.6 s | 1 s | 1.60 | regressed | 31 % |" in md
    assert gate.main([str(slow), "--write-baseline", str(tmp_path / "b2.json")]) == 0
    assert json.loads((tmp_path / "b2.json").read_text())["cpu_steal_max"] == 0.2


@pytest.mark.workflow
def test_a_deliberately_slowed_function_fails_the_gate(tmp_path):
    """Run one benchmark twice in child processes, the second with resample_at slowed by 0.5 s per call
    (benchmarks/conftest.py; the slowdown exists only in that child), and gate the second against the
    first: it fails and names the benchmark; the unslowed run passes against itself."""
    bench = "benchmarks/test_bench_signals.py::test_tsa[linear]"

    def run(out, slow=None):
        # without the pytest-xdist worker's variables (make test runs on two workers), or pytest-benchmark in the
        # child believes it runs under xdist and times nothing
        env = {k: v for k, v in os.environ.items() if not k.startswith("PYTEST_XDIST")} | {"OMP_NUM_THREADS": "1"}
        env.pop("GEARFAULT_BENCH_SLOWDOWN", None)
        if slow:
            env["GEARFAULT_BENCH_SLOWDOWN"] = slow
        r = subprocess.run(
            [
                sys.executable,
                "-m",
                "pytest",
                bench,
                "-q",
                "-p",
                "no:cacheprovider",
                "--benchmark-enable",
                f"--benchmark-json={out}",
                "--benchmark-min-rounds=3",
            ],
            cwd=REPO,
            env=env,
            capture_output=True,
            text=True,
            timeout=HUNG_S,
        )
        assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
        return out

    base = run(tmp_path / "base.json")
    (record,) = json.loads(base.read_text())["benchmarks"]
    assert 0 <= record["extra_info"]["cpu_steal_fraction"] <= 1  # benchmarks/conftest.py, from /proc/stat
    assert gate.main([str(base), "--write-baseline", str(tmp_path / "baseline.json")]) == 0
    assert gate.main([str(base), "--baseline", str(tmp_path / "baseline.json")]) == 0
    # 0.5 s against a 35 ms TSA on a quiet host. Beside the other pytest worker the unslowed run's median once took
    # 74 ms and the slowed run's work 38 ms: a 50 ms sleep then gave a ratio of 1.19, inside the gate's 30 %
    slowed = run(tmp_path / "slow.json", slow="gearfault.signals.synchronous_average:resample_at:0.5")
    r = subprocess.run(
        [sys.executable, str(REPO / "benchmarks/gate.py"), str(slowed), "--baseline", str(tmp_path / "baseline.json")],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 1 and "test_tsa[linear] regressed" in r.stderr


CAL = {"test_calibration_gemm": 0.004, "test_calibration_python_loop": 0.02}


def test_a_uniformly_slower_cpu_passes_and_a_slowed_function_on_it_fails(tmp_path, capsys):
    """The gate divides by the calibration kernels measured in the same run: a machine 1.8x slower at everything
    (kernels included) passes against a baseline from a faster one, which raw medians would fail; a function slowed
    1.6x on that slow machine still fails, by its normalised ratio."""
    base = _json(tmp_path / "b.json", {"t_a": 1.0, "t_b": 0.01, **CAL})
    assert gate.main([str(base), "--write-baseline", str(tmp_path / "base.json")]) == 0
    slower = {k: 1.8 * v for k, v in {"t_a": 1.0, "t_b": 0.01, **CAL}.items()}
    run = _json(tmp_path / "slow_cpu.json", slower)
    summary = tmp_path / "s.md"
    assert gate.main([str(run), "--baseline", str(tmp_path / "base.json"), "--summary", str(summary)]) == 0
    md = summary.read_text()
    assert "calibration-normalised" in md and "1.8x as long" in md
    assert "| `t_a` | 1.8 s | 1.8 s | 1.00 | ok | — |" in md
    assert "| `test_calibration_gemm` | 7.2 ms | 4 ms | 1.80 | calibration | — |" in md
    raw = _json(tmp_path / "raw.json", {"t_a": 1.8, "t_b": 0.018})  # the same run without the kernels
    assert gate.main([str(raw), "--baseline", str(tmp_path / "base.json")]) == 1
    capsys.readouterr()
    slowed = _json(tmp_path / "slowed.json", {**slower, "t_b": 0.01 * 1.8 * 1.6})
    assert gate.main([str(slowed), "--baseline", str(tmp_path / "base.json")]) == 1
    err = capsys.readouterr().err
    assert "t_b regressed" in err and "1.60x" in err and "t_a regressed" not in err


def test_history_is_keyed_by_commit_and_machine_and_draws_a_trend(tmp_path):
    import history

    runs = [_json(tmp_path / f"r{i}.json", {"t_a": 1.0 + 0.1 * i, **CAL}) for i in range(3)]
    for r in runs:
        f = history.append(r, tmp_path / "hist")
    lines = [json.loads(x) for x in f.read_text().splitlines()]
    assert len(lines) == 3 and {ln["machine_key"] for ln in lines} == {f.stem}
    first = lines[0]
    assert first["commit"] and first["machine"]["blas"] and first["medians_s"]["t_a"] == 1.0
    assert first["calibration_unit_s"] == pytest.approx((0.004 * 0.02) ** 0.5)
    assert first["normalised"]["t_a"] == pytest.approx(1.0 / first["calibration_unit_s"])
    figs = history.trend(tmp_path / "hist", tmp_path / "trend")
    assert [p.name for p in figs] == ["t_a.png"] and figs[0].stat().st_size > 1000


def test_only_new_stores_a_slower_machines_medians_in_the_baselines_units(tmp_path):
    """A benchmark added from a machine whose calibration kernels ran 2x as long is stored at half its median, so
    the baseline stays one machine's and a later run on either machine is judged fairly."""
    cal = {"test_calibration_gemm": 0.002, "test_calibration_python_loop": 0.015}
    base = _json(tmp_path / "b.json", {**cal, "t_old": 1.0})
    assert gate.main([str(base), "--write-baseline", str(tmp_path / "base.json")]) == 0
    slow = _json(tmp_path / "s.json", {**{k: 2 * v for k, v in cal.items()}, "t_old": 2.0, "t_new": 3.0})
    args = [str(slow), "--baseline", str(tmp_path / "base.json"), "--write-baseline", str(tmp_path / "base.json")]
    assert gate.main([*args, "--only-new"]) == 0
    stored = json.loads((tmp_path / "base.json").read_text())
    assert stored["medians_s"]["t_new"] == pytest.approx(1.5) and stored["medians_s"]["t_old"] == 1.0
    assert "scaled by 0.5" in stored["added"]["t_new"]
    assert gate.main([str(slow), "--baseline", str(tmp_path / "base.json")]) == 0  # 2x everything: no regression


def test_the_summary_sets_each_goal_against_its_figure(tmp_path):
    latest = _json(
        tmp_path / "l.json",
        {"t_grid": 0.4, "t_step": 0.08, "t_ivp": 0.1, "t_fast": 0.01},
        {
            "t_grid": {"goal_s": 0.5},
            "t_step": {"us_per_step": 3.5, "goal_us_per_step": 2.0},
            "t_ivp": {"ratio_to_genalpha": 10.5, "goal_min_ratio_to_genalpha": 20},
            "t_fast": {"speedup": 25.0, "goal_min_speedup": 20},
        },
    )
    assert gate.main([str(latest), "--summary", str(tmp_path / "s.md")]) == 0
    md = (tmp_path / "s.md").read_text()
    assert "| `t_grid` | 400 ms | ≤ 500 ms | met |" in md
    assert "| `t_step` | 3.5 | ≤ 2 (us_per_step) | **missed** |" in md
    assert "| `t_ivp` | 10.5 | ≥ 20 (ratio_to_genalpha) | **missed** |" in md
    assert "| `t_fast` | 25 | ≥ 20 (speedup) | met |" in md

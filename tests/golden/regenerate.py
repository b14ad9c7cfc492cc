"""golden: self-regression values of each layer, recomputed by the tests and compared with the stored snapshot.

These numbers are gearfault's own (not a paper's or a peer library's): they catch an unintended change of a result
anywhere in the chain, the way the artefact comparison does for a whole DAG run. When a change is intended, run

    python -m tests.golden.regenerate

review the diff of ``tests/data/golden/values.json`` (every changed number should be explained by the change) and
commit it with the change.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np

SNAPSHOT = Path(__file__).resolve().parents[1] / "data" / "golden" / "values.json"


def compute() -> dict[str, Any]:
    """Every snapshot value, from seeded inputs (a few seconds)."""
    from gearfault.dynamics.integrators import GeneralizedAlpha
    from gearfault.dynamics.lin_parker import lin_parker_1999_example
    from gearfault.dynamics.planetary_nonlinear import NonlinearPlanetaryModel
    from gearfault.dynamics.planetary_rotational import RotationalPlanetaryModel
    from gearfault.dynamics.spur import SpurModel
    from gearfault.gears.examples import thesis_rig_gearset, thesis_simulation_gearset
    from gearfault.gears.kinematics import speed_ratio
    from gearfault.rig import simulate_recording
    from gearfault.signals import bandpass, synchronous_average
    from gearfault.tsmodels import fit_fstar, select_fstar_order

    out: dict[str, Any] = {}
    rec = simulate_recording(condition="severe_pitting", duration_s=1.2, rng=np.random.default_rng(7))
    out["rig_rms_m_s2"] = float(np.sqrt(np.mean(rec.signal**2)))
    out["rig_samples_1000_1004"] = rec.signal[1000:1005].tolist()
    out["rig_first_pulse_s"] = float(rec.speed.pulse_times_s[0])
    x = bandpass(rec.signal, fs_hz=rec.fs_hz, low_hz=10.0, high_hz=10_000.0)
    carrier = rec.speed.on_shaft("carrier", ratio=speed_ratio(thesis_rig_gearset(), "sun", "carrier"))
    avg = synchronous_average(x, fs_hz=rec.fs_hz, speed=carrier, samples_per_rev=2048).average
    out["tsa_rms_m_s2"] = float(np.sqrt(np.mean(avg**2)))
    out["tsa_peak_m_s2"] = float(np.max(np.abs(avg)))
    model = fit_fstar(avg, na=8, pa=3, basis="fourier")
    out["fstar_bic"] = float(model.bic)
    out["fstar_rss_sss"] = float(model.rss_sss)
    out["fstar_theta_lag1"] = model.theta[0].tolist()
    grid = select_fstar_order(avg, na_range=range(2, 9), pa_range=range(1, 4))
    out["grid_best"] = [grid.best_na, grid.best_pa]
    out["grid_min_bic"] = float(np.nanmin(grid.bic))
    g, p = thesis_simulation_gearset(), lin_parker_1999_example(3)
    rot = RotationalPlanetaryModel(g, p, points_per_mesh=32)
    sol = rot.simulate(duration_s=0.02, method=GeneralizedAlpha(step_s=5e-6, tol=1e-10), output_every=4)
    late = sol.time_s > 0.01
    out["rotational_sun_acceleration_rms_m_s2"] = float(np.sqrt(np.mean(sol.acceleration[2, late] ** 2)))
    non = NonlinearPlanetaryModel(g, p, points_per_mesh=32)
    sn = non.simulate(duration_s=0.008, method=GeneralizedAlpha(step_s=5e-6), output_every=8)
    out["nonlinear_sun_x_acceleration_last_m_s2"] = float(sn.acceleration[0, -1])
    out["nonlinear_newton_iterations_per_step"] = float(sn.statistics["newton_iterations_per_step"])
    spur = SpurModel()
    resp = spur.response(spur.simulate(duration_s=0.012, time_step_s=2e-6, output_every=5))
    out["spur_bearing_acceleration_rms_m_s2"] = float(np.sqrt(np.mean(resp.bearing_acceleration_pinion**2)))
    return out


def compare(got: Any, want: Any, rtol: float, where: str = "") -> list[str]:
    """The values of ``got`` that differ from ``want`` by more than ``rtol`` (relative), one line each."""
    if isinstance(want, dict):
        return [d for k in sorted(set(want) | set(got)) for d in compare(got.get(k), want.get(k), rtol, f"{where}{k}")]
    if isinstance(want, list):
        if not isinstance(got, list) or len(got) != len(want):
            return [f"{where}: {got!r} != {want!r}"]
        return [d for i, (a, b) in enumerate(zip(got, want, strict=True)) for d in compare(a, b, rtol, f"{where}[{i}]")]
    if isinstance(want, float) and isinstance(got, float):
        ok = math.isclose(got, want, rel_tol=rtol, abs_tol=1e-300)
    else:
        ok = got == want
    return [] if ok else [f"{where}: {got!r} != {want!r}"]


def main() -> None:
    SNAPSHOT.parent.mkdir(parents=True, exist_ok=True)
    SNAPSHOT.write_text(json.dumps(compute(), indent=2, sort_keys=True) + "\n")
    print(f"wrote {SNAPSHOT}; review its diff before committing")


if __name__ == "__main__":
    main()

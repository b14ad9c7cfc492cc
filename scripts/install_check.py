"""What `pip install gearfault` alone gives, checked in the venv it runs in (``make test-install``).

Run by the interpreter of a fresh venv into which only ``pip install .`` was done (no extras, no constraints).
It checks, with values asserted:

- the workflow packages are *not* installed (the library does not need them);
- the library computes: the Lin & Parker (1999) Table 2 system's first natural frequency, an FS-TAR least-squares
  fit of a simulated AR(2) against its true coefficients;
- the CLI runs stages that need no Snakemake (`gearfault modal-table`, `gearfault kinematics`) and writes
  artefacts that read back;
- the one stage that needs Rerun says how to install it instead of failing on an import.

Exits 0 when every check holds, 1 naming the first that does not.
"""

from __future__ import annotations

import importlib.util
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def check(condition: bool, what: str) -> None:
    if not condition:
        print(f"install check FAILED: {what}", file=sys.stderr)
        sys.exit(1)
    print(f"ok  {what}")


def main() -> None:
    print(f"Python {sys.version.split()[0]} at {sys.executable}")
    for name in ("snakemake", "rerun", "pytest", "pywt"):
        check(importlib.util.find_spec(name) is None, f"{name} is not installed by `pip install .`")

    import numpy as np

    import gearfault
    from gearfault.dynamics import lin_parker_1999_example, modal_analysis
    from gearfault.tsmodels.fstar import fit_fstar

    check(bool(gearfault.__version__), f"gearfault {gearfault.__version__} imports")
    f_rot = modal_analysis(lin_parker_1999_example(3)).of_type("rotational")
    check(
        abs(f_rot[1] - 1475.7) / 1475.7 < 5e-5,
        f"Lin & Parker (1999) Table 2, N = 3: first rotational mode {f_rot[1]:.1f} Hz (published 1475.7)",
    )

    rng = np.random.default_rng(1)
    e = rng.standard_normal(20000)
    x = np.zeros_like(e)
    for t in range(2, x.size):
        x[t] = 1.5 * x[t - 1] - 0.7 * x[t - 2] + e[t]
    fit = fit_fstar(x, na=2, pa=1, variance="ols")
    a = np.asarray(fit.a)[:, 0]  # x[t] + a_1 x[t-1] + a_2 x[t-2] = e[t]
    check(
        np.allclose(a, [-1.5, 0.7], atol=0.02),
        f"FS-TAR(2)[1] of x[t] = 1.5 x[t-1] - 0.7 x[t-2] + e[t]: a = {np.round(a, 3)}",
    )

    with tempfile.TemporaryDirectory() as tmp:
        cfg = ROOT / "config" / "config.yaml"
        for stage in ("kinematics", "modal-table"):
            out = Path(tmp) / f"{stage}.nc"
            run = subprocess.run(
                ["gearfault", stage, "--params-file", str(cfg), "--out", str(out)], capture_output=True, text=True
            )
            check(run.returncode == 0 and out.is_file(), f"gearfault {stage} writes {out.name} (rc {run.returncode})")
        import xarray as xr

        with xr.open_dataset(Path(tmp) / "modal-table.nc") as ds:
            check(len(ds.data_vars) > 0, "the modal-table artefact reads back with xarray")
        run = subprocess.run(
            [
                "gearfault",
                "record",
                "spur",
                "--params-file",
                str(cfg),
                "--case",
                "x",
                "--inputs",
                str(out),
                "--out",
                str(Path(tmp) / "x.rrd"),
            ],
            capture_output=True,
            text=True,
        )
        check(
            run.returncode == 2 and "gearfault[workflow]" in run.stderr,
            f"gearfault record without rerun-sdk says what to install: {run.stderr.strip()[:120]}",
        )
    print("install check passed")


if __name__ == "__main__":
    main()

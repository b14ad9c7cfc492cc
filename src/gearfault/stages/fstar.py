"""FS-TAR stages (thesis chapters 5-7): the BIC order grid, the APD-refined model and the model PSD.

They model each condition's carrier TSA over one revolution (the thesis's signal, on the TSA's angle
grid: fs = samples_per_rev x mean carrier speed) and, optionally, its hunting-period average. The long
average is N_long = 24 x samples_per_rev samples long; a complete basis able to follow a planet-tooth
fault there would need harmonics up to the planet's 73 turns per hunting period (~150 functions, a
regressor of several GB), so the long model takes the AR order of the one-revolution grid and a
periodic Fourier basis at the harmonics that matter: the carrier revolution (K and 2K cycles per
K-revolution record), the planet passes (N K) and the planet's rotation relative to the carrier
(K Z_r / Z_p).
"""

from __future__ import annotations

import logging
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from gearfault.core.errata import errata_attr
from gearfault.core.errors import ConfigError
from gearfault.gears.kinematics import long_average_cycles
from gearfault.io.artefacts import read_artefact, write_artefact
from gearfault.io.codecs.measured import TSA, TsaArtefact
from gearfault.io.config import named_gearset, validate_config
from gearfault.io.schemas import SCHEMA_GRID, SCHEMA_MODEL, SCHEMA_PSD
from gearfault.stages._progress import progress_bar
from gearfault.tsmodels import (
    Basis,
    fit_fstar,
    frozen_unstable,
    harmonic_power,
    model_psd,
    refine_basis,
    select_fstar_order,
)

log = logging.getLogger(__name__)
GRID_ERRATA = ("E-TS-2", "E-TS-4", "E-TS-7", "E-TS-8")
MODEL_ERRATA = ("E-TS-2", "E-TS-3", "E-TS-4", "E-TS-5", "E-TS-6", "E-TS-7", "E-TS-8")


def _cfg(stage_config: Mapping[str, Any]) -> tuple[dict[str, Any], dict[str, Any], Any]:
    cfg = validate_config(stage_config, source="stage parameters")
    f, m = cfg["fstar"], cfg["measured"]
    for key in ("na_range", "pa_range"):
        lo, hi = f[key]
        if lo > hi:
            raise ConfigError(f"config key 'fstar.{key}' = {f[key]}: the first value must not exceed the second")
    if f["extended_basis"] < f["pa_range"][0]:
        raise ConfigError(
            f"config key 'fstar.extended_basis' = {f['extended_basis']}: must be at least fstar.pa_range[0]"
        )
    return f, m, named_gearset(cfg, "measured.gearset", m["gearset"], source="stage parameters")


def _rate(tsa: TsaArtefact) -> float:
    """The averages' sampling rate on the angle grid: samples per revolution x mean carrier speed (Hz)."""
    return float(tsa.one_rev.samples_per_rev) * float(tsa.mean_carrier_speed_hz)


def _common_attrs(tsa: TsaArtefact, fs: float) -> dict[str, Any]:
    return {
        "condition": tsa.condition,
        "synthetic": int(tsa.synthetic),
        "sampling_rate_hz": fs,
        "mean_carrier_speed_hz": float(tsa.mean_carrier_speed_hz),
        "sign_convention": "x[t] + sum_i a_i[t] x[t-i] = w[t], w[t] ~ N(0, sigma2[t])",
    }


def run_order_grid(stage_config: Mapping[str, Any], tsa_path: str | Path, out: str | Path) -> Path:
    """BIC over (na, pa) for the one-revolution TSA (thesis Fig 7.1)."""
    f, _m, _g = _cfg(stage_config)
    tsa = TSA.read(tsa_path)
    x, fs = tsa.one_rev.average, _rate(tsa)
    bar, update = progress_bar(f"BIC grid {tsa.condition}")
    with bar:
        grid = select_fstar_order(
            x,
            na_range=range(f["na_range"][0], f["na_range"][1] + 1),
            pa_range=range(f["pa_range"][0], f["pa_range"][1] + 1),
            ps=f["ps_grid"],
            basis=f["basis"],
            variance=f["variance"],
            progress=update,
            name=str(tsa_path),
        )
    log.info("%s: BIC minimum at na = %d, pa = %d", tsa_path, grid.best_na, grid.best_pa)
    ds = xr.Dataset(
        {
            "bic": (("na", "pa"), grid.bic, {"units": "1", "long_name": "BIC = -2 ln L + (na pa + ps) ln N'"}),
            "bic_thesis_printed": (
                ("na", "pa"),
                grid.bic_thesis_printed,
                {"units": "1", "long_name": "eq 5.19 as printed (e^2/sigma^4; not scale invariant, E-TS-2)"},
            ),
            "rss_sss": (("na", "pa"), grid.rss_sss, {"units": "1", "long_name": "RSS/SSS (a ratio)"}),
            "solver": ("pa", np.array(grid.solver, dtype=str), {"units": "1"}),
        },
        coords={
            "na": ("na", grid.na_values.astype(np.int32), {"units": "1", "long_name": "AR order"}),
            "pa": ("pa", grid.pa_values.astype(np.int32), {"units": "1", "long_name": "AR basis size"}),
        },
    )
    attrs = _common_attrs(tsa, fs)
    attrs.update(
        {
            "best_na": grid.best_na,
            "best_pa": grid.best_pa,
            "best_bic": float(np.nanmin(grid.bic)),
            "best_rss_sss": float(grid.model.rss_sss),
            "best_rss_sss_percent": float(grid.model.rss_sss_percent),
            "estimation_sample_start": grid.t0,
            "n_samples": x.size,
            "ps": grid.ps,
            "basis": grid.family,
            "thesis_minimum": "na = 32, pa = 9 (section 7.1.1, measured data)",
            "errata": errata_attr(*GRID_ERRATA),
        }
    )
    return write_artefact(
        ds,
        out,
        schema=SCHEMA_GRID,
        config=stage_config,
        title=f"FS-TAR BIC order grid, {tsa.condition}",
        extra_attrs=attrs,
    )


def long_basis_indices(n_revs: int, n_planets: int, z_ring: int, z_planet: int) -> tuple[int, ...]:
    """Fourier-family indices for a K-revolution average: G_0 and sin/cos of K, 2K, N K and K Z_r / Z_p cycles."""
    return Basis.fourier_at(long_average_cycles(n_revs, n_planets, z_ring, z_planet)).indices


def run_model(stage_config: Mapping[str, Any], tsa_path: str | Path, grid_path: str | Path, out: str | Path) -> Path:
    """APD-refined FS-TAR of the one-revolution TSA, its stationary AR baseline, and the long-average model."""
    f, _m, g = _cfg(stage_config)
    tsa = TSA.read(tsa_path)
    grid = read_artefact(grid_path, schema=SCHEMA_GRID)
    x, fs = tsa.one_rev.average, _rate(tsa)
    na = int(grid.attrs["best_na"])
    bar, update = progress_bar(f"APD {tsa.condition}")
    with bar:
        ref = refine_basis(
            x,
            na=na,
            pa_max=f["extended_basis"],
            ps_max=f["extended_basis"],
            basis=f["basis"],
            threshold=f["apd_threshold"],
            variance=f["variance"],
            progress=update,
            name=str(tsa_path),
        )
    model = ref.model
    baseline = fit_fstar(x, na=na, t0=model.t0, name=str(tsa_path))
    stable, unstable_frac = model.stability()
    step = f["psd_time_step"]
    freq, zeta = model.modal(fs_hz=fs)
    t = np.arange(x.size) / fs
    units = tsa.units
    path = ref.path
    data: dict[str, Any] = {
        "signal": ("time", x, {"units": units, "long_name": "one-revolution carrier TSA"}),
        "prediction": ("time", model.prediction, {"units": units, "long_name": "one-step-ahead prediction"}),
        "residual": ("time", model.residuals, {"units": units, "long_name": "prediction error"}),
        "a": (("lag", "time"), model.a, {"units": "1", "long_name": "AR coefficient trajectories a_i[t]"}),
        "sigma2": ("time", model.sigma2, {"units": f"({units})2", "long_name": "innovations variance"}),
        "theta": (("lag", "ar_function"), model.theta, {"units": "1", "long_name": "AR projection coefficients"}),
        "s": ("var_function", model.s, {"units": f"({units})2", "long_name": "variance projection coefficients"}),
        "ar_index": ("ar_function", np.array(model.ar_basis.indices, dtype=np.int32), {"units": "1"}),
        "var_index": ("var_function", np.array(model.var_basis.indices, dtype=np.int32), {"units": "1"}),
        "frozen_frequency": (
            ("time_mode", "pole"),
            freq[::step],
            {"units": "Hz", "long_name": "frozen-time natural frequency (eq 5.10)"},
        ),
        "frozen_damping": (("time_mode", "pole"), zeta[::step], {"units": "1", "long_name": "frozen damping ratio"}),
        "apd_removed_kind": ("step", np.array([p.removed_kind or "-" for p in path], dtype=str), {"units": "1"}),
        "apd_removed_index": ("step", np.array([p.removed_index for p in path], dtype=np.int32), {"units": "1"}),
        "apd": (
            "step",
            np.array([p.apd for p in path]),
            {"units": "1", "long_name": "APD of the removal (eq 5.21 corrected)"},
        ),
        "apd_bic": ("step", np.array([p.bic for p in path]), {"units": "1", "long_name": "BIC after the removal"}),
        "apd_rss_sss": ("step", np.array([p.rss_sss for p in path]), {"units": "1"}),
        "apd_n_ar": ("step", np.array([len(p.ar_indices) for p in path], dtype=np.int32), {"units": "1"}),
        "apd_n_var": ("step", np.array([len(p.var_indices) for p in path], dtype=np.int32), {"units": "1"}),
    }
    coords: dict[str, Any] = {
        "time": ("time", t, {"units": "s", "long_name": "time in the averaged revolution (nominal)"}),
        "lag": ("lag", np.arange(1, na + 1, dtype=np.int32), {"units": "1"}),
        "ar_function": ("ar_function", np.arange(model.pa, dtype=np.int32), {"units": "1"}),
        "var_function": ("var_function", np.arange(model.ps, dtype=np.int32), {"units": "1"}),
        "time_mode": ("time_mode", t[::step], {"units": "s"}),
        "pole": ("pole", np.arange(na, dtype=np.int32), {"units": "1"}),
        "step": ("step", np.arange(len(path), dtype=np.int32), {"units": "1", "long_name": "APD removal step"}),
    }
    attrs = _common_attrs(tsa, fs)
    attrs.update(
        {
            "structure": model.structure,
            "basis": f["basis"],
            "ar_indices": " ".join(map(str, model.ar_basis.indices)),
            "var_indices": " ".join(map(str, model.var_basis.indices)),
            "extended_structure": ref.extended.structure,
            "apd_chosen_step": ref.chosen_step,
            "rss_sss": model.rss_sss,
            "rss_sss_percent": model.rss_sss_percent,
            "bic": model.bic,
            "condition_number": model.condition_number,
            "frozen_stable": int(stable),
            "unstable_time_fraction": unstable_frac,
            "variance_converged": int(model.variance_converged),
            "baseline_structure": baseline.structure + " (stationary AR)",
            "baseline_bic": baseline.bic,
            "baseline_rss_sss": baseline.rss_sss,
            "grid_best_pa": int(grid.attrs["best_pa"]),
            "thesis_model": "FS-TAR(32)[7,11], RSS/SSS 0.1 % (section 7.1.1, measured data)",
            "errata": errata_attr(*MODEL_ERRATA),
        }
    )
    if f["long_average"]:
        xl = tsa.long.average
        revs = tsa.long.revs_per_average
        idx = long_basis_indices(revs, g.n_planets, g.n_teeth_ring, g.n_teeth_planet)
        lb = Basis("fourier", idx)
        long = fit_fstar(xl, na=na, basis=lb, var_basis=lb, variance=f["variance"], name=f"{tsa_path} (long)")
        ls, lfrac = long.stability()
        dec = max(1, step)
        tl = np.arange(xl.size) / fs
        data.update(
            {
                "a_long": (("lag", "time_long"), long.a[:, ::dec].astype(np.float32), {"units": "1"}),
                "sigma2_long": ("time_long", long.sigma2[::dec], {"units": f"({units})2"}),
                "residual_long": ("time_long", long.residuals[::dec], {"units": units}),
            }
        )
        coords["time_long"] = ("time_long", tl[::dec], {"units": "s", "long_name": "time in the long average"})
        attrs.update(
            {
                "long_structure": long.structure,
                "long_basis": f"fourier {' '.join(map(str, idx))} (cycles per record: "
                f"{', '.join(str((i + 1) // 2) for i in idx[1::2])})",
                "long_rss_sss": long.rss_sss,
                "long_bic": long.bic,
                "long_frozen_stable": int(ls),
                "long_unstable_time_fraction": lfrac,
                "long_average_revs": revs,
            }
        )
    return write_artefact(
        xr.Dataset(data, coords=coords),
        out,
        schema=SCHEMA_MODEL,
        config=stage_config,
        title=f"FS-TAR model, {tsa.condition}",
        extra_attrs=attrs,
    )


def run_psd(stage_config: Mapping[str, Any], model_path: str | Path, out: str | Path) -> Path:
    """Frozen-time model PSD map and the mesh harmonics over time (thesis Figs 6.3-6.4)."""
    f, _m, g = _cfg(stage_config)
    md = read_artefact(model_path, schema=SCHEMA_MODEL)
    fs = float(md.attrs["sampling_rate_hz"])
    step = f["psd_time_step"]
    a = md["a"].values[:, ::step]
    s2 = md["sigma2"].values[::step]
    freq, psd = model_psd(a, s2, fs_hz=fs, n_frequencies=f["psd_frequencies"], one_sided=True)
    stable_t = ~frozen_unstable(a)
    psd[~stable_t] = np.nan  # an unstable frozen model has no PSD: never used silently
    fm = g.n_teeth_ring * float(md.attrs["mean_carrier_speed_hz"])
    hp = harmonic_power(freq, psd, mesh_frequency_hz=fm, n_harmonics=f["n_harmonics"])
    with np.errstate(divide="ignore", invalid="ignore"):
        psd_db = 10 * np.log10(psd)
        hp_db = 10 * np.log10(hp)
    order = np.argsort(np.nan_to_num(hp, nan=-np.inf), axis=1)[:, ::-1][:, :5] + 1
    units = md["signal"].attrs["units"]
    ds = xr.Dataset(
        {
            "psd_db": (
                ("time", "frequency"),
                psd_db.astype(np.float32),
                {"units": "dB", "long_name": f"10 log10 one-sided PSD, re 1 ({units})2/Hz (eq 6.5 corrected)"},
            ),
            "harmonic_power_db": (
                ("time", "harmonic"),
                hp_db,
                {"units": "dB", "long_name": "PSD at the mesh harmonics k f_m"},
            ),
            "dominant_harmonic": (
                ("time", "rank"),
                order.astype(np.int32),
                {"units": "1", "long_name": "mesh harmonics with the most power, strongest first"},
            ),
            "frozen_stable": ("time", stable_t.astype(np.int8), {"units": "1"}),
        },
        coords={
            "time": ("time", md["time"].values[::step], {"units": "s"}),
            "frequency": ("frequency", freq, {"units": "Hz"}),
            "harmonic": ("harmonic", np.arange(1, f["n_harmonics"] + 1, dtype=np.int32), {"units": "1"}),
            "rank": ("rank", np.arange(1, 6, dtype=np.int32), {"units": "1"}),
        },
    )
    finite = np.isfinite(hp_db)
    mean_db = np.where(
        finite.any(axis=0), np.where(finite, hp_db, 0).sum(axis=0) / np.maximum(finite.sum(axis=0), 1), np.nan
    )
    top = [int(k) + 1 for k in np.argsort(np.nan_to_num(mean_db, nan=-np.inf))[::-1][:5] if np.isfinite(mean_db[k])]
    attrs = {k: md.attrs[k] for k in ("condition", "synthetic", "sampling_rate_hz", "structure")}
    attrs.update(
        {
            "mesh_frequency_hz": fm,
            "masked_unstable_times": int(np.sum(~stable_t)),
            "dominant_harmonics": " ".join(map(str, top)),
            "thesis_dominant_harmonics": "healthy 7, 12, 15, 18, 22; pitted 3-4 (section 7.3)",
            "errata": errata_attr("E-TS-1"),
        }
    )
    return write_artefact(
        ds,
        out,
        schema=SCHEMA_PSD,
        config=stage_config,
        title=f"FS-TAR model PSD, {md.attrs['condition']}",
        extra_attrs=attrs,
    )

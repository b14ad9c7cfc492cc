"""FS-TAR stages (thesis chapters 5-7): the BIC order grid, the APD-refined model and the model PSD.

They model each condition's carrier TSA over one revolution (the thesis's signal, on the TSA's angle
grid: fs = samples_per_rev x mean carrier speed) and, optionally, its hunting-period average. The long
average is N_long = 24 x samples_per_rev samples long; a complete basis able to follow a planet-tooth
fault there would need harmonics up to the planet's 73 turns per hunting period (~150 functions, a
regressor of several GB), so the long model takes the AR order of the one-revolution grid and a
periodic Fourier basis at the harmonics that matter: the carrier revolution (K and 2K cycles per
K-revolution record), the planet passes (N K) and the planet's rotation relative to the carrier
(K Z_r / Z_p).

:func:`run_order_grid`, :func:`run_model` and :func:`run_psd` are the three stages; :func:`long_basis_indices`
gives the long model's basis. ``GRID_ERRATA`` and ``MODEL_ERRATA`` are the errata ids the grid and model
artefacts record; ``log`` is the module's logger.

Every stage validates its ``stage_config`` (defaults fill what is missing) and refuses, with a
:class:`~gearfault.core.errors.ConfigError`, an ``fstar.na_range`` or ``fstar.pa_range`` whose first value exceeds
the second and an ``fstar.extended_basis`` below ``fstar.pa_range[0]``; each stage also builds the gear set
``measured.gearset`` from ``gearsets``.
"""

from __future__ import annotations

import logging
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from gearfault.core.errata import errata_attr
from gearfault.core.errors import ConfigError
from gearfault.gears.kinematics import long_average_cycles
from gearfault.io.codecs.fstar import (
    FSTAR_MODEL,
    ORDER_GRID,
    PSD,
    FstarModelArtefact,
    LongModel,
    ModelContext,
    OrderGridArtefact,
    PsdArtefact,
)
from gearfault.io.codecs.measured import TSA, TsaArtefact
from gearfault.io.config import validate_config
from gearfault.io.models import named_gearset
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
GRID_ERRATA = ("E-TS-2", "E-TS-4", "E-TS-5", "E-TS-7", "E-TS-8")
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


def _context(tsa: TsaArtefact) -> ModelContext:
    """The averages' condition and their sampling rate on the angle grid: samples per revolution x mean carrier
    speed (Hz)."""
    fs = float(tsa.one_rev.samples_per_rev) * float(tsa.mean_carrier_speed_hz)
    return ModelContext(tsa.condition, tsa.synthetic, fs, float(tsa.mean_carrier_speed_hz))


def _edge_message(grid: Any, f: Mapping[str, Any]) -> str:
    """Which edge of the grid its BIC minimum lies on, and the key that widens it ("" when inside)."""
    where = {
        "na_max": f"na = {grid.best_na} is the largest AR order of the grid (fstar.na_range[1]; the BIC may fall "
        "further: widen fstar.na_range)",
        "na_min": f"na = {grid.best_na} is the smallest AR order of the grid (lower fstar.na_range[0])",
        "pa_max": f"pa = {grid.best_pa} is the largest basis size of the grid (fstar.pa_range[1]; widen it)",
    }
    edges = grid.minimum_on_edges()
    return "BIC minimum on the grid's edge: " + "; ".join(where[e] for e in edges) if edges else ""


def run_order_grid(stage_config: Mapping[str, Any], tsa_path: str | Path, out: str | Path) -> Path:
    """BIC over (na, pa) for the one-revolution TSA (thesis Fig 7.1).

    Parameters
    ----------
    stage_config : mapping
        The config; it reads ``fstar.na_range``, ``fstar.pa_range`` (inclusive ranges), ``fstar.ps_grid`` (an
        integer, or ``"pa"`` for FS-TAR(na)[pa, pa]),
        ``fstar.basis`` and ``fstar.variance`` (see the module docstring for the checks).
    tsa_path : str or Path
        The condition's TSA artefact; its one-revolution average is modelled, on the angle grid's time-equivalent
        sampling rate (samples per revolution x mean carrier speed [Hz]).
    out : str or Path
        The order-grid artefact to write (``results/fstar/{condition}_order_grid.nc``).

    Returns
    -------
    Path
        The order-grid artefact, ``out``.

    Raises
    ------
    ConfigError
        If the config is invalid (see above).
    """
    f, _m, _g = _cfg(stage_config)
    tsa = TSA.read(tsa_path)
    x = tsa.one_rev.average
    bar, update = progress_bar(f"BIC grid {tsa.condition}", "p_a column")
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
    edge = _edge_message(grid, f)
    if edge:
        log.warning("%s: %s", tsa_path, edge)
    record = OrderGridArtefact(
        context=_context(tsa),
        na=grid.na_values,
        pa=grid.pa_values,
        bic=grid.bic,
        bic_thesis_printed=grid.bic_thesis_printed,
        rss_sss=grid.rss_sss,
        solver=np.array(grid.solver, dtype=str),
        best_na=grid.best_na,
        best_pa=grid.best_pa,
        best_bic=float(np.nanmin(grid.bic)),
        best_rss_sss=float(grid.model.rss_sss),
        best_rss_sss_percent=float(grid.model.rss_sss_percent),
        estimation_sample_start=grid.t0,
        n_samples=x.size,
        ps=grid.ps,
        basis=grid.family,
        thesis_minimum="na = 32, pa = 9 (section 7.1.1, measured data)",
        minimum_on_edge=edge,
        errata=errata_attr(*GRID_ERRATA),
    )
    return ORDER_GRID.write(record, out, config=stage_config)


def long_basis_indices(n_revs: int, n_planets: int, z_ring: int, z_planet: int) -> tuple[int, ...]:
    """Fourier-family indices for a K-revolution average: G_0 and sin/cos of K, 2K, N K and K Z_r / Z_p cycles.

    Parameters
    ----------
    n_revs : int
        Carrier revolutions K of the average.
    n_planets : int
        Number of planets N.
    z_ring, z_planet : int
        Ring and planet tooth numbers Z_r, Z_p (K Z_r / Z_p is rounded to whole cycles).

    Returns
    -------
    tuple of int
        The indices of :meth:`Basis.fourier_at <gearfault.tsmodels.Basis.fourier_at>`: 0, then 2j - 1 and 2j for
        each distinct cycle count j per record, increasing.

    Raises
    ------
    InputError
        If ``n_revs`` is not positive (no whole, positive cycles).
    """
    return Basis.fourier_at(long_average_cycles(n_revs, n_planets, z_ring, z_planet)).indices


def _long_model(f: Mapping[str, Any], g: Any, tsa: TsaArtefact, na: int, fs: float, name: str) -> LongModel:
    """The FS-TAR(na) model of the long average on the periodic Fourier basis at the kinematic cycles."""
    xl = tsa.long.average
    revs = tsa.long.revs_per_average
    idx = long_basis_indices(revs, g.n_planets, g.n_teeth_ring, g.n_teeth_planet)
    lb = Basis("fourier", idx)
    long = fit_fstar(xl, na=na, basis=lb, var_basis=lb, variance=f["variance"], name=f"{name} (long)")
    ls, lfrac = long.stability()
    dec = max(1, f["psd_time_step"])
    return LongModel(
        a=long.a[:, ::dec],
        sigma2=long.sigma2[::dec],
        residual=long.residuals[::dec],
        time_s=(np.arange(xl.size) / fs)[::dec],
        structure=long.structure,
        basis=f"fourier {' '.join(map(str, idx))} (cycles per record: "
        f"{', '.join(str((i + 1) // 2) for i in idx[1::2])})",
        rss_sss=long.rss_sss,
        bic=long.bic,
        frozen_stable=bool(ls),
        unstable_time_fraction=lfrac,
        revs=revs,
    )


def run_model(stage_config: Mapping[str, Any], tsa_path: str | Path, grid_path: str | Path, out: str | Path) -> Path:
    """APD-refined FS-TAR of the one-revolution TSA, its stationary AR baseline, and the long-average model.

    The AR order is the grid's best ``na``; APD refinement starts from extended AR and variance bases.

    Parameters
    ----------
    stage_config : mapping
        The config; it reads ``fstar.basis``, ``fstar.extended_basis`` (size of both extended bases),
        ``fstar.apd_threshold``, ``fstar.apd_ar_deviation``, ``fstar.variance``, ``fstar.psd_time_step`` (decimation of the stored frozen
        modes and long model) and ``fstar.long_average`` (whether to model the long average), and the gear set's
        planet count and tooth numbers for the long model's basis.
    tsa_path : str or Path
        The condition's TSA artefact (both averages).
    grid_path : str or Path
        Its order-grid artefact (:func:`run_order_grid`).
    out : str or Path
        The model artefact to write (``results/fstar/{condition}_model.nc``).

    Returns
    -------
    Path
        Where the model artefact was written.

    Raises
    ------
    ConfigError
        If the config is invalid (module docstring).
    """
    f, _m, g = _cfg(stage_config)
    tsa = TSA.read(tsa_path)
    grid = ORDER_GRID.read(grid_path)
    ctx = _context(tsa)
    x, fs = tsa.one_rev.average, ctx.sampling_rate_hz
    na = grid.best_na
    bar, update = progress_bar(f"APD {tsa.condition}", "removal")
    with bar:
        ref = refine_basis(
            x,
            na=na,
            pa_max=f["extended_basis"],
            ps_max=f["extended_basis"],
            basis=f["basis"],
            threshold=f["apd_threshold"],
            variance=f["variance"],
            ar_deviation=f["apd_ar_deviation"],
            progress=update,
            name=str(tsa_path),
        )
    model = ref.model
    baseline = fit_fstar(x, na=na, t0=model.t0, name=str(tsa_path))
    stable, unstable_frac = model.stability()
    if unstable_frac == 1.0:
        log.warning(
            "%s: the fitted %s is unstable at every time (attribute unstable_time_fraction = 1); its PSD and "
            "distance are not defined: fit lower orders (fstar.na_range) or check the signal",
            tsa_path,
            model.structure,
        )
    step = f["psd_time_step"]
    freq, zeta = model.modal(fs_hz=fs)
    t = np.arange(x.size) / fs
    path = ref.path
    record = FstarModelArtefact(
        context=ctx,
        units=tsa.units,
        time_s=t,
        signal=x,
        prediction=model.prediction,
        residual=model.residuals,
        a=model.a,
        sigma2=model.sigma2,
        theta=model.theta,
        s=model.s,
        ar_index=np.array(model.ar_basis.indices),
        var_index=np.array(model.var_basis.indices),
        frozen_frequency_hz=freq[::step],
        frozen_damping=zeta[::step],
        time_mode_s=t[::step],
        apd_removed_kind=np.array([p.removed_kind or "-" for p in path], dtype=str),
        apd_removed_index=np.array([p.removed_index for p in path]),
        apd=np.array([p.apd for p in path]),
        apd_bic=np.array([p.bic for p in path]),
        apd_rss_sss=np.array([p.rss_sss for p in path]),
        apd_n_ar=np.array([len(p.ar_indices) for p in path]),
        apd_n_var=np.array([len(p.var_indices) for p in path]),
        structure=model.structure,
        basis=f["basis"],
        ar_indices=" ".join(map(str, model.ar_basis.indices)),
        var_indices=" ".join(map(str, model.var_basis.indices)),
        extended_structure=ref.extended.structure,
        apd_chosen_step=ref.chosen_step,
        rss_sss=model.rss_sss,
        rss_sss_percent=model.rss_sss_percent,
        bic=model.bic,
        condition_number=model.condition_number,
        frozen_stable=bool(stable),
        unstable_time_fraction=unstable_frac,
        variance_converged=bool(model.variance_converged),
        baseline_structure=baseline.structure + " (stationary AR)",
        baseline_bic=baseline.bic,
        baseline_rss_sss=baseline.rss_sss,
        grid_best_pa=grid.best_pa,
        thesis_model="FS-TAR(32)[7,11], RSS/SSS 0.1 % (section 7.1.1, measured data)",
        errata=errata_attr(*MODEL_ERRATA),
        long=_long_model(f, g, tsa, na, fs, str(tsa_path)) if f["long_average"] else None,
    )
    return FSTAR_MODEL.write(record, out, config=stage_config)


def run_psd(stage_config: Mapping[str, Any], model_path: str | Path, out: str | Path) -> Path:
    """Frozen-time model PSD map and the mesh harmonics over time (thesis Figs 6.3-6.4).

    The PSD is masked (NaN) at the times whose frozen model is unstable. The mesh frequency is the ring tooth
    number times the mean carrier speed.

    Parameters
    ----------
    stage_config : mapping
        The config; it reads ``fstar.psd_time_step`` (samples between the PSD's times), ``fstar.psd_frequencies``
        and ``fstar.n_harmonics`` (mesh harmonics tracked), and the gear set's ring tooth number.
    model_path : str or Path
        The condition's model artefact (:func:`run_model`).
    out : str or Path
        The PSD artefact to write (``results/fstar/{condition}_psd.nc``).

    Returns
    -------
    Path
        The PSD artefact's path.

    Raises
    ------
    ConfigError
        When the config is invalid, as for every stage of this module.
    """
    f, _m, g = _cfg(stage_config)
    md = FSTAR_MODEL.read(model_path)
    fs = md.context.sampling_rate_hz
    step = f["psd_time_step"]
    a = md.a[:, ::step]
    s2 = md.sigma2[::step]
    freq, psd = model_psd(a, s2, fs_hz=fs, n_frequencies=f["psd_frequencies"], one_sided=True)
    stable_t = ~frozen_unstable(a)
    psd[~stable_t] = np.nan  # an unstable frozen model has no PSD: never used silently
    n_bad = int(np.sum(~stable_t))
    if n_bad == stable_t.size:
        log.warning(
            "%s: the frozen-time model %s is unstable at every one of its %d times, so its PSD map is all NaN "
            "(attribute masked_unstable_times); fit lower orders (fstar.na_range) or check the signal",
            model_path,
            md.structure,
            n_bad,
        )
    elif n_bad:
        log.info("%s: unstable at %d of %d times; those times of the PSD map are NaN", model_path, n_bad, a.shape[1])
    fm = g.n_teeth_ring * md.context.mean_carrier_speed_hz
    hp = harmonic_power(freq, psd, mesh_frequency_hz=fm, n_harmonics=f["n_harmonics"])
    with np.errstate(divide="ignore", invalid="ignore"):
        psd_db = 10 * np.log10(psd)
        hp_db = 10 * np.log10(hp)
    order = np.argsort(np.nan_to_num(hp, nan=-np.inf), axis=1)[:, ::-1][:, :5] + 1
    finite = np.isfinite(hp_db)
    mean_db = np.where(
        finite.any(axis=0), np.where(finite, hp_db, 0).sum(axis=0) / np.maximum(finite.sum(axis=0), 1), np.nan
    )
    top = [int(k) + 1 for k in np.argsort(np.nan_to_num(mean_db, nan=-np.inf))[::-1][:5] if np.isfinite(mean_db[k])]
    record = PsdArtefact(
        condition=md.context.condition,
        synthetic=md.context.synthetic,
        sampling_rate_hz=fs,
        structure=md.structure,
        units=md.units,
        time_s=md.time_s[::step],
        frequency_hz=freq,
        psd_db=psd_db,
        harmonic_power_db=hp_db,
        dominant_harmonic=order,
        frozen_stable=stable_t,
        mesh_frequency_hz=fm,
        masked_unstable_times=int(np.sum(~stable_t)),
        dominant_harmonics=" ".join(map(str, top)),
        thesis_dominant_harmonics="healthy 7, 12, 15, 18, 22; pitted 3-4 (section 7.3)",
        errata=errata_attr("E-TS-1"),
    )
    return PSD.write(record, out, config=stage_config)

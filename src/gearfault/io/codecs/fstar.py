"""Codecs of the FS-TAR artefacts: the BIC order grid, the APD-refined model (with its long-average model) and the
frozen-time model PSD."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import xarray as xr

from gearfault.core.typing import FloatArray
from gearfault.io.codecs._codec import Codec, Layout, Provenance, Var, attrs, var
from gearfault.io.schemas import SCHEMA_GRID, SCHEMA_MODEL, SCHEMA_PSD

__all__ = [
    "FSTAR_MODEL",
    "ORDER_GRID",
    "PSD",
    "SCHEMA_GRID",
    "SCHEMA_MODEL",
    "SCHEMA_PSD",
    "FstarModelArtefact",
    "LongModel",
    "ModelContext",
    "OrderGridArtefact",
    "PsdArtefact",
]

SIGN_CONVENTION = "x[t] + sum_i a_i[t] x[t-i] = w[t], w[t] ~ N(0, sigma2[t])"


@dataclass(frozen=True)
class ModelContext:
    """What every FS-TAR artefact says about the averages it models.

    Attributes
    ----------
    condition : str
    synthetic : bool
    sampling_rate_hz : float
        The averages' rate on the angle grid (samples per revolution x mean carrier speed, Hz).
    mean_carrier_speed_hz : float
    """

    condition: str
    synthetic: bool
    sampling_rate_hz: float
    mean_carrier_speed_hz: float

    def attrs(self) -> dict[str, object]:
        return {
            "condition": self.condition,
            "synthetic": int(self.synthetic),
            "sampling_rate_hz": self.sampling_rate_hz,
            "mean_carrier_speed_hz": float(self.mean_carrier_speed_hz),
            "sign_convention": SIGN_CONVENTION,
        }

    @classmethod
    def of(cls, ds: xr.Dataset) -> ModelContext:
        a = ds.attrs
        return cls(
            str(a["condition"]),
            bool(int(a["synthetic"])),
            float(a["sampling_rate_hz"]),
            float(a["mean_carrier_speed_hz"]),
        )


# ------------------------------------------------------------------------------------------------ order grid
@dataclass(frozen=True)
class OrderGridArtefact:
    """The BIC table of the FS-TAR order grid over (n_a, p_a) for one condition (thesis Fig 7.1).

    Attributes
    ----------
    context : ModelContext
    na, pa : ndarray of int
    bic, bic_thesis_printed, rss_sss : ndarray, shape (n_na, n_pa)
    solver : ndarray of str, shape (n_pa,)
        The path each p_a took ("cholesky" or "qr").
    best_na, best_pa : int
    best_bic, best_rss_sss, best_rss_sss_percent : float
    estimation_sample_start, n_samples, ps : int
    basis : str
    thesis_minimum : str
    errata : str
    """

    context: ModelContext
    na: np.ndarray
    pa: np.ndarray
    bic: FloatArray
    bic_thesis_printed: FloatArray
    rss_sss: FloatArray
    solver: np.ndarray
    best_na: int
    best_pa: int
    best_bic: float
    best_rss_sss: float
    best_rss_sss_percent: float
    estimation_sample_start: int
    n_samples: int
    ps: int
    basis: str
    thesis_minimum: str
    errata: str
    provenance: Provenance | None = field(default=None, compare=False)


_GRID = Layout(
    variables=(
        Var("bic", ("na", "pa"), "1", "BIC = -2 ln L + (na pa + ps) ln N'"),
        Var(
            "bic_thesis_printed",
            ("na", "pa"),
            "1",
            "eq 5.19 as printed (e^2/sigma^4; not scale invariant, E-TS-2)",
        ),
        Var("rss_sss", ("na", "pa"), "1", "RSS/SSS (a ratio)"),
        Var("solver", "pa", "1", dtype=str),
    ),
    coords=(
        Var("na", "na", "1", "AR order", dtype=np.int32),
        Var("pa", "pa", "1", "AR basis size", dtype=np.int32),
    ),
    attributes=attrs(
        ("best_na", int),
        ("best_pa", int),
        ("best_bic", float),
        ("best_rss_sss", float),
        ("best_rss_sss_percent", float),
        ("estimation_sample_start", int),
        ("n_samples", int),
        ("ps", int),
        "basis",
        "thesis_minimum",
        "errata",
    ),
)


def grid_to_dataset(g: OrderGridArtefact) -> xr.Dataset:
    ds = _GRID.encode(g)
    ds.attrs = g.context.attrs() | ds.attrs
    return ds


def grid_from_dataset(ds: xr.Dataset, provenance: Provenance) -> OrderGridArtefact:
    return OrderGridArtefact(**_GRID.decode(ds), context=ModelContext.of(ds), provenance=provenance)


ORDER_GRID = Codec(
    SCHEMA_GRID, grid_to_dataset, grid_from_dataset, lambda g: f"FS-TAR BIC order grid, {g.context.condition}"
)


# ------------------------------------------------------------------------------------------------ model
@dataclass(frozen=True)
class LongModel:
    """The FS-TAR model of the long (hunting-period) average, decimated in time for storage.

    Attributes
    ----------
    a : ndarray, shape (n_a, n_time_long)
        AR coefficient trajectories (stored as float32).
    sigma2, residual : ndarray, shape (n_time_long,)
    time_s : ndarray, shape (n_time_long,)
    structure, basis : str
    rss_sss, bic, unstable_time_fraction : float
    frozen_stable : bool
    revs : int
        Carrier revolutions the average spans.
    """

    a: FloatArray
    sigma2: FloatArray
    residual: FloatArray
    time_s: FloatArray
    structure: str
    basis: str
    rss_sss: float
    bic: float
    frozen_stable: bool
    unstable_time_fraction: float
    revs: int


@dataclass(frozen=True)
class FstarModelArtefact:
    """The APD-refined FS-TAR model of one condition's one-revolution TSA (thesis Fig 7.2), its stationary AR
    baseline, the APD path, and optionally the long-average model.

    Attributes
    ----------
    context : ModelContext
    units : str
        Units of the modelled signal.
    time_s : ndarray, shape (n,)
    signal, prediction, residual, sigma2 : ndarray, shape (n,)
    a : ndarray, shape (n_a, n)
    theta : ndarray, shape (n_a, p_a)
    s : ndarray, shape (p_s,)
    ar_index, var_index : ndarray of int
    frozen_frequency_hz, frozen_damping : ndarray, shape (n_time_mode, n_a)
    time_mode_s : ndarray
    apd_removed_kind : ndarray of str
    apd_removed_index, apd_n_ar, apd_n_var : ndarray of int
    apd, apd_bic, apd_rss_sss : ndarray
    structure, basis, ar_indices, var_indices, extended_structure : str
    apd_chosen_step : int
    rss_sss, rss_sss_percent, bic, condition_number, unstable_time_fraction : float
    frozen_stable, variance_converged : bool
    baseline_structure : str
    baseline_bic, baseline_rss_sss : float
    grid_best_pa : int
    thesis_model, errata : str
    long : LongModel, optional
    """

    context: ModelContext
    units: str
    time_s: FloatArray
    signal: FloatArray
    prediction: FloatArray
    residual: FloatArray
    a: FloatArray
    sigma2: FloatArray
    theta: FloatArray
    s: FloatArray
    ar_index: np.ndarray
    var_index: np.ndarray
    frozen_frequency_hz: FloatArray
    frozen_damping: FloatArray
    time_mode_s: FloatArray
    apd_removed_kind: np.ndarray
    apd_removed_index: np.ndarray
    apd: FloatArray
    apd_bic: FloatArray
    apd_rss_sss: FloatArray
    apd_n_ar: np.ndarray
    apd_n_var: np.ndarray
    structure: str
    basis: str
    ar_indices: str
    var_indices: str
    extended_structure: str
    apd_chosen_step: int
    rss_sss: float
    rss_sss_percent: float
    bic: float
    condition_number: float
    frozen_stable: bool
    unstable_time_fraction: float
    variance_converged: bool
    baseline_structure: str
    baseline_bic: float
    baseline_rss_sss: float
    grid_best_pa: int
    thesis_model: str
    errata: str
    long: LongModel | None = None
    provenance: Provenance | None = field(default=None, compare=False)

    @property
    def na(self) -> int:
        """AR order."""
        return int(self.a.shape[0])


def _u(m: FstarModelArtefact) -> str:
    return m.units


def _u2(m: FstarModelArtefact) -> str:
    return f"({m.units})2"


_MODEL = Layout(
    variables=(
        Var("signal", "time", _u, "one-revolution carrier TSA"),
        Var("prediction", "time", _u, "one-step-ahead prediction"),
        Var("residual", "time", _u, "prediction error"),
        Var("a", ("lag", "time"), "1", "AR coefficient trajectories a_i[t]"),
        Var("sigma2", "time", _u2, "innovations variance"),
        Var("theta", ("lag", "ar_function"), "1", "AR projection coefficients"),
        Var("s", "var_function", _u2, "variance projection coefficients"),
        Var("ar_index", "ar_function", "1", dtype=np.int32),
        Var("var_index", "var_function", "1", dtype=np.int32),
        Var(
            "frozen_frequency_hz",
            ("time_mode", "pole"),
            "Hz",
            "frozen-time natural frequency (eq 5.10)",
            name="frozen_frequency",
        ),
        Var("frozen_damping", ("time_mode", "pole"), "1", "frozen damping ratio"),
        Var("apd_removed_kind", "step", "1", dtype=str),
        Var("apd_removed_index", "step", "1", dtype=np.int32),
        Var("apd", "step", "1", "APD of the removal (eq 5.21 corrected)"),
        Var("apd_bic", "step", "1", "BIC after the removal"),
        Var("apd_rss_sss", "step", "1"),
        Var("apd_n_ar", "step", "1", dtype=np.int32),
        Var("apd_n_var", "step", "1", dtype=np.int32),
    ),
    coords=(
        Var("time_s", "time", "s", "time in the averaged revolution (nominal)", name="time"),
        Var("time_mode_s", "time_mode", "s", name="time_mode"),
    ),
    attributes=attrs(
        "structure",
        "basis",
        "ar_indices",
        "var_indices",
        "extended_structure",
        ("apd_chosen_step", int),
        ("rss_sss", float),
        ("rss_sss_percent", float),
        ("bic", float),
        ("condition_number", float),
        ("frozen_stable", bool),
        ("unstable_time_fraction", float),
        ("variance_converged", bool),
        "baseline_structure",
        ("baseline_bic", float),
        ("baseline_rss_sss", float),
        ("grid_best_pa", int),
        "thesis_model",
        "errata",
    ),
)
_LONG = Layout(
    variables=(
        Var("a", ("lag", "time_long"), "1", name="a_long", dtype=np.float32),
        Var("sigma2", "time_long", lambda lg: lg.units2, name="sigma2_long"),
        Var("residual", "time_long", lambda lg: lg.units, name="residual_long"),
    ),
    coords=(Var("time_s", "time_long", "s", "time in the long average", name="time_long"),),
    attributes=attrs(
        ("structure", str, "long_structure"),
        ("basis", str, "long_basis"),
        ("rss_sss", float, "long_rss_sss"),
        ("bic", float, "long_bic"),
        ("frozen_stable", bool, "long_frozen_stable"),
        ("unstable_time_fraction", float, "long_unstable_time_fraction"),
        ("revs", int, "long_average_revs"),
    ),
)


@dataclass(frozen=True)
class _WithUnits:
    """A long model seen with the units of its signal (the long layout's units)."""

    long: LongModel
    units: str

    def __getattr__(self, name: str) -> object:
        return getattr(self.long, name)

    @property
    def units2(self) -> str:
        return f"({self.units})2"


def model_to_dataset(m: FstarModelArtefact) -> xr.Dataset:
    na = m.na
    ds = _MODEL.encode(m).assign_coords(
        lag=var(np.arange(1, na + 1, dtype=np.int32), "lag", "1"),
        ar_function=var(np.arange(m.theta.shape[1], dtype=np.int32), "ar_function", "1"),
        var_function=var(np.arange(m.s.size, dtype=np.int32), "var_function", "1"),
        pole=var(np.arange(na, dtype=np.int32), "pole", "1"),
        step=var(np.arange(m.apd.size, dtype=np.int32), "step", "1", "APD removal step"),
    )
    attrs_ = m.context.attrs() | ds.attrs
    if m.long is not None:
        long = _LONG.encode(_WithUnits(m.long, m.units))
        ds = ds.assign_coords(time_long=long["time_long"]).assign(dict(long.data_vars))
        attrs_ |= long.attrs
    ds.attrs = attrs_
    return ds


def model_from_dataset(ds: xr.Dataset, provenance: Provenance) -> FstarModelArtefact:
    long = LongModel(**_LONG.decode(ds)) if "a_long" in ds else None
    return FstarModelArtefact(
        **_MODEL.decode(ds),
        context=ModelContext.of(ds),
        units=str(ds["signal"].attrs["units"]),
        long=long,
        provenance=provenance,
    )


FSTAR_MODEL = Codec(
    SCHEMA_MODEL, model_to_dataset, model_from_dataset, lambda m: f"FS-TAR model, {m.context.condition}"
)


# ------------------------------------------------------------------------------------------------ model PSD
@dataclass(frozen=True)
class PsdArtefact:
    """The frozen-time PSD map of one condition's model and its mesh harmonics over time (thesis Figs 6.3-6.4).

    Attributes
    ----------
    condition : str
    synthetic : bool
    sampling_rate_hz : float
    structure : str
    units : str
        Units of the modelled signal (the PSD is in dB re 1 units**2/Hz).
    time_s, frequency_hz : ndarray
    psd_db : ndarray, shape (n_time, n_frequency)
        NaN where the frozen model is unstable (stored as float32).
    harmonic_power_db : ndarray, shape (n_time, n_harmonics)
    dominant_harmonic : ndarray of int, shape (n_time, 5)
    frozen_stable : ndarray of bool, shape (n_time,)
    mesh_frequency_hz : float
    masked_unstable_times : int
    dominant_harmonics : str
        The five strongest mesh harmonics on time average, strongest first.
    thesis_dominant_harmonics, errata : str
    """

    condition: str
    synthetic: bool
    sampling_rate_hz: float
    structure: str
    units: str
    time_s: FloatArray
    frequency_hz: FloatArray
    psd_db: FloatArray
    harmonic_power_db: FloatArray
    dominant_harmonic: np.ndarray
    frozen_stable: np.ndarray
    mesh_frequency_hz: float
    masked_unstable_times: int
    dominant_harmonics: str
    thesis_dominant_harmonics: str
    errata: str
    provenance: Provenance | None = field(default=None, compare=False)


_PSD = Layout(
    variables=(
        Var(
            "psd_db",
            ("time", "frequency"),
            "dB",
            lambda p: f"10 log10 one-sided PSD, re 1 ({p.units})2/Hz (eq 6.5 corrected)",
            dtype=np.float32,
        ),
        Var("harmonic_power_db", ("time", "harmonic"), "dB", "PSD at the mesh harmonics k f_m"),
        Var(
            "dominant_harmonic",
            ("time", "rank"),
            "1",
            "mesh harmonics with the most power, strongest first",
            dtype=np.int32,
        ),
        Var("frozen_stable", "time", "1", flag=True),
    ),
    coords=(Var("time_s", "time", "s", name="time"), Var("frequency_hz", "frequency", "Hz", name="frequency")),
    attributes=attrs(
        "condition",
        ("synthetic", bool),
        ("sampling_rate_hz", float),
        "structure",
        ("mesh_frequency_hz", float),
        ("masked_unstable_times", int),
        "dominant_harmonics",
        "thesis_dominant_harmonics",
        "errata",
    ),
)


def psd_to_dataset(p: PsdArtefact) -> xr.Dataset:
    return _PSD.encode(p).assign_coords(
        harmonic=var(np.arange(1, p.harmonic_power_db.shape[1] + 1, dtype=np.int32), "harmonic", "1"),
        rank=var(np.arange(1, p.dominant_harmonic.shape[1] + 1, dtype=np.int32), "rank", "1"),
    )


def psd_from_dataset(ds: xr.Dataset, provenance: Provenance) -> PsdArtefact:
    units = str(ds["psd_db"].attrs["long_name"]).partition("re 1 (")[2].partition(")2/Hz")[0]
    return PsdArtefact(**_PSD.decode(ds), units=units, provenance=provenance)


PSD = Codec(SCHEMA_PSD, psd_to_dataset, psd_from_dataset, lambda p: f"FS-TAR model PSD, {p.condition}")

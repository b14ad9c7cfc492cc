"""Codecs of the FS-TAR artefacts: the BIC order grid, the APD-refined model (with its long-average model) and the
frozen-time model PSD."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import xarray as xr

from gearfault.core.typing import FloatArray
from gearfault.io.codecs._codec import (
    TIME_ATTRS,
    TIME_UNITS,
    Codec,
    Layout,
    Provenance,
    Var,
    attrs,
    decibel_attrs,
    flag_attrs,
    var,
)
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
        The modelled condition.
    synthetic : bool
        True for a model of the synthetic rig's data (stored as 0/1).
    sampling_rate_hz : float
        The averages' rate on the angle grid: samples per revolution x mean carrier speed [Hz].
    mean_carrier_speed_hz : float
        Mean carrier speed of the record the averages come from [Hz].
    """

    condition: str
    synthetic: bool
    sampling_rate_hz: float
    mean_carrier_speed_hz: float

    def attrs(self) -> dict[str, object]:
        """The context as global attributes, with the AR sign convention (:data:`SIGN_CONVENTION`).

        Returns
        -------
        dict of str to object
            ``condition``, ``synthetic`` (0/1), ``sampling_rate_hz``, ``mean_carrier_speed_hz`` and
            ``sign_convention``.
        """
        return {
            "condition": self.condition,
            "synthetic": int(self.synthetic),
            "sampling_rate_hz": self.sampling_rate_hz,
            "mean_carrier_speed_hz": float(self.mean_carrier_speed_hz),
            "sign_convention": SIGN_CONVENTION,
        }

    @classmethod
    def of(cls, ds: xr.Dataset) -> ModelContext:
        """The context stored in an FS-TAR artefact's attributes.

        Parameters
        ----------
        ds : xarray.Dataset
            A dataset whose attributes :meth:`attrs` wrote.

        Returns
        -------
        ModelContext
        """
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
        The condition and the averages' rate.
    na : ndarray of int
        AR orders n_a of the grid (coordinate ``na``).
    pa : ndarray of int
        AR basis sizes p_a (coordinate ``pa``).
    bic : ndarray, shape (n_na, n_pa)
        BIC = -2 ln L + (na pa + ps) ln N' on the common estimation sample [-].
    bic_thesis_printed : ndarray, shape (n_na, n_pa)
        Eq 5.19 as printed (e^2/sigma^4; not scale invariant, E-TS-2), for comparison only.
    rss_sss : ndarray, shape (n_na, n_pa)
        RSS/SSS of each model as a ratio [-] (not percent, E-TS-7).
    solver : ndarray of str, shape (n_pa,)
        The least-squares path each p_a took ("cholesky", "qr" or "lstsq").
    best_na : int
        AR order at the BIC minimum.
    best_pa : int
        Basis size at the BIC minimum.
    best_bic : float
        The smallest BIC of the table (NaN entries ignored).
    best_rss_sss : float
        RSS/SSS of the chosen model, refitted by QR on the same sample, as a ratio.
    best_rss_sss_percent : float
        The same in percent.
    estimation_sample_start : int
        First sample of the common estimation sample (0-based; the grid's largest n_a).
    n_samples : int
        Samples of the modelled one-revolution TSA.
    ps : int
        Variance basis size p_s of every model of the grid (``fstar.ps_grid``).
    basis : str
        The basis family of the grid.
    thesis_minimum : str
        Where the thesis finds the minimum (na = 32, pa = 9, section 7.1.1, measured data).
    minimum_on_edge : str
        Empty when the BIC minimum lies inside the grid; otherwise which edge it lies on and the config key that
        widens the grid (the stage also logs it as a warning).
    errata : str
        The thesis errata that concern the grid (E-TS-2, E-TS-4, E-TS-7, E-TS-8), one ``ID: summary`` line each.
    provenance : Provenance or None
        Where the grid was read from; None for one built in memory.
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
    minimum_on_edge: str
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
        Var("solver", "pa", "1", "least-squares path of the fits with this AR basis size", dtype=str),
    ),
    coords=(
        Var("na", "na", "1", "AR order n_a", dtype=np.int32),
        Var("pa", "pa", "1", "AR basis size p_a", dtype=np.int32),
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
        "minimum_on_edge",
        "errata",
    ),
)


def grid_to_dataset(g: OrderGridArtefact) -> xr.Dataset:
    """The dataset of an :class:`OrderGridArtefact`, context first (the writer half of :data:`ORDER_GRID`).

    Parameters
    ----------
    g : OrderGridArtefact
        BIC, RSS/SSS and solver of every (n_a, p_a), and the minimum.

    Returns
    -------
    xarray.Dataset
        The three (na, pa) tables and ``solver``, with the context's attributes before the grid's own.
    """
    ds = _GRID.encode(g)
    ds.attrs = g.context.attrs() | ds.attrs
    return ds


def grid_from_dataset(ds: xr.Dataset, provenance: Provenance) -> OrderGridArtefact:
    """The :class:`OrderGridArtefact` of an order-grid dataset (the reader half of :data:`ORDER_GRID`).

    Parameters
    ----------
    ds, provenance
        The grid's dataset, context attributes included, then its provenance.

    Returns
    -------
    OrderGridArtefact
        The grid, its context read back by :meth:`ModelContext.of`.
    """
    return OrderGridArtefact(**_GRID.decode(ds), context=ModelContext.of(ds), provenance=provenance)


ORDER_GRID = Codec(
    SCHEMA_GRID, grid_to_dataset, grid_from_dataset, lambda g: f"FS-TAR BIC order grid, {g.context.condition}"
)


# ------------------------------------------------------------------------------------------------ model
@dataclass(frozen=True)
class LongModel:
    """The FS-TAR model of the long (hunting-period) average, decimated in time for storage.

    Every ``fstar.psd_time_step``-th sample is kept. In the model artefact its variables and attributes carry a
    ``_long`` suffix or a ``long_`` prefix.

    Attributes
    ----------
    a : ndarray, shape (n_a, n_time_long)
        AR coefficient trajectories a_i[t] [-] (stored as float32, ``a_long``).
    sigma2 : ndarray, shape (n_time_long,)
        Innovations variance, in the squared units of the signal (``sigma2_long``).
    residual : ndarray, shape (n_time_long,)
        One-step prediction errors, in the units of the signal (``residual_long``).
    time_s : ndarray, shape (n_time_long,)
        Time in the long average at the angle-grid rate [s] (coordinate ``time_long``).
    structure : str
        The model's structure, ``FS-TAR(na)[pa,ps]``.
    basis : str
        The periodic Fourier basis: its function indices and the cycles per record they stand for.
    rss_sss : float
        RSS/SSS as a ratio.
    bic : float
        The model's BIC.
    frozen_stable : bool
        True if every frozen AR pole lies inside the unit circle at every time.
    unstable_time_fraction : float
        Fraction of times with a frozen pole on or outside the unit circle [-].
    revs : int
        Carrier revolutions the average spans (``long_average_revs``).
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
        The condition and the averages' rate.
    units : str
        Units of the modelled signal (those of ``signal``).
    time_s : ndarray, shape (n,)
        Time in the averaged revolution at the angle-grid rate [s] (coordinate ``time``).
    signal : ndarray, shape (n,)
        The modelled one-revolution carrier TSA, in ``units``.
    prediction : ndarray, shape (n,)
        One-step-ahead prediction, in ``units``.
    residual : ndarray, shape (n,)
        Prediction error, in ``units``; NaN before the estimation sample starts.
    sigma2 : ndarray, shape (n,)
        Innovations variance trajectory, in ``units`` squared.
    a : ndarray, shape (n_a, n)
        AR coefficient trajectories a_i[t] [-], in the sign convention :data:`SIGN_CONVENTION`.
    theta : ndarray, shape (n_a, p_a)
        AR projection coefficients [-] (row i is lag i + 1).
    s : ndarray, shape (p_s,)
        Variance projection coefficients, in ``units`` squared.
    ar_index : ndarray of int, shape (p_a,)
        Indices of the AR basis functions kept (coordinate ``ar_function``).
    var_index : ndarray of int, shape (p_s,)
        Indices of the variance basis functions kept.
    frozen_frequency_hz : ndarray, shape (n_time_mode, n_a)
        Frozen-time natural frequencies [Hz] (eq 5.10; ``frozen_frequency``), sorted at each time.
    frozen_damping : ndarray, shape (n_time_mode, n_a)
        Frozen-time damping ratios [-].
    time_mode_s : ndarray, shape (n_time_mode,)
        Times of the frozen-time modes [s]: every ``fstar.psd_time_step``-th sample (coordinate ``time_mode``).
    apd_removed_kind : ndarray of str, shape (n_step,)
        What each APD step removed: "ar" or "var" ("-" at step 0, the extended model).
    apd_removed_index : ndarray of int, shape (n_step,)
        The basis function each step removed (-1 at step 0).
    apd : ndarray, shape (n_step,)
        APD of each removal against the extended model (eq 5.21 corrected) [-].
    apd_bic : ndarray, shape (n_step,)
        BIC after each removal.
    apd_rss_sss : ndarray, shape (n_step,)
        RSS/SSS after each removal, as a ratio.
    apd_n_ar : ndarray of int, shape (n_step,)
        AR functions left after each step.
    apd_n_var : ndarray of int, shape (n_step,)
        Variance functions left after each step.
    structure : str
        The final structure, ``FS-TAR(na)[pa,ps]``.
    basis : str
        The basis family (``fstar.basis``).
    ar_indices : str
        ``ar_index`` as space-separated text.
    var_indices : str
        ``var_index`` as space-separated text.
    extended_structure : str
        The extended model the APD starts from, FS-TAR(na)[pa_max,ps_max].
    apd_chosen_step : int
        Index of the final structure on the APD path.
    rss_sss : float
        RSS/SSS of the final model, as a ratio (E-TS-7).
    rss_sss_percent : float
        The same in percent.
    bic : float
        BIC of the final model.
    condition_number : float
        Condition number of its column-scaled regressor matrix.
    frozen_stable : bool
        True if every frozen AR pole lies inside the unit circle at every time.
    unstable_time_fraction : float
        Fraction of times with a frozen pole on or outside the unit circle [-].
    variance_converged : bool
        Whether the variance estimation converged.
    baseline_structure : str
        Structure of the stationary AR baseline of the same order, on the same sample.
    baseline_bic : float
        BIC of the baseline.
    baseline_rss_sss : float
        RSS/SSS of the baseline, as a ratio.
    grid_best_pa : int
        The basis size at the order grid's BIC minimum.
    thesis_model : str
        The thesis's model (FS-TAR(32)[7,11], RSS/SSS 0.1 %, section 7.1.1, measured data).
    errata : str
        The thesis errata that concern the model (E-TS-2 to E-TS-8), one ``ID: summary`` line each.
    long : LongModel, optional
        The long-average model (``fstar.long_average``), or None.
    provenance : Provenance or None
        Where the model was read from; None for one built in memory.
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
        Var("ar_index", "ar_function", "1", "index of the kept AR basis function in the basis", dtype=np.int32),
        Var(
            "var_index",
            "var_function",
            "1",
            "index of the kept variance basis function in the basis",
            dtype=np.int32,
        ),
        Var(
            "frozen_frequency_hz",
            ("time_mode", "pole"),
            "Hz",
            "frozen-time natural frequency (eq 5.10)",
            name="frozen_frequency",
        ),
        Var("frozen_damping", ("time_mode", "pole"), "1", "frozen damping ratio"),
        Var(
            "apd_removed_kind",
            "step",
            "1",
            "kind of basis function the APD step removed (ar, var; - for the extended model)",
            dtype=str,
        ),
        Var(
            "apd_removed_index",
            "step",
            "1",
            "index of the basis function the APD step removed (-1 for the extended model)",
            dtype=np.int32,
        ),
        Var("apd", "step", "1", "APD of the removal (eq 5.21 corrected)"),
        Var("apd_bic", "step", "1", "BIC after the removal"),
        Var("apd_rss_sss", "step", "1", "RSS/SSS after the removal (a ratio)"),
        Var("apd_n_ar", "step", "1", "AR basis functions left after the APD step", dtype=np.int32),
        Var("apd_n_var", "step", "1", "variance basis functions left after the APD step", dtype=np.int32),
    ),
    coords=(
        Var(
            "time_s",
            "time",
            TIME_UNITS,
            "time in the averaged revolution at the angle-grid rate, from its start",
            name="time",
            extra=TIME_ATTRS,
        ),
        Var(
            "time_mode_s",
            "time_mode",
            TIME_UNITS,
            "time of the frozen-time modes in the averaged revolution, from its start",
            name="time_mode",
            extra=TIME_ATTRS,
        ),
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
        Var(
            "a",
            ("lag", "time_long"),
            "1",
            "AR coefficient trajectories a_i[t] of the long-average model",
            name="a_long",
            dtype=np.float32,
        ),
        Var(
            "sigma2",
            "time_long",
            lambda lg: lg.units2,
            "innovations variance of the long-average model",
            name="sigma2_long",
        ),
        Var(
            "residual",
            "time_long",
            lambda lg: lg.units,
            "one-step prediction error of the long-average model",
            name="residual_long",
        ),
    ),
    coords=(
        Var(
            "time_s",
            "time_long",
            TIME_UNITS,
            "time in the long average at the angle-grid rate, from its start",
            name="time_long",
            extra=TIME_ATTRS,
        ),
    ),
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
    """The dataset of an :class:`FstarModelArtefact` and its long model, if any (writer of :data:`FSTAR_MODEL`).

    Parameters
    ----------
    m : FstarModelArtefact
        The refined model, its APD path and baseline, and the long model if there is one.

    Returns
    -------
    xarray.Dataset
        The layout with ``lag``, ``ar_function``, ``var_function``, ``pole`` and ``step`` indices, the context's
        attributes, and the long model's ``*_long`` variables and ``long_*`` attributes when it has one.
    """
    na = m.na
    ds = _MODEL.encode(m).assign_coords(
        lag=var(np.arange(1, na + 1, dtype=np.int32), "lag", "1"),
        ar_function=var(np.arange(m.theta.shape[1], dtype=np.int32), "ar_function", "1"),
        var_function=var(np.arange(m.s.size, dtype=np.int32), "var_function", "1"),
        pole=var(np.arange(na, dtype=np.int32), "pole", "1"),
        step=var(np.arange(m.apd.size, dtype=np.int32), "step", "1", "APD removal step (0 is the extended model)"),
    )
    attrs_ = m.context.attrs() | ds.attrs
    if m.long is not None:
        long = _LONG.encode(_WithUnits(m.long, m.units))
        ds = ds.assign_coords(time_long=long["time_long"]).assign(dict(long.data_vars))
        attrs_ |= long.attrs
    ds.attrs = attrs_
    return ds


def model_from_dataset(ds: xr.Dataset, provenance: Provenance) -> FstarModelArtefact:
    """The :class:`FstarModelArtefact` of an FS-TAR model dataset (the reader half of :data:`FSTAR_MODEL`).

    Parameters
    ----------
    ds, provenance
        A model dataset (``a_long`` marks a long model) and the provenance to keep.

    Returns
    -------
    FstarModelArtefact
        With ``units`` from the ``signal`` variable and a :class:`LongModel` when ``a_long`` is present.
    """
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
        Which condition was modelled.
    synthetic : bool
        Whether the model is of synthetic data.
    sampling_rate_hz : float
        The model's rate on the angle grid [Hz].
    structure : str
        The model's structure.
    units : str
        Units of the modelled signal (the PSD is in dB re 1 units**2/Hz).
    time_s : ndarray, shape (n_time,)
        Times of the map [s]: the model's, every ``fstar.psd_time_step``-th sample.
    frequency_hz : ndarray, shape (n_frequency,)
        Frequency grid of the one-sided PSD [Hz].
    psd_db : ndarray, shape (n_time, n_frequency)
        10 log10 of the one-sided PSD re 1 units**2/Hz [dB] (eq 6.5 corrected); NaN where the frozen model is
        unstable (stored as float32).
    harmonic_power_db : ndarray, shape (n_time, n_harmonics)
        PSD at the grid point nearest each mesh harmonic k f_m [dB]; NaN above the grid.
    dominant_harmonic : ndarray of int, shape (n_time, 5)
        The mesh harmonics k with the most power at each time, strongest first.
    frozen_stable : ndarray of bool, shape (n_time,)
        True where the frozen AR part is stable (stored as 0/1).
    mesh_frequency_hz : float
        Mesh frequency f_m = Z_r x mean carrier speed [Hz].
    masked_unstable_times : int
        Times whose PSD is NaN because the frozen model is unstable there.
    dominant_harmonics : str
        The five strongest mesh harmonics on time average, strongest first.
    thesis_dominant_harmonics : str
        The thesis's (section 7.3): healthy 7, 12, 15, 18, 22; pitted 3-4.
    errata : str
        The thesis erratum on the PSD (E-TS-1), as an ``ID: summary`` line.
    provenance : Provenance or None
        Where the map was read from; None for one built in memory.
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
            "1",
            lambda p: f"one-sided PSD level in dB, 10 log10 of the PSD re 1 ({p.units})2/Hz (eq 6.5 corrected)",
            dtype=np.float32,
        ),
        Var(
            "harmonic_power_db",
            ("time", "harmonic"),
            "1",
            lambda p: f"PSD level in dB at the mesh harmonics k f_m, re 1 ({p.units})2/Hz",
        ),
        Var(
            "dominant_harmonic",
            ("time", "rank"),
            "1",
            "mesh harmonics with the most power, strongest first",
            dtype=np.int32,
        ),
        Var(
            "frozen_stable",
            "time",
            "1",
            "1 where the frozen-time AR part is stable",
            flag=True,
            extra=flag_attrs("unstable stable"),
        ),
    ),
    coords=(
        Var(
            "time_s",
            "time",
            TIME_UNITS,
            "time in the averaged revolution at the model's rate, from its start",
            name="time",
            extra=TIME_ATTRS,
        ),
        Var("frequency_hz", "frequency", "Hz", "frequency of the one-sided PSD", name="frequency"),
    ),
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
    """The dataset :data:`PSD` writes for a :class:`PsdArtefact`.

    Parameters
    ----------
    p : PsdArtefact
        A PSD map [dB] over time and frequency, with the mesh harmonics.

    Returns
    -------
    xarray.Dataset
        The layout with ``harmonic`` (1-based) and ``rank`` coordinates; the levels in dB have units "1" and
        ``decibel_reference`` / ``decibel_reference_units`` (the PSD's units, ``(<units>)2 Hz-1``), from which
        ``units`` is read back.
    """
    ds = _PSD.encode(p).assign_coords(
        harmonic=var(
            np.arange(1, p.harmonic_power_db.shape[1] + 1, dtype=np.int32), "harmonic", "1", "mesh harmonic k"
        ),
        rank=var(np.arange(1, p.dominant_harmonic.shape[1] + 1, dtype=np.int32), "rank", "1"),
    )
    for name in ("psd_db", "harmonic_power_db"):  # 0 dB is a PSD of 1 in the signal's units squared per Hz
        ds[name].attrs |= decibel_attrs(f"1 ({p.units})2 Hz-1", f"({p.units})2 Hz-1")
    return ds


def psd_from_dataset(ds: xr.Dataset, provenance: Provenance) -> PsdArtefact:
    """The :class:`PsdArtefact` of a model-PSD dataset (the reader half of :data:`PSD`).

    Parameters
    ----------
    ds, provenance
        A PSD dataset, whose ``psd_db`` carries the units in ``decibel_reference_units`` (in its long name, for
        one written before that attribute); provenance.

    Returns
    -------
    PsdArtefact
        With ``units`` parsed from ``decibel_reference_units`` of ``psd_db`` (``(<units>)2 Hz-1``).
    """
    a = ds["psd_db"].attrs
    ref = str(a.get("decibel_reference_units", ""))
    if ref.startswith("(") and ref.endswith(")2 Hz-1"):
        units = ref[1 : -len(")2 Hz-1")]
    else:  # written before the decibel attributes: the units stand in the long name
        units = str(a["long_name"]).partition("re 1 (")[2].partition(")2/Hz")[0]
    return PsdArtefact(**_PSD.decode(ds), units=units, provenance=provenance)


PSD = Codec(SCHEMA_PSD, psd_to_dataset, psd_from_dataset, lambda p: f"FS-TAR model PSD, {p.condition}")

"""Codecs of the dynamics artefacts: the spur pair (mesh stiffness study, fault cases, step convergence, comparison)
and the planetary simulations (cases, the sideband lines that rise with a fault, the 15-DOF model's validation)."""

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
    units_per_row,
    var,
)
from gearfault.io.schemas import (
    SCHEMA_PLANETARY_CASE,
    SCHEMA_PLANETARY_SIDEBANDS,
    SCHEMA_PLANETARY_VALIDATION,
    SCHEMA_SPUR_CASE,
    SCHEMA_SPUR_COMPARISON,
    SCHEMA_SPUR_CONVERGENCE,
    SCHEMA_SPUR_STIFFNESS,
)

__all__ = [
    "PLANETARY_CASE",
    "PLANETARY_SIDEBANDS",
    "PLANETARY_VALIDATION",
    "SPUR_CASE",
    "SPUR_COMPARISON",
    "SPUR_CONVERGENCE",
    "SPUR_STIFFNESS",
    "PlanetaryCaseArtefact",
    "PlanetarySidebandsArtefact",
    "PlanetaryValidationArtefact",
    "SpurCaseArtefact",
    "SpurComparisonArtefact",
    "SpurConvergenceArtefact",
    "SpurStiffnessArtefact",
]

_FLAG3 = {
    "flag_values": np.array([-1, 0, 1], dtype=np.int8),
    "flag_meanings": "back_flank_contact separated drive_flank_contact",
}


# ------------------------------------------------------------------------------------------------ spur stiffness
@dataclass(frozen=True)
class SpurStiffnessArtefact:
    """Mesh stiffness of the spur pair: against profile shift (Figs 3.15-3.17), its 15-harmonic Fourier form and
    the cracked tooth (Fig 3.23).

    Attributes
    ----------
    profile_shift : ndarray, shape (n_shift,)
        Profile shift coefficients X_1 = -X_2 of the study [-] (``spur.stiffness_profile_shifts``).
    angle_rad : ndarray, shape (n_angle,)
        Pinion angle over one revolution [rad] (coordinate ``angle``).
    crack_depth_ratio : ndarray, shape (n_depth,)
        Crack depths over tooth thickness a/h [-] (``spur.crack_depth_ratios``; 0 is the healthy tooth).
    stiffness_vs_shift : ndarray, shape (n_shift, n_angle)
        Mesh stiffness for each profile shift [N/m].
    pairs_in_contact_vs_shift : ndarray of int, shape (n_shift, n_angle)
        Tooth pairs in contact for each profile shift.
    contact_ratio : ndarray, shape (n_shift,)
        Contact ratio of each shifted pair [-].
    stiffness_fourier15 : ndarray, shape (n_angle,)
        The 15-harmonic Fourier series of the healthy, unshifted stiffness [N/m].
    fourier_cos : ndarray, shape (15,)
        Its cosine coefficients [N/m] (coordinate ``harmonic``, 1-based).
    fourier_sin : ndarray, shape (15,)
        Its sine coefficients [N/m].
    stiffness_vs_crack : ndarray, shape (n_depth, n_angle)
        Mesh stiffness for each crack depth [N/m].
    min_stiffness_ratio : ndarray, shape (n_depth,)
        Smallest stiffness while the cracked tooth is in mesh over the healthy one's there [-].
    mean_stiffness_ratio : ndarray, shape (n_depth,)
        Mean cracked/healthy stiffness ratio while the cracked tooth is in mesh [-].
    single_contact_ratio : ndarray, shape (n_depth,)
        The same mean in the single-contact zone [-].
    double_contact_ratio : ndarray, shape (n_depth,)
        The same mean in the double-contact zone [-].
    crack_spring : ndarray, shape (n_depth,)
        Rotational spring K_theta of the crack [N m/rad] (eq 3.46); inf at depth 0.
    chondros_j : ndarray, shape (n_depth,)
        Chondros's compliance function J(a/h) [-] (eq 3.47).
    pairs_in_contact : ndarray of int, shape (n_angle,)
        Tooth pairs in contact on the healthy, unshifted pair.
    errata : str
        The thesis errata on the stiffness (E-DY-10, E-DY-12), one ``ID: summary`` line each.
    pair_contact_ratio : float
        Contact ratio of the unshifted pair [-] (the ``contact_ratio`` attribute).
    mesh_period_rad : float
        Mesh period in pinion angle [rad].
    method : str
        The stiffness model (Kuang & Yang tooth stiffness, Hertz, pairs in series; Chondros crack spring).
    provenance : Provenance or None
        Where the record was read from; None for one built in memory.
    """

    profile_shift: FloatArray
    angle_rad: FloatArray
    crack_depth_ratio: FloatArray
    stiffness_vs_shift: FloatArray
    pairs_in_contact_vs_shift: np.ndarray
    contact_ratio: FloatArray
    stiffness_fourier15: FloatArray
    fourier_cos: FloatArray
    fourier_sin: FloatArray
    stiffness_vs_crack: FloatArray
    min_stiffness_ratio: FloatArray
    mean_stiffness_ratio: FloatArray
    single_contact_ratio: FloatArray
    double_contact_ratio: FloatArray
    crack_spring: FloatArray
    chondros_j: FloatArray
    pairs_in_contact: np.ndarray
    errata: str
    pair_contact_ratio: float
    mesh_period_rad: float
    method: str
    provenance: Provenance | None = field(default=None, compare=False)


_SPUR_STIFFNESS = Layout(
    variables=(
        Var(
            "stiffness_vs_shift",
            ("profile_shift", "angle"),
            "N m-1",
            "mesh stiffness, X_1 = -X_2 = profile_shift",
        ),
        Var("pairs_in_contact_vs_shift", ("profile_shift", "angle"), "1", "tooth pairs in contact, each profile shift"),
        Var("contact_ratio", "profile_shift", "1", "contact ratio of the shifted pair"),
        Var("stiffness_fourier15", "angle", "N m-1", "15-harmonic Fourier series of the healthy stiffness"),
        Var("fourier_cos", "harmonic", "N m-1", "cosine coefficient of the healthy stiffness at the mesh harmonic"),
        Var("fourier_sin", "harmonic", "N m-1", "sine coefficient of the healthy stiffness at the mesh harmonic"),
        Var("stiffness_vs_crack", ("crack_depth_ratio", "angle"), "N m-1", "mesh stiffness, each crack depth"),
        Var(
            "min_stiffness_ratio",
            "crack_depth_ratio",
            "1",
            "min stiffness while the cracked tooth is in mesh / healthy min",
        ),
        Var(
            "mean_stiffness_ratio",
            "crack_depth_ratio",
            "1",
            "mean cracked/healthy stiffness ratio while the cracked tooth is in mesh",
        ),
        Var("single_contact_ratio", "crack_depth_ratio", "1", "mean cracked/healthy ratio in the single-contact zone"),
        Var("double_contact_ratio", "crack_depth_ratio", "1", "mean cracked/healthy ratio in the double-contact zone"),
        Var("crack_spring", "crack_depth_ratio", "N m rad-1", "K_theta, eq 3.46"),
        Var("chondros_j", "crack_depth_ratio", "1", "Chondros compliance function J(a/h) (eq 3.47)"),
        Var("pairs_in_contact", "angle", "1", "tooth pairs in contact on the healthy, unshifted pair"),
    ),
    coords=(
        Var("profile_shift", "profile_shift", "1", "profile shift coefficient X_1 = -X_2"),
        Var("angle_rad", "angle", "rad", "pinion angle", name="angle"),
        Var("crack_depth_ratio", "crack_depth_ratio", "1", "crack depth over tooth thickness a/h"),
    ),
    attributes=attrs("errata", ("pair_contact_ratio", float, "contact_ratio"), ("mesh_period_rad", float), "method"),
)


def spur_stiffness_to_dataset(s: SpurStiffnessArtefact) -> xr.Dataset:
    """The dataset of a :class:`SpurStiffnessArtefact` (the writer half of :data:`SPUR_STIFFNESS`).

    Parameters
    ----------
    s : SpurStiffnessArtefact
        The mesh stiffness against profile shift and crack depth, with its Fourier form.

    Returns
    -------
    xarray.Dataset
        Its layout on ``profile_shift``, ``angle`` [rad] and ``crack_depth_ratio``, with a 1-based ``harmonic``
        coordinate for the Fourier coefficients.
    """
    return _SPUR_STIFFNESS.encode(s).assign_coords(
        harmonic=var(np.arange(1, s.fourier_cos.size + 1, dtype=np.int32), "harmonic", "1", "mesh harmonic k")
    )


def spur_stiffness_from_dataset(ds: xr.Dataset, provenance: Provenance) -> SpurStiffnessArtefact:
    """The :class:`SpurStiffnessArtefact` of a mesh-stiffness dataset (the reader half of :data:`SPUR_STIFFNESS`).

    Parameters
    ----------
    ds, provenance
        Dataset; provenance.

    Returns
    -------
    SpurStiffnessArtefact
        Every field from the layout.
    """
    return SpurStiffnessArtefact(**_SPUR_STIFFNESS.decode(ds), provenance=provenance)


SPUR_STIFFNESS = Codec(
    SCHEMA_SPUR_STIFFNESS,
    spur_stiffness_to_dataset,
    spur_stiffness_from_dataset,
    lambda s: "Mesh stiffness of the Parey et al. (2006) spur pair: profile shift, Fourier form, tooth crack",
)


# ------------------------------------------------------------------------------------------------ spur case
#: The time responses of a spur case: record field, then (units, long name).
SPUR_RESPONSES = {
    "pinion_bearing_acceleration": ("m s-2", "pinion bearing (lateral) acceleration"),
    "gear_bearing_acceleration": ("m s-2", "gear bearing (lateral) acceleration"),
    "pinion_pitch_acceleration": ("m s-2", "pinion tangential acceleration at the pitch point"),
    "gear_pitch_acceleration": ("m s-2", "gear tangential acceleration at the pitch point"),
    "mesh_force": ("N", "dynamic tooth load"),
    "transmission_error": ("m", "dynamic transmission error r_b1 phi_1 - r_b2 phi_2"),
    "mesh_deflection": ("m", "mesh deflection along the line of action"),
    "mesh_stiffness": ("N m-1", "mesh stiffness of the tooth pairs in contact"),
}
#: The responses whose amplitude spectra a spur case stores.
SPUR_SPECTRA = (
    "pinion_bearing_acceleration",
    "gear_bearing_acceleration",
    "pinion_pitch_acceleration",
    "gear_pitch_acceleration",
    "mesh_force",
)


@dataclass(frozen=True)
class SpurCaseArtefact:
    """One spur-pair case (healthy, pitted, cracked pinion) over its analysis window (thesis Figs 3.24-3.38).

    Attributes
    ----------
    case : str
        "healthy", "pitted" or "cracked".
    time_s : ndarray, shape (n,)
        Time of each sample of the analysis window, from the start of the simulation [s].
    frequency_hz : ndarray, shape (n_frequency,)
        Frequencies of the amplitude spectra [Hz].
    responses : dict of str to ndarray
        The time responses of :data:`SPUR_RESPONSES`, each of shape (n,) in the units that table gives.
    spectra : dict of str to ndarray
        Amplitude spectra of :data:`SPUR_SPECTRA` (variables ``<name>_spectrum``), in the responses' units.
    contact_state : ndarray of int8, shape (n,)
        -1 back-flank contact, 0 separated, 1 drive-flank contact.
    natural_frequency_hz : ndarray, shape (n_mode,)
        Undamped natural frequencies at maximum mesh stiffness [Hz] (``natural_frequency``).
    mesh_frequency_hz : float
        Mesh frequency [Hz].
    sampling_rate_hz : float
        Output rate of the responses [Hz].
    errata : str
        The thesis errata on the spur model (E-DY-5 to E-DY-10, E-DY-12), one ``ID: summary`` line each.
    integrator : str
        The integrator (explicit RK4, its fixed step) and the shortest natural period.
    analysis_window : str
        The window analysed: samples, pinion revolutions, and the transient discarded before it.
    assumptions : str
        What the thesis does not give and the config supplies.
    pitting : dict of str to float
        Pulse width [s], force amplitude [N] and sliding velocity [m/s] of the pitting model (pitted case only;
        the ``pitting_*`` attributes).
    provenance : Provenance or None
        Where the case was read from; None for one built in memory.
    """

    case: str
    time_s: FloatArray
    frequency_hz: FloatArray
    responses: dict[str, FloatArray]
    spectra: dict[str, FloatArray]
    contact_state: np.ndarray
    natural_frequency_hz: FloatArray
    mesh_frequency_hz: float
    sampling_rate_hz: float
    errata: str
    integrator: str
    analysis_window: str
    assumptions: str
    pitting: dict[str, float] = field(default_factory=dict)
    provenance: Provenance | None = field(default=None, compare=False)


_SPUR_CASE = Layout(
    coords=(
        Var("time_s", "time", TIME_UNITS, "time from the start of the simulation", name="time", extra=TIME_ATTRS),
        Var("frequency_hz", "frequency", "Hz", "frequency of the amplitude spectra", name="frequency"),
    ),
    attributes=attrs(
        "case",
        "errata",
        ("mesh_frequency_hz", float),
        ("sampling_rate_hz", float),
        "integrator",
        "analysis_window",
        "assumptions",
    ),
)
_PITTING = ("pitting_pulse_width_s", "pitting_force_amplitude_n", "pitting_sliding_velocity_m_s")


def spur_case_to_dataset(c: SpurCaseArtefact) -> xr.Dataset:
    """The responses, spectra and settings of a :class:`SpurCaseArtefact` as a dataset (for :data:`SPUR_CASE`).

    Parameters
    ----------
    c : SpurCaseArtefact
        One case's responses, spectra, contact state and settings.

    Returns
    -------
    xarray.Dataset
        Every response of :data:`SPUR_RESPONSES` and ``contact_state`` on ``time`` [s], the spectra on
        ``frequency`` [Hz], ``natural_frequency`` on ``mode``, and the pitting parameters as attributes.
    """
    ds = _SPUR_CASE.encode(c, **{k: float(c.pitting[k]) for k in _PITTING if k in c.pitting})
    for name, (unit, long_name) in SPUR_RESPONSES.items():
        ds[name] = var(np.asarray(c.responses[name]), "time", unit, long_name)
    ds["contact_state"] = var(c.contact_state, "time", "1", "contact state of the tooth pair", **_FLAG3)
    for name in SPUR_SPECTRA:
        unit, long_name = SPUR_RESPONSES[name]
        ds[f"{name}_spectrum"] = var(c.spectra[name], "frequency", unit, f"amplitude spectrum of {long_name}")
    ds = ds.assign_coords(mode=var(np.arange(c.natural_frequency_hz.size, dtype=np.int32), "mode", "1"))
    ds["natural_frequency"] = var(c.natural_frequency_hz, "mode", "Hz", "natural frequencies at maximum mesh stiffness")
    return ds


def spur_case_from_dataset(ds: xr.Dataset, provenance: Provenance) -> SpurCaseArtefact:
    """The :class:`SpurCaseArtefact` of a spur-case dataset (the reader half of :data:`SPUR_CASE`).

    Parameters
    ----------
    ds, provenance
        A case dataset (the ``pitting_*`` attributes only for the pitted case) and where it was read.

    Returns
    -------
    SpurCaseArtefact
        With the pitting parameters that the attributes hold (none for a healthy or cracked case).
    """
    return SpurCaseArtefact(
        **_SPUR_CASE.decode(ds),
        responses={k: ds[k].values for k in SPUR_RESPONSES},
        spectra={k: ds[f"{k}_spectrum"].values for k in SPUR_SPECTRA},
        contact_state=ds["contact_state"].values,
        natural_frequency_hz=ds["natural_frequency"].values,
        pitting={k: float(ds.attrs[k]) for k in _PITTING if k in ds.attrs},
        provenance=provenance,
    )


SPUR_CASE = Codec(
    SCHEMA_SPUR_CASE,
    spur_case_to_dataset,
    spur_case_from_dataset,
    lambda c: f"6-DOF spur pair, {c.case} pinion (Parey et al. 2006 model)",
)


# ------------------------------------------------------------------------------------------------ spur convergence
@dataclass(frozen=True)
class SpurConvergenceArtefact:
    """The step-refinement study of the healthy spur case: relative RMS error against the finest step.

    Attributes
    ----------
    step_s : ndarray, shape (n_step,)
        The steps compared with the finest, largest first [s] (coordinate ``step``).
    quantity : ndarray of str, shape (n_quantity,)
        The compared responses ("pinion_bearing_acceleration", "mesh_force").
    relative_rms_error : ndarray, shape (n_step, n_quantity)
        RMS difference from the finest step's trace over that trace's RMS about its mean [-].
    observed_order : ndarray, shape (n_refinement, n_quantity)
        log2 of the ratio of successive errors [-] (n_refinement = n_step - 1).
    reference_step_s : float
        The finest step, the reference [s].
    window_s : float
        Simulated duration of every run [s].
    provenance : Provenance or None
        Where the study was read from; None for one built in memory.
    """

    step_s: FloatArray
    quantity: np.ndarray
    relative_rms_error: FloatArray
    observed_order: FloatArray
    reference_step_s: float
    window_s: float
    provenance: Provenance | None = field(default=None, compare=False)


_SPUR_CONVERGENCE = Layout(
    variables=(
        Var("relative_rms_error", ("step", "quantity"), "1", "relative RMS error against the finest step"),
        Var(
            "observed_order",
            ("refinement", "quantity"),
            "1",
            "observed order of convergence, log2 of the ratio of successive errors",
        ),
    ),
    coords=(
        Var("step_s", "step", "s", "integration time step", name="step"),
        Var("quantity", "quantity", "1", "compared response", dtype=object),
    ),
    attributes=attrs(("reference_step_s", float), ("window_s", float)),
)


def spur_convergence_to_dataset(c: SpurConvergenceArtefact) -> xr.Dataset:
    """A :class:`SpurConvergenceArtefact` as a dataset (the writer of :data:`SPUR_CONVERGENCE`).

    Parameters
    ----------
    c : SpurConvergenceArtefact
        Errors and observed orders of the step-refinement study.

    Returns
    -------
    xarray.Dataset
        Its layout, with a ``refinement`` index for the observed orders.
    """
    n = c.observed_order.shape[0]
    return _SPUR_CONVERGENCE.encode(c).assign_coords(refinement=var(np.arange(n, dtype=np.int32), "refinement", "1"))


def spur_convergence_from_dataset(ds: xr.Dataset, provenance: Provenance) -> SpurConvergenceArtefact:
    """The :class:`SpurConvergenceArtefact` of a convergence dataset (the reader half of :data:`SPUR_CONVERGENCE`).

    Parameters
    ----------
    ds, provenance
        The convergence dataset, and the provenance kept on the record.

    Returns
    -------
    SpurConvergenceArtefact
        Its fields, decoded by the layout, and ``provenance``.
    """
    return SpurConvergenceArtefact(**_SPUR_CONVERGENCE.decode(ds), provenance=provenance)


SPUR_CONVERGENCE = Codec(
    SCHEMA_SPUR_CONVERGENCE,
    spur_convergence_to_dataset,
    spur_convergence_from_dataset,
    lambda c: "Step-refinement convergence of the 6-DOF spur model (RK4)",
)


# ------------------------------------------------------------------------------------------------ spur comparison
@dataclass(frozen=True)
class SpurComparisonArtefact:
    """Pinion bearing acceleration statistics of every spur case (against Parey et al. 2006).

    Attributes
    ----------
    case : ndarray of str, shape (n_case,)
        The cases, in the order their artefacts were given.
    rms : ndarray, shape (n_case,)
        RMS of the pinion bearing acceleration (mean removed) over the analysis window [m/s^2].
    peak : ndarray, shape (n_case,)
        Its largest magnitude [m/s^2].
    crest_factor : ndarray, shape (n_case,)
        Peak over RMS [-].
    kurtosis : ndarray, shape (n_case,)
        Its (Pearson) kurtosis [-], 3 for a Gaussian signal.
    harmonic_amplitude : ndarray, shape (n_case, n_harmonic)
        Its amplitude spectrum at k f_m, k = 1..n_harmonic [m/s^2].
    separation_share : ndarray, shape (n_case,)
        Share of the time without drive-flank contact [-].
    mesh_frequency_hz : float
        Mesh frequency f_m [Hz] (the last case's; all cases share it).
    errata : str
        The thesis errata on the spur model, one ``ID: summary`` line each.
    provenance : Provenance or None
        Where the table was read from; None for one built in memory.
    """

    case: np.ndarray
    rms: FloatArray
    peak: FloatArray
    crest_factor: FloatArray
    kurtosis: FloatArray
    harmonic_amplitude: FloatArray
    separation_share: FloatArray
    mesh_frequency_hz: float
    errata: str
    provenance: Provenance | None = field(default=None, compare=False)


_SPUR_COMPARISON = Layout(
    variables=(
        Var("rms", "case", "m s-2", "RMS of the pinion bearing acceleration (mean removed)"),
        Var("peak", "case", "m s-2", "largest magnitude of the pinion bearing acceleration"),
        Var("crest_factor", "case", "1", "crest factor (peak over RMS) of the pinion bearing acceleration"),
        Var("kurtosis", "case", "1", "Pearson kurtosis of the pinion bearing acceleration"),
        Var("harmonic_amplitude", ("case", "harmonic"), "m s-2", "pinion bearing acceleration at k f_m"),
        Var("separation_share", "case", "1", "time share without drive-flank contact"),
    ),
    coords=(Var("case", "case", "1", "spur case (pinion condition)", dtype=object),),
    attributes=attrs(("mesh_frequency_hz", float), "errata"),
)


def spur_comparison_to_dataset(c: SpurComparisonArtefact) -> xr.Dataset:
    """The dataset of a :class:`SpurComparisonArtefact`, for :data:`SPUR_COMPARISON` to write.

    Parameters
    ----------
    c : SpurComparisonArtefact
        Per-case statistics of the pinion bearing acceleration.

    Returns
    -------
    xarray.Dataset
        Its layout on ``case``, with a 1-based ``harmonic`` coordinate.
    """
    nh = c.harmonic_amplitude.shape[1]
    harmonic = var(np.arange(1, nh + 1, dtype=np.int32), "harmonic", "1", "mesh harmonic k")
    return _SPUR_COMPARISON.encode(c).assign_coords(harmonic=harmonic)


def spur_comparison_from_dataset(ds: xr.Dataset, provenance: Provenance) -> SpurComparisonArtefact:
    """The :class:`SpurComparisonArtefact` of a comparison dataset (the reader half of :data:`SPUR_COMPARISON`).

    Parameters
    ----------
    ds, provenance
        Case names stored as objects; provenance of the file.

    Returns
    -------
    SpurComparisonArtefact
        With the case names as str.
    """
    fields = _SPUR_COMPARISON.decode(ds)
    fields["case"] = fields["case"].astype(str)
    return SpurComparisonArtefact(**fields, provenance=provenance)


SPUR_COMPARISON = Codec(
    SCHEMA_SPUR_COMPARISON,
    spur_comparison_to_dataset,
    spur_comparison_from_dataset,
    lambda c: "Parey et al. (2006) comparison: pinion bearing acceleration statistics",
)


# ------------------------------------------------------------------------------------------------ planetary case
@dataclass(frozen=True)
class PlanetaryCaseArtefact:
    """One planetary simulation (rotational or 15-DOF model; healthy, sun crack or planet crack) over its analysis
    window (thesis Figs 3.43-3.72).

    Attributes
    ----------
    model : str
        "rotational" or "nonlinear" (the 15-DOF model).
    case : str
        "healthy", "sun_crack" or "planet_crack".
    gearset : str
        The gear set's name (``planetary.gearset``).
    dof : ndarray of str, shape (n_dof,)
        DOF labels: "carrier.theta", "ring.theta", "sun.theta", "planet1.theta", ... for the rotational model;
        "sun.x", "sun.y", "sun.theta", "carrier.x", ..., "planet1.xi", "planet1.eta", "planet1.theta", ... for
        the 15-DOF model.
    dof_units : ndarray of str, shape (n_dof,)
        "rad s-2" for rotations, "m s-2" for translations.
    mesh : ndarray of str, shape (n_mesh,)
        Mesh labels ("sun_planet1", ..., "ring_planet1", ...).
    time_s : ndarray, shape (n_time,)
        Time of each sample of the analysis window, from the start of the simulation [s].
    frequency_hz : ndarray, shape (n_frequency,)
        Frequencies of the spectra [Hz].
    acceleration : ndarray, shape (n_dof, n_time)
        Acceleration of every DOF, in its ``dof_units`` (rotations in rad/s^2).
    acceleration_spectrum : ndarray, shape (n_dof, n_frequency)
        Hann-window amplitude spectrum of each DOF's acceleration, in its ``dof_units``.
    mesh_stiffness_n_m : ndarray, shape (n_mesh, n_time)
        Stiffness of each mesh [N/m] (variable ``mesh_stiffness``).
    natural_frequency_hz : ndarray, shape (n_mode,)
        Natural frequencies at mean mesh stiffness, at rest [Hz] (``natural_frequency``).
    mesh_frequency_hz : float
        Mesh frequency f_m [Hz].
    carrier_frequency_hz : float
        Carrier speed |f_c| [Hz].
    sun_frequency_hz : float
        Sun speed |f_s| [Hz].
    sun_fault_frequency_hz : float
        Sun local-fault frequency N |f_s - f_c| [Hz].
    planet_fault_frequency_hz : float
        Planet local-fault frequency, one flank side, f_m / Z_p [Hz].
    sampling_rate_hz : float
        Output rate of the responses [Hz].
    damping : str
        The damping model and its ratio.
    integrator : str
        The integrator (generalised-alpha), its step and Newton tolerance.
    analysis_window : str
        The carrier revolutions analysed and the transient discarded before them.
    mesh_stiffness : str
        How the mesh stiffness is modelled (the ``mesh_stiffness`` attribute; the values are
        ``mesh_stiffness_n_m``).
    errata : str
        The thesis errata on the model (with E-DY-1 to E-DY-4 for the 15-DOF model), one ``ID: summary`` line
        each.
    statistics : dict of str to float
        Integrator statistics (Newton iterations per step, matrix refreshes), where the model reports them.
    crack_depth_ratio : float, optional
        Crack depth over tooth thickness a/h of the faulty tooth [-]; None for the healthy case.
    provenance : Provenance or None
        Where the simulation was read from; None for one built in memory.
    """

    model: str
    case: str
    gearset: str
    dof: np.ndarray
    dof_units: np.ndarray
    mesh: np.ndarray
    time_s: FloatArray
    frequency_hz: FloatArray
    acceleration: FloatArray
    acceleration_spectrum: FloatArray
    mesh_stiffness_n_m: FloatArray
    natural_frequency_hz: FloatArray
    mesh_frequency_hz: float
    carrier_frequency_hz: float
    sun_frequency_hz: float
    sun_fault_frequency_hz: float
    planet_fault_frequency_hz: float
    sampling_rate_hz: float
    damping: str
    integrator: str
    analysis_window: str
    mesh_stiffness: str
    errata: str
    statistics: dict[str, float] = field(default_factory=dict)
    crack_depth_ratio: float | None = None
    provenance: Provenance | None = field(default=None, compare=False)

    def dof_index(self, label: str) -> int:
        """Row of a DOF's acceleration and spectrum.

        Parameters
        ----------
        label : str
            A label of :attr:`dof` (e.g. "sun.theta").

        Returns
        -------
        int
            Its row in ``acceleration`` and ``acceleration_spectrum``.

        Raises
        ------
        ValueError
            If the simulation has no such DOF.
        """
        return [str(d) for d in self.dof].index(label)


#: Rotations in rad s-2 beside translations in m s-2: no single udunits string, so these variables carry no
#: ``units`` and name the string variable of each DOF's units instead (:func:`~gearfault.io.codecs._codec.units_per_row`).
_PER_DOF = units_per_row("dof_units")
_PLANETARY_CASE = Layout(
    variables=(
        Var(
            "acceleration",
            ("dof", "time"),
            None,
            "acceleration of every DOF, in its dof_units (rotations in rad s-2, translations in m s-2)",
            extra=_PER_DOF,
        ),
        Var("dof_units", "dof", "1", "udunits string of each DOF's acceleration", dtype=object),
        Var(
            "acceleration_spectrum",
            ("dof", "frequency"),
            None,
            "Hann-window amplitude spectrum of every DOF's acceleration, in its dof_units",
            extra=_PER_DOF,
        ),
        Var("mesh_stiffness_n_m", ("mesh", "time"), "N m-1", "stiffness of each mesh", name="mesh_stiffness"),
    ),
    coords=(
        Var("dof", "dof", "1", "degree of freedom (member.coordinate)", dtype=object),
        Var("time_s", "time", TIME_UNITS, "time from the start of the simulation", name="time", extra=TIME_ATTRS),
        Var("frequency_hz", "frequency", "Hz", "frequency of the spectra", name="frequency"),
        Var("mesh", "mesh", "1", dtype=object),
    ),
    attributes=attrs(
        "model",
        "case",
        "gearset",
        ("mesh_frequency_hz", float),
        ("carrier_frequency_hz", float),
        ("sun_frequency_hz", float),
        ("sun_fault_frequency_hz", float),
        ("planet_fault_frequency_hz", float),
        ("sampling_rate_hz", float),
        "damping",
        "integrator",
        "analysis_window",
        ("mesh_stiffness", str, "mesh_stiffness"),
        "errata",
    ),
)
_STATISTICS = ("newton_iterations_per_step", "matrix_refreshes")


def planetary_case_to_dataset(c: PlanetaryCaseArtefact) -> xr.Dataset:
    """The dataset of a :class:`PlanetaryCaseArtefact` (the writer half of :data:`PLANETARY_CASE`).

    Parameters
    ----------
    c : PlanetaryCaseArtefact
        A simulation's accelerations, spectra, mesh stiffnesses and characteristic frequencies.

    Returns
    -------
    xarray.Dataset
        Its layout, ``natural_frequency`` [Hz] on ``mode``, and the integrator statistics and crack depth as
        attributes.
    """
    extra = {k: float(v) for k, v in c.statistics.items()}
    if c.crack_depth_ratio is not None:
        extra["crack_depth_ratio"] = c.crack_depth_ratio
    ds = _PLANETARY_CASE.encode(c, **extra)
    ds = ds.assign_coords(mode=var(np.arange(c.natural_frequency_hz.size, dtype=np.int32), "mode", "1"))
    ds["natural_frequency"] = var(
        c.natural_frequency_hz, "mode", "Hz", "natural frequency at mean mesh stiffness, at rest"
    )
    return ds


def planetary_case_from_dataset(ds: xr.Dataset, provenance: Provenance) -> PlanetaryCaseArtefact:
    """The :class:`PlanetaryCaseArtefact` of a planetary-case dataset (the reader half of :data:`PLANETARY_CASE`).

    Parameters
    ----------
    ds, provenance
        A simulation's dataset, where ``crack_depth_ratio`` and the statistics attributes are optional, and
        the provenance.

    Returns
    -------
    PlanetaryCaseArtefact
        With the labels as str, the known integrator statistics and the crack depth (None if absent).
    """
    fields = _PLANETARY_CASE.decode(ds)
    for k in ("dof", "dof_units", "mesh"):
        fields[k] = fields[k].astype(str)
    crack = ds.attrs.get("crack_depth_ratio")
    return PlanetaryCaseArtefact(
        **fields,
        natural_frequency_hz=ds["natural_frequency"].values,
        statistics={k: float(ds.attrs[k]) for k in _STATISTICS if k in ds.attrs},
        crack_depth_ratio=None if crack is None else float(crack),
        provenance=provenance,
    )


PLANETARY_CASE = Codec(
    SCHEMA_PLANETARY_CASE,
    planetary_case_to_dataset,
    planetary_case_from_dataset,
    lambda c: f"Planetary gearbox, {c.model} model, {c.case.replace('_', ' ')}",
)


# ------------------------------------------------------------------------------------------------ planetary sidebands
@dataclass(frozen=True)
class PlanetarySidebandsArtefact:
    """The lines k f_m + l f_c + p f_s + r f_m/Z_p of the sun's acceleration that rise with each fault.

    A line is listed when its faulty amplitude is at least ``rise_factor`` times the healthy one and above 1e-3
    of the faulty spectrum's largest; sorted by model, case and falling ``rise_ratio``.

    Attributes
    ----------
    model : ndarray of str, shape (n_line,)
        The model of each line ("rotational" or "nonlinear").
    case : ndarray of str, shape (n_line,)
        The faulty case it rose in.
    k : ndarray of int, shape (n_line,)
        Mesh harmonic.
    l : ndarray of int, shape (n_line,)
        Carrier order.
    p : ndarray of int, shape (n_line,)
        Sun order.
    r : ndarray of int, shape (n_line,)
        Order of the planet-fault frequency f_m/Z_p.
    line_frequency_hz : ndarray, shape (n_line,)
        The line's frequency from its indices [Hz] (``line_frequency``).
    healthy_amplitude : ndarray, shape (n_line,)
        The healthy case's largest amplitude within one bin of the faulty peak [rad/s^2].
    faulty_amplitude : ndarray, shape (n_line,)
        The faulty case's largest amplitude within one bin of the line [rad/s^2].
    rise_ratio : ndarray, shape (n_line,)
        Faulty over healthy amplitude [-].
    dof : str
        The DOF whose spectra are compared ("sun.theta").
    rise_factor : float
        The least rise a listed line has [-] (``planetary.sideband_rise_factor``).
    reference : str
        Where the thesis shows these lines.
    provenance : Provenance or None
        Where the table was read from; None for one built in memory.
    """

    model: np.ndarray
    case: np.ndarray
    k: np.ndarray
    l: np.ndarray
    p: np.ndarray
    r: np.ndarray
    line_frequency_hz: FloatArray
    healthy_amplitude: FloatArray
    faulty_amplitude: FloatArray
    rise_ratio: FloatArray
    dof: str
    rise_factor: float
    reference: str
    provenance: Provenance | None = field(default=None, compare=False)


_PLANETARY_SIDEBANDS = Layout(
    variables=(
        Var("model", "line", "1", "planetary model of the line (rotational or nonlinear)", dtype=object),
        Var("case", "line", "1", "faulty case the line rose in", dtype=object),
        Var("k", "line", "1", "mesh harmonic", dtype=np.int32),
        Var("l", "line", "1", "carrier order", dtype=np.int32),
        Var("p", "line", "1", "sun order", dtype=np.int32),
        Var("r", "line", "1", "order of the planet-fault frequency f_m/Z_p", dtype=np.int32),
        Var("line_frequency_hz", "line", "Hz", "line frequency from its indices", name="line_frequency"),
        Var(
            "healthy_amplitude",
            "line",
            "rad s-2",
            "healthy case's largest sun acceleration amplitude within one bin of the faulty peak",
        ),
        Var("faulty_amplitude", "line", "rad s-2", "faulty case's largest sun acceleration amplitude at the line"),
        Var("rise_ratio", "line", "1", "faulty over healthy amplitude"),
    ),
    attributes=attrs("dof", ("rise_factor", float), "reference"),
)


def planetary_sidebands_to_dataset(s: PlanetarySidebandsArtefact) -> xr.Dataset:
    """Encode a :class:`PlanetarySidebandsArtefact` (the writer half of :data:`PLANETARY_SIDEBANDS`).

    Parameters
    ----------
    s : PlanetarySidebandsArtefact
        The lines that rose, one row each.

    Returns
    -------
    xarray.Dataset
        Its layout on a ``line`` index.
    """
    return _PLANETARY_SIDEBANDS.encode(s).assign_coords(line=var(np.arange(s.k.size, dtype=np.int32), "line", "1"))


def planetary_sidebands_from_dataset(ds: xr.Dataset, provenance: Provenance) -> PlanetarySidebandsArtefact:
    """The :class:`PlanetarySidebandsArtefact` of a planetary-sidebands dataset.

    The reader half of :data:`PLANETARY_SIDEBANDS`.

    Parameters
    ----------
    ds, provenance
        The line table (names stored as objects) with provenance.

    Returns
    -------
    PlanetarySidebandsArtefact
        With the model and case names as str.
    """
    fields = _PLANETARY_SIDEBANDS.decode(ds)
    for k in ("model", "case"):
        fields[k] = fields[k].astype(str)
    return PlanetarySidebandsArtefact(**fields, provenance=provenance)


PLANETARY_SIDEBANDS = Codec(
    SCHEMA_PLANETARY_SIDEBANDS,
    planetary_sidebands_to_dataset,
    planetary_sidebands_from_dataset,
    lambda s: "Sideband lines k f_m + l f_c + p f_s of the sun acceleration that rise with a fault",
)


# ------------------------------------------------------------------------------------------------ validation
@dataclass(frozen=True)
class PlanetaryValidationArtefact:
    """The 15-DOF model against the rotational model (stiff bearings), Lin & Parker (linearisation) and energy.

    Attributes
    ----------
    linearised_frequency_hz : ndarray, shape (n_mode,)
        Natural frequencies of the 15-DOF model linearised at rest [Hz].
    lin_parker_frequency_hz : ndarray, shape (n_mode,)
        Natural frequencies of the Lin & Parker model with the ring's DOFs removed [Hz].
    rotational_harmonic_amplitude : ndarray, shape (n_harmonic,)
        Sun angular acceleration at the mesh harmonics k f_m, k = 1..n_harmonic, of the rotational model with
        very stiff bearings [rad/s^2].
    nonlinear_harmonic_amplitude : ndarray, shape (n_harmonic,)
        The same of the 15-DOF model [rad/s^2].
    stiff_frequency_hz : ndarray, shape (n_frequency,)
        Frequencies of the stiff-bearing spectra [Hz].
    stiff_rotational_spectrum : ndarray, shape (n_frequency,)
        Hann amplitude spectrum of the sun's angular acceleration, rotational model, stiff bearings [rad/s^2].
    stiff_nonlinear_spectrum : ndarray, shape (n_frequency,)
        The same of the 15-DOF model [rad/s^2].
    energy_steps_s : ndarray, shape (n_step,)
        Time steps of the energy test [s] (coordinate ``step``).
    energy_relative_variation : ndarray, shape (n_step,)
        (max E - min E) / max V over 0.02 s without damping or forcing [-], E the total and V the potential
        energy.
    max_relative_frequency_difference : float
        Largest |f_15DOF - f_LP| / f_LP over the modes after the first [-].
    stiff_bearing_n_m : float
        Bearing stiffness of the stiff-bearing test [N/m].
    errata : str
        The thesis errata on the 15-DOF model, one ``ID: summary`` line each.
    provenance : Provenance or None
        Where the validation was read from; None for one built in memory.
    """

    linearised_frequency_hz: FloatArray
    lin_parker_frequency_hz: FloatArray
    rotational_harmonic_amplitude: FloatArray
    nonlinear_harmonic_amplitude: FloatArray
    stiff_frequency_hz: FloatArray
    stiff_rotational_spectrum: FloatArray
    stiff_nonlinear_spectrum: FloatArray
    energy_steps_s: FloatArray
    energy_relative_variation: FloatArray
    max_relative_frequency_difference: float
    stiff_bearing_n_m: float
    errata: str
    provenance: Provenance | None = field(default=None, compare=False)


_PLANETARY_VALIDATION = Layout(
    variables=(
        Var("linearised_frequency_hz", "mode", "Hz", "15-DOF model linearised at rest", name="linearised_frequency"),
        Var(
            "lin_parker_frequency_hz",
            "mode",
            "Hz",
            "Lin & Parker model, ring DOFs removed",
            name="lin_parker_frequency",
        ),
        Var(
            "rotational_harmonic_amplitude",
            "harmonic",
            "rad s-2",
            "sun angular acceleration at k f_m, rotational model, stiff bearings",
        ),
        Var(
            "nonlinear_harmonic_amplitude",
            "harmonic",
            "rad s-2",
            "sun angular acceleration at k f_m, 15-DOF model, stiff bearings",
        ),
        Var("stiff_frequency_hz", "frequency", "Hz", "frequency of the stiff-bearing spectra", name="stiff_frequency"),
        Var(
            "stiff_rotational_spectrum",
            "frequency",
            "rad s-2",
            "Hann amplitude spectrum of the sun angular acceleration, rotational model, stiff bearings",
        ),
        Var(
            "stiff_nonlinear_spectrum",
            "frequency",
            "rad s-2",
            "Hann amplitude spectrum of the sun angular acceleration, 15-DOF model, stiff bearings",
        ),
        Var("energy_relative_variation", "step", "1", "(max E - min E) / max V over 0.02 s"),
    ),
    coords=(Var("energy_steps_s", "step", "s", "time step of the energy test", name="step"),),
    attributes=attrs(("max_relative_frequency_difference", float), ("stiff_bearing_n_m", float), "errata"),
)


def planetary_validation_to_dataset(v: PlanetaryValidationArtefact) -> xr.Dataset:
    """The validation's dataset (the writer half of :data:`PLANETARY_VALIDATION`).

    Parameters
    ----------
    v : PlanetaryValidationArtefact
        The three checks of the 15-DOF model: stiff bearings, linearisation, energy.

    Returns
    -------
    xarray.Dataset
        Its layout, with ``mode`` and 1-based ``harmonic`` coordinates.
    """
    n_mode, n_h = v.linearised_frequency_hz.size, v.rotational_harmonic_amplitude.size
    ds = _PLANETARY_VALIDATION.encode(v).assign_coords(
        mode=var(np.arange(n_mode, dtype=np.int32), "mode", "1"),
        harmonic=var(np.arange(1, n_h + 1, dtype=np.int32), "harmonic", "1", "mesh harmonic k"),
    )
    return ds


def planetary_validation_from_dataset(ds: xr.Dataset, provenance: Provenance) -> PlanetaryValidationArtefact:
    """The :class:`PlanetaryValidationArtefact` of a validation dataset.

    The reader half of :data:`PLANETARY_VALIDATION`.

    Parameters
    ----------
    ds, provenance
        As written by :func:`planetary_validation_to_dataset`, and the provenance.

    Returns
    -------
    PlanetaryValidationArtefact
        Each field as the layout decodes it.
    """
    return PlanetaryValidationArtefact(**_PLANETARY_VALIDATION.decode(ds), provenance=provenance)


PLANETARY_VALIDATION = Codec(
    SCHEMA_PLANETARY_VALIDATION,
    planetary_validation_to_dataset,
    planetary_validation_from_dataset,
    lambda v: "Validation of the 15-DOF planetary model",
)

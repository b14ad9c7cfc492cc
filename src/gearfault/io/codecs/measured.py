"""Codecs of the measured-data path: recording, synchronous averages, order spectra, CWT and the sideband table.

Each artefact has a record (what the stage computed and what its readers use), a ``*_to_dataset`` /
``*_from_dataset`` pair that alone knows its variable and attribute names, and a :class:`Codec` bundling them.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import xarray as xr

from gearfault.core.typing import FloatArray
from gearfault.io.artefacts import _COMMENT, _REFERENCES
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
    time_coord,
    var,
)
from gearfault.io.schemas import SCHEMA_CWT, SCHEMA_RIG, SCHEMA_SIDEBANDS, SCHEMA_SPECTRA, SCHEMA_TSA
from gearfault.signals import SpeedReference, SynchronousAverage

__all__ = [
    "CWT",
    "RECORDING",
    "SCHEMA_CWT",
    "SCHEMA_RIG",
    "SCHEMA_SIDEBANDS",
    "SCHEMA_SPECTRA",
    "SCHEMA_TSA",
    "SIDEBANDS",
    "SPECTRA",
    "TSA",
    "CwtArtefact",
    "RecordingArtefact",
    "SidebandsArtefact",
    "SpectraArtefact",
    "TsaArtefact",
]


def _label(condition: str) -> str:
    return condition.replace("_", " ")


# ------------------------------------------------------------------------------------------------ recording
@dataclass(frozen=True)
class RecordingArtefact:
    """One condition's record: the synthetic rig's or a file's, one channel in SI units.

    The artefact holds the signal as ``acceleration`` on a ``time`` coordinate [s], the tacho pulses (if any) as
    ``pulse_time`` [s], and the scalar fields and labels as global attributes.

    Attributes
    ----------
    condition : str
        The condition's name (an entry of ``measured.conditions``).
    signal : ndarray, shape (n,)
        Acceleration in ``units`` (stored as float32).
    fs_hz : float
        Sampling rate [Hz] (the ``sampling_rate_hz`` attribute).
    units : str
        Units of ``signal`` (udunits, e.g. ``"m s-2"``).
    speed : SpeedReference
        Tacho pulses (stored as ``pulse_time`` [s] with ``pulses_per_rev``), a sampled angle (``speed_angle``
        [rev] at ``speed_angle_time`` [s]) or a nominal speed (``nominal_speed_hz`` [Hz], written as 0 for the
        others), its origin as ``speed_origin``, of the shaft named by ``speed_shaft``
        (``"input"``, ``"sun"``, ``"carrier"``, ...), on which they are read back.
    planet0_sensor_carrier_angle_rad : float
        Carrier angle [rad], from the speed reference's revolution 0, at which planet 0 passes the sensor.
    planet_angles_sign : float
        +1 or -1 [-]: planet n passes the sensor ``planet_angles_sign * psi_n`` of carrier rotation before planet
        0, psi_n its angle in the gear set (counter-clockwise); -1 when the carrier turns clockwise and the angles
        count the other way (the dynamic rig), +1 for the analytic rig and for recordings.
    source_file : str
        The recording's file, or "synthetic".
    synthetic : bool
        True for the synthetic rig's record (stored as 0/1).
    labels : mapping
        Further attributes: the rig's parameters (severity, fault location, SNR, ...) or the manifest's. On
        reading, every attribute that is neither a field nor provenance comes back here.
    provenance : Provenance or None
        Where the record was read from; None for a record built in memory.
    """

    condition: str
    signal: FloatArray
    fs_hz: float
    units: str
    speed: SpeedReference
    planet0_sensor_carrier_angle_rad: float
    source_file: str
    synthetic: bool
    labels: Mapping[str, Any] = field(default_factory=dict)
    provenance: Provenance | None = field(default=None, compare=False)
    planet_angles_sign: float = 1.0

    @property
    def time_s(self) -> FloatArray:
        """Sample times i / fs_hz [s]."""
        return np.arange(self.signal.size) / self.fs_hz

    @property
    def carrier_speed_hz(self) -> float | None:
        """The rig's nominal carrier speed [Hz] from the labels (``carrier_speed_hz``), or None."""
        v = self.labels.get("carrier_speed_hz")
        return None if v is None else float(v)


def recording_to_dataset(r: RecordingArtefact) -> xr.Dataset:
    """The dataset of a :class:`RecordingArtefact` (the writer half of :data:`RECORDING`).

    Parameters
    ----------
    r : RecordingArtefact
        The record to store; its labels become attributes (bools as 0/1), under the record's own attributes.

    Returns
    -------
    xarray.Dataset
        ``acceleration`` (float32, ``units``) on ``time`` [s]; for a pulse reference, ``pulse_time`` [s] on
        ``pulse``; for a sampled angle (a refined tacho, or the vibration alone), ``speed_angle`` [rev] on
        ``speed_angle_time`` [s]; the attributes ``condition``, ``sampling_rate_hz``, ``source_file``,
        ``synthetic``, ``speed_shaft``, ``pulses_per_rev``, ``nominal_speed_hz``, ``speed_origin`` (tacho,
        nominal speed, refined tacho, vibration), ``planet0_sensor_carrier_angle_rad`` and
        ``planet_angles_sign``.
    """
    ds = xr.Dataset(
        {"acceleration": var(r.signal.astype(np.float32), "time", r.units, "ring-top acceleration")},
        coords={"time": time_coord(r.time_s, "time", "time from the first sample of the record")},
    )
    if r.speed.kind == "pulses":
        pulses = r.speed.pulse_times_s
        ds = ds.assign_coords(pulse=var(np.arange(pulses.size, dtype=np.int32), "pulse", "1", "tacho pulse number"))
        ds["pulse_time"] = var(
            pulses, "pulse", "s", f"time of each {r.speed.shaft}-shaft tacho pulse from the first sample of the record"
        )
    if r.speed.kind == "angle":
        ds = ds.assign_coords(
            speed_angle_time=time_coord(
                r.speed.angle_time_s, "speed_angle_time", "time of each sampled shaft angle from the first sample"
            )
        )
        ds["speed_angle"] = var(
            r.speed.angle_rev,
            "speed_angle_time",
            "1",
            f"{r.speed.shaft}-shaft angle in revolutions ({r.speed.origin})",
        )
    attrs = {k: (int(v) if isinstance(v, bool) else v) for k, v in r.labels.items()}
    attrs.update(
        {
            "condition": r.condition,
            "sampling_rate_hz": r.fs_hz,
            "source_file": r.source_file,
            "synthetic": int(r.synthetic),
            # the layout of this schema: the reference's shaft, its pulses per revolution, nominal_speed_hz = 0 for none
            "speed_shaft": r.speed.shaft,
            "pulses_per_rev": float(r.speed.pulses_per_rev),
            "nominal_speed_hz": float(r.speed.nominal_speed_hz) if r.speed.kind == "nominal" else 0.0,
            "speed_origin": r.speed.origin,
            "planet0_sensor_carrier_angle_rad": float(r.planet0_sensor_carrier_angle_rad),
            "planet_angles_sign": float(r.planet_angles_sign),
        }
    )
    ds.attrs = attrs
    return ds


_RECORDING_ATTRS = (
    "condition",
    "sampling_rate_hz",
    "source_file",
    "synthetic",
    "speed_shaft",
    "pulses_per_rev",
    "nominal_speed_hz",
    "speed_origin",
    "planet0_sensor_carrier_angle_rad",
    "planet_angles_sign",
)


def recording_from_dataset(ds: xr.Dataset, provenance: Provenance) -> RecordingArtefact:
    """The :class:`RecordingArtefact` of a recording dataset (the reader half of :data:`RECORDING`).

    Parameters
    ----------
    ds, provenance
        What :func:`recording_to_dataset` wrote (a missing ``planet0_sensor_carrier_angle_rad`` reads as 0), and
        where it was read from.

    Returns
    -------
    RecordingArtefact
        The signal as float64; a sampled angle when ``speed_angle`` is present, a pulse reference when
        ``pulse_time`` is, the nominal speed otherwise, on ``speed_shaft``.
    """
    a = ds.attrs
    shaft = str(a["speed_shaft"])
    origin = {"origin": str(a["speed_origin"])} if "speed_origin" in a else {}
    if "speed_angle" in ds:
        speed = SpeedReference.from_angle(
            ds["speed_angle_time"].values, ds["speed_angle"].values, shaft=shaft, **origin
        )
    elif "pulse_time" in ds:
        speed = SpeedReference.from_pulses(
            ds["pulse_time"].values, pulses_per_rev=float(a["pulses_per_rev"]), shaft=shaft, **origin
        )
    else:
        speed = SpeedReference.from_nominal_speed(float(a["nominal_speed_hz"]), shaft=shaft, **origin)
    return RecordingArtefact(
        condition=str(a["condition"]),
        signal=ds["acceleration"].values.astype(float),
        fs_hz=float(a["sampling_rate_hz"]),
        units=str(ds["acceleration"].attrs["units"]),
        speed=speed,
        planet0_sensor_carrier_angle_rad=float(a.get("planet0_sensor_carrier_angle_rad", 0.0)),
        source_file=str(a["source_file"]),
        synthetic=bool(int(a["synthetic"])),
        labels={k: v for k, v in a.items() if k not in _RECORDING_ATTRS and not _is_provenance(k, v)},
        provenance=provenance,
        planet_angles_sign=float(a["planet_angles_sign"]),
    )


def _is_provenance(key: str, value: Any) -> bool:
    if key in ("history", "references", "comment"):  # the writer's CF text, unless a label of the same name replaced it
        return value == _REFERENCES or value == _COMMENT or str(value).startswith("written by gearfault ")
    return key in (
        "Conventions",
        "title",
        "institution",
        "source",
        "gearfault_schema",
        "gearfault_artefact_format",
        "config_json",
        "config_sha256",
        "software_versions",
        "python_version",
        "git_commit",
        "gearfault_contents",
    )


RECORDING = Codec(
    SCHEMA_RIG,
    recording_to_dataset,
    recording_from_dataset,
    lambda r: f"{'Synthetic' if r.synthetic else 'Measured'} recording, {_label(r.condition)}",
)


# ------------------------------------------------------------------------------------------------ averages
@dataclass(frozen=True)
class TsaArtefact:
    """One condition's synchronous averages: carrier TSA over one revolution and over the long period, and
    McFadden's planet and sun averages with their residuals.

    Attributes
    ----------
    condition : str
        The condition's name.
    synthetic : bool
        True for an average of the synthetic rig's record (stored as 0/1).
    sampling_rate_hz : float
        The recording's sampling rate [Hz] (not the angle grid's rate: see :attr:`angle_rate_hz`).
    units : str
        Units of every average and residual (the recording's, e.g. ``"m s-2"``).
    one_rev : SynchronousAverage
        Carrier TSA over one revolution (the thesis's signal): ``tsa_one_rev`` on the ``angle`` coordinate [rev],
        with the attributes ``n_averages_one_rev`` and ``samples_per_rev``.
    long : SynchronousAverage
        Carrier TSA over ``long.revs_per_average`` revolutions (the planet-fault hunting period unless the config
        sets ``measured.long_average_revs``): ``tsa_long`` on ``angle_long`` [rev], ``n_averages_long``,
        ``long_average_revs``.
    planets : ndarray, shape (n_planets, n_planet_angle)
        McFadden windowed average of each planet over one revolution relative to the carrier, in ``units``
        (``planet_average``).
    planet_weight : ndarray, shape (n_planets, n_planet_angle)
        Sum of window weights behind each planet-average sample [-] (a coverage map).
    planet_angle_rev : ndarray, shape (n_planet_angle,)
        Planet angle relative to the carrier [rev] (the ``planet_angle`` coordinate).
    sun : ndarray, shape (n_sun_angle,)
        McFadden windowed average of the sun, in ``units`` (``sun_average``).
    sun_angle_rev : ndarray, shape (n_sun_angle,)
        Sun angle relative to the carrier [rev] (the ``sun_angle`` coordinate).
    planet_residual : ndarray, shape (n_planets, n_planet_angle)
        Each planet average less its mean and its tooth-mesh orders k Z_p +- 1 (k as ``residual_description``
        says), in ``units``.
    sun_residual : ndarray, shape (n_sun_angle,)
        The sun average less its mean and its tooth-mesh orders k Z_s +- 1, in ``units``.
    hunting_period_revs : int
        Hunting period of a planet fault, Z_p / gcd(Z_p, Z_r), in carrier revolutions.
    bandpass : str
        The band-pass applied before averaging: its edges in Hz and the filter, e.g. ``"10-5000 (zero-phase
        Butterworth)"`` (the ``bandpass_hz`` attribute).
    interpolation : str
        How the record was resampled onto the angle grid (``measured.interpolation``).
    n_teeth_ring : int
        Ring teeth Z_r of the gear set.
    n_teeth_planet : int
        Planet teeth Z_p.
    n_teeth_sun : int
        Sun teeth Z_s.
    planet_window : str
        The separation window and its width in carrier revolutions (McFadden 1994).
    planet0_sensor_carrier_angle_rad : float
        Carrier angle [rad] at which planet 0 passes the sensor (the recording's).
    mean_carrier_speed_hz : float
        Mean carrier speed over the record [Hz].
    errata : str
        The thesis erratum behind these averages (E-SG-1), as an ``ID: summary`` line.
    residual_description : str
        Which mesh harmonics k the residuals remove (default ``"every k the average holds"``, which for a
        band-passed record is every harmonic below the band's edge); stored at the end of the residuals' long
        names.
    provenance : Provenance or None
        Where the record was read from; None for one built in memory.
    speed_reference : str
        What the averages' carrier angle came from, in words: "tacho", "nominal speed", or the tacho or
        nominal speed refined by the phase of a mesh line, with the line and how much of it the refinement
        gathered (the ``speed_reference`` attribute).
    """

    condition: str
    synthetic: bool
    sampling_rate_hz: float
    units: str
    one_rev: SynchronousAverage
    long: SynchronousAverage
    planets: FloatArray
    planet_weight: FloatArray
    planet_angle_rev: FloatArray
    sun: FloatArray
    sun_angle_rev: FloatArray
    planet_residual: FloatArray
    sun_residual: FloatArray
    hunting_period_revs: int
    bandpass: str
    interpolation: str
    n_teeth_ring: int
    n_teeth_planet: int
    n_teeth_sun: int
    planet_window: str
    planet0_sensor_carrier_angle_rad: float
    mean_carrier_speed_hz: float
    errata: str
    residual_description: str = "every k the average holds"
    provenance: Provenance | None = field(default=None, compare=False)
    speed_reference: str = "tacho"

    @property
    def angle_rate_hz(self) -> float:
        """Samples per second of the averages at the mean carrier speed [Hz] (the rate their models see)."""
        return float(self.one_rev.samples_per_rev * self.mean_carrier_speed_hz)


def _res(t: TsaArtefact) -> str:
    return t.residual_description


_TSA = Layout(
    variables=(
        Var(
            "planets",
            ("planet", "planet_angle"),
            lambda t: t.units,
            "McFadden windowed average of each planet",
            name="planet_average",
        ),
        Var(
            "planet_weight", ("planet", "planet_angle"), "1", "sum of window weights behind each planet-average sample"
        ),
        Var("sun", "sun_angle", lambda t: t.units, "McFadden windowed average of the sun", name="sun_average"),
        Var(
            "planet_residual",
            ("planet", "planet_angle"),
            lambda t: t.units,
            lambda t: f"planet average less its tooth-mesh orders k Z_p +- 1, {_res(t)}",
        ),
        Var(
            "sun_residual",
            "sun_angle",
            lambda t: t.units,
            lambda t: f"sun average less its tooth-mesh orders k Z_s +- 1, {_res(t)}",
        ),
    ),
    coords=(
        Var(
            "planet_angle_rev",
            "planet_angle",
            "1",
            "planet angle relative to the carrier (revolutions)",
            name="planet_angle",
        ),
        Var("sun_angle_rev", "sun_angle", "1", "sun angle relative to the carrier (revolutions)", name="sun_angle"),
    ),
    attributes=attrs(
        "condition",
        ("synthetic", bool),
        ("sampling_rate_hz", float),
        ("hunting_period_revs", int),
        "interpolation",
        ("n_teeth_ring", int),
        ("n_teeth_planet", int),
        ("n_teeth_sun", int),
        "planet_window",
        ("planet0_sensor_carrier_angle_rad", float),
        ("mean_carrier_speed_hz", float),
        "errata",
        ("bandpass", str, "bandpass_hz"),
        "speed_reference",
    ),
)


def tsa_to_dataset(t: TsaArtefact) -> xr.Dataset:
    """Encode a :class:`TsaArtefact`: the layout plus both carrier TSA (the writer half of :data:`TSA`).

    Parameters
    ----------
    t : TsaArtefact
        Both carrier TSA, the planet and sun averages, their residuals and the settings behind them.

    Returns
    -------
    xarray.Dataset
        The layout's variables, ``tsa_one_rev`` and ``tsa_long`` on their carrier-angle coordinates [rev], a
        ``planet`` index, and the averages' counts and lengths as attributes.
    """
    u, k = t.units, t.long.revs_per_average
    ds = _TSA.encode(
        t,
        n_averages_one_rev=t.one_rev.n_averages,
        n_averages_long=t.long.n_averages,
        long_average_revs=k,
        samples_per_rev=int(t.one_rev.samples_per_rev),
    )
    ds["tsa_one_rev"] = var(t.one_rev.average, "angle", u, "carrier TSA over one revolution (thesis)")
    ds["tsa_long"] = var(t.long.average, "angle_long", u, f"carrier TSA over {k} revolutions")
    ds = ds.assign_coords(
        angle=var(t.one_rev.angle_rev, "angle", "1", "carrier angle of the one-revolution average, in revolutions"),
        angle_long=var(
            t.long.angle_rev, "angle_long", "1", f"carrier angle of the {k}-revolution average, in revolutions"
        ),
        planet=var(
            np.arange(t.planets.shape[0], dtype=np.int32),
            "planet",
            "1",
            "planet number (0 is the recording's planet 0)",
        ),
    )
    return ds


def tsa_from_dataset(ds: xr.Dataset, provenance: Provenance) -> TsaArtefact:
    """The :class:`TsaArtefact` of a TSA dataset (the reader half of :data:`TSA`).

    Parameters
    ----------
    ds, provenance
        A TSA artefact: the layout, ``tsa_one_rev``/``tsa_long`` and their counts; its provenance.

    Returns
    -------
    TsaArtefact
        With both carrier TSA rebuilt as :class:`~gearfault.signals.SynchronousAverage` and the residual
        description recovered from the ``sun_residual`` long name.
    """
    a = ds.attrs
    spr = int(a["samples_per_rev"])
    res = str(ds["sun_residual"].attrs.get("long_name", "")).rpartition("+- 1, ")[2] or "every k the average holds"
    return TsaArtefact(
        **_TSA.decode(ds),
        units=str(ds["tsa_one_rev"].attrs["units"]),
        one_rev=SynchronousAverage(ds["tsa_one_rev"].values, ds["angle"].values, int(a["n_averages_one_rev"]), spr, 1),
        long=SynchronousAverage(
            ds["tsa_long"].values, ds["angle_long"].values, int(a["n_averages_long"]), spr, int(a["long_average_revs"])
        ),
        residual_description=res,
        provenance=provenance,
    )


TSA = Codec(SCHEMA_TSA, tsa_to_dataset, tsa_from_dataset, lambda t: f"Time-synchronous averages, {t.condition}")


# ------------------------------------------------------------------------------------------------ spectra
@dataclass(frozen=True)
class SpectraArtefact:
    """One condition's order spectra and its sideband lines k f_m + l f_c + p f_s (carrier orders).

    Attributes
    ----------
    condition : str
        The condition whose spectra these are.
    synthetic : bool
        True if the spectra are of the synthetic rig's record.
    units : str
        Units of every amplitude (the averages').
    order : ndarray
        Carrier orders [1/rev] of the one-revolution TSA's spectrum.
    amplitude : ndarray
        Amplitude spectrum of the one-revolution TSA (rectangular window) in ``units`` (``order_spectrum``;
        thesis Figs 4.3-4.4).
    order_long : ndarray
        Carrier orders [1/rev] of the long TSA's spectrum.
    amplitude_long : ndarray
        Amplitude spectrum of the long TSA in ``units`` (``order_spectrum_long``).
    order_tracked : ndarray
        Carrier orders [1/rev] of the order-tracked record's spectrum.
    amplitude_tracked : ndarray
        Flat-top amplitude spectrum of the band-passed, order-tracked record in ``units`` (stored as float32,
        ``order_spectrum_tracked``).
    line_k : ndarray of int
        Mesh harmonic k of each sideband line (``sideband_k``).
    line_l : ndarray of int
        Carrier order l of each line.
    line_p : ndarray of int
        Sun order p of each line.
    line_label : ndarray of str
        Each line as text, e.g. ``2fm-3fc+fs``.
    line_order : ndarray
        Each line's carrier order k Z_r + l + p (Z_s + Z_r)/Z_s [1/rev]; only lines below the tracked spectrum's
        highest order are kept.
    line_frequency_hz : ndarray
        Each line's frequency at the mean carrier speed [Hz] (``sideband_frequency``).
    line_amplitude : ndarray
        The largest flat-top amplitude within ``line_tolerance_orders`` of each line, in ``units`` (from the
        order-tracked spectrum; NaN where no bin falls inside).
    line_resolved : ndarray of bool
        True where no other line lies within two tolerances: the record is long enough to separate it (stored
        as 0/1).
    line_healthy_pattern : ndarray of bool
        True for the lines a healthy gearbox shows at a ring sensor: p = 0 and k Z_r + l a multiple of N
        (McFadden & Smith 1985).
    mesh_order : int
        Mesh frequency in carrier orders [1/rev], Z_r.
    sun_order : float
        Sun speed in carrier orders [1/rev], (Z_s + Z_r)/Z_s (ring fixed).
    mean_carrier_speed_hz : float
        Mean carrier speed of the order-tracked record [Hz].
    tracked_revolutions : int
        Carrier revolutions of the order-tracked record.
    line_tolerance_orders : float
        Half-width [1/rev] of the interval read around each line: 2 / tracked_revolutions, about the flat-top
        main lobe.
    provenance : Provenance or None
        Where the record was read from, if it was.
    """

    condition: str
    synthetic: bool
    units: str
    order: FloatArray
    amplitude: FloatArray
    order_long: FloatArray
    amplitude_long: FloatArray
    order_tracked: FloatArray
    amplitude_tracked: FloatArray
    line_k: np.ndarray
    line_l: np.ndarray
    line_p: np.ndarray
    line_label: np.ndarray
    line_order: FloatArray
    line_frequency_hz: FloatArray
    line_amplitude: FloatArray
    line_resolved: np.ndarray
    line_healthy_pattern: np.ndarray
    mesh_order: int
    sun_order: float
    mean_carrier_speed_hz: float
    tracked_revolutions: int
    line_tolerance_orders: float
    provenance: Provenance | None = field(default=None, compare=False)


_RESOLVED = "1 if no other line lies within two tolerances (record long enough to separate it)"
_ORDERS = "k Z_r + l + p (Z_s + Z_r)/Z_s carrier orders"
_FREQUENCY = "line frequency at the mean carrier speed"
_PATTERN = (
    "1 for the lines a healthy gearbox shows at a ring sensor: p = 0 and k Z_r + l a multiple of N "
    "(McFadden & Smith 1985)"
)


def _units(r: Any) -> str:
    return r.units


_RESOLVED_FLAGS = flag_attrs("unresolved resolved")
_PATTERN_FLAGS = flag_attrs("outside_healthy_pattern in_healthy_pattern")
_LINE_VARS = (
    Var("line_resolved", "line", "1", _RESOLVED, name="sideband_resolved", flag=True, extra=_RESOLVED_FLAGS),
    Var(
        "line_healthy_pattern",
        "line",
        "1",
        _PATTERN,
        name="sideband_healthy_pattern",
        flag=True,
        extra=_PATTERN_FLAGS,
    ),
)
_LABEL = "sideband line as text, k fm + l fc + p fs"
_SPECTRA = Layout(
    variables=(
        Var(
            "amplitude",
            "order",
            _units,
            "amplitude of the one-revolution TSA (thesis Figs 4.3-4.4)",
            name="order_spectrum",
        ),
        Var("amplitude_long", "order_long", _units, "amplitude of the long TSA", name="order_spectrum_long"),
        Var(
            "amplitude_tracked",
            "order_tracked",
            _units,
            "flat-top amplitude spectrum of the order-tracked record",
            name="order_spectrum_tracked",
            dtype=np.float32,
        ),
        Var("line_k", "line", "1", "mesh harmonic k", name="sideband_k", dtype=np.int32),
        Var("line_l", "line", "1", "carrier orders l", name="sideband_l", dtype=np.int32),
        Var("line_p", "line", "1", "sun orders p", name="sideband_p", dtype=np.int32),
        Var("line_label", "line", "1", _LABEL, name="sideband_label", dtype=str),
        Var("line_order", "line", "1", _ORDERS, name="sideband_order"),
        Var("line_frequency_hz", "line", "Hz", _FREQUENCY, name="sideband_frequency"),
        Var(
            "line_amplitude",
            "line",
            _units,
            "flat-top amplitude at the line (order-tracked record)",
            name="sideband_amplitude",
        ),
        *_LINE_VARS,
    ),
    coords=(
        Var("order", "order", "1", "carrier order of the one-revolution TSA spectrum"),
        Var("order_long", "order_long", "1", "carrier order of the long TSA spectrum"),
        Var("order_tracked", "order_tracked", "1", "carrier order of the order-tracked record's spectrum"),
    ),
    attributes=attrs(
        "condition",
        ("synthetic", bool),
        ("mesh_order", int),
        ("sun_order", float),
        ("mean_carrier_speed_hz", float),
        ("tracked_revolutions", int),
        ("line_tolerance_orders", float),
    ),
)


def spectra_to_dataset(s: SpectraArtefact) -> xr.Dataset:
    """The dataset of a :class:`SpectraArtefact`, its spectra and lines (the writer of :data:`SPECTRA`).

    Parameters
    ----------
    s : SpectraArtefact
        The three order spectra and the sideband lines of one condition.

    Returns
    -------
    xarray.Dataset
        Three spectra on their own ``order*`` coordinates and the ``sideband_*`` variables on a ``line`` index.
    """
    ds = _SPECTRA.encode(s)
    return ds.assign_coords(line=var(np.arange(s.line_order.size, dtype=np.int32), "line", "1", "sideband line number"))


def spectra_from_dataset(ds: xr.Dataset, provenance: Provenance) -> SpectraArtefact:
    """The :class:`SpectraArtefact` of a spectra dataset (the reader half of :data:`SPECTRA`).

    Parameters
    ----------
    ds, provenance
        The spectra artefact and its provenance.

    Returns
    -------
    SpectraArtefact
        With ``units`` taken from the ``order_spectrum`` variable.
    """
    return SpectraArtefact(**_SPECTRA.decode(ds), units=str(ds["order_spectrum"].attrs["units"]), provenance=provenance)


SPECTRA = Codec(
    SCHEMA_SPECTRA, spectra_to_dataset, spectra_from_dataset, lambda s: f"Order spectra and sidebands, {s.condition}"
)


# ------------------------------------------------------------------------------------------------ CWT
@dataclass(frozen=True)
class CwtArtefact:
    """The CWT scalogram of one condition's one-revolution TSA, with its cone of influence.

    Attributes
    ----------
    condition : str
        The condition whose one-revolution TSA was transformed, by name.
    synthetic : bool
        True when the TSA is the synthetic rig's.
    units : str
        Units of the TSA, and so of ``magnitude``.
    magnitude : ndarray, shape (n_frequencies, n_times)
        |CWT| in ``units`` (stored as float32), decimated in time to at most about 1024 columns.
    coi_hz : ndarray, shape (n_times,)
        Cone of influence [Hz]: frequencies below it are affected by the average's edges (``coi``).
    frequency_hz : ndarray, shape (n_frequencies,)
        Frequency of each row [Hz], ascending.
    time_s : ndarray, shape (n_times,)
        Time in the averaged revolution at the nominal speed [s].
    wavelet : str
        The wavelet (``"bump"``, ``"morlet"`` or ``"gmw"``).
    time_axis : str
        How time was made from the carrier angle (the angle over the nominal carrier speed in Hz).
    provenance : Provenance or None
        Where the record was read from; None for one built in memory.
    """

    condition: str
    synthetic: bool
    units: str
    magnitude: FloatArray
    coi_hz: FloatArray
    frequency_hz: FloatArray
    time_s: FloatArray
    wavelet: str
    time_axis: str
    provenance: Provenance | None = field(default=None, compare=False)


_CWT = Layout(
    variables=(
        Var("magnitude", ("frequency", "time"), _units, lambda c: f"|CWT|, {c.wavelet} wavelet", dtype=np.float32),
        Var("coi_hz", "time", "Hz", "cone of influence", name="coi"),
    ),
    coords=(
        Var("frequency_hz", "frequency", "Hz", "frequency of the scalogram row", name="frequency"),
        Var(
            "time_s",
            "time",
            TIME_UNITS,
            "time in the averaged revolution at the nominal carrier speed, from its start",
            name="time",
            extra=TIME_ATTRS,
        ),
    ),
    attributes=attrs("condition", ("synthetic", bool), "wavelet", "time_axis"),
)


def cwt_to_dataset(c: CwtArtefact) -> xr.Dataset:
    """The dataset of a :class:`CwtArtefact` (the writer half of :data:`CWT`): its layout alone.

    Parameters
    ----------
    c : CwtArtefact
        A scalogram, its cone of influence and the wavelet used.

    Returns
    -------
    xarray.Dataset
        ``magnitude`` and ``coi`` [Hz] on ``frequency`` [Hz] and ``time`` [s].
    """
    return _CWT.encode(c)


def cwt_from_dataset(ds: xr.Dataset, provenance: Provenance) -> CwtArtefact:
    """The :class:`CwtArtefact` of a CWT dataset (the reader half of :data:`CWT`).

    Parameters
    ----------
    ds, provenance
        Scalogram dataset, provenance.

    Returns
    -------
    CwtArtefact
        The magnitude as stored (float32), ``units`` from its ``units`` attribute.
    """
    return CwtArtefact(**_CWT.decode(ds), units=str(ds["magnitude"].attrs["units"]), provenance=provenance)


CWT = Codec(
    SCHEMA_CWT, cwt_to_dataset, cwt_from_dataset, lambda c: f"CWT scalogram of the one-revolution TSA, {c.condition}"
)


# ------------------------------------------------------------------------------------------------ sideband table
@dataclass(frozen=True)
class SidebandsArtefact:
    """Every condition's sideband lines against the reference condition (thesis Figs 4.3-4.4 as a table).

    The lines are the reference's (every condition's spectra artefact must have the same ones).

    Attributes
    ----------
    conditions : list of str
        The conditions, one row each (the ``condition`` coordinate).
    reference_condition : str
        The condition the others are compared with (``measured.reference_condition``).
    synthetic : bool
        True when every condition is the synthetic rig's.
    units : str
        Units of ``amplitude``.
    amplitude : ndarray, shape (n_conditions, n_lines)
        Flat-top amplitude at each line, in ``units``.
    change_db : ndarray, shape (n_conditions, n_lines)
        20 log10 of the amplitude over the reference's [dB] (``change``).
    lines_risen : ndarray of int, shape (n_conditions,)
        Resolved lines more than 6 dB above the reference.
    median_change_db : ndarray, shape (n_conditions,)
        Median change of the resolved lines [dB] (``median_change``).
    resolved : ndarray of bool, shape (n_lines,)
        True where no other line lies within two tolerances (the reference's record).
    healthy_pattern : ndarray of bool, shape (n_lines,)
        True for the lines a healthy gearbox shows at a ring sensor.
    label : ndarray of str, shape (n_lines,)
        Each line as text (``2fm-3fc+fs``).
    order : ndarray, shape (n_lines,)
        Each line's carrier order [1/rev].
    frequency_hz : ndarray, shape (n_lines,)
        Each line's frequency at the reference's mean carrier speed [Hz] (``frequency``).
    provenance : Provenance or None
        Where the table was read from; None for one built in memory.
    """

    conditions: list[str]
    reference_condition: str
    synthetic: bool
    units: str
    amplitude: FloatArray
    change_db: FloatArray
    lines_risen: np.ndarray
    median_change_db: FloatArray
    resolved: np.ndarray
    healthy_pattern: np.ndarray
    label: np.ndarray
    order: FloatArray
    frequency_hz: FloatArray
    provenance: Provenance | None = field(default=None, compare=False)

    def row(self, condition: str) -> int | None:
        """Index of ``condition``, or None if the table lacks it.

        Parameters
        ----------
        condition : str
            A condition's name.

        Returns
        -------
        int or None
            Its row in ``amplitude``, ``change_db``, ``lines_risen`` and ``median_change_db``.
        """
        return self.conditions.index(condition) if condition in self.conditions else None


_RATIO_DB = decibel_attrs(
    "an amplitude ratio of 1: the same line's flat-top amplitude in the reference condition (reference_condition)",
    "1",
)
_SIDEBANDS = Layout(
    variables=(
        Var("amplitude", ("condition", "line"), _units, "flat-top amplitude at the line"),
        Var(
            "change_db",
            ("condition", "line"),
            "1",
            lambda s: f"flat-top amplitude relative to {s.reference_condition}, level in dB (20 log10 of the ratio)",
            name="change",
            extra=_RATIO_DB,
        ),
        Var(
            "lines_risen",
            "condition",
            "1",
            lambda s: f"resolved lines at least 6 dB above {s.reference_condition}",
            dtype=np.int32,
        ),
        Var(
            "median_change_db",
            "condition",
            "1",
            lambda s: f"median change of the resolved lines relative to {s.reference_condition}, level in dB",
            name="median_change",
            extra=_RATIO_DB,
        ),
        Var("resolved", "line", "1", _RESOLVED, flag=True, extra=_RESOLVED_FLAGS),
        Var("healthy_pattern", "line", "1", _PATTERN, flag=True, extra=_PATTERN_FLAGS),
        Var("label", "line", "1", _LABEL, dtype=str),
        Var("order", "line", "1", _ORDERS),
        Var("frequency_hz", "line", "Hz", _FREQUENCY, name="frequency"),
    ),
    coords=(Var("conditions", "condition", "1", "operating condition", name="condition", dtype=str),),
    attributes=attrs("reference_condition", ("synthetic", bool)),
)


def sidebands_to_dataset(s: SidebandsArtefact) -> xr.Dataset:
    """A :class:`SidebandsArtefact` as a dataset, for :data:`SIDEBANDS` to write.

    Parameters
    ----------
    s : SidebandsArtefact
        The sideband table: every condition against the reference.

    Returns
    -------
    xarray.Dataset
        Its layout on the ``condition`` coordinate and a ``line`` index.
    """
    lines = np.arange(s.order.size, dtype=np.int32)
    return _SIDEBANDS.encode(s).assign_coords(line=var(lines, "line", "1", "sideband line number"))


def sidebands_from_dataset(ds: xr.Dataset, provenance: Provenance) -> SidebandsArtefact:
    """The :class:`SidebandsArtefact` of a sideband-table dataset (the reader half of :data:`SIDEBANDS`).

    Parameters
    ----------
    ds, provenance
        The table as :func:`sidebands_to_dataset` wrote it (the conditions a coordinate) and where it came from.

    Returns
    -------
    SidebandsArtefact
        With the conditions as a list and ``units`` from the ``amplitude`` variable.
    """
    fields = _SIDEBANDS.decode(ds)
    fields["conditions"] = list(fields["conditions"])
    return SidebandsArtefact(**fields, units=str(ds["amplitude"].attrs["units"]), provenance=provenance)


SIDEBANDS = Codec(
    SCHEMA_SIDEBANDS,
    sidebands_to_dataset,
    sidebands_from_dataset,
    lambda s: f"Sidebands k fm + l fc + p fs, each condition against {s.reference_condition}",
)

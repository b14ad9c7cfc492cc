"""Measured-data path: recordings (synthetic rig or files), TSA, spectra and CWT per condition."""

from __future__ import annotations

import logging
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from gearfault.core.errors import ConfigError, InputError
from gearfault.gears.kinematics import kinematics
from gearfault.io.artefacts import read_artefact, write_artefact
from gearfault.io.config import gearset_from_config, validate_config
from gearfault.io.readers import read_recording
from gearfault.rig import CONDITIONS, RigParameters, simulate_recording
from gearfault.signals import bandpass, cwt_scalogram, synchronous_average

log = logging.getLogger(__name__)
SCHEMA_RIG = "gearfault.measured.recording/1"
SCHEMA_TSA = "gearfault.measured.tsa/1"
SCHEMA_SPECTRA = "gearfault.measured.spectra/1"
SCHEMA_CWT = "gearfault.measured.cwt/1"


def _cfg(stage_config: Mapping[str, Any]) -> tuple[dict[str, Any], Any]:
    cfg = validate_config(stage_config, source="stage parameters")
    m = cfg["measured"]
    if m["gearset"] not in cfg["gearsets"]:
        raise ConfigError(f"config key 'measured.gearset' = {m['gearset']!r}: not under 'gearsets'")
    return m, gearset_from_config(m["gearset"], cfg["gearsets"][m["gearset"]])


def _condition_seed(seed: int, condition: str) -> np.random.Generator:
    # one independent, reproducible stream per condition
    return np.random.default_rng([seed, sum(ord(c) * 31**i for i, c in enumerate(condition)) % (2**32)])


def run_recording(stage_config: Mapping[str, Any], condition: str, out: str | Path) -> Path:
    """Write the recording of one condition: synthetic rig, or the manifest's file."""
    m, g = _cfg(stage_config)
    if m["source"] == "synthetic":
        if condition not in CONDITIONS:
            raise ConfigError(
                f"config key 'measured.conditions' has {condition!r}: the synthetic rig knows {', '.join(CONDITIONS)}"
            )
        rec = simulate_recording(
            condition=condition,
            duration_s=m["duration_s"],
            rng=_condition_seed(m["seed"], condition),
            gearset=g,
            params=RigParameters(
                carrier_speed_hz=m["carrier_speed_hz"], speed_fluctuation=m["speed_fluctuation"], snr_db=m["snr_db"]
            ),
        )
        pulses, ppr_input = rec.pulse_times_s, 1.0
        nominal = None
    else:
        if condition not in m["recordings"]:
            raise ConfigError(f"config key 'measured.recordings' has no entry for condition {condition!r}")
        e = m["recordings"][condition]
        rec = read_recording(
            e["path"],
            channel=e["channel"],
            fs_hz=e["fs_hz"],
            units=e["units"],
            sensitivity=e["sensitivity"],
            tacho_channel=e["tacho_channel"],
            metadata={"synthetic": 0, "condition": condition},
        )
        nominal = e["nominal_speed_hz"]
        ppr_input = float(e["pulses_per_rev"])
        if rec.tacho is not None:
            from gearfault.signals import pulse_times_from_tacho

            pulses = pulse_times_from_tacho(rec.tacho, fs_hz=rec.fs_hz, name=e["path"])
        elif nominal is None:
            raise ConfigError(
                f"config key 'measured.recordings.{condition}': give tacho_channel or nominal_speed_hz as the speed reference"
            )
        else:
            pulses = None
    t = np.arange(rec.signal.size) / rec.fs_hz
    ds = xr.Dataset(
        {
            "acceleration": (
                "time",
                rec.signal.astype(np.float32),
                {"units": rec.units, "long_name": "ring-top acceleration"},
            )
        },
        coords={"time": ("time", t, {"units": "s", "standard_name": "time"})},
    )
    if pulses is not None:
        ds = ds.assign_coords(pulse=("pulse", np.arange(pulses.size, dtype=np.int32), {"units": "1"}))
        ds["pulse_time"] = ("pulse", pulses, {"units": "s", "long_name": "input-shaft tacho pulses"})
    attrs = {k: (int(v) if isinstance(v, bool) else v) for k, v in rec.metadata.items()}
    attrs.update(
        {
            "condition": condition,
            "sampling_rate_hz": rec.fs_hz,
            "source_file": rec.source,
            "synthetic": int(rec.metadata.get("synthetic", 0)),
            "pulses_per_input_rev": ppr_input,
            "nominal_speed_hz": float(nominal) if nominal else 0.0,
        }
    )
    title = f"{'Synthetic' if attrs['synthetic'] else 'Measured'} recording, {condition.replace('_', ' ')}"
    return write_artefact(ds, out, schema=SCHEMA_RIG, config=stage_config, title=title, extra_attrs=attrs)


def run_tsa(stage_config: Mapping[str, Any], recording: str | Path, out: str | Path) -> Path:
    """Band-pass, then carrier TSA over one revolution (thesis) and over the hunting period."""
    m, g = _cfg(stage_config)
    ds = read_artefact(recording, schema=SCHEMA_RIG)
    fs = float(ds.attrs["sampling_rate_hz"])
    x = bandpass(
        ds["acceleration"].values.astype(float),
        fs_hz=fs,
        low_hz=m["bandpass_low_hz"],
        high_hz=m["bandpass_high_hz"],
        name=str(recording),
    )
    zs, zr = g.n_teeth_sun, g.n_teeth_ring
    kw: dict[str, Any] = dict(
        fs_hz=fs, samples_per_rev=m["samples_per_rev"], interpolation=m["interpolation"], name=str(recording)
    )
    if "pulse_time" in ds:
        kw.update(
            pulse_times_s=ds["pulse_time"].values,
            pulses_per_rev=float(ds.attrs["pulses_per_input_rev"]) * (zs + zr) / zs,
        )
    else:
        kw.update(nominal_speed_hz=float(ds.attrs["nominal_speed_hz"]))
    hunting = kinematics(g, carrier_speed_hz=1.0).hunting_period_planet_fault_carrier_revs
    long_revs = m["long_average_revs"] or hunting
    one = synchronous_average(x, revs_per_average=1, **kw)
    try:
        long = synchronous_average(x, revs_per_average=long_revs, **kw)
    except InputError as exc:
        raise InputError(f"{exc} (set measured.long_average_revs or record longer)") from None
    out_ds = xr.Dataset(
        {
            "tsa_one_rev": (
                "angle",
                one.average,
                {"units": ds["acceleration"].attrs["units"], "long_name": "carrier TSA over one revolution (thesis)"},
            ),
            "tsa_long": (
                "angle_long",
                long.average,
                {"units": ds["acceleration"].attrs["units"], "long_name": f"carrier TSA over {long_revs} revolutions"},
            ),
        },
        coords={
            "angle": ("angle", one.angle_rev, {"units": "1", "long_name": "carrier angle (revolutions)"}),
            "angle_long": ("angle_long", long.angle_rev, {"units": "1", "long_name": "carrier angle (revolutions)"}),
        },
    )
    attrs = {k: ds.attrs[k] for k in ("condition", "synthetic", "sampling_rate_hz")}
    attrs.update(
        {
            "n_averages_one_rev": one.n_averages,
            "n_averages_long": long.n_averages,
            "long_average_revs": long_revs,
            "hunting_period_revs": hunting,
            "bandpass_hz": f"{m['bandpass_low_hz']:g}-{m['bandpass_high_hz']:g} (zero-phase Butterworth)",
            "interpolation": m["interpolation"],
            "n_teeth_ring": zr,
        }
    )
    return write_artefact(
        out_ds,
        out,
        schema=SCHEMA_TSA,
        config=stage_config,
        title=f"Time-synchronous averages, {ds.attrs['condition']}",
        extra_attrs=attrs,
    )


def run_spectra(stage_config: Mapping[str, Any], tsa: str | Path, out: str | Path) -> Path:
    """Order spectra of both averages and the sideband table around the mesh harmonics (carrier orders)."""
    m, g = _cfg(stage_config)
    ds = read_artefact(tsa, schema=SCHEMA_TSA)
    zr = g.n_teeth_ring
    spr = m["samples_per_rev"]
    spectra: dict[str, Any] = {}
    for name, var in (("one_rev", "tsa_one_rev"), ("long", "tsa_long")):
        a = ds[var].values
        amp = np.abs(np.fft.rfft(a)) / a.size
        amp[1:] *= 2
        revs = a.size / spr
        orders = np.fft.rfftfreq(a.size, d=1.0 / spr)
        spectra[name] = (orders, amp, revs)
    orders, amp, _ = spectra["one_rev"]
    rows_k, rows_l, rows_amp = [], [], []
    for k in range(1, m["sideband_harmonics"] + 1):
        for lo in range(-m["sideband_orders"], m["sideband_orders"] + 1):
            o = k * zr + lo
            if 0 < o < orders[-1]:
                rows_k.append(k)
                rows_l.append(lo)
                rows_amp.append(amp[int(round(o))])
    res = xr.Dataset(
        {
            "order_spectrum": (
                "order",
                amp,
                {"units": ds["tsa_one_rev"].attrs["units"], "long_name": "amplitude of the one-revolution TSA"},
            ),
            "order_spectrum_long": ("order_long", spectra["long"][1], {"units": ds["tsa_long"].attrs["units"]}),
            "sideband_k": ("line", np.array(rows_k, dtype=np.int32), {"units": "1", "long_name": "mesh harmonic"}),
            "sideband_l": (
                "line",
                np.array(rows_l, dtype=np.int32),
                {"units": "1", "long_name": "carrier-order offset: line at k Z_r + l carrier orders"},
            ),
            "sideband_amplitude": ("line", np.array(rows_amp), {"units": ds["tsa_one_rev"].attrs["units"]}),
        },
        coords={
            "order": ("order", orders, {"units": "1", "long_name": "carrier order"}),
            "order_long": ("order_long", spectra["long"][0], {"units": "1", "long_name": "carrier order"}),
            "line": ("line", np.arange(len(rows_k), dtype=np.int32), {"units": "1"}),
        },
    )
    attrs = {k: ds.attrs[k] for k in ("condition", "synthetic")}
    attrs["mesh_order"] = zr
    return write_artefact(
        res,
        out,
        schema=SCHEMA_SPECTRA,
        config=stage_config,
        title=f"Order spectra and sidebands, {ds.attrs['condition']}",
        extra_attrs=attrs,
    )


def run_cwt(stage_config: Mapping[str, Any], tsa: str | Path, out: str | Path) -> Path:
    """CWT scalogram of the one-revolution TSA with its cone of influence (thesis Figs 6.1-6.2)."""
    m, _ = _cfg(stage_config)
    ds = read_artefact(tsa, schema=SCHEMA_TSA)
    a = ds["tsa_one_rev"].values
    fs_angle = float(m["samples_per_rev"] * m["carrier_speed_hz"])  # samples per second at the nominal speed
    s = cwt_scalogram(
        a,
        fs_hz=fs_angle,
        wavelet=m["cwt_wavelet"],
        voices_per_octave=m["cwt_voices_per_octave"],
        f_max_hz=min(m["bandpass_high_hz"], 0.49 * fs_angle),
    )
    step = max(1, a.size // 1024)
    res = xr.Dataset(
        {
            "magnitude": (
                ("frequency", "time"),
                s.magnitude[:, ::step].astype(np.float32),
                {"units": ds["tsa_one_rev"].attrs["units"], "long_name": f"|CWT|, {s.wavelet} wavelet"},
            ),
            "coi": ("time", s.coi_hz[::step], {"units": "Hz", "long_name": "cone of influence"}),
        },
        coords={
            "frequency": ("frequency", s.frequency_hz, {"units": "Hz"}),
            "time": ("time", s.time_s[::step], {"units": "s", "long_name": "time in the averaged revolution"}),
        },
    )
    attrs = {k: ds.attrs[k] for k in ("condition", "synthetic")}
    attrs.update({"wavelet": s.wavelet, "time_axis": f"carrier angle / {m['carrier_speed_hz']:g} Hz nominal speed"})
    return write_artefact(
        res,
        out,
        schema=SCHEMA_CWT,
        config=stage_config,
        title=f"CWT scalogram of the one-revolution TSA, {ds.attrs['condition']}",
        extra_attrs=attrs,
    )

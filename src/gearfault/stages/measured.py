"""Measured-data path: recordings (synthetic rig or files), TSA, spectra and CWT per condition."""

from __future__ import annotations

import logging
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from gearfault.core.atomic import write_text_atomic
from gearfault.core.errata import errata_attr
from gearfault.core.errors import ConfigError, InputError
from gearfault.gears.kinematics import kinematics
from gearfault.io.artefacts import read_artefact, write_artefact
from gearfault.io.config import named_gearset, validate_config
from gearfault.io.readers import read_recording
from gearfault.rig import CONDITIONS, RigParameters, simulate_recording
from gearfault.signals import (
    amplitude_spectrum,
    bandpass,
    cwt_scalogram,
    line_amplitudes,
    order_track,
    planet_separation,
    sideband_lines,
    synchronous_average,
)
from gearfault.stages.plan import SCHEMA_CWT, SCHEMA_RIG, SCHEMA_SIDEBANDS, SCHEMA_SPECTRA, SCHEMA_TSA

log = logging.getLogger(__name__)


def _cfg(stage_config: Mapping[str, Any]) -> tuple[dict[str, Any], Any]:
    cfg = validate_config(stage_config, source="stage parameters")
    m = cfg["measured"]
    if m["gearset"] not in cfg["gearsets"]:
        raise ConfigError(f"config key 'measured.gearset' = {m['gearset']!r}: not under 'gearsets'")
    return m, named_gearset(cfg, "measured.gearset", m["gearset"], source="stage parameters")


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
        sensor = rec.metadata["planet0_sensor_carrier_angle_rad"]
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
        sensor = float(e["sensor_angle_rad"])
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
            "planet0_sensor_carrier_angle_rad": float(sensor),
        }
    )
    title = f"{'Synthetic' if attrs['synthetic'] else 'Measured'} recording, {condition.replace('_', ' ')}"
    return write_artefact(ds, out, schema=SCHEMA_RIG, config=stage_config, title=title, extra_attrs=attrs)


def _filtered(m: Mapping[str, Any], g: Any, ds: xr.Dataset, name: str) -> tuple[np.ndarray, dict[str, Any]]:
    """The band-passed signal of a recording artefact and the carrier speed reference for the averages."""
    fs = float(ds.attrs["sampling_rate_hz"])
    x = bandpass(
        ds["acceleration"].values.astype(float),
        fs_hz=fs,
        low_hz=m["bandpass_low_hz"],
        high_hz=m["bandpass_high_hz"],
        name=name,
    )
    zs, zr = g.n_teeth_sun, g.n_teeth_ring
    kw: dict[str, Any] = dict(
        fs_hz=fs,
        samples_per_rev=m["samples_per_rev"],
        interpolation=m["interpolation"],
        max_speed_jump=m["max_speed_jump"],
        name=name,
    )
    if "pulse_time" in ds:
        kw.update(
            pulse_times_s=ds["pulse_time"].values,
            pulses_per_rev=float(ds.attrs["pulses_per_input_rev"]) * (zs + zr) / zs,
        )
    else:
        kw.update(nominal_speed_hz=float(ds.attrs["nominal_speed_hz"]))
    return x, kw


def _mean_speed(kw: Mapping[str, Any]) -> float:
    """Mean carrier speed over the record (Hz): from the pulses, or the nominal speed."""
    if "pulse_times_s" in kw:
        p = np.asarray(kw["pulse_times_s"])
        return float((p.size - 1) / float(kw["pulses_per_rev"]) / (p[-1] - p[0]))
    return float(kw["nominal_speed_hz"])


def run_tsa(stage_config: Mapping[str, Any], recording: str | Path, out: str | Path) -> Path:
    """Band-pass, then carrier TSA over one revolution (thesis) and over the hunting period."""
    m, g = _cfg(stage_config)
    ds = read_artefact(recording, schema=SCHEMA_RIG)
    x, kw = _filtered(m, g, ds, str(recording))
    zs, zr = g.n_teeth_sun, g.n_teeth_ring
    hunting = kinematics(g, carrier_speed_hz=1.0).hunting_period_planet_fault_carrier_revs
    long_revs = m["long_average_revs"] or hunting
    one = synchronous_average(x, revs_per_average=1, **kw)
    try:
        long = synchronous_average(x, revs_per_average=long_revs, **kw)
    except InputError as exc:
        raise InputError(f"{exc} (set measured.long_average_revs or record longer)") from None
    sep_kw = {k: v for k, v in kw.items() if k != "samples_per_rev"}
    sep = planet_separation(
        x,
        n_teeth_sun=zs,
        n_teeth_planet=g.n_teeth_planet,
        n_teeth_ring=zr,
        planet_angles_rad=g.planet_angles,
        sensor_angle_rad=float(ds.attrs.get("planet0_sensor_carrier_angle_rad", 0.0)),
        window=m["planet_window"],
        window_width_rev=m["planet_window_width_rev"],
        samples_per_tooth=m["samples_per_tooth"],
        **sep_kw,
    )
    units = ds["acceleration"].attrs["units"]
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
            "planet_average": (
                ("planet", "planet_angle"),
                sep.planets,
                {"units": units, "long_name": "McFadden windowed average of each planet"},
            ),
            "planet_weight": (
                ("planet", "planet_angle"),
                sep.planet_weight,
                {"units": "1", "long_name": "sum of window weights behind each planet-average sample"},
            ),
            "sun_average": (
                "sun_angle",
                sep.sun,
                {"units": units, "long_name": "McFadden windowed average of the sun"},
            ),
            "planet_residual": (
                ("planet", "planet_angle"),
                sep.planet_residuals(),
                {"units": units, "long_name": "planet average less its tooth-mesh orders k Z_p +- 1, k = 1..3"},
            ),
            "sun_residual": (
                "sun_angle",
                sep.sun_residual(),
                {"units": units, "long_name": "sun average less its tooth-mesh orders k Z_s +- 1, k = 1..3"},
            ),
        },
        coords={
            "angle": ("angle", one.angle_rev, {"units": "1", "long_name": "carrier angle (revolutions)"}),
            "angle_long": ("angle_long", long.angle_rev, {"units": "1", "long_name": "carrier angle (revolutions)"}),
            "planet": ("planet", np.arange(g.n_planets, dtype=np.int32), {"units": "1", "long_name": "planet index"}),
            "planet_angle": (
                "planet_angle",
                sep.planet_angle_rev,
                {"units": "1", "long_name": "planet angle relative to the carrier (revolutions)"},
            ),
            "sun_angle": (
                "sun_angle",
                sep.sun_angle_rev,
                {"units": "1", "long_name": "sun angle relative to the carrier (revolutions)"},
            ),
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
            "n_teeth_planet": g.n_teeth_planet,
            "n_teeth_sun": zs,
            "planet_window": f"{sep.window}, {sep.window_width_rev:.4g} carrier revolutions (McFadden 1994)",
            "planet0_sensor_carrier_angle_rad": float(ds.attrs.get("planet0_sensor_carrier_angle_rad", 0.0)),
            "mean_carrier_speed_hz": _mean_speed(kw),
            "samples_per_rev": int(m["samples_per_rev"]),
            "errata": errata_attr("E-SG-1"),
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


def run_spectra(stage_config: Mapping[str, Any], recording: str | Path, tsa: str | Path, out: str | Path) -> Path:
    """Order spectra (TSA and order-tracked record) and the sideband lines k f_m + l f_c + p f_s (carrier orders)."""
    m, g = _cfg(stage_config)
    rec = read_artefact(recording, schema=SCHEMA_RIG)
    ds = read_artefact(tsa, schema=SCHEMA_TSA)
    units = ds["tsa_one_rev"].attrs["units"]
    spr = m["samples_per_rev"]
    x, kw = _filtered(m, g, rec, str(recording))
    tracked = order_track(x, **kw)
    orders_tr, amp_tr = amplitude_spectrum(tracked.signal, fs_hz=spr, window="flattop")
    spectra = {}
    for var in ("tsa_one_rev", "tsa_long"):
        spectra[var] = amplitude_spectrum(ds[var].values, fs_hz=spr, window="rect")
    lines = sideband_lines(
        n_teeth_sun=g.n_teeth_sun,
        n_teeth_ring=g.n_teeth_ring,
        n_harmonics=m["sideband_harmonics"],
        carrier_orders=m["sideband_orders"],
        sun_orders=m["sideband_sun_orders"],
    )
    inside = lines.order < orders_tr[-1]
    tol = 2.0 / tracked.n_revs  # the flat-top main lobe is about +-2 bins
    amp_lines = line_amplitudes(orders_tr, amp_tr, lines.order, tolerance=tol)
    mean_fc = tracked.mean_speed_hz
    keep = np.flatnonzero(inside)
    gaps = np.diff(lines.order)
    nearest = np.minimum(np.r_[np.inf, gaps], np.r_[gaps, np.inf])  # lines are sorted by order
    resolved = nearest > 2 * tol
    pattern = (lines.p == 0) & (np.mod(lines.k * g.n_teeth_ring + lines.l, g.n_planets) == 0)
    res = xr.Dataset(
        {
            "order_spectrum": (
                "order",
                spectra["tsa_one_rev"][1],
                {"units": units, "long_name": "amplitude of the one-revolution TSA (thesis Figs 4.3-4.4)"},
            ),
            "order_spectrum_long": (
                "order_long",
                spectra["tsa_long"][1],
                {"units": units, "long_name": "amplitude of the long TSA"},
            ),
            "order_spectrum_tracked": (
                "order_tracked",
                amp_tr.astype(np.float32),
                {"units": units, "long_name": "flat-top amplitude spectrum of the order-tracked record"},
            ),
            "sideband_k": ("line", lines.k[keep].astype(np.int32), {"units": "1", "long_name": "mesh harmonic k"}),
            "sideband_l": ("line", lines.l[keep].astype(np.int32), {"units": "1", "long_name": "carrier orders l"}),
            "sideband_p": ("line", lines.p[keep].astype(np.int32), {"units": "1", "long_name": "sun orders p"}),
            "sideband_label": ("line", np.array(lines.labels(), dtype=object)[keep].astype(str), {"units": "1"}),
            "sideband_order": (
                "line",
                lines.order[keep],
                {"units": "1", "long_name": "k Z_r + l + p (Z_s + Z_r)/Z_s carrier orders"},
            ),
            "sideband_frequency": (
                "line",
                lines.order[keep] * mean_fc,
                {"units": "Hz", "long_name": "line frequency at the mean carrier speed"},
            ),
            "sideband_amplitude": (
                "line",
                amp_lines[keep],
                {"units": units, "long_name": "flat-top amplitude at the line (order-tracked record)"},
            ),
            "sideband_resolved": (
                "line",
                resolved[keep].astype(np.int8),
                {
                    "units": "1",
                    "long_name": "1 if no other line lies within two tolerances (record long enough to separate it)",
                },
            ),
            "sideband_healthy_pattern": (
                "line",
                pattern[keep].astype(np.int8),
                {
                    "units": "1",
                    "long_name": "1 for the lines a healthy gearbox shows at a ring sensor: p = 0 and k Z_r + l a "
                    "multiple of N (McFadden & Smith 1985)",
                },
            ),
        },
        coords={
            "order": ("order", spectra["tsa_one_rev"][0], {"units": "1", "long_name": "carrier order"}),
            "order_long": ("order_long", spectra["tsa_long"][0], {"units": "1", "long_name": "carrier order"}),
            "order_tracked": ("order_tracked", orders_tr, {"units": "1", "long_name": "carrier order"}),
            "line": ("line", np.arange(keep.size, dtype=np.int32), {"units": "1"}),
        },
    )
    attrs = {k: ds.attrs[k] for k in ("condition", "synthetic")}
    attrs.update(
        {
            "mesh_order": g.n_teeth_ring,
            "sun_order": (g.n_teeth_sun + g.n_teeth_ring) / g.n_teeth_sun,
            "mean_carrier_speed_hz": mean_fc,
            "tracked_revolutions": tracked.n_revs,
            "line_tolerance_orders": tol,
        }
    )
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


def run_sidebands(
    stage_config: Mapping[str, Any], spectra: list[str | Path], out: str | Path, markdown: str | Path
) -> Path:
    """Healthy-against-faulty sideband comparison over every condition (thesis Figs 4.3-4.4, as a table)."""
    m, _ = _cfg(stage_config)
    sets = [read_artefact(p, schema=SCHEMA_SPECTRA) for p in spectra]
    conds = [str(d.attrs["condition"]) for d in sets]
    ref = m["reference_condition"]
    if ref not in conds:
        raise ConfigError(
            f"config key 'measured.reference_condition' = {ref!r}: not among the conditions {conds}; "
            "set it to the recording the others are compared with"
        )
    base = sets[conds.index(ref)]
    for c, d in zip(conds, sets, strict=True):
        if d.sizes["line"] != base.sizes["line"] or not np.allclose(d["sideband_order"], base["sideband_order"]):
            raise InputError(f"{spectra[conds.index(c)]}: its sideband lines differ from those of {ref!r}")
    amp = np.vstack([d["sideband_amplitude"].values for d in sets])
    floor = 1e-12 * np.nanmax(amp)
    change = 20 * np.log10((amp + floor) / (amp[conds.index(ref)] + floor))
    resolved = base["sideband_resolved"].values == 1
    units = base["sideband_amplitude"].attrs["units"]
    res = xr.Dataset(
        {
            "amplitude": (("condition", "line"), amp, {"units": units, "long_name": "flat-top amplitude at the line"}),
            "change": (
                ("condition", "line"),
                change,
                {"units": "dB", "long_name": f"amplitude relative to {ref}"},
            ),
            "lines_risen": (
                "condition",
                np.sum(change[:, resolved] > 6.0, axis=1).astype(np.int32),
                {"units": "1", "long_name": f"resolved lines at least 6 dB above {ref}"},
            ),
            "median_change": (
                "condition",
                np.nanmedian(change[:, resolved], axis=1),
                {"units": "dB", "long_name": f"median change of the resolved lines relative to {ref}"},
            ),
            "resolved": ("line", base["sideband_resolved"].values, base["sideband_resolved"].attrs),
            "healthy_pattern": (
                "line",
                base["sideband_healthy_pattern"].values,
                base["sideband_healthy_pattern"].attrs,
            ),
            "label": ("line", base["sideband_label"].values.astype(str), {"units": "1"}),
            "order": ("line", base["sideband_order"].values, base["sideband_order"].attrs),
            "frequency": ("line", base["sideband_frequency"].values, base["sideband_frequency"].attrs),
        },
        coords={
            "condition": ("condition", np.array(conds, dtype=str), {"units": "1"}),
            "line": ("line", base["line"].values, {"units": "1"}),
        },
    )
    synthetic = int(all(int(d.attrs["synthetic"]) for d in sets))
    path = write_artefact(
        res,
        out,
        schema=SCHEMA_SIDEBANDS,
        config=stage_config,
        title=f"Sidebands k fm + l fc + p fs, each condition against {ref}",
        extra_attrs={"reference_condition": ref, "synthetic": synthetic},
    )
    _write_sideband_markdown(res, ref, synthetic, markdown)
    return path


def _write_sideband_markdown(res: xr.Dataset, ref: str, synthetic: int, path: str | Path) -> None:
    conds = [str(c) for c in res["condition"].values]
    units = res["amplitude"].attrs["units"]
    lines = [
        f"# Sidebands k·f_m + l·f_c + p·f_s against `{ref}`",
        "",
        f"Data: {'the synthetic rig (not measurements)' if synthetic else 'recordings'}. Amplitudes are flat-top "
        f"order-spectrum readings of the order-tracked record, in {units}; 'change' is 20 log10(amplitude / {ref}).",
        "",
        "The summary counts the lines the record resolves (no other line within two tolerances).",
        "",
        f"| condition | median line change vs {ref} (dB) | lines risen by 6 dB or more |",
        "|---|---|---|",
    ]
    n_res = int(np.sum(res["resolved"].values))
    lines += [
        f"| {c} | {d:+.1f} | {int(k)} of {n_res} |"
        for c, d, k in zip(conds, res["median_change"].values, res["lines_risen"].values, strict=True)
    ]
    if not np.all(res["resolved"].values):
        lines += [
            "",
            f"Lines marked * are closer than two line tolerances to another line: the record is too short to "
            f"separate them ({int(np.sum(res['resolved'].values == 0))} of {res.sizes['line']} lines).",
        ]
    for i, c in enumerate(conds):
        if c == ref:
            continue
        ch = res["change"].values[i]
        top = np.argsort(np.nan_to_num(ch, nan=-np.inf))[::-1][:8]
        lines += [
            "",
            f"## {c}: the lines that rose most",
            "",
            f"| line | carrier order | frequency (Hz) | {ref} | {c} | change (dB) |",
            "|---|---|---|---|---|---|",
        ]
        for j in top:
            star = "" if res["resolved"].values[j] else "*"
            lines.append(
                f"| {res['label'].values[j]}{star} | {res['order'].values[j]:.3f} | {res['frequency'].values[j]:.2f} | "
                f"{res['amplitude'].values[conds.index(ref), j]:.3g} | {res['amplitude'].values[i, j]:.3g} | "
                f"{ch[j]:+.1f} |"
            )
    write_text_atomic(path, lines)

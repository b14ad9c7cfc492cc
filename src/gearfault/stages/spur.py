"""Spur-pair stages: mesh stiffness study, the three fault cases, step convergence, Parey comparison."""

from __future__ import annotations

import logging
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from gearfault.core.atomic import write_text_atomic
from gearfault.core.errata import errata_attr
from gearfault.core.errors import InputError
from gearfault.gears.mesh_stiffness import ToothCrack, chondros_j, mesh_stiffness_curve
from gearfault.io.artefacts import read_artefact, write_artefact
from gearfault.io.config import spur_model_from_config, spur_pair_from_config, validate_config
from gearfault.io.schemas import SCHEMA_SPUR_CASE as SCHEMA_CASE
from gearfault.io.schemas import SCHEMA_SPUR_COMPARISON as SCHEMA_COMPARISON
from gearfault.io.schemas import SCHEMA_SPUR_CONVERGENCE as SCHEMA_CONVERGENCE
from gearfault.io.schemas import SCHEMA_SPUR_STIFFNESS as SCHEMA_STIFFNESS
from gearfault.signals import amplitude_spectrum, harmonic_amplitudes, waveform_statistics
from gearfault.stages._progress import integration_progress

log = logging.getLogger(__name__)

SPUR_ERRATA = ("E-DY-5", "E-DY-6", "E-DY-7", "E-DY-8", "E-DY-9", "E-DY-10", "E-DY-12")

RESPONSES = {
    "pinion_bearing_acceleration": ("m s-2", "pinion bearing (lateral) acceleration", "bearing_acceleration_pinion"),
    "gear_bearing_acceleration": ("m s-2", "gear bearing (lateral) acceleration", "bearing_acceleration_gear"),
    "pinion_pitch_acceleration": (
        "m s-2",
        "pinion tangential acceleration at the pitch point",
        "pitch_acceleration_pinion",
    ),
    "gear_pitch_acceleration": ("m s-2", "gear tangential acceleration at the pitch point", "pitch_acceleration_gear"),
    "mesh_force": ("N", "dynamic tooth load", "mesh_force_n"),
    "transmission_error": ("m", "dynamic transmission error r_b1 phi_1 - r_b2 phi_2", "transmission_error_m"),
    "mesh_deflection": ("m", "mesh deflection along the line of action", "mesh_deflection_m"),
    "mesh_stiffness": ("N m-1", "mesh stiffness", "mesh_stiffness_n_m"),
}


def _spur_cfg(stage_config: Mapping[str, Any]) -> dict[str, Any]:
    return validate_config(stage_config, source="stage parameters")["spur"]


def run_spur_stiffness(stage_config: Mapping[str, Any], out: str | Path) -> Path:
    """Mesh stiffness for several profile shifts (Figs 3.15-3.17), its Fourier form and the cracked tooth (Fig 3.23)."""
    s = _spur_cfg(stage_config)
    shifts = [float(x) for x in s["stiffness_profile_shifts"]]
    ppm = 256
    curves = [
        mesh_stiffness_curve(spur_pair_from_config(s["pair"], profile_shift=x), points_per_mesh=ppm) for x in shifts
    ]
    pair = spur_pair_from_config(s["pair"])
    healthy = mesh_stiffness_curve(pair, points_per_mesh=ppm)
    n_rev = healthy.angle_rad.size
    fourier = healthy.fourier(15)
    depths = [float(d) for d in s["crack_depth_ratios"]]
    min_ratio, mean_ratio, single_ratio, double_ratio, spring = [], [], [], [], []
    cracked_curves = []
    for d in depths:
        c = mesh_stiffness_curve(pair, points_per_mesh=ppm, crack=ToothCrack(d)) if d > 0 else healthy
        cracked_curves.append(c.stiffness_n_m)
        win = (
            c.cracked_in_contact
            if d > 0
            else mesh_stiffness_curve(pair, points_per_mesh=ppm, crack=ToothCrack(1e-9)).cracked_in_contact
        )
        ratio = c.stiffness_n_m[win] / healthy.stiffness_n_m[win]
        n_c = healthy.n_in_contact[win]
        min_ratio.append(float(c.stiffness_n_m[win].min() / healthy.stiffness_n_m[win].min()))
        mean_ratio.append(float(ratio.mean()))
        single_ratio.append(float(ratio[n_c == 1].mean()))
        double_ratio.append(float(ratio[n_c == 2].mean()))
        spring.append(ToothCrack(d).rotational_spring_n_m_rad(pair) if d > 0 else np.inf)
    ds = xr.Dataset(
        {
            "stiffness_vs_shift": (
                ("profile_shift", "angle"),
                np.array([c.stiffness_n_m for c in curves]),
                {"units": "N m-1", "long_name": "mesh stiffness, X_1 = -X_2 = profile_shift"},
            ),
            "pairs_in_contact_vs_shift": (
                ("profile_shift", "angle"),
                np.array([c.n_in_contact for c in curves]),
                {"units": "1"},
            ),
            "contact_ratio": (
                "profile_shift",
                np.array([spur_pair_from_config(s["pair"], profile_shift=x).contact_ratio for x in shifts]),
                {"units": "1"},
            ),
            "stiffness_fourier15": (
                "angle",
                fourier(healthy.angle_rad),
                {"units": "N m-1", "long_name": "15-harmonic Fourier series of the healthy stiffness"},
            ),
            "fourier_cos": ("harmonic", fourier.cos_n_m, {"units": "N m-1"}),
            "fourier_sin": ("harmonic", fourier.sin_n_m, {"units": "N m-1"}),
            "stiffness_vs_crack": (("crack_depth_ratio", "angle"), np.array(cracked_curves), {"units": "N m-1"}),
            "min_stiffness_ratio": (
                "crack_depth_ratio",
                np.array(min_ratio),
                {"units": "1", "long_name": "min stiffness while the cracked tooth is in mesh / healthy min"},
            ),
            "mean_stiffness_ratio": ("crack_depth_ratio", np.array(mean_ratio), {"units": "1"}),
            "single_contact_ratio": (
                "crack_depth_ratio",
                np.array(single_ratio),
                {"units": "1", "long_name": "mean cracked/healthy ratio in the single-contact zone"},
            ),
            "double_contact_ratio": (
                "crack_depth_ratio",
                np.array(double_ratio),
                {"units": "1", "long_name": "mean cracked/healthy ratio in the double-contact zone"},
            ),
            "crack_spring": (
                "crack_depth_ratio",
                np.array(spring),
                {"units": "N m rad-1", "long_name": "K_theta, eq 3.46"},
            ),
            "chondros_j": ("crack_depth_ratio", chondros_j(np.array(depths)), {"units": "1"}),
            "pairs_in_contact": ("angle", healthy.n_in_contact, {"units": "1"}),
        },
        coords={
            "profile_shift": ("profile_shift", np.array(shifts), {"units": "1"}),
            "angle": ("angle", healthy.angle_rad, {"units": "rad", "long_name": "pinion angle"}),
            "crack_depth_ratio": ("crack_depth_ratio", np.array(depths), {"units": "1"}),
            "harmonic": ("harmonic", np.arange(1, 16, dtype=np.int32), {"units": "1"}),
        },
    )
    log.info("mesh stiffness: %d points per revolution, CR = %.4f", n_rev, pair.contact_ratio)
    return write_artefact(
        ds,
        out,
        schema=SCHEMA_STIFFNESS,
        config=stage_config,
        title="Mesh stiffness of the Parey et al. (2006) spur pair: profile shift, Fourier form, tooth crack",
        extra_attrs={
            "errata": errata_attr("E-DY-10", "E-DY-12"),
            "contact_ratio": pair.contact_ratio,
            "mesh_period_rad": healthy.mesh_period_rad,
            "method": "Kuang & Yang (1992) tooth stiffness, Hertz, pairs in series; Chondros crack spring",
        },
    )


def _analysis_window(resp: Any, discard_s: float, pinion_hz: float) -> slice:
    per_rev = resp.fs_hz / pinion_hz
    start = int(math.ceil(discard_s * resp.fs_hz))
    n_rev = int((resp.time_s.size - start) // per_rev)
    if n_rev < 1:
        raise InputError(
            f"spur.duration_s - spur.discard_s covers less than one pinion revolution ({1 / pinion_hz:.4g} s)"
        )
    return slice(start, start + int(round(n_rev * per_rev)))


def run_spur_case(stage_config: Mapping[str, Any], case: str, out: str | Path) -> Path:
    """Simulate one case (healthy, pitted, cracked) and write its time responses and spectra."""
    s = _spur_cfg(stage_config)
    if case not in ("healthy", "pitted", "cracked"):
        raise InputError(f"case = {case!r}: must be one of 'healthy', 'pitted', 'cracked'")
    model = spur_model_from_config(s, case)
    with integration_progress(f"spur {case}"):
        resp = model.simulate(duration_s=s["duration_s"], time_step_s=s["time_step_s"], output_every=s["output_every"])
    w = _analysis_window(resp, s["discard_s"], model.params.pinion_speed_hz)
    t = resp.time_s[w]
    ds = xr.Dataset(coords={"time": ("time", t, {"units": "s", "standard_name": "time", "axis": "T"})})
    for name, (unit, long_name, attr) in RESPONSES.items():
        ds[name] = ("time", np.asarray(getattr(resp, attr))[w], {"units": unit, "long_name": long_name})
    ds["contact_state"] = (
        "time",
        resp.contact_state[w],
        {
            "units": "1",
            "flag_values": np.array([-1, 0, 1], dtype=np.int8),
            "flag_meanings": "back_flank_contact separated drive_flank_contact",
        },
    )
    f, _ = amplitude_spectrum(t, fs_hz=resp.fs_hz)
    ds = ds.assign_coords(frequency=("frequency", f, {"units": "Hz"}))
    for name in (
        "pinion_bearing_acceleration",
        "gear_bearing_acceleration",
        "pinion_pitch_acceleration",
        "gear_pitch_acceleration",
        "mesh_force",
    ):
        _, a = amplitude_spectrum(ds[name].values, fs_hz=resp.fs_hz)
        ds[f"{name}_spectrum"] = (
            "frequency",
            a,
            {"units": ds[name].attrs["units"], "long_name": f"amplitude spectrum of {ds[name].attrs['long_name']}"},
        )
    fn = model.natural_frequencies_hz()
    ds = ds.assign_coords(mode=("mode", np.arange(fn.size, dtype=np.int32), {"units": "1"}))
    ds["natural_frequency"] = (
        "mode",
        fn,
        {"units": "Hz", "long_name": "natural frequencies at maximum mesh stiffness"},
    )
    log.info("spur %s: %d samples, separation %.4f", case, t.size, resp.separation_share)
    attrs: dict[str, Any] = {
        "case": case,
        "errata": errata_attr(*SPUR_ERRATA),
        "mesh_frequency_hz": model.mesh_frequency_hz,
        "sampling_rate_hz": resp.fs_hz,
        "integrator": f"explicit RK4, fixed step {s['time_step_s']:g} s (shortest natural period {1 / fn[-1]:.4g} s)",
        "analysis_window": f"{t.size} samples = {t.size / resp.fs_hz * model.params.pinion_speed_hz:.0f} pinion "
        f"revolutions after {s['discard_s']:g} s",
        "assumptions": "prime-mover/load inertias, mesh damping ratio, backlash, gear error and pit dimensions are not "
        "given in the thesis; see the config for the values used",
    }
    if case == "pitted":
        pt = model.pitting
        attrs["pitting_pulse_width_s"] = pt.pulse_width_s(model.pair, model.pinion_speed_rad_s)
        attrs["pitting_force_amplitude_n"] = pt.force_amplitude_n(model.pair)
        attrs["pitting_sliding_velocity_m_s"] = pt.sliding_velocity_m_s(model.pair, model.pinion_speed_rad_s)
    return write_artefact(
        ds,
        out,
        schema=SCHEMA_CASE,
        config=stage_config,
        title=f"6-DOF spur pair, {case} pinion (Parey et al. 2006 model)",
        extra_attrs=attrs,
    )


def run_spur_convergence(stage_config: Mapping[str, Any], out: str | Path) -> Path:
    """Step-refinement study of the healthy case over 0.03 s: relative RMS error against the finest step."""
    s = _spur_cfg(stage_config)
    model = spur_model_from_config(s, "healthy")
    steps = sorted(float(h) for h in s["convergence_steps_s"])[::-1]
    dt_out = steps[0] * 2
    traces = []
    for h in steps:
        every = int(round(dt_out / h))
        if abs(every * h - dt_out) > 1e-12 * dt_out:
            raise InputError(f"spur.convergence_steps_s = {steps}: each step must divide {dt_out:g} s")
        r = model.simulate(duration_s=0.03, time_step_s=h, output_every=every)
        traces.append(np.vstack([r.bearing_acceleration_pinion, r.mesh_force_n]))
    ref = traces[-1]
    err = np.array(
        [
            [
                np.sqrt(np.mean((tr[i] - ref[i]) ** 2)) / np.sqrt(np.mean((ref[i] - ref[i].mean()) ** 2))
                for i in range(2)
            ]
            for tr in traces[:-1]
        ]
    )
    order = np.log2(err[:-1] / err[1:])
    ds = xr.Dataset(
        {
            "relative_rms_error": (("step", "quantity"), err, {"units": "1", "long_name": "against the finest step"}),
            "observed_order": (("refinement", "quantity"), order, {"units": "1"}),
        },
        coords={
            "step": ("step", np.array(steps[:-1]), {"units": "s"}),
            "refinement": ("refinement", np.arange(order.shape[0], dtype=np.int32), {"units": "1"}),
            "quantity": (
                "quantity",
                np.array(["pinion_bearing_acceleration", "mesh_force"], dtype=object),
                {"units": "1"},
            ),
        },
    )
    log.info("convergence: errors %s, orders %s", err[:, 0], order[:, 0])
    return write_artefact(
        ds,
        out,
        schema=SCHEMA_CONVERGENCE,
        config=stage_config,
        title="Step-refinement convergence of the 6-DOF spur model (RK4)",
        extra_attrs={"reference_step_s": steps[-1], "window_s": 0.03},
    )


def run_spur_comparison(
    stage_config: Mapping[str, Any], cases: Sequence[str | Path], out: str | Path, markdown: str | Path
) -> Path:
    """Comparison table over the case artefacts, as netCDF and as a markdown report section."""
    s = _spur_cfg(stage_config)
    nh = int(s["n_harmonics_table"])
    names, stats, harm, sep, fm = [], [], [], [], None
    for p in cases:
        ds = read_artefact(p, schema=SCHEMA_CASE)
        names.append(str(ds.attrs["case"]))
        x = ds["pinion_bearing_acceleration"].values
        stats.append(waveform_statistics(x))
        fm = float(ds.attrs["mesh_frequency_hz"])
        harm.append(
            harmonic_amplitudes(
                ds["frequency"].values,
                ds["pinion_bearing_acceleration_spectrum"].values,
                fundamental_hz=fm,
                n_harmonics=nh,
            )
        )
        sep.append(float(np.mean(ds["contact_state"].values != 1)))
    out_ds = xr.Dataset(
        {
            "rms": ("case", np.array([st.rms for st in stats]), {"units": "m s-2"}),
            "peak": ("case", np.array([st.peak for st in stats]), {"units": "m s-2"}),
            "crest_factor": ("case", np.array([st.crest_factor for st in stats]), {"units": "1"}),
            "kurtosis": ("case", np.array([st.kurtosis for st in stats]), {"units": "1"}),
            "harmonic_amplitude": (
                ("case", "harmonic"),
                np.array(harm),
                {"units": "m s-2", "long_name": "pinion bearing acceleration at k f_m"},
            ),
            "separation_share": (
                "case",
                np.array(sep),
                {"units": "1", "long_name": "time share without drive-flank contact"},
            ),
        },
        coords={
            "case": ("case", np.array(names, dtype=object), {"units": "1"}),
            "harmonic": ("harmonic", np.arange(1, nh + 1, dtype=np.int32), {"units": "1"}),
        },
    )
    path = write_artefact(
        out_ds,
        out,
        schema=SCHEMA_COMPARISON,
        config=stage_config,
        title="Parey et al. (2006) comparison: pinion bearing acceleration statistics",
        extra_attrs={"mesh_frequency_hz": fm, "errata": errata_attr(*SPUR_ERRATA)},
    )
    lines = [
        "# Spur pair (Parey et al. 2006): healthy, pitted and cracked pinion",
        "",
        f"Mesh frequency: {fm:.2f} Hz (20 teeth at 1000 rpm: 333.33 Hz).",
        "",
        "Pinion bearing acceleration over the analysis window:",
        "",
        "| case | RMS (m/s²) | peak (m/s²) | crest factor | kurtosis | "
        + " | ".join(f"{k}·f_m (m/s²)" for k in range(1, nh + 1))
        + " | separation share |",
        "|---" * (6 + nh) + "|",
    ]
    for i, n in enumerate(names):
        st = stats[i]
        lines.append(
            f"| {n} | {st.rms:.3f} | {st.peak:.3f} | {st.crest_factor:.3f} | {st.kurtosis:.3f} | "
            + " | ".join(f"{a:.4f}" for a in harm[i])
            + f" | {sep[i]:.4f} |"
        )
    lines += [
        "",
        "What can be compared with Parey et al. (2006) and the thesis (Figs 3.29-3.32): the mesh frequency, the "
        "periodic pattern of the healthy bearing acceleration at the mesh period, and the once-per-revolution "
        "impulses that pitting adds (raised peak, crest factor and kurtosis, and raised mesh harmonics, as in Fig "
        "3.38). What cannot be checked: absolute amplitudes, because the thesis does not give the prime-mover and "
        "load inertias, the mesh damping ratio, the backlash, the gear error or the pit dimensions, and Parey's "
        "figures are not available here as numbers. The values used are in the artefacts' `config_json`.",
    ]
    write_text_atomic(markdown, lines)
    return path

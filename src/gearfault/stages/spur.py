"""Spur-pair stages: mesh stiffness study, the three fault cases, step convergence, Parey comparison.

Each stage's ``stage_config`` is validated and read in its ``spur`` section only (a bad value is a
:class:`~gearfault.core.errors.ConfigError` naming its key). ``RESPONSES`` maps each stored response to the
attribute of the model's response that holds it; ``SPUR_ERRATA`` lists the errata ids the case and comparison
artefacts record; ``log`` is the module's logger.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from gearfault.core.atomic import write_text_atomic
from gearfault.core.errata import errata_attr
from gearfault.core.errors import InputError
from gearfault.gears.mesh_stiffness import ToothCrack, chondros_j, mesh_stiffness_curve
from gearfault.io.codecs.dynamics import (
    SPUR_CASE,
    SPUR_COMPARISON,
    SPUR_CONVERGENCE,
    SPUR_SPECTRA,
    SPUR_STIFFNESS,
    SpurCaseArtefact,
    SpurComparisonArtefact,
    SpurConvergenceArtefact,
    SpurStiffnessArtefact,
)
from gearfault.io.config import validate_config
from gearfault.io.models import spur_model_from_config, spur_pair_from_config
from gearfault.signals import amplitude_spectrum, harmonic_amplitudes, waveform_statistics
from gearfault.stages._progress import integration_progress

log = logging.getLogger(__name__)

SPUR_ERRATA = ("E-DY-5", "E-DY-6", "E-DY-7", "E-DY-8", "E-DY-9", "E-DY-10", "E-DY-12")

#: Each stored response and the attribute of the model's response that holds it.
RESPONSES = {
    "pinion_bearing_acceleration": "bearing_acceleration_pinion",
    "gear_bearing_acceleration": "bearing_acceleration_gear",
    "pinion_pitch_acceleration": "pitch_acceleration_pinion",
    "gear_pitch_acceleration": "pitch_acceleration_gear",
    "mesh_force": "mesh_force_n",
    "transmission_error": "transmission_error_m",
    "mesh_deflection": "mesh_deflection_m",
    "mesh_stiffness": "mesh_stiffness_n_m",
}


def _spur_cfg(stage_config: Mapping[str, Any]) -> dict[str, Any]:
    return validate_config(stage_config, source="stage parameters")["spur"]


def run_spur_stiffness(stage_config: Mapping[str, Any], out: str | Path) -> Path:
    """Mesh stiffness for several profile shifts (Figs 3.15-3.17), its Fourier form and the cracked tooth (Fig 3.23).

    Every curve has 256 points per mesh period over one pinion revolution; the Fourier form keeps 15 harmonics.
    For each crack depth, the cracked-to-healthy stiffness ratios (minimum, mean, and the means over the single-
    and double-contact zones) are taken while the cracked tooth is in contact, with its Chondros crack spring.

    Parameters
    ----------
    stage_config : mapping
        The config; it reads ``spur.pair``, ``spur.stiffness_profile_shifts`` (X_1 = -X_2) and
        ``spur.crack_depth_ratios`` (a/h).
    out : str or Path
        The mesh-stiffness artefact to write (``results/spur/mesh_stiffness.nc``).

    Returns
    -------
    Path
        The mesh-stiffness artefact, ``out``.
    """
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
        c = mesh_stiffness_curve(pair, points_per_mesh=ppm, fault=ToothCrack(d)) if d > 0 else healthy
        cracked_curves.append(c.stiffness_n_m)
        win = (
            c.faulty_in_contact
            if d > 0
            else mesh_stiffness_curve(pair, points_per_mesh=ppm, fault=ToothCrack(1e-9)).faulty_in_contact
        )
        ratio = c.stiffness_n_m[win] / healthy.stiffness_n_m[win]
        n_c = healthy.n_in_contact[win]
        min_ratio.append(float(c.stiffness_n_m[win].min() / healthy.stiffness_n_m[win].min()))
        mean_ratio.append(float(ratio.mean()))
        single_ratio.append(float(ratio[n_c == 1].mean()))
        double_ratio.append(float(ratio[n_c == 2].mean()))
        spring.append(ToothCrack(d).rotational_spring_n_m_rad(pair) if d > 0 else np.inf)
    record = SpurStiffnessArtefact(
        profile_shift=np.array(shifts),
        angle_rad=healthy.angle_rad,
        crack_depth_ratio=np.array(depths),
        stiffness_vs_shift=np.array([c.stiffness_n_m for c in curves]),
        pairs_in_contact_vs_shift=np.array([c.n_in_contact for c in curves]),
        contact_ratio=np.array([spur_pair_from_config(s["pair"], profile_shift=x).contact_ratio for x in shifts]),
        stiffness_fourier15=fourier(healthy.angle_rad),
        fourier_cos=fourier.cos_n_m,
        fourier_sin=fourier.sin_n_m,
        stiffness_vs_crack=np.array(cracked_curves),
        min_stiffness_ratio=np.array(min_ratio),
        mean_stiffness_ratio=np.array(mean_ratio),
        single_contact_ratio=np.array(single_ratio),
        double_contact_ratio=np.array(double_ratio),
        crack_spring=np.array(spring),
        chondros_j=chondros_j(np.array(depths)),
        pairs_in_contact=healthy.n_in_contact,
        errata=errata_attr("E-DY-10", "E-DY-12"),
        pair_contact_ratio=pair.contact_ratio,
        mesh_period_rad=healthy.mesh_period_rad,
        method="Kuang & Yang (1992) tooth stiffness, Hertz, pairs in series; Chondros crack spring",
    )
    log.info("mesh stiffness: %d points per revolution, CR = %.4f", n_rev, pair.contact_ratio)
    return SPUR_STIFFNESS.write(record, out, config=stage_config)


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
    """Simulate one case (healthy, pitted, cracked) and write its time responses and spectra.

    The 6-DOF model is integrated by RK4 for ``spur.duration_s``; the stored window starts after
    ``spur.discard_s`` and holds a whole number of pinion revolutions. The responses of :data:`RESPONSES` and the
    amplitude spectra of the accelerations and the mesh force go with the contact state.

    Parameters
    ----------
    stage_config : mapping
        The config; it reads ``spur.pair``, ``spur.model``, ``spur.pitting`` or ``spur.crack`` for those cases,
        ``spur.duration_s``, ``time_step_s``, ``output_every`` and ``discard_s``.
    case : str
        ``"healthy"``, ``"pitted"`` or ``"cracked"`` (the pinion's tooth 0).
    out : str or Path
        The case artefact to write (``results/spur/{case}.nc``).

    Returns
    -------
    Path
        Path of the case artefact.

    Raises
    ------
    InputError
        If ``case`` is unknown, or the window after ``spur.discard_s`` is shorter than one pinion revolution.
    """
    s = _spur_cfg(stage_config)
    if case not in ("healthy", "pitted", "cracked"):
        raise InputError(f"case = {case!r}: must be one of 'healthy', 'pitted', 'cracked'")
    model = spur_model_from_config(s, case)
    with integration_progress(f"spur {case}"):
        sol = model.simulate(duration_s=s["duration_s"], time_step_s=s["time_step_s"], output_every=s["output_every"])
    resp = model.response(sol)
    w = _analysis_window(resp, s["discard_s"], model.params.pinion_speed_hz)
    t = resp.time_s[w]
    responses = {name: np.asarray(getattr(resp, attr))[w] for name, attr in RESPONSES.items()}
    f, _ = amplitude_spectrum(t, fs_hz=resp.fs_hz)
    fn = model.natural_frequencies_hz()
    log.info("spur %s: %d samples, separation %.4f", case, t.size, resp.separation_share)
    pitting: dict[str, float] = {}
    if case == "pitted":
        pt = model.pitting
        pitting = {
            "pitting_pulse_width_s": pt.pulse_width_s(model.pair, model.pinion_speed_rad_s),
            "pitting_force_amplitude_n": pt.force_amplitude_n(model.pair),
            "pitting_sliding_velocity_m_s": pt.sliding_velocity_m_s(model.pair, model.pinion_speed_rad_s),
        }
    record = SpurCaseArtefact(
        case=case,
        time_s=t,
        frequency_hz=f,
        responses=responses,
        spectra={name: amplitude_spectrum(responses[name], fs_hz=resp.fs_hz)[1] for name in SPUR_SPECTRA},
        contact_state=resp.contact_state[w],
        natural_frequency_hz=fn,
        mesh_frequency_hz=model.mesh_frequency_hz,
        sampling_rate_hz=resp.fs_hz,
        errata=errata_attr(*SPUR_ERRATA),
        integrator=f"explicit RK4, fixed step {s['time_step_s']:g} s (shortest natural period {1 / fn[-1]:.4g} s)",
        analysis_window=f"{t.size} samples = {t.size / resp.fs_hz * model.params.pinion_speed_hz:.0f} pinion "
        f"revolutions after {s['discard_s']:g} s",
        assumptions="prime-mover/load inertias, mesh damping ratio, backlash, gear error and pit dimensions are not "
        "given in the thesis; see the config for the values used",
        pitting=pitting,
    )
    return SPUR_CASE.write(record, out, config=stage_config)


def run_spur_convergence(stage_config: Mapping[str, Any], out: str | Path) -> Path:
    """Step-refinement study of the healthy case over 0.03 s: relative RMS error against the finest step.

    Every step's run is stored at the same output interval, twice the largest step; the errors of the pinion
    bearing acceleration and the mesh force are relative to the finest run's RMS about its mean, and the observed
    order is log2 of the ratio of successive errors.

    Parameters
    ----------
    stage_config : mapping
        The config; it reads ``spur.convergence_steps_s`` (the steps [s], any order), ``spur.pair`` and
        ``spur.model``.
    out : str or Path
        The convergence artefact to write (``results/spur/convergence.nc``).

    Returns
    -------
    Path
        The convergence artefact written.

    Raises
    ------
    InputError
        If a step does not divide twice the largest step.
    """
    s = _spur_cfg(stage_config)
    model = spur_model_from_config(s, "healthy")
    steps = sorted(float(h) for h in s["convergence_steps_s"])[::-1]
    dt_out = steps[0] * 2
    traces = []
    for h in steps:
        every = int(round(dt_out / h))
        if abs(every * h - dt_out) > 1e-12 * dt_out:
            raise InputError(f"spur.convergence_steps_s = {steps}: each step must divide {dt_out:g} s")
        r = model.response(model.simulate(duration_s=0.03, time_step_s=h, output_every=every))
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
    log.info("convergence: errors %s, orders %s", err[:, 0], order[:, 0])
    record = SpurConvergenceArtefact(
        step_s=np.array(steps[:-1]),
        quantity=np.array(["pinion_bearing_acceleration", "mesh_force"]),
        relative_rms_error=err,
        observed_order=order,
        reference_step_s=steps[-1],
        window_s=0.03,
    )
    return SPUR_CONVERGENCE.write(record, out, config=stage_config)


def run_spur_comparison(
    stage_config: Mapping[str, Any], cases: Sequence[str | Path], out: str | Path, markdown: str | Path
) -> Path:
    """Comparison table over the case artefacts, as netCDF and as a markdown report section.

    For each case, the waveform statistics (RMS, peak, crest factor, kurtosis) and mesh-harmonic amplitudes of
    the pinion bearing acceleration [m/s^2], and the share of the window without drive-flank contact.

    Parameters
    ----------
    stage_config : mapping
        The config; it reads ``spur.n_harmonics_table`` (mesh harmonics in the table).
    cases : sequence of str or Path
        The case artefacts of :func:`run_spur_case`, in the table's order.
    out : str or Path
        The comparison artefact to write (``results/spur/comparison.nc``).
    markdown : str or Path
        The markdown section (``results/spur/comparison.md``): the table and what can and cannot be compared
        with Parey et al. (2006).

    Returns
    -------
    Path
        ``out``, the netCDF comparison.
    """
    s = _spur_cfg(stage_config)
    nh = int(s["n_harmonics_table"])
    names, stats, harm, sep, fm = [], [], [], [], None
    for p in cases:
        c = SPUR_CASE.read(p)
        names.append(c.case)
        stats.append(waveform_statistics(c.responses["pinion_bearing_acceleration"]))
        fm = c.mesh_frequency_hz
        harm.append(
            harmonic_amplitudes(
                c.frequency_hz, c.spectra["pinion_bearing_acceleration"], fundamental_hz=fm, n_harmonics=nh
            )
        )
        sep.append(float(np.mean(c.contact_state != 1)))
    record = SpurComparisonArtefact(
        case=np.array(names),
        rms=np.array([st.rms for st in stats]),
        peak=np.array([st.peak for st in stats]),
        crest_factor=np.array([st.crest_factor for st in stats]),
        kurtosis=np.array([st.kurtosis for st in stats]),
        harmonic_amplitude=np.array(harm),
        separation_share=np.array(sep),
        mesh_frequency_hz=fm,
        errata=errata_attr(*SPUR_ERRATA),
    )
    path = SPUR_COMPARISON.write(record, out, config=stage_config)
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

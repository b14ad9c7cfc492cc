"""Planetary fault simulations: rotational and 15-DOF models, healthy / sun crack / planet crack, sidebands.

:func:`run_planetary_case` simulates one model and case, :func:`run_planetary_sidebands` tabulates the lines that
a fault raises, :func:`run_planetary_validation` checks the 15-DOF model. Their ``stage_config`` is validated and
read in its ``planetary`` section, with the gear set ``planetary.gearset`` under ``gearsets``; a bad value is a
:class:`~gearfault.core.errors.ConfigError`. "The model-building keys" below are those
:func:`~gearfault.io.models.planetary_model_from_config` reads: ``gearset``, ``model``, ``sun_speed_hz``,
``input_torque_n_m``, the damping, crack and faulty-tooth keys, ``stiffness_form``, ``n_harmonics``,
``points_per_mesh`` and ``face_width_m``. ``LINEAR_NEWTON_TOL`` is the rotational model's Newton tolerance,
``PLANETARY_ERRATA`` and ``NONLINEAR_ERRATA`` the errata ids the artefacts record (the latter for the 15-DOF model
only); ``log`` is the module's logger. ``NonlinearPlanetaryModel`` is re-exported from
:mod:`gearfault.dynamics.planetary_nonlinear`.
"""

from __future__ import annotations

import itertools
import logging
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from gearfault.core.atomic import write_text_atomic
from gearfault.core.errata import errata_attr
from gearfault.core.errors import InputError
from gearfault.dynamics.integrators import GeneralizedAlpha
from gearfault.dynamics.planetary_nonlinear import NonlinearPlanetaryModel
from gearfault.io.codecs.dynamics import (
    PLANETARY_CASE,
    PLANETARY_SIDEBANDS,
    PLANETARY_VALIDATION,
    PlanetaryCaseArtefact,
    PlanetarySidebandsArtefact,
    PlanetaryValidationArtefact,
)
from gearfault.io.config import validate_config
from gearfault.io.models import planetary_model_from_config
from gearfault.signals import amplitude_spectrum
from gearfault.stages._progress import integration_progress

log = logging.getLogger(__name__)

#: Newton tolerance of the linear (rotational) model, relative to its largest force: its residual is linear in the
#: unknowns, so one or two iterations reach it.
LINEAR_NEWTON_TOL = 1e-10
PLANETARY_ERRATA = ("E-K-1", "E-MP-2", "E-MP-5", "E-DY-11", "E-DY-13", "E-DY-14", "E-DY-15", "E-DY-16")
NONLINEAR_ERRATA = ("E-DY-1", "E-DY-2", "E-DY-3", "E-DY-4")


def _cfg(stage_config: Mapping[str, Any]) -> dict[str, Any]:
    return validate_config(stage_config, source="stage parameters")


def run_planetary_case(stage_config: Mapping[str, Any], kind: str, case: str, out: str | Path) -> Path:
    """Simulate one planetary model and case; write every DOF's acceleration and spectrum.

    The model runs for ``planetary.transient_s`` plus ``planetary.carrier_revolutions`` carrier revolutions with
    the generalized-alpha scheme; the analysis window is the part after the transient. Rotational accelerations
    are stored as angular accelerations [rad/s^2] (the rotational model's ``u`` divided by its radius),
    translations [m/s^2]; each DOF's Hann amplitude spectrum and every mesh's stiffness [N/m] over the window go
    with them.

    Parameters
    ----------
    stage_config : mapping
        The config; it reads ``planetary`` (the model-building keys, ``rotational_step_s`` or
        ``nonlinear_step_s``, ``output_rate_hz``, ``transient_s``, ``carrier_revolutions``, ``rho_inf``,
        ``newton_tol`` for the 15-DOF model, ``damping_ratio``, ``damping_reference_hz``, ``stiffness_form``,
        ``crack_depth_ratio``) and the gear set ``planetary.gearset``.
    kind : str
        ``"rotational"`` (purely rotational model) or ``"nonlinear"`` (15-DOF model).
    case : str
        ``"healthy"``, ``"sun_crack"`` or ``"planet_crack"``.
    out : str or Path
        The case artefact to write (``results/planetary/{model}_{case}.nc``).

    Returns
    -------
    Path
        The case artefact written.

    Raises
    ------
    InputError
        If ``kind`` or ``case`` is unknown, or ``planetary.output_rate_hz`` is not 1/(n x step) for a whole n.
    ConfigError
        If the config is invalid or the model refuses its parameters.
    """
    if kind not in ("rotational", "nonlinear"):
        raise InputError(f"model = {kind!r}: must be 'rotational' or 'nonlinear'")
    if case not in ("healthy", "sun_crack", "planet_crack"):
        raise InputError(f"case = {case!r}: must be 'healthy', 'sun_crack' or 'planet_crack'")
    cfg = _cfg(stage_config)
    p = cfg["planetary"]
    model = planetary_model_from_config(cfg, kind, case)
    excitation = model.excitation
    kin = excitation.kin
    h = p["rotational_step_s"] if kind == "rotational" else p["nonlinear_step_s"]
    every = round(1.0 / (h * p["output_rate_hz"]))
    if every < 1 or abs(every * h * p["output_rate_hz"] - 1) > 1e-9:
        raise InputError(
            f"planetary.output_rate_hz = {p['output_rate_hz']:g}: must be 1/(n x step) for an integer n (step {h:g} s)"
        )
    fs = 1.0 / (h * every)
    t_rev = 1.0 / abs(kin.carrier_speed_hz)
    duration = p["transient_s"] + p["carrier_revolutions"] * t_rev
    tol = LINEAR_NEWTON_TOL if kind == "rotational" else p["newton_tol"]
    method = GeneralizedAlpha(rho_inf=p["rho_inf"], step_s=h, tol=tol)
    with integration_progress(f"{kind} model"):
        sol = model.simulate(duration_s=duration, method=method, output_every=every)
    stats = dict(sol.statistics)
    if kind == "rotational":
        acc = sol.acceleration / model.radii_m[:, None]
        labels = [lab.replace(".u", ".theta") for lab in model.dof_labels]
        units = ["rad s-2"] * len(labels)
    else:
        acc = sol.acceleration
        labels = list(model.dof_labels)
        units = ["rad s-2" if lab.endswith("theta") else "m s-2" for lab in labels]
    start = math.ceil(p["transient_s"] * fs)
    n_win = round(p["carrier_revolutions"] * t_rev * fs)
    w = slice(start, min(start + n_win, acc.shape[1]))
    t = sol.time_s[w]
    a = acc[:, w]
    kt = excitation.at(t)
    mesh_labels = list(excitation.mesh_labels)
    f, _ = amplitude_spectrum(a[0], fs_hz=fs, window="hann")
    spec = np.array([amplitude_spectrum(x, fs_hz=fs, window="hann")[1] for x in a])
    fn = model.natural_frequencies_hz()
    damping = (
        model.damping.describe()
        if kind == "rotational"
        else (
            f"stiffness-proportional on mesh and bearing deformations, ratio {p['damping_ratio']:g} at "
            f"{p['damping_reference_hz']:g} Hz"
        )
    )
    log.info("planetary %s %s: %d samples at %g Hz %s", kind, case, t.size, fs, stats)
    record = PlanetaryCaseArtefact(
        model=kind,
        case=case,
        gearset=model.gearset.name,
        dof=np.array(labels),
        dof_units=np.array(units),
        mesh=np.array(mesh_labels),
        time_s=t,
        frequency_hz=f,
        acceleration=a,
        acceleration_spectrum=spec,
        mesh_stiffness_n_m=kt,
        natural_frequency_hz=fn,
        mesh_frequency_hz=kin.mesh_frequency_hz,
        carrier_frequency_hz=abs(kin.carrier_speed_hz),
        sun_frequency_hz=abs(kin.sun_speed_hz),
        sun_fault_frequency_hz=kin.sun_fault_hz,
        planet_fault_frequency_hz=kin.planet_fault_one_side_hz,
        sampling_rate_hz=fs,
        damping=damping,
        integrator=method.describe() + f", Newton tolerance {tol:g}",
        analysis_window=f"{p['carrier_revolutions']} carrier revolutions after {p['transient_s']:g} s",
        mesh_stiffness=f"{p['stiffness_form']} (Kuang & Yang teeth + Hertz, scaled to the mean stiffness; "
        "ring teeth approximated with the external-tooth fit)",
        errata=errata_attr(*PLANETARY_ERRATA, *(NONLINEAR_ERRATA if kind == "nonlinear" else ())),
        statistics={k: float(v) for k, v in stats.items()},
        crack_depth_ratio=p["crack_depth_ratio"] if case != "healthy" else None,
    )
    return PLANETARY_CASE.write(record, out, config=stage_config)


def _line_amplitude(f: np.ndarray, a: np.ndarray, freq: float) -> float:
    i = int(np.argmin(np.abs(f - freq)))
    return float(a[max(i - 1, 0) : i + 2].max())


def run_planetary_sidebands(
    stage_config: Mapping[str, Any], inputs: Sequence[str | Path], out: str | Path, markdown: str | Path
) -> Path:
    """Which k f_m + l f_c + p f_s lines of the sun's acceleration rise in each faulty case against healthy.

    Lines k f_m + l f_c + p f_s + r f_m/Z_p of the sun's angular-acceleration spectrum, the simplest label
    claiming each frequency bin; a line counts as risen when its faulty amplitude is at least
    ``sideband_rise_factor`` times the healthy one (+-1 bin) and at least 1e-3 of the faulty spectrum's maximum. A
    faulty case without the same model's healthy case is skipped.

    Parameters
    ----------
    stage_config : mapping
        The config; it reads ``planetary.sideband_harmonics`` (k from 1), ``sideband_l_max``, ``sideband_p_max``,
        ``sideband_r_max`` (largest abs(l), abs(p), abs(r)) and ``sideband_rise_factor``.
    inputs : sequence of str or Path
        Case artefacts of :func:`run_planetary_case`, healthy ones among them, in any order.
    out : str or Path
        The sideband table to write (``results/planetary/sidebands.nc``).
    markdown : str or Path
        The table as markdown: the 15 strongest rises per model and case.

    Returns
    -------
    Path
        ``out``, the netCDF table.
    """
    p = _cfg(stage_config)["planetary"]
    by_key = {}
    for path in inputs:
        c = PLANETARY_CASE.read(path)
        by_key[(c.model, c.case)] = c
    rows: list[dict[str, Any]] = []
    for (kind, case), c in sorted(by_key.items()):
        if case == "healthy" or (kind, "healthy") not in by_key:
            continue
        ref = by_key[(kind, "healthy")]
        fm, fc, fsun = c.mesh_frequency_hz, c.carrier_frequency_hz, c.sun_frequency_hz
        fpl = c.planet_fault_frequency_hz
        f = c.frequency_hz
        dof = "sun.theta"
        af = c.acceleration_spectrum[c.dof_index(dof)]
        ah = ref.acceleration_spectrum[ref.dof_index(dof)]
        floor = 1e-3 * af.max()
        seen: set[int] = set()
        combos = sorted(
            itertools.product(
                range(1, p["sideband_harmonics"] + 1),
                range(-p["sideband_l_max"], p["sideband_l_max"] + 1),
                range(-p["sideband_p_max"], p["sideband_p_max"] + 1),
                range(-p["sideband_r_max"], p["sideband_r_max"] + 1),
            ),
            key=lambda c: (abs(c[1]) + abs(c[2]) + abs(c[3]), abs(c[3]), c),
        )  # the simplest label claims a frequency bin first
        for k, l, pp, rr in combos:
            freq = k * fm + l * fc + pp * fsun + rr * fpl
            if freq <= 0 or freq >= f[-1]:
                continue
            b = int(np.argmin(np.abs(f - freq)))
            peak = max(b - 1, 0) + int(np.argmax(af[max(b - 1, 0) : b + 2]))
            if peak in seen:
                continue
            seen.add(peak)
            fa, ha = float(af[peak]), _line_amplitude(f, ah, f[peak])
            if fa >= floor and fa >= p["sideband_rise_factor"] * ha:
                rows.append(
                    {
                        "model": kind,
                        "case": case,
                        "k": k,
                        "l": l,
                        "p": pp,
                        "r": rr,
                        "frequency_hz": freq,
                        "healthy": ha,
                        "faulty": fa,
                        "ratio": fa / max(ha, 1e-300),
                    }
                )
    rows.sort(key=lambda r: (r["model"], r["case"], -r["ratio"]))
    record = PlanetarySidebandsArtefact(
        model=np.array([r["model"] for r in rows]),
        case=np.array([r["case"] for r in rows]),
        k=np.array([r["k"] for r in rows], dtype=np.int32),
        l=np.array([r["l"] for r in rows], dtype=np.int32),
        p=np.array([r["p"] for r in rows], dtype=np.int32),
        r=np.array([r["r"] for r in rows], dtype=np.int32),
        line_frequency_hz=np.array([r["frequency_hz"] for r in rows]),
        healthy_amplitude=np.array([r["healthy"] for r in rows]),
        faulty_amplitude=np.array([r["faulty"] for r in rows]),
        rise_ratio=np.array([r["ratio"] for r in rows]),
        dof="sun.theta",
        rise_factor=p["sideband_rise_factor"],
        reference="thesis section 3.2.2.7 (Figs 3.54-3.55); lines per [63]",
    )
    path = PLANETARY_SIDEBANDS.write(record, out, config=stage_config)
    lines = [
        "# Planetary sidebands: lines of the sun's angular acceleration that rise with a fault",
        "",
        f"Lines k·f_m + l·f_c + p·f_s + r·f_m/Z_p (k ≤ {p['sideband_harmonics']}, |l| ≤ {p['sideband_l_max']}, "
        f"|p| ≤ {p['sideband_p_max']}, |r| ≤ {p['sideband_r_max']}) whose amplitude is at least "
        f"{p['sideband_rise_factor']:g}× the healthy one and above 1e-3 of the largest line. A planet-tooth fault "
        "repeats at f_m/Z_p, which is not an integer combination of f_c and f_s, hence the fourth index r. When "
        "several labels fall in one frequency bin the simplest is listed. The 15 strongest rises per model and "
        "case:",
        "",
    ]
    for (kind, case), group in itertools.groupby(rows, key=lambda r: (r["model"], r["case"])):
        lines += [
            f"## {kind}, {case.replace('_', ' ')}",
            "",
            "| k | l | p | r | frequency (Hz) | healthy (rad/s²) | faulty (rad/s²) | ratio |",
            "|---|---|---|---|---|---|---|---|",
        ]
        for r in list(group)[:15]:
            lines.append(
                f"| {r['k']} | {r['l']} | {r['p']} | {r['r']} | {r['frequency_hz']:.3f} | {r['healthy']:.4g} | "
                f"{r['faulty']:.4g} | {r['ratio']:.2f} |"
            )
        lines.append("")
    if not rows:
        lines.append("No line rose by the factor above.")
    write_text_atomic(markdown, lines)
    return path


__all__ = ["NonlinearPlanetaryModel", "run_planetary_case", "run_planetary_sidebands"]


def run_planetary_validation(stage_config: Mapping[str, Any], out: str | Path) -> Path:
    """Validation of the 15-DOF model: (a) stiff bearings vs the rotational model, (b) linearisation vs
    Lin & Parker with a fixed ring, (c) energy conservation without damping and forcing.

    (a) Both healthy models with bearings of 1e11 N/m (and the ring's torsional stiffness raised to 1e13) run
    0.25 carrier revolutions after the transient at a 5 us step; the first ten mesh harmonics of the sun's angular
    acceleration are compared. (b) The natural frequencies at rest against Lin & Parker's with the ring's DOFs
    removed. (c) The spread of the total energy, relative to the largest potential energy, over 0.02 s of free
    vibration from a small random perturbation (no damping, load or mesh-stiffness variation, rho_inf = 1) at
    steps of 10 and 5 us.

    Parameters
    ----------
    stage_config : mapping
        The config; it reads ``planetary`` (the model-building keys, ``transient_s``, ``rho_inf`` and
        ``newton_tol``) and the gear set ``planetary.gearset``.
    out : str or Path
        The validation artefact to write (``results/planetary/validation.nc``).

    Returns
    -------
    Path
        The validation artefact's path.

    Raises
    ------
    ConfigError
        If the config is invalid or a model refuses its parameters.
    """
    import dataclasses

    import scipy.linalg

    from gearfault.dynamics.planetary_nonlinear import lin_parker_clamped_ring

    cfg = _cfg(stage_config)
    p = cfg["planetary"]
    rot = planetary_model_from_config(cfg, "rotational", "healthy")
    non = planetary_model_from_config(cfg, "nonlinear", "healthy")
    # (b) linearisation at rest against Lin & Parker with the ring's DOFs removed
    f_nl = non.natural_frequencies_hz()
    m_lp, k_lp = lin_parker_clamped_ring(non.params)
    f_lp = np.sqrt(np.clip(scipy.linalg.eigh(k_lp, m_lp, eigvals_only=True), 0, None)) / (2 * math.pi)
    # (a) very stiff bearings: the rotational DOFs follow the rotational model (ring held as stiffly)
    stiff = 1e11
    params_stiff = dataclasses.replace(
        non.params,
        bearing_stiffness_sun_n_m=stiff,
        bearing_stiffness_carrier_n_m=stiff,
        bearing_stiffness_planet_n_m=stiff,
        torsional_stiffness_ring_n_m=1e13,
    )
    non_s = dataclasses.replace(non, params=params_stiff)
    rot_s = dataclasses.replace(rot, params=params_stiff)
    kin = rot.kin
    h = 5e-6
    n_rev = 0.25
    t_end = p["transient_s"] + n_rev / abs(kin.carrier_speed_hz)
    sol_r = rot_s.simulate(
        duration_s=t_end, method=GeneralizedAlpha(p["rho_inf"], h, LINEAR_NEWTON_TOL), output_every=10
    )
    sol_n = non_s.simulate(duration_s=t_end, method=GeneralizedAlpha(p["rho_inf"], h, p["newton_tol"]), output_every=10)
    fs = 1.0 / (10 * h)
    win = sol_r.time_s >= p["transient_s"]
    a_r = sol_r.acceleration[2, win] / rot_s.radii_m[2]
    a_n = sol_n.acceleration[2, win]
    n_w = min(a_r.size, a_n.size)
    fr, ar = amplitude_spectrum(a_r[:n_w], fs_hz=fs, window="hann")
    _, an = amplitude_spectrum(a_n[:n_w], fs_hz=fs, window="hann")
    harmonics = np.arange(1, 11)
    amp_r = np.array([_line_amplitude(fr, ar, k * kin.mesh_frequency_hz) for k in harmonics])
    amp_n = np.array([_line_amplitude(fr, an, k * kin.mesh_frequency_hz) for k in harmonics])
    # (c) energy: no damping, no load, constant mesh stiffness, rho_inf = 1
    cons = dataclasses.replace(non, input_torque_n_m=0.0, damping_ratio=0.0, constant_mesh_stiffness=True)
    rng = np.random.default_rng(12345)
    pert = (1e-6 * rng.standard_normal(non.n_dof), 1e-3 * rng.standard_normal(non.n_dof))
    drift = []
    steps = (1e-5, 5e-6)
    for hh in steps:
        s = cons.simulate(
            duration_s=0.02,
            method=GeneralizedAlpha(rho_inf=1.0, step_s=hh, tol=1e-9, max_iter=50),
            static_start=False,
            perturbation=pert,
        )
        idx = range(0, s.time_s.size, max(1, s.time_s.size // 200))
        e = np.array(
            [
                cons.kinetic_energy(s.displacement[:, i], s.velocity[:, i])
                + cons.potential_energy(s.displacement[:, i])
                for i in idx
            ]
        )
        v = np.array([cons.potential_energy(s.displacement[:, i]) for i in idx])
        drift.append(float((e.max() - e.min()) / v.max()))
    max_f = float(np.max(np.abs(f_nl[1:] - f_lp[1:]) / f_lp[1:]))
    log.info("validation: (b) max rel %.2e, (a) harmonic ratios %s, (c) %s", max_f, amp_n / amp_r, drift)
    record = PlanetaryValidationArtefact(
        linearised_frequency_hz=f_nl,
        lin_parker_frequency_hz=f_lp,
        rotational_harmonic_amplitude=amp_r,
        nonlinear_harmonic_amplitude=amp_n,
        stiff_frequency_hz=fr,
        stiff_rotational_spectrum=ar,
        stiff_nonlinear_spectrum=an,
        energy_steps_s=np.array(steps),
        energy_relative_variation=np.array(drift),
        max_relative_frequency_difference=max_f,
        stiff_bearing_n_m=stiff,
        errata=errata_attr(*NONLINEAR_ERRATA, "E-DY-15", "E-DY-16"),
    )
    return PLANETARY_VALIDATION.write(record, out, config=stage_config)

"""Measured-data path: recordings (synthetic rig or files), TSA, spectra and CWT per condition.

Per condition: :func:`run_recording` -> :func:`run_tsa` -> :func:`run_spectra` and :func:`run_cwt`; over all
conditions, :func:`run_sidebands`. Each stage's ``stage_config`` is validated and must name, in
``measured.gearset``, a gear set defined under ``gearsets`` (else a :class:`~gearfault.core.errors.ConfigError`).
``log`` is the module's logger.
"""

from __future__ import annotations

import hashlib
import logging
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from gearfault.core.atomic import write_text_atomic
from gearfault.core.errata import errata_attr
from gearfault.core.errors import ConfigError, InputError
from gearfault.diagnosis.study import carrier_reference
from gearfault.gears.kinematics import kinematics, speed_ratio
from gearfault.io.codecs.measured import (
    CWT,
    RECORDING,
    SIDEBANDS,
    SPECTRA,
    TSA,
    CwtArtefact,
    RecordingArtefact,
    SidebandsArtefact,
    SpectraArtefact,
    TsaArtefact,
)
from gearfault.io.config import validate_config
from gearfault.io.models import dynamic_rig_from_config, named_gearset
from gearfault.io.readers import read_recording
from gearfault.rig import CONDITIONS, DYNAMIC_CONDITIONS, RigParameters, simulate_dynamic_recording, simulate_recording
from gearfault.signals import (
    SpeedReference,
    amplitude_spectrum,
    bandpass,
    cwt_scalogram,
    line_amplitudes,
    order_track,
    planet_separation,
    pulse_times_from_tacho,
    sideband_comparison,
    sideband_lines,
    synchronous_average,
)
from gearfault.signals.refinement import refine_speed
from gearfault.stages._progress import integration_progress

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
    """Write the recording of one condition: synthetic rig, or the manifest's file.

    A synthetic record draws from its own random stream, seeded by ``measured.seed`` and the condition's name. A
    file is read with its manifest entry; its speed reference is the tacho's pulses (input shaft) or, without a
    tacho channel, the nominal carrier speed. The artefact records the file's content as the attribute
    ``source_sha256`` (the workflow also reruns the job when the file is replaced: it is the rule's input).

    Parameters
    ----------
    stage_config : mapping
        The config; it reads ``measured.source`` and ``measured.gearset``, then for the synthetic rig
        ``measured.seed``, ``duration_s``, ``carrier_speed_hz``, ``speed_fluctuation`` and ``snr_db``, or for
        recordings the condition's entry of ``measured.recordings``.
    condition : str
        The condition to record (a synthetic rig condition, or a key of the manifest).
    out : str or Path
        The recording artefact to write (``results/rig/{condition}.nc``).

    Returns
    -------
    Path
        ``out``.

    Raises
    ------
    ConfigError
        If the synthetic rig does not know the condition, the manifest has no entry for it, or its entry gives
        neither a tacho channel nor a nominal speed.
    InputError
        If the recording file cannot be read as its entry says (:func:`~gearfault.io.readers.read_recording`),
        or its tacho gives no usable pulses.
    """
    m, g = _cfg(stage_config)
    sign = 1.0
    checksum: dict[str, str] = {}
    if m["source"] == "synthetic":
        known = DYNAMIC_CONDITIONS if m["rig"] == "dynamic" else CONDITIONS
        if condition not in known:
            raise ConfigError(
                f"config key 'measured.conditions' has {condition!r}: the {m['rig']} rig knows {', '.join(known)}"
            )
        if m["rig"] == "dynamic":
            with integration_progress(f"dynamic rig, {condition}"):
                rec = simulate_dynamic_recording(
                    condition=condition,
                    duration_s=m["duration_s"],
                    rng=_condition_seed(m["seed"], condition),
                    location=m["fault_location"],
                    gearset=g,
                    params=dynamic_rig_from_config(m, source="stage parameters"),
                )
            sign = float(rec.metadata["planet_angles_sign"])
        else:
            rec = simulate_recording(
                condition=condition,
                duration_s=m["duration_s"],
                rng=_condition_seed(m["seed"], condition),
                gearset=g,
                params=RigParameters(
                    carrier_speed_hz=m["carrier_speed_hz"], speed_fluctuation=m["speed_fluctuation"], snr_db=m["snr_db"]
                ),
            )
        speed = rec.speed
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
            channel_axis=e["channel_axis"],
            channel_index=e["channel_index"],
            tacho_index=e["tacho_index"],
        )
        with open(e["path"], "rb") as fh:  # the content read, whatever becomes of the file afterwards
            checksum = {"source_sha256": hashlib.file_digest(fh, "sha256").hexdigest()}
        if rec.tacho is not None:
            pulses = pulse_times_from_tacho(rec.tacho, fs_hz=rec.fs_hz, name=e["path"])
            speed = SpeedReference.from_pulses(
                pulses, pulses_per_rev=float(e["pulses_per_rev"]), shaft=str(e["tacho_shaft"])
            )
        elif e["nominal_speed_hz"] is None:
            raise ConfigError(
                f"config key 'measured.recordings.{condition}': give tacho_channel or nominal_speed_hz as the speed reference"
            )
        else:
            speed = SpeedReference.from_nominal_speed(e["nominal_speed_hz"], shaft="carrier")
        if e["sensor_angle_rad"] is None:
            sensor, how = _estimated_sensor_angle(rec.signal, rec.fs_hz, speed, g, m, name=str(e["path"]))
            checksum["sensor_angle"] = how
        else:
            sensor = float(e["sensor_angle_rad"])
            checksum["sensor_angle"] = "given (measured.recordings.<condition>.sensor_angle_rad)"
    return RECORDING.write(
        RecordingArtefact(
            condition=condition,
            signal=rec.signal,
            fs_hz=rec.fs_hz,
            units=rec.units,
            speed=speed,
            planet0_sensor_carrier_angle_rad=float(sensor),
            source_file=rec.source,
            synthetic=bool(int(rec.metadata.get("synthetic", 0))),
            labels={
                "rig": m["rig"] if m["source"] == "synthetic" else "recording",
                **rec.metadata,
                **checksum,
            },
            planet_angles_sign=sign,
        ),
        out,
        config=stage_config,
    )


def _estimated_sensor_angle(
    x: np.ndarray, fs_hz: float, speed: SpeedReference, g: Any, m: Mapping[str, Any], *, name: str
) -> tuple[float, str]:
    """The carrier angle of planet 0's pass from the mesh band's envelope in the one-revolution TSA
    (:func:`~gearfault.signals.planet_separation.planet_pass_angle`), and how it was found; 0 when the record
    cannot be averaged (the TSA stage then says why)."""
    from gearfault.diagnosis.calibration import estimate_sensor_angle

    try:
        angle, depth = estimate_sensor_angle(
            x,
            fs_hz=fs_hz,
            speed=speed,
            gearset=g,
            bandpass_low_hz=m["bandpass_low_hz"],
            bandpass_high_hz=m["bandpass_high_hz"],
            samples_per_rev=m["samples_per_rev"],
            name=name,
        )
    except InputError as exc:
        log.debug("%s: sensor angle not estimated: %s", name, exc)
        return 0.0, "0 (the record could not be averaged to estimate it)"
    how = (
        f"estimated from the mesh band's envelope: {angle:.4f} rad, modulo 2 pi / {g.n_planets} (the planets' labels "
        f"are a convention; envelope modulation {depth:.2f})"
    )
    if depth < 0.05:
        log.warning("%s: the planet passes hardly modulate the mesh band (%.3f): the sensor angle %s", name, depth, how)
    return angle, how


def _refined_speed(
    x: np.ndarray, fs_hz: float, carrier: SpeedReference, g: Any, m: Mapping[str, Any], *, name: str
) -> tuple[SpeedReference, str]:
    """The carrier angle refined by the phase of the strongest mesh line (:func:`refine_speed`), and what the
    averages were referenced to, in words; the reference unchanged, with a warning, when no line could be
    followed.

    The candidates are every mesh harmonic k Z_r below the band-pass edge with its planet-pass neighbours
    k Z_r + l, |l| <= N; the lines stand N orders apart on the ring (the demodulation band's bound). A seed the
    order tracking refuses (too few revolutions, a missed pulse) is left to the averages, which say why."""
    kind = carrier.origin or carrier.kind
    fc = carrier.mean_speed_hz((x.size - 1) / fs_hz)
    zr, n = int(g.n_teeth_ring), int(g.n_planets)
    top = min(float(m["bandpass_high_hz"]), 0.4 * fs_hz)
    k_max = max(1, int(top // (zr * fc))) if np.isfinite(fc) and fc > 0 else 1
    orders = [k * zr + lag for k in range(1, k_max + 1) for lag in range(-n, n + 1)]
    try:
        res = refine_speed(x, fs_hz=fs_hz, speed=carrier, orders=orders, spacing_orders=n, name=name)
    except InputError as exc:
        log.debug("%s: angle refinement skipped: %s", name, exc)
        return carrier, kind
    if not res.improved:
        log.warning(
            "%s: the carrier angle could not be refined from the vibration (no mesh line near carrier orders "
            "%d-%d could be followed; the best, order %g, gathered %.2f of its band's power, %.2f before): the "
            "%s reference is kept; set measured.angle_refinement: never to skip the attempt",
            name,
            orders[0],
            orders[-1],
            res.tracked_order,
            res.line_share_refined,
            res.line_share,
            kind,
        )
        return carrier, kind
    how = (
        f"{res.speed.origin}: {kind} refined by the phase of carrier order {res.tracked_order:g} (its line holds "
        f"{res.line_share:.3f} of its band's power on the {kind}, {res.line_share_refined:.3f} refined)"
    )
    log.info("%s: %s", name, how)
    return res.speed, how


def _filtered(m: Mapping[str, Any], g: Any, r: RecordingArtefact, name: str) -> tuple[np.ndarray, dict[str, Any], str]:
    """The band-passed signal of a recording, the arguments of its angle-domain averages (carrier revolutions,
    the angle refined from the vibration where ``measured.angle_refinement`` says so), and that reference in
    words."""
    x = bandpass(
        r.signal,
        fs_hz=r.fs_hz,
        low_hz=m["bandpass_low_hz"],
        high_hz=m["bandpass_high_hz"],
        order=m["bandpass_order"],
        name=name,
    )
    speed = carrier_reference(r.speed, g)
    how = speed.origin or speed.kind
    if m["angle_refinement"] == "always" or (m["angle_refinement"] == "auto" and not r.synthetic):
        speed, how = _refined_speed(x, r.fs_hz, speed, g, m, name=name)
    kw: dict[str, Any] = dict(
        fs_hz=r.fs_hz,
        speed=speed,
        samples_per_rev=m["samples_per_rev"],
        interpolation=m["interpolation"],
        max_speed_jump=m["max_speed_jump"],
        name=name,
    )
    return x, kw, how


def run_tsa(stage_config: Mapping[str, Any], recording: str | Path, out: str | Path) -> Path:
    """Band-pass, then carrier TSA over one revolution (thesis) and over the hunting period.

    Also McFadden's planet separation: the per-planet and sun averages and their residuals.

    Parameters
    ----------
    stage_config : mapping
        The config; from ``measured`` it reads ``bandpass_low_hz``, ``bandpass_high_hz``, ``samples_per_rev``,
        ``interpolation``, ``max_speed_jump``, ``long_average_revs`` (None: the planet-fault hunting period),
        ``planet_window``, ``planet_window_width_rev`` and ``samples_per_tooth``, and the gear set's tooth
        numbers and planet angles.
    recording : str or Path
        The condition's recording artefact (:func:`run_recording`).
    out : str or Path
        The TSA artefact to write (``results/tsa/{condition}.nc``).

    Returns
    -------
    Path
        Path of the TSA artefact.

    Raises
    ------
    InputError
        If the record is too short for the long average, or the averaging refuses it (a speed jump above
        ``max_speed_jump``, for instance).
    """
    m, g = _cfg(stage_config)
    rec = RECORDING.read(recording)
    x, kw, how = _filtered(m, g, rec, str(recording))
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
        n_teeth_sun=g.n_teeth_sun,
        n_teeth_planet=g.n_teeth_planet,
        n_teeth_ring=g.n_teeth_ring,
        planet_angles_rad=[rec.planet_angles_sign * psi for psi in g.planet_angles],
        sensor_angle_rad=rec.planet0_sensor_carrier_angle_rad,
        window=m["planet_window"],
        window_width_rev=m["planet_window_width_rev"],
        samples_per_tooth=m["samples_per_tooth"],
        **sep_kw,
    )
    tsa = TsaArtefact(
        condition=rec.condition,
        synthetic=rec.synthetic,
        sampling_rate_hz=rec.fs_hz,
        units=rec.units,
        one_rev=one,
        long=long,
        planets=sep.planets,
        planet_weight=sep.planet_weight,
        planet_angle_rev=sep.planet_angle_rev,
        sun=sep.sun,
        sun_angle_rev=sep.sun_angle_rev,
        planet_residual=sep.planet_residuals(),
        sun_residual=sep.sun_residual(),
        hunting_period_revs=hunting,
        bandpass=f"{m['bandpass_low_hz']:g}-{m['bandpass_high_hz']:g} (zero-phase Butterworth)",
        interpolation=m["interpolation"],
        n_teeth_ring=g.n_teeth_ring,
        n_teeth_planet=g.n_teeth_planet,
        n_teeth_sun=g.n_teeth_sun,
        planet_window=f"{sep.window}, {sep.window_width_rev:.4g} carrier revolutions (McFadden 1994)",
        planet0_sensor_carrier_angle_rad=rec.planet0_sensor_carrier_angle_rad,
        mean_carrier_speed_hz=kw["speed"].mean_speed_hz(),
        errata=errata_attr("E-SG-1"),
        speed_reference=how,
    )
    return TSA.write(tsa, out, config=stage_config)


def run_spectra(stage_config: Mapping[str, Any], recording: str | Path, tsa: str | Path, out: str | Path) -> Path:
    """Order spectra (TSA and order-tracked record) and the sideband lines k f_m + l f_c + p f_s (carrier orders).

    The lines' amplitudes are read from the flat-top spectrum of the order-tracked record, within +-2 bins; only
    the lines below its highest order are kept.

    Parameters
    ----------
    stage_config : mapping
        The config; it reads ``measured.bandpass_low_hz``, ``bandpass_high_hz``, ``samples_per_rev``,
        ``interpolation`` and ``max_speed_jump`` (the order tracking), ``sideband_harmonics``,
        ``sideband_orders`` and ``sideband_sun_orders`` (the lines), and the gear set.
    recording : str or Path
        The condition's recording artefact.
    tsa : str or Path
        Its TSA artefact (:func:`run_tsa`).
    out : str or Path
        The spectra artefact to write (``results/spectra/{condition}.nc``).

    Returns
    -------
    Path
        The spectra artefact written.
    """
    m, g = _cfg(stage_config)
    rec = RECORDING.read(recording)
    t = TSA.read(tsa)
    spr = m["samples_per_rev"]
    x, kw, _how = _filtered(m, g, rec, str(recording))
    tracked = order_track(x, **kw)
    orders_tr, amp_tr = amplitude_spectrum(tracked.signal, fs_hz=spr, window="flattop")
    order_1, amp_1 = amplitude_spectrum(t.one_rev.average, fs_hz=spr, window="rect")
    order_l, amp_l = amplitude_spectrum(t.long.average, fs_hz=spr, window="rect")
    lines = sideband_lines(
        n_teeth_sun=g.n_teeth_sun,
        n_teeth_ring=g.n_teeth_ring,
        n_harmonics=m["sideband_harmonics"],
        carrier_orders=m["sideband_orders"],
        sun_orders=m["sideband_sun_orders"],
    )
    tol = 2.0 / tracked.n_revs  # the flat-top main lobe is about +-2 bins
    keep = np.flatnonzero(lines.order < orders_tr[-1])
    sun_per_carrier = speed_ratio(g, "sun", "carrier")
    spectra = SpectraArtefact(
        condition=t.condition,
        synthetic=t.synthetic,
        units=t.units,
        order=order_1,
        amplitude=amp_1,
        order_long=order_l,
        amplitude_long=amp_l,
        order_tracked=orders_tr,
        amplitude_tracked=amp_tr,
        line_k=lines.k[keep],
        line_l=lines.l[keep],
        line_p=lines.p[keep],
        line_label=np.array(lines.labels(), dtype=object)[keep].astype(str),
        line_order=lines.order[keep],
        line_frequency_hz=lines.order[keep] * tracked.mean_speed_hz,
        line_amplitude=line_amplitudes(orders_tr, amp_tr, lines.order, tolerance=tol)[keep],
        line_resolved=lines.resolved(tol)[keep],
        line_healthy_pattern=lines.healthy_pattern(n_teeth_ring=g.n_teeth_ring, n_planets=g.n_planets)[keep],
        mesh_order=g.n_teeth_ring,
        sun_order=sun_per_carrier.numerator / sun_per_carrier.denominator,
        mean_carrier_speed_hz=tracked.mean_speed_hz,
        tracked_revolutions=tracked.n_revs,
        line_tolerance_orders=tol,
    )
    return SPECTRA.write(spectra, out, config=stage_config)


def run_cwt(stage_config: Mapping[str, Any], tsa: str | Path, out: str | Path) -> Path:
    """CWT scalogram of the one-revolution TSA with its cone of influence (thesis Figs 6.1-6.2).

    The TSA's angle grid is read as time at the nominal speed ``measured.carrier_speed_hz``; frequencies stop at
    ``measured.bandpass_high_hz`` or 0.49 of that time-equivalent sampling rate. The stored scalogram keeps about
    1024 times.

    Parameters
    ----------
    stage_config : mapping
        The config; it reads ``measured.samples_per_rev``, ``carrier_speed_hz``, ``bandpass_high_hz``,
        ``cwt_wavelet`` and ``cwt_voices_per_octave``.
    tsa : str or Path
        The condition's TSA artefact.
    out : str or Path
        The CWT artefact to write (``results/cwt/{condition}.nc``).

    Returns
    -------
    Path
        The CWT artefact, ``out``.
    """
    m, _ = _cfg(stage_config)
    t = TSA.read(tsa)
    a = t.one_rev.average
    fs_angle = float(m["samples_per_rev"] * m["carrier_speed_hz"])  # samples per second at the nominal speed
    s = cwt_scalogram(
        a,
        fs_hz=fs_angle,
        wavelet=m["cwt_wavelet"],
        voices_per_octave=m["cwt_voices_per_octave"],
        f_max_hz=min(m["bandpass_high_hz"], 0.49 * fs_angle),
    )
    step = max(1, a.size // 1024)
    cwt = CwtArtefact(
        condition=t.condition,
        synthetic=t.synthetic,
        units=t.units,
        magnitude=s.magnitude[:, ::step],
        coi_hz=s.coi_hz[::step],
        frequency_hz=s.frequency_hz,
        time_s=s.time_s[::step],
        wavelet=s.wavelet,
        time_axis=f"carrier angle / {m['carrier_speed_hz']:g} Hz nominal speed",
    )
    return CWT.write(cwt, out, config=stage_config)


def run_sidebands(
    stage_config: Mapping[str, Any], spectra: list[str | Path], out: str | Path, markdown: str | Path
) -> Path:
    """Healthy-against-faulty sideband comparison over every condition (thesis Figs 4.3-4.4, as a table).

    Parameters
    ----------
    stage_config : mapping
        The config; it reads ``measured.reference_condition`` (the condition the others are compared with).
    spectra : list of str or Path
        The spectra artefact of every condition, the reference's among them.
    out : str or Path
        The sideband table to write (``results/spectra/sidebands.nc``).
    markdown : str or Path
        The table as markdown: each condition's median line change [dB] and lines risen by 6 dB or more, then
        each faulty condition's eight lines that rose most.

    Returns
    -------
    Path
        The netCDF table's path.

    Raises
    ------
    ConfigError
        If the reference condition is not among the spectra's conditions.
    InputError
        If a condition's sideband lines differ from the reference's.
    """
    m, _ = _cfg(stage_config)
    sets = [SPECTRA.read(p) for p in spectra]
    conds = [d.condition for d in sets]
    ref = m["reference_condition"]
    if ref not in conds:
        raise ConfigError(
            f"config key 'measured.reference_condition' = {ref!r}: not among the conditions {conds}; "
            "set it to the recording the others are compared with"
        )
    base = sets[conds.index(ref)]
    for c, d in zip(conds, sets, strict=True):
        if d.line_order.size != base.line_order.size or not np.allclose(d.line_order, base.line_order):
            raise InputError(f"{spectra[conds.index(c)]}: its sideband lines differ from those of {ref!r}")
    amp = np.vstack([d.line_amplitude for d in sets])
    comparison = sideband_comparison(amp, reference=conds.index(ref), resolved=base.line_resolved)
    table = SidebandsArtefact(
        conditions=conds,
        reference_condition=ref,
        synthetic=all(d.synthetic for d in sets),
        units=base.units,
        amplitude=amp,
        change_db=comparison.change_db,
        lines_risen=comparison.lines_risen,
        median_change_db=comparison.median_change_db,
        resolved=base.line_resolved,
        healthy_pattern=base.line_healthy_pattern,
        label=base.line_label,
        order=base.line_order,
        frequency_hz=base.line_frequency_hz,
    )
    path = SIDEBANDS.write(table, out, config=stage_config)
    _write_sideband_markdown(table, markdown)
    return path


def _write_sideband_markdown(t: SidebandsArtefact, path: str | Path) -> None:
    conds, ref, units = t.conditions, t.reference_condition, t.units
    lines = [
        f"# Sidebands k·f_m + l·f_c + p·f_s against `{ref}`",
        "",
        f"Data: {'the synthetic rig (not measurements)' if t.synthetic else 'recordings'}. Amplitudes are flat-top "
        f"order-spectrum readings of the order-tracked record, in {units}; 'change' is 20 log10(amplitude / {ref}).",
        "",
        "The summary counts the lines the record resolves (no other line within two tolerances).",
        "",
        f"| condition | median line change vs {ref} (dB) | lines risen by 6 dB or more |",
        "|---|---|---|",
    ]
    n_res = int(np.sum(t.resolved))
    lines += [
        f"| {c} | {d:+.1f} | {int(k)} of {n_res} |"
        for c, d, k in zip(conds, t.median_change_db, t.lines_risen, strict=True)
    ]
    if not np.all(t.resolved):
        lines += [
            "",
            f"Lines marked * are closer than two line tolerances to another line: the record is too short to "
            f"separate them ({int(np.sum(~t.resolved))} of {t.order.size} lines).",
        ]
    for i, c in enumerate(conds):
        if c == ref:
            continue
        ch = t.change_db[i]
        top = np.argsort(np.nan_to_num(ch, nan=-np.inf))[::-1][:8]
        lines += [
            "",
            f"## {c}: the lines that rose most",
            "",
            f"| line | carrier order | frequency (Hz) | {ref} | {c} | change (dB) |",
            "|---|---|---|---|---|---|",
        ]
        for j in top:
            star = "" if t.resolved[j] else "*"
            lines.append(
                f"| {t.label[j]}{star} | {t.order[j]:.3f} | {t.frequency_hz[j]:.2f} | "
                f"{t.amplitude[conds.index(ref), j]:.3g} | {t.amplitude[i, j]:.3g} | {ch[j]:+.1f} |"
            )
    write_text_atomic(path, lines)

"""Measured-data figures: averages, order spectra (thesis Figs 4.2-4.4) and CWT scalograms (Figs 6.1-6.2)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from gearfault.figures.style import axis_label, minmax_envelope, new_figure, save, to_db, unit_text
from gearfault.io.codecs.measured import CwtArtefact, RecordingArtefact, SidebandsArtefact, SpectraArtefact, TsaArtefact

#: bins of the min/max envelope of a trace too long to draw sample by sample
_ENVELOPE_BINS = 2000


def _trace(ax, t: np.ndarray, x: np.ndarray, **kw) -> str:  # type: ignore[no-untyped-def]
    """Draw a trace, as its min/max envelope if it has more than _ENVELOPE_BINS samples; a note for the title."""
    if x.size <= _ENVELOPE_BINS:
        ax.plot(t, x, **kw)
        return ""
    tc, lo, hi = minmax_envelope(t, x, _ENVELOPE_BINS)
    ax.fill_between(tc, lo, hi, lw=0)
    return f"; min/max in {_ENVELOPE_BINS} bins"


def condition_figure(
    tsa: TsaArtefact, spectra: SpectraArtefact, cwt: CwtArtefact, path: str | Path, *, dpi: int = 120
) -> Path:
    """TSA over one and over the hunting period, the order spectrum around the mesh, and the scalogram.

    Six panels: the carrier TSA over one revolution and over the long (hunting-period) average, the order
    spectrum of the one-revolution TSA up to 3.5 times the mesh order Z_r in dB re 1 unit (Figs 4.3-4.4), the CWT
    magnitude with its colour bar and cone of influence (Figs 6.1-6.2), and McFadden's planet residuals (offset
    one below the other) and sun residual. A trace longer than 2000 samples is drawn as its minimum and maximum
    in each of 2000 bins.

    Parameters
    ----------
    tsa : TsaArtefact
        The condition's averages (``results/tsa/{condition}.nc``; values in its ``units``, e.g. m s-2).
    spectra : SpectraArtefact
        Its order spectra (``results/spectra/{condition}.nc``; abscissae in carrier orders).
    cwt : CwtArtefact
        Its scalogram (``results/cwt/{condition}.nc``; frequencies in Hz, times in s).
    path, dpi
        Destination and resolution; :func:`~gearfault.figures.style.save` writes it.

    Returns
    -------
    Path
        Path of the six-panel figure.
    """
    cond = tsa.condition.replace("_", " ")
    label = "synthetic rig" if tsa.synthetic else "recording"
    acc = axis_label("Acceleration", tsa.units)
    fig, axes = new_figure(3, 2, figsize=(12, 11))
    ax = axes[0, 0]
    ax.plot(tsa.one_rev.angle_rev * 360, tsa.one_rev.average, lw=0.5)
    ax.set(
        xlabel="Carrier angle [deg]",
        ylabel=acc,
        title=f"TSA over one carrier revolution ({tsa.one_rev.n_averages} averages)",
    )
    ax = axes[0, 1]
    drawn = _trace(ax, tsa.long.angle_rev, tsa.long.average, lw=0.3)
    ax.set(
        xlabel="Carrier angle [rev]",
        ylabel=acc,
        title=f"TSA over {tsa.long.revs_per_average} revolutions (hunting period){drawn}",
    )
    ax = axes[1, 0]
    zr = spectra.mesh_order
    o = spectra.order
    band = o <= 3.5 * zr
    ax.plot(o[band], to_db(spectra.amplitude[band]), lw=0.7, label="order spectrum")
    for k in (1, 2, 3):
        ax.axvline(k * zr, color="0.75", lw=0.8, zorder=0, label="mesh harmonics k Z_r" if k == 1 else None)
    ax.legend(fontsize=7, loc="upper right")
    ax.set(
        xlabel="Carrier order [-]",
        ylabel=f"Amplitude [dB re 1 {unit_text(spectra.units)}]",
        title="Order spectrum of the one-revolution TSA (Figs 4.3-4.4)",
    )
    ax = axes[1, 1]
    t, f = cwt.time_s, cwt.frequency_hz
    mesh = ax.pcolormesh(t * 1e3, f, cwt.magnitude, shading="auto", cmap="viridis")
    fig.colorbar(mesh, ax=ax, label=axis_label("|CWT| magnitude", cwt.units))
    ax.plot(t * 1e3, np.clip(cwt.coi_hz, f.min(), f.max()), "w--", lw=1, label="cone of influence")
    ax.legend(fontsize=7, loc="lower right")
    ax.set(
        yscale="log",
        ylim=(max(f.min(), 50), f.max()),
        xlabel="Time in the averaged revolution [ms]",
        ylabel="Frequency [Hz]",
        title=f"|CWT| scalogram, {cwt.wavelet} wavelet (Figs 6.1-6.2)",
    )
    ax = axes[2, 0]
    pa = tsa.planet_residual
    step = 2.2 * max(float(np.max(np.abs(pa))), 1e-30)
    for n in range(pa.shape[0]):
        ax.plot(tsa.planet_angle_rev * 360, pa[n] - n * step, lw=0.5, label=f"planet {n}")
    ax.legend(fontsize=7, loc="upper right")
    ax.set(
        xlabel="Planet angle relative to the carrier [deg]",
        ylabel=f"Residual, planet n drawn n·{step:.2g} lower [{unit_text(tsa.units)}]",
        title="McFadden planet residuals, mesh orders removed",
    )
    ax = axes[2, 1]
    ax.plot(tsa.sun_angle_rev * 360, tsa.sun_residual, lw=0.5)
    ax.set(
        xlabel="Sun angle relative to the carrier [deg]",
        ylabel=axis_label("Residual", tsa.units),
        title="McFadden sun residual (all planets' windows recombined)",
    )
    return save(fig, path, dpi=dpi, title=f"{cond} ({label})", title_size=11)


def spectra_comparison_figure(
    sidebands: SidebandsArtefact, spectra: list[SpectraArtefact], path: str | Path, *, dpi: int = 120, n_labels: int = 4
) -> Path:
    """Each condition's order spectrum around the first mesh harmonic against the reference (Figs 4.3-4.4).

    The reference condition is drawn thin, black and half transparent over each faulty one; the lines
    k f_m + l f_c + p f_s that rose most are marked and labelled. One panel per condition of ``sidebands`` (shared
    axes), over +-15 carrier orders around the mesh order Z_r, from the flat-top spectrum of the order-tracked
    record, in dB re 1 unit.

    Parameters
    ----------
    sidebands : SidebandsArtefact
        The sideband table (``results/spectra/sidebands.nc``): its conditions, reference, lines and their
        changes against the reference [dB].
    spectra : list of SpectraArtefact
        The spectra artefact of every condition of ``sidebands`` (matched by condition, in any order).
    path, dpi
        Where and at what resolution to save, as for :func:`~gearfault.figures.style.save` (default 120 dpi).
    n_labels : int
        How many of the lines that rose most within +-15 orders of Z_r are labelled in each faulty panel
        (default 4).

    Returns
    -------
    Path
        The figure's file, ``path``.

    Raises
    ------
    KeyError
        If ``spectra`` lacks a condition of ``sidebands`` (the reference included).
    """
    ref = sidebands.reference_condition
    by_cond = {d.condition: d for d in spectra}
    base = by_cond[ref]
    zr = base.mesh_order
    conds = sidebands.conditions
    fig, axes = new_figure(len(conds), 1, figsize=(11, 2.4 * len(conds)), sharex=True, sharey=True)
    axes = np.atleast_1d(axes)

    def band(s: SpectraArtefact) -> tuple[np.ndarray, np.ndarray]:
        o = s.order_tracked
        sel = (o > zr - 15) & (o < zr + 15)
        return o[sel], to_db(s.amplitude_tracked[sel])

    ob, ab = band(base)
    lines_o = sidebands.order
    near = np.abs(lines_o - zr) < 15
    for ax, c in zip(axes, conds, strict=True):
        o, a = band(by_cond[c])
        ax.plot(o, a, lw=0.8, color="C0" if c == ref else "C3", label=c.replace("_", " "))
        if c != ref:
            # the reference over the faulty condition, thin and half transparent: both stay visible
            ax.plot(ob, ab, color="k", lw=0.5, alpha=0.55, label=f"{ref.replace('_', ' ')} (reference)")
            row = sidebands.row(c)
            ch = np.where(near, np.nan_to_num(sidebands.change_db[row], nan=-np.inf), -np.inf)
            amp = to_db(sidebands.amplitude[row])
            marked = False
            for j in np.argsort(ch)[::-1][:n_labels]:
                if not np.isfinite(ch[j]):
                    continue
                ax.plot(lines_o[j], amp[j], "v", color="k", ms=4, label=None if marked else "lines that rose most")
                marked = True
                ax.annotate(
                    f"{sidebands.label[j]} ({ch[j]:+.0f} dB)",
                    (lines_o[j], amp[j]),
                    textcoords="offset points",
                    xytext=(0, 6),
                    ha="center",
                    fontsize=7,
                )
        ax.set(ylabel=f"Amplitude\n[dB re 1 {unit_text(base.units)}]", title=c.replace("_", " "))
        ax.legend(fontsize=7, loc="upper right")
    axes[-1].set(xlabel=f"Carrier order [-] (first mesh harmonic at Z_r = {zr})")
    synthetic = "synthetic rig" if sidebands.synthetic else "recordings"
    return save(
        fig,
        path,
        dpi=dpi,
        title=f"Sidebands k fm + l fc + p fs against {ref.replace('_', ' ')} ({synthetic}): flat-top spectra of the "
        "order-tracked records",
        title_size=11,
    )


def recording_figure(rec: RecordingArtefact, path: str | Path, *, dpi: int = 120) -> Path:
    """The raw recording (thesis Fig 4.2): waveform with the tacho, the speed from the pulses, and its spectrum.

    Three panels: the first 0.5 s with the tacho pulses (if the speed reference has pulses; drawn as its minimum
    and maximum in each of 2000 bins when longer), the input-shaft speed from the pulse intervals (or the nominal
    carrier speed without a tacho), and the Hann amplitude spectrum from 5 Hz to 12 kHz (or fs/2) in dB re 1 unit.

    Parameters
    ----------
    rec : RecordingArtefact
        One condition's recording artefact (``results/rig/{condition}.nc``): the synthetic rig's record or a
        read recording.
    path, dpi
        Image path (png, svg or pdf) and dpi for :func:`~gearfault.figures.style.save`.

    Returns
    -------
    Path
        Where the recording figure went.
    """
    from gearfault.signals import amplitude_spectrum

    cond = rec.condition.replace("_", " ")
    label = "synthetic rig" if rec.synthetic else rec.source_file
    fs = rec.fs_hz
    x = rec.signal
    t = rec.time_s
    speed = rec.speed
    fig, axes = new_figure(3, 1, figsize=(11, 9))
    ax = axes[0]
    n = min(x.size, int(0.5 * fs))
    tc, lo, hi = minmax_envelope(t[:n], x[:n], _ENVELOPE_BINS)
    ax.fill_between(tc, lo, hi, lw=0, label="acceleration" + (", min/max per bin" if n > _ENVELOPE_BINS else ""))
    ax.set(
        xlabel="Time [s]",
        ylabel=axis_label("Acceleration", rec.units),
        title="First 0.5 s (Fig 4.2)" + (f", min/max in {_ENVELOPE_BINS} bins" if n > _ENVELOPE_BINS else ""),
    )
    if speed.kind == "pulses":
        for pt in speed.pulse_times_s[speed.pulse_times_s < t[n - 1]]:
            ax.axvline(pt, color="C3", lw=0.6, alpha=0.6)
        ax.plot([], [], color="C3", lw=0.6, label="tacho pulses (input shaft)")
    ax.legend(fontsize=7, loc="upper right")
    ax = axes[1]
    if speed.kind == "pulses" and speed.pulse_times_s.size > 2:
        p = speed.pulse_times_s
        ax.plot(0.5 * (p[1:] + p[:-1]), 1.0 / (speed.pulses_per_rev * np.diff(p)), ".-", ms=3, lw=0.6)
        ax.set(ylabel="Input-shaft speed [Hz]", title="Speed from the tacho pulses")
    else:
        ax.axhline(speed.mean_speed_hz(), lw=1)
        ax.set(ylabel="Carrier speed [Hz]", title="Nominal speed (no tacho)")
    ax.set(xlabel="Time [s]")
    ax = axes[2]
    f, a = amplitude_spectrum(x, fs_hz=fs, window="hann")
    band = (f > 5) & (f < min(12000.0, fs / 2))
    ax.plot(f[band], to_db(a[band]), lw=0.4)
    ax.set(
        xlabel="Frequency [Hz]",
        ylabel=f"Amplitude [dB re 1 {unit_text(rec.units)}]",
        title="Amplitude spectrum (Hann window)",
    )
    return save(fig, path, dpi=dpi, title=f"{cond} ({label})", title_size=11)

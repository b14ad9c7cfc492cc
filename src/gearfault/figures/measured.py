"""Measured-data figures: averages, order spectra (thesis Figs 4.2-4.4) and CWT scalograms (Figs 6.1-6.2)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from gearfault.figures.style import new_figure, save
from gearfault.io.codecs.measured import CwtArtefact, RecordingArtefact, SidebandsArtefact, SpectraArtefact, TsaArtefact


def condition_figure(
    tsa: TsaArtefact, spectra: SpectraArtefact, cwt: CwtArtefact, path: str | Path, *, dpi: int = 120
) -> Path:
    """TSA over one and over the hunting period, the order spectrum around the mesh, and the scalogram.

    Six panels: the carrier TSA over one revolution and over the long (hunting-period) average, the order
    spectrum of the one-revolution TSA up to 3.5 times the mesh order Z_r (Figs 4.3-4.4), the CWT magnitude with its cone of
    influence (Figs 6.1-6.2), and McFadden's planet residuals and sun residual.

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
    fig, axes = new_figure(3, 2, figsize=(12, 11))
    ax = axes[0, 0]
    ax.plot(tsa.one_rev.angle_rev * 360, tsa.one_rev.average, lw=0.5)
    ax.set(
        xlabel="carrier angle (deg)",
        ylabel=tsa.units,
        title=f"TSA over one carrier revolution ({tsa.one_rev.n_averages} averages)",
    )
    ax = axes[0, 1]
    ax.plot(tsa.long.angle_rev, tsa.long.average, lw=0.3)
    ax.set(
        xlabel="carrier revolutions",
        ylabel=tsa.units,
        title=f"TSA over {tsa.long.revs_per_average} revolutions (hunting period)",
    )
    ax = axes[1, 0]
    zr = spectra.mesh_order
    o = spectra.order
    band = o <= 3.5 * zr
    ax.plot(o[band], spectra.amplitude[band], lw=0.7)
    for k in (1, 2, 3):
        ax.axvline(k * zr, color="0.8", lw=0.8, zorder=0)
    ax.set(
        xlabel="carrier order (grey: mesh harmonics k Z_r)",
        ylabel=spectra.units,
        title="Order spectrum of the one-revolution TSA (Figs 4.3-4.4)",
    )
    ax = axes[1, 1]
    t, f = cwt.time_s, cwt.frequency_hz
    ax.pcolormesh(t, f, cwt.magnitude, shading="auto", cmap="viridis")
    ax.plot(t, np.clip(cwt.coi_hz, f.min(), f.max()), "w--", lw=1)
    ax.set(
        yscale="log",
        ylim=(max(f.min(), 50), f.max()),
        xlabel="time in the averaged revolution (s)",
        ylabel="frequency (Hz)",
        title=f"|CWT| ({cwt.wavelet} wavelet); dashed: cone of influence (Figs 6.1-6.2)",
    )
    ax = axes[2, 0]
    pa = tsa.planet_residual
    step = 2.2 * max(float(np.max(np.abs(pa))), 1e-30)
    for n in range(pa.shape[0]):
        ax.plot(tsa.planet_angle_rev * 360, pa[n] - n * step, lw=0.5, label=f"planet {n}")
    ax.set_yticks([-n * step for n in range(pa.shape[0])], [f"planet {n}" for n in range(pa.shape[0])])
    ax.set(
        xlabel="planet angle relative to the carrier (deg)",
        title=f"McFadden planet residuals, mesh orders removed (scale {step / 2.2:.2g} {tsa.units})",
    )
    ax = axes[2, 1]
    ax.plot(tsa.sun_angle_rev * 360, tsa.sun_residual, lw=0.5)
    ax.set(
        xlabel="sun angle relative to the carrier (deg)",
        ylabel=tsa.units,
        title="McFadden sun residual (all planets' windows recombined)",
    )
    return save(fig, path, dpi=dpi, title=f"{cond} ({label})", title_size=11)


def spectra_comparison_figure(
    sidebands: SidebandsArtefact, spectra: list[SpectraArtefact], path: str | Path, *, dpi: int = 120, n_labels: int = 4
) -> Path:
    """Each condition's order spectrum around the first mesh harmonic against the reference (Figs 4.3-4.4).

    The reference condition is drawn in grey under each faulty one; the lines k f_m + l f_c + p f_s that rose
    most are marked and labelled. One panel per condition of ``sidebands``, over +-15 carrier orders around the
    mesh order Z_r, from the flat-top spectrum of the order-tracked record.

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
        return o[sel], s.amplitude_tracked[sel]

    ob, ab = band(base)
    lines_o = sidebands.order
    near = np.abs(lines_o - zr) < 15
    for ax, c in zip(axes, conds, strict=True):
        o, a = band(by_cond[c])
        if c != ref:
            ax.plot(ob, ab, color="0.7", lw=0.8, label=ref)
        ax.plot(o, a, lw=0.8, color="C0" if c == ref else "C3", label=c)
        if c != ref:
            row = sidebands.row(c)
            ch = np.where(near, np.nan_to_num(sidebands.change_db[row], nan=-np.inf), -np.inf)
            amp = sidebands.amplitude[row]
            for j in np.argsort(ch)[::-1][:n_labels]:
                if not np.isfinite(ch[j]):
                    continue
                ax.plot(lines_o[j], amp[j], "v", color="k", ms=4)
                ax.annotate(
                    f"{sidebands.label[j]} ({ch[j]:+.0f} dB)",
                    (lines_o[j], amp[j]),
                    textcoords="offset points",
                    xytext=(0, 6),
                    ha="center",
                    fontsize=7,
                )
        ax.set(yscale="log", ylabel=base.units, title=c.replace("_", " "))
        ax.legend(fontsize=7, loc="upper right")
    axes[-1].set(
        xlabel=f"carrier order (first mesh harmonic at Z_r = {zr}); flat-top spectrum of the order-tracked record"
    )
    synthetic = "synthetic rig" if sidebands.synthetic else "recordings"
    return save(fig, path, dpi=dpi, title=f"Sidebands k fm + l fc + p fs against {ref} ({synthetic})", title_size=11)


def recording_figure(rec: RecordingArtefact, path: str | Path, *, dpi: int = 120) -> Path:
    """The raw recording (thesis Fig 4.2): waveform with the tacho, the speed from the pulses, and its spectrum.

    Three panels: the first 0.5 s with the tacho pulses (if the speed reference has pulses), the input-shaft speed
    from the pulse intervals (or the nominal carrier speed without a tacho), and the Hann amplitude spectrum from
    5 Hz to 12 kHz (or fs/2).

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
    ax.plot(t[:n], x[:n], lw=0.4, label="acceleration")
    ax.set(xlabel="time (s)", ylabel=rec.units, title="First 0.5 s (Fig 4.2)")
    if speed.kind == "pulses":
        for pt in speed.pulse_times_s[speed.pulse_times_s < t[n - 1]]:
            ax.axvline(pt, color="C3", lw=0.6, alpha=0.6)
        ax.plot([], [], color="C3", lw=0.6, label="tacho pulses (input shaft)")
    ax.legend(fontsize=7, loc="upper right")
    ax = axes[1]
    if speed.kind == "pulses" and speed.pulse_times_s.size > 2:
        p = speed.pulse_times_s
        ax.plot(0.5 * (p[1:] + p[:-1]), 1.0 / (speed.pulses_per_rev * np.diff(p)), ".-", ms=3, lw=0.6)
        ax.set(ylabel="input-shaft speed (Hz)", title="Speed from the tacho pulses")
    else:
        ax.axhline(speed.mean_speed_hz(), lw=1)
        ax.set(ylabel="carrier speed (Hz)", title="Nominal speed (no tacho)")
    ax.set(xlabel="time (s)")
    ax = axes[2]
    f, a = amplitude_spectrum(x, fs_hz=fs, window="hann")
    band = (f > 5) & (f < min(12000.0, fs / 2))
    ax.semilogy(f[band], a[band], lw=0.4)
    ax.set(xlabel="frequency (Hz)", ylabel=rec.units, title="Amplitude spectrum (Hann)")
    return save(fig, path, dpi=dpi, title=f"{cond} ({label})", title_size=11)

"""Spur-pair figures: mesh stiffness (thesis Figs 3.15-3.17, 3.23) and responses (Figs 3.24-3.38)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from gearfault.figures.style import axis_label, new_figure, save, to_db, unit_text
from gearfault.io.codecs.dynamics import SPUR_RESPONSES, SpurCaseArtefact, SpurStiffnessArtefact


def stiffness_figure(st: SpurStiffnessArtefact, path: str | Path, *, dpi: int = 120) -> Path:
    """Mesh stiffness against pinion angle for each profile shift, the cracked tooth, and stiffness vs depth.

    Four panels: the stiffness of each profile shift over 2.5 mesh periods with the 15-harmonic Fourier form
    (Figs 3.15-3.17), the stiffness with a cracked pinion tooth for a few crack depths (Fig 3.23), the
    cracked-to-healthy stiffness ratios against crack depth, and the Fourier amplitudes of the mesh stiffness.

    Parameters
    ----------
    st : SpurStiffnessArtefact
        The mesh-stiffness artefact (``results/spur/mesh_stiffness.nc``; stiffnesses in N/m, angles in rad).
    path, dpi
        The image file (its suffix picks png, svg or pdf) and its raster resolution, as for
        :func:`~gearfault.figures.style.save`.

    Returns
    -------
    Path
        The mesh-stiffness figure, written to ``path``.
    """
    period = st.mesh_period_rad
    ang = st.angle_rad
    two = ang < 2.5 * period
    shifts = st.profile_shift
    fig, axes = new_figure(2, 2, figsize=(11, 7.5))
    ax = axes[0, 0]
    for i, x in enumerate(shifts):
        ax.plot(
            ang[two] / period,
            st.stiffness_vs_shift[i][two] / 1e8,
            label=f"X = {x:+.2f} (CR {float(st.contact_ratio[i]):.3f})",
        )
    ax.plot(ang[two] / period, st.stiffness_fourier15[two] / 1e8, "k:", lw=1, label="X = 0, 15 harmonics")
    ax.set(
        xlabel="Pinion angle [mesh periods]",
        ylabel="Mesh stiffness [10⁸ N/m]",
        title="Mesh stiffness and profile shift (thesis Figs 3.15-3.17)",
    )
    ax.legend(fontsize=7)
    ax = axes[0, 1]
    depths = st.crack_depth_ratio
    cracked_window = ang < 2.2 * period
    for i in range(0, len(depths), max(1, len(depths) // 4)):
        ax.plot(
            ang[cracked_window] / period,
            st.stiffness_vs_crack[i][cracked_window] / 1e8,
            label=f"a/h = {depths[i]:.2f}",
        )
    ax.set(
        xlabel="Pinion angle, cracked tooth entering at 0 [mesh periods]",
        ylabel="Mesh stiffness [10⁸ N/m]",
        title="Cracked pinion tooth (thesis Fig 3.23)",
    )
    ax.legend(fontsize=7)
    ax = axes[1, 0]
    ax.plot(depths, st.single_contact_ratio, "o-", label="single-contact zone (mean)")
    ax.plot(depths, st.double_contact_ratio, "s-", label="double-contact zone (mean)")
    ax.plot(depths, st.min_stiffness_ratio, "^-", label="minimum")
    ax.set(
        xlabel="Crack depth ratio a/h [-]",
        ylabel="Cracked / healthy stiffness [-]",
        title="Stiffness against crack depth (Chondros spring, eq 3.48 corrected)",
    )
    ax.legend(fontsize=7)
    ax = axes[1, 1]
    h = np.arange(1, st.fourier_cos.size + 1)
    ax.bar(h, np.hypot(st.fourier_cos, st.fourier_sin) / 1e6)
    ax.set(
        xlabel="Harmonic of the mesh frequency [-]",
        ylabel="Amplitude [10⁶ N/m]",
        title="Fourier series of the mesh stiffness k_m (X = 0)",
    )
    return save(fig, path, dpi=dpi)


def response_figure(c: SpurCaseArtefact, path: str | Path, *, dpi: int = 120) -> Path:
    """Pitch-point and bearing accelerations, tooth load and spectrum of one case (Figs 3.24-3.38).

    The time panels cover the first 20 mesh periods of the analysis window (one revolution of the 20-tooth
    pinion); the spectrum is the pinion bearing acceleration's below 6 kHz, with the mesh harmonics marked.

    Parameters
    ----------
    c : SpurCaseArtefact
        One case artefact (``results/spur/{case}.nc``: healthy, pitted or cracked pinion).
    path, dpi
        As for :func:`~gearfault.figures.style.save`.

    Returns
    -------
    Path
        ``path``.
    """
    case = c.case
    t = c.time_s
    fm = c.mesh_frequency_hz
    rev = t < t[0] + 20 / fm  # one pinion revolution (20 mesh periods)
    fig, axes = new_figure(3, 2, figsize=(12, 9))
    panels = [
        ("pinion_pitch_acceleration", "pinion pitch-point tangential acceleration (Figs 3.25/3.36)"),
        ("gear_pitch_acceleration", "gear pitch-point tangential acceleration (Figs 3.24/3.37)"),
        ("pinion_bearing_acceleration", "pinion bearing acceleration (Figs 3.27/3.30/3.32/3.34)"),
        ("gear_bearing_acceleration", "gear bearing acceleration (Figs 3.26/3.35)"),
        ("mesh_force", "dynamic tooth load (Fig 3.33)"),
    ]
    for ax, (name, title) in zip(axes.ravel(), panels, strict=False):
        ax.plot((t[rev] - t[0]) * 1e3, c.responses[name][rev], lw=0.7)
        unit, words = SPUR_RESPONSES[name]
        ax.set(xlabel="Time [ms]", ylabel=axis_label(words[0].upper() + words[1:], unit), title=title)
    ax = axes[2, 1]
    f = c.frequency_hz
    band = f < 6000
    unit = SPUR_RESPONSES["pinion_bearing_acceleration"][0]
    ax.plot(f[band], to_db(c.spectra["pinion_bearing_acceleration"][band]), lw=0.7, label="amplitude spectrum")
    for k in range(1, 18):
        ax.axvline(k * fm, color="0.85", lw=0.6, zorder=0, label="mesh harmonics" if k == 1 else None)
    ax.legend(fontsize=7, loc="upper right")
    ax.set(
        xlabel="Frequency [Hz]",
        ylabel=f"Amplitude [dB re 1 {unit_text(unit)}]",
        title="FFT of the pinion bearing acceleration (Fig 3.38)",
    )
    return save(fig, path, dpi=dpi, title=f"6-DOF spur pair, {case} pinion, one pinion revolution", title_size=11)


def comparison_figure(cases: list[SpurCaseArtefact], path: str | Path, *, dpi: int = 120) -> Path:
    """Pinion bearing acceleration of every case over one pinion revolution, and their spectra, case by case.

    One row per case (shared axes): its acceleration over its first 20 mesh periods (the 20-tooth pinion's
    revolution), and its amplitude spectrum below 6 kHz in dB re 1 m/s^2. In a faulty case's panels the healthy
    case is drawn thin, black and half transparent over it, so neither hides the other.

    Parameters
    ----------
    cases : list of SpurCaseArtefact
        The case artefacts, one row each, labelled by their case.
    path, dpi
        Output file and dots per inch, see :func:`~gearfault.figures.style.save`.

    Returns
    -------
    Path
        Where the comparison was saved.
    """
    name = "pinion_bearing_acceleration"
    unit = SPUR_RESPONSES[name][0]
    healthy = next((c for c in cases if c.case == "healthy"), None)
    fig, axes = new_figure(
        len(cases), 2, figsize=(12, 2.3 * len(cases) + 0.8), sharex="col", sharey="col", squeeze=False
    )

    def traces(c: SpurCaseArtefact) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        t = c.time_s
        rev = t < t[0] + 20 / c.mesh_frequency_hz
        f = c.frequency_hz
        band = f < 6000
        return (t[rev] - t[0]) * 1e3, c.responses[name][rev], f[band], to_db(c.spectra[name][band])

    for row, c in zip(axes, cases, strict=True):
        ref = healthy if healthy is not None and c is not healthy else None
        t, x, f, a = traces(c)
        colour = "C0" if ref is None else "C3"
        row[0].plot(t, x, lw=0.8, color=colour, label=c.case)
        row[1].plot(f, a, lw=0.6, color=colour, label=c.case)
        if ref is not None:
            tr, xr, fr, ar = traces(ref)
            row[0].plot(tr, xr, lw=0.5, color="k", alpha=0.55, label="healthy")
            row[1].plot(fr, ar, lw=0.4, color="k", alpha=0.55, label="healthy")
        row[0].set(ylabel=axis_label("Acceleration", unit), title=f"{c.case}: pinion bearing acceleration")
        row[1].set(ylabel=f"Amplitude [dB re 1 {unit_text(unit)}]", title=f"{c.case}: amplitude spectrum")
        for ax in row:
            ax.legend(fontsize=7, loc="upper right")
    axes[-1][0].set_xlabel("Time, one pinion revolution [ms]")
    axes[-1][1].set_xlabel("Frequency [Hz]")
    return save(fig, path, dpi=dpi, title="6-DOF spur pair: pinion bearing acceleration, case by case", title_size=11)

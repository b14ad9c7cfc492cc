"""Spur-pair figures: mesh stiffness (thesis Figs 3.15-3.17, 3.23) and responses (Figs 3.24-3.38)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from gearfault.figures.style import new_figure, save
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
        xlabel="pinion angle (mesh periods)",
        ylabel="mesh stiffness (1e8 N/m)",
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
        xlabel="pinion angle (mesh periods); cracked tooth enters at 0",
        ylabel="mesh stiffness (1e8 N/m)",
        title="Cracked pinion tooth (thesis Fig 3.23)",
    )
    ax.legend(fontsize=7)
    ax = axes[1, 0]
    ax.plot(depths, st.single_contact_ratio, "o-", label="single-contact zone (mean)")
    ax.plot(depths, st.double_contact_ratio, "s-", label="double-contact zone (mean)")
    ax.plot(depths, st.min_stiffness_ratio, "^-", label="minimum")
    ax.set(
        xlabel="crack depth ratio a/h",
        ylabel="cracked / healthy stiffness",
        title="Stiffness against crack depth (Chondros spring, eq 3.48 corrected)",
    )
    ax.legend(fontsize=7)
    ax = axes[1, 1]
    h = np.arange(1, st.fourier_cos.size + 1)
    ax.bar(h, np.hypot(st.fourier_cos, st.fourier_sin) / 1e6)
    ax.set(xlabel="harmonic of the mesh frequency", ylabel="amplitude (1e6 N/m)", title="Fourier series of k_m (X = 0)")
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
        ax.set(xlabel="time (ms)", ylabel=SPUR_RESPONSES[name][0], title=title)
    ax = axes[2, 1]
    f = c.frequency_hz
    band = f < 6000
    ax.plot(f[band], c.spectra["pinion_bearing_acceleration"][band], lw=0.7)
    for k in range(1, 18):
        ax.axvline(k * fm, color="0.85", lw=0.6, zorder=0)
    ax.set(
        xlabel="frequency (Hz); grey lines: mesh harmonics",
        ylabel="m s-2",
        title="FFT of the pinion bearing acceleration (Fig 3.38)",
    )
    return save(fig, path, dpi=dpi, title=f"6-DOF spur pair, {case} pinion, one pinion revolution", title_size=11)


def comparison_figure(cases: list[SpurCaseArtefact], path: str | Path, *, dpi: int = 120) -> Path:
    """Pinion bearing acceleration of every case over one pinion revolution, and their spectra.

    Each case is drawn over its first 20 mesh periods (the 20-tooth pinion's revolution), and its amplitude
    spectrum below 6 kHz on a log scale.

    Parameters
    ----------
    cases : list of SpurCaseArtefact
        The case artefacts to overlay, each labelled by its case.
    path, dpi
        Output file and dots per inch, see :func:`~gearfault.figures.style.save`.

    Returns
    -------
    Path
        Where the comparison was saved.
    """
    fig, axes = new_figure(2, 1, figsize=(11, 7))
    for c in cases:
        t = c.time_s
        rev = t < t[0] + 20 / c.mesh_frequency_hz
        axes[0].plot((t[rev] - t[0]) * 1e3, c.responses["pinion_bearing_acceleration"][rev], lw=0.7, label=c.case)
        f = c.frequency_hz
        band = f < 6000
        axes[1].semilogy(f[band], c.spectra["pinion_bearing_acceleration"][band] + 1e-6, lw=0.7, label=c.case)
    axes[0].set(xlabel="time (ms)", ylabel="m s-2", title="Pinion bearing acceleration, healthy vs faulty")
    axes[1].set(xlabel="frequency (Hz)", ylabel="m s-2", title="Amplitude spectra")
    axes[0].legend()
    return save(fig, path, dpi=dpi)

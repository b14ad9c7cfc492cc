"""Planetary figures (thesis Figs 3.43-3.72), from the case artefacts and the validation artefact."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from gearfault.figures.style import axis_label, minmax_envelope, new_figure, save, to_db, unit_text
from gearfault.io.codecs.dynamics import PlanetaryCaseArtefact, PlanetaryValidationArtefact

# The degrees of freedom of the case figure, in words.
_DOF_WORDS = {
    "sun.theta": "Sun angular acceleration",
    "carrier.theta": "Carrier angular acceleration",
    "planet1.theta": "Planet 1 angular acceleration",
    "sun.x": "Sun x acceleration",
    "planet1.xi": "Planet 1 ξ acceleration",
}
#: mesh periods shown in the case figure's zoom
_ZOOM_MESH_PERIODS = 5
#: bins of the min/max envelope of a long trace
_ENVELOPE_BINS = 2000
#: bins of the peak-level envelope of the comparison's whole-band spectra
_SPECTRUM_BINS = 800
#: the healthy reference drawn over a faulty case (thin, dark, half transparent, so that both show)
_REF_STYLE = {"color": "k", "lw": 0.5, "alpha": 0.55, "label": "healthy, same model"}


def _db_label(units: str) -> str:
    return f"Amplitude [dB re 1 {unit_text(units)}]"


def stiffness_figure(c: PlanetaryCaseArtefact, path: str | Path, *, dpi: int = 120) -> Path:
    """Sun-planet and ring-planet mesh stiffness of every planet over a few mesh periods (Figs 3.43-3.44).

    The window is 8 mesh periods centred on the lowest sun-planet stiffness (the cracked tooth, in a faulty case).

    Parameters
    ----------
    c : PlanetaryCaseArtefact
        One case of either model; its ``mesh_stiffness_n_m`` [N/m] is drawn.
    path, dpi
        Target image and resolution [1/inch], handed to :func:`~gearfault.figures.style.save`.

    Returns
    -------
    Path
        The path of the stiffness figure.
    """
    t = c.time_s
    tau = (t - t[0]) * c.mesh_frequency_hz
    fig, axes = new_figure(2, 1, figsize=(11, 6.5), sharex=True)
    k = c.mesh_stiffness_n_m
    sun = [i for i, m in enumerate(c.mesh) if str(m).startswith("sun")]
    ring = [i for i, m in enumerate(c.mesh) if str(m).startswith("ring")]
    # the window with the lowest sun-mesh stiffness (the cracked tooth), +- 4 mesh periods
    i0 = int(np.argmin(k[sun].min(axis=0)))
    sel = (tau > tau[i0] - 4) & (tau < tau[i0] + 4)
    for i in sun:
        axes[0].plot(tau[sel], k[i][sel] / 1e8, label=str(c.mesh[i]))
    for i in ring:
        axes[1].plot(tau[sel], k[i][sel] / 1e8, label=str(c.mesh[i]))
    axes[0].set(
        ylabel="Mesh stiffness [10⁸ N/m]",
        title=f"Sun-planet mesh stiffness with mesh phasing, {c.case.replace('_', ' ')} (thesis Figs 3.43-3.44)",
    )
    axes[1].set(xlabel="Time [mesh periods]", ylabel="Mesh stiffness [10⁸ N/m]", title="Ring-planet mesh stiffness")
    for ax in axes:
        ax.legend(fontsize=7, ncol=3)
    return save(fig, path, dpi=dpi)


def case_figure(c: PlanetaryCaseArtefact, path: str | Path, *, dpi: int = 120) -> Path:
    """Sun, carrier and planet accelerations and spectra of one case (Figs 3.45-3.54, 3.63-3.72).

    One row per DOF: the angular accelerations of the sun, the carrier and planet 1, and for the 15-DOF model also
    the sun's x and planet 1's xi translations. Each row has three panels: the whole record as its minimum,
    maximum in each of 2000 time bins (a line plot of every sample would be a solid block) with the RMS of
    each mesh period, the last five
    mesh periods sample by sample, and the amplitude spectrum in dB re 1 unit up to 25 mesh harmonics.

    Parameters
    ----------
    c : PlanetaryCaseArtefact
        The case to draw (accelerations in rad/s^2 or m/s^2, as its ``dof_units`` say).
    path, dpi
        Saved as by :func:`~gearfault.figures.style.save` (``dpi`` 120 by default).

    Returns
    -------
    Path
        ``path``, the case figure.
    """
    t = c.time_s - c.time_s[0]
    fm = c.mesh_frequency_hz
    dofs = ["sun.theta", "carrier.theta", "planet1.theta"]
    if "sun.x" in list(c.dof):
        dofs += ["sun.x", "planet1.xi"]
    fig, axes = new_figure(len(dofs), 3, figsize=(15, 2.5 * len(dofs)), width_ratios=(2, 1, 2), squeeze=False)
    zoom = t >= t[-1] - _ZOOM_MESH_PERIODS / fm
    f = c.frequency_hz
    band = f < 25 * fm
    for row, dof in zip(axes, dofs, strict=True):
        i = c.dof_index(dof)
        unit = str(c.dof_units[i])
        words = _DOF_WORDS.get(dof, f"{dof} acceleration")
        x = c.acceleration[i]
        tc, lo, hi = minmax_envelope(t, x, _ENVELOPE_BINS)
        row[0].fill_between(tc, lo, hi, color="C0", alpha=0.45, lw=0, label="min/max per time bin")
        n_per = max(1, int(round(x.size / (t[-1] * fm))))  # samples per mesh period
        edges = np.arange(0, x.size, n_per)
        rms = np.sqrt(np.add.reduceat(x * x, edges) / np.diff(np.append(edges, x.size)))
        tr = np.add.reduceat(t, edges) / np.diff(np.append(edges, x.size))
        row[0].plot(tr, rms, color="k", lw=0.8, label="RMS per mesh period")
        row[0].axvspan(t[zoom][0], t[-1], color="C1", alpha=0.25, lw=0, label="zoomed window")
        row[0].set(
            xlabel="Time [s]",
            ylabel=axis_label("Acceleration", unit),
            title=f"{words}: whole record (min/max in {min(x.size, _ENVELOPE_BINS)} bins)",
        )
        row[0].legend(fontsize=7, loc="upper right")
        row[1].plot((t[zoom] - t[zoom][0]) * 1e3, x[zoom], lw=0.7, color="C1")
        row[1].set(
            xlabel="Time from the window's start [ms]",
            ylabel=axis_label("Acceleration", unit),
            title=f"Last {_ZOOM_MESH_PERIODS} mesh periods",
        )
        row[2].plot(f[band], to_db(c.acceleration_spectrum[i][band]), lw=0.5)
        row[2].set(xlabel="Frequency [Hz]", ylabel=_db_label(unit), title=f"Spectrum (f_m = {fm:.2f} Hz)")
    return save(
        fig, path, dpi=dpi, title=f"Planetary gearbox, {c.model} model, {c.case.replace('_', ' ')}", title_size=11
    )


def comparison_figure(cases: list[PlanetaryCaseArtefact], path: str | Path, *, dpi: int = 120) -> Path:
    """Sun acceleration spectrum, healthy against faulty, overall and around mesh harmonic 15 (Fig 3.55).

    Small multiples, one row per case (shared axes, levels in dB re 1 rad/s^2): left, the spectrum up to 25 mesh
    harmonics as its peak level in each of 800 frequency bins; right, every bin from 14.5 to 15.5 mesh harmonics,
    where the sidebands of a crack show. Over a faulty case the healthy case of the same model is drawn thin,
    black and half transparent.

    Parameters
    ----------
    cases : list of PlanetaryCaseArtefact
        The cases, each labelled by its model and case; the first one's mesh frequency sets the bands.
    path, dpi
        File to write and raster dpi (:func:`~gearfault.figures.style.save`).

    Returns
    -------
    Path
        The spectra figure's ``path``.
    """
    fm = cases[0].mesh_frequency_hz
    healthy = {c.model: c for c in cases if c.case == "healthy"}
    n = len(cases)
    fig, axes = new_figure(
        n, 2, figsize=(12, 1.9 * n + 0.8), sharex="col", sharey=True, width_ratios=(3, 2), squeeze=False
    )
    unit = "rad s-2"

    def spectrum(c: PlanetaryCaseArtefact) -> tuple[np.ndarray, np.ndarray]:
        return c.frequency_hz, to_db(c.acceleration_spectrum[c.dof_index("sun.theta")])

    for row, c in zip(axes, cases, strict=True):
        unit = str(c.dof_units[c.dof_index("sun.theta")])
        ref = healthy.get(c.model) if c.case != "healthy" else None
        lab = f"{c.model}, {c.case.replace('_', ' ')}"
        colour = "C3" if ref is not None else "C0"
        for ax, whole in ((row[0], True), (row[1], False)):
            lo, hi = (0.0, 25 * fm) if whole else (14.5 * fm, 15.5 * fm)
            for d, kw in ((c, {"color": colour, "lw": 0.8, "label": lab}), (ref, _REF_STYLE)):
                if d is None:
                    continue
                f, a = spectrum(d)
                s = (f > lo) & (f < hi)
                if whole:  # the peak level in each of _SPECTRUM_BINS bins: the lines, not a solid block
                    fc, _, top = minmax_envelope(f[s], a[s], _SPECTRUM_BINS)
                    ax.plot(fc, top, **kw)
                else:
                    ax.plot(f[s], a[s], **kw)
            ax.legend(fontsize=7, loc="lower right")
        row[1].axvline(15 * fm, color="0.3", lw=0.6, ls=":", zorder=0)
        row[0].set_title(lab, fontsize=9, loc="left")
    for row in axes:
        row[0].set_ylabel(f"Sun angular\nacceleration\n[dB re 1 {unit_text(unit)}]")
    axes[0][0].set_title(f"Up to 25 f_m: peak level per {25 * fm / _SPECTRUM_BINS:.1f} Hz bin", fontsize=9)
    axes[0][1].set_title(f"Around the 15th mesh harmonic ({15 * fm:.0f} Hz, dotted), every bin", fontsize=9)
    axes[-1][0].set_xlabel("Frequency [Hz]")
    axes[-1][1].set_xlabel("Frequency [Hz]")
    top = max(float(np.nanmax(ax.get_ylim())) for ax in axes.ravel())
    axes[0][0].set_ylim(top - 100, top)
    return save(
        fig,
        path,
        dpi=dpi,
        title="Sun acceleration spectra of each case (Fig 3.55); in faulty cases the healthy one in thin black",
        title_size=11,
    )


def validation_figure(v: PlanetaryValidationArtefact, path: str | Path, *, dpi: int = 120) -> Path:
    """Stiff-bearing 15-DOF model against the rotational model (Fig 3.62), and the linearised frequencies.

    Left: both models' sun angular-acceleration spectra below 3 kHz in dB re 1 rad/s^2; right: the 15-DOF
    model's natural frequencies linearised at rest against Lin & Parker's with the ring fixed, with the diagonal.

    Parameters
    ----------
    v : PlanetaryValidationArtefact
        The validation artefact (``results/planetary/validation.nc``).
    path, dpi
        The image file and its resolution, passed to :func:`~gearfault.figures.style.save` (``dpi`` default 120).

    Returns
    -------
    Path
        ``path``, now holding the validation figure.
    """
    fig, axes = new_figure(1, 2, figsize=(12, 4.5))
    f = v.stiff_frequency_hz
    band = f < 3000
    axes[0].plot(f[band], to_db(v.stiff_rotational_spectrum[band]), lw=0.7, label="rotational model")
    axes[0].plot(f[band], to_db(v.stiff_nonlinear_spectrum[band]), lw=0.7, ls="--", label="15-DOF, bearings 1e11 N/m")
    axes[0].set(
        xlabel="Frequency [Hz]",
        ylabel="Sun angular acceleration [dB re 1 rad/s²]",
        title="Sun acceleration spectra (thesis Fig 3.62)",
    )
    axes[0].legend(fontsize=8)
    axes[1].plot(v.lin_parker_frequency_hz, v.linearised_frequency_hz, "o", label="natural frequencies")
    lim = float(np.max(v.lin_parker_frequency_hz)) * 1.05
    axes[1].plot([0, lim], [0, lim], "k:", lw=0.8, label="equal frequencies")
    axes[1].set(
        xlabel="Lin & Parker, fixed ring [Hz]", ylabel="15-DOF linearised at rest [Hz]", title="Natural frequencies"
    )
    axes[1].legend(fontsize=8)
    return save(fig, path, dpi=dpi)

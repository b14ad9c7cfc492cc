"""Planetary figures (thesis Figs 3.43-3.72), from the case artefacts and the validation artefact."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from gearfault.figures.style import new_figure, save
from gearfault.io.codecs.dynamics import PlanetaryCaseArtefact, PlanetaryValidationArtefact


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
    fig, axes = new_figure(2, 1, figsize=(11, 6.5))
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
        ylabel="1e8 N/m",
        title=f"Sun-planet mesh stiffness with mesh phasing, {c.case} (thesis Figs 3.43-3.44)",
    )
    axes[1].set(xlabel="time (mesh periods)", ylabel="1e8 N/m", title="Ring-planet mesh stiffness")
    for ax in axes:
        ax.legend(fontsize=7, ncol=3)
    return save(fig, path, dpi=dpi)


def case_figure(c: PlanetaryCaseArtefact, path: str | Path, *, dpi: int = 120) -> Path:
    """Sun, carrier and planet accelerations and spectra of one case (Figs 3.45-3.54, 3.63-3.72).

    One row per DOF: the angular accelerations of the sun, the carrier and planet 1, and for the 15-DOF model also
    the sun's x and planet 1's xi translations; each row's spectrum stops at 25 mesh harmonics.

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
    t = c.time_s
    fm = c.mesh_frequency_hz
    dofs = ["sun.theta", "carrier.theta", "planet1.theta"]
    if "sun.x" in list(c.dof):
        dofs += ["sun.x", "planet1.xi"]
    fig, axes = new_figure(len(dofs), 2, figsize=(12, 2.4 * len(dofs)))
    for row, dof in zip(axes, dofs, strict=False):
        i = c.dof_index(dof)
        unit = str(c.dof_units[i])
        row[0].plot(t - t[0], c.acceleration[i], lw=0.5)
        row[0].set(xlabel="time (s)", ylabel=unit, title=f"{dof} acceleration")
        f = c.frequency_hz
        band = f < 25 * fm
        row[1].plot(f[band], c.acceleration_spectrum[i][band], lw=0.6)
        row[1].set(xlabel="frequency (Hz)", ylabel=unit, title=f"{dof} spectrum (f_m = {fm:.2f} Hz)")
    return save(
        fig, path, dpi=dpi, title=f"Planetary gearbox, {c.model} model, {c.case.replace('_', ' ')}", title_size=11
    )


def comparison_figure(cases: list[PlanetaryCaseArtefact], path: str | Path, *, dpi: int = 120) -> Path:
    """Sun acceleration spectrum, healthy against faulty, overall and around mesh harmonic 15 (Fig 3.55).

    Parameters
    ----------
    cases : list of PlanetaryCaseArtefact
        The cases to overlay, each labelled by its model and case; the first one's mesh frequency sets the bands
        (25 harmonics overall, 14.5 to 15.5 harmonics in the zoom).
    path, dpi
        File to write and raster dpi (:func:`~gearfault.figures.style.save`).

    Returns
    -------
    Path
        The spectra figure's ``path``.
    """
    fm = cases[0].mesh_frequency_hz
    fig, axes = new_figure(2, 1, figsize=(11, 7))
    for c in cases:
        f = c.frequency_hz
        a = c.acceleration_spectrum[c.dof_index("sun.theta")]
        lab = f"{c.model}, {c.case.replace('_', ' ')}"
        band = f < 25 * fm
        axes[0].semilogy(f[band], a[band] + 1e-9, lw=0.6, label=lab)
        zoom = (f > 14.5 * fm) & (f < 15.5 * fm)
        axes[1].plot(f[zoom], a[zoom], lw=0.8, label=lab)
    axes[0].set(
        xlabel="frequency (Hz)", ylabel="rad s-2", title="Sun acceleration spectrum, healthy vs faulty (Fig 3.55a)"
    )
    axes[1].set(xlabel="frequency (Hz)", ylabel="rad s-2", title="Around the 15th mesh harmonic (Fig 3.55b)")
    axes[0].legend(fontsize=7)
    axes[1].legend(fontsize=7)
    return save(fig, path, dpi=dpi)


def validation_figure(v: PlanetaryValidationArtefact, path: str | Path, *, dpi: int = 120) -> Path:
    """Stiff-bearing 15-DOF model against the rotational model (Fig 3.62), and the linearised frequencies.

    Left: both models' sun angular-acceleration spectra below 3 kHz; right: the 15-DOF model's natural frequencies
    linearised at rest against Lin & Parker's with the ring fixed, with the diagonal.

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
    axes[0].semilogy(f[band], v.stiff_rotational_spectrum[band] + 1e-9, lw=0.7, label="rotational model")
    axes[0].semilogy(
        f[band], v.stiff_nonlinear_spectrum[band] + 1e-9, lw=0.7, ls="--", label="15-DOF, bearings 1e11 N/m"
    )
    axes[0].set(xlabel="frequency (Hz)", ylabel="rad s-2", title="Sun acceleration spectra (thesis Fig 3.62)")
    axes[0].legend(fontsize=8)
    axes[1].plot(v.lin_parker_frequency_hz, v.linearised_frequency_hz, "o")
    lim = float(np.max(v.lin_parker_frequency_hz)) * 1.05
    axes[1].plot([0, lim], [0, lim], "k:", lw=0.8)
    axes[1].set(
        xlabel="Lin & Parker, fixed ring (Hz)", ylabel="15-DOF linearised at rest (Hz)", title="Natural frequencies"
    )
    return save(fig, path, dpi=dpi)

"""FS-TAR figures: the BIC surface (thesis Fig 7.1), the model (Fig 7.2) and the model PSD (Figs 6.3-6.4)."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from gearfault.figures.style import axis_label, exempt, new_figure, save, unit_text
from gearfault.io.codecs.fstar import FstarModelArtefact, OrderGridArtefact, PsdArtefact

if TYPE_CHECKING:  # the distance figure's inputs; importing their codec at run time would load the diagnosis layer
    from gearfault.io.codecs.diagnosis import DistanceArtefact, LocalizationArtefact


def _label(condition: str, synthetic: bool) -> str:
    return f"{condition.replace('_', ' ')} ({'synthetic rig' if synthetic else 'recording'})"


def _indices(text: str) -> str:
    """Space-separated basis indices as the basis functions they name ("G_0, G_2"; "none" when empty)."""
    return ", ".join(f"G_{i}" for i in text.split()) or "none"


def grid_figure(g: OrderGridArtefact, path: str | Path, *, dpi: int = 120) -> Path:
    """BIC over (na, pa) as a 3-D surface and as a map with the minimum marked.

    The map (with its colour bar) also marks the thesis's minimum (32, 9); its legend gives the RSS/SSS of the
    grid's best model.

    Parameters
    ----------
    g : OrderGridArtefact
        One condition's BIC-grid artefact (``results/fstar/{condition}_order_grid.nc``).
    path, dpi
        How to save it: see :func:`~gearfault.figures.style.save`.

    Returns
    -------
    Path
        The BIC figure's path.
    """
    import matplotlib.pyplot as plt

    na, pa = g.na, g.pa
    bic = g.bic
    fig = plt.figure(figsize=(12, 5), layout="constrained")
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    pp, nn = np.meshgrid(pa, na)
    ax.plot_surface(nn, pp, bic, cmap="viridis", linewidth=0, antialiased=True)
    ax.set(xlabel="AR order n_a [-]", ylabel="Basis size p_a [-]", zlabel="BIC [-]", title="BIC surface (Fig 7.1)")
    exempt(ax, "colorbar", reason="the surface's colour repeats its height, the BIC, which the z axis states")
    ax2 = fig.add_subplot(1, 2, 2)
    im = ax2.pcolormesh(pa, na, bic, shading="nearest", cmap="viridis")
    fig.colorbar(im, ax=ax2, label="BIC [-]")
    bn, bp = g.best_na, g.best_pa
    ax2.plot(bp, bn, "r*", ms=14, label=f"minimum ({bn}, {bp}); RSS/SSS {g.best_rss_sss_percent:.3g} %")
    ax2.plot(9, 32, "X", color="w", mec="k", ms=10, label="thesis minimum (32, 9)")
    ax2.legend(fontsize=8, loc="upper right")
    ax2.set(
        xlabel="Basis size p_a [-]",
        ylabel="AR order n_a [-]",
        title="BIC over the (n_a, p_a) grid",
    )
    return save(
        fig,
        path,
        dpi=dpi,
        title=f"FS-TAR order selection, {_label(g.context.condition, g.context.synthetic)}",
        title_size=11,
    )


def model_figure(m: FstarModelArtefact, path: str | Path, *, dpi: int = 120) -> Path:
    """Signal, prediction and residuals (Fig 7.2), AR trajectories, the variance, frozen natural frequencies,
    the APD path.

    Six panels against time in the revolution (ms): the TSA with its one-step prediction and residual, the first
    six AR coefficient trajectories, the innovations variance, the frozen-time natural frequencies of damping
    ratio below 0.2 (coloured by damping), and the APD path's BIC and APD per removal step.

    Parameters
    ----------
    m : FstarModelArtefact
        One condition's model artefact (``results/fstar/{condition}_model.nc``).
    path, dpi
        Output image and its raster resolution; see :func:`~gearfault.figures.style.save` (``dpi`` 120 unless
        given).

    Returns
    -------
    Path
        ``path``, holding the six panels.
    """
    fig, axes = new_figure(3, 2, figsize=(12, 10))
    t = m.time_s * 1e3
    ax = axes[0, 0]
    ax.plot(t, m.signal, lw=0.5, label="TSA")
    ax.plot(t, m.prediction, lw=0.5, alpha=0.8, label="one-step prediction")
    ax.plot(t, m.residual, lw=0.5, color="k", label="residual (prediction error)")
    ax.set(
        xlabel="Time in the revolution [ms]",
        ylabel=axis_label("Acceleration", m.units),
        title=f"TSA, prediction and residual: {m.structure}, RSS/SSS {m.rss_sss_percent:.3g} %",
    )
    ax.legend(fontsize=7)
    ax = axes[0, 1]
    a = m.a
    for i in range(min(a.shape[0], 6)):
        ax.plot(t, a[i], lw=0.7, label=f"a_{i + 1}")
    ax.set(
        xlabel="Time in the revolution [ms]",
        ylabel="AR coefficient a_i(t) [-]",
        title="AR coefficient trajectories (first six; Fig 7.2)",
    )
    ax.legend(fontsize=7, ncol=3)
    ax = axes[1, 0]
    ax.plot(t, m.sigma2, lw=0.8)
    ax.set(
        xlabel="Time in the revolution [ms]",
        ylabel=axis_label("Innovations variance σ²(t)", m.units, power=2),
        title="Innovations variance",
    )
    ax = axes[1, 1]
    fr = m.frozen_frequency_hz
    damp = m.frozen_damping
    tm = np.repeat(m.time_mode_s[:, None] * 1e3, fr.shape[1], axis=1)
    keep = (damp > 0) & (damp < 0.2)
    sc = ax.scatter(tm[keep], fr[keep], c=damp[keep], s=1, cmap="plasma")
    fig.colorbar(sc, ax=ax, label="Damping ratio [-]")
    ax.set(
        xlabel="Time in the revolution [ms]",
        ylabel="Natural frequency [Hz]",
        title="Frozen-time natural frequencies (damping ratio < 0.2)",
    )
    ax = axes[2, 0]
    steps = np.arange(m.apd.size)
    ax.plot(steps, m.apd_bic, "o-", ms=3, label="BIC after the step")
    ax.axvline(m.apd_chosen_step, color="C3", lw=1, label="chosen structure")
    ax.set(
        xlabel="APD removal step [-]",
        ylabel="BIC [-]",
        title=f"BIC along the APD path from {m.extended_structure}",
    )
    ax.legend(fontsize=7)
    ax = axes[2, 1]
    ax.semilogy(steps[1:], m.apd[1:], "o-", ms=3)
    ax.set(
        xlabel="APD removal step [-]",
        ylabel="Averaged percentage deviation, APD [-]",
        title=f"APD of each removal; kept basis functions: AR {_indices(m.ar_indices)}, "
        f"variance {_indices(m.var_indices)}",
    )
    return save(
        fig,
        path,
        dpi=dpi,
        title=f"FS-TAR model, {_label(m.context.condition, m.context.synthetic)}; baseline {m.baseline_structure} "
        f"RSS/SSS {100 * m.baseline_rss_sss:.3g} %",
        title_size=11,
    )


def psd_figure(p: PsdArtefact, path: str | Path, *, dpi: int = 120) -> Path:
    """The frozen-time PSD map with the mesh harmonics, and the harmonics' power over time.

    Left: S(f, t) in dB over an 80 dB range below its maximum, with faint lines at the mesh harmonics k f_m;
    right: the PSD at the five dominant harmonics against time.

    Parameters
    ----------
    p : PsdArtefact
        One condition's PSD artefact (``results/fstar/{condition}_psd.nc``).
    path, dpi
        The file written by :func:`~gearfault.figures.style.save`, and its dpi.

    Returns
    -------
    Path
        Path to the PSD figure.
    """
    fig, axes = new_figure(1, 2, figsize=(13, 5))
    t = p.time_s * 1e3
    f = p.frequency_hz
    ax = axes[0]
    z = p.psd_db.T
    top = float(np.nanmax(z)) if np.isfinite(z).any() else 0.0
    im = ax.pcolormesh(t, f / 1e3, z, shading="auto", cmap="magma", vmin=top - 80, vmax=top)
    fig.colorbar(im, ax=ax, label=f"PSD [dB re 1 ({unit_text(p.units)})²/Hz], 80 dB range")
    fm = p.mesh_frequency_hz
    for k in range(1, int(f[-1] // fm) + 1):
        ax.axhline(k * fm / 1e3, color="w", lw=0.3, alpha=0.4)
    ax.set(
        xlabel="Time in the revolution [ms]",
        ylabel="Frequency [kHz]",
        title="Model PSD S(f, t) (Figs 6.3-6.4); faint lines: mesh harmonics k f_m",
    )
    ax = axes[1]
    hp = p.harmonic_power_db
    for k in [int(k) for k in p.dominant_harmonics.split()]:
        ax.plot(t, hp[:, k - 1], lw=0.8, label=f"k = {k}")
    ax.set(
        xlabel="Time in the revolution [ms]",
        ylabel=f"PSD at k f_m [dB re 1 ({unit_text(p.units)})²/Hz]",
        title="PSD at the five strongest mesh harmonics",
    )
    ax.legend(fontsize=7)
    return save(
        fig, path, dpi=dpi, title=f"FS-TAR model PSD, {_label(p.condition, p.synthetic)} ({p.structure})", title_size=11
    )


def distance_figure(
    d: DistanceArtefact, localization: LocalizationArtefact, path: str | Path, *, dpi: int = 120
) -> Path:
    """AR(inf) distance over one revolution and over two (thesis Fig 7.3-a, b) with the localisation.

    The title gives the condition's localised component, its confidence and the true location; the second panel
    says so when the artefact has no long-average models.

    Parameters
    ----------
    d : DistanceArtefact
        One condition's distance artefact (``results/diagnosis/{condition}_distance.nc``).
    localization : LocalizationArtefact
        The localisation table (``results/diagnosis/localization.nc``) holding that condition's decision.
    path, dpi
        Passed on to :func:`~gearfault.figures.style.save` (file; dots per inch, 120 unless given).

    Returns
    -------
    Path
        ``path`` (the distance figure).
    """
    fig, axes = new_figure(2, 1, figsize=(11, 6.5))
    ax = axes[0]
    ax.plot(d.tau * 360, d.distance, lw=0.8)
    ax.set(
        xlabel="Carrier angle [deg]",
        ylabel="AR(∞) distance d [-]",
        title="AR(∞) distance over one carrier revolution (Fig 7.3-a)",
    )
    ax = axes[1]
    if d.distance_two_revolutions is not None:
        ax.plot(d.tau_two, d.distance_two_revolutions, lw=0.6)
        ax.set(
            xlabel="Carrier angle, long-average models [rev]",
            ylabel="AR(∞) distance d [-]",
            title="AR(∞) distance over two carrier revolutions (Fig 7.3-b)",
        )
    else:
        ax.text(0.5, 0.5, "no long-average models", ha="center", transform=ax.transAxes)
        ax.set_axis_off()
        exempt(ax, reason="a text panel: the artefact has no long-average models")
    row = localization.row(d.condition)
    verdict = (
        f"localised {localization.component[row]} (confidence {float(localization.confidence[row]):.2f}; "
        f"true: {d.true_fault_location})"
        if row is not None
        else f"not in {localization.provenance.path if localization.provenance else 'the localisation table'}"
    )
    return save(
        fig,
        path,
        dpi=dpi,
        title=f"{_label(d.condition, d.synthetic)} against {d.reference_condition}: {verdict}",
        title_size=10,
    )

"""Measured-data figures: averages, order spectra (thesis Figs 4.2-4.4) and CWT scalograms (Figs 6.1-6.2)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr

from gearfault.figures.style import new_figure, save


def condition_figure(
    tsa: xr.Dataset, spectra: xr.Dataset, cwt: xr.Dataset, path: str | Path, *, dpi: int = 120
) -> Path:
    """TSA over one and over the hunting period, the order spectrum around the mesh, and the scalogram."""
    cond = str(tsa.attrs["condition"]).replace("_", " ")
    label = "synthetic rig" if int(tsa.attrs["synthetic"]) else "recording"
    fig, axes = new_figure(2, 2, figsize=(12, 8))
    ax = axes[0, 0]
    ax.plot(tsa["angle"].values * 360, tsa["tsa_one_rev"].values, lw=0.5)
    ax.set(
        xlabel="carrier angle (deg)",
        ylabel=tsa["tsa_one_rev"].attrs["units"],
        title=f"TSA over one carrier revolution ({int(tsa.attrs['n_averages_one_rev'])} averages)",
    )
    ax = axes[0, 1]
    ax.plot(tsa["angle_long"].values, tsa["tsa_long"].values, lw=0.3)
    ax.set(
        xlabel="carrier revolutions",
        ylabel=tsa["tsa_long"].attrs["units"],
        title=f"TSA over {int(tsa.attrs['long_average_revs'])} revolutions (hunting period)",
    )
    ax = axes[1, 0]
    zr = int(spectra.attrs["mesh_order"])
    o = spectra["order"].values
    band = o <= 3.5 * zr
    ax.plot(o[band], spectra["order_spectrum"].values[band], lw=0.7)
    for k in (1, 2, 3):
        ax.axvline(k * zr, color="0.8", lw=0.8, zorder=0)
    ax.set(
        xlabel="carrier order (grey: mesh harmonics k Z_r)",
        ylabel=spectra["order_spectrum"].attrs["units"],
        title="Order spectrum of the one-revolution TSA (Figs 4.3-4.4)",
    )
    ax = axes[1, 1]
    mag = cwt["magnitude"].values
    t = cwt["time"].values
    f = cwt["frequency"].values
    ax.pcolormesh(t, f, mag, shading="auto", cmap="viridis")
    ax.plot(t, np.clip(cwt["coi"].values, f.min(), f.max()), "w--", lw=1)
    ax.set(
        yscale="log",
        ylim=(max(f.min(), 50), f.max()),
        xlabel="time in the averaged revolution (s)",
        ylabel="frequency (Hz)",
        title=f"|CWT| ({cwt.attrs['wavelet']} wavelet); dashed: cone of influence (Figs 6.1-6.2)",
    )
    fig.suptitle(f"{cond} ({label})", fontsize=11)
    save(fig, path, dpi=dpi)
    return Path(path)


def spectra_comparison_figure(spectra: list[xr.Dataset], path: str | Path, *, dpi: int = 120) -> Path:
    """Order spectra of every condition around the first mesh harmonic (Figs 4.3-4.4)."""
    fig, axes = new_figure(len(spectra), 1, figsize=(11, 2.2 * len(spectra)), sharex=True)
    axes = np.atleast_1d(axes)
    for ax, ds in zip(axes, spectra, strict=True):
        zr = int(ds.attrs["mesh_order"])
        o = ds["order"].values
        sel = (o > zr - 15) & (o < zr + 15)
        ax.stem(o[sel], ds["order_spectrum"].values[sel], markerfmt=" ", basefmt=" ")
        ax.set(ylabel=ds["order_spectrum"].attrs["units"], title=str(ds.attrs["condition"]).replace("_", " "))
    axes[-1].set(xlabel="carrier order (mesh at Z_r)")
    save(fig, path, dpi=dpi)
    return Path(path)

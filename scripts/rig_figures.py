"""The user guide's figures of the dynamic rig: its transfer path, and a healthy and a faulty spectrum.

    .venv/bin/python scripts/rig_figures.py [--out docs/img]

writes ``dynamic_rig_transfer_path.png`` and ``dynamic_rig_spectra.png`` (seeded: the same files every run).
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np

from gearfault.figures.style import new_figure, save
from gearfault.gears.examples import thesis_rig_gearset
from gearfault.gears.kinematics import speed_ratio
from gearfault.rig.dynamic import DynamicRigParameters, simulate_dynamic_recording
from gearfault.rig.transfer import ring_path_weight
from gearfault.signals import bandpass, synchronous_average


def transfer_path_figure(path: Path) -> Path:
    """Ring-path weights of each housing mode against the planet's angle from the sensor, and the accelerance."""
    p = DynamicRigParameters()
    fig, axes = new_figure(1, 2, figsize=(13, 4.5))
    phi = np.linspace(0, 2 * math.pi, 721)
    ax = axes[0]
    for m in p.housing_modes:
        ax.plot(
            np.degrees(phi),
            ring_path_weight(phi, decay_rad=m.path_decay_rad),
            lw=1.2,
            label=f"{m.frequency_hz / 1e3:.2f} kHz mode (decay {m.path_decay_rad:g} rad)",
        )
    ax.axhline(p.bearing_path_gain, color="k", ls="--", lw=1, label="bearing path (any planet position)")
    ax.plot(
        np.degrees(phi),
        ring_path_weight(phi, decay_rad=p.direct_path_decay_rad),
        color="k",
        lw=1.6,
        ls=":",
        label=f"direct route into the ring under the sensor (decay {p.direct_path_decay_rad:g} rad)",
    )
    ax.set(
        xlabel="planet's angle from the sensor (deg)",
        ylabel="weight",
        xlim=(0, 360),
        title="round the ring both ways: far planets are heard in the low modes only",
    )
    ax.legend(fontsize=7)
    ax = axes[1]
    f = np.linspace(10, 12000, 4000)
    total = sum(m.accelerance(f) for m in p.housing_modes)
    ax.semilogy(f / 1e3, np.abs(total), lw=1.2, label="housing accelerance (sum of the modes)")
    ax.axhline(
        p.direct_path_gain_m_s2_per_n, color="k", ls=":", lw=1.6, label="direct route, a planet beneath the sensor"
    )
    fm = 73 * p.carrier_speed_hz
    for k in range(1, 28):
        ax.axvline(k * fm / 1e3, color="0.8", lw=0.6, zorder=0)
    ax.set(xlabel="frequency (kHz)", ylabel="(m/s²)/N", title="housing modes; grey: mesh harmonics k·438 Hz")
    ax.legend(fontsize=7)
    return save(fig, path, dpi=110, title="Dynamic rig: from the mesh forces to the ring-top sensor")


def spectra_figure(path: Path) -> Path:
    """One-revolution TSA spectra of a healthy and a missing-tooth record, and their hunting-period spectra
    around the 15th mesh harmonic, where the fault's sidebands (every 1/24 carrier order) stand out."""
    g = thesis_rig_gearset()
    fig, axes = new_figure(3, 1, figsize=(13, 10))
    long = {}
    for ax, cond in zip(axes[:2], ("healthy", "missing_tooth"), strict=True):
        rec = simulate_dynamic_recording(condition=cond, duration_s=8.2, rng=np.random.default_rng(20261214))
        x = bandpass(rec.signal, fs_hz=rec.fs_hz, low_hz=10.0, high_hz=10000.0, order=1)
        carrier = rec.speed.on_shaft("carrier", ratio=speed_ratio(g, rec.speed.shaft, "carrier"))
        orders, amp = synchronous_average(x, fs_hz=rec.fs_hz, speed=carrier, samples_per_rev=8192).order_spectrum()
        long[cond] = synchronous_average(
            x, fs_hz=rec.fs_hz, speed=carrier, samples_per_rev=8192, revs_per_average=24
        ).order_spectrum()
        ax.semilogy(orders * 6.0 / 1e3, np.maximum(amp, 1e-5), lw=0.7)
        for k in range(1, 24):
            ax.axvline(k * 438.0 / 1e3, color="0.85", lw=0.6, zorder=0)
        ax.set(
            ylabel="m/s²",
            ylim=(1e-4, 20),
            xlim=(0, 11),
            title=f"{cond.replace('_', ' ')}: one-revolution TSA (synthetic); grey: mesh harmonics",
        )
    axes[1].set(xlabel="frequency (kHz) = carrier order x 6 Hz")
    ax = axes[2]
    for cond, color in (("healthy", "C0"), ("missing_tooth", "C3")):
        orders, amp = long[cond]
        band = (orders > 15 * 73 - 12) & (orders < 15 * 73 + 12)
        ax.semilogy(orders[band], np.maximum(amp[band], 1e-5), lw=0.8, color=color, label=cond.replace("_", " "))
    ax.set(
        xlabel="carrier order",
        ylabel="m/s²",
        ylim=(1e-4, 20),
        title="24-revolution (hunting-period) TSA around mesh harmonic 15: the missing tooth's sidebands",
    )
    ax.legend(fontsize=8)
    return save(fig, path, dpi=110, title="Dynamic rig spectra: mesh-harmonic families shaped by the housing modes")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="docs/img")
    out = Path(ap.parse_args().out)
    out.mkdir(parents=True, exist_ok=True)
    print(transfer_path_figure(out / "dynamic_rig_transfer_path.png"))
    print(spectra_figure(out / "dynamic_rig_spectra.png"))


if __name__ == "__main__":
    main()

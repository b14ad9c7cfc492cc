"""Rerun recordings (``.rrd``) of the artefacts: a side channel that reads results and never feeds them.

One recording per case (a spur-pair case, a planetary simulation, a measured condition), written with
the rerun-sdk 0.41 API: bulk ``send_columns`` of ``Scalars`` on a ``time`` timeline (seconds) and, for
angle-domain averages, on a ``carrier_angle`` timeline (sequence, in millidegrees of carrier rotation,
so that the 24-revolution average reads 0 .. 8 640 000); time-frequency maps, the BIC surface and the
PSD map as static ``Tensor`` s with low frequencies at the bottom (row 0 is drawn at the top, so the
frequency axis is flipped); the provenance of every artefact as recording properties; and a default
blueprint with one tab per stage.

The file is written to a temporary name beside the target and renamed when complete, so a failed or
killed job leaves no partial ``.rrd``. Recordings are not byte-reproducible (Rerun's chunk ids are
time-based, and chunks from its asynchronous pipelines may land in another order); compare them with
``rerun rrd compare --unordered``.
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import rerun as rr
import rerun.blueprint as rrb
import xarray as xr

from gearfault.core.atomic import temporary_path
from gearfault.core.errors import ArtefactError

APPLICATION_ID = "gearfault"
#: Attributes of each artefact that go into the recording's properties.
PROVENANCE_KEYS = ("gearfault_schema", "config_sha256", "git_commit", "source", "title", "synthetic", "errata")
_MDEG = 360_000


def angle_index(angle_rev: np.ndarray) -> np.ndarray:
    """Carrier angle (revolutions) as the integer millidegrees of the ``carrier_angle`` timeline."""
    return np.round(np.asarray(angle_rev, dtype=float) * _MDEG).astype(np.int64)


class Recorder:
    """One ``.rrd`` file, written atomically: use as a context manager."""

    def __init__(self, case: str, path: str | Path, blueprint: rrb.Blueprint | None = None) -> None:
        self.case = case
        self.path = Path(path)
        self._tmp = temporary_path(self.path)
        self.rec = rr.RecordingStream(APPLICATION_ID, recording_id=f"gearfault-{case}", send_properties=False)
        self.rec.set_log_time_enabled(False)
        self.rec.set_log_tick_enabled(False)
        self.rec.save(self._tmp, default_blueprint=blueprint)
        self.rec.send_recording_name(case)
        self.counts: dict[str, int] = {}

    def __enter__(self) -> Recorder:
        return self

    def __exit__(self, exc_type: Any, exc: Any, tb: Any) -> None:
        self.rec.flush()
        self.rec.disconnect()
        if exc_type is None:
            os.replace(self._tmp, self.path)
        else:
            self._tmp.unlink(missing_ok=True)

    def series(
        self,
        entity: str,
        values: np.ndarray,
        *,
        time_s: np.ndarray | None = None,
        angle_rev: np.ndarray | None = None,
        names: Sequence[str] | None = None,
    ) -> None:
        """One or several scalar series (values (n,) or (n, k)) on the time and/or carrier-angle timeline."""
        v = np.asarray(values, dtype=float)
        if v.ndim == 1:
            v = v[:, None]
        indexes = []
        if time_s is not None:
            indexes.append(rr.TimeColumn("time", duration=np.asarray(time_s, dtype=float)))
        if angle_rev is not None:
            indexes.append(rr.TimeColumn("carrier_angle", sequence=angle_index(angle_rev)))
        if not indexes:
            raise ArtefactError(f"recording {self.case}: series {entity} needs a time or an angle axis")
        self.rec.send_columns(entity, indexes=indexes, columns=rr.Scalars.columns(scalars=v))
        if names is not None:
            self.rec.log(entity, rr.SeriesLines(names=list(names)), static=True)
        self.counts[entity] = int(v.shape[0])

    def points(self, entity: str, values: np.ndarray, *, angle_rev: np.ndarray, time_s: np.ndarray, name: str) -> None:
        """Marked points (e.g. the distance's peaks) on the carrier-angle and time timelines."""
        v = np.asarray(values, dtype=float)
        if v.size == 0:
            return
        self.rec.send_columns(
            entity,
            indexes=[
                rr.TimeColumn("time", duration=np.asarray(time_s, dtype=float)),
                rr.TimeColumn("carrier_angle", sequence=angle_index(angle_rev)),
            ],
            columns=rr.Scalars.columns(scalars=v),
        )
        self.rec.log(entity, rr.SeriesPoints(names=[name], marker_sizes=[4.0]), static=True)
        self.counts[entity] = int(v.size)

    def map(self, entity: str, data: np.ndarray, *, dim_names: Sequence[str], flip_first: bool = True) -> None:
        """A static 2-D map (first axis frequency-like: flipped so that low values sit at the bottom)."""
        d = np.asarray(data, dtype=np.float32)
        if flip_first:
            d = d[::-1]
        finite = d[np.isfinite(d)]
        rng = (float(finite.min()), float(finite.max())) if finite.size else (0.0, 1.0)
        self.rec.log(
            entity, rr.Tensor(np.nan_to_num(d, nan=rng[0]), dim_names=list(dim_names), value_range=rng), static=True
        )
        self.counts[entity] = int(d.size)

    def text(self, entity: str, markdown: str) -> None:
        self.rec.log(entity, rr.TextDocument(markdown, media_type=rr.MediaType.MARKDOWN), static=True)
        self.counts[entity] = 1

    def provenance(self, artefacts: Mapping[str, xr.Dataset]) -> None:
        """Each artefact's provenance attributes as a recording property, and one markdown summary."""
        lines = [f"# {self.case}", "", "| artefact | schema | config sha256 | git commit |", "|---|---|---|---|"]
        for name, ds in artefacts.items():
            vals = {k: str(ds.attrs[k]) for k in PROVENANCE_KEYS if k in ds.attrs}
            if vals:
                self.rec.send_property(name, rr.AnyValues(**vals))
            lines.append(
                f"| {name} | {vals.get('gearfault_schema', '')} | {vals.get('config_sha256', '')[:12]} | "
                f"{vals.get('git_commit', '')} |"
            )
        synthetic = any(int(ds.attrs.get("synthetic", 0)) for ds in artefacts.values())
        if synthetic:
            lines += ["", "Data: **the synthetic rig (not measurements)**."]
        self.text("provenance", "\n".join(lines))


def _responses_blueprint(*views: tuple[str, str]) -> rrb.Blueprint:
    """A simulation's blueprint: its time-series views (origin, name) in one tab, and the provenance."""
    return rrb.Blueprint(
        rrb.Tabs(
            rrb.Vertical(*(rrb.TimeSeriesView(origin=o, name=n) for o, n in views), name="responses"),
            rrb.TextDocumentView(origin="/provenance", name="provenance"),
        ),
        collapse_panels=True,
    )


def spur_blueprint() -> rrb.Blueprint:
    return _responses_blueprint(
        ("/spur/acceleration", "bearing and pitch accelerations"), ("/spur/mesh", "mesh force, deflection, stiffness")
    )


def record_spur(ds: xr.Dataset, path: str | Path, case: str) -> dict[str, int]:
    """Responses of one spur-pair case (thesis Figs 3.24-3.38)."""
    t = ds["time"].values
    with Recorder(case, path, spur_blueprint()) as r:
        for var in ("pinion_bearing_acceleration", "gear_bearing_acceleration"):
            r.series(f"spur/acceleration/{var}", ds[var].values, time_s=t)
        for var in ("mesh_force", "mesh_deflection", "mesh_stiffness", "transmission_error", "contact_state"):
            if var in ds:
                r.series(f"spur/mesh/{var}", ds[var].values, time_s=t)
        r.provenance({"spur_case": ds})
        return dict(r.counts)


def planetary_blueprint() -> rrb.Blueprint:
    return _responses_blueprint(
        ("/planetary/acceleration", "accelerations of every DOF"), ("/planetary/mesh_stiffness", "mesh stiffnesses")
    )


def record_planetary(ds: xr.Dataset, path: str | Path, case: str) -> dict[str, int]:
    """Responses of one planetary simulation (thesis Figs 3.43-3.72)."""
    t = ds["time"].values
    dofs = [str(d) for d in ds["dof"].values]
    meshes = [str(m) for m in ds["mesh"].values]
    with Recorder(case, path, planetary_blueprint()) as r:
        r.series("planetary/acceleration", ds["acceleration"].values.T, time_s=t, names=dofs)
        r.series("planetary/mesh_stiffness", ds["mesh_stiffness"].values.T, time_s=t, names=meshes)
        r.provenance({"planetary_case": ds})
        return dict(r.counts)


def measured_blueprint(with_distance: bool) -> rrb.Blueprint:
    tf = rrb.TensorScalarMapping(colormap="turbo")
    tabs = [
        rrb.Vertical(
            rrb.Horizontal(
                rrb.TimeSeriesView(origin="/rig", name="ring-sensor acceleration"),
                rrb.TimeSeriesView(origin="/tsa", name="carrier TSA (one revolution, hunting period)"),
            ),
            rrb.Horizontal(
                rrb.TensorView(
                    origin="/cwt/scalogram",
                    name="CWT scalogram (low frequencies at the bottom)",
                    scalar_mapping=tf,
                    view_fit="fill",
                ),
                rrb.TensorView(
                    origin="/fstar/psd",
                    name="FS-TAR PSD map, dB (low frequencies at the bottom)",
                    scalar_mapping=tf,
                    view_fit="fill",
                ),
            ),
            name="overview",
        ),
        rrb.Horizontal(
            rrb.TensorView(
                origin="/fstar/bic", name="BIC surface", scalar_mapping=rrb.TensorScalarMapping(colormap="viridis")
            ),
            rrb.Vertical(
                rrb.TimeSeriesView(origin="/fstar/a", name="AR coefficient trajectories a_i"),
                rrb.TimeSeriesView(origin="/fstar/sigma2", name="innovations variance"),
                rrb.TimeSeriesView(origin="/fstar/frozen_frequency", name="frozen natural frequencies (Hz)"),
            ),
            name="FS-TAR model",
        ),
    ]
    if with_distance:
        tabs.append(
            rrb.Vertical(
                rrb.TimeSeriesView(origin="/diagnosis", name="AR(inf) distance d(tau) and its peaks"),
                rrb.TextDocumentView(origin="/diagnosis/localization", name="localisation"),
                name="AR(inf) distance",
            )
        )
    tabs.append(rrb.TextDocumentView(origin="/provenance", name="provenance"))
    return rrb.Blueprint(rrb.Tabs(*tabs), collapse_panels=True)


def record_measured(
    case: str,
    path: str | Path,
    *,
    rig: xr.Dataset,
    tsa: xr.Dataset,
    cwt: xr.Dataset,
    grid: xr.Dataset,
    model: xr.Dataset,
    psd: xr.Dataset,
    distance: xr.Dataset | None = None,
    max_raw_samples: int = 1 << 20,
) -> dict[str, int]:
    """One condition of the measured-data path, from its artefacts (thesis chapters 4-7)."""
    from scipy.signal import find_peaks

    with Recorder(case, path, measured_blueprint(distance is not None)) as r:
        x = rig["acceleration"].values
        t = rig["time"].values
        step = max(1, int(np.ceil(x.size / max_raw_samples)))
        r.series("rig/acceleration", x[::step], time_s=t[::step])
        # angle-domain averages on both timelines: the carrier angle, and the nominal time at the mean speed
        fc = float(tsa.attrs.get("mean_carrier_speed_hz", 0.0)) or float(rig.attrs.get("carrier_speed_hz", 1.0))
        a1, al = tsa["angle"].values, tsa["angle_long"].values
        r.series("tsa/one_revolution", tsa["tsa_one_rev"].values, angle_rev=a1, time_s=a1 / fc)
        r.series("tsa/hunting_period", tsa["tsa_long"].values, angle_rev=al, time_s=al / fc)
        f = cwt["frequency"].values
        order = np.argsort(f)[::-1]  # high frequencies first, so that the flip puts low ones at the bottom
        r.map("cwt/scalogram", cwt["magnitude"].values[order][::-1], dim_names=["frequency", "time"])
        r.map(
            "fstar/bic",
            grid["bic"].values.T,
            dim_names=["basis size pa (1 at the bottom)", "AR order na"],
        )
        r.map("fstar/psd", psd["psd_db"].values.T, dim_names=["frequency", "time"])
        tm = model["time"].values
        a = model["a"].values
        r.series("fstar/a", a.T, time_s=tm, names=[f"a{i}" for i in model["lag"].values])
        r.series("fstar/sigma2", model["sigma2"].values, time_s=tm)
        ff = model["frozen_frequency"].values
        r.series("fstar/frozen_frequency", ff, time_s=model["time_mode"].values)
        arts = {"rig": rig, "tsa": tsa, "cwt": cwt, "order_grid": grid, "model": model, "psd": psd}
        if distance is not None:
            tau = distance["tau"].values
            d = distance["distance"].values
            r.series("diagnosis/distance_one_revolution", d, angle_rev=tau, time_s=tau / fc)
            if "distance_long" in distance:
                tl = distance["tau_long"].values
                dl = distance["distance_long"].values
                r.series("diagnosis/distance_hunting_period", dl, angle_rev=tl, time_s=tl / fc)
                finite = np.nan_to_num(dl, nan=float(np.nanmin(dl)))
                peaks, _ = find_peaks(finite, prominence=0.5 * (np.nanmax(dl) - np.nanmedian(dl)))
                r.points("diagnosis/peaks", dl[peaks], angle_rev=tl[peaks], time_s=tl[peaks] / fc, name="peaks")
            arts["distance"] = distance
            r.text(
                "diagnosis/localization",
                f"localised **{distance.attrs['component']}** (confidence {float(distance.attrs['confidence']):.2f}; "
                f"true: {distance.attrs['true_fault_location']})\n\n{distance.attrs['decided_by']}",
            )
        r.provenance(arts)
        return dict(r.counts)

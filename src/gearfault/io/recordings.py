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

from gearfault.core.atomic import temporary_path
from gearfault.core.errors import ArtefactError
from gearfault.io.codecs.diagnosis import DistanceArtefact, LocalizationArtefact
from gearfault.io.codecs.dynamics import SPUR_RESPONSES, PlanetaryCaseArtefact, SpurCaseArtefact
from gearfault.io.codecs.fstar import FstarModelArtefact, OrderGridArtefact, PsdArtefact
from gearfault.io.codecs.measured import CwtArtefact, RecordingArtefact, TsaArtefact

#: Rerun application id of every recording.
APPLICATION_ID = "gearfault"
_MDEG = 360_000


def angle_index(angle_rev: np.ndarray) -> np.ndarray:
    """Carrier angle as the integer millidegrees of the ``carrier_angle`` timeline.

    Parameters
    ----------
    angle_rev : ndarray
        Carrier angle [rev].

    Returns
    -------
    ndarray of int64
        The angle in millidegrees (360 000 per revolution), rounded.
    """
    return np.round(np.asarray(angle_rev, dtype=float) * _MDEG).astype(np.int64)


class Recorder:
    """One ``.rrd`` file, written atomically: use as a context manager.

    The stream saves to a temporary file beside ``path``; leaving the ``with`` block flushes it and renames it
    over ``path``, or deletes it if the block raised. Log time and ticks are disabled, so the only timelines are
    the ones the data give (``time``, ``carrier_angle``).

    Parameters
    ----------
    case : str
        The recording's name, and the recording id ``gearfault-<case>``.
    path : str or pathlib.Path
        The ``.rrd`` file to write.
    blueprint : rerun.blueprint.Blueprint, optional
        The default blueprint stored with the recording.

    Attributes
    ----------
    rec : rerun.RecordingStream
        The open stream.
    counts : dict of str to int
        Entity path -> how many rows (samples, points or map cells) were sent to it.
    """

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
        """One or several scalar series on the time and/or carrier-angle timeline.

        Parameters
        ----------
        entity : str
            Entity path.
        values : ndarray, shape (n,) or (n, k)
            The series (k series side by side), in their own units.
        time_s : ndarray, shape (n,), optional
            Time of each row [s] (the ``time`` timeline).
        angle_rev : ndarray, shape (n,), optional
            Carrier angle of each row [rev] (the ``carrier_angle`` timeline, see :func:`angle_index`).
        names : sequence of str, optional
            A legend name per series, logged as static ``SeriesLines``.

        Raises
        ------
        ArtefactError
            If neither ``time_s`` nor ``angle_rev`` is given.
        """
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
        """Marked points (e.g. the distance's peaks) on the carrier-angle and time timelines; none is a no-op.

        Parameters
        ----------
        entity : str
            Entity path.
        values : ndarray, shape (n,)
            The points' values.
        angle_rev : ndarray, shape (n,)
            Carrier angle of each point [rev].
        time_s : ndarray, shape (n,)
            Time of each point [s].
        name : str
            Legend name of the points.
        """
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
        """A static 2-D map as a ``Tensor`` (first axis frequency-like: flipped so that low values sit at the
        bottom).

        NaN cells are drawn at the map's smallest finite value; the value range is that of the finite cells.

        Parameters
        ----------
        entity : str
            Entity path.
        data : ndarray, shape (n_rows, n_columns)
            The map (stored as float32), row 0 the lowest frequency-like value.
        dim_names : sequence of str
            The two axes' names.
        flip_first : bool
            Reverse the first axis (default True), so that row 0 is drawn at the bottom.
        """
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
        """A static markdown document.

        Parameters
        ----------
        entity : str
            Entity path.
        markdown : str
            The document.
        """
        self.rec.log(entity, rr.TextDocument(markdown, media_type=rr.MediaType.MARKDOWN), static=True)
        self.counts[entity] = 1

    def provenance(self, artefacts: Mapping[str, Any]) -> None:
        """Each artefact record's provenance as a recording property (with its errata and whether it is synthetic),
        and one markdown summary at ``provenance``.

        Parameters
        ----------
        artefacts : mapping of str to record
            Property name -> a codec record (its ``provenance``, ``synthetic`` or ``context.synthetic``, and
            ``errata`` are read where present).
        """
        lines = [f"# {self.case}", "", "| artefact | schema | config sha256 | git commit |", "|---|---|---|---|"]
        for name, record in artefacts.items():
            vals = record.provenance.as_dict() if record.provenance is not None else {}
            synthetic = getattr(record, "synthetic", getattr(getattr(record, "context", None), "synthetic", None))
            if synthetic is not None:
                vals["synthetic"] = str(int(synthetic))
            if getattr(record, "errata", ""):
                vals["errata"] = str(record.errata)
            if vals:
                self.rec.send_property(name, rr.AnyValues(**vals))
            lines.append(
                f"| {name} | {vals.get('gearfault_schema', '')} | {vals.get('config_sha256', '')[:12]} | "
                f"{vals.get('git_commit', '')} |"
            )
        synthetic = any(
            bool(getattr(r, "synthetic", getattr(getattr(r, "context", None), "synthetic", False)))
            for r in artefacts.values()
        )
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
    """The default blueprint of a spur-case recording.

    Returns
    -------
    rerun.blueprint.Blueprint
        A responses tab (bearing and pitch accelerations; mesh force, deflection, stiffness) and the provenance.
    """
    return _responses_blueprint(
        ("/spur/acceleration", "bearing and pitch accelerations"), ("/spur/mesh", "mesh force, deflection, stiffness")
    )


def record_spur(c: SpurCaseArtefact, path: str | Path, case: str) -> dict[str, int]:
    """Record the responses of one spur-pair case (thesis Figs 3.24-3.38).

    Parameters
    ----------
    c : SpurCaseArtefact
        The case: its bearing accelerations, mesh force, deflection, stiffness, transmission error and contact
        state go on the ``time`` timeline.
    path : str or pathlib.Path
        The ``.rrd`` file.
    case : str
        The recording's name.

    Returns
    -------
    dict of str to int
        Entity path -> rows sent (:attr:`Recorder.counts`).
    """
    t = c.time_s
    with Recorder(case, path, spur_blueprint()) as r:
        for name in ("pinion_bearing_acceleration", "gear_bearing_acceleration"):
            r.series(f"spur/acceleration/{name}", c.responses[name], time_s=t)
        for name in ("mesh_force", "mesh_deflection", "mesh_stiffness", "transmission_error"):
            if name in SPUR_RESPONSES:
                r.series(f"spur/mesh/{name}", c.responses[name], time_s=t)
        r.series("spur/mesh/contact_state", c.contact_state, time_s=t)
        r.provenance({"spur_case": c})
        return dict(r.counts)


def planetary_blueprint() -> rrb.Blueprint:
    """The default blueprint of a planetary-simulation recording.

    Returns
    -------
    rerun.blueprint.Blueprint
        A responses tab (every DOF's acceleration, the mesh stiffnesses) and the provenance.
    """
    return _responses_blueprint(
        ("/planetary/acceleration", "accelerations of every DOF"), ("/planetary/mesh_stiffness", "mesh stiffnesses")
    )


def record_planetary(c: PlanetaryCaseArtefact, path: str | Path, case: str) -> dict[str, int]:
    """Record the responses of one planetary simulation (thesis Figs 3.43-3.72).

    Parameters
    ----------
    c : PlanetaryCaseArtefact
        The simulation: every DOF's acceleration (named by its DOF label) and every mesh stiffness, on the
        ``time`` timeline.
    path : str or pathlib.Path
        Where the recording is written (an ``.rrd`` file).
    case : str
        Its name in Rerun.

    Returns
    -------
    dict of str to int
        Entity path -> rows sent.
    """
    t = c.time_s
    with Recorder(case, path, planetary_blueprint()) as r:
        r.series("planetary/acceleration", c.acceleration.T, time_s=t, names=[str(d) for d in c.dof])
        r.series("planetary/mesh_stiffness", c.mesh_stiffness_n_m.T, time_s=t, names=[str(m) for m in c.mesh])
        r.provenance({"planetary_case": c})
        return dict(r.counts)


def measured_blueprint(with_distance: bool) -> rrb.Blueprint:
    """The default blueprint of a measured-condition recording.

    Parameters
    ----------
    with_distance : bool
        Add the tab of the AR(infinity) distance and the localisation.

    Returns
    -------
    rerun.blueprint.Blueprint
        Tabs: overview (record, TSA, CWT and PSD maps), FS-TAR model (BIC surface, a_i, sigma2, frozen
        frequencies), optionally the distance, and the provenance.
    """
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
    rig: RecordingArtefact,
    tsa: TsaArtefact,
    cwt: CwtArtefact,
    grid: OrderGridArtefact,
    model: FstarModelArtefact,
    psd: PsdArtefact,
    distance: DistanceArtefact | None = None,
    localization: LocalizationArtefact | None = None,
    max_raw_samples: int = 1 << 20,
) -> dict[str, int]:
    """Record one condition of the measured-data path from its artefacts (thesis chapters 4-7).

    The averages and distances go on both timelines: the carrier angle, and the nominal time angle / f_c, with
    f_c the TSA's mean carrier speed [Hz] (if that is zero, the record's nominal carrier speed from its labels,
    else 1 Hz).

    Parameters
    ----------
    case : str
        The recording's name.
    path : str or pathlib.Path
        The ``.rrd`` file.
    rig : RecordingArtefact
        The condition's record (its signal, decimated to at most ``max_raw_samples`` samples).
    tsa : TsaArtefact
        Its one-revolution and hunting-period carrier TSA.
    cwt : CwtArtefact
        Its scalogram.
    grid : OrderGridArtefact
        Its BIC surface.
    model : FstarModelArtefact
        Its FS-TAR model: a_i, sigma2 and the frozen natural frequencies.
    psd : PsdArtefact
        Its frozen-time PSD map.
    distance : DistanceArtefact, optional
        Its AR(infinity) distance from the reference, with the peaks of the long-record distance marked.
    localization : LocalizationArtefact, optional
        The localisation table; the condition's row is shown as text when it has one (read only with
        ``distance``).
    max_raw_samples : int
        Most samples of the raw record sent (default 2**20).

    Returns
    -------
    dict of str to int
        Entity path -> rows sent.
    """
    from scipy.signal import find_peaks

    with Recorder(case, path, measured_blueprint(distance is not None)) as r:
        x = rig.signal.astype(np.float32)
        t = rig.time_s
        step = max(1, int(np.ceil(x.size / max_raw_samples)))
        r.series("rig/acceleration", x[::step], time_s=t[::step])
        # angle-domain averages on both timelines: the carrier angle, and the nominal time at the mean speed
        fc = tsa.mean_carrier_speed_hz or rig.carrier_speed_hz or 1.0
        a1, al = tsa.one_rev.angle_rev, tsa.long.angle_rev
        r.series("tsa/one_revolution", tsa.one_rev.average, angle_rev=a1, time_s=a1 / fc)
        r.series("tsa/hunting_period", tsa.long.average, angle_rev=al, time_s=al / fc)
        order = np.argsort(cwt.frequency_hz)[
            ::-1
        ]  # high frequencies first, so that the flip puts low ones at the bottom
        r.map("cwt/scalogram", cwt.magnitude[order][::-1], dim_names=["frequency", "time"])
        r.map("fstar/bic", grid.bic.T, dim_names=["basis size pa (1 at the bottom)", "AR order na"])
        r.map("fstar/psd", psd.psd_db.T, dim_names=["frequency", "time"])
        tm = model.time_s
        r.series("fstar/a", model.a.T, time_s=tm, names=[f"a{i}" for i in range(1, model.na + 1)])
        r.series("fstar/sigma2", model.sigma2, time_s=tm)
        r.series("fstar/frozen_frequency", model.frozen_frequency_hz, time_s=model.time_mode_s)
        arts: dict[str, Any] = {"rig": rig, "tsa": tsa, "cwt": cwt, "order_grid": grid, "model": model, "psd": psd}
        if distance is not None:
            tau = distance.tau
            r.series("diagnosis/distance_one_revolution", distance.distance, angle_rev=tau, time_s=tau / fc)
            if distance.distance_long is not None:
                tl, dl = distance.tau_long, distance.distance_long
                r.series("diagnosis/distance_hunting_period", dl, angle_rev=tl, time_s=tl / fc)
                finite = np.nan_to_num(dl, nan=float(np.nanmin(dl)))
                peaks, _ = find_peaks(finite, prominence=0.5 * (np.nanmax(dl) - np.nanmedian(dl)))
                r.points("diagnosis/peaks", dl[peaks], angle_rev=tl[peaks], time_s=tl[peaks] / fc, name="peaks")
            arts["distance"] = distance
            row = localization.row(distance.condition) if localization is not None else None
            if localization is not None and row is not None:
                arts["localization"] = localization
                r.text(
                    "diagnosis/localization",
                    f"localised **{localization.component[row]}** (confidence "
                    f"{float(localization.confidence[row]):.2f}; true: {distance.true_fault_location})\n\n"
                    f"{localization.decided_by[row]}",
                )
        r.provenance(arts)
        return dict(r.counts)

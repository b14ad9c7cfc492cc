"""The phased, time-varying mesh stiffness that drives both planetary models (thesis section 3.2.2).

Mesh stiffness comes from the gear geometry (:mod:`gearfault.gears.mesh_line`, Kuang & Yang teeth in series with
Hertz contact), scaled to the models' mean mesh stiffnesses, with the phases of Parker & Lin (2004): planet n's sun
mesh is the sun curve delayed by its angle in the sun's sense of rotation (so gamma_sn follows), and its ring mesh
is the ring curve delayed by gamma_rn + gamma_rs. A root crack on a sun tooth reduces the sun-mesh stiffness of
whichever planet that tooth meets; the contacts follow from the relative rotation of sun and carrier, one every
1/(N |f_s - f_c|) (eqs 3.73-3.77 corrected, docs/ERRATA.md E-DY-11).

:class:`PlanetaryMeshExcitation` holds the tables of every mesh; :func:`validate_planetary_model` is the check both
models (:mod:`~gearfault.dynamics.planetary_rotational`, :mod:`~gearfault.dynamics.planetary_nonlinear`) make of
their gear set, operating point and cracks.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING, Literal

import numpy as np

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import require_choice, require_int, require_non_negative, require_positive
from gearfault.gears.kinematics import KinematicsResult, kinematics
from gearfault.gears.mesh_line import planetary_mesh_line
from gearfault.gears.mesh_stiffness import (
    ToothCrack,
    ToothFault,
    faulty_pair_stiffness,
    mesh_stiffness_curve,
    pair_stiffness,
)
from gearfault.gears.phasing import mesh_phasing
from gearfault.gears.planetary import PlanetaryGearSet

if TYPE_CHECKING:
    from gearfault.dynamics.planetary_nonlinear import NonlinearPlanetaryModel
    from gearfault.dynamics.planetary_rotational import RotationalPlanetaryModel

StiffnessForm = Literal["geometry", "fourier"]
PlanetFlanks = Literal["sun", "ring", "both"]


def pitch_referenced_curve(line, *, points_per_mesh: int, fault: ToothFault | None = None) -> tuple[FloatArray, int]:  # type: ignore[no-untyped-def]
    """Mesh stiffness over one revolution of gear 1 with angle 0 at tooth 0's pitch-point contact.

    Parameters
    ----------
    line : MeshLine
        The mesh (:class:`~gearfault.gears.mesh_line.MeshLine`); gear 1 is the one whose revolution the table spans.
    points_per_mesh : int
        Table points per mesh period (>= 16).
    fault : ToothCrack, SurfaceDamage or MissingTooth, optional
        A local fault on one tooth of gear 1.

    Returns
    -------
    stiffness : ndarray, shape (Z_1 * points_per_mesh,)
        :func:`~gearfault.gears.mesh_stiffness.mesh_stiffness_curve` rolled so that index 0 is tooth 0's pitch-point
        contact, at equal steps of gear 1's angle [N/m].
    n_periods : int
        The number of mesh periods the table spans, gear 1's tooth count Z_1.

    Raises
    ------
    InputError
        From :func:`~gearfault.gears.mesh_stiffness.mesh_stiffness_curve`: ``points_per_mesh`` below 16, or a fault
        on a tooth that gear 1 does not have.
    """
    curve = mesh_stiffness_curve(line, points_per_mesh=points_per_mesh, fault=fault)
    shift = (line.pitch_point_m - line.contact_start_m) / line.base_radius(1)  # rad of gear 1
    n = curve.stiffness_n_m.size
    k = np.roll(curve.stiffness_n_m, -round(shift / (2 * math.pi) * n))
    return k, line.n_teeth_pinion


def gear_tooth_ratio(line, fault: ToothFault, *, gear: int, points_per_mesh: int) -> FloatArray:  # type: ignore[no-untyped-def]
    """Faulty over healthy mesh stiffness over one tooth cycle of ``gear``, index 0 at the faulty tooth's pitch point.

    Over Z_g mesh periods (one revolution of gear ``gear`` relative to the mesh) each tooth of that gear is in
    contact once; the faulty tooth's pair is replaced by :func:`~gearfault.gears.mesh_stiffness.faulty_pair_stiffness`
    and every other pair kept. The mesh count runs with the contact (from the start of the path of contact to its
    end), so the ratio multiplies a pitch-referenced table of the mesh directly.

    Parameters
    ----------
    line : MeshLine
        The mesh.
    fault : ToothCrack, SurfaceDamage or MissingTooth
        The fault; its ``tooth`` is taken as tooth 0 of the cycle.
    gear : {1, 2}
        The gear that carries the faulty tooth.
    points_per_mesh : int
        Points per mesh period (>= 16).

    Returns
    -------
    ndarray, shape (Z_g * points_per_mesh,)
        k_faulty / k_healthy [-]; 1 wherever the faulty tooth is out of contact.

    Raises
    ------
    InputError
        From :func:`~gearfault.gears.mesh_stiffness.faulty_pair_stiffness` (a crack on gear 2, damage wider than the
        face) or for ``points_per_mesh`` below 16.
    """
    ppm = require_int(points_per_mesh, "points_per_mesh", minimum=16)
    z = line.n_teeth_pinion if gear == 1 else line.n_teeth_gear
    m = np.arange(z * ppm) / ppm  # mesh periods since the faulty tooth's pitch-point contact
    p_b = line.base_pitch_m

    def position(count: FloatArray) -> FloatArray:
        return line.pitch_point_m + p_b * ((count + z / 2) % z - z / 2)

    def engaged(s: FloatArray) -> np.ndarray:
        return (s >= line.contact_start_m - 1e-15) & (s < line.contact_end_m)

    healthy = np.zeros(m.size)
    for j in range(z):
        s = position(m - j)
        on = engaged(s)
        healthy[on] += pair_stiffness(line, s[on])
    s0 = position(m)
    on0 = engaged(s0)
    faulty = healthy.copy()
    faulty[on0] += faulty_pair_stiffness(line, s0[on0], fault, gear=gear) - pair_stiffness(line, s0[on0])
    return faulty / healthy


@dataclass(frozen=True)
class PlanetaryMeshExcitation:
    """The time-varying mesh stiffness of every sun-planet and ring-planet mesh, phased as Parker & Lin (2004)
    prescribe, with an optional local fault on a sun, planet or ring tooth: what drives both planetary models.

    Mesh stiffness comes from the gear geometry (:mod:`gearfault.gears.mesh_line`, Kuang & Yang teeth in series
    with Hertz contact), scaled to the mean mesh stiffnesses. Planet n's sun mesh is the sun curve delayed by its
    angle in the sun's sense of rotation (so gamma_sn follows), and its ring mesh is the ring curve delayed by
    gamma_rn + gamma_rs. A fault on a sun tooth changes the sun-mesh stiffness of whichever planet that tooth meets
    (once per sun revolution relative to the carrier, Z_s mesh periods); one on a planet tooth changes that planet's
    sun mesh, ring mesh or both (``planet_fault_flanks``; once per planet revolution, Z_p mesh periods, the ring-side
    contact half a planet revolution after the sun-side one, snapped to the nearest pitch-point contact); one on a
    ring tooth changes the ring mesh of each planet that passes it (once per carrier revolution, Z_r mesh periods).

    Parameters
    ----------
    gearset : PlanetaryGearSet
        Ring fixed, sun input.
    mean_stiffness_sun_n_m : float
        Mean sun-planet mesh stiffness the sun curve is scaled to [N/m].
    mean_stiffness_ring_n_m : float
        Mean ring-planet mesh stiffness the ring curve is scaled to [N/m].
    sun_speed_hz : float
        Sun speed [Hz].
    sun_fault : ToothCrack, SurfaceDamage or MissingTooth, optional
        Fault on a sun tooth (``tooth`` counts the sun's teeth).
    planet_fault : ToothCrack, SurfaceDamage or MissingTooth, optional
        Fault on a tooth of planet ``faulty_planet``.
    faulty_planet : int
        Zero-based index of the faulty planet.
    stiffness_form : {"geometry", "fourier"}
        The geometric stiffness, or its Fourier series with ``n_harmonics`` terms (thesis's 15).
    n_harmonics : int
        Mesh harmonics kept by the "fourier" form (besides the mean); unused by "geometry".
    points_per_mesh : int
        Table resolution per mesh period.
    face_width_m : float
        Face width for the tooth-stiffness shape [m].
    constant : bool
        Every mesh at its mean stiffness (for validations).
    ring_fault : SurfaceDamage or MissingTooth, optional
        Fault on a ring tooth (a root crack is modelled on external teeth only).
    planet_fault_flanks : {"sun", "ring", "both"}
        Which of the planet tooth's contacts the planet fault changes: the flank that meshes with the sun (the
        thesis's planet crack, section 3.2.3), the one that meshes with the ring, or both (a missing tooth, a crack
        through the tooth, damage on both flanks).
    max_mesh_periods : int, optional
        Cap on the tables' length in mesh periods. They span lcm(Z_s, Z_p) mesh periods (times Z_r with a ring
        fault) and repeat; a caller that integrates a shorter time can cap them, and they then hold the first
        ``max_mesh_periods`` mesh periods only.
    """

    gearset: PlanetaryGearSet
    mean_stiffness_sun_n_m: float
    mean_stiffness_ring_n_m: float
    sun_speed_hz: float = 6.0
    sun_fault: ToothFault | None = None
    planet_fault: ToothFault | None = None
    faulty_planet: int = 0
    stiffness_form: StiffnessForm = "geometry"
    n_harmonics: int = 15
    points_per_mesh: int = 64
    face_width_m: float = 0.02
    constant: bool = False
    ring_fault: ToothFault | None = None
    planet_fault_flanks: PlanetFlanks = "sun"
    max_mesh_periods: int | None = None

    def __post_init__(self) -> None:
        require_choice(self.planet_fault_flanks, ("sun", "ring", "both"), "planet_fault_flanks")
        if self.max_mesh_periods is not None:
            require_int(self.max_mesh_periods, "max_mesh_periods", minimum=1)
        if isinstance(self.ring_fault, ToothCrack):
            raise InputError(
                "ring_fault: a root crack is modelled on external teeth only; use SurfaceDamage or MissingTooth"
            )

    @classmethod
    def of_model(cls, model: RotationalPlanetaryModel | NonlinearPlanetaryModel, **form) -> PlanetaryMeshExcitation:
        """The excitation of a planetary model's meshes: its gear set, mean stiffnesses, speed and faults.

        Parameters
        ----------
        model : RotationalPlanetaryModel or NonlinearPlanetaryModel
            The model whose meshes are excited.
        **form
            ``stiffness_form``, ``n_harmonics``, ``constant``, ``ring_fault``, ``planet_fault_flanks`` or
            ``max_mesh_periods``, as in the class's parameters.

        Returns
        -------
        PlanetaryMeshExcitation
            The excitation the model integrates against.
        """
        return cls(
            model.gearset,
            model.params.mesh_stiffness_sun_n_m,
            model.params.mesh_stiffness_ring_n_m,
            sun_speed_hz=model.sun_speed_hz,
            sun_fault=model.sun_fault,
            planet_fault=model.planet_fault,
            faulty_planet=model.faulty_planet,
            points_per_mesh=model.points_per_mesh,
            face_width_m=model.face_width_m,
            **form,
        )

    @property
    def kin(self) -> KinematicsResult:
        """Kinematics at the sun speed."""
        return kinematics(self.gearset, sun_speed_hz=self.sun_speed_hz)

    @property
    def mesh_labels(self) -> tuple[str, ...]:
        """``sun_planet1`` .. ``sun_planetN``, ``ring_planet1`` .. ``ring_planetN`` (the tables' rows)."""
        n = self.gearset.n_planets
        return (*(f"sun_planet{i + 1}" for i in range(n)), *(f"ring_planet{i + 1}" for i in range(n)))

    @cached_property
    def tables(self) -> tuple[FloatArray, float]:
        """Tables k_j(t) of every mesh, repeating after their length, and their time step (s).

        They span lcm(Z_s, Z_p) mesh periods, times Z_r with a ring fault (at most ``max_mesh_periods``). Rows
        0..N-1 are the sun meshes, N..2N-1 the ring meshes; t = 0 is a pitch-point contact of planet 1's sun mesh.
        Computed once per excitation; the arrays are read-only.
        """
        tab, dt = self._tables()
        if self.constant:
            tab = np.repeat(tab.mean(axis=1, keepdims=True), tab.shape[1], axis=1)
        tab.setflags(write=False)
        return tab, dt

    def at(self, time_s: FloatArray) -> FloatArray:
        """Every mesh's stiffness at ``time_s`` (linear interpolation in the periodic tables; N/m).

        Parameters
        ----------
        time_s : ndarray, shape (n,)
            Times [s]; the tables repeat, so any time is valid.

        Returns
        -------
        ndarray, shape (2 N, n)
            Stiffness of each mesh (rows as :attr:`mesh_labels`) at each time [N/m].
        """
        tables, dt = self.tables
        t = np.asarray(time_s, dtype=float)
        p = tables.shape[1]
        return np.array([np.interp((t / dt) % p, np.arange(p + 1), np.append(tab, tab[0])) for tab in tables])

    def _tables(self) -> tuple[FloatArray, float]:
        g, k = self.gearset, self.kin
        ppm = self.points_per_mesh
        n, zs, zp, zr = g.n_planets, g.n_teeth_sun, g.n_teeth_planet, g.n_teeth_ring
        period = math.lcm(zs, zp) * (zr // math.gcd(math.lcm(zs, zp), zr) if self.ring_fault is not None else 1)
        if self.max_mesh_periods is not None:
            period = min(period, self.max_mesh_periods)
        p_len = period * ppm
        sun_line = planetary_mesh_line(g, "sun_planet", face_width_m=self.face_width_m)
        ring_line = planetary_mesh_line(g, "planet_ring", face_width_m=self.face_width_m)
        healthy_sun, _ = pitch_referenced_curve(sun_line, points_per_mesh=ppm)
        scale_sun = self.mean_stiffness_sun_n_m / healthy_sun.mean()
        sun_curve = pitch_referenced_curve(sun_line, points_per_mesh=ppm, fault=self.sun_fault)[0] * scale_sun
        ring_curve, _ = pitch_referenced_curve(ring_line, points_per_mesh=ppm)
        ring_period = ring_curve[:ppm] * (self.mean_stiffness_ring_n_m / ring_curve[:ppm].mean())
        sun_side = self.planet_fault is not None and self.planet_fault_flanks in ("sun", "both")
        ring_side = self.planet_fault is not None and self.planet_fault_flanks in ("ring", "both")
        planet_ratio = ring_side_ratio = ring_tooth_ratio = None
        if sun_side:
            pl_line = planetary_mesh_line(g, "planet_sun", face_width_m=self.face_width_m)
            healthy_pl, _ = pitch_referenced_curve(pl_line, points_per_mesh=ppm)
            faulty_pl, _ = pitch_referenced_curve(pl_line, points_per_mesh=ppm, fault=self.planet_fault)
            # Contact runs from the planet tip to its root while the sun drives: reverse the planet's angle.
            # The fault enters as the faulty/healthy ratio of the planet-referenced curve, applied to the
            # sun-referenced curve, so that nothing but the fault differs from the healthy mesh.
            planet_ratio = np.roll(faulty_pl[::-1], 1) / np.roll(healthy_pl[::-1], 1)
        if ring_side:
            # The planet drives the ring: the contact runs with the planet's angle.
            ring_side_ratio = gear_tooth_ratio(ring_line, self.planet_fault, gear=1, points_per_mesh=ppm)
        if self.ring_fault is not None:
            ring_tooth_ratio = gear_tooth_ratio(ring_line, self.ring_fault, gear=2, points_per_mesh=ppm)
        if self.stiffness_form == "fourier":
            sun_curve = _fourier_resample(sun_curve, self.n_harmonics, zs)
            ring_period = _fourier_resample(ring_period, self.n_harmonics, 1)
        phases = mesh_phasing(g)
        rn_hat = phases.gamma_rn_hat
        s_dir = 1.0 if k.sun_speed_hz - k.carrier_speed_hz > 0 else -1.0
        tables = np.empty((2 * n, p_len))
        idx = np.arange(p_len, dtype=float)

        def sample(curve: FloatArray, shift_pts: float) -> FloatArray:
            c = np.append(curve, curve[0])
            return np.interp((idx - shift_pts) % curve.size, np.arange(curve.size + 1), c)

        ring_passes = _ring_tooth_passes(g, rn_hat) if ring_tooth_ratio is not None else None
        for i, psi in enumerate(g.planet_angles):
            # Sun mesh of planet i: the sun curve at the sun angle |w_rel| t - s_dir psi_i (gamma_sn follows).
            shift_i = s_dir * psi / (2 * math.pi) * zs * ppm
            tables[i] = sample(sun_curve, shift_i)
            # Ring mesh of planet i: delayed by gamma_rn_hat = gamma_rn + gamma_rs^(1) mesh periods.
            tables[n + i] = sample(ring_period, rn_hat[i] * ppm)
            if i == self.faulty_planet:
                # tooth 0 of the faulty planet meets the sun at planet i's first sun-mesh pitch point (t >= 0)
                t_sun = (shift_i / ppm) % 1.0
                if planet_ratio is not None:
                    tables[i] = tables[i] * sample(planet_ratio, t_sun * ppm)
                if ring_side_ratio is not None:
                    # and the ring half a planet revolution later, less half a tooth: the nearest ring pitch point
                    t_ring = rn_hat[i] + round(t_sun + zp / 2 - 0.5 - rn_hat[i])
                    tables[n + i] = tables[n + i] * sample(ring_side_ratio, t_ring * ppm)
            if ring_passes is not None:
                tables[n + i] = tables[n + i] * sample(ring_tooth_ratio, ring_passes[i] * ppm)
        return tables, k.mesh_period_s / ppm


def _ring_tooth_passes(g: PlanetaryGearSet, rn_hat: tuple[float, ...]) -> list[float]:
    """Mesh count at which each planet's ring mesh meets ring tooth 0 (planet 1 at its first ring pitch point).

    The planets pass a ring tooth in turn, one every (angle between them) Z_r / 2 pi mesh periods; the sense in
    which the angles count is the one that agrees with the ring-mesh phases gamma_rn_hat.
    """
    zr = g.n_teeth_ring
    for sense in (1.0, -1.0):
        passes = [rn_hat[0] + ((sense * psi / (2 * math.pi)) % 1.0) * zr for psi in g.planet_angles]
        if all(abs((p - r + 0.5) % 1.0 - 0.5) < 1e-6 for p, r in zip(passes, rn_hat, strict=True)):
            return passes
    raise InputError(
        f"gear set {g.name!r}: its ring-mesh phases {rn_hat} do not follow from its planet angles; a ring-tooth "
        "fault needs planets whose ring meshes are phased by their angles"
    )


def validate_planetary_model(model: RotationalPlanetaryModel | NonlinearPlanetaryModel) -> None:
    """The checks both planetary models make of their gear set, operating point and tooth faults.

    Parameters
    ----------
    model : RotationalPlanetaryModel or NonlinearPlanetaryModel
        The model to check.

    Raises
    ------
    InputError
        Naming the field, its value and what would be valid: unless the ring is fixed and the sun is the input,
        ``params.n_planets`` matches the gear set, the sun speed is positive, the input torque is >= 0,
        ``points_per_mesh`` is an integer >= 16, each fault's tooth exists on its gear and ``faulty_planet`` is a
        planet's index.
    """
    g = model.gearset
    if g.fixed_member != "ring" or g.input_member != "sun":
        raise InputError(
            f"gear set {g.name!r}: the planetary models need the ring fixed and the sun as input "
            f"(got fixed {g.fixed_member!r}, input {g.input_member!r})"
        )
    if model.params.n_planets != g.n_planets:
        raise InputError(f"params.n_planets = {model.params.n_planets}: the gear set has {g.n_planets} planets")
    require_positive(model.sun_speed_hz, "sun_speed_hz")
    require_non_negative(model.input_torque_n_m, "input_torque_n_m")
    require_int(model.points_per_mesh, "points_per_mesh", minimum=16)
    for member, teeth in (("sun", g.n_teeth_sun), ("planet", g.n_teeth_planet), ("ring", g.n_teeth_ring)):
        fault = getattr(model, f"{member}_fault", None)
        if fault is not None and fault.tooth >= teeth:
            raise InputError(
                f"{member}_fault.tooth = {fault.tooth}: must be below the {member}'s tooth count {teeth} "
                "(faulty tooth index)"
            )
    require_int(model.faulty_planet, "faulty_planet", minimum=0)
    if model.faulty_planet >= g.n_planets:
        raise InputError(f"faulty_planet = {model.faulty_planet}: must be below n_planets = {g.n_planets}")


def _fourier_resample(table: FloatArray, n_harmonics: int, n_periods: int) -> FloatArray:
    """Keep the mean and the first n_harmonics mesh harmonics of a table spanning n_periods mesh periods
    (for a cracked table, the lines in between too: its fault repeats once per table)."""
    c = np.fft.rfft(table)
    keep = np.zeros_like(c)
    limit = n_harmonics * n_periods
    keep[: limit + 1] = c[: limit + 1]
    return np.fft.irfft(keep, n=table.size)

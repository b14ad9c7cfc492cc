"""Modal analysis of linear lumped models and classification of the modes.

Lin & Parker (1999) show that an equally spaced planetary set has exactly three
kinds of modes:

- **rotational** (multiplicity 1): the central members rotate and do not translate;
- **translational** (multiplicity 2): the central members translate and do not rotate;
- **planet** (multiplicity N - 3): the central members do not move at all.

:func:`modal_analysis` classifies each mode from its shape, not from its multiplicity.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, Protocol

import numpy as np
import scipy.linalg

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray

ModeType = Literal["rotational", "translational", "planet"]


class LinearModel(Protocol):
    """Anything with mass and stiffness matrices and DOF labels."""

    @property
    def dof_labels(self) -> tuple[str, ...]:  # pragma: no cover
        """Labels ``"<member>.<coordinate>"`` of the DOFs, in the matrices' order."""
        ...

    def mass_matrix(self) -> FloatArray:  # pragma: no cover
        """Mass matrix M.

        Returns
        -------
        ndarray, shape (n_dof, n_dof)
            Symmetric positive definite mass matrix (e.g. [kg]).
        """
        ...

    def stiffness_matrix(self) -> FloatArray:  # pragma: no cover
        """Stiffness matrix K.

        Returns
        -------
        ndarray, shape (n_dof, n_dof)
            Symmetric positive semi-definite stiffness matrix (e.g. [N/m]).
        """
        ...


@dataclass(frozen=True)
class ModalResult:
    """Natural frequencies and mass-normalised mode shapes, sorted by frequency.

    Attributes
    ----------
    frequencies_hz : ndarray of float, shape (n_modes,)
        Undamped natural frequencies [Hz], ascending; rigid-body modes are exactly 0.
    shapes : ndarray of float, shape (n_dof, n_modes)
        Mass-normalised mode shapes, ``shapes.T @ M @ shapes = I`` (1/sqrt(kg) for M in kg), each signed so that
        its largest entry is positive.
    mode_type : tuple of str, length n_modes
        "rotational", "translational" or "planet", from the shapes (:func:`classify_modes`; "mixed" for a shape
        that fits none).
    multiplicity : ndarray of int, shape (n_modes,)
        Number of modes sharing each mode's frequency (relative tolerance 1e-6).
    dof_labels : tuple of str
        Labels of the rows of ``shapes``.
    """

    frequencies_hz: FloatArray
    shapes: FloatArray
    mode_type: tuple[str, ...]
    multiplicity: np.ndarray
    dof_labels: tuple[str, ...]

    def of_type(self, kind: ModeType) -> FloatArray:
        """Frequencies (Hz) of the modes of one type, each repeated mode listed once.

        Parameters
        ----------
        kind : {"rotational", "translational", "planet"}
            The mode type.

        Returns
        -------
        ndarray, shape (n,)
            The distinct frequencies of that type, ascending (relative tolerance 1e-6) [Hz]; empty if none.
        """
        freqs = [f for f, t in zip(self.frequencies_hz, self.mode_type, strict=True) if t == kind]
        return _distinct(np.asarray(freqs))


def _distinct(freqs: FloatArray, rtol: float = 1e-6) -> FloatArray:
    out: list[float] = []
    for f in np.sort(freqs):
        if not out or abs(f - out[-1]) > rtol * max(abs(f), 1.0):
            out.append(float(f))
    return np.asarray(out)


def _multiplicity(freqs: FloatArray, rtol: float) -> np.ndarray:
    mult = np.zeros(freqs.size, dtype=int)
    for i, f in enumerate(freqs):
        mult[i] = int(np.sum(np.abs(freqs - f) <= rtol * max(abs(f), 1.0)))
    return mult


def classify_modes(shapes: FloatArray, dof_labels: tuple[str, ...], *, tol: float = 1e-6) -> tuple[str, ...]:
    """Classify mode shapes as rotational, translational or planet modes.

    The test is on the shape: the largest central-member translation and
    rotation relative to the largest entry of the mode. Planet modes are
    tested first because they satisfy both other criteria.

    Parameters
    ----------
    shapes : ndarray, shape (n_dof, n_modes)
        Mode shapes, one per column.
    dof_labels : tuple of str
        Labels of the rows, ``"<member>.<coordinate>"``: members whose name starts with ``planet`` are planets, the
        others central members, with coordinates ``x``, ``y`` (translations) and ``u`` (rotation). The labels must
        include at least one central translation and one central rotation.
    tol : float
        Relative amplitude [-] below which a central member counts as still.

    Returns
    -------
    tuple of str, length n_modes
        "planet", "rotational", "translational", or "mixed" for a mode in which the central members both translate
        and rotate.
    """
    central = [i for i, lab in enumerate(dof_labels) if not lab.startswith("planet")]
    trans = [i for i in central if lab_coord(dof_labels[i]) in ("x", "y")]
    rot = [i for i in central if lab_coord(dof_labels[i]) == "u"]
    kinds = []
    for j in range(shapes.shape[1]):
        v = shapes[:, j]
        scale = np.max(np.abs(v))
        t = np.max(np.abs(v[trans])) / scale
        r = np.max(np.abs(v[rot])) / scale
        if t < tol and r < tol:
            kinds.append("planet")
        elif t < tol:
            kinds.append("rotational")
        elif r < tol:
            kinds.append("translational")
        else:
            kinds.append("mixed")
    return tuple(kinds)


def lab_coord(label: str) -> str:
    """Coordinate part of a DOF label: ``"sun.x" -> "x"``.

    Parameters
    ----------
    label : str
        A DOF label ``"<member>.<coordinate>"``.

    Returns
    -------
    str
        The text after the last dot (the whole label if it has none).
    """
    return label.rsplit(".", 1)[-1]


def modal_analysis(model: LinearModel, *, rtol_multiplicity: float = 1e-6) -> ModalResult:
    """Undamped modes of ``K phi = omega**2 M phi``.

    Parameters
    ----------
    model : LinearModel
        A model with ``mass_matrix()``, ``stiffness_matrix()`` and ``dof_labels``,
        for example :func:`~gearfault.dynamics.lin_parker.lin_parker_1999_example`.
    rtol_multiplicity : float
        Relative tolerance under which two frequencies count as one repeated one [-].

    Returns
    -------
    ModalResult
        Frequencies, mass-normalised shapes, their types and multiplicities, and the model's DOF labels.

    Raises
    ------
    InputError
        If the mass and stiffness matrices are not square and of one size, the stiffness matrix is not symmetric,
        or it is indefinite (a negative eigenvalue: an unstable model).

    Examples
    --------
    >>> from gearfault.dynamics.lin_parker import lin_parker_1999_example
    >>> res = modal_analysis(lin_parker_1999_example(3))
    >>> [round(float(f), 2) for f in res.of_type("rotational")]
    [0.0, 1475.75, 1930.35, 2658.32, 7462.8, 11775.27]
    """
    m = np.asarray(model.mass_matrix(), dtype=float)
    k = np.asarray(model.stiffness_matrix(), dtype=float)
    if m.shape != k.shape or m.ndim != 2 or m.shape[0] != m.shape[1]:
        raise InputError(f"mass matrix {m.shape} and stiffness matrix {k.shape} must be square and equal in size")
    if not np.allclose(k, k.T, rtol=0, atol=1e-9 * np.max(np.abs(k))):
        raise InputError("stiffness matrix is not symmetric: check the model assembly")
    lam, phi = scipy.linalg.eigh(k, m)
    scale = np.max(np.abs(lam))
    lam = np.where(np.abs(lam) < 1e-10 * scale, 0.0, lam)
    if np.any(lam < 0):
        raise InputError(f"stiffness matrix is indefinite (eigenvalue {lam.min():.3e}): the model is unstable")
    freqs = np.sqrt(lam) / (2 * np.pi)
    # Fix the sign of each shape so that its largest entry is positive (deterministic output).
    idx = np.argmax(np.abs(phi), axis=0)
    phi = phi * np.sign(phi[idx, np.arange(phi.shape[1])])
    labels = tuple(model.dof_labels)
    return ModalResult(
        frequencies_hz=freqs,
        shapes=phi,
        mode_type=classify_modes(phi, labels),
        multiplicity=_multiplicity(freqs, rtol_multiplicity),
        dof_labels=labels,
    )

"""Functional-series bases G_k[t] for FS-TAR/FS-TARMA coefficient and variance trajectories.

A basis is a family and a tuple of indices, so APD refinement can drop single functions. Every family is
evaluated on the normalised time tau = (t - 1)/(m - 1), t = 1..m, so models of records of slightly
different length compare on a common tau grid.

Families
--------
``thesis``
    Eq 7.1 exactly as printed: G_0 = 1, G_{2j-1} = sin(j pi tau), G_{2j} = cos(j pi tau). These are
    half-period harmonics: only even j are periodic over the record, and the family is not orthogonal
    on [0, 1] although section 5.1.1 calls it so (erratum E-TS-4).
``fourier``
    The periodic variant: G_0 = 1, G_{2j-1} = sin(2 pi j (t-1)/m), G_{2j} = cos(2 pi j (t-1)/m);
    orthogonal over the record, every function periodic over it (the TSA period).
``legendre``, ``chebyshev``
    Polynomials P_k(2 tau - 1), T_k(2 tau - 1).

>>> Basis.complete("thesis", 3).evaluate(5).round(3).tolist()[1]
[0.0, 0.707, 1.0, 0.707, 0.0]
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import scipy.special

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import require_choice, require_int

FAMILIES: tuple[str, ...] = ("thesis", "fourier", "legendre", "chebyshev")
MAX_INDEX = 4096


@dataclass(frozen=True)
class Basis:
    """A selection of functions of one family.

    Parameters
    ----------
    family : {"thesis", "fourier", "legendre", "chebyshev"}
        The family (:data:`FAMILIES`; see the module docstring).
    indices : tuple of int
        Function indices k of G_k, distinct, in [0, 4096) (:data:`MAX_INDEX`), in the order of the rows of
        :meth:`evaluate`.

    Raises
    ------
    InputError
        If the family is unknown, or ``indices`` is empty, repeats an index, or holds one that is not a
        non-negative integer below :data:`MAX_INDEX`.
    """

    family: str
    indices: tuple[int, ...]

    def __post_init__(self) -> None:
        require_choice(self.family, FAMILIES, "basis family")
        idx = tuple(int(require_int(i, "basis index", minimum=0)) for i in self.indices)
        if not idx:
            raise InputError(f"{self.family} basis: needs at least one function index")
        bad = [i for i in idx if i >= MAX_INDEX]
        if bad:
            raise InputError(f"{self.family} basis: index {bad[0]} out of range; indices must be in [0, {MAX_INDEX})")
        if len(set(idx)) != len(idx):
            raise InputError(f"{self.family} basis: indices {idx} repeat a function")
        object.__setattr__(self, "indices", idx)

    @classmethod
    def fourier_at(cls, cycles: Sequence[int]) -> Basis:
        """Periodic Fourier basis of G_0 and the sine/cosine pairs at the given cycles per record.

        Parameters
        ----------
        cycles : sequence of int
            Cycles j per record, whole and positive; repeats are dropped and the order does not matter.

        Returns
        -------
        Basis
            Family ``"fourier"`` with the indices 0 and, for each j in increasing order, 2j - 1 and 2j.

        Raises
        ------
        InputError
            If ``cycles`` is empty or its smallest value is below 1.
        """
        js = sorted({int(c) for c in cycles})
        if not js or js[0] < 1:
            raise InputError(f"cycles = {list(cycles)}: need whole, positive cycles per record")
        idx = [0]
        for j in js:
            idx += [2 * j - 1, 2 * j]
        return cls("fourier", tuple(idx))

    @classmethod
    def complete(cls, family: str, size: int) -> Basis:
        """The first ``size`` functions G_0..G_{size-1} (the complete subspaces of the order grid).

        Parameters
        ----------
        family : str
            One of :data:`FAMILIES`.
        size : int
            Number of functions, at least 1.

        Returns
        -------
        Basis
            ``Basis(family, (0, 1, ..., size - 1))``.

        Raises
        ------
        InputError
            If ``size`` is not an integer >= 1 or ``family`` is unknown.
        """
        return cls(family, tuple(range(require_int(size, "basis size", minimum=1))))

    @property
    def size(self) -> int:
        """Number of functions in the basis."""
        return len(self.indices)

    def without(self, index: int) -> Basis:
        """The same basis less one function (an APD removal).

        Parameters
        ----------
        index : int
            The function index to drop; one of :attr:`indices`.

        Returns
        -------
        Basis
            The same family with the other indices, in their order.

        Raises
        ------
        InputError
            If ``index`` is not in :attr:`indices`, or is the only one.
        """
        if index not in self.indices:
            raise InputError(f"{self.family} basis: index {index} is not in {self.indices}")
        return Basis(self.family, tuple(i for i in self.indices if i != index))

    def evaluate(self, n_samples: int) -> FloatArray:
        """The functions on ``n_samples`` samples t = 1..m (tau = (t - 1)/(m - 1)).

        Parameters
        ----------
        n_samples : int
            Samples m of the record, at least 2.

        Returns
        -------
        ndarray, shape (size, n_samples)
            Row r holds G_{indices[r]}[t] [-].

        Raises
        ------
        InputError
            If ``n_samples`` is not an integer >= 2.
        """
        m = require_int(n_samples, "n_samples", minimum=2)
        return np.vstack([_function(self.family, k, m) for k in self.indices])

    def label(self, index: int) -> str:
        """Readable name of function ``index`` of this family, e.g. ``sin(1*pi*tau)`` or ``cos(2*pi*1*t/m)``.

        Parameters
        ----------
        index : int
            Function index k of G_k (not checked against :attr:`indices`).

        Returns
        -------
        str
            ``"1"`` for G_0 of the trigonometric families, else ``sin(j*pi*tau)``/``cos(j*pi*tau)`` (thesis),
            ``sin(2*pi*j*t/m)``/``cos(2*pi*j*t/m)`` (fourier), ``P_k`` (legendre) or ``T_k`` (chebyshev).
        """
        if self.family in ("legendre", "chebyshev"):
            return f"{'P' if self.family == 'legendre' else 'T'}_{index}"
        if index == 0:
            return "1"
        j = (index + 1) // 2
        arg = f"{j}*pi*tau" if self.family == "thesis" else f"2*pi*{j}*t/m"
        return f"{'sin' if index % 2 else 'cos'}({arg})"


def _function(family: str, k: int, m: int) -> FloatArray:
    t = np.arange(1, m + 1, dtype=float)
    tau = (t - 1) / (m - 1)
    if family == "legendre":
        return scipy.special.eval_legendre(k, 2 * tau - 1)
    if family == "chebyshev":
        return scipy.special.eval_chebyt(k, 2 * tau - 1)
    if k == 0:
        return np.ones(m)
    j = (k + 1) // 2
    phase = j * np.pi * tau if family == "thesis" else 2 * np.pi * j * (t - 1) / m
    return np.sin(phase) if k % 2 else np.cos(phase)


def as_basis(basis: Basis | str, size: int | None, name: str) -> Basis:
    """A :class:`Basis` from a family name and a size, or the basis itself.

    Parameters
    ----------
    basis : Basis or str
        A basis, returned as it is, or a family name (one of :data:`FAMILIES`).
    size : int or None
        With a family name, the size of the complete basis (None: 1, the constant G_0 alone); with a
        :class:`Basis`, None or that basis's own size.
    name : str
        Name of the argument in error messages.

    Returns
    -------
    Basis
        ``basis`` itself, or :meth:`Basis.complete` of the family.

    Raises
    ------
    InputError
        If a :class:`Basis` comes with a different ``size``, or the family or size is invalid.
    """
    if isinstance(basis, Basis):
        if size is not None and size != basis.size:
            raise InputError(f"{name}: size {size} given with a {basis.size}-function basis; give one or the other")
        return basis
    return Basis.complete(basis, 1 if size is None else size)

"""Natural frequencies, damping and named mode shapes of any model of the family.

As :mod:`vdm.modes` for the half car: each mode is a root ``lambda`` of the
state matrix with ``Im >= 0`` (``f_n = |lambda| / 2 pi`` [Hz], ``zeta =
-Re lambda / |lambda|``, ``f_d = Im lambda / 2 pi``); an overdamped mode is a
pair of real roots (``omega_n = sqrt(lambda_1 lambda_2)``, ``zeta =
-(lambda_1 + lambda_2) / (2 omega_n)``), the real roots paired in order. A mode
is named after the model's named motion (``ModelDescription.mode_patterns``:
bounce, pitch, roll, wheel hop in or out of phase, seat) that holds most of its
kinetic energy, each name used once (the assignment with the largest total share).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import scipy.optimize

from ..modes import _real_shape  # the half car's: the complex shape turned real, dominant entry +1
from .description import ModelDescription

__all__ = ["Modes", "modes_of"]


@dataclasses.dataclass(frozen=True)
class Modes:
    """The modes of a model, sorted by natural frequency.

    Attributes
    ----------
    natural_frequency_hz, damped_frequency_hz : ndarray, shape (n,)
        [Hz].
    damping_ratio : ndarray, shape (n,)
        Fraction, not %.
    eigenvalues : ndarray, shape (n,), complex
        [1/s]: the root with ``Im >= 0`` (the slower real root of an overdamped mode).
    shapes : ndarray, shape (n, n)
        Column ``k``: mode ``k`` over the coordinates (their units), dominant entry +1.
    labels : tuple of str
        Each mode's name (the model's ``mode_patterns``).
    energy_fraction : ndarray, shape (n, n)
        Row ``j``, column ``k``: share of mode ``k``'s kinetic energy in named motion ``j``.
    """

    natural_frequency_hz: np.ndarray
    damped_frequency_hz: np.ndarray
    damping_ratio: np.ndarray
    eigenvalues: np.ndarray
    shapes: np.ndarray
    labels: tuple[str, ...]
    energy_fraction: np.ndarray

    def mode(self, label: str) -> int:
        """Index of the mode called ``label``."""
        if label not in self.labels:
            raise ValueError(f"label must be one of {list(self.labels)}, got {label!r}")
        return self.labels.index(label)


def _roots_of_modes(eigenvalues: np.ndarray, scale: float) -> list[tuple[int, complex, complex]]:
    """``(index of the eigenvector, root, its partner)`` per mode: complex roots with Im > 0, real roots in pairs."""
    tolerance = 1e-9 * scale
    complex_roots = [(k, lam, np.conj(lam)) for k, lam in enumerate(eigenvalues) if lam.imag > tolerance]
    real = sorted(
        (k for k, lam in enumerate(eigenvalues) if abs(lam.imag) <= tolerance), key=lambda k: -eigenvalues[k].real
    )
    pairs = [(real[i], eigenvalues[real[i]], eigenvalues[real[i + 1]]) for i in range(0, len(real) - 1, 2)]
    return complex_roots + pairs


def modes_of(description: ModelDescription) -> Modes:
    """The modes of ``description`` (see the module docstring)."""
    n = description.size
    basis = description.modal_basis
    scale = float(np.max(np.abs(basis.eigenvalues))) or 1.0
    found = _roots_of_modes(basis.eigenvalues, scale)
    if len(found) != n:
        raise ValueError(f"the {description.model} has {len(found)} oscillating or paired modes, expected {n}")
    mass_diagonal = np.diag(description.mass)
    rows = []
    for index, root, partner in found:
        if root.imag > 0:
            omega_n, zeta, damped = abs(root), -root.real / abs(root), root.imag
        else:
            omega_n = float(np.sqrt(root.real * partner.real))
            zeta, damped = -(root.real + partner.real) / (2 * omega_n), 0.0
        rows.append((omega_n, zeta, damped, root, _real_shape(basis.vectors[:n, index], mass_diagonal)))
    rows.sort(key=lambda r: r[0])
    patterns = np.array([p for _, p in description.mode_patterns]).T  # (n, n): columns the named motions
    shapes = np.array([r[4] for r in rows]).T
    coefficients = np.linalg.solve(patterns, shapes)
    pattern_mass = np.einsum("ij,ik,kj->j", patterns, description.mass, patterns)
    energy = coefficients**2 * pattern_mass[:, None]
    energy_fraction = energy / energy.sum(axis=0)
    named, assigned = scipy.optimize.linear_sum_assignment(-energy_fraction)
    labels = [""] * n
    for pattern, mode in zip(named, assigned, strict=True):
        labels[mode] = description.mode_patterns[pattern][0]
    return Modes(
        natural_frequency_hz=np.array([r[0] for r in rows]) / (2 * np.pi),
        damped_frequency_hz=np.array([r[2] for r in rows]) / (2 * np.pi),
        damping_ratio=np.array([r[1] for r in rows]),
        eigenvalues=np.array([r[3] for r in rows]),
        shapes=shapes,
        labels=tuple(labels),
        energy_fraction=energy_fraction,
    )

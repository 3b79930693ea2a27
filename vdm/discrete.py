"""Discrete-time propagation of linear systems ``x' = A x + B u`` with the input linear between samples.

Used by the transient ride (:func:`vdm.simulate`) and the IRI's golden car
(:func:`vdm.roads.iri`). Exact for a first-order hold (the input a straight
line between samples), vectorised over time: no Python loop over samples.
"""

from __future__ import annotations

import math

import numpy as np
import scipy.linalg

from .model import MODAL_CONDITION_LIMIT, ModalBasis

__all__ = ["discretise_foh", "foh_gains", "propagate", "propagate_modes", "propagate_linear"]


def discretise_foh(state: np.ndarray, state_input: np.ndarray, step: float):
    """Exact first-order-hold discretisation of ``x' = A x + B u`` over ``step`` [s].

    Exponentiates ``[[A h, B h, 0], [0, 0, I], [0, 0, 0]]`` (time scaled by the
    step ``h``, the input ramping from ``u_k`` to ``u_{k+1}``) to get ``Phi``,
    ``G1``, ``G2`` with ``x_{k+1} = Phi x_k + G1 u_k + G2 (u_{k+1} - u_k)``.
    """
    n, m = state_input.shape
    block = np.zeros((n + 2 * m, n + 2 * m))
    block[:n, :n] = state * step
    block[:n, n : n + m] = state_input * step
    block[n : n + m, n + m :] = np.eye(m)
    exponential = scipy.linalg.expm(block)
    return exponential[:n, :n], exponential[:n, n : n + m], exponential[:n, n + m :]


def _modal_recursion(
    mu: np.ndarray, vectors: np.ndarray, modal_forcing: np.ndarray, modal_initial: np.ndarray
) -> np.ndarray:
    """States ``x_k = Re(V z_k)``, k = 0..n, of the modal recursions ``z_{k+1} = mu z_k + g_k`` from ``z_0``.

    One :func:`scipy.signal.lfilter` call per mode, no Python loop over time;
    ``modal_forcing`` is ``g`` (n, modes).
    """
    import scipy.signal  # deferred: scipy.signal costs 76 MB per kernel and the first screen does not need it

    modal = np.empty((modal_forcing.shape[0] + 1, mu.size), dtype=complex)
    modal[0] = modal_initial
    for j in range(mu.size):
        modal[1:, j], _ = scipy.signal.lfilter([1.0], [1.0, -mu[j]], modal_forcing[:, j], zi=[mu[j] * modal_initial[j]])
    return modal.real @ vectors.real.T - modal.imag @ vectors.imag.T


def propagate(transition: np.ndarray, forcing: np.ndarray, initial: np.ndarray) -> np.ndarray:
    """States of ``x_{k+1} = Phi x_k + w_k`` from ``x_0``, vectorised over time.

    Diagonalises ``Phi = V diag(mu) V^-1`` and runs each modal recursion
    (:func:`_modal_recursion`). Falls back to a plain loop if ``V`` is
    ill-conditioned (a nearly defective, critically damped system).
    """
    mu, vectors = np.linalg.eig(transition)
    if np.linalg.cond(vectors) < MODAL_CONDITION_LIMIT:
        modal_forcing = np.linalg.solve(vectors, forcing.T.astype(complex)).T
        return _modal_recursion(mu, vectors, modal_forcing, np.linalg.solve(vectors, initial.astype(complex)))
    states = np.empty((forcing.shape[0] + 1, initial.size))  # rare: defective transition matrix
    states[0] = initial
    for k in range(forcing.shape[0]):
        states[k + 1] = transition @ states[k] + forcing[k]
    return states


def foh_gains(eigenvalues: np.ndarray, step) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """First-order hold of one mode ``z' = lambda z + b u`` over ``step`` ``h`` [s], per eigenvalue.

    ``step`` a number, or an array that broadcasts with ``eigenvalues`` (many steps at once:
    ``foh_gains(eigenvalues[None, :], steps[:, None])``).

    With ``u`` linear from ``u_k`` to ``u_{k+1}`` over the step (``x = lambda h``)::

        z_{k+1} = e^x z_k + b [g1 u_k + g2 (u_{k+1} - u_k)]
        g1 = integral_0^h e^{lambda (h - s)} ds       = h (e^x - 1) / x
        g2 = integral_0^h e^{lambda (h - s)} s/h ds   = h (e^x - 1 - x) / x^2

    the modal form of :func:`discretise_foh`. ``e^x - 1`` is ``expm1``; below
    ``|x| = 0.01`` ``g2`` is its series ``h sum x^n / (n + 2)!`` (9 terms by Horner's rule,
    exact to round-off), where the subtraction would lose digits.
    """
    x = eigenvalues * step
    e = np.expm1(x)
    g1 = step * e / x
    small = np.abs(x) < 1e-2
    if not small.any():
        return np.exp(x), g1, step * (e - x) / (x * x)
    # the series where the subtraction would lose digits (no errstate context and no polyval: both cost more
    # than the arithmetic for the few gains of a step)
    safe = np.where(small, 1.0, x)
    g2 = step * (e - x) / (safe * safe)
    xs = x[small]
    series = _G2_SERIES[0]
    for coefficient in _G2_SERIES[1:]:
        series = series * xs + coefficient
    g2[small] = np.broadcast_to(step, x.shape)[small] * series
    return np.exp(x), g1, g2


#: Coefficients of ``g2 / h = sum_{n=0}^{8} x^n / (n + 2)!``, highest power first (Horner's rule).
_G2_SERIES = tuple(1.0 / math.factorial(n + 2) for n in range(8, -1, -1))


def propagate_modes(basis: ModalBasis, u: np.ndarray, step: float, initial: np.ndarray) -> np.ndarray:
    """States ``x`` (n, 8) of ``x' = A x + B u`` from ``initial``, mode by mode (``A = V diag(lambda) V^-1``).

    Each modal coordinate ``z = V^-1 x`` follows the first-order hold of
    :func:`foh_gains` exactly (:func:`_modal_recursion`); ``x = Re(V z)``.
    """
    mu, g1, g2 = foh_gains(basis.eigenvalues, step)
    drive = basis.modal_input  # (8, 2)
    forcing = (u[:-1] @ drive.T) * (g1 - g2) + (u[1:] @ drive.T) * g2  # (n - 1, 8)
    return _modal_recursion(mu, basis.vectors, forcing, np.linalg.solve(basis.vectors, initial.astype(complex)))


def propagate_linear(
    basis: ModalBasis, state: np.ndarray, state_input: np.ndarray, u: np.ndarray, step: float, initial: np.ndarray
) -> np.ndarray:
    """States of ``x' = A x + B u`` from ``initial`` for ``u`` linear between samples ``step`` [s] apart.

    Mode by mode (:func:`propagate_modes`) where the eigenvectors are well conditioned
    (:attr:`ModalBasis.usable`); otherwise (a nearly defective system) by the matrix exponential of
    the whole state (:func:`discretise_foh`, :func:`propagate`). Used by every linear transient ride.
    """
    if basis.usable:
        return propagate_modes(basis, u, step, initial)
    transition, g1, g2 = discretise_foh(state, state_input, step)
    return propagate(transition, u[:-1] @ (g1 - g2).T + u[1:] @ g2.T, initial)

"""Frequency responses of any model of the family, to any pattern of road inputs.

Under road inputs ``u = e U e^{i omega t}`` (``e`` a complex weight per contact,
``U`` = 1 m) the steady state of ``x' = A x + B u`` is
``X = (i omega I - A)^-1 B e``, summed over the modes as in
:func:`vdm.model.coordinate_transfer` (solved directly where the eigenvectors are
ill-conditioned); an output is ``C_q Q + i omega C_v Q + D e``.

Excitations (the weights ``e``, 1 m at every contact they move):

- ``"in_phase"``: every contact alike (a road the same under every wheel at once);
- ``"anti_phase"``: front contacts up, rear down (needs front and rear contacts);
- ``"roll"``: left contacts up, right down (needs left and right: the full car);
- ``"warp"``: front left and rear right up, the other diagonal down;
- a contact's name (``"front_left"``): that wheel alone;
- ``"road"`` at ``speed`` [m/s]: one profile under every wheel, each contact
  reached ``(x_front - x) / V`` later than the foremost (the paper's wheelbase
  delay; both tracks alike).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from ..model import MODAL_CONDITION_LIMIT
from ..validation import check_frequencies, check_speed
from .description import ModelDescription

__all__ = ["FamilyFrequencyResponse", "excitation_weights", "frequency_response_of"]

NAMED = ("in_phase", "anti_phase", "roll", "warp", "road")


def excitation_weights(description: ModelDescription, excitation, omega: np.ndarray, speed=None) -> np.ndarray:
    """The weights ``e`` per frequency and contact, shape (len(omega), p), for ``excitation`` (module docstring)."""
    contacts = description.contacts
    x = np.array([c.x for c in contacts])
    y = np.array([c.y for c in contacts])
    names = [c.name for c in contacts]
    if not isinstance(excitation, str):
        weights = np.asarray(excitation, dtype=complex)
        if weights.shape != (len(contacts),):
            raise ValueError(f"excitation weights must be one per contact {names}, got shape {weights.shape}")
        return np.broadcast_to(weights, (omega.size, len(contacts)))
    if excitation == "road":
        if speed is None:
            raise ValueError("excitation 'road' needs the speed [m/s]")
        delay = (x.max() - x) / check_speed(speed)
        return np.exp(-1j * omega[:, None] * delay[None, :])
    if excitation == "in_phase":
        weights = np.ones(len(contacts))
    elif excitation in ("anti_phase", "roll", "warp"):
        front_rear, left_right = np.sign(x), np.sign(y)
        needs = {"anti_phase": (front_rear, "front and rear"), "roll": (left_right, "left and right")}
        if excitation == "warp":
            needs["warp"] = (front_rear * left_right, "front and rear, left and right")
        weights, what = needs[excitation]
        if np.any(weights == 0) or len(set(weights)) < 2:
            raise ValueError(f"excitation {excitation!r} needs {what} contacts; the {description.model} has {names}")
    elif excitation in names:
        weights = np.eye(len(contacts))[names.index(excitation)]
    else:
        raise ValueError(
            f"excitation must be one of {list(NAMED) + names} or one weight per contact, got {excitation!r}"
        )
    return np.broadcast_to(weights.astype(complex), (omega.size, len(contacts)))


@dataclasses.dataclass(frozen=True)
class FamilyFrequencyResponse:
    """Complex gains of every output of a model to one excitation, per frequency.

    ``get(name, quantity)`` is the output's gain per metre of input [its unit / m], for ``quantity``
    ``"displacement"``, ``"velocity"`` (x i omega) or ``"acceleration"`` (x -omega^2).
    """

    description: ModelDescription
    frequency_hz: np.ndarray
    gains: dict

    @property
    def omega(self) -> np.ndarray:
        """[rad/s]."""
        return 2 * np.pi * self.frequency_hz

    def get(self, name: str, quantity: str = "displacement") -> np.ndarray:
        gain = self.gains[self.description.output(name).name]
        factor = {"displacement": 1.0, "velocity": 1j * self.omega, "acceleration": -(self.omega**2)}
        if quantity not in factor:
            raise ValueError(f"quantity must be one of {list(factor)}, got {quantity!r}")
        return gain * factor[quantity]

    def amplitude(self, name: str, quantity: str = "displacement") -> np.ndarray:
        return np.abs(self.get(name, quantity))


def _state_gains(description: ModelDescription, omega: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """``X`` of the state ``[q, q']`` per frequency, shape (len(omega), 2n)."""
    basis = description.modal_basis
    if basis.condition >= MODAL_CONDITION_LIMIT:
        return _solved(description, omega, weights)
    modal = (weights @ basis.modal_input.T) / (1j * omega[:, None] - basis.eigenvalues[None, :])
    state = modal @ basis.vectors.T
    static = omega == 0
    if static.any():  # the static gain solved directly: its exact zeros (pitch under equal inputs) stay exact
        state[static] = _solved(description, omega[static], weights[static])
    return state


def _solved(description: ModelDescription, omega: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """The state gains by one solve per frequency (``(i omega I - A) X = B e``)."""
    n2 = description.state.shape[0]
    system = 1j * omega[:, None, None] * np.eye(n2) - description.state
    return np.linalg.solve(system, (weights @ description.state_input.T)[:, :, None])[:, :, 0]


def frequency_response_of(
    description: ModelDescription, frequency_hz, excitation="in_phase", speed=None
) -> FamilyFrequencyResponse:
    """Every output's gain to ``excitation`` at ``frequency_hz`` [Hz] (module docstring)."""
    frequency_hz = check_frequencies(frequency_hz)
    omega = 2 * np.pi * frequency_hz
    weights = excitation_weights(description, excitation, omega, speed)
    state = _state_gains(description, omega, weights)
    table = description.output_table
    values = state @ table.state_rows.T + weights @ table.input_rows.T  # every output at once, (frequencies, outputs)
    return FamilyFrequencyResponse(description, frequency_hz, dict(zip(table.names, values.T, strict=True)))

"""The transient ride of any linear model of the family over any road, solved exactly.

As :func:`vdm.simulate` for the half car: at ``t = 0`` the foremost contact is
at distance 0 and the car at rest in static equilibrium on a road level at its
start (:meth:`vdm.roads.Road.from_rest`); a contact ``x`` metres forward of the
CG is at distance ``V t - (x_front - x)`` (the wheelbase delay, eq. 9), on the
left path of a :class:`vdm.roads.TwoTrack` road if ``y > 0``, the right if
``y < 0``. The state-space model is propagated mode by mode for an input linear
between samples (:func:`vdm.discrete.propagate_modes`, exact for that input).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from ..discrete import propagate_linear
from ..roads import Road
from ..time_response import _check_rate as check_rate
from ..tracks import TwoTrack
from ..validation import check_speed, positive
from .description import ModelDescription

__all__ = ["FamilyTimeResponse", "contact_inputs", "simulate_description"]

SAMPLES_PER_PERIOD = 20  # default step: 1/20 of the period of the fastest content (as vdm.simulate)


def contact_inputs(description: ModelDescription, road, speed: float, time: np.ndarray) -> np.ndarray:
    """Road elevation under each contact at ``time`` [s], shape (len(time), p) [m] (module docstring)."""
    x = np.array([c.x for c in description.contacts])
    behind = x.max() - x
    time = np.asarray(time, dtype=float)
    even = time.size > 1 and np.allclose(np.diff(time), time[1] - time[0], rtol=1e-12, atol=0)
    columns = []
    for contact, lag in zip(description.contacts, behind, strict=True):
        path = _path(road, contact)
        if even:  # an even grid: the road's own sampler (vdm.synthesis.uniform_sum for harmonic roads)
            columns.append(path.sample_from_rest(speed * time[0] - lag, speed * (time[1] - time[0]), time.size))
        else:
            columns.append(path.from_rest(speed * time - lag))
    return np.column_stack(columns)


def _path(road, contact) -> Road:
    if isinstance(road, TwoTrack):
        return road.side(contact.y)
    if isinstance(road, Road):
        return road
    raise TypeError(f"road must be a vdm road or a vdm.roads.TwoTrack, got {type(road).__name__}")


def fastest_frequency(description: ModelDescription, road, speed: float) -> float:
    """Fastest content to resolve [Hz]: the highest natural frequency ``max |lambda| / 2 pi``, or the road's ``V / shortest feature``."""
    fastest = float(np.max(np.abs(description.modal_basis.eigenvalues))) / (2 * np.pi)
    if road.shortest_feature:
        fastest = max(fastest, speed / road.shortest_feature)
    return fastest


@dataclasses.dataclass(frozen=True)
class FamilyTimeResponse:
    """A ride in time: ``time`` [s], the coordinates ``q`` and their rates, the inputs ``u`` [m] and their rate."""

    description: ModelDescription
    time: np.ndarray
    q: np.ndarray
    q_dot: np.ndarray
    q_ddot: np.ndarray
    u: np.ndarray
    u_dot: np.ndarray

    def get(self, name: str, quantity: str = "displacement") -> np.ndarray:
        """Output ``name`` over time; ``"velocity"`` and ``"acceleration"`` for outputs without an input term."""
        row = self.description.output(name)
        if quantity == "displacement":
            return self.q @ row.q_row + self.q_dot @ row.velocity_row + self.u @ row.input_row
        if np.any(row.velocity_row) or np.any(row.input_row):
            raise ValueError(f"output {name!r} offers its value only (quantity 'displacement'), got {quantity!r}")
        rates = {"velocity": self.q_dot, "acceleration": self.q_ddot}
        if quantity not in rates:
            raise ValueError(f"quantity must be one of ['displacement', 'velocity', 'acceleration'], got {quantity!r}")
        return rates[quantity] @ row.q_row


def simulate_description(description: ModelDescription, road, speed, duration, dt=None) -> FamilyTimeResponse:
    """The transient ride of ``description`` over ``road`` at ``speed`` [m/s] for ``duration`` [s] (module docstring)."""
    speed = check_speed(speed)
    duration = positive("duration", duration, "s")
    fastest = fastest_frequency(description, road, speed)
    if dt is None:
        step = 1.0 / (SAMPLES_PER_PERIOD * fastest)
    else:
        step = positive("dt", dt, "s")
        check_rate(1.0 / step, fastest, "the sample rate 1/dt =")
    time = np.arange(int(math.floor(duration / step + 1e-9)) + 1) * step
    u = contact_inputs(description, road, speed, time)
    n = description.size
    initial = np.concatenate([np.linalg.solve(description.stiffness, description.input_stiffness @ u[0]), np.zeros(n)])
    states = propagate_linear(description.modal_basis, description.state, description.state_input, u, step, initial)
    rates = states @ description.state.T + u @ description.state_input.T
    u_dot = np.gradient(u, step, axis=0) if time.size > 1 else np.zeros_like(u)
    return FamilyTimeResponse(description, time, states[:, :n], states[:, n:], rates[:, n:], u, u_dot)

"""The exact periodic ride of any model on a harmonic road (one or two tracks), as the paper's SSR.

Harmonic ``k`` of a path, ``A_k cos(2 pi n_k x + phi_k)``, reaches a contact
``lag`` metres behind the foremost at temporal frequency ``f_k = n_k V`` with
complex amplitude ``A_k e^{i (phi_k - 2 pi n_k lag)}`` (the wheelbase delay of
eq. 9); each contact's input passes through the model's frequency response
(:func:`vdm.family.frequency.frequency_response_of`, that contact alone) and
the responses add up: ``q(t) = Re sum_k Q_k e^{i omega_k t}``, evaluated on the
time grid by :func:`vdm.synthesis.uniform_sum`. Exact for the profile (no
transient: the car has ridden the periodic road for ever).
"""

from __future__ import annotations

import numpy as np

from ..roads import HarmonicRoad
from ..synthesis import uniform_sum
from ..tracks import TwoTrack
from ..validation import check_speed, positive
from .description import ModelDescription
from .time import SAMPLES_PER_PERIOD, FamilyTimeResponse, check_rate, fastest_frequency

__all__ = ["steady_state_of"]


def _paths(description: ModelDescription, road) -> list[HarmonicRoad]:
    if isinstance(road, TwoTrack):
        paths = [road.side(c.y) for c in description.contacts]
    else:
        paths = [road] * len(description.contacts)
    for path in paths:
        if not isinstance(path, HarmonicRoad):
            raise TypeError(
                f"the steady state needs harmonic roads (gillespie, iso8608, sine), got {type(path).__name__}"
            )
    if len({p.wavenumber.tobytes() for p in paths}) != 1:
        raise ValueError("the two paths of a TwoTrack road must have the same harmonics for a steady state")
    return paths


def steady_state_of(description: ModelDescription, road, speed, duration=None, sample_rate=None) -> FamilyTimeResponse:
    """The periodic ride of ``description`` on ``road`` at ``speed`` [m/s] (module docstring).

    ``duration`` [s] defaults to the time to ride the profile once; ``sample_rate`` [Hz] to 20 samples per
    period of the fastest of the highest harmonic and the highest natural frequency.
    """
    paths = _paths(description, road)
    speed = check_speed(speed)
    duration = paths[0].length / speed if duration is None else positive("duration", duration, "s")
    fastest = max(fastest_frequency(description, paths[0], speed), speed * float(paths[0].wavenumber.max()))
    if sample_rate is None:
        sample_rate = SAMPLES_PER_PERIOD * fastest
    else:
        check_rate(positive("sample_rate", sample_rate, "Hz"), fastest, "sample_rate")
    step = 1.0 / sample_rate
    time = np.arange(int(np.floor(duration / step + 1e-9)) + 1) * step
    wavenumber = paths[0].wavenumber
    omega = 2 * np.pi * wavenumber * speed
    lag = max(c.x for c in description.contacts) - np.array([c.x for c in description.contacts])
    inputs = np.column_stack(
        [p.amplitude * np.exp(1j * (p.phase - 2 * np.pi * wavenumber * d)) for p, d in zip(paths, lag, strict=True)]
    )  # (K, p) complex amplitudes at each contact
    basis = description.modal_basis
    modal = (inputs @ basis.modal_input.T) / (1j * omega[:, None] - basis.eigenvalues[None, :])
    state = modal @ basis.vectors.T  # (K, 2n): [Q, i omega Q]
    n = description.size
    q = state[:, :n]
    columns = np.hstack([q, 1j * omega[:, None] * q, -(omega**2)[:, None] * q, inputs, 1j * omega[:, None] * inputs])
    signals = uniform_sum(omega, columns, 0.0, step, time.size)
    p = inputs.shape[1]
    edges = np.cumsum([0, n, n, n, p, p])
    parts = [np.ascontiguousarray(signals[:, lo:hi]) for lo, hi in zip(edges[:-1], edges[1:], strict=True)]
    return FamilyTimeResponse(description, time, *parts)

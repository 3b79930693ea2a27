"""The right answers of Lab 4 for any student, derived here independently of the lab's answer key
(hand formulas where the lab asks for a derivation, vdm where it asks for the tool), and the usual slips
the grading tests hand in. Used by ``tests/test_grading.py``."""

from __future__ import annotations

import math

import numpy as np

import vdm
from vdm import roads
from vdm.grading import student_data

G = 9.80665  # standard gravity [m/s^2]
G0, N0, PROFILE = 3.8e-6, 0.164, 100.0  # Table I: Gillespie's roughness [m], cut-off [cycles/m], profile length [m]


def band(student: str) -> tuple[float, float]:
    """Exercise 1's band [Hz], drawn as the lab draws it."""
    data = student_data(student)
    return data.pick("lab4 band low [Hz]", 0.54, 0.99, 0.05), data.pick("lab4 band high [Hz]", 1.84, 2.99, 0.05)


def answers(student: str) -> dict[str, float]:
    data = student_data(student)
    car = data.vehicle
    low, high = band(student)
    k = np.arange(1, 51)
    n = k / PROFILE  # n_k = k / L_p [cycles/m]
    psd = G0 * (1 + (N0 / n) ** 2) / (2 * np.pi * n) ** 2  # Gillespie, eq. 5-1 [m^2 per cycle/m]
    frequency = data.speed * n  # f = V n [Hz]
    inside = (frequency >= low) & (frequency <= high)
    modes = vdm.modal_analysis(car)
    bump = vdm.simulate(car, roads.bump(0.05, 0.5, 5.0), data.speed, 4.0)
    return {
        "q1": 1000 * math.sqrt(np.sum(psd[inside]) / PROFILE),  # sum of A_k^2 / 2 = G(n_k) / L_p
        "q2": data.speed / 100,
        "q3": data.speed / modes.natural_frequency_hz[0],
        "q4": 1000 * np.max(np.abs(bump.get("body"))),
    }


# (question, factor applied to the right answer, words the feedback must hold)
SLIPS = [
    ("q1", math.sqrt(2), "A^2 / 2"),
    ("q2", 3.6, "the speed in m/s"),
    ("q3", 1000, "millimetres or metres?"),
    ("q4", 1.1, "none of the usual slips"),
]
